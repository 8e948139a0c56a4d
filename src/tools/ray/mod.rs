//! Rays through the tree: the hierarchical DDA, level-set ray intersection and volume
//! ray marching (OpenVDB's `math::LevelSetHDDA`, `math::VolumeHDDA`,
//! `tools::LevelSetRayIntersector` and `tools::VolumeRayIntersector`).

mod hdda;
mod level_set_ray;
mod volume_ray;

pub use level_set_ray::{Crossing, LevelSetRayIntersector, LevelSetRayQuery, RayHit};
pub use volume_ray::{VolumeRayIntersector, VolumeRayQuery};

/// Why a ray intersector could not be built for a grid.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum RayError {
    /// The level-set intersector needs grid class "level set".
    NotLevelSet,
    /// The voxels are not cubes of one size.
    NonUniformVoxels,
    /// The grid has no active nodes or tiles.
    EmptyGrid,
    /// The isovalue is not strictly between -background and background.
    IsovalueOutsideBand {
        /// The isovalue asked for.
        isovalue: f64,
        /// The grid's background (its band's half width in world units).
        background: f64,
    },
}

impl std::fmt::Display for RayError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RayError::NotLevelSet => {
                f.write_str("the grid is not a level set (class \"level set\")")
            }
            RayError::NonUniformVoxels => f.write_str("the grid's voxels are not uniform"),
            RayError::EmptyGrid => f.write_str("the grid has no active values"),
            RayError::IsovalueOutsideBand {
                isovalue,
                background,
            } => write!(
                f,
                "isovalue {isovalue} is outside the narrow band (-{background}, {background})"
            ),
        }
    }
}

impl std::error::Error for RayError {}

#[cfg(test)]
mod tests;

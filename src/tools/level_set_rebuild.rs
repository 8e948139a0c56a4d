//! A level set rebuilt through a mesh (OpenVDB's `tools::levelSetRebuild`): its
//! isosurface is meshed and the mesh converted back to a narrow-band level set, in its
//! own index space or another. [`super::resample_to_match`] resamples level sets so.

use crate::math::Transform;
use crate::tree::Grid;

use super::level_set::LevelSetValue;
use super::mesh_to_volume::{MeshToVolumeError, MeshToVolumeOptions, mesh_to_volume};
use super::volume_to_mesh::{VolumeToMeshError, VolumeToMeshOptions, volume_to_mesh};

/// Why a level set could not be rebuilt.
#[derive(Clone, Debug, PartialEq)]
pub enum RebuildError {
    /// Meshing the input failed (a NaN or infinite value near the surface).
    Mesh(VolumeToMeshError),
    /// Converting the mesh back failed (non-uniform voxels, a bad band width).
    Volume(MeshToVolumeError),
}

impl std::fmt::Display for RebuildError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RebuildError::Mesh(e) => write!(f, "meshing the level set: {e}"),
            RebuildError::Volume(e) => write!(f, "rebuilding the level set: {e}"),
        }
    }
}

impl std::error::Error for RebuildError {}

/// The surface of `grid` at `isovalue` as a new level set with `exterior` and
/// `interior` band widths in voxels, on the voxels of `transform`, as OpenVDB's
/// `tools::levelSetRebuild` / `doLevelSetRebuild`: the surface is meshed as
/// [`volume_to_mesh`] does (adaptivity 0) and the mesh converted back as
/// [`mesh_to_volume`] does, without renormalization. A grid without a surface gives an
/// empty level set of background `exterior` voxels. Name and metadata are `grid`'s.
pub fn level_set_rebuild<T: LevelSetValue>(
    grid: &Grid<T>,
    isovalue: f64,
    exterior: f32,
    interior: f32,
    transform: &Transform,
) -> Result<Grid<T>, RebuildError> {
    let mut mesh = volume_to_mesh(
        grid,
        &VolumeToMeshOptions {
            isovalue,
            ..VolumeToMeshOptions::default()
        },
    )
    .map_err(RebuildError::Mesh)?;
    // Back to OpenVDB's vertex order (volume_to_mesh reverses it to face outward): a
    // quad's split diagonal and the closest-point arithmetic follow the order.
    mesh.quads.iter_mut().for_each(|q| q.reverse());
    mesh.triangles.iter_mut().for_each(|t| t.reverse());
    let options = MeshToVolumeOptions {
        exterior_width: exterior,
        interior_width: interior,
        renormalize: false,
        ..MeshToVolumeOptions::default()
    };
    let mut out = if mesh.primitive_count() == 0 {
        if !(transform.has_uniform_voxels() && exterior > 0.0 && exterior.is_finite()) {
            let e = if transform.has_uniform_voxels() {
                MeshToVolumeError::BandWidth { exterior, interior }
            } else {
                MeshToVolumeError::NonUniformVoxels
            };
            return Err(RebuildError::Volume(e));
        }
        let mut g = Grid::new(T::from_f32(exterior) * T::from_f64(transform.voxel_size().x));
        g.transform = *transform;
        g
    } else {
        mesh_to_volume::<T>(&mesh, transform, &options)
            .map_err(RebuildError::Volume)?
            .grid
    };
    out.name = grid.name.clone();
    out.metadata = grid.metadata.clone();
    out.metadata.insert("class", "level set");
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Coord;
    use crate::tools::level_set_sphere;

    #[test]
    fn a_rebuilt_sphere_is_a_sphere_on_the_new_voxels() {
        let g = level_set_sphere::<f32>(4.0, [0.3, 0.0, -0.2], 0.25, 3.0).unwrap();
        let fine = Transform::from_voxel_size(0.125).unwrap();
        let r = level_set_rebuild(&g, 0.0, 3.0, 3.0, &fine).unwrap();
        assert_eq!(r.transform, fine);
        assert!((r.tree.background() - 0.375).abs() < 1e-6);
        let mut near = 0;
        for v in r.tree.iter_value_on() {
            let p = fine.index_to_world(v.coord.to_dvec3());
            let d = (p - glam::DVec3::new(0.3, 0.0, -0.2)).length() - 4.0;
            if d.abs() < 0.125 {
                near += 1;
                assert!((v.value as f64 - d).abs() < 0.02, "{v:?} {d}");
            }
        }
        assert!(near > 1000);
        assert!(r.tree.get_value(Coord::ZERO) < 0.0);
    }

    #[test]
    fn no_surface_gives_an_empty_level_set() {
        let g = Grid::<f32>::new(0.75);
        let t = Transform::from_voxel_size(0.5).unwrap();
        let r = level_set_rebuild(&g, 0.0, 2.0, 2.0, &t).unwrap();
        assert!(r.tree.is_empty());
        assert_eq!(r.tree.background(), 1.0);
        assert!(level_set_rebuild(&g, 0.0, 0.0, 2.0, &t).is_err());
    }
}

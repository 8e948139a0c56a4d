//! Linear transforms between index space and world space (OpenVDB's linear `Transform`).

use glam::{DAffine3, DMat3, DVec3};

use super::Coord;

/// An affine map from index space (voxel centres at integer coordinates) to world space,
/// kept with its inverse. Voxel size, translation and general affine maps are all this.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Transform {
    index_to_world: DAffine3,
    world_to_index: DAffine3,
}

/// Why a transform could not be built.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum TransformError {
    /// The matrix has no inverse (zero or non-finite voxel size, degenerate axes).
    Singular,
}

impl std::fmt::Display for TransformError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("transform matrix is singular or not finite")
    }
}

impl std::error::Error for TransformError {}

impl Default for Transform {
    fn default() -> Self {
        Transform::IDENTITY
    }
}

impl Transform {
    /// Index space equals world space.
    pub const IDENTITY: Transform = Transform {
        index_to_world: DAffine3::IDENTITY,
        world_to_index: DAffine3::IDENTITY,
    };

    /// A general affine map; fails if it is not invertible or not finite.
    pub fn from_affine(index_to_world: DAffine3) -> Result<Self, TransformError> {
        let det = index_to_world.matrix3.determinant();
        if !det.is_finite() || det.abs() < 1e-300 || !index_to_world.translation.is_finite() {
            return Err(TransformError::Singular);
        }
        Ok(Transform {
            index_to_world,
            world_to_index: index_to_world.inverse(),
        })
    }

    /// Uniform voxel size, no translation (OpenVDB's `createLinearTransform(voxelSize)`).
    pub fn from_voxel_size(voxel_size: f64) -> Result<Self, TransformError> {
        Transform::from_scale_translation(DVec3::splat(voxel_size), DVec3::ZERO)
    }

    /// Per-axis voxel size followed by a translation of the index-space origin.
    pub fn from_scale_translation(
        scale: DVec3,
        translation: DVec3,
    ) -> Result<Self, TransformError> {
        Transform::from_affine(DAffine3::from_mat3_translation(
            DMat3::from_diagonal(scale),
            translation,
        ))
    }

    /// The index-to-world affine map.
    pub fn affine(&self) -> DAffine3 {
        self.index_to_world
    }

    /// The world-space size of a voxel along each index axis (column lengths).
    pub fn voxel_size(&self) -> DVec3 {
        let m = self.index_to_world.matrix3;
        DVec3::new(m.x_axis.length(), m.y_axis.length(), m.z_axis.length())
    }

    /// The world position of the index-space origin.
    pub fn translation(&self) -> DVec3 {
        self.index_to_world.translation
    }

    /// Index space (fractional) to world space.
    #[inline]
    pub fn index_to_world(&self, p: DVec3) -> DVec3 {
        self.index_to_world.transform_point3(p)
    }

    /// The world position of a voxel centre.
    #[inline]
    pub fn coord_to_world(&self, c: Coord) -> DVec3 {
        self.index_to_world(c.to_dvec3())
    }

    /// World space to fractional index space.
    #[inline]
    pub fn world_to_index(&self, p: DVec3) -> DVec3 {
        self.world_to_index.transform_point3(p)
    }

    /// An index-space direction in world space (the map's Jacobian, no translation).
    #[inline]
    pub fn index_to_world_dir(&self, d: DVec3) -> DVec3 {
        self.index_to_world.transform_vector3(d)
    }

    /// A world-space direction in index space (the inverse Jacobian).
    #[inline]
    pub fn world_to_index_dir(&self, d: DVec3) -> DVec3 {
        self.world_to_index.transform_vector3(d)
    }

    /// An index-space gradient in world space: the inverse Jacobian transposed
    /// (OpenVDB's `applyIJT`), so normals stay normal under shear and rotation.
    #[inline]
    pub fn index_to_world_gradient(&self, g: DVec3) -> DVec3 {
        self.world_to_index.matrix3.transpose() * g
    }

    /// True if the voxels are cubes of one size, to a relative 1e-12 that forgives the
    /// rounding of rotated axes (OpenVDB's `hasUniformVoxels`, which level-set tools and
    /// ray intersection require).
    pub fn has_uniform_voxels(&self) -> bool {
        let v = self.voxel_size();
        let tol = 1e-12 * v.max_element();
        (v.x - v.y).abs() <= tol && (v.x - v.z).abs() <= tol
    }

    /// The voxel whose centre is nearest to a world position (saturating at the i32 limits).
    #[inline]
    pub fn world_to_index_nearest(&self, p: DVec3) -> Coord {
        let i = self.world_to_index(p).round();
        Coord::new(i.x as i32, i.y as i32, i.z as i32)
    }

    /// Appends a uniform scale in world space (after the current map).
    pub fn post_scale(&self, s: f64) -> Result<Self, TransformError> {
        Transform::from_affine(DAffine3::from_scale(DVec3::splat(s)) * self.index_to_world)
    }

    /// Appends a world-space translation (after the current map).
    pub fn post_translate(&self, t: DVec3) -> Result<Self, TransformError> {
        Transform::from_affine(DAffine3::from_translation(t) * self.index_to_world)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn voxel_size_and_translation_round_trip() {
        let t =
            Transform::from_scale_translation(DVec3::new(0.5, 0.5, 0.5), DVec3::new(1.0, 2.0, 3.0))
                .unwrap();
        let w = t.coord_to_world(Coord::new(2, -4, 6));
        assert_eq!(w, DVec3::new(2.0, 0.0, 6.0));
        assert_eq!(t.world_to_index_nearest(w), Coord::new(2, -4, 6));
        assert_eq!(t.voxel_size(), DVec3::splat(0.5));
        let moved = t.post_translate(DVec3::new(1.0, 0.0, 0.0)).unwrap();
        assert_eq!(moved.translation(), DVec3::new(2.0, 2.0, 3.0));
        assert!((moved.post_scale(2.0).unwrap().voxel_size() - DVec3::ONE).length() < 1e-12);
    }

    #[test]
    fn singular_maps_are_rejected() {
        assert_eq!(
            Transform::from_voxel_size(0.0),
            Err(TransformError::Singular)
        );
        assert_eq!(
            Transform::from_voxel_size(f64::NAN),
            Err(TransformError::Singular)
        );
    }

    #[test]
    fn general_affine_inverse() {
        let a = DAffine3::from_cols_array(&[
            1.0, 0.5, 0.0, 0.0, 2.0, 0.0, 0.3, 0.0, 1.5, 4.0, 5.0, 6.0,
        ]);
        let t = Transform::from_affine(a).unwrap();
        let p = DVec3::new(3.25, -7.5, 11.0);
        assert!((t.world_to_index(t.index_to_world(p)) - p).length() < 1e-12);
    }
}

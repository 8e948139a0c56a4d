//! The plain C types of the API (coordinates, boxes, vectors, matrices) and the mapping
//! of each engine value type to its C value type.

use glam::{DAffine3, DMat3, DVec3, Vec3};

use crate::math::{Coord, CoordBBox};
use crate::tree::{Leaf3, ValueMask};

/// A voxel coordinate in index space.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct oxvdb_coord {
    /// x component.
    pub x: i32,
    /// y component.
    pub y: i32,
    /// z component.
    pub z: i32,
}

/// An inclusive box of voxels: `min` and `max` both belong to it. A box with
/// `min` above `max` on some axis is empty and refused as an input
/// (OXVDB_STATUS_BAD_BBOX).
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct oxvdb_bbox {
    /// Smallest corner (inclusive).
    pub min: oxvdb_coord,
    /// Largest corner (inclusive).
    pub max: oxvdb_coord,
}

/// The value of a vec3f grid voxel (OpenVDB's Vec3s): three floats, 12 bytes.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Debug, Default)]
pub struct oxvdb_vec3f {
    /// x component.
    pub x: f32,
    /// y component.
    pub y: f32,
    /// z component.
    pub z: f32,
}

/// A point or vector in double precision (world positions, voxel sizes, metadata).
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Debug, Default)]
pub struct oxvdb_vec3d {
    /// x component.
    pub x: f64,
    /// y component.
    pub y: f64,
    /// z component.
    pub z: f64,
}

/// An affine index-to-world map as a row-major 3x4 matrix:
/// `world[i] = m[i][0]*index.x + m[i][1]*index.y + m[i][2]*index.z + m[i][3]`.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Debug, Default)]
pub struct oxvdb_mat34 {
    /// Rows; column 3 is the translation.
    pub m: [[f64; 4]; 3],
}

impl From<oxvdb_coord> for Coord {
    #[inline(always)]
    fn from(c: oxvdb_coord) -> Coord {
        Coord::new(c.x, c.y, c.z)
    }
}

impl From<Coord> for oxvdb_coord {
    #[inline(always)]
    fn from(c: Coord) -> oxvdb_coord {
        oxvdb_coord {
            x: c.x,
            y: c.y,
            z: c.z,
        }
    }
}

impl From<oxvdb_bbox> for CoordBBox {
    fn from(b: oxvdb_bbox) -> CoordBBox {
        CoordBBox::new(b.min.into(), b.max.into())
    }
}

impl From<CoordBBox> for oxvdb_bbox {
    fn from(b: CoordBBox) -> oxvdb_bbox {
        oxvdb_bbox {
            min: b.min.into(),
            max: b.max.into(),
        }
    }
}

impl From<oxvdb_vec3d> for DVec3 {
    fn from(v: oxvdb_vec3d) -> DVec3 {
        DVec3::new(v.x, v.y, v.z)
    }
}

impl From<DVec3> for oxvdb_vec3d {
    fn from(v: DVec3) -> oxvdb_vec3d {
        oxvdb_vec3d {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

impl From<oxvdb_mat34> for DAffine3 {
    fn from(a: oxvdb_mat34) -> DAffine3 {
        let col = |j: usize| DVec3::new(a.m[0][j], a.m[1][j], a.m[2][j]);
        DAffine3::from_mat3_translation(DMat3::from_cols(col(0), col(1), col(2)), col(3))
    }
}

impl From<DAffine3> for oxvdb_mat34 {
    fn from(a: DAffine3) -> oxvdb_mat34 {
        let cols = [
            a.matrix3.x_axis,
            a.matrix3.y_axis,
            a.matrix3.z_axis,
            a.translation,
        ];
        oxvdb_mat34 {
            m: std::array::from_fn(|i| std::array::from_fn(|j| cols[j][i])),
        }
    }
}

// A vec3f leaf buffer is handed to C as `oxvdb_vec3f *`: the layouts must agree.
const _: () = assert!(
    std::mem::size_of::<Vec3>() == std::mem::size_of::<oxvdb_vec3f>()
        && std::mem::align_of::<Vec3>() == std::mem::align_of::<oxvdb_vec3f>()
);

/// An engine value type as the C API sees it.
pub(crate) trait CValue: crate::tree::Value {
    /// The C type of one value.
    type C: Copy;
    /// The element type of a leaf view's `values` array (`uint64_t` bit words for bool and
    /// mask leaves).
    type Elem;
    /// Position of the type in handle tags and names (see `handle::SUFFIXES`).
    const INDEX: u32;

    /// The C value of a voxel holding `self` with state `active` (mask grids: the state).
    fn to_c(self, active: bool) -> Self::C;
    /// The engine value of a C value (mask grids: ignored).
    fn from_c(c: Self::C) -> Self;
    /// The start of a leaf's values as exposed to C: 512 elements, or 8 bit words.
    fn leaf_values(leaf: &Leaf3<Self>) -> *const Self::Elem;
    /// [`CValue::leaf_values`] from the raw parts of a leaf (`Leaf3::raw_parts`), keeping
    /// their permissions: the value buffer, except for mask leaves, whose values are the
    /// mask words.
    fn leaf_values_raw(
        buffer: *mut <Self as crate::tree::Value>::Buffer<512, 8>,
        _mask: *mut u64,
    ) -> *mut Self::Elem {
        buffer.cast()
    }
}

macro_rules! plain_value {
    ($t:ty, $index:literal) => {
        impl CValue for $t {
            type C = $t;
            type Elem = $t;
            const INDEX: u32 = $index;
            #[inline(always)]
            fn to_c(self, _active: bool) -> $t {
                self
            }
            #[inline(always)]
            fn from_c(c: $t) -> $t {
                c
            }
            fn leaf_values(leaf: &Leaf3<$t>) -> *const $t {
                leaf.buffer().as_ptr()
            }
        }
    };
}

plain_value!(f32, 0);
plain_value!(f64, 1);
plain_value!(i32, 2);
plain_value!(i64, 3);

impl CValue for bool {
    type C = bool;
    type Elem = u64;
    const INDEX: u32 = 4;
    #[inline(always)]
    fn to_c(self, _active: bool) -> bool {
        self
    }
    #[inline(always)]
    fn from_c(c: bool) -> bool {
        c
    }
    fn leaf_values(leaf: &Leaf3<bool>) -> *const u64 {
        leaf.buffer().words().as_ptr()
    }
}

impl CValue for Vec3 {
    type C = oxvdb_vec3f;
    type Elem = oxvdb_vec3f;
    const INDEX: u32 = 5;
    #[inline(always)]
    fn to_c(self, _active: bool) -> oxvdb_vec3f {
        oxvdb_vec3f {
            x: self.x,
            y: self.y,
            z: self.z,
        }
    }
    #[inline(always)]
    fn from_c(c: oxvdb_vec3f) -> Vec3 {
        Vec3::new(c.x, c.y, c.z)
    }
    fn leaf_values(leaf: &Leaf3<Vec3>) -> *const oxvdb_vec3f {
        leaf.buffer().as_ptr().cast()
    }
}

impl CValue for ValueMask {
    type C = bool;
    type Elem = u64;
    const INDEX: u32 = 6;
    #[inline(always)]
    fn to_c(self, active: bool) -> bool {
        active
    }
    #[inline(always)]
    fn from_c(_c: bool) -> ValueMask {
        ValueMask
    }
    fn leaf_values(leaf: &Leaf3<ValueMask>) -> *const u64 {
        leaf.value_mask().words().as_ptr()
    }
    fn leaf_values_raw(_buffer: *mut [ValueMask; 512], mask: *mut u64) -> *mut u64 {
        mask
    }
}

/// Invokes `$m!(suffix, engine type, C value type, leaf element type, description)` once
/// per value type; every per-type family of functions is stamped out through it.
macro_rules! for_each_value_type {
    ($m:ident) => {
        $m!(f32, f32, f32, f32, "`float` values (OpenVDB's FloatGrid)");
        $m!(f64, f64, f64, f64, "`double` values (OpenVDB's DoubleGrid)");
        $m!(i32, i32, i32, i32, "`int32_t` values (OpenVDB's Int32Grid)");
        $m!(i64, i64, i64, i64, "`int64_t` values (OpenVDB's Int64Grid)");
        $m!(bool, bool, bool, u64, "`bool` values (OpenVDB's BoolGrid)");
        $m!(
            vec3f,
            glam::Vec3,
            oxvdb_vec3f,
            oxvdb_vec3f,
            "`oxvdb_vec3f` values (OpenVDB's Vec3SGrid)"
        );
        $m!(
            mask,
            $crate::tree::ValueMask,
            bool,
            u64,
            "active states only (OpenVDB's MaskGrid)"
        );
    };
}
pub(crate) use for_each_value_type;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn affine_round_trip() {
        let a = DAffine3::from_cols_array(&[
            1.0, 0.5, 0.0, 0.0, 2.0, 0.0, 0.3, 0.0, 1.5, 4.0, 5.0, 6.0,
        ]);
        let m = oxvdb_mat34::from(a);
        assert_eq!(m.m[0], [1.0, 0.0, 0.3, 4.0]);
        assert_eq!(m.m[1], [0.5, 2.0, 0.0, 5.0]);
        assert_eq!(DAffine3::from(m), a);
    }
}

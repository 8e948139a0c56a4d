//! Signed 32-bit integer voxel coordinates (OpenVDB's `Coord`).

use std::fmt;
use std::hash::{Hash, Hasher};
use std::ops::{Add, Sub};

/// A voxel coordinate in index space. Ordered lexicographically by x, then y, then z,
/// as OpenVDB orders its root table.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Default)]
#[repr(C)]
pub struct Coord {
    /// x component.
    pub x: i32,
    /// y component.
    pub y: i32,
    /// z component.
    pub z: i32,
}

impl Coord {
    /// The origin (0, 0, 0).
    pub const ZERO: Coord = Coord { x: 0, y: 0, z: 0 };
    /// The smallest representable coordinate.
    pub const MIN: Coord = Coord::splat(i32::MIN);
    /// The largest representable coordinate.
    pub const MAX: Coord = Coord::splat(i32::MAX);

    /// A coordinate from its components.
    #[inline(always)]
    pub const fn new(x: i32, y: i32, z: i32) -> Self {
        Coord { x, y, z }
    }

    /// All three components equal to `v`.
    #[inline(always)]
    pub const fn splat(v: i32) -> Self {
        Coord { x: v, y: v, z: v }
    }

    /// Clears the low `log2` bits of each component: the origin of the aligned cube of
    /// side `1 << log2` that contains this coordinate (rounds towards minus infinity).
    #[inline(always)]
    pub const fn aligned(self, log2: u32) -> Self {
        let m = !((1i64 << log2) - 1) as i32;
        Coord {
            x: self.x & m,
            y: self.y & m,
            z: self.z & m,
        }
    }

    /// Component-wise minimum.
    #[inline]
    pub fn min(self, o: Coord) -> Coord {
        Coord::new(self.x.min(o.x), self.y.min(o.y), self.z.min(o.z))
    }

    /// Component-wise maximum.
    #[inline]
    pub fn max(self, o: Coord) -> Coord {
        Coord::new(self.x.max(o.x), self.y.max(o.y), self.z.max(o.z))
    }

    /// Adds `d` to every component, or `None` if any component leaves the i32 range.
    #[inline]
    pub fn checked_offset(self, dx: i32, dy: i32, dz: i32) -> Option<Coord> {
        Some(Coord::new(
            self.x.checked_add(dx)?,
            self.y.checked_add(dy)?,
            self.z.checked_add(dz)?,
        ))
    }

    /// Adds `(dx, dy, dz)` with wrapping arithmetic (stencils at the i32 limits wrap, as
    /// OpenVDB's `Coord::offsetBy` does).
    #[inline(always)]
    pub fn offset(self, dx: i32, dy: i32, dz: i32) -> Coord {
        Coord::new(
            self.x.wrapping_add(dx),
            self.y.wrapping_add(dy),
            self.z.wrapping_add(dz),
        )
    }

    /// The components as an array.
    #[inline]
    pub const fn to_array(self) -> [i32; 3] {
        [self.x, self.y, self.z]
    }

    /// As a glam integer vector.
    #[inline]
    pub fn to_ivec3(self) -> glam::IVec3 {
        glam::IVec3::new(self.x, self.y, self.z)
    }

    /// As a glam double-precision vector (exact).
    #[inline]
    pub fn to_dvec3(self) -> glam::DVec3 {
        glam::DVec3::new(self.x as f64, self.y as f64, self.z as f64)
    }
}

impl From<[i32; 3]> for Coord {
    fn from(a: [i32; 3]) -> Self {
        Coord::new(a[0], a[1], a[2])
    }
}

impl From<glam::IVec3> for Coord {
    fn from(v: glam::IVec3) -> Self {
        Coord::new(v.x, v.y, v.z)
    }
}

impl Add for Coord {
    type Output = Coord;
    /// Wrapping component-wise addition.
    #[inline(always)]
    fn add(self, o: Coord) -> Coord {
        self.offset(o.x, o.y, o.z)
    }
}

impl Sub for Coord {
    type Output = Coord;
    /// Wrapping component-wise subtraction.
    #[inline(always)]
    fn sub(self, o: Coord) -> Coord {
        Coord::new(
            self.x.wrapping_sub(o.x),
            self.y.wrapping_sub(o.y),
            self.z.wrapping_sub(o.z),
        )
    }
}

impl Hash for Coord {
    /// The spatial hash of Teschner et al. 2003, spread over 64 bits so that hash tables
    /// that take their control bits from the top (hashbrown) distribute too.
    #[inline]
    fn hash<H: Hasher>(&self, state: &mut H) {
        let h = (self.x as u32).wrapping_mul(73_856_093)
            ^ (self.y as u32).wrapping_mul(19_349_663)
            ^ (self.z as u32).wrapping_mul(83_492_791);
        state.write_u64((h as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    }
}

impl fmt::Debug for Coord {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}, {}, {}]", self.x, self.y, self.z)
    }
}

impl fmt::Display for Coord {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

/// A hasher that passes a single `write_u64` through: `Coord` already mixes its bits.
#[derive(Default, Clone, Copy)]
pub struct CoordHasher(u64);

impl Hasher for CoordHasher {
    #[inline]
    fn finish(&self) -> u64 {
        self.0
    }
    #[inline]
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0.rotate_left(8) ^ b as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        }
    }
    #[inline]
    fn write_u64(&mut self, v: u64) {
        self.0 ^= v;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aligned_rounds_down_for_negatives() {
        assert_eq!(Coord::new(-1, 7, 8).aligned(3), Coord::new(-8, 0, 8));
        assert_eq!(
            Coord::new(i32::MIN, i32::MAX, 0).aligned(12),
            Coord::new(i32::MIN, i32::MAX & !4095, 0)
        );
        assert_eq!(Coord::new(5, -5, 100).aligned(0), Coord::new(5, -5, 100));
    }

    #[test]
    fn ordering_is_lexicographic() {
        let mut v = vec![
            Coord::new(1, 0, 0),
            Coord::new(0, 5, 0),
            Coord::new(0, 0, 9),
            Coord::new(-1, 9, 9),
        ];
        v.sort();
        assert_eq!(
            v,
            vec![
                Coord::new(-1, 9, 9),
                Coord::new(0, 0, 9),
                Coord::new(0, 5, 0),
                Coord::new(1, 0, 0)
            ]
        );
    }

    #[test]
    fn checked_offset_detects_overflow() {
        assert_eq!(Coord::MAX.checked_offset(1, 0, 0), None);
        assert_eq!(
            Coord::ZERO.checked_offset(1, -2, 3),
            Some(Coord::new(1, -2, 3))
        );
        assert_eq!(Coord::MAX.offset(1, 0, 0).x, i32::MIN);
    }
}

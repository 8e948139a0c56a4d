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
    /// All 96 bits mixed into all 64: one folded 64x64->128-bit multiply of the packed
    /// components (the mixer of foldhash and wyhash). Root keys are child origins,
    /// multiples of 4096, so a hash whose low bits follow the coordinates' low bits (the
    /// Teschner et al. xor of products) leaves those bits zero for every key, and
    /// hashbrown, which takes the first bucket from the low bits, then probes from one
    /// place for all of them.
    #[inline]
    fn hash<H: Hasher>(&self, state: &mut H) {
        let xy = (self.x as u32 as u64) | ((self.y as u32 as u64) << 32);
        let z = self.z as u32 as u64;
        state.write_u64(folded_multiply(
            xy ^ 0x243F_6A88_85A3_08D3,
            z ^ 0x1319_8A2E_0370_7344,
        ));
    }
}

/// The high and low halves of the 128-bit product of `a` and `b`, xor-ed: every output
/// bit depends on every input bit of both.
#[inline(always)]
fn folded_multiply(a: u64, b: u64) -> u64 {
    let p = (a as u128).wrapping_mul(b as u128);
    (p as u64) ^ ((p >> 64) as u64)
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

/// A hasher that passes a single `write_u64` through: `Coord`'s hash already mixes its
/// bits fully.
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

    /// The first bucket of each of 20,000 root keys (origins of 4096^3 regions, uniform
    /// over [-2^30, 2^30)^3) in a table of 2^15 buckets, taken from the hash's low bits as
    /// hashbrown takes it: no bucket may start more than a handful of probes.
    #[test]
    fn root_keys_spread_over_the_low_bits() {
        use std::hash::BuildHasher;
        let build = std::hash::BuildHasherDefault::<CoordHasher>::default();
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            ((state >> 33) as i32).wrapping_sub(1 << 30)
        };
        let buckets = 1usize << 15;
        let mut load = vec![0u32; buckets];
        for _ in 0..20_000 {
            let key = Coord::new(next(), next(), next()).aligned(12);
            load[build.hash_one(key) as usize & (buckets - 1)] += 1;
        }
        let worst = load.iter().copied().max().unwrap();
        assert!(worst <= 8, "{worst} root keys share one first bucket");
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

//! Inclusive integer bounding boxes (OpenVDB's `CoordBBox`).

use super::Coord;

/// An axis-aligned box of voxels, `min` and `max` both inclusive.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
#[repr(C)]
pub struct CoordBBox {
    /// Smallest corner (inclusive).
    pub min: Coord,
    /// Largest corner (inclusive).
    pub max: Coord,
}

impl CoordBBox {
    /// A box from its inclusive corners.
    #[inline]
    pub const fn new(min: Coord, max: Coord) -> Self {
        CoordBBox { min, max }
    }

    /// The cube of side `dim` whose smallest corner is `origin` (`dim >= 1`).
    #[inline]
    pub fn from_origin_dim(origin: Coord, dim: u32) -> Self {
        let d = (dim - 1) as i32;
        CoordBBox::new(origin, origin.offset(d, d, d))
    }

    /// The box that contains nothing; `expand` grows it from there.
    pub const EMPTY: CoordBBox = CoordBBox {
        min: Coord::MAX,
        max: Coord::MIN,
    };

    /// True if the box holds no voxel (some `min` component exceeds `max`).
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x || self.min.y > self.max.y || self.min.z > self.max.z
    }

    /// True if `c` lies inside the box.
    #[inline]
    pub fn contains(&self, c: Coord) -> bool {
        c.x >= self.min.x
            && c.y >= self.min.y
            && c.z >= self.min.z
            && c.x <= self.max.x
            && c.y <= self.max.y
            && c.z <= self.max.z
    }

    /// True if `other` lies wholly inside this box.
    #[inline]
    pub fn contains_box(&self, other: &CoordBBox) -> bool {
        self.contains(other.min) && self.contains(other.max)
    }

    /// True if the two boxes share at least one voxel.
    #[inline]
    pub fn intersects(&self, o: &CoordBBox) -> bool {
        !self.intersection(o).is_empty()
    }

    /// The voxels common to both boxes (possibly empty).
    #[inline]
    pub fn intersection(&self, o: &CoordBBox) -> CoordBBox {
        CoordBBox::new(self.min.max(o.min), self.max.min(o.max))
    }

    /// Grows the box to contain `c`.
    #[inline]
    pub fn expand(&mut self, c: Coord) {
        self.min = self.min.min(c);
        self.max = self.max.max(c);
    }

    /// Grows the box to contain `o` (an empty `o` changes nothing).
    #[inline]
    pub fn expand_box(&mut self, o: &CoordBBox) {
        if !o.is_empty() {
            self.expand(o.min);
            self.expand(o.max);
        }
    }

    /// Side lengths in voxels (0 for an empty box), as i64 so that full-range boxes fit.
    pub fn dim(&self) -> [i64; 3] {
        if self.is_empty() {
            return [0; 3];
        }
        [
            self.max.x as i64 - self.min.x as i64 + 1,
            self.max.y as i64 - self.min.y as i64 + 1,
            self.max.z as i64 - self.min.z as i64 + 1,
        ]
    }

    /// Number of voxels in the box (u128: the full index space has 2^96 voxels).
    pub fn volume(&self) -> u128 {
        let [a, b, c] = self.dim();
        a as u128 * b as u128 * c as u128
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_and_expand() {
        let mut b = CoordBBox::EMPTY;
        assert!(b.is_empty());
        assert_eq!(b.volume(), 0);
        b.expand(Coord::new(1, 2, 3));
        b.expand(Coord::new(-1, 5, 3));
        assert_eq!(b, CoordBBox::new(Coord::new(-1, 2, 3), Coord::new(1, 5, 3)));
        assert_eq!(b.volume(), 12);
        assert!(b.contains(Coord::new(0, 4, 3)));
        assert!(!b.contains(Coord::new(0, 4, 4)));
    }

    #[test]
    fn full_range_volume() {
        let b = CoordBBox::new(Coord::MIN, Coord::MAX);
        assert_eq!(b.volume(), 1u128 << 96);
        assert_eq!(
            CoordBBox::from_origin_dim(Coord::splat(i32::MAX & !7), 8).max,
            Coord::MAX
        );
    }
}

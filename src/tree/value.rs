//! The value types a tree can hold, and how a leaf stores them.

use std::fmt::Debug;

use glam::Vec3;

use super::mask::Mask;

/// The value type of a topology-only tree (OpenVDB's `ValueMask`): it carries no data, so a
/// voxel is nothing but its active state and leaves store only their `value_mask`.
#[derive(Clone, Copy, PartialEq, Eq, Default, Debug, Hash)]
pub struct ValueMask;

/// A type that voxels and tiles can hold.
pub trait Value: Copy + PartialEq + Default + Debug + Send + Sync + 'static {
    /// How a leaf of `SIZE` voxels (`WORDS` mask words) stores its values: an array, or
    /// bits for `bool` (as OpenVDB does), or nothing for [`ValueMask`].
    type Buffer<const SIZE: usize, const WORDS: usize>: LeafBuffer<Self>;

    /// The name OpenVDB gives the value type ("float", "vec3s", ...).
    const TYPE_NAME: &'static str;

    /// Arithmetic negation; logical not for `bool` (OpenVDB's `math::negative`).
    fn negative(self) -> Self;

    /// Equality within OpenVDB's default tolerance (`math::isApproxEqual`): 1e-8 for reals,
    /// exact for integers and booleans.
    fn is_approx_equal(self, other: Self) -> bool;

    /// The tile value that replaces a node whose values are `values` (a scratch copy the
    /// function may reorder), or `None` if they are not constant within `tolerance`.
    /// Numeric types: `max - min <= tolerance`, tile value the median, as OpenVDB's `prune`.
    fn constant_value(values: &mut [Self], tolerance: Self) -> Option<Self>;
}

/// Dense storage of a leaf's values, indexed by voxel offset.
pub trait LeafBuffer<T>: Clone + PartialEq + Send + Sync {
    /// Every value equal to `v`.
    fn filled(v: T) -> Self;
    /// The value at offset `i`.
    fn get(&self, i: usize) -> T;
    /// Writes the value at offset `i`.
    fn set(&mut self, i: usize, v: T);
    /// The values as a slice, where they are stored one per element (not for `bool`).
    fn as_slice(&self) -> Option<&[T]>;
    /// The values as a mutable slice, where they are stored one per element.
    fn as_mut_slice(&mut self) -> Option<&mut [T]>;
}

impl<T: Copy + PartialEq + Send + Sync, const N: usize> LeafBuffer<T> for [T; N] {
    #[inline(always)]
    fn filled(v: T) -> Self {
        [v; N]
    }
    #[inline(always)]
    fn get(&self, i: usize) -> T {
        self[i]
    }
    #[inline(always)]
    fn set(&mut self, i: usize, v: T) {
        self[i] = v;
    }
    #[inline(always)]
    fn as_slice(&self) -> Option<&[T]> {
        Some(self)
    }
    #[inline(always)]
    fn as_mut_slice(&mut self) -> Option<&mut [T]> {
        Some(self)
    }
}

impl<const W: usize> LeafBuffer<bool> for Mask<W> {
    #[inline(always)]
    fn filled(v: bool) -> Self {
        Mask::filled(v)
    }
    #[inline(always)]
    fn get(&self, i: usize) -> bool {
        self.is_on(i)
    }
    #[inline(always)]
    fn set(&mut self, i: usize, v: bool) {
        Mask::set(self, i, v)
    }
    fn as_slice(&self) -> Option<&[bool]> {
        None
    }
    fn as_mut_slice(&mut self) -> Option<&mut [bool]> {
        None
    }
}

/// `max - min <= tolerance` and the median (element `(n - 1) / 2` in order), for types with
/// a total order given by `cmp`.
fn median_if_within<T: Copy>(
    values: &mut [T],
    cmp: impl Fn(&T, &T) -> std::cmp::Ordering,
    within: impl Fn(T, T) -> bool,
) -> Option<T> {
    let (mut lo, mut hi) = (values[0], values[0]);
    for &v in values.iter() {
        if cmp(&v, &lo).is_lt() {
            lo = v;
        }
        if cmp(&v, &hi).is_gt() {
            hi = v;
        }
    }
    if !within(lo, hi) {
        return None;
    }
    let mid = (values.len() - 1) >> 1;
    Some(*values.select_nth_unstable_by(mid, cmp).1)
}

macro_rules! real_value {
    ($t:ty, $name:literal) => {
        impl Value for $t {
            type Buffer<const SIZE: usize, const WORDS: usize> = [$t; SIZE];
            const TYPE_NAME: &'static str = $name;
            #[inline]
            fn negative(self) -> Self {
                -self
            }
            #[inline]
            fn is_approx_equal(self, other: Self) -> bool {
                // OpenVDB's `!(|a - b| > tol)`: NaN differences compare equal.
                (self - other).abs().partial_cmp(&1e-8) != Some(std::cmp::Ordering::Greater)
            }
            fn constant_value(values: &mut [Self], tolerance: Self) -> Option<Self> {
                median_if_within(values, |a, b| a.total_cmp(b), |lo, hi| hi - lo <= tolerance)
            }
        }
    };
}

macro_rules! int_value {
    ($t:ty, $name:literal) => {
        impl Value for $t {
            type Buffer<const SIZE: usize, const WORDS: usize> = [$t; SIZE];
            const TYPE_NAME: &'static str = $name;
            #[inline]
            fn negative(self) -> Self {
                self.wrapping_neg()
            }
            #[inline]
            fn is_approx_equal(self, other: Self) -> bool {
                self == other
            }
            fn constant_value(values: &mut [Self], tolerance: Self) -> Option<Self> {
                median_if_within(values, Ord::cmp, |lo, hi| {
                    (hi as i128 - lo as i128) <= tolerance as i128
                })
            }
        }
    };
}

real_value!(f32, "float");
real_value!(f64, "double");
int_value!(i32, "int32");
int_value!(i64, "int64");

impl Value for bool {
    type Buffer<const SIZE: usize, const WORDS: usize> = Mask<WORDS>;
    const TYPE_NAME: &'static str = "bool";
    #[inline]
    fn negative(self) -> Self {
        !self
    }
    #[inline]
    fn is_approx_equal(self, other: Self) -> bool {
        self == other
    }
    fn constant_value(values: &mut [Self], _tolerance: Self) -> Option<Self> {
        let first = values[0];
        values.iter().all(|&v| v == first).then_some(first)
    }
}

impl Value for Vec3 {
    type Buffer<const SIZE: usize, const WORDS: usize> = [Vec3; SIZE];
    const TYPE_NAME: &'static str = "vec3s";
    #[inline]
    fn negative(self) -> Self {
        -self
    }
    #[inline]
    fn is_approx_equal(self, other: Self) -> bool {
        !(self - other).abs().cmpgt(Vec3::splat(1e-7)).any()
    }
    fn constant_value(values: &mut [Self], tolerance: Self) -> Option<Self> {
        let lexi = |a: &Vec3, b: &Vec3| {
            a.x.total_cmp(&b.x)
                .then(a.y.total_cmp(&b.y))
                .then(a.z.total_cmp(&b.z))
        };
        let (lo, hi) = values.iter().fold((values[0], values[0]), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
        if (hi - lo).cmpgt(tolerance).any() {
            return None;
        }
        let mid = (values.len() - 1) >> 1;
        Some(*values.select_nth_unstable_by(mid, lexi).1)
    }
}

impl Value for ValueMask {
    type Buffer<const SIZE: usize, const WORDS: usize> = [ValueMask; SIZE];
    const TYPE_NAME: &'static str = "mask";
    #[inline]
    fn negative(self) -> Self {
        self
    }
    #[inline]
    fn is_approx_equal(self, _other: Self) -> bool {
        true
    }
    fn constant_value(_values: &mut [Self], _tolerance: Self) -> Option<Self> {
        Some(ValueMask)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_value_median_and_tolerance() {
        let mut v = [3.0f32, 1.0, 2.0, 2.5];
        assert_eq!(f32::constant_value(&mut v, 2.0), Some(2.0));
        assert_eq!(f32::constant_value(&mut [1.0f32, 4.0], 2.0), None);
        assert_eq!(
            i32::constant_value(&mut [i32::MIN, i32::MAX], i32::MAX),
            None
        );
        assert_eq!(bool::constant_value(&mut [true, true], false), Some(true));
        assert_eq!(bool::constant_value(&mut [true, false], true), None);
        assert_eq!(
            Vec3::constant_value(&mut [Vec3::ONE, Vec3::ONE], Vec3::ZERO),
            Some(Vec3::ONE)
        );
    }

    #[test]
    fn buffers() {
        let mut b = <bool as Value>::Buffer::<512, 8>::filled(false);
        b.set(77, true);
        assert!(b.get(77) && !b.get(76));
        assert!(b.as_slice().is_none());
        assert_eq!(
            std::mem::size_of::<<ValueMask as Value>::Buffer<512, 8>>(),
            0
        );
        assert_eq!(std::mem::size_of::<<bool as Value>::Buffer<512, 8>>(), 64);
    }
}

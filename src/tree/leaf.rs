//! Leaf nodes: a dense `(1 << LOG2)^3` block of voxel values and their `value_mask`.

use std::ptr::NonNull;

use crate::math::{Coord, CoordBBox};

use super::accessor::CacheEnd;
use super::iter::{Block, NodeInfo, ValueFilter};
use super::mask::Mask;
use super::node::{Leaf, Node};
use super::prefetch::prefetch;
use super::value::{LeafBuffer, Value};

/// A leaf of `SIZE = (1 << LOG2)^3` voxels (`WORDS = SIZE / 64` mask words), values stored
/// inline. Stable Rust cannot write `[T; 1 << 3 * LOG2]`, so the derived sizes are
/// parameters checked against `LOG2` at compile time; use [`Leaf3`] for the standard leaf.
#[derive(Clone, PartialEq)]
pub struct LeafNode<T: Value, const LOG2: u32, const SIZE: usize, const WORDS: usize> {
    origin: Coord,
    value_mask: Mask<WORDS>,
    buffer: T::Buffer<SIZE, WORDS>,
}

/// The standard 8^3 leaf of OpenVDB's `Tree4<T, 5, 4, 3>`.
pub type Leaf3<T> = LeafNode<T, 3, 512, 8>;

impl<T: Value, const LOG2: u32, const SIZE: usize, const WORDS: usize>
    LeafNode<T, LOG2, SIZE, WORDS>
{
    const SIZES_AGREE: () = assert!(
        LOG2 >= 2 && LOG2 <= 10 && SIZE == 1 << (3 * LOG2) && WORDS * 64 == SIZE,
        "LeafNode: SIZE must be (1 << LOG2)^3 and WORDS = SIZE / 64"
    );
    const MASK: i32 = (1 << LOG2) - 1;

    /// The leaf's `value_mask` (active voxels).
    #[inline]
    pub fn value_mask(&self) -> &Mask<WORDS> {
        &self.value_mask
    }

    /// The leaf's `value_mask`, mutable.
    #[inline]
    pub fn value_mask_mut(&mut self) -> &mut Mask<WORDS> {
        &mut self.value_mask
    }

    /// The value buffer and the value mask's words of the leaf at `leaf`, made without a
    /// reference, so that they keep `leaf`'s permissions (the C API's inline functions
    /// read, and for a leaf found for writing write, through them).
    ///
    /// # Safety
    /// `leaf` points to a live leaf.
    pub(crate) unsafe fn raw_parts(leaf: NonNull<Self>) -> (*mut T::Buffer<SIZE, WORDS>, *mut u64) {
        let p = leaf.as_ptr();
        // SAFETY: field projections of a pointer to a live leaf (the caller's guarantee);
        // no reference is made. `Mask` is a transparent `[u64; WORDS]`.
        unsafe { (&raw mut (*p).buffer, (&raw mut (*p).value_mask).cast()) }
    }

    /// The value buffer.
    #[inline]
    pub fn buffer(&self) -> &T::Buffer<SIZE, WORDS> {
        &self.buffer
    }

    /// The value buffer, mutable.
    #[inline]
    pub fn buffer_mut(&mut self) -> &mut T::Buffer<SIZE, WORDS> {
        &mut self.buffer
    }

    /// Value and state at `xyz` (inside the leaf).
    #[inline(always)]
    pub fn probe_value(&self, xyz: Coord) -> (T, bool) {
        let i = Self::coord_to_offset(xyz);
        (self.buffer.get(i), self.value_mask.is_on(i))
    }

    /// Value at `xyz` (inside the leaf).
    #[inline(always)]
    pub fn get_value(&self, xyz: Coord) -> T {
        self.buffer.get(Self::coord_to_offset(xyz))
    }
}

impl<T: Value, const LOG2: u32, const SIZE: usize, const WORDS: usize> Node
    for LeafNode<T, LOG2, SIZE, WORDS>
{
    type Value = T;
    type Leaf = Self;
    type Below = CacheEnd<Self>;

    const LOG2: u32 = LOG2;
    const TOTAL_LOG2: u32 = LOG2;
    const LEVEL: u32 = 0;

    fn new_filled(xyz: Coord, value: T, active: bool) -> Self {
        let () = Self::SIZES_AGREE;
        LeafNode {
            origin: xyz.aligned(LOG2),
            value_mask: Mask::filled(active),
            buffer: LeafBuffer::filled(value),
        }
    }

    #[inline(always)]
    fn origin(&self) -> Coord {
        self.origin
    }

    #[inline(always)]
    fn probe_cached(&self, xyz: Coord, _below: &mut CacheEnd<Self>) -> (T, bool) {
        self.probe_value(xyz)
    }

    #[inline(always)]
    fn modify_cached<F: FnOnce(&mut T, &mut bool)>(
        &mut self,
        xyz: Coord,
        f: F,
        _below: &mut CacheEnd<Self>,
    ) {
        let i = Self::coord_to_offset(xyz);
        let mut v = self.buffer.get(i);
        let mut on = self.value_mask.is_on(i);
        f(&mut v, &mut on);
        self.buffer.set(i, v);
        self.value_mask.set(i, on);
    }

    #[inline(always)]
    fn touch_leaf_cached(&mut self, _xyz: Coord, _below: &mut CacheEnd<Self>) {}

    #[inline(always)]
    fn touch_leaf(&mut self, _xyz: Coord) -> &mut Self {
        self
    }

    #[inline(always)]
    fn probe_leaf_cached(&self, _xyz: Coord, _below: &mut CacheEnd<Self>) -> Option<&Self> {
        Some(self)
    }

    fn add_tile(&mut self, _level: u32, xyz: Coord, value: T, active: bool) {
        self.modify_cached(
            xyz,
            |v, on| (*v, *on) = (value, active),
            &mut CacheEnd::default(),
        );
    }

    fn fill(&mut self, bbox: &CoordBBox, value: T, active: bool) {
        for x in bbox.min.x..=bbox.max.x {
            for y in bbox.min.y..=bbox.max.y {
                for z in bbox.min.z..=bbox.max.z {
                    let i = Self::coord_to_offset(Coord::new(x, y, z));
                    self.buffer.set(i, value);
                    self.value_mask.set(i, active);
                }
            }
        }
    }

    fn prune(&mut self, _tolerance: T) {}

    fn constant(&self, tolerance: T) -> Option<(T, bool)> {
        let active = if self.value_mask.is_all_on() {
            true
        } else if self.value_mask.is_all_off() {
            false
        } else {
            return None;
        };
        let mut scratch: [T; SIZE] = std::array::from_fn(|i| self.buffer.get(i));
        T::constant_value(&mut scratch, tolerance).map(|v| (v, active))
    }

    fn voxelize_active_tiles(&mut self) {}

    fn reset_background(&mut self, old: T, new: T) {
        for i in 0..SIZE {
            if !self.value_mask.is_on(i) {
                let v = self.buffer.get(i);
                if v.is_approx_equal(old) {
                    self.buffer.set(i, new);
                } else if v.is_approx_equal(old.negative()) {
                    self.buffer.set(i, new.negative());
                }
            }
        }
    }

    #[inline]
    fn active_voxel_count(&self) -> u64 {
        self.value_mask.count_on() as u64
    }

    #[inline(always)]
    fn prefetch_masks(&self) {
        prefetch(self.value_mask.words().as_ptr());
    }

    fn node_counts(&self, counts: &mut [u64]) {
        counts[0] += 1;
    }

    fn expand_active_bbox(&self, bbox: &mut CoordBBox) {
        if self.value_mask.is_all_on() {
            bbox.expand_box(&CoordBBox::from_origin_dim(self.origin, Self::DIM));
        } else {
            for i in self.value_mask.iter_on() {
                bbox.expand(self.offset_to_coord(i));
            }
        }
    }

    fn mem_usage(&self) -> usize {
        std::mem::size_of::<Self>()
    }

    fn is_inactive(&self) -> bool {
        self.value_mask.is_all_off()
    }

    fn same_as(&self, other: &Self) -> bool {
        self == other
    }

    fn blocks(&self, _tiles: Option<ValueFilter>) -> impl Iterator<Item = Block<'_, Self>> {
        std::iter::once(Block::Leaf(self))
    }

    fn leaves_mut(&mut self) -> impl Iterator<Item = &mut Self> {
        std::iter::once(self)
    }

    fn nodes(&self) -> impl Iterator<Item = NodeInfo> {
        std::iter::once(NodeInfo {
            level: 0,
            origin: self.origin,
            dim: Self::DIM,
        })
    }
}

impl<T: Value, const LOG2: u32, const SIZE: usize, const WORDS: usize> Leaf
    for LeafNode<T, LOG2, SIZE, WORDS>
{
    const SIZE: usize = SIZE;

    #[inline(always)]
    fn coord_to_offset(xyz: Coord) -> usize {
        let m = Self::MASK;
        ((((xyz.x & m) as usize) << (2 * LOG2))
            | (((xyz.y & m) as usize) << LOG2)
            | ((xyz.z & m) as usize))
            & (SIZE - 1)
    }

    #[inline(always)]
    fn offset_to_coord(&self, offset: usize) -> Coord {
        let m = Self::MASK as usize;
        self.origin.offset(
            (offset >> (2 * LOG2)) as i32,
            ((offset >> LOG2) & m) as i32,
            (offset & m) as i32,
        )
    }

    #[inline(always)]
    fn value_mask_words(&self) -> &[u64] {
        self.value_mask.words()
    }

    #[inline(always)]
    fn value_mask_words_mut(&mut self) -> &mut [u64] {
        self.value_mask.words_mut()
    }

    #[inline(always)]
    fn value_at(&self, offset: usize) -> T {
        self.buffer.get(offset)
    }

    #[inline(always)]
    fn set_value_at(&mut self, offset: usize, value: T) {
        self.buffer.set(offset, value)
    }

    #[inline(always)]
    fn is_on_at(&self, offset: usize) -> bool {
        self.value_mask.is_on(offset)
    }

    #[inline(always)]
    fn set_active_at(&mut self, offset: usize, on: bool) {
        self.value_mask.set(offset, on)
    }

    #[inline(always)]
    fn values_slice(&self) -> Option<&[T]> {
        self.buffer.as_slice()
    }

    #[inline(always)]
    fn values_slice_mut(&mut self) -> Option<&mut [T]> {
        self.buffer.as_mut_slice()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_are_x_major() {
        assert_eq!(Leaf3::<f32>::coord_to_offset(Coord::new(0, 0, 1)), 1);
        assert_eq!(Leaf3::<f32>::coord_to_offset(Coord::new(0, 1, 0)), 8);
        assert_eq!(Leaf3::<f32>::coord_to_offset(Coord::new(1, 0, 0)), 64);
        assert_eq!(Leaf3::<f32>::coord_to_offset(Coord::new(-1, -1, -1)), 511);
        let leaf = Leaf3::<f32>::new_filled(Coord::new(-3, 9, 17), 0.0, false);
        assert_eq!(leaf.origin(), Coord::new(-8, 8, 16));
        for i in 0..512 {
            assert_eq!(Leaf3::<f32>::coord_to_offset(leaf.offset_to_coord(i)), i);
        }
    }

    #[test]
    fn modify_fill_constant() {
        let mut leaf = Leaf3::<i32>::new_filled(Coord::ZERO, 5, false);
        assert_eq!(leaf.constant(0), Some((5, false)));
        leaf.modify_cached(
            Coord::new(1, 2, 3),
            |v, on| (*v, *on) = (7, true),
            &mut CacheEnd::default(),
        );
        assert_eq!(leaf.probe_value(Coord::new(1, 2, 3)), (7, true));
        assert_eq!(leaf.active_voxel_count(), 1);
        assert_eq!(leaf.constant(0), None);
        let mut bb = CoordBBox::EMPTY;
        leaf.expand_active_bbox(&mut bb);
        assert_eq!(bb, CoordBBox::new(Coord::new(1, 2, 3), Coord::new(1, 2, 3)));
        leaf.fill(&CoordBBox::new(Coord::ZERO, Coord::splat(7)), 9, true);
        assert_eq!(leaf.constant(0), Some((9, true)));
        assert_eq!(leaf.voxels(ValueFilter::On).count(), 512);
        assert_eq!(leaf.voxels(ValueFilter::Off).count(), 0);
    }

    #[test]
    fn bool_leaf_is_bits() {
        assert_eq!(std::mem::size_of::<Leaf3<bool>>(), 2 * 64 + 16);
        let mut leaf = Leaf3::<bool>::new_filled(Coord::ZERO, false, false);
        leaf.set_value_at(100, true);
        assert!(leaf.value_at(100) && !leaf.is_on_at(100));
        leaf.reset_background(false, true);
        assert!(!leaf.value_at(100) && leaf.value_at(0));
    }

    #[test]
    fn other_leaf_size() {
        type L4 = LeafNode<f32, 4, 4096, 64>;
        let leaf = L4::new_filled(Coord::new(17, -1, 0), 1.0, true);
        assert_eq!(leaf.origin(), Coord::new(16, -16, 0));
        assert_eq!(L4::coord_to_offset(Coord::new(1, 0, 0)), 256);
        assert_eq!(leaf.active_voxel_count(), 4096);
    }
}

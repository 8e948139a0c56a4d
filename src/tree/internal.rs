//! Internal nodes: `(1 << LOG2)^3` slots, each a child node or a tile, with a
//! `child_mask` (slot holds a child) and a `value_mask` (slot holds an active tile).

use std::ops::{Index, IndexMut};
use std::ptr::NonNull;

use rayon::prelude::*;

use crate::math::{Coord, CoordBBox};

use super::accessor::Level;
use super::iter::{Block, Either, NodeInfo, ValueFilter, ValueItem};
use super::mask::{BitIter, Mask};
use super::node::Node;
use super::value::Value;

/// An internal node over children `C`, `LOG2` slots per axis (`WORDS = 8^LOG2 / 64`).
/// Slots are x-major: `offset = (ix << 2*LOG2) | (iy << LOG2) | iz`, as in OpenVDB.
///
/// Children hang off one 64-pointer table per word of `child_mask`, allocated with the
/// word's first child and freed with its last: the child of slot `i` is
/// `children[i / 64][i % 64]`. A new child is one pointer write (nothing moves), a lookup
/// two loads, and a node costs `size_of::<T>()` per slot for tiles, 8 bytes per word and
/// 512 bytes per word that holds children. Every slot has a tile value, meaningful only
/// while the slot holds no child; `value_mask` is kept off for child slots.
#[derive(Clone)]
pub struct InternalNode<C: Node, const LOG2: u32, const WORDS: usize> {
    origin: Coord,
    child_mask: Mask<WORDS>,
    value_mask: Mask<WORDS>,
    children: [Option<Box<ChildWord<C>>>; WORDS],
    tiles: Tiles<C::Value, WORDS>,
}

/// The tile values of an internal node, one per slot, grouped by mask word as the child
/// pointers are: a slot index splits into word and bit, so indexing needs no run-time
/// bounds check (and the accessor fast paths, which read tiles, cannot panic).
#[derive(Clone)]
struct Tiles<T, const WORDS: usize>(Box<[[T; 64]; WORDS]>);

impl<T: Copy, const WORDS: usize> Tiles<T, WORDS> {
    /// `value` in every slot.
    fn filled(value: T) -> Self {
        Self::from_fn(|_| value)
    }

    /// `f(i)` in slot `i`.
    fn from_fn(mut f: impl FnMut(usize) -> T) -> Self {
        let words: Box<[[T; 64]]> = (0..WORDS)
            .map(|w| std::array::from_fn(|b| f(w * 64 + b)))
            .collect();
        match words.try_into() {
            Ok(words) => Tiles(words),
            Err(_) => unreachable!("WORDS words were collected"),
        }
    }

    /// Every slot's value, in slot order.
    fn as_slice(&self) -> &[T] {
        self.0.as_flattened()
    }
}

impl<T, const WORDS: usize> Index<usize> for Tiles<T, WORDS> {
    type Output = T;
    #[inline(always)]
    fn index(&self, i: usize) -> &T {
        &self.0[i >> 6][i & 63]
    }
}

impl<T, const WORDS: usize> IndexMut<usize> for Tiles<T, WORDS> {
    #[inline(always)]
    fn index_mut(&mut self, i: usize) -> &mut T {
        &mut self.0[i >> 6][i & 63]
    }
}

/// The child pointers of the 64 slots of one `child_mask` word.
type ChildWord<C> = [Option<Box<C>>; 64];

fn empty_word<C>() -> Box<ChildWord<C>> {
    Box::new(std::array::from_fn(|_| None))
}

impl<C: Node, const LOG2: u32, const WORDS: usize> InternalNode<C, LOG2, WORDS> {
    /// Number of slots.
    pub const SIZE: usize = WORDS * 64;
    const SIZES_AGREE: () = assert!(
        LOG2 >= 2 && WORDS * 64 == 1 << (3 * LOG2) && LOG2 + C::TOTAL_LOG2 <= 30,
        "InternalNode: WORDS must be 8^LOG2 / 64 and the node must span at most 2^30"
    );

    /// The slot that contains `xyz` (which must lie inside the node).
    #[inline(always)]
    pub fn coord_to_offset(xyz: Coord) -> usize {
        let m = (1i32 << Self::TOTAL_LOG2) - 1;
        let c = C::TOTAL_LOG2;
        let ix = ((xyz.x & m) >> c) as usize;
        let iy = ((xyz.y & m) >> c) as usize;
        let iz = ((xyz.z & m) >> c) as usize;
        ((ix << (2 * LOG2)) | (iy << LOG2) | iz) & (Self::SIZE - 1)
    }

    /// Origin of the child region at slot `i`.
    #[inline]
    pub fn offset_to_origin(&self, i: usize) -> Coord {
        let m = (1usize << LOG2) - 1;
        let c = C::TOTAL_LOG2;
        let ix = ((i >> (2 * LOG2)) << c) as i32;
        let iy = (((i >> LOG2) & m) << c) as i32;
        let iz = ((i & m) << c) as i32;
        self.origin.offset(ix, iy, iz)
    }

    /// The child mask's words, the value mask's words and the tile values (in slot
    /// order) of `node`, as raw pointers for reading (the C API shows a cached node to the
    /// header's inline functions).
    ///
    /// # Safety
    /// `node` points to a live node.
    pub(crate) unsafe fn raw_parts(
        node: NonNull<Self>,
    ) -> (*const u64, *const u64, *const C::Value) {
        let p = node.as_ptr();
        // SAFETY: field projections of a pointer to a live node (the caller's guarantee);
        // `Mask` is a transparent `[u64; WORDS]`, and the tiles are one boxed array.
        unsafe {
            (
                (&raw const (*p).child_mask).cast(),
                (&raw const (*p).value_mask).cast(),
                (*p).tiles.0.as_ptr().cast(),
            )
        }
    }

    /// Which slots hold a child.
    pub fn child_mask(&self) -> &Mask<WORDS> {
        &self.child_mask
    }

    /// Which tile slots are active.
    pub fn value_mask(&self) -> &Mask<WORDS> {
        &self.value_mask
    }

    /// The child at slot `i`, if any.
    #[inline(always)]
    pub fn child(&self, i: usize) -> Option<&C> {
        if !self.child_mask.is_on(i) {
            return None;
        }
        self.children[i >> 6].as_ref()?[i & 63].as_deref()
    }

    /// The child at slot `i`, if any, mutable.
    #[inline(always)]
    pub(crate) fn child_mut(&mut self, i: usize) -> Option<&mut C> {
        if !self.child_mask.is_on(i) {
            return None;
        }
        self.children[i >> 6].as_mut()?[i & 63].as_deref_mut()
    }

    /// The tile value and state at slot `i` (meaningless while the slot holds a child).
    pub fn tile(&self, i: usize) -> (C::Value, bool) {
        (self.tiles[i], self.value_mask.is_on(i))
    }

    /// The children in slot order.
    pub fn children(&self) -> impl Iterator<Item = &C> {
        self.children
            .iter()
            .flatten()
            .flat_map(|word| word.iter().flatten().map(|c| &**c))
    }

    /// The children in slot order, mutable (tools recurse into them in parallel).
    pub(crate) fn children_mut(&mut self) -> impl Iterator<Item = &mut C> {
        self.children
            .iter_mut()
            .flatten()
            .flat_map(|word| word.iter_mut().flatten().map(|c| &mut **c))
    }

    /// Puts `child` (whose origin must be slot `i`'s) into slot `i`, returning the child
    /// it replaces, if any.
    pub(crate) fn set_child(&mut self, i: usize, child: Box<C>) -> Option<Box<C>> {
        debug_assert_eq!(child.origin(), self.offset_to_origin(i));
        self.child_mask.set_on(i);
        self.value_mask.set_off(i);
        self.children[i >> 6].get_or_insert_with(empty_word)[i & 63].replace(child)
    }

    /// The child at slot `i`, created from the tile there if the slot holds none.
    pub(crate) fn child_or_split(&mut self, i: usize) -> &mut C {
        let origin = self.offset_to_origin(i);
        let was_child = self.child_mask.is_on(i);
        let (tiles, child_mask, value_mask) =
            (&self.tiles, &mut self.child_mask, &mut self.value_mask);
        let mut split = || {
            let child = C::new_filled(origin, tiles[i], value_mask.is_on(i));
            child_mask.set_on(i);
            value_mask.set_off(i);
            Box::new(child)
        };
        let slot = &mut self.children[i >> 6].get_or_insert_with(empty_word)[i & 63];
        if !was_child {
            // A slot whose mask bit is off holds no child, so it is written without being
            // read: a random insert would otherwise wait on a cache miss for the old `None`.
            debug_assert!(slot.is_none());
            std::mem::forget(slot.replace(split()));
        }
        slot.get_or_insert_with(split)
    }

    /// Makes slot `i` a tile holding `value` and `active`, returning the child that
    /// was there, if any; its word's pointer table goes with the word's last child.
    pub(crate) fn take_child(&mut self, i: usize, value: C::Value, active: bool) -> Option<Box<C>> {
        let w = i >> 6;
        let child = if self.child_mask.is_on(i) {
            self.child_mask.set_off(i);
            let child = self.children[w]
                .as_mut()
                .and_then(|word| word[i & 63].take());
            if self.child_mask.words()[w] == 0 {
                self.children[w] = None;
            }
            child
        } else {
            None
        };
        self.tiles[i] = value;
        self.value_mask.set(i, active);
        child
    }

    /// Makes slot `i` a tile, dropping any child there.
    pub(crate) fn set_tile(&mut self, i: usize, value: C::Value, active: bool) {
        drop(self.take_child(i, value, active));
    }

    /// A node from its parts, as a file stores them: `tiles` holds a value for every slot
    /// (`SIZE` of them), `children` one node per set bit of `child_mask`, in slot order,
    /// each at its slot's origin. Value bits of child slots are cleared. Crate-internal:
    /// the `.vdb` reader checks these conditions before calling.
    pub(crate) fn from_parts(
        origin: Coord,
        child_mask: Mask<WORDS>,
        mut value_mask: Mask<WORDS>,
        tiles: &[C::Value],
        children: Vec<Box<C>>,
    ) -> Self {
        let () = Self::SIZES_AGREE;
        debug_assert_eq!(tiles.len(), Self::SIZE);
        debug_assert_eq!(children.len(), child_mask.count_on() as usize);
        for (v, c) in value_mask.words_mut().iter_mut().zip(child_mask.words()) {
            *v &= !c;
        }
        let mut children = children.into_iter();
        let children = std::array::from_fn(|w| {
            let bits = child_mask.words()[w];
            (bits != 0).then(|| {
                let mut word = empty_word();
                for b in BitIter::new(1, move |_| bits) {
                    word[b] = children.next();
                }
                word
            })
        });
        InternalNode {
            origin: origin.aligned(Self::TOTAL_LOG2),
            child_mask,
            value_mask,
            children,
            tiles: Tiles::from_fn(|i| tiles[i]),
        }
    }

    /// The region of slot `i`.
    fn slot_bbox(&self, i: usize) -> CoordBBox {
        CoordBBox::from_origin_dim(self.offset_to_origin(i), C::DIM)
    }
}

impl<C: Node, const LOG2: u32, const WORDS: usize> Node for InternalNode<C, LOG2, WORDS> {
    type Value = C::Value;
    type Leaf = C::Leaf;
    type Below = Level<C, C::Below>;

    const LOG2: u32 = LOG2;
    const TOTAL_LOG2: u32 = LOG2 + C::TOTAL_LOG2;
    const LEVEL: u32 = C::LEVEL + 1;

    fn new_filled(xyz: Coord, value: C::Value, active: bool) -> Self {
        let () = Self::SIZES_AGREE;
        InternalNode {
            origin: xyz.aligned(Self::TOTAL_LOG2),
            child_mask: Mask::OFF,
            value_mask: Mask::filled(active),
            children: std::array::from_fn(|_| None),
            tiles: Tiles::filled(value),
        }
    }

    #[inline(always)]
    fn origin(&self) -> Coord {
        self.origin
    }

    #[inline(always)]
    fn probe_cached(&self, xyz: Coord, below: &mut Self::Below) -> (C::Value, bool) {
        let i = Self::coord_to_offset(xyz);
        match self.child(i) {
            Some(child) => {
                below.record(child);
                child.probe_cached(xyz, below.below_mut())
            }
            None => (self.tiles[i], self.value_mask.is_on(i)),
        }
    }

    #[inline(always)]
    fn modify_cached<F: FnOnce(&mut C::Value, &mut bool)>(
        &mut self,
        xyz: Coord,
        f: F,
        below: &mut Self::Below,
    ) {
        let i = Self::coord_to_offset(xyz);
        if let Some(child) = self.child_mut(i) {
            child.modify_cached(xyz, f, below.below_mut());
            below.record_mut(child);
            return;
        }
        let (old, was_on) = (self.tiles[i], self.value_mask.is_on(i));
        let (mut value, mut on) = (old, was_on);
        f(&mut value, &mut on);
        if value == old && on == was_on {
            return;
        }
        let child = self.child_or_split(i);
        child.modify_cached(xyz, |v, s| (*v, *s) = (value, on), below.below_mut());
        below.record_mut(child);
    }

    fn touch_leaf_cached(&mut self, xyz: Coord, below: &mut Self::Below) {
        let child = self.child_or_split(Self::coord_to_offset(xyz));
        child.touch_leaf_cached(xyz, below.below_mut());
        below.record_mut(child);
    }

    fn touch_leaf(&mut self, xyz: Coord) -> &mut C::Leaf {
        self.child_or_split(Self::coord_to_offset(xyz))
            .touch_leaf(xyz)
    }

    #[inline]
    fn probe_leaf_cached(&self, xyz: Coord, below: &mut Self::Below) -> Option<&C::Leaf> {
        let child = self.child(Self::coord_to_offset(xyz))?;
        below.record(child);
        child.probe_leaf_cached(xyz, below.below_mut())
    }

    fn add_tile(&mut self, level: u32, xyz: Coord, value: C::Value, active: bool) {
        let i = Self::coord_to_offset(xyz);
        if level >= Self::LEVEL {
            self.set_tile(i, value, active);
        } else {
            self.child_or_split(i).add_tile(level, xyz, value, active);
        }
    }

    fn fill(&mut self, bbox: &CoordBBox, value: C::Value, active: bool) {
        let c = C::TOTAL_LOG2;
        let lo = bbox.min - self.origin;
        let hi = bbox.max - self.origin;
        for ix in (lo.x >> c)..=(hi.x >> c) {
            for iy in (lo.y >> c)..=(hi.y >> c) {
                for iz in (lo.z >> c)..=(hi.z >> c) {
                    let i = ((ix as usize) << (2 * LOG2)) | ((iy as usize) << LOG2) | iz as usize;
                    let region = self.slot_bbox(i);
                    let part = region.intersection(bbox);
                    if part == region {
                        self.set_tile(i, value, active);
                    } else {
                        self.child_or_split(i).fill(&part, value, active);
                    }
                }
            }
        }
    }

    fn prune(&mut self, tolerance: C::Value) {
        for w in 0..WORDS {
            let bits = self.child_mask.words()[w];
            for i in BitIter::new(1, move |_| bits).map(|b| w * 64 + b) {
                let Some(child) = self.child_mut(i) else {
                    continue;
                };
                child.prune(tolerance);
                if let Some((value, active)) = child.constant(tolerance) {
                    self.set_tile(i, value, active);
                }
            }
        }
    }

    fn constant(&self, tolerance: C::Value) -> Option<(C::Value, bool)> {
        if !self.child_mask.is_all_off() {
            return None;
        }
        let active = if self.value_mask.is_all_on() {
            true
        } else if self.value_mask.is_all_off() {
            false
        } else {
            return None;
        };
        let mut scratch = self.tiles.as_slice().to_vec();
        C::Value::constant_value(&mut scratch, tolerance).map(|v| (v, active))
    }

    fn voxelize_active_tiles(&mut self) {
        let active: Vec<usize> = self.value_mask.iter_on().collect();
        for i in active {
            self.child_or_split(i);
        }
        for child in self.children_mut() {
            child.voxelize_active_tiles();
        }
    }

    fn reset_background(&mut self, old: C::Value, new: C::Value) {
        for child in self.children_mut() {
            child.reset_background(old, new);
        }
        let (cm, vm) = (self.child_mask.words(), self.value_mask.words());
        for i in BitIter::new(WORDS, |w| !(cm[w] | vm[w])) {
            let v = self.tiles[i];
            if v.is_approx_equal(old) {
                self.tiles[i] = new;
            } else if v.is_approx_equal(old.negative()) {
                self.tiles[i] = new.negative();
            }
        }
    }

    fn active_voxel_count(&self) -> u64 {
        let tiles = self.value_mask.count_on() as u64 * (C::DIM as u64).pow(3);
        let children: u64 = if C::LEVEL == 0 {
            // Leaves lie scattered over the heap: each word's leaves are asked for before
            // any is counted, so their masks load in parallel rather than one miss at a time.
            let count_word = |word: &ChildWord<C>| {
                word.iter().flatten().for_each(|c| c.prefetch_masks());
                word.iter()
                    .flatten()
                    .map(|c| c.active_voxel_count())
                    .sum::<u64>()
            };
            self.children.iter().flatten().map(|w| count_word(w)).sum()
        } else {
            // One task per internal child, as OpenVDB counts in parallel; a node with few
            // children counts them on this thread, since a task costs more than a small
            // subtree's count (and small trees, most calls, stay off the thread pool).
            let children: Vec<&C> = self.children().collect();
            if children.len() < 16 {
                children.into_iter().map(C::active_voxel_count).sum()
            } else {
                children.into_par_iter().map(C::active_voxel_count).sum()
            }
        };
        tiles + children
    }

    fn node_counts(&self, counts: &mut [u64]) {
        counts[Self::LEVEL as usize] += 1;
        for child in self.children() {
            child.node_counts(counts);
        }
    }

    fn expand_active_bbox(&self, bbox: &mut CoordBBox) {
        for i in self.value_mask.iter_on() {
            bbox.expand_box(&self.slot_bbox(i));
        }
        for child in self.children() {
            child.expand_active_bbox(bbox);
        }
    }

    fn mem_usage(&self) -> usize {
        std::mem::size_of::<Self>()
            + self.children.iter().flatten().count() * std::mem::size_of::<ChildWord<C>>()
            + std::mem::size_of_val(self.tiles.as_slice())
            + self.children().map(|c| c.mem_usage()).sum::<usize>()
    }

    fn is_inactive(&self) -> bool {
        self.value_mask.is_all_off() && self.children().all(|c| c.is_inactive())
    }

    fn same_as(&self, other: &Self) -> bool {
        let (cm, ocm) = (self.child_mask.words(), other.child_mask.words());
        self.origin == other.origin
            && self.child_mask == other.child_mask
            && self.value_mask == other.value_mask
            && self
                .children()
                .zip(other.children())
                .all(|(a, b)| a.same_as(b))
            && BitIter::new(WORDS, |w| !(cm[w] | ocm[w])).all(|i| self.tiles[i] == other.tiles[i])
    }

    fn leaves_mut(&mut self) -> impl Iterator<Item = &mut C::Leaf> {
        self.children_mut().flat_map(|c| c.leaves_mut())
    }

    fn blocks(&self, tiles: Option<ValueFilter>) -> impl Iterator<Item = Block<'_, C::Leaf>> {
        let (cm, vm) = (self.child_mask.words(), self.value_mask.words());
        let select = move |w: usize| cm[w] | tiles.map_or(0, |f| f.select(vm[w]) & !cm[w]);
        BitIter::new(WORDS, select).flat_map(move |i| match self.child(i) {
            Some(child) => Either::Left(child.blocks(tiles)),
            None => Either::Right(std::iter::once(Block::Tile(ValueItem {
                coord: self.offset_to_origin(i),
                value: self.tiles[i],
                active: self.value_mask.is_on(i),
                level: Self::LEVEL,
                dim: C::DIM,
            }))),
        })
    }

    fn nodes(&self) -> impl Iterator<Item = NodeInfo> {
        let me = NodeInfo {
            level: Self::LEVEL,
            origin: self.origin,
            dim: Self::DIM,
        };
        std::iter::once(me).chain(self.children().flat_map(|c| c.nodes()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::leaf::Leaf3;

    type Lower = InternalNode<Leaf3<f32>, 4, 64>;

    #[test]
    fn offsets_and_origins() {
        let n = Lower::new_filled(Coord::new(-1, 0, 130), 0.0, false);
        assert_eq!(n.origin(), Coord::new(-128, 0, 128));
        assert_eq!(Lower::coord_to_offset(Coord::new(0, 0, 8)), 1);
        assert_eq!(Lower::coord_to_offset(Coord::new(0, 8, 0)), 16);
        assert_eq!(Lower::coord_to_offset(Coord::new(8, 0, 0)), 256);
        for i in [0, 1, 17, 300, 4095] {
            assert_eq!(Lower::coord_to_offset(n.offset_to_origin(i)), i);
        }
    }

    #[test]
    fn split_only_on_change_then_prune() {
        let mut n = Lower::new_filled(Coord::ZERO, 1.0, false);
        let mut cache = Default::default();
        n.modify_cached(Coord::new(3, 3, 3), |v, _| *v = 1.0, &mut cache);
        assert!(n.child_mask().is_all_off());
        n.modify_cached(
            Coord::new(3, 3, 3),
            |v, on| (*v, *on) = (2.0, true),
            &mut cache,
        );
        assert!(n.child_mask().is_on(0) && !n.value_mask().is_on(0));
        assert_eq!(n.probe_cached(Coord::new(3, 3, 3), &mut cache), (2.0, true));
        assert_eq!(
            n.probe_cached(Coord::new(3, 3, 4), &mut cache),
            (1.0, false)
        );
        assert_eq!(n.active_voxel_count(), 1);
        n.modify_cached(
            Coord::new(3, 3, 3),
            |v, on| (*v, *on) = (1.0, false),
            &mut cache,
        );
        n.prune(0.0);
        assert!(n.child_mask().is_all_off());
        assert_eq!(n.constant(0.0), Some((1.0, false)));
    }

    #[test]
    fn fill_writes_tiles_for_whole_slots() {
        let mut n = Lower::new_filled(Coord::ZERO, 0.0, false);
        n.fill(
            &CoordBBox::new(Coord::new(0, 0, 0), Coord::new(15, 7, 8)),
            3.0,
            true,
        );
        assert_eq!(n.active_voxel_count(), 16 * 8 * 9);
        let mut counts = [0u64; 2];
        n.node_counts(&mut counts);
        assert_eq!(counts, [2, 1]);
        assert!(n.value_mask().is_on(0) && n.value_mask().is_on(256));
        let tiles = n
            .blocks(Some(ValueFilter::On))
            .filter(|b| matches!(b, Block::Tile(t) if t.level == 1))
            .count();
        assert_eq!(tiles, 2);
        let mut bb = CoordBBox::EMPTY;
        n.expand_active_bbox(&mut bb);
        assert_eq!(bb, CoordBBox::new(Coord::ZERO, Coord::new(15, 7, 8)));
    }
}

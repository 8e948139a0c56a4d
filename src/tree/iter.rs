//! Iterator items and helpers: values (voxels and tiles), nodes, and the on/off/all filter.

use crate::math::{Coord, CoordBBox};

use super::node::Leaf;

/// Which values an iteration visits (OpenVDB's ValueOn / ValueOff / ValueAll iterators).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum ValueFilter {
    /// Active voxels and active tiles.
    On,
    /// Inactive voxels and inactive tiles.
    Off,
    /// Every voxel and tile.
    All,
}

impl ValueFilter {
    /// Selects, from a word of state bits, the bits this filter visits.
    #[inline(always)]
    pub(crate) fn select(self, state_word: u64) -> u64 {
        match self {
            ValueFilter::On => state_word,
            ValueFilter::Off => !state_word,
            ValueFilter::All => !0,
        }
    }
}

/// One value of the tree: a voxel (`level == 0`, `dim == 1`) or a tile standing for a cube
/// of `dim^3` voxels whose smallest corner is `coord`.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct ValueItem<T> {
    /// The voxel, or the tile's origin.
    pub coord: Coord,
    /// The value.
    pub value: T,
    /// The active state.
    pub active: bool,
    /// 0 for a voxel; for a tile, the level of the node that holds it (root tiles: the
    /// tree depth - 1, as OpenVDB's `getLevel`).
    pub level: u32,
    /// Side length of the cube the value covers.
    pub dim: u32,
}

impl<T> ValueItem<T> {
    /// The voxels the value covers.
    pub fn bbox(&self) -> CoordBBox {
        CoordBBox::from_origin_dim(self.coord, self.dim)
    }

    /// Number of voxels the value covers.
    pub fn voxel_count(&self) -> u64 {
        (self.dim as u64).pow(3)
    }
}

/// A node met by node iteration.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct NodeInfo {
    /// Level of the node (0 = leaf).
    pub level: u32,
    /// Smallest voxel of the node.
    pub origin: Coord,
    /// Side length in voxels.
    pub dim: u32,
}

/// What node iteration yields at leaf granularity: a leaf, or a tile.
#[derive(Clone, Copy, Debug)]
pub enum Block<'a, L: Leaf> {
    /// A leaf node.
    Leaf(&'a L),
    /// A tile of an internal or root node.
    Tile(ValueItem<L::Value>),
}

impl<'a, L: Leaf> Block<'a, L> {
    /// The leaf, if the block is one.
    #[inline(always)]
    pub fn leaf(self) -> Option<&'a L> {
        match self {
            Block::Leaf(leaf) => Some(leaf),
            Block::Tile(_) => None,
        }
    }
}

/// One of two iterator types, itself an iterator (lets a slot yield a tile or a subtree).
pub(crate) enum Either<A, B> {
    /// The first kind.
    Left(A),
    /// The second kind.
    Right(B),
}

impl<T, A: Iterator<Item = T>, B: Iterator<Item = T>> Iterator for Either<A, B> {
    type Item = T;
    #[inline(always)]
    fn next(&mut self) -> Option<T> {
        match self {
            Either::Left(a) => a.next(),
            Either::Right(b) => b.next(),
        }
    }

    #[inline]
    fn fold<Acc, G: FnMut(Acc, T) -> Acc>(self, init: Acc, g: G) -> Acc {
        match self {
            Either::Left(a) => a.fold(init, g),
            Either::Right(b) => b.fold(init, g),
        }
    }
}

/// Blocks of a node walk taken one ahead: the leaf of the next block is prefetched while
/// the current one is used (leaves lie scattered over the heap; prefetching the next one
/// made value iteration about 20 % faster).
pub(crate) struct Prefetched<'a, L: Leaf, B> {
    blocks: B,
    after: Option<Block<'a, L>>,
}

impl<'a, L: Leaf, B: Iterator<Item = Block<'a, L>>> Prefetched<'a, L, B> {
    /// `blocks`, taken one ahead.
    pub(crate) fn new(mut blocks: B) -> Self {
        let after = blocks.next();
        Prefetched { blocks, after }
    }
}

impl<'a, L: Leaf, B: Iterator<Item = Block<'a, L>>> Iterator for Prefetched<'a, L, B> {
    type Item = Block<'a, L>;

    #[inline(always)]
    fn next(&mut self) -> Option<Block<'a, L>> {
        let block = self.after.take()?;
        self.after = self.blocks.next();
        if let Some(Block::Leaf(leaf)) = self.after {
            leaf.prefetch();
        }
        Some(block)
    }
}

/// The voxels of one leaf selected by a filter, in offset order: mask words walked by
/// `trailing_zeros` in a flat loop, so `next` and folds cost a few instructions a voxel.
#[derive(Clone)]
pub struct LeafVoxels<'a, L: Leaf> {
    leaf: &'a L,
    filter: ValueFilter,
    /// The next mask word to load.
    word: usize,
    /// The offset of bit 0 of `bits`.
    base: usize,
    /// The selected bits of the current word not yet visited.
    bits: u64,
}

impl<'a, L: Leaf> LeafVoxels<'a, L> {
    /// The voxels of `leaf` that `filter` selects.
    #[inline(always)]
    pub fn new(leaf: &'a L, filter: ValueFilter) -> Self {
        LeafVoxels {
            leaf,
            filter,
            word: 0,
            base: 0,
            bits: 0,
        }
    }

    /// The item for the voxel at `offset`; its state follows from the filter but for All.
    #[inline(always)]
    fn item(&self, offset: usize) -> ValueItem<L::Value> {
        // `offset` is below SIZE (a mask bit); the mask, a no-op, shows it to the compiler,
        // which then reads the buffer without a bounds check and its panic path (the C
        // API's `_next` fast path must not be able to panic).
        let offset = offset & (L::SIZE - 1);
        ValueItem {
            coord: self.leaf.offset_to_coord(offset),
            value: self.leaf.value_at(offset),
            active: match self.filter {
                ValueFilter::On => true,
                ValueFilter::Off => false,
                ValueFilter::All => self.leaf.is_on_at(offset),
            },
            level: 0,
            dim: 1,
        }
    }
}

impl<L: Leaf> LeafVoxels<'_, L> {
    /// Calls `f` on up to `n` next voxels; returns how many of the `n` the leaf left
    /// unvisited (0 unless it ended first).
    #[inline(always)]
    fn take_each(&mut self, mut n: usize, f: &mut impl FnMut(ValueItem<L::Value>)) -> usize {
        let words = self.leaf.value_mask_words();
        loop {
            while self.bits != 0 {
                if n == 0 {
                    return 0;
                }
                let offset = self.base + self.bits.trailing_zeros() as usize;
                self.bits &= self.bits - 1;
                f(self.item(offset));
                n -= 1;
            }
            let Some(&w) = words.get(self.word) else {
                return n;
            };
            self.bits = self.filter.select(w);
            self.base = self.word << 6;
            self.word += 1;
        }
    }
}

impl<L: Leaf> Iterator for LeafVoxels<'_, L> {
    type Item = ValueItem<L::Value>;

    #[inline(always)]
    fn next(&mut self) -> Option<Self::Item> {
        let words = self.leaf.value_mask_words();
        while self.bits == 0 {
            let w = *words.get(self.word)?;
            self.bits = self.filter.select(w);
            self.base = self.word << 6;
            self.word += 1;
        }
        let offset = self.base + self.bits.trailing_zeros() as usize;
        self.bits &= self.bits - 1;
        Some(self.item(offset))
    }

    #[inline]
    fn fold<A, F: FnMut(A, Self::Item) -> A>(mut self, init: A, mut f: F) -> A {
        let words = self.leaf.value_mask_words();
        let mut acc = init;
        loop {
            while self.bits != 0 {
                let offset = self.base + self.bits.trailing_zeros() as usize;
                self.bits &= self.bits - 1;
                acc = f(acc, self.item(offset));
            }
            let Some(&w) = words.get(self.word) else {
                return acc;
            };
            self.bits = self.filter.select(w);
            self.base = self.word << 6;
            self.word += 1;
        }
    }
}

/// Value iteration over a tree (OpenVDB's ValueOn/Off/All iterators): the blocks of the
/// node walk, each leaf expanded into its [`LeafVoxels`], each tile one item.
pub struct ValueIter<'a, L: Leaf, B> {
    blocks: Prefetched<'a, L, B>,
    filter: ValueFilter,
    /// The leaf being walked, if any.
    leaf: Option<LeafVoxels<'a, L>>,
}

impl<'a, L: Leaf, B: Iterator<Item = Block<'a, L>>> ValueIter<'a, L, B> {
    /// The values `filter` selects in `blocks`, which the node walk made with the same
    /// filter (it passes the tiles that filter selects).
    pub(crate) fn new(blocks: B, filter: ValueFilter) -> Self {
        ValueIter {
            blocks: Prefetched::new(blocks),
            filter,
            leaf: None,
        }
    }
}

/// A node walk's blocks behind a virtual call per block (see [`Tree::iter_values_dyn`]).
///
/// [`Tree::iter_values_dyn`]: crate::tree::Tree::iter_values_dyn
pub(crate) type BoxedBlocks<'a, L> = Box<dyn Iterator<Item = Block<'a, L>> + 'a>;

impl<'a, L: Leaf, B: Iterator<Item = Block<'a, L>>> ValueIter<'a, L, B> {
    /// The next voxel of the leaf being walked, if it has one left: a step that needs no
    /// node walk and cannot fail (the C API's `_next` fast path). `None` tells nothing of
    /// the end; [`Iterator::next`] goes on from where this stopped.
    #[inline(always)]
    pub(crate) fn next_in_leaf(&mut self) -> Option<ValueItem<L::Value>> {
        self.leaf.as_mut()?.next()
    }

    /// The first item after the current leaf: `next`'s walk on through the blocks.
    #[inline(never)]
    fn next_block_item(&mut self) -> Option<ValueItem<L::Value>> {
        loop {
            if let Some(voxels) = &mut self.leaf {
                if let Some(item) = voxels.next() {
                    return Some(item);
                }
                self.leaf = None;
            }
            match self.blocks.next()? {
                Block::Leaf(leaf) => self.leaf = Some(LeafVoxels::new(leaf, self.filter)),
                Block::Tile(tile) => return Some(tile),
            }
        }
    }

    /// Calls `f` on up to `n` next items and returns how many it visited: what
    /// `by_ref().take(n).for_each(f)` does, but in the leaves' flat loops, where that
    /// calls `next` per item (the C API fills its chunks with it).
    #[inline(always)]
    pub fn take_each(&mut self, n: usize, mut f: impl FnMut(ValueItem<L::Value>)) -> usize {
        let mut left = n;
        while left > 0 {
            if let Some(voxels) = &mut self.leaf {
                left = voxels.take_each(left, &mut f);
                if left == 0 {
                    break;
                }
                self.leaf = None;
            }
            match self.blocks.next() {
                None => break,
                Some(Block::Leaf(leaf)) => self.leaf = Some(LeafVoxels::new(leaf, self.filter)),
                Some(Block::Tile(tile)) => {
                    f(tile);
                    left -= 1;
                }
            }
        }
        n - left
    }
}

impl<'a, L: Leaf, B: Iterator<Item = Block<'a, L>>> Iterator for ValueIter<'a, L, B> {
    type Item = ValueItem<L::Value>;

    /// The step inside a leaf is inlined into the caller's loop; walking on to the next
    /// block is a call, once per leaf or tile.
    #[inline(always)]
    fn next(&mut self) -> Option<Self::Item> {
        match self.next_in_leaf() {
            Some(item) => Some(item),
            None => self.next_block_item(),
        }
    }

    #[inline]
    fn fold<A, F: FnMut(A, Self::Item) -> A>(mut self, init: A, mut f: F) -> A {
        let mut acc = match self.leaf.take() {
            Some(voxels) => voxels.fold(init, &mut f),
            None => init,
        };
        for block in self.blocks {
            acc = match block {
                Block::Leaf(leaf) => LeafVoxels::new(leaf, self.filter).fold(acc, &mut f),
                Block::Tile(tile) => f(acc, tile),
            };
        }
        acc
    }
}

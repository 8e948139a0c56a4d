//! Iterator items and helpers: values (voxels and tiles), nodes, and the on/off/all filter.

use crate::math::{Coord, CoordBBox};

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
pub enum Block<'a, L: crate::tree::Leaf> {
    /// A leaf node.
    Leaf(&'a L),
    /// A tile of an internal or root node.
    Tile(ValueItem<L::Value>),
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

//! The working store of the conversion: leaves of distances with their closest-primitive
//! indices, keyed by origin (OpenVDB keeps a distance tree and an index tree with the same
//! leaves; one store keeps them together and one value mask serves both).

use std::collections::HashMap;
use std::hash::BuildHasherDefault;

use crate::math::Coord;
use crate::math::coord::CoordHasher;
use crate::tree::{Leaf, Leaf3, Node};

use super::super::level_set::LevelSetValue;

/// Voxels along a leaf edge.
pub(super) const DIM: i32 = 8;
/// Voxels in a leaf.
pub(super) const SIZE: usize = 512;
/// The index of no primitive (OpenVDB's `Int32(util::INVALID_IDX)`).
pub(super) const NO_PRIM: i32 = -1;

/// OpenVDB's `util::COORD_OFFSETS`: the 6 face, 12 edge and 8 corner neighbours, in its
/// order (some of its checks depend on it).
pub(super) const NEIGHBOURS: [(i32, i32, i32); 26] = [
    (1, 0, 0),
    (-1, 0, 0),
    (0, 1, 0),
    (0, -1, 0),
    (0, 0, 1),
    (0, 0, -1),
    (1, 0, -1),
    (-1, 0, -1),
    (1, 0, 1),
    (-1, 0, 1),
    (1, 1, 0),
    (-1, 1, 0),
    (1, -1, 0),
    (-1, -1, 0),
    (0, -1, 1),
    (0, -1, -1),
    (0, 1, 1),
    (0, 1, -1),
    (-1, -1, -1),
    (-1, -1, 1),
    (1, -1, 1),
    (1, -1, -1),
    (-1, 1, -1),
    (-1, 1, 1),
    (1, 1, 1),
    (1, 1, -1),
];

/// `c` moved by neighbour offset `d`.
#[inline(always)]
pub(super) fn step(c: Coord, d: (i32, i32, i32)) -> Coord {
    Coord::new(c.x + d.0, c.y + d.1, c.z + d.2)
}

/// The offset of `c` in its leaf (x-major, as OpenVDB).
#[inline(always)]
pub(super) fn offset(c: Coord) -> usize {
    (((c.x & 7) << 6) | ((c.y & 7) << 3) | (c.z & 7)) as usize
}

/// The origin of the leaf holding `c`.
#[inline(always)]
pub(super) fn leaf_origin(c: Coord) -> Coord {
    c.aligned(3)
}

/// The coordinate of offset `i` in the leaf at `origin`.
#[inline(always)]
pub(super) fn coord_at(origin: Coord, i: usize) -> Coord {
    let i = i as i32;
    Coord::new(
        origin.x + (i >> 6),
        origin.y + ((i >> 3) & 7),
        origin.z + (i & 7),
    )
}

/// The value of voxels no primitive reached: larger than any squared distance a mesh
/// within the index range can give (OpenVDB uses the type's largest value; every such
/// value is overwritten before the end, so only its order matters).
#[inline(always)]
pub(super) fn far<T: LevelSetValue>() -> T {
    T::from_f32(f32::MAX)
}

/// A hash map keyed by coordinates.
pub(super) type CoordMap<V> = HashMap<Coord, V, BuildHasherDefault<CoordHasher>>;

/// One leaf of distances (its value mask marks the active voxels) and the index of each
/// voxel's closest primitive.
#[derive(Clone)]
pub(super) struct Block<T: LevelSetValue> {
    pub(super) dist: Leaf3<T>,
    pub(super) prim: [i32; SIZE],
}

impl<T: LevelSetValue> Block<T> {
    /// An inactive leaf at `origin`, every distance `fill`, no primitive.
    pub(super) fn new(origin: Coord, fill: T) -> Box<Self> {
        Box::new(Block {
            dist: Leaf3::new_filled(origin, fill, false),
            prim: [NO_PRIM; SIZE],
        })
    }

    #[inline(always)]
    pub(super) fn origin(&self) -> Coord {
        self.dist.origin()
    }

    #[inline(always)]
    pub(super) fn value(&self, i: usize) -> T {
        self.dist.value_at(i)
    }

    #[inline(always)]
    pub(super) fn set(&mut self, i: usize, v: T) {
        self.dist.set_value_at(i, v)
    }

    #[inline(always)]
    pub(super) fn is_on(&self, i: usize) -> bool {
        self.dist.is_on_at(i)
    }

    /// The offsets of the active voxels, ascending.
    pub(super) fn active(&self) -> impl Iterator<Item = usize> + '_ {
        self.dist.value_mask().iter_on()
    }
}

/// The leaves of the conversion, in a vector (for parallel passes) with an index by
/// origin.
pub(super) struct Blocks<T: LevelSetValue> {
    pub(super) list: Vec<Box<Block<T>>>,
    index: CoordMap<usize>,
}

impl<T: LevelSetValue> Blocks<T> {
    /// The store of `blocks`, sorted by origin so that every later pass sees one order.
    pub(super) fn new(mut list: Vec<Box<Block<T>>>) -> Self {
        list.sort_unstable_by_key(|b| b.origin().to_array());
        let index = list
            .iter()
            .enumerate()
            .map(|(i, b)| (b.origin(), i))
            .collect();
        Blocks { list, index }
    }

    /// The position in `list` of the leaf at `origin`.
    #[inline]
    pub(super) fn find(&self, origin: Coord) -> Option<usize> {
        self.index.get(&origin).copied()
    }

    #[inline]
    pub(super) fn get(&self, origin: Coord) -> Option<&Block<T>> {
        self.find(origin).map(|i| &*self.list[i])
    }

    /// Value and state at `c`, `None` where no leaf holds it.
    #[inline]
    pub(super) fn probe(&self, c: Coord) -> Option<(T, bool)> {
        let b = self.get(leaf_origin(c))?;
        let i = offset(c);
        Some((b.value(i), b.is_on(i)))
    }

    /// Replaces the leaf at its origin, or adds it.
    pub(super) fn put(&mut self, block: Box<Block<T>>) {
        match self.find(block.origin()) {
            Some(i) => self.list[i] = block,
            None => {
                self.index.insert(block.origin(), self.list.len());
                self.list.push(block);
            }
        }
    }

    /// Drops the leaves without active voxels (OpenVDB's `pruneInactive` of both trees).
    pub(super) fn drop_inactive(&mut self) {
        let list = std::mem::take(&mut self.list);
        *self = Blocks::new(
            list.into_iter()
                .filter(|b| !b.dist.value_mask().is_all_off())
                .collect(),
        );
    }

    pub(super) fn active_voxel_count(&self) -> u64 {
        self.list
            .iter()
            .map(|b| b.dist.value_mask().count_on() as u64)
            .sum()
    }
}

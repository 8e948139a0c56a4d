//! The tree (OpenVDB's `Tree`) and the grid (tree, transform and name).

use rayon::prelude::*;

use crate::math::{Coord, CoordBBox, Transform};

use super::accessor::{ReadAccessor, TreeCache, WriteAccessor};
use super::internal::InternalNode;
use super::iter::{Block, BoxedBlocks, NodeInfo, Prefetched, ValueFilter, ValueIter};
use super::leaf::Leaf3;
use super::metadata::MetaMap;
use super::node::Node;
use super::root::{RootNode, RootSlot, TreeError};
use super::write::ValueWrite;

/// The lower internal node of the standard tree: 16^3 slots of 8^3 leaves (128^3 voxels).
pub type Lower<T> = InternalNode<Leaf3<T>, 4, 64>;
/// The upper internal node of the standard tree: 32^3 slots of lower nodes (4096^3 voxels).
pub type Upper<T> = InternalNode<Lower<T>, 5, 512>;
/// The standard [5,4,3] tree, OpenVDB's `Tree4<T, 5, 4, 3>`.
pub type Tree543<T> = Tree<Upper<T>>;
/// A [6,5,4,3] tree: each root child spans 262144^3 voxels.
pub type Tree6543<T> = Tree<InternalNode<Upper<T>, 6, 4096>>;

/// A sparse volume: a root table over children `C` (the upper internal nodes).
#[derive(Clone, Debug)]
pub struct Tree<C: Node> {
    root: RootNode<C>,
}

impl<C: Node> PartialEq for Tree<C> {
    /// Structural equality: same background, nodes, tiles, values and states.
    fn eq(&self, other: &Self) -> bool {
        self.root.same_as(&other.root)
    }
}

impl<C: Node> ValueWrite for Tree<C> {
    type Value = C::Value;

    #[inline]
    fn modify_value_and_state<F: FnOnce(&mut C::Value, &mut bool)>(&mut self, xyz: Coord, f: F) {
        self.root
            .modify_cached(xyz, f, &mut TreeCache::<C>::default());
    }
}

impl<C: Node> Tree<C> {
    /// Levels in the tree, root included (4 for [5,4,3]).
    pub const DEPTH: u32 = C::LEVEL + 2;

    /// An empty tree whose every value is `background`, inactive.
    pub fn new(background: C::Value) -> Self {
        Tree {
            root: RootNode::new(background),
        }
    }

    /// The root node.
    pub fn root(&self) -> &RootNode<C> {
        &self.root
    }

    /// The root node, mutable. Crate-internal: the C API's accessors keep their own
    /// [`TreeCache`] across calls and walk the root with it (`modify_cached`,
    /// `touch_leaf_cached`); everything else changes the tree through its methods.
    pub(crate) fn root_mut(&mut self) -> &mut RootNode<C> {
        &mut self.root
    }

    /// The value of every coordinate not covered by a node or tile.
    pub fn background(&self) -> C::Value {
        self.root.background()
    }

    /// Changes the background; inactive values approximately equal to the old background
    /// (or its negative) become the new one (or its negative), as in OpenVDB.
    pub fn set_background(&mut self, background: C::Value) {
        self.root.set_background(background);
    }

    /// Value and active state at `xyz`.
    #[inline]
    pub fn probe_value(&self, xyz: Coord) -> (C::Value, bool) {
        self.root.probe_cached(xyz, &mut TreeCache::<C>::default())
    }

    /// Value at `xyz`.
    #[inline]
    pub fn get_value(&self, xyz: Coord) -> C::Value {
        self.probe_value(xyz).0
    }

    /// Whether the voxel at `xyz` is active.
    #[inline]
    pub fn is_value_on(&self, xyz: Coord) -> bool {
        self.probe_value(xyz).1
    }

    /// The leaf containing `xyz`, if there is one.
    pub fn probe_leaf(&self, xyz: Coord) -> Option<&C::Leaf> {
        self.root
            .probe_leaf_cached(xyz, &mut TreeCache::<C>::default())
    }

    /// The leaf containing `xyz`, created (filled from the tile in its place) if missing.
    pub fn touch_leaf(&mut self, xyz: Coord) -> &mut C::Leaf {
        self.root.touch_leaf(xyz)
    }

    /// Writes a tile at `level` covering `xyz`: 0 is one voxel, 1 a leaf-sized tile, up to
    /// `DEPTH - 1` for a root tile. Whatever was there is replaced.
    pub fn add_tile(
        &mut self,
        level: u32,
        xyz: Coord,
        value: C::Value,
        active: bool,
    ) -> Result<(), TreeError> {
        self.root.add_tile(level, xyz, value, active)
    }

    /// Sets every voxel in `bbox` to `value` and `active`, as tiles wherever the box
    /// covers whole nodes (OpenVDB's `fill`).
    pub fn fill(
        &mut self,
        bbox: &CoordBBox,
        value: C::Value,
        active: bool,
    ) -> Result<(), TreeError> {
        self.root.fill(bbox, value, active)
    }

    /// Removes every node and tile; the background stays.
    pub fn clear(&mut self) {
        self.root.clear();
    }

    /// Replaces nodes whose values are constant within `tolerance` (with one state) by
    /// tiles whose value is the nodes' median, and drops inactive background root tiles.
    pub fn prune(&mut self, tolerance: C::Value) {
        self.root.prune(tolerance);
    }

    /// Replaces every active tile by leaves of active voxels.
    pub fn voxelize_active_tiles(&mut self) {
        self.root.voxelize_active_tiles();
    }

    /// Number of active voxels, tiles counted by their extent.
    pub fn active_voxel_count(&self) -> u64 {
        self.root.active_voxel_count()
    }

    /// Number of nodes at each level below the root: `[leaves, lower, upper, ...]`.
    pub fn node_counts(&self) -> Vec<u64> {
        let mut counts = vec![0; C::LEVEL as usize + 1];
        self.root.node_counts(&mut counts);
        counts
    }

    /// True if the tree holds no node and no tile but inactive background root tiles
    /// (OpenVDB's `Tree::empty`).
    pub fn is_empty(&self) -> bool {
        self.root.is_empty()
    }

    /// Number of leaf nodes.
    pub fn leaf_count(&self) -> u64 {
        self.leaves().count() as u64
    }

    /// The smallest box containing every active voxel and active tile, if any is active.
    pub fn active_bbox(&self) -> Option<CoordBBox> {
        let mut bbox = CoordBBox::EMPTY;
        self.root.expand_active_bbox(&mut bbox);
        (!bbox.is_empty()).then_some(bbox)
    }

    /// The box of whole nodes holding active values: every leaf with an active voxel and
    /// every active tile, each counted by its full extent (OpenVDB's
    /// `evalActiveBoundingBox(bbox, false)`, the bounds ray intersectors clip to).
    pub fn active_node_bbox(&self) -> Option<CoordBBox> {
        let mut bbox = CoordBBox::EMPTY;
        for block in self.root.blocks(Some(ValueFilter::On)) {
            match block {
                Block::Leaf(leaf) if !leaf.is_inactive() => {
                    bbox.expand_box(&CoordBBox::from_origin_dim(leaf.origin(), C::Leaf::DIM))
                }
                Block::Leaf(_) => {}
                Block::Tile(tile) => bbox.expand_box(&tile.bbox()),
            }
        }
        (!bbox.is_empty()).then_some(bbox)
    }

    /// Bytes of memory the tree uses.
    pub fn mem_usage(&self) -> usize {
        self.root.mem_usage()
    }

    /// A cached read accessor; many can exist at once, one per thread.
    pub fn read_accessor(&self) -> ReadAccessor<'_, C> {
        ReadAccessor::new(&self.root)
    }

    /// A cached write accessor, holding the tree exclusively.
    pub fn write_accessor(&mut self) -> WriteAccessor<'_, C> {
        WriteAccessor::new(&mut self.root)
    }

    /// Voxels and tiles selected by `filter`, root entries in key order, each subtree in
    /// storage order.
    pub fn iter_values(
        &self,
        filter: ValueFilter,
    ) -> ValueIter<'_, C::Leaf, impl Iterator<Item = Block<'_, C::Leaf>>> {
        ValueIter::new(self.root.blocks(Some(filter)), filter)
    }

    /// [`Tree::iter_values`] with the node walk behind one virtual call per block: a type
    /// that can be named, for the C API's iterators to hold.
    pub(crate) fn iter_values_dyn(
        &self,
        filter: ValueFilter,
    ) -> ValueIter<'_, C::Leaf, BoxedBlocks<'_, C::Leaf>> {
        ValueIter::new(Box::new(self.root.blocks(Some(filter))), filter)
    }

    /// Active voxels and active tiles.
    pub fn iter_value_on(
        &self,
    ) -> ValueIter<'_, C::Leaf, impl Iterator<Item = Block<'_, C::Leaf>>> {
        self.iter_values(ValueFilter::On)
    }

    /// Inactive voxels and inactive tiles (not the background outside them).
    pub fn iter_value_off(
        &self,
    ) -> ValueIter<'_, C::Leaf, impl Iterator<Item = Block<'_, C::Leaf>>> {
        self.iter_values(ValueFilter::Off)
    }

    /// Every voxel and tile.
    pub fn iter_value_all(
        &self,
    ) -> ValueIter<'_, C::Leaf, impl Iterator<Item = Block<'_, C::Leaf>>> {
        self.iter_values(ValueFilter::All)
    }

    /// Leaves in order.
    pub fn leaves(&self) -> impl Iterator<Item = &C::Leaf> {
        Prefetched::new(self.root.blocks(None)).filter_map(Block::leaf)
    }

    /// Leaves in order, mutable.
    pub fn leaves_mut(&mut self) -> impl Iterator<Item = &mut C::Leaf> {
        self.root.leaves_mut()
    }

    /// Every node below the root, parents before children.
    pub fn nodes(&self) -> impl Iterator<Item = NodeInfo> {
        self.root.nodes()
    }

    /// The nodes at one level (0 = leaves).
    pub fn nodes_at(&self, level: u32) -> impl Iterator<Item = NodeInfo> {
        self.nodes().filter(move |n| n.level == level)
    }

    /// The leaves as a rayon parallel iterator (OpenVDB's `LeafManager`).
    pub fn par_leaves(&self) -> impl IndexedParallelIterator<Item = &C::Leaf> {
        // Not `leaves`: collecting reads no leaf, so nothing is worth prefetching.
        let leaves: Vec<_> = self.root.blocks(None).filter_map(Block::leaf).collect();
        leaves.into_par_iter()
    }

    /// The leaves as a mutable rayon parallel iterator.
    pub fn par_leaves_mut(&mut self) -> impl IndexedParallelIterator<Item = &mut C::Leaf> {
        self.leaves_mut().collect::<Vec<_>>().into_par_iter()
    }
}

impl<T: super::value::Value> Tree543<T> {
    /// A tree of `lowers` (lower internal nodes at distinct origins), each put under an
    /// upper node of inactive `background` tiles: how tools assemble the nodes they
    /// built in parallel.
    pub(crate) fn from_lowers(
        background: T,
        lowers: impl IntoIterator<Item = Box<Lower<T>>>,
    ) -> Self {
        let mut uppers: std::collections::BTreeMap<Coord, Box<Upper<T>>> = Default::default();
        for lower in lowers {
            let origin = lower.origin();
            let key = origin.aligned(Upper::<T>::TOTAL_LOG2);
            let upper = uppers
                .entry(key)
                .or_insert_with(|| Box::new(Upper::<T>::new_filled(key, background, false)));
            upper.set_child(Upper::<T>::coord_to_offset(origin), lower);
        }
        let mut tree = Tree543::<T>::new(background);
        for (key, upper) in uppers {
            tree.root.insert_slot(key, RootSlot::Child(upper));
        }
        tree
    }
}

/// A grid: a tree with its index-to-world transform and a name (OpenVDB's `Grid`).
#[derive(Clone, Debug, PartialEq)]
pub struct Grid<T: super::value::Value, C: Node<Value = T> = Upper<T>> {
    /// The voxels.
    pub tree: Tree<C>,
    /// Index space to world space.
    pub transform: Transform,
    /// The grid's name.
    pub name: String,
    /// The grid's metadata (OpenVDB's `MetaMap` of a grid: `class`, `creator`, ...).
    pub metadata: MetaMap,
}

impl<T: super::value::Value, C: Node<Value = T>> Grid<T, C> {
    /// An empty grid with identity transform and no name.
    pub fn new(background: T) -> Self {
        Grid {
            tree: Tree::new(background),
            transform: Transform::IDENTITY,
            name: String::new(),
            metadata: MetaMap::new(),
        }
    }
}

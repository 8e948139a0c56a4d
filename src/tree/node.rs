//! The interface every tree level implements: leaves, internal nodes of any branching,
//! and (through them) the root. Operations recurse level by level at compile time.

use crate::math::{Coord, CoordBBox};

use super::accessor::{CacheChain, CacheEnd};
use super::iter::{Block, LeafVoxels, NodeInfo, ValueFilter};
use super::prefetch::prefetch;
use super::value::Value;

/// A node of a VDB tree: a cube of `1 << TOTAL_LOG2` voxels per side at a fixed level.
///
/// Methods named `*_cached` record every child they descend into in `below`, the
/// accessor cache of the levels under this node, so that later lookups can start there.
pub trait Node: Sized + Clone + Send + Sync {
    /// The value type of voxels and tiles.
    type Value: Value;
    /// The leaf type at the bottom of this subtree.
    type Leaf: Leaf<Value = Self::Value>;
    /// Accessor cache of the levels below this node ([`CacheEnd`] for a leaf).
    type Below: CacheChain<Value = Self::Value, Leaf = Self::Leaf>;

    /// Log2 of the number of child slots along each axis.
    const LOG2: u32;
    /// Log2 of the side length in voxels.
    const TOTAL_LOG2: u32;
    /// 0 for leaves, one more per level above.
    const LEVEL: u32;
    /// Side length in voxels.
    const DIM: u32 = 1 << Self::TOTAL_LOG2;

    /// A node whose every value is `value` with state `active`, at the origin of the cube
    /// that contains `xyz`.
    fn new_filled(xyz: Coord, value: Self::Value, active: bool) -> Self;

    /// The coordinate of the node's smallest voxel.
    fn origin(&self) -> Coord;

    /// Value and active state at `xyz` (which must lie inside the node).
    fn probe_cached(&self, xyz: Coord, below: &mut Self::Below) -> (Self::Value, bool);

    /// Applies `f` to the value and state at `xyz`. A tile is split into a child only if
    /// `f` changes its value or state.
    fn modify_cached<F: FnOnce(&mut Self::Value, &mut bool)>(
        &mut self,
        xyz: Coord,
        f: F,
        below: &mut Self::Below,
    );

    /// Creates the leaf that contains `xyz` if missing (from the tile in its place) and
    /// records the path to it in `below`.
    fn touch_leaf_cached(&mut self, xyz: Coord, below: &mut Self::Below);

    /// The leaf that contains `xyz`, created (from the tile in its place) if missing.
    fn touch_leaf(&mut self, xyz: Coord) -> &mut Self::Leaf;

    /// The leaf that contains `xyz`, if there is one.
    fn probe_leaf_cached(&self, xyz: Coord, below: &mut Self::Below) -> Option<&Self::Leaf>;

    /// Writes a tile at `level` (0 = a single voxel) covering `xyz`, replacing whatever
    /// is there; `level` must not exceed this node's `LEVEL - 1` (checked by the caller).
    fn add_tile(&mut self, level: u32, xyz: Coord, value: Self::Value, active: bool);

    /// Sets every voxel of `bbox` (inside this node) to `value` and `active`, writing
    /// tiles where the box covers whole child slots.
    fn fill(&mut self, bbox: &CoordBBox, value: Self::Value, active: bool);

    /// Replaces constant children (within `tolerance`) by tiles, bottom-up.
    fn prune(&mut self, tolerance: Self::Value);

    /// The single (value, state) this node could be replaced by, if it has no children and
    /// its values are constant within `tolerance` with one state.
    fn constant(&self, tolerance: Self::Value) -> Option<(Self::Value, bool)>;

    /// Replaces every active tile by child nodes down to leaves with active voxels.
    fn voxelize_active_tiles(&mut self);

    /// Rewrites inactive values approximately equal to `old` (or to `-old`) as `new` (`-new`).
    fn reset_background(&mut self, old: Self::Value, new: Self::Value);

    /// Active voxels, each tile counted by its extent.
    fn active_voxel_count(&self) -> u64;

    /// Starts loading the node's masks into the cache, for walks over scattered nodes.
    #[inline(always)]
    fn prefetch_masks(&self) {
        prefetch(std::ptr::from_ref(self));
    }

    /// Adds one to `counts[level]` for this node and every node below it.
    fn node_counts(&self, counts: &mut [u64]);

    /// Grows `bbox` to contain every active voxel and active tile.
    fn expand_active_bbox(&self, bbox: &mut CoordBBox);

    /// Bytes used by this node and everything it owns.
    fn mem_usage(&self) -> usize;

    /// True if this node and everything below it is inactive.
    fn is_inactive(&self) -> bool;

    /// Structural equality: same children, tiles, values and states.
    fn same_as(&self, other: &Self) -> bool;

    /// The leaves under this node and, if `tiles` is given, the tiles it selects, in
    /// storage order: the per-leaf granularity that value iteration flattens once.
    fn blocks(&self, tiles: Option<ValueFilter>) -> impl Iterator<Item = Block<'_, Self::Leaf>>;

    /// The leaves under this node in storage order, mutable.
    fn leaves_mut(&mut self) -> impl Iterator<Item = &mut Self::Leaf>;

    /// This node and every node below it, parents before children.
    fn nodes(&self) -> impl Iterator<Item = NodeInfo>;
}

/// The leaf level: a dense block of voxels with a `value_mask`.
pub trait Leaf: Node<Leaf = Self, Below = CacheEnd<Self>> {
    /// Voxels per leaf.
    const SIZE: usize;

    /// Offset of `xyz` in the leaf's buffer (x-major, as OpenVDB).
    fn coord_to_offset(xyz: Coord) -> usize;

    /// The voxel at `offset` in this leaf.
    fn offset_to_coord(&self, offset: usize) -> Coord;

    /// The words of the leaf's `value_mask` (bit `i` = voxel at offset `i` active).
    fn value_mask_words(&self) -> &[u64];

    /// The words of the leaf's `value_mask`, mutable.
    fn value_mask_words_mut(&mut self) -> &mut [u64];

    /// Value at a buffer offset.
    fn value_at(&self, offset: usize) -> Self::Value;

    /// Writes the value at a buffer offset (state unchanged).
    fn set_value_at(&mut self, offset: usize, value: Self::Value);

    /// Active state at a buffer offset.
    fn is_on_at(&self, offset: usize) -> bool;

    /// Sets the active state at a buffer offset.
    fn set_active_at(&mut self, offset: usize, on: bool);

    /// The values as one slice in offset order, where stored one per element (not bool).
    fn values_slice(&self) -> Option<&[Self::Value]>;

    /// The values as one mutable slice, where stored one per element.
    fn values_slice_mut(&mut self) -> Option<&mut [Self::Value]>;

    /// Starts loading the leaf's first values and its `value_mask` into the cache.
    #[inline(always)]
    fn prefetch(&self) {
        prefetch(std::ptr::from_ref(self));
        self.prefetch_masks();
    }

    /// The leaf's voxels selected by `filter`, in offset order.
    #[inline(always)]
    fn voxels(&self, filter: ValueFilter) -> LeafVoxels<'_, Self> {
        LeafVoxels::new(self, filter)
    }
}

//! The root node: a hash map from child origins to upper internal nodes or tiles, and
//! the background value returned everywhere else.

use std::collections::HashMap;
use std::hash::BuildHasherDefault;

use crate::math::coord::CoordHasher;
use crate::math::{Coord, CoordBBox};

use super::accessor::TreeCache;
use super::iter::{Block, Either, NodeInfo, ValueFilter, ValueItem};
use super::node::Node;
use super::value::Value;

/// A root table entry: a child node, or a tile covering one child's region.
#[derive(Clone, Debug)]
pub enum RootSlot<C: Node> {
    /// A child node.
    Child(Box<C>),
    /// A tile: one value and state for the whole child region.
    Tile {
        /// The tile's value.
        value: C::Value,
        /// The tile's active state.
        active: bool,
    },
}

/// Why a tree operation was refused.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum TreeError {
    /// A tile level above the root's level.
    BadLevel {
        /// The level asked for.
        level: u32,
        /// The root's level (the highest valid one).
        max: u32,
    },
    /// The box's `min` exceeds its `max` on some axis.
    EmptyBBox,
    /// The box covers more root-level regions than a fill may create.
    BBoxTooLarge {
        /// Root-level regions the box touches.
        regions: u128,
    },
}

impl std::fmt::Display for TreeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TreeError::BadLevel { level, max } => {
                write!(f, "tile level {level} exceeds the root level {max}")
            }
            TreeError::EmptyBBox => f.write_str("bounding box is empty (min exceeds max)"),
            TreeError::BBoxTooLarge { regions } => {
                write!(
                    f,
                    "bounding box spans {regions} root regions, more than {MAX_FILL_REGIONS}"
                )
            }
        }
    }
}

impl std::error::Error for TreeError {}

/// The most root-level regions one `fill` may touch (each becomes a tile or a node).
pub const MAX_FILL_REGIONS: u128 = 1 << 24;

type Table<C> = HashMap<Coord, RootSlot<C>, BuildHasherDefault<CoordHasher>>;

/// The root of a tree with children `C` (OpenVDB's `RootNode`).
#[derive(Clone, Debug)]
pub struct RootNode<C: Node> {
    background: C::Value,
    table: Table<C>,
}

impl<C: Node> RootNode<C> {
    /// The root's level: one above its children's.
    pub const LEVEL: u32 = C::LEVEL + 1;

    /// An empty root: every coordinate reads `background`, inactive.
    pub fn new(background: C::Value) -> Self {
        RootNode {
            background,
            table: Table::default(),
        }
    }

    /// The value of every coordinate outside children and tiles.
    #[inline]
    pub fn background(&self) -> C::Value {
        self.background
    }

    /// The table key (child origin) of the region containing `xyz`.
    #[inline(always)]
    pub fn key(xyz: Coord) -> Coord {
        xyz.aligned(C::TOTAL_LOG2)
    }

    /// Number of table entries (children and tiles).
    pub fn table_len(&self) -> usize {
        self.table.len()
    }

    /// True if the table holds nothing but inactive tiles of the background (OpenVDB's
    /// `RootNode::empty`): every coordinate reads the background, inactive.
    pub fn is_empty(&self) -> bool {
        self.table.values().all(|slot| {
            matches!(slot, RootSlot::Tile { value, active: false } if *value == self.background)
        })
    }

    /// The table entries in ascending key order (OpenVDB's map order).
    pub fn entries(&self) -> Vec<(Coord, &RootSlot<C>)> {
        let mut v: Vec<_> = self.table.iter().map(|(k, s)| (*k, s)).collect();
        v.sort_unstable_by_key(|e| e.0);
        v
    }

    /// Inserts (or replaces) the table entry at `key`, which must be a child origin
    /// (`key == Self::key(key)`) and, for a child, that child's origin. Crate-internal:
    /// the `.vdb` reader builds roots with it after checking both.
    pub(crate) fn insert_slot(&mut self, key: Coord, slot: RootSlot<C>) -> Option<RootSlot<C>> {
        debug_assert_eq!(key, Self::key(key));
        self.table.insert(key, slot)
    }

    /// The table entries in ascending key order, mutable (tools rewrite children and
    /// tiles in place, in parallel over the entries).
    pub(crate) fn entries_mut(&mut self) -> Vec<(Coord, &mut RootSlot<C>)> {
        let mut v: Vec<_> = self.table.iter_mut().map(|(k, s)| (*k, s)).collect();
        v.sort_unstable_by_key(|e| e.0);
        v
    }

    /// Removes and returns the table entry at `key`, if any.
    pub(crate) fn remove_slot(&mut self, key: Coord) -> Option<RootSlot<C>> {
        self.table.remove(&key)
    }

    /// Replaces the background value only: unlike `set_background`, tiles and inactive
    /// voxels keep their values (OpenVDB's `setBackground(v, updateChildNodes=false)`,
    /// which signed flood fill uses after it has written every inactive value itself).
    pub(crate) fn set_background_only(&mut self, background: C::Value) {
        self.background = background;
    }

    /// The table entry of the region containing `xyz`, if any.
    #[inline(always)]
    pub(crate) fn slot(&self, xyz: Coord) -> Option<&RootSlot<C>> {
        self.table.get(&Self::key(xyz))
    }

    #[inline(always)]
    pub(crate) fn probe_cached(&self, xyz: Coord, cache: &mut TreeCache<C>) -> (C::Value, bool) {
        match self.table.get(&Self::key(xyz)) {
            None => (self.background, false),
            Some(RootSlot::Tile { value, active }) => (*value, *active),
            Some(RootSlot::Child(child)) => {
                cache.record(child);
                child.probe_cached(xyz, cache.below_mut())
            }
        }
    }

    #[inline]
    pub(crate) fn modify_cached<F: FnOnce(&mut C::Value, &mut bool)>(
        &mut self,
        xyz: Coord,
        f: F,
        cache: &mut TreeCache<C>,
    ) {
        let key = Self::key(xyz);
        let (old, was_on) = match self.table.get_mut(&key) {
            Some(RootSlot::Child(child)) => {
                child.modify_cached(xyz, f, cache.below_mut());
                cache.record_mut(child);
                return;
            }
            Some(RootSlot::Tile { value, active }) => (*value, *active),
            None => (self.background, false),
        };
        let (mut value, mut on) = (old, was_on);
        f(&mut value, &mut on);
        if value == old && on == was_on {
            return;
        }
        let child = self.child_or_split(key);
        child.modify_cached(xyz, |v, s| (*v, *s) = (value, on), cache.below_mut());
        cache.record_mut(child);
    }

    pub(crate) fn touch_leaf_cached(&mut self, xyz: Coord, cache: &mut TreeCache<C>) {
        let child = self.child_or_split(Self::key(xyz));
        child.touch_leaf_cached(xyz, cache.below_mut());
        cache.record_mut(child);
    }

    pub(crate) fn touch_leaf(&mut self, xyz: Coord) -> &mut C::Leaf {
        self.child_or_split(Self::key(xyz)).touch_leaf(xyz)
    }

    pub(crate) fn probe_leaf_cached(
        &self,
        xyz: Coord,
        cache: &mut TreeCache<C>,
    ) -> Option<&C::Leaf> {
        match self.table.get(&Self::key(xyz)) {
            Some(RootSlot::Child(child)) => {
                cache.record(child);
                child.probe_leaf_cached(xyz, cache.below_mut())
            }
            _ => None,
        }
    }

    /// The child at `key`, created from the tile (or background) there if missing.
    fn child_or_split(&mut self, key: Coord) -> &mut C {
        let background = self.background;
        let slot = self.table.entry(key).or_insert(RootSlot::Tile {
            value: background,
            active: false,
        });
        if let RootSlot::Tile { value, active } = *slot {
            *slot = RootSlot::Child(Box::new(C::new_filled(key, value, active)));
        }
        match slot {
            RootSlot::Child(child) => child,
            RootSlot::Tile { .. } => unreachable!("the slot was just given a child"),
        }
    }

    pub(crate) fn add_tile(
        &mut self,
        level: u32,
        xyz: Coord,
        value: C::Value,
        active: bool,
    ) -> Result<(), TreeError> {
        if level > Self::LEVEL {
            return Err(TreeError::BadLevel {
                level,
                max: Self::LEVEL,
            });
        }
        let key = Self::key(xyz);
        if level == Self::LEVEL {
            self.table.insert(key, RootSlot::Tile { value, active });
        } else {
            self.child_or_split(key).add_tile(level, xyz, value, active);
        }
        Ok(())
    }

    pub(crate) fn fill(
        &mut self,
        bbox: &CoordBBox,
        value: C::Value,
        active: bool,
    ) -> Result<(), TreeError> {
        if bbox.is_empty() {
            return Err(TreeError::EmptyBBox);
        }
        let dim = C::DIM as i64;
        let (lo, hi) = (Self::key(bbox.min), Self::key(bbox.max));
        let span = |a: i32, b: i32| ((b as i64 - a as i64) / dim + 1) as u128;
        let regions = span(lo.x, hi.x) * span(lo.y, hi.y) * span(lo.z, hi.z);
        if regions > MAX_FILL_REGIONS {
            return Err(TreeError::BBoxTooLarge { regions });
        }
        let steps = |a: i32, b: i32| {
            (a as i64..=b as i64)
                .step_by(C::DIM as usize)
                .map(|v| v as i32)
        };
        for x in steps(lo.x, hi.x) {
            for y in steps(lo.y, hi.y) {
                for z in steps(lo.z, hi.z) {
                    let key = Coord::new(x, y, z);
                    let region = CoordBBox::from_origin_dim(key, C::DIM);
                    let part = region.intersection(bbox);
                    if part == region {
                        self.table.insert(key, RootSlot::Tile { value, active });
                    } else {
                        self.child_or_split(key).fill(&part, value, active);
                    }
                }
            }
        }
        Ok(())
    }

    pub(crate) fn prune(&mut self, tolerance: C::Value) {
        for slot in self.table.values_mut() {
            if let RootSlot::Child(child) = slot {
                child.prune(tolerance);
                if let Some((value, active)) = child.constant(tolerance) {
                    *slot = RootSlot::Tile { value, active };
                }
            }
        }
        let background = self.background;
        self.table.retain(|_, slot| {
            !matches!(slot, RootSlot::Tile { value, active: false } if value.is_approx_equal(background))
        });
    }

    pub(crate) fn clear(&mut self) {
        self.table.clear();
    }

    pub(crate) fn set_background(&mut self, new: C::Value) {
        let old = self.background;
        // As OpenVDB: setting the same background rewrites nothing, not even inactive
        // values that are only approximately equal to it.
        if new == old {
            return;
        }
        for slot in self.table.values_mut() {
            match slot {
                RootSlot::Child(child) => child.reset_background(old, new),
                RootSlot::Tile {
                    value,
                    active: false,
                } => {
                    if value.is_approx_equal(old) {
                        *value = new;
                    } else if value.is_approx_equal(old.negative()) {
                        *value = new.negative();
                    }
                }
                RootSlot::Tile { .. } => {}
            }
        }
        self.background = new;
    }

    pub(crate) fn voxelize_active_tiles(&mut self) {
        let keys: Vec<Coord> = self.table.keys().copied().collect();
        for key in keys {
            if matches!(
                self.table.get(&key),
                Some(RootSlot::Tile { active: false, .. })
            ) {
                continue;
            }
            self.child_or_split(key).voxelize_active_tiles();
        }
    }

    pub(crate) fn active_voxel_count(&self) -> u64 {
        let tile = (C::DIM as u64).pow(3);
        self.table
            .values()
            .map(|slot| match slot {
                RootSlot::Child(child) => child.active_voxel_count(),
                RootSlot::Tile { active, .. } => *active as u64 * tile,
            })
            .sum()
    }

    pub(crate) fn node_counts(&self, counts: &mut [u64]) {
        for slot in self.table.values() {
            if let RootSlot::Child(child) = slot {
                child.node_counts(counts);
            }
        }
    }

    pub(crate) fn expand_active_bbox(&self, bbox: &mut CoordBBox) {
        for (key, slot) in &self.table {
            match slot {
                RootSlot::Child(child) => child.expand_active_bbox(bbox),
                RootSlot::Tile { active: true, .. } => {
                    bbox.expand_box(&CoordBBox::from_origin_dim(*key, C::DIM))
                }
                RootSlot::Tile { .. } => {}
            }
        }
    }

    pub(crate) fn mem_usage(&self) -> usize {
        let entry = std::mem::size_of::<(Coord, RootSlot<C>)>() + 1;
        let children: usize = self
            .table
            .values()
            .map(|slot| match slot {
                RootSlot::Child(child) => child.mem_usage(),
                RootSlot::Tile { .. } => 0,
            })
            .sum();
        std::mem::size_of::<Self>() + self.table.capacity() * entry + children
    }

    pub(crate) fn same_as(&self, other: &Self) -> bool {
        self.background == other.background
            && self.table.len() == other.table.len()
            && self
                .table
                .iter()
                .all(|(key, slot)| match (slot, other.table.get(key)) {
                    (RootSlot::Child(a), Some(RootSlot::Child(b))) => a.same_as(b),
                    (
                        RootSlot::Tile {
                            value: a,
                            active: s,
                        },
                        Some(RootSlot::Tile {
                            value: b,
                            active: t,
                        }),
                    ) => a == b && s == t,
                    _ => false,
                })
    }

    pub(crate) fn blocks(
        &self,
        tiles: Option<ValueFilter>,
    ) -> impl Iterator<Item = Block<'_, C::Leaf>> {
        self.entries()
            .into_iter()
            .flat_map(move |(key, slot)| match slot {
                RootSlot::Child(child) => Either::Left(child.blocks(tiles)),
                RootSlot::Tile { value, active } => {
                    let wanted = tiles.is_some_and(|f| f.select(*active as u64) & 1 != 0);
                    let item = ValueItem {
                        coord: key,
                        value: *value,
                        active: *active,
                        level: Self::LEVEL,
                        dim: C::DIM,
                    };
                    Either::Right(wanted.then_some(Block::Tile(item)).into_iter())
                }
            })
    }

    pub(crate) fn leaves_mut(&mut self) -> impl Iterator<Item = &mut C::Leaf> {
        let mut children: Vec<(Coord, &mut C)> = self
            .table
            .iter_mut()
            .filter_map(|(k, slot)| match slot {
                RootSlot::Child(child) => Some((*k, &mut **child)),
                RootSlot::Tile { .. } => None,
            })
            .collect();
        children.sort_unstable_by_key(|e| e.0);
        children
            .into_iter()
            .flat_map(|(_, child)| child.leaves_mut())
    }

    pub(crate) fn nodes(&self) -> impl Iterator<Item = NodeInfo> {
        self.entries().into_iter().flat_map(|(_, slot)| {
            match slot {
                RootSlot::Child(child) => Some(child.nodes()),
                RootSlot::Tile { .. } => None,
            }
            .into_iter()
            .flatten()
        })
    }
}

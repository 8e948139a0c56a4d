//! Topological morphology: dilate or erode the active set of a tree by whole leaf masks
//! (OpenVDB's `tools::dilateActiveValues` / `tools::erodeActiveValues`).
//!
//! Only states change, never values: a voxel that becomes active keeps the value it had
//! while inactive (the value of the tile it came from, or the background). The work is
//! on 8x8x8 leaf masks ([`shift`]): each iteration computes every leaf's new mask from
//! the old masks of its 26 neighbour leaves in parallel (rayon, one task per leaf), and
//! the leaves a dilation spills into are found first, in a pass of their own, so that
//! the result does not depend on the thread count.
//!
//! Tile policies follow OpenVDB 10:
//! - [`TilePolicy::IgnoreTiles`]: dilation spreads active voxels only; erosion erodes
//!   voxels only and counts active tiles as active neighbours. Nothing is pruned.
//! - [`TilePolicy::ExpandTiles`]: active tiles are voxelized first, then as above.
//! - [`TilePolicy::PreserveTiles`] (OpenVDB's default): tiles take part as if voxelized
//!   but stay tiles where the result keeps them whole. Dilation unions the dilated
//!   topology into the tree and then prunes the whole tree (tolerance zero), as OpenVDB
//!   does; erosion intersects the tree with the eroded topology, so that nodes left with
//!   no active value become background tiles and eroded tiles are split only where the
//!   erosion reaches them.
//!
//! As in OpenVDB, expanding and preserving tiles visit every voxel block of every active
//! tile: a root-level tile of the standard tree is 4096^3 voxels (2^27 blocks).

mod shift;

use std::collections::HashMap;
use std::hash::BuildHasherDefault;

use rayon::prelude::*;

use crate::math::Coord;
use crate::math::coord::CoordHasher;
use crate::tree::{Block, InternalNode, Leaf, Leaf3, Node, RootSlot, Tree, Value, ValueFilter};

pub use shift::NearestNeighbors;
use shift::{EMPTY, FULL, Words, nbr_index, spills_towards, step};

/// What dilation and erosion do with active tiles (OpenVDB's `TilePolicy`, same order).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum TilePolicy {
    /// Active tiles are left alone: dilation spreads voxels only, erosion counts tiles
    /// as active neighbours without eroding them.
    IgnoreTiles = 0,
    /// Active tiles are voxelized first and stay voxelized.
    ExpandTiles = 1,
    /// Active tiles take part as voxels but stay tiles where whole; the result is pruned.
    PreserveTiles = 2,
}

/// Dilates the active set of `tree` by `iterations` steps of `nn` connectivity (OpenVDB's
/// `dilateActiveValues(tree, iterations, nn, policy)`); 0 iterations change nothing.
/// Newly active voxels keep their inactive values; leaves the dilation reaches are
/// created from the tile (or background) they replace. Runs on the current rayon pool.
pub fn dilate_active_values<C: MorphNode>(
    tree: &mut Tree<C>,
    iterations: u32,
    nn: NearestNeighbors,
    policy: TilePolicy,
) {
    if iterations == 0 {
        return;
    }
    if policy == TilePolicy::ExpandTiles {
        tree.voxelize_active_tiles();
    }
    let mut blocks = Blocks::from_leaves(tree);
    let leaves = blocks.len();
    if policy == TilePolicy::PreserveTiles {
        blocks.add_active_tiles(tree);
    }
    blocks.dilate(iterations, nn);
    // Existing leaves gain the dilated voxels, in the order `par_leaves_mut` shares
    // with `leaves()`.
    tree.par_leaves_mut()
        .zip(blocks.masks[..leaves].par_iter())
        .for_each(|(leaf, m)| {
            for (w, b) in leaf.value_mask_words_mut().iter_mut().zip(m) {
                *w |= b;
            }
        });
    // New leaves, except where an active tile already covers the block (a voxelized
    // tile's own blocks among them).
    for (origin, m) in blocks.origins[leaves..].iter().zip(&blocks.masks[leaves..]) {
        if *m == EMPTY || tree.is_value_on(*origin) {
            continue;
        }
        let words = tree.touch_leaf(*origin).value_mask_words_mut();
        for (w, b) in words.iter_mut().zip(m) {
            *w |= b;
        }
    }
    if policy == TilePolicy::PreserveTiles {
        tree.prune(C::Value::default());
    }
}

/// Erodes the active set of `tree` by `iterations` steps of `nn` connectivity (OpenVDB's
/// `erodeActiveValues(tree, iterations, nn, policy)`): a voxel stays active only if all
/// its `nn` neighbours are active (voxels outside leaves count by the state of the tile
/// there). Values never change; 0 iterations change nothing.
pub fn erode_active_values<C: MorphNode>(
    tree: &mut Tree<C>,
    iterations: u32,
    nn: NearestNeighbors,
    policy: TilePolicy,
) {
    if iterations == 0 {
        return;
    }
    if policy == TilePolicy::PreserveTiles {
        let mut blocks = Blocks::from_leaves(tree);
        blocks.add_active_tiles(tree);
        // Every active value is a block now: whatever lies outside is inactive.
        blocks.erode(iterations, nn, |_| false);
        let cover = Cover::new::<C>(&blocks);
        intersect_root(tree, &cover);
        return;
    }
    if policy == TilePolicy::ExpandTiles {
        tree.voxelize_active_tiles();
    }
    let mut blocks = Blocks::from_leaves(tree);
    {
        let t = &*tree;
        blocks.erode(iterations, nn, |origin| t.is_value_on(origin));
    }
    tree.par_leaves_mut()
        .zip(blocks.masks.par_iter())
        .for_each(|(leaf, m)| leaf.value_mask_words_mut().copy_from_slice(m));
}

type Index = HashMap<Coord, u32, BuildHasherDefault<CoordHasher>>;

/// Neighbour slot of a block with no mask, all off.
const OFF: u32 = u32::MAX;
/// Neighbour slot of a block with no mask, all on.
const ON: u32 = u32::MAX - 1;

/// The active set at leaf granularity: one mask per 8^3 block, found by origin.
struct Blocks {
    origins: Vec<Coord>,
    masks: Vec<Words>,
    index: Index,
}

impl Blocks {
    /// The masks of the tree's leaves, in `leaves()` order.
    fn from_leaves<C: Node>(tree: &Tree<C>) -> Self {
        let mut blocks = Blocks {
            origins: Vec::new(),
            masks: Vec::new(),
            index: Index::default(),
        };
        for leaf in tree.leaves() {
            let mut m = EMPTY;
            m.copy_from_slice(leaf.value_mask_words());
            blocks.push(leaf.origin(), m);
        }
        blocks
    }

    fn len(&self) -> usize {
        self.origins.len()
    }

    fn push(&mut self, origin: Coord, mask: Words) {
        self.index.insert(origin, self.origins.len() as u32);
        self.origins.push(origin);
        self.masks.push(mask);
    }

    /// Adds every active tile as full blocks (OpenVDB's `voxelizeActiveTiles` on the
    /// topology copy).
    fn add_active_tiles<C: Node>(&mut self, tree: &Tree<C>) {
        let tiles = tree
            .root()
            .blocks(Some(ValueFilter::On))
            .filter_map(|b| match b {
                Block::Tile(tile) if tile.active => Some(tile),
                _ => None,
            });
        for tile in tiles {
            let o = tile.coord;
            let dim = tile.dim as i32;
            for x in (0..dim).step_by(8) {
                for y in (0..dim).step_by(8) {
                    for z in (0..dim).step_by(8) {
                        self.push(o.offset(x, y, z), FULL);
                    }
                }
            }
        }
    }

    /// The slots of the 27 blocks around block `i` that `nn` reaches: indices into
    /// `masks`, or [`ON`] / [`OFF`] for blocks without a mask (`outside` tells which).
    fn neighbours(
        &self,
        i: usize,
        nn: NearestNeighbors,
        outside: &(impl Fn(Coord) -> bool + Sync),
    ) -> [u32; 27] {
        let o = self.origins[i];
        let mut slots = [OFF; 27];
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let k = nbr_index(dx, dy, dz);
                    if k == nbr_index(0, 0, 0) {
                        slots[k] = i as u32;
                        continue;
                    }
                    if !nn.reaches(dx, dy, dz) {
                        continue;
                    }
                    let Some(n) = o.checked_offset(dx * 8, dy * 8, dz * 8) else {
                        continue;
                    };
                    slots[k] = match self.index.get(&n) {
                        Some(&j) => j,
                        None if outside(n) => ON,
                        None => OFF,
                    };
                }
            }
        }
        slots
    }

    /// One step of block `i` from the current masks.
    #[inline]
    fn step_one(&self, slots: &[u32; 27], nn: NearestNeighbors, erode: bool) -> Words {
        let nbhd: [&Words; 27] = std::array::from_fn(|k| match slots[k] {
            OFF => &EMPTY,
            ON => &FULL,
            j => &self.masks[j as usize],
        });
        step(&nbhd, nn, erode)
    }

    /// Dilates by `iterations` steps; blocks the dilation spills into are added first,
    /// each iteration, so every block is computed from the previous iteration only.
    fn dilate(&mut self, iterations: u32, nn: NearestNeighbors) {
        for _ in 0..iterations {
            let mut spill: Vec<Coord> = (0..self.len())
                .into_par_iter()
                .flat_map_iter(|i| {
                    let (o, m) = (self.origins[i], &self.masks[i]);
                    let index = &self.index;
                    let live = *m != EMPTY;
                    (0..27i32).filter_map(move |k| {
                        let (dx, dy, dz) = (k / 9 - 1, k / 3 % 3 - 1, k % 3 - 1);
                        if !live || k == 13 || !nn.reaches(dx, dy, dz) {
                            return None;
                        }
                        if !spills_towards(m, dx, dy, dz) {
                            return None;
                        }
                        let n = o.checked_offset(dx * 8, dy * 8, dz * 8)?;
                        (!index.contains_key(&n)).then_some(n)
                    })
                })
                .collect();
            spill.par_sort_unstable();
            spill.dedup();
            for n in spill {
                self.push(n, EMPTY);
            }
            let next: Vec<Words> = (0..self.len())
                .into_par_iter()
                .map(|i| {
                    if self.masks[i] == FULL {
                        return FULL;
                    }
                    self.step_one(&self.neighbours(i, nn, &|_| false), nn, false)
                })
                .collect();
            self.masks = next;
        }
    }

    /// Erodes by `iterations` steps; `outside` tells whether a block without a mask is
    /// active (an active tile). No block is added: those made on the way are dropped.
    ///
    /// Face erosion is iterated one step at a time, each step gathering the neighbours'
    /// masks and the tiles' states (OpenVDB's `erode6`). Edge and vertex erosion is done
    /// as OpenVDB does it, by inverse dilation: one dilation step gives the wavefront
    /// (the dilated voxels outside the set, less those in active tiles), the wavefront is
    /// dilated `iterations` steps, freely (OpenVDB's threaded dilation does not see the
    /// tiles either), and taken away from the set.
    fn erode(
        &mut self,
        iterations: u32,
        nn: NearestNeighbors,
        outside: impl Fn(Coord) -> bool + Sync,
    ) {
        if nn == NearestNeighbors::Face {
            self.erode_faces(iterations, outside);
            return;
        }
        let n = self.len();
        let original = self.masks.clone();
        self.dilate(1, nn);
        self.masks
            .par_iter_mut()
            .zip(self.origins.par_iter())
            .enumerate()
            .for_each(|(i, (m, o))| {
                if i < n {
                    for (w, a) in m.iter_mut().zip(&original[i]) {
                        *w ^= a;
                    }
                } else if outside(*o) {
                    *m = EMPTY;
                }
            });
        self.dilate(iterations, nn);
        for o in &self.origins[n..] {
            self.index.remove(o);
        }
        self.origins.truncate(n);
        let front = std::mem::replace(&mut self.masks, original);
        self.masks
            .par_iter_mut()
            .zip(front.par_iter())
            .for_each(|(m, f)| {
                for (w, b) in m.iter_mut().zip(f) {
                    *w &= !b;
                }
            });
    }

    /// Face erosion, a step at a time (see [`Blocks::erode`]).
    fn erode_faces(&mut self, iterations: u32, outside: impl Fn(Coord) -> bool + Sync) {
        let nn = NearestNeighbors::Face;
        let slots: Vec<[u32; 27]> = (0..self.len())
            .into_par_iter()
            .map(|i| self.neighbours(i, nn, &outside))
            .collect();
        for _ in 0..iterations {
            let next: Vec<Words> = (0..self.len())
                .into_par_iter()
                .map(|i| {
                    if self.masks[i] == EMPTY {
                        return EMPTY;
                    }
                    self.step_one(&slots[i], nn, true)
                })
                .collect();
            if next == self.masks {
                break;
            }
            self.masks = next;
        }
    }
}

/// How much of a node's region the eroded active set covers.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Coverage {
    /// No active voxel.
    Empty,
    /// Every voxel active.
    Full,
    /// Some voxels active.
    Partial,
}

/// The eroded active set of [`TilePolicy::PreserveTiles`], summarised per node region:
/// for each internal level, the number of full and of non-empty leaf blocks under each
/// node origin.
pub struct Cover<'a> {
    blocks: &'a Blocks,
    levels: Vec<(u32, Counts)>,
}

/// Per node origin: the full and the non-empty leaf blocks under it.
type Counts = HashMap<Coord, (u64, u64), BuildHasherDefault<CoordHasher>>;

impl<'a> Cover<'a> {
    fn new<C: MorphNode>(blocks: &'a Blocks) -> Self {
        let mut log2s = Vec::new();
        C::internal_log2s(&mut log2s);
        let levels = log2s
            .into_par_iter()
            .map(|log2| {
                let mut counts = Counts::default();
                for (o, m) in blocks.origins.iter().zip(&blocks.masks) {
                    if *m == EMPTY {
                        continue;
                    }
                    let c = counts.entry(o.aligned(log2)).or_insert((0, 0));
                    c.0 += (*m == FULL) as u64;
                    c.1 += 1;
                }
                (log2, counts)
            })
            .collect();
        Cover { blocks, levels }
    }

    /// The eroded mask of the leaf block at `origin` (empty if there is none).
    fn leaf(&self, origin: Coord) -> &Words {
        match self.blocks.index.get(&origin) {
            Some(&i) => &self.blocks.masks[i as usize],
            None => &EMPTY,
        }
    }

    /// How much of the cube of side `1 << log2` at `origin` is active.
    fn coverage(&self, origin: Coord, log2: u32) -> Coverage {
        if log2 == 3 {
            return match *self.leaf(origin) {
                EMPTY => Coverage::Empty,
                FULL => Coverage::Full,
                _ => Coverage::Partial,
            };
        }
        let (_, counts) = self
            .levels
            .iter()
            .find(|(l, _)| *l == log2)
            .expect("a level of this tree");
        match counts.get(&origin) {
            None => Coverage::Empty,
            Some(&(full, _)) if full == 1u64 << (3 * (log2 - 3)) => Coverage::Full,
            Some(_) => Coverage::Partial,
        }
    }
}

/// The tree levels morphology works on: 8^3 leaves ([`Leaf3`]) under internal nodes of
/// any branching. Implemented for every such node; not meant to be implemented elsewhere.
pub trait MorphNode: Node {
    /// Appends the `TOTAL_LOG2` of this level and of every internal level below it.
    fn internal_log2s(out: &mut Vec<u32>);

    /// Intersects this node (whose region `cover` covers partly) with the eroded
    /// topology as OpenVDB's `topologyIntersection` with a pruned mask does: children
    /// left empty become inactive `background` tiles, active tiles left empty become
    /// inactive, active tiles partly eroded are split into the eroded topology.
    fn intersect(&mut self, cover: &Cover<'_>, background: Self::Value);
}

impl<T: Value> MorphNode for Leaf3<T> {
    fn internal_log2s(_out: &mut Vec<u32>) {}

    fn intersect(&mut self, cover: &Cover<'_>, _background: T) {
        let eroded = cover.leaf(self.origin());
        for (w, e) in self.value_mask_words_mut().iter_mut().zip(eroded) {
            *w &= e;
        }
    }
}

impl<C: MorphNode, const LOG2: u32, const WORDS: usize> MorphNode for InternalNode<C, LOG2, WORDS> {
    fn internal_log2s(out: &mut Vec<u32>) {
        out.push(Self::TOTAL_LOG2);
        C::internal_log2s(out);
    }

    fn intersect(&mut self, cover: &Cover<'_>, background: C::Value) {
        let (cm, vm) = (self.child_mask().words(), self.value_mask().words());
        let slots: Vec<usize> = crate::tree::BitIter::new(WORDS, |w| cm[w] | vm[w]).collect();
        for i in slots {
            let child = self.child_mask().is_on(i);
            let (value, _) = self.tile(i);
            match cover.coverage(self.offset_to_origin(i), C::TOTAL_LOG2) {
                Coverage::Full => {}
                Coverage::Empty if child => self.set_tile(i, background, false),
                Coverage::Empty => self.set_tile(i, value, false),
                Coverage::Partial => self.child_or_split(i).intersect(cover, background),
            }
        }
    }
}

/// The root level of [`MorphNode::intersect`]: children left empty leave the table.
fn intersect_root<C: MorphNode>(tree: &mut Tree<C>, cover: &Cover<'_>) {
    let background = tree.background();
    let root = tree.root_mut();
    let gone: Vec<Coord> = root
        .entries_mut()
        .into_par_iter()
        .filter_map(|(key, slot)| {
            let coverage = cover.coverage(key, C::TOTAL_LOG2);
            match slot {
                RootSlot::Child(child) => match coverage {
                    Coverage::Empty => return Some(key),
                    Coverage::Full => {}
                    Coverage::Partial => child.intersect(cover, background),
                },
                RootSlot::Tile {
                    value,
                    active: true,
                } => match coverage {
                    Coverage::Empty => {
                        *slot = RootSlot::Tile {
                            value: *value,
                            active: false,
                        }
                    }
                    Coverage::Full => {}
                    Coverage::Partial => {
                        let mut child = C::new_filled(key, *value, true);
                        child.intersect(cover, background);
                        *slot = RootSlot::Child(Box::new(child));
                    }
                },
                RootSlot::Tile { active: false, .. } => {}
            }
            None
        })
        .collect();
    for key in gone {
        root.remove_slot(key);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::{Tree543, ValueWrite};

    #[test]
    fn single_voxel_grows_by_the_neighbourhood() {
        for (nn, count) in [
            (NearestNeighbors::Face, 7),
            (NearestNeighbors::FaceEdge, 19),
            (NearestNeighbors::FaceEdgeVertex, 27),
        ] {
            let mut tree = Tree543::<f32>::new(3.0);
            let c = Coord::new(-8, 7, 0); // a leaf corner next to seven other leaves
            tree.write_accessor().set_value(c, 1.0);
            dilate_active_values(&mut tree, 1, nn, TilePolicy::IgnoreTiles);
            assert_eq!(tree.active_voxel_count(), count, "{nn:?}");
            assert_eq!(tree.probe_value(c.offset(1, 0, 0)), (3.0, true));
            erode_active_values(&mut tree, 1, nn, TilePolicy::IgnoreTiles);
            assert_eq!(tree.active_voxel_count(), 1, "{nn:?}");
            assert!(tree.is_value_on(c));
        }
    }
}

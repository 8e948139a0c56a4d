//! Grid operators (OpenVDB's `tools::gradient`, `laplacian`, `meanCurvature`, `divergence`,
//! `curl` and `magnitude` of `tools/GridOperators.h`): each makes a new grid whose
//! topology is the input's active topology and whose active values are the operator
//! applied to the input in world space, through the input's transform.
//!
//! As OpenVDB does: the output tree is a topology copy of the input (every leaf with its
//! value mask; inactive values and tiles the output background, 0 here), active tiles are
//! voxelized, the active voxels are computed, and the result is pruned with tolerance 0
//! (`magnitude` needs no neighbours, so it keeps active tiles as tiles instead). The
//! output has the input's transform, no name, and OpenVDB's `vector_type` metadata on
//! vector outputs.
//!
//! Speed: the leaves are computed in parallel (rayon); each leaf first copies its values
//! and a halo of the stencil's radius from its 26 neighbours (one leaf probe per
//! neighbour, whole runs copied) into a padded block, so the stencils then read plain
//! memory with no tree lookups. The result does not depend on the thread count.

use glam::Vec3;
use rayon::prelude::*;

use crate::math::Coord;
use crate::math::operators::{self, Map, Neighbours};
use crate::math::stencil::Real;
use crate::tree::{
    BitIter, Block, Grid, Leaf, Leaf3, Lower, MetaMap, Node, ReadAccessor, RootSlot, Tree543,
    Upper, Value, ValueFilter, ValueItem,
};

/// Side of a leaf in voxels.
const DIM: usize = <Leaf3<f32> as Node>::DIM as usize;

/// A leaf's values with a halo of `r` voxels on every side, x-major (z fastest).
pub(crate) struct Halo<T> {
    r: usize,
    p: usize,
    buf: Vec<T>,
}

impl<T: Value> Halo<T> {
    /// An unloaded halo of `r` voxels (at most a leaf's side).
    pub(crate) fn new(r: usize) -> Self {
        assert!(r <= DIM, "a halo wider than a leaf");
        let p = DIM + 2 * r;
        Halo {
            r,
            p,
            buf: vec![T::default(); p * p * p],
        }
    }

    /// Index in `buf` of leaf-local coordinate `(x, y, z)` (each in `-r .. DIM + r`).
    #[inline(always)]
    fn idx(&self, x: i32, y: i32, z: i32) -> usize {
        let r = self.r as i32;
        (((x + r) as usize * self.p) + (y + r) as usize) * self.p + (z + r) as usize
    }

    /// Loads the leaf at `origin` and its halo: for each of the 27 leaf-sized blocks
    /// around it, the values of the block's leaf, or the tile or background value that
    /// covers the whole block when there is no leaf.
    pub(crate) fn load(&mut self, acc: &mut ReadAccessor<'_, Upper<T>>, origin: Coord) {
        self.load_blocks(acc, origin, false);
    }

    /// As [`Halo::load`], but only the leaf and its 6 face neighbours: what stencils on
    /// the axes (the 7-point gradient) read. The edge and corner parts of the halo keep
    /// whatever they held.
    pub(crate) fn load_faces(&mut self, acc: &mut ReadAccessor<'_, Upper<T>>, origin: Coord) {
        self.load_blocks(acc, origin, true);
    }

    fn load_blocks(&mut self, acc: &mut ReadAccessor<'_, Upper<T>>, origin: Coord, faces: bool) {
        let (r, d) = (self.r as i32, DIM as i32);
        let ranges = [(-r, 0), (0, d), (d, d + r)];
        for (bx, &(x0, x1)) in ranges.iter().enumerate() {
            for (by, &(y0, y1)) in ranges.iter().enumerate() {
                for (bz, &(z0, z1)) in ranges.iter().enumerate() {
                    if x0 == x1 || y0 == y1 || z0 == z1 {
                        continue;
                    }
                    let off_axis = (bx != 1) as u32 + (by != 1) as u32 + (bz != 1) as u32;
                    if faces && off_axis > 1 {
                        continue;
                    }
                    let shift = [bx as i32 - 1, by as i32 - 1, bz as i32 - 1].map(|b| b * d);
                    let block = origin.offset(shift[0], shift[1], shift[2]);
                    match acc.probe_leaf(block) {
                        Some(leaf) => {
                            for x in x0..x1 {
                                for y in y0..y1 {
                                    let dst = self.idx(x, y, z0);
                                    let src = Leaf3::<T>::coord_to_offset(Coord::new(
                                        x - shift[0],
                                        y - shift[1],
                                        z0 - shift[2],
                                    ));
                                    let n = (z1 - z0) as usize;
                                    match leaf.values_slice() {
                                        // A whole row: a fixed-size copy the compiler
                                        // inlines (a call to memmove per row costs more).
                                        Some(values) if n == DIM => {
                                            let row: &mut [T; DIM] = (&mut self.buf
                                                [dst..dst + DIM])
                                                .try_into()
                                                .expect("a row of DIM values");
                                            *row = values[src..src + DIM]
                                                .try_into()
                                                .expect("a row of DIM values");
                                        }
                                        _ => {
                                            for k in 0..n {
                                                self.buf[dst + k] = leaf.value_at(src + k);
                                            }
                                        }
                                    }
                                }
                            }
                        }
                        None => {
                            let v = acc.get_value(block);
                            for x in x0..x1 {
                                for y in y0..y1 {
                                    let dst = self.idx(x, y, z0);
                                    self.buf[dst..dst + (z1 - z0) as usize].fill(v);
                                }
                            }
                        }
                    }
                }
            }
        }
    }

    /// The neighbours of the voxel at buffer offset `offset` of the loaded leaf.
    #[inline(always)]
    pub(crate) fn at(&self, offset: usize) -> At<'_, T> {
        let (x, y, z) = (offset / (DIM * DIM), (offset / DIM) % DIM, offset % DIM);
        At {
            buf: &self.buf,
            base: self.idx(x as i32, y as i32, z as i32),
            p: self.p,
        }
    }
}

/// The neighbours of one voxel in a loaded [`Halo`].
pub(crate) struct At<'a, T> {
    buf: &'a [T],
    base: usize,
    p: usize,
}

impl<T: Copy> Neighbours<T> for At<'_, T> {
    #[inline(always)]
    fn at(&self, dx: i32, dy: i32, dz: i32) -> T {
        let d = (dx as isize * self.p as isize + dy as isize) * self.p as isize + dz as isize;
        self.buf[self.base.wrapping_add_signed(d)]
    }
}

/// A tree with the leaves and leaf value masks of `input`, every value `background`,
/// and the active tiles of `input` (returned, not copied). Each lower internal node is
/// copied in parallel, so the output's leaves are allocated and filled on every thread.
fn topology_copy<S: Value, T: Value>(
    input: &Tree543<S>,
    background: T,
) -> (Tree543<T>, Vec<ValueItem<S>>) {
    let tiles = input
        .root()
        .blocks(Some(ValueFilter::On))
        .filter_map(|block| match block {
            Block::Tile(tile) => Some(tile),
            Block::Leaf(_) => None,
        })
        .collect();
    let lowers: Vec<&Lower<S>> = input
        .root()
        .entries()
        .into_iter()
        .filter_map(|(_, slot)| match slot {
            RootSlot::Child(upper) => Some(upper.children()),
            RootSlot::Tile { .. } => None,
        })
        .flatten()
        .filter(|lower| lower.children().next().is_some())
        .collect();
    let copies: Vec<Box<Lower<T>>> = lowers
        .into_par_iter()
        .map(|lower| {
            let mut out = Box::new(Lower::<T>::new_filled(lower.origin(), background, false));
            for leaf in lower.children() {
                out.touch_leaf(leaf.origin())
                    .value_mask_words_mut()
                    .copy_from_slice(leaf.value_mask_words());
            }
            out
        })
        .collect();
    (Tree543::from_lowers(background, copies), tiles)
}

/// Applies `op` at every active voxel of `input` (active tiles voxelized first), each
/// voxel seeing its neighbours within `radius`; the result is pruned with tolerance 0.
fn apply<S: Value, T: Value>(
    input: &Grid<S>,
    radius: usize,
    background: T,
    op: impl Fn(&At<'_, S>) -> T + Sync,
) -> Grid<T> {
    let (mut tree, tiles) = topology_copy(&input.tree, background);
    if !tiles.is_empty() {
        for tile in &tiles {
            tree.fill(&tile.bbox(), background, true)
                .expect("a tile's box lies inside the index space");
        }
        tree.voxelize_active_tiles();
    }
    let prunable = tree
        .par_leaves_mut()
        .map_init(
            || (input.tree.read_accessor(), Halo::<S>::new(radius)),
            |(acc, halo), leaf| {
                let words: [u64; 8] = std::array::from_fn(|w| leaf.value_mask_words()[w]);
                if words.iter().all(|&w| w == 0) {
                    return true;
                }
                halo.load(acc, leaf.origin());
                for i in BitIter::new(words.len(), |w| words[w]) {
                    leaf.set_value_at(i, op(&halo.at(i)));
                }
                words.iter().all(|&w| w == !0) && is_uniform(leaf)
            },
        )
        .reduce(|| false, |a, b| a || b);
    // Only a constant leaf (all inactive, or all active with one value) can make
    // anything prunable: skip the walk over the whole tree otherwise.
    if prunable {
        tree.prune(T::default());
    }
    Grid {
        tree,
        transform: input.transform,
        name: String::new(),
        metadata: MetaMap::new(),
    }
}

/// Whether every value of `leaf` is the same.
fn is_uniform<T: Value>(leaf: &Leaf3<T>) -> bool {
    let first = leaf.value_at(0);
    (1..Leaf3::<T>::SIZE).all(|i| leaf.value_at(i) == first)
}

/// Marks a vector grid with OpenVDB's `vector_type` metadata.
fn with_vector_type(mut grid: Grid<Vec3>, vector_type: &str) -> Grid<Vec3> {
    grid.metadata.insert("vector_type", vector_type.to_owned());
    grid
}

fn vec3<T: Real>(v: [T; 3]) -> Vec3 {
    Vec3::new(
        v[0].to_f64() as f32,
        v[1].to_f64() as f32,
        v[2].to_f64() as f32,
    )
}

/// The gradient by second-order central differences (OpenVDB's `tools::gradient`), as a
/// vec3 grid (components rounded to float for double input).
pub fn gradient<T: Real>(grid: &Grid<T>) -> Grid<Vec3> {
    let map = Map::of(&grid.transform);
    let out = apply(grid, 1, Vec3::ZERO, |n| vec3(operators::gradient(n, &map)));
    with_vector_type(out, "covariant")
}

/// The fifth-order WENO upwind gradient of a level set: per axis the one-sided WENO5
/// derivative that Godunov's scheme selects, upwinding away from the iso-surface `iso`
/// (so its squared length is OpenVDB's `WenoStencil::normSqGrad`).
pub fn gradient_weno5<T: Real>(grid: &Grid<T>, iso: T) -> Grid<Vec3> {
    let map = Map::of(&grid.transform);
    let out = apply(grid, 3, Vec3::ZERO, |n| {
        vec3(operators::gradient_weno5(n, &map, iso))
    });
    with_vector_type(out, "covariant")
}

/// The Laplacian by second-order central differences (OpenVDB's `tools::laplacian`).
pub fn laplacian<T: Real>(grid: &Grid<T>) -> Grid<T> {
    let map = Map::of(&grid.transform);
    apply(grid, 1, T::from_f64(0.0), |n| operators::laplacian(n, &map))
}

/// The mean curvature `(k1 + k2) / 2` of the level sets, 0 where the gradient vanishes
/// (OpenVDB's `tools::meanCurvature`).
pub fn mean_curvature<T: Real>(grid: &Grid<T>) -> Grid<T> {
    let map = Map::of(&grid.transform);
    apply(grid, 1, T::from_f64(0.0), |n| {
        operators::mean_curvature(n, &map)
    })
}

/// The divergence of a vector field by second-order central differences (OpenVDB's
/// `tools::divergence`).
pub fn divergence(grid: &Grid<Vec3>) -> Grid<f32> {
    let map = Map::of(&grid.transform);
    apply(grid, 1, 0.0, |n| operators::divergence(n, &map))
}

/// The curl of a vector field by second-order central differences (OpenVDB's
/// `tools::curl`).
pub fn curl(grid: &Grid<Vec3>) -> Grid<Vec3> {
    let map = Map::of(&grid.transform);
    let out = apply(grid, 1, Vec3::ZERO, |n| operators::curl(n, &map));
    with_vector_type(out, "covariant")
}

/// OpenVDB's `Vec3s::length`: the squared length in float, its root in double.
#[inline(always)]
fn length(v: Vec3) -> f32 {
    operators::length(v.to_array())
}

/// The length of every active vector (OpenVDB's `tools::magnitude`): active tiles stay
/// tiles of their value's length; the background is the input background's length.
pub fn magnitude(grid: &Grid<Vec3>) -> Grid<f32> {
    let background = length(grid.tree.background());
    let (mut tree, tiles) = topology_copy(&grid.tree, background);
    for tile in tiles {
        tree.add_tile(tile.level, tile.coord, length(tile.value), true)
            .expect("a tile's level exists in the output tree");
    }
    tree.par_leaves_mut().for_each_init(
        || grid.tree.read_accessor(),
        |acc, leaf| {
            let Some(input) = acc.probe_leaf(leaf.origin()) else {
                return;
            };
            let words: [u64; 8] = std::array::from_fn(|w| leaf.value_mask_words()[w]);
            for i in BitIter::new(words.len(), |w| words[w]) {
                leaf.set_value_at(i, length(input.value_at(i)));
            }
        },
    );
    Grid {
        tree,
        transform: grid.transform,
        name: String::new(),
        metadata: MetaMap::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::ValueWrite;

    #[test]
    fn halo_matches_tree_lookups() {
        let mut t = Tree543::<f32>::new(-2.0);
        for x in -9..18 {
            for y in -3..12 {
                for z in -12..4 {
                    t.set_value(Coord::new(x, y, z), (x * 1000 + y * 31 + z) as f32);
                }
            }
        }
        t.add_tile(1, Coord::new(16, 0, 0), 7.0, false).unwrap();
        let mut acc = t.read_accessor();
        for r in [1usize, 3] {
            let mut h = Halo::<f32>::new(r);
            for origin in [
                Coord::new(8, 0, -8),
                Coord::new(0, 8, 0),
                Coord::new(-8, -8, -16),
            ] {
                h.load(&mut acc, origin);
                let r = r as i32;
                let mut faces = Halo::<f32>::new(r as usize);
                faces.load_faces(&mut acc, origin);
                for x in -r..8 + r {
                    for y in -r..8 + r {
                        for z in -r..8 + r {
                            let c = origin.offset(x, y, z);
                            assert_eq!(h.buf[h.idx(x, y, z)], t.get_value(c), "{c}");
                            let outside = [x, y, z].into_iter().filter(|v| !(0..8).contains(v));
                            if outside.count() <= 1 {
                                assert_eq!(faces.buf[faces.idx(x, y, z)], t.get_value(c), "{c}");
                            }
                        }
                    }
                }
            }
        }
    }
}

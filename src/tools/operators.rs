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

use crate::math::operators::{self, Map};
use crate::math::stencil::Real;
use crate::tree::{
    BitIter, Block, Grid, Leaf, Leaf3, Lower, MetaMap, Node, RootSlot, Tree543, Value, ValueFilter,
    ValueItem,
};

use super::halo::{At, Halo};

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

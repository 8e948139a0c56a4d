//! Step 2: inside or outside for every voxel of the voxelized shell. Until the values
//! are turned into distances, "outside" is a negative value and "inside" a positive one,
//! as in OpenVDB; a voxel the surface crosses (squared distance at most 0.75) is a wall.
//!
//! - [`trace_exterior`]: OpenVDB's `traceExteriorBoundaries`. OpenVDB sweeps every leaf
//!   line along each axis from the leaves with no neighbour on that side, marking voxels
//!   until a wall, then floods the marks within leaves and across leaf faces (a leaf's
//!   neighbour is the next leaf along the axis, however far) until nothing changes. The
//!   result is the set of non-wall voxels connected to the outer faces of the shell
//!   through non-wall voxels, whatever the order; that set is computed here by one
//!   flood from those faces.
//! - [`sign_intersecting`]: OpenVDB's `ComputeIntersectingVoxelSign`: a wall voxel is
//!   outside if an outside neighbour's closest point sees it on the neighbour's side.
//! - [`sign_by_predicate`]: the pluggable alternative to both: the caller's inside test
//!   at each active voxel's centre, the leaf's other voxels by OpenVDB's leaf scan.
//! - [`remove_intersecting`]: OpenVDB's `ValidateIntersectingVoxels` and
//!   `RemoveSelfIntersectingSurface`: walls without an outside neighbour stop being walls,
//!   and inside voxels with no wall or outside neighbour (the shell of a surface that lies
//!   inside the solid) are dropped.

use glam::DVec3;
use rayon::prelude::*;

use crate::math::{Coord, Transform};
use crate::tools::flood_fill::FloodFillNode;
use crate::tree::Leaf;

use super::super::level_set::LevelSetValue;
use super::blocks::{Block, Blocks, DIM, NEIGHBOURS, NO_PRIM, SIZE, coord_at, far, offset, step};
use super::geometry::{IndexMesh, normalize};

/// The wall threshold on squared index-space distances.
fn wall<T: LevelSetValue>() -> T {
    T::from_f64(0.75)
}

/// The leaf after `b` along `axis` in direction `dir` (0: -, 1: +), looking as far as the
/// leaves' bounding box (OpenVDB's `LeafNodeConnectivityTable`).
fn neighbour_leaves<T: LevelSetValue>(blocks: &Blocks<T>) -> Vec<[Option<u32>; 6]> {
    let (mut lo, mut hi) = (Coord::MAX, Coord::MIN);
    for b in &blocks.list {
        lo = lo.min(b.origin());
        hi = hi.max(b.origin());
    }
    let (lo, hi) = (lo.to_array(), hi.to_array());
    blocks
        .list
        .par_iter()
        .map(|b| {
            let mut out = [None; 6];
            for axis in 0..3 {
                for dir in 0..2 {
                    let mut c = b.origin().to_array();
                    let delta = if dir == 0 { -DIM } else { DIM };
                    loop {
                        c[axis] += delta;
                        if c[axis] < lo[axis] || c[axis] > hi[axis] {
                            break;
                        }
                        if let Some(i) = blocks.find(Coord::new(c[0], c[1], c[2])) {
                            out[axis * 2 + dir] = Some(i as u32);
                            break;
                        }
                    }
                }
            }
            out
        })
        .collect()
}

/// A leaf's voxels as bits: word `x`, bit `8 y + z` (offset `64 x + 8 y + z`).
type Bits = [u64; 8];

/// Bits with `z == 0` and with `z == 7`.
const Z0: u64 = 0x0101_0101_0101_0101;
const Z7: u64 = Z0 << 7;

/// The voxels on the `dir` face (0: -, 1: +) of `axis`.
fn face(axis: usize, dir: usize) -> Bits {
    match (axis, dir) {
        (0, 0) => [!0, 0, 0, 0, 0, 0, 0, 0],
        (0, _) => [0, 0, 0, 0, 0, 0, 0, !0],
        (1, 0) => [0xFF; 8],
        (1, _) => [0xFF << 56; 8],
        (_, 0) => [Z0; 8],
        _ => [Z7; 8],
    }
}

/// The voxels of `s` on the `dir` face (0: -, 1: +) of `axis`, moved to the opposite
/// face: where they enter the neighbour leaf on that side.
fn across(s: &Bits, axis: usize, dir: usize) -> Bits {
    let mut out = [0u64; 8];
    match (axis, dir) {
        (0, 0) => out[7] = s[0],
        (0, _) => out[0] = s[7],
        (1, 0) => out
            .iter_mut()
            .zip(s)
            .for_each(|(o, w)| *o = (w & 0xFF) << 56),
        (1, _) => out.iter_mut().zip(s).for_each(|(o, w)| *o = w >> 56),
        (_, 0) => out.iter_mut().zip(s).for_each(|(o, w)| *o = (w & Z0) << 7),
        _ => out.iter_mut().zip(s).for_each(|(o, w)| *o = (w & Z7) >> 7),
    }
    out
}

/// The voxels of `free` connected to `seed` within the leaf (face neighbours).
fn flood_within(mut s: Bits, free: &Bits) -> Bits {
    loop {
        let mut grown = [0u64; 8];
        for x in 0..8 {
            let w = s[x];
            let mut g = w | ((w << 1) & !Z0) | ((w >> 1) & !Z7) | (w << 8) | (w >> 8);
            if x > 0 {
                g |= s[x - 1];
            }
            if x < 7 {
                g |= s[x + 1];
            }
            grown[x] = g & free[x];
        }
        if grown == s {
            return s;
        }
        s = grown;
    }
}

/// Marks the exterior: every non-wall voxel connected to an outer face of the shell
/// becomes negative. The flood runs on bit masks, a leaf at a time: grown within the
/// leaf, then carried across its faces to the neighbour leaves.
pub(super) fn trace_exterior<T: LevelSetValue>(blocks: &mut Blocks<T>) {
    let neighbours = neighbour_leaves(blocks);
    let threshold = wall::<T>();
    let free: Vec<Bits> = blocks
        .list
        .par_iter()
        .map(|block| {
            let mut m = [0u64; 8];
            for i in 0..SIZE {
                m[i >> 6] |= ((block.value(i) > threshold) as u64) << (i & 63);
            }
            m
        })
        .collect();
    let mut reached: Vec<Bits> = vec![[0; 8]; free.len()];
    let mut queue: Vec<(u32, Bits)> = Vec::new();
    for (b, around) in neighbours.iter().enumerate() {
        for axis in 0..3 {
            for dir in 0..2 {
                if around[axis * 2 + dir].is_none() {
                    queue.push((b as u32, face(axis, dir)));
                }
            }
        }
    }
    while let Some((b, seed)) = queue.pop() {
        let b = b as usize;
        let open: Bits = std::array::from_fn(|x| free[b][x] & !reached[b][x]);
        let s: Bits = std::array::from_fn(|x| seed[x] & open[x]);
        if s == [0; 8] {
            continue;
        }
        let s = flood_within(s, &open);
        for x in 0..8 {
            reached[b][x] |= s[x];
        }
        for axis in 0..3 {
            for dir in 0..2 {
                if let Some(n) = neighbours[b][axis * 2 + dir] {
                    let next = across(&s, axis, dir);
                    if next != [0; 8] {
                        queue.push((n, next));
                    }
                }
            }
        }
    }
    blocks
        .list
        .par_iter_mut()
        .zip(&reached)
        .for_each(|(block, reached)| {
            for (x, &word) in reached.iter().enumerate() {
                let mut w = word;
                while w != 0 {
                    let i = x * 64 + w.trailing_zeros() as usize;
                    w &= w - 1;
                    block.set(i, block.value(i).negative());
                }
            }
        });
}

/// Flips the wall voxels that an outside neighbour's closest point sees on the
/// neighbour's side to outside.
pub(super) fn sign_intersecting<T: LevelSetValue>(blocks: &mut Blocks<T>, mesh: &IndexMesh) {
    let threshold = wall::<T>();
    let outside = threshold.negative();
    let zero = T::default();
    let flips: Vec<Vec<u16>> = blocks
        .list
        .par_iter()
        .map_init(
            || (vec![(DVec3::ZERO, DVec3::ZERO); 512], vec![false; 512]),
            |(points, done), block| {
                done.fill(false);
                let lo = block.origin();
                let hi = lo.offset(DIM - 1, DIM - 1, DIM - 1);
                let mut flips = Vec::new();
                for i in block.active() {
                    let d = block.value(i);
                    if d < zero || d > threshold {
                        continue;
                    }
                    let ijk = coord_at(lo, i);
                    let xyz = ijk.to_dvec3();
                    let (bmin, bmax) =
                        (ijk.offset(-1, -1, -1).max(lo), ijk.offset(1, 1, 1).min(hi));
                    let mut flip = false;
                    'node: for x in bmin.x..=bmax.x {
                        for y in bmin.y..=bmax.y {
                            for z in bmin.z..=bmax.z {
                                let n = Coord::new(x, y, z);
                                let pos = offset(n);
                                let prim = block.prim[pos];
                                if prim == NO_PRIM || !(block.value(pos) < outside) {
                                    continue;
                                }
                                if !done[pos] {
                                    done[pos] = true;
                                    let nxyz = n.to_dvec3();
                                    let cp = mesh.closest_point(prim as usize, nxyz);
                                    points[pos] = (cp, normalize(nxyz - cp));
                                }
                                let (cp, dir) = points[pos];
                                if dir.dot(normalize(xyz - cp)) > 0.0 {
                                    flip = true;
                                    break 'node;
                                }
                            }
                        }
                    }
                    if !flip {
                        let inside_box = |c: Coord| {
                            c.x >= bmin.x
                                && c.x <= bmax.x
                                && c.y >= bmin.y
                                && c.y <= bmax.y
                                && c.z >= bmin.z
                                && c.z <= bmax.z
                        };
                        for d in NEIGHBOURS {
                            let n = step(ijk, d);
                            if inside_box(n) {
                                continue;
                            }
                            let Some((v, true)) = blocks.probe(n) else {
                                continue;
                            };
                            if !(v < outside) {
                                continue;
                            }
                            let prim = blocks.get(n.aligned(3)).expect("probed").prim[offset(n)];
                            if prim == NO_PRIM {
                                continue;
                            }
                            let nxyz = n.to_dvec3();
                            let cp = mesh.closest_point(prim as usize, nxyz);
                            if normalize(nxyz - cp).dot(normalize(xyz - cp)) > 0.0 {
                                flip = true;
                                break;
                            }
                        }
                    }
                    if flip {
                        flips.push(i as u16);
                    }
                }
                flips
            },
        )
        .collect();
    for (block, flips) in blocks.list.iter_mut().zip(flips) {
        for i in flips {
            let i = i as usize;
            block.set(i, block.value(i).negative());
        }
    }
}

/// Signs the shell by `inside(world point)` at each active voxel's centre; the leaf's
/// inactive voxels take the sign of the active voxel before them in OpenVDB's leaf scan
/// (that of `signedFloodFill`).
pub(super) fn sign_by_predicate<T: LevelSetValue>(
    blocks: &mut Blocks<T>,
    transform: &Transform,
    inside: &(dyn Fn(DVec3) -> bool + Sync),
) {
    blocks.list.par_iter_mut().for_each(|block| {
        let origin = block.origin();
        let active: Vec<usize> = block.active().collect();
        for i in active {
            if !inside(transform.index_to_world(coord_at(origin, i).to_dvec3())) {
                block.set(i, block.value(i).negative());
            }
        }
        block
            .dist
            .signed_flood_fill(far::<T>(), far::<T>().negative());
    });
}

/// Whether some neighbour of voxel `i` of `block` passes `test`, over OpenVDB's
/// `checkNeighbours` set: the 26 neighbours, except that inside the leaf the edge
/// neighbour (+1, 0, -1) is read at (+1, 0, 0) as OpenVDB does; outside the leaf the
/// value of the tree there (the background where no leaf is).
fn any_neighbour<T: LevelSetValue>(
    blocks: &Blocks<T>,
    block: &Block<T>,
    i: usize,
    test: impl Fn(T) -> bool,
) -> bool {
    let ijk = coord_at(block.origin(), i);
    let origin = block.origin();
    NEIGHBOURS.iter().enumerate().any(|(m, &d)| {
        let n = step(ijk, d);
        if n.aligned(3) == origin {
            let n = if m == 6 { step(ijk, NEIGHBOURS[0]) } else { n };
            test(block.value(offset(n)))
        } else {
            test(blocks.probe(n).map_or(far::<T>(), |(v, _)| v))
        }
    })
}

/// Removes the voxels of surfaces inside the solid; see the module documentation.
pub(super) fn remove_intersecting<T: LevelSetValue>(blocks: &mut Blocks<T>) {
    let threshold = wall::<T>();
    let zero = T::default();
    let pushed = threshold + T::from_f64(1e-7);
    let walls: Vec<Vec<u16>> = blocks
        .list
        .par_iter()
        .map(|block| {
            block
                .active()
                .filter(|&i| {
                    let d = block.value(i);
                    !(d < zero || d > threshold || any_neighbour(blocks, block, i, |v| v < zero))
                })
                .map(|i| i as u16)
                .collect()
        })
        .collect();
    for (block, walls) in blocks.list.iter_mut().zip(walls) {
        for i in walls {
            block.set(i as usize, pushed);
        }
    }
    let dropped: Vec<Vec<u16>> = blocks
        .list
        .par_iter()
        .map(|block| {
            block
                .active()
                .filter(|&i| {
                    block.value(i) > threshold
                        && !any_neighbour(blocks, block, i, |v| !(v > threshold))
                })
                .map(|i| i as u16)
                .collect()
        })
        .collect();
    for (block, dropped) in blocks.list.iter_mut().zip(dropped) {
        for i in dropped {
            block.dist.set_active_at(i as usize, false);
        }
    }
    blocks.drop_inactive();
}

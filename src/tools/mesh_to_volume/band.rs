//! Steps 3 to 6: the shell's values become world distances, the band grows to the
//! requested widths with exact distances to the nearest primitives, the values next to
//! the surface are renormalized and the band is trimmed (OpenVDB's `TransformValues`,
//! `ExpandNarrowband`, `Renormalize` and `InactivateValues`).

use rayon::prelude::*;

use crate::math::finite_difference::godunov_norm_sqrd;
use crate::math::{Coord, CoordBBox};
use crate::tree::{Leaf, Tree543};

use super::super::level_set::LevelSetValue;
use super::blocks::{
    Block, Blocks, CoordMap, DIM, NEIGHBOURS, NO_PRIM, SIZE, coord_at, leaf_origin, offset, step,
};
use super::geometry::IndexMesh;

/// Squared index-space values to world distances: outside (negative until now) becomes
/// positive, inside negative; all positive for an unsigned field.
pub(super) fn to_distances<T: LevelSetValue>(blocks: &mut Blocks<T>, dx: T, unsigned: bool) {
    let zero = T::default();
    blocks.list.par_iter_mut().for_each(|block| {
        let active: Vec<usize> = block.active().collect();
        for i in active {
            let v = block.value(i);
            let w = if unsigned || v < zero {
                dx
            } else {
                dx.negative()
            };
            block.set(i, w * v.abs().sqrt());
        }
    });
}

/// The value of the grid at `c`: the leaf's where there is one, else `tiles`' (the tree
/// whose tiles were flood-filled before the band grew; growing adds leaves, never changes
/// a tile).
#[inline]
fn value_at<T: LevelSetValue>(blocks: &Blocks<T>, tiles: &Tree543<T>, c: Coord) -> T {
    match blocks.get(leaf_origin(c)) {
        Some(b) => b.value(offset(c)),
        None => tiles.get_value(c),
    }
}

/// The widths and voxel size of a band, in world units and the value type.
#[derive(Clone, Copy)]
pub(super) struct Widths<T> {
    pub(super) exterior: T,
    pub(super) interior: T,
    pub(super) dx: T,
}

/// A voxel near a mask leaf and its closest primitive (OpenVDB's `Fragment`).
#[derive(Clone, Copy)]
struct Fragment {
    prim: i32,
    at: Coord,
}

/// The fragments of a mask leaf's region, ordered by primitive, and each primitive's run
/// of them (primitive, start, end).
#[derive(Default)]
struct Fragments {
    list: Vec<Fragment>,
    runs: Vec<(i32, u32, u32)>,
}

/// What one mask leaf's pass produced: its updated leaf and the next mask voxels.
struct Grown<T: LevelSetValue> {
    block: Option<Box<Block<T>>>,
    mask: Vec<Coord>,
}

/// The active voxels of the leaves over `region`, ordered by primitive.
fn gather<T: LevelSetValue>(blocks: &Blocks<T>, region: CoordBBox, frags: &mut Fragments) {
    let out = &mut frags.list;
    out.clear();
    let (lo, hi) = (leaf_origin(region.min), leaf_origin(region.max));
    for x in (lo.x..=hi.x).step_by(DIM as usize) {
        for y in (lo.y..=hi.y).step_by(DIM as usize) {
            for z in (lo.z..=hi.z).step_by(DIM as usize) {
                let origin = Coord::new(x, y, z);
                let Some(b) = blocks.get(origin) else {
                    continue;
                };
                let (a, c) = (
                    region.min.max(origin),
                    region.max.min(origin.offset(DIM - 1, DIM - 1, DIM - 1)),
                );
                for i in a.x..=c.x {
                    for j in a.y..=c.y {
                        for k in a.z..=c.z {
                            let at = Coord::new(i, j, k);
                            let o = offset(at);
                            if b.is_on(o) {
                                out.push(Fragment {
                                    prim: b.prim[o],
                                    at,
                                });
                            }
                        }
                    }
                }
            }
        }
    }
    out.sort_by_key(|f| f.prim);
    frags.runs.clear();
    for (k, f) in out.iter().enumerate() {
        match frags.runs.last_mut() {
            Some(run) if run.0 == f.prim => run.2 = k as u32 + 1,
            _ => frags.runs.push((f.prim, k as u32, k as u32 + 1)),
        }
    }
}

/// OpenVDB's `computeDistance`: the world distance from `ijk` to the nearest primitive
/// of the fragments within `limit` (Manhattan) voxels, and that primitive (the smallest
/// index on a tie). The first of the `hints` (the face neighbours' primitives) with such
/// a fragment is measured first; after it every primitive whose bounding sphere lies
/// beyond the best distance so far is skipped, as it cannot be as close, which leaves
/// the result as OpenVDB's.
fn nearest<T: LevelSetValue>(
    mesh: &IndexMesh,
    frags: &Fragments,
    hints: &[i32; 6],
    ijk: Coord,
    limit: i32,
    dx: T,
) -> (T, i32) {
    let p = ijk.to_dvec3();
    let within = |run: &(i32, u32, u32)| {
        frags.list[run.1 as usize..run.2 as usize].iter().any(|f| {
            (f.at.x - ijk.x).abs() + (f.at.y - ijk.y).abs() + (f.at.z - ijk.z).abs() <= limit
        })
    };
    // The root of a best squared distance, widened past any rounding of the exact query
    // (whose absolute error grows with the coordinates).
    let slack = 1e-9 * (1.0 + p.abs().max_element());
    let reach = |dist: f64| dist.sqrt() * (1.0 + 1e-9) + slack;
    let (mut dist, mut prim) = (f64::MAX, 0);
    let seed = hints.iter().copied().filter(|&h| h != NO_PRIM).find(|&h| {
        frags
            .runs
            .binary_search_by_key(&h, |r| r.0)
            .is_ok_and(|k| within(&frags.runs[k]))
    });
    if let Some(seed) = seed {
        let d = mesh.distance_squared(seed as usize, p);
        if d < dist {
            (dist, prim) = (d, seed);
        }
    }
    let mut far = reach(dist);
    for run in &frags.runs {
        let n = run.0;
        if Some(n) == seed || mesh.beyond(n as usize, p, far) || !within(run) {
            continue;
        }
        let d = mesh.distance_squared(n as usize, p);
        if d < dist || (d == dist && n < prim) {
            (dist, prim) = (d, n);
            far = reach(dist);
        }
    }
    (T::from_f64(dist.sqrt()) * dx, prim)
}

/// The primitives of the face neighbours of `ijk`: from `block` inside its leaf, from
/// `blocks` outside (hints for [`nearest`]; none may be near enough).
fn neighbour_prims<T: LevelSetValue>(blocks: &Blocks<T>, block: &Block<T>, ijk: Coord) -> [i32; 6] {
    let mut out = [NO_PRIM; 6];
    for (o, &d) in out.iter_mut().zip(&NEIGHBOURS[..6]) {
        let n = step(ijk, d);
        let origin = leaf_origin(n);
        *o = if origin == block.origin() {
            block.prim[offset(n)]
        } else {
            blocks.get(origin).map_or(NO_PRIM, |b| b.prim[offset(n)])
        };
    }
    out
}

/// OpenVDB's `updateVoxel`: sets voxel `ijk` of `block` if its distance is inside the
/// band on its side; true if its neighbours should be visited.
#[allow(clippy::too_many_arguments)]
fn update_voxel<T: LevelSetValue>(
    blocks: &Blocks<T>,
    mesh: &IndexMesh,
    frags: &Fragments,
    block: &mut Block<T>,
    written: &mut [u64; 8],
    ijk: Coord,
    limit: i32,
    w: Widths<T>,
) -> Option<bool> {
    let hints = neighbour_prims(blocks, block, ijk);
    let (distance, prim) = nearest(mesh, frags, &hints, ijk, limit, w.dx);
    let i = offset(ijk);
    let inside = block.value(i) < T::default();
    let (width, value) = if inside {
        (w.interior, distance.negative())
    } else {
        (w.exterior, distance)
    };
    if !(distance < width) {
        return None;
    }
    block.set(i, value);
    block.prim[i] = prim;
    written[i >> 6] |= 1 << (i & 63);
    Some(distance + w.dx < width)
}

/// One mask leaf's growth (OpenVDB's `ExpandNarrowband::operator()` for one leaf).
fn grow_leaf<T: LevelSetValue>(
    blocks: &Blocks<T>,
    tiles: &Tree543<T>,
    mesh: &IndexMesh,
    origin: Coord,
    mask: &[u64; 8],
    w: Widths<T>,
    fragments: &mut Fragments,
) -> Grown<T> {
    let mut grown = Grown {
        block: None,
        mask: Vec::new(),
    };
    let voxels: Vec<Coord> = (0..SIZE)
        .filter(|&i| mask[i >> 6] >> (i & 63) & 1 != 0)
        .map(|i| coord_at(origin, i))
        .collect();
    let Some(&first) = voxels.first() else {
        return grown;
    };
    let mut block = match blocks.get(origin) {
        Some(b) => Box::new(b.clone()),
        None => Block::new(origin, tiles.get_value(origin)),
    };
    let mut region = CoordBBox::new(first, first);
    for &c in &voxels {
        region.expand(c);
    }
    let region = CoordBBox::new(region.min.offset(-1, -1, -1), region.max.offset(1, 1, 1));
    gather(blocks, region, fragments);

    let leaf_box = CoordBBox::new(origin, origin.offset(DIM - 1, DIM - 1, DIM - 1));
    let mut written = [0u64; 8];
    let mut second = [0u64; 8];
    let set = |m: &mut [u64; 8], c: Coord| {
        let i = offset(c);
        m[i >> 6] |= 1 << (i & 63);
    };
    let mut updated = false;
    for &ijk in &voxels {
        let Some(spread) =
            update_voxel(blocks, mesh, fragments, &mut block, &mut written, ijk, 5, w)
        else {
            continue;
        };
        updated = true;
        if !spread {
            continue;
        }
        for (m, &d) in NEIGHBOURS.iter().enumerate() {
            let n = step(ijk, d);
            if leaf_box.contains(n) {
                set(&mut second, n);
            } else if m < 6 {
                grown.mask.push(n);
            }
        }
    }
    if !updated {
        return grown;
    }
    let active = *block.dist.value_mask().words();
    for (s, (a, wr)) in second.iter_mut().zip(active.iter().zip(&written)) {
        *s &= !(a | wr);
    }
    for i in (0..SIZE).filter(|&i| second[i >> 6] >> (i & 63) & 1 != 0) {
        let ijk = coord_at(origin, i);
        if update_voxel(blocks, mesh, fragments, &mut block, &mut written, ijk, 6, w) == Some(true)
        {
            grown
                .mask
                .extend(NEIGHBOURS[..6].iter().map(|&d| step(ijk, d)));
        }
    }
    for (word, wr) in block
        .dist
        .value_mask_mut()
        .words_mut()
        .iter_mut()
        .zip(&written)
    {
        *word |= wr;
    }
    grown.block = Some(block);
    grown
}

/// The inactive face neighbours of the active voxels (OpenVDB's `ConstructVoxelMask`).
fn initial_mask<T: LevelSetValue>(blocks: &Blocks<T>) -> CoordMap<[u64; 8]> {
    let mut mask: CoordMap<[u64; 8]> = CoordMap::default();
    for block in &blocks.list {
        let origin = block.origin();
        for i in block.active() {
            let ijk = coord_at(origin, i);
            for &d in &NEIGHBOURS[..6] {
                let n = step(ijk, d);
                if blocks.probe(n).is_some_and(|(_, on)| on) {
                    continue;
                }
                let o = offset(n);
                mask.entry(leaf_origin(n)).or_default()[o >> 6] |= 1 << (o & 63);
            }
        }
    }
    mask
}

/// Grows the band to the widths (OpenVDB's expansion loop): each pass computes exact
/// distances at the mask voxels and their neighbours, then the mask moves outwards;
/// at most `max_passes` passes.
pub(super) fn grow<T: LevelSetValue>(
    blocks: &mut Blocks<T>,
    tiles: &Tree543<T>,
    mesh: &IndexMesh,
    w: Widths<T>,
    max_passes: u64,
) {
    let mut mask = initial_mask(blocks);
    let mut passes = 0u64;
    while !mask.is_empty() {
        let mut leaves: Vec<(Coord, [u64; 8])> = mask.drain().collect();
        leaves.sort_unstable_by_key(|(o, _)| o.to_array());
        for (origin, m) in &mut leaves {
            if let Some(b) = blocks.get(*origin) {
                for (word, on) in m.iter_mut().zip(b.dist.value_mask().words()) {
                    *word &= !on;
                }
            }
        }
        let grown: Vec<Grown<T>> = leaves
            .par_iter()
            .map_init(Fragments::default, |fragments, (origin, m)| {
                grow_leaf(blocks, tiles, mesh, *origin, m, w, fragments)
            })
            .collect();
        for g in grown {
            if let Some(b) = g.block {
                blocks.put(b);
            }
            for n in g.mask {
                let o = offset(n);
                mask.entry(leaf_origin(n)).or_default()[o >> 6] |= 1 << (o & 63);
            }
        }
        passes += 1;
        if passes >= max_passes {
            break;
        }
    }
}

/// OpenVDB's renormalization of a signed band: shifted by -0.8 voxel, one step of
/// Godunov's `phi - dx S(phi) (|grad phi| - 1)` kept where it lowers a value, shifted
/// back (less 1e-7).
pub(super) fn renormalize<T: LevelSetValue>(blocks: &mut Blocks<T>, tiles: &Tree543<T>, dx: T) {
    let shift = T::from_f64(0.8 * dx.to_f64());
    let add = |blocks: &mut Blocks<T>, by: T| {
        blocks.list.par_iter_mut().for_each(|block| {
            let active: Vec<usize> = block.active().collect();
            for i in active {
                block.set(i, block.value(i) + by);
            }
        });
    };
    add(blocks, shift.negative());
    let one = T::from_f64(1.0);
    let inv_dx = one / dx;
    let zero = T::default();
    let steps: Vec<Vec<T>> = blocks
        .list
        .par_iter()
        .map(|block| {
            let origin = block.origin();
            block
                .active()
                .map(|i| {
                    let ijk = coord_at(origin, i);
                    let at = |d: (i32, i32, i32)| {
                        let n = step(ijk, d);
                        if leaf_origin(n) == origin {
                            block.value(offset(n))
                        } else {
                            value_at(blocks, tiles, n)
                        }
                    };
                    let phi0 = block.value(i);
                    let up = [
                        at((1, 0, 0)) - phi0,
                        at((0, 1, 0)) - phi0,
                        at((0, 0, 1)) - phi0,
                    ];
                    let down = [
                        phi0 - at((-1, 0, 0)),
                        phi0 - at((0, -1, 0)),
                        phi0 - at((0, 0, -1)),
                    ];
                    let norm_sq = godunov_norm_sqrd(phi0 > zero, down, up);
                    let diff = norm_sq.sqrt() * inv_dx - one;
                    let s = phi0 / (phi0 * phi0 + norm_sq).sqrt();
                    phi0 - dx * s * diff
                })
                .collect()
        })
        .collect();
    blocks
        .list
        .par_iter_mut()
        .zip(steps)
        .for_each(|(block, steps)| {
            let active: Vec<usize> = block.active().collect();
            for (i, s) in active.into_iter().zip(steps) {
                let v = block.value(i);
                if s < v {
                    block.set(i, s);
                }
            }
        });
    add(blocks, shift - T::from_f64(1e-7));
}

/// Deactivates the values beyond the band (OpenVDB's `InactivateValues`): at or below
/// `-interior` inside, at or above `exterior` outside, set to those limits.
pub(super) fn trim<T: LevelSetValue>(blocks: &mut Blocks<T>, exterior: T, interior: T) {
    let (ex, inside) = (exterior, interior.negative());
    let zero = T::default();
    blocks.list.par_iter_mut().for_each(|block| {
        let active: Vec<usize> = block.active().collect();
        for i in active {
            let v = block.value(i);
            if v < zero {
                if !(v > inside) {
                    block.set(i, inside);
                    block.dist.set_active_at(i, false);
                }
            } else if !(v < ex) {
                block.set(i, ex);
                block.dist.set_active_at(i, false);
            }
        }
    });
}

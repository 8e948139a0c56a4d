//! Adaptivity: merging blocks of surface cells into one point each (OpenVDB's
//! `MergeVoxelRegions`).
//!
//! Inside each leaf, aligned 2^3, then 4^3, then 8^3 blocks of cells are merged into a
//! region (one point, at the average of their points) when the block is topologically
//! safe and flat enough: none of its cells is ambiguous, has two or more points, or has a
//! crossing edge whose other cells are missing; the coarse cell the block forms is
//! manifold (its corner, edge-midpoint, face-centre and centre samples do not make a
//! second sheet); and every pair of unit gradients in it has `1 - n_i . n_j <=
//! adaptivity`. A block that fails blocks every larger block containing it.

use rayon::prelude::*;

use crate::math::Coord;
use crate::tools::level_set::LevelSetValue;

use super::cells::{
    Bits, Cells, EDGES, Input, SIGNS, XEDGE, YEDGE, ZEDGE, bit, inside, local, offset_of, ones,
    point_count, set_bit,
};
use super::tables::{ADAPTABLE, EDGE_GROUPS};

/// The gradient of the input at `ijk` by central differences (OpenVDB's
/// `ISGradient<CD_2ND>`), in single precision, normalised as OpenVDB's `Vec3s::normalize`
/// (left as it is when shorter than 1e-7) and negated if `invert`.
pub(super) fn unit_gradient<T: LevelSetValue>(
    acc: &mut Input<'_, T>,
    ijk: Coord,
    invert: bool,
) -> [f32; 3] {
    let half = T::from_f64(0.5);
    let mut d = |a: Coord, b: Coord| ((acc.get_value(a) - acc.get_value(b)) * half).to_f64() as f32;
    let mut v = [
        d(ijk.offset(1, 0, 0), ijk.offset(-1, 0, 0)),
        d(ijk.offset(0, 1, 0), ijk.offset(0, -1, 0)),
        d(ijk.offset(0, 0, 1), ijk.offset(0, 0, -1)),
    ];
    normalize(&mut v);
    if invert {
        v = v.map(|c| -c);
    }
    v
}

/// OpenVDB's `Vec3s::normalize`: unchanged if the length is at most 1e-7 (or NaN).
pub(super) fn normalize(v: &mut [f32; 3]) {
    let len = ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) as f64).sqrt() as f32;
    if len.abs() > 1e-7 {
        let inv = 1.0 / len;
        for c in v.iter_mut() {
            *c *= inv;
        }
    }
}

#[inline(always)]
pub(super) fn dot(a: &[f32; 3], b: &[f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Whether the coarse cell of size `dim` at `ijk` may be merged: its corner signs are an
/// adaptable configuration and no edge midpoint, face centre or the centre differs from
/// all the corners it lies between (OpenVDB's `isNonManifold`, negated).
fn is_manifold<T: LevelSetValue>(acc: &mut Input<'_, T>, ijk: Coord, iso: T, dim: i32) -> bool {
    let h = dim >> 1;
    let mut at =
        |a: i32, b: i32, c: i32| inside(acc.get_value(ijk.offset(a * h, b * h, c * h)), iso);
    let p = [
        at(0, 0, 0),
        at(2, 0, 0),
        at(2, 0, 2),
        at(0, 0, 2),
        at(0, 2, 0),
        at(2, 2, 0),
        at(2, 2, 2),
        at(0, 2, 2),
    ];
    let signs = p
        .iter()
        .enumerate()
        .fold(0usize, |s, (n, &b)| s | ((b as usize) << n));
    if !ADAPTABLE[signs] {
        return false;
    }
    // Sample points (in half-sizes) and the corners each lies between.
    type Sample = ((i32, i32, i32), &'static [usize]);
    const SAMPLES: [Sample; 19] = [
        ((1, 0, 0), &[0, 1]),
        ((2, 0, 1), &[1, 2]),
        ((1, 0, 2), &[2, 3]),
        ((0, 0, 1), &[0, 3]),
        ((1, 2, 0), &[4, 5]),
        ((2, 2, 1), &[5, 6]),
        ((1, 2, 2), &[6, 7]),
        ((0, 2, 1), &[7, 4]),
        ((0, 1, 0), &[0, 4]),
        ((2, 1, 0), &[1, 5]),
        ((2, 1, 2), &[2, 6]),
        ((0, 1, 2), &[3, 7]),
        ((1, 1, 0), &[0, 1, 4, 5]),
        ((2, 1, 1), &[1, 2, 5, 6]),
        ((1, 1, 2), &[2, 3, 6, 7]),
        ((0, 1, 1), &[0, 3, 4, 7]),
        ((1, 0, 1), &[0, 1, 2, 3]),
        ((1, 2, 1), &[4, 5, 6, 7]),
        ((1, 1, 1), &[0, 1, 2, 3, 4, 5, 6, 7]),
    ];
    SAMPLES.iter().all(|&((a, b, c), corners)| {
        let m = at(a, b, c);
        corners.iter().any(|&n| p[n] == m)
    })
}

/// Whether the unit gradients of the block agree within `adaptivity` (OpenVDB's
/// `isMergeable`).
fn is_flat(
    grads: &[[f32; 3]; 512],
    have: &Bits,
    (x0, y0, z0): (i32, i32, i32),
    dim: i32,
    adaptivity: f32,
) -> bool {
    if (adaptivity as f64) < 1e-6 {
        return false;
    }
    let mut norms = Vec::with_capacity((dim * dim * dim) as usize);
    for x in x0..x0 + dim {
        for y in y0..y0 + dim {
            for z in z0..z0 + dim {
                let off = offset_of(x, y, z);
                if bit(have, off) {
                    norms.push(grads[off]);
                }
            }
        }
    }
    norms.iter().all(|ni| {
        norms.iter().all(|nj| {
            (1.0 - dot(ni, nj) as f64).partial_cmp(&(adaptivity as f64))
                != Some(std::cmp::Ordering::Greater)
        })
    })
}

/// The region of each surface cell, leaf by leaf: 0 for a cell left alone, else a region
/// id (from 1 per leaf) shared by the cells merged into one point.
pub(super) fn merge_regions<T: LevelSetValue>(
    input: &crate::tree::Tree<crate::tree::Upper<T>>,
    cells: &Cells,
    iso: T,
    adaptivity: f32,
    invert: bool,
) -> Vec<[u32; 512]> {
    cells
        .leaves
        .par_iter()
        .map_init(
            || (input.read_accessor(), cells.cursor()),
            |(acc, cursor), leaf| {
                let origin = leaf.origin;
                let block_of = |off: usize| {
                    let (x, y, z) = local(off);
                    offset_of(x & !1, y & !1, z & !1)
                };
                let mut mask: Bits = [0; 8];
                for off in ones(&leaf.mask) {
                    let flags = leaf.flags[off];
                    let signs = (flags & SIGNS) as usize;
                    if !ADAPTABLE[signs] || EDGE_GROUPS[signs][0] > 1 {
                        set_bit(&mut mask, block_of(off));
                    } else if flags & EDGES != 0 {
                        let (x, y, z) = local(off);
                        let ijk = origin.offset(x, y, z);
                        let mut around: Vec<(i32, i32, i32)> = Vec::with_capacity(9);
                        if flags & XEDGE != 0 {
                            around.extend([(0, -1, 0), (0, -1, -1), (0, 0, -1)]);
                        }
                        if flags & YEDGE != 0 {
                            around.extend([(0, 0, -1), (-1, 0, -1), (-1, 0, 0)]);
                        }
                        if flags & ZEDGE != 0 {
                            around.extend([(0, -1, 0), (-1, -1, 0), (-1, 0, 0)]);
                        }
                        if around
                            .iter()
                            .any(|&(a, b, c)| !cursor.is_on(ijk.offset(a, b, c)))
                        {
                            set_bit(&mut mask, block_of(off));
                        }
                    }
                }
                for x in (0..8).step_by(2) {
                    for y in (0..8).step_by(2) {
                        for z in (0..8).step_by(2) {
                            let off = offset_of(x, y, z);
                            if !bit(&mask, off) && !is_manifold(acc, origin.offset(x, y, z), iso, 2)
                            {
                                set_bit(&mut mask, off);
                            }
                        }
                    }
                }
                let use_gradients = adaptivity < 1.0;
                let mut grads = [[0f32; 3]; 512];
                let mut have: Bits = [0; 8];
                if use_gradients {
                    for off in ones(&leaf.mask) {
                        if !bit(&mask, block_of(off)) {
                            let (x, y, z) = local(off);
                            grads[off] = unit_gradient(acc, origin.offset(x, y, z), invert);
                            set_bit(&mut have, off);
                        }
                    }
                }
                let mut region = [0u32; 512];
                let mut id = 1u32;
                for dim in [2, 4, 8] {
                    let up = !((dim << 1) - 1);
                    for x in (0..8).step_by(dim as usize) {
                        for y in (0..8).step_by(dim as usize) {
                            for z in (0..8).step_by(dim as usize) {
                                let off = offset_of(x, y, z);
                                // At dim 2 the manifold test already set the mask.
                                let blocked = bit(&mask, off)
                                    || (dim > 2
                                        && !is_manifold(acc, origin.offset(x, y, z), iso, dim))
                                    || (use_gradients
                                        && !is_flat(&grads, &have, (x, y, z), dim, adaptivity));
                                if blocked {
                                    set_bit(&mut mask, offset_of(x & up, y & up, z & up));
                                } else {
                                    for bx in x..x + dim {
                                        for by in y..y + dim {
                                            for bz in z..z + dim {
                                                region[offset_of(bx, by, bz)] = id;
                                            }
                                        }
                                    }
                                    id += 1;
                                }
                            }
                        }
                    }
                }
                region
            },
        )
        .collect()
}

/// The number of points of each leaf: one per point of each unmerged cell, one per region
/// (OpenVDB's `AdaptiveLeafNodePointCount`; without regions, `LeafNodePointCount`).
pub(super) fn point_counts(cells: &Cells, regions: Option<&[[u32; 512]]>) -> Vec<u32> {
    cells
        .leaves
        .par_iter()
        .enumerate()
        .map(|(n, leaf)| {
            let mut count = 0u32;
            let mut ids = Vec::new();
            for off in ones(&leaf.mask) {
                match regions.map_or(0, |r| r[n][off]) {
                    0 => count += point_count((leaf.flags[off] & SIGNS) as u8),
                    id => ids.push(id),
                }
            }
            ids.sort_unstable();
            ids.dedup();
            count + ids.len() as u32
        })
        .collect()
}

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

use crate::math::operators::Neighbours;
use crate::tools::halo::Halo;
use crate::tools::level_set::LevelSetValue;

use super::cells::{
    Bits, Cells, SIGNS, XEDGE, YEDGE, ZEDGE, bit, inside, local, offset_of, ones, point_count,
    set_bit,
};
use super::tables::{ADAPTABLE, EDGE_GROUPS};

/// The gradient at a voxel by central differences (OpenVDB's `ISGradient<CD_2ND>`) from
/// `at(dx, dy, dz)`, its neighbours' values, in single precision, normalised as OpenVDB's
/// `Vec3s::normalize` (left as it is when shorter than 1e-7) and negated if `invert`.
pub(super) fn unit_gradient<T: LevelSetValue>(
    mut at: impl FnMut(i32, i32, i32) -> T,
    invert: bool,
) -> [f32; 3] {
    let half = T::from_f64(0.5);
    let mut d = |a: (i32, i32, i32), b: (i32, i32, i32)| {
        ((at(a.0, a.1, a.2) - at(b.0, b.1, b.2)) * half).to_f64() as f32
    };
    let mut v = [
        d((1, 0, 0), (-1, 0, 0)),
        d((0, 1, 0), (0, -1, 0)),
        d((0, 0, 1), (0, 0, -1)),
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

/// Whether the coarse cell of size `dim` at leaf offset `off` may be merged: its corner
/// signs are an adaptable configuration and no edge midpoint, face centre or the centre
/// differs from all the corners it lies between (OpenVDB's `isNonManifold`, negated).
fn is_manifold<T: LevelSetValue>(halo: &Halo<T>, off: usize, iso: T, dim: i32) -> bool {
    let h = dim >> 1;
    let n = halo.at(off);
    let at = |a: i32, b: i32, c: i32| inside(n.at(a * h, b * h, c * h), iso);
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

/// The smallest `d` with `1 - d <= adaptivity` as OpenVDB evaluates it (in double
/// precision): since `1 - d` falls as `d` grows, rounding included, two unit gradients
/// agree within `adaptivity` exactly when their dot product is not below it.
fn flat_threshold(adaptivity: f32) -> f32 {
    debug_assert!((0.0..1.0).contains(&adaptivity), "a threshold below 1");
    let a = adaptivity as f64;
    let agrees = |d: f32| 1.0 - d as f64 <= a;
    // Below 1, 1 - a is positive, and so are its neighbours: one bit step is one ulp.
    let (up, down) = (
        |t: f32| f32::from_bits(t.to_bits() + 1),
        |t: f32| f32::from_bits(t.to_bits() - 1),
    );
    let mut t = (1.0 - a) as f32;
    while !agrees(t) {
        t = up(t);
    }
    while agrees(down(t)) {
        t = down(t);
    }
    t
}

/// A thread's buffers, reused from leaf to leaf.
struct Scratch<T> {
    /// The input leaf with a one-voxel halo.
    halo: Halo<T>,
    /// The unit gradient of each surface cell that may merge.
    grads: Box<[[f32; 3]; 512]>,
    /// One block's gradients, by component.
    norms: [Vec<f32>; 3],
}

/// Whether the unit gradients of the block agree within the adaptivity whose
/// [`flat_threshold`] is `threshold`, none below an adaptivity of 1e-6 (OpenVDB's
/// `isMergeable`: every ordered pair, which the symmetric dot product halves). A NaN
/// product agrees, as in OpenVDB.
fn is_flat<T>(
    scratch: &mut Scratch<T>,
    have: &Bits,
    (x0, y0, z0): (i32, i32, i32),
    dim: i32,
    threshold: Option<f32>,
) -> bool {
    let Some(threshold) = threshold else {
        return false;
    };
    let [xs, ys, zs] = &mut scratch.norms;
    xs.clear();
    ys.clear();
    zs.clear();
    for x in x0..x0 + dim {
        for y in y0..y0 + dim {
            for z in z0..z0 + dim {
                let off = offset_of(x, y, z);
                if bit(have, off) {
                    let [gx, gy, gz] = scratch.grads[off];
                    xs.push(gx);
                    ys.push(gy);
                    zs.push(gz);
                }
            }
        }
    }
    let (xs, ys, zs) = (&xs[..], &ys[..xs.len()], &zs[..xs.len()]);
    (0..xs.len()).all(|i| {
        let (x, y, z) = (xs[i], ys[i], zs[i]);
        let mut apart = false;
        for j in i..xs.len() {
            apart |= x * xs[j] + y * ys[j] + z * zs[j] < threshold;
        }
        !apart
    })
}

/// A cell's offset from another.
type Offset = (i32, i32, i32);

/// The cells around each crossing edge of a cell, by edge flag: for a crossing edge they
/// must all be surface cells for the cell to merge.
const AROUND: [(u16, [Offset; 3]); 3] = [
    (XEDGE, [(0, -1, 0), (0, -1, -1), (0, 0, -1)]),
    (YEDGE, [(0, 0, -1), (-1, 0, -1), (-1, 0, 0)]),
    (ZEDGE, [(0, -1, 0), (-1, -1, 0), (-1, 0, 0)]),
];

/// The region of each surface cell, leaf by leaf: 0 for a cell left alone, else a region
/// id (from 1 per leaf) shared by the cells merged into one point.
pub(super) fn merge_regions<T: LevelSetValue>(
    input: &crate::tree::Tree<crate::tree::Upper<T>>,
    cells: &Cells,
    iso: T,
    adaptivity: f32,
    invert: bool,
) -> Vec<[u32; 512]> {
    let use_gradients = adaptivity < 1.0;
    // OpenVDB's `isMergeable` merges nothing below 1e-6; from 1 on, gradients are not
    // compared at all.
    let threshold =
        (use_gradients && (adaptivity as f64) >= 1e-6).then(|| flat_threshold(adaptivity));
    cells
        .leaves
        .par_iter()
        .map_init(
            || {
                let scratch = Scratch {
                    halo: Halo::new(1),
                    grads: Box::new([[0.0; 3]; 512]),
                    norms: Default::default(),
                };
                (input.read_accessor(), cells.cursor(), scratch)
            },
            |(acc, cursor, scratch), leaf| {
                let origin = leaf.origin;
                scratch.halo.load(acc, origin);
                let block_of = |off: usize| {
                    let (x, y, z) = local(off);
                    offset_of(x & !1, y & !1, z & !1)
                };
                let mut mask: Bits = [0; 8];
                for off in ones(&leaf.mask) {
                    let flags = leaf.flags[off];
                    let signs = (flags & SIGNS) as usize;
                    let (x, y, z) = local(off);
                    let ijk = origin.offset(x, y, z);
                    let open = !ADAPTABLE[signs]
                        || EDGE_GROUPS[signs][0] > 1
                        || AROUND.iter().any(|&(edge, around)| {
                            flags & edge != 0
                                && around
                                    .iter()
                                    .any(|&(a, b, c)| !cursor.is_on(ijk.offset(a, b, c)))
                        });
                    if open {
                        set_bit(&mut mask, block_of(off));
                    }
                }
                for x in (0..8).step_by(2) {
                    for y in (0..8).step_by(2) {
                        for z in (0..8).step_by(2) {
                            let off = offset_of(x, y, z);
                            if !bit(&mask, off) && !is_manifold(&scratch.halo, off, iso, 2) {
                                set_bit(&mut mask, off);
                            }
                        }
                    }
                }
                let mut have: Bits = [0; 8];
                if use_gradients {
                    for off in ones(&leaf.mask) {
                        if !bit(&mask, block_of(off)) {
                            let n = scratch.halo.at(off);
                            scratch.grads[off] = unit_gradient(|a, b, c| n.at(a, b, c), invert);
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
                                    || (dim > 2 && !is_manifold(&scratch.halo, off, iso, dim))
                                    || (use_gradients
                                        && !is_flat(scratch, &have, (x, y, z), dim, threshold));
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The threshold splits dot products exactly where OpenVDB's double-precision test
    /// `1 - d > adaptivity` flips, for adaptivities from tiny to nearly 1.
    #[test]
    fn flat_threshold_matches_the_double_test() {
        for a in [1e-6f32, 3e-5, 0.01, 0.1, 0.3, 0.5, 0.75, 0.999_999] {
            let t = flat_threshold(a);
            let agrees = |d: f32| {
                (1.0 - d as f64).partial_cmp(&(a as f64)) != Some(std::cmp::Ordering::Greater)
            };
            let below = f32::from_bits(t.to_bits() - 1);
            assert!(agrees(t) && !agrees(below), "adaptivity {a}");
            let mut d = -1.0f32;
            while d <= 1.0 {
                assert_eq!(agrees(d), d >= t, "adaptivity {a}, dot {d}");
                d += 1.0 / 4096.0 + f32::EPSILON;
            }
        }
    }
}

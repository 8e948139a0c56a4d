//! The mesh points: one per edge group of each surface cell, at the average of the
//! group's edge crossings, or one per merged region at the average of its cells' points
//! (OpenVDB's `ComputePoints`), computed in double precision and stored as f32 in world
//! space.

use glam::{DVec3, Vec3};
use rayon::prelude::*;

use crate::math::Transform;
use crate::tools::halo::Halo;
use crate::tools::level_set::LevelSetValue;
use crate::tree::{Tree, Upper};

use super::cells::{Cells, SIGNS, cell_values, local, ones};
use super::tables::EDGE_GROUPS;
use super::{filled, runs};

/// Per edge (1..=12 of [`EDGE_GROUPS`]): its two corners, the axis it runs along and the
/// cell-relative position of its other two coordinates.
const EDGES: [(usize, usize, usize, [f64; 3]); 12] = [
    (0, 1, 0, [0.0, 0.0, 0.0]),
    (1, 2, 2, [1.0, 0.0, 0.0]),
    (3, 2, 0, [0.0, 0.0, 1.0]),
    (0, 3, 2, [0.0, 0.0, 0.0]),
    (4, 5, 0, [0.0, 1.0, 0.0]),
    (5, 6, 2, [1.0, 1.0, 0.0]),
    (7, 6, 0, [0.0, 1.0, 1.0]),
    (4, 7, 2, [0.0, 1.0, 0.0]),
    (0, 4, 1, [0.0, 0.0, 0.0]),
    (1, 5, 1, [1.0, 0.0, 0.0]),
    (2, 6, 1, [1.0, 0.0, 1.0]),
    (3, 7, 1, [0.0, 0.0, 1.0]),
];

/// The cell-relative point of edge group `group` of a cell: the average of the group's
/// crossings, each at `(iso - v0) / (v1 - v0)` along its edge (OpenVDB's
/// `computePoint`, summed in the same order).
fn group_point(values: &[f64; 8], signs: u8, group: u8, iso: f64) -> [f64; 3] {
    let row = &EDGE_GROUPS[signs as usize];
    let mut avg = [0.0f64; 3];
    let mut samples = 0u32;
    for (e, &(a, b, axis, at)) in EDGES.iter().enumerate() {
        if row[e + 1] != group {
            continue;
        }
        let t = (iso - values[a]) / (values[b] - values[a]);
        for (c, s) in avg.iter_mut().enumerate() {
            // Adding the zero coordinates is exact, so the sums match OpenVDB's.
            *s += if c == axis { t } else { at[c] };
        }
        samples += 1;
    }
    if samples > 1 {
        let w = 1.0 / samples as f64;
        avg = avg.map(|s| s * w);
    }
    avg
}

/// A vertex position reached NaN or infinity (OpenVDB throws `ValueError`).
pub(super) struct NonFinite;

/// Computes the points of every leaf (leaf `n` has `counts[n]`, after those of the
/// leaves before it), and turns the region ids in `index` (0 for unmerged cells) into
/// point indices: the first point of an unmerged cell, the region's point for merged
/// ones.
pub(super) fn compute_points<T: LevelSetValue>(
    input: &Tree<Upper<T>>,
    transform: &Transform,
    cells: &Cells,
    index: &mut [[u32; 512]],
    counts: &[u32],
    iso: f64,
) -> Result<Vec<Vec3>, NonFinite> {
    let mut points = filled(Vec3::ZERO, counts.iter().map(|&c| c as usize).sum());
    // Each leaf writes its own run of the points, which starts at `base`.
    let bases = counts.iter().scan(0u32, |sum, &c| {
        let base = *sum;
        *sum += c;
        Some(base)
    });
    let runs: Vec<(&mut [Vec3], u32)> = runs(&mut points, counts.iter().map(|&c| c as usize))
        .into_iter()
        .zip(bases)
        .collect();
    cells
        .leaves
        .par_iter()
        .zip(index.par_iter_mut())
        .zip(runs.into_par_iter())
        .map_init(
            || (input.read_accessor(), Halo::forward(1)),
            |(acc, halo), ((leaf, index), (out, base))| {
                halo.load(acc, leaf.origin);
                // The next point's place in `out`.
                let mut k = 0usize;
                let mut regions: Vec<(u32, usize)> = Vec::new();
                let values_at = |off: usize| {
                    let (x, y, z) = local(off);
                    let ijk = leaf.origin.offset(x, y, z);
                    (ijk, cell_values(halo, off).map(|v| v.to_f64()))
                };
                for off in ones(&leaf.mask) {
                    if index[off] != 0 {
                        regions.push((index[off], off));
                        continue;
                    }
                    index[off] = base + k as u32;
                    let signs = (leaf.flags[off] & SIGNS) as u8;
                    let (ijk, values) = values_at(off);
                    let xyz = ijk.to_dvec3();
                    for group in 1..=EDGE_GROUPS[signs as usize][0] {
                        let p = group_point(&values, signs, group, iso);
                        if !p.iter().all(|c| c.is_finite()) {
                            return Err(NonFinite);
                        }
                        out[k] = transform
                            .index_to_world(DVec3::from_array(p) + xyz)
                            .as_vec3();
                        k += 1;
                    }
                }
                // Regions in id order, their cells in offset order (a std::map of lists).
                regions.sort_by_key(|r| r.0);
                for run in regions.chunk_by(|a, b| a.0 == b.0) {
                    let mut avg = [0.0f64; 3];
                    for &(_, off) in run {
                        index[off] = base + k as u32;
                        let signs = (leaf.flags[off] & SIGNS) as u8;
                        let (ijk, values) = values_at(off);
                        let p = group_point(&values, signs, 1, iso);
                        let ijk = ijk.to_dvec3().to_array();
                        for c in 0..3 {
                            avg[c] += ijk[c] + p[c];
                        }
                    }
                    if run.len() > 1 {
                        let w = 1.0 / run.len() as f64;
                        avg = avg.map(|s| s * w);
                    }
                    out[k] = transform.index_to_world(DVec3::from_array(avg)).as_vec3();
                    k += 1;
                }
                debug_assert_eq!(k, out.len(), "the leaf's point count");
                Ok(())
            },
        )
        .collect::<Result<(), NonFinite>>()?;
    Ok(points)
}

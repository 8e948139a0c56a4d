//! Resampling a grid into another transform's index space (OpenVDB's
//! `tools::resampleToMatch` and `doResampleToMatch` of `tools/GridTransformer.h`) with
//! the point, box and quadratic samplers of [`super::sampler`].
//!
//! [`resample_grid`] is OpenVDB's `doResampleToMatch` for affine transforms, as its
//! `GridResampler` computes it serially:
//!
//! - every input tile that is active or not the background (not for level sets), then
//!   every leaf, maps its box of input voxels (a leaf's box is 9 voxels wide, as
//!   OpenVDB's) through the input-to-output index map; the output voxels of the enclosing
//!   box, widened by the sampler's radius, are sampled at their preimage;
//! - a sample is active if any voxel of its stencil is (point: the nearest voxel); an
//!   active sample is written active, an inactive one only over a voxel not already
//!   active; samples inside a tile's box widened by the radius take the tile's value and
//!   state (OpenVDB's `TileSampler`, whose box `expand(-radius)` grows);
//! - for a level set the leaves are clipped to the active voxels' bounding box and the
//!   result is pruned as a level set and signed-flood-filled;
//! - shrinking by more than half along an axis (box and quadratic samplers) goes through
//!   successive halvings first, as OpenVDB's mipmapping does (for transforms without
//!   rotation or shear; others are sampled directly);
//! - equal transforms copy the tree (point and box samplers, OpenVDB's "consistent"
//!   ones).
//!
//! Positions are computed directly (`preimage = t + x dx + y dy + z dz`), not by
//! OpenVDB's running sums: the results are bit-identical to OpenVDB's wherever those sums
//! are exact (voxel sizes and offsets that are dyadic fractions, as in the tests), and
//! otherwise within rounding of the sample positions (about 1e-15 voxel). OpenVDB's
//! threaded run can leave different inactive values where its per-thread trees are
//! merged; the serial run is the reference.
//!
//! [`resample_to_match`] is `resampleToMatch`: the same for every grid but level sets,
//! which are rebuilt through a mesh on the new voxels as OpenVDB does
//! ([`super::level_set_rebuild`], `levelSetRebuild`).

use std::collections::HashMap;

use glam::{DAffine3, DMat3, DVec3};
use rayon::prelude::*;

use crate::math::{Coord, CoordBBox, Transform};
use crate::tree::{Grid, Leaf, Leaf3, Node, ReadAccessor, RootSlot, Tree, Upper, Value};

use super::level_set::LevelSetValue;
use super::sampler::Interpolate;
use super::{level_set_rebuild, prune_level_set, signed_flood_fill};

/// The interpolation of [`resample_grid`] (OpenVDB's `PointSampler`, `BoxSampler`,
/// `QuadraticSampler`).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum SamplerKind {
    /// The nearest voxel (radius 0).
    Point,
    /// Trilinear over 8 voxels (radius 1).
    Box,
    /// Triquadratic over 27 voxels (radius 1).
    Quadratic,
}

impl SamplerKind {
    fn radius(self) -> i32 {
        match self {
            SamplerKind::Point => 0,
            _ => 1,
        }
    }
}

/// Why a resampling was refused.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum ResampleError {
    /// The output covers more than 2^31 voxels per axis, or an input tile maps to more
    /// than 2^36 output voxels (OpenVDB samples tiles voxel by voxel).
    TooLarge,
    /// The level-set renormalization refused the grid (non-uniform voxels, a negative
    /// background).
    NotALevelSet,
}

impl std::fmt::Display for ResampleError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ResampleError::TooLarge => {
                f.write_str("the resampled grid would cover too many voxels")
            }
            ResampleError::NotALevelSet => f.write_str(
                "a level set needs uniform voxels, a positive background and finite values near its surface to be resampled",
            ),
        }
    }
}

impl std::error::Error for ResampleError {}

/// The value and the active state of the sample at `p` (OpenVDB's `Sampler::sample`:
/// active if any voxel of the stencil is).
fn sample<T: LevelSetValue + Interpolate>(
    acc: &mut ReadAccessor<'_, Upper<T>>,
    kind: SamplerKind,
    p: DVec3,
) -> (T, bool) {
    match kind {
        SamplerKind::Point => {
            let r = p.round();
            acc.probe_value(Coord::new(r.x as i32, r.y as i32, r.z as i32))
        }
        SamplerKind::Box => {
            let f = p.floor();
            let lo = Coord::new(f.x as i32, f.y as i32, f.z as i32);
            let w = p - f;
            let (d, on) = stencil::<T, 2>(acc, lo);
            let lerp = T::lerp;
            let plane = |x: usize| {
                lerp(
                    lerp(d[x][0][0], d[x][0][1], w.z),
                    lerp(d[x][1][0], d[x][1][1], w.z),
                    w.y,
                )
            };
            (lerp(plane(0), plane(1), w.x), on)
        }
        SamplerKind::Quadratic => {
            let f = p.floor();
            let lo = Coord::new(f.x as i32 - 1, f.y as i32 - 1, f.z as i32 - 1);
            let w = p - f;
            let (d, on) = stencil::<T, 3>(acc, lo);
            let vx: [T; 3] = std::array::from_fn(|x| {
                let vy: [T; 3] = std::array::from_fn(|y| T::parabola(d[x][y], w.z));
                T::parabola(vy, w.y)
            });
            (T::parabola(vx, w.x), on)
        }
    }
}

/// The `N^3` values from `lo` (x slowest) and whether any is active.
#[inline(always)]
fn stencil<T: LevelSetValue, const N: usize>(
    acc: &mut ReadAccessor<'_, Upper<T>>,
    lo: Coord,
) -> ([[[T; N]; N]; N], bool) {
    let fits = |v: i32| (v & 7) + N as i32 <= 8;
    if fits(lo.x)
        && fits(lo.y)
        && fits(lo.z)
        && let Some(leaf) = acc.probe_leaf(lo)
    {
        let base = Leaf3::<T>::coord_to_offset(lo);
        let mut on = false;
        let d = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                std::array::from_fn(|k| {
                    let o = base + i * 64 + j * 8 + k;
                    on |= leaf.is_on_at(o);
                    leaf.value_at(o)
                })
            })
        });
        return (d, on);
    }
    let mut on = false;
    let d = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            std::array::from_fn(|k| {
                let (v, a) = acc.probe_value(lo.offset(i as i32, j as i32, k as i32));
                on |= a;
                v
            })
        })
    });
    (d, on)
}

/// One box of input voxels and what its samples are: a leaf's (samples of the grid) or
/// a tile's (its value and state inside its widened box).
#[derive(Clone, Copy)]
struct Source<T> {
    /// Output voxels it writes.
    out: CoordBBox,
    /// For a tile: its input box widened by the sampler radius, its value and state.
    tile: Option<(DVec3, DVec3, T, bool)>,
}

/// The output box of the input voxels `bbox` (OpenVDB's `transformBBox` bounds).
fn out_box(fwd: &DAffine3, bbox: &CoordBBox, r: i32) -> Result<CoordBBox, ResampleError> {
    let lo = bbox.min.to_dvec3();
    let hi = bbox.max.to_dvec3() + 1.0;
    let mut mn = DVec3::splat(f64::INFINITY);
    let mut mx = DVec3::splat(f64::NEG_INFINITY);
    for i in 0..8 {
        let c = DVec3::new(
            if i & 1 != 0 { hi.x } else { lo.x },
            if i & 2 != 0 { hi.y } else { lo.y },
            if i & 4 != 0 { hi.z } else { lo.z },
        );
        let p = fwd.transform_point3(c);
        mn = mn.min(p);
        mx = mx.max(p);
    }
    let (mn, mx) = (mn.floor() - r as f64, mx.ceil() + r as f64);
    let lim = (i32::MIN as f64 + 16.0)..=(i32::MAX as f64 - 16.0);
    if !mn
        .to_array()
        .iter()
        .chain(mx.to_array().iter())
        .all(|v| lim.contains(v))
    {
        return Err(ResampleError::TooLarge);
    }
    Ok(CoordBBox {
        min: Coord::new(mn.x as i32, mn.y as i32, mn.z as i32),
        max: Coord::new(mx.x as i32, mx.y as i32, mx.z as i32),
    })
}

/// An output leaf's origin and the tile and leaf boxes that touch it.
type LeafWork = (Coord, (Vec<u32>, Vec<u32>));

/// The tiles of `tree` in OpenVDB's value-iteration order: root, upper and lower tiles.
fn tiles<T: Value>(tree: &Tree<Upper<T>>) -> Vec<(CoordBBox, T, bool)> {
    let mut out = Vec::new();
    let boxed = |origin: Coord, dim: u32| CoordBBox::from_origin_dim(origin, dim);
    for (key, slot) in tree.root().entries() {
        match slot {
            RootSlot::Tile { value, active } => out.push((boxed(key, 4096), *value, *active)),
            RootSlot::Child(upper) => {
                for i in 0..Upper::<T>::SIZE {
                    match upper.child(i) {
                        Some(lower) => {
                            for j in 0..crate::tree::Lower::<T>::SIZE {
                                if !lower.child_mask().is_on(j) {
                                    let (v, a) = lower.tile(j);
                                    out.push((boxed(lower.offset_to_origin(j), 8), v, a));
                                }
                            }
                        }
                        None => {
                            let (v, a) = upper.tile(i);
                            out.push((boxed(upper.offset_to_origin(i), 128), v, a));
                        }
                    }
                }
            }
        }
    }
    out
}

/// OpenVDB's `GridResampler::applyTransform` for the input-to-output index map `fwd`:
/// a new tree with `input`'s background.
fn apply<T: LevelSetValue + Interpolate>(
    input: &Tree<Upper<T>>,
    level_set: bool,
    fwd: &DAffine3,
    kind: SamplerKind,
) -> Result<Tree<Upper<T>>, ResampleError> {
    let background = input.background();
    let inv = fwd.inverse();
    let r = kind.radius();
    // The boxes, in OpenVDB's serial order: tiles, then leaves.
    let mut tile_sources = Vec::new();
    if !level_set {
        for (bbox, value, active) in tiles(input) {
            if !active && value.is_approx_equal(background) {
                continue;
            }
            let out = out_box(fwd, &bbox, r)?;
            if out.volume() > 1u128 << 36 {
                return Err(ResampleError::TooLarge);
            }
            let tile = (kind != SamplerKind::Point).then(|| {
                let rr = r as f64;
                (
                    bbox.min.to_dvec3() - rr,
                    bbox.max.to_dvec3() + rr,
                    value,
                    active,
                )
            });
            tile_sources.push(Source { out, tile });
        }
    }
    let clip = if level_set { input.active_bbox() } else { None };
    let mut leaf_boxes = Vec::new();
    for leaf in input.leaves() {
        let o = leaf.origin();
        let mut bbox = CoordBBox {
            min: o,
            max: o.offset(8, 8, 8),
        };
        // OpenVDB clips a level set's leaves to its active voxels (not at all when there
        // are none: its empty box means "no clip").
        if let Some(c) = clip {
            bbox = bbox.intersection(&c);
            if bbox.is_empty() {
                continue;
            }
        }
        leaf_boxes.push(out_box(fwd, &bbox, r)?);
    }

    // Which boxes touch each output leaf.
    let mut by_leaf: HashMap<Coord, (Vec<u32>, Vec<u32>)> = HashMap::new();
    let mut bin = |b: &CoordBBox, index: u32, tile: bool| {
        let lo = b.min.aligned(3);
        let mut x = lo.x as i64;
        while x <= b.max.x as i64 {
            let mut y = lo.y as i64;
            while y <= b.max.y as i64 {
                let mut z = lo.z as i64;
                while z <= b.max.z as i64 {
                    let e = by_leaf
                        .entry(Coord::new(x as i32, y as i32, z as i32))
                        .or_default();
                    if tile {
                        e.0.push(index)
                    } else {
                        e.1.push(index)
                    }
                    z += 8;
                }
                y += 8;
            }
            x += 8;
        }
    };
    for (i, s) in tile_sources.iter().enumerate() {
        bin(&s.out, i as u32, true);
    }
    for (i, b) in leaf_boxes.iter().enumerate() {
        bin(b, i as u32, false);
    }
    let mut work: Vec<LeafWork> = by_leaf.into_iter().collect();
    work.sort_unstable_by_key(|w| w.0);

    let t0 = inv.translation;
    let (dx, dy, dz) = (inv.matrix3.x_axis, inv.matrix3.y_axis, inv.matrix3.z_axis);
    let at = move |c: Coord| t0 + dx * c.x as f64 + dy * c.y as f64 + dz * c.z as f64;
    let leaves: Vec<Box<Leaf3<T>>> = work
        .par_iter()
        .with_min_len(8)
        .map_init(
            || input.read_accessor(),
            |acc, (origin, (tile_ids, leaf_ids))| {
                let leaf_box = CoordBBox::from_origin_dim(*origin, 8);
                let mut leaf = Box::new(Leaf3::<T>::new_filled(*origin, background, false));
                for &t in tile_ids {
                    let s = &tile_sources[t as usize];
                    let b = s.out.intersection(&leaf_box);
                    for_each(&b, |c| {
                        let p = at(c);
                        let (v, on) = match s.tile {
                            Some((lo, hi, v, a)) if inside(p, lo, hi, T::TOLERANCE) => (v, a),
                            _ => sample(acc, kind, p),
                        };
                        write(&mut leaf, c, v, on);
                    });
                }
                let mut covered = [0u64; 8];
                for &l in leaf_ids {
                    let b = leaf_boxes[l as usize].intersection(&leaf_box);
                    for_each(&b, |c| {
                        let i = Leaf3::<T>::coord_to_offset(c);
                        covered[i >> 6] |= 1 << (i & 63);
                    });
                }
                for (w, &word) in covered.iter().enumerate() {
                    let mut bits = word;
                    while bits != 0 {
                        let i = w * 64 + bits.trailing_zeros() as usize;
                        bits &= bits - 1;
                        let c = leaf.offset_to_coord(i);
                        let (v, on) = sample(acc, kind, at(c));
                        write(&mut leaf, c, v, on);
                    }
                }
                leaf
            },
        )
        .filter(|leaf| (0..512).any(|i| leaf.is_on_at(i) || leaf.value_at(i) != background))
        .collect();
    let mut out = Tree::<Upper<T>>::new(background);
    for leaf in leaves {
        let origin = leaf.origin();
        *out.touch_leaf(origin) = *leaf;
    }
    if level_set {
        prune_level_set(&mut out).map_err(|_| ResampleError::NotALevelSet)?;
        signed_flood_fill(&mut out);
    }
    Ok(out)
}

/// `BBoxd::isInside` with its tolerance.
#[inline(always)]
fn inside(p: DVec3, lo: DVec3, hi: DVec3, t: f64) -> bool {
    p.x > lo.x - t
        && p.x < hi.x + t
        && p.y > lo.y - t
        && p.y < hi.y + t
        && p.z > lo.z - t
        && p.z < hi.z + t
}

/// OpenVDB's write of one sample: active samples always, inactive ones over inactive
/// voxels only.
#[inline(always)]
fn write<T: Value>(leaf: &mut Leaf3<T>, c: Coord, v: T, on: bool) {
    let i = Leaf3::<T>::coord_to_offset(c);
    if on {
        leaf.set_value_at(i, v);
        leaf.set_active_at(i, true);
    } else if !leaf.is_on_at(i) {
        leaf.set_value_at(i, v);
    }
}

fn for_each(b: &CoordBBox, mut f: impl FnMut(Coord)) {
    if b.is_empty() {
        return;
    }
    for x in b.min.x..=b.max.x {
        for y in b.min.y..=b.max.y {
            for z in b.min.z..=b.max.z {
                f(Coord::new(x, y, z));
            }
        }
    }
}

/// The steps of OpenVDB's `GridTransformer`: index maps applied one after the other
/// (successive halvings where a box or quadratic sampler shrinks an axis by more than
/// half, then the remainder), or the map alone.
fn steps(fwd: DAffine3, kind: SamplerKind) -> Vec<DAffine3> {
    let m = fwd.matrix3;
    let diagonal = m.x_axis.y == 0.0
        && m.x_axis.z == 0.0
        && m.y_axis.x == 0.0
        && m.y_axis.z == 0.0
        && m.z_axis.x == 0.0
        && m.z_axis.y == 0.0;
    let scale = DVec3::new(m.x_axis.x, m.y_axis.y, m.z_axis.z);
    if kind == SamplerKind::Point || !diagonal || scale.abs().cmpge(DVec3::splat(0.5)).all() {
        return vec![fwd];
    }
    let mut levels = [0i32; 3];
    let mut remainder = scale;
    for i in 0..3 {
        let s = scale[i].abs();
        if s < 0.5 {
            levels[i] = (-s.ln() / 2f64.ln()).floor() as i32;
            remainder[i] = scale[i] * (1i64 << levels[i]) as f64;
        }
    }
    let mut out = Vec::new();
    while levels.iter().any(|&l| l > 0) {
        let h = DVec3::new(
            if levels[0] > 0 { 0.5 } else { 1.0 },
            if levels[1] > 0 { 0.5 } else { 1.0 },
            if levels[2] > 0 { 0.5 } else { 1.0 },
        );
        out.push(DAffine3::from_mat3(DMat3::from_diagonal(h)));
        levels = levels.map(|l| (l - 1).max(0));
    }
    out.push(DAffine3 {
        matrix3: DMat3::from_diagonal(remainder),
        translation: fwd.translation,
    });
    out
}

/// `input` resampled into the index space of `transform` (OpenVDB's
/// `tools::doResampleToMatch` for affine transforms; see the module docs): a new grid with
/// `transform`, `input`'s background, name and metadata.
///
/// Runs in parallel over output leaves; the result is the same at any thread count.
pub fn resample_grid<T: LevelSetValue + Interpolate>(
    input: &Grid<T>,
    transform: Transform,
    kind: SamplerKind,
) -> Result<Grid<T>, ResampleError> {
    let level_set = input.metadata.get_str("class") == Some("level set");
    let tree = if input.transform == transform && kind != SamplerKind::Quadratic {
        input.tree.clone()
    } else {
        let fwd = transform.affine().inverse() * input.transform.affine();
        let steps = steps(fwd, kind);
        let mut tree = None;
        for (i, step) in steps.iter().enumerate() {
            let from = tree.as_ref().unwrap_or(&input.tree);
            // OpenVDB's intermediate grids have no class: only the first step, from the
            // input, is a level set's.
            let ls = level_set && i == 0;
            tree = Some(apply(from, ls, step, kind)?);
        }
        tree.expect("at least one step")
    };
    Ok(Grid {
        tree,
        transform,
        name: input.name.clone(),
        metadata: input.metadata.clone(),
    })
}

/// `input` resampled into the index space of `transform` as OpenVDB's
/// `tools::resampleToMatch` does: [`resample_grid`] for every grid but level sets; a
/// level set is rebuilt through a mesh on the new voxels with its band's half width in
/// voxels ([`level_set_rebuild`], OpenVDB's `levelSetRebuild`), whatever `kind`.
pub fn resample_to_match<T: LevelSetValue + Interpolate>(
    input: &Grid<T>,
    transform: Transform,
    kind: SamplerKind,
) -> Result<Grid<T>, ResampleError> {
    let level_set = input.metadata.get_str("class") == Some("level set");
    if !level_set {
        return resample_grid(input, transform, kind);
    }
    if input.transform == transform {
        return Ok(input.clone());
    }
    if !(input.transform.has_uniform_voxels() && transform.has_uniform_voxels()) {
        return Err(ResampleError::NotALevelSet);
    }
    // OpenVDB's HalfWidthOp: background * (1 / voxel size), in the value type.
    let half_width =
        T::from_f64(input.tree.background().to_f64() * (1.0 / input.transform.voxel_size().x));
    let hw = half_width.to_f64() as f32;
    level_set_rebuild(input, 0.0, hw, hw, &transform).map_err(|_| ResampleError::NotALevelSet)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tools::level_set_sphere;

    #[test]
    fn identity_copies_and_upsampling_interpolates() {
        let mut g = level_set_sphere::<f32>(5.0, [0.25, 0.0, 0.5], 0.5, 3.0).unwrap();
        g.metadata.insert("class", "fog volume");
        let same = resample_grid(&g, g.transform, SamplerKind::Box).unwrap();
        assert!(same.tree == g.tree);
        let fine = Transform::from_voxel_size(0.25).unwrap();
        for kind in [SamplerKind::Point, SamplerKind::Box, SamplerKind::Quadratic] {
            let r = resample_grid(&g, fine, kind).unwrap();
            // Output voxel 2c sits on input voxel c: every sampler gives its value.
            for v in g.tree.iter_value_on().step_by(7) {
                let c = v.coord;
                let o = Coord::new(2 * c.x, 2 * c.y, 2 * c.z);
                assert_eq!(r.tree.get_value(o), v.value, "{kind:?} at {c}");
                assert!(r.tree.is_value_on(o));
            }
        }
    }

    #[test]
    fn level_sets_stay_distance_fields() {
        let g = level_set_sphere::<f32>(6.0, [0.0; 3], 0.5, 3.0).unwrap();
        let fine = Transform::from_voxel_size(0.25).unwrap();
        let r = resample_to_match(&g, fine, SamplerKind::Box).unwrap();
        assert!((r.tree.background() - 0.75).abs() < 1e-6);
        for v in r.tree.iter_value_on() {
            let c = v.coord;
            let d = 0.25 * ((c.x * c.x + c.y * c.y + c.z * c.z) as f64).sqrt() - 6.0;
            if d.abs() < 0.25 {
                assert!((v.value as f64 - d).abs() < 0.05, "{c}: {} vs {d}", v.value);
            }
        }
    }

    #[test]
    fn same_at_one_and_two_threads() {
        let g = level_set_sphere::<f64>(7.0, [0.1, 0.2, 0.3], 0.5, 3.0).unwrap();
        let t = Transform::from_voxel_size(0.3).unwrap();
        let run = |n| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap()
                .install(|| resample_to_match(&g, t, SamplerKind::Quadratic).unwrap())
        };
        assert!(run(1).tree == run(2).tree);
    }
}

//! Smoothing of the active values of a scalar grid (OpenVDB's `tools::Filter`): mean
//! (box), Gaussian (four box passes) and median filters of a given width, repeated, with
//! an optional alpha mask (OpenVDB's `tools::AlphaMask`). The level-set filters
//! (src/tools/level_set_filter.rs) run the same passes.
//!
//! As in OpenVDB, a box filter of width `w` averages `2w + 1` values along x, then along
//! z, then along y (three passes); the median filter takes the median of the
//! `(2w + 1)^3` values around each voxel. Only the active voxels of leaves change (tiles
//! are not filtered: OpenVDB's default); the stencils read inactive values, tiles and
//! the background as they are. Each pass reads the grid as it was before the pass (a
//! copy of every leaf with a halo of its neighbours) and writes new leaf buffers, so the
//! result does not depend on the thread count.

use std::cell::RefCell;

use glam::DVec3;
use rayon::prelude::*;

use crate::math::operators::Neighbours;
use crate::math::{Coord, Transform};
use crate::tree::{Grid, Leaf, Node, ReadAccessor, Tree543, Upper, Value};

use super::halo::{DIM, Halo};
use super::level_set::LevelSetValue;
use super::sampler::{BoxSampler, Sampler};

/// Why a filter cannot run.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum FilterError {
    /// A width of 0 voxels.
    ZeroWidth,
    /// The mask's range is not `min < max`.
    BadMaskRange,
    /// An offset that is not finite or needs more than `MAX_OFFSET_STEPS` steps.
    BadOffset,
    /// A level-set filter on a grid the level-set tracker refuses.
    Tracker(super::TrackerError),
}

impl std::fmt::Display for FilterError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FilterError::ZeroWidth => write!(f, "a filter width must be at least 1 voxel"),
            FilterError::BadMaskRange => {
                write!(f, "the mask range must have min < max")
            }
            FilterError::BadOffset => write!(
                f,
                "the offset must be finite and at most {} voxels",
                super::MAX_OFFSET_STEPS / 2
            ),
            FilterError::Tracker(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for FilterError {}

impl From<super::TrackerError> for FilterError {
    fn from(e: super::TrackerError) -> Self {
        FilterError::Tracker(e)
    }
}

/// An alpha mask (OpenVDB's `tools::AlphaMask`): where a filter applies and how much.
/// At each voxel the mask's value `m` (read at the voxel when both grids have the same
/// transform, else trilinearly at its world position) gives `a = smoothstep((m - min) /
/// (max - min))` (`3t^2 - 2t^3` on [0, 1]) and `b = 1 - a` (swapped when inverted); the
/// voxel becomes `b * old + a * filtered`, and voxels where `a` is 0 keep their value.
#[derive(Clone, Copy)]
pub struct FilterMask<'m> {
    grid: &'m Grid<f32>,
    min: f32,
    max: f32,
    invert: bool,
}

impl<'m> FilterMask<'m> {
    /// The mask `grid` with OpenVDB's defaults: range [0, 1], not inverted.
    pub fn new(grid: &'m Grid<f32>) -> Self {
        FilterMask {
            grid,
            min: 0.0,
            max: 1.0,
            invert: false,
        }
    }

    /// The mask values that map to alpha 0 and 1 (OpenVDB's `setMaskRange`); fails
    /// unless `min < max`.
    pub fn with_range(self, min: f32, max: f32) -> Result<Self, FilterError> {
        if min.partial_cmp(&max) != Some(std::cmp::Ordering::Less) {
            return Err(FilterError::BadMaskRange);
        }
        Ok(FilterMask { min, max, ..self })
    }

    /// Swaps alpha and `1 - alpha` (OpenVDB's `invertMask`).
    pub fn inverted(self, invert: bool) -> Self {
        FilterMask { invert, ..self }
    }

    /// The evaluator for voxels of a grid with transform `target`.
    pub(crate) fn alpha(&self, target: &Transform) -> Alpha<'m> {
        Alpha {
            acc: self.grid.tree.read_accessor(),
            source: self.grid.transform,
            target: *target,
            aligned: self.grid.transform == *target,
            min: self.min,
            inv_norm: 1.0 / (self.max - self.min),
            invert: self.invert,
        }
    }
}

/// One thread's view of a [`FilterMask`].
pub(crate) struct Alpha<'m> {
    acc: ReadAccessor<'m, Upper<f32>>,
    source: Transform,
    target: Transform,
    aligned: bool,
    min: f32,
    inv_norm: f32,
    invert: bool,
}

impl Alpha<'_> {
    /// `(a, b)` at voxel `xyz` of the filtered grid, or `None` where `a` is 0.
    #[inline]
    pub(crate) fn at(&mut self, xyz: Coord) -> Option<(f32, f32)> {
        let m = if self.aligned {
            self.acc.get_value(xyz)
        } else {
            let world =
                self.target
                    .index_to_world(DVec3::new(xyz.x as f64, xyz.y as f64, xyz.z as f64));
            BoxSampler::sample(&mut self.acc, self.source.world_to_index(world))
        };
        let x = (m - self.min) * self.inv_norm;
        let a = if x > 0.0 {
            if x < 1.0 {
                (3.0 - 2.0 * x) * x * x
            } else {
                1.0
            }
        } else {
            0.0
        };
        let (a, b) = if self.invert {
            (1.0 - a, a)
        } else {
            (a, 1.0 - a)
        };
        (a > 0.0).then_some((a, b))
    }
}

/// A stencil operation of a filter pass at one voxel.
pub(crate) trait Kernel<T>: Sync {
    /// How far from the voxel the stencil reads.
    fn radius(&self) -> usize;
    /// Whether it reads only along the axes (the halo's edges and corners are skipped).
    fn faces_only(&self) -> bool;
    /// The filtered value at the centre of `n`; `scratch` is the thread's to use.
    fn eval<N: Neighbours<T>>(&self, n: &N, scratch: &mut Vec<T>) -> T;
}

/// The neighbours of a voxel read from the tree (for stencils wider than a halo).
struct Lookup<'r, 'a, T: Value> {
    acc: &'r RefCell<ReadAccessor<'a, Upper<T>>>,
    centre: Coord,
}

impl<T: Value> Neighbours<T> for Lookup<'_, '_, T> {
    #[inline]
    fn at(&self, dx: i32, dy: i32, dz: i32) -> T {
        self.acc
            .borrow_mut()
            .get_value(self.centre.offset(dx, dy, dz))
    }
}

/// The voxel at offset `i` of the leaf at `origin`.
#[inline(always)]
pub(crate) fn voxel(origin: Coord, i: usize) -> Coord {
    let d = DIM;
    origin.offset((i / (d * d)) as i32, ((i / d) % d) as i32, (i % d) as i32)
}

/// One pass of `kernel` over the active voxels of the leaves of `grid`, blended by
/// `mask` where given.
pub(crate) fn apply<T: LevelSetValue, K: Kernel<T>>(
    grid: &mut Grid<T>,
    mask: Option<&FilterMask<'_>>,
    kernel: &K,
) {
    let tree: &Tree543<T> = &grid.tree;
    let transform = grid.transform;
    let r = kernel.radius();
    let wide = r > DIM;
    let mut out: Vec<Vec<T>> = tree
        .par_leaves()
        .map_init(
            || {
                (
                    RefCell::new(tree.read_accessor()),
                    Halo::<T>::new(if wide { 1 } else { r }),
                    mask.map(|m| m.alpha(&transform)),
                    Vec::new(),
                )
            },
            |(acc, halo, alpha, scratch), leaf| {
                let mut buf: Vec<T> = leaf
                    .values_slice()
                    .expect("float leaves hold their values")
                    .to_vec();
                let words = leaf.value_mask_words();
                if words.iter().all(|&w| w == 0) {
                    return buf;
                }
                let origin = leaf.origin();
                if !wide {
                    let acc = acc.get_mut();
                    if kernel.faces_only() {
                        halo.load_faces(acc, origin);
                    } else {
                        halo.load(acc, origin);
                    }
                }
                for (w, &word) in words.iter().enumerate() {
                    let mut bits = word;
                    while bits != 0 {
                        let i = w * 64 + bits.trailing_zeros() as usize;
                        bits &= bits - 1;
                        let blend = match alpha.as_mut() {
                            Some(alpha) => match alpha.at(voxel(origin, i)) {
                                Some(ab) => Some(ab),
                                None => continue,
                            },
                            None => None,
                        };
                        let v = if wide {
                            let n = Lookup {
                                acc,
                                centre: voxel(origin, i),
                            };
                            kernel.eval(&n, scratch)
                        } else {
                            kernel.eval(&halo.at(i), scratch)
                        };
                        buf[i] = match blend {
                            Some((a, b)) => T::from_f32(b) * leaf.value_at(i) + T::from_f32(a) * v,
                            None => v,
                        };
                    }
                }
                buf
            },
        )
        .collect();
    grid.tree
        .par_leaves_mut()
        .zip(out.par_iter_mut())
        .for_each(|(leaf, buf)| {
            leaf.values_slice_mut()
                .expect("float leaves hold their values")
                .swap_with_slice(buf);
        });
}

/// The mean of `2 width + 1` values along one axis, `sum * frac`.
pub(crate) struct BoxKernel<T> {
    pub(crate) axis: usize,
    pub(crate) width: i32,
    pub(crate) frac: T,
}

impl<T: LevelSetValue> Kernel<T> for BoxKernel<T> {
    fn radius(&self) -> usize {
        self.width as usize
    }
    fn faces_only(&self) -> bool {
        true
    }
    #[inline(always)]
    fn eval<N: Neighbours<T>>(&self, n: &N, _: &mut Vec<T>) -> T {
        let mut sum = T::default();
        for k in -self.width..=self.width {
            let mut d = [0; 3];
            d[self.axis] = k;
            sum = sum + n.at(d[0], d[1], d[2]);
        }
        sum * self.frac
    }
}

/// The median of the `(2 width + 1)^3` values around a voxel (OpenVDB's
/// `DenseStencil::median`: the element at `(n - 1) / 2` in sorted order).
pub(crate) struct MedianKernel {
    pub(crate) width: i32,
}

impl<T: LevelSetValue> Kernel<T> for MedianKernel {
    fn radius(&self) -> usize {
        self.width as usize
    }
    fn faces_only(&self) -> bool {
        false
    }
    #[inline]
    fn eval<N: Neighbours<T>>(&self, n: &N, scratch: &mut Vec<T>) -> T {
        let w = self.width;
        scratch.clear();
        for x in -w..=w {
            for y in -w..=w {
                for z in -w..=w {
                    scratch.push(n.at(x, y, z));
                }
            }
        }
        let mid = (scratch.len() - 1) >> 1;
        *scratch
            .select_nth_unstable_by(mid, |a, b| {
                a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal)
            })
            .1
    }
}

/// The three box passes of width `width` (x, z, y, OpenVDB's order), each value
/// `sum * frac`.
pub(crate) fn box_passes<T: LevelSetValue>(
    grid: &mut Grid<T>,
    mask: Option<&FilterMask<'_>>,
    width: u32,
    frac: T,
) {
    for axis in [0, 2, 1] {
        let kernel = BoxKernel {
            axis,
            width: width as i32,
            frac,
        };
        apply(grid, mask, &kernel);
    }
}

/// Checks a width and returns it as the kernels take it.
pub(crate) fn check_width(width: u32) -> Result<u32, FilterError> {
    if width == 0 {
        Err(FilterError::ZeroWidth)
    } else {
        Ok(width)
    }
}

/// The filter of one grid's active values (OpenVDB's `tools::Filter` with tiles left
/// alone), which it changes in place.
pub struct Filter<'a, T: LevelSetValue> {
    grid: &'a mut Grid<T>,
    mask: Option<FilterMask<'a>>,
}

impl<'a, T: LevelSetValue> Filter<'a, T> {
    /// A filter of every active voxel of `grid`'s leaves.
    pub fn new(grid: &'a mut Grid<T>) -> Self {
        Filter { grid, mask: None }
    }

    /// A filter blended by `mask` (see [`FilterMask`]).
    pub fn with_mask(self, mask: FilterMask<'a>) -> Self {
        Filter {
            mask: Some(mask),
            ..self
        }
    }

    /// OpenVDB's `1 / (2 width + 1)`, computed in single precision.
    fn frac(width: u32) -> T {
        T::from_f32(1.0f32 / (2 * width + 1) as f32)
    }

    /// `iterations` box filters of `width` (OpenVDB's `Filter::mean`).
    pub fn mean(&mut self, width: u32, iterations: u32) -> Result<(), FilterError> {
        let width = check_width(width)?;
        for _ in 0..iterations {
            box_passes(self.grid, self.mask.as_ref(), width, Self::frac(width));
        }
        Ok(())
    }

    /// `iterations` Gaussian filters (each four box filters) of `width` (OpenVDB's
    /// `Filter::gaussian`).
    pub fn gaussian(&mut self, width: u32, iterations: u32) -> Result<(), FilterError> {
        let width = check_width(width)?;
        for _ in 0..iterations * 4 {
            box_passes(self.grid, self.mask.as_ref(), width, Self::frac(width));
        }
        Ok(())
    }

    /// `iterations` median filters of `width` (OpenVDB's `Filter::median`).
    pub fn median(&mut self, width: u32, iterations: u32) -> Result<(), FilterError> {
        let width = check_width(width)?;
        for _ in 0..iterations {
            apply(
                self.grid,
                self.mask.as_ref(),
                &MedianKernel {
                    width: width as i32,
                },
            );
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::ValueWrite;

    /// A grid with a pseudo-random block of active values and a few inactive ones.
    fn noisy() -> Grid<f32> {
        let mut g = Grid::new(0.5f32);
        let mut s = 12345u32;
        for x in -12..12 {
            for y in -9..11 {
                for z in -10..10 {
                    s = s.wrapping_mul(1664525).wrapping_add(1013904223);
                    let v = (s >> 8) as f32 / (1u32 << 24) as f32;
                    g.tree.set_value(Coord::new(x, y, z), v);
                }
            }
        }
        g
    }

    /// Reference: the median and box filters by tree lookups at each voxel.
    fn reference(g: &Grid<f32>, median: bool, width: i32) -> Grid<f32> {
        let mut out = g.clone();
        let axes = if median { vec![3] } else { vec![0, 2, 1] };
        for axis in axes {
            let src = out.clone();
            let frac = 1.0f32 / (2 * width + 1) as f32;
            for v in src.tree.iter_value_on() {
                let c = v.coord;
                let nv = if median {
                    let mut vals = Vec::new();
                    for x in -width..=width {
                        for y in -width..=width {
                            for z in -width..=width {
                                vals.push(src.tree.get_value(c.offset(x, y, z)));
                            }
                        }
                    }
                    vals.sort_by(|a, b| a.partial_cmp(b).unwrap());
                    vals[(vals.len() - 1) / 2]
                } else {
                    let mut sum = 0.0f32;
                    for k in -width..=width {
                        let mut d = [0; 3];
                        d[axis] = k;
                        sum += src.tree.get_value(c.offset(d[0], d[1], d[2]));
                    }
                    sum * frac
                };
                out.tree.set_value(c, nv);
            }
        }
        out
    }

    fn values(g: &Grid<f32>) -> Vec<(Coord, u32)> {
        g.tree
            .iter_value_on()
            .map(|v| (v.coord, v.value.to_bits()))
            .collect()
    }

    #[test]
    fn filters_match_a_lookup_reference() {
        for width in [1u32, 2, 9] {
            let mut g = noisy();
            Filter::new(&mut g).mean(width, 1).unwrap();
            assert_eq!(
                values(&g),
                values(&reference(&noisy(), false, width as i32))
            );
            let mut g = noisy();
            Filter::new(&mut g).median(width.min(2), 1).unwrap();
            assert_eq!(
                values(&g),
                values(&reference(&noisy(), true, width.min(2) as i32))
            );
        }
        let mut g = noisy();
        assert_eq!(Filter::new(&mut g).mean(0, 1), Err(FilterError::ZeroWidth));
    }

    #[test]
    fn a_mask_blends_the_filtered_values() {
        let mut mask = Grid::new(0.0f32);
        for x in 0..12 {
            for y in -9..11 {
                for z in -10..10 {
                    mask.tree.set_value(Coord::new(x, y, z), x as f32 / 8.0);
                }
            }
        }
        let mut g = noisy();
        let full = {
            let mut f = noisy();
            Filter::new(&mut f).mean(1, 1).unwrap();
            f
        };
        Filter::new(&mut g)
            .with_mask(FilterMask::new(&mask))
            .mean(1, 1)
            .unwrap();
        let before = noisy();
        // Left of x = 0 the mask is 0: values kept; from x = 8 on it is 1: as unmasked
        // only where the neighbours (read by the later passes) are too.
        for c in [Coord::new(-3, 0, 0), Coord::new(-1, 2, 3)] {
            assert_eq!(g.tree.get_value(c), before.tree.get_value(c));
        }
        for c in [Coord::new(10, 0, 0), Coord::new(11, 2, 3)] {
            assert_eq!(g.tree.get_value(c), full.tree.get_value(c));
        }
        assert!(FilterMask::new(&mask).with_range(1.0, 1.0).is_err());
    }

    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let mut g = noisy();
                let mut f = Filter::new(&mut g);
                f.gaussian(1, 2).unwrap();
                f.median(1, 1).unwrap();
                values(&g)
            })
        };
        assert_eq!(run(1), run(2));
    }
}

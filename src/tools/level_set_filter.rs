//! Smoothing and offsetting of level sets (OpenVDB's `tools::LevelSetFilter`): mean,
//! median and Gaussian filters of a given width, Laplacian flow, mean-curvature flow and
//! offset by a world distance, each optionally blended by an alpha mask
//! ([`FilterMask`]) and each followed by [`LevelSetTracker::track`] (dilate by one face
//! neighbour, renormalize, trim), as OpenVDB's filter does with its own tracker.
//!
//! OpenVDB's arithmetic, in the value type:
//! - mean: the box passes of [`super::Filter`] (x, z, y; `2w + 1` values each) with
//!   `1 / (2w + 1)` in the value type, then one track;
//! - Gaussian: four of those means (each tracked);
//! - median: the median of the `(2w + 1)^3` values around each voxel, then a track;
//! - Laplacian flow: one explicit step `phi + dt lap(phi)`, `dt = dx^2 / 6` (the
//!   7-point Laplacian of `math::GradStencil`), then a track;
//! - mean-curvature flow: `phi + dt H |grad phi|`, `dt = dx^2 / 3`
//!   (`math::CurvatureStencil::meanCurvatureNormGrad`), then a track;
//! - offset by `d` (world units): steps of at most half a voxel, `phi + step` at every
//!   active voxel, each tracked, until `|d|` is covered (to within 0.001 of a step).
//!
//! **Sign convention** (OpenVDB's): the offset is added to the distance field, so a
//! *positive* offset moves the zero set *inward* (the solid shrinks) and a negative one
//! moves it outward (the solid grows). The `oxvdb offset` command takes the opposite
//! sign (its positive distance grows the solid).
//!
//! The tracking uses the given [`TrackerOptions`]; OpenVDB's filter uses its tracker's
//! defaults (HJWENO5, TVD-RK1, 3 iterations, trim all), which are
//! `TrackerOptions::default()`. Results do not depend on the thread count.

use rayon::prelude::*;

use crate::math::operators::{Neighbours, mean_curvature_norm_grad, stencil_laplacian};
use crate::tree::{Grid, Leaf, Leaf3, Node};

use super::filter::{
    FilterError, FilterMask, Kernel, MedianKernel, apply, box_passes, check_width, voxel,
};
use super::level_set::LevelSetValue;
use super::level_set_tracker::{LevelSetTracker, TrackerOptions};

/// Most half-voxel steps one offset takes (a distance of half a million voxels): more
/// would run without bound in practice.
pub const MAX_OFFSET_STEPS: u32 = 1_000_000;

/// The level-set filter of one grid, which it changes in place.
pub struct LevelSetFilter<'a, T: LevelSetValue> {
    grid: &'a mut Grid<T>,
    options: TrackerOptions,
    mask: Option<FilterMask<'a>>,
    dx: T,
}

/// One explicit step of a flow: `phi + dt * speed`.
struct Flow<T> {
    curvature: bool,
    dt: T,
    dx: f64,
}

impl<T: LevelSetValue> Kernel<T> for Flow<T> {
    fn radius(&self) -> usize {
        1
    }
    fn faces_only(&self) -> bool {
        !self.curvature
    }
    #[inline(always)]
    fn eval<N: Neighbours<T>>(&self, n: &N, _: &mut Vec<T>) -> T {
        let speed = if self.curvature {
            mean_curvature_norm_grad(n, self.dx)
        } else {
            stencil_laplacian(n, self.dx)
        };
        n.at(0, 0, 0) + self.dt * speed
    }
}

impl<'a, T: LevelSetValue> LevelSetFilter<'a, T> {
    /// A filter of `grid`, which must be a level set the tracker accepts (class "level
    /// set", uniform voxels, a finite non-negative background), tracking with `options`.
    pub fn new(grid: &'a mut Grid<T>, options: TrackerOptions) -> Result<Self, FilterError> {
        LevelSetTracker::new(grid, options)?;
        let dx = T::from_f64(grid.transform.voxel_size().x);
        Ok(LevelSetFilter {
            grid,
            options,
            mask: None,
            dx,
        })
    }

    /// A filter blended by `mask` (see [`FilterMask`]).
    pub fn with_mask(self, mask: FilterMask<'a>) -> Self {
        LevelSetFilter {
            mask: Some(mask),
            ..self
        }
    }

    /// OpenVDB's `track()` after a filter step.
    fn track(&mut self) {
        LevelSetTracker::new(self.grid, self.options)
            .expect("checked when the filter was made")
            .track();
    }

    /// One box filter of `width` voxels (three passes), then a track.
    fn mean_once(&mut self, width: u32) {
        let frac = T::from_f64(1.0) / T::from_f64((2 * width + 1) as f64);
        box_passes(self.grid, self.mask.as_ref(), width, frac);
        self.track();
    }

    /// Mean-value flow: a box filter of `width` voxels, then a track (OpenVDB's
    /// `LevelSetFilter::mean`).
    pub fn mean(&mut self, width: u32) -> Result<(), FilterError> {
        let width = check_width(width)?;
        self.mean_once(width);
        Ok(())
    }

    /// Gaussian flow: four box filters of `width` voxels, each followed by a track
    /// (OpenVDB's `LevelSetFilter::gaussian`).
    pub fn gaussian(&mut self, width: u32) -> Result<(), FilterError> {
        let width = check_width(width)?;
        for _ in 0..4 {
            self.mean_once(width);
        }
        Ok(())
    }

    /// Median-value flow: the median of the `(2 width + 1)^3` values around each voxel,
    /// then a track (OpenVDB's `LevelSetFilter::median`).
    pub fn median(&mut self, width: u32) -> Result<(), FilterError> {
        let width = check_width(width)?;
        apply(
            self.grid,
            self.mask.as_ref(),
            &MedianKernel {
                width: width as i32,
            },
        );
        self.track();
        Ok(())
    }

    fn flow(&mut self, curvature: bool) {
        let divisor = if curvature { 3.0 } else { 6.0 };
        let kernel = Flow {
            curvature,
            dt: self.dx * self.dx / T::from_f64(divisor),
            dx: self.dx.to_f64(),
        };
        apply(self.grid, self.mask.as_ref(), &kernel);
        self.track();
    }

    /// Laplacian flow: one step `phi + dt lap(phi)` with `dt = dx^2 / 6`, then a track
    /// (OpenVDB's `LevelSetFilter::laplacian`).
    pub fn laplacian(&mut self) {
        self.flow(false);
    }

    /// Mean-curvature flow: one step `phi + dt H |grad phi|` with `dt = dx^2 / 3`, then
    /// a track (OpenVDB's `LevelSetFilter::meanCurvature`).
    pub fn mean_curvature(&mut self) {
        self.flow(true);
    }

    /// Offsets the level set by `distance` world units in OpenVDB's sign convention
    /// (positive shrinks the solid), in steps of at most half a voxel, each followed by
    /// a track (OpenVDB's `LevelSetFilter::offset`). Fails, changing nothing, if the
    /// distance is not finite or needs more than [`MAX_OFFSET_STEPS`] steps.
    pub fn offset(&mut self, distance: T) -> Result<(), FilterError> {
        self.offset_observed(distance, &mut || {})
    }

    /// The number of steps [`Self::offset`] takes for `distance`.
    pub fn offset_steps(&self, distance: T) -> Result<u32, FilterError> {
        Ok(self.steps(distance)?.len() as u32)
    }

    /// The signed steps of an offset by `distance`.
    fn steps(&self, distance: T) -> Result<Vec<T>, FilterError> {
        let cfl = T::from_f64(0.5) * self.dx;
        let offset = distance.abs();
        if !offset.to_f64().is_finite() || offset.to_f64() / cfl.to_f64() > MAX_OFFSET_STEPS as f64
        {
            return Err(FilterError::BadOffset);
        }
        let zero = T::default();
        let mut dist = zero;
        let mut steps = Vec::new();
        while offset - dist > T::from_f64(0.001) * cfl {
            let left = offset - dist;
            let delta = if left < cfl { left } else { cfl };
            dist = dist + delta;
            steps.push(if distance < zero { zero - delta } else { delta });
        }
        Ok(steps)
    }

    /// [`Self::offset`], calling `after_each` after each step (for progress).
    pub fn offset_observed(
        &mut self,
        distance: T,
        after_each: &mut dyn FnMut(),
    ) -> Result<(), FilterError> {
        for step in self.steps(distance)? {
            self.add(step);
            self.track();
            after_each();
        }
        Ok(())
    }

    /// Adds `step` (times the mask's alpha) to every active voxel of the leaves.
    fn add(&mut self, step: T) {
        let transform = self.grid.transform;
        let mask = self.mask;
        self.grid.tree.par_leaves_mut().for_each_init(
            || mask.map(|m| m.alpha(&transform)),
            |alpha, leaf| {
                let origin = leaf.origin();
                for i in 0..Leaf3::<T>::SIZE {
                    if !leaf.value_mask().is_on(i) {
                        continue;
                    }
                    let v = leaf.value_at(i);
                    let nv = match alpha.as_mut() {
                        Some(alpha) => match alpha.at(voxel(origin, i)) {
                            Some((a, _)) => v + T::from_f32(a) * step,
                            None => continue,
                        },
                        None => v + step,
                    };
                    leaf.set_value_at(i, nv);
                }
            },
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Coord;
    use crate::tools::level_set_sphere;
    use crate::tree::ValueWrite;

    /// A sphere of radius 10 with a deterministic bump on every active value.
    fn noisy() -> Grid<f32> {
        let mut g = level_set_sphere::<f32>(10.0, [0.0; 3], 1.0, 3.0).unwrap();
        g.tree.par_leaves_mut().for_each(|leaf| {
            let o = leaf.origin();
            for i in 0..512 {
                if leaf.value_mask().is_on(i) {
                    let c = o.offset((i / 64) as i32, ((i / 8) % 8) as i32, (i % 8) as i32);
                    let n = (0.9 * c.x as f64).sin() * (1.3 * c.y as f64).cos();
                    leaf.set_value_at(i, leaf.value_at(i) + (0.3 * n) as f32);
                }
            }
        });
        g
    }

    /// The spread (standard deviation) of the radius `|x| - phi` that the voxels near
    /// the surface imply: 0 for any sphere, whatever filtering shrank it to.
    fn roughness(g: &Grid<f32>) -> f64 {
        let r: Vec<f64> = g
            .tree
            .iter_value_on()
            .filter(|v| v.value.abs() < 1.0)
            .map(|v| {
                let c = v.coord;
                ((c.x * c.x + c.y * c.y + c.z * c.z) as f64).sqrt() - v.value as f64
            })
            .collect();
        let mean = r.iter().sum::<f64>() / r.len() as f64;
        (r.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / r.len() as f64).sqrt()
    }

    #[test]
    fn filters_smooth_a_noisy_sphere() {
        let before = roughness(&noisy());
        type Op = fn(&mut LevelSetFilter<'_, f32>);
        let ops: [(&str, Op); 5] = [
            ("mean", |f| f.mean(1).unwrap()),
            ("median", |f| f.median(1).unwrap()),
            ("gaussian", |f| f.gaussian(1).unwrap()),
            ("laplacian", |f| f.laplacian()),
            ("mean curvature", |f| f.mean_curvature()),
        ];
        for (name, op) in ops {
            let mut g = noisy();
            op(&mut LevelSetFilter::new(&mut g, TrackerOptions::default()).unwrap());
            let after = roughness(&g);
            assert!(after < 0.8 * before, "{name}: {before} -> {after}");
        }
    }

    #[test]
    fn a_positive_offset_shrinks_the_solid() {
        let mut g = level_set_sphere::<f32>(10.0, [0.0; 3], 0.5, 3.0).unwrap();
        let mut f = LevelSetFilter::new(&mut g, TrackerOptions::default()).unwrap();
        assert_eq!(f.offset_steps(1.0), Ok(4));
        assert_eq!(f.offset_steps(-0.6), Ok(3));
        assert_eq!(f.offset_steps(1e9), Err(FilterError::BadOffset));
        f.offset(1.0).unwrap();
        // The zero crossing on the x axis moved from 10 to 9 (world units).
        let at = |x: i32| g.tree.get_value(Coord::new(x, 0, 0));
        assert!(at(18).abs() < 0.05 && (at(19) - 0.5).abs() < 0.05);
        let mut f = LevelSetFilter::new(&mut g, TrackerOptions::default()).unwrap();
        assert_eq!(f.offset(f32::NAN), Err(FilterError::BadOffset));
        f.offset(-2.0).unwrap();
        let at = |x: i32| g.tree.get_value(Coord::new(x, 0, 0));
        assert!(at(22).abs() < 0.05, "{}", at(22));
    }

    #[test]
    fn a_mask_limits_the_filter() {
        let mut mask = Grid::new(0.0f32);
        for x in 0..16 {
            for y in -16..16 {
                for z in -16..16 {
                    mask.tree.set_value(Coord::new(x, y, z), 1.0);
                }
            }
        }
        let mut g = level_set_sphere::<f32>(10.0, [0.0; 3], 1.0, 3.0).unwrap();
        let before = g.clone();
        LevelSetFilter::new(&mut g, TrackerOptions::default())
            .unwrap()
            .with_mask(FilterMask::new(&mask))
            .offset(1.0)
            .unwrap();
        // Far from the mask the surface stays; inside it moves by a voxel.
        let c = Coord::new(-10, 0, 0);
        assert!((g.tree.get_value(c) - before.tree.get_value(c)).abs() < 0.05);
        let c = Coord::new(10, 0, 0);
        assert!((g.tree.get_value(c) - before.tree.get_value(c) - 1.0).abs() < 0.05);
        let mut h = level_set_sphere::<f32>(10.0, [0.0; 3], 1.0, 3.0).unwrap();
        LevelSetFilter::new(&mut h, TrackerOptions::default())
            .unwrap()
            .with_mask(FilterMask::new(&mask).inverted(true))
            .offset(1.0)
            .unwrap();
        let c = Coord::new(-10, 0, 0);
        assert!((h.tree.get_value(c) - before.tree.get_value(c) - 1.0).abs() < 0.05);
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
                let mut f = LevelSetFilter::new(&mut g, TrackerOptions::default()).unwrap();
                f.gaussian(1).unwrap();
                f.median(1).unwrap();
                f.mean_curvature();
                f.laplacian();
                f.offset(0.7).unwrap();
                g.tree
                    .iter_value_on()
                    .map(|v| (v.coord, v.value.to_bits()))
                    .collect::<Vec<_>>()
            })
        };
        assert_eq!(run(1), run(2));
    }

    #[test]
    fn refuses_what_is_not_a_level_set() {
        let mut g = noisy();
        g.metadata.insert("class", "fog volume".to_owned());
        assert!(matches!(
            LevelSetFilter::new(&mut g, TrackerOptions::default()),
            Err(FilterError::Tracker(_))
        ));
        let mut g = noisy();
        let mut f = LevelSetFilter::new(&mut g, TrackerOptions::default()).unwrap();
        assert_eq!(f.mean(0), Err(FilterError::ZeroWidth));
    }
}

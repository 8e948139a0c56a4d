//! Moving a level set through a velocity field (OpenVDB's `tools::LevelSetAdvection`):
//! `phi_t + V . grad(phi) = 0` on the narrow band, `grad(phi)` upwinded by the velocity
//! with a [`BiasedScheme`] and integrated by TVD Runge-Kutta in sub-steps that keep the
//! CFL number at 0.3, 0.9 or 1.0 (RK1, RK2, RK3) over `sqrt(3)`, each followed by the
//! tracker's `track` so the band stays a distance field.
//!
//! The numerics are OpenVDB's expression by expression, in the value type and the
//! field's component type as OpenVDB mixes them: per sub-step the velocity at every
//! active voxel at the step's start time (in world space, or at the voxel when the
//! field's transform is the level set's), the time step
//! `min(|t1 - t|, CFL dx / max |V|)`, then the Runge-Kutta stages, each reading the band
//! as it was before the stage ([`euler_stage`], shared with the tracker), so the result
//! does not depend on the thread count.

use glam::DVec3;
use rayon::prelude::*;

use crate::math::finite_difference::{BiasedScheme, biased_gradient};
use crate::math::operators::Neighbours;
use crate::math::stencil::Real;
use crate::tree::{Grid, Leaf};

use super::level_set::LevelSetValue;
use super::level_set_tracker::{
    Buffer, LevelSetTracker, TemporalScheme, TrackerError, TrackerOptions, euler_stage,
};
use super::velocity_field::{VelocityField, VelocitySampler, VelocityScalar, WorldToIndex};

/// How a [`LevelSetAdvection`] integrates; the default is OpenVDB's (HJWENO5, TVD-RK2,
/// the tracker's defaults for the `track` after each sub-step).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct AdvectionOptions {
    /// The upwind differences of `grad(phi)`.
    pub spatial: BiasedScheme,
    /// The time integration (and so the CFL number of the sub-steps).
    pub temporal: TemporalScheme,
    /// How each sub-step's `track` renormalizes and trims.
    pub tracker: TrackerOptions,
}

impl Default for AdvectionOptions {
    fn default() -> Self {
        AdvectionOptions {
            spatial: BiasedScheme::HjWeno5,
            temporal: TemporalScheme::Rk2,
            tracker: TrackerOptions::default(),
        }
    }
}

/// Why an advection cannot run.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum AdvectionError {
    /// The grid cannot be tracked (not a level set, non-uniform voxels, bad background).
    Tracker(TrackerError),
    /// A time is not finite (an infinite span would never end).
    BadTime,
}

impl std::fmt::Display for AdvectionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AdvectionError::Tracker(e) => e.fmt(f),
            AdvectionError::BadTime => write!(f, "advection times must be finite"),
        }
    }
}

impl std::error::Error for AdvectionError {}

impl From<TrackerError> for AdvectionError {
    fn from(e: TrackerError) -> Self {
        AdvectionError::Tracker(e)
    }
}

/// The advection of one level-set grid, which it changes in place, by a field `F`.
pub struct LevelSetAdvection<'a, T: LevelSetValue, F: VelocityField> {
    tracker: LevelSetTracker<'a, T>,
    field: F,
    spatial: BiasedScheme,
    temporal: TemporalScheme,
}

/// The velocities of one sub-step: per active voxel, leaf by leaf in voxel order.
struct Velocities<S> {
    values: Vec<[S; 3]>,
    offsets: Vec<usize>,
}

impl<'a, T: LevelSetValue, F: VelocityField> LevelSetAdvection<'a, T, F> {
    /// The advection of `grid` (a level set with uniform voxels and a finite,
    /// non-negative background) by `field`.
    pub fn new(
        grid: &'a mut Grid<T>,
        field: F,
        options: AdvectionOptions,
    ) -> Result<Self, AdvectionError> {
        let tracker = LevelSetTracker::new(grid, options.tracker)?;
        Ok(LevelSetAdvection {
            tracker,
            field,
            spatial: options.spatial,
            temporal: options.temporal,
        })
    }

    /// Advects from time `t0` to `t1` (backward if `t1 < t0`: the velocities reversed)
    /// and returns the number of CFL sub-steps taken (OpenVDB's `advect`). Stops early,
    /// as OpenVDB does, where the field is zero on the whole band (|V|^2 within 1e-5 for
    /// float, 1e-9 for double).
    pub fn advect(&mut self, t0: T, t1: T) -> Result<usize, AdvectionError> {
        self.advect_observed(t0, t1, &mut |_| {})
    }

    /// [`Self::advect`], calling `after_each` with the time reached after each sub-step
    /// (for progress).
    pub fn advect_observed(
        &mut self,
        t0: T,
        t1: T,
        after_each: &mut dyn FnMut(T),
    ) -> Result<usize, AdvectionError> {
        if !(t0.to_f64().is_finite() && t1.to_f64().is_finite()) {
            return Err(AdvectionError::BadTime);
        }
        let zero = T::default();
        let mut time = t0;
        let mut count = 0;
        if t0 - t1 == zero {
            return Ok(0);
        }
        let forward = t0 < t1;
        let before_end = |t: T| if forward { t < t1 } else { t > t1 };
        while before_end(time) {
            let (vel, max_sqr) = self.sample_field(time, forward);
            let dt = self.time_step(time, t1, max_sqr);
            if dt == zero {
                break;
            }
            let third = T::from_f64(1.0) / T::from_f64(3.0);
            match self.temporal {
                TemporalScheme::Rk1 => {
                    self.stage(&vel, dt, None);
                }
                TemporalScheme::Rk2 => {
                    let phi0 = self.stage(&vel, dt, None);
                    self.stage(&vel, dt, Some((&phi0, T::from_f64(0.5))));
                }
                TemporalScheme::Rk3 => {
                    let phi0 = self.stage(&vel, dt, None);
                    self.stage(&vel, dt, Some((&phi0, T::from_f64(0.75))));
                    self.stage(&vel, dt, Some((&phi0, third)));
                }
            }
            time = if forward { time + dt } else { time - dt };
            count += 1;
            drop(vel);
            self.tracker.track();
            after_each(time);
        }
        Ok(count)
    }

    /// The velocity at every active voxel at `time` (negated going backward) and the
    /// largest `|V|^2` in the value type (OpenVDB's `sampleField`).
    fn sample_field(&self, time: T, forward: bool) -> (Velocities<F::Scalar>, T) {
        let grid = self.tracker.grid();
        let tree = &grid.tree;
        let mut offsets = Vec::with_capacity(tree.leaf_count() as usize);
        let mut total = 0usize;
        for leaf in tree.leaves() {
            offsets.push(total);
            total += leaf.value_mask().count_on() as usize;
        }
        let mut values = vec![[F::Scalar::default(); 3]; total];
        let mut slices = Vec::with_capacity(offsets.len());
        let mut rest: &mut [[F::Scalar; 3]] = &mut values;
        for leaf in tree.leaves() {
            let (head, tail) = rest.split_at_mut(leaf.value_mask().count_on() as usize);
            slices.push(head);
            rest = tail;
        }
        let aligned = self.field.transform() == Some(&grid.transform);
        let transform = grid.transform;
        let t = time.to_f64();
        let field = &self.field;
        let max = |a: T, b: T| if a < b { b } else { a };
        let max_sqr = tree
            .par_leaves()
            .zip(slices.into_par_iter())
            .map_init(
                || field.sampler(),
                |sampler, (leaf, out)| {
                    let mut m = T::default();
                    let words = leaf.value_mask_words();
                    let mut k = 0;
                    for (w, &word) in words.iter().enumerate() {
                        let mut bits = word;
                        while bits != 0 {
                            let i = w * 64 + bits.trailing_zeros() as usize;
                            bits &= bits - 1;
                            let ijk = leaf.offset_to_coord(i);
                            let v = if aligned {
                                sampler.at_coord(ijk, t)
                            } else {
                                sampler.at_world(transform.coord_to_world(ijk), t)
                            };
                            let v = if forward { v } else { v.map(|c| -c) };
                            let sqr = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
                            m = max(m, T::from_f64(sqr.to_f64()));
                            out[k] = v;
                            k += 1;
                        }
                    }
                    m
                },
            )
            // The largest of the non-NaN values, whatever the grouping (OpenVDB's
            // sequential `Max` from 0 skips NaN too).
            .reduce(T::default, max);
        (Velocities { values, offsets }, max_sqr)
    }

    /// `min(|t1 - t|, CFL dx / sqrt(max |V|^2))` in the value type, or 0 where the field
    /// vanishes.
    fn time_step(&self, time: T, t1: T, max_sqr: T) -> T {
        let zero = T::default();
        let delta = T::from_f64(if std::mem::size_of::<T>() == 4 {
            1e-5f32 as f64
        } else {
            1e-9
        });
        // `max_sqr` is never NaN (see `sample_field`): OpenVDB's `isApproxZero`.
        if self.tracker.grid().tree.leaf_count() == 0
            || (max_sqr <= delta && max_sqr >= zero - delta)
        {
            return zero;
        }
        let factor = match self.temporal {
            TemporalScheme::Rk1 => 0.3,
            TemporalScheme::Rk2 => 0.9,
            TemporalScheme::Rk3 => 1.0,
        };
        let cfl = T::from_f64(factor) / T::from_f64(3.0).sqrt();
        let span = (t1 - time).abs();
        let step = cfl * self.tracker.dx() / max_sqr.sqrt();
        if step < span { step } else { span }
    }

    /// One Euler stage `phi - dt V . grad(phi)`, blended with the earlier buffers of a
    /// Runge-Kutta step if given (OpenVDB's `euler<Nominator, Denominator>`).
    fn stage(
        &mut self,
        vel: &Velocities<F::Scalar>,
        dt: T,
        blend: Option<(&[Buffer<T>], T)>,
    ) -> Vec<Buffer<T>> {
        let scheme = self.spatial;
        let grid = self.tracker.grid();
        // The index-to-world gradient: OpenVDB's `applyIJT`, `g / dx` per axis for the
        // scale and translation maps, in double.
        let ijt = match WorldToIndex::new(&grid.transform) {
            WorldToIndex::Diagonal { inv_scale, .. } => Ijt::Diagonal(inv_scale),
            WorldToIndex::General(t) => Ijt::General(t),
        };
        let radius = scheme.radius() as usize;
        euler_stage(
            &mut self.tracker.grid_mut().tree,
            radius,
            blend,
            |_, leaf| leaf.value_mask_words().try_into().expect("8 mask words"),
            || (),
            |_, _| {},
            |_, n, _, rank, at| {
                let v = vel.values[vel.offsets[n] + rank];
                let zero = T::default();
                let negative = v.map(|c| T::from_f64(c.to_f64()) < zero);
                let g: [T; 3] = biased_gradient(at, scheme, negative);
                let g = ijt.apply(g);
                advect_value(at.at(0, 0, 0), dt, v, g)
            },
        )
    }
}

/// The index-to-world map of gradients.
#[derive(Clone, Copy)]
enum Ijt {
    Diagonal(DVec3),
    General(crate::math::Transform),
}

impl Ijt {
    #[inline(always)]
    fn apply<T: Real>(&self, g: [T; 3]) -> [T; 3] {
        let d = DVec3::new(g[0].to_f64(), g[1].to_f64(), g[2].to_f64());
        let w = match self {
            Ijt::Diagonal(inv) => d * *inv,
            Ijt::General(t) => t.index_to_world_gradient(d),
        };
        [T::from_f64(w.x), T::from_f64(w.y), T::from_f64(w.z)]
    }
}

/// `phi - dt (V . g)`: the dot product in the velocity's type (the gradient rounded to
/// it), the rest in the wider of the two types, rounded to the value type (OpenVDB's
/// `stencil.getValue() - dt * vel->dot(grad)`).
#[inline(always)]
fn advect_value<T: Real, S: VelocityScalar>(phi: T, dt: T, v: [S; 3], g: [T; 3]) -> T {
    let gs = g.map(|c| S::from_f64(c.to_f64()));
    let dot = v[0] * gs[0] + v[1] * gs[1] + v[2] * gs[2];
    if std::mem::size_of::<T>() == 4 && std::mem::size_of::<S>() == 4 {
        phi - dt * T::from_f64(dot.to_f64())
    } else {
        T::from_f64(phi.to_f64() - dt.to_f64() * dot.to_f64())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Transform;
    use crate::tools::level_set_sphere;
    use crate::tools::velocity_field::{EnrightField, FnField, GridField};
    use crate::tree::ValueWrite;
    use glam::Vec3;

    /// OpenVDB's Enright test sphere: radius 0.15 at (0.35, 0.35, 0.35), voxel 1/`n`.
    fn enright_sphere(n: f32) -> Grid<f32> {
        level_set_sphere::<f32>(0.15, [0.35; 3], 1.0 / n, 3.0).unwrap()
    }

    fn bits(g: &Grid<f32>) -> Vec<(crate::math::Coord, u32)> {
        g.tree
            .iter_value_on()
            .map(|v| (v.coord, v.value.to_bits()))
            .collect()
    }

    /// The mean of the world positions of the voxels next to the zero crossing.
    fn centre(g: &Grid<f32>) -> DVec3 {
        let dx = g.transform.voxel_size().x as f32;
        let near: Vec<DVec3> = g
            .tree
            .iter_value_on()
            .filter(|v| v.value.abs() < 0.5 * dx)
            .map(|v| g.transform.coord_to_world(v.coord))
            .collect();
        near.iter().sum::<DVec3>() / near.len() as f64
    }

    #[test]
    fn a_constant_field_translates_the_sphere() {
        let mut g = level_set_sphere::<f32>(6.0, [0.0; 3], 1.0, 3.0).unwrap();
        let before = centre(&g);
        let field = FnField(|_: DVec3, _: f64| DVec3::new(1.0, 0.0, 0.0));
        let mut a = LevelSetAdvection::new(&mut g, field, AdvectionOptions::default()).unwrap();
        let steps = a.advect(0.0, 4.0).unwrap();
        // CFL 0.9 / sqrt(3) voxel per step at speed 1: 4 / 0.5196 = 7.7, so 8 steps.
        assert_eq!(steps, 8);
        let moved = centre(&g) - before;
        assert!((moved.x - 4.0).abs() < 0.15, "{moved}");
        assert!(moved.y.abs() < 0.05 && moved.z.abs() < 0.05, "{moved}");
        // Backward in time undoes it.
        let field = FnField(|_: DVec3, _: f64| DVec3::new(1.0, 0.0, 0.0));
        let mut a = LevelSetAdvection::new(&mut g, field, AdvectionOptions::default()).unwrap();
        assert_eq!(a.advect(4.0, 0.0).unwrap(), 8);
        assert!((centre(&g) - before).length() < 0.15);
    }

    #[test]
    fn a_grid_field_equals_the_same_field_as_a_function() {
        // A constant vec3 grid sampled anywhere on the band is the constant.
        let mut vel = Grid::<Vec3>::new(Vec3::ZERO);
        vel.transform = Transform::from_voxel_size(0.25).unwrap();
        for x in -40..40 {
            for y in -40..40 {
                for z in -40..40 {
                    vel.tree.set_value(
                        crate::math::Coord::new(x, y, z),
                        Vec3::new(0.5, -0.25, 0.125),
                    );
                }
            }
        }
        let run = |field: &dyn Fn(&mut Grid<f32>) -> usize| {
            let mut g = level_set_sphere::<f32>(1.5, [0.0; 3], 0.25, 3.0).unwrap();
            let n = field(&mut g);
            (n, bits(&g))
        };
        let from_grid = run(&|g| {
            LevelSetAdvection::new(g, GridField::new(&vel), AdvectionOptions::default())
                .unwrap()
                .advect(0.0, 1.0)
                .unwrap()
        });
        let from_fn = run(&|g| {
            let f = FnField(|_: DVec3, _: f64| DVec3::new(0.5, -0.25, 0.125));
            LevelSetAdvection::new(g, f, AdvectionOptions::default())
                .unwrap()
                .advect(0.0, 1.0)
                .unwrap()
        });
        // The same steps and surface; the grid's float velocities take their dot
        // products in float, the function's in double.
        assert!(from_grid.0 > 1);
        assert_eq!(from_grid.0, from_fn.0);
        assert_eq!(from_grid.1.len(), from_fn.1.len());
        let worst = from_grid
            .1
            .iter()
            .zip(&from_fn.1)
            .map(|(a, b)| {
                assert_eq!(a.0, b.0);
                (f32::from_bits(a.1) - f32::from_bits(b.1)).abs()
            })
            .fold(0.0, f32::max);
        assert!(worst < 1e-5, "{worst}");
    }

    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        let run = |threads, temporal| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let mut g = enright_sphere(32.0);
                let options = AdvectionOptions {
                    temporal,
                    ..AdvectionOptions::default()
                };
                let mut a =
                    LevelSetAdvection::new(&mut g, EnrightField::<f32>::new(), options).unwrap();
                let n = a.advect(0.0, 0.1).unwrap();
                (n, bits(&g))
            })
        };
        for temporal in [TemporalScheme::Rk1, TemporalScheme::Rk3] {
            let one = run(1, temporal);
            assert!(one.0 > 0);
            assert_eq!(one, run(2, temporal));
        }
    }

    #[test]
    fn nothing_moves_in_a_zero_field_or_an_empty_span() {
        let mut g = enright_sphere(16.0);
        let before = bits(&g);
        let zero = FnField(|_: DVec3, _: f64| DVec3::ZERO);
        let mut a = LevelSetAdvection::new(&mut g, zero, AdvectionOptions::default()).unwrap();
        assert_eq!(a.advect(0.0, 1.0).unwrap(), 0);
        assert_eq!(a.advect(1.0, 1.0).unwrap(), 0);
        assert_eq!(a.advect(0.0, f32::NAN), Err(AdvectionError::BadTime));
        assert_eq!(bits(&g), before);
    }

    #[test]
    fn refuses_what_is_not_a_level_set() {
        let mut g = enright_sphere(16.0);
        g.metadata.insert("class", "fog volume".to_owned());
        assert!(matches!(
            LevelSetAdvection::new(&mut g, EnrightField::<f32>::new(), Default::default()),
            Err(AdvectionError::Tracker(TrackerError::NotLevelSet))
        ));
    }
}

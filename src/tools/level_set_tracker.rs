//! Keeping a level set a signed distance field on its narrow band (OpenVDB's
//! `tools::LevelSetTracker`): renormalization by the Hamilton-Jacobi equation
//! `phi_t + S(phi) (|grad phi| - 1) = 0` in pseudo time, trimming of voxels that left the
//! band, and widening or narrowing of the band.
//!
//! The numerics are OpenVDB's: Godunov's upwind `|grad phi|` from the one-sided
//! differences of a [`BiasedScheme`], the smoothed sign `phi / sqrt(phi^2 + |grad phi|^2)`,
//! TVD Runge-Kutta of order 1, 2 or 3 with pseudo time steps of 0.3, 0.9 and 1.0 voxel,
//! all in the value type as OpenVDB computes them. Each stage reads the whole band as it
//! was before the stage (a copy of every leaf with a halo of its neighbours) and writes
//! new leaf buffers, so the result does not depend on the thread count.

use rayon::prelude::*;

use crate::math::finite_difference::{BiasedScheme, norm_sqrd_grad};
use crate::math::operators::Neighbours;
use crate::tree::{Grid, Leaf, Leaf3, Node, Tree543, Value};

use super::change_background::change_level_set_background;
use super::halo::{At, Halo};
use super::level_set::LevelSetValue;
use super::morphology::{NearestNeighbors, TilePolicy, dilate_active_values, erode_active_values};
use super::prune::prune_level_set;

/// OpenVDB's `TemporalIntegrationScheme`: total-variation-diminishing Runge-Kutta.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum TemporalScheme {
    /// Forward Euler (`TVD_RK1`), pseudo time step 0.3 voxel.
    Rk1,
    /// Second-order TVD Runge-Kutta (`TVD_RK2`), step 0.9 voxel.
    Rk2,
    /// Third-order TVD Runge-Kutta (`TVD_RK3`), step 1.0 voxel.
    Rk3,
}

/// Which voxels that moved outside the band trimming turns off (OpenVDB's
/// `lstrack::TrimMode`).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum TrimMode {
    /// Leave them.
    None,
    /// Those at or below `-background`.
    Interior,
    /// Those at or above `background`.
    Exterior,
    /// Both (OpenVDB's default).
    All,
}

/// How a [`LevelSetTracker`] renormalizes and trims; the default is OpenVDB's
/// (HJWENO5, TVD-RK1, 3 iterations, trim all).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct TrackerOptions {
    /// The spatial differences.
    pub spatial: BiasedScheme,
    /// The time integration.
    pub temporal: TemporalScheme,
    /// Pseudo-time iterations of each renormalization (OpenVDB's `normCount`).
    pub iterations: u32,
    /// What [`LevelSetTracker::prune`] trims.
    pub trim: TrimMode,
    /// Beyond OpenVDB: Russo and Smereka's sub-cell fix. Voxels next to the surface
    /// (a face neighbour of the other sign at the start) move toward the distance the
    /// starting field puts the surface at, instead of Godunov's upwind update, so that
    /// the surface stays where it was and features a few voxels thin survive
    /// renormalization (Godunov's update moves the surface and erodes them).
    pub subcell: bool,
}

impl Default for TrackerOptions {
    fn default() -> Self {
        TrackerOptions {
            spatial: BiasedScheme::HjWeno5,
            temporal: TemporalScheme::Rk1,
            iterations: 3,
            trim: TrimMode::All,
            subcell: false,
        }
    }
}

/// Why a grid cannot be tracked.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum TrackerError {
    /// The grid's class is not "level set".
    NotLevelSet,
    /// The transform scales the axes differently.
    NonUniformVoxels,
    /// The background is negative or not finite.
    BadBackground,
    /// An erosion or resize would leave a band of no width.
    BandTooNarrow,
}

impl std::fmt::Display for TrackerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TrackerError::NotLevelSet => {
                write!(
                    f,
                    "the level-set tracker needs a grid of class \"level set\""
                )
            }
            TrackerError::NonUniformVoxels => {
                write!(f, "the level-set tracker needs uniform voxels")
            }
            TrackerError::BadBackground => {
                write!(
                    f,
                    "a level set's background must be finite and not negative"
                )
            }
            TrackerError::BandTooNarrow => {
                write!(f, "the band would be narrower than one voxel")
            }
        }
    }
}

impl std::error::Error for TrackerError {}

/// A leaf's values, one buffer of a Runge-Kutta stage.
pub(crate) type Buffer<T> = [T; 512];
/// A leaf's voxel mask words.
pub(crate) type Words = [u64; 8];

/// The tracker of one level-set grid, which it changes in place.
pub struct LevelSetTracker<'a, T: LevelSetValue> {
    grid: &'a mut Grid<T>,
    options: TrackerOptions,
    dx: T,
}

impl<'a, T: LevelSetValue> LevelSetTracker<'a, T> {
    /// A tracker of `grid`, which must be a level set with uniform voxels and a finite,
    /// non-negative background.
    pub fn new(grid: &'a mut Grid<T>, options: TrackerOptions) -> Result<Self, TrackerError> {
        if grid.metadata.get_str("class") != Some("level set") {
            return Err(TrackerError::NotLevelSet);
        }
        if !grid.transform.has_uniform_voxels() {
            return Err(TrackerError::NonUniformVoxels);
        }
        let bg = grid.tree.background().to_f64();
        if !(bg.is_finite() && bg >= 0.0) {
            return Err(TrackerError::BadBackground);
        }
        let dx = T::from_f64(grid.transform.voxel_size().x);
        Ok(LevelSetTracker { grid, options, dx })
    }

    /// The options.
    pub fn options(&self) -> TrackerOptions {
        self.options
    }

    /// The band's half width in voxels, `background / voxel size`.
    pub fn half_width(&self) -> T {
        self.grid.tree.background() / self.dx
    }

    /// Renormalizes every active voxel (OpenVDB's `normalize()`).
    pub fn normalize(&mut self) {
        self.renormalize(None, &mut || {});
    }

    /// [`Self::normalize`], calling `after_each` after each iteration (for progress).
    pub fn normalize_observed(&mut self, after_each: &mut dyn FnMut()) {
        self.renormalize(None, after_each);
    }

    /// Renormalizes only the voxels active in `mask`'s leaves (its tiles count for
    /// nothing, as in OpenVDB's `normalize(mask)`), whatever their state in the level set.
    pub fn normalize_masked<M: Value>(&mut self, mask: &Tree543<M>) {
        let words: Vec<Words> = self
            .grid
            .tree
            .leaves()
            .map(|leaf| match mask.probe_leaf(leaf.origin()) {
                Some(m) => m.value_mask_words().try_into().expect("8 mask words"),
                None => [0; 8],
            })
            .collect();
        self.renormalize(Some(&words), &mut || {});
    }

    /// Turns off the voxels outside the band by the trim mode, then prunes the level set
    /// (OpenVDB's `prune()`).
    pub fn prune(&mut self) {
        let gamma = self.grid.tree.background();
        let neg = T::default() - gamma;
        let trim = self.options.trim;
        if trim != TrimMode::None {
            self.grid.tree.par_leaves_mut().for_each(|leaf| {
                for i in 0..Leaf3::<T>::SIZE {
                    if !leaf.value_mask().is_on(i) {
                        continue;
                    }
                    let v = leaf.value_at(i);
                    let inner = matches!(trim, TrimMode::Interior | TrimMode::All);
                    let outer = matches!(trim, TrimMode::Exterior | TrimMode::All);
                    if inner && v <= neg {
                        leaf.set_value_at(i, neg);
                        leaf.value_mask_mut().set(i, false);
                    } else if outer && v >= gamma {
                        leaf.set_value_at(i, gamma);
                        leaf.value_mask_mut().set(i, false);
                    }
                }
            });
        }
        prune_level_set(&mut self.grid.tree).expect("the background is not negative");
    }

    /// One step of interface tracking: dilates the band by one face neighbour, then
    /// renormalizes and prunes (OpenVDB's `track()`).
    pub fn track(&mut self) {
        dilate_active_values(
            &mut self.grid.tree,
            1,
            NearestNeighbors::Face,
            TilePolicy::IgnoreTiles,
        );
        self.normalize();
        self.prune();
    }

    /// Widens the band by `iterations` voxels, raising the background by a voxel each
    /// time and renormalizing the new voxels (OpenVDB's `dilate`; with 0 iterations of
    /// renormalization the new voxels keep their values).
    pub fn dilate(&mut self, iterations: u32) {
        for _ in 0..iterations {
            let before: Option<Vec<(crate::math::Coord, Words)>> = (self.options.iterations > 0)
                .then(|| {
                    self.grid
                        .tree
                        .leaves()
                        .map(|l| (l.origin(), l.value_mask_words().try_into().expect("8")))
                        .collect()
                });
            dilate_active_values(
                &mut self.grid.tree,
                1,
                NearestNeighbors::Face,
                TilePolicy::IgnoreTiles,
            );
            self.widen_background(self.dx);
            if let Some(before) = before {
                let old: std::collections::HashMap<_, _> = before.into_iter().collect();
                let fresh: Vec<Words> = self
                    .grid
                    .tree
                    .leaves()
                    .map(|l| {
                        let o = old.get(&l.origin()).copied().unwrap_or([0; 8]);
                        std::array::from_fn(|w| l.value_mask_words()[w] & !o[w])
                    })
                    .collect();
                self.renormalize(Some(&fresh), &mut || {});
            }
        }
    }

    /// Narrows the band by `iterations` voxels and lowers the background to match
    /// (OpenVDB's `erode`). Fails, changing nothing, unless the band is wider than
    /// `iterations` voxels.
    pub fn erode(&mut self, iterations: u32) -> Result<(), TrackerError> {
        let lower = T::from_f64(iterations as f64) * self.dx;
        if self.grid.tree.background() <= lower {
            return Err(TrackerError::BandTooNarrow);
        }
        erode_active_values(
            &mut self.grid.tree,
            iterations,
            NearestNeighbors::Face,
            TilePolicy::IgnoreTiles,
        );
        prune_level_set(&mut self.grid.tree).expect("the background is not negative");
        self.widen_background(T::default() - lower);
        Ok(())
    }

    /// Dilates or erodes to a band of `half_width` voxels (the current width rounded
    /// down); true if the band changed (OpenVDB's `resize`). Fails, changing nothing, if
    /// `half_width` is 0.
    pub fn resize(&mut self, half_width: u32) -> Result<bool, TrackerError> {
        if half_width == 0 {
            return Err(TrackerError::BandTooNarrow);
        }
        let old = self.half_width().floor_i32();
        let new = half_width as i32;
        if old < new {
            self.dilate((new - old) as u32);
        } else if old > new {
            self.erode((old - new) as u32)?;
        }
        Ok(old != new)
    }

    /// Moves the background by `delta` (inactive values follow it by sign).
    fn widen_background(&mut self, delta: T) {
        let bg = self.grid.tree.background() + delta;
        change_level_set_background(&mut self.grid.tree, bg, T::default() - bg)
            .expect("a band of at least one voxel");
    }

    /// `iterations` pseudo-time steps of the scheme on every active voxel, or on the
    /// voxels of `mask` (per leaf, in leaf order), calling `after_each` after each.
    fn renormalize(&mut self, mask: Option<&[Words]>, after_each: &mut dyn FnMut()) {
        let TrackerOptions {
            spatial, temporal, ..
        } = self.options;
        let factor = match temporal {
            TemporalScheme::Rk1 => 0.3f32,
            TemporalScheme::Rk2 => 0.9,
            TemporalScheme::Rk3 => 1.0,
        };
        let start = self.options.subcell.then(|| self.grid.tree.clone());
        let step = Step {
            scheme: spatial,
            dt: self.dx * T::from_f64(factor as f64),
            inv_dx: T::from_f64(1.0) / self.dx,
            cfl: T::from_f64(factor as f64),
            start: start.as_ref(),
        };
        let third = T::from_f64(1.0) / T::from_f64(3.0);
        for _ in 0..self.options.iterations {
            match temporal {
                TemporalScheme::Rk1 => {
                    self.stage(&step, None, mask);
                }
                TemporalScheme::Rk2 => {
                    let t0 = self.stage(&step, None, mask);
                    self.stage(&step, Some((&t0, T::from_f64(0.5))), mask);
                }
                TemporalScheme::Rk3 => {
                    let t0 = self.stage(&step, None, mask);
                    self.stage(&step, Some((&t0, T::from_f64(0.75))), mask);
                    self.stage(&step, Some((&t0, third)), mask);
                }
            }
            after_each();
        }
    }

    /// One Euler stage: every voxel to update gets `phi - dt * S(phi) (|grad phi| - 1)`,
    /// blended as `alpha * earlier + (1 - alpha) * that` with the earlier buffer of a
    /// Runge-Kutta step if given. Returns the buffers the stage replaced.
    fn stage(
        &mut self,
        step: &Step<T>,
        blend: Option<(&[Buffer<T>], T)>,
        mask: Option<&[Words]>,
    ) -> Vec<Buffer<T>> {
        let radius = step.scheme.radius() as usize;
        // With the sub-cell fix: the starting field around each leaf as well.
        let start = step.start;
        euler_stage(
            &mut self.grid.tree,
            radius,
            blend,
            |n, leaf| match mask {
                Some(m) => m[n],
                None => leaf.value_mask_words().try_into().expect("8 mask words"),
            },
            || start.map(|t| (t.read_accessor(), Halo::<T>::new(1))),
            |first, origin| {
                if let Some((acc0, halo0)) = first.as_mut() {
                    halo0.load(acc0, origin);
                }
            },
            |first, _, i, _, at| {
                let near = first
                    .as_ref()
                    .and_then(|(_, h0)| step.subcell(at, &h0.at(i)));
                near.unwrap_or_else(|| step.eval(at))
            },
        )
    }

    /// The grid being tracked (for the tools built on the tracker).
    pub(crate) fn grid(&self) -> &Grid<T> {
        self.grid
    }

    /// The grid being tracked, to write (for the tools built on the tracker).
    pub(crate) fn grid_mut(&mut self) -> &mut Grid<T> {
        self.grid
    }

    /// The voxel size in the value type (OpenVDB's `voxelSize()`).
    pub(crate) fn dx(&self) -> T {
        self.dx
    }
}

/// One explicit Euler stage of a level-set scheme over every leaf of `tree`, the shared
/// core of renormalization and advection: for each leaf `n`, the voxels of `words(n,
/// leaf)` get `eval(local, n, i, rank, neighbourhood)` (`i` the voxel offset, `rank` its
/// place among the leaf's selected voxels, the neighbourhood read from a halo of `radius`
/// voxels on the axes, all as the tree was before the stage), blended with the earlier
/// buffers of a Runge-Kutta step if given, as `alpha * earlier` plus `(1 - alpha)` times
/// the value; the other voxels keep their values. `local` makes per-thread state,
/// `prepare` readies it for a leaf's origin. Returns the buffers the stage replaced (in
/// leaf order); the result does not depend on the thread count.
pub(crate) fn euler_stage<T, L, W, I, P, E>(
    tree: &mut Tree543<T>,
    radius: usize,
    blend: Option<(&[Buffer<T>], T)>,
    words: W,
    local: I,
    prepare: P,
    eval: E,
) -> Vec<Buffer<T>>
where
    T: LevelSetValue,
    W: Fn(usize, &Leaf3<T>) -> Words + Sync,
    I: Fn() -> L + Sync + Send,
    P: Fn(&mut L, crate::math::Coord) + Sync,
    E: Fn(&L, usize, usize, usize, &At<'_, T>) -> T + Sync,
{
    let read: &Tree543<T> = tree;
    let mut out: Vec<Buffer<T>> = read
        .par_leaves()
        .enumerate()
        .map_init(
            || (read.read_accessor(), Halo::<T>::new(radius), local()),
            |(acc, halo, state), (n, leaf)| {
                let mut buf: Buffer<T> = leaf
                    .values_slice()
                    .expect("float leaves hold their values")
                    .try_into()
                    .expect("512 values");
                let words = words(n, leaf);
                if words.iter().all(|&w| w == 0) {
                    return buf;
                }
                // The schemes read the axes only: the face blocks of the halo suffice.
                halo.load_faces(acc, leaf.origin());
                prepare(state, leaf.origin());
                let mut rank = 0;
                for (w, &word) in words.iter().enumerate() {
                    let mut bits = word;
                    while bits != 0 {
                        let i = w * 64 + bits.trailing_zeros() as usize;
                        bits &= bits - 1;
                        let v = eval(state, n, i, rank, &halo.at(i));
                        rank += 1;
                        buf[i] = match blend {
                            Some((earlier, alpha)) => {
                                alpha * earlier[n][i] + (T::from_f64(1.0) - alpha) * v
                            }
                            None => v,
                        };
                    }
                }
                buf
            },
        )
        .collect();
    tree.par_leaves_mut()
        .zip(out.par_iter_mut())
        .for_each(|(leaf, buf)| {
            leaf.values_slice_mut()
                .expect("float leaves hold their values")
                .swap_with_slice(buf);
        });
    out
}

/// The constants of one renormalization.
struct Step<'s, T: Value> {
    scheme: BiasedScheme,
    dt: T,
    inv_dx: T,
    /// The pseudo time step in voxels.
    cfl: T,
    /// The field before the first iteration, for the sub-cell fix.
    start: Option<&'s Tree543<T>>,
}

impl<T: LevelSetValue> Step<'_, T> {
    /// The forward-Euler update of the centre of `n` (OpenVDB's `Normalizer::eval`).
    #[inline(always)]
    fn eval<N: Neighbours<T>>(&self, n: &N) -> T {
        let grad2 = norm_sqrd_grad(n, self.scheme);
        let phi = n.at(0, 0, 0);
        let one = T::from_f64(1.0);
        let sign = phi / ((phi * phi + grad2).sqrt() + T::from_f64(T::TOLERANCE));
        phi - self.dt * sign * (grad2.sqrt() * self.inv_dx - one)
    }

    /// Russo and Smereka's update of a voxel next to the surface of the starting field
    /// `first` (a face neighbour of the other sign), or `None` elsewhere:
    /// `phi - cfl (sign(phi0) |phi| - D)` with `D = phi0 / |grad phi0|` the distance to
    /// the surface the starting field gives, `|grad phi0|` taken per axis as the largest
    /// of the central and the two one-sided differences (in voxels).
    #[inline(always)]
    fn subcell<N: Neighbours<T>>(&self, n: &N, first: &N) -> Option<T> {
        let zero = T::default();
        let max = |a: T, b: T| if a < b { b } else { a };
        let p0 = first.at(0, 0, 0);
        let mut near = false;
        let mut grad2 = zero;
        for axis in 0..3 {
            let at = |k: i32| {
                let mut d = [0; 3];
                d[axis] = k;
                first.at(d[0], d[1], d[2])
            };
            let (m, p) = (at(-1), at(1));
            near |= p0 * m <= zero || p0 * p <= zero;
            let central = ((p - m) * T::from_f64(0.5)).abs();
            let g = max(max(central, (p - p0).abs()), (p0 - m).abs());
            grad2 = grad2 + g * g;
        }
        if !near {
            return None;
        }
        let grad = max(grad2.sqrt(), T::from_f64(T::TOLERANCE)) * self.inv_dx;
        let distance = p0 / grad;
        let phi = n.at(0, 0, 0);
        let signed = if p0 < zero {
            zero - phi.abs()
        } else {
            phi.abs()
        };
        Some(phi - self.cfl * (signed - distance))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Coord;
    use crate::tools::level_set_sphere;
    use crate::tree::ValueWrite;

    /// A sphere whose values are scaled by 1.5: a level set that is not a distance
    /// field (|grad| = 1.5), with the same zero set.
    fn stretched(r: f32) -> Grid<f32> {
        let mut g = level_set_sphere::<f32>(r, [0.0; 3], 1.0, 3.0).unwrap();
        g.tree.par_leaves_mut().for_each(|leaf| {
            for i in 0..512 {
                if leaf.value_mask().is_on(i) {
                    let v = leaf.value_at(i);
                    leaf.set_value_at(i, (v * 1.5).clamp(-3.0, 3.0));
                }
            }
        });
        g
    }

    fn max_error(g: &Grid<f32>, r: f64) -> f64 {
        g.tree
            .iter_value_on()
            .filter(|v| v.value.abs() < 1.0)
            .map(|v| {
                let c = v.coord;
                let d = ((c.x * c.x + c.y * c.y + c.z * c.z) as f64).sqrt() - r;
                (v.value as f64 - d).abs()
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn renormalization_restores_the_distance_near_the_surface() {
        for spatial in [
            BiasedScheme::First,
            BiasedScheme::Second,
            BiasedScheme::Third,
            BiasedScheme::Weno5,
            BiasedScheme::HjWeno5,
        ] {
            for temporal in [
                TemporalScheme::Rk1,
                TemporalScheme::Rk2,
                TemporalScheme::Rk3,
            ] {
                let mut g = stretched(12.0);
                let before = max_error(&g, 12.0);
                let options = TrackerOptions {
                    spatial,
                    temporal,
                    iterations: 8,
                    ..TrackerOptions::default()
                };
                LevelSetTracker::new(&mut g, options).unwrap().normalize();
                let after = max_error(&g, 12.0);
                // The second- and third-order one-sided differences are not ENO: with
                // the larger pseudo time steps of RK2 and RK3 they oscillate, in
                // OpenVDB too (tools_compare tracker checks every combination).
                let stable = temporal == TemporalScheme::Rk1
                    || !matches!(spatial, BiasedScheme::Second | BiasedScheme::Third);
                if stable {
                    assert!(
                        before > 0.3 && after < 0.2,
                        "{spatial:?} {temporal:?}: {before} -> {after}"
                    );
                }
            }
        }
    }

    /// A level set of a rod two voxels thick (radius 1) along z, capped at |z| = 12:
    /// exact distances within 3 voxels, background 3.
    fn rod() -> Grid<f32> {
        let mut g = Grid::new(3.0f32);
        g.metadata.insert("class", "level set".to_owned());
        for x in -5..=5 {
            for y in -5..=5 {
                for z in -16i32..=16 {
                    let (fx, fy, fz) = (x as f64, y as f64, (z.abs() - 12).max(0) as f64);
                    let d = (fx * fx + fy * fy).sqrt().max(0.0);
                    let d = (d * d + fz * fz).sqrt() - 1.0;
                    if d.abs() < 3.0 {
                        g.tree.set_value(Coord::new(x, y, z), d as f32);
                    }
                }
            }
        }
        g
    }

    /// The volume inside the zero set of the rod's trilinear interpolant, in voxels:
    /// the fraction of 4^3 sample points per voxel where it is negative.
    fn volume(g: &Grid<f32>) -> f64 {
        use crate::tools::sampler::{BoxSampler, GridSampler};
        let mut s = GridSampler::<f32, BoxSampler>::new(g);
        let mut inside = 0u64;
        for x in -20..20 {
            for y in -20..20 {
                for z in -64..64 {
                    let p = glam::DVec3::new(x as f64, y as f64, z as f64) / 4.0 + 0.125;
                    inside += u64::from(s.is_sample(p) < 0.0);
                }
            }
        }
        inside as f64 / 64.0
    }

    #[test]
    fn the_subcell_fix_keeps_a_thin_rod() {
        let kept = |subcell: bool, temporal| {
            let mut g = rod();
            let before = volume(&g);
            let options = TrackerOptions {
                iterations: 48,
                temporal,
                subcell,
                ..TrackerOptions::default()
            };
            LevelSetTracker::new(&mut g, options).unwrap().normalize();
            volume(&g) / before
        };
        for temporal in [TemporalScheme::Rk1, TemporalScheme::Rk3] {
            let (godunov, fixed) = (kept(false, temporal), kept(true, temporal));
            // Measured: Godunov keeps 0.980 of the volume, the sub-cell fix 0.994.
            assert!(
                fixed > 0.99 && fixed < 1.01,
                "{temporal:?}: sub-cell kept {fixed}"
            );
            assert!(
                godunov < fixed,
                "{temporal:?}: Godunov kept {godunov}, sub-cell {fixed}"
            );
            eprintln!(
                "{temporal:?}: volume kept over 48 iterations: Godunov {godunov:.3}, sub-cell {fixed:.3}"
            );
        }
    }

    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        let run = |threads, subcell| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let mut g = stretched(10.0);
                let mut t = LevelSetTracker::new(
                    &mut g,
                    TrackerOptions {
                        temporal: TemporalScheme::Rk3,
                        subcell,
                        ..TrackerOptions::default()
                    },
                )
                .unwrap();
                t.track();
                t.resize(5).unwrap();
                g.tree
                    .iter_value_on()
                    .map(|v| (v.coord, v.value.to_bits()))
                    .collect::<Vec<_>>()
            })
        };
        for subcell in [false, true] {
            assert_eq!(run(1, subcell), run(2, subcell));
        }
    }

    #[test]
    fn resize_dilates_and_erodes_the_band() {
        let mut g = level_set_sphere::<f32>(10.0, [0.0; 3], 0.5, 3.0).unwrap();
        let mut t = LevelSetTracker::new(&mut g, TrackerOptions::default()).unwrap();
        assert!(!t.resize(3).unwrap());
        assert!(t.resize(5).unwrap());
        assert_eq!(t.half_width(), 5.0);
        assert_eq!(g.tree.background(), 2.5);
        let widest = g
            .tree
            .iter_value_on()
            .map(|v| v.value.abs())
            .fold(0.0, f32::max);
        assert!(widest > 2.0 && widest < 2.5, "{widest}");
        let mut t = LevelSetTracker::new(&mut g, TrackerOptions::default()).unwrap();
        assert!(t.resize(2).unwrap());
        assert_eq!(t.resize(0), Err(TrackerError::BandTooNarrow));
        assert_eq!(t.erode(2), Err(TrackerError::BandTooNarrow));
        assert_eq!(g.tree.background(), 1.0);
        assert_eq!(g.tree.get_value(Coord::new(0, 0, 0)), -1.0);
    }

    #[test]
    fn prune_trims_voxels_outside_the_band() {
        let mut g = level_set_sphere::<f32>(8.0, [0.0; 3], 1.0, 3.0).unwrap();
        let c = g
            .tree
            .iter_value_on()
            .find(|v| v.value > 2.0)
            .unwrap()
            .coord;
        g.tree.set_value(c, 3.5);
        let mut t = LevelSetTracker::new(&mut g, TrackerOptions::default()).unwrap();
        t.prune();
        assert_eq!(g.tree.probe_value(c), (3.0, false));
    }

    #[test]
    fn refuses_what_is_not_a_level_set() {
        let mut g = level_set_sphere::<f32>(8.0, [0.0; 3], 1.0, 3.0).unwrap();
        g.metadata.insert("class", "fog volume".to_owned());
        assert_eq!(
            LevelSetTracker::new(&mut g, TrackerOptions::default()).err(),
            Some(TrackerError::NotLevelSet)
        );
    }
}

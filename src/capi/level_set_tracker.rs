//! Level-set tracking on float and double grids: renormalization, trimming, interface
//! tracking and resizing of the narrow band (src/tools/level_set_tracker.rs, OpenVDB's
//! `tools::LevelSetTracker`).

use crate::math::finite_difference::BiasedScheme;
use crate::tools::{
    LevelSetTracker, LevelSetValue, TemporalScheme, TrackerError, TrackerOptions, TrimMode,
};
use crate::tree::Grid;

use super::boundary::{Out, boundary};
use super::error::{Error, OXVDB_STATUS_INVALID_ARGUMENT, enum_arg, oxvdb_status};
use super::handle::{body_mut, body_ref};
use super::types::for_each_value_type;

/// The one-sided differences of Hamilton-Jacobi level-set schemes (OpenVDB's
/// `BiasedGradientScheme`, same values).
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_biased_scheme {
    /// First order.
    OXVDB_BIAS_FIRST = 0,
    /// Second order.
    OXVDB_BIAS_SECOND = 1,
    /// Third order.
    OXVDB_BIAS_THIRD = 2,
    /// Fifth-order WENO of the values.
    OXVDB_BIAS_WENO5 = 3,
    /// Fifth-order Hamilton-Jacobi WENO of the differences (OpenVDB's default).
    OXVDB_BIAS_HJWENO5 = 4,
}

/// Time integration of level-set schemes (OpenVDB's `TemporalIntegrationScheme`, same
/// values): TVD Runge-Kutta of order 1, 2 or 3.
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_temporal_scheme {
    /// Forward Euler, pseudo time step 0.3 voxel (OpenVDB's default for tracking).
    OXVDB_TVD_RK1 = 0,
    /// Second order, step 0.9 voxel.
    OXVDB_TVD_RK2 = 1,
    /// Third order, step 1.0 voxel.
    OXVDB_TVD_RK3 = 2,
}

/// Which voxels outside the band trimming turns off (OpenVDB's `lstrack::TrimMode`).
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_trim_mode {
    /// None.
    OXVDB_TRIM_NONE = 0,
    /// Those at or below -background.
    OXVDB_TRIM_INTERIOR = 1,
    /// Those at or above background.
    OXVDB_TRIM_EXTERIOR = 2,
    /// Both (OpenVDB's default).
    OXVDB_TRIM_ALL = 3,
}

/// How the level-set tracking calls renormalize and trim. NULL options mean
/// `oxvdb_tracker_options_default`'s: HJWENO5, TVD-RK1, 3 iterations, trim all (OpenVDB's
/// defaults, no sub-cell fix).
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct oxvdb_tracker_options {
    /// An `oxvdb_biased_scheme`.
    pub spatial_scheme: u32,
    /// An `oxvdb_temporal_scheme`.
    pub temporal_scheme: u32,
    /// Pseudo-time iterations of each renormalization (OpenVDB's `normCount`), at most
    /// 10000.
    pub iterations: u32,
    /// An `oxvdb_trim_mode`.
    pub trim: u32,
    /// Beyond OpenVDB: Russo and Smereka's sub-cell fix, which keeps the surface in
    /// place and thin features alive through renormalization (false: OpenVDB's scheme).
    pub subcell: bool,
}

/// Most renormalization iterations and band voxels one call accepts: more would let one
/// call run (or allocate) without bound.
const MAX_ITERATIONS: u32 = 10_000;
const MAX_WIDTH: u32 = 1_000;

/// Writes OpenVDB's tracker defaults (HJWENO5, TVD-RK1, 3 iterations, trim all) to
/// `*options_out`.
///
/// Ownership: writes the caller's struct. Threads: any thread.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_tracker_options_default(
    options_out: *mut oxvdb_tracker_options,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rule 1: pointer arguments are NULL or valid.
        let out = unsafe { Out::new(options_out, "options_out")? };
        out.write(default_tracker_options());
        Ok(())
    })
}

/// OpenVDB's tracker defaults as the C struct.
pub(super) fn default_tracker_options() -> oxvdb_tracker_options {
    oxvdb_tracker_options {
        spatial_scheme: oxvdb_biased_scheme::OXVDB_BIAS_HJWENO5 as u32,
        temporal_scheme: oxvdb_temporal_scheme::OXVDB_TVD_RK1 as u32,
        iterations: 3,
        trim: oxvdb_trim_mode::OXVDB_TRIM_ALL as u32,
        subcell: false,
    }
}

impl From<TrackerError> for Error {
    fn from(e: TrackerError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

/// The spatial scheme of an `oxvdb_biased_scheme` value, checked.
pub(super) fn spatial_arg(v: u32) -> Result<BiasedScheme, Error> {
    use oxvdb_biased_scheme::*;
    enum_arg(
        v,
        &[
            (OXVDB_BIAS_FIRST as u32, BiasedScheme::First),
            (OXVDB_BIAS_SECOND as u32, BiasedScheme::Second),
            (OXVDB_BIAS_THIRD as u32, BiasedScheme::Third),
            (OXVDB_BIAS_WENO5 as u32, BiasedScheme::Weno5),
            (OXVDB_BIAS_HJWENO5 as u32, BiasedScheme::HjWeno5),
        ],
        "spatial scheme",
        "an oxvdb_biased_scheme (0 to 4)",
    )
}

/// The temporal scheme of an `oxvdb_temporal_scheme` value, checked.
pub(super) fn temporal_arg(v: u32) -> Result<TemporalScheme, Error> {
    use oxvdb_temporal_scheme::*;
    enum_arg(
        v,
        &[
            (OXVDB_TVD_RK1 as u32, TemporalScheme::Rk1),
            (OXVDB_TVD_RK2 as u32, TemporalScheme::Rk2),
            (OXVDB_TVD_RK3 as u32, TemporalScheme::Rk3),
        ],
        "temporal scheme",
        "an oxvdb_temporal_scheme (0, 1 or 2)",
    )
}

/// The engine options of `o` (NULL: the defaults), checked.
pub(super) fn tracker_options(o: Option<&oxvdb_tracker_options>) -> Result<TrackerOptions, Error> {
    let Some(o) = o else {
        return Ok(TrackerOptions::default());
    };
    use oxvdb_trim_mode::*;
    let spatial = spatial_arg(o.spatial_scheme)?;
    let temporal = temporal_arg(o.temporal_scheme)?;
    let trim = enum_arg(
        o.trim,
        &[
            (OXVDB_TRIM_NONE as u32, TrimMode::None),
            (OXVDB_TRIM_INTERIOR as u32, TrimMode::Interior),
            (OXVDB_TRIM_EXTERIOR as u32, TrimMode::Exterior),
            (OXVDB_TRIM_ALL as u32, TrimMode::All),
        ],
        "trim",
        "an oxvdb_trim_mode (0 to 3)",
    )?;
    if o.iterations > MAX_ITERATIONS {
        return Err(Error::new(
            OXVDB_STATUS_INVALID_ARGUMENT,
            format!(
                "{} renormalization iterations: at most {MAX_ITERATIONS}",
                o.iterations
            ),
        ));
    }
    Ok(TrackerOptions {
        spatial,
        temporal,
        iterations: o.iterations,
        trim,
        subcell: o.subcell,
    })
}

/// Fails unless `n` voxels of band change are at most [`MAX_WIDTH`].
fn width(n: u32, what: &str) -> Result<u32, Error> {
    if n > MAX_WIDTH {
        return Err(Error::new(
            OXVDB_STATUS_INVALID_ARGUMENT,
            format!("{what} {n}: at most {MAX_WIDTH} voxels"),
        ));
    }
    Ok(n)
}

/// Runs `f` on a tracker of `grid` with `options`.
fn with_tracker<T: LevelSetValue, R>(
    grid: &mut Grid<T>,
    options: Option<&oxvdb_tracker_options>,
    f: impl FnOnce(&mut LevelSetTracker<'_, T>) -> R,
) -> Result<R, Error> {
    let options = tracker_options(options)?;
    let mut tracker = LevelSetTracker::new(grid, options)?;
    Ok(f(&mut tracker))
}

macro_rules! tracker_api {
    ($s:ident, $t:ty) => {
        paste::paste! {
            use super::grid::[<oxvdb_grid_ $s>];

            /// Renormalizes the level set `grid` toward a signed distance field: `iterations`
        /// pseudo-time steps of `phi_t + S(phi) (|grad phi| - 1) = 0` with the options'
        /// schemes at every active voxel (OpenVDB's `LevelSetTracker::normalize`).
        /// Nothing is trimmed. Fails with OXVDB_STATUS_INVALID_ARGUMENT unless `grid` has
        /// class "level set", uniform voxels and a non-negative background; unknown enum
        /// values fail with OXVDB_STATUS_INVALID_ENUM.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
        /// library's thread pool; the result is the same at any thread count.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_normalize>](
            grid: *mut [<oxvdb_grid_ $s>],
            options: *const oxvdb_tracker_options,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (options, mut g) = unsafe { (options.as_ref(), body_mut(grid, "grid")?) };
                with_tracker(g.grid_mut(), options, |t| t.normalize())
            })
        }

        /// As `_level_set_normalize`, but only at the active voxels of `mask`'s leaves
        /// (whatever their state in `grid`; the mask's tiles count for nothing), as
        /// OpenVDB's `LevelSetTracker::normalize(mask)`.
        ///
        /// Ownership: borrows `grid` and `mask` for the call. Threads: writes `grid`,
        /// reads `mask`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_normalize_masked>](
            grid: *mut [<oxvdb_grid_ $s>],
            options: *const oxvdb_tracker_options,
            mask: *const super::grid::oxvdb_grid_mask,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked; `grid`
                // and `mask` are handles of different types, so never one body.
                let (options, m, mut g) = unsafe {
                    (options.as_ref(), body_ref(mask, "mask")?, body_mut(grid, "grid")?)
                };
                with_tracker(g.grid_mut(), options, |t| t.normalize_masked(&m.grid.tree))
            })
        }

        /// Turns off the active voxels outside the band as `options->trim` says (at or
            /// below -background, at or above background, or both), setting them to
            /// -+background, then prunes the level set (OpenVDB's `LevelSetTracker::prune`).
            /// Fails as `_level_set_normalize`.
            ///
            /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_trim>](
                grid: *mut [<oxvdb_grid_ $s>],
                options: *const oxvdb_tracker_options,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (options, mut g) = unsafe { (options.as_ref(), body_mut(grid, "grid")?) };
                    with_tracker(g.grid_mut(), options, |t| t.prune())
                })
            }

            /// One step of interface tracking: dilates the active voxels by one face
            /// neighbour, renormalizes and trims (OpenVDB's `LevelSetTracker::track`, what
            /// level-set tools run after moving the surface). Fails as
            /// `_level_set_normalize`.
            ///
            /// Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
            /// library's thread pool; the result is the same at any thread count.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_track>](
                grid: *mut [<oxvdb_grid_ $s>],
                options: *const oxvdb_tracker_options,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (options, mut g) = unsafe { (options.as_ref(), body_mut(grid, "grid")?) };
                    with_tracker(g.grid_mut(), options, |t| t.track())
                })
            }

            /// Widens the band by `voxels` (at most 1000): per voxel, one face-neighbour
            /// dilation, the background raised by one voxel size (inactive values follow
            /// by sign) and the new voxels renormalized with the options (not at all with 0
            /// iterations: they keep their old inactive values), as OpenVDB's
            /// `LevelSetTracker::dilate`. Fails as `_level_set_normalize`.
            ///
            /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_dilate>](
                grid: *mut [<oxvdb_grid_ $s>],
                options: *const oxvdb_tracker_options,
                voxels: u32,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (options, mut g) = unsafe { (options.as_ref(), body_mut(grid, "grid")?) };
                    let n = width(voxels, "dilation by")?;
                    with_tracker(g.grid_mut(), options, |t| t.dilate(n))
                })
            }

            /// Narrows the band by `voxels` (at most 1000): face-neighbour erosion, level-set
            /// pruning and the background lowered by `voxels` voxel sizes (OpenVDB's
            /// `LevelSetTracker::erode`). Fails as `_level_set_normalize`, and with
            /// OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, if the band is not wider
            /// than `voxels`.
            ///
            /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_erode>](
                grid: *mut [<oxvdb_grid_ $s>],
                options: *const oxvdb_tracker_options,
                voxels: u32,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (options, mut g) = unsafe { (options.as_ref(), body_mut(grid, "grid")?) };
                    let n = width(voxels, "erosion by")?;
                    Ok(with_tracker(g.grid_mut(), options, |t| t.erode(n))??)
                })
            }

            /// Dilates or erodes the band to `half_width` voxels (1 to 1000; the current
            /// width `background / voxel size` rounded down), as OpenVDB's
            /// `LevelSetTracker::resize`; `*changed_out` (may be NULL) says whether it
            /// changed. Fails as `_level_set_normalize`.
            ///
            /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_resize>](
                grid: *mut [<oxvdb_grid_ $s>],
                options: *const oxvdb_tracker_options,
                half_width: u32,
                changed_out: *mut bool,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (options, mut g) = unsafe { (options.as_ref(), body_mut(grid, "grid")?) };
                    let n = width(half_width, "half width")?;
                    let changed = with_tracker(g.grid_mut(), options, |t| t.resize(n))??;
                    if !changed_out.is_null() {
                        // SAFETY: header rule 1: a non-NULL pointer argument is valid.
                        unsafe { Out::new(changed_out, "changed_out")? }.write(changed);
                    }
                    Ok(())
                })
            }
        }
    };
}

/// Takes the types of `for_each_value_type!` and stamps the tracker family for the
/// floating-point ones.
macro_rules! tracker_types {
    (f32, $t:ty, $v:ty, $e:ty, $what:literal) => {
        tracker_api!(f32, f32);
    };
    (f64, $t:ty, $v:ty, $e:ty, $what:literal) => {
        tracker_api!(f64, f64);
    };
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => {};
}

for_each_value_type!(tracker_types);

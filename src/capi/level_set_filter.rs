//! Level-set filters and the generic filter of active values on float and double grids
//! (src/tools/level_set_filter.rs and src/tools/filter.rs, OpenVDB's
//! `tools::LevelSetFilter` and `tools::Filter`).

use std::any::Any;

use crate::tools::{Filter, FilterError, FilterMask, LevelSetFilter, LevelSetValue};
use crate::tree::Grid;

use super::boundary::boundary;
use super::error::{Error, OXVDB_STATUS_INVALID_ARGUMENT, oxvdb_status};
use super::grid::GridBody;
use super::handle::{Kind, body_mut, body_ref};
use super::level_set_tracker::{oxvdb_tracker_options, tracker_options};
use super::types::CValue;
use super::types::for_each_value_type;

/// Widest filter one call accepts, in voxels: a median of width `w` reads `(2w + 1)^3`
/// values per voxel.
const MAX_WIDTH: u32 = 64;
/// Most iterations of a generic filter one call accepts.
const MAX_ITERATIONS: u32 = 10_000;

impl From<FilterError> for Error {
    fn from(e: FilterError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

fn width(w: u32) -> Result<u32, Error> {
    if w == 0 || w > MAX_WIDTH {
        return Err(Error::new(
            OXVDB_STATUS_INVALID_ARGUMENT,
            format!("filter width {w}: 1 to {MAX_WIDTH} voxels"),
        ));
    }
    Ok(w)
}

fn iterations(n: u32) -> Result<u32, Error> {
    if n == 0 || n > MAX_ITERATIONS {
        return Err(Error::new(
            OXVDB_STATUS_INVALID_ARGUMENT,
            format!("{n} filter iterations: 1 to {MAX_ITERATIONS}"),
        ));
    }
    Ok(n)
}

/// The mask of a masked call, checked.
fn mask(grid: &Grid<f32>, min: f32, max: f32, invert: bool) -> Result<FilterMask<'_>, Error> {
    Ok(FilterMask::new(grid).with_range(min, max)?.inverted(invert))
}

/// Runs `f` on the grid of handle `grid` with the mask grid of handle `mask`. A mask
/// that is the grid itself is read as the grid was before the call.
///
/// # Safety
/// Header rules 1 and 2 (valid pointers, handles checked); no other borrow of either
/// body may be alive.
unsafe fn with_mask<T: LevelSetValue + CValue, K: Kind<Body = GridBody<T>>>(
    grid: *mut K,
    mask: *const super::grid::oxvdb_grid_f32,
    f: impl FnOnce(&mut Grid<T>, &Grid<f32>) -> Result<(), Error>,
) -> Result<(), Error> {
    if std::ptr::eq(grid.cast_const().cast::<u8>(), mask.cast::<u8>()) {
        // SAFETY: forwarded from the caller; the borrow ends at once.
        unsafe { body_ref(mask, "mask")? };
        // SAFETY: forwarded; no other borrow of the handle is alive.
        let mut g = unsafe { body_mut(grid, "grid")? };
        let copy = (&g.grid as &dyn Any)
            .downcast_ref::<Grid<f32>>()
            .cloned()
            .expect("a handle checked as a float grid holds one");
        return f(g.grid_mut(), &copy);
    }
    // SAFETY: forwarded; distinct handles, so the borrows do not alias.
    let (m, mut g) = unsafe { (body_ref(mask, "mask")?, body_mut(grid, "grid")?) };
    f(g.grid_mut(), &m.grid)
}

macro_rules! filter_api {
    ($s:ident, $t:ty) => {
        paste::paste! {
            use super::grid::[<oxvdb_grid_ $s>];

            /// Runs `op` on a level-set filter of `grid` tracking with `options`.
            fn [<level_set_ $s>](
                grid: &mut Grid<$t>,
                options: Option<&oxvdb_tracker_options>,
                mask: Option<FilterMask<'_>>,
                op: impl FnOnce(&mut LevelSetFilter<'_, $t>) -> Result<(), FilterError>,
            ) -> Result<(), Error> {
                let options = tracker_options(options)?;
                let mut f = LevelSetFilter::new(grid, options)?;
                if let Some(m) = mask {
                    f = f.with_mask(m);
                }
                Ok(op(&mut f)?)
            }

            filter_api!(@ls $s, $t, mean, (width: u32),
                |f: &mut LevelSetFilter<'_, $t>| f.mean(width),
                [self::width(width)?],
                "Mean-value flow: the mean of `2 width + 1` values along x, then z, then \
                 y (width 1 to 64 voxels), then one track (OpenVDB's \
                 `LevelSetFilter::mean`).");
            filter_api!(@ls $s, $t, median, (width: u32),
                |f: &mut LevelSetFilter<'_, $t>| f.median(width),
                [self::width(width)?],
                "Median-value flow: the median of the `(2 width + 1)^3` values around \
                 each voxel (width 1 to 64), then one track (OpenVDB's \
                 `LevelSetFilter::median`).");
            filter_api!(@ls $s, $t, gaussian, (width: u32),
                |f: &mut LevelSetFilter<'_, $t>| f.gaussian(width),
                [self::width(width)?],
                "Gaussian flow: four mean-value flows of `width` (1 to 64), each tracked \
                 (OpenVDB's `LevelSetFilter::gaussian`).");
            filter_api!(@ls $s, $t, laplacian, (),
                |f: &mut LevelSetFilter<'_, $t>| { f.laplacian(); Ok(()) },
                [],
                "Laplacian flow: one step `phi + dt lap(phi)`, `dt = dx^2 / 6`, then one \
                 track (OpenVDB's `LevelSetFilter::laplacian`).");
            filter_api!(@ls $s, $t, mean_curvature, (),
                |f: &mut LevelSetFilter<'_, $t>| { f.mean_curvature(); Ok(()) },
                [],
                "Mean-curvature flow: one step `phi + dt H |grad phi|`, `dt = dx^2 / 3`, \
                 then one track (OpenVDB's `LevelSetFilter::meanCurvature`).");
            filter_api!(@ls $s, $t, offset, (distance: $t),
                |f: &mut LevelSetFilter<'_, $t>| f.offset(distance),
                [],
                "Offsets the surface by `distance` world units in OpenVDB's sign \
                 convention: `distance` is added to the distance field, so a POSITIVE \
                 distance moves the surface INWARD (the solid shrinks) and a negative one \
                 grows it. Steps of at most half a voxel, each tracked (OpenVDB's \
                 `LevelSetFilter::offset`). Fails with OXVDB_STATUS_INVALID_ARGUMENT if \
                 `distance` is not finite or more than 500000 voxels.");

            filter_api!(@generic $s, $t, mean, "box filters (the mean of `2 width + 1` \
                values along x, then z, then y), OpenVDB's `Filter::mean`");
            filter_api!(@generic $s, $t, median, "median filters (the median of the \
                `(2 width + 1)^3` values around each voxel), OpenVDB's `Filter::median`");
            filter_api!(@generic $s, $t, gaussian, "Gaussian filters (each four box \
                filters), OpenVDB's `Filter::gaussian`");
        }
    };
    (@ls $s:ident, $t:ty, $op:ident, ($($arg:ident: $at:ty),*), $run:expr, [$($check:expr),*],
     $doc:literal) => {
        paste::paste! {
            #[doc = $doc]
            ///
            /// `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
            /// say how the tracking after each step renormalizes and trims. Fails with
            /// OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
            /// "level set", uniform voxels and a non-negative background, or for a width
            /// out of range; unknown enum values in `options` fail with
            /// OXVDB_STATUS_INVALID_ENUM.
            ///
            /// Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
            /// library's thread pool; the result is the same at any thread count.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_ $op>](
                grid: *mut [<oxvdb_grid_ $s>],
                options: *const oxvdb_tracker_options,
                $($arg: $at),*
            ) -> oxvdb_status {
                boundary(|| {
                    $(let _ = $check;)*
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (options, mut g) = unsafe { (options.as_ref(), body_mut(grid, "grid")?) };
                    [<level_set_ $s>](g.grid_mut(), options, None, $run)
                })
            }

            /// As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
            /// float grid, sampled at each voxel, trilinearly where its transform differs):
            /// `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
            /// `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
            /// offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
            /// and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
            ///
            /// Ownership: borrows `grid` and `mask` for the call (they may be one grid:
            /// the mask is then read as it was before the call). Threads: writes `grid`,
            /// reads `mask`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_ $op _masked>](
                grid: *mut [<oxvdb_grid_ $s>],
                options: *const oxvdb_tracker_options,
                $($arg: $at,)*
                mask: *const super::grid::oxvdb_grid_f32,
                mask_min: f32,
                mask_max: f32,
                invert_mask: bool,
            ) -> oxvdb_status {
                boundary(|| {
                    $(let _ = $check;)*
                    // SAFETY: header rule 1: a non-NULL `options` is valid.
                    let options = unsafe { options.as_ref() };
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked; no
                    // other borrow of either body is alive.
                    unsafe {
                        with_mask(grid, mask, |g, m| {
                            let m = self::mask(m, mask_min, mask_max, invert_mask)?;
                            [<level_set_ $s>](g, options, Some(m), $run)
                        })
                    }
                })
            }
        }
    };
    (@generic $s:ident, $t:ty, $op:ident, $what:literal) => {
        paste::paste! {
            #[doc = concat!("`iterations` (1 to 10000) ", $what, ", of width `width` (1 to \
                64 voxels), over the active voxels of `grid`'s leaves; tiles are left \
                alone, the stencils read inactive values, tiles and the background. Works \
                on any float or double grid (no level-set class needed). Fails with \
                OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, for a width or iteration \
                count out of range.")]
            ///
            /// Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
            /// library's thread pool; the result is the same at any thread count.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _filter_ $op>](
                grid: *mut [<oxvdb_grid_ $s>],
                width: u32,
                iterations: u32,
            ) -> oxvdb_status {
                boundary(|| {
                    let (w, n) = (self::width(width)?, self::iterations(iterations)?);
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let mut g = unsafe { body_mut(grid, "grid")? };
                    Ok(Filter::new(g.grid_mut()).$op(w, n)?)
                })
            }

            /// As `_filter_` without `_masked`, blended by the alpha mask `mask` as the
            /// `_level_set_..._masked` calls are (OpenVDB's `Filter` with a mask,
            /// `setMaskRange` and `invertMask`). Fails also unless `mask_min < mask_max`.
            ///
            /// Ownership: borrows `grid` and `mask` for the call (they may be one grid:
            /// the mask is then read as it was before the call). Threads: writes `grid`,
            /// reads `mask`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _filter_ $op _masked>](
                grid: *mut [<oxvdb_grid_ $s>],
                width: u32,
                iterations: u32,
                mask: *const super::grid::oxvdb_grid_f32,
                mask_min: f32,
                mask_max: f32,
                invert_mask: bool,
            ) -> oxvdb_status {
                boundary(|| {
                    let (w, n) = (self::width(width)?, self::iterations(iterations)?);
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked; no
                    // other borrow of either body is alive.
                    unsafe {
                        with_mask(grid, mask, |g, m| {
                            let m = self::mask(m, mask_min, mask_max, invert_mask)?;
                            Ok(Filter::new(g).with_mask(m).$op(w, n)?)
                        })
                    }
                })
            }
        }
    };
}

/// Takes the types of `for_each_value_type!` and stamps the filter family for the
/// floating-point ones.
macro_rules! filter_types {
    (f32, $t:ty, $v:ty, $e:ty, $what:literal) => {
        filter_api!(f32, f32);
    };
    (f64, $t:ty, $v:ty, $e:ty, $what:literal) => {
        filter_api!(f64, f64);
    };
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => {};
}

for_each_value_type!(filter_types);

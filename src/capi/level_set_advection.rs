//! Level-set advection on float and double grids by a vec3 grid, OpenVDB's Enright field
//! or a caller's callback (src/tools/level_set_advection.rs, OpenVDB's
//! `tools::LevelSetAdvection`).

use std::ffi::c_void;

use glam::DVec3;

use crate::tools::velocity_field::{EnrightField, FnField, GridField, VelocityField};
use crate::tools::{AdvectionError, AdvectionOptions, LevelSetAdvection, LevelSetValue};
use crate::tree::Grid;

use super::boundary::{Out, boundary};
use super::error::{Error, OXVDB_STATUS_INVALID_ARGUMENT, OXVDB_STATUS_NULL_POINTER, oxvdb_status};
use super::handle::{body_mut, body_ref};
use super::level_set_tracker::{
    default_tracker_options, oxvdb_biased_scheme, oxvdb_temporal_scheme, oxvdb_tracker_options,
    spatial_arg, temporal_arg, tracker_options,
};
use super::types::{for_each_value_type, oxvdb_vec3d};

/// How the level-set advection calls integrate. NULL options mean
/// `oxvdb_advection_options_default`'s: HJWENO5, TVD-RK2 and the tracker's defaults
/// (OpenVDB's `LevelSetAdvection` defaults).
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct oxvdb_advection_options {
    /// An `oxvdb_biased_scheme`: the upwind differences of grad(phi).
    pub spatial_scheme: u32,
    /// An `oxvdb_temporal_scheme`: the time integration; the CFL sub-steps are 0.3, 0.9
    /// or 1.0 voxel (over sqrt(3)) per step for TVD-RK1, RK2, RK3.
    pub temporal_scheme: u32,
    /// How the `track` after each sub-step renormalizes and trims.
    pub tracker: oxvdb_tracker_options,
}

/// A velocity field given by the caller: writes the world-space velocity at world
/// position `world` and time `time` to `*out`. `user` is the pointer given with it.
///
/// Threads: the advection calls it from several threads at once (the library's thread
/// pool), for different positions; it must be safe to call so, must not call back into
/// the advection's grid, and must not unwind (no C++ exception may leave it).
pub type oxvdb_velocity_fn = Option<
    unsafe extern "C" fn(user: *mut c_void, world: oxvdb_vec3d, time: f64, out: *mut oxvdb_vec3d),
>;

/// Writes OpenVDB's advection defaults (HJWENO5, TVD-RK2, the tracker's defaults) to
/// `*options_out`.
///
/// Ownership: writes the caller's struct. Threads: any thread.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_advection_options_default(
    options_out: *mut oxvdb_advection_options,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rule 1: pointer arguments are NULL or valid.
        let out = unsafe { Out::new(options_out, "options_out")? };
        out.write(oxvdb_advection_options {
            spatial_scheme: oxvdb_biased_scheme::OXVDB_BIAS_HJWENO5 as u32,
            temporal_scheme: oxvdb_temporal_scheme::OXVDB_TVD_RK2 as u32,
            tracker: default_tracker_options(),
        });
        Ok(())
    })
}

impl From<AdvectionError> for Error {
    fn from(e: AdvectionError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

/// The engine options of `o` (NULL: the defaults), checked.
fn advection_options(o: Option<&oxvdb_advection_options>) -> Result<AdvectionOptions, Error> {
    let Some(o) = o else {
        return Ok(AdvectionOptions::default());
    };
    Ok(AdvectionOptions {
        spatial: spatial_arg(o.spatial_scheme)?,
        temporal: temporal_arg(o.temporal_scheme)?,
        tracker: tracker_options(Some(&o.tracker))?,
    })
}

/// Advects `grid` by `field` from `t0` to `t1` (the value type's times), returning the
/// sub-steps.
fn advect<T: LevelSetValue, F: VelocityField>(
    grid: &mut Grid<T>,
    field: F,
    options: Option<&oxvdb_advection_options>,
    t0: f64,
    t1: f64,
) -> Result<usize, Error> {
    let options = advection_options(options)?;
    let mut a = LevelSetAdvection::new(grid, field, options)?;
    Ok(a.advect(T::from_f64(t0), T::from_f64(t1))?)
}

/// A caller's callback and its user pointer, called from the pool's threads.
#[derive(Clone, Copy)]
struct Callback {
    f: unsafe extern "C" fn(*mut c_void, oxvdb_vec3d, f64, *mut oxvdb_vec3d),
    user: *mut c_void,
}

// SAFETY: the header requires the callback to be safe to call from several threads at
// once with its user pointer; the pointer is only passed back to it.
unsafe impl Sync for Callback {}
// SAFETY: as above.
unsafe impl Send for Callback {}

impl Callback {
    fn at(&self, p: DVec3, time: f64) -> DVec3 {
        let mut out = oxvdb_vec3d {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        };
        let world = oxvdb_vec3d {
            x: p.x,
            y: p.y,
            z: p.z,
        };
        // SAFETY: the header's contract on `oxvdb_velocity_fn`; `out` is a valid local.
        unsafe { (self.f)(self.user, world, time, &mut out) };
        DVec3::new(out.x, out.y, out.z)
    }
}

macro_rules! advection_api {
    ($s:ident, $t:ty) => {
        paste::paste! {
            use super::grid::[<oxvdb_grid_ $s>];

            /// Advects the level set `grid` by the velocities of the vec3 grid `velocity`
            /// from time `t0` to `t1` (`t1 < t0` runs backward: the velocities reversed):
            /// `phi_t + V . grad(phi) = 0` in CFL sub-steps, each followed by the
            /// tracker's `track` (OpenVDB's `LevelSetAdvection<Grid,
            /// DiscreteField<Vec3SGrid>>::advect`). The velocity grid is sampled
            /// trilinearly in world space (staggered, each component on its face, if its
            /// class is "staggered"), or read at the voxels when its transform equals
            /// `grid`'s; its values are world-space velocities, constant in time. Writes
            /// the number of sub-steps to `*steps_out` (0 when `t0 == t1` or the field is
            /// zero on the band). Times are rounded to the grid's value type. Fails with
            /// OXVDB_STATUS_INVALID_ARGUMENT unless `grid` has class "level set", uniform
            /// voxels and a non-negative background, or if a time is NaN or infinite;
            /// unknown enum values fail with OXVDB_STATUS_INVALID_ENUM.
            ///
            /// Ownership: borrows `grid` and `velocity` for the call. Threads: writes
            /// `grid`, reads `velocity`; runs on the library's thread pool; the result is
            /// the same at any thread count.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_advect>](
                grid: *mut [<oxvdb_grid_ $s>],
                velocity: *const super::grid::oxvdb_grid_vec3f,
                options: *const oxvdb_advection_options,
                t0: f64,
                t1: f64,
                steps_out: *mut usize,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked;
                    // `grid` and `velocity` are handles of different types.
                    let (options, out, v, mut g) = unsafe {
                        (
                            options.as_ref(),
                            Out::new(steps_out, "steps_out")?,
                            body_ref(velocity, "velocity")?,
                            body_mut(grid, "grid")?,
                        )
                    };
                    let field = GridField::new(&v.grid);
                    out.write(advect::<$t, _>(g.grid_mut(), field, options, t0, t1)?);
                    Ok(())
                })
            }

            /// As `_level_set_advect`, by OpenVDB's Enright test field (the divergence-free
            /// deformation of the unit cube that reverses with period 6, computed in the
            /// grid's value type: OpenVDB's `EnrightField<ValueType>`).
            ///
            /// Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
            /// library's thread pool; the result is the same at any thread count.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_advect_enright>](
                grid: *mut [<oxvdb_grid_ $s>],
                options: *const oxvdb_advection_options,
                t0: f64,
                t1: f64,
                steps_out: *mut usize,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (options, out, mut g) = unsafe {
                        (options.as_ref(), Out::new(steps_out, "steps_out")?, body_mut(grid, "grid")?)
                    };
                    let field = EnrightField::<$t>::new();
                    out.write(advect::<$t, _>(g.grid_mut(), field, options, t0, t1)?);
                    Ok(())
                })
            }

            /// As `_level_set_advect`, by the caller's field `velocity` (world-space
            /// velocities in double at world positions and times; `user`, which may be
            /// NULL, is passed to each call). The dot products are taken in double, as
            /// OpenVDB does for a field whose vectors are `Vec3d`. `velocity` must not be
            /// NULL (OXVDB_STATUS_NULL_POINTER).
            ///
            /// Ownership: borrows `grid` for the call; `user` is only passed on. Threads:
            /// writes `grid`; CALLS `velocity` FROM SEVERAL THREADS AT ONCE (the library's
            /// thread pool), see `oxvdb_velocity_fn`; the result is the same at any thread
            /// count if the callback's is.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_advect_fn>](
                grid: *mut [<oxvdb_grid_ $s>],
                velocity: oxvdb_velocity_fn,
                user: *mut c_void,
                options: *const oxvdb_advection_options,
                t0: f64,
                t1: f64,
                steps_out: *mut usize,
            ) -> oxvdb_status {
                boundary(|| {
                    let Some(f) = velocity else {
                        return Err(Error::new(OXVDB_STATUS_NULL_POINTER, "velocity is NULL"));
                    };
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (options, out, mut g) = unsafe {
                        (options.as_ref(), Out::new(steps_out, "steps_out")?, body_mut(grid, "grid")?)
                    };
                    let cb = Callback { f, user };
                    let field = FnField(move |p: DVec3, t: f64| cb.at(p, t));
                    out.write(advect::<$t, _>(g.grid_mut(), field, options, t0, t1)?);
                    Ok(())
                })
            }
        }
    };
}

/// Takes the types of `for_each_value_type!` and stamps the advection family for the
/// floating-point ones.
macro_rules! advection_types {
    (f32, $t:ty, $v:ty, $e:ty, $what:literal) => {
        advection_api!(f32, f32);
    };
    (f64, $t:ty, $v:ty, $e:ty, $what:literal) => {
        advection_api!(f64, f64);
    };
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => {};
}

for_each_value_type!(advection_types);

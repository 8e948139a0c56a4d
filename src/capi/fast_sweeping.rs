//! Fast sweeping on float and double grids: signed distance fields from fog volumes and
//! level sets, field extension off a surface, narrow-band dilation and extension into a
//! mask (src/tools/fast_sweeping.rs, OpenVDB's `tools::FastSweeping`). Every function
//! returns new grids.

use std::ffi::c_void;

use glam::{DVec3, Vec3};

use crate::tools::{self, SweepDomain, SweepError, SweepInput, SweepOptions, SweepReport};

use super::boundary::{Out, boundary};
use super::error::{Error, OXVDB_STATUS_INVALID_ARGUMENT, enum_arg, oxvdb_status};
use super::grid::{GridBody, oxvdb_grid_mask, oxvdb_grid_vec3f};
use super::handle::{body_ref, new_handle};
use super::morphology::neighbors as nearest_neighbors;
use super::types::{oxvdb_vec3d, oxvdb_vec3f};

/// What the input grid of `_extend_field` holds (passed as `uint32_t`; other values fail
/// with OXVDB_STATUS_INVALID_ENUM).
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_sweep_input {
    /// A signed distance field (level set): above the isovalue is outside, positive.
    OXVDB_SWEEP_INPUT_SDF = 0,
    /// A fog volume (any scalar field): above the isovalue is inside, negative.
    OXVDB_SWEEP_INPUT_FOG = 1,
}

/// Which side of the surface `_dilate_sdf` grows (OpenVDB's `FastSweepingDomain`, same
/// values; passed as `uint32_t`, other values fail with OXVDB_STATUS_INVALID_ENUM).
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_sweep_domain {
    /// Both sides (`SWEEP_ALL`).
    OXVDB_SWEEP_ALL = 0,
    /// Only the positive side, outside (`SWEEP_GREATER_THAN_ISOVALUE`).
    OXVDB_SWEEP_GREATER_THAN_ISOVALUE = 1,
    /// Only the negative side, inside (`SWEEP_LESS_THAN_ISOVALUE`).
    OXVDB_SWEEP_LESS_THAN_ISOVALUE = 2,
}

/// How long fast sweeping runs. NULL options mean `oxvdb_sweep_options_default`'s: 1
/// iteration, no tolerance (OpenVDB's default).
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct oxvdb_sweep_options {
    /// Iterations of 8 sweeps each (OpenVDB's `nIter`), 1 to 10000.
    pub iterations: u32,
    /// Beyond OpenVDB: stop once an iteration changes no value by `tolerance` (world
    /// units) or more; 0 runs every iteration. Finite, not negative.
    pub tolerance: f64,
}

/// What a fast-sweeping call did.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct oxvdb_sweep_report {
    /// Iterations done: fewer than asked when the tolerance was met.
    pub iterations: u32,
    /// The largest change of a distance in the last iteration (world units; a voxel's
    /// first value counts as a change of FLT_MAX or DBL_MAX).
    pub max_change: f64,
}

/// The field to extend, called with a world position on the surface; returns the
/// field's value there. `user` is the pointer given with it. Called from several
/// threads at once (the library's thread pool): it must be thread-safe.
pub type oxvdb_ext_fn = Option<unsafe extern "C" fn(user: *mut c_void, world: oxvdb_vec3d) -> f64>;

/// The vector field to extend, as `oxvdb_ext_fn` (several threads at once).
pub type oxvdb_ext_vec3_fn =
    Option<unsafe extern "C" fn(user: *mut c_void, world: oxvdb_vec3d) -> oxvdb_vec3d>;

/// Most iterations and dilation voxels one call accepts: more would let one call run (or
/// allocate) without bound.
const MAX_ITERATIONS: u32 = 10_000;
const MAX_DILATION: u32 = 1_000;

/// Writes the defaults (1 iteration, tolerance 0) to `*options_out`.
///
/// Ownership: writes the caller's struct. Threads: any thread.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_sweep_options_default(
    options_out: *mut oxvdb_sweep_options,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rule 1: pointer arguments are NULL or valid.
        let out = unsafe { Out::new(options_out, "options_out")? };
        out.write(oxvdb_sweep_options {
            iterations: 1,
            tolerance: 0.0,
        });
        Ok(())
    })
}

impl From<SweepError> for Error {
    fn from(e: SweepError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

/// The engine options of `o` (NULL: the defaults), checked.
fn sweep_options(o: Option<&oxvdb_sweep_options>) -> Result<SweepOptions, Error> {
    let Some(o) = o else {
        return Ok(SweepOptions::default());
    };
    if o.iterations == 0 || o.iterations > MAX_ITERATIONS {
        return Err(Error::new(
            OXVDB_STATUS_INVALID_ARGUMENT,
            format!(
                "{} iterations: fast sweeping needs 1 to {MAX_ITERATIONS}",
                o.iterations
            ),
        ));
    }
    if !(o.tolerance.is_finite() && o.tolerance >= 0.0) {
        return Err(Error::new(
            OXVDB_STATUS_INVALID_ARGUMENT,
            format!("tolerance {}: must be finite and not negative", o.tolerance),
        ));
    }
    Ok(SweepOptions {
        iterations: o.iterations,
        tolerance: o.tolerance,
    })
}

fn report(r: SweepReport) -> oxvdb_sweep_report {
    oxvdb_sweep_report {
        iterations: r.iterations,
        max_change: r.max_change,
    }
}

fn sweep_input(raw: u32) -> Result<SweepInput, Error> {
    use oxvdb_sweep_input::*;
    enum_arg(
        raw,
        &[
            (OXVDB_SWEEP_INPUT_SDF as u32, SweepInput::Sdf),
            (OXVDB_SWEEP_INPUT_FOG as u32, SweepInput::Fog),
        ],
        "input",
        "an oxvdb_sweep_input (0 or 1)",
    )
}

fn sweep_domain(raw: u32) -> Result<SweepDomain, Error> {
    use oxvdb_sweep_domain::*;
    enum_arg(
        raw,
        &[
            (OXVDB_SWEEP_ALL as u32, SweepDomain::All),
            (
                OXVDB_SWEEP_GREATER_THAN_ISOVALUE as u32,
                SweepDomain::GreaterThanIsovalue,
            ),
            (
                OXVDB_SWEEP_LESS_THAN_ISOVALUE as u32,
                SweepDomain::LessThanIsovalue,
            ),
        ],
        "domain",
        "an oxvdb_sweep_domain (0, 1 or 2)",
    )
}

/// A caller's `user` pointer, shared with the threads that call its callback.
#[derive(Clone, Copy)]
struct User(*mut c_void);

// SAFETY: the header documents that the callbacks are called from several threads at
// once; the caller promises that its callback and `user` allow that.
unsafe impl Sync for User {}
// SAFETY: as for `Sync`.
unsafe impl Send for User {}

impl User {
    /// The callback `f` at `p`.
    fn call<R>(&self, f: unsafe extern "C" fn(*mut c_void, oxvdb_vec3d) -> R, p: DVec3) -> R {
        // SAFETY: `f` is the caller's callback, valid for the call; header: it may be
        // called from any thread with `user`.
        unsafe { f(self.0, p.into()) }
    }
}

fn callback<F>(f: Option<F>) -> Result<F, Error> {
    f.ok_or_else(|| super::boundary::null("f"))
}

macro_rules! sweep_api {
    ($s:ident, $t:ty) => {
        paste::paste! {
            use super::grid::[<oxvdb_grid_ $s>];

            /// The signed distance field of the fog volume `grid` at `isovalue`, by fast
            /// sweeping (OpenVDB's `tools::fogToSdf`): negative inside (values above the
            /// isovalue), the active topology of `grid` (active tiles voxelized), class
            /// "level set"; background and inactive values the largest distances found,
            /// by sign. Fails with OXVDB_STATUS_INVALID_ARGUMENT if no active voxel has a
            /// face neighbour across the isovalue, if every active voxel does, with bad
            /// options or voxels that are not cubes.
            ///
            /// Ownership: borrows `grid` for the call; `*sdf_out` is a new handle owned by
            /// the caller (free it with `_free`); writes `*report_out`. Threads: reads
            /// `grid`; runs on the library's thread pool; the result is the same at any
            /// thread count.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _fog_to_sdf>](
                grid: *const [<oxvdb_grid_ $s>],
                isovalue: $t,
                options: *const oxvdb_sweep_options,
                sdf_out: *mut *mut [<oxvdb_grid_ $s>],
                report_out: *mut oxvdb_sweep_report,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (g, options, out, rep) = unsafe {
                        (
                            body_ref(grid, "grid")?,
                            options.as_ref(),
                            Out::new(sdf_out, "sdf_out")?,
                            Out::new(report_out, "report_out")?,
                        )
                    };
                    let options = sweep_options(options)?;
                    let (sdf, r) = tools::fog_to_sdf(&g.grid, isovalue, options)?;
                    out.write(new_handle(GridBody::from_grid(sdf)));
                    rep.write(report(r));
                    Ok(())
                })
            }

            /// The level set `grid` redistanced to its `isovalue` surface by fast sweeping
            /// (OpenVDB's `tools::sdfToSdf`). Fails as `_fog_to_sdf`, and if `grid` has
            /// active tiles.
            ///
            /// Ownership and threads as `_fog_to_sdf`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _sdf_to_sdf>](
                grid: *const [<oxvdb_grid_ $s>],
                isovalue: $t,
                options: *const oxvdb_sweep_options,
                sdf_out: *mut *mut [<oxvdb_grid_ $s>],
                report_out: *mut oxvdb_sweep_report,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (g, options, out, rep) = unsafe {
                        (
                            body_ref(grid, "grid")?,
                            options.as_ref(),
                            Out::new(sdf_out, "sdf_out")?,
                            Out::new(report_out, "report_out")?,
                        )
                    };
                    let options = sweep_options(options)?;
                    let (sdf, r) = tools::sdf_to_sdf(&g.grid, isovalue, options)?;
                    out.write(new_handle(GridBody::from_grid(sdf)));
                    rep.write(report(r));
                    Ok(())
                })
            }

            /// The level set `grid` with its band widened by `dilation` voxels (at most
            /// 1000) of `neighbors` (an `oxvdb_neighbors`) on the sides `domain` (an
            /// `oxvdb_sweep_domain`) names, the new voxels solved by fast sweeping
            /// (OpenVDB's `tools::dilateSdf`): the band's voxels below the background in
            /// magnitude keep their values. Fails as `_sdf_to_sdf`; unknown enum values
            /// with OXVDB_STATUS_INVALID_ENUM.
            ///
            /// Ownership and threads as `_fog_to_sdf`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _dilate_sdf>](
                grid: *const [<oxvdb_grid_ $s>],
                dilation: u32,
                neighbors: u32,
                domain: u32,
                options: *const oxvdb_sweep_options,
                sdf_out: *mut *mut [<oxvdb_grid_ $s>],
                report_out: *mut oxvdb_sweep_report,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (g, options, out, rep) = unsafe {
                        (
                            body_ref(grid, "grid")?,
                            options.as_ref(),
                            Out::new(sdf_out, "sdf_out")?,
                            Out::new(report_out, "report_out")?,
                        )
                    };
                    let nn = nearest_neighbors(neighbors)?;
                    let domain = sweep_domain(domain)?;
                    if dilation > MAX_DILATION {
                        return Err(Error::new(
                            OXVDB_STATUS_INVALID_ARGUMENT,
                            format!("dilation {dilation}: at most {MAX_DILATION} voxels"),
                        ));
                    }
                    let options = sweep_options(options)?;
                    let (sdf, r) = tools::dilate_sdf(&g.grid, dilation, nn, domain, options)?;
                    out.write(new_handle(GridBody::from_grid(sdf)));
                    rep.write(report(r));
                    Ok(())
                })
            }

            /// The level set `grid` extended into the active voxels of `mask` by fast
            /// sweeping (OpenVDB's `tools::maskSdf`): the active topology is the union of
            /// both, the level set's active voxels keep their values. The mask's active
            /// tiles count as voxels unless `ignore_active_tiles` (then they are left
            /// out). Fails as `_sdf_to_sdf`, and if the transforms differ.
            ///
            /// Ownership: borrows `grid` and `mask` for the call; otherwise as
            /// `_fog_to_sdf`. Threads: reads both.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _mask_sdf>](
                grid: *const [<oxvdb_grid_ $s>],
                mask: *const oxvdb_grid_mask,
                ignore_active_tiles: bool,
                options: *const oxvdb_sweep_options,
                sdf_out: *mut *mut [<oxvdb_grid_ $s>],
                report_out: *mut oxvdb_sweep_report,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (g, m, options, out, rep) = unsafe {
                        (
                            body_ref(grid, "grid")?,
                            body_ref(mask, "mask")?,
                            options.as_ref(),
                            Out::new(sdf_out, "sdf_out")?,
                            Out::new(report_out, "report_out")?,
                        )
                    };
                    let options = sweep_options(options)?;
                    let (sdf, r) = tools::mask_sdf(&g.grid, &m.grid, ignore_active_tiles, options)?;
                    out.write(new_handle(GridBody::from_grid(sdf)));
                    rep.write(report(r));
                    Ok(())
                })
            }

            /// The signed distance field of `grid` (`input`: an `oxvdb_sweep_input`, a
            /// level set or a fog volume) at `isovalue` and the field `f` extended off
            /// that surface (OpenVDB's `sdfToSdfAndExt` / `fogToSdfAndExt` with
            /// `SWEEP_ALL`). Each boundary voxel gets `f` at the surface crossings next to
            /// it (world positions through `grid`'s transform; OpenVDB 10.0.1 passes index
            /// positions), the other voxels the value of their upwind neighbours. The
            /// field grid has the distance field's active topology and transform, the
            /// value `background` wherever the sweep did not reach and off the band.
            /// `f` returns double; the field holds it rounded to the grid's type. Fails
            /// as `_fog_to_sdf` (`_sdf_to_sdf` for a level set); a NULL `f` with
            /// OXVDB_STATUS_NULL_POINTER.
            ///
            /// Ownership: borrows `grid` for the call; `*sdf_out` and `*ext_out` are new
            /// handles owned by the caller. `f` and `user` are used only during the call.
            /// Threads: `f` is called from several threads at once.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _extend_field>](
                grid: *const [<oxvdb_grid_ $s>],
                input: u32,
                isovalue: $t,
                f: oxvdb_ext_fn,
                user: *mut c_void,
                background: $t,
                options: *const oxvdb_sweep_options,
                sdf_out: *mut *mut [<oxvdb_grid_ $s>],
                ext_out: *mut *mut [<oxvdb_grid_ $s>],
                report_out: *mut oxvdb_sweep_report,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (g, options, out, ext, rep) = unsafe {
                        (
                            body_ref(grid, "grid")?,
                            options.as_ref(),
                            Out::new(sdf_out, "sdf_out")?,
                            Out::new(ext_out, "ext_out")?,
                            Out::new(report_out, "report_out")?,
                        )
                    };
                    let f = callback(f)?;
                    let input = sweep_input(input)?;
                    let options = sweep_options(options)?;
                    let user = User(user);
                    let field = move |p: DVec3| user.call(f, p) as $t;
                    let (sdf, e, r) =
                        tools::sdf_and_ext(&g.grid, input, isovalue, background, &field, options)?;
                    out.write(new_handle(GridBody::from_grid(sdf)));
                    ext.write(new_handle(GridBody::from_grid(e)));
                    rep.write(report(r));
                    Ok(())
                })
            }

            /// As `_extend_field`, for a vector field: `f` returns a vec3d, the field grid
            /// holds vec3f (rounded).
            ///
            /// Ownership and threads as `_extend_field`; free `*ext_out` with
            /// `oxvdb_grid_vec3f_free`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _extend_field_vec3>](
                grid: *const [<oxvdb_grid_ $s>],
                input: u32,
                isovalue: $t,
                f: oxvdb_ext_vec3_fn,
                user: *mut c_void,
                background: oxvdb_vec3f,
                options: *const oxvdb_sweep_options,
                sdf_out: *mut *mut [<oxvdb_grid_ $s>],
                ext_out: *mut *mut oxvdb_grid_vec3f,
                report_out: *mut oxvdb_sweep_report,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (g, options, out, ext, rep) = unsafe {
                        (
                            body_ref(grid, "grid")?,
                            options.as_ref(),
                            Out::new(sdf_out, "sdf_out")?,
                            Out::new(ext_out, "ext_out")?,
                            Out::new(report_out, "report_out")?,
                        )
                    };
                    let f = callback(f)?;
                    let input = sweep_input(input)?;
                    let options = sweep_options(options)?;
                    let user = User(user);
                    let field = move |p: DVec3| {
                        let v = user.call(f, p);
                        Vec3::new(v.x as f32, v.y as f32, v.z as f32)
                    };
                    let bg = Vec3::new(background.x, background.y, background.z);
                    let (sdf, e, r) =
                        tools::sdf_and_ext(&g.grid, input, isovalue, bg, &field, options)?;
                    out.write(new_handle(GridBody::from_grid(sdf)));
                    ext.write(new_handle(GridBody::from_grid(e)));
                    rep.write(report(r));
                    Ok(())
                })
            }
        }
    };
}

sweep_api!(f32, f32);
sweep_api!(f64, f64);

//! Particles to a narrow-band level set from caller arrays: spheres or trails of spheres
//! CSG-unioned into a new float or double grid (src/tools/particles_to_level_set.rs,
//! OpenVDB's `tools::ParticlesToLevelSet`).

use glam::Vec3;

use crate::tools::{self, ParticleError, ParticleReport, Particles, ParticlesOptions, Trails};

use super::boundary::{Out, boundary, null, slice};
use super::error::{Error, OXVDB_STATUS_INVALID_ARGUMENT, oxvdb_status};
use super::grid::GridBody;
use super::handle::new_handle;

/// How particles become a level set. NULL options mean
/// `oxvdb_particles_options_default`'s, which are OpenVDB's.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct oxvdb_particles_options {
    /// Half width of the narrow band in voxels, above 1 (default 3); the background is
    /// `half_width * voxel_size`.
    pub half_width: f64,
    /// The radius of every particle when `radii` is NULL, world units, finite and not
    /// negative (default 1).
    pub radius: f64,
    /// Multiplies every radius: finite, above 0 (default 1).
    pub radius_scale: f64,
    /// Particles under this radius in voxels are left out and trails end at it: finite,
    /// not negative, above 0 with trails (default 1.5, OpenVDB's).
    pub min_radius: f64,
    /// Particles over this radius in voxels are left out: at least `min_radius`, may be
    /// infinite (default 100, OpenVDB's).
    pub max_radius: f64,
    /// Rasterize each particle as a trail of spheres against its velocity (OpenVDB's
    /// `rasterizeTrails`) instead of one sphere; needs `velocities` (default false).
    pub trails: bool,
    /// OpenVDB's trail `delta`: consecutive spheres lie `0.5 * delta * R` apart (`R` the
    /// radius in voxels of the one before); finite, above 0 (default 1).
    pub trail_delta: f64,
    /// Multiplies every velocity; a trail is as long as the scaled speed. Finite, not
    /// negative (default 1).
    pub velocity_scale: f64,
}

/// How many particles were rasterized and how many left out by their size.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct oxvdb_particles_report {
    /// Particles rasterized.
    pub rasterized: u64,
    /// Particles left out: radius under `min_radius` voxels (OpenVDB's `getMinCount`).
    pub too_small: u64,
    /// Particles left out: radius over `max_radius` voxels (OpenVDB's `getMaxCount`).
    pub too_large: u64,
}

impl From<ParticlesOptions> for oxvdb_particles_options {
    fn from(o: ParticlesOptions) -> Self {
        let t = o.trails.unwrap_or_default();
        oxvdb_particles_options {
            half_width: o.half_width,
            radius: o.radius,
            radius_scale: o.radius_scale,
            min_radius: o.min_radius,
            max_radius: o.max_radius,
            trails: o.trails.is_some(),
            trail_delta: t.delta,
            velocity_scale: t.velocity_scale,
        }
    }
}

impl From<&oxvdb_particles_options> for ParticlesOptions {
    fn from(o: &oxvdb_particles_options) -> Self {
        ParticlesOptions {
            half_width: o.half_width,
            radius: o.radius,
            radius_scale: o.radius_scale,
            min_radius: o.min_radius,
            max_radius: o.max_radius,
            trails: o.trails.then_some(Trails {
                delta: o.trail_delta,
                velocity_scale: o.velocity_scale,
            }),
        }
    }
}

impl From<ParticleReport> for oxvdb_particles_report {
    fn from(r: ParticleReport) -> Self {
        oxvdb_particles_report {
            rasterized: r.rasterized as u64,
            too_small: r.too_small as u64,
            too_large: r.too_large as u64,
        }
    }
}

impl From<ParticleError> for Error {
    fn from(e: ParticleError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

/// Writes the defaults (OpenVDB's: half width 3, radius 1, radius scale 1, min radius
/// 1.5, max radius 100, no trails, trail delta 1, velocity scale 1) to `*options_out`.
///
/// Ownership: writes the caller's struct. Threads: any thread.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_particles_options_default(
    options_out: *mut oxvdb_particles_options,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rule 1: pointer arguments are NULL or valid.
        let out = unsafe { Out::new(options_out, "options_out")? };
        out.write(ParticlesOptions::default().into());
        Ok(())
    })
}

/// Rows of three floats as vectors.
fn vec3s(rows: &[[f32; 3]]) -> Vec<Vec3> {
    rows.iter().map(|&r| Vec3::from_array(r)).collect()
}

macro_rules! particles_api {
    ($s:ident, $t:ty) => {
        paste::paste! {
            use super::grid::[<oxvdb_grid_ $s>];

            #[doc = concat!(" Rasterizes `n` particles into a new `", stringify!($t), "` narrow-band level set of")]
            /// `voxel_size` (OpenVDB's `particlesToSdf`, or `particleTrailsToSdf` with
            /// `options->trails`): the CSG union of a sphere per particle at
            /// `positions[i]` with radius `radii[i]` (world units; NULL: every particle
            /// has `options->radius`), times `options->radius_scale`. With trails, each
            /// particle is a trail of shrinking spheres against `velocities[i]` (world
            /// units; ignored without trails). Particles whose radius in voxels is under
            /// `min_radius` or over `max_radius` are left out and counted. Active signed
            /// distances within `half_width` voxels of the surface, inactive
            /// -background inside the spheres and +background (`half_width *
            /// voxel_size`) elsewhere, pruned; linear transform of `voxel_size`; class
            /// "level set". `n == 0` gives an empty grid.
            ///
            /// Fails with OXVDB_STATUS_NULL_POINTER if `positions` is NULL with `n > 0`,
            /// or `velocities` with trails; OXVDB_STATUS_INVALID_ARGUMENT for a voxel
            /// size that is not positive and finite, options out of range, a NaN or
            /// infinite position or velocity, a negative, NaN or infinite radius, or a
            /// sphere reaching beyond 2^30 voxels.
            ///
            /// Ownership: borrows `positions[0..n]`, `radii[0..n]` and
            /// `velocities[0..n]` (each unless NULL) and `*options` for the call;
            /// `*grid_out` is a new handle owned by the caller (free it with `_free`);
            /// writes `*report_out` unless NULL. Threads: runs on the library's thread
            /// pool; the result is the same at any thread count.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_particles_to_level_set_ $s>](
                positions: *const [f32; 3],
                radii: *const f32,
                velocities: *const [f32; 3],
                n: usize,
                voxel_size: f64,
                options: *const oxvdb_particles_options,
                grid_out: *mut *mut [<oxvdb_grid_ $s>],
                report_out: *mut oxvdb_particles_report,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rule 1: pointer arguments are NULL or valid, arrays
                    // of `n` elements.
                    let (out, options, positions, radii, velocities) = unsafe {
                        (
                            Out::new(grid_out, "grid_out")?,
                            options.as_ref(),
                            slice(positions, n, "positions")?,
                            (!radii.is_null()).then(|| slice(radii, n, "radii")).transpose()?,
                            (!velocities.is_null())
                                .then(|| slice(velocities, n, "velocities"))
                                .transpose()?,
                        )
                    };
                    let options = options.map_or_else(ParticlesOptions::default, Into::into);
                    if options.trails.is_some() && velocities.is_none() && n > 0 {
                        return Err(null("velocities"));
                    }
                    let (positions, velocities) = (vec3s(positions), velocities.map(vec3s));
                    let particles = Particles {
                        positions: &positions,
                        radii,
                        velocities: velocities.as_deref(),
                    };
                    let (grid, report) =
                        tools::particles_to_level_set::<$t>(&particles, voxel_size, &options)?;
                    out.write(new_handle(GridBody::from_grid(grid)));
                    // SAFETY: header rule 1; NULL is allowed and skips the report.
                    if let Some(r) = unsafe { report_out.as_mut() } {
                        *r = report.into();
                    }
                    Ok(())
                })
            }
        }
    };
}

particles_api!(f32, f32);
particles_api!(f64, f64);

#[cfg(test)]
mod tests {
    use std::ptr;

    use super::super::error::*;
    use super::super::grid::*;
    use super::*;

    #[test]
    fn status_paths() {
        let p = [[0.0f32, 0.0, 0.0], [1.0, 0.5, 0.0]];
        let r = [0.5f32, -1.0];
        let v = [[1.0f32, 0.0, 0.0]; 2];
        let mut o = std::mem::MaybeUninit::uninit();
        let mut g: *mut oxvdb_grid_f32 = ptr::null_mut();
        let mut rep = oxvdb_particles_report {
            rasterized: 9,
            too_small: 9,
            too_large: 9,
        };
        // SAFETY: valid or NULL pointers throughout; handles from this library.
        unsafe {
            assert_eq!(
                oxvdb_particles_options_default(o.as_mut_ptr()),
                OXVDB_STATUS_OK
            );
            let mut o = o.assume_init();
            assert_eq!(o.min_radius, 1.5);
            let call = |g: &mut *mut oxvdb_grid_f32,
                        rep: &mut oxvdb_particles_report,
                        radii: *const f32,
                        vel: *const [f32; 3],
                        o: *const oxvdb_particles_options| {
                oxvdb_particles_to_level_set_f32(p.as_ptr(), radii, vel, 2, 0.1, o, g, rep)
            };
            // A negative radius, then NULL radii: every particle has options' radius.
            assert_eq!(
                call(&mut g, &mut rep, r.as_ptr(), ptr::null(), &o),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            assert!(g.is_null() && rep.rasterized == 9, "no output on failure");
            let msg = std::ffi::CStr::from_ptr(oxvdb_last_error_message());
            assert!(msg.to_str().unwrap().contains("particle 1"));
            assert_eq!(
                call(&mut g, &mut rep, ptr::null(), ptr::null(), ptr::null()),
                OXVDB_STATUS_OK
            );
            assert_eq!((rep.rasterized, rep.too_small, rep.too_large), (2, 0, 0));
            oxvdb_grid_f32_free(g);
            o.trails = true;
            assert_eq!(
                call(&mut g, &mut rep, ptr::null(), ptr::null(), &o),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(
                call(&mut g, &mut rep, ptr::null(), v.as_ptr(), &o),
                OXVDB_STATUS_OK
            );
            oxvdb_grid_f32_free(g);
            o.trail_delta = 0.0;
            assert_eq!(
                call(&mut g, &mut rep, ptr::null(), v.as_ptr(), &o),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            assert_eq!(
                oxvdb_particles_to_level_set_f32(
                    ptr::null(),
                    ptr::null(),
                    ptr::null(),
                    2,
                    0.1,
                    ptr::null(),
                    &mut g,
                    ptr::null_mut()
                ),
                OXVDB_STATUS_NULL_POINTER
            );
            let mut d: *mut oxvdb_grid_f64 = ptr::null_mut();
            assert_eq!(
                oxvdb_particles_to_level_set_f64(
                    ptr::null(),
                    ptr::null(),
                    ptr::null(),
                    0,
                    0.5,
                    ptr::null(),
                    &mut d,
                    ptr::null_mut()
                ),
                OXVDB_STATUS_OK
            );
            let mut bg = 0.0;
            assert_eq!(oxvdb_grid_f64_background(d, &mut bg), OXVDB_STATUS_OK);
            assert_eq!(bg, 1.5);
            oxvdb_grid_f64_free(d);
            assert_eq!(
                oxvdb_particles_to_level_set_f64(
                    p.as_ptr(),
                    ptr::null(),
                    ptr::null(),
                    2,
                    -1.0,
                    ptr::null(),
                    &mut d,
                    ptr::null_mut()
                ),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
        }
    }
}

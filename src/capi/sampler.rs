//! Sampling grids at fractional positions: point, box (trilinear) and quadratic
//! interpolation in index or world space, one point or a batch.

use std::mem::MaybeUninit;

use glam::DVec3;

use crate::tools::sampler::{self, SamplerKind, Space};

use super::boundary::{Out, boundary, slice, slice_out};
use super::error::enum_arg;
use super::error::{Error, oxvdb_status};
use super::grid::{oxvdb_grid_f32, oxvdb_grid_f64, oxvdb_grid_vec3f};
use super::handle::body_ref;
use super::types::{CValue, oxvdb_vec3d, oxvdb_vec3f};

/// An interpolation scheme (OpenVDB's samplers in tools/Interpolation.h).
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_sampler {
    /// The nearest voxel: coordinates rounded half away from zero (`PointSampler`).
    OXVDB_SAMPLER_POINT = 0,
    /// Trilinear over the 8 voxels from floor(p) to floor(p) + 1 (`BoxSampler`).
    OXVDB_SAMPLER_BOX = 1,
    /// Triquadratic over the 27 voxels floor(p) - 1 to floor(p) + 1
    /// (`QuadraticSampler`).
    OXVDB_SAMPLER_QUADRATIC = 2,
}

/// The space sample positions are given in.
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_space {
    /// Fractional voxel coordinates (voxel centres at integers).
    OXVDB_SPACE_INDEX = 0,
    /// World coordinates, mapped to index space by the grid's transform.
    OXVDB_SPACE_WORLD = 1,
}

fn sampler_kind(raw: u32) -> Result<SamplerKind, Error> {
    use oxvdb_sampler::*;
    enum_arg(
        raw,
        &[
            (OXVDB_SAMPLER_POINT as u32, SamplerKind::Point),
            (OXVDB_SAMPLER_BOX as u32, SamplerKind::Box),
            (OXVDB_SAMPLER_QUADRATIC as u32, SamplerKind::Quadratic),
        ],
        "sampler",
        "an oxvdb_sampler (0, 1 or 2)",
    )
}

fn space(raw: u32) -> Result<Space, Error> {
    use oxvdb_space::*;
    enum_arg(
        raw,
        &[
            (OXVDB_SPACE_INDEX as u32, Space::Index),
            (OXVDB_SPACE_WORLD as u32, Space::World),
        ],
        "space",
        "an oxvdb_space (0 or 1)",
    )
}

macro_rules! sampler_api {
    ($s:ident, $t:ty, $v:ty) => { paste::paste! {
        /// The value of `grid` at `point` interpolated by `sampler` (an `oxvdb_sampler`),
        /// `point` in `space` (an `oxvdb_space`); bad enums fail with
        /// OXVDB_STATUS_INVALID_ENUM. Inactive voxels and the background take part like
        /// any value, as in OpenVDB.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _sample>](
            grid: *const [<oxvdb_grid_ $s>],
            sampler: u32,
            space: u32,
            point: oxvdb_vec3d,
            value_out: *mut $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(value_out, "value_out")?) };
                let (kind, space) = (sampler_kind(sampler)?, self::space(space)?);
                let mut v = [<$t>::default()];
                sampler::sample_batch(&g.grid, kind, space, &[DVec3::from(point)], &mut v);
                out.write(v[0].to_c(true));
                Ok(())
            })
        }

        /// Samples `grid` at `n` points (`points[i]` into `values_out[i]`) as `_sample`
        /// does, in parallel; each value equals the single-point call's. `n == 0` allows
        /// NULL arrays; the arrays must not overlap.
        ///
        /// Ownership: borrows the arrays for the call. Threads: reads `grid`; runs in
        /// parallel inside.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _sample_batch>](
            grid: *const [<oxvdb_grid_ $s>],
            sampler: u32,
            space: u32,
            points: *const oxvdb_vec3d,
            n: usize,
            values_out: *mut $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, points, out) = unsafe {
                    (body_ref(grid, "grid")?, slice(points, n, "points")?, slice_out(values_out, n, "values_out")?)
                };
                let (kind, space) = (sampler_kind(sampler)?, self::space(space)?);
                sampler::sample_batch_with(
                    &g.grid, kind, space, points, out,
                    DVec3::from,
                    |v: $t| MaybeUninit::new(v.to_c(true)),
                );
                Ok(())
            })
        }
    }};
}

sampler_api!(f32, f32, f32);
sampler_api!(f64, f64, f64);
sampler_api!(vec3f, glam::Vec3, oxvdb_vec3f);

#[cfg(test)]
mod tests {
    use crate::capi::error::OXVDB_STATUS_INVALID_ENUM;
    use std::ptr;

    use super::super::error::{
        OXVDB_STATUS_FREED_HANDLE, OXVDB_STATUS_NULL_POINTER, OXVDB_STATUS_OK,
        OXVDB_STATUS_WRONG_HANDLE_TYPE,
    };
    use super::super::grid::{
        oxvdb_grid_f32_free, oxvdb_grid_f32_new, oxvdb_grid_f32_set,
        oxvdb_grid_f32_set_scale_translation, oxvdb_grid_vec3f_free,
    };
    use super::super::operators::{
        oxvdb_grid_f32_gradient, oxvdb_grid_f32_laplacian, oxvdb_grid_vec3f_curl,
        oxvdb_grid_vec3f_divergence,
    };
    use super::super::types::oxvdb_coord;
    use super::*;

    /// Status paths of the operator and sampler exports: NULL arguments, wrong and freed
    /// handles, bad enums; outputs untouched on failure; a sample through the C API
    /// equals the engine's.
    #[test]
    fn status_paths() {
        // SAFETY: every pointer is NULL, a valid output, or a handle of this library
        // (live or freed), as the header's rules allow.
        unsafe {
            let mut g = ptr::null_mut();
            assert_eq!(oxvdb_grid_f32_new(2.0, &mut g), OXVDB_STATUS_OK);
            let half = oxvdb_vec3d {
                x: 0.5,
                y: 0.5,
                z: 0.5,
            };
            assert_eq!(
                oxvdb_grid_f32_set_scale_translation(g, half, oxvdb_vec3d::default()),
                OXVDB_STATUS_OK
            );
            assert_eq!(
                oxvdb_grid_f32_set(g, oxvdb_coord { x: 1, y: 0, z: 0 }, 4.0),
                OXVDB_STATUS_OK
            );
            let mut v = -7.0f32;
            let p = oxvdb_vec3d {
                x: 0.25,
                y: 0.0,
                z: 0.0,
            };
            assert_eq!(
                oxvdb_grid_f32_sample(g, 3, 0, p, &mut v),
                OXVDB_STATUS_INVALID_ENUM
            );
            assert_eq!(
                oxvdb_grid_f32_sample(g, 1, 2, p, &mut v),
                OXVDB_STATUS_INVALID_ENUM
            );
            assert_eq!(v, -7.0);
            assert_eq!(
                oxvdb_grid_f32_sample(g, 1, 0, p, ptr::null_mut()),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(
                oxvdb_grid_f32_sample(ptr::null(), 1, 0, p, &mut v),
                OXVDB_STATUS_NULL_POINTER
            );
            // Box in index space: a quarter of the way from 2 (background) to 4.
            assert_eq!(oxvdb_grid_f32_sample(g, 1, 0, p, &mut v), OXVDB_STATUS_OK);
            assert_eq!(v, 2.5);
            // World (0.625, 0, 0) is index 1.25: between 4 and the background 2.
            let w = oxvdb_vec3d {
                x: 0.625,
                y: 0.0,
                z: 0.0,
            };
            assert_eq!(oxvdb_grid_f32_sample(g, 1, 1, w, &mut v), OXVDB_STATUS_OK);
            assert_eq!(v, 3.5);
            // Point sampler in index space: 0.25 rounds to voxel 0, 0.625 to voxel 1.
            let pts = [p, w];
            let mut out = [0.0f32; 2];
            assert_eq!(
                oxvdb_grid_f32_sample_batch(g, 0, 0, pts.as_ptr(), 2, out.as_mut_ptr()),
                OXVDB_STATUS_OK
            );
            assert_eq!(out, [2.0, 4.0]);
            assert_eq!(
                oxvdb_grid_f32_sample_batch(g, 0, 1, ptr::null(), 2, out.as_mut_ptr()),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(
                oxvdb_grid_f32_sample_batch(g, 0, 1, ptr::null(), 0, ptr::null_mut()),
                OXVDB_STATUS_OK
            );

            let mut grad = ptr::null_mut();
            assert_eq!(
                oxvdb_grid_f32_gradient(g, ptr::null_mut()),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(oxvdb_grid_f32_gradient(g, &mut grad), OXVDB_STATUS_OK);
            let mut div = ptr::null_mut();
            assert_eq!(
                oxvdb_grid_vec3f_divergence(g.cast(), &mut div),
                OXVDB_STATUS_WRONG_HANDLE_TYPE
            );
            assert!(div.is_null());
            assert_eq!(oxvdb_grid_vec3f_divergence(grad, &mut div), OXVDB_STATUS_OK);
            let mut curl = ptr::null_mut();
            assert_eq!(oxvdb_grid_vec3f_curl(grad, &mut curl), OXVDB_STATUS_OK);
            assert_eq!(oxvdb_grid_vec3f_free(curl), OXVDB_STATUS_OK);
            assert_eq!(oxvdb_grid_vec3f_free(grad), OXVDB_STATUS_OK);
            assert_eq!(
                oxvdb_grid_vec3f_curl(grad, &mut curl),
                OXVDB_STATUS_FREED_HANDLE
            );
            assert_eq!(oxvdb_grid_f32_free(div), OXVDB_STATUS_OK);
            let mut lap = ptr::null_mut();
            assert_eq!(oxvdb_grid_f32_laplacian(g, &mut lap), OXVDB_STATUS_OK);
            assert_eq!(oxvdb_grid_f32_free(lap), OXVDB_STATUS_OK);
            assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
        }
    }
}

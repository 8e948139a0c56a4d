//! Grid operators (gradient, WENO5 upwind gradient, Laplacian, mean curvature,
//! divergence, curl, magnitude): each reads one grid and returns a new grid handle.

use crate::tools::operators;
use crate::tree::Grid;

use super::boundary::{Out, boundary};
use super::error::oxvdb_status;
use super::grid::{GridBody, oxvdb_grid_f32, oxvdb_grid_f64, oxvdb_grid_vec3f};
use super::handle::{body_ref, new_handle};
use super::types::CValue;

/// A new handle owning `grid`.
fn handle<K: super::handle::Kind<Body = GridBody<T>>, T: CValue>(grid: Grid<T>) -> *mut K {
    new_handle(GridBody::from_grid(grid))
}

macro_rules! scalar_operators {
    ($s:ident, $t:ty) => { paste::paste! {
        /// The gradient of `grid` by second-order central differences, in world space
        /// through the grid's transform (OpenVDB's `tools::gradient`): a new vec3f grid
        /// with the active topology of `grid` (active tiles voxelized), background
        /// (0, 0, 0), the same transform, no name, and `vector_type` metadata
        /// "covariant". Double grids give float components (rounded).
        ///
        /// Ownership: `*gradient_out` is a new handle owned by the caller; free it with
        /// `oxvdb_grid_vec3f_free`. Threads: reads `grid`; runs in parallel inside.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _gradient>](
            grid: *const [<oxvdb_grid_ $s>],
            gradient_out: *mut *mut oxvdb_grid_vec3f,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(gradient_out, "gradient_out")?) };
                out.write(handle(operators::gradient(&g.grid)));
                Ok(())
            })
        }

        /// The fifth-order WENO upwind gradient of the level set `grid`: per axis the
        /// one-sided WENO5 derivative that Godunov's scheme selects, upwinding away from
        /// the iso-surface `iso` (its squared length is OpenVDB's
        /// `WenoStencil::normSqGrad`). Output as for `_gradient`.
        ///
        /// Ownership: `*gradient_out` is a new handle owned by the caller; free it with
        /// `oxvdb_grid_vec3f_free`. Threads: reads `grid`; runs in parallel inside.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _gradient_weno5>](
            grid: *const [<oxvdb_grid_ $s>],
            iso: $t,
            gradient_out: *mut *mut oxvdb_grid_vec3f,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(gradient_out, "gradient_out")?) };
                out.write(handle(operators::gradient_weno5(&g.grid, iso)));
                Ok(())
            })
        }

        /// The Laplacian of `grid` by second-order central differences, in world space
        /// (OpenVDB's `tools::laplacian`): a new grid of the same type with the active
        /// topology of `grid`, background 0, the same transform and no name.
        ///
        /// Ownership: `*laplacian_out` is a new handle owned by the caller; free it with
        /// `_free`. Threads: reads `grid`; runs in parallel inside.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _laplacian>](
            grid: *const [<oxvdb_grid_ $s>],
            laplacian_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(laplacian_out, "laplacian_out")?) };
                out.write(handle(operators::laplacian(&g.grid)));
                Ok(())
            })
        }

        /// The mean curvature (k1 + k2) / 2 of the level sets of `grid`, in world space,
        /// 0 where the gradient vanishes (OpenVDB's `tools::meanCurvature`). Output as
        /// for `_laplacian`.
        ///
        /// Ownership: `*curvature_out` is a new handle owned by the caller; free it with
        /// `_free`. Threads: reads `grid`; runs in parallel inside.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _mean_curvature>](
            grid: *const [<oxvdb_grid_ $s>],
            curvature_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(curvature_out, "curvature_out")?) };
                out.write(handle(operators::mean_curvature(&g.grid)));
                Ok(())
            })
        }
    }};
}

scalar_operators!(f32, f32);
scalar_operators!(f64, f64);

/// The divergence of the vector field `grid` by second-order central differences, in
/// world space (OpenVDB's `tools::divergence`): a new float grid with the active topology
/// of `grid`, background 0, the same transform and no name.
///
/// Ownership: `*divergence_out` is a new handle owned by the caller; free it with
/// `oxvdb_grid_f32_free`. Threads: reads `grid`; runs in parallel inside.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_grid_vec3f_divergence(
    grid: *const oxvdb_grid_vec3f,
    divergence_out: *mut *mut oxvdb_grid_f32,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let (g, out) = unsafe {
            (
                body_ref(grid, "grid")?,
                Out::new(divergence_out, "divergence_out")?,
            )
        };
        out.write(handle(operators::divergence(&g.grid)));
        Ok(())
    })
}

/// The curl of the vector field `grid` by second-order central differences, in world
/// space (OpenVDB's `tools::curl`): a new vec3f grid with the active topology of `grid`,
/// background (0, 0, 0), the same transform, no name, `vector_type` "covariant".
///
/// Ownership: `*curl_out` is a new handle owned by the caller; free it with
/// `oxvdb_grid_vec3f_free`. Threads: reads `grid`; runs in parallel inside.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_grid_vec3f_curl(
    grid: *const oxvdb_grid_vec3f,
    curl_out: *mut *mut oxvdb_grid_vec3f,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(curl_out, "curl_out")?) };
        out.write(handle(operators::curl(&g.grid)));
        Ok(())
    })
}

/// The length of every active vector of `grid` (OpenVDB's `tools::magnitude`): a new
/// float grid with the active topology of `grid`, whose active tiles stay tiles of their
/// value's length; the background is the length of `grid`'s background.
///
/// Ownership: `*magnitude_out` is a new handle owned by the caller; free it with
/// `oxvdb_grid_f32_free`. Threads: reads `grid`; runs in parallel inside.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_grid_vec3f_magnitude(
    grid: *const oxvdb_grid_vec3f,
    magnitude_out: *mut *mut oxvdb_grid_f32,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let (g, out) = unsafe {
            (
                body_ref(grid, "grid")?,
                Out::new(magnitude_out, "magnitude_out")?,
            )
        };
        out.write(handle(operators::magnitude(&g.grid)));
        Ok(())
    })
}

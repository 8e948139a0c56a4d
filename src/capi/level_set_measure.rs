//! Level-set measures on grid handles: area, volume, curvatures, Euler characteristic
//! and genus, or the area and volume alone (src/tools/level_set_measure.rs, OpenVDB's
//! `tools::LevelSetMeasure`).

use crate::tools::{LevelSetMeasure, LevelSetMeasureError};

use super::boundary::{Out, boundary};
use super::error::{Error, OXVDB_STATUS_INVALID_ARGUMENT, oxvdb_status};
use super::handle::body_ref;
use super::types::for_each_value_type;

impl From<LevelSetMeasureError> for Error {
    fn from(e: LevelSetMeasureError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

/// The measures of a level set (OpenVDB's `tools::LevelSetMeasure`), in world units
/// (through the voxel size) or index units (one voxel = 1).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct oxvdb_level_set_measures {
    /// Surface area (`area`).
    pub area: f64,
    /// Enclosed volume (`volume`).
    pub volume: f64,
    /// Total mean curvature over area (`avgMeanCurvature`; 1 / r for a sphere of radius
    /// r; NaN if the area is 0).
    pub average_mean_curvature: f64,
    /// Integral of the mean curvature (k1 + k2) / 2 over the surface
    /// (`totMeanCurvature`).
    pub total_mean_curvature: f64,
    /// Integral of the Gaussian curvature k1 k2 over the surface, no unit
    /// (`totGaussianCurvature`; 4 pi for a sphere).
    pub total_gaussian_curvature: f64,
    /// Total Gaussian curvature over 2 pi, rounded (`eulerCharacteristic`: 2 for a
    /// sphere, 0 for a torus; summed over disjoint surfaces).
    pub euler_characteristic: i64,
    /// 1 - euler_characteristic / 2, integer division (`genus`; meaningful for one
    /// connected surface).
    pub genus: i64,
}

macro_rules! measure_api {
    ($s:ident, $t:ty) => { paste::paste! {
        #[doc = concat!(" Measures the `", stringify!($t), "` level set `grid` (OpenVDB's `tools::LevelSetMeasure`):")]
        /// area, volume, mean and Gaussian curvatures, Euler characteristic and genus,
        /// with OpenVDB's smeared Dirac delta of half width 1.5 voxels over the active
        /// leaf voxels (active tiles are ignored). `world_space`: world units (area
        /// times voxel size^2, volume times voxel size^3, total mean curvature times
        /// voxel size), else index units. The same bits at any thread count. Fails with
        /// OXVDB_STATUS_INVALID_ARGUMENT if the voxels are not uniform, the grid class is
        /// not "level set" or the grid is empty.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`; runs on the
        /// library's thread pool.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_measure>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            world_space: bool,
            measures_out: *mut oxvdb_level_set_measures,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe {
                    (body_ref(grid, "grid")?, Out::new(measures_out, "measures_out")?)
                };
                let m = LevelSetMeasure::new(&g.grid)?.measures(world_space);
                out.write(oxvdb_level_set_measures {
                    area: m.area,
                    volume: m.volume,
                    average_mean_curvature: m.average_mean_curvature,
                    total_mean_curvature: m.total_mean_curvature,
                    total_gaussian_curvature: m.total_gaussian_curvature,
                    euler_characteristic: m.euler_characteristic,
                    genus: m.genus,
                });
                Ok(())
            })
        }

        #[doc = concat!(" The area and volume of the `", stringify!($t), "` level set `grid` alone, as")]
        /// `_level_set_measure` computes them (OpenVDB's `levelSetArea` and
        /// `levelSetVolume` in one pass), without its second pass over the leaves for the
        /// curvatures. Fails as `_level_set_measure` does.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`; runs on the
        /// library's thread pool.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _level_set_area_volume>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            world_space: bool,
            area_out: *mut f64,
            volume_out: *mut f64,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, area, volume) = unsafe {
                    (
                        body_ref(grid, "grid")?,
                        Out::new(area_out, "area_out")?,
                        Out::new(volume_out, "volume_out")?,
                    )
                };
                let m = LevelSetMeasure::new(&g.grid)?;
                area.write(m.area(world_space));
                volume.write(m.volume(world_space));
                Ok(())
            })
        }
    }};
}

/// Takes the types of `for_each_value_type!` and stamps the measure for the
/// floating-point ones.
macro_rules! measure_types {
    (f32, $t:ty, $v:ty, $e:ty, $what:literal) => {
        measure_api!(f32, f32);
    };
    (f64, $t:ty, $v:ty, $e:ty, $what:literal) => {
        measure_api!(f64, f64);
    };
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => {};
}

for_each_value_type!(measure_types);

#[cfg(test)]
mod tests {
    use std::mem::MaybeUninit;
    use std::ptr;

    use super::super::error::*;
    use super::super::grid::*;
    use super::super::level_set::*;
    use super::super::types::oxvdb_vec3f;
    use super::*;

    #[test]
    fn status_paths() {
        let mut g: *mut oxvdb_grid_f32 = ptr::null_mut();
        let mut d: *mut oxvdb_grid_f64 = ptr::null_mut();
        let c = oxvdb_vec3f {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        };
        let mut m = MaybeUninit::<oxvdb_level_set_measures>::uninit();
        // SAFETY: valid or NULL pointers throughout; handles from this library.
        unsafe {
            assert_eq!(
                oxvdb_level_set_sphere_f32(10.0, c, 0.5, 3.0, &mut g),
                OXVDB_STATUS_OK
            );
            assert_eq!(
                oxvdb_grid_f32_level_set_measure(g, true, ptr::null_mut()),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(
                oxvdb_grid_f32_level_set_measure(ptr::null(), true, m.as_mut_ptr()),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(
                oxvdb_grid_f32_level_set_measure(g, true, m.as_mut_ptr()),
                OXVDB_STATUS_OK
            );
            let w = m.assume_init();
            let want = LevelSetMeasure::new(&body_ref(g, "g").unwrap().grid)
                .unwrap()
                .measures(true);
            assert_eq!((w.area, w.volume), (want.area, want.volume));
            let (mut area, mut volume) = (0.0, 0.0);
            assert_eq!(
                oxvdb_grid_f32_level_set_area_volume(g, true, &mut area, &mut volume),
                OXVDB_STATUS_OK
            );
            assert_eq!((area, volume), (want.area, want.volume));
            assert_eq!(
                oxvdb_grid_f32_level_set_area_volume(g, true, &mut area, ptr::null_mut()),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!((w.euler_characteristic, w.genus), (2, 0));
            assert!((w.average_mean_curvature - 0.1).abs() < 1e-3);
            // A grid of another class fails and writes nothing.
            assert_eq!(oxvdb_grid_f64_new(3.0, &mut d), OXVDB_STATUS_OK);
            let mut untouched = oxvdb_level_set_measures { genus: 7, ..w };
            assert_eq!(
                oxvdb_grid_f64_level_set_measure(d, false, &mut untouched),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            assert_eq!(untouched.genus, 7);
            assert_eq!(
                oxvdb_grid_f64_level_set_measure(g.cast(), false, &mut untouched),
                OXVDB_STATUS_WRONG_HANDLE_TYPE
            );
            assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
            assert_eq!(
                oxvdb_grid_f32_level_set_measure(g, true, &mut untouched),
                OXVDB_STATUS_FREED_HANDLE
            );
            assert_eq!(oxvdb_grid_f64_free(d), OXVDB_STATUS_OK);
        }
    }
}

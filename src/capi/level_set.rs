//! Level-set tools on grid handles: creation of spheres, boxes and platonic solids,
//! signed flood fill, inactive and level-set pruning, statistics and histograms of
//! active values, and the level-set check (src/tools/level_set.rs, flood_fill.rs,
//! prune.rs, statistics.rs, level_set_check.rs).

use crate::tools::{self, HistogramError, LevelSetError, LevelSetIssue, PruneError};
use crate::tree::Grid;

use super::boundary::{Out, boundary, slice_out};
use super::error::{Error, OXVDB_STATUS_INVALID_ARGUMENT, OXVDB_STATUS_INVALID_ENUM, oxvdb_status};
use super::grid::GridBody;
use super::handle::{body_mut, body_ref, new_handle};
use super::types::{CValue, for_each_value_type, oxvdb_vec3d, oxvdb_vec3f};

impl From<LevelSetError> for Error {
    fn from(e: LevelSetError) -> Error {
        let status = match e {
            LevelSetError::FaceCount(_) => OXVDB_STATUS_INVALID_ENUM,
            _ => OXVDB_STATUS_INVALID_ARGUMENT,
        };
        Error::new(status, e.to_string())
    }
}

impl From<PruneError> for Error {
    fn from(e: PruneError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

impl From<HistogramError> for Error {
    fn from(e: HistogramError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

/// A new grid handle owning `grid`.
fn handle_of<T: CValue>(grid: Grid<T>) -> GridBody<T> {
    GridBody::from_grid(grid)
}

/// Statistics of a grid's active values (OpenVDB's `math::Stats`).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct oxvdb_stats {
    /// Number of active values, each active tile counted by its voxels.
    pub count: u64,
    /// Smallest value (vector grids: length); DBL_MAX when count is 0.
    pub min: f64,
    /// Largest value; -DBL_MAX when count is 0.
    pub max: f64,
    /// Mean.
    pub mean: f64,
    /// Population variance (0 under two values).
    pub variance: f64,
}

/// The result of a level-set check: OK, or the first check that failed (the numbering
/// of OpenVDB's `checkLevelSet`).
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_level_set_issue {
    /// Every check asked for passed.
    OXVDB_LEVEL_SET_OK = 0,
    /// Check 2: the grid class (metadata "class") is not "level set".
    OXVDB_LEVEL_SET_NOT_LEVEL_SET_CLASS = 2,
    /// Check 3: the voxels are not cubes.
    OXVDB_LEVEL_SET_NON_UNIFORM_VOXELS = 3,
    /// Check 4: the background is under 3 voxels.
    OXVDB_LEVEL_SET_NARROW_BACKGROUND = 4,
    /// Check 5: the tree has active tiles.
    OXVDB_LEVEL_SET_ACTIVE_TILES = 5,
    /// Check 6: some values are NaN or infinite.
    OXVDB_LEVEL_SET_NON_FINITE = 6,
    /// Check 7: some active voxels are outside [-background, background].
    OXVDB_LEVEL_SET_OUT_OF_BAND = 7,
    /// Check 8: some inactive values do not have the magnitude of the background.
    OXVDB_LEVEL_SET_INACTIVE_NOT_BACKGROUND = 8,
    /// Check 9: some zero-crossing voxels have |grad|^2 outside [0.5, 1.5].
    OXVDB_LEVEL_SET_EIKONAL = 9,
}

/// The C code and failing-value count of a check result.
fn issue_code(issue: Option<LevelSetIssue>) -> (oxvdb_level_set_issue, u64) {
    use oxvdb_level_set_issue::*;
    match issue {
        None => (OXVDB_LEVEL_SET_OK, 0),
        Some(LevelSetIssue::NotLevelSetClass) => (OXVDB_LEVEL_SET_NOT_LEVEL_SET_CLASS, 0),
        Some(LevelSetIssue::NonUniformVoxels) => (OXVDB_LEVEL_SET_NON_UNIFORM_VOXELS, 0),
        Some(LevelSetIssue::NarrowBackground { .. }) => (OXVDB_LEVEL_SET_NARROW_BACKGROUND, 0),
        Some(LevelSetIssue::ActiveTiles) => (OXVDB_LEVEL_SET_ACTIVE_TILES, 0),
        Some(LevelSetIssue::NonFinite { count }) => (OXVDB_LEVEL_SET_NON_FINITE, count),
        Some(LevelSetIssue::OutOfBand { count }) => (OXVDB_LEVEL_SET_OUT_OF_BAND, count),
        Some(LevelSetIssue::InactiveNotBackground { count }) => {
            (OXVDB_LEVEL_SET_INACTIVE_NOT_BACKGROUND, count)
        }
        Some(LevelSetIssue::Eikonal { count }) => (OXVDB_LEVEL_SET_EIKONAL, count),
    }
}

macro_rules! level_set_api {
    ($s:ident, $t:ty) => { paste::paste! {
        use super::grid::[<oxvdb_grid_ $s>];
        #[doc = concat!(" Makes a `", stringify!($t), "` narrow-band level set of the sphere of `radius` around")]
        /// `center` (world units): active signed distances (world units) where
        /// |distance| < `half_width` voxels, inactive -/+`half_width * voxel_size`
        /// inside/outside (the background), transform a scale of `voxel_size`, class
        /// "level set" (OpenVDB's `createLevelSetSphere`). A radius under 1.5 voxels
        /// gives an empty grid. Fails with OXVDB_STATUS_INVALID_ARGUMENT unless radius
        /// and voxel size are positive, half width above 1 and all finite.
        ///
        /// Ownership: `*grid_out` is a new handle owned by the caller; free it with
        /// `_free`. Threads: may run on any thread; runs on the library's thread pool.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_level_set_sphere_ $s>](
            radius: f32,
            center: oxvdb_vec3f,
            voxel_size: f32,
            half_width: f32,
            grid_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rule 1: pointer arguments are NULL or valid.
                let out = unsafe { Out::new(grid_out, "grid_out")? };
                let c = [center.x, center.y, center.z];
                let grid = tools::level_set_sphere::<$t>(radius, c, voxel_size, half_width)?;
                out.write(new_handle(handle_of(grid)));
                Ok(())
            })
        }

        #[doc = concat!(" Makes a `", stringify!($t), "` narrow-band level set of the axis-aligned box `min..max`")]
        /// (world units), as `_sphere` otherwise (OpenVDB's `createLevelSetBox` with a
        /// linear transform). Fails with OXVDB_STATUS_INVALID_ARGUMENT unless `min < max`
        /// on every axis, voxel size positive, half width above 1, all finite.
        ///
        /// Ownership: `*grid_out` is a new handle owned by the caller; free it with
        /// `_free`. Threads: may run on any thread; runs on the library's thread pool.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_level_set_box_ $s>](
            min: oxvdb_vec3d,
            max: oxvdb_vec3d,
            voxel_size: f64,
            half_width: f64,
            grid_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rule 1: pointer arguments are NULL or valid.
                let out = unsafe { Out::new(grid_out, "grid_out")? };
                let grid = tools::level_set_box::<$t>(
                    [min.x, min.y, min.z],
                    [max.x, max.y, max.z],
                    voxel_size,
                    half_width,
                )?;
                out.write(new_handle(handle_of(grid)));
                Ok(())
            })
        }

        #[doc = concat!(" Makes a `", stringify!($t), "` narrow-band level set of the platonic solid with `faces`")]
        /// faces (4 tetrahedron, 6 cube, 8 octahedron, 12 dodecahedron, 20 icosahedron):
        /// OpenVDB's unit solid scaled by `scale` and centred at `center` (world units),
        /// as `_sphere` otherwise (OpenVDB's `createLevelSetPlatonic`). Other face counts
        /// fail with OXVDB_STATUS_INVALID_ENUM; a bad scale, voxel size or half width
        /// with OXVDB_STATUS_INVALID_ARGUMENT.
        ///
        /// Ownership: `*grid_out` is a new handle owned by the caller; free it with
        /// `_free`. Threads: may run on any thread; runs on the library's thread pool.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_level_set_platonic_ $s>](
            faces: u32,
            scale: f32,
            center: oxvdb_vec3f,
            voxel_size: f32,
            half_width: f32,
            grid_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rule 1: pointer arguments are NULL or valid.
                let out = unsafe { Out::new(grid_out, "grid_out")? };
                let c = [center.x, center.y, center.z];
                let grid =
                    tools::level_set_platonic::<$t>(faces, scale, c, voxel_size, half_width)?;
                out.write(new_handle(handle_of(grid)));
                Ok(())
            })
        }

        /// Propagates the signs of the active values into every inactive voxel and tile:
        /// -|background| inside, +|background| outside; the background becomes
        /// |background| (OpenVDB's `tools::signedFloodFill`). For closed narrow bands.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _signed_flood_fill>](
            grid: *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                tools::signed_flood_fill(g.tree_mut());
                Ok(())
            })
        }

        /// As `_signed_flood_fill`, writing -|inside| inside and +|outside| outside; the
        /// background becomes +|outside| (OpenVDB's `signedFloodFillWithValues`).
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _signed_flood_fill_with_values>](
            grid: *mut [<oxvdb_grid_ $s>],
            outside: $t,
            inside: $t,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                tools::signed_flood_fill_with_values(g.tree_mut(), outside, inside);
                Ok(())
            })
        }

        /// Replaces every node whose values are all inactive by an inactive tile of
        /// -background if its first value is negative, +background otherwise, and drops
        /// background root tiles (OpenVDB's `tools::pruneLevelSet`). Fails with
        /// OXVDB_STATUS_INVALID_ARGUMENT if the background is negative. Frees nodes.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _prune_level_set>](
            grid: *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                if g.grid.tree.background() < 0.0 {
                    return Err(PruneError::NegativeOutside.into());
                }
                tools::prune_level_set(g.tree_mut())?;
                Ok(())
            })
        }

        /// Runs the first `checks` (1 to 9; more counts as 9) of OpenVDB's nine level-set
        /// checks in order (`tools::checkLevelSet`): 1 floating point, 2 class "level
        /// set", 3 uniform voxels, 4 background at least 3 voxels, 5 no active tiles,
        /// 6 finite values, 7 active values within +-background, 8 inactive values of
        /// magnitude background, 9 |grad|^2 in [0.5, 1.5] at zero crossings. Writes the
        /// first failure (OXVDB_LEVEL_SET_OK if none) and, for checks 6 to 9, how many
        /// values failed it (else 0).
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _check_level_set>](
            grid: *const [<oxvdb_grid_ $s>],
            checks: u32,
            issue_out: *mut oxvdb_level_set_issue,
            count_out: *mut u64,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, issue, count) = unsafe {
                    (body_ref(grid, "grid")?, Out::new(issue_out, "issue_out")?, Out::new(count_out, "count_out")?)
                };
                let (code, n) = issue_code(tools::check_level_set(&g.grid, checks as usize));
                issue.write(code);
                count.write(n);
                Ok(())
            })
        }
    }};
}

/// Takes the types of `for_each_value_type!` and stamps the level-set family for the
/// floating-point ones.
macro_rules! level_set_types {
    (f32, $t:ty, $v:ty, $e:ty, $what:literal) => {
        level_set_api!(f32, f32);
    };
    (f64, $t:ty, $v:ty, $e:ty, $what:literal) => {
        level_set_api!(f64, f64);
    };
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => {};
}

for_each_value_type!(level_set_types);

macro_rules! prune_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => {
        paste::paste! {
            /// Replaces every node whose values are all inactive by an inactive background
            /// tile and drops background root tiles (OpenVDB's `tools::pruneInactive`).
            /// Frees nodes.
            ///
            /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _prune_inactive>](
                grid: *mut super::grid::[<oxvdb_grid_ $s>],
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let mut g = unsafe { body_mut(grid, "grid")? };
                    tools::prune_inactive(g.tree_mut());
                    Ok(())
                })
            }

            /// Replaces every node whose values are all inactive by an inactive tile of
            /// `value` (OpenVDB's `tools::pruneInactiveWithValue`; mask grids ignore
            /// `value`). Frees nodes.
            ///
            /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _prune_inactive_with_value>](
                grid: *mut super::grid::[<oxvdb_grid_ $s>],
                value: $v,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let mut g = unsafe { body_mut(grid, "grid")? };
                    tools::prune_inactive_with_value(g.tree_mut(), <$t>::from_c(value));
                    Ok(())
                })
            }
        }
    };
}

for_each_value_type!(prune_api);

macro_rules! stats_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => { paste::paste! {
        /// Count, min, max, mean and variance of the active values (vector grids: of
        /// their lengths; active tiles count once per voxel) (OpenVDB's
        /// `tools::statistics` over `beginValueOn()`). The same result at any thread
        /// count.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _statistics>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            stats_out: *mut oxvdb_stats,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(stats_out, "stats_out")?) };
                let s = tools::statistics(&g.grid.tree);
                out.write(oxvdb_stats {
                    count: s.count,
                    min: s.min,
                    max: s.max,
                    mean: s.mean,
                    variance: s.variance(),
                });
                Ok(())
            })
        }

        /// Counts the active values (as `_statistics`) into `bins` equal bins over
        /// `[min, max]`: `counts_out[floor(bins * (v - min) / (max - min))]`, values
        /// outside left out (OpenVDB's `tools::histogram`). Fails with
        /// OXVDB_STATUS_INVALID_ARGUMENT unless `min < max` (finite) and `bins > 0`.
        ///
        /// Ownership: borrows `counts_out[0..bins]` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _histogram>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            min: f64,
            max: f64,
            bins: usize,
            counts_out: *mut u64,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, slice_out(counts_out, bins, "counts_out")?) };
                let h = tools::histogram(&g.grid.tree, min, max, bins)?;
                for (o, &n) in out.iter_mut().zip(&h.bins) {
                    o.write(n);
                }
                Ok(())
            })
        }
    }};
}

/// The statistics family for every type but mask grids (which hold no values).
macro_rules! stats_types {
    (mask, $t:ty, $v:ty, $e:ty, $what:literal) => {};
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => {
        stats_api!($s, $t, $v, $e, $what);
    };
}

for_each_value_type!(stats_types);

#[cfg(test)]
mod tests {
    use std::ptr;

    use super::super::error::*;
    use super::super::grid::*;
    use super::*;

    #[test]
    fn status_paths() {
        let mut g: *mut oxvdb_grid_f32 = ptr::null_mut();
        let c = oxvdb_vec3f {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        };
        // SAFETY: valid or NULL pointers throughout; handles from this library.
        unsafe {
            assert_eq!(
                oxvdb_level_set_sphere_f32(5.0, c, 1.0, 3.0, ptr::null_mut()),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(
                oxvdb_level_set_sphere_f32(-5.0, c, 1.0, 3.0, &mut g),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            assert!(g.is_null(), "no output on failure");
            assert_eq!(
                oxvdb_level_set_platonic_f32(5, 1.0, c, 0.1, 3.0, &mut g),
                OXVDB_STATUS_INVALID_ENUM
            );
            assert_eq!(
                oxvdb_level_set_sphere_f32(5.0, c, 0.5, 3.0, &mut g),
                OXVDB_STATUS_OK
            );
            let (mut issue, mut n) = (oxvdb_level_set_issue::OXVDB_LEVEL_SET_EIKONAL, 7);
            assert_eq!(
                oxvdb_grid_f32_check_level_set(g, 9, &mut issue, &mut n),
                OXVDB_STATUS_OK
            );
            assert_eq!((issue, n), (oxvdb_level_set_issue::OXVDB_LEVEL_SET_OK, 0));
            // A double grid is not a float grid.
            let mut d: *mut oxvdb_grid_f64 = ptr::null_mut();
            assert_eq!(oxvdb_grid_f64_new(1.0, &mut d), OXVDB_STATUS_OK);
            assert_eq!(
                oxvdb_grid_f32_signed_flood_fill(d.cast()),
                OXVDB_STATUS_WRONG_HANDLE_TYPE
            );
            assert_eq!(
                oxvdb_grid_f32_signed_flood_fill(ptr::null_mut()),
                OXVDB_STATUS_NULL_POINTER
            );
            let mut counts = [0u64; 4];
            assert_eq!(
                oxvdb_grid_f32_histogram(g, 1.0, 1.0, 4, counts.as_mut_ptr()),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            assert_eq!(
                oxvdb_grid_f32_histogram(g, -1.5, 1.5, 4, counts.as_mut_ptr()),
                OXVDB_STATUS_OK
            );
            let mut s = std::mem::MaybeUninit::<oxvdb_stats>::uninit();
            assert_eq!(
                oxvdb_grid_f32_statistics(g, s.as_mut_ptr()),
                OXVDB_STATUS_OK
            );
            assert_eq!(counts.iter().sum::<u64>(), s.assume_init().count);
            assert_eq!(oxvdb_grid_f64_set_background(d, -1.0), OXVDB_STATUS_OK);
            assert_eq!(
                oxvdb_grid_f64_prune_level_set(d),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            assert_eq!(oxvdb_grid_f32_prune_inactive(g), OXVDB_STATUS_OK);
            assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
            assert_eq!(oxvdb_grid_f32_prune_inactive(g), OXVDB_STATUS_FREED_HANDLE);
            assert_eq!(oxvdb_grid_f64_free(d), OXVDB_STATUS_OK);
        }
    }

    #[test]
    fn pruning_invalidates_accessor_caches() {
        use super::super::accessor::*;
        use super::super::handle::body_mut;
        use super::super::types::oxvdb_coord;
        use crate::tree::Leaf;
        let mut g: *mut oxvdb_grid_f32 = ptr::null_mut();
        let c = oxvdb_vec3f {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        };
        // SAFETY: valid pointers; handles from this library, used on this thread only.
        unsafe {
            assert_eq!(
                oxvdb_level_set_sphere_f32(8.0, c, 1.0, 3.0, &mut g),
                OXVDB_STATUS_OK
            );
            let mut acc = ptr::null_mut();
            assert_eq!(oxvdb_accessor_f32_new(g, &mut acc), OXVDB_STATUS_OK);
            let p = oxvdb_coord { x: 8, y: 0, z: 0 };
            let mut v = 1.0;
            assert_eq!(oxvdb_accessor_f32_get(acc, p, &mut v), OXVDB_STATUS_OK);
            assert_eq!(v, 0.0);
            // Deactivate the band (frees nothing), then prune: every leaf is freed while
            // the accessor caches the leaf of p.
            {
                let mut body = body_mut(g, "grid").unwrap();
                for leaf in body.tree_mut().leaves_mut() {
                    leaf.value_mask_words_mut().fill(0);
                }
            }
            assert_eq!(oxvdb_grid_f32_prune_level_set(g), OXVDB_STATUS_OK);
            let mut n = 1;
            assert_eq!(oxvdb_grid_f32_leaf_count(g, &mut n), OXVDB_STATUS_OK);
            assert_eq!(n, 0);
            let mut want = 0.0;
            assert_eq!(oxvdb_grid_f32_get(g, p, &mut want), OXVDB_STATUS_OK);
            assert_eq!(oxvdb_accessor_f32_get(acc, p, &mut v), OXVDB_STATUS_OK);
            // The lower node around the origin is empty now: one tile, signed by its
            // first value (inside).
            assert_eq!((v, want), (-3.0, -3.0));
            oxvdb_accessor_f32_free(acc);
            oxvdb_grid_f32_free(g);
        }
    }
}

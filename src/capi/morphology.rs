//! Topological morphology on grid handles: `oxvdb_grid_<T>_dilate` and `_erode` for every
//! value type (OpenVDB's `tools::dilateActiveValues` / `tools::erodeActiveValues`).

use crate::tools::{NearestNeighbors, TilePolicy, dilate_active_values, erode_active_values};

use super::boundary::boundary;
use super::error::enum_arg;
use super::error::{Error, oxvdb_status};
use super::handle::body_mut;
use super::types::for_each_value_type;

/// Which neighbours a voxel reaches in one morphology step (OpenVDB's
/// `NearestNeighbors`, same values). Passed as `uint32_t`; other values fail with
/// OXVDB_STATUS_INVALID_ENUM.
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_neighbors {
    /// The 6 face neighbours (`NN_FACE`).
    OXVDB_NEIGHBORS_FACE = 6,
    /// The 18 face and edge neighbours (`NN_FACE_EDGE`).
    OXVDB_NEIGHBORS_FACE_EDGE = 18,
    /// The 26 face, edge and vertex neighbours (`NN_FACE_EDGE_VERTEX`).
    OXVDB_NEIGHBORS_FACE_EDGE_VERTEX = 26,
}

/// What morphology does with active tiles (OpenVDB's `TilePolicy`, same values). Passed
/// as `uint32_t`; other values fail with OXVDB_STATUS_INVALID_ENUM.
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_tile_policy {
    /// Active tiles are left alone (`IGNORE_TILES`): dilation spreads voxels only,
    /// erosion counts tiles as active neighbours without eroding them.
    OXVDB_TILE_POLICY_IGNORE = 0,
    /// Active tiles are voxelized first and stay voxelized (`EXPAND_TILES`).
    OXVDB_TILE_POLICY_EXPAND = 1,
    /// Active tiles take part as voxels but stay tiles where whole; the result is
    /// pruned (`PRESERVE_TILES`, OpenVDB's default).
    OXVDB_TILE_POLICY_PRESERVE = 2,
}

pub(super) fn neighbors(raw: u32) -> Result<NearestNeighbors, Error> {
    use oxvdb_neighbors::*;
    enum_arg(
        raw,
        &[
            (OXVDB_NEIGHBORS_FACE as u32, NearestNeighbors::Face),
            (OXVDB_NEIGHBORS_FACE_EDGE as u32, NearestNeighbors::FaceEdge),
            (
                OXVDB_NEIGHBORS_FACE_EDGE_VERTEX as u32,
                NearestNeighbors::FaceEdgeVertex,
            ),
        ],
        "neighbors",
        "an oxvdb_neighbors (6, 18 or 26)",
    )
}

fn tile_policy(raw: u32) -> Result<TilePolicy, Error> {
    use oxvdb_tile_policy::*;
    enum_arg(
        raw,
        &[
            (OXVDB_TILE_POLICY_IGNORE as u32, TilePolicy::IgnoreTiles),
            (OXVDB_TILE_POLICY_EXPAND as u32, TilePolicy::ExpandTiles),
            (OXVDB_TILE_POLICY_PRESERVE as u32, TilePolicy::PreserveTiles),
        ],
        "tile policy",
        "an oxvdb_tile_policy (0, 1 or 2)",
    )
}

macro_rules! morphology_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => { paste::paste! {
        /// Dilates the active voxels (and, by `tile_policy`, tiles) of `grid` by
        /// `iterations` steps: each step activates every voxel within one `neighbors`
        /// neighbour (an `oxvdb_neighbors`: 6, 18 or 26) of an active one. Values do not
        /// change: new active voxels keep their inactive value (a new leaf takes the
        /// value of the tile or background it replaces). `iterations` <= 0 changes nothing
        /// (as in OpenVDB, which takes an `int`).
        /// Results equal OpenVDB's `tools::dilateActiveValues`, at any thread count.
        /// With OXVDB_TILE_POLICY_PRESERVE the grid is pruned afterwards (frees nodes).
        /// Bad enums fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
        /// library's worker threads.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _dilate>](
            grid: *mut super::grid::[<oxvdb_grid_ $s>],
            iterations: i32,
            neighbors: u32,
            tile_policy: u32,
        ) -> oxvdb_status {
            boundary(|| {
                let (nn, policy) = (self::neighbors(neighbors)?, self::tile_policy(tile_policy)?);
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                if iterations > 0 {
                    dilate_active_values(g.tree_mut(), iterations as u32, nn, policy);
                }
                Ok(())
            })
        }

        /// Erodes the active voxels of `grid` by `iterations` steps: each step keeps a
        /// voxel active only if all its `neighbors` neighbours (an `oxvdb_neighbors`: 6,
        /// 18 or 26) are active. Values do not change. By `tile_policy`: active tiles
        /// count as active neighbours and stay (IGNORE), are voxelized first (EXPAND), or
        /// are eroded only where the erosion reaches them, nodes left inactive becoming
        /// background tiles (PRESERVE, frees nodes). `iterations` <= 0 changes nothing. Results
        /// equal OpenVDB's `tools::erodeActiveValues`, at any thread count. Bad enums
        /// fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
        /// library's worker threads.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _erode>](
            grid: *mut super::grid::[<oxvdb_grid_ $s>],
            iterations: i32,
            neighbors: u32,
            tile_policy: u32,
        ) -> oxvdb_status {
            boundary(|| {
                let (nn, policy) = (self::neighbors(neighbors)?, self::tile_policy(tile_policy)?);
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                if iterations > 0 {
                    erode_active_values(g.tree_mut(), iterations as u32, nn, policy);
                }
                Ok(())
            })
        }
    }};
}

for_each_value_type!(morphology_api);

#[cfg(test)]
mod tests {
    use super::super::error::*;
    use super::super::grid::*;
    use super::*;
    use crate::capi::types::oxvdb_coord;

    #[test]
    fn status_paths() {
        let mut g: *mut oxvdb_grid_f32 = std::ptr::null_mut();
        // SAFETY: valid out-pointers and handles from this library throughout.
        unsafe {
            assert_eq!(oxvdb_grid_f32_new(2.0, &mut g), OXVDB_STATUS_OK);
            assert_eq!(
                oxvdb_grid_f32_set(g, oxvdb_coord { x: 1, y: 2, z: 3 }, 1.0),
                OXVDB_STATUS_OK
            );
            assert_eq!(
                oxvdb_grid_f32_dilate(std::ptr::null_mut(), 1, 6, 2),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(oxvdb_grid_f32_dilate(g, 1, 7, 2), OXVDB_STATUS_INVALID_ENUM);
            assert_eq!(oxvdb_grid_f32_erode(g, 1, 26, 3), OXVDB_STATUS_INVALID_ENUM);
            // A grid of another type behind the pointer.
            let wrong = g.cast::<oxvdb_grid_f64>();
            assert_eq!(
                oxvdb_grid_f64_dilate(wrong, 1, 6, 0),
                OXVDB_STATUS_WRONG_HANDLE_TYPE
            );
            let mut n = 0u64;
            assert_eq!(
                oxvdb_grid_f32_active_voxel_count(g, &mut n),
                OXVDB_STATUS_OK
            );
            assert_eq!(n, 1, "refused calls change nothing");
            assert_eq!(oxvdb_grid_f32_dilate(g, 2, 6, 2), OXVDB_STATUS_OK);
            assert_eq!(
                oxvdb_grid_f32_active_voxel_count(g, &mut n),
                OXVDB_STATUS_OK
            );
            assert_eq!(n, 25, "two face steps from one voxel: an octahedron of 25");
            assert_eq!(oxvdb_grid_f32_erode(g, 2, 6, 0), OXVDB_STATUS_OK);
            assert_eq!(
                oxvdb_grid_f32_active_voxel_count(g, &mut n),
                OXVDB_STATUS_OK
            );
            assert_eq!(n, 1);
            assert_eq!(oxvdb_grid_f32_dilate(g, -3, 26, 0), OXVDB_STATUS_OK);
            assert_eq!(
                oxvdb_grid_f32_active_voxel_count(g, &mut n),
                OXVDB_STATUS_OK
            );
            assert_eq!(n, 1, "negative iterations change nothing");
            assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
            assert_eq!(oxvdb_grid_f32_erode(g, 1, 6, 0), OXVDB_STATUS_FREED_HANDLE);
        }
    }
}

//! Grid handles (`oxvdb_grid_f32` ... `oxvdb_grid_mask`): lifecycle, queries, transform,
//! name, voxel access, topology operations and batched access.

use std::ffi::c_char;

use crate::math::Transform;
use crate::tree::{Grid, RootNode, Tree543, Upper, ValueWrite};

use super::accessor::Cached;
use super::boundary::{Out, boundary, copy_str, input, slice, slice_out, utf8};
use super::error::{Error, oxvdb_status};
use super::handle::{body_mut, body_ref, free, new_handle};
use super::types::{
    CValue, for_each_value_type, oxvdb_bbox, oxvdb_coord, oxvdb_mat34, oxvdb_vec3d, oxvdb_vec3f,
};

/// What a grid handle owns: the engine grid (tree, transform, name, metadata) and the counters that keep
/// accessors, iterators and cursors from using freed or changed nodes.
pub(crate) struct GridBody<T: CValue> {
    /// The engine grid.
    pub(crate) grid: Grid<T>,
    /// Bumped by every change to the tree: iterators and cursors made under another
    /// epoch refuse to go on (`OXVDB_STATUS_STALE`); an accessor whose cache was filled
    /// under another epoch empties it first.
    pub(crate) epoch: u64,
}

impl<T: CValue> GridBody<T> {
    fn new(background: T) -> Self {
        Self::from_grid(Grid::new(background))
    }

    /// The body of a handle to `grid` (e.g. one just read from a file).
    pub(crate) fn from_grid(grid: Grid<T>) -> Self {
        GridBody { grid, epoch: 0 }
    }

    /// The tree, for any change: iterators, cursors and other accessors' caches are
    /// invalidated.
    #[inline(always)]
    pub(crate) fn tree_mut(&mut self) -> &mut Tree543<T> {
        self.epoch += 1;
        &mut self.grid.tree
    }

    /// The whole grid, for any change (as [`GridBody::tree_mut`]).
    #[inline(always)]
    pub(crate) fn grid_mut(&mut self) -> &mut Grid<T> {
        self.epoch += 1;
        &mut self.grid
    }

    /// The root, for accessor writes (which only add nodes).
    #[inline(always)]
    pub(crate) fn root_mut(&mut self) -> &mut RootNode<Upper<T>> {
        self.tree_mut().root_mut()
    }
}

impl<T: CValue> Clone for GridBody<T> {
    fn clone(&self) -> Self {
        Self::from_grid(self.grid.clone())
    }
}

/// The tree level an argument names, checked against the tree (0 = voxel or leaf,
/// 3 = root).
fn node_level(level: u32) -> Result<usize, Error> {
    let max = Tree543::<f32>::DEPTH - 1;
    if level > max {
        return Err(Error::new(
            super::error::OXVDB_STATUS_BAD_LEVEL,
            format!("level {level} exceeds the root level {max}"),
        ));
    }
    Ok(level as usize)
}

macro_rules! grid_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => { paste::paste! {
        #[doc = concat!(" A grid of ", $what, ".")]
        ///
        /// A sparse [5,4,3] tree with an index-to-world transform, a name and metadata.
        ///
        /// Opaque: made by `_new` or `_clone`, freed by `_free`.
        pub struct [<oxvdb_grid_ $s>] {
            _opaque: [u8; 0],
        }

        impl super::handle::Kind for [<oxvdb_grid_ $s>] {
            type Body = GridBody<$t>;
            const TAG: u32 = super::handle::tag(super::handle::GRID, <$t as CValue>::INDEX);
        }

        /// Makes an empty grid: every voxel reads `background`, inactive; identity
        /// transform, empty name, no metadata. (Mask grids ignore `background`.)
        ///
        /// Ownership: `*grid_out` is a new handle owned by the caller; free it with
        /// `_free`. Threads: may run on any thread.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _new>](
            background: $v,
            grid_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rule 1: pointer arguments are NULL or valid.
                let out = unsafe { Out::new(grid_out, "grid_out")? };
                out.write(new_handle(GridBody::<$t>::new(<$t>::from_c(background))));
                Ok(())
            })
        }

        /// Makes a deep copy of `grid` (tree, transform, name, metadata).
        ///
        /// Ownership: `*clone_out` is a new handle owned by the caller; free it with
        /// `_free`. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _clone>](
            grid: *const [<oxvdb_grid_ $s>],
            clone_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(clone_out, "clone_out")?) };
                out.write(new_handle(g.clone()));
                Ok(())
            })
        }

        /// Frees `grid` and everything it owns. NULL is a no-op. Accessors, iterators
        /// and cursors of the grid stay allocated: calls on them then fail with
        /// OXVDB_STATUS_FREED_HANDLE until they are freed with their own `_free`.
        ///
        /// Ownership: takes `grid`; the pointer is dead afterwards (a second `_free`
        /// fails with OXVDB_STATUS_FREED_HANDLE). Threads: nothing else may use the grid
        /// meanwhile or afterwards.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _free>](grid: *mut [<oxvdb_grid_ $s>]) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2; nothing else uses the grid (documented).
                unsafe { free(grid, "grid") }
            })
        }

        /// Number of active voxels, each active tile counted by its extent.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _active_voxel_count>](
            grid: *const [<oxvdb_grid_ $s>],
            count_out: *mut u64,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(count_out, "count_out")?) };
                out.write(g.grid.tree.active_voxel_count());
                Ok(())
            })
        }

        /// Number of leaf nodes (8x8x8 voxel blocks).
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _leaf_count>](
            grid: *const [<oxvdb_grid_ $s>],
            count_out: *mut u64,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(count_out, "count_out")?) };
                out.write(g.grid.tree.leaf_count());
                Ok(())
            })
        }

        /// Number of nodes at `level`: 0 leaves, 1 lower internal nodes (16^3 leaves
        /// each), 2 upper internal nodes (32^3 lower nodes each), 3 the root (always 1).
        /// Other levels fail with OXVDB_STATUS_BAD_LEVEL.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _node_count>](
            grid: *const [<oxvdb_grid_ $s>],
            level: u32,
            count_out: *mut u64,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(count_out, "count_out")?) };
                let level = node_level(level)?;
                out.write(g.grid.tree.node_counts().get(level).copied().unwrap_or(1));
                Ok(())
            })
        }

        /// The smallest box holding every active voxel and active tile.
        /// `*found_out` tells whether anything is active; `*bbox_out` is written only then.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _active_bbox>](
            grid: *const [<oxvdb_grid_ $s>],
            bbox_out: *mut oxvdb_bbox,
            found_out: *mut bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out, found) = unsafe {
                    (body_ref(grid, "grid")?, Out::new(bbox_out, "bbox_out")?, Out::new(found_out, "found_out")?)
                };
                let bbox = g.grid.tree.active_bbox();
                found.write(bbox.is_some());
                if let Some(b) = bbox {
                    out.write(b.into());
                }
                Ok(())
            })
        }

        /// Bytes of memory the tree uses (nodes, tiles and the root table).
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _mem_usage>](
            grid: *const [<oxvdb_grid_ $s>],
            bytes_out: *mut u64,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(bytes_out, "bytes_out")?) };
                out.write(g.grid.tree.mem_usage() as u64);
                Ok(())
            })
        }

        /// The background: the value of every voxel not stored in a node or tile.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _background>](
            grid: *const [<oxvdb_grid_ $s>],
            background_out: *mut $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(background_out, "background_out")?) };
                out.write(g.grid.tree.background().to_c(false));
                Ok(())
            })
        }

        /// Changes the background; inactive values equal to the old background (or its
        /// negative) become the new one (or its negative), as in OpenVDB. Frees no
        /// nodes: accessors keep their caches.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _set_background>](
            grid: *mut [<oxvdb_grid_ $s>],
            background: $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                g.tree_mut().set_background(<$t>::from_c(background));
                Ok(())
            })
        }

        /// The world-space size of a voxel along each index axis.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _voxel_size>](
            grid: *const [<oxvdb_grid_ $s>],
            voxel_size_out: *mut oxvdb_vec3d,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(voxel_size_out, "voxel_size_out")?) };
                out.write(g.grid.transform.voxel_size().into());
                Ok(())
            })
        }

        /// The world position of the index-space origin.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _translation>](
            grid: *const [<oxvdb_grid_ $s>],
            translation_out: *mut oxvdb_vec3d,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(translation_out, "translation_out")?) };
                out.write(g.grid.transform.translation().into());
                Ok(())
            })
        }

        /// The index-to-world map as a 3x4 matrix.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _affine>](
            grid: *const [<oxvdb_grid_ $s>],
            affine_out: *mut oxvdb_mat34,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(affine_out, "affine_out")?) };
                out.write(g.grid.transform.affine().into());
                Ok(())
            })
        }

        /// Replaces the transform by a general affine map. A map that is not invertible
        /// or not finite fails with OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
        ///
        /// Ownership: borrows `grid` and `affine` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _set_affine>](
            grid: *mut [<oxvdb_grid_ $s>],
            affine: *const oxvdb_mat34,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut g, a) = unsafe { (body_mut(grid, "grid")?, input(affine, "affine")?) };
                g.grid.transform = Transform::from_affine((*a).into())?;
                Ok(())
            })
        }

        /// Replaces the transform by a per-axis voxel size followed by a translation of
        /// the index-space origin. A zero or non-finite size fails with
        /// OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _set_scale_translation>](
            grid: *mut [<oxvdb_grid_ $s>],
            voxel_size: oxvdb_vec3d,
            translation: oxvdb_vec3d,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                g.grid.transform = Transform::from_scale_translation(voxel_size.into(), translation.into())?;
                Ok(())
            })
        }

        /// Maps a (fractional) index-space point to world space.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _index_to_world>](
            grid: *const [<oxvdb_grid_ $s>],
            index: oxvdb_vec3d,
            world_out: *mut oxvdb_vec3d,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(world_out, "world_out")?) };
                out.write(g.grid.transform.index_to_world(index.into()).into());
                Ok(())
            })
        }

        /// Maps a world-space point to fractional index space (voxel centres are at
        /// integer coordinates).
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _world_to_index>](
            grid: *const [<oxvdb_grid_ $s>],
            world: oxvdb_vec3d,
            index_out: *mut oxvdb_vec3d,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(index_out, "index_out")?) };
                out.write(g.grid.transform.world_to_index(world.into()).into());
                Ok(())
            })
        }

        /// Copies the grid's name (UTF-8, "" by default) into `buf` (see "Strings out"
        /// in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
        /// NULL `buf` asks for the length only).
        ///
        /// Ownership: borrows everything for the call; `buf` stays the caller's.
        /// Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _name>](
            grid: *const [<oxvdb_grid_ $s>],
            buf: *mut c_char,
            capacity: usize,
            len_out: *mut usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let g = unsafe { body_ref(grid, "grid")? };
                // SAFETY: header rule 1: `buf` holds `capacity` bytes, `len_out` is valid.
                unsafe { copy_str(&g.grid.name, buf, capacity, len_out) }
            })
        }

        /// Renames the grid; `name` must be UTF-8 (else OXVDB_STATUS_INVALID_ARGUMENT).
        ///
        /// Ownership: copies `name`; the caller keeps it. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _set_name>](
            grid: *mut [<oxvdb_grid_ $s>],
            name: *const c_char,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut g, name) = unsafe { (body_mut(grid, "grid")?, utf8(name, "name")?) };
                g.grid.name = name.to_owned();
                Ok(())
            })
        }

        /// The value at `xyz` (the background where nothing is stored; mask grids: the
        /// active state).
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _get>](
            grid: *const [<oxvdb_grid_ $s>],
            xyz: oxvdb_coord,
            value_out: *mut $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(value_out, "value_out")?) };
                let (v, on) = g.grid.tree.probe_value(xyz.into());
                out.write(v.to_c(on));
                Ok(())
            })
        }

        /// Value and active state at `xyz`.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _probe>](
            grid: *const [<oxvdb_grid_ $s>],
            xyz: oxvdb_coord,
            value_out: *mut $v,
            active_out: *mut bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out, active) = unsafe {
                    (body_ref(grid, "grid")?, Out::new(value_out, "value_out")?, Out::new(active_out, "active_out")?)
                };
                let (v, on) = g.grid.tree.probe_value(xyz.into());
                out.write(v.to_c(on));
                active.write(on);
                Ok(())
            })
        }

        /// Whether the voxel at `xyz` is active.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _is_on>](
            grid: *const [<oxvdb_grid_ $s>],
            xyz: oxvdb_coord,
            active_out: *mut bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(active_out, "active_out")?) };
                out.write(g.grid.tree.is_value_on(xyz.into()));
                Ok(())
            })
        }

        /// Sets the value at `xyz` and marks the voxel active (mask grids: only
        /// activates). A tile is split into nodes only where the write changes it.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _set>](
            grid: *mut [<oxvdb_grid_ $s>],
            xyz: oxvdb_coord,
            value: $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                g.tree_mut().set_value(xyz.into(), <$t>::from_c(value));
                Ok(())
            })
        }

        /// Sets the value at `xyz`, keeping its active state (mask grids: no effect).
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _set_only>](
            grid: *mut [<oxvdb_grid_ $s>],
            xyz: oxvdb_coord,
            value: $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                g.tree_mut().set_value_only(xyz.into(), <$t>::from_c(value));
                Ok(())
            })
        }

        /// Marks the voxel at `xyz` inactive, keeping its value.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _set_off>](
            grid: *mut [<oxvdb_grid_ $s>],
            xyz: oxvdb_coord,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                g.tree_mut().set_value_off(xyz.into());
                Ok(())
            })
        }

        /// Sets the active state of the voxel at `xyz`, keeping its value.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _set_active>](
            grid: *mut [<oxvdb_grid_ $s>],
            xyz: oxvdb_coord,
            active: bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                g.tree_mut().set_active_state(xyz.into(), active);
                Ok(())
            })
        }

        /// Sets every voxel of `bbox` to `value` and `active`, as tiles where the box
        /// covers whole nodes (OpenVDB's `fill`). Fails with OXVDB_STATUS_BAD_BBOX for
        /// min > max and OXVDB_STATUS_BBOX_TOO_LARGE past 2^24 root regions (4096^3
        /// voxels each), leaving the grid unchanged. May free nodes.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _fill>](
            grid: *mut [<oxvdb_grid_ $s>],
            bbox: oxvdb_bbox,
            value: $v,
            active: bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                g.tree_mut().fill(&bbox.into(), <$t>::from_c(value), active)?;
                Ok(())
            })
        }

        /// Writes a tile at `level` covering `xyz` (0 = one voxel, 1 = 8^3, 2 = 128^3,
        /// 3 = a 4096^3 root tile), replacing whatever was there; other levels fail with
        /// OXVDB_STATUS_BAD_LEVEL. May free nodes.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _add_tile>](
            grid: *mut [<oxvdb_grid_ $s>],
            level: u32,
            xyz: oxvdb_coord,
            value: $v,
            active: bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                node_level(level)?;
                g.tree_mut().add_tile(level, xyz.into(), <$t>::from_c(value), active)?;
                Ok(())
            })
        }

        /// Removes every node and tile; the background stays. Frees nodes.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _clear>](grid: *mut [<oxvdb_grid_ $s>]) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                g.tree_mut().clear();
                Ok(())
            })
        }

        /// Replaces nodes whose values are constant within `tolerance` (with one active
        /// state) by tiles of their median value, and drops inactive background root
        /// tiles (OpenVDB's `prune`). Frees nodes.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _prune>](
            grid: *mut [<oxvdb_grid_ $s>],
            tolerance: $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                g.tree_mut().prune(<$t>::from_c(tolerance));
                Ok(())
            })
        }

        /// Replaces every active tile by leaves of active voxels with the tile's value.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _voxelize_active_tiles>](
            grid: *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                g.tree_mut().voxelize_active_tiles();
                Ok(())
            })
        }

        /// Reads the values at `n` coordinates into `values_out[0..n]` (mask grids: the
        /// states), each from the root down as `_get` (OpenVDB's `tree.getValue`): for
        /// scattered points a cache only costs; for coherent ones use an accessor's
        /// `_get_batch`. `n == 0` allows NULL arrays; the arrays must not overlap.
        ///
        /// Ownership: borrows the arrays for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _get_batch>](
            grid: *const [<oxvdb_grid_ $s>],
            coords: *const oxvdb_coord,
            n: usize,
            values_out: *mut $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, coords, out) = unsafe {
                    (body_ref(grid, "grid")?, slice(coords, n, "coords")?, slice_out(values_out, n, "values_out")?)
                };
                for (c, o) in coords.iter().zip(out) {
                    let (v, on) = g.grid.tree.probe_value((*c).into());
                    o.write(v.to_c(on));
                }
                Ok(())
            })
        }

        /// Sets the values at `n` coordinates (`values[i]` at `coords[i]`, in order) and
        /// marks them active, with one accessor cache for the whole batch. `n == 0`
        /// allows NULL arrays.
        ///
        /// Ownership: borrows the arrays for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _set_batch>](
            grid: *mut [<oxvdb_grid_ $s>],
            coords: *const oxvdb_coord,
            values: *const $v,
            n: usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut g, coords, values) = unsafe {
                    (body_mut(grid, "grid")?, slice(coords, n, "coords")?, slice(values, n, "values")?)
                };
                Cached::<$t>::default().set_batch(&mut g, coords, values);
                Ok(())
            })
        }
    }};
}

for_each_value_type!(grid_api);

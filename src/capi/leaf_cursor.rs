//! Leaf cursors (`oxvdb_leaf_cursor_f32` ...): zero-copy views of every leaf, in the
//! tree's order, for sequential and stencil loops in C. This is also the API's leaf
//! iterator: `_next` walks the leaves, `_at` reads any of them.

use std::ptr::NonNull;

use crate::tree::{Leaf3, Node};

use super::boundary::{Out, boundary};
use super::error::{Error, OXVDB_STATUS_OUT_OF_RANGE, OXVDB_STATUS_STALE, oxvdb_status};
use super::grid::GridBody;
use super::handle::{Link, body_mut, body_ref, free, new_handle};
use super::types::{CValue, for_each_value_type, oxvdb_coord, oxvdb_vec3f};

/// What a leaf cursor owns: the leaves of its grid as they were when it was made.
pub(crate) struct LeafCursorBody<T: CValue> {
    grid: Link<GridBody<T>>,
    epoch: u64,
    leaves: Vec<NonNull<Leaf3<T>>>,
    next: usize,
}

impl<T: CValue> LeafCursorBody<T> {
    fn new(grid: Link<GridBody<T>>, g: &GridBody<T>) -> Self {
        LeafCursorBody {
            grid,
            epoch: g.epoch,
            leaves: g.grid.tree.leaves().map(NonNull::from).collect(),
            next: 0,
        }
    }

    /// Leaf `i`, once the grid is known alive and unchanged since the cursor was made.
    ///
    /// # Safety
    /// The header's rules: the grid is not freed or written during the call.
    unsafe fn leaf(&self, i: usize) -> Result<Option<&Leaf3<T>>, Error> {
        // SAFETY: forwarded from the caller.
        let g = unsafe { self.grid.body()? };
        if g.epoch != self.epoch {
            return Err(Error::new(
                OXVDB_STATUS_STALE,
                "the grid changed after this leaf cursor was made",
            ));
        }
        // SAFETY: the tree is unchanged since the leaves were collected (same epoch), so
        // each pointer still points at a live leaf of it, read shared only.
        Ok(self.leaves.get(i).map(|p| unsafe { p.as_ref() }))
    }
}

macro_rules! leaf_cursor_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => { paste::paste! {
        #[doc = concat!(" A view of one leaf of an `oxvdb_grid_", stringify!($s), "`: 8x8x8 voxels at")]
        /// `origin`, voxel (x, y, z) of the leaf at offset `64*(x-origin.x) +
        /// 8*(y-origin.y) + (z-origin.z)` (OpenVDB's order). `values` holds 512 values;
        /// for bool grids it holds 8 words of value bits (bit `i % 64` of word `i / 64`),
        /// for mask grids it equals `value_mask`. `value_mask` holds 8 words of active
        /// bits in the same layout.
        ///
        /// Ownership: the pointers point into the grid; do not free them. Valid: until
        /// the grid is next changed or freed.
        #[repr(C)]
        pub struct [<oxvdb_leaf_ $s>] {
            /// The leaf's smallest voxel.
            pub origin: oxvdb_coord,
            /// The values (512 elements, or 8 bit words for bool and mask).
            pub values: *const $e,
            /// The active states: 8 words, 512 bits.
            pub value_mask: *const u64,
        }

        impl From<&Leaf3<$t>> for [<oxvdb_leaf_ $s>] {
            fn from(leaf: &Leaf3<$t>) -> Self {
                [<oxvdb_leaf_ $s>] {
                    origin: leaf.origin().into(),
                    values: <$t as CValue>::leaf_values(leaf),
                    value_mask: leaf.value_mask().words().as_ptr(),
                }
            }
        }

        #[doc = concat!(" A cursor over the leaves of an `oxvdb_grid_", stringify!($s), "`, in the tree's order.")]
        ///
        /// Opaque: made by `_new`, freed by `_free`. It and the views it gives stay valid
        /// until the grid is changed or freed; after that its calls fail with
        /// OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
        pub struct [<oxvdb_leaf_cursor_ $s>] {
            _opaque: [u8; 0],
        }

        impl super::handle::Kind for [<oxvdb_leaf_cursor_ $s>] {
            type Body = LeafCursorBody<$t>;
            const TAG: u32 = super::handle::tag(super::handle::LEAF_CURSOR, <$t as CValue>::INDEX);
        }

        /// Makes a cursor over the leaves `grid` has now (8 bytes of memory per leaf).
        ///
        /// Ownership: `*cursor_out` is a new handle owned by the caller; free it with
        /// `oxvdb_leaf_cursor_*_free`. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_leaf_cursor_ $s _new>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            cursor_out: *mut *mut [<oxvdb_leaf_cursor_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(cursor_out, "cursor_out")?) };
                out.write(new_handle(LeafCursorBody::new(Link::new(grid), g)));
                Ok(())
            })
        }

        /// Frees the cursor (not its grid). NULL is a no-op.
        ///
        /// Ownership: takes `cursor`; the pointer is dead afterwards. Threads: nothing
        /// else may use the cursor meanwhile.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_leaf_cursor_ $s _free>](
            cursor: *mut [<oxvdb_leaf_cursor_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2; nothing else uses the cursor.
                unsafe { free(cursor, "cursor") }
            })
        }

        /// Number of leaves the cursor covers.
        ///
        /// Ownership: borrows `cursor` for the call. Threads: reads the cursor and its
        /// grid: may run concurrently with other reads.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_leaf_cursor_ $s _count>](
            cursor: *const [<oxvdb_leaf_cursor_ $s>],
            count_out: *mut usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (c, out) = unsafe { (body_ref(cursor, "cursor")?, Out::new(count_out, "count_out")?) };
                // SAFETY: header rule 2: the grid is only read meanwhile.
                unsafe { c.leaf(0)? };
                out.write(c.leaves.len());
                Ok(())
            })
        }

        /// The next leaf: `*found_out` is false once every leaf was given (then
        /// `*leaf_out` is left as it is).
        ///
        /// Ownership: the view points into the grid; do not free it. Valid: until the
        /// grid is next changed or freed. Threads: the cursor's thread; reads the grid.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_leaf_cursor_ $s _next>](
            cursor: *mut [<oxvdb_leaf_cursor_ $s>],
            leaf_out: *mut [<oxvdb_leaf_ $s>],
            found_out: *mut bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut c, out, found) = unsafe {
                    (body_mut(cursor, "cursor")?, Out::new(leaf_out, "leaf_out")?, Out::new(found_out, "found_out")?)
                };
                // SAFETY: header rule 2: the grid is only read meanwhile.
                let leaf = unsafe { c.leaf(c.next)? };
                found.write(leaf.is_some());
                if let Some(leaf) = leaf {
                    out.write(leaf.into());
                    c.next += 1;
                }
                Ok(())
            })
        }

        /// Leaf number `index` (0 .. count-1, in the tree's order); a larger index
        /// fails with OXVDB_STATUS_OUT_OF_RANGE. Does not move the cursor, so threads
        /// may share one cursor and split the leaves between them.
        ///
        /// Ownership: the view points into the grid; do not free it. Valid: until the
        /// grid is next changed or freed. Threads: reads the cursor and its grid: may run
        /// concurrently with other reads.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_leaf_cursor_ $s _at>](
            cursor: *const [<oxvdb_leaf_cursor_ $s>],
            index: usize,
            leaf_out: *mut [<oxvdb_leaf_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (c, out) = unsafe { (body_ref(cursor, "cursor")?, Out::new(leaf_out, "leaf_out")?) };
                // SAFETY: header rule 2: the grid is only read meanwhile.
                let leaf = unsafe { c.leaf(index)? }.ok_or_else(|| Error::new(
                    OXVDB_STATUS_OUT_OF_RANGE,
                    format!("leaf index {index} is past the last leaf ({} leaves)", c.leaves.len()),
                ))?;
                out.write(leaf.into());
                Ok(())
            })
        }
    }};
}

for_each_value_type!(leaf_cursor_api);

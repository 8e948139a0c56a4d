//! Value iterators (`oxvdb_value_iter_f32` ...): voxels and tiles selected by state, one
//! at a time or in chunks into caller arrays (the export of active voxels).

use std::mem::MaybeUninit;

use crate::tree::{BoxedBlocks, Leaf3, ValueFilter, ValueItem, ValueIter};

use super::boundary::{Out, boundary, slice_out};
use super::error::enum_arg;
use super::error::{Error, OXVDB_STATUS_OK, OXVDB_STATUS_STALE, oxvdb_status};
use super::grid::GridBody;
use super::handle::{Kind, Link, body_mut, body_ref, free, live_body_mut, new_handle};
use super::types::{CValue, for_each_value_type, oxvdb_coord, oxvdb_vec3f};

/// Which values an iterator visits. Passed as `uint32_t`; other values fail with
/// OXVDB_STATUS_INVALID_ENUM.
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_value_filter {
    /// Active voxels and active tiles.
    OXVDB_VALUE_FILTER_ON = 0,
    /// Inactive voxels and inactive tiles (not the background around them).
    OXVDB_VALUE_FILTER_OFF = 1,
    /// Every voxel and tile.
    OXVDB_VALUE_FILTER_ALL = 2,
}

fn value_filter(raw: u32) -> Result<ValueFilter, Error> {
    use oxvdb_value_filter::*;
    enum_arg(
        raw,
        &[
            (OXVDB_VALUE_FILTER_ON as u32, ValueFilter::On),
            (OXVDB_VALUE_FILTER_OFF as u32, ValueFilter::Off),
            (OXVDB_VALUE_FILTER_ALL as u32, ValueFilter::All),
        ],
        "filter",
        "an oxvdb_value_filter (0, 1 or 2)",
    )
}

/// The engine iterator a C value iterator holds: over the standard tree, its node walk
/// boxed so that the type can be named.
type Iter<T> = ValueIter<'static, Leaf3<T>, BoxedBlocks<'static, Leaf3<T>>>;

/// What a value iterator owns: the engine iterator over its grid's tree.
pub(crate) struct ValueIterBody<T: CValue> {
    grid: Link<GridBody<T>>,
    epoch: u64,
    /// Borrows the grid's tree: advanced only after checking that the grid is alive and
    /// unchanged since (same epoch), dropped without being advanced otherwise. Every
    /// call checks both first, so a change between calls fails with STALE wherever the
    /// iterator stands.
    iter: Iter<T>,
}

/// The caller arrays `_next_chunk` writes into, all of one length; the optional ones
/// are `None` when the caller passed NULL.
pub(crate) struct ChunkOut<'a, T: CValue> {
    coords: &'a mut [MaybeUninit<oxvdb_coord>],
    values: &'a mut [MaybeUninit<T::C>],
    dims: Option<&'a mut [MaybeUninit<u32>]>,
    levels: Option<&'a mut [MaybeUninit<u32>]>,
    active: Option<&'a mut [MaybeUninit<bool>]>,
}

impl<T: CValue> ChunkOut<'_, T> {
    /// Writes `item` at position `n`.
    #[inline(always)]
    fn put(&mut self, n: usize, i: &ValueItem<T>) {
        self.coords[n].write(i.coord.into());
        self.values[n].write(i.value.to_c(i.active));
        if let Some(d) = self.dims.as_deref_mut() {
            d[n].write(i.dim);
        }
        if let Some(l) = self.levels.as_deref_mut() {
            l[n].write(i.level);
        }
        if let Some(a) = self.active.as_deref_mut() {
            a[n].write(i.active);
        }
    }
}

impl<T: CValue> ValueIterBody<T> {
    /// An iterator over `g`, the body of the grid `grid` links to.
    ///
    /// # Safety
    /// `g` is the body of the handle `grid` points to.
    unsafe fn new(grid: Link<GridBody<T>>, g: &GridBody<T>, filter: ValueFilter) -> Self {
        // SAFETY: the tree lives in the grid's boxed body until the grid is freed, and
        // the iterator is advanced only while the grid is alive and unchanged (`check`
        // reads the link's tag and the epoch first), so the borrow never dangles when
        // used. Dropping the iterator reads nothing through it.
        let tree = unsafe { &*std::ptr::from_ref(&g.grid.tree) };
        ValueIterBody {
            grid,
            epoch: g.epoch,
            iter: tree.iter_values_dyn(filter),
        }
    }

    /// Fails unless the grid is alive and unchanged since the iterator was made.
    ///
    /// # Safety
    /// The header's rules: the grid is not freed or written during the call.
    #[inline(always)]
    unsafe fn check(&self) -> Result<(), Error> {
        // SAFETY: forwarded from the caller.
        let g = unsafe { self.grid.body()? };
        if g.epoch != self.epoch {
            return Err(Error::new(
                OXVDB_STATUS_STALE,
                "the grid changed after this iterator was made",
            ));
        }
        Ok(())
    }

    /// The next item, walking on to the next block when the current leaf is done.
    ///
    /// # Safety
    /// As for [`ValueIterBody::check`].
    unsafe fn next_item(&mut self) -> Result<Option<ValueItem<T>>, Error> {
        // SAFETY: forwarded from the caller.
        unsafe { self.check()? };
        Ok(self.iter.next())
    }

    /// The next voxel of the current leaf, if the grid is alive and unchanged: `_next`'s
    /// fast path, in which nothing can fail or panic. `None` (the leaf is done, or a
    /// check fails) leaves everything as it was, for [`ValueIterBody::next_item`].
    ///
    /// # Safety
    /// As for [`ValueIterBody::check`].
    #[inline(always)]
    unsafe fn next_in_leaf(&mut self) -> Option<ValueItem<T>> {
        // SAFETY: forwarded from the caller.
        let g = unsafe { self.grid.live_body()? };
        if g.epoch != self.epoch {
            return None;
        }
        self.iter.next_in_leaf()
    }

    /// Fills `out` from the engine iterator; returns how many items were written.
    ///
    /// # Safety
    /// As for [`ValueIterBody::check`].
    unsafe fn fill(&mut self, out: &mut ChunkOut<'_, T>) -> Result<usize, Error> {
        // SAFETY: forwarded from the caller.
        unsafe { self.check()? };
        let mut n = 0;
        self.iter.take_each(out.coords.len(), |i| {
            out.put(n, &i);
            n += 1;
        });
        Ok(n)
    }
}

/// An optional output array: `None` for NULL.
///
/// # Safety
/// As for [`slice_out`].
unsafe fn optional_out<'a, T>(
    ptr: *mut T,
    n: usize,
    name: &str,
) -> Result<Option<&'a mut [MaybeUninit<T>]>, Error> {
    if ptr.is_null() {
        return Ok(None);
    }
    // SAFETY: forwarded from the caller.
    unsafe { slice_out(ptr, n, name).map(Some) }
}

/// The body of `_next_chunk` and `_next_chunk_full`.
///
/// # Safety
/// The header's rules 1 and 2: valid (or NULL) pointers, arrays of `capacity`
/// elements, the grid only read meanwhile.
#[allow(clippy::too_many_arguments)]
unsafe fn next_chunk<K: Kind<Body = ValueIterBody<T>>, T: CValue>(
    iter: *mut K,
    capacity: usize,
    coords_out: *mut oxvdb_coord,
    values_out: *mut T::C,
    dims_out: *mut u32,
    levels_out: *mut u32,
    active_out: *mut bool,
    count_out: *mut usize,
) -> Result<(), Error> {
    // SAFETY: forwarded from the caller: valid pointers, handles checked; a non-NULL
    // optional array is valid for `capacity` elements.
    let (mut it, mut out, count) = unsafe {
        (
            body_mut(iter, "iter")?,
            ChunkOut::<T> {
                coords: slice_out(coords_out, capacity, "coords_out")?,
                values: slice_out(values_out, capacity, "values_out")?,
                dims: optional_out(dims_out, capacity, "dims_out")?,
                levels: optional_out(levels_out, capacity, "levels_out")?,
                active: optional_out(active_out, capacity, "active_out")?,
            },
            Out::new(count_out, "count_out")?,
        )
    };
    // SAFETY: forwarded from the caller: the grid is only read meanwhile.
    let n = unsafe { it.fill(&mut out)? };
    count.write(n);
    Ok(())
}

macro_rules! value_iter_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => { paste::paste! {
        /// One value met by an iterator: a voxel (`dim` 1, `level` 0) or a tile covering
        /// the `dim`^3 voxels from `coord` (`level` 1, 2 or 3 for a root tile).
        #[repr(C)]
        #[derive(Clone, Copy)]
        pub struct [<oxvdb_value_item_ $s>] {
            /// The voxel, or the tile's smallest voxel.
            pub coord: oxvdb_coord,
            /// The value (mask grids: the active state).
            pub value: $v,
            /// Side length of the cube the value covers (1 for a voxel).
            pub dim: u32,
            /// 0 for a voxel, else the level of the node holding the tile.
            pub level: u32,
            /// The active state.
            pub active: bool,
        }

        #[doc = concat!(" An iterator over the values of an `oxvdb_grid_", stringify!($s), "` (voxels and tiles),")]
        /// in the tree's order: root entries by coordinate, each subtree in storage order.
        ///
        /// Opaque: made by `_new`, freed by `_free`. Once the grid is changed or freed,
        /// its calls fail with OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
        pub struct [<oxvdb_value_iter_ $s>] {
            _opaque: [u8; 0],
        }

        impl super::handle::Kind for [<oxvdb_value_iter_ $s>] {
            type Body = ValueIterBody<$t>;
            const TAG: u32 = super::handle::tag(super::handle::VALUE_ITER, <$t as CValue>::INDEX);
        }

        /// Makes an iterator over the values of `grid` that `filter` (an
        /// `oxvdb_value_filter`) selects; OXVDB_VALUE_FILTER_ON gives the active voxels
        /// and tiles.
        ///
        /// Ownership: `*iter_out` is a new handle owned by the caller; free it with
        /// `oxvdb_value_iter_*_free`. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_value_iter_ $s _new>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            filter: u32,
            iter_out: *mut *mut [<oxvdb_value_iter_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(iter_out, "iter_out")?) };
                let filter = value_filter(filter)?;
                // SAFETY: `g` is the body of `grid`.
                out.write(new_handle(unsafe { ValueIterBody::new(Link::new(grid), g, filter) }));
                Ok(())
            })
        }

        /// Frees the iterator (not its grid). NULL is a no-op.
        ///
        /// Ownership: takes `iter`; the pointer is dead afterwards. Threads: the
        /// iterator's thread.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_value_iter_ $s _free>](
            iter: *mut [<oxvdb_value_iter_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2; nothing else uses the iterator.
                unsafe { free(iter, "iter") }
            })
        }

        /// The next value: `*found_out` is false at the end (then `*item_out` is left as
        /// it is).
        ///
        /// Ownership: borrows `iter` for the call. Threads: the iterator's thread; reads
        /// the grid.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_value_iter_ $s _next>](
            iter: *mut [<oxvdb_value_iter_ $s>],
            item_out: *mut [<oxvdb_value_item_ $s>],
            found_out: *mut bool,
        ) -> oxvdb_status {
            // The fast path: a live iterator of a live, unchanged grid inside a leaf with
            // voxels left. Anything else takes the full path, which checks it all again.
            if !item_out.is_null() && !found_out.is_null() {
                // SAFETY: header rules 1 and 2: valid pointers, the grid only read.
                if let Some(it) = unsafe { live_body_mut(iter) } {
                    // SAFETY: as above.
                    if let Some(i) = unsafe { it.next_in_leaf() } {
                        // SAFETY: non-NULL and valid for writes (header rule 1).
                        unsafe {
                            item_out.write([<value_item_ $s>](i));
                            found_out.write(true);
                        }
                        return OXVDB_STATUS_OK;
                    }
                }
            }
            // SAFETY: forwarded.
            unsafe { [<value_iter_ $s _next_full>](iter, item_out, found_out) }
        }

        /// `_next` with every check and error: the next block, the end, bad arguments.
        ///
        /// # Safety
        /// As for `_next`.
        #[cold]
        #[inline(never)]
        unsafe fn [<value_iter_ $s _next_full>](
            iter: *mut [<oxvdb_value_iter_ $s>],
            item_out: *mut [<oxvdb_value_item_ $s>],
            found_out: *mut bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut it, out, found) = unsafe {
                    (body_mut(iter, "iter")?, Out::new(item_out, "item_out")?, Out::new(found_out, "found_out")?)
                };
                // SAFETY: header rule 2: the grid is only read meanwhile.
                let item = unsafe { it.next_item()? };
                found.write(item.is_some());
                if let Some(i) = item {
                    out.write([<value_item_ $s>](i));
                }
                Ok(())
            })
        }

        /// The C item of an engine item.
        #[inline(always)]
        fn [<value_item_ $s>](i: ValueItem<$t>) -> [<oxvdb_value_item_ $s>] {
            [<oxvdb_value_item_ $s>] {
                coord: i.coord.into(),
                value: i.value.to_c(i.active),
                dim: i.dim,
                level: i.level,
                active: i.active,
            }
        }

        /// Exports up to `capacity` next values into caller arrays: coordinates into
        /// `coords_out`, values into `values_out` and, unless `dims_out` is NULL, extents
        /// into `dims_out` (1 for voxels; tiles have larger ones: call
        /// `_voxelize_active_tiles` first to get voxels only). `*count_out` tells how many
        /// were written; fewer than `capacity` means the end was reached.
        /// `_next_chunk_full` also gives levels and active states.
        ///
        /// Ownership: borrows the arrays for the call. Threads: the iterator's thread;
        /// reads the grid.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_value_iter_ $s _next_chunk>](
            iter: *mut [<oxvdb_value_iter_ $s>],
            capacity: usize,
            coords_out: *mut oxvdb_coord,
            values_out: *mut $v,
            dims_out: *mut u32,
            count_out: *mut usize,
        ) -> oxvdb_status {
            boundary(|| {
                let (levels, active) = (std::ptr::null_mut(), std::ptr::null_mut());
                // SAFETY: header rules 1 and 2, forwarded.
                unsafe {
                    next_chunk::<[<oxvdb_value_iter_ $s>], $t>(
                        iter, capacity, coords_out, values_out, dims_out, levels, active, count_out,
                    )
                }
            })
        }

        /// `_next_chunk` with every field of `oxvdb_value_item_*`: as there, plus, unless
        /// NULL, node levels into `levels_out` (0 for voxels, as `item.level`) and active
        /// states into `active_out`. Mixing `_next`, `_next_chunk` and
        /// `_next_chunk_full` on one iterator continues where the last call stopped.
        ///
        /// Ownership: borrows the arrays for the call. Threads: the iterator's thread;
        /// reads the grid.
        #[unsafe(no_mangle)]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn [<oxvdb_value_iter_ $s _next_chunk_full>](
            iter: *mut [<oxvdb_value_iter_ $s>],
            capacity: usize,
            coords_out: *mut oxvdb_coord,
            values_out: *mut $v,
            dims_out: *mut u32,
            levels_out: *mut u32,
            active_out: *mut bool,
            count_out: *mut usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2, forwarded.
                unsafe {
                    next_chunk::<[<oxvdb_value_iter_ $s>], $t>(
                        iter, capacity, coords_out, values_out, dims_out, levels_out, active_out,
                        count_out,
                    )
                }
            })
        }
    }};
}

for_each_value_type!(value_iter_api);

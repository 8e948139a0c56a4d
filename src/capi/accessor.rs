//! Accessor handles (`oxvdb_accessor_f32` ...): a node cache kept across calls.
//!
//! The engine's accessors borrow their tree; a C accessor cannot, so it holds the engine's
//! cache ([`TreeCache`]) plus a link to its grid handle, and proves per call what the
//! borrow proves in Rust:
//!
//! - The grid is alive: the link's slot is never freed and its state (generation
//!   included, so a slot reused by a new grid never passes) is checked before the grid
//!   body (whose address the link keeps) is touched.
//! - Nothing else changed the tree since the cache was filled: every change bumps the
//!   grid's epoch; the accessor remembers the epoch after its own last call and empties
//!   the cache ([`CacheChain::clear`]) when the grid moved on. A change through the grid
//!   or another accessor may have freed cached nodes, and even one that frees nothing
//!   re-borrows them exclusively, which ends the cached pointers' validity under Rust's
//!   aliasing rules (found under Miri). The accessor's own writes keep its cache:
//!   children are boxed, so adding nodes leaves cached nodes where they are.
//! - A write goes only through nodes recorded for writing: the cache remembers whether
//!   a root walk for reading filled it, and a write after such a walk empties it first.
//! - Exclusivity: reads only read (many threads, one accessor each); writes need that
//!   nothing else uses the grid meanwhile (the header's thread rules).
//!
//! Every call ends by showing the cached leaf, the epoch and the grid's slot in the
//! accessor's public prefix ([`oxvdb_accessor_prefix`]), from which the header's inline
//! functions serve a voxel of that leaf under the same checks, done in C: the slots'
//! states, the epochs, and for a write a leaf found for writing (its pointers then come
//! from the exclusive borrow of that call, made without references so that they keep its
//! permissions). An inline write bumps the grid's epoch and takes the new one as the
//! accessor's, as the exported write does.

use std::ffi::c_void;
use std::mem::MaybeUninit;

use crate::tree::{CacheChain, Leaf3, Lower, Node, RootNode, TreeCache, Upper};

use super::boundary::{Out, boundary, slice, slice_out};
use super::error::{Error, OXVDB_STATUS_OK, oxvdb_status};
use super::grid::GridBody;
use super::handle::{Link, MutGuard, body_mut, free, live_body_mut, new_handle};
use super::types::{CValue, for_each_value_type, oxvdb_coord, oxvdb_vec3f};

/// The layout version of [`oxvdb_accessor_prefix`] and of the handle slot the header's
/// inline functions read: the header's OXVDB_ACCESSOR_PREFIX_VERSION (a test checks that
/// they agree). It is part of every accessor's slot state (`Kind::LAYOUT`), set when the
/// accessor is made, so an inline function compiled against a header of another version
/// never matches a slot and always calls the library.
pub(crate) const PREFIX_VERSION: u16 = 2;

/// The public prefix of an accessor, layout version 2 (OXVDB_ACCESSOR_PREFIX_VERSION):
/// what the header's inline functions (`oxvdb_accessor_*_get_inline` ...) read, and write
/// for a voxel of a leaf cached for writing. The library brings it up to date at the end
/// of every accessor call. Not for direct use: call the inline functions.
#[repr(C)]
pub struct oxvdb_accessor_prefix {
    /// The cached leaf's origin; (1, 1, 1), which no leaf has, while none is cached.
    pub leaf_origin: oxvdb_coord,
    /// Nonzero if the cached leaf may be written in place (the cache holds only nodes
    /// found for writing).
    pub writable: u32,
    /// The cached leaf's 512 values in x-major order (bool grids: 8 words of bits, voxel i
    /// in bit i % 64 of word i / 64; mask grids: the value mask).
    pub values: *mut c_void,
    /// The cached leaf's value mask: 8 words, voxel i in bit i % 64 of word i / 64.
    pub value_mask: *mut u64,
    /// The grid epoch the cache belongs to.
    pub epoch: u64,
    /// The grid's epoch, bumped by every change of its tree.
    pub grid_epoch: *mut u64,
    /// The state word of the grid handle's slot, readable as long as the process lives.
    pub grid_state: *const u64,
    /// `*grid_state` while the grid is live and not poisoned.
    pub grid_live: u64,
    /// The cached lower internal node (16^3 slots of 8^3 voxels, 128^3 in all): its
    /// origin; (1, 1, 1), which no node has, while none is cached.
    pub node_origin: oxvdb_coord,
    /// Its child mask: 64 words, slot `s` in bit `s % 64` of word `s / 64`, where
    /// `s = ((x & 127) >> 3) << 8 | ((y & 127) >> 3) << 4 | ((z & 127) >> 3)`; a slot
    /// without a child is a tile.
    pub node_child_mask: *const u64,
    /// Its tiles' active states, in the same layout (mask grids: the tiles' values).
    pub node_value_mask: *const u64,
    /// Its 4096 tile values in slot order (bool grids: one `bool` each; mask grids: none,
    /// the value mask is the value).
    pub node_tiles: *const c_void,
    /// The region of the accessor's last `_get` when neither the leaf nor the node holds
    /// it: a tile of an upper node or the root, or background, one value and state
    /// throughout. Its origin; (1, 1, 1), which no region has, while none is shown.
    pub tile_origin: oxvdb_coord,
    /// `~(side - 1)` for the region's side (128 or 4096 voxels): `xyz` is in the region
    /// if `(xyz.x & tile_mask) == tile_origin.x` and the same for y and z.
    pub tile_mask: i32,
    /// What `_get` answers for every voxel of the region.
    pub tile_value: oxvdb_tile_value,
}

/// One value of any type, as `_get` answers it: the region value of
/// [`oxvdb_accessor_prefix`].
#[repr(C)]
#[derive(Clone, Copy)]
pub union oxvdb_tile_value {
    pub as_f32: f32,
    pub as_f64: f64,
    pub as_i32: i32,
    pub as_i64: i64,
    /// bool and mask grids.
    pub as_bool: bool,
    pub as_vec3f: oxvdb_vec3f,
}

/// The origin no leaf or tile region has: the prefix of an accessor without a cached leaf
/// or region.
const NO_LEAF: oxvdb_coord = oxvdb_coord { x: 1, y: 1, z: 1 };

/// The engine's accessor cache for a standard tree, and whether it may serve writes.
pub(crate) struct Cached<T: CValue> {
    cache: TreeCache<Upper<T>>,
    /// True while every recorded node was recorded for writing.
    writable: bool,
}

impl<T: CValue> Default for Cached<T> {
    fn default() -> Self {
        Cached {
            cache: TreeCache::<Upper<T>>::default(),
            writable: true,
        }
    }
}

impl<T: CValue> Cached<T> {
    /// Forgets every cached node.
    fn forget(&mut self) {
        self.cache.clear();
        self.writable = true;
    }

    /// Value and state at `xyz`.
    #[inline(always)]
    pub(crate) fn probe(
        &mut self,
        root: &RootNode<Upper<T>>,
        xyz: crate::math::Coord,
    ) -> (T, bool) {
        match self.probe_cache(xyz) {
            Some(hit) => hit,
            None => self.probe_from_root(root, xyz),
        }
    }

    /// Value and state at `xyz` from the deepest cached node holding it, if any. Nothing
    /// in it can fail or panic: `_get`'s fast path.
    #[inline(always)]
    pub(crate) fn probe_cache(&mut self, xyz: crate::math::Coord) -> Option<(T, bool)> {
        // A hit below the root records deeper nodes from shared borrows too, so any read
        // leaves the cache read-only for the next write (found under Miri).
        self.writable = false;
        // SAFETY: every cached node belongs to the tree of this accessor's grid and is
        // alive and unaliased by any later exclusive borrow: `sync` emptied the cache
        // after any change made by others, and this cache's own writes only add boxed
        // nodes. The grid is only read meanwhile (header rule 2).
        unsafe { self.cache.probe(xyz) }
    }

    /// Value and state at `xyz` by a walk from the root, which refills the cache: for a
    /// caller that already found no cached node holding `xyz`.
    #[inline(always)]
    pub(crate) fn probe_from_root(
        &mut self,
        root: &RootNode<Upper<T>>,
        xyz: crate::math::Coord,
    ) -> (T, bool) {
        self.writable = false;
        root.probe_cached(xyz, &mut self.cache)
    }

    /// Applies `f` to the value and state at `xyz` of `grid`'s tree (one epoch bump).
    #[inline(always)]
    pub(crate) fn modify(
        &mut self,
        grid: &mut GridBody<T>,
        xyz: crate::math::Coord,
        f: impl FnOnce(&mut T, &mut bool),
    ) {
        let root = self.begin_write(grid);
        self.write(root, xyz, f);
    }

    /// Applies each `f` at its `xyz`, in order, as one change of the grid (one epoch
    /// bump).
    #[inline(always)]
    fn modify_all<F: FnOnce(&mut T, &mut bool)>(
        &mut self,
        grid: &mut GridBody<T>,
        ops: impl IntoIterator<Item = (crate::math::Coord, F)>,
    ) {
        let root = self.begin_write(grid);
        for (xyz, f) in ops {
            self.write(root, xyz, f);
        }
    }

    /// The root of `grid` for writes through this cache (which then holds only nodes
    /// recorded for writing); bumps the grid's epoch.
    #[inline(always)]
    fn begin_write<'g>(&mut self, grid: &'g mut GridBody<T>) -> &'g mut RootNode<Upper<T>> {
        if !self.writable {
            self.forget();
        }
        grid.root_mut()
    }

    /// Applies `f` at `xyz` through the cache, else by a walk from `root`, which
    /// [`Cached::begin_write`] gave.
    #[inline(always)]
    fn write(
        &mut self,
        root: &mut RootNode<Upper<T>>,
        xyz: crate::math::Coord,
        f: impl FnOnce(&mut T, &mut bool),
    ) {
        // SAFETY: as in `probe`, and every cached node was recorded for writing
        // (`begin_write`); `root` is borrowed exclusively, so nothing else uses the tree.
        if let Err(f) = unsafe { self.cache.modify(xyz, f) } {
            root.modify_cached(xyz, f, &mut self.cache);
        }
    }

    /// The leaf containing `xyz`, if there is one.
    pub(crate) fn probe_leaf<'a>(
        &mut self,
        root: &'a RootNode<Upper<T>>,
        xyz: crate::math::Coord,
    ) -> Option<&'a Leaf3<T>> {
        self.writable = false;
        // SAFETY: as in `probe`.
        match unsafe { self.cache.probe_leaf(xyz) } {
            // SAFETY: the leaf is alive (as above) and belongs to the tree `root` borrows
            // shared for 'a.
            Some(found) => found.map(|p| unsafe { p.as_ref() }),
            None => root.probe_leaf_cached(xyz, &mut self.cache),
        }
    }

    /// `out[i]` = the C value at `coords[i]`.
    pub(crate) fn get_batch(
        &mut self,
        root: &RootNode<Upper<T>>,
        coords: &[oxvdb_coord],
        out: &mut [MaybeUninit<T::C>],
    ) {
        for (c, o) in coords.iter().zip(out) {
            let (v, on) = self.probe(root, (*c).into());
            o.write(v.to_c(on));
        }
    }

    /// `out[k]` = the C value at `center + offsets[k]` (wrapping at the i32 limits, as
    /// the engine's stencils and OpenVDB's `Coord::offsetBy` do).
    pub(crate) fn get_stencil(
        &mut self,
        root: &RootNode<Upper<T>>,
        center: crate::math::Coord,
        offsets: &[oxvdb_coord],
        out: &mut [MaybeUninit<T::C>],
    ) {
        for (o, out) in offsets.iter().zip(out) {
            let (v, on) = self.probe(root, center + crate::math::Coord::from(*o));
            out.write(v.to_c(on));
        }
    }

    /// Marks the voxels at `coords` inactive, in order, keeping their values.
    pub(crate) fn set_off_batch(&mut self, grid: &mut GridBody<T>, coords: &[oxvdb_coord]) {
        let off = |_: &mut T, on: &mut bool| *on = false;
        self.modify_all(grid, coords.iter().map(|c| ((*c).into(), off)));
    }

    /// Sets `values[i]` at `coords[i]`, active, in order.
    pub(crate) fn set_batch(
        &mut self,
        grid: &mut GridBody<T>,
        coords: &[oxvdb_coord],
        values: &[T::C],
    ) {
        let ops = coords.iter().zip(values).map(|(c, v)| {
            let value = T::from_c(*v);
            ((*c).into(), move |x: &mut T, on: &mut bool| {
                (*x, *on) = (value, true)
            })
        });
        self.modify_all(grid, ops);
    }
}

/// What `_get`'s fast path found: the live grid it synchronised the cache to, and the
/// value and state at the point if a cached node holds it.
type FastProbe<'g, T> = (&'g GridBody<T>, Option<(T, bool)>);

/// What an accessor handle owns: the public prefix, its cache and the link to its grid.
#[repr(C)]
pub(crate) struct AccessorBody<T: CValue> {
    /// First, so that the body's address is the prefix's (the inline functions find it
    /// through the handle's slot).
    prefix: oxvdb_accessor_prefix,
    grid: Link<GridBody<T>>,
    cached: Cached<T>,
}

impl<T: CValue> AccessorBody<T> {
    /// An accessor of `g`, the body of the live grid `grid` links to, with an empty cache.
    fn new(grid: Link<GridBody<T>>, g: &GridBody<T>) -> Self {
        let (grid_state, grid_live) = grid.slot_state();
        AccessorBody {
            prefix: oxvdb_accessor_prefix {
                leaf_origin: NO_LEAF,
                writable: 0,
                values: std::ptr::null_mut(),
                value_mask: std::ptr::null_mut(),
                epoch: g.epoch,
                // SAFETY: a field projection of the live grid body (no reference made, so
                // the pointer keeps the body's permissions for the inline writes).
                grid_epoch: unsafe { &raw mut (*grid.body_ptr()).epoch },
                grid_state,
                grid_live,
                node_origin: NO_LEAF,
                node_child_mask: std::ptr::null(),
                node_value_mask: std::ptr::null(),
                node_tiles: std::ptr::null(),
                tile_origin: NO_LEAF,
                tile_mask: !7,
                tile_value: oxvdb_tile_value { as_f64: 0.0 },
            },
            grid,
            cached: Cached::default(),
        }
    }

    /// Empties the cache if the grid's tree changed since it was filled (`epoch` is the
    /// grid's).
    #[inline(always)]
    fn sync(&mut self, epoch: u64) {
        if self.prefix.epoch != epoch {
            self.cached.forget();
            self.prefix.epoch = epoch;
        }
    }

    /// Shows the cached leaf to the inline functions; `exclusive`: the call holds the
    /// grid exclusively, so a leaf found for writing may be written in place until the
    /// next call. Nothing in it can fail or panic.
    #[inline(always)]
    fn publish(&mut self, exclusive: bool) {
        let p = &mut self.prefix;
        match self.cached.cache.below().below().cached() {
            Some((origin, leaf)) => {
                // SAFETY: the cached leaf is alive (as in `Cached::probe_cache`).
                let (buffer, mask) = unsafe { Leaf3::<T>::raw_parts(leaf) };
                p.leaf_origin = origin.into();
                p.values = T::leaf_values_raw(buffer, mask).cast();
                p.value_mask = mask;
                p.writable = u32::from(exclusive && self.cached.writable);
            }
            None => {
                p.leaf_origin = NO_LEAF;
                p.writable = 0;
            }
        }
        match self.cached.cache.below().cached() {
            Some((origin, node)) => {
                // SAFETY: the cached node is alive (as in `Cached::probe_cache`).
                let (children, active, tiles) = unsafe { Lower::<T>::raw_parts(node) };
                p.node_origin = origin.into();
                p.node_child_mask = children;
                p.node_value_mask = active;
                p.node_tiles = tiles.cast();
            }
            None => p.node_origin = NO_LEAF,
        }
        p.tile_origin = NO_LEAF;
    }

    /// After a `_get` of `xyz` answered `c` (and published): shows the region of `xyz`
    /// that an upper node's tile or the root covers, if neither the cached leaf nor the
    /// cached lower node holds `xyz`. The cache tells which: a walk records the node at
    /// each level it passes, so a cached upper node holding `xyz` answered from a tile,
    /// and with none it was the root (a root tile, or background).
    #[inline(always)]
    fn show_tile(&mut self, xyz: oxvdb_coord, c: T::C) {
        const { assert!(size_of::<T::C>() <= size_of::<oxvdb_tile_value>()) };
        let p = &mut self.prefix;
        let upper = &self.cached.cache;
        if upper.below().hit(xyz.into()) {
            return;
        }
        let log2 = if upper.hit(xyz.into()) {
            <Lower<T> as Node>::TOTAL_LOG2
        } else {
            <Upper<T> as Node>::TOTAL_LOG2
        };
        let mask = !((1i32 << log2) - 1);
        p.tile_origin = oxvdb_coord {
            x: xyz.x & mask,
            y: xyz.y & mask,
            z: xyz.z & mask,
        };
        p.tile_mask = mask;
        // SAFETY: the union is at least as large as `T::C` (asserted above) and aligned
        // for every member; a write of plain data.
        unsafe { (&raw mut p.tile_value).cast::<T::C>().write(c) };
    }

    /// `f` on the grid, shared, with the cache synchronised to it; the cache is shown to
    /// the inline functions afterwards.
    ///
    /// # Safety
    /// The header's rules: the grid is not freed or written concurrently.
    #[inline(always)]
    unsafe fn read<'g, R>(
        &mut self,
        f: impl FnOnce(&'g GridBody<T>, &mut Cached<T>) -> R,
    ) -> Result<R, Error>
    where
        T: 'g,
    {
        // SAFETY: forwarded from the caller.
        let g = unsafe { self.grid.body()? };
        self.sync(g.epoch);
        let r = f(g, &mut self.cached);
        self.publish(false);
        Ok(r)
    }

    /// The grid, if it is alive, with the cache synchronised to it, and the value and
    /// state at `xyz` from the cache (`None` if no cached node holds `xyz`); `None` if the
    /// grid is freed or poisoned. Nothing in it can fail or panic: `_get`'s fast path.
    /// Shows the cache to the inline functions after a hit only: after a miss the caller
    /// must walk from the root and publish (`_get_miss_full`).
    ///
    /// # Safety
    /// As for [`AccessorBody::read`].
    #[inline(always)]
    unsafe fn probe_fast<'g>(&mut self, xyz: crate::math::Coord) -> Option<FastProbe<'g, T>>
    where
        T: 'g,
    {
        // SAFETY: forwarded from the caller.
        let g = unsafe { self.grid.live_body()? };
        self.sync(g.epoch);
        let hit = self.cached.probe_cache(xyz);
        // On a miss the caller's walk from the root publishes, before anything reads the
        // prefix again.
        if hit.is_some() {
            self.publish(false);
        }
        Some((g, hit))
    }

    /// `f` on the grid, exclusive, with the cache synchronised to it; the accessor then
    /// takes the grid's new epoch (its own change keeps its cache) and shows the cache to
    /// the inline functions.
    ///
    /// # Safety
    /// The header's rules: nothing else uses the grid during the call.
    #[inline(always)]
    unsafe fn write<R>(
        &mut self,
        f: impl FnOnce(&mut GridBody<T>, &mut Cached<T>) -> R,
    ) -> Result<R, Error> {
        // SAFETY: forwarded from the caller.
        let mut g: MutGuard<'_, GridBody<T>> = unsafe { self.grid.body_mut()? };
        self.sync(g.epoch);
        let r = f(&mut g, &mut self.cached);
        self.prefix.epoch = g.epoch;
        self.publish(true);
        Ok(r)
    }
}

macro_rules! accessor_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => { paste::paste! {
        #[doc = concat!(" A cached accessor of an `oxvdb_grid_", stringify!($s), "`: remembers the nodes")]
        /// of its last lookup so that nearby lookups skip the root (OpenVDB's
        /// ValueAccessor).
        ///
        /// Opaque: made by `_new`, freed by `_free`. An accessor belongs to one thread at a
        /// time; many accessors may read one grid from many threads at once.
        pub struct [<oxvdb_accessor_ $s>] {
            _opaque: [u8; 0],
        }

        impl super::handle::Kind for [<oxvdb_accessor_ $s>] {
            type Body = AccessorBody<$t>;
            const TAG: u32 = super::handle::tag(super::handle::ACCESSOR, <$t as CValue>::INDEX);
            const LAYOUT: u16 = PREFIX_VERSION;
        }

        /// Makes an accessor of `grid`. It reads and writes `grid` until freed; if the grid
        /// is freed first, calls on the accessor fail with OXVDB_STATUS_FREED_HANDLE.
        /// Operations that free nodes (clear, prune, fill, add_tile) are detected, and the
        /// accessor then forgets its cache before the next lookup.
        ///
        /// Ownership: `*accessor_out` is a new handle owned by the caller; free it with
        /// `oxvdb_accessor_*_free` (before or after the grid). Threads: reads `grid` (the
        /// grid pointer is non-const because the accessor may later write through it).
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _new>](
            grid: *mut super::grid::[<oxvdb_grid_ $s>],
            accessor_out: *mut *mut [<oxvdb_accessor_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe {
                    (super::handle::body_ref(grid.cast_const(), "grid")?, Out::new(accessor_out, "accessor_out")?)
                };
                out.write(new_handle(AccessorBody::new(Link::new(grid.cast_const()), g)));
                Ok(())
            })
        }

        /// Frees the accessor (not its grid). NULL is a no-op.
        ///
        /// Ownership: takes `accessor`; the pointer is dead afterwards. Threads: the
        /// accessor's thread.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _free>](
            accessor: *mut [<oxvdb_accessor_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2; nothing else uses the accessor.
                unsafe { free(accessor, "accessor") }
            })
        }

        /// The value at `xyz` (mask grids: the active state).
        ///
        /// Ownership: borrows both for the call. Threads: reads the grid; the
        /// accessor's thread only.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _get>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            xyz: oxvdb_coord,
            value_out: *mut $v,
        ) -> oxvdb_status {
            // The fast path: a live accessor of a live grid with a cached node holding
            // `xyz`. After a cache miss, a walk from the root; anything else takes the
            // full path, which checks it all again.
            if !value_out.is_null() {
                // SAFETY: header rules 1 and 2: valid pointers, the grid only read.
                if let Some(a) = unsafe { live_body_mut(accessor) } {
                    // SAFETY: as above.
                    match unsafe { a.probe_fast(xyz.into()) } {
                        Some((_, Some((v, on)))) => {
                            let c = v.to_c(on);
                            a.show_tile(xyz, c);
                            // SAFETY: non-NULL and valid for writes (header rule 1).
                            unsafe { value_out.write(c) };
                            return OXVDB_STATUS_OK;
                        }
                        // SAFETY: as above.
                        Some((g, None)) => return unsafe { [<accessor_ $s _get_miss_full>](a, g, xyz, value_out) },
                        None => {}
                    }
                }
            }
            // SAFETY: forwarded.
            unsafe { [<accessor_ $s _get_full>](accessor, xyz, value_out) }
        }

        /// `_get` after its fast path found no cached node holding `xyz`: a walk from the
        /// root of `g`, the grid the fast path checked and synchronised `a` to, which
        /// refills the cache. Not cold: scattered lookups take it every time. A read only
        /// records nodes, one per level, so a panic (none is known) leaves `a` consistent
        /// and the accessor need not be poisoned.
        ///
        /// # Safety
        /// As for `_get`; `value_out` is not NULL.
        #[inline(never)]
        unsafe fn [<accessor_ $s _get_miss_full>](
            a: &mut AccessorBody<$t>,
            g: &GridBody<$t>,
            xyz: oxvdb_coord,
            value_out: *mut $v,
        ) -> oxvdb_status {
            boundary(|| {
                let (v, on) = a.cached.probe_from_root(g.grid.tree.root(), xyz.into());
                a.publish(false);
                let c = v.to_c(on);
                a.show_tile(xyz, c);
                // SAFETY: non-NULL and valid for writes (header rule 1).
                unsafe { value_out.write(c) };
                Ok(())
            })
        }

        /// `_get` with every check and error: bad arguments, a freed grid.
        ///
        /// # Safety
        /// As for `_get`.
        #[cold]
        #[inline(never)]
        unsafe fn [<accessor_ $s _get_full>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            xyz: oxvdb_coord,
            value_out: *mut $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut a, out) = unsafe { (body_mut(accessor, "accessor")?, Out::new(value_out, "value_out")?) };
                // SAFETY: header rule 2: the grid is only read meanwhile.
                let (v, on) = unsafe { a.read(|g, c| c.probe(g.grid.tree.root(), xyz.into()))? };
                let c = v.to_c(on);
                a.show_tile(xyz, c);
                out.write(c);
                Ok(())
            })
        }

        /// Value and active state at `xyz`.
        ///
        /// Ownership: borrows both for the call. Threads: reads the grid; the
        /// accessor's thread only.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _probe>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            xyz: oxvdb_coord,
            value_out: *mut $v,
            active_out: *mut bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut a, out, active) = unsafe {
                    (body_mut(accessor, "accessor")?, Out::new(value_out, "value_out")?, Out::new(active_out, "active_out")?)
                };
                // SAFETY: header rule 2: the grid is only read meanwhile.
                let (v, on) = unsafe { a.read(|g, c| c.probe(g.grid.tree.root(), xyz.into()))? };
                out.write(v.to_c(on));
                active.write(on);
                Ok(())
            })
        }

        /// Whether the voxel at `xyz` is active.
        ///
        /// Ownership: borrows both for the call. Threads: reads the grid; the
        /// accessor's thread only.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _is_on>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            xyz: oxvdb_coord,
            active_out: *mut bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut a, out) = unsafe { (body_mut(accessor, "accessor")?, Out::new(active_out, "active_out")?) };
                // SAFETY: header rule 2: the grid is only read meanwhile.
                out.write(unsafe { a.read(|g, c| c.probe(g.grid.tree.root(), xyz.into()).1)? });
                Ok(())
            })
        }

        /// Sets the value at `xyz` and marks it active (mask grids: only activates).
        ///
        /// Ownership: borrows both for the call. Threads: writes the grid: nothing else
        /// may use it meanwhile.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _set>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            xyz: oxvdb_coord,
            value: $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut a = unsafe { body_mut(accessor, "accessor")? };
                let value = <$t>::from_c(value);
                // SAFETY: header rule 2: nothing else uses the grid meanwhile.
                unsafe { a.write(|g, c| c.modify(g, xyz.into(), |v, on| (*v, *on) = (value, true)))? };
                Ok(())
            })
        }

        /// Marks the voxel at `xyz` inactive, keeping its value.
        ///
        /// Ownership: borrows both for the call. Threads: writes the grid: nothing else
        /// may use it meanwhile.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _set_off>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            xyz: oxvdb_coord,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut a = unsafe { body_mut(accessor, "accessor")? };
                // SAFETY: header rule 2: nothing else uses the grid meanwhile.
                unsafe { a.write(|g, c| c.modify(g, xyz.into(), |_, on| *on = false))? };
                Ok(())
            })
        }

        /// Sets the value at `xyz`, keeping its active state (mask grids: no change;
        /// OpenVDB's `setValueOnly`).
        ///
        /// Ownership: borrows both for the call. Threads: writes the grid: nothing else
        /// may use it meanwhile.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _set_only>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            xyz: oxvdb_coord,
            value: $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut a = unsafe { body_mut(accessor, "accessor")? };
                let value = <$t>::from_c(value);
                // SAFETY: header rule 2: nothing else uses the grid meanwhile.
                unsafe { a.write(|g, c| c.modify(g, xyz.into(), |v, _| *v = value))? };
                Ok(())
            })
        }

        /// Sets the active state of the voxel at `xyz`, keeping its value (OpenVDB's
        /// `setActiveState`).
        ///
        /// Ownership: borrows both for the call. Threads: writes the grid: nothing else
        /// may use it meanwhile.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _set_active>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            xyz: oxvdb_coord,
            active: bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut a = unsafe { body_mut(accessor, "accessor")? };
                // SAFETY: header rule 2: nothing else uses the grid meanwhile.
                unsafe { a.write(|g, c| c.modify(g, xyz.into(), |_, on| *on = active))? };
                Ok(())
            })
        }

        /// The leaf containing `xyz`, for stencils that cross leaf borders: `*found_out`
        /// tells whether there is one (a tile or the background covers `xyz`
        /// otherwise); `*leaf_out` is written only then.
        ///
        /// Ownership: the view's pointers point into the grid; do not free them. Valid:
        /// until the grid is next changed or freed. Threads: reads the grid; the
        /// accessor's thread only.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _probe_leaf>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            xyz: oxvdb_coord,
            leaf_out: *mut super::leaf_cursor::[<oxvdb_leaf_ $s>],
            found_out: *mut bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut a, out, found) = unsafe {
                    (body_mut(accessor, "accessor")?, Out::new(leaf_out, "leaf_out")?, Out::new(found_out, "found_out")?)
                };
                // SAFETY: header rule 2: the grid is only read meanwhile.
                let leaf = unsafe { a.read(|g, c| c.probe_leaf(g.grid.tree.root(), xyz.into()))? };
                found.write(leaf.is_some());
                if let Some(leaf) = leaf {
                    out.write(leaf.into());
                }
                Ok(())
            })
        }

        /// Reads the values at `n` coordinates into `values_out[0..n]` through the
        /// accessor's cache. `n == 0` allows NULL arrays; the arrays must not overlap.
        ///
        /// Ownership: borrows the arrays for the call. Threads: reads the grid; the
        /// accessor's thread only.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _get_batch>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            coords: *const oxvdb_coord,
            n: usize,
            values_out: *mut $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut a, coords, out) = unsafe {
                    (body_mut(accessor, "accessor")?, slice(coords, n, "coords")?, slice_out(values_out, n, "values_out")?)
                };
                // SAFETY: header rule 2: the grid is only read meanwhile.
                unsafe { a.read(|g, c| c.get_batch(g.grid.tree.root(), coords, out))? };
                Ok(())
            })
        }

        /// The values at `center + offsets[k]` into `values_out[k]`, k < n: one call per
        /// stencil, the role of OpenVDB's `moveTo` on its stencils (a 7-point Laplacian
        /// passes its 7 offsets and calls this once per voxel). Points wrap at the i32
        /// limits, as the engine's stencils and OpenVDB's `Coord::offsetBy` do. `n == 0`
        /// allows NULL arrays.
        ///
        /// Ownership: borrows the arrays for the call. Threads: reads the grid; the
        /// accessor's thread only.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _get_stencil>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            center: oxvdb_coord,
            offsets: *const oxvdb_coord,
            n: usize,
            values_out: *mut $v,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut a, offsets, out) = unsafe {
                    (body_mut(accessor, "accessor")?, slice(offsets, n, "offsets")?, slice_out(values_out, n, "values_out")?)
                };
                // SAFETY: header rule 2: the grid is only read meanwhile.
                unsafe { a.read(|g, c| c.get_stencil(g.grid.tree.root(), center.into(), offsets, out))? };
                Ok(())
            })
        }

        /// Sets `values[i]` at `coords[i]` (active), in order, through the accessor's
        /// cache. `n == 0` allows NULL arrays.
        ///
        /// Ownership: borrows the arrays for the call. Threads: writes the grid: nothing
        /// else may use it meanwhile.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _set_batch>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            coords: *const oxvdb_coord,
            values: *const $v,
            n: usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut a, coords, values) = unsafe {
                    (body_mut(accessor, "accessor")?, slice(coords, n, "coords")?, slice(values, n, "values")?)
                };
                // SAFETY: header rule 2: nothing else uses the grid meanwhile.
                unsafe { a.write(|g, c| c.set_batch(g, coords, values))? };
                Ok(())
            })
        }

        /// Marks the voxels at `coords[i]` inactive, keeping their values, in order,
        /// through the accessor's cache (a batch of `_set_off`). `n == 0` allows NULL.
        ///
        /// Ownership: borrows the array for the call. Threads: writes the grid: nothing
        /// else may use it meanwhile.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _set_off_batch>](
            accessor: *mut [<oxvdb_accessor_ $s>],
            coords: *const oxvdb_coord,
            n: usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut a, coords) = unsafe { (body_mut(accessor, "accessor")?, slice(coords, n, "coords")?) };
                // SAFETY: header rule 2: nothing else uses the grid meanwhile.
                unsafe { a.write(|g, c| c.set_off_batch(g, coords))? };
                Ok(())
            })
        }

        /// Forgets the cached nodes (never needed for correctness: changes made other
        /// than through this accessor are detected). Fails with OXVDB_STATUS_FREED_HANDLE
        /// once the grid is freed, as every other call on the accessor does.
        ///
        /// Ownership: borrows `accessor` for the call. Threads: reads the grid; the
        /// accessor's thread only.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_accessor_ $s _clear>](
            accessor: *mut [<oxvdb_accessor_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut a = unsafe { body_mut(accessor, "accessor")? };
                // SAFETY: header rule 2: the grid is only read meanwhile.
                unsafe { a.read(|_, c| c.forget())? };
                Ok(())
            })
        }
    }};
}

for_each_value_type!(accessor_api);

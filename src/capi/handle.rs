//! Handles: what a C pointer to an oxvdb object points at.
//!
//! A handle's value is the address of a slot, with the slot's generation in the bits above
//! the address ([`ADDRESS_BITS`]; x86-64 and AArch64 user addresses fit below them, and
//! the slab checks every chunk it allocates). A slot is a state word and a pointer to the
//! object (the body). The state holds the generation, a tag and, for accessors, the
//! version of their public prefix: a live tag names the handle's family and value type;
//! `_free` swaps it for the matching dead tag by compare-and-swap (of two threads freeing
//! one handle, one frees the body and the other gets FREED_HANDLE), frees the body and
//! gives the slot back to the slab, whose next handle in it has the next generation.
//! Every call compares the slot's state with the one the handle value implies (one load,
//! one comparison), so a handle of the wrong type, a freed handle (whether or not its slot
//! was reused since) or (where the memory happens to be readable) a pointer that is no
//! handle at all is refused with a status instead of being used. Slots are never given
//! back to the allocator, only reused, so reading a stale handle's slot is always defined;
//! memory stays bounded by the handles alive at once, plus one retired 16-byte slot per
//! 65,535 handles made in it: a slot whose generation would wrap is never reused, so that
//! no stale handle can ever match a new owner. A mutation that panics leaves the handle
//! poisoned: the guard returned by [`body_mut`] sets the tag's poison bit while
//! unwinding, so that the same comparison tells a live, unpoisoned handle of the right
//! type from everything else.

use std::ops::{Deref, DerefMut};
use std::sync::Mutex;
use std::sync::atomic::{AtomicPtr, AtomicU64, Ordering};

use super::boundary::null;
use super::error::{
    Error, OXVDB_STATUS_FREED_HANDLE, OXVDB_STATUS_INVALID_HANDLE, OXVDB_STATUS_POISONED,
    OXVDB_STATUS_WRONG_HANDLE_TYPE,
};

/// The families of handles, numbered as in their tags.
pub(crate) const GRID: u32 = 1;
/// Accessors.
pub(crate) const ACCESSOR: u32 = 2;
/// Value iterators.
pub(crate) const VALUE_ITER: u32 = 3;
/// Leaf cursors.
pub(crate) const LEAF_CURSOR: u32 = 4;
/// Files open for reading.
pub(crate) const FILE: u32 = 5;
/// File writers.
pub(crate) const FILE_WRITER: u32 = 6;
/// Polygon meshes.
pub(crate) const MESH: u32 = 7;
/// The value type index of the families that hold no value type (files, writers).
pub(crate) const UNTYPED: u32 = 0xFF;

const FAMILIES: [&str; 8] = [
    "",
    "grid",
    "accessor",
    "value_iter",
    "leaf_cursor",
    "file",
    "file_writer",
    "mesh",
];
/// Value type suffixes, indexed by `CValue::INDEX`.
pub(crate) const SUFFIXES: [&str; 7] = ["f32", "f64", "i32", "i64", "bool", "vec3f", "mask"];

const LIVE: u32 = 0x4F58_0000;
const DEAD: u32 = 0xDEAD_0000;
const MAGIC: u32 = 0xFFFF_0000;
/// Set in a live tag when a mutation panicked (families use bits 8-14).
const POISON: u32 = 0x8000;

/// The bits of a handle value that hold its slot's address; the generation is above them
/// (the header's OXVDB_HANDLE_ADDRESS_BITS).
pub(crate) const ADDRESS_BITS: u32 = 48;
const ADDRESS_MASK: usize = (1 << ADDRESS_BITS) - 1;
/// The last generation of a slot: one that reaches it retires.
const LAST_GENERATION: u64 = (1 << (usize::BITS - ADDRESS_BITS)) - 1;
const _: () = assert!(
    usize::BITS == 64,
    "handle values carry the generation in pointer bits 48-63"
);

/// The live tag of a family and value type.
pub(crate) const fn tag(family: u32, index: u32) -> u32 {
    LIVE | family << 8 | index
}

/// The state word of a slot holding a live, unpoisoned handle: layout version in bits
/// 48-63, generation in bits 32-47, tag in bits 0-31.
pub(crate) const fn state(layout: u16, generation: u64, tag: u32) -> u64 {
    (layout as u64) << 48 | generation << 32 | tag as u64
}

/// "oxvdb_grid_f32" (or "oxvdb_file" for an untyped family) for a live or dead tag;
/// `None` if the tag is neither.
fn tag_name(tag: u32) -> Option<String> {
    let tag = tag & !POISON;
    if tag & MAGIC != LIVE && tag & MAGIC != DEAD {
        return None;
    }
    let family = FAMILIES
        .get((tag >> 8 & 0xFF) as usize)
        .filter(|f| !f.is_empty())?;
    if tag & 0xFF == UNTYPED {
        return Some(format!("oxvdb_{family}"));
    }
    let suffix = SUFFIXES.get((tag & 0xFF) as usize)?;
    Some(format!("oxvdb_{family}_{suffix}"))
}

/// The state word of a slot (see [`state`]).
#[repr(C)]
pub(crate) struct Header {
    state: AtomicU64,
}

/// A slot: the header, then the body (NULL while the slot is free).
#[repr(C)]
pub(crate) struct Handle<B> {
    header: Header,
    body: AtomicPtr<B>,
}

/// A handle's slot as the header's inline functions read it (layout version 2). Not for
/// direct use.
// The same layout as `Handle`, checked below.
#[repr(C)]
pub struct oxvdb_handle_slot {
    /// Layout version << 48 | generation << 32 | tag while the handle is live.
    pub state: u64,
    /// The object.
    pub body: *mut std::ffi::c_void,
}

const _: () = assert!(
    size_of::<oxvdb_handle_slot>() == size_of::<Handle<()>>()
        && std::mem::offset_of!(oxvdb_handle_slot, state)
            == std::mem::offset_of!(Handle<()>, header)
        && std::mem::offset_of!(oxvdb_handle_slot, body) == std::mem::offset_of!(Handle<()>, body)
);

/// A C handle type (an opaque marker such as `oxvdb_grid_f32`) and what it holds.
pub(crate) trait Kind {
    /// The object behind the handle.
    type Body;
    /// The live tag.
    const TAG: u32;
    /// The version of the layout C code may read in the body (accessors' public prefix),
    /// 0 for the families C never reads.
    const LAYOUT: u16 = 0;
}

/// A slot of the slab, untyped.
type Slot = Handle<()>;

/// Slots per chunk the slab allocates (16 KiB).
const CHUNK: usize = 1024;

/// Every slot ever made: chunks that are never freed, the part of the newest chunk never
/// used, and the freed slots, reused last in, first out.
struct Slab {
    chunks: Vec<&'static [Slot]>,
    fresh: &'static [Slot],
    free: Vec<&'static Slot>,
}

static SLAB: Mutex<Slab> = Mutex::new(Slab {
    chunks: Vec::new(),
    fresh: &[],
    free: Vec::new(),
});

fn slab() -> std::sync::MutexGuard<'static, Slab> {
    SLAB.lock().unwrap_or_else(|e| e.into_inner())
}

/// A free slot and the generation of its next handle.
fn take_slot() -> (&'static Slot, u64) {
    let mut slab = slab();
    if let Some(slot) = slab.free.pop() {
        let last = slot.header.state.load(Ordering::Relaxed) >> 32 & LAST_GENERATION;
        return (slot, last + 1);
    }
    if slab.fresh.is_empty() {
        let chunk: &'static [Slot] = Box::leak(
            (0..CHUNK)
                .map(|_| Handle {
                    header: Header {
                        state: AtomicU64::new(0),
                    },
                    body: AtomicPtr::new(std::ptr::null_mut()),
                })
                .collect(),
        );
        assert!(
            chunk.as_ptr_range().end.addr() - 1 <= ADDRESS_MASK,
            "the handle slab got memory above 2^{ADDRESS_BITS}"
        );
        slab.chunks.push(chunk);
        slab.fresh = chunk;
    }
    let (slot, rest) = slab.fresh.split_first().expect("a fresh chunk has slots");
    slab.fresh = rest;
    (slot, 0)
}

/// The slot address of a handle value.
#[inline(always)]
fn address<T>(ptr: *const T) -> *const T {
    ptr.map_addr(|a| a & ADDRESS_MASK)
}

/// The generation a handle value carries.
#[inline(always)]
fn generation<T>(ptr: *const T) -> u64 {
    (ptr.addr() >> ADDRESS_BITS) as u64
}

/// The state of `K`'s slot while the handle `ptr` is live and unpoisoned.
#[inline(always)]
fn live_state<K: Kind>(ptr: *const K) -> u64 {
    state(K::LAYOUT, generation(ptr), K::TAG)
}

/// Makes a handle owning `body`; the caller hands the pointer to C.
pub(crate) fn new_handle<K: Kind>(body: K::Body) -> *mut K {
    let (slot, generation) = take_slot();
    slot.body
        .store(Box::into_raw(Box::new(body)).cast(), Ordering::Relaxed);
    slot.header
        .state
        .store(state(K::LAYOUT, generation, K::TAG), Ordering::Release);
    std::ptr::from_ref(slot)
        .cast_mut()
        .cast::<K>()
        .map_addr(|a| a | (generation as usize) << ADDRESS_BITS)
}

/// The handle at `ptr` if it is a live, unpoisoned handle of kind `K`; `None` for
/// anything else, which [`check`] turns into its error. Nothing in it can fail or panic:
/// the fast paths of the per-item calls use it directly.
///
/// # Safety
/// As for [`check`].
#[inline(always)]
pub(crate) unsafe fn live<'a, K: Kind>(ptr: *const K) -> Option<&'a Handle<K::Body>> {
    let slot = address(ptr).cast::<Handle<K::Body>>();
    if slot.is_null() || !slot.is_aligned() {
        return None;
    }
    // SAFETY: forwarded from the caller; `slot` is non-NULL and aligned.
    unsafe { live_slot(slot, live_state(ptr)) }
}

/// The slot at `slot` if its state is `expected`: [`live`] for a slot address already
/// known to be non-NULL and aligned (a [`Link`]'s).
///
/// # Safety
/// As for [`check`], and `slot` is non-NULL and aligned.
#[inline(always)]
unsafe fn live_slot<'a, B>(slot: *const Handle<B>, expected: u64) -> Option<&'a Handle<B>> {
    // SAFETY: every slot starts with a `Header` (`repr(C)`), and slots are never freed;
    // the caller guarantees the memory is readable. Atomics make reads racing a
    // (contract-breaking) concurrent free well defined.
    let header = unsafe { &*slot.cast::<Header>() };
    if header.state.load(Ordering::Acquire) != expected {
        return None;
    }
    // SAFETY: the state says the slot holds a live `Handle<B>`.
    Some(unsafe { &*slot })
}

/// Checks a handle pointer: not NULL, of kind `K`, alive, and (unless `poisoned_ok`) not
/// poisoned.
///
/// # Safety
/// `ptr` is NULL or a value whose slot address points to readable memory; if that memory
/// is a slot made by [`new_handle`], the handle must not be freed concurrently.
#[inline(always)]
pub(crate) unsafe fn check<'a, K: Kind>(
    ptr: *const K,
    name: &str,
    poisoned_ok: bool,
) -> Result<&'a Handle<K::Body>, Error> {
    // SAFETY: forwarded from the caller.
    unsafe { check_state(ptr.cast(), live_state(ptr), name, poisoned_ok) }
}

/// [`check`] of the handle value `ptr` against the state `expected` its slot has while it
/// is live and unpoisoned.
///
/// # Safety
/// As for [`check`].
#[inline(always)]
unsafe fn check_state<'a, B>(
    ptr: *const Handle<B>,
    expected: u64,
    name: &str,
    poisoned_ok: bool,
) -> Result<&'a Handle<B>, Error> {
    let slot = address(ptr);
    if !slot.is_null() && slot.is_aligned() {
        // SAFETY: forwarded from the caller; `slot` is non-NULL and aligned.
        if let Some(handle) = unsafe { live_slot(slot, expected) } {
            return Ok(handle);
        }
    }
    // SAFETY: forwarded from the caller.
    unsafe { refuse(ptr, expected, name, poisoned_ok) }
}

/// What [`check`] says of a pointer whose slot is not in the state `expected`: the error,
/// or the handle if it is live and only poisoned while `poisoned_ok`.
///
/// # Safety
/// As for [`check`].
#[cold]
#[inline(never)]
unsafe fn refuse<'a, B>(
    ptr: *const Handle<B>,
    expected: u64,
    name: &str,
    poisoned_ok: bool,
) -> Result<&'a Handle<B>, Error> {
    let tag = expected as u32;
    if ptr.is_null() {
        return Err(null(name));
    }
    let slot = address(ptr);
    if slot.is_null() || !slot.is_aligned() {
        return Err(tag_error(0, tag, name));
    }
    // SAFETY: as in `live_slot`.
    let header = unsafe { &*slot.cast::<Header>() };
    let found = header.state.load(Ordering::Acquire);
    let found_tag = found as u32;
    if tag_name(found_tag).is_some() && found >> 32 & LAST_GENERATION != generation(ptr) {
        return Err(Error::new(
            OXVDB_STATUS_FREED_HANDLE,
            format!(
                "argument `{name}`: this handle was freed (expected a {})",
                tag_name(tag).unwrap_or_default()
            ),
        ));
    }
    if found_tag & !POISON != tag {
        return Err(tag_error(found_tag & !POISON, tag, name));
    }
    if found != expected && !poisoned_ok {
        return Err(poisoned_error(name));
    }
    // SAFETY: the state says the slot holds a live `Handle<B>`.
    Ok(unsafe { &*slot })
}

/// The error for a poisoned handle (out of line: every call's fast path checks for it).
#[cold]
#[inline(never)]
fn poisoned_error(name: &str) -> Error {
    Error::new(
        OXVDB_STATUS_POISONED,
        format!(
            "argument `{name}`: an earlier call panicked while changing this handle; only _free may be called on it"
        ),
    )
}

/// The error for a handle whose slot holds `found`, of the generation the handle carries,
/// where a handle tagged `expected` was wanted. A freed handle of any type is
/// FREED_HANDLE: once its slot is reused its type is unknown, and the status must not
/// depend on that.
#[cold]
#[inline(never)]
fn tag_error(found: u32, expected: u32, name: &str) -> Error {
    let want = tag_name(expected).unwrap_or_default();
    match tag_name(found) {
        _ if found == (expected & !MAGIC | DEAD) => Error::new(
            OXVDB_STATUS_FREED_HANDLE,
            format!("argument `{name}`: this {want} was freed"),
        ),
        Some(got) if found & MAGIC == DEAD => Error::new(
            OXVDB_STATUS_FREED_HANDLE,
            format!("argument `{name}`: expected a {want}, got a freed {got}"),
        ),
        Some(got) => Error::new(
            OXVDB_STATUS_WRONG_HANDLE_TYPE,
            format!("argument `{name}`: expected a {want}, got a {got}"),
        ),
        None => Error::new(
            OXVDB_STATUS_INVALID_HANDLE,
            format!("argument `{name}` is not an oxvdb handle (expected a {want})"),
        ),
    }
}

impl<B> Handle<B> {
    /// The body, shared.
    ///
    /// # Safety
    /// `self` passed [`check`], and nothing mutates or frees the body while the borrow lives (the
    /// header's thread rules).
    #[inline(always)]
    pub(crate) unsafe fn body(&self) -> &B {
        // SAFETY: live handles have a non-NULL body that they own; shared use is
        // guaranteed by the caller.
        unsafe { &*self.body.load(Ordering::Relaxed) }
    }

    /// The body, exclusive, behind a guard that poisons the handle if a panic unwinds
    /// through it.
    ///
    /// # Safety
    /// `self` passed [`check`], and nothing else uses the body while the guard lives.
    #[inline(always)]
    pub(crate) unsafe fn body_mut(&self) -> MutGuard<'_, B> {
        MutGuard {
            header: &self.header,
            // SAFETY: as in `body`, with exclusivity guaranteed by the caller.
            body: unsafe { &mut *self.body.load(Ordering::Relaxed) },
        }
    }
}

/// Exclusive access to a body; poisons the handle if dropped during a panic.
pub(crate) struct MutGuard<'a, B> {
    header: &'a Header,
    body: &'a mut B,
}

impl<B> Deref for MutGuard<'_, B> {
    type Target = B;
    #[inline(always)]
    fn deref(&self) -> &B {
        self.body
    }
}

impl<B> DerefMut for MutGuard<'_, B> {
    #[inline(always)]
    fn deref_mut(&mut self) -> &mut B {
        self.body
    }
}

impl<B> Drop for MutGuard<'_, B> {
    #[inline(always)]
    fn drop(&mut self) {
        if std::thread::panicking() {
            self.header
                .state
                .fetch_or(u64::from(POISON), Ordering::Relaxed);
        }
    }
}

/// The body of handle `ptr`, shared, after [`check`].
///
/// # Safety
/// As for [`check`] and [`Handle::body`].
#[inline(always)]
pub(crate) unsafe fn body_ref<'a, K: Kind>(
    ptr: *const K,
    name: &str,
) -> Result<&'a K::Body, Error> {
    // SAFETY: forwarded from the caller.
    unsafe { Ok(check(ptr, name, false)?.body()) }
}

/// The body of handle `ptr`, exclusive, if [`live`] accepts it: the fast paths' access,
/// without [`MutGuard`]. Only code that cannot panic may use it (nothing would poison the
/// handle).
///
/// # Safety
/// As for [`check`] and [`Handle::body_mut`].
#[inline(always)]
pub(crate) unsafe fn live_body_mut<'a, K: Kind>(ptr: *mut K) -> Option<&'a mut K::Body> {
    // SAFETY: forwarded from the caller; a live handle has a non-NULL body it owns.
    unsafe {
        let handle = live(ptr.cast_const())?;
        Some(&mut *handle.body.load(Ordering::Relaxed))
    }
}

/// The body of handle `ptr`, exclusive, after [`check`].
///
/// # Safety
/// As for [`check`] and [`Handle::body_mut`].
#[inline(always)]
pub(crate) unsafe fn body_mut<'a, K: Kind>(
    ptr: *mut K,
    name: &str,
) -> Result<MutGuard<'a, K::Body>, Error> {
    // SAFETY: forwarded from the caller.
    unsafe { Ok(check(ptr.cast_const(), name, false)?.body_mut()) }
}

/// Frees the body of handle `ptr`, marks the slot dead and gives it back to the slab;
/// NULL is a no-op. Poisoned handles can be freed. The state changes by compare-and-swap,
/// so of two threads freeing one handle only one frees the body; the other gets
/// FREED_HANDLE.
///
/// # Safety
/// As for [`check`], and nothing but another `free` uses the handle during or after the
/// call.
pub(crate) unsafe fn free<K: Kind>(ptr: *mut K, name: &str) -> Result<(), Error> {
    if ptr.is_null() {
        return Ok(());
    }
    let ptr = ptr.cast_const();
    // SAFETY: forwarded from the caller.
    let handle = unsafe { check(ptr, name, true)? };
    let live = live_state(ptr);
    let dead = state(0, generation(ptr), K::TAG & !MAGIC | DEAD);
    let mut seen = handle.header.state.load(Ordering::Acquire);
    while seen & !u64::from(POISON) == live {
        match handle.header.state.compare_exchange_weak(
            seen,
            dead,
            Ordering::AcqRel,
            Ordering::Acquire,
        ) {
            Ok(_) => {
                let body = handle.body.swap(std::ptr::null_mut(), Ordering::AcqRel);
                if generation(ptr) < LAST_GENERATION {
                    // SAFETY: `Handle<B>` and `Slot` have one layout, and slots live in
                    // the slab's chunks, which are never freed.
                    let slot = unsafe { &*std::ptr::from_ref(handle).cast::<Slot>() };
                    slab().free.push(slot);
                }
                // SAFETY: the body was made by `Box::into_raw` in `new_handle` and, the
                // state being dead now, no later call reaches it.
                drop(unsafe { Box::from_raw(body) });
                return Ok(());
            }
            Err(now) => seen = now,
        }
    }
    // Another thread freed it between the check and the swap.
    Err(tag_error(K::TAG & !MAGIC | DEAD, K::TAG, name))
}

/// A handle kept inside another body (an accessor's grid): the handle value, the state
/// its slot has while it is live and unpoisoned (the generation included, so a reused
/// slot never passes), and the body it had when linked (bodies never move while their
/// handle lives, so a live state vouches for it; reading it directly saves a dependent
/// load on every accessor call).
pub(crate) struct Link<B> {
    handle: *const Handle<B>,
    live: u64,
    body: *mut B,
}

impl<B> Clone for Link<B> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<B> Copy for Link<B> {}

impl<B> Link<B> {
    /// Links to `handle`, a live handle of kind `K` (checked by the caller).
    pub(crate) fn new<K: Kind<Body = B>>(handle: *const K) -> Self {
        let slot = address(handle).cast::<Handle<B>>();
        Link {
            handle: handle.cast(),
            live: live_state(handle),
            // SAFETY: the caller checked that `handle` is live, so its slot holds a body.
            body: unsafe { (*slot).body.load(Ordering::Relaxed) },
        }
    }

    /// Checks the linked handle: alive (else FREED_HANDLE) and not poisoned.
    ///
    /// # Safety
    /// As for [`check`]; slots are never freed, so only the thread rules remain.
    #[inline(always)]
    unsafe fn check<'a>(self) -> Result<&'a Header, Error>
    where
        B: 'a,
    {
        // SAFETY: forwarded from the caller.
        let handle = unsafe { check_state(self.handle, self.live, "(linked grid)", false)? };
        Ok(&handle.header)
    }

    /// The linked body, shared, after [`Link::check`].
    ///
    /// # Safety
    /// As for [`Handle::body`].
    #[inline(always)]
    pub(crate) unsafe fn body<'a>(self) -> Result<&'a B, Error>
    where
        B: 'a,
    {
        // SAFETY: forwarded from the caller; the live state keeps `self.body` allocated.
        unsafe {
            self.check()?;
            Ok(&*self.body)
        }
    }

    /// The linked body if the handle is alive and not poisoned (see [`live`]).
    ///
    /// # Safety
    /// As for [`Handle::body`].
    #[inline(always)]
    pub(crate) unsafe fn live_body<'a>(self) -> Option<&'a B>
    where
        B: 'a,
    {
        // SAFETY: forwarded from the caller; `Link::new` got a live, hence non-NULL and
        // aligned, handle; the live state keeps `self.body` allocated.
        unsafe {
            live_slot(address(self.handle), self.live)?;
            Some(&*self.body)
        }
    }

    /// The linked body, exclusive, after [`Link::check`].
    ///
    /// # Safety
    /// As for [`Handle::body_mut`].
    #[inline(always)]
    pub(crate) unsafe fn body_mut<'a>(self) -> Result<MutGuard<'a, B>, Error>
    where
        B: 'a,
    {
        // SAFETY: forwarded from the caller; the live state keeps `self.body` allocated.
        unsafe {
            let header = self.check::<'a>()?;
            Ok(MutGuard {
                header,
                body: &mut *self.body,
            })
        }
    }

    /// What C code needs to check the link itself: the address of the slot's state word
    /// and the state it has while the handle is live and unpoisoned.
    pub(crate) fn slot_state(self) -> (*const u64, u64) {
        // SAFETY: `Link::new` got a live handle, so its slot address is a slot, and slots
        // are never freed.
        let header = unsafe { &*address(self.handle).cast::<Header>() };
        (header.state.as_ptr().cast_const(), self.live)
    }

    /// The linked body's address (valid while [`Link::check`] passes).
    pub(crate) fn body_ptr(self) -> *mut B {
        self.body
    }
}

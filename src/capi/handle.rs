//! Handles: what a C pointer to an oxvdb object points at.
//!
//! A handle is a small header that is never freed and never reused, followed by a pointer
//! to the object (the body). The header starts with a tag: a live tag names the handle's
//! family and value type, `_free` flips it to the matching dead tag and frees the body.
//! Every call reads the tag first, so a handle of the wrong type, a freed handle or (where
//! the memory happens to be readable) a pointer that is no handle at all is refused with a
//! status instead of being used. Dead headers are kept in a global list so that leak
//! checkers see them as reachable; each costs 16 bytes (plus 8 in the list) for the rest
//! of the process. A mutation that panics leaves the handle poisoned: the guard returned
//! by [`body_mut`] sets the tag's poison bit while unwinding, so that one comparison of
//! the tag tells a live, unpoisoned handle of the right type from everything else.

use std::ops::{Deref, DerefMut};
use std::sync::Mutex;
use std::sync::atomic::{AtomicPtr, AtomicU32, Ordering};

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
/// The value type index of the families that hold no value type (files, writers).
pub(crate) const UNTYPED: u32 = 0xFF;

const FAMILIES: [&str; 7] = [
    "",
    "grid",
    "accessor",
    "value_iter",
    "leaf_cursor",
    "file",
    "file_writer",
];
/// Value type suffixes, indexed by `CValue::INDEX`.
pub(crate) const SUFFIXES: [&str; 7] = ["f32", "f64", "i32", "i64", "bool", "vec3f", "mask"];

const LIVE: u32 = 0x4F58_0000;
const DEAD: u32 = 0xDEAD_0000;
const MAGIC: u32 = 0xFFFF_0000;
/// Set in a live tag when a mutation panicked (families use bits 8-14).
const POISON: u32 = 0x8000;

/// The live tag of a family and value type.
pub(crate) const fn tag(family: u32, index: u32) -> u32 {
    LIVE | family << 8 | index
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

/// The never-freed part of a handle.
#[repr(C)]
pub(crate) struct Header {
    tag: AtomicU32,
}

/// A handle: the header, then the body (NULL once freed).
#[repr(C)]
pub(crate) struct Handle<B> {
    header: Header,
    body: AtomicPtr<B>,
}

/// A C handle type (an opaque marker such as `oxvdb_grid_f32`) and what it holds.
pub(crate) trait Kind {
    /// The object behind the handle.
    type Body;
    /// The live tag.
    const TAG: u32;
}

static GRAVEYARD: Mutex<Vec<usize>> = Mutex::new(Vec::new());

/// Makes a handle owning `body`; the caller hands the pointer to C.
pub(crate) fn new_handle<K: Kind>(body: K::Body) -> *mut K {
    let handle = Handle {
        header: Header {
            tag: AtomicU32::new(K::TAG),
        },
        body: AtomicPtr::new(Box::into_raw(Box::new(body))),
    };
    Box::into_raw(Box::new(handle)).cast()
}

/// The handle at `ptr` if it is a live, unpoisoned handle tagged `tag`; `None` for
/// anything else, which [`check`] turns into its error. Nothing in it can fail or panic:
/// the fast paths of the per-item calls use it directly.
///
/// # Safety
/// As for [`check`].
#[inline(always)]
pub(crate) unsafe fn live<'a, B>(ptr: *const Handle<B>, tag: u32) -> Option<&'a Handle<B>> {
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: forwarded from the caller; `ptr` is non-NULL and aligned.
    unsafe { live_aligned(ptr, tag) }
}

/// [`live`] for a pointer already known to be non-NULL and aligned (a [`Link`]'s).
///
/// # Safety
/// As for [`check`], and `ptr` is non-NULL and aligned.
#[inline(always)]
unsafe fn live_aligned<'a, B>(ptr: *const Handle<B>, tag: u32) -> Option<&'a Handle<B>> {
    // SAFETY: every handle starts with a `Header` (`repr(C)`), and headers are never
    // freed; the caller guarantees the memory is readable. Atomics make reads racing a
    // (contract-breaking) concurrent free well defined.
    let header = unsafe { &*ptr.cast::<Header>() };
    if header.tag.load(Ordering::Acquire) != tag {
        return None;
    }
    // SAFETY: the tag says the header belongs to a live `Handle<B>`.
    Some(unsafe { &*ptr })
}

/// Checks a handle pointer: not NULL, tagged `tag`, alive, and (unless `poisoned_ok`)
/// not poisoned.
///
/// # Safety
/// `ptr` is NULL or points to readable memory; if that memory is a handle made by
/// [`new_handle`], it must not be freed concurrently.
#[inline(always)]
pub(crate) unsafe fn check<'a, B>(
    ptr: *const Handle<B>,
    tag: u32,
    name: &str,
    poisoned_ok: bool,
) -> Result<&'a Handle<B>, Error> {
    // SAFETY: forwarded from the caller.
    match unsafe { live(ptr, tag) } {
        Some(handle) => Ok(handle),
        // SAFETY: forwarded from the caller.
        None => unsafe { refuse(ptr, tag, name, poisoned_ok) },
    }
}

/// What [`check`] says of a pointer [`live`] refused: the error, or the handle if it is
/// live and only poisoned while `poisoned_ok`.
///
/// # Safety
/// As for [`check`].
#[cold]
#[inline(never)]
unsafe fn refuse<'a, B>(
    ptr: *const Handle<B>,
    tag: u32,
    name: &str,
    poisoned_ok: bool,
) -> Result<&'a Handle<B>, Error> {
    if ptr.is_null() {
        return Err(null(name));
    }
    if !ptr.is_aligned() {
        return Err(tag_error(0, tag, name));
    }
    // SAFETY: as in `live`.
    let header = unsafe { &*ptr.cast::<Header>() };
    let found = header.tag.load(Ordering::Acquire);
    if found & !POISON != tag {
        return Err(tag_error(found & !POISON, tag, name));
    }
    if found != tag && !poisoned_ok {
        return Err(poisoned_error(name));
    }
    // SAFETY: the tag says the header belongs to a live `Handle<B>`.
    Ok(unsafe { &*ptr })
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

#[cold]
#[inline(never)]
fn tag_error(found: u32, expected: u32, name: &str) -> Error {
    let want = tag_name(expected).unwrap_or_default();
    match tag_name(found) {
        _ if found == (expected & !MAGIC | DEAD) => Error::new(
            OXVDB_STATUS_FREED_HANDLE,
            format!("argument `{name}`: this {want} was freed"),
        ),
        Some(got) => Error::new(
            OXVDB_STATUS_WRONG_HANDLE_TYPE,
            format!(
                "argument `{name}`: expected a {want}, got a{} {got}",
                if found & MAGIC == DEAD { " freed" } else { "" }
            ),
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
            self.header.tag.fetch_or(POISON, Ordering::Relaxed);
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
    unsafe { Ok(check(ptr.cast::<Handle<K::Body>>(), K::TAG, name, false)?.body()) }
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
        let handle = live(ptr.cast_const().cast::<Handle<K::Body>>(), K::TAG)?;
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
    unsafe {
        Ok(check(
            ptr.cast_const().cast::<Handle<K::Body>>(),
            K::TAG,
            name,
            false,
        )?
        .body_mut())
    }
}

/// Frees the body of handle `ptr` and marks the header dead; NULL is a no-op. Poisoned
/// handles can be freed.
///
/// # Safety
/// As for [`check`], and nothing else uses the handle during or after the call.
pub(crate) unsafe fn free<K: Kind>(ptr: *mut K, name: &str) -> Result<(), Error> {
    if ptr.is_null() {
        return Ok(());
    }
    // SAFETY: forwarded from the caller.
    let handle = unsafe {
        check(
            ptr.cast_const().cast::<Handle<K::Body>>(),
            K::TAG,
            name,
            true,
        )?
    };
    handle
        .header
        .tag
        .store(K::TAG & !MAGIC | DEAD, Ordering::Release);
    let body = handle.body.swap(std::ptr::null_mut(), Ordering::AcqRel);
    GRAVEYARD
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .push(ptr as usize);
    // SAFETY: the body was made by `Box::into_raw` in `new_handle` and, the tag being
    // dead now, no later call reaches it.
    drop(unsafe { Box::from_raw(body) });
    Ok(())
}

/// A handle pointer kept inside another body (an accessor's grid), with the tag to
/// check it against and the body it had when linked (bodies never move while their
/// handle lives, so a live tag vouches for it; reading it directly saves a dependent
/// load on every accessor call).
pub(crate) struct Link<B> {
    handle: *const Handle<B>,
    tag: u32,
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
        let handle = handle.cast::<Handle<B>>();
        Link {
            handle,
            tag: K::TAG,
            // SAFETY: the caller checked that `handle` is live, so it points to a handle.
            body: unsafe { (*handle).body.load(Ordering::Relaxed) },
        }
    }

    /// Checks the linked handle: alive (else FREED_HANDLE) and not poisoned.
    ///
    /// # Safety
    /// As for [`check`]; headers are never freed, so only the thread rules remain.
    #[inline(always)]
    unsafe fn check<'a>(self) -> Result<&'a Header, Error>
    where
        B: 'a,
    {
        // SAFETY: forwarded from the caller.
        let handle = unsafe { check(self.handle, self.tag, "(linked grid)", false)? };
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
        // SAFETY: forwarded from the caller; the live tag keeps `self.body` allocated.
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
        // aligned, handle; the live tag keeps `self.body` allocated.
        unsafe {
            live_aligned(self.handle, self.tag)?;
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
        // SAFETY: forwarded from the caller; the live tag keeps `self.body` allocated.
        unsafe {
            let header = self.check::<'a>()?;
            Ok(MutGuard {
                header,
                body: &mut *self.body,
            })
        }
    }
}

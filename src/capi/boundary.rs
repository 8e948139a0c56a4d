//! The one boundary every exported function runs inside, and the checked conversions of
//! its pointer arguments.
//!
//! [`boundary`] catches panics and turns errors into status codes plus the thread's last
//! error message. Inside it, a body checks its arguments with the helpers here (NULL,
//! array sizes, UTF-8) and in `handle` (type tag, liveness, poisoning), calls the engine
//! and writes its outputs last, so that outputs are written only on success.

use std::any::Any;
use std::ffi::{CStr, c_char};
use std::marker::PhantomData;
use std::mem::MaybeUninit;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr::NonNull;

use super::error::{
    Error, OXVDB_STATUS_BUFFER_TOO_SMALL, OXVDB_STATUS_INVALID_ARGUMENT, OXVDB_STATUS_NULL_POINTER,
    OXVDB_STATUS_OK, OXVDB_STATUS_PANIC, oxvdb_status, set_last_error,
};

/// What an exported function returns: how a body's success and failure become it.
pub(crate) trait Ret {
    /// What the body yields on success.
    type Value;
    /// The return value for a success.
    fn ok(v: Self::Value) -> Self;
    /// The return value for a failure with `status`.
    fn err(status: oxvdb_status) -> Self;
}

impl Ret for oxvdb_status {
    type Value = ();
    #[inline(always)]
    fn ok((): ()) -> Self {
        OXVDB_STATUS_OK
    }
    #[inline(always)]
    fn err(status: oxvdb_status) -> Self {
        status
    }
}

/// Infallible string getters: a failure (only a panic can cause one) gives "".
impl Ret for *const c_char {
    type Value = *const c_char;
    fn ok(v: *const c_char) -> Self {
        v
    }
    fn err(_status: oxvdb_status) -> Self {
        c"".as_ptr()
    }
}

/// Runs the body of an exported function: a panic becomes `OXVDB_STATUS_PANIC`, an
/// error its status; both leave their message as the thread's last error.
#[inline(always)]
pub(crate) fn boundary<R: Ret>(body: impl FnOnce() -> Result<R::Value, Error>) -> R {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(v)) => R::ok(v),
        Ok(Err(e)) => fail(e),
        Err(payload) => fail(Error::new(
            OXVDB_STATUS_PANIC,
            format!("internal error (panic): {}", panic_message(&*payload)),
        )),
    }
}

#[cold]
#[inline(never)]
fn fail<R: Ret>(e: Error) -> R {
    set_last_error(&e.message);
    R::err(e.status)
}

fn panic_message(payload: &(dyn Any + Send)) -> &str {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s
    } else {
        "unknown panic payload"
    }
}

#[cold]
#[inline(never)]
pub(crate) fn null(name: &str) -> Error {
    Error::new(
        OXVDB_STATUS_NULL_POINTER,
        format!("argument `{name}` is NULL"),
    )
}

/// A checked, non-NULL output pointer; written once, at the end of a successful call.
pub(crate) struct Out<'a, T> {
    ptr: NonNull<T>,
    _life: PhantomData<&'a mut T>,
}

impl<'a, T> Out<'a, T> {
    /// Checks `ptr` for NULL.
    ///
    /// # Safety
    /// `ptr` is NULL or valid for writing one `T` (it may be uninitialized) for `'a`.
    #[inline(always)]
    pub(crate) unsafe fn new(ptr: *mut T, name: &str) -> Result<Self, Error> {
        match NonNull::new(ptr) {
            Some(ptr) => Ok(Out {
                ptr,
                _life: PhantomData,
            }),
            None => Err(null(name)),
        }
    }

    /// Writes the output.
    #[inline(always)]
    pub(crate) fn write(self, v: T) {
        // SAFETY: non-NULL and valid for writes by the contract of `new`.
        unsafe { self.ptr.as_ptr().write(v) }
    }
}

/// A checked input array of `n` elements (`ptr` may be NULL when `n == 0`).
///
/// # Safety
/// `ptr` is NULL or points to `n` initialized elements that stay unchanged for `'a`.
#[inline]
pub(crate) unsafe fn slice<'a, T>(ptr: *const T, n: usize, name: &str) -> Result<&'a [T], Error> {
    if n == 0 {
        return Ok(&[]);
    }
    check_len::<T>(n, name)?;
    if ptr.is_null() {
        return Err(null(name));
    }
    // SAFETY: non-NULL, `n` elements whose byte size fits `isize` (checked), valid and
    // unchanged for 'a by the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// A checked output array of `n` elements (`ptr` may be NULL when `n == 0`).
///
/// # Safety
/// `ptr` is NULL or valid for writing `n` elements, used by nothing else for `'a`.
#[inline]
pub(crate) unsafe fn slice_out<'a, T>(
    ptr: *mut T,
    n: usize,
    name: &str,
) -> Result<&'a mut [MaybeUninit<T>], Error> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_len::<T>(n, name)?;
    if ptr.is_null() {
        return Err(null(name));
    }
    // SAFETY: non-NULL, `n` elements whose byte size fits `isize` (checked), writable
    // and unaliased for 'a by the caller's contract; `MaybeUninit` admits any contents.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr.cast(), n) })
}

fn check_len<T>(n: usize, name: &str) -> Result<(), Error> {
    if n.checked_mul(size_of::<T>().max(1))
        .is_none_or(|b| b > isize::MAX as usize)
    {
        return Err(Error::new(
            OXVDB_STATUS_INVALID_ARGUMENT,
            format!("argument `{name}`: {n} elements do not fit in memory"),
        ));
    }
    Ok(())
}

/// A checked input structure passed by pointer.
///
/// # Safety
/// `ptr` is NULL or points to an initialized `T` that stays unchanged for `'a`.
#[inline]
pub(crate) unsafe fn input<'a, T>(ptr: *const T, name: &str) -> Result<&'a T, Error> {
    // SAFETY: the caller's contract; `as_ref` handles NULL.
    unsafe { ptr.as_ref() }.ok_or_else(|| null(name))
}

/// A checked NUL-terminated UTF-8 string argument.
///
/// # Safety
/// `ptr` is NULL or points to a NUL-terminated string that stays unchanged for `'a`.
pub(crate) unsafe fn utf8<'a>(ptr: *const c_char, name: &str) -> Result<&'a str, Error> {
    if ptr.is_null() {
        return Err(null(name));
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    let s = unsafe { CStr::from_ptr(ptr) };
    s.to_str().map_err(|_| {
        Error::new(
            OXVDB_STATUS_INVALID_ARGUMENT,
            format!("argument `{name}` is not valid UTF-8"),
        )
    })
}

/// Copies `s` into the caller's buffer of `capacity` bytes, NUL-terminated, and its
/// length (without the NUL) into `*len_out`. `capacity == 0` only reports the length
/// (`buf` may then be NULL); a buffer that is too small fails with
/// `OXVDB_STATUS_BUFFER_TOO_SMALL` and writes nothing.
///
/// # Safety
/// `buf` is NULL or valid for writing `capacity` bytes; `len_out` is NULL or valid.
pub(crate) unsafe fn copy_str(
    s: &str,
    buf: *mut c_char,
    capacity: usize,
    len_out: *mut usize,
) -> Result<(), Error> {
    // SAFETY: forwarded from the caller.
    let len = unsafe { Out::new(len_out, "len_out")? };
    if capacity > 0 {
        if capacity <= s.len() {
            return Err(Error::new(
                OXVDB_STATUS_BUFFER_TOO_SMALL,
                format!(
                    "a buffer of {capacity} bytes cannot hold {} bytes and the NUL",
                    s.len()
                ),
            ));
        }
        // SAFETY: forwarded from the caller.
        let dst = unsafe { slice_out(buf.cast::<u8>(), capacity, "buf")? };
        for (d, b) in dst.iter_mut().zip(s.bytes().chain([0])) {
            d.write(b);
        }
    }
    len.write(s.len());
    Ok(())
}

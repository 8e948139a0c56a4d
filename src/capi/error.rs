//! Status codes, the error type of the C layer, and the thread-local last-error message.

use std::cell::RefCell;
use std::ffi::{CString, c_char};

use crate::io::{FileError, FileErrorKind};
use crate::math::TransformError;
use crate::tree::TreeError;

use super::boundary::boundary;

/// The result of every fallible function. The numeric values are fixed forever;
/// new codes are only ever appended. `oxvdb_last_error_message()` tells the detail.
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_status {
    /// Success.
    OXVDB_STATUS_OK = 0,
    /// A required pointer argument was NULL.
    OXVDB_STATUS_NULL_POINTER = 1,
    /// The pointer is not an oxvdb handle (its tag is unknown).
    OXVDB_STATUS_INVALID_HANDLE = 2,
    /// The handle is of another type than the function takes (e.g. a double grid passed
    /// as a float grid, or an accessor passed as a grid).
    OXVDB_STATUS_WRONG_HANDLE_TYPE = 3,
    /// The handle (or the grid an accessor, iterator or cursor reads) was freed.
    OXVDB_STATUS_FREED_HANDLE = 4,
    /// An earlier call panicked while changing this handle; only `_free` works on it.
    OXVDB_STATUS_POISONED = 5,
    /// The call panicked (an internal error); nothing was returned.
    OXVDB_STATUS_PANIC = 6,
    /// An enum argument is outside its declared values.
    OXVDB_STATUS_INVALID_ENUM = 7,
    /// Another argument is invalid (a string that is not UTF-8, an array too large).
    OXVDB_STATUS_INVALID_ARGUMENT = 8,
    /// A bounding box with `min` above `max` on some axis.
    OXVDB_STATUS_BAD_BBOX = 9,
    /// A bounding box spanning more root-level regions than one operation may touch.
    OXVDB_STATUS_BBOX_TOO_LARGE = 10,
    /// A tree level above the root (valid: 0 = voxel or leaf, 1, 2, 3 = root).
    OXVDB_STATUS_BAD_LEVEL = 11,
    /// A transform that is not invertible or not finite.
    OXVDB_STATUS_SINGULAR_TRANSFORM = 12,
    /// No metadata under that key, or no grid of that name in the file.
    OXVDB_STATUS_NOT_FOUND = 13,
    /// The metadata under that key, or the grid read from a file, has another type.
    OXVDB_STATUS_TYPE_MISMATCH = 14,
    /// The grid was changed after this iterator or cursor was made; make a new one.
    OXVDB_STATUS_STALE = 15,
    /// An index past the end.
    OXVDB_STATUS_OUT_OF_RANGE = 16,
    /// A caller's string buffer is too small for the string and its NUL.
    OXVDB_STATUS_BUFFER_TOO_SMALL = 17,
    /// The operating system failed to open, read, write or rename a file (a missing
    /// file, a missing directory, no permission, a full disk).
    OXVDB_STATUS_IO = 18,
    /// The file is not a VDB file, is truncated, or its data is inconsistent.
    OXVDB_STATUS_CORRUPT_FILE = 19,
    /// A valid VDB file with something this library does not read: a format version
    /// outside 222 to 225, a grid type other than the seven value types in a [5,4,3]
    /// tree, a non-linear transform, an unknown codec.
    OXVDB_STATUS_UNSUPPORTED = 20,
}

pub(crate) use oxvdb_status::*;

impl oxvdb_status {
    /// Every status, in numeric order.
    pub(crate) const ALL: [oxvdb_status; 21] = [
        OXVDB_STATUS_OK,
        OXVDB_STATUS_NULL_POINTER,
        OXVDB_STATUS_INVALID_HANDLE,
        OXVDB_STATUS_WRONG_HANDLE_TYPE,
        OXVDB_STATUS_FREED_HANDLE,
        OXVDB_STATUS_POISONED,
        OXVDB_STATUS_PANIC,
        OXVDB_STATUS_INVALID_ENUM,
        OXVDB_STATUS_INVALID_ARGUMENT,
        OXVDB_STATUS_BAD_BBOX,
        OXVDB_STATUS_BBOX_TOO_LARGE,
        OXVDB_STATUS_BAD_LEVEL,
        OXVDB_STATUS_SINGULAR_TRANSFORM,
        OXVDB_STATUS_NOT_FOUND,
        OXVDB_STATUS_TYPE_MISMATCH,
        OXVDB_STATUS_STALE,
        OXVDB_STATUS_OUT_OF_RANGE,
        OXVDB_STATUS_BUFFER_TOO_SMALL,
        OXVDB_STATUS_IO,
        OXVDB_STATUS_CORRUPT_FILE,
        OXVDB_STATUS_UNSUPPORTED,
    ];

    /// The constant's name as a NUL-terminated string.
    fn name(self) -> &'static std::ffi::CStr {
        match self {
            OXVDB_STATUS_OK => c"OXVDB_STATUS_OK",
            OXVDB_STATUS_NULL_POINTER => c"OXVDB_STATUS_NULL_POINTER",
            OXVDB_STATUS_INVALID_HANDLE => c"OXVDB_STATUS_INVALID_HANDLE",
            OXVDB_STATUS_WRONG_HANDLE_TYPE => c"OXVDB_STATUS_WRONG_HANDLE_TYPE",
            OXVDB_STATUS_FREED_HANDLE => c"OXVDB_STATUS_FREED_HANDLE",
            OXVDB_STATUS_POISONED => c"OXVDB_STATUS_POISONED",
            OXVDB_STATUS_PANIC => c"OXVDB_STATUS_PANIC",
            OXVDB_STATUS_INVALID_ENUM => c"OXVDB_STATUS_INVALID_ENUM",
            OXVDB_STATUS_INVALID_ARGUMENT => c"OXVDB_STATUS_INVALID_ARGUMENT",
            OXVDB_STATUS_BAD_BBOX => c"OXVDB_STATUS_BAD_BBOX",
            OXVDB_STATUS_BBOX_TOO_LARGE => c"OXVDB_STATUS_BBOX_TOO_LARGE",
            OXVDB_STATUS_BAD_LEVEL => c"OXVDB_STATUS_BAD_LEVEL",
            OXVDB_STATUS_SINGULAR_TRANSFORM => c"OXVDB_STATUS_SINGULAR_TRANSFORM",
            OXVDB_STATUS_NOT_FOUND => c"OXVDB_STATUS_NOT_FOUND",
            OXVDB_STATUS_TYPE_MISMATCH => c"OXVDB_STATUS_TYPE_MISMATCH",
            OXVDB_STATUS_STALE => c"OXVDB_STATUS_STALE",
            OXVDB_STATUS_OUT_OF_RANGE => c"OXVDB_STATUS_OUT_OF_RANGE",
            OXVDB_STATUS_BUFFER_TOO_SMALL => c"OXVDB_STATUS_BUFFER_TOO_SMALL",
            OXVDB_STATUS_IO => c"OXVDB_STATUS_IO",
            OXVDB_STATUS_CORRUPT_FILE => c"OXVDB_STATUS_CORRUPT_FILE",
            OXVDB_STATUS_UNSUPPORTED => c"OXVDB_STATUS_UNSUPPORTED",
        }
    }
}

/// A failed call: the status it returns and the message it leaves behind.
#[derive(Debug)]
pub(crate) struct Error {
    pub(crate) status: oxvdb_status,
    pub(crate) message: String,
}

impl Error {
    pub(crate) fn new(status: oxvdb_status, message: impl Into<String>) -> Error {
        Error {
            status,
            message: message.into(),
        }
    }
}

/// The engine value the C enum value `raw` stands for in `table` (pairs of C value and
/// engine value), or OXVDB_STATUS_INVALID_ENUM: "`what` `raw` is not `expected`"
/// (`expected` names the C enum and its values).
pub(crate) fn enum_arg<E: Copy>(
    raw: u32,
    table: &[(u32, E)],
    what: &str,
    expected: &str,
) -> Result<E, Error> {
    table
        .iter()
        .find(|(c, _)| *c == raw)
        .map(|(_, e)| *e)
        .ok_or_else(|| {
            Error::new(
                OXVDB_STATUS_INVALID_ENUM,
                format!("{what} {raw} is not {expected}"),
            )
        })
}

impl From<TreeError> for Error {
    fn from(e: TreeError) -> Error {
        let status = match e {
            TreeError::BadLevel { .. } => OXVDB_STATUS_BAD_LEVEL,
            TreeError::EmptyBBox => OXVDB_STATUS_BAD_BBOX,
            TreeError::BBoxTooLarge { .. } => OXVDB_STATUS_BBOX_TOO_LARGE,
        };
        Error::new(status, e.to_string())
    }
}

impl From<TransformError> for Error {
    fn from(e: TransformError) -> Error {
        Error::new(OXVDB_STATUS_SINGULAR_TRANSFORM, e.to_string())
    }
}

impl From<FileError> for Error {
    fn from(e: FileError) -> Error {
        let status = match e.kind() {
            FileErrorKind::Io => OXVDB_STATUS_IO,
            FileErrorKind::NotVdb | FileErrorKind::Truncated | FileErrorKind::Corrupt => {
                OXVDB_STATUS_CORRUPT_FILE
            }
            FileErrorKind::UnsupportedVersion | FileErrorKind::Unsupported => {
                OXVDB_STATUS_UNSUPPORTED
            }
            FileErrorKind::GridNotFound => OXVDB_STATUS_NOT_FOUND,
            FileErrorKind::TypeMismatch => OXVDB_STATUS_TYPE_MISMATCH,
            FileErrorKind::InvalidArgument => OXVDB_STATUS_INVALID_ARGUMENT,
        };
        Error::new(status, e.to_string())
    }
}

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

/// Records `message` as this thread's last error.
pub(crate) fn set_last_error(message: &str) {
    let c = CString::new(message.replace('\0', "\\0")).unwrap_or_default();
    LAST_ERROR.with(|e| *e.borrow_mut() = c);
}

/// The message of the most recent failed call on the calling thread ("" if none failed
/// yet). Successful calls leave it unchanged.
///
/// Ownership: the string belongs to the library; do not free it.
/// Valid: until the next failing oxvdb call on this thread, or the thread's exit.
/// Threads: each thread has its own message; may be called from any thread.
#[unsafe(no_mangle)]
pub extern "C" fn oxvdb_last_error_message() -> *const c_char {
    boundary(|| Ok(LAST_ERROR.with(|e| e.borrow().as_ptr())))
}

/// The name of a status constant ("OXVDB_STATUS_OK", ...), or "OXVDB_STATUS_UNKNOWN"
/// for a value that is none of them.
///
/// Ownership: a static string; do not free it. Valid: for the life of the program.
/// Threads: may be called from any thread at any time.
#[unsafe(no_mangle)]
pub extern "C" fn oxvdb_status_name(status: u32) -> *const c_char {
    boundary(|| {
        let known = oxvdb_status::ALL.get(status as usize).copied();
        Ok(known
            .map_or(c"OXVDB_STATUS_UNKNOWN", oxvdb_status::name)
            .as_ptr())
    })
}

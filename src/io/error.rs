//! Why reading or writing a `.vdb` file failed.

use std::fmt;

/// A failure to read or write a `.vdb` file. Every malformed input is reported as one of
/// these (never a panic), with the byte offset in the file where it was found.
#[derive(Debug)]
pub enum FileError {
    /// The operating system failed to read, write or seek.
    Io(std::io::Error),
    /// The file does not start with the VDB magic number.
    NotVdb,
    /// The file format version is outside the supported range (222 to 225).
    UnsupportedVersion(u32),
    /// The data ends before `what` is complete.
    Truncated {
        /// What was being read.
        what: &'static str,
        /// Byte offset in the file where it started.
        offset: u64,
    },
    /// The data is inconsistent: a bad count, offset, key, size or compressed chunk.
    Corrupt {
        /// What is wrong.
        what: String,
        /// Byte offset in the file where it was found.
        offset: u64,
    },
    /// A grid, map or codec this library does not read.
    Unsupported(String),
    /// No grid of that name or index in the file.
    GridNotFound(String),
    /// The grid holds another value type than the one asked for.
    TypeMismatch {
        /// The value type asked for.
        expected: &'static str,
        /// The grid's value type.
        found: String,
    },
    /// A write request that cannot be carried out (an instance of a missing grid, a
    /// grid name or metadata that cannot be stored, ...).
    InvalidArgument(String),
}

/// The class of a [`FileError`], for callers that map errors to codes (a C API).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum FileErrorKind {
    /// [`FileError::Io`].
    Io,
    /// [`FileError::NotVdb`].
    NotVdb,
    /// [`FileError::UnsupportedVersion`].
    UnsupportedVersion,
    /// [`FileError::Truncated`].
    Truncated,
    /// [`FileError::Corrupt`].
    Corrupt,
    /// [`FileError::Unsupported`].
    Unsupported,
    /// [`FileError::GridNotFound`].
    GridNotFound,
    /// [`FileError::TypeMismatch`].
    TypeMismatch,
    /// [`FileError::InvalidArgument`].
    InvalidArgument,
}

impl FileError {
    /// The class of the error.
    pub fn kind(&self) -> FileErrorKind {
        match self {
            FileError::Io(_) => FileErrorKind::Io,
            FileError::NotVdb => FileErrorKind::NotVdb,
            FileError::UnsupportedVersion(_) => FileErrorKind::UnsupportedVersion,
            FileError::Truncated { .. } => FileErrorKind::Truncated,
            FileError::Corrupt { .. } => FileErrorKind::Corrupt,
            FileError::Unsupported(_) => FileErrorKind::Unsupported,
            FileError::GridNotFound(_) => FileErrorKind::GridNotFound,
            FileError::TypeMismatch { .. } => FileErrorKind::TypeMismatch,
            FileError::InvalidArgument(_) => FileErrorKind::InvalidArgument,
        }
    }

    pub(crate) fn corrupt(what: impl Into<String>, offset: u64) -> Self {
        FileError::Corrupt {
            what: what.into(),
            offset,
        }
    }
}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FileError::Io(e) => write!(f, "I/O error: {e}"),
            FileError::NotVdb => f.write_str("not a VDB file (bad magic number)"),
            FileError::UnsupportedVersion(v) => write!(
                f,
                "unsupported VDB file format version {v} (supported: 222 to 225)"
            ),
            FileError::Truncated { what, offset } => {
                write!(
                    f,
                    "file is truncated: {what} at byte {offset} is incomplete"
                )
            }
            FileError::Corrupt { what, offset } => {
                write!(f, "corrupt VDB file at byte {offset}: {what}")
            }
            FileError::Unsupported(what) => write!(f, "unsupported: {what}"),
            FileError::GridNotFound(name) => write!(f, "no grid {name} in the file"),
            FileError::TypeMismatch { expected, found } => {
                write!(f, "grid holds {found} values, not {expected}")
            }
            FileError::InvalidArgument(what) => write!(f, "invalid argument: {what}"),
        }
    }
}

impl std::error::Error for FileError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            FileError::Io(e) => Some(e),
            _ => None,
        }
    }
}

impl From<std::io::Error> for FileError {
    fn from(e: std::io::Error) -> Self {
        FileError::Io(e)
    }
}

/// The result of a file operation.
pub type Result<T, E = FileError> = std::result::Result<T, E>;

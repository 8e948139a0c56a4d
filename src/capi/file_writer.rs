//! File writers (`oxvdb_file_writer`): grids and file metadata collected, then written
//! as one `.vdb` file (OpenVDB's `io::File::write(grids, metadata)`).

use std::ffi::c_char;

use crate::io::{Compression, FileWriter, GridRef, ValueType, WriteOptions};
use crate::tree::{Grid, MetaMap};

use super::boundary::{Out, boundary, utf8};
use super::error::enum_arg;
use super::error::{
    Error, OXVDB_STATUS_INVALID_ARGUMENT, OXVDB_STATUS_NOT_FOUND, OXVDB_STATUS_OUT_OF_RANGE,
    OXVDB_STATUS_TYPE_MISMATCH, oxvdb_status,
};
use super::file::oxvdb_file;
use super::grid::GridBody;
use super::handle::{FILE_WRITER, Link, UNTYPED, body_mut, body_ref, free, new_handle, tag};
use super::metadata::meta_write_api;
use super::types::{CValue, for_each_value_type, oxvdb_vec3d};

/// The codec of a file's value arrays, for `oxvdb_file_writer_write`. Passed as
/// `uint32_t`; other values fail with OXVDB_STATUS_INVALID_ENUM. Every codec is written
/// with OpenVDB's active-mask compression (inactive values are stored only where they
/// cannot be rebuilt; lossless).
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_compression {
    /// Raw values.
    OXVDB_COMPRESSION_NONE = 0,
    /// zlib: small files, slow (OpenVDB's COMPRESS_ZIP).
    OXVDB_COMPRESSION_ZIP = 1,
    /// Blosc with LZ4: fast, nearly as small (OpenVDB's COMPRESS_BLOSC, its default).
    OXVDB_COMPRESSION_BLOSC = 2,
}

fn compression(raw: u32) -> Result<Compression, Error> {
    use oxvdb_compression::*;
    enum_arg(
        raw,
        &[
            (OXVDB_COMPRESSION_NONE as u32, Compression::None),
            (OXVDB_COMPRESSION_ZIP as u32, Compression::Zip),
            (OXVDB_COMPRESSION_BLOSC as u32, Compression::Blosc),
        ],
        "compression",
        "an oxvdb_compression (0, 1 or 2)",
    )
}

/// A file writer: a list of grids and the file's metadata.
///
/// Opaque: made by `oxvdb_file_writer_new`, freed by `oxvdb_file_writer_free`.
pub struct oxvdb_file_writer {
    _opaque: [u8; 0],
}

impl super::handle::Kind for oxvdb_file_writer {
    type Body = WriterBody;
    const TAG: u32 = tag(FILE_WRITER, UNTYPED);
}

/// A grid added to a writer, of any value type.
trait Added {
    /// The grid as the engine's writer takes it, after checking that its handle is
    /// still alive and not poisoned (else FREED_HANDLE / POISONED).
    ///
    /// # Safety
    /// Nothing writes the grid while the result lives (header rule 3).
    unsafe fn grid(&self) -> Result<GridRef<'_>, Error>;
}

impl<T: CValue> Added for Link<GridBody<T>>
where
    for<'a> GridRef<'a>: From<&'a Grid<T>>,
{
    unsafe fn grid(&self) -> Result<GridRef<'_>, Error> {
        // SAFETY: forwarded from the caller; the link checks the handle's tag first.
        Ok(GridRef::from(&unsafe { self.body()? }.grid))
    }
}

/// One grid of a writer: a link to its handle, its value type, and for an instance the
/// index of the grid whose tree it shares.
struct Entry {
    grid: Box<dyn Added>,
    value_type: ValueType,
    parent: Option<usize>,
}

/// What a writer handle owns. The grids are held as links to their handles, not copies:
/// adding a grid costs nothing, `_write` reads each grid as it is at that moment, and a
/// grid freed in between is detected by its handle's tag (headers are never freed)
/// instead of being read after its free.
pub(crate) struct WriterBody {
    grids: Vec<Entry>,
    metadata: MetaMap,
    grid_stats: bool,
}

impl WriterBody {
    /// Adds a grid, as an instance of grid `parent` if given: an earlier grid that is
    /// not an instance itself and holds the same value type.
    fn add(
        &mut self,
        grid: Box<dyn Added>,
        value_type: ValueType,
        parent: Option<usize>,
    ) -> Result<(), Error> {
        if let Some(p) = parent {
            let count = self.grids.len();
            let target = self.grids.get(p).ok_or_else(|| {
                Error::new(
                    OXVDB_STATUS_OUT_OF_RANGE,
                    format!("parent {p}: the writer holds {count} grids"),
                )
            })?;
            if target.parent.is_some() {
                return Err(Error::new(
                    OXVDB_STATUS_INVALID_ARGUMENT,
                    format!("parent {p} is itself an instance"),
                ));
            }
            if target.value_type != value_type {
                return Err(Error::new(
                    OXVDB_STATUS_TYPE_MISMATCH,
                    format!(
                        "parent {p} holds {} values, the instance {value_type}",
                        target.value_type
                    ),
                ));
            }
        }
        self.grids.push(Entry {
            grid,
            value_type,
            parent,
        });
        Ok(())
    }
}

/// Runs `f` on the file metadata of a writer handle, checked, borrowed exclusively.
///
/// # Safety
/// Header rules 1 and 2; nothing else uses the writer meanwhile (rule 3).
unsafe fn writer_meta_mut(
    writer: *mut oxvdb_file_writer,
    f: impl FnOnce(&mut MetaMap) -> Result<(), Error>,
) -> Result<(), Error> {
    // SAFETY: forwarded from the caller.
    f(&mut unsafe { body_mut(writer, "writer")? }.metadata)
}

/// Makes a writer with no grids and no file metadata, adding OpenVDB's statistics
/// metadata to each grid (see `oxvdb_file_writer_set_grid_stats`).
///
/// Ownership: `*writer_out` is a new handle owned by the caller; free it with
/// `oxvdb_file_writer_free`. Threads: may run on any thread.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_writer_new(
    writer_out: *mut *mut oxvdb_file_writer,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rule 1: valid pointers.
        let out = unsafe { Out::new(writer_out, "writer_out")? };
        out.write(new_handle(WriterBody {
            grids: Vec::new(),
            metadata: MetaMap::new(),
            grid_stats: true,
        }));
        Ok(())
    })
}

/// Frees the writer. NULL is a no-op. The grids added to it are not touched.
///
/// Ownership: takes `writer`; the pointer is dead afterwards. Threads: nothing else may
/// use the writer meanwhile or afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_writer_free(writer: *mut oxvdb_file_writer) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2; nothing else uses the writer (documented).
        unsafe { free(writer, "writer") }
    })
}

/// Whether `_write` adds OpenVDB's statistics metadata to each grid (file_bbox_min,
/// file_bbox_max, file_mem_bytes, file_voxel_count, file_compression), as OpenVDB's
/// `setGridStatsMetadataEnabled`. On by default; off, each grid's metadata is written
/// exactly as the grid holds it.
///
/// Ownership: borrows `writer` for the call. Threads: writes `writer`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_writer_set_grid_stats(
    writer: *mut oxvdb_file_writer,
    enabled: bool,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let mut w = unsafe { body_mut(writer, "writer")? };
        w.grid_stats = enabled;
        Ok(())
    })
}

/// Copies every file-level metadata entry of `file` into the writer (replacing entries
/// of the same name), with the types the file stores: how a file is rewritten with its
/// metadata unchanged.
///
/// Ownership: borrows both for the call. Threads: writes `writer`, reads `file`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_writer_meta_copy_from_file(
    writer: *mut oxvdb_file_writer,
    file: *const oxvdb_file,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let (mut w, f) = unsafe { (body_mut(writer, "writer")?, body_ref(file, "file")?) };
        for (key, value) in f.metadata().iter() {
            w.metadata.insert(key, value.clone());
        }
        Ok(())
    })
}

meta_write_api!(
    file_writer,
    (writer: *mut oxvdb_file_writer),
    "`writer`",
    "writes `writer`.",
    writer_meta_mut
);

macro_rules! writer_add_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => { paste::paste! {
        #[doc = concat!(" Adds a grid of ", $what, " to the writer, as the next grid of the")]
        /// file. The writer keeps a reference to `grid`, not a copy (adding costs nothing;
        /// the grid is never changed): each `_write` writes the grid as it is then. Free
        /// the grid only after the last `_write`: a grid freed before fails that `_write`
        /// with OXVDB_STATUS_FREED_HANDLE (never a read of freed memory).
        ///
        /// Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_file_writer_add_grid_ $s>](
            writer: *mut oxvdb_file_writer,
            grid: *const super::grid::[<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut w, g) = unsafe { (body_mut(writer, "writer")?, body_ref(grid, "grid")?) };
                let value_type = GridRef::from(&g.grid).value_type();
                w.add(Box::new(Link::new(grid)), value_type, None)
            })
        }

        #[doc = concat!(" Adds a grid of ", $what, " to the writer as an instance of grid")]
        /// `parent` (its index among the grids added so far, from 0), as the next grid of
        /// the file: OpenVDB's grid instancing. The file stores `grid`'s name, transform
        /// and metadata and, in place of a tree, a reference to `parent`'s, which is
        /// written once: readers (oxvdb's and OpenVDB's) give the instance `parent`'s tree,
        /// and `grid`'s own tree is never read (an empty grid will do). If one of the two
        /// is stored as 16-bit floats and the other is not, the instance is written with a
        /// copy of `parent`'s tree instead, as OpenVDB does. As for
        /// `_add_grid_*`, the writer keeps a reference to `grid`, read at each `_write`.
        /// Fails with OXVDB_STATUS_OUT_OF_RANGE if `parent` is not the index of a grid
        /// added so far, OXVDB_STATUS_INVALID_ARGUMENT if that grid is itself an instance
        /// and OXVDB_STATUS_TYPE_MISMATCH if it holds another value type; nothing is
        /// added then.
        ///
        /// Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_file_writer_add_instance_ $s>](
            writer: *mut oxvdb_file_writer,
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            parent: usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut w, g) = unsafe { (body_mut(writer, "writer")?, body_ref(grid, "grid")?) };
                let value_type = GridRef::from(&g.grid).value_type();
                w.add(Box::new(Link::new(grid)), value_type, Some(parent))
            })
        }
    }};
}

for_each_value_type!(writer_add_api);

/// Writes the grids added so far (in order; repeated names get OpenVDB's unique forms)
/// and the file metadata as a `.vdb` file at `path` (UTF-8), replacing any file there:
/// format version 224, read by OpenVDB 10 and later. `compression` is an
/// `oxvdb_compression`; `half_float` stores every float, double and vec3f grid as 16-bit
/// floats (lossy; other grids keep full precision, and a grid whose
/// "is_saved_as_half_float" metadata is true is stored as 16-bit floats either way, as in
/// OpenVDB). The data goes to a temporary file beside `path`, renamed once complete: on
/// failure `path` is untouched. Fails with OXVDB_STATUS_INVALID_ENUM for a bad
/// `compression`, OXVDB_STATUS_FREED_HANDLE (or OXVDB_STATUS_POISONED) if an added grid
/// was freed (or poisoned), OXVDB_STATUS_IO if the file cannot be written and
/// OXVDB_STATUS_INVALID_ARGUMENT for metadata a file cannot hold; nothing is written then.
/// The writer keeps its grids and metadata: it can write again.
///
/// Ownership: borrows everything for the call. Threads: reads `writer` and every grid
/// added to it (nothing may write them meanwhile).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_writer_write(
    writer: *const oxvdb_file_writer,
    path: *const c_char,
    compression: u32,
    half_float: bool,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let (w, path) = unsafe { (body_ref(writer, "writer")?, utf8(path, "path")?) };
        let options = WriteOptions {
            compression: self::compression(compression)?,
            active_mask: true,
            half: half_float,
            grid_stats: w.grid_stats,
        };
        let mut file = FileWriter::new(options);
        file.set_metadata(w.metadata.clone());
        for (i, e) in w.grids.iter().enumerate() {
            // SAFETY: header rule 3: nothing writes the added grids during the call.
            let grid = unsafe { e.grid.grid() }.map_err(|e| {
                Error::new(
                    e.status,
                    format!("grid {i} added to the writer: {}", e.message),
                )
            })?;
            match e.parent {
                // Checked when the instance was added.
                Some(p) => {
                    file.add_instance(grid, p)?;
                }
                None => {
                    file.add(grid);
                }
            }
        }
        file.write_file(path).map_err(|e| {
            let e = Error::from(e);
            Error::new(e.status, format!("{path}: {}", e.message))
        })
    })
}

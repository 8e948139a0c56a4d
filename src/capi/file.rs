//! `.vdb` files open for reading (`oxvdb_file`, OpenVDB's `io::File`): the grid table,
//! file and grid metadata, grids' active boxes from their topology, and typed reads of
//! whole grids into grid handles.

use std::ffi::c_char;
use std::fs::File;
use std::io::BufReader;
use std::sync::{Mutex, MutexGuard, OnceLock, PoisonError};

use crate::io::{FileError, GridDescriptor, GridInfo, ValueType, VdbReader};
use crate::tree::{Grid, MetaMap, MetaValue};

use super::boundary::{Out, boundary, copy_str, utf8};
use super::error::{
    Error, OXVDB_STATUS_NOT_FOUND, OXVDB_STATUS_OUT_OF_RANGE, OXVDB_STATUS_TYPE_MISMATCH,
    OXVDB_STATUS_UNSUPPORTED, oxvdb_status,
};
use super::grid::GridBody;
use super::handle::{FILE, SUFFIXES, UNTYPED, body_ref, free, new_handle, tag};
use super::metadata::meta_read_api;
use super::types::{CValue, for_each_value_type, oxvdb_bbox, oxvdb_vec3d};

/// The value type of a grid in a file, as `oxvdb_file_grid_type` reports it: the
/// suffix of the `oxvdb_file_read_grid_*` function that reads it.
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_value_type {
    /// `float` (OpenVDB's FloatGrid): read with `oxvdb_file_read_grid_f32`.
    OXVDB_VALUE_TYPE_F32 = 0,
    /// `double` (DoubleGrid): `_f64`.
    OXVDB_VALUE_TYPE_F64 = 1,
    /// `int32` (Int32Grid): `_i32`.
    OXVDB_VALUE_TYPE_I32 = 2,
    /// `int64` (Int64Grid): `_i64`.
    OXVDB_VALUE_TYPE_I64 = 3,
    /// `bool` (BoolGrid): `_bool`.
    OXVDB_VALUE_TYPE_BOOL = 4,
    /// `vec3s` (Vec3SGrid): `_vec3f`.
    OXVDB_VALUE_TYPE_VEC3F = 5,
    /// `mask` (MaskGrid): `_mask`.
    OXVDB_VALUE_TYPE_MASK = 6,
    /// A grid type this library does not read (another value type or tree shape);
    /// it can be listed, and its metadata read, but not the grid.
    OXVDB_VALUE_TYPE_UNSUPPORTED = 7,
}

/// The C value type of a file's value type (`None`: a type oxvdb does not read). For the
/// seven value types it equals `CValue::INDEX` (the test `value_types_match_tags`).
pub(crate) fn value_type(t: Option<ValueType>) -> oxvdb_value_type {
    use oxvdb_value_type::*;
    match t {
        Some(ValueType::Float) => OXVDB_VALUE_TYPE_F32,
        Some(ValueType::Double) => OXVDB_VALUE_TYPE_F64,
        Some(ValueType::Int32) => OXVDB_VALUE_TYPE_I32,
        Some(ValueType::Int64) => OXVDB_VALUE_TYPE_I64,
        Some(ValueType::Bool) => OXVDB_VALUE_TYPE_BOOL,
        Some(ValueType::Vec3s) => OXVDB_VALUE_TYPE_VEC3F,
        Some(ValueType::Mask) => OXVDB_VALUE_TYPE_MASK,
        None => OXVDB_VALUE_TYPE_UNSUPPORTED,
    }
}

/// An open `.vdb` file (OpenVDB's `io::File` after `open()`).
///
/// Opaque: made by `oxvdb_file_open`, freed by `oxvdb_file_free`.
pub struct oxvdb_file {
    _opaque: [u8; 0],
}

impl super::handle::Kind for oxvdb_file {
    type Body = FileBody;
    const TAG: u32 = tag(FILE, UNTYPED);
}

/// What a file handle owns. The grid table and file metadata are read on opening and
/// never change; grid data is read on request through the reader, one call at a time
/// (the lock), so that every call may run on any thread.
pub(crate) struct FileBody {
    /// The path as given, for messages.
    path: String,
    reader: Mutex<VdbReader<BufReader<File>>>,
    metadata: MetaMap,
    grids: Vec<GridDescriptor>,
    /// Each grid's metadata and transform, read the first time they are asked for.
    infos: Vec<OnceLock<GridInfo>>,
}

// Calls on one file may come from several threads at once (the header's thread rule).
const _: fn() = || {
    fn sync<T: Sync>() {}
    sync::<FileBody>();
};

impl FileBody {
    fn open(path: &str) -> Result<FileBody, Error> {
        let reader = VdbReader::open(path).map_err(|e| in_file(path, e))?;
        Ok(FileBody {
            path: path.to_owned(),
            metadata: reader.metadata().clone(),
            grids: reader.grids().to_vec(),
            infos: reader.grids().iter().map(|_| OnceLock::new()).collect(),
            reader: Mutex::new(reader),
        })
    }

    /// The file's metadata.
    pub(crate) fn metadata(&self) -> &MetaMap {
        &self.metadata
    }

    /// The reader. A panic inside an earlier read cannot leave it inconsistent: every
    /// read seeks to where it starts.
    fn reader(&self) -> MutexGuard<'_, VdbReader<BufReader<File>>> {
        self.reader.lock().unwrap_or_else(PoisonError::into_inner)
    }

    fn error(&self, e: FileError) -> Error {
        in_file(&self.path, e)
    }

    /// Grid `index`'s table entry, or `OUT_OF_RANGE`.
    fn descriptor(&self, index: usize) -> Result<&GridDescriptor, Error> {
        self.grids.get(index).ok_or_else(|| {
            Error::new(
                OXVDB_STATUS_OUT_OF_RANGE,
                format!(
                    "grid index {index} is past the last grid of {} ({} grids)",
                    self.path,
                    self.grids.len()
                ),
            )
        })
    }

    /// Grid `index`'s metadata and transform (read once, without the tree).
    fn info(&self, index: usize) -> Result<&GridInfo, Error> {
        self.descriptor(index)?;
        let cell = &self.infos[index];
        if let Some(info) = cell.get() {
            return Ok(info);
        }
        let info = self
            .reader()
            .read_grid_info(index)
            .map_err(|e| self.error(e))?;
        Ok(cell.get_or_init(|| info))
    }

    /// The index of the grid called `name` (see `oxvdb_file_find`).
    fn find(&self, name: &str) -> Option<usize> {
        self.reader().find(name)
    }

    /// Reads grid `index`, which must hold values of type `T`.
    fn read<T: CValue + crate::io::FileValue>(&self, index: usize) -> Result<Grid<T>, Error> {
        let d = self.descriptor(index)?;
        let found = d.value_type;
        if value_type(found) as u32 != T::INDEX {
            let want = T::INDEX as usize;
            return Err(match found {
                Some(t) => Error::new(
                    OXVDB_STATUS_TYPE_MISMATCH,
                    format!(
                        "grid {index} ({:?}) of {} holds {} values, not {}: read it with oxvdb_file_read_grid_{}",
                        d.name,
                        self.path,
                        t,
                        ValueType::ALL[want],
                        SUFFIXES[value_type(found) as usize],
                    ),
                ),
                None => Error::new(
                    OXVDB_STATUS_UNSUPPORTED,
                    format!(
                        "grid {index} ({:?}) of {} is a {}, which oxvdb does not read (asked for {})",
                        d.name,
                        self.path,
                        d.tree_type,
                        ValueType::ALL[want]
                    ),
                ),
            });
        }
        self.reader()
            .read_grid_as::<T>(index)
            .map_err(|e| self.error(e))
    }
}

/// A file error, its message prefixed with the file's path.
fn in_file(path: &str, e: FileError) -> Error {
    let e = Error::from(e);
    Error::new(e.status, format!("{path}: {}", e.message))
}

/// The file metadata of a file handle, checked.
///
/// # Safety
/// Header rules 1 and 2.
unsafe fn file_meta<'a>(file: *const oxvdb_file) -> Result<&'a MetaMap, Error> {
    // SAFETY: forwarded from the caller.
    Ok(unsafe { body_ref(file, "file")? }.metadata())
}

/// The metadata of grid `index` of a file handle, checked (read without the tree).
///
/// # Safety
/// Header rules 1 and 2.
unsafe fn grid_meta<'a>(file: *const oxvdb_file, index: usize) -> Result<&'a MetaMap, Error> {
    // SAFETY: forwarded from the caller.
    Ok(&unsafe { body_ref(file, "file")? }.info(index)?.metadata)
}

/// Opens the `.vdb` file at `path` (UTF-8) and reads its header, file metadata and grid
/// table; grids are read on request. Fails with OXVDB_STATUS_IO if the file cannot be
/// opened or read (the message says why, e.g. that it does not exist),
/// OXVDB_STATUS_CORRUPT_FILE if it is not a VDB file or its table is damaged, and
/// OXVDB_STATUS_UNSUPPORTED for format versions outside 222 to 225.
///
/// The `oxvdb_file_grid_*` and `oxvdb_file_read_grid_*` functions take a grid index,
/// 0 .. count-1 in file order, and fail with OXVDB_STATUS_OUT_OF_RANGE past it. The
/// `oxvdb_file_grid_meta_*` functions read a grid's metadata without its tree (once per
/// grid; later calls reuse it), as OpenVDB's `readGridMetadata`.
///
/// Ownership: `*file_out` is a new handle owned by the caller; free it with
/// `oxvdb_file_free`. The file stays open until then. Threads: may run on any thread;
/// every call on a file handle but `_free` may run concurrently with others on it (grid
/// data reads take turns).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_open(
    path: *const c_char,
    file_out: *mut *mut oxvdb_file,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rule 1: valid pointers.
        let (path, out) = unsafe { (utf8(path, "path")?, Out::new(file_out, "file_out")?) };
        out.write(new_handle(FileBody::open(path)?));
        Ok(())
    })
}

/// Closes the file and frees the handle. NULL is a no-op. Grids read from the file are
/// independent of it and stay valid.
///
/// Ownership: takes `file`; the pointer is dead afterwards. Threads: nothing else may use
/// the file meanwhile or afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_free(file: *mut oxvdb_file) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2; nothing else uses the file (documented).
        unsafe { free(file, "file") }
    })
}

/// Number of grids in the file.
///
/// Ownership: borrows `file` for the call. Threads: reads `file`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_grid_count(
    file: *const oxvdb_file,
    count_out: *mut usize,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let (f, out) = unsafe { (body_ref(file, "file")?, Out::new(count_out, "count_out")?) };
        out.write(f.grids.len());
        Ok(())
    })
}

/// The index of the grid called `name` (UTF-8): the first grid of that name, or, where
/// names repeat, OpenVDB's unique form `name[1]` for the second, `name[2]` for the
/// third... `*found_out` tells whether there is one; `*index_out` is written only then.
///
/// Ownership: borrows everything for the call. Threads: reads `file`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_find(
    file: *const oxvdb_file,
    name: *const c_char,
    index_out: *mut usize,
    found_out: *mut bool,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let (f, name, out, found) = unsafe {
            (
                body_ref(file, "file")?,
                utf8(name, "name")?,
                Out::new(index_out, "index_out")?,
                Out::new(found_out, "found_out")?,
            )
        };
        let index = f.find(name);
        found.write(index.is_some());
        if let Some(i) = index {
            out.write(i);
        }
        Ok(())
    })
}

/// Copies the name of grid `index` (0 .. count-1, in file order) into `buf` (see
/// "Strings out" in the conventions); a larger index fails with OXVDB_STATUS_OUT_OF_RANGE.
/// Several grids may have one name (and a name may be empty).
///
/// Ownership: borrows everything for the call; `buf` stays the caller's.
/// Threads: reads `file`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_grid_name(
    file: *const oxvdb_file,
    index: usize,
    buf: *mut c_char,
    capacity: usize,
    len_out: *mut usize,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let f = unsafe { body_ref(file, "file")? };
        let d = f.descriptor(index)?;
        // SAFETY: header rule 1: `buf` holds `capacity` bytes, `len_out` is valid.
        unsafe { copy_str(&d.name, buf, capacity, len_out) }
    })
}

/// The value type of grid `index` (an `oxvdb_value_type`; OXVDB_VALUE_TYPE_UNSUPPORTED
/// for a grid this library does not read); a larger index fails with
/// OXVDB_STATUS_OUT_OF_RANGE.
///
/// Ownership: borrows `file` for the call. Threads: reads `file`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_grid_type(
    file: *const oxvdb_file,
    index: usize,
    type_out: *mut u32,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let (f, out) = unsafe { (body_ref(file, "file")?, Out::new(type_out, "type_out")?) };
        let d = f.descriptor(index)?;
        out.write(value_type(d.value_type) as u32);
        Ok(())
    })
}

/// Copies the value type name of grid `index` into `buf` (see "Strings out"): OpenVDB's
/// name ("float", "double", "int32", "int64", "bool", "vec3s" or "mask"), or for a grid
/// this library does not read, its tree type as stored (e.g. "Tree_vec3d_5_4_3").
///
/// Ownership: borrows everything for the call; `buf` stays the caller's.
/// Threads: reads `file`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_grid_type_name(
    file: *const oxvdb_file,
    index: usize,
    buf: *mut c_char,
    capacity: usize,
    len_out: *mut usize,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let f = unsafe { body_ref(file, "file")? };
        let d = f.descriptor(index)?;
        let name = d.value_type.map_or(d.tree_type.as_str(), ValueType::name);
        // SAFETY: header rule 1: `buf` holds `capacity` bytes, `len_out` is valid.
        unsafe { copy_str(name, buf, capacity, len_out) }
    })
}

/// The smallest box holding every active voxel and tile of grid `index`, read from the
/// grid's topology only (its leaf values are not read or decompressed).
/// `*found_out` tells whether anything is active; `*bbox_out` is written only then.
/// A larger index fails with OXVDB_STATUS_OUT_OF_RANGE, a damaged grid with
/// OXVDB_STATUS_CORRUPT_FILE, a grid type this library does not read with
/// OXVDB_STATUS_UNSUPPORTED.
///
/// Ownership: borrows `file` for the call. Threads: reads `file`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_file_grid_active_bbox(
    file: *const oxvdb_file,
    index: usize,
    bbox_out: *mut oxvdb_bbox,
    found_out: *mut bool,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2: valid pointers, handles checked.
        let (f, out, found) = unsafe {
            (
                body_ref(file, "file")?,
                Out::new(bbox_out, "bbox_out")?,
                Out::new(found_out, "found_out")?,
            )
        };
        f.descriptor(index)?;
        let topology = f
            .reader()
            .read_grid_topology(index)
            .map_err(|e| f.error(e))?;
        let bbox = topology.as_ref().active_bbox();
        found.write(bbox.is_some());
        if let Some(b) = bbox {
            out.write(b.into());
        }
        Ok(())
    })
}

meta_read_api!(file, (file: *const oxvdb_file), "`file`", " of the file", file_meta);
meta_read_api!(
    file_grid,
    (file: *const oxvdb_file, index: usize),
    "`file`",
    " of grid `index`",
    grid_meta
);

macro_rules! file_read_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => { paste::paste! {
        #[doc = concat!(" Reads grid `index` of the file, which must hold ", $what, ",")]
        /// into a new grid handle: tree (values, states, tiles), transform, name and
        /// metadata, as OpenVDB reads it (16-bit floats are widened). A larger index fails
        /// with OXVDB_STATUS_OUT_OF_RANGE, a grid of another value type with
        /// OXVDB_STATUS_TYPE_MISMATCH (the message names the function that reads it, see
        /// `oxvdb_file_grid_type`), a grid type this library does not read with
        /// OXVDB_STATUS_UNSUPPORTED, damaged data with OXVDB_STATUS_CORRUPT_FILE and a
        /// failing read with OXVDB_STATUS_IO.
        ///
        /// Ownership: `*grid_out` is a new handle owned by the caller, independent of the
        /// file; free it with its `_free`. Threads: reads `file`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_file_read_grid_ $s>](
            file: *const oxvdb_file,
            index: usize,
            grid_out: *mut *mut super::grid::[<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (f, out) = unsafe { (body_ref(file, "file")?, Out::new(grid_out, "grid_out")?) };
                let grid = f.read::<$t>(index)?;
                out.write(new_handle(GridBody::from_grid(grid)));
                Ok(())
            })
        }

        #[doc = concat!(" Reads the grid called `name` (UTF-8, found as by `oxvdb_file_find`) as `oxvdb_file_read_grid_", stringify!($s), "`")]
        /// reads it by index; no such grid fails with OXVDB_STATUS_NOT_FOUND.
        ///
        /// Ownership: `*grid_out` is a new handle owned by the caller, independent of the
        /// file; free it with its `_free`. Threads: reads `file`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_file_read_grid_ $s _by_name>](
            file: *const oxvdb_file,
            name: *const c_char,
            grid_out: *mut *mut super::grid::[<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (f, name, out) = unsafe {
                    (body_ref(file, "file")?, utf8(name, "name")?, Out::new(grid_out, "grid_out")?)
                };
                let index = f.find(name).ok_or_else(|| Error::new(
                    OXVDB_STATUS_NOT_FOUND,
                    format!("no grid {name:?} in {}", f.path),
                ))?;
                let grid = f.read::<$t>(index)?;
                out.write(new_handle(GridBody::from_grid(grid)));
                Ok(())
            })
        }
    }};
}

for_each_value_type!(file_read_api);

//! Metadata: typed values by UTF-8 name, as OpenVDB's `MetaMap`; what `.vdb` files
//! carry. The `_meta_*` functions of every receiver (grids here; files, grids in a file
//! and file writers in `file.rs` and `file_writer.rs`) are stamped by the two macros
//! below, over one function per receiver that checks its handle and yields its map.

use std::ffi::c_char;

use glam::DVec3;

use crate::tree::{MetaMap, MetaValue};

use super::boundary::{Out, boundary, copy_str, utf8};
use super::error::{
    Error, OXVDB_STATUS_NOT_FOUND, OXVDB_STATUS_OUT_OF_RANGE, OXVDB_STATUS_TYPE_MISMATCH,
    oxvdb_status,
};
use super::handle::{body_mut, body_ref};
use super::types::{for_each_value_type, oxvdb_vec3d};

/// The type of a stored metadata value, as `_meta_type` reports it. The getters widen:
/// `_meta_get_int64` also reads INT32 values, `_meta_get_double` FLOAT values,
/// `_meta_get_vec3d` VEC3S and VEC3I values.
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_meta_type {
    /// A UTF-8 string.
    OXVDB_META_TYPE_STRING = 0,
    /// A signed 64-bit integer.
    OXVDB_META_TYPE_INT64 = 1,
    /// A double.
    OXVDB_META_TYPE_DOUBLE = 2,
    /// A bool.
    OXVDB_META_TYPE_BOOL = 3,
    /// Three doubles.
    OXVDB_META_TYPE_VEC3D = 4,
    /// A signed 32-bit integer (from a file).
    OXVDB_META_TYPE_INT32 = 5,
    /// A float (from a file).
    OXVDB_META_TYPE_FLOAT = 6,
    /// Three 32-bit integers (from a file).
    OXVDB_META_TYPE_VEC3I = 7,
    /// Three floats (from a file).
    OXVDB_META_TYPE_VEC3S = 8,
    /// A type oxvdb does not interpret (from a file): kept, not readable through the C API.
    OXVDB_META_TYPE_OTHER = 9,
}

pub(crate) fn meta_type(v: &MetaValue) -> oxvdb_meta_type {
    use oxvdb_meta_type::*;
    match v {
        MetaValue::String(_) => OXVDB_META_TYPE_STRING,
        MetaValue::Int64(_) => OXVDB_META_TYPE_INT64,
        MetaValue::Double(_) => OXVDB_META_TYPE_DOUBLE,
        MetaValue::Bool(_) => OXVDB_META_TYPE_BOOL,
        MetaValue::Vec3d(_) => OXVDB_META_TYPE_VEC3D,
        MetaValue::Int32(_) => OXVDB_META_TYPE_INT32,
        MetaValue::Float(_) => OXVDB_META_TYPE_FLOAT,
        MetaValue::Vec3i(_) => OXVDB_META_TYPE_VEC3I,
        MetaValue::Vec3s(_) => OXVDB_META_TYPE_VEC3S,
        MetaValue::Unknown { .. } => OXVDB_META_TYPE_OTHER,
    }
}

/// The value named `key`, or `NOT_FOUND`.
pub(crate) fn get<'a>(meta: &'a MetaMap, key: &str) -> Result<&'a MetaValue, Error> {
    meta.get(key)
        .ok_or_else(|| Error::new(OXVDB_STATUS_NOT_FOUND, format!("no metadata \"{key}\"")))
}

/// The value named `key` read as a C type by `read`, or `NOT_FOUND` / `TYPE_MISMATCH`.
pub(crate) fn typed<'a, V>(
    meta: &'a MetaMap,
    key: &str,
    want: &str,
    read: impl Fn(&'a MetaValue) -> Option<V>,
) -> Result<V, Error> {
    let value = get(meta, key)?;
    read(value).ok_or_else(|| {
        Error::new(
            OXVDB_STATUS_TYPE_MISMATCH,
            format!(
                "metadata \"{key}\" is of type {}, not {want}",
                value.type_name()
            ),
        )
    })
}

pub(crate) fn as_vec3d(v: &MetaValue) -> Option<oxvdb_vec3d> {
    match v {
        MetaValue::Vec3d(d) => Some((*d).into()),
        MetaValue::Vec3s(s) => Some(s.as_dvec3().into()),
        MetaValue::Vec3i(i) => Some(i.as_dvec3().into()),
        _ => None,
    }
}

/// A C metadata value argument.
pub(crate) trait MetaInput {
    /// The value to store.
    ///
    /// # Safety
    /// For strings: NULL or a NUL-terminated string (header rule 1).
    unsafe fn into_meta(self) -> Result<MetaValue, Error>;
}

impl MetaInput for *const c_char {
    unsafe fn into_meta(self) -> Result<MetaValue, Error> {
        // SAFETY: forwarded from the caller.
        Ok(MetaValue::String(
            unsafe { utf8(self, "value")? }.to_owned(),
        ))
    }
}

impl MetaInput for oxvdb_vec3d {
    unsafe fn into_meta(self) -> Result<MetaValue, Error> {
        Ok(MetaValue::Vec3d(DVec3::from(self)))
    }
}

macro_rules! meta_input {
    ($c:ty) => {
        impl MetaInput for $c {
            unsafe fn into_meta(self) -> Result<MetaValue, Error> {
                Ok(MetaValue::from(self))
            }
        }
    };
}
meta_input!(i64);
meta_input!(f64);
meta_input!(bool);

/// Stamps the metadata reads of one receiver: `oxvdb_<obj>_meta_get_int64` ... `_meta_key_at`.
/// `($($p: $pt),+)` are the receiver's leading parameters, `$recv` names them in the docs,
/// `$whose` says whose metadata it is, and `$meta` is an `unsafe fn` of the parameters that
/// checks them (header rules 1 and 2) and yields the `&MetaMap`.
macro_rules! meta_read_api {
    ($obj:ident, ($($p:ident: $pt:ty),+), $recv:literal, $whose:literal, $meta:path) => { paste::paste! {
        $crate::capi::metadata::meta_read_api!(@typed $obj, ($($p: $pt),+), $recv, $whose, $meta, int64, i64, MetaValue::as_i64);
        $crate::capi::metadata::meta_read_api!(@typed $obj, ($($p: $pt),+), $recv, $whose, $meta, double, f64, MetaValue::as_f64);
        $crate::capi::metadata::meta_read_api!(@typed $obj, ($($p: $pt),+), $recv, $whose, $meta, bool, bool, MetaValue::as_bool);
        $crate::capi::metadata::meta_read_api!(@typed $obj, ($($p: $pt),+), $recv, $whose, $meta, vec3d, oxvdb_vec3d, $crate::capi::metadata::as_vec3d);

        #[doc = concat!(" Copies the string value of metadata `key`", $whose, " into `buf` (see \"Strings")]
        /// out" in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
        /// NULL `buf` asks for the length only). OXVDB_STATUS_NOT_FOUND if there is no such
        /// key, OXVDB_STATUS_TYPE_MISMATCH if it is not a string.
        ///
        /// Ownership: borrows everything for the call; `buf` stays the caller's.
        #[doc = concat!(" Threads: reads ", $recv, ".")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_ $obj _meta_get_string>](
            $($p: $pt,)+
            key: *const c_char,
            buf: *mut c_char,
            capacity: usize,
            len_out: *mut usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (meta, key) = unsafe { ($meta($($p),+)?, utf8(key, "key")?) };
                let s = $crate::capi::metadata::typed(meta, key, "string", MetaValue::as_str)?;
                // SAFETY: header rule 1: `buf` holds `capacity` bytes, `len_out` is valid.
                unsafe { copy_str(s, buf, capacity, len_out) }
            })
        }

        #[doc = concat!(" The type of metadata `key`", $whose, " (an `oxvdb_meta_type`), or")]
        /// OXVDB_STATUS_NOT_FOUND.
        ///
        #[doc = concat!(" Ownership: borrows ", $recv, " and `key` for the call. Threads: reads ", $recv, ".")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_ $obj _meta_type>](
            $($p: $pt,)+
            key: *const c_char,
            type_out: *mut u32,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (meta, key, out) = unsafe {
                    ($meta($($p),+)?, utf8(key, "key")?, Out::new(type_out, "type_out")?)
                };
                out.write($crate::capi::metadata::meta_type($crate::capi::metadata::get(meta, key)?) as u32);
                Ok(())
            })
        }

        #[doc = concat!(" Number of metadata entries", $whose, ".")]
        ///
        #[doc = concat!(" Ownership: borrows ", $recv, " for the call. Threads: reads ", $recv, ".")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_ $obj _meta_count>](
            $($p: $pt,)+
            count_out: *mut usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (meta, out) = unsafe { ($meta($($p),+)?, Out::new(count_out, "count_out")?) };
                out.write(meta.len());
                Ok(())
            })
        }

        #[doc = concat!(" Copies the name of entry `meta_index`", $whose, " (0 .. count-1, in bytewise")]
        /// name order) into `buf`, as `_meta_get_string` copies values; a larger index fails
        /// with OXVDB_STATUS_OUT_OF_RANGE.
        ///
        /// Ownership: borrows everything for the call; `buf` stays the caller's.
        #[doc = concat!(" Threads: reads ", $recv, ".")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_ $obj _meta_key_at>](
            $($p: $pt,)+
            meta_index: usize,
            buf: *mut c_char,
            capacity: usize,
            len_out: *mut usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let meta = unsafe { $meta($($p),+)? };
                let key = $crate::capi::metadata::key_at(meta, meta_index)?;
                // SAFETY: header rule 1: `buf` holds `capacity` bytes, `len_out` is valid.
                unsafe { copy_str(key, buf, capacity, len_out) }
            })
        }
    }};
    (@typed $obj:ident, ($($p:ident: $pt:ty),+), $recv:literal, $whose:literal, $meta:path, $name:ident, $c:ty, $read:expr) => { paste::paste! {
        #[doc = concat!(" The ", stringify!($name), " value of metadata `key`", $whose, ": OXVDB_STATUS_NOT_FOUND")]
        /// if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
        /// `oxvdb_meta_type` for the widening reads).
        ///
        #[doc = concat!(" Ownership: borrows ", $recv, " and `key` for the call. Threads: reads ", $recv, ".")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_ $obj _meta_get_ $name>](
            $($p: $pt,)+
            key: *const c_char,
            value_out: *mut $c,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (meta, key, out) = unsafe {
                    ($meta($($p),+)?, utf8(key, "key")?, Out::new(value_out, "value_out")?)
                };
                out.write($crate::capi::metadata::typed(meta, key, stringify!($name), $read)?);
                Ok(())
            })
        }
    }};
}
pub(crate) use meta_read_api;

/// Stamps the metadata writes of one receiver: `oxvdb_<obj>_meta_set_int64` ...
/// `_meta_set_string` and `_meta_remove`. As [`meta_read_api`], with `$threads` the
/// Threads line and `$with` an `unsafe fn(params, f)` that checks the parameters and
/// runs `f` on the `&mut MetaMap`.
macro_rules! meta_write_api {
    ($obj:ident, ($($p:ident: $pt:ty),+), $recv:literal, $threads:literal, $with:path) => { paste::paste! {
        $crate::capi::metadata::meta_write_api!(@typed $obj, ($($p: $pt),+), $threads, $with, int64, i64);
        $crate::capi::metadata::meta_write_api!(@typed $obj, ($($p: $pt),+), $threads, $with, double, f64);
        $crate::capi::metadata::meta_write_api!(@typed $obj, ($($p: $pt),+), $threads, $with, bool, bool);
        $crate::capi::metadata::meta_write_api!(@typed $obj, ($($p: $pt),+), $threads, $with, vec3d, oxvdb_vec3d);

        /// Sets metadata `key` (UTF-8) to a copy of the UTF-8 string `value`, replacing
        /// any value there; invalid UTF-8 fails with OXVDB_STATUS_INVALID_ARGUMENT.
        ///
        /// Ownership: copies `key` and `value`; the caller keeps them.
        #[doc = concat!(" Threads: ", $threads)]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_ $obj _meta_set_string>](
            $($p: $pt,)+
            key: *const c_char,
            value: *const c_char,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                unsafe {
                    $with($($p,)+ |meta| {
                        meta.insert(utf8(key, "key")?, $crate::capi::metadata::MetaInput::into_meta(value)?);
                        Ok(())
                    })
                }
            })
        }

        /// Removes metadata `key`, or fails with OXVDB_STATUS_NOT_FOUND.
        ///
        #[doc = concat!(" Ownership: borrows ", $recv, " and `key` for the call. Threads: ", $threads)]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_ $obj _meta_remove>](
            $($p: $pt,)+
            key: *const c_char,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                unsafe {
                    $with($($p,)+ |meta| {
                        let key = utf8(key, "key")?;
                        meta.remove(key).map(drop).ok_or_else(|| {
                            Error::new(OXVDB_STATUS_NOT_FOUND, format!("no metadata \"{key}\""))
                        })
                    })
                }
            })
        }
    }};
    (@typed $obj:ident, ($($p:ident: $pt:ty),+), $threads:literal, $with:path, $name:ident, $c:ty) => { paste::paste! {
        #[doc = concat!(" Sets metadata `key` (UTF-8) to a ", stringify!($name), " value, replacing any value there.")]
        ///
        /// Ownership: copies `key` and the value; the caller keeps them.
        #[doc = concat!(" Threads: ", $threads)]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_ $obj _meta_set_ $name>](
            $($p: $pt,)+
            key: *const c_char,
            value: $c,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                unsafe {
                    $with($($p,)+ |meta| {
                        meta.insert(utf8(key, "key")?, $crate::capi::metadata::MetaInput::into_meta(value)?);
                        Ok(())
                    })
                }
            })
        }
    }};
}
pub(crate) use meta_write_api;

/// The name of entry `index` in name order, or `OUT_OF_RANGE`.
pub(crate) fn key_at(meta: &MetaMap, index: usize) -> Result<&str, Error> {
    meta.iter().nth(index).map(|(key, _)| key).ok_or_else(|| {
        Error::new(
            OXVDB_STATUS_OUT_OF_RANGE,
            format!(
                "metadata index {index} is past the last entry ({} entries)",
                meta.len()
            ),
        )
    })
}

macro_rules! grid_metadata_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => { paste::paste! {
        /// The metadata of a grid handle, checked.
        ///
        /// # Safety
        /// Header rules 1 and 2.
        unsafe fn [<grid_meta_ $s>]<'a>(grid: *const super::grid::[<oxvdb_grid_ $s>]) -> Result<&'a MetaMap, Error> {
            // SAFETY: forwarded from the caller.
            Ok(&unsafe { body_ref(grid, "grid")? }.grid.metadata)
        }

        /// Runs `f` on the metadata of a grid handle, checked, borrowed exclusively.
        ///
        /// # Safety
        /// Header rules 1 and 2; nothing else uses the grid meanwhile (rule 3).
        unsafe fn [<grid_meta_mut_ $s>](
            grid: *mut super::grid::[<oxvdb_grid_ $s>],
            f: impl FnOnce(&mut MetaMap) -> Result<(), Error>,
        ) -> Result<(), Error> {
            // SAFETY: forwarded from the caller.
            f(&mut unsafe { body_mut(grid, "grid")? }.grid.metadata)
        }

        meta_read_api!([<grid_ $s>], (grid: *const super::grid::[<oxvdb_grid_ $s>]), "`grid`", "", [<grid_meta_ $s>]);
        meta_write_api!(
            [<grid_ $s>],
            (grid: *mut super::grid::[<oxvdb_grid_ $s>]),
            "`grid`",
            "writes `grid` (not its tree: iterators and cursors stay valid).",
            [<grid_meta_mut_ $s>]
        );
    }};
}

for_each_value_type!(grid_metadata_api);

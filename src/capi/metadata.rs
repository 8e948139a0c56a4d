//! Grid metadata: the `oxvdb_grid_*_meta_*` functions over the engine grid's `MetaMap`
//! (typed values by UTF-8 name, as OpenVDB's `MetaMap`; what `.vdb` files carry).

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

fn meta_type(v: &MetaValue) -> oxvdb_meta_type {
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
fn get<'a>(meta: &'a MetaMap, key: &str) -> Result<&'a MetaValue, Error> {
    meta.get(key)
        .ok_or_else(|| Error::new(OXVDB_STATUS_NOT_FOUND, format!("no metadata \"{key}\"")))
}

/// The value named `key` read as a C type by `read`, or `NOT_FOUND` / `TYPE_MISMATCH`.
fn typed<'a, V>(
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

fn as_vec3d(v: &MetaValue) -> Option<oxvdb_vec3d> {
    match v {
        MetaValue::Vec3d(d) => Some((*d).into()),
        MetaValue::Vec3s(s) => Some(s.as_dvec3().into()),
        MetaValue::Vec3i(i) => Some(i.as_dvec3().into()),
        _ => None,
    }
}

/// A C metadata value argument.
trait MetaInput {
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

/// Stamps the setter and getter of one metadata type for one grid type.
macro_rules! metadata_typed {
    ($s:ident, $name:ident, $c:ty, $read:expr) => { paste::paste! {
        #[doc = concat!(" Sets metadata `key` (UTF-8) to a ", stringify!($name), " value, replacing any value there.")]
        ///
        /// Ownership: copies `key` and the value; the caller keeps them.
        /// Threads: writes `grid` (not its tree: iterators and cursors stay valid).
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _meta_set_ $name>](
            grid: *mut super::grid::[<oxvdb_grid_ $s>],
            key: *const c_char,
            value: $c,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut g, key, value) = unsafe {
                    (body_mut(grid, "grid")?, utf8(key, "key")?, value.into_meta()?)
                };
                g.grid.metadata.insert(key, value);
                Ok(())
            })
        }

        #[doc = concat!(" The ", stringify!($name), " value of metadata `key`: OXVDB_STATUS_NOT_FOUND if")]
        /// there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
        /// `oxvdb_meta_type` for the widening reads).
        ///
        /// Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _meta_get_ $name>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            key: *const c_char,
            value_out: *mut $c,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, key, out) = unsafe {
                    (body_ref(grid, "grid")?, utf8(key, "key")?, Out::new(value_out, "value_out")?)
                };
                out.write(typed(&g.grid.metadata, key, stringify!($name), $read)?);
                Ok(())
            })
        }
    }};
}

macro_rules! metadata_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => { paste::paste! {
        metadata_typed!($s, int64, i64, MetaValue::as_i64);
        metadata_typed!($s, double, f64, MetaValue::as_f64);
        metadata_typed!($s, bool, bool, MetaValue::as_bool);
        metadata_typed!($s, vec3d, oxvdb_vec3d, as_vec3d);

        /// Sets metadata `key` (UTF-8) to a copy of the UTF-8 string `value`, replacing
        /// any value there; invalid UTF-8 fails with OXVDB_STATUS_INVALID_ARGUMENT.
        ///
        /// Ownership: copies `key` and `value`; the caller keeps them.
        /// Threads: writes `grid` (not its tree: iterators and cursors stay valid).
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _meta_set_string>](
            grid: *mut super::grid::[<oxvdb_grid_ $s>],
            key: *const c_char,
            value: *const c_char,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut g, key, value) = unsafe {
                    (body_mut(grid, "grid")?, utf8(key, "key")?, value.into_meta()?)
                };
                g.grid.metadata.insert(key, value);
                Ok(())
            })
        }

        /// Copies the string value of metadata `key` into `buf` (see "Strings out" in
        /// the conventions: `*len_out` is its length in bytes; `capacity` 0 with a NULL
        /// `buf` asks for the length only). OXVDB_STATUS_NOT_FOUND if there is no such
        /// key, OXVDB_STATUS_TYPE_MISMATCH if it is not a string.
        ///
        /// Ownership: borrows everything for the call; `buf` stays the caller's.
        /// Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _meta_get_string>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            key: *const c_char,
            buf: *mut c_char,
            capacity: usize,
            len_out: *mut usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, key) = unsafe { (body_ref(grid, "grid")?, utf8(key, "key")?) };
                let s = typed(&g.grid.metadata, key, "string", MetaValue::as_str)?;
                // SAFETY: header rule 1: `buf` holds `capacity` bytes, `len_out` is valid.
                unsafe { copy_str(s, buf, capacity, len_out) }
            })
        }

        /// The type of metadata `key` (an `oxvdb_meta_type`), or OXVDB_STATUS_NOT_FOUND.
        ///
        /// Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _meta_type>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            key: *const c_char,
            type_out: *mut u32,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, key, out) = unsafe {
                    (body_ref(grid, "grid")?, utf8(key, "key")?, Out::new(type_out, "type_out")?)
                };
                out.write(meta_type(get(&g.grid.metadata, key)?) as u32);
                Ok(())
            })
        }

        /// Removes metadata `key`, or fails with OXVDB_STATUS_NOT_FOUND.
        ///
        /// Ownership: borrows `grid` and `key` for the call. Threads: writes `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _meta_remove>](
            grid: *mut super::grid::[<oxvdb_grid_ $s>],
            key: *const c_char,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (mut g, key) = unsafe { (body_mut(grid, "grid")?, utf8(key, "key")?) };
                g.grid.metadata.remove(key).map(drop).ok_or_else(|| {
                    Error::new(OXVDB_STATUS_NOT_FOUND, format!("no metadata \"{key}\""))
                })
            })
        }

        /// Number of metadata entries.
        ///
        /// Ownership: borrows `grid` for the call. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _meta_count>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            count_out: *mut usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(count_out, "count_out")?) };
                out.write(g.grid.metadata.len());
                Ok(())
            })
        }

        /// Copies the name of entry `index` (0 .. count-1, in bytewise name order) into
        /// `buf`, as `_meta_get_string` copies values; a larger index fails with
        /// OXVDB_STATUS_OUT_OF_RANGE.
        ///
        /// Ownership: borrows everything for the call; `buf` stays the caller's.
        /// Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _meta_key_at>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            index: usize,
            buf: *mut c_char,
            capacity: usize,
            len_out: *mut usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let g = unsafe { body_ref(grid, "grid")? };
                let meta = &g.grid.metadata;
                let (key, _) = meta.iter().nth(index).ok_or_else(|| Error::new(
                    OXVDB_STATUS_OUT_OF_RANGE,
                    format!("metadata index {index} is past the last entry ({} entries)", meta.len()),
                ))?;
                // SAFETY: header rule 1: `buf` holds `capacity` bytes, `len_out` is valid.
                unsafe { copy_str(key, buf, capacity, len_out) }
            })
        }
    }};
}

for_each_value_type!(metadata_api);

//! The C ABI: `liboxvdb.so` / `liboxvdb.a` and `include/oxvdb.h` (generated from this
//! module by cbindgen; `make header` regenerates it, `make header-check` verifies it).
//!
//! The layer is thin: every exported function runs inside [`boundary::boundary`],
//! checks its arguments and handles ([`handle`]), calls the engine and maps errors to
//! `oxvdb_status`. The per-value-type families (grid, accessor, value iterator, leaf
//! cursor, metadata) are stamped out once per value type by `for_each_value_type!`.
//! The API conventions every function follows are in the header's opening comment
//! (`cbindgen.toml`).
//!
//! Nothing outside this module knows C exists; the engine never imports it.

// C names (`oxvdb_grid_f32`, `OXVDB_STATUS_OK`) are the API.
#![allow(non_camel_case_types)]
// Every exported function has the same safety contract, stated once in the header:
// pointer arguments are NULL or valid, handles come from this library, and the thread
// rules hold.
#![allow(clippy::missing_safety_doc)]

mod accessor;
mod boundary;
mod composite;
mod conversions;
mod csg;
mod error;
mod fast_sweeping;
mod file;
mod file_writer;
mod grid;
mod handle;
mod iter;
mod leaf_cursor;
mod level_set;
mod level_set_advection;
mod level_set_filter;
mod level_set_measure;
mod level_set_tracker;
mod mesh_to_volume;
mod metadata;
mod morphology;
mod operators;
mod particles_to_level_set;
mod ray;
mod sampler;
mod topology;
mod types;
mod volume_to_mesh;

#[cfg(test)]
mod file_tests;
#[cfg(test)]
mod tests;

use std::ffi::c_char;

use boundary::boundary;

/// The library's version, "MAJOR.MINOR.PATCH"; equals the header's OXVDB_VERSION_*
/// macros when header and library match.
///
/// Ownership: a static string; do not free it. Valid: for the life of the program.
/// Threads: may be called from any thread at any time.
#[unsafe(no_mangle)]
pub extern "C" fn oxvdb_version() -> *const c_char {
    boundary(|| Ok(concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()))
}

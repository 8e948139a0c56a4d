//! Tests of the file and file-writer handles from Rust: round trips of every value type
//! and codec, listing, metadata, and every failure status. capi-tests/test_file.c does
//! the same end to end through the installed library, capi-tests/io against OpenVDB.

use std::ffi::{CStr, CString, c_char};
use std::path::PathBuf;
use std::ptr;

use glam::Vec3;

use crate::io::ValueType;
use crate::tree::ValueMask;

use super::error::*;
use super::file::*;
use super::file_writer::*;
use super::grid::*;
use super::handle::body_ref;
use super::metadata::*;
use super::types::{CValue, oxvdb_bbox, oxvdb_coord, oxvdb_vec3d};

fn last_error() -> String {
    // SAFETY: the library returns a NUL-terminated string valid until the next failure.
    unsafe { CStr::from_ptr(oxvdb_last_error_message()) }
        .to_string_lossy()
        .into_owned()
}

/// A fresh path in the temporary directory, as a C string.
fn temp(name: &str) -> (PathBuf, CString) {
    let path = std::env::temp_dir().join(format!("oxvdb-capi-{}-{name}", std::process::id()));
    let _ = std::fs::remove_file(&path);
    let c = CString::new(path.to_str().unwrap()).unwrap();
    (path, c)
}

fn ok(status: oxvdb_status) {
    assert_eq!(status, OXVDB_STATUS_OK, "{}", last_error());
}

fn c(x: i32, y: i32, z: i32) -> oxvdb_coord {
    oxvdb_coord { x, y, z }
}

fn open(path: &CStr) -> *mut oxvdb_file {
    let mut f = ptr::null_mut();
    // SAFETY: valid pointers.
    ok(unsafe { oxvdb_file_open(path.as_ptr(), &mut f) });
    f
}

/// `buf`'s string, after a call that filled it.
fn string(call: impl FnOnce(*mut c_char, usize, *mut usize) -> oxvdb_status) -> String {
    let mut buf = [0 as c_char; 64];
    let mut len = 0;
    ok(call(buf.as_mut_ptr(), buf.len(), &mut len));
    // SAFETY: the call wrote a NUL-terminated string.
    let s = unsafe { CStr::from_ptr(buf.as_ptr()) };
    assert_eq!(s.to_bytes().len(), len);
    s.to_str().unwrap().to_owned()
}

/// A float grid "density" with leaves, an active tile, inactive values and metadata;
/// the other grids: one value each, named after their type.
struct Grids {
    f32: *mut oxvdb_grid_f32,
    f64: *mut oxvdb_grid_f64,
    i32: *mut oxvdb_grid_i32,
    i64: *mut oxvdb_grid_i64,
    bool: *mut oxvdb_grid_bool,
    vec3f: *mut oxvdb_grid_vec3f,
    mask: *mut oxvdb_grid_mask,
}

impl Grids {
    fn new() -> Grids {
        let mut g = Grids {
            f32: ptr::null_mut(),
            f64: ptr::null_mut(),
            i32: ptr::null_mut(),
            i64: ptr::null_mut(),
            bool: ptr::null_mut(),
            vec3f: ptr::null_mut(),
            mask: ptr::null_mut(),
        };
        // SAFETY: valid pointers; live handles.
        unsafe {
            ok(oxvdb_grid_f32_new(0.5, &mut g.f32));
            ok(oxvdb_grid_f32_set_name(g.f32, c"density".as_ptr()));
            for i in 0..100 {
                ok(oxvdb_grid_f32_set(g.f32, c(i, -i, 3 * i), i as f32 * 0.25));
            }
            ok(oxvdb_grid_f32_set_off(g.f32, c(5, -5, 15)));
            ok(oxvdb_grid_f32_set_only(g.f32, c(6, -6, 18), -7.0));
            ok(oxvdb_grid_f32_add_tile(g.f32, 1, c(800, 0, 0), 2.0, true));
            ok(oxvdb_grid_f32_meta_set_string(
                g.f32,
                c"class".as_ptr(),
                c"fog volume".as_ptr(),
            ));
            ok(oxvdb_grid_f32_set_scale_translation(
                g.f32,
                oxvdb_vec3d {
                    x: 0.5,
                    y: 0.5,
                    z: 0.5,
                },
                oxvdb_vec3d {
                    x: 1.0,
                    y: 2.0,
                    z: 3.0,
                },
            ));
            ok(oxvdb_grid_f64_new(-1.0, &mut g.f64));
            ok(oxvdb_grid_f64_set(g.f64, c(1, 2, 3), 1.0 / 3.0));
            ok(oxvdb_grid_i32_new(7, &mut g.i32));
            ok(oxvdb_grid_i32_set(g.i32, c(-100, 0, 100), -9));
            ok(oxvdb_grid_i64_new(1 << 40, &mut g.i64));
            ok(oxvdb_grid_i64_set(g.i64, c(0, 0, 0), -(1 << 50)));
            ok(oxvdb_grid_bool_new(false, &mut g.bool));
            ok(oxvdb_grid_bool_set(g.bool, c(9, 9, 9), true));
            ok(oxvdb_grid_vec3f_new(Default::default(), &mut g.vec3f));
            ok(oxvdb_grid_vec3f_set(
                g.vec3f,
                c(4, 4, 4),
                Vec3::new(1.0, 2.0, 3.0).to_c(true),
            ));
            ok(oxvdb_grid_mask_new(false, &mut g.mask));
            ok(oxvdb_grid_mask_set(g.mask, c(1 << 20, 0, -(1 << 20)), true));
            ok(oxvdb_grid_f64_set_name(g.f64, c"f64".as_ptr()));
            ok(oxvdb_grid_i32_set_name(g.i32, c"i32".as_ptr()));
            ok(oxvdb_grid_i64_set_name(g.i64, c"i64".as_ptr()));
            ok(oxvdb_grid_bool_set_name(g.bool, c"bool".as_ptr()));
            ok(oxvdb_grid_vec3f_set_name(g.vec3f, c"vec3f".as_ptr()));
            ok(oxvdb_grid_mask_set_name(g.mask, c"mask".as_ptr()));
        }
        g
    }

    /// A writer holding every grid, in type order.
    fn writer(&self) -> *mut oxvdb_file_writer {
        let mut w = ptr::null_mut();
        // SAFETY: valid pointers; live handles.
        unsafe {
            ok(oxvdb_file_writer_new(&mut w));
            ok(oxvdb_file_writer_add_grid_f32(w, self.f32));
            ok(oxvdb_file_writer_add_grid_f64(w, self.f64));
            ok(oxvdb_file_writer_add_grid_i32(w, self.i32));
            ok(oxvdb_file_writer_add_grid_i64(w, self.i64));
            ok(oxvdb_file_writer_add_grid_bool(w, self.bool));
            ok(oxvdb_file_writer_add_grid_vec3f(w, self.vec3f));
            ok(oxvdb_file_writer_add_grid_mask(w, self.mask));
        }
        w
    }

    fn free(self) {
        // SAFETY: live handles, used by nothing else.
        unsafe {
            ok(oxvdb_grid_f32_free(self.f32));
            ok(oxvdb_grid_f64_free(self.f64));
            ok(oxvdb_grid_i32_free(self.i32));
            ok(oxvdb_grid_i64_free(self.i64));
            ok(oxvdb_grid_bool_free(self.bool));
            ok(oxvdb_grid_vec3f_free(self.vec3f));
            ok(oxvdb_grid_mask_free(self.mask));
        }
    }
}

/// Reads grid `index` of `file` through `read` and checks that it equals `grid`
/// (tree, name, transform; the read grid's metadata adds the writer's). Used inside
/// `unsafe`, with live handles.
macro_rules! check_read {
    ($file:expr, $index:expr, $grid:expr, $read:ident, $free:ident) => {{
        let mut back = ptr::null_mut();
        ok($read($file, $index, &mut back));
        let (a, b) = (body_ref($grid, "a").unwrap(), body_ref(back, "b").unwrap());
        assert!(a.grid.tree == b.grid.tree);
        assert_eq!(a.grid.name, b.grid.name);
        assert_eq!(a.grid.transform, b.grid.transform);
        for (key, value) in a.grid.metadata.iter() {
            assert_eq!(b.grid.metadata.get(key), Some(value));
        }
        ok($free(back));
    }};
}

/// Reads grid `index` with the function of its type; the status.
///
/// # Safety
/// `f` is a live file handle.
unsafe fn read_any(f: *const oxvdb_file, index: usize) -> oxvdb_status {
    macro_rules! read {
        ($read:ident, $free:ident) => {{
            let mut g = ptr::null_mut();
            // SAFETY: as the caller guarantees; valid pointers.
            let s = unsafe { $read(f, index, &mut g) };
            if s == OXVDB_STATUS_OK {
                // SAFETY: a new handle.
                ok(unsafe { $free(g) });
            }
            s
        }};
    }
    let mut t = 0;
    // SAFETY: as the caller guarantees.
    ok(unsafe { oxvdb_file_grid_type(f, index, &mut t) });
    match t {
        0 => read!(oxvdb_file_read_grid_f32, oxvdb_grid_f32_free),
        1 => read!(oxvdb_file_read_grid_f64, oxvdb_grid_f64_free),
        2 => read!(oxvdb_file_read_grid_i32, oxvdb_grid_i32_free),
        3 => read!(oxvdb_file_read_grid_i64, oxvdb_grid_i64_free),
        4 => read!(oxvdb_file_read_grid_bool, oxvdb_grid_bool_free),
        5 => read!(oxvdb_file_read_grid_vec3f, oxvdb_grid_vec3f_free),
        6 => read!(oxvdb_file_read_grid_mask, oxvdb_grid_mask_free),
        _ => OXVDB_STATUS_UNSUPPORTED,
    }
}

#[test]
fn value_types_match_tags() {
    let types = [
        f32::INDEX,
        f64::INDEX,
        i32::INDEX,
        i64::INDEX,
        bool::INDEX,
        Vec3::INDEX,
        ValueMask::INDEX,
    ];
    for (t, index) in ValueType::ALL.into_iter().zip(types) {
        assert_eq!(value_type(Some(t)) as u32, index);
    }
    assert_eq!(
        value_type(None),
        oxvdb_value_type::OXVDB_VALUE_TYPE_UNSUPPORTED
    );
}

/// Every value type through every codec: listing, finding, reading by index and name.
#[test]
fn every_type_and_codec_round_trips() {
    let grids = Grids::new();
    let w = grids.writer();
    let names = ["density", "f64", "i32", "i64", "bool", "vec3f", "mask"];
    let type_names = ["float", "double", "int32", "int64", "bool", "vec3s", "mask"];
    for codec in 0..3 {
        let (path, cpath) = temp(&format!("codec{codec}.vdb"));
        // SAFETY: live handles, valid pointers.
        unsafe {
            ok(oxvdb_file_writer_write(w, cpath.as_ptr(), codec, false));
            let f = open(&cpath);
            let mut n = 0;
            ok(oxvdb_file_grid_count(f, &mut n));
            assert_eq!(n, 7);
            for i in 0..n {
                let name = string(|b, cap, len| oxvdb_file_grid_name(f, i, b, cap, len));
                assert_eq!(name, names[i]);
                let tn = string(|b, cap, len| oxvdb_file_grid_type_name(f, i, b, cap, len));
                assert_eq!(tn, type_names[i]);
                let mut t = 99;
                ok(oxvdb_file_grid_type(f, i, &mut t));
                assert_eq!(t, i as u32);
                let (mut at, mut found) = (99, false);
                let cname = CString::new(name).unwrap();
                ok(oxvdb_file_find(f, cname.as_ptr(), &mut at, &mut found));
                assert!(found);
                assert_eq!(at, i);
            }
            check_read!(
                f,
                0,
                grids.f32,
                oxvdb_file_read_grid_f32,
                oxvdb_grid_f32_free
            );
            check_read!(
                f,
                1,
                grids.f64,
                oxvdb_file_read_grid_f64,
                oxvdb_grid_f64_free
            );
            check_read!(
                f,
                2,
                grids.i32,
                oxvdb_file_read_grid_i32,
                oxvdb_grid_i32_free
            );
            check_read!(
                f,
                3,
                grids.i64,
                oxvdb_file_read_grid_i64,
                oxvdb_grid_i64_free
            );
            check_read!(
                f,
                4,
                grids.bool,
                oxvdb_file_read_grid_bool,
                oxvdb_grid_bool_free
            );
            check_read!(
                f,
                5,
                grids.vec3f,
                oxvdb_file_read_grid_vec3f,
                oxvdb_grid_vec3f_free
            );
            check_read!(
                f,
                6,
                grids.mask,
                oxvdb_file_read_grid_mask,
                oxvdb_grid_mask_free
            );
            check_read!(
                f,
                c"density".as_ptr(),
                grids.f32,
                oxvdb_file_read_grid_f32_by_name,
                oxvdb_grid_f32_free
            );
            check_read!(
                f,
                c"mask".as_ptr(),
                grids.mask,
                oxvdb_file_read_grid_mask_by_name,
                oxvdb_grid_mask_free
            );
            // The active box from the topology equals the grid's.
            let (mut bb, mut found) = (oxvdb_bbox::default(), false);
            ok(oxvdb_file_grid_active_bbox(f, 0, &mut bb, &mut found));
            let want = body_ref(grids.f32, "g")
                .unwrap()
                .grid
                .tree
                .active_bbox()
                .unwrap();
            assert!(found);
            assert_eq!(bb, oxvdb_bbox::from(want));
            ok(oxvdb_file_free(f));
        }
        std::fs::remove_file(path).unwrap();
    }
    // SAFETY: live handle.
    ok(unsafe { oxvdb_file_writer_free(w) });
    grids.free();
}

/// File metadata set on a writer, grid metadata and statistics, read back without
/// reading the trees; copying a file's metadata keeps its types.
#[test]
fn metadata_round_trips() {
    let grids = Grids::new();
    let w = grids.writer();
    let (path, cpath) = temp("meta.vdb");
    let (path2, cpath2) = temp("meta2.vdb");
    // SAFETY: live handles, valid pointers.
    unsafe {
        ok(oxvdb_file_writer_meta_set_string(
            w,
            c"creator".as_ptr(),
            c"capi".as_ptr(),
        ));
        ok(oxvdb_file_writer_meta_set_int64(w, c"frame".as_ptr(), -12));
        ok(oxvdb_file_writer_meta_set_double(w, c"scale".as_ptr(), 2.5));
        ok(oxvdb_file_writer_meta_set_bool(w, c"final".as_ptr(), true));
        let v = oxvdb_vec3d {
            x: 1.0,
            y: -2.0,
            z: 1e300,
        };
        ok(oxvdb_file_writer_meta_set_vec3d(w, c"origin".as_ptr(), v));
        ok(oxvdb_file_writer_meta_set_int64(w, c"gone".as_ptr(), 1));
        ok(oxvdb_file_writer_meta_remove(w, c"gone".as_ptr()));
        assert_eq!(
            oxvdb_file_writer_meta_remove(w, c"gone".as_ptr()),
            OXVDB_STATUS_NOT_FOUND
        );
        ok(oxvdb_file_writer_write(w, cpath.as_ptr(), 2, false));

        let f = open(&cpath);
        let mut n = 0;
        ok(oxvdb_file_meta_count(f, &mut n));
        assert_eq!(n, 5);
        let key = string(|b, cap, len| oxvdb_file_meta_key_at(f, 0, b, cap, len));
        assert_eq!(key, "creator");
        let s =
            string(|b, cap, len| oxvdb_file_meta_get_string(f, c"creator".as_ptr(), b, cap, len));
        assert_eq!(s, "capi");
        let (mut i, mut d, mut b, mut vv, mut t) = (0, 0.0, false, oxvdb_vec3d::default(), 0);
        ok(oxvdb_file_meta_get_int64(f, c"frame".as_ptr(), &mut i));
        ok(oxvdb_file_meta_get_double(f, c"scale".as_ptr(), &mut d));
        ok(oxvdb_file_meta_get_bool(f, c"final".as_ptr(), &mut b));
        ok(oxvdb_file_meta_get_vec3d(f, c"origin".as_ptr(), &mut vv));
        ok(oxvdb_file_meta_type(f, c"origin".as_ptr(), &mut t));
        assert_eq!((i, d, b, vv, t), (-12, 2.5, true, v, 4));
        assert_eq!(
            oxvdb_file_meta_get_int64(f, c"scale".as_ptr(), &mut i),
            OXVDB_STATUS_TYPE_MISMATCH
        );
        assert_eq!(
            oxvdb_file_meta_get_int64(f, c"nothing".as_ptr(), &mut i),
            OXVDB_STATUS_NOT_FOUND
        );
        assert_eq!(
            oxvdb_file_meta_key_at(f, 5, ptr::null_mut(), 0, &mut n),
            OXVDB_STATUS_OUT_OF_RANGE
        );

        // Grid metadata: the grid's own, its name, and the writer's statistics.
        let s = string(|b, cap, len| {
            oxvdb_file_grid_meta_get_string(f, 0, c"class".as_ptr(), b, cap, len)
        });
        assert_eq!(s, "fog volume");
        ok(oxvdb_file_grid_meta_get_int64(
            f,
            0,
            c"file_voxel_count".as_ptr(),
            &mut i,
        ));
        assert_eq!(i, 99 + 8 * 8 * 8);
        ok(oxvdb_file_grid_meta_get_vec3d(
            f,
            0,
            c"file_bbox_max".as_ptr(),
            &mut vv,
        ));
        assert_eq!(vv.x, 807.0);
        ok(oxvdb_file_grid_meta_type(
            f,
            0,
            c"file_bbox_max".as_ptr(),
            &mut t,
        ));
        assert_eq!(t, oxvdb_meta_type::OXVDB_META_TYPE_VEC3I as u32);
        ok(oxvdb_file_grid_meta_count(f, 6, &mut n));
        let key = string(|b, cap, len| oxvdb_file_grid_meta_key_at(f, 6, 0, b, cap, len));
        assert_eq!(key, "file_bbox_max");
        assert_eq!(
            oxvdb_file_grid_meta_get_bool(f, 6, c"file_bbox_max".as_ptr(), &mut b),
            OXVDB_STATUS_TYPE_MISMATCH
        );
        assert_eq!(
            oxvdb_file_grid_meta_get_double(f, 7, c"name".as_ptr(), &mut d),
            OXVDB_STATUS_OUT_OF_RANGE
        );
        assert!(last_error().contains("grid index 7 is past the last grid"));

        // A second writer without statistics, with the first file's metadata copied.
        let w2 = {
            let mut w2 = ptr::null_mut();
            ok(oxvdb_file_writer_new(&mut w2));
            w2
        };
        ok(oxvdb_file_writer_set_grid_stats(w2, false));
        ok(oxvdb_file_writer_add_grid_f32(w2, grids.f32));
        ok(oxvdb_file_writer_meta_copy_from_file(w2, f));
        ok(oxvdb_file_writer_write(w2, cpath2.as_ptr(), 0, false));
        let f2 = open(&cpath2);
        ok(oxvdb_file_meta_get_vec3d(f2, c"origin".as_ptr(), &mut vv));
        assert_eq!(vv, v);
        assert_eq!(
            oxvdb_file_grid_meta_get_int64(f2, 0, c"file_voxel_count".as_ptr(), &mut i),
            OXVDB_STATUS_NOT_FOUND
        );
        ok(oxvdb_file_free(f2));
        ok(oxvdb_file_writer_free(w2));
        ok(oxvdb_file_free(f));
        ok(oxvdb_file_writer_free(w));
    }
    grids.free();
    std::fs::remove_file(path).unwrap();
    std::fs::remove_file(path2).unwrap();
}

/// Bad indices, unknown names, wrong types, missing, foreign, truncated and damaged
/// files: a status and a message, outputs untouched.
#[test]
fn failures_have_statuses() {
    let grids = Grids::new();
    let w = grids.writer();
    let (path, cpath) = temp("errors.vdb");
    // SAFETY: live handles (or handles of the wrong type, as under test), valid pointers.
    unsafe {
        ok(oxvdb_file_writer_write(w, cpath.as_ptr(), 1, false));
        let f = open(&cpath);
        let mut g = ptr::null_mut();
        assert_eq!(
            oxvdb_file_read_grid_f32(f, 7, &mut g),
            OXVDB_STATUS_OUT_OF_RANGE
        );
        let mut gd = ptr::null_mut();
        assert_eq!(
            oxvdb_file_read_grid_f64(f, 0, &mut gd),
            OXVDB_STATUS_TYPE_MISMATCH
        );
        assert!(
            last_error()
                .contains("holds float values, not double: read it with oxvdb_file_read_grid_f32"),
            "{}",
            last_error()
        );
        assert_eq!(
            oxvdb_file_read_grid_f32_by_name(f, c"nothing".as_ptr(), &mut g),
            OXVDB_STATUS_NOT_FOUND
        );
        assert!(last_error().contains("no grid \"nothing\""));
        assert!(g.is_null());
        let (mut at, mut found) = (99, true);
        ok(oxvdb_file_find(f, c"nothing".as_ptr(), &mut at, &mut found));
        assert!(!found);
        assert_eq!(at, 99);
        let mut t = 99;
        assert_eq!(
            oxvdb_file_grid_type(f, 7, &mut t),
            OXVDB_STATUS_OUT_OF_RANGE
        );
        assert_eq!(t, 99);
        let mut len = 0;
        assert_eq!(
            oxvdb_file_grid_name(f, 0, [0 as c_char; 4].as_mut_ptr(), 4, &mut len),
            OXVDB_STATUS_BUFFER_TOO_SMALL
        );
        // Handles of the wrong type and freed handles.
        let mut n = 0;
        assert_eq!(
            oxvdb_file_grid_count(grids.f32.cast(), &mut n),
            OXVDB_STATUS_WRONG_HANDLE_TYPE
        );
        assert!(last_error().contains("expected a oxvdb_file, got a oxvdb_grid_f32"));
        assert_eq!(
            oxvdb_file_writer_add_grid_f32(w, f.cast()),
            OXVDB_STATUS_WRONG_HANDLE_TYPE
        );
        assert!(last_error().contains("expected a oxvdb_grid_f32, got a oxvdb_file"));
        ok(oxvdb_file_free(f));
        assert_eq!(oxvdb_file_grid_count(f, &mut n), OXVDB_STATUS_FREED_HANDLE);
        assert!(last_error().contains("this oxvdb_file was freed"));
        assert_eq!(
            oxvdb_file_writer_write(w, cpath.as_ptr(), 3, false),
            OXVDB_STATUS_INVALID_ENUM
        );
        assert_eq!(
            oxvdb_file_writer_write(w, c"/nonexistent-dir/x.vdb".as_ptr(), 0, false),
            OXVDB_STATUS_IO
        );
        assert!(last_error().starts_with("/nonexistent-dir/x.vdb: I/O error"));

        // Missing, foreign and damaged files.
        let mut f = ptr::null_mut();
        assert_eq!(
            oxvdb_file_open(c"/nonexistent-dir/x.vdb".as_ptr(), &mut f),
            OXVDB_STATUS_IO
        );
        assert!(last_error().contains("No such file"), "{}", last_error());
        assert!(f.is_null());
        let bytes = std::fs::read(&path).unwrap();
        let (bad, cbad) = temp("damaged.vdb");
        std::fs::write(
            &bad,
            b"not a vdb file at all, but long enough to hold a header ....",
        )
        .unwrap();
        assert_eq!(
            oxvdb_file_open(cbad.as_ptr(), &mut f),
            OXVDB_STATUS_CORRUPT_FILE
        );
        assert!(last_error().contains("not a VDB file"));
        // Every truncation fails on opening (the grid table's offsets pass the end).
        for cut in (0..bytes.len()).step_by(bytes.len() / 40) {
            std::fs::write(&bad, &bytes[..cut]).unwrap();
            assert_eq!(
                oxvdb_file_open(cbad.as_ptr(), &mut f),
                OXVDB_STATUS_CORRUPT_FILE,
                "cut {cut}"
            );
        }
        // Damaged grid data: a status (never a crash) for every grid; zip's checksums
        // catch damage to the values.
        let mut caught = 0;
        for at in (bytes.len() / 4..bytes.len()).step_by(bytes.len() / 60) {
            let mut damaged = bytes.clone();
            damaged[at..(at + 8).min(bytes.len())].fill(0xA5);
            std::fs::write(&bad, &damaged).unwrap();
            if oxvdb_file_open(cbad.as_ptr(), &mut f) != OXVDB_STATUS_OK {
                continue;
            }
            for i in 0..7 {
                match read_any(f, i) {
                    OXVDB_STATUS_OK => {}
                    OXVDB_STATUS_CORRUPT_FILE | OXVDB_STATUS_UNSUPPORTED => caught += 1,
                    s => panic!("damage at {at}: grid {i}: {s:?} {}", last_error()),
                }
            }
            ok(oxvdb_file_free(f));
        }
        assert!(caught > 10, "only {caught} damaged grids reported");
        // A grid type oxvdb does not read: listed, not read.
        let at = bytes
            .windows(16)
            .position(|w| w == b"Tree_float_5_4_3")
            .unwrap();
        let mut other = bytes.clone();
        other[at + 5..at + 10].copy_from_slice(b"vec3d");
        std::fs::write(&bad, &other).unwrap();
        let f = open(&cbad);
        ok(oxvdb_file_grid_type(f, 0, &mut t));
        assert_eq!(t, oxvdb_value_type::OXVDB_VALUE_TYPE_UNSUPPORTED as u32);
        let tn = string(|b, cap, len| oxvdb_file_grid_type_name(f, 0, b, cap, len));
        assert_eq!(tn, "Tree_vec3d_5_4_3");
        assert_eq!(
            oxvdb_file_read_grid_f32(f, 0, &mut g),
            OXVDB_STATUS_UNSUPPORTED
        );
        assert!(last_error().contains("Tree_vec3d_5_4_3, which oxvdb does not read"));
        let (mut bb, mut found) = (oxvdb_bbox::default(), false);
        assert_eq!(
            oxvdb_file_grid_active_bbox(f, 0, &mut bb, &mut found),
            OXVDB_STATUS_UNSUPPORTED
        );
        ok(oxvdb_file_grid_active_bbox(f, 1, &mut bb, &mut found));
        assert!(found);
        ok(oxvdb_file_free(f));
        std::fs::remove_file(bad).unwrap();
    }
    // A grid freed after being added fails the write, which leaves the file alone.
    let mut extra = ptr::null_mut();
    // SAFETY: live handles, valid pointers; `extra` is freed before the write on purpose.
    unsafe {
        ok(oxvdb_grid_i32_new(0, &mut extra));
        ok(oxvdb_file_writer_add_grid_i32(w, extra));
        ok(oxvdb_grid_i32_free(extra));
        let before = std::fs::read(&path).unwrap();
        assert_eq!(
            oxvdb_file_writer_write(w, cpath.as_ptr(), 0, false),
            OXVDB_STATUS_FREED_HANDLE
        );
        assert!(
            last_error().contains("grid 7 added to the writer"),
            "{}",
            last_error()
        );
        assert_eq!(std::fs::read(&path).unwrap(), before);
        ok(oxvdb_file_writer_free(w));
    }
    grids.free();
    std::fs::remove_file(path).unwrap();
}

/// Instances: a grid added as an instance of another is stored as a reference to its
/// tree and reads back with that tree and its own name, transform and metadata; bad
/// parents fail with their statuses; an instance stored at another precision than its
/// parent gets a copy of the parent's tree.
#[test]
fn instances_share_their_parent_tree() {
    let grids = Grids::new();
    let w = grids.writer();
    let (path, cpath) = temp("instance.vdb");
    // SAFETY: live handles (or handles of the wrong type, as under test), valid pointers.
    unsafe {
        let mut inst = ptr::null_mut();
        ok(oxvdb_grid_f32_new(0.5, &mut inst));
        ok(oxvdb_grid_f32_set_name(inst, c"density instance".as_ptr()));
        ok(oxvdb_grid_f32_set_scale_translation(
            inst,
            oxvdb_vec3d {
                x: 2.0,
                y: 2.0,
                z: 2.0,
            },
            oxvdb_vec3d {
                x: 0.0,
                y: 0.0,
                z: 0.0,
            },
        ));
        ok(oxvdb_grid_f32_meta_set_string(
            inst,
            c"note".as_ptr(),
            c"instance".as_ptr(),
        ));
        ok(oxvdb_file_writer_add_instance_f32(w, inst, 0));
        ok(oxvdb_file_writer_add_instance_mask(w, grids.mask, 6));
        let fails = [
            (
                8,
                OXVDB_STATUS_INVALID_ARGUMENT,
                "parent 8 is itself an instance",
            ),
            (
                9,
                OXVDB_STATUS_OUT_OF_RANGE,
                "parent 9: the writer holds 9 grids",
            ),
            (
                1,
                OXVDB_STATUS_TYPE_MISMATCH,
                "parent 1 holds double values, the instance float",
            ),
        ];
        for (parent, status, message) in fails {
            assert_eq!(oxvdb_file_writer_add_instance_f32(w, inst, parent), status);
            assert!(last_error().contains(message), "{}", last_error());
        }
        assert_eq!(
            oxvdb_file_writer_add_instance_f32(w, ptr::null(), 0),
            OXVDB_STATUS_NULL_POINTER
        );
        assert_eq!(
            oxvdb_file_writer_add_instance_f64(w, grids.f32.cast(), 1),
            OXVDB_STATUS_WRONG_HANDLE_TYPE
        );
        ok(oxvdb_file_writer_write(w, cpath.as_ptr(), 2, false));

        let r = crate::io::VdbReader::open(&path).unwrap();
        let d = &r.grids()[7];
        assert!(d.is_instance() && d.instance_parent == "density" && d.block_pos == 0);
        assert_eq!(r.grids().len(), 9);
        let f = open(&cpath);
        let mut back = ptr::null_mut();
        ok(oxvdb_file_read_grid_f32(f, 7, &mut back));
        let (a, i, b) = (
            body_ref(grids.f32, "a").unwrap(),
            body_ref(inst, "i").unwrap(),
            body_ref(back, "b").unwrap(),
        );
        assert!(b.grid.tree == a.grid.tree, "the parent's tree");
        assert!(i.grid.tree != a.grid.tree);
        assert_eq!(b.grid.name, "density instance");
        assert_eq!(b.grid.transform, i.grid.transform);
        assert_eq!(b.grid.metadata.get_str("note"), Some("instance"));
        ok(oxvdb_grid_f32_free(back));
        ok(oxvdb_file_free(f));

        // Another precision: the instance holds a copy of the parent's tree.
        let mut w2 = ptr::null_mut();
        ok(oxvdb_file_writer_new(&mut w2));
        ok(oxvdb_file_writer_add_grid_f32(w2, grids.f32));
        ok(oxvdb_file_writer_add_instance_f32(w2, inst, 0));
        ok(oxvdb_grid_f32_meta_set_bool(
            inst,
            c"is_saved_as_half_float".as_ptr(),
            true,
        ));
        ok(oxvdb_file_writer_write(w2, cpath.as_ptr(), 1, false));
        let r = crate::io::VdbReader::open(&path).unwrap();
        assert!(!r.grids()[1].is_instance() && r.grids()[1].half_float);
        let f = open(&cpath);
        ok(oxvdb_file_read_grid_f32(f, 1, &mut back));
        let (a, b) = (
            body_ref(grids.f32, "a").unwrap(),
            body_ref(back, "b").unwrap(),
        );
        // The density grid's values are exact in 16 bits.
        assert!(b.grid.tree == a.grid.tree);
        assert_eq!(b.grid.name, "density instance");
        ok(oxvdb_grid_f32_free(back));
        ok(oxvdb_file_free(f));
        ok(oxvdb_file_writer_free(w2));
        ok(oxvdb_file_writer_free(w));
        ok(oxvdb_grid_f32_free(inst));
    }
    grids.free();
    std::fs::remove_file(path).unwrap();
}

/// Half floats: values come back rounded to 16 bits; full precision stays exact.
#[test]
fn half_floats_round() {
    let grids = Grids::new();
    let w = grids.writer();
    let (path, cpath) = temp("half.vdb");
    // SAFETY: live handles, valid pointers.
    unsafe {
        ok(oxvdb_file_writer_write(w, cpath.as_ptr(), 2, true));
        let f = open(&cpath);
        let mut g = ptr::null_mut();
        ok(oxvdb_file_read_grid_f64(f, 1, &mut g));
        let mut v = 0.0;
        ok(oxvdb_grid_f64_get(g, c(1, 2, 3), &mut v));
        assert_eq!(v, half::f16::from_f64(1.0 / 3.0).to_f64());
        ok(oxvdb_grid_f64_free(g));
        let mut i = ptr::null_mut();
        ok(oxvdb_file_read_grid_i64(f, 3, &mut i));
        let mut iv = 0;
        ok(oxvdb_grid_i64_get(i, c(0, 0, 0), &mut iv));
        assert_eq!(iv, -(1 << 50));
        ok(oxvdb_grid_i64_free(i));
        ok(oxvdb_file_free(f));
        ok(oxvdb_file_writer_free(w));
    }
    grids.free();
    std::fs::remove_file(path).unwrap();
}

/// Calls on one file handle from several threads at once.
#[test]
fn one_file_many_threads() {
    let grids = Grids::new();
    let w = grids.writer();
    let (path, cpath) = temp("threads.vdb");
    // SAFETY: live handles, valid pointers.
    unsafe { ok(oxvdb_file_writer_write(w, cpath.as_ptr(), 2, false)) };
    let f = open(&cpath) as usize;
    // SAFETY: a live grid, not changed while the threads read it.
    let want = (&unsafe { body_ref(grids.f32, "g") }.unwrap().grid.tree) as *const _ as usize;
    std::thread::scope(|s| {
        for _ in 0..4 {
            s.spawn(|| {
                for _ in 0..5 {
                    let mut g = ptr::null_mut();
                    let mut n = 0;
                    // SAFETY: the file handle lives until the scope ends; reads only.
                    unsafe {
                        ok(oxvdb_file_grid_meta_count(f as *const _, 0, &mut n));
                        ok(oxvdb_file_read_grid_f32(f as *const _, 0, &mut g));
                        let tree = &*(want as *const crate::tree::Tree543<f32>);
                        assert!(body_ref(g, "g").unwrap().grid.tree == *tree);
                        ok(oxvdb_grid_f32_free(g));
                    }
                }
            });
        }
    });
    // SAFETY: live handles, no other users left.
    unsafe {
        ok(oxvdb_file_free(f as *mut _));
        ok(oxvdb_file_writer_free(w));
    }
    grids.free();
    std::fs::remove_file(path).unwrap();
}

/// A path that is not UTF-8, and a grid poisoned after it was added to a writer.
#[test]
fn bad_paths_and_poisoned_grids() {
    let (path, cpath) = temp("poisoned.vdb");
    let mut f = ptr::null_mut();
    let mut w = ptr::null_mut();
    let mut g = ptr::null_mut();
    // SAFETY: valid pointers; live handles, used by this thread only.
    unsafe {
        assert_eq!(
            oxvdb_file_open(c"/tmp/\xff.vdb".as_ptr(), &mut f),
            OXVDB_STATUS_INVALID_ARGUMENT
        );
        assert!(last_error().contains("`path` is not valid UTF-8"));
        ok(oxvdb_file_writer_new(&mut w));
        ok(oxvdb_grid_f32_new(0.0, &mut g));
        ok(oxvdb_file_writer_add_grid_f32(w, g));
        let status: oxvdb_status = super::boundary::boundary(|| {
            let mut body = super::handle::body_mut(g, "grid")?;
            body.tree_mut().clear();
            panic!("injected failure");
        });
        assert_eq!(status, OXVDB_STATUS_PANIC);
        assert_eq!(
            oxvdb_file_writer_write(w, cpath.as_ptr(), 0, false),
            OXVDB_STATUS_POISONED
        );
        assert!(last_error().contains("grid 0 added to the writer"));
        assert!(!path.exists());
        ok(oxvdb_grid_f32_free(g));
        ok(oxvdb_file_writer_free(w));
    }
}

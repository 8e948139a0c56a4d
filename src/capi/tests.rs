//! Tests of the C layer from Rust: the boundary rule, handle checks and reuse, poisoning,
//! the accessor's epoch check and its public prefix. The C and C++ programs in capi-tests/ test the installed
//! library end to end.

use std::ffi::CStr;
use std::ptr;

use super::accessor::*;
use super::boundary::boundary;
use super::error::*;
use super::grid::*;
use super::handle::{ACCESSOR, ADDRESS_BITS, body_mut, oxvdb_handle_slot, tag};
use super::iter::*;
use super::leaf_cursor::*;
use super::types::*;

fn c(x: i32, y: i32, z: i32) -> oxvdb_coord {
    oxvdb_coord { x, y, z }
}

fn last_error() -> String {
    // SAFETY: the library returns a NUL-terminated string valid until the next failure.
    unsafe { CStr::from_ptr(oxvdb_last_error_message()) }
        .to_string_lossy()
        .into_owned()
}

fn new_grid(background: f32) -> *mut oxvdb_grid_f32 {
    let mut g = ptr::null_mut();
    // SAFETY: valid output pointer.
    let status = unsafe { oxvdb_grid_f32_new(background, &mut g) };
    assert_eq!(status, OXVDB_STATUS_OK);
    g
}

fn get(acc: *mut oxvdb_accessor_f32, xyz: oxvdb_coord) -> f32 {
    let mut v = f32::NAN;
    // SAFETY: live accessor, valid output pointer.
    let status = unsafe { oxvdb_accessor_f32_get(acc, xyz, &mut v) };
    assert_eq!(status, OXVDB_STATUS_OK);
    v
}

/// The body of every `extern "C" fn` in src/capi starts with the boundary call, or with a
/// fast path (marked by its comment, code that cannot fail or panic) that otherwise calls
/// a `_full` function starting with the boundary call; every one of them is exported
/// under the `oxvdb_` prefix.
#[test]
fn every_export_runs_inside_the_boundary() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/src/capi");
    let (mut checked, mut fast) = (0, 0);
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "rs") || path.ends_with("tests.rs") {
            continue;
        }
        let src = std::fs::read_to_string(&path).unwrap();
        assert!(
            !src.contains("#[no_mangle]"),
            "{path:?}: use #[unsafe(no_mangle)]"
        );
        let exports = src.matches("#[unsafe(no_mangle)]").count();
        let mut found = 0;
        for (at, _) in src.match_indices("extern \"C\" fn ") {
            let before = &src[..at];
            let attr = before.rfind("#[unsafe(no_mangle)]").expect("exported");
            assert!(
                !before[attr..].contains('}'),
                "{path:?}: extern fn at byte {at} without #[unsafe(no_mangle)] right above"
            );
            let name = src[at + 14..].split('(').next().unwrap().trim();
            assert!(
                name.starts_with("oxvdb_") || name.starts_with("[<oxvdb_"),
                "{path:?}: export {name} lacks the oxvdb_ prefix"
            );
            let open = at + src[at..].find('{').unwrap();
            let body = src[open + 1..].trim_start();
            if body.starts_with("// The fast path:") {
                let op = name.rsplit(' ').next().unwrap().trim_end_matches(">]");
                let call = format!("{op}_full>](");
                let end = body.find("\n        }\n").expect("end of the export");
                assert!(
                    body[..end].contains(&call),
                    "{path:?}: the fast path of {name} does not fall back to {call}"
                );
                fast += 1;
            } else {
                assert!(
                    body.starts_with("boundary(||"),
                    "{path:?}: {name} does not start with the boundary call"
                );
            }
            found += 1;
        }
        for (at, _) in src.match_indices("_full>](") {
            let line_start = src[..at].rfind('\n').map_or(0, |i| i + 1);
            if !src[line_start..at].trim_start().starts_with("unsafe fn ") {
                continue;
            }
            let open = at + src[at..].find('{').unwrap();
            assert!(
                src[open + 1..].trim_start().starts_with("boundary(||"),
                "{path:?}: the full path at byte {at} does not start with the boundary call"
            );
        }
        assert_eq!(
            found, exports,
            "{path:?}: #[unsafe(no_mangle)] on a non-function"
        );
        checked += found;
    }
    assert!(checked >= 50, "only {checked} exports found");
    assert!(fast >= 1, "no fast path found");
}

#[test]
fn status_values_are_fixed() {
    for (i, s) in oxvdb_status::ALL.iter().enumerate() {
        assert_eq!(*s as u32, i as u32);
        // SAFETY: returns a static NUL-terminated string.
        let name = unsafe { CStr::from_ptr(oxvdb_status_name(i as u32)) };
        assert!(name.to_str().unwrap().starts_with("OXVDB_STATUS_"));
    }
    assert_eq!(OXVDB_STATUS_STALE as u32, 15);
    // SAFETY: as above.
    let unknown = unsafe { CStr::from_ptr(oxvdb_status_name(9999)) };
    assert_eq!(unknown.to_str().unwrap(), "OXVDB_STATUS_UNKNOWN");
}

#[test]
fn header_version_matches_the_crate() {
    let header = include_str!("../../include/oxvdb.h");
    for (part, value) in [
        ("MAJOR", env!("CARGO_PKG_VERSION_MAJOR")),
        ("MINOR", env!("CARGO_PKG_VERSION_MINOR")),
        ("PATCH", env!("CARGO_PKG_VERSION_PATCH")),
    ] {
        let line = format!("#define OXVDB_VERSION_{part} {value}\n");
        assert!(
            header.contains(&line),
            "header lacks {line:?}: update cbindgen.toml"
        );
    }
    // SAFETY: returns a static NUL-terminated string.
    let v = unsafe { CStr::from_ptr(super::oxvdb_version()) };
    assert_eq!(v.to_str().unwrap(), env!("CARGO_PKG_VERSION"));
}

#[test]
fn handle_checks() {
    let g = new_grid(0.0);
    let mut d = ptr::null_mut();
    // SAFETY: valid output pointer.
    assert_eq!(unsafe { oxvdb_grid_f64_new(0.0, &mut d) }, OXVDB_STATUS_OK);
    let mut n = 0u64;
    // SAFETY: the pointers are handles of this library or NULL, as the tests require.
    unsafe {
        assert_eq!(
            oxvdb_grid_f32_leaf_count(d.cast(), &mut n),
            OXVDB_STATUS_WRONG_HANDLE_TYPE
        );
        assert!(last_error().contains("expected a oxvdb_grid_f32, got a oxvdb_grid_f64"));
        assert_eq!(
            oxvdb_grid_f32_leaf_count(ptr::null(), &mut n),
            OXVDB_STATUS_NULL_POINTER
        );
        assert_eq!(
            oxvdb_grid_f32_leaf_count(g, ptr::null_mut()),
            OXVDB_STATUS_NULL_POINTER
        );
        assert!(last_error().contains("count_out"));
        // Mutable, as a real handle is: the header check reads it through atomics.
        let mut junk = [0u64; 4];
        assert_eq!(
            oxvdb_grid_f32_leaf_count(junk.as_mut_ptr().cast(), &mut n),
            OXVDB_STATUS_INVALID_HANDLE
        );
        assert_eq!(oxvdb_grid_f64_free(d), OXVDB_STATUS_OK);
        assert_eq!(oxvdb_grid_f64_free(d), OXVDB_STATUS_FREED_HANDLE);
        // Freed whatever type is expected (tests on other threads may reuse the slot).
        assert_eq!(
            oxvdb_grid_f32_leaf_count(d.cast(), &mut n),
            OXVDB_STATUS_FREED_HANDLE
        );
        assert!(last_error().contains("freed"));
        assert_eq!(oxvdb_grid_f32_free(ptr::null_mut()), OXVDB_STATUS_OK);
        assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
        assert_eq!(
            oxvdb_grid_f32_leaf_count(g, &mut n),
            OXVDB_STATUS_FREED_HANDLE
        );
    }
}

/// A panic while a grid is borrowed for writing poisons it; a panic in a read does not.
#[test]
fn panicking_mutation_poisons_the_handle() {
    let g = new_grid(1.0);
    let status: oxvdb_status = boundary(|| {
        // SAFETY: `g` is a live grid used by this thread only.
        let mut body = unsafe { body_mut(g, "grid")? };
        body.tree_mut().clear();
        panic!("injected failure");
    });
    assert_eq!(status, OXVDB_STATUS_PANIC);
    assert!(last_error().contains("injected failure"));
    let mut v = 0.0;
    // SAFETY: `g` is a (poisoned) grid handle; valid output pointers.
    unsafe {
        assert_eq!(
            oxvdb_grid_f32_get(g, c(0, 0, 0), &mut v),
            OXVDB_STATUS_POISONED
        );
        assert!(last_error().contains("panicked"));
        assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
    }
}

/// The epoch check: an accessor that cached a leaf never reads it after clear, prune,
/// fill or add_tile freed it, nor through a pointer that a grid write re-borrowed
/// (`cargo +nightly miri test --lib capi::tests` checks the latter).
#[test]
fn accessor_forgets_freed_nodes() {
    let g = new_grid(-1.0);
    let mut acc = ptr::null_mut();
    // SAFETY: live grid, valid pointers; one thread.
    unsafe {
        assert_eq!(oxvdb_accessor_f32_new(g, &mut acc), OXVDB_STATUS_OK);
        for i in 0..8 {
            assert_eq!(
                oxvdb_accessor_f32_set(acc, c(i, 1, 2), i as f32),
                OXVDB_STATUS_OK
            );
        }
        assert_eq!(get(acc, c(3, 1, 2)), 3.0);
        assert_eq!(oxvdb_grid_f32_clear(g), OXVDB_STATUS_OK);
        assert_eq!(get(acc, c(3, 1, 2)), -1.0);

        let bbox = oxvdb_bbox {
            min: c(0, 0, 0),
            max: c(7, 7, 7),
        };
        assert_eq!(
            oxvdb_accessor_f32_set(acc, c(1, 1, 1), 5.0),
            OXVDB_STATUS_OK
        );
        assert_eq!(get(acc, c(1, 1, 1)), 5.0);
        assert_eq!(oxvdb_grid_f32_fill(g, bbox, 2.0, true), OXVDB_STATUS_OK);
        assert_eq!(get(acc, c(1, 1, 1)), 2.0);
        assert_eq!(oxvdb_grid_f32_set(g, c(1, 1, 1), 2.5), OXVDB_STATUS_OK);
        assert_eq!(get(acc, c(1, 1, 1)), 2.5);
        assert_eq!(oxvdb_grid_f32_set(g, c(1, 1, 1), 2.0), OXVDB_STATUS_OK);
        assert_eq!(oxvdb_grid_f32_prune(g, 0.0), OXVDB_STATUS_OK);
        let mut leaves = 9;
        assert_eq!(oxvdb_grid_f32_leaf_count(g, &mut leaves), OXVDB_STATUS_OK);
        assert_eq!(leaves, 0);
        assert_eq!(get(acc, c(1, 1, 1)), 2.0);
        assert_eq!(
            oxvdb_accessor_f32_set(acc, c(1, 1, 1), 7.0),
            OXVDB_STATUS_OK
        );
        assert_eq!(
            oxvdb_grid_f32_add_tile(g, 2, c(0, 0, 0), 4.0, false),
            OXVDB_STATUS_OK
        );
        assert_eq!(get(acc, c(1, 1, 1)), 4.0);
        assert_eq!(
            oxvdb_accessor_f32_set(acc, c(1, 1, 1), 8.0),
            OXVDB_STATUS_OK
        );
        let mut v = 0.0;
        assert_eq!(oxvdb_grid_f32_get(g, c(1, 1, 1), &mut v), OXVDB_STATUS_OK);
        assert_eq!(v, 8.0);

        assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
        assert_eq!(
            oxvdb_accessor_f32_get(acc, c(1, 1, 1), &mut v),
            OXVDB_STATUS_FREED_HANDLE
        );
        assert_eq!(oxvdb_accessor_f32_free(acc), OXVDB_STATUS_OK);
    }
}

#[test]
fn iterators_and_cursors_go_stale() {
    let g = new_grid(0.0);
    // SAFETY: live handles, valid pointers; one thread.
    unsafe {
        for i in 0..20 {
            assert_eq!(
                oxvdb_grid_f32_set(g, c(i * 5, 0, 0), i as f32),
                OXVDB_STATUS_OK
            );
        }
        let (mut it, mut cur) = (ptr::null_mut(), ptr::null_mut());
        assert_eq!(
            oxvdb_value_iter_f32_new(g, 7, &mut it),
            OXVDB_STATUS_INVALID_ENUM
        );
        assert!(it.is_null());
        assert_eq!(oxvdb_value_iter_f32_new(g, 0, &mut it), OXVDB_STATUS_OK);
        assert_eq!(oxvdb_leaf_cursor_f32_new(g, &mut cur), OXVDB_STATUS_OK);
        let mut coords = [oxvdb_coord::default(); 8];
        let mut values = [0f32; 8];
        let mut n = 0;
        assert_eq!(
            oxvdb_value_iter_f32_next_chunk(
                it,
                8,
                coords.as_mut_ptr(),
                values.as_mut_ptr(),
                ptr::null_mut(),
                &mut n
            ),
            OXVDB_STATUS_OK
        );
        assert_eq!(n, 8);
        assert_eq!(coords[3], c(15, 0, 0));
        assert_eq!(values[3], 3.0);
        let mut count = 0;
        assert_eq!(
            oxvdb_leaf_cursor_f32_count(cur, &mut count),
            OXVDB_STATUS_OK
        );
        assert_eq!(count, 12);
        let mut leaf = std::mem::MaybeUninit::<oxvdb_leaf_f32>::uninit();
        assert_eq!(
            oxvdb_leaf_cursor_f32_at(cur, 1, leaf.as_mut_ptr()),
            OXVDB_STATUS_OK
        );
        let leaf = leaf.assume_init();
        assert_eq!(leaf.origin, c(8, 0, 0));
        assert_eq!(*leaf.values.add(64 * 2), 2.0);
        assert_eq!(*leaf.value_mask, 0);
        assert_eq!(*leaf.value_mask.add(2), 1);

        assert_eq!(
            oxvdb_grid_f32_set_name(g, c"renamed".as_ptr()),
            OXVDB_STATUS_OK
        );
        assert_eq!(
            oxvdb_value_iter_f32_next_chunk(
                it,
                8,
                coords.as_mut_ptr(),
                values.as_mut_ptr(),
                ptr::null_mut(),
                &mut n
            ),
            OXVDB_STATUS_OK
        );
        assert_eq!(oxvdb_grid_f32_set(g, c(1, 1, 1), 1.0), OXVDB_STATUS_OK);
        let mut found = false;
        let mut item = std::mem::MaybeUninit::uninit();
        assert_eq!(
            oxvdb_value_iter_f32_next(it, item.as_mut_ptr(), &mut found),
            OXVDB_STATUS_STALE
        );
        assert_eq!(
            oxvdb_leaf_cursor_f32_count(cur, &mut count),
            OXVDB_STATUS_STALE
        );
        assert_eq!(oxvdb_value_iter_f32_free(it), OXVDB_STATUS_OK);
        assert_eq!(oxvdb_leaf_cursor_f32_free(cur), OXVDB_STATUS_OK);
        assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
    }
}

/// `_next` answers from its fast path while the grid is alive and unchanged and the
/// current leaf has voxels left, and from the full path otherwise: the same items as
/// `_next_chunk` across leaves, then STALE once the tree changed and FREED_HANDLE once
/// the grid is gone.
/// `_get` answers from its cached leaf the same values, and not from a leaf a change
/// freed.
#[test]
fn fast_paths_agree_with_the_full_paths() {
    let g = new_grid(0.0);
    // SAFETY: live handles and valid pointers throughout; each freed once.
    unsafe {
        // 1300 voxels over several leaves: `_next` steps inside a leaf on its fast path and
        // walks on to the next leaf on its full path.
        let pts: Vec<oxvdb_coord> = (0..1300).map(|i| c(i % 37, i / 37, -(i % 5))).collect();
        let vals: Vec<f32> = (0..1300).map(|i| i as f32).collect();
        assert_eq!(
            oxvdb_grid_f32_set_batch(g, pts.as_ptr(), vals.as_ptr(), pts.len()),
            OXVDB_STATUS_OK
        );
        let mut all = ptr::null_mut();
        assert_eq!(oxvdb_value_iter_f32_new(g, 0, &mut all), OXVDB_STATUS_OK);
        let mut coords = vec![oxvdb_coord::default(); 2000];
        let mut values = vec![0f32; 2000];
        let mut n = 0;
        assert_eq!(
            oxvdb_value_iter_f32_next_chunk(
                all,
                2000,
                coords.as_mut_ptr(),
                values.as_mut_ptr(),
                ptr::null_mut(),
                &mut n
            ),
            OXVDB_STATUS_OK
        );
        assert_eq!(n, 1300);
        let mut it = ptr::null_mut();
        assert_eq!(oxvdb_value_iter_f32_new(g, 0, &mut it), OXVDB_STATUS_OK);
        let mut acc = ptr::null_mut();
        assert_eq!(oxvdb_accessor_f32_new(g, &mut acc), OXVDB_STATUS_OK);
        let mut item = std::mem::MaybeUninit::uninit();
        let mut found = false;
        for k in 0..n {
            assert_eq!(
                oxvdb_value_iter_f32_next(it, item.as_mut_ptr(), &mut found),
                OXVDB_STATUS_OK
            );
            assert!(found);
            let i: oxvdb_value_item_f32 = item.assume_init();
            assert_eq!((i.coord, i.value), (coords[k], values[k]));
            assert_eq!(get(acc, i.coord), i.value);
        }
        assert_eq!(
            oxvdb_value_iter_f32_next(it, item.as_mut_ptr(), &mut found),
            OXVDB_STATUS_OK
        );
        assert!(!found);
        // A NULL output goes to the full path and its error.
        assert_eq!(
            oxvdb_value_iter_f32_next(it, ptr::null_mut(), &mut found),
            OXVDB_STATUS_NULL_POINTER
        );
        // An iterator inside its first leaf and an accessor with a cached leaf.
        let mut again = ptr::null_mut();
        assert_eq!(oxvdb_value_iter_f32_new(g, 0, &mut again), OXVDB_STATUS_OK);
        assert_eq!(
            oxvdb_value_iter_f32_next(again, item.as_mut_ptr(), &mut found),
            OXVDB_STATUS_OK
        );
        assert_eq!(get(acc, coords[0]), values[0]);
        // A change to the tree: the waiting items are stale.
        let mut changed = ptr::null_mut();
        assert_eq!(
            oxvdb_value_iter_f32_new(g, 0, &mut changed),
            OXVDB_STATUS_OK
        );
        assert_eq!(
            oxvdb_value_iter_f32_next(changed, item.as_mut_ptr(), &mut found),
            OXVDB_STATUS_OK
        );
        assert_eq!(oxvdb_grid_f32_set(g, c(500, 0, 0), 1.0), OXVDB_STATUS_OK);
        assert_eq!(
            oxvdb_value_iter_f32_next(changed, item.as_mut_ptr(), &mut found),
            OXVDB_STATUS_STALE
        );
        // A fill that turns the accessor's cached leaf into a tile: `_get` reads the tile.
        let o = coords[0];
        let (x, y, z) = (o.x & !7, o.y & !7, o.z & !7);
        let leaf = oxvdb_bbox {
            min: c(x, y, z),
            max: c(x + 7, y + 7, z + 7),
        };
        assert_eq!(get(acc, o), values[0]);
        assert_eq!(oxvdb_grid_f32_fill(g, leaf, 9.0, true), OXVDB_STATUS_OK);
        assert_eq!(get(acc, o), 9.0);
        // The grid freed: the iterator and the accessor refuse.
        assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
        assert_eq!(
            oxvdb_value_iter_f32_next(again, item.as_mut_ptr(), &mut found),
            OXVDB_STATUS_FREED_HANDLE
        );
        let mut v = 0f32;
        assert_eq!(
            oxvdb_accessor_f32_get(acc, coords[0], &mut v),
            OXVDB_STATUS_FREED_HANDLE
        );
        for h in [it, all, again, changed] {
            assert_eq!(oxvdb_value_iter_f32_free(h), OXVDB_STATUS_OK);
        }
        assert_eq!(oxvdb_accessor_f32_free(acc), OXVDB_STATUS_OK);
    }
}

/// The header's layout macros agree with the library's.
#[test]
fn header_layout_matches_the_library() {
    let header = include_str!("../../include/oxvdb.h");
    for line in [
        format!("#define OXVDB_ACCESSOR_PREFIX_VERSION {PREFIX_VERSION}\n"),
        format!("#define OXVDB_HANDLE_ADDRESS_BITS {ADDRESS_BITS}\n"),
        format!("#define OXVDB_ACCESSOR_TAG {:#X}u\n", tag(ACCESSOR, 0)),
    ] {
        assert!(
            header.contains(&line),
            "header lacks {line:?}: update cbindgen.toml"
        );
    }
}

/// The prefix of accessor `a` as the header's `oxvdb_accessor_prefix_of` finds it: through
/// the slot, if the slot's state is that of a live accessor of type `index`. A raw
/// pointer, as C holds it: a reference kept across library calls would be invalidated by
/// the calls' own borrows of the body (Miri's Stacked Borrows).
///
/// # Safety
/// `a` is a handle of this library.
unsafe fn prefix_of(a: *mut oxvdb_accessor_f32, index: u32) -> Option<*mut oxvdb_accessor_prefix> {
    let slot = a
        .map_addr(|h| h & ((1 << ADDRESS_BITS) - 1))
        .cast::<oxvdb_handle_slot>();
    let live = u64::from(PREFIX_VERSION) << 48
        | ((a.addr() >> ADDRESS_BITS) as u64) << 32
        | u64::from(tag(ACCESSOR, index));
    // SAFETY: slots are never freed; the body of a live accessor starts with its prefix.
    unsafe { ((*slot).state == live).then(|| (*slot).body.cast::<oxvdb_accessor_prefix>()) }
}

/// Where the header's inline functions would serve `xyz` from (as
/// `oxvdb_accessor_prefix_voxel`): its offset in the prefix's leaf, [`PREFIX_NODE`] + its
/// slot in the prefix's lower node if that slot is a tile, [`PREFIX_TILE`] in the
/// prefix's tile region; `None` if none holds it or the grid is freed or changed.
///
/// # Safety
/// `p` is the prefix of a live accessor.
unsafe fn prefix_voxel(p: *const oxvdb_accessor_prefix, xyz: oxvdb_coord) -> Option<usize> {
    // SAFETY: a live accessor's prefix (the caller's guarantee), read during this call only.
    let p = unsafe { &*p };
    let within = |o: oxvdb_coord, m: i32| (xyz.x & m, xyz.y & m, xyz.z & m) == (o.x, o.y, o.z);
    // SAFETY: the grid's slot is never freed; its body is read only while it is live.
    let fresh = unsafe { *p.grid_state == p.grid_live && *p.grid_epoch == p.epoch };
    if within(p.leaf_origin, !7) {
        fresh.then_some(((xyz.x & 7) << 6 | (xyz.y & 7) << 3 | (xyz.z & 7)) as usize)
    } else if within(p.node_origin, !127) {
        let s = ((xyz.x & 127) >> 3 << 8 | (xyz.y & 127) >> 3 << 4 | (xyz.z & 127) >> 3) as usize;
        // SAFETY: the node pointers of a fresh prefix point to the cached node's masks.
        (fresh && unsafe { *p.node_child_mask.add(s >> 6) } >> (s & 63) & 1 == 0)
            .then_some(PREFIX_NODE + s)
    } else {
        (fresh && within(p.tile_origin, p.tile_mask)).then_some(PREFIX_TILE)
    }
}

/// The header's OXVDB_PREFIX_TILE and OXVDB_PREFIX_NODE.
const PREFIX_TILE: usize = 512;
const PREFIX_NODE: usize = 1024;

/// A `_get` that no leaf answers is answered inline from there on: a tile of the cached
/// lower node from the node's own tile values, an upper node's tile or the root's
/// background from the region the prefix shows with the value `_get` gave; a write or a
/// change of the grid takes them away.
#[test]
fn prefix_shows_the_tiles_around_a_get() {
    let g = new_grid(-1.0);
    // SAFETY: live handles and valid pointers throughout; each freed once; one thread.
    unsafe {
        let mut a = ptr::null_mut();
        assert_eq!(oxvdb_accessor_f32_new(g, &mut a), OXVDB_STATUS_OK);
        let p = prefix_of(a, 0).expect("a live accessor's prefix");
        assert_eq!(
            oxvdb_grid_f32_add_tile(g, 1, c(64, 0, 0), 2.0, true),
            OXVDB_STATUS_OK
        );
        assert_eq!(
            oxvdb_grid_f32_add_tile(g, 2, c(256, 0, 0), 3.0, false),
            OXVDB_STATUS_OK
        );
        assert_eq!(get(a, c(65, 1, 2)), 2.0);
        let s = (64 >> 3) << 8;
        assert_eq!(prefix_voxel(p, c(71, 7, 7)), Some(PREFIX_NODE + s));
        assert_eq!(*(*p).node_tiles.cast::<f32>().add(s), 2.0);
        assert_eq!(*(*p).node_value_mask.add(s >> 6) >> (s & 63) & 1, 1);
        assert_eq!(prefix_voxel(p, c(72, 7, 7)), Some(PREFIX_NODE + s + 256));
        assert_eq!(*(*p).node_tiles.cast::<f32>().add(s + 256), -1.0);
        for (xyz, value, origin, side) in [
            (c(300, 10, 10), 3.0, c(256, 0, 0), 128),
            (c(5000, -5000, 5000), -1.0, c(4096, -8192, 4096), 4096),
        ] {
            assert_eq!(get(a, xyz), value);
            let (t, m) = ((*p).tile_origin, (*p).tile_mask);
            assert_eq!(
                ((t.x, t.y, t.z), m),
                ((origin.x, origin.y, origin.z), !(side - 1))
            );
            assert_eq!((*p).tile_value.as_f32, value);
            let far = c(origin.x + side - 1, origin.y, origin.z + side - 1);
            assert_eq!(prefix_voxel(p, far), Some(PREFIX_TILE));
            assert_eq!(
                prefix_voxel(p, c(origin.x + side, origin.y, origin.z)),
                None
            );
        }
        assert_eq!(
            oxvdb_grid_f32_set(g, c(5000, -5000, 5000), 4.0),
            OXVDB_STATUS_OK
        );
        assert_eq!(prefix_voxel(p, c(5001, -5000, 5000)), None);
        assert_eq!(oxvdb_accessor_f32_set(a, c(70, 0, 0), 5.0), OXVDB_STATUS_OK);
        assert_eq!((*p).tile_origin.x, 1);
        assert_eq!(oxvdb_accessor_f32_free(a), OXVDB_STATUS_OK);
    }
    // SAFETY: a live grid handle.
    assert_eq!(unsafe { oxvdb_grid_f32_free(g) }, OXVDB_STATUS_OK);
}

/// What the header's inline functions do, done from Rust so that Miri checks that the
/// prefix's pointers may be read and written as they do: hits, writes in place with their
/// epoch bump, a write through another accessor, a freed grid and a stale accessor whose
/// slot holds a new one.
#[test]
fn prefix_serves_what_the_inline_functions_do() {
    let g = new_grid(-1.0);
    // SAFETY: live handles and valid pointers throughout; each freed once; one thread.
    unsafe {
        let (mut a, mut b) = (ptr::null_mut(), ptr::null_mut());
        assert_eq!(oxvdb_accessor_f32_new(g, &mut a), OXVDB_STATUS_OK);
        assert_eq!(oxvdb_accessor_f32_new(g, &mut b), OXVDB_STATUS_OK);
        assert!(prefix_of(a, 1).is_none() && prefix_of(g.cast(), 0).is_none());
        let p = prefix_of(a, 0).expect("a live accessor's prefix");
        assert!(prefix_voxel(p, c(1, 2, 3)).is_none());
        assert_eq!(oxvdb_accessor_f32_set(a, c(1, 2, 3), 5.0), OXVDB_STATUS_OK);
        assert_eq!((*p).writable, 1);
        // An inline write: the value, the mask bit and the epoch.
        let i = prefix_voxel(p, c(1, 2, 4)).expect("a hit");
        *(*p).values.cast::<f32>().add(i) = 6.0;
        *(*p).value_mask.add(i >> 6) |= 1 << (i & 63);
        *(*p).grid_epoch += 1;
        (*p).epoch = *(*p).grid_epoch;
        // The library's calls see it and keep the cache.
        assert_eq!(get(a, c(1, 2, 4)), 6.0);
        assert_eq!(get(b, c(1, 2, 4)), 6.0);
        let i = prefix_voxel(p, c(1, 2, 3)).expect("a hit after the accessor's own read");
        assert_eq!(*(*p).values.cast::<f32>().add(i), 5.0);
        assert_eq!((*p).writable, 0);
        // A write through another accessor: the prefix no longer answers, the call does.
        assert_eq!(oxvdb_accessor_f32_set(b, c(1, 2, 3), 7.0), OXVDB_STATUS_OK);
        assert!(prefix_voxel(p, c(1, 2, 3)).is_none());
        assert_eq!(get(a, c(1, 2, 3)), 7.0);
        let i = prefix_voxel(p, c(1, 2, 3)).expect("a hit again");
        assert_eq!(*(*p).values.cast::<f32>().add(i), 7.0);
        // A freed grid: no answer, and every call (clear too) fails.
        assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
        assert!(prefix_voxel(p, c(1, 2, 3)).is_none());
        assert_eq!(oxvdb_accessor_f32_clear(a), OXVDB_STATUS_FREED_HANDLE);
        // A freed accessor: its slot refuses it, also once another handle reuses it.
        assert_eq!(oxvdb_accessor_f32_free(a), OXVDB_STATUS_OK);
        assert!(prefix_of(a, 0).is_none());
        let g2 = new_grid(0.0);
        let mut a2 = ptr::null_mut();
        assert_eq!(oxvdb_accessor_f32_new(g2, &mut a2), OXVDB_STATUS_OK);
        assert_ne!(a2, a);
        assert!(prefix_of(a, 0).is_none());
        let mut v = 0.0;
        assert_eq!(
            oxvdb_accessor_f32_get(a, c(0, 0, 0), &mut v),
            OXVDB_STATUS_FREED_HANDLE
        );
        assert_eq!(oxvdb_accessor_f32_free(a), OXVDB_STATUS_FREED_HANDLE);
        assert_eq!(get(a2, c(0, 0, 0)), 0.0);
        for h in [a2, b] {
            assert_eq!(oxvdb_accessor_f32_free(h), OXVDB_STATUS_OK);
        }
        assert_eq!(oxvdb_grid_f32_free(g2), OXVDB_STATUS_OK);
    }
}

/// A handle sent to another thread.
#[derive(Clone, Copy)]
struct Shared(*mut oxvdb_accessor_f32);
// SAFETY: handles may move between threads (the header's rule 3).
unsafe impl Send for Shared {}

/// Freed slots are reused under a new generation: a stale handle, and an accessor's link
/// to a freed grid, fail with FREED_HANDLE whoever holds the slot now, and two frees of
/// one handle racing on two threads free it once.
#[test]
fn slots_are_reused_under_a_new_generation() {
    let handles: Vec<usize> = (0..if cfg!(miri) { 8 } else { 64 })
        .map(|_| {
            let g = new_grid(0.0);
            let mut a = ptr::null_mut();
            // SAFETY: a live grid, valid pointers; the handles are freed once.
            unsafe {
                assert_eq!(oxvdb_accessor_f32_new(g, &mut a), OXVDB_STATUS_OK);
                assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
                // The grid's slot is reused now or soon; the link sees the generation.
                let g2 = new_grid(1.0);
                let mut v = 0.0;
                assert_eq!(
                    oxvdb_accessor_f32_get(a, c(0, 0, 0), &mut v),
                    OXVDB_STATUS_FREED_HANDLE
                );
                assert_eq!(oxvdb_grid_f32_free(g2), OXVDB_STATUS_OK);
                assert_eq!(oxvdb_accessor_f32_free(a), OXVDB_STATUS_OK);
            }
            a.addr()
        })
        .collect();
    // Slots were reused (each iteration frees what it made): far fewer slots than handles.
    let mut slots: Vec<usize> = handles
        .iter()
        .map(|h| h & ((1 << ADDRESS_BITS) - 1))
        .collect();
    slots.sort_unstable();
    slots.dedup();
    assert!(
        slots.len() < handles.len() / 2,
        "{} slots for {} handles",
        slots.len(),
        handles.len()
    );
    let g = new_grid(0.0);
    for _ in 0..if cfg!(miri) { 2 } else { 50 } {
        let mut a = ptr::null_mut();
        // SAFETY: a live grid, valid pointers.
        let status = unsafe { oxvdb_accessor_f32_new(g, &mut a) };
        assert_eq!(status, OXVDB_STATUS_OK);
        let a = Shared(a);
        let statuses: Vec<oxvdb_status> = std::thread::scope(|s| {
            let frees: Vec<_> = (0..2)
                .map(|_| {
                    s.spawn(move || {
                        let a = a;
                        // SAFETY: a handle of this library; only frees race on it.
                        unsafe { oxvdb_accessor_f32_free(a.0) }
                    })
                })
                .collect();
            frees.into_iter().map(|t| t.join().unwrap()).collect()
        });
        let mut statuses = statuses;
        statuses.sort_unstable_by_key(|s| *s as u32);
        assert_eq!(statuses, [OXVDB_STATUS_OK, OXVDB_STATUS_FREED_HANDLE]);
    }
    // SAFETY: a live grid.
    assert_eq!(unsafe { oxvdb_grid_f32_free(g) }, OXVDB_STATUS_OK);
}

/// A poisoned grid or accessor: the prefix no longer answers (the slots' states carry
/// the poison bit), and the calls report POISONED.
#[test]
fn poison_stops_the_prefix() {
    let g = new_grid(0.0);
    let (mut a, mut b) = (ptr::null_mut(), ptr::null_mut());
    // SAFETY: live handles and valid pointers throughout; one thread; each freed once.
    unsafe {
        assert_eq!(oxvdb_accessor_f32_new(g, &mut a), OXVDB_STATUS_OK);
        assert_eq!(oxvdb_accessor_f32_new(g, &mut b), OXVDB_STATUS_OK);
        for acc in [a, b] {
            assert_eq!(
                oxvdb_accessor_f32_set(acc, c(1, 1, 1), 2.0),
                OXVDB_STATUS_OK
            );
        }
        assert!(prefix_voxel(prefix_of(b, 0).unwrap(), c(1, 1, 2)).is_some());
        // A panic while `a` is borrowed for writing poisons `a` only.
        let status: oxvdb_status = boundary(|| {
            let _body = body_mut(a, "accessor")?;
            panic!("injected failure");
        });
        assert_eq!(status, OXVDB_STATUS_PANIC);
        assert!(prefix_of(a, 0).is_none());
        let mut v = 0.0;
        assert_eq!(
            oxvdb_accessor_f32_get(a, c(1, 1, 1), &mut v),
            OXVDB_STATUS_POISONED
        );
        let p = prefix_of(b, 0).unwrap();
        assert!(prefix_voxel(p, c(1, 1, 2)).is_some());
        // A panic while the grid is borrowed for writing poisons the grid.
        let status: oxvdb_status = boundary(|| {
            let _body = body_mut(g, "grid")?;
            panic!("injected failure");
        });
        assert_eq!(status, OXVDB_STATUS_PANIC);
        assert!(prefix_voxel(p, c(1, 1, 2)).is_none());
        assert_eq!(
            oxvdb_accessor_f32_get(b, c(1, 1, 1), &mut v),
            OXVDB_STATUS_POISONED
        );
        for acc in [a, b] {
            assert_eq!(oxvdb_accessor_f32_free(acc), OXVDB_STATUS_OK);
        }
        assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
    }
}

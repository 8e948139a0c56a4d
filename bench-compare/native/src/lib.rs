//! Native-mode rows of bench-compare: the Rust engine itself, driven from the C++ side.
//! Every `oxbn_*` function runs one whole workload and returns a checksum.
#![allow(clippy::missing_safety_doc)]

use oxvdb::prelude::*;
use oxvdb::tools::narrow_band_sphere;
use std::slice;

pub struct Bn(Tree543<f32>);

unsafe fn coords<'a>(p: *const [i32; 3], n: usize) -> &'a [[i32; 3]] {
    if n == 0 { &[] } else { unsafe { slice::from_raw_parts(p, n) } }
}
#[inline(always)]
fn c(p: &[i32; 3]) -> Coord {
    Coord::new(p[0], p[1], p[2])
}

/// The same narrow-band sphere as the C++ side builds (src/tools/sphere.rs).
#[unsafe(no_mangle)]
pub extern "C" fn oxbn_sphere_new(radius: f32, half_width: f32) -> *mut Bn {
    Box::into_raw(Box::new(Bn(narrow_band_sphere(radius, half_width))))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_free(t: *mut Bn) {
    if !t.is_null() {
        drop(unsafe { Box::from_raw(t) });
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_active_voxel_count(t: *const Bn) -> u64 {
    unsafe { &*t }.0.active_voxel_count()
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_mem_usage(t: *const Bn) -> u64 {
    unsafe { &*t }.0.mem_usage() as u64
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_lookup_accessor(t: *const Bn, p: *const [i32; 3], n: usize) -> f64 {
    let tree = &unsafe { &*t }.0;
    let mut acc = tree.read_accessor();
    let mut s = 0.0f64;
    for q in unsafe { coords(p, n) } {
        s += acc.get_value(c(q)) as f64;
    }
    s
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_lookup_tree(t: *const Bn, p: *const [i32; 3], n: usize) -> f64 {
    let tree = &unsafe { &*t }.0;
    let mut s = 0.0f64;
    for q in unsafe { coords(p, n) } {
        s += tree.get_value(c(q)) as f64;
    }
    s
}
/// Inserts into a new empty tree (background 0) with a write accessor; returns the
/// active voxel count, and the tree through `out` (free with oxbn_free).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_insert(
    p: *const [i32; 3],
    v: *const f32,
    n: usize,
    out: *mut *mut Bn,
) -> f64 {
    let mut tree = Tree543::<f32>::new(0.0);
    {
        let mut acc = tree.write_accessor();
        let vals = if n == 0 { &[][..] } else { unsafe { slice::from_raw_parts(v, n) } };
        for (q, &x) in unsafe { coords(p, n) }.iter().zip(vals) {
            acc.set_value(c(q), x);
        }
    }
    let count = tree.active_voxel_count() as f64;
    unsafe { *out = Box::into_raw(Box::new(Bn(tree))) };
    count
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_sum_value_on(t: *const Bn) -> f64 {
    let mut s = 0.0f64;
    for it in unsafe { &*t }.0.iter_value_on() {
        s += it.value as f64;
    }
    s
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_sum_leaves(t: *const Bn) -> f64 {
    let mut s = 0.0f64;
    for leaf in unsafe { &*t }.0.leaves() {
        let vals = leaf.values_slice().expect("f32 leaves store values");
        for (w, &word) in leaf.value_mask_words().iter().enumerate() {
            let mut bits = word;
            while bits != 0 {
                s += vals[w * 64 + bits.trailing_zeros() as usize] as f64;
                bits &= bits - 1;
            }
        }
    }
    s
}
/// 7-point Laplacian at every active voxel, the 7 points read through one accessor.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_laplacian(t: *const Bn) -> f64 {
    let tree = &unsafe { &*t }.0;
    let mut acc = tree.read_accessor();
    let mut s = 0.0f64;
    for leaf in tree.leaves() {
        for (w, &word) in leaf.value_mask_words().iter().enumerate() {
            let mut bits = word;
            while bits != 0 {
                let p = leaf.offset_to_coord(w * 64 + bits.trailing_zeros() as usize);
                bits &= bits - 1;
                let g = |acc: &mut _, dx, dy, dz| -> f32 {
                    let acc: &mut oxvdb::tree::ReadAccessor<'_, _> = acc;
                    acc.get_value(p.offset(dx, dy, dz))
                };
                let v0 = g(&mut acc, 0, 0, 0);
                let l = g(&mut acc, -1, 0, 0) + g(&mut acc, 1, 0, 0) + g(&mut acc, 0, -1, 0)
                    + g(&mut acc, 0, 1, 0) + g(&mut acc, 0, 0, -1) + g(&mut acc, 0, 0, 1)
                    - 6.0 * v0;
                s += l as f64;
            }
        }
    }
    s
}

//! Native-mode rows of bench-compare: the Rust engine itself, driven from the C++ side.
//! Every `oxbn_*` function runs one whole workload and returns a checksum.
#![allow(clippy::missing_safety_doc)]

use glam::Vec3;
use oxvdb::io::{Compression, FileWriter, VdbReader, WriteOptions};
use oxvdb::math::stencil::{SevenPoint, Stencil, Weno19};
use oxvdb::prelude::*;
use oxvdb::tools::{
    NearestNeighbors, TilePolicy, csg_union, dilate_active_values, level_set_sphere,
    narrow_band_sphere, operators, signed_flood_fill,
};
use std::ffi::{CStr, c_char};
use std::fs::File;
use std::io::BufWriter;
use std::slice;

/// A grid of the native rows (its tree is what most workloads use).
pub struct Bn(Grid<f32>);

fn boxed(tree: Tree543<f32>) -> *mut Bn {
    let mut grid = Grid::new(tree.background());
    grid.tree = tree;
    grid.name = "sphere".into();
    Box::into_raw(Box::new(Bn(grid)))
}

unsafe fn coords<'a>(p: *const [i32; 3], n: usize) -> &'a [[i32; 3]] {
    if n == 0 {
        &[]
    } else {
        unsafe { slice::from_raw_parts(p, n) }
    }
}
#[inline(always)]
fn c(p: &[i32; 3]) -> Coord {
    Coord::new(p[0], p[1], p[2])
}

/// The exact checksum of the rows that return values unchanged (lookups, iteration,
/// inserts): the sum of the values' bit patterns, as the C++ side's `Bits`.
#[derive(Default)]
struct Bits(u64);

impl Bits {
    #[inline(always)]
    fn add(&mut self, v: f32) {
        self.0 = self.0.wrapping_add(v.to_bits() as u64);
    }
    /// The sum's low 52 bits, exact in a double.
    fn get(&self) -> f64 {
        (self.0 & ((1 << 52) - 1)) as f64
    }
}

/// The same narrow-band sphere as the C++ side builds (src/tools/sphere.rs).
#[unsafe(no_mangle)]
pub extern "C" fn oxbn_sphere_new(radius: f32, half_width: f32) -> *mut Bn {
    boxed(narrow_band_sphere(radius, half_width))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_free(t: *mut Bn) {
    if !t.is_null() {
        drop(unsafe { Box::from_raw(t) });
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_active_voxel_count(t: *const Bn) -> u64 {
    unsafe { &*t }.0.tree.active_voxel_count()
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_mem_usage(t: *const Bn) -> u64 {
    unsafe { &*t }.0.tree.mem_usage() as u64
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_lookup_accessor(t: *const Bn, p: *const [i32; 3], n: usize) -> f64 {
    let tree = &unsafe { &*t }.0.tree;
    let mut acc = tree.read_accessor();
    let mut s = Bits::default();
    for q in unsafe { coords(p, n) } {
        s.add(acc.get_value(c(q)));
    }
    s.get()
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_lookup_tree(t: *const Bn, p: *const [i32; 3], n: usize) -> f64 {
    let tree = &unsafe { &*t }.0.tree;
    let mut s = Bits::default();
    for q in unsafe { coords(p, n) } {
        s.add(tree.get_value(c(q)));
    }
    s.get()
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
        let vals = if n == 0 {
            &[][..]
        } else {
            unsafe { slice::from_raw_parts(v, n) }
        };
        for (q, &x) in unsafe { coords(p, n) }.iter().zip(vals) {
            acc.set_value(c(q), x);
        }
    }
    let count = tree.active_voxel_count() as f64;
    unsafe { *out = boxed(tree) };
    count
}
/// Fills the root-level region (4096^3) holding each point of `p` with an active tile of
/// the point's value in `v`, in a new empty tree (background 0); returns the active voxel
/// count (modulo 2^52, exact in a double), and the tree through `out` (free with
/// oxbn_free).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_fill_root_tiles(
    p: *const [i32; 3],
    v: *const f32,
    n: usize,
    out: *mut *mut Bn,
) -> f64 {
    let mut tree = Tree543::<f32>::new(0.0);
    // SAFETY: the caller passes `n` values.
    let values = unsafe { std::slice::from_raw_parts(v, n) };
    for (q, &value) in unsafe { coords(p, n) }.iter().zip(values) {
        let lo = c(q).aligned(12);
        let bbox = CoordBBox::new(lo, lo.offset(4095, 4095, 4095));
        tree.fill(&bbox, value, true).expect("one root region");
    }
    let count = (tree.active_voxel_count() & ((1 << 52) - 1)) as f64;
    unsafe { *out = boxed(tree) };
    count
}
/// The exact checksum of the active values of `t` (tiles weighted by their voxel
/// count), as the C++ side's `bits_active`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_bits_active(t: *const Bn) -> f64 {
    let mut s = 0u64;
    for it in unsafe { &*t }.0.tree.iter_value_on() {
        let voxels = (it.dim as u64).pow(3);
        s = s.wrapping_add((it.value.to_bits() as u64).wrapping_mul(voxels));
    }
    (s & ((1 << 52) - 1)) as f64
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_sum_value_on(t: *const Bn) -> f64 {
    // A `for` loop: `next` per item, the external iteration a C++ iterator loop is.
    let mut s = Bits::default();
    for it in unsafe { &*t }.0.tree.iter_value_on() {
        s.add(it.value);
    }
    s.get()
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_sum_leaves(t: *const Bn) -> f64 {
    let mut s = Bits::default();
    for leaf in unsafe { &*t }.0.tree.leaves() {
        let vals = leaf.values_slice().expect("f32 leaves store values");
        for (w, &word) in leaf.value_mask_words().iter().enumerate() {
            let mut bits = word;
            while bits != 0 {
                s.add(vals[w * 64 + bits.trailing_zeros() as usize]);
                bits &= bits - 1;
            }
        }
    }
    s.get()
}
/// 7-point Laplacian at every active voxel, the 7 points read through one accessor.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_laplacian(t: *const Bn) -> f64 {
    let tree = &unsafe { &*t }.0.tree;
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
                let l = g(&mut acc, -1, 0, 0)
                    + g(&mut acc, 1, 0, 0)
                    + g(&mut acc, 0, -1, 0)
                    + g(&mut acc, 0, 1, 0)
                    + g(&mut acc, 0, 0, -1)
                    + g(&mut acc, 0, 0, 1)
                    - 6.0 * v0;
                s += l as f64;
            }
        }
    }
    s
}
/// A deep copy (free with oxbn_free).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_clone(t: *const Bn) -> *mut Bn {
    boxed(unsafe { &*t }.0.tree.clone())
}
/// Deactivates the voxels at `p` through a write accessor, then prunes (tolerance 0);
/// returns the active voxel count left.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_set_off_prune(t: *mut Bn, p: *const [i32; 3], n: usize) -> f64 {
    let tree = &mut unsafe { &mut *t }.0.tree;
    {
        let mut acc = tree.write_accessor();
        for q in unsafe { coords(p, n) } {
            acc.set_value_off(c(q));
        }
    }
    tree.prune(0.0);
    tree.active_voxel_count() as f64
}
/// Sum over the active voxels of |grad| by central differences (the engine's 7-point
/// stencil, leaves in order as OpenVDB's ValueOnCIter).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_grad_cd(t: *const Bn) -> f64 {
    let tree = &unsafe { &*t }.0.tree;
    let mut st = Stencil::<_, SevenPoint>::new(tree, 1.0);
    let mut s = 0.0f64;
    for_each_active(tree, |p| {
        st.move_to(p);
        let [x, y, z] = st.gradient();
        s += (x * x + y * y + z * z).sqrt() as f64;
    });
    s
}
/// Sum over the active voxels of the WENO5 upwind |grad| (the engine's 19-point stencil
/// and `norm_sq_grad`, iso value 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_weno_norm(t: *const Bn) -> f64 {
    let tree = &unsafe { &*t }.0.tree;
    let mut st = Stencil::<_, Weno19>::new(tree, 1.0);
    let mut s = 0.0f64;
    for_each_active(tree, |p| {
        st.move_to(p);
        s += st.norm_sq_grad(0.0).sqrt() as f64;
    });
    s
}
fn for_each_active(tree: &Tree543<f32>, mut f: impl FnMut(Coord)) {
    for leaf in tree.leaves() {
        for (w, &word) in leaf.value_mask_words().iter().enumerate() {
            let mut bits = word;
            while bits != 0 {
                f(leaf.offset_to_coord(w * 64 + bits.trailing_zeros() as usize));
                bits &= bits - 1;
            }
        }
    }
}
/// Codec number of the file rows: 0 none, 1 zip, 2 blosc (both with active-mask
/// compression, as OpenVDB's defaults).
fn write_options(codec: u32) -> WriteOptions {
    let (compression, active_mask) = match codec {
        0 => (Compression::None, false),
        1 => (Compression::Zip, true),
        _ => (Compression::Blosc, true),
    };
    WriteOptions {
        compression,
        active_mask,
        ..WriteOptions::default()
    }
}
/// Writes the grid to `path` (buffered, no fsync, as OpenVDB's io::File) in pool `p`
/// (leaves are encoded on its threads); returns its active voxel count, or -1 on failure.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_file_write(
    p: *const BnPool,
    t: *const Bn,
    path: *const c_char,
    codec: u32,
) -> f64 {
    let grid = &unsafe { &*t }.0;
    let Ok(path) = unsafe { CStr::from_ptr(path) }.to_str() else {
        return -1.0;
    };
    let mut w = FileWriter::new(write_options(codec));
    w.add(grid);
    let written = pool(p).install(|| {
        File::create(path)
            .map_err(oxvdb::io::FileError::from)
            .and_then(|f| w.write(&mut BufWriter::new(f)))
    });
    match written {
        Ok(()) => grid.tree.active_voxel_count() as f64,
        Err(e) => {
            eprintln!("oxbn_file_write {path}: {e}");
            -1.0
        }
    }
}
/// Reads the first grid of `path` in pool `p`; returns its active voxel count, or -1 on
/// failure.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_file_read(p: *const BnPool, path: *const c_char) -> f64 {
    let Ok(path) = unsafe { CStr::from_ptr(path) }.to_str() else {
        return -1.0;
    };
    match pool(p).install(|| VdbReader::open(path).and_then(|mut r| r.read_grid_as::<f32>(0))) {
        Ok(g) => g.tree.active_voxel_count() as f64,
        Err(e) => {
            eprintln!("oxbn_file_read {path}: {e}");
            -1.0
        }
    }
}
/// Threads of rayon's global pool (the C API's, for the per_call tool rows).
#[unsafe(no_mangle)]
pub extern "C" fn oxbn_threads() -> u32 {
    rayon::current_num_threads() as u32
}

// ------------------------------------------------------------------ tool rows --
// Each tool runs inside `pool.install`, a rayon pool of the row's thread count (the
// C++ side limits TBB to the same count); setup (copies) and checks are separate calls,
// outside the timed region.

/// A rayon pool of the tool rows.
pub struct BnPool(rayon::ThreadPool);

/// A vec3 grid (the gradient's output).
pub struct BnVec(Grid<Vec3>);

/// A pool of `n` threads (free with oxbn_pool_free); null if rayon cannot start it.
#[unsafe(no_mangle)]
pub extern "C" fn oxbn_pool_new(n: u32) -> *mut BnPool {
    match rayon::ThreadPoolBuilder::new()
        .num_threads(n.max(1) as usize)
        .build()
    {
        Ok(p) => Box::into_raw(Box::new(BnPool(p))),
        Err(e) => {
            eprintln!("oxbn_pool_new({n}): {e}");
            std::ptr::null_mut()
        }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_pool_free(p: *mut BnPool) {
    if !p.is_null() {
        drop(unsafe { Box::from_raw(p) });
    }
}
fn pool<'a>(p: *const BnPool) -> &'a rayon::ThreadPool {
    &unsafe { &*p }.0
}

/// `tools::level_set_sphere` (f32, flood-filled, OpenVDB's `createLevelSetSphere`); null
/// on bad arguments.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_level_set_sphere(
    p: *const BnPool,
    radius: f32,
    cx: f32,
    cy: f32,
    cz: f32,
    voxel_size: f32,
    half_width: f32,
) -> *mut Bn {
    let made =
        pool(p).install(|| level_set_sphere::<f32>(radius, [cx, cy, cz], voxel_size, half_width));
    match made {
        Ok(g) => Box::into_raw(Box::new(Bn(g))),
        Err(e) => {
            eprintln!("oxbn_level_set_sphere: {e}");
            std::ptr::null_mut()
        }
    }
}
/// The band of `t` before flood filling: a new tree (same background) holding the
/// active voxels of `t` only, every other value +background.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_unfilled(t: *const Bn) -> *mut Bn {
    let src = &unsafe { &*t }.0.tree;
    let mut tree = Tree543::<f32>::new(src.background().abs());
    {
        let mut acc = tree.write_accessor();
        for it in src.iter_value_on() {
            acc.set_value(it.coord, it.value);
        }
    }
    boxed(tree)
}
/// `tools::signed_flood_fill` of `t` in place.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_signed_flood_fill(p: *const BnPool, t: *mut Bn) {
    let tree = &mut unsafe { &mut *t }.0.tree;
    pool(p).install(|| signed_flood_fill(tree));
}
/// `tools::csg_union(a, b)` in place; consumes (frees) `b`. Returns 0, or -1 if the
/// backgrounds are no level set's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_csg_union(p: *const BnPool, a: *mut Bn, b: *mut Bn) -> f64 {
    let a = &mut unsafe { &mut *a }.0.tree;
    let b = unsafe { Box::from_raw(b) }.0.tree;
    match pool(p).install(|| csg_union(a, b)) {
        Ok(()) => 0.0,
        Err(e) => {
            eprintln!("oxbn_csg_union: {e}");
            -1.0
        }
    }
}
/// `tools::dilate_active_values(t, iterations, 26 neighbours, IgnoreTiles)` in place.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_dilate(p: *const BnPool, t: *mut Bn, iterations: u32) {
    let tree = &mut unsafe { &mut *t }.0.tree;
    pool(p).install(|| {
        dilate_active_values(
            tree,
            iterations,
            NearestNeighbors::FaceEdgeVertex,
            TilePolicy::IgnoreTiles,
        )
    });
}
/// `tools::operators::gradient` of `t` (free with oxbn_vec_free).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_gradient(p: *const BnPool, t: *const Bn) -> *mut BnVec {
    let grid = &unsafe { &*t }.0;
    Box::into_raw(Box::new(BnVec(
        pool(p).install(|| operators::gradient(grid)),
    )))
}
/// `tools::operators::mean_curvature` of `t` (free with oxbn_free).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_mean_curvature(p: *const BnPool, t: *const Bn) -> *mut Bn {
    let grid = &unsafe { &*t }.0;
    Box::into_raw(Box::new(Bn(
        pool(p).install(|| operators::mean_curvature(grid))
    )))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_vec_free(v: *mut BnVec) {
    if !v.is_null() {
        drop(unsafe { Box::from_raw(v) });
    }
}
/// Sum of the active values of `t` (voxels and tiles, a tile counted once per voxel).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_sum_active(t: *const Bn) -> f64 {
    let tree = &unsafe { &*t }.0.tree;
    tree.iter_value_on()
        .map(|it| it.value as f64 * (it.dim as f64).powi(3))
        .sum()
}
/// How many voxels of `t`, active or not, hold a negative value (tiles counted per
/// voxel): what a signed flood fill decides.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_negative_count(t: *const Bn) -> f64 {
    let tree = &unsafe { &*t }.0.tree;
    tree.iter_value_all()
        .filter(|it| it.value < 0.0)
        .map(|it| (it.dim as f64).powi(3))
        .sum()
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_vec_active_voxel_count(v: *const BnVec) -> u64 {
    unsafe { &*v }.0.tree.active_voxel_count()
}
/// Sum of the lengths of the active vectors of `v` (OpenVDB's `Vec3s::length`: squared
/// length in float, root in double).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_vec_sum_length(v: *const BnVec) -> f64 {
    let tree = &unsafe { &*v }.0.tree;
    tree.iter_value_on()
        .map(|it| {
            let w = it.value;
            ((w.x * w.x + w.y * w.y + w.z * w.z) as f64).sqrt() * (it.dim as f64).powi(3)
        })
        .sum()
}

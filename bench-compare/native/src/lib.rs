//! Native-mode rows of bench-compare: the Rust engine itself, driven from the C++ side.
//! Every `oxbn_*` function runs one whole workload and returns a checksum.
#![allow(clippy::missing_safety_doc)]

use glam::{DVec3, Vec3};
use oxvdb::io::{Compression, FileWriter, VdbReader, WriteOptions};
use oxvdb::math::Ray;
use oxvdb::math::stencil::{SevenPoint, Stencil, Weno19};
use oxvdb::prelude::*;
use oxvdb::tools::ray::{LevelSetRayIntersector, VolumeRayIntersector};
use oxvdb::tools::render::{Camera, DiffuseShader, Film, PixelSamples, Rgba, render_level_set};
use oxvdb::tools::velocity_field::EnrightField;
use oxvdb::tools::{
    AdvectionOptions, LevelSetAdvection, LevelSetFilter, LevelSetMeasure, LevelSetTracker,
    NearestNeighbors, TilePolicy, TrackerOptions, csg_union, dilate_active_values,
    level_set_sphere, narrow_band_sphere, operators, signed_flood_fill,
};
use rayon::prelude::*;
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
    Box::into_raw(Box::new(Bn(unsafe { &*t }.0.clone())))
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
/// `LevelSetTracker::normalize` of `t` in OpenVDB's default state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_level_set_normalize(p: *const BnPool, t: *mut Bn) {
    let grid = &mut unsafe { &mut *t }.0;
    pool(p).install(|| {
        LevelSetTracker::new(grid, TrackerOptions::default())
            .expect("a level set")
            .normalize()
    });
}
/// `LevelSetTracker::track` of `t` in OpenVDB's default state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_level_set_track(p: *const BnPool, t: *mut Bn) {
    let grid = &mut unsafe { &mut *t }.0;
    pool(p).install(|| {
        LevelSetTracker::new(grid, TrackerOptions::default())
            .expect("a level set")
            .track()
    });
}
/// `tools::fog_to_sdf(t, 0.5)`, one iteration of 8 sweeps (free with oxbn_free); null if
/// it fails.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_fog_to_sdf(p: *const BnPool, t: *const Bn) -> *mut Bn {
    let grid = &unsafe { &*t }.0;
    match pool(p).install(|| oxvdb::tools::fog_to_sdf(grid, 0.5, Default::default())) {
        Ok((sdf, _)) => Box::into_raw(Box::new(Bn(sdf))),
        Err(e) => {
            eprintln!("oxbn_fog_to_sdf: {e}");
            std::ptr::null_mut()
        }
    }
}

/// `LevelSetFilter` of `t` in OpenVDB's default tracker state: `op` 0 mean, 1 gaussian,
/// 2 median (of `width`), 3 offset by `offset` (OpenVDB's sign).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_level_set_filter(
    p: *const BnPool,
    t: *mut Bn,
    op: i32,
    width: i32,
    offset: f32,
) {
    let grid = &mut unsafe { &mut *t }.0;
    pool(p).install(|| {
        let mut f = LevelSetFilter::new(grid, TrackerOptions::default()).expect("a level set");
        let w = width as u32;
        match op {
            0 => f.mean(w),
            1 => f.gaussian(w),
            2 => f.median(w),
            _ => f.offset(offset),
        }
        .expect("valid filter arguments")
    });
}

/// `LevelSetAdvection::advect(0, t1)` of `t` in the Enright field, OpenVDB's default
/// state (HJWENO5, TVD-RK2); returns the sub-steps.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_level_set_advect_enright(
    p: *const BnPool,
    t: *mut Bn,
    t1: f32,
) -> f64 {
    let grid = &mut unsafe { &mut *t }.0;
    pool(p).install(|| {
        LevelSetAdvection::new(
            grid,
            EnrightField::<f32>::new(),
            AdvectionOptions::default(),
        )
        .expect("a level set")
        .advect(0.0, t1)
        .expect("finite times") as f64
    })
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
/// `tools::LevelSetMeasure` of `t`: its world-space area plus volume (one pass over the
/// leaves); -1 if `t` cannot be measured.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_ls_measure(p: *const BnPool, t: *const Bn) -> f64 {
    let grid = &unsafe { &*t }.0;
    pool(p).install(|| match LevelSetMeasure::new(grid) {
        Ok(m) => m.area(true) + m.volume(true),
        Err(e) => {
            eprintln!("oxbn_ls_measure: {e}");
            -1.0
        }
    })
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

// ------------------------------------------------------------------- ray rows --
// The rays of the ray rows: `n` world-space rays, `origins[i] + t * directions[i]` over
// OpenVDB's default times, handed out to the pool's threads in image rows of `RAY_ROW`
// rays, each rayon job with its own query state (`for_each_init`), as a C++ user gives
// each TBB body its own intersector copy.

/// Rays per rayon job: one image row of the 512x512 camera.
const RAY_ROW: usize = 512;

unsafe fn items<'a, T>(p: *const T, n: usize) -> &'a [T] {
    if n == 0 {
        &[]
    } else {
        // SAFETY: the caller passes `n` readable items.
        unsafe { slice::from_raw_parts(p, n) }
    }
}
unsafe fn out<'a, T>(p: *mut T, n: usize) -> &'a mut [T] {
    if n == 0 {
        &mut []
    } else {
        // SAFETY: the caller passes `n` writable items.
        unsafe { slice::from_raw_parts_mut(p, n) }
    }
}
fn world_ray(o: &[f64; 3], d: &[f64; 3]) -> Ray {
    Ray::new(DVec3::from_array(*o), DVec3::from_array(*d))
}

/// The nearest level-set crossing of each of `n` world-space rays with `t` (isovalue 0;
/// `tools::ray::LevelSetRayIntersector`, OpenVDB's `intersectsWS(ray, xyz, normal,
/// time)`), in pool `p`, the intersector built inside: `hit[i]` 1 or 0 and, on a hit,
/// the ray time, the world position and the unit normal. Returns the number of hits, or
/// -1 if the grid is no level set the intersector accepts.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_ls_intersect_rays(
    p: *const BnPool,
    t: *const Bn,
    n: usize,
    origins: *const [f64; 3],
    directions: *const [f64; 3],
    hit: *mut u8,
    time: *mut f64,
    position: *mut [f64; 3],
    normal: *mut [f64; 3],
) -> f64 {
    let grid = &unsafe { &*t }.0;
    let (o, d) = unsafe { (items(origins, n), items(directions, n)) };
    let (hit, time) = unsafe { (out(hit, n), out(time, n)) };
    let (position, normal) = unsafe { (out(position, n), out(normal, n)) };
    pool(p).install(|| {
        let int = match LevelSetRayIntersector::new(grid, 0.0) {
            Ok(int) => int,
            Err(e) => {
                eprintln!("oxbn_ls_intersect_rays: {e}");
                return -1.0;
            }
        };
        hit.par_chunks_mut(RAY_ROW)
            .zip(time.par_chunks_mut(RAY_ROW))
            .zip(position.par_chunks_mut(RAY_ROW))
            .zip(normal.par_chunks_mut(RAY_ROW))
            .enumerate()
            .for_each_init(
                || int.query(),
                |q, (row, (((h, t), x), nm))| {
                    let first = row * RAY_ROW;
                    for k in 0..h.len() {
                        let i = first + k;
                        match q.intersect_world(&world_ray(&o[i], &d[i])) {
                            Some(r) => {
                                h[k] = 1;
                                t[k] = r.t;
                                x[k] = r.position.to_array();
                                nm[k] = r.normal.to_array();
                            }
                            None => h[k] = 0,
                        }
                    }
                },
            );
        hit.iter().map(|&h| h as f64).sum()
    })
}

/// Every span over active regions (leaves and active tiles) of each of `n` world-space
/// rays through `t`, its active voxels first dilated by `dilation`
/// (`tools::ray::VolumeRayIntersector::hits`, OpenVDB's `VolumeRayIntersector::hits`), in
/// pool `p`, the intersector built inside. The spans of ray `i`, as index-space times
/// `[t0, t1]`, go to `spans[offsets[i]..offsets[i + 1]]` (`offsets` holds `n + 1`
/// entries). Returns the number of spans, or -1 if they exceed `capacity` or the grid
/// is empty.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_volume_spans(
    p: *const BnPool,
    t: *const Bn,
    dilation: u32,
    n: usize,
    origins: *const [f64; 3],
    directions: *const [f64; 3],
    spans: *mut [f64; 2],
    capacity: usize,
    offsets: *mut usize,
) -> f64 {
    let grid = &unsafe { &*t }.0;
    let (o, d) = unsafe { (items(origins, n), items(directions, n)) };
    let (spans, offsets) = unsafe { (out(spans, capacity), out(offsets, n + 1)) };
    pool(p).install(|| {
        let int = match VolumeRayIntersector::new(grid, dilation) {
            Ok(int) => int,
            Err(e) => {
                eprintln!("oxbn_volume_spans: {e}");
                return -1.0;
            }
        };
        // Each row's spans and per-ray counts, then one pass that lays them out in order.
        let rows: Vec<(Vec<[f64; 2]>, Vec<usize>)> = (0..n.div_ceil(RAY_ROW))
            .into_par_iter()
            .map_init(
                || (int.query(), Vec::new()),
                |(q, found), row| {
                    let (mut all, mut counts) = (Vec::new(), Vec::with_capacity(RAY_ROW));
                    for i in row * RAY_ROW..n.min((row + 1) * RAY_ROW) {
                        found.clear();
                        if q.set_world_ray(&world_ray(&o[i], &d[i])) {
                            q.hits(found);
                        }
                        counts.push(found.len());
                        all.extend(found.iter().map(|s| [s.t0, s.t1]));
                    }
                    (all, counts)
                },
            )
            .collect();
        let total: usize = rows.iter().map(|(all, _)| all.len()).sum();
        if total > capacity {
            return -1.0;
        }
        let (mut at, mut i) = (0, 0);
        offsets[0] = 0;
        for (all, counts) in &rows {
            spans[at..at + all.len()].copy_from_slice(all);
            at += all.len();
            for &c in counts {
                offsets[i + 1] = offsets[i] + c;
                i += 1;
            }
        }
        total as f64
    })
}

/// A grid (background `background`) holding the active voxels `voxels`/`values` and
/// the active tiles of `tiles` (boxes whose size is a node's: each becomes one tile of
/// `tile_values`), as `tree.fill` makes them (free with oxbn_free).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_voxels_and_tiles(
    background: f32,
    voxels: *const [i32; 3],
    values: *const f32,
    n: usize,
    tiles: *const [[i32; 3]; 2],
    tile_values: *const f32,
    m: usize,
) -> *mut Bn {
    let mut tree = Tree543::<f32>::new(background);
    let (vals, boxes) = unsafe { (items(values, n), items(tiles, m)) };
    let tvals = unsafe { items(tile_values, m) };
    for (b, &v) in boxes.iter().zip(tvals.iter()) {
        tree.fill(&CoordBBox::new(c(&b[0]), c(&b[1])), v, true)
            .expect("a tile inside the index space");
    }
    {
        let mut acc = tree.write_accessor();
        for (q, &v) in unsafe { coords(voxels, n) }.iter().zip(vals.iter()) {
            acc.set_value(c(q), v);
        }
    }
    boxed(tree)
}

// ---------------------------------------------------------------- render row --

/// The image of the render row (`tools::render::Film`).
pub struct BnFilm(Film);

/// A black `width x height` film (free with oxbn_film_free).
#[unsafe(no_mangle)]
pub extern "C" fn oxbn_film_new(width: usize, height: usize) -> *mut BnFilm {
    Box::into_raw(Box::new(BnFilm(Film::new(width, height))))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_film_free(f: *mut BnFilm) {
    if !f.is_null() {
        drop(unsafe { Box::from_raw(f) });
    }
}
/// Every pixel back to opaque black (what the render leaves where no ray hits).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_film_clear(f: *mut BnFilm) {
    unsafe { &mut *f }.0.pixels_mut().fill(Rgba::BLACK);
}
/// The pixels as RGBA floats, row after row from the top, into `rgba` (4 per pixel).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_film_rgba(f: *const BnFilm, rgba: *mut f32) {
    let film = &unsafe { &*f }.0;
    let out = unsafe { out(rgba, 4 * film.pixels().len()) };
    for (o, p) in out.chunks_exact_mut(4).zip(film.pixels()) {
        o.copy_from_slice(&[p.r, p.g, p.b, p.a]);
    }
}
/// Renders the level set `t` into `film` (one ray per pixel, diffuse shader in white,
/// `tools::render::render_level_set`) through a perspective camera of `focal` and
/// `aperture` mm at `eye` looking at `target` with `up` up, in pool `p`, the intersector
/// built inside (as OpenVDB's `tools::rayTrace` builds its own). Returns 0, or -1 if the
/// grid is no level set or the camera cannot look at the target.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_render_diffuse(
    p: *const BnPool,
    t: *const Bn,
    film: *mut BnFilm,
    eye: *const [f64; 3],
    target: *const [f64; 3],
    up: *const [f64; 3],
    focal: f64,
    aperture: f64,
) -> f64 {
    let grid = &unsafe { &*t }.0;
    let film = &mut unsafe { &mut *film }.0;
    let v = |q: *const [f64; 3]| DVec3::from_array(unsafe { *q });
    let mut camera = Camera::perspective(film.width(), film.height(), focal, aperture)
        .with_placement(DVec3::ZERO, v(eye));
    if !camera.look_at(v(target), v(up)) {
        return -1.0;
    }
    pool(p).install(|| match LevelSetRayIntersector::new(grid, 0.0) {
        Ok(int) => {
            let shader = DiffuseShader::default();
            render_level_set(&int, &shader, &camera, &PixelSamples::one(), film, &|| {});
            0.0
        }
        Err(e) => {
            eprintln!("oxbn_render_diffuse: {e}");
            -1.0
        }
    })
}

// ---- Conversions (issue 17, item 6) ----

/// `tools::copy_to_dense` of `t` over `[min, max]` (x-major, OpenVDB's LayoutZYX) into
/// `out` (`len` floats); false if refused.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_copy_to_dense(
    p: *const BnPool,
    t: *const Bn,
    min: *const [i32; 3],
    max: *const [i32; 3],
    out: *mut f32,
    len: usize,
) -> bool {
    let tree = &unsafe { &*t }.0.tree;
    let (lo, hi) = unsafe { (*min, *max) };
    let bbox = oxvdb::math::CoordBBox {
        min: c(&lo),
        max: c(&hi),
    };
    let out = unsafe { slice::from_raw_parts_mut(out, len) };
    pool(p)
        .install(|| oxvdb::tools::copy_to_dense(tree, bbox, oxvdb::tools::DenseLayout::XMajor, out))
        .is_ok()
}
/// `tools::sdf_to_fog_volume(t, f32::MAX)` in place.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_sdf_to_fog(p: *const BnPool, t: *mut Bn) {
    let grid = &mut unsafe { &mut *t }.0;
    pool(p).install(|| oxvdb::tools::sdf_to_fog_volume(grid, f32::MAX));
}
/// `tools::resample_grid(t, voxel size, box sampler)` (OpenVDB's doResampleToMatch),
/// free with oxbn_free; null if refused.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_resample_box(
    p: *const BnPool,
    t: *const Bn,
    voxel_size: f64,
) -> *mut Bn {
    let grid = &unsafe { &*t }.0;
    let Ok(transform) = oxvdb::math::Transform::from_voxel_size(voxel_size) else {
        return std::ptr::null_mut();
    };
    match pool(p)
        .install(|| oxvdb::tools::resample_grid(grid, transform, oxvdb::tools::SamplerKind::Box))
    {
        Ok(g) => Box::into_raw(Box::new(Bn(g))),
        Err(e) => {
            eprintln!("oxbn_resample_box: {e}");
            std::ptr::null_mut()
        }
    }
}

/// `tools::volume_to_mesh(t, isovalue 0, adaptivity, relaxation on)`: writes the counts of
/// points, triangles and quads to `counts[0..3]` (the mesh is dropped inside the call, as
/// OpenVDB's vectors are in its row); false on an error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_volume_to_mesh(
    p: *const BnPool,
    t: *const Bn,
    adaptivity: f64,
    counts: *mut usize,
) -> bool {
    let grid = &unsafe { &*t }.0;
    let options = oxvdb::tools::VolumeToMeshOptions {
        adaptivity,
        ..Default::default()
    };
    match pool(p).install(|| oxvdb::tools::volume_to_mesh(grid, &options)) {
        Ok(m) => {
            let c = [m.points.len(), m.triangles.len(), m.quads.len()];
            unsafe { std::slice::from_raw_parts_mut(counts, 3) }.copy_from_slice(&c);
            true
        }
        Err(e) => {
            eprintln!("oxbn_volume_to_mesh: {e}");
            false
        }
    }
}
/// `tools::mesh_to_volume::<f32>` with the defaults (OpenVDB's `meshToLevelSet`, half
/// width 3) of the mesh of `n_points` points (x, y, z) and `n_quads` quads, voxel size
/// `voxel_size`; free with oxbn_free; null if refused.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_mesh_to_level_set(
    p: *const BnPool,
    points: *const [f32; 3],
    n_points: usize,
    quads: *const [u32; 4],
    n_quads: usize,
    voxel_size: f64,
) -> *mut Bn {
    // SAFETY: the harness passes arrays of these lengths.
    let (points, quads) = unsafe {
        (
            slice::from_raw_parts(points, n_points),
            slice::from_raw_parts(quads, n_quads),
        )
    };
    let mesh = oxvdb::tools::PolygonMesh {
        points: points.iter().map(|&p| Vec3::from_array(p)).collect(),
        triangles: Vec::new(),
        quads: quads.to_vec(),
    };
    let Ok(transform) = oxvdb::math::Transform::from_voxel_size(voxel_size) else {
        return std::ptr::null_mut();
    };
    match pool(p)
        .install(|| oxvdb::tools::mesh_to_volume::<f32>(&mesh, &transform, &Default::default()))
    {
        Ok(v) => Box::into_raw(Box::new(Bn(v.grid))),
        Err(e) => {
            eprintln!("oxbn_mesh_to_level_set: {e}");
            std::ptr::null_mut()
        }
    }
}
/// `tools::particles_to_level_set` of `n` particles (positions and radii, world units) at
/// `voxel_size` and `half_width`, the other options OpenVDB's defaults (free with
/// oxbn_free); null if refused.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxbn_particles_to_level_set(
    p: *const BnPool,
    positions: *const [f32; 3],
    radii: *const f32,
    n: usize,
    voxel_size: f64,
    half_width: f64,
) -> *mut Bn {
    // glam's Vec3 is `repr(C)` of three f32: the caller's rows as they are.
    let positions = unsafe { slice::from_raw_parts(positions.cast::<Vec3>(), n) };
    let radii = unsafe { slice::from_raw_parts(radii, n) };
    let particles = oxvdb::tools::Particles {
        positions,
        radii: Some(radii),
        velocities: None,
    };
    let options = oxvdb::tools::ParticlesOptions {
        half_width,
        ..Default::default()
    };
    match pool(p)
        .install(|| oxvdb::tools::particles_to_level_set::<f32>(&particles, voxel_size, &options))
    {
        Ok((g, _)) => Box::into_raw(Box::new(Bn(g))),
        Err(e) => {
            eprintln!("oxbn_particles_to_level_set: {e}");
            std::ptr::null_mut()
        }
    }
}

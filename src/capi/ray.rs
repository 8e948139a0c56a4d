//! Rays through grids: batched level-set ray intersection (nearest or farthest crossing),
//! every crossing of one ray, and the active spans of rays through any grid
//! (src/tools/ray: OpenVDB's `LevelSetRayIntersector` and `VolumeRayIntersector`).
//!
//! The batched calls split the rays into chunks run in parallel on the library's thread
//! pool, one query (cached accessor, search state) per chunk; each ray's result is what
//! a single query gives it, whatever the thread count.

use std::mem::MaybeUninit;

use glam::DVec3;
use rayon::prelude::*;

use crate::math::{Ray, TimeSpan, Transform};
use crate::tools::LevelSetValue;
use crate::tools::ray::{Crossing, LevelSetRayIntersector, RayError, RayHit, VolumeRayIntersector};
use crate::tree::{Grid, Value};

use super::boundary::{Out, boundary, slice, slice_out};
use super::error::enum_arg;
use super::error::{
    Error, OXVDB_STATUS_BUFFER_TOO_SMALL, OXVDB_STATUS_INVALID_ARGUMENT, oxvdb_status,
};
use super::handle::body_ref;
use super::types::for_each_value_type;

/// The space rays are given in (and their results returned in).
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_ray_space {
    /// World coordinates: the ray `origin + t * direction` is mapped to index space by
    /// the grid's transform; times are its own parameter `t`, points and normals world.
    OXVDB_RAY_WORLD = 0,
    /// Index coordinates (voxel centres at integers): times are the parameter of the
    /// index-space ray as given, points index-space, normals index-space gradients.
    OXVDB_RAY_INDEX = 1,
}

/// Which crossing of a level set a ray reports.
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_crossing {
    /// The first crossing along the ray (OpenVDB's only mode).
    OXVDB_CROSSING_NEAREST = 0,
    /// The last crossing along the ray.
    OXVDB_CROSSING_FARTHEST = 1,
}

/// Options of the level-set ray calls. A NULL pointer stands for all zeros: world
/// space, the nearest crossing, isovalue 0, no refinement iterations.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Debug, Default)]
pub struct oxvdb_ray_options {
    /// An `oxvdb_ray_space`.
    pub space: u32,
    /// An `oxvdb_crossing` (ignored by `_ray_crossings`, which returns them all).
    pub crossing: u32,
    /// The isosurface to hit, in the grid's value units; strictly inside the narrow band
    /// (-background, background).
    pub isovalue: f64,
    /// Refinements of each crossing by further linear interpolation (OpenVDB's
    /// `LinearSearchImpl` `Iterations`; 0 as OpenVDB's default), at most 64.
    pub iterations: u32,
}

/// Refinement steps and dilation steps accepted: more change nothing worth having and
/// would let one call run (or allocate) without bound.
const MAX_ITERATIONS: u32 = 64;
const MAX_DILATION: u32 = 64;

/// Rays per parallel task of the batched calls.
const CHUNK: usize = 256;

impl From<RayError> for Error {
    fn from(e: RayError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

fn ray_space(raw: u32) -> Result<oxvdb_ray_space, Error> {
    use oxvdb_ray_space::*;
    enum_arg(
        raw,
        &[
            (OXVDB_RAY_WORLD as u32, OXVDB_RAY_WORLD),
            (OXVDB_RAY_INDEX as u32, OXVDB_RAY_INDEX),
        ],
        "space",
        "an oxvdb_ray_space (0 or 1)",
    )
}

fn crossing(raw: u32) -> Result<Crossing, Error> {
    use oxvdb_crossing::*;
    enum_arg(
        raw,
        &[
            (OXVDB_CROSSING_NEAREST as u32, Crossing::Nearest),
            (OXVDB_CROSSING_FARTHEST as u32, Crossing::Farthest),
        ],
        "crossing",
        "an oxvdb_crossing (0 or 1)",
    )
}

/// Checked options.
struct Options {
    space: oxvdb_ray_space,
    crossing: Crossing,
    isovalue: f64,
    iterations: u32,
}

impl Options {
    fn check(o: Option<&oxvdb_ray_options>) -> Result<Options, Error> {
        let o = o.copied().unwrap_or_default();
        if o.iterations > MAX_ITERATIONS {
            return Err(Error::new(
                OXVDB_STATUS_INVALID_ARGUMENT,
                format!(
                    "{} refinement iterations: at most {MAX_ITERATIONS}",
                    o.iterations
                ),
            ));
        }
        Ok(Options {
            space: ray_space(o.space)?,
            crossing: crossing(o.crossing)?,
            isovalue: o.isovalue,
            iterations: o.iterations,
        })
    }
}

/// The level-set intersector of `grid` for `opts` (errors of the grid and isovalue).
fn level_set_intersector<'a, T: LevelSetValue>(
    grid: &'a Grid<T>,
    opts: &Options,
) -> Result<LevelSetRayIntersector<'a, T>, Error> {
    // An f64 isovalue outside the f32 range becomes infinite and is refused as outside
    // the band; NaN is refused too.
    Ok(
        LevelSetRayIntersector::new(grid, T::from_f64(opts.isovalue))?
            .with_iterations(opts.iterations),
    )
}

/// The ray `origin + t * direction` over OpenVDB's default times `[1e-9, DBL_MAX]`.
#[inline]
fn ray(origin: &[f64; 3], direction: &[f64; 3]) -> Ray {
    Ray::new(DVec3::from_array(*origin), DVec3::from_array(*direction))
}

/// An output array that may be NULL.
///
/// # Safety
/// As for [`slice_out`].
unsafe fn optional_out<'a, T>(
    ptr: *mut T,
    n: usize,
    name: &str,
) -> Result<Option<&'a mut [MaybeUninit<T>]>, Error> {
    if ptr.is_null() {
        return Ok(None);
    }
    // SAFETY: forwarded from the caller.
    unsafe { slice_out(ptr, n, name) }.map(Some)
}

/// The outputs of the batched level-set call, each optional.
struct HitOut<'a> {
    hit: Option<&'a mut [MaybeUninit<u8>]>,
    t: Option<&'a mut [MaybeUninit<f64>]>,
    position: Option<&'a mut [MaybeUninit<[f64; 3]>]>,
    normal: Option<&'a mut [MaybeUninit<[f64; 3]>]>,
}

/// `s` in chunks of `CHUNK`, or `count` times `None`.
fn chunks<T>(s: Option<&mut [T]>, count: usize) -> Vec<Option<&mut [T]>> {
    match s {
        Some(s) => s.chunks_mut(CHUNK).map(Some).collect(),
        None => (0..count).map(|_| None).collect(),
    }
}

impl<'a> HitOut<'a> {
    /// The outputs of each chunk of `n` rays, in order.
    fn split(self, n: usize) -> Vec<HitOut<'a>> {
        let count = n.div_ceil(CHUNK);
        let hit = chunks(self.hit, count);
        let t = chunks(self.t, count);
        let position = chunks(self.position, count);
        let normal = chunks(self.normal, count);
        hit.into_iter()
            .zip(t)
            .zip(position)
            .zip(normal)
            .map(|(((hit, t), position), normal)| HitOut {
                hit,
                t,
                position,
                normal,
            })
            .collect()
    }

    /// Writes ray `i`'s result: `hit[i]` always, the rest only on a hit.
    #[inline]
    fn write(&mut self, i: usize, found: Option<RayHit>) {
        if let Some(h) = self.hit.as_mut() {
            h[i].write(u8::from(found.is_some()));
        }
        let Some(found) = found else { return };
        if let Some(t) = self.t.as_mut() {
            t[i].write(found.t);
        }
        if let Some(p) = self.position.as_mut() {
            p[i].write(found.position.to_array());
        }
        if let Some(n) = self.normal.as_mut() {
            n[i].write(found.normal.to_array());
        }
    }
}

/// The batched level-set intersection: every ray in parallel chunks.
fn intersect_rays<T: LevelSetValue>(
    grid: &Grid<T>,
    opts: &Options,
    origins: &[[f64; 3]],
    directions: &[[f64; 3]],
    out: HitOut<'_>,
) -> Result<(), Error> {
    let int = level_set_intersector(grid, opts)?;
    let (space, which) = (opts.space, opts.crossing);
    origins
        .par_chunks(CHUNK)
        .zip(directions.par_chunks(CHUNK))
        .zip(out.split(origins.len()))
        .for_each(|((origins, directions), mut out)| {
            let mut q = int.query();
            for (i, (o, d)) in origins.iter().zip(directions).enumerate() {
                let r = ray(o, d);
                let found = match space {
                    oxvdb_ray_space::OXVDB_RAY_WORLD => q.intersect_world_at(&r, which),
                    oxvdb_ray_space::OXVDB_RAY_INDEX => q.intersect_index_at(&r, which),
                };
                out.write(i, found);
            }
        });
    Ok(())
}

/// Every crossing time of one ray, in order.
fn crossings<T: LevelSetValue>(
    grid: &Grid<T>,
    opts: &Options,
    origin: &[f64; 3],
    direction: &[f64; 3],
) -> Result<Vec<f64>, Error> {
    let int = level_set_intersector(grid, opts)?;
    let mut q = int.query();
    let r = ray(origin, direction);
    let mut hits = Vec::new();
    match opts.space {
        oxvdb_ray_space::OXVDB_RAY_WORLD => q.all_world(&r, &mut hits),
        oxvdb_ray_space::OXVDB_RAY_INDEX => q.all_index(&r, &mut hits),
    }
    Ok(hits.iter().map(|h| h.t).collect())
}

/// The span counts and spans of one chunk of rays.
type ChunkSpans = (Vec<usize>, Vec<[f64; 2]>);

/// The active spans of every ray, per chunk, in order; times in each ray's own
/// parameter for `space`.
fn volume_spans<T: Value>(
    grid: &Grid<T>,
    space: oxvdb_ray_space,
    dilation: u32,
    origins: &[[f64; 3]],
    directions: &[[f64; 3]],
) -> Result<Vec<ChunkSpans>, Error> {
    if dilation > MAX_DILATION {
        return Err(Error::new(
            OXVDB_STATUS_INVALID_ARGUMENT,
            format!("dilation {dilation}: at most {MAX_DILATION}"),
        ));
    }
    let int = VolumeRayIntersector::new(grid, dilation)?;
    let xf: &Transform = &grid.transform;
    Ok(origins
        .par_chunks(CHUNK)
        .zip(directions.par_chunks(CHUNK))
        .map(|(origins, directions)| {
            let mut q = int.query();
            let mut found: Vec<TimeSpan> = Vec::new();
            let mut counts = Vec::with_capacity(origins.len());
            let mut spans = Vec::new();
            for (o, d) in origins.iter().zip(directions) {
                let r = ray(o, d);
                // The index ray of a world ray has a unit direction: its times are
                // index lengths, `len` of them per unit of the world parameter.
                let (inside, len) = match space {
                    oxvdb_ray_space::OXVDB_RAY_WORLD => {
                        (q.set_world_ray(&r), xf.world_to_index_dir(r.dir()).length())
                    }
                    oxvdb_ray_space::OXVDB_RAY_INDEX => (q.set_index_ray(&r), 1.0),
                };
                if inside {
                    q.hits(&mut found);
                } else {
                    found.clear();
                }
                counts.push(found.len());
                if len == 1.0 {
                    spans.extend(found.iter().map(|s| [s.t0, s.t1]));
                } else {
                    spans.extend(found.iter().map(|s| [s.t0 / len, s.t1 / len]));
                }
            }
            (counts, spans)
        })
        .collect())
}

fn too_small(what: &str, total: usize, capacity: usize) -> Error {
    Error::new(
        OXVDB_STATUS_BUFFER_TOO_SMALL,
        format!("{total} {what} do not fit a buffer of {capacity}"),
    )
}

macro_rules! level_set_ray_api {
    ($s:ident, $t:ty) => {
        paste::paste! {
            /// Intersects `n` rays with the isosurface of level set `grid`: ray `i` is
            /// `origins[i] + t * directions[i]` for t in [1e-9, DBL_MAX] (OpenVDB's default
            /// ray), in the space `options->space` says. The search is OpenVDB's
            /// `LevelSetRayIntersector` (hierarchical DDA to the leaves, trilinear samples
            /// where the ray leaves each voxel near the surface, linear interpolation at the
            /// first sign change, `options->iterations` refinements); `options->crossing`
            /// picks the nearest crossing or the farthest. NULL `options`: world space, the
            /// nearest crossing, isovalue 0, no refinement.
            ///
            /// Outputs, each NULL or an array of `n`: `hit_out[i]` 1 or 0; on a hit only,
            /// `t_out[i]` (the ray's own parameter: in world space the parameter of
            /// `origin + t * direction` as given, OpenVDB's world time when the direction has
            /// unit length), `position_out[i]` (the crossing point) and `normal_out[i]` (unit
            /// gradient of the trilinear field there, pointing to larger values; world space:
            /// mapped through the transform; zero where the gradient vanishes). On a miss
            /// `t_out`, `position_out` and `normal_out` are left untouched. Rays with a
            /// zero, infinite or NaN origin or direction miss.
            ///
            /// Fails with OXVDB_STATUS_INVALID_ARGUMENT, writing nothing, unless `grid` has
            /// class "level set", uniform voxels and active values, and the isovalue lies
            /// strictly inside (-background, background); or if `options->iterations` is
            /// over 64 or `n` rays do not fit in memory. Unknown enum values fail with
            /// OXVDB_STATUS_INVALID_ENUM. `n == 0` allows NULL arrays.
            ///
            /// Ownership: borrows the arrays for the call. Threads: reads `grid` (any
            /// number of threads may call on one grid at once); runs in parallel inside, in
            /// chunks of rays with one query each, on the library's thread pool; every
            /// result is the same at any thread count.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _intersect_rays>](
                grid: *const super::grid::[<oxvdb_grid_ $s>],
                options: *const oxvdb_ray_options,
                n: usize,
                origins: *const [f64; 3],
                directions: *const [f64; 3],
                hit_out: *mut u8,
                t_out: *mut f64,
                position_out: *mut [f64; 3],
                normal_out: *mut [f64; 3],
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (g, options, origins, directions) = unsafe {
                        (
                            body_ref(grid, "grid")?,
                            options.as_ref(),
                            slice(origins, n, "origins")?,
                            slice(directions, n, "directions")?,
                        )
                    };
                    // SAFETY: as above; outputs may be NULL.
                    let out = unsafe {
                        HitOut {
                            hit: optional_out(hit_out, n, "hit_out")?,
                            t: optional_out(t_out, n, "t_out")?,
                            position: optional_out(position_out, n, "position_out")?,
                            normal: optional_out(normal_out, n, "normal_out")?,
                        }
                    };
                    let opts = Options::check(options)?;
                    intersect_rays::<$t>(&g.grid, &opts, origins, directions, out)
                })
            }

            /// Every crossing of one ray with the isosurface of level set `grid`, in order
            /// along the ray: the times (as `_intersect_rays` reports them, in the space
            /// `options->space` says; `options->crossing` is checked but not used) into
            /// `times_out[0 .. *count_out]`. `origin` and `direction` are 3 doubles each.
            /// `*count_out` receives the number of crossings; when it is over `capacity` the
            /// call fails with OXVDB_STATUS_BUFFER_TOO_SMALL, still writing `*count_out` (the
            /// total) but nothing to `times_out`: call again with a larger buffer. `times_out`
            /// may be NULL when `capacity` is 0. Other failures as `_intersect_rays`, writing
            /// nothing.
            ///
            /// Ownership: borrows the arrays for the call. Threads: reads `grid`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _ray_crossings>](
                grid: *const super::grid::[<oxvdb_grid_ $s>],
                options: *const oxvdb_ray_options,
                origin: *const f64,
                direction: *const f64,
                times_out: *mut f64,
                capacity: usize,
                count_out: *mut usize,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked; the
                    // origin and direction are 3 doubles each.
                    let (g, options, origin, direction, buf, count) = unsafe {
                        (
                            body_ref(grid, "grid")?,
                            options.as_ref(),
                            slice(origin.cast::<[f64; 3]>(), 1, "origin")?,
                            slice(direction.cast::<[f64; 3]>(), 1, "direction")?,
                            slice_out(times_out, capacity, "times_out")?,
                            Out::new(count_out, "count_out")?,
                        )
                    };
                    let opts = Options::check(options)?;
                    let found = crossings::<$t>(&g.grid, &opts, &origin[0], &direction[0])?;
                    if found.len() > capacity {
                        count.write(found.len());
                        return Err(too_small("crossings", found.len(), capacity));
                    }
                    for (b, t) in buf.iter_mut().zip(&found) {
                        b.write(*t);
                    }
                    count.write(found.len());
                    Ok(())
                })
            }
        }
    };
}

level_set_ray_api!(f32, f32);
level_set_ray_api!(f64, f64);

macro_rules! volume_ray_api {
    ($s:ident, $t:ty, $v:ty, $e:ty, $what:literal) => { paste::paste! {
        /// The spans of `n` rays over the active regions of `grid` (OpenVDB's
        /// `VolumeRayIntersector::hits`): ray `i` is `origins[i] + t * directions[i]`
        /// for t in [1e-9, DBL_MAX], in `space` (an `oxvdb_ray_space`); a span is an
        /// interval of times [t0, t1] where the ray crosses leaves and active tiles of
        /// the grid's topology, its active voxels first dilated by `dilation` (at most
        /// 64) face-neighbour steps (tiles left alone) to cover interpolation kernels.
        /// Spans are resolved to leaves and tiles, not voxels, and come in order along
        /// each ray. Times are the ray's own parameter in the space given: in world
        /// space the parameter of `origin + t * direction` as given (OpenVDB's `hits`
        /// report index-space times of the normalized index ray: those times over the
        /// index length of `direction`), in index space the parameter of the index
        /// ray as given, equal to OpenVDB's.
        ///
        /// The spans of ray `i` go to `spans_out[offsets_out[i] .. offsets_out[i + 1]]`,
        /// each as {t0, t1}; `offsets_out` has `n + 1` entries (`offsets_out[0] == 0`,
        /// `offsets_out[n]` the total). When the total is over `capacity` the call fails
        /// with OXVDB_STATUS_BUFFER_TOO_SMALL, still filling `offsets_out` (so
        /// `offsets_out[n]` is the capacity needed) but writing nothing to `spans_out`.
        /// `spans_out` may be NULL when `capacity` is 0; origins and directions when `n` is
        /// 0. Rays with a zero, infinite or NaN origin or direction have no spans.
        ///
        /// Fails with OXVDB_STATUS_INVALID_ARGUMENT, writing nothing, unless the grid has
        /// uniform voxels and active values, or if `dilation` is over 64 or `n` rays do
        /// not fit in memory; a bad `space` with OXVDB_STATUS_INVALID_ENUM. Each call
        /// copies (and dilates) the grid's topology once: batch rays into few calls.
        ///
        /// Ownership: borrows the arrays for the call. Threads: reads `grid` (any
        /// number of threads may call on one grid at once); runs in parallel inside, in
        /// chunks of rays with one query each, on the library's thread pool.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _volume_spans>](
            grid: *const super::grid::[<oxvdb_grid_ $s>],
            space: u32,
            dilation: u32,
            n: usize,
            origins: *const [f64; 3],
            directions: *const [f64; 3],
            spans_out: *mut [f64; 2],
            capacity: usize,
            offsets_out: *mut usize,
        ) -> oxvdb_status {
            boundary(|| {
                let entries = n.checked_add(1).ok_or_else(|| {
                    Error::new(OXVDB_STATUS_INVALID_ARGUMENT, format!("{n} rays do not fit in memory"))
                })?;
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, origins, directions, buf, offsets) = unsafe {
                    (
                        body_ref(grid, "grid")?,
                        slice(origins, n, "origins")?,
                        slice(directions, n, "directions")?,
                        slice_out(spans_out, capacity, "spans_out")?,
                        slice_out(offsets_out, entries, "offsets_out")?,
                    )
                };
                let space = ray_space(space)?;
                let found = volume_spans::<$t>(&g.grid, space, dilation, origins, directions)?;
                let mut total = 0usize;
                if let Some((last, each)) = offsets.split_last_mut() {
                    for (o, c) in each.iter_mut().zip(found.iter().flat_map(|(c, _)| c)) {
                        o.write(total);
                        total += c;
                    }
                    last.write(total);
                }
                if total > capacity {
                    return Err(too_small("spans", total, capacity));
                }
                for (b, s) in buf.iter_mut().zip(found.iter().flat_map(|(_, s)| s)) {
                    b.write(*s);
                }
                Ok(())
            })
        }
    }};
}

for_each_value_type!(volume_ray_api);

#[cfg(test)]
mod tests {
    use crate::capi::error::OXVDB_STATUS_INVALID_ENUM;
    use std::ffi::CStr;
    use std::ptr;

    use super::super::error::{
        OXVDB_STATUS_FREED_HANDLE, OXVDB_STATUS_NULL_POINTER, OXVDB_STATUS_OK,
        OXVDB_STATUS_WRONG_HANDLE_TYPE, oxvdb_last_error_message,
    };
    use super::super::grid::{
        oxvdb_grid_f32, oxvdb_grid_f32_free, oxvdb_grid_f32_new, oxvdb_grid_f32_set,
        oxvdb_grid_f32_set_scale_translation, oxvdb_grid_i32_free, oxvdb_grid_i32_new,
        oxvdb_grid_i32_set,
    };
    use super::super::level_set::{oxvdb_level_set_sphere_f32, oxvdb_level_set_sphere_f64};
    use super::super::types::{oxvdb_coord, oxvdb_vec3d, oxvdb_vec3f};
    use super::*;
    use crate::tools::ray::VolumeRayQuery;

    fn message() -> String {
        // SAFETY: the library's message is a valid C string until the next failure.
        unsafe { CStr::from_ptr(oxvdb_last_error_message()) }
            .to_string_lossy()
            .into_owned()
    }

    /// A radius-10 sphere of voxel 0.5 around (1, -2, 0.5), moved by a translation.
    fn sphere() -> *mut oxvdb_grid_f32 {
        let mut g = ptr::null_mut();
        let c = oxvdb_vec3f {
            x: 1.0,
            y: -2.0,
            z: 0.5,
        };
        // SAFETY: a valid output pointer.
        let status = unsafe { oxvdb_level_set_sphere_f32(10.0, c, 0.5, 3.0, &mut g) };
        assert_eq!(status, OXVDB_STATUS_OK);
        g
    }

    /// `n` rays from a shell of radius 30 around the sphere to points near it, a few
    /// of them malformed (zero, NaN), some from inside.
    fn rays(n: usize) -> (Vec<[f64; 3]>, Vec<[f64; 3]>) {
        let mut state = 7u64;
        let mut rnd = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let c = DVec3::new(1.0, -2.0, 0.5);
        let (mut o, mut d) = (Vec::new(), Vec::new());
        for i in 0..n {
            let r = if i % 5 == 0 { 3.0 } else { 30.0 };
            let eye = c + DVec3::new(rnd(), rnd(), rnd()).normalize() * r;
            let target = c + DVec3::new(rnd(), rnd(), rnd()) * 12.0;
            let mut dir = (target - eye).normalize();
            if i % 7 == 0 {
                dir *= 2.5; // not unit length
            }
            if i == 3 {
                dir = DVec3::ZERO;
            }
            if i == 4 {
                dir.x = f64::NAN;
            }
            o.push(eye.to_array());
            d.push(dir.to_array());
        }
        (o, d)
    }

    /// Status paths: NULL, freed and wrong handles, NULL arrays, bad enums and options,
    /// grids the intersector refuses, arrays too large; nothing written on failure.
    #[test]
    fn status_paths() {
        // SAFETY: every pointer is NULL, a valid array or output, or a handle of this
        // library (live or freed), as the header's rules allow.
        unsafe {
            let g = sphere();
            let (o, d) = rays(4);
            let mut hit = [9u8; 4];
            let call = |g: *const oxvdb_grid_f32, opts: *const oxvdb_ray_options, n, o, d, hit| {
                oxvdb_grid_f32_intersect_rays(
                    g,
                    opts,
                    n,
                    o,
                    d,
                    hit,
                    ptr::null_mut(),
                    ptr::null_mut(),
                    ptr::null_mut(),
                )
            };
            let (op, dp, hp) = (o.as_ptr(), d.as_ptr(), hit.as_mut_ptr());
            assert_eq!(
                call(ptr::null(), ptr::null(), 4, op, dp, hp),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(
                call(g, ptr::null(), 4, ptr::null(), dp, hp),
                OXVDB_STATUS_NULL_POINTER
            );
            assert!(message().contains("origins"));
            assert_eq!(
                call(g, ptr::null(), 4, op, ptr::null(), hp),
                OXVDB_STATUS_NULL_POINTER
            );
            // n * 24 bytes overflows: refused before anything is read.
            assert_eq!(
                call(g, ptr::null(), usize::MAX / 8, op, dp, hp),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            let bad = |o: oxvdb_ray_options| call(g, &o, 4, op, dp, hp);
            let ok = oxvdb_ray_options::default();
            assert_eq!(
                bad(oxvdb_ray_options { space: 2, ..ok }),
                OXVDB_STATUS_INVALID_ENUM
            );
            assert_eq!(
                bad(oxvdb_ray_options { crossing: 7, ..ok }),
                OXVDB_STATUS_INVALID_ENUM
            );
            assert_eq!(
                bad(oxvdb_ray_options {
                    iterations: 65,
                    ..ok
                }),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            // The band is +-1.5 (3 voxels of 0.5): 1.5 itself, NaN and inf are outside.
            for iso in [1.5, -1.5, f64::NAN, f64::INFINITY, 1e300] {
                assert_eq!(
                    bad(oxvdb_ray_options {
                        isovalue: iso,
                        ..ok
                    }),
                    OXVDB_STATUS_INVALID_ARGUMENT,
                    "isovalue {iso}"
                );
                assert!(message().contains("narrow band"), "{}", message());
            }
            assert_eq!(hit, [9; 4]);
            // n == 0 takes NULL arrays.
            assert_eq!(
                call(g, ptr::null(), 0, ptr::null(), ptr::null(), ptr::null_mut()),
                OXVDB_STATUS_OK
            );

            // A grid without the level-set class, and one with non-uniform voxels.
            let mut plain = ptr::null_mut();
            assert_eq!(oxvdb_grid_f32_new(1.0, &mut plain), OXVDB_STATUS_OK);
            assert_eq!(
                oxvdb_grid_f32_set(plain, oxvdb_coord { x: 0, y: 0, z: 0 }, 0.5),
                OXVDB_STATUS_OK
            );
            assert_eq!(
                call(plain, ptr::null(), 4, op, dp, hp),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            assert!(message().contains("level set"), "{}", message());
            let stretched = oxvdb_vec3d {
                x: 1.0,
                y: 2.0,
                z: 1.0,
            };
            assert_eq!(
                oxvdb_grid_f32_set_scale_translation(g, stretched, oxvdb_vec3d::default()),
                OXVDB_STATUS_OK
            );
            assert_eq!(
                call(g, ptr::null(), 4, op, dp, hp),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            assert!(message().contains("uniform"), "{}", message());
            let mut spans = [[0.0; 2]; 8];
            let mut offsets = [77usize; 5];
            assert_eq!(
                oxvdb_grid_f32_volume_spans(
                    g,
                    0,
                    0,
                    4,
                    op,
                    dp,
                    spans.as_mut_ptr(),
                    8,
                    offsets.as_mut_ptr()
                ),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            assert_eq!(offsets, [77; 5]);

            // Volume spans: a bad space, too much dilation, NULL offsets, n + 1 overflow.
            let vs = |space, dilation, n, offsets: *mut usize| {
                oxvdb_grid_f32_volume_spans(
                    plain,
                    space,
                    dilation,
                    n,
                    op,
                    dp,
                    ptr::null_mut(),
                    0,
                    offsets,
                )
            };
            let off = offsets.as_mut_ptr();
            assert_eq!(vs(2, 0, 4, off), OXVDB_STATUS_INVALID_ENUM);
            assert_eq!(vs(0, 65, 4, off), OXVDB_STATUS_INVALID_ARGUMENT);
            assert_eq!(vs(0, 0, 4, ptr::null_mut()), OXVDB_STATUS_NULL_POINTER);
            assert_eq!(vs(0, 0, 0, ptr::null_mut()), OXVDB_STATUS_NULL_POINTER);
            assert_eq!(vs(0, 0, usize::MAX, off), OXVDB_STATUS_INVALID_ARGUMENT);
            assert_eq!(offsets, [77; 5]);
            assert_eq!(vs(0, 1, 0, off), OXVDB_STATUS_OK);
            assert_eq!(offsets[0], 0);

            // An i32 grid has volume spans too; an empty one is refused.
            let mut ig = ptr::null_mut();
            assert_eq!(oxvdb_grid_i32_new(0, &mut ig), OXVDB_STATUS_OK);
            assert_eq!(
                oxvdb_grid_i32_volume_spans(ig, 0, 0, 0, op, dp, ptr::null_mut(), 0, off),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            assert!(message().contains("no active"), "{}", message());
            assert_eq!(
                oxvdb_grid_i32_set(ig, oxvdb_coord { x: 0, y: 0, z: 0 }, 3),
                OXVDB_STATUS_OK
            );
            assert_eq!(
                oxvdb_grid_i32_volume_spans(ig, 0, 0, 0, op, dp, ptr::null_mut(), 0, off),
                OXVDB_STATUS_OK
            );
            assert_eq!(
                oxvdb_grid_f32_volume_spans(ig.cast(), 0, 0, 0, op, dp, ptr::null_mut(), 0, off),
                OXVDB_STATUS_WRONG_HANDLE_TYPE
            );
            assert_eq!(oxvdb_grid_i32_free(ig), OXVDB_STATUS_OK);

            // Crossings: NULL origin, NULL count, NULL times with a capacity.
            let mut count = 99usize;
            let mut times = [0.0; 4];
            let cr = |o: *const f64, times: *mut f64, cap, count: *mut usize| {
                oxvdb_grid_f32_ray_crossings(plain, ptr::null(), o, o, times, cap, count)
            };
            let o0 = o[0].as_ptr();
            assert_eq!(
                cr(ptr::null(), times.as_mut_ptr(), 4, &mut count),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(
                cr(o0, times.as_mut_ptr(), 4, ptr::null_mut()),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(
                cr(o0, ptr::null_mut(), 4, &mut count),
                OXVDB_STATUS_NULL_POINTER
            );
            assert_eq!(
                cr(o0, ptr::null_mut(), 0, &mut count),
                OXVDB_STATUS_INVALID_ARGUMENT
            );
            assert_eq!(count, 99);

            assert_eq!(oxvdb_grid_f32_free(plain), OXVDB_STATUS_OK);
            assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
            assert_eq!(
                call(g, ptr::null(), 4, op, dp, hp),
                OXVDB_STATUS_FREED_HANDLE
            );
            assert_eq!(hit, [9; 4]);
        }
    }

    /// The batched call gives what one engine query gives each ray, in world and index
    /// space, nearest and farthest, with refinement, at chunk boundaries; misses leave
    /// the optional outputs untouched, and NULL outputs change nothing else.
    #[test]
    fn batched_hits_equal_the_engine() {
        let n = 3 * CHUNK + 17;
        let (o, d) = rays(n);
        // SAFETY: valid arrays of n elements, a live handle.
        unsafe {
            let g = sphere();
            let grid = &body_ref(g, "grid").unwrap().grid;
            for (space, crossing, iterations) in [(0, 0, 0), (0, 1, 0), (1, 0, 2), (1, 1, 0)] {
                let opts = oxvdb_ray_options {
                    space,
                    crossing,
                    isovalue: 0.25,
                    iterations,
                };
                let mut hit = vec![7u8; n];
                let mut t = vec![-1.0; n];
                let mut pos = vec![[-1.0; 3]; n];
                let mut nml = vec![[-1.0; 3]; n];
                assert_eq!(
                    oxvdb_grid_f32_intersect_rays(
                        g,
                        &opts,
                        n,
                        o.as_ptr(),
                        d.as_ptr(),
                        hit.as_mut_ptr(),
                        t.as_mut_ptr(),
                        pos.as_mut_ptr(),
                        nml.as_mut_ptr()
                    ),
                    OXVDB_STATUS_OK
                );
                let int = LevelSetRayIntersector::new(grid, 0.25f32)
                    .unwrap()
                    .with_iterations(iterations);
                let mut q = int.query();
                let which = if crossing == 0 {
                    Crossing::Nearest
                } else {
                    Crossing::Farthest
                };
                let mut hits = 0;
                for i in 0..n {
                    let r = ray(&o[i], &d[i]);
                    let want = if space == 0 {
                        q.intersect_world_at(&r, which)
                    } else {
                        q.intersect_index_at(&r, which)
                    };
                    match want {
                        Some(h) => {
                            hits += 1;
                            assert_eq!(hit[i], 1);
                            assert_eq!(t[i], h.t);
                            assert_eq!(pos[i], h.position.to_array());
                            assert_eq!(nml[i], h.normal.to_array());
                            if space == 0 {
                                // The world time is the parameter of the ray as given.
                                let p = r.at(t[i]);
                                assert!((p - h.position).length() < 1e-9);
                            }
                        }
                        None => {
                            assert_eq!(hit[i], 0);
                            assert_eq!((t[i], pos[i], nml[i]), (-1.0, [-1.0; 3], [-1.0; 3]));
                        }
                    }
                }
                assert!(hits > n / 3 && hits < n, "{hits} of {n}");
                // Only `t`: the same times.
                let mut t2 = vec![-1.0; n];
                assert_eq!(
                    oxvdb_grid_f32_intersect_rays(
                        g,
                        &opts,
                        n,
                        o.as_ptr(),
                        d.as_ptr(),
                        ptr::null_mut(),
                        t2.as_mut_ptr(),
                        ptr::null_mut(),
                        ptr::null_mut()
                    ),
                    OXVDB_STATUS_OK
                );
                assert_eq!(t, t2);
            }
            // NULL options: world, nearest, isovalue 0.
            let mut t = vec![-1.0; n];
            assert_eq!(
                oxvdb_grid_f32_intersect_rays(
                    g,
                    ptr::null(),
                    n,
                    o.as_ptr(),
                    d.as_ptr(),
                    ptr::null_mut(),
                    t.as_mut_ptr(),
                    ptr::null_mut(),
                    ptr::null_mut()
                ),
                OXVDB_STATUS_OK
            );
            let int = LevelSetRayIntersector::new(grid, 0.0f32).unwrap();
            let mut q = int.query();
            for i in 0..n {
                let want = q.intersect_world(&ray(&o[i], &d[i])).map_or(-1.0, |h| h.t);
                assert_eq!(t[i], want);
            }
            assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
        }
    }

    /// All crossings of one ray: the engine's, in order; the nearest and farthest are
    /// the first and last; a buffer too small reports the count and writes no time.
    #[test]
    fn crossings_of_one_ray() {
        // SAFETY: valid arrays, a live handle.
        unsafe {
            let mut g = ptr::null_mut();
            let c = oxvdb_vec3f {
                x: 0.0,
                y: 0.0,
                z: 0.0,
            };
            assert_eq!(
                oxvdb_level_set_sphere_f64(5.0, c, 0.25, 3.0, &mut g),
                OXVDB_STATUS_OK
            );
            // Through the centre along x from outside: enters at 15, leaves at 25.
            let (o, d) = ([-20.0, 0.1, 0.05], [1.0, 0.0, 0.0]);
            let mut times = [0.0; 4];
            let mut count = 0;
            assert_eq!(
                oxvdb_grid_f64_ray_crossings(
                    g,
                    ptr::null(),
                    o.as_ptr(),
                    d.as_ptr(),
                    times.as_mut_ptr(),
                    4,
                    &mut count
                ),
                OXVDB_STATUS_OK
            );
            assert_eq!(count, 2);
            assert!((times[0] - 15.0).abs() < 0.01 && (times[1] - 25.0).abs() < 0.01);
            let mut near = [0.0; 2];
            for (crossing, want) in [(0, times[0]), (1, times[1])] {
                let opts = oxvdb_ray_options {
                    crossing,
                    ..Default::default()
                };
                assert_eq!(
                    oxvdb_grid_f64_intersect_rays(
                        g,
                        &opts,
                        1,
                        &o,
                        &d,
                        ptr::null_mut(),
                        near.as_mut_ptr(),
                        ptr::null_mut(),
                        ptr::null_mut()
                    ),
                    OXVDB_STATUS_OK
                );
                assert_eq!(near[0], want);
            }
            // Index space (voxel 0.25): times four times longer for the same direction.
            let index = oxvdb_ray_options {
                space: 1,
                ..Default::default()
            };
            let oi = [-80.0, 0.4, 0.2];
            let mut ti = [0.0; 2];
            assert_eq!(
                oxvdb_grid_f64_ray_crossings(
                    g,
                    &index,
                    oi.as_ptr(),
                    d.as_ptr(),
                    ti.as_mut_ptr(),
                    2,
                    &mut count
                ),
                OXVDB_STATUS_OK
            );
            assert!((ti[0] - 60.0).abs() < 0.04 && (ti[1] - 100.0).abs() < 0.04);
            let mut one = [-3.0];
            assert_eq!(
                oxvdb_grid_f64_ray_crossings(
                    g,
                    ptr::null(),
                    o.as_ptr(),
                    d.as_ptr(),
                    one.as_mut_ptr(),
                    1,
                    &mut count
                ),
                OXVDB_STATUS_BUFFER_TOO_SMALL
            );
            assert_eq!((count, one[0]), (2, -3.0));
            count = 9;
            assert_eq!(
                oxvdb_grid_f64_ray_crossings(
                    g,
                    ptr::null(),
                    o.as_ptr(),
                    d.as_ptr(),
                    ptr::null_mut(),
                    0,
                    &mut count
                ),
                OXVDB_STATUS_BUFFER_TOO_SMALL
            );
            assert_eq!(count, 2);
            // A ray that misses: no crossings, OK with no buffer.
            let away = [0.0, 0.0, -1.0];
            assert_eq!(
                oxvdb_grid_f64_ray_crossings(
                    g,
                    ptr::null(),
                    o.as_ptr(),
                    away.as_ptr(),
                    ptr::null_mut(),
                    0,
                    &mut count
                ),
                OXVDB_STATUS_OK
            );
            assert_eq!(count, 0);
            assert_eq!(super::super::grid::oxvdb_grid_f64_free(g), OXVDB_STATUS_OK);
        }
    }

    /// Volume spans equal the engine's hits, in index space bit for bit and in world
    /// space over the index length of the direction; offsets partition them; a
    /// capacity too small fills the offsets only.
    #[test]
    fn volume_spans_equal_the_engine() {
        let n = 2 * CHUNK + 5;
        let (o, d) = rays(n);
        // SAFETY: valid arrays, a live handle.
        unsafe {
            let g = sphere();
            let grid = &body_ref(g, "grid").unwrap().grid;
            for (space, dilation) in [(0u32, 0u32), (1, 0), (0, 1)] {
                let mut offsets = vec![0usize; n + 1];
                assert_eq!(
                    oxvdb_grid_f32_volume_spans(
                        g,
                        space,
                        dilation,
                        n,
                        o.as_ptr(),
                        d.as_ptr(),
                        ptr::null_mut(),
                        0,
                        offsets.as_mut_ptr()
                    ),
                    OXVDB_STATUS_BUFFER_TOO_SMALL
                );
                let total = offsets[n];
                assert!(total > n / 2, "{total} spans");
                let mut spans = vec![[-1.0; 2]; total + 1];
                let mut offsets2 = vec![0usize; n + 1];
                assert_eq!(
                    oxvdb_grid_f32_volume_spans(
                        g,
                        space,
                        dilation,
                        n,
                        o.as_ptr(),
                        d.as_ptr(),
                        spans.as_mut_ptr(),
                        total + 1,
                        offsets2.as_mut_ptr()
                    ),
                    OXVDB_STATUS_OK
                );
                assert_eq!(offsets, offsets2);
                assert_eq!(spans[total], [-1.0; 2]);
                let int = VolumeRayIntersector::new(grid, dilation).unwrap();
                let mut q: VolumeRayQuery<'_, f32> = int.query();
                let mut want = Vec::new();
                for i in 0..n {
                    let r = ray(&o[i], &d[i]);
                    let (inside, len) = if space == 0 {
                        let len = grid.transform.world_to_index_dir(r.dir()).length();
                        (q.set_world_ray(&r), len)
                    } else {
                        (q.set_index_ray(&r), 1.0)
                    };
                    want.clear();
                    if inside {
                        q.hits(&mut want);
                    }
                    let got = &spans[offsets[i]..offsets[i + 1]];
                    assert_eq!(got.len(), want.len(), "ray {i}");
                    for (g, w) in got.iter().zip(&want) {
                        assert_eq!(*g, [w.t0 / len, w.t1 / len]);
                        if space == 0 {
                            // The same points: world parameter on the world ray, index
                            // time on the index ray.
                            let p = grid.transform.index_to_world(q.index_pos(w.t0));
                            assert!((r.at(g[0]) - p).length() < 1e-9);
                        }
                    }
                }
            }
            assert_eq!(oxvdb_grid_f32_free(g), OXVDB_STATUS_OK);
        }
    }
}

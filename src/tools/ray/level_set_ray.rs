//! Ray intersection with the zero crossing (or any isovalue) of a narrow-band level set
//! (OpenVDB's `tools::LevelSetRayIntersector` with its `LinearSearchImpl`).
//!
//! The ray is clipped to the box of the grid's active nodes, walked through the leaves by
//! the hierarchical DDA, and stepped voxel by voxel inside them. At each active voxel
//! whose value lies within two voxels of the isovalue, the field is sampled trilinearly
//! where the ray leaves the voxel; at the first sign change between two samples the
//! crossing is found by linear interpolation of the times, optionally refined by more
//! interpolation steps. The arithmetic is OpenVDB's: DDA and times in double, the
//! trilinear sample in the grid's value type.
//!
//! Beyond OpenVDB: the farthest crossing and all crossings along a ray, and a miss never
//! reports a time.

use glam::DVec3;

use crate::math::{Coord, Ray};
use crate::tools::LevelSetValue;
use crate::tree::{Grid, Leaf, Leaf3, Node, ReadAccessor, Upper};

use super::RayError;
use super::hdda::{VoxelSearch, level_set_walk};

/// A crossing of a ray with the isosurface.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct RayHit {
    /// The ray time of the crossing: `position = eye + t * dir` of the ray as given.
    pub t: f64,
    /// The crossing point.
    pub position: DVec3,
    /// The unit surface normal (the field's gradient, pointing to positive values); zero
    /// where the gradient vanishes.
    pub normal: DVec3,
}

/// Which crossings a query reports.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Crossing {
    /// The first along the ray (OpenVDB's only mode).
    Nearest,
    /// The last along the ray.
    Farthest,
}

/// The shared, read-only part of level-set ray intersection: one per grid, used by any
/// number of threads, each through its own [`LevelSetRayQuery`].
#[derive(Clone)]
pub struct LevelSetRayIntersector<'a, T: LevelSetValue> {
    grid: &'a Grid<T>,
    iso: T,
    /// Voxels count as near the surface strictly inside `(min, max)`: the isovalue
    /// plus or minus two voxels.
    min: T,
    max: T,
    /// The active nodes' box; its max is the last voxel, not one past it (OpenVDB's).
    bbox: (DVec3, DVec3),
    iterations: u32,
}

impl<'a, T: LevelSetValue> LevelSetRayIntersector<'a, T> {
    /// An intersector for `grid` at `isovalue`, which must be a non-empty level set with
    /// uniform voxels and an isovalue strictly inside its band.
    pub fn new(grid: &'a Grid<T>, isovalue: T) -> Result<Self, RayError> {
        if grid.metadata.get_str("class") != Some("level set") {
            return Err(RayError::NotLevelSet);
        }
        if !grid.transform.has_uniform_voxels() {
            return Err(RayError::NonUniformVoxels);
        }
        let bbox = grid.tree.active_node_bbox().ok_or(RayError::EmptyGrid)?;
        let bg = grid.tree.background();
        if !(isovalue > -bg && isovalue < bg) {
            return Err(RayError::IsovalueOutsideBand {
                isovalue: isovalue.to_f64(),
                background: bg.to_f64(),
            });
        }
        let two = T::from_f64(2.0 * grid.transform.voxel_size().x);
        Ok(LevelSetRayIntersector {
            grid,
            iso: isovalue,
            min: isovalue - two,
            max: isovalue + two,
            bbox: (bbox.min.to_dvec3(), bbox.max.to_dvec3()),
            iterations: 0,
        })
    }

    /// Adds `n` refinement steps of the crossing (OpenVDB's `LinearSearchImpl`
    /// `Iterations`; 0 by default).
    pub fn with_iterations(mut self, n: u32) -> Self {
        self.iterations = n;
        self
    }

    /// The grid.
    pub fn grid(&self) -> &'a Grid<T> {
        self.grid
    }

    /// The isovalue.
    pub fn isovalue(&self) -> T {
        self.iso
    }

    /// Per-thread query state: a cached accessor and the search's samples.
    pub fn query(&self) -> LevelSetRayQuery<'_, T> {
        LevelSetRayQuery {
            search: Search {
                int: self,
                acc: self.grid.tree.read_accessor(),
                ray: Ray::new(DVec3::ZERO, DVec3::X),
                center: Coord::MAX,
                corners: [T::default(); 8],
                t: [0.0; 2],
                v: [T::default(); 2],
                v0_pending: false,
                time: 0.0,
                collect: None,
                leaf: None,
                zero_exit: f64::NEG_INFINITY,
            },
            times: Vec::new(),
        }
    }
}

/// One thread's ray queries against a [`LevelSetRayIntersector`].
pub struct LevelSetRayQuery<'a, T: LevelSetValue> {
    search: Search<'a, T>,
    times: Vec<f64>,
}

impl<T: LevelSetValue> LevelSetRayQuery<'_, T> {
    /// The nearest crossing of a world-space ray, in world space (OpenVDB's
    /// `intersectsWS(ray, xyz, normal, time)`).
    pub fn intersect_world(&mut self, ray: &Ray) -> Option<RayHit> {
        self.intersect_world_at(ray, Crossing::Nearest)
    }

    /// The nearest crossing of an index-space ray, in index space (OpenVDB's
    /// `intersectsIS`; the normal is the index-space gradient, normalized).
    pub fn intersect_index(&mut self, ray: &Ray) -> Option<RayHit> {
        self.intersect_index_at(ray, Crossing::Nearest)
    }

    /// The nearest or farthest crossing of a world-space ray, in world space.
    pub fn intersect_world_at(&mut self, ray: &Ray, which: Crossing) -> Option<RayHit> {
        let index_ray = self.world_ray(ray)?;
        let time = self.find(index_ray, which)?;
        Some(self.world_hit(ray, time))
    }

    /// The nearest or farthest crossing of an index-space ray, in index space.
    pub fn intersect_index_at(&mut self, ray: &Ray, which: Crossing) -> Option<RayHit> {
        if !ray.is_well_formed() {
            return None;
        }
        let time = self.find(*ray, which)?;
        Some(self.index_hit(time))
    }

    /// Every crossing of a world-space ray in order along it, in world space, into `out`
    /// (cleared first).
    pub fn all_world(&mut self, ray: &Ray, out: &mut Vec<RayHit>) {
        out.clear();
        let Some(index_ray) = self.world_ray(ray) else {
            return;
        };
        self.find_all(index_ray);
        let times = std::mem::take(&mut self.times);
        out.extend(times.iter().map(|&t| self.world_hit(ray, t)));
        self.times = times;
    }

    /// Every crossing of an index-space ray in order along it, in index space.
    pub fn all_index(&mut self, ray: &Ray, out: &mut Vec<RayHit>) {
        out.clear();
        if !ray.is_well_formed() {
            return;
        }
        self.find_all(*ray);
        let times = std::mem::take(&mut self.times);
        out.extend(times.iter().map(|&t| self.index_hit(t)));
        self.times = times;
    }

    /// The index-space ray of a world-space one, if well formed.
    fn world_ray(&self, ray: &Ray) -> Option<Ray> {
        if !ray.is_well_formed() {
            return None;
        }
        let r = ray.world_to_index(&self.search.int.grid.transform);
        r.is_well_formed().then_some(r)
    }

    /// The index-space time of the nearest or farthest crossing.
    fn find(&mut self, ray: Ray, which: Crossing) -> Option<f64> {
        match which {
            Crossing::Nearest => {
                let s = &mut self.search;
                s.collect = None;
                (s.clip(ray) && level_set_walk(s.int.grid.tree.root(), s)).then_some(s.time)
            }
            Crossing::Farthest => {
                self.find_all(ray);
                self.times.last().copied()
            }
        }
    }

    /// Every crossing time into `self.times`.
    fn find_all(&mut self, ray: Ray) {
        self.times.clear();
        let s = &mut self.search;
        if s.clip(ray) {
            s.collect = Some(std::mem::take(&mut self.times));
            s.zero_exit = f64::NEG_INFINITY;
            level_set_walk(s.int.grid.tree.root(), s);
            self.times = s.collect.take().unwrap_or_default();
        }
    }

    /// The crossing at index time `time` of the current ray, in index space.
    fn index_hit(&mut self, time: f64) -> RayHit {
        let p = self.search.ray.at(time);
        RayHit {
            t: time,
            position: p,
            normal: self.search.gradient(p).normalize_or_zero(),
        }
    }

    /// The crossing at index time `time` of the current ray, in the world space of
    /// `world` (the ray as the caller gave it).
    fn world_hit(&mut self, world: &Ray, time: f64) -> RayHit {
        let xf = self.search.int.grid.transform;
        let p = self.search.ray.at(time);
        let g = self.search.gradient(p);
        // The index ray has unit direction: `time` is index length along it, and the
        // world parameter is that over the index length of one world `dir`.
        let t = time / xf.world_to_index_dir(world.dir()).length();
        RayHit {
            t,
            position: xf.index_to_world(p),
            normal: xf.index_to_world_gradient(g).normalize_or_zero(),
        }
    }
}

/// The voxel-level linear search the hierarchical walk drives.
struct Search<'a, T: LevelSetValue> {
    int: &'a LevelSetRayIntersector<'a, T>,
    acc: ReadAccessor<'a, Upper<T>>,
    /// The current index-space ray; its interval is the node being walked.
    ray: Ray,
    /// The voxel whose 8 corners `corners` holds (x-major: index `4x + 2y + z`).
    center: Coord,
    corners: [T; 8],
    /// The last two samples: times and values minus the isovalue.
    t: [f64; 2],
    v: [T; 2],
    /// `v[0]` is not yet sampled at `t[0]`: a leaf's entry sample is taken only once
    /// the leaf has a voxel near the surface (the same value, sampled later).
    v0_pending: bool,
    /// The crossing found.
    time: f64,
    /// Where all crossings go, when all are wanted.
    collect: Option<Vec<f64>>,
    /// The leaf being walked, read directly.
    leaf: Option<&'a Leaf3<T>>,
    /// When collecting: the time of the last crossing's exit sample if that sample was
    /// exactly on the surface (else -inf). An interval starting there on a zero sample
    /// holds the same crossing again, not a new one.
    zero_exit: f64,
}

impl<T: LevelSetValue> Search<'_, T> {
    /// Sets the ray, clipped to the active nodes' box; false if it misses the box.
    fn clip(&mut self, ray: Ray) -> bool {
        self.ray = ray;
        let (min, max) = self.int.bbox;
        self.ray.clip_box(min, max)
    }

    /// Loads the 8 values of the cell whose smallest corner is `ijk`.
    #[inline]
    fn move_to(&mut self, ijk: Coord) {
        if ijk == self.center {
            return;
        }
        self.center = ijk;
        let inner = (ijk.x & 7) < 7 && (ijk.y & 7) < 7 && (ijk.z & 7) < 7;
        if inner && let Some(values) = self.acc.probe_leaf(ijk).and_then(|l| l.values_slice()) {
            let o = <Upper<T> as Node>::Leaf::coord_to_offset(ijk);
            for (i, c) in self.corners.iter_mut().enumerate() {
                *c = values[o + ((i >> 2) << 6) + (((i >> 1) & 1) << 3) + (i & 1)];
            }
            return;
        }
        for (i, c) in self.corners.iter_mut().enumerate() {
            let d = Coord::new((i >> 2) as i32, ((i >> 1) & 1) as i32, (i & 1) as i32);
            *c = self.acc.get_value(ijk + d);
        }
    }

    /// The fractional position of `p` in the cell it lies in, in the value type (as
    /// OpenVDB's `BoxStencil`, which subtracts in the value type).
    #[inline]
    fn local(&mut self, p: DVec3) -> [T; 3] {
        let ijk = Coord::new(p.x.floor() as i32, p.y.floor() as i32, p.z.floor() as i32);
        self.move_to(ijk);
        let c = self.center;
        [
            T::from_f64(p.x) - T::from_f64(c.x as f64),
            T::from_f64(p.y) - T::from_f64(c.y as f64),
            T::from_f64(p.z) - T::from_f64(c.z as f64),
        ]
    }

    /// The trilinear sample at time `time`, minus the isovalue (z, then y, then x).
    #[inline]
    fn sample(&mut self, time: f64) -> T {
        let p = self.ray.at(time);
        let [u, v, w] = self.local(p);
        let k = &self.corners;
        let lerp = |a: T, b: T, f: T| a + (b - a) * f;
        let c = lerp(lerp(k[0], k[1], w), lerp(k[2], k[3], w), v);
        let d = lerp(lerp(k[4], k[5], w), lerp(k[6], k[7], w), v);
        lerp(c, d, u) - self.int.iso
    }

    /// The index-space gradient of the trilinear field at `p` (OpenVDB's
    /// `BoxStencil::gradient`).
    fn gradient(&mut self, p: DVec3) -> DVec3 {
        let [u, v, w] = self.local(p);
        let k = self.corners;
        let lerp = |a: T, b: T, f: T| a + (b - a) * f;
        let d = [k[1] - k[0], k[3] - k[2], k[5] - k[4], k[7] - k[6]];
        let gz = lerp(lerp(d[0], d[1], v), lerp(d[2], d[3], v), u);
        let e = [
            k[0] + d[0] * w,
            k[2] + d[1] * w,
            k[4] + d[2] * w,
            k[6] + d[3] * w,
        ];
        let gx = lerp(e[2], e[3], v) - lerp(e[0], e[1], v);
        let gy = lerp(e[1] - e[0], e[3] - e[2], u);
        DVec3::new(gx.to_f64(), gy.to_f64(), gz.to_f64())
    }

    /// The time where the line through the two samples crosses zero.
    #[inline]
    fn interpolate_time(&self) -> f64 {
        let (t, v) = (self.t, self.v);
        t[0] + (t[1] - t[0]) * v[0].to_f64() / (v[0] - v[1]).to_f64()
    }
}

/// `a * b <= 0` (OpenVDB's `ZeroCrossing`).
#[inline(always)]
fn crossing<T: LevelSetValue>(a: T, b: T) -> bool {
    a * b <= T::default()
}

impl<'a, T: LevelSetValue> VoxelSearch<'a, T> for Search<'a, T> {
    #[inline]
    fn ray(&self) -> &Ray {
        &self.ray
    }

    #[inline]
    fn set_range(&mut self, t0: f64, t1: f64) {
        self.ray.set_times(t0, t1);
    }

    #[inline]
    fn start(&mut self, t0: f64, leaf: &'a Leaf3<T>) {
        self.leaf = Some(leaf);
        self.t[0] = t0;
        self.v0_pending = true;
    }

    #[inline]
    fn visit(&mut self, ijk: Coord, t1: f64) -> bool {
        let (value, on) = match self.leaf {
            Some(leaf) if ijk.aligned(3) == leaf.origin() => leaf.probe_value(ijk),
            _ => self.acc.probe_value(ijk),
        };
        if !(on && value > self.int.min && value < self.int.max) {
            return false;
        }
        if self.v0_pending {
            self.v0_pending = false;
            self.v[0] = self.sample(self.t[0]);
        }
        self.t[1] = t1;
        self.v[1] = self.sample(t1);
        if crossing(self.v[0], self.v[1]) {
            let (entry_t, entry_v) = (self.t[0], self.v[0]);
            let (exit_t, exit_v) = (self.t[1], self.v[1]);
            self.time = self.interpolate_time();
            for _ in 0..self.int.iterations {
                let v = self.sample(self.time);
                let m = usize::from(crossing(self.v[0], v));
                self.v[m] = v;
                self.t[m] = self.time;
                self.time = self.interpolate_time();
            }
            let Some(all) = self.collect.as_mut() else {
                return true;
            };
            // `a * b <= 0` holds on both sides of an exact zero sample: the crossing
            // it ends is counted once.
            if !(entry_v == T::default() && entry_t <= self.zero_exit) {
                all.push(self.time);
            }
            (self.t[1], self.v[1]) = (exit_t, exit_v);
            if exit_v == T::default() {
                self.zero_exit = exit_t;
            }
        }
        self.t[0] = self.t[1];
        self.v[0] = self.v[1];
        false
    }
}

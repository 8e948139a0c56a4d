//! Rays, their intersections with boxes and spheres, and the Amanatides-Woo DDA that
//! steps a ray through the cells of a regular grid of any power-of-two size (OpenVDB's
//! `math::Ray` and `math::DDA`, with their conventions: a ray is `eye + t * dir` over
//! `[t0, t1]`, defaulting to `[1e-9, f64::MAX]`).

use glam::DVec3;

use super::{Coord, Transform};

/// A closed interval of ray times (OpenVDB's `Ray::TimeSpan`).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct TimeSpan {
    /// Entry time.
    pub t0: f64,
    /// Exit time.
    pub t1: f64,
}

impl TimeSpan {
    /// The spans OpenVDB treats as empty: `t1 - t0` at most 1e-9 (`Delta<double>`).
    pub const EPSILON: f64 = 1e-9;

    /// The unset span `(-1, -1)` the volume marcher starts from.
    pub const NONE: TimeSpan = TimeSpan { t0: -1.0, t1: -1.0 };

    /// True if the span is longer than [`TimeSpan::EPSILON`].
    #[inline]
    pub fn is_valid(&self) -> bool {
        self.t1 - self.t0 > Self::EPSILON
    }
}

/// A ray `eye + t * dir` for `t` in `[t0, t1]`, with `1 / dir` kept for box tests.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Ray {
    eye: DVec3,
    dir: DVec3,
    inv_dir: DVec3,
    t0: f64,
    t1: f64,
}

impl Ray {
    /// OpenVDB's default start time (`math::Delta<double>`), which keeps a ray from
    /// hitting the surface it starts on.
    pub const DEFAULT_T0: f64 = 1e-9;

    /// A ray over the default times `[1e-9, f64::MAX]`.
    pub fn new(eye: DVec3, dir: DVec3) -> Ray {
        Ray::with_times(eye, dir, Self::DEFAULT_T0, f64::MAX)
    }

    /// A ray over `[t0, t1]`.
    pub fn with_times(eye: DVec3, dir: DVec3, t0: f64, t1: f64) -> Ray {
        Ray {
            eye,
            dir,
            inv_dir: dir.recip(),
            t0,
            t1,
        }
    }

    /// The origin.
    #[inline]
    pub fn eye(&self) -> DVec3 {
        self.eye
    }

    /// The direction (not necessarily unit length).
    #[inline]
    pub fn dir(&self) -> DVec3 {
        self.dir
    }

    /// `1 / dir` per component (infinite along axes the ray is parallel to).
    #[inline]
    pub fn inv_dir(&self) -> DVec3 {
        self.inv_dir
    }

    /// The start time.
    #[inline]
    pub fn t0(&self) -> f64 {
        self.t0
    }

    /// The end time.
    #[inline]
    pub fn t1(&self) -> f64 {
        self.t1
    }

    /// The point at time `t`.
    #[inline]
    pub fn at(&self, t: f64) -> DVec3 {
        self.eye + self.dir * t
    }

    /// Moves the origin.
    pub fn set_eye(&mut self, eye: DVec3) {
        self.eye = eye;
    }

    /// Changes the direction.
    pub fn set_dir(&mut self, dir: DVec3) {
        self.dir = dir;
        self.inv_dir = dir.recip();
    }

    /// Changes the time interval.
    #[inline]
    pub fn set_times(&mut self, t0: f64, t1: f64) {
        self.t0 = t0;
        self.t1 = t1;
    }

    /// True if origin and direction are finite, the direction is not zero and the time
    /// interval is not empty or NaN: the rays every query accepts (others miss).
    pub fn is_well_formed(&self) -> bool {
        self.eye.is_finite()
            && self.dir.is_finite()
            && self.dir != DVec3::ZERO
            && self.t0 <= self.t1
    }

    /// This world-space ray in the index space of `xf`: direction normalized, times
    /// scaled so that `at(t)` maps to the same points (OpenVDB's `worldToIndex`).
    pub fn world_to_index(&self, xf: &Transform) -> Ray {
        let eye = xf.world_to_index(self.eye);
        let dir = xf.world_to_index_dir(self.dir);
        let len = dir.length();
        Ray::with_times(eye, dir / len, self.t0 * len, self.t1 * len)
    }

    /// This index-space ray in the world space of `xf` (OpenVDB's `indexToWorld`).
    pub fn index_to_world(&self, xf: &Transform) -> Ray {
        let eye = xf.index_to_world(self.eye);
        let dir = xf.index_to_world_dir(self.dir);
        let len = dir.length();
        Ray::with_times(eye, dir / len, self.t0 * len, self.t1 * len)
    }

    /// The times where the ray enters and leaves the box `[min, max]`, within its own
    /// interval (OpenVDB's slab test), or `None` if it misses.
    pub fn intersect_box(&self, min: DVec3, max: DVec3) -> Option<(f64, f64)> {
        let (mut t0, mut t1) = (self.t0, self.t1);
        for i in 0..3 {
            let mut a = (min[i] - self.eye[i]) * self.inv_dir[i];
            let mut b = (max[i] - self.eye[i]) * self.inv_dir[i];
            if a > b {
                std::mem::swap(&mut a, &mut b);
            }
            if a > t0 {
                t0 = a;
            }
            if b < t1 {
                t1 = b;
            }
            // A NaN slab (`0 * inf`: the eye on a face the ray is parallel to) fails
            // both comparisons above and leaves the interval as it is, as OpenVDB's.
            if t0 > t1 {
                return None;
            }
        }
        Some((t0, t1))
    }

    /// Narrows the ray's interval to the box `[min, max]`; false (ray unchanged) if it
    /// misses.
    pub fn clip_box(&mut self, min: DVec3, max: DVec3) -> bool {
        match self.intersect_box(min, max) {
            Some((t0, t1)) => {
                self.set_times(t0, t1);
                true
            }
            None => false,
        }
    }

    /// The times where the ray enters and leaves the sphere, within its interval
    /// (OpenVDB's `Ray::intersects(center, radius, t0, t1)`).
    pub fn intersect_sphere(&self, center: DVec3, radius: f64) -> Option<(f64, f64)> {
        let o = self.eye - center;
        let a = self.dir.length_squared();
        let b = 2.0 * self.dir.dot(o);
        let c = o.length_squared() - radius * radius;
        let d = b * b - 4.0 * a * c;
        if d.is_nan() || d < 0.0 {
            return None;
        }
        let q = -0.5 * if b < 0.0 { b + d.sqrt() } else { b - d.sqrt() };
        let (mut t0, mut t1) = (q / a, c / q);
        if t0 > t1 {
            std::mem::swap(&mut t0, &mut t1);
        }
        let (t0, t1) = (t0.max(self.t0), t1.min(self.t1));
        (t0 <= t1).then_some((t0, t1))
    }
}

/// Amanatides-Woo stepping through the cells of side `1 << LOG2` that a ray crosses, in
/// order (OpenVDB's `math::DDA<RayT, Log2Dim>`). `LOG2 = 0` steps voxel by voxel.
#[derive(Clone, Copy, Debug)]
pub struct Dda<const LOG2: u32> {
    t0: f64,
    t1: f64,
    cell: [i32; 3],
    step: [i32; 3],
    delta: DVec3,
    next: DVec3,
}

impl<const LOG2: u32> Dda<LOG2> {
    const DIM: i32 = 1 << LOG2;

    /// Starts at the cell containing `ray.at(t0)`, to walk until `t1`.
    #[inline]
    pub fn new(ray: &Ray, t0: f64, t1: f64) -> Self {
        let pos = ray.at(t0);
        let (dir, inv) = (ray.dir(), ray.inv_dir());
        let mut dda = Dda {
            t0,
            t1,
            cell: [0; 3],
            step: [0; 3],
            delta: DVec3::splat(f64::MAX),
            next: DVec3::splat(f64::MAX),
        };
        for axis in 0..3 {
            // `as` saturates a position outside index space; stepping wraps (a walk
            // that far is past its end time and stops).
            let c = (pos[axis].floor() as i32) & !(Self::DIM - 1);
            dda.cell[axis] = c;
            if dir[axis] == 0.0 {
                continue; // parallel to this axis: never steps along it
            }
            let (step, edge) = if inv[axis] > 0.0 {
                (Self::DIM, c as f64 + Self::DIM as f64)
            } else {
                (-Self::DIM, c as f64)
            };
            dda.step[axis] = step;
            dda.next[axis] = t0 + (edge - pos[axis]) * inv[axis];
            dda.delta[axis] = step as f64 * inv[axis];
        }
        dda
    }

    /// Starts at the ray's own interval.
    #[inline]
    pub fn from_ray(ray: &Ray) -> Self {
        Self::new(ray, ray.t0(), ray.t1())
    }

    /// Moves to the next cell; false once its entry time is past the end time.
    #[inline(always)]
    pub fn step(&mut self) -> bool {
        // The axis with the smallest next time, the largest axis on ties (OpenVDB's
        // `MinIndex`), with constant indices so the state stays in registers.
        let n = self.next;
        if n.z <= n.y && n.z <= n.x {
            self.t0 = n.z;
            self.next.z += self.delta.z;
            self.cell[2] = self.cell[2].wrapping_add(self.step[2]);
        } else if n.y <= n.x {
            self.t0 = n.y;
            self.next.y += self.delta.y;
            self.cell[1] = self.cell[1].wrapping_add(self.step[1]);
        } else {
            self.t0 = n.x;
            self.next.x += self.delta.x;
            self.cell[0] = self.cell[0].wrapping_add(self.step[0]);
        }
        self.t0 <= self.t1
    }

    /// The smallest voxel of the current cell.
    #[inline]
    pub fn voxel(&self) -> Coord {
        Coord::new(self.cell[0], self.cell[1], self.cell[2])
    }

    /// The time the ray entered the current cell.
    #[inline]
    pub fn time(&self) -> f64 {
        self.t0
    }

    /// The end time of the walk.
    #[inline]
    pub fn max_time(&self) -> f64 {
        self.t1
    }

    /// The time the ray leaves the current cell (at most the end time).
    #[inline]
    pub fn next(&self) -> f64 {
        self.t1.min(self.next.x).min(self.next.y).min(self.next.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dda_visits_each_crossed_voxel_once() {
        let ray = Ray::new(
            DVec3::new(0.5, 0.5, 0.5),
            DVec3::new(1.0, 0.5, 0.25).normalize(),
        );
        let mut dda = Dda::<0>::new(&ray, 0.0, 10.0);
        let mut cells = vec![dda.voxel()];
        let mut last = dda.time();
        while dda.step() {
            assert!(dda.time() >= last);
            last = dda.time();
            let v = dda.voxel();
            let p = cells.last().unwrap();
            // Face neighbours: exactly one axis moves by one.
            let d = (v.x - p.x).abs() + (v.y - p.y).abs() + (v.z - p.z).abs();
            assert_eq!(d, 1);
            cells.push(v);
        }
        // The point at the end lies in the last cell.
        let end = ray.at(10.0);
        let c = *cells.last().unwrap();
        assert_eq!(
            Coord::new(
                end.x.floor() as i32,
                end.y.floor() as i32,
                end.z.floor() as i32
            ),
            c
        );
    }

    #[test]
    fn dda_parallel_and_backwards() {
        let ray = Ray::new(DVec3::new(-0.5, 3.5, 7.5), DVec3::new(-1.0, 0.0, 0.0));
        let mut dda = Dda::<3>::new(&ray, 0.0, 20.0);
        assert_eq!(dda.voxel(), Coord::new(-8, 0, 0));
        assert!(dda.step());
        assert_eq!(dda.voxel(), Coord::new(-16, 0, 0));
        assert_eq!(dda.time(), 7.5);
        assert!(dda.step());
        assert!(!dda.step()); // entered -32 at 23.5 > 20
    }

    #[test]
    fn box_and_sphere() {
        let ray = Ray::new(DVec3::new(-5.0, 0.5, 0.5), DVec3::X);
        assert_eq!(ray.intersect_box(DVec3::ZERO, DVec3::ONE), Some((5.0, 6.0)));
        let up = Ray::new(DVec3::new(-5.0, 2.0, 0.5), DVec3::X);
        assert_eq!(up.intersect_box(DVec3::ZERO, DVec3::ONE), None);
        let (t0, t1) = ray
            .intersect_sphere(DVec3::new(0.0, 0.5, 0.5), 2.0)
            .unwrap();
        assert!((t0 - 3.0).abs() < 1e-12 && (t1 - 7.0).abs() < 1e-12);
        let nan = Ray::new(DVec3::new(f64::NAN, 0.0, 0.0), DVec3::X);
        assert!(!nan.is_well_formed());
        assert!(!Ray::new(DVec3::ZERO, DVec3::ZERO).is_well_formed());
    }

    #[test]
    fn world_index_round_trip() {
        let xf = Transform::from_scale_translation(DVec3::splat(0.5), DVec3::new(1.0, 2.0, 3.0))
            .unwrap();
        let w = Ray::new(DVec3::new(4.0, 5.0, 6.0), DVec3::new(0.0, 0.6, 0.8));
        let i = w.world_to_index(&xf);
        assert!((i.dir().length() - 1.0).abs() < 1e-12);
        assert!((i.t0() - 2e-9).abs() < 1e-20);
        let p = xf.index_to_world(i.at(3.0));
        assert!((p - w.at(1.5)).length() < 1e-12);
        let back = i.index_to_world(&xf);
        assert!((back.dir() - w.dir()).length() < 1e-12);
    }
}

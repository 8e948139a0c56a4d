//! Interpolation of grid values at fractional positions (OpenVDB's `tools::PointSampler`,
//! `BoxSampler`, `QuadraticSampler` and `GridSampler` of `tools/Interpolation.h`), with
//! their conventions exactly:
//!
//! - point: the voxel nearest the point, coordinates rounded half away from zero;
//! - box: trilinear over the 8 voxels from `floor(p)` to `floor(p) + 1`, interpolated
//!   along z, then y, then x, each step `a + T((b - a) * w)` with `w` in double;
//! - quadratic: a parabola through the 3 voxels `floor(p) - 1 ..= floor(p) + 1` per axis,
//!   evaluated at the fraction `p - floor(p)`, along z, then y, then x.
//!
//! Index-space points are voxel coordinates (voxel centres at integers); world-space
//! points go through the grid's transform first. Reads go through a cached accessor, and
//! straight to the leaf buffer when every voxel needed lies in one leaf.

use std::marker::PhantomData;

use glam::{DVec3, Vec3};
use rayon::prelude::*;

use crate::math::{Coord, Transform};
use crate::tree::{Grid, Leaf, Node, ReadAccessor, Upper, Value};

/// Value types the samplers interpolate: f32, f64 and vec3 (per component).
pub trait Interpolate: Value {
    /// `a + T((b - a) * w)`, the product in double (OpenVDB's trilinear step).
    fn lerp(a: Self, b: Self, w: f64) -> Self;
    /// The parabola through `v` at -1, 0 and 1, evaluated at `w` (OpenVDB's quadratic
    /// step: coefficients rounded to the value type, evaluated in double).
    fn parabola(v: [Self; 3], w: f64) -> Self;
}

impl Interpolate for f32 {
    #[inline(always)]
    fn lerp(a: f32, b: f32, w: f64) -> f32 {
        a + ((b - a) as f64 * w) as f32
    }
    #[inline(always)]
    fn parabola(v: [f32; 3], w: f64) -> f32 {
        let a = (0.5 * (v[0] + v[2]) as f64 - v[1] as f64) as f32;
        let b = (0.5 * (v[2] - v[0]) as f64) as f32;
        (w * (w * a as f64 + b as f64) + v[1] as f64) as f32
    }
}

impl Interpolate for f64 {
    #[inline(always)]
    fn lerp(a: f64, b: f64, w: f64) -> f64 {
        a + (b - a) * w
    }
    #[inline(always)]
    fn parabola(v: [f64; 3], w: f64) -> f64 {
        let a = 0.5 * (v[0] + v[2]) - v[1];
        let b = 0.5 * (v[2] - v[0]);
        w * (w * a + b) + v[1]
    }
}

impl Interpolate for Vec3 {
    #[inline(always)]
    fn lerp(a: Vec3, b: Vec3, w: f64) -> Vec3 {
        Vec3::new(
            f32::lerp(a.x, b.x, w),
            f32::lerp(a.y, b.y, w),
            f32::lerp(a.z, b.z, w),
        )
    }
    #[inline(always)]
    fn parabola(v: [Vec3; 3], w: f64) -> Vec3 {
        Vec3::new(
            f32::parabola([v[0].x, v[1].x, v[2].x], w),
            f32::parabola([v[0].y, v[1].y, v[2].y], w),
            f32::parabola([v[0].z, v[1].z, v[2].z], w),
        )
    }
}

/// An interpolation scheme over index space.
pub trait Sampler {
    /// The value at the fractional index-space point `p`.
    fn sample<C: Node>(acc: &mut ReadAccessor<'_, C>, p: DVec3) -> C::Value
    where
        C::Value: Interpolate;
}

/// OpenVDB's `PointSampler`: the value of the nearest voxel.
pub struct PointSampler;
/// OpenVDB's `BoxSampler`: trilinear interpolation of the 8 surrounding voxels.
pub struct BoxSampler;
/// OpenVDB's `QuadraticSampler`: triquadratic interpolation of 27 voxels.
pub struct QuadraticSampler;

/// `floor(p)` as a coordinate (saturating at the i32 limits) and the fraction `p - floor`.
#[inline(always)]
fn floor_frac(p: DVec3) -> (Coord, DVec3) {
    let f = p.floor();
    (Coord::new(f.x as i32, f.y as i32, f.z as i32), p - f)
}

/// The `N^3` values from `lo` (x slowest), straight from the leaf buffer when they all lie
/// in one leaf.
#[inline(always)]
fn block<C: Node, const N: usize>(
    acc: &mut ReadAccessor<'_, C>,
    lo: Coord,
) -> [[[C::Value; N]; N]; N] {
    let dim = <C::Leaf as Node>::DIM as i32;
    let fits = |v: i32| (v & (dim - 1)) + N as i32 <= dim;
    if fits(lo.x) && fits(lo.y) && fits(lo.z) {
        if let Some(leaf) = acc.probe_leaf(lo) {
            let base = <C::Leaf as Leaf>::coord_to_offset(lo);
            let (sx, sy) = ((dim * dim) as usize, dim as usize);
            return std::array::from_fn(|i| {
                std::array::from_fn(|j| {
                    std::array::from_fn(|k| leaf.value_at(base + i * sx + j * sy + k))
                })
            });
        }
    }
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            std::array::from_fn(|k| acc.get_value(lo.offset(i as i32, j as i32, k as i32)))
        })
    })
}

impl Sampler for PointSampler {
    #[inline]
    fn sample<C: Node>(acc: &mut ReadAccessor<'_, C>, p: DVec3) -> C::Value
    where
        C::Value: Interpolate,
    {
        let r = p.round();
        acc.get_value(Coord::new(r.x as i32, r.y as i32, r.z as i32))
    }
}

impl Sampler for BoxSampler {
    #[inline]
    fn sample<C: Node>(acc: &mut ReadAccessor<'_, C>, p: DVec3) -> C::Value
    where
        C::Value: Interpolate,
    {
        let (lo, w) = floor_frac(p);
        let d = block::<C, 2>(acc, lo);
        let lerp = <C::Value as Interpolate>::lerp;
        let plane = |x: usize| {
            lerp(
                lerp(d[x][0][0], d[x][0][1], w.z),
                lerp(d[x][1][0], d[x][1][1], w.z),
                w.y,
            )
        };
        lerp(plane(0), plane(1), w.x)
    }
}

impl Sampler for QuadraticSampler {
    #[inline]
    fn sample<C: Node>(acc: &mut ReadAccessor<'_, C>, p: DVec3) -> C::Value
    where
        C::Value: Interpolate,
    {
        let (i, w) = floor_frac(p);
        let d = block::<C, 3>(acc, i.offset(-1, -1, -1));
        let parabola = <C::Value as Interpolate>::parabola;
        let vx: [C::Value; 3] = std::array::from_fn(|x| {
            let vy: [C::Value; 3] = std::array::from_fn(|y| parabola(d[x][y], w.z));
            parabola(vy, w.y)
        });
        parabola(vx, w.x)
    }
}

/// A sampler bound to a grid (OpenVDB's `GridSampler`): index- and world-space lookups
/// through one cached accessor. One per thread.
pub struct GridSampler<'a, T: Interpolate, S: Sampler> {
    acc: ReadAccessor<'a, Upper<T>>,
    transform: Transform,
    _scheme: PhantomData<S>,
}

impl<'a, T: Interpolate, S: Sampler> GridSampler<'a, T, S> {
    /// A sampler of `grid`.
    pub fn new(grid: &'a Grid<T>) -> Self {
        GridSampler {
            acc: grid.tree.read_accessor(),
            transform: grid.transform,
            _scheme: PhantomData,
        }
    }

    /// The value at a fractional index-space point.
    #[inline]
    pub fn is_sample(&mut self, p: DVec3) -> T {
        S::sample(&mut self.acc, p)
    }

    /// The value at a world-space point.
    #[inline]
    pub fn ws_sample(&mut self, p: DVec3) -> T {
        S::sample(&mut self.acc, self.transform.world_to_index(p))
    }
}

/// Which sampler a batched call uses.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum SamplerKind {
    /// [`PointSampler`].
    Point,
    /// [`BoxSampler`].
    Box,
    /// [`QuadraticSampler`].
    Quadratic,
}

/// Which space the points of a batched call are in.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Space {
    /// Fractional voxel coordinates.
    Index,
    /// World coordinates, mapped through the grid's transform.
    World,
}

/// Points per parallel task of [`sample_batch`].
const CHUNK: usize = 1024;

fn batch<T: Interpolate, S: Sampler, P: Copy + Sync, O: Send>(
    grid: &Grid<T>,
    space: Space,
    points: &[P],
    out: &mut [O],
    point: &(impl Fn(P) -> DVec3 + Sync),
    value: &(impl Fn(T) -> O + Sync),
) {
    points
        .par_chunks(CHUNK)
        .zip(out.par_chunks_mut(CHUNK))
        .for_each(|(points, out)| {
            let mut s = GridSampler::<T, S>::new(grid);
            for (&p, o) in points.iter().zip(out) {
                let p = point(p);
                *o = value(match space {
                    Space::Index => s.is_sample(p),
                    Space::World => s.ws_sample(p),
                });
            }
        });
}

/// Samples `grid` at every point of `points` into `out` (same length), in parallel; each
/// value is what one [`GridSampler`] call gives, whatever the thread count.
///
/// # Panics
/// If `points` and `out` differ in length.
pub fn sample_batch<T: Interpolate>(
    grid: &Grid<T>,
    kind: SamplerKind,
    space: Space,
    points: &[DVec3],
    out: &mut [T],
) {
    sample_batch_with(grid, kind, space, points, out, |p| p, |v| v);
}

/// [`sample_batch`] over points and outputs of any representation: `point` reads a
/// position, `value` stores a sampled value (the C API's vectors and values, converted
/// without a copy of the arrays).
///
/// # Panics
/// If `points` and `out` differ in length.
pub fn sample_batch_with<T: Interpolate, P: Copy + Sync, O: Send>(
    grid: &Grid<T>,
    kind: SamplerKind,
    space: Space,
    points: &[P],
    out: &mut [O],
    point: impl Fn(P) -> DVec3 + Sync,
    value: impl Fn(T) -> O + Sync,
) {
    assert_eq!(points.len(), out.len(), "one output per point");
    match kind {
        SamplerKind::Point => {
            batch::<T, PointSampler, _, _>(grid, space, points, out, &point, &value)
        }
        SamplerKind::Box => batch::<T, BoxSampler, _, _>(grid, space, points, out, &point, &value),
        SamplerKind::Quadratic => {
            batch::<T, QuadraticSampler, _, _>(grid, space, points, out, &point, &value)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::ValueWrite;

    fn linear_grid() -> Grid<f64> {
        let mut g = Grid::<f64>::new(0.0);
        for x in -10..10 {
            for y in -10..10 {
                for z in -10..10 {
                    g.tree.set_value(
                        Coord::new(x, y, z),
                        1.5 * x as f64 - 2.0 * y as f64 + 0.25 * z as f64,
                    );
                }
            }
        }
        g
    }

    #[test]
    fn box_and_quadratic_reproduce_linear_fields() {
        let g = linear_grid();
        let f = |p: DVec3| 1.5 * p.x - 2.0 * p.y + 0.25 * p.z;
        let mut b = GridSampler::<f64, BoxSampler>::new(&g);
        let mut q = GridSampler::<f64, QuadraticSampler>::new(&g);
        for p in [
            DVec3::new(0.3, -0.7, 2.2),
            DVec3::new(-5.5, 6.9, -0.01),
            DVec3::new(7.0, 7.5, -8.25),
        ] {
            assert!((b.is_sample(p) - f(p)).abs() < 1e-12, "{p}");
            assert!((q.is_sample(p) - f(p)).abs() < 1e-12, "{p}");
        }
    }

    #[test]
    fn point_rounds_half_away_from_zero() {
        let g = linear_grid();
        let mut s = GridSampler::<f64, PointSampler>::new(&g);
        assert_eq!(s.is_sample(DVec3::new(0.5, 0.0, 0.0)), 1.5);
        assert_eq!(s.is_sample(DVec3::new(-0.5, 0.0, 0.0)), -1.5);
        assert_eq!(s.is_sample(DVec3::new(0.49, -0.5, 0.0)), 2.0);
    }
}

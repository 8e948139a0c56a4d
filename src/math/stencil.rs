//! Finite-difference stencils over a tree (paper section 3.4): a cached read accessor
//! plus the neighbour values of one voxel, read straight from the leaf buffer whenever
//! the whole stencil lies inside the centre's leaf.

use std::ops::{Add, Div, Mul, Neg, Sub};

use crate::math::Coord;
use crate::math::operators::{self, Map, Neighbours};
use crate::tree::{Leaf, Node, ReadAccessor, Tree, Value};

/// Scalar value types finite differences run on (f32, f64).
pub trait Real:
    Value
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// OpenVDB's `math::Tolerance` of the type (1e-8 for float, 1e-15 for double).
    const TOLERANCE: f64;
    /// Conversion from f64 (rounding for f32).
    fn from_f64(v: f64) -> Self;
    /// Conversion to f64 (exact).
    fn to_f64(self) -> f64;
}

impl Real for f32 {
    const TOLERANCE: f64 = 1e-8;
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        v as f32
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self as f64
    }
}

impl Real for f64 {
    const TOLERANCE: f64 = 1e-15;
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self
    }
}

/// A stencil shape: the offsets of its points, centre first, and its radius.
pub trait Shape {
    /// Number of points.
    const N: usize;
    /// Largest |offset| along any axis.
    const RADIUS: i32;
    /// The offsets, `[0]` the centre.
    fn offsets() -> &'static [[i32; 3]];
    /// The position of offset `(dx, dy, dz)` in [`Shape::offsets`]; panics if the shape
    /// has no such point.
    fn index(dx: i32, dy: i32, dz: i32) -> usize;
}

/// Position of a point on one axis of a centre-first axis stencil of radius `r`
/// (centre, then per axis -r..-1, 1..r).
#[inline(always)]
fn axis_index(dx: i32, dy: i32, dz: i32, r: i32) -> usize {
    let (axis, d) = match (dx, dy, dz) {
        (0, 0, 0) => return 0,
        (d, 0, 0) => (0, d),
        (0, d, 0) => (1, d),
        (0, 0, d) => (2, d),
        _ => panic!("({dx}, {dy}, {dz}) is not on an axis"),
    };
    assert!(d.abs() <= r, "offset {d} beyond the stencil radius {r}");
    let within = if d < 0 { d + r } else { d + r - 1 };
    1 + axis * 2 * r as usize + within as usize
}

/// The 7-point stencil: centre, then -x, +x, -y, +y, -z, +z.
pub struct SevenPoint;

impl Shape for SevenPoint {
    const N: usize = 7;
    const RADIUS: i32 = 1;
    fn offsets() -> &'static [[i32; 3]] {
        &[
            [0, 0, 0],
            [-1, 0, 0],
            [1, 0, 0],
            [0, -1, 0],
            [0, 1, 0],
            [0, 0, -1],
            [0, 0, 1],
        ]
    }
    #[inline(always)]
    fn index(dx: i32, dy: i32, dz: i32) -> usize {
        axis_index(dx, dy, dz, 1)
    }
}

/// The 27-point box stencil (every offset in `[-1, 1]^3`): centre, then the other 26 in
/// x-major order (x slowest, z fastest), as the neighbours of a voxel in a leaf buffer.
pub struct Box27;

const BOX27: [[i32; 3]; 27] = {
    let mut o = [[0; 3]; 27];
    let mut k: i32 = 0;
    let mut n = 1;
    while k < 27 {
        let d = [k / 9 - 1, (k / 3) % 3 - 1, k % 3 - 1];
        if k != 13 {
            o[n] = d;
            n += 1;
        }
        k += 1;
    }
    o
};

impl Shape for Box27 {
    const N: usize = 27;
    const RADIUS: i32 = 1;
    fn offsets() -> &'static [[i32; 3]] {
        &BOX27
    }
    #[inline(always)]
    fn index(dx: i32, dy: i32, dz: i32) -> usize {
        assert!(
            dx.abs() <= 1 && dy.abs() <= 1 && dz.abs() <= 1,
            "({dx}, {dy}, {dz}) is outside the 27-point box"
        );
        let k = ((dx + 1) * 9 + (dy + 1) * 3 + dz + 1) as usize;
        match k {
            13 => 0,
            k if k < 13 => k + 1,
            k => k,
        }
    }
}

/// The 19-point WENO5 stencil (OpenVDB's `WenoStencil` order): centre, then for x, y and
/// z in turn the offsets -3, -2, -1, +1, +2, +3.
pub struct Weno19;

impl Shape for Weno19 {
    const N: usize = 19;
    const RADIUS: i32 = 3;
    fn offsets() -> &'static [[i32; 3]] {
        &[
            [0, 0, 0],
            [-3, 0, 0],
            [-2, 0, 0],
            [-1, 0, 0],
            [1, 0, 0],
            [2, 0, 0],
            [3, 0, 0],
            [0, -3, 0],
            [0, -2, 0],
            [0, -1, 0],
            [0, 1, 0],
            [0, 2, 0],
            [0, 3, 0],
            [0, 0, -3],
            [0, 0, -2],
            [0, 0, -1],
            [0, 0, 1],
            [0, 0, 2],
            [0, 0, 3],
        ]
    }
    #[inline(always)]
    fn index(dx: i32, dy: i32, dz: i32) -> usize {
        axis_index(dx, dy, dz, 3)
    }
}

/// A stencil of shape `S` moving over a tree with children `C`.
pub struct Stencil<'a, C: Node, S: Shape> {
    acc: ReadAccessor<'a, C>,
    values: Vec<C::Value>,
    leaf_offsets: Vec<isize>,
    inv_dx: f64,
    _shape: std::marker::PhantomData<S>,
}

impl<'a, C: Node, S: Shape> Stencil<'a, C, S> {
    /// A stencil on `tree` whose voxels have side `voxel_size` (world units).
    pub fn new(tree: &'a Tree<C>, voxel_size: f64) -> Self {
        let l = <C::Leaf as Node>::LOG2;
        let leaf_offsets = S::offsets()
            .iter()
            .map(|&[x, y, z]| ((x as isize) << (2 * l)) + ((y as isize) << l) + z as isize)
            .collect();
        Stencil {
            acc: tree.read_accessor(),
            values: vec![tree.background(); S::N],
            leaf_offsets,
            inv_dx: 1.0 / voxel_size,
            _shape: std::marker::PhantomData,
        }
    }

    /// Loads the stencil's values around `xyz`.
    #[inline]
    pub fn move_to(&mut self, xyz: Coord) {
        let dim = <C::Leaf as Node>::DIM as i32;
        let interior = |v: i32| {
            let local = v & (dim - 1);
            local >= S::RADIUS && local < dim - S::RADIUS
        };
        if interior(xyz.x) && interior(xyz.y) && interior(xyz.z) {
            if let Some(leaf) = self.acc.probe_leaf(xyz) {
                let centre = <C::Leaf as Leaf>::coord_to_offset(xyz) as isize;
                for (v, &d) in self.values.iter_mut().zip(&self.leaf_offsets) {
                    *v = leaf.value_at((centre + d) as usize);
                }
                return;
            }
        }
        for (v, &[dx, dy, dz]) in self.values.iter_mut().zip(S::offsets()) {
            *v = self.acc.get_value(xyz.offset(dx, dy, dz));
        }
    }

    /// The loaded values, in the shape's order.
    #[inline]
    pub fn values(&self) -> &[C::Value] {
        &self.values
    }

    /// The accessor the stencil reads through.
    pub fn accessor(&mut self) -> &mut ReadAccessor<'a, C> {
        &mut self.acc
    }
}

impl<C: Node, S: Shape> Neighbours<C::Value> for Stencil<'_, C, S> {
    #[inline(always)]
    fn at(&self, dx: i32, dy: i32, dz: i32) -> C::Value {
        self.values[S::index(dx, dy, dz)]
    }
}

impl<C: Node<Value = T>, T: Real> Stencil<'_, C, Box27> {
    /// The gradient by second-order central differences.
    #[inline]
    pub fn gradient(&self) -> [T; 3] {
        operators::gradient(self, &self.map())
    }

    /// The Laplacian by second-order central differences.
    #[inline]
    pub fn laplacian(&self) -> T {
        operators::laplacian(self, &self.map())
    }

    /// The mean curvature `(k1 + k2) / 2` of the level sets through the centre (0 where
    /// the gradient vanishes), as OpenVDB's `meanCurvature`.
    #[inline]
    pub fn mean_curvature(&self) -> T {
        operators::mean_curvature(self, &self.map())
    }
}

impl<C: Node, S: Shape> Stencil<'_, C, S> {
    fn map(&self) -> Map {
        Map::Uniform {
            inv_dx: self.inv_dx,
        }
    }
}

impl<C: Node<Value = T>, T: Real> Stencil<'_, C, SevenPoint> {
    /// The Laplacian by second-order central differences.
    #[inline]
    pub fn laplacian(&self) -> T {
        let v = &self.values;
        let sum = v[1] + v[2] + v[3] + v[4] + v[5] + v[6];
        T::from_f64(self.inv_dx * self.inv_dx) * (sum - T::from_f64(6.0) * v[0])
    }

    /// The gradient by second-order central differences.
    #[inline]
    pub fn gradient(&self) -> [T; 3] {
        let v = &self.values;
        let h = T::from_f64(0.5 * self.inv_dx);
        [h * (v[2] - v[1]), h * (v[4] - v[3]), h * (v[6] - v[5])]
    }
}

/// Fifth-order WENO interpolation of a derivative from five one-sided differences
/// (Jiang and Peng; the weights OpenVDB uses), `scale2` the square of the voxel size.
#[inline]
pub fn weno5(v1: f64, v2: f64, v3: f64, v4: f64, v5: f64, scale2: f64) -> f64 {
    let c = 13.0 / 12.0;
    let eps = 1.0e-6 * scale2;
    let sq = |x: f64| x * x;
    let a1 = 0.1 / sq(c * sq(v1 - 2.0 * v2 + v3) + 0.25 * sq(v1 - 4.0 * v2 + 3.0 * v3) + eps);
    let a2 = 0.6 / sq(c * sq(v2 - 2.0 * v3 + v4) + 0.25 * sq(v2 - v4) + eps);
    let a3 = 0.3 / sq(c * sq(v3 - 2.0 * v4 + v5) + 0.25 * sq(3.0 * v3 - 4.0 * v4 + v5) + eps);
    (a1 * (2.0 * v1 - 7.0 * v2 + 11.0 * v3)
        + a2 * (5.0 * v3 - v2 + 2.0 * v4)
        + a3 * (2.0 * v3 + 5.0 * v4 - v5))
        / (6.0 * (a1 + a2 + a3))
}

/// Godunov's upwind |grad|^2 from one-sided derivatives (`m` backward, `p` forward).
#[inline]
pub fn godunov_norm_sqrd(outside: bool, m: [f64; 3], p: [f64; 3]) -> f64 {
    let sq = |x: f64| x * x;
    (0..3)
        .map(|a| {
            if outside {
                sq(m[a].max(0.0)).max(sq(p[a].min(0.0)))
            } else {
                sq(m[a].min(0.0)).max(sq(p[a].max(0.0)))
            }
        })
        .sum()
}

impl<C: Node<Value = T>, T: Real> Stencil<'_, C, Weno19> {
    /// The WENO5 upwind gradient: per axis the one-sided derivative Godunov's scheme
    /// selects, upwinding away from `iso`; its squared length is [`Self::norm_sq_grad`].
    #[inline]
    pub fn gradient_weno5(&self, iso: T) -> [T; 3] {
        operators::gradient_weno5(self, &self.map(), iso)
    }

    /// |grad phi|^2 by WENO5 upwind differences and Godunov's scheme, upwinding away from
    /// the iso-surface `iso` (OpenVDB's `WenoStencil::normSqGrad`).
    #[inline]
    pub fn norm_sq_grad(&self, iso: T) -> T {
        let v: [f64; 19] = std::array::from_fn(|i| self.values[i].to_f64());
        let dx2 = 1.0 / (self.inv_dx * self.inv_dx);
        let axis = |b: usize| {
            let (a1, a2, a3, a5, a6, a7) = (v[b], v[b + 1], v[b + 2], v[b + 3], v[b + 4], v[b + 5]);
            let c = v[0];
            let minus = weno5(a2 - a1, a3 - a2, c - a3, a5 - c, a6 - a5, dx2);
            let plus = weno5(a7 - a6, a6 - a5, a5 - c, c - a3, a3 - a2, dx2);
            (minus, plus)
        };
        let (xm, xp) = axis(1);
        let (ym, yp) = axis(7);
        let (zm, zp) = axis(13);
        let outside = self.values[0] > iso;
        T::from_f64(
            self.inv_dx * self.inv_dx * godunov_norm_sqrd(outside, [xm, ym, zm], [xp, yp, zp]),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::{Tree543, ValueWrite};

    fn quadratic() -> Tree543<f64> {
        let mut t = Tree543::<f64>::new(0.0);
        for x in -12..12 {
            for y in -12..12 {
                for z in -12..12 {
                    let (fx, fy, fz) = (x as f64, y as f64, z as f64);
                    t.set_value(Coord::new(x, y, z), fx * fx + 2.0 * fy * fy - fz * fz + fx);
                }
            }
        }
        t
    }

    #[test]
    fn laplacian_and_gradient_of_a_quadratic() {
        let t = quadratic();
        let mut s = Stencil::<_, SevenPoint>::new(&t, 1.0);
        // Interior of a leaf (fast path) and on a leaf border (accessor path).
        for c in [
            Coord::new(3, 4, 5),
            Coord::new(0, -1, 7),
            Coord::new(-8, 7, 0),
        ] {
            s.move_to(c);
            assert!((s.laplacian() - (2.0 + 4.0 - 2.0)).abs() < 1e-12, "{c}");
            let g = s.gradient();
            let (x, y, z) = (c.x as f64, c.y as f64, c.z as f64);
            assert!((g[0] - (2.0 * x + 1.0)).abs() < 1e-12 && (g[1] - 4.0 * y).abs() < 1e-12);
            assert!((g[2] + 2.0 * z).abs() < 1e-12);
        }
        let mut s = Stencil::<_, SevenPoint>::new(&t, 0.5);
        s.move_to(Coord::new(3, 3, 3));
        assert!((s.laplacian() - 16.0).abs() < 1e-12);
    }

    #[test]
    fn box_stencil_curvature_of_a_sphere() {
        assert_eq!(Box27::offsets().len(), 27);
        for (i, &[x, y, z]) in Box27::offsets().iter().enumerate() {
            assert_eq!(Box27::index(x, y, z), i);
        }
        for (i, &[x, y, z]) in Weno19::offsets().iter().enumerate() {
            assert_eq!(Weno19::index(x, y, z), i);
        }
        let mut t = Tree543::<f64>::new(0.0);
        for x in -20..20 {
            for y in -20..20 {
                for z in -20..20 {
                    let r = ((x * x + y * y + z * z) as f64).sqrt();
                    t.set_value(Coord::new(x, y, z), r - 10.0);
                }
            }
        }
        let mut s = Stencil::<_, Box27>::new(&t, 0.5);
        for c in [
            Coord::new(10, 1, 2),
            Coord::new(-8, 0, -7),
            Coord::new(3, 4, 5),
        ] {
            s.move_to(c);
            let r = 0.5 * ((c.x * c.x + c.y * c.y + c.z * c.z) as f64).sqrt();
            assert!((s.mean_curvature() - 1.0 / r).abs() < 0.02 / r, "{c}");
            assert!((s.laplacian() - 4.0 / r).abs() < 0.1 / r, "{c}");
            let g = s.gradient();
            assert!(((g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt() - 2.0).abs() < 0.05);
        }
    }

    #[test]
    fn weno_norm_of_a_linear_field_is_exact() {
        let mut t = Tree543::<f32>::new(0.0);
        for x in -10..10 {
            for y in -10..10 {
                for z in -10..10 {
                    t.set_value(Coord::new(x, y, z), 0.6 * x as f32 + 0.8 * z as f32);
                }
            }
        }
        let mut s = Stencil::<_, Weno19>::new(&t, 1.0);
        for c in [
            Coord::new(3, 4, 4),
            Coord::new(1, 0, -2),
            Coord::new(-3, 2, 0),
        ] {
            s.move_to(c);
            let g = s.gradient_weno5(0.0);
            assert!((g[0] - 0.6).abs() < 1e-5 && g[1] == 0.0 && (g[2] - 0.8).abs() < 1e-5);
            assert!(
                (s.norm_sq_grad(0.0) - 1.0).abs() < 1e-5,
                "{c}: {}",
                s.norm_sq_grad(0.0)
            );
        }
    }
}

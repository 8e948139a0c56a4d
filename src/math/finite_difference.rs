//! Biased (one-sided) finite differences for Hamilton-Jacobi level-set numerics: the
//! forward and backward index-space derivatives of OpenVDB's `BiasedGradientScheme`s and
//! Godunov's upwind norm of the gradient (`math/FiniteDifference.h`).
//!
//! The arithmetic follows OpenVDB's expression by expression, including where it mixes
//! the value type with double (the third-order and WENO5 formulas), so that for
//! generically compiled OpenVDB the results agree bit for bit.

use super::operators::Neighbours;
use super::stencil::Real;

/// OpenVDB's `BiasedGradientScheme`: the one-sided differences a level-set scheme
/// upwinds between.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum BiasedScheme {
    /// First order (`FIRST_BIAS`).
    First,
    /// Second order (`SECOND_BIAS`).
    Second,
    /// Third order (`THIRD_BIAS`).
    Third,
    /// Fifth-order WENO on the values (`WENO5_BIAS`).
    Weno5,
    /// Fifth-order Hamilton-Jacobi WENO on the first differences (`HJWENO5_BIAS`).
    HjWeno5,
}

impl BiasedScheme {
    /// The farthest neighbour the scheme reads along an axis.
    pub fn radius(self) -> i32 {
        match self {
            BiasedScheme::First => 1,
            BiasedScheme::Second => 2,
            BiasedScheme::Third | BiasedScheme::Weno5 | BiasedScheme::HjWeno5 => 3,
        }
    }
}

/// OpenVDB's `math::WENO5(v1, .. v5, scale2)` in the value type's mixed precision: the
/// smoothness indicators and weights in double, with the sub-expressions OpenVDB writes
/// in the value type taken in it, the result rounded twice as OpenVDB rounds it.
#[inline]
pub fn weno5<T: Real>(v1: T, v2: T, v3: T, v4: T, v5: T, scale2: f32) -> T {
    let f = |x: f64| T::from_f64(x);
    let d = |x: T| x.to_f64();
    let c = 13.0 / 12.0;
    let eps = 1.0e-6 * scale2 as f64;
    let (two, four) = (f(2.0), f(4.0));
    let sq_t = |x: T| x * x;
    let sq = |x: f64| x * x;
    let a1 = 0.1
        / sq(c * d(sq_t(v1 - two * v2 + v3)) + 0.25 * sq(d(v1 - four * v2) + 3.0 * d(v3)) + eps);
    let a2 = 0.6 / sq(c * d(sq_t(v2 - two * v3 + v4)) + 0.25 * d(sq_t(v2 - v4)) + eps);
    let a3 = 0.3
        / sq(c * d(sq_t(v3 - two * v4 + v5)) + 0.25 * sq(3.0 * d(v3) - d(four * v4) + d(v5)) + eps);
    let num = a1 * (2.0 * d(v1) - 7.0 * d(v2) + 11.0 * d(v3))
        + a2 * (5.0 * d(v3) - d(v2) + 2.0 * d(v4))
        + a3 * (2.0 * d(v3) + 5.0 * d(v4) - d(v5));
    f(d(f(num)) / (6.0 * (a1 + a2 + a3)))
}

/// The six values along one axis at offsets `+3 .. -3` (no centre repeat): index `k`
/// holds offset `3 - k` for `k < 3`, the centre at 3, then `-1, -2, -3`.
#[inline(always)]
fn axis_values<T, N: Neighbours<T>>(n: &N, axis: usize, r: i32) -> [T; 7] {
    std::array::from_fn(|k| {
        let o = 3 - k as i32;
        let o = o.clamp(-r, r);
        let mut at = [0; 3];
        at[axis] = o;
        n.at(at[0], at[1], at[2])
    })
}

/// The forward difference along one axis from `v` (offsets `+3 .. -3`, see
/// [`axis_values`]), OpenVDB's `D1<FD_*>::difference`.
#[inline(always)]
fn forward<T: Real>(scheme: BiasedScheme, v: &[T; 7]) -> T {
    let f = |x: f64| T::from_f64(x);
    let d = |x: T| x.to_f64();
    let [p3, p2, p1, c, m1, m2, _] = *v;
    match scheme {
        BiasedScheme::First => p1 - c,
        BiasedScheme::Second => f(2.0) * p1 - (f(0.5) * p2 + f(1.5) * c),
        BiasedScheme::Third => f(d(p3) / 3.0 - 1.5 * d(p2) + 3.0 * d(p1) - 11.0 * d(c) / 6.0),
        BiasedScheme::Weno5 => weno5(p3, p2, p1, c, m1, 0.01) - weno5(p2, p1, c, m1, m2, 0.01),
        BiasedScheme::HjWeno5 => weno5(p3 - p2, p2 - p1, p1 - c, c - m1, m1 - m2, 0.01),
    }
}

/// The backward difference: OpenVDB's `D1<BD_*>`, the negated forward difference of the
/// mirrored values.
#[inline(always)]
fn backward<T: Real>(scheme: BiasedScheme, v: &[T; 7]) -> T {
    let [p3, p2, p1, c, m1, m2, m3] = *v;
    -forward(scheme, &[m3, m2, m1, c, p1, p2, p3])
}

/// The backward (`down`) and forward (`up`) index-space differences of each axis at the
/// centre of `n` (OpenVDB's `ISGradient<BD_*>` and `ISGradient<FD_*>`).
#[inline]
pub fn biased_differences<T: Real, N: Neighbours<T>>(
    n: &N,
    scheme: BiasedScheme,
) -> ([T; 3], [T; 3]) {
    let r = scheme.radius();
    let mut down = [T::default(); 3];
    let mut up = [T::default(); 3];
    for axis in 0..3 {
        let v = axis_values(n, axis, r);
        down[axis] = backward(scheme, &v);
        up[axis] = forward(scheme, &v);
    }
    (down, up)
}

/// The upwind index-space gradient for a velocity: per axis the forward difference where
/// the velocity component is negative (`negative[axis]`), the backward one elsewhere
/// (OpenVDB's `ISGradientBiased`, what level-set advection transports along).
#[inline]
pub fn biased_gradient<T: Real, N: Neighbours<T>>(
    n: &N,
    scheme: BiasedScheme,
    negative: [bool; 3],
) -> [T; 3] {
    let r = scheme.radius();
    std::array::from_fn(|axis| {
        let v = axis_values(n, axis, r);
        if negative[axis] {
            forward(scheme, &v)
        } else {
            backward(scheme, &v)
        }
    })
}

/// Godunov's upwind `|grad phi|^2` from the backward and forward differences, in the
/// value type (OpenVDB's `GodunovsNormSqrd`); `outside` is `phi > 0` at the centre.
#[inline]
pub fn godunov_norm_sqrd<T: Real>(outside: bool, down: [T; 3], up: [T; 3]) -> T {
    let zero = T::default();
    let max = |a: T, b: T| if a < b { b } else { a };
    let min = |a: T, b: T| if b < a { b } else { a };
    let sq = |x: T| x * x;
    let axis = |a: usize| {
        if outside {
            max(sq(max(down[a], zero)), sq(min(up[a], zero)))
        } else {
            max(sq(min(down[a], zero)), sq(max(up[a], zero)))
        }
    };
    axis(0) + axis(1) + axis(2)
}

/// `|grad phi|^2` in index space at the centre of `n` by `scheme` and Godunov's upwind
/// choice (OpenVDB's `ISGradientNormSqrd<scheme>`).
#[inline]
pub fn norm_sqrd_grad<T: Real, N: Neighbours<T>>(n: &N, scheme: BiasedScheme) -> T {
    let (down, up) = biased_differences(n, scheme);
    godunov_norm_sqrd(n.at(0, 0, 0) > T::default(), down, up)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A field given by a closure of the offset.
    struct Field<F>(F);
    impl<F: Fn(i32, i32, i32) -> f64> Neighbours<f64> for Field<F> {
        fn at(&self, dx: i32, dy: i32, dz: i32) -> f64 {
            (self.0)(dx, dy, dz)
        }
    }

    #[test]
    fn every_scheme_is_exact_on_a_linear_field() {
        let f = Field(|x: i32, y: i32, z: i32| 0.6 * x as f64 - 0.8 * y as f64 + 0.0 * z as f64);
        for s in [
            BiasedScheme::First,
            BiasedScheme::Second,
            BiasedScheme::Third,
            BiasedScheme::Weno5,
            BiasedScheme::HjWeno5,
        ] {
            let (down, up) = biased_differences(&f, s);
            for (a, g) in [0.6, -0.8, 0.0].into_iter().enumerate() {
                assert!(
                    (down[a] - g).abs() < 1e-6 && (up[a] - g).abs() < 1e-6,
                    "{s:?}"
                );
            }
            assert!((norm_sqrd_grad(&f, s) - 1.0).abs() < 1e-6, "{s:?}");
        }
    }

    #[test]
    fn higher_orders_are_exact_on_polynomials_of_their_degree() {
        // x^2 at 0: forward/backward derivatives 0 for second order and up.
        let q = Field(|x: i32, _, _| (x * x) as f64);
        for s in [BiasedScheme::Second, BiasedScheme::Third] {
            let (down, up) = biased_differences(&q, s);
            assert!(down[0].abs() < 1e-12 && up[0].abs() < 1e-12, "{s:?}");
        }
        let (down, up) = biased_differences(&q, BiasedScheme::First);
        assert_eq!((down[0], up[0]), (-1.0, 1.0));
        // x^3 at 0: third order is exact.
        let c = Field(|x: i32, _, _| (x * x * x) as f64);
        let (down, up) = biased_differences(&c, BiasedScheme::Third);
        assert!(down[0].abs() < 1e-12 && up[0].abs() < 1e-12);
    }

    #[test]
    fn the_biased_gradient_takes_the_upwind_side() {
        // |x| at 0: backward slope -1, forward slope +1.
        let f = Field(|x: i32, _, _| (x.abs()) as f64);
        let (down, up) = biased_differences(&f, BiasedScheme::First);
        let g = biased_gradient(&f, BiasedScheme::First, [true, false, false]);
        assert_eq!(g[0], up[0]);
        let g = biased_gradient(&f, BiasedScheme::First, [false, false, false]);
        assert_eq!(g[0], down[0]);
    }

    #[test]
    fn godunov_upwinds_away_from_the_surface() {
        // Outside (phi > 0) a minimum at the centre has no upwind slope; inside it does.
        let down = [-1.0f64, 0.0, 0.0];
        let up = [1.0f64, 0.0, 0.0];
        assert_eq!(godunov_norm_sqrd(true, down, up), 0.0);
        assert_eq!(godunov_norm_sqrd(false, down, up), 1.0);
    }
}

//! Finite-difference operators on the neighbours of one voxel, in world space through the
//! grid's linear map (OpenVDB's `math::Gradient`, `Laplacian`, `MeanCurvature`,
//! `Divergence` and `Curl` with second-order central differences).
//!
//! Each operator reads its neighbours through [`Neighbours`] (a stencil's loaded values
//! or a padded leaf block) and follows OpenVDB's arithmetic per map kind: for a uniform
//! scale map the index-space differences are taken in the value type and scaled once by
//! `1 / (2 dx)` or `1 / dx^2` rounded to the value type; per-axis scale maps and general
//! affine maps go through the inverse Jacobian in double precision.

use glam::{DMat3, DVec3, Vec3};

use super::Transform;
use super::stencil::{Real, weno5};

/// The values around one voxel, by offset from it.
pub trait Neighbours<T> {
    /// The value at offset `(dx, dy, dz)` from the centre.
    fn at(&self, dx: i32, dy: i32, dz: i32) -> T;
}

/// How index-space derivatives become world-space ones: OpenVDB's map kinds, by what the
/// transform's 3x3 part is.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum Map {
    /// One voxel size on every axis, no rotation (`UniformScale(Translate)Map`).
    Uniform {
        /// `1 / voxel size`.
        inv_dx: f64,
    },
    /// A voxel size per axis, no rotation (`Scale(Translate)Map`).
    Scale {
        /// `1 / voxel size` per axis.
        inv: DVec3,
    },
    /// Any other invertible linear part (`AffineMap`).
    Affine {
        /// The inverse Jacobian's transpose: world gradient = `ijt * index gradient`.
        ijt: DMat3,
    },
}

impl Map {
    /// The map kind of `transform`.
    pub fn of(transform: &Transform) -> Map {
        let m = transform.affine().matrix3;
        let diagonal = m.x_axis.y == 0.0
            && m.x_axis.z == 0.0
            && m.y_axis.x == 0.0
            && m.y_axis.z == 0.0
            && m.z_axis.x == 0.0
            && m.z_axis.y == 0.0;
        let d = DVec3::new(m.x_axis.x, m.y_axis.y, m.z_axis.z);
        if diagonal && d.x == d.y && d.y == d.z {
            Map::Uniform { inv_dx: 1.0 / d.x }
        } else if diagonal {
            Map::Scale { inv: 1.0 / d }
        } else {
            Map::Affine {
                ijt: m.inverse().transpose(),
            }
        }
    }

    /// The inverse Jacobian's transpose.
    fn ijt(&self) -> DMat3 {
        match *self {
            Map::Uniform { inv_dx } => DMat3::from_diagonal(DVec3::splat(inv_dx)),
            Map::Scale { inv } => DMat3::from_diagonal(inv),
            Map::Affine { ijt } => ijt,
        }
    }

    /// The world-space Hessian of an index-space one (`ijt * h * ijt^T`, OpenVDB's
    /// `applyIJC` of a linear map).
    fn hessian(&self, h: DMat3) -> DMat3 {
        match *self {
            Map::Scale { inv } => {
                let s = [inv.x, inv.y, inv.z];
                DMat3::from_cols_array_2d(&std::array::from_fn(|j| {
                    let c = h.col(j);
                    [c.x * s[0] * s[j], c.y * s[1] * s[j], c.z * s[2] * s[j]]
                }))
            }
            _ => {
                let ijt = self.ijt();
                ijt * h * ijt.transpose()
            }
        }
    }
}

/// `p - m` along each axis (OpenVDB's `CD_2NDT` without the halving).
#[inline(always)]
fn central<T: Real, N: Neighbours<T>>(n: &N) -> [T; 3] {
    [
        n.at(1, 0, 0) - n.at(-1, 0, 0),
        n.at(0, 1, 0) - n.at(0, -1, 0),
        n.at(0, 0, 1) - n.at(0, 0, -1),
    ]
}

/// Index-space second derivatives `(xx, yy, zz, xy, yz, xz)` (OpenVDB's `D2<CD_SECOND>`).
#[inline(always)]
fn second<T: Real, N: Neighbours<T>>(n: &N) -> [T; 6] {
    let c = n.at(0, 0, 0);
    let two = T::from_f64(2.0);
    let quarter = T::from_f64(0.25);
    let cross = |pp: T, pm: T, mp: T, mm: T| quarter * (pp + mm - pm - mp);
    [
        n.at(1, 0, 0) + n.at(-1, 0, 0) - two * c,
        n.at(0, 1, 0) + n.at(0, -1, 0) - two * c,
        n.at(0, 0, 1) + n.at(0, 0, -1) - two * c,
        cross(
            n.at(1, 1, 0),
            n.at(1, -1, 0),
            n.at(-1, 1, 0),
            n.at(-1, -1, 0),
        ),
        cross(
            n.at(0, 1, 1),
            n.at(0, 1, -1),
            n.at(0, -1, 1),
            n.at(0, -1, -1),
        ),
        cross(
            n.at(1, 0, 1),
            n.at(1, 0, -1),
            n.at(-1, 0, 1),
            n.at(-1, 0, -1),
        ),
    ]
}

fn to_dvec3<T: Real>(v: [T; 3]) -> DVec3 {
    DVec3::new(v[0].to_f64(), v[1].to_f64(), v[2].to_f64())
}

/// The world-space gradient by second-order central differences.
#[inline]
pub fn gradient<T: Real, N: Neighbours<T>>(n: &N, map: &Map) -> [T; 3] {
    let d = central(n);
    match *map {
        Map::Uniform { inv_dx } => {
            let h = T::from_f64(0.5 * inv_dx);
            [d[0] * h, d[1] * h, d[2] * h]
        }
        Map::Scale { inv } => {
            let h = 0.5 * inv;
            [
                T::from_f64(d[0].to_f64() * h.x),
                T::from_f64(d[1].to_f64() * h.y),
                T::from_f64(d[2].to_f64() * h.z),
            ]
        }
        Map::Affine { ijt } => {
            let half = T::from_f64(0.5);
            let g = ijt * to_dvec3([d[0] * half, d[1] * half, d[2] * half]);
            [T::from_f64(g.x), T::from_f64(g.y), T::from_f64(g.z)]
        }
    }
}

/// The world-space Laplacian by second-order central differences (7 points; 19 for
/// affine maps).
#[inline]
pub fn laplacian<T: Real, N: Neighbours<T>>(n: &N, map: &Map) -> T {
    let c = n.at(0, 0, 0);
    match *map {
        Map::Uniform { inv_dx } => {
            let sum = n.at(1, 0, 0)
                + n.at(-1, 0, 0)
                + n.at(0, 1, 0)
                + n.at(0, -1, 0)
                + n.at(0, 0, 1)
                + n.at(0, 0, -1)
                - T::from_f64(6.0) * c;
            sum * T::from_f64(inv_dx * inv_dx)
        }
        Map::Scale { inv } => {
            let two = T::from_f64(2.0);
            let dxx = n.at(1, 0, 0) + n.at(-1, 0, 0) - two * c;
            let dyy = n.at(0, 1, 0) + n.at(0, -1, 0) - two * c;
            let dzz = n.at(0, 0, 1) + n.at(0, 0, -1) - two * c;
            let s = inv * inv;
            T::from_f64(dxx.to_f64() * s.x + dyy.to_f64() * s.y + dzz.to_f64() * s.z)
        }
        Map::Affine { .. } => {
            let h = map.hessian(index_hessian(second(n)));
            T::from_f64(h.x_axis.x + h.y_axis.y + h.z_axis.z)
        }
    }
}

fn index_hessian<T: Real>(d: [T; 6]) -> DMat3 {
    let [xx, yy, zz, xy, yz, xz] = d.map(|v| v.to_f64());
    DMat3::from_cols_array(&[xx, xy, xz, xy, yy, yz, xz, yz, zz])
}

/// The world-space mean curvature `(k1 + k2) / 2` of the level sets (OpenVDB's
/// `MeanCurvature<Map, CD_SECOND, CD_2ND>`): 0 where the gradient vanishes.
#[inline]
pub fn mean_curvature<T: Real, N: Neighbours<T>>(n: &N, map: &Map) -> T {
    let half = T::from_f64(0.5);
    let d = central(n);
    let [dx, dy, dz] = [d[0] * half, d[1] * half, d[2] * half];
    if let Map::Uniform { inv_dx } = *map {
        let (dx2, dy2, dz2) = (dx * dx, dy * dy, dz * dz);
        let norm = dx2 + dy2 + dz2;
        if norm <= T::from_f64(T::TOLERANCE) {
            return T::from_f64(0.0);
        }
        let [dxx, dyy, dzz, dxy, dyz, dxz] = second(n);
        let two = T::from_f64(2.0);
        let alpha = dx2 * (dyy + dzz) + dy2 * (dxx + dzz) + dz2 * (dxx + dyy)
            - two * (dx * (dy * dxy + dz * dxz) + dy * dz * dyz);
        let beta = T::from_f64(norm.to_f64().sqrt());
        return alpha * T::from_f64(0.5 * inv_dx) / (beta * beta * beta);
    }
    let g = map.ijt() * to_dvec3([dx, dy, dz]);
    let (dx2, dy2, dz2) = (g.x * g.x, g.y * g.y, g.z * g.z);
    let norm = dx2 + dy2 + dz2;
    if norm <= f64::TOLERANCE {
        return T::from_f64(0.0);
    }
    let h = map.hessian(index_hessian(second(n)));
    let (hxx, hyy, hzz) = (h.x_axis.x, h.y_axis.y, h.z_axis.z);
    let (hxy, hyz, hxz) = (h.y_axis.x, h.z_axis.y, h.z_axis.x);
    let alpha = dx2 * (hyy + hzz) + dy2 * (hxx + hzz) + dz2 * (hxx + hyy)
        - 2.0 * (g.x * (g.y * hxy + g.z * hxz) + g.y * g.z * hyz);
    let beta = norm.sqrt();
    T::from_f64(alpha / (2.0 * beta * beta * beta))
}

/// The length of a vector as OpenVDB's `Vec3<T>::length`: the squared length summed in
/// the value type, its square root taken in double and rounded back.
#[inline(always)]
pub fn length<T: Real>(v: [T; 3]) -> T {
    T::from_f64((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).to_f64().sqrt())
}

/// The mean curvature `(k1 + k2) / 2` and the Gaussian curvature `k1 k2` of the level sets
/// through the centre, in world units (`inv_dx` = 1 / voxel size), as OpenVDB's
/// `math::CurvatureStencil::curvatures` computes them (the stencil of
/// `tools::LevelSetMeasure`); both 0 where the index-space |grad|^2 is at most 1e-15.
///
/// Not [`mean_curvature`]'s arithmetic (OpenVDB's `math::MeanCurvature`, which
/// `tools::meanCurvature` uses): here only the differences of the values are taken in the
/// value type, in the stencil's own order (`(p - 2c) + m`; `((pp - pm) + mm) - mp`), and
/// everything after them in double, the tolerance always double's; the results round to
/// the value type.
#[inline]
pub fn curvatures<T: Real, N: Neighbours<T>>(n: &N, inv_dx: f64) -> (T, T) {
    let zero = T::from_f64(0.0);
    let Some(d) = StencilDerivatives::of(n) else {
        return (zero, zero);
    };
    let StencilDerivatives {
        dx,
        dy,
        dz,
        dxx,
        dyy,
        dzz,
        dxy,
        dxz,
        dyz,
        ..
    } = d;
    let (dx2, dy2, dz2) = (dx * dx, dy * dy, dz * dz);
    let alpha_m = d.alpha_mean();
    let alpha_g = dx2 * (dyy * dzz - dyz * dyz)
        + dy2 * (dxx * dzz - dxz * dxz)
        + dz2 * (dxx * dyy - dxy * dxy)
        + 2.0
            * (dy * dz * (dxy * dxz - dyz * dxx)
                + dx * dz * (dxy * dyz - dxz * dyy)
                + dx * dy * (dxz * dyz - dxy * dzz));
    let norm = d.norm2.sqrt();
    let (inv_2dx, inv_dx2) = stencil_scales::<T>(0.5 * inv_dx);
    let norm_sq = norm * norm;
    (
        T::from_f64(alpha_m * inv_2dx / (norm_sq * norm)),
        T::from_f64(alpha_g * inv_dx2 / (norm_sq * norm_sq)),
    )
}

/// The mean curvature times the central-difference `|grad phi|`, in world units
/// (`dx` the voxel size), as OpenVDB's `math::CurvatureStencil::meanCurvatureNormGrad`
/// computes it (the speed of mean-curvature flow, `tools::LevelSetFilter`): the
/// arithmetic of [`curvatures`], `alpha / (2 |g|^2) / dx^2`; 0 where the index-space
/// |grad|^2 is at most 1e-15.
#[inline]
pub fn mean_curvature_norm_grad<T: Real, N: Neighbours<T>>(n: &N, dx: f64) -> T {
    let Some(d) = StencilDerivatives::of(n) else {
        return T::from_f64(0.0);
    };
    let (_, inv_dx2) = stencil_scales::<T>(0.5 / dx);
    let norm = d.norm2.sqrt();
    T::from_f64(d.alpha_mean() * inv_dx2 / (2.0 * (norm * norm)))
}

/// The 7-point Laplacian in world units (`dx` the voxel size) as OpenVDB's
/// `math::GradStencil::laplacian` computes it, all in the value type: the neighbours
/// summed in the stencil's order (-x, +x, -y, +y, -z, +z) minus six times the centre,
/// times `1 / dx^2` held in the value type. (Not [`laplacian`]'s order, OpenVDB's
/// `math::Laplacian`.)
#[inline]
pub fn stencil_laplacian<T: Real, N: Neighbours<T>>(n: &N, dx: f64) -> T {
    let (_, inv_dx2) = stencil_scales::<T>(0.5 / dx);
    let sum = n.at(-1, 0, 0)
        + n.at(1, 0, 0)
        + n.at(0, -1, 0)
        + n.at(0, 1, 0)
        + n.at(0, 0, -1)
        + n.at(0, 0, 1)
        - T::from_f64(6.0) * n.at(0, 0, 0);
    T::from_f64(inv_dx2) * sum
}

/// The scales of OpenVDB's stencils from `1 / (2 dx)`, held in the value type:
/// `1 / (2 dx)` and `1 / dx^2` (as `4 (1 / (2 dx))^2`), returned in double.
#[inline(always)]
fn stencil_scales<T: Real>(inv_2dx: f64) -> (f64, f64) {
    let inv_2dx = T::from_f64(inv_2dx).to_f64();
    (inv_2dx, T::from_f64(4.0 * inv_2dx * inv_2dx).to_f64())
}

/// The index-space differences of OpenVDB's 19-point `CurvatureStencil`: the values'
/// differences taken in the value type, in the stencil's own order (`(p - 2c) + m`;
/// `((pp - pm) + mm) - mp`), everything after them in double.
struct StencilDerivatives {
    dx: f64,
    dy: f64,
    dz: f64,
    dxx: f64,
    dyy: f64,
    dzz: f64,
    dxy: f64,
    dxz: f64,
    dyz: f64,
    norm2: f64,
}

impl StencilDerivatives {
    /// The differences at the centre of `n`, or `None` where |grad|^2 is at most 1e-15.
    #[inline(always)]
    fn of<T: Real, N: Neighbours<T>>(n: &N) -> Option<Self> {
        let d = central(n);
        let [dx, dy, dz] = d.map(|v| 0.5 * v.to_f64());
        let norm2 = dx * dx + dy * dy + dz * dz;
        if norm2 <= f64::TOLERANCE {
            return None;
        }
        let c = n.at(0, 0, 0);
        let two = T::from_f64(2.0);
        let pure = |p: T, m: T| (p - two * c + m).to_f64();
        let cross = |pp: T, pm: T, mm: T, mp: T| 0.25 * (pp - pm + mm - mp).to_f64();
        Some(StencilDerivatives {
            dx,
            dy,
            dz,
            dxx: pure(n.at(1, 0, 0), n.at(-1, 0, 0)),
            dyy: pure(n.at(0, 1, 0), n.at(0, -1, 0)),
            dzz: pure(n.at(0, 0, 1), n.at(0, 0, -1)),
            dxy: cross(
                n.at(1, 1, 0),
                n.at(1, -1, 0),
                n.at(-1, -1, 0),
                n.at(-1, 1, 0),
            ),
            dxz: cross(
                n.at(1, 0, 1),
                n.at(1, 0, -1),
                n.at(-1, 0, -1),
                n.at(-1, 0, 1),
            ),
            dyz: cross(
                n.at(0, 1, 1),
                n.at(0, 1, -1),
                n.at(0, -1, -1),
                n.at(0, -1, 1),
            ),
            norm2,
        })
    }

    /// The numerator of the mean curvature (index space, `1 / dx^4`).
    #[inline(always)]
    fn alpha_mean(&self) -> f64 {
        let (dx2, dy2, dz2) = (self.dx * self.dx, self.dy * self.dy, self.dz * self.dz);
        dx2 * (self.dyy + self.dzz) + dy2 * (self.dxx + self.dzz) + dz2 * (self.dxx + self.dyy)
            - 2.0
                * (self.dx * (self.dy * self.dxy + self.dz * self.dxz)
                    + self.dy * self.dz * self.dyz)
    }
}

/// The world-space divergence of a vector field by second-order central differences.
#[inline]
pub fn divergence<N: Neighbours<Vec3>>(n: &N, map: &Map) -> f32 {
    let dx = n.at(1, 0, 0).x - n.at(-1, 0, 0).x;
    let dy = n.at(0, 1, 0).y - n.at(0, -1, 0).y;
    let dz = n.at(0, 0, 1).z - n.at(0, 0, -1).z;
    match *map {
        Map::Uniform { inv_dx } => (dx + dy + dz) * (0.5 * inv_dx) as f32,
        Map::Scale { inv } => {
            let h = 0.5 * inv;
            (dx as f64 * h.x + dy as f64 * h.y + dz as f64 * h.z) as f32
        }
        Map::Affine { ijt } => {
            let j = jacobian_rows(n, &ijt);
            j[0].x + j[1].y + j[2].z
        }
    }
}

/// Row `i`: the world gradient of component `i` (OpenVDB's general `Curl` and
/// `Divergence`, each row rounded to float).
fn jacobian_rows<N: Neighbours<Vec3>>(n: &N, ijt: &DMat3) -> [Vec3; 3] {
    let (xp, xm) = (n.at(1, 0, 0), n.at(-1, 0, 0));
    let (yp, ym) = (n.at(0, 1, 0), n.at(0, -1, 0));
    let (zp, zm) = (n.at(0, 0, 1), n.at(0, 0, -1));
    std::array::from_fn(|i| {
        let d = DVec3::new(
            ((xp[i] - xm[i]) * 0.5) as f64,
            ((yp[i] - ym[i]) * 0.5) as f64,
            ((zp[i] - zm[i]) * 0.5) as f64,
        );
        (*ijt * d).as_vec3()
    })
}

/// The world-space curl of a vector field by second-order central differences.
#[inline]
pub fn curl<N: Neighbours<Vec3>>(n: &N, map: &Map) -> Vec3 {
    if let Map::Uniform { inv_dx } = *map {
        let (xp, xm) = (n.at(1, 0, 0), n.at(-1, 0, 0));
        let (yp, ym) = (n.at(0, 1, 0), n.at(0, -1, 0));
        let (zp, zm) = (n.at(0, 0, 1), n.at(0, 0, -1));
        let c = Vec3::new(
            (yp.z - ym.z) - (zp.y - zm.y),
            (zp.x - zm.x) - (xp.z - xm.z),
            (xp.y - xm.y) - (yp.x - ym.x),
        );
        return c * (0.5 * inv_dx) as f32;
    }
    let j = jacobian_rows(n, &map.ijt());
    Vec3::new(j[2].y - j[1].z, j[0].z - j[2].x, j[1].x - j[0].y)
}

/// The one-sided WENO5 derivatives `(minus, plus)` of each axis in index space, from the
/// 19-point neighbourhood (OpenVDB's `WenoStencil`); `dx2` is the square of the voxel size
/// that scales WENO's epsilon.
#[inline]
pub fn weno5_one_sided<T: Real, N: Neighbours<T>>(n: &N, dx2: f64) -> ([f64; 3], [f64; 3]) {
    let c = n.at(0, 0, 0).to_f64();
    let mut minus = [0.0; 3];
    let mut plus = [0.0; 3];
    for axis in 0..3 {
        let v = |k: i32| {
            let mut d = [0; 3];
            d[axis] = k;
            n.at(d[0], d[1], d[2]).to_f64()
        };
        let (a1, a2, a3, a5, a6, a7) = (v(-3), v(-2), v(-1), v(1), v(2), v(3));
        minus[axis] = weno5(a2 - a1, a3 - a2, c - a3, a5 - c, a6 - a5, dx2);
        plus[axis] = weno5(a7 - a6, a6 - a5, a5 - c, c - a3, a3 - a2, dx2);
    }
    (minus, plus)
}

/// Godunov's upwind choice per axis between the backward (`m`) and forward (`p`)
/// derivatives: the one whose square [`godunov_norm_sqrd`] keeps, 0 if neither counts.
#[inline]
pub fn godunov_upwind(outside: bool, m: [f64; 3], p: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|a| {
        let (bm, bp) = if outside {
            (m[a].max(0.0), p[a].min(0.0))
        } else {
            (m[a].min(0.0), p[a].max(0.0))
        };
        if bm * bm >= bp * bp { bm } else { bp }
    })
}

/// The WENO5 upwind gradient of a level set in world space: per axis the one-sided
/// derivative Godunov's scheme selects, upwinding away from `iso`, so that its squared
/// length is the upwind `|grad phi|^2` (OpenVDB's `WenoStencil::normSqGrad`).
#[inline]
pub fn gradient_weno5<T: Real, N: Neighbours<T>>(n: &N, map: &Map, iso: T) -> [T; 3] {
    let outside = n.at(0, 0, 0) > iso;
    let g = match *map {
        Map::Uniform { inv_dx } => {
            let (m, p) = weno5_one_sided(n, 1.0 / (inv_dx * inv_dx));
            DVec3::from(godunov_upwind(outside, m, p)) * inv_dx
        }
        Map::Scale { inv } => {
            let dx = 1.0 / inv;
            let (m, p) = weno5_one_sided(n, dx.x * dx.x);
            DVec3::from(godunov_upwind(outside, m, p)) * inv
        }
        Map::Affine { ijt } => {
            let (m, p) = weno5_one_sided(n, 1.0);
            ijt * DVec3::from(godunov_upwind(outside, m, p))
        }
    };
    [T::from_f64(g.x), T::from_f64(g.y), T::from_f64(g.z)]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An analytic field sampled at integer offsets around `c`.
    struct Field<F>(F, [i32; 3]);

    impl<T, F: Fn(f64, f64, f64) -> T> Neighbours<T> for Field<F> {
        fn at(&self, dx: i32, dy: i32, dz: i32) -> T {
            let c = self.1;
            (self.0)((c[0] + dx) as f64, (c[1] + dy) as f64, (c[2] + dz) as f64)
        }
    }

    #[test]
    fn second_order_operators_are_exact_on_quadratics() {
        let f = Field(
            |x: f64, y: f64, z: f64| x * x + 2.0 * y * y - z * z + x * y + 3.0 * z,
            [2, -3, 5],
        );
        for map in [
            Map::Uniform { inv_dx: 1.0 },
            Map::Scale { inv: DVec3::ONE },
            Map::Affine {
                ijt: DMat3::IDENTITY,
            },
        ] {
            let g = gradient(&f, &map);
            assert_eq!(
                g,
                [2.0 * 2.0 - 3.0, 4.0 * -3.0 + 2.0, -2.0 * 5.0 + 3.0],
                "{map:?}"
            );
            let lap = laplacian(&f, &map);
            assert!((lap - 4.0).abs() < 1e-12, "{map:?}: {lap}");
        }
    }

    #[test]
    fn mean_curvature_of_a_sphere_agrees_across_map_kinds() {
        let f = Field(
            |x: f64, y: f64, z: f64| (x * x + y * y + z * z).sqrt() - 20.0,
            [12, -9, 13],
        );
        let u = mean_curvature(&f, &Map::Uniform { inv_dx: 1.0 });
        let s = mean_curvature(&f, &Map::Scale { inv: DVec3::ONE });
        let a = mean_curvature(
            &f,
            &Map::Affine {
                ijt: DMat3::IDENTITY,
            },
        );
        let r = (12.0f64 * 12.0 + 81.0 + 169.0).sqrt();
        // (k1 + k2) / 2 of a sphere of radius r is 1 / r.
        assert!((u - 1.0 / r).abs() < 1e-3 / r, "{u} vs {}", 1.0 / r);
        assert!((u - s).abs() < 1e-12 && (u - a).abs() < 1e-12);
    }

    #[test]
    fn curvatures_of_a_sphere_and_a_flat_field() {
        let f = Field(
            |x: f64, y: f64, z: f64| (x * x + y * y + z * z).sqrt() - 20.0,
            [12, -9, 13],
        );
        let r = (12.0f64 * 12.0 + 81.0 + 169.0).sqrt();
        let (mean, gauss) = curvatures(&f, 1.0);
        assert!((mean - 1.0 / r).abs() < 1e-3 / r, "{mean} vs {}", 1.0 / r);
        assert!((gauss - 1.0 / (r * r)).abs() < 2e-3 / (r * r), "{gauss}");
        // The same field over voxels of 1/2: the index-space radius is twice the world's.
        let (m2, g2) = curvatures(&f, 2.0);
        assert!((m2 - 2.0 * mean).abs() < 1e-12 && (g2 - 4.0 * gauss).abs() < 1e-12);
        // |grad|^2 <= 1e-15 in index space: no curvature.
        let flat = Field(|_: f64, _: f64, _: f64| 3.0f32, [0, 0, 0]);
        assert_eq!(curvatures(&flat, 1.0), (0.0, 0.0));
        assert_eq!(length([3.0f32, 4.0, 12.0]), 13.0);
    }

    #[test]
    fn divergence_and_curl_of_linear_fields() {
        let f = Field(
            |x: f64, y: f64, z: f64| {
                Vec3::new(
                    (2.0 * x + y) as f32,
                    (3.0 * y - z) as f32,
                    (x + 5.0 * z) as f32,
                )
            },
            [1, 2, 3],
        );
        for map in [
            Map::Uniform { inv_dx: 2.0 },
            Map::Scale {
                inv: DVec3::splat(2.0),
            },
            Map::Affine {
                ijt: DMat3::from_diagonal(DVec3::splat(2.0)),
            },
        ] {
            assert_eq!(divergence(&f, &map), 2.0 * (2.0 + 3.0 + 5.0), "{map:?}");
            // curl = (dFz/dy - dFy/dz, dFx/dz - dFz/dx, dFy/dx - dFx/dy) = (1, -1, -1).
            assert_eq!(curl(&f, &map), Vec3::new(2.0, -2.0, -2.0), "{map:?}");
        }
    }

    #[test]
    fn weno_gradient_is_exact_on_linear_fields_and_upwinds() {
        let f = Field(
            |x: f64, y: f64, z: f64| 0.6 * x - 0.8 * z + 0.0 * y,
            [0, 0, 0],
        );
        let g = gradient_weno5(&f, &Map::Uniform { inv_dx: 1.0 }, 0.0f64);
        assert!((g[0] - 0.6).abs() < 1e-9 && g[1] == 0.0 && (g[2] + 0.8).abs() < 1e-9);
        // A valley |x| + 1: backward slope -1, forward +1. Outside the iso-surface
        // neither side flows outward (0); inside, the steeper inward side wins.
        let k = Field(|x: f64, _: f64, _: f64| x.abs() + 1.0, [0, 0, 0]);
        let (m, p) = weno5_one_sided(&k, 1.0);
        assert!((m[0] + 1.0).abs() < 1e-9 && (p[0] - 1.0).abs() < 1e-9);
        assert_eq!(godunov_upwind(true, m, p)[0], 0.0);
        assert_eq!(godunov_upwind(false, m, p)[0], m[0]);
        let inside = gradient_weno5(&k, &Map::Uniform { inv_dx: 0.5 }, 2.0f64);
        let (m4, _) = weno5_one_sided(&k, 4.0);
        assert!((inside[0] - 0.5 * m4[0]).abs() < 1e-12);
    }
}

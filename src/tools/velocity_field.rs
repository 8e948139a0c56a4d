//! Velocity fields for level-set advection (OpenVDB's `tools/VelocityFields.h`): a vec3
//! grid sampled in world space (OpenVDB's `DiscreteField`, trilinear, or staggered
//! trilinear for grids of class "staggered"), any function of world position and time,
//! and OpenVDB's `EnrightField`, the standard test of advection schemes.
//!
//! A field hands each thread a [`VelocitySampler`] (grid lookups go through a cached
//! accessor, which is not shared). Its vectors have the field's own component type,
//! [`VelocityField::Scalar`]: the advection does its dot products in it, as OpenVDB does
//! in the field's `VectorType`.

use glam::{DVec3, Vec3};

use crate::math::stencil::Real;
use crate::math::{Coord, Transform};
use crate::tree::{Grid, ReadAccessor, Upper};

use super::sampler::{BoxSampler, Sampler};

/// The component types of velocities: f32 and f64, with the trigonometry the Enright
/// field needs (the C library's `sinf`/`sin`, as OpenVDB's `math::Sin`).
pub trait VelocityScalar: Real + Send + Sync {
    /// Pi in the type.
    const PI: Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
}

impl VelocityScalar for f32 {
    const PI: f32 = std::f32::consts::PI;
    #[inline(always)]
    fn sin(self) -> f32 {
        f32::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> f32 {
        f32::cos(self)
    }
}

impl VelocityScalar for f64 {
    const PI: f64 = std::f64::consts::PI;
    #[inline(always)]
    fn sin(self) -> f64 {
        f64::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> f64 {
        f64::cos(self)
    }
}

/// One thread's view of a velocity field.
pub trait VelocitySampler<S> {
    /// The velocity at a world position and time.
    fn at_world(&mut self, xyz: DVec3, time: f64) -> [S; 3];
    /// The velocity at a voxel of the field's own index space (used only when the field's
    /// [`VelocityField::transform`] is the level set's, as OpenVDB's aligned case).
    fn at_coord(&mut self, ijk: Coord, time: f64) -> [S; 3];
}

/// A velocity field over world space and time.
pub trait VelocityField: Sync {
    /// The component type of the velocities.
    type Scalar: VelocityScalar;
    /// The per-thread sampler.
    type Sampler<'s>: VelocitySampler<Self::Scalar>
    where
        Self: 's;
    /// A sampler for one thread.
    fn sampler(&self) -> Self::Sampler<'_>;
    /// The index space of the field, if it has one: when it equals the level set's
    /// transform, the advection reads the field at voxel coordinates (no interpolation),
    /// as OpenVDB does when the transforms compare equal.
    fn transform(&self) -> Option<&Transform> {
        None
    }
}

/// `(p - translation) * (1 / scale)` for a diagonal map, as OpenVDB's scale and
/// translation maps invert, else the general inverse.
#[derive(Clone, Copy, Debug)]
pub(crate) enum WorldToIndex {
    /// A scale (per axis) and translation.
    Diagonal {
        inv_scale: DVec3,
        translation: DVec3,
    },
    /// Any other affine map.
    General(Transform),
}

impl WorldToIndex {
    pub(crate) fn new(t: &Transform) -> Self {
        let m = t.affine().matrix3;
        let diagonal = m.x_axis.y == 0.0
            && m.x_axis.z == 0.0
            && m.y_axis.x == 0.0
            && m.y_axis.z == 0.0
            && m.z_axis.x == 0.0
            && m.z_axis.y == 0.0;
        if diagonal {
            WorldToIndex::Diagonal {
                inv_scale: DVec3::ONE / DVec3::new(m.x_axis.x, m.y_axis.y, m.z_axis.z),
                translation: t.translation(),
            }
        } else {
            WorldToIndex::General(*t)
        }
    }

    #[inline(always)]
    pub(crate) fn apply(&self, p: DVec3) -> DVec3 {
        match self {
            WorldToIndex::Diagonal {
                inv_scale,
                translation,
            } => (p - *translation) * *inv_scale,
            WorldToIndex::General(t) => t.world_to_index(p),
        }
    }
}

/// A vec3 grid as a velocity field (OpenVDB's `DiscreteField<Vec3SGrid, BoxSampler>`, or
/// `StaggeredBoxSampler` when the grid's class is "staggered"): trilinear in world space,
/// constant in time.
pub struct GridField<'g> {
    grid: &'g Grid<Vec3>,
    staggered: bool,
    to_index: WorldToIndex,
}

impl<'g> GridField<'g> {
    /// The field of `grid`, staggered if its class is "staggered" (OpenVDB's
    /// `GRID_STAGGERED`: each component lives on the lower face of its axis).
    pub fn new(grid: &'g Grid<Vec3>) -> Self {
        let staggered = grid.metadata.get_str("class") == Some("staggered");
        GridField::with_staggering(grid, staggered)
    }

    /// The field of `grid`, staggered or not whatever its class.
    pub fn with_staggering(grid: &'g Grid<Vec3>, staggered: bool) -> Self {
        GridField {
            grid,
            staggered,
            to_index: WorldToIndex::new(&grid.transform),
        }
    }

    /// Whether the grid is sampled as staggered.
    pub fn is_staggered(&self) -> bool {
        self.staggered
    }
}

/// The per-thread sampler of a [`GridField`].
pub struct GridFieldSampler<'g> {
    acc: ReadAccessor<'g, Upper<Vec3>>,
    staggered: bool,
    to_index: WorldToIndex,
}

#[inline(always)]
fn components(v: Vec3) -> [f32; 3] {
    [v.x, v.y, v.z]
}

impl VelocitySampler<f32> for GridFieldSampler<'_> {
    #[inline]
    fn at_world(&mut self, xyz: DVec3, _time: f64) -> [f32; 3] {
        let p = self.to_index.apply(xyz);
        if self.staggered {
            // OpenVDB's StaggeredBoxSampler: each component from its own half-voxel shift.
            let x = BoxSampler::sample(&mut self.acc, p + DVec3::new(0.5, 0.0, 0.0));
            let y = BoxSampler::sample(&mut self.acc, p + DVec3::new(0.0, 0.5, 0.0));
            let z = BoxSampler::sample(&mut self.acc, p + DVec3::new(0.0, 0.0, 0.5));
            [x.x, y.y, z.z]
        } else {
            components(BoxSampler::sample(&mut self.acc, p))
        }
    }

    #[inline]
    fn at_coord(&mut self, ijk: Coord, _time: f64) -> [f32; 3] {
        components(self.acc.get_value(ijk))
    }
}

impl VelocityField for GridField<'_> {
    type Scalar = f32;
    type Sampler<'s>
        = GridFieldSampler<'s>
    where
        Self: 's;

    fn sampler(&self) -> GridFieldSampler<'_> {
        GridFieldSampler {
            acc: self.grid.tree.read_accessor(),
            staggered: self.staggered,
            to_index: self.to_index,
        }
    }

    fn transform(&self) -> Option<&Transform> {
        Some(&self.grid.transform)
    }
}

/// OpenVDB's `EnrightField`: the divergence-free deformation of the unit cube by Enright,
/// Fedkiw, Ferziger and Mitchell (2002), reversing its direction with period 6,
/// computed in `S` as OpenVDB computes it:
/// `cos(pi t / 3) (2 sin^2(pi x) sin(2 pi y) sin(2 pi z), -sin(2 pi x) sin^2(pi y) sin(2 pi z),
/// -sin(2 pi x) sin(2 pi y) sin^2(pi z))`.
#[derive(Clone, Copy, Debug, Default)]
pub struct EnrightField<S>(std::marker::PhantomData<S>);

impl<S: VelocityScalar> EnrightField<S> {
    /// The field.
    pub fn new() -> Self {
        EnrightField(std::marker::PhantomData)
    }

    /// The velocity at `xyz` and `time`.
    #[inline]
    pub fn at(xyz: DVec3, time: f64) -> [S; 3] {
        let f = S::from_f64;
        let pi = S::PI;
        let phase = pi / f(3.0);
        let (px, py, pz) = (pi * f(xyz.x), pi * f(xyz.y), pi * f(xyz.z));
        let tr = (f(time) * phase).cos();
        let two = f(2.0);
        let a = (two * py).sin();
        let b = -(two * px).sin();
        let c = (two * pz).sin();
        let sq = |v: S| v * v;
        [
            tr * (two * sq(px.sin()) * a * c),
            tr * (b * sq(py.sin()) * c),
            tr * (b * a * sq(pz.sin())),
        ]
    }
}

impl<S: VelocityScalar> VelocitySampler<S> for EnrightField<S> {
    #[inline]
    fn at_world(&mut self, xyz: DVec3, time: f64) -> [S; 3] {
        Self::at(xyz, time)
    }
    #[inline]
    fn at_coord(&mut self, ijk: Coord, time: f64) -> [S; 3] {
        Self::at(ijk.to_dvec3(), time)
    }
}

impl<S: VelocityScalar> VelocityField for EnrightField<S> {
    type Scalar = S;
    type Sampler<'s>
        = EnrightField<S>
    where
        Self: 's;
    fn sampler(&self) -> EnrightField<S> {
        *self
    }
}

/// A velocity field given by a function of world position and time, called from several
/// threads at once (hence `Sync`); a `&dyn Fn(DVec3, f64) -> DVec3 + Sync` works too.
pub struct FnField<F>(pub F);

/// The per-thread sampler of a [`FnField`].
pub struct FnFieldSampler<'f, F>(&'f F);

impl<F: Fn(DVec3, f64) -> DVec3 + Sync> VelocitySampler<f64> for FnFieldSampler<'_, F> {
    #[inline]
    fn at_world(&mut self, xyz: DVec3, time: f64) -> [f64; 3] {
        (self.0)(xyz, time).to_array()
    }
    #[inline]
    fn at_coord(&mut self, ijk: Coord, time: f64) -> [f64; 3] {
        (self.0)(ijk.to_dvec3(), time).to_array()
    }
}

impl<F: Fn(DVec3, f64) -> DVec3 + Sync> VelocityField for FnField<F> {
    type Scalar = f64;
    type Sampler<'s>
        = FnFieldSampler<'s, F>
    where
        Self: 's;
    fn sampler(&self) -> FnFieldSampler<'_, F> {
        FnFieldSampler(&self.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::ValueWrite;

    #[test]
    fn the_enright_field_is_divergence_free_and_reverses() {
        let p = DVec3::new(0.3, 0.6, 0.2);
        let h = 1e-5;
        let div: f64 = (0..3)
            .map(|a| {
                let mut e = DVec3::ZERO;
                e[a] = h;
                (EnrightField::<f64>::at(p + e, 0.0)[a] - EnrightField::<f64>::at(p - e, 0.0)[a])
                    / (2.0 * h)
            })
            .sum();
        assert!(div.abs() < 1e-6, "{div}");
        let (v0, v3) = (
            EnrightField::<f64>::at(p, 0.0),
            EnrightField::<f64>::at(p, 3.0),
        );
        for a in 0..3 {
            assert!((v0[a] + v3[a]).abs() < 1e-12);
        }
    }

    #[test]
    fn a_staggered_grid_reads_each_component_on_its_face() {
        // x component = index x, y = 10 y, z = 100 z: staggered sampling at a voxel centre
        // reads each half a voxel up its own axis.
        let mut g = Grid::<Vec3>::new(Vec3::ZERO);
        for x in -2..4 {
            for y in -2..4 {
                for z in -2..4 {
                    let v = Vec3::new(x as f32, 10.0 * y as f32, 100.0 * z as f32);
                    g.tree.set_value(Coord::new(x, y, z), v);
                }
            }
        }
        let plain = GridField::new(&g);
        let p = DVec3::new(1.0, 1.0, 1.0);
        assert_eq!(plain.sampler().at_world(p, 0.0), [1.0, 10.0, 100.0]);
        g.metadata.insert("class", "staggered".to_owned());
        let staggered = GridField::new(&g);
        assert!(staggered.is_staggered());
        assert_eq!(staggered.sampler().at_world(p, 0.0), [1.5, 15.0, 150.0]);
    }
}

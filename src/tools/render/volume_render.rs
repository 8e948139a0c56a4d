//! The fog-volume renderer (OpenVDB's `tools::VolumeRender` with its box sampler): single
//! scattering of one directional light through a density grid, with shadow rays.
//!
//! Along each primary ray it visits the active spans of the volume (the volume ray
//! intersector's `hits`) at index-space times that are multiples of the primary step,
//! samples the density `d` (trilinear, world position through the grid's transform) and,
//! where `d` reaches the cutoff, integrates a shadow ray towards the light the same way
//! at multiples of the shadow step. With `sigma = scattering + absorption` (per channel):
//!
//! - a primary sample's transmittance is `exp(-sigma d step)`;
//! - a shadow sample at time `t` attenuates by `exp(-sigma d shadow_step / (1 + t gain))`
//!   (the gain imitates multiple scattering), and the shadow ray stops once its
//!   transmittance's squared length falls below the cutoff;
//! - each primary sample adds `albedo * shadow * transmittance * (1 - exp(..))`, with
//!   `albedo = light_color * scattering / sigma`, and the ray stops once the squared
//!   length of its transmittance falls below the cutoff.
//!
//! The pixel is the accumulated luminance with alpha `1 - mean(transmittance)`; a ray
//! that misses the volume leaves `(0, 0, 0, 0)`. Like OpenVDB, a primary sample whose
//! shadow ray misses the volume adds nothing (it cannot happen for a sample inside it).

use glam::DVec3;
use rayon::prelude::*;

use super::camera::Camera;
use super::film::{Film, Rgba};
use crate::math::stencil::Real;
use crate::math::{Ray, TimeSpan};
use crate::tools::ray::{RayError, VolumeRayIntersector, VolumeRayQuery};
use crate::tools::sampler::{BoxSampler, GridSampler, Interpolate};
use crate::tree::Grid;

/// Why a volume could not be rendered.
#[derive(Debug)]
pub enum VolumeRenderError {
    /// The grid cannot be intersected (empty, non-uniform voxels, ...).
    Ray(RayError),
    /// The light direction is zero or not finite.
    BadLightDirection,
    /// A step is not a positive finite number.
    BadStep,
}

impl std::fmt::Display for VolumeRenderError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            VolumeRenderError::Ray(e) => write!(f, "{e}"),
            VolumeRenderError::BadLightDirection => {
                f.write_str("the light direction must be a non-zero finite vector")
            }
            VolumeRenderError::BadStep => {
                f.write_str("the integration steps must be positive finite numbers")
            }
        }
    }
}

impl std::error::Error for VolumeRenderError {}

impl From<RayError> for VolumeRenderError {
    fn from(e: RayError) -> Self {
        VolumeRenderError::Ray(e)
    }
}

/// The settings of a volume render; [`Default`] gives OpenVDB's `VolumeRender` defaults,
/// which are also vdb_render's.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct VolumeRender {
    /// Integration step along primary rays, in voxels (default 1).
    pub primary_step: f64,
    /// Integration step along shadow rays, in voxels (default 3).
    pub shadow_step: f64,
    /// Density and transmittance cutoff (default 0.005).
    pub cutoff: f64,
    /// In-scattering along shadow rays, imitating multiple scattering (default 0.2).
    pub light_gain: f64,
    /// Direction towards the light, normalized when rendering (default (0.3, 0.3, 0)).
    pub light_dir: DVec3,
    /// Colour of the light (default (0.7, 0.7, 0.7)).
    pub light_color: DVec3,
    /// Absorption coefficients per channel (default 0.1).
    pub absorption: DVec3,
    /// Scattering coefficients per channel (default 1.5).
    pub scattering: DVec3,
}

impl Default for VolumeRender {
    fn default() -> Self {
        VolumeRender {
            primary_step: 1.0,
            shadow_step: 3.0,
            cutoff: 0.005,
            light_gain: 0.2,
            light_dir: DVec3::new(0.3, 0.3, 0.0),
            light_color: DVec3::splat(0.7),
            absorption: DVec3::splat(0.1),
            scattering: DVec3::splat(1.5),
        }
    }
}

/// The constants of one render, derived from the settings.
struct Coefficients {
    extinction: DVec3,
    albedo: DVec3,
    gain: f64,
    p_step: f64,
    s_step: f64,
    cutoff: f64,
}

/// One thread's state: two intersector queries, a sampler and span buffers.
struct Tracer<'a, T: Interpolate> {
    primary: VolumeRayQuery<'a, T>,
    shadow: VolumeRayQuery<'a, T>,
    sampler: GridSampler<'a, T, BoxSampler>,
    p_spans: Vec<TimeSpan>,
    s_spans: Vec<TimeSpan>,
    light: Ray,
}

impl<T: Interpolate + Real> Tracer<'_, T> {
    /// The density at a world position.
    fn density(&mut self, p: DVec3) -> f64 {
        self.sampler.ws_sample(p).to_f64()
    }

    /// The transmittance from `pos` towards the light, or `None` if the shadow ray
    /// misses the volume.
    fn shadow(&mut self, pos: DVec3, k: &Coefficients) -> Option<DVec3> {
        self.light.set_eye(pos);
        if !self.shadow.set_world_ray(&self.light) {
            return None;
        }
        self.shadow.hits(&mut self.s_spans);
        let mut trans = DVec3::ONE;
        for s in 0..self.s_spans.len() {
            let TimeSpan { t0, t1 } = self.s_spans[s];
            let mut next = k.s_step * (t0 / k.s_step).ceil();
            while next <= t1 {
                let t = next;
                next += k.s_step;
                let d = self.density(self.shadow.world_pos(t));
                if d < k.cutoff {
                    continue;
                }
                trans *= (k.extinction * d * k.s_step / (1.0 + t * k.gain)).exp();
                if trans.length_squared() < k.cutoff {
                    return Some(trans);
                }
            }
        }
        Some(trans)
    }

    /// The colour of the primary ray `ray`.
    fn pixel(&mut self, ray: &Ray, k: &Coefficients) -> Rgba {
        if !self.primary.set_world_ray(ray) {
            return Rgba::new(0.0, 0.0, 0.0, 0.0);
        }
        let (mut trans, mut lumi) = (DVec3::ONE, DVec3::ZERO);
        self.primary.hits(&mut self.p_spans);
        'spans: for s in 0..self.p_spans.len() {
            let TimeSpan { t0, t1 } = self.p_spans[s];
            let mut next = k.p_step * (t0 / k.p_step).ceil();
            while next <= t1 {
                let pos = self.primary.world_pos(next);
                next += k.p_step;
                let density = self.density(pos);
                if density < k.cutoff {
                    continue;
                }
                let dt = (k.extinction * density * k.p_step).exp();
                let Some(shadow) = self.shadow(pos, k) else {
                    continue;
                };
                lumi += k.albedo * shadow * trans * (DVec3::ONE - dt);
                trans *= dt;
                if trans.length_squared() < k.cutoff {
                    break 'spans;
                }
            }
        }
        Rgba::new(
            lumi.x as f32,
            lumi.y as f32,
            lumi.z as f32,
            (1.0 - trans.element_sum() / 3.0) as f32,
        )
    }
}

impl VolumeRender {
    /// Renders the density grid `grid` into `film` through `camera`; `on_row` is called
    /// once per finished row (from any thread).
    ///
    /// # Panics
    /// If the film's size is not the camera's.
    pub fn render<T>(
        &self,
        grid: &Grid<T>,
        camera: &Camera,
        film: &mut Film,
        on_row: &(dyn Fn() + Sync),
    ) -> Result<(), VolumeRenderError>
    where
        T: Interpolate + Real,
    {
        let width = camera.width();
        assert_eq!(
            (film.width(), film.height()),
            (width, camera.height()),
            "film and camera sizes differ"
        );
        let positive = |s: f64| s > 0.0 && s.is_finite();
        if !positive(self.primary_step) || !positive(self.shadow_step) {
            return Err(VolumeRenderError::BadStep);
        }
        let len = self.light_dir.length();
        if len == 0.0 || !len.is_finite() {
            return Err(VolumeRenderError::BadLightDirection);
        }
        let light_dir = self.light_dir / len;
        let sigma = self.scattering + self.absorption;
        let k = Coefficients {
            extinction: -self.scattering - self.absorption,
            albedo: self.light_color * self.scattering / sigma,
            gain: self.light_gain,
            p_step: self.primary_step,
            s_step: self.shadow_step,
            cutoff: self.cutoff,
        };
        let intersector = VolumeRayIntersector::new(grid, 0)?;
        film.pixels_mut()
            .par_chunks_mut(width)
            .enumerate()
            .for_each_init(
                || Tracer {
                    primary: intersector.query(),
                    shadow: intersector.query(),
                    sampler: GridSampler::new(grid),
                    p_spans: Vec::new(),
                    s_spans: Vec::new(),
                    light: Ray::new(DVec3::ZERO, light_dir),
                },
                |tracer, (j, row)| {
                    for (i, px) in row.iter_mut().enumerate() {
                        *px = tracer.pixel(&camera.ray(i, j, 0.5, 0.5), &k);
                    }
                    on_row();
                },
            );
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Coord, Transform};
    use crate::tree::ValueWrite;

    /// A ball of density 1 and radius 6 voxels (voxel size 0.5) at the origin.
    fn fog_ball() -> Grid<f32> {
        let mut g = Grid::<f32>::new(0.0);
        g.transform = Transform::from_voxel_size(0.5).unwrap();
        for x in -6..=6 {
            for y in -6..=6 {
                for z in -6..=6 {
                    if x * x + y * y + z * z <= 36 {
                        g.tree.set_value(Coord::new(x, y, z), 1.0);
                    }
                }
            }
        }
        g.metadata.insert("class", "fog volume");
        g
    }

    #[test]
    fn fog_ball_is_lit_in_the_middle_and_clear_outside() {
        let grid = fog_ball();
        let camera = Camera::perspective(32, 32, 50.0, 41.2136)
            .with_placement(DVec3::ZERO, DVec3::new(0.0, 0.0, 20.0));
        let mut film = Film::new(32, 32);
        VolumeRender::default()
            .render(&grid, &camera, &mut film, &|| {})
            .unwrap();
        let centre = film.pixel(16, 16);
        assert!(centre.a > 0.9, "{centre:?}");
        assert!(centre.r > 0.0 && centre.r < 0.7, "{centre:?}");
        assert_eq!(centre.r, centre.g);
        assert_eq!(film.pixel(0, 0), Rgba::new(0.0, 0.0, 0.0, 0.0));
        // The lit side (light from +x +y) is brighter than the far side.
        assert!(film.pixel(19, 13).r > film.pixel(13, 19).r);
    }

    #[test]
    fn bad_settings_are_errors() {
        let grid = fog_ball();
        let camera = Camera::perspective(4, 4, 50.0, 41.2136);
        let mut film = Film::new(4, 4);
        let bad = VolumeRender {
            light_dir: DVec3::ZERO,
            ..VolumeRender::default()
        };
        assert!(matches!(
            bad.render(&grid, &camera, &mut film, &|| {}),
            Err(VolumeRenderError::BadLightDirection)
        ));
        let bad = VolumeRender {
            primary_step: 0.0,
            ..VolumeRender::default()
        };
        assert!(matches!(
            bad.render(&grid, &camera, &mut film, &|| {}),
            Err(VolumeRenderError::BadStep)
        ));
    }
}

//! The level-set ray tracer (OpenVDB's `tools::rayTrace` / `LevelSetRayTracer`): one
//! primary ray through each pixel centre, plus `samples - 1` jittered rays, averaged.
//!
//! The jitter is OpenVDB's, deterministically: 16 offsets in `[0, 1)` drawn once from
//! `std::mt19937` seeded with `seed` through `std::uniform_real_distribution<double>`
//! (libstdc++'s `generate_canonical`: two 32-bit draws `a, b` give `(a + b 2^32) / 2^64`),
//! and sub-sample `k` of pixel `(i, j)` uses offsets `r[n & 15]`, `r[(n + 1) & 15]` with
//! `n = 2 ((samples - 1) (j width + i) + k)`. That is OpenVDB's counter when it renders
//! on one thread; its threaded render restarts the counter at the first row of each
//! task, which gives the same offsets whenever `(samples - 1) * width` is a multiple of
//! 8 (any width divisible by 8) and otherwise depends on how TBB split the rows.
//!
//! A pixel the ray misses keeps the film's colour (the background, opaque black in a new
//! [`Film`]); a hit takes the shader's colour at the world hit point and normal. Rows are
//! rendered in parallel (rayon), each thread with its own intersector query.

use std::num::NonZeroUsize;

use rayon::prelude::*;

use super::camera::Camera;
use super::film::Film;
use super::shader::Shader;
use crate::tools::LevelSetValue;
use crate::tools::ray::LevelSetRayIntersector;

/// The Mersenne Twister MT19937 (C++'s `std::mt19937`), for OpenVDB's jitter offsets.
struct Mt19937 {
    state: [u32; 624],
    index: usize,
}

impl Mt19937 {
    fn new(seed: u32) -> Self {
        let mut state = [0u32; 624];
        state[0] = seed;
        for i in 1..624 {
            let prev = state[i - 1];
            state[i] = 1_812_433_253u32
                .wrapping_mul(prev ^ (prev >> 30))
                .wrapping_add(i as u32);
        }
        Mt19937 { state, index: 624 }
    }

    fn next_u32(&mut self) -> u32 {
        if self.index == 624 {
            for i in 0..624 {
                let y = (self.state[i] & 0x8000_0000) | (self.state[(i + 1) % 624] & 0x7fff_ffff);
                let mut v = self.state[(i + 397) % 624] ^ (y >> 1);
                if y & 1 != 0 {
                    v ^= 0x9908_b0df;
                }
                self.state[i] = v;
            }
            self.index = 0;
        }
        let mut y = self.state[self.index];
        self.index += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c_5680;
        y ^= (y << 15) & 0xefc6_0000;
        y ^ (y >> 18)
    }

    /// libstdc++'s `generate_canonical<double, 53>` over this engine.
    fn next_f64(&mut self) -> f64 {
        let lo = self.next_u32() as f64;
        let hi = self.next_u32() as f64;
        let r = (lo + hi * 4_294_967_296.0) / 18_446_744_073_709_551_616.0;
        if r >= 1.0 {
            1.0 - f64::EPSILON / 2.0
        } else {
            r
        }
    }
}

/// Rays per pixel and the jitter of the extra ones (see the module documentation).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct PixelSamples {
    extra: usize,
    offsets: [f64; 16],
}

impl PixelSamples {
    /// `samples` rays per pixel, jittered from `seed` (vdb_render passes seed 0).
    pub fn new(samples: NonZeroUsize, seed: u32) -> Self {
        let mut rng = Mt19937::new(seed);
        PixelSamples {
            extra: samples.get() - 1,
            offsets: std::array::from_fn(|_| rng.next_f64()),
        }
    }

    /// One ray per pixel, through its centre.
    pub fn one() -> Self {
        PixelSamples::new(NonZeroUsize::MIN, 0)
    }

    /// Rays per pixel.
    pub fn count(&self) -> usize {
        self.extra + 1
    }

    /// The 16 jitter offsets.
    pub fn offsets(&self) -> &[f64; 16] {
        &self.offsets
    }
}

/// Ray-traces the level set of `intersector` into `film` through `camera` with `shader`,
/// `samples` rays per pixel; `on_row` is called once per finished row (from any thread).
///
/// # Panics
/// If the film's size is not the camera's.
pub fn render_level_set<T>(
    intersector: &LevelSetRayIntersector<'_, T>,
    shader: &(impl Shader + ?Sized),
    camera: &Camera,
    samples: &PixelSamples,
    film: &mut Film,
    on_row: &(dyn Fn() + Sync),
) where
    T: LevelSetValue,
{
    let width = camera.width();
    assert_eq!(
        (film.width(), film.height()),
        (width, camera.height()),
        "film and camera sizes differ"
    );
    let extra = samples.extra;
    let r = &samples.offsets;
    let frac = 1.0f32 / (1.0f32 + extra as f32);
    film.pixels_mut()
        .par_chunks_mut(width)
        .enumerate()
        .for_each_init(
            || intersector.query(),
            |query, (j, row)| {
                for (i, px) in row.iter_mut().enumerate() {
                    let bg = *px;
                    let mut shade = |u: f64, v: f64| {
                        let ray = camera.ray(i, j, u, v);
                        match query.intersect_world(&ray) {
                            Some(hit) => shader.shade(hit.position, hit.normal, ray.dir()),
                            None => bg,
                        }
                    };
                    let mut c = shade(0.5, 0.5);
                    let mut n = 2 * extra * (j * width + i);
                    for _ in 0..extra {
                        c += shade(r[n & 15], r[(n + 1) & 15]);
                        n += 2;
                    }
                    *px = c * frac;
                }
                on_row();
            },
        );
}

/// [`render_level_set`] into a new black film of the camera's size.
pub fn render_level_set_film<T>(
    intersector: &LevelSetRayIntersector<'_, T>,
    shader: &(impl Shader + ?Sized),
    camera: &Camera,
    samples: &PixelSamples,
) -> Film
where
    T: LevelSetValue,
{
    let mut film = Film::new(camera.width(), camera.height());
    render_level_set(intersector, shader, camera, samples, &mut film, &|| {});
    film
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tools::level_set_sphere;
    use crate::tools::render::{DiffuseShader, NormalShader, Rgba};
    use glam::DVec3;

    #[test]
    fn mt19937_matches_the_cpp_engine() {
        // std::mt19937 with the default seed 5489: the 10000th draw is 4123659995
        // (required by the C++ standard).
        let mut m = Mt19937::new(5489);
        let v = (0..10_000).map(|_| m.next_u32()).last().unwrap();
        assert_eq!(v, 4_123_659_995);
        assert_eq!(Mt19937::new(0).next_u32(), 2_357_136_044);
    }

    #[test]
    #[allow(clippy::excessive_precision)] // as printf("%.17g") printed them
    fn jitter_offsets_are_openvdbs_for_seed_zero() {
        // Printed by std::uniform_real_distribution<double> over std::mt19937(0)
        // (libstdc++), the offsets OpenVDB's rayTrace uses with seed 0.
        let want = [
            0.59284461651668263,
            0.84426574425659828,
            0.85794561998982988,
            0.84725173738433124,
            0.62356369649610832,
            0.38438170837375663,
            0.29753460535723419,
            0.056712975933163663,
            0.27265629474158931,
            0.47766511174464632,
            0.81216872664907136,
            0.47997717152556751,
            0.39278479329497662,
            0.83607876904439105,
            0.33739616164728908,
            0.64817187657745767,
        ];
        let s = PixelSamples::new(NonZeroUsize::new(4).unwrap(), 0);
        assert_eq!(s.offsets(), &want);
        assert_eq!(s.count(), 4);
    }

    /// A 32x32 render of a radius-8 sphere at the origin, seen from z = 40.
    fn sphere_film(shader: &dyn Shader, samples: usize) -> Film {
        let grid = level_set_sphere::<f32>(8.0, [0.0; 3], 0.5, 3.0).unwrap();
        let ix = LevelSetRayIntersector::new(&grid, 0.0).unwrap();
        let camera = Camera::perspective(32, 32, 50.0, 41.2136)
            .with_placement(DVec3::ZERO, DVec3::new(0.0, 0.0, 40.0));
        let samples = PixelSamples::new(NonZeroUsize::new(samples).unwrap(), 0);
        render_level_set_film(&ix, shader, &camera, &samples)
    }

    #[test]
    fn sphere_centre_is_hit_and_corner_missed() {
        let film = sphere_film(&DiffuseShader::default(), 1);
        // The pixel just below and right of the centre looks almost straight at the
        // sphere: diffuse ~ 1.
        let c = film.pixel(16, 16);
        assert!(c.r > 0.99 && c.r <= 1.0, "{c:?}");
        assert_eq!(film.pixel(0, 0), Rgba::BLACK);
        assert_eq!(film.pixel(31, 31), Rgba::BLACK);
        // Shading falls off towards the silhouette.
        let row: Vec<f32> = (16..32).map(|i| film.pixel(i, 16).r).collect();
        assert!(row.windows(2).all(|w| w[1] <= w[0] + 1e-6), "{row:?}");
        assert!(row.last().unwrap() == &0.0);
    }

    #[test]
    fn normal_shader_colours_the_centre_blue_ish() {
        let film = sphere_film(&NormalShader::default(), 1);
        // Facing the camera: normal ~ +z, colour ~ (0.5, 0.5, 1).
        let c = film.pixel(16, 16);
        assert!(
            (c.r - 0.5).abs() < 0.03 && (c.g - 0.5).abs() < 0.03,
            "{c:?}"
        );
        assert!(c.b > 0.99, "{c:?}");
        // Right of the centre the normal leans to +x (red up), above it to +y.
        assert!(film.pixel(22, 16).r > 0.7);
        assert!(film.pixel(16, 10).g > 0.7);
    }

    #[test]
    fn supersampling_averages_and_antialiases_the_silhouette() {
        let one = sphere_film(&DiffuseShader::default(), 1);
        let four = sphere_film(&DiffuseShader::default(), 4);
        // Interior pixels barely change; some silhouette pixels become partial.
        assert!((one.pixel(16, 16).r - four.pixel(16, 16).r).abs() < 0.01);
        let partial = four
            .pixels()
            .iter()
            .zip(one.pixels())
            .filter(|(f, o)| f.r > 0.0 && o.r == 0.0)
            .count();
        assert!(partial > 0);
        assert!(four.pixels().iter().all(|p| p.a == 1.0));
    }
}

//! Surface area, enclosed volume, curvatures, Euler characteristic and genus of a
//! narrow-band level set (OpenVDB's `tools::LevelSetMeasure`, `levelSetArea`,
//! `levelSetVolume`, `levelSetEulerCharacteristic` and `levelSetGenus`).
//!
//! As OpenVDB computes them, in index space (one voxel = 1) with a smeared Dirac delta of
//! half width 1.5 voxels, `delta(phi) = (1 + cos(pi phi / 1.5)) / 3` for |phi| <= 1.5 and 0
//! beyond, evaluated at each active voxel's value `phi` (in voxels), with the world-space
//! gradient `g` of second-order central differences (`math::GradStencil`):
//!
//! - area `A = sum delta |g|`;
//! - volume `V = sum delta (g . x) / 3`, `x` the voxel's index coordinates (the divergence
//!   theorem);
//! - total mean curvature `sum delta |g| H dx` and total Gaussian curvature
//!   `sum delta |g| K dx^2`, with `H = (k1 + k2) / 2` and `K = k1 k2` in world units from
//!   the 19-point curvature stencil ([`operators::curvatures`], `math::CurvatureStencil`);
//! - average mean curvature: total / area; Euler characteristic: the total Gaussian
//!   curvature over `2 pi`, rounded (Gauss-Bonnet); genus `1 - chi / 2` (well defined
//!   for one connected surface only).
//!
//! World units scale the area by `dx^2`, the volume by `dx^3` and the total mean
//! curvature by `dx` (`dx` the voxel size); the Gaussian curvature has no unit. Only leaf
//! voxels count (OpenVDB's `LeafManager`); active tiles are ignored.
//!
//! The arithmetic is OpenVDB's step for step: the differences and the gradient in the
//! value type, the delta and the sums in double, each leaf summed in voxel order, then
//! the per-leaf sums sorted ascending and added in that order (OpenVDB's reduction,
//! which limits cancellation). So the results do not depend on the thread count, and
//! capi-tests/tools/measure.cpp finds them equal to OpenVDB's to the last bit.
//!
//! Speed: the leaves run in parallel (rayon); a leaf with a voxel inside the delta's
//! support first copies its values and a one-voxel halo into a padded block
//! (src/tools/halo.rs; for the area and volume only the face neighbours), so the
//! stencils read plain memory.

use std::f64::consts::PI;
use std::sync::OnceLock;

use rayon::prelude::*;

use crate::math::Coord;
use crate::math::operators::{self, Map};
use crate::tree::{BitIter, Grid, Leaf, Node};

use super::halo::{At, Halo};
use super::level_set::LevelSetValue;

/// Half width of the smeared Dirac delta, in voxels (OpenVDB's `DiracDelta<Real>(1.5)`).
const DELTA_HALF_WIDTH: f64 = 1.5;

/// Why a grid cannot be measured.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum LevelSetMeasureError {
    /// The voxels are not cubes of one size.
    NonUniformVoxels,
    /// The grid class (metadata "class") is not "level set".
    NotLevelSet,
    /// The tree holds nothing but the background.
    EmptyGrid,
}

impl std::fmt::Display for LevelSetMeasureError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LevelSetMeasureError::NonUniformVoxels => {
                f.write_str("the grid's voxels are not uniform")
            }
            LevelSetMeasureError::NotLevelSet => {
                f.write_str("the grid is not a level set (class \"level set\")")
            }
            LevelSetMeasureError::EmptyGrid => f.write_str("the grid is empty"),
        }
    }
}

impl std::error::Error for LevelSetMeasureError {}

/// Every measure of a level set at once, in world or index units.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct LevelSetMeasures {
    /// Surface area.
    pub area: f64,
    /// Enclosed volume.
    pub volume: f64,
    /// Total mean curvature over area (NaN if the area is 0).
    pub average_mean_curvature: f64,
    /// Integral of the mean curvature `(k1 + k2) / 2` over the surface.
    pub total_mean_curvature: f64,
    /// Integral of the Gaussian curvature `k1 k2` over the surface (no unit).
    pub total_gaussian_curvature: f64,
    /// Total Gaussian curvature over `2 pi`, rounded.
    pub euler_characteristic: i64,
    /// `1 - euler_characteristic / 2` (integer division).
    pub genus: i64,
}

/// The measures of one level set (OpenVDB's `tools::LevelSetMeasure`). The area and
/// volume are computed in one parallel pass over the leaves, the curvatures in another,
/// each on first use and kept; a measure may be read from any thread.
pub struct LevelSetMeasure<'a, T: LevelSetValue> {
    grid: &'a Grid<T>,
    dx: f64,
    /// Index-space area and volume.
    area_volume: OnceLock<[f64; 2]>,
    /// Index-space total mean curvature and total Gaussian curvature.
    curvatures: OnceLock<[f64; 2]>,
}

impl<'a, T: LevelSetValue> LevelSetMeasure<'a, T> {
    /// A measure of `grid`, which must have uniform voxels, class "level set" and a
    /// tree that is not empty (checked in that order, as OpenVDB does).
    pub fn new(grid: &'a Grid<T>) -> Result<Self, LevelSetMeasureError> {
        if !grid.transform.has_uniform_voxels() {
            return Err(LevelSetMeasureError::NonUniformVoxels);
        }
        if grid.metadata.get_str("class") != Some("level set") {
            return Err(LevelSetMeasureError::NotLevelSet);
        }
        if grid.tree.is_empty() {
            return Err(LevelSetMeasureError::EmptyGrid);
        }
        Ok(LevelSetMeasure {
            grid,
            dx: grid.transform.voxel_size().x,
            area_volume: OnceLock::new(),
            curvatures: OnceLock::new(),
        })
    }

    /// The grid measured.
    pub fn grid(&self) -> &'a Grid<T> {
        self.grid
    }

    fn area_volume(&self) -> [f64; 2] {
        *self.area_volume.get_or_init(|| {
            let map = Map::Uniform {
                inv_dx: 1.0 / self.dx,
            };
            let [area, volume] = self.sum_over_band(true, |n, p, delta| {
                let g = operators::gradient(n, &map);
                let x = [p.x, p.y, p.z].map(f64::from);
                let g_dot_x = g[0].to_f64() * x[0] + g[1].to_f64() * x[1] + g[2].to_f64() * x[2];
                [delta * operators::length(g).to_f64(), delta * g_dot_x]
            });
            [area, volume / 3.0]
        })
    }

    fn curvatures(&self) -> [f64; 2] {
        *self.curvatures.get_or_init(|| {
            let (dx, inv_dx) = (self.dx, 1.0 / self.dx);
            let dx2 = dx * dx;
            let map = Map::Uniform { inv_dx };
            self.sum_over_band(false, |n, _, delta| {
                let da = delta * operators::length(operators::gradient(n, &map)).to_f64();
                let (mean, gauss) = operators::curvatures(n, inv_dx);
                [da * mean.to_f64() * dx, da * gauss.to_f64() * dx2]
            })
        })
    }

    /// The two sums of `term(neighbours, voxel, delta)` over the active leaf voxels where
    /// the delta is positive: each leaf's in voxel order, then the leaves' sums sorted
    /// ascending and added in that order (OpenVDB's `LevelSetMeasure::reduce`).
    /// `faces`: `term` reads the axis neighbours only, so the halo needs only the face
    /// neighbours of the leaf.
    fn sum_over_band(
        &self,
        faces: bool,
        term: impl Fn(&At<'_, T>, Coord, f64) -> [f64; 2] + Sync,
    ) -> [f64; 2] {
        let inv_dx = 1.0 / self.dx;
        let tree = &self.grid.tree;
        let leaves: Vec<[f64; 2]> = tree
            .par_leaves()
            .map_init(
                || (tree.read_accessor(), Halo::<T>::new(1)),
                |(acc, halo), leaf| {
                    let words = leaf.value_mask_words();
                    let mut loaded = false;
                    let mut sum = [0.0; 2];
                    for i in BitIter::new(words.len(), |w| words[w]) {
                        let delta = dirac_delta(inv_dx * leaf.value_at(i).to_f64());
                        if delta > 0.0 {
                            if !loaded {
                                if faces {
                                    halo.load_faces(acc, leaf.origin());
                                } else {
                                    halo.load(acc, leaf.origin());
                                }
                                loaded = true;
                            }
                            let [a, b] = term(&halo.at(i), leaf.offset_to_coord(i), delta);
                            sum[0] += a;
                            sum[1] += b;
                        }
                    }
                    sum
                },
            )
            .collect();
        [0, 1].map(|k| sorted_sum(leaves.iter().map(|s| s[k]).collect()))
    }

    /// The surface area (world units: times `dx^2`).
    pub fn area(&self, world: bool) -> f64 {
        let a = self.area_volume()[0];
        if world { a * (self.dx * self.dx) } else { a }
    }

    /// The enclosed volume (world units: times `dx^3`).
    pub fn volume(&self, world: bool) -> f64 {
        let v = self.area_volume()[1];
        if world {
            v * (self.dx * self.dx * self.dx)
        } else {
            v
        }
    }

    /// The integral of the mean curvature over the surface (world units: times `dx`).
    pub fn total_mean_curvature(&self, world: bool) -> f64 {
        self.curvatures()[0] * if world { self.dx } else { 1.0 }
    }

    /// The integral of the Gaussian curvature over the surface (no unit).
    pub fn total_gaussian_curvature(&self) -> f64 {
        self.curvatures()[1]
    }

    /// The total mean curvature over the area.
    pub fn average_mean_curvature(&self, world: bool) -> f64 {
        self.total_mean_curvature(world) / self.area(world)
    }

    /// The total Gaussian curvature over the area.
    pub fn average_gaussian_curvature(&self, world: bool) -> f64 {
        self.total_gaussian_curvature() / self.area(world)
    }

    /// The Euler characteristic: the total Gaussian curvature over `2 pi`, rounded
    /// (Gauss-Bonnet; 2 for a sphere, 0 for a torus; summed over disjoint surfaces).
    pub fn euler_characteristic(&self) -> i64 {
        let x = self.total_gaussian_curvature() / (2.0 * PI);
        (x + 0.5).floor() as i64
    }

    /// The genus `1 - chi / 2` (integer division): the number of handles of one
    /// connected surface.
    pub fn genus(&self) -> i64 {
        1 - self.euler_characteristic() / 2
    }

    /// Every measure (both passes).
    pub fn measures(&self, world: bool) -> LevelSetMeasures {
        LevelSetMeasures {
            area: self.area(world),
            volume: self.volume(world),
            average_mean_curvature: self.average_mean_curvature(world),
            total_mean_curvature: self.total_mean_curvature(world),
            total_gaussian_curvature: self.total_gaussian_curvature(),
            euler_characteristic: self.euler_characteristic(),
            genus: self.genus(),
        }
    }
}

/// OpenVDB's smeared Dirac delta of half width 1.5 (`DiracDelta<double>`), `phi` in
/// voxels.
#[inline(always)]
fn dirac_delta(phi: f64) -> f64 {
    let c = 0.5 / DELTA_HALF_WIDTH;
    if phi.abs() > DELTA_HALF_WIDTH {
        0.0
    } else {
        c * (1.0 + (2.0 * PI * c * phi).cos())
    }
}

/// The sum of `v` sorted ascending, added from 0 in that order.
fn sorted_sum(mut v: Vec<f64>) -> f64 {
    v.sort_unstable_by(f64::total_cmp);
    v.into_iter().fold(0.0, |s, x| s + x)
}

/// The surface area of a level set (OpenVDB's `tools::levelSetArea`).
pub fn level_set_area<T: LevelSetValue>(
    grid: &Grid<T>,
    world: bool,
) -> Result<f64, LevelSetMeasureError> {
    Ok(LevelSetMeasure::new(grid)?.area(world))
}

/// The volume a level set encloses (OpenVDB's `tools::levelSetVolume`).
pub fn level_set_volume<T: LevelSetValue>(
    grid: &Grid<T>,
    world: bool,
) -> Result<f64, LevelSetMeasureError> {
    Ok(LevelSetMeasure::new(grid)?.volume(world))
}

/// The Euler characteristic of a level set's surfaces (OpenVDB's
/// `tools::levelSetEulerCharacteristic`).
pub fn level_set_euler_characteristic<T: LevelSetValue>(
    grid: &Grid<T>,
) -> Result<i64, LevelSetMeasureError> {
    Ok(LevelSetMeasure::new(grid)?.euler_characteristic())
}

/// The genus of a level set's surface (OpenVDB's `tools::levelSetGenus`).
pub fn level_set_genus<T: LevelSetValue>(grid: &Grid<T>) -> Result<i64, LevelSetMeasureError> {
    Ok(LevelSetMeasure::new(grid)?.genus())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Transform;
    use crate::tools::level_set_sphere;
    use crate::tree::ValueWrite;

    /// Relative error.
    fn rel(got: f64, want: f64) -> f64 {
        ((got - want) / want).abs()
    }

    #[test]
    fn sphere_matches_the_analytic_measures() {
        for (r, dx) in [(20.0f32, 1.0f32), (10.0, 0.5), (7.3, 0.25)] {
            let g = level_set_sphere::<f32>(r, [0.3, -1.2, 2.5], dx, 3.0).unwrap();
            let m = LevelSetMeasure::new(&g).unwrap().measures(true);
            let r = f64::from(r);
            let what = format!("r={r} dx={dx}: {m:?}");
            // The smeared delta's error falls as 1 / r^2, r in voxels: about 0.1 / r^2
            // for the area, 0.7 / r^2 for the volume, 0.35 / r^2 for the curvatures.
            let r2 = (r / f64::from(dx)).powi(2);
            assert!(rel(m.area, 4.0 * PI * r * r) < 0.2 / r2, "{what}");
            assert!(
                rel(m.volume, 4.0 / 3.0 * PI * r * r * r) < 1.0 / r2,
                "{what}"
            );
            assert!(rel(m.average_mean_curvature, 1.0 / r) < 0.5 / r2, "{what}");
            assert!(
                rel(m.total_gaussian_curvature, 4.0 * PI) < 0.5 / r2,
                "{what}"
            );
            assert_eq!((m.euler_characteristic, m.genus), (2, 0), "{what}");
            // Index units: the same numbers over the voxel size's powers.
            let i = LevelSetMeasure::new(&g).unwrap().measures(false);
            let dx = f64::from(dx);
            assert!(rel(i.area * dx * dx, m.area) < 1e-12, "{what}");
            assert!(rel(i.volume * dx * dx * dx, m.volume) < 1e-12, "{what}");
            assert!(rel(i.average_mean_curvature / dx, m.average_mean_curvature) < 1e-12);
        }
        let g = level_set_sphere::<f64>(12.0, [0.0; 3], 1.0, 3.0).unwrap();
        assert!(rel(level_set_area(&g, true).unwrap(), 4.0 * PI * 144.0) < 0.2 / 144.0);
        let v = level_set_volume(&g, true).unwrap();
        assert!(rel(v, 4.0 / 3.0 * PI * 1728.0) < 1.0 / 144.0);
        assert_eq!(level_set_euler_characteristic(&g), Ok(2));
        assert_eq!(level_set_genus(&g), Ok(0));
    }

    /// A narrow band (3 voxels) of the torus around the z axis with tube centre radius
    /// `big` and tube radius `small` (voxels), voxel size `dx`.
    fn torus(big: f64, small: f64, dx: f64) -> Grid<f32> {
        let mut g = Grid::<f32>::new((3.0 * dx) as f32);
        g.transform = Transform::from_voxel_size(dx).unwrap();
        g.metadata.insert("class", "level set");
        let (xy, z) = ((big + small + 4.0) as i32, (small + 4.0) as i32);
        for i in -xy..=xy {
            for j in -xy..=xy {
                for k in -z..=z {
                    let (x, y, zz) = (f64::from(i), f64::from(j), f64::from(k));
                    let ring = (x * x + y * y).sqrt() - big;
                    let d = (ring * ring + zz * zz).sqrt() - small;
                    if d.abs() < 3.0 {
                        g.tree.set_value(Coord::new(i, j, k), (d * dx) as f32);
                    }
                }
            }
        }
        g
    }

    #[test]
    fn torus_has_genus_one() {
        let g = torus(14.0, 6.0, 0.5);
        let m = LevelSetMeasure::new(&g).unwrap();
        let (big, small) = (7.0, 3.0); // world units
        // A tube of 6 voxels: errors of some 0.5%.
        assert!(rel(m.area(true), 4.0 * PI * PI * big * small) < 1e-2);
        assert!(rel(m.volume(true), 2.0 * PI * PI * big * small * small) < 1e-2);
        // H = (R + 2 r cos v) / (2 r (R + r cos v)) integrates to 2 pi^2 R: 1 / (2 r) on average.
        assert!(rel(m.average_mean_curvature(true), 1.0 / (2.0 * small)) < 1e-2);
        // Gauss-Bonnet: the Gaussian curvature of a torus integrates to 0.
        assert!(m.total_gaussian_curvature().abs() < 0.5);
        assert_eq!((m.euler_characteristic(), m.genus()), (0, 1));
        // Two disjoint spheres: chi = 2 + 2.
        let mut two = level_set_sphere::<f32>(6.0, [-10.0, 0.0, 0.0], 1.0, 3.0).unwrap();
        let b = level_set_sphere::<f32>(6.0, [10.0, 0.0, 0.0], 1.0, 3.0).unwrap();
        crate::tools::csg_union(&mut two.tree, b.tree).unwrap();
        assert_eq!(level_set_euler_characteristic(&two), Ok(4));
    }

    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        let g = level_set_sphere::<f32>(17.5, [0.25, 0.5, -3.75], 0.5, 3.0).unwrap();
        let run = |n: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap();
            pool.install(|| LevelSetMeasure::new(&g).unwrap().measures(true))
        };
        let one = run(1);
        let bits = |m: &LevelSetMeasures| {
            [
                m.area,
                m.volume,
                m.average_mean_curvature,
                m.total_mean_curvature,
                m.total_gaussian_curvature,
            ]
            .map(f64::to_bits)
        };
        for n in [2, 3] {
            let m = run(n);
            assert_eq!(bits(&m), bits(&one), "{n} threads");
            assert_eq!(m.euler_characteristic, one.euler_characteristic);
        }
    }

    #[test]
    fn non_level_sets_are_refused() {
        let g = level_set_sphere::<f32>(5.0, [0.0; 3], 1.0, 3.0).unwrap();
        let mut fog = g.clone();
        fog.metadata.insert("class", "fog volume");
        assert_eq!(
            LevelSetMeasure::new(&fog).err(),
            Some(LevelSetMeasureError::NotLevelSet)
        );
        let mut squashed = g.clone();
        squashed.transform =
            Transform::from_scale_translation(glam::DVec3::new(1.0, 2.0, 1.0), glam::DVec3::ZERO)
                .unwrap();
        assert_eq!(
            level_set_area(&squashed, true),
            Err(LevelSetMeasureError::NonUniformVoxels)
        );
        let mut empty = Grid::<f64>::new(3.0);
        empty.metadata.insert("class", "level set");
        let e = LevelSetMeasure::new(&empty).err().unwrap();
        assert_eq!(e, LevelSetMeasureError::EmptyGrid);
        assert_eq!(e.to_string(), "the grid is empty");
        // A grid of active tiles only is not empty: no leaf, so zero area and volume.
        empty
            .tree
            .add_tile(1, Coord::new(0, 0, 0), -1.0, true)
            .unwrap();
        let m = LevelSetMeasure::new(&empty).unwrap();
        assert_eq!((m.area(true), m.volume(true)), (0.0, 0.0));
    }
}

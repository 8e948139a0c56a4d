//! Particles to a narrow-band level set: the CSG union of one sphere per particle, or of a
//! trail of shrinking spheres behind each moving particle (OpenVDB's
//! `tools::ParticlesToLevelSet` as `particlesToSdf` and `particleTrailsToSdf` run it:
//! rasterize, then `pruneLevelSet`).
//!
//! OpenVDB's semantics and arithmetic, in double precision:
//! - Index space is world space times `1 / voxel_size` (OpenVDB's scale map); a radius in
//!   voxels is `radius / voxel_size` for one radius shared by all particles and
//!   `(1 / voxel_size) * radius` per particle, as OpenVDB computes each.
//! - A particle whose radius is under `min_radius` voxels (1.5 by default, the Nyquist
//!   limit) or over `max_radius` (100) is left out and counted in [`ParticleReport`].
//! - The background is `voxel_size * half_width` rounded to the value type, and the band's
//!   half width in voxels is that background divided by the voxel size.
//! - A sphere of radius `R` at `P` (index space) touches the voxels `c` with
//!   `|c - P|^2 < (R + w)^2`, `w` the band's half width: those with
//!   `|c - P|^2 <= max(0, R - w)^2` become inactive `-background` (inside), the others
//!   take the distance `voxel_size * (|c - P| - R)` (rounded to the value type) where it
//!   is below the value they hold, and become active. Inside wins over any distance, and
//!   a distance over a larger one: the union is a minimum, so the result does not depend
//!   on the order of the spheres.
//! - A trail (OpenVDB's `rasterizeTrails(delta)`) starts with the particle's sphere and
//!   steps against the velocity (in voxels) by `0.5 * delta * R`, the radius falling
//!   linearly from the particle's to `min_radius` over the trail's length, the speed in
//!   voxels; a particle at rest is one sphere.
//! - Finally leaves without active voxels become tiles of ±background by the sign of
//!   their first value, and so up the tree ([`prune_level_set`]). There is no signed flood
//!   fill: voxels enclosed by spheres but inside none of their interiors stay outside.
//!
//! OpenVDB splits the particles over threads, rasterizes each share into a grid of its
//! own through an accessor and CSG-unions the grids. Here the spheres are binned by the
//! lower nodes (128^3 voxels) their bounds overlap and each lower node is rasterized
//! alone, in parallel, into dense leaf buffers: the same minimum over the same spheres,
//! so every value and state is OpenVDB's, and the same at every thread count.
//! capi-tests/tools/particles.cpp compares both, value by value.

use std::fmt;

use glam::{DVec3, Vec3};
use rayon::prelude::*;

use crate::math::{Coord, Transform};
use crate::tree::{Grid, Leaf, Lower, Node, Tree543};

use super::level_set::LevelSetValue;
use super::prune::prune_level_set;

/// Particles in world space, borrowed: positions, and optionally one radius and one
/// velocity per particle (the arrays, where given, as long as `positions`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Particles<'a> {
    /// Centres, world units.
    pub positions: &'a [Vec3],
    /// Radii, world units (not negative); `None`: every particle has
    /// [`ParticlesOptions::radius`].
    pub radii: Option<&'a [f32]>,
    /// Velocities, world units per unit of time; needed by trails, ignored otherwise.
    pub velocities: Option<&'a [Vec3]>,
}

/// Trails of spheres behind moving particles (OpenVDB's `rasterizeTrails`).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Trails {
    /// OpenVDB's `delta`: consecutive spheres of a trail lie `0.5 * delta * R` apart, `R`
    /// the radius of the one before, in voxels. Above 0; OpenVDB's default is 1.
    pub delta: f64,
    /// Multiplies every velocity: the trail's length is the scaled speed (finite, not
    /// negative; 1 by default).
    pub velocity_scale: f64,
}

impl Default for Trails {
    fn default() -> Self {
        Trails {
            delta: 1.0,
            velocity_scale: 1.0,
        }
    }
}

/// How particles become a level set; the defaults are OpenVDB's.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct ParticlesOptions {
    /// Half width of the narrow band in voxels (above 1; default 3). The background is
    /// `half_width * voxel_size`.
    pub half_width: f64,
    /// The radius of every particle when [`Particles::radii`] is `None`, world units
    /// (finite, not negative; default 1).
    pub radius: f64,
    /// Multiplies every radius (finite, above 0; default 1).
    pub radius_scale: f64,
    /// Particles under this radius in voxels are left out, and trails end at it (finite,
    /// not negative; above 0 with trails; OpenVDB's default 1.5, the Nyquist limit).
    pub min_radius: f64,
    /// Particles over this radius in voxels are left out (at least `min_radius`; may be
    /// infinite; OpenVDB's default 100).
    pub max_radius: f64,
    /// Rasterize each particle as a trail of spheres (needs velocities), not one sphere.
    pub trails: Option<Trails>,
}

impl Default for ParticlesOptions {
    fn default() -> Self {
        ParticlesOptions {
            half_width: 3.0,
            radius: 1.0,
            radius_scale: 1.0,
            min_radius: 1.5,
            max_radius: 100.0,
            trails: None,
        }
    }
}

/// How many particles were rasterized and how many were left out by their size (OpenVDB's
/// `getMinCount` and `getMaxCount`).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct ParticleReport {
    /// Particles rasterized.
    pub rasterized: usize,
    /// Particles left out: radius under `min_radius` voxels.
    pub too_small: usize,
    /// Particles left out: radius over `max_radius` voxels.
    pub too_large: usize,
}

/// Why particles could not be rasterized.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum ParticleError {
    /// The voxel size is not positive (or not finite).
    VoxelSize(f64),
    /// The half width is not above one voxel (or not finite).
    HalfWidth(f64),
    /// An option is out of its range (see [`ParticlesOptions`] and [`Trails`]).
    Option {
        /// The option's name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// The radii or velocities are not as many as the positions.
    Length {
        /// "radii" or "velocities".
        array: &'static str,
        /// Its length.
        len: usize,
        /// The number of positions.
        expected: usize,
    },
    /// A position has a NaN or infinite coordinate.
    Position {
        /// The particle's index.
        index: usize,
    },
    /// A radius is NaN, infinite or negative.
    Radius {
        /// The particle's index.
        index: usize,
        /// The radius.
        radius: f32,
    },
    /// A velocity has a NaN or infinite coordinate.
    Velocity {
        /// The particle's index.
        index: usize,
    },
    /// Trails were asked for without velocities.
    NoVelocities,
    /// A particle's sphere (or trail) reaches beyond 2^30 voxels from the origin.
    OutOfRange {
        /// The particle's index.
        index: usize,
    },
}

impl fmt::Display for ParticleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParticleError::VoxelSize(v) => write!(f, "voxel size must be positive, not {v}"),
            ParticleError::HalfWidth(w) => {
                write!(f, "half width must be larger than one voxel, not {w}")
            }
            ParticleError::Option {
                name,
                value,
                expected,
            } => write!(f, "{name} must be {expected}, not {value}"),
            ParticleError::Length {
                array,
                len,
                expected,
            } => write!(f, "{len} {array} for {expected} particles"),
            ParticleError::Position { index } => {
                write!(f, "particle {index} has a NaN or infinite position")
            }
            ParticleError::Radius { index, radius } => write!(
                f,
                "particle {index} has radius {radius}: radii must be finite and not negative"
            ),
            ParticleError::Velocity { index } => {
                write!(f, "particle {index} has a NaN or infinite velocity")
            }
            ParticleError::NoVelocities => f.write_str("trails need velocities"),
            ParticleError::OutOfRange { index } => write!(
                f,
                "particle {index} reaches beyond 2^30 voxels from the origin"
            ),
        }
    }
}

impl std::error::Error for ParticleError {}

/// The largest index-space coordinate a sphere may reach.
const INDEX_LIMIT: f64 = (1u32 << 30) as f64;

/// Particles per task when spheres are made.
const CHUNK: usize = 4096;

/// One sphere to rasterize, in index space: centre and radius in voxels.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Sphere {
    p: DVec3,
    r: f64,
}

impl ParticlesOptions {
    /// Checks every option against its range.
    fn check(&self) -> Result<(), ParticleError> {
        let bad = |name, value, expected| {
            Err(ParticleError::Option {
                name,
                value,
                expected,
            })
        };
        if !(self.half_width > 1.0 && self.half_width.is_finite()) {
            return Err(ParticleError::HalfWidth(self.half_width));
        }
        if !(self.radius >= 0.0 && self.radius.is_finite()) {
            return bad("radius", self.radius, "finite and not negative");
        }
        if !(self.radius_scale > 0.0 && self.radius_scale.is_finite()) {
            return bad("radius scale", self.radius_scale, "finite and positive");
        }
        if !(self.min_radius >= 0.0 && self.min_radius.is_finite()) {
            return bad("min radius", self.min_radius, "finite and not negative");
        }
        if self.max_radius.is_nan() || self.max_radius < self.min_radius {
            return bad("max radius", self.max_radius, "at least the min radius");
        }
        if let Some(t) = self.trails {
            if !(t.delta > 0.0 && t.delta.is_finite()) {
                return bad("trail delta", t.delta, "finite and positive");
            }
            if !(t.velocity_scale >= 0.0 && t.velocity_scale.is_finite()) {
                return bad(
                    "velocity scale",
                    t.velocity_scale,
                    "finite and not negative",
                );
            }
            if self.min_radius <= 0.0 {
                // The tail radius: trails of radius falling to 0 never reach their end.
                return bad("min radius", self.min_radius, "positive with trails");
            }
        }
        Ok(())
    }
}

impl Particles<'_> {
    /// Checks lengths and values; `trails` needs velocities.
    fn check(&self, trails: bool) -> Result<(), ParticleError> {
        let n = self.positions.len();
        let length = |array, len| {
            if len == n {
                Ok(())
            } else {
                Err(ParticleError::Length {
                    array,
                    len,
                    expected: n,
                })
            }
        };
        if let Some(radii) = self.radii {
            length("radii", radii.len())?;
        }
        if let Some(v) = self.velocities {
            length("velocities", v.len())?;
        }
        if let Some(index) = self.positions.par_iter().position_first(|p| !p.is_finite()) {
            return Err(ParticleError::Position { index });
        }
        if let Some(radii) = self.radii {
            let bad = |r: &f32| !(*r >= 0.0 && r.is_finite());
            if let Some(index) = radii.par_iter().position_first(bad) {
                let radius = radii[index];
                return Err(ParticleError::Radius { index, radius });
            }
        }
        if trails {
            let v = self.velocities.ok_or(ParticleError::NoVelocities)?;
            if let Some(index) = v.par_iter().position_first(|v| !v.is_finite()) {
                return Err(ParticleError::Velocity { index });
            }
        }
        Ok(())
    }
}

/// Rasterizes `particles` into a narrow-band level set of `voxel_size` (OpenVDB's
/// `particlesToSdf`, or `particleTrailsToSdf` with [`ParticlesOptions::trails`]; the
/// module notes give the rules): active signed distances in world units within
/// `half_width` voxels of the union's surface, inactive -background inside the spheres
/// and +background (`half_width * voxel_size`) elsewhere, pruned; linear transform of
/// `voxel_size`, class "level set". No particles give an empty grid. The result is the
/// same at every thread count.
pub fn particles_to_level_set<T: LevelSetValue>(
    particles: &Particles<'_>,
    voxel_size: f64,
    options: &ParticlesOptions,
) -> Result<(Grid<T>, ParticleReport), ParticleError> {
    if !(voxel_size > 0.0 && voxel_size.is_finite()) {
        return Err(ParticleError::VoxelSize(voxel_size));
    }
    options.check()?;
    particles.check(options.trails.is_some())?;
    let background = T::from_f64(voxel_size * options.half_width);
    let w = background.to_f64() / voxel_size;
    let (spheres, report) = spheres(particles, voxel_size, w, options)?;
    let mut grid = Grid::new(background);
    grid.tree = rasterize(&spheres, voxel_size, w, background);
    grid.transform = Transform::from_voxel_size(voxel_size).expect("voxel size checked");
    grid.metadata.insert("class", "level set");
    Ok((grid, report))
}

/// The spheres of every particle, in particle order, and the counts of the particles left
/// out. Fails on the first particle that reaches out of range.
fn spheres(
    particles: &Particles<'_>,
    dx: f64,
    w: f64,
    o: &ParticlesOptions,
) -> Result<(Vec<Sphere>, ParticleReport), ParticleError> {
    let n = particles.positions.len();
    let inv_dx = 1.0 / dx;
    let index = |p: Vec3| p.as_dvec3() * inv_dx;
    let in_range = |s: &Sphere| s.p.abs().max_element() + s.r + w < INDEX_LIMIT;
    if particles.radii.is_none() && o.trails.is_none() {
        // One radius for all (OpenVDB's `rasterizeSpheres(particles, radius)`).
        let r = o.radius * o.radius_scale / dx;
        let left_out = |too_small, too_large| ParticleReport {
            rasterized: 0,
            too_small,
            too_large,
        };
        if r < o.min_radius {
            return Ok((Vec::new(), left_out(n, 0)));
        }
        if r > o.max_radius {
            return Ok((Vec::new(), left_out(0, n)));
        }
        let spheres: Vec<Sphere> = particles
            .positions
            .par_iter()
            .map(|&p| Sphere { p: index(p), r })
            .collect();
        if let Some(index) = spheres.par_iter().position_first(|s| !in_range(s)) {
            return Err(ParticleError::OutOfRange { index });
        }
        let report = ParticleReport {
            rasterized: n,
            ..Default::default()
        };
        return Ok((spheres, report));
    }
    let radius = |i: usize| match particles.radii {
        Some(radii) => radii[i] as f64 * o.radius_scale,
        None => o.radius * o.radius_scale,
    };
    let chunks: Vec<Result<(Vec<Sphere>, ParticleReport), ParticleError>> = (0..n)
        .into_par_iter()
        .step_by(CHUNK)
        .map(|start| {
            let mut spheres = Vec::new();
            let mut report = ParticleReport::default();
            for i in start..(start + CHUNK).min(n) {
                let r0 = inv_dx * radius(i);
                if r0 < o.min_radius {
                    report.too_small += 1;
                    continue;
                }
                if r0 > o.max_radius {
                    report.too_large += 1;
                    continue;
                }
                report.rasterized += 1;
                let first = spheres.len();
                let p0 = index(particles.positions[i]);
                match (o.trails, particles.velocities) {
                    (Some(t), Some(v)) => {
                        let v = v[i].as_dvec3() * t.velocity_scale * inv_dx;
                        trail(p0, r0, v, o.min_radius, t.delta, &mut spheres);
                    }
                    _ => spheres.push(Sphere { p: p0, r: r0 }),
                }
                if !spheres[first..].iter().all(in_range) {
                    return Err(ParticleError::OutOfRange { index: i });
                }
            }
            Ok((spheres, report))
        })
        .collect();
    let mut all = Vec::new();
    let mut report = ParticleReport::default();
    for chunk in chunks {
        let (spheres, r) = chunk?;
        all.extend_from_slice(&spheres);
        report.rasterized += r.rasterized;
        report.too_small += r.too_small;
        report.too_large += r.too_large;
    }
    Ok((all, report))
}

/// The spheres of one trail (OpenVDB's `rasterTrails`, the same arithmetic): from the
/// particle at `p0` with radius `r0` against its velocity `v` (index space), the radius
/// falling linearly to `r_min` over the speed `|v|`.
fn trail(p0: DVec3, r0: f64, v: DVec3, r_min: f64, delta: f64, out: &mut Vec<Sphere>) {
    let length = |a: DVec3| (a.x * a.x + a.y * a.y + a.z * a.z).sqrt();
    let speed = length(v);
    let inv_speed = 1.0 / speed;
    // At rest the direction is NaN: the loop stops after the first sphere, as OpenVDB's.
    let dir = -v * inv_speed;
    let (mut p, mut r, mut d) = (p0, r0, 0.0);
    while d <= speed {
        out.push(Sphere { p, r });
        let step = 0.5 * delta * r;
        p += dir * step;
        d = length(p - p0);
        r = r0 - (r0 - r_min) * d * inv_speed;
    }
}

/// The voxel bounds of a sphere's band: a box around every voxel it touches.
fn bounds(s: &Sphere, w: f64) -> (Coord, Coord) {
    let max = s.r + w;
    let lo = (s.p - max).floor().as_ivec3();
    let hi = (s.p + max).ceil().as_ivec3();
    (Coord::new(lo.x, lo.y, lo.z), Coord::new(hi.x, hi.y, hi.z))
}

/// The tree of the union of `spheres` (index space), pruned.
fn rasterize<T: LevelSetValue>(spheres: &[Sphere], dx: f64, w: f64, background: T) -> Tree543<T> {
    let log2 = Lower::<T>::TOTAL_LOG2;
    // Within a lower node the spheres go in Z order of their centres' leaves, so that
    // neighbouring spheres find their leaves in cache; the union (a minimum, inside
    // sticky) does not depend on the order.
    let mut entries: Vec<(Coord, u64, usize)> = spheres
        .par_iter()
        .enumerate()
        .flat_map_iter(|(i, s)| {
            let (lo, hi) = bounds(s, w);
            let key = z_order(s.p);
            let (lo, hi) = (lo.aligned(log2), hi.aligned(log2));
            let step = 1usize << log2;
            (lo.x..=hi.x).step_by(step).flat_map(move |x| {
                (lo.y..=hi.y).step_by(step).flat_map(move |y| {
                    (lo.z..=hi.z)
                        .step_by(step)
                        .map(move |z| (Coord::new(x, y, z), key, i))
                })
            })
        })
        .collect();
    entries.par_sort_unstable();
    let groups: Vec<&[(Coord, u64, usize)]> = entries.chunk_by(|a, b| a.0 == b.0).collect();
    let lowers: Vec<Box<Lower<T>>> = groups
        .into_par_iter()
        .filter_map(|group| {
            let mut block = Block::new(group[0].0, background);
            for &(_, _, i) in group {
                block.add(&spheres[i], dx, w);
            }
            block.into_lower()
        })
        .collect();
    let mut tree = Tree543::from_lowers(background, lowers);
    prune_level_set(&mut tree).expect("the background is positive");
    tree
}

/// The Z-order (Morton) key of the leaf holding index-space point `p`: 21 bits of each
/// leaf coordinate interleaved (wrapping far out, which only loosens the order).
fn z_order(p: DVec3) -> u64 {
    let spread = |v: f64| {
        let mut x = ((v.floor() as i64 >> 3) as u64) & 0x1f_ffff;
        x = (x | x << 32) & 0x1f_0000_0000_ffff;
        x = (x | x << 16) & 0x1f_0000_ff00_00ff;
        x = (x | x << 8) & 0x100f_00f0_0f00_f00f;
        x = (x | x << 4) & 0x10c3_0c30_c30c_30c3;
        (x | x << 2) & 0x1249_2492_4924_9249
    };
    spread(p.x) << 2 | spread(p.y) << 1 | spread(p.z)
}

/// Leaves per lower node along an axis, and in all.
const LEAVES_PER_AXIS: i32 = 16;
const LEAVES: usize = 4096;
/// A block slot without a leaf.
const NO_LEAF: u32 = u32::MAX;

/// One lower node being rasterized: dense buffers of the leaves touched so far, in the
/// leaves' offset order. Inside voxels hold -infinity until the node is built.
struct Block<T> {
    origin: Coord,
    background: T,
    slots: Vec<u32>,
    leaves: Vec<[T; 512]>,
}

impl<T: LevelSetValue> Block<T> {
    fn new(origin: Coord, background: T) -> Self {
        Block {
            origin,
            background,
            slots: vec![NO_LEAF; LEAVES],
            leaves: Vec::new(),
        }
    }

    /// Unions the part of sphere `s` inside the block (OpenVDB's `makeSphere`).
    fn add(&mut self, s: &Sphere, dx: f64, w: f64) {
        let sq = |v: f64| v * v;
        let max2 = sq(s.r + w);
        let min2 = sq((s.r - w).max(0.0));
        let end = Lower::<T>::DIM as i32 - 1;
        let (lo, hi) = bounds(s, w);
        let o = self.origin;
        let lo = Coord::new(lo.x.max(o.x), lo.y.max(o.y), lo.z.max(o.z));
        let hi = Coord::new(
            hi.x.min(o.x + end),
            hi.y.min(o.y + end),
            hi.z.min(o.z + end),
        );
        let inside = T::from_f64(f64::NEG_INFINITY);
        let outside = T::from_f64(f64::INFINITY);
        for x in lo.x..=hi.x {
            let x2 = sq(x as f64 - s.p.x);
            if x2 >= max2 {
                continue;
            }
            let (sx, ox) = (((x - o.x) >> 3) * LEAVES_PER_AXIS, (x & 7) << 6);
            for y in lo.y..=hi.y {
                let x2y2 = x2 + sq(y as f64 - s.p.y);
                if x2y2 >= max2 {
                    continue;
                }
                let (sy, oy) = ((sx + ((y - o.y) >> 3)) * LEAVES_PER_AXIS, ox | (y & 7) << 3);
                // The row's chord through the outer sphere, a voxel wider on each side
                // than rounding could need: the voxels beyond fail the d2 test anyway.
                let h = (max2 - x2y2).sqrt();
                let z_lo = lo.z.max((s.p.z - h).floor() as i32 - 1);
                let z_hi = hi.z.min((s.p.z + h).ceil() as i32 + 1);
                // Each leaf's whole row of 8 at once, without branches (the voxels
                // beyond the sphere get +infinity, which changes nothing): the union
                // is a minimum in which -infinity (inside) sticks.
                let value = |z: i32| {
                    let d2 = x2y2 + sq(z as f64 - s.p.z);
                    let d = T::from_f64(dx * (d2.sqrt() - s.r));
                    if d2 >= max2 {
                        outside
                    } else if d2 <= min2 {
                        inside
                    } else {
                        d
                    }
                };
                let nearest = s.p.z.round() as i32;
                let mut z0 = z_lo & !7;
                while z0 <= z_hi {
                    let slot = (sy + ((z0 - o.z) >> 3)) as usize;
                    let leaf = self.slots[slot];
                    // The stretch's smallest value is at the voxel nearest the centre
                    // (the value rises with the distance, rounding included): where it
                    // lowers no voxel, the stretch is left as it is. Overlapping
                    // spheres mostly meet voxels a nearer sphere has already set.
                    let least = value(nearest.clamp(z0, z0 + 7));
                    let highest = if leaf == NO_LEAF {
                        self.background
                    } else {
                        let row = &self.leaves[leaf as usize][oy as usize..oy as usize + 8];
                        row.iter().fold(inside, |m, &v| if v > m { v } else { m })
                    };
                    if least >= highest {
                        z0 += 8;
                        continue;
                    }
                    let mut v = [outside; 8];
                    for (k, v) in v.iter_mut().enumerate() {
                        *v = value(z0 + k as i32);
                    }
                    let mut leaf = leaf;
                    if leaf == NO_LEAF {
                        // (`least` is below the background: the leaf gets a value.)
                        leaf = self.leaves.len() as u32;
                        self.slots[slot] = leaf;
                        self.leaves.push([self.background; 512]);
                    }
                    let row = &mut self.leaves[leaf as usize][oy as usize..oy as usize + 8];
                    for (old, &v) in row.iter_mut().zip(&v) {
                        *old = if v < *old { v } else { *old };
                    }
                    z0 += 8;
                }
            }
        }
    }

    /// The lower node of the block's leaves (none if no voxel was touched): inside voxels
    /// inactive -background, distances below the background active.
    fn into_lower(self) -> Option<Box<Lower<T>>> {
        if self.leaves.is_empty() {
            return None;
        }
        let bg = self.background;
        let inside = T::from_f64(f64::NEG_INFINITY);
        let mut lower = Box::new(Lower::<T>::new_filled(self.origin, bg, false));
        for (slot, &leaf) in self.slots.iter().enumerate() {
            if leaf == NO_LEAF {
                continue;
            }
            let s = slot as i32;
            let origin = self.origin + Coord::new(s >> 8 << 3, (s >> 4 & 15) << 3, (s & 15) << 3);
            let values = &self.leaves[leaf as usize];
            let mut mask = [0u64; 8];
            let node = lower.touch_leaf(origin);
            let out = node
                .values_slice_mut()
                .expect("level-set leaves store values");
            for (i, (o, &v)) in out.iter_mut().zip(values).enumerate() {
                if v == inside {
                    *o = -bg;
                } else {
                    *o = v;
                    mask[i >> 6] |= u64::from(v < bg) << (i & 63);
                }
            }
            node.value_mask_words_mut().copy_from_slice(&mask);
        }
        Some(lower)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fixed-seed generator (SplitMix64).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        }
        fn vec(&mut self, lo: f32, hi: f32) -> Vec3 {
            let mut c = || lo + (hi - lo) * self.next() as f32;
            Vec3::new(c(), c(), c())
        }
    }

    /// The exact model: every voxel near any sphere, OpenVDB's sequential loop over the
    /// spheres with a hash map for the grid; (value, active) per touched voxel.
    fn model(
        spheres: &[Sphere],
        dx: f64,
        w: f64,
        bg: f32,
    ) -> std::collections::HashMap<Coord, (f32, bool)> {
        let mut m = std::collections::HashMap::new();
        for s in spheres {
            let (lo, hi) = bounds(s, w);
            let sq = |v: f64| v * v;
            let (max2, min2) = (sq(s.r + w), sq((s.r - w).max(0.0)));
            for x in lo.x..=hi.x {
                for y in lo.y..=hi.y {
                    for z in lo.z..=hi.z {
                        let d2 = sq(x as f64 - s.p.x) + sq(y as f64 - s.p.y) + sq(z as f64 - s.p.z);
                        let c = Coord::new(x, y, z);
                        let (v, on) = m.get(&c).copied().unwrap_or((bg, false));
                        if d2 >= max2 || (!on && v < 0.0) {
                            continue;
                        }
                        if d2 <= min2 {
                            m.insert(c, (-bg, false));
                            continue;
                        }
                        let d = (dx * (d2.sqrt() - s.r)) as f32;
                        if d < v {
                            m.insert(c, (d, true));
                        }
                    }
                }
            }
        }
        m
    }

    fn cloud(n: usize, seed: u64) -> (Vec<Vec3>, Vec<f32>, Vec<Vec3>) {
        let mut rng = Rng(seed);
        let p = (0..n).map(|_| rng.vec(-3.0, 3.0)).collect();
        let r = (0..n).map(|_| 0.05 + 0.4 * rng.next() as f32).collect();
        let v = (0..n).map(|_| rng.vec(-1.0, 1.0)).collect();
        (p, r, v)
    }

    #[test]
    fn matches_the_sequential_model() {
        let (p, r, v) = cloud(300, 7);
        let dx = 0.1;
        for trails in [None, Some(Trails::default())] {
            let o = ParticlesOptions {
                trails,
                ..Default::default()
            };
            let parts = Particles {
                positions: &p,
                radii: Some(&r),
                velocities: Some(&v),
            };
            let (grid, report) = particles_to_level_set::<f32>(&parts, dx, &o).unwrap();
            let bg = grid.tree.background();
            let w = bg as f64 / dx;
            let (spheres, want) = spheres(&parts, dx, w, &o).unwrap();
            assert_eq!(report, want);
            assert!(
                report.too_small > 10 && report.rasterized > 100,
                "{report:?}"
            );
            let m = model(&spheres, dx, w, bg);
            let mut active = 0;
            for (&c, &(v, on)) in &m {
                let (gv, gon) = grid.tree.probe_value(c);
                assert_eq!((gv.to_bits(), gon), (v.to_bits(), on), "at {c:?}");
                active += on as u64;
            }
            assert_eq!(grid.tree.active_voxel_count(), active);
            assert!(active > 10_000);
            assert_eq!(
                grid.metadata.get("class").and_then(|v| v.as_str()),
                Some("level set")
            );
        }
    }

    #[test]
    fn one_radius_and_its_limits() {
        let (p, _, _) = cloud(50, 3);
        let parts = Particles {
            positions: &p,
            ..Default::default()
        };
        let o = |radius| ParticlesOptions {
            radius,
            ..Default::default()
        };
        let run = |radius| particles_to_level_set::<f64>(&parts, 0.1, &o(radius)).unwrap();
        let (g, r) = run(0.14);
        assert_eq!((r.too_small, r.rasterized), (50, 0));
        assert!(g.tree.is_empty());
        let (_, r) = run(10.01);
        assert_eq!((r.too_large, r.rasterized), (50, 0));
        let (g, r) = run(0.6);
        assert_eq!((r.rasterized, r.too_small, r.too_large), (50, 0, 0));
        assert!(g.tree.active_voxel_count() > 1000);
        // Deep inside every sphere: -background.
        let c = (p[0] / 0.1).round();
        let c = Coord::new(c.x as i32, c.y as i32, c.z as i32);
        assert_eq!(g.tree.probe_value(c), (-0.30000000000000004, false));
    }

    #[test]
    fn large_spheres_prune_to_inside_tiles() {
        let p = [Vec3::ZERO];
        let parts = Particles {
            positions: &p,
            ..Default::default()
        };
        let o = ParticlesOptions {
            radius: 40.0,
            ..Default::default()
        };
        let (g, _) = particles_to_level_set::<f32>(&parts, 1.0, &o).unwrap();
        assert_eq!(g.tree.probe_value(Coord::new(0, 0, 0)), (-3.0, false));
        assert!(
            g.tree
                .leaves()
                .all(|l| l.value_mask_words().iter().any(|&w| w != 0))
        );
        let sphere = super::super::level_set_sphere::<f32>(40.0, [0.0; 3], 1.0, 3.0).unwrap();
        assert_eq!(
            g.tree.active_voxel_count(),
            sphere.tree.active_voxel_count()
        );
    }

    #[test]
    fn trails_at_rest_are_one_sphere() {
        let mut out = Vec::new();
        trail(DVec3::ONE, 3.0, DVec3::ZERO, 1.5, 1.0, &mut out);
        assert_eq!(
            out,
            [Sphere {
                p: DVec3::ONE,
                r: 3.0
            }]
        );
        out.clear();
        trail(
            DVec3::ZERO,
            3.0,
            DVec3::new(10.0, 0.0, 0.0),
            1.5,
            1.0,
            &mut out,
        );
        assert!(out.len() > 4);
        assert!(
            out.windows(2)
                .all(|w| w[1].r < w[0].r && w[1].p.x < w[0].p.x)
        );
        assert!(out.last().unwrap().p.x >= -10.0 && out.last().unwrap().r >= 1.5);
    }

    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        let (p, r, v) = cloud(1000, 11);
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let parts = Particles {
                    positions: &p,
                    radii: Some(&r),
                    velocities: Some(&v),
                };
                let o = ParticlesOptions {
                    trails: Some(Trails::default()),
                    ..Default::default()
                };
                particles_to_level_set::<f32>(&parts, 0.08, &o).unwrap()
            })
        };
        let ((a, ra), (b, rb)) = (run(1), run(2));
        let bits = |g: &Grid<f32>| {
            g.tree
                .iter_value_all()
                .map(|v| (v.coord, v.level, v.value.to_bits(), v.active))
                .collect::<Vec<_>>()
        };
        assert_eq!(ra, rb);
        assert!(a.tree == b.tree && bits(&a) == bits(&b));
        assert!(a.tree.active_voxel_count() > 100_000);
    }

    #[test]
    fn bad_input_is_named() {
        let p = [Vec3::ZERO, Vec3::ONE];
        let r = [1.0f32, 2.0];
        let ok = Particles {
            positions: &p,
            radii: Some(&r),
            velocities: None,
        };
        let o = ParticlesOptions::default();
        let err = |parts: &Particles<'_>, dx, o: &ParticlesOptions| {
            particles_to_level_set::<f32>(parts, dx, o).err().unwrap()
        };
        assert_eq!(err(&ok, 0.0, &o), ParticleError::VoxelSize(0.0));
        assert!(matches!(
            err(&ok, f64::NAN, &o),
            ParticleError::VoxelSize(_)
        ));
        let short = Particles {
            radii: Some(&r[..1]),
            ..ok
        };
        assert_eq!(
            err(&short, 1.0, &o),
            ParticleError::Length {
                array: "radii",
                len: 1,
                expected: 2
            }
        );
        let neg = [1.0, -1.0];
        let bad = Particles {
            radii: Some(&neg),
            ..ok
        };
        assert_eq!(
            err(&bad, 1.0, &o),
            ParticleError::Radius {
                index: 1,
                radius: -1.0
            }
        );
        let nan = [Vec3::ZERO, Vec3::new(0.0, f32::NAN, 0.0)];
        let bad = Particles {
            positions: &nan,
            ..ok
        };
        assert_eq!(err(&bad, 1.0, &o), ParticleError::Position { index: 1 });
        let trails = ParticlesOptions {
            trails: Some(Trails::default()),
            ..o
        };
        assert_eq!(err(&ok, 1.0, &trails), ParticleError::NoVelocities);
        let bad = Particles {
            velocities: Some(&nan),
            ..ok
        };
        assert_eq!(
            err(&bad, 1.0, &trails),
            ParticleError::Velocity { index: 1 }
        );
        let far = [Vec3::ZERO, Vec3::splat(2e9)];
        let bad = Particles {
            positions: &far,
            ..ok
        };
        assert_eq!(err(&bad, 1.0, &o), ParticleError::OutOfRange { index: 1 });
        for o in [
            ParticlesOptions {
                half_width: 1.0,
                ..o
            },
            ParticlesOptions {
                radius_scale: 0.0,
                ..o
            },
            ParticlesOptions {
                max_radius: 1.0,
                ..o
            },
            ParticlesOptions {
                min_radius: 0.0,
                ..trails
            },
            ParticlesOptions {
                trails: Some(Trails {
                    delta: 0.0,
                    velocity_scale: 1.0,
                }),
                ..o
            },
        ] {
            let e = err(&ok, 1.0, &o);
            assert!(!e.to_string().is_empty());
        }
        // No particles: an empty level set.
        let (g, r) = particles_to_level_set::<f32>(&Particles::default(), 0.5, &o).unwrap();
        assert!(g.tree.is_empty());
        assert_eq!((r, g.tree.background()), (ParticleReport::default(), 1.5));
    }
}

//! Fast sweeping (OpenVDB's `tools::FastSweeping`): signed distance fields computed from
//! a fog volume or an approximate level set by a sparse first-order Godunov solve of
//! the eikonal equation `|grad phi| = 1`, with the extension of a scalar or vector field
//! off the surface, the dilation of a narrow band and the extension of a level set into
//! a mask.
//!
//! The numerics are OpenVDB 10.0.1's, in the value type:
//! - **Seeding.** An active voxel with a face neighbour on the other side of the
//!   isovalue (`value < iso` differs) is a boundary voxel and keeps a fixed distance:
//!   0 if it lies on the isovalue (within `math::Tolerance`), otherwise
//!   `h / sqrt(sum 1/d_axis^2)`, `d_axis` the smaller of the two linear-interpolation
//!   distances to the crossings along each axis. Every other voxel starts "unknown"
//!   (`±max`). For a fog volume the inside (values above the isovalue) is negative,
//!   for a level set the outside (above) is positive. Active tiles of a fog volume are
//!   voxelized; a level set must have none.
//! - **Sweeping.** One iteration is 8 Gauss-Seidel sweeps: along each of the diagonal
//!   orders `x+y+z`, `x+y-z`, `x-y+z`, `x-y-z`, forward then backward. A voxel takes the
//!   smallest Godunov solution from its closest axial neighbours (one, two, then three
//!   of them) when it is smaller than its value. Neighbours of 1000 or more (world units)
//!   count as unknown, as in OpenVDB.
//! - **Finishing.** Voxels never reached become the extreme values found, and the
//!   background and inactive values become those extremes by sign (OpenVDB's
//!   `changeAsymmetricLevelSetBackground`).
//!
//! OpenVDB processes each sweep slice by slice (all voxels of one `x+y+z` at once, in
//! parallel). Voxels in a slice depend only on the two neighbouring slices, so any order
//! in which every voxel comes after its upwind face neighbours and before its downwind
//! ones gives the same values: here leaves go diagonal by diagonal (leaves of one
//! diagonal in parallel: they share no face), voxels in a leaf in the sweep's
//! lexicographic order. The result is OpenVDB's, and the same at every thread count.
//!
//! Beyond OpenVDB: a convergence tolerance ([`SweepOptions::tolerance`]) stops the
//! iterations once the largest change of a whole iteration falls below it.
//!
//! Differences from OpenVDB 10.0.1, on purpose:
//! - The extension callback gets world positions (the input's transform) and the
//!   extension grid has the input's transform; 10.0.1 uses the identity transform of the
//!   new extension grid, so its callback sees index positions.
//! - [`fog_to_sdf`] marks its output as a level set (`class`); OpenVDB keeps the fog's
//!   class.
//! - [`mask_sdf`] uses the active topology of any mask grid; OpenVDB turns a level-set
//!   mask into its interior first. With `ignore_active_tiles` the mask's tiles are left
//!   out.
//! - Errors instead of OpenVDB's exceptions or unsolved grids: no voxel at the isovalue,
//!   nothing to solve, zero iterations, tiles in a level set, voxels not cubes.

use std::collections::HashMap;
use std::marker::PhantomData;

use glam::{DVec3, Vec3};
use rayon::prelude::*;

use crate::math::Coord;
use crate::math::operators::Neighbours;
use crate::tree::{Grid, Leaf, Node, RootSlot, Tree543, Value, ValueMask};

use super::change_background::change_level_set_background;
use super::halo::Halo;
use super::level_set::LevelSetValue;
use super::morphology::{NearestNeighbors, TilePolicy, dilate_active_values};
use super::topology::topology_union;

/// A leaf's values.
type Buffer<V> = [V; 512];
/// A leaf's voxel mask words (word `x` holds the `y, z` plane at `x`).
type Words = [u64; 8];

/// The value types fast sweeping solves in: `f32` and `f64`.
pub trait SweepValue: LevelSetValue + ExtValue<Self> {
    /// The largest finite value, OpenVDB's "unknown" distance.
    const MAX: Self;
}

impl SweepValue for f32 {
    const MAX: f32 = f32::MAX;
}

impl SweepValue for f64 {
    const MAX: f64 = f64::MAX;
}

/// A field that can be extended off the surface of a `T` grid: `T` itself, or `Vec3`.
/// The arithmetic is OpenVDB's: products with distances in `T`, then converted to the
/// field's type.
pub trait ExtValue<T>: Value {
    /// Zero.
    fn zero() -> Self;
    /// `w * v`.
    fn scaled(w: T, v: Self) -> Self;
    /// `self + o`, in the field's type.
    fn plus(self, o: Self) -> Self;
    /// `w * (a * va + b * vb)`.
    fn combine2(w: T, a: T, va: Self, b: T, vb: Self) -> Self;
    /// `w * (a * va + b * vb + c * vc)`.
    #[allow(clippy::too_many_arguments)]
    fn combine3(w: T, a: T, va: Self, b: T, vb: Self, c: T, vc: Self) -> Self;
}

macro_rules! scalar_ext {
    ($t:ty) => {
        impl ExtValue<$t> for $t {
            #[inline(always)]
            fn zero() -> Self {
                0.0
            }
            #[inline(always)]
            fn scaled(w: $t, v: Self) -> Self {
                w * v
            }
            #[inline(always)]
            fn plus(self, o: Self) -> Self {
                self + o
            }
            #[inline(always)]
            fn combine2(w: $t, a: $t, va: Self, b: $t, vb: Self) -> Self {
                w * (a * va + b * vb)
            }
            #[inline(always)]
            fn combine3(w: $t, a: $t, va: Self, b: $t, vb: Self, c: $t, vc: Self) -> Self {
                w * (a * va + b * vb + c * vc)
            }
        }
    };
}

scalar_ext!(f32);
scalar_ext!(f64);

impl<T: SweepValue> ExtValue<T> for Vec3 {
    #[inline(always)]
    fn zero() -> Self {
        Vec3::ZERO
    }
    #[inline(always)]
    fn scaled(w: T, v: Self) -> Self {
        let f = |x: f32| (w * T::from_f32(x)).to_f64() as f32;
        Vec3::new(f(v.x), f(v.y), f(v.z))
    }
    #[inline(always)]
    fn plus(self, o: Self) -> Self {
        self + o
    }
    #[inline(always)]
    fn combine2(w: T, a: T, va: Self, b: T, vb: Self) -> Self {
        let f = |x: f32, y: f32| (w * (a * T::from_f32(x) + b * T::from_f32(y))).to_f64() as f32;
        Vec3::new(f(va.x, vb.x), f(va.y, vb.y), f(va.z, vb.z))
    }
    #[inline(always)]
    fn combine3(w: T, a: T, va: Self, b: T, vb: Self, c: T, vc: Self) -> Self {
        let f = |x: f32, y: f32, z: f32| {
            (w * (a * T::from_f32(x) + b * T::from_f32(y) + c * T::from_f32(z))).to_f64() as f32
        };
        Vec3::new(
            f(va.x, vb.x, vc.x),
            f(va.y, vb.y, vc.y),
            f(va.z, vb.z, vc.z),
        )
    }
}

/// What the input grid holds.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum SweepInput {
    /// A signed distance field (level set): above the isovalue is outside, positive.
    Sdf,
    /// A fog volume (any scalar field): above the isovalue is inside, negative.
    Fog,
}

/// Which side of the surface a dilation grows (OpenVDB's `FastSweepingDomain`).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum SweepDomain {
    /// Both sides (`SWEEP_ALL`).
    All,
    /// Only outside, the positive side (`SWEEP_GREATER_THAN_ISOVALUE`).
    GreaterThanIsovalue,
    /// Only inside, the negative side (`SWEEP_LESS_THAN_ISOVALUE`).
    LessThanIsovalue,
}

/// How many iterations to sweep; the default is OpenVDB's (1 iteration, no tolerance).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct SweepOptions {
    /// Iterations of 8 sweeps each (OpenVDB's `nIter`): at least 1.
    pub iterations: u32,
    /// Beyond OpenVDB: stop early once an iteration changes no value by `tolerance`
    /// (world units) or more; 0 sweeps all `iterations`.
    pub tolerance: f64,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            iterations: 1,
            tolerance: 0.0,
        }
    }
}

/// What a sweep did.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct SweepReport {
    /// Iterations done (fewer than asked when the tolerance was met).
    pub iterations: u32,
    /// The largest change of a value in the last iteration (world units; the change
    /// from "unknown" counts as `max`).
    pub max_change: f64,
}

/// Why fast sweeping cannot run.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum SweepError {
    /// No active voxel has a face neighbour across the isovalue.
    NoBoundary,
    /// Every active voxel is on the boundary: nothing to solve for.
    NothingToSolve,
    /// Zero iterations.
    ZeroIterations,
    /// The tolerance is negative or not finite.
    BadTolerance,
    /// A signed distance field with active tiles.
    ActiveTiles,
    /// The transform scales the axes differently.
    NonUniformVoxels,
    /// The mask's transform differs from the grid's.
    MaskNotAligned,
    /// The result has no negative or no non-negative value, so no level-set background.
    OneSided,
}

impl std::fmt::Display for SweepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = match self {
            SweepError::NoBoundary => "no active voxel lies next to the isovalue",
            SweepError::NothingToSolve => {
                "every active voxel lies on the isovalue: nothing to solve"
            }
            SweepError::ZeroIterations => "fast sweeping needs at least one iteration",
            SweepError::BadTolerance => "the tolerance must be finite and not negative",
            SweepError::ActiveTiles => "a signed distance field must not have active tiles",
            SweepError::NonUniformVoxels => "fast sweeping needs uniform voxels",
            SweepError::MaskNotAligned => "the mask's transform differs from the grid's",
            SweepError::OneSided => "the result has values of one sign only",
        };
        f.write_str(s)
    }
}

impl std::error::Error for SweepError {}

/// An extension callback: the field's value at a world position on the surface.
pub type ExtFn<'f, E> = dyn Fn(DVec3) -> E + Sync + 'f;

/// The field being extended, per leaf, with its background.
struct Ext<E> {
    background: E,
    values: Vec<Buffer<E>>,
}

/// A fast-sweeping solve of one grid (OpenVDB's `FastSweeping`), set up by one of the
/// `init_*` constructors, then [`FastSweeping::sweep`]-ed.
pub struct FastSweeping<T: SweepValue, E: ExtValue<T> = T> {
    grid: Grid<T>,
    ext: Option<Ext<E>>,
    /// Every leaf of the tree after voxelization, in tree order.
    origins: Vec<Coord>,
    values: Vec<Buffer<T>>,
    /// The active voxels of each leaf.
    active: Vec<Words>,
    /// The voxels to solve for (active, not on the boundary).
    sweep: Vec<Words>,
    /// The face-neighbour leaves (-x, +x, -y, +y, -z, +z), `NONE` if none.
    neighbours: Vec<[u32; 6]>,
    sweeping: u64,
    boundary: u64,
    is_sdf: bool,
}

const NONE: u32 = u32::MAX;

/// The face offsets in OpenVDB's order.
const OFFSETS: [[i32; 3]; 6] = [
    [-1, 0, 0],
    [1, 0, 0],
    [0, -1, 0],
    [0, 1, 0],
    [0, 0, -1],
    [0, 0, 1],
];

fn words_of<L: Leaf>(leaf: &L) -> Words {
    leaf.value_mask_words().try_into().expect("8 mask words")
}

fn count(words: &Words) -> u64 {
    words.iter().map(|w| w.count_ones() as u64).sum()
}

/// Whether `tree` has active tiles.
fn has_active_tiles<T: Value>(tree: &Tree543<T>) -> bool {
    let in_leaves: u64 = tree.leaves().map(|l| count(&words_of(l))).sum();
    in_leaves != tree.active_voxel_count()
}

/// Rewrites every tile value (root, upper and lower nodes) by `f`.
fn map_tiles<T: Value>(tree: &mut Tree543<T>, f: impl Fn(T) -> T) {
    for (_, slot) in tree.root_mut().entries_mut() {
        match slot {
            RootSlot::Tile { value, .. } => *value = f(*value),
            RootSlot::Child(upper) => {
                for i in 0..crate::tree::Upper::<T>::SIZE {
                    if !upper.child_mask().is_on(i) {
                        let (v, on) = upper.tile(i);
                        upper.set_tile(i, f(v), on);
                    }
                }
                for lower in upper.children_mut() {
                    for i in 0..crate::tree::Lower::<T>::SIZE {
                        if !lower.child_mask().is_on(i) {
                            let (v, on) = lower.tile(i);
                            lower.set_tile(i, f(v), on);
                        }
                    }
                }
            }
        }
    }
}

/// The leaf-local coordinates of offset `i`.
#[inline(always)]
fn local(i: usize) -> (i32, i32, i32) {
    ((i >> 6) as i32, ((i >> 3) & 7) as i32, (i & 7) as i32)
}

impl<T: SweepValue, E: ExtValue<T>> FastSweeping<T, E> {
    /// Seeds a solve from a fog volume or a level set at `isovalue` (OpenVDB's
    /// `initSdf`).
    pub fn init_sdf(grid: &Grid<T>, isovalue: T, input: SweepInput) -> Result<Self, SweepError> {
        Self::init(grid, isovalue, input, None)
    }

    /// Seeds a solve that also extends the field `f` (world positions) off the surface,
    /// `background` elsewhere (OpenVDB's `initExt` with `SWEEP_ALL`).
    pub fn init_ext(
        grid: &Grid<T>,
        isovalue: T,
        input: SweepInput,
        background: E,
        f: &ExtFn<'_, E>,
    ) -> Result<Self, SweepError> {
        Self::init(grid, isovalue, input, Some((background, f)))
    }

    fn init(
        grid: &Grid<T>,
        iso: T,
        input: SweepInput,
        ext: Option<(E, &ExtFn<'_, E>)>,
    ) -> Result<Self, SweepError> {
        let h = uniform_voxel(grid)?;
        let tiles = has_active_tiles(&grid.tree);
        let is_sdf = input == SweepInput::Sdf;
        if is_sdf && tiles {
            return Err(SweepError::ActiveTiles);
        }
        let zero = T::default();
        let sign = if is_sdf {
            T::from_f64(1.0)
        } else {
            T::from_f64(-1.0)
        };
        let above = sign * T::MAX;
        let h = sign * h;
        let tol = T::from_f64(T::TOLERANCE);
        let xform = grid.transform;
        let ext_bg = ext.map(|(bg, _)| bg);
        // Per leaf: the seeded values, the voxels to solve for, and the seeded field.
        type Seed<T, E> = (Buffer<T>, Words, Option<Buffer<E>>);
        let seeds: Vec<Seed<T, E>> = grid
            .tree
            .par_leaves()
            .map_init(
                || (grid.tree.read_accessor(), Halo::<T>::new(1)),
                |(acc, halo), leaf| {
                    let active = words_of(leaf);
                    let mut sweep = active;
                    let mut buf: Buffer<T> = [zero; 512];
                    let mut ebuf = ext_bg.map(|bg| [bg; 512]);
                    halo.load_faces(acc, leaf.origin());
                    for (i, out) in buf.iter_mut().enumerate() {
                        let s = halo.at(i);
                        let value = s.at(0, 0, 0);
                        let unknown = if value > iso { above } else { zero - above };
                        *out = unknown;
                        if active[i >> 6] >> (i & 63) & 1 == 0 {
                            continue;
                        }
                        let nb = OFFSETS.map(|o| s.at(o[0], o[1], o[2]));
                        let less = value < iso;
                        let crossing = nb.map(|v| less ^ (v < iso));
                        if !crossing.iter().any(|&c| c) {
                            continue;
                        }
                        sweep[i >> 6] &= !(1u64 << (i & 63));
                        let (x, y, z) = local(i);
                        let ijk = leaf.origin().offset(x, y, z);
                        let delta = value - iso;
                        // OpenVDB's isApproxZero, written as it is (NaN counts as zero).
                        #[allow(clippy::neg_cmp_op_on_partial_ord)]
                        let on_surface = !(delta > tol) && !(delta < zero - tol);
                        if on_surface {
                            *out = zero;
                            if let (Some(e), Some((_, f))) = (ebuf.as_mut(), ext) {
                                e[i] = f(xform.coord_to_world(ijk));
                            }
                            continue;
                        }
                        let mut sum = zero;
                        let mut esum = E::zero();
                        let mut n = 0usize;
                        for k in 0..3 {
                            let mut d = T::MAX;
                            if crossing[2 * k] {
                                d = (delta / (value - nb[2 * k])).abs();
                                n = 2 * k;
                            }
                            if crossing[2 * k + 1] {
                                let d2 = (delta / (value - nb[2 * k + 1])).abs();
                                if d2 < d {
                                    d = d2;
                                    n = 2 * k + 1;
                                }
                            }
                            if d < T::MAX {
                                let d2 = T::from_f64(1.0) / (d * d);
                                sum = sum + d2;
                                if let Some((_, f)) = ext {
                                    let o = OFFSETS[n];
                                    let c = |a: i32, b: i32| {
                                        (T::from_f64(a as f64) + d * T::from_f64(b as f64)).to_f64()
                                    };
                                    let p =
                                        DVec3::new(c(ijk.x, o[0]), c(ijk.y, o[1]), c(ijk.z, o[2]));
                                    esum = esum.plus(E::scaled(d2, f(xform.index_to_world(p))));
                                }
                            }
                        }
                        if let Some(e) = ebuf.as_mut() {
                            e[i] = E::scaled(T::from_f64(1.0) / sum, esum);
                        }
                        let r = sum.sqrt();
                        *out = if value > iso { h / r } else { zero - h / r };
                    }
                    (buf, sweep, ebuf)
                },
            )
            .collect();
        let mut out = grid.clone();
        if !is_sdf {
            out.metadata.insert("class", "level set".to_owned());
        }
        let tree = &mut out.tree;
        tree.par_leaves_mut()
            .zip(seeds.par_iter())
            .for_each(|(leaf, (buf, _, _))| {
                leaf.values_slice_mut()
                    .expect("float leaves hold their values")
                    .copy_from_slice(buf);
            });
        map_tiles(tree, |v| if v > iso { above } else { zero - above });
        tree.root_mut().set_background_only(T::MAX);
        let seeded: HashMap<Coord, usize> = grid
            .tree
            .leaves()
            .enumerate()
            .map(|(n, l)| (l.origin(), n))
            .collect();
        if tiles {
            tree.voxelize_active_tiles();
        }
        let mut sweep = Vec::new();
        let mut ext_values = Vec::new();
        for leaf in tree.leaves() {
            match seeded.get(&leaf.origin()) {
                Some(&n) => {
                    sweep.push(seeds[n].1);
                    if let Some(e) = seeds[n].2 {
                        ext_values.push(e);
                    }
                }
                None => {
                    // A voxelized tile: every voxel to solve for.
                    sweep.push(words_of(leaf));
                    if let Some(bg) = ext_bg {
                        ext_values.push([bg; 512]);
                    }
                }
            }
        }
        let ext = ext_bg.map(|background| Ext {
            background,
            values: ext_values,
        });
        Ok(Self::assemble(out, sweep, ext, is_sdf))
    }

    /// Gathers the leaves of `grid`, with the voxels `sweep` to solve for.
    fn assemble(grid: Grid<T>, sweep: Vec<Words>, ext: Option<Ext<E>>, is_sdf: bool) -> Self {
        let origins: Vec<Coord> = grid.tree.leaves().map(|l| l.origin()).collect();
        let values: Vec<Buffer<T>> = grid
            .tree
            .par_leaves()
            .map(|l| {
                l.values_slice()
                    .expect("float leaves hold their values")
                    .try_into()
                    .expect("512 values")
            })
            .collect();
        let active: Vec<Words> = grid.tree.leaves().map(words_of).collect();
        let index: HashMap<Coord, u32> = origins
            .iter()
            .enumerate()
            .map(|(n, &o)| (o, n as u32))
            .collect();
        let neighbours = origins
            .par_iter()
            .map(|o| {
                OFFSETS.map(|d| {
                    let c = o.offset(d[0] * 8, d[1] * 8, d[2] * 8);
                    index.get(&c).copied().unwrap_or(NONE)
                })
            })
            .collect();
        let sweeping = sweep.iter().map(count).sum::<u64>();
        let total = active.iter().map(count).sum::<u64>();
        FastSweeping {
            grid,
            ext,
            origins,
            values,
            active,
            sweep,
            neighbours,
            sweeping,
            boundary: total - sweeping,
            is_sdf,
        }
    }

    /// The number of voxels to solve for (OpenVDB's `sweepingVoxelCount`).
    pub fn sweeping_voxel_count(&self) -> u64 {
        self.sweeping
    }

    /// The number of boundary voxels, which keep their values (`boundaryVoxelCount`).
    pub fn boundary_voxel_count(&self) -> u64 {
        self.boundary
    }

    /// Whether the input was a signed distance field (OpenVDB's `isInputSdf`).
    pub fn is_input_sdf(&self) -> bool {
        self.is_sdf
    }

    /// Sweeps `options.iterations` times 8 sweeps (or until the tolerance is met), then
    /// finishes the field (OpenVDB's `sweep(nIter, finalize = true)`), calling
    /// `after_each` with the number of iterations done after each.
    pub fn sweep(
        &mut self,
        options: SweepOptions,
        after_each: &mut dyn FnMut(u32),
    ) -> Result<SweepReport, SweepError> {
        if options.iterations == 0 {
            return Err(SweepError::ZeroIterations);
        }
        if !(options.tolerance.is_finite() && options.tolerance >= 0.0) {
            return Err(SweepError::BadTolerance);
        }
        if self.boundary == 0 {
            return Err(SweepError::NoBoundary);
        }
        if self.sweeping == 0 {
            return Err(SweepError::NothingToSolve);
        }
        let h = uniform_voxel(&self.grid)?;
        let orders: Vec<Vec<Vec<u32>>> = (0..4).map(|k| self.diagonals(k)).collect();
        let mut report = SweepReport {
            iterations: 0,
            max_change: 0.0,
        };
        for it in 0..options.iterations {
            let mut change = 0.0f64;
            for (k, order) in orders.iter().enumerate() {
                for forward in [true, false] {
                    change = change.max(self.sweep_once(k, forward, order, h));
                }
            }
            report = SweepReport {
                iterations: it + 1,
                max_change: change,
            };
            after_each(it + 1);
            if options.tolerance > 0.0 && change < options.tolerance {
                break;
            }
        }
        self.finish()?;
        Ok(report)
    }

    /// The leaves with voxels to solve for, grouped by their diagonal in sweep order
    /// `k` (`x+y+z`, `x+y-z`, `x-y+z`, `x-y-z`), diagonals ascending.
    fn diagonals(&self, k: usize) -> Vec<Vec<u32>> {
        let (sy, sz) = signs(k);
        let mut keyed: Vec<(i32, u32)> = self
            .sweep
            .iter()
            .enumerate()
            .filter(|(_, w)| w.iter().any(|&x| x != 0))
            .map(|(n, _)| {
                let o = self.origins[n];
                ((o.x + sy * o.y + sz * o.z) >> 3, n as u32)
            })
            .collect();
        keyed.sort_unstable();
        let mut out: Vec<Vec<u32>> = Vec::new();
        let mut last = None;
        for (key, n) in keyed {
            if last != Some(key) {
                out.push(Vec::new());
                last = Some(key);
            }
            out.last_mut().expect("a group").push(n);
        }
        out
    }

    /// One sweep in order `k`, forward or backward; returns the largest change.
    fn sweep_once(&mut self, k: usize, forward: bool, order: &[Vec<u32>], h: T) -> f64 {
        let values = Shared::new(&mut self.values);
        let ext = self
            .ext
            .as_mut()
            .map(|e| (e.background, Shared::new(&mut e.values)));
        let ctx = Sweep {
            values,
            ext,
            sweep: &self.sweep,
            neighbours: &self.neighbours,
            h,
            sqrt2h: T::from_f64(2.0).sqrt() * h,
            signs: signs(k),
            forward,
        };
        let mut change = 0.0f64;
        let mut each = |group: &Vec<u32>| {
            let c = group
                .par_iter()
                .map(|&n| ctx.leaf(n as usize))
                .reduce(|| 0.0, f64::max);
            change = change.max(c);
        };
        if forward {
            order.iter().for_each(&mut each);
        } else {
            order.iter().rev().for_each(&mut each);
        }
        change
    }

    /// Writes the values back: unreached voxels become the extremes, the background and
    /// inactive values the extremes by sign.
    fn finish(&mut self) -> Result<(), SweepError> {
        let (min, max) = self
            .values
            .par_iter()
            .zip(self.active.par_iter())
            .map(|(buf, words)| {
                let (mut lo, mut hi) = (T::MAX, T::default() - T::MAX);
                for (i, &v) in buf.iter().enumerate() {
                    if words[i >> 6] >> (i & 63) & 1 == 0 {
                        continue;
                    }
                    if v < lo && v != T::default() - T::MAX {
                        lo = v;
                    }
                    if v > hi && v != T::MAX {
                        hi = v;
                    }
                }
                (lo, hi)
            })
            .reduce(
                || (T::MAX, T::default() - T::MAX),
                |a, b| {
                    (
                        if b.0 < a.0 { b.0 } else { a.0 },
                        if b.1 > a.1 { b.1 } else { a.1 },
                    )
                },
            );
        let values = &self.values;
        let active = &self.active;
        self.grid
            .tree
            .par_leaves_mut()
            .enumerate()
            .for_each(|(n, leaf)| {
                let out = leaf
                    .values_slice_mut()
                    .expect("float leaves hold their values");
                for (i, (o, &v)) in out.iter_mut().zip(values[n].iter()).enumerate() {
                    let on = active[n][i >> 6] >> (i & 63) & 1 != 0;
                    *o = if on && v == T::default() - T::MAX {
                        min
                    } else if on && v == T::MAX {
                        max
                    } else {
                        v
                    };
                }
            });
        change_level_set_background(&mut self.grid.tree, max, min).map_err(|_| SweepError::OneSided)
    }

    /// The signed distance field (after [`FastSweeping::sweep`]).
    pub fn into_sdf(self) -> Grid<T> {
        self.grid
    }

    /// The signed distance field and the extended field (after [`FastSweeping::sweep`]
    /// of a solve set up by [`FastSweeping::init_ext`]): the field is active where the
    /// distance field is, `background` where never reached and off the band.
    pub fn into_sdf_and_ext(self) -> (Grid<T>, Option<Grid<E>>) {
        let Some(ext) = self.ext else {
            return (self.grid, None);
        };
        let mut tree = Tree543::<E>::new(ext.background);
        for &o in &self.origins {
            tree.touch_leaf(o);
        }
        let index: HashMap<Coord, usize> = self
            .origins
            .iter()
            .enumerate()
            .map(|(n, &o)| (o, n))
            .collect();
        let (values, active) = (&ext.values, &self.active);
        tree.par_leaves_mut().for_each(|leaf| {
            let n = index[&leaf.origin()];
            leaf.value_mask_words_mut().copy_from_slice(&active[n]);
            for (i, &v) in values[n].iter().enumerate() {
                leaf.set_value_at(i, v);
            }
        });
        let mut out = Grid::new(ext.background);
        out.tree = tree;
        out.transform = self.grid.transform;
        (self.grid, Some(out))
    }
}

impl<T: SweepValue> FastSweeping<T, T> {
    /// Seeds the dilation of the level set `grid` by `dilation` voxels of `nn`
    /// neighbours (OpenVDB's `initDilate`): the band's voxels with `|value| <
    /// background` are the boundary; the new voxels and the others are solved for, on
    /// the sides `domain` names.
    pub fn init_dilate(
        grid: &Grid<T>,
        dilation: u32,
        nn: NearestNeighbors,
        domain: SweepDomain,
    ) -> Result<Self, SweepError> {
        uniform_voxel(grid)?;
        if has_active_tiles(&grid.tree) {
            return Err(SweepError::ActiveTiles);
        }
        let zero = T::default();
        let background = grid.tree.background();
        let mut out = grid.clone();
        unknown_background(&mut out.tree);
        dilate_active_values(&mut out.tree, dilation, nn, TilePolicy::IgnoreTiles);
        let input = &grid.tree;
        let sweep: Vec<Words> = out
            .tree
            .par_leaves_mut()
            .map_init(
                || input.read_accessor(),
                |acc, leaf| {
                    let mut sweep = words_of(leaf);
                    for i in 0..512 {
                        if sweep[i >> 6] >> (i & 63) & 1 == 0 {
                            continue;
                        }
                        let value = leaf.value_at(i);
                        let bit = !(1u64 << (i & 63));
                        if value.abs() < background {
                            sweep[i >> 6] &= bit;
                            continue;
                        }
                        let keep = match domain {
                            SweepDomain::All => true,
                            SweepDomain::GreaterThanIsovalue => value > zero,
                            SweepDomain::LessThanIsovalue => value < zero,
                        };
                        if keep {
                            leaf.set_value_at(i, if value > zero { T::MAX } else { zero - T::MAX });
                            continue;
                        }
                        sweep[i >> 6] &= bit;
                        let (x, y, z) = local(i);
                        let (v, on) = acc.probe_value(leaf.origin().offset(x, y, z));
                        if on {
                            leaf.set_value_at(i, v);
                        } else {
                            leaf.set_active_at(i, false);
                        }
                    }
                    sweep
                },
            )
            .collect();
        Ok(Self::assemble(out, sweep, None, true))
    }

    /// Seeds the extension of the level set `grid` into the active voxels of `mask`
    /// (OpenVDB's `initMask`): the level set's active voxels are the boundary, the
    /// mask's other voxels are solved for. The mask's active tiles count as voxels
    /// unless `ignore_active_tiles`.
    pub fn init_mask<M: Value>(
        grid: &Grid<T>,
        mask: &Grid<M>,
        ignore_active_tiles: bool,
    ) -> Result<Self, SweepError> {
        uniform_voxel(grid)?;
        if grid.transform != mask.transform {
            return Err(SweepError::MaskNotAligned);
        }
        if has_active_tiles(&grid.tree) {
            return Err(SweepError::ActiveTiles);
        }
        let mut topology = Tree543::<ValueMask>::new(ValueMask);
        for leaf in mask.tree.leaves() {
            topology
                .touch_leaf(leaf.origin())
                .value_mask_words_mut()
                .copy_from_slice(leaf.value_mask_words());
        }
        if !ignore_active_tiles {
            for block in mask.tree.root().blocks(Some(crate::tree::ValueFilter::On)) {
                if let crate::tree::Block::Tile(tile) = block {
                    topology
                        .fill(&tile.bbox(), ValueMask, true)
                        .expect("a tile's box lies inside the index space");
                }
            }
            topology.voxelize_active_tiles();
        }
        let mut out = grid.clone();
        unknown_background(&mut out.tree);
        topology_union(&mut out.tree, &topology);
        out.tree.voxelize_active_tiles();
        let sweep: Vec<Words> = out
            .tree
            .par_leaves()
            .map(|leaf| {
                let mut sweep = words_of(leaf);
                for i in 0..512 {
                    if leaf.value_at(i).abs() < T::MAX {
                        sweep[i >> 6] &= !(1u64 << (i & 63));
                    }
                }
                sweep
            })
            .collect();
        Ok(Self::assemble(out, sweep, None, true))
    }
}

/// The inactive values and tiles of a level set made "unknown" by sign.
fn unknown_background<T: SweepValue>(tree: &mut Tree543<T>) {
    change_level_set_background(tree, T::MAX, T::default() - T::MAX)
        .expect("max is positive, -max negative");
}

/// The voxel size, if the voxels are cubes.
fn uniform_voxel<T: SweepValue>(grid: &Grid<T>) -> Result<T, SweepError> {
    if !grid.transform.has_uniform_voxels() {
        return Err(SweepError::NonUniformVoxels);
    }
    Ok(T::from_f64(grid.transform.voxel_size().x))
}

/// The signs of y and z in sweep order `k`.
fn signs(k: usize) -> (i32, i32) {
    match k {
        0 => (1, 1),
        1 => (1, -1),
        2 => (-1, 1),
        _ => (-1, -1),
    }
}

/// Leaf buffers shared by the tasks of one diagonal.
///
/// Each task writes only the leaf it was given and reads only that leaf and its face
/// neighbours, which lie on the two neighbouring diagonals: no task writes a buffer
/// another task reads or writes while the diagonal runs.
struct Shared<'a, V> {
    ptr: *mut Buffer<V>,
    len: usize,
    _buffers: PhantomData<&'a mut [Buffer<V>]>,
}

// SAFETY: `Shared` is a `&mut [Buffer<V>]` whose accesses the sweep partitions by leaf
// (see the type's documentation); `V: Send + Sync` values move between threads freely.
unsafe impl<V: Send + Sync> Sync for Shared<'_, V> {}
// SAFETY: as for `Sync`.
unsafe impl<V: Send + Sync> Send for Shared<'_, V> {}

impl<'a, V> Shared<'a, V> {
    fn new(buffers: &'a mut [Buffer<V>]) -> Self {
        Shared {
            ptr: buffers.as_mut_ptr(),
            len: buffers.len(),
            _buffers: PhantomData,
        }
    }

    /// Leaf `n`'s buffer, to read.
    ///
    /// # Safety
    /// No task may write leaf `n` while the reference lives.
    unsafe fn get(&self, n: usize) -> &Buffer<V> {
        assert!(n < self.len);
        // SAFETY: `n` is in bounds, and the caller guarantees no concurrent writer.
        unsafe { &*self.ptr.add(n) }
    }

    /// Leaf `n`'s buffer, to write.
    ///
    /// # Safety
    /// No other task may read or write leaf `n` while the reference lives.
    #[allow(clippy::mut_from_ref)]
    unsafe fn get_mut(&self, n: usize) -> &mut Buffer<V> {
        assert!(n < self.len);
        // SAFETY: `n` is in bounds, and the caller guarantees exclusive access.
        unsafe { &mut *self.ptr.add(n) }
    }
}

/// One sweep's constants.
struct Sweep<'a, T: SweepValue, E> {
    values: Shared<'a, T>,
    ext: Option<(E, Shared<'a, E>)>,
    sweep: &'a [Words],
    neighbours: &'a [[u32; 6]],
    h: T,
    sqrt2h: T,
    signs: (i32, i32),
    forward: bool,
}

/// Side of the padded block: a leaf with one voxel on every side.
const P: usize = 10;

/// The padded-block index of leaf-local `(x, y, z)`, each in `-1..=8`.
#[inline(always)]
fn pad(x: i32, y: i32, z: i32) -> usize {
    (((x + 1) as usize * P) + (y + 1) as usize) * P + (z + 1) as usize
}

/// Padded-block strides of the face offsets, in OpenVDB's order.
const STRIDES: [isize; 6] = [
    -((P * P) as isize),
    (P * P) as isize,
    -(P as isize),
    P as isize,
    -1,
    1,
];

/// Loads leaf `n` and its face neighbours into a padded block, `missing` where there
/// is no neighbour leaf.
fn load<V: Copy>(
    block: &mut [V; P * P * P],
    own: &Buffer<V>,
    faces: [Option<&Buffer<V>>; 6],
    missing: V,
) {
    for x in 0..8 {
        for y in 0..8 {
            let d = pad(x, y, 0);
            let s = ((x as usize) << 6) | ((y as usize) << 3);
            block[d..d + 8].copy_from_slice(&own[s..s + 8]);
        }
    }
    for (f, nb) in faces.iter().enumerate() {
        for a in 0..8 {
            for b in 0..8 {
                // Destination in the halo, source on the neighbour's opposite face.
                let (dst, src) = match f {
                    0 => (pad(-1, a, b), (7, a, b)),
                    1 => (pad(8, a, b), (0, a, b)),
                    2 => (pad(a, -1, b), (a, 7, b)),
                    3 => (pad(a, 8, b), (a, 0, b)),
                    4 => (pad(a, b, -1), (a, b, 7)),
                    _ => (pad(a, b, 8), (a, b, 0)),
                };
                block[dst] = match nb {
                    Some(buf) => {
                        buf[((src.0 as usize) << 6) | ((src.1 as usize) << 3) | src.2 as usize]
                    }
                    None => missing,
                };
            }
        }
    }
}

/// A closest neighbour: its distance and its face index.
#[derive(Clone, Copy)]
struct Nn<T> {
    v: T,
    n: usize,
}

impl<T: SweepValue, E: ExtValue<T>> Sweep<'_, T, E> {
    /// Sweeps the voxels of leaf `n`; returns the largest change.
    fn leaf(&self, n: usize) -> f64 {
        let nbs = self.neighbours[n];
        let mut block = [T::default(); P * P * P];
        // SAFETY: this task is the only one on leaf `n`, whose neighbours lie on other
        // diagonals, which no task writes during this one (see `Shared`).
        unsafe {
            let faces = nbs.map(|m| (m != NONE).then(|| self.values.get(m as usize)));
            load(&mut block, self.values.get(n), faces, T::MAX);
        }
        let mut eblock = self.ext.as_ref().map(|(bg, ext)| {
            let mut b = [*bg; P * P * P];
            // SAFETY: as above.
            unsafe {
                let faces = nbs.map(|m| (m != NONE).then(|| ext.get(m as usize)));
                load(&mut b, ext.get(n), faces, *bg);
            }
            b
        });
        let words = &self.sweep[n];
        let fwd = self.forward;
        let order = |up: bool, i: i32| if up == fwd { i } else { 7 - i };
        let mut change = 0.0f64;
        for xi in 0..8 {
            let x = order(true, xi);
            let word = words[x as usize];
            if word == 0 {
                continue;
            }
            for yi in 0..8 {
                let y = order(self.signs.0 > 0, yi);
                let row = (word >> (y * 8)) & 0xff;
                if row == 0 {
                    continue;
                }
                for zi in 0..8 {
                    let z = order(self.signs.1 > 0, zi);
                    if row >> z & 1 == 0 {
                        continue;
                    }
                    let c = pad(x, y, z);
                    let d = self.update(&mut block, eblock.as_mut(), c);
                    change = change.max(d);
                }
            }
        }
        // SAFETY: this task is the only one on leaf `n` (see `Shared`).
        unsafe {
            let own = self.values.get_mut(n);
            for x in 0..8 {
                for y in 0..8 {
                    let s = pad(x, y, 0);
                    let d = ((x as usize) << 6) | ((y as usize) << 3);
                    own[d..d + 8].copy_from_slice(&block[s..s + 8]);
                }
            }
            if let (Some((_, ext)), Some(eb)) = (self.ext.as_ref(), eblock.as_ref()) {
                let own = ext.get_mut(n);
                for x in 0..8 {
                    for y in 0..8 {
                        let s = pad(x, y, 0);
                        let d = ((x as usize) << 6) | ((y as usize) << 3);
                        own[d..d + 8].copy_from_slice(&eb[s..s + 8]);
                    }
                }
            }
        }
        change
    }

    /// Godunov's update of the voxel at padded index `c` (OpenVDB's
    /// `SweepingKernel::sweep`); returns the change.
    #[inline(always)]
    fn update(
        &self,
        block: &mut [T; P * P * P],
        ext: Option<&mut [E; P * P * P]>,
        c: usize,
    ) -> f64 {
        let zero = T::default();
        let h = self.h;
        let nn = |i: usize| Nn {
            v: block[c.wrapping_add_signed(STRIDES[i])].abs(),
            n: i,
        };
        // std::min: the first unless the second is smaller.
        let min = |a: Nn<T>, b: Nn<T>| if b.v < a.v { b } else { a };
        let (mut d1, mut d2, mut d3) = (min(nn(0), nn(1)), min(nn(2), nn(3)), min(nn(4), nn(5)));
        let thousand = T::from_f64(1000.0);
        if !(d1.v < thousand || d2.v < thousand || d3.v < thousand) {
            return 0.0;
        }
        let value = block[c];
        let sign = if value >= zero {
            T::from_f64(1.0)
        } else {
            T::from_f64(-1.0)
        };
        let abs = value.abs();
        if d2.v < d1.v {
            std::mem::swap(&mut d1, &mut d2);
        }
        if d3.v < d2.v {
            std::mem::swap(&mut d2, &mut d3);
        }
        if d2.v < d1.v {
            std::mem::swap(&mut d1, &mut d2);
        }
        let at = |ext: &[E; P * P * P], d: Nn<T>| ext[c.wrapping_add_signed(STRIDES[d.n])];
        let set = |block: &mut [T; P * P * P], update: T| {
            let new = sign * update;
            block[c] = new;
            (new - value).abs().to_f64()
        };
        // One neighbour.
        let update = d1.v + h;
        if update <= d2.v {
            if update < abs {
                let change = set(block, update);
                if let Some(ext) = ext {
                    ext[c] = at(ext, d1);
                }
                return change;
            }
            return 0.0;
        }
        // Two neighbours.
        if d2.v <= self.sqrt2h + d1.v {
            let diff = d1.v - d2.v;
            let disc = T::from_f64(2.0) * h * h - diff * diff;
            let update = T::from_f64(0.5) * (d1.v + d2.v + disc.sqrt());
            if update > d2.v && update <= d3.v {
                if update < abs {
                    let change = set(block, update);
                    if let Some(ext) = ext {
                        let (a, b) = (d1.v - update, d2.v - update);
                        let w = T::from_f64(1.0) / (a + b);
                        ext[c] = E::combine2(w, a, at(ext, d1), b, at(ext, d2));
                    }
                    return change;
                }
                return 0.0;
            }
        }
        // Three neighbours.
        let d123 = d1.v + d2.v + d3.v;
        let disc =
            d123 * d123 - T::from_f64(3.0) * (d1.v * d1.v + d2.v * d2.v + d3.v * d3.v - h * h);
        if disc >= zero {
            let update = T::from_f64(1.0 / 3.0) * (d123 + disc.sqrt());
            if update < abs {
                let change = set(block, update);
                if let Some(ext) = ext {
                    let (a, b, cc) = (d1.v - update, d2.v - update, d3.v - update);
                    let w = T::from_f64(1.0) / (a + b + cc);
                    ext[c] = E::combine3(w, a, at(ext, d1), b, at(ext, d2), cc, at(ext, d3));
                }
                return change;
            }
        }
        0.0
    }
}

/// Checks the options before any work.
fn check(options: &SweepOptions) -> Result<(), SweepError> {
    if options.iterations == 0 {
        return Err(SweepError::ZeroIterations);
    }
    if !(options.tolerance.is_finite() && options.tolerance >= 0.0) {
        return Err(SweepError::BadTolerance);
    }
    Ok(())
}

/// The signed distance field of the fog volume `grid` at `isovalue` (OpenVDB's
/// `fogToSdf`): negative inside (above the isovalue).
pub fn fog_to_sdf<T: SweepValue>(
    grid: &Grid<T>,
    isovalue: T,
    options: SweepOptions,
) -> Result<(Grid<T>, SweepReport), SweepError> {
    sweep_to_sdf(grid, isovalue, SweepInput::Fog, options)
}

/// The level set `grid` redistanced to its `isovalue` surface (OpenVDB's `sdfToSdf`).
pub fn sdf_to_sdf<T: SweepValue>(
    grid: &Grid<T>,
    isovalue: T,
    options: SweepOptions,
) -> Result<(Grid<T>, SweepReport), SweepError> {
    sweep_to_sdf(grid, isovalue, SweepInput::Sdf, options)
}

/// The distance field of `grid` (a fog or a level set, as `input` says) at `isovalue`.
fn sweep_to_sdf<T: SweepValue>(
    grid: &Grid<T>,
    isovalue: T,
    input: SweepInput,
    options: SweepOptions,
) -> Result<(Grid<T>, SweepReport), SweepError> {
    check(&options)?;
    let mut fs = FastSweeping::<T>::init_sdf(grid, isovalue, input)?;
    let report = fs.sweep(options, &mut |_| {})?;
    Ok((fs.into_sdf(), report))
}

/// The distance field and the field `f` (world positions, read on the surface) extended
/// off the `isovalue` surface of `grid` (OpenVDB's `fogToSdfAndExt` / `sdfToSdfAndExt`
/// with `SWEEP_ALL`). `f` is called from several threads.
pub fn sdf_and_ext<T: SweepValue, E: ExtValue<T>>(
    grid: &Grid<T>,
    input: SweepInput,
    isovalue: T,
    background: E,
    f: &ExtFn<'_, E>,
    options: SweepOptions,
) -> Result<(Grid<T>, Grid<E>, SweepReport), SweepError> {
    check(&options)?;
    let mut fs = FastSweeping::<T, E>::init_ext(grid, isovalue, input, background, f)?;
    let report = fs.sweep(options, &mut |_| {})?;
    let (sdf, ext) = fs.into_sdf_and_ext();
    Ok((sdf, ext.expect("an extension was set up"), report))
}

/// The field `f` extended off the `isovalue` surface of the fog volume `grid` (OpenVDB's
/// `fogToExt`).
pub fn fog_to_ext<T: SweepValue, E: ExtValue<T>>(
    grid: &Grid<T>,
    isovalue: T,
    background: E,
    f: &ExtFn<'_, E>,
    options: SweepOptions,
) -> Result<(Grid<E>, SweepReport), SweepError> {
    sdf_and_ext(grid, SweepInput::Fog, isovalue, background, f, options).map(|(_, e, r)| (e, r))
}

/// The field `f` extended off the `isovalue` surface of the level set `grid` (OpenVDB's
/// `sdfToExt`).
pub fn sdf_to_ext<T: SweepValue, E: ExtValue<T>>(
    grid: &Grid<T>,
    isovalue: T,
    background: E,
    f: &ExtFn<'_, E>,
    options: SweepOptions,
) -> Result<(Grid<E>, SweepReport), SweepError> {
    sdf_and_ext(grid, SweepInput::Sdf, isovalue, background, f, options).map(|(_, e, r)| (e, r))
}

/// The level set `grid` with its band widened by `dilation` voxels of `nn` neighbours
/// on the sides `domain` names, the new voxels solved by fast sweeping (OpenVDB's
/// `dilateSdf`). The background is not changed to the new width: it becomes the
/// extremes of the result, as in OpenVDB.
pub fn dilate_sdf<T: SweepValue>(
    grid: &Grid<T>,
    dilation: u32,
    nn: NearestNeighbors,
    domain: SweepDomain,
    options: SweepOptions,
) -> Result<(Grid<T>, SweepReport), SweepError> {
    check(&options)?;
    let mut fs = FastSweeping::<T>::init_dilate(grid, dilation, nn, domain)?;
    let report = fs.sweep(options, &mut |_| {})?;
    Ok((fs.into_sdf(), report))
}

/// The level set `grid` extended into the active voxels of `mask` (OpenVDB's
/// `maskSdf`).
pub fn mask_sdf<T: SweepValue, M: Value>(
    grid: &Grid<T>,
    mask: &Grid<M>,
    ignore_active_tiles: bool,
    options: SweepOptions,
) -> Result<(Grid<T>, SweepReport), SweepError> {
    check(&options)?;
    let mut fs = FastSweeping::<T>::init_mask(grid, mask, ignore_active_tiles)?;
    let report = fs.sweep(options, &mut |_| {})?;
    Ok((fs.into_sdf(), report))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tools::level_set_sphere;
    use crate::tree::ValueWrite;

    /// A fog volume of a sphere: 1 inside, a linear ramp to 0 across the band's inner
    /// half, 0 outside (inactive), like OpenVDB's `sdfToFogVolume`.
    fn fog_sphere<T: SweepValue>(r: f64) -> Grid<T> {
        let mut g = Grid::new(T::default());
        let n = r.ceil() as i32 + 2;
        for x in -n..=n {
            for y in -n..=n {
                for z in -n..=n {
                    let d = ((x * x + y * y + z * z) as f64).sqrt() - r;
                    if d < 0.0 {
                        let v = (-d / 3.0).min(1.0);
                        g.tree.set_value(Coord::new(x, y, z), T::from_f64(v));
                    }
                }
            }
        }
        g
    }

    fn max_error<T: SweepValue>(g: &Grid<T>, r: f64, band: f64) -> f64 {
        g.tree
            .iter_value_on()
            .filter_map(|v| {
                let c = v.coord;
                let d = ((c.x * c.x + c.y * c.y + c.z * c.z) as f64).sqrt() - r;
                (d.abs() < band).then(|| (v.value.to_f64() - d).abs())
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn fog_to_sdf_gives_distances() {
        let fog = fog_sphere::<f32>(10.0);
        let (sdf, report) = fog_to_sdf(&fog, 0.5, SweepOptions::default()).unwrap();
        assert_eq!(report.iterations, 1);
        assert_eq!(sdf.metadata.get_str("class"), Some("level set"));
        // The 0.5 contour of the ramp lies 1.5 voxels inside the sphere.
        let err = max_error(&sdf, 8.5, 6.0);
        assert!(err < 0.8, "{err}");
        assert_eq!(sdf.tree.active_voxel_count(), fog.tree.active_voxel_count());
        assert!(sdf.tree.get_value(Coord::new(0, 0, 0)) < -7.0);
        assert!(sdf.tree.background() > 1.0);
    }

    #[test]
    fn sdf_to_sdf_redistances_a_stretched_sphere() {
        let mut g = level_set_sphere::<f64>(12.0, [0.0; 3], 1.0, 3.0).unwrap();
        g.tree.par_leaves_mut().for_each(|leaf| {
            for i in 0..512 {
                if leaf.value_mask().is_on(i) {
                    let v = leaf.value_at(i);
                    leaf.set_value_at(i, v * 1.7);
                }
            }
        });
        assert!(max_error(&g, 12.0, 3.0) > 1.0);
        let (out, _) = sdf_to_sdf(&g, 0.0, SweepOptions::default()).unwrap();
        let err = max_error(&out, 12.0, 3.0);
        assert!(err < 0.6, "{err}");
    }

    #[test]
    fn the_tolerance_stops_early() {
        let fog = fog_sphere::<f32>(8.0);
        let options = SweepOptions {
            iterations: 20,
            tolerance: 1e-3,
        };
        let (_, report) = fog_to_sdf(&fog, 0.5, options).unwrap();
        assert!(
            report.iterations < 20 && report.iterations >= 2,
            "{report:?}"
        );
        assert!(report.max_change < 1e-3);
        // Without a tolerance all iterations run, and the extra ones change nothing.
        let (a, _) = fog_to_sdf(
            &fog,
            0.5,
            SweepOptions {
                iterations: report.iterations,
                tolerance: 0.0,
            },
        )
        .unwrap();
        let (b, r) = fog_to_sdf(
            &fog,
            0.5,
            SweepOptions {
                iterations: 20,
                tolerance: 0.0,
            },
        )
        .unwrap();
        assert_eq!(r.iterations, 20);
        assert_eq!(r.max_change, 0.0);
        let vals = |g: &Grid<f32>| g.tree.iter_value_on().map(|v| v.value).collect::<Vec<_>>();
        assert_eq!(vals(&a), vals(&b));
    }

    #[test]
    fn extension_carries_the_surface_values() {
        let sphere = level_set_sphere::<f32>(10.0, [0.0; 3], 1.0, 3.0).unwrap();
        let f = |p: DVec3| p.z as f32;
        let (ext, _) = sdf_to_ext(&sphere, 0.0, -100.0f32, &f, SweepOptions::default()).unwrap();
        assert_eq!(
            ext.tree.active_voxel_count(),
            sphere.tree.active_voxel_count()
        );
        // Off the surface the value is that of the closest surface point: z scaled by r/|p|.
        let mut worst = 0.0f64;
        for v in ext.tree.iter_value_on() {
            let c = v.coord;
            let len = ((c.x * c.x + c.y * c.y + c.z * c.z) as f64).sqrt();
            let want = c.z as f64 * 10.0 / len;
            worst = worst.max((v.value as f64 - want).abs());
        }
        assert!(worst < 1.0, "{worst}");
        let g = |p: DVec3| Vec3::new(p.x as f32, p.y as f32, p.z as f32);
        let (ext, _) = sdf_to_ext(&sphere, 0.0, Vec3::ZERO, &g, SweepOptions::default()).unwrap();
        let v = ext.tree.get_value(Coord::new(0, 0, 12));
        assert!((v - Vec3::new(0.0, 0.0, 10.0)).length() < 0.5, "{v}");
    }

    #[test]
    fn dilate_widens_the_band() {
        let sphere = level_set_sphere::<f32>(10.0, [0.0; 3], 1.0, 3.0).unwrap();
        let (out, _) = dilate_sdf(
            &sphere,
            4,
            NearestNeighbors::Face,
            SweepDomain::All,
            SweepOptions::default(),
        )
        .unwrap();
        assert!(out.tree.active_voxel_count() > sphere.tree.active_voxel_count());
        assert!(max_error(&out, 10.0, 6.5) < 0.6);
        let (outer, _) = dilate_sdf(
            &sphere,
            4,
            NearestNeighbors::Face,
            SweepDomain::GreaterThanIsovalue,
            SweepOptions::default(),
        )
        .unwrap();
        assert!(outer.tree.active_voxel_count() < out.tree.active_voxel_count());
        assert!(outer.tree.iter_value_on().all(|v| v.value > -3.0));
    }

    #[test]
    fn mask_extends_into_the_mask() {
        let sphere = level_set_sphere::<f32>(6.0, [0.0; 3], 1.0, 3.0).unwrap();
        let mut mask = Grid::new(false);
        for x in 0..20 {
            mask.tree.set_value(Coord::new(x, 0, 0), true);
        }
        let (out, _) = mask_sdf(&sphere, &mask, false, SweepOptions::default()).unwrap();
        let v = out.tree.probe_value(Coord::new(19, 0, 0));
        assert!(v.1 && (v.0 - 13.0).abs() < 0.01, "{v:?}");
    }

    #[test]
    fn bad_inputs_are_refused() {
        let fog = fog_sphere::<f32>(5.0);
        assert_eq!(
            fog_to_sdf(&fog, 2.0, SweepOptions::default()).err(),
            Some(SweepError::NoBoundary)
        );
        assert_eq!(
            fog_to_sdf(
                &fog,
                0.5,
                SweepOptions {
                    iterations: 0,
                    tolerance: 0.0
                }
            )
            .err(),
            Some(SweepError::ZeroIterations)
        );
        assert_eq!(
            fog_to_sdf(
                &fog,
                0.5,
                SweepOptions {
                    iterations: 1,
                    tolerance: -1.0
                }
            )
            .err(),
            Some(SweepError::BadTolerance)
        );
        let mut tiled = Grid::new(3.0f32);
        tiled
            .tree
            .add_tile(1, Coord::new(0, 0, 0), -1.0, true)
            .unwrap();
        tiled.tree.set_value(Coord::new(100, 0, 0), 1.0);
        assert_eq!(
            sdf_to_sdf(&tiled, 0.0, SweepOptions::default()).err(),
            Some(SweepError::ActiveTiles)
        );
    }

    #[test]
    fn fog_tiles_are_voxelized() {
        let mut fog = Grid::new(0.0f32);
        fog.tree
            .add_tile(1, Coord::new(0, 0, 0), 1.0, true)
            .unwrap();
        fog.tree.set_value(Coord::new(8, 0, 0), 0.25);
        fog.tree.set_value(Coord::new(9, 0, 0), 0.0);
        let (sdf, _) = fog_to_sdf(&fog, 0.5, SweepOptions::default()).unwrap();
        assert_eq!(sdf.tree.active_voxel_count(), 512 + 2);
        assert!(sdf.tree.get_value(Coord::new(0, 0, 0)) < -6.0);
    }

    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let fog = fog_sphere::<f32>(14.0);
                let f = |p: DVec3| (p.x * 0.1 + p.y) as f32;
                let (sdf, ext, _) = sdf_and_ext(
                    &fog,
                    SweepInput::Fog,
                    0.5,
                    0.0f32,
                    &f,
                    SweepOptions {
                        iterations: 2,
                        tolerance: 0.0,
                    },
                )
                .unwrap();
                let bits = |g: &Grid<f32>| {
                    g.tree
                        .iter_value_all()
                        .map(|v| (v.value.to_bits(), v.active))
                        .collect::<Vec<_>>()
                };
                (bits(&sdf), bits(&ext))
            })
        };
        assert_eq!(run(1), run(2));
    }
}

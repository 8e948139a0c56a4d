//! Step 1: the voxels near each triangle get their squared index-space distance to the
//! nearest primitive and its index (OpenVDB's `VoxelizePolygons`).
//!
//! Each triangle is flood-filled over the 26 neighbours from the voxel of its first
//! vertex: every voxel met gets the triangle's squared distance (kept if smaller, the
//! smaller index on a tie), and the fill goes on from the voxels the triangle crosses
//! (squared distance at most 0.75, half the voxel diagonal squared). For meshes of under
//! 1000 polygons a triangle wider than 16 voxels is split into four, recursively, as
//! OpenVDB does. Parallel over primitives, each thread filling its own leaves; the
//! merge keeps the smaller distance and, on a tie, the smaller index, so the result does
//! not depend on the split.

use std::collections::HashSet;
use std::hash::BuildHasherDefault;

use glam::DVec3;
use rayon::prelude::*;

use crate::math::Coord;
use crate::math::coord::CoordHasher;
use crate::tree::Leaf;

use super::super::level_set::LevelSetValue;
use super::blocks::{
    Block, Blocks, CoordMap, NEIGHBOURS, NO_PRIM, SIZE, far, leaf_origin, offset, step,
};
use super::geometry::{IndexMesh, Triangle};

/// OpenVDB's `SubTask::POLYGON_LIMIT`: meshes with fewer polygons split large triangles.
const POLYGON_LIMIT: usize = 1000;

/// The voxels one triangle's fill has met: a bit per voxel of the box it can reach, or
/// a hash set where that box would be too large (a triangle hundreds of voxels wide).
enum Visited {
    Box {
        lo: Coord,
        dims: (usize, usize, usize),
        bits: Vec<u64>,
    },
    Set(HashSet<Coord, BuildHasherDefault<CoordHasher>>),
}

/// The most bits of a [`Visited::Box`] (128 KiB).
const BOX_BITS: usize = 1 << 20;

impl Visited {
    /// Forgets every voxel; the fill of the triangle with index-space bounds `min..=max`
    /// is to come. Its voxels lie within 2 of the bounds: a voxel it crosses is within
    /// sqrt(0.75) of the triangle, and the fill steps one neighbour beyond.
    fn reset(&mut self, min: DVec3, max: DVec3) {
        let lo = min.floor() - 2.0;
        let hi = max.floor() + 2.0;
        let n = hi - lo + 1.0;
        let volume = n.x * n.y * n.z;
        if volume <= BOX_BITS as f64 {
            let dims = (n.x as usize, n.y as usize, n.z as usize);
            let words = (dims.0 * dims.1 * dims.2).div_ceil(64);
            let lo = Coord::new(lo.x as i32, lo.y as i32, lo.z as i32);
            if let Visited::Box {
                lo: l,
                dims: d,
                bits,
            } = self
            {
                bits.clear();
                bits.resize(words, 0);
                (*l, *d) = (lo, dims);
            } else {
                *self = Visited::Box {
                    lo,
                    dims,
                    bits: vec![0; words],
                };
            }
        } else {
            match self {
                Visited::Set(set) => set.clear(),
                Visited::Box { .. } => *self = Visited::Set(HashSet::default()),
            }
        }
    }

    /// Marks `c`; true if it was not marked. Voxels outside the box are never marked
    /// (the fill cannot reach them).
    #[inline]
    fn insert(&mut self, c: Coord) -> bool {
        match self {
            Visited::Box { lo, dims, bits } => {
                let (x, y, z) = (c.x - lo.x, c.y - lo.y, c.z - lo.z);
                if x < 0
                    || y < 0
                    || z < 0
                    || x as usize >= dims.0
                    || y as usize >= dims.1
                    || z as usize >= dims.2
                {
                    debug_assert!(false, "the fill left its box at {c:?}");
                    return false;
                }
                let i = (x as usize * dims.1 + y as usize) * dims.2 + z as usize;
                let (word, bit) = (i >> 6, 1u64 << (i & 63));
                let new = bits[word] & bit == 0;
                bits[word] |= bit;
                new
            }
            Visited::Set(set) => set.insert(c),
        }
    }
}

/// No leaf in [`Local::cache`].
const NO_LEAF: u32 = u32::MAX;

/// One thread's leaves and scratch space.
struct Local<T: LevelSetValue> {
    leaves: Vec<Box<Block<T>>>,
    index: CoordMap<u32>,
    /// The origin and position of the leaf last used: a triangle's voxels mostly share one.
    cache: (Coord, u32),
    visited: Visited,
    stack: Vec<Coord>,
}

impl<T: LevelSetValue> Local<T> {
    fn new() -> Self {
        Local {
            leaves: Vec::new(),
            index: CoordMap::default(),
            cache: (Coord::new(0, 0, 0), NO_LEAF),
            visited: Visited::Set(HashSet::default()),
            stack: Vec::new(),
        }
    }

    /// The position of the leaf at `origin`, if there is one.
    #[inline]
    fn find(&mut self, origin: Coord) -> Option<u32> {
        if self.cache.1 != NO_LEAF && self.cache.0 == origin {
            return Some(self.cache.1);
        }
        let i = *self.index.get(&origin)?;
        self.cache = (origin, i);
        Some(i)
    }

    /// Adds an empty leaf at `origin` (where [`Self::find`] found none); its position.
    fn add(&mut self, origin: Coord) -> u32 {
        let i = self.leaves.len() as u32;
        self.leaves.push(Block::new(origin, far::<T>()));
        self.index.insert(origin, i);
        self.cache = (origin, i);
        i
    }

    /// Primitive `n`: its triangle (a, b, c) and, for a quad, (a, d, c).
    fn primitive(&mut self, mesh: &IndexMesh, n: usize) {
        let ([a, b, c], d) = mesh.vertices(n);
        let split = mesh.len() < POLYGON_LIMIT;
        self.triangle_or_split(a, b, c, n as i32, split, mesh.len());
        if let Some(d) = d {
            self.triangle_or_split(a, d, c, n as i32, split, mesh.len());
        }
    }

    /// OpenVDB's `evalTriangle` and `spawnTasks`: split into four while the triangle spans
    /// more than 16 voxels per level and the count stays under the limit.
    fn triangle_or_split(
        &mut self,
        a: DVec3,
        b: DVec3,
        c: DVec3,
        n: i32,
        split: bool,
        count: usize,
    ) {
        let levels = if split {
            let extent = (a.max(b).max(c) - a.min(b).min(c)).max_element();
            (extent / 16.0) as i32
        } else {
            0
        };
        if levels <= 0 {
            self.triangle(a, b, c, n);
        } else {
            self.split(a, b, c, n, levels, count);
        }
    }

    fn split(&mut self, a: DVec3, b: DVec3, c: DVec3, n: i32, levels: i32, count: usize) {
        let (levels, count) = (levels - 1, count * 4);
        let ac = (a + c) * 0.5;
        let bc = (b + c) * 0.5;
        let ab = (a + b) * 0.5;
        for [a, b, c] in [[a, ab, ac], [ab, bc, ac], [ab, b, bc], [ac, bc, c]] {
            if levels <= 0 || count >= POLYGON_LIMIT {
                self.triangle(a, b, c, n);
            } else {
                self.split(a, b, c, n, levels, count);
            }
        }
    }

    /// OpenVDB's `voxelizeTriangle` (it queries the triangle as (a, c, b)).
    fn triangle(&mut self, a: DVec3, b: DVec3, c: DVec3, n: i32) {
        let seed = a.floor();
        let seed = Coord::new(seed.x as i32, seed.y as i32, seed.z as i32);
        self.visited.reset(a.min(b).min(c), a.max(b).max(c));
        self.visited.insert(seed);
        let t = Triangle::new(a, c, b);
        self.update(seed, &t, n);
        self.stack.push(seed);
        while let Some(ijk) = self.stack.pop() {
            for d in NEIGHBOURS {
                let next = step(ijk, d);
                if self.visited.insert(next) && self.update(next, &t, n) {
                    self.stack.push(next);
                }
            }
        }
    }

    /// OpenVDB's `updateDistance`: true if the triangle crosses the voxel.
    fn update(&mut self, ijk: Coord, t: &Triangle, n: i32) -> bool {
        let p = ijk.to_dvec3();
        let dist = T::from_f64((p - t.closest_point(p)).length_squared());
        if dist.partial_cmp(&dist).is_none() {
            return false;
        }
        let i = offset(ijk);
        let origin = leaf_origin(ijk);
        let found = self.find(origin);
        let old = found.map_or(far::<T>(), |l| self.leaves[l as usize].value(i));
        if dist < old {
            let l = match found {
                Some(l) => l,
                None => self.add(origin),
            };
            let leaf = &mut self.leaves[l as usize];
            leaf.set(i, dist);
            leaf.dist.set_active_at(i, true);
            leaf.prim[i] = n;
        } else if dist == old {
            let leaf = &mut self.leaves[found.expect("a voxel with a distance") as usize];
            leaf.prim[i] = leaf.prim[i].min(n);
        }
        !(dist > T::from_f64(0.75))
    }
}

/// Folds `rhs`'s leaf into `lhs`: the smaller distance wins, the smaller index on a tie
/// (OpenVDB's `CombineLeafNodes`).
fn combine<T: LevelSetValue>(lhs: &mut Block<T>, rhs: &Block<T>) {
    for i in 0..SIZE {
        if rhs.prim[i] == NO_PRIM {
            continue;
        }
        let (l, r) = (lhs.value(i), rhs.value(i));
        if r < l {
            lhs.set(i, r);
            lhs.prim[i] = rhs.prim[i];
            lhs.dist.set_active_at(i, true);
        } else if r == l {
            lhs.prim[i] = lhs.prim[i].min(rhs.prim[i]);
            lhs.dist.set_active_at(i, true);
        }
    }
}

fn merge<T: LevelSetValue>(mut a: Local<T>, mut b: Local<T>) -> Local<T> {
    if a.leaves.len() < b.leaves.len() {
        std::mem::swap(&mut a, &mut b);
    }
    for leaf in b.leaves {
        match a.index.get(&leaf.origin()) {
            Some(&l) => combine(&mut a.leaves[l as usize], &leaf),
            None => {
                a.index.insert(leaf.origin(), a.leaves.len() as u32);
                a.leaves.push(leaf);
            }
        }
    }
    a
}

/// The squared distances (index space) and closest primitives of the voxels near the
/// mesh; every voxel a triangle's fill met is active.
pub(super) fn voxelize<T: LevelSetValue>(mesh: &IndexMesh) -> Blocks<T> {
    let local = (0..mesh.len())
        .into_par_iter()
        .fold(Local::new, |mut local, n| {
            local.primitive(mesh, n);
            local
        })
        .reduce(Local::new, merge);
    Blocks::new(local.leaves)
}

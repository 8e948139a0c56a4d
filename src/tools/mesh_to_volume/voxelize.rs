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
use super::geometry::{IndexMesh, closest_point_on_triangle};

/// OpenVDB's `SubTask::POLYGON_LIMIT`: meshes with fewer polygons split large triangles.
const POLYGON_LIMIT: usize = 1000;

/// One thread's leaves and scratch space.
struct Local<T: LevelSetValue> {
    leaves: CoordMap<Box<Block<T>>>,
    visited: HashSet<Coord, BuildHasherDefault<CoordHasher>>,
    stack: Vec<Coord>,
}

impl<T: LevelSetValue> Local<T> {
    fn new() -> Self {
        Local {
            leaves: CoordMap::default(),
            visited: HashSet::default(),
            stack: Vec::new(),
        }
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

    /// OpenVDB's `voxelizeTriangle`.
    fn triangle(&mut self, a: DVec3, b: DVec3, c: DVec3, n: i32) {
        let seed = a.floor();
        let seed = Coord::new(seed.x as i32, seed.y as i32, seed.z as i32);
        self.visited.clear();
        self.visited.insert(seed);
        self.update(seed, a, b, c, n);
        self.stack.push(seed);
        while let Some(ijk) = self.stack.pop() {
            for d in NEIGHBOURS {
                let next = step(ijk, d);
                if self.visited.insert(next) && self.update(next, a, b, c, n) {
                    self.stack.push(next);
                }
            }
        }
    }

    /// OpenVDB's `updateDistance`: true if the triangle crosses the voxel.
    fn update(&mut self, ijk: Coord, a: DVec3, b: DVec3, c: DVec3, n: i32) -> bool {
        let p = ijk.to_dvec3();
        let dist = T::from_f64((p - closest_point_on_triangle(a, c, b, p)).length_squared());
        if dist.partial_cmp(&dist).is_none() {
            return false;
        }
        let i = offset(ijk);
        let origin = leaf_origin(ijk);
        let old = self.leaves.get(&origin).map_or(far::<T>(), |l| l.value(i));
        if dist < old {
            let leaf = self
                .leaves
                .entry(origin)
                .or_insert_with(|| Block::new(origin, far::<T>()));
            leaf.set(i, dist);
            leaf.dist.set_active_at(i, true);
            leaf.prim[i] = n;
        } else if dist == old {
            let leaf = self
                .leaves
                .get_mut(&origin)
                .expect("a voxel with a distance");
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
    for (origin, leaf) in b.leaves {
        match a.leaves.get_mut(&origin) {
            Some(l) => combine(l, &leaf),
            None => {
                a.leaves.insert(origin, leaf);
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
    Blocks::new(local.leaves.into_values().collect())
}

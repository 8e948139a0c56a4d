//! The faces: one quad around each crossing edge, joining the points of the four cells
//! that share it (OpenVDB's `ComputePolygons` with its uniform and adaptive primitive
//! builders), and the relaxation of disoriented triangles (`relaxDisorientedTriangles`).
//! Faces keep OpenVDB's order and winding here; the caller reverses the winding.

use glam::{DVec3, Vec3};
use rayon::prelude::*;

use crate::math::{Coord, Transform};
use crate::tools::level_set::LevelSetValue;
use crate::tree::{Tree, Upper};

use super::adapt::{dot, normalize, unit_gradient};
use super::cells::{Cells, EDGES, INSIDE, SIGNS, XEDGE, YEDGE, ZEDGE, bit, local, offset_of, ones};
use super::tables::EDGE_GROUPS;

/// The faces of one leaf of cells (OpenVDB's `PolygonPool`).
#[derive(Default)]
pub(super) struct Pool {
    pub quads: Vec<[u32; 4]>,
    pub triangles: Vec<[u32; 3]>,
}

impl Pool {
    /// Adds a quad, reversed if `reverse`; with `adaptive`, a quad with two equal
    /// corners becomes a triangle and other degenerate quads are dropped, as OpenVDB's
    /// `AdaptivePrimBuilder` does.
    fn add(&mut self, v: [u32; 4], reverse: bool, adaptive: bool) {
        let quad = |v: [u32; 4]| if reverse { [v[3], v[2], v[1], v[0]] } else { v };
        let tri = |a: u32, b: u32, c: u32| if reverse { [c, b, a] } else { [a, b, c] };
        if !adaptive {
            self.quads.push(quad(v));
            return;
        }
        let [a, b, c, d] = v;
        if a != b && a != c && a != d && b != c && b != d && c != d {
            self.quads.push(quad(v));
        } else if a == d && b != c && b != a && c != a {
            self.triangles.push(tri(a, b, c));
        } else if b == c && a != d && a != b && d != b {
            self.triangles.push(tri(a, b, d));
        } else if a == b && c != d && c != a && d != a {
            self.triangles.push(tri(a, c, d));
        } else if c == d && a != b && a != c && b != c {
            self.triangles.push(tri(a, b, c));
        }
    }
}

/// For each of the three edges from a cell's corner 0: its flag, the three other cells
/// around it (offsets) with the edge's number in each, and whether its quad is reversed
/// relative to the cell's inside flag.
type EdgeQuad = (u16, [((i32, i32, i32), usize); 3], bool);
const EDGE_QUADS: [EdgeQuad; 3] = [
    (
        XEDGE,
        [((0, -1, 0), 5), ((0, -1, -1), 7), ((0, 0, -1), 3)],
        false,
    ),
    (
        YEDGE,
        [((0, 0, -1), 12), ((-1, 0, -1), 11), ((-1, 0, 0), 10)],
        false,
    ),
    (
        ZEDGE,
        [((0, -1, 0), 8), ((-1, -1, 0), 6), ((-1, 0, 0), 2)],
        true,
    ),
];

/// The point of a cell that lies on its edge number `edge`: the cell's first point plus
/// the edge's group (cells with one group have one point). Unsigned wrap-around as in
/// OpenVDB where a neighbour does not see the edge.
#[inline(always)]
fn edge_point(first: u32, flags: u16, edge: usize) -> u32 {
    let row = &EDGE_GROUPS[(flags & SIGNS) as usize];
    if row[0] > 1 {
        first.wrapping_add((row[edge] as u32).wrapping_sub(1))
    } else {
        first
    }
}

/// The faces of every leaf, in leaf order; `index` holds each surface cell's first point
/// and `invert` flips the orientation (grids that are not level sets, as OpenVDB).
pub(super) fn build_polygons(
    cells: &Cells,
    index: &[[u32; 512]],
    adaptive: bool,
    invert: bool,
) -> Vec<Pool> {
    cells
        .leaves
        .par_iter()
        .zip(index.par_iter())
        .map_init(
            || cells.cursor(),
            |cursor, (leaf, first)| {
                let mut pool = Pool::default();
                // A quad per crossing edge, at most.
                let edges = ones(&leaf.mask).map(|off| (leaf.flags[off] & EDGES).count_ones());
                pool.quads.reserve(edges.sum::<u32>() as usize);
                // The first point and flags of the surface cell at local (x, y, z).
                let mut cell = |x: i32, y: i32, z: i32| -> Option<(u32, u16)> {
                    if x >= 0 && y >= 0 && z >= 0 {
                        let off = offset_of(x, y, z);
                        return bit(&leaf.mask, off).then(|| (first[off], leaf.flags[off]));
                    }
                    let (n, off) = cursor.find(leaf.origin.offset(x, y, z))?;
                    let other = &cells.leaves[n];
                    bit(&other.mask, off).then(|| (index[n][off], other.flags[off]))
                };
                for off in ones(&leaf.mask) {
                    let flags = leaf.flags[off];
                    if flags & EDGES == 0 {
                        continue;
                    }
                    let (x, y, z) = local(off);
                    let inside = (flags & INSIDE != 0) != invert;
                    let own = [1, 9, 4];
                    for (k, &(edge_flag, around, flip)) in EDGE_QUADS.iter().enumerate() {
                        if flags & edge_flag == 0 {
                            continue;
                        }
                        let mut quad = [edge_point(first[off], flags, own[k]), 0, 0, 0];
                        let complete = around.iter().enumerate().all(|(i, &((dx, dy, dz), e))| {
                            cell(x + dx, y + dy, z + dz)
                                .map(|(p, f)| quad[i + 1] = edge_point(p, f, e))
                                .is_some()
                        });
                        if complete {
                            pool.add(quad, inside != flip, adaptive);
                        }
                    }
                }
                pool
            },
        )
        .collect()
}

fn sub(a: Vec3, b: Vec3) -> [f32; 3] {
    [a.x - b.x, a.y - b.y, a.z - b.z]
}

/// `a x b` as OpenVDB's `Vec3::cross`.
fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Moves the points of triangles that face against the gradient (more than 120 degrees
/// off) to the average of the faces around them (OpenVDB's `relaxDisorientedTriangles`).
pub(super) fn relax_disoriented<T: LevelSetValue>(
    input: &Tree<Upper<T>>,
    transform: &Transform,
    pools: &[Pool],
    points: &mut [Vec3],
    invert: bool,
) {
    let disoriented: Vec<Vec<u32>> = pools
        .par_iter()
        .map_init(
            || input.read_accessor(),
            |acc, pool| {
                let mut out = Vec::new();
                for t in &pool.triangles {
                    let [v0, v1, v2] = t.map(|i| points[i as usize]);
                    let mut normal = cross(sub(v2, v0), sub(v1, v0));
                    normalize(&mut normal);
                    let centroid = (v0 + v1 + v2) * (1.0f32 / 3.0);
                    let i = transform.world_to_index(centroid.as_dvec3());
                    let r = (i + DVec3::splat(0.5)).floor();
                    let ijk = Coord::new(r.x as i32, r.y as i32, r.z as i32);
                    let dir = unit_gradient(|a, b, c| acc.get_value(ijk.offset(a, b, c)), invert);
                    if dot(&dir, &normal) < -0.5 {
                        out.extend_from_slice(t);
                    }
                }
                out
            },
        )
        .collect();
    if disoriented.iter().all(|d| d.is_empty()) {
        return;
    }
    let mut mask = vec![false; points.len()];
    for &i in disoriented.iter().flatten() {
        mask[i as usize] = true;
    }
    let mut sums = vec![Vec3::ZERO; points.len()];
    let mut updates = vec![0u8; points.len()];
    for pool in pools {
        for q in &pool.quads {
            for &i in q {
                if mask[i as usize] {
                    let p = q.map(|j| points[j as usize]);
                    sums[i as usize] += p[0] + p[1] + p[2] + p[3];
                    updates[i as usize] = updates[i as usize].wrapping_add(4);
                }
            }
        }
        for t in &pool.triangles {
            for &i in t {
                if mask[i as usize] {
                    let p = t.map(|j| points[j as usize]);
                    sums[i as usize] += p[0] + p[1] + p[2];
                    updates[i as usize] = updates[i as usize].wrapping_add(3);
                }
            }
        }
    }
    for ((p, s), &u) in points.iter_mut().zip(&sums).zip(&updates) {
        if u > 0 {
            *p = *s * (1.0 / u as f64) as f32;
        }
    }
}

//! Generalized winding numbers of polygon meshes (Jacobson, Kavan and Sorkine-Hornung
//! 2013), evaluated hierarchically as in Barill, Dickson, Schmidt, Levin and Jacobson,
//! "Fast winding numbers for soups and clouds" (2018).
//!
//! The winding number of a closed, outward-oriented surface is 1 at points inside and 0
//! at points outside. It is the sum over the triangles of the solid angle each subtends,
//! divided by 4π, so it is defined for any triangle soup: near a hole it falls smoothly
//! from 1 to 0 (to ½ on the hole itself), inside two nested shells of the same
//! orientation it is 2, inside two overlapping shells it is 2 in the overlap, and a
//! shell of reversed orientation counts −1.
//!
//! [`WindingNumber::exact`] sums the solid angles of all triangles (van Oosterom and
//! Strackee's formula, in `f64`): O(n) per point. [`WindingNumber::winding_number`] walks
//! a bounding volume hierarchy over the triangles and replaces every node farther than
//! `beta` times its radius from the point by a second-order expansion of its triangles
//! about their area-weighted centre (the area-weighted normal, a dipole, and its first
//! moment, and its second moment: the expansion of Barill et al. to their order 2); nearer
//! nodes are opened, and the triangles of near leaves are summed exactly.
//!
//! A node seen from `d` is off by about `(r/d)³` of its share, `r` its radius. With the
//! default `beta` = 2 (Barill et al.'s) the hierarchy is within 1e-2 of the exact sum at
//! points anywhere, near the surface included (6.4e-3 the most measured in the tests) and
//! within about 2e-2 at the worst point measured, the centre of a coarse sphere, where
//! every node is seen from just over twice its radius and all err the same way; `beta` 3
//! is within 1e-3 (7.4e-4 measured), `beta` 4 within 3e-4. For the inside test, which
//! compares |w| with ½, 2 is ample: w comes within 2e-2 of ½ only on a sliver about the
//! surface (or on a hole), where the distance, whatever its sign, is about 0. A query
//! costs O(log n) for most points.
//!
//! Quads `[a, b, c, d]` are the triangles `(a, b, c)` and `(a, c, d)`: the same two
//! triangles as [`PolygonMesh`] documents (split along the diagonal a–c), the second one
//! wound `(a, c, d)` rather than `(a, d, c)` so that both keep the quad's orientation (an
//! orientation-free distance does not care, a winding number does).
//!
//! # Inside or outside
//!
//! [`WindingNumber::is_inside`] tests `|w| >= 0.5`, not `w >= 0.5`: the answer must not
//! depend on the orientation of the polygons (a mesh whose faces all point inward is the
//! same solid), and with the magnitude a reversed mesh (w = −1 inside) is inside as well.
//! The threshold ½ is the value on the surface itself and on a hole, so the boundary
//! between inside and outside runs through holes, spanning them like a membrane.
//! What each bad-mesh case gives:
//!
//! | mesh | w inside | `is_inside` |
//! | --- | --- | --- |
//! | closed, outward (or inward) faces | 1 (−1) | true |
//! | a hole (say, one triangle missing) | ≈ 1 away from the hole, ½ on it | true except right at the hole, where the boundary spans it |
//! | two nested shells, same orientation | 1 between, 2 inside the inner | true in both |
//! | two nested shells, opposite orientations | 1 between, 0 inside the inner | true between, false inside the inner: a hollow solid |
//! | two overlapping closed shells (a self-intersecting union) | 1, 2 in the overlap | true: the union |
//!
//! A single shell whose faces are oriented inconsistently (some in, some out) has no
//! piecewise-constant winding number; such a mesh needs its orientation repaired first.
//!
//! # Which sign mode for which mesh
//!
//! Mesh-to-volume computes unsigned distances near the surface, then a sign:
//! - **sweep** (OpenVDB's): flood the exterior inward from the bounding box, so every
//!   voxel not reached from outside is inside. Exact and fast for closed, watertight
//!   meshes (whatever their orientation). It fails on bad meshes: a hole wider than a
//!   voxel lets the exterior leak in, so the interior of a sphere with a missing
//!   triangle comes out positive (outside), wholly or in streaks; and cavities sealed off
//!   from the outside count as inside whatever their orientation, so two nested spheres
//!   are always one solid ball, never a hollow shell.
//! - **winding**: the sign of each voxel is `|w| >= 0.5` at its centre (this module).
//!   Robust to holes and cracks (they are bridged where w crosses ½), to triangle soups,
//!   to nested shells (same orientation: solid throughout; opposite orientation: the
//!   inner shell is a cavity) and to overlapping, self-intersecting shells (the union).
//!   Costs O(log n) per voxel sign, more than a sweep, and needs each shell consistently
//!   oriented.
//!
//! Use sweep for clean, closed meshes (scanned-and-repaired models, CAD exports,
//! generated solids) and winding for anything that may have holes, overlaps or nested
//! parts (game assets, kit-bashed models, unions of separate pieces, scans).

use glam::{DMat3, DVec3};
use rayon::prelude::*;

use super::mesh::{MeshError, PolygonMesh};

/// The default accuracy: nodes farther than twice their radius are expanded.
pub const DEFAULT_WINDING_BETA: f64 = 2.0;

/// Triangles in a leaf of the hierarchy.
const LEAF_SIZE: usize = 8;

/// Below this many triangles a subtree is built on one thread.
const PARALLEL_GRAIN: usize = 4096;

/// 1 / (4π).
const INV_4PI: f64 = 0.25 * std::f64::consts::FRAC_1_PI;

/// A triangle in `f64`, with its area-weighted normal and centroid.
#[derive(Clone, Copy, Debug)]
struct Triangle {
    vertices: [DVec3; 3],
    /// Half the cross product of two edges: the normal scaled by the area.
    area_normal: DVec3,
    centroid: DVec3,
    /// The second moment about the centroid over the area, (1/a) ∫ (y − c)(y − c)ᵀ dA.
    spread: DMat3,
}

impl Triangle {
    fn new(vertices: [DVec3; 3]) -> Self {
        let [a, b, c] = vertices;
        let centroid = (a + b + c) / 3.0;
        let spread = vertices
            .iter()
            .fold(DMat3::ZERO, |m, &v| m + outer(v - centroid, v - centroid))
            / 12.0;
        Triangle {
            vertices,
            area_normal: 0.5 * (b - a).cross(c - a),
            centroid,
            spread,
        }
    }
}

/// The solid angle the triangle `corners` subtends at `p` (van Oosterom and Strackee
/// 1983): positive when its normal points away from `p`, 0 at its corners, ±2π on it.
fn solid_angle(corners: &[DVec3; 3], p: DVec3) -> f64 {
    let [a, b, c] = corners.map(|v| v - p);
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let numerator = a.dot(b.cross(c));
    let denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    2.0 * numerator.atan2(denominator)
}

/// A node of the hierarchy: the triangles `first..first + count` of the reordered list.
/// (`Default` only fills the node list before [`build`] overwrites every entry.)
#[derive(Clone, Copy, Debug, Default)]
struct Node {
    /// The area-weighted centre of its triangles (their mean centroid if all are flat).
    center: DVec3,
    /// The largest distance from `center` to a vertex of its triangles.
    radius: f64,
    /// The sum of its triangles' areas.
    area: f64,
    /// The sum of its triangles' area-weighted normals: the dipole term.
    dipole: DVec3,
    /// The first moment: entry (i, j) = Σ nᵢ ∫ (y − center)ⱼ dA over its triangles
    /// (unit normal n) = Σ a nᵢ (c − center)ⱼ (area a, centroid c).
    moment: DMat3,
    /// The second moment: entry (j, k) of matrix i = Σ nᵢ ∫ (y − center)ⱼ (y − center)ₖ dA.
    tensor: [DMat3; 3],
    first: u32,
    count: u32,
    /// How far after this node its right child is (the left one follows it); 0 for a
    /// leaf.
    right: u32,
}

impl Node {
    /// The expansion of this node's triangles about `center`, seen from `p`.
    fn far_field(&self, p: DVec3) -> f64 {
        let r = self.center - p;
        let d2 = r.length_squared();
        let d = d2.sqrt();
        let inv_d3 = 1.0 / (d2 * d);
        let inv_d5 = inv_d3 / d2;
        let first = r.dot(self.dipole) * inv_d3;
        let trace = self.moment.x_axis.x + self.moment.y_axis.y + self.moment.z_axis.z;
        let second = trace * inv_d3 - 3.0 * r.dot(self.moment * r) * inv_d5;
        // ½ Σ ∂ⱼ∂ₖKᵢ Tᵢⱼₖ with ∂ⱼ∂ₖKᵢ = 15 rᵢrⱼrₖ/d⁷ − 3 (δᵢⱼrₖ + δᵢₖrⱼ + δⱼₖrᵢ)/d⁵.
        let (mut contracted, mut traces, mut cubic) = (0.0, 0.0, 0.0);
        for (i, t) in self.tensor.iter().enumerate() {
            let tr = *t * r;
            contracted += tr[i];
            traces += r[i] * (t.x_axis.x + t.y_axis.y + t.z_axis.z);
            cubic += r[i] * r.dot(tr);
        }
        let third =
            0.5 * ((-6.0 * contracted - 3.0 * traces) * inv_d5 + 15.0 * cubic * inv_d5 / d2);
        (first + second + third) * INV_4PI
    }
}

/// The number of nodes of a subtree over `n` triangles (halving splits).
fn node_count(n: usize) -> usize {
    if n <= LEAF_SIZE {
        1
    } else {
        1 + node_count(n / 2) + node_count(n - n / 2)
    }
}

/// Fills `nodes` (exactly `node_count(order.len())` of them) with the subtree over the
/// triangles `order`, which it reorders; `first` is the position of `order[0]` in the
/// whole list.
fn build(nodes: &mut [Node], order: &mut [u32], first: u32, triangles: &[Triangle]) {
    let count = order.len();
    let (head, children) = nodes.split_at_mut(1);
    let mut node = if count <= LEAF_SIZE {
        leaf(order, triangles)
    } else {
        let (lo, hi) = centroid_bounds(order, triangles);
        let axis = (hi - lo).max_position();
        let mid = count / 2;
        order.select_nth_unstable_by(mid, |&a, &b| {
            let (ka, kb) = (
                triangles[a as usize].centroid[axis],
                triangles[b as usize].centroid[axis],
            );
            ka.total_cmp(&kb).then(a.cmp(&b))
        });
        let (left_nodes, right_nodes) = children.split_at_mut(node_count(mid));
        let (left_order, right_order) = order.split_at_mut(mid);
        let right_first = first + mid as u32;
        if count >= PARALLEL_GRAIN {
            rayon::join(
                || build(left_nodes, left_order, first, triangles),
                || build(right_nodes, right_order, right_first, triangles),
            );
        } else {
            build(left_nodes, left_order, first, triangles);
            build(right_nodes, right_order, right_first, triangles);
        }
        let mut node = combine(&left_nodes[0], &right_nodes[0], mid, count - mid);
        node.right = (1 + left_nodes.len()) as u32;
        node
    };
    node.first = first;
    node.count = count as u32;
    node.radius = order
        .iter()
        .flat_map(|&t| triangles[t as usize].vertices)
        .map(|v| v.distance(node.center))
        .fold(0.0, f64::max);
    head[0] = node;
}

/// The bounding box of the centroids of `order`.
fn centroid_bounds(order: &[u32], triangles: &[Triangle]) -> (DVec3, DVec3) {
    order
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &t| {
            let c = triangles[t as usize].centroid;
            (lo.min(c), hi.max(c))
        })
}

/// A leaf's moments, without its range, radius and child link.
fn leaf(order: &[u32], triangles: &[Triangle]) -> Node {
    let tris = || order.iter().map(|&t| &triangles[t as usize]);
    let area: f64 = tris().map(|t| t.area_normal.length()).sum();
    let center = if area > 0.0 {
        tris()
            .map(|t| t.area_normal.length() * t.centroid)
            .sum::<DVec3>()
            / area
    } else {
        tris().map(|t| t.centroid).sum::<DVec3>() / order.len() as f64
    };
    Node {
        center,
        area,
        dipole: tris().map(|t| t.area_normal).sum(),
        moment: tris().fold(DMat3::ZERO, |m, t| {
            m + outer(t.area_normal, t.centroid - center)
        }),
        tensor: [0, 1, 2].map(|i| {
            tris().fold(DMat3::ZERO, |m, t| {
                let d = t.centroid - center;
                m + (t.spread + outer(d, d)) * t.area_normal[i]
            })
        }),
        ..Node::default()
    }
}

/// The moments of the union of two nodes, shifted to their joint centre.
fn combine(left: &Node, right: &Node, left_count: usize, right_count: usize) -> Node {
    let area = left.area + right.area;
    let center = if area > 0.0 {
        (left.area * left.center + right.area * right.center) / area
    } else {
        (left_count as f64 * left.center + right_count as f64 * right.center)
            / (left_count + right_count) as f64
    };
    Node {
        center,
        area,
        dipole: left.dipole + right.dipole,
        moment: shift_moment(left, center) + shift_moment(right, center),
        tensor: [0, 1, 2].map(|i| shift_tensor(left, center, i) + shift_tensor(right, center, i)),
        ..Node::default()
    }
}

/// `node.moment` about `center` instead of its own centre.
fn shift_moment(node: &Node, center: DVec3) -> DMat3 {
    node.moment + outer(node.dipole, node.center - center)
}

/// Matrix `i` of `node.tensor` about `center` instead of its own centre: with
/// δ = its centre − `center`, Tᵢ + sᵢ ⊗ δ + δ ⊗ sᵢ + Nᵢ δ ⊗ δ (sᵢ row i of the moment).
fn shift_tensor(node: &Node, center: DVec3, i: usize) -> DMat3 {
    let delta = node.center - center;
    let s = node.moment.row(i);
    node.tensor[i] + outer(s, delta) + outer(delta, s) + outer(delta, delta) * node.dipole[i]
}

/// The matrix with entry (i, j) = `u[i] * v[j]`.
fn outer(u: DVec3, v: DVec3) -> DMat3 {
    DMat3::from_cols(u * v.x, u * v.y, u * v.z)
}

/// A polygon mesh prepared for generalized winding number queries: its triangles in `f64`
/// under a bounding volume hierarchy with per-node dipole expansions. See the [module
/// documentation](crate::tools::winding_number).
///
/// Queries take `&self` and may run concurrently from any number of threads; every
/// result is a deterministic function of the mesh, `beta` and the point (the same at any
/// thread count).
#[derive(Clone, Debug)]
pub struct WindingNumber {
    /// The triangles' corners in hierarchy order (each node's triangles are contiguous).
    triangles: Vec<[DVec3; 3]>,
    /// The hierarchy, depth first: a node's left child follows it.
    nodes: Vec<Node>,
    beta: f64,
}

impl WindingNumber {
    /// Prepares `mesh` with the default accuracy ([`DEFAULT_WINDING_BETA`]). Fails with the
    /// mesh's [`PolygonMesh::validate`] error (no faces, an index out of range, a
    /// non-finite point). O(n log n), parallel over subtrees.
    pub fn new(mesh: &PolygonMesh) -> Result<Self, MeshError> {
        Self::with_accuracy(mesh, DEFAULT_WINDING_BETA)
    }

    /// Prepares `mesh`; a node of the hierarchy is expanded instead of opened when the
    /// query point is farther than `beta` times its radius from its centre. Larger is
    /// more accurate and slower (`f64::INFINITY` sums every triangle exactly).
    ///
    /// # Panics
    /// If `beta` is NaN or negative.
    pub fn with_accuracy(mesh: &PolygonMesh, beta: f64) -> Result<Self, MeshError> {
        assert!(
            beta >= 0.0,
            "the winding number accuracy beta must be >= 0, not {beta}"
        );
        mesh.validate()?;
        let point = |i: u32| mesh.points[i as usize].as_dvec3();
        let tris = mesh.triangles.par_iter().map(|&[a, b, c]| [a, b, c]);
        let quads = mesh
            .quads
            .par_iter()
            .flat_map_iter(|&[a, b, c, d]| [[a, b, c], [a, c, d]]);
        let unordered: Vec<Triangle> = tris
            .chain(quads)
            .map(|t| Triangle::new(t.map(point)))
            .collect();
        let mut order: Vec<u32> = (0..unordered.len() as u32).collect();
        let mut nodes = vec![Node::default(); node_count(order.len())];
        build(&mut nodes, &mut order, 0, &unordered);
        let triangles = order
            .par_iter()
            .map(|&t| unordered[t as usize].vertices)
            .collect();
        Ok(WindingNumber {
            triangles,
            nodes,
            beta,
        })
    }

    /// The number of triangles (quads count two).
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// The exact winding number at `p`: the solid angles of all triangles summed in `f64`.
    /// O(n); for tests and references. At a point on the surface the triangles under it
    /// contribute ±½ each, so the value there is not meaningful.
    pub fn exact(&self, p: DVec3) -> f64 {
        self.triangles
            .iter()
            .map(|t| solid_angle(t, p))
            .sum::<f64>()
            * INV_4PI
    }

    /// The winding number at `p` by the hierarchy: within about 1e-2 of [`exact`] at the
    /// default accuracy (see the module documentation), in O(log n) for most points.
    ///
    /// [`exact`]: WindingNumber::exact
    pub fn winding_number(&self, p: DVec3) -> f64 {
        let beta2 = self.beta * self.beta;
        let mut stack = [0u32; 64];
        let mut top = 1;
        let mut sum = 0.0;
        let mut angles = 0.0;
        while top > 0 {
            top -= 1;
            let index = stack[top];
            let node = &self.nodes[index as usize];
            let d2 = node.center.distance_squared(p);
            if d2 > beta2 * node.radius * node.radius {
                sum += node.far_field(p);
            } else if node.right == 0 {
                let range = node.first as usize..(node.first + node.count) as usize;
                angles += self.triangles[range]
                    .iter()
                    .map(|t| solid_angle(t, p))
                    .sum::<f64>();
            } else {
                // The left child on top, so it is summed first. A halving tree over u32
                // triangles is at most 32 deep and the stack holds at most one pending
                // right child per level: 64 never overflows.
                stack[top] = index + node.right;
                stack[top + 1] = index + 1;
                top += 2;
            }
        }
        sum + angles * INV_4PI
    }

    /// Whether `p` is inside: `|w| >= 0.5`, so that the answer does not depend on the
    /// orientation of the faces (see the module documentation for what it gives on bad
    /// meshes).
    pub fn is_inside(&self, p: DVec3) -> bool {
        self.winding_number(p).abs() >= 0.5
    }

    /// [`winding_number`](WindingNumber::winding_number) at each point, in parallel (the
    /// same values as one by one, at any thread count).
    pub fn winding_numbers(&self, points: &[DVec3]) -> Vec<f64> {
        points
            .par_iter()
            .with_min_len(64)
            .map(|&p| self.winding_number(p))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    /// A UV sphere of outward quads with triangle fans at the poles.
    fn uv_sphere(center: Vec3, radius: f32, rings: u32, segments: u32) -> PolygonMesh {
        let mut points = vec![center + Vec3::Z * radius];
        for i in 1..rings {
            let theta = std::f32::consts::PI * i as f32 / rings as f32;
            for j in 0..segments {
                let phi = std::f32::consts::TAU * j as f32 / segments as f32;
                let dir = Vec3::new(
                    theta.sin() * phi.cos(),
                    theta.sin() * phi.sin(),
                    theta.cos(),
                );
                points.push(center + dir * radius);
            }
        }
        points.push(center - Vec3::Z * radius);
        let south = points.len() as u32 - 1;
        let at = |i: u32, j: u32| 1 + (i - 1) * segments + j % segments;
        let mut mesh = PolygonMesh {
            points,
            ..PolygonMesh::default()
        };
        for j in 0..segments {
            mesh.triangles.push([0, at(1, j), at(1, j + 1)]);
            mesh.triangles
                .push([south, at(rings - 1, j + 1), at(rings - 1, j)]);
            for i in 1..rings - 1 {
                mesh.quads
                    .push([at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
            }
        }
        mesh
    }

    /// An axis-aligned box of six outward quads.
    fn cube(lo: Vec3, hi: Vec3) -> PolygonMesh {
        let points = (0..8)
            .map(|i| Vec3::select(glam::BVec3::new(i & 1 != 0, i & 2 != 0, i & 4 != 0), hi, lo))
            .collect();
        let quads = vec![
            [0, 4, 6, 2],
            [1, 3, 7, 5],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 2, 3, 1],
            [4, 5, 7, 6],
        ];
        PolygonMesh {
            points,
            triangles: Vec::new(),
            quads,
        }
    }

    /// `a` and `b` in one mesh.
    fn union(a: &PolygonMesh, b: &PolygonMesh) -> PolygonMesh {
        let n = a.points.len() as u32;
        let mut m = a.clone();
        m.points.extend(&b.points);
        m.triangles
            .extend(b.triangles.iter().map(|t| t.map(|i| i + n)));
        m.quads.extend(b.quads.iter().map(|q| q.map(|i| i + n)));
        m
    }

    fn flipped(mesh: &PolygonMesh) -> PolygonMesh {
        let mut m = mesh.clone();
        m.triangles.iter_mut().for_each(|t| t.reverse());
        m.quads.iter_mut().for_each(|q| q.reverse());
        m
    }

    /// A bound on the hierarchy's error at the default beta. The worst case measured is
    /// the centre of a coarse sphere (nested_spheres_count_twice_or_cancel: 2.2e-2 at the
    /// centre of a 12 x 24 sphere inside a 16 x 32 one), where every node is seen from
    /// just over twice its radius and their errors add up with one sign; random points
    /// and points near the surface stay under 6.4e-3
    /// (the_hierarchy_matches_the_exact_sum).
    const TOL: f64 = 3e-2;

    /// splitmix64, for fixed-seed random points.
    struct Rng(u64);

    impl Rng {
        fn next_f64(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            (z ^ (z >> 31)) as f64 / u64::MAX as f64
        }

        fn in_box(&mut self, half: f64) -> DVec3 {
            DVec3::new(self.next_f64(), self.next_f64(), self.next_f64()) * (2.0 * half)
                - DVec3::splat(half)
        }
    }

    /// The largest difference between the hierarchy and the exact sum at `points`.
    fn max_error(wn: &WindingNumber, points: &[DVec3]) -> f64 {
        points
            .iter()
            .map(|&p| (wn.winding_number(p) - wn.exact(p)).abs())
            .fold(0.0, f64::max)
    }

    /// Random points in the cube of half side `half` and points at distances 1e-2 to 1e-5
    /// on both sides of random triangles of `wn`.
    fn test_points(wn: &WindingNumber, half: f64, seed: u64) -> Vec<DVec3> {
        let mut rng = Rng(seed);
        let mut points: Vec<DVec3> = (0..200).map(|_| rng.in_box(half)).collect();
        for k in 0..200 {
            let pick = (rng.next_f64() * (wn.triangles.len() - 1) as f64) as usize;
            let t = Triangle::new(wn.triangles[pick]);
            let eps = [1e-2, -1e-3, 1e-4, -1e-5][k % 4];
            points.push(t.centroid + t.area_normal.normalize() * eps);
        }
        points
    }

    #[test]
    fn a_closed_sphere_is_one_inside_and_zero_outside() {
        let wn = WindingNumber::new(&uv_sphere(Vec3::ZERO, 1.0, 16, 32)).unwrap();
        assert_eq!(wn.triangle_count(), 2 * 32 + 2 * 32 * 14);
        for p in [
            DVec3::ZERO,
            DVec3::new(0.5, 0.2, -0.3),
            DVec3::new(0.0, 0.0, 0.95),
        ] {
            assert!((wn.exact(p) - 1.0).abs() < 1e-9, "{p}: {}", wn.exact(p));
            assert!((wn.winding_number(p) - 1.0).abs() < TOL);
            assert!(wn.is_inside(p));
        }
        for p in [
            DVec3::X * 1.01,
            DVec3::new(0.0, -1.5, 0.3),
            DVec3::splat(10.0),
        ] {
            assert!(wn.exact(p).abs() < 1e-9, "{p}: {}", wn.exact(p));
            assert!(wn.winding_number(p).abs() < TOL);
            assert!(!wn.is_inside(p));
        }
    }

    #[test]
    fn the_hierarchy_matches_the_exact_sum() {
        let sphere = uv_sphere(Vec3::new(0.1, -0.2, 0.05), 1.0, 32, 64);
        let holed = {
            let mut m = sphere.clone();
            m.quads.drain(100..130);
            m
        };
        let boxes = union(
            &cube(Vec3::ZERO, Vec3::splat(1.0)),
            &uv_sphere(Vec3::splat(1.0), 0.6, 16, 32),
        );
        for (mesh, seed) in [(&sphere, 1), (&holed, 2), (&boxes, 3)] {
            let wn = WindingNumber::new(mesh).unwrap();
            let points = test_points(&wn, 1.6, seed);
            let exact: Vec<f64> = points.iter().map(|&p| wn.exact(p)).collect();
            // Points on both sides of the surface.
            assert!(exact.iter().filter(|&&w| w > 0.9).count() > 100);
            // Largest errors measured (sphere, holed sphere, box and sphere): beta 2:
            // 6.4e-3, 4.5e-3, 3.4e-3; beta 3: 7.4e-4, 6.0e-4, 2.8e-4; beta 4: 2.5e-4,
            // 2.0e-4, 6.0e-5.
            for (beta, tol) in [(DEFAULT_WINDING_BETA, 1e-2), (3.0, 1e-3), (4.0, 4e-4)] {
                let wn = WindingNumber::with_accuracy(mesh, beta).unwrap();
                let err = points
                    .iter()
                    .zip(&exact)
                    .map(|(&p, w)| (wn.winding_number(p) - w).abs())
                    .fold(0.0, f64::max);
                assert!(err < tol, "seed {seed}, beta {beta}: max error {err}");
            }
        }
    }

    #[test]
    fn a_larger_beta_is_more_accurate() {
        let mesh = uv_sphere(Vec3::ZERO, 1.0, 32, 64);
        let coarse = WindingNumber::with_accuracy(&mesh, 1.0).unwrap();
        let fine = WindingNumber::with_accuracy(&mesh, 4.0).unwrap();
        let exact = WindingNumber::with_accuracy(&mesh, f64::INFINITY).unwrap();
        let points = test_points(&fine, 1.5, 7);
        assert!(max_error(&fine, &points) < max_error(&coarse, &points));
        // An infinite beta opens every node: the exact sum, up to the order of addition.
        assert!(max_error(&exact, &points) < 1e-12);
    }

    #[test]
    fn a_reversed_mesh_is_minus_one_inside_and_still_inside() {
        let wn = WindingNumber::new(&flipped(&uv_sphere(Vec3::ZERO, 1.0, 16, 32))).unwrap();
        assert!((wn.exact(DVec3::ZERO) + 1.0).abs() < 1e-9);
        assert!((wn.winding_number(DVec3::new(0.3, 0.3, 0.3)) + 1.0).abs() < TOL);
        assert!(wn.is_inside(DVec3::ZERO));
        assert!(!wn.is_inside(DVec3::splat(2.0)));
    }

    #[test]
    fn quads_keep_their_orientation() {
        let quads = cube(Vec3::ZERO, Vec3::ONE);
        let split = PolygonMesh {
            points: quads.points.clone(),
            triangles: quads
                .quads
                .iter()
                .flat_map(|&[a, b, c, d]| [[a, b, c], [a, c, d]])
                .collect(),
            quads: Vec::new(),
        };
        let (wq, wt) = (
            WindingNumber::new(&quads).unwrap(),
            WindingNumber::new(&split).unwrap(),
        );
        let p = DVec3::new(0.3, 0.6, 0.2);
        assert!((wq.exact(p) - 1.0).abs() < 1e-12);
        assert_eq!(wq.exact(p), wt.exact(p));
    }

    #[test]
    fn a_sphere_with_a_missing_quad_is_inside_away_from_the_hole_and_half_on_it() {
        let mut mesh = uv_sphere(Vec3::ZERO, 1.0, 16, 32);
        // A quad touching the equator (ring 8 of 16), planar by symmetry.
        let hole = mesh.quads.iter().position(|q| {
            q.iter().all(|&i| mesh.points[i as usize].z.abs() < 0.25)
                && mesh.points[q[0] as usize].z > 1e-3
        });
        let hole = mesh.quads.remove(hole.unwrap());
        let wn = WindingNumber::new(&mesh).unwrap();
        // Inside, the hole's solid angle is missing: a little under 1.
        let w = wn.exact(DVec3::ZERO);
        assert!(w < 1.0 - 1e-4 && w > 0.99, "{w}");
        assert!(wn.is_inside(DVec3::ZERO));
        // On the hole (its diagonal a-c) the winding number is exactly 1/2.
        let [a, _, c, _] = hole.map(|i| mesh.points[i as usize].as_dvec3());
        let on = 0.5 * (a + c);
        // (To 1e-6: the f32 corners make the quad planar only to about 1e-8.)
        assert!((wn.exact(on) - 0.5).abs() < 1e-6, "{}", wn.exact(on));
        assert!((wn.winding_number(on) - 0.5).abs() < TOL);
        // It falls from 1 to 0 across the hole: inside just below it, outside above.
        let n = on.normalize();
        // (The hole is about 0.2 wide: at 0.1 from it, it takes 1/6 of the sphere of view.)
        let (below, above) = (on - 0.1 * n, on + 0.1 * n);
        assert!(
            wn.exact(below) > 0.75 && wn.is_inside(below),
            "{}",
            wn.exact(below)
        );
        assert!(
            wn.exact(above) < 0.25 && !wn.is_inside(above),
            "{}",
            wn.exact(above)
        );
    }

    #[test]
    fn nested_spheres_count_twice_or_cancel() {
        let outer = uv_sphere(Vec3::ZERO, 1.0, 16, 32);
        let inner = uv_sphere(Vec3::ZERO, 0.5, 12, 24);
        let (centre, between) = (DVec3::new(0.05, 0.0, 0.1), DVec3::new(0.0, 0.75, 0.0));
        let same = WindingNumber::new(&union(&outer, &inner)).unwrap();
        assert!((same.exact(centre) - 2.0).abs() < 1e-9);
        assert!((same.winding_number(centre) - 2.0).abs() < TOL);
        assert!((same.exact(between) - 1.0).abs() < 1e-9);
        assert!(same.is_inside(centre) && same.is_inside(between));
        let hollow = WindingNumber::new(&union(&outer, &flipped(&inner))).unwrap();
        assert!(hollow.exact(centre).abs() < 1e-9);
        assert!(hollow.winding_number(centre).abs() < TOL);
        assert!((hollow.exact(between) - 1.0).abs() < 1e-9);
        assert!(!hollow.is_inside(centre) && hollow.is_inside(between));
    }

    #[test]
    fn overlapping_boxes_are_two_in_the_overlap() {
        let mesh = union(
            &cube(Vec3::ZERO, Vec3::splat(2.0)),
            &cube(Vec3::ONE, Vec3::splat(3.0)),
        );
        let wn = WindingNumber::new(&mesh).unwrap();
        for (p, w) in [
            (DVec3::splat(1.5), 2.0),
            (DVec3::splat(0.5), 1.0),
            (DVec3::splat(2.5), 1.0),
            (DVec3::new(0.5, 2.5, 0.5), 0.0),
            (DVec3::splat(-1.0), 0.0),
        ] {
            assert!((wn.exact(p) - w).abs() < 1e-9, "{p}: {}", wn.exact(p));
            assert!((wn.winding_number(p) - w).abs() < TOL);
            assert_eq!(wn.is_inside(p), w > 0.0);
        }
    }

    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        // Over PARALLEL_GRAIN triangles, so the build forks.
        let mesh = uv_sphere(Vec3::new(0.3, 0.0, -0.1), 1.0, 64, 128);
        let points = {
            let mut rng = Rng(11);
            (0..500).map(|_| rng.in_box(1.4)).collect::<Vec<_>>()
        };
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| WindingNumber::new(&mesh).unwrap().winding_numbers(&points))
        };
        let (one, two) = (run(1), run(2));
        assert_eq!(one, two);
        let wn = WindingNumber::new(&mesh).unwrap();
        let each: Vec<f64> = points.iter().map(|&p| wn.winding_number(p)).collect();
        assert_eq!(one, each);
    }

    #[test]
    fn bad_meshes_are_refused() {
        assert_eq!(
            WindingNumber::new(&PolygonMesh::default()).unwrap_err(),
            MeshError::NoFaces
        );
        let mut mesh = cube(Vec3::ZERO, Vec3::ONE);
        mesh.quads[2][1] = 8;
        assert!(matches!(
            WindingNumber::new(&mesh),
            Err(MeshError::IndexOutOfRange { index: 8, .. })
        ));
    }

    #[test]
    #[should_panic(expected = "beta")]
    fn a_nan_beta_panics() {
        let _ = WindingNumber::with_accuracy(&cube(Vec3::ZERO, Vec3::ONE), f64::NAN);
    }
}

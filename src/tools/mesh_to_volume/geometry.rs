//! The mesh in index space and the closest point on a triangle, in OpenVDB's double
//! precision arithmetic and argument orders (the orders change the rounding, so each
//! caller passes the vertices as OpenVDB's code at that step does).

use glam::DVec3;
use rayon::prelude::*;

use crate::math::Transform;
use crate::tools::PolygonMesh;

/// The fourth index of a triangle in [`IndexMesh::prims`].
const NO_VERTEX: u32 = u32::MAX;

/// A validated mesh with its points in index space, rounded to f32 as OpenVDB stores them
/// (`doMeshConversion` transforms `Vec3s` points into `Vec3s`), then read as doubles.
pub(super) struct IndexMesh {
    points: Vec<DVec3>,
    /// Triangles then quads, as OpenVDB packs them; a triangle's fourth index is
    /// [`NO_VERTEX`].
    prims: Vec<[u32; 4]>,
    /// The shapes of each primitive's triangles (a, c, b) and, for a quad, (a, d, c):
    /// the orders in which OpenVDB queries them.
    shapes: Vec<[Shape; 2]>,
    /// A sphere around each primitive (centre, radius rounded up): a lower bound on its
    /// distance that spares most exact queries of the band's growth.
    spheres: Vec<(DVec3, f64)>,
}

impl IndexMesh {
    pub(super) fn new(mesh: &PolygonMesh, transform: &Transform) -> Self {
        let to_index = world_to_index(transform);
        let points: Vec<DVec3> = mesh
            .points
            .iter()
            .map(|p| to_index(p.as_dvec3()).as_vec3().as_dvec3())
            .collect();
        let prims = mesh
            .triangles
            .iter()
            .map(|&[a, b, c]| [a, b, c, NO_VERTEX])
            .chain(mesh.quads.iter().copied())
            .collect::<Vec<_>>();
        let (shapes, spheres) = prims
            .par_iter()
            .map(|&[a, b, c, d]| {
                let p = |i: u32| points[i as usize];
                let first = Shape::of(p(a), p(c), p(b));
                let (second, v) = if d == NO_VERTEX {
                    (Shape::Point, &[p(a), p(b), p(c)][..])
                } else {
                    (Shape::of(p(a), p(d), p(c)), &[p(a), p(b), p(c), p(d)][..])
                };
                let centre = v.iter().sum::<DVec3>() / v.len() as f64;
                let r = v.iter().map(|&v| v.distance(centre)).fold(0.0, f64::max);
                let slack = 1e-9 * (1.0 + centre.abs().max_element());
                ([first, second], (centre, r * (1.0 + 1e-9) + slack))
            })
            .unzip();
        IndexMesh {
            points,
            prims,
            shapes,
            spheres,
        }
    }

    pub(super) fn len(&self) -> usize {
        self.prims.len()
    }

    /// The vertices of primitive `n`: three, or four for a quad.
    #[inline]
    pub(super) fn vertices(&self, n: usize) -> ([DVec3; 3], Option<DVec3>) {
        let [a, b, c, d] = self.prims[n];
        let p = |i: u32| self.points[i as usize];
        ([p(a), p(b), p(c)], (d != NO_VERTEX).then(|| p(d)))
    }

    /// The triangles OpenVDB queries for primitive `n`: (a, c, b) and, for a quad,
    /// (a, d, c).
    #[inline]
    fn triangles(&self, n: usize) -> (Triangle, Option<Triangle>) {
        let ([a, b, c], d) = self.vertices(n);
        let [s0, s1] = self.shapes[n];
        let first = Triangle::with_shape(a, c, b, s0);
        (first, d.map(|d| Triangle::with_shape(a, d, c, s1)))
    }

    /// The point of primitive `n` closest to `p` (OpenVDB's
    /// `ComputeIntersectingVoxelSign::closestPoint`: triangle (a, c, b), then for a quad
    /// (a, d, c) if strictly closer).
    pub(super) fn closest_point(&self, n: usize, p: DVec3) -> DVec3 {
        let (t, q) = self.triangles(n);
        let cp = t.closest_point(p);
        match q {
            Some(q) => {
                let cq = q.closest_point(p);
                if (p - cq).length_squared() < (p - cp).length_squared() {
                    cq
                } else {
                    cp
                }
            }
            None => cp,
        }
    }

    /// True if primitive `n` is certainly farther than `reach` from `p`: its squared
    /// distance would exceed `reach` squared, whatever the rounding.
    #[inline]
    pub(super) fn beyond(&self, n: usize, p: DVec3, reach: f64) -> bool {
        let (centre, r) = self.spheres[n];
        let far = reach + r;
        (p - centre).length_squared() > far * far
    }

    /// The squared distance from `p` to primitive `n` (OpenVDB's
    /// `ExpandNarrowband::computeDistance`: the same triangles as [`Self::closest_point`]).
    pub(super) fn distance_squared(&self, n: usize, p: DVec3) -> f64 {
        let (t, q) = self.triangles(n);
        let mut dist = (p - t.closest_point(p)).length_squared();
        if let Some(q) = q {
            let d = (p - q.closest_point(p)).length_squared();
            if d < dist {
                dist = d;
            }
        }
        dist
    }
}

/// World to index space as OpenVDB's maps compute it: for a scale and translation
/// (`ScaleTranslateMap`, what a linear transform of a voxel size is) `(p - t) * (1 / s)`
/// per axis, which rounds differently from the inverse matrix; else the inverse matrix.
fn world_to_index(transform: &Transform) -> impl Fn(DVec3) -> DVec3 + '_ {
    let m = transform.affine().matrix3;
    let diagonal = m.x_axis.y == 0.0
        && m.x_axis.z == 0.0
        && m.y_axis.x == 0.0
        && m.y_axis.z == 0.0
        && m.z_axis.x == 0.0
        && m.z_axis.y == 0.0;
    let inv = DVec3::new(1.0 / m.x_axis.x, 1.0 / m.y_axis.y, 1.0 / m.z_axis.z);
    let t = transform.affine().translation;
    move |p| {
        if diagonal {
            (p - t) * inv
        } else {
            transform.world_to_index(p)
        }
    }
}

/// OpenVDB's `isApproxEqual(Vec3d, Vec3d)`: every component within 1e-7, absolutely or
/// relatively.
fn approx_eq(a: DVec3, b: DVec3) -> bool {
    let eq = |a: f64, b: f64| {
        let diff = (a - b).abs();
        if !(diff > 1e-7) {
            return true;
        }
        let rel = if b.abs() > a.abs() {
            ((a - b) / b).abs()
        } else {
            ((a - b) / a).abs()
        };
        rel <= 1e-7
    };
    eq(a.x, b.x) && eq(a.y, b.y) && eq(a.z, b.z)
}

/// The point of segment `a`..`b` closest to `p`.
fn closest_point_on_segment(a: DVec3, b: DVec3, p: DVec3) -> DVec3 {
    let ab = b - a;
    let t = (p - a).dot(ab);
    if t <= 0.0 {
        return a;
    }
    let denom = ab.dot(ab);
    if t >= denom { b } else { a + ab * (t / denom) }
}

/// What a triangle degenerates to, as OpenVDB's `math::closestPointOnTriangleToPoint`
/// tells (its vertices equal within 1e-7): decided once per triangle, not per query.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(super) enum Shape {
    Point,
    /// Vertices a and b equal: the segment a c.
    SegmentAC,
    /// Vertex c equal to a or b: the segment a b.
    SegmentAB,
    Face,
}

impl Shape {
    fn of(a: DVec3, b: DVec3, c: DVec3) -> Shape {
        if approx_eq(a, b) && approx_eq(a, c) {
            Shape::Point
        } else if approx_eq(a, b) {
            Shape::SegmentAC
        } else if approx_eq(a, c) || approx_eq(b, c) {
            Shape::SegmentAB
        } else {
            Shape::Face
        }
    }
}

/// A triangle `a b c` ready for closest-point queries.
#[derive(Clone, Copy)]
pub(super) struct Triangle {
    a: DVec3,
    b: DVec3,
    c: DVec3,
    shape: Shape,
}

impl Triangle {
    pub(super) fn new(a: DVec3, b: DVec3, c: DVec3) -> Self {
        Triangle::with_shape(a, b, c, Shape::of(a, b, c))
    }

    #[inline(always)]
    fn with_shape(a: DVec3, b: DVec3, c: DVec3, shape: Shape) -> Self {
        Triangle { a, b, c, shape }
    }

    /// The point of the triangle closest to `p`, by the Voronoi regions of its vertices,
    /// edges and face (Ericson, "Real-Time Collision Detection" 5.1.5; OpenVDB's
    /// `math::closestPointOnTriangleToPoint`, with its handling of degenerate triangles).
    #[inline]
    pub(super) fn closest_point(&self, p: DVec3) -> DVec3 {
        let Triangle { a, b, c, shape } = *self;
        match shape {
            Shape::Point => return a,
            Shape::SegmentAC => return closest_point_on_segment(a, c, p),
            Shape::SegmentAB => return closest_point_on_segment(a, b, p),
            Shape::Face => {}
        }
        let (ab, ac, ap) = (b - a, c - a, p - a);
        let (d1, d2) = (ab.dot(ap), ac.dot(ap));
        if d1 <= 0.0 && d2 <= 0.0 {
            return a;
        }
        let bp = p - b;
        let (d3, d4) = (ab.dot(bp), ac.dot(bp));
        if d3 >= 0.0 && d4 <= d3 {
            return b;
        }
        let vc = d1 * d4 - d3 * d2;
        if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
            return a + ab * (d1 / (d1 - d3));
        }
        let cp = p - c;
        let (d5, d6) = (ab.dot(cp), ac.dot(cp));
        if d6 >= 0.0 && d5 <= d6 {
            return c;
        }
        let vb = d5 * d2 - d1 * d6;
        if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
            return a + ac * (d2 / (d2 - d6));
        }
        let va = d3 * d6 - d5 * d4;
        if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
            return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
        }
        let denom = 1.0 / (va + vb + vc);
        let (w, v) = (vc * denom, vb * denom);
        a + ab * v + ac * w
    }
}

/// The point of triangle `a b c` closest to `p` ([`Triangle::closest_point`]).
#[cfg(test)]
fn closest_point_on_triangle(a: DVec3, b: DVec3, c: DVec3, p: DVec3) -> DVec3 {
    Triangle::new(a, b, c).closest_point(p)
}

/// OpenVDB's `Vec3d::normalize()`: unchanged if the length is within 1e-7 of zero, else
/// multiplied by the reciprocal of the length.
#[inline]
pub(super) fn normalize(v: DVec3) -> DVec3 {
    let d = v.length();
    if !(d.abs() > 1e-7) { v } else { v * (1.0 / d) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_points_in_each_region() {
        let (a, b, c) = (DVec3::ZERO, DVec3::X, DVec3::Y);
        let t = |p: DVec3| closest_point_on_triangle(a, b, c, p);
        assert_eq!(t(DVec3::new(0.25, 0.25, 3.0)), DVec3::new(0.25, 0.25, 0.0));
        assert_eq!(t(DVec3::new(-1.0, -1.0, 0.0)), a);
        assert_eq!(t(DVec3::new(2.0, -0.5, 0.0)), b);
        assert_eq!(t(DVec3::new(-0.5, 2.0, 1.0)), c);
        assert_eq!(t(DVec3::new(0.5, -1.0, 0.0)), DVec3::new(0.5, 0.0, 0.0));
        assert_eq!(t(DVec3::new(-1.0, 0.5, 0.0)), DVec3::new(0.0, 0.5, 0.0));
        assert_eq!(t(DVec3::new(1.0, 1.0, 0.0)), DVec3::new(0.5, 0.5, 0.0));
        // Degenerate: a segment, a point.
        assert_eq!(
            closest_point_on_triangle(a, a, b, DVec3::new(0.5, 1.0, 0.0)),
            DVec3::new(0.5, 0.0, 0.0)
        );
        assert_eq!(closest_point_on_triangle(b, b, b, DVec3::Y), b);
    }
}

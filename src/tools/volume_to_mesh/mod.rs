//! Level set (or any scalar volume) to polygons: OpenVDB 10.0.1's `tools::volumeToMesh`
//! (`VolumeToMesh`), reproduced so that at adaptivity 0 both give the same points in the
//! same order and the same faces.
//!
//! The method is a dual polygonization. Every cell (the cube between eight neighbouring
//! voxels) that the isosurface crosses gets one point per group of its crossing edges
//! (one group for all but the ambiguous configurations, where a lookup table splits the
//! crossings into up to four sheets and a neighbour test resolves ambiguous faces); the
//! point is the average of the group's linear edge crossings. Every crossing voxel edge
//! then becomes a quad joining the points of the four cells around it. With adaptivity
//! above 0, aligned 2^3, 4^3 and 8^3 blocks of cells inside each leaf whose gradients
//! agree within the threshold (and whose topology allows it) merge into a single point;
//! the quads around them collapse into triangles where two corners meet, and triangles
//! that end up facing against the gradient are relaxed (their points moved to the
//! average of the faces around them), as OpenVDB does.
//!
//! # Winding
//!
//! Faces are counter-clockwise seen from outside: their normal (right-hand rule) points
//! toward the outside, which is toward positive values for a level set. OpenVDB emits the
//! opposite (clockwise, Houdini's convention): each of our quads `[a, b, c, d]` is
//! OpenVDB's `[d, c, b, a]`, each triangle `[a, b, c]` OpenVDB's `[c, b, a]`. As in
//! OpenVDB, a grid whose class is not "level set" is taken to be a density (inside where
//! the value is above the isovalue), so its faces point toward lower values.
//!
//! # Differences from OpenVDB
//!
//! - Active tiles are not meshed (OpenVDB also meshes the borders of active tiles); a
//!   level set has none.
//! - Float and double grids only (OpenVDB also meshes integer and bool grids).
//! - No reference grid, surface mask or spatial adaptivity grid (OpenVDB's optional
//!   fracture-seam inputs), and so none of their seam-line processing.
//! - `triangles_only` splits every quad `[a, b, c, d]` into `[a, b, c]` and `[a, c, d]`
//!   after the triangles; OpenVDB has no such option.

mod adapt;
mod cells;
mod points;
mod polygons;
mod tables;

use std::fmt;

use rayon::prelude::*;

use crate::io::GridRef;
use crate::tools::level_set::LevelSetValue;
use crate::tools::mesh::PolygonMesh;
use crate::tree::Grid;

use cells::Cells;

/// The settings of [`volume_to_mesh`] (OpenVDB's `volumeToMesh` arguments).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VolumeToMeshOptions {
    /// The value whose isosurface is meshed (default 0).
    pub isovalue: f64,
    /// How much the mesh may coarsen where the surface is flat, from 0 (one point per
    /// surface cell) to 1 (default 0).
    pub adaptivity: f64,
    /// With adaptivity, moves the points of triangles that face against the gradient
    /// (default true, as OpenVDB).
    pub relax_disoriented_triangles: bool,
    /// Splits every quad into two triangles, so that the mesh has triangles only
    /// (default false).
    pub triangles_only: bool,
}

impl Default for VolumeToMeshOptions {
    fn default() -> Self {
        VolumeToMeshOptions {
            isovalue: 0.0,
            adaptivity: 0.0,
            relax_disoriented_triangles: true,
            triangles_only: false,
        }
    }
}

/// Why a volume cannot be meshed.
#[derive(Clone, Debug, PartialEq)]
pub enum VolumeToMeshError {
    /// The adaptivity is NaN or outside 0..=1.
    InvalidAdaptivity(f64),
    /// The isovalue is NaN.
    InvalidIsovalue,
    /// The grid's values are not float or double.
    UnsupportedValueType(&'static str),
    /// A vertex came out NaN or infinite: the grid holds NaNs or infinities near the
    /// surface.
    NonFiniteValue,
}

impl fmt::Display for VolumeToMeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            VolumeToMeshError::InvalidAdaptivity(a) => {
                write!(f, "adaptivity must be between 0 and 1, got {a}")
            }
            VolumeToMeshError::InvalidIsovalue => write!(f, "the isovalue is NaN"),
            VolumeToMeshError::UnsupportedValueType(t) => write!(
                f,
                "volume to mesh needs a float or double grid, not a {t} grid"
            ),
            VolumeToMeshError::NonFiniteValue => write!(
                f,
                "the grid has NaN or infinite values near the surface (a vertex is not finite)"
            ),
        }
    }
}

impl std::error::Error for VolumeToMeshError {}

/// Meshes the isosurface of `grid` at `options.isovalue` into quads and triangles in world
/// space, as OpenVDB's `tools::volumeToMesh(grid, points, triangles, quads, isovalue,
/// adaptivity, relaxDisorientedTriangles)`, with the winding reversed (outward-facing,
/// see the [module docs](self)). A closed level set gives a closed, manifold mesh.
///
/// Runs in parallel over leaves; the result is the same at any thread count.
pub fn volume_to_mesh<T: LevelSetValue>(
    grid: &Grid<T>,
    options: &VolumeToMeshOptions,
) -> Result<PolygonMesh, VolumeToMeshError> {
    let adaptivity = options.adaptivity;
    if !(0.0..=1.0).contains(&adaptivity) {
        return Err(VolumeToMeshError::InvalidAdaptivity(adaptivity));
    }
    if options.isovalue.is_nan() {
        return Err(VolumeToMeshError::InvalidIsovalue);
    }
    let iso = T::from_f64(options.isovalue);
    let adaptive = adaptivity > 1e-7;
    let invert = grid.metadata.get_str("class") != Some("level set");
    let cells = Cells::find(grid, iso);
    if cells.leaves.is_empty() {
        return Ok(PolygonMesh::default());
    }
    let mut index = if adaptive {
        adapt::merge_regions(&grid.tree, &cells, iso, adaptivity as f32, invert)
    } else {
        // Zeroed by the threads (a serial calloc zeroes reused memory on one core).
        (0..cells.leaves.len())
            .into_par_iter()
            .map(|_| [0u32; 512])
            .collect()
    };
    let counts = adapt::point_counts(&cells, adaptive.then_some(&index[..]));
    let mut points = points::compute_points(
        &grid.tree,
        &grid.transform,
        &cells,
        &mut index,
        &counts,
        options.isovalue,
    )
    .map_err(|_| VolumeToMeshError::NonFiniteValue)?;
    let pools = polygons::build_polygons(&cells, &index, adaptive, invert);
    drop(index);
    drop(cells);
    if adaptive && options.relax_disoriented_triangles {
        polygons::relax_disoriented(&grid.tree, &grid.transform, &pools, &mut points, invert);
    }
    // Each pool writes its own run of the faces, reversed (see the module docs).
    let mut quads = filled([0u32; 4], pools.iter().map(|p| p.quads.len()).sum());
    let mut triangles = filled([0u32; 3], pools.iter().map(|p| p.triangles.len()).sum());
    runs(&mut quads, pools.iter().map(|p| p.quads.len()))
        .into_par_iter()
        .zip(runs(
            &mut triangles,
            pools.iter().map(|p| p.triangles.len()),
        ))
        .zip(&pools)
        .for_each(|((quads, triangles), pool)| {
            for (out, &[a, b, c, d]) in quads.iter_mut().zip(&pool.quads) {
                *out = [d, c, b, a];
            }
            for (out, &[a, b, c]) in triangles.iter_mut().zip(&pool.triangles) {
                *out = [c, b, a];
            }
        });
    drop(pools);
    let mut mesh = PolygonMesh {
        points,
        triangles,
        quads,
    };
    if options.triangles_only {
        let quads = std::mem::take(&mut mesh.quads);
        mesh.triangles.reserve(2 * quads.len());
        for [a, b, c, d] in quads {
            mesh.triangles.push([a, b, c]);
            mesh.triangles.push([a, c, d]);
        }
    }
    Ok(mesh)
}

/// `n` copies of `value`, written by the threads.
fn filled<T: Copy + Send + Sync>(value: T, n: usize) -> Vec<T> {
    let mut v = Vec::with_capacity(n);
    v.par_extend(rayon::iter::repeat_n(value, n));
    v
}

/// `out` cut into consecutive runs of the given lengths, which the threads fill in
/// parallel.
fn runs<T>(mut out: &mut [T], lengths: impl Iterator<Item = usize>) -> Vec<&mut [T]> {
    lengths
        .map(|n| {
            let (run, rest) = std::mem::take(&mut out).split_at_mut(n);
            out = rest;
            run
        })
        .collect()
}

/// [`volume_to_mesh`] of a grid of any value type: float and double grids are meshed,
/// others are [`VolumeToMeshError::UnsupportedValueType`].
pub fn volume_to_mesh_any(
    grid: GridRef<'_>,
    options: &VolumeToMeshOptions,
) -> Result<PolygonMesh, VolumeToMeshError> {
    match grid {
        GridRef::Float(g) => volume_to_mesh(g, options),
        GridRef::Double(g) => volume_to_mesh(g, options),
        GridRef::Int32(_) => Err(VolumeToMeshError::UnsupportedValueType("int32")),
        GridRef::Int64(_) => Err(VolumeToMeshError::UnsupportedValueType("int64")),
        GridRef::Bool(_) => Err(VolumeToMeshError::UnsupportedValueType("bool")),
        GridRef::Vec3s(_) => Err(VolumeToMeshError::UnsupportedValueType("vec3s")),
        GridRef::Mask(_) => Err(VolumeToMeshError::UnsupportedValueType("mask")),
    }
}

#[cfg(test)]
mod tests {
    use std::collections::HashMap;

    use super::*;
    use crate::math::Coord;
    use crate::tools::level_set_sphere;
    use crate::tree::ValueWrite;

    /// Every undirected edge is used by exactly two faces, once in each direction: the
    /// mesh is closed, manifold at its edges and consistently oriented.
    fn assert_closed(mesh: &PolygonMesh) {
        let mut edges: HashMap<(u32, u32), u32> = HashMap::new();
        let mut add = |poly: &[u32]| {
            for i in 0..poly.len() {
                *edges
                    .entry((poly[i], poly[(i + 1) % poly.len()]))
                    .or_default() += 1;
            }
        };
        mesh.triangles.iter().for_each(|t| add(t));
        mesh.quads.iter().for_each(|q| add(q));
        assert!(!edges.is_empty());
        for (&(a, b), &n) in &edges {
            assert_eq!(n, 1, "directed edge {a}->{b} used {n} times");
            assert_eq!(edges.get(&(b, a)), Some(&1), "edge {a}-{b} is open");
        }
    }

    /// The volume enclosed, positive for outward-facing faces.
    fn signed_volume(mesh: &PolygonMesh) -> f64 {
        let p = |i: u32| mesh.points[i as usize].as_dvec3();
        let tri = |a: u32, b: u32, c: u32| p(a).dot(p(b).cross(p(c))) / 6.0;
        mesh.triangles
            .iter()
            .map(|t| tri(t[0], t[1], t[2]))
            .sum::<f64>()
            + mesh
                .quads
                .iter()
                .map(|q| tri(q[0], q[1], q[2]) + tri(q[0], q[2], q[3]))
                .sum::<f64>()
    }

    /// A level set of the torus of radii `r` (ring) and `s` (tube) around the origin,
    /// voxel size 1, band 3, filled densely over its bounding box.
    fn torus(r: f32, s: f32) -> Grid<f32> {
        let mut grid = Grid::<f32>::new(3.0);
        grid.metadata.insert("class", "level set");
        let n = (r + s + 4.0).ceil() as i32;
        let m = (s + 4.0).ceil() as i32;
        let acc = &mut grid.tree.write_accessor();
        for x in -n..=n {
            for y in -m..=m {
                for z in -n..=n {
                    let q = ((x * x + z * z) as f32).sqrt() - r;
                    let d = (q * q + (y * y) as f32).sqrt() - s;
                    let xyz = Coord::new(x, y, z);
                    if d.abs() < 3.0 {
                        acc.set_value(xyz, d);
                    } else {
                        acc.set_value_off_to(xyz, d.clamp(-3.0, 3.0));
                    }
                }
            }
        }
        grid
    }

    fn sphere() -> Grid<f32> {
        level_set_sphere::<f32>(10.0, [0.3, -0.2, 0.1], 0.5, 3.0).unwrap()
    }

    #[test]
    fn sphere_is_closed_and_outward() {
        let grid = sphere();
        for adaptivity in [0.0, 0.5, 1.0] {
            let options = VolumeToMeshOptions {
                adaptivity,
                ..Default::default()
            };
            let mesh = volume_to_mesh(&grid, &options).unwrap();
            mesh.validate().unwrap();
            assert_closed(&mesh);
            let v = signed_volume(&mesh);
            let exact = 4.0 / 3.0 * std::f64::consts::PI * 1000.0;
            // Merged regions cut corners: their points average the cells' points.
            let tolerance = if adaptivity == 0.0 { 0.02 } else { 0.12 };
            assert!(
                (v - exact).abs() < tolerance * exact,
                "adaptivity {adaptivity}: {v}"
            );
            for p in &mesh.points {
                let r = (p.as_dvec3() - glam::DVec3::new(0.3, -0.2, 0.1)).length();
                assert!((r - 10.0).abs() < 0.5, "point {p} off the sphere");
            }
            if adaptivity == 0.0 {
                assert!(mesh.triangles.is_empty());
            }
        }
    }

    #[test]
    fn adaptivity_coarsens() {
        let grid = sphere();
        let count = |adaptivity| {
            let options = VolumeToMeshOptions {
                adaptivity,
                ..Default::default()
            };
            volume_to_mesh(&grid, &options).unwrap().points.len()
        };
        let (fine, coarse) = (count(0.0), count(0.5));
        assert!(coarse * 2 < fine, "{coarse} vs {fine}");
    }

    #[test]
    fn torus_is_closed_with_genus_one() {
        let grid = torus(12.0, 4.0);
        for adaptivity in [0.0, 0.3] {
            for triangles_only in [false, true] {
                let options = VolumeToMeshOptions {
                    adaptivity,
                    triangles_only,
                    ..Default::default()
                };
                let mesh = volume_to_mesh(&grid, &options).unwrap();
                assert_closed(&mesh);
                if triangles_only {
                    assert!(mesh.quads.is_empty());
                }
                // Euler characteristic V - E + F = 0 for a torus.
                let f = mesh.triangles.len() + mesh.quads.len();
                let e = (3 * mesh.triangles.len() + 4 * mesh.quads.len()) / 2;
                assert_eq!(mesh.points.len() + f, e, "adaptivity {adaptivity}");
                let v = signed_volume(&mesh);
                let exact = 2.0 * std::f64::consts::PI.powi(2) * 12.0 * 16.0;
                let tolerance = if adaptivity == 0.0 { 0.03 } else { 0.12 };
                assert!(
                    (v - exact).abs() < tolerance * exact,
                    "{adaptivity}: {v} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn isovalue_offsets_the_surface() {
        let grid = sphere();
        let options = VolumeToMeshOptions {
            isovalue: 0.5,
            ..Default::default()
        };
        let mesh = volume_to_mesh(&grid, &options).unwrap();
        assert_closed(&mesh);
        let mean = mesh
            .points
            .iter()
            .map(|p| (p.as_dvec3() - glam::DVec3::new(0.3, -0.2, 0.1)).length())
            .sum::<f64>()
            / mesh.points.len() as f64;
        assert!((mean - 10.5).abs() < 0.05, "{mean}");
    }

    #[test]
    fn same_at_one_and_two_threads() {
        let grid = torus(12.0, 4.0);
        for adaptivity in [0.0, 0.5] {
            let options = VolumeToMeshOptions {
                adaptivity,
                ..Default::default()
            };
            let run = |threads| {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap()
                    .install(|| volume_to_mesh(&grid, &options).unwrap())
            };
            assert_eq!(run(1), run(2));
        }
    }

    #[test]
    fn bad_options_and_values() {
        let grid = sphere();
        for adaptivity in [f64::NAN, -0.1, 1.5] {
            let options = VolumeToMeshOptions {
                adaptivity,
                ..Default::default()
            };
            assert!(matches!(
                volume_to_mesh(&grid, &options),
                Err(VolumeToMeshError::InvalidAdaptivity(_))
            ));
        }
        let options = VolumeToMeshOptions {
            isovalue: f64::NAN,
            ..Default::default()
        };
        assert_eq!(
            volume_to_mesh(&grid, &options),
            Err(VolumeToMeshError::InvalidIsovalue)
        );
        let ints = Grid::<i32>::new(0);
        assert_eq!(
            volume_to_mesh_any(GridRef::from(&ints), &Default::default()),
            Err(VolumeToMeshError::UnsupportedValueType("int32"))
        );
        let mut nan = sphere();
        let c = nan
            .transform
            .world_to_index_nearest(glam::DVec3::new(10.3, -0.2, 0.1));
        nan.tree.write_accessor().set_value(c, f32::NAN);
        assert_eq!(
            volume_to_mesh(&nan, &Default::default()),
            Err(VolumeToMeshError::NonFiniteValue)
        );
        let empty = Grid::<f32>::new(3.0);
        let mesh = volume_to_mesh(&empty, &Default::default()).unwrap();
        assert!(mesh.points.is_empty() && mesh.primitive_count() == 0);
    }

    #[test]
    fn fog_volumes_face_toward_lower_values() {
        let mut grid = sphere();
        grid.metadata.insert("class", "fog volume");
        let mesh = volume_to_mesh(&grid, &Default::default()).unwrap();
        assert!(signed_volume(&mesh) < 0.0);
    }
}

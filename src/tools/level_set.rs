//! Narrow-band level sets of analytic shapes: spheres, axis-aligned boxes and the five
//! platonic solids (OpenVDB's `createLevelSetSphere`, `createLevelSetBox`,
//! `createLevelSetPlatonic`), with OpenVDB's conventions: values are signed distances in
//! world units, active where |distance| < `half_width` voxels, every other value inactive
//! +`half_width * voxel_size` outside (the background) and -that inside, through
//! [`signed_flood_fill`]; linear transform of `voxel_size`; grid class "level set".
//!
//! All shapes go through one rasterizer: parallel over 128x128 (x, y) columns of lower
//! nodes, each (x, y) voxel column walked along z with OpenVDB's leapfrog (outside the
//! band, skip `floor(|d| - half_width)` voxels: a distance is 1-Lipschitz), the band
//! voxels written leaf by leaf into lower nodes the column owns, the lower nodes then
//! hung into upper nodes and the root.
//!
//! The sphere evaluates OpenVDB's expression over OpenVDB's index ranges, so band and
//! values are OpenVDB's bit for bit (capi-tests/tools/level_set.cpp compares every stored
//! value's bits, f32 and f64, on spheres of several radii, centres and voxel sizes).
//!
//! Platonic solids go through [`mesh_to_volume`] as OpenVDB's do, so they are OpenVDB's
//! grids bit for bit. OpenVDB builds boxes with mesh-to-volume too, which renormalizes the
//! values next to the surface and dilates its band by face neighbours; here a box's exact
//! signed distance is evaluated analytically. The two are not the same grid. What
//! capi-tests/tools/level_set.cpp checks against OpenVDB for boxes: where both are
//! active, at least 98% of the values agree to 1e-4 voxel and none differs by more than
//! 0.6 voxel (renormalization moves values near sharp edges); a voxel active only in
//! OpenVDB lies within 0.05 voxel of the band's edge (oxvdb keeps band voxels around
//! convex edges and corners that OpenVDB leaves out); every value has OpenVDB's sign
//! where |OpenVDB's value| exceeds 1e-4 voxel; the result passes OpenVDB's level-set
//! checks 1-8, and check 9 (|grad| = 1 at zero crossings) fails on no more voxels than
//! OpenVDB's own grid.

use glam::{DVec3, Vec3};
use rayon::prelude::*;

use crate::math::stencil::Real;
use crate::math::{Coord, Transform};
use crate::tree::{Grid, Leaf, Lower, Node, Tree543};

use super::flood_fill::{SignedValue, signed_flood_fill};
use super::mesh::PolygonMesh;
use super::mesh_to_volume::{MeshToVolumeError, MeshToVolumeOptions, mesh_to_volume};

/// Floating-point value types a level set can hold (f32, f64).
pub trait LevelSetValue: Real + SignedValue + std::ops::Div<Output = Self> {
    /// Square root.
    fn sqrt(self) -> Self;
    /// `floor(self)` as an integer (OpenVDB's `math::Floor`).
    fn floor_i32(self) -> i32;
    /// `ceil(self)` as an integer (OpenVDB's `math::Ceil`).
    fn ceil_i32(self) -> i32;
    /// Conversion from f32 (exact).
    fn from_f32(v: f32) -> Self;
}

macro_rules! level_set_value {
    ($t:ty) => {
        impl LevelSetValue for $t {
            #[inline(always)]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            #[inline(always)]
            fn floor_i32(self) -> i32 {
                <$t>::floor(self) as i32
            }
            #[inline(always)]
            fn ceil_i32(self) -> i32 {
                <$t>::ceil(self) as i32
            }
            #[inline(always)]
            fn from_f32(v: f32) -> Self {
                v as $t
            }
        }
    };
}
level_set_value!(f32);
level_set_value!(f64);

/// Why a level set could not be made.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum LevelSetError {
    /// The voxel size is not positive (or not finite).
    VoxelSize(f64),
    /// The half width is not above one voxel (or not finite).
    HalfWidth(f64),
    /// The radius or scale is not positive (or not finite).
    Size(f64),
    /// A center or box corner is not finite, or a box is empty.
    Bounds,
    /// A platonic solid has 4, 6, 8, 12 or 20 faces.
    FaceCount(u32),
    /// The shape spans more than 2^30 voxels along an axis.
    TooLarge,
}

impl std::fmt::Display for LevelSetError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LevelSetError::VoxelSize(v) => write!(f, "voxel size must be positive, not {v}"),
            LevelSetError::HalfWidth(w) => {
                write!(f, "half width must be larger than one voxel, not {w}")
            }
            LevelSetError::Size(s) => write!(f, "radius or scale must be positive, not {s}"),
            LevelSetError::Bounds => {
                f.write_str("center and box corners must be finite, box min below max")
            }
            LevelSetError::FaceCount(n) => {
                write!(f, "a platonic solid has 4, 6, 8, 12 or 20 faces, not {n}")
            }
            LevelSetError::TooLarge => f.write_str("the shape spans more than 2^30 voxels"),
        }
    }
}

impl std::error::Error for LevelSetError {}

/// Index ranges of a rasterization: x in `[x.0, x.1)`, y and z in `[.0, .1]` (OpenVDB's
/// sphere loops; the other shapes pass generous ranges).
#[derive(Clone, Copy)]
struct Bounds {
    x: (i32, i32),
    y: (i32, i32),
    z: (i32, i32),
}

impl Bounds {
    /// The voxels within `margin` of the index-space box `lo..hi`.
    fn around(lo: DVec3, hi: DVec3, margin: f64) -> Result<Bounds, LevelSetError> {
        let (lo, hi) = (lo - margin, hi + margin);
        let limit = (1u32 << 30) as f64;
        if !(lo.is_finite() && hi.is_finite())
            || lo.abs().max_element() > limit
            || hi.abs().max_element() > limit
        {
            return Err(LevelSetError::TooLarge);
        }
        let (l, h) = (lo.floor().as_ivec3(), hi.ceil().as_ivec3());
        Ok(Bounds {
            x: (l.x, h.x + 1),
            y: (l.y, h.y),
            z: (l.z, h.z),
        })
    }
}

/// The band of a signed distance field (in voxel units, 1-Lipschitz): each voxel of
/// `bounds` with `|d| < w` becomes active with value `dx * d`; leaves are created only
/// where the band is, their other voxels inactive `background`. `column(i, j)` prepares
/// what `eval(&column, k)` needs along one z column.
fn rasterize<T, P, FC, FE>(
    bounds: Bounds,
    w: T,
    dx: T,
    background: T,
    column: FC,
    eval: FE,
) -> Tree543<T>
where
    T: LevelSetValue,
    FC: Fn(i32, i32) -> P + Sync,
    FE: Fn(&P, i32) -> T + Sync,
{
    let lower_dim = Lower::<T>::DIM as i32;
    let blocks = |(a, b): (i32, i32)| {
        let (a, b) = (a.div_euclid(lower_dim), b.div_euclid(lower_dim));
        a..=b
    };
    let columns: Vec<(i32, i32)> = blocks((bounds.x.0, bounds.x.1 - 1))
        .flat_map(|bx| blocks(bounds.y).map(move |by| (bx, by)))
        .collect();
    let kb0 = bounds.z.0.div_euclid(lower_dim);
    let lowers: Vec<Box<Lower<T>>> = columns
        .into_par_iter()
        .flat_map_iter(|(bx, by)| {
            let mut stack: Vec<Option<Box<Lower<T>>>> = Vec::new();
            let xs = (bx * lower_dim).max(bounds.x.0)..(bx * lower_dim + lower_dim).min(bounds.x.1);
            for i in xs {
                let ys = (by * lower_dim).max(bounds.y.0)
                    ..=(by * lower_dim + lower_dim - 1).min(bounds.y.1);
                for j in ys {
                    let p = column(i, j);
                    let mut k = bounds.z.0;
                    while k <= bounds.z.1 {
                        // One leaf's stretch of the column: the band voxels, then one write.
                        let end = (k | 7).min(bounds.z.1);
                        let start = k;
                        let mut band = [(0i32, T::default()); 8];
                        let mut n = 0;
                        while k <= end {
                            let v = eval(&p, k);
                            let d = v.abs();
                            if d < w {
                                band[n] = (k, dx * v);
                                n += 1;
                                k += 1;
                            } else {
                                k += 1 + (d - w).floor_i32();
                            }
                        }
                        if n == 0 {
                            continue;
                        }
                        let slot = (start.div_euclid(lower_dim) - kb0) as usize;
                        if stack.len() <= slot {
                            stack.resize_with(slot + 1, || None);
                        }
                        let lower = stack[slot].get_or_insert_with(|| {
                            Box::new(Lower::<T>::new_filled(
                                Coord::new(i, j, start),
                                background,
                                false,
                            ))
                        });
                        let leaf = lower.touch_leaf(Coord::new(i, j, start));
                        for &(z, value) in &band[..n] {
                            let offset =
                                <Lower<T> as Node>::Leaf::coord_to_offset(Coord::new(i, j, z));
                            leaf.set_value_at(offset, value);
                            leaf.set_active_at(offset, true);
                        }
                    }
                }
            }
            stack.into_iter().flatten()
        })
        .collect();
    Tree543::from_lowers(background, lowers)
}

/// The grid around a rasterized band: flood-filled, voxel size `dx`, class "level set".
fn level_set_grid<T: LevelSetValue>(mut tree: Tree543<T>, dx: T) -> Grid<T> {
    signed_flood_fill(&mut tree);
    let mut grid = Grid::new(tree.background());
    grid.tree = tree;
    grid.transform = Transform::from_voxel_size(dx.to_f64()).expect("voxel size checked positive");
    grid.metadata.insert("class", "level set");
    grid
}

/// Checks voxel size and half width as OpenVDB does.
fn check_band(voxel_size: f64, half_width: f64) -> Result<(), LevelSetError> {
    if !(voxel_size > 0.0 && voxel_size.is_finite()) {
        return Err(LevelSetError::VoxelSize(voxel_size));
    }
    if !(half_width > 1.0 && half_width.is_finite()) {
        return Err(LevelSetError::HalfWidth(half_width));
    }
    Ok(())
}

/// OpenVDB's background of a level set: `voxel_size * half_width`, in double, rounded.
fn band_background<T: LevelSetValue>(dx: T, w: T) -> T {
    T::from_f64(dx.to_f64() * w.to_f64())
}

/// A narrow-band level set of the sphere of `radius` around `center` (world units),
/// `half_width` voxels on each side of the surface (OpenVDB's `createLevelSetSphere`;
/// the same band and values, bit for bit). A sphere under 1.5 voxels in radius gives an
/// empty grid, as OpenVDB's.
pub fn level_set_sphere<T: LevelSetValue>(
    radius: f32,
    center: [f32; 3],
    voxel_size: f32,
    half_width: f32,
) -> Result<Grid<T>, LevelSetError> {
    if !(radius > 0.0 && radius.is_finite()) {
        return Err(LevelSetError::Size(radius as f64));
    }
    check_band(voxel_size as f64, half_width as f64)?;
    if !center.iter().all(|c| c.is_finite()) {
        return Err(LevelSetError::Bounds);
    }
    let (dx, w) = (T::from_f32(voxel_size), T::from_f32(half_width));
    let background = band_background(dx, w);
    let r0 = T::from_f32(radius) / dx;
    let rmax = r0 + w;
    let c = center.map(|v| T::from_f32(v) / dx);
    let limit = T::from_f64((1u32 << 30) as f64);
    if c.iter().any(|&v| v.abs() + rmax > limit) {
        return Err(LevelSetError::TooLarge);
    }
    let tree = if r0 < T::from_f64(1.5) {
        Tree543::new(background)
    } else {
        let range = |v: T| ((v - rmax).floor_i32(), (v + rmax).ceil_i32());
        let bounds = Bounds {
            x: range(c[0]),
            y: range(c[1]),
            z: range(c[2]),
        };
        let sq = |v: T| v * v;
        rasterize(
            bounds,
            w,
            dx,
            background,
            |i, j| sq(T::from_f64(j as f64) - c[1]) + sq(T::from_f64(i as f64) - c[0]),
            |&x2y2, k| (x2y2 + sq(T::from_f64(k as f64) - c[2])).sqrt() - r0,
        )
    };
    Ok(level_set_grid(tree, dx))
}

/// The analytic band of a sphere of `radius` voxels at the origin, values in voxels,
/// background `half_width`, not flood-filled (the inside stays +background): the
/// workload of the benchmarks and examples. Distances are computed in double precision
/// and rounded, band voxels those with |rounded distance| < `half_width`.
pub fn narrow_band_sphere(radius: f32, half_width: f32) -> Tree543<f32> {
    let (r, w) = (radius as f64, half_width as f64);
    let outer = (r + w).ceil() as i32;
    let bounds = Bounds {
        x: (-outer, outer + 1),
        y: (-outer, outer),
        z: (-outer, outer),
    };
    let sq = |v: i32| (v as f64).powi(2);
    rasterize(
        bounds,
        half_width,
        1.0,
        half_width,
        |i, j| sq(i) + sq(j),
        |&xy2, k| ((xy2 + sq(k)).sqrt() - r) as f32,
    )
}

/// A narrow-band level set of the axis-aligned box `min..max` (world units), the box of
/// OpenVDB's `createLevelSetBox` with a linear transform of `voxel_size`, as its exact
/// signed distance (the module notes say how far it agrees with OpenVDB's grid).
pub fn level_set_box<T: LevelSetValue>(
    min: [f64; 3],
    max: [f64; 3],
    voxel_size: f64,
    half_width: f64,
) -> Result<Grid<T>, LevelSetError> {
    check_band(voxel_size, half_width)?;
    let (lo, hi) = (DVec3::from(min), DVec3::from(max));
    if !(lo.is_finite() && hi.is_finite() && lo.cmplt(hi).all()) {
        return Err(LevelSetError::Bounds);
    }
    let (dx, w) = (T::from_f64(voxel_size), T::from_f64(half_width));
    let (lo, hi) = (lo / voxel_size, hi / voxel_size);
    let (mid, half) = ((lo + hi) * 0.5, (hi - lo) * 0.5);
    let bounds = Bounds::around(lo, hi, half_width + 1.0)?;
    let tree = rasterize(
        bounds,
        w,
        dx,
        band_background(dx, w),
        |i, j| (i as f64, j as f64),
        |&(x, y), k| {
            let q = (DVec3::new(x, y, k as f64) - mid).abs() - half;
            T::from_f64(q.max(DVec3::ZERO).length() + q.max_element().min(0.0))
        },
    );
    Ok(level_set_grid(tree, dx))
}

/// A mesh: vertices and polygons (vertex indices).
type Mesh = (Vec<[f32; 3]>, Vec<Vec<usize>>);

/// The unit platonic solid with `faces` faces as OpenVDB's `createLevelSetPlatonic`
/// defines it (the same vertices, single precision): vertices and faces.
// The literals are OpenVDB's, digit for digit, so both round to the same f32 values.
#[allow(clippy::excessive_precision)]
fn platonic_mesh(faces: u32) -> Result<Mesh, LevelSetError> {
    let (v, f): (&[[f32; 3]], &[&[usize]]) = match faces {
        4 => (
            &[
                [0.0, 1.0, 0.0],
                [-0.942810297, -0.333329707, 0.0],
                [0.471405149, -0.333329707, 0.816497624],
                [0.471405149, -0.333329707, -0.816497624],
            ],
            &[&[0, 2, 3], &[0, 3, 1], &[0, 1, 2], &[1, 3, 2]],
        ),
        6 => (
            &[
                [-0.5, -0.5, -0.5],
                [0.5, -0.5, -0.5],
                [0.5, -0.5, 0.5],
                [-0.5, -0.5, 0.5],
                [-0.5, 0.5, -0.5],
                [0.5, 0.5, -0.5],
                [0.5, 0.5, 0.5],
                [-0.5, 0.5, 0.5],
            ],
            &[
                &[1, 0, 4, 5],
                &[2, 1, 5, 6],
                &[3, 2, 6, 7],
                &[0, 3, 7, 4],
                &[2, 3, 0, 1],
                &[5, 4, 7, 6],
            ],
        ),
        8 => (
            &[
                [0.0, 0.0, -1.0],
                [1.0, 0.0, 0.0],
                [0.0, 0.0, 1.0],
                [-1.0, 0.0, 0.0],
                [0.0, -1.0, 0.0],
                [0.0, 1.0, 0.0],
            ],
            &[
                &[0, 4, 3],
                &[0, 1, 4],
                &[1, 2, 4],
                &[2, 3, 4],
                &[0, 3, 5],
                &[0, 5, 1],
                &[1, 5, 2],
                &[2, 5, 3],
            ],
        ),
        12 => (
            &[
                [0.354437858, 0.487842113, -0.789344311],
                [0.573492587, -0.186338872, -0.78934437],
                [0.0, -0.603005826, -0.78934443],
                [-0.573492587, -0.186338872, -0.78934437],
                [-0.354437858, 0.487842113, -0.789344311],
                [-0.573492587, 0.789345026, -0.186338797],
                [-0.927930415, -0.301502913, -0.186338872],
                [0.0, -0.975683928, -0.186338902],
                [0.927930415, -0.301502913, -0.186338872],
                [0.573492587, 0.789345026, -0.186338797],
                [0.0, 0.975683868, 0.186338902],
                [-0.927930415, 0.301502913, 0.186338872],
                [-0.573492587, -0.789345026, 0.186338797],
                [0.573492587, -0.789345026, 0.186338797],
                [0.927930415, 0.301502913, 0.186338872],
                [0.0, 0.603005826, 0.78934443],
                [0.573492587, 0.186338872, 0.78934437],
                [0.354437858, -0.487842113, 0.789344311],
                [-0.354437858, -0.487842113, 0.789344311],
                [-0.573492587, 0.186338872, 0.78934437],
            ],
            // Pentagons (OpenVDB splits each into a quad and a triangle).
            &[
                &[0, 1, 2, 3, 4],
                &[0, 4, 5, 10, 9],
                &[0, 9, 14, 8, 1],
                &[1, 8, 13, 7, 2],
                &[2, 7, 12, 6, 3],
                &[3, 6, 11, 5, 4],
                &[5, 11, 19, 15, 10],
                &[6, 12, 18, 19, 11],
                &[7, 13, 17, 18, 12],
                &[8, 14, 16, 17, 13],
                &[9, 10, 15, 16, 14],
                &[15, 19, 18, 17, 16],
            ],
        ),
        20 => (
            &[
                [0.0, 0.0, -1.0],
                [0.0, 0.894427359, -0.447213143],
                [0.850650847, 0.276393682, -0.447213203],
                [0.525731206, -0.723606944, -0.447213262],
                [-0.525731206, -0.723606944, -0.447213262],
                [-0.850650847, 0.276393682, -0.447213203],
                [-0.525731206, 0.723606944, 0.447213262],
                [-0.850650847, -0.276393682, 0.447213203],
                [0.0, -0.894427359, 0.447213143],
                [0.850650847, -0.276393682, 0.447213203],
                [0.525731206, 0.723606944, 0.447213262],
                [0.0, 0.0, 1.0],
            ],
            &[
                &[2, 0, 1],
                &[3, 0, 2],
                &[4, 0, 3],
                &[5, 0, 4],
                &[1, 0, 5],
                &[6, 1, 5],
                &[7, 5, 4],
                &[8, 4, 3],
                &[9, 3, 2],
                &[10, 2, 1],
                &[10, 1, 6],
                &[6, 5, 7],
                &[7, 4, 8],
                &[8, 3, 9],
                &[9, 2, 10],
                &[6, 11, 10],
                &[10, 11, 9],
                &[9, 11, 8],
                &[8, 11, 7],
                &[7, 11, 6],
            ],
        ),
        n => return Err(LevelSetError::FaceCount(n)),
    };
    Ok((v.to_vec(), f.iter().map(|f| f.to_vec()).collect()))
}

/// A narrow-band level set of the platonic solid with `faces` faces (4 tetrahedron,
/// 6 cube, 8 octahedron, 12 dodecahedron, 20 icosahedron), OpenVDB's unit solid scaled by
/// `scale` and moved to `center` (world units), made as OpenVDB's
/// `createLevelSetPlatonic` makes it: the solid's mesh (each dodecahedron pentagon a quad
/// and a triangle) through [`mesh_to_volume`] with `half_width` voxels on both sides.
pub fn level_set_platonic<T: LevelSetValue>(
    faces: u32,
    scale: f32,
    center: [f32; 3],
    voxel_size: f32,
    half_width: f32,
) -> Result<Grid<T>, LevelSetError> {
    let (vertices, polygons) = platonic_mesh(faces)?;
    if !(scale > 0.0 && scale.is_finite()) {
        return Err(LevelSetError::Size(scale as f64));
    }
    check_band(voxel_size as f64, half_width as f64)?;
    if !center.iter().all(|c| c.is_finite()) {
        return Err(LevelSetError::Bounds);
    }
    // World vertices in single precision, as OpenVDB computes them.
    let points = vertices
        .iter()
        .map(|v| Vec3::from_array(std::array::from_fn(|a| scale * v[a] + center[a])))
        .collect();
    let mut mesh = PolygonMesh {
        points,
        triangles: Vec::new(),
        quads: Vec::new(),
    };
    for f in &polygons {
        let f: Vec<u32> = f.iter().map(|&i| i as u32).collect();
        match *f.as_slice() {
            [a, b, c] => mesh.triangles.push([a, b, c]),
            [a, b, c, d] => mesh.quads.push([a, b, c, d]),
            [a, b, c, d, e] => {
                mesh.quads.push([a, b, c, d]);
                mesh.triangles.push([a, d, e]);
            }
            _ => unreachable!("platonic faces have 3 to 5 corners"),
        }
    }
    let transform = Transform::from_voxel_size(voxel_size as f64)
        .map_err(|_| LevelSetError::VoxelSize(voxel_size as f64))?;
    let options = MeshToVolumeOptions {
        exterior_width: half_width,
        interior_width: half_width,
        ..MeshToVolumeOptions::default()
    };
    let grid = mesh_to_volume::<T>(&mesh, &transform, &options).map_err(|e| match e {
        MeshToVolumeError::VoxelSize(v) => LevelSetError::VoxelSize(v),
        _ => LevelSetError::TooLarge,
    })?;
    Ok(grid.grid)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_matches_brute_force() {
        let (r, w) = (6.5f32, 2.0f32);
        let tree = narrow_band_sphere(r, w);
        let mut count = 0;
        for x in -10..=10 {
            for y in -10..=10 {
                for z in -10..=10 {
                    let d = (((x * x + y * y + z * z) as f64).sqrt() - r as f64) as f32;
                    let c = Coord::new(x, y, z);
                    if d.abs() < w {
                        count += 1;
                        assert_eq!(tree.probe_value(c), (d, true), "{c}");
                    } else {
                        assert_eq!(tree.probe_value(c), (w, false), "{c}");
                    }
                }
            }
        }
        assert_eq!(tree.active_voxel_count(), count);
    }

    #[test]
    fn sphere_band_values_and_signs() {
        let g = level_set_sphere::<f32>(5.0, [1.0, -2.0, 3.0], 0.5, 3.0).unwrap();
        assert_eq!(g.tree.background(), 1.5);
        assert_eq!(g.metadata.get_str("class"), Some("level set"));
        assert_eq!(g.tree.probe_value(Coord::new(2, -4, 6)), (-1.5, false));
        for item in g.tree.iter_value_on() {
            let p = item.coord.to_dvec3() * 0.5 - DVec3::new(1.0, -2.0, 3.0);
            assert!((item.value as f64 - (p.length() - 5.0)).abs() < 1e-5);
            assert!(item.value.abs() < 1.5);
        }
        assert!(
            level_set_sphere::<f32>(0.5, [0.0; 3], 1.0, 3.0)
                .unwrap()
                .tree
                .leaf_count()
                == 0
        );
        assert_eq!(
            level_set_sphere::<f32>(5.0, [0.0; 3], 1.0, 1.0).err(),
            Some(LevelSetError::HalfWidth(1.0))
        );
    }

    #[test]
    fn platonic_solids_are_level_sets_of_their_meshes() {
        for faces in [4, 6, 8, 12, 20] {
            let g = level_set_platonic::<f32>(faces, 10.0, [0.5, 0.0, -1.0], 0.5, 3.0).unwrap();
            assert!(g.tree.active_voxel_count() > 0, "{faces}");
            assert!(g.tree.get_value(Coord::new(1, 0, -2)) < 0.0, "{faces}");
        }
        assert_eq!(
            level_set_platonic::<f32>(7, 1.0, [0.0; 3], 0.1, 3.0).err(),
            Some(LevelSetError::FaceCount(7))
        );
    }
}

//! Polygon meshes to narrow-band signed (or unsigned) distance fields: OpenVDB's
//! `tools::meshToVolume` (`meshToLevelSet`, `meshToSignedDistanceField`,
//! `meshToUnsignedDistanceField`), step for step and in its arithmetic.
//!
//! The steps, one file each:
//! 1. [`voxelize`]: the voxels near each triangle get the squared index-space distance
//!    to the nearest primitive and its index (a quad is the triangles (a, b, c) and
//!    (a, d, c); points are in index space rounded to f32, distances in double).
//! 2. [`sign`]: inside or outside for each voxel of that shell, by OpenVDB's exterior
//!    sweeps and flood ([`SignMode::Sweep`]: needs a closed surface, which need not be
//!    manifold; self-intersections and any polygon orientation are fine), or by a
//!    caller's inside test at each voxel (the crate's winding-number path); then the
//!    voxels of surfaces lying inside the solid are removed.
//! 3. [`band`]: values become world distances (negative inside), the inactive values and
//!    tiles take their side's background by a signed flood fill, and the band grows
//!    layer by layer with exact distances to the nearest primitives (those of the
//!    voxels nearby) until the requested widths; the values next to the surface are
//!    renormalized, and the band is trimmed to the widths.
//!
//! Where this differs from OpenVDB: when two primitives are exactly as close to a voxel
//! the smaller index is kept in every step (OpenVDB's threads may keep either in the
//! first step), so results are the same at any thread count; everything else is
//! computed as OpenVDB computes it, in the same order of operations.

// OpenVDB's comparisons are kept as written (`!(d > 0.75)` is true for NaN, `d <= 0.75`
// is not), so its NaN handling is kept too.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod band;
mod blocks;
mod geometry;
mod sign;
mod voxelize;

use std::fmt;

use glam::DVec3;

use crate::math::Transform;
use crate::tree::{Grid, Leaf, Tree543};

use super::flood_fill::signed_flood_fill_with_values;
use super::level_set::LevelSetValue;
use super::mesh::{MeshError, PolygonMesh};
use super::prune::prune_level_set_with_values;
use super::winding_number::WindingNumber;
use band::Widths;
use blocks::{Blocks, NO_PRIM, far};
use geometry::IndexMesh;

/// How the inside of the mesh is told from the outside.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub enum SignMode {
    /// OpenVDB's: voxels reachable from outside the mesh's bounding leaves without
    /// crossing the surface are outside. Right for closed surfaces (manifold or not,
    /// self-intersecting, nested); a hole lets the outside leak in.
    #[default]
    Sweep,
    /// The generalized winding number (`|w| >= 0.5` inside, [`WindingNumber`]) at each
    /// voxel next to the surface: survives holes, open patches, nested and overlapping
    /// shells and mixed orientations; see [`super::winding_number`]'s "Which sign mode
    /// for which mesh". Costs a hierarchical query per voxel of the shell.
    Winding,
}

/// The settings of [`mesh_to_volume`]; the defaults are OpenVDB's `meshToLevelSet`
/// with a half width of 3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshToVolumeOptions {
    /// Band width outside the surface, in voxels (positive, finite).
    pub exterior_width: f32,
    /// Band width inside, in voxels (positive); `f32::INFINITY` (or any width larger than
    /// the object) fills the whole inside with distances.
    pub interior_width: f32,
    /// An unsigned distance field (`meshToUnsignedDistanceField`): no sign, band
    /// `exterior_width` around the surface, grid class "unknown"; the mesh need not be
    /// closed.
    pub unsigned_distance: bool,
    /// How inside and outside are told apart (signed fields).
    pub sign: SignMode,
    /// Removes the voxels of surfaces that lie inside the solid (OpenVDB's
    /// `DISABLE_INTERSECTING_VOXEL_REMOVAL` when false).
    pub remove_intersecting_voxels: bool,
    /// Renormalizes the values next to the surface (`DISABLE_RENORMALIZATION` when
    /// false).
    pub renormalize: bool,
    /// Deactivates values beyond the widths when a width is under 4 voxels
    /// (`DISABLE_NARROW_BAND_TRIMMING` when false).
    pub trim_band: bool,
    /// Also returns each band voxel's closest primitive (OpenVDB's `polygonIndexGrid`).
    pub index_grid: bool,
}

impl Default for MeshToVolumeOptions {
    fn default() -> Self {
        MeshToVolumeOptions {
            exterior_width: 3.0,
            interior_width: 3.0,
            unsigned_distance: false,
            sign: SignMode::Sweep,
            remove_intersecting_voxels: true,
            renormalize: true,
            trim_band: true,
            index_grid: false,
        }
    }
}

/// What [`mesh_to_volume`] returns.
#[derive(Clone)]
pub struct MeshVolume<T: LevelSetValue> {
    /// The distance field: class "level set" (signed) or "unknown" (unsigned),
    /// background `exterior_width * voxel_size`, the mesh's transform.
    pub grid: Grid<T>,
    /// With [`MeshToVolumeOptions::index_grid`]: the index of the closest primitive
    /// (triangles first, then quads) at every voxel of the band before trimming;
    /// background -1.
    pub index_grid: Option<Grid<i32>>,
}

/// Why a mesh could not be converted.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshToVolumeError {
    /// The mesh has no faces, an index out of range or a non-finite point.
    Mesh(MeshError),
    /// The transform's voxels are not cubes.
    NonUniformVoxels,
    /// The voxel size is not positive and finite.
    VoxelSize(f64),
    /// A band width is not positive (the exterior one not finite either).
    BandWidth {
        /// The exterior width given.
        exterior: f32,
        /// The interior width given.
        interior: f32,
    },
}

impl fmt::Display for MeshToVolumeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshToVolumeError::Mesh(e) => e.fmt(f),
            MeshToVolumeError::NonUniformVoxels => {
                f.write_str("mesh to volume needs a transform with cubic voxels")
            }
            MeshToVolumeError::VoxelSize(v) => {
                write!(f, "voxel size must be positive and finite, not {v}")
            }
            MeshToVolumeError::BandWidth { exterior, interior } => write!(
                f,
                "band widths must be positive (exterior finite), not exterior {exterior}, \
                 interior {interior}"
            ),
        }
    }
}

impl std::error::Error for MeshToVolumeError {}

impl From<MeshError> for MeshToVolumeError {
    fn from(e: MeshError) -> Self {
        MeshToVolumeError::Mesh(e)
    }
}

/// How a signed conversion decides inside from outside.
#[derive(Clone, Copy)]
pub(crate) enum Sign<'a> {
    /// OpenVDB's exterior sweeps and flood, then its sign of the crossed voxels.
    Sweep,
    /// `inside(world point)` at each active voxel of the shell.
    Predicate(&'a (dyn Fn(DVec3) -> bool + Sync)),
}

/// Converts `mesh` (world space) into a distance field on `transform`'s voxels; see
/// the module documentation for the steps and [`MeshToVolumeOptions`] for the settings.
///
/// ```
/// use glam::Vec3;
/// use oxvdb::math::Transform;
/// use oxvdb::tools::{MeshToVolumeOptions, PolygonMesh, mesh_to_volume};
///
/// let p = |x: f32, y: f32, z: f32| Vec3::new(x, y, z);
/// let cube = PolygonMesh {
///     points: vec![p(0., 0., 0.), p(1., 0., 0.), p(1., 1., 0.), p(0., 1., 0.),
///                  p(0., 0., 1.), p(1., 0., 1.), p(1., 1., 1.), p(0., 1., 1.)],
///     triangles: vec![],
///     quads: vec![[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4],
///                 [2, 3, 7, 6], [1, 2, 6, 5], [0, 4, 7, 3]],
/// };
/// let xform = Transform::from_voxel_size(0.1)?;
/// let ls = mesh_to_volume::<f32>(&cube, &xform, &MeshToVolumeOptions::default())?.grid;
/// let centre = ls.tree.get_value(oxvdb::math::Coord::new(5, 5, 5));
/// assert!(centre < 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn mesh_to_volume<T: LevelSetValue>(
    mesh: &PolygonMesh,
    transform: &Transform,
    options: &MeshToVolumeOptions,
) -> Result<MeshVolume<T>, MeshToVolumeError> {
    match options.sign {
        // (An unsigned field has no sign to find.)
        SignMode::Winding if !options.unsigned_distance => {
            let winding = WindingNumber::new(mesh)?;
            let inside = |p: DVec3| winding.is_inside(p);
            convert(mesh, transform, options, Sign::Predicate(&inside))
        }
        _ => convert(mesh, transform, options, Sign::Sweep),
    }
}

fn convert<T: LevelSetValue>(
    mesh: &PolygonMesh,
    transform: &Transform,
    options: &MeshToVolumeOptions,
    sign: Sign<'_>,
) -> Result<MeshVolume<T>, MeshToVolumeError> {
    mesh.validate()?;
    let (exterior, interior) = (options.exterior_width, options.interior_width);
    if !(exterior > 0.0 && exterior.is_finite() && interior > 0.0) {
        return Err(MeshToVolumeError::BandWidth { exterior, interior });
    }
    if !transform.has_uniform_voxels() {
        return Err(MeshToVolumeError::NonUniformVoxels);
    }
    let voxel_size = transform.voxel_size().x;
    if !(voxel_size > 0.0 && voxel_size.is_finite()) {
        return Err(MeshToVolumeError::VoxelSize(voxel_size));
    }
    let signed = !options.unsigned_distance;
    let dx = T::from_f64(voxel_size);
    let ex = T::from_f32(exterior) * dx;
    let mut int = T::from_f32(interior);
    if int < far::<T>() {
        int = int * dx;
    }
    if !signed {
        int = T::default();
    }

    let mesh = IndexMesh::new(mesh, transform);
    let mut blocks = voxelize::voxelize::<T>(&mesh);
    if signed {
        match sign {
            Sign::Sweep => {
                sign::trace_exterior(&mut blocks);
                sign::sign_intersecting(&mut blocks, &mesh);
            }
            Sign::Predicate(inside) => sign::sign_by_predicate(&mut blocks, transform, inside),
        }
        if options.remove_intersecting_voxels {
            sign::remove_intersecting(&mut blocks);
        }
    }
    let grid = |tree: Tree543<T>| {
        let mut grid = Grid::new(ex);
        grid.tree = tree;
        grid.transform = *transform;
        grid.metadata
            .insert("class", if signed { "level set" } else { "unknown" });
        grid
    };
    if blocks.active_voxel_count() == 0 {
        return Ok(MeshVolume {
            grid: grid(Tree543::new(ex)),
            index_grid: options.index_grid.then(|| index_grid(&blocks, transform)),
        });
    }

    band::to_distances(&mut blocks, dx, !signed);
    // The tiles and inactive values: a signed flood fill, or the background.
    let mut tree = Tree543::<T>::new(ex);
    if signed {
        for b in &blocks.list {
            *tree.touch_leaf(b.origin()) = b.dist.clone();
        }
        signed_flood_fill_with_values(&mut tree, ex, int.negative());
        for b in &mut blocks.list {
            b.dist = tree.probe_leaf(b.origin()).expect("inserted").clone();
        }
    } else {
        for b in &mut blocks.list {
            for i in 0..blocks::SIZE {
                if !b.is_on(i) {
                    b.set(i, ex);
                }
            }
        }
    }

    let min_band = dx * T::from_f64(2.0);
    if int > min_band || ex > min_band {
        let widest = if int > ex { int } else { ex };
        let estimated = 2.0 * ((widest - min_band) / dx).to_f64().ceil();
        let max_passes = if estimated < u32::MAX as f64 {
            estimated as u64
        } else {
            u64::MAX
        };
        let widths = Widths {
            exterior: ex,
            interior: int,
            dx,
        };
        band::grow(&mut blocks, &tree, &mesh, widths, max_passes);
    }
    let index = options.index_grid.then(|| index_grid(&blocks, transform));

    if signed && options.renormalize {
        band::renormalize(&mut blocks, &tree, dx);
    }
    let inner = if signed { int } else { ex };
    let narrow = if int < ex { int } else { ex };
    let trim = options.trim_band && narrow < dx * T::from_f64(4.0);
    if trim {
        band::trim(&mut blocks, ex, inner);
    }
    for b in blocks.list {
        let origin = b.origin();
        *tree.touch_leaf(origin) = b.dist;
    }
    if trim {
        prune_level_set_with_values(&mut tree, ex, inner.negative())
            .expect("exterior positive, interior negative");
    }
    Ok(MeshVolume {
        grid: grid(tree),
        index_grid: index,
    })
}

/// The closest-primitive grid of the active voxels.
fn index_grid<T: LevelSetValue>(blocks: &Blocks<T>, transform: &Transform) -> Grid<i32> {
    let mut tree = Tree543::<i32>::new(NO_PRIM);
    for b in &blocks.list {
        let leaf = tree.touch_leaf(b.origin());
        for i in b.active() {
            leaf.set_value_at(i, b.prim[i]);
            leaf.set_active_at(i, true);
        }
    }
    let mut grid = Grid::new(NO_PRIM);
    grid.tree = tree;
    grid.transform = *transform;
    grid
}

#[cfg(test)]
mod tests;

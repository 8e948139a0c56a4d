//! Polygon meshes from caller arrays to level sets, unsigned distance fields and
//! closest-primitive grids (src/tools/mesh_to_volume/).

use glam::Vec3;

use crate::math::Transform;
use crate::tools::{
    self, LevelSetValue, MeshToVolumeError, MeshToVolumeOptions, MeshVolume, PolygonMesh, SignMode,
};

use super::boundary::{Out, boundary, slice};
use super::error::{Error, OXVDB_STATUS_INVALID_ARGUMENT, enum_arg, oxvdb_status};
use super::grid::{GridBody, oxvdb_grid_i32};
use super::handle::new_handle;
use super::types::CValue;

/// How a signed conversion tells inside from outside.
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_mesh_sign {
    /// OpenVDB's exterior sweeps: right for closed meshes (manifold or not,
    /// self-intersecting, nested); a hole lets the outside leak in.
    OXVDB_MESH_SIGN_SWEEP = 0,
    /// The generalized winding number: survives holes, open patches, nested and
    /// overlapping shells and mixed orientations (a hierarchical query per voxel next
    /// to the surface).
    OXVDB_MESH_SIGN_WINDING = 1,
}

/// The settings of a mesh conversion. NULL options mean
/// `oxvdb_mesh_to_volume_options_default`'s: OpenVDB's `meshToLevelSet` with a half width
/// of 3 voxels.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct oxvdb_mesh_to_volume_options {
    /// Band width outside the surface, in voxels: positive and finite (default 3).
    pub exterior_width: f32,
    /// Band width inside, in voxels: positive (default 3); INFINITY fills the whole
    /// inside with distances.
    pub interior_width: f32,
    /// An unsigned distance field (OpenVDB's `meshToUnsignedDistanceField`): band
    /// `exterior_width` on both sides, no sign, grid class "unknown"; the mesh need not
    /// be closed (default false).
    pub unsigned_distance: bool,
    /// An `oxvdb_mesh_sign` (default OXVDB_MESH_SIGN_SWEEP).
    pub sign: u32,
    /// Removes the voxels of surfaces lying inside the solid (default true).
    pub remove_intersecting_voxels: bool,
    /// Renormalizes the values next to the surface (default true).
    pub renormalize: bool,
    /// Deactivates values beyond the widths when a width is under 4 voxels (default true).
    pub trim_band: bool,
}

/// Writes the defaults to `*options_out`.
///
/// Ownership: writes the caller's struct. Threads: any thread.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_mesh_to_volume_options_default(
    options_out: *mut oxvdb_mesh_to_volume_options,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rule 1: pointer arguments are NULL or valid.
        let out = unsafe { Out::new(options_out, "options_out")? };
        let d = MeshToVolumeOptions::default();
        out.write(oxvdb_mesh_to_volume_options {
            exterior_width: d.exterior_width,
            interior_width: d.interior_width,
            unsigned_distance: d.unsigned_distance,
            sign: oxvdb_mesh_sign::OXVDB_MESH_SIGN_SWEEP as u32,
            remove_intersecting_voxels: d.remove_intersecting_voxels,
            renormalize: d.renormalize,
            trim_band: d.trim_band,
        });
        Ok(())
    })
}

impl From<MeshToVolumeError> for Error {
    fn from(e: MeshToVolumeError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

/// The engine options of `o` (NULL: the defaults).
fn options_of(
    o: Option<&oxvdb_mesh_to_volume_options>,
    index_grid: bool,
) -> Result<MeshToVolumeOptions, Error> {
    let Some(o) = o else {
        return Ok(MeshToVolumeOptions {
            index_grid,
            ..Default::default()
        });
    };
    use oxvdb_mesh_sign::*;
    let sign = enum_arg(
        o.sign,
        &[
            (OXVDB_MESH_SIGN_SWEEP as u32, SignMode::Sweep),
            (OXVDB_MESH_SIGN_WINDING as u32, SignMode::Winding),
        ],
        "sign",
        "an oxvdb_mesh_sign (OXVDB_MESH_SIGN_SWEEP or _WINDING)",
    )?;
    Ok(MeshToVolumeOptions {
        exterior_width: o.exterior_width,
        interior_width: o.interior_width,
        unsigned_distance: o.unsigned_distance,
        sign,
        remove_intersecting_voxels: o.remove_intersecting_voxels,
        renormalize: o.renormalize,
        trim_band: o.trim_band,
        index_grid,
    })
}

/// The caller's arrays as a mesh, checked (NULL with a nonzero count fails).
///
/// # Safety
/// Each pointer is NULL or points to its count of rows, unchanged during the call.
unsafe fn mesh_of(
    points: *const [f32; 3],
    n_points: usize,
    tris: *const [u32; 3],
    n_tris: usize,
    quads: *const [u32; 4],
    n_quads: usize,
) -> Result<PolygonMesh, Error> {
    // SAFETY: the caller's contract.
    let (points, tris, quads) = unsafe {
        (
            slice(points, n_points, "points")?,
            slice(tris, n_tris, "tris")?,
            slice(quads, n_quads, "quads")?,
        )
    };
    Ok(PolygonMesh {
        points: points.iter().map(|&p| Vec3::from_array(p)).collect(),
        triangles: tris.to_vec(),
        quads: quads.to_vec(),
    })
}

/// The transform of `voxel_size`, checked.
fn transform_of(voxel_size: f64) -> Result<Transform, Error> {
    if !(voxel_size > 0.0 && voxel_size.is_finite()) {
        return Err(Error::from(MeshToVolumeError::VoxelSize(voxel_size)));
    }
    Ok(Transform::from_voxel_size(voxel_size)?)
}

fn convert<T: LevelSetValue>(
    mesh: &PolygonMesh,
    voxel_size: f64,
    options: &MeshToVolumeOptions,
) -> Result<MeshVolume<T>, Error> {
    let xform = transform_of(voxel_size)?;
    Ok(tools::mesh_to_volume::<T>(mesh, &xform, options)?)
}

/// A new grid handle owning `grid`.
fn handle_of<T: CValue>(grid: crate::tree::Grid<T>) -> GridBody<T> {
    GridBody::from_grid(grid)
}

macro_rules! mesh_to_volume_api {
    ($s:ident, $t:ty) => { paste::paste! {
        use super::grid::[<oxvdb_grid_ $s>];

        #[doc = concat!(" Converts a mesh into a `", stringify!($t), "` narrow-band level set (or, with")]
        /// `unsigned_distance`, an unsigned distance field) on a linear transform of
        /// `voxel_size` (OpenVDB's `meshToLevelSet` / `meshToSignedDistanceField` /
        /// `meshToUnsignedDistanceField`): `points` in world space, triangles `tris` and
        /// quads `quads` (a quad (a, b, c, d) is the triangles (a, b, c), (a, d, c)) as
        /// indices into `points`; any polygon orientation. Active signed distances
        /// (world units, negative inside) within the band widths, inactive values and
        /// tiles the background `exterior_width * voxel_size` outside and minus the
        /// interior width inside, class "level set". Fails with
        /// OXVDB_STATUS_INVALID_ARGUMENT for a mesh without faces, an index out of
        /// range, a NaN or infinite coordinate, a voxel size that is not positive and
        /// finite, or a bad width; OXVDB_STATUS_INVALID_ENUM for an unknown sign mode.
        /// NULL `options`: the defaults; an array may be NULL when its count is 0.
        ///
        /// Ownership: borrows the arrays for the call; `*grid_out` is a new handle owned
        /// by the caller (free it with `_free`). Threads: may run on any thread; runs on
        /// the library's thread pool; the result does not depend on the thread count.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_mesh_to_level_set_ $s>](
            points: *const [f32; 3],
            n_points: usize,
            tris: *const [u32; 3],
            n_tris: usize,
            quads: *const [u32; 4],
            n_quads: usize,
            voxel_size: f64,
            options: *const oxvdb_mesh_to_volume_options,
            grid_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rule 1: pointer arguments are NULL or valid.
                let out = unsafe { Out::new(grid_out, "grid_out")? };
                // SAFETY: as above, the arrays hold their counts of rows.
                let mesh = unsafe { mesh_of(points, n_points, tris, n_tris, quads, n_quads)? };
                // SAFETY: header rule 1.
                let options = options_of(unsafe { options.as_ref() }, false)?;
                let volume = convert::<$t>(&mesh, voxel_size, &options)?;
                out.write(new_handle(handle_of(volume.grid)));
                Ok(())
            })
        }

        #[doc = concat!(" As `oxvdb_mesh_to_level_set_", stringify!($s), "`, and also the closest-primitive grid")]
        /// (OpenVDB's `polygonIndexGrid`): at each voxel of the band before trimming,
        /// the index of the nearest primitive, triangles first (0 to n_tris - 1), then
        /// quads; background -1, the same transform. On a tie the smaller index.
        ///
        /// Ownership: borrows the arrays for the call; `*grid_out` and `*index_out` are
        /// new handles owned by the caller, both written on success only. Threads: as
        /// `oxvdb_mesh_to_level_set_*`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_mesh_to_level_set_index_ $s>](
            points: *const [f32; 3],
            n_points: usize,
            tris: *const [u32; 3],
            n_tris: usize,
            quads: *const [u32; 4],
            n_quads: usize,
            voxel_size: f64,
            options: *const oxvdb_mesh_to_volume_options,
            grid_out: *mut *mut [<oxvdb_grid_ $s>],
            index_out: *mut *mut oxvdb_grid_i32,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rule 1: pointer arguments are NULL or valid.
                let out = unsafe { Out::new(grid_out, "grid_out")? };
                // SAFETY: as above.
                let index = unsafe { Out::new(index_out, "index_out")? };
                // SAFETY: as above, the arrays hold their counts of rows.
                let mesh = unsafe { mesh_of(points, n_points, tris, n_tris, quads, n_quads)? };
                // SAFETY: header rule 1.
                let options = options_of(unsafe { options.as_ref() }, true)?;
                let volume = convert::<$t>(&mesh, voxel_size, &options)?;
                let index_grid = volume.index_grid.expect("index grid asked for");
                out.write(new_handle(handle_of(volume.grid)));
                index.write(new_handle(handle_of(index_grid)));
                Ok(())
            })
        }
    }};
}

mesh_to_volume_api!(f32, f32);
mesh_to_volume_api!(f64, f64);

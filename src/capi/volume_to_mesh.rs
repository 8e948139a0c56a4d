//! Level sets to polygon meshes (src/tools/volume_to_mesh, OpenVDB's
//! `tools::volumeToMesh`): the mesh handle `oxvdb_mesh`, its counts and zero-copy views
//! of its point, triangle and quad arrays.

use crate::tools::{self, PolygonMesh, VolumeToMeshError, VolumeToMeshOptions};

use super::boundary::{Out, boundary};
use super::error::{Error, OXVDB_STATUS_INVALID_ARGUMENT, oxvdb_status};
use super::handle::{MESH, UNTYPED, body_ref, free, new_handle, tag};

/// How `_volume_to_mesh` meshes. NULL options mean `oxvdb_volume_to_mesh_options_default`'s:
/// isovalue 0, adaptivity 0, relaxation on, quads kept (OpenVDB's defaults).
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct oxvdb_volume_to_mesh_options {
    /// The value whose isosurface is meshed; not NaN.
    pub isovalue: f64,
    /// How much the mesh may coarsen where the surface is flat: 0 (one point per surface
    /// cell) to 1.
    pub adaptivity: f64,
    /// With adaptivity above 0, moves the points of triangles that face against the
    /// gradient (OpenVDB's `relaxDisorientedTriangles`).
    pub relax_disoriented_triangles: bool,
    /// Split every quad into two triangles: the mesh then has no quads.
    pub triangles_only: bool,
}

/// A polygon mesh in world space: points, triangles and quads (quad `[a, b, c, d]` is
/// the polygon a-b-c-d), faces counter-clockwise seen from outside.
///
/// Opaque: made by `oxvdb_grid_f32_volume_to_mesh` / `_f64_`, freed by `oxvdb_mesh_free`.
/// Never changed after it is made: every call but `_free` may run on any thread,
/// concurrently.
pub struct oxvdb_mesh {
    _opaque: [u8; 0],
}

// `oxvdb_mesh_points` hands out `glam::Vec3` rows as `float[3]`.
const _: () = assert!(size_of::<glam::Vec3>() == 12 && align_of::<glam::Vec3>() == 4);

impl super::handle::Kind for oxvdb_mesh {
    type Body = PolygonMesh;
    const TAG: u32 = tag(MESH, UNTYPED);
}

/// Writes the defaults (isovalue 0, adaptivity 0, relaxation on, quads kept) to
/// `*options_out`.
///
/// Ownership: writes the caller's struct. Threads: any thread.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_volume_to_mesh_options_default(
    options_out: *mut oxvdb_volume_to_mesh_options,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rule 1: pointer arguments are NULL or valid.
        let out = unsafe { Out::new(options_out, "options_out")? };
        let d = VolumeToMeshOptions::default();
        out.write(oxvdb_volume_to_mesh_options {
            isovalue: d.isovalue,
            adaptivity: d.adaptivity,
            relax_disoriented_triangles: d.relax_disoriented_triangles,
            triangles_only: d.triangles_only,
        });
        Ok(())
    })
}

impl From<VolumeToMeshError> for Error {
    fn from(e: VolumeToMeshError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

fn engine_options(o: Option<&oxvdb_volume_to_mesh_options>) -> VolumeToMeshOptions {
    o.map_or_else(VolumeToMeshOptions::default, |o| VolumeToMeshOptions {
        isovalue: o.isovalue,
        adaptivity: o.adaptivity,
        relax_disoriented_triangles: o.relax_disoriented_triangles,
        triangles_only: o.triangles_only,
    })
}

macro_rules! volume_to_mesh_api {
    ($s:ident) => {
        paste::paste! {
            use super::grid::[<oxvdb_grid_ $s>];

            /// The isosurface of `grid` at `options->isovalue` as a polygon mesh in world
            /// space (OpenVDB's `tools::volumeToMesh` with triangles and quads): at
            /// adaptivity 0 one point per surface cell and quads only; above 0 flat
            /// regions merge into larger polygons, some of them triangles. Faces are
            /// counter-clockwise seen from outside (toward positive values for a level
            /// set): the reverse of OpenVDB's order. A grid whose class is not "level
            /// set" is meshed as a density, facing toward lower values, as OpenVDB. An
            /// empty surface gives an empty mesh. Fails with
            /// OXVDB_STATUS_INVALID_ARGUMENT for a NaN isovalue, an adaptivity that is
            /// NaN or outside 0..1, or NaN or infinite values at the surface.
            ///
            /// Ownership: borrows `grid` for the call; `*mesh_out` is a new handle owned by
            /// the caller (free it with `oxvdb_mesh_free`). Threads: reads `grid`; runs on
            /// the library's thread pool; the result is the same at any thread count.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _volume_to_mesh>](
                grid: *const [<oxvdb_grid_ $s>],
                options: *const oxvdb_volume_to_mesh_options,
                mesh_out: *mut *mut oxvdb_mesh,
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (g, options, out) = unsafe {
                        (
                            body_ref(grid, "grid")?,
                            options.as_ref(),
                            Out::new(mesh_out, "mesh_out")?,
                        )
                    };
                    let mesh = tools::volume_to_mesh(&g.grid, &engine_options(options))?;
                    out.write(new_handle::<oxvdb_mesh>(mesh));
                    Ok(())
                })
            }
        }
    };
}

volume_to_mesh_api!(f32);
volume_to_mesh_api!(f64);

/// Frees the mesh. NULL is a no-op. The arrays `oxvdb_mesh_points`, `_triangles` and
/// `_quads` returned die with it.
///
/// Ownership: takes `mesh`; the pointer is dead afterwards. Threads: nothing else may use
/// the mesh (or its arrays) meanwhile or afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_mesh_free(mesh: *mut oxvdb_mesh) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2; nothing else uses the mesh (documented).
        unsafe { free(mesh, "mesh") }
    })
}

/// Writes `f(mesh)` to `*out`: the body of the count and array getters.
///
/// # Safety
/// Header rules 1 and 2.
unsafe fn write_of<R>(
    mesh: *const oxvdb_mesh,
    out: *mut R,
    name: &str,
    f: impl FnOnce(&PolygonMesh) -> R,
) -> Result<(), Error> {
    // SAFETY: forwarded from the caller.
    let (m, out) = unsafe { (body_ref(mesh, "mesh")?, Out::new(out, name)?) };
    out.write(f(m));
    Ok(())
}

/// The number of points of the mesh.
///
/// Ownership: borrows `mesh` for the call. Threads: reads `mesh`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_mesh_point_count(
    mesh: *const oxvdb_mesh,
    count_out: *mut usize,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2.
        unsafe { write_of(mesh, count_out, "count_out", |m| m.points.len()) }
    })
}

/// The number of triangles of the mesh.
///
/// Ownership: borrows `mesh` for the call. Threads: reads `mesh`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_mesh_triangle_count(
    mesh: *const oxvdb_mesh,
    count_out: *mut usize,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2.
        unsafe { write_of(mesh, count_out, "count_out", |m| m.triangles.len()) }
    })
}

/// The number of quads of the mesh.
///
/// Ownership: borrows `mesh` for the call. Threads: reads `mesh`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_mesh_quad_count(
    mesh: *const oxvdb_mesh,
    count_out: *mut usize,
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2.
        unsafe { write_of(mesh, count_out, "count_out", |m| m.quads.len()) }
    })
}

/// The mesh's points, `oxvdb_mesh_point_count` rows of x, y, z (world space), without a
/// copy: `*points_out` points into the mesh and stays valid until `oxvdb_mesh_free`;
/// do not write through it. With no points it is a non-NULL pointer not to be read.
///
/// Ownership: the array belongs to the mesh. Threads: reads `mesh`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_mesh_points(
    mesh: *const oxvdb_mesh,
    points_out: *mut *const [f32; 3],
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2. `glam::Vec3` is `repr(C)` x, y, z: three f32.
        unsafe { write_of(mesh, points_out, "points_out", |m| m.points.as_ptr().cast()) }
    })
}

/// The mesh's triangles, `oxvdb_mesh_triangle_count` rows of three point indices, without
/// a copy: valid until `oxvdb_mesh_free`, as `oxvdb_mesh_points`.
///
/// Ownership: the array belongs to the mesh. Threads: reads `mesh`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_mesh_triangles(
    mesh: *const oxvdb_mesh,
    triangles_out: *mut *const [u32; 3],
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2.
        unsafe {
            write_of(mesh, triangles_out, "triangles_out", |m| {
                m.triangles.as_ptr()
            })
        }
    })
}

/// The mesh's quads, `oxvdb_mesh_quad_count` rows of four point indices (the polygon
/// a-b-c-d), without a copy: valid until `oxvdb_mesh_free`, as `oxvdb_mesh_points`.
///
/// Ownership: the array belongs to the mesh. Threads: reads `mesh`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn oxvdb_mesh_quads(
    mesh: *const oxvdb_mesh,
    quads_out: *mut *const [u32; 4],
) -> oxvdb_status {
    boundary(|| {
        // SAFETY: header rules 1 and 2.
        unsafe { write_of(mesh, quads_out, "quads_out", |m| m.quads.as_ptr()) }
    })
}

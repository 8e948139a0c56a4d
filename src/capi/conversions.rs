//! Conversions of float and double grids (src/tools/level_set_util.rs, dense.rs,
//! clip.rs): level set to fog volume, interior mask, copies to and from a caller's dense
//! array, and clipping (OpenVDB's `tools::sdfToFogVolume`, `sdfInteriorMask`,
//! `copyToDense`, `copyFromDense`, `clip`).

use crate::math::Transform;
use crate::tools::{
    ClipError, DenseError, DenseLayout, ResampleError, SamplerKind, clip_box, clip_mask,
    copy_from_dense, copy_to_dense, resample_grid, resample_to_match, sdf_interior_mask,
    sdf_to_fog_volume,
};
use crate::tree::Grid;

use super::boundary::{Out, boundary, input, slice, slice_out};
use super::error::{
    Error, OXVDB_STATUS_BAD_BBOX, OXVDB_STATUS_BUFFER_TOO_SMALL, OXVDB_STATUS_INVALID_ARGUMENT,
    enum_arg, oxvdb_status,
};
use super::grid::{GridBody, oxvdb_grid_bool, oxvdb_grid_mask};
use super::handle::{body_mut, body_ref, new_handle};
use super::sampler::oxvdb_sampler;
use super::types::{oxvdb_bbox, oxvdb_mat34, oxvdb_vec3d};

/// The order of a dense array's values over a box of `nx * ny * nz` voxels.
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_dense_layout {
    /// x slowest, z fastest: value `(x * ny + y) * nz + z` (box-relative coordinates;
    /// OpenVDB's default `LayoutZYX`, C's `v[nx][ny][nz]`).
    OXVDB_DENSE_X_MAJOR = 0,
    /// z slowest, x fastest: value `(z * ny + y) * nx + x` (OpenVDB's `LayoutXYZ`,
    /// image stacks, Fortran order of `v(nx, ny, nz)`).
    OXVDB_DENSE_Z_MAJOR = 1,
}

impl From<DenseError> for Error {
    fn from(e: DenseError) -> Error {
        let status = match e {
            DenseError::EmptyBox => OXVDB_STATUS_BAD_BBOX,
            DenseError::TooSmall { .. } => OXVDB_STATUS_BUFFER_TOO_SMALL,
        };
        Error::new(status, e.to_string())
    }
}

impl From<ClipError> for Error {
    fn from(e: ClipError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

fn layout_arg(layout: u32) -> Result<DenseLayout, Error> {
    use oxvdb_dense_layout::*;
    enum_arg(
        layout,
        &[
            (OXVDB_DENSE_X_MAJOR as u32, DenseLayout::XMajor),
            (OXVDB_DENSE_Z_MAJOR as u32, DenseLayout::ZMajor),
        ],
        "dense layout",
        "an oxvdb_dense_layout (0 or 1)",
    )
}

impl From<ResampleError> for Error {
    fn from(e: ResampleError) -> Error {
        Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
    }
}

fn sampler_arg(sampler: u32) -> Result<SamplerKind, Error> {
    use oxvdb_sampler::*;
    enum_arg(
        sampler,
        &[
            (OXVDB_SAMPLER_POINT as u32, SamplerKind::Point),
            (OXVDB_SAMPLER_BOX as u32, SamplerKind::Box),
            (OXVDB_SAMPLER_QUADRATIC as u32, SamplerKind::Quadratic),
        ],
        "sampler",
        "an oxvdb_sampler (0, 1 or 2)",
    )
}

/// Fails unless `grid` has class "level set".
fn level_set<T: crate::tree::Value>(grid: &Grid<T>, what: &str) -> Result<(), Error> {
    if grid.metadata.get_str("class") != Some("level set") {
        return Err(Error::new(
            OXVDB_STATUS_INVALID_ARGUMENT,
            format!("{what}: the grid's class is not \"level set\""),
        ));
    }
    Ok(())
}

macro_rules! conversions_api {
    ($s:ident, $t:ty) => { paste::paste! {
        use super::grid::[<oxvdb_grid_ $s>];

        /// Turns the level set `grid` into a fog volume in place (OpenVDB's
        /// `tools::sdfToFogVolume`): the interior band becomes the ramp
        /// `phi / -|cutoff|`, 0 at the surface and 1 at depth `|cutoff|` (world units, as
        /// the values), active where positive; interior tiles become active tiles of 1;
        /// the rest inactive 0, the new background; the class becomes "fog volume". The
        /// cutoff is clamped to the band's most negative value: pass FLT_MAX / DBL_MAX
        /// (OpenVDB's default) to ramp across the whole interior band; a cutoff narrower
        /// than the band gives values above 1 beyond it, as in OpenVDB. Fails with
        /// OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, if the class is not
        /// "level set" or `cutoff` is NaN.
        ///
        /// Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
        /// library's thread pool; the result is the same at any thread count.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _sdf_to_fog_volume>](
            grid: *mut [<oxvdb_grid_ $s>],
            cutoff: $t,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                level_set(&g.grid, "fog volume")?;
                if cutoff.is_nan() {
                    return Err(Error::new(OXVDB_STATUS_INVALID_ARGUMENT, "the cutoff is NaN"));
                }
                sdf_to_fog_volume(g.grid_mut(), cutoff);
                Ok(())
            })
        }

        /// The interior of the signed distance field `grid` as a new bool grid (OpenVDB's
        /// `tools::sdfInteriorMask`): true and active at every voxel, active or not, whose
        /// value is below `iso` (clamped to the background minus 1e-8 for float, 1e-15
        /// for double), and at the internal nodes' tiles whose value at their origin is;
        /// false and inactive elsewhere; root tiles are dropped, as in OpenVDB. The mask
        /// has `grid`'s transform, no name and no metadata. Any grid class is accepted.
        /// Fails with OXVDB_STATUS_INVALID_ARGUMENT if `iso` is NaN.
        ///
        /// Ownership: `*mask_out` is a new handle owned by the caller; free it with
        /// `oxvdb_grid_bool_free`. Threads: reads `grid`; runs on the library's thread
        /// pool; the result is the same at any thread count.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _sdf_interior_mask>](
            grid: *const [<oxvdb_grid_ $s>],
            iso: $t,
            mask_out: *mut *mut oxvdb_grid_bool,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(mask_out, "mask_out")?) };
                if iso.is_nan() {
                    return Err(Error::new(OXVDB_STATUS_INVALID_ARGUMENT, "the isovalue is NaN"));
                }
                let mask = sdf_interior_mask(&g.grid, iso);
                out.write(new_handle::<oxvdb_grid_bool>(GridBody::from_grid(mask)));
                Ok(())
            })
        }

        /// Copies the value (active or not) of every voxel of `bbox` (inclusive, index
        /// space) from `grid` into the caller's array `data` of `len` values, in
        /// `layout` (OpenVDB's `tools::copyToDense`); values of `data` past the box's
        /// `nx * ny * nz` are left alone. Fails, writing nothing, with
        /// OXVDB_STATUS_BAD_BBOX for an empty box, OXVDB_STATUS_BUFFER_TOO_SMALL if the
        /// box has more voxels than `len`, OXVDB_STATUS_INVALID_ENUM for an unknown
        /// layout.
        ///
        /// Ownership: borrows `grid` and writes `data` (which must hold `len`
        /// initialized values; NULL only with `len` 0) for the call. Threads: reads `grid`; runs in parallel inside.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _copy_to_dense>](
            grid: *const [<oxvdb_grid_ $s>],
            bbox: oxvdb_bbox,
            layout: u32,
            data: *mut $t,
            len: usize,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let g = unsafe { body_ref(grid, "grid")? };
                let layout = layout_arg(layout)?;
                // SAFETY: header rule 1: `data` holds `len` initialized values (the doc's
                // contract), so the `MaybeUninit` view may be read as values.
                let out = unsafe {
                    &mut *(std::ptr::from_mut(slice_out(data, len, "data")?) as *mut [$t])
                };
                copy_to_dense(&g.grid.tree, bbox.into(), layout, out)?;
                Ok(())
            })
        }

        /// Copies every voxel of `bbox` from the caller's array `data` of `len` values
        /// in `layout` into `grid`, sparsified as OpenVDB's `tools::copyFromDense`:
        /// values within `tolerance` (>= 0) of the background become inactive background
        /// voxels, the others active; blocks that end up constant become tiles and
        /// constant lower and upper nodes tiles (their median value). Voxels outside the
        /// box keep their values. Fails, changing nothing, as `_copy_to_dense`, and with
        /// OXVDB_STATUS_INVALID_ARGUMENT for a negative or NaN tolerance.
        ///
        /// Ownership: borrows `grid` and reads `data` (which must hold `len` values) for
        /// the call. Threads: writes `grid`; runs in parallel inside.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _copy_from_dense>](
            grid: *mut [<oxvdb_grid_ $s>],
            bbox: oxvdb_bbox,
            layout: u32,
            data: *const $t,
            len: usize,
            tolerance: $t,
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let mut g = unsafe { body_mut(grid, "grid")? };
                let layout = layout_arg(layout)?;
                if tolerance.is_nan() || tolerance < 0.0 {
                    return Err(Error::new(
                        OXVDB_STATUS_INVALID_ARGUMENT,
                        format!("the tolerance must be at least 0, not {tolerance}"),
                    ));
                }
                // SAFETY: header rule 1: `data` holds `len` values.
                let values = unsafe { slice(data, len, "data")? };
                copy_from_dense(&mut g.grid_mut().tree, bbox.into(), layout, values, tolerance)?;
                Ok(())
            })
        }

        /// The part of `grid` inside the world-space box `[min, max]`
        /// (`keep_interior`) or outside it, as a new grid with `grid`'s transform, name
        /// and metadata (OpenVDB's `tools::clip(grid, bbox, keepInterior)`, node for
        /// node): the box covers the voxels from `floor` of its lowest corner in index
        /// space to `floor` of its highest. Kept voxels keep their values and states;
        /// the others become inactive background; internal tiles come out inactive (as
        /// in OpenVDB). For a level set (class "level set"), the interior counts as
        /// covered by the grid, so clipping keeps a closed solid. Fails with
        /// OXVDB_STATUS_INVALID_ARGUMENT if a corner is not finite, `min` is above `max`
        /// on some axis, or the box lies beyond the index range.
        ///
        /// Ownership: `*clipped_out` is a new handle owned by the caller; free it with
        /// `_free`. Threads: reads `grid`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _clip_box>](
            grid: *const [<oxvdb_grid_ $s>],
            min: oxvdb_vec3d,
            max: oxvdb_vec3d,
            keep_interior: bool,
            clipped_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, out) = unsafe { (body_ref(grid, "grid")?, Out::new(clipped_out, "clipped_out")?) };
                let clipped = clip_box(&g.grid, min.into(), max.into(), keep_interior)?;
                out.write(new_handle::<[<oxvdb_grid_ $s>]>(GridBody::from_grid(clipped)));
                Ok(())
            })
        }

        /// The part of `grid` where `mask` is active (`keep_interior`) or where it is
        /// not, as `_clip_box` but by a mask (OpenVDB's `tools::clip(grid, mask,
        /// keepInterior)`). `mask` must have `grid`'s transform (OpenVDB would resample
        /// it; this library refuses with OXVDB_STATUS_INVALID_ARGUMENT).
        ///
        /// Ownership: `*clipped_out` is a new handle owned by the caller; free it with
        /// `_free`. Threads: reads `grid` and `mask`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _clip_mask>](
            grid: *const [<oxvdb_grid_ $s>],
            mask: *const oxvdb_grid_mask,
            keep_interior: bool,
            clipped_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, m, out) = unsafe {
                    (body_ref(grid, "grid")?, body_ref(mask, "mask")?, Out::new(clipped_out, "clipped_out")?)
                };
                let clipped = clip_mask(&g.grid, &m.grid, keep_interior)?;
                out.write(new_handle::<[<oxvdb_grid_ $s>]>(GridBody::from_grid(clipped)));
                Ok(())
            })
        }

        /// `grid` resampled into the index space of the affine map `index_to_world`
        /// with `sampler` (an `oxvdb_sampler`), as OpenVDB's `tools::doResampleToMatch`
        /// (its `GridTransformer`, run serially): a new grid with that transform and
        /// `grid`'s background, name and metadata. Non-background tiles and every leaf
        /// are mapped, the output voxels they cover sampled (active where a stencil
        /// voxel is); a level set (class "level set") is clipped to its active voxels,
        /// pruned and signed-flood-filled. Bit-identical to OpenVDB where the maps'
        /// arithmetic is exact (dyadic voxel sizes and offsets), otherwise within the
        /// rounding of sample positions. Fails with OXVDB_STATUS_SINGULAR_TRANSFORM for
        /// a map that is not invertible, OXVDB_STATUS_INVALID_ENUM for an unknown
        /// sampler, OXVDB_STATUS_INVALID_ARGUMENT if the result would be too large.
        ///
        /// Ownership: `*resampled_out` is a new handle owned by the caller; free it with
        /// `_free`. Threads: reads `grid`; runs on the library's thread pool; the result
        /// is the same at any thread count.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _resample>](
            grid: *const [<oxvdb_grid_ $s>],
            index_to_world: *const oxvdb_mat34,
            sampler: u32,
            resampled_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, m, out) = unsafe {
                    (body_ref(grid, "grid")?, input(index_to_world, "index_to_world")?,
                     Out::new(resampled_out, "resampled_out")?)
                };
                let kind = sampler_arg(sampler)?;
                let transform = Transform::from_affine((*m).into())?;
                let r = resample_grid(&g.grid, transform, kind)?;
                out.write(new_handle::<[<oxvdb_grid_ $s>]>(GridBody::from_grid(r)));
                Ok(())
            })
        }

        /// As `_resample`, but a level set stays one, as OpenVDB's
        /// `tools::resampleToMatch` intends: OpenVDB rebuilds it through a mesh; this
        /// library resamples it with `sampler`, gives it a band of its old half width in
        /// voxels of the new size and renormalizes it (HJWENO5, TVD-RK1, 3 iterations),
        /// which agrees with OpenVDB's rebuild near the surface within about a tenth of
        /// a voxel. A level set needs uniform voxels in both transforms
        /// (OXVDB_STATUS_INVALID_ARGUMENT otherwise). Other grids: as `_resample`.
        ///
        /// Ownership: `*resampled_out` is a new handle owned by the caller; free it with
        /// `_free`. Threads: reads `grid`; runs on the library's thread pool; the result
        /// is the same at any thread count.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $s _resample_to_match>](
            grid: *const [<oxvdb_grid_ $s>],
            index_to_world: *const oxvdb_mat34,
            sampler: u32,
            resampled_out: *mut *mut [<oxvdb_grid_ $s>],
        ) -> oxvdb_status {
            boundary(|| {
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                let (g, m, out) = unsafe {
                    (body_ref(grid, "grid")?, input(index_to_world, "index_to_world")?,
                     Out::new(resampled_out, "resampled_out")?)
                };
                let kind = sampler_arg(sampler)?;
                let transform = Transform::from_affine((*m).into())?;
                let r = resample_to_match(&g.grid, transform, kind)?;
                out.write(new_handle::<[<oxvdb_grid_ $s>]>(GridBody::from_grid(r)));
                Ok(())
            })
        }
    }};
}

conversions_api!(f32, f32);
conversions_api!(f64, f64);

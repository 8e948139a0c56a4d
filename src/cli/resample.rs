//! `oxvdb resample`: the first grid of a file, float or double, resampled to a uniform
//! voxel size (OpenVDB's `tools::resampleToMatch` with a point, box or quadratic sampler;
//! a level set is resampled and renormalized, see `oxvdb::tools::resample_to_match`).
//! The index origin keeps its world position.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use oxvdb::math::Transform;
use oxvdb::tools::sampler::Interpolate;
use oxvdb::tools::{LevelSetValue, SamplerKind, resample_to_match};
use oxvdb::tree::Grid;

use super::CliResult;
use super::files::edit_first_float_grid;
use super::progress::CountBar;

/// The samplers, by their command-line names.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Sampler {
    /// The nearest voxel.
    Point,
    /// Trilinear.
    Box,
    /// Triquadratic.
    Quadratic,
}

/// Arguments of `oxvdb resample`.
#[derive(Args, Debug)]
pub struct ResampleArgs {
    /// The file to read (its first grid, float or double).
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The new voxel size (world units, positive).
    #[arg(long, value_name = "V")]
    pub voxel_size: f64,
    /// The interpolation.
    #[arg(long, value_enum, default_value_t = Sampler::Box)]
    pub sampler: Sampler,
}

/// Resamples `grid` in place.
fn resample<T: LevelSetValue + Interpolate>(grid: &mut Grid<T>, args: &ResampleArgs) -> CliResult {
    let shown = args.input.display();
    let transform = Transform::from_scale_translation(
        glam::DVec3::splat(args.voxel_size),
        grid.transform.translation(),
    )
    .map_err(|e| format!("--voxel-size {}: {e}", args.voxel_size))?;
    let kind = match args.sampler {
        Sampler::Point => SamplerKind::Point,
        Sampler::Box => SamplerKind::Box,
        Sampler::Quadratic => SamplerKind::Quadratic,
    };
    let bar = CountBar::new(format!("resampling {:?}", grid.name), 1, "grids");
    *grid = resample_to_match(grid, transform, kind)
        .map_err(|e| format!("{shown}: grid {:?}: {e}", grid.name))?;
    bar.inc();
    Ok(())
}

/// Runs `oxvdb resample`.
pub(crate) fn run(args: &ResampleArgs) -> CliResult {
    if !(args.voxel_size > 0.0 && args.voxel_size.is_finite()) {
        return Err(format!("--voxel-size must be positive, not {}", args.voxel_size).into());
    }
    edit_first_float_grid(
        &args.input,
        &args.output,
        "resample",
        |g| resample(g, args),
        |g| resample(g, args),
    )
}

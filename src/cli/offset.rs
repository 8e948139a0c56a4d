//! `oxvdb offset`: the surface of the first grid of a file, a float or double level set,
//! moved by a world distance (OpenVDB's `LevelSetFilter::offset`, steps of at most half
//! a voxel, each tracked). A positive distance grows the solid: the opposite of the
//! sign of OpenVDB's offset, which adds its value to the distance field.

use std::path::PathBuf;

use clap::Args;

use oxvdb::tools::{LevelSetFilter, LevelSetValue, TrackerOptions};
use oxvdb::tree::Grid;

use super::CliResult;
use super::files::edit_first_float_grid;
use super::progress::CountBar;

/// Arguments of `oxvdb offset`.
#[derive(Args, Debug)]
pub struct OffsetArgs {
    /// The file to read (its first grid, a float or double level set).
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// How far to move the surface, in world units: positive grows the solid (dilates),
    /// negative shrinks it. NOTE: the opposite of OpenVDB's LevelSetFilter::offset sign,
    /// where a positive offset shrinks the solid.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub distance: f64,
}

fn offset<T: LevelSetValue>(grid: &mut Grid<T>, args: &OffsetArgs) -> CliResult {
    let name = grid.name.clone();
    let shown = args.input.display();
    let mut f = LevelSetFilter::new(grid, TrackerOptions::default())
        .map_err(|e| format!("{shown}: grid {name:?}: {e}"))?;
    // OpenVDB's sign: its positive offset moves the surface inward.
    let d = T::from_f64(-args.distance);
    let steps = f
        .offset_steps(d)
        .map_err(|e| format!("--distance {}: {e}", args.distance))?;
    let bar = CountBar::new(format!("offsetting {name:?}"), steps as u64, "steps");
    f.offset_observed(d, &mut || bar.inc())?;
    Ok(())
}

/// Runs `oxvdb offset`.
pub(crate) fn run(args: &OffsetArgs) -> CliResult {
    if !args.distance.is_finite() {
        return Err("--distance must be a finite number".into());
    }
    edit_first_float_grid(
        &args.input,
        &args.output,
        "offset",
        |g| offset(g, args),
        |g| offset(g, args),
    )
}

//! `oxvdb to-fog`: the first grid of a file, a float or double level set, turned into a
//! fog volume (OpenVDB's `tools::sdfToFogVolume` with its default cutoff: a linear ramp
//! from 0 at the surface to 1 across the interior band, 1 in the interior tiles, 0
//! outside).

use std::path::PathBuf;

use clap::Args;

use oxvdb::tools::{FogValue, sdf_to_fog_volume};
use oxvdb::tree::Grid;

use super::CliResult;
use super::files::edit_first_float_grid;
use super::progress::CountBar;

/// Arguments of `oxvdb to-fog`.
#[derive(Args, Debug)]
pub struct ToFogArgs {
    /// The file to read (its first grid, a float or double level set).
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
}

/// Converts `grid`, which must have class "level set".
fn to_fog<T: FogValue>(grid: &mut Grid<T>, args: &ToFogArgs) -> CliResult {
    if grid.metadata.get_str("class") != Some("level set") {
        return Err(format!(
            "{}: grid {:?} is not a level set (its class is {:?})",
            args.input.display(),
            grid.name,
            grid.metadata.get_str("class").unwrap_or("unknown")
        )
        .into());
    }
    let bar = CountBar::new(format!("converting {:?}", grid.name), 1, "grids");
    sdf_to_fog_volume(grid, T::MAX);
    bar.inc();
    Ok(())
}

/// Runs `oxvdb to-fog`.
pub(crate) fn run(args: &ToFogArgs) -> CliResult {
    edit_first_float_grid(
        &args.input,
        &args.output,
        "to-fog",
        |g| to_fog(g, args),
        |g| to_fog(g, args),
    )
}

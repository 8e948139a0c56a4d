//! `oxvdb flood-fill`: signed flood fill of a level set (OpenVDB's `signedFloodFill`).

use std::path::{Path, PathBuf};

use clap::Args;

use oxvdb::tools::{LevelSetValue, signed_flood_fill};
use oxvdb::tree::Grid;

use super::CliResult;
use super::files::{FloatGridEdit, edit_first_float_grid};

/// Arguments of `oxvdb flood-fill`.
#[derive(Args, Debug)]
pub struct FloodFillArgs {
    /// The file to read (its first grid, float or double).
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
}

impl FloatGridEdit for FloodFillArgs {
    fn edit<T: LevelSetValue>(&self, grid: &mut Grid<T>, _input: &Path) -> CliResult {
        signed_flood_fill(&mut grid.tree);
        Ok(())
    }
}

/// Runs `oxvdb flood-fill`.
pub(crate) fn run(args: &FloodFillArgs) -> CliResult {
    edit_first_float_grid(&args.input, &args.output, "flood-fill", args)
}

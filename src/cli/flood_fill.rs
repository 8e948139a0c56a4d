//! `oxvdb flood-fill`: signed flood fill of a level set (OpenVDB's `signedFloodFill`).

use std::path::PathBuf;

use clap::Args;

use oxvdb::tools::signed_flood_fill;

use super::CliResult;
use super::files::edit_first_float_grid;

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

/// Runs `oxvdb flood-fill`.
pub(crate) fn run(args: &FloodFillArgs) -> CliResult {
    edit_first_float_grid(
        &args.input,
        &args.output,
        "flood-fill",
        |g| {
            signed_flood_fill(&mut g.tree);
            Ok(())
        },
        |g| {
            signed_flood_fill(&mut g.tree);
            Ok(())
        },
    )
}

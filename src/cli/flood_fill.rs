//! `oxvdb flood-fill`: signed flood fill of a level set (OpenVDB's `signedFloodFill`).

use std::path::PathBuf;

use clap::Args;

use oxvdb::io::AnyGrid;
use oxvdb::tools::signed_flood_fill;

use super::CliResult;
use super::files::{read_first_grid, write_grid};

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
    let mut first = read_first_grid(&args.input)?;
    match &mut first.grid {
        AnyGrid::Float(g) => signed_flood_fill(&mut g.tree),
        AnyGrid::Double(g) => signed_flood_fill(&mut g.tree),
        other => {
            return Err(format!(
                "{}: flood-fill needs a float or double grid, the first grid is {}",
                args.input.display(),
                other.value_type().name()
            )
            .into());
        }
    }
    write_grid(
        &args.output,
        &first.grid,
        Some(&first.info),
        first.file_metadata,
    )
}

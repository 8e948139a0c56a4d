//! `oxvdb prune`: OpenVDB's `tools::prune` (constant nodes become tiles, within a
//! tolerance) and, for level sets, `tools::pruneLevelSet` (inactive nodes become
//! +-background tiles).

use std::path::PathBuf;

use clap::Args;
use glam::Vec3;

use oxvdb::io::AnyGrid;
use oxvdb::tools::prune_level_set;

use super::CliResult;
use super::files::{read_first_grid, write_grid};

/// Arguments of `oxvdb prune`.
#[derive(Args, Debug)]
pub struct PruneArgs {
    /// The file to read (its first grid, any value type).
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// Nodes whose values differ by at most this (and share one state) become a tile of
    /// their median; integers round it, bool and mask grids ignore it.
    #[arg(long, value_name = "T", default_value_t = 0.0)]
    pub tolerance: f64,
}

/// Runs `oxvdb prune`.
pub(crate) fn run(args: &PruneArgs) -> CliResult {
    if !(args.tolerance >= 0.0 && args.tolerance.is_finite()) {
        return Err(format!(
            "--tolerance must be a finite value >= 0, not {}",
            args.tolerance
        )
        .into());
    }
    let mut first = read_first_grid(&args.input)?;
    let t = args.tolerance;
    let level_set = first.grid.metadata().get_str("class") == Some("level set");
    match &mut first.grid {
        AnyGrid::Float(g) => {
            g.tree.prune(t as f32);
            if level_set {
                prune_level_set(&mut g.tree)
                    .map_err(|e| format!("{}: {e}", args.input.display()))?;
            }
        }
        AnyGrid::Double(g) => {
            g.tree.prune(t);
            if level_set {
                prune_level_set(&mut g.tree)
                    .map_err(|e| format!("{}: {e}", args.input.display()))?;
            }
        }
        AnyGrid::Int32(g) => g.tree.prune(t.round().min(i32::MAX as f64) as i32),
        AnyGrid::Int64(g) => g.tree.prune(t.round().min(i64::MAX as f64) as i64),
        AnyGrid::Bool(g) => g.tree.prune(false),
        AnyGrid::Vec3s(g) => g.tree.prune(Vec3::splat(t as f32)),
        AnyGrid::Mask(g) => g.tree.prune(oxvdb::tree::ValueMask),
    }
    write_grid(
        &args.output,
        &first.grid,
        Some(&first.info),
        first.file_metadata,
    )
}

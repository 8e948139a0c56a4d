//! `oxvdb fog-to-sdf`: the first grid of a file, a float or double fog volume, turned
//! into a signed distance field at an isovalue by fast sweeping (OpenVDB's
//! `tools::fogToSdf`; negative inside, where the fog is above the isovalue).

use std::path::PathBuf;

use clap::Args;

use oxvdb::tools::{FastSweeping, SweepInput, SweepOptions, SweepValue};
use oxvdb::tree::Grid;

use super::CliResult;
use super::files::edit_first_float_grid;
use super::progress::CountBar;

/// Arguments of `oxvdb fog-to-sdf`.
#[derive(Args, Debug)]
pub struct FogToSdfArgs {
    /// The file to read (its first grid, a float or double fog volume).
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The fog value of the surface (vdb_tool's default).
    #[arg(long, value_name = "X", default_value_t = 0.5)]
    pub isovalue: f64,
    /// Fast-sweeping iterations, of 8 sweeps each (OpenVDB's default: 1).
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub iterations: u32,
}

/// Replaces `grid` by its distance field, with a progress bar over the iterations.
fn fog_to_sdf<T: SweepValue>(grid: &mut Grid<T>, args: &FogToSdfArgs) -> CliResult {
    let name = grid.name.clone();
    let shown = args.input.display();
    let fail = |e: oxvdb::tools::SweepError| format!("{shown}: grid {name:?}: {e}");
    if !args.isovalue.is_finite() {
        return Err(format!("--isovalue {}: must be finite", args.isovalue).into());
    }
    if args.iterations == 0 {
        return Err("--iterations 0: fast sweeping needs at least one".into());
    }
    let mut fs = FastSweeping::<T>::init_sdf(grid, T::from_f64(args.isovalue), SweepInput::Fog)
        .map_err(|e| {
            format!(
                "{} (is the isovalue {} inside the fog's range?)",
                fail(e),
                args.isovalue
            )
        })?;
    let bar = CountBar::new(
        format!("fast sweeping {name:?}"),
        args.iterations as u64,
        "iterations",
    );
    let options = SweepOptions {
        iterations: args.iterations,
        ..SweepOptions::default()
    };
    fs.sweep(options, &mut |_| bar.inc()).map_err(fail)?;
    let sdf = fs.into_sdf();
    *grid = sdf;
    Ok(())
}

/// Runs `oxvdb fog-to-sdf`.
pub(crate) fn run(args: &FogToSdfArgs) -> CliResult {
    edit_first_float_grid(
        &args.input,
        &args.output,
        "fog-to-sdf",
        |g| fog_to_sdf(g, args),
        |g| fog_to_sdf(g, args),
    )
}

//! `oxvdb filter`: the first grid of a file, a float or double level set, smoothed by
//! OpenVDB's `LevelSetFilter` (mean, median or Gaussian of a width, Laplacian or
//! mean-curvature flow), each iteration followed by the filter's tracking.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use oxvdb::tools::{LevelSetFilter, LevelSetValue, TrackerOptions};
use oxvdb::tree::Grid;

use super::CliResult;
use super::files::edit_first_float_grid;
use super::progress::CountBar;

/// The filters, by their command-line names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Op {
    /// Mean of 2N+1 values along each axis in turn (a box filter).
    Mean,
    /// Median of the (2N+1)^3 values around each voxel.
    Median,
    /// Four box filters.
    Gaussian,
    /// One step of Laplacian flow (dt = dx^2 / 6).
    Laplacian,
    /// One step of mean-curvature flow (dt = dx^2 / 3).
    MeanCurvature,
}

/// Arguments of `oxvdb filter`.
#[derive(Args, Debug)]
pub struct FilterArgs {
    /// The file to read (its first grid, a float or double level set).
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The filter.
    #[arg(long, value_enum)]
    pub op: Op,
    /// The filter's half width in voxels (mean, median, gaussian; default 1).
    #[arg(long, value_name = "N")]
    pub width: Option<u32>,
    /// How many times to apply the filter (each followed by tracking).
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub iterations: u32,
}

fn filter<T: LevelSetValue>(grid: &mut Grid<T>, args: &FilterArgs, width: u32) -> CliResult {
    let name = grid.name.clone();
    let shown = args.input.display();
    let mut f = LevelSetFilter::new(grid, TrackerOptions::default())
        .map_err(|e| format!("{shown}: grid {name:?}: {e}"))?;
    let bar = CountBar::new(
        format!("filtering {name:?} ({:?})", args.op),
        args.iterations as u64,
        "iterations",
    );
    for _ in 0..args.iterations {
        match args.op {
            Op::Mean => f.mean(width)?,
            Op::Median => f.median(width)?,
            Op::Gaussian => f.gaussian(width)?,
            Op::Laplacian => f.laplacian(),
            Op::MeanCurvature => f.mean_curvature(),
        }
        bar.inc();
    }
    Ok(())
}

/// Runs `oxvdb filter`.
pub(crate) fn run(args: &FilterArgs) -> CliResult {
    let width = match (args.op, args.width) {
        (Op::Laplacian | Op::MeanCurvature, Some(_)) => {
            return Err("--width applies to --op mean, median and gaussian only".into());
        }
        (_, Some(0)) => return Err("--width must be at least 1".into()),
        (_, w) => w.unwrap_or(1),
    };
    if args.iterations == 0 {
        return Err("--iterations must be at least 1".into());
    }
    edit_first_float_grid(
        &args.input,
        &args.output,
        "filter",
        |g| filter(g, args, width),
        |g| filter(g, args, width),
    )
}

//! `oxvdb renormalize`: the first grid of a file, a float or double level set, made a
//! signed distance field again on its band (OpenVDB's `LevelSetTracker::normalize`, then
//! its `prune`: voxels that left the band are turned off and the tree pruned).

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use oxvdb::math::finite_difference::BiasedScheme;
use oxvdb::tools::{LevelSetTracker, LevelSetValue, TrackerOptions};
use oxvdb::tree::Grid;

use super::CliResult;
use super::files::edit_first_float_grid;
use super::progress::CountBar;

/// The spatial schemes, by their command-line names.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Scheme {
    /// First-order one-sided differences.
    First,
    /// Second order.
    Second,
    /// Third order.
    Third,
    /// Fifth-order WENO.
    Weno5,
    /// Fifth-order Hamilton-Jacobi WENO (OpenVDB's default).
    Hjweno5,
}

impl From<Scheme> for BiasedScheme {
    fn from(s: Scheme) -> BiasedScheme {
        match s {
            Scheme::First => BiasedScheme::First,
            Scheme::Second => BiasedScheme::Second,
            Scheme::Third => BiasedScheme::Third,
            Scheme::Weno5 => BiasedScheme::Weno5,
            Scheme::Hjweno5 => BiasedScheme::HjWeno5,
        }
    }
}

/// Arguments of `oxvdb renormalize`.
#[derive(Args, Debug)]
pub struct RenormalizeArgs {
    /// The file to read (its first grid, a float or double level set).
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// Pseudo-time iterations (TVD-RK1 steps of 0.3 voxel).
    #[arg(long, value_name = "N", default_value_t = 3)]
    pub iterations: u32,
    /// The spatial differences.
    #[arg(long, value_enum, default_value_t = Scheme::Hjweno5)]
    pub scheme: Scheme,
    /// Russo and Smereka's sub-cell fix (beyond OpenVDB): voxels next to the surface
    /// keep it in place, so features a few voxels thin survive.
    #[arg(long)]
    pub subcell: bool,
}

/// Renormalizes `grid` (read from `input`) with a progress bar over the iterations, then
/// trims and prunes.
fn renormalize<T: LevelSetValue>(grid: &mut Grid<T>, args: &RenormalizeArgs) -> CliResult {
    let options = TrackerOptions {
        spatial: args.scheme.into(),
        iterations: args.iterations,
        subcell: args.subcell,
        ..TrackerOptions::default()
    };
    let name = grid.name.clone();
    let bar = CountBar::new(
        format!("renormalizing {name:?}"),
        args.iterations as u64,
        "iterations",
    );
    let shown = args.input.display();
    let mut tracker =
        LevelSetTracker::new(grid, options).map_err(|e| format!("{shown}: grid {name:?}: {e}"))?;
    tracker.normalize_observed(&mut || bar.inc());
    tracker.prune();
    Ok(())
}

/// Runs `oxvdb renormalize`.
pub(crate) fn run(args: &RenormalizeArgs) -> CliResult {
    edit_first_float_grid(
        &args.input,
        &args.output,
        "renormalize",
        |g| renormalize(g, args),
        |g| renormalize(g, args),
    )
}

//! `oxvdb advect IN OUT --velocity VEL.vdb [--velocity-grid NAME] --time T [--scheme
//! rk1|rk2|rk3]`: the first level set of IN moved through the velocity field of a vec3
//! grid for time T (OpenVDB's `LevelSetAdvection` with a `DiscreteField`: HJWENO5 upwind
//! differences, TVD Runge-Kutta in CFL sub-steps, the band re-tracked after each).

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};

use oxvdb::io::{AnyGrid, GridInfo, MetaMap, ValueType, VdbReader};
use oxvdb::tools::velocity_field::GridField;
use oxvdb::tools::{AdvectionOptions, LevelSetAdvection, LevelSetValue, TemporalScheme};
use oxvdb::tree::Grid;

use super::CliResult;
use super::files::write_grid;
use super::progress::CountBar;

/// The time integrations, by their command-line names.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Rk {
    /// Forward Euler, sub-steps of 0.3 voxel (over sqrt 3).
    Rk1,
    /// Second-order TVD Runge-Kutta, 0.9 voxel (OpenVDB's default).
    Rk2,
    /// Third-order TVD Runge-Kutta, 1.0 voxel.
    Rk3,
}

impl From<Rk> for TemporalScheme {
    fn from(r: Rk) -> TemporalScheme {
        match r {
            Rk::Rk1 => TemporalScheme::Rk1,
            Rk::Rk2 => TemporalScheme::Rk2,
            Rk::Rk3 => TemporalScheme::Rk3,
        }
    }
}

/// Arguments of `oxvdb advect`.
#[derive(Args, Debug)]
pub struct AdvectArgs {
    /// The file to read (its first float or double grid of class "level set").
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The file to write (the advected level set alone).
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The file holding the velocity field, a vec3 grid of world-space velocities
    /// (sampled trilinearly in world space, staggered if its class is "staggered").
    #[arg(long, value_name = "VEL.vdb")]
    pub velocity: PathBuf,
    /// The velocity grid's name (default: the first vec3 grid of VEL.vdb).
    #[arg(long, value_name = "NAME")]
    pub velocity_grid: Option<String>,
    /// How long to advect (negative: backward in time).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub time: f64,
    /// The time integration.
    #[arg(long, value_enum, default_value_t = Rk::Rk2)]
    pub scheme: Rk,
}

/// The first float or double level set of `path`, with how it was stored and the
/// file's metadata.
fn read_level_set(path: &Path) -> Result<(AnyGrid, GridInfo, MetaMap), String> {
    let shown = path.display();
    let mut reader = VdbReader::open(path).map_err(|e| format!("{shown}: {e}"))?;
    for i in 0..reader.grid_count() {
        let real = matches!(
            reader.grids()[i].value_type,
            Some(ValueType::Float | ValueType::Double)
        );
        if !real {
            continue;
        }
        let info = reader
            .read_grid_info(i)
            .map_err(|e| format!("{shown}: {e}"))?;
        if info.metadata.get_str("class") == Some("level set") {
            let grid = reader.read_grid(i).map_err(|e| format!("{shown}: {e}"))?;
            return Ok((grid, info, reader.metadata().clone()));
        }
    }
    Err(format!("{shown}: no float or double level-set grid"))
}

/// The velocity grid of `path`: the one named `name`, or the first vec3 grid.
fn read_velocity(path: &Path, name: Option<&str>) -> Result<Grid<glam::Vec3>, String> {
    let shown = path.display();
    let mut reader = VdbReader::open(path).map_err(|e| format!("{shown}: {e}"))?;
    let i = match name {
        Some(name) => {
            let i = reader.find(name).ok_or_else(|| {
                let names: Vec<String> = reader.grids().iter().map(|d| d.display_name()).collect();
                let held = if names.is_empty() {
                    "no grid".to_owned()
                } else {
                    names.join(", ")
                };
                format!("{shown}: no grid named {name:?} (the file holds {held})")
            })?;
            if reader.grids()[i].value_type != Some(ValueType::Vec3s) {
                return Err(format!(
                    "{shown}: grid {name:?} is not a vec3 grid (its tree is {})",
                    reader.grids()[i].tree_type
                ));
            }
            i
        }
        None => (0..reader.grid_count())
            .find(|&i| reader.grids()[i].value_type == Some(ValueType::Vec3s))
            .ok_or_else(|| format!("{shown}: no vec3 grid"))?,
    };
    match reader.read_grid(i).map_err(|e| format!("{shown}: {e}"))? {
        AnyGrid::Vec3s(g) => Ok(g),
        _ => Err(format!("{shown}: grid {i} is not a vec3 grid")),
    }
}

/// Advects `grid` by `vel` for `args.time`, with a progress bar over the time span.
fn advect<T: LevelSetValue>(
    grid: &mut Grid<T>,
    vel: &Grid<glam::Vec3>,
    args: &AdvectArgs,
) -> CliResult {
    let options = AdvectionOptions {
        temporal: args.scheme.into(),
        ..AdvectionOptions::default()
    };
    let name = grid.name.clone();
    let shown = args.input.display();
    let mut a = LevelSetAdvection::new(grid, GridField::new(vel), options)
        .map_err(|e| format!("{shown}: grid {name:?}: {e}"))?;
    let bar = CountBar::new(format!("advecting {name:?}"), 100, "% of the time");
    let mut shown_pct = 0u64;
    let span = args.time;
    a.advect_observed(T::from_f64(0.0), T::from_f64(span), &mut |t| {
        let pct = ((t.to_f64() / span).abs() * 100.0).clamp(0.0, 100.0) as u64;
        while shown_pct < pct {
            bar.inc();
            shown_pct += 1;
        }
    })
    .map_err(|e| format!("{shown}: grid {name:?}: {e}"))?;
    Ok(())
}

/// Runs `oxvdb advect`.
pub(crate) fn run(args: &AdvectArgs) -> CliResult {
    if !args.time.is_finite() {
        return Err(format!("--time {}: must be a finite number", args.time).into());
    }
    let (mut grid, info, file_metadata) = read_level_set(&args.input)?;
    let vel = read_velocity(&args.velocity, args.velocity_grid.as_deref())?;
    match &mut grid {
        AnyGrid::Float(g) => advect(g, &vel, args)?,
        AnyGrid::Double(g) => advect(g, &vel, args)?,
        _ => unreachable!("read_level_set returns float or double grids"),
    }
    write_grid(&args.output, &grid, Some(&info), file_metadata)
}

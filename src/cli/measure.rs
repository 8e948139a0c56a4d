//! `oxvdb measure IN`: area, volume, average mean curvature, Euler characteristic and
//! genus of the level sets in a file, in world units (OpenVDB's
//! `tools::LevelSetMeasure`, see `oxvdb::tools::LevelSetMeasure`).
//!
//! Every float or double grid of class "level set" is measured, or only `--grid NAME`
//! (which must be one). Each grid is read and measured in turn, so that one grid's
//! voxels are in memory at a time.

use std::io::{Read, Seek};
use std::path::PathBuf;

use clap::Args;
use serde_json::json;

use oxvdb::io::{AnyGrid, ValueType, VdbReader};
use oxvdb::tools::{LevelSetMeasure, LevelSetMeasures, LevelSetValue};
use oxvdb::tree::Grid;

use super::progress::{Bar, Spinner};
use super::{CliResult, emit};

/// Arguments of `oxvdb measure`.
#[derive(Args, Debug)]
pub struct MeasureArgs {
    /// The .vdb file.
    pub file: PathBuf,
    /// Print one JSON object: {"grids": [{"name", "area", "volume",
    /// "average_mean_curvature", "euler_characteristic", "genus"}]}.
    #[arg(long)]
    pub json: bool,
    /// Measure only the grid of this name (a float or double level set).
    #[arg(long, value_name = "NAME")]
    pub grid: Option<String>,
}

/// The grid class (metadata "class") of grid `i`, read without its tree.
fn class_of<R: Read + Seek>(
    reader: &mut VdbReader<R>,
    i: usize,
    shown: &str,
) -> Result<String, String> {
    let info = reader
        .read_grid_info(i)
        .map_err(|e| format!("{shown}: {e}"))?;
    Ok(info
        .metadata
        .get_str("class")
        .unwrap_or("unknown")
        .to_owned())
}

/// The grids to measure: `--grid`'s, or every float or double level set.
fn grids_to_measure<R: Read + Seek>(
    reader: &mut VdbReader<R>,
    args: &MeasureArgs,
) -> Result<Vec<usize>, String> {
    let shown = args.file.display().to_string();
    let real = |t: Option<ValueType>| matches!(t, Some(ValueType::Float | ValueType::Double));
    let Some(name) = &args.grid else {
        let mut level_sets = Vec::new();
        for i in 0..reader.grid_count() {
            if real(reader.grids()[i].value_type) && class_of(reader, i, &shown)? == "level set" {
                level_sets.push(i);
            }
        }
        if level_sets.is_empty() {
            return Err(format!("{shown}: no float or double level-set grid"));
        }
        return Ok(level_sets);
    };
    let i = reader.find(name).ok_or_else(|| {
        let names: Vec<String> = reader.grids().iter().map(|d| d.display_name()).collect();
        let held = if names.is_empty() {
            "no grid".to_owned()
        } else {
            names.join(", ")
        };
        format!("{shown}: no grid named {name:?} (the file holds {held})")
    })?;
    let d = &reader.grids()[i];
    if !real(d.value_type) {
        let held = d
            .value_type
            .map_or_else(|| d.tree_type.clone(), |t| t.name().to_owned());
        return Err(format!(
            "{shown}: grid {name:?} holds {held}, not float or double values"
        ));
    }
    let class = class_of(reader, i, &shown)?;
    if class != "level set" {
        return Err(format!(
            "{shown}: grid {name:?} is not a level set (class {class:?})"
        ));
    }
    Ok(vec![i])
}

/// The world-space measures of `grid`, or why not.
fn measure<T: LevelSetValue>(grid: &Grid<T>, what: &str) -> Result<LevelSetMeasures, String> {
    let _spinner = Spinner::new(format!("measuring {what}"));
    let m = LevelSetMeasure::new(grid).map_err(|e| format!("{what}: {e}"))?;
    Ok(m.measures(true))
}

/// Runs `oxvdb measure`.
pub(crate) fn run(args: &MeasureArgs) -> CliResult {
    let shown = args.file.display();
    let mut reader = VdbReader::open(&args.file).map_err(|e| format!("{shown}: {e}"))?;
    let indices = grids_to_measure(&mut reader, args)?;
    let names: Vec<String> = reader.grids().iter().map(|d| d.display_name()).collect();
    let (bar, progress) = Bar::new("reading", names.clone());
    if let Some(p) = progress {
        reader.set_progress(p);
    }
    let mut results = Vec::new();
    for i in indices {
        let what = format!("{shown}: grid {:?}", names[i]);
        let m = match reader.read_grid(i).map_err(|e| format!("{what}: {e}"))? {
            AnyGrid::Float(g) => measure(&g, &what)?,
            AnyGrid::Double(g) => measure(&g, &what)?,
            _ => unreachable!("only float and double grids are measured"),
        };
        results.push((names[i].clone(), m));
    }
    drop(bar);
    if args.json {
        let grids: Vec<_> = results
            .iter()
            .map(|(name, m)| {
                json!({
                    "name": name,
                    "area": m.area,
                    "volume": m.volume,
                    "average_mean_curvature": m.average_mean_curvature,
                    "euler_characteristic": m.euler_characteristic,
                    "genus": m.genus,
                })
            })
            .collect();
        emit(&format!("{}\n", json!({ "grids": grids })))
    } else {
        let mut out = String::new();
        for (name, m) in &results {
            out += &format!(
                "{name}\n   area: {}\n   volume: {}\n   average mean curvature: {}\n   \
                 Euler characteristic: {}\n   genus: {}\n",
                m.area, m.volume, m.average_mean_curvature, m.euler_characteristic, m.genus
            );
        }
        emit(&out)
    }
}

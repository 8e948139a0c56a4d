//! `oxvdb print`: a summary of each grid, as text or JSON.

use std::fmt::Write;
use std::path::PathBuf;

use clap::Args;
use serde_json::{Value as Json, json};

use oxvdb::io::{AnyGrid, GridRef, VdbReader};
use oxvdb::math::CoordBBox;

use super::progress::Bar;
use super::{CliResult, emit};

/// Arguments of `oxvdb print`.
#[derive(Args, Debug)]
pub struct PrintArgs {
    /// The .vdb file.
    pub file: PathBuf,
    /// Print one JSON object: {"grids": [{"name", "value_type", "active_voxel_count",
    /// "leaf_count", "active_bbox", "background", "voxel_size"}]}.
    #[arg(long)]
    pub json: bool,
}

/// A grid's summary.
struct Summary {
    name: String,
    value_type: &'static str,
    active_voxel_count: u64,
    leaf_count: u64,
    active_bbox: Option<CoordBBox>,
    background: Json,
    voxel_size: [f64; 3],
    memory: usize,
}

fn background(g: GridRef<'_>) -> Json {
    match g {
        GridRef::Float(g) => json!(g.tree.background() as f64),
        GridRef::Double(g) => json!(g.tree.background()),
        GridRef::Int32(g) => json!(g.tree.background()),
        GridRef::Int64(g) => json!(g.tree.background()),
        GridRef::Bool(g) => json!(g.tree.background()),
        GridRef::Vec3s(g) => {
            let b = g.tree.background();
            json!([b.x as f64, b.y as f64, b.z as f64])
        }
        GridRef::Mask(_) => json!(false),
    }
}

fn summarize(grid: &AnyGrid) -> Summary {
    let g = grid.as_ref();
    let vs = g.transform().voxel_size();
    Summary {
        name: g.name().to_owned(),
        value_type: g.value_type().name(),
        active_voxel_count: g.active_voxel_count(),
        leaf_count: g.leaf_count(),
        active_bbox: g.active_bbox(),
        background: background(g),
        voxel_size: [vs.x, vs.y, vs.z],
        memory: g.mem_usage(),
    }
}

fn bytes_as_string(n: usize) -> String {
    let units = ["B", "KB", "MB", "GB", "TB"];
    let mut v = n as f64;
    let mut u = 0;
    while v >= 1000.0 && u + 1 < units.len() {
        v /= 1000.0;
        u += 1;
    }
    if u == 0 {
        format!("{n} B")
    } else {
        format!("{v:.3} {}", units[u])
    }
}

/// One line per grid as OpenVDB's `vdb_print` prints it (name, type, active box, its
/// dimensions, active voxels, memory), then the background, voxel size and counts.
fn print_text(out: &mut String, s: &Summary) {
    let (bbox, dims) = match s.active_bbox {
        Some(b) => {
            let [dx, dy, dz] = b.dim();
            (
                format!(
                    "({},{},{})->({},{},{})",
                    b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z
                ),
                format!("{dx}x{dy}x{dz}"),
            )
        }
        None => ("(empty)".to_owned(), "0x0x0".to_owned()),
    };
    let _ = writeln!(
        out,
        "{:<12} {:>6} {bbox} {dims:>14} {:>10}Vox {:>9}",
        s.name,
        s.value_type,
        count_as_string(s.active_voxel_count),
        bytes_as_string(s.memory)
    );
    let [x, y, z] = s.voxel_size;
    let _ = writeln!(out, "   background: {}", s.background);
    let _ = writeln!(out, "   voxel size: ({x}, {y}, {z})");
    let _ = writeln!(
        out,
        "   active voxels: {}, leaves: {}",
        s.active_voxel_count, s.leaf_count
    );
}

/// `1.2K`, `68.7G`: three significant digits, as `vdb_print` abbreviates counts.
fn count_as_string(n: u64) -> String {
    let units = ["", "K", "M", "G", "T", "P", "E"];
    let mut v = n as f64;
    let mut u = 0;
    while v >= 1000.0 && u + 1 < units.len() {
        v /= 1000.0;
        u += 1;
    }
    if u == 0 {
        n.to_string()
    } else {
        format!("{v:.3}{}", units[u])
    }
}

/// Runs `oxvdb print`.
pub(crate) fn run(args: &PrintArgs) -> CliResult {
    let mut reader =
        VdbReader::open(&args.file).map_err(|e| format!("{}: {e}", args.file.display()))?;
    let names = reader.grids().iter().map(|d| d.name.clone()).collect();
    let (_bar, progress) = Bar::new("reading", names);
    if let Some(p) = progress {
        reader.set_progress(p);
    }
    let mut summaries = Vec::new();
    let mut failures = Vec::new();
    for i in 0..reader.grid_count() {
        // Counts, boxes and the background need the topology only, not the leaf values.
        match reader.read_grid_topology(i) {
            Ok(grid) => summaries.push(summarize(&grid)),
            Err(e) => failures.push(format!("grid {:?}: {e}", reader.grids()[i].display_name())),
        }
    }
    if args.json {
        let grids: Vec<Json> = summaries
            .iter()
            .map(|s| {
                json!({
                    "name": s.name,
                    "value_type": s.value_type,
                    "active_voxel_count": s.active_voxel_count,
                    "leaf_count": s.leaf_count,
                    "active_bbox": s.active_bbox.map(|b| json!([
                        [b.min.x, b.min.y, b.min.z],
                        [b.max.x, b.max.y, b.max.z]
                    ])),
                    "background": s.background,
                    "voxel_size": s.voxel_size,
                })
            })
            .collect();
        emit(&format!("{}\n", json!({ "grids": grids })))?;
    } else {
        let mut out = String::new();
        for s in &summaries {
            print_text(&mut out, s);
        }
        emit(&out)?;
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(format!("{}: {}", args.file.display(), failures.join("; ")).into())
    }
}

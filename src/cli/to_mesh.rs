//! `oxvdb to-mesh`: the isosurface of a float or double grid as a polygon mesh (OBJ or
//! PLY), as OpenVDB's `tools::volumeToMesh`, faces outward.

use std::path::PathBuf;

use clap::Args;

use oxvdb::io::mesh::write_mesh;
use oxvdb::io::{ValueType, VdbReader};
use oxvdb::tools::{VolumeToMeshOptions, volume_to_mesh_any};

use super::CliResult;
use super::progress::{Bar, Spinner};

/// Arguments of `oxvdb to-mesh`.
#[derive(Args, Debug)]
pub struct ToMeshArgs {
    /// The .vdb file to read.
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The mesh to write: .obj or .ply (by extension).
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The value of the surface.
    #[arg(
        long,
        value_name = "X",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    pub isovalue: f64,
    /// How far flat regions are merged into larger polygons, 0 (none) to 1.
    #[arg(long, value_name = "A", default_value_t = 0.0)]
    pub adaptivity: f64,
    /// The grid to mesh (default: the first float or double grid).
    #[arg(long, value_name = "NAME")]
    pub grid: Option<String>,
    /// Triangles only (each quad split in two).
    #[arg(long)]
    pub triangles: bool,
}

/// Runs `oxvdb to-mesh`.
pub(crate) fn run(args: &ToMeshArgs) -> CliResult {
    let shown = args.input.display();
    if !args.isovalue.is_finite() {
        return Err(format!("--isovalue {}: must be finite", args.isovalue).into());
    }
    if !(0.0..=1.0).contains(&args.adaptivity) {
        return Err(format!("--adaptivity {}: must be between 0 and 1", args.adaptivity).into());
    }
    let ext = args.output.extension().and_then(|e| e.to_str());
    if !ext.is_some_and(|e| e.eq_ignore_ascii_case("obj") || e.eq_ignore_ascii_case("ply")) {
        return Err(format!(
            "{}: OUT must be an .obj or .ply file",
            args.output.display()
        )
        .into());
    }
    let mut reader = VdbReader::open(&args.input).map_err(|e| format!("{shown}: {e}"))?;
    let names: Vec<String> = reader.grids().iter().map(|d| d.display_name()).collect();
    let index = match &args.grid {
        Some(name) => reader.find(name).ok_or_else(|| {
            format!(
                "{shown}: no grid named {name:?} (the file holds {})",
                held(&names)
            )
        })?,
        None => reader
            .grids()
            .iter()
            .position(|d| matches!(d.value_type, Some(ValueType::Float | ValueType::Double)))
            .ok_or_else(|| format!("{shown}: no float or double grid ({})", held(&names)))?,
    };
    let (bar, progress) = Bar::new("reading", names.clone());
    if let Some(p) = progress {
        reader.set_progress(p);
    }
    let grid = reader
        .read_grid(index)
        .map_err(|e| format!("{shown}: {e}"))?;
    drop(bar);
    let options = VolumeToMeshOptions {
        isovalue: args.isovalue,
        adaptivity: args.adaptivity,
        triangles_only: args.triangles,
        ..VolumeToMeshOptions::default()
    };
    let what = format!("{shown}: grid {:?}", names[index]);
    let spinner = Spinner::new(format!("meshing {what}"));
    let mesh = volume_to_mesh_any(grid.as_ref(), &options).map_err(|e| format!("{what}: {e}"))?;
    drop(spinner);
    if mesh.primitive_count() == 0 {
        return Err(format!("{what}: no surface at isovalue {}", args.isovalue).into());
    }
    write_mesh(&args.output, &mesh)?;
    Ok(())
}

/// The grids of a file, for an error message.
fn held(names: &[String]) -> String {
    if names.is_empty() {
        "no grid".to_owned()
    } else {
        names.join(", ")
    }
}

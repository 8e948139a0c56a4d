//! `oxvdb platonic`: write a narrow-band level set of a platonic solid (OpenVDB's
//! `createLevelSetPlatonic`).

use std::path::PathBuf;

use clap::Args;

use oxvdb::io::{AnyGrid, MetaMap};
use oxvdb::tools::level_set_platonic;

use super::CliResult;
use super::files::write_grid;
use super::sphere::BandArgs;

/// Arguments of `oxvdb platonic`.
#[derive(Args, Debug)]
pub struct PlatonicArgs {
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The solid: 4 tetrahedron, 6 cube, 8 octahedron, 12 dodecahedron, 20 icosahedron.
    #[arg(long, value_name = "N", value_parser = clap::builder::PossibleValuesParser::new(["4", "6", "8", "12", "20"]))]
    pub faces: String,
    /// The scale of OpenVDB's unit solid, in world units.
    #[arg(long, value_name = "S", default_value_t = 1.0)]
    pub scale: f32,
    /// Centre, voxel size, half width.
    #[command(flatten)]
    pub band: BandArgs,
    /// The grid's name (by default the solid's: "tetrahedron", "cube", ...).
    #[arg(long, value_name = "NAME")]
    pub name: Option<String>,
}

/// Runs `oxvdb platonic`.
pub(crate) fn run_platonic(args: &PlatonicArgs) -> CliResult {
    let b = &args.band;
    let faces: u32 = args.faces.parse()?;
    let mut grid =
        level_set_platonic::<f32>(faces, args.scale, b.center, b.voxel_size, b.half_width)?;
    let solid = match faces {
        4 => "tetrahedron",
        6 => "cube",
        8 => "octahedron",
        12 => "dodecahedron",
        _ => "icosahedron",
    };
    grid.name = args.name.clone().unwrap_or_else(|| solid.to_string());
    write_grid(&args.output, &AnyGrid::Float(grid), None, MetaMap::new())
}

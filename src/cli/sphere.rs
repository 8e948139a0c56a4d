//! `oxvdb sphere`: write a narrow-band level set of a sphere (OpenVDB's
//! `createLevelSetSphere`); the band arguments `oxvdb platonic` shares.

use std::path::PathBuf;

use clap::Args;

use oxvdb::io::{AnyGrid, MetaMap};
use oxvdb::tools::level_set_sphere;

use super::CliResult;
use super::files::write_grid;

/// Parses "X,Y,Z" (three numbers).
fn parse_xyz(s: &str) -> Result<[f32; 3], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let [x, y, z] = parts.as_slice() else {
        return Err(format!("expected X,Y,Z, got {s:?}"));
    };
    let num = |v: &str| {
        v.parse::<f32>()
            .ok()
            .filter(|f| f.is_finite())
            .ok_or_else(|| format!("{v:?} is not a finite number"))
    };
    Ok([num(x)?, num(y)?, num(z)?])
}

/// Where and how finely a shape is sampled (shared by `sphere` and `platonic`).
#[derive(Args, Debug)]
pub struct BandArgs {
    /// The centre, in world units.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_xyz, default_value = "0,0,0", allow_hyphen_values = true)]
    pub center: [f32; 3],
    /// The voxel size, in world units.
    #[arg(long, value_name = "V", default_value_t = 1.0)]
    pub voxel_size: f32,
    /// Half the width of the narrow band, in voxels (above 1).
    #[arg(long, value_name = "W", default_value_t = 3.0)]
    pub half_width: f32,
}

/// Arguments of `oxvdb sphere`.
#[derive(Args, Debug)]
pub struct SphereArgs {
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The radius, in world units.
    #[arg(long, value_name = "R", allow_hyphen_values = true)]
    pub radius: f32,
    /// Centre, voxel size, half width.
    #[command(flatten)]
    pub band: BandArgs,
    /// The grid's name.
    #[arg(long, value_name = "NAME", default_value = "sphere")]
    pub name: String,
}

/// Runs `oxvdb sphere`.
pub(crate) fn run_sphere(args: &SphereArgs) -> CliResult {
    let b = &args.band;
    let mut grid = level_set_sphere::<f32>(args.radius, b.center, b.voxel_size, b.half_width)?;
    grid.name = args.name.clone();
    write_grid(&args.output, &AnyGrid::Float(grid), None, MetaMap::new())
}

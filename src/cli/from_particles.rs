//! `oxvdb from-particles`: points with radii (a PLY file) rasterized as the union of
//! their spheres, or of their velocity trails, into a narrow-band level set (OpenVDB's
//! `tools::ParticlesToLevelSet`).

use std::path::PathBuf;

use clap::Args;

use oxvdb::io::mesh::read_ply_points;
use oxvdb::io::{AnyGrid, MetaMap};
use oxvdb::tools::{Particles, ParticlesOptions, Trails, particles_to_level_set};

use super::CliResult;
use super::files::write_grid;
use super::from_mesh::check_voxel_size;
use super::progress::Spinner;

/// Arguments of `oxvdb from-particles`.
#[derive(Args, Debug)]
pub struct FromParticlesArgs {
    /// The points to read: a .ply with x, y, z and an optional `radius` or `pscale`
    /// vertex property (and vx, vy, vz for --trails).
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The .vdb file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The voxel size, in world units.
    #[arg(long, value_name = "V", allow_hyphen_values = true)]
    pub voxel_size: f64,
    /// Half the narrow band's width, in voxels.
    #[arg(
        long,
        value_name = "W",
        default_value_t = 3.0,
        allow_hyphen_values = true
    )]
    pub half_width: f64,
    /// The radius of points without a radius property, in world units.
    #[arg(
        long,
        value_name = "R",
        default_value_t = 1.0,
        allow_hyphen_values = true
    )]
    pub radius: f64,
    /// Multiplies every radius.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 1.0,
        allow_hyphen_values = true
    )]
    pub radius_scale: f64,
    /// Rasterize each point as a trail of spheres along its velocity (vx, vy, vz).
    #[arg(long)]
    pub trails: bool,
    /// The grid's name.
    #[arg(long, value_name = "NAME", default_value = "surface")]
    pub name: String,
}

/// Runs `oxvdb from-particles`.
pub(crate) fn run(args: &FromParticlesArgs) -> CliResult {
    let shown = args.input.display();
    check_voxel_size(args.voxel_size)?;
    let points = read_ply_points(&args.input)?;
    if points.positions.is_empty() {
        return Err(format!("{shown}: the file holds no points").into());
    }
    let velocities = match (&points.velocities, args.trails) {
        (None, true) => {
            return Err(format!("{shown}: --trails needs vx, vy and vz vertex properties").into());
        }
        (v, _) => v.as_deref(),
    };
    let particles = Particles {
        positions: &points.positions,
        radii: points.radii.as_deref(),
        velocities,
    };
    let options = ParticlesOptions {
        half_width: args.half_width,
        radius: args.radius,
        radius_scale: args.radius_scale,
        trails: args.trails.then(Trails::default),
        ..ParticlesOptions::default()
    };
    let spinner = Spinner::new(format!(
        "rasterizing {} particles of {shown}",
        points.positions.len()
    ));
    let (mut grid, report) = particles_to_level_set::<f32>(&particles, args.voxel_size, &options)
        .map_err(|e| format!("{shown}: {e}"))?;
    drop(spinner);
    if report.too_small + report.too_large > 0 {
        eprintln!(
            "{shown}: {} particles left out: {} under {} voxels in radius, {} over {}",
            report.too_small + report.too_large,
            report.too_small,
            options.min_radius,
            report.too_large,
            options.max_radius
        );
    }
    grid.name = args.name.clone();
    write_grid(&args.output, &AnyGrid::Float(grid), None, MetaMap::new())
}

//! The `oxvdb` command-line tool (compiled into the binary only, src/bin/oxvdb.rs, so the
//! library and the C library built from it carry no CLI code): one module per
//! subcommand, dispatched by [`run`]. Later subcommands (level-set tools and the like)
//! add a variant to [`Command`] and a module here.

mod advect;
mod copy;
mod csg;
mod dump;
mod files;
mod filter;
mod flood_fill;
mod fog_to_sdf;
mod from_mesh;
mod from_particles;
mod measure;
mod morphology;
mod offset;
mod platonic;
mod print;
mod progress;
mod prune;
mod render;
mod renormalize;
mod resample;
mod sphere;
mod to_fog;
mod to_mesh;
mod topology;

use std::ffi::OsString;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// What a subcommand returns: an error message goes to stderr with exit code 1.
pub type CliResult = Result<(), Box<dyn std::error::Error>>;

/// The command line.
#[derive(Parser, Debug)]
#[command(
    name = "oxvdb",
    version,
    about = "Inspect and convert OpenVDB .vdb files",
    propagate_version = true
)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Print each grid's name, value type, active voxel count, leaf count, active
    /// bounding box, background, voxel size and memory (like OpenVDB's vdb_print).
    Print(print::PrintArgs),
    /// Copy every grid of IN to OUT: names, values, states, topology, metadata,
    /// transforms and file metadata stay exactly as they are; only the compression
    /// (and, with --half, the stored precision of float and vec3s grids) changes.
    Copy(copy::CopyArgs),
    /// Print every tile and voxel (hashed per node) in a canonical text form, for
    /// comparing files and implementations.
    Dump(dump::DumpArgs),
    /// Write a narrow-band level set of a sphere (OpenVDB's createLevelSetSphere):
    /// radius and centre in world units, half width in voxels.
    Sphere(sphere::SphereArgs),
    /// Write a narrow-band level set of a platonic solid with 4, 6, 8, 12 or 20 faces
    /// (OpenVDB's createLevelSetPlatonic).
    Platonic(platonic::PlatonicArgs),
    /// Signed flood fill of the first grid (float or double level set): inactive values
    /// become -background inside, +background outside.
    FloodFill(flood_fill::FloodFillArgs),
    /// Prune the first grid: constant nodes become tiles (within --tolerance); level
    /// sets also have their inactive nodes pruned to +-background tiles.
    Prune(prune::PruneArgs),
    /// Dilate the active voxels of the first grid of IN by N steps of 6, 18 or 26
    /// neighbours (OpenVDB's dilateActiveValues, tiles preserved) and write it to OUT.
    Dilate(morphology::MorphologyArgs),
    /// Erode the active voxels of the first grid of IN by N steps of 6, 18 or 26
    /// neighbours (OpenVDB's erodeActiveValues, tiles preserved) and write it to OUT.
    Erode(morphology::MorphologyArgs),
    /// Level-set CSG of the first grids of A and B (float or double, same voxel size):
    /// union, intersection or difference, written to OUT with A's name and transform.
    Csg(csg::CsgArgs),
    /// Topology boolean of the first grids of A and B (any value types): A's active set
    /// united with, intersected with or minus B's, written to OUT with A's values.
    Topology(topology::TopologyArgs),
    /// Print the area, volume, average mean curvature, Euler characteristic and genus
    /// (world units) of every float or double level set of IN, or of --grid NAME
    /// (OpenVDB's tools::LevelSetMeasure).
    Measure(measure::MeasureArgs),
    /// Ray-trace a level set (or, with --volume, render a fog volume) to a PNG or PPM
    /// image, with vdb_render's options and defaults (OpenVDB's tools/RayTracer.h).
    Render(Box<render::RenderArgs>),
    /// Renormalize the first grid of IN, a float or double level set, into a signed
    /// distance field on its band (OpenVDB's LevelSetTracker::normalize: Godunov upwind
    /// differences, TVD-RK1 steps of 0.3 voxel), trim voxels that left the band, prune,
    /// and write it to OUT.
    Renormalize(renormalize::RenormalizeArgs),
    /// Smooth the first grid of IN, a float or double level set, with OpenVDB's
    /// LevelSetFilter (mean, median or Gaussian of --width voxels, Laplacian or
    /// mean-curvature flow), each of --iterations followed by tracking, and write it to
    /// OUT.
    Filter(filter::FilterArgs),
    /// Move the surface of the first grid of IN, a float or double level set, by
    /// --distance world units (positive grows the solid: the opposite of OpenVDB's
    /// LevelSetFilter::offset sign) and write it to OUT.
    Offset(offset::OffsetArgs),
    /// Advect the first float or double level set of IN by the velocities of a vec3
    /// grid of VEL.vdb for time T (OpenVDB's LevelSetAdvection: HJWENO5 upwind
    /// differences, TVD Runge-Kutta in CFL sub-steps, the band re-tracked after each)
    /// and write it to OUT.
    Advect(advect::AdvectArgs),
    /// Turn the first grid of IN, a float or double level set, into a fog volume
    /// (OpenVDB's tools::sdfToFogVolume): 0 at the surface rising linearly to 1 across
    /// the interior band, 1 inside, 0 (inactive) outside; write it to OUT.
    ToFog(to_fog::ToFogArgs),
    /// Resample the first grid of IN, float or double, to the uniform voxel size
    /// --voxel-size (OpenVDB's tools::resampleToMatch; a level set is resampled and
    /// renormalized) and write it to OUT.
    Resample(resample::ResampleArgs),
    /// Turn the first grid of IN, a float or double fog volume, into a signed distance
    /// field at --isovalue (default 0.5) by fast sweeping (OpenVDB's tools::fogToSdf:
    /// negative where the fog is above the isovalue), and write it to OUT.
    FogToSdf(fog_to_sdf::FogToSdfArgs),
    /// Mesh the isosurface of a float or double grid of IN (--grid NAME, default the
    /// first) at --isovalue (OpenVDB's tools::volumeToMesh, faces turned outward) and
    /// write it to OUT, an .obj or .ply file.
    ToMesh(to_mesh::ToMeshArgs),
    /// Turn a mesh (IN: .obj, .ply or .stl) into a narrow-band level set, or with
    /// --unsigned an unsigned distance field, of --voxel-size (OpenVDB's
    /// tools::meshToLevelSet); --sign winding survives holes and nested or overlapping
    /// shells. Writes one float grid (default name "surface") to OUT.
    FromMesh(from_mesh::FromMeshArgs),
    /// Rasterize the points of IN (a .ply with x, y, z and an optional radius or pscale
    /// property; --radius otherwise) as the union of their spheres, or with --trails of
    /// their velocity trails, into a narrow-band level set of --voxel-size (OpenVDB's
    /// tools::ParticlesToLevelSet) and write it to OUT.
    FromParticles(from_particles::FromParticlesArgs),
}

/// Runs the tool on `args` (the first being the program name).
pub fn run<I, T>(args: I) -> CliResult
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version print to stdout and succeed; usage errors exit with 2.
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            std::process::exit(code);
        }
    };
    match cli.command {
        Command::Print(a) => print::run(&a),
        Command::Copy(a) => copy::run(&a),
        Command::Dump(a) => dump::run(&a),
        Command::Sphere(a) => sphere::run_sphere(&a),
        Command::Platonic(a) => platonic::run_platonic(&a),
        Command::FloodFill(a) => flood_fill::run(&a),
        Command::Prune(a) => prune::run(&a),
        Command::Dilate(a) => morphology::run(&a, true),
        Command::Erode(a) => morphology::run(&a, false),
        Command::Csg(a) => csg::run(&a),
        Command::Topology(a) => topology::run(&a),
        Command::Render(a) => render::run(&a),
        Command::Renormalize(a) => renormalize::run(&a),
        Command::Measure(a) => measure::run(&a),
        Command::Filter(a) => filter::run(&a),
        Command::Offset(a) => offset::run(&a),
        Command::Advect(a) => advect::run(&a),
        Command::ToFog(a) => to_fog::run(&a),
        Command::Resample(a) => resample::run(&a),
        Command::FogToSdf(a) => fog_to_sdf::run(&a),
        Command::ToMesh(a) => to_mesh::run(&a),
        Command::FromMesh(a) => from_mesh::run(&a),
        Command::FromParticles(a) => from_particles::run(&a),
    }
}

/// Writes a command's report to stdout. A reader that has gone (`oxvdb print f | head`)
/// is no error: the rest is not wanted.
pub(crate) fn emit(text: &str) -> CliResult {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}

/// The tool's `main`: runs on the process arguments, reports errors on stderr.
pub fn main() -> ExitCode {
    match run(std::env::args_os()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("oxvdb: error: {e}");
            ExitCode::FAILURE
        }
    }
}

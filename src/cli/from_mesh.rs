//! `oxvdb from-mesh`: a closed mesh (OBJ, PLY or STL) turned into a narrow-band level set
//! or an unsigned distance field (OpenVDB's `tools::meshToLevelSet` /
//! `meshToUnsignedDistanceField`).

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use oxvdb::io::mesh::read_mesh;
use oxvdb::io::{AnyGrid, MetaMap};
use oxvdb::math::Transform;
use oxvdb::tools::{MeshToVolumeOptions, SignMode, mesh_to_volume};

use super::CliResult;
use super::files::write_grid;
use super::progress::Spinner;

/// How the inside is told from the outside (`--sign`).
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SignArg {
    /// OpenVDB's exterior sweeps: exact for closed meshes; a hole lets the outside in.
    Sweep,
    /// The generalized winding number: robust to holes, soups, nested and overlapping
    /// shells.
    Winding,
}

/// Arguments of `oxvdb from-mesh`.
#[derive(Args, Debug)]
pub struct FromMeshArgs {
    /// The mesh to read: .obj, .ply or .stl (by extension).
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The .vdb file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The voxel size, in world units.
    #[arg(long, value_name = "V", allow_hyphen_values = true)]
    pub voxel_size: f64,
    /// Half the band's width, in voxels: both widths unless --exterior or --interior
    /// say otherwise.
    #[arg(
        long,
        value_name = "W",
        default_value_t = 3.0,
        allow_hyphen_values = true
    )]
    pub half_width: f32,
    /// The band's width outside the surface, in voxels.
    #[arg(long, value_name = "E", allow_hyphen_values = true)]
    pub exterior: Option<f32>,
    /// The band's width inside, in voxels ("inf" fills the whole inside).
    #[arg(long, value_name = "I", allow_hyphen_values = true)]
    pub interior: Option<f32>,
    /// An unsigned distance field (no sign; the mesh need not be closed).
    #[arg(long)]
    pub unsigned: bool,
    /// How the inside is found.
    #[arg(long, value_enum, default_value = "sweep")]
    pub sign: SignArg,
    /// The grid's name.
    #[arg(long, value_name = "NAME", default_value = "surface")]
    pub name: String,
}

/// Refuses a `--voxel-size` that is not positive and finite (shared by `from-particles`).
pub(super) fn check_voxel_size(v: f64) -> CliResult {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(format!("--voxel-size {v}: must be positive and finite").into())
    }
}

/// Runs `oxvdb from-mesh`.
pub(crate) fn run(args: &FromMeshArgs) -> CliResult {
    let shown = args.input.display();
    check_voxel_size(args.voxel_size)?;
    let mesh = read_mesh(&args.input)?;
    let transform = Transform::from_voxel_size(args.voxel_size)
        .map_err(|e| format!("--voxel-size {}: {e}", args.voxel_size))?;
    let options = MeshToVolumeOptions {
        exterior_width: args.exterior.unwrap_or(args.half_width),
        interior_width: args.interior.unwrap_or(args.half_width),
        unsigned_distance: args.unsigned,
        sign: match args.sign {
            SignArg::Sweep => SignMode::Sweep,
            SignArg::Winding => SignMode::Winding,
        },
        ..MeshToVolumeOptions::default()
    };
    let spinner = Spinner::new(format!(
        "converting {} faces of {shown}",
        mesh.primitive_count()
    ));
    let mut grid = mesh_to_volume::<f32>(&mesh, &transform, &options)
        .map_err(|e| format!("{shown}: {e}"))?
        .grid;
    drop(spinner);
    grid.name = args.name.clone();
    write_grid(&args.output, &AnyGrid::Float(grid), None, MetaMap::new())
}

//! `oxvdb csg union|intersection|difference A B OUT`: level-set CSG of the first grids
//! of two files, written to OUT with A's name, transform, metadata, storage options and
//! file metadata.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use oxvdb::io::AnyGrid;
use oxvdb::tools::{CsgError, CsgOp, csg};

use super::CliResult;
use super::files::{read_first_grid, write_grid};

/// The CSG operation.
#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum CsgKind {
    /// Inside A or B.
    Union,
    /// Inside A and B.
    Intersection,
    /// Inside A and outside B.
    Difference,
}

/// Arguments of `oxvdb csg`.
#[derive(Args, Debug)]
pub struct CsgArgs {
    /// The operation.
    #[arg(value_enum)]
    pub op: CsgKind,
    /// The first level set (the first grid of this file: float or double).
    #[arg(value_name = "A")]
    pub a: PathBuf,
    /// The second level set (same value type and voxel size as A).
    #[arg(value_name = "B")]
    pub b: PathBuf,
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
}

/// Runs `oxvdb csg`.
pub(crate) fn run(args: &CsgArgs) -> CliResult {
    let op = match args.op {
        CsgKind::Union => CsgOp::Union,
        CsgKind::Intersection => CsgOp::Intersection,
        CsgKind::Difference => CsgOp::Difference,
    };
    let (first, b) = (read_first_grid(&args.a)?, read_first_grid(&args.b)?.grid);
    let a = first.grid;
    let (va, vb) = (a.transform().voxel_size(), b.transform().voxel_size());
    if (va - vb).abs().max_element() > 1e-9 * va.abs().max_element() {
        return Err(format!(
            "voxel sizes differ: {} has {va}, {} has {vb}",
            args.a.display(),
            args.b.display()
        )
        .into());
    }
    let what = |e: CsgError| {
        let file = if e == CsgError::NotLevelSet("B") {
            &args.b
        } else {
            &args.a
        };
        format!("{}: {e}", file.display())
    };
    let out = match (a, b) {
        (AnyGrid::Float(mut x), AnyGrid::Float(y)) => {
            csg(&mut x.tree, y.tree, op).map_err(what)?;
            AnyGrid::Float(x)
        }
        (AnyGrid::Double(mut x), AnyGrid::Double(y)) => {
            csg(&mut x.tree, y.tree, op).map_err(what)?;
            AnyGrid::Double(x)
        }
        (x, y) => {
            return Err(format!(
                "csg needs two float or two double level sets: {} holds {}, {} holds {}",
                args.a.display(),
                x.value_type(),
                args.b.display(),
                y.value_type()
            )
            .into());
        }
    };
    write_grid(&args.output, &out, Some(&first.info), first.file_metadata)
}

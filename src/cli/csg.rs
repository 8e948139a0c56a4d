//! `oxvdb csg union|intersection|difference A B OUT`: level-set CSG of the first grids
//! of two files, written to OUT with A's name, transform and metadata.

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};

use oxvdb::io::{AnyGrid, FileWriter, VdbReader, WriteOptions};
use oxvdb::tools::{CsgError, CsgOp, csg};

use super::CliResult;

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

/// The first grid of the file at `path`.
pub(crate) fn first_grid(path: &Path) -> Result<AnyGrid, String> {
    let shown = path.display();
    let mut reader = VdbReader::open(path).map_err(|e| format!("{shown}: {e}"))?;
    if reader.grids().is_empty() {
        return Err(format!("{shown}: the file holds no grid"));
    }
    reader.read_grid(0).map_err(|e| format!("{shown}: {e}"))
}

/// Writes `grid` alone to `path`, its metadata as it is (no statistics added).
pub(crate) fn write_grid(path: &Path, grid: &AnyGrid) -> CliResult {
    let mut writer = FileWriter::new(WriteOptions {
        grid_stats: false,
        ..WriteOptions::default()
    });
    writer.add(grid);
    writer
        .write_file(path)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(())
}

/// Runs `oxvdb csg`.
pub(crate) fn run(args: &CsgArgs) -> CliResult {
    let op = match args.op {
        CsgKind::Union => CsgOp::Union,
        CsgKind::Intersection => CsgOp::Intersection,
        CsgKind::Difference => CsgOp::Difference,
    };
    let (a, b) = (first_grid(&args.a)?, first_grid(&args.b)?);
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
    write_grid(&args.output, &out)
}

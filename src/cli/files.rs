//! The file plumbing the grid-to-grid subcommands share: read the first grid of IN,
//! write a grid to OUT with its name, transform, metadata and the file's metadata.

use std::path::Path;

use oxvdb::io::{AnyGrid, FileWriter, GridInfo, MetaMap, VdbReader, WriteOptions};
use oxvdb::tree::Grid;

use super::CliResult;

/// The first grid of a file, how it was stored, and the file's metadata.
pub(super) struct FirstGrid {
    pub grid: AnyGrid,
    pub info: GridInfo,
    pub file_metadata: MetaMap,
}

/// Reads the first grid of `path`.
pub(super) fn read_first_grid(path: &Path) -> Result<FirstGrid, String> {
    let shown = path.display();
    let mut reader = VdbReader::open(path).map_err(|e| format!("{shown}: {e}"))?;
    if reader.grids().is_empty() {
        return Err(format!("{shown}: the file holds no grid"));
    }
    let grid = reader.read_grid(0).map_err(|e| format!("{shown}: {e}"))?;
    let info = reader
        .read_grid_info(0)
        .map_err(|e| format!("{shown}: {e}"))?;
    Ok(FirstGrid {
        grid,
        info,
        file_metadata: reader.metadata().clone(),
    })
}

/// Writes `grid` alone to `path`, stored as `info` says (compression, map type,
/// precision), with the file metadata `file_metadata`.
pub(super) fn write_grid(
    path: &Path,
    grid: &AnyGrid,
    info: Option<&GridInfo>,
    file_metadata: MetaMap,
) -> CliResult {
    let mut writer = FileWriter::new(WriteOptions {
        grid_stats: false,
        ..WriteOptions::default()
    });
    writer.set_metadata(file_metadata);
    let index = writer.add(grid);
    if let Some(info) = info {
        writer.set_map_type(index, info.map_type)?;
        writer.set_compression_flags(index, info.compression)?;
        writer.set_half(index, info.half_float)?;
    }
    writer
        .write_file(path)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(())
}

/// Reads the first grid of `input`, which must be float or double, applies `edit_f32`
/// or `edit_f64` to it and writes it to `output` stored as it was read, with the file's
/// metadata. `tool` names the subcommand in the error for other value types.
pub(super) fn edit_first_float_grid(
    input: &Path,
    output: &Path,
    tool: &str,
    edit_f32: impl FnOnce(&mut Grid<f32>) -> CliResult,
    edit_f64: impl FnOnce(&mut Grid<f64>) -> CliResult,
) -> CliResult {
    let mut first = read_first_grid(input)?;
    match &mut first.grid {
        AnyGrid::Float(g) => edit_f32(g)?,
        AnyGrid::Double(g) => edit_f64(g)?,
        other => {
            return Err(format!(
                "{}: {tool} needs a float or double grid, the first grid is {}",
                input.display(),
                other.value_type().name()
            )
            .into());
        }
    }
    write_grid(output, &first.grid, Some(&first.info), first.file_metadata)
}

//! `oxvdb dilate` and `oxvdb erode`: the active set of the first grid of a file, dilated
//! or eroded (OpenVDB's `dilateActiveValues` / `erodeActiveValues` with its default tile
//! policy, PRESERVE_TILES), written with the grid's name, transform, metadata (statistics
//! recomputed) and compression.

use std::path::PathBuf;

use clap::Args;

use oxvdb::io::{AnyGrid, FileWriter, STATS_METADATA, VdbReader, WriteOptions};
use oxvdb::tools::{NearestNeighbors, TilePolicy, dilate_active_values, erode_active_values};

use super::CliResult;

/// Arguments of `oxvdb dilate` and `oxvdb erode`.
#[derive(Args, Debug)]
pub struct MorphologyArgs {
    /// The file to read; its first grid is used.
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The file to write (the one grid).
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// Number of one-voxel steps.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub iterations: u32,
    /// Connectivity of a step: 6 (faces), 18 (faces and edges) or 26 (faces, edges and
    /// corners).
    #[arg(long, value_name = "6|18|26", default_value = "6", value_parser = parse_neighbors)]
    pub neighbors: NearestNeighbors,
}

fn parse_neighbors(s: &str) -> Result<NearestNeighbors, String> {
    s.parse::<u32>()
        .ok()
        .and_then(NearestNeighbors::from_count)
        .ok_or_else(|| format!("'{s}' is not 6, 18 or 26"))
}

/// Runs `oxvdb dilate` (`dilate` true) or `oxvdb erode`.
pub(crate) fn run(args: &MorphologyArgs, dilate: bool) -> CliResult {
    let input = args.input.display();
    let mut reader = VdbReader::open(&args.input).map_err(|e| format!("{input}: {e}"))?;
    if reader.grid_count() == 0 {
        return Err(format!("{input}: the file holds no grid").into());
    }
    let mut grid = reader.read_grid(0).map_err(|e| format!("{input}: {e}"))?;
    let info = reader
        .read_grid_info(0)
        .map_err(|e| format!("{input}: {e}"))?;
    let (n, nn, policy) = (args.iterations, args.neighbors, TilePolicy::PreserveTiles);
    macro_rules! apply {
        ($($variant:ident),*) => {
            match &mut grid {
                $(AnyGrid::$variant(g) => if dilate {
                    dilate_active_values(&mut g.tree, n, nn, policy)
                } else {
                    erode_active_values(&mut g.tree, n, nn, policy)
                },)*
            }
        };
    }
    apply!(Float, Double, Int32, Int64, Bool, Vec3s, Mask);

    // Statistics metadata the input had (bbox, voxel count, ...) is written afresh.
    let stats = STATS_METADATA.iter().any(|k| grid.metadata().contains(k));
    let mut writer = FileWriter::new(WriteOptions {
        compression: Default::default(),
        active_mask: true,
        half: false,
        grid_stats: stats,
    });
    writer.set_metadata(reader.metadata().clone());
    let index = writer.add(&grid);
    writer.set_map_type(index, info.map_type)?;
    writer.set_compression_flags(index, info.compression)?;
    writer.set_half(index, info.half_float)?;
    writer
        .write_file(&args.output)
        .map_err(|e| format!("{}: {e}", args.output.display()))?;
    Ok(())
}

//! `oxvdb copy`: rewrite a file with another compression or precision.

use std::path::PathBuf;

use clap::Args;

use oxvdb::io::{Compression, FileWriter, ValueType, VdbReader, WriteOptions};

use super::CliResult;
use super::progress::Bar;

/// Arguments of `oxvdb copy`.
#[derive(Args, Debug)]
pub struct CopyArgs {
    /// The file to read.
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The codec for every grid (none, zip or blosc), with active-mask compression; by
    /// default each grid keeps the compression flags it has in IN.
    #[arg(long, value_name = "CODEC")]
    pub compression: Option<Compression>,
    /// Store float and vec3s grids as 16-bit floats (other grids keep their precision).
    #[arg(long)]
    pub half: bool,
}

/// Runs `oxvdb copy`.
pub(crate) fn run(args: &CopyArgs) -> CliResult {
    let input = args.input.display();
    let mut reader = VdbReader::open(&args.input).map_err(|e| format!("{input}: {e}"))?;
    let names: Vec<String> = reader.grids().iter().map(|d| d.name.clone()).collect();
    let grids = {
        let (_bar, progress) = Bar::new("reading", names.clone());
        if let Some(p) = progress {
            reader.set_progress(p);
        }
        reader.read_grids().map_err(|e| format!("{input}: {e}"))?
    };
    let infos = (0..grids.len())
        .map(|i| reader.read_grid_info(i))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| format!("{input}: {e}"))?;

    let options = WriteOptions {
        compression: args.compression.unwrap_or_default(),
        active_mask: true,
        half: false,
        grid_stats: false,
    };
    let mut writer = FileWriter::new(options);
    writer.set_metadata(reader.metadata().clone());
    for (i, (grid, info)) in grids.iter().zip(&infos).enumerate() {
        let d = &info.descriptor;
        let parent = d
            .is_instance()
            .then(|| {
                reader.grids()[..i]
                    .iter()
                    .position(|p| p.unique_name == d.instance_parent)
            })
            .flatten();
        let index = match parent {
            Some(p) => writer.add_instance(grid, p)?,
            None => writer.add(grid),
        };
        writer.set_map_type(index, info.map_type)?;
        if args.compression.is_none() {
            writer.set_compression_flags(index, info.compression)?;
        }
        let real = matches!(grid.value_type(), ValueType::Float | ValueType::Vec3s);
        writer.set_half(index, info.half_float || (args.half && real))?;
    }
    let (_bar, progress) = Bar::new("writing", names);
    if let Some(p) = progress {
        writer.set_progress(p);
    }
    writer
        .write_file(&args.output)
        .map_err(|e| format!("{}: {e}", args.output.display()))?;
    Ok(())
}

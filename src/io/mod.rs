//! The `.vdb` file format: read files written by OpenVDB 10 and later (format versions
//! 222 to 225), write files (version 224) that OpenVDB reads.
//!
//! Supported: several grids per file, file and grid metadata ([`MetaMap`]), linear
//! transforms ([`MapType`]), root tiles and children, internal-node tiles, leaf buffers;
//! compression none, zip (zlib) and blosc (LZ4 with byte shuffle), each with or without
//! active-mask compression (every per-node code OpenVDB writes); grids stored as 16-bit
//! floats (`_HalfFloat`); grid instancing (a grid sharing another's tree); value types
//! float, double, int32, int64, bool, vec3s and mask in the standard `[5,4,3]` tree.
//!
//! ```
//! use oxvdb::io::{AnyGrid, FileWriter, VdbReader, WriteOptions};
//! use oxvdb::prelude::*;
//!
//! let mut sdf: Grid<f32> = Grid::new(3.0);
//! sdf.name = "surface".into();
//! sdf.metadata.insert("class", "level set");
//! sdf.tree.set_value(Coord::new(0, 0, 0), -1.0);
//! let mut mask: Grid<ValueMask> = Grid::new(ValueMask);
//! mask.tree.set_active_state(Coord::new(9, 9, 9), true);
//!
//! let mut writer = FileWriter::new(WriteOptions::default());
//! writer.add(&sdf);
//! writer.add(&mask);
//! let mut file = std::io::Cursor::new(Vec::new());
//! writer.write(&mut file).unwrap();
//!
//! let mut reader = VdbReader::new(std::io::Cursor::new(file.into_inner())).unwrap();
//! assert_eq!(reader.grid_count(), 2);
//! let i = reader.find("surface").unwrap();
//! let AnyGrid::Float(back) = reader.read_grid(i).unwrap() else { panic!() };
//! assert!(back.tree == sdf.tree);
//! assert_eq!(back.metadata.get_str("class"), Some("level set"));
//! ```

mod blosc;
mod bytes;
mod compression;
mod dump;
mod error;
mod grid;
mod header;
#[cfg(feature = "mesh-io")]
pub mod mesh;
mod metadata;
mod node;
mod reader;
mod transform;
mod value;
mod values;
mod writer;

pub use crate::tree::{MetaMap, MetaValue};
pub use compression::{
    COMPRESS_ACTIVE_MASK, COMPRESS_BLOSC, COMPRESS_ZIP, Compression, flags_to_string,
};
pub use dump::dump;
pub use error::{FileError, FileErrorKind, Result};
pub use grid::{AnyGrid, GridRef, ValueType};
pub use header::{
    FILE_VERSION, FileHeader, GridDescriptor, HALF_FLOAT_SUFFIX, LIBRARY_VERSION, MAX_FILE_VERSION,
    MIN_FILE_VERSION, UNIQUE_SEPARATOR,
};
pub use metadata::encode_meta_value;
pub use reader::{GridInfo, META_GRID_NAME, META_SAVE_HALF_FLOAT, VdbReader};
pub use transform::MapType;
pub use value::{FileValue, LeafFormat, RawValue};
pub use writer::{FileWriter, STATS_METADATA, WriteOptions, write_grids};

/// Where a read or write is: leaf buffers of grid `grid` (of `grid_count`) done so far.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Progress {
    /// Index of the grid being read or written.
    pub grid: usize,
    /// Number of grids in the file.
    pub grid_count: usize,
    /// Leaves of this grid decoded or encoded so far.
    pub leaves_done: u64,
    /// Leaves in this grid.
    pub leaves_total: u64,
}

/// A progress callback; it may be called from several threads.
pub type ProgressFn = dyn Fn(&Progress) + Send + Sync;

/// Reads every part of the in-memory file `bytes`: the header and grid table, then each
/// grid's metadata and transform, topology and buffers, continuing past errors so that
/// all of it is exercised; returns the first error. The fuzz target and the corrupt-file
/// tests run this on hostile input, where it must return an error, never panic or hang.
pub fn validate(bytes: &[u8]) -> Result<()> {
    let mut r = VdbReader::new(std::io::Cursor::new(bytes))?;
    let mut first = Ok(());
    for i in 0..r.grid_count() {
        let results = [
            r.read_grid_info(i).map(drop),
            r.read_grid_topology(i).map(drop),
            r.read_grid(i).map(drop),
        ];
        for res in results {
            if first.is_ok() {
                first = res;
            }
        }
    }
    first.and_then(|()| r.read_grids().map(drop))
}

/// Reads every grid of the file at `path`.
pub fn read_grids(path: impl AsRef<std::path::Path>) -> Result<Vec<AnyGrid>> {
    VdbReader::open(path)?.read_grids()
}

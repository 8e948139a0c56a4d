//! Writing `.vdb` files (format version 224) that OpenVDB 10 and later read.

use std::fs::File;
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::Path;

use glam::IVec3;

use crate::math::Coord;
use crate::tree::{MetaMap, MetaValue, Tree};

use super::bytes::put_u32;
use super::compression::{
    COMPRESS_ACTIVE_MASK, COMPRESS_BLOSC, COMPRESS_ZIP, Compression, flags_to_string,
};
use super::error::{FileError, Result};
use super::grid::{GridRef, with_grid};
use super::header::{GridDescriptor, new_uuid, unique_names, write_descriptor, write_header};
use super::metadata::{DELAYED_LOAD, check_meta_map, write_meta_map};
use super::node::{NodeIo, tree_type_name, write_tree_buffers, write_tree_topology};
use super::reader::{META_GRID_NAME, META_SAVE_HALF_FLOAT};
use super::transform::{MapType, write_transform};
use super::value::FileValue;
use super::values::ValueCodec;
use super::{Progress, ProgressFn};

/// Grid metadata OpenVDB's writer adds: the active box, memory, voxel count, compression.
pub const STATS_METADATA: [&str; 5] = [
    "file_bbox_min",
    "file_bbox_max",
    "file_mem_bytes",
    "file_voxel_count",
    "file_compression",
];

/// How a file is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WriteOptions {
    /// The codec for node value arrays.
    pub compression: Compression,
    /// Store only active values where the inactive ones can be rebuilt (OpenVDB's
    /// `COMPRESS_ACTIVE_MASK`; lossless either way).
    pub active_mask: bool,
    /// Store every float, double and vec3s grid as 16-bit floats (OpenVDB's
    /// `setSaveFloatAsHalf`); other grids keep their `is_saved_as_half_float` metadata.
    pub half: bool,
    /// Add OpenVDB's statistics metadata to each grid ([`STATS_METADATA`]), as OpenVDB's
    /// writer does by default. Off, grids keep their metadata exactly as it is.
    pub grid_stats: bool,
}

impl Default for WriteOptions {
    /// Blosc with active-mask compression, full precision, statistics metadata: what
    /// OpenVDB writes by default.
    fn default() -> Self {
        WriteOptions {
            compression: Compression::Blosc,
            active_mask: true,
            half: false,
            grid_stats: true,
        }
    }
}

/// One grid to write.
#[derive(Clone, Copy, Debug)]
struct Entry<'a> {
    grid: GridRef<'a>,
    map: Option<MapType>,
    half: Option<bool>,
    flags: Option<u32>,
    parent: Option<usize>,
}

/// Collects grids (borrowed) and file metadata, then writes them as one file.
///
/// ```
/// use oxvdb::io::{Compression, FileWriter, VdbReader, WriteOptions};
/// use oxvdb::prelude::*;
///
/// let mut grid: Grid<f32> = Grid::new(0.0);
/// grid.name = "density".into();
/// grid.tree.set_value(Coord::new(1, 2, 3), 0.5);
/// let options = WriteOptions { compression: Compression::Zip, ..Default::default() };
/// let mut writer = FileWriter::new(options);
/// writer.add(&grid);
/// let mut bytes = std::io::Cursor::new(Vec::new());
/// writer.write(&mut bytes).unwrap();
///
/// let mut reader = VdbReader::new(std::io::Cursor::new(bytes.into_inner())).unwrap();
/// let back = reader.read_grid_as::<f32>(0).unwrap();
/// assert!(back.tree == grid.tree);
/// ```
pub struct FileWriter<'a> {
    options: WriteOptions,
    metadata: MetaMap,
    entries: Vec<Entry<'a>>,
    progress: Option<Box<ProgressFn>>,
}

impl std::fmt::Debug for FileWriter<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FileWriter")
            .field("options", &self.options)
            .field("grids", &self.entries.len())
            .finish_non_exhaustive()
    }
}

impl<'a> FileWriter<'a> {
    /// A writer with no grids.
    pub fn new(options: WriteOptions) -> Self {
        FileWriter {
            options,
            metadata: MetaMap::new(),
            entries: Vec::new(),
            progress: None,
        }
    }

    /// The file's metadata.
    pub fn set_metadata(&mut self, metadata: MetaMap) {
        self.metadata = metadata;
    }

    /// Reports progress through `f` while leaf buffers are encoded.
    pub fn set_progress(&mut self, f: Box<ProgressFn>) {
        self.progress = Some(f);
    }

    /// Adds a grid; returns its index in the file.
    pub fn add(&mut self, grid: impl Into<GridRef<'a>>) -> usize {
        self.entries.push(Entry {
            grid: grid.into(),
            map: None,
            half: None,
            flags: None,
            parent: None,
        });
        self.entries.len() - 1
    }

    /// Adds a grid that shares the tree of grid `parent` (OpenVDB's instancing): only
    /// its metadata and transform are written, and readers give it the parent's tree
    /// (its own tree is not looked at). The parent must be an earlier, non-instance grid
    /// of the same value type; if the two differ in half-float storage, the grid is
    /// written whole instead, with a copy of the parent's tree, as OpenVDB does.
    pub fn add_instance(&mut self, grid: impl Into<GridRef<'a>>, parent: usize) -> Result<usize> {
        let grid = grid.into();
        let p = self.entries.get(parent).ok_or_else(|| {
            FileError::InvalidArgument(format!("instance of grid {parent}, which was not added"))
        })?;
        if p.parent.is_some() || p.grid.value_type() != grid.value_type() {
            return Err(FileError::InvalidArgument(format!(
                "grid {parent} is an instance or holds another value type"
            )));
        }
        self.entries.push(Entry {
            grid,
            map: None,
            half: None,
            flags: None,
            parent: Some(parent),
        });
        Ok(self.entries.len() - 1)
    }

    /// Stores grid `index`'s transform as map type `map` (the default is the simplest
    /// that fits, [`MapType::infer`]). Fails if the map cannot represent the transform.
    pub fn set_map_type(&mut self, index: usize, map: MapType) -> Result<()> {
        let e = self
            .entries
            .get_mut(index)
            .ok_or_else(|| FileError::InvalidArgument(format!("no grid {index}")))?;
        if !map.fits(e.grid.transform()) {
            return Err(FileError::InvalidArgument(format!(
                "grid {index}'s transform is not a {}",
                map.name()
            )));
        }
        e.map = Some(map);
        Ok(())
    }

    /// Stores grid `index` as 16-bit floats or not, whatever the options and its
    /// metadata say (only float, double and vec3s grids are converted).
    pub fn set_half(&mut self, index: usize, half: bool) -> Result<()> {
        let e = self
            .entries
            .get_mut(index)
            .ok_or_else(|| FileError::InvalidArgument(format!("no grid {index}")))?;
        e.half = Some(half);
        Ok(())
    }

    /// Compresses grid `index` with `compression` (and active-mask compression if
    /// `active_mask`), whatever the options say.
    pub fn set_compression(
        &mut self,
        index: usize,
        compression: Compression,
        active_mask: bool,
    ) -> Result<()> {
        let e = self
            .entries
            .get_mut(index)
            .ok_or_else(|| FileError::InvalidArgument(format!("no grid {index}")))?;
        e.flags = Some(compression.flags(active_mask));
        Ok(())
    }

    /// Compresses grid `index` with the file flag bits `flags` (`COMPRESS_ZIP`,
    /// `COMPRESS_BLOSC`, `COMPRESS_ACTIVE_MASK`; other bits are dropped), as
    /// [`super::GridInfo::compression`] reports a grid's, whatever the options say.
    pub fn set_compression_flags(&mut self, index: usize, flags: u32) -> Result<()> {
        let e = self
            .entries
            .get_mut(index)
            .ok_or_else(|| FileError::InvalidArgument(format!("no grid {index}")))?;
        e.flags = Some(flags & (COMPRESS_ZIP | COMPRESS_BLOSC | COMPRESS_ACTIVE_MASK));
        Ok(())
    }

    /// Whether grid `e` is saved as half floats (for non-real types: what its metadata
    /// says, which only sets the type name's suffix, as in OpenVDB).
    fn half_of(&self, e: &Entry<'_>) -> bool {
        let meta = e
            .grid
            .metadata()
            .get_bool(META_SAVE_HALF_FLOAT)
            .unwrap_or(false);
        if e.grid.value_type().is_real() {
            e.half.unwrap_or(self.options.half || meta)
        } else {
            meta
        }
    }

    /// The metadata written for grid `e`, whose tree is that of `tree` (with statistics
    /// of that tree unless `instance`).
    fn grid_metadata(
        &self,
        e: &Entry<'_>,
        tree: GridRef<'_>,
        half: bool,
        flags: u32,
        instance: bool,
    ) -> Result<MetaMap> {
        let g = e.grid;
        let mut meta = g.metadata().clone();
        meta.remove(DELAYED_LOAD);
        if !g.name().is_empty() || meta.contains(META_GRID_NAME) {
            meta.insert(META_GRID_NAME, g.name());
        }
        if g.value_type().is_real() {
            if half {
                meta.insert(META_SAVE_HALF_FLOAT, true);
            } else if meta.contains(META_SAVE_HALF_FLOAT) {
                meta.insert(META_SAVE_HALF_FLOAT, false);
            }
        }
        if self.options.grid_stats && !instance {
            let bbox = tree.active_bbox();
            let to_v = |c: Coord| IVec3::new(c.x, c.y, c.z);
            meta.insert("file_bbox_min", to_v(bbox.map_or(Coord::MAX, |b| b.min)));
            meta.insert("file_bbox_max", to_v(bbox.map_or(Coord::MIN, |b| b.max)));
            meta.insert("file_mem_bytes", MetaValue::Int64(tree.mem_usage() as i64));
            meta.insert(
                "file_voxel_count",
                MetaValue::Int64(tree.active_voxel_count() as i64),
            );
            meta.insert("file_compression", flags_to_string(flags));
        }
        check_meta_map(&meta)?;
        Ok(meta)
    }

    /// Writes the file to `w`, at its current position. Offsets in the file count from
    /// the start of `w`, as OpenVDB's do.
    pub fn write<W: Write + Seek>(&self, w: &mut W) -> Result<()> {
        check_meta_map(&self.metadata)?;
        if self.entries.len() > i32::MAX as usize {
            return Err(FileError::InvalidArgument("too many grids".into()));
        }
        let mut head = Vec::new();
        write_header(&mut head, &new_uuid());
        write_meta_map(&mut head, &self.metadata);
        put_u32(&mut head, self.entries.len() as u32);
        w.write_all(&head)?;

        let names: Vec<&str> = self.entries.iter().map(|e| e.grid.name()).collect();
        let unique = unique_names(&names);
        let default_flags = self.options.compression.flags(self.options.active_mask);
        let halves: Vec<bool> = self.entries.iter().map(|e| self.half_of(e)).collect();
        for (i, e) in self.entries.iter().enumerate() {
            let half = halves[i];
            let flags = e.flags.unwrap_or(default_flags);
            let parent = e.parent.filter(|&p| halves[p] == half);
            // An instance written whole holds its parent's tree.
            let tree = e.parent.map_or(e.grid, |p| self.entries[p].grid);
            let tree_type = with_grid!(GridRef, e.grid, g => tree_type_of(&g.tree));
            let mut d = GridDescriptor {
                name: e.grid.name().to_owned(),
                unique_name: unique[i].clone(),
                tree_type,
                value_type: Some(e.grid.value_type()),
                half_float: half,
                instance_parent: parent.map(|p| unique[p].clone()).unwrap_or_default(),
                grid_pos: 0,
                block_pos: 0,
                end_pos: 0,
            };
            let mut buf = Vec::new();
            write_descriptor(&mut buf, &d);
            let desc_pos = w.stream_position()?;
            w.write_all(&buf)?;
            d.grid_pos = w.stream_position()?;

            let mut body = Vec::new();
            put_u32(&mut body, flags);
            write_meta_map(
                &mut body,
                &self.grid_metadata(e, tree, half, flags, parent.is_some())?,
            );
            let t = e.grid.transform();
            let map = e
                .map
                .filter(|m| m.fits(t))
                .unwrap_or_else(|| MapType::infer(t));
            write_transform(&mut body, t, map);
            if parent.is_none() {
                let progress = |done: u64, total: u64| {
                    if let Some(p) = &self.progress {
                        p(&Progress {
                            grid: i,
                            grid_count: self.entries.len(),
                            leaves_done: done,
                            leaves_total: total,
                        });
                    }
                };
                d.block_pos = with_grid!(GridRef, tree, g => {
                    write_tree(w, &mut body, &g.tree, flags, half, &progress)?
                });
            } else {
                w.write_all(&body)?;
            }
            d.end_pos = w.stream_position()?;
            buf.clear();
            write_descriptor(&mut buf, &d);
            w.seek(SeekFrom::Start(desc_pos))?;
            w.write_all(&buf)?;
            w.seek(SeekFrom::Start(d.end_pos))?;
        }
        w.flush()?;
        Ok(())
    }

    /// Writes the file at `path`, replacing any file there. The data goes to a temporary
    /// file beside it, renamed to `path` once complete: on failure `path` is untouched
    /// (so a file can be rewritten in place from grids read out of it).
    pub fn write_file(&self, path: impl AsRef<Path>) -> Result<()> {
        let path = path.as_ref();
        let mut tmp = path.as_os_str().to_owned();
        tmp.push(format!(".oxvdb-tmp-{}", std::process::id()));
        let tmp = std::path::PathBuf::from(tmp);
        let result = (|| {
            let mut w = BufWriter::new(File::create(&tmp)?);
            self.write(&mut w)?;
            w.into_inner()
                .map_err(|e| FileError::Io(e.into_error()))?
                .sync_all()?;
            std::fs::rename(&tmp, path)?;
            Ok(())
        })();
        if result.is_err() {
            let _ = std::fs::remove_file(&tmp);
        }
        result
    }
}

fn tree_type_of<C: NodeIo>(_tree: &Tree<C>) -> String {
    tree_type_name::<C>()
}

/// Writes `head` (the grid's flags, metadata and transform), the tree's topology and
/// its buffers; returns the buffers' offset.
fn write_tree<W: Write + Seek, C: NodeIo>(
    w: &mut W,
    head: &mut Vec<u8>,
    tree: &Tree<C>,
    flags: u32,
    half: bool,
    progress: &dyn Fn(u64, u64),
) -> Result<u64> {
    let background = tree.background().to_stored(false);
    let codec = ValueCodec {
        flags,
        half,
        background,
    };
    write_tree_topology(head, tree, &codec);
    w.write_all(head)?;
    let block_pos = w.stream_position()?;
    let total = tree.leaf_count();
    progress(0, total);
    write_tree_buffers(tree, &codec, |bytes, done| {
        progress(done, total);
        w.write_all(bytes)
    })?;
    Ok(block_pos)
}

/// Writes `grids` to the file at `path` with `options`.
pub fn write_grids<'a>(
    path: impl AsRef<Path>,
    grids: impl IntoIterator<Item = GridRef<'a>>,
    options: WriteOptions,
) -> Result<()> {
    let mut w = FileWriter::new(options);
    for g in grids {
        w.add(g);
    }
    w.write_file(path)
}

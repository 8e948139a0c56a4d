//! Reading `.vdb` files: the header and grid table on opening, then any grid by index
//! or name without decoding the others.

use std::fs::File;
use std::io::{BufReader, Read, Seek, SeekFrom};
use std::path::Path;

use crate::math::Transform;
use crate::tree::{Grid, MetaMap, Tree, Upper};

use super::bytes::Cursor;
use super::error::{FileError, Result};
use super::grid::{AnyGrid, ValueType};
use super::header::{FileHeader, GridDescriptor, HEADER_LEN, read_descriptor, read_header};
use super::metadata::read_meta_map;
use super::node::{NodeIo, read_tree_buffers, read_tree_topology};
use super::transform::{MapType, read_transform};
use super::value::FileValue;
use super::{Progress, ProgressFn};

/// Grid metadata that records whether floats are stored as 16-bit floats.
pub const META_SAVE_HALF_FLOAT: &str = "is_saved_as_half_float";
/// Grid metadata that holds the grid's name.
pub const META_GRID_NAME: &str = "name";

/// Everything about a grid but its tree: what [`VdbReader::read_grid_info`] returns.
#[derive(Clone, Debug, PartialEq)]
pub struct GridInfo {
    /// The grid's table entry.
    pub descriptor: GridDescriptor,
    /// The grid's compression flags (`COMPRESS_*` bits).
    pub compression: u32,
    /// The grid's metadata, as [`AnyGrid::metadata`] will hold it.
    pub metadata: MetaMap,
    /// The grid's transform.
    pub transform: Transform,
    /// The kind of map the transform is stored as.
    pub map_type: MapType,
    /// True if floating-point values are stored as 16-bit floats.
    pub half_float: bool,
}

/// An open `.vdb` file (or any seekable byte source holding one).
///
/// Opening reads the header, the file metadata and the grid table; each grid is then
/// read on request. Malformed input of any kind gives a [`FileError`]: reads are bounds
/// checked, counts and offsets are checked against the file's size before anything is
/// allocated for them, and compressed chunks must decode to their expected sizes.
pub struct VdbReader<R> {
    src: R,
    len: u64,
    header: FileHeader,
    metadata: MetaMap,
    grids: Vec<GridDescriptor>,
    /// The whole file, for files whose descriptors carry no offsets (streams).
    inline: Option<Vec<u8>>,
    progress: Option<Box<ProgressFn>>,
}

impl<R> std::fmt::Debug for VdbReader<R> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VdbReader")
            .field("header", &self.header)
            .field("grids", &self.grids)
            .finish_non_exhaustive()
    }
}

impl VdbReader<BufReader<File>> {
    /// Opens the file at `path`.
    pub fn open(path: impl AsRef<Path>) -> Result<Self> {
        VdbReader::new(BufReader::new(File::open(path)?))
    }
}

/// The grid data of a grid: compression, metadata, transform.
struct GridHead {
    flags: u32,
    metadata: MetaMap,
    transform: Transform,
    map_type: MapType,
    half: bool,
}

fn read_grid_head(cur: &mut Cursor<'_>, d: &GridDescriptor) -> Result<GridHead> {
    let flags = cur.u32("grid compression flags")?;
    let metadata = read_meta_map(cur, true)?;
    let (transform, map_type) = read_transform(cur)?;
    let half = metadata
        .get_bool(META_SAVE_HALF_FLOAT)
        .unwrap_or(d.half_float);
    Ok(GridHead {
        flags,
        metadata,
        transform,
        map_type,
        half,
    })
}

fn grid_count(cur: &mut Cursor<'_>) -> Result<usize> {
    let at = cur.offset();
    let n = cur.i32("grid count")?;
    if n < 0 || n as usize > cur.remaining() / 36 {
        return Err(FileError::corrupt(
            format!("grid count {n} does not fit the file"),
            at,
        ));
    }
    Ok(n as usize)
}

/// Decodes a tree of children `C` from a grid's topology and, unless `topology_only`,
/// its buffers.
fn decode_tree<C: NodeIo>(
    cur: &mut Cursor<'_>,
    head: &GridHead,
    topology_only: bool,
    progress: &(dyn Fn(u64, u64) + Sync),
) -> Result<Tree<C>> {
    let (mut tree, codec) = read_tree_topology::<C>(cur, head.flags, head.half)?;
    if !topology_only {
        read_tree_buffers(cur, &mut tree, &codec, progress)?;
    }
    Ok(tree)
}

/// Moves past a grid in a stream, returning its leaf-buffer offset.
fn skip_stream_grid(cur: &mut Cursor<'_>, d: &GridDescriptor) -> Result<u64> {
    let head = read_grid_head(cur, d)?;
    if d.is_instance() {
        return Ok(0);
    }
    fn skip<C: NodeIo>(cur: &mut Cursor<'_>, head: &GridHead) -> Result<u64> {
        let (tree, codec) = read_tree_topology::<C>(cur, head.flags, head.half)?;
        let block = cur.offset();
        for leaf in tree.leaves() {
            super::node::LeafIo::skip_buffer(leaf, cur, &codec)?;
        }
        Ok(block)
    }
    match d.value_type {
        Some(ValueType::Float) => skip::<Upper<f32>>(cur, &head),
        Some(ValueType::Double) => skip::<Upper<f64>>(cur, &head),
        Some(ValueType::Int32) => skip::<Upper<i32>>(cur, &head),
        Some(ValueType::Int64) => skip::<Upper<i64>>(cur, &head),
        Some(ValueType::Bool) => skip::<Upper<bool>>(cur, &head),
        Some(ValueType::Vec3s) => skip::<Upper<glam::Vec3>>(cur, &head),
        Some(ValueType::Mask) => skip::<Upper<crate::tree::ValueMask>>(cur, &head),
        None => Err(FileError::Unsupported(format!(
            "grid type {} (in a stream, later grids cannot be reached past it)",
            d.tree_type
        ))),
    }
}

impl<R: Read + Seek> VdbReader<R> {
    /// Reads the header, file metadata and grid table from `src`.
    pub fn new(mut src: R) -> Result<Self> {
        let len = src.seek(SeekFrom::End(0))?;
        let mut reader = VdbReader {
            src,
            len,
            header: FileHeader {
                file_version: 0,
                library_version: (0, 0),
                has_grid_offsets: true,
                uuid: String::new(),
            },
            metadata: MetaMap::new(),
            grids: Vec::new(),
            inline: None,
            progress: None,
        };
        let first = reader.read_range(0, len.min(HEADER_LEN as u64))?;
        reader.header = read_header(&mut Cursor::new(&first, 0))?;
        if first.len() < HEADER_LEN {
            return Err(FileError::Truncated {
                what: "file header",
                offset: 0,
            });
        }
        if reader.header.has_grid_offsets {
            reader.read_table()?;
        } else {
            reader.read_stream_table()?;
        }
        Ok(reader)
    }

    /// Bytes `start..end` of the source (the caller keeps them inside the file).
    fn read_range(&mut self, start: u64, end: u64) -> Result<Vec<u8>> {
        if let Some(all) = &self.inline {
            return Ok(all[start as usize..end as usize].to_vec());
        }
        self.src.seek(SeekFrom::Start(start))?;
        let mut buf = vec![0u8; (end - start) as usize];
        self.src.read_exact(&mut buf)?;
        Ok(buf)
    }

    /// Parses something of unknown size at `pos`, reading more of the file while the
    /// parser runs out of bytes; returns it and the offset just past it.
    fn parse_at<T>(
        &mut self,
        pos: u64,
        f: impl Fn(&mut Cursor<'_>) -> Result<T>,
    ) -> Result<(T, u64)> {
        let mut chunk = 4096u64;
        loop {
            let end = pos.saturating_add(chunk).min(self.len);
            let buf = self.read_range(pos, end)?;
            let mut cur = Cursor::new(&buf, pos);
            match f(&mut cur) {
                Ok(v) => return Ok((v, cur.offset())),
                Err(FileError::Truncated { .. }) if end < self.len => {
                    chunk = chunk.saturating_mul(8)
                }
                Err(e) => return Err(e),
            }
        }
    }

    /// Reads the file metadata and the descriptors of a file with grid offsets.
    fn read_table(&mut self) -> Result<()> {
        let len = self.len;
        let ((metadata, count), mut pos) = self.parse_at(HEADER_LEN as u64, |cur| {
            let m = read_meta_map(cur, false)?;
            // A descriptor needs at least 36 bytes: bound the count by the file size.
            let at = cur.offset();
            let n = cur.i32("grid count")?;
            if n < 0 || n as u64 > (len - cur.offset()) / 36 {
                return Err(FileError::corrupt(
                    format!("grid count {n} does not fit the file"),
                    at,
                ));
            }
            Ok((m, n as usize))
        })?;
        self.metadata = metadata;
        for i in 0..count {
            let start = pos;
            let (d, after) = self.parse_at(pos, read_descriptor)?;
            let bad = |what: String| {
                Err(FileError::corrupt(
                    format!("grid {i} ({:?}): {what}", d.unique_name),
                    start,
                ))
            };
            if d.grid_pos < after || d.end_pos < d.grid_pos || d.end_pos > self.len {
                return bad(format!(
                    "offsets {}..{} lie outside the file's {} bytes",
                    d.grid_pos, d.end_pos, self.len
                ));
            }
            if d.block_pos != 0 && (d.block_pos < d.grid_pos || d.block_pos > d.end_pos) {
                return bad(format!(
                    "buffer offset {} lies outside the grid",
                    d.block_pos
                ));
            }
            if d.end_pos <= start && i + 1 < count {
                return bad("the next grid does not follow this one".into());
            }
            pos = d.end_pos;
            self.grids.push(d);
        }
        Ok(())
    }

    /// Reads a file without grid offsets (an OpenVDB stream): the whole file is kept in
    /// memory and every grid is parsed once to find where the next one starts.
    fn read_stream_table(&mut self) -> Result<()> {
        let all = self.read_range(0, self.len)?;
        let mut cur = Cursor::new(&all, 0);
        cur.skip(HEADER_LEN, "file header")?;
        self.metadata = read_meta_map(&mut cur, false)?;
        let count = grid_count(&mut cur)?;
        for _ in 0..count {
            let mut d = read_descriptor(&mut cur)?;
            d.grid_pos = cur.offset();
            d.block_pos = skip_stream_grid(&mut cur, &d)?;
            d.end_pos = cur.offset();
            self.grids.push(d);
        }
        self.inline = Some(all);
        Ok(())
    }

    /// The file header.
    pub fn header(&self) -> &FileHeader {
        &self.header
    }

    /// The file's metadata.
    pub fn metadata(&self) -> &MetaMap {
        &self.metadata
    }

    /// The grids in file order.
    pub fn grids(&self) -> &[GridDescriptor] {
        &self.grids
    }

    /// Number of grids.
    pub fn grid_count(&self) -> usize {
        self.grids.len()
    }

    /// The index of the grid called `name`: its unique name, its unique name as printed
    /// (`name[1]`), or, failing those, the first grid of that name.
    pub fn find(&self, name: &str) -> Option<usize> {
        let g = &self.grids;
        g.iter()
            .position(|d| d.unique_name == name)
            .or_else(|| g.iter().position(|d| d.display_name() == name))
            .or_else(|| g.iter().position(|d| d.name == name))
    }

    /// Reports progress through `f` while leaf buffers are decoded.
    pub fn set_progress(&mut self, f: Box<ProgressFn>) {
        self.progress = Some(f);
    }

    fn descriptor(&self, index: usize) -> Result<&GridDescriptor> {
        self.grids.get(index).ok_or_else(|| {
            FileError::GridNotFound(format!(
                "#{index} (the file has {} grids)",
                self.grids.len()
            ))
        })
    }

    /// The grid's compression, metadata and transform, without its tree.
    pub fn read_grid_info(&mut self, index: usize) -> Result<GridInfo> {
        let d = self.descriptor(index)?.clone();
        let (head, _) = self.parse_at(d.grid_pos, |cur| read_grid_head(cur, &d))?;
        Ok(GridInfo {
            descriptor: d,
            compression: head.flags,
            metadata: head.metadata,
            transform: head.transform,
            map_type: head.map_type,
            half_float: head.half,
        })
    }

    /// Reads grid `index`.
    pub fn read_grid(&mut self, index: usize) -> Result<AnyGrid> {
        self.read_any(index, false)
    }

    /// Reads the first grid called `name` (see [`VdbReader::find`]).
    pub fn read_grid_by_name(&mut self, name: &str) -> Result<AnyGrid> {
        let i = self
            .find(name)
            .ok_or_else(|| FileError::GridNotFound(format!("{name:?}")))?;
        self.read_grid(i)
    }

    /// Reads grid `index`'s metadata, transform and topology (nodes, tiles, active
    /// states) but not its leaf values, which hold the background: enough for active
    /// voxel counts and bounding boxes, at the cost of the topology only.
    pub fn read_grid_topology(&mut self, index: usize) -> Result<AnyGrid> {
        self.read_any(index, true)
    }

    /// Reads grid `index`, which must hold values of type `T`.
    pub fn read_grid_as<T: FileValue>(&mut self, index: usize) -> Result<Grid<T>> {
        let d = self.descriptor(index)?;
        if d.value_type.map(ValueType::name) != Some(T::TYPE_NAME) {
            return Err(FileError::TypeMismatch {
                expected: T::TYPE_NAME,
                found: d.tree_type.clone(),
            });
        }
        self.decode::<Upper<T>>(index, false, 0)
    }

    /// Reads every grid; grids that share a tree in the file get copies of one decoded tree.
    pub fn read_grids(&mut self) -> Result<Vec<AnyGrid>> {
        let mut out: Vec<AnyGrid> = Vec::with_capacity(self.grids.len());
        for i in 0..self.grids.len() {
            let d = self.grids[i].clone();
            let parent = d
                .is_instance()
                .then(|| {
                    self.grids[..i]
                        .iter()
                        .position(|p| p.unique_name == d.instance_parent)
                })
                .flatten();
            let grid = match parent {
                Some(p) if !self.grids[p].is_instance() => {
                    let info = self.read_grid_info(i)?;
                    let mut g = out[p].clone();
                    if g.value_type() != info.descriptor.value_type.unwrap_or(g.value_type()) {
                        return Err(FileError::corrupt(
                            format!(
                                "grid {:?} shares a tree of another value type",
                                d.unique_name
                            ),
                            info.descriptor.grid_pos,
                        ));
                    }
                    let name = grid_name(&info.descriptor, &info.metadata);
                    g.set_name(name);
                    *g.metadata_mut() = info.metadata;
                    super::grid::with_grid!(AnyGrid, &mut g, t => t.transform = info.transform);
                    g
                }
                _ => self.read_grid(i)?,
            };
            out.push(grid);
        }
        Ok(out)
    }

    fn read_any(&mut self, index: usize, topology_only: bool) -> Result<AnyGrid> {
        let d = self.descriptor(index)?;
        let t = d.value_type.ok_or_else(|| {
            FileError::Unsupported(format!("grid {:?} has type {}", d.unique_name, d.tree_type))
        })?;
        use crate::tree::ValueMask;
        use glam::Vec3;
        Ok(match t {
            ValueType::Float => {
                AnyGrid::Float(self.decode::<Upper<f32>>(index, topology_only, 0)?)
            }
            ValueType::Double => {
                AnyGrid::Double(self.decode::<Upper<f64>>(index, topology_only, 0)?)
            }
            ValueType::Int32 => {
                AnyGrid::Int32(self.decode::<Upper<i32>>(index, topology_only, 0)?)
            }
            ValueType::Int64 => {
                AnyGrid::Int64(self.decode::<Upper<i64>>(index, topology_only, 0)?)
            }
            ValueType::Bool => {
                AnyGrid::Bool(self.decode::<Upper<bool>>(index, topology_only, 0)?)
            }
            ValueType::Vec3s => {
                AnyGrid::Vec3s(self.decode::<Upper<Vec3>>(index, topology_only, 0)?)
            }
            ValueType::Mask => {
                AnyGrid::Mask(self.decode::<Upper<ValueMask>>(index, topology_only, 0)?)
            }
        })
    }

    /// Decodes grid `index` as a tree of children `C`; `depth` counts instance links.
    fn decode<C: NodeIo>(
        &mut self,
        index: usize,
        topology_only: bool,
        depth: usize,
    ) -> Result<Grid<C::Value, C>> {
        let d = self.descriptor(index)?.clone();
        let end = if topology_only && d.block_pos > d.grid_pos && !d.is_instance() {
            d.block_pos
        } else {
            d.end_pos
        };
        let bytes = self.read_range(d.grid_pos, end)?;
        let mut cur = Cursor::new(&bytes, d.grid_pos);
        let head = read_grid_head(&mut cur, &d)?;
        let tree = if d.is_instance() {
            let parent = self
                .grids
                .iter()
                .position(|p| p.unique_name == d.instance_parent)
                .ok_or_else(|| {
                    FileError::corrupt(
                        format!(
                            "grid {:?} shares the tree of missing grid {:?}",
                            d.unique_name, d.instance_parent
                        ),
                        d.grid_pos,
                    )
                })?;
            if self.grids[parent].value_type != d.value_type
                || depth >= self.grids.len()
                || parent == index
            {
                return Err(FileError::corrupt(
                    format!(
                        "grid {:?} shares the tree of an unusable grid {:?}",
                        d.unique_name, d.instance_parent
                    ),
                    d.grid_pos,
                ));
            }
            self.decode::<C>(parent, topology_only, depth + 1)?.tree
        } else {
            let grid_count = self.grids.len();
            let progress = self.progress.as_deref();
            let report = |done: u64, total: u64| {
                if let Some(p) = progress {
                    p(&Progress {
                        grid: index,
                        grid_count,
                        leaves_done: done,
                        leaves_total: total,
                    });
                }
            };
            decode_tree::<C>(&mut cur, &head, topology_only, &report)?
        };
        Ok(Grid {
            name: grid_name(&d, &head.metadata),
            tree,
            transform: head.transform,
            metadata: head.metadata,
        })
    }
}

/// A grid's name: its `name` metadata, as OpenVDB's `getName`, else the descriptor's.
fn grid_name(d: &GridDescriptor, meta: &MetaMap) -> String {
    meta.get_str(META_GRID_NAME).unwrap_or(&d.name).to_owned()
}

//! The file header and grid descriptors.
//!
//! A file is: the magic number (i64 `0x56444220`), the format version (u32), the
//! library's major and minor version (u32 each), a byte that is 1 if descriptors carry
//! grid offsets, a 36-character UUID, the file metadata, the grid count (i32), then per
//! grid its descriptor and data. A descriptor is the grid's unique name (the name, plus
//! `"\x1e"` and a number where names repeat or are empty), its type name (`Tree_float_5_4_3`,
//! with `_HalfFloat` appended if floats are stored as 16-bit), the unique name of the grid
//! whose tree it shares (empty if none) and three i64 file offsets: the grid's data, its
//! leaf buffers and its end. A grid's data is its compression flags (u32), metadata,
//! transform, then, unless it shares a tree, the tree's topology and buffers.

use super::bytes::{Cursor, put_bytes, put_i64};
use super::error::{FileError, Result};
use super::grid::ValueType;

/// The magic number every file starts with.
pub(crate) const MAGIC: i64 = 0x5644_4220;
/// The oldest file format version read (active-mask compression per node).
pub const MIN_FILE_VERSION: u32 = 222;
/// The newest file format version read (OpenVDB 12's half grids).
pub const MAX_FILE_VERSION: u32 = 225;
/// The file format version written (OpenVDB 10's).
pub const FILE_VERSION: u32 = 224;
/// The library version written into files: the OpenVDB release whose files oxvdb's
/// output reproduces (readers only use it for pre-6.2 compatibility).
pub const LIBRARY_VERSION: (u32, u32) = (10, 0);
/// What OpenVDB appends to the type name of grids stored as 16-bit floats.
pub const HALF_FLOAT_SUFFIX: &str = "_HalfFloat";
/// OpenVDB's separator between a grid name and its number in a unique name.
pub const UNIQUE_SEPARATOR: char = '\u{1e}';
/// Header bytes before the file metadata.
pub(crate) const HEADER_LEN: usize = 8 + 4 + 4 + 4 + 1 + 36;

/// A file's header.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FileHeader {
    /// The file format version (222 to 225).
    pub file_version: u32,
    /// The major and minor version of the library that wrote the file.
    pub library_version: (u32, u32),
    /// True if grid descriptors carry file offsets (files; false for streams).
    pub has_grid_offsets: bool,
    /// The file's 36-character identifier.
    pub uuid: String,
}

/// Reads the fixed part of the header.
pub(crate) fn read_header(cur: &mut Cursor<'_>) -> Result<FileHeader> {
    let magic = cur
        .array::<8>("magic number")
        .map_err(|_| FileError::NotVdb)?;
    if i64::from_le_bytes(magic) != MAGIC {
        return Err(FileError::NotVdb);
    }
    let file_version = cur.u32("file version")?;
    if !(MIN_FILE_VERSION..=MAX_FILE_VERSION).contains(&file_version) {
        return Err(FileError::UnsupportedVersion(file_version));
    }
    let major = cur.u32("library version")?;
    let minor = cur.u32("library version")?;
    let has_grid_offsets = cur.u8("grid offsets flag")? != 0;
    let uuid = String::from_utf8_lossy(cur.take(36, "file UUID")?).into_owned();
    Ok(FileHeader {
        file_version,
        library_version: (major, minor),
        has_grid_offsets,
        uuid,
    })
}

/// Appends the fixed part of a header (version [`FILE_VERSION`], with grid offsets).
pub(crate) fn write_header(out: &mut Vec<u8>, uuid: &str) {
    put_i64(out, MAGIC);
    out.extend_from_slice(&FILE_VERSION.to_le_bytes());
    out.extend_from_slice(&LIBRARY_VERSION.0.to_le_bytes());
    out.extend_from_slice(&LIBRARY_VERSION.1.to_le_bytes());
    out.push(1);
    let mut id = uuid.as_bytes().to_vec();
    id.resize(36, b'0');
    out.extend_from_slice(&id);
}

/// A new random-looking UUID in OpenVDB's layout (8-4-4-4-12 upper-case hex digits).
pub(crate) fn new_uuid() -> String {
    use std::hash::{BuildHasher, Hasher};
    let mut bits = 0u128;
    for i in 0..2u64 {
        let mut h = std::collections::hash_map::RandomState::new().build_hasher();
        h.write_u64(i);
        if let Ok(t) = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH) {
            h.write_u128(t.as_nanos());
        }
        h.write_u32(std::process::id());
        bits = bits << 64 | h.finish() as u128;
    }
    let hex = format!("{bits:032X}");
    format!(
        "{}-{}-{}-{}-{}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// A grid's entry in a file's table of grids.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GridDescriptor {
    /// The grid's name (the unique name without its number).
    pub name: String,
    /// The name that tells this grid apart from others of the same name in the file.
    pub unique_name: String,
    /// The tree type as stored, without `_HalfFloat` (for example `Tree_float_5_4_3`).
    pub tree_type: String,
    /// The value type, if oxvdb reads this tree type.
    pub value_type: Option<ValueType>,
    /// True if the type name says floats are stored as 16-bit floats.
    pub half_float: bool,
    /// The unique name of the grid whose tree this one shares (empty if none).
    pub instance_parent: String,
    /// File offset of the grid's data (compression flags, metadata, transform).
    pub grid_pos: u64,
    /// File offset of the leaf buffers (0 for an instance).
    pub block_pos: u64,
    /// File offset just past the grid.
    pub end_pos: u64,
}

impl GridDescriptor {
    /// True if this grid shares another grid's tree.
    pub fn is_instance(&self) -> bool {
        !self.instance_parent.is_empty()
    }

    /// The unique name as OpenVDB prints it: `name[1]` for `name\x1e1`.
    pub fn display_name(&self) -> String {
        match self.unique_name.split_once(UNIQUE_SEPARATOR) {
            Some((n, k)) => format!("{n}[{k}]"),
            None => self.unique_name.clone(),
        }
    }
}

/// The value type of a tree type name, for the standard `[5,4,3]` configuration.
pub(crate) fn value_type_of(tree_type: &str) -> Option<ValueType> {
    let rest = tree_type.strip_prefix("Tree_")?.strip_suffix("_5_4_3")?;
    ValueType::from_name(rest)
}

/// Reads a descriptor's names, and its offsets if `offsets` (else they stay 0).
pub(crate) fn read_descriptor(cur: &mut Cursor<'_>) -> Result<GridDescriptor> {
    let unique_name = cur.string("grid name")?;
    let mut tree_type = cur.string("grid type")?;
    let half_float = tree_type.ends_with(HALF_FLOAT_SUFFIX);
    if half_float {
        tree_type.truncate(tree_type.len() - HALF_FLOAT_SUFFIX.len());
    }
    let instance_parent = cur.string("instance parent name")?;
    let mut pos = [0u64; 3];
    for p in &mut pos {
        let at = cur.offset();
        let v = cur.i64("grid offset")?;
        *p = u64::try_from(v)
            .map_err(|_| FileError::corrupt(format!("negative grid offset {v}"), at))?;
    }
    let name = match unique_name.split_once(UNIQUE_SEPARATOR) {
        Some((n, _)) => n.to_owned(),
        None => unique_name.clone(),
    };
    Ok(GridDescriptor {
        name,
        unique_name,
        value_type: value_type_of(&tree_type),
        tree_type,
        half_float,
        instance_parent,
        grid_pos: pos[0],
        block_pos: pos[1],
        end_pos: pos[2],
    })
}

/// Appends a descriptor.
pub(crate) fn write_descriptor(out: &mut Vec<u8>, d: &GridDescriptor) {
    put_bytes(out, d.unique_name.as_bytes());
    let mut t = d.tree_type.clone();
    if d.half_float {
        t.push_str(HALF_FLOAT_SUFFIX);
    }
    put_bytes(out, t.as_bytes());
    put_bytes(out, d.instance_parent.as_bytes());
    for p in [d.grid_pos, d.block_pos, d.end_pos] {
        put_i64(out, p as i64);
    }
}

/// Unique names for grids named `names`, as OpenVDB's writer makes them: a name that
/// is empty or used more than once gets `"\x1e"` and the first free number from 0.
pub(crate) fn unique_names(names: &[&str]) -> Vec<String> {
    let mut used = std::collections::HashSet::new();
    names
        .iter()
        .map(|&name| {
            let repeated = names.iter().filter(|&&n| n == name).count() > 1;
            let mut unique = if name.is_empty() || repeated {
                format!("{name}{UNIQUE_SEPARATOR}0")
            } else {
                name.to_owned()
            };
            let mut k = 1;
            while used.contains(&unique) {
                unique = format!("{name}{UNIQUE_SEPARATOR}{k}");
                k += 1;
            }
            used.insert(unique.clone());
            unique
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_and_descriptor_round_trip() {
        let mut out = Vec::new();
        let id = new_uuid();
        assert_eq!(id.len(), 36);
        write_header(&mut out, &id);
        assert_eq!(out.len(), HEADER_LEN);
        let h = read_header(&mut Cursor::new(&out, 0)).unwrap();
        assert_eq!(h.file_version, FILE_VERSION);
        assert_eq!(h.uuid, id);
        out[8] = 200;
        assert!(matches!(
            read_header(&mut Cursor::new(&out, 0)),
            Err(FileError::UnsupportedVersion(200))
        ));
        out[0] = 0;
        assert!(matches!(
            read_header(&mut Cursor::new(&out, 0)),
            Err(FileError::NotVdb)
        ));

        let d = GridDescriptor {
            name: "a".into(),
            unique_name: "a\u{1e}1".into(),
            tree_type: "Tree_vec3s_5_4_3".into(),
            value_type: Some(ValueType::Vec3s),
            half_float: true,
            instance_parent: "a\u{1e}0".into(),
            grid_pos: 1,
            block_pos: 2,
            end_pos: 3,
        };
        let mut out = Vec::new();
        write_descriptor(&mut out, &d);
        assert_eq!(read_descriptor(&mut Cursor::new(&out, 0)).unwrap(), d);
        assert_eq!(d.display_name(), "a[1]");
        assert_eq!(value_type_of("Tree_ptdataidx32_5_4_3"), None);
        assert_eq!(value_type_of("Tree_float_6_5_4_3"), None);
    }

    #[test]
    fn unique_names_like_openvdb() {
        let sep = UNIQUE_SEPARATOR;
        assert_eq!(
            unique_names(&["a", "b", "a", "", "b\u{1e}0"]),
            [
                format!("a{sep}0"),
                "b".into(),
                format!("a{sep}1"),
                format!("{sep}0"),
                format!("b{sep}0")
            ]
        );
    }
}

//! Bad `.vdb` input gives a clear error, never a panic, a hang or a huge allocation:
//! truncation, wrong magic and versions, hostile counts and offsets, bad compressed
//! chunks, unknown grid types and maps, random corruption. The fuzz target's inputs
//! are replayed by tests/fuzz_corpus.rs.

mod io_common;

use glam::Vec3;
use io_common::*;
use oxvdb::io::{
    AnyGrid, Compression, FileError, FileErrorKind, FileWriter, VdbReader, WriteOptions, validate,
};
use oxvdb::math::Coord;
use oxvdb::tree::{Grid, MetaMap, ValueMask, ValueWrite};

/// A small file: a few voxels in one leaf (all active, so leaf arrays have no extras),
/// a tile, a root tile.
fn small_grid() -> Grid<f32> {
    let mut g: Grid<f32> = Grid::new(0.5);
    g.name = "small".into();
    for i in 0..512 {
        g.tree.set_value(
            Coord::new(i >> 6, (i >> 3) & 7, i & 7),
            (i % 7) as f32 * 0.25,
        );
    }
    g.tree.add_tile(1, Coord::new(64, 0, 0), 2.0, true).unwrap();
    g.tree
        .add_tile(3, Coord::new(-4096, 0, 0), 3.0, false)
        .unwrap();
    g
}

fn small_file(codec: Compression) -> Vec<u8> {
    let g = small_grid();
    let mut meta = MetaMap::new();
    meta.insert("creator", "io_corrupt");
    let options = WriteOptions {
        compression: codec,
        ..WriteOptions::default()
    };
    let mut w = FileWriter::new(options);
    w.set_metadata(meta);
    w.add(&g);
    let mut out = std::io::Cursor::new(Vec::new());
    w.write(&mut out).unwrap();
    out.into_inner()
}

fn kind(r: oxvdb::io::Result<()>) -> Option<FileErrorKind> {
    r.err().map(|e| {
        // Every error has a message.
        assert!(!e.to_string().is_empty());
        e.kind()
    })
}

fn find(hay: &[u8], needle: &[u8]) -> usize {
    hay.windows(needle.len())
        .position(|w| w == needle)
        .expect("pattern in file")
}

#[test]
fn valid_files_validate() {
    for codec in [Compression::None, Compression::Zip, Compression::Blosc] {
        validate(&small_file(codec)).unwrap();
    }
}

#[test]
fn truncated_files_are_errors() {
    for codec in [Compression::None, Compression::Zip, Compression::Blosc] {
        let bytes = small_file(codec);
        let step = (bytes.len() / 700).max(1);
        for cut in (0..bytes.len())
            .step_by(step)
            .chain(bytes.len() - 40..bytes.len())
        {
            let k = kind(validate(&bytes[..cut]));
            assert!(
                matches!(
                    k,
                    Some(FileErrorKind::Truncated | FileErrorKind::Corrupt | FileErrorKind::NotVdb)
                ),
                "cut at {cut}: {k:?}"
            );
        }
    }
}

#[test]
fn wrong_magic_and_versions() {
    let bytes = small_file(Compression::Blosc);
    assert_eq!(kind(validate(&[])), Some(FileErrorKind::NotVdb));
    assert_eq!(
        kind(validate(b"not a vdb file at all")),
        Some(FileErrorKind::NotVdb)
    );
    let mut b = bytes.clone();
    b[1] ^= 1;
    assert_eq!(kind(validate(&b)), Some(FileErrorKind::NotVdb));
    for v in [0u32, 221, 226, u32::MAX] {
        let mut b = bytes.clone();
        b[8..12].copy_from_slice(&v.to_le_bytes());
        assert!(matches!(
            VdbReader::new(std::io::Cursor::new(&b)),
            Err(FileError::UnsupportedVersion(x)) if x == v
        ));
    }
    for v in [222u32, 223, 225] {
        let mut b = bytes.clone();
        b[8..12].copy_from_slice(&v.to_le_bytes());
        validate(&b).unwrap();
    }
}

/// Offset of the grid count (after the header and the file metadata).
fn grid_count_at(bytes: &[u8]) -> usize {
    find(bytes, b"io_corrupt") + b"io_corrupt".len()
}

#[test]
fn hostile_counts() {
    let bytes = small_file(Compression::Zip);
    let patch = |at: usize, v: &[u8]| {
        let mut b = bytes.clone();
        b[at..at + v.len()].copy_from_slice(v);
        b
    };
    // File metadata count, grid counts.
    for v in [u32::MAX, 1 << 30, 2] {
        assert!(kind(validate(&patch(57, &v.to_le_bytes()))).is_some());
    }
    let gc = grid_count_at(&bytes);
    for v in [i32::MAX, -1, 1000] {
        assert_eq!(
            kind(validate(&patch(gc, &v.to_le_bytes()))),
            Some(FileErrorKind::Corrupt),
            "grid count {v}"
        );
    }
    // A huge string length (the first grid name's).
    assert!(kind(validate(&patch(gc + 4, &u32::MAX.to_le_bytes()))).is_some());
    // Root tile and child counts: the background (0.5) is followed by them.
    let mut r = VdbReader::new(std::io::Cursor::new(&bytes)).unwrap();
    let d = r.grids()[0].clone();
    r.read_grid(0).unwrap();
    let grid = &bytes[d.grid_pos as usize..];
    let root = d.grid_pos as usize + find(grid, &[1, 0, 0, 0, 0, 0, 0, 0x3f]) + 8;
    for v in [u32::MAX, 1 << 20, 5] {
        let k = kind(validate(&patch(root, &v.to_le_bytes())));
        assert!(
            matches!(k, Some(FileErrorKind::Corrupt | FileErrorKind::Truncated)),
            "{k:?}"
        );
        let k = kind(validate(&patch(root + 4, &v.to_le_bytes())));
        assert!(
            matches!(k, Some(FileErrorKind::Corrupt | FileErrorKind::Truncated)),
            "{k:?}"
        );
    }
    // A grid metadata entry with a huge value size.
    let m = d.grid_pos as usize + 4 + 4 + 4 + b"creator".len();
    let _ = kind(validate(&patch(m, &u32::MAX.to_le_bytes())));
}

#[test]
fn hostile_offsets() {
    let bytes = small_file(Compression::Blosc);
    let r = VdbReader::new(std::io::Cursor::new(&bytes)).unwrap();
    let d = r.grids()[0].clone();
    // The three offsets follow the descriptor's strings: name, type, parent.
    let at = grid_count_at(&bytes) + 4 + 4 + d.unique_name.len() + 4 + d.tree_type.len() + 4;
    assert_eq!(&bytes[at..at + 8], &(d.grid_pos as i64).to_le_bytes());
    let len = bytes.len() as i64;
    for (slot, v) in [
        (0, len + 1),
        (0, -1),
        (0, 0),
        (2, len + 100),
        (2, d.grid_pos as i64 - 1),
        (1, len * 2),
        (1, 3),
        (0, i64::MAX),
        (2, i64::MIN),
    ] {
        let mut b = bytes.clone();
        b[at + 8 * slot..at + 8 * slot + 8].copy_from_slice(&v.to_le_bytes());
        assert_eq!(
            kind(validate(&b)),
            Some(FileErrorKind::Corrupt),
            "offset {slot} = {v}"
        );
    }
    // Offsets that stay in the file but point at the wrong bytes.
    for (slot, v) in [
        (0, 60i64),
        (1, d.grid_pos as i64 + 5),
        (2, d.end_pos as i64 - 9),
    ] {
        let mut b = bytes.clone();
        b[at + 8 * slot..at + 8 * slot + 8].copy_from_slice(&v.to_le_bytes());
        let _ = kind(validate(&b));
    }
}

#[test]
fn bad_compressed_chunks() {
    for codec in [Compression::Zip, Compression::Blosc] {
        let bytes = small_file(codec);
        let r = VdbReader::new(std::io::Cursor::new(&bytes)).unwrap();
        let d = r.grids()[0].clone();
        // The only leaf: its value mask (64 bytes), code 0 (all values active), then the
        // chunk: an i64 size and the compressed bytes.
        let chunk = d.block_pos as usize + 64;
        assert_eq!(bytes[chunk], 0);
        let size_at = chunk + 1;
        let size = i64::from_le_bytes(bytes[size_at..size_at + 8].try_into().unwrap());
        assert!(size > 0 && size_at + 8 + size as usize == d.end_pos as usize);
        for v in [i64::MAX, i64::MIN, -5, -2048 - 1, 1, size - 1, size + 1] {
            let mut b = bytes.clone();
            b[size_at..size_at + 8].copy_from_slice(&v.to_le_bytes());
            assert!(
                matches!(
                    kind(validate(&b)),
                    Some(FileErrorKind::Corrupt | FileErrorKind::Truncated)
                ),
                "size {v}"
            );
        }
        // Garbage in every byte of the compressed data: an error or (where the codec
        // cannot tell) other values, never a panic.
        let data = size_at + 8;
        for i in data..d.end_pos as usize {
            let mut b = bytes.clone();
            b[i] ^= 0xa5;
            let _ = validate(&b);
        }
        if codec == Compression::Blosc {
            for (off, v) in [(0usize, 9u8), (2, 0x08), (2, 0x04), (2, 5 << 5), (3, 0)] {
                let mut b = bytes.clone();
                b[data + off] = v;
                assert!(
                    kind(validate(&b)).is_some(),
                    "blosc header byte {off} = {v}"
                );
            }
            for (off, v) in [
                (4usize, 4096u32),
                (8, 0),
                (12, 1 << 30),
                (12, 3),
                (16, 1 << 30),
            ] {
                let mut b = bytes.clone();
                b[data + off..data + off + 4].copy_from_slice(&v.to_le_bytes());
                assert!(
                    kind(validate(&b)).is_some(),
                    "blosc header field {off} = {v}"
                );
            }
        }
        // An unknown active-mask code.
        let mut b = bytes.clone();
        b[chunk] = 7;
        assert_eq!(kind(validate(&b)), Some(FileErrorKind::Corrupt));
    }
}

#[test]
fn unknown_grid_types_and_maps() {
    let a = small_grid();
    let mut b = test_grid::<Vec3>("b");
    b.transform = test_transform(1);
    let grids = vec![AnyGrid::from(a), AnyGrid::from(b)];
    let bytes = write_to_vec(&grids, &MetaMap::new(), WriteOptions::default());
    for (from, to) in [
        (&b"Tree_float_5_4_3"[..], &b"Tree_float_5_4_4"[..]),
        (b"Tree_float_5_4_3", b"Tree_vec3d_5_4_3"),
        (b"Tree_float_5_4_3", b"PointDataGrid___"),
    ] {
        let mut bad = bytes.clone();
        let at = find(&bad, from);
        bad[at..at + from.len()].copy_from_slice(to);
        let mut r = VdbReader::new(std::io::Cursor::new(&bad)).unwrap();
        assert_eq!(r.grids()[0].value_type, None);
        let e = r.read_grid(0).unwrap_err();
        assert_eq!(e.kind(), FileErrorKind::Unsupported);
        assert!(
            e.to_string().contains(std::str::from_utf8(to).unwrap()),
            "{e}"
        );
        // The other grid still reads.
        r.read_grid(1).unwrap();
        r.read_grid_info(0).unwrap();
    }
    let mut bad = bytes.clone();
    let at = find(&bad, b"\x08\x00\x00\x00ScaleMap") + 4;
    bad[at..at + 8].copy_from_slice(b"FrustMap");
    let mut r = VdbReader::new(std::io::Cursor::new(&bad)).unwrap();
    r.read_grid(0).unwrap();
    let e = r.read_grid(1).unwrap_err();
    assert!(
        e.kind() == FileErrorKind::Unsupported && e.to_string().contains("FrustMap"),
        "{e}"
    );
}

/// xorshift64*.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
}

#[test]
fn random_corruption_never_panics() {
    let mut files: Vec<Vec<u8>> = [Compression::None, Compression::Zip, Compression::Blosc]
        .into_iter()
        .map(small_file)
        .collect();
    let mut mask: Grid<ValueMask> = Grid::new(ValueMask);
    let mut flags: Grid<bool> = Grid::new(false);
    for i in 0..300 {
        mask.tree.set_value(Coord::new(i % 17, i % 5, i), ValueMask);
        flags
            .tree
            .set_value(Coord::new(i % 3, i, i % 11), i % 3 == 0);
    }
    files.push(write_to_vec(
        &[mask.into(), flags.into()],
        &MetaMap::new(),
        WriteOptions::default(),
    ));
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let start = std::time::Instant::now();
    for round in 0..400 {
        let mut b = files[round % files.len()].clone();
        for _ in 0..1 + rng.next() % 6 {
            let i = (rng.next() % b.len() as u64) as usize;
            b[i] = match rng.next() % 4 {
                0 => 0,
                1 => 0xff,
                _ => rng.next() as u8,
            };
        }
        let _ = validate(&b);
    }
    assert!(
        start.elapsed().as_secs() < 120,
        "corrupt input must not be slow"
    );
}

/// Regenerates oxvdb's own seeds in `fuzz/corpus/reader` (the others come from
/// OpenVDB: `io_gen`'s `tiny_*.vdb`, `empty.vdb`, `nogrids.vdb`):
/// `cargo test --test io_corrupt -- --ignored write_seed_corpus`.
#[test]
#[ignore]
fn write_seed_corpus() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/reader");
    std::fs::create_dir_all(&dir).unwrap();
    let mut mask: Grid<ValueMask> = Grid::new(ValueMask);
    let mut v: Grid<Vec3> = Grid::new(Vec3::ONE);
    let mut i: Grid<i32> = Grid::new(-1);
    for k in 0..60 {
        mask.tree.set_value(Coord::new(k % 9, k % 4, k), ValueMask);
        v.tree
            .set_value_off_to(Coord::new(k, 3, 1), Vec3::splat(k as f32));
        i.tree.set_value(Coord::new(2, k, 5), k * 3);
    }
    mask.tree
        .add_tile(1, Coord::new(64, 0, 0), ValueMask, true)
        .unwrap();
    let seeds: [(&str, Vec<AnyGrid>, WriteOptions); 3] = [
        (
            "ox_mask_int32_none.vdb",
            vec![mask.into(), i.clone().into()],
            WriteOptions {
                compression: Compression::None,
                ..Default::default()
            },
        ),
        (
            "ox_vec3s_half_blosc.vdb",
            vec![v.into()],
            WriteOptions {
                half: true,
                ..Default::default()
            },
        ),
        (
            "ox_int32_zip.vdb",
            vec![i.into()],
            WriteOptions {
                compression: Compression::Zip,
                ..Default::default()
            },
        ),
    ];
    for (name, grids, options) in seeds {
        std::fs::write(
            dir.join(name),
            write_to_vec(&grids, &MetaMap::new(), options),
        )
        .unwrap();
    }
    std::fs::write(
        dir.join("ox_small_blosc.vdb"),
        small_file(Compression::Blosc),
    )
    .unwrap();
}

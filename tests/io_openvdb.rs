//! Round trips through OpenVDB, driven by `make io-test` (mk/io.mk), which builds
//! `capi-tests/io/io_gen` and `io_check` against Debian's OpenVDB, has them write and
//! dump files into its build directory, and runs these tests with `--include-ignored`
//! and `OXVDB_IO_DIR` set to that directory: files written by OpenVDB must read in oxvdb
//! exactly as OpenVDB reads them, and files oxvdb writes here are then read back by
//! OpenVDB (capi-tests/io/run.sh).
//!
//! They need those files, so a plain `cargo test` lists them as ignored (counted, with the
//! reason); run without `OXVDB_IO_DIR` they fail.

mod io_common;

use std::path::PathBuf;

use glam::Vec3;
use io_common::*;
use oxvdb::io::{AnyGrid, Compression, FileWriter, VdbReader, WriteOptions};
use oxvdb::tree::{MetaMap, ValueMask};

/// The directory `make io-test` fills with OpenVDB's files (`files/`) and dumps (`out/`).
fn io_dir() -> PathBuf {
    std::env::var_os("OXVDB_IO_DIR").map(PathBuf::from).expect(
        "OXVDB_IO_DIR is not set: these tests need OpenVDB's files, run them with `make io-test`",
    )
}

/// oxvdb's dump of every OpenVDB-written file equals OpenVDB's (`io_check dump`).
#[test]
#[ignore = "needs OpenVDB's files: run by `make io-test`"]
fn openvdb_files_read_as_openvdb_reads_them() {
    let dir = io_dir();
    let mut n = 0;
    for entry in std::fs::read_dir(dir.join("files")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "vdb") {
            continue;
        }
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let want = std::fs::read_to_string(dir.join("out").join(format!("{name}.ref")))
            .unwrap_or_else(|e| panic!("OpenVDB's dump of {name}: {e}"));
        let mut r = VdbReader::open(&path).unwrap();
        let got = oxvdb::io::dump(&mut r).unwrap();
        assert!(
            got == want,
            "{name}: oxvdb and OpenVDB read different grids"
        );
        n += 1;
    }
    assert!(n >= 15, "only {n} OpenVDB files");
}

/// The trees io_gen builds with OpenVDB equal the same trees built with oxvdb.
#[test]
#[ignore = "needs OpenVDB's files: run by `make io-test`"]
fn openvdb_trees_equal_oxvdb_trees() {
    let dir = io_dir();
    let want: Vec<AnyGrid> = vec![
        test_grid::<f32>("float").into(),
        test_grid::<f64>("double").into(),
        test_grid::<i32>("int32").into(),
        test_grid::<i64>("int64").into(),
        test_grid::<bool>("bool").into(),
        test_grid::<Vec3>("vec3s").into(),
        test_mask("mask").into(),
    ];
    for file in ["types_none", "types_zip_nomask", "types_blosc", "stream"] {
        let got = oxvdb::io::read_grids(dir.join("files").join(format!("{file}.vdb"))).unwrap();
        assert_eq!(got.len(), want.len());
        for (a, b) in want.iter().zip(&got) {
            assert_eq!(a.name(), b.name());
            assert_same_bits(a, b);
        }
    }
}

/// Writes the files that run.sh has OpenVDB read back: every type, compression and
/// mask option, half floats, instances, repeated names, file metadata.
#[test]
#[ignore = "needs OpenVDB's files: run by `make io-test`"]
fn write_files_for_openvdb() {
    let dir = io_dir();
    let out = dir.join("rust");
    std::fs::create_dir_all(&out).unwrap();
    let mut grids = all_types();
    grids.push(test_mask("mask2").into());
    let mut file_meta = MetaMap::new();
    file_meta.insert("creator", "oxvdb io_openvdb");
    file_meta.insert("frame", 7i64);
    file_meta.insert("origin", glam::DVec3::new(1.0, 2.0, 3.0));
    for codec in [Compression::None, Compression::Zip, Compression::Blosc] {
        for (active_mask, half, stats) in [
            (true, false, true),
            (false, false, false),
            (true, true, false),
        ] {
            let options = WriteOptions {
                compression: codec,
                active_mask,
                half,
                grid_stats: stats,
            };
            let bytes = write_to_vec(&grids, &file_meta, options);
            let name = format!(
                "types_{codec}_mask{}_half{}.vdb",
                active_mask as u8, half as u8
            );
            std::fs::write(out.join(name), bytes).unwrap();
        }
    }
    // Instances, repeated and empty names.
    let a = test_grid::<f32>("density");
    let mut b = a.clone();
    b.name = "density_instance".into();
    b.transform = test_transform(4);
    b.metadata.insert("note", "instance");
    let d1 = test_grid::<i32>("dup");
    let mut d2 = test_grid::<i32>("dup");
    d2.metadata.insert("which", 2i32);
    let e = test_grid::<bool>("");
    let mut w = FileWriter::new(WriteOptions::default());
    w.set_metadata(file_meta.clone());
    let pa = w.add(&a);
    w.add(&d1);
    let p2 = w.add(&d2);
    w.add(&e);
    w.add_instance(&b, pa).unwrap();
    let mut d3 = d2.clone();
    d3.metadata.insert("which", 3i32);
    w.add_instance(&d3, p2).unwrap();
    w.write_file(out.join("instance.vdb")).unwrap();
    // An empty file and an empty grid.
    let empty: Vec<AnyGrid> = vec![oxvdb::tree::Grid::<ValueMask>::new(ValueMask).into()];
    std::fs::write(
        out.join("empty_grid.vdb"),
        write_to_vec(&empty, &MetaMap::new(), WriteOptions::default()),
    )
    .unwrap();
    std::fs::write(
        out.join("no_grids.vdb"),
        write_to_vec(&[], &file_meta, WriteOptions::default()),
    )
    .unwrap();
}

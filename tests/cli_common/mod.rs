//! What the `oxvdb` command-line tests share: a scratch directory per test, running the
//! built binary, checking its exit status and stderr, and writing and reading the files
//! it works on.

#![allow(dead_code)]

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::Output;

use oxvdb::io::{FileWriter, GridRef, MetaMap, MetaValue, VdbReader, WriteOptions};
use oxvdb::tree::Grid;

/// A fresh scratch directory for test `test` of the file `family`.
pub fn scratch(family: &str, test: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("oxvdb-cli-{family}-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs the binary with `args`.
pub fn oxvdb<S: AsRef<OsStr>>(args: &[S]) -> Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_oxvdb"))
        .args(args)
        .output()
        .unwrap()
}

/// The run's stdout, asserting that it succeeded (showing its stderr if not).
pub fn ok(out: Output) -> String {
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Asserts that the run failed with every one of `needles` in its stderr.
pub fn fails(out: Output, needles: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "succeeded; stderr: {err}");
    for n in needles {
        assert!(err.contains(n), "stderr lacks {n:?}: {err}");
    }
}

/// As `fails`, and the stderr is a single line.
pub fn fails_one_line(out: Output, needles: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    fails(out, needles);
}

/// Writes `grids` to `path` with file metadata `file_meta` (no statistics).
pub fn write_grids(path: &Path, grids: &[GridRef<'_>], file_meta: MetaMap) {
    let mut w = FileWriter::new(WriteOptions {
        grid_stats: false,
        ..WriteOptions::default()
    });
    w.set_metadata(file_meta);
    for &g in grids {
        w.add(g);
    }
    w.write_file(path).unwrap();
}

/// The first grid of `path` as a float grid, and the file's metadata.
pub fn read_f32(path: &Path) -> (Grid<f32>, MetaMap) {
    let mut r = VdbReader::open(path).unwrap();
    (r.read_grid_as::<f32>(0).unwrap(), r.metadata().clone())
}

/// The file metadata the tests write and expect back.
pub fn file_meta() -> MetaMap {
    let mut m = MetaMap::new();
    m.insert("creator", MetaValue::String("cli test".into()));
    m
}

/// `p` as a command-line argument.
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

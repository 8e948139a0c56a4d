//! Replays the reader fuzz target's committed seeds (`fuzz/corpus/reader`) on stable
//! `cargo test`; the campaign itself is `make fuzz` (see the README's Fuzzing section).
//! Every seed is a whole file, written by OpenVDB or oxvdb, and must read. A crash input
//! the fuzzer finds is kept, minimised, beside them once fixed, with a test here that it
//! gives an error (the campaigns so far found none).

use std::path::{Path, PathBuf};

use oxvdb::io::validate;

/// The seed files, sorted so that a failure names the same input on every run.
fn seeds() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/reader");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.unwrap().path())
        .collect();
    files.sort();
    files
}

#[test]
fn seeds_read() {
    let seeds = seeds();
    assert!(
        seeds.len() >= 5,
        "the seed corpus has {} files",
        seeds.len()
    );
    for path in seeds {
        let bytes = std::fs::read(&path).unwrap();
        if let Err(e) = validate(&bytes) {
            panic!("{}: {e}", path.display());
        }
    }
}

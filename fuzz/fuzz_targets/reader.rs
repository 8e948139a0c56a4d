//! Fuzzes the `.vdb` reader: any input must give grids or an error, never a panic,
//! a hang or a huge allocation. Seeds: `fuzz/corpus/reader` (OpenVDB- and oxvdb-written
//! files), replayed by `cargo test --test io_corrupt`. Run from the repository root with
//! a scratch corpus first, so that new inputs stay out of the committed seeds:
//! `mkdir -p /tmp/vdb-corpus && cargo +nightly fuzz run reader /tmp/vdb-corpus fuzz/corpus/reader -- -max_total_time=60`.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = oxvdb::io::validate(data);
});

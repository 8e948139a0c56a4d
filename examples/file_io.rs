//! Writes or reads the radius-100 narrow-band sphere as a `.vdb` file, `n` times: a
//! plain binary to profile src/io with (callgrind cannot run the `-march=native` build
//! of bench-compare, whose file rows time the same calls against OpenVDB).
//!
//! `cargo run --release --example file_io -- write|read none|zip|blosc N DIR` writes
//! (or reads) `DIR/sphere_<codec>.vdb` and prints the time per active voxel.

use std::time::Instant;

use oxvdb::io::{Compression, FileWriter, VdbReader, WriteOptions};
use oxvdb::prelude::*;
use oxvdb::tools::narrow_band_sphere;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [mode, codec, n, dir] = &args[..] else {
        exit("usage: file_io write|read none|zip|blosc N DIR");
    };
    let n: u32 = n.parse().unwrap_or_else(|e| exit(&format!("bad N: {e}")));
    // As bench-compare's file rows: none without, zip and blosc with active-mask
    // compression.
    let (compression, active_mask) = match codec.as_str() {
        "none" => (Compression::None, false),
        "zip" => (Compression::Zip, true),
        "blosc" => (Compression::Blosc, true),
        _ => exit("the codec is none, zip or blosc"),
    };
    let path = std::path::Path::new(dir).join(format!("sphere_{codec}.vdb"));
    let start = Instant::now();
    let active = match mode.as_str() {
        "write" => {
            let tree = narrow_band_sphere(100.0, 3.0);
            let mut grid: Grid<f32> = Grid::new(tree.background());
            grid.tree = tree;
            grid.name = "sphere".into();
            let options = WriteOptions {
                compression,
                active_mask,
                ..WriteOptions::default()
            };
            let start = Instant::now();
            for _ in 0..n {
                let mut writer = FileWriter::new(options);
                writer.add(&grid);
                let file = std::fs::File::create(&path)
                    .unwrap_or_else(|e| exit(&format!("{}: {e}", path.display())));
                writer
                    .write(&mut std::io::BufWriter::new(file))
                    .unwrap_or_else(|e| exit(&format!("{}: {e}", path.display())));
            }
            report(mode, codec, start, n, grid.tree.active_voxel_count());
            return;
        }
        "read" => (0..n).fold(0, |_, _| {
            VdbReader::open(&path)
                .and_then(|mut r| r.read_grid_as::<f32>(0))
                .unwrap_or_else(|e| exit(&format!("{}: {e}", path.display())))
                .tree
                .active_voxel_count()
        }),
        _ => exit("the mode is write or read"),
    };
    report(mode, codec, start, n, active);
}

fn report(mode: &str, codec: &str, start: Instant, n: u32, active: u64) {
    let ns = start.elapsed().as_nanos() as f64 / f64::from(n.max(1)) / active.max(1) as f64;
    println!("{mode} {codec}: {ns:.2} ns per active voxel ({active} active voxels)");
}

fn exit(message: &str) -> ! {
    eprintln!("file_io: {message}");
    std::process::exit(2)
}

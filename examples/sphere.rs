//! Builds a narrow-band sphere SDF and prints its statistics: the default workload.
//!
//! `cargo run --release --example sphere -- [radius] [half_width]` (defaults 100 and 3).

use std::time::Instant;

use oxvdb::tools::narrow_band_sphere;

fn main() {
    let mut args = std::env::args().skip(1).map(|a| a.parse::<f32>());
    let radius = args
        .next()
        .transpose()
        .unwrap_or_else(|e| exit(&format!("bad radius: {e}")))
        .unwrap_or(100.0);
    let half_width = args
        .next()
        .transpose()
        .unwrap_or_else(|e| exit(&format!("bad half width: {e}")))
        .unwrap_or(3.0);
    if !(radius > 0.0 && half_width > 0.0 && radius < 1e6) {
        exit("radius and half width must be positive (radius below 1e6)");
    }

    let start = Instant::now();
    let tree = narrow_band_sphere(radius, half_width);
    let built = start.elapsed();

    let start = Instant::now();
    let sum: f64 = tree.iter_value_on().map(|v| v.value as f64).sum();
    let iterated = start.elapsed();

    let active = tree.active_voxel_count();
    let counts = tree.node_counts();
    let bbox = tree.active_bbox().expect("a sphere has active voxels");
    println!("narrow-band sphere: radius {radius} voxels, half width {half_width}");
    println!("  active voxels   {active}");
    println!("  leaf nodes      {}", counts[0]);
    println!("  lower internal  {}", counts[1]);
    println!("  upper internal  {}", counts[2]);
    println!("  root entries    {}", tree.root().table_len());
    println!("  active bbox     {:?} .. {:?}", bbox.min, bbox.max);
    println!("  background      {}", tree.background());
    println!(
        "  memory          {} bytes ({:.1} bytes per active voxel)",
        tree.mem_usage(),
        tree.mem_usage() as f64 / active as f64
    );
    println!("  mean value      {:.6}", sum / active as f64);
    println!(
        "  build           {:.1} ms ({:.1} ns per active voxel)",
        ms(built),
        ns_per(built, active)
    );
    println!(
        "  value-on sweep  {:.1} ms ({:.2} ns per active voxel)",
        ms(iterated),
        ns_per(iterated, active)
    );
}

fn ms(d: std::time::Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn ns_per(d: std::time::Duration, n: u64) -> f64 {
    d.as_secs_f64() * 1e9 / n as f64
}

fn exit(msg: &str) -> ! {
    eprintln!("sphere: {msg}");
    std::process::exit(2)
}

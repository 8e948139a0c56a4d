//! Criterion benches of the level-set tools at radius 300 (half width 3, voxel size 1):
//! sphere creation, signed flood fill of the band, level-set pruning, statistics and the
//! level-set check, each at 1 and 2 threads. Measured, never asserted; bench-compare
//! puts them next to OpenVDB.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use oxvdb::tools::{
    check_level_set, level_set_platonic, level_set_sphere, prune_level_set, signed_flood_fill,
    statistics,
};
use oxvdb::tree::{Leaf, Node, Tree543};
use std::hint::black_box;

/// The band of `tree` alone: every inactive voxel +background (what flood fill starts
/// from).
fn band_only(tree: &Tree543<f32>) -> Tree543<f32> {
    let mut band = Tree543::new(tree.background());
    let bg = tree.background();
    for leaf in tree.leaves() {
        let dst = band.touch_leaf(leaf.origin());
        for i in 0..512 {
            if leaf.is_on_at(i) {
                dst.set_value_at(i, leaf.value_at(i));
                dst.set_active_at(i, true);
            } else {
                dst.set_value_at(i, bg);
            }
        }
    }
    band
}

fn level_set(c: &mut Criterion) {
    let sphere = level_set_sphere::<f32>(300.0, [0.0; 3], 1.0, 3.0).unwrap();
    let band = band_only(&sphere.tree);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let mut g = c.benchmark_group(format!("level_set/{threads}t"));
        g.sample_size(20);
        g.bench_function("sphere_r300/create", |b| {
            b.iter(|| {
                pool.install(|| black_box(level_set_sphere::<f32>(300.0, [0.0; 3], 1.0, 3.0)))
            })
        });
        g.bench_function("sphere_r300/flood_fill", |b| {
            b.iter_batched(
                || band.clone(),
                |mut t| pool.install(|| signed_flood_fill(&mut t)),
                BatchSize::LargeInput,
            )
        });
        g.bench_function("sphere_r300/prune_level_set", |b| {
            b.iter_batched(
                || sphere.tree.clone(),
                |mut t| pool.install(|| prune_level_set(&mut t)),
                BatchSize::LargeInput,
            )
        });
        g.bench_function("sphere_r300/statistics", |b| {
            b.iter(|| pool.install(|| black_box(statistics(&sphere.tree))))
        });
        g.bench_function("sphere_r300/check_level_set", |b| {
            b.iter(|| pool.install(|| black_box(check_level_set(&sphere, 9))))
        });
        g.bench_function("icosahedron_s200/create", |b| {
            b.iter(|| {
                pool.install(|| black_box(level_set_platonic::<f32>(20, 200.0, [0.0; 3], 1.0, 3.0)))
            })
        });
        g.finish();
    }
}

criterion_group!(benches, level_set);
criterion_main!(benches);

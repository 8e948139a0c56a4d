//! Criterion benches of morphology on the radius-300 narrow-band sphere (half width 3):
//! dilation by 1 and 3 steps of 26 neighbours (the bench-compare row against OpenVDB),
//! with tiles preserved (OpenVDB's default) and ignored, and erosion by 1 and 3 steps.
//! Each sample dilates a fresh clone; the clone is not timed.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use oxvdb::tools::{
    NearestNeighbors, TilePolicy, dilate_active_values, erode_active_values, narrow_band_sphere,
};
use std::hint::black_box;

fn morphology(c: &mut Criterion) {
    let sphere = narrow_band_sphere(300.0, 3.0);
    let mut group = c.benchmark_group("morphology_sphere300");
    group.sample_size(10);
    for (policy, tag) in [
        (TilePolicy::PreserveTiles, "preserve"),
        (TilePolicy::IgnoreTiles, "ignore"),
    ] {
        for n in [1u32, 3] {
            group.bench_function(format!("dilate{n}_nn26_{tag}"), |b| {
                b.iter_batched(
                    || sphere.clone(),
                    |mut t| {
                        dilate_active_values(&mut t, n, NearestNeighbors::FaceEdgeVertex, policy);
                        black_box(t)
                    },
                    BatchSize::LargeInput,
                )
            });
        }
    }
    for (nn, tag) in [
        (NearestNeighbors::Face, "nn6"),
        (NearestNeighbors::FaceEdgeVertex, "nn26"),
    ] {
        for n in [1u32, 3] {
            group.bench_function(format!("erode{n}_{tag}_preserve"), |b| {
                b.iter_batched(
                    || sphere.clone(),
                    |mut t| {
                        erode_active_values(&mut t, n, nn, TilePolicy::PreserveTiles);
                        black_box(t)
                    },
                    BatchSize::LargeInput,
                )
            });
        }
    }
    group.finish();
}

criterion_group!(benches, morphology);
criterion_main!(benches);

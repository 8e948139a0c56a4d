//! Criterion benches of the grid operators and samplers on a radius-300 narrow-band
//! sphere (half width 3, voxel size 1): gradient, WENO5 gradient, Laplacian and mean
//! curvature (the bench-compare rows against OpenVDB's tools::gradient and
//! meanCurvature), divergence and curl of the gradient, and batched sampling. Each group
//! reports throughput in active voxels (or points), at 1 and 2 threads.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec3;
use oxvdb::tools::narrow_band_sphere;
use oxvdb::tools::operators::{
    curl, divergence, gradient, gradient_weno5, laplacian, mean_curvature,
};
use oxvdb::tools::sampler::{SamplerKind, Space, sample_batch};
use oxvdb::tree::Grid;
use std::hint::black_box;

fn sphere() -> Grid<f32> {
    let mut g = Grid::<f32>::new(3.0);
    g.tree = narrow_band_sphere(300.0, 3.0);
    g
}

fn pool(n: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .expect("a thread pool")
}

fn operators(c: &mut Criterion) {
    let g = sphere();
    let grad = gradient(&g);
    let mut group = c.benchmark_group("operators_r300");
    group.sample_size(10);
    group.throughput(Throughput::Elements(g.tree.active_voxel_count()));
    for threads in [1, 2] {
        let p = pool(threads);
        group.bench_function(format!("gradient/{threads}t"), |b| {
            b.iter(|| p.install(|| black_box(gradient(&g))))
        });
        group.bench_function(format!("mean_curvature/{threads}t"), |b| {
            b.iter(|| p.install(|| black_box(mean_curvature(&g))))
        });
        group.bench_function(format!("laplacian/{threads}t"), |b| {
            b.iter(|| p.install(|| black_box(laplacian(&g))))
        });
        group.bench_function(format!("gradient_weno5/{threads}t"), |b| {
            b.iter(|| p.install(|| black_box(gradient_weno5(&g, 0.0))))
        });
        group.bench_function(format!("divergence/{threads}t"), |b| {
            b.iter(|| p.install(|| black_box(divergence(&grad))))
        });
        group.bench_function(format!("curl/{threads}t"), |b| {
            b.iter(|| p.install(|| black_box(curl(&grad))))
        });
    }
    group.finish();
}

fn samplers(c: &mut Criterion) {
    let g = sphere();
    // Points on and around the surface, in a deterministic spiral.
    let n = 1 << 20;
    let points: Vec<DVec3> = (0..n)
        .map(|i| {
            let t = i as f64 / n as f64;
            let (theta, phi) = (t * 3000.0, (1.0 - 2.0 * t).acos());
            let r = 300.0 + 2.0 * (t * 7919.0).sin();
            DVec3::new(
                r * phi.sin() * theta.cos(),
                r * phi.sin() * theta.sin(),
                r * phi.cos(),
            )
        })
        .collect();
    let mut out = vec![0.0f32; n];
    let mut group = c.benchmark_group("sample_batch_r300");
    group.sample_size(10);
    group.throughput(Throughput::Elements(n as u64));
    for (name, kind) in [
        ("point", SamplerKind::Point),
        ("box", SamplerKind::Box),
        ("quadratic", SamplerKind::Quadratic),
    ] {
        for threads in [1, 2] {
            let p = pool(threads);
            group.bench_function(format!("{name}/{threads}t"), |b| {
                b.iter(|| p.install(|| sample_batch(&g, kind, Space::World, &points, &mut out)))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, operators, samplers);
criterion_main!(benches);

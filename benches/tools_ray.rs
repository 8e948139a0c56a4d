//! Criterion benches of ray intersection on the radius-300 level-set sphere (voxel size
//! 1): 512x512 primary rays of a pinhole camera through the level-set intersector, and
//! the same rays through the volume span marcher. Measured, never asserted;
//! bench-compare puts them next to OpenVDB.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec3;
use oxvdb::math::{Ray, TimeSpan};
use oxvdb::tools::level_set_sphere;
use oxvdb::tools::ray::{LevelSetRayIntersector, VolumeRayIntersector};
use std::hint::black_box;

const RES: usize = 512;

/// Primary rays of a camera at z = 1000 looking down -z at the sphere, 60 degree field.
fn camera_rays() -> Vec<Ray> {
    let eye = DVec3::new(0.0, 0.0, 1000.0);
    let half = (30f64).to_radians().tan();
    (0..RES * RES)
        .map(|i| {
            let (x, y) = ((i % RES) as f64, (i / RES) as f64);
            let u = (2.0 * (x + 0.5) / RES as f64 - 1.0) * half;
            let v = (1.0 - 2.0 * (y + 0.5) / RES as f64) * half;
            Ray::new(eye, DVec3::new(u, v, -1.0).normalize())
        })
        .collect()
}

fn rays(c: &mut Criterion) {
    let sphere = level_set_sphere::<f32>(300.0, [0.0; 3], 1.0, 3.0).unwrap();
    let rays = camera_rays();
    let mut group = c.benchmark_group("ray");
    group.throughput(Throughput::Elements(rays.len() as u64));
    group.sample_size(10);
    let ls = LevelSetRayIntersector::new(&sphere, 0.0).unwrap();
    group.bench_function("level_set_512x512", |b| {
        b.iter(|| {
            let mut q = ls.query();
            let hits = rays
                .iter()
                .filter(|r| q.intersect_world(r).is_some())
                .count();
            black_box(hits)
        })
    });
    let vol = VolumeRayIntersector::new(&sphere, 0).unwrap();
    group.bench_function("volume_spans_512x512", |b| {
        let mut spans: Vec<TimeSpan> = Vec::new();
        b.iter(|| {
            let mut q = vol.query();
            let mut n = 0;
            for r in &rays {
                if q.set_world_ray(r) {
                    q.hits(&mut spans);
                    n += spans.len();
                }
            }
            black_box(n)
        })
    });
    group.finish();
}

criterion_group!(benches, rays);
criterion_main!(benches);

//! Criterion benches of the mesh tools: the generalized winding number
//! (`tools::WindingNumber`) built over a torus of about 100 k triangles and queried at
//! 10^5 points (half in its bounding box, half within a voxel-sized distance of the
//! surface, as a mesh-to-volume sign step asks), at 1 and 2 threads and at two accuracies;
//! and the hierarchy against the exact O(n) sum on a smaller torus. Measured, never
//! asserted.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::{DVec3, Vec3};
use oxvdb::tools::{PolygonMesh, WindingNumber};
use std::hint::black_box;

/// A torus about the z axis of `rings` x `sides` outward quads (2 triangles each).
fn torus(major: f32, minor: f32, rings: u32, sides: u32) -> PolygonMesh {
    let mut mesh = PolygonMesh::default();
    for i in 0..rings {
        let u = std::f32::consts::TAU * i as f32 / rings as f32;
        for j in 0..sides {
            let v = std::f32::consts::TAU * j as f32 / sides as f32;
            let r = major + minor * v.cos();
            mesh.points
                .push(Vec3::new(r * u.cos(), r * u.sin(), minor * v.sin()));
        }
    }
    let at = |i: u32, j: u32| (i % rings) * sides + j % sides;
    for i in 0..rings {
        for j in 0..sides {
            mesh.quads
                .push([at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    mesh
}

/// `n` points: even ones uniform in the torus's bounding box, odd ones within
/// `band` of its surface (xorshift64*, fixed seed).
fn points(major: f64, minor: f64, band: f64, n: usize) -> Vec<DVec3> {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    };
    let reach = major + minor;
    (0..n)
        .map(|k| {
            if k % 2 == 0 {
                DVec3::new(next() * 2.0 - 1.0, next() * 2.0 - 1.0, next() * 2.0 - 1.0)
                    * DVec3::new(reach, reach, minor)
                    * 1.1
            } else {
                let (u, v) = (
                    next() * std::f64::consts::TAU,
                    next() * std::f64::consts::TAU,
                );
                let s = minor + (next() * 2.0 - 1.0) * band;
                let r = major + s * v.cos();
                DVec3::new(r * u.cos(), r * u.sin(), s * v.sin())
            }
        })
        .collect()
}

fn winding_number(c: &mut Criterion) {
    // 224 x 224 quads: 100 352 triangles, each about 1.7 x 0.6 units.
    let big = torus(60.0, 20.0, 224, 224);
    let queries = points(60.0, 20.0, 1.0, 100_000);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let mut g = c.benchmark_group(format!("winding_number/{threads}t"));
        g.sample_size(10);
        g.bench_function("torus_100k/build", |b| {
            b.iter(|| pool.install(|| black_box(WindingNumber::new(&big).unwrap())))
        });
        g.throughput(Throughput::Elements(queries.len() as u64));
        for beta in [2.0, 3.0] {
            let wn = WindingNumber::with_accuracy(&big, beta).unwrap();
            g.bench_function(format!("torus_100k/query_1e5_beta{beta}"), |b| {
                b.iter(|| pool.install(|| black_box(wn.winding_numbers(&queries))))
            });
        }
        g.finish();
    }

    // 64 x 32 quads: 4096 triangles; 1000 points.
    let small = torus(60.0, 20.0, 64, 32);
    let few = points(60.0, 20.0, 1.0, 1000);
    let wn = WindingNumber::new(&small).unwrap();
    let mut g = c.benchmark_group("winding_number/torus_4k_1000_points");
    g.sample_size(10);
    g.throughput(Throughput::Elements(few.len() as u64));
    g.bench_function("hierarchical", |b| {
        b.iter(|| few.iter().map(|&p| wn.winding_number(p)).sum::<f64>())
    });
    g.bench_function("exact", |b| {
        b.iter(|| few.iter().map(|&p| wn.exact(p)).sum::<f64>())
    });
    g.finish();
}

criterion_group!(benches, winding_number);
criterion_main!(benches);

//! Criterion benches of CSG, composites and topology booleans on narrow-band spheres
//! (radius 300 and 280, half width 3: overlapping bands, most nodes shared), at 1 and 2
//! threads. Inputs are cloned outside the timed part; each iteration consumes its copy.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use oxvdb::tools::{
    CompositeOp, CsgOp, composite, csg, csg_copy, narrow_band_sphere, topology_union,
};
use std::hint::black_box;

fn pool(n: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .expect("thread pool")
}

fn combine(c: &mut Criterion) {
    let a = narrow_band_sphere(300.0, 3.0);
    let b = narrow_band_sphere(280.0, 3.0);
    for threads in [1, 2] {
        let pool = pool(threads);
        let mut g = c.benchmark_group(format!("combine/{threads}t"));
        g.sample_size(10);
        for (name, op) in [
            ("csg_union", CsgOp::Union),
            ("csg_intersection", CsgOp::Intersection),
            ("csg_difference", CsgOp::Difference),
        ] {
            g.bench_function(name, |bench| {
                bench.iter_batched(
                    || (a.clone(), b.clone()),
                    |(mut x, y)| pool.install(|| csg(&mut x, y, op).map(|()| x)),
                    BatchSize::LargeInput,
                )
            });
        }
        g.bench_function("csg_union_copy", |bench| {
            bench.iter(|| pool.install(|| black_box(csg_copy(&a, &b, CsgOp::Union))))
        });
        g.bench_function("comp_max", |bench| {
            bench.iter_batched(
                || (a.clone(), b.clone()),
                |(mut x, y)| {
                    pool.install(|| composite(&mut x, y, CompositeOp::Max));
                    x
                },
                BatchSize::LargeInput,
            )
        });
        g.bench_function("topology_union", |bench| {
            bench.iter_batched(
                || a.clone(),
                |mut x| {
                    pool.install(|| topology_union(&mut x, &b));
                    x
                },
                BatchSize::LargeInput,
            )
        });
        g.finish();
    }
}

criterion_group!(benches, combine);
criterion_main!(benches);

//! Criterion benches of the engine on narrow-band sphere SDFs (radius 100 and 300, half
//! width 3): random, coherent and sequential access, insertion, and a 7-point stencil.
//! Every group reports throughput in elements, so ns per operation = 1e3 / (Melem/s).

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use oxvdb::math::stencil::{SevenPoint, Stencil, Weno19};
use oxvdb::prelude::*;
use oxvdb::tools::narrow_band_sphere;
use std::hint::black_box;

/// A small deterministic generator (xorshift64*), so every run sees the same inputs.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: u32) -> i32 {
        (((self.next() >> 32) * n as u64) >> 32) as i32
    }
    fn coord_in(&mut self, b: &CoordBBox) -> Coord {
        let [dx, dy, dz] = b.dim();
        b.min.offset(
            self.below(dx as u32),
            self.below(dy as u32),
            self.below(dz as u32),
        )
    }
}

const LOOKUPS: usize = 1 << 20;

fn access(c: &mut Criterion) {
    for radius in [100.0f32, 300.0] {
        let tree = narrow_band_sphere(radius, 3.0);
        let bbox = tree.active_bbox().expect("sphere is not empty");
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        let uniform: Vec<Coord> = (0..LOOKUPS).map(|_| rng.coord_in(&bbox)).collect();
        let on: Vec<Coord> = tree.iter_value_on().map(|v| v.coord).collect();
        let random_on: Vec<Coord> = (0..LOOKUPS)
            .map(|_| on[rng.below(on.len() as u32) as usize])
            .collect();
        let mut walk = Vec::with_capacity(LOOKUPS);
        let mut p = on[0];
        for _ in 0..LOOKUPS {
            let step = if rng.next() & 1 == 0 { 1 } else { -1 };
            p = match rng.below(3) {
                0 => p.offset(step, 0, 0),
                1 => p.offset(0, step, 0),
                _ => p.offset(0, 0, step),
            };
            walk.push(p);
        }

        let mut g = c.benchmark_group(format!("access/r{radius}"));
        g.sample_size(10);
        let lookup_sum = |coords: &[Coord]| {
            let mut acc = tree.read_accessor();
            coords.iter().map(|&c| acc.get_value(c)).sum::<f32>()
        };
        g.throughput(Throughput::Elements(LOOKUPS as u64));
        g.bench_function("uniform/accessor", |b| {
            b.iter(|| black_box(lookup_sum(&uniform)))
        });
        g.bench_function("uniform/tree", |b| {
            b.iter(|| black_box(uniform.iter().map(|&c| tree.get_value(c)).sum::<f32>()))
        });
        g.bench_function("random_active/accessor", |b| {
            b.iter(|| black_box(lookup_sum(&random_on)))
        });
        g.bench_function("random_walk/accessor", |b| {
            b.iter(|| black_box(lookup_sum(&walk)))
        });
        g.throughput(Throughput::Elements(on.len() as u64));
        g.bench_function("storage_order/accessor", |b| {
            b.iter(|| black_box(lookup_sum(&on)))
        });
        g.bench_function("iter_value_on", |b| {
            b.iter(|| black_box(tree.iter_value_on().map(|v| v.value).sum::<f32>()))
        });
        g.bench_function("leaf_iteration", |b| {
            b.iter(|| {
                let mut sum = 0.0f32;
                for leaf in tree.leaves() {
                    let values = leaf.values_slice().expect("float leaves store values");
                    for (word, bits) in leaf.value_mask_words().iter().enumerate() {
                        let mut bits = *bits;
                        while bits != 0 {
                            sum += values[word * 64 + bits.trailing_zeros() as usize];
                            bits &= bits - 1;
                        }
                    }
                }
                black_box(sum)
            })
        });
        g.bench_function("laplacian7/stencil", |b| {
            b.iter(|| {
                let mut st = Stencil::<_, SevenPoint>::new(&tree, 1.0);
                let mut sum = 0.0f32;
                for v in tree.iter_value_on() {
                    st.move_to(v.coord);
                    sum += st.laplacian();
                }
                black_box(sum)
            })
        });
        g.bench_function("weno5_norm_sq_grad/stencil", |b| {
            b.iter(|| {
                let mut st = Stencil::<_, Weno19>::new(&tree, 1.0);
                let mut sum = 0.0f32;
                for v in tree.iter_value_on() {
                    st.move_to(v.coord);
                    sum += st.norm_sq_grad(0.0);
                }
                black_box(sum)
            })
        });
        g.finish();
        println!(
            "r{radius}: {} active voxels, {} leaves, {} bytes ({:.1} bytes/active voxel)",
            tree.active_voxel_count(),
            tree.leaf_count(),
            tree.mem_usage(),
            tree.mem_usage() as f64 / tree.active_voxel_count() as f64
        );
    }
}

fn insert(c: &mut Criterion) {
    let mut g = c.benchmark_group("insert");
    g.sample_size(10);
    for (n, side) in [(10_000_000usize, 256u32), (1_000_000, 1024)] {
        let mut rng = Rng(42);
        let coords: Vec<Coord> = (0..n)
            .map(|_| Coord::new(rng.below(side), rng.below(side), rng.below(side)))
            .collect();
        g.throughput(Throughput::Elements(n as u64));
        g.bench_function(format!("uniform_{side}/accessor"), |b| {
            b.iter_batched(
                || Tree543::<f32>::new(0.0),
                |mut tree| {
                    {
                        let mut acc = tree.write_accessor();
                        for (i, &c) in coords.iter().enumerate() {
                            acc.set_value(c, i as f32);
                        }
                    }
                    tree
                },
                BatchSize::PerIteration,
            )
        });
    }
    g.bench_function("sphere_r100/build", |b| {
        b.iter(|| black_box(narrow_band_sphere(100.0, 3.0)))
    });
    g.finish();
}

criterion_group!(benches, access, insert);
criterion_main!(benches);

//! Concurrent reads: many threads, each with its own read accessor, read one tree built by
//! a random operation sequence and agree with the model: in random order (cache misses),
//! sorted and along stencil walks (cache hits), through `probe_leaf`, and while other
//! threads iterate values and run rayon over the leaves.

mod common;

use common::*;
use glam::Vec3;
use oxvdb::math::Coord;
use oxvdb::tree::{Node, ValueMask, ValueWrite};
use rayon::prelude::*;

const THREADS: u64 = 8;

fn concurrent_reads<K: Kind, T: TestValue>(test: &str, ops: usize) {
    for seed in seeds(test, 2) {
        let _guard = SeedGuard::new(test, seed);
        let mut h = build::<K, T>(test, seed, ops);
        let probes = h.probes();
        h.ctx.what = String::from("single-threaded check before the threads");
        check_tree::<K, T>(&h.tree, &h.model, &probes, &h.ctx, false);
        let (tree, model, ctx) = (&h.tree, &h.model, &h.ctx);
        let active = model.active_count();
        let leaf_log2 = K::TILE_LOG2[1];
        std::thread::scope(|s| {
            for t in 0..THREADS {
                let probes = &probes;
                s.spawn(move || {
                    let mut rng = Rng::new(seed ^ (t + 1).wrapping_mul(0x9E37_79B9));
                    let mut acc = tree.read_accessor();
                    let mut order = probes.clone();
                    for pass in 0..4 {
                        match pass % 2 {
                            0 => rng.shuffle(&mut order),
                            _ => order.sort_unstable(),
                        }
                        for &c in &order {
                            let want = model.get(c);
                            let got = acc.probe_value(c);
                            assert!(
                                got == want,
                                "{ctx}: thread {t} pass {pass}: {c:?} read {got:?}, model {want:?}"
                            );
                        }
                    }
                    // Stencil walks: each probe and its six neighbours.
                    for &c in order.iter().take(200) {
                        for (dx, dy, dz) in [
                            (0, 0, 0),
                            (1, 0, 0),
                            (-1, 0, 0),
                            (0, 1, 0),
                            (0, -1, 0),
                            (0, 0, 1),
                            (0, 0, -1),
                        ] {
                            let p = near(c, dx, dy, dz);
                            let want = model.get(p);
                            assert!(
                                acc.probe_value(p) == want,
                                "{ctx}: thread {t}: stencil at {p:?}"
                            );
                            assert!(acc.get_value(p) == want.0, "{ctx}: thread {t}");
                            assert_eq!(acc.is_value_on(p), want.1, "{ctx}: thread {t}");
                        }
                    }
                    for &c in order.iter().take(300) {
                        let leaf = acc.probe_leaf(c);
                        assert_eq!(
                            leaf.map(|l| l.origin()),
                            tree.probe_leaf(c).map(|l| l.origin()),
                            "{ctx}: thread {t}: probe_leaf({c:?})"
                        );
                        if let Some(leaf) = leaf {
                            assert_eq!(leaf.origin(), c.aligned(leaf_log2), "{ctx}");
                        }
                    }
                    acc.clear();
                    for &c in order.iter().take(50) {
                        assert!(acc.probe_value(c) == model.get(c), "{ctx}: after clear");
                    }
                });
            }
            s.spawn(move || {
                let sum: u128 = tree
                    .iter_value_on()
                    .map(|it| it.voxel_count() as u128)
                    .sum();
                assert_eq!(sum, active, "{ctx}: value-on iteration during reads");
            });
            s.spawn(move || {
                let n: u64 = tree.par_leaves().map(|l| l.active_voxel_count()).sum();
                let m: u64 = tree.leaves().map(|l| l.active_voxel_count()).sum();
                assert_eq!(n, m, "{ctx}: par_leaves during reads");
            });
        });
    }
}

/// Accessors on many threads over one small tree, all reading the same few leaves: the
/// most contended case for shared node caches (each accessor's cache is its own).
fn same_leaves<K: Kind>(test: &str) {
    let ctx = Ctx::new(test, 0);
    let mut tree = TreeOf::<K, f32>::new(-1.0);
    let pts: Vec<Coord> = (0..64)
        .map(|i| Coord::new(i % 4 - 2, i / 4 % 4 - 2, i / 16 - 2))
        .collect();
    for (i, &c) in pts.iter().enumerate() {
        tree.set_value(c, i as f32);
    }
    let tree = &tree;
    let (pts, ctx) = (&pts, &ctx);
    std::thread::scope(|s| {
        for t in 0..THREADS {
            s.spawn(move || {
                let mut acc = tree.read_accessor();
                for round in 0..200 {
                    for (i, &c) in pts.iter().enumerate() {
                        let j = (i + round + t as usize) % pts.len();
                        let (c2, v2) = (pts[j], j as f32);
                        assert_eq!(acc.get_value(c), i as f32, "{ctx}: {c:?}");
                        assert_eq!(acc.probe_value(c2), (v2, true), "{ctx}: {c2:?}");
                        assert_eq!(acc.get_value(near(c, 40, 0, 0)), -1.0, "{ctx}");
                    }
                }
            });
        }
    });
}

macro_rules! concurrent {
    ($($name:ident: $kind:ty, $value:ty, $ops:expr;)*) => {$(
        #[test]
        #[cfg_attr(miri, ignore)]
        fn $name() {
            concurrent_reads::<$kind, $value>(stringify!($name), $ops);
        }
    )*};
}

concurrent! {
    tree543_f32: K543, f32, 400;
    tree543_bool: K543, bool, 400;
    tree543_vec3: K543, Vec3, 300;
    tree543_mask: K543, ValueMask, 300;
    tree6543_f32: K6543, f32, 200;
    tree6543_i64: K6543, i64, 150;
    tree222_f64: KTiny, f64, 600;
    tree222_i32: KTiny, i32, 600;
}

#[test]
#[cfg_attr(miri, ignore)]
fn same_leaves_tree543() {
    same_leaves::<K543>("same_leaves_tree543");
}

#[test]
#[cfg_attr(miri, ignore)]
fn same_leaves_tree6543() {
    same_leaves::<K6543>("same_leaves_tree6543");
}

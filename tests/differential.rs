//! Randomized differential tests: long seeded sequences of voxel writes (through the tree
//! and through write accessors), fills, tiles, prunes, clears and background changes run on
//! a tree and on a reference model (tests/common), for every value type and three tree
//! shapes ([5,4,3], [6,5,4,3] and a tiny [2,2,2]), with coordinates around 0, within 10 of
//! the i32 limits and anywhere in between. After every batch the probes (every point
//! written, region corners and their outside neighbours, samples), the active voxel count,
//! the active bbox, value-on iteration and the structure are compared; every few batches
//! value-off / value-all iteration and clone equality too.
//!
//! Rerun one seed: `OXVDB_SEED=<n> cargo test --test differential <test name>`.

mod common;

use common::*;
use glam::Vec3;
use oxvdb::tree::ValueMask;

fn differential<K: Kind, T: TestValue>(test: &str, seeds_n: usize, batches: usize, ops: usize) {
    for seed in seeds(test, seeds_n) {
        let _guard = SeedGuard::new(test, seed);
        let mut h = Harness::<K, T>::new(test, seed);
        h.run(batches, ops, 3);
        assert!(
            h.via_accessor > 0,
            "{}: no write went through an accessor",
            h.ctx
        );
    }
}

/// `name: shape, value type, seeds, batches per seed, operations per batch`. Sizes keep a
/// debug-build run short: the tiny shape is cheap, so it runs longest; [6,5,4,3] root
/// children have 2^18 slots, which every full check and background change visits.
macro_rules! differential {
    ($($name:ident: $kind:ty, $value:ty, $seeds:expr, $batches:expr, $ops:expr;)*) => {$(
        #[test]
        #[cfg_attr(miri, ignore)]
        fn $name() {
            differential::<$kind, $value>(stringify!($name), $seeds, $batches, $ops);
        }
    )*};
}

differential! {
    tree543_f32: K543, f32, 3, 6, 60;
    tree543_f64: K543, f64, 2, 6, 60;
    tree543_i32: K543, i32, 2, 6, 60;
    tree543_i64: K543, i64, 2, 6, 60;
    tree543_bool: K543, bool, 2, 6, 60;
    tree543_vec3: K543, Vec3, 2, 6, 60;
    tree543_mask: K543, ValueMask, 2, 6, 60;
    tree6543_f32: K6543, f32, 1, 5, 50;
    tree6543_f64: K6543, f64, 1, 5, 50;
    tree6543_i32: K6543, i32, 1, 5, 50;
    tree6543_i64: K6543, i64, 1, 5, 50;
    tree6543_bool: K6543, bool, 1, 5, 50;
    tree6543_vec3: K6543, Vec3, 1, 5, 50;
    tree6543_mask: K6543, ValueMask, 1, 5, 50;
    tree222_f32: KTiny, f32, 12, 10, 80;
    tree222_f64: KTiny, f64, 8, 10, 80;
    tree222_i32: KTiny, i32, 8, 10, 80;
    tree222_i64: KTiny, i64, 8, 10, 80;
    tree222_bool: KTiny, bool, 8, 10, 80;
    tree222_vec3: KTiny, Vec3, 8, 10, 80;
    tree222_mask: KTiny, ValueMask, 8, 10, 80;
}

//! Accessor-heavy tests small enough for Miri (`cargo +nightly miri test --test
//! accessor_miri`): the raw-pointer node caches of `ReadAccessor` and `WriteAccessor`
//! (src/tree/accessor.rs) under interleaved writes across leaf / internal / root-key
//! boundaries, tile splits under a hot cache, `touch_leaf`, reads through the write
//! accessor, `probe_leaf` between cached writes, several read accessors at once, read
//! accessors on several threads, and fresh accessors after structural changes.
//!
//! Node sizes are tiny (4^3 slots per level; one light case uses the real [5,4,3] tree)
//! so that Miri, ~1000x slower than native, finishes in a couple of minutes. The tests
//! also run natively with everything else. They pass under both aliasing models:
//! `cargo +nightly miri test --test accessor_miri` (Stacked Borrows, the default) and
//! `MIRIFLAGS=-Zmiri-tree-borrows cargo +nightly miri test --test accessor_miri`.

mod common;

use std::collections::HashMap;

use common::*;
use oxvdb::math::{Coord, CoordBBox};
use oxvdb::tree::{InternalNode, Leaf, Node, Tree, Tree543, ValueMask, ValueWrite};

/// Three levels of 4^3 slots under the root (root keys every 64 voxels).
type Tiny<T> = Tree<TinyUpper<T>>;
/// Four levels of 4^3 slots under the root: a longer cache chain (root keys every 256).
type Deep<T> = Tree<InternalNode<TinyUpper<T>, 2, 1>>;

/// Coordinates on both sides of every tiny node boundary (4, 16, 64, 256), negative ones,
/// and the i32 limits.
fn edge_values() -> Vec<i32> {
    let mut v = vec![0, 1, 3, 4, 5, 15, 16, 63, 64, 255, 256];
    let neg: Vec<i32> = v.iter().map(|x| -x - 1).collect();
    v.extend(neg);
    v.extend([
        i32::MIN,
        i32::MIN + 3,
        i32::MIN + 4,
        i32::MAX,
        i32::MAX - 3,
        i32::MAX - 4,
    ]);
    v
}

fn coords(n: usize, seed: u64) -> Vec<Coord> {
    let e = edge_values();
    let mut rng = Rng::new(seed);
    (0..n)
        .map(|_| Coord::new(rng.pick(&e), rng.pick(&e), rng.pick(&e)))
        .collect()
}

/// The shared body: writes through one write accessor, interleaved with reads through it,
/// checked against a map; then read accessors; then a fresh write accessor.
fn interleaved<C: Node<Value = f32>>(mut tree: Tree<C>, n: usize, seed: u64) {
    let ctx = Ctx::new("interleaved", seed);
    let bg = tree.background();
    let mut model: HashMap<Coord, (f32, bool)> = HashMap::new();
    let get = |m: &HashMap<Coord, (f32, bool)>, c: Coord| m.get(&c).copied().unwrap_or((bg, false));
    let cs = coords(n, seed);
    {
        let mut acc = tree.write_accessor();
        for (i, &c) in cs.iter().enumerate() {
            let v = i as f32;
            match i % 6 {
                0 | 1 => {
                    acc.set_value(c, v);
                    model.insert(c, (v, true));
                }
                2 => {
                    acc.set_value_off_to(c, v);
                    model.insert(c, (v, false));
                }
                3 => {
                    let old = get(&model, c);
                    acc.modify_value(c, |x| {
                        assert_eq!(*x, old.0, "{ctx}: modify_value at {c:?}");
                        *x += 0.5;
                    });
                    model.insert(c, (old.0 + 0.5, true));
                }
                4 => {
                    let old = get(&model, c);
                    let leaf = acc.touch_leaf(c);
                    let off = C::Leaf::coord_to_offset(c);
                    assert_eq!(leaf.value_at(off), old.0, "{ctx}: touch_leaf at {c:?}");
                    leaf.set_value_at(off, -v);
                    leaf.set_active_at(off, true);
                    model.insert(c, (-v, true));
                }
                _ => {
                    let old = get(&model, c);
                    acc.set_active_state(c, !old.1);
                    model.insert(c, (old.0, !old.1));
                }
            }
            // Read back this voxel, its neighbours across boundaries, and earlier voxels.
            assert_eq!(acc.probe_value(c), get(&model, c), "{ctx}: {c:?}");
            for p in [
                near(c, 1, 0, 0),
                near(c, 0, -1, 0),
                cs[i / 2],
                cs[i * 7 % (i + 1)],
            ] {
                assert_eq!(acc.probe_value(p), get(&model, p), "{ctx}: {p:?}");
            }
            if i % 5 == 0 {
                // A root walk with the cache hot, then writes through the cache again.
                let found = acc.probe_leaf(c).map(|l| l.origin());
                assert_eq!(found, Some(c.aligned(C::Leaf::TOTAL_LOG2)), "{ctx}: {c:?}");
            }
            if i % 17 == 16 {
                acc.clear();
            }
        }
    }
    for &c in &cs {
        assert_eq!(
            tree.probe_value(c),
            get(&model, c),
            "{ctx}: tree read {c:?}"
        );
    }

    // Two read accessors at once, one leaf reference kept across both.
    {
        let mut a = tree.read_accessor();
        let mut b = tree.read_accessor();
        let kept = a.probe_leaf(cs[0]);
        for (i, &c) in cs.iter().enumerate() {
            let r = if i % 2 == 0 {
                a.probe_value(c)
            } else {
                b.probe_value(c)
            };
            assert_eq!(r, get(&model, c), "{ctx}: read accessor {c:?}");
            assert_eq!(
                b.get_value(cs[cs.len() - 1 - i]),
                get(&model, cs[cs.len() - 1 - i]).0
            );
        }
        let kept = kept.expect("the first voxel has a leaf");
        let off = C::Leaf::coord_to_offset(cs[0]);
        assert_eq!(kept.value_at(off), get(&model, cs[0]).0, "{ctx}");
    }

    // Structural change between accessors: an active tile over a written region, then a
    // fresh write accessor splits it under a hot cache.
    let c0 = cs[0];
    let leaf_dim = 1i64 << C::Leaf::TOTAL_LOG2;
    let tile = CoordBBox::new(c0.aligned(C::Leaf::TOTAL_LOG2 + 2), {
        let o = c0.aligned(C::Leaf::TOTAL_LOG2 + 2);
        near(o, 4 * leaf_dim - 1, 4 * leaf_dim - 1, 4 * leaf_dim - 1)
    });
    tree.fill(&tile, 7.0, true).unwrap();
    model.retain(|c, _| !tile.contains(*c));
    let in_tile = |c: Coord| tile.contains(c);
    let get2 = |m: &HashMap<Coord, (f32, bool)>, c: Coord| {
        if in_tile(c) && !m.contains_key(&c) {
            (7.0, true)
        } else {
            get(m, c)
        }
    };
    {
        let mut acc = tree.write_accessor();
        let mut rng = Rng::new(seed ^ 1);
        for i in 0..n {
            let c = Coord::new(
                tile.min.x + rng.below(tile.dim()[0] as u64) as i32,
                tile.min.y + rng.below(tile.dim()[1] as u64) as i32,
                tile.min.z + rng.below(tile.dim()[2] as u64) as i32,
            );
            assert_eq!(
                acc.probe_value(c),
                get2(&model, c),
                "{ctx}: tile read {c:?}"
            );
            acc.set_value(c, i as f32);
            model.insert(c, (i as f32, true));
            let d = cs[i % cs.len()];
            acc.set_value_only(d, 100.0 + i as f32);
            let on = get2(&model, d).1;
            model.insert(d, (100.0 + i as f32, on));
            assert_eq!(acc.get_value(c), i as f32, "{ctx}");
        }
    }
    let mut acc = tree.read_accessor();
    for &c in model.keys() {
        assert_eq!(
            acc.probe_value(c),
            get2(&model, c),
            "{ctx}: final read {c:?}"
        );
    }
}

#[test]
fn tiny_write_and_read_accessors() {
    interleaved(Tiny::<f32>::new(-2.0), 90, 1);
}

#[test]
fn deep_write_and_read_accessors() {
    interleaved(Deep::<f32>::new(0.25), 90, 2);
}

/// The real [5,4,3] tree, kept to three root keys (each upper node has 32768 slots).
#[test]
fn tree543_boundaries() {
    let mut tree = Tree543::<f32>::new(0.0);
    let xs = [0, 7, 8, 127, 128, 4095, 4096, -1, -8, -9];
    let mut model = HashMap::new();
    {
        let mut acc = tree.write_accessor();
        for (i, &x) in xs.iter().enumerate() {
            for (j, &y) in [0, 7, 8, 127, 128].iter().enumerate() {
                let c = Coord::new(x, y, (i * j) as i32 % 9);
                acc.set_value(c, (i * 10 + j) as f32);
                model.insert(c, (i * 10 + j) as f32);
                let prev = Coord::new(xs[i / 2], 0, 0);
                assert_eq!(
                    acc.get_value(prev),
                    model.get(&prev).copied().unwrap_or(0.0)
                );
            }
            let leaf = acc.touch_leaf(Coord::new(x, 1000, 0));
            leaf.set_value_at(0, 5.0);
            leaf.set_active_at(0, true);
            model.insert(leaf.offset_to_coord(0), 5.0);
        }
    }
    assert_eq!(tree.root().table_len(), 3);
    let mut a = tree.read_accessor();
    let mut b = tree.read_accessor();
    for (k, (&c, &v)) in model.iter().enumerate() {
        let r = if k % 2 == 0 { &mut a } else { &mut b };
        assert_eq!(r.probe_value(c), (v, true), "{c:?}");
    }
    assert_eq!(tree.active_voxel_count(), model.len() as u64);
}

/// Read accessors on several threads at once (Miri also checks for data races).
#[test]
fn threads_with_read_accessors() {
    let mut tree = Tiny::<i32>::new(-1);
    let cs = coords(60, 3);
    let mut model = HashMap::new();
    {
        let mut acc = tree.write_accessor();
        for (i, &c) in cs.iter().enumerate() {
            acc.set_value(c, i as i32);
            model.insert(c, i as i32);
        }
    }
    let (tree, model, cs) = (&tree, &model, &cs);
    std::thread::scope(|s| {
        for t in 0..3usize {
            s.spawn(move || {
                let mut acc = tree.read_accessor();
                for k in 0..cs.len() {
                    let c = cs[(k * (t + 1) * 7 + t) % cs.len()];
                    assert_eq!(acc.probe_value(c), (model[&c], true), "thread {t} {c:?}");
                    assert!(acc.probe_leaf(c).is_some());
                    assert_eq!(
                        acc.get_value(near(c, 0, 0, 1)),
                        model.get(&near(c, 0, 0, 1)).copied().unwrap_or(-1)
                    );
                }
            });
        }
    });
}

/// Bit-packed (bool) and value-less (ValueMask) leaves through the write accessor.
#[test]
fn bool_and_mask_accessors() {
    let cs = coords(60, 4);
    let mut bools = Tiny::<bool>::new(false);
    let mut masks = Tiny::<ValueMask>::new(ValueMask);
    let mut model = HashMap::new();
    {
        let mut b = bools.write_accessor();
        let mut m = masks.write_accessor();
        for (i, &c) in cs.iter().enumerate() {
            let on = i % 3 != 0;
            b.set_value(c, on);
            m.set_active_state(c, on);
            model.insert(c, on);
            let leaf = b.touch_leaf(near(c, 1, 1, 1));
            let off = <TinyLeaf<bool> as Leaf>::coord_to_offset(near(c, 1, 1, 1));
            let _ = leaf.value_at(off);
            for &p in &cs[..=i] {
                let want = model.get(&p).copied().unwrap_or(false);
                assert_eq!(m.is_value_on(p), want, "mask {p:?}");
            }
            assert_eq!(b.probe_value(c), (on, true), "bool {c:?}");
        }
    }
    let mut r = masks.read_accessor();
    for (&c, &on) in &model {
        assert_eq!(r.is_value_on(c), on, "mask {c:?}");
    }
}

/// A short random sequence of every operation (write-accessor runs, fills, tiles, prune,
/// clear, set_background) on the tiny tree, with probes through read accessors.
#[test]
fn random_sequence_tiny() {
    for seed in seeds("random_sequence_tiny", 1) {
        let _guard = SeedGuard::new("random_sequence_tiny", seed);
        let mut h = Harness::<KTiny, f32>::new("random_sequence_tiny", seed);
        h.rg.weights[13] = 0; // prune(tolerance) clones and iterates a lot: skip here
        for _ in 0..3 {
            h.ops(40);
            let probes = h.probes();
            check_probes::<KTiny, f32>(&h.tree, &h.model, &probes, &h.ctx);
        }
    }
}

/// `WriteAccessor::probe_leaf` walks from the root while the cache holds pointers to the
/// nodes it passes through; writes through those cached pointers must stay valid after.
/// Each write below hits the cache at the upper or lower level and splits a tile there.
#[test]
fn probe_leaf_between_cached_splits() {
    let mut tree = Tiny::<f32>::new(0.0);
    let mut acc = tree.write_accessor();
    let steps = [
        Coord::new(0, 0, 0),  // root walk: upper, lower and leaf cached
        Coord::new(16, 0, 0), // upper hit: splits a tile of the cached upper node
        Coord::new(32, 0, 0), // again, after probe_leaf walked through the upper node
        Coord::new(36, 0, 0), // lower hit: splits a tile of the cached lower node
        Coord::new(40, 0, 0),
        Coord::new(48, 4, 0),
    ];
    for (i, &c) in steps.iter().enumerate() {
        acc.set_value(c, i as f32 + 1.0);
        assert!(acc.probe_leaf(c).is_some());
        assert!(acc.probe_leaf(near(c, 0, 8, 0)).is_none());
        assert!(acc.probe_leaf(steps[0]).is_some());
        assert_eq!(acc.get_value(c), i as f32 + 1.0);
    }
    let leaf = acc.touch_leaf(Coord::new(60, 0, 0));
    leaf.set_value_at(0, 9.0);
    assert!(acc.probe_leaf(Coord::new(60, 0, 0)).is_some());
    acc.set_value(Coord::new(60, 0, 1), 10.0);
    assert_eq!(acc.get_value(Coord::new(60, 0, 0)), 9.0);
    assert_eq!(tree.active_voxel_count(), 7);
}

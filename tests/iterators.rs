//! Iteration and structure, generic over the tree shape ([5,4,3], [6,5,4,3], [2,2,2]):
//! exact value-on / value-off / value-all output and node counts for a lone voxel or tile
//! at every level (at 0, negative, i32-limit and full-range coordinates), fills decomposed
//! into tiles and voxels, iteration order, `next` / `fold` / `take_each` agreeing,
//! leaves_mut vs par_leaves_mut, voxelize/prune round trips, and the collapse of split
//! tiles by prune. The randomized value-on checks
//! against the model run in tests/differential.rs after every batch.

mod common;

use common::*;
use glam::Vec3;
use oxvdb::math::{Coord, CoordBBox};
use oxvdb::tree::{Leaf, Node, RootSlot, ValueFilter, ValueMask, ValueWrite};

/// Coordinates that matter: the origin, just below it, both i32 limits, a full-range
/// point, and mixed signs next to the limits.
const SPOTS: [Coord; 7] = [
    Coord::new(0, 0, 0),
    Coord::new(-1, -1, -1),
    Coord::MIN,
    Coord::MAX,
    Coord::new(1_234_567_891, -987_654_321, 42),
    Coord::new(i32::MIN + 5, i32::MAX - 3, -7),
    Coord::new(i32::MAX - 10, 9, i32::MIN + 10),
];

/// The spots a shape is tested at: fewer where root children have 2^18 slots (each
/// value-off pass over one takes a while in debug builds).
fn spots<K: Kind>() -> &'static [Coord] {
    if K::BIG_NODES {
        &[SPOTS[0], SPOTS[1], SPOTS[3], SPOTS[5]]
    } else {
        &SPOTS
    }
}

fn slots(l2: &[u32], level: usize) -> u64 {
    1 << (3 * (l2[level + 1] - l2[level]))
}

/// A lone value at `level` (0 = voxel): one value-on item with the level's extent, one
/// node per level from `level` up, and the nodes' other slots as value-off items.
fn lone_value<K: Kind, T: TestValue>(test: &str) {
    check_shape::<K, T>();
    let l2 = K::TILE_LOG2;
    let depth = l2.len();
    let (bg, v) = (T::from_index(1), T::from_index(-2));
    for level in 0..depth {
        for &c in spots::<K>() {
            let mut ctx = Ctx::new(test, 0);
            ctx.at(
                level,
                format!("{} lone level-{level} value at {c:?}", K::NAME),
            );
            let mut tree = TreeOf::<K, T>::new(bg);
            tree.add_tile(level as u32, c, v, true).unwrap();
            let tile = tile_box(l2[level], c);

            let on: Vec<_> = tree.iter_value_on().collect();
            assert_eq!(on.len(), 1, "{ctx}: value-on items {on:?}");
            let it = on[0];
            check_item_shape(&it, l2, &ctx);
            assert_eq!(it.level as usize, level, "{ctx}");
            assert_eq!(it.bbox(), tile, "{ctx}");
            assert!(it.value == v && it.active, "{ctx}: {it:?}");
            assert_eq!(
                tree.active_voxel_count() as u128,
                tile.volume(),
                "{ctx}: active count"
            );
            assert_eq!(tree.active_bbox(), Some(tile), "{ctx}: bbox");

            // A voxel needs a leaf; a level-L tile (L >= 1) lives in a node of level L, a
            // root tile in no node.
            let lowest = level;
            let counts = tree.node_counts();
            for (k, &n) in counts.iter().enumerate() {
                let want = (k >= lowest && level + 1 < depth) as u64;
                assert_eq!(n, want, "{ctx}: node_counts {counts:?}");
            }
            let root_tiles = tree
                .root()
                .entries()
                .iter()
                .filter(|(_, s)| matches!(s, RootSlot::Tile { .. }))
                .count();
            assert_eq!(
                root_tiles,
                (level + 1 == depth) as usize,
                "{ctx}: root tiles"
            );
            assert_eq!(tree.root().table_len(), 1, "{ctx}: root entries");
            check_structure::<K, T>(&tree, &ctx);

            let mut want_off = 0u64;
            if level + 1 < depth {
                if level == 0 {
                    want_off += (1u64 << (3 * l2[1])) - 1;
                }
                for k in lowest.max(1)..depth - 1 {
                    want_off += slots(l2, k) - 1;
                }
            }
            let mut off = 0u64;
            for it in tree.iter_value_off() {
                check_item_shape(&it, l2, &ctx);
                assert!(it.value == bg && !it.active, "{ctx}: value-off item {it:?}");
                assert!(
                    !it.bbox().intersects(&tile),
                    "{ctx}: {it:?} overlaps the value"
                );
                off += 1;
            }
            assert_eq!(off, want_off, "{ctx}: value-off items");
            assert_eq!(tree.iter_value_all().count() as u64, off + 1, "{ctx}: all");

            // Reads at the corners and just outside.
            let model = {
                let mut m = Model::new(bg);
                m.write_region(tile, v, true);
                m
            };
            let mut probes = vec![tile.min, tile.max];
            for d in [-1i64, 1] {
                probes.push(near(tile.min, d, 0, 0));
                probes.push(near(tile.max, 0, d, 0));
                probes.push(near(tile.max, d, d, d));
            }
            check_probes::<K, T>(&tree, &model, &probes, &ctx);
        }
    }
}

/// A fill of one aligned tile plus a one-voxel slab beyond it: the tile, and the slab as
/// voxels in leaves (levels 1 and 2 only: the slab of a root tile is too big to iterate).
fn fill_decomposition<K: Kind, T: TestValue>(test: &str) {
    let l2 = K::TILE_LOG2;
    let (bg, v) = (T::from_index(0), T::from_index(3));
    for level in 1..=2 {
        for c in SPOTS {
            let mut ctx = Ctx::new(test, 0);
            ctx.at(level, format!("{} fill level {level} at {c:?}", K::NAME));
            let d = 1i64 << l2[level];
            let tile = tile_box(l2[level], c);
            // Put the slab on the side that stays inside the index space.
            let (bbox, slab) = if tile.max.x < i32::MAX {
                let b = CoordBBox::new(tile.min, near(tile.max, 1, 0, 0));
                let s = CoordBBox::new(Coord::new(b.max.x, b.min.y, b.min.z), b.max);
                (b, s)
            } else {
                let b = CoordBBox::new(near(tile.min, -1, 0, 0), tile.max);
                let s = CoordBBox::new(b.min, Coord::new(b.min.x, b.max.y, b.max.z));
                (b, s)
            };
            let mut tree = TreeOf::<K, T>::new(bg);
            tree.fill(&bbox, v, true).unwrap();
            let mut tiles = Vec::new();
            let mut voxels = 0i64;
            for it in tree.iter_value_on() {
                check_item_shape(&it, l2, &ctx);
                assert!(it.value == v, "{ctx}: {it:?}");
                if it.level == 0 {
                    assert!(
                        slab.contains(it.coord),
                        "{ctx}: voxel {it:?} outside the slab"
                    );
                    voxels += 1;
                } else {
                    tiles.push(it);
                }
            }
            assert_eq!(tiles.len(), 1, "{ctx}: tiles {tiles:?}");
            assert_eq!(tiles[0].bbox(), tile, "{ctx}");
            assert_eq!(voxels, d * d, "{ctx}: slab voxels");
            assert_eq!(tree.leaf_count() as i64, (d / (1 << l2[1])).pow(2), "{ctx}");
            assert_eq!(tree.active_voxel_count() as u128, bbox.volume(), "{ctx}");
            assert_eq!(tree.active_bbox(), Some(bbox), "{ctx}");
            check_structure::<K, T>(&tree, &ctx);
        }
    }
}

/// Iteration order: root entries by key, leaves in `nodes()` order, voxels of a leaf by
/// offset, and value-all visiting leaves in that order.
fn iteration_order<K: Kind, T: TestValue>(test: &str) {
    let l2 = K::TILE_LOG2;
    let ctx = Ctx::new(test, 0);
    let mut tree = TreeOf::<K, T>::new(T::from_index(0));
    let mut rng = Rng::new(7);
    for &c in spots::<K>().iter().rev() {
        for _ in 0..20 {
            let d = |rng: &mut Rng| rng.range(-30, 30);
            let p = near(c, d(&mut rng), d(&mut rng), d(&mut rng));
            tree.set_value(p, T::from_index(1));
        }
    }
    let keys: Vec<Coord> = tree.root().entries().iter().map(|e| e.0).collect();
    assert!(
        keys.windows(2).all(|w| w[0] < w[1]),
        "{ctx}: root keys {keys:?}"
    );
    let mut last_key = None;
    let mut last: Option<(Coord, usize)> = None;
    for it in tree.iter_value_on() {
        let key = it.coord.aligned(l2[l2.len() - 1]);
        if let Some(k) = last_key {
            assert!(k <= key, "{ctx}: root keys out of order at {it:?}");
        }
        last_key = Some(key);
        let leaf = it.coord.aligned(l2[1]);
        let off = LeafOf::<K, T>::coord_to_offset(it.coord);
        if let Some((l, o)) = last {
            assert!(
                l != leaf || o < off,
                "{ctx}: voxel offsets out of order at {it:?}"
            );
        }
        last = Some((leaf, off));
    }
    check_structure::<K, T>(&tree, &ctx);
    let mut model = Model::new(T::from_index(0));
    for it in tree.iter_value_on() {
        model.write(it.coord, it.value, true);
    }
    check_tree::<K, T>(&tree, &model, &[], &ctx, true);
}

/// `next` one by one, `fold`, `take_each` in chunks of several sizes, and `next` then
/// `fold` from the middle of a leaf all give the same items, for each filter (value-on
/// only on the shapes whose nodes are too big to list every inactive slot of).
fn next_fold_take_each_agree<K: Kind, T: TestValue>(test: &str) {
    let ctx = Ctx::new(test, 0);
    let mut tree = TreeOf::<K, T>::new(T::from_index(0));
    let mut rng = Rng::new(11);
    for &c in spots::<K>() {
        for _ in 0..40 {
            let d = |rng: &mut Rng| rng.range(-20, 20);
            let p = near(c, d(&mut rng), d(&mut rng), d(&mut rng));
            tree.set_value(p, T::from_index(rng.range(1, 9)));
        }
        tree.add_tile(1, near(c, 64, 64, 64), T::from_index(3), true)
            .unwrap();
    }
    let filters: &[ValueFilter] = if K::BIG_NODES {
        &[ValueFilter::On]
    } else {
        &[ValueFilter::On, ValueFilter::Off, ValueFilter::All]
    };
    for &f in filters {
        let mut by_next = Vec::new();
        for item in tree.iter_values(f) {
            by_next.push(item);
        }
        assert!(
            by_next.iter().any(|i| i.level > 0),
            "{ctx}: {f:?} has no tile"
        );
        let by_fold = tree.iter_values(f).fold(Vec::new(), |mut v, i| {
            v.push(i);
            v
        });
        assert_eq!(by_fold, by_next, "{ctx}: {f:?} fold");
        for chunk in [1, 7, 64, 1000] {
            let (mut it, mut got) = (tree.iter_values(f), Vec::new());
            while it.take_each(chunk, |i| got.push(i)) == chunk {}
            assert_eq!(got, by_next, "{ctx}: {f:?} take_each({chunk})");
        }
        let mut it = tree.iter_values(f);
        let mut mixed: Vec<_> = it.by_ref().take(5).collect();
        it.take_each(3, |i| mixed.push(i));
        let mixed = it.fold(mixed, |mut v, i| {
            v.push(i);
            v
        });
        assert_eq!(mixed, by_next, "{ctx}: {f:?} next, take_each, then fold");
    }
}

/// `leaves_mut` and `par_leaves_mut` make the same change; tiles are untouched.
fn leaves_mut_vs_par<K: Kind, T: TestValue>(test: &str) {
    let (n, ops) = if K::BIG_NODES { (1, 120) } else { (2, 300) };
    for seed in seeds(test, n) {
        let _guard = SeedGuard::new(test, seed);
        let mut h = build::<K, T>(test, seed, ops);
        let ctx = h.ctx.clone();
        let mark = T::from_index(2);
        let mut a = h.tree.clone();
        let mut b = h.tree.clone();
        for leaf in a.leaves_mut() {
            for off in 0..<LeafOf<K, T> as Leaf>::SIZE {
                if leaf.is_on_at(off) {
                    leaf.set_value_at(off, mark);
                }
            }
        }
        use rayon::prelude::*;
        b.par_leaves_mut().for_each(|leaf| {
            for off in 0..<LeafOf<K, T> as Leaf>::SIZE {
                if leaf.is_on_at(off) {
                    leaf.set_value_at(off, mark);
                }
            }
        });
        assert!(a == b, "{ctx}: leaves_mut and par_leaves_mut differ");
        assert_eq!(a.leaf_count(), h.tree.leaf_count(), "{ctx}");
        for it in h.tree.iter_value_on() {
            let want = if it.level == 0 { mark } else { it.value };
            let got = a.probe_value(it.coord);
            assert!(got == (want, true), "{ctx}: {it:?} became {got:?}");
            if it.level == 0 {
                h.model.write(it.coord, mark, true);
            }
        }
        let probes = h.probes();
        check_tree::<K, T>(&a, &h.model, &probes, &ctx, false);
    }
}

/// prune(0), then voxelize_active_tiles, then prune(0) again gives the pruned tree back;
/// voxelizing keeps every value and state and leaves no active tile.
fn voxelize_prune_round_trip<K: Kind, T: TestValue>(test: &str) {
    for seed in seeds(test, 3) {
        let _guard = SeedGuard::new(test, seed);
        let mut h = build::<K, T>(test, seed, 400);
        let ctx = h.ctx.clone();
        h.tree.prune(T::default());
        let big: u64 = h
            .tree
            .iter_value_on()
            .filter(|it| it.level > 0)
            .map(|it| it.voxel_count())
            .sum();
        if big > 1 << 17 {
            continue;
        }
        let mut v = h.tree.clone();
        v.voxelize_active_tiles();
        assert!(
            v.iter_value_on().all(|it| it.level == 0),
            "{ctx}: active tiles left"
        );
        let probes = h.probes();
        check_tree::<K, T>(&v, &h.model, &probes, &ctx, false);
        v.prune(T::default());
        assert!(v == h.tree, "{ctx}: prune(voxelize(pruned)) != pruned");
    }
}

/// voxelize_active_tiles on a lone active tile at each level small enough to iterate
/// voxel by voxel: every voxel becomes an active leaf voxel, inactive tiles stay tiles.
fn voxelize_each_level<K: Kind, T: TestValue>(test: &str) {
    let l2 = K::TILE_LOG2;
    let depth = l2.len();
    let (bg, v) = (T::from_index(0), T::from_index(1));
    for level in 1..depth {
        if 3 * l2[level] > 18 {
            continue;
        }
        // Big tiles (a tiny root tile is 2^18 voxels) at two spots only.
        let at: &[Coord] = if 3 * l2[level] > 12 {
            &[SPOTS[1], SPOTS[3]]
        } else {
            spots::<K>()
        };
        for &c in at {
            let mut ctx = Ctx::new(test, 0);
            ctx.at(
                level,
                format!("{} voxelize a level-{level} tile at {c:?}", K::NAME),
            );
            let tile = tile_box(l2[level], c);
            let mut tree = TreeOf::<K, T>::new(bg);
            tree.add_tile(level as u32, c, v, true).unwrap();
            let other = near(tile.max, 1, 1, 1);
            let inactive = !tile.contains(other);
            if inactive {
                tree.add_tile(level as u32, other, v, false).unwrap();
            }
            tree.voxelize_active_tiles();
            let mut n = 0u128;
            for it in tree.iter_value_on() {
                assert_eq!(it.level, 0, "{ctx}: active tile {it:?} left");
                assert!(tile.contains(it.coord) && it.value == v, "{ctx}: {it:?}");
                n += 1;
            }
            assert_eq!(n, tile.volume(), "{ctx}: voxels");
            assert_eq!(tree.active_voxel_count() as u128, tile.volume(), "{ctx}");
            assert_eq!(
                tree.leaf_count() as u128,
                tile.volume() >> (3 * l2[1]),
                "{ctx}: leaves"
            );
            if inactive {
                let want = tile_box(l2[level], other);
                let tiles: Vec<_> = tree
                    .iter_value_off()
                    .filter(|it| it.bbox() == want)
                    .collect();
                assert_eq!(tiles.len(), 1, "{ctx}: the inactive tile at {want:?}");
                assert!(
                    tiles[0].value == v && !tiles[0].active,
                    "{ctx}: {:?}",
                    tiles[0]
                );
            }
            let mut model = Model::new(bg);
            model.write_region(tile, v, true);
            if inactive {
                model.write_region(tile_box(l2[level], other), v, false);
            }
            check_tree::<K, T>(&tree, &model, &[tile.min, tile.max, other], &ctx, false);
            tree.prune(T::default());
            assert_eq!(tree.leaf_count(), 0, "{ctx}: prune after voxelize");
        }
    }
}

/// Splitting a root tile and restoring it: prune(0) collapses the nodes again; an inactive
/// background root tile is dropped; set_background rewrites inactive tiles.
fn split_and_collapse<K: Kind, T: TestValue>(test: &str) {
    let l2 = K::TILE_LOG2;
    let depth = l2.len();
    let (bg, v, w) = (T::from_index(1), T::from_index(2), T::from_index(3));
    for &c in spots::<K>() {
        let mut ctx = Ctx::new(test, 0);
        ctx.at(0, format!("{} at {c:?}", K::NAME));
        let root = tile_box(l2[depth - 1], c);
        let mut tree = TreeOf::<K, T>::new(bg);
        tree.fill(&root, v, true).unwrap();
        assert_eq!(
            tree.node_counts().iter().sum::<u64>(),
            0,
            "{ctx}: one root tile"
        );
        let pristine = tree.clone();
        tree.set_value(c, v);
        assert!(tree == pristine, "{ctx}: an unchanged write split the tile");
        tree.set_value(c, w);
        assert_eq!(tree.leaf_count(), 1, "{ctx}");
        assert!(
            tree.node_counts().iter().all(|&n| n == 1),
            "{ctx}: {:?}",
            tree.node_counts()
        );
        assert_eq!(tree.active_voxel_count() as u128, root.volume(), "{ctx}");
        tree.set_value(c, v);
        tree.prune(T::default());
        assert!(
            tree == pristine,
            "{ctx}: prune(0) did not collapse the split tile"
        );

        // Inactive background root tile: dropped by prune.
        tree.fill(&root, bg, false).unwrap();
        assert_eq!(tree.root().table_len(), 1, "{ctx}");
        tree.prune(T::default());
        assert_eq!(
            tree.root().table_len(),
            0,
            "{ctx}: background tile not pruned"
        );

        // set_background rewrites inactive tiles equal to the old background or its
        // negative, and leaves active ones and other values alone.
        let mut tree = TreeOf::<K, T>::new(bg);
        let next = near(root.max, 1, 1, 1);
        tree.add_tile(depth as u32 - 1, c, bg, false).unwrap();
        tree.add_tile(depth as u32 - 1, next, bg.neg(), false)
            .unwrap();
        let mut model = Model::new(bg);
        model.write_region(tile_box(l2[depth - 1], c), bg, false);
        model.write_region(tile_box(l2[depth - 1], next), bg.neg(), false);
        if depth > 2 {
            let p = near(c, 3, 0, 0);
            tree.set_value(p, bg);
            model.write(p, bg, true);
            let q = near(c, 0, 3, 0);
            tree.set_value_off_to(q, w);
            model.write(q, w, false);
        }
        tree.set_background(v);
        model.set_background(v);
        let probes = probes(&model, &mut OpGen::new(1));
        check_tree::<K, T>(&tree, &model, &probes, &ctx, true);
    }
}

macro_rules! per_shape {
    ($($name:ident: $f:ident, $t:ty;)*) => {
        mod tree543 {
            use super::*;
            $(
                #[test]
                #[cfg_attr(miri, ignore)]
                fn $name() {
                    $f::<K543, $t>(concat!("tree543::", stringify!($name)));
                }
            )*
        }
        mod tree6543 {
            use super::*;
            $(
                #[test]
                #[cfg_attr(miri, ignore)]
                fn $name() {
                    $f::<K6543, $t>(concat!("tree6543::", stringify!($name)));
                }
            )*
        }
        mod tree222 {
            use super::*;
            $(
                #[test]
                #[cfg_attr(miri, ignore)]
                fn $name() {
                    $f::<KTiny, $t>(concat!("tree222::", stringify!($name)));
                }
            )*
        }
    };
}

per_shape! {
    lone_value_f32: lone_value, f32;
    lone_value_bool: lone_value, bool;
    lone_value_mask: lone_value, ValueMask;
    fill_decomposition_i32: fill_decomposition, i32;
    fill_decomposition_vec3: fill_decomposition, Vec3;
    iteration_order_f64: iteration_order, f64;
    next_fold_take_each_agree_f32: next_fold_take_each_agree, f32;
    next_fold_take_each_agree_bool: next_fold_take_each_agree, bool;
    leaves_mut_vs_par_f32: leaves_mut_vs_par, f32;
    leaves_mut_vs_par_bool: leaves_mut_vs_par, bool;
    split_and_collapse_f32: split_and_collapse, f32;
    split_and_collapse_i64: split_and_collapse, i64;
    split_and_collapse_bool: split_and_collapse, bool;
    voxelize_each_level_f32: voxelize_each_level, f32;
    voxelize_each_level_mask: voxelize_each_level, ValueMask;
}

/// Voxelizing root tiles of the big shapes is too large; the tiny shape does it.
#[test]
#[cfg_attr(miri, ignore)]
fn voxelize_prune_round_trip_tree222_f32() {
    voxelize_prune_round_trip::<KTiny, f32>("voxelize_prune_round_trip_tree222_f32");
}

#[test]
#[cfg_attr(miri, ignore)]
fn voxelize_prune_round_trip_tree222_vec3() {
    voxelize_prune_round_trip::<KTiny, Vec3>("voxelize_prune_round_trip_tree222_vec3");
}

#[test]
#[cfg_attr(miri, ignore)]
fn voxelize_prune_round_trip_tree222_mask() {
    voxelize_prune_round_trip::<KTiny, ValueMask>("voxelize_prune_round_trip_tree222_mask");
}

/// Nodes and counts for voxels at the four corners of sign: one root child each.
#[test]
#[cfg_attr(miri, ignore)]
fn node_counts_at_the_limits() {
    let ctx = Ctx::new("node_counts_at_the_limits", 0);
    let mut t543 = TreeOf::<K543, f32>::new(0.0);
    let mut t6543 = TreeOf::<K6543, f32>::new(0.0);
    for c in [Coord::ZERO, Coord::splat(-1), Coord::MIN, Coord::MAX] {
        t543.set_value(c, 1.0);
        t6543.set_value(c, 1.0);
    }
    assert_eq!(t543.node_counts(), vec![4, 4, 4], "{ctx}");
    assert_eq!(t6543.node_counts(), vec![4, 4, 4, 4], "{ctx}");
    let keys: Vec<Coord> = t543.root().entries().iter().map(|e| e.0).collect();
    assert_eq!(
        keys,
        vec![
            Coord::MIN,
            Coord::splat(-4096),
            Coord::ZERO,
            Coord::splat(i32::MAX & !4095)
        ],
        "{ctx}"
    );
    let leaves: Vec<Coord> = t6543.leaves().map(|l| l.origin()).collect();
    assert_eq!(
        leaves,
        vec![
            Coord::MIN,
            Coord::splat(-8),
            Coord::ZERO,
            Coord::splat(i32::MAX - 7)
        ],
        "{ctx}"
    );
    let on: Vec<Coord> = t6543.iter_value_on().map(|it| it.coord).collect();
    assert_eq!(
        on,
        vec![Coord::MIN, Coord::splat(-1), Coord::ZERO, Coord::MAX],
        "{ctx}"
    );
    assert_eq!(
        t543.active_bbox(),
        Some(CoordBBox::new(Coord::MIN, Coord::MAX)),
        "{ctx}"
    );
    // The nodes come parents first: root child, its lower nodes, leaves.
    let levels: Vec<u32> = t543.nodes().map(|n| n.level).collect();
    assert_eq!(levels, vec![2, 1, 0, 2, 1, 0, 2, 1, 0, 2, 1, 0], "{ctx}");
}

//! Morphology against an exact model: the active set as a `HashSet` of voxels, dilated
//! and eroded by explicit neighbour loops; dilate-then-erode of solid boxes; the same
//! trees with 1 and 2 threads. (The comparison with OpenVDB is capi-tests/tools/
//! morphology.cpp.)

use std::collections::HashSet;

use oxvdb::math::{Coord, CoordBBox};
use oxvdb::tools::{
    NearestNeighbors, TilePolicy, dilate_active_values, erode_active_values, narrow_band_sphere,
};
use oxvdb::tree::{Tree543, ValueWrite};
use proptest::prelude::*;

type Set = HashSet<Coord>;

const NNS: [NearestNeighbors; 3] = [
    NearestNeighbors::Face,
    NearestNeighbors::FaceEdge,
    NearestNeighbors::FaceEdgeVertex,
];

fn offsets(nn: NearestNeighbors) -> Vec<(i32, i32, i32)> {
    let mut v = Vec::new();
    for dx in -1..=1 {
        for dy in -1..=1 {
            for dz in -1..=1 {
                let axes = (dx != 0) as u32 + (dy != 0) as u32 + (dz != 0) as u32;
                let max = match nn {
                    NearestNeighbors::Face => 1,
                    NearestNeighbors::FaceEdge => 2,
                    NearestNeighbors::FaceEdgeVertex => 3,
                };
                if axes >= 1 && axes <= max {
                    v.push((dx, dy, dz));
                }
            }
        }
    }
    v
}

fn model_dilate(s: &Set, nn: NearestNeighbors, n: u32) -> Set {
    let offs = offsets(nn);
    let mut s = s.clone();
    for _ in 0..n {
        let mut next = s.clone();
        for c in &s {
            for &(dx, dy, dz) in &offs {
                next.insert(c.offset(dx, dy, dz));
            }
        }
        s = next;
    }
    s
}

/// Erosion of `s`; voxels of `fixed` (active tiles) count as active neighbours and are
/// not eroded. Face erosion goes a step at a time; edge and vertex erosion, as OpenVDB's,
/// takes away the voxels within `n` steps of the wavefront (the voxels one step outside
/// `s`, less `fixed`), the wavefront spreading through `fixed` too.
fn model_erode(s: &Set, fixed: &Set, nn: NearestNeighbors, n: u32) -> Set {
    if nn != NearestNeighbors::Face {
        let front: Set = model_dilate(s, nn, 1)
            .into_iter()
            .filter(|c| !s.contains(c) && !fixed.contains(c))
            .collect();
        let reach = model_dilate(&front, nn, n);
        return s.difference(&reach).copied().collect();
    }
    let offs = offsets(nn);
    let mut s = s.clone();
    for _ in 0..n {
        s = s
            .iter()
            .copied()
            .filter(|c| {
                offs.iter().all(|&(dx, dy, dz)| {
                    let p = c.offset(dx, dy, dz);
                    s.contains(&p) || fixed.contains(&p)
                })
            })
            .collect();
    }
    s
}

fn active_set(tree: &Tree543<f32>) -> Set {
    let mut s = Set::new();
    for item in tree.iter_value_on() {
        let d = item.dim as i32;
        for x in 0..d {
            for y in 0..d {
                for z in 0..d {
                    s.insert(item.coord.offset(x, y, z));
                }
            }
        }
    }
    s
}

fn tile_set(origin: Coord) -> Set {
    let mut s = Set::new();
    for x in 0..8 {
        for y in 0..8 {
            for z in 0..8 {
                s.insert(origin.offset(x, y, z));
            }
        }
    }
    s
}

fn nn_of(i: usize) -> NearestNeighbors {
    NNS[i % 3]
}

fn build(voxels: &[(i32, i32, i32)], tile: Option<Coord>) -> (Tree543<f32>, Set) {
    let mut tree = Tree543::<f32>::new(2.0);
    if let Some(t) = tile {
        tree.add_tile(1, t, -1.0, true).unwrap();
    }
    let mut set = Set::new();
    for (i, &(x, y, z)) in voxels.iter().enumerate() {
        let c = Coord::new(x, y, z);
        if tile.is_some_and(|t| c.aligned(3) == t) {
            continue;
        }
        tree.set_value(c, i as f32);
        set.insert(c);
    }
    (tree, set)
}

fn voxels() -> impl Strategy<Value = Vec<(i32, i32, i32)>> {
    prop::collection::vec((-20i32..20, -20i32..20, -20i32..20), 1..60)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn dilation_matches_model(v in voxels(), nn in 0usize..3, n in 1u32..4, policy in 0usize..3) {
        let (mut tree, set) = build(&v, None);
        let before = tree.clone();
        let policy = [TilePolicy::IgnoreTiles, TilePolicy::ExpandTiles, TilePolicy::PreserveTiles][policy];
        dilate_active_values(&mut tree, n, nn_of(nn), policy);
        let want = model_dilate(&set, nn_of(nn), n);
        prop_assert_eq!(active_set(&tree), want.clone());
        // Values never change: old voxels keep theirs, new ones read the background.
        for c in &want {
            prop_assert_eq!(tree.get_value(*c), before.get_value(*c));
        }
    }

    #[test]
    fn erosion_matches_model(v in voxels(), nn in 0usize..3, n in 1u32..4, policy in 0usize..3) {
        let (mut tree, set) = build(&v, None);
        let policy = [TilePolicy::IgnoreTiles, TilePolicy::ExpandTiles, TilePolicy::PreserveTiles][policy];
        // Grow first so that something survives.
        dilate_active_values(&mut tree, 2, NearestNeighbors::FaceEdgeVertex, TilePolicy::IgnoreTiles);
        let set = model_dilate(&set, NearestNeighbors::FaceEdgeVertex, 2);
        erode_active_values(&mut tree, n, nn_of(nn), policy);
        prop_assert_eq!(active_set(&tree), model_erode(&set, &Set::new(), nn_of(nn), n));
    }

    #[test]
    fn tiles_by_policy(v in voxels(), nn in 0usize..3, n in 1u32..4, tx in -2i32..2, ty in -2i32..2) {
        let t = Coord::new(tx * 8, ty * 8, 0);
        let tile = tile_set(t);
        let nn = nn_of(nn);
        let (tree, set) = build(&v, Some(t));
        let all: Set = set.union(&tile).copied().collect();

        let mut ignore = tree.clone();
        dilate_active_values(&mut ignore, n, nn, TilePolicy::IgnoreTiles);
        let want: Set = model_dilate(&set, nn, n).union(&tile).copied().collect();
        prop_assert_eq!(active_set(&ignore), want);
        prop_assert_eq!(ignore.probe_leaf(t).is_none(), true, "the tile stays a tile");

        for policy in [TilePolicy::ExpandTiles, TilePolicy::PreserveTiles] {
            let mut d = tree.clone();
            dilate_active_values(&mut d, n, nn, policy);
            prop_assert_eq!(active_set(&d), model_dilate(&all, nn, n), "{:?}", policy);
        }

        let mut e = tree.clone();
        erode_active_values(&mut e, n, nn, TilePolicy::IgnoreTiles);
        let want: Set = model_erode(&set, &tile, nn, n).union(&tile).copied().collect();
        prop_assert_eq!(active_set(&e), want);

        for policy in [TilePolicy::ExpandTiles, TilePolicy::PreserveTiles] {
            let mut e = tree.clone();
            erode_active_values(&mut e, n, nn, policy);
            prop_assert_eq!(active_set(&e), model_erode(&all, &Set::new(), nn, n), "{:?}", policy);
        }
    }

    #[test]
    fn dilate_then_erode_keeps_solid_boxes(
        boxes in prop::collection::vec(((-30i32..30, -30i32..30, -30i32..30), (1i32..14, 1i32..14, 1i32..14)), 1..4),
        nn in 0usize..3,
        n in 1u32..4,
        policy in 0usize..3,
    ) {
        let nn = nn_of(nn);
        let policy = [TilePolicy::IgnoreTiles, TilePolicy::ExpandTiles, TilePolicy::PreserveTiles][policy];
        let mut tree = Tree543::<f32>::new(1.0);
        // Boxes 40 apart on x: dilation by 3 never joins them.
        for (k, ((x, y, z), (w, h, d))) in boxes.iter().enumerate() {
            let lo = Coord::new(x + 100 * k as i32, *y, *z);
            tree.fill(&CoordBBox::new(lo, lo.offset(w - 1, h - 1, d - 1)), 0.5, true).unwrap();
        }
        let before = active_set(&tree);
        dilate_active_values(&mut tree, n, nn, policy);
        prop_assert!(active_set(&tree).len() > before.len());
        erode_active_values(&mut tree, n, nn, policy);
        prop_assert_eq!(active_set(&tree), before);
    }
}

#[test]
fn same_result_with_one_and_two_threads() {
    let sphere = narrow_band_sphere(37.5, 3.0);
    let run = |threads: usize, dilate: bool, nn, policy| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let mut t = sphere.clone();
            if dilate {
                dilate_active_values(&mut t, 3, nn, policy);
            } else {
                erode_active_values(&mut t, 2, nn, policy);
            }
            t
        })
    };
    for nn in NNS {
        for policy in [TilePolicy::IgnoreTiles, TilePolicy::PreserveTiles] {
            for dilate in [true, false] {
                let one = run(1, dilate, nn, policy);
                let two = run(2, dilate, nn, policy);
                assert!(one == two, "{nn:?} {policy:?} dilate {dilate}");
                assert!(one != sphere, "{nn:?} {policy:?} dilate {dilate}: changed");
            }
        }
    }
}

#[test]
fn cli_dilate_and_erode() {
    use oxvdb::io::{AnyGrid, VdbReader, WriteOptions, write_grids};
    use oxvdb::math::Transform;
    use oxvdb::tree::Grid;

    let dir = std::env::temp_dir().join(format!("oxvdb-morph-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (input, dilated, eroded) = (dir.join("in.vdb"), dir.join("d.vdb"), dir.join("e.vdb"));
    let mut grid = Grid::<f32>::new(3.0);
    grid.tree = narrow_band_sphere(12.5, 3.0);
    grid.name = "ball".into();
    grid.transform = Transform::from_voxel_size(0.25).unwrap();
    write_grids(&input, [(&grid).into()], WriteOptions::default()).unwrap();

    let oxvdb = env!("CARGO_BIN_EXE_oxvdb");
    let run = |args: &[&std::path::Path], extra: &[&str]| {
        std::process::Command::new(oxvdb)
            .args(args)
            .args(extra)
            .output()
            .unwrap()
    };
    let sub = std::path::Path::new;
    let out = run(
        &[sub("dilate"), &input, &dilated],
        &["--iterations", "2", "--neighbors", "18"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = run(
        &[sub("erode"), &dilated, &eroded],
        &["--iterations", "2", "--neighbors", "18"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    let read = |p: &std::path::Path| -> Grid<f32> {
        let g = VdbReader::open(p).unwrap().read_grid(0).unwrap();
        match g {
            AnyGrid::Float(g) => g,
            other => panic!("not a float grid: {other:?}"),
        }
    };
    let mut want = grid.tree.clone();
    dilate_active_values(
        &mut want,
        2,
        NearestNeighbors::FaceEdge,
        TilePolicy::PreserveTiles,
    );
    let d = read(&dilated);
    assert!(d.tree == want, "the file holds the engine's dilation");
    assert_eq!((d.name.as_str(), d.transform), ("ball", grid.transform));
    let count = d.metadata.get("file_voxel_count").cloned();
    assert_eq!(
        count,
        Some(oxvdb::tree::MetaValue::Int64(
            want.active_voxel_count() as i64
        )),
        "statistics rewritten"
    );
    erode_active_values(
        &mut want,
        2,
        NearestNeighbors::FaceEdge,
        TilePolicy::PreserveTiles,
    );
    assert!(read(&eroded).tree == want);

    // Bad input: a missing file, a bad neighbour count.
    let out = run(&[sub("erode"), &dir.join("missing.vdb"), &eroded], &[]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing.vdb"));
    let out = run(&[sub("dilate"), &input, &dilated], &["--neighbors", "8"]);
    assert!(!out.status.success());
    std::fs::remove_dir_all(&dir).unwrap();
}

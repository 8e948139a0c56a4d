//! Property tests of the level-set tools (creation, signed flood fill, pruning,
//! statistics, the level-set check), and the same results with 1 and 2 threads. The
//! comparisons with OpenVDB are in capi-tests/tools/level_set.cpp.

use oxvdb::math::Coord;
use oxvdb::tools::{
    LevelSetIssue, check_level_set, histogram, level_set_box, level_set_platonic, level_set_sphere,
    prune_inactive, prune_level_set, signed_flood_fill, statistics,
};
use oxvdb::tree::{Grid, Leaf, Node, Tree543, ValueWrite};
use proptest::prelude::*;

fn with_threads<R: Send>(n: usize, f: impl FnOnce() -> R + Send) -> R {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
        .install(f)
}

/// Every inactive value of `tree` set to +background (the band alone).
fn reset_inactive(tree: &mut Tree543<f32>) {
    let bg = tree.background();
    let tiles: Vec<_> = tree.iter_value_off().filter(|v| v.level > 0).collect();
    for t in tiles {
        tree.add_tile(t.level, t.coord, bg, false).unwrap();
    }
    for leaf in tree.leaves_mut() {
        for i in 0..512 {
            if !leaf.is_on_at(i) {
                leaf.set_value_at(i, bg);
            }
        }
    }
}

/// The sign of the exact distance to a sphere at every inactive value: tiles by their
/// centre (a tile lies wholly on one side of a surface it does not touch).
fn signs_match_sphere(tree: &Tree543<f32>, center: glam::DVec3, radius: f64, dx: f64) {
    let bg = tree.background();
    for v in tree.iter_value_off() {
        let mid = (v.coord.to_dvec3() + glam::DVec3::splat((v.dim as f64 - 1.0) / 2.0)) * dx;
        let inside = (mid - center).length() < radius;
        assert_eq!(v.value, if inside { -bg } else { bg }, "{v:?}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// Flood fill makes every inactive interior value negative and every exterior one
    /// positive, and fills again to the same grid from the band alone. The radius is at
    /// least 5 so that the voxel nearest the centre (at most 0.87 away) lies inside the
    /// band's inner edge (3 voxels in), inactive: reset, it must read positive.
    #[test]
    fn flood_fill_signs_the_interior(
        r in 5.0f32..40.0, cx in -300.0f32..300.0, cy in -300.0f32..300.0, cz in -300.0f32..300.0,
    ) {
        let g = level_set_sphere::<f32>(r, [cx, cy, cz], 1.0, 3.0).unwrap();
        signs_match_sphere(&g.tree, glam::DVec3::new(cx as f64, cy as f64, cz as f64), r as f64, 1.0);
        let mut band = g.tree.clone();
        reset_inactive(&mut band);
        let mid = Coord::new(cx.round() as i32, cy.round() as i32, cz.round() as i32);
        prop_assert_eq!(band.probe_value(mid), (band.background(), false));
        signed_flood_fill(&mut band);
        prop_assert!(band == g.tree);
    }

    /// The band is exactly the voxels within half a width of the sphere, values the
    /// world-space distance.
    #[test]
    fn sphere_band_is_the_distance_band(r in 2.0f32..20.0, dx in 0.1f32..1.0, w in 1.5f32..5.0) {
        let g = level_set_sphere::<f64>(r, [0.5, -0.25, 1.0], dx, w).unwrap();
        let c = glam::DVec3::new(0.5, -0.25, 1.0);
        for v in g.tree.iter_value_on() {
            let d = (v.coord.to_dvec3() * dx as f64 - c).length() - r as f64;
            prop_assert!((v.value - d).abs() < 1e-9);
            prop_assert!(v.value.abs() < (w * dx) as f64);
        }
        // Check 4 wants a background of at least 3 voxels.
        prop_assert_eq!(check_level_set(&g, if w >= 3.0 { 9 } else { 3 }), None);
    }
}

#[test]
fn platonic_solids_and_boxes_are_valid_level_sets() {
    for faces in [4, 6, 8, 12, 20] {
        let g = level_set_platonic::<f32>(faces, 12.0, [-3.0, 40.0, -130.0], 0.5, 3.0).unwrap();
        assert_eq!(check_level_set(&g, 8), None, "{faces} faces");
        // |grad| = 1 holds but where the stencil straddles a sharp edge's medial axis
        // (the tetrahedron's 70-degree edges): under 2% of the band.
        match check_level_set(&g, 9) {
            None => {}
            Some(LevelSetIssue::Eikonal { count }) => {
                assert!(
                    count * 50 < g.tree.active_voxel_count(),
                    "{faces} faces: {count}"
                )
            }
            other => panic!("{faces} faces: {other:?}"),
        }
        assert!(g.tree.get_value(Coord::new(-6, 80, -260)) < 0.0);
        assert!(g.tree.get_value(Coord::new(-6, 80, -200)) > 0.0);
    }
    let b = level_set_box::<f64>([-5.0, -1.0, 0.0], [5.0, 1.5, 40.0], 0.25, 3.0).unwrap();
    // The box's edges break |grad| = 1 as the solids' do (OpenVDB's box too).
    assert_eq!(check_level_set(&b, 8), None);
    // The face at x = 5 world (x = 20 index): distance 0 there, 0.25 one voxel out.
    assert_eq!(b.tree.probe_value(Coord::new(20, 0, 40)), (0.0, true));
    assert_eq!(b.tree.probe_value(Coord::new(21, 0, 40)), (0.25, true));
    assert_eq!(b.tree.probe_value(Coord::new(0, 0, 80)), (-0.75, false));
}

#[test]
fn pruned_level_set_reads_the_same_everywhere() {
    let g = level_set_sphere::<f32>(50.0, [10.0, -20.0, 3.0], 1.0, 3.0).unwrap();
    let mut t = g.tree.clone();
    // Deactivate a slab of the band; the values stay, pruning must keep what they read.
    let coords: Vec<Coord> = t
        .iter_value_on()
        .map(|v| v.coord)
        .filter(|c| c.x > 20)
        .collect();
    for c in &coords {
        let v = t.get_value(*c);
        t.set_value_off_to(*c, if v < 0.0 { -3.0 } else { 3.0 });
    }
    let before = t.clone();
    prune_level_set(&mut t).unwrap();
    assert!(t.leaf_count() < before.leaf_count());
    // The active band is untouched; every inactive value is still +-background.
    let on = |t: &Tree543<f32>| {
        t.iter_value_on()
            .map(|v| (v.coord, v.value))
            .collect::<Vec<_>>()
    };
    assert_eq!(on(&t), on(&before));
    assert!(t.iter_value_off().all(|v| v.value.abs() == 3.0));
    // Voxels of leaves that stayed read as before.
    for leaf in t.leaves() {
        let old = before.probe_leaf(leaf.origin()).unwrap();
        assert!(leaf.values_slice() == old.values_slice());
    }
    let mut u = before.clone();
    prune_inactive(&mut u);
    assert_eq!(u.active_voxel_count(), before.active_voxel_count());
    assert!(u.leaves().all(|l| l.value_mask().count_on() > 0));
}

#[test]
fn check_reports_the_first_failure() {
    let mut g: Grid<f32> = level_set_sphere(8.0, [0.0; 3], 1.0, 3.0).unwrap();
    assert_eq!(check_level_set(&g, 9), None);
    g.tree.set_value(Coord::new(0, 0, 0), 9.0);
    g.tree.set_value_off_to(Coord::new(1, 0, 0), 0.5);
    assert_eq!(
        check_level_set(&g, 9),
        Some(LevelSetIssue::OutOfBand { count: 1 })
    );
    assert_eq!(check_level_set(&g, 6), None);
}

#[test]
fn results_are_the_same_with_one_and_two_threads() {
    let run = || {
        let s = level_set_sphere::<f32>(90.0, [-100.0, 7.5, 4000.0], 1.0, 3.0).unwrap();
        let p = level_set_platonic::<f32>(12, 40.0, [5.0, -5.0, 0.0], 0.5, 3.0).unwrap();
        let mut band = s.tree.clone();
        reset_inactive(&mut band);
        signed_flood_fill(&mut band);
        let mut pruned = p.tree.clone();
        prune_level_set(&mut pruned).unwrap();
        let stats = statistics(&s.tree);
        let hist = histogram(&p.tree, -1.5, 1.5, 16).unwrap();
        (s, p, band, pruned, stats, hist)
    };
    let one = with_threads(1, run);
    let two = with_threads(2, run);
    assert!(one.0.tree == two.0.tree && one.1.tree == two.1.tree);
    assert!(one.2 == two.2 && one.3 == two.3);
    assert_eq!(one.4, two.4);
    assert_eq!(one.5, two.5);
    assert!(
        one.2 == one.0.tree,
        "flood fill of the band rebuilds the sphere"
    );
}

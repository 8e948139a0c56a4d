//! The level-set and two-grid subcommands of the `oxvdb` binary, run as a user runs
//! them: `sphere`, `platonic`, `flood-fill`, `prune`, `csg` and `topology`. Each test
//! writes its inputs with the crate's writer, runs the built binary, reads the output
//! back with the crate's reader and compares it with what the engine computes from the
//! same inputs (tree equality: topology, values, tiles), plus the name, transform and
//! metadata the subcommand must keep; then the bad inputs: non-zero exit and a message
//! on stderr that names the problem.

use std::path::{Path, PathBuf};

use oxvdb::io::{AnyGrid, GridRef, MetaMap, MetaValue, VdbReader};
use oxvdb::math::finite_difference::BiasedScheme;
use oxvdb::math::{Coord, Transform};
use oxvdb::tools::{
    CsgOp, LevelSetTracker, TrackerOptions, csg, level_set_platonic, level_set_sphere,
    narrow_band_sphere, prune_level_set, signed_flood_fill, topology_difference,
    topology_intersection, topology_union,
};
use oxvdb::tree::{Grid, Leaf, ValueWrite};

mod cli_common;
use cli_common::{fails, file_meta, ok, oxvdb, read_f32, s, write_grids};

/// A fresh scratch directory for one test.
fn scratch(test: &str) -> PathBuf {
    cli_common::scratch("tools", test)
}

/// Writes the test's input grids.
fn write<'a>(path: &Path, grid: impl Into<GridRef<'a>>, file_meta: MetaMap) {
    write_grids(path, &[grid.into()], file_meta)
}

fn tag(g: &Grid<f32>) -> Option<&MetaValue> {
    g.metadata.get("tag")
}

#[test]
fn sphere_writes_the_engines_level_set() {
    let dir = scratch("sphere");
    let out = dir.join("ball.vdb");
    ok(oxvdb(&[
        "sphere",
        s(&out),
        "--radius",
        "5",
        "--center",
        "1,-2,3",
        "--voxel-size",
        "0.5",
        "--half-width",
        "2",
        "--name",
        "ball",
    ]));
    let (g, _) = read_f32(&out);
    let want = level_set_sphere::<f32>(5.0, [1.0, -2.0, 3.0], 0.5, 2.0).unwrap();
    assert!(g.tree == want.tree, "the file holds the engine's sphere");
    assert!(g.tree.active_voxel_count() > 0);
    assert_eq!(g.name, "ball");
    assert_eq!(g.transform, Transform::from_voxel_size(0.5).unwrap());
    assert_eq!(g.metadata.get_str("class"), Some("level set"));
    // Background half width * voxel size outside, its negative at the centre (2,-4,6).
    assert_eq!(g.tree.background(), 1.0);
    assert_eq!(g.tree.probe_value(Coord::new(2, -4, 6)), (-1.0, false));
    assert_eq!(g.tree.probe_value(Coord::new(40, 0, 0)), (1.0, false));

    // The defaults: voxel size 1, half width 3, centre 0, name "sphere".
    ok(oxvdb(&["sphere", s(&out), "--radius", "4"]));
    let (g, _) = read_f32(&out);
    assert!(
        g.tree
            == level_set_sphere::<f32>(4.0, [0.0; 3], 1.0, 3.0)
                .unwrap()
                .tree
    );
    assert_eq!((g.name.as_str(), g.tree.background()), ("sphere", 3.0));

    fails(oxvdb(&["sphere", s(&out), "--radius", "-2"]), &["radius"]);
    fails(oxvdb(&["sphere", s(&out)]), &["--radius"]);
    fails(
        oxvdb(&["sphere", s(&out), "--radius", "3", "--center", "1,2"]),
        &["X,Y,Z"],
    );
    fails(
        oxvdb(&["sphere", s(&dir.join("no/such/dir/x.vdb")), "--radius", "3"]),
        &["no/such/dir"],
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn platonic_writes_each_solid() {
    let dir = scratch("platonic");
    let out = dir.join("solid.vdb");
    let solids = [
        (4, "tetrahedron"),
        (6, "cube"),
        (8, "octahedron"),
        (12, "dodecahedron"),
        (20, "icosahedron"),
    ];
    for (faces, name) in solids {
        ok(oxvdb(&[
            "platonic",
            s(&out),
            "--faces",
            &faces.to_string(),
            "--scale",
            "3",
            "--center",
            "-1,0.5,2",
            "--voxel-size",
            "0.25",
        ]));
        let (g, _) = read_f32(&out);
        let want = level_set_platonic::<f32>(faces, 3.0, [-1.0, 0.5, 2.0], 0.25, 3.0).unwrap();
        assert!(g.tree == want.tree, "{name}: the engine's solid");
        assert!(g.tree.active_voxel_count() > 0, "{name}");
        assert_eq!(g.name, name);
        assert_eq!(g.transform, Transform::from_voxel_size(0.25).unwrap());
        assert_eq!(g.metadata.get_str("class"), Some("level set"));
        // Inside at the centre (index (-4, 2, 8)), outside far away.
        assert!(g.tree.get_value(Coord::new(-4, 2, 8)) < 0.0, "{name}");
        assert_eq!(g.tree.get_value(Coord::new(400, 0, 0)), 0.75, "{name}");
    }
    ok(oxvdb(&[
        "platonic",
        s(&out),
        "--faces",
        "6",
        "--name",
        "box",
    ]));
    assert_eq!(read_f32(&out).0.name, "box");

    fails(
        oxvdb(&["platonic", s(&out), "--faces", "5"]),
        &["5", "--faces"],
    );
    fails(oxvdb(&["platonic", s(&out)]), &["--faces"]);
    fails(
        oxvdb(&["platonic", s(&out), "--faces", "8", "--scale", "0"]),
        &["scale"],
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn flood_fill_signs_the_inside() {
    let dir = scratch("flood");
    let (input, out) = (dir.join("band.vdb"), dir.join("filled.vdb"));
    // An unsigned band (inside +background) with a name, transform and metadata.
    let mut grid = Grid::<f32>::new(3.0);
    grid.tree = narrow_band_sphere(10.0, 3.0);
    grid.name = "band".into();
    grid.transform = Transform::from_voxel_size(0.5).unwrap();
    grid.metadata.insert("tag", MetaValue::Int64(7));
    write(&input, &grid, file_meta());
    assert_eq!(grid.tree.get_value(Coord::new(0, 0, 0)), 3.0);

    ok(oxvdb(&["flood-fill", s(&input), s(&out)]));
    let (g, meta) = read_f32(&out);
    let mut want = grid.tree.clone();
    signed_flood_fill(&mut want);
    assert!(g.tree == want, "the engine's flood fill");
    assert_eq!(g.tree.active_voxel_count(), grid.tree.active_voxel_count());
    assert_eq!(g.tree.probe_value(Coord::new(0, 0, 0)), (-3.0, false));
    assert_eq!(g.tree.probe_value(Coord::new(0, 0, 30)), (3.0, false));
    assert_eq!((g.name.as_str(), g.transform), ("band", grid.transform));
    assert_eq!(tag(&g), Some(&MetaValue::Int64(7)));
    assert_eq!(meta.get_str("creator"), Some("cli test"));

    fails(
        oxvdb(&["flood-fill", s(&dir.join("missing.vdb")), s(&out)]),
        &["missing.vdb"],
    );
    let ints = dir.join("ints.vdb");
    let mut g = Grid::<i32>::new(0);
    g.tree.set_value(Coord::new(1, 2, 3), 4);
    write(&ints, &g, MetaMap::new());
    fails(
        oxvdb(&["flood-fill", s(&ints), s(&out)]),
        &["ints.vdb", "float or double"],
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn prune_level_sets_and_constant_nodes() {
    let dir = scratch("prune");
    let (input, out) = (dir.join("in.vdb"), dir.join("out.vdb"));
    // A sphere plus two all-inactive leaves that are not constant (so the tolerance
    // prune keeps them), one inside, one outside: the level-set prune makes them
    // -background and +background tiles again.
    let mut ball = level_set_sphere::<f32>(8.0, [0.0; 3], 0.5, 3.0).unwrap();
    ball.name = "ball".into();
    ball.metadata.insert("tag", MetaValue::Int64(1));
    let leaves = ball.tree.leaf_count();
    ball.tree.set_value_off_to(Coord::new(1, 1, 1), -1.0);
    ball.tree.set_value_off_to(Coord::new(200, 0, 0), 1.0);
    assert_eq!(ball.tree.leaf_count(), leaves + 2);
    write(&input, &ball, file_meta());

    ok(oxvdb(&["prune", s(&input), s(&out)]));
    let (g, meta) = read_f32(&out);
    let mut want = ball.tree.clone();
    want.prune(0.0);
    prune_level_set(&mut want).unwrap();
    assert!(g.tree == want, "the engine's prune and level-set prune");
    assert_eq!(g.tree.leaf_count(), leaves);
    assert_eq!(g.tree.probe_value(Coord::new(1, 1, 1)), (-1.5, false));
    assert_eq!(g.tree.probe_value(Coord::new(200, 0, 0)), (1.5, false));
    assert_eq!((g.name.as_str(), g.transform), ("ball", ball.transform));
    assert_eq!(tag(&g), Some(&MetaValue::Int64(1)));
    assert_eq!(meta.get_str("creator"), Some("cli test"));

    // An int grid: a leaf of 7s and 8s becomes one active tile with --tolerance 1,
    // stays a leaf with the default tolerance 0.
    let mut ints = Grid::<i32>::new(0);
    ints.name = "ints".into();
    for i in 0..512 {
        let c = Coord::new(i & 7, (i >> 3) & 7, i >> 6);
        ints.tree.set_value(c, 7 + (i % 2));
    }
    ints.tree.set_value(Coord::new(100, 3, 3), 9);
    write(&input, &ints, MetaMap::new());
    let read_i32 = |p: &Path| VdbReader::open(p).unwrap().read_grid_as::<i32>(0).unwrap();
    ok(oxvdb(&["prune", s(&input), s(&out)]));
    assert!(
        read_i32(&out).tree == ints.tree,
        "nothing within tolerance 0"
    );
    ok(oxvdb(&["prune", s(&input), s(&out), "--tolerance", "1"]));
    let g = read_i32(&out);
    let mut want = ints.tree.clone();
    want.prune(1);
    assert!(g.tree == want, "the engine's prune with tolerance 1");
    assert_eq!((g.tree.leaf_count(), g.tree.active_voxel_count()), (1, 513));
    assert_eq!(g.name, "ints");

    fails(
        oxvdb(&["prune", s(&input), s(&out), "--tolerance=-1"]),
        &["--tolerance"],
    );
    fails(
        oxvdb(&["prune", s(&dir.join("missing.vdb")), s(&out)]),
        &["missing.vdb"],
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn csg_of_two_level_sets() {
    let dir = scratch("csg");
    let (pa, pb, out) = (dir.join("a.vdb"), dir.join("b.vdb"), dir.join("out.vdb"));
    // Two overlapping spheres of radius 4 (8 voxels), centres 3 apart in x.
    let mut a = level_set_sphere::<f32>(4.0, [0.0; 3], 0.5, 3.0).unwrap();
    a.name = "a".into();
    a.metadata.insert("tag", MetaValue::Int64(2));
    let b = level_set_sphere::<f32>(4.0, [3.0, 0.0, 0.0], 0.5, 3.0).unwrap();
    write(&pa, &a, file_meta());
    write(&pb, &b, MetaMap::new());
    // Index points: only in a (-6,0,0), in both (3,0,0), only in b (12,0,0).
    let (only_a, both, only_b) = (
        Coord::new(-6, 0, 0),
        Coord::new(3, 0, 0),
        Coord::new(12, 0, 0),
    );
    let cases = [
        ("union", CsgOp::Union, [true, true, true]),
        ("intersection", CsgOp::Intersection, [false, true, false]),
        ("difference", CsgOp::Difference, [true, false, false]),
    ];
    for (word, op, inside) in cases {
        ok(oxvdb(&["csg", word, s(&pa), s(&pb), s(&out)]));
        let (g, meta) = read_f32(&out);
        let mut want = a.tree.clone();
        csg(&mut want, b.tree.clone(), op).unwrap();
        assert!(g.tree == want, "{word}: the engine's CSG");
        assert!(g.tree.active_voxel_count() > 0, "{word}");
        for (c, inside) in [only_a, both, only_b].into_iter().zip(inside) {
            assert_eq!(g.tree.get_value(c) < 0.0, inside, "{word} at {c:?}");
        }
        assert_eq!((g.name.as_str(), g.transform), ("a", a.transform), "{word}");
        assert_eq!(tag(&g), Some(&MetaValue::Int64(2)), "{word}");
        assert_eq!(g.metadata.get_str("class"), Some("level set"), "{word}");
        assert_eq!(meta.get_str("creator"), Some("cli test"), "{word}");
    }

    // Bad input: mismatched voxel sizes, another value type, a missing file, a grid
    // that is no level set, an unknown operation.
    let fine = dir.join("fine.vdb");
    write(
        &fine,
        &level_set_sphere::<f32>(4.0, [0.0; 3], 0.25, 3.0).unwrap(),
        MetaMap::new(),
    );
    fails(
        oxvdb(&["csg", "union", s(&pa), s(&fine), s(&out)]),
        &["voxel sizes differ", "fine.vdb"],
    );
    let ints = dir.join("ints.vdb");
    let mut g = Grid::<i32>::new(3);
    g.transform = a.transform;
    g.tree.set_value(Coord::new(0, 0, 0), 1);
    write(&ints, &g, MetaMap::new());
    fails(
        oxvdb(&["csg", "intersection", s(&pa), s(&ints), s(&out)]),
        &["two float or two double", "ints.vdb", "int32"],
    );
    fails(
        oxvdb(&["csg", "union", s(&pa), s(&dir.join("missing.vdb")), s(&out)]),
        &["missing.vdb"],
    );
    let inverted = dir.join("inverted.vdb");
    let mut neg = Grid::<f32>::new(-1.5);
    neg.transform = a.transform;
    neg.tree.set_value(Coord::new(0, 0, 0), 0.5);
    write(&inverted, &neg, MetaMap::new());
    fails(
        oxvdb(&["csg", "difference", s(&pa), s(&inverted), s(&out)]),
        &["inverted.vdb", "not a level set"],
    );
    fails(oxvdb(&["csg", "xor", s(&pa), s(&pb), s(&out)]), &["xor"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn topology_between_value_types() {
    let dir = scratch("topology");
    let (pa, pb, out) = (dir.join("a.vdb"), dir.join("b.vdb"), dir.join("out.vdb"));
    // a: int32, active on x in 0..16 at y = z = 0 (two leaves); b: a float sphere.
    let mut a = Grid::<i32>::new(-1);
    a.name = "ints".into();
    a.transform = Transform::from_voxel_size(2.0).unwrap();
    a.metadata.insert("tag", MetaValue::Int64(3));
    for x in 0..16 {
        a.tree.set_value(Coord::new(x, 0, 0), x + 100);
    }
    let b = level_set_sphere::<f32>(5.0, [0.0; 3], 1.0, 3.0).unwrap();
    write(&pa, &a, file_meta());
    write(&pb, &b, MetaMap::new());
    // The band of b crosses the row at |x| in 3..=7: the row keeps 8..16 outside b.
    let band_on_row = (0..16)
        .filter(|&x| b.tree.probe_value(Coord::new(x, 0, 0)).1)
        .count() as u64;
    assert!(band_on_row > 0 && band_on_row < 16);
    let cases = [("union", 0), ("intersection", 1), ("difference", 2)];
    for (word, op) in cases {
        ok(oxvdb(&["topology", word, s(&pa), s(&pb), s(&out)]));
        let mut r = VdbReader::open(&out).unwrap();
        let meta = r.metadata().clone();
        let g = match r.read_grid(0).unwrap() {
            AnyGrid::Int32(g) => g,
            other => panic!("{word}: the value type changed: {}", other.value_type()),
        };
        let mut want = a.tree.clone();
        match op {
            0 => topology_union(&mut want, &b.tree),
            1 => topology_intersection(&mut want, &b.tree),
            _ => topology_difference(&mut want, &b.tree),
        }
        assert!(g.tree == want, "{word}: the engine's topology boolean");
        let n = g.tree.active_voxel_count();
        match op {
            0 => assert_eq!(n, 16 + b.tree.active_voxel_count() - band_on_row, "{word}"),
            1 => assert_eq!(n, band_on_row, "{word}"),
            _ => assert_eq!(n, 16 - band_on_row, "{word}"),
        }
        // Values are a's where a held them.
        assert_eq!(g.tree.get_value(Coord::new(5, 0, 0)), 105, "{word}");
        assert_eq!(
            (g.name.as_str(), g.transform),
            ("ints", a.transform),
            "{word}"
        );
        assert_eq!(g.metadata.get("tag"), Some(&MetaValue::Int64(3)), "{word}");
        assert_eq!(meta.get_str("creator"), Some("cli test"), "{word}");
    }

    fails(
        oxvdb(&[
            "topology",
            "union",
            s(&dir.join("missing.vdb")),
            s(&pb),
            s(&out),
        ]),
        &["missing.vdb"],
    );
    let not_vdb = dir.join("text.vdb");
    std::fs::write(&not_vdb, "not a vdb file").unwrap();
    fails(
        oxvdb(&["topology", "difference", s(&pa), s(&not_vdb), s(&out)]),
        &["text.vdb"],
    );
    fails(
        oxvdb(&["topology", "xor", s(&pa), s(&pb), s(&out)]),
        &["xor"],
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn renormalize_makes_a_distance_field_again() {
    let dir = scratch("renormalize");
    let (input, out) = (dir.join("stretched.vdb"), dir.join("sdf.vdb"));
    // A sphere whose values are 1.5 times the distance: the same surface, not a
    // distance field.
    let mut grid = level_set_sphere::<f32>(6.0, [0.0; 3], 0.5, 3.0).unwrap();
    grid.name = "ball".into();
    grid.tree.leaves_mut().for_each(|leaf| {
        for i in 0..512 {
            if leaf.value_mask().is_on(i) {
                leaf.set_value_at(i, leaf.value_at(i) * 1.5);
            }
        }
    });
    write(&input, &grid, file_meta());

    for (scheme, subcell) in [("hjweno5", false), ("first", false), ("weno5", true)] {
        let mut args = vec![
            "renormalize",
            s(&input),
            s(&out),
            "--iterations",
            "6",
            "--scheme",
            scheme,
        ];
        if subcell {
            args.push("--subcell");
        }
        ok(oxvdb(&args));
        let (g, meta) = read_f32(&out);
        let mut want = grid.clone();
        let options = TrackerOptions {
            spatial: match scheme {
                "first" => BiasedScheme::First,
                "weno5" => BiasedScheme::Weno5,
                _ => BiasedScheme::HjWeno5,
            },
            iterations: 6,
            subcell,
            ..TrackerOptions::default()
        };
        let mut tracker = LevelSetTracker::new(&mut want, options).unwrap();
        tracker.normalize();
        tracker.prune();
        assert!(
            g.tree == want.tree,
            "{scheme}: the engine's renormalization"
        );
        assert_eq!(
            (g.name.as_str(), meta.get_str("creator")),
            ("ball", Some("cli test"))
        );
        // Near the surface the values are distances again (within a fifth of a voxel,
        // first order included).
        for v in g.tree.iter_value_on().filter(|v| v.value.abs() < 0.5) {
            let c = v.coord;
            let d = 0.5 * ((c.x * c.x + c.y * c.y + c.z * c.z) as f64).sqrt() - 6.0;
            assert!(
                (v.value as f64 - d).abs() < 0.1,
                "{scheme} at {c}: {} vs {d}",
                v.value
            );
        }
    }

    fails(
        oxvdb(&["renormalize", s(&dir.join("missing.vdb")), s(&out)]),
        &["missing.vdb"],
    );
    fails(
        oxvdb(&["renormalize", s(&input), s(&out), "--scheme", "sixth"]),
        &["sixth"],
    );
    fails(
        oxvdb(&["renormalize", s(&input), s(&out), "--iterations", "x"]),
        &["x"],
    );
    let mut fog = grid.clone();
    fog.metadata.insert("class", "fog volume".to_owned());
    let fog_path = dir.join("fog.vdb");
    write(&fog_path, &fog, MetaMap::new());
    fails(
        oxvdb(&["renormalize", s(&fog_path), s(&out)]),
        &["fog.vdb", "level set"],
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `oxvdb dump f | head` and `oxvdb print f | head`: a reader that leaves early ends the
/// run quietly and successfully, as it does a C tool's, never with a panic. Both outputs
/// of a file of 2000 grids are larger than a pipe holds, so the writes meet the closed
/// pipe.
#[test]
fn dump_and_print_end_quietly_when_the_reader_leaves() {
    use std::io::Read;
    use std::process::{Command, Stdio};
    let dir = scratch("pipe");
    let many = dir.join("many.vdb");
    let grids: Vec<Grid<f32>> = (0..2000)
        .map(|i| {
            let mut g = Grid::new(0.0f32);
            g.name = format!("grid{i}");
            g
        })
        .collect();
    let refs: Vec<GridRef<'_>> = grids.iter().map(GridRef::from).collect();
    write_grids(&many, &refs, file_meta());
    for command in ["dump", "print"] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_oxvdb"))
            .args([command, s(&many)])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut first = [0u8; 16];
        child.stdout.take().unwrap().read_exact(&mut first).unwrap();
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{command}: {:?}: {err}", out.status);
        assert!(!err.contains("panicked"), "{command}: {err}");
    }
}

//! `oxvdb filter` and `oxvdb offset`, run as a user runs them: each test writes a level
//! set with the crate's writer, runs the built binary with the syntax of issue 17, reads
//! the output back and compares it with what the engine's `LevelSetFilter` computes from
//! the same input (tree equality), plus the name and file metadata; then the bad
//! inputs: non-zero exit and a message on stderr that names the problem.

use std::path::{Path, PathBuf};

use oxvdb::math::Coord;
use oxvdb::tools::{LevelSetFilter, TrackerOptions, level_set_sphere};
use oxvdb::tree::{Grid, Leaf, Node};

mod cli_common;
use cli_common::{fails, file_meta, ok, oxvdb, read_f32, s, write_grids};

/// A fresh scratch directory for one test.
fn scratch(test: &str) -> PathBuf {
    cli_common::scratch("filter", test)
}

/// Writes the test's input grids.
fn write(path: &Path, grid: &Grid<f32>) {
    write_grids(path, &[grid.into()], file_meta())
}

/// A sphere of radius 5 (voxel 0.5) with a deterministic bump on every active value.
fn noisy() -> Grid<f32> {
    let mut g = level_set_sphere::<f32>(5.0, [0.0; 3], 0.5, 3.0).unwrap();
    g.name = "ball".into();
    g.tree.leaves_mut().for_each(|leaf| {
        let o = leaf.origin();
        for i in 0..512 {
            if leaf.value_mask().is_on(i) {
                let x = o.x + (i / 64) as i32;
                let bump = 0.1 * (0.9f32 * x as f32).sin();
                leaf.set_value_at(i, leaf.value_at(i) + bump);
            }
        }
    });
    g
}

#[test]
fn filter_runs_each_level_set_filter() {
    let dir = scratch("filter");
    let (input, out) = (dir.join("noisy.vdb"), dir.join("smooth.vdb"));
    let grid = noisy();
    write(&input, &grid);
    type Op = fn(&mut LevelSetFilter<'_, f32>);
    let cases: [(&[&str], Op); 6] = [
        (&["--op", "mean"], |f| f.mean(1).unwrap()),
        (
            &["--op", "mean", "--width", "2", "--iterations", "2"],
            |f| {
                f.mean(2).unwrap();
                f.mean(2).unwrap();
            },
        ),
        (&["--op", "median", "--width", "1"], |f| {
            f.median(1).unwrap()
        }),
        (&["--op", "gaussian"], |f| f.gaussian(1).unwrap()),
        (&["--op", "laplacian", "--iterations", "3"], |f| {
            for _ in 0..3 {
                f.laplacian();
            }
        }),
        (&["--op", "mean-curvature"], |f| f.mean_curvature()),
    ];
    for (flags, op) in cases {
        let mut args = vec!["filter", s(&input), s(&out)];
        args.extend_from_slice(flags);
        ok(oxvdb(&args));
        let (g, meta) = read_f32(&out);
        let mut want = grid.clone();
        op(&mut LevelSetFilter::new(&mut want, TrackerOptions::default()).unwrap());
        assert!(g.tree == want.tree, "{flags:?}: the engine's filter");
        assert!(g.tree != grid.tree, "{flags:?}: changed something");
        assert_eq!(
            (g.name.as_str(), meta.get_str("creator")),
            ("ball", Some("cli test"))
        );
    }
}

#[test]
fn offset_grows_the_solid_for_a_positive_distance() {
    let dir = scratch("offset");
    let (input, out) = (dir.join("ball.vdb"), dir.join("moved.vdb"));
    let grid = level_set_sphere::<f32>(5.0, [0.0; 3], 0.5, 3.0).unwrap();
    write(&input, &grid);
    for d in ["1", "-0.6"] {
        ok(oxvdb(&["offset", s(&input), s(&out), "--distance", d]));
        let (g, _) = read_f32(&out);
        let mut want = grid.clone();
        let dist: f32 = d.parse().unwrap();
        LevelSetFilter::new(&mut want, TrackerOptions::default())
            .unwrap()
            .offset(-dist)
            .unwrap();
        assert!(
            g.tree == want.tree,
            "--distance {d}: the engine's offset, negated"
        );
        // The surface on the x axis is at 5 + d world units (index (5 + d) / 0.5).
        let x = ((5.0 + dist) / 0.5).round() as i32;
        let v = g.tree.get_value(Coord::new(x, 0, 0));
        let want = x as f32 * 0.5 - (5.0 + dist);
        assert!(
            (v - want).abs() < 0.05,
            "--distance {d}: phi {v} at x = {x}, not {want}"
        );
    }
    let help = ok(oxvdb(&["offset", "--help"]));
    assert!(
        help.contains("positive grows the solid") && help.contains("opposite of OpenVDB"),
        "{help}"
    );
}

#[test]
fn bad_inputs_fail_with_a_message() {
    let dir = scratch("bad");
    let (input, out) = (dir.join("ball.vdb"), dir.join("out.vdb"));
    let mut grid = level_set_sphere::<f32>(3.0, [0.0; 3], 0.5, 3.0).unwrap();
    write(&input, &grid);
    let (i, o) = (s(&input), s(&out));
    fails(
        oxvdb(&["filter", i, o, "--op", "mean", "--width", "0"]),
        &["--width", "at least 1"],
    );
    fails(
        oxvdb(&["filter", i, o, "--op", "laplacian", "--width", "2"]),
        &["--width applies"],
    );
    fails(
        oxvdb(&["filter", i, o, "--op", "mean", "--iterations", "0"]),
        &["--iterations"],
    );
    fails(oxvdb(&["filter", i, o, "--op", "blur"]), &["blur"]);
    fails(
        oxvdb(&["offset", i, o, "--distance", "1e9"]),
        &["--distance", "at most"],
    );
    fails(
        oxvdb(&["filter", s(&dir.join("missing.vdb")), o, "--op", "mean"]),
        &["missing.vdb"],
    );
    grid.metadata.insert("class", "fog volume".to_owned());
    write(&input, &grid);
    fails(oxvdb(&["offset", i, o, "--distance", "1"]), &["level set"]);
    assert!(!out.exists(), "nothing written on failure");
}

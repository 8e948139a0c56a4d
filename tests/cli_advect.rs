//! `oxvdb advect IN OUT --velocity VEL.vdb [--velocity-grid NAME] --time T [--scheme
//! rk1|rk2|rk3]`, run as a user runs it: the inputs written with the crate's writer, the
//! output read back and compared with what the engine computes from the same inputs
//! (tree equality), then the bad inputs: non-zero exit and a message naming the problem.

use std::path::{Path, PathBuf};

use glam::Vec3;
use oxvdb::io::{GridRef, MetaMap, VdbReader};
use oxvdb::math::{Coord, Transform};
use oxvdb::tools::velocity_field::GridField;
use oxvdb::tools::{AdvectionOptions, LevelSetAdvection, TemporalScheme, level_set_sphere};
use oxvdb::tree::{Grid, ValueWrite};

mod cli_common;
use cli_common::{fails, ok, oxvdb, s, write_grids};

/// A fresh scratch directory for one test.
fn scratch(test: &str) -> PathBuf {
    cli_common::scratch("advect", test)
}

/// Writes the test's input grids.
fn write(path: &Path, grids: Vec<GridRef<'_>>) {
    write_grids(path, &grids, MetaMap::new())
}

/// A constant vec3 grid over the box around the sphere, voxel 0.5.
fn constant(name: &str, v: Vec3) -> Grid<Vec3> {
    let mut g = Grid::<Vec3>::new(Vec3::ZERO);
    g.name = name.into();
    g.transform = Transform::from_voxel_size(0.5).unwrap();
    for x in -24..24 {
        for y in -24..24 {
            for z in -24..24 {
                g.tree.set_value(Coord::new(x, y, z), v);
            }
        }
    }
    g
}

#[test]
fn advect_moves_the_first_level_set_by_the_velocity_grid() {
    let dir = scratch("advect");
    let (input, vel, out) = (dir.join("in.vdb"), dir.join("vel.vdb"), dir.join("out.vdb"));
    let mut ball = level_set_sphere::<f32>(3.0, [0.0; 3], 0.25, 3.0).unwrap();
    ball.name = "ball".into();
    // A float grid that is no level set comes first: advect skips it.
    let mut fog = Grid::<f32>::new(0.0);
    fog.name = "fog".into();
    fog.tree.set_value(Coord::new(1, 2, 3), 0.5);
    write(&input, vec![(&fog).into(), (&ball).into()]);
    let mut density = Grid::<f32>::new(0.0);
    density.name = "density".into();
    let (v1, v2) = (
        constant("v1", Vec3::new(1.0, 0.0, 0.0)),
        constant("v2", Vec3::new(0.0, 0.5, 0.25)),
    );
    write(&vel, vec![(&density).into(), (&v1).into(), (&v2).into()]);

    let want = |field: &Grid<Vec3>, time: f32, temporal| {
        let mut g = ball.clone();
        let options = AdvectionOptions {
            temporal,
            ..AdvectionOptions::default()
        };
        let steps = LevelSetAdvection::new(&mut g, GridField::new(field), options)
            .unwrap()
            .advect(0.0, time)
            .unwrap();
        assert!(steps > 1);
        g
    };
    let read = |path: &Path| {
        VdbReader::open(path)
            .unwrap()
            .read_grid_as::<f32>(0)
            .unwrap()
    };

    // Defaults: the first vec3 grid, TVD-RK2.
    ok(oxvdb(&[
        "advect",
        s(&input),
        s(&out),
        "--velocity",
        s(&vel),
        "--time",
        "1.5",
    ]));
    let g = read(&out);
    assert_eq!(g.name, "ball");
    assert!(g.tree == want(&v1, 1.5, TemporalScheme::Rk2).tree);
    assert!(g.tree != ball.tree, "the surface moved");

    // A named grid, another scheme, backward in time.
    for (scheme, temporal) in [("rk1", TemporalScheme::Rk1), ("rk3", TemporalScheme::Rk3)] {
        ok(oxvdb(&[
            "advect",
            s(&input),
            s(&out),
            "--velocity",
            s(&vel),
            "--velocity-grid",
            "v2",
            "--time",
            "-1",
            "--scheme",
            scheme,
        ]));
        assert!(
            read(&out).tree == want(&v2, -1.0, temporal).tree,
            "{scheme}"
        );
    }
}

#[test]
fn advect_reports_bad_inputs() {
    let dir = scratch("advect-errors");
    let (input, vel, out) = (dir.join("in.vdb"), dir.join("vel.vdb"), dir.join("out.vdb"));
    let ball = level_set_sphere::<f32>(3.0, [0.0; 3], 0.5, 3.0).unwrap();
    write(&input, vec![(&ball).into()]);
    let mut density = Grid::<f32>::new(0.0);
    density.name = "density".into();
    write(&vel, vec![(&density).into()]);
    let run = |args: &[&str]| {
        let mut all = vec!["advect", s(&input), s(&out), "--velocity", s(&vel)];
        all.extend_from_slice(args);
        oxvdb(&all)
    };
    fails(run(&["--time", "1"]), &["no vec3 grid"]);
    fails(
        run(&["--time", "1", "--velocity-grid", "density"]),
        &["\"density\" is not a vec3 grid"],
    );
    fails(
        run(&["--time", "1", "--velocity-grid", "wind"]),
        &["no grid named \"wind\"", "density"],
    );
    fails(run(&["--time", "NaN"]), &["must be a finite number"]);
    fails(run(&["--time", "1", "--scheme", "rk4"]), &["rk4"]);
    fails(run(&[]), &["--time"]);
    // A file without a level set.
    write(&input, vec![(&density).into()]);
    fails(
        run(&["--time", "1"]),
        &["no float or double level-set grid"],
    );
}

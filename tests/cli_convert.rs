//! The conversion subcommands of the `oxvdb` binary, run as a user runs them: `to-fog`
//! and `resample`. Each test writes its input with the crate's writer, runs the built
//! binary, reads the output back and compares it with what the engine computes from the
//! same input (tree equality), plus the name and metadata the subcommand must keep; then
//! the bad inputs: non-zero exit and a message on stderr that names the problem.

use std::path::{Path, PathBuf};

use oxvdb::io::{GridRef, MetaMap};
use oxvdb::math::Transform;
use oxvdb::tools::{SamplerKind, level_set_sphere, resample_to_match, sdf_to_fog_volume};
use oxvdb::tree::{Grid, ValueWrite};

mod cli_common;
use cli_common::{fails, file_meta, ok, oxvdb, read_f32, s, write_grids};

/// A fresh scratch directory for one test.
fn scratch(test: &str) -> PathBuf {
    cli_common::scratch("convert", test)
}

/// Writes the test's input grids.
fn write<'a>(path: &Path, grid: impl Into<GridRef<'a>>, file_meta: MetaMap) {
    write_grids(path, &[grid.into()], file_meta)
}

#[test]
fn to_fog_writes_the_engines_fog_volume() {
    let dir = scratch("to-fog");
    let (input, out) = (dir.join("ball.vdb"), dir.join("fog.vdb"));
    let mut grid = level_set_sphere::<f32>(8.0, [0.5, -1.0, 0.25], 0.25, 3.0).unwrap();
    grid.name = "ball".into();
    write(&input, &grid, file_meta());

    ok(oxvdb(&["to-fog", s(&input), s(&out)]));
    let (g, meta) = read_f32(&out);
    let mut want = grid.clone();
    sdf_to_fog_volume(&mut want, f32::MAX);
    assert!(g.tree == want.tree, "the engine's fog volume");
    assert_eq!(g.metadata.get_str("class"), Some("fog volume"));
    assert_eq!(
        (g.name.as_str(), meta.get_str("creator")),
        ("ball", Some("cli test"))
    );
    // 0 outside, 1 deep inside, a ramp in between.
    let max = g.tree.iter_value_on().map(|v| v.value).fold(0.0, f32::max);
    assert_eq!(max, 1.0);
    assert_eq!(g.tree.background(), 0.0);

    fails(
        oxvdb(&["to-fog", s(&dir.join("missing.vdb")), s(&out)]),
        &["missing.vdb"],
    );
    let mut fog = grid.clone();
    fog.metadata.insert("class", "fog volume".to_owned());
    let fog_path = dir.join("already-fog.vdb");
    write(&fog_path, &fog, MetaMap::new());
    fails(
        oxvdb(&["to-fog", s(&fog_path), s(&out)]),
        &["already-fog.vdb", "not a level set"],
    );
    let mut ints = Grid::<i32>::new(0);
    ints.tree.set_value(oxvdb::math::Coord::new(1, 2, 3), 4);
    let int_path = dir.join("ints.vdb");
    write(&int_path, &ints, MetaMap::new());
    fails(
        oxvdb(&["to-fog", s(&int_path), s(&out)]),
        &["ints.vdb", "float or double"],
    );
    fails(oxvdb(&["to-fog", s(&input)]), &["OUT"]);
}

#[test]
fn resample_writes_the_engines_resampled_grid() {
    let dir = scratch("resample");
    let (input, out) = (dir.join("ball.vdb"), dir.join("fine.vdb"));
    let mut grid = level_set_sphere::<f32>(4.0, [0.5, -1.0, 0.25], 0.5, 3.0).unwrap();
    grid.name = "ball".into();
    write(&input, &grid, file_meta());

    for (sampler, kind) in [
        (None, SamplerKind::Box),
        (Some("point"), SamplerKind::Point),
        (Some("box"), SamplerKind::Box),
        (Some("quadratic"), SamplerKind::Quadratic),
    ] {
        let mut args = vec!["resample", s(&input), s(&out), "--voxel-size", "0.25"];
        if let Some(name) = sampler {
            args.extend(["--sampler", name]);
        }
        ok(oxvdb(&args));
        let (g, meta) = read_f32(&out);
        let want =
            resample_to_match(&grid, Transform::from_voxel_size(0.25).unwrap(), kind).unwrap();
        assert!(g.tree == want.tree, "{sampler:?}: the engine's resampling");
        assert_eq!(g.transform.voxel_size().x, 0.25);
        assert_eq!(g.metadata.get_str("class"), Some("level set"));
        assert_eq!(
            (g.name.as_str(), meta.get_str("creator")),
            ("ball", Some("cli test"))
        );
    }

    fails(
        oxvdb(&["resample", s(&input), s(&out), "--voxel-size", "0"]),
        &["--voxel-size", "positive"],
    );
    fails(
        oxvdb(&[
            "resample",
            s(&input),
            s(&out),
            "--voxel-size",
            "0.5",
            "--sampler",
            "cubic",
        ]),
        &["cubic"],
    );
    fails(oxvdb(&["resample", s(&input), s(&out)]), &["--voxel-size"]);
    fails(
        oxvdb(&[
            "resample",
            s(&dir.join("missing.vdb")),
            s(&out),
            "--voxel-size",
            "1",
        ]),
        &["missing.vdb"],
    );
    let mut ints = Grid::<i32>::new(0);
    ints.tree.set_value(oxvdb::math::Coord::new(1, 2, 3), 4);
    let int_path = dir.join("ints.vdb");
    write(&int_path, &ints, MetaMap::new());
    fails(
        oxvdb(&["resample", s(&int_path), s(&out), "--voxel-size", "1"]),
        &["ints.vdb", "float or double"],
    );
}

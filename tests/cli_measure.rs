//! `oxvdb measure` run as a user runs it: its text and JSON output against the library's
//! `LevelSetMeasure` of the same grids (the same numbers, printed so that they read back
//! exactly), which grids it measures, and the bad inputs (non-zero exit and a one-line
//! message on stderr that names the problem).

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::Output;

use oxvdb::io::{GridRef, MetaMap};
use oxvdb::math::Coord;
use oxvdb::tools::{LevelSetMeasure, LevelSetMeasures, level_set_sphere};
use oxvdb::tree::{Grid, ValueWrite};
use serde_json::{Value, json};

mod cli_common;
use cli_common::{fails_one_line, ok, write_grids};

/// A fresh scratch directory for one test.
fn scratch(test: &str) -> PathBuf {
    cli_common::scratch("measure", test)
}

/// Runs `oxvdb measure` with `args`.
fn oxvdb<S: AsRef<OsStr>>(args: &[S]) -> Output {
    let mut all: Vec<&OsStr> = vec![OsStr::new("measure")];
    all.extend(args.iter().map(|a| a.as_ref()));
    cli_common::oxvdb(&all)
}

/// Writes the test's input grids.
fn write(path: &Path, grids: &[GridRef<'_>]) {
    write_grids(path, grids, MetaMap::new())
}

/// The test grids.
struct Grids {
    /// A float sphere, radius 6, voxel size 0.25, centre (1, 2, -3).
    ball: Grid<f32>,
    /// A double sphere, radius 9, voxel size 0.5.
    ball64: Grid<f64>,
    /// A float fog volume "density".
    fog: Grid<f32>,
    /// An int32 grid.
    ids: Grid<i32>,
    /// An empty float level set.
    nothing: Grid<f32>,
}

fn grids() -> Grids {
    let mut ball = level_set_sphere::<f32>(6.0, [1.0, 2.0, -3.0], 0.25, 3.0).unwrap();
    ball.name = "ball".into();
    let mut ball64 = level_set_sphere::<f64>(9.0, [0.0; 3], 0.5, 3.0).unwrap();
    ball64.name = "ball64".into();
    let mut fog = Grid::<f32>::new(0.0);
    fog.name = "density".into();
    fog.metadata.insert("class", "fog volume");
    fog.tree.set_value(Coord::new(1, 2, 3), 0.5);
    let mut ids = Grid::<i32>::new(0);
    ids.name = "ids".into();
    ids.tree.set_value(Coord::new(0, 0, 0), 7);
    let mut nothing = Grid::<f32>::new(0.75);
    nothing.name = "nothing".into();
    nothing.metadata.insert("class", "level set");
    Grids {
        ball,
        ball64,
        fog,
        ids,
        nothing,
    }
}

fn measures<T: oxvdb::tools::LevelSetValue>(g: &Grid<T>) -> LevelSetMeasures {
    LevelSetMeasure::new(g).unwrap().measures(true)
}

#[test]
fn json_and_text_give_the_library_measures() {
    let dir = scratch("output");
    let Grids {
        ball,
        ball64,
        fog,
        ids,
        ..
    } = grids();
    let file = dir.join("in.vdb");
    write(
        &file,
        &[
            (&fog).into(),
            (&ball).into(),
            (&ids).into(),
            (&ball64).into(),
        ],
    );
    let out = ok(oxvdb(&[file.as_os_str(), OsStr::new("--json")]));
    // The level sets only, in file order, keys in this order, each number printed as
    // serde_json prints the library's f64 (shortest round trip).
    let entry = |name: &str, m: LevelSetMeasures| {
        json!({
            "name": name,
            "area": m.area,
            "volume": m.volume,
            "average_mean_curvature": m.average_mean_curvature,
            "euler_characteristic": m.euler_characteristic,
            "genus": m.genus,
        })
    };
    let want =
        json!({"grids": [entry("ball", measures(&ball)), entry("ball64", measures(&ball64))]});
    assert_eq!(out, format!("{want}\n"));
    assert!(
        out.starts_with(r#"{"grids":[{"name":"ball","area":"#),
        "{out}"
    );
    let listed: Value = serde_json::from_str(&out).unwrap();
    let listed = listed["grids"].as_array().unwrap();
    for g in listed {
        assert_eq!(
            (g["euler_characteristic"].as_i64(), g["genus"].as_i64()),
            (Some(2), Some(0))
        );
    }
    // Radius 6: area 4 pi r^2 and mean curvature 1 / r in world units.
    let area = listed[0]["area"].as_f64().unwrap();
    assert!((area / (4.0 * std::f64::consts::PI * 36.0) - 1.0).abs() < 1e-3);

    let text = ok(oxvdb(&[
        file.as_os_str(),
        OsStr::new("--grid"),
        OsStr::new("ball64"),
    ]));
    let m = measures(&ball64);
    assert_eq!(
        text,
        format!(
            "ball64\n   area: {}\n   volume: {}\n   average mean curvature: {}\n   \
             Euler characteristic: 2\n   genus: 0\n",
            m.area, m.volume, m.average_mean_curvature
        )
    );
}

#[test]
fn bad_inputs_say_why() {
    let dir = scratch("bad");
    let Grids {
        ball,
        fog,
        ids,
        nothing,
        ..
    } = grids();
    let file = dir.join("in.vdb");
    write(
        &file,
        &[
            (&ball).into(),
            (&fog).into(),
            (&ids).into(),
            (&nothing).into(),
        ],
    );
    let missing = dir.join("missing.vdb");
    fails_one_line(oxvdb(&[missing.as_os_str()]), &["missing.vdb"]);
    let grid = |name: &str| oxvdb(&[file.as_os_str(), OsStr::new("--grid"), OsStr::new(name)]);
    fails_one_line(
        grid("nope"),
        &["no grid named \"nope\"", "ball, density, ids, nothing"],
    );
    fails_one_line(
        grid("density"),
        &["grid \"density\" is not a level set (class \"fog volume\")"],
    );
    fails_one_line(
        grid("ids"),
        &["grid \"ids\" holds int32, not float or double"],
    );
    fails_one_line(grid("nothing"), &["grid \"nothing\"", "the grid is empty"]);
    // Without --grid every level set is measured: the empty one fails the run.
    fails_one_line(oxvdb(&[file.as_os_str()]), &["the grid is empty"]);
    let no_level_set = dir.join("fog.vdb");
    write(&no_level_set, &[(&fog).into(), (&ids).into()]);
    fails_one_line(
        oxvdb(&[no_level_set.as_os_str(), OsStr::new("--json")]),
        &["fog.vdb", "no float or double level-set grid"],
    );
}

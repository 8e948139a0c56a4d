//! `oxvdb fog-to-sdf IN OUT [--isovalue X]`, run as a user runs it: the output must be
//! what the engine's fast sweeping computes from the same fog (tree equality), keep the
//! grid's name and the file's metadata, and be a level set; bad inputs exit non-zero
//! with a message on stderr that names the problem.

use std::path::{Path, PathBuf};

use oxvdb::io::{GridRef, VdbReader};
use oxvdb::math::Coord;
use oxvdb::tools::{SweepOptions, fog_to_sdf};
use oxvdb::tree::{Grid, ValueWrite};

mod cli_common;
use cli_common::{fails, file_meta, ok, oxvdb, s, write_grids};

/// A fresh scratch directory for one test.
fn scratch(test: &str) -> PathBuf {
    cli_common::scratch("sweep", test)
}

/// Writes the test's input grids.
fn write<'a>(path: &Path, grid: impl Into<GridRef<'a>>) {
    write_grids(path, &[grid.into()], file_meta())
}

/// A fog ball of radius `r`: 1 inside, a ramp to 0 over the last 3 voxels.
fn fog<T: oxvdb::tools::SweepValue>(r: f64) -> Grid<T> {
    let mut g = Grid::new(T::default());
    g.name = "smoke".into();
    g.metadata.insert("class", "fog volume".to_owned());
    let n = r.ceil() as i32 + 1;
    for x in -n..=n {
        for y in -n..=n {
            for z in -n..=n {
                let d = r - ((x * x + y * y + z * z) as f64).sqrt();
                if d > 0.0 {
                    g.tree
                        .set_value(Coord::new(x, y, z), T::from_f64((d / 3.0).min(1.0)));
                }
            }
        }
    }
    g
}

#[test]
fn fog_to_sdf_writes_the_engines_distance_field() {
    let dir = scratch("fog");
    let (input, out) = (dir.join("fog.vdb"), dir.join("sdf.vdb"));
    let grid = fog::<f32>(9.0);
    write(&input, &grid);
    for iso in [None, Some("0.3")] {
        let mut args = vec!["fog-to-sdf", s(&input), s(&out)];
        if let Some(x) = iso {
            args.extend(["--isovalue", x]);
        }
        ok(oxvdb(&args));
        let mut r = VdbReader::open(&out).unwrap();
        let g = r.read_grid_as::<f32>(0).unwrap();
        let level = iso.map_or(0.5, |x| x.parse().unwrap());
        let (want, _) = fog_to_sdf(&grid, level, SweepOptions::default()).unwrap();
        assert!(
            g.tree == want.tree,
            "isovalue {level}: the engine's fog_to_sdf"
        );
        assert_eq!(g.name, "smoke");
        assert_eq!(g.metadata.get_str("class"), Some("level set"));
        assert_eq!(r.metadata().get_str("creator"), Some("cli test"));
        // Inside negative, outside positive, the centre about r - 3 * (1 - level) deep.
        let centre = g.tree.get_value(Coord::new(0, 0, 0));
        let depth = 9.0 - 3.0 * (1.0 - level);
        assert!((centre + depth).abs() < 1.0, "centre {centre} vs -{depth}");
    }
    // Double grids too, with more iterations.
    let grid = fog::<f64>(7.0);
    write(&input, &grid);
    ok(oxvdb(&[
        "fog-to-sdf",
        s(&input),
        s(&out),
        "--iterations",
        "2",
    ]));
    let g = VdbReader::open(&out)
        .unwrap()
        .read_grid_as::<f64>(0)
        .unwrap();
    let options = SweepOptions {
        iterations: 2,
        ..SweepOptions::default()
    };
    assert!(g.tree == fog_to_sdf(&grid, 0.5, options).unwrap().0.tree);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn fog_to_sdf_refuses_bad_inputs() {
    let dir = scratch("errors");
    let (input, out) = (dir.join("fog.vdb"), dir.join("sdf.vdb"));
    write(&input, &fog::<f32>(5.0));
    fails(
        oxvdb(&["fog-to-sdf", s(&input), s(&out), "--isovalue", "2"]),
        &[
            "fog.vdb",
            "smoke",
            "no active voxel lies next to the isovalue",
        ],
    );
    fails(
        oxvdb(&["fog-to-sdf", s(&input), s(&out), "--iterations", "0"]),
        &["--iterations 0"],
    );
    fails(
        oxvdb(&["fog-to-sdf", s(&input), s(&out), "--isovalue", "x"]),
        &["--isovalue"],
    );
    let mut ints = Grid::new(0i32);
    ints.tree.set_value(Coord::new(1, 2, 3), 4);
    write(&input, &ints);
    fails(
        oxvdb(&["fog-to-sdf", s(&input), s(&out)]),
        &["needs a float or double grid", "int32"],
    );
    fails(
        oxvdb(&["fog-to-sdf", s(&dir.join("missing.vdb")), s(&out)]),
        &["missing.vdb"],
    );
    assert!(!out.exists(), "no output on failure");
    std::fs::remove_dir_all(&dir).unwrap();
}

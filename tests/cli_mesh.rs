//! `oxvdb from-mesh`, `oxvdb to-mesh` and `oxvdb from-particles`, run as the issue writes
//! them: each output must be what the engine computes from the same input (tree equality
//! for grids, the same polygons for meshes), and bad input must fail with one clear line.

use std::path::PathBuf;

use glam::Vec3;
use oxvdb::io::mesh::{read_mesh, write_mesh};
use oxvdb::math::Transform;
use oxvdb::tools::{
    MeshToVolumeOptions, Particles, ParticlesOptions, PolygonMesh, SignMode, Trails,
    VolumeToMeshOptions, level_set_sphere, mesh_to_volume, particles_to_level_set, volume_to_mesh,
};

mod cli_common;
use cli_common::{fails_one_line, file_meta, ok, oxvdb, read_f32, s, write_grids};

/// A fresh scratch directory for one test.
fn scratch(test: &str) -> PathBuf {
    cli_common::scratch("mesh", test)
}

/// A closed box of 6 quads, outward, from `lo` to `hi`.
fn cube(lo: f32, hi: f32) -> PolygonMesh {
    let p = |x: f32, y: f32, z: f32| Vec3::new(x, y, z);
    PolygonMesh {
        points: vec![
            p(lo, lo, lo),
            p(hi, lo, lo),
            p(hi, hi, lo),
            p(lo, hi, lo),
            p(lo, lo, hi),
            p(hi, lo, hi),
            p(hi, hi, hi),
            p(lo, hi, hi),
        ],
        triangles: vec![],
        quads: vec![
            [0, 3, 2, 1],
            [4, 5, 6, 7],
            [0, 1, 5, 4],
            [2, 3, 7, 6],
            [1, 2, 6, 5],
            [0, 4, 7, 3],
        ],
    }
}

#[test]
fn from_mesh_writes_the_engines_level_set() {
    let dir = scratch("from");
    let out = dir.join("ls.vdb");
    let mesh = cube(-1.0, 1.3);
    let xform = Transform::from_voxel_size(0.1).unwrap();
    for ext in ["obj", "ply"] {
        let input = dir.join(format!("cube.{ext}"));
        write_mesh(&input, &mesh).unwrap();
        ok(oxvdb(&[
            "from-mesh",
            s(&input),
            s(&out),
            "--voxel-size",
            "0.1",
        ]));
        let (g, _) = read_f32(&out);
        assert_eq!(g.name, "surface");
        let want = mesh_to_volume::<f32>(&mesh, &xform, &MeshToVolumeOptions::default())
            .unwrap()
            .grid;
        assert!(g.tree == want.tree, "{ext}");
        assert_eq!(g.metadata.get_str("class"), Some("level set"));
    }
    let input = dir.join("cube.obj");
    ok(oxvdb(&[
        "from-mesh",
        s(&input),
        s(&out),
        "--voxel-size",
        "0.1",
        "--half-width",
        "2",
        "--interior",
        "inf",
        "--sign",
        "winding",
        "--name",
        "box",
    ]));
    let (g, _) = read_f32(&out);
    assert_eq!(g.name, "box");
    let options = MeshToVolumeOptions {
        exterior_width: 2.0,
        interior_width: f32::INFINITY,
        sign: SignMode::Winding,
        ..Default::default()
    };
    let want = mesh_to_volume::<f32>(&mesh, &xform, &options).unwrap().grid;
    assert!(g.tree == want.tree);
    ok(oxvdb(&[
        "from-mesh",
        s(&input),
        s(&out),
        "--voxel-size",
        "0.1",
        "--exterior",
        "4",
        "--unsigned",
    ]));
    let (g, _) = read_f32(&out);
    let options = MeshToVolumeOptions {
        exterior_width: 4.0,
        unsigned_distance: true,
        ..Default::default()
    };
    let want = mesh_to_volume::<f32>(&mesh, &xform, &options).unwrap().grid;
    assert!(g.tree == want.tree);
    assert!(g.tree.iter_value_on().all(|v| v.value >= 0.0));
}

/// The corners of every triangle, then of every quad, by position.
fn faces(m: &PolygonMesh) -> (Vec<[Vec3; 3]>, Vec<[Vec3; 4]>) {
    let p = |i: u32| m.points[i as usize];
    (
        m.triangles.iter().map(|t| t.map(p)).collect(),
        m.quads.iter().map(|q| q.map(p)).collect(),
    )
}

#[test]
fn to_mesh_writes_the_engines_polygons() {
    let dir = scratch("to");
    let input = dir.join("ball.vdb");
    let mut ball = level_set_sphere::<f32>(6.0, [0.5, 0.0, 0.0], 0.5, 3.0).unwrap();
    ball.name = "ball".into();
    write_grids(&input, &[(&ball).into()], file_meta());
    for (extra, options) in [
        (vec![], VolumeToMeshOptions::default()),
        (
            vec![
                "--adaptivity",
                "0.5",
                "--triangles",
                "--isovalue",
                "-0.25",
                "--grid",
                "ball",
            ],
            VolumeToMeshOptions {
                adaptivity: 0.5,
                triangles_only: true,
                isovalue: -0.25,
                ..Default::default()
            },
        ),
    ] {
        for ext in ["obj", "ply"] {
            let out = dir.join(format!("ball.{ext}"));
            let mut args = vec!["to-mesh", s(&input), s(&out)];
            args.extend(&extra);
            ok(oxvdb(&args));
            let got = read_mesh(&out).unwrap();
            let want = volume_to_mesh(&ball, &options).unwrap();
            assert!(want.primitive_count() > 20);
            // The files keep the faces in order (OBJ drops points no face uses).
            assert!(faces(&got) == faces(&want), "{ext} {extra:?}");
        }
    }
}

#[test]
fn from_particles_writes_the_engines_level_set() {
    let dir = scratch("particles");
    let input = dir.join("points.ply");
    let mut text = String::from(
        "ply\nformat ascii 1.0\nelement vertex 40\nproperty float x\nproperty float y\n\
         property float z\nproperty float pscale\nproperty float vx\nproperty float vy\n\
         property float vz\nend_header\n",
    );
    let (mut positions, mut radii, mut velocities) = (vec![], vec![], vec![]);
    for i in 0..40 {
        let t = i as f32;
        let p = Vec3::new((t * 1.7).sin() * 5.0, (t * 0.9).cos() * 5.0, t * 0.25 - 5.0);
        let r = 0.2 + 0.05 * (i % 7) as f32;
        let v = Vec3::new(1.0, 0.5, 0.0);
        text += &format!("{} {} {} {r} {} {} {}\n", p.x, p.y, p.z, v.x, v.y, v.z);
        positions.push(p);
        radii.push(r);
        velocities.push(v);
    }
    std::fs::write(&input, text).unwrap();
    let out = dir.join("ls.vdb");
    let particles = Particles {
        positions: &positions,
        radii: Some(&radii),
        velocities: Some(&velocities),
    };
    for trails in [false, true] {
        let mut args = vec![
            "from-particles",
            s(&input),
            s(&out),
            "--voxel-size",
            "0.1",
            "--half-width",
            "2",
            "--radius-scale",
            "1.5",
        ];
        if trails {
            args.push("--trails");
        }
        ok(oxvdb(&args));
        let (g, _) = read_f32(&out);
        let options = ParticlesOptions {
            half_width: 2.0,
            radius_scale: 1.5,
            trails: trails.then(Trails::default),
            ..Default::default()
        };
        let (want, report) = particles_to_level_set::<f32>(&particles, 0.1, &options).unwrap();
        assert_eq!(report.rasterized, 40);
        assert!(g.tree == want.tree, "trails {trails}");
        assert!(g.tree.active_voxel_count() > 1000);
    }
}

#[test]
fn bad_input_fails_with_one_line() {
    let dir = scratch("bad");
    let (obj, vdb, out) = (dir.join("m.obj"), dir.join("g.vdb"), dir.join("o.vdb"));
    let missing = dir.join("missing.obj");
    fails_one_line(
        oxvdb(&["from-mesh", s(&missing), s(&out), "--voxel-size", "1"]),
        &["missing.obj"],
    );
    std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\n").unwrap();
    fails_one_line(
        oxvdb(&["from-mesh", s(&obj), s(&out), "--voxel-size", "1"]),
        &["no faces"],
    );
    std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").unwrap();
    fails_one_line(
        oxvdb(&["from-mesh", s(&obj), s(&out), "--voxel-size", "1"]),
        &["m.obj"],
    );
    write_mesh(&obj, &cube(0.0, 1.0)).unwrap();
    for v in ["0", "-1", "nan"] {
        fails_one_line(
            oxvdb(&["from-mesh", s(&obj), s(&out), "--voxel-size", v]),
            &["--voxel-size"],
        );
    }
    fails_one_line(
        oxvdb(&[
            "from-mesh",
            s(&obj),
            s(&out),
            "--voxel-size",
            "0.1",
            "--exterior",
            "-2",
        ]),
        &["band width"],
    );
    let txt = dir.join("m.txt");
    std::fs::write(&txt, "v 0 0 0\n").unwrap();
    fails_one_line(
        oxvdb(&["from-mesh", s(&txt), s(&out), "--voxel-size", "1"]),
        &["extension"],
    );
    let ball = level_set_sphere::<f32>(3.0, [0.0; 3], 0.5, 3.0).unwrap();
    write_grids(&vdb, &[(&ball).into()], file_meta());
    fails_one_line(
        oxvdb(&["to-mesh", s(&vdb), s(&dir.join("m.stl"))]),
        &[".obj or .ply"],
    );
    fails_one_line(
        oxvdb(&["to-mesh", s(&vdb), s(&obj), "--adaptivity", "1.5"]),
        &["--adaptivity"],
    );
    fails_one_line(
        oxvdb(&["to-mesh", s(&vdb), s(&obj), "--grid", "nope"]),
        &["nope"],
    );
    fails_one_line(
        oxvdb(&["to-mesh", s(&vdb), s(&obj), "--isovalue", "100"]),
        &["no surface"],
    );
    let ply = dir.join("p.ply");
    std::fs::write(
        &ply,
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n\
         property float z\nend_header\n0 0 0\n",
    )
    .unwrap();
    fails_one_line(
        oxvdb(&[
            "from-particles",
            s(&ply),
            s(&out),
            "--voxel-size",
            "0.1",
            "--trails",
        ]),
        &["vx"],
    );
    fails_one_line(
        oxvdb(&[
            "from-particles",
            s(&ply),
            s(&out),
            "--voxel-size",
            "0.1",
            "--radius",
            "-1",
        ]),
        &["radius"],
    );
    std::fs::write(&ply, "ply\nformat ascii 1.0\nelement vertex 3\n").unwrap();
    fails_one_line(
        oxvdb(&["from-particles", s(&ply), s(&out), "--voxel-size", "0.1"]),
        &["p.ply"],
    );
}

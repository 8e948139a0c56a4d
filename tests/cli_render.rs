//! `oxvdb render` run as a user runs it, with the options of its contract as written:
//! its images against the library's renders of the same grids (byte for byte), PNG and
//! PPM holding the same pixels, vdb_render's defaults, and the bad inputs (non-zero exit
//! and a one-line message on stderr that names the problem).

use std::ffi::OsStr;
use std::num::NonZeroUsize;
use std::path::{Path, PathBuf};
use std::process::Output;

use glam::DVec3;
use oxvdb::io::{GridRef, MetaMap};
use oxvdb::math::Coord;
use oxvdb::tools::level_set_sphere;
use oxvdb::tools::ray::LevelSetRayIntersector;
use oxvdb::tools::render::{
    Camera, Film, Lens, NormalShader, PixelSamples, VolumeRender, render_level_set_film,
};
use oxvdb::tree::{Grid, ValueWrite};

mod cli_common;
use cli_common::{fails, ok, write_grids};

/// A fresh scratch directory for one test.
fn scratch(test: &str) -> PathBuf {
    cli_common::scratch("render", test)
}

/// Runs `oxvdb render` with `args`.
fn oxvdb<S: AsRef<OsStr>>(args: &[S]) -> Output {
    let mut all: Vec<&OsStr> = vec![OsStr::new("render")];
    all.extend(args.iter().map(|a| a.as_ref()));
    cli_common::oxvdb(&all)
}

/// Writes the test's input grids.
fn write(path: &Path, grids: &[GridRef<'_>]) {
    write_grids(path, grids, MetaMap::new())
}

/// A radius-6 sphere (voxel size 0.25) centred at (1, 2, -3).
fn sphere() -> Grid<f32> {
    let mut g = level_set_sphere::<f32>(6.0, [1.0, 2.0, -3.0], 0.25, 3.0).unwrap();
    g.name = "ball".into();
    g
}

/// A soft fog ball of radius 8 voxels at the origin.
fn fog() -> Grid<f32> {
    let mut g = Grid::<f32>::new(0.0);
    g.name = "density".into();
    g.metadata.insert("class", "fog volume");
    for x in -8..=8 {
        for y in -8..=8 {
            for z in -8..=8 {
                let d = f64::from(x * x + y * y + z * z).sqrt();
                let v = ((8.0 - d) / 3.0).clamp(0.0, 1.0) as f32;
                if v > 0.0 {
                    g.tree.set_value(Coord::new(x, y, z), v);
                }
            }
        }
    }
    g
}

/// The 8-bit RGB bytes of a P6 file written by the tool.
fn ppm_pixels(path: &Path) -> (usize, usize, Vec<u8>) {
    let bytes = std::fs::read(path).unwrap();
    let header = String::from_utf8_lossy(&bytes[..bytes.len().min(32)]).into_owned();
    let mut lines = header.splitn(4, '\n');
    assert_eq!(lines.next(), Some("P6"));
    let dims: Vec<usize> = lines
        .next()
        .unwrap()
        .split(' ')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(lines.next(), Some("255"));
    let start = bytes.len() - dims[0] * dims[1] * 3;
    (dims[0], dims[1], bytes[start..].to_vec())
}

/// The 8-bit RGB bytes of a PNG file written by the tool.
fn png_pixels(path: &Path) -> (usize, usize, Vec<u8>) {
    let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let mut reader = png::Decoder::new(file).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf.truncate(info.buffer_size());
    (info.width as usize, info.height as usize, buf)
}

/// vdb_render's default lens: 50 mm and 41.2136 mm, held as single-precision numbers.
fn vdb_render_lens() -> Lens {
    Lens::Perspective {
        focal: 50.0,
        aperture: f64::from(41.2136f32),
    }
}

fn rgb(film: &Film) -> Vec<u8> {
    film.to_rgb8()
}

#[test]
fn level_set_options_as_written_match_the_library() {
    let dir = scratch("level-set");
    let (ball, other) = (sphere(), fog());
    let input = dir.join("in.vdb");
    write(&input, &[GridRef::Float(&other), GridRef::Float(&ball)]);
    let (png, ppm) = (dir.join("out.png"), dir.join("out.ppm"));
    let args = [
        "--grid",
        "ball",
        "--res",
        "40x30",
        "--camera",
        "perspective",
        "--translate",
        "1,2,25",
        "--lookat",
        "1,2,-3",
        "--up",
        "0,1,0",
        "--focal",
        "50",
        "--aperture",
        "41.2136",
        "--shader",
        "normal",
        "--samples",
        "3",
        "--isovalue",
        "0",
        "--threads",
        "2",
    ];
    for out in [&png, &ppm] {
        let mut a: Vec<&OsStr> = vec![input.as_os_str(), out.as_os_str()];
        a.extend(args.iter().map(OsStr::new));
        ok(oxvdb(&a));
    }
    let ix = LevelSetRayIntersector::new(&ball, 0.0).unwrap();
    let mut camera = Camera::new(40, 30, vdb_render_lens())
        .with_clip(f64::from(1e-3f32), f64::from(f32::MAX))
        .with_placement(DVec3::ZERO, DVec3::new(1.0, 2.0, 25.0));
    assert!(camera.look_at(DVec3::new(1.0, 2.0, -3.0), DVec3::Y));
    let samples = PixelSamples::new(NonZeroUsize::new(3).unwrap(), 0);
    let film = render_level_set_film(&ix, &NormalShader::default(), &camera, &samples);
    let (w, h, from_png) = png_pixels(&png);
    assert_eq!((w, h), (40, 30));
    assert_eq!(from_png, rgb(&film));
    assert_eq!(ppm_pixels(&ppm), (40, 30, rgb(&film)));
    // The sphere faces the camera in the middle: normal ~ +z, colour ~ (127, 127, 255).
    let centre = &from_png[3 * (15 * 40 + 20)..][..3];
    assert!(centre[2] > 250 && centre[0].abs_diff(127) < 8, "{centre:?}");
}

#[test]
fn vdb_render_defaults_look_at_the_volume_from_the_origin() {
    let dir = scratch("defaults");
    let ball = sphere();
    let input = dir.join("in.vdb");
    write(&input, &[GridRef::Float(&ball)]);
    let out = dir.join("out.ppm");
    ok(oxvdb(&[
        input.as_os_str(),
        out.as_os_str(),
        OsStr::new("--res"),
        OsStr::new("48x27"),
    ]));
    // vdb_render: perspective 50 mm / 41.2136 mm at the origin, turned to the centre of
    // the active voxels' box, diffuse shader, one sample.
    let bbox = ball.tree.active_bbox().unwrap();
    let centre = ball
        .transform
        .index_to_world((bbox.min.to_dvec3() + bbox.max.to_dvec3()) * 0.5);
    let mut camera =
        Camera::new(48, 27, vdb_render_lens()).with_clip(f64::from(1e-3f32), f64::from(f32::MAX));
    assert!(camera.look_at(centre, DVec3::Y));
    let ix = LevelSetRayIntersector::new(&ball, 0.0).unwrap();
    let film = render_level_set_film(
        &ix,
        &oxvdb::tools::render::DiffuseShader::default(),
        &camera,
        &PixelSamples::one(),
    );
    assert_eq!(ppm_pixels(&out), (48, 27, rgb(&film)));
    assert!(film.pixel(24, 13).r > 0.9);
}

#[test]
fn orthographic_rotated_render_hits_the_sphere() {
    let dir = scratch("ortho");
    let input = dir.join("in.vdb");
    write(&input, &[GridRef::Float(&sphere())]);
    let out = dir.join("out.png");
    ok(oxvdb(&[
        input.as_os_str(),
        out.as_os_str(),
        OsStr::new("--camera"),
        OsStr::new("ortho"),
        OsStr::new("--frame"),
        OsStr::new("16"),
        OsStr::new("--rotate"),
        OsStr::new("0,90,0"),
        OsStr::new("--translate"),
        OsStr::new("30,2,-3"),
        OsStr::new("--res"),
        OsStr::new("32x32"),
        OsStr::new("--shader"),
        OsStr::new("matte"),
    ]));
    // Looking down -x at the sphere's centre: a white disc of radius 6 in a frame 16
    // wide, so the centre is white and the corners black.
    let (_, _, px) = png_pixels(&out);
    assert_eq!(&px[3 * (16 * 32 + 16)..][..3], &[255, 255, 255]);
    assert_eq!(&px[..3], &[0, 0, 0]);
    let white = px.chunks(3).filter(|p| p[0] == 255).count() as f64;
    let disc = std::f64::consts::PI * (6.0f64 / 16.0 * 32.0).powi(2);
    assert!((white - disc).abs() < 0.05 * disc, "{white} vs {disc}");
}

#[test]
fn volume_options_as_written_match_the_library() {
    let dir = scratch("volume");
    let density = fog();
    let input = dir.join("in.vdb");
    write(&input, &[GridRef::Float(&density)]);
    let out = dir.join("out.ppm");
    ok(oxvdb(&[
        input.as_os_str(),
        out.as_os_str(),
        OsStr::new("--volume"),
        OsStr::new("--res"),
        OsStr::new("32x24"),
        OsStr::new("--translate"),
        OsStr::new("0,0,40"),
        OsStr::new("--step"),
        OsStr::new("0.5,2"),
        OsStr::new("--absorb"),
        OsStr::new("0.2,0.1,0.1"),
        OsStr::new("--scatter"),
        OsStr::new("1.5,1,1.5"),
        OsStr::new("--light"),
        OsStr::new("1,1,0,1,0.9,0.8"),
    ]));
    let mut camera = Camera::new(32, 24, vdb_render_lens())
        .with_clip(f64::from(1e-3f32), f64::from(f32::MAX))
        .with_placement(DVec3::ZERO, DVec3::new(0.0, 0.0, 40.0));
    let bbox = density.tree.active_bbox().unwrap();
    let centre = (bbox.min.to_dvec3() + bbox.max.to_dvec3()) * 0.5;
    assert!(camera.look_at(centre, DVec3::Y));
    let mut film = Film::new(32, 24);
    VolumeRender {
        primary_step: 0.5,
        shadow_step: 2.0,
        absorption: DVec3::new(0.2, 0.1, 0.1),
        scattering: DVec3::new(1.5, 1.0, 1.5),
        light_dir: DVec3::new(1.0, 1.0, 0.0),
        light_color: DVec3::new(1.0, 0.9, 0.8),
        ..VolumeRender::default()
    }
    .render(&density, &camera, &mut film, &|| {})
    .unwrap();
    let (_, _, px) = ppm_pixels(&out);
    assert_eq!(px, rgb(&film));
    assert!(px[3 * (12 * 32 + 16)] > 0, "the fog is lit");
}

#[test]
fn bad_inputs_fail_with_one_clear_line() {
    let dir = scratch("errors");
    let (ball, density) = (sphere(), fog());
    let mut ints = Grid::<i32>::new(0);
    ints.name = "ints".into();
    ints.tree.set_value(Coord::new(0, 0, 0), 1);
    let input = dir.join("in.vdb");
    write(
        &input,
        &[
            GridRef::Int32(&ints),
            GridRef::Float(&ball),
            GridRef::Float(&density),
        ],
    );
    let out = dir.join("out.png");
    let run = |extra: &[&str]| {
        let mut a: Vec<&OsStr> = vec![input.as_os_str(), out.as_os_str()];
        a.extend(extra.iter().map(OsStr::new));
        a.extend(["--res", "8x8"].map(OsStr::new));
        oxvdb(&a)
    };
    let one_line = |o: &Output| {
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    };
    let o = run(&["--grid", "nope"]);
    one_line(&o);
    fails(o, &["no grid named \"nope\"", "ints", "ball", "density"]);
    let o = run(&["--grid", "ints"]);
    one_line(&o);
    fails(o, &["\"ints\"", "int32", "not float or double"]);
    let o = run(&["--grid", "density"]);
    one_line(&o);
    fails(
        o,
        &["\"density\"", "not a level set", "fog volume", "--volume"],
    );
    let o = run(&["--grid", "ball", "--volume"]);
    one_line(&o);
    fails(o, &["\"ball\"", "is a level set", "without --volume"]);
    fails(run(&["--isovalue", "5"]), &["isovalue 5", "narrow band"]);
    fails(run(&["--res", "0x4"]), &["--res", "WxH"]);
    fails(
        run(&["--translate", "1,2"]),
        &["--translate", "3 comma-separated"],
    );
    fails(run(&["--shader", "glossy"]), &["--shader", "glossy"]);
    fails(run(&["--samples", "0"]), &["--samples"]);
    fails(run(&["--focal", "-5"]), &["--focal", "positive"]);
    fails(run(&["--light", "0,0,0"]), &["--light", "not be zero"]);
    fails(
        run(&["--lookat", "0,0,0", "--rotate", "0,0,0"]),
        &["--lookat", "--rotate"],
    );
    let jpg = dir.join("out.jpg");
    let o = oxvdb(&[input.as_os_str(), jpg.as_os_str()]);
    one_line(&o);
    fails(o, &["out.jpg", ".png or .ppm"]);
    let o = oxvdb(&[dir.join("missing.vdb").as_os_str(), out.as_os_str()]);
    one_line(&o);
    fails(o, &["missing.vdb"]);
    assert!(!out.exists(), "no image is written on an error");
}

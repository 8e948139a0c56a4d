//! `oxvdb render IN OUT`: ray-trace a level set or render a fog volume to a PNG or PPM
//! image, with vdb_render's options (spelled with two dashes) and defaults.
//!
//! As vdb_render: a 1920x1080 image, a perspective camera with a 50 mm lens and a
//! 41.2136 mm aperture at `--translate` (default the origin), near plane 1e-3 and far
//! plane the largest f32; unless `--lookat` or `--rotate` is given the camera turns to
//! the world centre of the grid's active voxel bounding box (vdb_render does this when
//! neither is given, and leaves the camera unturned if it stands at that centre). The
//! lens, frame and clip values are single-precision numbers, as vdb_render holds them.
//! Level sets (float or double grids of class "level set") are ray-traced with the
//! diffuse shader, one ray per pixel; fog volumes need `--volume` and are rendered with
//! `VolumeRender`'s defaults.

use std::num::NonZeroUsize;
use std::path::PathBuf;

use clap::{Args, ValueEnum};
use glam::DVec3;

use oxvdb::io::{AnyGrid, ValueType, VdbReader};
use oxvdb::tools::LevelSetValue;
use oxvdb::tools::ray::LevelSetRayIntersector;
use oxvdb::tools::render::{
    Camera, DiffuseShader, Film, ImageFormat, Lens, MatteShader, NormalShader, PixelSamples,
    PositionShader, Shader, VolumeRender, field_of_view_to_focal_length,
};
use oxvdb::tools::sampler::Interpolate;
use oxvdb::tree::Grid;

use super::CliResult;
use super::progress::{Bar, CountBar};

/// Parses a comma-separated list of exactly `N` finite numbers.
fn parse_numbers<const N: usize>(s: &str) -> Result<[f64; N], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != N {
        return Err(format!("expected {N} comma-separated numbers, got {s:?}"));
    }
    let mut out = [0.0; N];
    for (o, p) in out.iter_mut().zip(parts) {
        *o = p
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("{p:?} is not a finite number"))?;
    }
    Ok(out)
}

/// Parses "X,Y,Z".
fn parse_vec3(s: &str) -> Result<DVec3, String> {
    parse_numbers::<3>(s).map(DVec3::from_array)
}

/// Parses "WxH" (or "W,H", as vdb_render also accepts): two positive integers.
fn parse_res(s: &str) -> Result<(usize, usize), String> {
    let bad = || format!("expected WxH with positive integers, got {s:?}");
    let (w, h) = s.split_once(['x', ',']).ok_or_else(bad)?;
    let num = |v: &str| v.trim().parse::<usize>().ok().filter(|&n| n > 0);
    let (w, h) = num(w).zip(num(h)).ok_or_else(bad)?;
    w.checked_mul(h)
        .filter(|&n| n <= 1 << 26)
        .ok_or_else(|| format!("{s:?} is too many pixels (at most 2^26, 8192x8192)"))?;
    Ok((w, h))
}

/// Parses "A,B" (primary and shadow step) or "A" (primary step, shadow step 3).
fn parse_step(s: &str) -> Result<[f64; 2], String> {
    let steps = match s.contains(',') {
        true => parse_numbers::<2>(s)?,
        false => [parse_numbers::<1>(s)?[0], 3.0],
    };
    if steps.iter().any(|&v| v <= 0.0) {
        return Err(format!("steps must be positive, got {s:?}"));
    }
    Ok(steps)
}

/// Parses "X,Y,Z" or "X,Y,Z,R,G,B" (colour default 0.7,0.7,0.7).
fn parse_light(s: &str) -> Result<[f64; 6], String> {
    let light = match s.split(',').count() {
        3 => {
            let [x, y, z] = parse_numbers::<3>(s)?;
            [x, y, z, 0.7, 0.7, 0.7]
        }
        6 => parse_numbers::<6>(s)?,
        _ => return Err(format!("expected X,Y,Z or X,Y,Z,R,G,B, got {s:?}")),
    };
    if light[..3].iter().all(|&v| v == 0.0) {
        return Err("the light direction must not be zero".into());
    }
    Ok(light)
}

/// Parses a positive finite single-precision number (lens and clip values).
fn parse_positive_f32(s: &str) -> Result<f32, String> {
    s.trim()
        .parse::<f32>()
        .ok()
        .filter(|v| v.is_finite() && *v > 0.0)
        .ok_or_else(|| format!("expected a positive number, got {s:?}"))
}

/// The camera type.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraKind {
    /// A pinhole camera (--focal, --aperture).
    #[value(alias = "persp")]
    Perspective,
    /// Parallel rays through a frame --frame world units wide.
    #[value(alias = "orthographic")]
    Ortho,
}

/// The level-set shader.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShaderKind {
    /// White, lit from the camera, two-sided.
    Diffuse,
    /// Flat white.
    Matte,
    /// The surface normal as a colour.
    Normal,
    /// The position in the active bounding box as a colour.
    Position,
}

/// Arguments of `oxvdb render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The .vdb file to render.
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// The image to write: .png or .ppm (8-bit RGB).
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The grid to render (default: the first float or double grid).
    #[arg(long, value_name = "NAME")]
    pub grid: Option<String>,
    /// Image size in pixels.
    #[arg(long, value_name = "WxH", value_parser = parse_res, default_value = "1920x1080")]
    pub res: (usize, usize),
    /// Camera type.
    #[arg(long, value_enum, default_value = "perspective")]
    pub camera: CameraKind,
    /// Camera position in world units (applied after the rotation).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, default_value = "0,0,0", allow_hyphen_values = true)]
    pub translate: DVec3,
    /// Camera rotation in degrees about x, then y, then z (default: look at the centre of
    /// the volume).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true, conflicts_with = "lookat")]
    pub rotate: Option<DVec3>,
    /// Turn the camera to look at this world point.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub lookat: Option<DVec3>,
    /// The vector that points up after a look-at.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, default_value = "0,1,0", allow_hyphen_values = true)]
    pub up: DVec3,
    /// Perspective focal length in mm.
    #[arg(long, value_name = "MM", value_parser = parse_positive_f32, allow_hyphen_values = true, default_value = "50", conflicts_with = "fov")]
    pub focal: f32,
    /// Perspective field of view in degrees (instead of --focal; 44.8 is the default lens).
    #[arg(long, value_name = "DEG", value_parser = parse_positive_f32, allow_hyphen_values = true)]
    pub fov: Option<f32>,
    /// Perspective aperture (frame width) in mm.
    #[arg(long, value_name = "MM", value_parser = parse_positive_f32, allow_hyphen_values = true, default_value = "41.2136")]
    pub aperture: f32,
    /// Orthographic frame width in world units.
    #[arg(long, value_name = "W", value_parser = parse_positive_f32, allow_hyphen_values = true, default_value = "1")]
    pub frame: f32,
    /// Near clipping depth.
    #[arg(long, value_name = "D", value_parser = parse_positive_f32, allow_hyphen_values = true, default_value = "0.001")]
    pub near: f32,
    /// Far clipping depth (default: the largest f32).
    #[arg(long, value_name = "D", value_parser = parse_positive_f32, allow_hyphen_values = true)]
    pub far: Option<f32>,
    /// Level-set shader.
    #[arg(long, value_enum, default_value = "diffuse")]
    pub shader: ShaderKind,
    /// Rays per pixel for level sets (jittered as OpenVDB's rayTrace, seed 0).
    #[arg(long, value_name = "N", default_value = "1")]
    pub samples: NonZeroUsize,
    /// Level-set isovalue in world units.
    #[arg(
        long,
        value_name = "X",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    pub isovalue: f64,
    /// Render a fog volume (a grid that is not a level set) by single scattering.
    #[arg(long)]
    pub volume: bool,
    /// Volume integration steps in voxels: primary ray, shadow ray.
    #[arg(long, value_name = "A,B", value_parser = parse_step, default_value = "1,3")]
    pub step: [f64; 2],
    /// Volume absorption coefficients.
    #[arg(long, value_name = "R,G,B", value_parser = parse_vec3, default_value = "0.1,0.1,0.1")]
    pub absorb: DVec3,
    /// Volume scattering coefficients.
    #[arg(long, value_name = "R,G,B", value_parser = parse_vec3, default_value = "1.5,1.5,1.5")]
    pub scatter: DVec3,
    /// Volume light direction and optional colour.
    #[arg(long, value_name = "X,Y,Z[,R,G,B]", value_parser = parse_light, default_value = "0.3,0.3,0,0.7,0.7,0.7", allow_hyphen_values = true)]
    pub light: [f64; 6],
    /// Volume density and transmittance cutoff.
    #[arg(
        long,
        value_name = "F",
        default_value_t = 0.005,
        allow_hyphen_values = true
    )]
    pub cutoff: f64,
    /// Volume in-scattering along shadow rays.
    #[arg(
        long,
        value_name = "F",
        default_value_t = 0.2,
        allow_hyphen_values = true
    )]
    pub gain: f64,
    /// Rendering threads (0: all cores).
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub threads: usize,
}

/// The camera the options describe, before it is turned to a target.
fn camera(args: &RenderArgs) -> Result<Camera, String> {
    let (w, h) = args.res;
    let lens = match args.camera {
        CameraKind::Perspective => {
            let aperture = f64::from(args.aperture);
            let focal = match args.fov {
                Some(fov) => field_of_view_to_focal_length(f64::from(fov), aperture) as f32,
                None => args.focal,
            };
            Lens::Perspective {
                focal: f64::from(focal),
                aperture,
            }
        }
        CameraKind::Ortho => Lens::Orthographic {
            frame_width: f64::from(args.frame),
        },
    };
    let (near, far) = (args.near, args.far.unwrap_or(f32::MAX));
    if far <= near {
        return Err(format!("--far {far} must exceed --near {near}"));
    }
    Ok(Camera::new(w, h, lens)
        .with_clip(f64::from(near), f64::from(far))
        .with_placement(args.rotate.unwrap_or(DVec3::ZERO), args.translate))
}

/// The grid to render: by name, or the first float or double grid.
fn read_grid(args: &RenderArgs) -> Result<AnyGrid, String> {
    let shown = args.input.display();
    let mut reader = VdbReader::open(&args.input).map_err(|e| format!("{shown}: {e}"))?;
    let real = |d: &oxvdb::io::GridDescriptor| {
        matches!(d.value_type, Some(ValueType::Float | ValueType::Double))
    };
    let index = match &args.grid {
        Some(name) => {
            let i = reader.find(name).ok_or_else(|| {
                let names: Vec<String> = reader.grids().iter().map(|d| d.display_name()).collect();
                format!(
                    "{shown}: no grid named {name:?} (the file holds {})",
                    if names.is_empty() {
                        "no grid".to_string()
                    } else {
                        names.join(", ")
                    }
                )
            })?;
            let d = &reader.grids()[i];
            if !real(d) {
                return Err(format!(
                    "{shown}: grid {name:?} holds {}, not float or double values",
                    d.value_type
                        .map_or_else(|| d.tree_type.clone(), |t| t.name().to_string())
                ));
            }
            i
        }
        None => reader
            .grids()
            .iter()
            .position(real)
            .ok_or_else(|| format!("{shown}: no float or double grid to render"))?,
    };
    let names = reader.grids().iter().map(|d| d.name.clone()).collect();
    let (_bar, progress) = Bar::new("reading", names);
    if let Some(p) = progress {
        reader.set_progress(p);
    }
    reader.read_grid(index).map_err(|e| format!("{shown}: {e}"))
}

/// Renders a float or double grid.
fn render_grid<T>(grid: &Grid<T>, args: &RenderArgs, camera: &mut Camera) -> CliResult
where
    T: LevelSetValue + Interpolate,
{
    let what = format!("{}: grid {:?}", args.input.display(), grid.name);
    let class = grid.metadata.get_str("class").unwrap_or("unknown");
    let level_set = class == "level set";
    if level_set && args.volume {
        return Err(format!("{what} is a level set: render it without --volume").into());
    }
    if !level_set && !args.volume {
        return Err(format!(
            "{what} is not a level set (class {class:?}): pass --volume to render it as a fog volume"
        )
        .into());
    }
    let bbox = grid
        .tree
        .active_bbox()
        .ok_or_else(|| format!("{what} has no active voxels"))?;
    if args.rotate.is_none() {
        let target = match args.lookat {
            Some(t) => t,
            None => grid
                .transform
                .index_to_world((bbox.min.to_dvec3() + bbox.max.to_dvec3()) * 0.5),
        };
        camera.look_at(target, args.up);
    }
    let mut film = Film::new(camera.width(), camera.height());
    let bar = CountBar::new(
        format!("rendering {:?}", grid.name),
        camera.height() as u64,
        "rows",
    );
    let on_row = || bar.inc();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()
        .map_err(|e| format!("cannot start {} threads: {e}", args.threads))?;
    if level_set {
        let iso = args.isovalue;
        let intersector = LevelSetRayIntersector::new(grid, T::from_f64(iso))
            .map_err(|e| format!("{what}: {e}"))?;
        let shader: Box<dyn Shader> = match args.shader {
            ShaderKind::Diffuse => Box::new(DiffuseShader::default()),
            ShaderKind::Matte => Box::new(MatteShader::default()),
            ShaderKind::Normal => Box::new(NormalShader::default()),
            ShaderKind::Position => {
                Box::new(PositionShader::from_index_bbox(&bbox, &grid.transform))
            }
        };
        let samples = PixelSamples::new(args.samples, 0);
        pool.install(|| {
            oxvdb::tools::render::render_level_set(
                &intersector,
                shader.as_ref(),
                camera,
                &samples,
                &mut film,
                &on_row,
            )
        });
    } else {
        let [x, y, z, r, g, b] = args.light;
        let settings = VolumeRender {
            primary_step: args.step[0],
            shadow_step: args.step[1],
            cutoff: args.cutoff,
            light_gain: args.gain,
            light_dir: DVec3::new(x, y, z),
            light_color: DVec3::new(r, g, b),
            absorption: args.absorb,
            scattering: args.scatter,
        };
        pool.install(|| settings.render(grid, camera, &mut film, &on_row))
            .map_err(|e| format!("{what}: {e}"))?;
    }
    drop(bar);
    film.save(&args.output)
        .map_err(|e| format!("{}: {e}", args.output.display()))?;
    Ok(())
}

/// Runs `oxvdb render`.
pub(crate) fn run(args: &RenderArgs) -> CliResult {
    ImageFormat::from_path(&args.output).map_err(|e| e.to_string())?;
    let mut camera = camera(args)?;
    match read_grid(args)? {
        AnyGrid::Float(g) => render_grid(&g, args, &mut camera),
        AnyGrid::Double(g) => render_grid(&g, args, &mut camera),
        _ => unreachable!("read_grid reads float and double grids only"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn option_values_parse_or_say_why() {
        assert_eq!(parse_res("200x150"), Ok((200, 150)));
        assert_eq!(parse_res("64,32"), Ok((64, 32)));
        assert!(parse_res("0x10").is_err());
        assert!(parse_res("200").is_err());
        assert_eq!(parse_vec3("1,-2,3.5"), Ok(DVec3::new(1.0, -2.0, 3.5)));
        assert!(parse_vec3("1,2").unwrap_err().contains("3 comma-separated"));
        assert!(parse_vec3("1,2,nan").is_err());
        assert_eq!(parse_step("0.5,2"), Ok([0.5, 2.0]));
        assert_eq!(parse_step("2"), Ok([2.0, 3.0]));
        assert!(parse_step("0,1").is_err());
        assert_eq!(parse_light("1,0,0"), Ok([1.0, 0.0, 0.0, 0.7, 0.7, 0.7]));
        assert_eq!(parse_light("0,1,0,1,0.5,0.25").unwrap()[4], 0.5);
        assert!(parse_light("0,0,0").is_err());
        assert!(parse_light("1,2,3,4").is_err());
        assert!(parse_positive_f32("-1").is_err());
    }
}

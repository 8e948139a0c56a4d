//! The checker behind `make render-test` (mk/render.mk), which renders the same files
//! with `oxvdb render` and OpenVDB's `vdb_render` and compares the pictures.
//!
//! ```text
//! render_compare fog OUT.vdb           write a fog volume (a soft ball with a hole)
//! render_compare diff A B MAD PSNR     compare two images (.ppm P6 or .png, 8-bit RGB)
//! ```
//!
//! `diff` prints, per channel, the mean absolute difference in 8-bit steps, the PSNR in
//! dB (inf when equal), how many pixels differ and the largest difference, and exits
//! with status 1 if any channel's mean absolute difference exceeds MAD or its PSNR is
//! below PSNR.

use std::path::Path;
use std::process::ExitCode;

use oxvdb::io::{FileWriter, WriteOptions};
use oxvdb::math::{Coord, Transform};
use oxvdb::tree::{Grid, ValueWrite};

/// An 8-bit RGB image.
struct Image {
    width: usize,
    height: usize,
    rgb: Vec<u8>,
}

/// Reads a binary PPM (P6, maxval 255): the header's tokens are separated by whitespace
/// (with `#` comments), then one whitespace byte, then the pixels.
fn read_ppm(bytes: &[u8]) -> Result<Image, String> {
    let mut pos = 0;
    let mut token = || -> Result<String, String> {
        loop {
            match bytes.get(pos) {
                Some(b'#') => {
                    while bytes.get(pos).is_some_and(|&b| b != b'\n') {
                        pos += 1;
                    }
                }
                Some(b) if b.is_ascii_whitespace() => pos += 1,
                Some(_) => break,
                None => return Err("truncated PPM header".into()),
            }
        }
        let start = pos;
        while bytes.get(pos).is_some_and(|b| !b.is_ascii_whitespace()) {
            pos += 1;
        }
        Ok(String::from_utf8_lossy(&bytes[start..pos]).into_owned())
    };
    if token()? != "P6" {
        return Err("not a binary PPM (P6)".into());
    }
    let mut num = || -> Result<usize, String> {
        let t = token()?;
        t.parse()
            .map_err(|_| format!("bad PPM header number {t:?}"))
    };
    let (width, height, max) = (num()?, num()?, num()?);
    if max != 255 {
        return Err(format!("PPM maxval {max}, expected 255"));
    }
    let data = &bytes[pos + 1..];
    let n = width * height * 3;
    if data.len() < n {
        return Err(format!("PPM holds {} bytes, expected {n}", data.len()));
    }
    Ok(Image {
        width,
        height,
        rgb: data[..n].to_vec(),
    })
}

/// Reads an 8-bit RGB PNG.
fn read_png(bytes: &[u8]) -> Result<Image, String> {
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .map_err(|e| e.to_string())?;
    let mut buf = vec![0; reader.output_buffer_size().ok_or("PNG too large")?];
    let info = reader.next_frame(&mut buf).map_err(|e| e.to_string())?;
    if info.color_type != png::ColorType::Rgb || info.bit_depth != png::BitDepth::Eight {
        return Err(format!(
            "PNG is {:?} {:?}, expected 8-bit RGB",
            info.color_type, info.bit_depth
        ));
    }
    buf.truncate(info.buffer_size());
    Ok(Image {
        width: info.width as usize,
        height: info.height as usize,
        rgb: buf,
    })
}

fn read_image(path: &Path) -> Result<Image, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let png = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if png {
        read_png(&bytes)
    } else {
        read_ppm(&bytes)
    }
    .map_err(|e| format!("{}: {e}", path.display()))
}

/// Compares two images channel by channel; true if within the thresholds.
fn diff(a: &Path, b: &Path, max_mad: f64, min_psnr: f64) -> Result<bool, String> {
    let (x, y) = (read_image(a)?, read_image(b)?);
    if (x.width, x.height) != (y.width, y.height) {
        return Err(format!(
            "sizes differ: {}x{} and {}x{}",
            x.width, x.height, y.width, y.height
        ));
    }
    let pixels = x.width * x.height;
    let mut ok = true;
    println!(
        "{} vs {} ({}x{}):",
        a.display(),
        b.display(),
        x.width,
        x.height
    );
    for (c, name) in ["R", "G", "B"].iter().enumerate() {
        let (mut sum, mut sq, mut differ, mut max) = (0u64, 0u64, 0usize, 0u8);
        for p in 0..pixels {
            let d = x.rgb[3 * p + c].abs_diff(y.rgb[3 * p + c]);
            sum += u64::from(d);
            sq += u64::from(d) * u64::from(d);
            differ += usize::from(d != 0);
            max = max.max(d);
        }
        let mad = sum as f64 / pixels as f64;
        let mse = sq as f64 / pixels as f64;
        let psnr = if mse == 0.0 {
            f64::INFINITY
        } else {
            10.0 * (255.0 * 255.0 / mse).log10()
        };
        let pass = mad <= max_mad && psnr >= min_psnr;
        ok &= pass;
        println!(
            "  {name}: mean abs diff {mad:.4} / 255, PSNR {psnr:.2} dB, {differ} pixels differ \
             ({:.3}%), max diff {max}{}",
            100.0 * differ as f64 / pixels as f64,
            if pass { "" } else { "  FAIL" }
        );
    }
    Ok(ok)
}

/// A fog volume: density 1 inside a ball of radius 16 voxels that fades to 0 over its
/// outer 6 voxels, with a ball of radius 7 voxels cut out off-centre, voxel size 0.25,
/// class "fog volume".
fn write_fog(path: &Path) -> Result<(), String> {
    let mut g = Grid::<f32>::new(0.0);
    g.name = "density".into();
    g.transform = Transform::from_voxel_size(0.25).map_err(|e| e.to_string())?;
    g.metadata.insert("class", "fog volume");
    let r = 16i32;
    for x in -r..=r {
        for y in -r..=r {
            for z in -r..=r {
                let d = f64::from(x * x + y * y + z * z).sqrt();
                let hole = f64::from((x - 8).pow(2) + (y - 6).pow(2) + (z - 8).pow(2)).sqrt();
                let v = ((f64::from(r) - d) / 6.0).clamp(0.0, 1.0)
                    * ((hole - 7.0) / 2.0).clamp(0.0, 1.0);
                if v > 0.0 {
                    g.tree.set_value(Coord::new(x, y, z), v as f32);
                }
            }
        }
    }
    let mut w = FileWriter::new(WriteOptions::default());
    w.add(&g);
    w.write_file(path)
        .map_err(|e| format!("{}: {e}", path.display()))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |s: &str| {
        s.parse::<f64>()
            .map_err(|_| format!("{s:?} is not a number"))
    };
    let result = match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        ["fog", out] => write_fog(Path::new(out)).map(|()| true),
        ["diff", a, b, mad, psnr] => number(mad).and_then(|mad| {
            number(psnr).and_then(|psnr| diff(Path::new(a), Path::new(b), mad, psnr))
        }),
        _ => Err("usage: render_compare fog OUT.vdb | diff A B MAX_MAD MIN_PSNR".into()),
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("render_compare: {e}");
            ExitCode::from(2)
        }
    }
}

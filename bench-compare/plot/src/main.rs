//! Draws the ratios of a bench-compare result file as a PNG bar chart:
//! `bench-plot results/latest.json results/latest.png`.
//!
//! One horizontal bar per row (oxvdb / OpenVDB time, log scale), coloured by mode, with
//! the parity line at 1.0. Text uses the built-in 5x7 font below, so nothing depends on
//! system fonts; the PNG is encoded here (zlib from flate2).

mod font;
mod png;

use serde_json::Value;
use std::process::ExitCode;

/// An RGB image.
struct Canvas {
    w: usize,
    h: usize,
    px: Vec<[u8; 3]>,
}

impl Canvas {
    fn new(w: usize, h: usize) -> Self {
        Canvas {
            w,
            h,
            px: vec![[255; 3]; w * h],
        }
    }

    fn rect(&mut self, x0: usize, y0: usize, x1: usize, y1: usize, c: [u8; 3]) {
        for y in y0.min(self.h)..y1.min(self.h) {
            for x in x0.min(self.w)..x1.min(self.w) {
                self.px[y * self.w + x] = c;
            }
        }
    }

    /// Writes `s` with its top-left corner at (x, y), each font pixel `scale` pixels.
    fn text(&mut self, x: usize, y: usize, s: &str, scale: usize, c: [u8; 3]) {
        for (k, ch) in s.chars().enumerate() {
            let rows = font::glyph(ch);
            let gx = x + k * (font::W + 1) * scale;
            for (r, bits) in rows.iter().enumerate() {
                for col in 0..font::W {
                    if bits & (1 << (font::W - 1 - col)) != 0 {
                        let px = gx + col * scale;
                        let py = y + r * scale;
                        self.rect(px, py, px + scale, py + scale, c);
                    }
                }
            }
        }
    }
}

fn text_width(s: &str, scale: usize) -> usize {
    s.chars().count() * (font::W + 1) * scale
}

const SCALE: usize = 2;
const ROW_H: usize = 22;
const BAR_H: usize = 14;
/// The log2 range of the ratio axis: 1/4 to 4.
const LOG_MIN: f64 = -2.0;
const LOG_MAX: f64 = 2.0;

fn mode_colour(mode: &str) -> [u8; 3] {
    match mode {
        "per_call" => [230, 140, 40],
        "batched" => [60, 120, 200],
        _ => [60, 160, 80],
    }
}

fn draw(results: &Value) -> Result<Canvas, String> {
    let rows = results["rows"].as_array().ok_or("no \"rows\" array")?;
    let labels: Vec<(String, String, f64)> = rows
        .iter()
        .map(|r| {
            let w = r["workload"].as_str().unwrap_or("?");
            let m = r["mode"].as_str().unwrap_or("?");
            let ratio = r["ratio"].as_f64().unwrap_or(f64::NAN);
            // Rows at more than one thread (the tool rows, the file rows) say so.
            let label = match r["threads"].as_u64() {
                Some(n) if n > 1 => format!("{w} {m} {n}t"),
                _ => format!("{w} {m}"),
            };
            (label, m.to_owned(), ratio)
        })
        .collect();
    let label_w = labels
        .iter()
        .map(|(l, _, _)| text_width(l, SCALE))
        .max()
        .unwrap_or(0);
    let (left, plot_w, top) = (label_w + 20, 640, 70);
    let width = left + plot_w + 90;
    let height = top + labels.len() * ROW_H + 50;
    let mut cv = Canvas::new(width, height);
    let ink = [20, 20, 20];
    let title = format!(
        "oxvdb / OpenVDB time ratio (lower is better), sphere R={}, {} repeats",
        results["radius"].as_i64().unwrap_or(0),
        results["repeats"].as_i64().unwrap_or(0)
    );
    cv.text(10, 10, &title, SCALE, ink);
    let machine = results["machine"].as_str().unwrap_or("");
    cv.text(10, 34, machine, 1, [90, 90, 90]);
    let x_of = |ratio: f64| {
        let t = (ratio.log2().clamp(LOG_MIN, LOG_MAX) - LOG_MIN) / (LOG_MAX - LOG_MIN);
        left + (t * plot_w as f64).round() as usize
    };
    // Grid lines and axis labels at 1/4, 1/2, 1, 2, 4.
    let bottom = top + labels.len() * ROW_H;
    for (r, name) in [
        (0.25, "0.25"),
        (0.5, "0.5"),
        (1.0, "1"),
        (2.0, "2"),
        (4.0, "4"),
    ] {
        let x = x_of(r);
        let c = if r == 1.0 { [0, 0, 0] } else { [210, 210, 210] };
        cv.rect(x, top - 4, x + 1 + (r == 1.0) as usize, bottom + 4, c);
        cv.text(
            x - text_width(name, SCALE) / 2,
            bottom + 10,
            name,
            SCALE,
            ink,
        );
    }
    let one = x_of(1.0);
    for (k, (label, mode, ratio)) in labels.iter().enumerate() {
        let y = top + k * ROW_H;
        cv.text(
            left - 10 - text_width(label, SCALE),
            y + 4,
            label,
            SCALE,
            ink,
        );
        if !ratio.is_finite() {
            continue;
        }
        let x = x_of(*ratio);
        let (x0, x1) = if x < one {
            (x, one)
        } else {
            (one, x.max(one + 1))
        };
        cv.rect(x0, y + 4, x1, y + 4 + BAR_H, mode_colour(mode));
        let value = format!("{ratio:.2}");
        cv.text(x_of(4.0) + 8, y + 4, &value, SCALE, ink);
    }
    // Legend.
    let mut lx = 10;
    let ly = bottom + 32;
    for mode in ["per_call", "batched", "native"] {
        cv.rect(lx, ly, lx + 14, ly + 14, mode_colour(mode));
        cv.text(lx + 20, ly, mode, SCALE, ink);
        lx += 40 + text_width(mode, SCALE);
    }
    Ok(cv)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let [_, input, output] = &args[..] else {
        eprintln!("usage: bench-plot RESULTS.json OUT.png");
        return ExitCode::from(2);
    };
    let result = std::fs::read_to_string(input)
        .map_err(|e| format!("{input}: {e}"))
        .and_then(|s| serde_json::from_str::<Value>(&s).map_err(|e| format!("{input}: {e}")))
        .and_then(|v| draw(&v))
        .and_then(|cv| {
            let bytes = png::encode_rgb(cv.w, cv.h, &cv.px);
            std::fs::write(output, bytes).map_err(|e| format!("{output}: {e}"))
        });
    match result {
        Ok(()) => {
            eprintln!("wrote {output}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("bench-plot: {e}");
            ExitCode::FAILURE
        }
    }
}

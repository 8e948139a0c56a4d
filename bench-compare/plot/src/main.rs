//! Draws the ratios of a bench-compare result file as a PNG chart:
//! `bench-plot results/latest.json results/latest.png`.
//!
//! One panel per workload family (see [`FAMILIES`]), one horizontal bar per row: the
//! ratio oxvdb time / OpenVDB time on a linear axis shared by the panels (ending between
//! 1.2 and 2: a longer bar is cut there and keeps its value as text), coloured by mode
//! (lighter, with an outline, for rows at more than one thread), with the family's target
//! as a red dashed line and parity (1.0) as a grey line. A row whose `check` is not "ok"
//! has a thick red outline and says so. A row with `ratio_local`
//! (OpenVDB's tools compiled in the harness) draws that as its bar and marks its `ratio`
//! (against Debian's libopenvdb.so) with a black tick. Fields the plot does not know
//! are ignored; a workload no family names gets a panel of its own name's first word.
//!
//! Drawn with plotters' bitmap backend into a buffer that the `image` crate encodes; the
//! text is DejaVu Sans (the `dejavu` crate's bytes, rasterised by ab_glyph), so no
//! system font or font library is needed.

use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use image::{ColorType, ImageEncoder};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontStyle, register_font};
use serde_json::Value;
use std::error::Error;
use std::process::ExitCode;

/// A workload family: the rows whose workload name starts with one of `prefixes`, drawn
/// in one panel with `target` as its line.
struct Family {
    prefixes: &'static [&'static str],
    title: &'static str,
    target: f64,
}

/// The families, first match wins. Targets: 1.0 (parity with OpenVDB) for the engine's
/// access, insert, iteration, stencil and file rows; 0.7 for the level-set tool rows
/// (`ls_*`) and the root-table rows (`root_*`), as issue 19 sets them; 0.5 for the ray
/// and render rows (`ray_*`, `render_*`), as issue 16 sets them.
const FAMILIES: &[Family] = &[
    Family {
        prefixes: &["random_lookup", "coherent_"],
        title: "Voxel lookups",
        target: 1.0,
    },
    Family {
        prefixes: &["random_insert", "set_off"],
        title: "Inserts and set_off",
        target: 1.0,
    },
    Family {
        prefixes: &["sum_active"],
        title: "Iteration",
        target: 1.0,
    },
    Family {
        prefixes: &["laplacian", "gradient_cd", "weno5"],
        title: "Stencils",
        target: 1.0,
    },
    Family {
        prefixes: &["file_"],
        title: "File I/O",
        target: 1.0,
    },
    Family {
        prefixes: &["ls_"],
        title: "Level-set tools (ls_*)",
        target: 0.7,
    },
    Family {
        prefixes: &["root_"],
        title: "Root table (root_*)",
        target: 0.7,
    },
    Family {
        prefixes: &["ray_", "render_"],
        title: "Rays and rendering (ray_*, render_*)",
        target: 0.5,
    },
];

/// The target of a workload that no entry of [`FAMILIES`] names.
const DEFAULT_TARGET: f64 = 1.0;

/// The panel title and target of `workload`: its [`FAMILIES`] entry, else the name's
/// first word (before the first '_') at [`DEFAULT_TARGET`].
fn family_of(workload: &str) -> (String, f64) {
    match FAMILIES
        .iter()
        .find(|f| f.prefixes.iter().any(|p| workload.starts_with(p)))
    {
        Some(f) => (f.title.to_owned(), f.target),
        None => {
            let word = workload.split('_').next().unwrap_or(workload);
            (format!("{word}_*"), DEFAULT_TARGET)
        }
    }
}

/// One row of the results.
struct Bar {
    mode: String,
    threads: u64,
    /// The ratio drawn: `ratio_local` where the row has it, else `ratio`.
    ratio: f64,
    /// `ratio` (against libopenvdb.so) where the bar is `ratio_local`.
    library_ratio: Option<f64>,
    /// The row's `check` where it is not "ok".
    failed_check: Option<String>,
}

/// The rows of one workload, in the file's order.
struct Group {
    workload: String,
    bars: Vec<Bar>,
}

/// One family's chart.
struct Panel {
    title: String,
    target: f64,
    groups: Vec<Group>,
}

impl Panel {
    /// Its height in bar slots: one per bar, [`GROUP_GAP`] between workloads, half a slot
    /// above and below.
    fn slots(&self) -> f64 {
        let bars: usize = self.groups.iter().map(|g| g.bars.len()).sum();
        bars as f64 + GROUP_GAP * (self.groups.len().max(1) - 1) as f64 + 1.0
    }

    fn height(&self) -> u32 {
        (self.slots() * SLOT_PX as f64).ceil() as u32 + PANEL_FRAME_PX
    }
}

/// Groups the rows into panels (families in order of first appearance) of workload groups.
fn panels_of(rows: &[Value]) -> Result<Vec<Panel>, String> {
    let mut panels: Vec<Panel> = Vec::new();
    for (k, row) in rows.iter().enumerate() {
        let workload = row["workload"]
            .as_str()
            .ok_or(format!("row {k} has no \"workload\""))?;
        let ratio = row["ratio"].as_f64();
        let local = row["ratio_local"].as_f64();
        let bar = Bar {
            mode: row["mode"].as_str().unwrap_or("?").to_owned(),
            threads: row["threads"].as_u64().unwrap_or(1),
            ratio: local.or(ratio).unwrap_or(f64::NAN),
            library_ratio: local.and(ratio),
            failed_check: match row["check"].as_str() {
                Some("ok") | None => None,
                Some(c) => Some(c.to_owned()),
            },
        };
        let (title, target) = family_of(workload);
        let panel = match panels.iter().position(|p| p.title == title) {
            Some(i) => &mut panels[i],
            None => {
                panels.push(Panel {
                    title,
                    target,
                    groups: Vec::new(),
                });
                panels.last_mut().expect("just pushed")
            }
        };
        match panel.groups.iter_mut().find(|g| g.workload == workload) {
            Some(g) => g.bars.push(bar),
            None => panel.groups.push(Group {
                workload: workload.to_owned(),
                bars: vec![bar],
            }),
        }
    }
    Ok(panels)
}

/// Pixels per bar slot.
const SLOT_PX: u32 = 24;
/// The bar's share of its slot.
const BAR_FILL: f64 = 0.78;
/// Slots between two workloads of a panel.
const GROUP_GAP: f64 = 0.5;
/// A panel's caption, x axis and margins, in pixels.
const PANEL_FRAME_PX: u32 = 104;
const COLUMN_W: u32 = 1000;
/// The middle of the legend's first row: under the title and the machine line.
const LEGEND_TOP: i32 = 94;
/// A ratio axis ends at most here; longer bars are cut and keep their value as text.
const X_CAP: f64 = 2.0;
const FONT: &str = "sans-serif";

/// The modes' colours; a mode the bench does not have yet gets one from the palette.
fn mode_colour(mode: &str, modes: &[String]) -> RGBColor {
    match mode {
        "per_call" => RGBColor(224, 128, 32),
        "batched" => RGBColor(50, 110, 200),
        "native" => RGBColor(40, 150, 70),
        _ => {
            let k = modes.iter().position(|m| m == mode).unwrap_or(0);
            let c = Palette99::pick(k + 5).to_rgba();
            RGBColor(c.0, c.1, c.2)
        }
    }
}

/// A bar's fill: its mode's colour, mixed halfway to white at more than one thread.
fn bar_fill(c: RGBColor, threads: u64) -> RGBColor {
    if threads <= 1 {
        return c;
    }
    let mix = |v: u8| ((v as u16 + 255) / 2) as u8;
    RGBColor(mix(c.0), mix(c.1), mix(c.2))
}

const TARGET_COLOUR: RGBColor = RGBColor(210, 30, 30);
const PARITY_COLOUR: RGBColor = RGBColor(120, 120, 120);

/// What a mode's rows are, for the legend.
fn mode_meaning(mode: &str) -> &str {
    match mode {
        "per_call" => "C API, a call per op",
        "batched" => "C API, batch calls",
        "native" => "Rust engine",
        _ => "",
    }
}

fn threads_label(n: u64) -> String {
    if n == 1 {
        "1 thread".to_owned()
    } else {
        format!("{n} threads")
    }
}

/// The end of the ratio axis, shared by every panel: past every bar and target, in
/// steps of 0.2, at least 1.2 and at most [`X_CAP`].
fn x_max(panels: &[Panel]) -> f64 {
    let top = panels
        .iter()
        .flat_map(|p| {
            p.groups
                .iter()
                .flat_map(|g| g.bars.iter())
                .flat_map(|b| [Some(b.ratio), b.library_ratio])
                .flatten()
                .chain([p.target])
        })
        .filter(|r| r.is_finite())
        .fold(1.0_f64, f64::max);
    // In fifths, so that the axis ends on a label.
    ((top * 1.15 * 5.0).ceil() / 5.0).clamp(1.2, X_CAP)
}

/// An axis label: two decimals at most, one at least ("0.0", "0.25", "1.5").
fn tick_label(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0');
    if s.ends_with('.') {
        format!("{s}0")
    } else {
        s.to_owned()
    }
}

/// Splits the panels, in order, into two columns of about equal height: the index where
/// the right column starts, and the taller column's height.
fn split_columns(panels: &[Panel]) -> (usize, u32) {
    let heights: Vec<u32> = panels.iter().map(Panel::height).collect();
    (1..heights.len())
        .map(|k| {
            let left: u32 = heights[..k].iter().sum();
            let right: u32 = heights[k..].iter().sum();
            (k, left.max(right))
        })
        .min_by_key(|&(_, h)| h)
        .unwrap_or((heights.len(), heights.iter().sum()))
}

type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;
type DrawResult = Result<(), Box<dyn Error>>;

/// Draws `text` with `pos` anchored at `at` (pixels of the whole image).
fn text(root: &Area, s: &str, at: (i32, i32), style: &TextStyle, pos: Pos) -> DrawResult {
    root.draw(&Text::new(s.to_owned(), at, style.pos(pos)))?;
    Ok(())
}

/// A text of a panel, drawn after its bars and lines.
struct Label<'a> {
    text: String,
    /// In pixels of the whole image, vertically the text's middle.
    at: (i32, i32),
    style: TextStyle<'a>,
    anchor: HPos,
    /// On a white box, so that a line under it does not cross it out.
    on_white: bool,
}

fn draw_panel(
    root: &Area,
    area: &Area,
    panel: &Panel,
    x_end: f64,
    label_w: u32,
    modes: &[String],
) -> DrawResult {
    let slots = panel.slots();
    let mut chart = ChartBuilder::on(area)
        .margin_top(8)
        .margin_bottom(4)
        .margin_left(10)
        .margin_right(24)
        .caption(
            format!("{}   (target {:?})", panel.title, panel.target),
            (FONT, 21, FontStyle::Bold),
        )
        .x_label_area_size(46)
        .y_label_area_size(label_w)
        .build_cartesian_2d(0.0..x_end, 0.0..slots)?;
    chart
        .configure_mesh()
        .disable_y_mesh()
        .y_labels(0)
        .x_labels(((x_end / 0.1).round() as usize + 1).min(16))
        .x_label_formatter(&|v| tick_label(*v))
        .x_desc("oxvdb time / OpenVDB time (lower is better)")
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 15))
        .light_line_style(TRANSPARENT)
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    let label_style = TextStyle::from((FONT, 16).into_font());
    let value_style = TextStyle::from((FONT, 14).into_font());
    let plot_right = chart.backend_coord(&(x_end, 0.0)).0;
    // The bars first, then the target and parity lines over them, then the ticks and the
    // text over those.
    let mut ticks = Vec::new();
    let mut texts: Vec<Label> = Vec::new();
    let mut slot = 0.5;
    for group in &panel.groups {
        let first = slot;
        for bar in &group.bars {
            // Slots count from the top; the chart's y grows upwards.
            let y = slots - slot - 0.5;
            let corners = [
                (0.0, y - BAR_FILL / 2.0),
                (end_of(bar.ratio, x_end), y + BAR_FILL / 2.0),
            ];
            let colour = mode_colour(&bar.mode, modes);
            chart.draw_series([
                Rectangle::new(corners, bar_fill(colour, bar.threads).filled()),
                // A failed check: a thick red outline.
                match bar.failed_check {
                    None => Rectangle::new(corners, colour.stroke_width(1)),
                    Some(_) => Rectangle::new(corners, TARGET_COLOUR.stroke_width(3)),
                },
            ])?;
            if let Some(lib) = bar.library_ratio {
                let x = end_of(lib, x_end);
                ticks.push([(x, y - 0.48), (x, y + 0.48)]);
            }
            let mut value = if bar.ratio.is_finite() {
                format!("{:.2}", bar.ratio)
            } else {
                "n/a".to_owned()
            };
            if let Some(lib) = bar.library_ratio {
                value += &format!("  (lib {lib:.2})");
            }
            if let Some(check) = &bar.failed_check {
                value += &format!("  CHECK: {check}");
            }
            let (bx, by) = chart.backend_coord(&(corners[1].0, y));
            let width = value_style.font.box_size(&value)?.0 as i32;
            let ink = if bar.failed_check.is_some() {
                &TARGET_COLOUR
            } else {
                &BLACK
            };
            // Right of the bar where it fits, else inside its end.
            texts.push(if bx + 6 + width <= plot_right {
                Label {
                    text: value,
                    at: (bx + 6, by),
                    style: value_style.color(ink),
                    anchor: HPos::Left,
                    on_white: true,
                }
            } else {
                Label {
                    text: value,
                    at: (bx - 6, by),
                    style: value_style.color(&WHITE),
                    anchor: HPos::Right,
                    on_white: false,
                }
            });
            slot += 1.0;
        }
        let middle = slots - (first + slot) / 2.0;
        let (lx, ly) = chart.backend_coord(&(0.0, middle));
        texts.push(Label {
            text: group.workload.clone(),
            at: (lx - 8, ly),
            style: label_style.clone(),
            anchor: HPos::Right,
            on_white: false,
        });
        slot += GROUP_GAP;
    }
    let vline = |x: f64| [(x, 0.0), (x, slots)];
    chart.draw_series(LineSeries::new(vline(1.0), PARITY_COLOUR.stroke_width(2)))?;
    chart.draw_series(DashedLineSeries::new(
        vline(panel.target),
        10,
        6,
        TARGET_COLOUR.stroke_width(3),
    ))?;
    for tick in ticks {
        chart.draw_series(LineSeries::new(tick, BLACK.stroke_width(4)))?;
    }
    for label in &texts {
        let (x, y) = label.at;
        if label.on_white {
            let width = label.style.font.box_size(&label.text)?.0 as i32;
            let corners = [(x - 3, y - 9), (x + width + 6, y + 9)];
            root.draw(&Rectangle::new(corners, WHITE.filled()))?;
        }
        let pos = Pos::new(label.anchor, VPos::Center);
        text(root, &label.text, label.at, &label.style, pos)?;
    }
    Ok(())
}

/// Where a bar of `ratio` ends on an axis ending at `x_end`: cut there; at 0 if unknown.
fn end_of(ratio: f64, x_end: f64) -> f64 {
    if ratio.is_finite() {
        ratio.min(x_end)
    } else {
        0.0
    }
}

/// What a legend entry shows before its label.
enum Swatch {
    Bar(RGBColor, u64),
    Target,
    Parity,
    LibraryTick,
}

/// The legend: one swatch per (mode, threads) in the file, then the lines, and the tick
/// where a row has `ratio_local`.
fn legend(series: &[(String, u64)], modes: &[String], any_local: bool) -> Vec<(String, Swatch)> {
    let mut entries: Vec<(String, Swatch)> = series
        .iter()
        .map(|(mode, threads)| {
            let label = match mode_meaning(mode) {
                "" => format!("{mode}, {}", threads_label(*threads)),
                m => format!("{mode} ({m}), {}", threads_label(*threads)),
            };
            (label, Swatch::Bar(mode_colour(mode, modes), *threads))
        })
        .collect();
    entries.push(("target of the panel".to_owned(), Swatch::Target));
    entries.push(("parity (1.0)".to_owned(), Swatch::Parity));
    if any_local {
        entries.push((
            "bar: vs OpenVDB compiled in the harness, tick: vs libopenvdb.so".to_owned(),
            Swatch::LibraryTick,
        ));
    }
    entries
}

const SWATCH_W: i32 = 36;
const LEGEND_ROW_H: i32 = 26;

/// Where each legend entry starts (the swatch's left end, the row's middle), in rows
/// from `top` that wrap before `width`.
fn legend_layout(
    entries: &[(String, Swatch)],
    style: &TextStyle,
    top: i32,
    width: i32,
) -> Result<Vec<(i32, i32)>, Box<dyn Error>> {
    let (mut x, mut y) = (20, top);
    let mut at = Vec::new();
    for (label, _) in entries {
        let w = SWATCH_W + 6 + style.font.box_size(label)?.0 as i32;
        if x > 20 && x + w > width - 20 {
            x = 20;
            y += LEGEND_ROW_H;
        }
        at.push((x, y));
        x += w + 28;
    }
    Ok(at)
}

fn draw_legend(
    root: &Area,
    entries: &[(String, Swatch)],
    at: &[(i32, i32)],
    style: &TextStyle,
) -> DrawResult {
    for ((label, swatch), &(x, y)) in entries.iter().zip(at) {
        match swatch {
            Swatch::Bar(colour, threads) => {
                let corners = [(x + 6, y - 8), (x + 30, y + 8)];
                root.draw(&Rectangle::new(
                    corners,
                    bar_fill(*colour, *threads).filled(),
                ))?;
                root.draw(&Rectangle::new(corners, colour.stroke_width(1)))?;
            }
            Swatch::Target => {
                for dash in [x, x + 20] {
                    root.draw(&PathElement::new(
                        [(dash, y), (dash + 12, y)],
                        TARGET_COLOUR.stroke_width(3),
                    ))?;
                }
            }
            Swatch::Parity => {
                root.draw(&PathElement::new(
                    [(x, y), (x + SWATCH_W, y)],
                    PARITY_COLOUR.stroke_width(2),
                ))?;
            }
            Swatch::LibraryTick => {
                root.draw(&PathElement::new(
                    [(x + 18, y - 10), (x + 18, y + 10)],
                    BLACK.stroke_width(4),
                ))?;
            }
        }
        let pos = Pos::new(HPos::Left, VPos::Center);
        text(root, label, (x + SWATCH_W + 6, y), style, pos)?;
    }
    Ok(())
}

/// The chart's title: the sizes and repeats the file gives.
fn title(results: &Value) -> String {
    let mut title = "oxvdb / OpenVDB time per row".to_owned();
    let mut sep = ": ";
    for (key, what) in [("radius", "sphere R = "), ("tool_radius", "tool rows R = ")] {
        if let Some(r) = results[key].as_i64() {
            title += &format!("{sep}{what}{r}");
            sep = ", ";
        }
    }
    if let Some(n) = results["repeats"].as_i64() {
        title += &format!("{sep}medians of {n} repeats");
    }
    title
}

/// Draws the chart of `results`: its width, height and RGB pixels.
fn render(results: &Value) -> Result<(u32, u32, Vec<u8>), Box<dyn Error>> {
    let rows = results["rows"].as_array().ok_or("no \"rows\" array")?;
    let panels = panels_of(rows)?;
    if panels.is_empty() {
        return Err("no rows".into());
    }
    let bars = || panels.iter().flat_map(|p| &p.groups).flat_map(|g| &g.bars);
    let mut modes: Vec<String> = Vec::new();
    let mut series: Vec<(String, u64)> = Vec::new();
    for b in bars() {
        if !modes.contains(&b.mode) {
            modes.push(b.mode.clone());
        }
        if !series.iter().any(|(m, t)| *m == b.mode && *t == b.threads) {
            series.push((b.mode.clone(), b.threads));
        }
    }
    // Modes in the file's order, each one's thread counts ascending.
    series.sort_by_key(|(m, t)| (modes.iter().position(|x| x == m), *t));
    let any_local = bars().any(|b| b.library_ratio.is_some());

    let label_font = (FONT, 16).into_font();
    let mut label_w = 0;
    for g in panels.iter().flat_map(|p| &p.groups) {
        label_w = label_w.max(label_font.box_size(&g.workload)?.0);
    }
    let x_end = x_max(&panels);
    let (split, column_h) = split_columns(&panels);
    let columns = if split < panels.len() { 2 } else { 1 };
    let width = columns * COLUMN_W;
    let legend_style = TextStyle::from((FONT, 16).into_font());
    let entries = legend(&series, &modes, any_local);
    let legend_at = legend_layout(&entries, &legend_style, LEGEND_TOP, width as i32)?;
    let header_h = legend_at.last().map_or(LEGEND_TOP, |&(_, y)| y) as u32 + 40;
    let height = header_h + column_h + 10;

    let mut pixels = vec![0; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, (width, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let title_style = TextStyle::from((FONT, 26, FontStyle::Bold));
        text(
            &root,
            &title(results),
            (20, 24),
            &title_style,
            Pos::new(HPos::Left, VPos::Center),
        )?;
        let info = [
            results["machine"].as_str(),
            results["compiler_flags"].as_str(),
            results["rust_flags"].as_str(),
        ]
        .into_iter()
        .flatten()
        .collect::<Vec<_>>()
        .join("   |   ");
        let info_style = TextStyle::from((FONT, 16).into_font()).color(&RGBColor(70, 70, 70));
        text(
            &root,
            &info,
            (20, 58),
            &info_style,
            Pos::new(HPos::Left, VPos::Center),
        )?;
        draw_legend(&root, &entries, &legend_at, &legend_style)?;

        let (_, body) = root.split_vertically(header_h);
        let column_areas = body.split_evenly((1, columns as usize));
        for (area, panels) in column_areas
            .iter()
            .zip([&panels[..split], &panels[split..]])
        {
            let mut breaks = Vec::new();
            let mut y = 0;
            for p in panels {
                y += p.height();
                breaks.push(y);
            }
            let areas = area.split_by_breakpoints::<u32, u32, _, _>([], breaks);
            for (a, p) in areas.iter().zip(panels) {
                draw_panel(&root, a, p, x_end, label_w + 20, &modes)?;
            }
        }
        root.present()?;
    }
    Ok((width, height, pixels))
}

/// Writes the pixels as a PNG, compressed as far as the encoder goes (the committed
/// charts are a third of their size at its default level).
fn write_png(path: &str, (width, height, pixels): (u32, u32, Vec<u8>)) -> DrawResult {
    let file = std::fs::File::create(path).map_err(|e| format!("{path}: {e}"))?;
    PngEncoder::new_with_quality(
        std::io::BufWriter::new(file),
        CompressionType::Best,
        FilterType::Adaptive,
    )
    .write_image(&pixels, width, height, ColorType::Rgb8)?;
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let [_, input, output] = &args[..] else {
        eprintln!("usage: bench-plot RESULTS.json OUT.png");
        return ExitCode::from(2);
    };
    let result = (|| -> DrawResult {
        register_font(FONT, FontStyle::Normal, dejavu::sans::regular())
            .map_err(|_| "DejaVu Sans: not a font")?;
        register_font(FONT, FontStyle::Bold, dejavu::sans::bold())
            .map_err(|_| "DejaVu Sans Bold: not a font")?;
        let json = std::fs::read_to_string(input).map_err(|e| format!("{input}: {e}"))?;
        let results: Value = serde_json::from_str(&json).map_err(|e| format!("{input}: {e}"))?;
        write_png(output, render(&results)?)
    })();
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

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn families_come_from_the_table_or_the_first_word() {
        assert_eq!(
            family_of("ls_csg_union"),
            ("Level-set tools (ls_*)".into(), 0.7)
        );
        assert_eq!(
            family_of("root_tile_lookup"),
            ("Root table (root_*)".into(), 0.7)
        );
        assert_eq!(family_of("coherent_scan_accessor").0, "Voxel lookups");
        assert_eq!(family_of("set_off_then_prune").0, "Inserts and set_off");
        assert_eq!(
            family_of("render_diffuse"),
            ("Rays and rendering (ray_*, render_*)".into(), 0.5)
        );
        assert_eq!(family_of("ray_volume_spans").1, 0.5);
        assert_eq!(
            family_of("brand_new_row"),
            ("brand_*".into(), DEFAULT_TARGET)
        );
    }

    #[test]
    fn rows_group_by_family_then_workload_and_prefer_ratio_local() {
        let rows = json!([
            {"workload": "ls_gradient", "mode": "native", "threads": 1, "ratio": 0.4,
             "ratio_local": 0.8, "openvdb_local_ns": 3.0, "unknown": [1, 2], "check": "ok"},
            {"workload": "random_lookup_accessor", "mode": "per_call", "threads": 1,
             "ratio": 1.1, "check": "sum differs"},
            {"workload": "ls_gradient", "mode": "native", "threads": 2, "ratio": 0.5},
            {"workload": "ls_csg_union", "mode": "per_call", "threads": 2},
        ]);
        let panels = panels_of(rows.as_array().unwrap()).unwrap();
        let titles: Vec<&str> = panels.iter().map(|p| p.title.as_str()).collect();
        assert_eq!(titles, ["Level-set tools (ls_*)", "Voxel lookups"]);
        let tools = &panels[0];
        assert_eq!(tools.target, 0.7);
        assert_eq!(tools.groups.len(), 2);
        let gradient = &tools.groups[0].bars;
        assert_eq!(
            (gradient[0].ratio, gradient[0].library_ratio),
            (0.8, Some(0.4))
        );
        assert_eq!((gradient[1].ratio, gradient[1].library_ratio), (0.5, None));
        assert_eq!(gradient[1].threads, 2);
        assert!(tools.groups[1].bars[0].ratio.is_nan());
        let lookup = &panels[1].groups[0].bars[0];
        assert_eq!(lookup.failed_check.as_deref(), Some("sum differs"));
        assert_eq!(tools.groups[0].bars[0].failed_check, None);
        assert!(panels_of(json!([{"mode": "native"}]).as_array().unwrap()).is_err());
    }

    #[test]
    fn the_axis_ends_past_the_longest_bar_within_its_bounds() {
        let with = |ratios: &[f64]| {
            let rows: Vec<Value> = ratios
                .iter()
                .map(|r| json!({"workload": "file_read_zip", "mode": "native", "ratio": r}))
                .collect();
            x_max(&panels_of(&rows).unwrap())
        };
        assert_eq!(with(&[0.3, 1.38]), 1.6);
        assert_eq!(with(&[0.3]), 1.2);
        assert_eq!(with(&[6.5]), X_CAP);
    }

    #[test]
    fn tick_labels_keep_one_to_two_decimals() {
        let labels: Vec<String> = [0.0, 0.25, 0.5, 1.0, 1.6].map(tick_label).into();
        assert_eq!(labels, ["0.0", "0.25", "0.5", "1.0", "1.6"]);
    }

    #[test]
    fn columns_balance_their_heights() {
        let panel = |bars: usize| Panel {
            title: String::new(),
            target: 1.0,
            groups: vec![Group {
                workload: String::new(),
                bars: (0..bars)
                    .map(|_| Bar {
                        mode: "native".into(),
                        threads: 1,
                        ratio: 1.0,
                        library_ratio: None,
                        failed_check: None,
                    })
                    .collect(),
            }],
        };
        let panels = [panel(10), panel(2), panel(2), panel(12)];
        // 10 + 2 | 2 + 12 (592 px at most), not 10 + 2 + 2 | 12 (720).
        assert_eq!(split_columns(&panels).0, 2);
        assert_eq!(split_columns(&panels[..1]), (1, panels[0].height()));
    }
}

//! SVG plots of a [`planner::Plan`], written by `strider plan` beside `plan.json` (plotters' SVG
//! backend; text stays text, so no fonts are needed to write them).
//!
//! [`write_plots`] writes five files:
//!
//! - `phases.svg` — the gait phase diagram (the paper's Figs. 9/11): one row per leg, one column
//!   per gait phase, a filled cell where that leg swings. Dashed vertical lines mark where one
//!   receding stage-1 plan hands over to the next.
//! - `footsteps.svg` — top view (equal x/y scale) of the safe regions, filled with a colour that
//!   encodes their height (colour bar at the side, and each region labelled with its name and
//!   height), the footholds of each leg in the leg's own colour and marker, joined in order (the
//!   initial stance hollow), and the robust plan's CoM path.
//! - `com.svg` — CoM x, y and z (m) over time, one panel each, robust plan (stage 2, FORMULATION.md
//!   §4.4) against the ZMP baseline (§5).
//! - `margin.svg` — the signed CWC margin ε (§4.2) over time, robust against ZMP (the latter
//!   scored with zero centroidal angular momentum, §4.5), with the zero line marked: samples below
//!   it are dynamically infeasible under the disturbance model (the paper's Figs. 10/13).
//! - `momentum.svg` — the weighted norm ‖k_G‖_{w,1} = Σₐ wₐ·|k_G,a| with w = (10, 10, 10) of the
//!   robust plan's centroidal angular momentum, and the planner's bound s (§4.3) over time.

use planner::contact::Footstep;
use planner::motion::MotionSample;
use planner::Plan;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::error::Error;
use std::path::{Path, PathBuf};

/// The files [`write_plots`] writes, in order.
pub const PLOT_FILES: [&str; 5] = [
    "phases.svg",
    "footsteps.svg",
    "com.svg",
    "margin.svg",
    "momentum.svg",
];

/// The weights w of the momentum norm ‖k_G‖_{w,1} (FORMULATION.md §4.3).
pub const MOMENTUM_WEIGHTS: [f64; 3] = [10.0, 10.0, 10.0];

/// Writes the five plots of [`PLOT_FILES`] for `plan` into `dir` (created if missing) and
/// returns their paths in that order. An error names the file that could not be written.
pub fn write_plots(plan: &Plan, dir: &Path) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    type Plot = fn(&Plan, &Path) -> DrawResult;
    let plots: [Plot; 5] = [phases, footsteps, com, margin, momentum];
    let mut written = Vec::with_capacity(plots.len());
    for (name, plot) in PLOT_FILES.iter().zip(plots) {
        let path = dir.join(name);
        let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| plot(plan, &path)));
        match outcome {
            Ok(Ok(())) => written.push(path),
            Ok(Err(e)) => return Err(format!("{}: {e}", path.display())),
            Err(_) => return Err(format!("{}: the plotting library failed", path.display())),
        }
    }
    Ok(written)
}

type DrawResult = Result<(), Box<dyn Error>>;
type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

const FONT: &str = "sans-serif";
const TITLE_SIZE: f64 = 22.0;
const DESC_SIZE: f64 = 16.0;
const LABEL_SIZE: f64 = 14.0;
const LEGEND_SIZE: f64 = 15.0;
const TITLE_H: u32 = 44;
const LEGEND_H: u32 = 30;

/// The robust plan's colour and the ZMP baseline's.
const ROBUST: RGBColor = RGBColor(31, 119, 180);
const ZMP: RGBColor = RGBColor(230, 85, 13);
const GRID: RGBColor = RGBColor(215, 215, 215);
const DARK: RGBColor = RGBColor(60, 60, 60);
/// Fill under the momentum bound s.
const BOUND_FILL: RGBColor = RGBColor(222, 222, 222);
/// Background of the negative-margin half plane.
const INFEASIBLE: RGBColor = RGBColor(250, 226, 226);

/// Leg colours (Tableau 10) and markers, cycled by leg index.
const LEG_COLORS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];
const LEG_MARKERS: [Marker; 6] = [
    Marker::Circle,
    Marker::Triangle,
    Marker::Square,
    Marker::Diamond,
    Marker::InvTriangle,
    Marker::Pentagon,
];

fn leg_color(i: usize) -> RGBColor {
    LEG_COLORS[i % LEG_COLORS.len()]
}

fn leg_marker(i: usize) -> Marker {
    LEG_MARKERS[i % LEG_MARKERS.len()]
}

// ---------------------------------------------------------------------------------------------
// Shared drawing helpers.

#[derive(Clone, Copy, Debug, PartialEq)]
enum Marker {
    Circle,
    Triangle,
    Square,
    Diamond,
    InvTriangle,
    Pentagon,
}

impl Marker {
    /// The marker's outline as pixel offsets around its centre, radius `r`.
    fn outline(self, r: f64) -> Vec<(i32, i32)> {
        let regular = |n: usize, start_deg: f64, r: f64| -> Vec<(i32, i32)> {
            (0..n)
                .map(|k| {
                    let a = (start_deg + 360.0 * k as f64 / n as f64).to_radians();
                    ((r * a.cos()).round() as i32, (-r * a.sin()).round() as i32)
                })
                .collect()
        };
        match self {
            Marker::Circle => regular(16, 0.0, r * 0.9),
            Marker::Triangle => regular(3, 90.0, r * 1.15),
            Marker::Square => regular(4, 45.0, r * 1.05),
            Marker::Diamond => regular(4, 90.0, r * 1.15),
            Marker::InvTriangle => regular(3, 270.0, r * 1.15),
            Marker::Pentagon => regular(5, 90.0, r * 1.05),
        }
    }
}

fn font(size: f64) -> TextStyle<'static> {
    (FONT, size).into_font().color(&BLACK)
}

/// Draws `marker` centred on pixel `at` of `area`.
fn draw_marker_px(
    area: &Area,
    at: (i32, i32),
    marker: Marker,
    color: RGBColor,
    hollow: bool,
) -> DrawResult {
    let pts: Vec<(i32, i32)> = marker
        .outline(5.5)
        .into_iter()
        .map(|(dx, dy)| (at.0 + dx, at.1 + dy))
        .collect();
    let fill = if hollow { WHITE } else { color };
    area.draw(&Polygon::new(pts.clone(), fill.filled()))?;
    let mut closed = pts;
    closed.push(closed[0]);
    area.draw(&PathElement::new(closed, color.stroke_width(2)))?;
    Ok(())
}

/// Draws `marker` at data point `at` of `chart`.
fn draw_marker(
    chart: &mut Chart,
    at: (f64, f64),
    marker: Marker,
    color: RGBColor,
    hollow: bool,
) -> DrawResult {
    let pts = marker.outline(5.5);
    let fill = if hollow { WHITE } else { color };
    let mut closed = pts.clone();
    closed.push(closed[0]);
    chart.draw_series(std::iter::once(
        EmptyElement::at(at)
            + Polygon::new(pts, fill.filled())
            + PathElement::new(closed, color.stroke_width(2)),
    ))?;
    Ok(())
}

/// How a legend entry shows its series.
#[derive(Clone, Copy, Debug)]
enum Key {
    /// A line, solid or dashed.
    Line { dashed: bool },
    /// A marker on a thin line.
    Marker { marker: Marker, hollow: bool },
    /// A filled box.
    Swatch,
}

/// One legend entry.
#[derive(Clone, Debug)]
struct Entry {
    label: String,
    color: RGBColor,
    key: Key,
}

impl Entry {
    fn line(label: impl Into<String>, color: RGBColor, dashed: bool) -> Entry {
        Entry {
            label: label.into(),
            color,
            key: Key::Line { dashed },
        }
    }
}

const KEY_W: i32 = 36;

/// Rough width of `text` in pixels at `size` (SVG has no font metrics).
fn text_width(text: &str, size: f64) -> i32 {
    (text.chars().count() as f64 * size * 0.55).round() as i32
}

fn entry_width(e: &Entry) -> i32 {
    KEY_W + 8 + text_width(&e.label, LEGEND_SIZE) + 26
}

/// Draws the key of `e` with its left end at pixel `(x, y)` and its label after it.
fn draw_entry(area: &Area, e: &Entry, x: i32, y: i32) -> DrawResult {
    match e.key {
        Key::Line { dashed: false } => {
            area.draw(&PathElement::new(
                vec![(x, y), (x + KEY_W, y)],
                e.color.stroke_width(3),
            ))?;
        }
        Key::Line { dashed: true } => {
            let mut a = x;
            while a < x + KEY_W {
                let b = (a + 8).min(x + KEY_W);
                area.draw(&PathElement::new(
                    vec![(a, y), (b, y)],
                    e.color.stroke_width(3),
                ))?;
                a += 13;
            }
        }
        Key::Marker { marker, hollow } => {
            area.draw(&PathElement::new(
                vec![(x, y), (x + KEY_W, y)],
                e.color.stroke_width(1),
            ))?;
            draw_marker_px(area, (x + KEY_W / 2, y), marker, e.color, hollow)?;
        }
        Key::Swatch => {
            area.draw(&Rectangle::new(
                [(x + 6, y - 8), (x + KEY_W - 6, y + 8)],
                e.color.filled(),
            ))?;
        }
    }
    area.draw(&Text::new(
        e.label.clone(),
        (x + KEY_W + 8, y),
        font(LEGEND_SIZE).pos(Pos::new(HPos::Left, VPos::Center)),
    ))?;
    Ok(())
}

/// Draws the title strip and, when `legend` is not empty, a legend row below it; returns the
/// area left for the charts.
fn header<'a>(root: &Area<'a>, title: &str, legend: &[Entry]) -> Result<Area<'a>, Box<dyn Error>> {
    let (top, rest) = root.split_vertically(TITLE_H);
    let (w, _) = top.dim_in_pixel();
    top.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, TITLE_H as i32 / 2 + 4),
        font(TITLE_SIZE).pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    if legend.is_empty() {
        return Ok(rest);
    }
    let (row, rest) = rest.split_vertically(LEGEND_H);
    let total: i32 = legend.iter().map(entry_width).sum();
    let mut x = ((w as i32 - total) / 2).max(10);
    for e in legend {
        draw_entry(&row, e, x, LEGEND_H as i32 / 2)?;
        x += entry_width(e);
    }
    Ok(rest)
}

/// `(lo, hi)` of the finite values, widened by `pad` of the span; a sensible default when
/// there are none or they are all equal.
fn span(values: impl IntoIterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return (0.0, 1.0);
    }
    let d = hi - lo;
    if d <= 1e-9 * (1.0 + lo.abs().max(hi.abs())) {
        let h = (0.05 * lo.abs()).max(1e-3);
        return (lo - h, hi + h);
    }
    (lo - pad * d, hi + pad * d)
}

/// A tick-label formatter for an axis over `range` with at most `max_points` labels: as many
/// decimals as plotters' step (1, 2 or 5 × 10ᵏ) needs, and no `-0`.
fn ticks(range: (f64, f64), max_points: usize) -> impl Fn(&f64) -> String {
    let raw = (range.1 - range.0).abs() / max_points.max(1) as f64;
    let decimals = if raw.is_finite() && raw > 0.0 {
        let base = 10f64.powf(raw.log10().floor());
        let m = raw / base;
        let step = base
            * if m >= 5.0 {
                5.0
            } else if m >= 2.0 {
                2.0
            } else {
                1.0
            };
        (-step.log10() - 1e-9).ceil().clamp(0.0, 8.0) as usize
    } else {
        2
    };
    move |v: &f64| {
        let s = format!("{v:.decimals$}");
        match s.strip_prefix('-') {
            Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
            _ => s,
        }
    }
}

/// Draws a polyline, split where a value is not finite; solid or dashed.
fn draw_curve(chart: &mut Chart, pts: &[(f64, f64)], color: RGBColor, dashed: bool) -> DrawResult {
    for seg in pts.split(|p| !(p.0.is_finite() && p.1.is_finite())) {
        if seg.is_empty() {
            continue;
        }
        let style = color.stroke_width(2);
        if seg.len() == 1 {
            chart.draw_series(std::iter::once(Circle::new(seg[0], 2, color.filled())))?;
        } else if dashed {
            chart.draw_series(DashedLineSeries::new(seg.iter().copied(), 9, 5, style))?;
        } else {
            chart.draw_series(LineSeries::new(seg.iter().copied(), style))?;
        }
    }
    Ok(())
}

/// A time-series chart on `area` with light grid lines.
fn time_chart<'a, 'b>(
    area: &'a Area<'b>,
    t: (f64, f64),
    y: (f64, f64),
    y_desc: &str,
    x_desc: Option<&str>,
) -> Result<Chart<'a, 'b>, Box<dyn Error>> {
    let mut chart = ChartBuilder::on(area)
        .margin(8)
        .margin_right(30)
        .x_label_area_size(if x_desc.is_some() { 50 } else { 26 })
        .y_label_area_size(90)
        .build_cartesian_2d(t.0..t.1, y.0..y.1)?;
    let (x_fmt, y_fmt) = (ticks(t, 12), ticks(y, 7));
    let mut mesh = chart.configure_mesh();
    mesh.bold_line_style(GRID)
        .light_line_style(TRANSPARENT)
        .x_labels(12)
        .y_labels(7)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style(font(LABEL_SIZE))
        .axis_desc_style(font(DESC_SIZE))
        .y_desc(y_desc);
    if let Some(d) = x_desc {
        mesh.x_desc(d);
    }
    mesh.draw()?;
    Ok(chart)
}

fn series(samples: &[MotionSample], f: impl Fn(&MotionSample) -> f64) -> Vec<(f64, f64)> {
    samples.iter().map(|s| (s.t, f(s))).collect()
}

fn time_span(plan: &Plan) -> (f64, f64) {
    let ts = plan
        .motion
        .samples
        .iter()
        .chain(&plan.zmp_baseline.samples)
        .map(|s| s.t);
    span(ts, 0.0)
}

fn min_of(values: impl Iterator<Item = f64>) -> Option<f64> {
    values.filter(|v| v.is_finite()).reduce(f64::min)
}

fn scenario_name(plan: &Plan) -> String {
    if plan.scenario.is_empty() {
        "plan".to_string()
    } else {
        plan.scenario.clone()
    }
}

/// Leg names: the robot's order, then any other name the plan mentions.
fn leg_names(plan: &Plan) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    let mentioned = plan
        .robot
        .legs
        .iter()
        .chain(plan.footsteps.iter().map(|f| &f.leg))
        .chain(plan.phases.iter().flat_map(|p| p.swing.iter()));
    for name in mentioned {
        if !names.contains(name) {
            names.push(name.clone());
        }
    }
    names
}

// ---------------------------------------------------------------------------------------------
// phases.svg

fn phases(plan: &Plan, path: &Path) -> DrawResult {
    let legs = leg_names(plan);
    let n = legs.len().max(1);
    let p = plan.phases.len();
    let cols = p.max(1);
    let width = (200 + 34 * cols).clamp(720, 1800) as u32;
    let height = TITLE_H + LEGEND_H + 46 * n as u32 + 80;
    let root = SVGBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE)?;

    // Which receding plan each phase belongs to (from the footsteps landing in it).
    let plan_of = |k: usize| plan.footsteps.iter().find(|f| f.phase == k).map(|f| f.plan);
    let boundaries: Vec<usize> = (2..=p)
        .filter(|&k| matches!((plan_of(k - 1), plan_of(k)), (Some(a), Some(b)) if a != b))
        .collect();
    let mut legend = vec![Entry {
        label: "leg swings".into(),
        color: DARK,
        key: Key::Swatch,
    }];
    if !boundaries.is_empty() {
        legend.push(Entry::line("start of the next receding plan", DARK, true));
    }
    let title = format!(
        "Gait phase diagram — {} ({p} phases, {} plan{})",
        scenario_name(plan),
        plan.contact_solves.len().max(1),
        if plan.contact_solves.len() > 1 {
            "s"
        } else {
            ""
        }
    );
    let area = header(&root, &title, &legend)?;

    let row = |i: usize| (n - 1 - i) as f64;
    let names = legs.clone();
    let mut chart = ChartBuilder::on(&area)
        .margin(10)
        .margin_right(30)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(0.5..cols as f64 + 0.5, -0.5..n as f64 - 0.5)?;
    let x_fmt = |v: &f64| {
        let k = v.round();
        if (v - k).abs() < 1e-6 && k >= 1.0 {
            format!("{k}")
        } else {
            String::new()
        }
    };
    let y_fmt = move |v: &f64| {
        let k = v.round();
        if (v - k).abs() < 1e-6 && k >= 0.0 && (k as usize) < n {
            names.get(n - 1 - k as usize).cloned().unwrap_or_default()
        } else {
            String::new()
        }
    };
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(cols.min(40))
        .y_labels(n)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style(font(LABEL_SIZE))
        .axis_desc_style(font(DESC_SIZE))
        .x_desc("gait phase")
        .y_desc("leg")
        .draw()?;

    // Light grid: one cell per (leg, phase).
    for k in 0..=cols {
        let x = k as f64 + 0.5;
        chart.draw_series(LineSeries::new(
            [(x, -0.5), (x, n as f64 - 0.5)],
            GRID.stroke_width(1),
        ))?;
    }
    for i in 0..=n {
        let y = i as f64 - 0.5;
        chart.draw_series(LineSeries::new(
            [(0.5, y), (cols as f64 + 0.5, y)],
            GRID.stroke_width(1),
        ))?;
    }
    let inset = 0.08;
    for (k, ph) in plan.phases.iter().enumerate() {
        let x = (k + 1) as f64;
        for leg in &ph.swing {
            let Some(i) = legs.iter().position(|l| l == leg) else {
                continue;
            };
            let y = row(i);
            chart.draw_series(std::iter::once(Rectangle::new(
                [
                    (x - 0.5 + inset, y - 0.5 + inset),
                    (x + 0.5 - inset, y + 0.5 - inset),
                ],
                DARK.filled(),
            )))?;
        }
    }
    for &k in &boundaries {
        let x = k as f64 - 0.5;
        chart.draw_series(DashedLineSeries::new(
            [(x, -0.5), (x, n as f64 - 0.5)],
            7,
            5,
            DARK.stroke_width(2),
        ))?;
    }
    if p == 0 {
        chart.draw_series(std::iter::once(Text::new(
            "no gait phases in this plan",
            (0.6, (n as f64 - 1.0) / 2.0),
            font(LEGEND_SIZE),
        )))?;
    }
    root.present()?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// footsteps.svg

/// A sequential colour map (viridis anchors), `t ∈ [0, 1]`.
fn height_color(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.5
    };
    let x = t * (STOPS.len() - 1) as f64;
    let k = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - k as f64;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    let mix = |p: f64, q: f64| (p + f * (q - p)).round().clamp(0.0, 255.0) as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Opacity of the region fills: light, so the grid and the footholds show.
const REGION_ALPHA: f64 = 0.35;

/// `c` at opacity `amount` over white (what a region fill looks like).
fn tint(c: RGBColor, amount: f64) -> RGBColor {
    let m = |v: u8| (v as f64 + (255.0 - v as f64) * (1.0 - amount)).round() as u8;
    RGBColor(m(c.0), m(c.1), m(c.2))
}

/// Sutherland–Hodgman clipping of a polygon to the rectangle `[x0, x1] × [y0, y1]`.
fn clip(poly: &[(f64, f64)], (x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> Vec<(f64, f64)> {
    type Edge = (usize, f64, bool); // axis, value, keep the side ≥ value
    let edges: [Edge; 4] = [(0, x0, true), (0, x1, false), (1, y0, true), (1, y1, false)];
    let mut out: Vec<(f64, f64)> = poly.to_vec();
    for (axis, value, keep_ge) in edges {
        let coord = |p: &(f64, f64)| if axis == 0 { p.0 } else { p.1 };
        let inside = |p: &(f64, f64)| (coord(p) >= value) == keep_ge || coord(p) == value;
        let input = std::mem::take(&mut out);
        for (k, cur) in input.iter().enumerate() {
            let prev = &input[(k + input.len() - 1) % input.len()];
            let cross = || {
                let f = (value - coord(prev)) / (coord(cur) - coord(prev));
                (prev.0 + f * (cur.0 - prev.0), prev.1 + f * (cur.1 - prev.1))
            };
            match (inside(prev), inside(cur)) {
                (true, true) => out.push(*cur),
                (true, false) => out.push(cross()),
                (false, true) => {
                    out.push(cross());
                    out.push(*cur);
                }
                (false, false) => {}
            }
        }
    }
    out
}

/// A polygon in the xy plane.
type Outline = Vec<(f64, f64)>;

fn footsteps(plan: &Plan, path: &Path) -> DrawResult {
    let legs = leg_names(plan);
    let mut steps: Vec<&Footstep> = plan.footsteps.iter().collect();
    steps.sort_by_key(|f| f.index);
    let finite = |p: &[f64; 3]| p.iter().all(|v| v.is_finite());
    let feet: Vec<(f64, f64)> = steps
        .iter()
        .filter(|f| finite(&f.position))
        .map(|f| (f.position[0], f.position[1]))
        .collect();
    let com: Vec<(f64, f64)> = plan
        .motion
        .samples
        .iter()
        .map(|s| (s.com[0], s.com[1]))
        .collect();

    // View: the footholds and the CoM path, padded; regions near them are shown whole.
    let core: Vec<(f64, f64)> = feet.iter().chain(&com).copied().collect();
    let regions: Vec<(String, Outline, f64)> = plan
        .regions
        .iter()
        .map(|r| {
            let pts: Vec<(f64, f64)> = r
                .vertices
                .iter()
                .filter(|v| finite(v))
                .map(|v| (v[0], v[1]))
                .collect();
            let z = r.vertices.iter().map(|v| v[2]).filter(|z| z.is_finite());
            let z = z.clone().sum::<f64>() / z.count().max(1) as f64;
            (r.name.clone(), pts, z)
        })
        .collect();
    let (mut x, mut y) = if core.is_empty() {
        let all = regions.iter().flat_map(|r| r.1.iter().copied());
        (
            span(all.clone().map(|p| p.0), 0.05),
            span(all.map(|p| p.1), 0.05),
        )
    } else {
        let (x, y) = (
            span(core.iter().map(|p| p.0), 0.0),
            span(core.iter().map(|p| p.1), 0.0),
        );
        let pad = 0.12;
        let (mut x, mut y) = ((x.0 - pad, x.1 + pad), (y.0 - pad, y.1 + pad));
        let (nx, ny) = ((x.0 - 0.4, x.1 + 0.4), (y.0 - 0.4, y.1 + 0.4));
        for (_, pts, _) in &regions {
            let near = pts
                .iter()
                .all(|p| p.0 >= nx.0 && p.0 <= nx.1 && p.1 >= ny.0 && p.1 <= ny.1);
            if near && !pts.is_empty() {
                x = span(pts.iter().map(|p| p.0).chain([x.0, x.1]), 0.0);
                y = span(pts.iter().map(|p| p.1).chain([y.0, y.1]), 0.0);
            }
        }
        let m = 0.03 * (x.1 - x.0).max(y.1 - y.0);
        ((x.0 - m, x.1 + m), (y.0 - m, y.1 + m))
    };

    // Equal scale on both axes: pick the height from the data's aspect ratio, then widen the
    // shorter range to fill the plotting area.
    let (width, side, margin, y_area, x_area) = (1150u32, 230u32, 14u32, 72u32, 55u32);
    let pw = (width - side - 2 * margin - y_area) as f64;
    let (dx, dy) = (x.1 - x.0, y.1 - y.0);
    let ph = (pw * dy / dx).clamp(300.0, 720.0).round();
    if pw / ph > dx / dy {
        let c = (x.0 + x.1) / 2.0;
        let h = dy * pw / ph / 2.0;
        x = (c - h, c + h);
    } else {
        let c = (y.0 + y.1) / 2.0;
        let h = dx * ph / pw / 2.0;
        y = (c - h, c + h);
    }
    let height = TITLE_H + ph as u32 + 2 * margin + x_area;
    let root = SVGBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE)?;
    let title = format!("Footholds and terrain — {} (top view)", scenario_name(plan));
    let area = header(&root, &title, &[])?;
    let (main, panel) = area.split_horizontally(width - side);

    let mut chart = ChartBuilder::on(&main)
        .margin(margin)
        .x_label_area_size(x_area)
        .y_label_area_size(y_area)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)?;
    let (x_fmt, y_fmt) = (ticks(x, 10), ticks(y, 10));
    chart
        .configure_mesh()
        .bold_line_style(RGBColor(200, 200, 200))
        .light_line_style(TRANSPARENT)
        .x_labels(10)
        .y_labels(10)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style(font(LABEL_SIZE))
        .axis_desc_style(font(DESC_SIZE))
        .x_desc("x (m)")
        .y_desc("y (m)")
        .draw()?;

    // Regions, coloured by height.
    let z = span(regions.iter().map(|r| r.2), 0.0);
    let one_height = regions.iter().all(|r| (r.2 - regions[0].2).abs() < 1e-9);
    let t_of = |h: f64| {
        if one_height {
            0.5
        } else {
            (h - z.0) / (z.1 - z.0)
        }
    };
    let mut labels = Vec::new();
    for (name, pts, h) in &regions {
        let shown = clip(pts, x, y);
        if shown.len() < 3 {
            continue;
        }
        let c = height_color(t_of(*h));
        chart.draw_series(std::iter::once(Polygon::new(
            shown.clone(),
            c.mix(REGION_ALPHA).filled(),
        )))?;
        let mut closed = shown.clone();
        closed.push(shown[0]);
        chart.draw_series(std::iter::once(PathElement::new(closed, c.stroke_width(2))))?;
        // Name and height near the top edge, where the footholds rarely are.
        let xs = span(shown.iter().map(|p| p.0), 0.0);
        let ys = span(shown.iter().map(|p| p.1), 0.0);
        labels.push((name.clone(), *h, xs, ys));
    }

    // CoM path of the robust plan.
    draw_curve(&mut chart, &com, DARK, false)?;

    // Footholds per leg, in order.
    let mut legend = Vec::new();
    for (i, leg) in legs.iter().enumerate() {
        let own: Vec<&Footstep> = steps
            .iter()
            .copied()
            .filter(|f| &f.leg == leg && finite(&f.position))
            .collect();
        let (color, marker) = (leg_color(i), leg_marker(i));
        let pts: Vec<(f64, f64)> = own.iter().map(|f| (f.position[0], f.position[1])).collect();
        chart.draw_series(LineSeries::new(
            pts.iter().copied(),
            color.mix(0.8).stroke_width(2),
        ))?;
        for f in &own {
            draw_marker(
                &mut chart,
                (f.position[0], f.position[1]),
                marker,
                color,
                f.phase == 0,
            )?;
        }
        legend.push(Entry {
            label: format!(
                "{leg} ({} steps)",
                own.iter().filter(|f| f.phase > 0).count()
            ),
            color,
            key: Key::Marker {
                marker,
                hollow: false,
            },
        });
    }
    for (name, h, xs, ys) in labels {
        // Only where the label fits inside the visible part of the region.
        let (left, top) = chart.backend_coord(&(xs.0, ys.1));
        let (right, bottom) = chart.backend_coord(&(xs.1, ys.0));
        let (room, tall) = (right - left - 10, bottom - top - 10);
        let height = format!("z = {:.1} cm", h * 100.0);
        let one = format!("{name}: {height}");
        let lines: Vec<String> = if text_width(&one, LABEL_SIZE) <= room && tall >= 20 {
            vec![one]
        } else if text_width(&name, LABEL_SIZE).max(text_width(&height, LABEL_SIZE)) <= room
            && tall >= 40
        {
            vec![name, height]
        } else {
            Vec::new()
        };
        for (k, line) in lines.into_iter().enumerate() {
            root.draw(&Text::new(
                line,
                ((left + right) / 2, top + 6 + 18 * k as i32),
                font(LABEL_SIZE).pos(Pos::new(HPos::Center, VPos::Top)),
            ))?;
        }
    }
    if feet.is_empty() {
        chart.draw_series(std::iter::once(Text::new(
            "no footholds in this plan",
            ((x.0 + x.1) / 2.0, (y.0 + y.1) / 2.0),
            font(LEGEND_SIZE),
        )))?;
    }

    // Side panel: legend, then the height colour bar.
    legend.push(Entry {
        label: "initial stance".into(),
        color: DARK,
        key: Key::Marker {
            marker: Marker::Circle,
            hollow: true,
        },
    });
    legend.push(Entry::line("CoM (robust)", DARK, false));
    let mut yy = margin as i32 + 12;
    for e in &legend {
        draw_entry(&panel, e, 8, yy)?;
        yy += 26;
    }
    if !regions.is_empty() && !one_height {
        let (_, ph_panel) = panel.dim_in_pixel();
        let bar_top = (yy + 20).min(ph_panel as i32 - 120).max(0) as u32;
        let (_, bar) = panel.split_vertically(bar_top);
        let zc = (z.0 * 100.0, z.1 * 100.0);
        let bar_fmt = ticks(zc, 6);
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(8)
            .margin_bottom(margin + x_area)
            .margin_left(10)
            .margin_right(side as i32 - 10 - 66 - 36)
            .y_label_area_size(66)
            .build_cartesian_2d(0.0..1.0, zc.0..zc.1)?;
        cb.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_labels(6)
            .y_label_formatter(&bar_fmt)
            .label_style(font(LABEL_SIZE))
            .axis_desc_style(font(DESC_SIZE))
            .y_desc("region height z (cm)")
            .draw()?;
        let bands = 64;
        let band_color = |k: usize| {
            let h = zc.0 + (zc.1 - zc.0) * (k as f64 + 0.5) / bands as f64;
            tint(height_color(t_of(h / 100.0)), REGION_ALPHA)
        };
        cb.draw_series((0..bands).map(|k| {
            let h0 = zc.0 + (zc.1 - zc.0) * k as f64 / bands as f64;
            let h1 = zc.0 + (zc.1 - zc.0) * (k + 1) as f64 / bands as f64;
            Rectangle::new([(0.0, h0), (1.0, h1)], band_color(k).filled())
        }))?;
        cb.draw_series(std::iter::once(PathElement::new(
            vec![
                (0.0, zc.0),
                (1.0, zc.0),
                (1.0, zc.1),
                (0.0, zc.1),
                (0.0, zc.0),
            ],
            DARK.stroke_width(1),
        )))?;
        // Tick each region's height on the bar.
        for (_, _, h) in &regions {
            let hc = h * 100.0;
            cb.draw_series(std::iter::once(PathElement::new(
                vec![(0.0, hc), (1.0, hc)],
                height_color(t_of(*h)).stroke_width(2),
            )))?;
        }
    }
    root.present()?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// com.svg

fn com(plan: &Plan, path: &Path) -> DrawResult {
    let (width, panel_h) = (1000u32, 230u32);
    let root =
        SVGBackend::new(path, (width, TITLE_H + LEGEND_H + 3 * panel_h + 30)).into_drawing_area();
    root.fill(&WHITE)?;
    let legend = [
        Entry::line("robust (CWC, stage 2)", ROBUST, false),
        Entry::line("ZMP baseline", ZMP, true),
    ];
    let title = format!("Centre of mass over time — {}", scenario_name(plan));
    let area = header(&root, &title, &legend)?;
    let (top, rest) = area.split_vertically(panel_h);
    let (mid, bottom) = rest.split_vertically(panel_h);
    let t = time_span(plan);
    let (robust, zmp) = (&plan.motion.samples, &plan.zmp_baseline.samples);
    for (axis, panel) in [top, mid, bottom].iter().enumerate() {
        let r = series(robust, |s| s.com[axis]);
        let b = series(zmp, |s| s.com[axis]);
        let y = span(r.iter().chain(&b).map(|p| p.1), 0.08);
        let name = ["x", "y", "z"][axis];
        let x_desc = (axis == 2).then_some("time t (s)");
        let mut chart = time_chart(panel, t, y, &format!("CoM {name} (m)"), x_desc)?;
        draw_curve(&mut chart, &b, ZMP, true)?;
        draw_curve(&mut chart, &r, ROBUST, false)?;
    }
    root.present()?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// margin.svg

fn margin(plan: &Plan, path: &Path) -> DrawResult {
    let root = SVGBackend::new(path, (1000, 520)).into_drawing_area();
    root.fill(&WHITE)?;
    let (robust, zmp) = (&plan.motion.samples, &plan.zmp_baseline.samples);
    let r = series(robust, |s| s.cwc_margin);
    let b = series(zmp, |s| s.cwc_margin);
    let label = |name: &str, pts: &[(f64, f64)]| match min_of(pts.iter().map(|p| p.1)) {
        Some(m) => format!("{name} (min {} N)", ticks((0.0, 0.01), 10)(&m)),
        None => name.to_string(),
    };
    let legend = [
        Entry::line(label("robust (CWC)", &r), ROBUST, false),
        Entry::line(label("ZMP baseline", &b), ZMP, true),
        Entry::line("ε = 0", BLACK, false),
        Entry {
            label: "ε < 0: not robust".into(),
            color: INFEASIBLE,
            key: Key::Swatch,
        },
    ];
    let title = format!("CWC margin over time — {}", scenario_name(plan));
    let area = header(&root, &title, &legend)?;
    let t = time_span(plan);
    let y = span(r.iter().chain(&b).map(|p| p.1).chain([0.0]), 0.08);
    let mut chart = time_chart(&area, t, y, "CWC margin ε (N)", Some("time t (s)"))?;
    // Infeasible side shaded, zero line marked.
    chart.draw_series(std::iter::once(Rectangle::new(
        [(t.0, y.0), (t.1, 0.0)],
        INFEASIBLE.filled(),
    )))?;
    chart.draw_series(LineSeries::new(
        [(t.0, 0.0), (t.1, 0.0)],
        BLACK.stroke_width(2),
    ))?;
    draw_curve(&mut chart, &b, ZMP, true)?;
    draw_curve(&mut chart, &r, ROBUST, false)?;
    root.present()?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// momentum.svg

/// ‖k‖_{w,1} = Σₐ wₐ·|kₐ| with [`MOMENTUM_WEIGHTS`].
pub fn weighted_momentum_norm(k: &[f64; 3]) -> f64 {
    k.iter()
        .zip(MOMENTUM_WEIGHTS)
        .map(|(v, w)| w * v.abs())
        .sum()
}

fn momentum(plan: &Plan, path: &Path) -> DrawResult {
    let root = SVGBackend::new(path, (1000, 520)).into_drawing_area();
    root.fill(&WHITE)?;
    let samples = &plan.motion.samples;
    let norm = series(samples, |s| weighted_momentum_norm(&s.centroidal_momentum));
    let bound = series(samples, |s| s.momentum_bound.unwrap_or(f64::NAN));
    let mut legend = vec![Entry::line(
        "‖k_G‖_w,1 = Σₐ 10·|k_G,a| (robust plan)",
        ROBUST,
        false,
    )];
    if bound.iter().any(|p| p.1.is_finite()) {
        legend.push(Entry::line("bound s (planner, §4.3)", DARK, true));
        legend.push(Entry {
            label: "‖k_G‖_w,1 ≤ s".into(),
            color: BOUND_FILL,
            key: Key::Swatch,
        });
    }
    let title = format!(
        "Centroidal angular momentum and its bound — {}",
        scenario_name(plan)
    );
    let area = header(&root, &title, &legend)?;
    let t = time_span(plan);
    let (lo, hi) = span(norm.iter().chain(&bound).map(|p| p.1).chain([0.0]), 0.08);
    let mut chart = time_chart(
        &area,
        t,
        (lo.max(-0.02 * (hi - lo)), hi),
        "weighted norm ‖k_G‖_w,1 (kg·m²/s)",
        Some("time t (s)"),
    )?;
    // The bound as a shaded band under s, so the norm's curve stays visible on top of it.
    for seg in bound.split(|p| !(p.0.is_finite() && p.1.is_finite())) {
        if seg.len() > 1 {
            let mut band = seg.to_vec();
            band.push((seg[seg.len() - 1].0, 0.0));
            band.push((seg[0].0, 0.0));
            chart.draw_series(std::iter::once(Polygon::new(band, BOUND_FILL.filled())))?;
        }
    }
    draw_curve(&mut chart, &bound, DARK, true)?;
    draw_curve(&mut chart, &norm, ROBUST, false)?;
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner::contact::{ContactSolve, Phase};
    use planner::motion::MotionPlan;
    use planner::plan::{RegionInfo, RobotInfo};

    fn sample(t: f64, margin: f64) -> MotionSample {
        MotionSample {
            t,
            com: [0.1 * t, 0.01 * t.sin(), 0.13],
            com_velocity: [0.1, 0.0, 0.0],
            com_acceleration: [0.0; 3],
            angular_momentum: [0.0; 3],
            angular_momentum_rate: [0.0; 3],
            centroidal_momentum: [0.001 * t, -0.002, 0.0],
            momentum_bound: Some(0.05),
            contacts: Vec::new(),
            cwc_margin: margin,
            eps_in: margin,
            r_eq: 0.0,
        }
    }

    fn motion(margins: &[f64]) -> MotionPlan {
        MotionPlan {
            seconds: 0.0,
            build_seconds: 0.0,
            status: "optimal".into(),
            objective: 0.0,
            variables: 0,
            constraints: 0,
            samples: margins
                .iter()
                .enumerate()
                .map(|(k, &m)| sample(0.1 * k as f64, m))
                .collect(),
        }
    }

    fn tiny_plan() -> Plan {
        let legs: Vec<String> = ["FL", "FR", "BL", "BR"].map(String::from).to_vec();
        let mut footsteps = Vec::new();
        for block in 0..3 {
            for (i, leg) in legs.iter().enumerate() {
                footsteps.push(Footstep {
                    index: block * 4 + i,
                    leg: leg.clone(),
                    leg_index: i,
                    position: [
                        0.1 * block as f64 + if i < 2 { 0.1 } else { -0.1 },
                        if i % 2 == 0 { 0.07 } else { -0.07 },
                        0.0,
                    ],
                    yaw: 0.0,
                    region: "ground".into(),
                    phase: if block == 0 {
                        0
                    } else {
                        2 * block - 1 + usize::from(i == 1 || i == 2)
                    },
                    plan: 0,
                });
            }
        }
        let phases = (1..=4)
            .map(|k| Phase {
                index: k,
                swing: if k % 2 == 1 {
                    vec!["FL".into(), "BR".into()]
                } else {
                    vec!["FR".into(), "BL".into()]
                },
            })
            .collect();
        Plan {
            format: planner::plan::PLAN_FORMAT.into(),
            scenario: "tiny".into(),
            robot: RobotInfo {
                name: "littledog".into(),
                legs,
                mass: 2.7,
            },
            friction: 1.0,
            friction_edges: 4,
            regions: vec![RegionInfo {
                name: "ground".into(),
                vertices: vec![
                    [-1.0, -1.0, 0.0],
                    [2.0, -1.0, 0.0],
                    [2.0, 1.0, 0.0],
                    [-1.0, 1.0, 0.0],
                ],
                normal: [0.0, 0.0, 1.0],
            }],
            footsteps,
            phases,
            contact_solves: vec![ContactSolve {
                plan: 0,
                backend: "test".into(),
                status: "optimal".into(),
                objective: 0.0,
                best_bound: 0.0,
                gap: 0.0,
                seconds: 0.0,
                nodes: 0,
                variables: 0,
                constraints: 0,
                integers: 0,
            }],
            motion: motion(&[1.0, 0.5, 0.8, 1.2]),
            zmp_baseline: motion(&[0.9, -0.3, 0.2, 1.0]),
            zmp_kind: planner::ZmpKind::Tracking,
            zmp_support_polygon: None,
            goal_reached: true,
            shortfall: None,
            swing: Vec::new(),
        }
    }

    fn temp_dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("strider-plots-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn plots_writes_five_svgs_with_their_labels() {
        let dir = temp_dir("labels");
        let paths = write_plots(&tiny_plan(), &dir).unwrap();
        assert_eq!(paths.len(), 5);
        let expect: [&[&str]; 5] = [
            &["Gait phase diagram", "gait phase", "FL", "BR"],
            &[
                "Footholds and terrain",
                "x (m)",
                "y (m)",
                "ground: z = 0.0 cm",
                "FR (2 steps)",
            ],
            &[
                "Centre of mass",
                "CoM x (m)",
                "CoM z (m)",
                "time t (s)",
                "ZMP baseline",
            ],
            &["CWC margin", "CWC margin ε (N)", "min -0.300 N", "ε = 0"],
            &["Centroidal angular momentum", "bound s", "kg·m²/s"],
        ];
        for (path, words) in paths.iter().zip(expect) {
            let svg = std::fs::read_to_string(path).unwrap();
            assert!(svg.starts_with("<svg"), "{}", path.display());
            for w in words {
                assert!(svg.contains(w), "{} lacks `{w}`", path.display());
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn plots_survive_an_empty_or_degenerate_plan() {
        let dir = temp_dir("empty");
        let mut plan = tiny_plan();
        plan.footsteps.clear();
        plan.phases.clear();
        plan.regions.clear();
        plan.motion.samples.clear();
        plan.zmp_baseline = motion(&[f64::NAN, f64::INFINITY]);
        assert_eq!(write_plots(&plan, &dir).unwrap().len(), 5);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn plots_name_the_file_that_fails() {
        let file = temp_dir("not-a-dir");
        std::fs::write(&file, "x").unwrap();
        let err = write_plots(&tiny_plan(), &file.join("sub")).unwrap_err();
        assert!(err.contains("sub"), "{err}");
        let _ = std::fs::remove_file(&file);
    }

    #[test]
    fn plots_weighted_norm_is_ten_times_l1() {
        assert!((weighted_momentum_norm(&[0.1, -0.2, 0.3]) - 6.0).abs() < 1e-12);
    }

    fn polygon_area(poly: &[(f64, f64)]) -> f64 {
        let n = poly.len();
        (0..n)
            .map(|k| {
                let (a, b) = (poly[k], poly[(k + 1) % n]);
                a.0 * b.1 - b.0 * a.1
            })
            .sum::<f64>()
            .abs()
            / 2.0
    }

    #[test]
    fn plots_clip_keeps_the_inside() {
        let square = [(-1.0, -1.0), (3.0, -1.0), (3.0, 3.0), (-1.0, 3.0)];
        let c = clip(&square, (0.0, 1.0), (0.0, 2.0));
        assert!((polygon_area(&c) - 2.0).abs() < 1e-12, "{c:?}");
    }
}

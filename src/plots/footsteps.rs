//! `footsteps.svg`: a top view (equal x/y scale) of the safe regions, filled with a colour that
//! encodes their height (colour bar in the side panel, each region labelled with its name and
//! height where the label fits), the footholds of each leg in the leg's own colour and marker,
//! joined in order (the initial stance hollow), and the robust plan's CoM path.
//!
//! Drawn in steps: [`MapData`] gathers what is shown, [`view`] and [`equal_scale`] choose the
//! ranges, then the regions, the CoM path, the footholds, the region labels and the side panel
//! (legend and colour bar) are drawn in that order.

use super::chart::{leg_names, scenario_name, Area, Chart, DrawResult};
use super::legend::{draw_entry, header, text_width, Entry};
use super::series::{draw_curve, span, ticks};
use super::style::{draw_marker, font, height_color, leg_color, leg_marker, tint, Marker, DARK};
use super::style::{DESC_SIZE, LABEL_SIZE, LEGEND_SIZE, TITLE_H};
use planner::contact::Footstep;
use planner::Plan;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// Opacity of the region fills: light, so the grid and the footholds show.
const REGION_ALPHA: f64 = 0.35;

/// Width of the whole plot (px).
const WIDTH: u32 = 1150;
/// Width of the side panel (legend and colour bar, px).
const SIDE: u32 = 230;
/// Margin around the map (px).
const MARGIN: u32 = 14;
/// Room for the y tick labels and description (px).
const Y_AREA: u32 = 72;
/// Room for the x tick labels and description (px).
const X_AREA: u32 = 55;

/// An axis range `(lo, hi)`.
type Range = (f64, f64);

/// A polygon in the xy plane.
type Outline = Vec<(f64, f64)>;

/// A safe region seen from above.
struct Region {
    /// Its name in the scenario.
    name: String,
    /// Its finite vertices, projected on the xy plane.
    outline: Outline,
    /// The mean height of its vertices (m).
    z: f64,
}

/// What the map shows, gathered from the plan.
struct MapData<'p> {
    /// Leg names, the robot's order first.
    legs: Vec<String>,
    /// The footsteps, by index.
    steps: Vec<&'p Footstep>,
    /// The finite footholds, xy.
    feet: Vec<(f64, f64)>,
    /// The robust plan's CoM path, xy.
    com: Vec<(f64, f64)>,
    /// The safe regions.
    regions: Vec<Region>,
}

/// Whether every coordinate of `p` is finite.
fn finite(p: &[f64; 3]) -> bool {
    p.iter().all(|v| v.is_finite())
}

impl<'p> MapData<'p> {
    /// Gathers the map's contents from `plan`.
    fn of(plan: &'p Plan) -> MapData<'p> {
        let mut steps: Vec<&Footstep> = plan.footsteps.iter().collect();
        steps.sort_by_key(|f| f.index);
        let feet = steps
            .iter()
            .filter(|f| finite(&f.position))
            .map(|f| (f.position[0], f.position[1]))
            .collect();
        let com = plan
            .motion
            .samples
            .iter()
            .map(|s| (s.com[0], s.com[1]))
            .collect();
        let regions = plan
            .regions
            .iter()
            .map(|r| {
                let outline = r
                    .vertices
                    .iter()
                    .filter(|v| finite(v))
                    .map(|v| (v[0], v[1]))
                    .collect();
                let z = r.vertices.iter().map(|v| v[2]).filter(|z| z.is_finite());
                let z = z.clone().sum::<f64>() / z.count().max(1) as f64;
                Region {
                    name: r.name.clone(),
                    outline,
                    z,
                }
            })
            .collect();
        MapData {
            legs: leg_names(plan),
            steps,
            feet,
            com,
            regions,
        }
    }
}

/// The view: the footholds and the CoM path, padded, with the regions near them shown whole (all
/// regions when there are neither).
fn view(data: &MapData) -> (Range, Range) {
    let core: Vec<(f64, f64)> = data.feet.iter().chain(&data.com).copied().collect();
    if core.is_empty() {
        let all = data.regions.iter().flat_map(|r| r.outline.iter().copied());
        return (
            span(all.clone().map(|p| p.0), 0.05),
            span(all.map(|p| p.1), 0.05),
        );
    }
    let (x, y) = (
        span(core.iter().map(|p| p.0), 0.0),
        span(core.iter().map(|p| p.1), 0.0),
    );
    let pad = 0.12;
    let (mut x, mut y) = ((x.0 - pad, x.1 + pad), (y.0 - pad, y.1 + pad));
    let (nx, ny) = ((x.0 - 0.4, x.1 + 0.4), (y.0 - 0.4, y.1 + 0.4));
    for r in &data.regions {
        let pts = &r.outline;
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
}

/// Equal scale on both axes: picks the map's height (px) from the view's aspect ratio, then
/// widens the shorter range to fill the plotting area. Returns the ranges and the height.
fn equal_scale(mut x: Range, mut y: Range) -> (Range, Range, f64) {
    let pw = (WIDTH - SIDE - 2 * MARGIN - Y_AREA) as f64;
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
    (x, y, ph)
}

/// Maps a region height to the colour map's `[0, 1]`.
struct HeightScale {
    /// The heights' range (m).
    z: Range,
    /// All regions at one height (or none): everything maps to the middle.
    one_height: bool,
}

impl HeightScale {
    /// The scale of `regions`' heights.
    fn of(regions: &[Region]) -> HeightScale {
        HeightScale {
            z: span(regions.iter().map(|r| r.z), 0.0),
            one_height: regions.iter().all(|r| (r.z - regions[0].z).abs() < 1e-9),
        }
    }

    /// Height `h` (m) on the colour map.
    fn t(&self, h: f64) -> f64 {
        if self.one_height {
            0.5
        } else {
            (h - self.z.0) / (self.z.1 - self.z.0)
        }
    }
}

/// A region's label to place: name, height (m), and the x and y ranges of its visible part.
type Label = (String, f64, Range, Range);

/// Draws the map of `plan` into `path`.
pub(super) fn footsteps(plan: &Plan, path: &Path) -> DrawResult {
    let data = MapData::of(plan);
    let (x, y) = view(&data);
    let (x, y, ph) = equal_scale(x, y);
    let height = TITLE_H + ph as u32 + 2 * MARGIN + X_AREA;
    let root = SVGBackend::new(path, (WIDTH, height)).into_drawing_area();
    root.fill(&WHITE)?;
    let title = format!("Footholds and terrain — {} (top view)", scenario_name(plan));
    let area = header(&root, &title, &[])?;
    let (main, panel) = area.split_horizontally(WIDTH - SIDE);
    let mut chart = map_chart(&main, x, y)?;
    let scale = HeightScale::of(&data.regions);
    let labels = draw_regions(&mut chart, &data.regions, &scale, x, y)?;
    draw_curve(&mut chart, &data.com, DARK, false)?;
    let legend = draw_footholds(&mut chart, &data)?;
    draw_region_labels(&root, &chart, labels)?;
    if data.feet.is_empty() {
        chart.draw_series(std::iter::once(Text::new(
            "no footholds in this plan",
            ((x.0 + x.1) / 2.0, (y.0 + y.1) / 2.0),
            font(LEGEND_SIZE),
        )))?;
    }
    draw_side_panel(&panel, legend, &data.regions, &scale)?;
    root.present()?;
    Ok(())
}

/// The map's axes over `x` × `y` (m), with a light grid.
fn map_chart<'a, 'b>(
    area: &'a Area<'b>,
    x: Range,
    y: Range,
) -> Result<Chart<'a, 'b>, Box<dyn std::error::Error>> {
    let mut chart = ChartBuilder::on(area)
        .margin(MARGIN)
        .x_label_area_size(X_AREA)
        .y_label_area_size(Y_AREA)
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
    Ok(chart)
}

/// Draws the regions' visible parts, coloured by height; returns their labels to place.
fn draw_regions(
    chart: &mut Chart,
    regions: &[Region],
    scale: &HeightScale,
    x: Range,
    y: Range,
) -> Result<Vec<Label>, Box<dyn std::error::Error>> {
    let mut labels = Vec::new();
    for r in regions {
        let shown = clip(&r.outline, x, y);
        if shown.len() < 3 {
            continue;
        }
        let c = height_color(scale.t(r.z));
        chart.draw_series(std::iter::once(Polygon::new(
            shown.clone(),
            c.mix(REGION_ALPHA).filled(),
        )))?;
        let mut closed = shown.clone();
        closed.push(shown[0]);
        chart.draw_series(std::iter::once(PathElement::new(closed, c.stroke_width(2))))?;
        let xs = span(shown.iter().map(|p| p.0), 0.0);
        let ys = span(shown.iter().map(|p| p.1), 0.0);
        labels.push((r.name.clone(), r.z, xs, ys));
    }
    Ok(labels)
}

/// Draws each leg's footholds in order, joined (the initial stance hollow); returns the legs'
/// legend entries.
fn draw_footholds(
    chart: &mut Chart,
    data: &MapData,
) -> Result<Vec<Entry>, Box<dyn std::error::Error>> {
    let mut legend = Vec::new();
    for (i, leg) in data.legs.iter().enumerate() {
        let own: Vec<&Footstep> = data
            .steps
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
            let at = (f.position[0], f.position[1]);
            draw_marker(chart, at, marker, color, f.phase == 0)?;
        }
        let steps = own.iter().filter(|f| f.phase > 0).count();
        legend.push(Entry::marker(
            format!("{leg} ({steps} steps)"),
            color,
            marker,
            false,
        ));
    }
    Ok(legend)
}

/// Writes each region's name and height near the top of its visible part, on one line or two,
/// where it fits (else not at all).
fn draw_region_labels(root: &Area, chart: &Chart, labels: Vec<Label>) -> DrawResult {
    for (name, h, xs, ys) in labels {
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
    Ok(())
}

/// The side panel: the legs' `legend`, the initial stance and the CoM entries, then the height
/// colour bar when the regions have more than one height.
fn draw_side_panel(
    panel: &Area,
    mut legend: Vec<Entry>,
    regions: &[Region],
    scale: &HeightScale,
) -> DrawResult {
    legend.push(Entry::marker("initial stance", DARK, Marker::Circle, true));
    legend.push(Entry::line("CoM (robust)", DARK, false));
    let mut yy = MARGIN as i32 + 12;
    for e in &legend {
        draw_entry(panel, e, 8, yy)?;
        yy += 26;
    }
    if !regions.is_empty() && !scale.one_height {
        let (_, ph_panel) = panel.dim_in_pixel();
        let bar_top = (yy + 20).min(ph_panel as i32 - 120).max(0) as u32;
        let (_, bar) = panel.split_vertically(bar_top);
        draw_colour_bar(&bar, regions, scale)?;
    }
    Ok(())
}

/// The height colour bar (cm) on `bar`, with a tick at each region's height.
fn draw_colour_bar(bar: &Area, regions: &[Region], scale: &HeightScale) -> DrawResult {
    let zc = (scale.z.0 * 100.0, scale.z.1 * 100.0);
    let bar_fmt = ticks(zc, 6);
    let mut cb = ChartBuilder::on(bar)
        .margin_top(8)
        .margin_bottom(MARGIN + X_AREA)
        .margin_left(10)
        .margin_right(SIDE as i32 - 10 - 66 - 36)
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
    let level = |k: usize| zc.0 + (zc.1 - zc.0) * k as f64 / bands as f64;
    let band_color = |k: usize| {
        let h = zc.0 + (zc.1 - zc.0) * (k as f64 + 0.5) / bands as f64;
        tint(height_color(scale.t(h / 100.0)), REGION_ALPHA)
    };
    cb.draw_series((0..bands).map(|k| {
        Rectangle::new(
            [(0.0, level(k)), (1.0, level(k + 1))],
            band_color(k).filled(),
        )
    }))?;
    let frame = vec![
        (0.0, zc.0),
        (1.0, zc.0),
        (1.0, zc.1),
        (0.0, zc.1),
        (0.0, zc.0),
    ];
    cb.draw_series(std::iter::once(PathElement::new(
        frame,
        DARK.stroke_width(1),
    )))?;
    for r in regions {
        let hc = r.z * 100.0;
        cb.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, hc), (1.0, hc)],
            height_color(scale.t(r.z)).stroke_width(2),
        )))?;
    }
    Ok(())
}

/// Sutherland–Hodgman clipping of a polygon to the rectangle `[x0, x1] × [y0, y1]`.
fn clip(poly: &[(f64, f64)], (x0, x1): Range, (y0, y1): Range) -> Vec<(f64, f64)> {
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

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn plots_equal_scale_gives_both_axes_one_scale() {
        let (x, y, ph) = equal_scale((0.0, 2.0), (0.0, 0.1));
        let pw = (WIDTH - SIDE - 2 * MARGIN - Y_AREA) as f64;
        assert_eq!(ph, 300.0);
        assert!(
            ((x.1 - x.0) / pw - (y.1 - y.0) / ph).abs() < 1e-12,
            "{x:?} {y:?}"
        );
        assert_eq!(x, (0.0, 2.0));
    }
}

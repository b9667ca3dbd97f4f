//! `terrain.svg`, written by `strider terrain`: the height map seen from above (cells coloured by
//! height on a viridis scale, unknown cells light grey, with a colour bar), and the extracted safe
//! regions drawn on it (outline, light fill, name). Big maps are drawn in blocks of cells (at
//! most [`MAX_BLOCKS`] a side, each the mean of its known cells) to keep the file small.

use planner::scenario::Region;
use planner::terrain::HeightMap;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::error::Error;
use std::path::Path;

/// Most blocks drawn along either side of the map.
pub const MAX_BLOCKS: usize = 160;

const FONT: &str = "sans-serif";
const UNKNOWN: RGBColor = RGBColor(225, 225, 225);

/// Writes the height map with `regions` drawn on it to `path`. An error names what failed.
pub fn write_terrain_svg(
    map: &HeightMap,
    regions: &[Region],
    title: &str,
    path: &Path,
) -> Result<(), String> {
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        draw(map, regions, title, path)
    }));
    match outcome {
        Ok(Ok(())) => Ok(()),
        Ok(Err(e)) => Err(format!("{}: {e}", path.display())),
        Err(_) => Err(format!("{}: the plotting library failed", path.display())),
    }
}

/// The plotting area of `draw`: the chart in map coordinates.
type MapChart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The map's extent: `x = (x0, x1)`, `y = (y0, y1)` and the height range `z = (zlo, zhi)`.
struct Extent {
    x: (f64, f64),
    y: (f64, f64),
    z: (f64, f64),
}

fn extent(map: &HeightMap) -> Extent {
    let (w, h) = (map.width(), map.height());
    let res = map.resolution();
    let [x0, y0] = map.origin();
    Extent {
        x: (x0, x0 + w as f64 * res),
        y: (y0, y0 + h as f64 * res),
        z: map.height_span().unwrap_or((0.0, 1.0)),
    }
}

/// Draws the map (cells, regions, colour bar) and writes the file.
fn draw(
    map: &HeightMap,
    regions: &[Region],
    title: &str,
    path: &Path,
) -> Result<(), Box<dyn Error>> {
    let ext = extent(map);
    let ((x0, x1), (y0, y1)) = (ext.x, ext.y);
    // Equal scale: the plotting area's aspect follows the map's.
    let (plot_w, bar_w, margin, label_area) = (900u32, 120u32, 16u32, 60u32);
    let aspect = (y1 - y0) / (x1 - x0);
    let plot_h = ((plot_w - label_area) as f64 * aspect).clamp(200.0, 900.0) as u32 + label_area;
    let root = SVGBackend::new(path, (plot_w + bar_w, plot_h + 50)).into_drawing_area();
    root.fill(&WHITE)?;
    let (main, bar) = root.split_horizontally(plot_w);
    let mut chart = ChartBuilder::on(&main)
        .caption(title, (FONT, 20))
        .margin(margin)
        .x_label_area_size(label_area / 2 + 10)
        .y_label_area_size(label_area)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .label_style((FONT, 13))
        .draw()?;
    draw_cells(&mut chart, map, ext.z)?;
    draw_regions(&mut chart, regions)?;
    draw_colour_bar(&bar, plot_h, ext.z)?;
    root.present()?;
    Ok(())
}

/// The cells in blocks of at most [`MAX_BLOCKS`] a side, each coloured by the mean of its known
/// cells (grey when none is known).
fn draw_cells(
    chart: &mut MapChart,
    map: &HeightMap,
    (zlo, zhi): (f64, f64),
) -> Result<(), Box<dyn Error>> {
    let (w, h) = (map.width(), map.height());
    let res = map.resolution();
    let [x0, y0] = map.origin();
    let zspan = if zhi > zlo { zhi - zlo } else { 1.0 };
    let b = w.max(h).div_ceil(MAX_BLOCKS).max(1);
    for bj in (0..h).step_by(b) {
        for bi in (0..w).step_by(b) {
            let (mut sum, mut n) = (0.0, 0usize);
            for j in bj..(bj + b).min(h) {
                for i in bi..(bi + b).min(w) {
                    let z = map.get(i, j);
                    if z.is_finite() {
                        sum += z;
                        n += 1;
                    }
                }
            }
            let color = if n == 0 {
                UNKNOWN
            } else {
                crate::plots::height_color((sum / n as f64 - zlo) / zspan)
            };
            let (ax, ay) = (x0 + bi as f64 * res, y0 + bj as f64 * res);
            let (bx, by) = (
                x0 + (bi + b).min(w) as f64 * res,
                y0 + (bj + b).min(h) as f64 * res,
            );
            chart.draw_series(std::iter::once(Rectangle::new(
                [(ax, ay), (bx, by)],
                color.filled(),
            )))?;
        }
    }
    Ok(())
}

/// Every region: light fill, red outline, its name and height at its vertices' mean.
fn draw_regions(chart: &mut MapChart, regions: &[Region]) -> Result<(), Box<dyn Error>> {
    for r in regions {
        let pts: Vec<(f64, f64)> = r.vertices().iter().map(|v| (v[0], v[1])).collect();
        chart.draw_series(std::iter::once(Polygon::new(
            pts.clone(),
            WHITE.mix(0.35).filled(),
        )))?;
        let mut closed = pts.clone();
        closed.push(pts[0]);
        chart.draw_series(std::iter::once(PathElement::new(
            closed,
            RGBColor(200, 30, 30).stroke_width(2),
        )))?;
        let n = pts.len() as f64;
        let c = pts
            .iter()
            .fold((0.0, 0.0), |s, p| (s.0 + p.0 / n, s.1 + p.1 / n));
        let label = format!("{} z={:.3}", r.name(), r.height_at(c.0, c.1));
        chart.draw_series(std::iter::once(Text::new(
            label,
            c,
            (FONT, 11)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Center)),
        )))?;
    }
    Ok(())
}

/// The colour bar beside the map: 50 bands from `zlo` to `zhi`, and the unknown-cell swatch.
fn draw_colour_bar(
    bar: &DrawingArea<SVGBackend, Shift>,
    plot_h: u32,
    (zlo, zhi): (f64, f64),
) -> Result<(), Box<dyn Error>> {
    let steps = 50;
    let (top, bottom) = (60i32, plot_h as i32 - 40);
    for k in 0..steps {
        let t0 = k as f64 / steps as f64;
        let ya = bottom - ((bottom - top) as f64 * (k + 1) as f64 / steps as f64) as i32;
        let yb = bottom - ((bottom - top) as f64 * t0) as i32;
        bar.draw(&Rectangle::new(
            [(20, ya), (45, yb)],
            crate::plots::height_color(t0 + 0.5 / steps as f64).filled(),
        ))?;
    }
    let style = (FONT, 13).into_font().color(&BLACK);
    bar.draw(&Text::new(format!("{zhi:.3} m"), (50, top), style.clone()))?;
    bar.draw(&Text::new(
        format!("{zlo:.3} m"),
        (50, bottom - 12),
        style.clone(),
    ))?;
    bar.draw(&Text::new("height", (10, top - 25), style.clone()))?;
    bar.draw(&Rectangle::new(
        [(20, bottom + 12), (45, bottom + 28)],
        UNKNOWN.filled(),
    ))?;
    bar.draw(&Text::new("unknown", (50, bottom + 13), style))?;
    Ok(())
}

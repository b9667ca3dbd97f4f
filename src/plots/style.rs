//! The plots' look: fonts and strip sizes, colours (series, legs, the height colour map) and the
//! leg markers, with the two ways of drawing a marker (at a pixel, at a data point).

use super::chart::{Area, Chart, DrawResult};
use plotters::prelude::*;

/// The font family of every text (kept as SVG text: whatever displays the file picks the font).
pub(super) const FONT: &str = "sans-serif";
/// Font size of a plot's title.
pub(super) const TITLE_SIZE: f64 = 22.0;
/// Font size of the axis descriptions.
pub(super) const DESC_SIZE: f64 = 16.0;
/// Font size of tick labels and region labels.
pub(super) const LABEL_SIZE: f64 = 14.0;
/// Font size of legend entries and notes.
pub(super) const LEGEND_SIZE: f64 = 15.0;
/// Height of the title strip (px).
pub(super) const TITLE_H: u32 = 44;
/// Height of the legend row below the title (px).
pub(super) const LEGEND_H: u32 = 30;

/// The robust plan's colour.
pub(super) const ROBUST: RGBColor = RGBColor(31, 119, 180);
/// The ZMP baseline's colour.
pub(super) const ZMP: RGBColor = RGBColor(230, 85, 13);
/// Grid lines.
pub(super) const GRID: RGBColor = RGBColor(215, 215, 215);
/// Dark grey: swing cells, the CoM path, bounds and boundaries.
pub(super) const DARK: RGBColor = RGBColor(60, 60, 60);
/// Fill under the momentum bound s.
pub(super) const BOUND_FILL: RGBColor = RGBColor(222, 222, 222);
/// Background of the negative-margin half plane.
pub(super) const INFEASIBLE: RGBColor = RGBColor(250, 226, 226);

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

/// The colour of leg `i` (the robot's order).
pub(super) fn leg_color(i: usize) -> RGBColor {
    LEG_COLORS[i % LEG_COLORS.len()]
}

/// The marker of leg `i` (the robot's order).
pub(super) fn leg_marker(i: usize) -> Marker {
    LEG_MARKERS[i % LEG_MARKERS.len()]
}

/// A text style of the plots' font at `size`, in black.
pub(super) fn font(size: f64) -> TextStyle<'static> {
    (FONT, size).into_font().color(&BLACK)
}

/// A sequential colour map (viridis anchors), `t ∈ [0, 1]`.
pub(crate) fn height_color(t: f64) -> RGBColor {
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

/// `c` at opacity `amount` over white (what a region fill looks like).
pub(super) fn tint(c: RGBColor, amount: f64) -> RGBColor {
    let m = |v: u8| (v as f64 + (255.0 - v as f64) * (1.0 - amount)).round() as u8;
    RGBColor(m(c.0), m(c.1), m(c.2))
}

/// A point marker: a regular polygon, drawn filled (or hollow) with a 2 px outline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Marker {
    /// A 16-gon.
    Circle,
    /// A triangle, point up.
    Triangle,
    /// A square.
    Square,
    /// A square on its corner.
    Diamond,
    /// A triangle, point down.
    InvTriangle,
    /// A pentagon, point up.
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

/// Draws `marker` centred on pixel `at` of `area`.
pub(super) fn draw_marker_px(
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
pub(super) fn draw_marker(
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

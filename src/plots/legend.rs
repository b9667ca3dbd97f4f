//! Legends and the title strip: an [`Entry`] is a key (line, marker or swatch) and its label;
//! [`header`] draws a plot's title and one centred legend row; [`draw_entry`] draws one entry
//! anywhere (the footstep map's side panel).

use super::chart::{Area, DrawResult};
use super::style::{draw_marker_px, font, Marker, LEGEND_H, LEGEND_SIZE, TITLE_H, TITLE_SIZE};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::error::Error;

/// How a legend entry shows its series.
#[derive(Clone, Copy, Debug)]
pub(super) enum Key {
    /// A line, solid or dashed.
    Line {
        /// Dashed rather than solid.
        dashed: bool,
    },
    /// A marker on a thin line.
    Marker {
        /// The marker.
        marker: Marker,
        /// Drawn hollow (white fill).
        hollow: bool,
    },
    /// A filled box.
    Swatch,
}

/// One legend entry.
#[derive(Clone, Debug)]
pub(super) struct Entry {
    /// The text after the key.
    pub(super) label: String,
    /// The key's colour.
    pub(super) color: RGBColor,
    /// How the key looks.
    pub(super) key: Key,
}

impl Entry {
    /// An entry keyed by a solid or dashed line.
    pub(super) fn line(label: impl Into<String>, color: RGBColor, dashed: bool) -> Entry {
        Entry {
            label: label.into(),
            color,
            key: Key::Line { dashed },
        }
    }

    /// An entry keyed by a marker on a thin line.
    pub(super) fn marker(
        label: impl Into<String>,
        color: RGBColor,
        marker: Marker,
        hollow: bool,
    ) -> Entry {
        Entry {
            label: label.into(),
            color,
            key: Key::Marker { marker, hollow },
        }
    }

    /// An entry keyed by a filled box.
    pub(super) fn swatch(label: impl Into<String>, color: RGBColor) -> Entry {
        Entry {
            label: label.into(),
            color,
            key: Key::Swatch,
        }
    }
}

/// Width of an entry's key (px).
const KEY_W: i32 = 36;

/// Rough width of `text` in pixels at `size` (SVG has no font metrics).
pub(super) fn text_width(text: &str, size: f64) -> i32 {
    (text.chars().count() as f64 * size * 0.55).round() as i32
}

/// Width of `e` in a legend row: key, gap, label and the space before the next entry.
fn entry_width(e: &Entry) -> i32 {
    KEY_W + 8 + text_width(&e.label, LEGEND_SIZE) + 26
}

/// Draws the key of `e` with its left end at pixel `(x, y)` and its label after it.
pub(super) fn draw_entry(area: &Area, e: &Entry, x: i32, y: i32) -> DrawResult {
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
pub(super) fn header<'a>(
    root: &Area<'a>,
    title: &str,
    legend: &[Entry],
) -> Result<Area<'a>, Box<dyn Error>> {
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

//! `phases.svg`: the gait phase diagram (the paper's Figs. 9/11) — one row per leg, one column per
//! gait phase, a filled cell where that leg swings, and dashed lines where one receding stage-1
//! plan hands over to the next.

use super::chart::{leg_names, scenario_name, Area, Chart, DrawResult};
use super::legend::{header, Entry};
use super::style::{font, DARK, DESC_SIZE, GRID, LABEL_SIZE, LEGEND_H, LEGEND_SIZE, TITLE_H};
use planner::Plan;
use plotters::prelude::*;
use std::error::Error;
use std::path::Path;

/// Gap between a swing cell and its grid lines, in cells.
const CELL_INSET: f64 = 0.08;

/// Draws the phase diagram of `plan` into `path`.
pub(super) fn phases(plan: &Plan, path: &Path) -> DrawResult {
    let legs = leg_names(plan);
    let n = legs.len().max(1);
    let cols = plan.phases.len().max(1);
    let width = (200 + 34 * cols).clamp(720, 1800) as u32;
    let height = TITLE_H + LEGEND_H + 46 * n as u32 + 80;
    let root = SVGBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE)?;
    let boundaries = receding_boundaries(plan);
    let area = phases_header(&root, plan, !boundaries.is_empty())?;
    let mut chart = phase_chart(&area, &legs, cols)?;
    draw_grid(&mut chart, n, cols)?;
    draw_swings(&mut chart, plan, &legs)?;
    for &k in &boundaries {
        let x = k as f64 - 0.5;
        chart.draw_series(DashedLineSeries::new(
            [(x, -0.5), (x, n as f64 - 0.5)],
            7,
            5,
            DARK.stroke_width(2),
        ))?;
    }
    if plan.phases.is_empty() {
        chart.draw_series(std::iter::once(Text::new(
            "no gait phases in this plan",
            (0.6, (n as f64 - 1.0) / 2.0),
            font(LEGEND_SIZE),
        )))?;
    }
    root.present()?;
    Ok(())
}

/// The phases `k` that start a new receding plan: phase `k − 1`'s footsteps belong to another
/// plan than phase `k`'s.
fn receding_boundaries(plan: &Plan) -> Vec<usize> {
    let plan_of = |k: usize| plan.footsteps.iter().find(|f| f.phase == k).map(|f| f.plan);
    (2..=plan.phases.len())
        .filter(|&k| matches!((plan_of(k - 1), plan_of(k)), (Some(a), Some(b)) if a != b))
        .collect()
}

/// The title (scenario, phase and plan counts) and the legend, the boundary entry only when
/// there are `boundaries`; returns the area left for the diagram.
fn phases_header<'a>(
    root: &Area<'a>,
    plan: &Plan,
    boundaries: bool,
) -> Result<Area<'a>, Box<dyn Error>> {
    let mut legend = vec![Entry::swatch("leg swings", DARK)];
    if boundaries {
        legend.push(Entry::line("start of the next receding plan", DARK, true));
    }
    let plans = plan.contact_solves.len();
    let title = format!(
        "Gait phase diagram — {} ({} phases, {} plan{})",
        scenario_name(plan),
        plan.phases.len(),
        plans.max(1),
        if plans > 1 { "s" } else { "" }
    );
    header(root, &title, &legend)
}

/// The diagram's axes: phases 1..=`cols` along x, `legs` top to bottom along y.
fn phase_chart<'a, 'b>(
    area: &'a Area<'b>,
    legs: &[String],
    cols: usize,
) -> Result<Chart<'a, 'b>, Box<dyn Error>> {
    let n = legs.len().max(1);
    let mut chart = ChartBuilder::on(area)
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
    let y_fmt = |v: &f64| {
        let k = v.round();
        if (v - k).abs() < 1e-6 && k >= 0.0 && (k as usize) < n {
            legs.get(n - 1 - k as usize).cloned().unwrap_or_default()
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
    Ok(chart)
}

/// Light grid: one cell per (leg, phase), `n` legs by `cols` phases.
fn draw_grid(chart: &mut Chart, n: usize, cols: usize) -> DrawResult {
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
    Ok(())
}

/// A filled cell for every leg swinging in every phase (leg `i` of `legs` on row `n − 1 − i`).
fn draw_swings(chart: &mut Chart, plan: &Plan, legs: &[String]) -> DrawResult {
    let n = legs.len().max(1);
    for (k, ph) in plan.phases.iter().enumerate() {
        let x = (k + 1) as f64;
        for leg in &ph.swing {
            let Some(i) = legs.iter().position(|l| l == leg) else {
                continue;
            };
            let y = (n - 1 - i) as f64;
            chart.draw_series(std::iter::once(Rectangle::new(
                [
                    (x - 0.5 + CELL_INSET, y - 0.5 + CELL_INSET),
                    (x + 0.5 - CELL_INSET, y + 0.5 - CELL_INSET),
                ],
                DARK.filled(),
            )))?;
        }
    }
    Ok(())
}

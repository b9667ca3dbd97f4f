//! The time-series plots — `com.svg`, `margin.svg`, `momentum.svg` — and what they share with the
//! footstep map: axis ranges ([`span`]), tick labels ([`ticks`]) and curves ([`draw_curve`]).

use super::chart::{scenario_name, Area, Chart, DrawResult};
use super::legend::{header, Entry};
use super::style::{font, BOUND_FILL, DARK, DESC_SIZE, GRID, INFEASIBLE, LABEL_SIZE, LEGEND_H};
use super::style::{ROBUST, TITLE_H, ZMP};
use planner::motion::MotionSample;
use planner::Plan;
use plotters::prelude::*;
use std::error::Error;
use std::path::Path;

/// `(lo, hi)` of the finite values, widened by `pad` of the span; a sensible default when
/// there are none or they are all equal.
pub(super) fn span(values: impl IntoIterator<Item = f64>, pad: f64) -> (f64, f64) {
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
pub(super) fn ticks(range: (f64, f64), max_points: usize) -> impl Fn(&f64) -> String {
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
pub(super) fn draw_curve(
    chart: &mut Chart,
    pts: &[(f64, f64)],
    color: RGBColor,
    dashed: bool,
) -> DrawResult {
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

/// `(t, f(sample))` for every sample.
fn series(samples: &[MotionSample], f: impl Fn(&MotionSample) -> f64) -> Vec<(f64, f64)> {
    samples.iter().map(|s| (s.t, f(s))).collect()
}

/// The time range of the robust plan and the ZMP baseline together.
fn time_span(plan: &Plan) -> (f64, f64) {
    let ts = plan
        .motion
        .samples
        .iter()
        .chain(&plan.zmp_baseline.samples)
        .map(|s| s.t);
    span(ts, 0.0)
}

/// The smallest finite value, if any.
fn min_of(values: impl Iterator<Item = f64>) -> Option<f64> {
    values.filter(|v| v.is_finite()).reduce(f64::min)
}

/// `com.svg`: CoM x, y and z over time, robust plan against the ZMP baseline, a panel each.
pub(super) fn com(plan: &Plan, path: &Path) -> DrawResult {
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

/// `margin.svg`: the signed CWC margin over time, robust against ZMP, the infeasible side shaded.
pub(super) fn margin(plan: &Plan, path: &Path) -> DrawResult {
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
        Entry::swatch("ε < 0: not robust", INFEASIBLE),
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

/// `(t, ‖k_G‖_{w,1})` over the robust plan's samples, with the weights the planner bounded
/// ([`MotionPlan::momentum_norm`](planner::motion::MotionPlan::momentum_norm)).
fn momentum_series(plan: &Plan) -> Vec<(f64, f64)> {
    series(&plan.motion.samples, |s| plan.motion.momentum_norm(s))
}

/// The norm's legend label, with the plan's weights: `Σₐ 10·|k_G,a|` when they are equal.
fn momentum_label(w: [f64; 3]) -> String {
    let sum = if w[1] == w[0] && w[2] == w[0] {
        format!("Σₐ {}·|k_G,a|", w[0])
    } else {
        format!("Σₐ wₐ·|k_G,a|, w = ({}, {}, {})", w[0], w[1], w[2])
    };
    format!("‖k_G‖_w,1 = {sum} (robust plan)")
}

/// `momentum.svg`: the weighted norm of the robust plan's centroidal angular momentum and the
/// planner's bound s over time, the bound shaded below.
pub(super) fn momentum(plan: &Plan, path: &Path) -> DrawResult {
    let root = SVGBackend::new(path, (1000, 520)).into_drawing_area();
    root.fill(&WHITE)?;
    let norm = momentum_series(plan);
    let bound = series(&plan.motion.samples, |s| {
        s.momentum_bound.unwrap_or(f64::NAN)
    });
    let label = momentum_label(plan.motion.momentum_norm_weights);
    let mut legend = vec![Entry::line(label, ROBUST, false)];
    if bound.iter().any(|p| p.1.is_finite()) {
        legend.push(Entry::line("bound s (planner, §4.3)", DARK, true));
        legend.push(Entry::swatch("‖k_G‖_w,1 ≤ s", BOUND_FILL));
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

    use crate::plots::tests::{temp_dir, tiny_plan};

    /// The plot shows the norm with the plan's weights, not the default (10, 10, 10).
    #[test]
    fn plots_momentum_uses_the_plan_weights() {
        let mut plan = tiny_plan();
        plan.motion.momentum_norm_weights = [1.0, 2.0, 3.0];
        for (k, s) in plan.motion.samples.iter_mut().enumerate() {
            s.centroidal_momentum = [0.01, -0.02, 0.03 * (k + 1) as f64];
        }
        let norm = momentum_series(&plan);
        assert_eq!(norm.len(), plan.motion.samples.len());
        for ((t, v), s) in norm.iter().zip(&plan.motion.samples) {
            let k = s.centroidal_momentum;
            let want = k[0].abs() + 2.0 * k[1].abs() + 3.0 * k[2].abs();
            assert_eq!(*t, s.t);
            assert!((v - want).abs() < 1e-12, "t = {t}: {v} against {want}");
        }
        // Four samples: the peak is at the last, 0.01 + 2·0.02 + 3·0.12 = 0.41 (with 10s: 1.5).
        let peak = norm.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        assert!((peak - 0.41).abs() < 1e-12, "{peak}");
        assert_eq!(
            momentum_label(plan.motion.momentum_norm_weights),
            "‖k_G‖_w,1 = Σₐ wₐ·|k_G,a|, w = (1, 2, 3) (robust plan)"
        );
        let dir = temp_dir("weights");
        let paths = crate::plots::write_plots(&plan, &dir).unwrap();
        let svg = std::fs::read_to_string(&paths[4]).unwrap();
        assert!(svg.contains("w = (1, 2, 3)"), "{svg}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn plots_momentum_label_of_the_default_weights() {
        assert_eq!(
            momentum_label([10.0, 10.0, 10.0]),
            "‖k_G‖_w,1 = Σₐ 10·|k_G,a| (robust plan)"
        );
    }

    #[test]
    fn plots_span_pads_and_survives_degenerate_values() {
        assert_eq!(span([1.0, 3.0], 0.5), (0.0, 4.0));
        assert_eq!(span([f64::NAN, f64::INFINITY], 0.1), (0.0, 1.0));
        let (lo, hi) = span([2.0, 2.0], 0.1);
        assert!(lo < 2.0 && hi > 2.0, "{lo} {hi}");
    }

    #[test]
    fn plots_ticks_use_the_step_decimals_and_no_negative_zero() {
        assert_eq!(ticks((0.0, 1.0), 10)(&0.3), "0.3");
        assert_eq!(ticks((0.0, 0.01), 10)(&-0.3), "-0.300");
        assert_eq!(ticks((0.0, 100.0), 10)(&-0.2), "0");
    }
}

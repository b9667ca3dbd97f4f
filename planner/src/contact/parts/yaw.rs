//! The `yaw` part: one yaw per movable block with its piecewise-linear sin/cos (FORMULATION.md
//! S2, S3), sector consistency (S4), the octagon (S6) and the yaw rate (S11).

use super::context::{ContactContext, ContactPart};
use crate::contact::yaw::YawGrid;
use crate::error::PlannerError;
use modeling::{sum, SegmentFormulation};

/// Builds a plan's yaw grid from `(θ₀, movable blocks, max yaw change per block)`.
pub type YawGridFn = dyn Fn(f64, usize, f64) -> YawGrid + Send + Sync;

/// S2–S6, S11 over a [`YawGrid`]: the paper's saturated-linear grid ([`YawGrid::new`]) by
/// default, or any grid a function builds for the plan ([`YawPart::with_grid`],
/// [`YawPart::chords`]).
pub struct YawPart {
    segments: SegmentFormulation,
    grid: Box<YawGridFn>,
}

impl YawPart {
    /// The paper's grid, with the segment selections lowered by `segments`.
    pub fn new(segments: SegmentFormulation) -> Self {
        YawPart {
            segments,
            grid: Box::new(YawGrid::new),
        }
    }
    /// Another grid: `grid(θ₀, blocks, max yaw change)`.
    pub fn with_grid(
        segments: SegmentFormulation,
        grid: impl Fn(f64, usize, f64) -> YawGrid + Send + Sync + 'static,
    ) -> Self {
        YawPart {
            segments,
            grid: Box::new(grid),
        }
    }
    /// A finer approximation: `count` chord segments over the plan's yaw range
    /// ([`YawGrid::chords`]), so `‖(cos, sin)‖ ≤ 1` (the paper's grid reaches 1.15).
    pub fn chords(segments: SegmentFormulation, count: usize) -> Self {
        YawPart::with_grid(segments, move |theta0, blocks, max_change| {
            YawGrid::chords(theta0, blocks, max_change, count)
        })
    }
}

impl ContactPart for YawPart {
    fn name(&self) -> &str {
        "yaw"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let input = cx.input;
        let robot = input.robot;
        let s = input.settings;
        let grid = (self.grid)(input.start_yaw, cx.blocks(), robot.max_yaw_change);
        for b in 1..=cx.blocks() {
            let m = &mut cx.model;
            let th = m.continuous(format!("yaw[{b}]"), grid.lo, grid.hi)?;
            let c = m.continuous(format!("cos[{b}]"), -1.0, 1.0)?;
            let sn = m.continuous(format!("sin[{b}]"), -1.0, 1.0)?;
            let cs =
                m.add_segment_selection(format!("cos_sel[{b}]"), th, c, &grid.cos, self.segments)?;
            let ss =
                m.add_segment_selection(format!("sin_sel[{b}]"), th, sn, &grid.sin, self.segments)?;
            // S4: a cos segment needs an overlapping sin segment and vice versa.
            let pairs = grid.overlapping();
            let swapped: Vec<(usize, usize)> = pairs.iter().map(|&(q, p)| (p, q)).collect();
            for (tag, own, other, links) in [
                ("cos", &cs.selectors, &ss.selectors, &pairs),
                ("sin", &ss.selectors, &cs.selectors, &swapped),
            ] {
                for (q, &v) in own.iter().enumerate() {
                    let partners = sum(links
                        .iter()
                        .filter(|(a, _)| *a == q)
                        .map(|&(_, p)| other[p]));
                    m.add_constraint(format!("sector[{b}].{tag}[{q}]"), v.leq(partners))?;
                }
            }
            // S6: octagon. It must stay a redundant tightening: each side's radius is raised to
            // the support of the piecewise-linear (cos, sin) curve in its direction when `ρ` is
            // smaller (the default curve's corners are (±1, ±(π/2 − 1)) and (±(π/2 − 1), ±1);
            // a grid's own `support` covers other curves).
            let sides = s.octagon_sides;
            for k in 0..sides {
                let a = 2.0 * std::f64::consts::PI * k as f64 / sides as f64;
                let (ca, sa) = (a.cos(), a.sin());
                m.add_constraint(
                    format!("octagon[{b},{k}]"),
                    (ca * c + sa * sn).leq(s.octagon_radius.max(grid.support(ca, sa))),
                )?;
            }
            // S11: yaw rate.
            m.add_constraint(
                format!("yaw_rate[{b}]"),
                (th - cx.yaw_expr[b - 1].clone())
                    .in_range(-robot.max_yaw_change, robot.max_yaw_change),
            )?;
            cx.yaw.push(th);
            cx.yaw_expr.push(th.into());
            cx.cos.push(c.into());
            cx.sin.push(sn.into());
        }
        cx.yaw_grid = Some(grid);
        Ok(())
    }
}

//! What every plot draws with: the drawing-area and chart types, the result of drawing, and the
//! plan's title name and leg names.

use planner::Plan;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::error::Error;

/// What drawing a plot returns.
pub(super) type DrawResult = Result<(), Box<dyn Error>>;
/// An SVG drawing area in pixels.
pub(super) type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
/// A chart with two f64 axes on an SVG drawing area.
pub(super) type Chart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The plan's scenario name for titles (`plan` when it has none).
pub(super) fn scenario_name(plan: &Plan) -> String {
    if plan.scenario.is_empty() {
        "plan".to_string()
    } else {
        plan.scenario.clone()
    }
}

/// Leg names: the robot's order, then any other name the plan mentions.
pub(super) fn leg_names(plan: &Plan) -> Vec<String> {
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

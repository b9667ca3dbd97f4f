//! `stairs`: a flight of stairs up or down between two landings.
//!
//! Treads are full-width axis-aligned rectangles, `count` of them, separated by `gap`; tread k's
//! run is `run ± run_jitter` (at least 0.12 m, so the stance always finds a place between two
//! risers) and its rise over the one before `rise ± rise_jitter`. The rise plus its jitter must
//! stay below the robot's step height limit `dz` (S12) less 2 mm.

use super::design::{jitter, Design, Geometry, Rng};
use super::params::ParamSpec;
use super::params::Resolved;
use super::sections::{course, robot_limit, Section};
use super::shapes::rect;
use super::witness::HEIGHT_SLACK;
use crate::error::PlannerError;

/// Parameters of `stairs`.
pub(crate) const PARAMS: &[ParamSpec] = &[
    ParamSpec::choice("direction", "up or down", &["up", "down"]),
    ParamSpec::integer("count", "number of steps (treads)", 3, 1, 8),
    ParamSpec::number(
        "rise",
        "height change per step (m); rise + rise_jitter ≤ robot's dz − 0.002",
        0.03,
        0.0,
        0.05,
    ),
    ParamSpec::number(
        "rise_jitter",
        "random change of each rise (m, ±)",
        0.005,
        0.0,
        0.01,
    ),
    ParamSpec::number("run", "tread length along the path (m)", 0.2, 0.12, 0.5),
    ParamSpec::number(
        "run_jitter",
        "random change of each run (m, ±; runs stay ≥ 0.12)",
        0.02,
        0.0,
        0.05,
    ),
    ParamSpec::number("gap", "gap between treads (m)", 0.01, 0.0, 0.03),
];

/// The minimum tread length after jitter.
const MIN_RUN: f64 = 0.12;

pub(crate) fn build(p: &Resolved, g: &Geometry, rng: &mut Rng) -> Result<Design, PlannerError> {
    course(p, g, rng, section)
}

pub(crate) fn section(
    p: &Resolved,
    g: &Geometry,
    rng: &mut Rng,
    x0: f64,
    z0: f64,
    prefix: &str,
) -> Result<Section, PlannerError> {
    let (rise, rj) = (p.num("rise"), p.num("rise_jitter"));
    let limit = g.dz - HEIGHT_SLACK;
    if rise + rj > limit + 1e-12 {
        return Err(robot_limit(
            "rise",
            format!(
                "rise + rise_jitter = {} exceeds {limit:.3} m, robot {}'s step height limit {} less {HEIGHT_SLACK} (S12)",
                rise + rj,
                g.robot,
                g.dz
            ),
        ));
    }
    let sign = if p.choice("direction") == "down" {
        -1.0
    } else {
        1.0
    };
    let hw = super::sections::landing_half_width(g);
    let gap = p.num("gap");
    let mut regions = Vec::new();
    let mut x = x0 + gap;
    let mut z = z0;
    let n = p.int("count").max(1);
    for k in 0..n {
        let run = (p.num("run") + jitter(rng, p.num("run_jitter"))).max(MIN_RUN);
        let r = (rise + jitter(rng, rj)).clamp(0.0, limit);
        z += sign * r;
        regions.push((
            format!("{prefix}step{}", k + 1),
            rect(x, x + run, -hw, hw, z),
        ));
        x += run + gap;
    }
    Ok(Section {
        regions,
        x_end: x,
        z_end: z,
        description: format!(
            "Stairs {}: {n} steps of about {:.3} m rise and {:.2} m run.",
            p.choice("direction"),
            rise,
            p.num("run")
        ),
    })
}

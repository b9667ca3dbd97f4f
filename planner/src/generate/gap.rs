//! `gap`: a gap across the path that every foot steps over.
//!
//! The ground before and after the gap are two slabs whose facing edges are parallel lines at
//! `skew ± skew_jitter` degrees to the lateral axis; the gap is `width ± width_jitter` wide and the
//! far side `± height_jitter` higher or lower. A foot crosses the gap in one step, 1 cm clear of
//! both edges. Each line of feet (the distinct x offsets of the stance) blocks the trunk positions
//! `B = (width + width_jitter + 0.02)/cos(σ) + 2 hy tan(σ)` with `σ = |skew| + skew_jitter`; `B`
//! must not exceed the robot's reach − 0.01 (one step across) nor the spacing of its foot lines
//! − 0.01 (room to stand between). LittleDog at σ = 0: width + jitter ≤ 0.065 m; the hexapod:
//! 0.045 m. The far side's height change stays within the step height limit.

use super::design::{jitter, Design, Geometry, Rng};
use super::params::ParamSpec;
use super::params::Resolved;
use super::sections::{course, landing_half_width, robot_limit, Section};
use super::witness::{FOOT_MARGIN, HEIGHT_SLACK};
use crate::error::PlannerError;

/// Parameters of `gap`.
pub(crate) const PARAMS: &[ParamSpec] = &[
    ParamSpec::number(
        "width",
        "gap width across its edges (m); see the module docs for the robot's limit",
        0.03,
        0.01,
        0.08,
    ),
    ParamSpec::number(
        "width_jitter",
        "random change of the width (m, ±)",
        0.005,
        0.0,
        0.02,
    ),
    ParamSpec::number(
        "skew",
        "angle of the gap's edges to the lateral axis (degrees)",
        0.0,
        -30.0,
        30.0,
    ),
    ParamSpec::number(
        "skew_jitter",
        "random change of the skew (degrees, ±)",
        2.0,
        0.0,
        20.0,
    ),
    ParamSpec::number(
        "height_jitter",
        "random height of the far side (m, ±)",
        0.01,
        0.0,
        0.04,
    ),
];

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
    let (w, wj, hj) = (
        p.num("width"),
        p.num("width_jitter"),
        p.num("height_jitter"),
    );
    check_limits(p, g, w, wj, hj)?;
    let hw = landing_half_width(g);
    let width = w + jitter(rng, wj);
    let skew = (p.num("skew") + jitter(rng, p.num("skew_jitter"))).to_radians();
    let dz = jitter(rng, hj);
    // The near edge: x = a + y tan(skew); the slabs extend the landings by 0.3 m at the centre.
    let t = skew.tan();
    let a = x0 + 0.3;
    let near = |y: f64| a + y * t;
    let far = |y: f64| a + width / skew.cos() + y * t;
    let x_end = a + width / skew.cos() + 0.3 + hw * t.abs();
    let z1 = z0 + dz;
    let regions = vec![
        (
            format!("{prefix}near"),
            vec![
                [x0, -hw, z0],
                [near(-hw), -hw, z0],
                [near(hw), hw, z0],
                [x0, hw, z0],
            ],
        ),
        (
            format!("{prefix}far"),
            vec![
                [far(-hw), -hw, z1],
                [x_end, -hw, z1],
                [x_end, hw, z1],
                [far(hw), hw, z1],
            ],
        ),
    ];
    Ok(Section {
        regions,
        x_end,
        z_end: z1,
        description: format!(
            "A gap of {width:.3} m at {:.1} degrees, far side {dz:+.3} m.",
            skew.to_degrees()
        ),
    })
}

/// Rejects a gap that blocks more trunk positions per foot line than the stride allows, and a
/// height jitter `hj` above the robot's step limit.
fn check_limits(p: &Resolved, g: &Geometry, w: f64, wj: f64, hj: f64) -> Result<(), PlannerError> {
    let skew_max = (p.num("skew").abs() + p.num("skew_jitter")).to_radians();
    // Trunk positions blocked by one foot line: the gap seen along x, over the stance's width.
    let blocked = (w + wj + 2.0 * FOOT_MARGIN) / skew_max.cos() + 2.0 * g.hy * skew_max.tan();
    let mut xs: Vec<f64> = g.offsets.iter().map(|o| o[0]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let spacing = xs
        .windows(2)
        .map(|p| p[1] - p[0])
        .fold(f64::INFINITY, f64::min);
    let bmax = (g.stride() - 0.005).min(spacing - 0.01);
    if blocked > bmax + 1e-12 {
        return Err(robot_limit(
            "width",
            format!("width {w} + width_jitter {wj} at |skew| + skew_jitter = {:.1} degrees blocks {blocked:.3} m of trunk positions per foot line for robot {}; at most {bmax:.3} m ((width + width_jitter + 0.02)/cos(skew) + stance width × tan(skew) ≤ min(reach − 0.01, foot-line spacing − 0.01))", skew_max.to_degrees(), g.robot),
        ));
    }
    let hlim = g.dz - HEIGHT_SLACK;
    if hj > hlim + 1e-12 {
        return Err(robot_limit(
            "height_jitter",
            format!(
                "{hj} exceeds {hlim:.3} m, robot {}'s step height limit {} less {HEIGHT_SLACK}",
                g.robot, g.dz
            ),
        ));
    }
    Ok(())
}

//! `slope`: a run of tilted boards between flat landings.
//!
//! `boards` boards of length `length`, `gap` apart, each on its own plane with a random pitch in
//! `[−pitch, pitch]` and roll in `[−roll, roll]` (degrees); each board starts, on the centre line,
//! at the height where the one before ended, and the far landing lies at the last board's end
//! height. Between two boards a foot's height changes by at most
//! `2 hy tan(roll) + stride tan(pitch)` (stance half-width hy, the robot's longest step), which must
//! stay within the step height limit less 2 mm; the parameters are checked against that.

use super::design::{jitter, Design, Geometry, Rng};
use super::params::ParamSpec;
use super::params::Resolved;
use super::sections::{course, landing_half_width, robot_limit, Section};
use super::shapes::tilted_rect;
use super::witness::HEIGHT_SLACK;
use crate::error::PlannerError;

/// Parameters of `slope`.
pub(crate) const PARAMS: &[ParamSpec] = &[
    ParamSpec::integer("boards", "number of tilted boards", 3, 1, 8),
    ParamSpec::number("length", "board length along the path (m)", 0.3, 0.15, 0.6),
    ParamSpec::number(
        "pitch",
        "largest pitch of a board (degrees, random in ±pitch)",
        8.0,
        0.0,
        15.0,
    ),
    ParamSpec::number(
        "roll",
        "largest roll of a board (degrees, random in ±roll)",
        3.0,
        0.0,
        8.0,
    ),
    ParamSpec::number("gap", "gap between boards (m)", 0.01, 0.0, 0.03),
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
    let (pitch, roll) = (p.num("pitch").to_radians(), p.num("roll").to_radians());
    let worst = 2.0 * g.hy * roll.tan() + (g.stride() + p.num("gap")) * pitch.tan();
    let lim = g.dz - HEIGHT_SLACK;
    if worst > lim + 1e-12 {
        return Err(robot_limit(
            "pitch",
            format!(
                "pitch {} and roll {} degrees let a foot change height by {worst:.4} m between boards, more than robot {}'s step height limit {} less {HEIGHT_SLACK} (2 hy tan(roll) + stride tan(pitch) ≤ {lim:.3})",
                p.num("pitch"), p.num("roll"), g.robot, g.dz
            ),
        ));
    }
    let hw = landing_half_width(g);
    let gap = p.num("gap");
    let len = p.num("length");
    let n = p.int("boards").max(1) as usize;
    let mut x = x0 + gap;
    let mut z = z0;
    let mut regions = Vec::new();
    let mut angles = Vec::new();
    for k in 0..n {
        let gx = jitter(rng, pitch).tan();
        let gy = jitter(rng, roll).tan();
        angles.push(format!(
            "{:.1}/{:.1}",
            gx.atan().to_degrees(),
            gy.atan().to_degrees()
        ));
        regions.push((
            format!("{prefix}board{}", k + 1),
            tilted_rect(x, x + len, -hw, hw, (x, 0.0, z), gx, gy),
        ));
        z += gx * len;
        x += len + gap;
    }
    Ok(Section {
        regions,
        x_end: x,
        z_end: z,
        description: format!(
            "{n} tilted boards (pitch/roll in degrees: {}), ending {:+.3} m from the start height.",
            angles.join(", "),
            z - z0
        ),
    })
}

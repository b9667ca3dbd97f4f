//! `beam`: a narrow bridge, or two narrow rails, over empty space between two landings.
//!
//! `mode=bridge`: one plank line of width `width` carrying every foot; `mode=rails`: one rail per
//! side of width `rail_width` plus the spread of that side's foot lines (the hexapod has two per
//! side), the space between the rails empty. Either is split into `planks` pieces 1 cm apart,
//! each shifted sideways by up to `lateral_jitter` and up or down by up to `height_jitter`. The
//! widths must keep every nominal foot 1 cm inside its plank after the lateral shift.

use super::design::{jitter, Design, Geometry, Rng};
use super::params::ParamSpec;
use super::params::Resolved;
use super::sections::{course, robot_limit, Section};
use super::shapes::rect;
use super::witness::{FOOT_MARGIN, HEIGHT_SLACK};
use crate::error::PlannerError;

/// Parameters of `beam`.
pub(crate) const PARAMS: &[ParamSpec] = &[
    ParamSpec::choice("mode", "bridge (one plank line) or rails (one per side)", &["bridge", "rails"]),
    ParamSpec::number("length", "length of the bridge (m)", 0.6, 0.2, 1.5),
    ParamSpec::number("width", "bridge width (m); ≥ 2 (stance half-width + 0.01 + lateral_jitter) + 0.004; 0 = that plus 3 cm", 0.0, 0.0, 0.6),
    ParamSpec::number("rail_width", "rail width (m); ≥ 2 (0.01 + lateral_jitter) + 0.004", 0.04, 0.025, 0.12),
    ParamSpec::integer("planks", "pieces along the length", 3, 1, 8),
    ParamSpec::number("lateral_jitter", "random sideways shift of each plank (m, ±)", 0.005, 0.0, 0.02),
    ParamSpec::number("height_jitter", "random height of each plank (m, ±)", 0.01, 0.0, 0.02),
];

/// Shortest plank (m).
const MIN_PIECE: f64 = 0.08;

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
    let lj = p.num("lateral_jitter");
    let hj = p.num("height_jitter");
    let hlim = 0.5 * (g.dz - HEIGHT_SLACK);
    if hj > hlim + 1e-12 {
        return Err(robot_limit(
            "height_jitter",
            format!("{hj} exceeds {hlim:.4} m, half robot {}'s step height limit {} less {HEIGHT_SLACK}", g.robot, g.dz),
        ));
    }
    let rails = p.choice("mode") == "rails";
    // Lateral bands (centre, half-width) carrying the feet.
    let (bands, bridge_width) = if rails {
        (rail_bands(p, g, lj)?, 0.0)
    } else {
        bridge_band(p, g, lj)?
    };
    let n = p.int("planks").max(1) as usize;
    let gap = 0.01;
    let len = p.num("length");
    let piece = (len - gap * (n - 1) as f64) / n as f64;
    if piece < MIN_PIECE {
        return Err(robot_limit(
            "planks",
            format!(
                "{n} planks over length {len} are {piece:.3} m long each; at least {MIN_PIECE} m"
            ),
        ));
    }
    let start = x0 + 0.02;
    let mut regions = Vec::new();
    for k in 0..n {
        let xa = start + k as f64 * (piece + gap);
        let z = z0 + jitter(rng, hj);
        let dy = jitter(rng, lj);
        for (b, &(c, h)) in bands.iter().enumerate() {
            let name = if rails {
                format!(
                    "{prefix}{}{}",
                    if b == 0 { "rail_right" } else { "rail_left" },
                    k + 1
                )
            } else {
                format!("{prefix}plank{}", k + 1)
            };
            regions.push((name, rect(xa, xa + piece, c + dy - h, c + dy + h, z)));
        }
    }
    Ok(Section {
        regions,
        x_end: start + len + 0.02,
        z_end: z0,
        description: if rails {
            format!(
                "Two rails {:.3} m wide over {len:.2} m in {n} planks.",
                p.num("rail_width")
            )
        } else {
            format!("A bridge {bridge_width:.3} m wide over {len:.2} m in {n} planks.")
        },
    })
}

/// The two rails' lateral bands (centre, half-width), right then left, each covering its side's
/// foot lines.
fn rail_bands(p: &Resolved, g: &Geometry, lj: f64) -> Result<Vec<(f64, f64)>, PlannerError> {
    let rw = p.num("rail_width");
    let need = 2.0 * (FOOT_MARGIN + lj) + 0.004;
    if rw < need - 1e-12 {
        return Err(robot_limit("rail_width", format!("{rw} is below {need:.3} m: a foot must stay {FOOT_MARGIN} m inside a rail shifted by lateral_jitter {lj}")));
    }
    let lanes = g.lanes();
    let left: Vec<f64> = lanes.iter().copied().filter(|y| *y > 0.0).collect();
    let right: Vec<f64> = lanes.iter().copied().filter(|y| *y < 0.0).collect();
    let band = |ys: &[f64]| {
        let lo = ys.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = ys.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (0.5 * (lo + hi), 0.5 * (hi - lo + rw))
    };
    let (l, r) = (band(&left), band(&right));
    if l.0 - l.1 - (r.0 + r.1) < 0.02 + 2.0 * lj {
        return Err(robot_limit("rail_width", format!("{rw} m rails of robot {} would touch (the rails must stay 2 cm + 2 lateral_jitter apart)", g.robot)));
    }
    Ok(vec![r, l])
}

/// The bridge's lateral band (centre 0, half-width) and its width.
fn bridge_band(
    p: &Resolved,
    g: &Geometry,
    lj: f64,
) -> Result<(Vec<(f64, f64)>, f64), PlannerError> {
    let need = 2.0 * (g.hy + FOOT_MARGIN + lj) + 0.004;
    let w = p.num("width");
    let w = if w == 0.0 { need + 0.026 } else { w };
    if w < need - 1e-12 {
        return Err(robot_limit("width", format!("{w} is below {need:.3} m: robot {}'s feet (half-width {:.4}) must stay {FOOT_MARGIN} m inside a bridge shifted by lateral_jitter {lj}", g.robot, g.hy)));
    }
    Ok((vec![(0.0, 0.5 * w)], w))
}

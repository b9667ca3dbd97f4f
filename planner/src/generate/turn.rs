//! `turn`: a turn in place on a flat pad, or a walk along a curved corridor.
//!
//! `mode=in_place`: the goal is the start position with the yaw turned by `angle ± angle_jitter`
//! degrees to the `side` (left = counter-clockwise; `random` picks one per seed), on a flat
//! octagonal pad of diameter `size` at a random rotation. `mode=curve`: a corridor of width
//! `width` runs 0.15 m straight, along a circular arc of radius `radius ± radius_jitter` through
//! the same angle, and 0.15 m straight again; the goal is its end, facing along it. The arc is
//! covered by trapezoids of at most 15° that overlap their neighbours by 2 cm (all at z = 0). The
//! yaw changes by at most the robot's yaw step per block (S11); the corridor must hold the stance
//! widened by the piecewise-linear sin/cos (up to √2·(π/4) ≈ 1.11 times, S3/S8).

use std::f64::consts::PI;

use super::design::{jitter, unif, Design, Geometry, Rng};
use super::params::ParamSpec;
use super::params::Resolved;
use super::sections::robot_limit;
use super::shapes::PATH_STEP;
use super::witness::FOOT_MARGIN;
use crate::error::PlannerError;

/// Parameters of `turn`.
pub(crate) const PARAMS: &[ParamSpec] = &[
    ParamSpec::choice("mode", "in_place or curve", &["in_place", "curve"]),
    ParamSpec::number("angle", "turn angle (degrees)", 90.0, 10.0, 180.0),
    ParamSpec::number("angle_jitter", "random change of the angle (degrees, ±)", 10.0, 0.0, 30.0),
    ParamSpec::choice("side", "turn direction", &["random", "left", "right"]),
    ParamSpec::number("size", "pad diameter for in_place (m)", 0.7, 0.5, 1.5),
    ParamSpec::number("radius", "arc radius of the corridor centre line for curve (m)", 0.6, 0.3, 2.0),
    ParamSpec::number("radius_jitter", "random change of the radius (m, ±)", 0.05, 0.0, 0.2),
    ParamSpec::number("width", "corridor width for curve (m); ≥ 2 (1.111 × stance radius + 0.01) + 0.03; 0 = that plus 5 cm", 0.0, 0.0, 0.9),
];

/// Widening of the stance by the piecewise-linear sin/cos (bounded by the octagon radius √2·π/4).
const PWL_STRETCH: f64 = 1.1108;

pub(crate) fn build(p: &Resolved, g: &Geometry, rng: &mut Rng) -> Result<Design, PlannerError> {
    let angle = (p.num("angle") + jitter(rng, p.num("angle_jitter")))
        .clamp(5.0, 180.0)
        .to_radians();
    let left = match p.choice("side") {
        "left" => true,
        "right" => false,
        _ => unif(rng, 0.0, 1.0) < 0.5,
    };
    let radius_max = g
        .offsets
        .iter()
        .map(|o| o[0].hypot(o[1]))
        .fold(0.0, f64::max);
    if p.choice("mode") == "in_place" {
        return in_place(p, g, rng, angle, left, radius_max);
    }
    let need = 2.0 * (PWL_STRETCH * radius_max + FOOT_MARGIN) + 0.03;
    let w = p.num("width");
    let w = if w == 0.0 { need + 0.05 } else { w };
    if w < need - 1e-12 {
        return Err(robot_limit(
            "width",
            format!(
                "{w} m is too narrow for robot {}: at least {need:.3} m",
                g.robot
            ),
        ));
    }
    let radius = (p.num("radius") + jitter(rng, p.num("radius_jitter"))).max(0.3);
    if radius - 0.5 * w < 0.05 {
        return Err(robot_limit("radius", format!("radius {radius:.3} m leaves no inner edge for a corridor {w} m wide (radius − width/2 ≥ 0.05)")));
    }
    let bend = Bend {
        lead: 0.15,
        hw: 0.5 * w,
        radius,
        angle,
        left,
        sign: if left { 1.0 } else { -1.0 },
    };
    let side = if left { "left" } else { "right" };
    Ok(Design {
        regions: bend.regions(g),
        path: bend.path(),
        description: format!(
            "A corridor {w:.2} m wide turning {:.1} degrees to the {side} on a radius of {radius:.2} m.",
            angle.to_degrees()
        ),
    })
}

/// The `in_place` mode: an octagonal pad of side `size` to turn on by `angle`.
fn in_place(
    p: &Resolved,
    g: &Geometry,
    rng: &mut Rng,
    angle: f64,
    left: bool,
    radius_max: f64,
) -> Result<Design, PlannerError> {
    let sign = if left { 1.0 } else { -1.0 };
    let side = if left { "left" } else { "right" };
    let r = 0.5 * p.num("size");
    let need = PWL_STRETCH * radius_max + FOOT_MARGIN + 0.02;
    // The octagon's inradius is r cos(π/8).
    if r * (PI / 8.0).cos() < need {
        return Err(robot_limit(
            "size",
            format!(
                "{} m is too small for robot {}: the pad's inradius must be at least {need:.3} m",
                p.num("size"),
                g.robot
            ),
        ));
    }
    let rot = unif(rng, 0.0, PI / 4.0);
    let pad: Vec<[f64; 3]> = (0..8)
        .map(|k| {
            let a = rot + k as f64 * PI / 4.0;
            [r * a.cos(), r * a.sin(), 0.0]
        })
        .collect();
    let n = ((angle / PATH_STEP).ceil() as usize).max(1);
    let path = (0..=n)
        .map(|i| [0.0, 0.0, sign * angle * i as f64 / n as f64])
        .collect();
    Ok(Design {
        regions: vec![("pad".to_owned(), pad)],
        path,
        description: format!(
            "Turn in place by {:.1} degrees to the {side}.",
            angle.to_degrees()
        ),
    })
}

/// The corridor's bend: a straight lead-in of length `lead`, an arc of `radius` and `angle`
/// (centre at `(lead, sign·radius)`), a straight lead-out; `hw` is the corridor's half-width.
struct Bend {
    lead: f64,
    hw: f64,
    radius: f64,
    angle: f64,
    left: bool,
    sign: f64,
}

impl Bend {
    /// The point at arc angle `t` and distance `rr` from the arc's centre.
    fn on_arc(&self, t: f64, rr: f64) -> [f64; 2] {
        let c = [self.lead, self.sign * self.radius];
        [c[0] + rr * t.sin(), c[1] - self.sign * rr * t.cos()]
    }

    /// The unit tangent at the arc's end.
    fn out_dir(&self) -> [f64; 2] {
        [self.angle.cos(), self.sign * self.angle.sin()]
    }

    /// The regions: lead-in, the arc in pieces of at most 15°, lead-out.
    fn regions(&self, g: &Geometry) -> Vec<(String, Vec<[f64; 3]>)> {
        let (lead, hw, radius, angle) = (self.lead, self.hw, self.radius, self.angle);
        let mut regions = vec![(
            "lead_in".to_owned(),
            vec![
                [-g.hx - 0.2, -hw, 0.0],
                [lead + 0.02, -hw, 0.0],
                [lead + 0.02, hw, 0.0],
                [-g.hx - 0.2, hw, 0.0],
            ],
        )];
        let pieces = ((angle / 15f64.to_radians()).ceil() as usize).max(1);
        let overlap = 0.02 / radius;
        let (ri, ro) = (radius - hw, radius + hw);
        for k in 0..pieces {
            let t0 = (angle * k as f64 / pieces as f64 - overlap).max(-overlap);
            let t1 = angle * (k + 1) as f64 / pieces as f64 + overlap;
            let (a, b, cc, d) = (
                self.on_arc(t0, ri),
                self.on_arc(t0, ro),
                self.on_arc(t1, ro),
                self.on_arc(t1, ri),
            );
            // Counter-clockwise: for a left turn the inner edge is on the left.
            let quad = if self.left {
                vec![b, cc, d, a]
            } else {
                vec![a, d, cc, b]
            };
            regions.push((
                format!("arc{}", k + 1),
                quad.into_iter().map(|q| [q[0], q[1], 0.0]).collect(),
            ));
        }
        // Lead-out: a rectangle along the tangent at the arc's end.
        let end = self.on_arc(angle, radius);
        let dir = self.out_dir();
        let nrm = [-dir[1], dir[0]];
        let out_len = lead + g.hx + 0.2;
        let p0 = [end[0] - 0.02 * dir[0], end[1] - 0.02 * dir[1]];
        let corner = |s: f64, l: f64| {
            [
                p0[0] + l * dir[0] + s * nrm[0],
                p0[1] + l * dir[1] + s * nrm[1],
                0.0,
            ]
        };
        regions.push((
            "lead_out".to_owned(),
            vec![
                corner(-hw, 0.0),
                corner(-hw, out_len),
                corner(hw, out_len),
                corner(hw, 0.0),
            ],
        ));
        regions
    }

    /// The path: straight, arc, straight; the yaw follows the tangent.
    fn path(&self) -> Vec<[f64; 3]> {
        let (lead, radius, angle, sign) = (self.lead, self.radius, self.angle, self.sign);
        let end = self.on_arc(angle, radius);
        let dir = self.out_dir();
        let mut path = Vec::new();
        let n0 = (lead / PATH_STEP).ceil() as usize;
        for i in 0..n0 {
            path.push([lead * i as f64 / n0 as f64, 0.0, 0.0]);
        }
        let n1 = ((angle * radius / PATH_STEP).ceil() as usize).max(1);
        for i in 0..n1 {
            let t = angle * i as f64 / n1 as f64;
            let q = self.on_arc(t, radius);
            path.push([q[0], q[1], sign * t]);
        }
        let n2 = (lead / PATH_STEP).ceil() as usize;
        for i in 0..=n2 {
            let l = lead * i as f64 / n2 as f64;
            path.push([end[0] + l * dir[0], end[1] + l * dir[1], sign * angle]);
        }
        path
    }
}

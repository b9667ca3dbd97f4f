//! `rubble`: many small convex stones at random heights between two landings.
//!
//! The witness stances are spaced `2 hx / m` apart (the smallest integer `m` that keeps the
//! spacing within 90 % of the robot's stride), so the front feet of one stance land where the back
//! feet of a later one stand and the stones are shared. Under every foot of every stance lies a
//! stone: a convex polygon of 6–9 vertices on a circle of diameter `size ± size_jitter`, its
//! centre shifted so the foot stays 1 cm inside it (and the stones along a foot line keep 4 mm
//! apart), its top `[0, height]` above the landing. Then up to `extra` more stones are scattered
//! over the field where they keep 4 mm clear of the others. Stones that come closer than 4 mm
//! (the hexapod's two foot lines per side are 4.7 cm apart) are merged into their convex hull. `height` must not
//! exceed the robot's step height limit less 2 mm (any two stones then differ by no more).

use std::f64::consts::PI;

use super::design::{jitter, unif, Design, Geometry, Rng};
use super::params::ParamSpec;
use super::params::Resolved;
use super::sections::{course, landing_half_width, robot_limit, Section};
use super::stone::{merge, Stone, CLEARANCE};
use super::witness::{FOOT_MARGIN, HEIGHT_SLACK};
use crate::error::PlannerError;
use rand::RngExt;

/// Parameters of `rubble`.
pub(crate) const PARAMS: &[ParamSpec] = &[
    ParamSpec::number("length", "length of the rubble field (m)", 0.6, 0.2, 1.5),
    ParamSpec::number("size", "stone diameter (m)", 0.04, 0.035, 0.1),
    ParamSpec::number(
        "size_jitter",
        "random change of each diameter (m, ±)",
        0.004,
        0.0,
        0.02,
    ),
    ParamSpec::number(
        "height",
        "stone tops lie in [0, height] above the landing (m); ≤ dz − 0.002",
        0.03,
        0.0,
        0.05,
    ),
    ParamSpec::integer(
        "extra",
        "additional stones scattered around the path",
        30,
        0,
        120,
    ),
];

pub(crate) fn build(p: &Resolved, g: &Geometry, rng: &mut Rng) -> Result<Design, PlannerError> {
    course(p, g, rng, section)
}

/// A random convex polygon inscribed in a circle of radius `r` about the origin, and its
/// inradius about the origin.
fn polygon(rng: &mut Rng, r: f64) -> (Vec<[f64; 2]>, f64) {
    let n: usize = rng.random_range(6..10);
    let step = 2.0 * PI / n as f64;
    let rot = unif(rng, 0.0, step);
    let pts: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            let a = rot + k as f64 * step + jitter(rng, 0.25 * step);
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    // Distance from the origin to each edge line.
    let inr = (0..n)
        .map(|k| {
            let (a, b) = (pts[k], pts[(k + 1) % n]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            (a[0] * ey - a[1] * ex).abs() / ex.hypot(ey)
        })
        .fold(f64::INFINITY, f64::min);
    (pts, inr)
}

pub(crate) fn section(
    p: &Resolved,
    g: &Geometry,
    rng: &mut Rng,
    x0: f64,
    z0: f64,
    prefix: &str,
) -> Result<Section, PlannerError> {
    let h = p.num("height");
    let (size, sj) = (p.num("size"), p.num("size_jitter"));
    check_limits(g, h, size, sj)?;
    let mut m = 1usize;
    while 2.0 * g.hx / m as f64 > 0.9 * g.stride() {
        m += 1;
    }
    let s = 2.0 * g.hx / m as f64;
    let len = p.num("length");
    let n = ((len / s).ceil() as usize).max(1);
    // Stances k = −1..=n at t_k: stance −1 has its back feet 1.5 cm inside the near landing,
    // stance n its front feet 1.5 cm inside the far one (which starts at x_end).
    let t = |k: f64| x0 - 0.015 + g.hx + (k + 1.0) * s;
    let x_end = t(n as f64) + g.hx - 0.015;
    // Stones under every witness foot off the landings; positions repeat, so one per spot.
    let mut spots: Vec<[f64; 2]> = Vec::new();
    let more = m as i64 + 1;
    for k in -more..=n as i64 + more {
        let tk = t(k as f64);
        for o in &g.offsets {
            let q = [tk + o[0], o[1]];
            if q[0] < x0 || q[0] > x_end {
                continue;
            }
            if !spots
                .iter()
                .any(|p| (p[0] - q[0]).abs() < 1e-6 && (p[1] - q[1]).abs() < 1e-6)
            {
                spots.push(q);
            }
        }
    }
    let field = Field {
        x0,
        x_end,
        z0,
        h,
        size,
        sj,
        s,
    };
    let mut stones: Vec<Stone> = spots.iter().map(|q| field.spot_stone(rng, q)).collect();
    field.scatter(g, rng, p.int("extra").max(0) as usize, &mut stones);
    let stones = merge(stones);
    let regions = stones
        .iter()
        .enumerate()
        .map(|(k, st)| (format!("{prefix}rock{}", k + 1), st.vertices()))
        .collect();
    Ok(Section {
        regions,
        x_end,
        z_end: z0,
        description: format!(
            "A rubble field {len:.2} m long: {} convex stones of about {size:.3} m, tops up to {h:.3} m high.",
            stones.len()
        ),
    })
}

/// Rejects a stone height `h` above the robot's step limit and stones (`size ± sj`) too small
/// for a foot.
fn check_limits(g: &Geometry, h: f64, size: f64, sj: f64) -> Result<(), PlannerError> {
    let lim = g.dz - HEIGHT_SLACK;
    if h > lim + 1e-12 {
        return Err(robot_limit(
            "height",
            format!(
                "{h} exceeds {lim:.3} m, robot {}'s step height limit {} less {HEIGHT_SLACK} (S12)",
                g.robot, g.dz
            ),
        ));
    }
    // 6–9 vertices with angular jitter ±¼ step: the largest gap is ≤ π/2, so the inradius is at
    // least r cos(π/4); a foot needs FOOT_MARGIN + 1 mm.
    let dmin = 2.0 * (FOOT_MARGIN + 0.001) / (PI / 4.0).cos();
    if size - sj < dmin - 1e-12 {
        return Err(robot_limit("size_jitter", format!("size − size_jitter = {:.4} m is below {dmin:.4} m: a foot must stay {FOOT_MARGIN} m inside the smallest stone", size - sj)));
    }
    Ok(())
}

/// The rubble field between the landings `x0` and `x_end`: ground height `z0`, stone tops up to
/// `h` above it, stone size `size ± sj`, witness stride `s`.
struct Field {
    x0: f64,
    x_end: f64,
    z0: f64,
    h: f64,
    size: f64,
    sj: f64,
    s: f64,
}

impl Field {
    /// The stone under the witness foot spot `q`.
    fn spot_stone(&self, rng: &mut Rng, q: &[f64; 2]) -> Stone {
        let (x0, x_end, s) = (self.x0, self.x_end, self.s);
        // Keep clear of the landings: near them the stone shrinks and is not shifted.
        let room_x = (q[0] - x0).min(x_end - q[0]) - CLEARANCE;
        let mut r = 0.5 * (self.size + jitter(rng, self.sj));
        let (pts, inr) = polygon(rng, 1.0);
        let shift_ok = room_x > r + 0.02;
        r = r.min(room_x);
        let inr = inr * r;
        let room = if shift_ok {
            (inr - FOOT_MARGIN - 0.001).max(0.0)
        } else {
            0.0
        };
        let room = room.min(0.5 * (s - 2.0 * r - CLEARANCE)).max(0.0);
        let (dx, dy) = (
            jitter(rng, room / 2f64.sqrt()),
            jitter(rng, room / 2f64.sqrt()),
        );
        Stone {
            outline: pts
                .iter()
                .map(|v| [q[0] + dx + r * v[0], q[1] + dy + r * v[1]])
                .collect(),
            z: self.z0 + unif(rng, 0.0, self.h),
        }
    }

    /// Scatters up to `extra` more stones over the field (at most `20 · extra` tries), each
    /// clear of the `stones` already placed.
    fn scatter(&self, g: &Geometry, rng: &mut Rng, extra: usize, stones: &mut Vec<Stone>) {
        let (x0, x_end) = (self.x0, self.x_end);
        let hw = landing_half_width(g);
        let mut placed = 0;
        for _ in 0..extra * 20 {
            if placed == extra {
                break;
            }
            let r = 0.5 * (self.size + jitter(rng, self.sj));
            let c = [
                unif(rng, x0 + r + 0.02, x_end - r - 0.02),
                unif(rng, -hw + r, hw - r),
            ];
            if x_end - x0 < 2.0 * r + 0.05 {
                break;
            }
            let (pts, _) = polygon(rng, r);
            let z = self.z0 + unif(rng, 0.0, self.h);
            let candidate = Stone {
                outline: pts.iter().map(|v| [c[0] + v[0], c[1] + v[1]]).collect(),
                z,
            };
            let b = candidate.bbox();
            let clear = stones.iter().all(|o: &Stone| {
                let a = o.bbox();
                a[0] > b[1] + CLEARANCE
                    || b[0] > a[1] + CLEARANCE
                    || a[2] > b[3] + CLEARANCE
                    || b[2] > a[3] + CLEARANCE
            });
            if clear {
                stones.push(candidate);
                placed += 1;
            }
        }
    }
}

//! `stones`: stepping stones between two landings.
//!
//! The robot crosses on `count` stances spaced `s` apart along +x, where `s` is the spacing of the
//! robot's foot lines along x (LittleDog: its stance length 0.133 m; the hexapod: 0.113 m) divided
//! by an integer, so the front feet step onto the stones the back feet leave and every lane is a
//! single row of stones (`spacing` is snapped to such a value; 0 picks the widest one at which a
//! missing stone can be stepped over — LittleDog: 0.0445 m — or else the widest that fits). Under
//! every foot of every stance lies a square stone of side `size ± size_jitter`, its centre moved
//! by up to `position_jitter` and its top `± height_jitter` off the landing height; stones keep
//! 4 mm apart. Then each stone is removed with probability `missing`, but a removal is kept only
//! if the witness walk still reaches the far landing (a hole is stepped over, never made
//! impassable; where the robot cannot skip a stance, e.g. the hexapod with its 8 cm reach, nothing
//! is removed). `2 height_jitter` must not exceed the step height limit less 2 mm; a foot must
//! stay 1 cm inside its stone.

use super::design::{jitter, unif, Design, Geometry, Rng};
use super::params::ParamSpec;
use super::params::Resolved;
use super::sections::{course, landing_half_width, robot_limit, Section};
use super::shapes::{rect, straight_path};
use super::stone::{merge, Stone, CLEARANCE};
use super::witness::{search, Ground, FOOT_MARGIN, HEIGHT_SLACK};
use crate::error::PlannerError;
use crate::robot::Robot;

/// Parameters of `stones`.
pub(crate) const PARAMS: &[ParamSpec] = &[
    ParamSpec::integer("count", "stances on stones", 8, 2, 20),
    ParamSpec::number("spacing", "trunk advance between stances (m), snapped to the foot-line spacing / m; 0 = auto (the widest at which a hole can be stepped over, else the widest)", 0.0, 0.0, 0.1),
    ParamSpec::number("size", "stone side (m)", 0.033, 0.03, 0.1),
    ParamSpec::number("size_jitter", "random change of each side (m, ±)", 0.003, 0.0, 0.02),
    ParamSpec::number("position_jitter", "random shift of each stone centre in x and y (m, ±)", 0.002, 0.0, 0.02),
    ParamSpec::number("height_jitter", "random height of each stone about the landing (m, ±); ≤ (dz − 0.002)/2", 0.015, 0.0, 0.025),
    ParamSpec::number("missing", "probability that a stone is removed (kept if the walk needs it)", 0.3, 0.0, 0.6),
];

pub(crate) fn build(p: &Resolved, g: &Geometry, rng: &mut Rng) -> Result<Design, PlannerError> {
    course(p, g, rng, section)
}

/// The spacing of the robot's foot lines along x (the smallest gap between distinct x offsets;
/// the built-in robots' lines are evenly spaced), or the stance length for a single line.
fn foot_line_spacing(g: &Geometry) -> f64 {
    let mut xs: Vec<f64> = g.offsets.iter().map(|o| o[0]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let d = xs
        .windows(2)
        .map(|p| p[1] - p[0])
        .fold(f64::INFINITY, f64::min);
    if d.is_finite() {
        d
    } else {
        2.0 * g.hx.max(0.05)
    }
}

pub(crate) fn section(
    p: &Resolved,
    g: &Geometry,
    rng: &mut Rng,
    x0: f64,
    z0: f64,
    prefix: &str,
) -> Result<Section, PlannerError> {
    let (w, wj, pj, hj) = (
        p.num("size"),
        p.num("size_jitter"),
        p.num("position_jitter"),
        p.num("height_jitter"),
    );
    check_limits(g, w, wj, pj, hj)?;
    let s = stone_spacing(p, g, w, wj, pj)?;
    let n = p.int("count").max(1) as usize;
    // Stances at t_k: stance −1 has its back feet 1.5 cm inside the near landing, stance n its
    // front feet 1.5 cm inside the far one (which starts at x_end); a few more stances on each
    // side bring the other foot lines on and off.
    let t = |k: f64| x0 - 0.015 + g.hx + (k + 1.0) * s;
    let x_end = t(n as f64) + g.hx - 0.015;
    let (lo, hi) = (x0 + 0.01, x_end - 0.01);
    let more = (2.0 * g.hx / s).ceil() as i64 + 1;
    let mut spots: Vec<[f64; 2]> = Vec::new();
    for k in -more..=n as i64 + more {
        for o in &g.offsets {
            let q = [t(k as f64) + o[0], o[1]];
            if q[0] < x0 || q[0] > x_end {
                continue; // on a landing
            }
            if !spots
                .iter()
                .any(|p| (p[0] - q[0]).abs() < 1e-6 && (p[1] - q[1]).abs() < 1e-6)
            {
                spots.push(q);
            }
        }
    }
    let mut stones = Vec::new();
    for q in &spots {
        let h = 0.5 * (w + jitter(rng, wj));
        let (cx, cy) = (q[0] + jitter(rng, pj), q[1] + jitter(rng, pj));
        let (xa, xb) = ((cx - h).max(lo), (cx + h).min(hi));
        stones.push(Stone {
            outline: vec![[xa, cy - h], [xb, cy - h], [xb, cy + h], [xa, cy + h]],
            z: z0 + jitter(rng, hj),
        });
    }
    let mut stones = merge(stones);
    let removed = remove_missing(&mut stones, p.num("missing"), g, rng, [x0, x_end, z0]);
    let regions = stones
        .iter()
        .enumerate()
        .map(|(k, st)| (format!("{prefix}stone{}", k + 1), st.vertices()))
        .collect();
    Ok(Section {
        regions,
        x_end,
        z_end: z0,
        description: format!(
            "Stepping stones: {n} stances {s:.4} m apart on {} stones of about {w:.3} m ({removed} removed), heights ±{hj:.3} m.",
            stones.len()
        ),
    })
}

/// Rejects a height jitter `hj` above half the robot's step limit and stones (`w ± wj`, moved by
/// `pj`) too small for a foot.
fn check_limits(g: &Geometry, w: f64, wj: f64, pj: f64, hj: f64) -> Result<(), PlannerError> {
    let hmax = 0.5 * (g.dz - HEIGHT_SLACK);
    if hj > hmax + 1e-12 {
        return Err(robot_limit(
            "height_jitter",
            format!("{hj} exceeds {hmax:.4} m, half robot {}'s step height limit {} less {HEIGHT_SLACK} (S12)", g.robot, g.dz),
        ));
    }
    let min_side = 2.0 * (FOOT_MARGIN + pj) + 0.004;
    if w - wj < min_side - 1e-12 {
        return Err(robot_limit(
            "size",
            format!("size − size_jitter = {} is below {min_side:.3} m: a foot must stay {FOOT_MARGIN} m inside a stone moved by position_jitter {pj}", w - wj),
        ));
    }
    Ok(())
}

/// The stone spacing `s`: the foot-line spacing over an integer m, so every foot line steps from
/// stone to stone; the stones must keep CLEARANCE apart, and a hole is passable when the trunk
/// can skip one stance within the stride (using the slack of the stones about the feet).
fn stone_spacing(
    p: &Resolved,
    g: &Geometry,
    w: f64,
    wj: f64,
    pj: f64,
) -> Result<f64, PlannerError> {
    let base = foot_line_spacing(g);
    let m0 = ((base / g.stride()).ceil() as usize).max(1);
    let fits = |s: f64| w + wj + 2.0 * pj + CLEARANCE <= s + 1e-12;
    let hole_ok = |s: f64| 2.0 * s - 2.0 * (0.5 * (w - wj) - FOOT_MARGIN - pj) <= g.stride();
    let sp = p.num("spacing");
    let m = if sp == 0.0 {
        (m0..m0 + 4)
            .find(|&m| fits(base / m as f64) && hole_ok(base / m as f64))
            .unwrap_or(m0)
    } else {
        ((base / sp).round() as usize).max(m0)
    };
    let s = base / m as f64;
    if !fits(s) {
        return Err(robot_limit(
            "size",
            format!("size + size_jitter + 2 position_jitter + {CLEARANCE} = {:.4} m does not fit the stone spacing {s:.4} m of robot {} (foot-line spacing {base:.4} / {m})", w + wj + 2.0 * pj + CLEARANCE, g.robot),
        ));
    }
    Ok(s)
}

/// Removes each stone with probability `missing` when the field stays passable (`span`: the
/// landings' `[x0, x_end, z0]`); returns how many were removed.
fn remove_missing(
    stones: &mut Vec<Stone>,
    missing: f64,
    g: &Geometry,
    rng: &mut Rng,
    span: [f64; 3],
) -> usize {
    let [x0, x_end, z0] = span;
    let robot = &g.model;
    let mut removed = 0;
    let mut i = 0;
    while i < stones.len() {
        let u = unif(rng, 0.0, 1.0);
        if u < missing {
            let kept = stones.remove(i);
            if passable(stones, g, robot, x0, x_end, z0) {
                removed += 1;
                continue;
            }
            stones.insert(i, kept);
        }
        i += 1;
    }
    removed
}

/// Whether the witness walk crosses `stones` between landings ending at `x0` and starting at
/// `x_end` (both at `z0`).
fn passable(stones: &[Stone], g: &Geometry, robot: &Robot, x0: f64, x_end: f64, z0: f64) -> bool {
    let hw = landing_half_width(g);
    let mut regions = vec![("a".to_owned(), rect(x0 - 2.0 * g.hx - 0.3, x0, -hw, hw, z0))];
    regions.extend(stones.iter().map(|s| ("s".to_owned(), s.vertices())));
    regions.push((
        "b".to_owned(),
        rect(x_end, x_end + 2.0 * g.hx + 0.3, -hw, hw, z0),
    ));
    let Ok(ground) = Ground::new(&regions) else {
        return false;
    };
    let path = straight_path(x0 - g.hx - 0.05, x_end + g.hx + 0.05);
    search(&ground, &path, robot).is_ok()
}

//! The witness walk: a feasible stage-1 solution, one block per stance, that reaches the goal.
//!
//! A stance is the robot's nominal stance (S8) about a trunk pose `(x, y, θ)`, with the
//! piecewise-linear `c(θ), s(θ)` of S3 that the MICP uses: foot `ℓ` at
//! `(x, y) + L_ℓ (cos φ_ℓ c − sin φ_ℓ s, sin φ_ℓ c + cos φ_ℓ s)`; the start stance is the loader's
//! (exact cos/sin of θ₀, as S1 and Decision 1 fix `c, s` of the first block). Consecutive stances
//! must satisfy S10 (every foot within the reach box of the previous block's nominal foot), S11
//! (yaw step) and S12 (height step of the same leg); every foot must lie in a region, on its
//! plane (S13). The block's centroid is the trunk position (the offsets sum to zero for the
//! built-in robots), so S9 holds with zero deviation.

use crate::error::PlannerError;
use crate::robot::Robot;
use crate::scenario::region::Region;
use crate::scenario::{Scenario, TrunkPose};
use std::f64::consts::PI;

/// Smallest distance (m) of a witness foot from every edge of its region.
pub const FOOT_MARGIN: f64 = 0.01;
/// The witness keeps this much (m) inside the reach box S10.
pub const REACH_SLACK: f64 = 0.005;
/// The witness keeps this much (m) inside the height step S12.
pub const HEIGHT_SLACK: f64 = 0.002;
/// The witness keeps this much (rad) inside the yaw step S11.
pub const YAW_SLACK: f64 = 0.01;

/// The saturated-linear sin of S3: `(−1)^k clamp(θ − kπ, −1, 1)` with `k = round(θ/π)`.
pub fn pwl_sin(theta: f64) -> f64 {
    let k = (theta / PI).round();
    let sign = if (k as i64).rem_euclid(2) == 0 {
        1.0
    } else {
        -1.0
    };
    sign * (theta - k * PI).clamp(-1.0, 1.0)
}

/// The saturated-linear cos of S3: `pwl_sin(θ + π/2)`.
pub fn pwl_cos(theta: f64) -> f64 {
    pwl_sin(theta + PI / 2.0)
}

/// The nominal stance about `pose` with the piecewise-linear sin/cos (the MICP's S8).
pub fn pwl_stance(robot: &Robot, pose: [f64; 3]) -> Vec<[f64; 2]> {
    let (c, s) = (pwl_cos(pose[2]), pwl_sin(pose[2]));
    robot
        .legs
        .iter()
        .map(|l| {
            let (cp, sp) = (l.hip_angle.cos(), l.hip_angle.sin());
            [
                pose[0] + l.hip_radius * (cp * c - sp * s),
                pose[1] + l.hip_radius * (sp * c + cp * s),
            ]
        })
        .collect()
}

fn exact_stance(robot: &Robot, pose: [f64; 3]) -> Vec<[f64; 2]> {
    robot.nominal_stance([pose[0], pose[1]], pose[2])
}

/// Validated regions, for foothold queries (each region's box rejects most of them fast).
pub(crate) struct Ground {
    regions: Vec<Region>,
}

impl Ground {
    pub(crate) fn new(regions: &[(String, Vec<[f64; 3]>)]) -> Result<Ground, PlannerError> {
        let regions = super::shapes::check_regions(regions)?;
        Ok(Ground { regions })
    }

    /// The highest region holding `(x, y)` at least `margin` inside every edge, and its height.
    pub(crate) fn support(&self, x: f64, y: f64, margin: f64) -> Option<(usize, f64)> {
        let mut best: Option<(usize, f64)> = None;
        for (i, r) in self.regions.iter().enumerate() {
            let b = r.xy_bounds();
            if x < b[0] || x > b[1] || y < b[2] || y > b[3] {
                continue;
            }
            if r.halfspaces().iter().all(|h| h.violation(x, y) <= -margin) {
                let z = r.height_at(x, y);
                if !matches!(best, Some((_, bz)) if bz >= z) {
                    best = Some((i, z));
                }
            }
        }
        best
    }
}

fn within_reach(feet: &[[f64; 2]], prev_nominal: &[[f64; 2]], reach: f64) -> bool {
    feet.iter()
        .zip(prev_nominal)
        .all(|(f, n)| (f[0] - n[0]).abs() <= reach && (f[1] - n[1]).abs() <= reach)
}

/// Walks `path` greedily (the farthest valid path point per block) and returns the trunk poses
/// of the walk, the first being `path[0]` and the last the end of the path; an error message
/// naming the path point where no next stance exists.
pub(crate) fn search(
    ground: &Ground,
    path: &[[f64; 3]],
    robot: &Robot,
) -> Result<Vec<[f64; 3]>, String> {
    let reach = robot.reach_half_side - REACH_SLACK;
    let dz = robot.max_step_height_change - HEIGHT_SLACK;
    let yaw_step = robot.max_yaw_change - YAW_SLACK;
    let start = path[0];
    let feet0 = exact_stance(robot, start);
    let mut z_prev = Vec::with_capacity(feet0.len());
    for (leg, f) in feet0.iter().enumerate() {
        match ground.support(f[0], f[1], FOOT_MARGIN) {
            Some((_, z)) => z_prev.push(z),
            None => {
                return Err(format!(
                "the start foot of leg {} at ({:.3}, {:.3}) is not {FOOT_MARGIN} m inside a region",
                robot.legs[leg].name, f[0], f[1]
            ))
            }
        }
    }
    let mut prev_nominal = feet0;
    let mut walk = vec![start];
    let mut i = 0;
    let last = path.len() - 1;
    while i < last {
        let mut best: Option<(usize, Vec<[f64; 2]>, Vec<f64>)> = None;
        for (j, &pose) in path.iter().enumerate().skip(i + 1) {
            if (pose[2] - path[i][2]).abs() > yaw_step {
                break;
            }
            let feet = pwl_stance(robot, pose);
            if !within_reach(&feet, &prev_nominal, reach) {
                break;
            }
            let mut zs = Vec::with_capacity(feet.len());
            for (leg, f) in feet.iter().enumerate() {
                match ground.support(f[0], f[1], FOOT_MARGIN) {
                    Some((_, z)) if (z - z_prev[leg]).abs() <= dz => zs.push(z),
                    _ => break,
                }
            }
            if zs.len() == feet.len() {
                best = Some((j, feet, zs));
            }
        }
        match best {
            Some((j, feet, zs)) => {
                walk.push(path[j]);
                prev_nominal = feet;
                z_prev = zs;
                i = j;
            }
            None => {
                let p = path[i];
                return Err(format!(
                    "no witness stance beyond the trunk pose ({:.3}, {:.3}, yaw {:.3}) after {} blocks",
                    p[0],
                    p[1],
                    p[2],
                    walk.len() - 1
                ));
            }
        }
        if walk.len() > 10_000 {
            return Err("the witness walk exceeds 10000 blocks".into());
        }
    }
    Ok(walk)
}

/// Re-checks a witness walk against a loaded scenario: the first pose is the start pose, the
/// last the goal pose; between consecutive stances S10 (reach), S11 (yaw step) and S12 (height
/// step) hold; every foot lies in a region of the scenario, on its plane. Returns one message
/// per violation (empty: the walk is a feasible stage-1 path to the goal).
pub fn verify_witness(scenario: &Scenario, walk: &[TrunkPose]) -> Vec<String> {
    let robot = scenario.robot();
    let mut out = Vec::new();
    let (Some(first), Some(last)) = (walk.first(), walk.last()) else {
        return vec!["the walk is empty".into()];
    };
    let close = |a: &TrunkPose, b: &TrunkPose| {
        (a.position[0] - b.position[0]).abs() < 1e-6
            && (a.position[1] - b.position[1]).abs() < 1e-6
            && (a.yaw - b.yaw).abs() < 1e-6
    };
    if !close(first, &scenario.start().pose) {
        out.push(format!(
            "the walk starts at {first:?}, not at the start pose"
        ));
    }
    if !close(last, scenario.goal()) {
        out.push(format!("the walk ends at {last:?}, not at the goal pose"));
    }
    let pose = |p: &TrunkPose| [p.position[0], p.position[1], p.yaw];
    let mut prev_nominal = exact_stance(robot, pose(first));
    let mut z_prev: Vec<f64> = scenario.start_stance().iter().map(|f| f[2]).collect();
    let tol = 1e-9;
    for (k, w) in walk.iter().enumerate().skip(1) {
        let dyaw = (w.yaw - walk[k - 1].yaw).abs();
        if dyaw > robot.max_yaw_change + tol {
            out.push(format!(
                "block {k}: yaw step {dyaw:.4} > {:.4} (S11)",
                robot.max_yaw_change
            ));
        }
        let feet = pwl_stance(robot, pose(w));
        for (leg, (f, n)) in feet.iter().zip(&prev_nominal).enumerate() {
            let name = &robot.legs[leg].name;
            let d = (f[0] - n[0]).abs().max((f[1] - n[1]).abs());
            if d > robot.reach_half_side + tol {
                out.push(format!("block {k}, leg {name}: {d:.4} m from the previous nominal foot > reach {} (S10)", robot.reach_half_side));
            }
            let z = scenario
                .regions()
                .iter()
                .filter(|r| r.contains_xy(f[0], f[1]))
                .map(|r| r.height_at(f[0], f[1]))
                .find(|z| (z - z_prev[leg]).abs() <= robot.max_step_height_change + tol);
            match z {
                Some(z) => z_prev[leg] = z,
                None => out.push(format!(
                    "block {k}, leg {name}: no region at ({:.4}, {:.4}) within {} m of the previous height {:.4} (S12/S13)",
                    f[0], f[1], robot.max_step_height_change, z_prev[leg]
                )),
            }
        }
        prev_nominal = feet;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pwl_matches_the_saturated_shapes() {
        // FORMULATION.md S3 table: sin = θ on [−1, 1], 1 on [1, π−1]; cos = 1 on [−0.5708, 0.5708].
        assert_eq!(pwl_sin(0.3), 0.3);
        assert_eq!(pwl_sin(1.5), 1.0);
        assert!((pwl_sin(PI - 0.5) - 0.5).abs() < 1e-12);
        assert!((pwl_sin(-2.0) + 1.0).abs() < 1e-12);
        assert_eq!(pwl_cos(0.4), 1.0);
        assert!((pwl_cos(PI / 2.0)).abs() < 1e-12);
        assert!((pwl_cos(1.0) - (PI / 2.0 - 1.0)).abs() < 1e-12);
        assert!((pwl_cos(PI) + 1.0).abs() < 1e-12);
    }
}

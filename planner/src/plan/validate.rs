//! [`Plan::validate`]: the independent re-check of a plan against its scenario, one function per
//! concern — footholds (regions, planes, leg order, step height, reach S10), gait (swing groups,
//! consecutive swings, landings), schedule (sample times and stance feet, the CoM ellipsoid),
//! swing paths (timing against the schedule, end points, terrain clearance), goal and shortfall,
//! and motion (CoM and k_O integration, the k_G bound of §4.3, CWC margins recomputed).

use super::{Plan, PLAN_FORMAT};
use crate::contact::plan::ContactPlan;
use crate::cwc::cone::WrenchCone;
use crate::cwc::margin::{
    required_wrench_with_gravity, required_wrench_zero_cam_with_gravity, MarginParams,
    DEFAULT_EQ_TOL,
};
use crate::cwc::rays::Contact;
use crate::limits;
use crate::motion::trajectory::{MotionPlan, MotionSample};
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use crate::swing;
use nalgebra::{Vector3, Vector6};

/// Position tolerance of the foothold checks (m).
const TOL: f64 = 1e-5;
/// Time tolerance against the schedule (s).
const TIME_TOL: f64 = 1e-9;

impl Plan {
    /// Re-checks the plan against `scenario`; returns every violation found (empty = valid).
    pub fn validate(&self, scenario: &Scenario) -> Vec<String> {
        let mut v = Vec::new();
        if self.format != PLAN_FORMAT {
            v.push(format!(
                "format: expected `{PLAN_FORMAT}`, got `{}`",
                self.format
            ));
        }
        let n = scenario.robot().legs.len();
        if self.robot.legs.len() != n
            || self.footsteps.len() < n
            || !self.footsteps.len().is_multiple_of(n)
        {
            v.push(format!(
                "footsteps: {} entries for {} legs",
                self.footsteps.len(),
                n
            ));
            return v;
        }
        self.check_footholds(scenario, &mut v);
        self.check_gait(scenario, &mut v);
        if let Some(schedule) = self.check_schedule(scenario, &mut v) {
            self.check_swings(scenario, &schedule, &mut v);
        }
        self.check_goal(scenario, &mut v);
        self.check_motion(scenario, &mut v);
        v
    }

    /// Every footstep: index, region, plane, leg order; planned steps also height change, reach
    /// and phase.
    fn check_footholds(&self, scenario: &Scenario, v: &mut Vec<String>) {
        let robot = scenario.robot();
        let n = robot.legs.len();
        for (k, f) in self.footsteps.iter().enumerate() {
            if f.index != k {
                v.push(format!("footsteps[{k}]: index {} (expected {k})", f.index));
            }
        }
        for (k, f) in self.footsteps.iter().enumerate() {
            let Some(r) = scenario.regions().iter().find(|r| r.name() == f.region) else {
                v.push(format!("footsteps[{}]: unknown region `{}`", k, f.region));
                continue;
            };
            if let Some(h) = r
                .halfspaces()
                .iter()
                .find(|h| h.violation(f.position[0], f.position[1]) > TOL)
            {
                v.push(format!(
                    "footsteps[{}]: ({:.4}, {:.4}) outside region {} by {:.2e} m",
                    k,
                    f.position[0],
                    f.position[1],
                    f.region,
                    h.violation(f.position[0], f.position[1])
                ));
            }
            let d = r.plane_distance(f.position);
            if d.abs() > TOL {
                v.push(format!(
                    "footsteps[{}]: {:.2e} m off the plane of {}",
                    k, d, f.region
                ));
            }
            if robot.legs.get(k % n).map(|l| l.name.as_str()) != Some(f.leg.as_str()) {
                v.push(format!(
                    "footsteps[{}]: leg {} out of the robot's order",
                    k, f.leg
                ));
            }
            if k >= n {
                self.check_step(scenario, k, v);
            }
        }
    }

    /// A planned step `k` (not the initial stance): height change, reach box (S10), phase.
    fn check_step(&self, scenario: &Scenario, k: usize, v: &mut Vec<String>) {
        let robot = scenario.robot();
        let n = robot.legs.len();
        let (f, prev) = (&self.footsteps[k], &self.footsteps[k - n]);
        let dz = (f.position[2] - prev.position[2]).abs();
        if dz > robot.max_step_height_change + TOL {
            v.push(format!(
                "footsteps[{}]: step height change {dz:.4} m > {}",
                k, robot.max_step_height_change
            ));
        }
        // Reach (S10): within the reach box of the previous block's nominal foot.
        let b = k / n - 1;
        let blk = &self.footsteps[b * n..(b + 1) * n];
        let cx = blk.iter().map(|s| s.position[0]).sum::<f64>() / n as f64;
        let cy = blk.iter().map(|s| s.position[1]).sum::<f64>() / n as f64;
        let nom = robot.nominal_foot(k % n, [cx, cy], blk[0].yaw);
        // The planner's nominal point uses the piecewise-linear sin/cos, which differ from the
        // true ones by at most ~0.22, i.e. 0.22·L in position.
        let reach = robot.reach_half_side + 0.25 * robot.legs[k % n].hip_radius + TOL;
        if (f.position[0] - nom[0]).abs() > reach || (f.position[1] - nom[1]).abs() > reach {
            v.push(format!(
                "footsteps[{}]: beyond the reach box of the previous stance",
                k
            ));
        }
        if f.phase == 0 {
            v.push(format!("footsteps[{}]: a planned step has phase 0", k));
        }
    }

    /// Gait: allowed swing groups, the same leg never in consecutive phases, phases in order,
    /// one landing footstep per swinging leg.
    fn check_gait(&self, scenario: &Scenario, v: &mut Vec<String>) {
        let robot = scenario.robot();
        let mut last_phase: Vec<Option<usize>> = vec![None; robot.legs.len()];
        for (k, ph) in self.phases.iter().enumerate() {
            if ph.index != k + 1 {
                v.push(format!(
                    "phases[{k}]: index {} (expected {})",
                    ph.index,
                    k + 1
                ));
            }
            let idx: Vec<usize> = ph.swing.iter().filter_map(|l| robot.leg_index(l)).collect();
            if idx.len() != ph.swing.len() || idx.is_empty() {
                v.push(format!("phases[{k}]: unknown or no legs {:?}", ph.swing));
                continue;
            }
            if idx.len() > 1 && !robot.can_swing_together(&idx) {
                v.push(format!(
                    "phases[{k}]: legs {:?} may not swing together",
                    ph.swing
                ));
            }
            for &l in &idx {
                if last_phase[l] == Some(ph.index.saturating_sub(1)) && ph.index > 1 {
                    v.push(format!(
                        "phases[{k}]: leg {} swings in two consecutive phases",
                        robot.legs[l].name
                    ));
                }
                last_phase[l] = Some(ph.index);
            }
            let landing = self
                .footsteps
                .iter()
                .filter(|f| f.phase == ph.index)
                .count();
            if landing != idx.len() {
                v.push(format!(
                    "phases[{k}]: {} legs swing but {landing} footsteps land",
                    idx.len()
                ));
            }
        }
    }

    /// The samples follow the schedule of these footsteps and phases (times, stance feet), and
    /// the robust CoM stays in its ellipsoid about the nominal CoM. Returns the schedule when
    /// it could be built.
    fn check_schedule(&self, scenario: &Scenario, v: &mut Vec<String>) -> Option<Schedule> {
        let contact = ContactPlan {
            legs: self.robot.legs.clone(),
            footsteps: self.footsteps.clone(),
            phases: self.phases.clone(),
            solves: self.contact_solves.clone(),
        };
        let schedule = match Schedule::new(&contact, scenario) {
            Ok(s) => s,
            Err(e) => {
                v.push(format!("phases: {e}"));
                return None;
            }
        };
        let ac = scenario.motion().com_ellipsoid;
        for (label, mp) in self.motion_plans() {
            if mp.samples.len() != schedule.samples.len() {
                v.push(format!(
                    "{label}.samples: {} samples, the schedule of these phases has {}",
                    mp.samples.len(),
                    schedule.samples.len()
                ));
                continue;
            }
            for (k, (s, want)) in mp.samples.iter().zip(&schedule.samples).enumerate() {
                let same_feet = s.contacts.len() == want.contacts.len()
                    && s.contacts.iter().zip(&want.contacts).all(|(c, w)| {
                        (0..3).all(|a| (c.position[a] - w.position[a]).abs() <= 1e-9)
                    });
                if (s.t - want.t).abs() > TIME_TOL || !same_feet {
                    v.push(format!(
                        "{label}.samples[{k}]: time or stance feet differ from the schedule"
                    ));
                    break;
                }
                if label == "motion" {
                    let u: f64 = (0..3)
                        .map(|a| ((s.com[a] - want.r_bar[a]) / ac[a]).powi(2))
                        .sum::<f64>()
                        .sqrt();
                    if u > 1.0 + 1e-4 {
                        v.push(format!(
                            "{label}.samples[{k}]: CoM outside its ellipsoid ({u:.4})"
                        ));
                    }
                }
            }
        }
        Some(schedule)
    }

    /// Swing paths (absent in files written before the field: nothing to check): one per
    /// planned footstep, in the schedule's order; each starts at the foot's previous foothold at
    /// its phase's lift-off, ends on the footstep at touchdown, has increasing knot times, and
    /// stays above every region it passes over ([`swing::terrain_violation`]).
    fn check_swings(&self, scenario: &Scenario, schedule: &Schedule, v: &mut Vec<String>) {
        if self.swing.is_empty() {
            return;
        }
        if self.swing.len() != schedule.swings.len() {
            v.push(format!(
                "swing: {} paths, the schedule has {} swinging footsteps",
                self.swing.len(),
                schedule.swings.len()
            ));
            return;
        }
        for (k, (got, want)) in self.swing.iter().zip(&schedule.swings).enumerate() {
            if got.footstep != want.footstep || got.leg != want.leg || got.phase != want.phase {
                v.push(format!(
                    "swing[{k}]: footstep {} of {} in phase {}, the schedule swings footstep {} \
                     of {} in phase {}",
                    got.footstep, got.leg, got.phase, want.footstep, want.leg, want.phase
                ));
                continue;
            }
            check_swing_path(k, got, want, scenario, v);
        }
    }

    /// Goal: the flag and the shortfall agree with the last stance. (`goal_reached: true` far
    /// from the goal is not flagged: it is the default of files written before the field.)
    fn check_goal(&self, scenario: &Scenario, v: &mut Vec<String>) {
        let n = scenario.robot().legs.len();
        let last = &self.footsteps[self.footsteps.len() - n..];
        let positions: Vec<[f64; 3]> = last.iter().map(|f| f.position).collect();
        let trunk = crate::stance::trunk_of(&positions);
        let goal = crate::stance::trunk_of(&scenario.goal_stance());
        let d = (trunk[0] - goal[0]).hypot(trunk[1] - goal[1]);
        if !self.goal_reached && d <= limits::GOAL_TOLERANCE {
            v.push(format!(
                "goal_reached: false, but the last stance's trunk is {d:.4} m from the goal (≤ {} m)",
                limits::GOAL_TOLERANCE
            ));
        }
        match &self.shortfall {
            Some(_) if self.goal_reached => {
                v.push("shortfall: present although goal_reached is true".to_string())
            }
            Some(sf) => {
                let off = (sf.position[0] - trunk[0]).hypot(sf.position[1] - trunk[1]);
                if off > 1e-6 || (sf.distance - d).abs() > 1e-6 {
                    v.push(format!(
                        "shortfall: position ({:.4}, {:.4}) and distance {:.4} m, but the last \
                         stance's trunk is at ({:.4}, {:.4}), {d:.4} m from the goal",
                        sf.position[0], sf.position[1], sf.distance, trunk[0], trunk[1]
                    ));
                }
            }
            None => {}
        }
    }

    /// Motion: CoM integration of every trajectory; for the robust motion also the k_O
    /// integration, k_G = k_O − m r × ṙ and the bound s_k ≥ ‖k_G‖_{w,1} (§4.3); margins
    /// recomputed (negative ones allowed only for the ZMP baselines).
    fn check_motion(&self, scenario: &Scenario, v: &mut Vec<String>) {
        let mass = scenario.robot().mass;
        for (label, mp) in self.motion_plans() {
            let zero_cam = label != "motion";
            if mp.samples.is_empty() {
                v.push(format!("{label}.samples: empty"));
            }
            check_integration(label, &mp.samples, v);
            if !zero_cam {
                check_momentum(label, mp, scenario, v);
            }
            for (k, s) in mp.samples.iter().enumerate() {
                match recompute_margin(s, scenario, mass, zero_cam) {
                    Ok(m) => {
                        if (m - s.cwc_margin).abs() > 1e-4 * (1.0 + m.abs()) {
                            v.push(format!(
                                "{label}.samples[{k}]: cwc_margin {} but recomputed {m}",
                                s.cwc_margin
                            ));
                        }
                        if !zero_cam && m < -1e-6 {
                            v.push(format!(
                                "{label}.samples[{k}]: negative margin {m:.3e} at t = {:.2}",
                                s.t
                            ));
                        }
                    }
                    Err(e) => v.push(format!("{label}.samples[{k}]: {e}")),
                }
            }
        }
    }
}

/// One swing path against the schedule's: lift-off and touchdown times and points, increasing
/// times, and terrain clearance.
fn check_swing_path(
    k: usize,
    got: &swing::SwingPath,
    want: &swing::SwingPath,
    scenario: &Scenario,
    v: &mut Vec<String>,
) {
    let (Some(first), Some(last)) = (got.knots.first(), got.knots.last()) else {
        v.push(format!("swing[{k}]: no knots"));
        return;
    };
    let (w0, w1) = (&want.knots[0], &want.knots[want.knots.len() - 1]);
    if got.knots.len() < 2 || (first.t - w0.t).abs() > TIME_TOL || (last.t - w1.t).abs() > TIME_TOL
    {
        v.push(format!(
            "swing[{k}]: runs from t = {} to {}, the schedule swings {} in [{}, {}]",
            first.t, last.t, got.leg, w0.t, w1.t
        ));
    }
    if got.knots.windows(2).any(|w| !(w[1].t > w[0].t)) {
        v.push(format!("swing[{k}]: knot times do not increase"));
    }
    let off = |a: [f64; 3], b: [f64; 3]| (0..3).any(|i| (a[i] - b[i]).abs() > TOL);
    if off(first.position, w0.position) || off(last.position, w1.position) {
        v.push(format!(
            "swing[{k}]: does not start at the previous foothold of {} and end on footstep {}",
            got.leg, got.footstep
        ));
    }
    let points: Vec<Vector3<f64>> = got
        .knots
        .iter()
        .map(|q| Vector3::from(q.position))
        .collect();
    if let Some((p, depth, r)) = swing::terrain_violation(&points, scenario.regions()) {
        v.push(format!(
            "swing[{k}]: the {} foot passes {depth:.4} m below region {} at ({:.4}, {:.4}, {:.4})",
            got.leg,
            scenario.regions()[r].name(),
            p.x,
            p.y,
            p.z
        ));
    }
}

fn check_integration(label: &str, samples: &[MotionSample], v: &mut Vec<String>) {
    for k in 0..samples.len().saturating_sub(1) {
        let (a, b) = (&samples[k], &samples[k + 1]);
        let dt = b.t - a.t;
        if dt <= 0.0 {
            v.push(format!(
                "{label}.samples[{}]: time does not increase",
                k + 1
            ));
            continue;
        }
        for ax in 0..3 {
            let pos = b.com[ax] - a.com[ax] - dt / 2.0 * (a.com_velocity[ax] + b.com_velocity[ax]);
            let vel = b.com_velocity[ax] - a.com_velocity[ax] - dt * b.com_acceleration[ax];
            if pos.abs() > 1e-5 || vel.abs() > 1e-4 {
                v.push(format!(
                    "{label}.samples[{}]: CoM integration residual {pos:.2e} / {vel:.2e}",
                    k + 1
                ));
                break;
            }
        }
    }
}

/// The robust motion's angular momentum (§4.3–§4.4): backward-Euler `k_O` integration,
/// `k_G = k_O − m r × ṙ` as written, and the planner's bound `s_k ≥ ‖k_G‖_{w,1}` with the
/// scenario's `momentum_norm_weights`.
fn check_momentum(label: &str, mp: &MotionPlan, scenario: &Scenario, v: &mut Vec<String>) {
    let mass = scenario.robot().mass;
    let w = scenario.motion().momentum_norm_weights;
    for (k, pair) in mp.samples.windows(2).enumerate() {
        let (a, b) = (&pair[0], &pair[1]);
        let dt = b.t - a.t;
        let worst = (0..3)
            .map(|ax| {
                (b.angular_momentum[ax] - a.angular_momentum[ax] - dt * b.angular_momentum_rate[ax])
                    .abs()
            })
            .fold(0.0, f64::max);
        if worst > 1e-5 {
            v.push(format!(
                "{label}.samples[{}]: angular momentum integration residual {worst:.2e}",
                k + 1
            ));
            break;
        }
    }
    for (k, s) in mp.samples.iter().enumerate() {
        let r = Vector3::from(s.com);
        let kg = Vector3::from(s.angular_momentum) - mass * r.cross(&Vector3::from(s.com_velocity));
        let written = Vector3::from(s.centroidal_momentum);
        if (kg - written).amax() > 1e-6 * (1.0 + kg.amax()) {
            v.push(format!(
                "{label}.samples[{k}]: centroidal_momentum is not k_O − m r × ṙ (off by {:.2e})",
                (kg - written).amax()
            ));
        }
        if let Some(bound) = s.momentum_bound {
            let norm = crate::motion::trajectory::weighted_momentum_norm(&w, &kg.into());
            if norm > bound + 1e-5 * (1.0 + bound.abs()) {
                v.push(format!(
                    "{label}.samples[{k}]: ‖k_G‖_w,1 = {norm:.6} exceeds the momentum bound {bound:.6}"
                ));
            }
        }
    }
}

fn recompute_margin(
    s: &MotionSample,
    scenario: &Scenario,
    mass: f64,
    zero_cam: bool,
) -> Result<f64, crate::error::PlannerError> {
    let contacts: Vec<Contact> = s
        .contacts
        .iter()
        .map(|c| {
            let mu = scenario
                .regions()
                .iter()
                .position(|r| {
                    r.plane_distance(c.position).abs() < 1e-5
                        && r.contains_xy(c.position[0], c.position[1])
                })
                .map(|r| scenario.region_friction(r))
                .unwrap_or(scenario.friction());
            Contact::new(Vector3::from(c.position), Vector3::from(c.normal), mu)
        })
        .collect();
    let cone = WrenchCone::from_contacts(&contacts, scenario.friction_edges())?;
    let r = Vector3::from(s.com);
    let w: Vector6<f64> = if zero_cam {
        required_wrench_zero_cam_with_gravity(
            &r,
            &Vector3::from(s.com_acceleration),
            mass,
            scenario.motion().gravity,
        )
    } else {
        required_wrench_with_gravity(
            &r,
            &Vector3::from(s.com_acceleration),
            &Vector3::from(s.angular_momentum_rate),
            mass,
            scenario.motion().gravity,
        )
    };
    let p_d = contacts
        .iter()
        .fold(Vector3::zeros(), |a, c| a + c.position)
        / contacts.len().max(1) as f64;
    let params = MarginParams {
        q_w: scenario.motion().disturbance_weights,
        p_d,
        eq_tol: DEFAULT_EQ_TOL,
    };
    Ok(cone.margin(&w, &params)?.signed)
}

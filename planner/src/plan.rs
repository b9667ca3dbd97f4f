//! [`Plan`]: everything the two stages produce, serialised exactly per PLAN_FORMAT.md
//! (`strider-plan/1`), and [`Plan::validate`], which re-checks a plan independently of how it was
//! made: footholds in their regions and on their planes, gait rules, reach and step height,
//! the CoM integration, and the CWC margins recomputed from the trajectory.
//!
//! [`Plan::from_json_str`] / [`Plan::from_file`] read a plan file with every size and magnitude
//! bounded by [`crate::limits`] before anything is derived from it (file size, counts of
//! footsteps, phases, samples and regions, and |coordinate| ≤ 1e4 m), so that validating a hostile
//! file costs time and memory proportional to its size.
//!
//! `goal_reached` (default `true` for files written before it existed) says whether the last
//! stance's trunk ended within [`crate::limits::GOAL_TOLERANCE`] of the goal; when it did not,
//! `shortfall` says why replanning stopped (a stall, or the horizon ran out), where the trunk got
//! to and which regions near the way no foot reached.

use crate::contact::{ContactPlan, ContactSolve, Footstep, Phase};
use crate::cwc::{
    required_wrench_with_gravity, required_wrench_zero_cam_with_gravity, Contact, MarginParams,
    WrenchCone, DEFAULT_EQ_TOL,
};
use crate::error::PlannerError;
use crate::limits;
use crate::motion::{MotionPlan, MotionSample};
use crate::scenario::Scenario;
use nalgebra::{Vector3, Vector6};
use serde::{Deserialize, Serialize};

/// The `format` tag of plan files.
pub const PLAN_FORMAT: &str = "strider-plan/1";

/// The robot summary of a plan file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobotInfo {
    /// Robot name.
    pub name: String,
    /// Leg names in order.
    pub legs: Vec<String>,
    /// Total mass (kg).
    pub mass: f64,
}

/// A region of a plan file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegionInfo {
    /// Region name.
    pub name: String,
    /// Polygon vertices.
    pub vertices: Vec<[f64; 3]>,
    /// Upward unit normal.
    pub normal: [f64; 3],
}

/// Which ZMP baseline `Plan::zmp_baseline` holds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ZmpKind {
    /// The tracking QP of FORMULATION.md §5.
    #[default]
    Tracking,
    /// The ZMP kept in the shrunk support polygon.
    SupportPolygon,
}

/// A complete plan (PLAN_FORMAT.md).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// Always [`PLAN_FORMAT`].
    pub format: String,
    /// Scenario name.
    pub scenario: String,
    /// Robot summary.
    pub robot: RobotInfo,
    /// Friction coefficient μ.
    pub friction: f64,
    /// Edges of the linearised friction cones.
    pub friction_edges: usize,
    /// The safe regions.
    pub regions: Vec<RegionInfo>,
    /// Initial stance, then every planned step.
    pub footsteps: Vec<Footstep>,
    /// The gait phase diagram.
    pub phases: Vec<Phase>,
    /// One entry per receding stage-1 plan.
    pub contact_solves: Vec<ContactSolve>,
    /// The robust motion (stage 2).
    pub motion: MotionPlan,
    /// The ZMP baseline, scored with zero centroidal angular momentum.
    pub zmp_baseline: MotionPlan,
    /// Which baseline `zmp_baseline` is (`"tracking"` when absent, as in older files).
    #[serde(default)]
    pub zmp_kind: ZmpKind,
    /// The support-polygon ZMP baseline, when both were planned (`--zmp both`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub zmp_support_polygon: Option<MotionPlan>,
    /// Whether the last stance's trunk is within [`crate::limits::GOAL_TOLERANCE`] of the goal
    /// (absent in older files: `true`).
    #[serde(default = "default_true")]
    pub goal_reached: bool,
    /// Why and where the plan stopped short of the goal (`None` when the goal was reached).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shortfall: Option<Shortfall>,
}

fn default_true() -> bool {
    true
}

/// Why receding planning stopped before the goal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StopReason {
    /// A receding plan brought the trunk less than [`crate::limits::STALL_PROGRESS`] closer.
    Stalled,
    /// Every plan of `horizon.plans` was solved, still making progress.
    HorizonEnded,
}

impl std::fmt::Display for StopReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            StopReason::Stalled => "stalled",
            StopReason::HorizonEnded => "horizon-ended",
        })
    }
}

/// A region near the way to the goal that no foot of the last stance stands on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NearRegion {
    /// Region name.
    pub name: String,
    /// Distance (m, in the plane) from the region to the segment trunk → goal.
    pub from_path: f64,
    /// Distance (m, in the plane) from the region to the nearest foot of the last stance.
    pub from_feet: f64,
}

/// Where and why a plan stopped short of its goal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Shortfall {
    /// Why replanning stopped.
    pub reason: StopReason,
    /// The last receding plan solved (0-based).
    pub plan: usize,
    /// The trunk position `[x, y]` reached (centroid of the last stance, S7).
    pub position: [f64; 2],
    /// Distance (m, in the plane) left to the goal trunk position.
    pub distance: f64,
    /// How much closer (m) the last plan brought the trunk.
    pub progress: f64,
    /// Up to three regions near the way that no foot reached, nearest the way first.
    pub regions: Vec<NearRegion>,
}

impl std::fmt::Display for Shortfall {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let what = match self.reason {
            StopReason::Stalled => format!(
                "no progress toward the goal in plan {} ({:.4} m closer, less than {} m)",
                self.plan,
                self.progress,
                crate::limits::STALL_PROGRESS
            ),
            StopReason::HorizonEnded => format!(
                "the horizon ended after plan {} (raise horizon.plans)",
                self.plan
            ),
        };
        write!(
            f,
            "{what}; trunk reached ({:.4}, {:.4}), {:.4} m from the goal",
            self.position[0], self.position[1], self.distance
        )?;
        if !self.regions.is_empty() {
            let list: Vec<String> = self
                .regions
                .iter()
                .map(|r| {
                    format!(
                        "{} ({:.3} m from the nearest foot, {:.3} m off the way)",
                        r.name, r.from_feet, r.from_path
                    )
                })
                .collect();
            write!(
                f,
                "; regions near the way that no foot reached: {}",
                list.join(", ")
            )?;
        }
        Ok(())
    }
}

impl Plan {
    /// Assembles a plan from the stages' results.
    pub fn new(
        scenario: &Scenario,
        contact: ContactPlan,
        motion: MotionPlan,
        zmp: MotionPlan,
    ) -> Plan {
        let robot = scenario.robot();
        Plan {
            format: PLAN_FORMAT.to_string(),
            scenario: scenario.name().to_string(),
            robot: RobotInfo {
                name: robot.name.clone(),
                legs: contact.legs.clone(),
                mass: robot.mass,
            },
            friction: scenario.friction(),
            friction_edges: scenario.friction_edges(),
            regions: scenario
                .regions()
                .iter()
                .map(|r| RegionInfo {
                    name: r.name().to_string(),
                    vertices: r.vertices().to_vec(),
                    normal: r.normal(),
                })
                .collect(),
            footsteps: contact.footsteps,
            phases: contact.phases,
            contact_solves: contact.solves,
            motion,
            zmp_baseline: zmp,
            zmp_kind: ZmpKind::Tracking,
            zmp_support_polygon: None,
            goal_reached: true,
            shortfall: None,
        }
    }

    /// Parses a plan file's text, bounding every count and coordinate ([`crate::limits`]);
    /// errors name the field (`footsteps[3].position[0]: coordinate 9.2e18 exceeds the limit ...`).
    pub fn from_json_str(text: &str) -> Result<Plan, PlannerError> {
        let plan: Plan =
            serde_json::from_str(text).map_err(|e| PlannerError::Json(e.to_string()))?;
        plan.check_limits()?;
        Ok(plan)
    }

    /// Reads a plan file (at most [`crate::limits::MAX_PLAN_BYTES`]) with [`Plan::from_json_str`].
    pub fn from_file(path: impl AsRef<std::path::Path>) -> Result<Plan, PlannerError> {
        let path = path.as_ref();
        limits::check_file_size(path, limits::MAX_PLAN_BYTES)?;
        let text = std::fs::read_to_string(path).map_err(|e| PlannerError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Plan::from_json_str(&text).map_err(|e| match e {
            PlannerError::Json(m) => PlannerError::Json(format!("{}: {m}", path.display())),
            other => other,
        })
    }

    /// Checks the sizes and magnitudes of a plan against [`crate::limits`]: legs, footsteps
    /// (`legs + plans × steps`), phases (≤ footsteps), contact solves (≤ plans), regions and their
    /// vertices, samples per trajectory and contacts per sample (≤ legs), and every position.
    pub fn check_limits(&self) -> Result<(), PlannerError> {
        use limits::{check_coordinate, check_count};
        check_count(
            "robot.legs",
            "legs",
            self.robot.legs.len(),
            limits::MAX_LEGS,
        )?;
        let max_steps = limits::MAX_LEGS + limits::MAX_PLANS * limits::MAX_STEPS;
        check_count("footsteps", "footsteps", self.footsteps.len(), max_steps)?;
        check_count("phases", "phases", self.phases.len(), max_steps)?;
        check_count(
            "contact_solves",
            "contact solves",
            self.contact_solves.len(),
            limits::MAX_PLANS,
        )?;
        check_count(
            "regions",
            "regions",
            self.regions.len(),
            limits::MAX_REGIONS,
        )?;
        for (i, r) in self.regions.iter().enumerate() {
            let path = format!("regions[{i}].vertices");
            check_count(&path, "vertices", r.vertices.len(), limits::MAX_VERTICES)?;
            for (k, v) in r.vertices.iter().enumerate() {
                for (a, &x) in v.iter().enumerate() {
                    check_coordinate(x, &format!("{path}[{k}][{a}]"))?;
                }
            }
        }
        for (i, f) in self.footsteps.iter().enumerate() {
            for (a, &x) in f.position.iter().enumerate() {
                check_coordinate(x, &format!("footsteps[{i}].position[{a}]"))?;
            }
        }
        for (label, mp) in self.motion_plans() {
            let path = format!("{label}.samples");
            check_count(&path, "samples", mp.samples.len(), limits::MAX_SAMPLES)?;
            for (k, smp) in mp.samples.iter().enumerate() {
                check_count(
                    &format!("{path}[{k}].contacts"),
                    "contacts",
                    smp.contacts.len(),
                    limits::MAX_LEGS,
                )?;
                for (a, &x) in smp.com.iter().enumerate() {
                    check_coordinate(x, &format!("{path}[{k}].com[{a}]"))?;
                }
                for (c, ct) in smp.contacts.iter().enumerate() {
                    for (a, &x) in ct.position.iter().enumerate() {
                        check_coordinate(x, &format!("{path}[{k}].contacts[{c}].position[{a}]"))?;
                    }
                }
            }
        }
        Ok(())
    }

    /// The stage-2 trajectories with their plan-file names: the robust motion, then the ZMP
    /// baseline(s).
    pub fn motion_plans(&self) -> Vec<(&'static str, &MotionPlan)> {
        let mut out = vec![
            ("motion", &self.motion),
            ("zmp_baseline", &self.zmp_baseline),
        ];
        if let Some(z) = &self.zmp_support_polygon {
            out.push(("zmp_support_polygon", z));
        }
        out
    }

    /// Re-checks the plan against `scenario`; returns every violation found (empty = valid).
    pub fn validate(&self, scenario: &Scenario) -> Vec<String> {
        let mut v = Vec::new();
        let robot = scenario.robot();
        let n = robot.legs.len();
        if self.format != PLAN_FORMAT {
            v.push(format!(
                "format: expected `{PLAN_FORMAT}`, got `{}`",
                self.format
            ));
        }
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
        let tol = 1e-5;
        // Footholds.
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
                .find(|h| h.violation(f.position[0], f.position[1]) > tol)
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
            if d.abs() > tol {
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
            if let Some(prev) = self.footsteps.get(k.wrapping_sub(n)).filter(|_| k >= n) {
                let dz = (f.position[2] - prev.position[2]).abs();
                if dz > robot.max_step_height_change + tol {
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
                // The planner's nominal point uses the piecewise-linear sin/cos, which differ from
                // the true ones by at most ~0.22, i.e. 0.22·L in position.
                let reach = robot.reach_half_side + 0.25 * robot.legs[k % n].hip_radius + tol;
                if (f.position[0] - nom[0]).abs() > reach || (f.position[1] - nom[1]).abs() > reach
                {
                    v.push(format!(
                        "footsteps[{}]: beyond the reach box of the previous stance",
                        k
                    ));
                }
                if f.phase == 0 {
                    v.push(format!("footsteps[{}]: a planned step has phase 0", k));
                }
            }
        }
        // Gait: allowed swing groups, the same leg never in consecutive phases, phases in order.
        let mut last_phase: Vec<Option<usize>> = vec![None; n];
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
        // Motion: the samples follow the schedule of these footsteps and phases (times, stance
        // feet), and the robust CoM stays in its ellipsoid about the nominal CoM.
        let contact = ContactPlan {
            legs: self.robot.legs.clone(),
            footsteps: self.footsteps.clone(),
            phases: self.phases.clone(),
            solves: self.contact_solves.clone(),
        };
        match crate::schedule::Schedule::new(&contact, scenario) {
            Ok(schedule) => {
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
                        if (s.t - want.t).abs() > 1e-9 || !same_feet {
                            v.push(format!("{label}.samples[{k}]: time or stance feet differ from the schedule"));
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
            }
            Err(e) => v.push(format!("phases: {e}")),
        }
        // Goal: the flag and the shortfall agree with the last stance. (`goal_reached: true` far
        // from the goal is not flagged: it is the default of files written before the field.)
        let last = &self.footsteps[self.footsteps.len() - n..];
        let positions: Vec<[f64; 3]> = last.iter().map(|f| f.position).collect();
        let trunk = crate::pipeline::trunk_of(&positions);
        let goal = crate::pipeline::trunk_of(&scenario.goal_stance());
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
        // Motion: integration and margins recomputed.
        let mass = robot.mass;
        for (label, mp) in self.motion_plans() {
            let zero_cam = label != "motion";
            if mp.samples.is_empty() {
                v.push(format!("{label}.samples: empty"));
            }
            check_integration(label, &mp.samples, &mut v);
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
        v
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

fn recompute_margin(
    s: &MotionSample,
    scenario: &Scenario,
    mass: f64,
    zero_cam: bool,
) -> Result<f64, crate::PlannerError> {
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

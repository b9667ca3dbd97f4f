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

use crate::contact::plan::{ContactPlan, ContactSolve, Footstep, Phase};

mod validate;
use crate::error::PlannerError;
use crate::limits;
use crate::motion::trajectory::MotionPlan;
use crate::scenario::Scenario;
use crate::swing::SwingPath;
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
    /// The swing path of every planned footstep ([`crate::swing`]); empty in files written
    /// before the field existed.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub swing: Vec<SwingPath>,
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
            swing: Vec::new(),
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
    /// (`legs + plans × steps`), phases and swing paths (≤ footsteps), knots per swing path,
    /// contact solves (≤ plans), regions and their vertices, samples per trajectory and contacts
    /// per sample (≤ legs), and every position.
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
        check_count("swing", "swing paths", self.swing.len(), max_steps)?;
        for (i, sw) in self.swing.iter().enumerate() {
            let path = format!("swing[{i}].knots");
            check_count(&path, "knots", sw.knots.len(), limits::MAX_SWING_KNOTS)?;
            for (k, q) in sw.knots.iter().enumerate() {
                for (a, &x) in q.position.iter().enumerate() {
                    check_coordinate(x, &format!("{path}[{k}].position[{a}]"))?;
                }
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
}

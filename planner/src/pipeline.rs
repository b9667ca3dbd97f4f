//! The end-to-end pipeline of FORMULATION.md §0: stage 1 (receding plans) → schedule →
//! stage 2 (robust SOCP) → ZMP baseline(s) → [`Plan`].
//!
//! Receding plans stop early (issue 10, part 7). After plan `k` the trunk position is the
//! centroid of the last stance (S7) and its distance to the goal trunk position (the centroid of
//! the goal stance) is `d_k`, with `d_{−1}` taken at the start stance:
//!
//! - `d_k ≤` [`limits::GOAL_TOLERANCE`]: the goal is reached, no further plan is solved;
//! - else `d_{k−1} − d_k <` [`limits::STALL_PROGRESS`]: a stall (the robot marks time, e.g. at a
//!   gap or a beam no foot can use). Replanning stops and the run fails with
//!   [`PlannerError::Stalled`], unless [`Pipeline::allow_partial`] is set, in which case the
//!   partial plan is completed by stage 2 and flagged `goal_reached: false`;
//! - if every plan of `horizon.plans` is solved without reaching the goal, the plan is flagged
//!   `goal_reached: false` with the reason `horizon-ended` (no error: the horizon is the budget the
//!   scenario asked for, e.g. flat.json's 16 steps towards a goal 3 m away).
//!
//! The report ([`Shortfall`]) names the plan, the position reached, the distance left and up to
//! three regions near the way that no foot of the last stance stands on, ordered by their
//! distance (in the plane) to the segment from the trunk to the goal, then by their distance to
//! the nearest foot.

use crate::contact::formulation::ContactFormulation;
use crate::contact::parts::list::ContactParts;
use crate::contact::planner::{ContactPlanner, ProgressFn};
use crate::error::PlannerError;
use crate::limits;
use crate::motion::parts::MotionParts;
use crate::motion::robust::MotionPlanner;
use crate::motion::zmp::ZmpPlanner;
use crate::motion::zmp_support::SupportPolygonZmpPlanner;
use crate::plan::{NearRegion, Plan, Shortfall, StopReason, ZmpKind};
use crate::scenario::region::Region;
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use modeling::{Options, Solver};

pub use crate::stance::trunk_of;

/// Which ZMP baselines a pipeline run plans (each scored by the CWC margin, §4.5).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ZmpBaselines {
    /// The tracking QP of FORMULATION.md §5 (the default): `Plan::zmp_baseline`.
    #[default]
    Tracking,
    /// The ZMP kept in the support polygon shrunk by `motion.zmp_support_margin`:
    /// `Plan::zmp_baseline` is this one.
    SupportPolygon,
    /// Both: `Plan::zmp_baseline` is the tracking one, `Plan::zmp_support_polygon` the other.
    Both,
}

/// Backends and settings of a pipeline run.
pub struct Pipeline<'s> {
    /// Mixed-integer backend of stage 1.
    pub contact_solver: &'s dyn Solver,
    /// Conic backend of stage 2 and the ZMP baseline.
    pub motion_solver: &'s dyn Solver,
    /// Options of every solve (time limit, threads, verbosity).
    pub options: Options,
    /// Stage-1 formulation.
    pub formulation: ContactFormulation,
    /// Called after each receding stage-1 plan (solve statistics, number of plans).
    pub progress: Option<&'s ProgressFn>,
    /// On a stall, complete and return the partial plan (flagged `goal_reached: false`) instead
    /// of failing with [`PlannerError::Stalled`].
    pub allow_partial: bool,
    /// Which ZMP baselines to plan.
    pub zmp: ZmpBaselines,
    /// Stage-1 parts replacing the formulation's standard ones (`None`: the standard parts;
    /// [`crate::contact::parts`]).
    pub contact_parts: Option<ContactParts>,
    /// Stage-2 parts replacing [`MotionParts::robust`] (`None`: the robust parts;
    /// [`crate::motion::parts`]).
    pub motion_parts: Option<MotionParts>,
    /// Parts of the tracking ZMP baseline replacing [`MotionParts::zmp_tracking`] (`None`: the
    /// standard ones).
    pub zmp_parts: Option<MotionParts>,
    /// Parts of the support-polygon ZMP baseline replacing
    /// [`MotionParts::zmp_support_polygon`] (`None`: the standard ones).
    pub zmp_support_parts: Option<MotionParts>,
}

impl<'s> Pipeline<'s> {
    /// A pipeline with default options and formulation (a stall is an error).
    pub fn new(contact_solver: &'s dyn Solver, motion_solver: &'s dyn Solver) -> Self {
        Pipeline {
            contact_solver,
            motion_solver,
            options: Options::default(),
            formulation: ContactFormulation::default(),
            progress: None,
            allow_partial: false,
            zmp: ZmpBaselines::default(),
            contact_parts: None,
            motion_parts: None,
            zmp_parts: None,
            zmp_support_parts: None,
        }
    }

    /// Runs every stage on `scenario`.
    pub fn run(&self, scenario: &Scenario) -> Result<Plan, PlannerError> {
        let mut planner = ContactPlanner::new(self.contact_solver)
            .with_options(self.options.clone())
            .with_formulation(self.formulation);
        if let Some(p) = self.progress {
            planner = planner.with_progress(p);
        }
        if let Some(parts) = &self.contact_parts {
            planner = planner.with_parts(parts.clone());
        }
        let mut tracker = GoalTracker::new(scenario);
        let contact =
            planner.plan_until(scenario, &mut |k, stance| tracker.after_plan(k, stance))?;
        let shortfall = tracker.shortfall(scenario);
        if let Some(s) = &shortfall {
            if s.reason == StopReason::Stalled && !self.allow_partial {
                return Err(PlannerError::Stalled {
                    plan: s.plan,
                    report: s.to_string(),
                });
            }
        }
        let schedule = Schedule::new(&contact, scenario)?;
        let mut motion_planner =
            MotionPlanner::new(self.motion_solver).with_options(self.options.clone());
        if let Some(parts) = &self.motion_parts {
            motion_planner = motion_planner.with_parts(parts.clone());
        }
        let motion = motion_planner.plan(&schedule, scenario)?;
        let tracking = || {
            let mut zmp = ZmpPlanner::new(self.motion_solver).with_options(self.options.clone());
            if let Some(parts) = &self.zmp_parts {
                zmp = zmp.with_parts(parts.clone());
            }
            zmp.plan(&schedule, scenario)
        };
        let support = || {
            let mut zmp = SupportPolygonZmpPlanner::new(self.motion_solver)
                .with_options(self.options.clone());
            if let Some(parts) = &self.zmp_support_parts {
                zmp = zmp.with_parts(parts.clone());
            }
            zmp.plan(&schedule, scenario)
        };
        let (zmp, kind, extra) = match self.zmp {
            ZmpBaselines::Tracking => (tracking()?, ZmpKind::Tracking, None),
            ZmpBaselines::SupportPolygon => (support()?, ZmpKind::SupportPolygon, None),
            ZmpBaselines::Both => (tracking()?, ZmpKind::Tracking, Some(support()?)),
        };
        let mut plan = Plan::new(scenario, contact, motion, zmp);
        plan.zmp_kind = kind;
        plan.zmp_support_polygon = extra;
        plan.goal_reached = shortfall.is_none();
        plan.shortfall = shortfall;
        plan.swing = schedule.swings;
        Ok(plan)
    }
}

/// The goal and stall rules of the module docs, fed the last stance after every receding plan.
#[derive(Clone, Debug)]
pub struct GoalTracker {
    goal: [f64; 2],
    /// Distance before the last plan, distance after it.
    before: f64,
    after: f64,
    /// Last plan seen and its last stance.
    plan: Option<usize>,
    stance: Vec<[f64; 3]>,
    reason: Option<StopReason>,
    plans: usize,
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

impl GoalTracker {
    /// A tracker at the start stance of `scenario`.
    pub fn new(scenario: &Scenario) -> Self {
        let goal = trunk_of(&scenario.goal_stance());
        let stance = scenario.start_stance();
        let d = dist(trunk_of(&stance), goal);
        GoalTracker {
            goal,
            before: d,
            after: d,
            plan: None,
            stance,
            reason: None,
            plans: scenario.horizon().plans,
        }
    }

    /// Records plan `k`'s last stance; `false` when replanning should stop.
    pub fn after_plan(&mut self, k: usize, stance: &[[f64; 3]]) -> bool {
        self.before = self.after;
        self.after = dist(trunk_of(stance), self.goal);
        self.plan = Some(k);
        self.stance = stance.to_vec();
        if self.after <= limits::GOAL_TOLERANCE {
            self.reason = None;
            return false;
        }
        if self.before - self.after < limits::STALL_PROGRESS {
            self.reason = Some(StopReason::Stalled);
            return false;
        }
        if k + 1 >= self.plans {
            self.reason = Some(StopReason::HorizonEnded);
        }
        true
    }

    /// Whether the goal is reached after the plans seen so far.
    pub fn goal_reached(&self) -> bool {
        self.after <= limits::GOAL_TOLERANCE
    }

    /// The report when the goal was not reached (`None` when it was, or before any plan).
    pub fn shortfall(&self, scenario: &Scenario) -> Option<Shortfall> {
        if self.goal_reached() {
            return None;
        }
        let plan = self.plan?;
        let reason = self.reason.unwrap_or(StopReason::HorizonEnded);
        let trunk = trunk_of(&self.stance);
        Some(Shortfall {
            reason,
            plan,
            position: trunk,
            distance: self.after,
            progress: self.before - self.after,
            regions: near_regions(scenario.regions(), &self.stance, trunk, self.goal, 3),
        })
    }
}

/// Up to `max` regions that no foot of `stance` stands on, nearest the segment `from → to` first
/// (then nearest the feet).
pub fn near_regions(
    regions: &[Region],
    stance: &[[f64; 3]],
    from: [f64; 2],
    to: [f64; 2],
    max: usize,
) -> Vec<NearRegion> {
    let mut out: Vec<NearRegion> = regions
        .iter()
        .filter(|r| {
            !stance.iter().any(|p| {
                r.contains_xy(p[0], p[1])
                    && r.plane_distance(*p).abs() <= crate::scenario::START_FOOT_PLANE_TOL
            })
        })
        .map(|r| NearRegion {
            name: r.name().to_string(),
            from_path: polygon_segment_distance(r, from, to),
            from_feet: stance
                .iter()
                .map(|p| polygon_segment_distance(r, [p[0], p[1]], [p[0], p[1]]))
                .fold(f64::INFINITY, f64::min),
        })
        .collect();
    out.sort_by(|a, b| {
        a.from_path
            .total_cmp(&b.from_path)
            .then(a.from_feet.total_cmp(&b.from_feet))
    });
    out.truncate(max);
    out
}

fn point_segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    dist(p, [a[0] + t * dx, a[1] + t * dy])
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Whether the closed segments `ab` and `cd` properly cross (touching counts via the distances).
fn segments_cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (d1, d2) = (cross(c, d, a), cross(c, d, b));
    let (d3, d4) = (cross(a, b, c), cross(a, b, d));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

/// Distance in the plane from a region's polygon to the segment `a → b` (0 if they meet).
fn polygon_segment_distance(r: &Region, a: [f64; 2], b: [f64; 2]) -> f64 {
    if r.contains_xy(a[0], a[1]) || r.contains_xy(b[0], b[1]) {
        return 0.0;
    }
    let v = r.vertices();
    let mut best = f64::INFINITY;
    for k in 0..v.len() {
        let (c, d) = (
            [v[k][0], v[k][1]],
            [v[(k + 1) % v.len()][0], v[(k + 1) % v.len()][1]],
        );
        if segments_cross(a, b, c, d) {
            return 0.0;
        }
        best = best
            .min(point_segment_distance(a, c, d))
            .min(point_segment_distance(b, c, d))
            .min(point_segment_distance(c, a, b));
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    fn data(name: &str) -> Scenario {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../tests/data")
            .join(name);
        Scenario::from_file(path).expect("test scenario loads")
    }

    fn shifted(stance: &[[f64; 3]], dx: f64) -> Vec<[f64; 3]> {
        stance.iter().map(|p| [p[0] + dx, p[1], p[2]]).collect()
    }

    #[test]
    fn tracker_detects_a_stall_and_names_the_unreached_region() {
        let s = data("gap.json");
        let start = s.start_stance();
        let mut t = GoalTracker::new(&s);
        assert!(t.after_plan(0, &shifted(&start, 0.2)), "0.2 m of progress");
        assert!(t.shortfall(&s).is_some());
        // The same stance again (5 mm of progress): a stall.
        assert!(!t.after_plan(1, &shifted(&start, 0.205)));
        let sf = t.shortfall(&s).expect("a shortfall");
        assert_eq!(sf.reason, StopReason::Stalled);
        assert_eq!(sf.plan, 1);
        let trunk = trunk_of(&shifted(&start, 0.205));
        assert_eq!(sf.position, trunk);
        assert!((sf.distance - (1.2 - trunk[0]).hypot(trunk[1])).abs() < 1e-12);
        assert!((sf.progress - 0.005).abs() < 1e-9);
        // Only `far` has no foot on it; its edge is at x = 0.7, the front feet at 0.2 + x_FL.
        assert_eq!(sf.regions.len(), 1);
        assert_eq!(sf.regions[0].name, "far");
        assert_eq!(sf.regions[0].from_path, 0.0);
        let front = start.iter().map(|p| p[0]).fold(f64::MIN, f64::max) + 0.205;
        assert!((sf.regions[0].from_feet - (0.7 - front)).abs() < 1e-9);
        let text = sf.to_string();
        assert!(
            text.contains("no progress toward the goal in plan 1"),
            "{text}"
        );
        assert!(text.contains("far ("), "{text}");
    }

    #[test]
    fn tracker_stops_at_the_goal() {
        let s = data("near_goal.json");
        let mut t = GoalTracker::new(&s);
        assert!(!t.after_plan(0, &s.goal_stance()), "at the goal: stop");
        assert!(t.goal_reached());
        assert!(t.shortfall(&s).is_none());
    }

    #[test]
    fn tracker_reports_a_horizon_that_ends_short() {
        let s = data("near_goal.json");
        let start = s.start_stance();
        let mut t = GoalTracker::new(&s);
        for k in 0..5 {
            assert!(t.after_plan(k, &shifted(&start, 0.03 * (k + 1) as f64)));
        }
        let sf = t.shortfall(&s).expect("0.05 m short");
        assert_eq!(sf.reason, StopReason::HorizonEnded);
        assert_eq!(sf.plan, 4);
        assert!((sf.distance - 0.05).abs() < 1e-9);
        assert!(sf.regions.is_empty(), "the only region has feet on it");
    }

    #[test]
    fn point_and_segment_distances() {
        assert!((point_segment_distance([0.0, 1.0], [-1.0, 0.0], [1.0, 0.0]) - 1.0).abs() < 1e-12);
        assert!((point_segment_distance([3.0, 0.0], [-1.0, 0.0], [1.0, 0.0]) - 2.0).abs() < 1e-12);
        assert!((point_segment_distance([3.0, 4.0], [0.0, 0.0], [0.0, 0.0]) - 5.0).abs() < 1e-12);
        assert!(segments_cross(
            [0.0, -1.0],
            [0.0, 1.0],
            [-1.0, 0.0],
            [1.0, 0.0]
        ));
        assert!(!segments_cross(
            [0.0, 0.5],
            [0.0, 1.0],
            [-1.0, 0.0],
            [1.0, 0.0]
        ));
    }
}

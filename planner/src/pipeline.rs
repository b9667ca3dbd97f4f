//! The end-to-end pipeline of FORMULATION.md §0: stage 1 (all receding plans) → schedule →
//! stage 2 (robust SOCP) → ZMP baseline(s) → [`Plan`].

use crate::contact::{ContactFormulation, ContactPlanner, ProgressFn};
use crate::error::PlannerError;
use crate::motion::{MotionPlanner, SupportPolygonZmpPlanner, ZmpPlanner};
use crate::plan::{Plan, ZmpKind};
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use modeling::{Options, Solver};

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
    /// Which ZMP baselines to plan.
    pub zmp: ZmpBaselines,
}

impl<'s> Pipeline<'s> {
    /// A pipeline with default options and formulation.
    pub fn new(contact_solver: &'s dyn Solver, motion_solver: &'s dyn Solver) -> Self {
        Pipeline {
            contact_solver,
            motion_solver,
            options: Options::default(),
            formulation: ContactFormulation::default(),
            progress: None,
            zmp: ZmpBaselines::default(),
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
        let contact = planner.plan(scenario)?;
        let schedule = Schedule::new(&contact, scenario)?;
        let motion = MotionPlanner::new(self.motion_solver)
            .with_options(self.options.clone())
            .plan(&schedule, scenario)?;
        let tracking = || {
            ZmpPlanner::new(self.motion_solver)
                .with_options(self.options.clone())
                .plan(&schedule, scenario)
        };
        let support = || {
            SupportPolygonZmpPlanner::new(self.motion_solver)
                .with_options(self.options.clone())
                .plan(&schedule, scenario)
        };
        let (zmp, kind, extra) = match self.zmp {
            ZmpBaselines::Tracking => (tracking()?, ZmpKind::Tracking, None),
            ZmpBaselines::SupportPolygon => (support()?, ZmpKind::SupportPolygon, None),
            ZmpBaselines::Both => (tracking()?, ZmpKind::Tracking, Some(support()?)),
        };
        let mut plan = Plan::new(scenario, contact, motion, zmp);
        plan.zmp_kind = kind;
        plan.zmp_support_polygon = extra;
        Ok(plan)
    }
}

//! The ZMP baseline (FORMULATION.md §5, "Recommended" QP, Decision 5): the same CoM integration,
//! boundary conditions and ellipsoids as the robust planner, and
//!
//! ```text
//! min Σ_k w_z ‖z_k − p_{d,xy}(t_k)‖² + w_a Σ_k ‖r̈_k‖²,   z_k = r_{k,xy} − (h_c / g₀) r̈_{k,xy}
//! ```
//!
//! with `h_c` the height of `r̄` above the mean stance height at the sample. Its trajectory is
//! scored with zero centroidal angular momentum (§4.5), so both plans get a margin per sample.
//!
//! The model is the part list [`MotionParts::zmp_tracking`] (`com`, `boundary`, `ellipsoid`,
//! `zmp_tracking`, `acceleration_squares`; [`super::parts`]); [`ZmpPlanner::with_parts`] plans
//! with a list where parts were replaced, removed or added by name.

use super::parts::MotionParts;
use super::readback::{check_solution, samples_of};
use super::trajectory::MotionPlan;
use super::wrench::cones_of;
use crate::error::PlannerError;
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use modeling::{Model, Options, Solver};
use std::time::Instant;

/// The ZMP baseline planner.
pub struct ZmpPlanner<'s> {
    solver: &'s dyn Solver,
    options: Options,
    parts: MotionParts,
}

impl<'s> ZmpPlanner<'s> {
    /// A planner solving through `solver` (Clarabel: the ellipsoids are cones).
    pub fn new(solver: &'s dyn Solver) -> Self {
        ZmpPlanner {
            solver,
            options: Options::default(),
            parts: MotionParts::zmp_tracking(),
        }
    }
    /// Uses these solver options.
    pub fn with_options(mut self, options: Options) -> Self {
        self.options = options;
        self
    }
    /// Declares the model with these parts instead of [`MotionParts::zmp_tracking`].
    pub fn with_parts(mut self, parts: MotionParts) -> Self {
        self.parts = parts;
        self
    }

    /// Declares the model (exposed for export and tests).
    pub fn model(&self, schedule: &Schedule, scenario: &Scenario) -> Result<Model, PlannerError> {
        let (cache, idx) = cones_of(schedule, scenario)?;
        Ok(self.parts.build(schedule, scenario, &cache, &idx)?.model)
    }

    /// Plans the ZMP trajectory and scores it.
    pub fn plan(
        &self,
        schedule: &Schedule,
        scenario: &Scenario,
    ) -> Result<MotionPlan, PlannerError> {
        let zmp = ZeroMomentumPlanning {
            solver: self.solver,
            options: &self.options,
            parts: &self.parts,
            stage: "zmp",
        };
        zmp.plan(schedule, scenario)
    }
}

/// Plans a ZMP baseline from its part list and scores the trajectory with zero centroidal
/// angular momentum (§4.5); shared by both ZMP planners.
pub(crate) struct ZeroMomentumPlanning<'a> {
    pub solver: &'a dyn Solver,
    pub options: &'a Options,
    pub parts: &'a MotionParts,
    /// The stage named by errors (`zmp`, `zmp (support polygon)`).
    pub stage: &'static str,
}

impl ZeroMomentumPlanning<'_> {
    pub(crate) fn plan(
        &self,
        schedule: &Schedule,
        scenario: &Scenario,
    ) -> Result<MotionPlan, PlannerError> {
        let t0 = Instant::now();
        let (cache, idx) = cones_of(schedule, scenario)?;
        let zm = self.parts.build(schedule, scenario, &cache, &idx)?;
        let build_seconds = t0.elapsed().as_secs_f64();
        let sol = self.solver.solve(&zm.model, self.options)?;
        check_solution(&zm.model, &sol, self.stage)?;
        let samples = samples_of(&sol, schedule, scenario, &cache, &idx, &zm.com, None, None)?;
        Ok(MotionPlan {
            seconds: sol.stats.seconds,
            build_seconds,
            status: sol.status.to_string(),
            objective: sol.objective,
            variables: zm.model.num_vars(),
            constraints: zm.model.num_constraints(),
            momentum_norm_weights: scenario.motion().momentum_norm_weights,
            samples,
        })
    }
}

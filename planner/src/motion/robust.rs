//! The robust SOCP of FORMULATION.md §4.4, declared in the DSL.
//!
//! Per sample `k`: `r, ṙ, r̈, k_O, k̇_O ∈ ℝ³`, margin `ε_k ≥ 0`, momentum bound `s_k ≥ 0`; one global
//! `a ≥ 0`. Constraints: the integration of [`dynamics`](super::dynamics) plus
//! `k_{O,k+1} = k_{O,k} + Δt k̇_{O,k+1}`; the CWC rows `a_i·w_k + ν_i ε_k ≤ 0` over the inequality
//! facets and `A_eq w_k = 0` (Decision 4), with `w_k = (m r̈ − m g; k̇_O − r × m g)` (§4.2);
//! the momentum bound of §4.3 for the 8 sign vectors σ,
//! `ω_σ·(k_O − m r̄ × ṙ) + m‖A_cᵀ(ω_σ × ṙ)‖ ≤ s_k`; and `‖(r̈_1, …, r̈_n)‖ ≤ a`.
//! Objective: `min Σ s_k − w_ε Σ_{k≥2} ε_k + w_a a` (weights 1, 0.01, 1e-4 by default).
//!
//! The model is declared by the named parts of [`super::parts`] ([`MotionParts::robust`]).

use super::parts::MotionParts;
use super::readback::{check_solution, samples_of};
use super::trajectory::MotionPlan;
use super::wrench::cones_of;
use crate::error::PlannerError;
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use modeling::{Model, Options, Solver};
use std::time::Instant;

/// Plans the CoM and angular momentum for a schedule (stage 2).
pub struct MotionPlanner<'s> {
    solver: &'s dyn Solver,
    options: Options,
    parts: MotionParts,
}

impl<'s> MotionPlanner<'s> {
    /// A planner solving through `solver` (a conic backend such as Clarabel).
    pub fn new(solver: &'s dyn Solver) -> Self {
        MotionPlanner {
            solver,
            options: Options::default(),
            parts: MotionParts::robust(),
        }
    }
    /// Declares the model with these parts instead of [`MotionParts::robust`] (e.g. one part
    /// replaced; [`super::parts`]).
    pub fn with_parts(mut self, parts: MotionParts) -> Self {
        self.parts = parts;
        self
    }
    /// Uses these solver options.
    pub fn with_options(mut self, options: Options) -> Self {
        self.options = options;
        self
    }

    /// Declares the robust SOCP for `schedule` (exposed for export and benchmarks).
    pub fn model(&self, schedule: &Schedule, scenario: &Scenario) -> Result<Model, PlannerError> {
        let (cache, idx) = cones_of(schedule, scenario)?;
        Ok(self.parts.build(schedule, scenario, &cache, &idx)?.model)
    }

    /// Plans the robust motion.
    pub fn plan(
        &self,
        schedule: &Schedule,
        scenario: &Scenario,
    ) -> Result<MotionPlan, PlannerError> {
        let t0 = Instant::now();
        let (cache, idx) = cones_of(schedule, scenario)?;
        let rm = self.parts.build(schedule, scenario, &cache, &idx)?;
        let momentum = rm.momentum()?;
        let build_seconds = t0.elapsed().as_secs_f64();
        let sol = self.solver.solve(&rm.model, &self.options)?;
        check_solution(&rm.model, &sol, "motion")?;
        let samples = samples_of(
            &sol,
            schedule,
            scenario,
            &cache,
            &idx,
            &rm.com,
            Some(momentum),
            Some(rm.s.as_slice()).filter(|s| s.len() == schedule.samples.len()),
        )?;
        Ok(MotionPlan {
            seconds: sol.stats.seconds,
            build_seconds,
            status: sol.status.to_string(),
            objective: sol.objective,
            variables: rm.model.num_vars(),
            constraints: rm.model.num_constraints(),
            momentum_norm_weights: scenario.motion().momentum_norm_weights,
            samples,
        })
    }
}

//! Replanning from the robot's current stance (FORMULATION.md §2.6, one receding plan at a time).
//!
//! A controller calls [`Replanner::replan`] at its own rate with the stance it measures and the
//! goal it is given; each call re-targets the scenario ([`Scenario::retarget`]: the same checks as
//! the loader, errors naming `start.feet.LEG[i]` or `goal.*`), declares the stage-1 model of one
//! plan of `horizon.steps` movable steps from that stance and solves it with the planner's
//! backend, formulation and parts. Every answer is verified in the original model, as in
//! [`ContactPlanner::plan`].
//!
//! Warm start: every call after the first gives the new model the previous answer's values as
//! start values, matched by variable name ([`StartValues`], `modeling::Model::set_start`). Same
//! stance and a nearby goal: the previous point is still feasible (the goal is only a cost term),
//! so the backend starts with it as incumbent; a new stance: the backend fixes the previous
//! integer assignment (gait, yaw pieces, regions) and solves the rest, and keeps the result only
//! if it passes the model's check. Answers are those of a cold solve up to the gap.
//! [`Replanner::with_warm_start`] turns it off.
//!
//! What it does **not** do yet: it keeps no model or solver state between calls (the model is
//! declared anew — on flat ground with `N_f = 8` that is about a tenth of a replan's time, see
//! README "Replanning").

use super::plan::ContactPlan;
use super::planner::{ContactPlanner, StartValues};
use crate::error::PlannerError;
use crate::scenario::{Horizon, Scenario, Start, TrunkPose};
use std::time::Instant;

/// Plans one receding plan at a time from stances given by the caller (see the module docs).
pub struct Replanner<'s> {
    planner: ContactPlanner<'s>,
    scenario: Scenario,
    replans: usize,
    /// The previous answer's values by name, and whether to use them.
    last: Option<StartValues>,
    warm_start: bool,
}

/// The answer of one [`Replanner::replan`] call.
#[derive(Clone, Debug)]
pub struct Replan {
    /// The start stance (phase 0) and the planned footsteps and phases of the one plan.
    pub plan: ContactPlan,
    /// Wall time of the whole call: validation, declaration, solve and check (s).
    pub seconds: f64,
    /// The backend's solve time (`Stats::seconds`, s).
    pub solve_seconds: f64,
}

impl<'s> ContactPlanner<'s> {
    /// A [`Replanner`] on `scenario`'s terrain, robot and settings, planning `horizon.steps`
    /// movable steps per call (`horizon.plans` is ignored: every call is one plan).
    pub fn replanner(self, scenario: &Scenario) -> Result<Replanner<'s>, PlannerError> {
        let mut scenario = scenario.clone();
        scenario.set_horizon(Horizon {
            steps: scenario.horizon().steps,
            plans: 1,
        })?;
        Ok(Replanner {
            planner: self,
            scenario,
            replans: 0,
            last: None,
            warm_start: true,
        })
    }
}

impl Replanner<'_> {
    /// Whether each call starts from the previous answer (default `true`, see the module docs).
    pub fn with_warm_start(mut self, on: bool) -> Self {
        self.warm_start = on;
        self
    }

    /// Plans from `stance` (one `[x, y, z]` per leg, in the robot's leg order, each inside a
    /// region) with trunk yaw `yaw` towards `goal`.
    pub fn replan(
        &mut self,
        stance: &[[f64; 3]],
        yaw: f64,
        goal: TrunkPose,
    ) -> Result<Replan, PlannerError> {
        let t0 = Instant::now();
        let start = Start {
            pose: TrunkPose {
                position: crate::stance::trunk_of(stance),
                yaw,
            },
            feet: Some(stance.to_vec()),
        };
        let scenario = self.scenario.retarget(&start, &goal)?;
        let seed = self.last.as_ref().filter(|_| self.warm_start);
        let (plan, values) = self
            .planner
            .plan_seeded(&scenario, &mut |_, _| true, seed)?;
        self.last = Some(values);
        self.replans += 1;
        let solve_seconds = plan.solves.iter().map(|s| s.seconds).sum();
        Ok(Replan {
            plan,
            seconds: t0.elapsed().as_secs_f64(),
            solve_seconds,
        })
    }

    /// Number of successful replans so far.
    pub fn replans(&self) -> usize {
        self.replans
    }

    /// The scenario every replan re-targets (terrain, robot, settings; one plan per call).
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }
}

//! Replanning from the robot's current stance (FORMULATION.md §2.6, one receding plan at a time).
//!
//! A controller calls [`Replanner::replan`] at its own rate with the stance it measures and the
//! goal it is given; each call re-targets the scenario ([`Scenario::retarget`]: the same checks as
//! the loader, errors naming `start.feet.LEG[i]` or `goal.*`) and solves the stage-1 model of one
//! plan of `horizon.steps` movable steps from that stance with the planner's backend,
//! formulation and parts. Every answer is verified in the model, as in [`ContactPlanner::plan`].
//!
//! **Kept model and solver.** The replanner keeps the model it declared and a
//! [`modeling::Session`] of the backend. A call with the stance and yaw of the kept model (the
//! robot has not stepped since) changes only the objective: the goal enters the model only
//! through J₁'s goal term (§2.4; the standard parts), whose change is linear in the foot and yaw
//! variables (`objective::goal_term_shift`). A call with a new stance, a goal that changes the
//! first-phase symmetry rule (§2.3, `ContactFormulation::first_swing`), or a planner with its own
//! parts ([`ContactPlanner::with_parts`]) declares the model anew. The session keeps the
//! backend's state between calls ([`modeling::SolveSession`]; branch-and-bound keeps its presolve
//! when the constraints are unchanged and its Clarabel relaxation whenever the sparsity is). A
//! customisation ([`ContactPlanner::with_customization`]) runs when a model is declared, so a kept
//! model keeps what it added; one that replaces or rescales the objective (rather than adding
//! terms to it) needs [`Replanner::with_kept_model`]`(false)`, which turns the kept model off.
//!
//! Warm start: every call after the first gives the model the previous answer's values as start
//! values (by variable, or by name in a new model: [`StartValues`], `modeling::Model::set_start`).
//! Same stance and a nearby goal: the previous point is still feasible (the goal is only a cost
//! term), so the backend starts with it as incumbent; a new stance: the backend fixes the previous
//! integer assignment (gait, yaw pieces, regions) and solves the rest, and keeps the result only
//! if it passes the model's check. Answers are those of a cold solve up to the gap.
//! [`Replanner::with_warm_start`] turns it off.

use super::input::PlanInput;
use super::model::ContactModel;
use super::parts::goal_term_shift;
use super::plan::ContactPlan;
use super::planner::{seed_by_name, single_plan, ContactPlanner, StartValues};
use super::symmetry::FirstPhaseRule;
use crate::error::PlannerError;
use crate::scenario::{Horizon, Scenario, Start, TrunkPose};
use modeling::Session;
use std::time::Instant;

/// Plans one receding plan at a time from stances given by the caller (see the module docs).
pub struct Replanner<'s> {
    planner: ContactPlanner<'s>,
    scenario: Scenario,
    session: Session<'s>,
    replans: usize,
    kept_calls: usize,
    /// The previous answer's values by name, and whether to use them.
    last: Option<StartValues>,
    warm_start: bool,
    keep_model: bool,
    kept: Option<KeptModel>,
}

/// The declared model the replanner keeps and what it was declared for.
struct KeptModel {
    cm: ContactModel,
    start: Vec<[f64; 3]>,
    start_yaw: f64,
    rule: Option<FirstPhaseRule>,
    /// The goal feet and yaw the model's objective holds now.
    goal: Vec<[f64; 3]>,
    goal_yaw: f64,
    /// The objective as declared (for `declared_goal`), so updates do not accumulate rounding.
    objective: modeling::Objective,
    declared_goal: (Vec<[f64; 3]>, f64),
    /// The last answer's values (the next call's start values).
    values: Vec<f64>,
}

/// The answer of one [`Replanner::replan`] call.
#[derive(Clone, Debug)]
pub struct Replan {
    /// The start stance (phase 0) and the planned footsteps and phases of the one plan.
    pub plan: ContactPlan,
    /// Wall time of the whole call: validation, declaration or objective update, solve and
    /// check (s).
    pub seconds: f64,
    /// The backend's solve time (`Stats::seconds`, s).
    pub solve_seconds: f64,
    /// Whether the call kept the previous call's model (only the goal term changed).
    pub kept_model: bool,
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
            session: Session::open(self.solver()),
            planner: self,
            scenario,
            replans: 0,
            kept_calls: 0,
            last: None,
            warm_start: true,
            keep_model: true,
            kept: None,
        })
    }
}

impl Replanner<'_> {
    /// Whether each call starts from the previous answer (default `true`, see the module docs).
    pub fn with_warm_start(mut self, on: bool) -> Self {
        self.warm_start = on;
        self
    }

    /// Whether a call with an unchanged stance keeps the previous model and only moves its goal
    /// term (default `true`, see the module docs); `false` declares every model anew.
    pub fn with_kept_model(mut self, on: bool) -> Self {
        self.keep_model = on;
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
        let input = self.planner.first_input(&scenario);
        let kept_model = self.update_kept(&input)?;
        let kept_now = if kept_model { self.kept.take() } else { None };
        let mut kept = match kept_now {
            Some(k) => k,
            None => self.declare(&input)?,
        };
        let session = &mut self.session;
        let solved = self
            .planner
            .solve_built(&kept.cm, &input, 0, &mut |m, o| session.solve(m, o));
        let sol = match solved {
            Ok(sol) => sol,
            Err(e) => {
                // Keep the model (its objective is this call's) for the next call.
                self.kept = Some(kept);
                return Err(e);
            }
        };
        let plan = single_plan(&scenario, &kept.cm, &sol);
        kept.values.clone_from(&sol.values);
        if self.keep_model {
            self.kept = Some(kept);
        } else {
            self.last = Some(values_by_name(&kept.cm, &kept.values));
        }
        self.replans += 1;
        self.kept_calls += usize::from(kept_model);
        Ok(Replan {
            solve_seconds: sol.stats.seconds,
            plan,
            seconds: t0.elapsed().as_secs_f64(),
            kept_model,
        })
    }

    /// Moves the kept model's goal term to `input`'s goal and sets its start values, when the
    /// kept model was declared for `input`'s stance, yaw and first-phase rule; `Ok(false)` when
    /// there is no such model (then the caller declares one).
    fn update_kept(&mut self, input: &PlanInput) -> Result<bool, PlannerError> {
        let rule = input.formulation.first_swing.rule(input);
        let usable = self.keep_model && self.planner.standard_parts();
        let Some(k) = self.kept.as_mut().filter(|k| {
            usable && k.start == input.start && k.start_yaw == input.start_yaw && k.rule == rule
        }) else {
            return Ok(false);
        };
        if k.goal != input.goal || k.goal_yaw != input.goal_yaw {
            let weights = input.settings.goal_weights;
            let (g0, y0) = (&k.declared_goal.0, k.declared_goal.1);
            let delta = goal_term_shift(&k.cm, weights, (g0, y0), (&input.goal, input.goal_yaw))?;
            let base = &k.objective;
            let expr = base.expr.clone() + delta;
            k.cm.model.set_objective(base.sense, expr)?;
            k.goal.clone_from(&input.goal);
            k.goal_yaw = input.goal_yaw;
        }
        k.cm.model.clear_starts();
        if self.warm_start {
            let vars: Vec<modeling::Var> = k.cm.model.vars().collect();
            for (v, &value) in vars.into_iter().zip(&k.values) {
                k.cm.model.set_start(v, value)?;
            }
        }
        Ok(true)
    }

    /// Declares the model of `input`, seeded by name with the previous answer (of the kept
    /// model, else of the last declared one).
    fn declare(&mut self, input: &PlanInput) -> Result<KeptModel, PlannerError> {
        let mut cm = self.planner.build(input, 0)?;
        if self.warm_start {
            if let Some(k) = self.kept.as_ref().filter(|k| !k.values.is_empty()) {
                seed_by_name(&mut cm, &values_by_name(&k.cm, &k.values))?;
            } else if let Some(seed) = &self.last {
                seed_by_name(&mut cm, seed)?;
            }
        }
        Ok(KeptModel {
            objective: cm.model.objective().clone(),
            start: input.start.clone(),
            start_yaw: input.start_yaw,
            rule: input.formulation.first_swing.rule(input),
            goal: input.goal.clone(),
            goal_yaw: input.goal_yaw,
            declared_goal: (input.goal.clone(), input.goal_yaw),
            values: Vec::new(),
            cm,
        })
    }

    /// The kept model (declared for the last call's stance, its objective at the last call's
    /// goal), if any: what a next call with the same stance solves again.
    pub fn model(&self) -> Option<&ContactModel> {
        self.kept.as_ref().map(|k| &k.cm)
    }

    /// Number of successful replans so far.
    pub fn replans(&self) -> usize {
        self.replans
    }

    /// How many successful replans kept the previous call's model.
    pub fn kept_model_replans(&self) -> usize {
        self.kept_calls
    }

    /// How many solves reused the backend's kept state ([`modeling::Session::reuses`]).
    pub fn solver_reuses(&self) -> u64 {
        self.session.reuses()
    }

    /// The scenario every replan re-targets (terrain, robot, settings; one plan per call).
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }
}

/// The values `values` (one per variable) of `cm` by variable name.
fn values_by_name(cm: &ContactModel, values: &[f64]) -> StartValues {
    cm.model
        .vars()
        .zip(values)
        .map(|(v, &x)| (cm.model.var_name(v).to_string(), x))
        .collect()
}

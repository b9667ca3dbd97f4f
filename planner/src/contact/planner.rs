//! [`ContactPlanner`]: declares one [`ContactModel`] per receding plan, solves it through the
//! `&dyn modeling::Solver` it was given, checks the answer in the original model and merges the
//! plans into a [`ContactPlan`] (FORMULATION.md §2.6). Replanning from a measured stance is in
//! `replan.rs`.

use super::formulation::{ContactFormulation, GaitEncoding};
use super::input::PlanInput;
use super::model::ContactModel;
use super::parts::list::ContactParts;
use super::plan::{ContactPlan, ContactSolve, Footstep, Phase};
use crate::error::PlannerError;
use crate::scenario::Scenario;
use indexmap::IndexMap;
use modeling::{Model, Options, Solution, SolveError, Solver, Status};

/// Tolerance of the independent check of every stage-1 solution.
pub const CHECK_TOLERANCE: f64 = 1e-5;

/// A progress callback: the statistics of the receding plan just solved, and the number of plans.
pub type ProgressFn = dyn Fn(&ContactSolve, usize);

/// A model customisation: called with every declared model (and the receding plan's index) before
/// it is solved, so a user can add variables, constraints or objective terms with the DSL without
/// touching the planner (see `examples/custom_formulation.rs`).
pub type CustomizeFn = dyn Fn(&mut ContactModel, usize) -> Result<(), PlannerError>;

/// Values of a solved stage-1 model by variable name: the start values of the next model
/// ([`modeling::Model::set_start`]), matched by name (see [`Replanner`](super::Replanner)).
pub type StartValues = IndexMap<String, f64>;

/// Plans footsteps, gait and yaw for a scenario (stage 1).
pub struct ContactPlanner<'s> {
    solver: &'s dyn Solver,
    options: Options,
    formulation: ContactFormulation,
    progress: Option<&'s ProgressFn>,
    customize: Option<&'s CustomizeFn>,
    parts: Option<ContactParts>,
}

impl<'s> ContactPlanner<'s> {
    /// A planner solving through `solver` with default options (gap from the scenario's
    /// `contact.mip_gap`) and the default (strong) formulation.
    pub fn new(solver: &'s dyn Solver) -> Self {
        ContactPlanner {
            solver,
            options: Options::default(),
            formulation: ContactFormulation::default(),
            progress: None,
            customize: None,
            parts: None,
        }
    }
    /// Uses these solver options (time limit, threads, verbosity; the relative gap is always the
    /// scenario's `contact.mip_gap`).
    pub fn with_options(mut self, options: Options) -> Self {
        self.options = options;
        self
    }
    /// Calls `progress(solve, plans)` after each receding plan is solved (for command-line progress).
    pub fn with_progress(mut self, progress: &'s ProgressFn) -> Self {
        self.progress = Some(progress);
        self
    }
    /// Applies `customize` to every model before it is solved (and to exported models).
    pub fn with_customization(mut self, customize: &'s CustomizeFn) -> Self {
        self.customize = Some(customize);
        self
    }
    /// Uses this formulation.
    pub fn with_formulation(mut self, formulation: ContactFormulation) -> Self {
        self.formulation = formulation;
        self
    }
    /// Declares every plan's model with these parts instead of the standard ones of the
    /// formulation (`ContactParts::from_formulation(&f).replace("yaw", ...)`, see
    /// [`parts`](super::parts)); the formulation's switches still size the model estimate.
    pub fn with_parts(mut self, parts: ContactParts) -> Self {
        self.parts = Some(parts);
        self
    }

    /// The input of the first receding plan of `scenario`.
    pub fn first_input<'a>(&self, scenario: &'a Scenario) -> PlanInput<'a> {
        PlanInput {
            robot: scenario.robot(),
            regions: scenario.regions(),
            start: scenario.start_stance(),
            start_yaw: scenario.start().pose.yaw,
            goal: scenario.goal_stance(),
            goal_yaw: scenario.goal().yaw,
            steps: scenario.horizon().steps,
            settings: scenario.contact(),
            formulation: self.formulation,
            last_swing: Vec::new(),
        }
    }

    /// The declared model of the first receding plan (for export, dumps and benchmarks).
    pub fn first_model(&self, scenario: &Scenario) -> Result<ContactModel, PlannerError> {
        self.build(&self.first_input(scenario), 0)
    }

    /// The model of receding plan `k` (solving plans `0..k` first, since each starts where the
    /// previous one ended).
    pub fn model_of_plan(
        &self,
        scenario: &Scenario,
        k: usize,
    ) -> Result<ContactModel, PlannerError> {
        let mut input = self.first_input(scenario);
        for p in 0..k {
            let (cm, sol) = self.solve_one(&input, p)?;
            let (stance, yaw, swing) = last_stance(&cm, &sol);
            input.start = stance;
            input.start_yaw = yaw;
            input.last_swing = swing;
        }
        self.build(&input, k)
    }

    pub(super) fn build(
        &self,
        input: &PlanInput,
        plan: usize,
    ) -> Result<ContactModel, PlannerError> {
        // Bound the model before declaring it (planner::limits).
        let edges: Vec<usize> = input.regions.iter().map(|r| r.halfspaces().len()).collect();
        crate::estimate::ContactModelSize::estimate(
            input.robot,
            &edges,
            input.steps,
            input.settings.octagon_sides,
            self.formulation.gait.resolve(input.robot) == GaitEncoding::Matrix,
        )
        .check(input.steps, input.regions.len())?;
        let built = match &self.parts {
            Some(parts) => parts.build(input),
            None => ContactModel::build(input),
        };
        let mut cm = built.map_err(|e| match e {
            PlannerError::Unreachable {
                step,
                leg,
                nearest,
                message,
                ..
            } => PlannerError::Unreachable {
                plan,
                step,
                leg,
                nearest,
                message,
            },
            other => other,
        })?;
        if let Some(f) = self.customize {
            f(&mut cm, plan)?;
        }
        Ok(cm)
    }

    /// Builds and solves receding plan `plan`.
    fn solve_one(
        &self,
        input: &PlanInput,
        plan: usize,
    ) -> Result<(ContactModel, Solution), PlannerError> {
        let cm = self.build(input, plan)?;
        let sol = self.solve_built(&cm, input, plan, &mut |m, o| self.solver.solve(m, o))?;
        Ok((cm, sol))
    }

    /// Solves the declared model of receding plan `plan` through `solve` (the planner's backend
    /// or a session of it) at the scenario's gap, and checks the answer in the model: an
    /// unusable status or a failed check is an error naming the plan.
    pub(super) fn solve_built(
        &self,
        cm: &ContactModel,
        input: &PlanInput,
        plan: usize,
        solve: &mut dyn FnMut(&Model, &Options) -> Result<Solution, SolveError>,
    ) -> Result<Solution, PlannerError> {
        // The relative gap is the scenario's `contact.mip_gap` (Decision 7: 1e-4 by default).
        let mut options = self.options.clone();
        options.rel_gap = input.settings.mip_gap;
        let sol = solve(&cm.model, &options)?;
        let usable = matches!(sol.status, Status::Optimal | Status::AlmostOptimal)
            || (sol.status.is_limit() && sol.has_point());
        if !usable || !sol.has_point() {
            let hint = match sol.status {
                Status::Infeasible => "the goal or the next region may be out of reach: check the regions' gaps against the reach box, and `horizon.steps`".to_string(),
                s if s.is_limit() => "no incumbent before the limit: raise the time limit or shorten `horizon.steps`".to_string(),
                _ => format!("the {} backend could not solve the model", sol.backend),
            };
            return Err(PlannerError::NoPlan {
                stage: "contact",
                plan,
                status: sol.status.to_string(),
                hint,
            });
        }
        let violations = cm.model.check(&sol, CHECK_TOLERANCE);
        if !violations.is_empty() {
            let text: Vec<String> = violations.iter().take(5).map(ToString::to_string).collect();
            return Err(PlannerError::Unverified {
                stage: "contact",
                plan,
                violations: text.join("; "),
            });
        }
        Ok(sol)
    }

    /// The backend.
    pub fn solver(&self) -> &'s dyn Solver {
        self.solver
    }

    /// Whether the planner declares the standard parts of its formulation (no
    /// [`ContactPlanner::with_parts`]), whose only use of the goal is the objective's goal term.
    pub(super) fn standard_parts(&self) -> bool {
        self.parts.is_none()
    }

    /// Plans every receding plan of `scenario` and merges them.
    pub fn plan(&self, scenario: &Scenario) -> Result<ContactPlan, PlannerError> {
        self.plan_until(scenario, &mut |_, _| true)
    }

    /// Plans receding plans of `scenario` one after another and merges them, calling
    /// `keep_going(plan, last_stance)` after each; planning stops early when it returns `false`
    /// (the pipeline's goal and stall rules), else after `horizon.plans` plans.
    pub fn plan_until(
        &self,
        scenario: &Scenario,
        keep_going: &mut dyn FnMut(usize, &[[f64; 3]]) -> bool,
    ) -> Result<ContactPlan, PlannerError> {
        let robot = scenario.robot();
        let legs: Vec<String> = robot.legs.iter().map(|l| l.name.clone()).collect();
        let mut footsteps = start_footsteps(scenario, &legs);
        let mut phases: Vec<Phase> = Vec::new();
        let mut solves = Vec::new();
        let mut input = self.first_input(scenario);
        for plan in 0..scenario.horizon().plans {
            let (cm, sol) = self.solve_one(&input, plan)?;
            append_plan(
                &cm,
                &sol,
                plan,
                scenario,
                &legs,
                &mut phases,
                &mut footsteps,
            );
            solves.push(solve_record(plan, &cm, &sol));
            if let (Some(cb), Some(last)) = (self.progress, solves.last()) {
                cb(last, scenario.horizon().plans);
            }
            let (stance, yaw, swing) = last_stance(&cm, &sol);
            let more = keep_going(plan, &stance);
            input.start = stance;
            input.start_yaw = yaw;
            input.last_swing = swing;
            if !more {
                break;
            }
        }
        Ok(ContactPlan {
            legs,
            footsteps,
            phases,
            solves,
        })
    }
}

/// Sets the start value of every variable of `cm` named in `seed` (names the model does not
/// have are skipped).
pub(super) fn seed_by_name(cm: &mut ContactModel, seed: &StartValues) -> Result<(), PlannerError> {
    for (name, &value) in seed {
        if let Ok(v) = cm.model.var_by_name(name) {
            cm.model.set_start(v, value)?;
        }
    }
    Ok(())
}

/// The one-plan [`ContactPlan`] of a solved model of `scenario`'s first receding plan: the
/// start stance as phase 0, then the plan's footsteps and phases.
pub(super) fn single_plan(scenario: &Scenario, cm: &ContactModel, sol: &Solution) -> ContactPlan {
    let legs: Vec<String> = scenario
        .robot()
        .legs
        .iter()
        .map(|l| l.name.clone())
        .collect();
    let mut footsteps = start_footsteps(scenario, &legs);
    let mut phases = Vec::new();
    append_plan(cm, sol, 0, scenario, &legs, &mut phases, &mut footsteps);
    ContactPlan {
        legs,
        footsteps,
        phases,
        solves: vec![solve_record(0, cm, sol)],
    }
}

/// The start stance of `scenario` as footsteps (phase 0, plan 0).
fn start_footsteps(scenario: &Scenario, legs: &[String]) -> Vec<Footstep> {
    let regions = scenario.regions();
    scenario
        .start_stance()
        .iter()
        .enumerate()
        .map(|(l, p)| Footstep {
            index: l,
            leg: legs[l].clone(),
            leg_index: l,
            position: *p,
            yaw: scenario.start().pose.yaw,
            region: scenario
                .start_regions()
                .get(l)
                .map(|&r| regions[r].name().to_string())
                .unwrap_or_default(),
            phase: 0,
            plan: 0,
        })
        .collect()
}

/// Appends the phases (empty local phases compressed, §2.6) and the footsteps of the solved
/// receding plan `plan` to the merged plan.
fn append_plan(
    cm: &ContactModel,
    sol: &Solution,
    plan: usize,
    scenario: &Scenario,
    legs: &[String],
    phases: &mut Vec<Phase>,
    footsteps: &mut Vec<Footstep>,
) {
    let n = legs.len();
    let regions = scenario.regions();
    // Local phase of every movable step, then compress empty phases (§2.6).
    let local: Vec<usize> = cm
        .phase
        .iter()
        .map(|e| e.eval(&sol.values).round().max(0.0) as usize)
        .collect();
    let mut used: Vec<usize> = local.clone();
    used.sort_unstable();
    used.dedup();
    let offset = phases.len();
    for &p in &used {
        let swing: Vec<String> = (0..cm.steps)
            .filter(|&i| local[i] == p)
            .map(|i| legs[i % n].clone())
            .collect();
        let mut swing_sorted: Vec<(usize, String)> = swing
            .into_iter()
            .map(|s| (legs.iter().position(|l| *l == s).unwrap_or(0), s))
            .collect();
        swing_sorted.sort();
        phases.push(Phase {
            index: phases.len() + 1,
            swing: swing_sorted.into_iter().map(|(_, s)| s).collect(),
        });
    }
    for i in 0..cm.steps {
        let [x, y, z] = cm.feet[i];
        let r = cm.region_of(i, sol);
        let global = offset + used.iter().position(|&p| p == local[i]).unwrap_or(0) + 1;
        footsteps.push(Footstep {
            index: footsteps.len(),
            leg: legs[i % n].clone(),
            leg_index: i % n,
            position: [sol.value(x), sol.value(y), sol.value(z)],
            yaw: sol.value(cm.yaw[i / n]),
            region: regions[r].name().to_string(),
            phase: global,
            plan,
        });
    }
}

/// The solve statistics of receding plan `plan`.
fn solve_record(plan: usize, cm: &ContactModel, sol: &Solution) -> ContactSolve {
    let integers = cm
        .model
        .vars()
        .filter(|&v| cm.model.var_data(v).is_some_and(|d| d.kind.is_integral()))
        .count();
    ContactSolve {
        plan,
        backend: sol.backend.clone(),
        status: sol.status.to_string(),
        objective: sol.objective,
        best_bound: sol.best_bound,
        gap: sol.gap(),
        seconds: sol.stats.seconds,
        nodes: sol.stats.nodes,
        variables: cm.model.num_vars(),
        integers,
        constraints: cm.model.num_constraints(),
    }
}

/// The last stance (positions), yaw, and the legs of the last phase of a solved plan.
fn last_stance(cm: &ContactModel, sol: &Solution) -> (Vec<[f64; 3]>, f64, Vec<usize>) {
    let n = cm.legs;
    let first = cm.steps - n;
    let stance = (first..cm.steps)
        .map(|i| cm.feet[i].map(|v| sol.value(v)))
        .collect();
    let yaw = cm.yaw.last().map(|&v| sol.value(v)).unwrap_or(0.0);
    let phases: Vec<i64> = cm
        .phase
        .iter()
        .map(|e| e.eval(&sol.values).round() as i64)
        .collect();
    let last = phases.iter().copied().max().unwrap_or(0);
    let swing = (0..cm.steps)
        .filter(|&i| phases[i] == last)
        .map(|i| i % n)
        .collect();
    (stance, yaw, swing)
}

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

use super::dynamics::ComVars;
use super::parts::MotionParts;
use super::trajectory::{ContactPoint, MotionPlan, MotionSample};
use crate::cwc::cache::ConeCache;
use crate::cwc::cone::WrenchCone;
use crate::cwc::margin::{
    required_wrench_with_gravity, required_wrench_zero_cam_with_gravity, MarginParams,
    DEFAULT_EQ_TOL,
};
use crate::error::PlannerError;
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use modeling::{sum, LinExpr, Model, Options, Solution, Solver, Status, Var};
use nalgebra::{Vector3, Vector6};
use std::time::Instant;

/// Independent-check tolerance of a stage-2 solution (interior-point accuracy).
pub const MOTION_CHECK_TOLERANCE: f64 = 1e-5;

/// Plans the CoM and angular momentum for a schedule (stage 2).
pub struct MotionPlanner<'s> {
    solver: &'s dyn Solver,
    options: Options,
    parts: MotionParts,
}

/// The cones of every sample (shared by the cache).
pub(crate) fn cones_of(
    schedule: &Schedule,
    scenario: &Scenario,
) -> Result<(ConeCache, Vec<usize>), PlannerError> {
    let mut cache = ConeCache::new(scenario.friction_edges());
    let mut idx = Vec::with_capacity(schedule.samples.len());
    for (k, s) in schedule.samples.iter().enumerate() {
        if s.contacts.len() < 2 {
            return Err(PlannerError::InvalidField {
                field: format!("schedule.samples[{k}]"),
                message: format!(
                    "{} contact(s) at t = {:.2} s: at least 2 are needed",
                    s.contacts.len(),
                    s.t
                ),
            });
        }
        let degenerate = |reason: String| PlannerError::DegenerateStance {
            t: s.t,
            feet: feet_of(scenario, &s.stance, &s.contacts),
            reason,
        };
        let cone = cache.cone_for(&s.contacts).map_err(|e| match e {
            PlannerError::CwcNumerical { message } => degenerate(message),
            other => other,
        })?;
        // Distinct feet give a cone of rank 5 (all feet on one line) or 6; a lower rank means
        // the feet coincide and no moment can be resisted.
        if cone.rank() < 5 {
            return Err(degenerate(format!(
                "its contact wrench cone has rank {} < 5: the feet coincide (within the rank \
                 tolerance), so the stance cannot resist any moment",
                cone.rank()
            )));
        }
        let key = crate::cwc::cache::StanceKey::new(&s.contacts, scenario.friction_edges());
        idx.push(
            cache
                .index_of(&key)
                .ok_or_else(|| PlannerError::CwcNumerical {
                    message: "cone cache lost an entry".into(),
                })?,
        );
    }
    Ok((cache, idx))
}

/// `FL (x, y, z), FR (x, y, z), …` for the stance legs of a sample.
fn feet_of(
    scenario: &Scenario,
    stance: &[usize],
    contacts: &[crate::cwc::rays::Contact],
) -> String {
    stance
        .iter()
        .zip(contacts)
        .map(|(&l, c)| {
            let name = scenario
                .robot()
                .legs
                .get(l)
                .map_or_else(|| format!("leg {l}"), |leg| leg.name.clone());
            format!(
                "{name} ({:.3}, {:.3}, {:.3})",
                c.position.x, c.position.y, c.position.z
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

pub(crate) fn cone_at(cache: &ConeCache, i: usize) -> Result<&WrenchCone, PlannerError> {
    cache
        .get_index(i)
        .map(|(_, c)| c)
        .ok_or_else(|| PlannerError::CwcNumerical {
            message: "cone cache index".into(),
        })
}

/// `w = (m r̈ − m g; k̇_O − r × m g)` as six affine expressions, `g = (0, 0, −g₀)`.
pub(crate) fn wrench_exprs(
    m_: f64,
    g0: f64,
    r: &[Var; 3],
    rdd: &[Var; 3],
    kd: &[Var; 3],
) -> [LinExpr; 6] {
    [
        m_ * rdd[0],
        m_ * rdd[1],
        m_ * rdd[2] + m_ * g0,
        kd[0] + (m_ * g0) * r[1],
        kd[1] - (m_ * g0) * r[0],
        LinExpr::from(kd[2]),
    ]
}

pub(crate) fn dot6(a: &[f64], w: &[LinExpr; 6]) -> LinExpr {
    sum((0..6).map(|i| w[i].clone() * a[i]))
}

pub(crate) fn params(scenario: &Scenario, p_d: Vector3<f64>) -> MarginParams {
    MarginParams {
        q_w: scenario.motion().disturbance_weights,
        p_d,
        eq_tol: DEFAULT_EQ_TOL,
    }
}

fn contact_points(schedule: &Schedule, scenario: &Scenario, k: usize) -> Vec<ContactPoint> {
    let s = &schedule.samples[k];
    s.stance
        .iter()
        .zip(&s.contacts)
        .map(|(&l, c)| ContactPoint {
            leg: scenario.robot().legs[l].name.clone(),
            position: [c.position.x, c.position.y, c.position.z],
            normal: [c.normal.x, c.normal.y, c.normal.z],
        })
        .collect()
}

/// `k_O` and `k̇_O` variables per sample.
pub(crate) type MomentumVars<'a> = (&'a [[Var; 3]], &'a [[Var; 3]]);

/// Builds the per-sample outputs of a solved trajectory, with margins re-evaluated from it.
#[allow(clippy::too_many_arguments)]
pub(crate) fn samples_of(
    sol: &Solution,
    schedule: &Schedule,
    scenario: &Scenario,
    cache: &ConeCache,
    cone_idx: &[usize],
    com: &[ComVars],
    k_o: Option<MomentumVars>,
    bound: Option<&[Var]>,
) -> Result<Vec<MotionSample>, PlannerError> {
    let mass = scenario.robot().mass;
    let g0 = scenario.motion().gravity;
    let v3 = |v: &[Var; 3]| [sol.value(v[0]), sol.value(v[1]), sol.value(v[2])];
    let mut out = Vec::with_capacity(schedule.samples.len());
    for (k, s) in schedule.samples.iter().enumerate() {
        let (r, rd, rdd) = (v3(&com[k].r), v3(&com[k].rd), v3(&com[k].rdd));
        let rv = Vector3::from(r);
        let (ko, kdo, w) = match k_o {
            Some((ko, kdo)) => {
                let (a, b) = (v3(&ko[k]), v3(&kdo[k]));
                (
                    a,
                    b,
                    required_wrench_with_gravity(
                        &rv,
                        &Vector3::from(rdd),
                        &Vector3::from(b),
                        mass,
                        g0,
                    ),
                )
            }
            None => {
                // Zero centroidal angular momentum (§4.5): k_O = m r × ṙ, k̇_O = m r × r̈.
                let ko = mass * rv.cross(&Vector3::from(rd));
                let kdo = mass * rv.cross(&Vector3::from(rdd));
                (
                    [ko.x, ko.y, ko.z],
                    [kdo.x, kdo.y, kdo.z],
                    required_wrench_zero_cam_with_gravity(&rv, &Vector3::from(rdd), mass, g0),
                )
            }
        };
        let kg = Vector3::from(ko) - mass * rv.cross(&Vector3::from(rd));
        let cone = cone_at(cache, cone_idx[k])?;
        let mg = cone.margin(&Vector6::from(w), &params(scenario, s.p_d))?;
        out.push(MotionSample {
            t: s.t,
            com: r,
            com_velocity: rd,
            com_acceleration: rdd,
            angular_momentum: ko,
            angular_momentum_rate: kdo,
            centroidal_momentum: [kg.x, kg.y, kg.z],
            momentum_bound: bound.map(|b| sol.value(b[k])),
            contacts: contact_points(schedule, scenario, k),
            cwc_margin: mg.signed,
            eps_in: mg.eps_in,
            r_eq: mg.r_eq,
        });
    }
    Ok(out)
}

pub(crate) fn check_solution(
    model: &Model,
    sol: &Solution,
    stage: &'static str,
) -> Result<(), PlannerError> {
    if !matches!(sol.status, Status::Optimal | Status::AlmostOptimal) || !sol.has_point() {
        let hint = match sol.status {
            Status::Infeasible => "the CoM cannot keep a non-negative margin inside its ellipsoid: widen `motion.com_ellipsoid` or check the footholds".to_string(),
            _ => format!("the {} backend stopped with {}", sol.backend, sol.status),
        };
        return Err(PlannerError::NoPlan {
            stage,
            plan: 0,
            status: sol.status.to_string(),
            hint,
        });
    }
    let v = model.check(sol, MOTION_CHECK_TOLERANCE);
    if !v.is_empty() {
        let text: Vec<String> = v.iter().take(5).map(ToString::to_string).collect();
        return Err(PlannerError::Unverified {
            stage,
            plan: 0,
            violations: text.join("; "),
        });
    }
    Ok(())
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

/// The 8 sign vectors in the code's order (§4.3).
pub(crate) const SIGNS: [[f64; 3]; 8] = [
    [1.0, 1.0, 1.0],
    [1.0, 1.0, -1.0],
    [1.0, -1.0, 1.0],
    [1.0, -1.0, -1.0],
    [-1.0, 1.0, 1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [-1.0, -1.0, -1.0],
];

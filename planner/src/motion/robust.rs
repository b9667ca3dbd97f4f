//! The robust SOCP of FORMULATION.md §4.4, declared in the DSL.
//!
//! Per sample `k`: `r, ṙ, r̈, k_O, k̇_O ∈ ℝ³`, margin `ε_k ≥ 0`, momentum bound `s_k ≥ 0`; one global
//! `a ≥ 0`. Constraints: the integration of [`dynamics`](super::dynamics) plus
//! `k_{O,k+1} = k_{O,k} + Δt k̇_{O,k+1}`; the CWC rows `a_i·w_k + ν_i ε_k ≤ 0` over the inequality
//! facets and `A_eq w_k = 0` (Decision 4), with `w_k = (m r̈ − m g; k̇_O − r × m g)` (§4.2);
//! the momentum bound of §4.3 for the 8 sign vectors σ,
//! `ω_σ·(k_O − m r̄ × ṙ) + m‖A_cᵀ(ω_σ × ṙ)‖ ≤ s_k`; and `‖(r̈_1, …, r̈_n)‖ ≤ a`.
//! Objective: `min Σ s_k − w_ε Σ_{k≥2} ε_k + w_a a` (weights 1, 0.01, 1e-4 by default).

use super::dynamics::{declare_com, vec3, ComVars};
use super::trajectory::{ContactPoint, MotionPlan, MotionSample};
use crate::cwc::{
    required_wrench_with_gravity, required_wrench_zero_cam_with_gravity, ConeCache, MarginParams,
    WrenchCone, DEFAULT_EQ_TOL,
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
}

/// The declared robust model and its handles.
pub(crate) struct RobustModel {
    pub model: Model,
    pub com: Vec<ComVars>,
    pub k_o: Vec<[Var; 3]>,
    pub kd_o: Vec<[Var; 3]>,
    pub s: Vec<Var>,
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
        let key = crate::cwc::StanceKey::new(&s.contacts, scenario.friction_edges());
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
fn feet_of(scenario: &Scenario, stance: &[usize], contacts: &[crate::cwc::Contact]) -> String {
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

fn cone_at(cache: &ConeCache, i: usize) -> Result<&WrenchCone, PlannerError> {
    cache
        .get_index(i)
        .map(|(_, c)| c)
        .ok_or_else(|| PlannerError::CwcNumerical {
            message: "cone cache index".into(),
        })
}

/// `w = (m r̈ − m g; k̇_O − r × m g)` as six affine expressions, `g = (0, 0, −g₀)`.
fn wrench_exprs(m_: f64, g0: f64, r: &[Var; 3], rdd: &[Var; 3], kd: &[Var; 3]) -> [LinExpr; 6] {
    [
        m_ * rdd[0],
        m_ * rdd[1],
        m_ * rdd[2] + m_ * g0,
        kd[0] + (m_ * g0) * r[1],
        kd[1] - (m_ * g0) * r[0],
        LinExpr::from(kd[2]),
    ]
}

fn dot6(a: &[f64], w: &[LinExpr; 6]) -> LinExpr {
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
        }
    }
    /// Uses these solver options.
    pub fn with_options(mut self, options: Options) -> Self {
        self.options = options;
        self
    }

    /// Declares the robust SOCP for `schedule` (exposed for export and benchmarks).
    pub fn model(&self, schedule: &Schedule, scenario: &Scenario) -> Result<Model, PlannerError> {
        let (cache, idx) = cones_of(schedule, scenario)?;
        Ok(build(schedule, scenario, &cache, &idx)?.model)
    }

    /// Plans the robust motion.
    pub fn plan(
        &self,
        schedule: &Schedule,
        scenario: &Scenario,
    ) -> Result<MotionPlan, PlannerError> {
        let t0 = Instant::now();
        let (cache, idx) = cones_of(schedule, scenario)?;
        let rm = build(schedule, scenario, &cache, &idx)?;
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
            Some((&rm.k_o, &rm.kd_o)),
            Some(&rm.s),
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

fn build(
    schedule: &Schedule,
    scenario: &Scenario,
    cache: &ConeCache,
    idx: &[usize],
) -> Result<RobustModel, PlannerError> {
    let ms = scenario.motion();
    let mass = scenario.robot().mass;
    let g0 = ms.gravity;
    let ac = ms.com_ellipsoid;
    let omega_w = ms.momentum_norm_weights;
    let n = schedule.samples.len();
    let mut m = Model::new(format!("motion_{}", scenario.name()));
    let com = declare_com(&mut m, schedule, ac)?;
    let mut k_o = Vec::with_capacity(n);
    let mut kd_o = Vec::with_capacity(n);
    let mut eps = Vec::with_capacity(n);
    let mut s_b = Vec::with_capacity(n);
    for k in 0..n {
        k_o.push(vec3(&mut m, "kO", k)?);
        kd_o.push(vec3(&mut m, "kdO", k)?);
        eps.push(m.continuous(format!("eps[{k}]"), 0.0, f64::INFINITY)?);
        s_b.push(m.continuous(format!("s[{k}]"), 0.0, f64::INFINITY)?);
    }
    for k in 0..n.saturating_sub(1) {
        let dt = schedule.samples[k + 1].t - schedule.samples[k].t;
        for ax in 0..3 {
            m.add_constraint(
                format!("momentum[{k}].{}", ["x", "y", "z"][ax]),
                (k_o[k + 1][ax] - k_o[k][ax] - dt * kd_o[k + 1][ax]).equals(0.0),
            )?;
        }
    }
    for (k, s) in schedule.samples.iter().enumerate() {
        let cone = cone_at(cache, idx[k])?;
        let w = wrench_exprs(mass, g0, &com[k].r, &com[k].rdd, &kd_o[k]);
        let nu = cone.scalings(&params(scenario, s.p_d))?;
        for (i, row) in cone.inequalities().row_iter().enumerate() {
            let a: Vec<f64> = row.iter().copied().collect();
            m.add_constraint(
                format!("cwc[{k},{i}]"),
                (dot6(&a, &w) + nu[i] * eps[k]).leq(0.0),
            )?;
        }
        for (i, row) in cone.equalities().row_iter().enumerate() {
            let a: Vec<f64> = row.iter().copied().collect();
            m.add_constraint(format!("cwc_eq[{k},{i}]"), dot6(&a, &w).equals(0.0))?;
        }
        // §4.3: the k_G bound for the 8 sign vectors.
        let rb = s.r_bar;
        for (q, sigma) in SIGNS.iter().enumerate() {
            let om = Vector3::new(
                omega_w[0] * sigma[0],
                omega_w[1] * sigma[1],
                omega_w[2] * sigma[2],
            );
            // ω·(m r̄ × ṙ) = m ṙ·(ω × r̄)
            let c = om.cross(&rb);
            let lin = s_b[k] - sum((0..3).map(|a| om[a] * k_o[k][a]))
                + mass * sum((0..3).map(|a| c[a] * com[k].rd[a]));
            // m A_cᵀ (ω × ṙ): rows of the skew matrix of ω, scaled by A_c (diagonal).
            let rd = &com[k].rd;
            let cross = [
                om[1] * rd[2] - om[2] * rd[1],
                om[2] * rd[0] - om[0] * rd[2],
                om[0] * rd[1] - om[1] * rd[0],
            ];
            let entries: Vec<LinExpr> = cross
                .into_iter()
                .enumerate()
                .map(|(a, e)| (mass * ac[a]) * e)
                .collect();
            m.add_soc(format!("kG[{k},{q}]"), lin, entries)?;
        }
    }
    let a = m.continuous("a", 0.0, f64::INFINITY)?;
    let acc: Vec<LinExpr> = com
        .iter()
        .flat_map(|c| c.rdd.iter().map(|&v| LinExpr::from(v)))
        .collect();
    m.add_soc("acceleration", a, acc)?;
    let obj = ms.momentum_weight * sum(s_b.iter().copied())
        - ms.margin_weight * sum(eps.iter().skip(1).copied())
        + ms.acceleration_weight * a;
    m.minimize(obj)?;
    Ok(RobustModel {
        model: m,
        com,
        k_o,
        kd_o,
        s: s_b,
    })
}

/// The 8 sign vectors in the code's order (§4.3).
const SIGNS: [[f64; 3]; 8] = [
    [1.0, 1.0, 1.0],
    [1.0, 1.0, -1.0],
    [1.0, -1.0, 1.0],
    [1.0, -1.0, -1.0],
    [-1.0, 1.0, 1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [-1.0, -1.0, -1.0],
];

//! The contact wrench cones along a schedule and the wrench they bound, as expressions of the
//! stage-2 variables (FORMULATION.md §3, §4.3): the cones of every sample (shared through the
//! cone cache), `w = (m r̈ − m g; k̇_O − r × m g)`, the margin parameters and the 8 sign vectors.

use crate::cwc::cache::ConeCache;
use crate::cwc::cone::WrenchCone;
use crate::cwc::margin::{MarginParams, DEFAULT_EQ_TOL};
use crate::error::PlannerError;
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use modeling::{sum, LinExpr, Var};
use nalgebra::Vector3;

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

/// `k_O` and `k̇_O` variables per sample.
pub(crate) type MomentumVars<'a> = (&'a [[Var; 3]], &'a [[Var; 3]]);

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

//! Reading a solved stage-2 model back: the independent check of the solution, the per-sample
//! outputs (CoM, momentum, contact points) with the margins re-evaluated from the trajectory.

use super::dynamics::ComVars;
use super::trajectory::{ContactPoint, MotionSample};
use super::wrench::{cone_at, params, MomentumVars};
use crate::cwc::cache::ConeCache;
use crate::cwc::margin::{required_wrench_with_gravity, required_wrench_zero_cam_with_gravity};
use crate::error::PlannerError;
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use modeling::{Model, Solution, Status, Var};
use nalgebra::{Vector3, Vector6};

/// Independent-check tolerance of a stage-2 solution (interior-point accuracy).
pub const MOTION_CHECK_TOLERANCE: f64 = 1e-5;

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

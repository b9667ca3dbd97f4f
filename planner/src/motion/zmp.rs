//! The ZMP baseline (FORMULATION.md §5, "Recommended" QP, Decision 5): the same CoM integration,
//! boundary conditions and ellipsoids as the robust planner, and
//!
//! ```text
//! min Σ_k ‖z_k − p_{d,xy}(t_k)‖² + w_a Σ_k ‖r̈_k‖²,   z_k = r_{k,xy} − (h_c / g₀) r̈_{k,xy}
//! ```
//!
//! with `h_c` the height of `r̄` above the mean stance height at the sample. Its trajectory is
//! scored with zero centroidal angular momentum (§4.5), so both plans get a margin per sample.

use super::dynamics::declare_com;
use super::robust::{check_solution, cones_of, samples_of};
use super::trajectory::MotionPlan;
use crate::error::PlannerError;
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use modeling::{square, Model, Options, QuadExpr, Solver};
use std::time::Instant;

/// The ZMP baseline planner.
pub struct ZmpPlanner<'s> {
    solver: &'s dyn Solver,
    options: Options,
}

impl<'s> ZmpPlanner<'s> {
    /// A planner solving through `solver` (Clarabel: the ellipsoids are cones).
    pub fn new(solver: &'s dyn Solver) -> Self {
        ZmpPlanner {
            solver,
            options: Options::default(),
        }
    }
    /// Uses these solver options.
    pub fn with_options(mut self, options: Options) -> Self {
        self.options = options;
        self
    }

    /// Declares the model (exposed for export and tests).
    pub fn model(&self, schedule: &Schedule, scenario: &Scenario) -> Result<Model, PlannerError> {
        Ok(build(schedule, scenario)?.0)
    }

    /// Plans the ZMP trajectory and scores it.
    pub fn plan(
        &self,
        schedule: &Schedule,
        scenario: &Scenario,
    ) -> Result<MotionPlan, PlannerError> {
        let t0 = Instant::now();
        let (m, com) = build(schedule, scenario)?;
        let build_seconds = t0.elapsed().as_secs_f64();
        let sol = self.solver.solve(&m, &self.options)?;
        check_solution(&m, &sol, "zmp")?;
        let (cache, idx) = cones_of(schedule, scenario)?;
        let samples = samples_of(&sol, schedule, scenario, &cache, &idx, &com, None, None)?;
        Ok(MotionPlan {
            seconds: sol.stats.seconds,
            build_seconds,
            status: sol.status.to_string(),
            objective: sol.objective,
            variables: m.num_vars(),
            constraints: m.num_constraints(),
            momentum_norm_weights: scenario.motion().momentum_norm_weights,
            samples,
        })
    }
}

fn build(
    schedule: &Schedule,
    scenario: &Scenario,
) -> Result<(Model, Vec<super::dynamics::ComVars>), PlannerError> {
    let ms = scenario.motion();
    let g0 = ms.gravity;
    let mut m = Model::new(format!("zmp_{}", scenario.name()));
    let com = declare_com(&mut m, schedule, ms.com_ellipsoid)?;
    let mut obj = QuadExpr::new();
    for (k, s) in schedule.samples.iter().enumerate() {
        let stance_z =
            s.contacts.iter().map(|c| c.position.z).sum::<f64>() / s.contacts.len().max(1) as f64;
        let hc = s.r_bar.z - stance_z;
        for ax in 0..2 {
            let z = com[k].r[ax] - (hc / g0) * com[k].rdd[ax];
            obj += ms.zmp_weight * square(z - s.p_d[ax]);
        }
        for ax in 0..3 {
            obj += ms.zmp_acceleration_weight * square(com[k].rdd[ax]);
        }
    }
    m.minimize(obj)?;
    Ok((m, com))
}

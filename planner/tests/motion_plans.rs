//! Stage 2 on solved contact plans: the robust SOCP and the ZMP baseline (FORMULATION.md §10).

use modeling::Solver;
use nalgebra::Vector3;
use planner::contact::{ContactPlan, ContactPlanner};
use planner::motion::{MotionPlan, MotionPlanner, ZmpPlanner};
use planner::scenario::{Horizon, Scenario};
use planner::schedule::Schedule;

fn scenario(name: &str, steps: usize, plans: usize) -> Scenario {
    let path = format!("{}/../scenarios/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let mut s = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    s.set_horizon(Horizon { steps, plans }).expect("valid horizon");
    s
}

fn contact_plan(s: &Scenario) -> ContactPlan {
    let bnb = solvers::BranchAndBound::new();
    ContactPlanner::new(&bnb).plan(s).unwrap_or_else(|e| panic!("{}: {e}", s.name()))
}

/// (a) of §10 stage 2: margins non-negative, CoM inside its ellipsoid, the k_G bound holds, and an
/// LP finds non-negative contact forces producing the planned wrench at every sample.
fn assert_robust_plan_valid(s: &Scenario, schedule: &Schedule, plan: &MotionPlan, lp: &dyn Solver) {
    assert_eq!(plan.samples.len(), schedule.samples.len());
    let ac = s.motion().com_ellipsoid;
    let w = s.motion().momentum_norm_weights;
    for (k, (ms, ss)) in plan.samples.iter().zip(&schedule.samples).enumerate() {
        assert!(ms.cwc_margin >= -1e-6, "sample {k} (t = {}): margin {}", ms.t, ms.cwc_margin);
        let u: f64 = (0..3).map(|a| ((ms.com[a] - ss.r_bar[a]) / ac[a]).powi(2)).sum::<f64>().sqrt();
        assert!(u <= 1.0 + 1e-6, "sample {k}: CoM outside its ellipsoid ({u})");
        let kg_norm: f64 = (0..3).map(|a| w[a] * ms.centroidal_momentum[a].abs()).sum();
        let bound = ms.momentum_bound.expect("robust plan has a bound");
        assert!(kg_norm <= bound + 1e-5, "sample {k}: |k_G| {kg_norm} > bound {bound}");
        assert!(forces_exist(s, ss, ms, lp), "sample {k}: no contact forces produce the wrench");
    }
}

/// Dynamic feasibility oracle (§4.4): λ ≥ 0 on the friction-cone edges with Σλe = m(r̈ − g) and
/// Σ p × λe = k̇_O − r × m g, solved as an LP by a backend.
fn forces_exist(s: &Scenario, ss: &planner::schedule::Sample, ms: &planner::motion::MotionSample, lp: &dyn Solver) -> bool {
    let mass = s.robot().mass;
    let r = Vector3::from(ms.com);
    let w = planner::cwc::required_wrench(&r, &Vector3::from(ms.com_acceleration), &Vector3::from(ms.angular_momentum_rate), mass);
    let rays = planner::cwc::contact_wrench_rays(&ss.contacts, s.friction_edges()).expect("rays");
    let mut m = modeling::Model::new("forces");
    let lam: Vec<modeling::Var> = (0..rays.len()).map(|i| m.continuous(format!("l[{i}]"), 0.0, f64::INFINITY).expect("var")).collect();
    for row in 0..6 {
        let e = modeling::sum(rays.iter().zip(&lam).map(|(ray, &l)| ray[row] * l));
        let tol = 1e-6 * (1.0 + w[row].abs());
        m.add_constraint(format!("w[{row}]"), e.in_range(w[row] - tol, w[row] + tol)).expect("row");
    }
    m.minimize(modeling::sum(lam.iter().copied())).expect("objective");
    match lp.solve(&m, &modeling::Options::default()) {
        Ok(sol) => sol.status == modeling::Status::Optimal,
        Err(e) => panic!("force LP: {e}"),
    }
}

#[test]
fn flat_robust_and_zmp_paths_are_close() {
    let s = scenario("flat", 8, 1);
    let cp = contact_plan(&s);
    let schedule = Schedule::new(&cp, &s).expect("schedule");
    assert_eq!(schedule.samples.len(), 31 + 18 * cp.phases.len());
    let clarabel = solvers::Clarabel::new();
    let robust = MotionPlanner::new(&clarabel).plan(&schedule, &s).expect("robust plan");
    let zmp = ZmpPlanner::new(&clarabel).plan(&schedule, &s).expect("zmp plan");
    let highs = solvers::Highs::new();
    assert_robust_plan_valid(&s, &schedule, &robust, &highs);
    let rms = (robust
        .samples
        .iter()
        .zip(&zmp.samples)
        .map(|(a, b)| (a.com[0] - b.com[0]).powi(2) + (a.com[1] - b.com[1]).powi(2))
        .sum::<f64>()
        / robust.samples.len() as f64)
        .sqrt();
    assert!(rms < 0.02, "RMS xy difference {rms}");
}

//! Stage 2 on solved contact plans: the robust SOCP and the ZMP baseline (FORMULATION.md §10).

use modeling::Solver;
use nalgebra::Vector3;
use planner::contact::{ContactPlan, ContactPlanner};
use planner::motion::{MotionPlan, MotionPlanner, SupportPolygonZmpPlanner, ZmpPlanner};
use planner::scenario::{Horizon, Scenario};
use planner::schedule::Schedule;
use planner::Plan;
use std::sync::OnceLock;
use std::time::Instant;

fn scenario(name: &str, steps: usize, plans: usize) -> Scenario {
    let path = format!("{}/../scenarios/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let mut s = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    s.set_horizon(Horizon { steps, plans })
        .expect("valid horizon");
    s
}

fn contact_plan(s: &Scenario) -> ContactPlan {
    let bnb = solvers::BranchAndBound::new();
    ContactPlanner::new(&bnb)
        .plan(s)
        .unwrap_or_else(|e| panic!("{}: {e}", s.name()))
}

/// (a) of §10 stage 2: margins non-negative, CoM inside its ellipsoid, the k_G bound holds, and an
/// LP finds non-negative contact forces producing the planned wrench at every sample.
fn assert_robust_plan_valid(s: &Scenario, schedule: &Schedule, plan: &MotionPlan, lp: &dyn Solver) {
    assert_eq!(plan.samples.len(), schedule.samples.len());
    let ac = s.motion().com_ellipsoid;
    assert_eq!(plan.momentum_norm_weights, s.motion().momentum_norm_weights);
    for (k, (ms, ss)) in plan.samples.iter().zip(&schedule.samples).enumerate() {
        assert!(
            ms.cwc_margin >= -1e-6,
            "sample {k} (t = {}): margin {}",
            ms.t,
            ms.cwc_margin
        );
        let u: f64 = (0..3)
            .map(|a| ((ms.com[a] - ss.r_bar[a]) / ac[a]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            u <= 1.0 + 1e-6,
            "sample {k}: CoM outside its ellipsoid ({u})"
        );
        let kg_norm = plan.momentum_norm(ms);
        let bound = ms.momentum_bound.expect("robust plan has a bound");
        assert!(
            kg_norm <= bound + 1e-5,
            "sample {k}: |k_G| {kg_norm} > bound {bound}"
        );
        assert!(
            forces_exist(s, ss, ms, lp),
            "sample {k}: no contact forces produce the wrench"
        );
    }
}

/// Dynamic feasibility oracle (§4.4): λ ≥ 0 on the friction-cone edges with Σλe = m(r̈ − g) and
/// Σ p × λe = k̇_O − r × m g, solved as an LP by a backend.
fn forces_exist(
    s: &Scenario,
    ss: &planner::schedule::Sample,
    ms: &planner::motion::MotionSample,
    lp: &dyn Solver,
) -> bool {
    let mass = s.robot().mass;
    let r = Vector3::from(ms.com);
    let w = planner::cwc::required_wrench(
        &r,
        &Vector3::from(ms.com_acceleration),
        &Vector3::from(ms.angular_momentum_rate),
        mass,
    );
    let rays = planner::cwc::contact_wrench_rays(&ss.contacts, s.friction_edges()).expect("rays");
    let mut m = modeling::Model::new("forces");
    let lam: Vec<modeling::Var> = (0..rays.len())
        .map(|i| {
            m.continuous(format!("l[{i}]"), 0.0, f64::INFINITY)
                .expect("var")
        })
        .collect();
    for row in 0..6 {
        let e = modeling::sum(rays.iter().zip(&lam).map(|(ray, &l)| ray[row] * l));
        let tol = 1e-6 * (1.0 + w[row].abs());
        m.add_constraint(format!("w[{row}]"), e.in_range(w[row] - tol, w[row] + tol))
            .expect("row");
    }
    m.minimize(modeling::sum(lam.iter().copied()))
        .expect("objective");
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
    let robust = MotionPlanner::new(&clarabel)
        .plan(&schedule, &s)
        .expect("robust plan");
    let zmp = ZmpPlanner::new(&clarabel)
        .plan(&schedule, &s)
        .expect("zmp plan");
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

/// The plans record the scenario's `momentum_norm_weights`, and the robust plan's bound s holds
/// for the norm with those weights.
#[test]
fn motion_plans_carry_the_scenario_momentum_norm_weights() {
    let mut s = scenario("flat", 8, 1);
    let mut ms = s.motion().clone();
    ms.momentum_norm_weights = [1.0, 2.0, 3.0];
    s.set_motion(ms).expect("valid motion settings");
    let cp = contact_plan(&s);
    let schedule = Schedule::new(&cp, &s).expect("schedule");
    let clarabel = solvers::Clarabel::new();
    let robust = MotionPlanner::new(&clarabel)
        .plan(&schedule, &s)
        .expect("robust plan");
    let zmp = ZmpPlanner::new(&clarabel)
        .plan(&schedule, &s)
        .expect("zmp plan");
    let support = SupportPolygonZmpPlanner::new(&clarabel)
        .plan(&schedule, &s)
        .expect("support-polygon zmp plan");
    for plan in [&robust, &zmp, &support] {
        assert_eq!(plan.momentum_norm_weights, [1.0, 2.0, 3.0]);
    }
    for (k, ms) in robust.samples.iter().enumerate() {
        let k_g = ms.centroidal_momentum;
        let norm = k_g[0].abs() + 2.0 * k_g[1].abs() + 3.0 * k_g[2].abs();
        assert!((robust.momentum_norm(ms) - norm).abs() <= 1e-12 * (1.0 + norm));
        let bound = ms.momentum_bound.expect("robust plan has a bound");
        assert!(
            norm <= bound + 1e-5,
            "sample {k}: |k_G| {norm} > bound {bound}"
        );
    }
}

/// A full scenario through every stage: stage 1 by outer approximation, stage 2 and the ZMP
/// baseline by Clarabel.
struct Run {
    scenario: Scenario,
    contact: ContactPlan,
    schedule: Schedule,
    robust: MotionPlan,
    zmp: MotionPlan,
}

fn full_run(name: &str) -> Run {
    let path = format!("{}/../scenarios/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let scenario = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let oa = solvers::OuterApproximation::new();
    let t0 = Instant::now();
    let contact = ContactPlanner::new(&oa)
        .plan(&scenario)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    let t1 = t0.elapsed().as_secs_f64();
    let schedule = Schedule::new(&contact, &scenario).expect("schedule");
    let clarabel = solvers::Clarabel::new();
    let robust = MotionPlanner::new(&clarabel)
        .plan(&schedule, &scenario)
        .unwrap_or_else(|e| panic!("{name} robust: {e}"));
    let zmp = ZmpPlanner::new(&clarabel)
        .plan(&schedule, &scenario)
        .unwrap_or_else(|e| panic!("{name} zmp: {e}"));
    eprintln!(
        "{name}: stage 1 {t1:.2} s ({} phases, gait {}); {} samples; robust {} objective {:.4}, solve {:.3} s + build {:.3} s, {} variables, {} constraints, min margin {:.3e}; ZMP solve {:.3} s, min margin {:.4}",
        contact.phases.len(),
        contact.gait_string(),
        schedule.samples.len(),
        robust.status,
        robust.objective,
        robust.seconds,
        robust.build_seconds,
        robust.variables,
        robust.constraints,
        robust.min_margin(),
        zmp.seconds,
        zmp.min_margin()
    );
    Run {
        scenario,
        contact,
        schedule,
        robust,
        zmp,
    }
}

fn flat_run() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| full_run("flat"))
}

fn steps_run() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| full_run("steps"))
}

fn assembled(run: &Run) -> Plan {
    Plan::new(
        &run.scenario,
        run.contact.clone(),
        run.robust.clone(),
        run.zmp.clone(),
    )
}

#[test]
fn steps_robust_plan_is_optimal_and_dynamically_feasible() {
    let run = steps_run();
    assert_eq!(run.scenario.friction(), 0.5);
    assert_eq!(
        run.scenario.horizon(),
        Horizon {
            steps: 12,
            plans: 4
        }
    );
    assert_eq!(run.robust.status, "optimal");
    let highs = solvers::Highs::new();
    let t = Instant::now();
    assert_robust_plan_valid(&run.scenario, &run.schedule, &run.robust, &highs);
    eprintln!(
        "steps: {} samples checked (margin, ellipsoid, k_G bound, force LP) in {:.2} s",
        run.schedule.samples.len(),
        t.elapsed().as_secs_f64()
    );
}

#[test]
fn steps_zmp_margin_goes_negative_where_the_robust_one_does_not() {
    let run = steps_run();
    let robust = run.robust.min_margin();
    let zmp = run.zmp.min_margin();
    let negative: Vec<f64> = run
        .zmp
        .samples
        .iter()
        .filter(|s| s.cwc_margin < 0.0)
        .map(|s| s.t)
        .collect();
    eprintln!(
        "steps: min robust margin {robust:.3e}, min ZMP margin {zmp:.4}; ZMP negative at {} of {} samples",
        negative.len(),
        run.zmp.samples.len()
    );
    assert!(robust >= -1e-6, "min robust margin {robust}");
    assert!(zmp < 0.0, "min ZMP margin {zmp}");
    assert!(zmp < robust, "ZMP {zmp} vs robust {robust}");
}

#[test]
fn flat_nf16_robust_plan_is_dynamically_feasible() {
    let run = flat_run();
    assert_eq!(run.robust.status, "optimal");
    let highs = solvers::Highs::new();
    assert_robust_plan_valid(&run.scenario, &run.schedule, &run.robust, &highs);
}

#[test]
fn flat_plan_passes_validation() {
    let run = flat_run();
    let v = assembled(run).validate(&run.scenario);
    assert!(v.is_empty(), "{} violations: {v:#?}", v.len());
}

/// The violations of the steps plan other than the receding-horizon boundary one (see below).
fn steps_violations() -> (Vec<String>, Vec<String>) {
    let run = steps_run();
    let v = assembled(run).validate(&run.scenario);
    eprintln!("steps: Plan::validate: {v:?}");
    v.into_iter()
        .partition(|m| m.contains("swings in two consecutive phases"))
}

/// Everything but the gait rule across receding plans holds (footholds, reach, step height,
/// swing groups, integration, the recomputed margins).
#[test]
fn steps_plan_passes_validation() {
    let (consecutive, other) = steps_violations();
    assert!(
        consecutive.is_empty() && other.is_empty(),
        "{consecutive:#?} {other:#?}"
    );
}

/// The check recomputes the angular momentum of the robust motion (§4.3–§4.4): a `k_O` that does
/// not integrate `k̇_O`, a `k_G` that is not `k_O − m r × ṙ`, and a momentum bound below
/// `‖k_G‖_{w,1}` are each reported with the sample.
#[test]
fn the_check_recomputes_the_angular_momentum() {
    let run = flat_run();
    let plan = assembled(run);
    assert!(plan.validate(&run.scenario).is_empty());
    let k = plan.motion.samples.len() / 2;

    let mut jump = plan.clone();
    jump.motion.samples[k].angular_momentum[0] += 1e-3;
    let v = jump.validate(&run.scenario);
    assert!(
        v.iter()
            .any(|m| m.contains("angular momentum integration residual")),
        "{v:#?}"
    );

    let mut kg = plan.clone();
    kg.motion.samples[k].centroidal_momentum[1] += 1e-3;
    let v = kg.validate(&run.scenario);
    assert!(
        v.iter().any(|m| m
            == &format!(
                "motion.samples[{k}]: centroidal_momentum is not k_O − m r × ṙ (off by 1.00e-3)"
            )),
        "{v:#?}"
    );

    // Lower the bound of the sample with the largest weighted norm below that norm.
    let w = run.scenario.motion().momentum_norm_weights;
    let norm = |s: &planner::motion::MotionSample| -> f64 {
        (0..3).map(|a| w[a] * s.centroidal_momentum[a].abs()).sum()
    };
    let (j, top) = plan
        .motion
        .samples
        .iter()
        .enumerate()
        .map(|(j, s)| (j, norm(s)))
        .fold((0, f64::MIN), |a, b| if b.1 > a.1 { b } else { a });
    assert!(
        top > 1e-4,
        "the flat plan has no angular momentum to bound ({top})"
    );
    let mut low = plan.clone();
    low.motion.samples[j].momentum_bound = Some(top * 0.5);
    let v = low.validate(&run.scenario);
    assert!(
        v.iter().any(
            |m| m.starts_with(&format!("motion.samples[{j}]: ‖k_G‖_w,1"))
                && m.contains("exceeds the momentum bound")
        ),
        "{v:#?}"
    );
}

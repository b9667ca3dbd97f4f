//! The first-phase rule (issue 9, part 5; `planner::contact::FirstSwing`): the paper's `T₁₁ = 1`
//! (leg 0 swings first) is a choice that can cut off the optimum; the default adds a row only
//! when the plan is mirror-symmetric, where it is valid.
//!
//! - On an asymmetric generated terrain, the default's optimum is lower than the one with
//!   `T₁₁ = 1`, and branch-and-bound and outer approximation agree on it.
//! - On mirror-symmetric plans (flat ground, and generated symmetric stones), the default's row
//!   is added and its optimum equals the one with no rule at all.

use modeling::{Options, Solver};
use planner::contact::{
    mirror_symmetry, ContactFormulation, ContactModel, ContactPlanner, FirstSwing, GaitEncoding,
    PlanInput,
};
use planner::generate::{generate, Params};
use planner::robot::Robot;
use planner::scenario::{Horizon, Scenario};

fn tight() -> Options {
    Options {
        rel_gap: 1e-7,
        abs_gap: 1e-7,
        ..Options::default()
    }
}

fn first_plan(s: &Scenario, solver: &dyn Solver, first_swing: FirstSwing) -> (f64, String) {
    let f = ContactFormulation {
        first_swing,
        ..ContactFormulation::default()
    };
    let p = ContactPlanner::new(solver)
        .with_options(tight())
        .with_formulation(f)
        .plan(s)
        .unwrap_or_else(|e| panic!("{} ({first_swing:?}): {e}", s.name()));
    assert_eq!(p.solves[0].status, "optimal", "{first_swing:?}");
    (p.solves[0].objective, p.gait_string())
}

fn one_plan(mut s: Scenario, steps: usize) -> Scenario {
    s.set_horizon(Horizon { steps, plans: 1 })
        .expect("valid horizon");
    s
}

fn input(s: &Scenario) -> PlanInput<'_> {
    PlanInput {
        robot: s.robot(),
        regions: s.regions(),
        start: s.start_stance(),
        start_yaw: s.start().pose.yaw,
        goal: s.goal_stance(),
        goal_yaw: s.goal().yaw,
        steps: s.horizon().steps,
        settings: s.contact(),
        formulation: ContactFormulation::default(),
        last_swing: Vec::new(),
    }
}

/// Whether the matrix encoding of the first plan declares the mirror row.
fn has_first_row(s: &Scenario) -> bool {
    let mut i = input(s);
    i.formulation.gait = GaitEncoding::Matrix;
    let m = ContactModel::build(&i).expect("builds");
    m.model.constraint_by_name("first_mirror").is_ok()
}

fn ledges() -> Scenario {
    let path = format!("{}/tests/data/ledges.json", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// `tests/data/ledges.json`: in the first cycle FL steps up a 3 cm ledge and BR steps down into
/// a 3 cm dip while FR and BL stay level, so the diagonal pair {FL, BR} cannot swing together.
/// The optimum leads with {FR, BL}; `T₁₁ = 1` forces FL first and costs one phase index.
#[test]
fn first_leg_rule_cuts_off_the_optimum_on_asymmetric_ledges() {
    let s = ledges();
    assert!(
        mirror_symmetry(&input(&s)).is_none(),
        "the ledges are asymmetric"
    );
    assert!(!has_first_row(&s), "no first-phase row without symmetry");
    let oa = solvers::OuterApproximation::new();
    let bnb = solvers::BranchAndBound::new();
    let (auto, auto_gait) = first_plan(&s, &oa, FirstSwing::Auto);
    let (free, _) = first_plan(&s, &bnb, FirstSwing::Free);
    let (first, first_gait) = first_plan(&s, &oa, FirstSwing::FirstLeg);
    let (first_bnb, _) = first_plan(&s, &bnb, FirstSwing::FirstLeg);
    eprintln!("auto {auto:.4} {auto_gait}; T11 = 1: {first:.4} {first_gait}");
    assert!((auto - free).abs() <= 1e-6 * auto.abs(), "{auto} vs {free}");
    assert!(
        (first - first_bnb).abs() <= 1e-6 * first.abs(),
        "{first} vs {first_bnb}"
    );
    assert!(
        first - auto >= 1.0,
        "T11 = 1 should cost a phase: {first} vs {auto}"
    );
    assert!(first_gait.starts_with("{FL"), "{first_gait}");
    assert!(!auto_gait.starts_with("{FL"), "{auto_gait}");
}

/// Mirror-symmetric plans (flat ground; generated stairs) get the row
/// `T[m(0),1] ≤ T[0,1]`, and it keeps the optimum of the model without any rule.
#[test]
fn mirror_row_keeps_the_optimum_on_symmetric_plans() {
    let oa = solvers::OuterApproximation::new();
    let flat = one_plan(
        Scenario::from_file(format!(
            "{}/../scenarios/flat.json",
            env!("CARGO_MANIFEST_DIR")
        ))
        .expect("flat"),
        8,
    );
    let mut cases = vec![flat];
    for seed in 0..2 {
        let g = generate("stairs", seed, &Params::new(), &Robot::littledog()).expect("stairs");
        let steps = g.scenario.horizon().steps;
        cases.push(one_plan(g.scenario, steps));
    }
    // The hexapod's stairs are symmetric too (its tight solves take minutes: declared only).
    let g = generate("stairs", 0, &Params::new(), &Robot::hexapod()).expect("stairs");
    assert!(mirror_symmetry(&input(&g.scenario)).is_some());
    assert!(has_first_row(&g.scenario));
    for s in &cases {
        assert!(
            mirror_symmetry(&input(s)).is_some(),
            "{} is symmetric",
            s.name()
        );
        assert!(has_first_row(s), "{}: the mirror row is declared", s.name());
        let (auto, g) = first_plan(s, &oa, FirstSwing::Auto);
        let (free, _) = first_plan(s, &oa, FirstSwing::Free);
        eprintln!("{}: auto {auto:.4} ({g}), free {free:.4}", s.name());
        assert!(
            (auto - free).abs() <= 1e-5 * auto.abs().max(1.0),
            "{}: {auto} vs {free}",
            s.name()
        );
    }
    // A shifted region breaks the symmetry: no row.
    let mut v = serde_json::from_str::<serde_json::Value>(
        &std::fs::read_to_string(format!(
            "{}/../scenarios/flat.json",
            env!("CARGO_MANIFEST_DIR")
        ))
        .expect("flat"),
    )
    .expect("json");
    v["regions"][0]["vertices"][0][1] = serde_json::json!(-1.1);
    v["horizon"]["steps"] = serde_json::json!(8);
    let s = Scenario::from_json_value(&v).expect("loads");
    assert!(mirror_symmetry(&input(&s)).is_none());
    assert!(!has_first_row(&s));
}

/// The search behind the hand-made ledges: generated terrains (seven family settings × both robots
/// × 8 seeds) planned with and without `T₁₁ = 1`; prints the cases whose optima differ (none
/// were found when this was written: trot's two diagonal orders cost the same unless a diagonal
/// pair both change height). Slow (≈ 90 s): `cargo test --release -p planner --test integration first_swing:: -- --ignored`.
#[test]
#[ignore]
fn generated_terrains_where_the_first_leg_rule_matters() {
    let oa = solvers::OuterApproximation::new();
    let settings: &[(&str, &[&str])] = &[
        ("beam", &["mode=rails", "planks=8", "height_jitter=0.02"]),
        ("beam", &["mode=rails", "planks=5", "height_jitter=0.02"]),
        ("gap", &["skew=30", "height_jitter=0.04"]),
        ("gap", &["skew=-30", "height_jitter=0.04"]),
        ("stones", &["height_jitter=0.02", "missing=0.5"]),
        ("slope", &["roll=8", "pitch=15"]),
        ("stairs", &["run_jitter=0.05", "rise_jitter=0.01"]),
    ];
    let (mut cases, mut differ) = (0, 0);
    for (fam, params) in settings {
        for robot in [Robot::littledog(), Robot::hexapod()] {
            for seed in 0..8u64 {
                let p = Params::parse_pairs(params).expect("params");
                let Ok(g) = generate(fam, seed, &p, &robot) else {
                    continue;
                };
                let steps = g.scenario.horizon().steps;
                let s = one_plan(g.scenario, steps);
                let sym = mirror_symmetry(&input(&s)).is_some();
                let a = first_plan(&s, &oa, FirstSwing::Auto);
                let b = first_plan(&s, &oa, FirstSwing::FirstLeg);
                assert!(
                    b.0 >= a.0 - 1e-6 * a.0.abs().max(1.0),
                    "T11 = 1 cannot be better"
                );
                cases += 1;
                if (a.0 - b.0).abs() > 1e-6 * a.0.abs().max(1.0) {
                    differ += 1;
                    eprintln!(
                        "{fam} {params:?} {} seed {seed} ({steps} steps, symmetric {sym}): \
                         auto {:.4} {}, T11 = 1 {:.4} {}",
                        robot.name, a.0, a.1, b.0, b.1
                    );
                }
            }
        }
    }
    eprintln!("{differ} of {cases} generated plans have a different optimum under T11 = 1");
}

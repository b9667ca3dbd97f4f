//! Replanning from a given stance (planner::contact::Replanner): a replan from the scenario's own
//! start is the scenario's first plan; a replan from a moved stance equals a fresh plan of a
//! scenario written with that start; a loop with a moving goal keeps planning from the stances
//! it is given; bad stances and goals are errors naming the field, never a panic.

use planner::contact::ContactPlanner;
use planner::scenario::{Horizon, Scenario, Start, TrunkPose};
use planner::PlannerError;

fn flat(steps: usize) -> Scenario {
    let mut s = Scenario::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/flat.json"
    ))
    .unwrap();
    s.set_horizon(Horizon { steps, plans: 1 }).unwrap();
    s
}

fn bnb() -> solvers::BranchAndBound {
    solvers::BranchAndBound::new()
}

#[test]
fn a_replan_from_the_start_is_the_first_plan() {
    let s = flat(8);
    let solver = bnb();
    let fresh = ContactPlanner::new(&solver).plan(&s).unwrap();
    let mut r = ContactPlanner::new(&solver).replanner(&s).unwrap();
    let got = r
        .replan(&s.start_stance(), s.start().pose.yaw, *s.goal())
        .unwrap();
    assert_eq!(got.plan.solves.len(), 1);
    let (a, b) = (fresh.solves[0].objective, got.plan.solves[0].objective);
    assert!((a - b).abs() <= 1e-6 * a.abs().max(1.0), "{a} vs {b}");
    // The start stance comes back as phase 0, then 8 planned footsteps.
    assert_eq!(got.plan.footsteps.len(), 4 + 8);
    for (f, p) in got.plan.footsteps.iter().zip(s.start_stance()) {
        assert_eq!(f.position, p);
        assert_eq!(f.phase, 0);
    }
    assert!(got.seconds >= got.solve_seconds && got.solve_seconds > 0.0);
    assert_eq!(r.replans(), 1);
}

#[test]
fn a_replan_from_a_moved_stance_equals_a_scenario_written_with_it() {
    let s = flat(8);
    let solver = bnb();
    // Feet moved 4 cm ahead, one of them 1 cm sideways; goal 1 m further and turned.
    let stance: Vec<[f64; 3]> = s
        .start_stance()
        .iter()
        .enumerate()
        .map(|(l, p)| [p[0] + 0.04, p[1] + if l == 0 { 0.01 } else { 0.0 }, p[2]])
        .collect();
    let goal = TrunkPose {
        position: [2.0, 0.2],
        yaw: 0.1,
    };
    let mut r = ContactPlanner::new(&solver).replanner(&s).unwrap();
    let got = r.replan(&stance, 0.0, goal).unwrap();
    let start = Start {
        pose: TrunkPose {
            position: planner::pipeline::trunk_of(&stance),
            yaw: 0.0,
        },
        feet: Some(stance.clone()),
    };
    let written = s.retarget(&start, &goal).unwrap();
    assert_eq!(written.start_stance(), stance);
    let fresh = ContactPlanner::new(&solver).plan(&written).unwrap();
    let (a, b) = (fresh.solves[0].objective, got.plan.solves[0].objective);
    assert!((a - b).abs() <= 1e-6 * a.abs().max(1.0), "{a} vs {b}");
    for (f, g) in got.plan.footsteps.iter().zip(&fresh.footsteps) {
        for k in 0..3 {
            assert!((f.position[k] - g.position[k]).abs() < 1e-5);
        }
    }
}

#[test]
fn a_moving_goal_loop_plans_from_the_stances_it_is_given() {
    let s = flat(8);
    let solver = bnb();
    let mut r = ContactPlanner::new(&solver).replanner(&s).unwrap();
    let mut stance = s.start_stance();
    let mut yaw = 0.0;
    let mut x0 = planner::pipeline::trunk_of(&stance)[0];
    for k in 0..6 {
        let goal = TrunkPose {
            position: [x0 + 3.0, 0.02 * k as f64],
            yaw: 0.0,
        };
        let got = r.replan(&stance, yaw, goal).unwrap();
        assert_eq!(got.plan.solves[0].status, "optimal");
        // Every plan starts where it was told to.
        for (f, p) in got.plan.footsteps.iter().zip(&stance) {
            assert_eq!(&f.position, p);
        }
        // Execute the first cycle of the plan.
        for f in &got.plan.footsteps[4..8] {
            stance[f.leg_index] = f.position;
            yaw = f.yaw;
        }
        let x1 = planner::pipeline::trunk_of(&stance)[0];
        assert!(
            x1 > x0,
            "replan {k}: the trunk did not move towards the goal"
        );
        x0 = x1;
    }
    assert_eq!(r.replans(), 6);
}

fn field_of(e: PlannerError) -> String {
    match e {
        PlannerError::InvalidField { field, .. } => field,
        other => panic!("expected an invalid field, got {other}"),
    }
}

#[test]
fn bad_stances_and_goals_are_errors_naming_the_field() {
    let s = flat(8);
    let solver = bnb();
    let mut r = ContactPlanner::new(&solver).replanner(&s).unwrap();
    let good = s.start_stance();
    let goal = *s.goal();
    // Three feet for a four-legged robot.
    let e = r.replan(&good[..3], 0.0, goal).unwrap_err();
    assert_eq!(field_of(e), "start.feet");
    // A NaN coordinate.
    let mut nan = good.clone();
    nan[1][0] = f64::NAN;
    let e = r.replan(&nan, 0.0, goal).unwrap_err();
    assert!(field_of(e).starts_with("start.feet."), "NaN foot");
    // A foot outside every region.
    let mut off = good.clone();
    off[2] = [50.0, 50.0, 0.0];
    let e = r.replan(&off, 0.0, goal).unwrap_err();
    assert!(field_of(e).starts_with("start.feet."));
    // A goal far beyond the coordinate range, and a NaN yaw.
    let far = TrunkPose {
        position: [1e9, 0.0],
        yaw: 0.0,
    };
    assert_eq!(
        field_of(r.replan(&good, 0.0, far).unwrap_err()),
        "goal.position[0]"
    );
    assert_eq!(
        field_of(r.replan(&good, f64::NAN, goal).unwrap_err()),
        "start.yaw"
    );
    assert_eq!(r.replans(), 0);
    // The replanner still works after the errors.
    assert!(r.replan(&good, 0.0, goal).is_ok());
}

#[test]
fn warm_replans_give_the_cold_answers() {
    // Each call starts from the previous answer (default); the answers must be those of a
    // replanner without warm start, for a goal moving 1 cm per call and then a moved stance.
    let s = flat(8);
    let solver = bnb();
    let mut warm = ContactPlanner::new(&solver).replanner(&s).unwrap();
    let mut cold = ContactPlanner::new(&solver)
        .replanner(&s)
        .unwrap()
        .with_warm_start(false);
    for k in 0..5 {
        let stance: Vec<[f64; 3]> = s
            .start_stance()
            .iter()
            .map(|p| [p[0] + if k >= 3 { 0.03 } else { 0.0 }, p[1], p[2]])
            .collect();
        let goal = TrunkPose {
            position: [3.0, 0.01 * k as f64],
            yaw: 0.0,
        };
        let a = warm.replan(&stance, 0.0, goal).unwrap();
        let b = cold.replan(&stance, 0.0, goal).unwrap();
        let (x, y) = (a.plan.solves[0].objective, b.plan.solves[0].objective);
        // Both within the scenario's relative gap (1e-4) of the optimum.
        assert!(
            (x - y).abs() <= 2e-4 * y.abs().max(1.0),
            "call {k}: {x} vs {y}"
        );
        assert_eq!(a.plan.solves[0].status, "optimal", "call {k}");
    }
    assert_eq!(warm.replans(), 5);
}

/// The lowered form of a model (for comparing a kept model with a declared one).
fn lowered(m: &modeling::Model) -> modeling::Lowered {
    modeling::lower(m).unwrap()
}

#[test]
fn a_kept_model_is_the_declared_model_of_the_new_goal() {
    // Same stance, goal moved: the replanner keeps its model and moves the goal term; the
    // result must be the model declared for the new goal (same rows, bounds and cones; the
    // objective's linear part and constant equal to rounding).
    let s = flat(8);
    let solver = bnb();
    let mut r = ContactPlanner::new(&solver).replanner(&s).unwrap();
    let stance = s.start_stance();
    let g0 = TrunkPose {
        position: [2.5, 0.05],
        yaw: 0.0,
    };
    let g1 = TrunkPose {
        position: [2.7, -0.08],
        yaw: 0.2,
    };
    assert!(!r.replan(&stance, 0.0, g0).unwrap().kept_model);
    let got = r.replan(&stance, 0.0, g1).unwrap();
    assert!(got.kept_model);
    let kept = lowered(&r.model().unwrap().model);
    let start = Start {
        pose: TrunkPose {
            position: planner::pipeline::trunk_of(&stance),
            yaw: 0.0,
        },
        feet: Some(stance.clone()),
    };
    let written = r.scenario().retarget(&start, &g1).unwrap();
    let declared = lowered(
        &ContactPlanner::new(&solver)
            .first_model(&written)
            .unwrap()
            .model,
    );
    assert_eq!(kept.columns, declared.columns);
    assert_eq!(kept.rows, declared.rows);
    assert_eq!(kept.cones, declared.cones);
    assert_eq!(kept.objective.q, declared.objective.q);
    let (a, b) = (&kept.objective, &declared.objective);
    for (j, (x, y)) in a.c.iter().zip(&b.c).enumerate() {
        assert!(
            (x - y).abs() <= 1e-9 * y.abs().max(1.0),
            "c[{j}]: {x} vs {y}"
        );
    }
    assert!((a.offset - b.offset).abs() <= 1e-9 * b.offset.abs().max(1.0));
    // And its answer is the fresh plan's.
    let fresh = ContactPlanner::new(&solver).plan(&written).unwrap();
    let (x, y) = (got.plan.solves[0].objective, fresh.solves[0].objective);
    assert!((x - y).abs() <= 2e-4 * y.abs().max(1.0), "{x} vs {y}");
}

#[test]
fn kept_and_declared_models_give_the_same_replans() {
    // A goal moving 1 cm per call, the stance moved at call 3, and at call 5 a goal on the start
    // stance's mirror line, which adds the first-phase symmetry rule (a new model).
    let s = flat(8);
    let solver = bnb();
    let mut kept = ContactPlanner::new(&solver).replanner(&s).unwrap();
    let mut declared = ContactPlanner::new(&solver)
        .replanner(&s)
        .unwrap()
        .with_kept_model(false);
    let mut flags = Vec::new();
    for k in 0..7 {
        let stance: Vec<[f64; 3]> = s
            .start_stance()
            .iter()
            .map(|p| [p[0] + if k >= 3 { 0.03 } else { 0.0 }, p[1], p[2]])
            .collect();
        let mirror_line = planner::pipeline::trunk_of(&stance)[1];
        let y = if k == 5 {
            mirror_line
        } else {
            mirror_line + 0.013 + 0.01 * k as f64
        };
        let goal = TrunkPose {
            position: [3.0, y],
            yaw: 0.0,
        };
        let a = kept.replan(&stance, 0.0, goal).unwrap();
        let b = declared.replan(&stance, 0.0, goal).unwrap();
        assert!(!b.kept_model);
        flags.push(a.kept_model);
        let (x, y) = (a.plan.solves[0].objective, b.plan.solves[0].objective);
        assert!(
            (x - y).abs() <= 2e-4 * y.abs().max(1.0),
            "call {k}: {x} vs {y}"
        );
        assert_eq!(a.plan.solves[0].status, "optimal", "call {k}");
    }
    assert_eq!(flags, [false, true, true, false, true, false, false]);
    assert_eq!(kept.kept_model_replans(), 3);
    assert!(kept.solver_reuses() >= 3);
    assert!(declared.model().is_none());
}

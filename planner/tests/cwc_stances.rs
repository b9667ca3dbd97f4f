//! Contact wrench cones of narrow and degenerate stances in stage 2 (issue 10): a stance with
//! every foot within millimetres of one line (a narrow bridge) is a valid stance and must never
//! abort a plan; coincident feet are truly degenerate and give `PlannerError::DegenerateStance`
//! naming the sample time and the feet.
//!
//! The hand-built trot of `degenerate.rs` is used, its footholds moved onto a line.

use planner::contact::{ContactPlan, Footstep, Phase};
use planner::cwc::{Route, WrenchCone};
use planner::motion::{MotionPlanner, ZmpPlanner};
use planner::scenario::Scenario;
use planner::schedule::Schedule;
use planner::PlannerError;

const REGION: &str = r#"[{ "name": "ground", "vertices": [[-1.0, -1.0, 0.0], [3.0, -1.0, 0.0], [3.0, 1.0, 0.0], [-1.0, 1.0, 0.0]] }]"#;

fn flat_scenario(robot: &str) -> Scenario {
    let text = format!(
        r#"{{ "name": "narrow", "robot": {robot}, "friction": 1.0, "regions": {REGION},
              "start": {{ "position": [0.0, 0.0], "yaw": 0.0 }},
              "goal": {{ "position": [1.0, 0.0], "yaw": 0.0 }},
              "horizon": {{ "steps": 4, "plans": 1 }} }}"#
    );
    Scenario::from_json_str(&text).unwrap_or_else(|e| panic!("scenario: {e}"))
}

/// The initial stance and one block of steps 5 cm forward, swung in the groups `phases` (leg
/// names; every leg exactly once).
fn hand_plan(s: &Scenario, phases: &[&[&str]]) -> ContactPlan {
    let robot = s.robot();
    let legs: Vec<String> = robot.legs.iter().map(|l| l.name.clone()).collect();
    let n = legs.len();
    let start = s.start_stance();
    let mut footsteps: Vec<Footstep> = (0..n)
        .map(|l| Footstep {
            index: l,
            leg: legs[l].clone(),
            leg_index: l,
            position: start[l],
            yaw: 0.0,
            region: "ground".into(),
            phase: 0,
            plan: 0,
        })
        .collect();
    for l in 0..n {
        let phase = 1 + phases
            .iter()
            .position(|g| g.contains(&legs[l].as_str()))
            .expect("every leg swings once");
        footsteps.push(Footstep {
            index: n + l,
            position: [start[l][0] + 0.05, start[l][1], start[l][2]],
            phase,
            ..footsteps[l].clone()
        });
    }
    let phases = phases
        .iter()
        .enumerate()
        .map(|(k, g)| Phase {
            index: k + 1,
            swing: g.iter().map(|l| l.to_string()).collect(),
        })
        .collect();
    ContactPlan {
        legs,
        footsteps,
        phases,
        solves: Vec::new(),
    }
}

const TROT: &[&[&str]] = &[&["FL", "BR"], &["FR", "BL"]];

/// The trot schedule with every foot moved to `y = ±half_width` (left legs +, right legs −),
/// heights jittered by ±1 mm, so all feet lie within `half_width` of the x axis.
fn narrow_schedule(s: &Scenario, half_width: f64) -> Schedule {
    let mut sch = Schedule::new(&hand_plan(s, TROT), s).expect("schedule");
    for sample in sch.samples.iter_mut() {
        for (&leg, c) in sample.stance.iter().zip(sample.contacts.iter_mut()) {
            let side = if leg % 2 == 0 { 1.0 } else { -1.0 };
            c.position.y = side * half_width;
            c.position.z = 0.001 * ((leg as f64) - 1.5) / 1.5;
        }
    }
    sch
}

#[test]
fn narrow_bridge_stances_build_stage_2_models() {
    let s = flat_scenario("\"littledog\"");
    let clarabel = solvers::Clarabel::new();
    for half_width in [0.005, 0.002, 0.0005] {
        let sch = narrow_schedule(&s, half_width);
        // Every cone is computed (this aborted before issue 10) and verified: 4 feet give 6-D
        // cones, 2 feet (trot swing) 5-D cones with one equality row.
        for (k, sample) in sch.samples.iter().enumerate() {
            let cone = WrenchCone::from_contacts(&sample.contacts, s.friction_edges())
                .unwrap_or_else(|e| panic!("half width {half_width}, sample {k}: {e}"));
            let n = sample.contacts.len();
            assert_eq!(cone.rank(), if n == 2 { 5 } else { 6 }, "sample {k}");
            assert_eq!(cone.num_equalities(), 6 - cone.rank(), "sample {k}");
            assert_eq!(cone.route(), Route::Float, "sample {k}");
            for rho in cone.rays() {
                assert!(cone.inequality_values(rho).max() <= 1e-9 * rho.norm());
            }
        }
        let model = MotionPlanner::new(&clarabel)
            .model(&sch, &s)
            .unwrap_or_else(|e| panic!("half width {half_width}: {e}"));
        assert!(model.num_constraints() > sch.samples.len());
    }
}

#[test]
fn coincident_feet_are_a_degenerate_stance_naming_time_and_feet() {
    let s = flat_scenario("\"littledog\"");
    let good = Schedule::new(&hand_plan(&s, TROT), &s).expect("schedule");
    let clarabel = solvers::Clarabel::new();
    let k = 40; // inside the second swing: two feet down
    let mut bad = good.clone();
    assert_eq!(bad.samples[k].contacts.len(), 2);
    let p = bad.samples[k].contacts[0].position;
    bad.samples[k].contacts[1].position = p;
    let legs: Vec<String> = bad.samples[k]
        .stance
        .iter()
        .map(|&l| s.robot().legs[l].name.clone())
        .collect();
    let t = format!("t = {:.3} s", bad.samples[k].t);
    for (who, r) in [
        (
            "robust",
            MotionPlanner::new(&clarabel).model(&bad, &s).map(|_| ()),
        ),
        ("zmp", ZmpPlanner::new(&clarabel).plan(&bad, &s).map(|_| ())),
    ] {
        let e = r.expect_err("coincident feet were planned");
        let msg = e.to_string();
        eprintln!("{who}: {msg}");
        assert!(
            matches!(e, PlannerError::DegenerateStance { .. }),
            "{who}: {e:?}"
        );
        assert!(msg.contains(&t), "{who}: {msg}");
        for leg in &legs {
            assert!(msg.contains(leg.as_str()), "{who}: {msg}");
        }
        assert!(
            msg.contains(&format!("({:.3}, {:.3}, {:.3})", p.x, p.y, p.z)),
            "{who}: {msg}"
        );
        assert!(msg.contains("rank 3"), "{who}: {msg}");
    }
}

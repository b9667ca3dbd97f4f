//! Degenerate stage-2 inputs give clear errors (`PlannerError`), not panics: a support phase with
//! a single foot on the ground, zero-length support intervals, a contact plan naming a region the
//! scenario does not have (stage-2 issue, "Degenerate input … gives a clear error").
//!
//! Contact plans are built by hand (one block of four steps) so each case has exactly one defect;
//! the same plan without the defect is checked to schedule and plan fine.

use planner::contact::{ContactPlan, Footstep, Phase};
use planner::motion::{MotionPlan, MotionPlanner, ZmpPlanner};
use planner::scenario::{MotionSettings, Scenario};
use planner::schedule::Schedule;
use planner::{Plan, PlannerError};

const REGION: &str = r#"[{ "name": "ground", "vertices": [[-1.0, -1.0, 0.0], [3.0, -1.0, 0.0], [3.0, 1.0, 0.0], [-1.0, 1.0, 0.0]] }]"#;

/// LittleDog's geometry with a swing set that lets FL, FR and BL swing together.
const THREE_SWING_DOG: &str = r#"{
  "name": "three_swing_dog",
  "legs": [
    { "name": "FL", "hip_radius": 0.0991, "hip_angle": 0.8339 },
    { "name": "FR", "hip_radius": 0.0991, "hip_angle": -0.8339 },
    { "name": "BL", "hip_radius": 0.0991, "hip_angle": 2.3076926535897932 },
    { "name": "BR", "hip_radius": 0.0991, "hip_angle": -2.3076926535897932 }
  ],
  "shape_half_side": 0.01,
  "reach_half_side": 0.1,
  "max_step_height_change": 0.05,
  "max_yaw_change": 0.39269908169872414,
  "mass": 2.7464,
  "inertia": [0.001625, 0.009178, 0.008794],
  "com_height": 0.1305,
  "swing_sets": [["FL", "FR", "BL"], ["FL", "BR"], ["FR", "BL"]]
}"#;

fn flat_scenario(robot: &str) -> Scenario {
    let text = format!(
        r#"{{ "name": "degenerate", "robot": {robot}, "friction": 1.0, "regions": {REGION},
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

fn schedule_error(plan: &ContactPlan, s: &Scenario) -> String {
    match Schedule::new(plan, s) {
        Ok(sch) => panic!(
            "expected an error, got a schedule of {} samples",
            sch.samples.len()
        ),
        Err(e) => {
            eprintln!("error: {e}");
            e.to_string()
        }
    }
}

#[test]
fn hand_built_trot_schedules_and_plans() {
    // The baseline every case below perturbs: valid, and both stage-2 planners solve it.
    let s = flat_scenario("\"littledog\"");
    let plan = hand_plan(&s, TROT);
    let sch = Schedule::new(&plan, &s).expect("schedule");
    assert_eq!(sch.samples.len(), 31 + 18 * 2);
    assert!(sch.samples.iter().all(|x| x.contacts.len() >= 2));
    let clarabel = solvers::Clarabel::new();
    let robust = MotionPlanner::new(&clarabel)
        .plan(&sch, &s)
        .expect("robust plan");
    assert_eq!(robust.status, "optimal");
    ZmpPlanner::new(&clarabel).plan(&sch, &s).expect("zmp plan");
}

// --- a support phase with one contact ---------------------------------------------------------

#[test]
fn a_phase_swinging_three_of_four_legs_is_rejected_by_name() {
    // A robot whose swing set would leave one foot down is rejected when it is loaded ...
    let text = format!(
        r#"{{ "name": "degenerate", "robot": {THREE_SWING_DOG}, "friction": 1.0, "regions": {REGION},
              "start": {{ "position": [0.0, 0.0], "yaw": 0.0 }},
              "goal": {{ "position": [1.0, 0.0], "yaw": 0.0 }},
              "horizon": {{ "steps": 4, "plans": 1 }} }}"#
    );
    let e = Scenario::from_json_str(&text).expect_err("swing set of 3 of 4 legs");
    assert!(e.to_string().contains("robot.swing_sets[0]"), "{e}");
    assert!(e.to_string().contains("two legs in stance"), "{e}");
    // ... and a hand-made contact plan that swings three legs is rejected by the schedule.
    let s = flat_scenario("\"littledog\"");
    let plan = hand_plan(&s, &[&["FL", "FR", "BL"], &["BR"]]);
    let msg = schedule_error(&plan, &s);
    assert!(msg.contains("phase 1"), "{msg}");
    assert!(msg.contains("fewer than 2 feet"), "{msg}");
    // The same robot with a gait that keeps two feet down is fine.
    let ok = hand_plan(&s, &[&["FL"], &["FR", "BL"], &["BR"]]);
    Schedule::new(&ok, &s).expect("three phases");
}

#[test]
fn a_schedule_sample_with_one_or_no_contact_is_rejected_by_both_planners() {
    let s = flat_scenario("\"littledog\"");
    let plan = hand_plan(&s, TROT);
    let good = Schedule::new(&plan, &s).expect("schedule");
    let clarabel = solvers::Clarabel::new();
    let k = 40; // inside the second swing (t = 3.95 s; samples 0..20 are the initial hold)
    for keep in [1usize, 0] {
        let mut bad = good.clone();
        bad.samples[k].contacts.truncate(keep);
        bad.samples[k].stance.truncate(keep);
        for (who, r) in [
            ("robust", MotionPlanner::new(&clarabel).plan(&bad, &s)),
            ("zmp", ZmpPlanner::new(&clarabel).plan(&bad, &s)),
        ] {
            match r {
                Ok(_) => panic!("{who}: a sample with {keep} contacts was planned"),
                Err(e) => {
                    let msg = e.to_string();
                    eprintln!("{who}, {keep} contacts: {msg}");
                    assert!(
                        matches!(e, PlannerError::InvalidField { .. }),
                        "{who}: {e:?}"
                    );
                    assert!(msg.contains(&format!("samples[{k}]")), "{who}: {msg}");
                    assert!(msg.contains("at least 2"), "{who}: {msg}");
                }
            }
        }
    }
}

#[test]
fn a_swing_set_of_every_leg_is_rejected_when_loading() {
    let robot = THREE_SWING_DOG.replace(r#"[["FL", "FR", "BL"],"#, r#"[["FL", "FR", "BL", "BR"],"#);
    let text = format!(
        r#"{{ "name": "x", "robot": {robot}, "friction": 1.0, "regions": {REGION},
              "start": {{ "position": [0.0, 0.0], "yaw": 0.0 }},
              "goal": {{ "position": [1.0, 0.0], "yaw": 0.0 }}, "horizon": {{ "steps": 4 }} }}"#
    );
    let e = Scenario::from_json_str(&text).expect_err("no leg left in stance");
    assert!(e.to_string().contains("robot.swing_sets[0]"), "{e}");
}

// --- zero-length intervals ----------------------------------------------------------------------

#[test]
fn zero_min_swing_is_a_validation_error() {
    let mut s = flat_scenario("\"littledog\"");
    let e = s
        .set_motion(MotionSettings {
            min_swing: 0.0,
            ..MotionSettings::default()
        })
        .expect_err("min_swing 0");
    assert!(e.to_string().contains("motion.min_swing"), "{e}");
    let e = s
        .set_motion(MotionSettings {
            dt: 0.0,
            ..MotionSettings::default()
        })
        .expect_err("dt 0");
    assert!(e.to_string().contains("motion.dt"), "{e}");
    // The same through the scenario file.
    let text = format!(
        r#"{{ "name": "x", "robot": "littledog", "friction": 1.0, "regions": {REGION},
              "start": {{ "position": [0.0, 0.0], "yaw": 0.0 }},
              "goal": {{ "position": [1.0, 0.0], "yaw": 0.0 }}, "horizon": {{ "steps": 4 }},
              "motion": {{ "min_swing": 0.0 }} }}"#
    );
    let e = Scenario::from_json_str(&text).expect_err("min_swing 0 in the file");
    assert!(e.to_string().contains("motion.min_swing"), "{e}");
}

#[test]
fn zero_or_vanishing_holds_give_a_schedule_error() {
    let plan_for = |first_hold: f64, phase_hold: f64| {
        let mut s = flat_scenario("\"littledog\"");
        s.set_motion(MotionSettings {
            first_hold,
            phase_hold,
            ..MotionSettings::default()
        })
        .expect("a tiny positive hold passes the settings");
        let plan = hand_plan(&s, TROT);
        schedule_error(&plan, &s)
    };
    // phase_hold = 0 is rejected by the settings, naming the field.
    let mut s = flat_scenario("\"littledog\"");
    let e = s
        .set_motion(MotionSettings {
            phase_hold: 0.0,
            ..MotionSettings::default()
        })
        .expect_err("phase_hold 0");
    assert!(e.to_string().contains("motion.phase_hold"), "{e}");
    // A hold far below a sample period: the hold after the first swing (interval 2) is empty.
    let msg = plan_for(1.5, 1e-12);
    assert!(
        msg.contains("interval 2") && msg.contains("zero length"),
        "{msg}"
    );
    // No initial hold either: the very first interval is empty.
    let msg = plan_for(0.0, 1e-12);
    assert!(
        msg.contains("interval 0") && msg.contains("zero length"),
        "{msg}"
    );
}

// --- unknown regions and malformed plans --------------------------------------------------------

#[test]
fn a_contact_plan_naming_an_unknown_region_is_rejected() {
    let s = flat_scenario("\"littledog\"");
    // In the initial stance, and in a planned step (used as a contact after it lands).
    for idx in [2usize, 5] {
        let mut plan = hand_plan(&s, TROT);
        plan.footsteps[idx].region = "nowhere".into();
        let msg = schedule_error(&plan, &s);
        assert!(
            msg.contains("nowhere") && msg.contains(&format!("footstep {idx}")),
            "{msg}"
        );
        // Plan::validate reports it too, without panicking.
        let empty = MotionPlan {
            seconds: 0.0,
            build_seconds: 0.0,
            status: "none".into(),
            objective: 0.0,
            variables: 0,
            constraints: 0,
            momentum_norm_weights: s.motion().momentum_norm_weights,
            samples: Vec::new(),
        };
        let v = Plan::new(&s, plan, empty.clone(), empty).validate(&s);
        assert!(
            v.iter()
                .any(|m| m.contains(&format!("footsteps[{idx}]")) && m.contains("nowhere")),
            "{v:?}"
        );
    }
}

#[test]
fn malformed_contact_plans_are_rejected() {
    let s = flat_scenario("\"littledog\"");
    // A phase naming a leg the robot does not have.
    let mut plan = hand_plan(&s, TROT);
    plan.phases[1].swing = vec!["FR".into(), "XX".into()];
    let msg = schedule_error(&plan, &s);
    assert!(msg.contains("phase 2"), "{msg}");
    // A phase with no legs.
    let mut plan = hand_plan(&s, TROT);
    plan.phases[1].swing.clear();
    let msg = schedule_error(&plan, &s);
    assert!(msg.contains("phase 2"), "{msg}");
    // A phase swinging a leg whose footstep never lands in it.
    let mut plan = hand_plan(&s, TROT);
    plan.footsteps[4 + 1].phase = 7; // FR
    let msg = schedule_error(&plan, &s);
    assert!(msg.contains("phase 2") && msg.contains("FR"), "{msg}");
    // Footsteps that are not whole blocks.
    let mut plan = hand_plan(&s, TROT);
    plan.footsteps.pop();
    let msg = schedule_error(&plan, &s);
    assert!(msg.contains("7 footsteps"), "{msg}");
}

//! The two ZMP baselines' models, text in, text out: their canonical dumps on hand-built contact
//! plans (flat.json: one trot block; steps.json: one crawl block whose front feet step up onto
//! R2), with `motion.dt = 0.25 s` so the snapshots stay short. The snapshots were committed
//! before the baselines became part lists (`MotionParts::zmp_tracking`,
//! `MotionParts::zmp_support_polygon`), and must stay byte-identical.

use planner::contact::{ContactPlan, Footstep, Phase};
use planner::motion::{SupportPolygonZmpPlanner, ZmpPlanner};
use planner::scenario::Scenario;
use planner::schedule::Schedule;

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/../scenarios/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let mut s = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut ms = s.motion().clone();
    ms.dt = 0.25;
    s.set_motion(ms).expect("valid motion settings");
    s
}

/// The start stance shifted by `start_dx`, then one block of steps `dx` forward swung in the
/// groups `phases`; `ground(x)` gives each foothold's height and region name.
fn hand_plan(
    s: &Scenario,
    start_dx: f64,
    dx: f64,
    phases: &[&[&str]],
    ground: &dyn Fn(f64) -> (f64, &'static str),
) -> ContactPlan {
    let legs: Vec<String> = s.robot().legs.iter().map(|l| l.name.clone()).collect();
    let n = legs.len();
    let start = s.start_stance();
    let step = |l: usize, index: usize, shift: f64, phase: usize| {
        let x = start[l][0] + shift;
        let (z, region) = ground(x);
        Footstep {
            index,
            leg: legs[l].clone(),
            leg_index: l,
            position: [x, start[l][1], z],
            yaw: 0.0,
            region: region.into(),
            phase,
            plan: 0,
        }
    };
    let mut footsteps: Vec<Footstep> = (0..n).map(|l| step(l, l, start_dx, 0)).collect();
    for (l, leg) in legs.iter().enumerate() {
        let phase = 1 + phases
            .iter()
            .position(|g| g.contains(&leg.as_str()))
            .expect("every leg swings once");
        footsteps.push(step(l, n + l, start_dx + dx, phase));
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

fn flat_schedule() -> (Scenario, Schedule) {
    let s = scenario("flat");
    let ground = |_: f64| (0.0, "ground");
    let region = s.regions()[0].name().to_string();
    assert_eq!(region, "ground", "flat.json's region");
    let plan = hand_plan(&s, 0.0, 0.08, &[&["FL", "BR"], &["FR", "BL"]], &ground);
    let sch = Schedule::new(&plan, &s).expect("flat schedule");
    (s, sch)
}

fn steps_schedule() -> (Scenario, Schedule) {
    let s = scenario("steps");
    // R1: x ≤ 0.20 at z = 0; R2: 0.22 ≤ x ≤ 0.42 at z = 0.03.
    let ground = |x: f64| if x <= 0.2 { (0.0, "R1") } else { (0.03, "R2") };
    let crawl: &[&[&str]] = &[&["FL"], &["BR"], &["FR"], &["BL"]];
    let plan = hand_plan(&s, 0.12, 0.08, crawl, &ground);
    let sch = Schedule::new(&plan, &s).expect("steps schedule");
    (s, sch)
}

#[test]
fn zmp_tracking_model_dumps() {
    let clarabel = solvers::Clarabel::new();
    for (name, (s, sch)) in [("flat", flat_schedule()), ("steps", steps_schedule())] {
        let m = ZmpPlanner::new(&clarabel).model(&sch, &s).expect("model");
        insta::assert_snapshot!(format!("zmp_tracking_{name}"), m.dump());
    }
}

#[test]
fn zmp_support_polygon_model_dumps() {
    let clarabel = solvers::Clarabel::new();
    for (name, (s, sch)) in [("flat", flat_schedule()), ("steps", steps_schedule())] {
        let m = SupportPolygonZmpPlanner::new(&clarabel)
            .model(&sch, &s)
            .expect("model");
        insta::assert_snapshot!(format!("zmp_support_{name}"), m.dump());
    }
}

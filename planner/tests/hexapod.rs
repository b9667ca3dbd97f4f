//! A robot other than LittleDog: the six-legged example robot (planner/robots/hexapod.json),
//! inline in a scenario, on flat ground finds a tripod gait (stage-1 issue).

use planner::contact::{ContactFormulation, ContactPlan, ContactPlanner, FirstSwing, GaitEncoding};
use planner::robot::Robot;
use planner::scenario::Scenario;

/// The hexapod of planner/robots/hexapod.json, written inline (swing sets by leg name).
const HEXAPOD: &str = r#"{
  "name": "hexapod",
  "legs": [
    { "name": "LF", "hip_radius": 0.16, "hip_angle": 0.7853981633974483 },
    { "name": "LM", "hip_radius": 0.16, "hip_angle": 1.5707963267948966 },
    { "name": "LR", "hip_radius": 0.16, "hip_angle": 2.356194490192345 },
    { "name": "RF", "hip_radius": 0.16, "hip_angle": -0.7853981633974483 },
    { "name": "RM", "hip_radius": 0.16, "hip_angle": -1.5707963267948966 },
    { "name": "RR", "hip_radius": 0.16, "hip_angle": -2.356194490192345 }
  ],
  "shape_half_side": 0.01,
  "reach_half_side": 0.08,
  "max_step_height_change": 0.04,
  "max_yaw_change": 0.39269908169872414,
  "mass": 2.0,
  "inertia": [0.0022, 0.006, 0.0077],
  "com_height": 0.1,
  "swing_sets": [["LF", "RM", "LR"], ["RF", "LM", "RR"]]
}"#;

/// A large flat region, the goal 1 m ahead (out of reach: a forward pull), 12 movable steps.
fn hexapod_scenario(steps: usize) -> Scenario {
    let text = format!(
        r#"{{
          "name": "hexapod_flat",
          "robot": {HEXAPOD},
          "friction": 1.0,
          "regions": [
            {{ "name": "ground", "vertices": [[-1.0, -1.0, 0.0], [3.0, -1.0, 0.0], [3.0, 1.0, 0.0], [-1.0, 1.0, 0.0]] }}
          ],
          "start": {{ "position": [0.0, 0.0], "yaw": 0.0 }},
          "goal": {{ "position": [1.0, 0.0], "yaw": 0.0 }},
          "horizon": {{ "steps": {steps}, "plans": 1 }}
        }}"#
    );
    Scenario::from_json_str(&text).unwrap_or_else(|e| panic!("hexapod scenario: {e}"))
}

#[test]
fn inline_robot_is_the_shipped_hexapod() {
    let s = hexapod_scenario(12);
    let file = Robot::from_json_file(format!(
        "{}/robots/hexapod.json",
        env!("CARGO_MANIFEST_DIR")
    ))
    .expect("robots/hexapod.json");
    for r in [&file, &Robot::hexapod()] {
        assert_eq!(s.robot().leg_names(), r.leg_names());
        assert_eq!(s.robot().swing_sets, r.swing_sets);
        for (a, b) in s.robot().legs.iter().zip(&r.legs) {
            assert!((a.hip_radius - b.hip_radius).abs() < 1e-12);
            assert!((a.hip_angle - b.hip_angle).abs() < 1e-12);
        }
    }
    assert_eq!(s.start_stance().len(), 6);
}

#[test]
fn hexapod_on_flat_ground_walks_a_tripod_gait() {
    let s = hexapod_scenario(12);
    let oa = solvers::OuterApproximation::new();
    // The paper's T₁₁ = 1 (LF in phase 1) fixes which tripod leads.
    let paper = ContactFormulation {
        first_swing: FirstSwing::FirstLeg,
        ..ContactFormulation::default()
    };
    let p: ContactPlan = ContactPlanner::new(&oa)
        .with_formulation(paper)
        .plan(&s)
        .unwrap_or_else(|e| panic!("hexapod: {e}"));
    // The default rule (the plan is mirror-symmetric: RF leads only with LF) keeps the optimum.
    // Measured: outer approximation with the pattern encoding finds no incumbent within 60 s
    // under this weaker rule, so the matrix encoding is used here (0.10 s).
    let valid = ContactFormulation {
        gait: GaitEncoding::Matrix,
        ..ContactFormulation::default()
    };
    let q = ContactPlanner::new(&oa)
        .with_formulation(valid)
        .plan(&s)
        .unwrap_or_else(|e| panic!("hexapod (default rule): {e}"));
    let (a, b) = (p.solves[0].objective, q.solves[0].objective);
    assert!((a - b).abs() <= 1e-4 * a.abs(), "T11 {a} vs mirror row {b}");
    let sv = &p.solves[0];
    eprintln!(
        "hexapod N_f=12: {} objective {:.4} in {:.3} s, {} nodes, {} variables ({} integer); gait {}",
        sv.status,
        sv.objective,
        sv.seconds,
        sv.nodes,
        sv.variables,
        sv.integers,
        p.gait_string()
    );
    assert_eq!(sv.status, "optimal");
    // Phases list their legs in the robot's order (LF, LM, LR, RF, RM, RR).
    let tripod_a = ["LF", "LR", "RM"];
    let tripod_b = ["LM", "RF", "RR"];
    assert_eq!(p.phases.len(), 4, "gait {}", p.gait_string());
    for (k, ph) in p.phases.iter().enumerate() {
        // Phase 1 contains the first leg (T_{n,1} = 1), so tripod A leads; then they alternate.
        let want = if k % 2 == 0 { tripod_a } else { tripod_b };
        assert_eq!(
            ph.swing,
            want,
            "phase {}: gait {}",
            ph.index,
            p.gait_string()
        );
    }
    assert_eq!(p.phase_sum(), 3 * (1 + 2 + 3 + 4));
    // Every footstep on the ground region, level, facing forward; the body moves forward.
    let region = &s.regions()[0];
    for f in &p.footsteps {
        let v = region
            .halfspaces()
            .iter()
            .map(|h| h.violation(f.position[0], f.position[1]))
            .fold(0.0, f64::max);
        assert!(v <= 1e-6 && f.region == "ground", "step {}", f.index);
        assert!(
            f.position[2].abs() < 1e-9,
            "step {} at z = {}",
            f.index,
            f.position[2]
        );
        assert!(f.yaw.abs() < 1e-3, "step {} with yaw {}", f.index, f.yaw);
    }
    let cx = |b: usize| p.block(b).iter().map(|f| f.position[0]).sum::<f64>() / 6.0;
    for b in 1..p.num_blocks() {
        assert!(cx(b) > cx(b - 1) + 0.01, "block {b} does not advance");
    }
}

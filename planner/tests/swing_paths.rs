//! Swing-foot paths in the plan (issue 12 §3): a floor with a 5 cm rail across the way. Every
//! planned footstep gets a swing path timed over its phase's swing interval; the feet that step
//! over the rail lift above it by the scenario's clearance (the authors' shape — 1 cm above the
//! higher end — would cut through it); `Plan::validate` (what `strider check` runs) accepts the
//! plan and reports a path pushed through the rail, wrong times and wrong end points.

use planner::scenario::Scenario;
use planner::{Pipeline, Plan};
use serde_json::json;

const RAIL: (f64, f64, f64) = (0.2, 0.215, 0.05);

fn rail_scenario(clearance: f64) -> Scenario {
    let (x0, x1, h) = RAIL;
    let v = json!({
        "name": "rail",
        "robot": "littledog",
        "friction": 0.8,
        "regions": [
            {"name": "near", "vertices": [[-0.3, -0.25, 0.0], [0.19, -0.25, 0.0], [0.19, 0.25, 0.0], [-0.3, 0.25, 0.0]]},
            {"name": "rail", "vertices": [[x0, -0.25, h], [x1, -0.25, h], [x1, 0.25, h], [x0, 0.25, h]]},
            {"name": "far", "vertices": [[0.225, -0.25, 0.0], [0.9, -0.25, 0.0], [0.9, 0.25, 0.0], [0.225, 0.25, 0.0]]}
        ],
        "start": {"position": [0.0, 0.0], "yaw": 0.0},
        "goal": {"position": [0.45, 0.0], "yaw": 0.0},
        "horizon": {"steps": 12, "plans": 1},
        "motion": {"swing_clearance": clearance}
    });
    Scenario::from_json_value(&v).unwrap()
}

fn plan(s: &Scenario) -> Plan {
    let oa = solvers::OuterApproximation::new();
    let clarabel = solvers::Clarabel::new();
    Pipeline::new(&oa, &clarabel).run(s).unwrap()
}

/// Swings whose straight xy path crosses the rail's x band, with their highest knot.
fn over_the_rail(p: &Plan) -> Vec<(usize, f64)> {
    p.swing
        .iter()
        .enumerate()
        .filter(|(_, sw)| {
            let (a, b) = (sw.knots[0].position, sw.knots[sw.knots.len() - 1].position);
            a[0].min(b[0]) < RAIL.0 && a[0].max(b[0]) > RAIL.1
        })
        .map(|(k, sw)| {
            let top = sw
                .knots
                .iter()
                .map(|q| q.position[2])
                .fold(f64::MIN, f64::max);
            (k, top)
        })
        .collect()
}

#[test]
fn every_step_has_a_swing_that_clears_the_rail() {
    let s = rail_scenario(0.01);
    let p = plan(&s);
    assert!(p.validate(&s).is_empty(), "{:#?}", p.validate(&s));
    // One path per planned footstep, each landing on its footstep at its phase's end.
    let legs = p.robot.legs.len();
    assert_eq!(p.swing.len(), p.footsteps.len() - legs);
    let mut landed: Vec<usize> = p.swing.iter().map(|sw| sw.footstep).collect();
    landed.sort_unstable();
    assert_eq!(landed, (legs..p.footsteps.len()).collect::<Vec<_>>());
    for sw in &p.swing {
        let f = &p.footsteps[sw.footstep];
        assert_eq!((sw.leg.as_str(), sw.phase), (f.leg.as_str(), f.phase));
        assert_eq!(sw.knots.last().map(|q| q.position), Some(f.position));
        assert!(sw.knots.windows(2).all(|w| w[1].t > w[0].t));
        // Lift-off and touchdown are samples of the motion, and in between the foot is not in
        // the stance of any sample.
        let (t0, t1) = (sw.knots[0].t, sw.knots[sw.knots.len() - 1].t);
        for smp in &p.motion.samples {
            let stands = smp.contacts.iter().any(|c| c.leg == sw.leg);
            if smp.t > t0 + 1e-9 && smp.t < t1 - 1e-9 {
                assert!(
                    !stands,
                    "{} stands at t = {} inside its swing",
                    sw.leg, smp.t
                );
            }
        }
        assert!(p.motion.samples.iter().any(|m| (m.t - t0).abs() < 1e-9));
    }
    let over = over_the_rail(&p);
    eprintln!("swings over the rail (index, apex): {over:?}");
    assert!(!over.is_empty(), "no foot stepped over the rail");
    for &(k, top) in &over {
        assert!(top >= RAIL.2 + 0.01 - 1e-9, "swing {k} apex {top}");
    }
    // The authors' apex (1 cm above the higher end) is below the rail: pushed there, the check
    // names the rail.
    let (k, _) = over[0];
    let mut bad = p.clone();
    for q in bad.swing[k].knots.iter_mut() {
        q.position[2] = q.position[2].min(0.01);
    }
    let v = bad.validate(&s);
    assert!(
        v.iter()
            .any(|m| m.starts_with(&format!("swing[{k}]")) && m.contains("below region rail")),
        "{v:#?}"
    );
}

#[test]
fn a_larger_clearance_raises_the_apex_and_keeps_the_schedule() {
    let s = rail_scenario(0.03);
    let p = plan(&s);
    assert!(p.validate(&s).is_empty(), "{:#?}", p.validate(&s));
    for (k, top) in over_the_rail(&p) {
        assert!(top >= RAIL.2 + 0.03 - 1e-9, "swing {k} apex {top}");
    }
    for sw in &p.swing {
        let a = sw.knots[0].position;
        let b = sw.knots[sw.knots.len() - 1].position;
        let top = sw
            .knots
            .iter()
            .map(|q| q.position[2])
            .fold(f64::MIN, f64::max);
        assert!(top >= a[2].max(b[2]) + 0.03 - 1e-9);
    }
}

#[test]
fn the_check_reports_wrong_times_and_end_points() {
    let s = rail_scenario(0.01);
    let p = plan(&s);
    let mut late = p.clone();
    late.swing[0].knots[0].t += 0.05;
    let v = late.validate(&s);
    assert!(
        v.iter().any(|m| m.starts_with("swing[0]: runs from")),
        "{v:#?}"
    );

    let mut unordered = p.clone();
    let t = unordered.swing[1].knots[2].t;
    unordered.swing[1].knots[1].t = t + 0.01;
    let v = unordered.validate(&s);
    assert!(
        v.iter()
            .any(|m| m == "swing[1]: knot times do not increase"),
        "{v:#?}"
    );

    let mut moved = p.clone();
    let last = moved.swing[2].knots.len() - 1;
    moved.swing[2].knots[last].position[0] += 0.02;
    let v = moved.validate(&s);
    assert!(
        v.iter().any(|m| m.starts_with("swing[2]: does not start")),
        "{v:#?}"
    );

    let mut missing = p.clone();
    missing.swing.pop();
    let v = missing.validate(&s);
    assert!(v.iter().any(|m| m.starts_with("swing: ")), "{v:#?}");

    // Files written before `swing` existed still check clean.
    let mut old = p.clone();
    old.swing.clear();
    let text = serde_json::to_string(&old).unwrap();
    let value: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert!(value.get("swing").is_none());
    let back = Plan::from_json_str(&text).unwrap();
    assert!(back.validate(&s).is_empty());
}

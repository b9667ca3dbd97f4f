//! Stage 1 on the scenario library, solved by our branch-and-bound: outcomes of FORMULATION.md §10.

use modeling::{Options, Solver};
use planner::contact::{ContactPlan, ContactPlanner};
use planner::scenario::{Horizon, Scenario};

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/../scenarios/{name}.json", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn with_horizon(mut s: Scenario, steps: usize, plans: usize) -> Scenario {
    s.set_horizon(Horizon { steps, plans }).expect("valid horizon");
    s
}

fn plan(s: &Scenario, solver: &dyn Solver) -> ContactPlan {
    ContactPlanner::new(solver).with_options(Options::default()).plan(s).unwrap_or_else(|e| panic!("{}: {e}", s.name()))
}

/// Checks shared by every scenario: footholds inside their region and on its plane, |Δz| ≤ dz,
/// swing groups allowed by the robot.
fn assert_feasible_geometry(s: &Scenario, p: &ContactPlan) {
    let robot = s.robot();
    for f in &p.footsteps {
        let r = s.regions().iter().find(|r| r.name() == f.region).expect("region exists");
        for h in r.halfspaces() {
            assert!(h.violation(f.position[0], f.position[1]) <= 1e-5, "step {} outside {}", f.index, f.region);
        }
        assert!(r.plane_distance(f.position).abs() <= 1e-5, "step {} off the plane of {}", f.index, f.region);
        if let Some(prev) = p.previous_of(f.index) {
            assert!((f.position[2] - prev.position[2]).abs() <= robot.max_step_height_change + 1e-6);
        }
    }
    for ph in &p.phases {
        let idx: Vec<usize> = ph.swing.iter().map(|n| robot.leg_index(n).expect("leg")).collect();
        assert!(idx.len() == 1 || robot.can_swing_together(&idx), "phase {} swings {:?}", ph.index, ph.swing);
    }
}

#[test]
fn flat_nf12_is_a_trot() {
    let s = with_horizon(scenario("flat"), 12, 1);
    let bnb = solvers::BranchAndBound::new();
    let p = plan(&s, &bnb);
    assert_feasible_geometry(&s, &p);
    assert_eq!(p.phase_sum(), 42, "gait {}", p.gait_string());
    assert_eq!(p.phases.len(), 6);
    for (k, ph) in p.phases.iter().enumerate() {
        let want: &[&str] = if k % 2 == 0 { &["FL", "BR"] } else { &["FR", "BL"] };
        assert_eq!(ph.swing, want, "phase {}", k + 1);
    }
    for f in &p.footsteps {
        assert!(f.position[2].abs() < 1e-6);
        assert!(f.yaw.abs() < 1e-3);
    }
    // Block centroids move forward, by at most l_bnd + d_lim each.
    for b in 1..p.num_blocks() {
        let cx = |b: usize| p.block(b).iter().map(|f| f.position[0]).sum::<f64>() / 4.0;
        let d = cx(b) - cx(b - 1);
        assert!(d > 0.0 && d <= 0.11 + 1e-6, "block {b} advances {d}");
    }
}

#[test]
fn steps_first_plan_changes_gait_at_height_changes() {
    let s = with_horizon(scenario("steps"), 12, 1);
    let bnb = solvers::BranchAndBound::new();
    let p = plan(&s, &bnb);
    assert_feasible_geometry(&s, &p);
    let changes = |name: &str, phase: usize| {
        p.footsteps.iter().filter(|f| f.phase == phase && f.leg == name).any(|f| {
            let prev = p.previous_of(f.index).expect("movable");
            (f.position[2] - prev.position[2]).abs() > 5e-4
        })
    };
    for ph in &p.phases {
        let n_changing = ph.swing.iter().filter(|l| changes(l, ph.index)).count();
        assert!(n_changing <= 1, "phase {} swings {} height-changing legs", ph.index, n_changing);
    }
}

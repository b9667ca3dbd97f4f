//! Solve sessions (`modeling::Session`, `BranchAndBound`'s `BnbSession`): a sequence of models of
//! one structure through one session gives the answers of independent solves.
//!
//! For 40 random MIQPs and 20 random MISOCPs, one session solves the instance, then variants of
//! it in the order a replanning loop produces them: the objective's linear part changed (same
//! constraints: presolve and relaxation kept), rows and column bounds loosened (same sparsity:
//! the relaxation reloaded), the original again, and an unrelated instance (a rebuild). Every
//! answer must be optimal, pass `Model::check`, and agree with a fresh `Solver::solve` of the
//! same model within the gap (`|a − b| ≤ 1e-4·max(1, |b|) + 1e-6`; both searches stop inside it,
//! possibly at different points). The sessions must have reused their state: at least once per
//! instance.

use crate::problems::random::{self, Instance};
use modeling::{Model, Options, Session, Solver, Status};

/// The variants of `inst` solved in sequence (see the module docs).
fn variants(inst: &Instance, other: &Instance) -> Vec<(String, Instance)> {
    let mut objective = inst.clone();
    for (_, a) in &mut objective.linear.coeffs {
        *a *= 1.5;
    }
    objective.linear.constant += 3.0;
    for j in inst.integral() {
        objective.linear.coeffs.push((j, 0.7));
    }
    let mut loosened = objective.clone();
    for (_, lo, hi) in &mut loosened.rows {
        if *lo < *hi {
            *lo -= 0.5;
            *hi += 0.5;
        }
    }
    for (j, (lo, hi)) in loosened.bounds.iter_mut().enumerate() {
        if inst.kinds[j] == random::Kind::Cont {
            *lo -= 0.5;
            *hi += 0.5;
        }
    }
    vec![
        ("original".into(), inst.clone()),
        ("objective".into(), objective),
        ("loosened".into(), loosened),
        ("original again".into(), inst.clone()),
        ("another instance".into(), other.clone()),
    ]
}

/// Runs the variants of every instance through one session of `solver` and checks them.
fn check_sessions(solver: &dyn Solver, instances: &[(Instance, Instance)]) {
    let opts = Options::default();
    let mut bad = Vec::new();
    for (inst, other) in instances {
        let mut session = Session::open(solver);
        for (what, v) in variants(inst, other) {
            let m: Model = v.model(None).expect("model");
            let got = session.solve(&m, &opts).expect("session solve");
            let want = solver.solve(&m, &opts).expect("solve");
            let ok_status = got.status == Status::Optimal && want.status == Status::Optimal;
            let tol = 1e-4 * want.objective.abs().max(1.0) + 1e-6;
            let agree = (got.objective - want.objective).abs() <= tol;
            let checked = m.check(&got, 1e-6).is_empty();
            if !(ok_status && agree && checked) {
                bad.push(format!(
                    "{} {what}: session {:?} {} vs solve {:?} {} (check {checked})",
                    inst.name, got.status, got.objective, want.status, want.objective
                ));
            }
        }
        if session.reuses() == 0 {
            bad.push(format!("{}: the session never reused its state", inst.name));
        }
    }
    assert!(
        bad.is_empty(),
        "{} mismatches:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

#[test]
fn branch_and_bound_sessions_give_the_answers_of_fresh_solves() {
    let miqps: Vec<(Instance, Instance)> = (0..40)
        .map(|s| (random::miqp(9100 + s, 4, 6), random::miqp(9200 + s, 5, 4)))
        .collect();
    let misocps: Vec<(Instance, Instance)> = (0..20)
        .map(|s| {
            (
                random::misocp(9300 + s, 4, 5),
                random::misocp(9400 + s, 3, 4),
            )
        })
        .collect();
    let bnb = solvers::BranchAndBound::new();
    check_sessions(&bnb, &miqps);
    check_sessions(&bnb, &misocps);
}

/// A backend without a session of its own answers through independent solves.
#[test]
fn a_session_of_a_backend_without_state_solves_independently() {
    let inst = random::milp(9500, 3, 2, 4);
    let m = inst.model(None).expect("model");
    let highs = solvers::Highs::new();
    let mut session = Session::open(&highs);
    let a = session.solve(&m, &Options::default()).expect("solves");
    let b = highs.solve(&m, &Options::default()).expect("solves");
    assert_eq!(a.status, Status::Optimal);
    assert!((a.objective - b.objective).abs() <= 1e-9 * b.objective.abs().max(1.0));
    assert_eq!(session.reuses(), 0);
    assert_eq!(session.solver().name(), "highs");
}

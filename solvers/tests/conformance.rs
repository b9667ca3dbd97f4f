//! The conformance suite: every backend runs every library problem (`problems/mod.rs`) of a class
//! it claims and must return
//!
//! - the known optimum: relative tolerance 1e-6 (`|got − want| ≤ 1e-6·max(1, |want|)`) for
//!   continuous classes, 1e-4 for mixed-integer classes (the default relative gap). Clarabel is
//!   held to the same 1e-6: with its default tolerances (1e-8 gap and feasibility) the observed
//!   errors on the library are ≤ 8.4e-9 relative (worst: qp_projection), so no looser tolerance
//!   is needed;
//! - status `Optimal` (not `AlmostOptimal`), a point that passes `Model::check(&sol, 1e-6)`, a
//!   reported objective equal to the objective re-evaluated at the point, a best bound on the
//!   right side of the optimum, and the known values of the variables whose optimum is unique;
//! - `Infeasible` / `Unbounded` for the infeasible / unbounded problems. `InfeasibleOrUnbounded`
//!   is accepted for both (an interior-point method or a presolve that only proves "no finite
//!   optimum" cannot always tell them apart); which backend answered it is printed.
//!
//! A backend that does not claim a problem's class must refuse it with
//! `SolveError::Unsupported` naming that class. All solves use `Options::default()` (one thread,
//! deterministic). Each backend has its own test so a failure names the backend; the failure
//! message lists every problem that failed with the expected and the obtained answer.
//!
//! `library.rs` checks the library itself, without any backend.

use crate::problems;

use modeling::{ObjectiveSense, Options, ProblemClass, SolveError, Solver, Status};
use problems::{library, Expect, Problem};

/// Relative tolerance on the objective for continuous classes.
const TOL_CONTINUOUS: f64 = 1e-6;
/// Relative tolerance on the objective for mixed-integer classes (the default `rel_gap`).
const TOL_MIXED: f64 = 1e-4;
/// Feasibility tolerance of `Model::check`.
const CHECK_TOL: f64 = 1e-6;

fn close(got: f64, want: f64, rel: f64) -> bool {
    (got - want).abs() <= rel * want.abs().max(1.0)
}

/// Runs every library problem on `solver`; returns (report lines, failures).
fn run(solver: &dyn Solver) -> (Vec<String>, Vec<String>) {
    let caps = solver.capabilities();
    let opts = Options::default();
    let mut report = Vec::new();
    let mut fails = Vec::new();
    for p in library() {
        let class = p.model.class();
        let res = solver.solve(&p.model, &opts);
        if !caps.supports(class) {
            match res {
                Err(SolveError::Unsupported { class: c, .. }) if c == class => {}
                Err(SolveError::Unsupported { class: c, .. }) => fails.push(format!(
                    "{}: Unsupported names class {c}, the model is {class}",
                    p.name
                )),
                other => fails.push(format!(
                    "{}: class {class} is not claimed, expected Err(Unsupported), got {}",
                    p.name,
                    describe(&other)
                )),
            }
            continue;
        }
        let rel = if class.is_mixed_integer() {
            TOL_MIXED
        } else {
            TOL_CONTINUOUS
        };
        let sol = match res {
            Ok(s) => s,
            Err(e) => {
                fails.push(format!(
                    "{}: claimed class {class}, solve failed: {e}",
                    p.name
                ));
                continue;
            }
        };
        if sol.backend != solver.name() {
            fails.push(format!(
                "{}: solution.backend is `{}`, the solver is `{}`",
                p.name,
                sol.backend,
                solver.name()
            ));
        }
        report.push(format!(
            "{:<28} {:<7} {:<24} obj {:>14.8} bound {:>14.8} nodes {:>4} relax {:>4} {:.4}s",
            p.name,
            class.name(),
            sol.status.name(),
            sol.objective,
            sol.best_bound,
            sol.stats.nodes,
            sol.stats.relaxations,
            sol.stats.seconds
        ));
        let before = fails.len();
        match p.expect {
            Expect::Infeasible | Expect::Unbounded => {
                let want = if p.expect == Expect::Infeasible {
                    Status::Infeasible
                } else {
                    Status::Unbounded
                };
                if sol.status == Status::InfeasibleOrUnbounded {
                    report.push(format!(
                        "  note: {} answered infeasible-or-unbounded (accepted for {})",
                        p.name,
                        want.name()
                    ));
                } else if sol.status != want {
                    fails.push(format!(
                        "{}: expected {}, got status {} (objective {})",
                        p.name,
                        want.name(),
                        sol.status.name(),
                        sol.objective
                    ));
                }
            }
            Expect::Optimal(want) => {
                check_optimal(&p, &sol, want, rel, &mut fails);
            }
        }
        if fails.len() > before {
            report.push(format!("  FAILED ({} issue(s))", fails.len() - before));
        }
    }
    (report, fails)
}

fn describe(r: &Result<modeling::Solution, SolveError>) -> String {
    match r {
        Ok(s) => format!("Ok(status {}, objective {})", s.status.name(), s.objective),
        Err(e) => format!("Err({e})"),
    }
}

fn check_optimal(
    p: &Problem,
    sol: &modeling::Solution,
    want: f64,
    rel: f64,
    fails: &mut Vec<String>,
) {
    let name = p.name;
    if sol.status != Status::Optimal {
        fails.push(format!(
            "{name}: expected optimal {want}, got status {} (objective {})",
            sol.status.name(),
            sol.objective
        ));
        return;
    }
    if !sol.has_point() {
        fails.push(format!("{name}: optimal but no point"));
        return;
    }
    if !close(sol.objective, want, rel) {
        fails.push(format!(
            "{name}: expected objective {want}, got {} (error {:.3e}, tolerance {rel:e} relative)",
            sol.objective,
            (sol.objective - want).abs()
        ));
    }
    let at_point = p.model.objective_value(&sol.values);
    if !close(at_point, sol.objective, rel.max(1e-7)) {
        fails.push(format!(
            "{name}: reported objective {} but the point evaluates to {at_point}",
            sol.objective
        ));
    }
    let violations = p.model.check(sol, CHECK_TOL);
    if !violations.is_empty() {
        let v: Vec<String> = violations.iter().map(|v| v.to_string()).collect();
        fails.push(format!("{name}: Model::check failed: {}", v.join("; ")));
    }
    // The best bound must not be better than the true optimum, and must be within the gap.
    let s = if p.model.objective().sense == ObjectiveSense::Minimize {
        1.0
    } else {
        -1.0
    };
    let scale = want.abs().max(1.0);
    if !sol.best_bound.is_finite() {
        fails.push(format!(
            "{name}: best bound {} is not finite",
            sol.best_bound
        ));
    } else {
        if s * sol.best_bound > s * want + rel * scale {
            fails.push(format!(
                "{name}: best bound {} is beyond the optimum {want}",
                sol.best_bound
            ));
        }
        if s * (sol.objective - sol.best_bound) > rel * scale + 1e-6 {
            fails.push(format!(
                "{name}: gap between objective {} and best bound {} exceeds the tolerance",
                sol.objective, sol.best_bound
            ));
        }
    }
    let ptol = if rel > TOL_CONTINUOUS { 1e-4 } else { 1e-5 };
    for var_name in &p.unique {
        let Some(&(_, expected)) = p.point.iter().find(|(n, _)| n == var_name) else {
            continue;
        };
        let Ok(v) = p.model.var_by_name(var_name) else {
            continue;
        };
        let got = sol.value(v);
        if (got - expected).abs() > ptol * (1.0 + expected.abs()) {
            fails.push(format!(
                "{name}: variable {var_name} expected {expected}, got {got} (the optimum is unique)"
            ));
        }
    }
}

fn assert_conforms(solver: &dyn Solver, must_claim: &[ProblemClass]) {
    let caps = solver.capabilities();
    let mut fails = Vec::new();
    for c in must_claim {
        if !caps.supports(*c) {
            fails.push(format!(
                "{} does not claim {c}, which DESIGN.md assigns to it",
                solver.name()
            ));
        }
    }
    let (report, more) = run(solver);
    fails.extend(more);
    println!("== {} ({:?})", solver.name(), caps.classes);
    for r in &report {
        println!("{r}");
    }
    assert!(
        fails.is_empty(),
        "{} failed {} check(s):\n{}",
        solver.name(),
        fails.len(),
        fails.join("\n")
    );
}

#[test]
fn highs_conforms() {
    use ProblemClass::*;
    assert_conforms(&solvers::Highs::new(), &[Lp, Milp, Qp]);
}

#[test]
fn clarabel_conforms() {
    use ProblemClass::*;
    assert_conforms(&solvers::Clarabel::new(), &[Lp, Qp, Socp]);
}

#[test]
fn branch_and_bound_conforms() {
    use ProblemClass::*;
    assert_conforms(&solvers::BranchAndBound::new(), &[Milp, Miqp, Misocp]);
}

/// LP/NLP-based branch-and-bound (HiGHS LPs over outer-approximation cuts) answers every
/// library problem as exactly as the other engines: its LP bounds are valid and its integral
/// nodes are made exact by cut rounds or Clarabel.
#[test]
fn lp_nlp_branch_and_bound_conforms() {
    use ProblemClass::*;
    assert_conforms(&solvers::BranchAndBound::lp_nlp(), &[Milp, Miqp, Misocp]);
}

#[test]
fn outer_approximation_conforms() {
    use ProblemClass::*;
    assert_conforms(&solvers::OuterApproximation::new(), &[Miqp, Misocp]);
}

#[test]
fn good_lp_conforms() {
    use ProblemClass::*;
    assert_conforms(&solvers::GoodLp::new(), &[Lp, Milp]);
}

/// Every class is claimed by at least one backend, so every library problem is solved by someone.
#[test]
fn every_problem_has_a_backend() {
    let backends: Vec<Box<dyn Solver>> = vec![
        Box::new(solvers::Highs::new()),
        Box::new(solvers::Clarabel::new()),
        Box::new(solvers::BranchAndBound::new()),
        Box::new(solvers::OuterApproximation::new()),
        Box::new(solvers::GoodLp::new()),
    ];
    for p in library() {
        let class = p.model.class();
        let n = backends
            .iter()
            .filter(|b| b.capabilities().supports(class))
            .count();
        assert!(n >= 1, "{}: no backend claims {class}", p.name);
        if class.is_mixed_integer() || class == ProblemClass::Lp {
            assert!(n >= 2, "{}: class {class} has no second backend", p.name);
        }
    }
}

//! Outer approximation must not over-claim: subproblem and master answers are injected through
//! the per-thread test seams `subproblem::hook` and `master::hook`; each test states the defect
//! it guards.

use super::*;
use crate::highs::status::ModelStatus;
use modeling::{square, Activation, LinExpr, Model, Status, Var};

/// A pure-binary MIQP: x ∈ [−3, 3]², z ∈ {0,1}⁵, min Σ (x·aₖ + z·bₖ − cₖ)² + Σ dⱼzⱼ,
/// `Σz ≥ 1`, `zⱼ ⇒ x₀ + x₁ ≤ rⱼ`. Returns the model and the binaries.
fn miqp() -> Result<(Model, Vec<Var>), modeling::ModelError> {
    let mut m = Model::new("oa-honesty");
    let x0 = m.continuous("x0", -3.0, 3.0)?;
    let x1 = m.continuous("x1", -3.0, 3.0)?;
    let z = m.binary_vec("z", 5)?;
    let a = [(1.0, -0.5), (0.5, 1.0), (-1.0, 0.5)];
    let b = [
        [1.0, -2.0, 0.5, 1.5, -1.0],
        [-1.5, 0.5, 2.0, -0.5, 1.0],
        [0.5, 1.0, -1.0, 2.0, 0.5],
    ];
    let c = [2.0, -1.0, 1.5];
    let mut obj = modeling::QuadExpr::new();
    for k in 0..3 {
        let mut e = LinExpr::constant(-c[k]);
        e.add_term(x0, a[k].0);
        e.add_term(x1, a[k].1);
        for (j, &zj) in z.iter().enumerate() {
            e.add_term(zj, b[k][j]);
        }
        obj += square(e);
    }
    for (j, &zj) in z.iter().enumerate() {
        obj += (0.3 * j as f64 - 0.5) * zj;
    }
    m.minimize(obj)?;
    m.add_constraint("pick", modeling::sum(z.iter().copied()).geq(1.0))?;
    for (j, &zj) in z.iter().enumerate() {
        m.add_implication(
            format!("imp{j}"),
            zj,
            Activation::OnOne,
            (x0 + x1).leq(1.0 - 0.4 * j as f64),
        )?;
    }
    Ok((m, z))
}

/// Clears the hooks when a test ends (also on panic).
struct Reset;
impl Drop for Reset {
    fn drop(&mut self) {
        subproblem::hook::set(None);
        master::hook::set(None);
    }
}

/// Guards: an `AlmostPrimalInfeasible` subproblem added a permanent no-good cut, after which OA
/// could converge to a worse point and call it `Optimal` with a bound above the true optimum.
/// Here the optimal assignment's subproblem is made almost-infeasible: OA may still reach it
/// (through a checked master point) but must never claim optimality of anything worse, and its
/// bound must stay valid.
#[test]
fn almost_infeasible_subproblem_adds_no_no_good() -> Result<(), Box<dyn std::error::Error>> {
    let _reset = Reset;
    let (m, z) = miqp()?;
    let exact = OuterApproximation::default().solve(&m, &Options::default())?;
    assert_eq!(exact.status, Status::Optimal);
    let opt = exact.objective;
    let star: Vec<(usize, f64)> = z
        .iter()
        .map(|&v| (v.index(), exact.value(v).round()))
        .collect();
    subproblem::hook::set(Some(Box::new(move |l: &modeling::Lowered| {
        star.iter()
            .all(|&(j, v)| l.columns[j].lo == v && l.columns[j].hi == v)
            .then_some(subproblem::SubStatus::AlmostInfeasible)
    })));
    let s = OuterApproximation::default().solve(&m, &Options::default())?;
    // The bound is valid: never above the true optimum.
    assert!(
        s.best_bound.is_nan() || s.best_bound <= opt + 1e-6 * opt.abs().max(1.0),
        "bound {} above the optimum {opt} ({:?})",
        s.best_bound,
        s.status
    );
    if s.status == Status::Optimal {
        assert!((s.objective - opt).abs() <= 1e-4 * opt.abs().max(1.0) + 1e-6);
    }
    if s.has_point() {
        assert!(m.check(&s, 1e-6).is_empty());
        assert!(s.objective >= opt - 1e-6);
    }
    Ok(())
}

/// Guards: an unexpected HiGHS status from the master threw OA's incumbent away (an error).
/// Now the run stops with `NumericalError`, the incumbent and the proven bound.
#[test]
fn unexpected_master_status_keeps_the_incumbent() -> Result<(), Box<dyn std::error::Error>> {
    let _reset = Reset;
    let (m, _) = miqp()?;
    let exact = OuterApproximation::default().solve(&m, &Options::default())?;
    assert!(
        exact.stats.master_iterations >= 3,
        "{} iterations",
        exact.stats.master_iterations
    );
    master::hook::set(Some((3, ModelStatus::Unknown)));
    let s = OuterApproximation::default().solve(&m, &Options::default())?;
    assert_eq!(s.status, Status::NumericalError);
    assert!(s.has_point());
    assert!(m.check(&s, 1e-6).is_empty());
    assert!(s.objective >= exact.objective - 1e-6);
    assert!(
        s.best_bound <= exact.objective + 1e-6,
        "bound {}",
        s.best_bound
    );
    assert_eq!(s.stats.master_iterations, 3);
    // Without an incumbent yet, the failure is an error that names the status.
    master::hook::set(Some((1, ModelStatus::Unknown)));
    let e = OuterApproximation::default()
        .solve(&m, &Options::default())
        .expect_err("no incumbent: error");
    assert!(e.to_string().contains("kUnknown"), "{e}");
    Ok(())
}

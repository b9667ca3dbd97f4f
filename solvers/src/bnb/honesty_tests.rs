//! Branch-and-bound must not over-claim: relaxation answers are injected through a wrapping
//! [`RelaxationFactory`] (reduced-accuracy points, almost-infeasible or almost-unbounded nodes),
//! and each test states the defect it guards. Optima are cross-checked by enumeration.

use super::*;
use crate::relaxation::{RelaxResult, RelaxStatus, Relaxation};
use modeling::{LinExpr, Lowered, ModelError, Status, Var};

/// What the wrapper does to the Clarabel answers.
#[derive(Clone, Copy)]
enum Inject {
    /// Every optimal answer becomes reduced-accuracy with its primal objective raised by the
    /// given amount; `bound` keeps the true (dual) value.
    Inflate(f64),
    /// A node whose relaxation point has column `col` above ½ is infeasible to reduced
    /// accuracy only (so no point with that item is ever seen).
    AlmostInfeasible(usize),
    /// Likewise, unbounded to reduced accuracy only.
    AlmostUnbounded(usize),
}

struct Injecting(Inject);

struct InjectingRelax {
    inner: Box<dyn Relaxation>,
    inject: Inject,
}

impl Relaxation for InjectingRelax {
    fn solve(&mut self, lo: &[f64], hi: &[f64]) -> RelaxResult {
        let fake = |status| RelaxResult {
            status,
            x: Vec::new(),
            objective: f64::NAN,
            bound: f64::NAN,
            almost: true,
            iterations: 1,
            reduced_costs: Vec::new(),
        };
        let mut r = self.inner.solve(lo, hi);
        let at_one = |c: usize, r: &RelaxResult| r.x.get(c).is_some_and(|&v| v > 0.5);
        match self.inject {
            Inject::AlmostInfeasible(c) if at_one(c, &r) => {
                return fake(RelaxStatus::AlmostInfeasible)
            }
            Inject::AlmostUnbounded(c) if at_one(c, &r) => {
                return fake(RelaxStatus::AlmostUnbounded)
            }
            _ => {}
        }
        if let (Inject::Inflate(d), RelaxStatus::Optimal) = (self.inject, &r.status) {
            r.bound = r.objective;
            r.objective += d;
            r.almost = true;
        }
        r
    }
    fn set_cutoff(&mut self, cutoff: f64) {
        self.inner.set_cutoff(cutoff);
    }
}

impl RelaxationFactory for Injecting {
    fn name(&self) -> &str {
        "injecting"
    }
    fn build(&self, lowered: &Lowered) -> Result<Box<dyn Relaxation>, SolveError> {
        Ok(Box::new(InjectingRelax {
            inner: ClarabelRelaxations::default().build(lowered)?,
            inject: self.0,
        }))
    }
}

const VALUE: [f64; 7] = [10.0, 13.0, 7.0, 8.0, 9.0, 4.0, 6.0];
const WEIGHT: [f64; 7] = [5.0, 7.0, 4.0, 4.0, 5.0, 2.0, 3.0];
const CAP: f64 = 15.0;

/// max Σ vᵢzᵢ s.t. Σ wᵢzᵢ ≤ 15, z binary.
fn knapsack() -> Result<(Model, Vec<Var>), ModelError> {
    let mut m = Model::new("knap7");
    let z = m.binary_vec("z", VALUE.len())?;
    let w: Vec<LinExpr> = z.iter().zip(WEIGHT).map(|(&v, a)| a * v).collect();
    m.add_constraint("cap", modeling::sum(w).leq(CAP))?;
    let v: Vec<LinExpr> = z.iter().zip(VALUE).map(|(&v, a)| a * v).collect();
    m.maximize(modeling::sum(v))?;
    Ok((m, z))
}

/// The best value by enumeration, optionally with item `skip` left out.
fn best(skip: Option<usize>) -> f64 {
    let n = VALUE.len();
    (0u32..1 << n)
        .filter(|mask| skip.is_none_or(|k| mask & (1 << k) == 0))
        .filter(|mask| {
            (0..n)
                .filter(|i| mask & (1 << i) != 0)
                .map(|i| WEIGHT[i])
                .sum::<f64>()
                <= CAP
        })
        .map(|mask| {
            (0..n)
                .filter(|i| mask & (1 << i) != 0)
                .map(|i| VALUE[i])
                .sum::<f64>()
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

fn run(inject: Inject, options: &Options) -> Result<Solution, Box<dyn std::error::Error>> {
    let (m, _) = knapsack()?;
    let s = BranchAndBound::with_relaxation(Box::new(Injecting(inject)))
        .with_settings(
            // Incumbents only from integral node relaxations: the injected nodes decide.
            BnbSettings::default()
                .presolve(false)
                .rounding(false)
                .repair(false)
                .diving(0, 0)
                .child_order(super::settings::ChildOrder::Down),
        )
        .solve(&m, options)?;
    if s.has_point() {
        assert!(m.check(&s, 1e-6).is_empty(), "incumbent violates the model");
    }
    Ok(s)
}

/// Guards two defects: node bounds were the *primal* objective of reduced-accuracy solves (here
/// inflated by 10 — the search pruned the optimum's subtree and returned a worse point), and a
/// MIP whose nodes were solved only to reduced accuracy still reported `Optimal`.
#[test]
fn reduced_accuracy_nodes_bound_by_the_dual_and_are_not_optimal() -> TestResult {
    let s = run(Inject::Inflate(10.0), &Options::default())?;
    let opt = best(None);
    assert!((s.objective - opt).abs() < 1e-6, "{} vs {opt}", s.objective);
    assert_eq!(s.status, Status::AlmostOptimal);
    assert!(
        s.best_bound >= opt - 1e-6,
        "bound {} below the optimum",
        s.best_bound
    );
    // Without injection the same search is exact.
    let (m, _) = knapsack()?;
    let exact = BranchAndBound::new().solve(&m, &Options::default())?;
    assert_eq!(exact.status, Status::Optimal);
    assert!((exact.objective - opt).abs() < 1e-6);
    Ok(())
}

/// The index of an item of every optimal packing whose exclusion costs value.
fn essential_item() -> usize {
    let opt = best(None);
    let k = (0..VALUE.len())
        .find(|&k| best(Some(k)) < opt - 0.5)
        .expect("some item is essential");
    assert!(best(Some(k)) < opt);
    k
}

/// Guards: `AlmostPrimalInfeasible` was a proof — B&B pruned on it and reported `Optimal` with
/// a suboptimal point. Now such nodes keep their parent's bound: the answer is `AlmostOptimal`
/// (optimal if those nodes really are infeasible) with an honest `best_bound` above the
/// incumbent.
#[test]
fn almost_infeasible_nodes_are_not_proofs() -> TestResult {
    let k = essential_item();
    let s = run(Inject::AlmostInfeasible(k), &Options::default())?;
    let without = best(Some(k));
    assert!(
        (s.objective - without).abs() < 1e-6,
        "{} vs {without}",
        s.objective
    );
    assert_eq!(s.status, Status::AlmostOptimal);
    // Maximisation: the bound covers the true optimum (which has z_k = 1), or is unknown (NaN:
    // the root itself was such a node).
    assert!(
        s.best_bound.is_nan() || s.best_bound >= best(None) - 1e-6,
        "bound {}",
        s.best_bound
    );
    assert!(s.gap().is_nan() || s.gap() > 1e-3);
    Ok(())
}

/// Guards: one `AlmostDualInfeasible` node made the whole problem `Unbounded` and dropped the
/// incumbent. Now the node is not a proof: the search goes on, keeps its incumbent, and ends
/// with `NumericalError` (the gap cannot be closed) and the honest bound.
#[test]
fn an_almost_unbounded_node_keeps_the_incumbent() -> TestResult {
    let k = essential_item();
    let s = run(Inject::AlmostUnbounded(k), &Options::default())?;
    assert_eq!(s.status, Status::NumericalError);
    assert!(s.has_point());
    assert!(
        (s.objective - best(Some(k))).abs() < 1e-6,
        "{}",
        s.objective
    );
    assert!(
        s.best_bound.is_nan() || s.best_bound >= best(None) - 1e-6,
        "bound {}",
        s.best_bound
    );
    Ok(())
}

/// Guards: a proven-unbounded relaxation without an incumbent was reported `Unbounded` even for
/// an integer-infeasible model (2x + 2y = 3 has no integer solution; w is free upwards).
#[test]
fn unbounded_relaxation_of_an_infeasible_mip_is_infeasible() -> TestResult {
    let mut m = Model::new("parity-unbounded");
    let x = m.integer("x", 0.0, 10.0)?;
    let y = m.integer("y", 0.0, 10.0)?;
    let w = m.continuous("w", 0.0, f64::INFINITY)?;
    m.add_constraint("odd", (2.0 * x + 2.0 * y).equals(3.0))?;
    m.maximize(LinExpr::from(w) + x)?;
    let s = BranchAndBound::new().solve(&m, &Options::default())?;
    assert_eq!(s.status, Status::Infeasible);
    assert!(!s.has_point());
    // The feasible variant is unbounded, with a feasible point attached.
    let mut m = Model::new("even-unbounded");
    let x = m.integer("x", 0.0, 10.0)?;
    let y = m.integer("y", 0.0, 10.0)?;
    let w = m.continuous("w", 0.0, f64::INFINITY)?;
    m.add_constraint("even", (2.0 * x + 2.0 * y).equals(4.0))?;
    m.maximize(LinExpr::from(w) + x)?;
    let s = BranchAndBound::new().solve(&m, &Options::default())?;
    assert_eq!(s.status, Status::Unbounded);
    assert!(s.has_point());
    assert!(m.check(&s, 1e-6).is_empty());
    Ok(())
}

type TestResult = Result<(), Box<dyn std::error::Error>>;

/// Guards a defect: nodes discarded because their bound was within the gap of the incumbent
/// left the reported bound, so a search that stopped at a point inside the gap reported the
/// point's value as its bound (gap 0) although a better point existed. With loose gaps the
/// search stops at worse points; the reported bound must still cover the enumerated optimum.
#[test]
fn nodes_pruned_within_the_gap_stay_in_the_bound() -> TestResult {
    let (m, _) = knapsack()?;
    let opt = best(None);
    let mut below = 0;
    for rel_gap in [0.02, 0.05, 0.1, 0.2, 0.3] {
        let options = Options {
            rel_gap,
            ..Options::default()
        };
        let settings = BnbSettings::default().presolve(false).diving(0, 0);
        for engine in [
            BranchAndBound::new().with_settings(settings.clone()),
            BranchAndBound::lp_nlp().with_settings(settings.clone()),
        ] {
            let s = engine.solve(&m, &options)?;
            assert_eq!(s.status, Status::Optimal, "gap {rel_gap}: {s:?}");
            assert!(
                s.best_bound >= opt - 1e-6,
                "gap {rel_gap}, {}: bound {} below the optimum {opt} (objective {})",
                engine.relaxation_name(),
                s.best_bound,
                s.objective
            );
            if s.objective < opt - 1e-6 {
                below += 1;
            }
        }
    }
    assert!(
        below > 0,
        "no search stopped inside the gap: the test shows nothing"
    );
    Ok(())
}

/// The cutoff closes the gap in floating point with its incumbent and with every better
/// incumbent above it (a relative tolerance shrinks as the incumbent improves; `inc − (inc − t)`
/// may round above `t`).
#[test]
fn the_cutoff_closes_the_gap_for_every_later_incumbent() {
    let gaps = [
        (1e-4, 1e-6),
        (0.3, 1e-6),
        (1e-9, 1e-9),
        (0.0, 0.5),
        (1e-4, 0.0),
    ];
    let values = [
        1.9493458680814824,
        -5.61719999886372,
        2817.4246715368654,
        -2817.4246715368654,
        1e-7,
        -1e-7,
        0.0,
        0.4,
        1e9,
        -1e9,
    ];
    for (rel_gap, abs_gap) in gaps {
        let options = Options {
            rel_gap,
            abs_gap,
            ..Options::default()
        };
        for inc in values {
            let c = super::search::pruning_cutoff(inc, &options);
            assert!(c <= inc, "{inc}, {rel_gap}/{abs_gap}: cutoff {c} above");
            for k in 0..=64 {
                let later = c + (inc - c) * f64::from(k) / 64.0;
                assert!(
                    modeling::gap_closed(later, c, &options),
                    "incumbent {later} (from {inc}), cutoff {c}, gaps {rel_gap}/{abs_gap}"
                );
            }
        }
    }
}

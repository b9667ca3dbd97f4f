//! Time limits hold: each engine gets a model that takes far longer than the limit and must
//! return within `limit · 1.05 + 0.5 s` (a generous margin for a machine shared by parallel
//! builds; the precise overruns, which the issue asks to be within 5 % + 50 ms, are measured by
//! the bench and tabulated in `BENCHMARKS.md`). The measured times are printed. Any point
//! returned must pass `Model::check`, the status must be `TimeLimit`, and the bound must be on
//! the right side of the incumbent.
//!
//! Models: `random::miqp(7080, 40, 80)` (80 binaries; branch-and-bound needs ≈ 36 s and outer
//! approximation more than 60 s for it without a limit) and a market-split MILP (4 equality
//! rows over 30 binaries with coefficients in 0..99, right-hand side half the row sum: hard for
//! LP-based branch and bound) for HiGHS and branch-and-bound.

use crate::problems;

use modeling::{Model, Options, Solver, Status};
use problems::random;
use std::time::Instant;

fn check_limited(engine: &dyn Solver, m: &Model, limit: f64) -> f64 {
    let o = Options::default().time_limit(limit);
    let t = Instant::now();
    let s = engine.solve(m, &o).expect("solves");
    let elapsed = t.elapsed().as_secs_f64();
    println!(
        "{} on {}: limit {limit:.2} s, returned after {elapsed:.3} s ({}), status {}",
        engine.name(),
        m.name(),
        if elapsed > limit {
            format!("+{:.0} ms", (elapsed - limit) * 1e3)
        } else {
            "within".to_string()
        },
        s.status
    );
    assert!(
        elapsed <= limit * 1.05 + 0.5,
        "{} on {}: {elapsed:.3} s against a {limit} s limit",
        engine.name(),
        m.name()
    );
    assert_eq!(s.status, Status::TimeLimit, "{}", engine.name());
    if s.has_point() {
        assert!(
            m.check(&s, 1e-6).is_empty(),
            "{}: point violates",
            engine.name()
        );
        if s.best_bound.is_finite() {
            assert!(
                s.best_bound <= s.objective + 1e-9,
                "{}: bound above",
                engine.name()
            );
        }
    }
    elapsed
}

#[test]
fn mixed_integer_engines_stop_at_the_time_limit() {
    let m = random::miqp(7_080, 40, 80).model(None).expect("miqp");
    check_limited(&solvers::BranchAndBound::new(), &m, 0.5);
    check_limited(&solvers::OuterApproximation::new(), &m, 0.5);
}

#[test]
fn highs_and_bnb_stop_at_the_time_limit_on_market_split() {
    let m = random::market_split(4, 30, 3).expect("market split");
    check_limited(&solvers::Highs::new(), &m, 0.5);
    check_limited(&solvers::BranchAndBound::new(), &m, 0.5);
}

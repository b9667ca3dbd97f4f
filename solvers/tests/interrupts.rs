//! The interrupt flag (`Options::interrupt`) and the portfolio that races engines with it.
//!
//! Every mixed-integer engine given a model that takes far longer than the test must stop
//! within 0.5 s of the flag being raised (a generous margin for a shared machine), with
//! `Interrupted`, a point that passes `Model::check` if it has one, and a bound on the right
//! side. The portfolio must answer what its members prove: the same optimum as its members on
//! small models, its first member alone on one thread, a failing member left behind, and an
//! honest merge at a time limit.

use crate::problems;

use modeling::{Interrupt, Model, Options, Solver, Status};
use problems::random;
use std::time::{Duration, Instant};

/// Solves `m` on `engine` with a flag raised after `after` seconds; returns the solution and
/// how long after the flag the solve returned.
fn interrupted(
    engine: &dyn Solver,
    m: &Model,
    options: Options,
    after: f64,
) -> (modeling::Solution, f64) {
    let flag = Interrupt::new();
    let o = options.interrupt(flag.clone());
    let raiser = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_secs_f64(after));
        flag.interrupt();
        Instant::now()
    });
    let s = engine.solve(m, &o).expect("solves");
    let done = Instant::now();
    let raised = raiser.join().expect("raiser");
    let late = done.saturating_duration_since(raised).as_secs_f64();
    println!(
        "{} on {}: returned {:.0} ms after the flag, status {}",
        engine.name(),
        m.name(),
        late * 1e3,
        s.status
    );
    (s, late)
}

fn assert_honest(name: &str, m: &Model, s: &modeling::Solution) {
    if s.has_point() {
        assert!(m.check(s, 1e-6).is_empty(), "{name}: point violates");
        if s.best_bound.is_finite() {
            assert!(s.best_bound <= s.objective + 1e-6, "{name}: bound above");
        }
    }
}

#[test]
fn mixed_integer_engines_stop_when_interrupted() {
    let m = random::miqp(7_080, 40, 80).model(None).expect("miqp");
    let engines: [Box<dyn Solver>; 3] = [
        Box::new(solvers::BranchAndBound::new()),
        Box::new(solvers::BranchAndBound::lp_nlp()),
        Box::new(solvers::OuterApproximation::new()),
    ];
    for e in &engines {
        let (s, late) = interrupted(e.as_ref(), &m, Options::default(), 0.3);
        assert_eq!(s.status, Status::Interrupted, "{}", e.name());
        assert!(late <= 0.5, "{}: {late:.3} s after the flag", e.name());
        assert_honest(e.name(), &m, &s);
    }
    let split = random::market_split(4, 30, 3).expect("market split");
    let (s, late) = interrupted(&solvers::Highs::new(), &split, Options::default(), 0.3);
    assert_eq!(s.status, Status::Interrupted);
    assert!(late <= 0.5, "highs: {late:.3} s after the flag");
    assert_honest("highs", &split, &s);
}

#[test]
fn the_portfolio_agrees_with_its_members() {
    let portfolio = solvers::Portfolio::mixed_integer();
    let lp_bnb = solvers::BranchAndBound::lp_nlp();
    for seed in 0..6 {
        let m = random::miqp(9_100 + seed, 6, 10).model(None).expect("miqp");
        let want = lp_bnb.solve(&m, &Options::default()).expect("lp-b&b");
        assert_eq!(want.status, Status::Optimal, "seed {seed}");
        // One thread: the first member alone, the same answer.
        let one = portfolio.solve(&m, &Options::default()).expect("portfolio");
        assert_eq!(one.backend, "lp-branch-and-bound");
        assert_eq!(one.values, want.values, "seed {seed}");
        // Two threads: whoever wins, an optimum within the gap.
        let two = portfolio
            .solve(&m, &Options::default().threads(2))
            .expect("portfolio");
        assert!(two.backend.starts_with("portfolio/"), "{}", two.backend);
        assert_eq!(two.status, Status::Optimal, "seed {seed}");
        let tol = modeling::gap_tolerance(want.objective, &Options::default()) + 1e-6;
        assert!(
            (two.objective - want.objective).abs() <= tol,
            "seed {seed}: {} vs {}",
            two.objective,
            want.objective
        );
        assert_honest("portfolio", &m, &two);
    }
}

#[test]
fn a_member_that_fails_leaves_the_race_to_the_others() {
    // Clarabel refuses an MIQP (Unsupported); outer approximation answers.
    let portfolio = solvers::Portfolio::new()
        .with("clarabel", || Box::new(solvers::Clarabel::new()))
        .with("outer-approximation", || {
            Box::new(solvers::OuterApproximation::new())
        });
    let m = random::miqp(9_200, 6, 10).model(None).expect("miqp");
    let s = portfolio
        .solve(&m, &Options::default().threads(2))
        .expect("the other member answers");
    assert_eq!(s.status, Status::Optimal);
    assert_eq!(s.backend, "portfolio/outer-approximation");
    // On one thread the portfolio is Clarabel alone, which refuses.
    assert!(portfolio.solve(&m, &Options::default()).is_err());
    // A member that panics is a failed member too.
    let portfolio = solvers::Portfolio::new()
        .with("panics", || Box::new(Panics))
        .with("outer-approximation", || {
            Box::new(solvers::OuterApproximation::new())
        });
    let s = portfolio
        .solve(&m, &Options::default().threads(2))
        .expect("the other member answers");
    assert_eq!(s.backend, "portfolio/outer-approximation");
}

/// A backend that panics (a bug in a member must not take the race down).
struct Panics;

impl Solver for Panics {
    fn name(&self) -> &str {
        "panics"
    }
    fn capabilities(&self) -> modeling::Capabilities {
        modeling::Capabilities::all()
    }
    fn solve(&self, _: &Model, _: &Options) -> Result<modeling::Solution, modeling::SolveError> {
        panic!("a deliberate panic in a test member")
    }
}

#[test]
fn a_portfolio_time_limit_or_interrupt_keeps_the_best_incumbent_and_bound() {
    let m = random::miqp(7_080, 40, 80).model(None).expect("miqp");
    let portfolio = solvers::Portfolio::mixed_integer();
    let limit = 0.5;
    let t = Instant::now();
    let s = portfolio
        .solve(&m, &Options::default().threads(2).time_limit(limit))
        .expect("portfolio");
    let elapsed = t.elapsed().as_secs_f64();
    println!(
        "portfolio: limit {limit} s, returned after {elapsed:.3} s, {}",
        s.status
    );
    assert!(elapsed <= limit * 1.05 + 0.5, "{elapsed:.3} s");
    assert_eq!(s.status, Status::TimeLimit);
    assert_honest("portfolio", &m, &s);
    let (s, late) = interrupted(&portfolio, &m, Options::default().threads(2), 0.3);
    assert_eq!(s.status, Status::Interrupted);
    assert!(late <= 0.5, "portfolio: {late:.3} s after the flag");
    assert_honest("portfolio", &m, &s);
}

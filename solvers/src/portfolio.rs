//! [`Portfolio`]: several engines race on one model, one thread each (a concurrent optimizer,
//! as Gurobi's or CPLEX's). Hand-written: the race is a few lines over `std::thread::scope`.
//!
//! With `Options::threads = k ≥ 2` the first `k` members start together, each with one thread
//! and a shared [`Interrupt`]. The first to end **conclusively** — any status that is not a
//! limit, a numerical error or `Other` (optimal, infeasible, unbounded, and their
//! reduced-accuracy forms) — wins: the flag is raised, the others stop at their next check
//! (branch-and-bound between nodes, outer approximation between iterations and inside its
//! HiGHS masters) and the winner's solution is returned, its `backend` prefixed
//! `portfolio/`. A member that fails (an error, such as a class it does not handle, or a
//! panic) leaves the race to the others.
//!
//! When nobody wins (every member stopped at the time limit, or by the caller's own
//! interrupt), the answers are merged, which is where members share: the best incumbent of
//! any member and the best bound of any member (each is valid for the model). A merged gap
//! that closes under the options is `Optimal`; otherwise the status is the stopping one
//! (`Interrupted` if the caller raised `Options::interrupt`).
//!
//! With one thread the portfolio is its first member alone (deterministic). With two or more
//! the answer depends on which member finishes first: both answers are optimal within the gap,
//! but they may differ, so tests and snapshots should use one thread.

use modeling::{
    gap_closed, Capabilities, Interrupt, Model, ObjectiveSense, Options, Solution, SolveError,
    Solver, Status,
};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Builds one member engine (engines are built on their own thread: not every engine is
/// `Sync`).
pub type MemberFactory = Box<dyn Fn() -> Box<dyn Solver> + Send + Sync>;

/// Name of the portfolio backend.
pub const NAME: &str = "portfolio";

/// How often the race looks at the caller's interrupt flag while it waits.
const POLL: Duration = Duration::from_millis(5);

/// Engines racing on one model (module docs).
pub struct Portfolio {
    members: Vec<(String, MemberFactory)>,
}

impl Portfolio {
    /// An empty portfolio; add members with [`Portfolio::with`].
    pub fn new() -> Self {
        Portfolio {
            members: Vec::new(),
        }
    }

    /// Adds member `name` built by `make` (raced in the order added).
    pub fn with(
        mut self,
        name: impl Into<String>,
        make: impl Fn() -> Box<dyn Solver> + Send + Sync + 'static,
    ) -> Self {
        self.members.push((name.into(), Box::new(make)));
        self
    }

    /// The mixed-integer portfolio: LP/NLP-based branch-and-bound (fastest measured on rough
    /// terrain, first: the one-thread choice) and outer approximation (fastest on the
    /// many-region grids).
    pub fn mixed_integer() -> Self {
        Portfolio::new()
            .with(crate::bnb::LP_NLP_NAME, || {
                Box::new(crate::bnb::BranchAndBound::lp_nlp())
            })
            .with(crate::oa::NAME, || {
                Box::new(crate::oa::OuterApproximation::new())
            })
    }

    /// The members' names, in race order.
    pub fn member_names(&self) -> Vec<&str> {
        self.members.iter().map(|(n, _)| n.as_str()).collect()
    }
}

impl Default for Portfolio {
    fn default() -> Self {
        Self::mixed_integer()
    }
}

impl std::fmt::Debug for Portfolio {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Portfolio")
            .field("members", &self.member_names())
            .finish()
    }
}

/// True for an answer that ends the race.
fn conclusive(r: &Result<Solution, SolveError>) -> bool {
    match r {
        Ok(s) => {
            !s.status.is_limit() && !matches!(s.status, Status::NumericalError | Status::Other)
        }
        Err(_) => false,
    }
}

impl Solver for Portfolio {
    fn name(&self) -> &str {
        NAME
    }

    /// Every class some member accepts.
    fn capabilities(&self) -> Capabilities {
        let mut classes = Vec::new();
        for (_, make) in &self.members {
            for c in make().capabilities().classes {
                if !classes.contains(&c) {
                    classes.push(c);
                }
            }
        }
        Capabilities { classes }
    }

    fn solve(&self, model: &Model, options: &Options) -> Result<Solution, SolveError> {
        options.validate()?;
        let Some((_, first)) = self.members.first() else {
            return Err(SolveError::Backend {
                backend: NAME.into(),
                message: "the portfolio has no members".into(),
            });
        };
        let k = options.threads.min(self.members.len());
        if k <= 1 {
            return first().solve(model, options);
        }
        let start = Instant::now();
        let flag = Interrupt::new();
        let member_options = Options {
            threads: 1,
            interrupt: Some(flag.clone()),
            ..options.clone()
        };
        let mut results: Vec<(usize, Result<Solution, SolveError>)> = Vec::new();
        let mut winner = None;
        std::thread::scope(|scope| {
            let (tx, rx) = mpsc::channel();
            for (i, (_, make)) in self.members[..k].iter().enumerate() {
                let tx = tx.clone();
                let opts = member_options.clone();
                scope.spawn(move || {
                    // A member that panics is a failed member, not a failed race.
                    let run = std::panic::AssertUnwindSafe(|| make().solve(model, &opts));
                    let r = std::panic::catch_unwind(run).unwrap_or_else(|_| {
                        Err(SolveError::Backend {
                            backend: NAME.into(),
                            message: "a portfolio member panicked".into(),
                        })
                    });
                    // The receiver outlives every member (the scope joins them first).
                    let _ = tx.send((i, r));
                });
            }
            drop(tx);
            loop {
                match rx.recv_timeout(POLL) {
                    Ok((i, r)) => {
                        if winner.is_none() && conclusive(&r) {
                            winner = Some(results.len());
                            flag.interrupt();
                        }
                        results.push((i, r));
                    }
                    Err(mpsc::RecvTimeoutError::Timeout) => {
                        if options.interrupted() {
                            flag.interrupt();
                        }
                    }
                    Err(mpsc::RecvTimeoutError::Disconnected) => break,
                }
            }
        });
        let maximize = model.objective().sense == ObjectiveSense::Maximize;
        let mut sol = match winner {
            Some(w) => results.swap_remove(w).1?,
            None => merge(results, maximize, options)?,
        };
        sol.backend = format!("{NAME}/{}", sol.backend);
        sol.stats.seconds = start.elapsed().as_secs_f64();
        Ok(sol)
    }
}

/// No member ended conclusively: the best incumbent, the best bound, and the status they
/// earn together (module docs). Every member failing returns the first member's error.
fn merge(
    mut results: Vec<(usize, Result<Solution, SolveError>)>,
    maximize: bool,
    options: &Options,
) -> Result<Solution, SolveError> {
    results.sort_by_key(|(i, _)| *i);
    let mut first_error = None;
    let mut answers = Vec::new();
    for (_, r) in results {
        match r {
            Ok(s) => answers.push(s),
            Err(e) => {
                first_error.get_or_insert(e);
            }
        }
    }
    // Minimisation form: lower is better for the incumbent, higher for the bound.
    let sign = if maximize { -1.0 } else { 1.0 };
    let best_bound = answers
        .iter()
        .map(|s| sign * s.best_bound)
        .filter(|b| !b.is_nan())
        .fold(f64::NEG_INFINITY, f64::max);
    let pick = answers
        .iter()
        .enumerate()
        .filter(|(_, s)| s.has_point())
        .min_by(|a, b| (sign * a.1.objective).total_cmp(&(sign * b.1.objective)))
        .map(|(i, _)| i)
        .or((!answers.is_empty()).then_some(0));
    let Some(i) = pick else {
        return Err(first_error.unwrap_or_else(|| SolveError::Backend {
            backend: NAME.into(),
            message: "no member returned".into(),
        }));
    };
    let mut sol = answers.swap_remove(i);
    if best_bound.is_finite() {
        sol.best_bound = sign * best_bound;
    }
    if options.interrupted() {
        sol.status = Status::Interrupted;
    }
    if sol.has_point() && gap_closed(sign * sol.objective, best_bound, options) {
        sol.status = Status::Optimal;
    }
    Ok(sol)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn answer(status: Status, objective: f64, bound: f64, backend: &str) -> Solution {
        Solution {
            status,
            values: if objective.is_nan() {
                vec![]
            } else {
                vec![objective]
            },
            objective,
            best_bound: bound,
            stats: Default::default(),
            backend: backend.into(),
        }
    }

    #[test]
    fn a_merge_keeps_the_best_incumbent_and_the_best_bound() {
        let o = Options::default();
        // Minimisation: the lower incumbent, the higher bound.
        let got = merge(
            vec![
                (1, Ok(answer(Status::TimeLimit, 12.0, 9.0, "b"))),
                (0, Ok(answer(Status::TimeLimit, 10.0, 5.0, "a"))),
            ],
            false,
            &o,
        );
        let s = got.unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            (s.objective, s.best_bound, s.status),
            (10.0, 9.0, Status::TimeLimit)
        );
        assert_eq!(s.backend, "a");
        // Maximisation: the higher incumbent, the lower bound; a closed gap is optimal.
        let got = merge(
            vec![
                (0, Ok(answer(Status::TimeLimit, 10.0, 10.0005, "a"))),
                (1, Ok(answer(Status::TimeLimit, 9.0, 14.0, "b"))),
            ],
            true,
            &o,
        );
        let s = got.unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            (s.objective, s.best_bound, s.status),
            (10.0, 10.0005, Status::Optimal)
        );
        // No point anywhere: a member's status with the best bound; all failing: the first
        // member's error.
        let got = merge(
            vec![
                (0, Ok(answer(Status::TimeLimit, f64::NAN, 3.0, "a"))),
                (1, Ok(answer(Status::TimeLimit, f64::NAN, 4.0, "b"))),
            ],
            false,
            &o,
        );
        let s = got.unwrap_or_else(|e| panic!("{e}"));
        assert!(!s.has_point());
        assert_eq!(s.best_bound, 4.0);
        let e = |m: &str| SolveError::Backend {
            backend: m.into(),
            message: m.into(),
        };
        let got = merge(vec![(1, Err(e("second"))), (0, Err(e("first")))], false, &o);
        assert_eq!(got.map(|_| ()), Err(e("first")));
    }
}

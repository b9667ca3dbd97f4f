//! The backend contract: [`Solver`], its [`Options`], and the [`Solution`] it returns.
//!
//! A backend is anything that turns a [`Model`] into a [`Solution`]; swapping one for another is
//! one line because callers hold a `&dyn Solver`. Capabilities are answered per problem class.

use crate::algebra::variable::Var;
use crate::error::ModelError;
use crate::model::{Model, ProblemClass};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;
use thiserror::Error;

/// A flag another thread raises to stop a running solve ([`Options::interrupt`]), like
/// Gurobi's `terminate` or HiGHS's user interrupt. Clones share the flag; two handles are equal
/// when they are the same flag.
#[derive(Clone, Debug, Default)]
pub struct Interrupt(Arc<AtomicBool>);

impl Interrupt {
    /// A fresh, lowered flag.
    pub fn new() -> Self {
        Self::default()
    }
    /// Raises the flag: every solve holding it stops soon after.
    pub fn interrupt(&self) {
        self.0.store(true, Ordering::Relaxed);
    }
    /// True once the flag was raised.
    pub fn is_interrupted(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

impl PartialEq for Interrupt {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// Settings every backend accepts. Each field documents its default ([`Options::default`]);
/// [`Options::validate`] checks them once, at the start of a solve.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Wall-clock limit. Default: none.
    pub time_limit: Option<Duration>,
    /// Relative optimality gap for mixed-integer solves (finite, ≥ 0). Default `1e-4`.
    pub rel_gap: f64,
    /// Absolute optimality gap for mixed-integer solves (finite, ≥ 0). Default `1e-6`.
    pub abs_gap: f64,
    /// Threads (≥ 1). Default `1`. HiGHS (and outer approximation's HiGHS masters) gets them as
    /// its `threads` option; our branch-and-bound solves strong-branching probes on up to this
    /// many threads (at most two per strong-branching candidate) and stays deterministic;
    /// Clarabel solves always run on one.
    pub threads: usize,
    /// Print solver progress. Default `false`.
    pub verbose: bool,
    /// Limit on branch-and-bound nodes (our branch-and-bound, HiGHS's MIP search); a solve it
    /// stops ends with [`Status::NodeLimit`]. Default: none.
    pub node_limit: Option<u64>,
    /// Limit on the iterations of an iterative engine: outer-approximation master iterations
    /// (unset: `OaSettings::iteration_limit`, 500); a solve it stops ends with
    /// [`Status::IterationLimit`]. Ignored by the other backends. Default: none.
    pub iteration_limit: Option<u64>,
    /// Random seed. Default `0` (deterministic).
    pub seed: u64,
    /// Solve the continuous relaxation (integrality dropped) instead of refusing integers.
    /// Default `false`.
    pub relax_integrality: bool,
    /// Stops the solve once raised ([`Interrupt::interrupt`], from another thread): it ends as
    /// at a limit, with [`Status::Interrupted`], its incumbent and its honest bound. Honoured
    /// by branch-and-bound (between nodes), outer approximation (between iterations and inside
    /// its HiGHS masters) and HiGHS (its interrupt callback); a continuous Clarabel solve runs
    /// to its end. Default: none.
    pub interrupt: Option<Interrupt>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            time_limit: None,
            rel_gap: 1e-4,
            abs_gap: 1e-6,
            threads: 1,
            verbose: false,
            node_limit: None,
            iteration_limit: None,
            seed: 0,
            relax_integrality: false,
            interrupt: None,
        }
    }
}

impl Options {
    /// Checks every field against its documented range: `rel_gap` and `abs_gap` finite and
    /// ≥ 0, `threads` ≥ 1. The error names the field.
    pub fn validate(&self) -> Result<(), SolveError> {
        let gap = |g: f64| g.is_finite() && g >= 0.0;
        let expected = "a finite number ≥ 0";
        SolveError::check_setting(
            gap(self.rel_gap),
            "options",
            "rel_gap",
            self.rel_gap,
            expected,
        )?;
        SolveError::check_setting(
            gap(self.abs_gap),
            "options",
            "abs_gap",
            self.abs_gap,
            expected,
        )?;
        SolveError::check_setting(self.threads >= 1, "options", "threads", self.threads, "≥ 1")
    }
    /// Sets the time limit in seconds.
    /// `+∞` (or anything too large for a `Duration`) means no limit; NaN and negative values
    /// are treated as 0 (stop at once) — callers that take user input should reject them first.
    pub fn time_limit(mut self, seconds: f64) -> Self {
        self.time_limit = if seconds.is_nan() {
            Some(Duration::ZERO)
        } else {
            Duration::try_from_secs_f64(seconds.max(0.0)).ok()
        };
        self
    }
    /// Sets the relative gap.
    pub fn rel_gap(mut self, g: f64) -> Self {
        self.rel_gap = g;
        self
    }
    /// Sets the absolute gap.
    pub fn abs_gap(mut self, g: f64) -> Self {
        self.abs_gap = g;
        self
    }
    /// Sets the thread count.
    pub fn threads(mut self, n: usize) -> Self {
        self.threads = n.max(1);
        self
    }
    /// Turns progress output on or off.
    pub fn verbose(mut self, v: bool) -> Self {
        self.verbose = v;
        self
    }
    /// Sets the node limit.
    pub fn node_limit(mut self, n: u64) -> Self {
        self.node_limit = Some(n);
        self
    }
    /// Sets the iteration limit (outer-approximation master iterations).
    pub fn iteration_limit(mut self, n: u64) -> Self {
        self.iteration_limit = Some(n);
        self
    }
    /// Sets the interrupt flag.
    pub fn interrupt(mut self, flag: Interrupt) -> Self {
        self.interrupt = Some(flag);
        self
    }
    /// True once the interrupt flag (if any) was raised.
    pub fn interrupted(&self) -> bool {
        self.interrupt
            .as_ref()
            .is_some_and(Interrupt::is_interrupted)
    }
    /// Asks for the continuous relaxation.
    pub fn relax_integrality(mut self, r: bool) -> Self {
        self.relax_integrality = r;
        self
    }
}

/// How a solve ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    /// Proven optimal (for mixed-integer problems: the gap is closed under [`gap_closed`]).
    Optimal,
    /// Optimal to reduced accuracy (Clarabel's `AlmostSolved`, or a mixed-integer search whose
    /// proof rests on reduced-accuracy solves); the point is usable but not certified, and
    /// `best_bound` is what was proven.
    AlmostOptimal,
    /// Proven infeasible.
    Infeasible,
    /// Proven unbounded.
    Unbounded,
    /// Infeasible or unbounded, not told apart.
    InfeasibleOrUnbounded,
    /// Infeasible to reduced accuracy only (Clarabel's `AlmostPrimalInfeasible`, or a search
    /// whose only unexplored parts were such nodes): probably infeasible, not certified.
    AlmostInfeasible,
    /// Stopped by the time limit (a solution is present if an incumbent was found).
    TimeLimit,
    /// Stopped by a node limit ([`Options::node_limit`] on branch-and-bound nodes; for HiGHS
    /// also its leaf or improving-solution limit, `kSolutionLimit`).
    NodeLimit,
    /// Stopped by an iteration limit: interior-point or simplex iterations (Clarabel's
    /// `MaxIterations`, HiGHS's `kIterationLimit`) or outer-approximation master iterations.
    IterationLimit,
    /// Stopped by the interrupt flag ([`Options::interrupt`]); like a limit, the solution
    /// carries the incumbent if one was found, and the honest bound.
    Interrupted,
    /// Stopped for numerical reasons.
    NumericalError,
    /// Anything else the backend reported.
    Other,
}

impl Status {
    /// Lower-case name used in plan files (`optimal`, `time-limit`, …).
    pub fn name(self) -> &'static str {
        match self {
            Status::Optimal => "optimal",
            Status::AlmostOptimal => "almost-optimal",
            Status::Infeasible => "infeasible",
            Status::Unbounded => "unbounded",
            Status::InfeasibleOrUnbounded => "infeasible-or-unbounded",
            Status::AlmostInfeasible => "almost-infeasible",
            Status::TimeLimit => "time-limit",
            Status::NodeLimit => "node-limit",
            Status::IterationLimit => "iteration-limit",
            Status::Interrupted => "interrupted",
            Status::NumericalError => "numerical-error",
            Status::Other => "other",
        }
    }
}

impl Status {
    /// True when a limit (time, nodes, iterations) or the interrupt flag stopped the solve: the
    /// solution carries the incumbent if one was found, and the honest bound.
    pub fn is_limit(self) -> bool {
        matches!(
            self,
            Status::TimeLimit | Status::NodeLimit | Status::IterationLimit | Status::Interrupted
        )
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Statistics of a solve. Fields a backend does not track stay at their defaults.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    /// Wall-clock seconds.
    pub seconds: f64,
    /// Branch-and-bound nodes.
    pub nodes: u64,
    /// Relaxations (or subproblems) solved.
    pub relaxations: u64,
    /// Simplex or interior-point iterations summed over every continuous solve the backend
    /// counted (HiGHS, Clarabel, good_lp, branch-and-bound relaxations; 0 for outer
    /// approximation, which does not track them).
    pub solver_iterations: u64,
    /// Outer-approximation master iterations (master MILP solves); 0 for the other backends.
    pub master_iterations: u64,
    /// Root relaxation bound before presolve.
    pub root_bound: Option<f64>,
    /// Root relaxation bound after presolve.
    pub root_bound_presolved: Option<f64>,
    /// Cuts added (outer approximation).
    pub cuts: u64,
}

/// The answer of a backend.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// How the solve ended.
    pub status: Status,
    /// Primal values by variable index (empty when no point is available).
    pub values: Vec<f64>,
    /// Objective value of `values` in the model's sense (NaN when no point).
    pub objective: f64,
    /// Best proven bound (in the model's sense); equals `objective` for continuous optima.
    pub best_bound: f64,
    /// Statistics.
    pub stats: Stats,
    /// Which backend produced it.
    pub backend: String,
}

impl Solution {
    /// A solution without a point (infeasible, unbounded, limit without incumbent).
    pub fn without_point(status: Status, backend: &str) -> Self {
        Solution {
            status,
            values: Vec::new(),
            objective: f64::NAN,
            best_bound: f64::NAN,
            stats: Stats::default(),
            backend: backend.to_string(),
        }
    }
    /// True when a primal point is present.
    pub fn has_point(&self) -> bool {
        !self.values.is_empty()
    }
    /// The value of `v` (NaN when no point or out of range).
    pub fn value(&self, v: Var) -> f64 {
        self.values.get(v.index()).copied().unwrap_or(f64::NAN)
    }
    /// Values of several variables.
    pub fn values_of(&self, vars: &[Var]) -> Vec<f64> {
        vars.iter().map(|&v| self.value(v)).collect()
    }
    /// Relative gap [`relative_gap`]`(objective, best_bound)` (NaN if either is missing).
    pub fn gap(&self) -> f64 {
        relative_gap(self.objective, self.best_bound)
    }
}

/// **The** relative optimality gap of the workspace: `|ub − lb| / max(1, |ub|)` for an
/// incumbent value `ub` and a proven bound `lb` (both in the same sense). NaN if either is NaN;
/// `+∞` if exactly one is infinite. Every engine (branch-and-bound, outer approximation, the
/// HiGHS backend's check of HiGHS's answer) and [`Solution::gap`] use it, together with
/// [`gap_closed`].
pub fn relative_gap(ub: f64, lb: f64) -> f64 {
    if ub == lb {
        return 0.0;
    }
    (ub - lb).abs() / ub.abs().max(1.0)
}

/// The largest `|ub − lb|` that counts as closed at incumbent value `ub`:
/// `max(abs_gap, rel_gap · max(1, |ub|))` (negative gaps count as 0).
pub fn gap_tolerance(ub: f64, options: &Options) -> f64 {
    options
        .abs_gap
        .max(options.rel_gap * ub.abs().max(1.0))
        .max(0.0)
}

/// True when the gap between incumbent `ub` and bound `lb` is closed under `options`:
/// `|ub − lb| ≤ abs_gap` or [`relative_gap`]`(ub, lb) ≤ rel_gap`, i.e.
/// `|ub − lb| ≤ `[`gap_tolerance`]`(ub)`. False when either value is not finite.
pub fn gap_closed(ub: f64, lb: f64, options: &Options) -> bool {
    ub.is_finite() && lb.is_finite() && (ub - lb).abs() <= gap_tolerance(ub, options)
}

#[cfg(test)]
mod gap_tests {
    use super::*;

    #[test]
    fn each_limit_has_its_own_status() {
        assert_eq!(Status::NodeLimit.name(), "node-limit");
        assert_eq!(Status::IterationLimit.name(), "iteration-limit");
        assert!(Status::TimeLimit.is_limit() && Status::IterationLimit.is_limit());
        assert!(!Status::Optimal.is_limit());
    }

    #[test]
    fn validate_names_the_field() {
        assert_eq!(Options::default().validate(), Ok(()));
        let e = Options::default().rel_gap(f64::NAN).validate().unwrap_err();
        assert_eq!(
            e.to_string(),
            "options: invalid setting `rel_gap`: NaN is not a finite number ≥ 0"
        );
        let o = Options {
            threads: 0,
            ..Options::default()
        };
        assert!(o.validate().unwrap_err().to_string().contains("`threads`"));
    }

    #[test]
    fn one_definition_of_the_gap() {
        let o = Options::default().rel_gap(0.1).abs_gap(0.0);
        // |ub| < 1: the denominator is 1.
        assert_eq!(relative_gap(0.05, -0.04), 0.09);
        assert!(gap_closed(0.05, -0.04, &o));
        assert!(!gap_closed(0.05, -0.06, &o));
        // |ub| > 1: relative to |ub|.
        assert!((relative_gap(-20.0, -21.5) - 0.075).abs() < 1e-15);
        assert!(gap_closed(-20.0, -21.5, &o));
        assert!(!gap_closed(-20.0, -22.5, &o));
        // abs_gap alone closes it.
        assert!(gap_closed(
            100.0,
            50.0,
            &Options::default().rel_gap(0.0).abs_gap(60.0)
        ));
        assert!(!gap_closed(f64::INFINITY, 0.0, &o));
        assert!(!gap_closed(1.0, f64::NAN, &o));
        assert!(relative_gap(1.0, f64::NAN).is_nan());
        let s = Solution {
            status: Status::Optimal,
            values: vec![],
            objective: 0.5,
            best_bound: 0.25,
            stats: Stats::default(),
            backend: String::new(),
        };
        assert_eq!(s.gap(), 0.25);
    }
}

/// What a backend can solve.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Capabilities {
    /// The classes it accepts.
    pub classes: Vec<ProblemClass>,
}

impl Capabilities {
    /// Every problem class (the mixed-integer engines, which solve continuous models at the root).
    pub fn all() -> Self {
        use ProblemClass::*;
        Capabilities {
            classes: vec![Lp, Milp, Qp, Miqp, Socp, Misocp],
        }
    }
    /// True if `class` is accepted.
    pub fn supports(&self, class: ProblemClass) -> bool {
        self.classes.contains(&class)
    }
}

/// Why a solve could not even start or finish (an infeasible model is a [`Status`], not an error).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SolveError {
    /// The backend does not handle this problem class.
    #[error("{backend} cannot solve {class} problems{hint}")]
    Unsupported {
        /// Backend name.
        backend: String,
        /// The model's class.
        class: ProblemClass,
        /// Alternatives, e.g. ": use BranchAndBound or OuterApproximation".
        hint: String,
    },
    /// The model could not be lowered.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The backend failed.
    #[error("{backend}: {message}")]
    Backend {
        /// Backend name.
        backend: String,
        /// What it said.
        message: String,
    },
    /// A setting is out of its valid range (found by a `validate()` before the solve starts).
    #[error("{owner}: invalid setting `{field}`: {message}")]
    InvalidSetting {
        /// Whose setting: `options`, or the settings type (`BnbSettings`, `OaSettings`, …).
        owner: String,
        /// The field.
        field: String,
        /// What is wrong, with the valid range.
        message: String,
    },
}

impl SolveError {
    /// [`SolveError::InvalidSetting`] unless `ok`: `value` of `owner`'s `field` must satisfy
    /// `expected` (e.g. "a finite number ≥ 0").
    pub fn check_setting(
        ok: bool,
        owner: &str,
        field: &str,
        value: impl std::fmt::Display,
        expected: &str,
    ) -> Result<(), SolveError> {
        if ok {
            Ok(())
        } else {
            Err(SolveError::InvalidSetting {
                owner: owner.to_string(),
                field: field.to_string(),
                message: format!("{value} is not {expected}"),
            })
        }
    }
}

/// A backend: answers a capability query and turns a model into a solution.
pub trait Solver {
    /// Display name (`highs`, `clarabel`, `branch-and-bound`, …).
    fn name(&self) -> &str;
    /// The problem classes it solves.
    fn capabilities(&self) -> Capabilities;
    /// Solves `model`.
    fn solve(&self, model: &Model, options: &Options) -> Result<Solution, SolveError>;
    /// A session of this backend that keeps what it built for one model (presolve, the
    /// relaxation's factorisation structure) for the next model of the same structure, or
    /// `None` (the default) when the backend keeps nothing; [`Session::open`] wraps either.
    fn session(&self) -> Option<Box<dyn SolveSession + '_>> {
        None
    }
}

/// A sequence of solves through one backend that may keep state from one solve to the next.
///
/// For callers that solve many models of one structure — a replanning loop changes bounds,
/// right-hand sides and the objective, not the sparsity — a session lets the backend keep what
/// depends only on the structure. Every answer is that of [`Solver::solve`] on the same model up
/// to the solver's tolerances; a model of another structure just costs a rebuild.
pub trait SolveSession {
    /// Solves `model`, reusing the state of earlier solves where the structure allows.
    fn solve(&mut self, model: &Model, options: &Options) -> Result<Solution, SolveError>;
    /// How many solves so far reused the kept state (statistics).
    fn reuses(&self) -> u64;
}

/// A session on any backend: the backend's own [`Solver::session`] when it has one, else
/// independent [`Solver::solve`] calls.
pub struct Session<'s> {
    solver: &'s dyn Solver,
    kept: Option<Box<dyn SolveSession + 's>>,
}

impl<'s> Session<'s> {
    /// Opens a session on `solver`.
    pub fn open(solver: &'s dyn Solver) -> Self {
        Session {
            solver,
            kept: solver.session(),
        }
    }
    /// Solves `model` (see [`SolveSession::solve`]).
    pub fn solve(&mut self, model: &Model, options: &Options) -> Result<Solution, SolveError> {
        match self.kept.as_mut() {
            Some(s) => s.solve(model, options),
            None => self.solver.solve(model, options),
        }
    }
    /// How many solves reused kept state (0 for a backend without sessions).
    pub fn reuses(&self) -> u64 {
        self.kept.as_ref().map_or(0, |s| s.reuses())
    }
    /// The backend.
    pub fn solver(&self) -> &'s dyn Solver {
        self.solver
    }
}

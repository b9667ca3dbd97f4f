//! [`OuterApproximation`]: a multi-tree outer-approximation engine for MIQP and MISOCP (and MILP,
//! which is one master solve), on a HiGHS MILP master with Clarabel subproblems.
//!
//! For `min cᵀx + ½xᵀQx` over linear rows, bounds, integrality and cones `‖e(x)‖ ≤ t(x)`:
//!
//! 1. [`presolve`](crate::presolve::presolve) tightens bounds and big-M rows (same variables).
//! 2. The continuous relaxation is solved on Clarabel (before and after presolve: the root
//!    bounds of the statistics); its optimum `x_r` is where the first cuts are taken, which by
//!    the KKT conditions makes the first master bounded with the relaxation's value.
//! 2. (b) The model's start values ([`Model::set_start`]): the start point is offered as the
//!    first incumbent (integers rounded), else its integer assignment's `NLP(ŷ)` is solved and
//!    that solution offered; the cuts at an accepted point go to the first master.
//! 3. The **master** (HiGHS MILP) replaces each square `wₖ(lₖ·x)²` of the factorised objective by
//!    an epigraph column `ηₖ` and each cone by its cuts (see `nonlinear.rs`):
//!    `min cᵀx + Σηₖ` s.t. the linear rows and all cuts so far. Its dual bound is a valid lower
//!    bound `LB` (every cut is valid for the original problem).
//! 4. At the master's point `x̂` (integers `ŷ`): cuts violated at `x̂` are added (extended
//!    cutting planes); if `ŷ` is new, the **subproblem** `NLP(ŷ)` (integers fixed) is solved on
//!    Clarabel. A solution `x*` that passes [`Model::check`] in the original model is an
//!    incumbent (`UB`), and the cuts at `x*` make the master exact at `ŷ`. An infeasible
//!    `NLP(ŷ)` adds the cuts at the minimiser of the cone violation, and for pure-binary
//!    models the no-good cut `Σ_{ŷ=1}(1 − x) + Σ_{ŷ=0} x ≥ 1` — only for a *proven*
//!    infeasibility: an `AlmostPrimalInfeasible` subproblem gets the (valid) cone cuts but no
//!    no-good, so `ŷ` is never excluded on a reduced-accuracy answer.
//! 5. Repeat until the gap is closed ([`modeling::gap_closed`]: `UB − LB ≤ max(abs_gap,
//!    rel_gap·max(1, |UB|))`). Cuts are appended to the loaded HiGHS model (`Highs_addRows`)
//!    and the master re-run with the incumbent offered.
//!
//! Honest endings: a loop that stalls (no violated cut, nothing new) is `Optimal` only with the
//! gap closed, `AlmostOptimal` within 100× the tolerance, else `NumericalError`; an unexpected
//! master status or a failed master run keeps the incumbent and ends with `NumericalError`
//! (without an incumbent it is an error naming the status); every answer carries the proven
//! `LB` as `best_bound`. The time limit is a deadline: HiGHS's interrupt callback stops the
//! master, Clarabel solves get the time left.
//!
//! Exact at convergence: `LB ≤ optimum ≤ UB`. If the master picks an already solved `ŷ` and no
//! cut is violated at `x̂`, then `x̂` is feasible within the cut tolerance and the master value
//! equals its objective, so the loop has converged up to that tolerance and stops.
//! Maximisation is handled through the negated (minimisation) objective of [`Lowered`].
//! Limits: `Options::iteration_limit` (else [`OaSettings::iteration_limit`]) caps master
//! iterations ([`Status::IterationLimit`]), the time limit gives [`Status::TimeLimit`]; both
//! return the best incumbent (`Options::node_limit` does not apply: the masters run to their
//! end). Statistics: `master_iterations` master solves, `solver_iterations` 0 (not tracked), `nodes` HiGHS nodes over all masters, `cuts`, `relaxations` Clarabel solves,
//! `root_bound` / `root_bound_presolved`, seconds.
//!
//! [`Lowered`]: modeling::Lowered
//! [`Status::IterationLimit`]: modeling::Status::IterationLimit
//! [`Status::TimeLimit`]: modeling::Status::TimeLimit

mod cut;
mod engine;
#[cfg(test)]
mod honesty_tests;
mod master;
mod nonlinear;
mod relaxation;
mod settings;
mod subproblem;
#[cfg(test)]
mod tests;

pub use relaxation::{OuterRelaxation, OuterRelaxations};
pub use settings::{OaSettings, NAME};

use crate::presolve::PresolveSettings;
use modeling::{Capabilities, Model, Options, Solution, SolveError, Solver};

/// The outer-approximation backend: MILP, MIQP, MISOCP; continuous models (LP, QP, SOCP) are
/// accepted too and solved by one Clarabel solve.
///
/// ```
/// use modeling::{Model, Options, Solver, Status, square};
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let mut m = Model::new("oa");
/// let x = m.continuous("x", -5.0, 5.0)?;
/// let z = m.binary("z")?;
/// m.minimize(square(x - 2.5) + square(x - 3.0 * z))?;
/// let s = solvers::OuterApproximation::default().solve(&m, &Options::default())?;
/// assert_eq!(s.status, Status::Optimal);
/// assert!((s.objective - 0.125).abs() < 1e-5); // z = 1, x = 2.75
/// # Ok(()) }
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct OuterApproximation {
    /// Engine settings.
    pub settings: OaSettings,
}

impl OuterApproximation {
    /// The engine with default settings.
    pub fn new() -> Self {
        Self::default()
    }
    /// The engine with `settings`.
    pub fn with_settings(settings: OaSettings) -> Self {
        OuterApproximation { settings }
    }
    /// Replaces the presolve settings.
    pub fn presolve(mut self, p: PresolveSettings) -> Self {
        self.settings.presolve = p;
        self
    }
}

impl Solver for OuterApproximation {
    fn name(&self) -> &str {
        NAME
    }

    fn capabilities(&self) -> Capabilities {
        crate::common::catalogue::OUTER_APPROXIMATION.capabilities()
    }

    fn solve(&self, model: &Model, options: &Options) -> Result<Solution, SolveError> {
        engine::run(model, options, &self.settings)
    }
}

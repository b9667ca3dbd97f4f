//! [`BranchAndBound`]: our branch-and-bound for MILP, MIQP and MISOCP (continuous models are
//! accepted too: the root is the answer), on continuous relaxations behind the
//! [`RelaxationFactory`] trait — Clarabel by default ([`ClarabelRelaxations`]), HiGHS
//! ([`HighsRelaxations`]), LP outer approximations on HiGHS ([`BranchAndBound::lp_nlp`], the
//! LP/NLP-based variant) or any other solver through [`BranchAndBound::with_relaxation`]. The
//! relaxations live beside their backends: `clarabel_backend/relaxation.rs`,
//! `highs/relaxation.rs` and `oa/relaxation.rs`.
//!
//! [`HighsRelaxations`]: crate::highs::HighsRelaxations
//!
//! The problem, in `Lowered`'s minimisation form (a maximisation is negated and restored at the
//! end):
//!
//! ```text
//! minimise cᵀx + ½xᵀQx + offset   s.t.  rows, cones,  l ≤ x ≤ u,  x_j ∈ ℤ (j ∈ I)
//! ```
//!
//! The relaxation drops `x_j ∈ ℤ`; a node is the relaxation with tighter bounds on some
//! `x_j, j ∈ I`. Pieces, one file each:
//!
//! - `settings.rs` — [`BnbSettings`] (builder, documented defaults), [`BranchingRule`],
//!   [`ChildOrder`].
//! - `tree.rs` — nodes as chains of bound changes; the open-node queue: depth-first plunging
//!   until the first incumbent, then best bound.
//! - `branching.rs` — most-fractional and pseudocost branching (most-fractional initialisation,
//!   reliability / strong branching optional).
//! - `heuristics.rs` — rounding (+ repair by re-solving with the integers fixed) and fractional
//!   diving.
//! - `presolve_adapter.rs` — the single call site of [`crate::presolve`] (root presolve, node
//!   propagation).
//! - `probe_pool.rs` — strong-branching probes on several threads (`Options::threads`).
//! - `reduced_cost.rs` — reduced-cost fixing from an LP relaxation's dual point.
//! - `search.rs` — the loop; `stats.rs` — counters and the progress log.
//!
//! [`BnbSession`] ([`Solver::session`]) solves a sequence of models of one structure, keeping
//! presolve and relaxations between them (`search::solve_kept`).
//!
//! The model's start values ([`Model::set_start`]) are tried before the root: the start point
//! is checked (integers rounded) and, when it fails, repaired by fixing its integers and solving
//! the continuous part; a point that passes is the first incumbent.
//!
//! Every incumbent is checked with [`Model::check_point`] in the original model (tolerance
//! `BnbSettings::check_tol`, 1e-6) after its integer values are rounded; a failing point is
//! repaired (integers fixed, continuous part re-solved) or rejected. Gaps, node and time limits
//! and verbosity come from [`Options`]; limits return the best incumbent with
//! `NodeLimit`/`TimeLimit` ([`Options::node_limit`], the deadline; or no point without one) and an honest `best_bound`. The search is
//! deterministic. With `Options::threads` = k > 1 and strong branching (the default
//! rule), it keeps k relaxations (at most two per strong-branching candidate) and solves the
//! probes k at a time on k threads (`probe_pool.rs`: two threads solve a candidate's down and up
//! child together); everything else runs on one thread. Which relaxation solves which probe
//! depends only on k. With two threads on Clarabel's relaxations the tested searches have the
//! trees and answers of one thread (measured, not guaranteed: see `probe_pool.rs`).

mod branching;
mod heuristics;
mod presolve_adapter;
mod probe_pool;
mod reduced_cost;
mod search;
mod settings;
mod stats;
mod tree;

#[cfg(test)]
mod honesty_tests;
#[cfg(test)]
mod tests;

pub use settings::{BnbSettings, BranchingRule, ChildOrder, DiveRule};

/// The name of [`BranchAndBound::lp_nlp`].
pub const LP_NLP_NAME: &str = "lp-branch-and-bound";

use crate::clarabel_backend::relaxation::ClarabelRelaxations;
use crate::relaxation::RelaxationFactory;
use modeling::{Capabilities, Model, Options, Solution, SolveError, SolveSession, Solver};

/// Branch-and-bound on continuous relaxations (name `branch-and-bound`).
///
/// ```
/// use modeling::{Model, Options, Solver, Status};
/// use solvers::BranchAndBound;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let mut m = Model::new("knap");
/// let x = m.binary_vec("x", 3)?;
/// m.add_constraint("cap", (3.0 * x[0] + 4.0 * x[1] + 5.0 * x[2]).leq(8.0))?;
/// m.maximize(4.0 * x[0] + 5.0 * x[1] + 7.0 * x[2])?;
/// let s = BranchAndBound::new().solve(&m, &Options::default())?;
/// assert_eq!(s.status, Status::Optimal);
/// assert!((s.objective - 11.0).abs() < 1e-6);
/// # Ok(()) }
/// ```
pub struct BranchAndBound {
    factory: Box<dyn RelaxationFactory>,
    settings: BnbSettings,
    /// What [`Solver::name`] and the solutions report.
    name: &'static str,
}

impl Default for BranchAndBound {
    fn default() -> Self {
        Self::new()
    }
}

impl std::fmt::Debug for BranchAndBound {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BranchAndBound")
            .field("relaxation", &self.factory.name())
            .field("settings", &self.settings)
            .finish()
    }
}

impl BranchAndBound {
    /// Branch-and-bound on Clarabel relaxations with default settings.
    pub fn new() -> Self {
        Self::with_relaxation(Box::new(ClarabelRelaxations::default()))
    }

    /// LP/NLP-based branch-and-bound (Quesada–Grossmann): nodes are warm-started HiGHS LPs over
    /// the outer-approximation cuts of the objective's squares and the cones, one cut pool for
    /// the whole tree, Clarabel only for the first solve and where the LP cannot be made exact
    /// ([`OuterRelaxations`](crate::OuterRelaxations)). Relaxation name `highs-outer`.
    /// It reports itself as `lp-branch-and-bound` ([`Solver::name`], `Solution::backend`).
    /// Its settings differ from the default in two places: no un-presolved root solve
    /// ([`BnbSettings::root_bound_before_presolve`] off), so `Stats::root_bound` is the
    /// presolved root's bound (the extra solve cost 4 % of the steps.json plans), and plunging
    /// ([`BnbSettings::plunge_quotient`] 0.03: the next node's LP starts from the last one's
    /// basis).
    pub fn lp_nlp() -> Self {
        let mut b = Self::with_relaxation(Box::new(crate::oa::OuterRelaxations::default()));
        b.name = LP_NLP_NAME;
        b.settings = BnbSettings::default()
            .root_bound_before_presolve(false)
            .plunge_quotient(0.03);
        b
    }

    /// Branch-and-bound on relaxations built by `factory` (e.g. HiGHS LP/QP relaxations).
    pub fn with_relaxation(factory: Box<dyn RelaxationFactory>) -> Self {
        BranchAndBound {
            factory,
            settings: BnbSettings::default(),
            name: search::NAME,
        }
    }

    /// Replaces the settings.
    pub fn with_settings(mut self, settings: BnbSettings) -> Self {
        self.settings = settings;
        self
    }

    /// The settings.
    pub fn settings(&self) -> &BnbSettings {
        &self.settings
    }

    /// Name of the relaxation solver.
    pub fn relaxation_name(&self) -> &str {
        self.factory.name()
    }
}

impl Solver for BranchAndBound {
    fn name(&self) -> &str {
        self.name
    }

    fn capabilities(&self) -> Capabilities {
        crate::common::catalogue::BRANCH_AND_BOUND.capabilities()
    }

    fn solve(&self, model: &Model, options: &Options) -> Result<Solution, SolveError> {
        let mut sol = search::solve(model, options, &self.settings, self.factory.as_ref())?;
        sol.backend = self.name.to_string();
        Ok(sol)
    }

    fn session(&self) -> Option<Box<dyn SolveSession + '_>> {
        Some(Box::new(BnbSession {
            bnb: self,
            kept: None,
            reuses: 0,
        }))
    }
}

/// A [`SolveSession`] of [`BranchAndBound`] ([`Solver::session`]): keeps the last model's
/// presolve and relaxation. A model with the same constraints (columns, bounds, rows, cones;
/// only the objective differs) skips presolve; a (presolved) model that lays out on the kept
/// relaxation's sparsity reloads it in place ([`crate::relaxation::Relaxation::reload`]: on
/// Clarabel the ordering, symbolic factorisation and equilibration are kept; other relaxations
/// are rebuilt). The search itself starts afresh: answers are those of [`Solver::solve`] up to
/// the relaxation's tolerances.
///
/// ```
/// use modeling::{Model, Options, Session, Status};
/// use solvers::BranchAndBound;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let bnb = BranchAndBound::new();
/// let mut session = Session::open(&bnb);
/// for target in [0.3, 1.7, 2.2] {
///     // The same constraints every time; only the objective moves.
///     let mut m = Model::new("sweep");
///     let x = m.continuous("x", -5.0, 5.0)?;
///     let k = m.integer("k", 0.0, 3.0)?;
///     m.add_constraint("link", (x - k).leq(0.5))?;
///     m.minimize(modeling::square(x - target) + 0.1 * k)?;
///     let s = session.solve(&m, &Options::default())?;
///     assert_eq!(s.status, Status::Optimal);
/// }
/// assert_eq!(session.reuses(), 2); // the second and third solves kept presolve and relaxation
/// # Ok(()) }
/// ```
pub struct BnbSession<'b> {
    bnb: &'b BranchAndBound,
    kept: Option<search::Kept>,
    reuses: u64,
}

impl SolveSession for BnbSession<'_> {
    fn solve(&mut self, model: &Model, options: &Options) -> Result<Solution, SolveError> {
        let (mut sol, reused) = search::solve_kept(
            model,
            options,
            &self.bnb.settings,
            self.bnb.factory.as_ref(),
            &mut self.kept,
        )?;
        self.reuses += u64::from(reused);
        sol.backend = self.bnb.name.to_string();
        Ok(sol)
    }

    fn reuses(&self) -> u64 {
        self.reuses
    }
}

//! # solvers — backends for the `modeling` DSL
//!
//! Every backend implements [`modeling::Solver`], so a caller swaps one for another in one line:
//!
//! | backend | classes | notes |
//! |---|---|---|
//! | [`Highs`] | LP, MILP, convex QP | HiGHS 1.16 through `highs-sys`; refuses MIQP and cones with `Unsupported` |
//! | [`Clarabel`] | LP, QP, SOCP | interior point; continuous only (or the relaxation on request) |
//! | [`BranchAndBound`] | MILP, MIQP, MISOCP (continuous classes: the root) | ours, on Clarabel (or HiGHS) relaxations |
//! | [`OuterApproximation`] | MILP, MIQP, MISOCP (continuous classes: one Clarabel solve) | ours: HiGHS MILP master + tangent / SOC cuts, Clarabel subproblems |
//! | [`GoodLp`] | LP, MILP | good_lp with the pure-Rust microlp solver: an independent check |
//! | [`Portfolio`] | what its members solve | engines racing on threads (`Options::threads` ≥ 2): LP/NLP branch-and-bound against outer approximation by default; the first conclusive answer wins |
//!
//! ## Statuses and the gap
//!
//! One gap definition for the whole workspace: [`modeling::relative_gap`]`(ub, lb) =
//! |ub − lb| / max(1, |ub|)`, and the gap is closed when `|ub − lb| ≤ max(abs_gap, rel_gap ·
//! max(1, |ub|))` ([`modeling::gap_closed`]). Branch-and-bound prunes and stops with it, outer
//! approximation stops with it, and the HiGHS backend checks HiGHS's answer against it.
//! Engines report what they proved, nothing more:
//!
//! | status | means |
//! |---|---|
//! | `Optimal` | an incumbent and a proven bound with the gap closed, every bound from an exact solve |
//! | `AlmostOptimal` | the gap is closed but some bound (or pruning) came from a reduced-accuracy solve, or it is closed only if almost-infeasible nodes are infeasible, or outer approximation stalled within 100× the tolerance, or HiGHS called a MIP optimal with the gap open |
//! | `Infeasible` / `Unbounded` | proven (for B&B, an unbounded relaxation without incumbent is settled by a feasibility solve) |
//! | `AlmostInfeasible` | infeasible to reduced accuracy only (Clarabel's `AlmostPrimalInfeasible`; B&B when only such nodes remained) |
//! | `InfeasibleOrUnbounded` | one of the two, not told apart |
//! | `TimeLimit` / `NodeLimit` / `IterationLimit` / `Interrupted` | a limit or the caller's interrupt flag (`Options::interrupt`) stopped the search (wall clock; branch-and-bound nodes; interior-point, simplex or outer-approximation master iterations); the incumbent (if any) and the honest bound are returned ([`modeling::Status::is_limit`]) |
//! | `NumericalError` | the gap could not be closed for numerical reasons (failed or almost-unbounded nodes, a stalled outer approximation, an unexpected master status); the incumbent and the honest bound are returned |
//!
//! `AlmostPrimalInfeasible` and `AlmostDualInfeasible` relaxations are never proofs: B&B keeps
//! such a node's parent bound in its global bound, and outer approximation derives no no-good
//! cut from an almost-infeasible subproblem. Node bounds are dual objectives (safe after a
//! reduced-accuracy solve). Time limits are deadlines on every solve: Clarabel gets the time
//! left as its `time_limit` (B&B nodes, strong-branching probes, repairs, dives; OA
//! subproblems), HiGHS is interrupted by a callback (`kHighsCallbackMipInterrupt` and the LP/QP
//! interrupt hooks, [`highs::HighsModel::set_deadline`]). HiGHS checks the callback between its
//! own steps, so a long root-node step can still run past the deadline (measured in
//! `BENCHMARKS.md`).
//!
//! [`presolve`] (bound tightening, big-M coefficient tightening, node propagation) is shared by
//! the two mixed-integer engines. [`relaxation`] is the interface between branch-and-bound and the
//! continuous solver it runs on; its implementations live beside their backends:
//! [`clarabel_backend::ClarabelRelaxations`], [`highs::HighsRelaxations`] and
//! [`oa::OuterRelaxations`] (LP/NLP-based branch-and-bound: HiGHS LPs over the
//! outer-approximation cuts, [`BranchAndBound::lp_nlp`]).
//!
//! ## Written once
//!
//! What every backend would otherwise repeat lives in the private module `common`:
//! `Unsupported` derived from [`modeling::Solver::capabilities`] (the hint names the backends
//! that do solve the class), the incumbent store and its one `offer` (checked in the original
//! model, finite objective, strictly better), the gap and termination policy (one status per
//! outcome and per limit) and the fixed-integer problem. Restoring a maximised objective is
//! [`modeling::restore_sense`]. Settings document their default on each field and are checked
//! once per solve by `validate()` ([`modeling::Options::validate`],
//! [`bnb::BnbSettings::validate`], [`oa::OaSettings::validate`], [`Clarabel::validate`]), which
//! names the field in [`modeling::SolveError::InvalidSetting`].
#![warn(missing_docs)]

pub mod bnb;
pub mod clarabel_backend;
mod common;
pub mod good_lp_backend;
pub mod highs;
pub mod oa;
pub mod portfolio;
pub mod presolve;
pub mod relaxation;

pub use bnb::BranchAndBound;
pub use clarabel_backend::Clarabel;
pub use good_lp_backend::GoodLp;
pub use highs::Highs;
pub use oa::{OuterApproximation, OuterRelaxations};
pub use portfolio::Portfolio;

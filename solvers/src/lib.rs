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
//!
//! [`presolve`] (bound tightening, big-M coefficient tightening, node propagation) is shared by
//! the two mixed-integer engines. [`relaxation`] is the interface between branch-and-bound and the
//! continuous solver it runs on.
#![warn(missing_docs)]

pub mod bnb;
pub mod clarabel_backend;
pub mod good_lp_backend;
pub mod highs;
pub mod oa;
pub mod presolve;
pub mod relaxation;

pub use bnb::BranchAndBound;
pub use clarabel_backend::Clarabel;
pub use good_lp_backend::GoodLp;
pub use highs::Highs;
pub use oa::OuterApproximation;

//! # modeling — a solver-agnostic algebraic modeling DSL
//!
//! Write an optimisation model declaratively, lower it to matrix form, hand it to any backend
//! that implements [`Solver`], and check the answer independently in the original model.
//! This crate has no solver code (the backends live in crate `solvers`).
//!
//! ```
//! use modeling::{Model, Activation, square};
//! # fn main() -> Result<(), modeling::ModelError> {
//! let mut m = Model::new("demo");
//! let x = m.continuous("x", 0.0, 10.0)?;
//! let y = m.continuous("y", -5.0, 5.0)?;
//! let z = m.binary("z")?;
//! m.add_constraint("cap", (2.0 * x + y).leq(8.0))?;
//! // z = 1 ⇒ x + y ≤ 3, with M derived from the bounds (here M = 12).
//! m.add_implication("switch", z, Activation::OnOne, (x + y).leq(3.0))?;
//! m.minimize(square(x - 4.0) + square(y) - 3.0 * z)?;
//! let milp = modeling::MilpForm::from_model(&m)?;
//! assert_eq!(milp.num_rows(), 2);
//! # Ok(()) }
//! ```
//!
//! ## What is in it
//! - [`Model`]: `Copy` variable handles ([`Var`]) into one flat, insertion-ordered store;
//!   continuous, integer and binary variables with finite or infinite bounds; unique structured names.
//! - Expressions [`LinExpr`], [`QuadExpr`] with operator overloading, [`sum`], [`square`].
//! - Constraints as a function in a set: [`LinearConstraint`] (`≤ ≥ =` and ranges), [`Cone`]
//!   (second-order, rotated second-order); named, grouped by name prefix.
//! - Reformulations, each one file in `reform/` (a "bridge"):
//!   [`Implication`] (big-M derived one-sidedly from bounds), [`SegmentSelection`] (big-M or
//!   convex-combination formulation), [`Product`] (exact `binary × binary`, `binary × bounded`),
//!   [`IntegerSquare`] (exact `e²` of an integer-valued `e` by secant rows).
//! - Lowering (`lower/`): [`Lowered`] rows/cones with [`Provenance`], then [`MilpForm`] (HiGHS
//!   shape) or [`ConicForm`] (Clarabel shape).
//! - Canonical text dumps ([`Model::dump`], [`MilpForm::dump`], [`ConicForm::dump`]) for snapshot
//!   tests; LP, MPS and CBF (Conic Benchmark Format) writers and readers ([`format`](mod@format)).
//! - The backend contract: [`Solver`], [`Options`], [`Solution`], [`Status`], and
//!   [`Model::check`], which re-evaluates a point in the original model.
//!
//! Written by hand because no crate does this: the DSL, its reformulations, and the lowerings.
//! (good_lp, the closest crate, has no cones, implications or provenance; see DESIGN.md.)
#![warn(missing_docs)]
// Lowering and writers walk parallel arrays (names, bounds, kinds) by index; index loops say that
// more plainly than zipped iterators.
#![allow(clippy::needless_range_loop)]

mod check;
mod constraint;
mod convexity;
pub mod dump;
mod error;
mod expr;
pub mod format;
pub mod lower;
mod model;
pub mod reform;
mod solver;
mod variable;

pub use check::Violation;
pub use constraint::{Cone, LinearConstraint, Sense};
pub use error::{ModelError, Result};
pub use expr::{square, sum, LinExpr, QuadExpr};
pub use lower::{lower, ConeSpec, ConicForm, CscMatrix, Lowered, MilpForm, Pass, Provenance, Row};
pub use model::{
    default_group, ConstraintEntry, ConstraintId, ConstraintKind, Model, Objective, ObjectiveSense,
    ProblemClass,
};
pub use reform::implication::{Activation, BigM, Implication};
pub use reform::integer_square::IntegerSquare;
pub use reform::product::Product;
pub use reform::segment::{Segment, SegmentFormulation, SegmentSelection};
pub use solver::{
    gap_closed, gap_tolerance, relative_gap, restore_sense, Capabilities, Options, Solution,
    SolveError, Solver, Stats, Status,
};
pub use variable::{Var, VarData, VarKind};

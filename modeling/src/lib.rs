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
//! ## Layers
//! The crate is built in layers; each file imports only from its own layer or the ones below
//! (`tests/layers.rs` checks this, and that no two files import each other in a circle):
//!
//! | layer | modules | what |
//! |---|---|---|
//! | 1 | `algebra/`, `text/`, `error.rs` | values and expressions: [`Var`], [`LinExpr`], [`QuadExpr`], the sets ([`LinearConstraint`], [`Cone`]); the number formats ([`dump::num`], [`dump::exact_num`]), expression text and the one name uniquifier [`UniqueNames`]; [`ModelError`] |
//! | 2 | `store.rs` | the variable store [`VarStore`]: names, kinds, bounds, `Copy` handles |
//! | 3 | `ir/` | the lowered IR: [`Row`], [`Provenance`], [`Pass`], [`CscMatrix`], [`Lowered`], [`RowBuilder`], [`restore_sense`] |
//! | 4 | `reform/` | the reformulations, one file each behind the [`Reformulation`] trait: [`Implication`], [`SegmentSelection`], [`Product`], [`IntegerSquare`] |
//! | 5 | `model/` | [`Model`] (private fields, accessors), [`ConstraintKind`] — the one registration point of reformulations — [`ProblemClass`], the convexity check |
//! | 6 | `lower/` | the pass chain [`lower()`], [`MilpForm`] (HiGHS shape), [`ConicForm`] (Clarabel shape) |
//! | 7 | `dump/`, `check.rs`, `format/`, `solver.rs` | the consumers: canonical dumps, [`Model::check`], LP/MPS/CBF, the backend contract |
//!
//! ## What is in it
//! - [`Model`]: `Copy` variable handles ([`Var`]) into one flat, insertion-ordered
//!   [`VarStore`]; continuous, integer and binary variables with finite or infinite bounds;
//!   unique structured names.
//! - Expressions [`LinExpr`], [`QuadExpr`] with operator overloading, [`sum`], [`square`].
//! - Constraints as a function in a set: [`LinearConstraint`] (`≤ ≥ =` and ranges), [`Cone`]
//!   (second-order, rotated second-order); named, grouped by name prefix.
//! - Reformulations, each one file in `reform/` (a "bridge" with a stated source and target)
//!   implementing [`Reformulation`] (name, pass, lower, violation, describe):
//!   [`Implication`] (big-M derived one-sidedly from bounds), [`SegmentSelection`] (big-M or
//!   convex-combination formulation), [`Product`] (exact `binary × binary`, `binary × bounded`),
//!   [`IntegerSquare`] (exact `e²` of an integer-valued `e` by secant rows). A new one is one
//!   file implementing [`Reformulation`] — in `reform/` or in your own crate, its rows marked
//!   [`Pass::Other`] — and one registration, [`Model::add_reformulation`], which creates its
//!   auxiliary variables in the [`VarStore`] (see `tests/reformulations/custom.rs`, `t = |x|`).
//! - Lowering (`lower/`): [`Lowered`] rows/cones with [`Provenance`], then [`MilpForm`] (HiGHS
//!   shape) or [`ConicForm`] (Clarabel shape).
//! - Canonical text dumps ([`Model::dump`], [`MilpForm::dump`], [`ConicForm::dump`]) for snapshot
//!   tests; LP, MPS and CBF (Conic Benchmark Format) writers and readers ([`format`](mod@format)).
//! - The backend contract: [`Solver`], [`Options`], [`Solution`], [`Status`], and
//!   [`Model::check`], which re-evaluates a point in the original model. [`Session`] solves a
//!   sequence of models of one structure through one backend, which may keep what it built
//!   between them ([`Solver::session`], [`SolveSession`]; a replanning loop's models differ in
//!   bounds, right-hand sides and the objective only).
//!
//! Written by hand because no crate does this: the DSL, its reformulations, and the lowerings.
//! (good_lp, the closest crate, has no cones, implications or provenance; see DESIGN.md.)
#![warn(missing_docs)]
// Lowering and writers walk parallel arrays (names, bounds, kinds) by index; index loops say that
// more plainly than zipped iterators.
#![allow(clippy::needless_range_loop)]

// Layer 1: values and expressions, text, errors.
mod algebra;
mod error;
mod text;
// Layer 2: the variable store.
mod store;
// Layer 3: the lowered IR.
mod ir;
// Layer 4: reformulations.
pub mod reform;
// Layer 5: the model.
mod model;
// Layer 6: lowering.
pub mod lower;
// Layer 7: the consumers.
mod check;
pub mod dump;
pub mod format;
mod solver;

pub use algebra::{
    square, sum, Cone, LinExpr, LinearConstraint, QuadExpr, Sense, Var, VarData, VarKind,
};
pub use check::Violation;
pub use error::{ModelError, Result};
pub use ir::{restore_sense, CscMatrix, Pass, Provenance, Row, RowBuilder};
pub use lower::{lower, ConeSpec, ConicForm, Lowered, MilpForm};
pub use model::{
    default_group, ConstraintEntry, ConstraintId, ConstraintKind, ConstraintView, Model, Objective,
    ObjectiveSense, ProblemClass,
};
pub use reform::implication::{Activation, BigM, Implication};
pub use reform::integer_square::IntegerSquare;
pub use reform::product::Product;
pub use reform::segment::{Segment, SegmentFormulation, SegmentSelection};
pub use reform::Reformulation;
pub use solver::{
    gap_closed, gap_tolerance, relative_gap, Capabilities, Interrupt, Options, Session, Solution,
    SolveError, SolveSession, Solver, Stats, Status,
};
pub use store::VarStore;
pub use text::unique::UniqueNames;

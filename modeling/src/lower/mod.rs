//! Layer 6, lowering: the pass chain from a declared [`Model`](crate::Model) to matrix forms, in
//! one visible place.
//!
//! ```text
//! Model ──► [linear: direct] [cone: affine rows] [each reformulation: its own rows]
//!       ──► Lowered (columns, rows, cones, objective — all with provenance)
//!       ──► MilpForm (HiGHS-shaped)  or  ConicForm (Clarabel-shaped)
//! ```
//!
//! Every pass keeps the variable space (auxiliary variables are model variables created at
//! declaration), so solutions map back by identity. Every row and column carries a
//! [`Provenance`]: the source constraint name, the pass and a role such as `bigM-upper`. The
//! IR types themselves (rows, cones, columns, provenance, CSC) are layer 3 and re-exported here.

mod chain;
mod conic;
mod milp;

pub use crate::ir::{
    AffineRow, Column, CscMatrix, Lowered, LoweredCone, LoweredObjective, Pass, Provenance, Row,
};
pub use chain::lower;
pub use conic::{ConeSpec, ConicForm};
pub use milp::MilpForm;

//! [`Lowered`]: a model after every reformulation pass — columns, linear rows, second-order
//! cones `‖(f₁..f_k)‖ ≤ f₀` over affine rows, and the objective in minimisation form.

use super::objective::LoweredObjective;
use super::provenance::Provenance;
use super::row::{AffineRow, Row};
use crate::algebra::variable::VarKind;

/// A lowered cone: `‖(f₁..f_k)‖ ≤ f₀`, from a [`Cone::SecondOrder`](crate::Cone::SecondOrder)
/// (a [`Cone::RotatedSecondOrder`](crate::Cone::RotatedSecondOrder) is rewritten to this form:
/// `‖(u − v, √2·e)‖ ≤ u + v`).
#[derive(Clone, Debug, PartialEq)]
pub struct LoweredCone {
    /// `f₀, f₁, …, f_k`.
    pub rows: Vec<AffineRow>,
    /// Where it came from.
    pub origin: Provenance,
}

/// A lowered column (variable).
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    /// Variable name.
    pub name: String,
    /// Kind.
    pub kind: VarKind,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
    /// The construct that created it (`None` for user variables).
    pub origin: Option<String>,
}

/// A model after every reformulation pass: columns, linear rows, cones, objective.
#[derive(Clone, Debug, PartialEq)]
pub struct Lowered {
    /// Model name.
    pub name: String,
    /// One per model variable, same order.
    pub columns: Vec<Column>,
    /// Linear rows, in constraint order (a reformulation's rows stay together).
    pub rows: Vec<Row>,
    /// Cones, in constraint order.
    pub cones: Vec<LoweredCone>,
    /// The objective (minimisation form).
    pub objective: LoweredObjective,
}

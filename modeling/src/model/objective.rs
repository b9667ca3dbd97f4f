//! The objective of a model: a sense and a linear + quadratic expression (convex when minimised,
//! concave when maximised).

use crate::algebra::expr::QuadExpr;

/// Minimise or maximise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum ObjectiveSense {
    /// Minimise (the default).
    #[default]
    Minimize,
    /// Maximise.
    Maximize,
}

/// The objective: a sense and a linear + quadratic expression.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Objective {
    /// Minimise or maximise.
    pub sense: ObjectiveSense,
    /// The expression (convex for minimisation, concave for maximisation).
    pub expr: QuadExpr,
}

//! Layer 1, values and expressions: variable handles and their metadata, sparse affine and
//! quadratic expressions, and the constraint sets (a function in a set). Nothing here knows a
//! model: these are plain values.

pub(crate) mod blocks;
pub mod constraint;
pub mod expr;
pub mod variable;

pub use constraint::{Cone, LinearConstraint, Sense};
pub use expr::{square, sum, LinExpr, QuadExpr};
pub use variable::{Var, VarData, VarKind};

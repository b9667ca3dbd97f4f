//! Canonical, human-readable text dumps of a model and of its lowered forms, stable across runs
//! (terms in column order, numbers in a fixed format), made for insta snapshots and bug reports.
//!
//! - [`Model::dump`](crate::Model::dump): the declared model — objective, variables, and each
//!   constraint as `name (group, kind): …`, a reformulation in its own words
//!   ([`Reformulation::describe`](crate::reform::Reformulation::describe)).
//! - [`MilpForm::dump`](crate::MilpForm::dump), [`ConicForm::dump`](crate::ConicForm::dump):
//!   every row with its provenance.
//!
//! The number formats are `crate::text::number`'s, re-exported here as [`num`] and
//! [`exact_num`].

mod forms;
mod model;

pub use crate::text::number::{exact_num, num};

use crate::algebra::expr::{LinExpr, QuadExpr};
use crate::model::Model;

/// `2 x + y - 1` with the model's variable names, terms in column order.
pub fn lin_expr(model: &Model, e: &LinExpr) -> String {
    model.var_store().lin_text(e)
}

/// Quadratic expression: the affine part, then `[ q x*y + … ]`.
pub fn quad_expr(model: &Model, e: &QuadExpr) -> String {
    model.var_store().quad_text(e)
}

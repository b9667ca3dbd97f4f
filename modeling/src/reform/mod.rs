//! Reformulations ("bridges" in MathOptInterface's terms): each file is one small unit that
//! validates its declaration, lowers itself to linear rows with provenance, and checks a point
//! against its original (unreformulated) meaning. Auxiliary variables are created at declaration
//! time as ordinary model variables, so a solution needs no mapping back: the inverse of every
//! pass is the identity on the model's variables.

pub mod implication;
pub mod integer_square;
pub mod product;
pub mod segment;

use crate::expr::LinExpr;
use crate::model::Model;
use crate::variable::Var;

/// Interval of an affine expression over per-variable bounds given by `bounds`, with the variable
/// responsible for an infinite end (the first one met in canonical order).
pub(crate) struct ExprInterval {
    pub lo: f64,
    pub hi: f64,
    pub lo_culprit: Option<Var>,
    pub hi_culprit: Option<Var>,
}

pub(crate) fn expr_interval(e: &LinExpr, bounds: impl Fn(Var) -> (f64, f64)) -> ExprInterval {
    let mut r = ExprInterval {
        lo: e.constant,
        hi: e.constant,
        lo_culprit: None,
        hi_culprit: None,
    };
    for (v, a) in e.sorted_terms() {
        let (l, h) = bounds(v);
        let (min, max) = if a > 0.0 {
            (a * l, a * h)
        } else {
            (a * h, a * l)
        };
        if min == f64::NEG_INFINITY && r.lo_culprit.is_none() {
            r.lo_culprit = Some(v);
        }
        if max == f64::INFINITY && r.hi_culprit.is_none() {
            r.hi_culprit = Some(v);
        }
        r.lo += min;
        r.hi += max;
    }
    r
}

/// Bounds of a variable in the model (used by every pass).
pub(crate) fn model_bounds(model: &Model) -> impl Fn(Var) -> (f64, f64) + '_ {
    move |v| model.bounds(v)
}

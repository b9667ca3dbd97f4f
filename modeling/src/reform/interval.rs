//! Interval arithmetic over variable bounds: the range of an affine expression `Σ a_j x_j + c`
//! for `x_j ∈ [l_j, u_j]` is `[c + Σ min(a_j l_j, a_j u_j), c + Σ max(a_j l_j, a_j u_j)]`.
//! Big-M values are derived from it.

use crate::algebra::expr::LinExpr;
use crate::algebra::variable::Var;

/// Interval of an affine expression over per-variable bounds, with the variable responsible for
/// an infinite end (the first one met in canonical order).
pub(crate) struct ExprInterval {
    pub lo: f64,
    pub hi: f64,
    pub lo_culprit: Option<Var>,
    pub hi_culprit: Option<Var>,
}

/// The interval of `e` when every variable `v` ranges over `bounds(v)`.
pub(crate) fn expr_interval(e: &LinExpr, bounds: impl Fn(Var) -> (f64, f64)) -> ExprInterval {
    let mut r = ExprInterval {
        lo: e.constant_term(),
        hi: e.constant_term(),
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

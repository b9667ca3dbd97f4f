//! Constraints as *a function in a set* (MathOptInterface's idea): the function is plain affine
//! data, the set is plain data independent of variables.
//!
//! - [`LinearConstraint`]: `lo ≤ a·x ≤ hi` (`≤`, `≥`, `=` and ranges are all this one set).
//! - [`Cone::SecondOrder`]: `‖(e₁,…,e_k)‖₂ ≤ t`.
//! - [`Cone::RotatedSecondOrder`]: `2·u·v ≥ ‖(e₁,…,e_k)‖₂²`, `u, v ≥ 0`.

use super::expr::LinExpr;
use super::variable::Var;

/// The sense of a one-sided linear constraint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sense {
    /// `a·x ≤ b`.
    Le,
    /// `a·x ≥ b`.
    Ge,
    /// `a·x = b`.
    Eq,
}

/// `lo ≤ a·x ≤ hi`: the affine function `a·x` (its constant folded into the sides) in an interval.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearConstraint {
    /// The function `a·x` (constant part is always zero).
    pub expr: LinExpr,
    /// Lower side (may be −∞).
    pub lo: f64,
    /// Upper side (may be +∞).
    pub hi: f64,
}

impl LinearConstraint {
    /// `lhs (sense) rhs`, normalised to `lo ≤ a·x ≤ hi`.
    pub fn from_sides(lhs: LinExpr, rhs: LinExpr, sense: Sense) -> Self {
        let mut expr = lhs - rhs;
        let b = -expr.constant;
        expr.constant = 0.0;
        let (lo, hi) = match sense {
            Sense::Le => (f64::NEG_INFINITY, b),
            Sense::Ge => (b, f64::INFINITY),
            Sense::Eq => (b, b),
        };
        LinearConstraint { expr, lo, hi }
    }
    /// `lo ≤ expr ≤ hi` (the expression's constant is moved to the sides).
    pub fn range(expr: LinExpr, lo: f64, hi: f64) -> Self {
        let mut expr = expr;
        let c = expr.constant;
        expr.constant = 0.0;
        LinearConstraint {
            expr,
            lo: lo - c,
            hi: hi - c,
        }
    }
    /// The sense, when the constraint is one-sided or an equality; `None` for a proper range.
    pub fn sense(&self) -> Option<Sense> {
        match (self.lo.is_finite(), self.hi.is_finite()) {
            _ if self.lo == self.hi => Some(Sense::Eq),
            (false, true) => Some(Sense::Le),
            (true, false) => Some(Sense::Ge),
            _ => None,
        }
    }
    /// How far `a·x` at `values` lies outside `[lo, hi]` (0 when satisfied).
    pub fn violation(&self, values: &[f64]) -> f64 {
        let v = self.expr.eval(values);
        if v.is_nan() {
            return f64::INFINITY;
        }
        (self.lo - v).max(v - self.hi).max(0.0)
    }
}

// The constraint constructors of expressions live beside the sets they build, so that
// expressions (expr.rs) do not depend on constraints.
impl LinExpr {
    /// `lhs ≤ rhs` as a constraint (function ∈ set).
    pub fn leq(self, rhs: impl Into<LinExpr>) -> LinearConstraint {
        LinearConstraint::from_sides(self, rhs.into(), Sense::Le)
    }
    /// `lhs ≥ rhs` as a constraint.
    pub fn geq(self, rhs: impl Into<LinExpr>) -> LinearConstraint {
        LinearConstraint::from_sides(self, rhs.into(), Sense::Ge)
    }
    /// `lhs = rhs` as a constraint.
    pub fn equals(self, rhs: impl Into<LinExpr>) -> LinearConstraint {
        LinearConstraint::from_sides(self, rhs.into(), Sense::Eq)
    }
    /// `lo ≤ expr ≤ hi` as a constraint.
    pub fn in_range(self, lo: f64, hi: f64) -> LinearConstraint {
        LinearConstraint::range(self, lo, hi)
    }
}

impl Var {
    /// `self ≤ rhs` as a constraint.
    pub fn leq(self, rhs: impl Into<LinExpr>) -> LinearConstraint {
        LinExpr::from(self).leq(rhs)
    }
    /// `self ≥ rhs` as a constraint.
    pub fn geq(self, rhs: impl Into<LinExpr>) -> LinearConstraint {
        LinExpr::from(self).geq(rhs)
    }
    /// `self = rhs` as a constraint.
    pub fn equals(self, rhs: impl Into<LinExpr>) -> LinearConstraint {
        LinExpr::from(self).equals(rhs)
    }
    /// `lo ≤ self ≤ hi` as a constraint.
    pub fn in_range(self, lo: f64, hi: f64) -> LinearConstraint {
        LinExpr::from(self).in_range(lo, hi)
    }
}

/// A conic constraint.
#[derive(Clone, Debug, PartialEq)]
pub enum Cone {
    /// `‖(e₁,…,e_k)‖₂ ≤ t`.
    SecondOrder {
        /// The bound `t`.
        t: LinExpr,
        /// The entries `e₁ … e_k`.
        entries: Vec<LinExpr>,
    },
    /// `2·u·v ≥ ‖(e₁,…,e_k)‖₂²` with `u, v ≥ 0`.
    RotatedSecondOrder {
        /// First bound `u`.
        u: LinExpr,
        /// Second bound `v`.
        v: LinExpr,
        /// The entries `e₁ … e_k`.
        entries: Vec<LinExpr>,
    },
}

impl Cone {
    /// `‖entries‖₂ ≤ t`.
    pub fn soc(t: impl Into<LinExpr>, entries: Vec<LinExpr>) -> Self {
        Cone::SecondOrder {
            t: t.into(),
            entries,
        }
    }
    /// `2uv ≥ ‖entries‖₂²`, `u, v ≥ 0`.
    pub fn rotated_soc(
        u: impl Into<LinExpr>,
        v: impl Into<LinExpr>,
        entries: Vec<LinExpr>,
    ) -> Self {
        Cone::RotatedSecondOrder {
            u: u.into(),
            v: v.into(),
            entries,
        }
    }
    /// Every affine expression of the cone, in its natural order (`t, e…` or `u, v, e…`).
    pub fn expressions(&self) -> Vec<&LinExpr> {
        match self {
            Cone::SecondOrder { t, entries } => std::iter::once(t).chain(entries.iter()).collect(),
            Cone::RotatedSecondOrder { u, v, entries } => {
                [u, v].into_iter().chain(entries.iter()).collect()
            }
        }
    }
    /// How far the point lies outside the cone (0 when inside): `max(‖e‖ − t, 0)`, and for the
    /// rotated cone the larger of `√(‖e‖²) − √(2uv)` and the negative parts of `u`, `v`.
    pub fn violation(&self, values: &[f64]) -> f64 {
        let norm = |entries: &[LinExpr]| {
            entries
                .iter()
                .map(|e| e.eval(values).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        let v = match self {
            Cone::SecondOrder { t, entries } => norm(entries) - t.eval(values),
            Cone::RotatedSecondOrder { u, v, entries } => {
                let (uu, vv) = (u.eval(values), v.eval(values));
                let prod = (2.0 * uu.max(0.0) * vv.max(0.0)).sqrt();
                (norm(entries) - prod).max(-uu).max(-vv)
            }
        };
        if v.is_nan() {
            f64::INFINITY
        } else {
            v.max(0.0)
        }
    }
    /// Short name of the set: `SOC` or `RSOC`.
    pub fn set_name(&self) -> &'static str {
        match self {
            Cone::SecondOrder { .. } => "SOC",
            Cone::RotatedSecondOrder { .. } => "RSOC",
        }
    }
}

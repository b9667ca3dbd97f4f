//! Exact square of an integer-valued expression (FORMULATION.md Decision 8: the terrain term
//! `q_d·σ_k²` with `σ_k ∈ {0, 1, 2}`).
//!
//! For an affine `e` that takes integer values in `[L, U]` at every feasible point, a new variable
//! `τ` with the secant rows
//!
//! ```text
//! τ ≥ (2k + 1)·e − k(k + 1)      k = L, …, U − 1      (role secant[k])
//! τ ≥ 0  if L ≤ 0 ≤ U,  else τ ≥ min(L², U²)          (its lower bound)
//! ```
//!
//! equals `e²` at every integer point when `τ` is minimised (the rows are the piecewise-linear
//! interpolation of `e²` through the integers). For `[0, 2]` these are `τ ≥ e`, `τ ≥ 3e − 2`,
//! `τ ≥ 0`: linear, exact, and far tighter in relaxations than a quadratic term. Integrality of
//! `e` is the caller's promise (it may follow from other constraints); [`Model::check`] verifies
//! it at a solution.
//!
//! [`Model::check`]: crate::Model::check

use crate::error::{ModelError, Result};
use crate::expr::LinExpr;
use crate::lower::{Pass, Provenance, Row};
use crate::model::Model;
use crate::variable::{Var, VarKind};

/// A declared `τ = e²` for an integer-valued `e ∈ [lo, hi]`.
#[derive(Clone, Debug, PartialEq)]
pub struct IntegerSquare {
    /// The epigraph variable `τ` (created by the declaration).
    pub tau: Var,
    /// The expression `e`.
    pub expr: LinExpr,
    /// Smallest integer value of `e`.
    pub lo: i64,
    /// Largest integer value of `e`.
    pub hi: i64,
}

/// Largest integer range accepted (one row per integer step).
const MAX_SPAN: i64 = 1000;

impl IntegerSquare {
    pub(crate) fn new(
        model: &mut Model,
        name: &str,
        expr: LinExpr,
        lo: f64,
        hi: f64,
    ) -> Result<Self> {
        model.validate_lin(name, &expr)?;
        let bad = |m: String| ModelError::InvalidIntegerSquare {
            context: name.to_string(),
            message: m,
        };
        if !lo.is_finite() || !hi.is_finite() || lo > hi {
            return Err(bad(format!("needs a finite range, got [{lo}, {hi}]")));
        }
        // Check the span in floating point before any integer conversion can saturate.
        if hi.floor() - lo.ceil() > MAX_SPAN as f64 {
            return Err(bad(format!(
                "integer range [{lo}, {hi}] is longer than {MAX_SPAN}"
            )));
        }
        let (l, h) = (lo.ceil() as i64, hi.floor() as i64);
        if l > h {
            return Err(bad(format!("integer range [{lo}, {hi}] holds no integer")));
        }
        let tau_lo = if l <= 0 && 0 <= h {
            0.0
        } else {
            (l * l).min(h * h) as f64
        };
        let tau_hi = (l * l).max(h * h) as f64;
        let tau = model.add_var_with_origin(
            name.to_string(),
            VarKind::Continuous,
            tau_lo,
            tau_hi,
            Some(name.to_string()),
        )?;
        Ok(IntegerSquare {
            tau,
            expr,
            lo: l,
            hi: h,
        })
    }

    /// The secant rows.
    pub(crate) fn lower(&self, name: &str) -> Vec<Row> {
        (self.lo..self.hi)
            .map(|k| {
                // τ − (2k+1)·(a·x + c) ≥ −k(k+1)  ⇔  τ − (2k+1)·a·x ≥ (2k+1)·c − k(k+1)
                let s = (2 * k + 1) as f64;
                let mut coeffs: Vec<(usize, f64)> = self
                    .expr
                    .terms()
                    .map(|(v, a)| (v.index(), -s * a))
                    .collect();
                coeffs.push((self.tau.index(), 1.0));
                let rhs = s * self.expr.constant_term() - (k * (k + 1)) as f64;
                Row::new(
                    coeffs,
                    rhs,
                    f64::INFINITY,
                    Provenance::new(name, Pass::IntegerSquare, &format!("secant[{k}]")),
                )
            })
            .collect()
    }

    /// Violation of the declared meaning: `e` integral in range, and `τ ≥ e²`.
    pub fn violation(&self, values: &[f64]) -> f64 {
        let e = self.expr.eval(values);
        let t = values.get(self.tau.index()).copied().unwrap_or(f64::NAN);
        if e.is_nan() || t.is_nan() {
            return f64::INFINITY;
        }
        let frac = (e - e.round()).abs();
        let range = (self.lo as f64 - e).max(e - self.hi as f64).max(0.0);
        frac.max(range).max(e * e - t)
    }
}

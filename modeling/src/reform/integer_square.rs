//! Exact square of an integer-valued expression (FORMULATION.md Decision 8: the terrain term
//! `q_d·σ_k²` with `σ_k ∈ {0, 1, 2}`).
//!
//! - **Source**: `τ = e²` for an affine `e` that is integer-valued in `[L, U]`
//!   ([`Model::add_integer_square`](crate::Model::add_integer_square)); `τ` is a new variable.
//! - **Target**: `U − L` secant rows, exact at every integer point when `τ` is minimised.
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

use super::reformulation::Reformulation;
use crate::algebra::expr::LinExpr;
use crate::algebra::variable::{Var, VarKind};
use crate::error::{ModelError, Result};
use crate::ir::builder::RowBuilder;
use crate::ir::provenance::Pass;
use crate::store::VarStore;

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
    /// Validates the declaration (a finite integer range of at most 1000 steps) and creates `τ`
    /// in `vars`, named `name`, with bounds `[min e², max e²]` over the range.
    pub(crate) fn new(
        vars: &mut VarStore,
        name: &str,
        expr: LinExpr,
        lo: f64,
        hi: f64,
    ) -> Result<Self> {
        vars.validate_lin(name, &expr)?;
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
        let tau = vars.add(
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

    /// The secant rows `τ − (2k+1)·(a·x + c) ≥ −k(k+1)`, `k = L … U − 1`.
    fn emit(&self, out: &mut RowBuilder<'_>) {
        for k in self.lo..self.hi {
            // τ − (2k+1)·(a·x + c) ≥ −k(k+1)  ⇔  τ − (2k+1)·a·x ≥ (2k+1)·c − k(k+1)
            let s = (2 * k + 1) as f64;
            let mut coeffs: Vec<(usize, f64)> = self
                .expr
                .terms()
                .map(|(v, a)| (v.index(), -s * a))
                .collect();
            coeffs.push((self.tau.index(), 1.0));
            let rhs = s * self.expr.constant_term() - (k * (k + 1)) as f64;
            out.row(coeffs, rhs, f64::INFINITY, &format!("secant[{k}]"));
        }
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

impl Reformulation for IntegerSquare {
    fn name(&self) -> &'static str {
        "integer-square"
    }
    fn pass(&self) -> Pass {
        Pass::IntegerSquare
    }
    fn lower(&self, _vars: &VarStore, out: &mut RowBuilder<'_>) -> Result<()> {
        self.emit(out);
        Ok(())
    }
    fn violation(&self, x: &[f64]) -> f64 {
        IntegerSquare::violation(self, x)
    }
    fn describe(&self, vars: &VarStore, _name: &str) -> String {
        format!(
            "{} = ({})^2 for integer values in [{}, {}]",
            vars.name(self.tau),
            vars.lin_text(&self.expr),
            self.lo,
            self.hi
        )
    }
}

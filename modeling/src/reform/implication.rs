//! Implication → big-M rows.
//!
//! - **Source**: `z = 1 ⇒ lo ≤ a·x ≤ hi` (or active on `z = 0`), `z` binary
//!   ([`Model::add_implication`](crate::Model::add_implication)).
//! - **Target**: one or two linear rows in `(x, z)` (roles `bigM-upper`, `bigM-lower`), each
//!   recording its M.
//!
//! `z = 1 ⇒ lo ≤ a·x ≤ hi` (or active on `z = 0`) becomes, with `ζ = 1 − z` (or `ζ = z`):
//!
//! ```text
//! a·x − hi ≤ M⁺ ζ      M⁺ = max over the bounds of (a·x) − hi     (role bigM-upper, only if hi < ∞)
//! a·x − lo ≥ −M⁻ ζ     M⁻ = lo − min over the bounds of (a·x)     (role bigM-lower, only if lo > −∞)
//! ```
//!
//! Each M is derived one-sidedly: only the side a finite `hi` (or `lo`) needs must be bounded, and
//! an unbounded needed side is an error naming the variable. A negative M (the constraint holds on
//! the whole box) is clipped to 0. An explicit M replaces both derived values. The M used is
//! recorded in the lowered rows and shown in dumps. This is the formulation of FORMULATION.md S3,
//! S13 and S17, with M taken from honest variable bounds instead of hard-coded constants.

use super::interval::expr_interval;
use super::reformulation::Reformulation;
use crate::algebra::constraint::LinearConstraint;
use crate::algebra::variable::{Var, VarKind};
use crate::error::{ModelError, Result};
use crate::ir::builder::RowBuilder;
use crate::ir::provenance::Pass;
use crate::ir::row::Row;
use crate::store::VarStore;
use crate::text::number::num;
use crate::text::terms::range;

/// When the implied constraint must hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Activation {
    /// When the indicator is 1.
    #[default]
    OnOne,
    /// When the indicator is 0.
    OnZero,
}

impl Activation {
    /// The indicator value that activates the constraint.
    pub fn active_value(self) -> f64 {
        match self {
            Activation::OnOne => 1.0,
            Activation::OnZero => 0.0,
        }
    }
}

/// `indicator = active ⇒ constraint`.
#[derive(Clone, Debug, PartialEq)]
pub struct Implication {
    /// The binary indicator `z`.
    pub indicator: Var,
    /// Active on 1 or on 0.
    pub activation: Activation,
    /// The implied constraint `lo ≤ a·x ≤ hi`.
    pub constraint: LinearConstraint,
    /// An explicit M overriding the derived ones.
    pub explicit_m: Option<f64>,
}

/// The big-M values used for an implication: `None` for a side that has no row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BigM {
    /// M of the `≤ hi` side.
    pub upper: Option<f64>,
    /// M of the `≥ lo` side.
    pub lower: Option<f64>,
}

impl Implication {
    /// Validates a declaration over the variables of `vars` (the indicator must be binary, an
    /// explicit M finite and non-negative, and every needed M derivable).
    pub(crate) fn new(
        vars: &VarStore,
        name: &str,
        indicator: Var,
        activation: Activation,
        constraint: LinearConstraint,
        explicit_m: Option<f64>,
    ) -> Result<Self> {
        vars.own(indicator, name)?;
        if vars.kind(indicator) != Some(VarKind::Binary) {
            return Err(ModelError::NotBinary {
                context: name.to_string(),
                var: vars.name(indicator).to_string(),
            });
        }
        if let Some(m) = explicit_m {
            if !m.is_finite() || m < 0.0 {
                return Err(ModelError::InvalidBigM {
                    constraint: name.to_string(),
                    m,
                });
            }
        }
        let imp = Implication {
            indicator,
            activation,
            constraint,
            explicit_m,
        };
        imp.big_m(vars, name)?;
        Ok(imp)
    }

    /// The M values for the current bounds of `vars` (a [`Model`](crate::Model) or its
    /// [`VarStore`]), or the explicit M if one was given. `name` is the implication's name, for
    /// the error when a needed side is unbounded.
    pub fn big_m(&self, vars: &(impl AsRef<VarStore> + ?Sized), name: &str) -> Result<BigM> {
        let vars = vars.as_ref();
        self.big_m_over(vars, name, |v| vars.bounds(v))
    }

    /// The M values over custom per-variable bounds (used by passes that know a tighter domain).
    pub(crate) fn big_m_over(
        &self,
        vars: &VarStore,
        name: &str,
        bounds: impl Fn(Var) -> (f64, f64),
    ) -> Result<BigM> {
        let c = &self.constraint;
        if let Some(m) = self.explicit_m {
            return Ok(BigM {
                upper: c.hi.is_finite().then_some(m),
                lower: c.lo.is_finite().then_some(m),
            });
        }
        let iv = expr_interval(&c.expr, bounds);
        let unbounded = |v: Option<Var>, side| ModelError::UnboundedImplication {
            constraint: name.to_string(),
            var: v.map(|v| vars.name(v).to_string()).unwrap_or_default(),
            side,
        };
        let upper = if c.hi.is_finite() {
            if !iv.hi.is_finite() {
                // a·x is unbounded above: the variable lacks an upper bound if its coefficient is
                // positive, a lower bound otherwise.
                let v = iv.hi_culprit;
                let side = if v.map(|v| c.expr.coef(v) > 0.0).unwrap_or(true) {
                    "upper"
                } else {
                    "lower"
                };
                return Err(unbounded(v, side));
            }
            Some((iv.hi - c.hi).max(0.0))
        } else {
            None
        };
        let lower = if c.lo.is_finite() {
            if !iv.lo.is_finite() {
                let v = iv.lo_culprit;
                let side = if v.map(|v| c.expr.coef(v) > 0.0).unwrap_or(true) {
                    "lower"
                } else {
                    "upper"
                };
                return Err(unbounded(v, side));
            }
            Some((c.lo - iv.lo).max(0.0))
        } else {
            None
        };
        Ok(BigM { upper, lower })
    }

    /// Emits the big-M rows for the M values `m` into `out`, as rows of `source` with roles
    /// `{role_prefix}bigM-upper` and `{role_prefix}bigM-lower` (segment selection lowers its
    /// per-segment implications through this too).
    pub(crate) fn emit(&self, m: BigM, out: &mut RowBuilder<'_>, source: &str, role_prefix: &str) {
        let c = &self.constraint;
        let z = self.indicator.index();
        // ζ = 1 − z (active on 1) or ζ = z (active on 0).
        let on_one = self.activation == Activation::OnOne;
        let with_z = |zcoef: f64| {
            let mut coeffs: Vec<(usize, f64)> =
                c.expr.terms().map(|(v, a)| (v.index(), a)).collect();
            coeffs.push((z, zcoef));
            coeffs
        };
        if let Some(mu) = m.upper {
            // a·x − hi ≤ M ζ
            let (zcoef, rhs) = if on_one { (mu, c.hi + mu) } else { (-mu, c.hi) };
            let origin = out
                .provenance(source, &format!("{role_prefix}bigM-upper"))
                .with_m(mu);
            out.push(Row::new(with_z(zcoef), f64::NEG_INFINITY, rhs, origin));
        }
        if let Some(ml) = m.lower {
            // a·x − lo ≥ −M ζ
            let (zcoef, rhs) = if on_one { (-ml, c.lo - ml) } else { (ml, c.lo) };
            let origin = out
                .provenance(source, &format!("{role_prefix}bigM-lower"))
                .with_m(ml);
            out.push(Row::new(with_z(zcoef), rhs, f64::INFINITY, origin));
        }
    }

    /// The dump's note on the M values: `  [derived M+=… M-=…]`, `  [explicit …]`, or the error.
    fn describe_m(&self, vars: &VarStore, name: &str) -> String {
        match self.big_m(vars, name) {
            Ok(m) => {
                let mut parts = Vec::new();
                if let Some(u) = m.upper {
                    parts.push(format!("M+={}", num(u)));
                }
                if let Some(l) = m.lower {
                    parts.push(format!("M-={}", num(l)));
                }
                let how = if self.explicit_m.is_some() {
                    "explicit"
                } else {
                    "derived"
                };
                format!("  [{how} {}]", parts.join(" "))
            }
            Err(e) => format!("  [{e}]"),
        }
    }

    /// Violation of the original meaning at `values`: 0 if the indicator is inactive (rounded),
    /// else the violation of the implied constraint.
    pub fn violation(&self, values: &[f64]) -> f64 {
        let z = values
            .get(self.indicator.index())
            .copied()
            .unwrap_or(f64::NAN);
        if z.is_nan() {
            return f64::INFINITY;
        }
        let active = (z - self.activation.active_value()).abs() < 0.5;
        if active {
            self.constraint.violation(values)
        } else {
            0.0
        }
    }
}

impl Reformulation for Implication {
    fn name(&self) -> &'static str {
        "implication"
    }
    fn pass(&self) -> Pass {
        Pass::Implication
    }
    fn lower(&self, vars: &VarStore, out: &mut RowBuilder<'_>) -> Result<()> {
        let m = self.big_m(vars, out.source())?;
        self.emit(m, out, out.source(), "");
        Ok(())
    }
    fn violation(&self, x: &[f64]) -> f64 {
        Implication::violation(self, x)
    }
    fn describe(&self, vars: &VarStore, name: &str) -> String {
        let act = if self.activation == Activation::OnOne {
            1
        } else {
            0
        };
        let c = &self.constraint;
        format!(
            "{} = {act} => {}{}",
            vars.name(self.indicator),
            range(c.lo, c.hi, &vars.lin_text(&c.expr)),
            self.describe_m(vars, name)
        )
    }
}

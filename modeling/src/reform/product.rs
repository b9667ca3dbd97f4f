//! Exact products with a binary factor (FORMULATION.md S18 "Recommended": β = T·δ).
//!
//! - **Source**: `w = a·b` for a binary `a` and a binary or bounded `b`
//!   ([`Model::add_product`](crate::Model::add_product)); `w` is a new variable.
//! - **Target**: three AND rows (`b` binary) or four McCormick rows (`b` bounded), exact.
//!
//! `w = a·b`, `a` binary:
//! - `b` binary: `w ≤ a`, `w ≤ b`, `w ≥ a + b − 1`, `w ∈ [0, 1]` (roles `and-a`, `and-b`, `and-ab`).
//! - `b` continuous or integer in `[L, U]` (both finite): `L·a ≤ w ≤ U·a`,
//!   `b − U(1 − a) ≤ w ≤ b − L(1 − a)` — McCormick's envelope, exact because `a ∈ {0, 1}`.

use super::reformulation::Reformulation;
use crate::algebra::variable::{Var, VarKind};
use crate::error::{ModelError, Result};
use crate::ir::builder::RowBuilder;
use crate::ir::provenance::Pass;
use crate::store::VarStore;
use crate::text::number::num;

/// A declared product `w = a·b`.
#[derive(Clone, Debug, PartialEq)]
pub struct Product {
    /// The product variable (created by the declaration).
    pub w: Var,
    /// The binary factor.
    pub a: Var,
    /// The other factor.
    pub b: Var,
    /// Bounds of `b` used for the linearisation, `None` when `b` is binary.
    pub b_bounds: Option<(f64, f64)>,
}

impl Product {
    /// Validates the declaration (one factor binary, the other binary or bounded) and creates
    /// `w` in `vars`, named `name`.
    pub(crate) fn new(vars: &mut VarStore, name: &str, a: Var, b: Var) -> Result<Self> {
        vars.own(a, name)?;
        vars.own(b, name)?;
        let kind = |v: Var| vars.kind(v).unwrap_or(VarKind::Continuous);
        let (ka, kb) = (kind(a), kind(b));
        let (a, b, kb) = if ka == VarKind::Binary {
            (a, b, kb)
        } else if kb == VarKind::Binary {
            (b, a, ka)
        } else {
            return Err(ModelError::NotBinary {
                context: name.to_string(),
                var: vars.name(a).to_string(),
            });
        };
        if kb == VarKind::Binary {
            let w = vars.add(
                name.to_string(),
                VarKind::Continuous,
                0.0,
                1.0,
                Some(name.to_string()),
            )?;
            return Ok(Product {
                w,
                a,
                b,
                b_bounds: None,
            });
        }
        let (l, u) = vars.bounds(b);
        if !l.is_finite() || !u.is_finite() {
            return Err(ModelError::UnboundedProduct {
                context: name.to_string(),
                var: vars.name(b).to_string(),
            });
        }
        let kind = if kb == VarKind::Integer {
            VarKind::Integer
        } else {
            VarKind::Continuous
        };
        let w = vars.add(
            name.to_string(),
            kind,
            l.min(0.0),
            u.max(0.0),
            Some(name.to_string()),
        )?;
        Ok(Product {
            w,
            a,
            b,
            b_bounds: Some((l, u)),
        })
    }

    /// The linearisation rows, with the current bounds of `b` (they may have been tightened
    /// since the declaration).
    fn emit(&self, vars: &VarStore, out: &mut RowBuilder<'_>) -> Result<()> {
        let (w, a, b) = (self.w.index(), self.a.index(), self.b.index());
        let ninf = f64::NEG_INFINITY;
        let inf = f64::INFINITY;
        if self.b_bounds.is_none() {
            out.row(vec![(w, 1.0), (a, -1.0)], ninf, 0.0, "and-a");
            out.row(vec![(w, 1.0), (b, -1.0)], ninf, 0.0, "and-b");
            out.row(vec![(w, 1.0), (a, -1.0), (b, -1.0)], -1.0, inf, "and-ab");
            return Ok(());
        }
        let (l, u) = vars.bounds(self.b);
        if !l.is_finite() || !u.is_finite() {
            return Err(ModelError::UnboundedProduct {
                context: out.source().to_string(),
                var: vars.name(self.b).to_string(),
            });
        }
        out.row(vec![(w, 1.0), (a, -l)], 0.0, inf, "mccormick-lower-a");
        out.row(vec![(w, 1.0), (a, -u)], ninf, 0.0, "mccormick-upper-a");
        out.row(
            vec![(w, 1.0), (b, -1.0), (a, -l)],
            ninf,
            -l,
            "mccormick-upper-b",
        );
        out.row(
            vec![(w, 1.0), (b, -1.0), (a, -u)],
            -u,
            inf,
            "mccormick-lower-b",
        );
        Ok(())
    }

    /// `|w − a·b|` at `values`.
    pub fn violation(&self, values: &[f64]) -> f64 {
        let get = |v: Var| values.get(v.index()).copied().unwrap_or(f64::NAN);
        let r = (get(self.w) - get(self.a) * get(self.b)).abs();
        if r.is_nan() {
            f64::INFINITY
        } else {
            r
        }
    }
}

impl Reformulation for Product {
    fn name(&self) -> &'static str {
        "product"
    }
    fn pass(&self) -> Pass {
        Pass::Product
    }
    fn lower(&self, vars: &VarStore, out: &mut RowBuilder<'_>) -> Result<()> {
        self.emit(vars, out)
    }
    fn violation(&self, x: &[f64]) -> f64 {
        Product::violation(self, x)
    }
    fn describe(&self, vars: &VarStore, _name: &str) -> String {
        let how = match self.b_bounds {
            None => "binary x binary".to_string(),
            Some((l, u)) => format!("binary x [{}, {}]", num(l), num(u)),
        };
        format!(
            "{} = {} * {}  ({how})",
            vars.name(self.w),
            vars.name(self.a),
            vars.name(self.b)
        )
    }
}

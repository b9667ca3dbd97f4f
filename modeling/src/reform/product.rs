//! Exact products with a binary factor (FORMULATION.md S18 "Recommended": β = T·δ).
//!
//! `w = a·b`, `a` binary:
//! - `b` binary: `w ≤ a`, `w ≤ b`, `w ≥ a + b − 1`, `w ∈ [0, 1]` (roles `and-a`, `and-b`, `and-ab`).
//! - `b` continuous or integer in `[L, U]` (both finite): `L·a ≤ w ≤ U·a`,
//!   `b − U(1 − a) ≤ w ≤ b − L(1 − a)` — McCormick's envelope, exact because `a ∈ {0, 1}`.

use crate::error::{ModelError, Result};
use crate::lower::{Pass, Provenance, Row};
use crate::model::Model;
use crate::variable::{Var, VarKind};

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
    pub(crate) fn new(model: &mut Model, name: &str, a: Var, b: Var) -> Result<Self> {
        model.own(a, name)?;
        model.own(b, name)?;
        let (ka, kb) = (model.vars[a.index()].kind, model.vars[b.index()].kind);
        let (a, b, kb) = if ka == VarKind::Binary {
            (a, b, kb)
        } else if kb == VarKind::Binary {
            (b, a, ka)
        } else {
            return Err(ModelError::NotBinary {
                context: name.to_string(),
                var: model.var_name(a).to_string(),
            });
        };
        if kb == VarKind::Binary {
            let w = model.add_var_with_origin(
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
        let (l, u) = model.bounds(b);
        if !l.is_finite() || !u.is_finite() {
            return Err(ModelError::UnboundedProduct {
                context: name.to_string(),
                var: model.var_name(b).to_string(),
            });
        }
        let kind = if kb == VarKind::Integer {
            VarKind::Integer
        } else {
            VarKind::Continuous
        };
        let w = model.add_var_with_origin(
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

    /// The linearisation rows.
    pub(crate) fn lower(&self, model: &Model, name: &str) -> Result<Vec<Row>> {
        let (w, a, b) = (self.w.index(), self.a.index(), self.b.index());
        let p = |role: &str| Provenance::new(name, Pass::Product, role);
        let ninf = f64::NEG_INFINITY;
        let inf = f64::INFINITY;
        Ok(match self.b_bounds {
            None => vec![
                Row::new(vec![(w, 1.0), (a, -1.0)], ninf, 0.0, p("and-a")),
                Row::new(vec![(w, 1.0), (b, -1.0)], ninf, 0.0, p("and-b")),
                Row::new(vec![(w, 1.0), (a, -1.0), (b, -1.0)], -1.0, inf, p("and-ab")),
            ],
            Some(_) => {
                // Bounds may have been tightened since declaration: use the current ones.
                let (l, u) = model.bounds(self.b);
                if !l.is_finite() || !u.is_finite() {
                    return Err(ModelError::UnboundedProduct {
                        context: name.to_string(),
                        var: model.var_name(self.b).to_string(),
                    });
                }
                vec![
                    Row::new(vec![(w, 1.0), (a, -l)], 0.0, inf, p("mccormick-lower-a")),
                    Row::new(vec![(w, 1.0), (a, -u)], ninf, 0.0, p("mccormick-upper-a")),
                    Row::new(
                        vec![(w, 1.0), (b, -1.0), (a, -l)],
                        ninf,
                        -l,
                        p("mccormick-upper-b"),
                    ),
                    Row::new(
                        vec![(w, 1.0), (b, -1.0), (a, -u)],
                        -u,
                        inf,
                        p("mccormick-lower-b"),
                    ),
                ]
            }
        })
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

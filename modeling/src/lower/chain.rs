//! [`lower`]: runs every declared constraint through its pass, in declaration order — a linear
//! range is one row as given, a cone becomes its affine rows (a rotated cone
//! `2uv ≥ ‖e‖²` the standard cone `‖(u − v, √2·e)‖ ≤ u + v`), and every reformulation emits
//! its own rows through [`Reformulation::lower`](crate::reform::Reformulation::lower). The
//! objective is stored as a minimisation (negated for a maximised model), `½xᵀQx` convention.

use crate::algebra::constraint::Cone;
use crate::algebra::expr::LinExpr;
use crate::error::Result;
use crate::ir::builder::RowBuilder;
use crate::ir::lowered::{Column, Lowered, LoweredCone};
use crate::ir::objective::LoweredObjective;
use crate::ir::provenance::{Pass, Provenance};
use crate::ir::row::{canonical, AffineRow, Row};
use crate::model::{ConstraintView, Model, Objective, ObjectiveSense};

/// `scale·e` as an affine row.
fn affine(e: &LinExpr, scale: f64) -> AffineRow {
    AffineRow {
        coeffs: canonical(e.terms().map(|(v, a)| (v.index(), a * scale)).collect()),
        constant: e.constant_term() * scale,
    }
}

/// A cone as `‖(f₁..f_k)‖ ≤ f₀` over affine rows.
fn lower_cone(name: &str, cone: &Cone) -> LoweredCone {
    let (rows, role) = match cone {
        Cone::SecondOrder { t, entries } => (
            std::iter::once(affine(t, 1.0))
                .chain(entries.iter().map(|e| affine(e, 1.0)))
                .collect(),
            "soc",
        ),
        Cone::RotatedSecondOrder { u, v, entries } => {
            let sum = u.clone() + v.clone();
            let diff = u.clone() - v.clone();
            let mut r = vec![affine(&sum, 1.0), affine(&diff, 1.0)];
            r.extend(entries.iter().map(|e| affine(e, std::f64::consts::SQRT_2)));
            (r, "rotated-soc")
        }
    };
    LoweredCone {
        rows,
        origin: Provenance::new(name, Pass::Cone, role),
    }
}

/// The objective as a minimisation over `n` columns.
fn lower_objective(obj: &Objective, n: usize) -> LoweredObjective {
    let negated = obj.sense == ObjectiveSense::Maximize;
    let sign = if negated { -1.0 } else { 1.0 };
    let mut c = vec![0.0; n];
    for (v, a) in obj.expr.linear().terms() {
        c[v.index()] += sign * a;
    }
    let mut q: Vec<(usize, usize, f64)> = obj
        .expr
        .sorted_quad_terms()
        .into_iter()
        .map(|((a, b), k)| {
            let (i, j) = (a.index(), b.index());
            // ½ xᵀQx convention: a diagonal term k·x² has Q_ii = 2k; an off-diagonal k·xᵢxⱼ has Q_ij = k.
            (i, j, if i == j { 2.0 * k * sign } else { k * sign })
        })
        .collect();
    q.sort_by_key(|&(i, j, _)| (i, j));
    LoweredObjective {
        c,
        q,
        offset: sign * obj.expr.linear().constant_term(),
        negated,
    }
}

/// Runs the pass chain on `model`.
pub fn lower(model: &Model) -> Result<Lowered> {
    let vars = model.var_store();
    let columns = vars
        .data()
        .iter()
        .map(|d| Column {
            name: d.name.clone(),
            kind: d.kind,
            lo: d.lo,
            hi: d.hi,
            origin: d.origin.clone(),
        })
        .collect();
    let mut rows = Vec::new();
    let mut cones = Vec::new();
    for entry in model.constraints() {
        let name = entry.name.as_str();
        match entry.kind.view() {
            ConstraintView::Linear(c) => {
                let coeffs = c.expr.terms().map(|(v, a)| (v.index(), a)).collect();
                let origin = Provenance::new(name, Pass::Direct, "linear");
                rows.push(Row::new(coeffs, c.lo, c.hi, origin));
            }
            ConstraintView::Cone(cone) => cones.push(lower_cone(name, cone)),
            ConstraintView::Reformulation(r) => {
                r.lower(vars, &mut RowBuilder::new(&mut rows, name, r.pass()))?
            }
        }
    }
    Ok(Lowered {
        name: model.name().to_string(),
        columns,
        rows,
        cones,
        objective: lower_objective(model.objective(), model.num_vars()),
    })
}

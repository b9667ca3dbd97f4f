//! [`milp_to_model`]: a [`MilpForm`] (as the MPS reader produces it) back into a [`Model`].

use crate::algebra::constraint::LinearConstraint;
use crate::algebra::expr::{LinExpr, QuadExpr};
use crate::algebra::variable::VarKind;
use crate::error::Result;
use crate::lower::MilpForm;
use crate::model::{Model, ObjectiveSense};

/// Rebuilds a [`Model`] from a [`MilpForm`]: one variable per column (integer columns with
/// bounds `[0, 1]` become binaries), one linear constraint per row (named by the row), and the
/// objective `cᵀx + ½xᵀQx + offset` — maximised with the signs restored when `form.negated`.
/// Fails with the model's own errors (invalid bounds or ranges, a non-convex objective, …).
pub fn milp_to_model(form: &MilpForm) -> Result<Model> {
    let mut m = Model::new(form.name.clone());
    let mut vars = Vec::with_capacity(form.num_cols());
    for j in 0..form.num_cols() {
        let (lo, hi) = (form.col_lo[j], form.col_hi[j]);
        let kind = if !form.integrality[j] {
            VarKind::Continuous
        } else if lo == 0.0 && hi == 1.0 {
            VarKind::Binary
        } else {
            VarKind::Integer
        };
        vars.push(m.add_var(form.col_names[j].clone(), kind, lo, hi)?);
    }
    let rows = form.a.rows();
    for (i, coeffs) in rows.iter().enumerate() {
        let e = LinExpr::from_terms(coeffs.iter().map(|&(j, a)| (vars[j], a)));
        m.add_constraint(
            form.row_names[i].clone(),
            LinearConstraint::range(e, form.row_lo[i], form.row_hi[i]),
        )?;
    }
    let sign = if form.negated { -1.0 } else { 1.0 };
    let mut obj = QuadExpr::from(LinExpr::constant(sign * form.offset));
    let mut lin = LinExpr::new();
    for (j, &c) in form.c.iter().enumerate() {
        if c != 0.0 {
            lin.add_term(vars[j], sign * c);
        }
    }
    obj += QuadExpr::from(lin);
    for &(i, j, v) in &form.q {
        let coef = if i == j { 0.5 * v } else { v };
        obj.add_quad_term(vars[i], vars[j], sign * coef);
    }
    let sense = if form.negated {
        ObjectiveSense::Maximize
    } else {
        ObjectiveSense::Minimize
    };
    m.set_objective(sense, obj)?;
    Ok(m)
}

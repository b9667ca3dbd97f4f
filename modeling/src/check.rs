//! Independent verification: [`Model::check`] re-evaluates a solution in the **original** model
//! (bounds, integrality, linear rows, cones, and the declared meaning of implications, segment
//! selections and products — not their big-M rows), so no backend is trusted blindly.

use crate::model::{ConstraintView, Model};
use crate::solver::Solution;

/// One violated condition.
#[derive(Clone, Debug, PartialEq)]
pub struct Violation {
    /// Constraint or variable name.
    pub name: String,
    /// `bound`, `integrality`, `linear`, `SOC`, `RSOC`, `implication`, `segment`, `product`, `objective`, `missing`.
    pub kind: &'static str,
    /// By how much.
    pub amount: f64,
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} `{}` violated by {:e}",
            self.kind, self.name, self.amount
        )
    }
}

impl Model {
    /// The violations of `solution` larger than `tol` (absolute, scaled by `1 + |rhs|` for rows).
    /// An empty list means the point satisfies the model.
    pub fn check(&self, solution: &Solution, tol: f64) -> Vec<Violation> {
        self.check_point(&solution.values, tol)
    }

    /// As [`Model::check`] for a bare point (values by variable index).
    pub fn check_point(&self, x: &[f64], tol: f64) -> Vec<Violation> {
        let mut out = Vec::new();
        if x.len() != self.num_vars() {
            out.push(Violation {
                name: format!("{} values for {} variables", x.len(), self.num_vars()),
                kind: "missing",
                amount: f64::INFINITY,
            });
            return out;
        }
        for (d, &v) in self.var_store().data().iter().zip(x) {
            if !v.is_finite() {
                out.push(Violation {
                    name: d.name.clone(),
                    kind: "bound",
                    amount: f64::INFINITY,
                });
                continue;
            }
            let b = (d.lo - v).max(v - d.hi);
            if b > tol * (1.0 + v.abs()) {
                out.push(Violation {
                    name: d.name.clone(),
                    kind: "bound",
                    amount: b,
                });
            }
            if d.kind.is_integral() && (v - v.round()).abs() > tol.max(1e-9) {
                out.push(Violation {
                    name: d.name.clone(),
                    kind: "integrality",
                    amount: (v - v.round()).abs(),
                });
            }
        }
        for c in self.constraints() {
            let (amount, scale) = match c.kind.view() {
                ConstraintView::Linear(l) => {
                    let side = if l.hi.is_finite() { l.hi.abs() } else { 0.0 }
                        .max(if l.lo.is_finite() { l.lo.abs() } else { 0.0 });
                    (l.violation(x), 1.0 + side)
                }
                ConstraintView::Cone(k) => (k.violation(x), 1.0),
                ConstraintView::Reformulation(r) => (r.violation(x), 1.0),
            };
            if amount > tol * scale {
                out.push(Violation {
                    name: c.name.clone(),
                    kind: c.kind.kind_name(),
                    amount,
                });
            }
        }
        out
    }

    /// The objective value at a point, in the model's sense.
    pub fn objective_value(&self, x: &[f64]) -> f64 {
        self.objective().expr.eval(x)
    }
}

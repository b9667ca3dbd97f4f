//! [`ConicForm`]: Clarabel's convention.
//!
//! ```text
//! minimise   ½ xᵀPx + qᵀx + offset
//! subject to A x + s = b,   s ∈ K = {0}^{n_eq} × ℝ₊^{n_ineq} × SOC(d₁) × SOC(d₂) × …
//! ```
//!
//! `P` is upper triangular CSC. Rows are ordered: all equalities (zero cone), then inequalities
//! (linear rows first, then finite variable bounds, one row per finite side), then one block per
//! second-order cone (`s = (t, e₁..e_k)`, `‖e‖ ≤ t`). A linear row `lo ≤ a·x ≤ hi` becomes
//! `a·x + s = hi` and `−a·x + s = −lo`; a bound `x_j ≤ u` becomes `x_j + s = u`. A cone row for the
//! affine function `f(x) = g·x + c` is `−g·x + s = c`. Integrality is kept for branch-and-bound,
//! which branches by changing the `b` entries of the bound rows listed in `bound_rows`.

use super::chain::lower;
use crate::error::Result;
use crate::ir::lowered::{Column, Lowered, LoweredCone};
use crate::ir::objective::quadratic_objective;
use crate::ir::provenance::{Pass, Provenance};
use crate::ir::row::Row;
use crate::ir::sparse::CscMatrix;
use crate::model::Model;

/// One cone of `K`, in row order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConeSpec {
    /// `s = 0` on this many rows.
    Zero(usize),
    /// `s ≥ 0` on this many rows.
    Nonnegative(usize),
    /// `s₀ ≥ ‖s₁..s_{d−1}‖` on `d` rows.
    SecondOrder(usize),
}

impl ConeSpec {
    /// Number of rows of this cone.
    pub fn dim(self) -> usize {
        match self {
            ConeSpec::Zero(d) | ConeSpec::Nonnegative(d) | ConeSpec::SecondOrder(d) => d,
        }
    }
}

/// A model in Clarabel's `Ax + s = b, s ∈ K` form.
#[derive(Clone, Debug, PartialEq)]
pub struct ConicForm {
    /// Model name.
    pub name: String,
    /// Upper-triangular `P` (`n × n`).
    pub p: CscMatrix,
    /// Linear objective.
    pub q: Vec<f64>,
    /// Objective constant.
    pub offset: f64,
    /// True when the model maximises and `P`, `q`, `offset` are negated.
    pub negated: bool,
    /// Constraint matrix.
    pub a: CscMatrix,
    /// Right-hand side.
    pub b: Vec<f64>,
    /// The cones, in row order.
    pub cones: Vec<ConeSpec>,
    /// Provenance of each row of `A`.
    pub row_origin: Vec<Provenance>,
    /// Integer (or binary) columns.
    pub integrality: Vec<bool>,
    /// Column names.
    pub col_names: Vec<String>,
    /// Column lower bounds (also present as rows).
    pub col_lo: Vec<f64>,
    /// Column upper bounds (also present as rows).
    pub col_hi: Vec<f64>,
    /// Per column: the rows holding its lower bound (`−x_j + s = −lo`) and upper bound
    /// (`x_j + s = hi`), when finite; a fixed column (`lo = hi`) has one zero-cone row in both.
    pub bound_rows: Vec<(Option<usize>, Option<usize>)>,
}

impl ConicForm {
    /// Lowers `model`.
    pub fn from_model(model: &Model) -> Result<Self> {
        Ok(Self::from_lowered(&lower(model)?))
    }

    /// Builds the form from an already lowered model.
    pub fn from_lowered(l: &Lowered) -> Self {
        let n = l.columns.len();
        let (mut eq, mut ineq) = split_rows(&l.rows);
        let slots = bound_rows(&l.columns, &mut eq, &mut ineq);
        let n_eq = eq.len();
        let resolve = |s: &Option<Slot>| match s {
            Some(Slot::Eq(k)) => Some(*k),
            Some(Slot::Ineq(k)) => Some(n_eq + *k),
            None => None,
        };
        let bound_rows = slots
            .iter()
            .map(|(a, b)| (resolve(a), resolve(b)))
            .collect();
        let mut rows = Assembly::default();
        rows.block(eq, ConeSpec::Zero);
        rows.block(ineq, ConeSpec::Nonnegative);
        for cone in &l.cones {
            rows.cone(cone);
        }
        let m = rows.b.len();
        ConicForm {
            name: l.name.clone(),
            p: CscMatrix::from_triplets(n, n, &l.objective.q, false),
            q: l.objective.c.clone(),
            offset: l.objective.offset,
            negated: l.objective.negated,
            a: CscMatrix::from_triplets(m, n, &rows.triplets, false),
            b: rows.b,
            cones: rows.cones,
            row_origin: rows.row_origin,
            integrality: l.columns.iter().map(|c| c.kind.is_integral()).collect(),
            col_names: l.columns.iter().map(|c| c.name.clone()).collect(),
            col_lo: l.columns.iter().map(|c| c.lo).collect(),
            col_hi: l.columns.iter().map(|c| c.hi).collect(),
            bound_rows,
        }
    }

    /// Number of columns.
    pub fn num_cols(&self) -> usize {
        self.q.len()
    }
    /// Number of rows of `A`.
    pub fn num_rows(&self) -> usize {
        self.b.len()
    }
    /// The stored (minimisation) objective at `x`.
    pub fn min_objective(&self, x: &[f64]) -> f64 {
        quadratic_objective(&self.q, &self.p.triplets(), self.offset, x)
    }
}

/// One row of `A x + s = b` before assembly: coefficients, `b`, provenance.
type ConicRow = (Vec<(usize, f64)>, f64, Provenance);

/// `−coeffs`.
fn negated(c: &[(usize, f64)]) -> Vec<(usize, f64)> {
    c.iter().map(|&(j, a)| (j, -a)).collect()
}

/// The linear rows as equalities (`lo = hi`: `a·x + s = hi`, `s = 0`) and inequalities (a finite
/// `hi`: `a·x + s = hi`; a finite `lo`: `−a·x + s = −lo`; `s ≥ 0`). A two-sided row gets the
/// roles `ROLE:upper` and `ROLE:lower`.
fn split_rows(rows: &[Row]) -> (Vec<ConicRow>, Vec<ConicRow>) {
    let mut eq: Vec<ConicRow> = Vec::new();
    let mut ineq: Vec<ConicRow> = Vec::new();
    for r in rows {
        if r.lo == r.hi {
            eq.push((r.coeffs.clone(), r.hi, r.origin.clone()));
            continue;
        }
        if r.hi.is_finite() {
            let mut o = r.origin.clone();
            if r.lo.is_finite() {
                o.role = format!("{}:upper", o.role);
            }
            ineq.push((r.coeffs.clone(), r.hi, o));
        }
        if r.lo.is_finite() {
            let mut o = r.origin.clone();
            if r.hi.is_finite() {
                o.role = format!("{}:lower", o.role);
            }
            ineq.push((negated(&r.coeffs), -r.lo, o));
        }
    }
    (eq, ineq)
}

/// Where a bound row went: its index among the equalities or among the inequalities.
enum Slot {
    Eq(usize),
    Ineq(usize),
}

/// Appends one row per finite column bound (a fixed column: one equality) and returns, per
/// column, the slots of its lower and upper bound rows.
fn bound_rows(
    columns: &[Column],
    eq: &mut Vec<ConicRow>,
    ineq: &mut Vec<ConicRow>,
) -> Vec<(Option<Slot>, Option<Slot>)> {
    let mut slots = Vec::with_capacity(columns.len());
    for (j, c) in columns.iter().enumerate() {
        if c.lo == c.hi {
            eq.push((
                vec![(j, 1.0)],
                c.hi,
                Provenance::new(&c.name, Pass::Bound, "fixed"),
            ));
            slots.push((Some(Slot::Eq(eq.len() - 1)), Some(Slot::Eq(eq.len() - 1))));
            continue;
        }
        let mut bound = |coef: f64, rhs: f64, role: &str| {
            ineq.push((
                vec![(j, coef)],
                rhs,
                Provenance::new(&c.name, Pass::Bound, role),
            ));
            Slot::Ineq(ineq.len() - 1)
        };
        let lo = c.lo.is_finite().then(|| bound(-1.0, -c.lo, "lower"));
        let hi = c.hi.is_finite().then(|| bound(1.0, c.hi, "upper"));
        slots.push((lo, hi));
    }
    slots
}

/// The rows of `A x + s = b` in cone order, as they are appended.
#[derive(Default)]
struct Assembly {
    triplets: Vec<(usize, usize, f64)>,
    b: Vec<f64>,
    row_origin: Vec<Provenance>,
    cones: Vec<ConeSpec>,
}

impl Assembly {
    fn push(&mut self, coeffs: &[(usize, f64)], rhs: f64, o: Provenance) {
        let i = self.b.len();
        for &(j, a) in coeffs {
            self.triplets.push((i, j, a));
        }
        self.b.push(rhs);
        self.row_origin.push(o);
    }
    /// A zero or non-negative block of `rows` (nothing when empty).
    fn block(&mut self, rows: Vec<ConicRow>, cone: fn(usize) -> ConeSpec) {
        if !rows.is_empty() {
            self.cones.push(cone(rows.len()));
        }
        for (c, rhs, o) in rows {
            self.push(&c, rhs, o);
        }
    }
    /// One second-order block: the row for `f(x) = g·x + c` is `−g·x + s = c`, role `ROLE[k]`.
    fn cone(&mut self, cone: &LoweredCone) {
        self.cones.push(ConeSpec::SecondOrder(cone.rows.len()));
        for (k, f) in cone.rows.iter().enumerate() {
            let mut o = cone.origin.clone();
            o.role = format!("{}[{k}]", o.role);
            self.push(&negated(&f.coeffs), f.constant, o);
        }
    }
}

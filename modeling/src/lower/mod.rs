//! Lowering: the pass chain from a declared [`Model`] to matrix forms, in one visible place.
//!
//! ```text
//! Model ──► [linear: direct] [implication: big-M] [segment: binaries + rows] [product: exact rows]
//!       ──► Lowered (columns, rows, cones, objective — all with provenance)
//!       ──► MilpForm (HiGHS-shaped)  or  ConicForm (Clarabel-shaped)
//! ```
//!
//! Every pass keeps the variable space (auxiliary variables are model variables created at
//! declaration), so solutions map back by identity. Every row and column carries a
//! [`Provenance`]: the source constraint name, the pass and a role such as `bigM-upper`.

mod conic;
mod milp;
mod sparse;

pub use conic::{ConeSpec, ConicForm};
pub use milp::MilpForm;
pub use sparse::CscMatrix;

use crate::constraint::Cone;
use crate::error::Result;
use crate::model::{ConstraintKind, Model, ObjectiveSense};
use crate::variable::VarKind;
use std::fmt;

/// Which pass produced a row or column.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Pass {
    /// A user's variable or linear constraint, unchanged.
    Direct,
    /// Implication → big-M.
    Implication,
    /// Segment selection.
    Segment,
    /// Exact product.
    Product,
    /// Exact square of an integer-valued expression.
    IntegerSquare,
    /// A variable bound turned into a row (conic form only).
    Bound,
    /// A cone constraint.
    Cone,
}

impl Pass {
    /// Name shown in dumps.
    pub fn name(self) -> &'static str {
        match self {
            Pass::Direct => "direct",
            Pass::Implication => "implication",
            Pass::Segment => "segment",
            Pass::Product => "product",
            Pass::IntegerSquare => "integer-square",
            Pass::Bound => "bound",
            Pass::Cone => "cone",
        }
    }
}

/// Where a lowered row, cone or column came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Provenance {
    /// Source constraint (or variable) name.
    pub source: String,
    /// The pass.
    pub pass: Pass,
    /// Its role in that pass (`linear`, `bigM-upper`, `select-one`, `and-ab`, …).
    pub role: String,
    /// The big-M used, for big-M rows.
    pub big_m: Option<f64>,
}

impl Provenance {
    /// A provenance record.
    pub fn new(source: &str, pass: Pass, role: &str) -> Self {
        Provenance {
            source: source.to_string(),
            pass,
            role: role.to_string(),
            big_m: None,
        }
    }
    /// Records the M used.
    pub fn with_m(mut self, m: f64) -> Self {
        self.big_m = Some(m);
        self
    }
}

impl fmt::Display for Provenance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} <{}:{}>", self.source, self.pass.name(), self.role)?;
        if let Some(m) = self.big_m {
            write!(f, " M={}", crate::dump::num(m))?;
        }
        Ok(())
    }
}

/// A lowered linear row `lo ≤ Σ a_j x_j ≤ hi`, coefficients sorted by column and merged.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// `(column, coefficient)` sorted by column, no zeros, no duplicates.
    pub coeffs: Vec<(usize, f64)>,
    /// Lower side.
    pub lo: f64,
    /// Upper side.
    pub hi: f64,
    /// Where it came from.
    pub origin: Provenance,
}

impl Row {
    /// A row; coefficients are merged, zero-dropped and sorted (the canonical order).
    pub fn new(coeffs: Vec<(usize, f64)>, lo: f64, hi: f64, origin: Provenance) -> Self {
        Row {
            coeffs: canonical(coeffs),
            lo,
            hi,
            origin,
        }
    }
}

/// Merges duplicate columns, drops zeros, sorts by column.
pub(crate) fn canonical(mut coeffs: Vec<(usize, f64)>) -> Vec<(usize, f64)> {
    coeffs.sort_by_key(|(j, _)| *j);
    let mut out: Vec<(usize, f64)> = Vec::with_capacity(coeffs.len());
    for (j, a) in coeffs {
        match out.last_mut() {
            Some((k, b)) if *k == j => *b += a,
            _ => out.push((j, a)),
        }
    }
    out.retain(|(_, a)| *a != 0.0);
    out
}

/// An affine function `Σ a_j x_j + c` in lowered (column-index) form.
#[derive(Clone, Debug, PartialEq)]
pub struct AffineRow {
    /// Sorted coefficients.
    pub coeffs: Vec<(usize, f64)>,
    /// Constant.
    pub constant: f64,
}

/// A lowered cone: `‖(f₁..f_k)‖ ≤ f₀`, from a [`crate::constraint::Cone::SecondOrder`]
/// (a [`crate::constraint::Cone::RotatedSecondOrder`] is rewritten to this form:
/// `‖(u − v, √2·e)‖ ≤ u + v`).
#[derive(Clone, Debug, PartialEq)]
pub struct LoweredCone {
    /// `f₀, f₁, …, f_k`.
    pub rows: Vec<AffineRow>,
    /// Where it came from.
    pub origin: Provenance,
}

/// A lowered column (variable).
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    /// Variable name.
    pub name: String,
    /// Kind.
    pub kind: VarKind,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
    /// The construct that created it (`None` for user variables).
    pub origin: Option<String>,
}

/// The lowered objective, always as a **minimisation**: `cᵀx + ½ xᵀQx + offset`. For a maximised
/// model `c`, `Q` and `offset` are negated and `negated` is set; the model's objective value is
/// then `−(cᵀx + ½xᵀQx + offset)`.
#[derive(Clone, Debug, PartialEq)]
pub struct LoweredObjective {
    /// Linear coefficients, one per column.
    pub c: Vec<f64>,
    /// Hessian entries `(i, j, Q_ij)` with `i ≤ j` (upper triangle), sorted; `½ xᵀQx` convention.
    pub q: Vec<(usize, usize, f64)>,
    /// Constant.
    pub offset: f64,
    /// True when the model maximises (the stored objective is its negation).
    pub negated: bool,
}

impl LoweredObjective {
    /// The model's objective value at `x` (sign restored).
    pub fn model_value(&self, x: &[f64]) -> f64 {
        let v = self.min_value(x);
        if self.negated {
            -v
        } else {
            v
        }
    }
    /// The value of the stored minimisation objective at `x`.
    pub fn min_value(&self, x: &[f64]) -> f64 {
        quadratic_objective(&self.c, &self.q, self.offset, x)
    }
}

/// `cᵀx + ½xᵀQx + offset` with `Q` as upper-triangle triplets (`i ≤ j`).
pub(crate) fn quadratic_objective(
    c: &[f64],
    q: &[(usize, usize, f64)],
    offset: f64,
    x: &[f64],
) -> f64 {
    let get = |k: usize| x.get(k).copied().unwrap_or(f64::NAN);
    let lin: f64 = c.iter().zip(x).map(|(c, x)| c * x).sum();
    let quad: f64 = q
        .iter()
        .map(|&(i, j, v)| {
            if i == j {
                0.5 * v * get(i) * get(i)
            } else {
                v * get(i) * get(j)
            }
        })
        .sum();
    lin + quad + offset
}

/// A model after every reformulation pass: columns, linear rows, cones, objective.
#[derive(Clone, Debug, PartialEq)]
pub struct Lowered {
    /// Model name.
    pub name: String,
    /// One per model variable, same order.
    pub columns: Vec<Column>,
    /// Linear rows, in constraint order (a reformulation's rows stay together).
    pub rows: Vec<Row>,
    /// Cones, in constraint order.
    pub cones: Vec<LoweredCone>,
    /// The objective (minimisation form).
    pub objective: LoweredObjective,
}

fn affine(e: &crate::expr::LinExpr, scale: f64) -> AffineRow {
    AffineRow {
        coeffs: canonical(e.terms().map(|(v, a)| (v.index(), a * scale)).collect()),
        constant: e.constant_term() * scale,
    }
}

/// Runs the pass chain on `model`.
pub fn lower(model: &Model) -> Result<Lowered> {
    let columns = model
        .vars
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
    for entry in &model.constraints {
        let name = entry.name.as_str();
        match &entry.kind {
            ConstraintKind::Linear(c) => {
                let coeffs = c.expr.terms().map(|(v, a)| (v.index(), a)).collect();
                rows.push(Row::new(
                    coeffs,
                    c.lo,
                    c.hi,
                    Provenance::new(name, Pass::Direct, "linear"),
                ));
            }
            ConstraintKind::Implication(imp) => rows.extend(imp.lower(model, name)?),
            ConstraintKind::Segment(sel) => rows.extend(sel.lower(model, name)?),
            ConstraintKind::Product(p) => rows.extend(p.lower(model, name)?),
            ConstraintKind::IntegerSquare(sq) => rows.extend(sq.lower(name)),
            ConstraintKind::Cone(cone) => {
                let lowered = match cone {
                    Cone::SecondOrder { t, entries } => std::iter::once(affine(t, 1.0))
                        .chain(entries.iter().map(|e| affine(e, 1.0)))
                        .collect(),
                    Cone::RotatedSecondOrder { u, v, entries } => {
                        let sum = u.clone() + v.clone();
                        let diff = u.clone() - v.clone();
                        let mut r = vec![affine(&sum, 1.0), affine(&diff, 1.0)];
                        r.extend(entries.iter().map(|e| affine(e, std::f64::consts::SQRT_2)));
                        r
                    }
                };
                let role = if matches!(cone, Cone::SecondOrder { .. }) {
                    "soc"
                } else {
                    "rotated-soc"
                };
                cones.push(LoweredCone {
                    rows: lowered,
                    origin: Provenance::new(name, Pass::Cone, role),
                });
            }
        }
    }
    let obj = &model.objective;
    let negated = obj.sense == ObjectiveSense::Maximize;
    let sign = if negated { -1.0 } else { 1.0 };
    let mut c = vec![0.0; model.num_vars()];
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
    Ok(Lowered {
        name: model.name.clone(),
        columns,
        rows,
        cones,
        objective: LoweredObjective {
            c,
            q,
            offset: sign * obj.expr.linear().constant_term(),
            negated,
        },
    })
}

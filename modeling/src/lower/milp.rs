//! [`MilpForm`]: the HiGHS-shaped matrix form of a model without cones.
//!
//! ```text
//! minimise   cᵀx + ½ xᵀQx + offset
//! subject to row_lo ≤ A x ≤ row_hi,   col_lo ≤ x ≤ col_hi,   x_j ∈ ℤ for integrality[j]
//! ```
//!
//! `A` is CSC; `Q` is given as upper-triangle triplets (`i ≤ j`), `½xᵀQx` convention (so `x²` has
//! `Q_ii = 2`). A maximised model is stored negated (`negated = true`). Row and column names are
//! unique and free of whitespace, so LP/MPS files carry them verbatim.

use super::chain::lower;
use crate::error::{ModelError, Result};
use crate::ir::lowered::Lowered;
use crate::ir::objective::{quadratic_objective, restore_sense};
use crate::ir::provenance::Provenance;
use crate::ir::sparse::CscMatrix;
use crate::model::Model;
use crate::text::unique::UniqueNames;
use indexmap::IndexMap;

/// A model lowered to `min cᵀx + ½xᵀQx` over linear rows, bounds and integrality.
#[derive(Clone, Debug, PartialEq)]
pub struct MilpForm {
    /// Model name.
    pub name: String,
    /// Linear objective, one per column.
    pub c: Vec<f64>,
    /// Upper-triangle Hessian triplets `(i, j, Q_ij)`, `i ≤ j`, sorted.
    pub q: Vec<(usize, usize, f64)>,
    /// Objective constant.
    pub offset: f64,
    /// True when the model maximises and `c`, `q`, `offset` are negated.
    pub negated: bool,
    /// Constraint matrix, `rows × cols`.
    pub a: CscMatrix,
    /// Row lower sides.
    pub row_lo: Vec<f64>,
    /// Row upper sides.
    pub row_hi: Vec<f64>,
    /// Column lower bounds.
    pub col_lo: Vec<f64>,
    /// Column upper bounds.
    pub col_hi: Vec<f64>,
    /// Integer (or binary) columns.
    pub integrality: Vec<bool>,
    /// Unique column names.
    pub col_names: Vec<String>,
    /// Unique row names.
    pub row_names: Vec<String>,
    /// Provenance of each row.
    pub row_origin: Vec<Provenance>,
}

/// Unique, whitespace-free row names: the source name when it produced one row, else
/// `source#role`, with `#k` appended on any remaining clash ([`UniqueNames`] with `#`).
pub(crate) fn row_names(origins: &[&Provenance]) -> Vec<String> {
    let mut per_source: IndexMap<&str, usize> = IndexMap::new();
    for o in origins {
        *per_source.entry(o.source.as_str()).or_insert(0) += 1;
    }
    let mut names = UniqueNames::new("#");
    origins
        .iter()
        .map(|o| {
            if per_source[o.source.as_str()] == 1 {
                names.claim(&o.source)
            } else {
                names.claim(&format!("{}#{}", o.source, o.role))
            }
        })
        .collect()
}

impl MilpForm {
    /// Lowers `model` (fails if it has cones).
    pub fn from_model(model: &Model) -> Result<Self> {
        Self::from_lowered(&lower(model)?)
    }

    /// Builds the form from an already lowered model.
    pub fn from_lowered(l: &Lowered) -> Result<Self> {
        if let Some(c) = l.cones.first() {
            return Err(ModelError::Lowering {
                form: "MilpForm",
                message: format!(
                    "cone constraint `{}` has no linear form (use ConicForm)",
                    c.origin.source
                ),
            });
        }
        let n = l.columns.len();
        let mut trip = Vec::new();
        for (i, r) in l.rows.iter().enumerate() {
            for &(j, a) in &r.coeffs {
                trip.push((i, j, a));
            }
        }
        let origins: Vec<&Provenance> = l.rows.iter().map(|r| &r.origin).collect();
        Ok(MilpForm {
            name: l.name.clone(),
            c: l.objective.c.clone(),
            q: l.objective.q.clone(),
            offset: l.objective.offset,
            negated: l.objective.negated,
            a: CscMatrix::from_triplets(l.rows.len(), n, &trip, false),
            row_lo: l.rows.iter().map(|r| r.lo).collect(),
            row_hi: l.rows.iter().map(|r| r.hi).collect(),
            col_lo: l.columns.iter().map(|c| c.lo).collect(),
            col_hi: l.columns.iter().map(|c| c.hi).collect(),
            integrality: l.columns.iter().map(|c| c.kind.is_integral()).collect(),
            col_names: l.columns.iter().map(|c| c.name.clone()).collect(),
            row_names: row_names(&origins),
            row_origin: l.rows.iter().map(|r| r.origin.clone()).collect(),
        })
    }

    /// Number of columns.
    pub fn num_cols(&self) -> usize {
        self.c.len()
    }
    /// Number of rows.
    pub fn num_rows(&self) -> usize {
        self.row_lo.len()
    }
    /// True if the objective has a quadratic part.
    pub fn is_quadratic(&self) -> bool {
        !self.q.is_empty()
    }
    /// True if any column is integer.
    pub fn has_integers(&self) -> bool {
        self.integrality.iter().any(|&b| b)
    }
    /// The Hessian as a CSC matrix holding the **lower** triangle (HiGHS's triangular format).
    pub fn hessian_lower_csc(&self) -> CscMatrix {
        let t: Vec<(usize, usize, f64)> = self.q.iter().map(|&(i, j, v)| (j, i, v)).collect();
        CscMatrix::from_triplets(self.num_cols(), self.num_cols(), &t, false)
    }
    /// The stored (minimisation) objective at `x`.
    pub fn min_objective(&self, x: &[f64]) -> f64 {
        quadratic_objective(&self.c, &self.q, self.offset, x)
    }
    /// The model's objective at `x` (sign restored for maximisation).
    pub fn model_objective(&self, x: &[f64]) -> f64 {
        restore_sense(self.min_objective(x), self.negated)
    }
}

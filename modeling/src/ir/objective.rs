//! The lowered objective, always a **minimisation** `cᵀx + ½ xᵀQx + offset` (`Q` as
//! upper-triangle triplets, so `x²` has `Q_ii = 2`). A maximised model is stored negated; the one
//! place that turns a value of the stored objective back into the model's sense is
//! [`restore_sense`].

/// The model's sense of a value `v` of a lowered **minimisation** objective: `−v` when the model
/// maximises (`negated`: the lowered objective is the negation of the model's), else `v`. The
/// one place every form, backend and engine restores the sign of a maximised objective (values,
/// bounds, root bounds, log lines).
pub fn restore_sense(v: f64, negated: bool) -> f64 {
    if negated {
        -v
    } else {
        v
    }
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
        restore_sense(self.min_value(x), self.negated)
    }
    /// The value of the stored minimisation objective at `x`.
    pub fn min_value(&self, x: &[f64]) -> f64 {
        quadratic_objective(&self.c, &self.q, self.offset, x)
    }
}

/// `cᵀx + ½xᵀQx + offset` with `Q` as upper-triangle triplets (`i ≤ j`).
pub fn quadratic_objective(c: &[f64], q: &[(usize, usize, f64)], offset: f64, x: &[f64]) -> f64 {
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

//! Lowered rows: `lo ≤ Σ a_j x_j ≤ hi` and affine functions `Σ a_j x_j + c`, both over column
//! indices with coefficients in the canonical order (sorted by column, duplicates merged, zeros
//! dropped), so equal models lower to byte-identical matrices.

use super::provenance::Provenance;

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

/// Merges duplicate columns, drops zeros, sorts by column: the canonical order.
pub fn canonical(mut coeffs: Vec<(usize, f64)>) -> Vec<(usize, f64)> {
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

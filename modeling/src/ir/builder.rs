//! [`RowBuilder`]: what a reformulation lowers into. It knows the declaration being lowered
//! (its name, the source of every row) and the reformulation's [`Pass`], so a reformulation
//! only states each row's coefficients, sides and role; the provenance is stamped for it.

use super::provenance::{Pass, Provenance};
use super::row::Row;

/// Collects the rows of one declaration (see the module docs).
pub struct RowBuilder<'a> {
    rows: &'a mut Vec<Row>,
    source: &'a str,
    pass: Pass,
}

impl<'a> RowBuilder<'a> {
    /// A builder appending to `rows` the rows of declaration `source`, produced by `pass`.
    pub fn new(rows: &'a mut Vec<Row>, source: &'a str, pass: Pass) -> Self {
        RowBuilder { rows, source, pass }
    }
    /// The name of the declaration being lowered.
    pub fn source(&self) -> &'a str {
        self.source
    }
    /// The pass recorded on every row.
    pub fn pass(&self) -> Pass {
        self.pass
    }
    /// Provenance with this builder's pass, for rows of `source` (the declaration itself, or a
    /// part of it such as `name[k]`) with `role`.
    pub fn provenance(&self, source: &str, role: &str) -> Provenance {
        Provenance::new(source, self.pass, role)
    }
    /// Appends `lo ≤ coeffs·x ≤ hi` with role `role` of the declaration itself.
    pub fn row(&mut self, coeffs: Vec<(usize, f64)>, lo: f64, hi: f64, role: &str) {
        let origin = self.provenance(self.source, role);
        self.push(Row::new(coeffs, lo, hi, origin));
    }
    /// Appends a row with its own provenance.
    pub fn push(&mut self, row: Row) {
        self.rows.push(row);
    }
}

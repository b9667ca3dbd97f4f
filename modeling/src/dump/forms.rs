//! The canonical dumps of the two matrix forms: columns, the objective, then every row with its
//! provenance (`{source <pass:role> M=…}`) — for [`MilpForm`] `lo <= a·x <= hi`, for
//! [`ConicForm`] `a·x + s = b` with the cone of `s`.

use crate::lower::{ConeSpec, ConicForm, MilpForm};
use crate::text::number::num;
use crate::text::terms::{range, terms};
use std::fmt::Write;

fn col_terms(names: &[String], coeffs: &[(usize, f64)]) -> String {
    let pairs: Vec<(String, f64)> = coeffs.iter().map(|&(j, a)| (names[j].clone(), a)).collect();
    terms(&pairs, 0.0)
}

fn objective_lines(
    s: &mut String,
    names: &[String],
    c: &[f64],
    q: &[(usize, usize, f64)],
    offset: f64,
    negated: bool,
) {
    let _ = writeln!(
        s,
        "objective minimize{}",
        if negated {
            " (negated: the model maximises)"
        } else {
            ""
        }
    );
    let lin: Vec<(usize, f64)> = c
        .iter()
        .enumerate()
        .filter(|(_, v)| **v != 0.0)
        .map(|(j, v)| (j, *v))
        .collect();
    let _ = writeln!(
        s,
        "  c: {}",
        if lin.is_empty() {
            "0".into()
        } else {
            col_terms(names, &lin)
        }
    );
    if !q.is_empty() {
        let qs: Vec<String> = q
            .iter()
            .map(|&(i, j, v)| format!("({}, {}) {}", names[i], names[j], num(v)))
            .collect();
        let _ = writeln!(s, "  Q (upper, 1/2 x'Qx): {}", qs.join("; "));
    }
    let _ = writeln!(s, "  offset: {}", num(offset));
}

impl MilpForm {
    /// Canonical dump: columns, objective, then every row with its provenance.
    pub fn dump(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "milp-form {}: {} columns, {} rows, {} nonzeros",
            self.name,
            self.num_cols(),
            self.num_rows(),
            self.a.nnz()
        );
        let _ = writeln!(s, "columns");
        for j in 0..self.num_cols() {
            let kind = if self.integrality[j] { "int" } else { "cont" };
            let _ = writeln!(
                s,
                "  {j} {} {kind} [{}, {}]",
                self.col_names[j],
                num(self.col_lo[j]),
                num(self.col_hi[j])
            );
        }
        objective_lines(
            &mut s,
            &self.col_names,
            &self.c,
            &self.q,
            self.offset,
            self.negated,
        );
        let _ = writeln!(s, "rows");
        let rows = self.a.rows();
        for i in 0..self.num_rows() {
            let body = col_terms(&self.col_names, &rows[i]);
            let _ = writeln!(
                s,
                "  {i} {} {{{}}}: {}",
                self.row_names[i],
                self.row_origin[i],
                range(self.row_lo[i], self.row_hi[i], &body)
            );
        }
        s
    }
}

impl ConicForm {
    /// Canonical dump: columns, objective, cones, then every row `a·x + s = b` with its cone and provenance.
    pub fn dump(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "conic-form {}: {} columns, {} rows, {} nonzeros in A, {} in P",
            self.name,
            self.num_cols(),
            self.num_rows(),
            self.a.nnz(),
            self.p.nnz()
        );
        let _ = writeln!(s, "columns");
        for j in 0..self.num_cols() {
            let kind = if self.integrality[j] { "int" } else { "cont" };
            let _ = writeln!(s, "  {j} {} {kind}", self.col_names[j]);
        }
        let q: Vec<(usize, usize, f64)> = self.p.triplets();
        objective_lines(
            &mut s,
            &self.col_names,
            &self.q,
            &q,
            self.offset,
            self.negated,
        );
        let cones: Vec<String> = self
            .cones
            .iter()
            .map(|c| match c {
                ConeSpec::Zero(d) => format!("zero({d})"),
                ConeSpec::Nonnegative(d) => format!("nonneg({d})"),
                ConeSpec::SecondOrder(d) => format!("soc({d})"),
            })
            .collect();
        let _ = writeln!(s, "cones {}", cones.join(" x "));
        let _ = writeln!(s, "rows (a.x + s = b)");
        let rows = self.a.rows();
        let mut cone_of = Vec::with_capacity(self.num_rows());
        for c in &self.cones {
            let tag = match c {
                ConeSpec::Zero(_) => "zero",
                ConeSpec::Nonnegative(_) => "nonneg",
                ConeSpec::SecondOrder(_) => "soc",
            };
            cone_of.extend(std::iter::repeat_n(tag, c.dim()));
        }
        for i in 0..self.num_rows() {
            let body = if rows[i].is_empty() {
                "0".to_string()
            } else {
                col_terms(&self.col_names, &rows[i])
            };
            let _ = writeln!(
                s,
                "  {i} {} {{{}}}: {body} | b = {}",
                cone_of[i],
                self.row_origin[i],
                num(self.b[i])
            );
        }
        s
    }
}

//! Canonical, human-readable text dumps of a model and of its lowered forms, stable across runs
//! (terms in column order, numbers in a fixed format), made for insta snapshots and bug reports.

use crate::constraint::Cone;
use crate::expr::{LinExpr, QuadExpr};
use crate::lower::{ConeSpec, ConicForm, MilpForm};
use crate::model::{ConstraintKind, Model, ObjectiveSense};
use crate::reform::implication::Activation;
use std::fmt::Write;

/// A number in the dumps' fixed format: rounded to 12 significant digits, integers without a
/// fraction, `inf`/`-inf`, shortest decimal otherwise, scientific outside `[1e-4, 1e15)`.
/// (LP/MPS writers use the exact value.)
pub fn num(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if v == f64::INFINITY {
        return "inf".into();
    }
    if v == f64::NEG_INFINITY {
        return "-inf".into();
    }
    if v.is_nan() {
        return "NaN".into();
    }
    // 12 significant digits: hides round-off noise (0.30000000000000004 → 0.3) and stays stable.
    let v: f64 = format!("{v:.11e}").parse().unwrap_or(v);
    let a = v.abs();
    if (1e-4..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// A number written exactly (shortest decimal that round-trips), for LP/MPS files.
pub fn exact_num(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.is_infinite() {
        if v > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        }
    } else {
        let a = v.abs();
        if (1e-4..1e15).contains(&a) {
            format!("{v}")
        } else {
            format!("{v:e}")
        }
    }
}

fn terms(pairs: &[(String, f64)], constant: f64) -> String {
    let pairs: Vec<&(String, f64)> = pairs.iter().filter(|(_, a)| *a != 0.0).collect();
    let mut s = String::new();
    for (k, (name, a)) in pairs.iter().enumerate() {
        let (sign, mag) = if *a < 0.0 { ("-", -a) } else { ("+", *a) };
        if k == 0 {
            if sign == "-" {
                s.push('-');
            }
        } else {
            let _ = write!(s, " {sign} ");
        }
        if mag == 1.0 {
            s.push_str(name);
        } else {
            let _ = write!(s, "{} {}", num(mag), name);
        }
    }
    if constant != 0.0 || pairs.is_empty() {
        if pairs.is_empty() {
            s.push_str(&num(constant));
        } else if constant < 0.0 {
            let _ = write!(s, " - {}", num(-constant));
        } else {
            let _ = write!(s, " + {}", num(constant));
        }
    }
    s
}

/// `2 x + y - 1` with the model's variable names, terms in column order.
pub fn lin_expr(model: &Model, e: &LinExpr) -> String {
    let pairs: Vec<(String, f64)> = e
        .sorted_terms()
        .into_iter()
        .map(|(v, a)| (model.var_name(v).to_string(), a))
        .collect();
    terms(&pairs, e.constant_term())
}

/// Quadratic expression: the affine part, then `[ q x*y + … ]`.
pub fn quad_expr(model: &Model, e: &QuadExpr) -> String {
    let q: Vec<(String, f64)> = e
        .sorted_quad_terms()
        .into_iter()
        .map(|((a, b), k)| {
            let n = if a == b {
                format!("{}^2", model.var_name(a))
            } else {
                format!("{}*{}", model.var_name(a), model.var_name(b))
            };
            (n, k)
        })
        .collect();
    let lin = lin_expr(model, e.linear());
    if q.is_empty() {
        lin
    } else {
        format!("{lin} + [ {} ]", terms(&q, 0.0))
    }
}

fn range(lo: f64, hi: f64, body: &str) -> String {
    if lo == hi {
        format!("{body} = {}", num(hi))
    } else if lo == f64::NEG_INFINITY {
        format!("{body} <= {}", num(hi))
    } else if hi == f64::INFINITY {
        format!("{body} >= {}", num(lo))
    } else {
        format!("{} <= {body} <= {}", num(lo), num(hi))
    }
}

impl Model {
    /// The canonical dump of the declared model (before lowering). Big-M values are the ones the
    /// lowering will use.
    pub fn dump(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "model {} ({})", self.name, self.class());
        let sense = if self.objective.sense == ObjectiveSense::Minimize {
            "minimize"
        } else {
            "maximize"
        };
        let _ = writeln!(s, "{sense} {}", quad_expr(self, &self.objective.expr));
        let _ = writeln!(s, "variables {}", self.vars.len());
        for d in &self.vars {
            let origin = d
                .origin
                .as_ref()
                .map(|o| format!("  (from {o})"))
                .unwrap_or_default();
            let _ = writeln!(
                s,
                "  {} {} [{}, {}]{origin}",
                d.name,
                d.kind.tag(),
                num(d.lo),
                num(d.hi)
            );
        }
        let _ = writeln!(s, "constraints {}", self.constraints.len());
        for c in &self.constraints {
            let head = format!("  {} ({}, {}):", c.name, c.group, c.kind.kind_name());
            let body = match &c.kind {
                ConstraintKind::Linear(l) => range(l.lo, l.hi, &lin_expr(self, &l.expr)),
                ConstraintKind::Cone(Cone::SecondOrder { t, entries }) => {
                    let e: Vec<String> = entries.iter().map(|e| lin_expr(self, e)).collect();
                    format!("||({})|| <= {}", e.join(", "), lin_expr(self, t))
                }
                ConstraintKind::Cone(Cone::RotatedSecondOrder { u, v, entries }) => {
                    let e: Vec<String> = entries.iter().map(|e| lin_expr(self, e)).collect();
                    format!(
                        "||({})||^2 <= 2 ({}) ({}), both >= 0",
                        e.join(", "),
                        lin_expr(self, u),
                        lin_expr(self, v)
                    )
                }
                ConstraintKind::Implication(i) => {
                    let z = self.var_name(i.indicator);
                    let act = if i.activation == Activation::OnOne {
                        1
                    } else {
                        0
                    };
                    let m = match i.big_m(self, &c.name) {
                        Ok(m) => {
                            let mut parts = Vec::new();
                            if let Some(u) = m.upper {
                                parts.push(format!("M+={}", num(u)));
                            }
                            if let Some(l) = m.lower {
                                parts.push(format!("M-={}", num(l)));
                            }
                            let how = if i.explicit_m.is_some() {
                                "explicit"
                            } else {
                                "derived"
                            };
                            format!("  [{how} {}]", parts.join(" "))
                        }
                        Err(e) => format!("  [{e}]"),
                    };
                    format!(
                        "{z} = {act} => {}{m}",
                        range(
                            i.constraint.lo,
                            i.constraint.hi,
                            &lin_expr(self, &i.constraint.expr)
                        )
                    )
                }
                ConstraintKind::Segment(sel) => {
                    let mut b = format!(
                        "{} = f({}) by {}, {} segment(s)",
                        self.var_name(sel.y),
                        self.var_name(sel.x),
                        sel.formulation.name(),
                        sel.segments.len()
                    );
                    for (k, seg) in sel.segments.iter().enumerate() {
                        let _ = write!(
                            b,
                            "\n      {}: {} in [{}, {}] => {} = {}",
                            self.var_name(sel.selectors[k]),
                            self.var_name(sel.x),
                            num(seg.lo),
                            num(seg.hi),
                            self.var_name(sel.y),
                            terms(
                                &[(self.var_name(sel.x).to_string(), seg.slope)],
                                seg.intercept
                            )
                        );
                    }
                    b
                }
                ConstraintKind::IntegerSquare(sq) => {
                    format!(
                        "{} = ({})^2 for integer values in [{}, {}]",
                        self.var_name(sq.tau),
                        lin_expr(self, &sq.expr),
                        sq.lo,
                        sq.hi
                    )
                }
                ConstraintKind::Product(p) => {
                    let how = match p.b_bounds {
                        None => "binary x binary".to_string(),
                        Some((l, u)) => format!("binary x [{}, {}]", num(l), num(u)),
                    };
                    format!(
                        "{} = {} * {}  ({how})",
                        self.var_name(p.w),
                        self.var_name(p.a),
                        self.var_name(p.b)
                    )
                }
            };
            let _ = writeln!(s, "{head} {body}");
        }
        s
    }
}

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
        let rows = row_coeffs(&self.a);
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

/// Row-wise view of a CSC matrix.
pub(crate) fn row_coeffs(a: &crate::lower::CscMatrix) -> Vec<Vec<(usize, f64)>> {
    let mut rows = vec![Vec::new(); a.nrows];
    for (i, j, v) in a.triplets() {
        rows[i].push((j, v));
    }
    rows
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
        let rows = row_coeffs(&self.a);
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

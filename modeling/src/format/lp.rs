//! CPLEX LP writer.
//!
//! Objective `cᵀx + ½xᵀQx + offset` is written as `obj: c·x + [ Q_ii x_i ^ 2 + 2 Q_ij x_i * x_j ] / 2
//! + offset`; a range `lo ≤ a·x ≤ hi` as two rows `name#lo`, `name#hi` (readers disagree on double
//! inequalities); bounds explicitly unless `[0, +∞)`; integer columns
//! under `General`, binaries under `Binary`.

use crate::dump::exact_num as num;
use crate::lower::MilpForm;
use crate::model::Model;
use std::fmt::Write;

fn lp_num(v: f64) -> String {
    if v == f64::INFINITY {
        "+inf".into()
    } else if v == f64::NEG_INFINITY {
        "-inf".into()
    } else {
        num(v)
    }
}

fn linear(names: &[String], coeffs: &[(usize, f64)]) -> String {
    if coeffs.is_empty() {
        return "0 ".to_string() + names.first().map(String::as_str).unwrap_or("");
    }
    let mut s = String::new();
    for (k, &(j, a)) in coeffs.iter().enumerate() {
        let sign = if a < 0.0 { "-" } else { "+" };
        if k > 0 || a < 0.0 {
            let _ = write!(s, "{sign} ");
        }
        let _ = write!(s, "{} {} ", num(a.abs()), names[j]);
    }
    s.trim_end().to_string()
}

/// Characters LP readers accept in names besides ASCII letters and digits (the intersection of
/// CPLEX's list and what HiGHS's LP lexer reads as part of an identifier).
const LP_NAME_CHARS: &str = "_.!\"#$%&()/,;?@'{}|~";

/// LP-safe, unique versions of `names`: every other character becomes `_`, a name that starts
/// with a digit, `.`, or looks like a number gets a `_` prefix, clashes get `_2`, `_3`, ….
pub fn lp_names(names: &[String]) -> Vec<String> {
    let mut given = indexmap::IndexSet::new();
    names
        .iter()
        .map(|n| {
            let mut base: String = n
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || LP_NAME_CHARS.contains(c) {
                        c
                    } else {
                        '_'
                    }
                })
                .collect();
            let starts_bad = base
                .chars()
                .next()
                .is_none_or(|c| c.is_ascii_digit() || c == '.');
            let looks_numeric =
                base.starts_with(['e', 'E']) && base[1..].chars().all(|c| c.is_ascii_digit());
            let reserved =
                ["free", "inf", "infinity"].contains(&base.to_ascii_lowercase().as_str());
            if starts_bad || looks_numeric || reserved {
                base.insert(0, '_');
            }
            let mut name = base.clone();
            let mut k = 1;
            while given.contains(&name) {
                k += 1;
                name = format!("{base}_{k}");
            }
            given.insert(name.clone());
            name
        })
        .collect()
}

/// Writes `form` as CPLEX LP text. Names are made LP-safe with [`lp_names`]; every renamed
/// column or row is listed in a comment at the top (`\ name LP_NAME = ORIGINAL`).
pub fn write_lp(form: &MilpForm) -> String {
    let names = &lp_names(&form.col_names);
    // LP readers disagree on `lo <= a·x <= hi` (HiGHS rejects it): a range becomes two rows,
    // `name#lo` and `name#hi`.
    let rows = crate::dump::row_coeffs(&form.a);
    let mut orig_rows: Vec<String> = Vec::new();
    let mut bodies: Vec<String> = Vec::new();
    for i in 0..form.num_rows() {
        let body = linear(names, &rows[i]);
        let (lo, hi) = (form.row_lo[i], form.row_hi[i]);
        let orig = &form.row_names[i];
        let mut push = |name: String, line: String| {
            orig_rows.push(name);
            bodies.push(line);
        };
        if lo == hi {
            push(orig.clone(), format!("{body} = {}", lp_num(hi)));
        } else if lo == f64::NEG_INFINITY && hi == f64::INFINITY {
            push(orig.clone(), format!("{body} >= -inf"));
        } else if lo == f64::NEG_INFINITY {
            push(orig.clone(), format!("{body} <= {}", lp_num(hi)));
        } else if hi == f64::INFINITY {
            push(orig.clone(), format!("{body} >= {}", lp_num(lo)));
        } else {
            push(format!("{orig}#lo"), format!("{body} >= {}", lp_num(lo)));
            push(format!("{orig}#hi"), format!("{body} <= {}", lp_num(hi)));
        }
    }
    let row_names = lp_names(&orig_rows);
    let row_lines: Vec<(String, String)> = row_names.iter().cloned().zip(bodies).collect();
    let mut s = String::new();
    let _ = writeln!(s, "\\ strider model {}", form.name);
    for (safe, orig) in names
        .iter()
        .zip(&form.col_names)
        .chain(row_names.iter().zip(&orig_rows))
    {
        if safe != orig {
            let _ = writeln!(s, "\\ name {safe} = {orig}");
        }
    }
    if form.negated {
        let _ = writeln!(
            s,
            "\\ the model maximises; this file minimises the negated objective"
        );
    }
    let _ = writeln!(s, "Minimize");
    let lin: Vec<(usize, f64)> = form
        .c
        .iter()
        .enumerate()
        .filter(|(_, v)| **v != 0.0)
        .map(|(j, v)| (j, *v))
        .collect();
    let mut obj = if lin.is_empty() {
        String::new()
    } else {
        linear(names, &lin)
    };
    if !form.q.is_empty() {
        let mut q = String::new();
        for (k, &(i, j, v)) in form.q.iter().enumerate() {
            let coef = if i == j { v } else { 2.0 * v };
            let sign = if coef < 0.0 { "-" } else { "+" };
            if k > 0 || coef < 0.0 {
                let _ = write!(q, "{sign} ");
            }
            if i == j {
                let _ = write!(q, "{} {} ^ 2 ", num(coef.abs()), names[i]);
            } else {
                let _ = write!(q, "{} {} * {} ", num(coef.abs()), names[i], names[j]);
            }
        }
        if !obj.is_empty() {
            obj.push_str(" + ");
        }
        let _ = write!(obj, "[ {}] / 2", q);
    }
    if form.offset != 0.0 {
        let sign = if form.offset < 0.0 { "-" } else { "+" };
        if obj.is_empty() {
            let _ = write!(
                obj,
                "{}{}",
                if form.offset < 0.0 { "-" } else { "" },
                num(form.offset.abs())
            );
        } else {
            let _ = write!(obj, " {sign} {}", num(form.offset.abs()));
        }
    }
    if obj.is_empty() {
        obj = format!("0 {}", names.first().map(String::as_str).unwrap_or(""));
    }
    let _ = writeln!(s, " obj: {obj}");
    let _ = writeln!(s, "Subject To");
    for (n, line) in &row_lines {
        let _ = writeln!(s, " {n}: {line}");
    }
    let _ = writeln!(s, "Bounds");
    for j in 0..form.num_cols() {
        let (lo, hi) = (form.col_lo[j], form.col_hi[j]);
        let n = &names[j];
        if lo == hi {
            let _ = writeln!(s, " {n} = {}", lp_num(lo));
        } else if lo == f64::NEG_INFINITY && hi == f64::INFINITY {
            let _ = writeln!(s, " {n} free");
        } else if lo != 0.0 || hi != f64::INFINITY {
            let _ = writeln!(s, " {} <= {n} <= {}", lp_num(lo), lp_num(hi));
        }
    }
    let ints: Vec<&str> = (0..form.num_cols())
        .filter(|&j| form.integrality[j] && !(form.col_lo[j] == 0.0 && form.col_hi[j] == 1.0))
        .map(|j| names[j].as_str())
        .collect();
    let bins: Vec<&str> = (0..form.num_cols())
        .filter(|&j| form.integrality[j] && form.col_lo[j] == 0.0 && form.col_hi[j] == 1.0)
        .map(|j| names[j].as_str())
        .collect();
    if !ints.is_empty() {
        let _ = writeln!(s, "General\n {}", ints.join(" "));
    }
    if !bins.is_empty() {
        let _ = writeln!(s, "Binary\n {}", bins.join(" "));
    }
    let _ = writeln!(s, "End");
    s
}

impl Model {
    /// The model as CPLEX LP text (fails for models with cones).
    pub fn to_lp(&self) -> crate::Result<String> {
        Ok(write_lp(&MilpForm::from_model(self)?))
    }
}

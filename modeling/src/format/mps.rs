//! Free-format MPS writer and reader.
//!
//! Sections: `NAME`, `ROWS` (`N obj`, then `E`/`L`/`G` rows), `COLUMNS` (integers between
//! `MARKER INTORG`/`INTEND`), `RHS` (the objective's RHS is the **negated** offset, the usual
//! convention), `RANGES` (a two-sided row is a `G` row with `R = hi − lo`), `BOUNDS` (explicit for
//! every column that is not `[0, +∞)` and for every integer column), `QUADOBJ` (one triangle,
//! `½xᵀQx`). Infinite values are written as `1e30`; the reader treats `|v| ≥ 1e30` as infinite
//! in bounds and right-hand sides, and rejects NaN anywhere, infinite matrix and objective
//! coefficients, and a range that leaves a row without an interval (`-1e30` ± `1e30`).

use super::milp_model::milp_to_model;
use crate::error::{ModelError, Result};
use crate::ir::provenance::{Pass, Provenance};
use crate::ir::sparse::CscMatrix;
use crate::lower::MilpForm;
use crate::model::Model;
use crate::text::number::{exact_num as num, exact_num_or_infinite};
use indexmap::IndexMap;
use std::fmt::Write;

const INF: f64 = 1e30;

/// A number in an MPS file: exact, with `±1e30` for `±∞`.
fn mnum(v: f64) -> String {
    exact_num_or_infinite(v, "1e30", "-1e30")
}

/// Writes `form` as free MPS text.
pub fn write_mps(form: &MilpForm) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "* strider model {}", form.name);
    if form.negated {
        let _ = writeln!(
            s,
            "* the model maximises; this file minimises the negated objective"
        );
    }
    let _ = writeln!(
        s,
        "NAME {}",
        if form.name.contains(char::is_whitespace) || form.name.is_empty() {
            "model"
        } else {
            &form.name
        }
    );
    let _ = writeln!(s, "ROWS");
    // The objective row's name must not be a constraint's.
    let mut obj = String::from("obj");
    while form.row_names.contains(&obj) {
        obj.push('_');
    }
    let _ = writeln!(s, " N {obj}");
    let kinds: Vec<char> = (0..form.num_rows())
        .map(|i| {
            let (lo, hi) = (form.row_lo[i], form.row_hi[i]);
            if lo == hi {
                'E'
            } else if lo == f64::NEG_INFINITY && hi.is_finite() {
                'L'
            } else {
                'G'
            }
        })
        .collect();
    for i in 0..form.num_rows() {
        let _ = writeln!(s, " {} {}", kinds[i], form.row_names[i]);
    }
    let _ = writeln!(s, "COLUMNS");
    let mut in_int = false;
    let mut marker = 0;
    for j in 0..form.num_cols() {
        if form.integrality[j] != in_int {
            let tag = if form.integrality[j] {
                "INTORG"
            } else {
                "INTEND"
            };
            let _ = writeln!(s, " MARKER{marker} 'MARKER' '{tag}'");
            marker += 1;
            in_int = form.integrality[j];
        }
        let name = &form.col_names[j];
        let mut wrote = false;
        if form.c[j] != 0.0 {
            let _ = writeln!(s, " {name} {obj} {}", num(form.c[j]));
            wrote = true;
        }
        for k in form.a.col_ptr[j]..form.a.col_ptr[j + 1] {
            let _ = writeln!(
                s,
                " {name} {} {}",
                form.row_names[form.a.row_idx[k]],
                num(form.a.values[k])
            );
            wrote = true;
        }
        if !wrote {
            let _ = writeln!(s, " {name} {obj} 0");
        }
    }
    if in_int {
        let _ = writeln!(s, " MARKER{marker} 'MARKER' 'INTEND'");
    }
    let _ = writeln!(s, "RHS");
    if form.offset != 0.0 {
        let _ = writeln!(s, " RHS {obj} {}", num(-form.offset));
    }
    for i in 0..form.num_rows() {
        let rhs = match kinds[i] {
            'L' | 'E' => form.row_hi[i],
            _ => form.row_lo[i],
        };
        if rhs != 0.0 {
            let _ = writeln!(s, " RHS {} {}", form.row_names[i], mnum(rhs));
        }
    }
    let ranged: Vec<usize> = (0..form.num_rows())
        .filter(|&i| kinds[i] == 'G' && form.row_lo[i].is_finite() && form.row_hi[i].is_finite())
        .collect();
    if !ranged.is_empty() {
        let _ = writeln!(s, "RANGES");
        for i in ranged {
            let _ = writeln!(
                s,
                " RNG {} {}",
                form.row_names[i],
                num(form.row_hi[i] - form.row_lo[i])
            );
        }
    }
    let _ = writeln!(s, "BOUNDS");
    for j in 0..form.num_cols() {
        let (lo, hi) = (form.col_lo[j], form.col_hi[j]);
        let n = &form.col_names[j];
        if form.integrality[j] && lo == 0.0 && hi == 1.0 {
            let _ = writeln!(s, " BV BND {n}");
        } else if lo == hi {
            let _ = writeln!(s, " FX BND {n} {}", num(lo));
        } else if lo == f64::NEG_INFINITY && hi == f64::INFINITY {
            let _ = writeln!(s, " FR BND {n}");
        } else {
            if lo == f64::NEG_INFINITY {
                let _ = writeln!(s, " MI BND {n}");
            } else if lo != 0.0 || form.integrality[j] {
                let _ = writeln!(s, " LO BND {n} {}", num(lo));
            }
            if hi.is_finite() {
                let _ = writeln!(s, " UP BND {n} {}", num(hi));
            } else if form.integrality[j] {
                let _ = writeln!(s, " PL BND {n}");
            }
        }
    }
    if !form.q.is_empty() {
        let _ = writeln!(s, "QUADOBJ");
        for &(i, j, v) in &form.q {
            let _ = writeln!(s, " {} {} {}", form.col_names[i], form.col_names[j], num(v));
        }
    }
    let _ = writeln!(s, "ENDATA");
    s
}

impl Model {
    /// The model as free MPS text (fails for models with cones).
    pub fn to_mps(&self) -> Result<String> {
        Ok(write_mps(&MilpForm::from_model(self)?))
    }
}

fn parse_num(tok: &str, line: usize) -> Result<f64> {
    let v: f64 = tok
        .parse()
        .ok()
        .filter(|v: &f64| !v.is_nan())
        .ok_or_else(|| ModelError::Parse {
            format: "MPS",
            line,
            message: format!("`{tok}` is not a number"),
        })?;
    Ok(if v >= INF {
        f64::INFINITY
    } else if v <= -INF {
        f64::NEG_INFINITY
    } else {
        v
    })
}

/// A matrix or objective coefficient: a number with `|v| < 1e30` (infinite ones have no meaning).
fn parse_coef(tok: &str, line: usize) -> Result<f64> {
    let v = parse_num(tok, line)?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ModelError::Parse {
            format: "MPS",
            line,
            message: format!("coefficient `{tok}` is infinite (|v| >= 1e30)"),
        })
    }
}

/// Reads free MPS text (or fixed MPS whose names have no spaces) into a [`MilpForm`] (rows in
/// file order, columns in first-appearance order).
///
/// Sections `NAME`, `OBJSENSE` (`MAX`/`MAXIMIZE` on the same or the next line), `ROWS`,
/// `COLUMNS` (integer `MARKER`s), `RHS` (on the objective row: the negated offset), `RANGES`
/// (`E` rows: `[b, b + |R|]` for `R ≥ 0`, `[b + R, b]` for `R < 0`), `BOUNDS`, `QUADOBJ` (one
/// triangle) and `QMATRIX` (the full symmetric matrix; the lower triangle is dropped), `ENDATA`.
/// Bound types `UP LO FX FR MI PL BV LI UI`; the bound-set name may be omitted. Conventions: a
/// negative `UP` on a column whose lower bound was not set makes the lower bound −∞; an
/// integer column with no `BOUNDS` entry is binary. Semi-continuous bounds (`SC`, `SI`) are
/// rejected with an error naming the column.
pub fn read_mps(text: &str) -> Result<MilpForm> {
    let err = |line: usize, message: String| ModelError::Parse {
        format: "MPS",
        line,
        message,
    };
    let mut name = String::from("model");
    let mut section = "";
    let mut obj_row: Option<String> = None;
    let mut rows: IndexMap<String, (char, f64, f64)> = IndexMap::new(); // kind, lo, hi
    let mut cols: IndexMap<String, usize> = IndexMap::new();
    let mut c: Vec<f64> = Vec::new();
    let mut integ: Vec<bool> = Vec::new();
    let mut lo: Vec<f64> = Vec::new();
    let mut hi: Vec<f64> = Vec::new();
    let mut bounded: Vec<bool> = Vec::new();
    let mut lo_set: Vec<bool> = Vec::new();
    let mut trip: Vec<(usize, usize, f64)> = Vec::new();
    let mut q: Vec<(usize, usize, f64)> = Vec::new();
    let mut rhs: IndexMap<String, f64> = IndexMap::new();
    let mut ranges: IndexMap<String, (f64, usize)> = IndexMap::new(); // value, line
    let mut in_int = false;
    let mut offset = 0.0;
    let mut maximize = false;
    for (ln0, raw) in text.lines().enumerate() {
        let ln = ln0 + 1;
        if raw.starts_with('*') || raw.trim().is_empty() {
            continue;
        }
        let toks: Vec<&str> = raw.split_whitespace().collect();
        if !raw.starts_with(' ') && !raw.starts_with('\t') {
            section = match toks[0] {
                "NAME" => {
                    if let Some(n) = toks.get(1) {
                        name = n.to_string();
                    }
                    "NAME"
                }
                "OBJSENSE" => {
                    if toks.get(1).is_some_and(|t| {
                        t.eq_ignore_ascii_case("MAX") || t.eq_ignore_ascii_case("MAXIMIZE")
                    }) {
                        maximize = true;
                    }
                    "OBJSENSE"
                }
                "ROWS" => "ROWS",
                "COLUMNS" => "COLUMNS",
                "RHS" => "RHS",
                "RANGES" => "RANGES",
                "BOUNDS" => "BOUNDS",
                "QUADOBJ" | "QMATRIX" => toks[0],
                "ENDATA" => break,
                other => return Err(err(ln, format!("unknown section `{other}`"))),
            };
            continue;
        }
        let mut col_index = |n: &str, integer: bool| -> usize {
            if let Some(&j) = cols.get(n) {
                return j;
            }
            let j = cols.len();
            cols.insert(n.to_string(), j);
            c.push(0.0);
            integ.push(integer);
            lo.push(0.0);
            hi.push(f64::INFINITY);
            bounded.push(false);
            lo_set.push(false);
            j
        };
        match section {
            "OBJSENSE" => {
                if toks[0].eq_ignore_ascii_case("MAX") || toks[0].eq_ignore_ascii_case("MAXIMIZE") {
                    maximize = true;
                }
            }
            "ROWS" => {
                if toks.len() < 2 {
                    return Err(err(ln, "ROWS entry needs a type and a name".into()));
                }
                let kind = toks[0].chars().next().unwrap_or('?').to_ascii_uppercase();
                match kind {
                    'N' => {
                        if obj_row.is_none() {
                            obj_row = Some(toks[1].to_string());
                        }
                    }
                    'E' | 'L' | 'G' => {
                        rows.insert(toks[1].to_string(), (kind, 0.0, 0.0));
                    }
                    _ => return Err(err(ln, format!("unknown row type `{}`", toks[0]))),
                }
            }
            "COLUMNS" => {
                if toks.len() >= 3
                    && toks[1].trim_matches('\'') == "MARKER"
                    && (toks[2].contains("INTORG") || toks[2].contains("INTEND"))
                {
                    in_int = toks[2].contains("INTORG");
                    continue;
                }
                if toks.len() < 3 || toks.len().is_multiple_of(2) {
                    return Err(err(
                        ln,
                        "COLUMNS entry needs a column and (row, value) pairs".into(),
                    ));
                }
                let j = col_index(toks[0], in_int);
                for pair in toks[1..].chunks(2) {
                    let v = parse_coef(pair[1], ln)?;
                    if Some(pair[0]) == obj_row.as_deref() {
                        c[j] += v;
                    } else if let Some(i) = rows.get_index_of(pair[0]) {
                        trip.push((i, j, v));
                    } else {
                        return Err(err(ln, format!("unknown row `{}`", pair[0])));
                    }
                }
            }
            "RHS" | "RANGES" => {
                let body = if toks.len() % 2 == 1 {
                    &toks[1..]
                } else {
                    &toks[..]
                };
                for pair in body.chunks(2) {
                    if pair.len() < 2 {
                        return Err(err(ln, "expected (row, value) pairs".into()));
                    }
                    let v = parse_num(pair[1], ln)?;
                    if section == "RHS" && Some(pair[0]) == obj_row.as_deref() {
                        offset = -parse_coef(pair[1], ln)?;
                    } else if !rows.contains_key(pair[0]) {
                        return Err(err(ln, format!("unknown row `{}`", pair[0])));
                    } else if section == "RHS" {
                        rhs.insert(pair[0].to_string(), v);
                    } else {
                        ranges.insert(pair[0].to_string(), (v, ln));
                    }
                }
            }
            "BOUNDS" => {
                let btype = toks[0].to_ascii_uppercase();
                let needs_value = matches!(btype.as_str(), "UP" | "UI" | "LO" | "LI" | "FX");
                // The bound-set name may be omitted (`UP x 4`, `FR x`): then the column is the
                // second field.
                let omitted = if needs_value {
                    toks.len() == 3 && cols.contains_key(toks[1]) && !cols.contains_key(toks[2])
                } else {
                    toks.len() == 2
                };
                let (ci, vi) = if omitted { (1, 2) } else { (2, 3) };
                if toks.len() <= ci {
                    return Err(err(
                        ln,
                        "BOUNDS entry needs a type, a set name and a column".into(),
                    ));
                }
                let j = *cols
                    .get(toks[ci])
                    .ok_or_else(|| err(ln, format!("unknown column `{}`", toks[ci])))?;
                let val = || toks.get(vi).map(|t| parse_num(t, ln)).transpose();
                let need = |v: Option<f64>| {
                    v.ok_or_else(|| err(ln, format!("bound type {btype} needs a value")))
                };
                match btype.as_str() {
                    "UP" | "UI" => {
                        let v = need(val()?)?;
                        // A negative upper bound on a column whose lower bound is still the
                        // default 0 makes the lower bound −∞ (the convention of CPLEX and HiGHS).
                        if v < 0.0 && lo[j] == 0.0 && !lo_set[j] {
                            lo[j] = f64::NEG_INFINITY;
                        }
                        hi[j] = v;
                        if btype == "UI" {
                            integ[j] = true;
                        }
                    }
                    "LO" | "LI" => {
                        lo[j] = need(val()?)?;
                        lo_set[j] = true;
                        if btype == "LI" {
                            integ[j] = true;
                        }
                    }
                    "FX" => {
                        let v = need(val()?)?;
                        lo[j] = v;
                        hi[j] = v;
                        lo_set[j] = true;
                    }
                    "FR" => {
                        lo[j] = f64::NEG_INFINITY;
                        hi[j] = f64::INFINITY;
                        lo_set[j] = true;
                    }
                    "MI" => {
                        lo[j] = f64::NEG_INFINITY;
                        lo_set[j] = true;
                    }
                    "PL" => hi[j] = f64::INFINITY,
                    "BV" => {
                        lo[j] = 0.0;
                        hi[j] = 1.0;
                        integ[j] = true;
                        lo_set[j] = true;
                    }
                    "SC" | "SI" => {
                        return Err(err(
                            ln,
                            format!(
                                "bound type {btype} (semi-continuous column `{}`) is not supported",
                                toks[ci]
                            ),
                        ))
                    }
                    other => return Err(err(ln, format!("unknown bound type `{other}`"))),
                }
                bounded[j] = true;
            }
            "QUADOBJ" | "QMATRIX" => {
                if toks.len() < 3 {
                    return Err(err(
                        ln,
                        "QUADOBJ entry needs two columns and a value".into(),
                    ));
                }
                let i = *cols
                    .get(toks[0])
                    .ok_or_else(|| err(ln, format!("unknown column `{}`", toks[0])))?;
                let j = *cols
                    .get(toks[1])
                    .ok_or_else(|| err(ln, format!("unknown column `{}`", toks[1])))?;
                let v = parse_coef(toks[2], ln)?;
                let (a, b) = if i <= j { (i, j) } else { (j, i) };
                if section == "QMATRIX" && a != b {
                    // QMATRIX lists both triangles: keep one.
                    if i < j {
                        q.push((a, b, v));
                    }
                } else {
                    q.push((a, b, v));
                }
            }
            _ => return Err(err(ln, format!("data outside a section: `{}`", raw.trim()))),
        }
    }
    let n = cols.len();
    let mut row_lo = Vec::with_capacity(rows.len());
    let mut row_hi = Vec::with_capacity(rows.len());
    for (rname, (kind, _, _)) in &rows {
        let b = rhs.get(rname).copied().unwrap_or(0.0);
        let (mut l, mut h) = match kind {
            'E' => (b, b),
            'L' => (f64::NEG_INFINITY, b),
            _ => (b, f64::INFINITY),
        };
        if let Some(&(r, line)) = ranges.get(rname) {
            match kind {
                'L' => l = h - r.abs(),
                'G' => h = l + r.abs(),
                _ => {
                    if r >= 0.0 {
                        h = l + r
                    } else {
                        l = h + r
                    }
                }
            }
            if l.is_nan() || h.is_nan() {
                // An infinite range on an infinite right-hand side.
                return Err(err(
                    line,
                    format!("row `{rname}`: the range and the right-hand side give no interval"),
                ));
            }
        }
        row_lo.push(l);
        row_hi.push(h);
    }
    // Integer columns (between MARKERs) without any BOUNDS entry are binary, the MPS convention
    // of CPLEX, HiGHS and MIPLIB (the writer always writes an integer column's bounds).
    for j in 0..cols.len() {
        if integ[j] && !bounded[j] {
            hi[j] = 1.0;
        }
    }
    let sign = if maximize { -1.0 } else { 1.0 };
    q.sort_by_key(|&(i, j, _)| (i, j));
    let row_names: Vec<String> = rows.keys().cloned().collect();
    Ok(MilpForm {
        name,
        c: c.iter().map(|v| sign * v).collect(),
        q: q.into_iter().map(|(i, j, v)| (i, j, sign * v)).collect(),
        offset: sign * offset,
        negated: maximize,
        a: CscMatrix::from_triplets(rows.len(), n, &trip, false),
        row_lo,
        row_hi,
        col_lo: lo,
        col_hi: hi,
        integrality: integ,
        col_names: cols.keys().cloned().collect(),
        row_origin: row_names
            .iter()
            .map(|r| Provenance::new(r, Pass::Direct, "mps"))
            .collect(),
        row_names,
    })
}

/// Reads free MPS text into a [`Model`] ([`read_mps`], then [`super::milp_to_model`]).
pub fn read_mps_model(text: &str) -> Result<Model> {
    milp_to_model(&read_mps(text)?)
}

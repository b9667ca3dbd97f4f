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
    // The objective row's name must not be a constraint's.
    let mut obj = String::from("obj");
    while form.row_names.contains(&obj) {
        obj.push('_');
    }
    let kinds = row_kinds(form);
    write_rows(&mut s, form, &obj, &kinds);
    write_columns(&mut s, form, &obj);
    write_rhs_and_ranges(&mut s, form, &obj, &kinds);
    write_bounds(&mut s, form);
    if !form.q.is_empty() {
        let _ = writeln!(s, "QUADOBJ");
        for &(i, j, v) in &form.q {
            let _ = writeln!(s, " {} {} {}", form.col_names[i], form.col_names[j], num(v));
        }
    }
    let _ = writeln!(s, "ENDATA");
    s
}

/// The MPS type of every row: `E` (equality), `L` (`≤` only), else `G` (with a range when
/// both sides are finite).
fn row_kinds(form: &MilpForm) -> Vec<char> {
    (0..form.num_rows())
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
        .collect()
}

/// `ROWS`: the objective row `obj`, then every row with its type.
fn write_rows(s: &mut String, form: &MilpForm, obj: &str, kinds: &[char]) {
    let _ = writeln!(s, "ROWS");
    let _ = writeln!(s, " N {obj}");
    for i in 0..form.num_rows() {
        let _ = writeln!(s, " {} {}", kinds[i], form.row_names[i]);
    }
}

/// `COLUMNS`: each column's objective and matrix entries (a column in neither gets an explicit
/// 0 on the objective), integer runs between `MARKER` lines.
fn write_columns(s: &mut String, form: &MilpForm, obj: &str) {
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
}

/// `RHS` (the objective's is the negated offset) and `RANGES` (`R = hi − lo` on two-sided `G`
/// rows).
fn write_rhs_and_ranges(s: &mut String, form: &MilpForm, obj: &str, kinds: &[char]) {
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
}

/// `BOUNDS`: every column that is not `[0, +∞)`, and every integer column (so a reader does not
/// take it for a binary).
fn write_bounds(s: &mut String, form: &MilpForm) {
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
    let mut r = MpsReader::default();
    for (ln0, raw) in text.lines().enumerate() {
        let ln = ln0 + 1;
        if raw.starts_with('*') || raw.trim().is_empty() {
            continue;
        }
        let toks: Vec<&str> = raw.split_whitespace().collect();
        if !raw.starts_with(' ') && !raw.starts_with('\t') {
            match r.header(&toks, ln)? {
                Some(section) => r.section = section,
                None => break,
            }
            continue;
        }
        match r.section {
            "OBJSENSE" => {
                if toks[0].eq_ignore_ascii_case("MAX") || toks[0].eq_ignore_ascii_case("MAXIMIZE") {
                    r.maximize = true;
                }
            }
            "ROWS" => r.row(&toks, ln)?,
            "COLUMNS" => r.column(&toks, ln)?,
            "RHS" | "RANGES" => r.rhs_or_range(&toks, ln)?,
            "BOUNDS" => r.bound(&toks, ln)?,
            "QUADOBJ" | "QMATRIX" => r.quadratic(&toks, ln)?,
            _ => {
                return Err(mps_err(
                    ln,
                    format!("data outside a section: `{}`", raw.trim()),
                ))
            }
        }
    }
    r.finish()
}

fn mps_err(line: usize, message: String) -> ModelError {
    ModelError::Parse {
        format: "MPS",
        line,
        message,
    }
}

/// What [`read_mps`] has read so far: the current section, rows by name, columns in
/// first-appearance order with their data, and the objective.
struct MpsReader {
    name: String,
    section: &'static str,
    obj_row: Option<String>,
    /// Row kind (`E`, `L`, `G`) by name, in file order.
    rows: IndexMap<String, char>,
    cols: IndexMap<String, usize>,
    c: Vec<f64>,
    integ: Vec<bool>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// The column has a `BOUNDS` entry.
    bounded: Vec<bool>,
    /// The column's lower bound was set explicitly.
    lo_set: Vec<bool>,
    trip: Vec<(usize, usize, f64)>,
    q: Vec<(usize, usize, f64)>,
    rhs: IndexMap<String, f64>,
    /// Range value and its line, by row.
    ranges: IndexMap<String, (f64, usize)>,
    in_int: bool,
    offset: f64,
    maximize: bool,
}

impl Default for MpsReader {
    fn default() -> Self {
        MpsReader {
            name: String::from("model"),
            section: "",
            obj_row: None,
            rows: IndexMap::new(),
            cols: IndexMap::new(),
            c: Vec::new(),
            integ: Vec::new(),
            lo: Vec::new(),
            hi: Vec::new(),
            bounded: Vec::new(),
            lo_set: Vec::new(),
            trip: Vec::new(),
            q: Vec::new(),
            rhs: IndexMap::new(),
            ranges: IndexMap::new(),
            in_int: false,
            offset: 0.0,
            maximize: false,
        }
    }
}

impl MpsReader {
    /// A section header line: the new section, or `None` at `ENDATA`.
    fn header(&mut self, toks: &[&str], ln: usize) -> Result<Option<&'static str>> {
        Ok(Some(match toks[0] {
            "NAME" => {
                if let Some(n) = toks.get(1) {
                    self.name = n.to_string();
                }
                "NAME"
            }
            "OBJSENSE" => {
                if toks.get(1).is_some_and(|t| {
                    t.eq_ignore_ascii_case("MAX") || t.eq_ignore_ascii_case("MAXIMIZE")
                }) {
                    self.maximize = true;
                }
                "OBJSENSE"
            }
            "ROWS" => "ROWS",
            "COLUMNS" => "COLUMNS",
            "RHS" => "RHS",
            "RANGES" => "RANGES",
            "BOUNDS" => "BOUNDS",
            "QUADOBJ" => "QUADOBJ",
            "QMATRIX" => "QMATRIX",
            "ENDATA" => return Ok(None),
            other => return Err(mps_err(ln, format!("unknown section `{other}`"))),
        }))
    }

    /// The index of column `n`, created (continuous unless `integer`, `[0, +∞)`) if new.
    fn col_index(&mut self, n: &str, integer: bool) -> usize {
        if let Some(&j) = self.cols.get(n) {
            return j;
        }
        let j = self.cols.len();
        self.cols.insert(n.to_string(), j);
        self.c.push(0.0);
        self.integ.push(integer);
        self.lo.push(0.0);
        self.hi.push(f64::INFINITY);
        self.bounded.push(false);
        self.lo_set.push(false);
        j
    }

    /// The index of an existing column named by token `tok`.
    fn known_col(&self, tok: &str, ln: usize) -> Result<usize> {
        self.cols
            .get(tok)
            .copied()
            .ok_or_else(|| mps_err(ln, format!("unknown column `{tok}`")))
    }

    /// A `ROWS` entry: `N obj` (the first one is the objective) or `E`/`L`/`G name`.
    fn row(&mut self, toks: &[&str], ln: usize) -> Result<()> {
        if toks.len() < 2 {
            return Err(mps_err(ln, "ROWS entry needs a type and a name".into()));
        }
        let kind = toks[0].chars().next().unwrap_or('?').to_ascii_uppercase();
        match kind {
            'N' => {
                if self.obj_row.is_none() {
                    self.obj_row = Some(toks[1].to_string());
                }
            }
            'E' | 'L' | 'G' => {
                self.rows.insert(toks[1].to_string(), kind);
            }
            _ => return Err(mps_err(ln, format!("unknown row type `{}`", toks[0]))),
        }
        Ok(())
    }

    /// A `COLUMNS` entry: a `MARKER` line, or a column with `(row, value)` pairs.
    fn column(&mut self, toks: &[&str], ln: usize) -> Result<()> {
        if toks.len() >= 3
            && toks[1].trim_matches('\'') == "MARKER"
            && (toks[2].contains("INTORG") || toks[2].contains("INTEND"))
        {
            self.in_int = toks[2].contains("INTORG");
            return Ok(());
        }
        if toks.len() < 3 || toks.len().is_multiple_of(2) {
            return Err(mps_err(
                ln,
                "COLUMNS entry needs a column and (row, value) pairs".into(),
            ));
        }
        let j = self.col_index(toks[0], self.in_int);
        for pair in toks[1..].chunks(2) {
            let v = parse_coef(pair[1], ln)?;
            if Some(pair[0]) == self.obj_row.as_deref() {
                self.c[j] += v;
            } else if let Some(i) = self.rows.get_index_of(pair[0]) {
                self.trip.push((i, j, v));
            } else {
                return Err(mps_err(ln, format!("unknown row `{}`", pair[0])));
            }
        }
        Ok(())
    }

    /// An `RHS` or `RANGES` entry: an optional set name, then `(row, value)` pairs; the
    /// objective's RHS is the negated offset.
    fn rhs_or_range(&mut self, toks: &[&str], ln: usize) -> Result<()> {
        let body = if toks.len() % 2 == 1 {
            &toks[1..]
        } else {
            toks
        };
        for pair in body.chunks(2) {
            if pair.len() < 2 {
                return Err(mps_err(ln, "expected (row, value) pairs".into()));
            }
            let v = parse_num(pair[1], ln)?;
            if self.section == "RHS" && Some(pair[0]) == self.obj_row.as_deref() {
                self.offset = -parse_coef(pair[1], ln)?;
            } else if !self.rows.contains_key(pair[0]) {
                return Err(mps_err(ln, format!("unknown row `{}`", pair[0])));
            } else if self.section == "RHS" {
                self.rhs.insert(pair[0].to_string(), v);
            } else {
                self.ranges.insert(pair[0].to_string(), (v, ln));
            }
        }
        Ok(())
    }

    /// A `BOUNDS` entry: `TYPE [SET] COLUMN [VALUE]`.
    fn bound(&mut self, toks: &[&str], ln: usize) -> Result<()> {
        let btype = toks[0].to_ascii_uppercase();
        let needs_value = matches!(btype.as_str(), "UP" | "UI" | "LO" | "LI" | "FX");
        // The bound-set name may be omitted (`UP x 4`, `FR x`): then the column is the
        // second field.
        let omitted = if needs_value {
            toks.len() == 3 && self.cols.contains_key(toks[1]) && !self.cols.contains_key(toks[2])
        } else {
            toks.len() == 2
        };
        let (ci, vi) = if omitted { (1, 2) } else { (2, 3) };
        if toks.len() <= ci {
            return Err(mps_err(
                ln,
                "BOUNDS entry needs a type, a set name and a column".into(),
            ));
        }
        let j = self.known_col(toks[ci], ln)?;
        let value = || -> Result<f64> {
            toks.get(vi)
                .map(|t| parse_num(t, ln))
                .transpose()?
                .ok_or_else(|| mps_err(ln, format!("bound type {btype} needs a value")))
        };
        match btype.as_str() {
            "UP" | "UI" => {
                let v = value()?;
                // A negative upper bound on a column whose lower bound is still the
                // default 0 makes the lower bound −∞ (the convention of CPLEX and HiGHS).
                if v < 0.0 && self.lo[j] == 0.0 && !self.lo_set[j] {
                    self.lo[j] = f64::NEG_INFINITY;
                }
                self.hi[j] = v;
                self.integ[j] |= btype == "UI";
            }
            "LO" | "LI" => {
                self.lo[j] = value()?;
                self.lo_set[j] = true;
                self.integ[j] |= btype == "LI";
            }
            "FX" => {
                let v = value()?;
                self.set_lo(j, v);
                self.hi[j] = v;
            }
            "FR" => {
                self.set_lo(j, f64::NEG_INFINITY);
                self.hi[j] = f64::INFINITY;
            }
            "MI" => self.set_lo(j, f64::NEG_INFINITY),
            "PL" => self.hi[j] = f64::INFINITY,
            "BV" => {
                self.set_lo(j, 0.0);
                self.hi[j] = 1.0;
                self.integ[j] = true;
            }
            "SC" | "SI" => {
                return Err(mps_err(
                    ln,
                    format!(
                        "bound type {btype} (semi-continuous column `{}`) is not supported",
                        toks[ci]
                    ),
                ))
            }
            other => return Err(mps_err(ln, format!("unknown bound type `{other}`"))),
        }
        self.bounded[j] = true;
        Ok(())
    }

    fn set_lo(&mut self, j: usize, v: f64) {
        self.lo[j] = v;
        self.lo_set[j] = true;
    }

    /// A `QUADOBJ` (one triangle) or `QMATRIX` (both; the lower one is dropped) entry.
    fn quadratic(&mut self, toks: &[&str], ln: usize) -> Result<()> {
        if toks.len() < 3 {
            return Err(mps_err(
                ln,
                "QUADOBJ entry needs two columns and a value".into(),
            ));
        }
        let i = self.known_col(toks[0], ln)?;
        let j = self.known_col(toks[1], ln)?;
        let v = parse_coef(toks[2], ln)?;
        let (a, b) = if i <= j { (i, j) } else { (j, i) };
        // QMATRIX lists both triangles: keep one.
        if self.section != "QMATRIX" || a == b || i < j {
            self.q.push((a, b, v));
        }
        Ok(())
    }

    /// The sides of every row from its kind, RHS and range.
    fn row_sides(&self) -> Result<(Vec<f64>, Vec<f64>)> {
        let mut row_lo = Vec::with_capacity(self.rows.len());
        let mut row_hi = Vec::with_capacity(self.rows.len());
        for (rname, kind) in &self.rows {
            let b = self.rhs.get(rname).copied().unwrap_or(0.0);
            let (mut l, mut h) = match kind {
                'E' => (b, b),
                'L' => (f64::NEG_INFINITY, b),
                _ => (b, f64::INFINITY),
            };
            if let Some(&(r, line)) = self.ranges.get(rname) {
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
                    return Err(mps_err(
                        line,
                        format!(
                            "row `{rname}`: the range and the right-hand side give no interval"
                        ),
                    ));
                }
            }
            row_lo.push(l);
            row_hi.push(h);
        }
        Ok((row_lo, row_hi))
    }

    /// The form: rows with their sides, binaries for unbounded integer columns, the objective
    /// negated for a maximisation.
    fn finish(mut self) -> Result<MilpForm> {
        let (row_lo, row_hi) = self.row_sides()?;
        // Integer columns (between MARKERs) without any BOUNDS entry are binary, the MPS
        // convention of CPLEX, HiGHS and MIPLIB (the writer always writes an integer column's
        // bounds).
        for j in 0..self.cols.len() {
            if self.integ[j] && !self.bounded[j] {
                self.hi[j] = 1.0;
            }
        }
        let sign = if self.maximize { -1.0 } else { 1.0 };
        self.q.sort_by_key(|&(i, j, _)| (i, j));
        let row_names: Vec<String> = self.rows.keys().cloned().collect();
        Ok(MilpForm {
            name: self.name,
            c: self.c.iter().map(|v| sign * v).collect(),
            q: self
                .q
                .into_iter()
                .map(|(i, j, v)| (i, j, sign * v))
                .collect(),
            offset: sign * self.offset,
            negated: self.maximize,
            a: CscMatrix::from_triplets(self.rows.len(), self.cols.len(), &self.trip, false),
            row_lo,
            row_hi,
            col_lo: self.lo,
            col_hi: self.hi,
            integrality: self.integ,
            col_names: self.cols.keys().cloned().collect(),
            row_origin: row_names
                .iter()
                .map(|r| Provenance::new(r, Pass::Direct, "mps"))
                .collect(),
            row_names,
        })
    }
}

/// Reads free MPS text into a [`Model`] ([`read_mps`], then [`super::milp_to_model`]).
pub fn read_mps_model(text: &str) -> Result<Model> {
    milp_to_model(&read_mps(text)?)
}

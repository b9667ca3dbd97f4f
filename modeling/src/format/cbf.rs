//! CBF, the Conic Benchmark Format of CBLIB (versions 1–3): reader and writer for mixed-integer
//! second-order cone programs, so MISOCPs and the planner's stage-2 SOCPs can be exchanged with
//! SCIP, Mosek or any conic solver.
//!
//! A CBF file states
//!
//! ```text
//! min/max  Σ_j c_j x_j + c₀      (OBJACOORD, OBJBCOORD; OBJSENSE MIN|MAX)
//! s.t.     x ∈ K_var              (VAR: consecutive blocks of the variables, each in a domain)
//!          A x + b ∈ K_con        (CON: consecutive blocks of the rows; ACOORD, BCOORD)
//!          x_j ∈ ℤ for j ∈ INT
//! ```
//!
//! with the domains `F` (free), `L+` (≥ 0), `L-` (≤ 0), `L=` (= 0), `Q` (`z₁ ≥ ‖(z₂, …, z_k)‖₂`)
//! and `QR` (`2·z₁·z₂ ≥ ‖(z₃, …, z_k)‖₂²`, `z₁, z₂ ≥ 0`). CBF's `QR` is exactly modeling's
//! [`Cone::rotated_soc`] (`2uv ≥ ‖e‖²`) and `Q` is [`Cone::soc`], so cones map one to one.
//!
//! **Reading** ([`read_cbf`]): variables are named `x0, x1, …` (or by the `#v J NAME` comments
//! this writer leaves; the model by `# strider model NAME`, else `cbf`), linear rows `c<i>` (`i` = the row's index), cones `cone<i>` (first row)
//! or `vcone<j>` (a cone over a variable block). A linear row with a single variable
//! (`a·x_j + b ∈ L+/L-/L=`) becomes a bound of `x_j` — CBF has no other way to state bounds —
//! unless that would empty the bound interval, when it stays a row. The heads of a `Q` block
//! and the two heads of a `QR` block get the implied lower bound 0. Semidefinite parts (`PSDVAR`,
//! `PSDCON`, `OBJFCOORD`, `FCOORD`, `HCOORD`, `DCOORD`), exponential and power cones, and
//! versions above 3 are rejected with an error naming the keyword and line.
//!
//! **Writing** ([`write_cbf`], [`Model::to_cbf`]): the model is lowered (implications, segments,
//! products become rows); each variable gets the domain `L+` (lower bound 0), `L-` (upper bound
//! 0), `L=` (fixed at 0) or `F`, and every other finite bound is a one-variable `L+` row (an
//! equality `L=` row for a fixed variable). Rows are written `a·x − lo ∈ L+`, `a·x − hi ∈ L-`,
//! `a·x − b ∈ L=`, a range as two rows; every cone as a `Q` or `QR` block with its affine
//! entries. The sense is kept (`OBJSENSE MAX` for a maximised model).
//!
//! **Quadratic objectives** are not part of CBF. The writer puts them in epigraph form: a new
//! free variable `τ` (named `_objective_epigraph`) replaces `½xᵀQx` in the minimisation form, and
//! one `QR` cone `2·τ·½ ≥ Σ_k (√d_k·l_kᵀx)²` holds `τ ≥ ½xᵀQx`, where `½Q = Σ_k d_k l_k l_kᵀ` is a
//! pivoted LDLᵀ factorisation per connected block of variables. The file's optimum equals the
//! model's; reading it back gives a model with one more variable and one more cone.
//!
//! Hand-written (see [`crate::format`]); the format follows the CBF specification of CBLIB.

use super::parse_error::parse_error;
use crate::algebra::blocks::{connected_blocks, Blocks};
use crate::algebra::constraint::Cone;
use crate::algebra::expr::{LinExpr, QuadExpr};
use crate::algebra::variable::{Var, VarKind};
use crate::error::{ModelError, Result};
use crate::ir::lowered::Column;
use crate::ir::objective::restore_sense;
use crate::ir::row::{canonical, Row};
use crate::lower::lower;
use crate::model::{ConstraintView, Model, ObjectiveSense};
use crate::text::number::exact_num as num;
use indexmap::IndexMap;
use std::fmt::Write;

/// Largest number of variables or rows the reader accepts (a guard against absurd headers).
pub const MAX_DIMENSION: usize = 10_000_000;

/// Name of the epigraph variable the writer adds for a quadratic objective.
pub const EPIGRAPH_NAME: &str = "_objective_epigraph";

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Domain {
    Free,
    NonNeg,
    NonPos,
    Zero,
    Soc,
    RotatedSoc,
}

impl Domain {
    fn parse(tok: &str, line: usize) -> Result<Domain> {
        Ok(match tok {
            "F" => Domain::Free,
            "L+" => Domain::NonNeg,
            "L-" => Domain::NonPos,
            "L=" => Domain::Zero,
            "Q" => Domain::Soc,
            "QR" => Domain::RotatedSoc,
            "EXP" | "EXP*" => {
                return Err(parse_error(
                    "CBF",
                    line,
                    format!(
                    "exponential cone domain `{tok}` is not supported (only F, L+, L-, L=, Q, QR)"
                ),
                ))
            }
            t if t.contains("POW") => {
                return Err(parse_error(
                    "CBF",
                    line,
                    format!(
                        "power cone domain `{tok}` is not supported (only F, L+, L-, L=, Q, QR)"
                    ),
                ))
            }
            _ => {
                return Err(parse_error(
                    "CBF",
                    line,
                    format!("unknown cone domain `{tok}` (expected F, L+, L-, L=, Q or QR)"),
                ))
            }
        })
    }
    fn tag(self) -> &'static str {
        match self {
            Domain::Free => "F",
            Domain::NonNeg => "L+",
            Domain::NonPos => "L-",
            Domain::Zero => "L=",
            Domain::Soc => "Q",
            Domain::RotatedSoc => "QR",
        }
    }
    fn is_cone(self) -> bool {
        matches!(self, Domain::Soc | Domain::RotatedSoc)
    }
}

/// The non-comment, non-blank lines with their 1-based numbers; `#v J NAME` comments are
/// collected as variable names.
struct Lines<'a> {
    lines: Vec<(usize, &'a str)>,
    pos: usize,
}

impl<'a> Lines<'a> {
    fn next(&mut self) -> Option<(usize, &'a str)> {
        let l = self.lines.get(self.pos).copied();
        self.pos += 1;
        l
    }
    fn remaining(&self) -> usize {
        self.lines.len().saturating_sub(self.pos)
    }
    /// The next line, which `what` needs.
    fn need(&mut self, what: &str, after: usize) -> Result<(usize, &'a str)> {
        self.next()
            .ok_or_else(|| parse_error("CBF", after, format!("{what}: unexpected end of file")))
    }
}

fn tokens(s: &str) -> Vec<&str> {
    s.split_whitespace().collect()
}

fn parse_usize(tok: &str, line: usize, what: &str) -> Result<usize> {
    tok.parse::<usize>().map_err(|_| {
        parse_error(
            "CBF",
            line,
            format!("{what}: `{tok}` is not a non-negative integer"),
        )
    })
}

fn parse_f64(tok: &str, line: usize, what: &str) -> Result<f64> {
    let v: f64 = tok
        .parse()
        .map_err(|_| parse_error("CBF", line, format!("{what}: `{tok}` is not a number")))?;
    if !v.is_finite() {
        return Err(parse_error(
            "CBF",
            line,
            format!("{what}: `{tok}` is not finite"),
        ));
    }
    Ok(v)
}

/// Reads `n` and then exactly `n` entries of `width` tokens each, one per line.
fn read_entries<'a>(
    lines: &mut Lines<'a>,
    keyword: &str,
    kline: usize,
    width: usize,
) -> Result<Vec<(usize, Vec<&'a str>)>> {
    let (ln, head) = lines.need(keyword, kline)?;
    let t = tokens(head);
    if t.len() != 1 {
        return Err(parse_error(
            "CBF",
            ln,
            format!("{keyword}: expected the number of entries"),
        ));
    }
    let n = parse_usize(t[0], ln, keyword)?;
    if n > lines.remaining() {
        return Err(parse_error(
            "CBF",
            ln,
            format!(
                "{keyword}: {n} entries announced but only {} line(s) follow",
                lines.remaining()
            ),
        ));
    }
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        let (l, s) = lines.need(keyword, ln)?;
        let t = tokens(s);
        if t.len() != width {
            return Err(parse_error(
                "CBF",
                l,
                format!("{keyword}: expected {width} field(s), found {}", t.len()),
            ));
        }
        out.push((l, t));
    }
    Ok(out)
}

/// Reads `total blocks` and the block lines of `VAR` or `CON`.
fn read_blocks(lines: &mut Lines<'_>, keyword: &str, kline: usize) -> Result<Vec<(Domain, usize)>> {
    let (ln, head) = lines.need(keyword, kline)?;
    let t = tokens(head);
    if t.len() != 2 {
        return Err(parse_error(
            "CBF",
            ln,
            format!("{keyword}: expected `<count> <number of blocks>`"),
        ));
    }
    let total = parse_usize(t[0], ln, keyword)?;
    let k = parse_usize(t[1], ln, keyword)?;
    if total > MAX_DIMENSION {
        return Err(parse_error(
            "CBF",
            ln,
            format!("{keyword}: {total} exceeds the reader's limit of {MAX_DIMENSION}"),
        ));
    }
    if k > lines.remaining() {
        return Err(parse_error(
            "CBF",
            ln,
            format!(
                "{keyword}: {k} blocks announced but only {} line(s) follow",
                lines.remaining()
            ),
        ));
    }
    let mut blocks = Vec::with_capacity(k);
    let mut sum = 0usize;
    for _ in 0..k {
        let (l, s) = lines.need(keyword, ln)?;
        let t = tokens(s);
        if t.len() != 2 {
            return Err(parse_error(
                "CBF",
                l,
                format!("{keyword}: expected `<domain> <size>`"),
            ));
        }
        let d = Domain::parse(t[0], l)?;
        let size = parse_usize(t[1], l, keyword)?;
        let min = match d {
            Domain::Soc => 1,
            Domain::RotatedSoc => 2,
            _ => 0,
        };
        if size <= min && d.is_cone() {
            return Err(parse_error(
                "CBF",
                l,
                format!(
                    "{keyword}: a {} cone needs more than {min} entries, got {size}",
                    d.tag()
                ),
            ));
        }
        sum = sum.saturating_add(size);
        blocks.push((d, size));
    }
    if sum != total {
        return Err(parse_error(
            "CBF",
            ln,
            format!("{keyword}: the blocks hold {sum} entries but {total} were announced"),
        ));
    }
    Ok(blocks)
}

fn index(tok: &str, line: usize, what: &str, n: usize) -> Result<usize> {
    let i = parse_usize(tok, line, what)?;
    if i >= n {
        return Err(parse_error(
            "CBF",
            line,
            format!("{what}: index {i} out of range (there are {n})"),
        ));
    }
    Ok(i)
}

/// Reads CBF text into a [`Model`] (see the module docs for the mapping and what is rejected).
pub fn read_cbf(text: &str) -> Result<Model> {
    let (mut lines, mut data) = comments_and_lines(text);
    while let Some((ln, kw)) = lines.next() {
        data.keyword(kw, ln, &mut lines)?;
    }
    if !data.version_seen {
        return Err(parse_error("CBF", 1, "the file has no VER section"));
    }
    data.build()
}

/// The content lines of `text` with their numbers, and the data the comments give: the
/// variables' names (`#v J NAME`) and the model's (`# strider model NAME`).
fn comments_and_lines(text: &str) -> (Lines<'_>, CbfData) {
    let mut data = CbfData::default();
    let mut raw = Vec::new();
    for (k, l) in text.lines().enumerate() {
        let t = l.trim();
        if let Some(rest) = t.strip_prefix("#v ") {
            let f = tokens(rest);
            if f.len() == 2 {
                if let Ok(j) = f[0].parse::<usize>() {
                    data.names.insert(j, f[1].to_string());
                }
            }
            continue;
        }
        if let Some(rest) = t.strip_prefix("# strider model ") {
            let rest = rest.trim();
            if !rest.is_empty() && !rest.contains(char::is_whitespace) {
                data.model_name = rest.to_string();
            }
            continue;
        }
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        raw.push((k + 1, t));
    }
    (Lines { lines: raw, pos: 0 }, data)
}

/// What a CBF file states, as read.
struct CbfData {
    model_name: String,
    names: IndexMap<usize, String>,
    version_seen: bool,
    sense: ObjectiveSense,
    var_blocks: Option<Vec<(Domain, usize)>>,
    con_blocks: Option<Vec<(Domain, usize)>>,
    /// Number of variables and of rows.
    n: usize,
    m: usize,
    ints: Vec<usize>,
    obj: Vec<(usize, f64)>,
    obj_const: f64,
    acoord: Vec<(usize, usize, f64)>,
    bcoord: Vec<f64>,
}

impl Default for CbfData {
    fn default() -> Self {
        CbfData {
            model_name: String::from("cbf"),
            names: IndexMap::new(),
            version_seen: false,
            sense: ObjectiveSense::Minimize,
            var_blocks: None,
            con_blocks: None,
            n: 0,
            m: 0,
            ints: Vec::new(),
            obj: Vec::new(),
            obj_const: 0.0,
            acoord: Vec::new(),
            bcoord: Vec::new(),
        }
    }
}

impl CbfData {
    /// Reads the section of keyword `kw` (at line `ln`) from `lines`.
    fn keyword(&mut self, kw: &str, ln: usize, lines: &mut Lines<'_>) -> Result<()> {
        match kw {
            "VER" => self.version(lines, ln),
            "OBJSENSE" => self.objective_sense(lines, ln),
            "VAR" | "CON" => self.blocks(kw, lines, ln),
            "INT" | "OBJACOORD" | "OBJBCOORD" => self.objective_and_integers(kw, lines, ln),
            "ACOORD" | "BCOORD" => self.coordinates(kw, lines, ln),
            "PSDVAR" | "PSDCON" | "OBJFCOORD" | "FCOORD" | "HCOORD" | "DCOORD" => {
                Err(parse_error(
                    "CBF",
                    ln,
                    format!("`{kw}`: semidefinite parts are not supported (only linear and second-order cone problems)"),
                ))
            }
            "POWCONES" | "POW*CONES" => Err(parse_error(
                "CBF",
                ln,
                format!("`{kw}`: power cones are not supported"),
            )),
            other => Err(parse_error(
                "CBF",
                ln,
                format!("unknown keyword `{other}`"),
            )),
        }
    }

    fn version(&mut self, lines: &mut Lines<'_>, ln: usize) -> Result<()> {
        let (l, v) = lines.need("VER", ln)?;
        let ver = parse_usize(v, l, "VER")?;
        if !(1..=3).contains(&ver) {
            return Err(parse_error(
                "CBF",
                l,
                format!("version {ver} is not supported (versions 1 to 3 are)"),
            ));
        }
        self.version_seen = true;
        Ok(())
    }

    fn objective_sense(&mut self, lines: &mut Lines<'_>, ln: usize) -> Result<()> {
        let (l, s) = lines.need("OBJSENSE", ln)?;
        self.sense = match s {
            "MIN" => ObjectiveSense::Minimize,
            "MAX" => ObjectiveSense::Maximize,
            other => {
                return Err(parse_error(
                    "CBF",
                    l,
                    format!("OBJSENSE: expected MIN or MAX, found `{other}`"),
                ))
            }
        };
        Ok(())
    }

    /// `VAR` or `CON`: the blocks, once.
    fn blocks(&mut self, kw: &str, lines: &mut Lines<'_>, ln: usize) -> Result<()> {
        let slot = if kw == "VAR" {
            &mut self.var_blocks
        } else {
            &mut self.con_blocks
        };
        if slot.is_some() {
            return Err(parse_error("CBF", ln, format!("{kw} given twice")));
        }
        let b = read_blocks(lines, kw, ln)?;
        let total = b.iter().map(|x| x.1).sum();
        *slot = Some(b);
        if kw == "VAR" {
            self.n = total;
        } else {
            self.m = total;
            self.bcoord = vec![0.0; total];
        }
        Ok(())
    }

    /// `INT`, `OBJACOORD` (both after `VAR`) and `OBJBCOORD`.
    fn objective_and_integers(&mut self, kw: &str, lines: &mut Lines<'_>, ln: usize) -> Result<()> {
        if kw == "OBJBCOORD" {
            let (l, v) = lines.need("OBJBCOORD", ln)?;
            self.obj_const = parse_f64(v, l, "OBJBCOORD")?;
            return Ok(());
        }
        if self.var_blocks.is_none() {
            return Err(parse_error("CBF", ln, format!("{kw} before VAR")));
        }
        if kw == "INT" {
            for (l, t) in read_entries(lines, "INT", ln, 1)? {
                self.ints.push(index(t[0], l, "INT", self.n)?);
            }
        } else {
            for (l, t) in read_entries(lines, "OBJACOORD", ln, 2)? {
                let j = index(t[0], l, "OBJACOORD", self.n)?;
                self.obj.push((j, parse_f64(t[1], l, "OBJACOORD")?));
            }
        }
        Ok(())
    }

    /// `ACOORD` (after `VAR` and `CON`) and `BCOORD` (after `CON`).
    fn coordinates(&mut self, kw: &str, lines: &mut Lines<'_>, ln: usize) -> Result<()> {
        if kw == "ACOORD" {
            if self.var_blocks.is_none() || self.con_blocks.is_none() {
                return Err(parse_error("CBF", ln, "ACOORD before VAR and CON"));
            }
            for (l, t) in read_entries(lines, "ACOORD", ln, 3)? {
                let i = index(t[0], l, "ACOORD row", self.m)?;
                let j = index(t[1], l, "ACOORD column", self.n)?;
                self.acoord.push((i, j, parse_f64(t[2], l, "ACOORD")?));
            }
            return Ok(());
        }
        if self.con_blocks.is_none() {
            return Err(parse_error("CBF", ln, "BCOORD before CON"));
        }
        for (l, t) in read_entries(lines, "BCOORD", ln, 2)? {
            let i = index(t[0], l, "BCOORD", self.m)?;
            self.bcoord[i] += parse_f64(t[1], l, "BCOORD")?;
        }
        Ok(())
    }

    /// The model: variable domains as bounds (and cones), singleton rows as bounds, the other
    /// rows as constraints and cones, the objective.
    fn build(self) -> Result<Model> {
        let var_blocks = self.var_blocks.clone().unwrap_or_default();
        let con_blocks = self.con_blocks.clone().unwrap_or_default();
        let n: usize = var_blocks.iter().map(|b| b.1).sum();
        let m = self.bcoord.len();
        let (mut lo, mut hi, var_cones) = variable_domains(&var_blocks, n);
        // Rows of A, coefficients merged.
        let mut rows: Vec<Vec<(usize, f64)>> = vec![Vec::new(); m];
        for &(i, j, a) in &self.acoord {
            rows[i].push((j, a));
        }
        let rows: Vec<Vec<(usize, f64)>> = rows.into_iter().map(canonical).collect();
        let (row_domain, con_cones) = row_domains(&con_blocks, m);
        let as_bound = singletons_as_bounds(&rows, &row_domain, &self.bcoord, &mut lo, &mut hi);
        let mut model = Model::new(self.model_name.as_str());
        let vars = self.add_variables(&mut model, &lo, &hi)?;
        let rows = CbfRows {
            rows: &rows,
            bcoord: &self.bcoord,
            domain: &row_domain,
            as_bound: &as_bound,
            vars: &vars,
        };
        rows.add_to(&mut model, &con_cones)?;
        for &(d, s, size) in &var_cones {
            let exprs: Vec<LinExpr> = (s..s + size).map(|j| LinExpr::from(vars[j])).collect();
            model.add_cone(format!("vcone{s}"), cone_of(d, exprs))?;
        }
        let mut e = LinExpr::constant(self.obj_const);
        for &(j, a) in &self.obj {
            e.add_term(vars[j], a);
        }
        model.set_objective(self.sense, QuadExpr::from(e))?;
        Ok(model)
    }

    /// One variable per column, named by its `#v` comment (else, or on a clash, `x<j>`),
    /// integer when listed in `INT`.
    fn add_variables(&self, model: &mut Model, lo: &[f64], hi: &[f64]) -> Result<Vec<Var>> {
        let n = lo.len();
        let mut is_int = vec![false; n];
        for &j in &self.ints {
            is_int[j] = true;
        }
        let mut vars: Vec<Var> = Vec::with_capacity(n);
        for j in 0..n {
            let name = self
                .names
                .get(&j)
                .filter(|s| !s.is_empty())
                .cloned()
                .unwrap_or_else(|| format!("x{j}"));
            let kind = if is_int[j] {
                VarKind::Integer
            } else {
                VarKind::Continuous
            };
            let v = match model.add_var(name, kind, lo[j], hi[j]) {
                Ok(v) => v,
                Err(ModelError::DuplicateName { .. }) | Err(ModelError::InvalidName { .. }) => {
                    model.add_var(format!("x{j}"), kind, lo[j], hi[j])?
                }
                Err(e) => return Err(e),
            };
            vars.push(v);
        }
        Ok(vars)
    }
}

/// The bounds each variable's domain gives (`L+`, `L-`, `L=`; the heads of a `Q` block and the
/// two heads of a `QR` block are ≥ 0), and the cone blocks `(domain, first, size)`.
#[allow(clippy::type_complexity)]
fn variable_domains(
    var_blocks: &[(Domain, usize)],
    n: usize,
) -> (Vec<f64>, Vec<f64>, Vec<(Domain, usize, usize)>) {
    let mut lo = vec![f64::NEG_INFINITY; n];
    let mut hi = vec![f64::INFINITY; n];
    let mut var_cones: Vec<(Domain, usize, usize)> = Vec::new();
    let mut start = 0;
    for &(d, size) in var_blocks {
        for j in start..start + size {
            match d {
                Domain::NonNeg => lo[j] = 0.0,
                Domain::NonPos => hi[j] = 0.0,
                Domain::Zero => {
                    lo[j] = 0.0;
                    hi[j] = 0.0
                }
                _ => {}
            }
        }
        match d {
            Domain::Soc => lo[start] = lo[start].max(0.0),
            Domain::RotatedSoc => {
                lo[start] = lo[start].max(0.0);
                lo[start + 1] = lo[start + 1].max(0.0);
            }
            _ => {}
        }
        if d.is_cone() {
            var_cones.push((d, start, size));
        }
        start += size;
    }
    (lo, hi, var_cones)
}

/// The domain of every row, and the cone blocks `(domain, first row, size)`.
fn row_domains(
    con_blocks: &[(Domain, usize)],
    m: usize,
) -> (Vec<Domain>, Vec<(Domain, usize, usize)>) {
    let mut row_domain = Vec::with_capacity(m);
    let mut con_cones: Vec<(Domain, usize, usize)> = Vec::new();
    let mut start = 0;
    for &(d, size) in con_blocks {
        row_domain.extend(std::iter::repeat_n(d, size));
        if d.is_cone() {
            con_cones.push((d, start, size));
        }
        start += size;
    }
    (row_domain, con_cones)
}

/// Turns each scalar row with a single variable into a bound of that variable where the
/// interval stays non-empty; true for the rows that became bounds.
fn singletons_as_bounds(
    rows: &[Vec<(usize, f64)>],
    row_domain: &[Domain],
    bcoord: &[f64],
    lo: &mut [f64],
    hi: &mut [f64],
) -> Vec<bool> {
    let mut as_bound = vec![false; rows.len()];
    for i in 0..rows.len() {
        let d = row_domain[i];
        if d.is_cone() || d == Domain::Free || rows[i].len() != 1 {
            continue;
        }
        let (j, a) = rows[i][0];
        let v = -bcoord[i] / a;
        // a·x + b ∈ L+  ⇔  x ≥ v (a > 0) or x ≤ v (a < 0); L- flips; L= fixes.
        let (new_lo, new_hi) = match (d, a > 0.0) {
            (Domain::Zero, _) => (v, v),
            (Domain::NonNeg, true) | (Domain::NonPos, false) => (v, f64::INFINITY),
            _ => (f64::NEG_INFINITY, v),
        };
        let (l, h) = (lo[j].max(new_lo), hi[j].min(new_hi));
        if l <= h && v.is_finite() {
            lo[j] = l;
            hi[j] = h;
            as_bound[i] = true;
        }
    }
    as_bound
}

/// The rows of `A x + b` with their domains, over the model's variables.
struct CbfRows<'a> {
    rows: &'a [Vec<(usize, f64)>],
    bcoord: &'a [f64],
    domain: &'a [Domain],
    as_bound: &'a [bool],
    vars: &'a [Var],
}

impl CbfRows<'_> {
    /// Row `i` as an affine expression.
    fn expr(&self, i: usize) -> LinExpr {
        let mut e = LinExpr::from_terms(self.rows[i].iter().map(|&(j, a)| (self.vars[j], a)));
        e += LinExpr::constant(self.bcoord[i]);
        e
    }
    /// Cone blocks as cones `cone<i>`, the other rows (not turned into bounds, not free) as
    /// constraints `c<i>`, in row order.
    fn add_to(&self, model: &mut Model, con_cones: &[(Domain, usize, usize)]) -> Result<()> {
        let m = self.rows.len();
        let mut next_cone = con_cones.iter().peekable();
        let mut i = 0;
        while i < m {
            if let Some(&&(d, s, size)) = next_cone.peek() {
                if s == i {
                    let exprs: Vec<LinExpr> = (i..i + size).map(|k| self.expr(k)).collect();
                    model.add_cone(format!("cone{i}"), cone_of(d, exprs))?;
                    next_cone.next();
                    i += size;
                    continue;
                }
            }
            if !self.as_bound[i] && self.domain[i] != Domain::Free {
                let e = self.expr(i);
                let c = match self.domain[i] {
                    Domain::NonNeg => e.geq(0.0),
                    Domain::NonPos => e.leq(0.0),
                    _ => e.equals(0.0),
                };
                model.add_constraint(format!("c{i}"), c)?;
            }
            i += 1;
        }
        Ok(())
    }
}

fn cone_of(d: Domain, mut exprs: Vec<LinExpr>) -> Cone {
    if d == Domain::Soc {
        let rest = exprs.split_off(1);
        Cone::soc(exprs.remove(0), rest)
    } else {
        let rest = exprs.split_off(2);
        let v = exprs.remove(1);
        Cone::rotated_soc(exprs.remove(0), v, rest)
    }
}

/// One CON block being assembled: a domain and its affine rows `(coeffs, constant)`.
type Block = (Domain, Vec<(Vec<(usize, f64)>, f64)>);

fn push_scalar(blocks: &mut Vec<Block>, d: Domain, coeffs: Vec<(usize, f64)>, b: f64) {
    if let Some((last, rows)) = blocks.last_mut() {
        if *last == d {
            rows.push((coeffs, b));
            return;
        }
    }
    blocks.push((d, vec![(coeffs, b)]));
}

/// `½xᵀQx` (upper-triangle triplets, `i ≤ j`) as `Σ_k (f_kᵀx)²`: a pivoted LDLᵀ of `½Q` per
/// connected block of variables. Pivots `≤ 1e-12·scale` are dropped (the matrix is PSD: the
/// model checked the objective's convexity).
fn square_factors(q: &[(usize, usize, f64)]) -> Vec<Vec<(usize, f64)>> {
    let pairs: Vec<(usize, usize)> = q.iter().map(|&(i, j, _)| (i, j)).collect();
    let Blocks {
        columns: cols,
        local: idx,
        blocks,
        ..
    } = connected_blocks(&pairs);
    let mut out = Vec::new();
    for members in &blocks {
        let nb = members.len();
        let pos: IndexMap<usize, usize> =
            members.iter().enumerate().map(|(p, &k)| (k, p)).collect();
        let mut h = vec![0.0; nb * nb];
        for &(i, j, v) in q {
            let (Some(&pi), Some(&pj)) = (pos.get(&idx[&i]), pos.get(&idx[&j])) else {
                continue;
            };
            if pi == pj {
                h[pi * nb + pi] += 0.5 * v;
            } else {
                h[pi * nb + pj] += 0.5 * v;
                h[pj * nb + pi] += 0.5 * v;
            }
        }
        let scale = h.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(1e-300);
        let tol = 1e-12 * scale;
        let mut active: Vec<usize> = (0..nb).collect();
        while let Some((kp, &k)) = active
            .iter()
            .enumerate()
            .max_by(|a, b| h[*a.1 * nb + *a.1].total_cmp(&h[*b.1 * nb + *b.1]))
        {
            let d = h[k * nb + k];
            if d <= tol {
                break;
            }
            active.swap_remove(kp);
            let sd = d.sqrt();
            let mut f = vec![(cols[members[k]], sd)];
            for &i in &active {
                let l = h[i * nb + k] / d;
                if l != 0.0 {
                    f.push((cols[members[i]], l * sd));
                }
            }
            for &i in &active {
                let lik = h[i * nb + k] / d;
                if lik == 0.0 {
                    continue;
                }
                for &j in &active {
                    h[i * nb + j] -= lik * h[k * nb + j];
                }
            }
            out.push(canonical(f));
        }
    }
    out
}

/// Writes `model` as CBF (version 3) text; see the module docs. Fails where lowering fails
/// (e.g. an implication whose big-M cannot be derived).
pub fn write_cbf(model: &Model) -> Result<String> {
    let low = lower(model)?;
    let objective = &low.objective;
    let epigraph = (!objective.q.is_empty()).then_some(low.columns.len());
    let n = low.columns.len() + usize::from(epigraph.is_some());
    let mut blocks: Vec<Block> = Vec::new();
    let mut var_domains = column_domains(&low.columns, &mut blocks);
    if epigraph.is_some() {
        var_domains.push(Domain::Free);
    }
    row_blocks(&low.rows, &mut blocks);
    cone_blocks(model, &mut blocks);
    if let Some(t) = epigraph {
        // 2·τ·½ ≥ Σ_k (f_kᵀx)²
        let mut rows = vec![(vec![(t, 1.0)], 0.0), (Vec::new(), 0.5)];
        rows.extend(square_factors(&objective.q).into_iter().map(|f| (f, 0.0)));
        if rows.len() == 2 {
            rows.push((Vec::new(), 0.0));
        }
        blocks.push((Domain::RotatedSoc, rows));
    }
    // Objective: the model's sense; the lowered form is a minimisation (negated when maximising).
    let negated = objective.negated;
    let mut obj: Vec<(usize, f64)> = objective
        .c
        .iter()
        .enumerate()
        .filter(|(_, c)| **c != 0.0)
        .map(|(j, c)| (j, restore_sense(*c, negated)))
        .collect();
    if let Some(t) = epigraph {
        obj.push((t, restore_sense(1.0, negated)));
    }
    let mut s = String::new();
    let _ = writeln!(s, "# strider model {}", model.name());
    if epigraph.is_some() {
        let _ = writeln!(
            s,
            "# the quadratic objective is in epigraph form: variable {} ({EPIGRAPH_NAME}) and the last QR cone",
            n - 1
        );
    }
    for (j, col) in low.columns.iter().enumerate() {
        let _ = writeln!(s, "#v {j} {}", col.name);
    }
    if let Some(t) = epigraph {
        let _ = writeln!(s, "#v {t} {EPIGRAPH_NAME}");
    }
    let _ = writeln!(s, "VER\n3\n");
    let _ = writeln!(s, "OBJSENSE\n{}\n", if negated { "MAX" } else { "MIN" });
    write_var_and_int(&mut s, &var_domains, &low.columns);
    write_con(&mut s, &blocks);
    if !obj.is_empty() {
        let _ = writeln!(s, "OBJACOORD\n{}", obj.len());
        for (j, a) in &obj {
            let _ = writeln!(s, "{j} {}", num(*a));
        }
        let _ = writeln!(s);
    }
    let offset = restore_sense(objective.offset, negated);
    if offset != 0.0 {
        let _ = writeln!(s, "OBJBCOORD\n{}\n", num(offset));
    }
    write_coordinates(&mut s, &blocks);
    Ok(s)
}

/// Each column's domain (`L=` fixed at 0, `L+` lower bound 0, `L-` upper bound 0, else `F`);
/// every other finite bound becomes a one-variable row in `blocks`.
fn column_domains(columns: &[Column], blocks: &mut Vec<Block>) -> Vec<Domain> {
    let mut var_domains: Vec<Domain> = Vec::with_capacity(columns.len() + 1);
    for (j, col) in columns.iter().enumerate() {
        let (lo, hi) = (col.lo, col.hi);
        let d = if lo == 0.0 && hi == 0.0 {
            Domain::Zero
        } else if lo == 0.0 {
            Domain::NonNeg
        } else if hi == 0.0 {
            Domain::NonPos
        } else {
            Domain::Free
        };
        var_domains.push(d);
        match d {
            Domain::Zero => {}
            Domain::NonNeg if hi.is_finite() => {
                push_scalar(blocks, Domain::NonNeg, vec![(j, -1.0)], hi)
            }
            Domain::NonPos if lo.is_finite() => {
                push_scalar(blocks, Domain::NonNeg, vec![(j, 1.0)], -lo)
            }
            Domain::Free if lo == hi => push_scalar(blocks, Domain::Zero, vec![(j, 1.0)], -lo),
            Domain::Free => {
                if lo.is_finite() {
                    push_scalar(blocks, Domain::NonNeg, vec![(j, 1.0)], -lo);
                }
                if hi.is_finite() {
                    push_scalar(blocks, Domain::NonNeg, vec![(j, -1.0)], hi);
                }
            }
            _ => {}
        }
    }
    var_domains
}

/// The lowered rows: `a·x − lo ∈ L+`, `a·x − hi ∈ L-`, `a·x − b ∈ L=`.
fn row_blocks(rows: &[Row], blocks: &mut Vec<Block>) {
    for r in rows {
        let (lo, hi) = (r.lo, r.hi);
        if lo == hi {
            push_scalar(blocks, Domain::Zero, r.coeffs.clone(), -lo);
        } else {
            if lo.is_finite() {
                push_scalar(blocks, Domain::NonNeg, r.coeffs.clone(), -lo);
            }
            if hi.is_finite() {
                push_scalar(blocks, Domain::NonPos, r.coeffs.clone(), -hi);
            }
        }
    }
}

/// Every cone of the model as a `Q` or `QR` block of its affine entries.
fn cone_blocks(model: &Model, blocks: &mut Vec<Block>) {
    let aff = |e: &LinExpr| {
        (
            canonical(e.terms().map(|(v, a)| (v.index(), a)).collect()),
            e.constant_term(),
        )
    };
    for entry in model.constraints() {
        if let ConstraintView::Cone(cone) = entry.kind.view() {
            let d = match cone {
                Cone::SecondOrder { .. } => Domain::Soc,
                Cone::RotatedSecondOrder { .. } => Domain::RotatedSoc,
            };
            blocks.push((d, cone.expressions().into_iter().map(aff).collect()));
        }
    }
}

/// `VAR` (runs of equal domains) and `INT`.
fn write_var_and_int(s: &mut String, var_domains: &[Domain], columns: &[Column]) {
    let mut runs: Vec<(Domain, usize)> = Vec::new();
    for &d in var_domains {
        match runs.last_mut() {
            Some((last, k)) if *last == d => *k += 1,
            _ => runs.push((d, 1)),
        }
    }
    let _ = writeln!(s, "VAR\n{} {}", var_domains.len(), runs.len());
    for (d, k) in &runs {
        let _ = writeln!(s, "{} {k}", d.tag());
    }
    let _ = writeln!(s);
    let ints: Vec<usize> = columns
        .iter()
        .enumerate()
        .filter(|(_, c)| c.kind.is_integral())
        .map(|(j, _)| j)
        .collect();
    if !ints.is_empty() {
        let _ = writeln!(s, "INT\n{}", ints.len());
        for j in ints {
            let _ = writeln!(s, "{j}");
        }
        let _ = writeln!(s);
    }
}

/// `CON`: the blocks' domains and sizes.
fn write_con(s: &mut String, blocks: &[Block]) {
    let m: usize = blocks.iter().map(|b| b.1.len()).sum();
    if m > 0 {
        let _ = writeln!(s, "CON\n{m} {}", blocks.len());
        for (d, rows) in blocks {
            let _ = writeln!(s, "{} {}", d.tag(), rows.len());
        }
        let _ = writeln!(s);
    }
}

/// `ACOORD` and `BCOORD`: the rows' coefficients and constants, row by row.
fn write_coordinates(s: &mut String, blocks: &[Block]) {
    let mut a_entries = String::new();
    let mut b_entries = String::new();
    let (mut na, mut nb) = (0usize, 0usize);
    let mut i = 0usize;
    for (_, rows) in blocks {
        for (coeffs, b) in rows {
            for &(j, a) in coeffs {
                let _ = writeln!(a_entries, "{i} {j} {}", num(a));
                na += 1;
            }
            if *b != 0.0 {
                let _ = writeln!(b_entries, "{i} {}", num(*b));
                nb += 1;
            }
            i += 1;
        }
    }
    if na > 0 {
        let _ = writeln!(s, "ACOORD\n{na}\n{a_entries}");
    }
    if nb > 0 {
        let _ = writeln!(s, "BCOORD\n{nb}\n{b_entries}");
    }
}

impl Model {
    /// The model as CBF text (cones kept; a quadratic objective in epigraph form — see
    /// [`crate::format::cbf`]).
    pub fn to_cbf(&self) -> Result<String> {
        write_cbf(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_reproduce_the_quadratic_form() {
        // ½xᵀQx with Q = [[4, 2], [2, 2]] (upper triangle), plus an isolated 2·x₂² term.
        let q = vec![(0, 0, 4.0), (0, 1, 2.0), (1, 1, 2.0), (2, 2, 4.0)];
        let f = square_factors(&q);
        for x in [[1.0, -2.0, 0.5], [0.3, 0.7, -1.0]] {
            let want = 0.5 * (4.0 * x[0] * x[0] + 2.0 * 2.0 * x[0] * x[1] + 2.0 * x[1] * x[1])
                + 0.5 * 4.0 * x[2] * x[2];
            let got: f64 = f
                .iter()
                .map(|r| r.iter().map(|&(j, a)| a * x[j]).sum::<f64>().powi(2))
                .sum();
            assert!((want - got).abs() < 1e-12, "{want} vs {got}");
        }
    }
}

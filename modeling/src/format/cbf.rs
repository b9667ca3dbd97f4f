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
use crate::algebra::constraint::Cone;
use crate::algebra::expr::{LinExpr, QuadExpr};
use crate::algebra::variable::{Var, VarKind};
use crate::error::{ModelError, Result};
use crate::ir::row::canonical;
use crate::lower::lower;
use crate::model::{ConstraintKind, Model, ObjectiveSense};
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
    let mut names: IndexMap<usize, String> = IndexMap::new();
    let mut model_name = String::from("cbf");
    let mut raw = Vec::new();
    for (k, l) in text.lines().enumerate() {
        let t = l.trim();
        if let Some(rest) = t.strip_prefix("#v ") {
            let f = tokens(rest);
            if f.len() == 2 {
                if let Ok(j) = f[0].parse::<usize>() {
                    names.insert(j, f[1].to_string());
                }
            }
            continue;
        }
        if let Some(rest) = t.strip_prefix("# strider model ") {
            let rest = rest.trim();
            if !rest.is_empty() && !rest.contains(char::is_whitespace) {
                model_name = rest.to_string();
            }
            continue;
        }
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        raw.push((k + 1, t));
    }
    let mut lines = Lines { lines: raw, pos: 0 };
    let mut version_seen = false;
    let mut sense = ObjectiveSense::Minimize;
    let mut var_blocks: Option<Vec<(Domain, usize)>> = None;
    let mut con_blocks: Option<Vec<(Domain, usize)>> = None;
    let mut n = 0usize;
    let mut m = 0usize;
    let mut ints: Vec<usize> = Vec::new();
    let mut obj: Vec<(usize, f64)> = Vec::new();
    let mut obj_const = 0.0;
    let mut acoord: Vec<(usize, usize, f64)> = Vec::new();
    let mut bcoord: Vec<f64> = Vec::new();
    while let Some((ln, line)) = lines.next() {
        let kw = line;
        match kw {
            "VER" => {
                let (l, v) = lines.need("VER", ln)?;
                let ver = parse_usize(v, l, "VER")?;
                if !(1..=3).contains(&ver) {
                    return Err(parse_error(
                        "CBF",
                        l,
                        format!("version {ver} is not supported (versions 1 to 3 are)"),
                    ));
                }
                version_seen = true;
            }
            "OBJSENSE" => {
                let (l, s) = lines.need("OBJSENSE", ln)?;
                sense = match s {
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
            }
            "VAR" => {
                if var_blocks.is_some() {
                    return Err(parse_error("CBF", ln, "VAR given twice"));
                }
                let b = read_blocks(&mut lines, "VAR", ln)?;
                n = b.iter().map(|x| x.1).sum();
                var_blocks = Some(b);
            }
            "CON" => {
                if con_blocks.is_some() {
                    return Err(parse_error("CBF", ln, "CON given twice"));
                }
                let b = read_blocks(&mut lines, "CON", ln)?;
                m = b.iter().map(|x| x.1).sum();
                con_blocks = Some(b);
                bcoord = vec![0.0; m];
            }
            "INT" => {
                if var_blocks.is_none() {
                    return Err(parse_error("CBF", ln, "INT before VAR"));
                }
                for (l, t) in read_entries(&mut lines, "INT", ln, 1)? {
                    ints.push(index(t[0], l, "INT", n)?);
                }
            }
            "OBJACOORD" => {
                if var_blocks.is_none() {
                    return Err(parse_error("CBF", ln, "OBJACOORD before VAR"));
                }
                for (l, t) in read_entries(&mut lines, "OBJACOORD", ln, 2)? {
                    let j = index(t[0], l, "OBJACOORD", n)?;
                    obj.push((j, parse_f64(t[1], l, "OBJACOORD")?));
                }
            }
            "OBJBCOORD" => {
                let (l, v) = lines.need("OBJBCOORD", ln)?;
                obj_const = parse_f64(v, l, "OBJBCOORD")?;
            }
            "ACOORD" => {
                if var_blocks.is_none() || con_blocks.is_none() {
                    return Err(parse_error("CBF", ln, "ACOORD before VAR and CON"));
                }
                for (l, t) in read_entries(&mut lines, "ACOORD", ln, 3)? {
                    let i = index(t[0], l, "ACOORD row", m)?;
                    let j = index(t[1], l, "ACOORD column", n)?;
                    acoord.push((i, j, parse_f64(t[2], l, "ACOORD")?));
                }
            }
            "BCOORD" => {
                if con_blocks.is_none() {
                    return Err(parse_error("CBF", ln, "BCOORD before CON"));
                }
                for (l, t) in read_entries(&mut lines, "BCOORD", ln, 2)? {
                    let i = index(t[0], l, "BCOORD", m)?;
                    bcoord[i] += parse_f64(t[1], l, "BCOORD")?;
                }
            }
            "PSDVAR" | "PSDCON" | "OBJFCOORD" | "FCOORD" | "HCOORD" | "DCOORD" => {
                return Err(parse_error(
                    "CBF",
                    ln,
                    format!("`{kw}`: semidefinite parts are not supported (only linear and second-order cone problems)"),
                ))
            }
            "POWCONES" | "POW*CONES" => {
                return Err(parse_error(
                    "CBF",
                    ln,
                    format!("`{kw}`: power cones are not supported"),
                ))
            }
            other => {
                return Err(parse_error(
                    "CBF",
                    ln,
                    format!("unknown keyword `{other}`"),
                ))
            }
        }
    }
    if !version_seen {
        return Err(parse_error("CBF", 1, "the file has no VER section"));
    }
    let var_blocks = var_blocks.unwrap_or_default();
    let con_blocks = con_blocks.unwrap_or_default();
    build_model(
        &model_name,
        &names,
        sense,
        &var_blocks,
        &con_blocks,
        &ints,
        &obj,
        obj_const,
        &acoord,
        &bcoord,
    )
}

#[allow(clippy::too_many_arguments)]
fn build_model(
    model_name: &str,
    names: &IndexMap<usize, String>,
    sense: ObjectiveSense,
    var_blocks: &[(Domain, usize)],
    con_blocks: &[(Domain, usize)],
    ints: &[usize],
    obj: &[(usize, f64)],
    obj_const: f64,
    acoord: &[(usize, usize, f64)],
    bcoord: &[f64],
) -> Result<Model> {
    let n: usize = var_blocks.iter().map(|b| b.1).sum();
    let m = bcoord.len();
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
    // Rows of A, coefficients merged.
    let mut rows: Vec<Vec<(usize, f64)>> = vec![Vec::new(); m];
    for &(i, j, a) in acoord {
        rows[i].push((j, a));
    }
    let rows: Vec<Vec<(usize, f64)>> = rows.into_iter().map(canonical).collect();
    // Row domains; singleton scalar rows become bounds where the interval stays non-empty.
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
    let mut as_bound = vec![false; m];
    for i in 0..m {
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
    let mut is_int = vec![false; n];
    for &j in ints {
        is_int[j] = true;
    }
    let mut model = Model::new(model_name);
    let mut vars: Vec<Var> = Vec::with_capacity(n);
    for j in 0..n {
        let name = names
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
    let expr = |i: usize| {
        let mut e = LinExpr::from_terms(rows[i].iter().map(|&(j, a)| (vars[j], a)));
        e += LinExpr::constant(bcoord[i]);
        e
    };
    let mut next_cone = con_cones.iter().peekable();
    let mut i = 0;
    while i < m {
        if let Some(&&(d, s, size)) = next_cone.peek() {
            if s == i {
                let exprs: Vec<LinExpr> = (i..i + size).map(expr).collect();
                model.add_cone(format!("cone{i}"), cone_of(d, exprs))?;
                next_cone.next();
                i += size;
                continue;
            }
        }
        if !as_bound[i] && row_domain[i] != Domain::Free {
            let e = expr(i);
            let c = match row_domain[i] {
                Domain::NonNeg => e.geq(0.0),
                Domain::NonPos => e.leq(0.0),
                _ => e.equals(0.0),
            };
            model.add_constraint(format!("c{i}"), c)?;
        }
        i += 1;
    }
    for &(d, s, size) in &var_cones {
        let exprs: Vec<LinExpr> = (s..s + size).map(|j| LinExpr::from(vars[j])).collect();
        model.add_cone(format!("vcone{s}"), cone_of(d, exprs))?;
    }
    let mut e = LinExpr::constant(obj_const);
    for &(j, a) in obj {
        e.add_term(vars[j], a);
    }
    model.set_objective(sense, QuadExpr::from(e))?;
    Ok(model)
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
    let mut idx: IndexMap<usize, usize> = IndexMap::new();
    for &(i, j, _) in q {
        for v in [i, j] {
            let k = idx.len();
            idx.entry(v).or_insert(k);
        }
    }
    let mut parent: Vec<usize> = (0..idx.len()).collect();
    fn find(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    for &(i, j, _) in q {
        let (a, b) = (find(&mut parent, idx[&i]), find(&mut parent, idx[&j]));
        if a != b {
            parent[a] = b;
        }
    }
    let mut blocks: IndexMap<usize, Vec<usize>> = IndexMap::new();
    for k in 0..idx.len() {
        let r = find(&mut parent, k);
        blocks.entry(r).or_default().push(k);
    }
    let cols: Vec<usize> = idx.keys().copied().collect();
    let mut out = Vec::new();
    for members in blocks.values() {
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
    let mut n = low.columns.len();
    let objective = &low.objective;
    let factors = square_factors(&objective.q);
    let epigraph = if objective.q.is_empty() {
        None
    } else {
        let j = n;
        n += 1;
        Some(j)
    };
    // Variable domains and bound rows.
    let mut var_domains: Vec<Domain> = Vec::with_capacity(n);
    let mut blocks: Vec<Block> = Vec::new();
    for (j, col) in low.columns.iter().enumerate() {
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
                push_scalar(&mut blocks, Domain::NonNeg, vec![(j, -1.0)], hi)
            }
            Domain::NonPos if lo.is_finite() => {
                push_scalar(&mut blocks, Domain::NonNeg, vec![(j, 1.0)], -lo)
            }
            Domain::Free if lo == hi => push_scalar(&mut blocks, Domain::Zero, vec![(j, 1.0)], -lo),
            Domain::Free => {
                if lo.is_finite() {
                    push_scalar(&mut blocks, Domain::NonNeg, vec![(j, 1.0)], -lo);
                }
                if hi.is_finite() {
                    push_scalar(&mut blocks, Domain::NonNeg, vec![(j, -1.0)], hi);
                }
            }
            _ => {}
        }
    }
    if epigraph.is_some() {
        var_domains.push(Domain::Free);
    }
    for r in &low.rows {
        let (lo, hi) = (r.lo, r.hi);
        if lo == hi {
            push_scalar(&mut blocks, Domain::Zero, r.coeffs.clone(), -lo);
        } else {
            if lo.is_finite() {
                push_scalar(&mut blocks, Domain::NonNeg, r.coeffs.clone(), -lo);
            }
            if hi.is_finite() {
                push_scalar(&mut blocks, Domain::NonPos, r.coeffs.clone(), -hi);
            }
        }
    }
    let aff = |e: &LinExpr| {
        (
            canonical(e.terms().map(|(v, a)| (v.index(), a)).collect()),
            e.constant_term(),
        )
    };
    for entry in model.constraints() {
        if let ConstraintKind::Cone(cone) = &entry.kind {
            let d = match cone {
                Cone::SecondOrder { .. } => Domain::Soc,
                Cone::RotatedSecondOrder { .. } => Domain::RotatedSoc,
            };
            blocks.push((d, cone.expressions().into_iter().map(aff).collect()));
        }
    }
    if let Some(t) = epigraph {
        // 2·τ·½ ≥ Σ_k (f_kᵀx)²
        let mut rows = vec![(vec![(t, 1.0)], 0.0), (Vec::new(), 0.5)];
        rows.extend(factors.into_iter().map(|f| (f, 0.0)));
        if rows.len() == 2 {
            rows.push((Vec::new(), 0.0));
        }
        blocks.push((Domain::RotatedSoc, rows));
    }
    // Objective: the model's sense; the lowered form is a minimisation (negated when maximising).
    let sign = if objective.negated { -1.0 } else { 1.0 };
    let mut obj: Vec<(usize, f64)> = objective
        .c
        .iter()
        .enumerate()
        .filter(|(_, c)| **c != 0.0)
        .map(|(j, c)| (j, sign * c))
        .collect();
    if let Some(t) = epigraph {
        obj.push((t, sign));
    }
    let offset = sign * objective.offset;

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
    let _ = writeln!(
        s,
        "OBJSENSE\n{}\n",
        if objective.negated { "MAX" } else { "MIN" }
    );
    // VAR: runs of equal domains.
    let mut runs: Vec<(Domain, usize)> = Vec::new();
    for &d in &var_domains {
        match runs.last_mut() {
            Some((last, k)) if *last == d => *k += 1,
            _ => runs.push((d, 1)),
        }
    }
    let _ = writeln!(s, "VAR\n{n} {}", runs.len());
    for (d, k) in &runs {
        let _ = writeln!(s, "{} {k}", d.tag());
    }
    let _ = writeln!(s);
    let ints: Vec<usize> = low
        .columns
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
    let m: usize = blocks.iter().map(|b| b.1.len()).sum();
    if m > 0 {
        let _ = writeln!(s, "CON\n{m} {}", blocks.len());
        for (d, rows) in &blocks {
            let _ = writeln!(s, "{} {}", d.tag(), rows.len());
        }
        let _ = writeln!(s);
    }
    if !obj.is_empty() {
        let _ = writeln!(s, "OBJACOORD\n{}", obj.len());
        for (j, a) in &obj {
            let _ = writeln!(s, "{j} {}", num(*a));
        }
        let _ = writeln!(s);
    }
    if offset != 0.0 {
        let _ = writeln!(s, "OBJBCOORD\n{}\n", num(offset));
    }
    let mut a_entries = String::new();
    let mut b_entries = String::new();
    let (mut na, mut nb) = (0usize, 0usize);
    let mut i = 0usize;
    for (_, rows) in &blocks {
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
    Ok(s)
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

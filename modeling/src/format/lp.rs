//! CPLEX LP writer.
//!
//! Objective `cᵀx + ½xᵀQx + offset` is written as `obj: c·x + [ Q_ii x_i ^ 2 + 2 Q_ij x_i * x_j ] / 2
//! + offset`; a range `lo ≤ a·x ≤ hi` as two rows `name#lo`, `name#hi` (readers disagree on double
//! inequalities); bounds explicitly unless `[0, +∞)`; integer columns
//! under `General`, binaries under `Binary`.

use super::parse_error::parse_error;
use crate::algebra::constraint::LinearConstraint;
use crate::algebra::expr::{LinExpr, QuadExpr};
use crate::algebra::variable::{Var, VarKind};
use crate::error::{ModelError, Result};
use crate::ir::row::canonical;
use crate::lower::MilpForm;
use crate::model::{Model, ObjectiveSense};
use crate::text::number::{exact_num as num, exact_num_or_infinite};
use crate::text::unique::UniqueNames;
use indexmap::IndexMap;
use std::fmt::Write;

/// A number in an LP file: exact, with `+inf` / `-inf`.
fn lp_num(v: f64) -> String {
    exact_num_or_infinite(v, "+inf", "-inf")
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
/// with a digit, `.`, or looks like a number gets a `_` prefix, clashes get `_2`, `_3`, …
/// ([`UniqueNames`] with `_`).
pub fn lp_names(names: &[String]) -> Vec<String> {
    let mut given = UniqueNames::new("_");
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
            given.claim(&base)
        })
        .collect()
}

/// Writes `form` as CPLEX LP text. Names are made LP-safe with [`lp_names`]; every renamed
/// column or row is listed in a comment at the top (`\ name LP_NAME = ORIGINAL`).
pub fn write_lp(form: &MilpForm) -> String {
    let names = &lp_names(&form.col_names);
    let (orig_rows, bodies) = row_bodies(form, names);
    let row_names = lp_names(&orig_rows);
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
    let _ = writeln!(s, " obj: {}", objective_text(form, names));
    let _ = writeln!(s, "Subject To");
    for (n, line) in row_names.iter().zip(&bodies) {
        let _ = writeln!(s, " {n}: {line}");
    }
    write_bounds(&mut s, form, names);
    write_integers(&mut s, form, names);
    let _ = writeln!(s, "End");
    s
}

/// Each row's name and `body (<=|>=|=) rhs`. LP readers disagree on `lo <= a·x <= hi` (HiGHS
/// rejects it): a range becomes two rows, `name#lo` and `name#hi`.
fn row_bodies(form: &MilpForm, names: &[String]) -> (Vec<String>, Vec<String>) {
    let rows = form.a.rows();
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
    (orig_rows, bodies)
}

/// `c·x + [ Q_ii x_i ^ 2 + 2 Q_ij x_i * x_j ] / 2 ± offset` (`0 x₀` when empty).
fn objective_text(form: &MilpForm, names: &[String]) -> String {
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
    obj
}

/// `Bounds`: explicitly unless `[0, +∞)`; a column in no row and not in the objective is
/// declared with `>= 0` all the same.
fn write_bounds(s: &mut String, form: &MilpForm, names: &[String]) {
    let _ = writeln!(s, "Bounds");
    let mut used: Vec<bool> = (0..form.num_cols())
        .map(|j| form.a.col_ptr[j + 1] > form.a.col_ptr[j] || form.c[j] != 0.0)
        .collect();
    for &(i, j, _) in &form.q {
        used[i] = true;
        used[j] = true;
    }
    for j in 0..form.num_cols() {
        let (lo, hi) = (form.col_lo[j], form.col_hi[j]);
        let n = &names[j];
        if lo == hi {
            let _ = writeln!(s, " {n} = {}", lp_num(lo));
        } else if lo == f64::NEG_INFINITY && hi == f64::INFINITY {
            let _ = writeln!(s, " {n} free");
        } else if lo != 0.0 || hi != f64::INFINITY {
            let _ = writeln!(s, " {} <= {n} <= {}", lp_num(lo), lp_num(hi));
        } else if !used[j] {
            // A column in no row and not in the objective must still be declared, or a reader
            // drops it (found by the lp_reader fuzz target).
            let _ = writeln!(s, " {n} >= 0");
        }
    }
}

/// `General` (integer columns other than `[0, 1]`) and `Binary` (integer `[0, 1]` columns).
fn write_integers(s: &mut String, form: &MilpForm, names: &[String]) {
    let binary = |j: usize| form.col_lo[j] == 0.0 && form.col_hi[j] == 1.0;
    let ints: Vec<&str> = (0..form.num_cols())
        .filter(|&j| form.integrality[j] && !binary(j))
        .map(|j| names[j].as_str())
        .collect();
    let bins: Vec<&str> = (0..form.num_cols())
        .filter(|&j| form.integrality[j] && binary(j))
        .map(|j| names[j].as_str())
        .collect();
    if !ints.is_empty() {
        let _ = writeln!(s, "General\n {}", ints.join(" "));
    }
    if !bins.is_empty() {
        let _ = writeln!(s, "Binary\n {}", bins.join(" "));
    }
}

impl Model {
    /// The model as CPLEX LP text (fails for models with cones).
    pub fn to_lp(&self) -> Result<String> {
        Ok(write_lp(&MilpForm::from_model(self)?))
    }
}

// ------------------------------------------------------------------------------------------
// Reader
// ------------------------------------------------------------------------------------------

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(f64),
    Name(String),
    /// `+ - * ^ [ ] / :`, `<=` (also `<`, `=<`), `>=` (also `>`, `=>`), `=`, `->`.
    Op(&'static str),
}

#[derive(Clone, Debug)]
struct Token {
    tok: Tok,
    line: usize,
}

fn lp_err(line: usize, message: impl Into<String>) -> ModelError {
    parse_error("LP", line, message)
}

fn is_name_start(c: char) -> bool {
    c.is_ascii_alphabetic() || "_!\"#$%&();?@'{}|~".contains(c)
}

fn is_name_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || "_.!\"#$%&()/,;?@'{}|~".contains(c)
}

/// Tokens and the comment lines (`\ ...`, text after the backslash) with their line numbers.
fn tokenize(text: &str) -> Result<(Vec<Token>, Vec<String>)> {
    let mut toks = Vec::new();
    let mut comments = Vec::new();
    for (ln0, line) in text.lines().enumerate() {
        let ln = ln0 + 1;
        let chars: Vec<char> = line.chars().collect();
        let mut k = 0;
        while k < chars.len() {
            let c = chars[k];
            if c.is_whitespace() {
                k += 1;
                continue;
            }
            if c == '\\' {
                comments.push(chars[k + 1..].iter().collect::<String>());
                break;
            }
            let start = k;
            let tok = if c.is_ascii_digit()
                || (c == '.' && chars.get(k + 1).is_some_and(|d| d.is_ascii_digit()))
            {
                while k < chars.len() && (chars[k].is_ascii_digit() || chars[k] == '.') {
                    k += 1;
                }
                if k < chars.len() && (chars[k] == 'e' || chars[k] == 'E') {
                    let mut e = k + 1;
                    if e < chars.len() && (chars[e] == '+' || chars[e] == '-') {
                        e += 1;
                    }
                    if e < chars.len() && chars[e].is_ascii_digit() {
                        while e < chars.len() && chars[e].is_ascii_digit() {
                            e += 1;
                        }
                        k = e;
                    }
                }
                let s: String = chars[start..k].iter().collect();
                Tok::Num(
                    s.parse()
                        .map_err(|_| lp_err(ln, format!("`{s}` is not a number")))?,
                )
            } else if is_name_start(c) {
                while k < chars.len() && is_name_char(chars[k]) {
                    k += 1;
                }
                Tok::Name(chars[start..k].iter().collect())
            } else {
                let next = chars.get(k + 1).copied();
                let (op, len) = match (c, next) {
                    ('<', Some('=')) | ('=', Some('<')) => ("<=", 2),
                    ('>', Some('=')) | ('=', Some('>')) => (">=", 2),
                    ('-', Some('>')) => ("->", 2),
                    ('<', _) => ("<=", 1),
                    ('>', _) => (">=", 1),
                    ('=', _) => ("=", 1),
                    ('+', _) => ("+", 1),
                    ('-', _) => ("-", 1),
                    ('*', _) => ("*", 1),
                    ('^', _) => ("^", 1),
                    ('[', _) => ("[", 1),
                    (']', _) => ("]", 1),
                    ('/', _) => ("/", 1),
                    (':', _) => (":", 1),
                    _ => return Err(lp_err(ln, format!("unexpected character `{c}`"))),
                };
                k += len;
                Tok::Op(op)
            };
            toks.push(Token { tok, line: ln });
        }
    }
    Ok((toks, comments))
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Section {
    Objective(ObjectiveSense),
    Constraints,
    Bounds,
    General,
    Binary,
    End,
}

/// Variables and rows as read, before the model is built.
#[derive(Default)]
struct LpData {
    vars: IndexMap<String, LpVar>,
    rows: Vec<LpRow>,
    obj_lin: Vec<(usize, f64)>,
    obj_quad: Vec<(usize, usize, f64)>,
    obj_const: f64,
    sense: ObjectiveSense,
}

struct LpVar {
    lo: f64,
    hi: f64,
    lo_set: bool,
    hi_set: bool,
    kind: VarKind,
    line: usize,
}

struct LpRow {
    name: String,
    terms: Vec<(usize, f64)>,
    lo: f64,
    hi: f64,
}

impl LpData {
    fn var(&mut self, name: &str, line: usize) -> usize {
        if let Some(j) = self.vars.get_index_of(name) {
            return j;
        }
        self.vars.insert(
            name.to_string(),
            LpVar {
                lo: 0.0,
                hi: f64::INFINITY,
                lo_set: false,
                hi_set: false,
                kind: VarKind::Continuous,
                line,
            },
        );
        self.vars.len() - 1
    }
}

struct Parser {
    toks: Vec<Token>,
    pos: usize,
    last_line: usize,
}

fn infinite_name(s: &str) -> bool {
    s.eq_ignore_ascii_case("inf") || s.eq_ignore_ascii_case("infinity")
}

impl Parser {
    fn peek(&self) -> Option<&Token> {
        self.toks.get(self.pos)
    }
    fn peek_at(&self, k: usize) -> Option<&Token> {
        self.toks.get(self.pos + k)
    }
    fn line(&self) -> usize {
        self.peek().map_or(self.last_line, |t| t.line)
    }
    fn bump(&mut self) -> Option<Token> {
        let t = self.toks.get(self.pos).cloned();
        self.pos += 1;
        t
    }
    fn is_op(&self, op: &str) -> bool {
        matches!(self.peek(), Some(Token { tok: Tok::Op(o), .. }) if *o == op)
    }
    /// A section keyword at the current token (which must start a line and not be a label):
    /// the section and how many tokens it spans.
    fn section(&self) -> Option<(Section, usize)> {
        let t = self.peek()?;
        let Tok::Name(w) = &t.tok else { return None };
        if matches!(
            self.peek_at(1),
            Some(Token {
                tok: Tok::Op(":"),
                ..
            })
        ) {
            return None;
        }
        let w = w.to_ascii_lowercase();
        let next = match self.peek_at(1) {
            Some(Token {
                tok: Tok::Name(n),
                line,
                ..
            }) if *line == t.line => Some(n.to_ascii_lowercase()),
            _ => None,
        };
        let sec = match w.as_str() {
            "minimize" | "minimise" | "minimum" | "min" => {
                (Section::Objective(ObjectiveSense::Minimize), 1)
            }
            "maximize" | "maximise" | "maximum" | "max" => {
                (Section::Objective(ObjectiveSense::Maximize), 1)
            }
            "subject" if next.as_deref() == Some("to") => (Section::Constraints, 2),
            "such" if next.as_deref() == Some("that") => (Section::Constraints, 2),
            "st" | "s.t." | "st." => (Section::Constraints, 1),
            "bounds" | "bound" => (Section::Bounds, 1),
            "general" | "generals" | "gen" | "integer" | "integers" => (Section::General, 1),
            "binary" | "binaries" | "bin" => (Section::Binary, 1),
            "end" => (Section::End, 1),
            _ => return None,
        };
        Some(sec)
    }
    /// Sections this reader refuses, with the reason.
    fn unsupported_section(&self) -> Option<&'static str> {
        let t = self.peek()?;
        let Tok::Name(w) = &t.tok else { return None };
        if matches!(
            self.peek_at(1),
            Some(Token {
                tok: Tok::Op(":"),
                ..
            })
        ) {
            return None;
        }
        match w.to_ascii_lowercase().as_str() {
            "semi" | "semis" | "semi-continuous" => {
                Some("semi-continuous variables are not supported")
            }
            "sos" => Some("SOS constraints are not supported"),
            "lazy" => Some("lazy constraints are not supported"),
            "user" => Some("user cuts are not supported"),
            "pwlobj" | "general_constraints" | "genconstraints" => {
                Some("general (nonlinear) constraints are not supported")
            }
            _ => None,
        }
    }
    fn at_section(&self) -> bool {
        self.section().is_some() || self.unsupported_section().is_some()
    }
    /// A signed number or ±inf.
    fn number(&mut self, what: &str) -> Result<f64> {
        let line = self.line();
        let mut sign = 1.0;
        while self.is_op("+") || self.is_op("-") {
            if self.is_op("-") {
                sign = -sign;
            }
            self.bump();
        }
        match self.bump().map(|t| t.tok) {
            Some(Tok::Num(v)) => Ok(sign * if v >= 1e30 { f64::INFINITY } else { v }),
            Some(Tok::Name(n)) if infinite_name(&n) => Ok(sign * f64::INFINITY),
            Some(t) => Err(lp_err(
                line,
                format!("{what}: expected a number, found {}", describe(&t)),
            )),
            None => Err(lp_err(line, format!("{what}: unexpected end of file"))),
        }
    }
    /// True when the token after the current one is `:` (the current one is a label).
    fn label_next(&self) -> bool {
        matches!(
            self.peek_at(1),
            Some(Token {
                tok: Tok::Op(":"),
                ..
            })
        )
    }
    /// True at `<=`, `>=` or `=`.
    fn at_comparison(&self) -> bool {
        self.is_op("<=") || self.is_op(">=") || self.is_op("=")
    }
    /// A run of `+` and `-`: the sign they make, and whether there was any.
    fn signs(&mut self) -> (f64, bool) {
        let mut sign = 1.0;
        let mut signed = false;
        while self.is_op("+") || self.is_op("-") {
            if self.is_op("-") {
                sign = -sign;
            }
            signed = true;
            self.bump();
        }
        (sign, signed)
    }
    /// An optional number (and `*`) after the signs: the coefficient and whether a number was
    /// there.
    fn coefficient(&mut self, sign: f64) -> (f64, bool) {
        if let Some(Token {
            tok: Tok::Num(v), ..
        }) = self.peek()
        {
            let coef = sign * *v;
            self.bump();
            if self.is_op("*") {
                self.bump();
            }
            return (coef, true);
        }
        (sign, false)
    }
    /// A linear expression (and, where `quad` is allowed, `[ … ]` or `[ … ] / 2` parts) up to a
    /// comparison operator, a section keyword or the end. Returns the constant as well.
    fn expression(
        &mut self,
        data: &mut LpData,
        what: &str,
        mut quad: Option<&mut Vec<(usize, usize, f64)>>,
    ) -> Result<(Vec<(usize, f64)>, f64)> {
        let mut terms = Vec::new();
        let mut constant = 0.0;
        let mut first = true;
        loop {
            if self.at_section() || self.peek().is_none() || self.at_comparison() {
                break;
            }
            // A label `name:` starts the next constraint (expressions cannot contain `:`).
            if self.label_next() && !terms.is_empty() {
                break;
            }
            let line = self.line();
            let (sign, signed) = self.signs();
            if !signed && !first {
                let t = self.peek().map(|t| describe(&t.tok)).unwrap_or_default();
                return Err(lp_err(
                    line,
                    format!("{what}: expected `+` or `-` before {t}"),
                ));
            }
            first = false;
            let (coef, has_num) = self.coefficient(sign);
            if self.is_op("->") {
                return Err(lp_err(line, "indicator constraints are not supported"));
            }
            let ends = self.peek().is_none()
                || self.at_section()
                || self.at_comparison()
                || self.label_next();
            if ends {
                if has_num {
                    constant += coef;
                    continue;
                }
                return Err(lp_err(line, format!("{what}: dangling sign at the end")));
            }
            match self.peek().map(|t| t.tok.clone()) {
                Some(Tok::Op("[")) => self.bracket(data, what, coef, quad.as_deref_mut())?,
                Some(Tok::Name(n)) if !(has_num && infinite_name(&n)) => {
                    self.bump();
                    if self.is_op("^") || self.is_op("*") {
                        return Err(lp_err(
                            line,
                            format!("{what}: quadratic term outside `[ … ]`"),
                        ));
                    }
                    let j = data.var(&n, line);
                    terms.push((j, coef));
                }
                _ if has_num => constant += coef,
                Some(t) => {
                    return Err(lp_err(line, format!("{what}: unexpected {}", describe(&t))));
                }
                None => return Err(lp_err(line, format!("{what}: unexpected end of file"))),
            }
        }
        Ok((terms, constant))
    }
    /// `[ … ]` or `[ … ] / d` at the current `[`, scaled by `coef / d`, into `quad` (only the
    /// objective has one).
    fn bracket(
        &mut self,
        data: &mut LpData,
        what: &str,
        coef: f64,
        quad: Option<&mut Vec<(usize, usize, f64)>>,
    ) -> Result<()> {
        let line = self.line();
        self.bump();
        let Some(q) = quad else {
            return Err(lp_err(
                line,
                format!("{what}: quadratic terms are only supported in the objective"),
            ));
        };
        let mut part = Vec::new();
        self.quadratic(data, &mut part)?;
        let mut scale = coef;
        if self.is_op("/") {
            self.bump();
            let d = self.number("the divisor after `]`")?;
            if d == 0.0 || !d.is_finite() {
                return Err(lp_err(line, "`[ … ] / d` needs a finite non-zero d"));
            }
            scale /= d;
        }
        q.extend(part.into_iter().map(|(i, j, v)| (i, j, v * scale)));
        Ok(())
    }
    /// The inside of `[ … ]` up to and including `]`: `c x ^ 2` and `c x * y` terms.
    fn quadratic(&mut self, data: &mut LpData, out: &mut Vec<(usize, usize, f64)>) -> Result<()> {
        loop {
            let line = self.line();
            if self.is_op("]") {
                self.bump();
                return Ok(());
            }
            let mut coef = 1.0;
            while self.is_op("+") || self.is_op("-") {
                if self.is_op("-") {
                    coef = -coef;
                }
                self.bump();
            }
            if let Some(Token {
                tok: Tok::Num(v), ..
            }) = self.peek()
            {
                coef *= *v;
                self.bump();
            }
            let a = match self.bump().map(|t| t.tok) {
                Some(Tok::Name(n)) => data.var(&n, line),
                Some(t) => {
                    return Err(lp_err(
                        line,
                        format!(
                            "quadratic term: expected a variable, found {}",
                            describe(&t)
                        ),
                    ))
                }
                None => return Err(lp_err(line, "quadratic term: unexpected end of file")),
            };
            if self.is_op("^") {
                self.bump();
                let p = self.number("exponent")?;
                if p != 2.0 {
                    return Err(lp_err(
                        line,
                        format!("exponent {p}: only `^ 2` is supported"),
                    ));
                }
                out.push((a, a, coef));
            } else if self.is_op("*") {
                self.bump();
                let b = match self.bump().map(|t| t.tok) {
                    Some(Tok::Name(n)) => data.var(&n, line),
                    _ => {
                        return Err(lp_err(
                            line,
                            "quadratic term: expected a variable after `*`",
                        ))
                    }
                };
                out.push((a, b, coef));
            } else {
                return Err(lp_err(
                    line,
                    "quadratic term: expected `^ 2` or `* variable` (linear terms go outside `[ … ]`)",
                ));
            }
        }
    }
    fn comparison(&mut self, what: &str) -> Result<&'static str> {
        let line = self.line();
        match self.bump().map(|t| t.tok) {
            Some(Tok::Op(o)) if o == "<=" || o == ">=" || o == "=" => Ok(o),
            Some(Tok::Op("->")) => Err(lp_err(line, "indicator constraints are not supported")),
            Some(t) => Err(lp_err(
                line,
                format!("{what}: expected <=, >= or =, found {}", describe(&t)),
            )),
            None => Err(lp_err(line, format!("{what}: unexpected end of file"))),
        }
    }
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Num(v) => format!("number {v}"),
        Tok::Name(n) => format!("`{n}`"),
        Tok::Op(o) => format!("`{o}`"),
    }
}

fn sides(op: &str, rhs: f64) -> (f64, f64) {
    match op {
        "<=" => (f64::NEG_INFINITY, rhs),
        ">=" => (rhs, f64::INFINITY),
        _ => (rhs, rhs),
    }
}

fn parse_constraints(p: &mut Parser, data: &mut LpData) -> Result<()> {
    while p.peek().is_some() && !p.at_section() {
        let line = p.line();
        let mut name = None;
        if let (
            Some(Token {
                tok: Tok::Name(n), ..
            }),
            Some(Token {
                tok: Tok::Op(":"), ..
            }),
        ) = (p.peek(), p.peek_at(1))
        {
            name = Some(n.clone());
            p.bump();
            p.bump();
        }
        let what = format!("constraint `{}`", name.as_deref().unwrap_or("(unnamed)"));
        // `lo <= expr <= hi` (a number, then a comparison).
        let mut k = 0;
        while matches!(
            p.peek_at(k),
            Some(Token {
                tok: Tok::Op("+" | "-"),
                ..
            })
        ) {
            k += 1;
        }
        let ranged = matches!(
            p.peek_at(k),
            Some(Token {
                tok: Tok::Num(_),
                ..
            })
        ) && matches!(
            p.peek_at(k + 1),
            Some(Token {
                tok: Tok::Op("<=" | ">=" | "="),
                ..
            })
        );
        let (terms, lo, hi) = if ranged {
            let first = p.number(&what)?;
            let op1 = p.comparison(&what)?;
            let (terms, c) = p.expression(data, &what, None)?;
            let op2 = p.comparison(&what)?;
            let second = p.number(&what)?;
            if op1 != op2 || op1 == "=" {
                return Err(lp_err(
                    line,
                    format!("{what}: a ranged constraint needs `lo <= expr <= hi` (or `>=` twice)"),
                ));
            }
            let (lo, hi) = if op1 == "<=" {
                (first, second)
            } else {
                (second, first)
            };
            (terms, lo - c, hi - c)
        } else {
            let (terms, c) = p.expression(data, &what, None)?;
            let op = p.comparison(&what)?;
            let rhs = p.number(&what)?;
            let (lo, hi) = sides(op, rhs - c);
            (terms, lo, hi)
        };
        if lo.is_nan() || hi.is_nan() || lo > hi || lo == f64::INFINITY || hi == f64::NEG_INFINITY {
            return Err(lp_err(line, format!("{what}: empty range [{lo}, {hi}]")));
        }
        let name = name.unwrap_or_else(|| format!("R{}", data.rows.len() + 1));
        data.rows.push(LpRow {
            name,
            terms,
            lo,
            hi,
        });
    }
    Ok(())
}

/// True when the bound entry at the current token starts with its value (`-1 <= x`, `-inf <= x`).
fn value_first(p: &Parser) -> bool {
    let mut k = 0;
    while matches!(
        p.peek_at(k),
        Some(Token {
            tok: Tok::Op("+" | "-"),
            ..
        })
    ) {
        k += 1;
    }
    match p.peek_at(k) {
        Some(Token {
            tok: Tok::Num(_), ..
        }) => true,
        Some(Token {
            tok: Tok::Name(n), ..
        }) => k > 0 && infinite_name(n),
        _ => false,
    }
}

/// Applies `x op v` (the variable on the left) or `v op x` to the bounds of variable `j`.
fn set_bound(data: &mut LpData, j: usize, op: &str, v: f64, var_left: bool) {
    let b = &mut data.vars[j];
    let op = match (op, var_left) {
        ("<=", false) => ">=",
        (">=", false) => "<=",
        (o, _) => o,
    };
    match op {
        "<=" => {
            b.hi = v;
            b.hi_set = true;
        }
        ">=" => {
            b.lo = v;
            b.lo_set = true;
        }
        _ => {
            b.lo = v;
            b.hi = v;
            b.lo_set = true;
            b.hi_set = true;
        }
    }
}

/// `v op x` and `v op x op w`.
fn bound_value_first(p: &mut Parser, data: &mut LpData, line: usize) -> Result<()> {
    let v = p.number("bound")?;
    let op = p.comparison("bound")?;
    let j = match p.bump().map(|t| t.tok) {
        Some(Tok::Name(n)) => data.var(&n, line),
        _ => {
            return Err(lp_err(
                line,
                "bound: expected a variable after the comparison",
            ))
        }
    };
    set_bound(data, j, op, v, false);
    if p.at_comparison() {
        let op2 = p.comparison("bound")?;
        let w = p.number("bound")?;
        set_bound(data, j, op2, w, true);
    }
    Ok(())
}

/// `x op v` and `x free`; `false` at the end of the file.
fn bound_variable_first(p: &mut Parser, data: &mut LpData, line: usize) -> Result<bool> {
    let j = match p.bump().map(|t| t.tok) {
        Some(Tok::Name(n)) => data.var(&n, line),
        Some(t) => {
            return Err(lp_err(
                line,
                format!("bound: expected a variable, found {}", describe(&t)),
            ))
        }
        None => return Ok(false),
    };
    if let Some(Token {
        tok: Tok::Name(w), ..
    }) = p.peek()
    {
        if w.eq_ignore_ascii_case("free") {
            p.bump();
            let b = &mut data.vars[j];
            b.lo = f64::NEG_INFINITY;
            b.hi = f64::INFINITY;
            b.lo_set = true;
            b.hi_set = true;
            return Ok(true);
        }
    }
    let op = p.comparison("bound")?;
    let v = p.number("bound")?;
    set_bound(data, j, op, v, true);
    Ok(true)
}

fn parse_bounds(p: &mut Parser, data: &mut LpData) -> Result<()> {
    while p.peek().is_some() && !p.at_section() {
        let line = p.line();
        if value_first(p) {
            bound_value_first(p, data, line)?;
        } else if !bound_variable_first(p, data, line)? {
            break;
        }
    }
    Ok(())
}

fn parse_names(p: &mut Parser, data: &mut LpData, kind: VarKind) -> Result<()> {
    while p.peek().is_some() && !p.at_section() {
        let line = p.line();
        match p.bump().map(|t| t.tok) {
            Some(Tok::Name(n)) => {
                let j = data.var(&n, line);
                data.vars[j].kind = kind;
            }
            Some(t) => {
                return Err(lp_err(
                    line,
                    format!("expected a variable name, found {}", describe(&t)),
                ))
            }
            None => break,
        }
    }
    Ok(())
}

/// Skips the header of a section this reader refuses (`semi-continuous`, `sos`, …) at the
/// current token; true when the section is empty (HiGHS writes `semi` and `sos` headers with
/// nothing under them), which is harmless. One with entries is refused by the caller.
fn skip_unsupported_header(p: &mut Parser) -> bool {
    p.bump();
    while p.is_op("-")
        || matches!(p.peek(), Some(Token { tok: Tok::Name(n), .. }) if n.eq_ignore_ascii_case("continuous") || n.eq_ignore_ascii_case("constraints") || n.eq_ignore_ascii_case("cuts"))
    {
        p.bump();
    }
    p.peek().is_none() || p.at_section()
}

/// The objective after its keyword: an optional `name:` label, then the expression.
fn parse_objective(p: &mut Parser, data: &mut LpData) -> Result<()> {
    if let (
        Some(Token {
            tok: Tok::Name(_), ..
        }),
        Some(Token {
            tok: Tok::Op(":"), ..
        }),
    ) = (p.peek(), p.peek_at(1))
    {
        p.bump();
        p.bump();
    }
    let mut quad = Vec::new();
    let (lin, c) = p.expression(data, "objective", Some(&mut quad))?;
    if p.at_comparison() {
        return Err(lp_err(p.line(), "objective: unexpected comparison"));
    }
    data.obj_lin = lin;
    data.obj_quad = quad;
    data.obj_const = c;
    Ok(())
}

/// Reads CPLEX LP text into a [`Model`].
///
/// Sections (keywords case-insensitive, anywhere but before a `:` label): `Minimize`/`Maximize` (also
/// `min`, `max`, `minimum`, …) with an optional `name:` label, linear terms, a constant, and
/// quadratic terms `[ a x ^ 2 + b x * y ] / 2` (or without `/ 2`); `Subject To` (`st`, `s.t.`,
/// `such that`) with `name: expr (<=|>=|=) rhs` and ranges `lo <= expr <= hi` (unnamed rows are
/// `R1, R2, …`); `Bounds` (`x <= 4`, `-1 <= x <= 4`, `x = 3`, `x free`, `x >= -inf`);
/// `General`/`Generals`/`Integers`; `Binary`/`Binaries`; `End`. `\` starts a comment. Default
/// bounds are `[0, +∞)`; a binary is `[0, 1]` within any bounds given.
///
/// Files written by [`write_lp`] come back as their model: the `\ name LP = ORIGINAL` comments
/// restore the original names, a range written as the pair `name#lo`, `name#hi` becomes one
/// range row again, and the `\ the model maximises` comment restores the maximisation.
///
/// An empty constraint (`c: = 0`, as HiGHS writes them) is a row without terms; empty `semi`
/// and `sos` sections are skipped. Rejected with an error naming the line: semi-continuous
/// variables, SOS, indicator and lazy constraints, user cuts, quadratic constraints, an upper bound below the lower bound (e.g.
/// `x <= -1` with the default lower bound 0), an undeclared section and malformed terms.
pub fn read_lp(text: &str) -> Result<Model> {
    let (toks, comments) = tokenize(text)?;
    let last_line = text.lines().count().max(1);
    let mut p = Parser {
        toks,
        pos: 0,
        last_line,
    };
    let mut data = LpData::default();
    let mut seen_objective = false;
    let mut ended = false;
    while p.peek().is_some() {
        let line = p.line();
        if let Some(msg) = p.unsupported_section() {
            if skip_unsupported_header(&mut p) {
                continue;
            }
            return Err(lp_err(line, msg));
        }
        let Some((sec, len)) = p.section() else {
            let t = p.peek().map(|t| describe(&t.tok)).unwrap_or_default();
            return Err(lp_err(
                line,
                format!("expected a section (Minimize, Maximize, Subject To, Bounds, General, Binary, End), found {t}"),
            ));
        };
        for _ in 0..len {
            p.bump();
        }
        match sec {
            Section::Objective(sense) => {
                if seen_objective {
                    return Err(lp_err(line, "a second objective section"));
                }
                seen_objective = true;
                data.sense = sense;
                parse_objective(&mut p, &mut data)?;
            }
            Section::Constraints => parse_constraints(&mut p, &mut data)?,
            Section::Bounds => parse_bounds(&mut p, &mut data)?,
            Section::General => parse_names(&mut p, &mut data, VarKind::Integer)?,
            Section::Binary => parse_names(&mut p, &mut data, VarKind::Binary)?,
            Section::End => {
                ended = true;
                break;
            }
        }
    }
    if ended {
        if let Some(t) = p.peek() {
            return Err(lp_err(
                t.line,
                format!("text after End: {}", describe(&t.tok)),
            ));
        }
    }
    build_lp_model(data, &comments)
}

/// What strider's own comments say: original names by LP name, the model's name, and whether
/// the model maximises.
struct WriterNotes {
    rename: IndexMap<String, String>,
    model_name: String,
    negated: bool,
}

impl WriterNotes {
    fn read(comments: &[String]) -> Self {
        let mut notes = WriterNotes {
            rename: IndexMap::new(),
            model_name: String::from("lp"),
            negated: false,
        };
        for c in comments {
            let c = c.trim();
            if let Some(rest) = c.strip_prefix("name ") {
                if let Some((safe, orig)) = rest.split_once(" = ") {
                    let orig = orig.trim();
                    if !orig.is_empty() && !orig.contains(char::is_whitespace) {
                        notes
                            .rename
                            .insert(safe.trim().to_string(), orig.to_string());
                    }
                }
            } else if let Some(rest) = c.strip_prefix("strider model ") {
                if !rest.trim().is_empty() && !rest.contains(char::is_whitespace) {
                    notes.model_name = rest.trim().to_string();
                }
            } else if c
                .starts_with("the model maximises; this file minimises the negated objective")
            {
                notes.negated = true;
            }
        }
        notes
    }
    /// The original name of LP name `name`.
    fn original(&self, name: &str) -> String {
        self.rename
            .get(name)
            .cloned()
            .unwrap_or_else(|| name.to_string())
    }
}

/// The variables, with the binaries' bounds and checked intervals, under their original names
/// (the LP name when the original clashes).
fn lp_variables(data: &mut LpData, notes: &WriterNotes, model: &mut Model) -> Result<Vec<Var>> {
    let mut vars = Vec::with_capacity(data.vars.len());
    for (name, v) in &mut data.vars {
        let line = v.line;
        if v.kind == VarKind::Binary {
            if !v.lo_set {
                v.lo = 0.0;
            }
            if !v.hi_set {
                v.hi = 1.0;
            }
            v.lo = v.lo.max(0.0);
            v.hi = v.hi.min(1.0);
        }
        if v.lo > v.hi || v.lo == f64::INFINITY || v.hi == f64::NEG_INFINITY {
            let default = if v.lo_set {
                ""
            } else {
                " (the default lower bound)"
            };
            return Err(lp_err(
                line,
                format!(
                    "variable `{name}`: empty bounds [{}, {}]{default}",
                    v.lo, v.hi
                ),
            ));
        }
        let var = match model.add_var(notes.original(name), v.kind, v.lo, v.hi) {
            Ok(x) => x,
            Err(ModelError::DuplicateName { .. }) => {
                model.add_var(name.clone(), v.kind, v.lo, v.hi)?
            }
            Err(e) => return Err(e),
        };
        vars.push(var);
    }
    Ok(vars)
}

/// The rows as constraints under their original names; the writer's `name#lo` (>=),
/// `name#hi` (<=) pair becomes one range row again.
fn lp_constraints(
    data: &LpData,
    notes: &WriterNotes,
    vars: &[Var],
    model: &mut Model,
) -> Result<()> {
    let expr =
        |terms: &[(usize, f64)]| LinExpr::from_terms(terms.iter().map(|&(j, a)| (vars[j], a)));
    let mut k = 0;
    while k < data.rows.len() {
        let r = &data.rows[k];
        let (lo, mut hi, mut name) = (r.lo, r.hi, notes.original(&r.name));
        if let (Some(base), Some(next)) = (name.strip_suffix("#lo"), data.rows.get(k + 1)) {
            if notes.original(&next.name) == format!("{base}#hi")
                && canonical_terms(&next.terms) == canonical_terms(&r.terms)
                && hi == f64::INFINITY
                && next.lo == f64::NEG_INFINITY
            {
                hi = next.hi;
                name = base.to_string();
                k += 1;
            }
        }
        let c = LinearConstraint::range(expr(&r.terms), lo, hi);
        match model.add_constraint(name.clone(), c.clone()) {
            Ok(_) => {}
            Err(ModelError::DuplicateName { .. }) if name != r.name => {
                model.add_constraint(r.name.clone(), c)?;
            }
            Err(e) => return Err(e),
        }
        k += 1;
    }
    Ok(())
}

fn build_lp_model(mut data: LpData, comments: &[String]) -> Result<Model> {
    let notes = WriterNotes::read(comments);
    let mut model = Model::new(notes.model_name.clone());
    let vars = lp_variables(&mut data, &notes, &mut model)?;
    lp_constraints(&data, &notes, &vars, &mut model)?;
    let sign = if notes.negated { -1.0 } else { 1.0 };
    let mut obj = QuadExpr::from(LinExpr::constant(sign * data.obj_const));
    let mut lin = LinExpr::new();
    for &(j, a) in &data.obj_lin {
        lin.add_term(vars[j], sign * a);
    }
    obj += QuadExpr::from(lin);
    for &(i, j, a) in &data.obj_quad {
        obj.add_quad_term(vars[i], vars[j], sign * a);
    }
    let sense = match (data.sense, notes.negated) {
        (ObjectiveSense::Minimize, true) => ObjectiveSense::Maximize,
        (s, _) => s,
    };
    model.set_objective(sense, obj)?;
    Ok(model)
}

fn canonical_terms(t: &[(usize, f64)]) -> Vec<(usize, f64)> {
    canonical(t.to_vec())
}

//! File formats for handing a model to any external solver, and for reading one back.
//!
//! | format | write | read | holds |
//! |---|---|---|---|
//! | CPLEX LP ([`lp`]) | [`Model::to_lp`] | [`lp::read_lp`] | LP, MILP, (MI)QP |
//! | free MPS ([`mps`]) | [`Model::to_mps`] | [`mps::read_mps`] (a [`MilpForm`]), [`mps::read_mps_model`] | LP, MILP, (MI)QP (`QUADOBJ`/`QMATRIX`) |
//! | CBF, the Conic Benchmark Format of CBLIB ([`cbf`]) | [`Model::to_cbf`] | [`cbf::read_cbf`] | LP, MILP, (MI)SOCP; a quadratic objective is written through an epigraph cone |
//!
//! The LP and MPS writers work from a [`MilpForm`] (so models with cones are refused by the
//! lowering with a clear error) and write the minimisation form: a maximised model is written
//! negated, with a comment saying so. The CBF writer keeps the sense (`OBJSENSE MAX`).
//!
//! Every reader is a plain function `&str -> Result<_, ModelError>`; a malformed file is a
//! [`ModelError::Parse`] naming the format, the 1-based line and what is wrong — never a panic.
//! [`read_model`] picks the reader by [`FileFormat`] (from a file's extension with
//! [`FileFormat::from_path`]).
//!
//! All readers and writers are written by hand: the formats are small, the readers must return
//! this crate's [`Model`] with its error type, and no maintained Rust crate reads CBF or
//! CPLEX LP into a model with cones and integers.

pub mod cbf;
pub mod lp;
pub mod mps;

use crate::constraint::LinearConstraint;
use crate::error::{ModelError, Result};
use crate::expr::{LinExpr, QuadExpr};
use crate::lower::MilpForm;
use crate::model::{Model, ObjectiveSense};
use crate::variable::VarKind;
use std::path::Path;

/// A model file format that can be read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FileFormat {
    /// CPLEX LP (`.lp`).
    Lp,
    /// Free (or whitespace-separated fixed) MPS (`.mps`).
    Mps,
    /// Conic Benchmark Format (`.cbf`).
    Cbf,
}

impl FileFormat {
    /// The format of a file by its extension (`.lp`, `.mps`, `.cbf`, case-insensitive); `None`
    /// for anything else.
    pub fn from_path(path: &Path) -> Option<FileFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "lp" => Some(FileFormat::Lp),
            "mps" => Some(FileFormat::Mps),
            "cbf" => Some(FileFormat::Cbf),
            _ => None,
        }
    }
    /// Display name (`LP`, `MPS`, `CBF`).
    pub fn name(self) -> &'static str {
        match self {
            FileFormat::Lp => "LP",
            FileFormat::Mps => "MPS",
            FileFormat::Cbf => "CBF",
        }
    }
}

/// Reads `text` in `format` into a [`Model`].
pub fn read_model(text: &str, format: FileFormat) -> Result<Model> {
    match format {
        FileFormat::Lp => lp::read_lp(text),
        FileFormat::Mps => mps::read_mps_model(text),
        FileFormat::Cbf => cbf::read_cbf(text),
    }
}

/// Rebuilds a [`Model`] from a [`MilpForm`]: one variable per column (integer columns with
/// bounds `[0, 1]` become binaries), one linear constraint per row (named by the row), and the
/// objective `cᵀx + ½xᵀQx + offset` — maximised with the signs restored when `form.negated`.
/// Fails with the model's own errors (invalid bounds or ranges, a non-convex objective, …).
pub fn milp_to_model(form: &MilpForm) -> Result<Model> {
    let mut m = Model::new(form.name.clone());
    let mut vars = Vec::with_capacity(form.num_cols());
    for j in 0..form.num_cols() {
        let (lo, hi) = (form.col_lo[j], form.col_hi[j]);
        let kind = if !form.integrality[j] {
            VarKind::Continuous
        } else if lo == 0.0 && hi == 1.0 {
            VarKind::Binary
        } else {
            VarKind::Integer
        };
        vars.push(m.add_var(form.col_names[j].clone(), kind, lo, hi)?);
    }
    let rows = crate::dump::row_coeffs(&form.a);
    for (i, coeffs) in rows.iter().enumerate() {
        let e = LinExpr::from_terms(coeffs.iter().map(|&(j, a)| (vars[j], a)));
        m.add_constraint(
            form.row_names[i].clone(),
            LinearConstraint::range(e, form.row_lo[i], form.row_hi[i]),
        )?;
    }
    let sign = if form.negated { -1.0 } else { 1.0 };
    let mut obj = QuadExpr::from(LinExpr::constant(sign * form.offset));
    let mut lin = LinExpr::new();
    for (j, &c) in form.c.iter().enumerate() {
        if c != 0.0 {
            lin.add_term(vars[j], sign * c);
        }
    }
    obj += QuadExpr::from(lin);
    for &(i, j, v) in &form.q {
        let coef = if i == j { 0.5 * v } else { v };
        obj.add_quad_term(vars[i], vars[j], sign * coef);
    }
    let sense = if form.negated {
        ObjectiveSense::Maximize
    } else {
        ObjectiveSense::Minimize
    };
    m.set_objective(sense, obj)?;
    Ok(m)
}

/// A parse error of `format` at 1-based `line`.
pub(crate) fn parse_error(
    format: &'static str,
    line: usize,
    message: impl Into<String>,
) -> ModelError {
    ModelError::Parse {
        format,
        line,
        message: message.into(),
    }
}

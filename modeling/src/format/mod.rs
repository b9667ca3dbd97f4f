//! File formats for handing a model to any external solver, and for reading one back.
//!
//! | format | write | read | holds |
//! |---|---|---|---|
//! | CPLEX LP ([`lp`]) | [`Model::to_lp`] | [`lp::read_lp`] | LP, MILP, (MI)QP |
//! | free MPS ([`mps`]) | [`Model::to_mps`] | [`mps::read_mps`] (a [`MilpForm`](crate::MilpForm)), [`mps::read_mps_model`] | LP, MILP, (MI)QP (`QUADOBJ`/`QMATRIX`) |
//! | CBF, the Conic Benchmark Format of CBLIB ([`cbf`]) | [`Model::to_cbf`] | [`cbf::read_cbf`] | LP, MILP, (MI)SOCP; a quadratic objective is written through an epigraph cone |
//!
//! The LP and MPS writers work from a [`MilpForm`](crate::MilpForm) (so models with cones are refused by the
//! lowering with a clear error) and write the minimisation form: a maximised model is written
//! negated, with a comment saying so. The CBF writer keeps the sense (`OBJSENSE MAX`).
//!
//! Every reader is a plain function `&str -> Result<_, ModelError>`; a malformed file is a
//! [`ModelError::Parse`](crate::ModelError::Parse) naming the format, the 1-based line and what is wrong — never a panic.
//! [`read_model`] picks the reader by [`FileFormat`] (from a file's extension with
//! [`FileFormat::from_path`]).
//!
//! All readers and writers are written by hand: the formats are small, the readers must return
//! this crate's [`Model`] with its error type, and no maintained Rust crate reads CBF or
//! CPLEX LP into a model with cones and integers.

pub mod cbf;
pub mod lp;
mod milp_model;
pub mod mps;
mod parse_error;

pub use milp_model::milp_to_model;

use crate::error::Result;
use crate::model::Model;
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

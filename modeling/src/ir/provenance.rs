//! Where a lowered row, cone or column came from: the source constraint (or variable) name, the
//! [`Pass`] that produced it and its role in that pass, plus the big-M for big-M rows. Shown in
//! the dumps as `source <pass:role> M=…`.

use crate::text::number::num;
use std::fmt;

/// Which pass produced a row or column.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Pass {
    /// A user's variable or linear constraint, unchanged.
    Direct,
    /// Implication → big-M.
    Implication,
    /// Segment selection.
    Segment,
    /// Exact product.
    Product,
    /// Exact square of an integer-valued expression.
    IntegerSquare,
    /// A variable bound turned into a row (conic form only).
    Bound,
    /// A cone constraint.
    Cone,
    /// A reformulation declared outside this crate ([`Model::add_reformulation`]), by its name.
    ///
    /// [`Model::add_reformulation`]: crate::Model::add_reformulation
    Other(&'static str),
}

impl Pass {
    /// Name shown in dumps.
    pub fn name(self) -> &'static str {
        match self {
            Pass::Direct => "direct",
            Pass::Implication => "implication",
            Pass::Segment => "segment",
            Pass::Product => "product",
            Pass::IntegerSquare => "integer-square",
            Pass::Bound => "bound",
            Pass::Cone => "cone",
            Pass::Other(name) => name,
        }
    }
}

/// Where a lowered row, cone or column came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Provenance {
    /// Source constraint (or variable) name.
    pub source: String,
    /// The pass.
    pub pass: Pass,
    /// Its role in that pass (`linear`, `bigM-upper`, `select-one`, `and-ab`, …).
    pub role: String,
    /// The big-M used, for big-M rows.
    pub big_m: Option<f64>,
}

impl Provenance {
    /// A provenance record.
    pub fn new(source: &str, pass: Pass, role: &str) -> Self {
        Provenance {
            source: source.to_string(),
            pass,
            role: role.to_string(),
            big_m: None,
        }
    }
    /// Records the M used.
    pub fn with_m(mut self, m: f64) -> Self {
        self.big_m = Some(m);
        self
    }
}

impl fmt::Display for Provenance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} <{}:{}>", self.source, self.pass.name(), self.role)?;
        if let Some(m) = self.big_m {
            write!(f, " M={}", num(m))?;
        }
        Ok(())
    }
}

//! Variables: cheap `Copy` handles into the [`Model`](crate::Model) that owns their metadata
//! (good_lp's shape). A handle remembers which model made it, so a variable of another model is
//! rejected instead of silently aliasing.

use std::fmt;

/// A decision variable: a `Copy` handle (model id, index) into its model's flat store.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Var {
    pub(crate) model: u32,
    pub(crate) index: u32,
}

impl Var {
    /// Position of this variable in its model (and column in every lowered form).
    pub fn index(self) -> usize {
        self.index as usize
    }
}

impl fmt::Debug for Var {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "x{}", self.index)
    }
}

/// What values a variable may take.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarKind {
    /// Any real in its bounds.
    Continuous,
    /// Any integer in its bounds.
    Integer,
    /// 0 or 1 (bounds are clipped to [0, 1]).
    Binary,
}

impl VarKind {
    /// True for integer and binary variables.
    pub fn is_integral(self) -> bool {
        !matches!(self, VarKind::Continuous)
    }
    /// Short tag used in dumps: `C`, `I`, `B`.
    pub fn tag(self) -> &'static str {
        match self {
            VarKind::Continuous => "C",
            VarKind::Integer => "I",
            VarKind::Binary => "B",
        }
    }
}

/// Everything the model knows about one variable.
#[derive(Clone, Debug, PartialEq)]
pub struct VarData {
    /// Unique structured name, e.g. `T[3,2]` or `f[7].x`.
    pub name: String,
    /// Kind.
    pub kind: VarKind,
    /// Lower bound (may be −∞).
    pub lo: f64,
    /// Upper bound (may be +∞).
    pub hi: f64,
    /// Which construct created the variable, if not the user (e.g. `product`, `segment`).
    pub origin: Option<String>,
}

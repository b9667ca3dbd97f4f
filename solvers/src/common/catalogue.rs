//! The backends of the crate as data: the type name a user writes, the name a backend reports
//! ([`Solver::name`](modeling::Solver::name)) and the problem classes it solves.
//!
//! Each backend's [`Solver::capabilities`](modeling::Solver::capabilities) is its row here, and
//! [`support`](super::support) reads the whole table to name the alternatives when a backend
//! refuses a class, so neither has to import every backend. A new backend adds one row.

use modeling::{Capabilities, ProblemClass, ProblemClass::*};

/// One backend of the crate.
pub(crate) struct Backend {
    /// The type a user writes (`Highs`, `BranchAndBound`, …).
    pub type_name: &'static str,
    /// What [`Solver::name`](modeling::Solver::name) returns.
    pub name: &'static str,
    /// The classes it solves.
    pub classes: &'static [ProblemClass],
}

impl Backend {
    /// The classes as [`Capabilities`].
    pub fn capabilities(&self) -> Capabilities {
        Capabilities {
            classes: self.classes.to_vec(),
        }
    }
}

/// HiGHS: LP, MILP, convex QP (it refuses MIQP).
pub(crate) const HIGHS: Backend = Backend {
    type_name: "Highs",
    name: "highs",
    classes: &[Lp, Milp, Qp],
};
/// Clarabel: LP, QP, SOCP.
pub(crate) const CLARABEL: Backend = Backend {
    type_name: "Clarabel",
    name: "clarabel",
    classes: &[Lp, Qp, Socp],
};
/// The branch-and-bound engine: every class.
pub(crate) const BRANCH_AND_BOUND: Backend = Backend {
    type_name: "BranchAndBound",
    name: "branch-and-bound",
    classes: &[Lp, Milp, Qp, Miqp, Socp, Misocp],
};
/// The outer-approximation engine: every class.
pub(crate) const OUTER_APPROXIMATION: Backend = Backend {
    type_name: "OuterApproximation",
    name: "outer-approximation",
    classes: &[Lp, Milp, Qp, Miqp, Socp, Misocp],
};
/// good_lp with microlp: LP, MILP.
pub(crate) const GOOD_LP: Backend = Backend {
    type_name: "GoodLp",
    name: "good_lp",
    classes: &[Lp, Milp],
};

/// Every backend, in the order a refusal names them.
pub(crate) const ALL: [&Backend; 5] = [
    &HIGHS,
    &CLARABEL,
    &BRANCH_AND_BOUND,
    &OUTER_APPROXIMATION,
    &GOOD_LP,
];

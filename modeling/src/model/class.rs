//! The problem class of a model — LP, MILP, QP, MIQP, SOCP, MISOCP — by three questions:
//! integer variables? cones? a quadratic objective? (A cone makes it an SOCP whatever the
//! objective.) Backends answer their capabilities per class.

/// The problem class a model falls in, by its variables, cones and objective.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ProblemClass {
    /// Linear program.
    Lp,
    /// Mixed-integer linear program.
    Milp,
    /// Convex quadratic objective, linear constraints.
    Qp,
    /// Mixed-integer QP.
    Miqp,
    /// Second-order cone program (objective may be quadratic).
    Socp,
    /// Mixed-integer SOCP.
    Misocp,
}

impl ProblemClass {
    /// The class of a model with (or without) integers, cones and a quadratic objective.
    pub fn of(integral: bool, cones: bool, quadratic: bool) -> Self {
        match (integral, cones, quadratic) {
            (false, false, false) => ProblemClass::Lp,
            (true, false, false) => ProblemClass::Milp,
            (false, false, true) => ProblemClass::Qp,
            (true, false, true) => ProblemClass::Miqp,
            (false, true, _) => ProblemClass::Socp,
            (true, true, _) => ProblemClass::Misocp,
        }
    }
    /// True for the classes with integer variables.
    pub fn is_mixed_integer(self) -> bool {
        matches!(
            self,
            ProblemClass::Milp | ProblemClass::Miqp | ProblemClass::Misocp
        )
    }
    /// Display name (`LP`, `MIQP`, …).
    pub fn name(self) -> &'static str {
        match self {
            ProblemClass::Lp => "LP",
            ProblemClass::Milp => "MILP",
            ProblemClass::Qp => "QP",
            ProblemClass::Miqp => "MIQP",
            ProblemClass::Socp => "SOCP",
            ProblemClass::Misocp => "MISOCP",
        }
    }
}

impl std::fmt::Display for ProblemClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

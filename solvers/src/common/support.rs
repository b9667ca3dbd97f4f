//! `Unsupported` derived from [`Capabilities`]: a backend refuses a class exactly when its
//! [`Solver::capabilities`] does not claim it (or, with [`Options::relax_integrality`], does not
//! claim its continuous relaxation), and the hint names the backends of this crate that do.
//!
//! [`Options::relax_integrality`]: modeling::Options::relax_integrality

use super::catalogue;
use modeling::{Capabilities, ProblemClass, SolveError, Solver};

/// The continuous relaxation of `class` (integrality dropped).
pub(crate) fn continuous(class: ProblemClass) -> ProblemClass {
    match class {
        ProblemClass::Lp | ProblemClass::Milp => ProblemClass::Lp,
        ProblemClass::Qp | ProblemClass::Miqp => ProblemClass::Qp,
        ProblemClass::Socp | ProblemClass::Misocp => ProblemClass::Socp,
    }
}

/// `"A"`, `"A or B"`, `"A, B or C"` (with `conj` = "or").
fn list(names: &[&str], conj: &str) -> String {
    match names {
        [] => String::new(),
        [one] => (*one).to_string(),
        [init @ .., last] => format!("{} {conj} {last}", init.join(", ")),
    }
}

/// `Ok` when `backend` (named `name`, with capabilities `caps`) solves a model of `class`
/// under `relax_integrality`; else [`SolveError::Unsupported`] with the model's class and a hint
/// derived from the capabilities: what the backend solves, the other backends that solve the
/// class, and (for a mixed-integer class whose relaxation it solves) `Options::relax_integrality`.
pub(crate) fn check(
    name: &str,
    caps: &Capabilities,
    class: ProblemClass,
    relax_integrality: bool,
) -> Result<(), SolveError> {
    let needed = if relax_integrality {
        continuous(class)
    } else {
        class
    };
    if caps.supports(needed) {
        return Ok(());
    }
    let own: Vec<&str> = caps.classes.iter().map(|c| c.name()).collect();
    let others: Vec<&str> = catalogue::ALL
        .iter()
        .filter(|b| b.name != name && b.classes.contains(&needed))
        .map(|b| b.type_name)
        .collect();
    let mut hint = format!(": {name} solves {}", list(&own, "and"));
    if !others.is_empty() {
        hint.push_str(&format!("; use {}", list(&others, "or")));
    }
    let relaxed = continuous(class);
    if class.is_mixed_integer() && !relax_integrality && caps.supports(relaxed) {
        hint.push_str(&format!(
            " (or Options::relax_integrality for the {} relaxation)",
            relaxed.name()
        ));
    }
    Err(SolveError::Unsupported {
        backend: name.to_string(),
        class,
        hint,
    })
}

/// [`check`] for a [`Solver`] and its own [`Solver::capabilities`].
pub(crate) fn unsupported(
    solver: &dyn Solver,
    class: ProblemClass,
    relax_integrality: bool,
) -> Result<(), SolveError> {
    check(
        solver.name(),
        &solver.capabilities(),
        class,
        relax_integrality,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bnb::BranchAndBound;
    use crate::clarabel_backend::Clarabel;
    use crate::good_lp_backend::GoodLp;
    use crate::highs::Highs;
    use crate::oa::OuterApproximation;

    /// Every backend of the crate, with the type name a user writes.
    fn catalogue() -> Vec<(&'static str, Box<dyn Solver>)> {
        vec![
            ("Highs", Box::new(Highs)),
            ("Clarabel", Box::new(Clarabel::new())),
            ("BranchAndBound", Box::new(BranchAndBound::new())),
            ("OuterApproximation", Box::new(OuterApproximation::new())),
            ("GoodLp", Box::new(GoodLp)),
        ]
    }

    #[test]
    fn the_table_is_the_backends() {
        let table = catalogue::ALL;
        let real = catalogue();
        assert_eq!(table.len(), real.len());
        for (row, (type_name, solver)) in table.iter().zip(&real) {
            assert_eq!(row.type_name, *type_name);
            assert_eq!(row.name, solver.name());
            assert_eq!(row.capabilities(), solver.capabilities());
        }
    }

    #[test]
    fn refusals_follow_the_capabilities_and_name_the_alternatives() {
        let e = unsupported(&Highs, ProblemClass::Miqp, false).unwrap_err();
        assert_eq!(
            e.to_string(),
            "highs cannot solve MIQP problems: highs solves LP, MILP and QP; use BranchAndBound \
             or OuterApproximation (or Options::relax_integrality for the QP relaxation)"
        );
        assert!(unsupported(&Highs, ProblemClass::Miqp, true).is_ok());
        let e = unsupported(&GoodLp, ProblemClass::Socp, false).unwrap_err();
        assert!(e
            .to_string()
            .contains("use Clarabel, BranchAndBound or OuterApproximation"));
        for (_, s) in catalogue() {
            let caps = s.capabilities();
            for class in [ProblemClass::Lp, ProblemClass::Misocp] {
                let ok = check("x", &caps, class, false).is_ok();
                assert_eq!(ok, caps.supports(class));
            }
        }
    }
}

//! Backends by name and solve options from keyword arguments.

use modeling::{Options, Solver};
use pyo3::exceptions::PyValueError;
use pyo3::PyResult;
use std::time::Duration;

/// The backend names `solve(backend=...)` and `plan(backend=...)` accept.
pub(crate) const NAMES: [&str; 8] = [
    "auto",
    "highs",
    "clarabel",
    "branch-and-bound",
    "outer-approximation",
    "lp-branch-and-bound",
    "portfolio",
    "good-lp",
];

/// A backend by name; the error lists the names.
pub(crate) fn make(name: &str) -> Result<Box<dyn Solver>, String> {
    Ok(match name {
        // Stage 1's default: LP/NLP branch-and-bound, outer approximation on many-region models.
        "auto" => Box::new(planner::contact::EngineByRegions::new(
            Box::new(solvers::BranchAndBound::lp_nlp()),
            Box::new(solvers::OuterApproximation::new()),
        )),
        "highs" => Box::new(solvers::Highs::new()),
        "clarabel" => Box::new(solvers::Clarabel::new()),
        "branch-and-bound" => Box::new(solvers::BranchAndBound::new()),
        "outer-approximation" => Box::new(solvers::OuterApproximation::new()),
        "lp-branch-and-bound" => Box::new(solvers::BranchAndBound::lp_nlp()),
        "portfolio" => Box::new(solvers::Portfolio::mixed_integer()),
        "good-lp" => Box::new(solvers::GoodLp::new()),
        other => {
            return Err(format!(
                "backend: unknown backend {other:?}; expected one of {}",
                NAMES.join(", ")
            ))
        }
    })
}

/// Checks a backend name up front (before the GIL is released).
pub(crate) fn check_name(name: &str) -> PyResult<()> {
    if NAMES.contains(&name) {
        Ok(())
    } else {
        Err(PyValueError::new_err(format!(
            "backend: unknown backend {name:?}; expected one of {}",
            NAMES.join(", ")
        )))
    }
}

/// Solve options; `time_limit` in seconds must be finite and positive.
pub(crate) fn options(
    time_limit: Option<f64>,
    rel_gap: Option<f64>,
    threads: usize,
    verbose: bool,
) -> PyResult<Options> {
    let mut o = Options::default();
    if let Some(t) = time_limit {
        if !(t.is_finite() && t > 0.0) {
            return Err(PyValueError::new_err(format!(
                "time_limit: {t} is not a positive finite number of seconds"
            )));
        }
        o.time_limit = Some(Duration::from_secs_f64(t));
    }
    if let Some(g) = rel_gap {
        if !(g.is_finite() && g >= 0.0) {
            return Err(PyValueError::new_err(format!(
                "rel_gap: {g} is not a non-negative finite number"
            )));
        }
        o.rel_gap = g;
    }
    if threads == 0 {
        return Err(PyValueError::new_err("threads: must be at least 1"));
    }
    o.threads = threads;
    o.verbose = verbose;
    Ok(o)
}

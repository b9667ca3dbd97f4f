//! `strider._strider`: the Rust extension module behind the Python package `strider`.
//!
//! Bindings only (pyo3 + rust-numpy, hand-written because they are the thin glue between the
//! crates' APIs and Python): the planner (`Scenario`, `plan`, `Plan`, `check`, `export`) in
//! [`planner_api`] and the modeling DSL (`Model`, `Var`, `Expr`, `Constraint`, `Solution`) in
//! [`dsl`]. Every solve runs with the GIL released (`Python::allow_threads`), so other Python
//! threads keep running. Errors of the crates become Python exceptions with the crates' messages:
//! `ModelError` (modeling), `SolveError` (a backend), `PlannerError` (scenario, plan, stages),
//! all subclasses of `StriderError`; wrong argument values raise `ValueError`.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

mod backend;
mod dsl;
mod planner_api;

create_exception!(
    _strider,
    StriderError,
    PyException,
    "Base class of strider's errors."
);
create_exception!(
    _strider,
    ModelError,
    StriderError,
    "A modeling error (bad model input)."
);
create_exception!(
    _strider,
    SolveError,
    StriderError,
    "A backend failed or refused the model."
);
create_exception!(
    _strider,
    PlannerError,
    StriderError,
    "A scenario, plan or planner stage error."
);

/// Converts a modeling error into `strider.ModelError`.
pub(crate) fn model_err(e: modeling::ModelError) -> PyErr {
    ModelError::new_err(e.to_string())
}

/// Converts a planner error into `strider.PlannerError`.
pub(crate) fn planner_err(e: planner::PlannerError) -> PyErr {
    PlannerError::new_err(e.to_string())
}

#[pymodule]
fn _strider(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("StriderError", py.get_type::<StriderError>())?;
    m.add("ModelError", py.get_type::<ModelError>())?;
    m.add("SolveError", py.get_type::<SolveError>())?;
    m.add("PlannerError", py.get_type::<PlannerError>())?;
    m.add("BACKENDS", backend::NAMES.to_vec())?;
    dsl::register(m)?;
    planner_api::register(m)?;
    Ok(())
}

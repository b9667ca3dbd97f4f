//! The Python exceptions of `strider` (`StriderError` and its subclasses `ModelError`,
//! `SolveError`, `PlannerError`) and the conversions from the crates' errors.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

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

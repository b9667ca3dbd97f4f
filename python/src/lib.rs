//! `strider._strider`: the Rust extension module behind the Python package `strider`.
//!
//! Bindings only (pyo3 + rust-numpy, hand-written because they are the thin glue between the
//! crates' APIs and Python): the planner (`Scenario`, `plan`, `Plan`, `check`, `export`) in
//! `planner_api.rs`, replanning (`Replanner`, `Replan`) in `replan_api.rs`, and the modeling DSL (`Model`, `Var`, `Expr`, `Constraint`, `Solution`) in
//! `dsl.rs`. Every solve runs with the GIL released (`Python::allow_threads`), so other Python
//! threads keep running. Errors of the crates become Python exceptions with the crates' messages:
//! `ModelError` (modeling), `SolveError` (a backend), `PlannerError` (scenario, plan, stages),
//! all subclasses of `StriderError`; wrong argument values raise `ValueError`.

use pyo3::prelude::*;

mod backend;
mod dsl;
mod errors;
mod planner_api;
mod replan_api;

use errors::{ModelError, PlannerError, SolveError, StriderError};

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
    replan_api::register(m)?;
    Ok(())
}

//! Replanning from Python: `Replanner` wraps `planner::contact::Replanner` (one receding plan
//! per call from the stance the caller measures; the model and the backend's session are kept
//! between calls with the same stance, see the planner's `contact::replan` docs).
//!
//! The Rust replanner borrows its backend, so the Python object owns the backend on the heap and
//! the replanner that borrows it, and drops them in that order (`Drop`). A call holds the GIL:
//! it takes about a millisecond on flat ground.

use crate::backend;
use crate::errors::{planner_err, PlannerError};
use crate::planner_api::{rows3, Scenario};
use modeling::Solver;
use numpy::PyArray2;
use planner::contact::ContactPlanner;
use planner::scenario::TrunkPose;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::mem::ManuallyDrop;

/// Replans one receding plan at a time from given stances (`planner::contact::Replanner`).
#[pyclass(module = "strider", unsendable)]
pub struct Replanner {
    /// Borrows `*solver`: dropped first (see `Drop`).
    inner: ManuallyDrop<planner::contact::Replanner<'static>>,
    /// The backend, owned here; freed after `inner` in `Drop`.
    solver: *mut dyn Solver,
    legs: Vec<String>,
}

impl Drop for Replanner {
    fn drop(&mut self) {
        // SAFETY: `inner` is the only borrower of `*solver` and is dropped before the box is
        // rebuilt and freed; `solver` came from `Box::into_raw` in `new` and is freed once.
        unsafe {
            ManuallyDrop::drop(&mut self.inner);
            drop(Box::from_raw(self.solver));
        }
    }
}

/// The answer of one `Replanner.replan` call.
#[pyclass(module = "strider", frozen, get_all)]
pub struct Replan {
    /// Foot positions `[x, y, z]`: the given stance (one row per leg), then the planned steps.
    positions: Py<PyArray2<f64>>,
    /// Leg name of each row of `positions`.
    legs: Vec<String>,
    /// Gait phase of each row (0 for the given stance).
    phases: Vec<usize>,
    /// Trunk yaw of each row's block.
    yaw: Vec<f64>,
    /// Stage-1 objective J₁.
    objective: f64,
    /// Solver status.
    status: String,
    /// Wall time of the call (s).
    seconds: f64,
    /// The backend's solve time (s).
    solve_seconds: f64,
    /// Whether the call kept the previous call's model (same stance: only the goal moved).
    kept_model: bool,
}

#[pymethods]
impl Replan {
    fn __repr__(&self) -> String {
        format!(
            "Replan({} rows, objective {:.4}, {}, {:.2} ms, kept_model={})",
            self.legs.len(),
            self.objective,
            self.status,
            1e3 * self.seconds,
            if self.kept_model { "True" } else { "False" }
        )
    }
}

#[pymethods]
impl Replanner {
    /// A replanner on `scenario`'s terrain, robot and settings, `steps` movable steps per call
    /// (default: the scenario's `horizon.steps`). `backend` is a mixed-integer backend name;
    /// `branch-and-bound` here skips the statistics-only root relaxation before presolve
    /// (`root_bound_before_presolve(false)`). `warm_start` and `keep_model` as in Rust.
    #[new]
    #[pyo3(signature = (scenario, backend = "branch-and-bound", steps = None, time_limit = None,
        warm_start = true, keep_model = true))]
    fn new(
        scenario: &Scenario,
        backend: &str,
        steps: Option<usize>,
        time_limit: Option<f64>,
        warm_start: bool,
        keep_model: bool,
    ) -> PyResult<Replanner> {
        backend::check_name(backend)?;
        let options = backend::options(time_limit, None, 1, false)?;
        let solver: Box<dyn Solver> = match backend {
            "branch-and-bound" => Box::new(solvers::BranchAndBound::new().with_settings(
                solvers::bnb::BnbSettings::default().root_bound_before_presolve(false),
            )),
            other => backend::make(other).map_err(PyValueError::new_err)?,
        };
        let mut s = scenario.s.clone();
        if let Some(n) = steps {
            let plans = s.horizon().plans;
            s.set_horizon(planner::scenario::Horizon { steps: n, plans })
                .map_err(planner_err)?;
        }
        let legs = s.robot().legs.iter().map(|l| l.name.clone()).collect();
        let solver = Box::into_raw(solver);
        // SAFETY: `solver` stays allocated until `Drop`, which drops the replanner first.
        let borrowed: &'static dyn Solver = unsafe { &*solver };
        let made = ContactPlanner::new(borrowed)
            .with_options(options)
            .replanner(&s);
        let inner = match made {
            Ok(r) => r.with_warm_start(warm_start).with_kept_model(keep_model),
            Err(e) => {
                // SAFETY: nothing borrows `solver` any more.
                unsafe { drop(Box::from_raw(solver)) };
                return Err(planner_err(e));
            }
        };
        Ok(Replanner {
            inner: ManuallyDrop::new(inner),
            solver,
            legs,
        })
    }

    /// Plans from `stance` (one `[x, y, z]` per leg, in the robot's leg order, each on a region)
    /// with trunk yaw `yaw` towards `goal` = `(x, y, yaw)` of the trunk. Bad stances and goals
    /// raise `PlannerError` naming the field (`start.feet.FL[0]`, `goal.position[1]`, ...).
    #[pyo3(signature = (stance, goal, yaw = 0.0))]
    fn replan(
        &mut self,
        py: Python<'_>,
        stance: Vec<Vec<f64>>,
        goal: (f64, f64, f64),
        yaw: f64,
    ) -> PyResult<Replan> {
        let mut feet = Vec::with_capacity(stance.len());
        for (l, p) in stance.iter().enumerate() {
            let [x, y, z] = p.as_slice() else {
                return Err(PyValueError::new_err(format!(
                    "stance[{l}]: {} coordinates; expected [x, y, z]",
                    p.len()
                )));
            };
            feet.push([*x, *y, *z]);
        }
        let goal = TrunkPose {
            position: [goal.0, goal.1],
            yaw: goal.2,
        };
        let r = self
            .inner
            .replan(&feet, yaw, goal)
            .map_err(|e| PlannerError::new_err(e.to_string()))?;
        let fs = &r.plan.footsteps;
        let rows: Vec<[f64; 3]> = fs.iter().map(|f| f.position).collect();
        let solve = r.plan.solves.first();
        Ok(Replan {
            positions: rows3(py, rows)?,
            legs: fs.iter().map(|f| f.leg.clone()).collect(),
            phases: fs.iter().map(|f| f.phase).collect(),
            yaw: fs.iter().map(|f| f.yaw).collect(),
            objective: solve.map_or(f64::NAN, |s| s.objective),
            status: solve.map_or_else(String::new, |s| s.status.clone()),
            seconds: r.seconds,
            solve_seconds: r.solve_seconds,
            kept_model: r.kept_model,
        })
    }

    /// Number of successful replans so far.
    #[getter]
    fn replans(&self) -> usize {
        self.inner.replans()
    }
    /// How many of them kept the previous model.
    #[getter]
    fn kept_model_replans(&self) -> usize {
        self.inner.kept_model_replans()
    }
    /// The robot's leg names (the order of `stance`).
    #[getter]
    fn legs(&self) -> Vec<String> {
        self.legs.clone()
    }
    fn __repr__(&self) -> String {
        format!(
            "Replanner({:?}, {} replans, {} with the kept model)",
            self.inner.scenario().name(),
            self.inner.replans(),
            self.inner.kept_model_replans()
        )
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Replanner>()?;
    m.add_class::<Replan>()?;
    Ok(())
}

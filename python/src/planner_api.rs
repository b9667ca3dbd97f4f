//! The planner from Python: `Scenario`, `plan`, `Plan` (footsteps and motion as NumPy arrays),
//! `check`, `export`.
//!
//! `plan` runs `planner::Pipeline` (stage 1 on the chosen mixed-integer backend, stage 2 and
//! the ZMP baseline on Clarabel) with the GIL released. `export` declares the same models as
//! `strider export`: the contact model of receding plan `k` (`ContactPlanner::model_of_plan`,
//! solving plans `0..k` first) or the motion model of the full stage-1 plan.

use crate::backend;
use crate::errors::{model_err, planner_err, PlannerError};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use planner::contact::{ContactFormulation, ContactPlanner, GaitEncoding};
use planner::motion::MotionPlanner;
use planner::scenario::Horizon;
use planner::schedule::Schedule;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// A validated scenario (scenarios/README.md).
#[pyclass(module = "strider", frozen)]
#[derive(Clone)]
pub struct Scenario {
    pub(crate) s: planner::scenario::Scenario,
}

fn json_dumps(obj: &Bound<'_, PyAny>) -> PyResult<String> {
    obj.py()
        .import("json")?
        .call_method1("dumps", (obj,))?
        .extract()
}

fn json_loads<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

#[pymethods]
impl Scenario {
    /// Reads and validates a scenario file.
    #[staticmethod]
    fn from_file(path: std::path::PathBuf) -> PyResult<Scenario> {
        planner::scenario::Scenario::from_file(&path)
            .map(|s| Scenario { s })
            .map_err(planner_err)
    }
    /// Validates a scenario given as a dict (the JSON structure of a scenario file).
    #[staticmethod]
    fn from_dict(d: &Bound<'_, PyAny>) -> PyResult<Scenario> {
        let text = json_dumps(d)?;
        Self::from_json(&text)
    }
    /// Validates a scenario given as JSON text.
    #[staticmethod]
    fn from_json(text: &str) -> PyResult<Scenario> {
        planner::scenario::Scenario::from_json_str(text)
            .map(|s| Scenario { s })
            .map_err(planner_err)
    }
    /// The scenario as a dict (its JSON structure).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_loads(py, &self.s.to_json_value().to_string())
    }
    /// A copy with another horizon: `steps` movable steps per plan, `plans` receding plans.
    fn with_horizon(&self, steps: usize, plans: usize) -> PyResult<Scenario> {
        let mut s = self.s.clone();
        s.set_horizon(Horizon { steps, plans })
            .map_err(planner_err)?;
        Ok(Scenario { s })
    }
    /// Scenario name.
    #[getter]
    fn name(&self) -> &str {
        self.s.name()
    }
    /// Movable steps per plan `N_f`.
    #[getter]
    fn steps(&self) -> usize {
        self.s.horizon().steps
    }
    /// Receding plans.
    #[getter]
    fn plans(&self) -> usize {
        self.s.horizon().plans
    }
    /// Region names in order.
    #[getter]
    fn regions(&self) -> Vec<String> {
        self.s
            .regions()
            .iter()
            .map(|r| r.name().to_string())
            .collect()
    }
    /// Leg names in the robot's order.
    #[getter]
    fn legs(&self) -> Vec<String> {
        self.s.robot().legs.iter().map(|l| l.name.clone()).collect()
    }
    fn __repr__(&self) -> String {
        format!(
            "Scenario({:?}, {} regions, {} plans of {} steps)",
            self.s.name(),
            self.s.regions().len(),
            self.s.horizon().plans,
            self.s.horizon().steps
        )
    }
}

/// Footsteps as arrays (initial stance first): `positions` N×3, `yaw` N, `leg` N (leg index),
/// `region` N (region index), `phase` N, `plan` N; `leg_names` and `region_names` name the indices.
#[pyclass(module = "strider", frozen, get_all)]
pub struct Footsteps {
    /// Foot positions `[x, y, z]`, N×3.
    positions: Py<PyArray2<f64>>,
    /// Trunk yaw of each step's block.
    yaw: Py<PyArray1<f64>>,
    /// Leg index (into `leg_names`).
    leg: Py<PyArray1<i64>>,
    /// Region index (into `region_names`).
    region: Py<PyArray1<i64>>,
    /// Global gait phase (0 for the initial stance).
    phase: Py<PyArray1<i64>>,
    /// Receding plan that produced each step.
    plan: Py<PyArray1<i64>>,
    /// Leg names.
    leg_names: Vec<String>,
    /// Region names.
    region_names: Vec<String>,
}

#[pymethods]
impl Footsteps {
    fn __len__(&self, py: Python<'_>) -> usize {
        self.yaw.bind(py).len().unwrap_or(0)
    }
}

/// A planned motion as arrays over its samples.
#[pyclass(module = "strider", frozen, get_all)]
pub struct Motion {
    /// Sample times (s).
    t: Py<PyArray1<f64>>,
    /// CoM positions, N×3.
    com: Py<PyArray2<f64>>,
    /// CoM velocities, N×3.
    com_velocity: Py<PyArray2<f64>>,
    /// CoM accelerations, N×3.
    com_acceleration: Py<PyArray2<f64>>,
    /// Angular momentum about the world origin `k_O`, N×3.
    angular_momentum: Py<PyArray2<f64>>,
    /// Centroidal angular momentum `k_G`, N×3.
    centroidal_momentum: Py<PyArray2<f64>>,
    /// Signed CWC margin per sample.
    cwc_margin: Py<PyArray1<f64>>,
    /// Solver status.
    status: String,
    /// Objective value.
    objective: f64,
    /// Solve seconds.
    seconds: f64,
}

/// `rows` as an N×3 array.
pub(crate) fn rows3<'py>(py: Python<'py>, rows: Vec<[f64; 3]>) -> PyResult<Py<PyArray2<f64>>> {
    let n = rows.len();
    let flat: Vec<f64> = rows.into_iter().flatten().collect();
    Ok(PyArray1::from_vec(py, flat).reshape([n, 3])?.unbind())
}

fn motion_of(py: Python<'_>, m: &planner::motion::MotionPlan) -> PyResult<Motion> {
    let s = &m.samples;
    let col = |f: fn(&planner::motion::MotionSample) -> [f64; 3]| -> Vec<[f64; 3]> {
        s.iter().map(f).collect()
    };
    Ok(Motion {
        t: PyArray1::from_vec(py, s.iter().map(|x| x.t).collect()).unbind(),
        com: rows3(py, col(|x| x.com))?,
        com_velocity: rows3(py, col(|x| x.com_velocity))?,
        com_acceleration: rows3(py, col(|x| x.com_acceleration))?,
        angular_momentum: rows3(py, col(|x| x.angular_momentum))?,
        centroidal_momentum: rows3(py, col(|x| x.centroidal_momentum))?,
        cwc_margin: PyArray1::from_vec(py, s.iter().map(|x| x.cwc_margin).collect()).unbind(),
        status: m.status.clone(),
        objective: m.objective,
        seconds: m.seconds,
    })
}

/// The swing path of one planned footstep (PLAN_FORMAT.md `swing`): knot times `t` (K) and
/// foot positions `positions` (K×3) from lift-off to touchdown, linear in between.
#[pyclass(module = "strider", frozen, get_all)]
pub struct Swing {
    /// Index of the footstep the foot lands on.
    footstep: usize,
    /// Leg name.
    leg: String,
    /// Global gait phase of the swing.
    phase: usize,
    /// Knot times (s).
    t: Py<PyArray1<f64>>,
    /// Knot positions, K×3.
    positions: Py<PyArray2<f64>>,
}

#[pymethods]
impl Swing {
    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Swing(footstep={}, leg={:?}, phase={}, {} knots)",
            self.footstep,
            self.leg,
            self.phase,
            self.t.bind(py).len().unwrap_or(0)
        )
    }
}

/// A complete plan (docs/PLAN_FORMAT.md).
#[pyclass(module = "strider", frozen)]
pub struct Plan {
    pub(crate) p: planner::Plan,
}

#[pymethods]
impl Plan {
    /// Parses plan.json text (bounded by planner::limits).
    #[staticmethod]
    fn from_json(text: &str) -> PyResult<Plan> {
        planner::Plan::from_json_str(text)
            .map(|p| Plan { p })
            .map_err(planner_err)
    }
    /// Reads a plan.json file.
    #[staticmethod]
    fn from_file(path: std::path::PathBuf) -> PyResult<Plan> {
        planner::Plan::from_file(&path)
            .map(|p| Plan { p })
            .map_err(planner_err)
    }
    /// The plan as plan.json text.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string_pretty(&self.p).map_err(|e| PlannerError::new_err(e.to_string()))
    }
    /// The plan as a dict (plan.json's structure).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let text =
            serde_json::to_string(&self.p).map_err(|e| PlannerError::new_err(e.to_string()))?;
        json_loads(py, &text)
    }
    /// Footsteps as arrays.
    #[getter]
    fn footsteps(&self, py: Python<'_>) -> PyResult<Footsteps> {
        let f = &self.p.footsteps;
        let region_names: Vec<String> = self.p.regions.iter().map(|r| r.name.clone()).collect();
        let region = f
            .iter()
            .map(|s| {
                region_names
                    .iter()
                    .position(|n| *n == s.region)
                    .map(|i| i as i64)
                    .unwrap_or(-1)
            })
            .collect();
        Ok(Footsteps {
            positions: rows3(py, f.iter().map(|s| s.position).collect())?,
            yaw: PyArray1::from_vec(py, f.iter().map(|s| s.yaw).collect()).unbind(),
            leg: PyArray1::from_vec(py, f.iter().map(|s| s.leg_index as i64).collect()).unbind(),
            region: PyArray1::from_vec(py, region).unbind(),
            phase: PyArray1::from_vec(py, f.iter().map(|s| s.phase as i64).collect()).unbind(),
            plan: PyArray1::from_vec(py, f.iter().map(|s| s.plan as i64).collect()).unbind(),
            leg_names: self.p.robot.legs.clone(),
            region_names,
        })
    }
    /// The swing path of every planned footstep, in phase order.
    #[getter]
    fn swing(&self, py: Python<'_>) -> PyResult<Vec<Swing>> {
        self.p
            .swing
            .iter()
            .map(|sw| {
                Ok(Swing {
                    footstep: sw.footstep,
                    leg: sw.leg.clone(),
                    phase: sw.phase,
                    t: PyArray1::from_vec(py, sw.knots.iter().map(|q| q.t).collect()).unbind(),
                    positions: rows3(py, sw.knots.iter().map(|q| q.position).collect())?,
                })
            })
            .collect()
    }
    /// The robust motion (stage 2).
    #[getter]
    fn motion(&self, py: Python<'_>) -> PyResult<Motion> {
        motion_of(py, &self.p.motion)
    }
    /// The ZMP baseline (`zmp_kind` says which).
    #[getter]
    fn zmp_baseline(&self, py: Python<'_>) -> PyResult<Motion> {
        motion_of(py, &self.p.zmp_baseline)
    }
    /// Which baseline `zmp_baseline` is: `"tracking"` or `"support-polygon"`.
    #[getter]
    fn zmp_kind(&self) -> &'static str {
        match self.p.zmp_kind {
            planner::ZmpKind::Tracking => "tracking",
            planner::ZmpKind::SupportPolygon => "support-polygon",
        }
    }
    /// The support-polygon ZMP baseline beside the tracking one (`plan(..., zmp="both")`), or
    /// `None`.
    #[getter]
    fn zmp_support_polygon(&self, py: Python<'_>) -> PyResult<Option<Motion>> {
        self.p
            .zmp_support_polygon
            .as_ref()
            .map(|m| motion_of(py, m))
            .transpose()
    }
    /// Stage-1 solve seconds of each receding plan.
    #[getter]
    fn contact_seconds(&self) -> Vec<f64> {
        self.p.contact_solves.iter().map(|s| s.seconds).collect()
    }
    /// Stage-1 branch-and-bound nodes of each receding plan (outer approximation: the nodes of
    /// its HiGHS master MIPs, summed).
    #[getter]
    fn contact_nodes(&self) -> Vec<u64> {
        self.p.contact_solves.iter().map(|s| s.nodes).collect()
    }
    /// Why planning stopped short of the goal (`"stalled"` or `"horizon-ended"`), or `None`.
    #[getter]
    fn shortfall_reason(&self) -> Option<String> {
        self.p.shortfall.as_ref().map(|s| s.reason.to_string())
    }
    /// Stage-1 objective J₁ of each receding plan.
    #[getter]
    fn contact_objectives(&self) -> Vec<f64> {
        self.p.contact_solves.iter().map(|s| s.objective).collect()
    }
    /// Stage-1 engine of each receding plan (with `backend="auto"`: `lp-branch-and-bound` or
    /// `outer-approximation`, by the plan's region count).
    #[getter]
    fn contact_backends(&self) -> Vec<String> {
        self.p
            .contact_solves
            .iter()
            .map(|s| s.backend.clone())
            .collect()
    }
    /// Stage-1 solver status of each receding plan.
    #[getter]
    fn contact_statuses(&self) -> Vec<String> {
        self.p
            .contact_solves
            .iter()
            .map(|s| s.status.clone())
            .collect()
    }
    /// Legs swinging in each gait phase (phase 1 first).
    #[getter]
    fn phases(&self) -> Vec<Vec<String>> {
        self.p.phases.iter().map(|p| p.swing.clone()).collect()
    }
    /// Whether the last stance reached the goal.
    #[getter]
    fn goal_reached(&self) -> bool {
        self.p.goal_reached
    }
    fn __repr__(&self) -> String {
        format!(
            "Plan({:?}, {} footsteps, {} phases, {} motion samples)",
            self.p.scenario,
            self.p.footsteps.len(),
            self.p.phases.len(),
            self.p.motion.samples.len()
        )
    }
}

fn formulation(gait_encoding: &str, region_transitions: bool) -> PyResult<ContactFormulation> {
    let gait = match gait_encoding {
        "auto" => GaitEncoding::Auto,
        "patterns" => GaitEncoding::Patterns,
        "matrix" => GaitEncoding::Matrix,
        other => {
            return Err(PyValueError::new_err(format!(
                "gait_encoding: {other:?}; expected \"auto\", \"patterns\" or \"matrix\""
            )))
        }
    };
    Ok(ContactFormulation {
        gait,
        region_transitions,
        ..ContactFormulation::default()
    })
}

/// Plans a scenario end to end (stage 1 on `backend`, stage 2 and the ZMP baseline on Clarabel)
/// with the GIL released.
#[pyfunction]
#[pyo3(signature = (scenario, backend = "auto", time_limit = None, rel_gap = None,
    threads = 1, gait_encoding = "auto", allow_partial = false, verbose = false, zmp = "tracking",
    region_transitions = false))]
#[allow(clippy::too_many_arguments)]
fn plan(
    py: Python<'_>,
    scenario: &Scenario,
    backend: &str,
    time_limit: Option<f64>,
    rel_gap: Option<f64>,
    threads: usize,
    gait_encoding: &str,
    allow_partial: bool,
    verbose: bool,
    zmp: &str,
    region_transitions: bool,
) -> PyResult<Plan> {
    backend::check_name(backend)?;
    let options = backend::options(time_limit, rel_gap, threads, verbose)?;
    let formulation = formulation(gait_encoding, region_transitions)?;
    let zmp = match zmp {
        "tracking" => planner::ZmpBaselines::Tracking,
        "support-polygon" => planner::ZmpBaselines::SupportPolygon,
        "both" => planner::ZmpBaselines::Both,
        other => {
            return Err(PyValueError::new_err(format!(
                "zmp: {other:?}; expected \"tracking\", \"support-polygon\" or \"both\""
            )))
        }
    };
    let s = &scenario.s;
    let p = py.allow_threads(|| -> Result<planner::Plan, String> {
        let contact = backend::make(backend)?;
        let clarabel = solvers::Clarabel::new();
        let mut pipeline = planner::Pipeline::new(contact.as_ref(), &clarabel);
        pipeline.options = options;
        pipeline.formulation = formulation;
        pipeline.allow_partial = allow_partial;
        pipeline.zmp = zmp;
        pipeline.run(s).map_err(|e| e.to_string())
    });
    p.map(|p| Plan { p }).map_err(PlannerError::new_err)
}

/// Generates the scenario of `family` for `seed` (planner::generate) for `robot` (a built-in
/// robot name, `littledog` or `hexapod`); keyword parameters override the family's defaults
/// (unknown keys and out-of-range values raise `PlannerError` naming `params.KEY`).
#[pyfunction]
#[pyo3(signature = (family, seed, *, robot = "littledog", **params))]
fn generate(
    family: &str,
    seed: u64,
    robot: &str,
    params: Option<std::collections::HashMap<String, f64>>,
) -> PyResult<Scenario> {
    let mut ps = planner::generate::Params::new();
    let mut keys: Vec<(String, f64)> = params.unwrap_or_default().into_iter().collect();
    keys.sort_by(|a, b| a.0.cmp(&b.0));
    for (k, v) in keys {
        ps = ps.with(&k, v);
    }
    let robot = planner::robot::Robot::preset(robot).ok_or_else(|| {
        PyValueError::new_err(format!(
            "robot: {robot:?}; expected one of {:?}",
            planner::robot::Robot::PRESETS
        ))
    })?;
    planner::generate::generate(family, seed, &ps, &robot)
        .map(|g| Scenario { s: g.scenario })
        .map_err(planner_err)
}

/// Safe regions of a height map (planner::terrain::extract with the default settings): `heights`
/// is a 2-D float array of heights in metres, row 0 = smallest y, column 0 = smallest x (the
/// `.npy` convention of scenarios/README.md), NaN = unknown; `resolution` is the cell size (m)
/// and `origin` the lower-left corner of cell (0, 0). Returns the regions in the scenario file's
/// format (`[{"name", "vertices"}]`), ready for `Scenario.from_dict`. Bad input (an empty or
/// oversized grid, a non-positive resolution, an infinite height, no region found) raises
/// `PlannerError` naming the problem.
#[pyfunction]
#[pyo3(signature = (heights, resolution, origin = (0.0, 0.0)))]
fn terrain_from_heightmap<'py>(
    py: Python<'py>,
    heights: numpy::PyReadonlyArray2<'py, f64>,
    resolution: f64,
    origin: (f64, f64),
) -> PyResult<Bound<'py, PyAny>> {
    let a = heights.as_array();
    let (rows, cols) = a.dim();
    let z: Vec<f64> = a.iter().copied().collect();
    let regions = py
        .allow_threads(|| {
            let map =
                planner::terrain::HeightMap::new(cols, rows, resolution, [origin.0, origin.1], z)?;
            planner::terrain::extract(&map, &planner::terrain::TerrainSettings::default())
        })
        .map_err(planner_err)?
        .regions;
    json_loads(py, &planner::terrain::regions_to_json(&regions).to_string())
}

/// Re-validates a plan against a scenario: the violations (empty when the plan is valid).
#[pyfunction]
fn check(scenario: &Scenario, plan: &Plan) -> Vec<String> {
    plan.p.validate(&scenario.s)
}

/// The model of a stage as text: `stage` is `contact` (receding plan `plan_index`) or `motion`;
/// `format` is `lp`, `mps` or `text` (the declared model and its lowered form).
#[pyfunction]
#[pyo3(signature = (scenario, stage = "contact", plan_index = 0, format = "text",
    backend = "auto", gait_encoding = "auto", region_transitions = false))]
#[allow(clippy::too_many_arguments)]
fn export(
    py: Python<'_>,
    scenario: &Scenario,
    stage: &str,
    plan_index: usize,
    format: &str,
    backend: &str,
    gait_encoding: &str,
    region_transitions: bool,
) -> PyResult<String> {
    backend::check_name(backend)?;
    let formulation = formulation(gait_encoding, region_transitions)?;
    if !matches!(stage, "contact" | "motion") {
        return Err(PyValueError::new_err(format!(
            "stage: {stage:?}; expected \"contact\" or \"motion\""
        )));
    }
    if !matches!(format, "lp" | "mps" | "text") {
        return Err(PyValueError::new_err(format!(
            "format: {format:?}; expected \"lp\", \"mps\" or \"text\""
        )));
    }
    let s = &scenario.s;
    if plan_index >= s.horizon().plans {
        return Err(PyValueError::new_err(format!(
            "plan_index: {plan_index}: the scenario has {} plan(s)",
            s.horizon().plans
        )));
    }
    let model = py
        .allow_threads(|| -> Result<modeling::Model, String> {
            let solver = backend::make(backend)?;
            let planner = ContactPlanner::new(solver.as_ref()).with_formulation(formulation);
            let r = if stage == "contact" {
                planner.model_of_plan(s, plan_index).map(|cm| cm.model)
            } else {
                planner.plan(s).and_then(|cp| {
                    let schedule = Schedule::new(&cp, s)?;
                    let clarabel = solvers::Clarabel::new();
                    MotionPlanner::new(&clarabel).model(&schedule, s)
                })
            };
            r.map_err(|e| e.to_string())
        })
        .map_err(PlannerError::new_err)?;
    match format {
        "lp" => model.to_lp(),
        "mps" => model.to_mps(),
        _ if stage == "contact" => modeling::MilpForm::from_model(&model)
            .map(|f| format!("{}\n{}", model.dump(), f.dump())),
        _ => modeling::ConicForm::from_model(&model)
            .map(|f| format!("{}\n{}", model.dump(), f.dump())),
    }
    .map_err(model_err)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let families: Vec<&str> = planner::generate::FAMILIES.iter().map(|f| f.name).collect();
    m.add("FAMILIES", families)?;
    m.add("ROBOTS", planner::robot::Robot::PRESETS.to_vec())?;
    m.add_class::<Scenario>()?;
    m.add_class::<Plan>()?;
    m.add_class::<Footsteps>()?;
    m.add_class::<Motion>()?;
    m.add_class::<Swing>()?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(generate, m)?)?;
    m.add_function(wrap_pyfunction!(terrain_from_heightmap, m)?)?;
    m.add_function(wrap_pyfunction!(export, m)?)?;
    Ok(())
}

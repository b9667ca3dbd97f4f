//! The modeling DSL from Python: `Model`, `Var`, `Expr`, `Constraint`, `Solution`.
//!
//! Expressions are `modeling::QuadExpr` (affine or quadratic); the operators `+ - *` and unary
//! `-` combine variables, expressions and numbers, and `<=`, `>=`, `==` turn an affine
//! difference into a `modeling::LinearConstraint` (`lhs − rhs ≤ 0` etc.). Strict comparisons
//! and products of degree above 2 raise `TypeError`; a quadratic constraint raises `ModelError`
//! (use a cone). Python's `sum()` works (it starts from `0`).

use crate::backend;
use crate::errors::{model_err, ModelError};
use modeling::{
    Activation, Cone, LinExpr, LinearConstraint, QuadExpr, Segment, SegmentFormulation,
};
use numpy::PyArray1;
use pyo3::basic::CompareOp;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};

static NEXT_MODEL: AtomicU64 = AtomicU64::new(1);

/// A decision variable: a handle into the model that created it.
#[pyclass(module = "strider", frozen)]
#[derive(Clone)]
pub struct Var {
    pub(crate) var: modeling::Var,
    pub(crate) model: u64,
    name: String,
}

/// An affine or quadratic expression.
#[pyclass(module = "strider", frozen)]
#[derive(Clone)]
pub struct Expr {
    pub(crate) e: QuadExpr,
}

/// A linear constraint `lo ≤ a·x ≤ hi`, made by `<=`, `>=` or `==`.
#[pyclass(module = "strider", frozen)]
#[derive(Clone)]
pub struct Constraint {
    pub(crate) c: LinearConstraint,
}

/// Converts a Var, Expr or number into a quadratic expression.
fn to_quad(obj: &Bound<'_, PyAny>) -> PyResult<QuadExpr> {
    if let Ok(v) = obj.downcast::<Var>() {
        return Ok(QuadExpr::from(v.get().var));
    }
    if let Ok(e) = obj.downcast::<Expr>() {
        return Ok(e.get().e.clone());
    }
    if let Ok(x) = obj.extract::<f64>() {
        return Ok(QuadExpr::from(x));
    }
    Err(PyTypeError::new_err(format!(
        "expected a Var, an Expr or a number, got {}",
        obj.get_type().name()?
    )))
}

/// The constant of an expression without variables.
fn constant_of(e: &QuadExpr) -> Option<f64> {
    (e.is_affine() && e.linear().is_empty()).then(|| e.linear().constant_term())
}

/// The affine part of an expression, or an error naming `what` if it is quadratic.
fn affine(e: &QuadExpr, what: &str) -> PyResult<LinExpr> {
    if e.is_affine() {
        Ok(e.linear().clone())
    } else {
        Err(ModelError::new_err(format!(
            "{what}: the expression is quadratic; only affine expressions are allowed here (use add_cone for ‖e‖ ≤ t)"
        )))
    }
}

fn mul(a: QuadExpr, b: QuadExpr) -> PyResult<QuadExpr> {
    if let Some(k) = constant_of(&a) {
        return Ok(k * b);
    }
    if let Some(k) = constant_of(&b) {
        return Ok(k * a);
    }
    if a.is_affine() && b.is_affine() {
        return Ok(a.linear().clone() * b.linear().clone());
    }
    Err(PyTypeError::new_err(
        "product of degree above 2: only affine × affine products are expressions",
    ))
}

fn compare(lhs: QuadExpr, rhs: QuadExpr, op: CompareOp) -> PyResult<Constraint> {
    let l = affine(&lhs, "constraint left-hand side")?;
    let r = affine(&rhs, "constraint right-hand side")?;
    let c = match op {
        CompareOp::Le => l.leq(r),
        CompareOp::Ge => l.geq(r),
        CompareOp::Eq => l.equals(r),
        CompareOp::Lt | CompareOp::Gt => {
            return Err(PyTypeError::new_err(
                "strict inequalities (<, >) are not constraints; use <= or >=",
            ))
        }
        CompareOp::Ne => return Err(PyTypeError::new_err("!= is not a constraint")),
    };
    Ok(Constraint { c })
}

/// The arithmetic shared by Var and Expr.
macro_rules! arithmetic {
    ($ty:ty) => {
        #[pymethods]
        impl $ty {
            fn __add__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Expr> {
                Ok(Expr {
                    e: to_quad(slf.as_any())? + to_quad(other)?,
                })
            }
            fn __radd__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Expr> {
                Ok(Expr {
                    e: to_quad(other)? + to_quad(slf.as_any())?,
                })
            }
            fn __sub__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Expr> {
                Ok(Expr {
                    e: to_quad(slf.as_any())? - to_quad(other)?,
                })
            }
            fn __rsub__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Expr> {
                Ok(Expr {
                    e: to_quad(other)? - to_quad(slf.as_any())?,
                })
            }
            fn __mul__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Expr> {
                Ok(Expr {
                    e: mul(to_quad(slf.as_any())?, to_quad(other)?)?,
                })
            }
            fn __rmul__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Expr> {
                Ok(Expr {
                    e: mul(to_quad(other)?, to_quad(slf.as_any())?)?,
                })
            }
            fn __truediv__(slf: &Bound<'_, Self>, other: f64) -> PyResult<Expr> {
                if other == 0.0 || !other.is_finite() {
                    return Err(PyValueError::new_err(format!(
                        "division by {other}: the divisor must be finite and non-zero"
                    )));
                }
                Ok(Expr {
                    e: (1.0 / other) * to_quad(slf.as_any())?,
                })
            }
            fn __neg__(slf: &Bound<'_, Self>) -> PyResult<Expr> {
                Ok(Expr {
                    e: -to_quad(slf.as_any())?,
                })
            }
            fn __pos__(slf: &Bound<'_, Self>) -> PyResult<Expr> {
                Ok(Expr {
                    e: to_quad(slf.as_any())?,
                })
            }
            fn __richcmp__(
                slf: &Bound<'_, Self>,
                other: &Bound<'_, PyAny>,
                op: CompareOp,
            ) -> PyResult<Constraint> {
                compare(to_quad(slf.as_any())?, to_quad(other)?, op)
            }
        }
    };
}

arithmetic!(Var);
arithmetic!(Expr);

#[pymethods]
impl Var {
    /// The variable's name.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }
    /// Its column index in the model.
    #[getter]
    fn index(&self) -> usize {
        self.var.index()
    }
    fn __hash__(&self) -> u64 {
        self.model.wrapping_mul(1_000_003) ^ self.var.index() as u64
    }
    fn __repr__(&self) -> String {
        format!("Var({:?})", self.name)
    }
}

#[pymethods]
impl Expr {
    /// True when the expression has no quadratic terms.
    #[getter]
    fn is_affine(&self) -> bool {
        self.e.is_affine()
    }
    /// The constant term.
    #[getter]
    fn constant(&self) -> f64 {
        self.e.linear().constant_term()
    }
    /// Evaluates the expression at a solution.
    fn value(&self, solution: &Solution) -> PyResult<f64> {
        solution.require_point()?;
        Ok(self.e.eval(&solution.sol.values))
    }
    fn __repr__(&self) -> String {
        let lin = self.e.linear();
        format!(
            "Expr({} linear terms, {} quadratic terms, constant {})",
            lin.len(),
            self.e.quad_terms().count(),
            lin.constant_term()
        )
    }
}

#[pymethods]
impl Constraint {
    /// Lower bound of `a·x` (may be -inf).
    #[getter]
    fn lo(&self) -> f64 {
        self.c.lo
    }
    /// Upper bound of `a·x` (may be inf).
    #[getter]
    fn hi(&self) -> f64 {
        self.c.hi
    }
    fn __bool__(&self) -> PyResult<bool> {
        Err(PyTypeError::new_err(
            "a Constraint has no truth value (== between expressions builds a constraint)",
        ))
    }
    fn __repr__(&self) -> String {
        format!("Constraint({} ≤ a·x ≤ {})", self.c.lo, self.c.hi)
    }
}

/// `sum(items)`: the sum of variables, expressions and numbers.
#[pyfunction(name = "sum")]
fn py_sum(items: &Bound<'_, PyAny>) -> PyResult<Expr> {
    let mut e = QuadExpr::new();
    for item in items.try_iter()? {
        e += to_quad(&item?)?;
    }
    Ok(Expr { e })
}

/// `square(e)`: `e²` of an affine expression.
#[pyfunction]
fn square(e: &Bound<'_, PyAny>) -> PyResult<Expr> {
    let q = to_quad(e)?;
    let l = affine(&q, "square")?;
    Ok(Expr {
        e: modeling::square(l),
    })
}

/// The result of a solve.
#[pyclass(module = "strider", frozen)]
pub struct Solution {
    pub(crate) sol: modeling::Solution,
    model: u64,
}

impl Solution {
    fn require_point(&self) -> PyResult<()> {
        if self.sol.values.is_empty() {
            Err(PyValueError::new_err(format!(
                "the solution has no point (status {})",
                self.sol.status
            )))
        } else {
            Ok(())
        }
    }
}

#[pymethods]
impl Solution {
    /// `optimal`, `infeasible`, `time-limit`, …
    #[getter]
    fn status(&self) -> &'static str {
        self.sol.status.name()
    }
    /// Objective value (NaN without a point).
    #[getter]
    fn objective(&self) -> f64 {
        self.sol.objective
    }
    /// Best proven bound.
    #[getter]
    fn best_bound(&self) -> f64 {
        self.sol.best_bound
    }
    /// Which backend produced it.
    #[getter]
    fn backend(&self) -> &str {
        &self.sol.backend
    }
    /// Wall-clock seconds of the solve.
    #[getter]
    fn seconds(&self) -> f64 {
        self.sol.stats.seconds
    }
    /// Branch-and-bound nodes (outer approximation: the nodes of its HiGHS master MIPs, summed).
    #[getter]
    fn nodes(&self) -> u64 {
        self.sol.stats.nodes
    }
    /// True when the solution carries a point.
    #[getter]
    fn has_point(&self) -> bool {
        !self.sol.values.is_empty()
    }
    /// All values by column index, as a NumPy array.
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.sol.values.clone())
    }
    /// The value of a variable or expression.
    fn value(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        self.require_point()?;
        if let Ok(v) = x.downcast::<Var>() {
            let v = v.get();
            if v.model != self.model {
                return Err(PyValueError::new_err(format!(
                    "variable {:?} belongs to another model",
                    v.name
                )));
            }
            return self
                .sol
                .values
                .get(v.var.index())
                .copied()
                .ok_or_else(|| PyValueError::new_err(format!("variable {:?}: no value", v.name)));
        }
        Ok(to_quad(x)?.eval(&self.sol.values))
    }
    fn __repr__(&self) -> String {
        format!(
            "Solution(status={:?}, objective={}, backend={:?})",
            self.sol.status.name(),
            self.sol.objective,
            self.sol.backend
        )
    }
}

/// An optimization model.
#[pyclass(module = "strider")]
pub struct Model {
    pub(crate) m: modeling::Model,
    id: u64,
}

impl Model {
    fn wrap(&self, v: modeling::Var) -> Var {
        Var {
            var: v,
            model: self.id,
            name: self.m.var_name(v).to_string(),
        }
    }
    fn own(&self, v: &Var, what: &str) -> PyResult<modeling::Var> {
        if v.model != self.id {
            Err(ModelError::new_err(format!(
                "{what}: variable {:?} belongs to another model",
                v.name
            )))
        } else {
            Ok(v.var)
        }
    }
    fn lin(&self, obj: &Bound<'_, PyAny>, what: &str) -> PyResult<LinExpr> {
        self.check_vars(obj, what)?;
        affine(&to_quad(obj)?, what)
    }
    fn check_vars(&self, obj: &Bound<'_, PyAny>, what: &str) -> PyResult<()> {
        if let Ok(v) = obj.downcast::<Var>() {
            self.own(v.get(), what)?;
        }
        Ok(())
    }
}

#[pymethods]
impl Model {
    /// A new empty model.
    #[new]
    #[pyo3(signature = (name = "model"))]
    fn new(name: &str) -> Self {
        Model {
            m: modeling::Model::new(name),
            id: NEXT_MODEL.fetch_add(1, Ordering::Relaxed),
        }
    }
    /// The model's name.
    #[getter]
    fn name(&self) -> &str {
        self.m.name()
    }
    /// Number of variables.
    #[getter]
    fn num_vars(&self) -> usize {
        self.m.num_vars()
    }
    /// Number of declared constraints.
    #[getter]
    fn num_constraints(&self) -> usize {
        self.m.num_constraints()
    }
    /// Problem class (`LP`, `MILP`, `MIQP`, …).
    #[getter]
    fn problem_class(&self) -> &'static str {
        self.m.class().name()
    }
    /// A continuous variable with bounds `lo ≤ x ≤ hi` (infinite bounds allowed).
    #[pyo3(signature = (name, lo = f64::NEG_INFINITY, hi = f64::INFINITY))]
    fn continuous(&mut self, name: &str, lo: f64, hi: f64) -> PyResult<Var> {
        let v = self.m.continuous(name, lo, hi).map_err(model_err)?;
        Ok(self.wrap(v))
    }
    /// An integer variable with bounds `lo ≤ x ≤ hi`.
    #[pyo3(signature = (name, lo = f64::NEG_INFINITY, hi = f64::INFINITY))]
    fn integer(&mut self, name: &str, lo: f64, hi: f64) -> PyResult<Var> {
        let v = self.m.integer(name, lo, hi).map_err(model_err)?;
        Ok(self.wrap(v))
    }
    /// A binary variable.
    fn binary(&mut self, name: &str) -> PyResult<Var> {
        let v = self.m.binary(name).map_err(model_err)?;
        Ok(self.wrap(v))
    }
    /// The variable of that name.
    fn var(&self, name: &str) -> PyResult<Var> {
        let v = self.m.var_by_name(name).map_err(model_err)?;
        Ok(self.wrap(v))
    }
    /// Adds a linear constraint (`x + y >= 6`); its group is the name up to `[` or `.`.
    fn add_constraint(&mut self, name: &str, constraint: &Constraint) -> PyResult<()> {
        self.m
            .add_constraint(name, constraint.c.clone())
            .map_err(model_err)?;
        Ok(())
    }
    /// `indicator = on ⇒ constraint` (on is 1 or 0); M is derived from the bounds unless
    /// `big_m` is given.
    #[pyo3(signature = (name, indicator, constraint, on = 1, big_m = None))]
    fn add_implication(
        &mut self,
        name: &str,
        indicator: &Var,
        constraint: &Constraint,
        on: i64,
        big_m: Option<f64>,
    ) -> PyResult<()> {
        let z = self.own(indicator, name)?;
        let activation = match on {
            1 => Activation::OnOne,
            0 => Activation::OnZero,
            other => {
                return Err(PyValueError::new_err(format!(
                    "{name}: on={other}; an implication activates on 1 or 0"
                )))
            }
        };
        self.m
            .add_implication_with_m(name, z, activation, constraint.c.clone(), big_m)
            .map_err(model_err)?;
        Ok(())
    }
    /// A piecewise-linear `y = slope·x + intercept` on each segment `(lo, hi, slope, intercept)`,
    /// one binary per segment; returns the binaries. `formulation` is `big-m` or
    /// `convex-combination`.
    #[pyo3(signature = (name, x, y, segments, formulation = "big-m"))]
    fn add_segment_selection(
        &mut self,
        name: &str,
        x: &Var,
        y: &Var,
        segments: Vec<(f64, f64, f64, f64)>,
        formulation: &str,
    ) -> PyResult<Vec<Var>> {
        let xv = self.own(x, name)?;
        let yv = self.own(y, name)?;
        let f = match formulation {
            "big-m" => SegmentFormulation::BigM,
            "convex-combination" => SegmentFormulation::ConvexCombination,
            other => {
                return Err(PyValueError::new_err(format!(
                    "{name}: formulation {other:?}; expected \"big-m\" or \"convex-combination\""
                )))
            }
        };
        let segs: Vec<Segment> = segments
            .into_iter()
            .map(|(lo, hi, m, n)| Segment::new(lo, hi, m, n))
            .collect();
        let sel = self
            .m
            .add_segment_selection(name, xv, yv, &segs, f)
            .map_err(model_err)?;
        Ok(sel.selectors.iter().map(|&s| self.wrap(s)).collect())
    }
    /// The second-order cone `‖entries‖₂ ≤ t` (affine `t` and entries).
    fn add_cone(
        &mut self,
        name: &str,
        t: &Bound<'_, PyAny>,
        entries: Vec<Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let t = self.lin(t, name)?;
        let es = entries
            .iter()
            .map(|e| self.lin(e, name))
            .collect::<PyResult<Vec<_>>>()?;
        self.m.add_cone(name, Cone::soc(t, es)).map_err(model_err)?;
        Ok(())
    }
    /// The rotated cone `2uv ≥ ‖entries‖₂²`, `u, v ≥ 0`.
    fn add_rotated_cone(
        &mut self,
        name: &str,
        u: &Bound<'_, PyAny>,
        v: &Bound<'_, PyAny>,
        entries: Vec<Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let u = self.lin(u, name)?;
        let v = self.lin(v, name)?;
        let es = entries
            .iter()
            .map(|e| self.lin(e, name))
            .collect::<PyResult<Vec<_>>>()?;
        self.m
            .add_cone(name, Cone::rotated_soc(u, v, es))
            .map_err(model_err)?;
        Ok(())
    }
    /// A new variable `w = a·b` (a binary, b binary or bounded continuous), exact.
    fn add_product(&mut self, name: &str, a: &Var, b: &Var) -> PyResult<Var> {
        let av = self.own(a, name)?;
        let bv = self.own(b, name)?;
        let w = self.m.add_product(name, av, bv).map_err(model_err)?;
        Ok(self.wrap(w))
    }
    /// Minimises a convex expression (checked).
    fn minimize(&mut self, objective: &Bound<'_, PyAny>) -> PyResult<()> {
        self.check_vars(objective, "objective")?;
        self.m.minimize(to_quad(objective)?).map_err(model_err)
    }
    /// Maximises a concave expression (checked).
    fn maximize(&mut self, objective: &Bound<'_, PyAny>) -> PyResult<()> {
        self.check_vars(objective, "objective")?;
        self.m.maximize(to_quad(objective)?).map_err(model_err)
    }
    /// Solves the model on `backend` (one of `strider.BACKENDS`) with the GIL released.
    #[pyo3(signature = (backend = "highs", time_limit = None, rel_gap = None, threads = 1, verbose = false))]
    fn solve(
        &self,
        py: Python<'_>,
        backend: &str,
        time_limit: Option<f64>,
        rel_gap: Option<f64>,
        threads: usize,
        verbose: bool,
    ) -> PyResult<Solution> {
        backend::check_name(backend)?;
        let opts = backend::options(time_limit, rel_gap, threads, verbose)?;
        let model = &self.m;
        let sol = py
            .allow_threads(|| {
                let solver = backend::make(backend).map_err(|e| e.to_string())?;
                solver.solve(model, &opts).map_err(|e| e.to_string())
            })
            .map_err(crate::errors::SolveError::new_err)?;
        Ok(Solution {
            sol,
            model: self.id,
        })
    }
    /// Re-evaluates a solution in this model: the violations (empty when feasible).
    #[pyo3(signature = (solution, tol = 1e-6))]
    fn check(&self, solution: &Solution, tol: f64) -> PyResult<Vec<String>> {
        if solution.model != self.id {
            return Err(PyValueError::new_err(
                "the solution belongs to another model",
            ));
        }
        Ok(self
            .m
            .check(&solution.sol, tol)
            .iter()
            .map(|v| v.to_string())
            .collect())
    }
    /// The canonical text dump of the declared model.
    fn dump(&self) -> String {
        self.m.dump()
    }
    /// The lowered mixed-integer form's dump (rows with provenance).
    fn dump_milp(&self) -> PyResult<String> {
        modeling::MilpForm::from_model(&self.m)
            .map(|f| f.dump())
            .map_err(model_err)
    }
    /// The lowered conic form's dump (Clarabel shape).
    fn dump_conic(&self) -> PyResult<String> {
        modeling::ConicForm::from_model(&self.m)
            .map(|f| f.dump())
            .map_err(model_err)
    }
    /// Free MPS text (QUADOBJ for quadratic objectives).
    fn to_mps(&self) -> PyResult<String> {
        self.m.to_mps().map_err(model_err)
    }
    /// CPLEX LP text.
    fn to_lp(&self) -> PyResult<String> {
        self.m.to_lp().map_err(model_err)
    }
    fn __repr__(&self) -> String {
        format!(
            "Model({:?}, {} variables, {} constraints, {})",
            self.m.name(),
            self.m.num_vars(),
            self.m.num_constraints(),
            self.m.class().name()
        )
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Var>()?;
    m.add_class::<Expr>()?;
    m.add_class::<Constraint>()?;
    m.add_class::<Solution>()?;
    m.add_class::<Model>()?;
    m.add_function(wrap_pyfunction!(py_sum, m)?)?;
    m.add_function(wrap_pyfunction!(square, m)?)?;
    Ok(())
}

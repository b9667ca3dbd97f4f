//! Layer 5, the [`Model`]: a [`VarStore`], the declared constraints (function ∈ set, or a
//! reformulation) in insertion order, and the objective. Reformulations (implications, segment
//! selection, products, integer squares) are recorded as declared and only turned into rows when
//! the model is lowered (layer 6, `crate::lower`). The fields are private; the layers above read
//! a model through its accessors.

mod class;
mod constraints;
mod convexity;
mod declare;
mod objective;
mod start;

pub use class::ProblemClass;
pub use constraints::{
    default_group, ConstraintEntry, ConstraintId, ConstraintKind, ConstraintView,
};
pub use objective::{Objective, ObjectiveSense};

use crate::algebra::expr::QuadExpr;
use crate::algebra::variable::{Var, VarData, VarKind};
use crate::error::Result;
use crate::store::VarStore;
use indexmap::IndexMap;

/// An optimisation model: variables, constraints, objective. Build it with the `add_*` methods;
/// every one validates its input and returns a [`ModelError`](crate::ModelError) instead of
/// panicking.
#[derive(Clone, Debug)]
pub struct Model {
    name: String,
    vars: VarStore,
    constraints: Vec<ConstraintEntry>,
    constraint_names: IndexMap<String, usize>,
    objective: Objective,
    /// Start values by variable index (`start.rs`).
    starts: IndexMap<usize, f64>,
}

impl Default for Model {
    fn default() -> Self {
        Model::new("model")
    }
}

impl AsRef<VarStore> for Model {
    fn as_ref(&self) -> &VarStore {
        &self.vars
    }
}

impl Model {
    /// An empty model.
    pub fn new(name: impl Into<String>) -> Self {
        Model {
            name: name.into(),
            vars: VarStore::new(),
            constraints: Vec::new(),
            constraint_names: IndexMap::new(),
            objective: Objective::default(),
            starts: IndexMap::new(),
        }
    }

    /// The model's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The model's variables.
    pub fn var_store(&self) -> &VarStore {
        &self.vars
    }

    // ---------------- variables ----------------

    /// Adds a variable. Binary bounds are intersected with [0, 1]; integer bounds are rounded inward.
    pub fn add_var(
        &mut self,
        name: impl Into<String>,
        kind: VarKind,
        lo: f64,
        hi: f64,
    ) -> Result<Var> {
        self.vars.add(name.into(), kind, lo, hi, None)
    }

    /// A continuous variable in `[lo, hi]` (either may be infinite).
    pub fn continuous(&mut self, name: impl Into<String>, lo: f64, hi: f64) -> Result<Var> {
        self.add_var(name, VarKind::Continuous, lo, hi)
    }
    /// An integer variable in `[lo, hi]`.
    pub fn integer(&mut self, name: impl Into<String>, lo: f64, hi: f64) -> Result<Var> {
        self.add_var(name, VarKind::Integer, lo, hi)
    }
    /// A binary variable.
    pub fn binary(&mut self, name: impl Into<String>) -> Result<Var> {
        self.add_var(name, VarKind::Binary, 0.0, 1.0)
    }
    /// `n` variables named `name[0]`, …, `name[n-1]`.
    pub fn add_var_vec(
        &mut self,
        name: &str,
        n: usize,
        kind: VarKind,
        lo: f64,
        hi: f64,
    ) -> Result<Vec<Var>> {
        (0..n)
            .map(|i| self.add_var(format!("{name}[{i}]"), kind, lo, hi))
            .collect()
    }
    /// A `rows × cols` matrix of variables named `name[i,j]`, as a vector of rows.
    pub fn add_var_matrix(
        &mut self,
        name: &str,
        rows: usize,
        cols: usize,
        kind: VarKind,
        lo: f64,
        hi: f64,
    ) -> Result<Vec<Vec<Var>>> {
        (0..rows)
            .map(|i| {
                (0..cols)
                    .map(|j| self.add_var(format!("{name}[{i},{j}]"), kind, lo, hi))
                    .collect()
            })
            .collect()
    }
    /// `n` binaries `name[0..n]`.
    pub fn binary_vec(&mut self, name: &str, n: usize) -> Result<Vec<Var>> {
        self.add_var_vec(name, n, VarKind::Binary, 0.0, 1.0)
    }

    /// Number of variables.
    pub fn num_vars(&self) -> usize {
        self.vars.len()
    }
    /// All variable handles, in creation order.
    pub fn vars(&self) -> impl Iterator<Item = Var> + '_ {
        self.vars.handles()
    }
    /// The handle of the variable called `name`.
    pub fn var_by_name(&self, name: &str) -> Result<Var> {
        self.vars.by_name(name)
    }
    /// Metadata of a variable (`None` for a variable of another model).
    pub fn var_data(&self, v: Var) -> Option<&VarData> {
        self.vars.get(v)
    }
    /// The name of `v` (`"?"` for a foreign handle).
    pub fn var_name(&self, v: Var) -> &str {
        self.vars.name(v)
    }
    /// Changes the bounds of `v` (validated as in [`Model::add_var`]).
    pub fn set_bounds(&mut self, v: Var, lo: f64, hi: f64) -> Result<()> {
        self.vars.set_bounds(v, lo, hi)
    }
    /// `(lo, hi)` of `v`.
    pub fn bounds(&self, v: Var) -> (f64, f64) {
        self.vars.bounds(v)
    }

    // ---------------- constraints (declared in `declare.rs`) ----------------

    /// Number of constraints (as declared, before lowering).
    pub fn num_constraints(&self) -> usize {
        self.constraints.len()
    }
    /// The declared constraints, in insertion order.
    pub fn constraints(&self) -> &[ConstraintEntry] {
        &self.constraints
    }
    /// The constraint called `name`.
    pub fn constraint_by_name(&self, name: &str) -> Result<&ConstraintEntry> {
        self.constraint_names
            .get(name)
            .map(|&i| &self.constraints[i])
            .ok_or_else(|| crate::error::ModelError::UnknownName {
                what: "constraint",
                name: name.to_string(),
            })
    }
    /// The constraint with handle `id`.
    pub fn constraint(&self, id: ConstraintId) -> Option<&ConstraintEntry> {
        self.constraints.get(id.0)
    }
    /// The constraints of one group.
    pub fn constraints_in_group<'a>(
        &'a self,
        group: &'a str,
    ) -> impl Iterator<Item = &'a ConstraintEntry> + 'a {
        self.constraints.iter().filter(move |c| c.group == group)
    }
    /// The distinct groups, in first-use order.
    pub fn groups(&self) -> Vec<&str> {
        let mut seen = IndexMap::new();
        for c in &self.constraints {
            seen.insert(c.group.as_str(), ());
        }
        seen.into_keys().collect()
    }

    // ---------------- objective ----------------

    /// Sets the objective. The quadratic part must be convex (minimise) or concave (maximise);
    /// this is checked with a cheap factorisation per connected block of variables, skipped
    /// when sense and quadratic part are those of the current objective (only the linear part
    /// or the constant changes, as when a replanning loop moves a goal).
    pub fn set_objective(
        &mut self,
        sense: ObjectiveSense,
        expr: impl Into<QuadExpr>,
    ) -> Result<()> {
        let expr = expr.into();
        self.vars.validate_quad("objective", &expr)?;
        let same_curvature = sense == self.objective.sense && expr.quad == self.objective.expr.quad;
        if !same_curvature {
            convexity::check_objective(&self.vars, sense, &expr)?;
        }
        self.objective = Objective { sense, expr };
        Ok(())
    }
    /// `minimise expr`.
    pub fn minimize(&mut self, expr: impl Into<QuadExpr>) -> Result<()> {
        self.set_objective(ObjectiveSense::Minimize, expr)
    }
    /// `maximise expr`.
    pub fn maximize(&mut self, expr: impl Into<QuadExpr>) -> Result<()> {
        self.set_objective(ObjectiveSense::Maximize, expr)
    }
    /// The objective.
    pub fn objective(&self) -> &Objective {
        &self.objective
    }

    /// The problem class: integers? cones? quadratic objective?
    pub fn class(&self) -> ProblemClass {
        let cones = self
            .constraints
            .iter()
            .any(|c| matches!(c.kind, ConstraintKind::Cone(_)));
        ProblemClass::of(self.has_integers(), cones, !self.objective.expr.is_affine())
    }
    /// True if any variable is integer or binary.
    pub fn has_integers(&self) -> bool {
        self.vars.data().iter().any(|v| v.kind.is_integral())
    }
}

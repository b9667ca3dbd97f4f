//! The [`Model`]: one flat, insertion-ordered store of variables, constraints (function ∈ set)
//! and the objective. Reformulations (implications, segment selection, products) are recorded
//! as declared and only turned into rows when the model is lowered (`crate::lower`).

use crate::constraint::{Cone, LinearConstraint};
use crate::error::{ModelError, Result};
use crate::expr::{LinExpr, QuadExpr};
use crate::reform::implication::{Activation, Implication};
use crate::reform::integer_square::IntegerSquare;
use crate::reform::product::Product;
use crate::reform::segment::{Segment, SegmentFormulation, SegmentSelection};
use crate::variable::{Var, VarData, VarKind};
use indexmap::IndexMap;
use std::sync::atomic::{AtomicU32, Ordering};

static NEXT_MODEL_ID: AtomicU32 = AtomicU32::new(1);

/// Minimise or maximise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum ObjectiveSense {
    /// Minimise (the default).
    #[default]
    Minimize,
    /// Maximise.
    Maximize,
}

/// The objective: a sense and a linear + quadratic expression.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Objective {
    /// Minimise or maximise.
    pub sense: ObjectiveSense,
    /// The expression (convex for minimisation, concave for maximisation).
    pub expr: QuadExpr,
}

/// Handle of a constraint in its model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ConstraintId(pub(crate) usize);

impl ConstraintId {
    /// Position in the model's constraint list.
    pub fn index(self) -> usize {
        self.0
    }
}

/// What a constraint says (the function and its set, or a reformulation to be lowered).
#[derive(Clone, Debug, PartialEq)]
pub enum ConstraintKind {
    /// `lo ≤ a·x ≤ hi`.
    Linear(LinearConstraint),
    /// A second-order or rotated second-order cone.
    Cone(Cone),
    /// `z = 1 ⇒ (lo ≤ a·x ≤ hi)` (or active on 0), lowered to big-M rows.
    Implication(Implication),
    /// A piecewise-linear function with one binary per segment.
    Segment(SegmentSelection),
    /// `w = a·b` for a binary `a`, linearised exactly.
    Product(Product),
    /// `τ = e²` for an integer-valued `e`, by exact secant rows.
    IntegerSquare(IntegerSquare),
}

impl ConstraintKind {
    /// Short name of the kind, as shown in dumps.
    pub fn kind_name(&self) -> &'static str {
        match self {
            ConstraintKind::Linear(_) => "linear",
            ConstraintKind::Cone(c) => c.set_name(),
            ConstraintKind::Implication(_) => "implication",
            ConstraintKind::Segment(_) => "segment",
            ConstraintKind::Product(_) => "product",
            ConstraintKind::IntegerSquare(_) => "integer-square",
        }
    }
}

/// One named constraint of a model.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintEntry {
    /// Unique name, e.g. `reach[5].x`.
    pub name: String,
    /// Group, e.g. `reach` (by default the name up to its first `[` or `.`).
    pub group: String,
    /// The constraint itself.
    pub kind: ConstraintKind,
}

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

/// An optimisation model: variables, constraints, objective. Build it with the `add_*` methods;
/// every one validates its input and returns a [`ModelError`] instead of panicking.
#[derive(Clone, Debug)]
pub struct Model {
    pub(crate) id: u32,
    pub(crate) name: String,
    pub(crate) vars: Vec<VarData>,
    pub(crate) var_names: IndexMap<String, usize>,
    pub(crate) constraints: Vec<ConstraintEntry>,
    pub(crate) constraint_names: IndexMap<String, usize>,
    pub(crate) objective: Objective,
}

impl Default for Model {
    fn default() -> Self {
        Model::new("model")
    }
}

fn check_name(what: &'static str, name: &str) -> Result<()> {
    if name.is_empty() || name.chars().any(char::is_whitespace) {
        return Err(ModelError::InvalidName {
            what,
            name: name.to_string(),
        });
    }
    Ok(())
}

/// The default group of a constraint name: everything before the first `[` or `.`.
pub fn default_group(name: &str) -> &str {
    name.split(['[', '.']).next().unwrap_or(name)
}

impl Model {
    /// An empty model.
    pub fn new(name: impl Into<String>) -> Self {
        Model {
            id: NEXT_MODEL_ID.fetch_add(1, Ordering::Relaxed),
            name: name.into(),
            vars: Vec::new(),
            var_names: IndexMap::new(),
            constraints: Vec::new(),
            constraint_names: IndexMap::new(),
            objective: Objective::default(),
        }
    }

    /// The model's name.
    pub fn name(&self) -> &str {
        &self.name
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
        self.add_var_with_origin(name.into(), kind, lo, hi, None)
    }

    pub(crate) fn add_var_with_origin(
        &mut self,
        name: String,
        kind: VarKind,
        lo: f64,
        hi: f64,
        origin: Option<String>,
    ) -> Result<Var> {
        check_name("variable", &name)?;
        if self.var_names.contains_key(&name) {
            return Err(ModelError::DuplicateName {
                what: "variable",
                name,
            });
        }
        let (lo, hi) = normalise_bounds(&name, kind, lo, hi)?;
        let index = u32::try_from(self.vars.len()).map_err(|_| ModelError::Lowering {
            form: "model",
            message: "more than 2^32 variables".into(),
        })?;
        self.var_names.insert(name.clone(), self.vars.len());
        self.vars.push(VarData {
            name,
            kind,
            lo,
            hi,
            origin,
        });
        Ok(Var {
            model: self.id,
            index,
        })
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
        let id = self.id;
        (0..self.vars.len() as u32).map(move |index| Var { model: id, index })
    }
    /// The handle of the variable called `name`.
    pub fn var_by_name(&self, name: &str) -> Result<Var> {
        self.var_names
            .get(name)
            .map(|&i| Var {
                model: self.id,
                index: i as u32,
            })
            .ok_or_else(|| ModelError::UnknownName {
                what: "variable",
                name: name.to_string(),
            })
    }
    /// Metadata of a variable (`None` for a variable of another model).
    pub fn var_data(&self, v: Var) -> Option<&VarData> {
        if v.model != self.id {
            return None;
        }
        self.vars.get(v.index())
    }
    /// The name of `v` (`"?"` for a foreign handle).
    pub fn var_name(&self, v: Var) -> &str {
        self.var_data(v).map(|d| d.name.as_str()).unwrap_or("?")
    }
    /// Changes the bounds of `v` (validated as in [`Model::add_var`]).
    pub fn set_bounds(&mut self, v: Var, lo: f64, hi: f64) -> Result<()> {
        self.own(v, "set_bounds")?;
        let d = &self.vars[v.index()];
        let (lo, hi) = normalise_bounds(&d.name, d.kind, lo, hi)?;
        let d = &mut self.vars[v.index()];
        d.lo = lo;
        d.hi = hi;
        Ok(())
    }
    /// `(lo, hi)` of `v`.
    pub fn bounds(&self, v: Var) -> (f64, f64) {
        self.var_data(v)
            .map(|d| (d.lo, d.hi))
            .unwrap_or((f64::NAN, f64::NAN))
    }

    /// Removes the variables created after `mark` (a failed declaration leaves nothing behind).
    pub(crate) fn rollback_vars(&mut self, mark: usize) {
        self.vars.truncate(mark);
        self.var_names.truncate(mark);
    }

    pub(crate) fn own(&self, v: Var, context: &str) -> Result<()> {
        if v.model != self.id || v.index() >= self.vars.len() {
            return Err(ModelError::ForeignVariable {
                context: context.to_string(),
                index: v.index(),
            });
        }
        Ok(())
    }

    /// Checks that an expression only uses this model's variables and finite numbers.
    pub(crate) fn validate_lin(&self, context: &str, e: &LinExpr) -> Result<()> {
        for (v, a) in e.terms() {
            self.own(v, context)?;
            if !a.is_finite() {
                return Err(ModelError::NonFiniteCoefficient {
                    context: context.to_string(),
                    term: self.var_name(v).to_string(),
                    value: a,
                });
            }
        }
        if !e.constant.is_finite() {
            return Err(ModelError::NonFiniteCoefficient {
                context: context.to_string(),
                term: "constant".into(),
                value: e.constant,
            });
        }
        Ok(())
    }

    pub(crate) fn validate_quad(&self, context: &str, e: &QuadExpr) -> Result<()> {
        for ((a, b), q) in e.quad_terms() {
            self.own(a, context)?;
            self.own(b, context)?;
            if !q.is_finite() {
                return Err(ModelError::NonFiniteCoefficient {
                    context: context.to_string(),
                    term: format!("{}*{}", self.var_name(a), self.var_name(b)),
                    value: q,
                });
            }
        }
        self.validate_lin(context, &e.linear)?;
        Ok(())
    }

    // ---------------- constraints ----------------

    fn push_constraint(
        &mut self,
        name: String,
        group: Option<String>,
        kind: ConstraintKind,
    ) -> Result<ConstraintId> {
        check_name("constraint", &name)?;
        if self.constraint_names.contains_key(&name) {
            return Err(ModelError::DuplicateName {
                what: "constraint",
                name,
            });
        }
        let group = group.unwrap_or_else(|| default_group(&name).to_string());
        let id = ConstraintId(self.constraints.len());
        self.constraint_names.insert(name.clone(), id.0);
        self.constraints.push(ConstraintEntry { name, group, kind });
        Ok(id)
    }

    fn reserve_name(&self, name: &str) -> Result<()> {
        check_name("constraint", name)?;
        if self.constraint_names.contains_key(name) {
            return Err(ModelError::DuplicateName {
                what: "constraint",
                name: name.to_string(),
            });
        }
        Ok(())
    }

    fn validate_linear(&self, name: &str, c: &LinearConstraint) -> Result<()> {
        self.validate_lin(name, &c.expr)?;
        if c.lo.is_nan()
            || c.hi.is_nan()
            || c.lo > c.hi
            || c.lo == f64::INFINITY
            || c.hi == f64::NEG_INFINITY
        {
            return Err(ModelError::InvalidRange {
                constraint: name.to_string(),
                lo: c.lo,
                hi: c.hi,
            });
        }
        Ok(())
    }

    /// Adds `lo ≤ a·x ≤ hi` (build it with [`LinExpr::leq`], [`LinExpr::geq`], [`LinExpr::equals`]
    /// or [`LinExpr::in_range`]). Its group is the name up to the first `[` or `.`.
    pub fn add_constraint(
        &mut self,
        name: impl Into<String>,
        c: LinearConstraint,
    ) -> Result<ConstraintId> {
        let name = name.into();
        self.validate_linear(&name, &c)?;
        self.push_constraint(name, None, ConstraintKind::Linear(c))
    }

    /// Adds a linear constraint to an explicitly named group.
    pub fn add_constraint_in(
        &mut self,
        group: impl Into<String>,
        name: impl Into<String>,
        c: LinearConstraint,
    ) -> Result<ConstraintId> {
        let name = name.into();
        self.validate_linear(&name, &c)?;
        self.push_constraint(name, Some(group.into()), ConstraintKind::Linear(c))
    }

    /// Adds a cone constraint ([`Cone::soc`], [`Cone::rotated_soc`]).
    pub fn add_cone(&mut self, name: impl Into<String>, cone: Cone) -> Result<ConstraintId> {
        let name = name.into();
        let exprs = cone.expressions();
        let min_len = match cone {
            Cone::SecondOrder { .. } => 1,
            Cone::RotatedSecondOrder { .. } => 2,
        };
        if exprs.len() <= min_len {
            return Err(ModelError::InvalidCone {
                context: name,
                message: "a cone needs at least one entry".into(),
            });
        }
        for e in exprs {
            self.validate_lin(&name, e)?;
        }
        self.push_constraint(name, None, ConstraintKind::Cone(cone))
    }

    /// `‖entries‖₂ ≤ t`.
    pub fn add_soc(
        &mut self,
        name: impl Into<String>,
        t: impl Into<LinExpr>,
        entries: Vec<LinExpr>,
    ) -> Result<ConstraintId> {
        self.add_cone(name, Cone::soc(t, entries))
    }

    /// `indicator = 1 ⇒ c` (or `= 0` with [`Activation::OnZero`]), big-M derived from the bounds.
    /// Fails if the needed side of `a·x − b` is unbounded; the error names the variable.
    pub fn add_implication(
        &mut self,
        name: impl Into<String>,
        indicator: Var,
        activation: Activation,
        c: LinearConstraint,
    ) -> Result<ConstraintId> {
        self.add_implication_with_m(name, indicator, activation, c, None)
    }

    /// As [`Model::add_implication`], with an optional explicit M overriding the derived one.
    pub fn add_implication_with_m(
        &mut self,
        name: impl Into<String>,
        indicator: Var,
        activation: Activation,
        c: LinearConstraint,
        big_m: Option<f64>,
    ) -> Result<ConstraintId> {
        let name = name.into();
        self.reserve_name(&name)?;
        self.validate_linear(&name, &c)?;
        let imp = Implication::new(self, &name, indicator, activation, c, big_m)?;
        self.push_constraint(name, None, ConstraintKind::Implication(imp))
    }

    /// A piecewise-linear function `y = m_k x + n_k` on segment `k`, with one binary per segment
    /// (`Σ s_k = 1`). Returns the selection, whose `selectors` are the binaries.
    pub fn add_segment_selection(
        &mut self,
        name: impl Into<String>,
        x: Var,
        y: Var,
        segments: &[Segment],
        formulation: SegmentFormulation,
    ) -> Result<SegmentSelection> {
        let name = name.into();
        self.reserve_name(&name)?;
        let mark = self.vars.len();
        let sel = SegmentSelection::new(self, &name, x, y, segments, formulation)
            .inspect_err(|_| self.rollback_vars(mark))?;
        self.push_constraint(name, None, ConstraintKind::Segment(sel.clone()))?;
        Ok(sel)
    }

    /// A new variable `w = a·b` with `a` binary and `b` binary or a bounded continuous variable,
    /// linearised exactly (AND rows, or McCormick rows that are exact for a binary factor).
    pub fn add_product(&mut self, name: impl Into<String>, a: Var, b: Var) -> Result<Var> {
        let name = name.into();
        self.reserve_name(&name)?;
        let mark = self.vars.len();
        let p = Product::new(self, &name, a, b).inspect_err(|_| self.rollback_vars(mark))?;
        let w = p.w;
        self.push_constraint(name, None, ConstraintKind::Product(p))?;
        Ok(w)
    }

    /// A new variable `τ` equal to `e²` at every point where `e` takes an integer value in
    /// `[lo, hi]`, by exact linear secant rows (see `reform::integer_square`). Use `τ` in a
    /// minimised objective in place of `square(e)`.
    pub fn add_integer_square(
        &mut self,
        name: impl Into<String>,
        e: impl Into<LinExpr>,
        lo: f64,
        hi: f64,
    ) -> Result<Var> {
        let name = name.into();
        self.reserve_name(&name)?;
        let mark = self.vars.len();
        let sq = IntegerSquare::new(self, &name, e.into(), lo, hi)
            .inspect_err(|_| self.rollback_vars(mark))?;
        let tau = sq.tau;
        self.push_constraint(name, None, ConstraintKind::IntegerSquare(sq))?;
        Ok(tau)
    }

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
            .ok_or_else(|| ModelError::UnknownName {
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
    /// this is checked with a cheap factorisation per connected block of variables.
    pub fn set_objective(
        &mut self,
        sense: ObjectiveSense,
        expr: impl Into<QuadExpr>,
    ) -> Result<()> {
        let expr = expr.into();
        self.validate_quad("objective", &expr)?;
        crate::convexity::check_objective(self, sense, &expr)?;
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
        let integral = self.vars.iter().any(|v| v.kind.is_integral());
        let cones = self
            .constraints
            .iter()
            .any(|c| matches!(c.kind, ConstraintKind::Cone(_)));
        let quad = !self.objective.expr.is_affine();
        match (integral, cones, quad) {
            (false, false, false) => ProblemClass::Lp,
            (true, false, false) => ProblemClass::Milp,
            (false, false, true) => ProblemClass::Qp,
            (true, false, true) => ProblemClass::Miqp,
            (false, true, _) => ProblemClass::Socp,
            (true, true, _) => ProblemClass::Misocp,
        }
    }
    /// True if any variable is integer or binary.
    pub fn has_integers(&self) -> bool {
        self.vars.iter().any(|v| v.kind.is_integral())
    }
}

fn normalise_bounds(name: &str, kind: VarKind, lo: f64, hi: f64) -> Result<(f64, f64)> {
    let bad = || ModelError::InvalidBounds {
        var: name.to_string(),
        lo,
        hi,
    };
    if lo.is_nan() || hi.is_nan() || lo > hi || lo == f64::INFINITY || hi == f64::NEG_INFINITY {
        return Err(bad());
    }
    match kind {
        VarKind::Continuous => Ok((lo, hi)),
        VarKind::Integer => {
            let (l, h) = ((lo - 1e-9).ceil(), (hi + 1e-9).floor());
            if l > h {
                return Err(bad());
            }
            Ok((l, h))
        }
        VarKind::Binary => {
            let (l, h) = (lo.max(0.0).ceil(), hi.min(1.0).floor());
            if l > h {
                return Err(bad());
            }
            Ok((l, h))
        }
    }
}

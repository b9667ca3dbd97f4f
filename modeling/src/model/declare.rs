//! Declaring constraints: linear ranges and cones (validated and stored as given) and the
//! reformulations, each built by its own file in `crate::reform` over the model's
//! [`VarStore`]. A failed declaration leaves nothing behind: the name is checked first, and the
//! auxiliary variables a failed reformulation created are rolled back.

use super::constraints::{default_group, ConstraintEntry, ConstraintId, ConstraintKind};
use super::Model;
use crate::algebra::constraint::{Cone, LinearConstraint};
use crate::algebra::expr::LinExpr;
use crate::algebra::variable::Var;
use crate::error::{ModelError, Result};
use crate::reform::custom::Custom;
use crate::reform::implication::{Activation, Implication};
use crate::reform::integer_square::IntegerSquare;
use crate::reform::product::Product;
use crate::reform::reformulation::Reformulation;
use crate::reform::segment::{Segment, SegmentFormulation, SegmentSelection};
use crate::store::{check_name, VarStore};

/// Checks the expression and the range `lo ≤ hi` of a linear constraint called `name`.
fn validate_linear(vars: &VarStore, name: &str, c: &LinearConstraint) -> Result<()> {
    vars.validate_lin(name, &c.expr)?;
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

impl Model {
    fn push_constraint(
        &mut self,
        name: String,
        group: Option<String>,
        kind: ConstraintKind,
    ) -> Result<ConstraintId> {
        self.reserve_name(&name)?;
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

    /// Declares a reformulation called `name`: reserves the name, runs `build` over the
    /// variable store (rolling back the variables it created if it fails) and stores `kind` of
    /// the result.
    fn declare<R>(
        &mut self,
        name: String,
        build: impl FnOnce(&mut VarStore, &str) -> Result<R>,
        kind: impl FnOnce(&R) -> ConstraintKind,
    ) -> Result<(ConstraintId, R)> {
        self.reserve_name(&name)?;
        let mark = self.vars.mark();
        let r = build(&mut self.vars, &name).inspect_err(|_| self.vars.rollback(mark))?;
        let id = self.push_constraint(name, None, kind(&r))?;
        Ok((id, r))
    }

    /// Adds `lo ≤ a·x ≤ hi` (build it with [`LinExpr::leq`], [`LinExpr::geq`], [`LinExpr::equals`]
    /// or [`LinExpr::in_range`]). Its group is the name up to the first `[` or `.`.
    pub fn add_constraint(
        &mut self,
        name: impl Into<String>,
        c: LinearConstraint,
    ) -> Result<ConstraintId> {
        let name = name.into();
        validate_linear(&self.vars, &name, &c)?;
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
        validate_linear(&self.vars, &name, &c)?;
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
            self.vars.validate_lin(&name, e)?;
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
        self.declare(
            name.into(),
            |vars, name| {
                validate_linear(vars, name, &c)?;
                Implication::new(vars, name, indicator, activation, c, big_m)
            },
            |imp| ConstraintKind::Implication(imp.clone()),
        )
        .map(|(id, _)| id)
    }

    /// A reformulation of your own: `build` validates the declaration, creates its auxiliary
    /// variables in the store (with [`VarStore::add`], origin = `name`) and returns it; the
    /// model then lowers, checks and dumps it through its [`Reformulation`] implementation, like
    /// the built-in ones. Its rows carry [`Pass::Other`](crate::Pass::Other) (or whatever
    /// [`Reformulation::pass`] says). When `build` fails, the variables it created are removed
    /// again. Returns the constraint and (a clone of) the reformulation.
    ///
    /// [`VarStore::add`]: crate::VarStore::add
    pub fn add_reformulation<R>(
        &mut self,
        name: impl Into<String>,
        build: impl FnOnce(&mut VarStore, &str) -> Result<R>,
    ) -> Result<(ConstraintId, R)>
    where
        R: Reformulation + Clone + std::fmt::Debug + Send + Sync + 'static,
    {
        self.declare(name.into(), build, |r| {
            ConstraintKind::Custom(Custom::new(r.clone()))
        })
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
        self.declare(
            name.into(),
            |vars, name| SegmentSelection::new(vars, name, x, y, segments, formulation),
            |sel| ConstraintKind::Segment(sel.clone()),
        )
        .map(|(_, sel)| sel)
    }

    /// A new variable `w = a·b` with `a` binary and `b` binary or a bounded continuous variable,
    /// linearised exactly (AND rows, or McCormick rows that are exact for a binary factor).
    pub fn add_product(&mut self, name: impl Into<String>, a: Var, b: Var) -> Result<Var> {
        let (_, p) = self.declare(
            name.into(),
            |vars, name| Product::new(vars, name, a, b),
            |p| ConstraintKind::Product(p.clone()),
        )?;
        Ok(p.w)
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
        let e = e.into();
        let (_, sq) = self.declare(
            name.into(),
            |vars, name| IntegerSquare::new(vars, name, e, lo, hi),
            |sq| ConstraintKind::IntegerSquare(sq.clone()),
        )?;
        Ok(sq.tau)
    }
}

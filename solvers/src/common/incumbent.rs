//! The incumbent store of the mixed-integer engines (branch-and-bound, outer approximation).
//!
//! Semantics of [`Incumbents::offer`], the one way a point becomes the incumbent:
//!
//! 1. the point (values by model variable, exactly as offered — callers round integers or
//!    clamp into bounds first if they want to) must pass [`Model::check_point`] in the
//!    **original** model at the engine's `check_tol`;
//! 2. its objective is the lowered (minimisation-form) objective of the original model, and
//!    must be finite;
//! 3. it replaces the incumbent only when **strictly** smaller (ties keep the older point, so
//!    the first of equal points found wins).
//!
//! The answer, an [`Offer`], says which step decided: `Rejected` (1 or 2 failed), `NotBetter`
//! (feasible, not strictly better) or `Improved`. Objective values leave the store in the
//! model's sense through [`Incumbents::to_model`].

use modeling::lower::LoweredObjective;
use modeling::Model;

/// The best point found so far.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Incumbent {
    /// Values by model variable.
    pub x: Vec<f64>,
    /// Minimisation-form objective in the original model.
    pub obj: f64,
}

/// What [`Incumbents::offer`] did with a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Offer {
    /// The point failed the check in the original model, or its objective is not finite.
    Rejected,
    /// Feasible, but not strictly better than the incumbent: the incumbent is unchanged.
    NotBetter,
    /// Feasible and strictly better: it is the incumbent now.
    Improved,
}

impl Offer {
    /// True when the point passed the check (whether or not it improved).
    pub fn feasible(self) -> bool {
        self != Offer::Rejected
    }
    /// True when the point became the incumbent.
    pub fn improved(self) -> bool {
        self == Offer::Improved
    }
}

/// The incumbent of one search (see the module documentation for the semantics of `offer`).
pub(crate) struct Incumbents<'a> {
    model: &'a Model,
    objective: LoweredObjective,
    check_tol: f64,
    best: Option<Incumbent>,
}

impl<'a> Incumbents<'a> {
    /// An empty store for `model`, whose lowered objective is `objective`; points are checked
    /// at `check_tol`.
    pub fn new(model: &'a Model, objective: &LoweredObjective, check_tol: f64) -> Self {
        Incumbents {
            model,
            objective: objective.clone(),
            check_tol,
            best: None,
        }
    }

    /// Offers `x` (values by model variable) as the incumbent.
    pub fn offer(&mut self, x: Vec<f64>) -> Offer {
        if !self.model.check_point(&x, self.check_tol).is_empty() {
            return Offer::Rejected;
        }
        let obj = self.objective.min_value(&x);
        if !obj.is_finite() {
            return Offer::Rejected;
        }
        if self.best.as_ref().is_some_and(|b| b.obj <= obj) {
            return Offer::NotBetter;
        }
        self.best = Some(Incumbent { x, obj });
        Offer::Improved
    }

    /// The incumbent, if any.
    pub fn best(&self) -> Option<&Incumbent> {
        self.best.as_ref()
    }

    /// Removes and returns the incumbent.
    pub fn take(&mut self) -> Option<Incumbent> {
        self.best.take()
    }

    /// True when there is an incumbent.
    pub fn is_some(&self) -> bool {
        self.best.is_some()
    }

    /// The incumbent's minimisation-form objective (`+∞` without one).
    pub fn ub(&self) -> f64 {
        self.best.as_ref().map_or(f64::INFINITY, |b| b.obj)
    }

    /// `v` (minimisation form) in the model's sense ([`modeling::restore_sense`]).
    pub fn to_model(&self, v: f64) -> f64 {
        modeling::restore_sense(v, self.objective.negated)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use modeling::LinExpr;

    #[test]
    fn offer_checks_then_keeps_only_strict_improvements() -> Result<(), modeling::ModelError> {
        let mut m = Model::new("inc");
        let x = m.continuous("x", 0.0, 20.0)?;
        m.maximize(LinExpr::from(x))?;
        let l = modeling::lower(&m)?;
        let mut s = Incumbents::new(&m, &l.objective, 1e-6);
        assert_eq!(s.ub(), f64::INFINITY);
        assert_eq!(s.offer(vec![30.0]), Offer::Rejected);
        assert_eq!(s.offer(vec![5.0]), Offer::Improved);
        assert_eq!(s.offer(vec![5.0]), Offer::NotBetter);
        assert_eq!(s.offer(vec![4.0]), Offer::NotBetter);
        assert_eq!(s.offer(vec![6.0]), Offer::Improved);
        assert_eq!(s.ub(), -6.0);
        assert_eq!(s.to_model(s.ub()), 6.0);
        assert!(Offer::NotBetter.feasible() && !Offer::NotBetter.improved());
        Ok(())
    }
}

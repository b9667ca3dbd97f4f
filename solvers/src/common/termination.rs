//! The gap and termination policy, in one place. Every engine ends with a status decided here
//! from its incumbent value `ub`, its proven bound `lb` (both minimisation form) and the gap
//! tolerances of [`Options`] ([`modeling::gap_closed`]: `|ub − lb| ≤ max(abs_gap, rel_gap ·
//! max(1, |ub|))`):
//!
//! | situation | status |
//! |---|---|
//! | gap closed, every bound from an exact solve | `Optimal` |
//! | gap closed, some bound from a reduced-accuracy solve | `AlmostOptimal` |
//! | gap closed only without the parts known to reduced accuracy (almost-infeasible nodes) | `AlmostOptimal` |
//! | a stalled loop with the gap within [`STALL_FACTOR`] × the tolerance | `AlmostOptimal` |
//! | a completed or stalled search with the gap open | `NumericalError` |
//! | a limit stopped the search | [`Limit::status`]: `TimeLimit`, `NodeLimit`, `IterationLimit` |
//!
//! A solver's own "optimal" claim (HiGHS) is re-checked with [`certified`]: with the gap open
//! under our definition it is `AlmostOptimal`.

use modeling::{gap_closed, gap_tolerance, Options, Status};

/// A stalled loop counts as `AlmostOptimal` while `ub − lb` is within this many gap tolerances
/// (outer approximation: the cut tolerance limits how far the gap closes).
pub(crate) const STALL_FACTOR: f64 = 100.0;

/// A limit that stopped a search early.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Limit {
    /// The wall-clock deadline.
    Time,
    /// `Options::node_limit` (branch-and-bound nodes).
    Nodes,
    /// `Options::iteration_limit` (outer-approximation master iterations).
    Iterations,
    /// `Options::interrupt`, raised.
    Interrupt,
}

impl Limit {
    /// The status a search stopped by this limit reports.
    pub fn status(self) -> Status {
        match self {
            Limit::Time => Status::TimeLimit,
            Limit::Nodes => Status::NodeLimit,
            Limit::Iterations => Status::IterationLimit,
            Limit::Interrupt => Status::Interrupted,
        }
    }
}

/// A completed search with incumbent `ub` and bound `lb`: `Optimal` (or `AlmostOptimal` when
/// not `exact`) with the gap closed; else, if `lb_certain` — the bound without the parts known
/// only to reduced accuracy — closes it, `AlmostOptimal`; else `NumericalError`.
pub(crate) fn complete(
    ub: f64,
    lb: f64,
    lb_certain: Option<f64>,
    exact: bool,
    options: &Options,
) -> Status {
    if gap_closed(ub, lb, options) {
        if exact {
            Status::Optimal
        } else {
            Status::AlmostOptimal
        }
    } else if lb_certain.is_some_and(|b| gap_closed(ub, b, options)) {
        Status::AlmostOptimal
    } else {
        Status::NumericalError
    }
}

/// A loop that can make no more progress (outer approximation: no violated cut, nothing new)
/// with incumbent `ub` and bound `lb`: `Optimal` only with the gap closed, `AlmostOptimal`
/// within [`STALL_FACTOR`] × the tolerance, else (or without finite values) `NumericalError`.
pub(crate) fn stalled(ub: f64, lb: f64, options: &Options) -> Status {
    if !ub.is_finite() || !lb.is_finite() {
        return Status::NumericalError;
    }
    if gap_closed(ub, lb, options) {
        return Status::Optimal;
    }
    if ub - lb <= STALL_FACTOR * gap_tolerance(ub, options) {
        Status::AlmostOptimal
    } else {
        Status::NumericalError
    }
}

/// A status `claimed` by a solver with its incumbent `ub` and bound `lb`: an `Optimal` claim
/// with the gap open under [`modeling::gap_closed`] becomes `AlmostOptimal`; anything else (or
/// no bound) is kept.
pub(crate) fn certified(claimed: Status, ub: f64, lb: Option<f64>, options: &Options) -> Status {
    match (claimed, lb) {
        (Status::Optimal, Some(lb)) if !gap_closed(ub, lb, options) => Status::AlmostOptimal,
        _ => claimed,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_policy() {
        let o = Options::default().rel_gap(1e-4).abs_gap(1e-6);
        // Tolerance at ub = 10: max(1e-6, 1e-4 · 10) = 1e-3.
        assert_eq!(
            complete(10.0, 10.0 - 0.9e-3, None, true, &o),
            Status::Optimal
        );
        assert_eq!(
            complete(10.0, 9.999, None, false, &o),
            Status::AlmostOptimal
        );
        assert_eq!(
            complete(10.0, 9.0, Some(10.0), true, &o),
            Status::AlmostOptimal
        );
        assert_eq!(
            complete(10.0, 9.0, Some(9.5), true, &o),
            Status::NumericalError
        );
        assert_eq!(stalled(10.0, 10.0 - 0.9e-3, &o), Status::Optimal);
        assert_eq!(stalled(10.0, 10.0 - 50e-3, &o), Status::AlmostOptimal);
        assert_eq!(stalled(10.0, 9.5, &o), Status::NumericalError);
        assert_eq!(stalled(10.0, f64::NEG_INFINITY, &o), Status::NumericalError);
        assert_eq!(
            certified(Status::Optimal, 10.0, Some(9.0), &o),
            Status::AlmostOptimal
        );
        assert_eq!(certified(Status::Optimal, 10.0, None, &o), Status::Optimal);
        assert_eq!(Limit::Iterations.status(), Status::IterationLimit);
    }
}

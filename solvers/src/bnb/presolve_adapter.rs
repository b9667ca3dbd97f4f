//! The one place where branch-and-bound calls [`crate::presolve`]: root presolve (bound
//! tightening, probing, big-M coefficient tightening, redundant rows) on the lowered model, and
//! one propagation round per node on the rows touching the branched column. Presolve keeps the
//! variable space, so a presolved point needs no mapping back; incumbents are still checked in
//! the original model.

use crate::presolve::propagator::Propagator;
use crate::presolve::{self, PresolveReport, PresolveSettings};
use modeling::Lowered;

/// The root presolve result.
pub(crate) enum RootPresolve {
    /// Presolve ran; `changed` says whether it tightened anything.
    Done {
        /// What it did.
        report: PresolveReport,
        /// True if bounds or rows changed.
        changed: bool,
    },
    /// Presolve proved the model infeasible.
    Infeasible(String),
}

/// Presolves `l` in place.
pub(crate) fn presolve_root(l: &mut Lowered, settings: &PresolveSettings) -> RootPresolve {
    match presolve::presolve(l, settings) {
        Ok(report) => {
            let changed = report.bounds_tightened
                + report.coefficients_tightened
                + report.binaries_fixed
                + report.rows_redundant
                + report.sides_dropped
                > 0;
            RootPresolve::Done { report, changed }
        }
        Err(e) => RootPresolve::Infeasible(e.to_string()),
    }
}

/// Node propagation over the linear rows of the (presolved) model.
pub(crate) struct NodePropagator {
    inner: Propagator,
    rounds: usize,
}

impl NodePropagator {
    /// A propagator for `l` running `rounds` rounds per node (`None` when `rounds` is 0 or the
    /// model has no rows).
    pub fn new(l: &Lowered, rounds: usize) -> Option<Self> {
        (rounds > 0 && !l.rows.is_empty()).then(|| NodePropagator {
            inner: Propagator::new(l),
            rounds,
        })
    }

    /// Tightens `lo`, `hi` from the rows touching `changed`; `Err` when the box is proven empty.
    pub fn propagate(&self, lo: &mut [f64], hi: &mut [f64], changed: &[usize]) -> Result<(), ()> {
        self.inner
            .propagate_rounds(lo, hi, changed, self.rounds)
            .map(|_| ())
            .map_err(|_| ())
    }
}

//! [`HighsRelaxations`]: continuous LP/QP relaxations on HiGHS for branch-and-bound.
//!
//! The relaxation of a lowered model without cones is `min cᵀx + ½xᵀQx + offset` over its rows
//! and the node's column bounds, integrality dropped. One HiGHS instance is built per worker and
//! kept: a node only changes column bounds ([`HighsModel::set_all_col_bounds`]) before the next
//! run, so HiGHS restarts dual simplex from the previous optimal basis (warm start). Simplex
//! answers are exact (`bound = objective`); a deadline ([`Relaxation::set_deadline`]) interrupts
//! a run through HiGHS's callback and gives `Failed`. A cutoff ([`Relaxation::set_cutoff`]) is
//! HiGHS's `objective_bound`: dual simplex stops once its exact dual objective passes it
//! (`CutOff`, bound = the cutoff); HiGHS's QP solver does not use it.

use super::ffi::HighsModel;
use super::options::configure;
use super::status::ModelStatus;
use crate::relaxation::{RelaxResult, RelaxStatus, Relaxation, RelaxationFactory};
use modeling::{Lowered, MilpForm, Options, ProblemClass, SolveError};

/// Builds HiGHS relaxations (LP and convex QP; no cones). `options` supplies threads, seed and
/// verbosity (gaps and node limits do not apply to continuous solves).
#[derive(Clone, Debug, Default)]
pub struct HighsRelaxations {
    /// Options applied to every instance.
    pub options: Options,
}

impl HighsRelaxations {
    /// Relaxations with default (single-thread, silent) options.
    pub fn new() -> Self {
        Self::default()
    }
}

impl RelaxationFactory for HighsRelaxations {
    fn name(&self) -> &str {
        "highs"
    }

    fn build(&self, lowered: &Lowered) -> Result<Box<dyn Relaxation>, SolveError> {
        if !lowered.cones.is_empty() {
            let integral = lowered.columns.iter().any(|c| c.kind.is_integral());
            return Err(SolveError::Unsupported {
                backend: "highs".into(),
                class: if integral {
                    ProblemClass::Misocp
                } else {
                    ProblemClass::Socp
                },
                hint: ": HiGHS relaxations have no cones; relax on Clarabel instead".into(),
            });
        }
        let form = MilpForm::from_lowered(lowered)?;
        let mut h = HighsModel::new()?;
        configure(&mut h, &self.options)?;
        h.pass_form(&form, false)?;
        Ok(Box::new(HighsRelaxation {
            h,
            cutoff: f64::INFINITY,
        }))
    }
}

/// One HiGHS instance holding the relaxation; re-solved with new column bounds.
struct HighsRelaxation {
    h: HighsModel,
    /// The cutoff of later solves (HiGHS's `objective_bound`).
    cutoff: f64,
}

impl HighsRelaxation {
    fn failed(message: String) -> RelaxResult {
        RelaxResult::failed(message, 0)
    }
}

impl Relaxation for HighsRelaxation {
    fn solve(&mut self, lo: &[f64], hi: &[f64]) -> RelaxResult {
        if let Err(e) = self.h.set_all_col_bounds(lo, hi) {
            return Self::failed(e.to_string());
        }
        if let Err(e) = self.h.set_objective_bound(self.cutoff) {
            return Self::failed(e.to_string());
        }
        let mut status = match self.h.run() {
            Ok(s) => s,
            Err(e) => return Self::failed(e.to_string()),
        };
        if status == ModelStatus::UnboundedOrInfeasible {
            // Without presolve, simplex tells the two apart.
            let rerun = self
                .h
                .set_string_option("presolve", "off")
                .and_then(|_| self.h.run());
            status = match rerun {
                Ok(s) => s,
                Err(e) => return Self::failed(e.to_string()),
            };
            if let Err(e) = self.h.set_string_option("presolve", "choose") {
                return Self::failed(e.to_string());
            }
        }
        let iterations = self.h.iteration_count();
        let mut out = match status {
            ModelStatus::Optimal => match self.h.primal_solution() {
                Ok((x, _)) => RelaxResult {
                    status: RelaxStatus::Optimal,
                    x,
                    objective: self.h.objective_value(),
                    bound: self.h.objective_value(),
                    almost: false,
                    iterations: 0,
                    reduced_costs: Vec::new(),
                },
                Err(e) => Self::failed(e.to_string()),
            },
            ModelStatus::ModelEmpty => RelaxResult {
                status: RelaxStatus::Optimal,
                x: Vec::new(),
                objective: self.h.objective_value(),
                bound: self.h.objective_value(),
                almost: false,
                iterations: 0,
                reduced_costs: Vec::new(),
            },
            ModelStatus::Infeasible => RelaxResult::infeasible(0),
            ModelStatus::Unbounded => RelaxResult {
                status: RelaxStatus::Unbounded,
                x: Vec::new(),
                objective: f64::NEG_INFINITY,
                bound: f64::NEG_INFINITY,
                almost: false,
                iterations: 0,
                reduced_costs: Vec::new(),
            },
            ModelStatus::ObjectiveBound => RelaxResult::cut_off(self.cutoff, 0),
            other => Self::failed(format!("HiGHS relaxation ended with status {other}")),
        };
        out.iterations = iterations;
        out
    }

    fn set_cutoff(&mut self, cutoff: f64) {
        self.cutoff = crate::relaxation::held_cutoff(cutoff);
    }

    fn set_deadline(&mut self, deadline: Option<std::time::Instant>) {
        // A failure to install the callback only loses the deadline, never the answer.
        let _ = self.h.set_deadline(deadline);
    }
}

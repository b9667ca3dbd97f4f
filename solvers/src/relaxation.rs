//! The interface between branch-and-bound and the continuous solver it runs on: a relaxation is
//! built once per worker from the lowered model and re-solved with changed column bounds (nodes
//! are bound changes, not model copies).
//!
//! Contract of a [`RelaxResult`]: `Infeasible` and `Unbounded` are *proofs* (the engine prunes
//! on them); a solver that only reached reduced accuracy says `AlmostInfeasible` /
//! `AlmostUnbounded` (never proofs: branch-and-bound keeps such a node's parent bound in its
//! global bound). `bound` is a valid lower bound of the node — the dual objective, which for a
//! reduced-accuracy solve may lie below the primal `objective` — and is what the engine prunes
//! and reports with. `CutOff` is a proof too, of a bound at or above the cutoff the engine set
//! ([`Relaxation::set_cutoff`]): the node cannot improve the incumbent.

use modeling::{Lowered, SolveError};

/// Outcome of one relaxation solve.
#[derive(Clone, Debug, PartialEq)]
pub enum RelaxStatus {
    /// Solved to optimality (or to the solver's reduced-accuracy optimum, see `almost`).
    Optimal,
    /// Proven infeasible.
    Infeasible,
    /// Proven unbounded (the relaxation of a bounded MIP never should be).
    Unbounded,
    /// Infeasible to reduced accuracy only (Clarabel's `AlmostPrimalInfeasible`): not a proof.
    AlmostInfeasible,
    /// Unbounded to reduced accuracy only (Clarabel's `AlmostDualInfeasible`): not a proof.
    AlmostUnbounded,
    /// The solve stopped once it proved the relaxation's value at or above the cutoff set by
    /// [`Relaxation::set_cutoff`]: a proof that the node cannot improve the incumbent. `bound`
    /// is the proven lower bound (≥ the cutoff); there is no point.
    CutOff,
    /// Numerical failure or anything else; the message says what.
    Failed(String),
}

/// The result of solving a relaxation.
#[derive(Clone, Debug, PartialEq)]
pub struct RelaxResult {
    /// Status.
    pub status: RelaxStatus,
    /// Primal point (one value per column) when `Optimal`.
    pub x: Vec<f64>,
    /// Objective of the **minimisation form** (`Lowered::objective`, offset included) at `x`.
    pub objective: f64,
    /// A valid lower bound of the relaxation in the same form: the dual objective (for an exact
    /// solve it equals `objective` up to the solver's tolerance; after a reduced-accuracy solve
    /// it can be lower). NaN without a point.
    pub bound: f64,
    /// True when the solver only reached reduced accuracy.
    pub almost: bool,
    /// Solver iterations.
    pub iterations: u64,
    /// Reduced costs `d` of the model columns that go with `bound` (empty: not known). For every
    /// point `x` of the node's box that is feasible for the relaxation, its objective is at
    /// least `bound + Σ_{d_j > 0} d_j·(x_j − lo_j) + Σ_{d_j < 0} d_j·(x_j − hi_j)`: the
    /// Lagrangian bound of an LP (or convex) relaxation's dual point. Branch-and-bound uses them
    /// to fix integer columns whose move off their bound would pass the cutoff (reduced-cost
    /// fixing).
    pub reduced_costs: Vec<f64>,
}

impl RelaxResult {
    /// A solve stopped at the cutoff: `CutOff` with the proven bound `bound` (also its
    /// `objective`), no point.
    pub fn cut_off(bound: f64, iterations: u64) -> Self {
        RelaxResult {
            status: RelaxStatus::CutOff,
            x: Vec::new(),
            objective: bound,
            bound,
            almost: false,
            iterations,
            reduced_costs: Vec::new(),
        }
    }

    /// A proof of infeasibility: `Infeasible`, no point, objective and bound `+∞`.
    pub fn infeasible(iterations: u64) -> Self {
        RelaxResult {
            status: RelaxStatus::Infeasible,
            x: Vec::new(),
            objective: f64::INFINITY,
            bound: f64::INFINITY,
            almost: false,
            iterations,
            reduced_costs: Vec::new(),
        }
    }

    /// A failed solve: `Failed(message)`, no point, NaN objective and bound.
    pub fn failed(message: String, iterations: u64) -> Self {
        RelaxResult {
            status: RelaxStatus::Failed(message),
            x: Vec::new(),
            objective: f64::NAN,
            bound: f64::NAN,
            almost: false,
            iterations,
            reduced_costs: Vec::new(),
        }
    }
}

/// A continuous relaxation that can be re-solved with new column bounds. `Send`, so that
/// branch-and-bound can solve strong-branching probes on several instances at once
/// (`Options::threads` > 1); one instance is never used from two threads at the same time.
pub trait Relaxation: Send {
    /// Solves the relaxation with column bounds `lo`, `hi` (one entry per column).
    fn solve(&mut self, lo: &[f64], hi: &[f64]) -> RelaxResult;
    /// Every later solve stops by `deadline` (`None`: no deadline); a solve stopped by it
    /// returns `Failed`. The default ignores the deadline (for solvers without a time limit).
    fn set_deadline(&mut self, deadline: Option<std::time::Instant>) {
        let _ = deadline;
    }
    /// Later solves may stop as soon as they prove the relaxation's value at or above `cutoff`
    /// (minimisation form; `+∞`: never) and return [`RelaxStatus::CutOff`]. A solve that ends
    /// first still answers as usual. The default ignores the cutoff.
    fn set_cutoff(&mut self, cutoff: f64) {
        let _ = cutoff;
    }
    /// Takes `lowered` — another model of the same structure: same columns and kinds, same
    /// rows, cones and objective sparsity; bounds, right-hand sides and coefficient values may
    /// differ — as the model of later solves, keeping what was built, and returns `true`; or
    /// returns `false` and changes nothing when the structure differs (then the caller builds a
    /// new relaxation). The default keeps nothing.
    fn reload(&mut self, lowered: &Lowered) -> bool {
        let _ = lowered;
        false
    }
}

/// The cutoff a relaxation holds for `cutoff` as given to [`Relaxation::set_cutoff`]: NaN,
/// which would compare false everywhere, means no cutoff (`+∞`).
pub(crate) fn held_cutoff(cutoff: f64) -> f64 {
    if cutoff.is_nan() {
        f64::INFINITY
    } else {
        cutoff
    }
}

/// Builds relaxations for a lowered model (one per worker).
pub trait RelaxationFactory {
    /// Name of the continuous solver (`clarabel`, `highs`).
    fn name(&self) -> &str;
    /// A relaxation of `lowered` (integrality dropped).
    fn build(&self, lowered: &Lowered) -> Result<Box<dyn Relaxation>, SolveError>;
}

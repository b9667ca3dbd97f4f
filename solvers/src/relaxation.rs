//! The interface between branch-and-bound and the continuous solver it runs on: a relaxation is
//! built once per worker from the lowered model and re-solved with changed column bounds (nodes
//! are bound changes, not model copies).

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
    /// Objective of the **minimisation form** (`Lowered::objective`, offset included).
    pub objective: f64,
    /// True when the solver only reached reduced accuracy.
    pub almost: bool,
    /// Solver iterations.
    pub iterations: u64,
}

/// A continuous relaxation that can be re-solved with new column bounds.
pub trait Relaxation {
    /// Solves the relaxation with column bounds `lo`, `hi` (one entry per column).
    fn solve(&mut self, lo: &[f64], hi: &[f64]) -> RelaxResult;
}

/// Builds relaxations for a lowered model (one per worker).
pub trait RelaxationFactory {
    /// Name of the continuous solver (`clarabel`, `highs`).
    fn name(&self) -> &str;
    /// A relaxation of `lowered` (integrality dropped).
    fn build(&self, lowered: &Lowered) -> Result<Box<dyn Relaxation>, SolveError>;
}

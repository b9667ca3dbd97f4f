//! The settings of [`OuterApproximation`](super::OuterApproximation) and its name.

use crate::presolve::PresolveSettings;
use modeling::SolveError;

/// Backend name.
pub const NAME: &str = "outer-approximation";

/// Settings of [`OuterApproximation`](super::OuterApproximation), the default documented on
/// each field and checked once by [`OaSettings::validate`] when a solve starts. Gaps, limits and verbosity come from
/// [`Options`](modeling::Options).
#[derive(Clone, Debug, PartialEq)]
pub struct OaSettings {
    /// Presolve before building the master ([`PresolveSettings::off`] disables it).
    pub presolve: PresolveSettings,
    /// Master iterations when `Options::iteration_limit` is not set. Default 500.
    pub iteration_limit: u64,
    /// A nonlinear term violated by more than this (relative) at the master point gets a cut
    /// (finite, ≥ 0). Default 1e-7.
    pub cut_tol: f64,
    /// Tolerance of [`Model::check`](modeling::Model::check) for incumbents (in
    /// `[1e-12, 1e-2]`). Default 1e-6.
    pub check_tol: f64,
    /// Linearise squares of one integer column with at most this many integer steps exactly by
    /// secants (0 = never). Default 64.
    pub max_secants: usize,
    /// Cones with at most this many entries get the axis cuts `±eᵢ ≤ t` up front. Default 8.
    pub axis_cut_dim: usize,
    /// Also solve the relaxation before presolve (for `Stats::root_bound`). Default true.
    pub root_bound_before_presolve: bool,
    /// Clarabel tolerance of the subproblems (in `[1e-12, 1e-3]`). Default 1e-9.
    pub subproblem_tol: f64,
    /// Keep HiGHS's MIP heuristics (RINS, RENS, root reduced cost, feasibility jump) on in the
    /// master. Default false: incumbents come from the subproblems, and on small masters these
    /// heuristics cost more than half of each solve.
    pub master_heuristics: bool,
}

impl Default for OaSettings {
    fn default() -> Self {
        OaSettings {
            presolve: PresolveSettings::default(),
            iteration_limit: 500,
            cut_tol: 1e-7,
            check_tol: 1e-6,
            max_secants: 64,
            axis_cut_dim: 8,
            root_bound_before_presolve: true,
            subproblem_tol: 1e-9,
            master_heuristics: false,
        }
    }
}

impl OaSettings {
    /// Checks the fields with a range (`cut_tol`, `check_tol`, `subproblem_tol`); the error
    /// names the field. Called once at the start of every solve.
    pub fn validate(&self) -> Result<(), SolveError> {
        let owner = "OaSettings";
        let t = self.cut_tol;
        let ok = t.is_finite() && t >= 0.0;
        SolveError::check_setting(ok, owner, "cut_tol", t, "a finite number ≥ 0")?;
        let t = self.check_tol;
        let ok = (1e-12..=1e-2).contains(&t);
        SolveError::check_setting(ok, owner, "check_tol", t, "in [1e-12, 1e-2]")?;
        let t = self.subproblem_tol;
        let ok = (1e-12..=1e-3).contains(&t);
        SolveError::check_setting(ok, owner, "subproblem_tol", t, "in [1e-12, 1e-3]")
    }
}

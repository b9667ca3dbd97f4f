//! The pieces of the Clarabel backend that [`Clarabel`](super::Clarabel) and the
//! branch-and-bound relaxations ([`ClarabelRelaxations`](super::ClarabelRelaxations)) share: the
//! name, the checks of the interior-point settings, Clarabel's settings, the status mapping (the
//! table in the module docs of `clarabel_backend`), and the problem data in Clarabel's types.

use clarabel::algebra::CscMatrix as ClCsc;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, SolverStatus, SupportedConeT,
};
use modeling::{ConeSpec, ConicForm, CscMatrix, SolveError, Status};

/// Backend name.
pub const NAME: &str = "clarabel";

/// The checks shared by [`Clarabel`](super::Clarabel) and
/// [`ClarabelRelaxations`](super::ClarabelRelaxations): `max_iter` ≥ 1, `tolerance`
/// in `[1e-12, 1e-3]`.
pub(crate) fn validate_ipm(owner: &str, max_iter: u32, tolerance: f64) -> Result<(), SolveError> {
    SolveError::check_setting(max_iter >= 1, owner, "max_iter", max_iter, "≥ 1")?;
    let ok = (1e-12..=1e-3).contains(&tolerance);
    SolveError::check_setting(ok, owner, "tolerance", tolerance, "in [1e-12, 1e-3]")
}

/// Clarabel settings: iteration limit, tolerance, verbosity, time limit (seconds), one thread and
/// QDLDL (deterministic); `updatable` = presolve off and structural zeros kept.
pub(crate) fn settings(
    max_iter: u32,
    tol: f64,
    verbose: bool,
    time_limit: Option<f64>,
    updatable: bool,
) -> Result<DefaultSettings<f64>, SolveError> {
    DefaultSettingsBuilder::default()
        .max_iter(max_iter)
        .tol_gap_abs(tol)
        .tol_gap_rel(tol)
        .tol_feas(tol)
        .verbose(verbose)
        .time_limit(time_limit.map_or(f64::INFINITY, |t| t.max(0.0)))
        .max_threads(1)
        .direct_solve_method("qdldl".to_string())
        .presolve_enable(!updatable)
        .input_sparse_dropzeros(false)
        .build()
        .map_err(|e| backend_error(format!("invalid settings: {e}")))
}

/// A `SolveError::Backend` from Clarabel.
pub(crate) fn backend_error(message: String) -> SolveError {
    SolveError::Backend {
        backend: NAME.to_string(),
        message,
    }
}

/// Maps every Clarabel status to a [`Status`] (see the module table). `AlmostSolved` is
/// `AlmostOptimal`, never `Optimal`; `AlmostPrimalInfeasible` is `AlmostInfeasible`, never
/// `Infeasible`.
pub(crate) fn map_status(s: SolverStatus) -> Status {
    match s {
        SolverStatus::Solved => Status::Optimal,
        SolverStatus::AlmostSolved => Status::AlmostOptimal,
        SolverStatus::PrimalInfeasible => Status::Infeasible,
        SolverStatus::AlmostPrimalInfeasible => Status::AlmostInfeasible,
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => Status::Unbounded,
        SolverStatus::MaxIterations => Status::IterationLimit,
        SolverStatus::MaxTime => Status::TimeLimit,
        SolverStatus::NumericalError | SolverStatus::InsufficientProgress => Status::NumericalError,
        SolverStatus::Unsolved | SolverStatus::CallbackTerminated => Status::Other,
    }
}

/// A [`modeling::CscMatrix`] as Clarabel's CSC matrix (same layout, zeros kept).
pub(crate) fn to_clarabel_csc(m: &CscMatrix) -> ClCsc<f64> {
    ClCsc::new(
        m.nrows,
        m.ncols,
        m.col_ptr.clone(),
        m.row_idx.clone(),
        m.values.clone(),
    )
}

/// The cones of a [`ConicForm`] as Clarabel cones.
pub(crate) fn to_clarabel_cones(cones: &[ConeSpec]) -> Vec<SupportedConeT<f64>> {
    cones
        .iter()
        .map(|c| match *c {
            ConeSpec::Zero(d) => SupportedConeT::ZeroConeT(d),
            ConeSpec::Nonnegative(d) => SupportedConeT::NonnegativeConeT(d),
            ConeSpec::SecondOrder(d) => SupportedConeT::SecondOrderConeT(d),
        })
        .collect()
}

/// Problem data in Clarabel's types.
pub(crate) struct ClarabelData {
    /// Upper-triangular `P`.
    pub p: ClCsc<f64>,
    /// Linear objective.
    pub q: Vec<f64>,
    /// Constraint matrix.
    pub a: ClCsc<f64>,
    /// Right-hand side.
    pub b: Vec<f64>,
    /// Cones in row order.
    pub cones: Vec<SupportedConeT<f64>>,
}

impl ClarabelData {
    /// Converts a conic form.
    pub fn from_form(form: &ConicForm) -> Self {
        ClarabelData {
            p: to_clarabel_csc(&form.p),
            q: form.q.clone(),
            a: to_clarabel_csc(&form.a),
            b: form.b.clone(),
            cones: to_clarabel_cones(&form.cones),
        }
    }

    /// A solver for this data (Clarabel validates the dimensions and returns an error instead of
    /// panicking on inconsistent data).
    pub fn solver(&self, settings: DefaultSettings<f64>) -> Result<DefaultSolver<f64>, SolveError> {
        DefaultSolver::new(&self.p, &self.q, &self.a, &self.b, &self.cones, settings)
            .map_err(|e| backend_error(format!("setup failed: {e}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_mapping_covers_every_status() {
        use SolverStatus::*;
        assert_eq!(map_status(Solved), Status::Optimal);
        assert_eq!(map_status(AlmostSolved), Status::AlmostOptimal);
        assert_ne!(map_status(AlmostSolved), Status::Optimal);
        assert_eq!(map_status(PrimalInfeasible), Status::Infeasible);
        assert_eq!(map_status(AlmostPrimalInfeasible), Status::AlmostInfeasible);
        assert_eq!(map_status(DualInfeasible), Status::Unbounded);
        assert_eq!(map_status(AlmostDualInfeasible), Status::Unbounded);
        assert_eq!(map_status(MaxIterations), Status::IterationLimit);
        assert_eq!(map_status(MaxTime), Status::TimeLimit);
        assert_eq!(map_status(NumericalError), Status::NumericalError);
        assert_eq!(map_status(InsufficientProgress), Status::NumericalError);
        assert_eq!(map_status(Unsolved), Status::Other);
        assert_eq!(map_status(CallbackTerminated), Status::Other);
    }
}

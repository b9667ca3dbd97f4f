//! [`Clarabel`]: the interior-point conic solver Clarabel 0.11 as a backend for LP, QP and SOCP.
//!
//! The model is lowered with [`ConicForm::from_model`] to Clarabel's standard form
//!
//! ```text
//! minimise   ½ xᵀPx + qᵀx + offset
//! subject to A x + s = b,   s ∈ K = {0}^{n_eq} × ℝ₊^{n_ineq} × SOC(d₁) × …
//! ```
//!
//! (`P` upper triangular; variable bounds are rows of `A`), handed to `DefaultSolver`, and the
//! answer is mapped back: values by variable index, the objective in the model's sense
//! (`ConicForm::negated` restores the sign of a maximisation, the offset is included).
//!
//! Status mapping (every `SolverStatus`):
//!
//! | Clarabel | [`Status`] |
//! |---|---|
//! | `Solved` | `Optimal` |
//! | `AlmostSolved` | `AlmostOptimal` (never `Optimal`) |
//! | `PrimalInfeasible` | `Infeasible` |
//! | `AlmostPrimalInfeasible` | `AlmostInfeasible` (never `Infeasible`: not certified) |
//! | `DualInfeasible`, `AlmostDualInfeasible` | `Unbounded` |
//! | `MaxIterations` | `IterationLimit` |
//! | `MaxTime` | `TimeLimit` |
//! | `NumericalError`, `InsufficientProgress` | `NumericalError` |
//! | `Unsolved`, `CallbackTerminated` | `Other` |
//!
//! Only `Optimal` and `AlmostOptimal` carry a point: the iterate at a limit is not feasible.
//! Integer variables are refused with [`SolveError::Unsupported`] (naming `BranchAndBound` and
//! `OuterApproximation`) unless [`Options::relax_integrality`] asks for the continuous relaxation.
//! Deterministic: one thread, the QDLDL factorisation, no randomness.
//!
//! [`ClarabelRelaxations`] (in `relaxation.rs`, beside the backend as
//! [`HighsRelaxations`](crate::highs::HighsRelaxations) is beside HiGHS) builds the
//! branch-and-bound relaxations on Clarabel, updated in place between nodes.

pub(crate) mod relaxation;
mod translate;

pub use relaxation::{ClarabelRelaxation, ClarabelRelaxations};
pub use translate::NAME;

use clarabel::solver::{DefaultSettings, IPSolver};
use modeling::{
    Capabilities, ConicForm, Model, Options, Solution, SolveError, Solver, Stats, Status,
};
use std::time::Instant;
use translate::{map_status, settings, validate_ipm, ClarabelData};

/// The Clarabel interior-point solver (LP, QP, SOCP), presolve on for one-shot solves. The
/// default is documented on each field; [`Clarabel::validate`] checks them once per solve.
#[derive(Clone, Debug, PartialEq)]
pub struct Clarabel {
    /// Interior-point iteration limit (≥ 1; `MaxIterations` maps to
    /// [`Status::IterationLimit`]). Default `200`.
    pub max_iter: u32,
    /// Gap and feasibility tolerance (Clarabel's `tol_gap_abs`, `tol_gap_rel`, `tol_feas`; in
    /// `[1e-12, 1e-3]`). Default `1e-8`.
    pub tolerance: f64,
}

impl Default for Clarabel {
    fn default() -> Self {
        Clarabel {
            max_iter: 200,
            tolerance: 1e-8,
        }
    }
}

impl Clarabel {
    /// The backend with default settings.
    pub fn new() -> Self {
        Self::default()
    }

    /// Checks `max_iter` (≥ 1) and `tolerance` (in `[1e-12, 1e-3]`); the error names the field.
    pub fn validate(&self) -> Result<(), SolveError> {
        validate_ipm("Clarabel", self.max_iter, self.tolerance)
    }

    /// Sets the iteration limit.
    pub fn max_iter(mut self, n: u32) -> Self {
        self.max_iter = n.max(1);
        self
    }

    /// Sets the gap and feasibility tolerance (clamped to `[1e-12, 1e-3]`).
    pub fn tolerance(mut self, tol: f64) -> Self {
        self.tolerance = if tol.is_finite() {
            tol.clamp(1e-12, 1e-3)
        } else {
            1e-8
        };
        self
    }

    /// Solves an already lowered conic form (integrality in `form` is ignored: this is the
    /// continuous problem); values are by column of the form. Used by [`Solver::solve`] and
    /// available to engines that build their own conic subproblems.
    pub fn solve_conic_form(
        &self,
        form: &ConicForm,
        options: &Options,
    ) -> Result<Solution, SolveError> {
        let start = Instant::now();
        let settings = self.settings(options, false)?;
        let data = ClarabelData::from_form(form);
        let mut solver = data.solver(settings)?;
        solver.solve();
        let sol = &solver.solution;
        let status = map_status(sol.status);
        let mut out = if matches!(status, Status::Optimal | Status::AlmostOptimal) {
            let x = sol.x.clone();
            let obj = modeling::restore_sense(form.min_objective(&x), form.negated);
            Solution {
                status,
                values: x,
                objective: obj,
                best_bound: obj,
                stats: Stats::default(),
                backend: NAME.to_string(),
            }
        } else {
            Solution::without_point(status, NAME)
        };
        out.stats.solver_iterations = u64::from(sol.iterations);
        out.stats.relaxations = 1;
        out.stats.seconds = start.elapsed().as_secs_f64();
        Ok(out)
    }

    /// Clarabel settings for one solve. `updatable` turns presolve off and keeps structural zeros
    /// so the problem data can be changed in place (`update_b`, `update_A`, …).
    pub(crate) fn settings(
        &self,
        options: &Options,
        updatable: bool,
    ) -> Result<DefaultSettings<f64>, SolveError> {
        options.validate()?;
        self.validate()?;
        settings(
            self.max_iter,
            self.tolerance,
            options.verbose,
            options.time_limit.map(|d| d.as_secs_f64()),
            updatable,
        )
    }
}

impl Solver for Clarabel {
    fn name(&self) -> &str {
        NAME
    }

    fn capabilities(&self) -> Capabilities {
        crate::common::catalogue::CLARABEL.capabilities()
    }

    fn solve(&self, model: &Model, options: &Options) -> Result<Solution, SolveError> {
        crate::common::support::unsupported(self, model.class(), options.relax_integrality)?;
        let start = Instant::now();
        let form = ConicForm::from_model(model)?;
        let mut sol = if form.num_cols() == 0 {
            // Nothing to optimise: the constant objective if the (constant) rows hold.
            let feasible = model.check_point(&[], 1e-9).is_empty();
            if feasible {
                let obj = modeling::restore_sense(form.offset, form.negated);
                Solution {
                    status: Status::Optimal,
                    values: Vec::new(),
                    objective: obj,
                    best_bound: obj,
                    stats: Stats::default(),
                    backend: NAME.to_string(),
                }
            } else {
                Solution::without_point(Status::Infeasible, NAME)
            }
        } else {
            self.solve_conic_form(&form, options)?
        };
        sol.stats.seconds = start.elapsed().as_secs_f64();
        Ok(sol)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use modeling::{square, Cone, LinExpr, ModelError};

    fn solve(m: &Model) -> Solution {
        Clarabel::new()
            .solve(m, &Options::default())
            .expect("clarabel runs")
    }

    fn assert_checked(m: &Model, s: &Solution) {
        let v = m.check(s, 1e-6);
        assert!(v.is_empty(), "violations: {v:?}");
    }

    #[test]
    fn lp_known_optimum() -> Result<(), ModelError> {
        // max 3x + 2y s.t. x + y ≤ 4, x + 3y ≤ 6, x ≤ 3 → x = 3, y = 1, obj 11.
        let mut m = Model::new("lp");
        let x = m.continuous("x", 0.0, 3.0)?;
        let y = m.continuous("y", 0.0, f64::INFINITY)?;
        m.add_constraint("c1", (x + y).leq(4.0))?;
        m.add_constraint("c2", (x + 3.0 * y).leq(6.0))?;
        m.maximize(3.0 * x + 2.0 * y + 1.0)?;
        let s = solve(&m);
        assert_eq!(s.status, Status::Optimal);
        assert!((s.objective - 12.0).abs() < 1e-6, "{}", s.objective);
        assert!((s.value(x) - 3.0).abs() < 1e-6 && (s.value(y) - 1.0).abs() < 1e-6);
        assert_checked(&m, &s);
        assert_eq!(s.backend, "clarabel");
        assert!(s.stats.solver_iterations > 0);
        Ok(())
    }

    #[test]
    fn equality_and_range_rows() -> Result<(), ModelError> {
        // min x − y s.t. x + y = 2, 0.5 ≤ x − 2y ≤ 1, x ∈ [0, 5], y free.
        let mut m = Model::new("eq");
        let x = m.continuous("x", 0.0, 5.0)?;
        let y = m.continuous("y", f64::NEG_INFINITY, f64::INFINITY)?;
        m.add_constraint("sum", (x + y).equals(2.0))?;
        m.add_constraint("rng", (x - 2.0 * y).in_range(0.5, 1.0))?;
        m.minimize(x - y)?;
        let s = solve(&m);
        // y = 2 − x, x − 2(2 − x) = 3x − 4 ∈ [0.5, 1] → x ∈ [1.5, 5/3]; min x − y = 2x − 2 at x = 1.5.
        assert_eq!(s.status, Status::Optimal);
        assert!((s.objective - 1.0).abs() < 1e-6, "{}", s.objective);
        assert_checked(&m, &s);
        Ok(())
    }

    #[test]
    fn fixed_variable_degenerate() -> Result<(), ModelError> {
        let mut m = Model::new("fixed");
        let x = m.continuous("x", 2.0, 2.0)?;
        let y = m.continuous("y", 0.0, 10.0)?;
        m.add_constraint("c", (x + y).geq(3.5))?;
        m.minimize(x + 2.0 * y)?;
        let s = solve(&m);
        assert_eq!(s.status, Status::Optimal);
        assert!((s.objective - 5.0).abs() < 1e-6);
        assert_checked(&m, &s);
        Ok(())
    }

    #[test]
    fn qp_known_optimum() -> Result<(), ModelError> {
        // min (x − 1)² + (y − 2)² s.t. x + y ≤ 1 → projection of (1, 2): (0, 1), value 2.
        let mut m = Model::new("qp");
        let x = m.continuous("x", f64::NEG_INFINITY, f64::INFINITY)?;
        let y = m.continuous("y", f64::NEG_INFINITY, f64::INFINITY)?;
        m.add_constraint("c", (x + y).leq(1.0))?;
        m.minimize(square(x - 1.0) + square(y - 2.0))?;
        let s = solve(&m);
        assert_eq!(s.status, Status::Optimal);
        assert!((s.objective - 2.0).abs() < 1e-6, "{}", s.objective);
        assert!((s.value(x)).abs() < 1e-5 && (s.value(y) - 1.0).abs() < 1e-5);
        assert_checked(&m, &s);
        Ok(())
    }

    #[test]
    fn concave_maximisation_qp() -> Result<(), ModelError> {
        // max −x² + 4x, x ≤ 1 → x = 1, value 3.
        let mut m = Model::new("maxqp");
        let x = m.continuous("x", f64::NEG_INFINITY, 1.0)?;
        m.maximize(4.0 * x - square(x))?;
        let s = solve(&m);
        assert_eq!(s.status, Status::Optimal);
        assert!((s.objective - 3.0).abs() < 1e-6, "{}", s.objective);
        assert_checked(&m, &s);
        Ok(())
    }

    #[test]
    fn socp_disc() -> Result<(), ModelError> {
        // min x + y s.t. ‖(x, y)‖ ≤ 1 → −√2.
        let mut m = Model::new("disc");
        let x = m.continuous("x", f64::NEG_INFINITY, f64::INFINITY)?;
        let y = m.continuous("y", f64::NEG_INFINITY, f64::INFINITY)?;
        m.add_soc("disc", LinExpr::constant(1.0), vec![x.into(), y.into()])?;
        m.minimize(x + y)?;
        let s = solve(&m);
        assert_eq!(s.status, Status::Optimal);
        assert!((s.objective + 2f64.sqrt()).abs() < 1e-6, "{}", s.objective);
        assert_checked(&m, &s);
        Ok(())
    }

    #[test]
    fn rotated_cone() -> Result<(), ModelError> {
        // min u + v s.t. 2uv ≥ x², x = 2 → u = v = √2, value 2√2.
        let mut m = Model::new("rsoc");
        let u = m.continuous("u", 0.0, f64::INFINITY)?;
        let v = m.continuous("v", 0.0, f64::INFINITY)?;
        let x = m.continuous("x", 2.0, 2.0)?;
        m.add_cone("rot", Cone::rotated_soc(u, v, vec![x.into()]))?;
        m.minimize(u + v)?;
        let s = solve(&m);
        assert_eq!(s.status, Status::Optimal);
        assert!(
            (s.objective - 2.0 * 2f64.sqrt()).abs() < 1e-6,
            "{}",
            s.objective
        );
        assert_checked(&m, &s);
        Ok(())
    }

    #[test]
    fn socp_maximisation_with_quadratic_term() -> Result<(), ModelError> {
        // max x s.t. ‖(x, y)‖ ≤ 2, y ≥ 1 → x = √3.
        let mut m = Model::new("maxsoc");
        let x = m.continuous("x", f64::NEG_INFINITY, f64::INFINITY)?;
        let y = m.continuous("y", 1.0, f64::INFINITY)?;
        m.add_soc("ball", LinExpr::constant(2.0), vec![x.into(), y.into()])?;
        m.maximize(x)?;
        let s = solve(&m);
        assert_eq!(s.status, Status::Optimal);
        assert!((s.objective - 3f64.sqrt()).abs() < 1e-6, "{}", s.objective);
        assert_checked(&m, &s);
        Ok(())
    }

    #[test]
    fn infeasible_lp() -> Result<(), ModelError> {
        let mut m = Model::new("inf");
        let x = m.continuous("x", 0.0, 1.0)?;
        let y = m.continuous("y", 0.0, 1.0)?;
        m.add_constraint("c", (x + y).geq(3.0))?;
        m.minimize(x)?;
        let s = solve(&m);
        assert_eq!(s.status, Status::Infeasible);
        assert!(!s.has_point());
        Ok(())
    }

    #[test]
    fn infeasible_socp() -> Result<(), ModelError> {
        let mut m = Model::new("infsoc");
        let x = m.continuous("x", 2.0, 3.0)?;
        m.add_soc("c", LinExpr::constant(1.0), vec![x.into()])?;
        m.minimize(x)?;
        assert_eq!(solve(&m).status, Status::Infeasible);
        Ok(())
    }

    #[test]
    fn unbounded_lp() -> Result<(), ModelError> {
        let mut m = Model::new("unb");
        let x = m.continuous("x", 0.0, f64::INFINITY)?;
        let y = m.continuous("y", 0.0, f64::INFINITY)?;
        m.add_constraint("c", (x - y).leq(1.0))?;
        m.maximize(x + y)?;
        let s = solve(&m);
        assert_eq!(s.status, Status::Unbounded);
        assert!(!s.has_point());
        Ok(())
    }

    #[test]
    fn integers_refused_unless_relaxed() -> Result<(), ModelError> {
        let mut m = Model::new("int");
        let x = m.integer("x", 0.0, 10.0)?;
        m.add_constraint("c", (2.0 * x).leq(7.0))?;
        m.maximize(x)?;
        match Clarabel::new().solve(&m, &Options::default()) {
            Err(SolveError::Unsupported { class, hint, .. }) => {
                assert_eq!(class, modeling::ProblemClass::Milp);
                assert!(hint.contains("BranchAndBound") && hint.contains("OuterApproximation"));
            }
            other => panic!("expected Unsupported, got {other:?}"),
        }
        let s = Clarabel::new()
            .solve(&m, &Options::default().relax_integrality(true))
            .expect("relaxation solves");
        assert_eq!(s.status, Status::Optimal);
        assert!((s.objective - 3.5).abs() < 1e-6);
        Ok(())
    }

    #[test]
    fn iteration_limit_maps_to_iteration_limit() -> Result<(), ModelError> {
        let mut m = Model::new("lim");
        let x = m.continuous("x", f64::NEG_INFINITY, f64::INFINITY)?;
        let y = m.continuous("y", f64::NEG_INFINITY, f64::INFINITY)?;
        m.add_soc("disc", LinExpr::constant(1.0), vec![x.into(), y.into()])?;
        m.minimize(x + y)?;
        let s = Clarabel::new()
            .max_iter(1)
            .solve(&m, &Options::default())
            .expect("runs");
        assert_eq!(s.status, Status::IterationLimit);
        assert!(!s.has_point());
        Ok(())
    }

    #[test]
    fn no_variables() -> Result<(), ModelError> {
        let mut m = Model::new("empty");
        m.minimize(LinExpr::constant(4.0))?;
        let s = solve(&m);
        assert_eq!(s.status, Status::Optimal);
        assert_eq!(s.objective, 4.0);
        Ok(())
    }

    #[test]
    fn unconstrained_qp() -> Result<(), ModelError> {
        let mut m = Model::new("free");
        let x = m.continuous("x", f64::NEG_INFINITY, f64::INFINITY)?;
        m.minimize(square(x - 3.0) + 1.0)?;
        let s = solve(&m);
        assert_eq!(s.status, Status::Optimal);
        assert!((s.value(x) - 3.0).abs() < 1e-6 && (s.objective - 1.0).abs() < 1e-6);
        Ok(())
    }
}

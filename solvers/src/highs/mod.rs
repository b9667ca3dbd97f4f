//! The [`Highs`] backend: LP, MILP and convex QP through HiGHS 1.16 (bundled by `highs-sys`).
//!
//! A model is lowered with [`MilpForm::from_model`] to
//!
//! ```text
//! minimise   cᵀx + ½ xᵀQx + offset
//! subject to row_lo ≤ A x ≤ row_hi,   col_lo ≤ x ≤ col_hi,   x_j ∈ ℤ (j integer)
//! ```
//!
//! (a maximised model arrives negated; the sign is restored in [`Solution::objective`] and
//! [`Solution::best_bound`]) and handed to HiGHS column-wise with the Hessian's lower triangle,
//! HiGHS's `½xᵀQx` convention, and the model's real row and column names. HiGHS runs dual simplex
//! or interior point for LPs, its active-set solver for QPs, and branch-and-cut for MILPs.
//!
//! HiGHS 1.16 refuses a quadratic objective together with integers ("Cannot solve MIQP problems
//! with HiGHS") and has no cones: such models get [`SolveError::Unsupported`] naming
//! `BranchAndBound` and `OuterApproximation` (and `Clarabel` for continuous cones) — unless
//! [`Options::relax_integrality`] asks for the continuous relaxation, which for an MIQP is a QP
//! HiGHS solves.
//!
//! Options: `threads` (default 1) with `parallel = off` for one thread, `random_seed` from
//! [`Options::seed`], `time_limit`, `mip_rel_gap`, `mip_abs_gap`, `mip_max_nodes` from the node
//! limit, `output_flag` from `verbose`. Statistics: wall-clock seconds, MIP nodes, simplex + IPM +
//! QP iterations. The time limit is also a deadline on our clock ([`HighsModel::set_deadline`],
//! the `kHighsCallbackMipInterrupt` family of callbacks): an interrupted run is
//! [`Status::TimeLimit`] with its incumbent. A MIP that HiGHS calls optimal is reported
//! `Optimal` only if [`modeling::gap_closed`] agrees for its objective and dual bound (HiGHS
//! measures its relative gap against `|ub|`, which is stricter for `|ub| < 1`, so this normally
//! holds); otherwise `AlmostOptimal`. Status mapping: see [`ModelStatus`]; when HiGHS answers
//! `kUnboundedOrInfeasible`, a feasibility run (zero objective) tells the two apart: a feasible
//! model whose objective is unbounded or infeasible is unbounded.
//!
//! Submodules: `ffi` holds [`HighsModel`], the safe wrapper over the C API (the only `unsafe` of
//! the crate), public so other engines (outer approximation's MILP master, branch-and-bound
//! relaxations via [`HighsRelaxations`]) can add rows, change bounds and warm-start re-solves;
//! `status` maps HiGHS statuses.

pub(crate) mod ffi;
pub(crate) mod options;
mod relaxation;
pub(crate) mod status;

pub use ffi::{CallStatus, HighsError, HighsModel, NewCol, NewRow};
pub use relaxation::HighsRelaxations;
pub use status::ModelStatus;

use crate::common::{support, termination};
use modeling::{
    Capabilities, MilpForm, Model, Options, ProblemClass, Solution, SolveError, Solver, Stats,
    Status, UniqueNames,
};
use std::path::Path;
use std::time::Instant;

/// Backend name used in solutions and errors.
const NAME: &str = "highs";

/// The HiGHS backend (LP, MILP, convex QP). Stateless: every solve creates its own HiGHS
/// instance, so one `Highs` may serve many threads.
///
/// ```
/// use modeling::{Model, Options, Solver, Status};
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let mut m = Model::new("knap");
/// let x = m.integer("x", 0.0, 10.0)?;
/// let y = m.integer("y", 0.0, 10.0)?;
/// m.add_constraint("w", (6.0 * x + 4.0 * y).leq(24.0))?;
/// m.add_constraint("v", (x + 2.0 * y).leq(6.0))?;
/// m.maximize(5.0 * x + 4.0 * y)?;
/// let s = solvers::Highs.solve(&m, &Options::default())?;
/// assert_eq!(s.status, Status::Optimal);
/// assert!((s.objective - 20.0).abs() < 1e-6);
/// # Ok(()) }
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Highs;

impl Highs {
    /// The backend (same as the unit value `Highs`).
    pub fn new() -> Self {
        Highs
    }

    /// Applies `options` to a HiGHS instance: `output_flag`, `threads`, `parallel`,
    /// `random_seed`, `time_limit`, `mip_rel_gap`, `mip_abs_gap`, `mip_max_nodes`.
    pub fn configure(h: &mut HighsModel, options: &Options) -> Result<(), HighsError> {
        options::configure(h, options)
    }

    /// Writes `model` through HiGHS's own writers; the extension picks the format (`.mps` free
    /// MPS, `.lp` CPLEX LP). Column and row names are the model's; a maximised model is written
    /// as a maximisation. Fails for models with cones (no linear form).
    ///
    /// LP files cannot carry every character of a structured name (HiGHS would then replace
    /// *all* names by `c0, c1, …`), so for `.lp` files `[` and `]` become `(` and `)` and any
    /// other character HiGHS's LP format forbids becomes `_` (`T[3,2]` → `T(3,2)`,
    /// `cap#bigM-upper` → `cap#bigM_upper`), with `~k` appended if that makes two names equal.
    /// MPS files carry the names verbatim.
    pub fn write_model(model: &Model, path: impl AsRef<Path>) -> Result<(), SolveError> {
        let path = path.as_ref();
        let mut form = MilpForm::from_model(model)?;
        let is_lp = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("lp"));
        if is_lp {
            form.col_names = lp_file_names(&form.col_names);
            form.row_names = lp_file_names(&form.row_names);
        }
        let mut h = HighsModel::new()?;
        h.pass_form_with_sense(&form, true, true)?;
        h.write_model(path)?;
        Ok(())
    }

    /// Reads a model file with HiGHS's readers (`.mps`, `.lp`) and solves it under `options`.
    /// The solution's values follow the file's column order; its objective and bound are in the
    /// file's own sense (a file written by `modeling::format::mps::write_mps` for a maximised
    /// model minimises the negated objective). Unlike [`Solver::solve`], a
    /// `kUnboundedOrInfeasible` answer is reported as [`Status::InfeasibleOrUnbounded`] as is.
    pub fn read_and_solve_file(
        path: impl AsRef<Path>,
        options: &Options,
    ) -> Result<Solution, SolveError> {
        let start = Instant::now();
        let mut h = HighsModel::new()?;
        Highs::configure(&mut h, options)?;
        h.read_model(path.as_ref())?;
        let mut integral = false;
        for j in 0..h.num_cols() {
            integral |= h.is_integer(j)?;
        }
        let deadline = options.time_limit.and_then(|t| start.checked_add(t));
        h.set_deadline(deadline)?;
        h.set_interrupt(options.interrupt.clone())?;
        let status = interrupted_is_time_limit(h.run()?, deadline);
        if status == ModelStatus::UnboundedOrInfeasible {
            return Ok(finish(
                Solution::without_point(Status::InfeasibleOrUnbounded, NAME),
                start,
            ));
        }
        extract(&h, status, false, integral, options, start).map(|s| flagged(s, status, options))
    }
}

/// Characters HiGHS accepts in LP-file names (`kLegalLpFileColRowNameChar` of HiGHS 1.16).
const LP_NAME_CHARS: &str =
    "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789.!\"#$%&(),;?@_{}~";

/// Names made legal for HiGHS's LP format, kept unique (`modeling::UniqueNames` with `~`).
fn lp_file_names(names: &[String]) -> Vec<String> {
    let legal = names.iter().map(|n| {
        n.chars()
            .map(|c| match c {
                '[' => '(',
                ']' => ')',
                c if LP_NAME_CHARS.contains(c) => c,
                _ => '_',
            })
            .collect::<String>()
    });
    UniqueNames::all("~", legal)
}

fn finish(mut s: Solution, start: Instant) -> Solution {
    s.stats.seconds = start.elapsed().as_secs_f64();
    s
}

/// A run interrupted by our deadline callback after the deadline is a time limit.
fn interrupted_is_time_limit(status: ModelStatus, deadline: Option<Instant>) -> ModelStatus {
    match (status, deadline) {
        (ModelStatus::Interrupt, Some(d)) if Instant::now() >= d => ModelStatus::TimeLimit,
        _ => status,
    }
}

/// A run our callback interrupted because the caller's flag was raised is `Interrupted`.
fn flagged(mut sol: Solution, status: ModelStatus, options: &Options) -> Solution {
    if status == ModelStatus::Interrupt && options.interrupted() {
        sol.status = Status::Interrupted;
    }
    sol
}

/// Reads status, point, objective, bound and statistics of the last run of `h`.
fn extract(
    h: &HighsModel,
    status: ModelStatus,
    negated: bool,
    integral: bool,
    options: &Options,
    start: Instant,
) -> Result<Solution, SolveError> {
    let mut st = status.to_status().map_err(|message| SolveError::Backend {
        backend: NAME.into(),
        message,
    })?;
    if integral && st == Status::Optimal && h.has_feasible_point() {
        let lb = h.mip_dual_bound().filter(|b| !b.is_nan());
        st = termination::certified(st, h.objective_value(), lb, options);
    }
    let mut sol = Solution::without_point(st, NAME);
    let may_have_point = matches!(
        st,
        Status::Optimal
            | Status::AlmostOptimal
            | Status::TimeLimit
            | Status::NodeLimit
            | Status::IterationLimit
            | Status::Other
    );
    if may_have_point && h.has_feasible_point() {
        let (x, _) = h.primal_solution()?;
        sol.values = x;
        sol.objective = modeling::restore_sense(h.objective_value(), negated);
    } else if st == Status::Optimal && h.num_cols() > 0 {
        return Err(SolveError::Backend {
            backend: NAME.into(),
            message: format!("status {status} without a feasible primal point"),
        });
    }
    if integral {
        if sol.has_point() {
            if let Some(b) = h.mip_dual_bound().filter(|b| b.is_finite()) {
                sol.best_bound = modeling::restore_sense(b, negated);
            }
        }
    } else if st == Status::Optimal {
        sol.best_bound = sol.objective;
    }
    sol.stats = Stats {
        nodes: if integral { h.mip_node_count() } else { 0 },
        solver_iterations: h.iteration_count(),
        ..Stats::default()
    };
    Ok(finish(sol, start))
}

/// A model without columns: its rows are constants, feasible iff every range holds 0.
fn solve_without_columns(form: &MilpForm, start: Instant) -> Solution {
    let feasible = form
        .row_lo
        .iter()
        .zip(&form.row_hi)
        .all(|(&lo, &hi)| lo <= 1e-9 && hi >= -1e-9);
    let mut s = if feasible {
        let v = form.model_objective(&[]);
        Solution {
            status: Status::Optimal,
            values: Vec::new(),
            objective: v,
            best_bound: v,
            stats: Stats::default(),
            backend: NAME.into(),
        }
    } else {
        Solution::without_point(Status::Infeasible, NAME)
    };
    s.stats.seconds = start.elapsed().as_secs_f64();
    s
}

/// Tells infeasible from unbounded by solving the feasibility problem (objective zero).
fn disambiguate(
    form: &MilpForm,
    integral: bool,
    options: &Options,
    deadline: Option<Instant>,
) -> Result<Status, SolveError> {
    let mut feas = form.clone();
    feas.c.iter_mut().for_each(|c| *c = 0.0);
    feas.q.clear();
    feas.offset = 0.0;
    let mut h = HighsModel::new()?;
    Highs::configure(&mut h, options)?;
    if let Some(d) = deadline {
        // The remaining time only (HiGHS's own `time_limit` counts from this run's start).
        let left = d.saturating_duration_since(Instant::now()).as_secs_f64();
        h.set_double_option("time_limit", left)?;
    }
    h.set_deadline(deadline)?;
    h.pass_form(&feas, integral)?;
    Ok(match h.run()? {
        ModelStatus::Optimal => Status::Unbounded,
        ModelStatus::Infeasible => Status::Infeasible,
        _ => Status::InfeasibleOrUnbounded,
    })
}

impl Solver for Highs {
    fn name(&self) -> &str {
        NAME
    }

    fn capabilities(&self) -> Capabilities {
        crate::common::catalogue::HIGHS.capabilities()
    }

    fn solve(&self, model: &Model, options: &Options) -> Result<Solution, SolveError> {
        support::unsupported(self, model.class(), options.relax_integrality)?;
        self.solve_form(&MilpForm::from_model(model)?, options)
    }
}

impl Highs {
    /// Solves an already lowered form (values by column; objective and bound in the model's
    /// sense, i.e. with [`MilpForm::negated`] undone). Useful for engines that build or modify
    /// a `MilpForm` themselves (an outer-approximation master, a presolved copy). A form with
    /// integers and a Hessian is refused as an MIQP unless `options.relax_integrality`.
    pub fn solve_form(&self, form: &MilpForm, options: &Options) -> Result<Solution, SolveError> {
        options.validate()?;
        let start = Instant::now();
        if form.has_integers() && form.is_quadratic() && !options.relax_integrality {
            support::unsupported(self, ProblemClass::Miqp, false)?;
        }
        if form.num_cols() == 0 {
            return Ok(solve_without_columns(form, start));
        }
        let integral = form.has_integers() && !options.relax_integrality;
        let mut h = HighsModel::new()?;
        Highs::configure(&mut h, options)?;
        let deadline = options.time_limit.and_then(|t| start.checked_add(t));
        h.set_deadline(deadline)?;
        h.set_interrupt(options.interrupt.clone())?;
        h.pass_form(form, integral)?;
        let status = interrupted_is_time_limit(h.run()?, deadline);
        if status == ModelStatus::UnboundedOrInfeasible {
            let st = disambiguate(form, integral, options, deadline)?;
            let mut s = Solution::without_point(st, NAME);
            s.stats.nodes = if integral { h.mip_node_count() } else { 0 };
            s.stats.solver_iterations = h.iteration_count();
            return Ok(finish(s, start));
        }
        extract(&h, status, form.negated, integral, options, start)
            .map(|s| flagged(s, status, options))
    }
}

#[cfg(test)]
mod tests;

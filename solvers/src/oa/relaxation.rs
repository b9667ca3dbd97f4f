//! [`OuterRelaxations`]: the relaxations of LP/NLP-based branch-and-bound (Quesada–Grossmann,
//! as in Bonmin's B-OA): each node is a warm-started HiGHS dual-simplex LP over a polyhedral
//! outer approximation of the node's convex relaxation, and Clarabel is used only where the LP
//! cannot be made exact. Hand-written: no crate offers an LP outer approximation behind a
//! branch-and-bound relaxation interface.
//!
//! The LP of a presolved model `min cᵀx + Σₖ wₖ(lₖ·x)² + offset` over rows, cones and bounds is
//! the outer-approximation master (`nonlinear.rs`) without integrality:
//!
//! ```text
//! minimise cᵀx + Σₖ ηₖ + offset   s.t.  the linear rows, l ≤ x ≤ u (the node's bounds),
//!                                       ηₖ ≥ wₖŝ² + 2wₖŝ(lₖ·x − ŝ)   (tangents at cut points),
//!                                       (ê/‖ê‖)·e(x) ≤ t(x)          (cone gradient cuts)
//! ```
//!
//! Every cut is valid for the whole problem (a tangent of a convex function; Cauchy–Schwarz for
//! a cone), so one **cut pool** — the LP's rows — serves every node, and the LP value is a valid
//! lower bound of every node it is solved for. A solve with node bounds `[l, u]` sets the
//! column bounds (HiGHS restarts dual simplex from the last basis: nodes only change bounds and
//! append rows) and runs **cut rounds**: solve the LP, collect the cuts the LP point violates by
//! more than `cut_tol` (relative), add them, re-solve. It stops
//!
//! - when nothing is violated: the LP point is optimal for the node's convex relaxation (to the
//!   cut tolerance). At an integral point — where branch-and-bound tries the point as an
//!   incumbent and prunes the node — the point is then **polished**: the continuous problem of
//!   its integer assignment is solved on Clarabel, whose optimum is the node's optimum with
//!   exact continuous values (an LP vertex is only as close as the cut tolerance: 6·10⁻⁴ off on
//!   the conformance suite's `miqp_regions`); the bound stays the LP value;
//! - at a fractional point, after `fractional_rounds` rounds or once a round raised the LP value
//!   by less than `min_gain` (relative): the LP value is a valid, only weaker, bound. Its
//!   violated cuts are dropped unless `keep_fractional_cuts` (a larger pool makes every later
//!   LP slower; measured in solvers/BENCHMARKS.md);
//! - at an integral point still inexact after `integral_rounds` rounds, or when the LP fails
//!   (unbounded: no cut bounds an epigraph direction yet; a numerical failure): the node is
//!   solved on Clarabel instead ([`ClarabelRelaxations`]), an exact answer, and the cuts at
//!   Clarabel's point join the pool.
//!
//! **Pool aging.** A cut found later (a tangent or cone cut, not a model row or an initial cut:
//! the exact secants of integer squares are never re-derived) that was slack at `pool_age`
//! consecutive LP points is dropped, checked every `pool_age` runs. Only slack rows go, whose
//! slacks are basic, so the basis stays valid and the warm start survives; a dropped cut that
//! is needed again is re-derived where it is violated.
//!
//! The first solve of each relaxation (the root, or a worker's first probe) is a Clarabel solve
//! too: the cuts at the relaxation's optimum make the LP exact there (the KKT conditions of the
//! convex relaxation are the LP's), so later nodes start from the root bound instead of an LP
//! that ignores the squares. `Infeasible` from the LP is a proof (its feasible set contains the
//! node's). A result's `objective` and `bound` are the LP value (minimisation form, offset
//! included); `x` holds the model columns of the LP point.
//!
//! **Cutoff.** With a cutoff (`Relaxation::set_cutoff`: the incumbent less the gap, set by
//! branch-and-bound for node and strong-branching solves), the LP holds it as HiGHS's
//! `objective_bound`: dual simplex stops once its exact dual objective passes it (model status
//! `ObjectiveBound`), and an LP point at or above it ends the solve before any cut round or
//! polish (cut rounds only raise the value). Either is `CutOff` with the proven bound.
//!
//! The LP runs with HiGHS's scaling off, Devex dual pricing, no cost perturbation in dual
//! simplex (so no primal clean-up pass after it; `cost_perturbation` turns it back on) and no
//! accuracy test of the kept factorisation at each rebuild (HiGHS still refactorises at its
//! update limit and on numerical trouble). The defaults here were chosen by measurement on the
//! planner's models (solvers/BENCHMARKS.md): HiGHS's default scaling and dual steepest edge cost
//! 1.5–2× the time; the accuracy test 6 % of the instructions, the perturbation 3–23 % on the
//! planner's scenarios (but it saved 10 % of the time on many-region terrains); cut rounds at
//! fractional points, or keeping their cuts, give fewer nodes but larger, slower LPs; aging at
//! 20 took 4 plans from 1.8 s to 1.3 s.

use super::cut::Cut;
use super::master::{append_cuts, linear_form, load_outer_lp};
use super::nonlinear::Nonlinear;
use crate::clarabel_backend::ClarabelRelaxations;
use crate::highs::ffi::HighsModel;
use crate::highs::options::configure;
use crate::highs::status::ModelStatus;
use crate::relaxation::{RelaxResult, RelaxStatus, Relaxation, RelaxationFactory};
use modeling::{Lowered, Options, SolveError};
use std::time::Instant;

/// Integer squares spanning at most this many steps are linearised exactly by secants.
const MAX_SECANTS: usize = 64;
/// Cones with at most this many entries get the axis cuts up front.
const AXIS_CUT_DIM: usize = 8;
/// Activity tolerance of the cuts taken at an exact (Clarabel) point.
const ACTIVE_TOL: f64 = 1e-5;

/// Builds [`OuterRelaxation`]s (name `highs-outer`) for [`BranchAndBound`]; see the module docs.
/// The defaults are documented on each field; [`OuterRelaxations::validate`] checks them when a
/// relaxation is built.
///
/// [`BranchAndBound`]: crate::BranchAndBound
#[derive(Clone, Debug, PartialEq)]
pub struct OuterRelaxations {
    /// A nonlinear term violated by more than this (relative to `1 + |value|`) at the LP point
    /// gets a cut (finite, ≥ 0). Default `1e-7`.
    pub cut_tol: f64,
    /// Cut rounds at a fractional LP point. Default `0`: a fractional node is bounded by the
    /// pool as it stands (measured fastest on the planner's models).
    pub fractional_rounds: usize,
    /// A fractional point stops earlier once a round raised the LP value by less than this,
    /// relative to `1 + |value|` (finite, ≥ 0). Default `1e-6`.
    pub min_gain: f64,
    /// Keep the cuts violated at a fractional point where the rounds stopped. Default `false`.
    pub keep_fractional_cuts: bool,
    /// Cut rounds at an integral LP point before the node goes to Clarabel. Default `20`.
    pub integral_rounds: usize,
    /// A pooled cut slack at this many consecutive LP points is dropped (checked every as
    /// many runs; 0 = never). Default `20`.
    pub pool_age: u32,
    /// An LP point whose integer columns are all within this of an integer gets cut rounds
    /// until it is exact (in `(0, 0.5)`). It must be at least the branch-and-bound's
    /// `integrality_tol` (which calls such a point integral and prunes its node). Default
    /// `1e-4` (branch-and-bound's default is `1e-6`).
    pub integrality_tol: f64,
    /// Keep HiGHS's cost perturbation in dual simplex. Default `false`: without it the planner's
    /// scenario models took 3–23 % fewer instructions, but the many-region stones and rubble
    /// terrains 10 % more time (solvers/BENCHMARKS.md, "HiGHS's per-run work").
    pub cost_perturbation: bool,
    /// The Clarabel relaxations of the first solve and of the exact fallback.
    pub clarabel: ClarabelRelaxations,
}

impl Default for OuterRelaxations {
    fn default() -> Self {
        OuterRelaxations {
            cut_tol: 1e-7,
            fractional_rounds: 0,
            min_gain: 1e-6,
            keep_fractional_cuts: false,
            integral_rounds: 20,
            pool_age: 20,
            integrality_tol: 1e-4,
            cost_perturbation: false,
            clarabel: ClarabelRelaxations::default(),
        }
    }
}

impl OuterRelaxations {
    /// The factory with default settings.
    pub fn new() -> Self {
        Self::default()
    }

    /// Checks `cut_tol`, `min_gain` (finite, ≥ 0), `integrality_tol` (in `(0, 0.5)`) and the
    /// Clarabel settings; the error names the field.
    pub fn validate(&self) -> Result<(), SolveError> {
        let owner = "OuterRelaxations";
        for (name, v) in [("cut_tol", self.cut_tol), ("min_gain", self.min_gain)] {
            let ok = v.is_finite() && v >= 0.0;
            SolveError::check_setting(ok, owner, name, v, "a finite number ≥ 0")?;
        }
        let t = self.integrality_tol;
        let ok = t > 0.0 && t < 0.5;
        SolveError::check_setting(ok, owner, "integrality_tol", t, "in (0, 0.5)")?;
        self.clarabel.validate()
    }
}

impl RelaxationFactory for OuterRelaxations {
    fn name(&self) -> &str {
        "highs-outer"
    }

    fn build(&self, lowered: &Lowered) -> Result<Box<dyn Relaxation>, SolveError> {
        self.validate()?;
        let n = lowered.columns.len();
        let nl = Nonlinear::build(lowered, n, MAX_SECANTS);
        let form = linear_form(lowered)?;
        let mut h = HighsModel::new()?;
        configure(&mut h, &Options::default())?;
        let (col_lo, col_hi) = load_outer_lp(&mut h, &form, nl.squares.len(), false)?;
        // Warm starts: a node changes bounds and appends rows; nothing is presolved.
        h.set_string_option("presolve", "off")?;
        // Tuning only (measured, module docs): an option this HiGHS lacks is not an error.
        let _ = h.set_int_option("simplex_scale_strategy", 0);
        let _ = h.set_int_option("simplex_dual_edge_weight_strategy", 1);
        // No cost perturbation in dual simplex unless asked (so no primal clean-up pass after
        // it), and no accuracy test of the kept factorisation at each rebuild (measured, module
        // docs).
        if !self.cost_perturbation {
            let _ = h.set_double_option("dual_simplex_cost_perturbation_multiplier", 0.0);
        }
        let _ = h.set_double_option("rebuild_refactor_solution_error_tolerance", 0.0);
        // The initial cuts (the exact secants among them) are never dropped.
        append_cuts(&mut h, &nl.initial_cuts(AXIS_CUT_DIM), &col_lo, &col_hi)?;
        let total = h.num_cols();
        let kept_rows = h.num_rows();
        let integer_cols = (0..n)
            .filter(|&j| lowered.columns[j].kind.is_integral())
            .collect();
        Ok(Box::new(OuterRelaxation {
            h,
            nl,
            n,
            total,
            col_lo,
            col_hi,
            integer_cols,
            settings: self.clone(),
            lowered: lowered.clone(),
            exact: None,
            deadline: None,
            seeded: false,
            kept_rows,
            pool: Vec::new(),
            runs_since_aging: 0,
            cutoff: f64::INFINITY,
        }))
    }
}

/// One HiGHS LP holding the outer approximation and its cut pool (module docs).
pub struct OuterRelaxation {
    h: HighsModel,
    nl: Nonlinear,
    /// Model columns.
    n: usize,
    /// LP columns (model columns, then epigraphs).
    total: usize,
    /// The model's column bounds (valid at every node) and the epigraphs' `[0, ∞)`: what
    /// [`clean`](super::master::clean) may move a tiny coefficient's contribution over.
    col_lo: Vec<f64>,
    col_hi: Vec<f64>,
    integer_cols: Vec<usize>,
    settings: OuterRelaxations,
    lowered: Lowered,
    /// The exact relaxation (Clarabel), built on first use.
    exact: Option<Box<dyn Relaxation>>,
    deadline: Option<Instant>,
    /// True once an exact solve has put its cuts into the pool.
    seeded: bool,
    /// Rows that are never dropped: the model's rows and the initial cuts (the exact secants
    /// among them are not re-derived by `violated_cuts`).
    kept_rows: usize,
    /// Per pooled cut (row `kept_rows + i`): its upper side and how many LP points in a row
    /// left it slack.
    pool: Vec<(f64, u32)>,
    /// LP runs since the pool was last aged.
    runs_since_aging: usize,
    /// The cutoff of later solves ([`Relaxation::set_cutoff`]), held by the LP as HiGHS's
    /// `objective_bound`.
    cutoff: f64,
}

/// One LP run: an optimal point (all LP columns) with its value, or the status to act on.
enum LpRun {
    Point(Vec<f64>, f64),
    Infeasible,
    /// Dual simplex proved the LP value above `objective_bound` (the cutoff).
    CutOff,
    Failed,
}

impl OuterRelaxation {
    /// Appends `cuts` (cleaned, see [`append_cuts`]) to the pool; returns how many were added.
    fn add_cuts(&mut self, cuts: &[Cut]) -> Result<usize, SolveError> {
        let added = append_cuts(&mut self.h, cuts, &self.col_lo, &self.col_hi)?;
        self.pool.extend(added.iter().map(|c| (c.hi, 0)));
        Ok(added.len())
    }

    /// Ages the pool at an LP point with row activities `rows`; every
    /// [`OuterRelaxations::pool_age`] runs, drops the cuts that were slack at that many
    /// consecutive LP points (a slack row's slack is basic, so the basis stays valid and the
    /// warm start survives). Dropping only weakens later LPs: every bound stays valid.
    fn age_pool(&mut self, rows: &[f64]) {
        let age = self.settings.pool_age;
        if age == 0 {
            return;
        }
        for (i, (hi, slack)) in self.pool.iter_mut().enumerate() {
            let Some(&activity) = rows.get(self.kept_rows + i) else {
                break;
            };
            if activity < *hi - 1e-7 * (1.0 + hi.abs()) {
                *slack = slack.saturating_add(1);
            } else {
                *slack = 0;
            }
        }
        self.runs_since_aging += 1;
        if self.runs_since_aging < age as usize {
            return;
        }
        self.runs_since_aging = 0;
        let drop: Vec<usize> = (0..self.pool.len())
            .filter(|&i| self.pool[i].1 >= age)
            .collect();
        if drop.is_empty() {
            return;
        }
        let rows: Vec<usize> = drop.iter().map(|&i| self.kept_rows + i).collect();
        if self.h.delete_rows(&rows).is_ok() {
            let mut k = 0;
            self.pool.retain(|_| {
                let keep = drop.binary_search(&k).is_err();
                k += 1;
                keep
            });
        }
    }

    /// Every integer column within `integrality_tol` of an integer.
    fn integral(&self, x: &[f64]) -> bool {
        let tol = self.settings.integrality_tol;
        self.integer_cols
            .iter()
            .all(|&j| (x[j] - x[j].round()).abs() <= tol)
    }

    /// One LP run; `iterations` accumulates the simplex iterations.
    fn run_lp(&mut self, iterations: &mut u64) -> LpRun {
        let status = self.h.run();
        *iterations += self.h.iteration_count();
        match status {
            Ok(ModelStatus::Optimal) => match self.h.primal_solution() {
                Ok((x, rows)) if x.len() >= self.total => {
                    let value = self.h.objective_value();
                    self.age_pool(&rows);
                    LpRun::Point(x, value)
                }
                _ => LpRun::Failed,
            },
            Ok(ModelStatus::Infeasible) => LpRun::Infeasible,
            Ok(ModelStatus::ObjectiveBound) => LpRun::CutOff,
            _ => LpRun::Failed,
        }
    }

    /// The node on Clarabel; the cuts at its optimum join the pool.
    fn solve_exact(&mut self, lo: &[f64], hi: &[f64], iterations: u64) -> RelaxResult {
        if self.exact.is_none() {
            match self.settings.clarabel.build(&self.lowered) {
                Ok(mut r) => {
                    r.set_deadline(self.deadline);
                    self.exact = Some(r);
                }
                Err(e) => return RelaxResult::failed(e.to_string(), iterations),
            }
        }
        let Some(exact) = self.exact.as_mut() else {
            return RelaxResult::failed("no exact relaxation".into(), iterations);
        };
        let mut r = exact.solve(lo, hi);
        r.iterations += iterations;
        if r.status == RelaxStatus::Optimal && r.x.len() == self.n {
            let cuts = self.nl.cuts_at(&r.x, ACTIVE_TOL);
            // A pool that cannot grow only weakens later LPs; this answer is exact anyway.
            if self.add_cuts(&cuts).is_ok() {
                self.seeded = true;
            }
        }
        r
    }
}

impl OuterRelaxation {
    /// An exact LP optimum `x` (value `value`) at an integral point: its integer assignment's
    /// continuous problem is solved on Clarabel (the node's bounds with the integers fixed at
    /// `x`'s), whose optimum is the node's optimum — `value` ≤ the node's optimum ≤ Clarabel's
    /// ≤ the objective at `x` ≈ `value` — but exact in the continuous columns, where the LP
    /// vertex is only as close as the cut tolerance allows. The bound stays the LP value.
    fn polish(
        &mut self,
        lo: &[f64],
        hi: &[f64],
        x: &[f64],
        value: f64,
        iterations: u64,
    ) -> RelaxResult {
        let (mut flo, mut fhi) = (lo.to_vec(), hi.to_vec());
        for &j in &self.integer_cols {
            let v = x[j].round().max(lo[j]).min(hi[j]);
            flo[j] = v;
            fhi[j] = v;
        }
        let exact = self.solve_exact(&flo, &fhi, iterations);
        if exact.status == RelaxStatus::Optimal && exact.x.len() == self.n {
            return RelaxResult {
                bound: value.min(exact.bound),
                ..exact
            };
        }
        // The LP point is exact to the cut tolerance all the same.
        let mut point = x.to_vec();
        point.truncate(self.n);
        RelaxResult {
            status: RelaxStatus::Optimal,
            x: point,
            objective: value,
            bound: value,
            almost: false,
            iterations: exact.iterations,
            reduced_costs: Vec::new(),
        }
    }
}

impl Relaxation for OuterRelaxation {
    fn solve(&mut self, lo: &[f64], hi: &[f64]) -> RelaxResult {
        if !self.seeded || lo.len() != self.n || hi.len() != self.n {
            return self.solve_exact(lo, hi, 0);
        }
        let mut col_lo = lo.to_vec();
        let mut col_hi = hi.to_vec();
        col_lo.resize(self.total, 0.0);
        col_hi.resize(self.total, f64::INFINITY);
        if let Err(e) = self.h.set_all_col_bounds(&col_lo, &col_hi) {
            return RelaxResult::failed(e.to_string(), 0);
        }
        // Dual simplex stops once its (exact) dual objective passes the cutoff; an LP that
        // refuses the option only loses the early stop.
        let _ = self.h.set_objective_bound(self.cutoff);
        let mut iterations = 0;
        let mut previous = f64::NEG_INFINITY;
        let mut round = 0usize;
        loop {
            let (x, value) = match self.run_lp(&mut iterations) {
                // Cut rounds only raise the value: a point at the cutoff is already a proof.
                LpRun::Point(_, v) if v >= self.cutoff => {
                    return RelaxResult::cut_off(v, iterations)
                }
                LpRun::CutOff => return RelaxResult::cut_off(self.cutoff, iterations),
                LpRun::Point(x, v) => (x, v),
                LpRun::Infeasible => return RelaxResult::infeasible(iterations),
                LpRun::Failed => return self.solve_exact(lo, hi, iterations),
            };
            let (cuts, _) = self.nl.violated_cuts(&x, self.settings.cut_tol);
            let integral = self.integral(&x);
            let gain = (value - previous) / (1.0 + value.abs());
            let stop_fractional = !integral
                && (round >= self.settings.fractional_rounds || gain < self.settings.min_gain);
            if cuts.is_empty() && integral {
                return self.polish(lo, hi, &x, value, iterations);
            }
            if cuts.is_empty() || stop_fractional {
                // The LP's dual point, read before any row is added (which drops it).
                let mut reduced_costs = self.h.reduced_costs().unwrap_or_default();
                reduced_costs.truncate(self.n);
                if self.settings.keep_fractional_cuts {
                    // Only later LPs gain from them; this bound is valid without them.
                    let _ = self.add_cuts(&cuts);
                }
                let mut point = x;
                point.truncate(self.n);
                return RelaxResult {
                    status: RelaxStatus::Optimal,
                    x: point,
                    objective: value,
                    bound: value,
                    almost: false,
                    iterations,
                    reduced_costs,
                };
            }
            if integral && round >= self.settings.integral_rounds {
                return self.solve_exact(lo, hi, iterations);
            }
            match self.add_cuts(&cuts) {
                Ok(added) if added > 0 => {}
                // Every cut degenerate (or the LP refused them): the LP cannot get closer.
                _ => return self.solve_exact(lo, hi, iterations),
            }
            previous = value;
            round += 1;
        }
    }

    fn set_cutoff(&mut self, cutoff: f64) {
        self.cutoff = crate::relaxation::held_cutoff(cutoff);
    }

    fn set_deadline(&mut self, deadline: Option<Instant>) {
        self.deadline = deadline;
        // A failure to install the callback only loses the deadline, never the answer.
        let _ = self.h.set_deadline(deadline);
        if let Some(r) = self.exact.as_mut() {
            r.set_deadline(deadline);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use modeling::{square, Model};

    /// `min (x − 2.6)² + (y − 0.4)² + (x − 3z)²` over `x, y ∈ [−5, 5]`, `z` binary,
    /// `x + y ≤ 3`: a small MIQP whose relaxation is not integral.
    fn miqp() -> Result<Lowered, Box<dyn std::error::Error>> {
        let mut m = Model::new("outer");
        let x = m.continuous("x", -5.0, 5.0)?;
        let y = m.continuous("y", -5.0, 5.0)?;
        let z = m.binary("z")?;
        m.add_constraint("sum", (x + y).leq(3.0))?;
        m.minimize(square(x - 2.6) + square(y - 0.4) + square(x - 3.0 * z))?;
        Ok(modeling::lower(&m)?)
    }

    fn bounds(l: &Lowered) -> (Vec<f64>, Vec<f64>) {
        (
            l.columns.iter().map(|c| c.lo).collect(),
            l.columns.iter().map(|c| c.hi).collect(),
        )
    }

    #[test]
    fn lp_bounds_are_valid_and_integral_nodes_exact() -> Result<(), Box<dyn std::error::Error>> {
        let l = miqp()?;
        let (lo, hi) = bounds(&l);
        let mut exact = ClarabelRelaxations::default().build(&l)?;
        let mut outer = OuterRelaxations::default().build(&l)?;
        // The first solve is Clarabel's: the same relaxation value.
        let root = outer.solve(&lo, &hi);
        let want = exact.solve(&lo, &hi);
        assert_eq!(root.status, RelaxStatus::Optimal);
        assert!((root.bound - want.bound).abs() <= 1e-6 * want.bound.abs().max(1.0));
        // The second is an LP over the cuts at that optimum: exact there (KKT), never above.
        let again = outer.solve(&lo, &hi);
        assert_eq!(again.status, RelaxStatus::Optimal);
        assert!(
            again.bound <= want.objective + 1e-6,
            "{again:?} vs {want:?}"
        );
        assert!(
            again.bound >= want.objective - 1e-4,
            "{again:?} vs {want:?}"
        );
        // Both sides of the binary: an integral LP point is made exact by cut rounds.
        let z = 2;
        for v in [0.0, 1.0] {
            let (mut l2, mut h2) = (lo.clone(), hi.clone());
            l2[z] = v;
            h2[z] = v;
            let got = outer.solve(&l2, &h2);
            let want = exact.solve(&l2, &h2);
            assert_eq!(got.status, RelaxStatus::Optimal);
            let tol = 1e-5 * want.objective.abs().max(1.0);
            assert!(
                got.bound <= want.objective + 1e-6,
                "z = {v}: {got:?} vs {want:?}"
            );
            assert!(
                got.bound >= want.objective - tol,
                "z = {v}: {got:?} vs {want:?}"
            );
            assert_eq!(got.x.len(), l.columns.len());
            assert!((got.x[z] - v).abs() <= 1e-9);
        }
        Ok(())
    }

    /// Dropping slack cuts after every run never makes a bound invalid or an integral node
    /// inexact: the pool re-derives what it needs.
    #[test]
    fn aging_keeps_bounds_valid() -> Result<(), Box<dyn std::error::Error>> {
        let l = miqp()?;
        let (lo, hi) = bounds(&l);
        let mut exact = ClarabelRelaxations::default().build(&l)?;
        let settings = OuterRelaxations {
            pool_age: 1,
            ..OuterRelaxations::default()
        };
        let mut outer = settings.build(&l)?;
        assert_eq!(outer.solve(&lo, &hi).status, RelaxStatus::Optimal);
        for k in 0..12 {
            let (mut l2, mut h2) = (lo.clone(), hi.clone());
            // x boxed ever tighter from alternating sides, z fixed every other time.
            if k % 2 == 0 {
                l2[0] = -1.0 + 0.3 * k as f64;
            } else {
                h2[0] = 4.0 - 0.3 * k as f64;
            }
            if k % 4 < 2 {
                let v = (k % 3 == 0) as i32 as f64;
                l2[2] = v;
                h2[2] = v;
            }
            let got = outer.solve(&l2, &h2);
            let want = exact.solve(&l2, &h2);
            assert_eq!(got.status, want.status, "box {k}");
            if want.status == RelaxStatus::Optimal {
                let tol = 1e-5 * want.objective.abs().max(1.0);
                assert!(
                    got.bound <= want.objective + tol,
                    "box {k}: {got:?} vs {want:?}"
                );
                if l2[2] == h2[2] {
                    assert!(
                        got.bound >= want.objective - tol,
                        "box {k}: {got:?} vs {want:?}"
                    );
                }
            }
        }
        Ok(())
    }

    /// `min Σᵢ (xᵢ − tᵢ)² + wᵢzᵢ` with `0 ≤ xᵢ ≤ 4zᵢ`, `Σzᵢ ≤ 4`, six binaries: an LP
    /// relaxation with binaries at both bounds.
    fn facilities() -> Result<Lowered, Box<dyn std::error::Error>> {
        let mut m = Model::new("facilities");
        let targets = [3.5, 0.2, 2.8, 0.3, 3.9, 0.1];
        let weights = [1.0, 2.5, 0.5, 4.0, 0.3, 3.0];
        let mut objective = modeling::QuadExpr::default();
        let mut open = modeling::LinExpr::default();
        for (i, (&t, &w)) in targets.iter().zip(&weights).enumerate() {
            let x = m.continuous(format!("x{i}"), 0.0, 4.0)?;
            let z = m.binary(format!("z{i}"))?;
            m.add_constraint(format!("link{i}"), (x - 4.0 * z).leq(0.0))?;
            objective = objective + square(x - t) + w * z;
            open += z;
        }
        m.add_constraint("count", open.leq(4.0))?;
        m.minimize(objective)?;
        Ok(modeling::lower(&m)?)
    }

    /// The reduced costs of an LP node are a valid Lagrangian bound: moving a binary off its
    /// bound costs at least its reduced cost (checked against the LP and the exact relaxation of
    /// the flipped box).
    #[test]
    fn reduced_costs_bound_the_flipped_nodes() -> Result<(), Box<dyn std::error::Error>> {
        let l = facilities()?;
        let (lo, hi) = bounds(&l);
        let mut outer = OuterRelaxations::default().build(&l)?;
        let mut exact = ClarabelRelaxations::default().build(&l)?;
        assert_eq!(outer.solve(&lo, &hi).status, RelaxStatus::Optimal);
        let node = outer.solve(&lo, &hi);
        assert_eq!(node.status, RelaxStatus::Optimal);
        assert_eq!(node.reduced_costs.len(), l.columns.len());
        let mut checked = 0;
        for (j, c) in l.columns.iter().enumerate() {
            let d = node.reduced_costs[j];
            let at_lo = (node.x[j] - lo[j]).abs() <= 1e-9 && d > 1e-6;
            let at_hi = (node.x[j] - hi[j]).abs() <= 1e-9 && d < -1e-6;
            if !c.kind.is_integral() || !(at_lo || at_hi) {
                continue;
            }
            let v = if at_lo { hi[j] } else { lo[j] };
            let (mut l2, mut h2) = (lo.clone(), hi.clone());
            l2[j] = v;
            h2[j] = v;
            let promised = node.bound + d.abs();
            let tol = 1e-6 * promised.abs().max(1.0);
            for got in [outer.solve(&l2, &h2), exact.solve(&l2, &h2)] {
                assert_eq!(got.status, RelaxStatus::Optimal, "column {j}");
                assert!(
                    got.bound >= promised - tol,
                    "column {j}: {got:?} < {promised}"
                );
            }
            checked += 1;
        }
        assert!(
            checked >= 3,
            "only {checked} binaries had a reduced cost: {node:?}"
        );
        Ok(())
    }

    /// With and without HiGHS's cost perturbation the LP bounds are valid (at most the exact
    /// relaxation's value; the pools, and so the values, depend on the LP points seen).
    #[test]
    fn bounds_stay_valid_with_cost_perturbation() -> Result<(), Box<dyn std::error::Error>> {
        let l = facilities()?;
        let (lo, hi) = bounds(&l);
        let perturbed = OuterRelaxations {
            cost_perturbation: true,
            ..OuterRelaxations::default()
        };
        let mut exact = ClarabelRelaxations::default().build(&l)?;
        let mut outer = [OuterRelaxations::default().build(&l)?, perturbed.build(&l)?];
        for k in 0..8 {
            let (mut l2, mut h2) = (lo.clone(), hi.clone());
            // Fix the k-th binary (columns alternate x, z) at k's parity.
            let z = 2 * (k % 6) + 1;
            let v = (k % 2) as f64;
            l2[z] = v;
            h2[z] = v;
            let want = exact.solve(&l2, &h2);
            assert_eq!(want.status, RelaxStatus::Optimal, "box {k}");
            for r in outer.iter_mut() {
                let got = r.solve(&l2, &h2);
                assert_eq!(got.status, RelaxStatus::Optimal, "box {k}");
                let tol = 1e-6 * want.objective.abs().max(1.0);
                assert!(
                    got.bound <= want.objective + tol,
                    "box {k}: {got:?} vs {want:?}"
                );
            }
        }
        Ok(())
    }

    /// A node whose value is above the cutoff stops with a proof; one below answers as without
    /// a cutoff.
    #[test]
    fn the_cutoff_stops_a_node_with_a_valid_bound() -> Result<(), Box<dyn std::error::Error>> {
        let l = miqp()?;
        let (lo, hi) = bounds(&l);
        let mut exact = ClarabelRelaxations::default().build(&l)?;
        let mut outer = OuterRelaxations::default().build(&l)?;
        assert_eq!(outer.solve(&lo, &hi).status, RelaxStatus::Optimal);
        let z = 2;
        let side = |v: f64| {
            let (mut l2, mut h2) = (lo.clone(), hi.clone());
            l2[z] = v;
            h2[z] = v;
            (l2, h2)
        };
        let values: Vec<f64> = [0.0, 1.0]
            .iter()
            .map(|&v| {
                let (l2, h2) = side(v);
                exact.solve(&l2, &h2).objective
            })
            .collect();
        let (low, high) = if values[0] < values[1] {
            (0.0, 1.0)
        } else {
            (1.0, 0.0)
        };
        let (v_low, v_high) = (values[0].min(values[1]), values[0].max(values[1]));
        assert!(v_high - v_low > 0.1, "{values:?}");
        let cutoff = 0.5 * (v_low + v_high);
        outer.set_cutoff(cutoff);
        let (l2, h2) = side(high);
        let got = outer.solve(&l2, &h2);
        assert_eq!(got.status, RelaxStatus::CutOff, "{got:?}");
        assert!(
            got.bound >= cutoff && got.bound <= v_high + 1e-6,
            "{got:?} vs {v_high}"
        );
        assert!(got.x.is_empty());
        let (l2, h2) = side(low);
        let got = outer.solve(&l2, &h2);
        assert_eq!(got.status, RelaxStatus::Optimal, "{got:?}");
        assert!(
            (got.objective - v_low).abs() <= 1e-5 * v_low.abs().max(1.0),
            "{got:?}"
        );
        // NaN is no cutoff.
        outer.set_cutoff(f64::NAN);
        let (l2, h2) = side(high);
        assert_eq!(outer.solve(&l2, &h2).status, RelaxStatus::Optimal);
        Ok(())
    }

    #[test]
    fn an_infeasible_node_is_a_proof() -> Result<(), Box<dyn std::error::Error>> {
        let l = miqp()?;
        let (mut lo, hi) = bounds(&l);
        let mut outer = OuterRelaxations::default().build(&l)?;
        assert_eq!(outer.solve(&lo, &hi).status, RelaxStatus::Optimal);
        // x ≥ 4 and y ≥ 0 contradict x + y ≤ 3.
        lo[0] = 4.0;
        lo[1] = 0.0;
        assert_eq!(outer.solve(&lo, &hi).status, RelaxStatus::Infeasible);
        Ok(())
    }

    #[test]
    fn settings_are_checked_by_name() {
        let bad = OuterRelaxations {
            integrality_tol: 0.5,
            ..OuterRelaxations::default()
        };
        let e = bad.validate().map(|_| ()).unwrap_err().to_string();
        assert!(e.contains("integrality_tol"), "{e}");
        let bad = OuterRelaxations {
            cut_tol: f64::NAN,
            ..OuterRelaxations::default()
        };
        let e = bad.validate().map(|_| ()).unwrap_err().to_string();
        assert!(e.contains("cut_tol"), "{e}");
    }
}

//! The [`Relaxation`] of a lowered model on Clarabel, built once and re-solved in place.
//!
//! Clarabel 0.11 has no warm start, but with presolve off and structural zeros kept it accepts
//! new values for `P`, `q`, `A`, `b` on the same sparsity pattern (`update_P/q/A/b`) and re-uses
//! its symbolic factorisation and equilibration. The relaxation is laid out as
//!
//! ```text
//! minimise ½xᵀPx + qᵀx   s.t.  A x + s = b,  s ∈ {0}^{eq} × ℝ₊^{ineq + bound rows} × SOC × …
//! ```
//!
//! with one **bound row** per column side: `−x_j + s = −l_j` and `x_j + s = u_j`. Rows exist for
//! every finite side of the model's bounds and for **both sides of every integer column**, so a
//! branched bound always has a row to live in. Per solve, with node bounds `[l, u]`:
//!
//! - a finite side writes its value into `b`;
//! - an infinite side *disables* its row: the coefficient becomes a structural zero and `b = 1`
//!   (`0·x + s = 1`, always satisfiable, well centred) — exact, no invented big bound;
//! - a fixed column (`l_j = u_j = v`) is **substituted**: its entries in the other rows become
//!   zeros with `b_i −= a_ij v`, its `P` row/column moves into `q` (`q_i += P_ij v`), `q_j = 0`,
//!   and its own bound rows hold the harmless box `[v − 1, v + 1]`; the value `v` is put back
//!   into the returned point. Fixed binaries thus cost nothing and leave no empty interior
//!   (the pair `x ≥ v, x ≤ v` would), which keeps the interior-point method well conditioned.
//!
//! Only a finite bound on a column side without a row (a continuous column tightened by
//! propagation from ±∞) forces a rebuild of the solver with that row added; rows, once added,
//! stay. The objective reported is `Lowered::objective` at the full point (offset included),
//! in minimisation form; `bound` is Clarabel's dual objective shifted by the same constant
//! (the safe bound after a reduced-accuracy solve). Status mapping: see [`relax_status`]
//! (`AlmostPrimalInfeasible` / `AlmostDualInfeasible` are never proofs). A deadline set with
//! [`Relaxation::set_deadline`] becomes each solve's Clarabel time limit.
//!
//! A cutoff set with [`Relaxation::set_cutoff`] becomes Clarabel's termination callback: the
//! solve stops with [`RelaxStatus::CutOff`] at the first iterate that passes Clarabel's own test
//! for `Solved` with the gap condition replaced by "the dual objective (plus the constant above)
//! reaches the cutoff" — by weak duality a lower bound of the node (`set_cutoff_callback`; the
//! `κ/τ ≤ 1` part keeps an unbounded relaxation, whose relative residuals vanish as `τ → 0`, from
//! passing). On stage 1's
//! replans the dual objective passes the cutoff two or three iterations before the end, but the
//! residual test holds only at the last one or two, so it saves little there (measured: 2.2 →
//! 2.1 ms per warm replan).
//!
//! [`Relaxation::reload`] takes another model of the same structure (a replanning loop's next
//! model, through a branch-and-bound session): when its layout has the same sparsity pattern and
//! cones, the solver is kept — its AMD ordering, symbolic factorisation and equilibration — and
//! the next solve writes the new values in place, as for a node.

use super::translate;
use crate::relaxation::{RelaxResult, RelaxStatus, Relaxation, RelaxationFactory};
use clarabel::algebra::CscMatrix as ClCsc;
use clarabel::solver::{DefaultSolution, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use modeling::{CscMatrix, Lowered, SolveError};

/// Builds [`ClarabelRelaxation`]s (name `clarabel`). The default is documented on each field;
/// [`ClarabelRelaxations::validate`] checks them once, when a relaxation is built.
#[derive(Clone, Debug, PartialEq)]
pub struct ClarabelRelaxations {
    /// Interior-point iteration limit per relaxation (≥ 1). Default `200`.
    pub max_iter: u32,
    /// Gap and feasibility tolerance (in `[1e-12, 1e-3]`). Default `1e-8`.
    pub tolerance: f64,
    /// Time limit per relaxation solve, seconds (≥ 0). Default: none.
    pub time_limit: Option<f64>,
}

impl Default for ClarabelRelaxations {
    fn default() -> Self {
        ClarabelRelaxations {
            max_iter: 200,
            tolerance: 1e-8,
            time_limit: None,
        }
    }
}

impl ClarabelRelaxations {
    /// The factory with default settings.
    pub fn new() -> Self {
        Self::default()
    }
    /// Checks `max_iter` (≥ 1), `tolerance` (in `[1e-12, 1e-3]`) and `time_limit` (≥ 0, not
    /// NaN); the error names the field.
    pub fn validate(&self) -> Result<(), SolveError> {
        let owner = "ClarabelRelaxations";
        translate::validate_ipm(owner, self.max_iter, self.tolerance)?;
        let t = self.time_limit.unwrap_or(0.0);
        SolveError::check_setting(t >= 0.0, owner, "time_limit", t, "≥ 0")
    }
    /// Sets the iteration limit per relaxation.
    pub fn max_iter(mut self, n: u32) -> Self {
        self.max_iter = n.max(1);
        self
    }
    /// Sets the time limit per relaxation solve (seconds).
    pub fn time_limit(mut self, seconds: f64) -> Self {
        self.time_limit = Some(seconds.max(0.0));
        self
    }
}

impl RelaxationFactory for ClarabelRelaxations {
    fn name(&self) -> &str {
        translate::NAME
    }

    fn build(&self, lowered: &Lowered) -> Result<Box<dyn Relaxation>, SolveError> {
        self.validate()?;
        Ok(Box::new(ClarabelRelaxation::new(lowered, self.clone())?))
    }
}

/// The problem data of one row pattern, with the maps needed to update it in place.
struct Layout {
    p: ClCsc<f64>,
    /// Row of each stored entry of `P` (its column is implied by the CSC layout).
    p_row: Vec<usize>,
    p_col: Vec<usize>,
    q: Vec<f64>,
    a: ClCsc<f64>,
    /// True for the entry of a column in its own bound row.
    a_is_bound: Vec<bool>,
    b: Vec<f64>,
    cones: Vec<SupportedConeT<f64>>,
    /// Per column: `(row, entry)` of its lower and upper bound rows.
    lo_row: Vec<Option<(usize, usize)>>,
    hi_row: Vec<Option<(usize, usize)>>,
}

impl Layout {
    /// Lays out `l` with bound rows where `has_lo` / `has_hi` say.
    fn new(l: &Lowered, has_lo: &[bool], has_hi: &[bool]) -> Layout {
        let n = l.columns.len();
        let mut rows = RowTriplets::default();
        let mut cones = Vec::new();
        let n_eq = rows.push_equalities(l);
        if n_eq > 0 {
            cones.push(SupportedConeT::ZeroConeT(n_eq));
        }
        let mut n_ineq = rows.push_inequalities(l);
        let (lo_rows, hi_rows) = rows.push_bound_rows(l, has_lo, has_hi);
        n_ineq += lo_rows.iter().chain(&hi_rows).flatten().count();
        if n_ineq > 0 {
            cones.push(SupportedConeT::NonnegativeConeT(n_ineq));
        }
        rows.push_cone_rows(l, &mut cones);
        let a = CscMatrix::from_triplets(rows.b.len(), n, &rows.trip, true);
        let (a_is_bound, lo_row, hi_row) = bound_entries(&a, &lo_rows, &hi_rows);
        let p = CscMatrix::from_triplets(n, n, &l.objective.q, true);
        Layout {
            p_row: p.row_idx.clone(),
            p_col: entry_columns(&p),
            p: translate::to_clarabel_csc(&p),
            q: l.objective.c.clone(),
            a: translate::to_clarabel_csc(&a),
            a_is_bound,
            b: rows.b,
            cones,
            lo_row,
            hi_row,
        }
    }
}

impl Layout {
    /// Whether `other` has the sparsity of `A` and `P` and the cones of `self`: then a solver
    /// built for one accepts the other's values in place.
    fn same_pattern(&self, other: &Layout) -> bool {
        self.a.m == other.a.m
            && self.a.colptr == other.a.colptr
            && self.a.rowval == other.a.rowval
            && self.p.colptr == other.p.colptr
            && self.p.rowval == other.p.rowval
            && self.cones == other.cones
    }
}

/// The rows of `A x + s = b` as triplets of `A` and entries of `b`, appended one row at a time.
#[derive(Default)]
struct RowTriplets {
    trip: Vec<(usize, usize, f64)>,
    b: Vec<f64>,
}

impl RowTriplets {
    /// Appends the row `coeffs · x + s = rhs` and returns its index.
    fn push(&mut self, coeffs: impl Iterator<Item = (usize, f64)>, rhs: f64) -> usize {
        let i = self.b.len();
        for (j, a) in coeffs {
            self.trip.push((i, j, a));
        }
        self.b.push(rhs);
        i
    }

    /// Appends one row per equality of `l` (`s ∈ {0}`); returns how many.
    fn push_equalities(&mut self, l: &Lowered) -> usize {
        let mut n_eq = 0;
        for r in l.rows.iter().filter(|r| r.lo == r.hi && r.hi.is_finite()) {
            self.push(r.coeffs.iter().copied(), r.hi);
            n_eq += 1;
        }
        n_eq
    }

    /// Appends `a·x ≤ hi` and `−a·x ≤ −lo` for each finite side of every other row (`s ≥ 0`);
    /// returns how many.
    fn push_inequalities(&mut self, l: &Lowered) -> usize {
        let mut n_ineq = 0;
        for r in l
            .rows
            .iter()
            .filter(|r| !(r.lo == r.hi && r.hi.is_finite()))
        {
            if r.hi.is_finite() {
                self.push(r.coeffs.iter().copied(), r.hi);
                n_ineq += 1;
            }
            if r.lo.is_finite() {
                self.push(r.coeffs.iter().map(|&(j, a)| (j, -a)), -r.lo);
                n_ineq += 1;
            }
        }
        n_ineq
    }

    /// Appends the bound rows `−x_j + s = −l_j` / `x_j + s = u_j` where `has_lo` / `has_hi`
    /// say (`b = 1` for an infinite side); returns the row of each column's lower and upper side.
    fn push_bound_rows(
        &mut self,
        l: &Lowered,
        has_lo: &[bool],
        has_hi: &[bool],
    ) -> (Vec<Option<usize>>, Vec<Option<usize>>) {
        let n = l.columns.len();
        let mut lo_rows = vec![None; n];
        let mut hi_rows = vec![None; n];
        for j in 0..n {
            let c = &l.columns[j];
            if has_lo[j] {
                let v = if c.lo.is_finite() { -c.lo } else { 1.0 };
                lo_rows[j] = Some(self.push(std::iter::once((j, -1.0)), v));
            }
            if has_hi[j] {
                let v = if c.hi.is_finite() { c.hi } else { 1.0 };
                hi_rows[j] = Some(self.push(std::iter::once((j, 1.0)), v));
            }
        }
        (lo_rows, hi_rows)
    }

    /// Appends each second-order cone of `l`: `f(x) = g·x + c` becomes `−g·x + s = c`.
    fn push_cone_rows(&mut self, l: &Lowered, cones: &mut Vec<SupportedConeT<f64>>) {
        for cone in &l.cones {
            for f in &cone.rows {
                self.push(f.coeffs.iter().map(|&(j, a)| (j, -a)), f.constant);
            }
            cones.push(SupportedConeT::SecondOrderConeT(cone.rows.len()));
        }
    }
}

/// A column's lower or upper bound row and the index of its entry in `A`.
type BoundEntry = Option<(usize, usize)>;

/// Marks the entries of `a` that are a column's coefficient in its own bound row and returns,
/// per column, the `(row, entry)` of its lower and upper bound rows.
fn bound_entries(
    a: &CscMatrix,
    lo_rows: &[Option<usize>],
    hi_rows: &[Option<usize>],
) -> (Vec<bool>, Vec<BoundEntry>, Vec<BoundEntry>) {
    let n = lo_rows.len();
    let mut bound_col = vec![usize::MAX; a.nrows];
    for j in 0..n {
        if let Some(i) = lo_rows[j] {
            bound_col[i] = j;
        }
        if let Some(i) = hi_rows[j] {
            bound_col[i] = j;
        }
    }
    let mut a_is_bound = vec![false; a.nnz()];
    let mut lo_row = vec![None; n];
    let mut hi_row = vec![None; n];
    for j in 0..n {
        for (k, &i) in a
            .row_idx
            .iter()
            .enumerate()
            .take(a.col_ptr[j + 1])
            .skip(a.col_ptr[j])
        {
            if bound_col[i] == j {
                a_is_bound[k] = true;
                if lo_rows[j] == Some(i) {
                    lo_row[j] = Some((i, k));
                } else {
                    hi_row[j] = Some((i, k));
                }
            }
        }
    }
    (a_is_bound, lo_row, hi_row)
}

/// The column of each stored entry of the CSC matrix `p`.
fn entry_columns(p: &CscMatrix) -> Vec<usize> {
    let mut p_col = Vec::with_capacity(p.nnz());
    for j in 0..p.ncols {
        for _ in p.col_ptr[j]..p.col_ptr[j + 1] {
            p_col.push(j);
        }
    }
    p_col
}

/// A Clarabel relaxation of one lowered model, re-solved in place for new column bounds (see the
/// module documentation for the layout and the update rules).
pub struct ClarabelRelaxation {
    lowered: Lowered,
    cfg: ClarabelRelaxations,
    has_lo: Vec<bool>,
    has_hi: Vec<bool>,
    layout: Layout,
    solver: Option<DefaultSolver<f64>>,
    rebuilds: u64,
    // Work vectors.
    a_vals: Vec<f64>,
    b_vals: Vec<f64>,
    q_vals: Vec<f64>,
    p_vals: Vec<f64>,
    fixed: Vec<Option<f64>>,
    /// Solves stop by this instant ([`Relaxation::set_deadline`]).
    deadline: Option<std::time::Instant>,
    /// Solves stop once their dual bound reaches this value ([`Relaxation::set_cutoff`]).
    cutoff: f64,
}

impl ClarabelRelaxation {
    /// Builds the relaxation of `l` (integrality dropped) and its solver.
    pub fn new(l: &Lowered, cfg: ClarabelRelaxations) -> Result<Self, SolveError> {
        let has_lo: Vec<bool> = l
            .columns
            .iter()
            .map(|c| c.lo.is_finite() || c.kind.is_integral())
            .collect();
        let has_hi: Vec<bool> = l
            .columns
            .iter()
            .map(|c| c.hi.is_finite() || c.kind.is_integral())
            .collect();
        let layout = Layout::new(l, &has_lo, &has_hi);
        let mut r = ClarabelRelaxation {
            lowered: l.clone(),
            cfg,
            has_lo,
            has_hi,
            layout,
            solver: None,
            rebuilds: 0,
            a_vals: Vec::new(),
            b_vals: Vec::new(),
            q_vals: Vec::new(),
            p_vals: Vec::new(),
            fixed: Vec::new(),
            deadline: None,
            cutoff: f64::INFINITY,
        };
        if !l.columns.is_empty() {
            r.solver = Some(r.make_solver()?);
        }
        Ok(r)
    }

    /// How many times the solver had to be rebuilt because a new bound row was needed.
    pub fn rebuilds(&self) -> u64 {
        self.rebuilds
    }

    fn make_solver(&self) -> Result<DefaultSolver<f64>, SolveError> {
        let settings = translate::settings(
            self.cfg.max_iter,
            self.cfg.tolerance,
            false,
            self.cfg.time_limit,
            true,
        )?;
        let lay = &self.layout;
        DefaultSolver::new(&lay.p, &lay.q, &lay.a, &lay.b, &lay.cones, settings)
            .map_err(|e| translate::backend_error(format!("relaxation setup failed: {e}")))
    }

    fn result(status: RelaxStatus, x: Vec<f64>, objective: f64, iterations: u64) -> RelaxResult {
        RelaxResult {
            status,
            x,
            objective,
            bound: objective,
            almost: false,
            iterations,
            reduced_costs: Vec::new(),
        }
    }

    /// The model without columns: feasible iff every row and cone holds at the empty point.
    fn solve_empty(&self) -> RelaxResult {
        let rows_ok = self
            .lowered
            .rows
            .iter()
            .all(|r| r.lo <= 1e-9 && r.hi >= -1e-9);
        let cones_ok = self.lowered.cones.iter().all(|c| {
            let t = c.rows.first().map_or(0.0, |f| f.constant);
            let e: f64 = c.rows.iter().skip(1).map(|f| f.constant.powi(2)).sum();
            e.sqrt() <= t + 1e-9
        });
        if rows_ok && cones_ok {
            Self::result(
                RelaxStatus::Optimal,
                Vec::new(),
                self.lowered.objective.offset,
                0,
            )
        } else {
            Self::result(RelaxStatus::Infeasible, Vec::new(), f64::NAN, 0)
        }
    }

    /// Writes the node's bounds into the work vectors (see the module docs).
    fn fill(&mut self, lo: &[f64], hi: &[f64]) {
        let lay = &self.layout;
        self.a_vals.clear();
        self.a_vals.extend_from_slice(&lay.a.nzval);
        self.b_vals.clear();
        self.b_vals.extend_from_slice(&lay.b);
        self.q_vals.clear();
        self.q_vals.extend_from_slice(&lay.q);
        self.p_vals.clear();
        self.p_vals.extend_from_slice(&lay.p.nzval);
        let n = lo.len();
        self.fixed.clear();
        self.fixed.extend((0..n).map(|j| {
            let (l, u) = (lo[j], hi[j]);
            (l.is_finite() && u.is_finite() && u - l <= 0.0).then_some(0.5 * (l + u))
        }));
        for j in 0..n {
            if let Some(v) = self.fixed[j] {
                for k in lay.a.colptr[j]..lay.a.colptr[j + 1] {
                    if !lay.a_is_bound[k] {
                        self.b_vals[lay.a.rowval[k]] -= lay.a.nzval[k] * v;
                        self.a_vals[k] = 0.0;
                    }
                }
                if let Some((i, _)) = lay.lo_row[j] {
                    self.b_vals[i] = 1.0 - v;
                }
                if let Some((i, _)) = lay.hi_row[j] {
                    self.b_vals[i] = v + 1.0;
                }
                self.q_vals[j] = 0.0;
                continue;
            }
            if let Some((i, k)) = lay.lo_row[j] {
                if lo[j].is_finite() {
                    self.b_vals[i] = -lo[j];
                } else {
                    self.a_vals[k] = 0.0;
                    self.b_vals[i] = 1.0;
                }
            }
            if let Some((i, k)) = lay.hi_row[j] {
                if hi[j].is_finite() {
                    self.b_vals[i] = hi[j];
                } else {
                    self.a_vals[k] = 0.0;
                    self.b_vals[i] = 1.0;
                }
            }
        }
        for k in 0..lay.p_row.len() {
            let (i, j) = (lay.p_row[k], lay.p_col[k]);
            let v = lay.p.nzval[k];
            match (self.fixed[i], self.fixed[j]) {
                (None, None) => {}
                (Some(_), Some(_)) => self.p_vals[k] = 0.0,
                (Some(vi), None) => {
                    // i ≠ j here: P_ij x_i x_j with x_i = vi.
                    self.q_vals[j] += v * vi;
                    self.p_vals[k] = 0.0;
                }
                (None, Some(vj)) => {
                    self.q_vals[i] += v * vj;
                    self.p_vals[k] = 0.0;
                }
            }
        }
    }
}

impl ClarabelRelaxation {
    /// A failed relaxation with `why` and no point.
    fn failed(why: String) -> RelaxResult {
        Self::result(RelaxStatus::Failed(why), Vec::new(), f64::NAN, 0)
    }

    /// The answer for bounds that can be decided without solving: wrong lengths (failed) or an
    /// empty domain (infeasible; NaN bounds count as empty).
    fn reject_bounds(n: usize, lo: &[f64], hi: &[f64]) -> Option<RelaxResult> {
        if lo.len() != n || hi.len() != n {
            return Some(Self::failed(format!(
                "bounds of length {}/{} for {n} columns",
                lo.len(),
                hi.len()
            )));
        }
        if (0..n).any(|j| lo[j].is_nan() || hi[j].is_nan() || lo[j] > hi[j]) {
            return Some(Self::result(
                RelaxStatus::Infeasible,
                Vec::new(),
                f64::NAN,
                0,
            ));
        }
        None
    }

    /// Adds the bound rows a finite side of `[lo, hi]` lacks and rebuilds the solver (also when
    /// there is none yet); a failed rebuild leaves no solver.
    fn ensure_bound_rows(&mut self, lo: &[f64], hi: &[f64]) -> Result<(), RelaxResult> {
        let n = lo.len();
        let missing = (0..n).any(|j| {
            (lo[j].is_finite() && !self.has_lo[j]) || (hi[j].is_finite() && !self.has_hi[j])
        });
        if !missing && self.solver.is_some() {
            return Ok(());
        }
        for j in 0..n {
            self.has_lo[j] |= lo[j].is_finite();
            self.has_hi[j] |= hi[j].is_finite();
        }
        self.layout = Layout::new(&self.lowered, &self.has_lo, &self.has_hi);
        match self.make_solver() {
            Ok(s) => self.solver = Some(s),
            Err(e) => {
                self.solver = None;
                return Err(Self::failed(e.to_string()));
            }
        }
        self.rebuilds += 1;
        Ok(())
    }

    /// Hands the filled work vectors to the solver and sets what is left of the deadline as
    /// its time limit (Clarabel checks it every iteration and answers `MaxTime`).
    fn load_node(&mut self) -> Result<(), RelaxResult> {
        let Some(solver) = self.solver.as_mut() else {
            return Err(Self::failed("no solver".into()));
        };
        let updated = solver
            .update_P(&self.p_vals)
            .and_then(|_| solver.update_q(&self.q_vals))
            .and_then(|_| solver.update_A(&self.a_vals))
            .and_then(|_| solver.update_b(&self.b_vals));
        if let Err(e) = updated {
            return Err(Self::failed(format!("clarabel data update failed: {e}")));
        }
        let limit = match self.deadline {
            Some(d) => d
                .saturating_duration_since(std::time::Instant::now())
                .as_secs_f64()
                .min(self.cfg.time_limit.unwrap_or(f64::INFINITY)),
            None => self.cfg.time_limit.unwrap_or(f64::INFINITY),
        };
        if limit <= 0.0 {
            return Err(Self::failed("deadline passed".into()));
        }
        if solver.settings().time_limit != limit {
            let mut st = solver.settings().clone();
            st.time_limit = limit;
            if let Err(e) = solver.update_settings(st) {
                return Err(Self::failed(format!(
                    "clarabel time limit update failed: {e}"
                )));
            }
        }
        Ok(())
    }
}

/// The relaxation result of Clarabel's solution `sol` of the substituted problem: the full
/// point (fixed columns put back), its objective and the dual bound.
fn solved_result(
    sol: &DefaultSolution<f64>,
    fixed: &[Option<f64>],
    lowered: &Lowered,
) -> RelaxResult {
    let iterations = u64::from(sol.iterations);
    let (status, almost) = relax_status(sol.status);
    if status != RelaxStatus::Optimal {
        return ClarabelRelaxation::result(status, Vec::new(), f64::NAN, iterations);
    }
    let mut x = sol.x.clone();
    for (xj, f) in x.iter_mut().zip(fixed) {
        if let Some(v) = f {
            *xj = *v;
        }
    }
    let objective = lowered.objective.min_value(&x);
    // Clarabel's objectives are of the substituted problem (fixed columns and the offset
    // moved out); the difference to `objective` is that constant. The bound is the dual
    // objective (weak duality), which after a reduced-accuracy solve may be well below the
    // primal value.
    let shift = objective - sol.obj_val;
    let bound = if sol.obj_val_dual.is_finite() && shift.is_finite() {
        objective.min(sol.obj_val_dual + shift)
    } else if almost {
        f64::NEG_INFINITY
    } else {
        objective
    };
    RelaxResult {
        status,
        x,
        objective,
        bound,
        almost,
        iterations,
        reduced_costs: Vec::new(),
    }
}

impl Relaxation for ClarabelRelaxation {
    fn solve(&mut self, lo: &[f64], hi: &[f64]) -> RelaxResult {
        let n = self.lowered.columns.len();
        if let Some(r) = Self::reject_bounds(n, lo, hi) {
            return r;
        }
        if n == 0 {
            return self.solve_empty();
        }
        if let Err(r) = self.ensure_bound_rows(lo, hi) {
            return r;
        }
        self.fill(lo, hi);
        if let Err(r) = self.load_node() {
            return r;
        }
        let Some(solver) = self.solver.as_mut() else {
            return Self::failed("no solver".into());
        };
        // Clarabel's objective at the substituted problem's origin is 0: the model's objective
        // there (fixed columns at their values, the rest 0) is the constant between the two.
        let origin: Vec<f64> = self.fixed.iter().map(|f| f.unwrap_or(0.0)).collect();
        let shift = self.lowered.objective.min_value(&origin);
        set_cutoff_callback(solver, self.cutoff, shift, self.cfg.tolerance);
        solver.solve();
        let sol = &solver.solution;
        if sol.status == SolverStatus::CallbackTerminated {
            let bound = sol.obj_val_dual + shift;
            return if bound >= self.cutoff {
                RelaxResult::cut_off(bound, u64::from(sol.iterations))
            } else {
                Self::failed(format!(
                    "clarabel stopped at bound {bound} below the cutoff"
                ))
            };
        }
        solved_result(sol, &self.fixed, &self.lowered)
    }

    fn set_deadline(&mut self, deadline: Option<std::time::Instant>) {
        self.deadline = deadline;
    }

    fn set_cutoff(&mut self, cutoff: f64) {
        self.cutoff = crate::relaxation::held_cutoff(cutoff);
    }

    /// Keeps the solver (its ordering, symbolic factorisation and equilibration) when `l` lays
    /// out on the same sparsity pattern, bound rows included; see the module docs.
    fn reload(&mut self, l: &Lowered) -> bool {
        let n = l.columns.len();
        if n == 0 || n != self.lowered.columns.len() || self.solver.is_none() {
            return false;
        }
        let side = |had: &[bool], j: usize, v: f64| {
            had[j] || v.is_finite() || l.columns[j].kind.is_integral()
        };
        let has_lo: Vec<bool> = (0..n)
            .map(|j| side(&self.has_lo, j, l.columns[j].lo))
            .collect();
        let has_hi: Vec<bool> = (0..n)
            .map(|j| side(&self.has_hi, j, l.columns[j].hi))
            .collect();
        let layout = Layout::new(l, &has_lo, &has_hi);
        if !layout.same_pattern(&self.layout) {
            return false;
        }
        self.lowered = l.clone();
        self.has_lo = has_lo;
        self.has_hi = has_hi;
        self.layout = layout;
        true
    }
}

/// Stops `solver` once an iterate proves the relaxation's value at or above `cutoff` (no
/// callback for an infinite cutoff). The test is Clarabel's own test for `Solved` with the gap
/// condition replaced by the cutoff: `κ/τ ≤ 1` (the homogeneous embedding's `τ` has not
/// collapsed, as it does towards an infeasibility or unboundedness certificate, where the relative
/// residuals shrink with `1/τ` and the dual objective means nothing), primal and dual residuals
/// within the feasibility tolerance `tol`, and the dual objective `−bᵀz − ½xᵀPx` of the
/// substituted problem plus `shift` at or above the cutoff. The iterate's `z` lies in the dual
/// cone, so by weak duality that value is a lower bound of the node, to the accuracy of
/// Clarabel's own optimality test (the residual times the distance to the optimum).
fn set_cutoff_callback(solver: &mut DefaultSolver<f64>, cutoff: f64, shift: f64, tol: f64) {
    if cutoff.is_finite() && shift.is_finite() {
        solver.set_termination_callback(move |info: &clarabel::solver::DefaultInfo<f64>| {
            info.ktratio <= 1.0
                && info.res_primal < tol
                && info.res_dual < tol
                && info.cost_dual.is_finite()
                && info.cost_dual + shift >= cutoff
        });
    } else {
        solver.unset_termination_callback();
    }
}

/// Clarabel's status as a relaxation status and whether the answer is of reduced accuracy.
/// Only `Solved`, `PrimalInfeasible` and `DualInfeasible` are certificates; the `Almost*`
/// infeasibility statuses are reported as such (never as proofs), everything else as `Failed`.
pub(crate) fn relax_status(s: SolverStatus) -> (RelaxStatus, bool) {
    match s {
        SolverStatus::Solved => (RelaxStatus::Optimal, false),
        SolverStatus::AlmostSolved => (RelaxStatus::Optimal, true),
        SolverStatus::PrimalInfeasible => (RelaxStatus::Infeasible, false),
        SolverStatus::AlmostPrimalInfeasible => (RelaxStatus::AlmostInfeasible, true),
        SolverStatus::DualInfeasible => (RelaxStatus::Unbounded, false),
        SolverStatus::AlmostDualInfeasible => (RelaxStatus::AlmostUnbounded, true),
        other => (RelaxStatus::Failed(format!("clarabel: {other:?}")), false),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clarabel_backend::Clarabel;
    use modeling::{lower, square, LinExpr, Model, ModelError, Options, Solver, Status};

    /// A small MISOCP-ish model with a QP objective, equalities, a cone and a general integer
    /// without bounds.
    fn model() -> Result<Model, ModelError> {
        let mut m = Model::new("relax");
        let x = m.continuous("x", -5.0, 5.0)?;
        let y = m.continuous("y", f64::NEG_INFINITY, f64::INFINITY)?;
        let z = m.binary_vec("z", 3)?;
        let k = m.integer("k", f64::NEG_INFINITY, f64::INFINITY)?;
        m.add_constraint("pick", (z[0] + z[1] + z[2]).equals(1.0))?;
        m.add_constraint("link", (x - 2.0 * z[0] + 3.0 * z[2] - y).leq(1.0))?;
        m.add_constraint("kk", (LinExpr::from(k) - x).in_range(-0.5, 0.5))?;
        m.add_soc("ball", LinExpr::constant(6.0), vec![x.into(), (y + 1.0)])?;
        // Cross terms between integer and continuous columns on both sides of the triangle.
        let w = m.continuous("w", -3.0, 3.0)?;
        m.minimize(
            square(x - 1.3) + square(y - 0.4 * z[1]) + z[0] - 2.0 * z[2]
                + 0.1 * k
                + square(w - 0.5 * k - z[2] + 0.2),
        )?;
        Ok(m)
    }

    /// The same model with the given bounds, solved from scratch by the Clarabel backend.
    fn fresh(m: &Model, lo: &[f64], hi: &[f64]) -> Solution0 {
        let mut m2 = m.clone();
        let vars: Vec<_> = m2.vars().collect();
        for (j, v) in vars.into_iter().enumerate() {
            if m2.set_bounds(v, lo[j], hi[j]).is_err() {
                return Solution0::Infeasible;
            }
        }
        let s = Clarabel::new()
            .solve(&m2, &Options::default().relax_integrality(true))
            .expect("solves");
        match s.status {
            Status::Optimal | Status::AlmostOptimal => Solution0::Optimal(s.objective),
            Status::Infeasible => Solution0::Infeasible,
            other => panic!("unexpected {other:?}"),
        }
    }

    #[derive(Debug, PartialEq)]
    enum Solution0 {
        Optimal(f64),
        Infeasible,
    }

    #[test]
    fn in_place_updates_match_fresh_solves() -> Result<(), ModelError> {
        let m = model()?;
        let l = lower(&m)?;
        let mut r = ClarabelRelaxation::new(&l, ClarabelRelaxations::default()).expect("builds");
        let inf = f64::INFINITY;
        let base_lo: Vec<f64> = l.columns.iter().map(|c| c.lo).collect();
        let base_hi: Vec<f64> = l.columns.iter().map(|c| c.hi).collect();
        // (column, lo, hi) overrides: fixings, branchings, a general integer bounded and freed.
        let cases: Vec<Vec<(usize, f64, f64)>> = vec![
            vec![],
            vec![(2, 1.0, 1.0)],
            vec![(2, 0.0, 0.0), (3, 0.0, 0.0)],
            vec![(4, 1.0, 1.0), (0, -1.0, 0.5)],
            vec![(5, 2.0, inf)],
            vec![(5, -inf, -3.0)],
            vec![(5, 1.0, 1.0), (2, 0.0, 0.0), (3, 0.0, 0.0), (4, 1.0, 1.0)],
            vec![(2, 1.0, 1.0), (4, 1.0, 1.0)],
            vec![(1, 3.0, inf), (5, -inf, 0.0)],
            vec![(3, 1.0, 1.0)],
            vec![(3, 1.0, 1.0), (4, 1.0, 1.0), (5, 2.0, 2.0)],
            vec![(4, 1.0, 1.0), (5, -1.0, -1.0), (6, 0.5, 0.5)],
            vec![(5, 3.0, 3.0), (6, -3.0, 1.0)],
            vec![],
        ];
        for case in &cases {
            let (mut lo, mut hi) = (base_lo.clone(), base_hi.clone());
            for &(j, a, b) in case {
                lo[j] = a;
                hi[j] = b;
            }
            let got = r.solve(&lo, &hi);
            let want = fresh(&m, &lo, &hi);
            match want {
                Solution0::Optimal(v) => {
                    assert_eq!(got.status, RelaxStatus::Optimal, "case {case:?}");
                    assert!(
                        (got.objective - v).abs() < 1e-6 * (1.0 + v.abs()),
                        "case {case:?}: {} vs {v}",
                        got.objective
                    );
                    for &(j, a, b) in case {
                        assert!(got.x[j] >= a - 1e-7 && got.x[j] <= b + 1e-7);
                    }
                }
                Solution0::Infeasible => {
                    assert_eq!(got.status, RelaxStatus::Infeasible, "case {case:?}")
                }
            }
        }
        // Rows for both sides of every integer column exist from the start: no rebuilds; the
        // continuous `y` bounded from −∞ needed one.
        assert_eq!(r.rebuilds(), 1);
        Ok(())
    }

    #[test]
    fn empty_domain_is_infeasible_without_solving() -> Result<(), ModelError> {
        let l = lower(&model()?)?;
        let mut r = ClarabelRelaxation::new(&l, ClarabelRelaxations::default()).expect("builds");
        let mut lo: Vec<f64> = l.columns.iter().map(|c| c.lo).collect();
        let hi: Vec<f64> = l.columns.iter().map(|c| c.hi).collect();
        lo[2] = 2.0;
        let res = r.solve(&lo, &hi);
        assert_eq!(res.status, RelaxStatus::Infeasible);
        assert_eq!(res.iterations, 0);
        let res = r.solve(&lo[1..], &hi);
        assert!(matches!(res.status, RelaxStatus::Failed(_)));
        Ok(())
    }

    /// Guards: `AlmostPrimalInfeasible` / `AlmostDualInfeasible` were mapped to the proofs
    /// `Infeasible` / `Unbounded` (B&B pruned on them, or declared the MIP unbounded).
    #[test]
    fn almost_infeasibility_is_not_a_proof() {
        use SolverStatus::*;
        assert_eq!(relax_status(Solved), (RelaxStatus::Optimal, false));
        assert_eq!(relax_status(AlmostSolved), (RelaxStatus::Optimal, true));
        assert_eq!(
            relax_status(PrimalInfeasible),
            (RelaxStatus::Infeasible, false)
        );
        assert_eq!(
            relax_status(DualInfeasible),
            (RelaxStatus::Unbounded, false)
        );
        assert_eq!(
            relax_status(AlmostPrimalInfeasible),
            (RelaxStatus::AlmostInfeasible, true)
        );
        assert_eq!(
            relax_status(AlmostDualInfeasible),
            (RelaxStatus::AlmostUnbounded, true)
        );
        for s in [MaxIterations, MaxTime, NumericalError, InsufficientProgress] {
            assert!(matches!(relax_status(s).0, RelaxStatus::Failed(_)));
        }
    }

    /// Guards: a deadline in the past must stop the solve (strong branching and repair solves
    /// had no deadline).
    #[test]
    fn a_passed_deadline_stops_the_solve() -> Result<(), ModelError> {
        let l = lower(&model()?)?;
        let mut r = ClarabelRelaxation::new(&l, ClarabelRelaxations::default()).expect("builds");
        let lo: Vec<f64> = l.columns.iter().map(|c| c.lo).collect();
        let hi: Vec<f64> = l.columns.iter().map(|c| c.hi).collect();
        assert_eq!(r.solve(&lo, &hi).status, RelaxStatus::Optimal);
        r.set_deadline(Some(std::time::Instant::now()));
        assert!(matches!(r.solve(&lo, &hi).status, RelaxStatus::Failed(_)));
        r.set_deadline(None);
        let res = r.solve(&lo, &hi);
        assert_eq!(res.status, RelaxStatus::Optimal);
        // An exact solve: the dual bound equals the primal objective to the tolerance.
        assert!(res.bound <= res.objective + 1e-12);
        assert!(res.objective - res.bound < 1e-6 * (1.0 + res.objective.abs()));
        Ok(())
    }

    /// A cutoff above the relaxation's value stops the solve with a bound between the cutoff
    /// and the value; one below it changes nothing; fixed columns (whose objective terms move
    /// into the constant) keep the bound in the model's objective.
    #[test]
    fn a_cutoff_stops_the_solve_with_a_proven_bound() -> Result<(), ModelError> {
        let l = lower(&model()?)?;
        let mut r = ClarabelRelaxation::new(&l, ClarabelRelaxations::default()).expect("builds");
        let mut lo: Vec<f64> = l.columns.iter().map(|c| c.lo).collect();
        let mut hi: Vec<f64> = l.columns.iter().map(|c| c.hi).collect();
        for fix in [None, Some(4)] {
            if let Some(j) = fix {
                (lo[j], hi[j]) = (1.0, 1.0);
            }
            let exact = r.solve(&lo, &hi);
            assert_eq!(exact.status, RelaxStatus::Optimal);
            let v = exact.objective;
            r.set_cutoff(v - 0.5);
            let cut = r.solve(&lo, &hi);
            assert_eq!(cut.status, RelaxStatus::CutOff, "fix {fix:?}");
            assert!(
                cut.bound >= v - 0.5 && cut.bound <= v + 1e-6,
                "{} vs {v}",
                cut.bound
            );
            assert!(cut.iterations <= exact.iterations);
            r.set_cutoff(v + 0.5);
            let full = r.solve(&lo, &hi);
            assert_eq!(full.status, RelaxStatus::Optimal);
            assert!((full.objective - v).abs() < 1e-9 * (1.0 + v.abs()));
            r.set_cutoff(f64::NAN);
            assert_eq!(r.solve(&lo, &hi).status, RelaxStatus::Optimal);
        }
        Ok(())
    }

    /// A model with other bounds, right-hand sides and objective values on the same pattern
    /// reloads in place and solves as a fresh relaxation would; another pattern is refused.
    #[test]
    fn a_model_of_the_same_structure_reloads_in_place() -> Result<(), ModelError> {
        let m = model()?;
        let l = lower(&m)?;
        let mut r = ClarabelRelaxation::new(&l, ClarabelRelaxations::default()).expect("builds");
        let bounds = |l: &Lowered| -> (Vec<f64>, Vec<f64>) {
            (
                l.columns.iter().map(|c| c.lo).collect(),
                l.columns.iter().map(|c| c.hi).collect(),
            )
        };
        let (lo, hi) = bounds(&l);
        assert_eq!(r.solve(&lo, &hi).status, RelaxStatus::Optimal);
        let mut other = l.clone();
        other.objective.c.iter_mut().for_each(|c| *c += 0.3);
        other.objective.offset += 2.0;
        other.columns[0].lo = -4.0;
        for row in &mut other.rows {
            // Equalities stay equalities (a range would be another layout).
            if row.hi.is_finite() && row.lo < row.hi {
                row.hi += 0.25;
            }
        }
        assert!(r.reload(&other));
        let (lo, hi) = bounds(&other);
        let got = r.solve(&lo, &hi);
        let mut want =
            ClarabelRelaxation::new(&other, ClarabelRelaxations::default()).expect("builds");
        let want = want.solve(&lo, &hi);
        assert_eq!(got.status, RelaxStatus::Optimal);
        assert!(
            (got.objective - want.objective).abs() < 1e-6 * (1.0 + want.objective.abs()),
            "{} vs {}",
            got.objective,
            want.objective
        );
        assert_eq!(r.rebuilds(), 0);
        // A row fewer: refused, and the relaxation still answers for its own model.
        let mut smaller = other.clone();
        smaller.rows.pop();
        assert!(!r.reload(&smaller));
        assert_eq!(r.solve(&lo, &hi).status, RelaxStatus::Optimal);
        Ok(())
    }

    /// Guards: an unbounded relaxation must not stop at the cutoff. Its relative dual residual
    /// vanishes as Clarabel's `τ → 0` while the dual objective stays finite; the first callback
    /// (dual residual and dual objective only) stopped there with `CutOff`, and branch-and-bound
    /// then reported a start point of this model as optimal (found in review).
    #[test]
    fn an_unbounded_relaxation_is_not_cut_off() -> Result<(), ModelError> {
        let mut m = Model::new("unbounded");
        let x = m.continuous("x", f64::NEG_INFINITY, f64::INFINITY)?;
        let y = m.continuous("y", 0.0, f64::INFINITY)?;
        m.add_constraint("row", (x - y).leq(1.0))?;
        m.minimize(-1.0 * x)?;
        let l = lower(&m)?;
        let mut r = ClarabelRelaxation::new(&l, ClarabelRelaxations::default()).expect("builds");
        let lo: Vec<f64> = l.columns.iter().map(|c| c.lo).collect();
        let hi: Vec<f64> = l.columns.iter().map(|c| c.hi).collect();
        r.set_cutoff(-10.0);
        assert_eq!(r.solve(&lo, &hi).status, RelaxStatus::Unbounded);
        m.set_start(x, 10.0)?;
        m.set_start(y, 9.0)?;
        let s = crate::BranchAndBound::new()
            .solve(&m, &Options::default())
            .expect("solves");
        assert_eq!(s.status, Status::Unbounded, "{s:?}");
        Ok(())
    }
}

//! The MILP master on HiGHS: the presolved model's linear rows, bounds and integrality, the
//! linear objective plus one epigraph column per objective square, and the cuts so far.
//!
//! ```text
//! minimise   cᵀx + Σₖ ηₖ + offset
//! subject to row_lo ≤ A x ≤ row_hi,  l ≤ x ≤ u,  x_I integer,  ηₖ ≥ 0,  cuts
//! ```
//!
//! Loaded once; cuts are appended with `Highs_addRows` and the model is re-run (HiGHS keeps the
//! loaded model; the incumbent is offered with `Highs_setSolution`). Its dual bound is a valid
//! lower bound of the original problem because every cut is valid.

use super::cut::Cut;
use crate::highs::ffi::HighsModel;
use crate::highs::status::ModelStatus;
use crate::highs::Highs;
use modeling::{Interrupt, Lowered, MilpForm, Options, SolveError};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// A new column for HiGHS: cost, bounds, entries.
type ColSpec<'a> = (f64, f64, f64, &'a [(usize, f64)]);
/// A new row for HiGHS: sides, entries.
type RowSpec<'a> = (f64, f64, &'a [(usize, f64)]);

/// How a master solve ended.
#[derive(Clone, Debug)]
pub(crate) struct MasterOutcome {
    /// HiGHS's status.
    pub status: ModelStatus,
    /// The master point (all master columns), when HiGHS has a feasible one.
    pub x: Option<Vec<f64>>,
    /// HiGHS's dual bound of the master (offset included); `−∞` when unknown.
    pub bound: f64,
    /// Branch-and-bound nodes.
    pub nodes: u64,
}

/// Longest a master solve may outlast its deadline before [`Master::solve`] stops waiting for
/// it: HiGHS checks its interrupt callback between steps, and one step (a root separation round
/// on a dense model) can take longer than this.
const DEADLINE_GRACE: Duration = Duration::from_millis(30);

/// The master problem.
pub(crate) struct Master {
    /// The loaded HiGHS model; `None` once a solve was abandoned at its deadline.
    h: Option<HighsModel>,
    cols: usize,
    integers: bool,
    /// Bounds of every master column (for cleaning cuts).
    col_lo: Vec<f64>,
    col_hi: Vec<f64>,
    /// Master solves so far (for the test seam).
    #[cfg(test)]
    solves: u64,
}

fn backend(e: impl std::fmt::Display) -> SolveError {
    SolveError::Backend {
        backend: super::settings::NAME.to_string(),
        message: format!("master: {e}"),
    }
}

impl Master {
    /// Loads the linear part of `lowered` (its cones and quadratic objective are dropped) and
    /// appends `epigraphs` columns with cost 1 and bounds `[0, ∞)`.
    pub fn new(
        lowered: &Lowered,
        epigraphs: usize,
        options: &Options,
        heuristics: bool,
    ) -> Result<Self, SolveError> {
        let form = linear_form(lowered)?;
        let mut h = HighsModel::new().map_err(backend)?;
        // The master is solved to a tighter gap than the outer loop's so its bound is sharp.
        let mut o = options.clone();
        o.node_limit = None;
        o.time_limit = None;
        o.verbose = false;
        o.rel_gap = (options.rel_gap * 0.1).clamp(1e-9, 1e-4);
        o.abs_gap = (options.abs_gap * 0.1).clamp(1e-10, 1e-6);
        Highs::configure(&mut h, &o).map_err(backend)?;
        let (col_lo, col_hi) = load_outer_lp(&mut h, &form, epigraphs, true).map_err(backend)?;
        if !heuristics {
            // The incumbents come from the subproblems: HiGHS's sub-MIP heuristics (RINS, RENS)
            // and its root heuristics would cost most of each master solve on small models.
            for name in [
                "mip_heuristic_run_rins",
                "mip_heuristic_run_rens",
                "mip_heuristic_run_root_reduced_cost",
                "mip_heuristic_run_feasibility_jump",
            ] {
                // Tuning only: an option this HiGHS does not know is not an error.
                let _ = h.set_bool_option(name, false);
            }
        }
        let cols = h.num_cols();
        let integers = form.has_integers();
        Ok(Master {
            h: Some(h),
            cols,
            integers,
            col_lo,
            col_hi,
            #[cfg(test)]
            solves: 0,
        })
    }

    /// Number of master columns (model columns, then epigraphs).
    pub fn num_cols(&self) -> usize {
        self.cols
    }

    /// Appends cuts as rows (cleaned first, see [`clean`]); returns how many were added.
    pub fn add_cuts(&mut self, cuts: &[Cut]) -> Result<usize, SolveError> {
        let added = append_cuts(loaded(&mut self.h)?, cuts, &self.col_lo, &self.col_hi)?;
        Ok(added.len())
    }

    /// The loaded model, or an error once a solve was abandoned.
    fn model(&mut self) -> Result<&mut HighsModel, SolveError> {
        loaded(&mut self.h)
    }

    /// Solves the master by `deadline`, offering `start` (a full master point) as the
    /// incumbent. The deadline is enforced by HiGHS's interrupt callback (an interrupted run is
    /// reported as `TimeLimit`), with HiGHS's own `time_limit` as a second guard. With a
    /// deadline the solve runs on a worker thread: when HiGHS has not returned
    /// [`DEADLINE_GRACE`] after the deadline (it is inside one long step that checks neither
    /// guard), the master is abandoned — the worker finishes that step and drops it — and the
    /// outcome is `TimeLimit` with no point and no bound, so the caller's time limit holds.
    pub fn solve(
        &mut self,
        deadline: Option<Instant>,
        interrupt: Option<&Interrupt>,
        start: Option<&[f64]>,
    ) -> Result<MasterOutcome, SolveError> {
        #[cfg(test)]
        {
            self.solves += 1;
            if let Some(status) = hook::injected(self.solves) {
                return Ok(MasterOutcome {
                    status,
                    x: None,
                    bound: f64::NEG_INFINITY,
                    nodes: 0,
                });
            }
        }
        let integers = self.integers;
        let cols = self.cols;
        let Some(deadline) = deadline else {
            return run_master(self.model()?, integers, cols, None, interrupt, start);
        };
        let interrupt = interrupt.cloned();
        let mut h = self
            .h
            .take()
            .ok_or_else(|| backend("abandoned at the time limit by an earlier solve"))?;
        let start = start.map(<[f64]>::to_vec);
        let (tx, rx) = mpsc::channel();
        std::thread::Builder::new()
            .name("oa-master".into())
            .spawn(move || {
                let out = run_master(
                    &mut h,
                    integers,
                    cols,
                    Some(deadline),
                    interrupt.as_ref(),
                    start.as_deref(),
                );
                // The receiver is gone when the solve was abandoned: then `h` is dropped here.
                let _ = tx.send((h, out));
            })
            .map_err(|e| backend(format!("cannot start the master thread: {e}")))?;
        let wait = deadline.saturating_duration_since(Instant::now()) + DEADLINE_GRACE;
        match rx.recv_timeout(wait) {
            Ok((h, out)) => {
                self.h = Some(h);
                out
            }
            Err(mpsc::RecvTimeoutError::Timeout) => Ok(MasterOutcome {
                status: ModelStatus::TimeLimit,
                x: None,
                bound: f64::NEG_INFINITY,
                nodes: 0,
            }),
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                Err(backend("the master thread ended without a result"))
            }
        }
    }
}

/// One HiGHS run of the master model `h` (see [`Master::solve`]).
fn run_master(
    h: &mut HighsModel,
    integers: bool,
    cols: usize,
    deadline: Option<Instant>,
    interrupt: Option<&Interrupt>,
    start: Option<&[f64]>,
) -> Result<MasterOutcome, SolveError> {
    let time_left = deadline.map(|d| d.saturating_duration_since(Instant::now()).as_secs_f64());
    // HiGHS may measure its limit on a clock that runs across re-solves: offset by it.
    let limit = time_left.map_or(f64::INFINITY, |t| h.run_time().max(0.0) + t.max(0.0));
    h.set_double_option("time_limit", limit).map_err(backend)?;
    h.set_deadline(deadline).map_err(backend)?;
    h.set_interrupt(interrupt.cloned()).map_err(backend)?;
    if let Some(x) = start {
        if x.len() == cols {
            // A rejected start only costs the warm start.
            let _ = h.set_solution(x);
        }
    }
    let status = match h.run().map_err(backend)? {
        ModelStatus::Interrupt if deadline.is_some_and(|d| Instant::now() >= d) => {
            ModelStatus::TimeLimit
        }
        s => s,
    };
    let (x, objective) = if h.has_feasible_point() {
        let (x, _) = h.primal_solution().map_err(backend)?;
        (Some(x), h.objective_value())
    } else {
        (None, f64::NAN)
    };
    let bound = match status {
        // A continuous master (no integers) reports no MIP bound: its optimum is exact.
        ModelStatus::Optimal if !integers => objective,
        ModelStatus::Optimal => match h.mip_dual_bound() {
            Some(b) if b.is_finite() => b.min(objective),
            _ => objective,
        },
        _ if !integers => f64::NEG_INFINITY,
        _ => h
            .mip_dual_bound()
            .filter(|b| !b.is_nan())
            .unwrap_or(f64::NEG_INFINITY),
    };
    Ok(MasterOutcome {
        status,
        x,
        bound,
        nodes: h.mip_node_count(),
    })
}

/// The linear part of `lowered` as a MILP form: its cones and quadratic objective dropped.
pub(crate) fn linear_form(lowered: &Lowered) -> modeling::Result<MilpForm> {
    let mut lin = lowered.clone();
    lin.cones.clear();
    lin.objective.q.clear();
    MilpForm::from_lowered(&lin)
}

/// Loads `form` into a configured `h` (integrality kept when `integrality`) and appends
/// `epigraphs` columns with cost 1 and bounds `[0, ∞)`; returns the bounds of every column
/// (model columns, then epigraphs). The master and the LP relaxations of `relaxation.rs` are
/// both built on it.
pub(crate) fn load_outer_lp(
    h: &mut HighsModel,
    form: &MilpForm,
    epigraphs: usize,
    integrality: bool,
) -> Result<(Vec<f64>, Vec<f64>), crate::highs::ffi::HighsError> {
    h.pass_form(form, integrality)?;
    let empty: &[(usize, f64)] = &[];
    let eps: Vec<ColSpec<'_>> = (0..epigraphs)
        .map(|_| (1.0, 0.0, f64::INFINITY, empty))
        .collect();
    h.add_cols(&eps)?;
    let cols = h.num_cols();
    let mut col_lo = form.col_lo.clone();
    let mut col_hi = form.col_hi.clone();
    col_lo.resize(cols, 0.0);
    col_hi.resize(cols, f64::INFINITY);
    Ok((col_lo, col_hi))
}

/// The loaded model in `h`, or an error once a solve was abandoned (and took it).
fn loaded(h: &mut Option<HighsModel>) -> Result<&mut HighsModel, SolveError> {
    h.as_mut()
        .ok_or_else(|| backend("abandoned at the time limit by an earlier solve"))
}

/// Appends `cuts` to `h` as rows, each cleaned first over the column bounds `lo`, `hi`
/// ([`clean`]; dropped cuts are not added); returns the cuts as added. Shared by the master and
/// the LP relaxations of `relaxation.rs`.
pub(crate) fn append_cuts(
    h: &mut HighsModel,
    cuts: &[Cut],
    lo: &[f64],
    hi: &[f64],
) -> Result<Vec<Cut>, SolveError> {
    let cleaned: Vec<Cut> = cuts.iter().filter_map(|c| clean(c, lo, hi)).collect();
    if cleaned.is_empty() {
        return Ok(cleaned);
    }
    let rows: Vec<RowSpec<'_>> = cleaned
        .iter()
        .map(|c| (c.lo, c.hi, c.coeffs.as_slice()))
        .collect();
    h.add_rows(&rows).map_err(backend)?;
    Ok(cleaned)
}

/// A cut safe to hand to HiGHS: non-finite data drops the cut; a coefficient below
/// `10⁻⁹·max|a|` (HiGHS would silently ignore it) is removed and its largest contribution over
/// the column's bounds moved into the sides, which keeps the cut valid (it only relaxes it);
/// if that column is unbounded the coefficient stays.
pub(crate) fn clean(c: &Cut, lo: &[f64], hi: &[f64]) -> Option<Cut> {
    if c.lo.is_nan()
        || c.hi.is_nan()
        || c.coeffs
            .iter()
            .any(|&(j, a)| !a.is_finite() || j >= lo.len())
    {
        return None;
    }
    let amax = c.coeffs.iter().fold(0.0f64, |m, &(_, a)| m.max(a.abs()));
    if amax == 0.0 {
        return None;
    }
    let tiny = 1e-9 * amax;
    let mut out = Cut {
        coeffs: Vec::with_capacity(c.coeffs.len()),
        lo: c.lo,
        hi: c.hi,
    };
    for &(j, a) in &c.coeffs {
        let mag = lo[j].abs().max(hi[j].abs());
        if a.abs() < tiny && mag.is_finite() {
            let slack = a.abs() * mag;
            out.hi += slack;
            out.lo -= slack;
        } else if a != 0.0 {
            out.coeffs.push((j, a));
        }
    }
    // A side within 10⁻¹² of 0 is rounding residue: snapped to 0 (a change far below any
    // feasibility tolerance, which HiGHS would otherwise warn about).
    if out.hi.abs() < 1e-12 {
        out.hi = 0.0;
    }
    if out.lo.abs() < 1e-12 {
        out.lo = 0.0;
    }
    (!out.coeffs.is_empty()).then_some(out)
}

/// A test seam: a per-thread hook that replaces the status of the `k`-th master solve (a
/// mocked HiGHS answer, e.g. an unexpected `kUnknown`).
#[cfg(test)]
pub(crate) mod hook {
    use crate::highs::status::ModelStatus;
    use std::cell::Cell;

    thread_local! {
        static AT: Cell<Option<(u64, ModelStatus)>> = const { Cell::new(None) };
    }

    /// From the `k`-th master solve of this thread's next run on, answer `status`.
    pub(crate) fn set(at: Option<(u64, ModelStatus)>) {
        AT.with(|c| c.set(at));
    }

    pub(super) fn injected(solve: u64) -> Option<ModelStatus> {
        AT.with(|c| c.get())
            .and_then(|(k, s)| (solve >= k).then_some(s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiny_coefficients_move_into_the_side() {
        let c = Cut {
            coeffs: vec![(0, 1.0), (1, 1e-12), (2, 1e-13)],
            lo: f64::NEG_INFINITY,
            hi: 2.0,
        };
        let lo = [0.0, -3.0, 0.0];
        let hi = [1.0, 2.0, f64::INFINITY];
        let d = clean(&c, &lo, &hi).unwrap();
        // Column 1 removed (|a| ≤ 1e-9, bounded), column 2 kept (unbounded).
        assert_eq!(d.coeffs, vec![(0, 1.0), (2, 1e-13)]);
        assert!((d.hi - (2.0 + 3e-12)).abs() < 1e-15);
        assert!(clean(
            &Cut {
                coeffs: vec![(0, f64::NAN)],
                lo: 0.0,
                hi: 1.0
            },
            &lo,
            &hi
        )
        .is_none());
    }
}

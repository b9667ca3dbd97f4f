//! [`Propagator`]: feasibility-based bound tightening over the linear rows, with a row-major and
//! a column-major index so a branch-and-bound node propagates only the rows its branching touched.
//!
//! For a row `lo ≤ Σ aⱼ xⱼ ≤ hi` over the box `l ≤ x ≤ u`, the activity bounds are
//!
//! ```text
//! minact = Σ_{a>0} aⱼ lⱼ + Σ_{a<0} aⱼ uⱼ        maxact = Σ_{a>0} aⱼ uⱼ + Σ_{a<0} aⱼ lⱼ
//! ```
//!
//! (infinite contributions counted separately, so a residual with exactly one infinite term is
//! still usable). The row is infeasible when `minact > hi` or `maxact < lo` (beyond the
//! tolerance), and for every column `k` the residual activity gives
//!
//! ```text
//! aₖ > 0:  xₖ ≤ (hi − (minact − aₖ lₖ)) / aₖ      xₖ ≥ (lo − (maxact − aₖ uₖ)) / aₖ
//! aₖ < 0:  xₖ ≥ (hi − (minact − aₖ uₖ)) / aₖ      xₖ ≤ (lo − (maxact − aₖ lₖ)) / aₖ
//! ```
//!
//! each widened by `10⁻⁹·(1 + |side| + Σ|aⱼ bⱼ|)/|aₖ|` and applied by `numerics::tighten_*`.

use super::numerics::{tighten_hi, tighten_lo, ColInfo, Infeasible, FEAS_TOL, REL_EPS};
use modeling::Lowered;

/// Activity bounds of one row over a box.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Activity {
    /// Sum of the finite minimum contributions.
    pub min: f64,
    /// Number of infinite minimum contributions.
    pub min_inf: usize,
    /// Sum of the finite maximum contributions.
    pub max: f64,
    /// Number of infinite maximum contributions.
    pub max_inf: usize,
    /// Σ |aⱼ| · max(|lⱼ|, |uⱼ|) over finite bounds: the magnitude the sums were formed from.
    pub scale: f64,
}

impl Activity {
    /// Minimum activity (−∞ if any contribution is infinite).
    pub fn min_activity(&self) -> f64 {
        if self.min_inf > 0 {
            f64::NEG_INFINITY
        } else {
            self.min
        }
    }
    /// Maximum activity (+∞ if any contribution is infinite).
    pub fn max_activity(&self) -> f64 {
        if self.max_inf > 0 {
            f64::INFINITY
        } else {
            self.max
        }
    }
}

/// The (min, max) contribution of `a·x` for `x ∈ [l, u]`.
#[inline]
pub(crate) fn contribution(a: f64, l: f64, u: f64) -> (f64, f64) {
    if a > 0.0 {
        (a * l, a * u)
    } else {
        (a * u, a * l)
    }
}

/// Activity bounds of the row `(cols, vals)` over `[lo, hi]`.
pub(crate) fn activity(cols: &[usize], vals: &[f64], lo: &[f64], hi: &[f64]) -> Activity {
    let mut act = Activity::default();
    for (&j, &a) in cols.iter().zip(vals) {
        let (mn, mx) = contribution(a, lo[j], hi[j]);
        if mn.is_finite() {
            act.min += mn;
        } else {
            act.min_inf += 1;
        }
        if mx.is_finite() {
            act.max += mx;
        } else {
            act.max_inf += 1;
        }
        let mag = match (lo[j].is_finite(), hi[j].is_finite()) {
            (true, true) => lo[j].abs().max(hi[j].abs()),
            (true, false) => lo[j].abs(),
            (false, true) => hi[j].abs(),
            (false, false) => 0.0,
        };
        act.scale += a.abs() * mag;
    }
    act
}

/// Bound propagation over the linear rows of a lowered model.
///
/// Built once from a [`Lowered`] (its rows are copied into a row-major store with a
/// column-major index); bounds are passed in and tightened in place, so one propagator serves
/// every node of a branch-and-bound tree.
#[derive(Clone, Debug)]
pub struct Propagator {
    row_ptr: Vec<usize>,
    row_col: Vec<usize>,
    row_val: Vec<f64>,
    row_lo: Vec<f64>,
    row_hi: Vec<f64>,
    col_ptr: Vec<usize>,
    col_row: Vec<usize>,
    integral: Vec<bool>,
    col_names: Vec<String>,
    row_names: Vec<String>,
}

impl Propagator {
    /// Indexes the linear rows of `lowered` (cones are ignored).
    pub fn new(lowered: &Lowered) -> Self {
        let n = lowered.columns.len();
        let mut row_ptr = Vec::with_capacity(lowered.rows.len() + 1);
        let mut row_col = Vec::new();
        let mut row_val = Vec::new();
        row_ptr.push(0);
        let mut count = vec![0usize; n + 1];
        for r in &lowered.rows {
            for &(j, a) in &r.coeffs {
                if j < n && a != 0.0 && a.is_finite() {
                    row_col.push(j);
                    row_val.push(a);
                    count[j + 1] += 1;
                }
            }
            row_ptr.push(row_col.len());
        }
        for j in 0..n {
            count[j + 1] += count[j];
        }
        let col_ptr = count.clone();
        let mut fill = count;
        let mut col_row = vec![0usize; row_col.len()];
        for i in 0..lowered.rows.len() {
            for &j in &row_col[row_ptr[i]..row_ptr[i + 1]] {
                col_row[fill[j]] = i;
                fill[j] += 1;
            }
        }
        Propagator {
            row_ptr,
            row_col,
            row_val,
            row_lo: lowered.rows.iter().map(|r| r.lo).collect(),
            row_hi: lowered.rows.iter().map(|r| r.hi).collect(),
            col_ptr,
            col_row,
            integral: lowered
                .columns
                .iter()
                .map(|c| c.kind.is_integral())
                .collect(),
            col_names: lowered.columns.iter().map(|c| c.name.clone()).collect(),
            row_names: lowered.rows.iter().map(|r| r.origin.to_string()).collect(),
        }
    }

    /// Number of columns.
    pub fn num_cols(&self) -> usize {
        self.integral.len()
    }

    /// Number of rows.
    pub fn num_rows(&self) -> usize {
        self.row_lo.len()
    }

    /// Number of stored nonzeros.
    pub fn nnz(&self) -> usize {
        self.row_val.len()
    }

    /// The rows that contain column `j`.
    pub fn rows_of(&self, j: usize) -> &[usize] {
        if j + 1 >= self.col_ptr.len() {
            return &[];
        }
        &self.col_row[self.col_ptr[j]..self.col_ptr[j + 1]]
    }

    /// One cheap round: every row that touches a column of `changed` is propagated once, in
    /// row order. Returns the number of bound tightenings, or [`Infeasible`] (naming the row and
    /// column) when the box `lo ≤ x ≤ hi` cannot satisfy some row.
    pub fn propagate(
        &self,
        lo: &mut [f64],
        hi: &mut [f64],
        changed: &[usize],
    ) -> Result<usize, Infeasible> {
        self.propagate_rounds(lo, hi, changed, 1)
    }

    /// Up to `rounds` rounds: round 1 propagates the rows touching `changed`, each later round
    /// the rows touching the columns the previous round tightened.
    pub fn propagate_rounds(
        &self,
        lo: &mut [f64],
        hi: &mut [f64],
        changed: &[usize],
        rounds: usize,
    ) -> Result<usize, Infeasible> {
        let mut work = 0usize;
        self.propagate_budget(lo, hi, changed, rounds, usize::MAX, &mut work, None)
    }

    /// As [`Propagator::propagate_rounds`] with a work budget (nonzeros visited, accumulated in
    /// `work`) and an optional log of the tightened columns (may hold repeats).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn propagate_budget(
        &self,
        lo: &mut [f64],
        hi: &mut [f64],
        changed: &[usize],
        rounds: usize,
        budget: usize,
        work: &mut usize,
        mut log: Option<&mut Vec<usize>>,
    ) -> Result<usize, Infeasible> {
        self.check_dims(lo, hi)?;
        let m = self.num_rows();
        let mut row_mark = vec![false; m];
        let mut queue: Vec<usize> = Vec::new();
        let mut frontier: Vec<usize> = changed
            .iter()
            .copied()
            .filter(|&j| j < self.num_cols())
            .collect();
        let mut total = 0;
        for _ in 0..rounds {
            queue.clear();
            for &j in &frontier {
                for &i in self.rows_of(j) {
                    if !row_mark[i] {
                        row_mark[i] = true;
                        queue.push(i);
                    }
                }
            }
            if queue.is_empty() {
                break;
            }
            queue.sort_unstable();
            frontier.clear();
            let mut out_of_work = false;
            for &i in &queue {
                row_mark[i] = false;
                if *work >= budget {
                    out_of_work = true;
                    break;
                }
                *work += self.row_ptr[i + 1] - self.row_ptr[i];
                total += self.propagate_row(i, lo, hi, &mut |j| frontier.push(j))?;
            }
            if let Some(log) = log.as_deref_mut() {
                log.extend_from_slice(&frontier);
            }
            if out_of_work {
                break;
            }
        }
        Ok(total)
    }

    /// One sweep over every row (presolve's round). Returns the tightenings and whether the work
    /// budget ran out.
    pub(crate) fn sweep(
        &self,
        lo: &mut [f64],
        hi: &mut [f64],
        budget: usize,
        work: &mut usize,
    ) -> Result<(usize, bool), Infeasible> {
        self.check_dims(lo, hi)?;
        let mut total = 0;
        for i in 0..self.num_rows() {
            if *work >= budget {
                return Ok((total, true));
            }
            *work += self.row_ptr[i + 1] - self.row_ptr[i];
            total += self.propagate_row(i, lo, hi, &mut |_| {})?;
        }
        Ok((total, false))
    }

    fn check_dims(&self, lo: &[f64], hi: &[f64]) -> Result<(), Infeasible> {
        if lo.len() != self.num_cols() || hi.len() != self.num_cols() {
            return Err(Infeasible {
                reason: format!(
                    "bound vectors of length {}/{} for {} columns",
                    lo.len(),
                    hi.len(),
                    self.num_cols()
                ),
            });
        }
        for j in 0..lo.len() {
            if lo[j].is_nan() || hi[j].is_nan() || lo[j] > hi[j] {
                return Err(Infeasible {
                    reason: format!(
                        "column `{}` has empty bounds [{}, {}]",
                        self.col_names[j], lo[j], hi[j]
                    ),
                });
            }
        }
        Ok(())
    }

    /// Propagates row `i` once; `on_change(j)` is called for every tightened column.
    pub(crate) fn propagate_row(
        &self,
        i: usize,
        lo: &mut [f64],
        hi: &mut [f64],
        on_change: &mut dyn FnMut(usize),
    ) -> Result<usize, Infeasible> {
        let range = self.row_ptr[i]..self.row_ptr[i + 1];
        let cols = &self.row_col[range.clone()];
        let vals = &self.row_val[range];
        let act = activity(cols, vals, lo, hi);
        let row = RowPass::new(i, self.row_lo[i], self.row_hi[i], act);
        self.check_row_activity(&row)?;
        if !row.derives_bounds() {
            return Ok(0);
        }
        let mut count = 0;
        for (&j, &a) in cols.iter().zip(vals) {
            if self.tighten_column(&row, j, a, lo, hi)? {
                count += 1;
                on_change(j);
            }
        }
        Ok(count)
    }

    /// Fails when the row's activity range misses its sides (beyond the feasibility
    /// tolerance): minimum above `hi`, or maximum below `lo`.
    #[inline]
    fn check_row_activity(&self, row: &RowPass) -> Result<(), Infeasible> {
        let act = &row.act;
        let row_fail = |what: &str, act_v: f64, side: f64| Infeasible {
            reason: format!(
                "row `{}`: {what} activity {act_v} vs side {side}",
                self.row_names[row.i]
            ),
        };
        if act.min_inf == 0 && act.min > row.rhi + feas(row.rhi, act.scale) {
            return Err(row_fail("minimum", act.min, row.rhi));
        }
        if act.max_inf == 0 && act.max < row.rlo - feas(row.rlo, act.scale) {
            return Err(row_fail("maximum", act.max, row.rlo));
        }
        Ok(())
    }

    /// Tightens column `j` (coefficient `a`) of `row` from each useful side: with the residual
    /// activity `res` of the other columns, `a·x_j ≤ hi − res_min` and `a·x_j ≥ lo − res_max`
    /// (each widened by a relative margin). True when a bound of `j` changed.
    #[inline]
    fn tighten_column(
        &self,
        row: &RowPass,
        j: usize,
        a: f64,
        lo: &mut [f64],
        hi: &mut [f64],
    ) -> Result<bool, Infeasible> {
        let act = &row.act;
        let (mn, mx) = contribution(a, lo[j], hi[j]);
        let col = ColInfo {
            integral: self.integral[j],
            name: &self.col_names[j],
        };
        let why = || format!("row `{}`", self.row_names[row.i]);
        let mut changed = false;
        if row.upper_useful {
            if let Some(res) = residual(mn, act.min, act.min_inf) {
                let margin = REL_EPS * (1.0 + row.rhi.abs() + act.scale) / a.abs();
                let bound = (row.rhi - res) / a;
                if a > 0.0 {
                    changed |= tighten_hi(j, bound + margin, lo, hi, &col, &why)?;
                } else {
                    changed |= tighten_lo(j, bound - margin, lo, hi, &col, &why)?;
                }
            }
        }
        if row.lower_useful {
            // `mx` uses the bounds before the update above: the residual is then a weaker
            // (still valid) estimate.
            if let Some(res) = residual(mx, act.max, act.max_inf) {
                let margin = REL_EPS * (1.0 + row.rlo.abs() + act.scale) / a.abs();
                let bound = (row.rlo - res) / a;
                if a > 0.0 {
                    changed |= tighten_lo(j, bound - margin, lo, hi, &col, &why)?;
                } else {
                    changed |= tighten_hi(j, bound + margin, lo, hi, &col, &why)?;
                }
            }
        }
        Ok(changed)
    }

    /// Column names (for messages).
    pub(crate) fn col_name(&self, j: usize) -> &str {
        self.col_names.get(j).map(String::as_str).unwrap_or("?")
    }

    /// Whether column `j` is integral.
    pub(crate) fn is_integral(&self, j: usize) -> bool {
        self.integral.get(j).copied().unwrap_or(false)
    }
}

/// One row during a propagation pass: its sides, its activity over the current box and which
/// sides can derive column bounds (a finite side with at most one infinite contribution).
#[derive(Clone, Copy)]
struct RowPass {
    /// The row index (for messages).
    i: usize,
    rlo: f64,
    rhi: f64,
    act: Activity,
    /// `hi` is finite and the minimum activity has at most one infinite contribution.
    upper_useful: bool,
    /// `lo` is finite and the maximum activity has at most one infinite contribution.
    lower_useful: bool,
}

impl RowPass {
    #[inline]
    fn new(i: usize, rlo: f64, rhi: f64, act: Activity) -> Self {
        RowPass {
            i,
            rlo,
            rhi,
            act,
            upper_useful: rhi.is_finite() && act.min_inf <= 1,
            lower_useful: rlo.is_finite() && act.max_inf <= 1,
        }
    }

    /// False when no side is useful or the row is redundant on both sides (nothing to derive).
    #[inline]
    fn derives_bounds(&self) -> bool {
        if !self.upper_useful && !self.lower_useful {
            return false;
        }
        let act = &self.act;
        !(act.min_inf == 0 && act.max_inf == 0 && act.min >= self.rlo && act.max <= self.rhi)
    }
}

/// The activity sum `total` (with `n_inf` infinite contributions) without one column's
/// contribution `c`; `None` when that residual is infinite.
#[inline]
fn residual(c: f64, total: f64, n_inf: usize) -> Option<f64> {
    if c.is_finite() {
        (n_inf == 0).then_some(total - c)
    } else {
        (n_inf == 1).then_some(total)
    }
}

/// Feasibility tolerance of a row side.
pub(crate) fn feas(side: f64, scale: f64) -> f64 {
    if side.is_finite() {
        FEAS_TOL * side.abs().max(1.0) + REL_EPS * scale
    } else {
        0.0
    }
}

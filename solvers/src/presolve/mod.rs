//! Presolve and node propagation, shared by [`crate::BranchAndBound`] and
//! [`crate::OuterApproximation`].
//!
//! The planner's models are big-M heavy and their plain relaxations weak. [`presolve`] works on a
//! [`Lowered`] model **in place and in the same variable space** (it only tightens column bounds
//! and rewrites or drops linear rows; cones and the objective are left alone), so a solution of
//! the presolved model is a solution of the original one with no mapping back. It runs:
//!
//! 1. **Bound tightening** (FBBT, [`Propagator`]): activity bounds per row give bounds on every
//!    column of the row; integral columns are rounded inward (`⌊u + 10⁻⁶⌋`); a few rounds over
//!    all rows within a work limit (nonzeros visited).
//! 2. **Probing** on binaries (optional): propagate `z = 0` and `z = 1`; an infeasible side fixes
//!    `z`, otherwise bounds shrink to the hull of the two sides.
//! 3. **Coefficient tightening** of one-sided rows with a binary (or width-one integer) column:
//!    the M of `z ⇒ a·x ≤ b` shrinks to what the propagated bounds of `x` allow
//!    (`coefficients.rs`).
//! 4. **Redundancy**: a row side that the box already implies is dropped; a row with no side
//!    left is removed.
//!
//! Numerics (`numerics.rs`): derived bounds are widened by `10⁻⁹·(1 + |side| + Σ|aⱼbⱼ|)`, small
//! continuous improvements are skipped, bounds beyond `10⁹` are never introduced, and crossing
//! bounds are infeasible only beyond `10⁻⁷` (relative), else clamped. Presolve never removes a
//! point that satisfies the rows and bounds exactly.
//!
//! At a branch-and-bound node, [`Propagator::propagate`] runs one cheap round on the rows that
//! touch the branched columns and proves many nodes infeasible before any relaxation is solved.

mod coefficients;
mod numerics;
mod probing;
pub(crate) mod propagator;
#[cfg(test)]
mod tests;

pub use numerics::Infeasible;
pub use propagator::Propagator;

use modeling::{Lowered, VarKind};
use numerics::round_integral;
use std::fmt;

/// Presolve settings. Defaults: 5 rounds, work limit 50 nonzero visits per nonzero, probing on
/// (at most 2 000 binaries, 5 propagation rounds each), redundant rows removed.
#[derive(Clone, Debug, PartialEq)]
pub struct PresolveSettings {
    /// Rounds of bound tightening over all rows (stops early at a fixpoint).
    pub rounds: usize,
    /// Absolute work limit in nonzeros visited (`usize::MAX`: only the relative one applies).
    pub work_limit: usize,
    /// Relative work limit: nonzeros visited per nonzero of the rows.
    pub work_per_nonzero: usize,
    /// Probe binary columns.
    pub probing: bool,
    /// At most this many binaries are probed.
    pub max_probes: usize,
    /// Propagation rounds per probe.
    pub probe_rounds: usize,
    /// Tighten big-M coefficients.
    pub coefficient_tightening: bool,
    /// Drop implied row sides and remove rows with no side left.
    pub remove_redundant: bool,
}

impl Default for PresolveSettings {
    fn default() -> Self {
        PresolveSettings {
            rounds: 5,
            work_limit: usize::MAX,
            work_per_nonzero: 50,
            probing: true,
            max_probes: 2000,
            probe_rounds: 5,
            coefficient_tightening: true,
            remove_redundant: true,
        }
    }
}

impl PresolveSettings {
    /// Settings that change nothing (every step off).
    pub fn off() -> Self {
        PresolveSettings {
            rounds: 0,
            probing: false,
            coefficient_tightening: false,
            remove_redundant: false,
            ..Self::default()
        }
    }
    /// The effective work budget for a model with `nnz` row nonzeros.
    pub fn budget(&self, nnz: usize) -> usize {
        self.work_limit
            .min(self.work_per_nonzero.saturating_mul(nnz.max(1)))
    }
}

/// What presolve did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PresolveReport {
    /// Column bound sides that ended tighter than they started.
    pub bounds_tightened: usize,
    /// Row coefficients tightened (big-M reductions).
    pub coefficients_tightened: usize,
    /// Binary columns fixed.
    pub binaries_fixed: usize,
    /// Rows removed as redundant (every side implied by the bounds).
    pub rows_redundant: usize,
    /// Row sides dropped as implied (in rows that stay).
    pub sides_dropped: usize,
    /// Bound-tightening rounds run.
    pub rounds: usize,
    /// Binaries probed.
    pub probes: usize,
    /// Nonzeros visited.
    pub work: usize,
}

impl fmt::Display for PresolveReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "presolve: {} bounds tightened, {} coefficients tightened, {} binaries fixed, \
             {} rows redundant, {} sides dropped ({} rounds, {} probes, work {})",
            self.bounds_tightened,
            self.coefficients_tightened,
            self.binaries_fixed,
            self.rows_redundant,
            self.sides_dropped,
            self.rounds,
            self.probes,
            self.work
        )
    }
}

/// Presolves `lowered` in place (same variables; tighter bounds, tightened or fewer rows).
/// Returns what was done, or [`Infeasible`] when a row or column proves the model infeasible.
pub fn presolve(
    lowered: &mut Lowered,
    settings: &PresolveSettings,
) -> Result<PresolveReport, Infeasible> {
    let mut report = PresolveReport::default();
    let integral: Vec<bool> = lowered
        .columns
        .iter()
        .map(|c| c.kind.is_integral())
        .collect();
    let binary: Vec<bool> = lowered
        .columns
        .iter()
        .map(|c| c.kind == VarKind::Binary || (c.kind.is_integral() && c.lo == 0.0 && c.hi == 1.0))
        .collect();
    let lo0: Vec<f64> = lowered.columns.iter().map(|c| c.lo).collect();
    let hi0: Vec<f64> = lowered.columns.iter().map(|c| c.hi).collect();
    let (mut lo, mut hi) = rounded_bounds(lowered, &integral)?;
    let prop = Propagator::new(lowered);
    let budget = settings.budget(prop.nnz());
    let mut work = 0usize;

    let fbbt = |lo: &mut Vec<f64>, hi: &mut Vec<f64>, work: &mut usize, rounds: &mut usize| {
        for _ in 0..settings.rounds {
            let (t, out) = prop.sweep(lo, hi, budget, work)?;
            *rounds += 1;
            if t == 0 || out {
                break;
            }
        }
        Ok::<(), Infeasible>(())
    };
    let mut rounds = 0;
    fbbt(&mut lo, &mut hi, &mut work, &mut rounds)?;
    if settings.probing {
        let p = probing::probe(
            &prop,
            &binary,
            &mut lo,
            &mut hi,
            settings.probe_rounds,
            settings.max_probes,
            budget,
            &mut work,
        )?;
        report.probes = p.probes;
        if p.fixed + p.tightened > 0 {
            fbbt(&mut lo, &mut hi, &mut work, &mut rounds)?;
        }
    }
    report.rounds = rounds;
    report.work = work;

    write_back(lowered, (&lo, &hi), (&lo0, &hi0), &binary, &mut report);
    if settings.coefficient_tightening {
        for r in &mut lowered.rows {
            report.coefficients_tightened += coefficients::tighten_row(r, &lo, &hi, &integral);
        }
    }

    if settings.remove_redundant {
        drop_redundant_sides(lowered, &lo, &hi, &mut report);
    }
    Ok(report)
}

/// The column bounds, integral ones rounded inward; [`Infeasible`] for an empty or NaN column
/// range or row sides.
fn rounded_bounds(
    lowered: &Lowered,
    integral: &[bool],
) -> Result<(Vec<f64>, Vec<f64>), Infeasible> {
    let mut lo: Vec<f64> = lowered.columns.iter().map(|c| c.lo).collect();
    let mut hi: Vec<f64> = lowered.columns.iter().map(|c| c.hi).collect();
    for j in 0..lo.len() {
        if integral[j] {
            (lo[j], hi[j]) = round_integral(lo[j], hi[j]);
        }
        if lo[j].is_nan() || hi[j].is_nan() || lo[j] > hi[j] {
            return Err(Infeasible {
                reason: format!(
                    "column `{}` has empty bounds [{}, {}]",
                    lowered.columns[j].name, lo[j], hi[j]
                ),
            });
        }
    }
    for r in &lowered.rows {
        if r.lo > r.hi || r.lo.is_nan() || r.hi.is_nan() {
            return Err(Infeasible {
                reason: format!("row `{}` has sides [{}, {}]", r.origin, r.lo, r.hi),
            });
        }
    }
    Ok((lo, hi))
}

/// Writes the propagated bounds `(lo, hi)` into the columns and counts what changed against the
/// original `(lo0, hi0)`.
fn write_back(
    lowered: &mut Lowered,
    (lo, hi): (&[f64], &[f64]),
    (lo0, hi0): (&[f64], &[f64]),
    binary: &[bool],
    report: &mut PresolveReport,
) {
    for (j, c) in lowered.columns.iter_mut().enumerate() {
        if lo[j] > lo0[j] {
            report.bounds_tightened += 1;
        }
        if hi[j] < hi0[j] {
            report.bounds_tightened += 1;
        }
        if binary[j] && lo[j] == hi[j] && lo0[j] != hi0[j] {
            report.binaries_fixed += 1;
        }
        c.lo = lo[j];
        c.hi = hi[j];
    }
}

/// Drops the row sides the bounds `(lo, hi)` imply, and the rows left with none.
fn drop_redundant_sides(
    lowered: &mut Lowered,
    lo: &[f64],
    hi: &[f64],
    report: &mut PresolveReport,
) {
    let mut kept = Vec::with_capacity(lowered.rows.len());
    for mut r in std::mem::take(&mut lowered.rows) {
        let cols: Vec<usize> = r.coeffs.iter().map(|&(j, _)| j).collect();
        let vals: Vec<f64> = r.coeffs.iter().map(|&(_, a)| a).collect();
        let act = propagator::activity(&cols, &vals, lo, hi);
        let mut dropped = 0;
        if r.lo.is_finite() && act.min_activity() >= r.lo {
            r.lo = f64::NEG_INFINITY;
            dropped += 1;
        }
        if r.hi.is_finite() && act.max_activity() <= r.hi {
            r.hi = f64::INFINITY;
            dropped += 1;
        }
        if r.lo == f64::NEG_INFINITY && r.hi == f64::INFINITY {
            report.rows_redundant += 1;
        } else {
            report.sides_dropped += dropped;
            kept.push(r);
        }
    }
    lowered.rows = kept;
}

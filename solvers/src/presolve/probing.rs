//! Probing on binary columns.
//!
//! For a binary `z`, propagate the box with `z = 0` and, separately, with `z = 1` (a few rounds
//! of [`Propagator`] on the rows reached). If one side is infeasible, `z` is fixed to the other
//! and that side's propagated bounds are kept (they are implied). If both are infeasible, the
//! model is. Otherwise every column's bounds may be tightened to the hull of the two sides:
//! `lⱼ ← max(lⱼ, min(lⱼ⁰, lⱼ¹))`, `uⱼ ← min(uⱼ, max(uⱼ⁰, uⱼ¹))` — every feasible point has
//! `z = 0` or `z = 1`, so it lies in one of the two propagated boxes.

use super::numerics::worth_tightening;
use super::numerics::Infeasible;
use super::propagator::Propagator;

/// Counts of what probing did.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct ProbeOutcome {
    pub fixed: usize,
    pub tightened: usize,
    pub probes: usize,
}

/// A propagated side of a probe: bounds and the columns that changed.
type Side = (Vec<f64>, Vec<f64>, Vec<usize>);

/// Probes up to `max_probes` binary columns (those in most rows first) within the work budget.
#[allow(clippy::too_many_arguments)]
pub(crate) fn probe(
    prop: &Propagator,
    binary: &[bool],
    lo: &mut Vec<f64>,
    hi: &mut Vec<f64>,
    rounds: usize,
    max_probes: usize,
    budget: usize,
    work: &mut usize,
) -> Result<ProbeOutcome, Infeasible> {
    let mut out = ProbeOutcome::default();
    let limits = ProbeLimits { rounds, budget };
    let mut log = Vec::new();
    for j in probe_candidates(prop, binary, lo, hi, max_probes) {
        if *work >= budget {
            break;
        }
        if lo[j] == hi[j] {
            continue;
        }
        out.probes += 1;
        match probe_both_sides(prop, &limits, lo, hi, j, work, &mut log) {
            (None, None) => {
                return Err(Infeasible {
                    reason: format!(
                        "probing: binary `{}` is infeasible at both 0 and 1",
                        prop.col_name(j)
                    ),
                })
            }
            (Some((l, h, _)), None) | (None, Some((l, h, _))) => {
                *lo = l;
                *hi = h;
                out.fixed += 1;
            }
            (Some(s0), Some(s1)) => out.tightened += tighten_to_hull(prop, j, &s0, &s1, lo, hi),
        }
    }
    Ok(out)
}

/// Propagation limits of one probe side: rounds, and the work budget shared by all probes.
struct ProbeLimits {
    rounds: usize,
    budget: usize,
}

/// The unfixed binary columns that occur in some row, most-connected first (ties by index,
/// deterministic), at most `max_probes` of them.
fn probe_candidates(
    prop: &Propagator,
    binary: &[bool],
    lo: &[f64],
    hi: &[f64],
    max_probes: usize,
) -> Vec<usize> {
    let mut cands: Vec<usize> = (0..prop.num_cols())
        .filter(|&j| binary[j] && lo[j] == 0.0 && hi[j] == 1.0 && !prop.rows_of(j).is_empty())
        .collect();
    cands.sort_by_key(|&j| (std::cmp::Reverse(prop.rows_of(j).len()), j));
    cands.truncate(max_probes);
    cands
}

/// The box propagated from `[lo, hi]` with `z_j = 0` and with `z_j = 1` (in that order, both
/// charged to `work`); `None` for an infeasible side. `log` is scratch space.
fn probe_both_sides(
    prop: &Propagator,
    limits: &ProbeLimits,
    lo: &[f64],
    hi: &[f64],
    j: usize,
    work: &mut usize,
    log: &mut Vec<usize>,
) -> (Option<Side>, Option<Side>) {
    let mut side = |v: f64| {
        let (mut l, mut h) = (lo.to_vec(), hi.to_vec());
        l[j] = v;
        h[j] = v;
        log.clear();
        let (rounds, budget) = (limits.rounds, limits.budget);
        let r = prop.propagate_budget(&mut l, &mut h, &[j], rounds, budget, work, Some(&mut *log));
        r.ok().map(|_| (l, h, log.clone()))
    };
    let s0 = side(0.0);
    let s1 = side(1.0);
    (s0, s1)
}

/// Tightens every column other than `j` changed on either side to the hull of the two sides'
/// bounds (integral columns always, continuous ones when worth it); returns how many changed.
fn tighten_to_hull(
    prop: &Propagator,
    j: usize,
    (l0, h0, c0): &Side,
    (l1, h1, c1): &Side,
    lo: &mut [f64],
    hi: &mut [f64],
) -> usize {
    // Only columns changed on either side can move.
    let mut touched: Vec<usize> = c0.iter().chain(c1).copied().collect();
    touched.sort_unstable();
    touched.dedup();
    let mut tightened = 0;
    for k in touched {
        if k == j {
            continue;
        }
        let nl = l0[k].min(l1[k]);
        let nh = h0[k].max(h1[k]);
        let integral = prop.is_integral(k);
        let mut changed = false;
        if nl > lo[k] && (integral || worth_tightening(lo[k], nl, hi[k])) {
            lo[k] = nl.min(hi[k]);
            changed = true;
        }
        if nh < hi[k] && (integral || worth_tightening(hi[k], nh, lo[k])) {
            hi[k] = nh.max(lo[k]);
            changed = true;
        }
        if changed {
            tightened += 1;
        }
    }
    tightened
}

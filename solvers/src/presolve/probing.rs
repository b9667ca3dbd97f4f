//! Probing on binary columns.
//!
//! For a binary `z`, propagate the box with `z = 0` and, separately, with `z = 1` (a few rounds
//! of [`Propagator`] on the rows reached). If one side is infeasible, `z` is fixed to the other
//! and that side's propagated bounds are kept (they are implied). If both are infeasible, the
//! model is. Otherwise every column's bounds may be tightened to the hull of the two sides:
//! `lⱼ ← max(lⱼ, min(lⱼ⁰, lⱼ¹))`, `uⱼ ← min(uⱼ, max(uⱼ⁰, uⱼ¹))` — every feasible point has
//! `z = 0` or `z = 1`, so it lies in one of the two propagated boxes.

use super::numerics::worth_tightening;
use super::propagator::Propagator;
use super::Infeasible;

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
    let mut cands: Vec<usize> = (0..prop.num_cols())
        .filter(|&j| binary[j] && lo[j] == 0.0 && hi[j] == 1.0 && !prop.rows_of(j).is_empty())
        .collect();
    // Most-connected first; ties by index (deterministic).
    cands.sort_by_key(|&j| (std::cmp::Reverse(prop.rows_of(j).len()), j));
    cands.truncate(max_probes);
    let mut log = Vec::new();
    for j in cands {
        if *work >= budget {
            break;
        }
        if lo[j] == hi[j] {
            continue;
        }
        out.probes += 1;
        let mut sides: Vec<Option<Side>> = Vec::with_capacity(2);
        for v in [0.0, 1.0] {
            let (mut l, mut h) = (lo.clone(), hi.clone());
            l[j] = v;
            h[j] = v;
            log.clear();
            let r =
                prop.propagate_budget(&mut l, &mut h, &[j], rounds, budget, work, Some(&mut log));
            sides.push(r.ok().map(|_| (l, h, log.clone())));
        }
        let s1 = sides.pop().flatten();
        let s0 = sides.pop().flatten();
        match (s0, s1) {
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
            (Some((l0, h0, c0)), Some((l1, h1, c1))) => {
                // Only columns changed on either side can move.
                let mut touched: Vec<usize> = c0.into_iter().chain(c1).collect();
                touched.sort_unstable();
                touched.dedup();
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
                        out.tightened += 1;
                    }
                }
            }
        }
    }
    Ok(out)
}

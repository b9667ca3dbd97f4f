//! Primal heuristics: rounding and fractional diving. Both only *propose* points; the search
//! accepts one as incumbent only after [`modeling::Model::check`] passes in the original model.
//!
//! - **Rounding**: every integer column of a relaxation point is rounded to the nearest integer
//!   (continuous columns kept). If the rounded point fails the check, the search may *repair* it:
//!   fix the integer columns at the rounded values ([`fix_integers`](crate::common::fixing::fix_integers)) and re-solve the continuous
//!   part.
//! - **Fractional diving**: from a node's relaxation, repeatedly bound the least fractional
//!   candidate to its nearest integer (`x ≤ ⌊v⌋` or `x ≥ ⌈v⌉`) and re-solve, backtracking once
//!   (the other direction) on infeasibility; stop at an integral point, an infeasible pair, a
//!   relaxation value at or above the cutoff, or the solve budget.

use super::branching::candidates;
pub use super::settings::DiveRule;
use crate::relaxation::{RelaxStatus, Relaxation};
use modeling::Interrupt;
use std::time::Instant;

/// `x` with its integer columns rounded to the nearest integer.
pub(crate) fn round_integers(x: &[f64], integer_cols: &[usize]) -> Vec<f64> {
    let mut r = x.to_vec();
    for &j in integer_cols {
        if let Some(v) = r.get_mut(j) {
            *v = v.round();
        }
    }
    r
}

/// What one dive did.
#[derive(Debug, Default)]
pub(crate) struct DiveOutcome {
    /// Relaxations solved.
    pub solves: u64,
    /// Their interior-point iterations.
    pub iterations: u64,
    /// An integral relaxation point, if the dive reached one.
    pub point: Option<Vec<f64>>,
}

/// Where one dive starts and what it may spend.
#[derive(Clone, Copy, Debug)]
pub(crate) struct DiveParams<'a> {
    /// Lower column bounds of the node the dive starts from.
    pub lo: &'a [f64],
    /// Upper column bounds of that node.
    pub hi: &'a [f64],
    /// The node's relaxation point.
    pub x: &'a [f64],
    /// The integer columns.
    pub integer_cols: &'a [usize],
    /// Integrality tolerance (`BnbSettings::integrality_tol`).
    pub integrality_tol: f64,
    /// Relaxations the dive may solve (`BnbSettings::dive_max_solves`).
    pub max_solves: usize,
    /// The incumbent value less the gap (minimisation form): a relaxation value at or above it
    /// ends the dive; the dive's solves get it as their cutoff.
    pub cutoff: f64,
    /// No new solve starts after this instant.
    pub deadline: Option<Instant>,
    /// No new solve starts once this flag is raised.
    pub interrupt: Option<&'a Interrupt>,
    /// The variable rule (`BnbSettings::dive_rule`).
    pub rule: DiveRule,
}

/// Fractional diving from `p.x` in the box `p.lo`, `p.hi` (see the module docs).
pub(crate) fn fractional_dive(relax: &mut dyn Relaxation, p: &DiveParams<'_>) -> DiveOutcome {
    let (integer_cols, tol, max_solves) = (p.integer_cols, p.integrality_tol, p.max_solves);
    let (cutoff, deadline, rule) = (p.cutoff, p.deadline, p.rule);
    let mut out = DiveOutcome::default();
    // A relaxation may stop at the cutoff (`CutOff`): such a point could not improve anyway.
    relax.set_cutoff(cutoff);
    let (mut lo, mut hi) = (p.lo.to_vec(), p.hi.to_vec());
    let mut x = p.x.to_vec();
    let raised = || p.interrupt.is_some_and(Interrupt::is_interrupted);
    while (out.solves as usize) < max_solves
        && deadline.is_none_or(|d| Instant::now() < d)
        && !raised()
    {
        for ((v, &l), &h) in x.iter_mut().zip(lo.iter()).zip(hi.iter()) {
            *v = v.max(l).min(h);
        }
        let cands = candidates(&x, integer_cols, tol);
        let pick = match rule {
            DiveRule::Fractional => cands
                .iter()
                .min_by(|a, b| a.fractionality().total_cmp(&b.fractionality())),
            // Largest fractional part first (ties: lowest column), rounded up.
            DiveRule::Up => cands.iter().rev().max_by(|a, b| a.frac.total_cmp(&b.frac)),
        };
        let Some(c) = pick else {
            out.point = Some(x);
            return out;
        };
        let j = c.col;
        let (old_lo, old_hi) = (lo[j], hi[j]);
        let first_up = match rule {
            DiveRule::Fractional => c.frac >= 0.5,
            DiveRule::Up => true,
        };
        let mut next = None;
        for up in [first_up, !first_up] {
            if (out.solves as usize) >= max_solves {
                break;
            }
            lo[j] = old_lo;
            hi[j] = old_hi;
            if up {
                lo[j] = c.value.ceil();
            } else {
                hi[j] = c.value.floor();
            }
            let r = relax.solve(&lo, &hi);
            out.solves += 1;
            out.iterations += r.iterations;
            match r.status {
                RelaxStatus::Optimal => {
                    next = Some(r);
                    break;
                }
                // At or above the cutoff: the dive cannot find an improving point.
                RelaxStatus::CutOff => return out,
                _ => {}
            }
        }
        match next {
            Some(r) if r.objective < cutoff => x = r.x,
            _ => return out,
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::relaxation::RelaxResult;

    /// min −Σ x_j over 0 ≤ x ≤ 1 with Σ x ≤ 1.5 (a toy relaxation solved in closed form by
    /// filling columns in order).
    struct Toy;
    impl Relaxation for Toy {
        fn solve(&mut self, lo: &[f64], hi: &[f64]) -> RelaxResult {
            let mut x: Vec<f64> = lo.to_vec();
            let mut room = 1.5 - lo.iter().sum::<f64>();
            if room < -1e-12 || lo.iter().zip(hi).any(|(l, h)| l > h) {
                return RelaxResult {
                    status: RelaxStatus::Infeasible,
                    x: vec![],
                    objective: f64::NAN,
                    bound: f64::NAN,
                    almost: false,
                    iterations: 1,
                    reduced_costs: Vec::new(),
                };
            }
            for j in 0..x.len() {
                let add = (hi[j] - x[j]).min(room).max(0.0);
                x[j] += add;
                room -= add;
            }
            RelaxResult {
                status: RelaxStatus::Optimal,
                objective: -x.iter().sum::<f64>(),
                bound: -x.iter().sum::<f64>(),
                x,
                almost: false,
                iterations: 1,
                reduced_costs: Vec::new(),
            }
        }
    }

    #[test]
    fn rounding() {
        let x = [0.4, 2.6, 0.3];
        assert_eq!(round_integers(&x, &[0, 1]), vec![0.0, 3.0, 0.3]);
    }

    fn params<'a>(
        lo: &'a [f64],
        hi: &'a [f64],
        x: &'a [f64],
        max_solves: usize,
        cutoff: f64,
    ) -> DiveParams<'a> {
        DiveParams {
            lo,
            hi,
            x,
            integer_cols: &[0, 1],
            integrality_tol: 1e-6,
            max_solves,
            cutoff,
            deadline: None,
            interrupt: None,
            rule: DiveRule::Fractional,
        }
    }

    #[test]
    fn dive_reaches_an_integral_point() {
        let lo = vec![0.0; 3];
        let hi = vec![1.0; 3];
        let mut toy = Toy;
        let root = toy.solve(&lo, &hi);
        assert_eq!(root.x, vec![1.0, 0.5, 0.0]);
        let out = fractional_dive(&mut toy, &params(&lo, &hi, &root.x, 10, 0.0));
        let p = out.point.expect("integral point");
        // x1 = 0.5 rounds up → (0.5, 1, 0); x0 = 0.5 up is infeasible, so it backtracks down.
        assert_eq!(p, vec![0.0, 1.0, 0.5]);
        assert_eq!(out.solves, 3);
        // The budget stops it early.
        let out = fractional_dive(&mut toy, &params(&lo, &hi, &root.x, 2, 0.0));
        assert!(out.point.is_none());
        // A cutoff below every relaxation value stops the dive.
        let out = fractional_dive(&mut toy, &params(&lo, &hi, &root.x, 10, -5.0));
        assert!(out.point.is_none());
    }
}

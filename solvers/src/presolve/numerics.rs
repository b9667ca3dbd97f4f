//! Tolerances and the one place where a derived bound is applied to a column.
//!
//! Every derived bound is first **widened** by a small safety margin proportional to the
//! magnitude of the terms it was computed from (cancellation in floating point can only make
//! a bound look tighter than it is, never looser after widening), then rounded **outward by a
//! tolerance and inward to the integers** for integral columns (`⌊u + 10⁻⁶⌋`, `⌈l − 10⁻⁶⌉`).
//! Tiny improvements of continuous bounds are skipped (they cost rounds and buy nothing), and
//! bounds larger than [`MAX_BOUND`] in magnitude are never introduced. Crossing bounds
//! (`lo > hi`) are an infeasibility only when they cross by more than [`CROSS_TOL`] (relative);
//! smaller crossings are rounding noise and are clamped.

use thiserror::Error;

/// The model was proven infeasible; `reason` names the row or column.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("infeasible: {reason}")]
pub struct Infeasible {
    /// What proved it (row provenance or column name and the bounds involved).
    pub reason: String,
}

/// Relative safety margin added to every derived bound (`10⁻⁹ · (1 + |rhs| + Σ|aⱼ·bⱼ|)`).
pub(crate) const REL_EPS: f64 = 1e-9;
/// Integrality tolerance used when rounding a derived bound of an integral column.
pub(crate) const INT_TOL: f64 = 1e-6;
/// Bounds may cross by this much (relative to `max(1, |bound|)`) before it is an infeasibility.
pub(crate) const CROSS_TOL: f64 = 1e-7;
/// Row feasibility tolerance (relative to `max(1, |side|)`), as the solvers use.
pub(crate) const FEAS_TOL: f64 = 1e-6;
/// Derived bounds beyond this magnitude are not introduced (useless and badly scaled).
pub(crate) const MAX_BOUND: f64 = 1e9;
/// A continuous bound is only tightened by more than this fraction of `max(1, width)`.
pub(crate) const CONT_MIN_STEP: f64 = 1e-3;

/// What a column looks like to the propagation: integral or not, and its name for messages.
pub(crate) struct ColInfo<'a> {
    pub integral: bool,
    pub name: &'a str,
}

/// True when tightening a continuous bound from `old` to `new` (the other side of the column
/// is `other`) is worth it: the step exceeds [`CONT_MIN_STEP`] of `max(1, width)`, or `old` is
/// infinite. The one test used by propagation and probing.
pub(crate) fn worth_tightening(old: f64, new: f64, other: f64) -> bool {
    if !old.is_finite() {
        return true;
    }
    let width = if other.is_finite() {
        (old - other).abs()
    } else {
        old.abs()
    };
    (old - new).abs() > CONT_MIN_STEP * width.max(1.0)
}

/// Applies a derived upper bound `cand` (already widened) to column `j`. Returns whether the
/// bound changed; an error when it proves the column's domain empty.
pub(crate) fn tighten_hi(
    j: usize,
    cand: f64,
    lo: &mut [f64],
    hi: &mut [f64],
    col: &ColInfo<'_>,
    why: &dyn Fn() -> String,
) -> Result<bool, Infeasible> {
    if cand.is_nan() || cand >= hi[j] || cand > MAX_BOUND {
        return Ok(false);
    }
    let mut cand = if cand < -MAX_BOUND {
        // Only useful if it proves infeasibility.
        if lo[j] > cand + CROSS_TOL * cand.abs() {
            cand
        } else {
            return Ok(false);
        }
    } else {
        cand
    };
    if col.integral {
        cand = (cand + INT_TOL).floor() + 0.0; // `+ 0.0` turns −0 into 0
        if cand >= hi[j] {
            return Ok(false);
        }
    } else if !worth_tightening(hi[j], cand, lo[j]) && cand >= lo[j] {
        return Ok(false);
    }
    if cand < lo[j] {
        if col.integral || lo[j] - cand > CROSS_TOL * lo[j].abs().max(1.0) {
            return Err(Infeasible {
                reason: format!(
                    "column `{}` must satisfy {} ≤ x ≤ {} ({})",
                    col.name,
                    lo[j],
                    cand,
                    why()
                ),
            });
        }
        cand = lo[j];
    }
    hi[j] = cand;
    Ok(true)
}

/// Applies a derived lower bound `cand` (already widened) to column `j`; see [`tighten_hi`].
pub(crate) fn tighten_lo(
    j: usize,
    cand: f64,
    lo: &mut [f64],
    hi: &mut [f64],
    col: &ColInfo<'_>,
    why: &dyn Fn() -> String,
) -> Result<bool, Infeasible> {
    if cand.is_nan() || cand <= lo[j] || cand < -MAX_BOUND {
        return Ok(false);
    }
    let mut cand = if cand > MAX_BOUND {
        if hi[j] < cand - CROSS_TOL * cand.abs() {
            cand
        } else {
            return Ok(false);
        }
    } else {
        cand
    };
    if col.integral {
        cand = (cand - INT_TOL).ceil() + 0.0;
        if cand <= lo[j] {
            return Ok(false);
        }
    } else if !worth_tightening(lo[j], cand, hi[j]) && cand <= hi[j] {
        return Ok(false);
    }
    if cand > hi[j] {
        if col.integral || cand - hi[j] > CROSS_TOL * hi[j].abs().max(1.0) {
            return Err(Infeasible {
                reason: format!(
                    "column `{}` must satisfy {} ≤ x ≤ {} ({})",
                    col.name,
                    cand,
                    hi[j],
                    why()
                ),
            });
        }
        cand = hi[j];
    }
    lo[j] = cand;
    Ok(true)
}

/// Rounds the bounds of an integral column inward (`⌈lo − 10⁻⁶⌉`, `⌊hi + 10⁻⁶⌋`).
pub(crate) fn round_integral(lo: f64, hi: f64) -> (f64, f64) {
    let l = if lo.is_finite() {
        (lo - INT_TOL).ceil() + 0.0
    } else {
        lo
    };
    let h = if hi.is_finite() {
        (hi + INT_TOL).floor() + 0.0
    } else {
        hi
    };
    (l, h)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn info(integral: bool) -> ColInfo<'static> {
        ColInfo {
            integral,
            name: "x",
        }
    }

    #[test]
    fn integral_bounds_round_inward_with_tolerance() {
        let (mut lo, mut hi) = (vec![0.0], vec![10.0]);
        let why = || String::from("test");
        assert!(tighten_hi(0, 2.9999999, &mut lo, &mut hi, &info(true), &why).unwrap());
        assert_eq!(hi[0], 3.0);
        assert!(tighten_hi(0, 2.5, &mut lo, &mut hi, &info(true), &why).unwrap());
        assert_eq!(hi[0], 2.0);
        assert!(tighten_lo(0, 0.0000001, &mut lo, &mut hi, &info(true), &why).is_ok());
        assert_eq!(lo[0], 0.0);
        assert!(tighten_lo(0, 3.5, &mut lo, &mut hi, &info(true), &why).is_err());
    }

    #[test]
    fn continuous_crossing_by_noise_is_clamped() {
        let (mut lo, mut hi) = (vec![1.0], vec![5.0]);
        let why = || String::from("test");
        assert!(tighten_hi(0, 1.0 - 1e-9, &mut lo, &mut hi, &info(false), &why).unwrap());
        assert_eq!(hi[0], 1.0);
        let (mut lo, mut hi) = (vec![1.0], vec![5.0]);
        assert!(tighten_hi(0, 0.99, &mut lo, &mut hi, &info(false), &why).is_err());
        // A tiny improvement is skipped.
        let (mut lo, mut hi) = (vec![0.0], vec![5.0]);
        assert!(!tighten_hi(0, 5.0 - 1e-6, &mut lo, &mut hi, &info(false), &why).unwrap());
        assert_eq!(hi[0], 5.0);
        // A huge bound is never introduced.
        let (mut lo, mut hi) = (vec![0.0], vec![f64::INFINITY]);
        assert!(!tighten_hi(0, 1e12, &mut lo, &mut hi, &info(false), &why).unwrap());
    }
}

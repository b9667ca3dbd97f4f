//! Coefficient tightening of big-M rows (Savelsbergh's rule, SCIP's `consdataTightenCoefs`).
//!
//! Take a one-sided row `Σ aⱼ xⱼ ≤ b` whose maximum activity `maxact` over the box is finite and
//! exceeds `b` (the row is not redundant), and an integral column `z ∈ {l, l+1}` in it (a binary,
//! typically the indicator of a big-M row).
//!
//! * `a_z > 0`: with `z = l` the rest of the row can reach at most `maxact − a_z·u`, so if
//!   `d = b − (maxact − a_z) > 0` the row is slack by `d` there. Replacing
//!   `a_z ← a_z − d`, `b ← b − d·u` keeps the row identical at `z = u` and still redundant at
//!   `z = l`: the integer points of the box are unchanged, the relaxation is tighter.
//! * `a_z < 0`: symmetrically, if `d = −a_z − (maxact − b) > 0`, then `a_z ← a_z + d`,
//!   `b ← b + d·l`.
//!
//! For the big-M row `a·x + M z ≤ b + M` of `z = 1 ⇒ a·x ≤ b` this shrinks `M` to
//! `max over the box of a·x − b`, i.e. to what the (propagated) bounds of `x` allow. `maxact − b`
//! is invariant under each step, so the columns are processed one after another with the updated
//! `maxact`. `≥` rows are handled by negation; ranged and equality rows are left alone.
//! A safety margin `ε = 10⁻⁹·(1 + |b| + Σ|aⱼ bⱼ|)` is kept: `d − ε` is used, which is valid for
//! any smaller step.

use super::numerics::REL_EPS;
use super::propagator::activity;
use modeling::Row;

/// Tightens the coefficients of one row in place over the box `[lo, hi]`; returns how many
/// coefficients changed.
pub(crate) fn tighten_row(row: &mut Row, lo: &[f64], hi: &[f64], integral: &[bool]) -> usize {
    let upper = row.hi.is_finite() && row.lo == f64::NEG_INFINITY;
    let lower = row.lo.is_finite() && row.hi == f64::INFINITY;
    if !upper && !lower {
        return 0;
    }
    let sign = if upper { 1.0 } else { -1.0 };
    let cols: Vec<usize> = row.coeffs.iter().map(|&(j, _)| j).collect();
    let mut vals: Vec<f64> = row.coeffs.iter().map(|&(_, a)| sign * a).collect();
    let mut b = sign * if upper { row.hi } else { row.lo };
    if cols.iter().any(|&j| j >= lo.len() || j >= hi.len()) {
        return 0;
    }
    let act = activity(&cols, &vals, lo, hi);
    if act.max_inf > 0 {
        return 0;
    }
    let mut maxact = act.max;
    if maxact <= b {
        return 0; // redundant: removed elsewhere
    }
    let eps = REL_EPS * (1.0 + b.abs() + act.scale);
    let old_m = row.origin.big_m;
    let mut new_m = old_m;
    let mut count = 0;
    for k in 0..cols.len() {
        let j = cols[k];
        let (l, u) = (lo[j], hi[j]);
        if !integral.get(j).copied().unwrap_or(false)
            || !l.is_finite()
            || !u.is_finite()
            || u - l != 1.0
        {
            continue;
        }
        let a = vals[k];
        let d = if a > 0.0 {
            b - (maxact - a)
        } else {
            -a - (maxact - b)
        };
        if d <= eps || d - eps <= 1e-9 * a.abs() {
            continue;
        }
        let step = d - eps;
        if a > 0.0 {
            vals[k] = a - step;
            b -= step * u;
            maxact -= step * u;
        } else {
            vals[k] = a + step;
            b += step * l;
            maxact += step * l;
        }
        if let Some(m) = old_m {
            if (a.abs() - m).abs() <= 1e-12 * m.abs().max(1.0) {
                new_m = Some(vals[k].abs());
            }
        }
        count += 1;
    }
    if count == 0 {
        return 0;
    }
    row.coeffs = cols
        .iter()
        .zip(&vals)
        .filter(|(_, &a)| a != 0.0)
        .map(|(&j, &a)| (j, sign * a))
        .collect();
    if upper {
        row.hi = b;
    } else {
        row.lo = -b;
    }
    row.origin.big_m = new_m;
    count
}

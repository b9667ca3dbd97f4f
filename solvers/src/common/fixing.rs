//! The fixed-integer problem, written once: branch-and-bound's repair of a rounded point and
//! outer approximation's subproblem `NLP(ŷ)` both fix every integer column at its rounded value
//! (clamped into the column's bounds) and solve the continuous rest.

use modeling::{Lowered, VarKind};

/// Bounds equal to `lo`, `hi` with every integer column fixed at its (rounded) value in `point`,
/// clamped into the bounds.
pub(crate) fn fix_integers(
    lo: &[f64],
    hi: &[f64],
    point: &[f64],
    integer_cols: &[usize],
) -> (Vec<f64>, Vec<f64>) {
    let (mut l, mut h) = (lo.to_vec(), hi.to_vec());
    for &j in integer_cols {
        if let Some(&v) = point.get(j) {
            let v = v.round().clamp(lo[j], hi[j]);
            l[j] = v;
            h[j] = v;
        }
    }
    (l, h)
}

/// A copy of `l` with every integer column fixed by [`fix_integers`] at its value in `y` (one
/// value per column; only integral columns are read) and integrality dropped.
pub(crate) fn fixed_copy(l: &Lowered, y: &[f64]) -> Lowered {
    let integer_cols: Vec<usize> = (0..l.columns.len())
        .filter(|&j| l.columns[j].kind.is_integral())
        .collect();
    let lo: Vec<f64> = l.columns.iter().map(|c| c.lo).collect();
    let hi: Vec<f64> = l.columns.iter().map(|c| c.hi).collect();
    let (lo, hi) = fix_integers(&lo, &hi, y, &integer_cols);
    let mut f = l.clone();
    for &j in &integer_cols {
        let c = &mut f.columns[j];
        c.lo = lo[j];
        c.hi = hi[j];
        c.kind = VarKind::Continuous;
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixing() {
        let x = [0.4, 2.6, 0.3];
        let (l, h) = fix_integers(&[0.0, 0.0, 0.0], &[1.0, 2.0, 1.0], &x, &[0, 1]);
        assert_eq!(l, vec![0.0, 2.0, 0.0]);
        assert_eq!(h, vec![0.0, 2.0, 1.0]);
    }
}

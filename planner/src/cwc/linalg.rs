//! A verified SVD for the small matrices of the wrench-cone code (at most 6 rows).
//!
//! nalgebra's implicit-shift SVD is tried first. It is not always accurate: on the rank-deficient
//! ray matrices of this module it has returned `U Σ Vᵀ` off by 9e-3, and on well-conditioned
//! random 6×4 matrices by up to 2e-9 in about 1 case in 1000 (the same family of problems as
//! dimforge/nalgebra issues #1072, #1172). So every nalgebra result is verified (reconstruction
//! and orthogonality to 1e-11 relative). A result that fails is recomputed by one-sided (Hestenes)
//! Jacobi rotations on `Mᵀ`. That fallback is the only hand-written decomposition here, and it
//! exists only because nalgebra's SVD fails the check. Its left basis is a product of rotations,
//! so it is orthogonal to rounding, null-space columns included. It is verified too. If both
//! fail, the caller gets an error, never a wrong basis.

use nalgebra::{DMatrix, DVector, SVD};

use crate::error::PlannerError;

/// Iteration cap for nalgebra's SVD (the default is unbounded).
const SVD_MAX_ITER: usize = 10_000;
/// Accepted relative reconstruction / orthogonality error of a decomposition.
const SVD_CHECK_TOL: f64 = 1e-11;
/// Sweep cap of the Jacobi fallback (it converges quadratically; 6×6 needs well under 10).
const JACOBI_MAX_SWEEPS: usize = 60;

/// The left half of an SVD of an `r × c` matrix `M`: a full orthogonal `U` (`r × r`) and the
/// singular values in descending order (`min(r, c)` of them), so `M Mᵀ = U diag(s², 0…) Uᵀ`.
#[derive(Debug, Clone)]
pub(crate) struct Svd {
    /// Left singular vectors (columns), a full `r × r` orthogonal matrix; the columns past the
    /// rank span the left null space.
    pub u: DMatrix<f64>,
    /// Singular values, descending.
    pub s: DVector<f64>,
}

impl Svd {
    /// Number of singular values above `rel_tol · s_max`.
    pub fn rank(&self, rel_tol: f64) -> usize {
        let smax = self.s.iter().copied().fold(0.0, f64::max);
        self.s.iter().filter(|&&x| x > rel_tol * smax).count()
    }

    /// The smallest singular value.
    pub fn smallest(&self) -> f64 {
        self.s.iter().copied().fold(f64::INFINITY, f64::min)
    }
}

/// nalgebra's SVD of `m` (padded with zero columns so that `U` is square), if it verifies.
fn nalgebra_svd(m: &DMatrix<f64>) -> Option<Svd> {
    let (r, c) = m.shape();
    let cols = c.max(r);
    let padded = DMatrix::from_fn(r, cols, |i, j| if j < c { m[(i, j)] } else { 0.0 });
    let s = SVD::try_new(padded.clone(), true, true, 5.0 * f64::EPSILON, SVD_MAX_ITER)?;
    let u = s.u?;
    let v_t = s.v_t?;
    let sv = s.singular_values;
    let recon = &u * DMatrix::from_diagonal(&sv) * &v_t;
    let ok = (recon - &padded).amax() <= SVD_CHECK_TOL
        && (u.transpose() * &u - DMatrix::identity(r, r)).amax() <= SVD_CHECK_TOL
        && (&v_t * v_t.transpose() - DMatrix::identity(r, r)).amax() <= SVD_CHECK_TOL
        && sv.iter().all(|x| x.is_finite() && *x >= 0.0);
    ok.then(|| Svd {
        u,
        s: DVector::from_iterator(r.min(c), sv.iter().copied().take(r.min(c))),
    })
}

/// One-sided Jacobi on `A = Mᵀ`: rotate pairs of columns of `A` until they are orthogonal.
/// The accumulated rotation `V` (`r × r`) holds the left singular vectors of `M`. The column
/// norms of `A V` are the singular values.
fn jacobi_svd(m: &DMatrix<f64>) -> Option<Svd> {
    let (r, c) = m.shape();
    let mut a = m.transpose(); // c × r
    let mut v = DMatrix::<f64>::identity(r, r);
    // Columns below this squared norm are numerically zero (rank deficiency) and not rotated.
    let negligible = (f64::EPSILON * a.norm()).powi(2);
    for _ in 0..JACOBI_MAX_SWEEPS {
        let mut rotated = false;
        for p in 0..r {
            for q in (p + 1)..r {
                let alpha = a.column(p).norm_squared();
                let beta = a.column(q).norm_squared();
                let gamma = a.column(p).dot(&a.column(q));
                if alpha <= negligible
                    || beta <= negligible
                    || gamma.abs() <= f64::EPSILON * (alpha * beta).sqrt()
                {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let cs = 1.0 / (1.0 + t * t).sqrt();
                let sn = cs * t;
                for mat in [&mut a, &mut v] {
                    for i in 0..mat.nrows() {
                        let (x, y) = (mat[(i, p)], mat[(i, q)]);
                        mat[(i, p)] = cs * x - sn * y;
                        mat[(i, q)] = sn * x + cs * y;
                    }
                }
            }
        }
        if !rotated {
            let norms: Vec<f64> = (0..r).map(|j| a.column(j).norm()).collect();
            let mut order: Vec<usize> = (0..r).collect();
            order.sort_by(|&x, &y| norms[y].total_cmp(&norms[x]));
            let u = DMatrix::from_fn(r, r, |i, j| v[(i, order[j])]);
            let s = DVector::from_fn(r.min(c), |k, _| norms[order[k]]);
            // Verify: Uᵀ M has orthogonal rows of the claimed norms, U orthogonal.
            let b = u.transpose() * m;
            let gram = &b * b.transpose();
            let mut expected = DMatrix::zeros(r, r);
            for k in 0..r.min(c) {
                expected[(k, k)] = s[k] * s[k];
            }
            let ok = (gram - expected).amax() <= SVD_CHECK_TOL
                && (u.transpose() * &u - DMatrix::identity(r, r)).amax() <= SVD_CHECK_TOL;
            return ok.then_some(Svd { u, s });
        }
    }
    None
}

/// A verified SVD of a non-empty finite matrix with at most a handful of rows (module docs).
pub(crate) fn svd(m: &DMatrix<f64>) -> Result<Svd, PlannerError> {
    let (r, c) = m.shape();
    if m.is_empty() {
        return Err(PlannerError::CwcNumerical {
            message: "SVD of an empty matrix".into(),
        });
    }
    if !m.iter().all(|x| x.is_finite()) {
        return Err(PlannerError::CwcNumerical {
            message: format!("SVD of a {r}x{c} matrix with non-finite entries"),
        });
    }
    let scale = m.amax();
    if scale == 0.0 {
        return Ok(Svd {
            u: DMatrix::identity(r, r),
            s: DVector::zeros(r.min(c)),
        });
    }
    let scaled = m / scale;
    let mut result = nalgebra_svd(&scaled).or_else(|| jacobi_svd(&scaled));
    if let Some(s) = result.as_mut() {
        s.s *= scale;
    }
    result.ok_or_else(|| PlannerError::CwcNumerical {
        message: format!("no accurate SVD of a {r}x{c} matrix could be computed"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Unit friction-pyramid rays of one contact in a working frame with L = 1 mm: rank 3 plus
    /// rounding noise. nalgebra's SVD reconstructs this matrix only to 8.7e-3.
    #[allow(clippy::excessive_precision)] // the 17-digit values as printed by the failing run
    fn bad_for_nalgebra() -> DMatrix<f64> {
        let a = 6.24695047554424288e-1;
        let (b, b2, b3) = (
            3.12347523777212199e-1,
            3.12347523777211977e-1,
            3.12347523777212421e-1,
        );
        let (c, c2, c3) = (
            5.41001780800459353e-1,
            5.41001780800459464e-1,
            5.41001780800459131e-1,
        );
        let z = 7.80868809443030276e-1;
        let n = 5.54840660131383086e-15;
        #[rustfmt::skip]
        let m = DMatrix::from_row_slice(6, 6, &[
            a, b, -b2, -a, -b3, b,
            0.0, c, c2, 7.65030790430729305e-17, -c3, -c,
            z, z, z, z, z, z,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            n, n, 0.0, -n, -n, -1.10968132026276617e-14,
        ]);
        m
    }

    #[test]
    fn recovers_from_an_inaccurate_nalgebra_svd() {
        let m = bad_for_nalgebra();
        assert!(
            nalgebra_svd(&m).is_none(),
            "nalgebra's SVD got accurate on this matrix"
        );
        let s = svd(&m).unwrap();
        assert_eq!(s.rank(1e-9), 3);
        let null = s.u.columns(3, 3);
        assert!((null.transpose() * &m).amax() < 1e-13);
        assert!((s.u.transpose() * &s.u - DMatrix::identity(6, 6)).amax() < 1e-14);
    }

    #[test]
    fn jacobi_matches_nalgebra_where_nalgebra_is_accurate() {
        let mut seed = 5u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut fallbacks = 0;
        for trial in 0..3000 {
            let (r, c) = (1 + trial % 6, 1 + (trial / 6) % 9);
            let m = DMatrix::from_fn(r, c, |_, _| rnd());
            let j = jacobi_svd(&m).unwrap();
            match nalgebra_svd(&m) {
                Some(n) => {
                    assert!((&n.s - &j.s).amax() < 1e-12, "{r}x{c}: {} vs {}", n.s, j.s)
                }
                None => fallbacks += 1,
            }
            let s = svd(&m).unwrap();
            // ‖Mᵀ u_k‖ = s_k for every column of U (0 past min(r, c)).
            for k in 0..r {
                let want = if k < s.s.len() { s.s[k] } else { 0.0 };
                assert!(((m.transpose() * s.u.column(k)).norm() - want).abs() < 1e-12);
            }
        }
        assert!(fallbacks < 30, "{fallbacks} fallbacks");
    }

    #[test]
    fn zero_and_bad_matrices() {
        let s = svd(&DMatrix::zeros(3, 2)).unwrap();
        assert_eq!(s.rank(1e-9), 0);
        assert!(svd(&DMatrix::zeros(0, 3)).is_err());
        let mut m = DMatrix::identity(2, 2);
        m[(0, 1)] = f64::NAN;
        assert!(svd(&m).is_err());
    }
}

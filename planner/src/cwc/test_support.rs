//! Test helpers for the CWC module: the LittleDog nominal stance, a deterministic random number
//! generator, and two methods independent of the double description — a Lawson–Hanson
//! non-negative least-squares membership test and a brute-force facet enumeration.

use nalgebra::{DMatrix, DVector, Vector3, Vector6};

use super::linalg::svd;
use super::rays::Contact;

/// LittleDog mass (kg), FORMULATION.md §1.
pub const MASS: f64 = 2.7464;
/// Nominal CoM height above the feet (m), §1.
pub const COM_HEIGHT: f64 = 0.1305;

/// Nominal LittleDog feet FL, FR, BL, BR on flat ground (§10).
pub fn little_dog_feet() -> [Vector3<f64>; 4] {
    [
        Vector3::new(0.0667, 0.0735, 0.0),
        Vector3::new(0.0667, -0.0735, 0.0),
        Vector3::new(-0.0667, 0.0735, 0.0),
        Vector3::new(-0.0667, -0.0735, 0.0),
    ]
}

/// The diagonal pair {FR, BL} (indices into [`little_dog_feet`]).
pub fn diagonal_pair() -> Vec<usize> {
    vec![1, 2]
}

/// Contacts at the given legs of the nominal stance, all with normal `n` and friction `mu`.
pub fn stance(legs: &[usize], mu: f64, n: &Vector3<f64>) -> Vec<Contact> {
    let feet = little_dog_feet();
    legs.iter()
        .map(|&l| Contact::new(feet[l], *n, mu))
        .collect()
}

/// The centroid of the given legs' feet.
pub fn centroid(legs: &[usize]) -> Vector3<f64> {
    let feet = little_dog_feet();
    legs.iter().map(|&l| feet[l]).sum::<Vector3<f64>>() / legs.len() as f64
}

/// A small deterministic linear congruential generator (Knuth's MMIX constants).
pub struct Lcg(u64);

impl Lcg {
    /// Seeded generator.
    pub fn new(seed: u64) -> Self {
        Lcg(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0x2545_F491_4F6C_DD1D)
    }

    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

/// Least squares on the columns `cols` of `r`: `argmin ‖r_P z − w‖` (by SVD).
fn lstsq(r: &DMatrix<f64>, cols: &[usize], w: &DVector<f64>) -> DVector<f64> {
    // Householder QR least squares (the passive columns are independent): R z = Qᵀ w.
    let sub = DMatrix::from_fn(r.nrows(), cols.len(), |i, j| r[(i, cols[j])]);
    let qr = sub.qr();
    let qtw = qr.q().transpose() * w;
    qr.r().solve_upper_triangular(&qtw).unwrap()
}

/// Lawson–Hanson NNLS: `argmin_{x ≥ 0} ‖R x − w‖`, R = [rays]. Returns `x`.
pub fn nnls(rays: &[Vector6<f64>], w: &Vector6<f64>) -> DVector<f64> {
    let n = rays.len();
    let r = DMatrix::from_fn(6, n, |i, j| rays[j][i]);
    let w = DVector::from_column_slice(w.as_slice());
    let mut x = DVector::zeros(n);
    let mut passive: Vec<usize> = Vec::new();
    let scale = r.amax() * w.amax().max(1.0);
    for _ in 0..(10 * n + 10) {
        let grad = r.transpose() * (&w - &r * &x);
        let candidate = (0..n)
            .filter(|j| !passive.contains(j))
            .max_by(|&a, &b| grad[a].total_cmp(&grad[b]));
        let Some(j) = candidate else { break };
        if grad[j] <= 1e-13 * scale {
            break;
        }
        passive.push(j);
        loop {
            let zp = lstsq(&r, &passive, &w);
            if zp.iter().all(|&v| v > 0.0) {
                x.fill(0.0);
                for (k, &c) in passive.iter().enumerate() {
                    x[c] = zp[k];
                }
                break;
            }
            let mut alpha = f64::INFINITY;
            for (k, &c) in passive.iter().enumerate() {
                if zp[k] <= 0.0 {
                    alpha = alpha.min(x[c] / (x[c] - zp[k]));
                }
            }
            for (k, &c) in passive.iter().enumerate() {
                x[c] += alpha * (zp[k] - x[c]);
            }
            passive.retain(|&c| x[c] > 1e-15);
            for c in 0..n {
                if !passive.contains(&c) {
                    x[c] = 0.0;
                }
            }
            if passive.is_empty() {
                break;
            }
        }
    }
    x
}

/// `true` if `w` is a non-negative combination of `rays` up to a residual of
/// `rel_tol·max(1, ‖w‖)`.
pub fn nnls_member(rays: &[Vector6<f64>], w: &Vector6<f64>, rel_tol: f64) -> bool {
    let x = nnls(rays, w);
    let mut fit = Vector6::zeros();
    for (r, &l) in rays.iter().zip(x.iter()) {
        fit += r * l;
    }
    assert!(x.iter().all(|&l| l >= 0.0));
    (fit - w).norm() <= rel_tol * w.norm().max(1.0)
}

/// All facets by brute force: for every set of `d − 1` rays that, together with the equality
/// rows, has rank 5, the normal orthogonal to them is a facet if every ray lies on one side.
pub fn brute_force_facets(rays: &[Vector6<f64>], equalities: &DMatrix<f64>) -> Vec<Vector6<f64>> {
    let unit: Vec<Vector6<f64>> = rays.iter().map(|r| r.normalize()).collect();
    let k = equalities.nrows();
    let d = 6 - k;
    let mut out: Vec<Vector6<f64>> = Vec::new();
    let mut subset: Vec<usize> = (0..d - 1).collect();
    let n = unit.len();
    if d - 1 > n {
        return out;
    }
    loop {
        // Columns: the subset's rays, the equality rows, and a zero column (full 6×6 U).
        let m = DMatrix::from_fn(6, 6, |i, j| {
            if j < d - 1 {
                unit[subset[j]][i]
            } else if j < 5 {
                equalities[(j - (d - 1), i)]
            } else {
                0.0
            }
        });
        let svd = svd(&m).unwrap();
        let s = &svd.s;
        let mut order: Vec<usize> = (0..6).collect();
        order.sort_by(|&a, &b| s[b].total_cmp(&s[a]));
        if s[order[4]] > 1e-7 * s[order[0]] {
            let u = &svd.u;
            let mut a = Vector6::from_iterator(u.column(order[5]).iter().copied());
            let vals: Vec<f64> = unit.iter().map(|r| a.dot(r)).collect();
            let max = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let min = vals.iter().copied().fold(f64::INFINITY, f64::min);
            let side = if max <= 1e-9 {
                Some(1.0)
            } else if min >= -1e-9 {
                Some(-1.0)
            } else {
                None
            };
            if let Some(sign) = side {
                a *= sign;
                if !out.iter().any(|b| (b - a).norm() < 1e-7) {
                    out.push(a);
                }
            }
        }
        // Next combination of d − 1 out of n.
        let mut i = d - 1;
        loop {
            if i == 0 {
                return out;
            }
            i -= 1;
            if subset[i] < n - (d - 1 - i) {
                subset[i] += 1;
                for j in i + 1..d - 1 {
                    subset[j] = subset[j - 1] + 1;
                }
                break;
            }
        }
    }
}

/// `true` if the rows of `a` and the vectors `b` are the same set (each within `tol`).
pub fn same_row_sets(a: &DMatrix<f64>, b: &[Vector6<f64>], tol: f64) -> bool {
    if a.nrows() != b.len() {
        return false;
    }
    a.row_iter().all(|r| {
        let v = Vector6::from_iterator(r.iter().copied());
        b.iter().any(|x| (x - v).norm() < tol)
    })
}

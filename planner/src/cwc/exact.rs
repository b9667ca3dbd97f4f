//! The double-description method in exact integer arithmetic: the last-resort fallback of the
//! cone computation (see the `cone` module, "Fallback chain").
//!
//! The floating-point generators (unit vectors in the whitened span coordinates, `|g| ≤ 1`) are
//! rounded to 52 fractional bits, `G_j = round(2⁵² g_j) ∈ Z^d` — a relative perturbation of
//! about 1e-16, the size of the rounding already present in the data. For these integer
//! generators the facets are computed **exactly**: every sign test `aᵀG > 0`, `= 0`, `< 0` is
//! decided without tolerance, so the zero sets, the combinatorial adjacency test and therefore
//! the facet list are exact for the rounded data (no facet is missing, none is spurious).
//!
//! The algorithm is the one of the `double_description` module, fraction-free: the starting
//! simplex rays are the cofactor vectors of the basis (each orthogonal to `d − 1` basis
//! generators, computed with Bareiss determinants), a new ray is `(a₊ᵀy) a₋ − (a₋ᵀy) a₊`, and
//! every ray is divided by the gcd of its entries so the integers stay at the size of the
//! `d × d` minors (a few hundred bits). Arbitrary-precision integers are `num-bigint`'s; the
//! algorithm itself is hand-written, because there is no maintained Rust crate for exact cdd.

use nalgebra::DVector;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{Signed, ToPrimitive, Zero};

use crate::error::PlannerError;

/// Fractional bits kept when the generators are rounded to integers.
const FRACTION_BITS: i32 = 52;

/// An exact polar ray: integer facet normal and the generators it is tight on.
struct ExactRay {
    normal: Vec<BigInt>,
    zeros: Vec<bool>,
}

fn dot(a: &[BigInt], b: &[BigInt]) -> BigInt {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Divides a vector by the gcd of its entries (no-op for the zero vector).
fn primitive(mut v: Vec<BigInt>) -> Vec<BigInt> {
    let g = v.iter().fold(BigInt::zero(), |g, x| g.gcd(x));
    if !g.is_zero() && g != BigInt::from(1) {
        for x in v.iter_mut() {
            *x /= &g;
        }
    }
    v
}

/// Determinant of a square integer matrix by Bareiss' fraction-free elimination.
fn det(mut m: Vec<Vec<BigInt>>) -> BigInt {
    let n = m.len();
    if n == 0 {
        return BigInt::from(1);
    }
    let mut sign = 1;
    let mut prev = BigInt::from(1);
    for k in 0..n {
        if m[k][k].is_zero() {
            let Some(p) = (k + 1..n).find(|&i| !m[i][k].is_zero()) else {
                return BigInt::zero();
            };
            m.swap(k, p);
            sign = -sign;
        }
        for i in k + 1..n {
            for j in k + 1..n {
                let v = (&m[i][j] * &m[k][k] - &m[i][k] * &m[k][j]) / &prev;
                m[i][j] = v;
            }
        }
        prev = m[k][k].clone();
    }
    let d = m[n - 1][n - 1].clone();
    if sign < 0 {
        -d
    } else {
        d
    }
}

/// A nonzero integer vector orthogonal to the `d − 1` rows of `rows` (each of length `d`), by
/// cofactors: `a_i = (−1)^i det(rows without column i)`. Zero if the rows are dependent.
fn cofactor_normal(rows: &[&Vec<BigInt>], d: usize) -> Vec<BigInt> {
    (0..d)
        .map(|i| {
            let minor: Vec<Vec<BigInt>> = rows
                .iter()
                .map(|r| {
                    r.iter()
                        .enumerate()
                        .filter(|&(c, _)| c != i)
                        .map(|(_, x)| x.clone())
                        .collect()
                })
                .collect();
            let v = det(minor);
            if i % 2 == 1 {
                -v
            } else {
                v
            }
        })
        .collect()
}

/// An integer vector as a unit `f64` vector (entries shifted to at most 60 significant bits
/// first, so the conversion never overflows).
fn to_unit_f64(v: &[BigInt]) -> DVector<f64> {
    let bits = v.iter().map(|x| x.bits()).max().unwrap_or(0);
    let shift = bits.saturating_sub(60);
    let f = DVector::from_iterator(
        v.len(),
        v.iter().map(|x| {
            (x.abs() >> shift).to_f64().unwrap_or(0.0) * f64::from(x.signum().to_i8().unwrap_or(0))
        }),
    );
    let n = f.norm();
    if n > 0.0 {
        f / n
    } else {
        f
    }
}

/// Exact facets of `cone{g_j}` for generators spanning `R^d` (after rounding to 52 fractional
/// bits); `basis` lists `d` generators that are linearly independent (checked exactly). Returns
/// unit `f64` facet normals `a` with `aᵀ g_j ≤ 0`, or an empty list when the cone is `R^d`.
pub(crate) fn exact_cone_facets(
    gens: &[DVector<f64>],
    basis: &[usize],
) -> Result<Vec<DVector<f64>>, PlannerError> {
    let n = gens.len();
    let d = gens.first().map_or(0, |g| g.len());
    if d == 0 || basis.len() != d || basis.iter().any(|&b| b >= n) {
        return Err(PlannerError::CwcNumerical {
            message: format!(
                "exact double description: {n} generators of dimension {d} with a basis of {}",
                basis.len()
            ),
        });
    }
    let scale = 2f64.powi(FRACTION_BITS);
    let ints: Vec<Vec<BigInt>> = gens
        .iter()
        .map(|g| {
            g.iter()
                .map(|&x| BigInt::from((x * scale).round() as i64))
                .collect()
        })
        .collect();
    let mut rays = starting_simplex(&ints, basis)?;
    for j in 0..n {
        if !basis.contains(&j) {
            rays = add_generator(rays, &ints[j], j, d);
        }
    }
    Ok(rays.iter().map(|r| to_unit_f64(&r.normal)).collect())
}

/// The starting simplex: ray k is orthogonal to every basis generator but b_k, negative on b_k.
fn starting_simplex(ints: &[Vec<BigInt>], basis: &[usize]) -> Result<Vec<ExactRay>, PlannerError> {
    let (n, d) = (ints.len(), basis.len());
    let mut rays: Vec<ExactRay> = Vec::with_capacity(d);
    for k in 0..d {
        let others: Vec<&Vec<BigInt>> = basis
            .iter()
            .enumerate()
            .filter(|&(c, _)| c != k)
            .map(|(_, &b)| &ints[b])
            .collect();
        let mut a = primitive(cofactor_normal(&others, d));
        let v = dot(&a, &ints[basis[k]]);
        if v.is_zero() {
            return Err(PlannerError::CwcNumerical {
                message: "exact double description: the starting basis is singular after rounding"
                    .into(),
            });
        }
        if v.is_positive() {
            a = a.into_iter().map(|x| -x).collect();
        }
        let mut zeros = vec![false; n];
        for (c, &b) in basis.iter().enumerate() {
            if c != k {
                zeros[b] = true;
            }
        }
        rays.push(ExactRay { normal: a, zeros });
    }
    Ok(rays)
}

/// One double-description step: the rays of the cone after adding generator `y` (index `j`) in
/// dimension `d`: the rays negative or zero on `y` are kept, and every adjacent pair of a
/// positive and a negative ray gives a new ray on `y`'s hyperplane.
fn add_generator(rays: Vec<ExactRay>, y: &[BigInt], j: usize, d: usize) -> Vec<ExactRay> {
    let need = d.saturating_sub(2);
    let values: Vec<BigInt> = rays.iter().map(|r| dot(&r.normal, y)).collect();
    let mut created: Vec<ExactRay> = Vec::new();
    for p in (0..rays.len()).filter(|&i| values[i].is_positive()) {
        for q in (0..rays.len()).filter(|&i| values[i].is_negative()) {
            let common: Vec<bool> = rays[p]
                .zeros
                .iter()
                .zip(&rays[q].zeros)
                .map(|(a, b)| *a && *b)
                .collect();
            if common.iter().filter(|&&z| z).count() < need {
                continue;
            }
            let blocked = rays.iter().enumerate().any(|(k, r)| {
                k != p && k != q && common.iter().zip(&r.zeros).all(|(c, z)| !*c || *z)
            });
            if blocked {
                continue;
            }
            let combo: Vec<BigInt> = rays[q]
                .normal
                .iter()
                .zip(&rays[p].normal)
                .map(|(aq, ap)| aq * &values[p] - ap * &values[q])
                .collect();
            let mut zeros = common;
            zeros[j] = true;
            created.push(ExactRay {
                normal: primitive(combo),
                zeros,
            });
        }
    }
    let mut next: Vec<ExactRay> = Vec::with_capacity(rays.len() + created.len());
    for (i, mut r) in rays.into_iter().enumerate() {
        if values[i].is_positive() {
            continue;
        }
        if values[i].is_zero() {
            r.zeros[j] = true;
        }
        next.push(r);
    }
    next.extend(created);
    next
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(v: &[f64]) -> DVector<f64> {
        DVector::from_column_slice(v).normalize()
    }

    #[test]
    fn bareiss_determinants() {
        let m = |rows: &[&[i64]]| -> Vec<Vec<BigInt>> {
            rows.iter()
                .map(|r| r.iter().map(|&x| BigInt::from(x)).collect())
                .collect()
        };
        assert_eq!(det(m(&[&[2, 0], &[0, 3]])), BigInt::from(6));
        assert_eq!(det(m(&[&[0, 1], &[1, 0]])), BigInt::from(-1));
        assert_eq!(
            det(m(&[&[1, 2, 3], &[4, 5, 6], &[7, 8, 10]])),
            BigInt::from(-3)
        );
        assert_eq!(det(m(&[&[1, 2], &[2, 4]])), BigInt::zero());
    }

    #[test]
    fn square_pyramid_and_cube_cone_exactly() {
        let gens: Vec<_> = [
            [1.0, 0.0, 1.0],
            [0.0, 1.0, 1.0],
            [-1.0, 0.0, 1.0],
            [0.0, -1.0, 1.0],
            [0.0, 0.0, 1.0],
        ]
        .iter()
        .map(|g| unit(g))
        .collect();
        let f = exact_cone_facets(&gens, &[0, 1, 2]).unwrap();
        assert_eq!(f.len(), 4);
        for a in &f {
            assert!(gens.iter().all(|g| a.dot(g) <= 1e-15));
            assert_eq!(gens.iter().filter(|g| a.dot(g).abs() <= 1e-15).count(), 2);
        }
        let mut cube = Vec::new();
        for s in 0..8 {
            let c = |b: usize| if s >> b & 1 == 1 { 1.0 } else { -1.0 };
            cube.push(unit(&[c(0), c(1), c(2), 2.0]));
        }
        let f = exact_cone_facets(&cube, &[0, 1, 2, 4]).unwrap();
        assert_eq!(f.len(), 6);
    }

    #[test]
    fn bad_input_is_an_error() {
        let gens = vec![unit(&[1.0, 0.0]), unit(&[2.0, 0.0]), unit(&[0.0, 1.0])];
        assert!(exact_cone_facets(&gens, &[0, 1]).is_err());
        assert!(exact_cone_facets(&gens, &[0]).is_err());
        assert!(exact_cone_facets(&[], &[]).is_err());
    }
}

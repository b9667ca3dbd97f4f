//! The double-description method (Fukuda–Prodon) for a full-dimensional cone in `R^d`.
//!
//! Given generators `y_1..y_n` that span `R^d`, the facets of `C = cone{y_j}` are the extreme
//! rays of the polar cone `C° = {a : y_jᵀ a ≤ 0 ∀j}` (pointed, because `C` is full-dimensional).
//! The polar cone is built one constraint at a time (FORMULATION.md §4.1, "Double-description
//! sketch"):
//!
//! 1. start from `d` independent generators `B = [y_b1 … y_bd]`: the simplex cone `{a : Bᵀa ≤ 0}`
//!    has extreme rays the rows of `B⁻¹`, negated;
//! 2. insert each further generator `y`: split the current rays by the sign of `aᵀy`; keep the
//!    negative and zero ones, drop the positive ones, and for every *adjacent* pair
//!    `(a₋, a₊)` add `(a₊ᵀy) a₋ − (a₋ᵀy) a₊`, which is tight on `y`;
//! 3. adjacency is decided combinatorially: `Z(a₋) ∩ Z(a₊)` (the generators both are tight on)
//!    has at least `d − 2` elements and no third ray's zero set contains it.
//!
//! Zero sets are kept combinatorially (a new ray inherits `Z(a₋) ∩ Z(a₊) ∪ {y}`); numbers enter
//! only when a ray is classified against a newly inserted generator, with a tolerance on unit
//! vectors. There is no maintained Rust binding of cdd, so this is written by hand; the caller
//! verifies the result (every generator satisfies every facet, every facet is tight on `d − 1`
//! generators).

use nalgebra::{DMatrix, DVector};

use super::linalg::svd;
use crate::error::PlannerError;

/// A set of generator indices (a zero set), as a bit vector.
#[derive(Debug, Clone, PartialEq, Eq)]
struct IndexSet {
    words: Vec<u64>,
}

impl IndexSet {
    fn new(n: usize) -> Self {
        IndexSet {
            words: vec![0; n.div_ceil(64)],
        }
    }

    fn insert(&mut self, i: usize) {
        self.words[i / 64] |= 1u64 << (i % 64);
    }

    fn len(&self) -> usize {
        self.words.iter().map(|w| w.count_ones() as usize).sum()
    }

    fn intersection(&self, other: &Self) -> Self {
        IndexSet {
            words: self
                .words
                .iter()
                .zip(other.words.iter())
                .map(|(a, b)| a & b)
                .collect(),
        }
    }

    fn is_subset_of(&self, other: &Self) -> bool {
        self.words
            .iter()
            .zip(other.words.iter())
            .all(|(a, b)| a & !b == 0)
    }
}

/// One extreme ray of the polar cone under construction: a unit facet normal and the set of
/// inserted generators it is tight on.
#[derive(Debug, Clone)]
struct PolarRay {
    normal: DVector<f64>,
    zeros: IndexSet,
}

/// Picks `d` generators greedily, each maximising the smallest singular value of the chosen set,
/// so the starting simplex is as well conditioned as the data allows.
pub(crate) fn choose_basis(
    gens: &[DVector<f64>],
    d: usize,
    tol: f64,
) -> Result<Vec<usize>, PlannerError> {
    let mut basis: Vec<usize> = Vec::with_capacity(d);
    for _ in 0..d {
        let mut best: Option<(usize, f64)> = None;
        for j in 0..gens.len() {
            if basis.contains(&j) {
                continue;
            }
            let k = basis.len() + 1;
            let m = DMatrix::from_fn(d, k, |r, c| {
                let g = if c < basis.len() { basis[c] } else { j };
                gens[g][r]
            });
            // A candidate whose SVD cannot be computed accurately is skipped.
            let Ok(dec) = svd(&m) else { continue };
            let smallest = dec.smallest();
            let better = match best {
                None => true,
                Some((_, b)) => smallest > b,
            };
            if better {
                best = Some((j, smallest));
            }
        }
        match best {
            Some((j, s)) if s > tol => basis.push(j),
            _ => {
                return Err(PlannerError::CwcNumerical {
                    message: format!(
                        "cannot find {d} independent generators among {} (found {})",
                        gens.len(),
                        basis.len()
                    ),
                })
            }
        }
    }
    Ok(basis)
}

/// Facet normals (unit vectors `a` with `aᵀ y_j ≤ 0` for all generators) of the cone generated
/// by `gens`, which must be unit vectors of one dimension `d ≥ 1` spanning `R^d`.
///
/// `zero_tol` classifies `|aᵀy| ≤ zero_tol` as tight; `basis_tol` is the smallest acceptable
/// singular value of the starting basis. Returns an empty list when the cone is all of `R^d`.
pub(crate) fn cone_facets(
    gens: &[DVector<f64>],
    zero_tol: f64,
    basis_tol: f64,
) -> Result<Vec<DVector<f64>>, PlannerError> {
    let Some(first) = gens.first() else {
        return Err(PlannerError::CwcNumerical {
            message: "double description called without generators".into(),
        });
    };
    let d = first.len();
    if d == 0 || gens.iter().any(|g| g.len() != d) {
        return Err(PlannerError::CwcNumerical {
            message: "double description: generators of inconsistent or zero dimension".into(),
        });
    }
    let n = gens.len();
    let basis = choose_basis(gens, d, basis_tol)?;
    let b = DMatrix::from_fn(d, d, |r, c| gens[basis[c]][r]);
    let b_inv = b.try_inverse().ok_or_else(|| PlannerError::CwcNumerical {
        message: "the starting basis of the double description is singular".into(),
    })?;

    // Simplex cone: ray k is -(row k of B⁻¹), tight on every basis generator except b_k.
    let mut rays: Vec<PolarRay> = (0..d)
        .map(|k| {
            let normal = -b_inv.row(k).transpose();
            let normal = normal.normalize();
            let mut zeros = IndexSet::new(n);
            for (c, &g) in basis.iter().enumerate() {
                if c != k {
                    zeros.insert(g);
                }
            }
            PolarRay { normal, zeros }
        })
        .collect();

    for (j, y) in gens.iter().enumerate() {
        if !basis.contains(&j) {
            rays = insert_generator(rays, y, j, d, zero_tol)?;
        }
    }

    // Remove numerical duplicates (unit normals closer than 1e-12).
    let mut out: Vec<DVector<f64>> = Vec::with_capacity(rays.len());
    for r in rays {
        if !out.iter().any(|a| (a - &r.normal).norm() <= 1e-12) {
            out.push(r.normal);
        }
    }
    Ok(out)
}

/// One double-description step: the rays after inserting generator `y` (index `j`) in dimension
/// `d`: the rays not positive on `y` (beyond `zero_tol`) are kept, and every adjacent pair of a
/// positive and a negative ray gives a new unit ray on `y`'s hyperplane.
fn insert_generator(
    rays: Vec<PolarRay>,
    y: &DVector<f64>,
    j: usize,
    d: usize,
    zero_tol: f64,
) -> Result<Vec<PolarRay>, PlannerError> {
    let need = d.saturating_sub(2);
    let values: Vec<f64> = rays.iter().map(|r| r.normal.dot(y)).collect();
    let neg: Vec<usize> = (0..rays.len()).filter(|&i| values[i] < -zero_tol).collect();
    let pos: Vec<usize> = (0..rays.len()).filter(|&i| values[i] > zero_tol).collect();

    let mut created: Vec<PolarRay> = Vec::new();
    for &p in &pos {
        for &q in &neg {
            let common = rays[p].zeros.intersection(&rays[q].zeros);
            if common.len() < need {
                continue;
            }
            let blocked = rays
                .iter()
                .enumerate()
                .any(|(k, r)| k != p && k != q && common.is_subset_of(&r.zeros));
            if blocked {
                continue;
            }
            let combo = &rays[q].normal * values[p] - &rays[p].normal * values[q];
            let norm = combo.norm();
            if !(norm.is_finite() && norm > 0.0) {
                return Err(PlannerError::CwcNumerical {
                    message: format!(
                        "double description: degenerate combination while inserting generator {j}"
                    ),
                });
            }
            let mut zeros = common;
            zeros.insert(j);
            created.push(PolarRay {
                normal: combo / norm,
                zeros,
            });
        }
    }

    let mut next: Vec<PolarRay> = Vec::with_capacity(rays.len() + created.len());
    for (i, mut r) in rays.into_iter().enumerate() {
        if values[i] > zero_tol {
            continue;
        }
        if values[i] >= -zero_tol {
            r.zeros.insert(j);
        }
        next.push(r);
    }
    next.extend(created);
    Ok(next)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(v: &[f64]) -> DVector<f64> {
        DVector::from_column_slice(v).normalize()
    }

    fn check_facets(gens: &[DVector<f64>], facets: &[DVector<f64>]) {
        let d = gens[0].len();
        for a in facets {
            let mut tight = 0;
            for g in gens {
                let v = a.dot(g);
                assert!(v <= 1e-12, "generator violates facet by {v}");
                if v.abs() <= 1e-12 {
                    tight += 1;
                }
            }
            assert!(
                tight >= d - 1,
                "facet tight on {tight} < {} generators",
                d - 1
            );
        }
    }

    #[test]
    fn square_pyramid_has_four_facets() {
        let gens: Vec<_> = [
            [1.0, 0.0, 1.0],
            [0.0, 1.0, 1.0],
            [-1.0, 0.0, 1.0],
            [0.0, -1.0, 1.0],
        ]
        .iter()
        .map(|g| unit(g))
        .collect();
        let f = cone_facets(&gens, 1e-9, 1e-9).unwrap();
        assert_eq!(f.len(), 4);
        check_facets(&gens, &f);
    }

    #[test]
    fn interior_and_duplicate_generators_are_harmless() {
        let gens: Vec<_> = [
            [1.0, 0.0, 1.0],
            [0.0, 0.0, 1.0],
            [0.0, 1.0, 1.0],
            [-1.0, 0.0, 1.0],
            [1.0, 0.0, 1.0],
            [0.0, -1.0, 1.0],
            [0.5, 0.5, 1.0],
        ]
        .iter()
        .map(|g| unit(g))
        .collect();
        let f = cone_facets(&gens, 1e-9, 1e-9).unwrap();
        assert_eq!(f.len(), 4);
        check_facets(&gens, &f);
    }

    #[test]
    fn octagon_pyramid_and_cube_cone() {
        let gens: Vec<_> = (0..8)
            .map(|k| {
                let t = k as f64 * std::f64::consts::PI / 4.0;
                unit(&[t.cos(), t.sin(), 1.0])
            })
            .collect();
        let f = cone_facets(&gens, 1e-9, 1e-9).unwrap();
        assert_eq!(f.len(), 8);
        check_facets(&gens, &f);

        // Cone over a 3-cube in R^4: 8 generators, 6 facets, each tight on 4 generators.
        let mut cube = Vec::new();
        for s in 0..8 {
            let c = |b: usize| if s >> b & 1 == 1 { 1.0 } else { -1.0 };
            cube.push(unit(&[c(0), c(1), c(2), 2.0]));
        }
        let f = cone_facets(&cube, 1e-9, 1e-9).unwrap();
        assert_eq!(f.len(), 6);
        check_facets(&cube, &f);
    }

    #[test]
    fn whole_space_has_no_facets_and_half_space_has_one() {
        let gens: Vec<_> = [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]]
            .iter()
            .map(|g| unit(g))
            .collect();
        assert!(cone_facets(&gens, 1e-9, 1e-9).unwrap().is_empty());
        let half: Vec<_> = [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0]]
            .iter()
            .map(|g| unit(g))
            .collect();
        let f = cone_facets(&half, 1e-9, 1e-9).unwrap();
        assert_eq!(f.len(), 1);
        assert!((f[0][1] + 1.0).abs() < 1e-12, "{}", f[0]);
    }

    #[test]
    fn rank_deficient_generators_are_an_error_not_a_panic() {
        let gens = vec![unit(&[1.0, 0.0, 0.0]), unit(&[0.0, 1.0, 0.0])];
        assert!(matches!(
            cone_facets(&gens, 1e-9, 1e-9),
            Err(PlannerError::CwcNumerical { .. })
        ));
    }
}

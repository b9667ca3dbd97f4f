//! The cheap convexity check of a quadratic objective.
//!
//! The quadratic part's symmetric matrix `H` (with `xᵀHx` = the quadratic terms) is split into
//! connected blocks of variables (sums of squares of a few variables each, in practice), and each
//! block is factorised `H = LDLᵀ` with symmetric diagonal pivoting. A pivot below `−tol·scale`
//! proves `H` indefinite; `H` must be positive semidefinite for minimisation (negative for
//! maximisation). Cost: cubic in the largest block only.

use super::objective::ObjectiveSense;
use crate::algebra::blocks::connected_blocks;
use crate::algebra::expr::QuadExpr;
use crate::error::{ModelError, Result};
use crate::store::VarStore;
use indexmap::IndexMap;

/// Fails unless the quadratic part of `e` is convex (`sense` minimise) or concave (maximise);
/// the error names the first variables of the offending block.
pub(crate) fn check_objective(vars: &VarStore, sense: ObjectiveSense, e: &QuadExpr) -> Result<()> {
    let sign = if sense == ObjectiveSense::Minimize {
        1.0
    } else {
        -1.0
    };
    let terms = e.sorted_quad_terms();
    if terms.is_empty() {
        return Ok(());
    }
    let pairs: Vec<(usize, usize)> = terms
        .iter()
        .map(|((a, b), _)| (a.index(), b.index()))
        .collect();
    let blocks = connected_blocks(&pairs);
    // Each term belongs to the block of its first variable: group them in one pass.
    let mut block_terms: Vec<Vec<(usize, usize, f64)>> = vec![Vec::new(); blocks.blocks.len()];
    for ((a, b), q) in &terms {
        let (i, j) = (blocks.local[&a.index()], blocks.local[&b.index()]);
        block_terms[blocks.block_of[i]].push((i, j, sign * q));
    }
    for (members, terms) in blocks.blocks.iter().zip(&block_terms) {
        let n = members.len();
        let mut h = block_matrix(members, terms);
        if let Some(k) = first_negative_pivot(&mut h, n) {
            let names: Vec<&str> = members
                .iter()
                .take(6)
                .map(|&m| vars.handle(blocks.columns[m]).map_or("?", |v| vars.name(v)))
                .collect();
            return Err(not_convex(sense, n, &names, k));
        }
    }
    Ok(())
}

/// The dense symmetric `H` of one block (`xᵀHx` = its terms `q·x_i·x_j`), row-major over the
/// block's members.
fn block_matrix(members: &[usize], terms: &[(usize, usize, f64)]) -> Vec<f64> {
    let n = members.len();
    let pos: IndexMap<usize, usize> = members.iter().enumerate().map(|(k, &i)| (i, k)).collect();
    let mut h = vec![0.0; n * n];
    for &(i, j, q) in terms {
        if let (Some(&pi), Some(&pj)) = (pos.get(&i), pos.get(&j)) {
            if pi == pj {
                h[pi * n + pi] += q;
            } else {
                h[pi * n + pj] += q / 2.0;
                h[pj * n + pi] += q / 2.0;
            }
        }
    }
    h
}

/// The error for a block of `n` variables (the first `names`) that fails at pivot `k`.
fn not_convex(sense: ObjectiveSense, n: usize, names: &[&str], k: usize) -> ModelError {
    let (definite, what) = if sense == ObjectiveSense::Minimize {
        ("positive semidefinite", "minimised")
    } else {
        ("negative semidefinite", "maximised")
    };
    ModelError::NonConvexObjective {
        message: format!(
            "the quadratic part is not {definite} over the block of {n} variable(s) starting with {names:?} (pivot {k}) although the objective is {what}"
        ),
    }
}

/// LDLᵀ with diagonal pivoting on a dense symmetric matrix; returns the step at which a clearly
/// negative pivot (or a zero pivot with a non-zero off-diagonal) proves indefiniteness.
fn first_negative_pivot(h: &mut [f64], n: usize) -> Option<usize> {
    let scale = h.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300);
    let tol = 1e-9 * scale;
    let mut active: Vec<usize> = (0..n).collect();
    for step in 0..n {
        // Pick the largest remaining diagonal.
        let (k_pos, &k) = active
            .iter()
            .enumerate()
            .max_by(|a, b| h[*a.1 * n + *a.1].total_cmp(&h[*b.1 * n + *b.1]))?;
        let d = h[k * n + k];
        if d < -tol {
            return Some(step);
        }
        active.swap_remove(k_pos);
        if d <= tol {
            // All remaining diagonals are ~0: PSD only if the remaining block is ~0.
            for &i in &active {
                for &j in &active {
                    if h[i * n + j].abs() > tol {
                        return Some(step);
                    }
                }
                if h[i * n + k].abs() > tol {
                    return Some(step);
                }
            }
            return None;
        }
        for &i in &active {
            let lik = h[i * n + k] / d;
            for &j in &active {
                h[i * n + j] -= lik * h[k * n + j];
            }
        }
    }
    None
}

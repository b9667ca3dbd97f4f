//! The cheap convexity check of a quadratic objective.
//!
//! The quadratic part's symmetric matrix `H` (with `xᵀHx` = the quadratic terms) is split into
//! connected blocks of variables (sums of squares of a few variables each, in practice), and each
//! block is factorised `H = LDLᵀ` with symmetric diagonal pivoting. A pivot below `−tol·scale`
//! proves `H` indefinite; `H` must be positive semidefinite for minimisation (negative for
//! maximisation). Cost: cubic in the largest block only.

use crate::error::{ModelError, Result};
use crate::expr::QuadExpr;
use crate::model::{Model, ObjectiveSense};
use indexmap::IndexMap;

pub(crate) fn check_objective(model: &Model, sense: ObjectiveSense, e: &QuadExpr) -> Result<()> {
    let sign = if sense == ObjectiveSense::Minimize {
        1.0
    } else {
        -1.0
    };
    let terms = e.sorted_quad_terms();
    if terms.is_empty() {
        return Ok(());
    }
    // Union-find over the variables that appear.
    let mut idx: IndexMap<usize, usize> = IndexMap::new();
    for ((a, b), _) in &terms {
        for v in [a.index(), b.index()] {
            let n = idx.len();
            idx.entry(v).or_insert(n);
        }
    }
    let mut parent: Vec<usize> = (0..idx.len()).collect();
    fn find(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    for ((a, b), _) in &terms {
        let (i, j) = (idx[&a.index()], idx[&b.index()]);
        let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
        if ri != rj {
            parent[ri] = rj;
        }
    }
    let mut blocks: IndexMap<usize, Vec<usize>> = IndexMap::new();
    for i in 0..idx.len() {
        let r = find(&mut parent, i);
        blocks.entry(r).or_default().push(i);
    }
    let vars: Vec<usize> = idx.keys().copied().collect();
    // Each term belongs to the block of its first variable: group them in one pass.
    let mut block_terms: IndexMap<usize, Vec<(usize, usize, f64)>> = IndexMap::new();
    for ((a, b), q) in &terms {
        let (i, j) = (idx[&a.index()], idx[&b.index()]);
        let r = find(&mut parent, i);
        block_terms.entry(r).or_default().push((i, j, *q));
    }
    for (root, members) in &blocks {
        let n = members.len();
        let pos: IndexMap<usize, usize> =
            members.iter().enumerate().map(|(k, &i)| (i, k)).collect();
        let mut h = vec![0.0; n * n];
        for &(i, j, q) in block_terms.get(root).map(Vec::as_slice).unwrap_or(&[]) {
            if let (Some(&pi), Some(&pj)) = (pos.get(&i), pos.get(&j)) {
                if pi == pj {
                    h[pi * n + pi] += sign * q;
                } else {
                    h[pi * n + pj] += sign * q / 2.0;
                    h[pj * n + pi] += sign * q / 2.0;
                }
            }
        }
        if let Some(k) = first_negative_pivot(&mut h, n) {
            let names: Vec<&str> = members
                .iter()
                .take(6)
                .map(|&m| {
                    model.var_name(crate::Var {
                        model: model.id,
                        index: vars[m] as u32,
                    })
                })
                .collect();
            let what = if sense == ObjectiveSense::Minimize {
                "minimised"
            } else {
                "maximised"
            };
            return Err(ModelError::NonConvexObjective {
                message: format!(
                    "the quadratic part is not {} over the block of {} variable(s) starting with {:?} (pivot {k})",
                    if sign > 0.0 { "positive semidefinite" } else { "negative semidefinite" },
                    n,
                    names
                ) + &format!(" although the objective is {what}"),
            });
        }
    }
    Ok(())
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

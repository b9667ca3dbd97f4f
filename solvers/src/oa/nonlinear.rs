//! The nonlinear part of a lowered model as outer approximation sees it: epigraphs of the
//! objective's squares, and second-order cones, with their gradient cuts.
//!
//! **Objective.** `½xᵀQx` (convex) is split into connected blocks of variables and each block's
//! dense matrix is factorised `S = Σₖ dₖ lₖlₖᵀ` (LDLᵀ with diagonal pivoting; pivots below
//! `10⁻¹²·max diag` end the factorisation — the Schur complement of a PSD matrix is then
//! negligible). Each square `fₖ(x) = wₖ·sₖ²`, `sₖ = lₖ·x`, `wₖ = dₖ/2`, gets an epigraph
//! column `ηₖ ≥ 0` in the master with tangent cuts at `ŝ`:
//!
//! ```text
//! ηₖ ≥ wₖ ŝ² + 2wₖ ŝ (s − ŝ)      i.e.   2wₖŝ · lₖ·x − ηₖ ≤ wₖ ŝ²
//! ```
//!
//! One epigraph per square converges far faster than one per block or one in total. A square of
//! a single integer column `x ∈ [L, U]` (`U − L ≤ max_secants`) is linearised **exactly** by the
//! secants through consecutive integers, `ηₖ ≥ wₖc²((2m+1)x − m(m+1))`, `m = L..U−1`: they meet
//! `wₖc²x²` at every integer `x` and need no further cuts.
//!
//! **Cones** `‖e(x)‖ ≤ t(x)` (affine `e`, `t`): at a point with `ê = e(x̂) ≠ 0`, Cauchy–Schwarz
//! gives the valid cut `(ê/‖ê‖)·e(x) ≤ t(x)`. Initially `t(x) ≥ 0` and, for small cones, the
//! axis cuts `±eᵢ(x) ≤ t(x)` keep the first master bounded.

use super::cut::Cut;
use modeling::lower::AffineRow;
use modeling::Lowered;
use std::collections::BTreeMap;

/// One square term `w · (l·x)²` of the objective with its epigraph column.
#[derive(Clone, Debug)]
pub(crate) struct Square {
    /// The linear form `l` (sorted by column).
    pub l: Vec<(usize, f64)>,
    /// Weight `w > 0`.
    pub w: f64,
    /// Master column of the epigraph variable.
    pub eta: usize,
    /// `Some((column, coefficient, lo, hi))` when the square is exactly linearised by secants.
    pub exact: Option<(usize, f64, i64, i64)>,
}

impl Square {
    /// `s = l·x`.
    pub fn s(&self, x: &[f64]) -> f64 {
        self.l.iter().map(|&(j, a)| a * x[j]).sum()
    }
    /// `w·s²`.
    pub fn value(&self, x: &[f64]) -> f64 {
        let s = self.s(x);
        self.w * s * s
    }
    /// The tangent cut at `x̂` (`None` when `|2wŝ| ≤ 10⁻⁹`: there it is the bound `η ≥ 0`).
    pub fn tangent(&self, x: &[f64]) -> Option<Cut> {
        let s = self.s(x);
        let g = 2.0 * self.w * s;
        // At ŝ ≈ 0 the tangent is the bound η ≥ 0 (and its tiny data only upsets the LP).
        if !g.is_finite() || g.abs() <= 1e-9 {
            return None;
        }
        let mut coeffs: Vec<(usize, f64)> = self.l.iter().map(|&(j, a)| (j, g * a)).collect();
        coeffs.push((self.eta, -1.0));
        Some(Cut {
            coeffs,
            lo: f64::NEG_INFINITY,
            hi: self.w * s * s,
        })
    }
    /// The exact secant rows of an integer square (`U − L` rows; one tangent if `L = U`).
    pub fn secants(&self) -> Vec<Cut> {
        let Some((j, c, lo, hi)) = self.exact else {
            return Vec::new();
        };
        let k = self.w * c * c;
        if lo == hi {
            // A fixed column: the tangent at its value (exact there, valid everywhere).
            let m = lo as f64;
            return vec![Cut {
                coeffs: vec![(j, 2.0 * k * m), (self.eta, -1.0)],
                lo: f64::NEG_INFINITY,
                hi: k * m * m,
            }];
        }
        (lo..hi)
            .map(|m| {
                let m = m as f64;
                Cut {
                    coeffs: vec![(j, k * (2.0 * m + 1.0)), (self.eta, -1.0)],
                    lo: f64::NEG_INFINITY,
                    hi: k * m * (m + 1.0),
                }
            })
            .collect()
    }
}

/// A second-order cone `‖e(x)‖ ≤ t(x)`.
#[derive(Clone, Debug)]
pub(crate) struct SocTerm {
    /// `t`.
    pub t: AffineRow,
    /// `e₁..e_k`.
    pub e: Vec<AffineRow>,
}

fn eval(a: &AffineRow, x: &[f64]) -> f64 {
    a.constant + a.coeffs.iter().map(|&(j, c)| c * x[j]).sum::<f64>()
}

impl SocTerm {
    /// `(t(x), ‖e(x)‖)`.
    pub fn eval(&self, x: &[f64]) -> (f64, f64) {
        let t = eval(&self.t, x);
        let n = self
            .e
            .iter()
            .map(|e| eval(e, x).powi(2))
            .sum::<f64>()
            .sqrt();
        (t, n)
    }
    /// `Σ uᵢ eᵢ(x) ≤ t(x)` as a row (`u` a direction with `‖u‖ ≤ 1`).
    fn cut_along(&self, u: &[f64]) -> Cut {
        let mut acc: BTreeMap<usize, f64> = BTreeMap::new();
        let mut constant = -self.t.constant;
        for (ui, ei) in u.iter().zip(&self.e) {
            if *ui == 0.0 {
                continue;
            }
            for &(j, c) in &ei.coeffs {
                *acc.entry(j).or_insert(0.0) += ui * c;
            }
            constant += ui * ei.constant;
        }
        for &(j, c) in &self.t.coeffs {
            *acc.entry(j).or_insert(0.0) -= c;
        }
        Cut {
            coeffs: acc.into_iter().filter(|&(_, v)| v != 0.0).collect(),
            lo: f64::NEG_INFINITY,
            hi: -constant,
        }
    }
    /// The gradient cut at `x̂` (`None` when `e(x̂) = 0`).
    pub fn gradient_cut(&self, x: &[f64]) -> Option<Cut> {
        let ev: Vec<f64> = self.e.iter().map(|e| eval(e, x)).collect();
        let n = ev.iter().map(|v| v * v).sum::<f64>().sqrt();
        if n <= 0.0 || !n.is_finite() {
            return None;
        }
        let u: Vec<f64> = ev.iter().map(|v| v / n).collect();
        Some(self.cut_along(&u))
    }
    /// `t(x) ≥ 0` and, when `axis`, `±eᵢ(x) ≤ t(x)` for every entry.
    pub fn initial_cuts(&self, axis: bool) -> Vec<Cut> {
        let k = self.e.len();
        let mut cuts = vec![self.cut_along(&vec![0.0; k])];
        if axis {
            for i in 0..k {
                for sgn in [1.0, -1.0] {
                    let mut u = vec![0.0; k];
                    u[i] = sgn;
                    cuts.push(self.cut_along(&u));
                }
            }
        }
        cuts
    }
}

/// The nonlinear structure of a lowered model.
#[derive(Clone, Debug, Default)]
pub(crate) struct Nonlinear {
    /// Objective squares, one epigraph column each.
    pub squares: Vec<Square>,
    /// Cones.
    pub cones: Vec<SocTerm>,
}

impl Nonlinear {
    /// Factorises the objective of `l` and collects its cones; epigraph columns are numbered
    /// from `first_eta`. `max_secants = 0` disables the exact linearisation.
    pub fn build(l: &Lowered, first_eta: usize, max_secants: usize) -> Self {
        let n = l.columns.len();
        let mut squares = Vec::new();
        for (l_vec, d) in factor_blocks(n, &l.objective.q) {
            let eta = first_eta + squares.len();
            let exact = match l_vec.as_slice() {
                &[(j, c)] => {
                    let col = &l.columns[j];
                    let span = col.hi - col.lo;
                    (col.kind.is_integral()
                        && col.lo.is_finite()
                        && col.hi.is_finite()
                        && span <= max_secants as f64)
                        .then_some((j, c, col.lo as i64, col.hi as i64))
                }
                _ => None,
            };
            squares.push(Square {
                l: l_vec,
                w: d / 2.0,
                eta,
                exact,
            });
        }
        let cones = l
            .cones
            .iter()
            .filter_map(|c| {
                let (t, e) = c.rows.split_first()?;
                Some(SocTerm {
                    t: t.clone(),
                    e: e.to_vec(),
                })
            })
            .collect();
        Nonlinear { squares, cones }
    }

    /// True when there is nothing nonlinear (a MILP).
    pub fn is_empty(&self) -> bool {
        self.squares.is_empty() && self.cones.is_empty()
    }

    /// Cuts valid from the start: secants of exact squares, `t ≥ 0` (and axis cuts) of cones.
    pub fn initial_cuts(&self, axis_max_dim: usize) -> Vec<Cut> {
        let mut cuts: Vec<Cut> = self.squares.iter().flat_map(Square::secants).collect();
        for c in &self.cones {
            cuts.extend(c.initial_cuts(c.e.len() <= axis_max_dim));
        }
        cuts
    }

    /// Cuts at `x` that `x` (with epigraph values `eta`, indexed by master column) violates by
    /// more than `tol` (relative to `1 + |value|`). Returns the cuts and the largest violation.
    pub fn violated_cuts(&self, x: &[f64], tol: f64) -> (Vec<Cut>, f64) {
        let mut cuts = Vec::new();
        let mut worst: f64 = 0.0;
        for q in &self.squares {
            if q.exact.is_some() {
                continue;
            }
            let f = q.value(x);
            let eta = x.get(q.eta).copied().unwrap_or(0.0);
            let v = (f - eta) / (1.0 + f.abs());
            worst = worst.max(v);
            if v > tol {
                cuts.extend(q.tangent(x));
            }
        }
        for c in &self.cones {
            let (t, n) = c.eval(x);
            let v = (n - t) / (1.0 + t.abs());
            worst = worst.max(v);
            if v > tol {
                cuts.extend(c.gradient_cut(x));
            }
        }
        (cuts, worst)
    }

    /// Outer-approximation cuts at a (feasible) point: tangents of every inexact square and the
    /// gradient cuts of the cones that are active within `active_tol` (relative).
    pub fn cuts_at(&self, x: &[f64], active_tol: f64) -> Vec<Cut> {
        let mut cuts: Vec<Cut> = self
            .squares
            .iter()
            .filter(|q| q.exact.is_none())
            .filter_map(|q| q.tangent(x))
            .collect();
        for c in &self.cones {
            let (t, n) = c.eval(x);
            if t - n <= active_tol * (1.0 + t.abs()) {
                cuts.extend(c.gradient_cut(x));
            }
        }
        cuts
    }

    /// The master point's epigraph values for a point `x` of the model: `ηₖ = wₖsₖ²`.
    pub fn extend_point(&self, x: &[f64], total_cols: usize) -> Vec<f64> {
        let mut out = x.to_vec();
        out.resize(total_cols, 0.0);
        for q in &self.squares {
            if q.eta < total_cols {
                out[q.eta] = q.value(x);
            }
        }
        out
    }
}

/// Factorises `½xᵀQx` (upper-triangle triplets, `½xᵀQx` convention) into squares
/// `½ d (l·x)²` per connected block. Returns `(l, d)` pairs with `d > 0`.
pub(crate) fn factor_blocks(n: usize, q: &[(usize, usize, f64)]) -> Vec<(Vec<(usize, f64)>, f64)> {
    let q: Vec<(usize, usize, f64)> = q
        .iter()
        .copied()
        .filter(|&(i, j, v)| i < n && j < n && v != 0.0 && v.is_finite())
        .collect();
    let mut out = Vec::new();
    for members in connected_blocks(n, &q) {
        let s = block_matrix(&members, &q);
        factor_block(&members, s, &mut out);
    }
    out
}

/// The columns of `q` (entries filtered to `< n`) grouped into connected blocks by union-find,
/// each block sorted, blocks ordered by their smallest column.
fn connected_blocks(n: usize, q: &[(usize, usize, f64)]) -> Vec<Vec<usize>> {
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    let mut used = vec![false; n];
    for &(i, j, _) in q {
        used[i] = true;
        used[j] = true;
        let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
        if ri != rj {
            parent[ri.max(rj)] = ri.min(rj);
        }
    }
    let mut blocks: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for (j, _) in used.iter().enumerate().filter(|(_, &u)| u) {
        let r = find(&mut parent, j);
        blocks.entry(r).or_default().push(j);
    }
    blocks.into_values().collect()
}

/// The dense symmetric `k × k` matrix (row-major) of the entries of `q` within the block
/// `members`.
fn block_matrix(members: &[usize], q: &[(usize, usize, f64)]) -> Vec<f64> {
    let k = members.len();
    let pos: BTreeMap<usize, usize> = members.iter().enumerate().map(|(a, &b)| (b, a)).collect();
    let mut s = vec![0.0; k * k];
    for &(i, j, v) in q {
        if let (Some(&a), Some(&b)) = (pos.get(&i), pos.get(&j)) {
            if a == b {
                s[a * k + a] += v;
            } else {
                s[a * k + b] += v;
                s[b * k + a] += v;
            }
        }
    }
    s
}

/// Diagonally pivoted LDLᵀ of the block matrix `s` over `members`: pushes `(l, d)` per pivot
/// (largest remaining diagonal first, `l` at the pivot = 1) until the remaining diagonal is
/// below `1e-12 ×` the largest one.
fn factor_block(members: &[usize], mut s: Vec<f64>, out: &mut Vec<(Vec<(usize, f64)>, f64)>) {
    let k = members.len();
    let max_diag = (0..k).map(|a| s[a * k + a]).fold(0.0f64, f64::max);
    if max_diag <= 0.0 {
        return;
    }
    let tol = 1e-12 * max_diag;
    let mut done = vec![false; k];
    for _ in 0..k {
        // Largest remaining diagonal.
        let Some(p) = (0..k)
            .filter(|&a| !done[a])
            .max_by(|&a, &b| s[a * k + a].total_cmp(&s[b * k + b]).then(b.cmp(&a)))
        else {
            break;
        };
        let d = s[p * k + p];
        if d <= tol {
            break;
        }
        done[p] = true;
        let l: Vec<f64> = (0..k)
            .map(|a| {
                if done[a] && a != p {
                    0.0
                } else {
                    s[a * k + p] / d
                }
            })
            .collect();
        for a in 0..k {
            for b in 0..k {
                s[a * k + b] -= d * l[a] * l[b];
            }
        }
        let lv: Vec<(usize, f64)> = (0..k)
            .filter(|&a| l[a] != 0.0 && (a == p || l[a].abs() > 1e-15))
            .map(|a| (members[a], if a == p { 1.0 } else { l[a] }))
            .collect();
        out.push((lv, d));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad(n: usize, q: &[(usize, usize, f64)], x: &[f64]) -> f64 {
        let _ = n;
        q.iter()
            .map(|&(i, j, v)| {
                if i == j {
                    0.5 * v * x[i] * x[i]
                } else {
                    v * x[i] * x[j]
                }
            })
            .sum()
    }

    #[test]
    fn factorisation_reproduces_the_quadratic() {
        // (x0 − x1)² + 2 x1² + x2 x3 + x2² + x3², and x4 alone.
        let q = vec![
            (0, 0, 2.0),
            (0, 1, -2.0),
            (1, 1, 6.0),
            (2, 2, 2.0),
            (2, 3, 1.0),
            (3, 3, 2.0),
            (4, 4, 0.5),
        ];
        let f = factor_blocks(5, &q);
        assert_eq!(f.len(), 5);
        for x in [[1.0, 2.0, -1.0, 0.5, 3.0], [0.3, -0.7, 2.0, 2.0, -1.0]] {
            let v: f64 = f
                .iter()
                .map(|(l, d)| {
                    let s: f64 = l.iter().map(|&(j, a)| a * x[j]).sum();
                    0.5 * d * s * s
                })
                .sum();
            assert!(
                (v - quad(5, &q, &x)).abs() < 1e-12,
                "{v} vs {}",
                quad(5, &q, &x)
            );
        }
    }

    #[test]
    fn a_perfect_square_is_one_term() {
        // (x − y)²: Q = [[2, −2], [−2, 2]].
        let f = factor_blocks(2, &[(0, 0, 2.0), (0, 1, -2.0), (1, 1, 2.0)]);
        assert_eq!(f.len(), 1);
        assert_eq!(f[0].0, vec![(0, 1.0), (1, -1.0)]);
        assert!((f[0].1 - 2.0).abs() < 1e-12);
    }

    #[test]
    fn cone_cut_is_valid_and_tight_at_its_point() {
        // ‖(x − 1, y)‖ ≤ t.
        let c = SocTerm {
            t: AffineRow {
                coeffs: vec![(2, 1.0)],
                constant: 0.0,
            },
            e: vec![
                AffineRow {
                    coeffs: vec![(0, 1.0)],
                    constant: -1.0,
                },
                AffineRow {
                    coeffs: vec![(1, 1.0)],
                    constant: 0.0,
                },
            ],
        };
        let xh = [4.0, 4.0, 0.0];
        let cut = c.gradient_cut(&xh).unwrap();
        let lhs = |x: &[f64]| cut.coeffs.iter().map(|&(j, a)| a * x[j]).sum::<f64>();
        // Tight: at x̂ with t = ‖ê‖ = 5 the cut holds with equality.
        assert!((lhs(&[4.0, 4.0, 5.0]) - cut.hi).abs() < 1e-12);
        // Cuts off x̂ (t = 0), keeps feasible points.
        assert!(lhs(&xh) > cut.hi);
        for p in [[1.0, 0.0, 0.0], [0.0, 3.0, 4.0], [2.0, -1.0, 1.5]] {
            assert!(lhs(&p) <= cut.hi + 1e-12);
        }
    }
}

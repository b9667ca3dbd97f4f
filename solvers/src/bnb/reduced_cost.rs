//! Reduced-cost fixing: integer columns a node's LP dual point proves cannot move off their
//! bound without passing the cutoff are fixed for the node's subtree.
//!
//! For an LP (or convex) relaxation with dual point `(y, d)` (`d = c − Aᵀy` the reduced costs),
//! every point `x` of the node's box feasible for the relaxation has objective
//!
//! ```text
//! f(x) ≥ z + Σ_{d_j > 0} d_j·(x_j − l_j) + Σ_{d_j < 0} d_j·(x_j − u_j)
//! ```
//!
//! (`z` the relaxation's bound; every term is ≥ 0 in the box). So when `d_j > 0`, `x_j` sits at
//! `l_j` and the cutoff is `U` (the incumbent less the gap), a point with `x_j ≥ l_j + k`
//! has `f ≥ z + k·d_j`, and it cannot improve the incumbent once `z + k·d_j ≥ U`: the subtree
//! keeps `x_j ≤ l_j + ⌊(U − z)/d_j⌋` (mirrored at `u_j` when `d_j < 0`). A binary moves at
//! most one step, so it is fixed at its bound once `d_j ≥ U − z`. The fixings are a node's bound
//! changes like the branching bound (`tree.rs`), so every descendant inherits them; at the root
//! they hold for the whole search. Hand-written (part of the branch-and-bound).

use super::tree::BoundChange;

/// Safety margin on the step count, in steps: a column keeps one step more than its reduced
/// cost allows when the two are this close (dual values carry the LP's tolerances).
const STEP_SLACK: f64 = 1e-6;
/// A column is at its bound when within this of it.
const AT_BOUND: f64 = 1e-6;

/// What [`fix`] did: the bound changes, and the smallest bound proven for the parts of the box
/// they cut away (`z + |d_j|·(k_j + 1)` for a column kept within `k_j` steps of its bound; above
/// the cutoff; `+∞` without changes).
#[derive(Debug)]
pub(crate) struct Fixings {
    /// The bound changes, in column order.
    pub changes: Vec<BoundChange>,
    /// The smallest bound of what they cut away.
    pub cut_away_bound: f64,
}

/// Tightens the integer columns `integer_cols` of the box `lo`, `hi` by the reduced costs
/// `reduced` of a relaxation with bound `bound` at point `x`, for the cutoff `cutoff` (all in
/// minimisation form); no changes without a finite cutoff or reduced costs.
pub(crate) fn fix(
    reduced: &[f64],
    x: &[f64],
    integer_cols: &[usize],
    bound: f64,
    cutoff: f64,
    lo: &mut [f64],
    hi: &mut [f64],
) -> Fixings {
    let mut out = Fixings {
        changes: Vec::new(),
        cut_away_bound: f64::INFINITY,
    };
    let room = cutoff - bound;
    if !(room.is_finite() && room > 0.0 && bound.is_finite()) {
        return out;
    }
    let changes = &mut out.changes;
    for &j in integer_cols {
        let (Some(&d), Some(&v)) = (reduced.get(j), x.get(j)) else {
            continue;
        };
        if !d.is_finite() || d == 0.0 || lo[j] >= hi[j] {
            continue;
        }
        let steps = (room / d.abs() + STEP_SLACK).floor();
        let before = changes.len();
        if d > 0.0 && lo[j].is_finite() && (v - lo[j]).abs() <= AT_BOUND {
            let new_hi = lo[j] + steps;
            if new_hi < hi[j] {
                hi[j] = new_hi;
                changes.push(BoundChange {
                    col: j,
                    lo: f64::NEG_INFINITY,
                    hi: new_hi,
                });
            }
        } else if d < 0.0 && hi[j].is_finite() && (v - hi[j]).abs() <= AT_BOUND {
            let new_lo = hi[j] - steps;
            if new_lo > lo[j] {
                lo[j] = new_lo;
                changes.push(BoundChange {
                    col: j,
                    lo: new_lo,
                    hi: f64::INFINITY,
                });
            }
        }
        if changes.len() > before {
            out.cut_away_bound = out.cut_away_bound.min(bound + d.abs() * (steps + 1.0));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixes_only_columns_whose_move_passes_the_cutoff() {
        // Columns: 0 at lower with a large reduced cost (fixed), 1 at lower with a small one
        // (kept), 2 at upper with a large negative one (fixed at 1), 3 basic (d = 0), 4 a
        // general integer in [0, 10] at 0 with d = 3 (room 7: at most 2 steps), 5 continuous.
        let reduced = [8.0, 2.0, -9.0, 0.0, 3.0, 50.0];
        let x = [0.0, 0.0, 1.0, 0.4, 0.0, 0.0];
        let (mut lo, mut hi) = (vec![0.0; 6], vec![1.0, 1.0, 1.0, 1.0, 10.0, 1.0]);
        let f = fix(&reduced, &x, &[0, 1, 2, 3, 4], 10.0, 17.0, &mut lo, &mut hi);
        assert_eq!(hi, vec![0.0, 1.0, 1.0, 1.0, 2.0, 1.0]);
        assert_eq!(lo, vec![0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
        let cols: Vec<usize> = f.changes.iter().map(|c| c.col).collect();
        assert_eq!(cols, vec![0, 2, 4]);
        // Cut away: column 0 at 1 (10 + 8), column 2 at 0 (10 + 9), column 4 from 3 on (10 + 9).
        assert_eq!(f.cut_away_bound, 18.0);
    }

    #[test]
    fn nothing_without_a_cutoff_or_off_the_bound() {
        let reduced = [8.0];
        let (mut lo, mut hi) = (vec![0.0], vec![1.0]);
        // No incumbent yet.
        assert!(fix(
            &reduced,
            &[0.0],
            &[0],
            10.0,
            f64::INFINITY,
            &mut lo,
            &mut hi
        )
        .changes
        .is_empty());
        // The bound already at the cutoff (the node is pruned elsewhere).
        assert!(fix(&reduced, &[0.0], &[0], 17.0, 17.0, &mut lo, &mut hi)
            .changes
            .is_empty());
        // A point off the bound: the reduced cost is not that of a nonbasic column.
        assert!(fix(&reduced, &[0.5], &[0], 10.0, 17.0, &mut lo, &mut hi)
            .changes
            .is_empty());
        // A step of exactly the room is kept (the safety margin).
        assert!(fix(&[7.0], &[0.0], &[0], 10.0, 17.0, &mut lo, &mut hi)
            .changes
            .is_empty());
        assert_eq!((lo, hi), (vec![0.0], vec![1.0]));
    }
}

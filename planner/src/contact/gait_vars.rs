//! [`GaitVars`]: the handles of the gait variables the `gait` part declared, for the parts after
//! it and for reading a solution.

use modeling::{sum, LinExpr, Var};

/// The gait variables the `gait` part ([`GaitPart`](super::parts::GaitPart)) declared.
#[derive(Clone, Debug, PartialEq)]
pub enum GaitVars {
    /// The transition matrix: `t[i][k−1]` is `T[n+i, k]` (movable step `i` swings in phase `k`),
    /// `None` outside the step's phase window.
    Matrix {
        /// `T`, one row per movable step, one column per phase.
        t: Vec<Vec<Option<Var>>>,
    },
    /// Swing patterns: per movable block its start phase `S[b]` and one selection binary per
    /// admissible pattern (`None` where the first-phase rule excludes the pattern).
    Patterns {
        /// Start phase `S` of each movable block.
        start: Vec<Var>,
        /// Selection binaries `P[b, p]` per block and pattern.
        select: Vec<Vec<Option<Var>>>,
        /// The patterns: ordered partitions of the legs into swing groups.
        patterns: Vec<Vec<Vec<usize>>>,
    },
}

impl GaitVars {
    /// Patterns: the affine expression (a sum of selection binaries) that is 1 exactly when
    /// movable steps `i` and `i2` swing in the same phase (0 for steps of different blocks).
    /// `None` for the matrix, where "same phase" is not affine: use
    /// [`GaitVars::same_phase_rows`].
    pub fn together(&self, legs: usize, i: usize, i2: usize) -> Option<LinExpr> {
        match self {
            GaitVars::Matrix { .. } => None,
            GaitVars::Patterns {
                select, patterns, ..
            } => {
                let (blk, a, b) = (i / legs, i % legs, i2 % legs);
                if i2 / legs != blk {
                    return Some(LinExpr::new());
                }
                Some(sum(patterns.iter().zip(&select[blk]).filter_map(
                    |(pat, v)| {
                        let joint = pat.iter().any(|g| g.contains(&a) && g.contains(&b));
                        if joint {
                            *v
                        } else {
                            None
                        }
                    },
                )))
            }
        }
    }

    /// For the matrix: the pairs `(T[i,k], T[i2,k])` over the phases where both exist (steps
    /// `i`, `i2` swing together iff one pair is `(1, 1)`); empty for patterns.
    pub fn same_phase_rows(&self, i: usize, i2: usize) -> Vec<(Var, Var)> {
        match self {
            GaitVars::Matrix { t } => t[i]
                .iter()
                .zip(&t[i2])
                .filter_map(|(a, b)| Some(((*a)?, (*b)?)))
                .collect(),
            GaitVars::Patterns { .. } => Vec::new(),
        }
    }
}

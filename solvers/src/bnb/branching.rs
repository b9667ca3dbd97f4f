//! Branching: which fractional integer column to split.
//!
//! A candidate is an integer column with value `v`, `f = v − ⌊v⌋ ∈ (tol, 1 − tol)`; its children
//! are `x ≤ ⌊v⌋` (down, distance `f`) and `x ≥ ⌈v⌉` (up, distance `1 − f`).
//!
//! - **Most fractional**: maximise `min(f, 1 − f)`.
//! - **Pseudocost**: after a child is solved, the gain per unit `(z_child − z_parent) / distance`
//!   is recorded for its column and direction; `ψ±_j` is the mean. A candidate scores
//!   `max(ψ⁻ f, ε) · max(ψ⁺ (1 − f), ε)` (the product rule, `ε = 1e-6`). A column is reliable when
//!   both directions have `≥ η` observations. Until some candidate is reliable, most-fractional is
//!   used (initialisation); afterwards unreliable directions take the average over all columns.
//!   With strong branching enabled, up to `k` unreliable candidates are evaluated by solving both
//!   children (their gains are recorded too): reliability branching. The search keeps what the
//!   probes of the chosen candidate found (`search.rs`, `branch`): a side proved infeasible or
//!   above the cutoff is never created (the node is tightened to the other side), and a solved
//!   side starts with its probe — its dual bound as the child's bound, its point as the child's
//!   relaxation when it lies in the child's propagated box, its gain recorded once.
//!
//! Ties always go to the lowest column index, so the choice is deterministic.

use super::settings::BranchingRule;

const EPS: f64 = 1e-6;

/// A fractional integer column.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Candidate {
    /// Column.
    pub col: usize,
    /// Relaxation value.
    pub value: f64,
    /// `value − ⌊value⌋`.
    pub frac: f64,
}

impl Candidate {
    /// `min(f, 1 − f)`.
    pub fn fractionality(&self) -> f64 {
        self.frac.min(1.0 - self.frac)
    }
}

/// The fractional integer columns of `x`, in column order.
pub(crate) fn candidates(x: &[f64], integer_cols: &[usize], tol: f64) -> Vec<Candidate> {
    integer_cols
        .iter()
        .filter_map(|&j| {
            let v = *x.get(j)?;
            let frac = v - v.floor();
            (frac > tol && frac < 1.0 - tol).then_some(Candidate {
                col: j,
                value: v,
                frac,
            })
        })
        .collect()
}

/// Pseudocost statistics per column and direction.
#[derive(Clone, Debug, Default)]
pub(crate) struct Pseudocosts {
    sum: [Vec<f64>; 2],
    count: [Vec<u32>; 2],
    total_sum: [f64; 2],
    total_count: [u64; 2],
}

impl Pseudocosts {
    /// Empty statistics for `n` columns.
    pub fn new(n: usize) -> Self {
        Pseudocosts {
            sum: [vec![0.0; n], vec![0.0; n]],
            count: [vec![0; n], vec![0; n]],
            total_sum: [0.0; 2],
            total_count: [0; 2],
        }
    }

    /// Records an objective gain per unit of bound change for `col` in direction `up`.
    pub fn record(&mut self, col: usize, up: bool, gain_per_unit: f64) {
        if !gain_per_unit.is_finite() || col >= self.sum[0].len() {
            return;
        }
        let d = usize::from(up);
        let g = gain_per_unit.max(0.0);
        self.sum[d][col] += g;
        self.count[d][col] += 1;
        self.total_sum[d] += g;
        self.total_count[d] += 1;
    }

    /// Observations of `col` in direction `up`.
    pub fn count(&self, col: usize, up: bool) -> u32 {
        self.count[usize::from(up)].get(col).copied().unwrap_or(0)
    }

    /// True when both directions have at least `eta` observations.
    pub fn reliable(&self, col: usize, eta: u32) -> bool {
        self.count(col, false) >= eta.max(1) && self.count(col, true) >= eta.max(1)
    }

    /// `ψ` of `col` in direction `up`: its own mean if reliable, else the average over all
    /// columns (1 when nothing was observed yet).
    fn estimate(&self, col: usize, up: bool, eta: u32) -> f64 {
        let d = usize::from(up);
        let n = self.count(col, up);
        if n >= eta.max(1) {
            return self.sum[d][col] / f64::from(n);
        }
        if self.total_count[d] > 0 {
            self.total_sum[d] / self.total_count[d] as f64
        } else {
            1.0
        }
    }
}

/// The product score of two child gains.
pub(crate) fn product_score(down_gain: f64, up_gain: f64) -> f64 {
    down_gain.max(EPS) * up_gain.max(EPS)
}

/// What a strong-branching evaluation of one child found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Probe {
    /// The child's relaxation objective.
    Objective(f64),
    /// The child is infeasible.
    Infeasible,
    /// The solve failed (no information).
    Failed,
}

/// The branching decision.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Choice {
    /// Branch on `candidates[index]`.
    Branch(usize),
    /// Strong branching proved both children of a candidate infeasible: prune the node.
    NodeInfeasible,
}

/// The most fractional candidate (lowest column on ties).
pub(crate) fn most_fractional(cands: &[Candidate]) -> usize {
    let mut best = 0;
    for (i, c) in cands.iter().enumerate() {
        if c.fractionality() > cands[best].fractionality() {
            best = i;
        }
    }
    best
}

/// The candidates strong branching probes, in probing order (indices into `cands`): the
/// `strong` most fractional ones whose pseudocosts are not yet reliable (`eta` observations per
/// side). [`select`] probes each one's down child, then its up child, in this order, and may stop
/// early; [`strong_probes`] lists the same solves in advance.
fn strong_order(cands: &[Candidate], pc: &Pseudocosts, eta: u32, strong: usize) -> Vec<usize> {
    let mut unreliable: Vec<usize> = (0..cands.len())
        .filter(|&i| !pc.reliable(cands[i].col, eta))
        .collect();
    // Most fractional first; stable sort keeps column order on ties.
    unreliable.sort_by(|&a, &b| {
        cands[b]
            .fractionality()
            .total_cmp(&cands[a].fractionality())
    });
    unreliable.truncate(strong);
    unreliable
}

/// Every child solve [`select`] may ask for under `rule`, in its order: `(candidate index, up)`
/// pairs, empty when the rule does not probe. `select` stops early once a child proves
/// infeasible, so it may use only a prefix; the probe pool solves them in rounds, in this order.
pub(crate) fn strong_probes(
    rule: BranchingRule,
    cands: &[Candidate],
    pc: &Pseudocosts,
) -> Vec<(usize, bool)> {
    match rule {
        BranchingRule::Pseudocost {
            reliability,
            strong_candidates,
        } if strong_candidates > 0 && !cands.is_empty() => {
            strong_order(cands, pc, reliability.max(1), strong_candidates)
                .into_iter()
                .flat_map(|i| [(i, false), (i, true)])
                .collect()
        }
        _ => Vec::new(),
    }
}

/// Chooses the branching candidate (non-empty `cands`, in column order). `probe(candidate, up)`
/// solves one child for strong branching; it is only called when the rule asks for it.
pub(crate) fn select(
    rule: BranchingRule,
    cands: &[Candidate],
    parent_objective: f64,
    pc: &mut Pseudocosts,
    probe: &mut dyn FnMut(&Candidate, bool) -> Probe,
) -> Choice {
    if cands.is_empty() {
        return Choice::Branch(0);
    }
    let (eta, strong) = match rule {
        BranchingRule::MostFractional => return Choice::Branch(most_fractional(cands)),
        BranchingRule::Pseudocost {
            reliability,
            strong_candidates,
        } => (reliability.max(1), strong_candidates),
    };
    // Strong branching on the most fractional unreliable candidates.
    let mut scores: Vec<Option<f64>> = vec![None; cands.len()];
    if strong > 0 {
        for i in strong_order(cands, pc, eta, strong) {
            let c = &cands[i];
            let down = probe(c, false);
            let up = probe(c, true);
            let gain = |p: Probe, dist: f64, up: bool, pc: &mut Pseudocosts| match p {
                Probe::Objective(z) => {
                    let g = (z - parent_objective).max(0.0);
                    pc.record(c.col, up, g / dist.max(EPS));
                    Some(g)
                }
                Probe::Infeasible => Some(f64::INFINITY),
                Probe::Failed => None,
            };
            let gd = gain(down, c.frac, false, pc);
            let gu = gain(up, 1.0 - c.frac, true, pc);
            match (gd, gu) {
                (Some(a), Some(b)) if a.is_infinite() && b.is_infinite() => {
                    return Choice::NodeInfeasible
                }
                (Some(a), Some(b)) => scores[i] = Some(product_score(a, b)),
                (Some(a), None) | (None, Some(a)) if a.is_infinite() => {
                    scores[i] = Some(f64::INFINITY)
                }
                _ => {}
            }
            if scores[i] == Some(f64::INFINITY) {
                // One child is infeasible: branching here settles the column at once.
                return Choice::Branch(i);
            }
        }
    } else if !cands.iter().any(|c| pc.reliable(c.col, eta)) {
        // Initialisation: no pseudocost is trusted yet.
        return Choice::Branch(most_fractional(cands));
    }
    let mut best = 0;
    let mut best_score = f64::NEG_INFINITY;
    for (i, c) in cands.iter().enumerate() {
        let s = scores[i].unwrap_or_else(|| {
            product_score(
                pc.estimate(c.col, false, eta) * c.frac,
                pc.estimate(c.col, true, eta) * (1.0 - c.frac),
            )
        });
        if s > best_score {
            best = i;
            best_score = s;
        }
    }
    Choice::Branch(best)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cand(col: usize, value: f64) -> Candidate {
        Candidate {
            col,
            value,
            frac: value - value.floor(),
        }
    }

    fn no_probe(_: &Candidate, _: bool) -> Probe {
        panic!("strong branching not expected")
    }

    #[test]
    fn candidates_skip_integral_and_continuous() {
        let x = [0.5, 1.0 + 1e-9, 2.3, 0.7];
        let c = candidates(&x, &[0, 1, 3], 1e-6);
        assert_eq!(c.iter().map(|c| c.col).collect::<Vec<_>>(), vec![0, 3]);
        assert!((c[1].frac - 0.7).abs() < 1e-12);
    }

    #[test]
    fn most_fractional_ties_to_lowest_column() {
        let c = vec![cand(0, 0.2), cand(3, 0.5), cand(5, 1.5), cand(7, 0.6)];
        assert_eq!(most_fractional(&c), 1);
        let rule = BranchingRule::MostFractional;
        let mut pc = Pseudocosts::new(8);
        assert_eq!(
            select(rule, &c, 0.0, &mut pc, &mut no_probe),
            Choice::Branch(1)
        );
    }

    #[test]
    fn pseudocost_initialises_with_most_fractional_then_uses_history() {
        let c = vec![cand(0, 0.45), cand(1, 0.2)];
        let rule = BranchingRule::Pseudocost {
            reliability: 1,
            strong_candidates: 0,
        };
        let mut pc = Pseudocosts::new(2);
        assert_eq!(
            select(rule, &c, 0.0, &mut pc, &mut no_probe),
            Choice::Branch(0)
        );
        // Column 1 turns out to move the objective a lot in both directions.
        pc.record(1, false, 100.0);
        pc.record(1, true, 50.0);
        pc.record(0, false, 0.1);
        assert!(pc.reliable(1, 1) && !pc.reliable(0, 1));
        // Column 0: own down ψ 0.1, average up ψ 50: 0.045 · 27.5; column 1: 20 · 40 = 800.
        assert_eq!(
            select(rule, &c, 0.0, &mut pc, &mut no_probe),
            Choice::Branch(1)
        );
    }

    #[test]
    fn strong_branching_records_and_detects_infeasibility() {
        let c = vec![cand(0, 0.5), cand(1, 0.3)];
        let rule = BranchingRule::Pseudocost {
            reliability: 2,
            strong_candidates: 2,
        };
        let mut pc = Pseudocosts::new(2);
        let mut calls = 0;
        let mut probe = |cd: &Candidate, up: bool| {
            calls += 1;
            match (cd.col, up) {
                (0, _) => Probe::Objective(1.0),
                (1, false) => Probe::Objective(3.0),
                _ => Probe::Objective(5.0),
            }
        };
        assert_eq!(
            select(rule, &c, 0.0, &mut pc, &mut probe),
            Choice::Branch(1)
        );
        assert_eq!(calls, 4);
        assert_eq!(pc.count(1, true), 1);
        let mut both_infeasible = |_: &Candidate, _: bool| Probe::Infeasible;
        assert_eq!(
            select(rule, &c, 0.0, &mut pc, &mut both_infeasible),
            Choice::NodeInfeasible
        );
        let mut one_infeasible = |cd: &Candidate, up: bool| {
            if cd.col == 0 && up {
                Probe::Infeasible
            } else {
                Probe::Objective(0.5)
            }
        };
        assert_eq!(
            select(rule, &c, 0.0, &mut pc, &mut one_infeasible),
            Choice::Branch(0)
        );
    }
}

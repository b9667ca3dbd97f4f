//! Strong-branching probes solved side by side when [`Options::threads`] is above 1.
//!
//! At a node, strong branching solves the down child (`x_j ≤ ⌊x̂_j⌋`) and the up child
//! (`x_j ≥ ⌈x̂_j⌉`) of its few most fractional unreliable candidates. Which children it may ask
//! for is known before the first one is solved ([`strong_probes`]), and each is a solve of the
//! node's relaxation with one column bound changed. So when the rule asks for a child that is
//! not solved yet, the search solves a round of `k` (one per solver: the node's own relaxation
//! and `k − 1` from this pool) starting with that child, in the rule's order; the rule reads the
//! answers as if it had solved them one by one. The rule stops after the first candidate with an
//! infeasible child, and it always asks for both children of a candidate, so with `k = 2` a
//! round is exactly one candidate's pair and nothing is wasted; with `k > 2` a round may run past
//! the candidate the rule stops at, and those answers (still counted as relaxations) are unread.
//!
//! Which solver solves which request depends only on the request list and `k`, never on timing,
//! so a search with a given `threads` is deterministic. Whether it equals the one-thread search
//! depends on the relaxation: Clarabel's start every solve cold, but an instance keeps the bound
//! rows it has needed so far, so two instances can solve the same box with different rows (the
//! same optimum, other iterates). With two threads the tests and the planner's runs found the
//! same trees, relaxation counts and answers as with one; that is measured, not guaranteed.
//!
//! [`strong_probes`]: super::branching::strong_probes
//! [`Options::threads`]: modeling::Options::threads

use super::branching::Candidate;
use crate::relaxation::{RelaxResult, Relaxation, RelaxationFactory};
use modeling::{Lowered, SolveError};
use std::time::Instant;

/// One child solve: column `col` gets the bounds `[lo, hi]`, every other column the node's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ProbeRequest {
    /// The branched column.
    pub col: usize,
    /// The up child (`x_col ≥ ⌈x̂⌉`), else the down child (`x_col ≤ ⌊x̂⌋`).
    pub up: bool,
    /// Its lower bound in the child.
    pub lo: f64,
    /// Its upper bound in the child.
    pub hi: f64,
}

impl ProbeRequest {
    /// The down or up child of candidate `c` in the node's box `lo`, `hi`.
    pub fn child(c: &Candidate, up: bool, lo: &[f64], hi: &[f64]) -> Self {
        let (l, h) = if up {
            (c.value.ceil(), hi[c.col])
        } else {
            (lo[c.col], c.value.floor())
        };
        ProbeRequest {
            col: c.col,
            up,
            lo: l,
            hi: h,
        }
    }
}

/// The extra relaxations (one per thread beyond the first).
pub(crate) struct ProbePool {
    workers: Vec<Box<dyn Relaxation>>,
}

impl ProbePool {
    /// `extra` relaxations of `work` from `factory`, each stopping by `deadline`.
    pub fn build(
        factory: &dyn RelaxationFactory,
        work: &Lowered,
        extra: usize,
        deadline: Option<Instant>,
    ) -> Result<Self, SolveError> {
        let mut workers = Vec::with_capacity(extra);
        for _ in 0..extra {
            let mut r = factory.build(work)?;
            r.set_deadline(deadline);
            workers.push(r);
        }
        Ok(ProbePool { workers })
    }

    /// Threads the probes run on: the pool's relaxations and the caller's.
    pub fn threads(&self) -> usize {
        1 + self.workers.len()
    }

    /// Solves every request in the box `lo`, `hi` on `main` and the pool's relaxations (see the
    /// module docs for who solves what), each with `cutoff` ([`Relaxation::set_cutoff`]). A
    /// request reached after `deadline` is not solved (`None`). A panic in a worker is resumed
    /// on the calling thread.
    pub fn solve_all(
        &mut self,
        main: &mut dyn Relaxation,
        lo: &[f64],
        hi: &[f64],
        requests: &[ProbeRequest],
        cutoff: f64,
        deadline: Option<Instant>,
    ) -> Vec<Option<RelaxResult>> {
        main.set_cutoff(cutoff);
        for w in &mut self.workers {
            w.set_cutoff(cutoff);
        }
        let k = 1 + self.workers.len();
        let mut out: Vec<Option<RelaxResult>> = vec![None; requests.len()];
        std::thread::scope(|s| {
            let handles: Vec<_> = self
                .workers
                .iter_mut()
                .enumerate()
                .map(|(w, relax)| {
                    let relax: &mut dyn Relaxation = relax.as_mut();
                    s.spawn(move || solve_share(relax, w + 1, k, lo, hi, requests, deadline))
                })
                .collect();
            let mine = solve_share(main, 0, k, lo, hi, requests, deadline);
            let mut answers = vec![mine];
            for h in handles {
                match h.join() {
                    Ok(v) => answers.push(v),
                    Err(panic) => std::panic::resume_unwind(panic),
                }
            }
            for (j, r) in answers.into_iter().flatten() {
                out[j] = Some(r);
            }
        });
        out
    }
}

/// The requests `first, first + step, …` solved in order on `relax`; stops at `deadline`.
fn solve_share(
    relax: &mut dyn Relaxation,
    first: usize,
    step: usize,
    lo: &[f64],
    hi: &[f64],
    requests: &[ProbeRequest],
    deadline: Option<Instant>,
) -> Vec<(usize, RelaxResult)> {
    let (mut l, mut h) = (lo.to_vec(), hi.to_vec());
    let mut out = Vec::new();
    for j in (first..requests.len()).step_by(step) {
        if deadline.is_some_and(|d| Instant::now() >= d) {
            break;
        }
        let q = requests[j];
        l[q.col] = q.lo;
        h[q.col] = q.hi;
        out.push((j, relax.solve(&l, &h)));
        l[q.col] = lo[q.col];
        h[q.col] = hi[q.col];
    }
    out
}

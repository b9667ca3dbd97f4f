//! Strong-branching probes solved side by side when [`Options::threads`] is above 1.
//!
//! At a node, strong branching solves the down child (`x_j ≤ ⌊x̂_j⌋`) and the up child
//! (`x_j ≥ ⌈x̂_j⌉`) of its few most fractional unreliable candidates. Which children it may ask
//! for is known before the first one is solved ([`strong_probes`]), and each is a solve of the
//! node's relaxation with one column bound changed, so the pool solves them all at once: the
//! node's own relaxation takes requests `0, k, 2k, …`, extra relaxation `w` takes `w, w + k, …`
//! (`k` solvers), each in order. The branching rule then reads the answers in its own order, as
//! if it had solved them one by one; answers it does not read (it stops early once a child
//! proves infeasible) are work spent for nothing, and are counted as relaxations all the same.
//!
//! Which solver solves which request depends only on the request list and the number of
//! threads, never on timing, so a search with a given `threads` is deterministic. With a
//! relaxation that keeps no state between solves (Clarabel's: every solve starts cold) the
//! answers, and so the whole search, are those of one thread.
//!
//! [`strong_probes`]: super::branching::strong_probes
//! [`Options::threads`]: modeling::Options::threads

use crate::relaxation::{RelaxResult, Relaxation, RelaxationFactory};
use modeling::{Lowered, SolveError};
use std::time::Instant;

/// One child solve: column `col` gets the bounds `[lo, hi]`, every other column the node's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ProbeRequest {
    /// The branched column.
    pub col: usize,
    /// Its lower bound in the child.
    pub lo: f64,
    /// Its upper bound in the child.
    pub hi: f64,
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
    /// module docs for who solves what). A request reached after `deadline` is not solved
    /// (`None`). A panic in a worker is resumed on the calling thread.
    pub fn solve_all(
        &mut self,
        main: &mut dyn Relaxation,
        lo: &[f64],
        hi: &[f64],
        requests: &[ProbeRequest],
        deadline: Option<Instant>,
    ) -> Vec<Option<RelaxResult>> {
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

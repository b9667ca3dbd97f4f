//! Search statistics and the optional progress log (stderr, when `Options::verbose`).
//!
//! A log line shows nodes processed, open nodes, the incumbent and the global bound (both in the
//! model's sense), the relative gap `|incumbent − bound| / max(1, |incumbent|)` and the elapsed
//! time; one is printed at most every `log_interval` seconds, plus on every new incumbent and at
//! the end. The log never influences the search (determinism).

use std::time::Instant;

/// Counters of one search.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Counters {
    /// Nodes processed (popped and not pruned by bound before solving).
    pub nodes: u64,
    /// Relaxations solved (nodes, strong branching, heuristics, repairs).
    pub relaxations: u64,
    /// Solver iterations (interior-point or simplex) summed over all relaxations.
    pub iterations: u64,
    /// Strong-branching solves (part of `relaxations`).
    pub probes: u64,
    /// Solver iterations of the strong-branching probes (part of `iterations`).
    pub probe_iterations: u64,
    /// Nodes proven infeasible by propagation before any relaxation.
    pub propagation_pruned: u64,
    /// Relaxations that failed numerically.
    pub failed: u64,
    /// Relaxations solved only to reduced accuracy.
    pub almost: u64,
    /// Candidate points rejected by `Model::check`.
    pub rejected: u64,
    /// Incumbents accepted.
    pub incumbents: u64,
    /// Dives run.
    pub dives: u64,
    /// Children whose strong-branching solve was their relaxation (no second solve).
    pub probes_reused: u64,
    /// Branchings that created one child only: strong branching proved the other infeasible
    /// or above the cutoff.
    pub probe_pruned: u64,
    /// Relaxations stopped at the cutoff ([`RelaxStatus::CutOff`]): nodes and strong-branching probes.
    ///
    /// [`RelaxStatus::CutOff`]: crate::relaxation::RelaxStatus::CutOff
    pub cut_off: u64,
    /// Integer columns tightened by reduced-cost fixing (summed over nodes).
    pub reduced_cost_fixed: u64,
    /// Strong-branching solves done on the probe pool (`Options::threads` > 1), read or not.
    pub pool_probes: u64,
}

/// The progress printer.
pub(crate) struct Progress {
    start: Instant,
    last: f64,
    interval: f64,
    verbose: bool,
    header_done: bool,
}

/// The workspace's gap [`modeling::relative_gap`] `|a − b| / max(1, |a|)` for the log (∞ when
/// either is not finite).
pub(crate) fn rel_gap(incumbent: f64, bound: f64) -> f64 {
    if incumbent.is_finite() && bound.is_finite() {
        modeling::relative_gap(incumbent, bound)
    } else {
        f64::INFINITY
    }
}

fn fmt_num(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.6e}")
    } else {
        "-".to_string()
    }
}

impl Progress {
    /// A printer starting now.
    pub fn new(start: Instant, interval: f64, verbose: bool) -> Self {
        Progress {
            start,
            last: 0.0,
            interval,
            verbose,
            header_done: false,
        }
    }

    /// Seconds since the start.
    pub fn elapsed(&self) -> f64 {
        self.start.elapsed().as_secs_f64()
    }

    /// Prints a free-form message (verbose only).
    pub fn message(&self, text: &str) {
        if self.verbose {
            eprintln!("[bnb] {text}");
        }
    }

    /// Prints a progress line if verbose and `force` or the interval has passed. `incumbent` and
    /// `bound` are in the model's sense (NaN / ±∞ when missing).
    pub fn line(&mut self, force: bool, c: &Counters, open: usize, incumbent: f64, bound: f64) {
        if !self.verbose {
            return;
        }
        let t = self.elapsed();
        if !force && t - self.last < self.interval {
            return;
        }
        self.last = t;
        if !self.header_done {
            self.header_done = true;
            eprintln!(
                "[bnb] {:>9} {:>8} {:>14} {:>14} {:>9} {:>8}",
                "nodes", "open", "incumbent", "bound", "gap", "time"
            );
        }
        let gap = rel_gap(incumbent, bound);
        let gap = if gap.is_finite() {
            format!("{:.3}%", 100.0 * gap)
        } else {
            "-".to_string()
        };
        eprintln!(
            "[bnb] {:>9} {:>8} {:>14} {:>14} {:>9} {:>7.2}s",
            c.nodes,
            open,
            fmt_num(incumbent),
            fmt_num(bound),
            gap,
            t
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gap_definition() {
        assert_eq!(rel_gap(10.0, 9.0), 0.1);
        assert_eq!(rel_gap(0.5, 0.0), 0.5);
        assert_eq!(rel_gap(f64::NAN, 1.0), f64::INFINITY);
        assert_eq!(rel_gap(1.0, f64::NEG_INFINITY), f64::INFINITY);
    }
}

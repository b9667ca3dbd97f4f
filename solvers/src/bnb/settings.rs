//! [`BnbSettings`]: the knobs of the branch-and-bound engine, as a builder with the default
//! documented on each field (Clarabel's `DefaultSettings` shape) and checked once by
//! [`BnbSettings::validate`] when a solve starts. Gap tolerances, node and time limits and
//! verbosity come from [`modeling::Options`], not from here.

use crate::presolve::PresolveSettings;
use modeling::SolveError;

/// How the branching variable is chosen among the fractional integer columns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BranchingRule {
    /// The column whose value is farthest from an integer, `max min(f, 1 − f)`; ties go to the
    /// lowest column index.
    MostFractional,
    /// Pseudocost branching with the product score
    /// `max(ψ⁻ f, ε) · max(ψ⁺ (1 − f), ε)`, where `ψ±` are the mean objective gains per unit of
    /// bound change observed when the column was branched on before.
    ///
    /// A column is *reliable* once both directions have at least `reliability` observations.
    /// Until some candidate is reliable the rule is most-fractional (the initialisation); after
    /// that an unreliable direction uses the average pseudocost of all columns. With
    /// `strong_candidates > 0`, up to that many unreliable candidates (most fractional first) are
    /// strong-branched instead: both children's relaxations are solved and the observed gains
    /// scored directly (reliability branching).
    Pseudocost {
        /// Observations per direction before a column's own pseudocost is trusted.
        reliability: u32,
        /// Unreliable candidates strong-branched per node (0 = none).
        strong_candidates: usize,
    },
}

impl BranchingRule {
    /// Reliability branching: `Pseudocost { reliability: 1, strong_candidates: 4 }`. Measured on
    /// footstep-like region-assignment models it needs 3–30× fewer nodes than the default (e.g.
    /// 140 binaries, MISOCP: 347 nodes / 2.0 s against 9 723 nodes / 26 s), at the price of up to
    /// eight extra relaxations per node while pseudocosts are unreliable.
    pub fn reliability() -> Self {
        BranchingRule::Pseudocost {
            reliability: 1,
            strong_candidates: 4,
        }
    }
}

impl Default for BranchingRule {
    /// [`BranchingRule::reliability`]: pseudocosts, with strong branching on 4 candidates until a
    /// variable has one observation. Measured on the planner's steps.json (pattern encoding): 8.9 s
    /// and 1 641 nodes for the four plans, against 9.9 s / 2 886 nodes without strong branching;
    /// on a footstep-like MISOCP 347 nodes against 9 723. Since the search keeps the probes'
    /// findings (children not created, probe solves reused, gains recorded once), the four
    /// steps.json plans (each solved alone from the same start) take 249 nodes and 739
    /// relaxations instead of 341 and 924 (flat `N_f = 16`: 11 / 39 instead of 12 / 45).
    fn default() -> Self {
        BranchingRule::Pseudocost {
            reliability: 1,
            strong_candidates: 4,
        }
    }
}

/// Which child a depth-first plunge visits first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ChildOrder {
    /// The child the relaxation value rounds to (ties go up). The default.
    #[default]
    Rounding,
    /// Always the up branch (`x ≥ ⌈v⌉`) first: good for selection constraints `Σ s = 1`.
    Up,
    /// Always the down branch first.
    Down,
}

/// Which variable a dive bounds next.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DiveRule {
    /// Fractional diving: the least fractional candidate, rounded to the nearest integer.
    Fractional,
    /// Up diving: the candidate with the largest fractional part, rounded up (`x ≥ ⌈v⌉`) —
    /// for selection rows `Σ z = 1` this picks one alternative per step.
    #[default]
    Up,
}

/// Settings of [`BranchAndBound`](super::BranchAndBound). Build with
/// `BnbSettings::default().branching(..).diving(..)`.
#[derive(Clone, Debug, PartialEq)]
pub struct BnbSettings {
    /// Branching rule. Default: [`BranchingRule::default`] (pseudocost, most-fractional
    /// initialisation).
    pub branching: BranchingRule,
    /// Child visited first while plunging. Default: [`ChildOrder::Rounding`].
    pub child_order: ChildOrder,
    /// A value within this distance of an integer counts as integral (in `[1e-9, 0.1]`).
    /// Default `1e-6`.
    pub integrality_tol: f64,
    /// Tolerance of the [`modeling::Model::check`] every incumbent must pass (in
    /// `[1e-12, 1e-2]`). Default `1e-6`.
    pub check_tol: f64,
    /// Run root presolve (bound and big-M coefficient tightening) when available. Default `true`.
    pub presolve: bool,
    /// Settings of the root presolve. Default: [`PresolveSettings::default`].
    pub presolve_settings: PresolveSettings,
    /// Propagate the branched column's rows at each node. Default `true`.
    pub node_propagation: bool,
    /// Propagation rounds per node (round 1: rows of the branched column; later rounds: rows of
    /// the columns the previous round tightened). Default `1`.
    pub propagation_rounds: usize,
    /// Reduced-cost fixing: at a node whose relaxation gives reduced costs (LP relaxations),
    /// tighten every integer column whose move off its bound would raise the bound past the
    /// cutoff, for the node's whole subtree. Default `true`.
    pub reduced_cost_fixing: bool,
    /// Plunging after the first incumbent: the preferred child of a branching is the next node
    /// while its bound is at most `best + plunge_quotient·(cutoff − best)` (`best` the smallest
    /// open bound; in `[0, 1]`, 0 = pure best bound). Default `0`; [`BranchAndBound::lp_nlp`]
    /// uses `0.03`, where the next node's LP starts from the last one's basis.
    ///
    /// [`BranchAndBound::lp_nlp`]: crate::BranchAndBound::lp_nlp
    pub plunge_quotient: f64,
    /// Also solve the un-presolved root relaxation to report `Stats::root_bound` when presolve
    /// changed the model. Default `true`.
    pub root_bound_before_presolve: bool,
    /// Try rounding the relaxation point at every node that runs heuristics. Default `true`.
    pub rounding: bool,
    /// When a rounded point fails the check, fix the integers and re-solve the continuous part.
    /// Default `true`.
    pub repair: bool,
    /// Fractional diving: run at the root and then every `dive_frequency` nodes (0 = root only).
    /// Default `50`.
    pub dive_frequency: u64,
    /// Relaxations one dive may solve (0 disables diving). Default `60`.
    pub dive_max_solves: usize,
    /// The dive's variable rule. Default [`DiveRule::Up`].
    pub dive_rule: DiveRule,
    /// Seconds between progress lines when `Options::verbose` (finite, > 0). Default `1.0`.
    pub log_interval: f64,
}

impl Default for BnbSettings {
    fn default() -> Self {
        BnbSettings {
            branching: BranchingRule::default(),
            child_order: ChildOrder::default(),
            integrality_tol: 1e-6,
            check_tol: 1e-6,
            presolve: true,
            presolve_settings: PresolveSettings::default(),
            node_propagation: true,
            propagation_rounds: 1,
            reduced_cost_fixing: true,
            plunge_quotient: 0.0,
            root_bound_before_presolve: true,
            rounding: true,
            repair: true,
            dive_frequency: 50,
            dive_max_solves: 60,
            dive_rule: DiveRule::default(),
            log_interval: 1.0,
        }
    }
}

impl BnbSettings {
    /// Checks the fields with a range (`integrality_tol`, `check_tol`, `plunge_quotient`,
    /// `log_interval`); the
    /// error names the field. Called once at the start of every solve.
    pub fn validate(&self) -> Result<(), SolveError> {
        let owner = "BnbSettings";
        let t = self.integrality_tol;
        let ok = (1e-9..=0.1).contains(&t);
        SolveError::check_setting(ok, owner, "integrality_tol", t, "in [1e-9, 0.1]")?;
        let t = self.check_tol;
        let ok = (1e-12..=1e-2).contains(&t);
        SolveError::check_setting(ok, owner, "check_tol", t, "in [1e-12, 1e-2]")?;
        let q = self.plunge_quotient;
        let ok = (0.0..=1.0).contains(&q);
        SolveError::check_setting(ok, owner, "plunge_quotient", q, "in [0, 1]")?;
        let t = self.log_interval;
        let ok = t.is_finite() && t > 0.0;
        SolveError::check_setting(ok, owner, "log_interval", t, "a finite number > 0")
    }
    /// Sets the branching rule.
    pub fn branching(mut self, rule: BranchingRule) -> Self {
        self.branching = rule;
        self
    }
    /// Sets the plunging child order.
    pub fn child_order(mut self, order: ChildOrder) -> Self {
        self.child_order = order;
        self
    }
    /// Sets the integrality tolerance (clamped to `[1e-9, 0.1]`).
    pub fn integrality_tol(mut self, tol: f64) -> Self {
        self.integrality_tol = clamp_tol(tol, 1e-9, 0.1, 1e-6);
        self
    }
    /// Sets the incumbent check tolerance (clamped to `[1e-12, 1e-2]`).
    pub fn check_tol(mut self, tol: f64) -> Self {
        self.check_tol = clamp_tol(tol, 1e-12, 1e-2, 1e-6);
        self
    }
    /// Turns root presolve on or off.
    pub fn presolve(mut self, on: bool) -> Self {
        self.presolve = on;
        self
    }
    /// Sets the root presolve settings.
    pub fn presolve_settings(mut self, s: PresolveSettings) -> Self {
        self.presolve_settings = s;
        self
    }
    /// Turns node propagation on or off.
    pub fn node_propagation(mut self, on: bool) -> Self {
        self.node_propagation = on;
        self
    }
    /// Sets the propagation rounds per node (0 turns node propagation off).
    pub fn propagation_rounds(mut self, rounds: usize) -> Self {
        self.propagation_rounds = rounds;
        self
    }
    /// Sets the plunging quotient (see the field).
    pub fn plunge_quotient(mut self, quotient: f64) -> Self {
        self.plunge_quotient = quotient;
        self
    }
    /// Turns reduced-cost fixing on or off.
    pub fn reduced_cost_fixing(mut self, on: bool) -> Self {
        self.reduced_cost_fixing = on;
        self
    }
    /// Turns the un-presolved root solve (for `Stats::root_bound`) on or off.
    pub fn root_bound_before_presolve(mut self, on: bool) -> Self {
        self.root_bound_before_presolve = on;
        self
    }
    /// Turns the rounding heuristic on or off.
    pub fn rounding(mut self, on: bool) -> Self {
        self.rounding = on;
        self
    }
    /// Turns fix-and-resolve repair of rounded points on or off.
    pub fn repair(mut self, on: bool) -> Self {
        self.repair = on;
        self
    }
    /// Sets how often to dive (`0` = root only) and the relaxation budget per dive (`0` = never).
    pub fn diving(mut self, frequency: u64, max_solves: usize) -> Self {
        self.dive_frequency = frequency;
        self.dive_max_solves = max_solves;
        self
    }
    /// Sets the dive rule.
    pub fn dive_rule(mut self, rule: DiveRule) -> Self {
        self.dive_rule = rule;
        self
    }
    /// Sets the progress log interval in seconds.
    pub fn log_interval(mut self, seconds: f64) -> Self {
        self.log_interval = if seconds.is_finite() && seconds > 0.0 {
            seconds
        } else {
            1.0
        };
        self
    }
}

fn clamp_tol(t: f64, lo: f64, hi: f64, default: f64) -> f64 {
    if t.is_finite() {
        t.clamp(lo, hi)
    } else {
        default
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_documented_values() {
        let s = BnbSettings::default();
        assert_eq!(s.branching, BranchingRule::reliability());
        assert_eq!(s.integrality_tol, 1e-6);
        assert_eq!(s.check_tol, 1e-6);
        assert!(s.presolve && s.node_propagation && s.rounding && s.repair);
        assert_eq!(s.propagation_rounds, 1);
        assert_eq!((s.dive_frequency, s.dive_max_solves), (50, 60));
        assert_eq!(s.dive_rule, DiveRule::Up);
        assert_eq!(
            BranchingRule::reliability(),
            BranchingRule::Pseudocost {
                reliability: 1,
                strong_candidates: 4
            }
        );
    }

    #[test]
    fn validate_names_the_field() {
        assert_eq!(BnbSettings::default().validate(), Ok(()));
        let s = BnbSettings {
            check_tol: f64::NAN,
            ..BnbSettings::default()
        };
        let e = s.validate().unwrap_err().to_string();
        assert!(
            e.contains("BnbSettings") && e.contains("`check_tol`"),
            "{e}"
        );
        for q in [-0.1, 1.5, f64::NAN] {
            let e = BnbSettings::default()
                .plunge_quotient(q)
                .validate()
                .unwrap_err()
                .to_string();
            assert!(e.contains("`plunge_quotient`"), "{e}");
        }
        assert!(s.reduced_cost_fixing && s.plunge_quotient == 0.0);
    }

    #[test]
    fn builder_clamps_bad_values() {
        let s = BnbSettings::default()
            .integrality_tol(f64::NAN)
            .check_tol(5.0)
            .log_interval(-1.0);
        assert_eq!(s.integrality_tol, 1e-6);
        assert_eq!(s.check_tol, 1e-2);
        assert_eq!(s.log_interval, 1.0);
    }
}

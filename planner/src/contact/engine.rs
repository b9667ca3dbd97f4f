//! [`EngineByRegions`]: the stage-1 engine chosen by the model's region binaries per movable
//! step — the `auto` backend of `strider plan` and `strider.plan`.
//!
//! Which mixed-integer engine solves a stage-1 model (§2) fastest depends on how many regions
//! each movable step may choose from (S13's `H[j,r]`, after region pruning). Measured on
//! 12-step plans (solvers/BENCHMARKS.md, "The auto backend"): the LP/NLP-based branch-and-bound
//! wins where steps choose among few regions (the bundled scenarios, most generated families:
//! up to 48 region binaries, or up to 12 distinct regions as on blocks.json, whose steps may
//! each reach most of its blocks), outer approximation where they choose among many (dense
//! stepping stones, rubble fields, the many-region grids: 74 region binaries over 14 regions and
//! more, where LP/NLP branch-and-bound can miss the time limit). The rule is a count, so the
//! choice is deterministic: more than [`EngineByRegions::max_per_step`] region binaries per
//! movable step (default [`MAX_REGION_BINARIES_PER_STEP`]) **and** more than
//! [`EngineByRegions::max_regions`] distinct regions (default [`MAX_REGIONS`]) → the
//! many-regions engine, otherwise the few-regions one. Either engine solves the same model to
//! the same optimum; only the time differs.
//!
//! The count reads the model's variable names as the `regions` and `footholds` parts declare
//! them (binaries `H[j,r]`, movable-foot variables `f[j].x`); a model without them (another
//! formulation, a model that is not stage 1) goes to the few-regions engine.

use std::collections::BTreeSet;

use modeling::{
    Capabilities, Model, Options, Session, Solution, SolveError, SolveSession, Solver, VarKind,
};

/// Region binaries per movable step above which [`EngineByRegions`] takes its many-regions
/// engine (measured on 12-step plans: module docs).
pub const MAX_REGION_BINARIES_PER_STEP: f64 = 5.0;

/// Distinct regions with a binary above which (together with
/// [`MAX_REGION_BINARIES_PER_STEP`]) [`EngineByRegions`] takes its many-regions engine.
pub const MAX_REGIONS: usize = 12;

/// Name of the dispatching backend.
pub const NAME: &str = "auto";

/// The region binaries `H[j,r]`, their distinct regions `r` and the movable steps (`f[j].x`) of
/// a stage-1 model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RegionCount {
    /// Binaries named `H[…]`.
    pub region_binaries: usize,
    /// Distinct regions `r` among the binaries `H[j,r]`.
    pub regions: usize,
    /// Variables named `f[j].x` (one per movable step).
    pub movable_steps: usize,
}

impl RegionCount {
    /// Counts the region binaries and movable steps of `model`.
    pub fn of(model: &Model) -> Self {
        let mut regions = BTreeSet::new();
        let mut count = RegionCount {
            region_binaries: 0,
            regions: 0,
            movable_steps: 0,
        };
        for v in model.vars() {
            let Some(d) = model.var_data(v) else { continue };
            if d.kind == VarKind::Binary && d.name.starts_with("H[") {
                count.region_binaries += 1;
                // `H[j,r]`: the region is what follows the comma.
                if let Some((_, r)) = d.name.split_once(',') {
                    regions.insert(r.trim_end_matches(']'));
                }
            } else if d.name.starts_with("f[") && d.name.ends_with("].x") {
                count.movable_steps += 1;
            }
        }
        count.regions = regions.len();
        count
    }

    /// Region binaries per movable step (0 without movable steps).
    pub fn per_step(&self) -> f64 {
        if self.movable_steps == 0 {
            0.0
        } else {
            self.region_binaries as f64 / self.movable_steps as f64
        }
    }
}

/// A backend that solves each stage-1 model with one of two engines, chosen by the model's
/// region binaries per movable step and its distinct regions (module docs). Answers carry the
/// chosen engine's name in [`Solution::backend`].
pub struct EngineByRegions {
    few_regions: Box<dyn Solver>,
    many_regions: Box<dyn Solver>,
    /// Region binaries per movable step above which (and above `max_regions` distinct regions)
    /// the many-regions engine solves.
    pub max_per_step: f64,
    /// Distinct regions above which (and above `max_per_step`) the many-regions engine solves.
    pub max_regions: usize,
}

impl EngineByRegions {
    /// `many_regions` for models with more than [`MAX_REGION_BINARIES_PER_STEP`] region binaries
    /// per movable step over more than [`MAX_REGIONS`] distinct regions, `few_regions` for the
    /// others.
    pub fn new(few_regions: Box<dyn Solver>, many_regions: Box<dyn Solver>) -> Self {
        EngineByRegions {
            few_regions,
            many_regions,
            max_per_step: MAX_REGION_BINARIES_PER_STEP,
            max_regions: MAX_REGIONS,
        }
    }

    /// Whether `model` goes to the many-regions engine.
    pub fn takes_many_regions(&self, model: &Model) -> bool {
        let c = RegionCount::of(model);
        c.per_step() > self.max_per_step && c.regions > self.max_regions
    }

    /// The engine that solves `model`.
    pub fn engine_for(&self, model: &Model) -> &dyn Solver {
        if self.takes_many_regions(model) {
            self.many_regions.as_ref()
        } else {
            self.few_regions.as_ref()
        }
    }
}

impl Solver for EngineByRegions {
    fn name(&self) -> &str {
        NAME
    }

    /// The classes both engines accept.
    fn capabilities(&self) -> Capabilities {
        let many = self.many_regions.capabilities().classes;
        Capabilities {
            classes: self
                .few_regions
                .capabilities()
                .classes
                .into_iter()
                .filter(|c| many.contains(c))
                .collect(),
        }
    }

    fn solve(&self, model: &Model, options: &Options) -> Result<Solution, SolveError> {
        self.engine_for(model).solve(model, options)
    }

    /// One session per engine, opened when a model first goes to it.
    fn session(&self) -> Option<Box<dyn SolveSession + '_>> {
        Some(Box::new(EngineByRegionsSession {
            choice: self,
            few_regions: None,
            many_regions: None,
        }))
    }
}

/// [`EngineByRegions`]'s session: each engine's own session, kept across the solves it gets.
struct EngineByRegionsSession<'s> {
    choice: &'s EngineByRegions,
    few_regions: Option<Session<'s>>,
    many_regions: Option<Session<'s>>,
}

impl SolveSession for EngineByRegionsSession<'_> {
    fn solve(&mut self, model: &Model, options: &Options) -> Result<Solution, SolveError> {
        let choice = self.choice;
        let (slot, engine) = if choice.takes_many_regions(model) {
            (&mut self.many_regions, choice.many_regions.as_ref())
        } else {
            (&mut self.few_regions, choice.few_regions.as_ref())
        };
        slot.get_or_insert_with(|| Session::open(engine))
            .solve(model, options)
    }

    fn reuses(&self) -> u64 {
        self.few_regions.as_ref().map_or(0, |s| s.reuses())
            + self.many_regions.as_ref().map_or(0, |s| s.reuses())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model named as stage 1 names its variables: `steps` movable feet `f[j].x` and
    /// `binaries` region binaries `H[j,r]` spread over `regions` regions.
    fn named(steps: usize, binaries: usize, regions: usize) -> Model {
        let mut m = Model::new("named");
        for j in 0..steps {
            m.continuous(format!("f[{}].x", j + 4), -1.0, 1.0)
                .expect("foot");
        }
        // Binary b is H[4 + b / regions, b % regions]: unique names, `regions` distinct r.
        for b in 0..binaries {
            m.binary(format!("H[{},{}]", 4 + b / regions, b % regions))
                .expect("region binary");
        }
        m
    }

    /// Both counts must exceed their thresholds (strictly) for the many-regions engine.
    #[test]
    fn the_rule_needs_both_counts_above_their_thresholds() {
        let choice = EngineByRegions::new(Box::new(Named("few")), Box::new(Named("many")));
        let cases = [
            (named(12, 61, 13), true),  // 5.08 per step over 13 regions
            (named(12, 60, 13), false), // exactly 5 per step
            (named(12, 61, 12), false), // exactly 12 regions
            (named(12, 200, 5), false), // many binaries, few regions
            (named(12, 24, 24), false), // many regions, 2 per step
            (named(0, 61, 13), false),  // no movable steps
        ];
        for (k, (m, many)) in cases.iter().enumerate() {
            let c = RegionCount::of(m);
            assert_eq!(choice.takes_many_regions(m), *many, "case {k}: {c:?}");
            let expected = if *many { "many" } else { "few" };
            assert_eq!(choice.engine_for(m).name(), expected, "case {k}");
        }
        let c = RegionCount::of(&cases[0].0);
        assert_eq!(
            (c.region_binaries, c.regions, c.movable_steps),
            (61, 13, 12)
        );
    }

    /// A stand-in engine that only has a name (the rule never solves).
    struct Named(&'static str);
    impl Solver for Named {
        fn name(&self) -> &str {
            self.0
        }
        fn capabilities(&self) -> Capabilities {
            Capabilities::all()
        }
        fn solve(&self, _: &Model, _: &Options) -> Result<Solution, SolveError> {
            Err(SolveError::Backend {
                backend: self.0.into(),
                message: "a stand-in".into(),
            })
        }
    }
}

//! The branch-and-bound loop (minimisation form throughout; the sign of a maximisation is
//! restored only in the returned [`Solution`]).
//!
//! ```text
//! lower(model) ─► presolve (optional) ─► relaxation (built once)
//!       ─► the model's start point (Model::set_start), checked or repaired ─► root node
//! loop: pick node (DFS until the first incumbent, then best bound)
//!       stop on time / node limit; prune if bound ≥ incumbent − gap
//!       box = root box ∩ bound changes; propagate the branched column (optional; may prune)
//!       solve relaxation (with the cutoff incumbent − gap: a relaxation may stop once its
//!                 bound passes it, `CutOff`) ─► infeasible or cut off: prune │ failed: split
//!                 the first free integer
//!       bound ≥ incumbent − gap: prune
//!       integral: round, Model::check in the original model (repair by re-solving with the
//!                 integers fixed), accept or drop
//!       heuristics (root and every k nodes): rounding + repair, fractional diving
//!       branch (most fractional / pseudocost / reliability) ─► two children, or one when
//!              strong branching proved the other side infeasible; a probed child keeps its
//!              probe solve (bound, point), reused when the point lies in its propagated box
//! ```
//!
//! Pruning uses the workspace's one gap definition, `z_inc − z ≤ max(abs_gap,
//! rel_gap·max(1, |z_inc|))` ([`modeling::gap_tolerance`]), through one cutoff
//! ([`pruning_cutoff`]: the tolerance where it is smallest between the cutoff and the
//! incumbent, so the gap stays closed as the incumbent improves). A node's bound is its
//! relaxation's `bound` (the dual objective — below the primal value after a reduced-accuracy
//! solve), never less than its parent's. The returned `best_bound` is the smallest bound of any
//! open or dropped node and of every part of the tree discarded by the cutoff (nodes, strong-
//! branching children, reduced-cost fixings), capped by the incumbent, so the reported gap is
//! honest also after a limit and when the search stopped at a point inside the gap.
//!
//! What is a proof and what is not:
//!
//! - `Infeasible` and `CutOff` relaxations are pruned (a cut-off node records its proven bound
//!   as the branching's pseudocost gain, a lower estimate; strong-branching probes and dives get
//!   the cutoff too, repairs and the start point never); `AlmostInfeasible` (reduced accuracy) and
//!   `AlmostUnbounded` ones are not proofs: like a failed relaxation the node is split on its
//!   first free integer, and with none left dropped with its parent's bound, which stays in the
//!   global bound.
//! - A proven `Unbounded` relaxation ends the search: `Unbounded` with the incumbent as its
//!   point when there is one (or for a continuous model); without one the feasibility problem
//!   (objective 0) decides: a feasible point makes it `Unbounded` (that point attached), a proof
//!   of infeasibility `Infeasible`, anything else `InfeasibleOrUnbounded`.
//! - At the end, with the gap closed over every open and dropped node: `Optimal` if every
//!   bound used came from an exact solve, `AlmostOptimal` if some came from reduced-accuracy
//!   solves. Closed only when the almost-infeasible nodes are left out: `AlmostOptimal` (with the
//!   honest, open `best_bound`). Otherwise `NumericalError` with the incumbent. Without an
//!   incumbent: `NumericalError` after failures, `AlmostInfeasible` if only almost-infeasible
//!   nodes were dropped, else `Infeasible`.
//! - Limits: the time limit is a deadline for every relaxation solve (node, strong-branching
//!   probe, repair, dive), so the search stops within one interior-point iteration of it.

use super::branching::{self, Candidate, Choice, Probe, Pseudocosts};
use super::heuristics;
use super::presolve_adapter::{self, NodePropagator, RootPresolve};
use super::probe_pool::{ProbePool, ProbeRequest};
use super::reduced_cost;
use super::settings::{BnbSettings, BranchingRule, ChildOrder};
use super::stats::{Counters, Progress};
use super::tree::{self, BoundChange, Branch, Node, OpenNodes};
use crate::common::incumbent::Incumbents;
use crate::common::termination::{self, Limit};
use crate::relaxation::{RelaxResult, RelaxStatus, Relaxation, RelaxationFactory};
use modeling::{Interrupt, Lowered, Model, Options, Solution, SolveError, Stats, Status};
use std::time::Instant;

/// Backend name.
pub(crate) const NAME: &str = "branch-and-bound";

struct Search<'a> {
    options: &'a Options,
    settings: &'a BnbSettings,
    original: Lowered,
    integer_cols: Vec<usize>,
    root_lo: Vec<f64>,
    root_hi: Vec<f64>,
    relax: Box<dyn Relaxation>,
    /// Extra relaxations for strong-branching probes (`Options::threads` > 1).
    pool: Option<ProbePool>,
    propagator: Option<NodePropagator>,
    pc: Pseudocosts,
    incumbents: Incumbents<'a>,
    open: OpenNodes,
    counters: Counters,
    progress: Progress,
    start: Instant,
    /// Smallest bound of the nodes dropped after numerical failures.
    dropped_bound: f64,
    /// The smallest bound proven for a part of the tree discarded by the cutoff (a node, a
    /// strong-branching child, a reduced-cost fixing): within the gap of an incumbent, so the
    /// search need not look there, but its optimum may still be below the incumbent. Part of
    /// the reported bound, never of the decision that the gap is closed.
    pruned_bound: f64,
    /// Smallest bound of the nodes dropped as infeasible to reduced accuracy only.
    almost_bound: f64,
    /// True once a bound or a pruning decision rested on a reduced-accuracy solve.
    uncertain: bool,
    /// The time limit as an instant.
    deadline: Option<Instant>,
    next_id: u64,
    root_objective: Option<f64>,
    root_almost: bool,
}

/// What a branch-and-bound session keeps from one solve for the next
/// ([`super::BnbSession`]): the last model as lowered, its presolved form, and the relaxation
/// the search used.
pub(crate) struct Kept {
    original: Lowered,
    work: Lowered,
    /// Whether presolve ran and whether it changed anything.
    presolve: (bool, bool),
    relax: Box<dyn Relaxation>,
    /// The relaxation of the un-presolved model (`BnbSettings::root_bound_before_presolve`).
    root: Option<Box<dyn Relaxation>>,
}

impl Kept {
    fn new(
        original: Lowered,
        work: Lowered,
        presolve: (bool, bool),
        relax: Box<dyn Relaxation>,
        root: Option<Box<dyn Relaxation>>,
    ) -> Self {
        Kept {
            original,
            work,
            presolve,
            relax,
            root,
        }
    }
}

/// Whether `a` and `b` have the same columns (bounds and kinds), rows and cones, so that
/// presolve — which reads neither objective — gives both the same presolved constraints.
fn same_constraints(a: &Lowered, b: &Lowered) -> bool {
    a.columns == b.columns
        && a.rows == b.rows
        && a.cones == b.cones
        && a.objective.negated == b.objective.negated
}

/// The presolved model of `original` — the kept one with `original`'s objective when `earlier`
/// had the same constraints, else a new presolve — with whether presolve ran and changed
/// anything, and the kept relaxation (if any) to reload; `None` when presolve proves the model
/// infeasible.
type Presolved = (Lowered, bool, bool, Option<Box<dyn Relaxation>>);
fn presolve_or_reuse(
    original: &Lowered,
    earlier: Option<Kept>,
    settings: &BnbSettings,
    progress: &Progress,
) -> Option<Presolved> {
    match earlier {
        Some(k) if same_constraints(&k.original, original) => {
            let mut work = k.work;
            work.objective = original.objective.clone();
            progress.message("presolve: constraints unchanged since the last solve, reused");
            Some((work, k.presolve.0, k.presolve.1, Some(k.relax)))
        }
        other => {
            let mut work = original.clone();
            let (ran, changed) = root_presolve(&mut work, settings, progress)?;
            Some((work, ran, changed, other.map(|k| k.relax)))
        }
    }
}

/// Solves `model` by branch-and-bound on relaxations built by `factory`.
pub(crate) fn solve(
    model: &Model,
    options: &Options,
    settings: &BnbSettings,
    factory: &dyn RelaxationFactory,
) -> Result<Solution, SolveError> {
    solve_kept(model, options, settings, factory, &mut None).map(|(sol, _)| sol)
}

/// [`solve`] with what an earlier solve left in `kept`: when `model` has the constraints of
/// that solve's model, its presolve is reused (only the objective is new); when the
/// (presolved) model lays out like the kept relaxation's, that relaxation is reloaded
/// ([`Relaxation::reload`]) instead of built. Leaves this solve's state in `kept` and says
/// whether the relaxation was reused.
pub(crate) fn solve_kept(
    model: &Model,
    options: &Options,
    settings: &BnbSettings,
    factory: &dyn RelaxationFactory,
    kept: &mut Option<Kept>,
) -> Result<(Solution, bool), SolveError> {
    options.validate()?;
    settings.validate()?;
    let start = Instant::now();
    let original = modeling::lower(model)?;
    let progress = Progress::new(start, settings.log_interval, options.verbose);
    let mut earlier = kept.take();
    let mut root_relax = earlier.as_mut().and_then(|k| k.root.take());
    let Some((work, presolve_ran, presolve_changed, old_relax)) =
        presolve_or_reuse(&original, earlier, settings, &progress)
    else {
        return Ok((infeasible_by_presolve(start), false));
    };
    let deadline = options.time_limit.and_then(|t| start.checked_add(t));
    let (relax, reused) = relaxation_for(factory, &work, old_relax, deadline)?;
    let mut extra = Counters::default();
    let unpresolved_root = presolve_changed
        .then(|| {
            unpresolved_root(
                factory,
                (&original, &mut root_relax),
                settings,
                deadline,
                &mut extra,
            )
        })
        .transpose()?;
    let mut search = new_search(
        (options, settings),
        factory,
        model,
        (original, &work),
        relax,
        (extra, progress),
        (start, deadline),
    )?;
    search.try_start(model);
    let outcome = search.run();
    let sol = search.finish(outcome, unpresolved_root, presolve_ran);
    let presolve = (presolve_ran, presolve_changed);
    *kept = Some(Kept::new(
        search.original,
        work,
        presolve,
        search.relax,
        root_relax,
    ));
    if sol.status == Status::InfeasibleOrUnbounded {
        let sol = settle_unbounded(sol, model, options, settings, factory, start, deadline)?;
        return Ok((sol, reused));
    }
    Ok((sol, reused))
}

/// The search of `work` (presolved from `original`) on `relax`, before its root.
fn new_search<'a>(
    (options, settings): (&'a Options, &'a BnbSettings),
    factory: &dyn RelaxationFactory,
    model: &'a Model,
    (original, work): (Lowered, &Lowered),
    relax: Box<dyn Relaxation>,
    (counters, progress): (Counters, Progress),
    (start, deadline): (Instant, Option<Instant>),
) -> Result<Search<'a>, SolveError> {
    let integer_cols = integer_columns(work);
    let (pool, propagator) = node_helpers(
        factory,
        work,
        options,
        settings,
        deadline,
        !integer_cols.is_empty(),
    )?;
    log_model(&progress, work, integer_cols.len(), factory.name());
    let incumbents = Incumbents::new(model, &original.objective, settings.check_tol);
    Ok(Search {
        options,
        settings,
        root_lo: work.columns.iter().map(|c| c.lo).collect(),
        root_hi: work.columns.iter().map(|c| c.hi).collect(),
        original,
        integer_cols,
        relax,
        pool,
        propagator,
        pc: Pseudocosts::new(work.columns.len()),
        incumbents,
        open: OpenNodes::default(),
        counters,
        progress,
        start,
        dropped_bound: f64::INFINITY,
        pruned_bound: f64::INFINITY,
        almost_bound: f64::INFINITY,
        uncertain: false,
        deadline,
        next_id: 0,
        root_objective: None,
        root_almost: false,
    })
}

/// The relaxation of `work`: `old` reloaded when it takes `work`'s structure
/// ([`Relaxation::reload`]), else a new one from `factory`; and whether it was reused.
fn relaxation_for(
    factory: &dyn RelaxationFactory,
    work: &Lowered,
    old: Option<Box<dyn Relaxation>>,
    deadline: Option<Instant>,
) -> Result<(Box<dyn Relaxation>, bool), SolveError> {
    let (mut relax, reused) = match old.map(|mut r| (r.reload(work), r)) {
        Some((true, r)) => (r, true),
        _ => (factory.build(work)?, false),
    };
    relax.set_deadline(deadline);
    Ok((relax, reused))
}

/// The answer when root presolve proves the model infeasible.
fn infeasible_by_presolve(start: Instant) -> Solution {
    let mut s = Solution::without_point(Status::Infeasible, NAME);
    s.stats.seconds = start.elapsed().as_secs_f64();
    s
}

/// The strong-branching probe pool and the node propagator of a search (none without
/// integers).
fn node_helpers(
    factory: &dyn RelaxationFactory,
    work: &Lowered,
    options: &Options,
    settings: &BnbSettings,
    deadline: Option<Instant>,
    integers: bool,
) -> Result<(Option<ProbePool>, Option<NodePropagator>), SolveError> {
    if !integers {
        return Ok((None, None));
    }
    let pool = probe_pool(factory, work, options, settings, deadline)?;
    let propagator = settings
        .node_propagation
        .then(|| NodePropagator::new(work, settings.propagation_rounds))
        .flatten();
    Ok((pool, propagator))
}

/// The probe pool of a search with integers, `options.threads` > 1 and strong branching: one
/// extra relaxation per further thread, at most one per probe of a node beyond the first.
fn probe_pool(
    factory: &dyn RelaxationFactory,
    work: &Lowered,
    options: &Options,
    settings: &BnbSettings,
    deadline: Option<Instant>,
) -> Result<Option<ProbePool>, SolveError> {
    let probes = match settings.branching {
        BranchingRule::Pseudocost {
            strong_candidates, ..
        } => 2 * strong_candidates,
        BranchingRule::MostFractional => 0,
    };
    let extra = options
        .threads
        .saturating_sub(1)
        .min(probes.saturating_sub(1));
    if extra == 0 {
        return Ok(None);
    }
    ProbePool::build(factory, work, extra, deadline).map(Some)
}

/// The integral columns of `work`, in order.
fn integer_columns(work: &Lowered) -> Vec<usize> {
    work.columns
        .iter()
        .enumerate()
        .filter(|(_, c)| c.kind.is_integral())
        .map(|(j, _)| j)
        .collect()
}

/// Logs the size of the model searched and the relaxation backend.
fn log_model(progress: &Progress, work: &Lowered, integers: usize, relaxation: &str) {
    progress.message(&format!(
        "{}: {} columns ({} integer), {} rows, {} cones; relaxation on {}",
        work.name,
        work.columns.len(),
        integers,
        work.rows.len(),
        work.cones.len(),
        relaxation
    ));
}

/// The root relaxation bound of the original model of a model presolve changed (`Search::finish`
/// reports it as `Stats::root_bound`): solved only when `settings.root_bound_before_presolve`,
/// `None` when not solved or not optimal.
fn unpresolved_root(
    factory: &dyn RelaxationFactory,
    (original, kept): (&Lowered, &mut Option<Box<dyn Relaxation>>),
    settings: &BnbSettings,
    deadline: Option<Instant>,
    counters: &mut Counters,
) -> Result<Option<f64>, SolveError> {
    if settings.root_bound_before_presolve {
        root_bound(factory, (original, kept), deadline, counters)
    } else {
        Ok(None)
    }
}

/// Root presolve of `work` when `settings.presolve`: `Some((ran, changed))`, or `None` when it
/// proves the model infeasible.
fn root_presolve(
    work: &mut Lowered,
    settings: &BnbSettings,
    progress: &Progress,
) -> Option<(bool, bool)> {
    if !settings.presolve {
        return Some((false, false));
    }
    match presolve_adapter::presolve_root(work, &settings.presolve_settings) {
        RootPresolve::Done { report, changed } => {
            progress.message(&report.to_string());
            Some((true, changed))
        }
        RootPresolve::Infeasible(reason) => {
            progress.message(&format!("presolve: {reason}"));
            None
        }
    }
}

/// The root relaxation bound of the un-presolved `original` (for `Stats::root_bound`), `None`
/// when that solve is not optimal; its solve is counted in `counters`. The relaxation is the
/// one in `kept` when it reloads `original` ([`Relaxation::reload`]), and is left there.
fn root_bound(
    factory: &dyn RelaxationFactory,
    (original, kept): (&Lowered, &mut Option<Box<dyn Relaxation>>),
    deadline: Option<Instant>,
    counters: &mut Counters,
) -> Result<Option<f64>, SolveError> {
    let (r, _) = relaxation_for(factory, original, kept.take(), deadline)?;
    let r = kept.insert(r);
    let lo: Vec<f64> = original.columns.iter().map(|c| c.lo).collect();
    let hi: Vec<f64> = original.columns.iter().map(|c| c.hi).collect();
    let res = r.solve(&lo, &hi);
    counters.relaxations += 1;
    counters.iterations += res.iterations;
    Ok((res.status == RelaxStatus::Optimal).then_some(res.objective))
}

/// A proven unbounded relaxation without an incumbent: the model is unbounded if it is
/// feasible. Tells the two apart with the feasibility problem (objective 0, which cannot be
/// unbounded) in the time that is left.
fn settle_unbounded(
    mut sol: Solution,
    model: &Model,
    options: &Options,
    settings: &BnbSettings,
    factory: &dyn RelaxationFactory,
    start: Instant,
    deadline: Option<Instant>,
) -> Result<Solution, SolveError> {
    let mut feas = model.clone();
    feas.minimize(modeling::LinExpr::constant(0.0))?;
    let mut o = options.clone();
    if let Some(d) = deadline {
        o.time_limit = Some(d.saturating_duration_since(Instant::now()));
    }
    let f = solve(&feas, &o, settings, factory)?;
    sol.status = match f.status {
        Status::Optimal | Status::AlmostOptimal if f.has_point() => {
            sol.values = f.values;
            sol.objective = model.objective_value(&sol.values);
            Status::Unbounded
        }
        Status::Infeasible => Status::Infeasible,
        _ => Status::InfeasibleOrUnbounded,
    };
    sol.stats.nodes += f.stats.nodes;
    sol.stats.relaxations += f.stats.relaxations;
    sol.stats.solver_iterations += f.stats.solver_iterations;
    sol.stats.seconds = start.elapsed().as_secs_f64();
    Ok(sol)
}

/// The cutoff of incumbent value `inc`: a bound at or above it closes the gap
/// ([`modeling::gap_closed`], checked in floating point) with `inc` and with every later,
/// better incumbent that stays above the bound. The tolerance is
/// [`modeling::gap_tolerance`] taken where it is smallest on `[inc − tol(inc), inc]` (at the
/// value nearest zero), since a relative tolerance shrinks with the incumbent; so a part of the
/// tree discarded at the cutoff keeps the reported gap closed however the incumbent improves.
pub(crate) fn pruning_cutoff(inc: f64, options: &Options) -> f64 {
    if !inc.is_finite() {
        return inc;
    }
    let t = modeling::gap_tolerance(inc, options);
    let lo = inc - t;
    let safe = if lo <= 0.0 && inc >= 0.0 {
        modeling::gap_tolerance(0.0, options)
    } else {
        t.min(modeling::gap_tolerance(lo, options))
    };
    let mut c = inc - safe;
    // `inc − c` may round above the tolerance: step up to the first value that closes the gap.
    for _ in 0..64 {
        if modeling::gap_closed(inc, c, options) {
            return c;
        }
        c = c.next_up();
    }
    inc
}

/// The loop's result: stopped by a limit, unbounded, or complete.
enum Outcome {
    Complete,
    Stopped(Limit),
    Unbounded,
}

impl Search<'_> {
    /// `v` (minimisation form) in the model's sense ([`modeling::restore_sense`]).
    fn to_model(&self, v: f64) -> f64 {
        self.incumbents.to_model(v)
    }

    /// True if a node with lower bound `bound` cannot improve the incumbent enough: `bound` is
    /// at or above the [cutoff](Self::cutoff).
    fn prunable(&self, bound: f64) -> bool {
        self.incumbents.best().is_some() && bound >= self.cutoff()
    }

    /// Values below this can still improve the incumbent (+∞ without one): [`pruning_cutoff`]
    /// of the incumbent's value.
    fn cutoff(&self) -> f64 {
        match self.incumbents.best() {
            Some(inc) => pruning_cutoff(inc.obj, self.options),
            None => f64::INFINITY,
        }
    }

    fn time_up(&self) -> bool {
        self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    fn new_id(&mut self) -> u64 {
        self.next_id += 1;
        self.next_id
    }

    /// Solves the relaxation in the box `lo`, `hi` to the end (no cutoff): repairs and start
    /// points need the completion's value whether or not it improves the incumbent.
    fn solve_relaxation(&mut self, lo: &[f64], hi: &[f64]) -> RelaxResult {
        self.solve_relaxation_below(lo, hi, f64::INFINITY)
    }

    /// Solves the relaxation in the box `lo`, `hi`; the solve may stop with
    /// [`RelaxStatus::CutOff`] once it proves a value at or above `cutoff`.
    fn solve_relaxation_below(&mut self, lo: &[f64], hi: &[f64], cutoff: f64) -> RelaxResult {
        self.relax.set_cutoff(cutoff);
        let r = self.relax.solve(lo, hi);
        if r.status == RelaxStatus::CutOff {
            self.counters.cut_off += 1;
        }
        self.counters.relaxations += 1;
        self.counters.iterations += r.iterations;
        if r.almost {
            self.counters.almost += 1;
        }
        if matches!(r.status, RelaxStatus::Failed(_)) {
            self.counters.failed += 1;
        }
        r
    }

    /// The global lower bound: open nodes, dropped nodes and `extra` (a node in process).
    fn global_bound(&self, extra: f64) -> f64 {
        self.tree_bound(extra).min(self.pruned_bound)
    }

    /// [`Self::global_bound`] without the parts discarded by the cutoff: what decides that the
    /// gap is closed once the tree is exhausted.
    fn tree_bound(&self, extra: f64) -> f64 {
        let b = self
            .open
            .min_bound()
            .min(self.dropped_bound)
            .min(self.almost_bound)
            .min(extra);
        b.min(self.incumbents.ub())
    }

    /// Records that a part of the tree with proven bound `bound` was discarded by the cutoff.
    fn discard(&mut self, bound: f64) {
        self.pruned_bound = self.pruned_bound.min(bound);
    }

    /// [`Self::prunable`], recording the discarded bound when it is.
    fn discard_if_prunable(&mut self, bound: f64) -> bool {
        let prune = self.prunable(bound);
        if prune {
            self.discard(bound);
        }
        prune
    }

    fn log(&mut self, force: bool, extra: f64) {
        let inc = self
            .incumbents
            .best()
            .map_or(f64::NAN, |i| self.to_model(i.obj));
        let bound = self.to_model(self.global_bound(extra));
        let open = self.open.len();
        let c = self.counters.clone();
        self.progress.line(force, &c, open, inc, bound);
    }

    /// Clamps a candidate into the original bounds (interior-point points may sit 1e-9 outside).
    fn clamp(&self, x: &mut [f64]) {
        for (v, c) in x.iter_mut().zip(&self.original.columns) {
            *v = v.max(c.lo).min(c.hi);
        }
    }

    /// Clamps `x` into the original bounds and offers it to the incumbent store
    /// ([`Incumbents::offer`]); a new incumbent switches the queue to best bound and is logged.
    /// Returns `true` if the point passed the check (improving or not).
    fn offer(&mut self, mut x: Vec<f64>, source: &str) -> bool {
        self.clamp(&mut x);
        let offer = self.incumbents.offer(x);
        if offer.improved() {
            self.counters.incumbents += 1;
            self.open.switch_to_best_bound();
            let msg = format!(
                "incumbent {:.9e} from {source} at node {}",
                self.to_model(self.incumbents.ub()),
                self.counters.nodes
            );
            self.progress.message(&msg);
        }
        offer.feasible()
    }

    /// Rounds the integers of `x`, checks, and if that fails and `repair` is on, fixes the
    /// integers and re-solves the continuous part. Returns `true` if a point passed the check.
    fn try_point(&mut self, x: &[f64], source: &str, repair: bool) -> bool {
        let rounded = heuristics::round_integers(x, &self.integer_cols);
        if self.offer(rounded.clone(), source) {
            return true;
        }
        if repair && self.settings.repair && !self.integer_cols.is_empty() {
            let (lo, hi) = crate::common::fixing::fix_integers(
                &self.root_lo,
                &self.root_hi,
                &rounded,
                &self.integer_cols,
            );
            let r = self.solve_relaxation(&lo, &hi);
            if r.status == RelaxStatus::Optimal && self.offer(r.x, source) {
                return true;
            }
        }
        false
    }

    /// The model's start values (`Model::set_start`): checked, else repaired with the integers
    /// fixed; a point that passes is the first incumbent.
    fn try_start(&mut self, model: &Model) {
        if let Some(x) = model.start_point() {
            let accepted = self.try_point(&x, "start", true);
            let verdict = if accepted { "accepted" } else { "rejected" };
            self.progress.message(&format!("start point {verdict}"));
        }
    }

    /// Rounding (+ repair) and diving from a node's relaxation point.
    fn heuristics(&mut self, lo: &[f64], hi: &[f64], x: &[f64], dive: bool) {
        if self.settings.rounding {
            self.try_point(x, "rounding", true);
        }
        if dive && self.settings.dive_max_solves > 0 {
            let cutoff = self.cutoff();
            let params = heuristics::DiveParams {
                lo,
                hi,
                x,
                integer_cols: &self.integer_cols,
                integrality_tol: self.settings.integrality_tol,
                max_solves: self.settings.dive_max_solves,
                cutoff,
                deadline: self.options.time_limit.map(|t| self.start + t),
                interrupt: self.options.interrupt.as_ref(),
                rule: self.settings.dive_rule,
            };
            let out = heuristics::fractional_dive(self.relax.as_mut(), &params);
            self.counters.dives += 1;
            self.counters.relaxations += out.solves;
            self.counters.iterations += out.iterations;
            let found = match out.point {
                Some(p) => self.try_point(&p, "diving", true),
                None => false,
            };
            let msg = format!(
                "dive at node {}: {} relaxations, {}",
                self.counters.nodes,
                out.solves,
                if found { "point accepted" } else { "no point" }
            );
            self.progress.message(&msg);
        }
    }

    fn run(&mut self) -> Outcome {
        let root = Node {
            id: self.new_id(),
            depth: 0,
            bound: f64::NEG_INFINITY,
            link: None,
            branch: None,
            probe: None,
        };
        self.open.push(root);
        let (mut lo, mut hi) = (Vec::new(), Vec::new());
        self.log(true, f64::INFINITY);
        while let Some(node) = self
            .open
            .pop_plunging(self.settings.plunge_quotient, self.cutoff())
        {
            if self.discard_if_prunable(node.bound) {
                continue;
            }
            let stop = if self.options.interrupted() {
                Some(Limit::Interrupt)
            } else if self.time_up() {
                Some(Limit::Time)
            } else if self
                .options
                .node_limit
                .is_some_and(|l| self.counters.nodes >= l)
            {
                Some(Limit::Nodes)
            } else {
                None
            };
            if let Some(s) = stop {
                self.open.push(node);
                return Outcome::Stopped(s);
            }
            self.counters.nodes += 1;
            if let Some(o) = self.process(node, &mut lo, &mut hi) {
                return o;
            }
            self.log(false, f64::INFINITY);
        }
        Outcome::Complete
    }

    /// Propagates the branched column of `node` in its box `lo`, `hi` (when node propagation
    /// is on): the node's chain of bound changes extended by what propagation tightened, or
    /// `None` when propagation proves the node infeasible.
    fn propagate_branch(
        &mut self,
        node: &Node,
        lo: &mut [f64],
        hi: &mut [f64],
    ) -> Option<Option<std::rc::Rc<tree::Link>>> {
        let link = node.link.clone();
        let (Some(p), Some(b)) = (&self.propagator, &node.branch) else {
            return Some(link);
        };
        let (before_lo, before_hi) = (lo.to_vec(), hi.to_vec());
        if p.propagate(lo, hi, &[b.col]).is_err() {
            self.counters.propagation_pruned += 1;
            return None;
        }
        let changes: Vec<BoundChange> = (0..lo.len())
            .filter(|&j| lo[j] != before_lo[j] || hi[j] != before_hi[j])
            .map(|j| BoundChange {
                col: j,
                lo: lo[j],
                hi: hi[j],
            })
            .collect();
        Some(tree::extend(&link, changes))
    }

    /// A node whose relaxation is not `Optimal`: pruned (infeasible), the end of the search
    /// (unbounded, or the deadline — the node stays open), or split / dropped without a proof
    /// ([`Self::split_failed`]). `Some` ends the search.
    fn not_optimal(
        &mut self,
        node: Node,
        link: Option<std::rc::Rc<tree::Link>>,
        lo: &[f64],
        hi: &[f64],
        status: &RelaxStatus,
    ) -> Option<Outcome> {
        match status {
            // Cut off: its bound proves the node cannot improve the incumbent.
            RelaxStatus::Optimal | RelaxStatus::Infeasible | RelaxStatus::CutOff => None,
            RelaxStatus::Unbounded => Some(Outcome::Unbounded),
            RelaxStatus::AlmostInfeasible => {
                let msg = format!("node {}: infeasible to reduced accuracy only", node.id);
                self.progress.message(&msg);
                self.split_failed(&node, link, lo, hi, true);
                None
            }
            RelaxStatus::AlmostUnbounded => {
                let msg = format!("node {}: unbounded to reduced accuracy only", node.id);
                self.progress.message(&msg);
                self.split_failed(&node, link, lo, hi, false);
                None
            }
            RelaxStatus::Failed(msg) => {
                if self.time_up() {
                    // Stopped by the deadline: the node stays open (its bound is kept).
                    self.open.push(node);
                    return Some(Outcome::Stopped(Limit::Time));
                }
                let msg = format!("node {}: relaxation failed ({msg})", node.id);
                self.progress.message(&msg);
                self.split_failed(&node, link, lo, hi, false);
                None
            }
        }
    }

    /// Records the pseudocost of the branching that created `node` (unless strong branching
    /// already did) from its relaxation value `value`.
    fn record_gain(&mut self, node: &Node, value: f64) {
        if let Some(b) = node.branch.filter(|b| !b.probed) {
            let gain = (value - b.parent_objective).max(0.0);
            self.pc.record(b.col, b.up, gain / b.delta.max(1e-6));
        }
    }

    /// Processes one node; `Some` ends the search.
    fn process(&mut self, mut node: Node, lo: &mut Vec<f64>, hi: &mut Vec<f64>) -> Option<Outcome> {
        tree::apply(&node.link, &self.root_lo, &self.root_hi, lo, hi);
        let link = self.propagate_branch(&node, lo, hi)?;
        // Strong branching's solve of this child is its relaxation whenever its point lies in
        // the propagated box (optimal for the looser box, feasible for this one).
        let mut r = match node.probe.take() {
            Some(p) if within(&p.x, lo, hi) => {
                self.counters.probes_reused += 1;
                *p
            }
            _ => self.solve_relaxation_below(lo, hi, self.cutoff()),
        };
        let is_root = node.depth == 0;
        if r.status == RelaxStatus::CutOff {
            // The proven bound is a lower estimate of the branching's gain.
            self.record_gain(&node, r.bound);
            self.discard(r.bound.max(node.bound));
        }
        if r.status != RelaxStatus::Optimal {
            return self.not_optimal(node, link, lo, hi, &r.status);
        }
        // Into the node's box: a reduced-accuracy point may sit slightly outside, and a value
        // outside would give a child with the parent's box (no progress).
        for ((v, &l), &h) in r.x.iter_mut().zip(lo.iter()).zip(hi.iter()) {
            *v = v.max(l).min(h);
        }
        // The dual bound, never the primal value of a reduced-accuracy solve.
        let relax_bound = if r.bound.is_nan() {
            f64::NEG_INFINITY
        } else {
            r.bound
        };
        let bound = relax_bound.max(node.bound);
        if r.almost {
            self.uncertain = true;
        }
        if is_root {
            self.root_objective = Some(r.objective);
            self.root_almost = r.almost;
        }
        self.record_gain(&node, r.objective);
        if self.discard_if_prunable(bound) {
            return None;
        }
        let link = self.fix_by_reduced_costs(link, &r, lo, hi);
        let cands = branching::candidates(&r.x, &self.integer_cols, self.settings.integrality_tol);
        if cands.is_empty() {
            if !self.try_point(&r.x, "relaxation", true) {
                self.counters.rejected += 1;
                self.dropped_bound = self.dropped_bound.min(bound);
                let msg = format!(
                    "node {}: integral relaxation point rejected by Model::check; node dropped",
                    node.id
                );
                self.progress.message(&msg);
            }
            return None;
        }
        // Heuristics.
        let dive = is_root
            || (self.settings.dive_frequency > 0
                && self
                    .counters
                    .nodes
                    .is_multiple_of(self.settings.dive_frequency));
        if self.settings.rounding {
            // Cheap rounding at every node; repair and diving only where heuristics run.
            self.try_point(&r.x, "rounding", false);
        }
        if dive {
            self.heuristics(lo, hi, &r.x, true);
            if self.discard_if_prunable(bound) {
                return None;
            }
        }
        // Branch (no candidate: strong branching proved the node infeasible; prune).
        let (cand, probes) = self.choose(&cands, r.objective, bound, lo, hi)?;
        self.branch(&node, link, bound, r.objective, cand, probes);
        None
    }

    /// Reduced-cost fixing at a node ([`reduced_cost::fix`], when on and the relaxation gave
    /// reduced costs): the node's chain extended by the fixings, which tighten `lo`, `hi`.
    fn fix_by_reduced_costs(
        &mut self,
        link: Option<std::rc::Rc<tree::Link>>,
        r: &RelaxResult,
        lo: &mut [f64],
        hi: &mut [f64],
    ) -> Option<std::rc::Rc<tree::Link>> {
        if !self.settings.reduced_cost_fixing || r.reduced_costs.is_empty() {
            return link;
        }
        let cutoff = self.cutoff();
        let fixed = reduced_cost::fix(
            &r.reduced_costs,
            &r.x,
            &self.integer_cols,
            r.bound,
            cutoff,
            lo,
            hi,
        );
        self.counters.reduced_cost_fixed += fixed.changes.len() as u64;
        // What the fixings cut away is proven above the cutoff.
        self.discard(fixed.cut_away_bound);
        tree::extend(&link, fixed.changes)
    }

    /// Selects the branching candidate (`None`: strong branching proved the node infeasible),
    /// with what strong branching learnt about its down and up children.
    fn choose(
        &mut self,
        cands: &[Candidate],
        objective: f64,
        bound: f64,
        lo: &mut [f64],
        hi: &mut [f64],
    ) -> Option<(Candidate, [ChildProbe; 2])> {
        let cutoff = self.cutoff();
        let mut solves = 0u64;
        let mut iters = 0u64;
        let mut failed = 0u64;
        let mut almost = false;
        let deadline = self.deadline;
        let interrupt = self.options.interrupt.clone();
        // With a probe pool, the children the rule may ask for are solved in rounds of one per
        // thread, in the rule's order (two threads: a candidate's down and up child at once).
        let requests = self.probe_requests(cands, lo, hi);
        let mut answers: Vec<Option<RelaxResult>> = vec![None; requests.len()];
        let mut pool = self.pool.as_mut();
        let mut pool_solves = 0u64;
        let mut cut_off = 0u64;
        let relax = self.relax.as_mut();
        relax.set_cutoff(cutoff);
        let mut seen: Vec<(usize, bool, ChildProbe)> = Vec::new();
        // The smallest bound of a child discarded by the cutoff.
        let mut discarded = f64::INFINITY;
        let mut probe = |c: &Candidate, up: bool| {
            let raised = interrupt.as_ref().is_some_and(Interrupt::is_interrupted);
            if raised || deadline.is_some_and(|d| Instant::now() >= d) {
                // No probe after the deadline or the flag: the rule falls back on what it
                // knows (the node loop then stops).
                return Probe::Failed;
            }
            let j = requests.iter().position(|q| q.col == c.col && q.up == up);
            let pooled = match (j, pool.as_deref_mut()) {
                (Some(j), Some(pool)) => {
                    if answers[j].is_none() {
                        let end = (j + pool.threads()).min(requests.len());
                        let round =
                            pool.solve_all(relax, lo, hi, &requests[j..end], cutoff, deadline);
                        for (slot, a) in answers[j..end].iter_mut().zip(round) {
                            pool_solves += u64::from(a.is_some());
                            *slot = a;
                        }
                    }
                    answers[j].take()
                }
                _ => None,
            };
            let r = match pooled {
                Some(r) => r,
                None => {
                    let q = ProbeRequest::child(c, up, lo, hi);
                    let (l0, h0) = (lo[c.col], hi[c.col]);
                    lo[c.col] = q.lo;
                    hi[c.col] = q.hi;
                    let r = relax.solve(lo, hi);
                    lo[c.col] = l0;
                    hi[c.col] = h0;
                    r
                }
            };
            solves += 1;
            iters += r.iterations;
            let child = if r.bound.is_nan() {
                bound
            } else {
                r.bound.max(bound)
            };
            let (answer, learnt) = match r.status {
                RelaxStatus::Optimal if child >= cutoff => {
                    almost |= r.almost;
                    discarded = discarded.min(child);
                    (Probe::Infeasible, ChildProbe::Pruned)
                }
                RelaxStatus::Optimal => (Probe::Objective(child), ChildProbe::Solved(Box::new(r))),
                RelaxStatus::Infeasible => (Probe::Infeasible, ChildProbe::Pruned),
                RelaxStatus::CutOff => {
                    cut_off += 1;
                    discarded = discarded.min(child);
                    (Probe::Infeasible, ChildProbe::Pruned)
                }
                _ => {
                    failed += 1;
                    (Probe::Failed, ChildProbe::Unknown)
                }
            };
            seen.push((c.col, up, learnt));
            answer
        };
        let choice = branching::select(
            self.settings.branching,
            cands,
            objective,
            &mut self.pc,
            &mut probe,
        );
        // Pool solves the rule did not read are still work done.
        for r in answers.iter().flatten() {
            solves += 1;
            iters += r.iterations;
        }
        self.discard(discarded);
        self.counters.pool_probes += pool_solves;
        self.counters.relaxations += solves;
        self.counters.iterations += iters;
        self.counters.probe_iterations += iters;
        self.counters.probes += solves;
        self.counters.failed += failed;
        self.counters.cut_off += cut_off;
        self.uncertain |= almost;
        let cand = match choice {
            Choice::Branch(i) => cands.get(i).copied()?,
            Choice::NodeInfeasible => return None,
        };
        let mut probes = [ChildProbe::Unknown, ChildProbe::Unknown];
        for (col, up, learnt) in seen {
            if col == cand.col {
                probes[usize::from(up)] = learnt;
            }
        }
        Some((cand, probes))
    }

    /// The strong-branching children `choose` may ask for at this node, in its order; empty
    /// without a probe pool.
    fn probe_requests(&self, cands: &[Candidate], lo: &[f64], hi: &[f64]) -> Vec<ProbeRequest> {
        if self.pool.is_none() {
            return Vec::new();
        }
        branching::strong_probes(self.settings.branching, cands, &self.pc)
            .into_iter()
            .map(|(i, up)| ProbeRequest::child(&cands[i], up, lo, hi))
            .collect()
    }

    /// Creates the children of `node` on `cand`: a child strong branching proved infeasible
    /// (or above the cutoff) is not created, so the node is tightened to the other side; a
    /// child strong branching solved starts with that solve (its bound, its point, its gain
    /// already recorded).
    fn branch(
        &mut self,
        node: &Node,
        link: Option<std::rc::Rc<tree::Link>>,
        bound: f64,
        objective: f64,
        cand: Candidate,
        probes: [ChildProbe; 2],
    ) {
        let up_first = match self.settings.child_order {
            ChildOrder::Rounding => cand.frac >= 0.5,
            ChildOrder::Up => true,
            ChildOrder::Down => false,
        };
        let [down_probe, up_probe] = probes;
        let make = |up: bool, id: u64, probe: Option<Box<RelaxResult>>| Node {
            id,
            depth: node.depth + 1,
            bound: probe.as_ref().map_or(bound, |p| {
                if p.bound.is_nan() {
                    bound
                } else {
                    p.bound.max(bound)
                }
            }),
            link: tree::extend(
                &link,
                vec![if up {
                    BoundChange {
                        col: cand.col,
                        lo: cand.value.ceil(),
                        hi: f64::INFINITY,
                    }
                } else {
                    BoundChange {
                        col: cand.col,
                        lo: f64::NEG_INFINITY,
                        hi: cand.value.floor(),
                    }
                }],
            ),
            branch: Some(Branch {
                col: cand.col,
                up,
                parent_objective: objective,
                delta: if up { 1.0 - cand.frac } else { cand.frac },
                probed: probe.is_some(),
            }),
            probe,
        };
        let (mut first, mut second) = if up_first {
            (up_probe, down_probe)
        } else {
            (down_probe, up_probe)
        };
        let first_id = self.new_id();
        let second_id = self.new_id();
        let preferred = first.take_child().map(|p| make(up_first, first_id, p));
        let other = second.take_child().map(|p| make(!up_first, second_id, p));
        if preferred.is_none() || other.is_none() {
            self.counters.probe_pruned += 1;
        }
        // The stack pops the last push first; the heap prefers the older id on ties.
        if let Some(n) = other {
            self.open.push(n);
        }
        if let Some(n) = preferred {
            self.open.push_preferred(n);
        }
    }

    /// A node whose relaxation failed (or was infeasible to reduced accuracy only, `almost`):
    /// split the first integer column with a non-trivial domain at its midpoint, or drop the
    /// node (keeping its bound in `dropped_bound`, or `almost_bound` when `almost`) when none is
    /// left.
    fn split_failed(
        &mut self,
        node: &Node,
        link: Option<std::rc::Rc<tree::Link>>,
        lo: &[f64],
        hi: &[f64],
        almost: bool,
    ) {
        let Some(&j) = self.integer_cols.iter().find(|&&j| lo[j] < hi[j]) else {
            if almost {
                self.almost_bound = self.almost_bound.min(node.bound);
            } else {
                self.dropped_bound = self.dropped_bound.min(node.bound);
            }
            return;
        };
        let mid = match (lo[j].is_finite(), hi[j].is_finite()) {
            (true, true) => ((lo[j] + hi[j]) / 2.0).floor(),
            (true, false) => lo[j],
            (false, true) => hi[j] - 1.0,
            (false, false) => 0.0,
        };
        for change in [
            BoundChange {
                col: j,
                lo: f64::NEG_INFINITY,
                hi: mid,
            },
            BoundChange {
                col: j,
                lo: mid + 1.0,
                hi: f64::INFINITY,
            },
        ] {
            let id = self.new_id();
            self.open.push(Node {
                id,
                depth: node.depth + 1,
                bound: node.bound,
                link: tree::extend(&link, vec![change]),
                branch: None,
                probe: None,
            });
        }
    }

    /// The final status ([`termination`] decides a completed search with an incumbent).
    fn status(&self, outcome: Outcome, bound: f64) -> Status {
        match outcome {
            Outcome::Unbounded if self.incumbents.is_some() || self.integer_cols.is_empty() => {
                Status::Unbounded
            }
            Outcome::Unbounded => Status::InfeasibleOrUnbounded,
            Outcome::Stopped(limit) => limit.status(),
            Outcome::Complete => match self.incumbents.best() {
                Some(inc) => {
                    let exact =
                        !(self.uncertain || (self.integer_cols.is_empty() && self.root_almost));
                    // Without failed nodes, the bound left out of the almost-infeasible ones.
                    let certain = (self.dropped_bound >= f64::INFINITY)
                        .then(|| self.open.min_bound().min(inc.obj));
                    termination::complete(inc.obj, bound, certain, exact, self.options)
                }
                None if self.dropped_bound < f64::INFINITY => Status::NumericalError,
                None if self.almost_bound < f64::INFINITY => Status::AlmostInfeasible,
                None => Status::Infeasible,
            },
        }
    }

    /// Builds the [`Solution`].
    fn finish(
        &mut self,
        outcome: Outcome,
        unpresolved_root: Option<Option<f64>>,
        presolve_ran: bool,
    ) -> Solution {
        self.log(true, f64::INFINITY);
        let bound = self.global_bound(f64::INFINITY);
        let status = self.status(outcome, self.tree_bound(f64::INFINITY));
        let mut sol = match (self.incumbents.best(), status) {
            (None, _) | (_, Status::InfeasibleOrUnbounded) => Solution::without_point(status, NAME),
            (Some(inc), _) => Solution {
                status,
                values: inc.x.clone(),
                objective: self.to_model(inc.obj),
                best_bound: f64::NAN,
                stats: Stats::default(),
                backend: NAME.to_string(),
            },
        };
        if !matches!(
            status,
            Status::Infeasible | Status::Unbounded | Status::AlmostInfeasible
        ) && bound.is_finite()
        {
            sol.best_bound = self.to_model(bound);
        }
        let root = self.root_objective.map(|v| self.to_model(v));
        sol.stats = Stats {
            seconds: self.start.elapsed().as_secs_f64(),
            nodes: self.counters.nodes,
            relaxations: self.counters.relaxations,
            solver_iterations: self.counters.iterations,
            root_bound: match unpresolved_root {
                None => root,
                Some(v) => v.map(|v| self.to_model(v)),
            },
            root_bound_presolved: if presolve_ran { root } else { None },
            master_iterations: 0,
            cuts: 0,
        };
        let c = &self.counters;
        let msg = format!(
            "{}: {} nodes, {} relaxations ({} iterations; strong branching: {} solves, {} iterations), \
             {} incumbents, \
             {} dives, {} pruned by propagation, \
             {} strong-branching solves reused, {} children pruned by strong branching, \
             {} probes on {} threads, {} cut off, {} fixed by reduced costs, {} failed, {} almost, {} rejected, {:.3}s",
            status,
            c.nodes,
            c.relaxations,
            c.iterations,
            c.probes,
            c.probe_iterations,
            c.incumbents,
            c.dives,
            c.propagation_pruned,
            c.probes_reused,
            c.probe_pruned,
            c.pool_probes,
            self.pool.as_ref().map_or(1, |p| p.threads()),
            c.cut_off,
            c.reduced_cost_fixed,
            c.failed,
            c.almost,
            c.rejected,
            sol.stats.seconds
        );
        self.progress.message(&msg);
        sol
    }
}

/// What strong branching learnt about one child of the chosen candidate.
#[derive(Debug)]
enum ChildProbe {
    /// Not probed, or the probe failed.
    Unknown,
    /// Infeasible, or its bound reaches the cutoff: the child is not created.
    Pruned,
    /// Its relaxation, solved on the parent's box with the branching bound.
    Solved(Box<RelaxResult>),
}

impl ChildProbe {
    /// `None` when the child is pruned; else the solve to start it with, if any.
    fn take_child(&mut self) -> Option<Option<Box<RelaxResult>>> {
        match std::mem::replace(self, ChildProbe::Unknown) {
            ChildProbe::Pruned => None,
            ChildProbe::Unknown => Some(None),
            ChildProbe::Solved(r) => Some(Some(r)),
        }
    }
}

/// `x` lies in the box `lo ≤ x ≤ hi` (to 1e-9, scaled by the bound's magnitude).
pub(crate) fn within(x: &[f64], lo: &[f64], hi: &[f64]) -> bool {
    x.len() == lo.len()
        && x.iter().zip(lo).zip(hi).all(|((&v, &l), &h)| {
            v >= l - 1e-9 * l.abs().max(1.0) && v <= h + 1e-9 * h.abs().max(1.0)
        })
}

//! The outer-approximation loop (see the module documentation of [`super`]): presolve, root
//! relaxations, master solves, cuts, fixed-integer subproblems, incumbents and termination.

use super::cut::Cut;
use super::master::{Master, MasterOutcome};
use super::nonlinear::Nonlinear;
use super::settings::{OaSettings, NAME};
use super::subproblem::{self, SubStatus};
use crate::clarabel_backend::Clarabel;
use crate::common::fixing;
use crate::common::incumbent::Incumbents;
use crate::common::termination::{self, Limit};
use crate::highs::status::ModelStatus;
use crate::presolve::presolve;
use modeling::{Lowered, Model, Options, Solution, SolveError, Stats, Status, VarKind};
use std::collections::HashSet;
use std::ops::ControlFlow;
use std::time::Instant;

/// Tolerance (relative) under which a cone counts as active at a subproblem solution.
const ACTIVE_TOL: f64 = 1e-5;

/// Everything one run keeps.
struct Run<'a> {
    model: &'a Model,
    options: &'a Options,
    original: Lowered,
    start: Instant,
    /// The time limit as an instant.
    deadline: Option<Instant>,
    stats: Stats,
    incumbents: Incumbents<'a>,
}

impl Run<'_> {
    fn time_left(&self) -> Option<f64> {
        self.deadline
            .map(|d| d.saturating_duration_since(Instant::now()).as_secs_f64())
    }

    fn out_of_time(&self) -> bool {
        self.time_left().is_some_and(|t| t <= 0.0)
    }

    /// `v` (minimisation form) in the model's sense ([`modeling::restore_sense`]).
    fn to_model(&self, v: f64) -> f64 {
        self.incumbents.to_model(v)
    }

    /// Rounds the integral columns of `x` (values by model variable) and offers it to the
    /// incumbent store ([`Incumbents::offer`]). Returns whether it became the incumbent.
    fn offer(&mut self, mut x: Vec<f64>) -> bool {
        for (v, c) in x.iter_mut().zip(&self.original.columns) {
            if c.kind.is_integral() {
                *v = v.round();
            }
        }
        self.incumbents.offer(x).improved()
    }

    /// The incumbent's minimisation-form objective (`+∞` without one).
    fn ub(&self) -> f64 {
        self.incumbents.ub()
    }

    /// The workspace's gap test ([`modeling::gap_closed`]) for the incumbent and `lb`.
    fn converged(&self, lb: f64) -> bool {
        modeling::gap_closed(self.ub(), lb, self.options)
    }

    /// The status of a loop that cannot make progress, from [`termination::stalled`]: `Optimal`
    /// only if the gap is closed anyway; `AlmostOptimal` within
    /// [`termination::STALL_FACTOR`] × the tolerance (the cut tolerance limits how far it
    /// closes); else `NumericalError`. The incumbent and the proven bound are returned either
    /// way, so the reported gap is the true one.
    fn stall_status(&self, lb: f64) -> Status {
        termination::stalled(self.ub(), lb, self.options)
    }

    /// The final solution.
    fn finish(mut self, status: Status, lb: f64) -> Solution {
        self.stats.seconds = self.start.elapsed().as_secs_f64();
        let backend = NAME.to_string();
        match self.incumbents.take() {
            Some(b) => {
                let bound = if status == Status::Optimal {
                    lb.min(b.obj)
                } else {
                    lb
                };
                Solution {
                    status,
                    objective: self.model.objective_value(&b.x),
                    values: b.x,
                    best_bound: if bound.is_finite() {
                        self.to_model(bound)
                    } else {
                        f64::NAN
                    },
                    stats: self.stats,
                    backend,
                }
            }
            None => {
                let status = if status == Status::Optimal {
                    Status::Other
                } else {
                    status
                };
                let mut s = Solution::without_point(status, NAME);
                if lb.is_finite() && status != Status::Infeasible {
                    s.best_bound = self.to_model(lb);
                }
                s.stats = self.stats;
                s
            }
        }
    }
}

/// Solves `model` by outer approximation.
pub(crate) fn run(
    model: &Model,
    options: &Options,
    settings: &OaSettings,
) -> Result<Solution, SolveError> {
    options.validate()?;
    settings.validate()?;
    let start = Instant::now();
    let original = modeling::lower(model)?;
    let clarabel = Clarabel::default().tolerance(settings.subproblem_tol);
    let incumbents = Incumbents::new(model, &original.objective, settings.check_tol);
    let mut run = Run {
        model,
        options,
        original,
        start,
        deadline: options.time_limit.and_then(|t| start.checked_add(t)),
        stats: Stats::default(),
        incumbents,
    };
    let has_integers = run.original.columns.iter().any(|c| c.kind.is_integral());
    if !has_integers || options.relax_integrality {
        return continuous(run, &clarabel);
    }
    // 1. Presolve (same variable space).
    let Some(lowered) = presolved(&run, settings) else {
        return Ok(run.finish(Status::Infeasible, f64::NAN));
    };
    // 2. Root relaxations.
    let root = root_relaxations(&mut run, &lowered, &clarabel, settings)?;
    if root.status == SubStatus::Infeasible {
        return Ok(run.finish(Status::Infeasible, f64::NAN));
    }
    // 3. Master, 4. the loop.
    let mut state = Loop::new(&mut run, lowered, &root, clarabel, settings)?;
    state.try_start(&mut run)?;
    let status = loop {
        if let ControlFlow::Break(status) = state.iterate(&mut run)? {
            break status;
        }
    };
    Ok(run.finish(status, state.lb))
}

/// The presolved copy of the original model, `None` when presolve proves it infeasible.
fn presolved(run: &Run<'_>, settings: &OaSettings) -> Option<Lowered> {
    let mut lowered = run.original.clone();
    match presolve(&mut lowered, &settings.presolve) {
        Ok(report) => {
            if run.options.verbose {
                eprintln!("[{NAME}] {report}");
            }
            Some(lowered)
        }
        Err(e) => {
            if run.options.verbose {
                eprintln!("[{NAME}] presolve: {e}");
            }
            None
        }
    }
}

/// Solves the root relaxation of `lowered` (and of the original model first, for
/// `Stats::root_bound`, when `settings.root_bound_before_presolve`); records the root bounds.
fn root_relaxations(
    run: &mut Run<'_>,
    lowered: &Lowered,
    clarabel: &Clarabel,
    settings: &OaSettings,
) -> Result<subproblem::SubResult, SolveError> {
    if settings.root_bound_before_presolve {
        let r0 = subproblem::solve(&run.original, clarabel, run.time_left())?;
        run.stats.relaxations += 1;
        if matches!(r0.status, SubStatus::Optimal { .. }) {
            run.stats.root_bound = Some(run.to_model(r0.objective));
        }
    }
    let root = subproblem::solve(lowered, clarabel, run.time_left())?;
    run.stats.relaxations += 1;
    if matches!(root.status, SubStatus::Optimal { .. }) {
        run.stats.root_bound_presolved = Some(run.to_model(root.objective));
        if !settings.root_bound_before_presolve {
            run.stats.root_bound = run.stats.root_bound_presolved;
        }
    }
    Ok(root)
}

/// The state of the master loop between iterations.
struct Loop<'s> {
    settings: &'s OaSettings,
    clarabel: Clarabel,
    /// The presolved model.
    lowered: Lowered,
    nl: Nonlinear,
    master: Master,
    /// Model columns.
    n: usize,
    /// Master columns (model columns and epigraphs).
    total: usize,
    int_cols: Vec<usize>,
    pure_binary: bool,
    /// Master iterations allowed.
    max_iter: u64,
    /// Integer assignments whose subproblem was solved.
    visited: HashSet<Vec<i64>>,
    /// The proven lower bound (minimisation form).
    lb: f64,
    /// The root relaxation was proven unbounded.
    relaxation_unbounded: bool,
}

impl<'s> Loop<'s> {
    /// Builds the master on `lowered` with the initial cuts (and the cuts at the root point).
    fn new(
        run: &mut Run<'_>,
        lowered: Lowered,
        root: &subproblem::SubResult,
        clarabel: Clarabel,
        settings: &'s OaSettings,
    ) -> Result<Self, SolveError> {
        let n = run.original.columns.len();
        let nl = Nonlinear::build(&lowered, n, settings.max_secants);
        let mut master = Master::new(
            &lowered,
            nl.squares.len(),
            run.options,
            settings.master_heuristics,
        )?;
        let mut cuts = nl.initial_cuts(settings.axis_cut_dim);
        if matches!(root.status, SubStatus::Optimal { .. }) {
            cuts.extend(nl.cuts_at(&root.x, ACTIVE_TOL));
        }
        run.stats.cuts += master.add_cuts(&cuts)? as u64;
        let int_cols: Vec<usize> = (0..n)
            .filter(|&j| lowered.columns[j].kind.is_integral())
            .collect();
        let pure_binary = int_cols.iter().all(|&j| {
            let c = &run.original.columns[j];
            c.kind == VarKind::Binary || (c.lo >= 0.0 && c.hi <= 1.0)
        });
        Ok(Loop {
            settings,
            clarabel,
            total: master.num_cols(),
            lowered,
            nl,
            master,
            n,
            int_cols,
            pure_binary,
            max_iter: run
                .options
                .iteration_limit
                .unwrap_or(settings.iteration_limit),
            visited: HashSet::new(),
            lb: f64::NEG_INFINITY,
            relaxation_unbounded: root.status == SubStatus::Unbounded,
        })
    }

    /// The integer assignment of `x` (its integer columns, rounded): the key of `visited`.
    fn assignment(&self, x: &[f64]) -> Vec<i64> {
        self.int_cols.iter().map(|&j| x[j].round() as i64).collect()
    }

    /// `NLP(ŷ)`: the presolved model with the integers fixed at their values in `x`, solved on
    /// Clarabel; an optimal point carries the fixed integer values exactly. Returns the fixed
    /// model too (for infeasibility cuts).
    fn solve_fixed(
        &self,
        run: &mut Run<'_>,
        x: &[f64],
    ) -> Result<(Lowered, subproblem::SubResult), SolveError> {
        let fixed = fixing::fixed_copy(&self.lowered, x);
        let mut sub = subproblem::solve(&fixed, &self.clarabel, run.time_left())?;
        run.stats.relaxations += 1;
        if matches!(sub.status, SubStatus::Optimal { .. }) {
            for &j in &self.int_cols {
                sub.x[j] = fixed.columns[j].lo;
            }
        }
        Ok((fixed, sub))
    }

    /// The model's start point (`Model::set_start`), as the first incumbent: offered as given
    /// (integers rounded), else its integer assignment's subproblem `NLP(ŷ)` is solved and that
    /// solution offered. The cuts at an accepted point go to the master, and `ŷ` counts as
    /// visited.
    fn try_start(&mut self, run: &mut Run<'_>) -> Result<(), SolveError> {
        let Some(x) = run.model.start_point() else {
            return Ok(());
        };
        let mut point = None;
        if run.offer(x.clone()) {
            point = run.incumbents.best().map(|b| b.x.clone());
        } else {
            let (_, sub) = self.solve_fixed(run, &x)?;
            if matches!(sub.status, SubStatus::Optimal { .. }) && run.offer(sub.x.clone()) {
                point = Some(sub.x);
            }
        }
        if run.options.verbose {
            let verdict = if point.is_some() {
                "accepted"
            } else {
                "rejected"
            };
            eprintln!("[{NAME}] start point {verdict}");
        }
        if let Some(y) = point {
            self.visited.insert(self.assignment(&y));
            let cuts = self.nl.cuts_at(&y, ACTIVE_TOL);
            run.stats.cuts += self.master.add_cuts(&cuts)? as u64;
        }
        Ok(())
    }

    /// One master iteration: limits, master solve, cuts at its point, the subproblem, the
    /// convergence and stall tests. `Break` ends the loop with that status.
    fn iterate(&mut self, run: &mut Run<'_>) -> Result<ControlFlow<Status>, SolveError> {
        if run.stats.master_iterations >= self.max_iter {
            return Ok(ControlFlow::Break(Limit::Iterations.status()));
        }
        if run.options.interrupted() {
            return Ok(ControlFlow::Break(Limit::Interrupt.status()));
        }
        if run.out_of_time() {
            return Ok(ControlFlow::Break(Limit::Time.status()));
        }
        run.stats.master_iterations += 1;
        let warm = run
            .incumbents
            .best()
            .map(|b| self.nl.extend_point(&b.x, self.total));
        let t_master = Instant::now();
        let out = match self.master.solve(
            run.deadline,
            run.options.interrupt.as_ref(),
            warm.as_deref(),
        ) {
            Ok(out) => out,
            // A failed master keeps the incumbent (and the bound so far).
            Err(e) if run.incumbents.is_some() => {
                if run.options.verbose {
                    eprintln!("[{NAME}] {e}; stopping with the incumbent");
                }
                return Ok(ControlFlow::Break(Status::NumericalError));
            }
            Err(e) => return Err(e),
        };
        let master_secs = t_master.elapsed().as_secs_f64();
        run.stats.nodes += out.nodes;
        if let ControlFlow::Break(s) = self.master_status(run, &out)? {
            return Ok(ControlFlow::Break(s));
        }
        self.lb = self.lb.max(out.bound);
        let xm = match out.x {
            Some(xm) if xm.len() >= self.total => xm,
            _ => return Ok(ControlFlow::Break(Status::Other)),
        };
        if run.converged(self.lb) {
            return Ok(ControlFlow::Break(Status::Optimal));
        }
        let new_cuts = match self.cuts_at_point(run, &xm)? {
            ControlFlow::Continue(cuts) => cuts,
            ControlFlow::Break(s) => return Ok(ControlFlow::Break(s)),
        };
        if run.options.verbose {
            eprintln!(
                "[{NAME}] it {:>3}  LB {:.8e}  UB {:.8e}  cuts {:>5} (+{})  master {:.3}s \
                 ({} nodes)  total {:.3}s",
                run.stats.master_iterations,
                run.to_model(self.lb),
                run.to_model(run.ub()),
                run.stats.cuts,
                new_cuts.len(),
                master_secs,
                out.nodes,
                run.start.elapsed().as_secs_f64()
            );
        }
        self.add_cuts_or_stop(run, &xm, new_cuts)
    }

    /// The master's status: `Continue` when it has a point to work with; else the status the
    /// loop ends with (updating the bound, and offering a point at a time limit).
    fn master_status(
        &mut self,
        run: &mut Run<'_>,
        out: &MasterOutcome,
    ) -> Result<ControlFlow<Status>, SolveError> {
        let stop = match out.status {
            ModelStatus::Optimal | ModelStatus::ModelEmpty => return Ok(ControlFlow::Continue(())),
            // Every cut is valid, so an infeasible master with an incumbent means the
            // incumbent is optimal up to the tolerances; without one the model is infeasible.
            ModelStatus::Infeasible if run.incumbents.is_some() => {
                self.lb = run.ub();
                Status::Optimal
            }
            ModelStatus::Infeasible => Status::Infeasible,
            ModelStatus::Unbounded | ModelStatus::UnboundedOrInfeasible => {
                if self.relaxation_unbounded || run.incumbents.is_some() {
                    Status::Unbounded
                } else {
                    Status::InfeasibleOrUnbounded
                }
            }
            ModelStatus::TimeLimit => {
                self.lb = self.lb.max(out.bound);
                if let Some(x) = &out.x {
                    run.offer(x[..self.n].to_vec());
                }
                Limit::Time.status()
            }
            // Our callback stopped the master because the caller's flag was raised.
            ModelStatus::Interrupt if run.options.interrupted() => {
                self.lb = self.lb.max(out.bound);
                if let Some(x) = &out.x {
                    run.offer(x[..self.n].to_vec());
                }
                Limit::Interrupt.status()
            }
            other if run.incumbents.is_some() => {
                // An unexpected answer: stop honestly, keeping the incumbent and the bound.
                if run.options.verbose {
                    eprintln!(
                        "[{NAME}] master MILP ended with status {other} at iteration {}; \
                         stopping with the incumbent",
                        run.stats.master_iterations
                    );
                }
                self.lb = self.lb.max(out.bound);
                Status::NumericalError
            }
            other => {
                return Err(SolveError::Backend {
                    backend: NAME.to_string(),
                    message: format!(
                        "master MILP ended with status {other} at iteration {}",
                        run.stats.master_iterations
                    ),
                })
            }
        };
        Ok(ControlFlow::Break(stop))
    }

    /// The cuts violated at the master point `xm`; the point itself is offered when nothing is
    /// violated, and a new integer assignment gets its subproblem `NLP(ŷ)` (cuts at its
    /// solution, or infeasibility cuts). `Break(Unbounded)` for an unbounded subproblem.
    fn cuts_at_point(
        &mut self,
        run: &mut Run<'_>,
        xm: &[f64],
    ) -> Result<ControlFlow<Status, Vec<Cut>>, SolveError> {
        let xn = xm[..self.n].to_vec();
        let (mut new_cuts, _worst) = self.nl.violated_cuts(xm, self.settings.cut_tol);
        let mut accepted = false;
        if new_cuts.is_empty() {
            accepted = run.offer(xn.clone());
        }
        let fresh = self.visited.insert(self.assignment(&xn));
        // A MILP master point accepted as incumbent needs no subproblem.
        if !fresh || (self.nl.is_empty() && accepted) {
            return Ok(ControlFlow::Continue(new_cuts));
        }
        let (fixed, sub) = self.solve_fixed(run, &xn)?;
        match sub.status {
            SubStatus::Optimal { .. } => {
                new_cuts.extend(self.nl.cuts_at(&sub.x, ACTIVE_TOL));
                run.offer(sub.x);
            }
            SubStatus::Infeasible => {
                new_cuts.extend(infeasible_cuts(&self.nl, &fixed, &self.clarabel, run)?);
                if self.pure_binary {
                    new_cuts.push(no_good(&self.int_cols, &xn));
                }
            }
            SubStatus::AlmostInfeasible => {
                // Not a proof: the cone cuts at the feasibility minimiser are valid anyway,
                // but a no-good cut would exclude ŷ for good.
                new_cuts.extend(infeasible_cuts(&self.nl, &fixed, &self.clarabel, run)?);
            }
            SubStatus::Unbounded => return Ok(ControlFlow::Break(Status::Unbounded)),
            SubStatus::Failed(_) => {}
        }
        Ok(ControlFlow::Continue(new_cuts))
    }

    /// Ends the loop when the gap is closed or it stalls ([`Run::stall_status`]); else adds
    /// `new_cuts` to the master.
    fn add_cuts_or_stop(
        &mut self,
        run: &mut Run<'_>,
        xm: &[f64],
        mut new_cuts: Vec<Cut>,
    ) -> Result<ControlFlow<Status>, SolveError> {
        if run.converged(self.lb) {
            return Ok(ControlFlow::Break(Status::Optimal));
        }
        if new_cuts.is_empty() {
            // Nothing is violated at x̂ and ŷ's subproblem is solved: converged up to the cut
            // tolerance. Any remaining (tiny) violation still gets its cut once.
            let (strict, worst) = self.nl.violated_cuts(xm, 0.0);
            if strict.is_empty() || worst <= 1e-12 || run.incumbents.is_some() {
                return Ok(ControlFlow::Break(run.stall_status(self.lb)));
            }
            new_cuts = strict;
        }
        let added = self.master.add_cuts(&new_cuts)?;
        run.stats.cuts += added as u64;
        if added == 0 {
            // Every cut was degenerate: the master would return the same point again.
            return Ok(ControlFlow::Break(run.stall_status(self.lb)));
        }
        Ok(ControlFlow::Continue(()))
    }
}

/// Cuts for an infeasible `NLP(ŷ)`: the gradient cuts of the cones violated at the minimiser of
/// the cone violation (no cuts if there are no cones or the feasibility problem fails).
fn infeasible_cuts(
    nl: &Nonlinear,
    fixed: &Lowered,
    clarabel: &Clarabel,
    run: &mut Run<'_>,
) -> Result<Vec<Cut>, SolveError> {
    if nl.cones.is_empty() {
        return Ok(Vec::new());
    }
    let feas = subproblem::feasibility(fixed);
    let r = subproblem::solve(&feas, clarabel, run.time_left())?;
    run.stats.relaxations += 1;
    if !matches!(r.status, SubStatus::Optimal { .. }) {
        return Ok(Vec::new());
    }
    let n = fixed.columns.len();
    let x = &r.x[..n];
    Ok(nl
        .cones
        .iter()
        .filter(|c| {
            let (t, e) = c.eval(x);
            e > t
        })
        .filter_map(|c| c.gradient_cut(x))
        .collect())
}

/// `Σ_{ŷⱼ=1} (1 − xⱼ) + Σ_{ŷⱼ=0} xⱼ ≥ 1` over the (binary) integer columns.
fn no_good(int_cols: &[usize], x: &[f64]) -> Cut {
    let mut ones = 0.0;
    let coeffs = int_cols
        .iter()
        .map(|&j| {
            if x[j].round() >= 1.0 {
                ones += 1.0;
                (j, -1.0)
            } else {
                (j, 1.0)
            }
        })
        .collect();
    Cut {
        coeffs,
        lo: 1.0 - ones,
        hi: f64::INFINITY,
    }
}

/// A model without integers (or with integrality relaxed): one Clarabel solve.
fn continuous(run: Run<'_>, clarabel: &Clarabel) -> Result<Solution, SolveError> {
    use modeling::Solver;
    let mut o = run.options.clone();
    o.relax_integrality = true;
    if let Some(t) = run.time_left() {
        o = o.time_limit(t);
    }
    let mut s = clarabel.solve(run.model, &o)?;
    s.backend = NAME.to_string();
    s.stats.seconds = run.start.elapsed().as_secs_f64();
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use modeling::LinExpr;

    /// Guards: OA returned `Optimal` when it stalled with a gap up to 100× the tolerance.
    #[test]
    fn a_stall_is_optimal_only_within_the_tolerance() -> Result<(), Box<dyn std::error::Error>> {
        let mut m = Model::new("stall");
        let x = m.continuous("x", 0.0, 20.0)?;
        m.minimize(LinExpr::from(x))?;
        let options = Options::default().rel_gap(1e-4).abs_gap(1e-6);
        let settings = OaSettings::default();
        let mut run = Run {
            model: &m,
            options: &options,
            original: modeling::lower(&m)?,
            start: Instant::now(),
            deadline: None,
            stats: Stats::default(),
            incumbents: Incumbents::new(&m, &modeling::lower(&m)?.objective, settings.check_tol),
        };
        assert!(run.offer(vec![10.0]));
        // Tolerance at ub = 10: max(1e-6, 1e-4 · 10) = 1e-3.
        assert_eq!(run.stall_status(10.0 - 0.9e-3), Status::Optimal);
        assert_eq!(run.stall_status(10.0 - 50e-3), Status::AlmostOptimal);
        assert_eq!(run.stall_status(10.0 - 0.5), Status::NumericalError);
        assert_eq!(run.stall_status(f64::NEG_INFINITY), Status::NumericalError);
        // The final solution carries the proven bound, not the incumbent.
        let s = run.finish(Status::AlmostOptimal, 9.95);
        assert_eq!(s.status, Status::AlmostOptimal);
        assert_eq!(s.best_bound, 9.95);
        assert!((s.gap() - 0.005).abs() < 1e-12);
        Ok(())
    }
}

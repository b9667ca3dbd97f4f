//! The [`GoodLp`] backend: LP and MILP through good_lp with its pure-Rust `microlp` solver — an
//! independent check of the linear path (no C code shared with HiGHS).
//!
//! The model is lowered with [`MilpForm::from_model`] to `min cᵀx + offset` subject to
//! `row_lo ≤ Ax ≤ row_hi`, `col_lo ≤ x ≤ col_hi`, integrality (a maximised model arrives negated;
//! the sign is restored in the solution). Translation into good_lp:
//!
//! - each column becomes a good_lp variable with the same bounds (integer columns stay integer
//!   unless [`Options::relax_integrality`]);
//! - each row becomes `a·x = lo` when `lo = hi`, else `a·x ≥ lo` and/or `a·x ≤ hi` for the finite
//!   sides (a range is two constraints); a row without coefficients is checked directly
//!   (`lo ≤ 0 ≤ hi`);
//! - the objective is `cᵀx` (microlp has no constant; the offset is added back).
//!
//! microlp's errors map to statuses: `Infeasible` → [`Status::Infeasible`], `Unbounded` →
//! [`Status::Unbounded`], a time limit before any feasible point → [`Status::TimeLimit`] without
//! a point; a gap-limited MILP answer counts as optimal within [`Options::rel_gap`] (microlp has no
//! absolute gap). Quadratic objectives and cones are refused with [`SolveError::Unsupported`]
//! naming `Highs`, `Clarabel` and `BranchAndBound`. Statistics: seconds, branch-and-bound nodes
//! and simplex pivots as microlp reports them; the best bound is microlp's.

use good_lp::solvers::microlp::{microlp, MicroLpSolution};
use good_lp::{
    variable, Expression, ProblemVariables, ResolutionError, Solution as _, SolverModel, Variable,
    WithMipGap, WithTimeLimit,
};
use modeling::{
    Capabilities, MilpForm, Model, Options, Solution, SolveError, Solver, Stats, Status,
};
use std::time::Instant;

const NAME: &str = "good_lp";

/// good_lp + microlp (LP, MILP): slower than HiGHS, but shares no code with it, so agreement of
/// the two is evidence that the linear lowering is right.
///
/// ```
/// use modeling::{Model, Options, Solver, Status};
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let mut m = Model::new("lp");
/// let x = m.continuous("x", 0.0, 3.0)?;
/// let y = m.continuous("y", 0.0, f64::INFINITY)?;
/// m.add_constraint("c", (x + y).leq(4.0))?;
/// m.maximize(3.0 * x + 2.0 * y)?;
/// let s = solvers::GoodLp.solve(&m, &Options::default())?;
/// assert_eq!(s.status, Status::Optimal);
/// assert!((s.objective - 11.0).abs() < 1e-6);
/// # Ok(()) }
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct GoodLp;

impl GoodLp {
    /// The backend (same as the unit value `GoodLp`).
    pub fn new() -> Self {
        GoodLp
    }
}

/// The rows of a CSC matrix as sparse row vectors.
fn rows_of(form: &MilpForm) -> Vec<Vec<(usize, f64)>> {
    let mut rows = vec![Vec::new(); form.num_rows()];
    for j in 0..form.num_cols() {
        for k in form.a.col_ptr[j]..form.a.col_ptr[j + 1] {
            if let Some(r) = rows.get_mut(form.a.row_idx[k]) {
                r.push((j, form.a.values[k]));
            }
        }
    }
    rows
}

fn finish(mut s: Solution, start: Instant) -> Solution {
    s.stats.seconds = start.elapsed().as_secs_f64();
    s
}

impl Solver for GoodLp {
    fn name(&self) -> &str {
        NAME
    }

    fn capabilities(&self) -> Capabilities {
        crate::common::catalogue::GOOD_LP.capabilities()
    }

    fn solve(&self, model: &Model, options: &Options) -> Result<Solution, SolveError> {
        options.validate()?;
        let start = Instant::now();
        crate::common::support::unsupported(self, model.class(), options.relax_integrality)?;
        let form = MilpForm::from_model(model)?;
        let integral = form.has_integers() && !options.relax_integrality;
        let rows = rows_of(&form);
        // Rows without coefficients are constants: decide them here.
        for (i, r) in rows.iter().enumerate() {
            if r.is_empty() && (form.row_lo[i] > 1e-9 || form.row_hi[i] < -1e-9) {
                return Ok(finish(
                    Solution::without_point(Status::Infeasible, NAME),
                    start,
                ));
            }
        }
        if form.num_cols() == 0 {
            let v = form.model_objective(&[]);
            let mut s = Solution::without_point(Status::Optimal, NAME);
            s.objective = v;
            s.best_bound = v;
            return Ok(finish(s, start));
        }
        // microlp boxes integer columns into the i32 range, so an integer column with an
        // infinite bound could hide unboundedness behind an artificial bound: settle
        // boundedness on the LP relaxation (exact infinite bounds) first.
        let unbounded_int = (0..form.num_cols()).any(|j| {
            form.integrality[j] && !(form.col_lo[j].is_finite() && form.col_hi[j].is_finite())
        });
        if integral && unbounded_int {
            let relaxed = run(&form, &rows, false, false, options)?;
            match relaxed.status {
                Status::Infeasible => {
                    return Ok(finish(
                        Solution::without_point(Status::Infeasible, NAME),
                        start,
                    ))
                }
                Status::Unbounded => {
                    // Unbounded relaxation: the MILP is unbounded iff it is feasible.
                    let feas = run(&form, &rows, true, true, options)?;
                    let st = match feas.status {
                        Status::Optimal => Status::Unbounded,
                        Status::Infeasible => Status::Infeasible,
                        _ => Status::InfeasibleOrUnbounded,
                    };
                    return Ok(finish(Solution::without_point(st, NAME), start));
                }
                _ => {}
            }
        }
        Ok(finish(run(&form, &rows, integral, false, options)?, start))
    }
}

/// One microlp solve of `form` (integrality kept if `integral`; objective zero if `feasibility`).
fn run(
    form: &MilpForm,
    rows: &[Vec<(usize, f64)>],
    integral: bool,
    feasibility: bool,
    options: &Options,
) -> Result<Solution, SolveError> {
    let (vars, xs) = columns(form, integral);
    let objective = if feasibility {
        Expression::with_capacity(form.num_cols())
    } else {
        linear_objective(form, &xs)
    };
    let mut problem = vars.minimise(objective).using(microlp);
    if let Some(t) = options.time_limit {
        problem = problem.with_time_limit(t.as_secs_f64());
    }
    if integral {
        // good_lp takes the gap as f32; microlp stops once the relative gap is below it.
        let gap = options.rel_gap.max(0.0) as f32;
        problem = problem.with_mip_gap(gap).map_err(|e| SolveError::Backend {
            backend: NAME.into(),
            message: format!("invalid relative gap {}: {e}", options.rel_gap),
        })?;
    }
    add_rows(&mut problem, form, rows, &xs);
    match problem.solve() {
        Ok(solved) => Ok(solution_of(form, &xs, solved, integral)),
        Err(e) => failed_solve(e),
    }
}

/// One good_lp variable per column of `form`, with its bounds (integer if `integral` and the
/// column is).
fn columns(form: &MilpForm, integral: bool) -> (ProblemVariables, Vec<Variable>) {
    let mut vars = ProblemVariables::new();
    let xs: Vec<Variable> = (0..form.num_cols())
        .map(|j| {
            let mut def = variable().min(form.col_lo[j]).max(form.col_hi[j]);
            if integral && form.integrality[j] {
                def = def.integer();
            }
            vars.add(def)
        })
        .collect();
    (vars, xs)
}

/// `cᵀx` over the nonzero costs of `form` (the offset is added back by `model_objective`).
fn linear_objective(form: &MilpForm, xs: &[Variable]) -> Expression {
    let mut objective = Expression::with_capacity(form.num_cols());
    for (j, &c) in form.c.iter().enumerate() {
        if c != 0.0 {
            objective.add_mul(c, xs[j]);
        }
    }
    objective
}

/// Adds each row with coefficients as `a·x = lo` (when `lo = hi`) or `a·x ≥ lo` and/or
/// `a·x ≤ hi` for its finite sides.
fn add_rows(
    problem: &mut impl SolverModel,
    form: &MilpForm,
    rows: &[Vec<(usize, f64)>],
    xs: &[Variable],
) {
    for (i, r) in rows.iter().enumerate() {
        if r.is_empty() {
            continue;
        }
        let (lo, hi) = (form.row_lo[i], form.row_hi[i]);
        let mut e = Expression::with_capacity(r.len());
        for &(j, a) in r {
            e.add_mul(a, xs[j]);
        }
        if lo == hi {
            problem.add_constraint(e.eq(lo));
        } else if lo.is_finite() && hi.is_finite() {
            problem.add_constraint(e.clone().geq(lo));
            problem.add_constraint(e.leq(hi));
        } else if lo.is_finite() {
            problem.add_constraint(e.geq(lo));
        } else if hi.is_finite() {
            problem.add_constraint(e.leq(hi));
        }
    }
}

/// The answer for a microlp error: infeasible, unbounded and time-limited solves are statuses
/// without a point, anything else a backend error.
fn failed_solve(e: ResolutionError) -> Result<Solution, SolveError> {
    match e {
        ResolutionError::Infeasible => Ok(Solution::without_point(Status::Infeasible, NAME)),
        ResolutionError::Unbounded => Ok(Solution::without_point(Status::Unbounded, NAME)),
        ResolutionError::Other(m) if m.contains("Time limit") => {
            Ok(Solution::without_point(Status::TimeLimit, NAME))
        }
        e => Err(SolveError::Backend {
            backend: NAME.into(),
            message: e.to_string(),
        }),
    }
}

/// The solution of a successful microlp solve: values, the model objective (sign restored),
/// the best bound and microlp's statistics.
fn solution_of(
    form: &MilpForm,
    xs: &[Variable],
    solved: MicroLpSolution,
    integral: bool,
) -> Solution {
    let status = match solved.status() {
        good_lp::SolutionStatus::Optimal | good_lp::SolutionStatus::GapLimit => Status::Optimal,
        good_lp::SolutionStatus::TimeLimit => Status::TimeLimit,
    };
    let values: Vec<f64> = xs.iter().map(|&x| solved.value(x)).collect();
    let stats = solved.into_inner().stats();
    let objective = form.model_objective(&values);
    let best_bound = match (status, stats.best_bound) {
        (Status::Optimal, _) if !integral => objective,
        (_, Some(b)) if b.is_finite() => modeling::restore_sense(b + form.offset, form.negated),
        _ => f64::NAN,
    };
    Solution {
        status,
        values,
        objective,
        best_bound,
        stats: Stats {
            nodes: stats.nodes_solved,
            solver_iterations: stats.lp_iterations,
            ..Stats::default()
        },
        backend: NAME.into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::highs::Highs;
    use modeling::{square, Cone, LinExpr, ProblemClass, VarKind};

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-6 * (1.0 + b.abs())
    }

    fn solve_ok(m: &Model) -> Solution {
        let s = GoodLp
            .solve(m, &Options::default())
            .expect("good_lp solves");
        assert_eq!(s.status, Status::Optimal, "{}", m.name());
        assert_eq!(s.backend, "good_lp");
        let v = m.check(&s, 1e-6);
        assert!(v.is_empty(), "{}: {v:?}", m.name());
        assert!(close(m.objective_value(&s.values), s.objective));
        s
    }

    #[test]
    fn lp_maximisation_with_range_and_offset() {
        // max 3x + 2y + 1  s.t.  x + y ≤ 4, 2 ≤ x + 3y ≤ 6, x ≤ 3  →  (3, 1), 12.
        let mut m = Model::new("lp");
        let x = m.continuous("x", 0.0, 3.0).unwrap();
        let y = m.continuous("y", 0.0, f64::INFINITY).unwrap();
        m.add_constraint("c1", (x + y).leq(4.0)).unwrap();
        m.add_constraint("c2", (x + 3.0 * y).in_range(2.0, 6.0))
            .unwrap();
        m.maximize(3.0 * x + 2.0 * y + 1.0).unwrap();
        let s = solve_ok(&m);
        assert!(close(s.objective, 12.0), "{}", s.objective);
        assert!(
            close(s.values[0], 3.0) && close(s.values[1], 1.0),
            "{:?}",
            s.values
        );
        assert!(close(s.best_bound, 12.0));
        // Minimising instead: the range's lower side binds at (0, 2/3), 1 + 4/3.
        m.minimize(3.0 * x + 2.0 * y + 1.0).unwrap();
        let s = solve_ok(&m);
        assert!(close(s.objective, 1.0 + 4.0 / 3.0), "{}", s.objective);
    }

    #[test]
    fn milp_optimum_point_and_equality() {
        // max 5x + 4y s.t. 6x + 4y ≤ 24, x + 2y ≤ 6 → (4, 0), 20; plus z = x − y fixed by a row.
        let mut m = Model::new("milp");
        let x = m.integer("x", 0.0, 10.0).unwrap();
        let y = m.integer("y", 0.0, 10.0).unwrap();
        let z = m.continuous("z", -20.0, 20.0).unwrap();
        m.add_constraint("w", (6.0 * x + 4.0 * y).leq(24.0))
            .unwrap();
        m.add_constraint("v", (x + 2.0 * y).leq(6.0)).unwrap();
        m.add_constraint("def", (z - x + y).equals(0.0)).unwrap();
        m.maximize(5.0 * x + 4.0 * y).unwrap();
        let s = solve_ok(&m);
        assert!(close(s.objective, 20.0));
        assert_eq!(&s.values[..2], &[4.0, 0.0]);
        assert!(close(s.values[2], 4.0));
        assert!(s.best_bound >= s.objective - 1e-6);
        let r = GoodLp
            .solve(&m, &Options::default().relax_integrality(true))
            .unwrap();
        assert!(close(r.objective, 21.0), "{}", r.objective);
    }

    #[test]
    fn infeasible_and_unbounded() {
        for kind in [VarKind::Continuous, VarKind::Integer] {
            let mut m = Model::new("inf");
            let x = m.add_var("x", kind, 0.0, 1.0).unwrap();
            let y = m.add_var("y", kind, 0.0, 1.0).unwrap();
            m.add_constraint("big", (x + y).geq(5.0)).unwrap();
            m.minimize(x).unwrap();
            assert_eq!(
                GoodLp.solve(&m, &Options::default()).unwrap().status,
                Status::Infeasible
            );
            let mut m = Model::new("unb");
            let x = m.add_var("x", kind, 0.0, f64::INFINITY).unwrap();
            let y = m.add_var("y", kind, 0.0, f64::INFINITY).unwrap();
            m.add_constraint("d", (x - y).leq(1.0)).unwrap();
            m.minimize(-1.0 * x).unwrap();
            assert_eq!(
                GoodLp.solve(&m, &Options::default()).unwrap().status,
                Status::Unbounded,
                "{kind:?}"
            );
        }
        // A constant row that cannot hold.
        let mut m = Model::new("const");
        let x = m.continuous("x", 0.0, 1.0).unwrap();
        m.add_constraint("never", (LinExpr::from(x) - x).geq(1.0))
            .unwrap();
        m.minimize(x).unwrap();
        assert_eq!(
            GoodLp.solve(&m, &Options::default()).unwrap().status,
            Status::Infeasible
        );
    }

    #[test]
    fn quadratic_and_cones_are_refused() {
        let mut m = Model::new("qp");
        let x = m.continuous("x", 0.0, 1.0).unwrap();
        m.minimize(square(x)).unwrap();
        let e = GoodLp.solve(&m, &Options::default()).unwrap_err();
        assert!(matches!(
            e,
            SolveError::Unsupported {
                class: ProblemClass::Qp,
                ..
            }
        ));
        assert!(e.to_string().contains("Highs") && e.to_string().contains("Clarabel"));
        let z = m.binary("z").unwrap();
        m.add_constraint("l", (x - z).leq(0.0)).unwrap();
        let e = GoodLp.solve(&m, &Options::default()).unwrap_err();
        assert!(e.to_string().contains("BranchAndBound"), "{e}");
        let mut c = Model::new("socp");
        let t = c.continuous("t", 0.0, 1.0).unwrap();
        c.add_cone("k", Cone::soc(t, vec![t - 0.5])).unwrap();
        let e = GoodLp.solve(&c, &Options::default()).unwrap_err();
        assert!(e.to_string().contains("Clarabel"), "{e}");
        assert_eq!(GoodLp.name(), "good_lp");
        assert!(!GoodLp.capabilities().supports(ProblemClass::Qp));
        assert!(GoodLp.capabilities().supports(ProblemClass::Milp));
    }

    /// A tiny deterministic generator (64-bit LCG) for the cross-check.
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        fn int(&mut self, lo: i32, hi: i32) -> f64 {
            (lo as f64 + (self.next() * f64::from(hi - lo + 1)).floor()).min(f64::from(hi))
        }
    }

    /// A random bounded MILP: general integers in [−3, 5], binaries and continuous columns,
    /// `≤`, `≥` and range rows; feasible at a planted point so most instances have optima.
    fn random_milp(seed: u64) -> Model {
        let mut r = Lcg(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
        let mut m = Model::new(format!("rand{seed}"));
        let n = 6 + (seed % 4) as usize;
        let mut xs = Vec::new();
        let mut planted = Vec::new();
        for j in 0..n {
            let (v, p) = match j % 3 {
                0 => (m.integer(format!("i{j}"), -3.0, 5.0).unwrap(), r.int(-3, 5)),
                1 => (m.binary(format!("b{j}")).unwrap(), r.int(0, 1)),
                _ => (
                    m.continuous(format!("c{j}"), -2.0, 4.0).unwrap(),
                    r.int(-2, 4),
                ),
            };
            xs.push(v);
            planted.push(p);
        }
        for i in 0..(4 + (seed % 3) as usize) {
            let mut e = LinExpr::new();
            let mut at = 0.0;
            for (j, &x) in xs.iter().enumerate() {
                if r.next() < 0.6 {
                    let a = r.int(-4, 4);
                    e += a * x;
                    at += a * planted[j];
                }
            }
            let slack = r.int(0, 3);
            let c = match i % 3 {
                0 => e.leq(at + slack),
                1 => e.geq(at - slack),
                _ => e.in_range(at - slack, at + slack + 1.0),
            };
            m.add_constraint(format!("r{i}"), c).unwrap();
        }
        let mut obj = LinExpr::new();
        for &x in &xs {
            obj += r.int(-5, 5) * x;
        }
        if seed.is_multiple_of(2) {
            m.minimize(obj).unwrap();
        } else {
            m.maximize(obj).unwrap();
        }
        m
    }

    /// A 20-item knapsack with correlated weights and values (branching needed).
    fn knapsack() -> Model {
        let mut r = Lcg(7);
        let mut m = Model::new("knap20");
        let xs = m.binary_vec("x", 20).unwrap();
        let (mut w, mut v) = (LinExpr::new(), LinExpr::new());
        for &x in &xs {
            let wi = r.int(10, 40);
            w += wi * x;
            v += (wi + r.int(0, 10)) * x;
        }
        m.add_constraint("cap", w.leq(173.0)).unwrap();
        m.maximize(v).unwrap();
        m
    }

    #[test]
    fn highs_and_good_lp_agree_on_a_knapsack() {
        let o = Options::default().rel_gap(1e-9).abs_gap(1e-9);
        let m = knapsack();
        let a = Highs.solve(&m, &o).unwrap();
        let b = GoodLp.solve(&m, &o).unwrap();
        assert_eq!((a.status, b.status), (Status::Optimal, Status::Optimal));
        assert!(
            close(a.objective, b.objective),
            "{} vs {}",
            a.objective,
            b.objective
        );
        assert!(m.check(&a, 1e-6).is_empty() && m.check(&b, 1e-6).is_empty());
        // The LP relaxation bound is strictly above the integer optimum here.
        let lp = Highs.solve(&m, &o.clone().relax_integrality(true)).unwrap();
        assert!(
            lp.objective > a.objective + 1e-6,
            "{} vs {}",
            lp.objective,
            a.objective
        );
    }

    #[test]
    fn highs_and_good_lp_agree_on_milps() {
        let o = Options::default().rel_gap(1e-9).abs_gap(1e-9);
        for seed in 0..25 {
            let m = random_milp(seed);
            let a = Highs.solve(&m, &o).unwrap();
            let b = GoodLp.solve(&m, &o).unwrap();
            assert_eq!(a.status, Status::Optimal, "seed {seed} highs");
            assert_eq!(b.status, Status::Optimal, "seed {seed} good_lp");
            assert!(
                (a.objective - b.objective).abs() <= 1e-6 * (1.0 + a.objective.abs()),
                "seed {seed}: highs {} vs good_lp {}",
                a.objective,
                b.objective
            );
            for s in [&a, &b] {
                let v = m.check(s, 1e-6);
                assert!(v.is_empty(), "seed {seed} {}: {v:?}", s.backend);
            }
        }
    }
}

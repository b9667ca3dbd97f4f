//! End-to-end tests of [`BranchAndBound`]: known optima, cross-checks against brute-force
//! enumeration of the binaries (each leaf solved by Clarabel), limits, determinism, and
//! `Model::check` on every answer.

use super::*;
use crate::clarabel_backend::Clarabel;
use crate::relaxation::Relaxation;
use modeling::ProblemClass;
use modeling::{
    lower, square, Activation, LinExpr, Lowered, ModelError, Segment, SegmentFormulation, Status,
    Var, VarKind,
};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

/// A small deterministic generator (64-bit LCG), so the tests need no `rand`.
struct Lcg(u64);

impl Lcg {
    fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }
}

type TestResult = Result<(), Box<dyn std::error::Error>>;

fn bnb() -> BranchAndBound {
    BranchAndBound::new()
}

fn solve(m: &Model) -> Solution {
    bnb().solve(m, &Options::default()).expect("bnb runs")
}

fn assert_checked(m: &Model, s: &Solution) {
    let v = m.check(s, 1e-6);
    assert!(v.is_empty(), "{}: violations {v:?}", m.name());
}

/// The optimum over every assignment of the integer variables `ints` (each in its bounds),
/// each leaf solved by Clarabel; `None` when every leaf is infeasible.
fn enumerate(m: &Model, ints: &[Var]) -> Option<f64> {
    let ranges: Vec<(i64, i64)> = ints
        .iter()
        .map(|&v| {
            let (l, h) = m.bounds(v);
            (l as i64, h as i64)
        })
        .collect();
    let maximise = lower(m).expect("lowers").objective.negated;
    let mut best: Option<f64> = None;
    let mut assign: Vec<i64> = ranges.iter().map(|r| r.0).collect();
    loop {
        let mut leaf = m.clone();
        for (k, &v) in ints.iter().enumerate() {
            leaf.set_bounds(v, assign[k] as f64, assign[k] as f64)
                .expect("bounds");
        }
        let s = Clarabel::new()
            .solve(&leaf, &Options::default().relax_integrality(true))
            .expect("leaf solves");
        if matches!(s.status, Status::Optimal | Status::AlmostOptimal) {
            let better = match best {
                None => true,
                Some(b) => (maximise && s.objective > b) || (!maximise && s.objective < b),
            };
            if better {
                best = Some(s.objective);
            }
        }
        // Next assignment (odometer).
        let mut k = 0;
        loop {
            if k == ints.len() {
                return best;
            }
            if assign[k] < ranges[k].1 {
                assign[k] += 1;
                break;
            }
            assign[k] = ranges[k].0;
            k += 1;
        }
    }
}

fn assert_matches_enumeration(m: &Model, ints: &[Var], s: &Solution) {
    match enumerate(m, ints) {
        Some(best) => {
            assert_eq!(s.status, Status::Optimal, "{}", m.name());
            let tol = 1e-4 * best.abs().max(1.0) + 1e-6;
            assert!(
                (s.objective - best).abs() <= tol,
                "{}: bnb {} vs enumeration {best}",
                m.name(),
                s.objective
            );
            assert!(s.gap() <= 1e-4 + 1e-9, "gap {}", s.gap());
            assert_checked(m, s);
        }
        None => assert_eq!(s.status, Status::Infeasible, "{}", m.name()),
    }
}

/// A random MIQP: x ∈ [−4, 4]³, nz binaries with implications `z_k ⇒ a_k·x ≤ b_k`, a
/// cardinality row and a mixed row; objective `Σ (x_i − t_i)² + Σ c_k z_k`.
fn random_miqp(seed: u64, nz: usize, cone: bool) -> Result<(Model, Vec<Var>), ModelError> {
    let mut g = Lcg(seed.wrapping_mul(7919).wrapping_add(17));
    let mut m = Model::new(format!("rand{}-{seed}", if cone { "socp" } else { "qp" }));
    let x: Vec<Var> = (0..3)
        .map(|i| m.continuous(format!("x[{i}]"), -4.0, 4.0))
        .collect::<Result<_, _>>()?;
    let z = m.binary_vec("z", nz)?;
    for (k, &zk) in z.iter().enumerate() {
        let a: LinExpr = x.iter().map(|&xi| g.range(-1.0, 1.0) * xi).sum();
        let b = g.range(-1.0, 1.0);
        m.add_implication(format!("imp[{k}]"), zk, Activation::OnOne, a.leq(b))?;
    }
    let card: LinExpr = z.iter().map(|&v| LinExpr::from(v)).sum();
    m.add_constraint("card", card.leq((nz / 2) as f64))?;
    let mut mixed: LinExpr = x.iter().map(|&xi| g.range(-1.0, 1.0) * xi).sum();
    for &zk in &z {
        mixed += g.range(-1.0, 1.0) * zk;
    }
    m.add_constraint("mixed", mixed.leq(2.0))?;
    let t: Vec<f64> = (0..3).map(|_| g.range(-4.0, 4.0)).collect();
    let mut lin = LinExpr::new();
    for &zk in &z {
        lin += g.range(-3.0, 1.0) * zk;
    }
    if cone {
        // min s + Σ c z  s.t. ‖x − t‖ ≤ s, ‖(x0, x1)‖ ≤ 1 + 2 z0.
        let s = m.continuous("s", 0.0, f64::INFINITY)?;
        let entries: Vec<LinExpr> = (0..3).map(|i| x[i] - t[i]).collect();
        m.add_soc("dist", s, entries)?;
        m.add_soc("disc", 1.0 + 2.0 * z[0], vec![x[0].into(), x[1].into()])?;
        m.minimize(lin + s)?;
    } else {
        let mut obj = modeling::QuadExpr::from(lin);
        for i in 0..3 {
            obj += square(x[i] - t[i]);
        }
        m.minimize(obj)?;
    }
    Ok((m, z))
}

#[test]
fn knapsack_milp_known_optimum() -> TestResult {
    // max 10a + 13b + 7c + 8d s.t. 4a + 6b + 3c + 5d ≤ 10 → a, b (23) vs a, c (17) vs b, c (20)
    // vs a, d (18) vs c, d (15): optimum 23.
    let mut m = Model::new("knap");
    let v = m.binary_vec("v", 4)?;
    m.add_constraint(
        "cap",
        (4.0 * v[0] + 6.0 * v[1] + 3.0 * v[2] + 5.0 * v[3]).leq(10.0),
    )?;
    m.maximize(10.0 * v[0] + 13.0 * v[1] + 7.0 * v[2] + 8.0 * v[3])?;
    let s = solve(&m);
    assert_eq!(s.status, Status::Optimal);
    assert!((s.objective - 23.0).abs() < 1e-6, "{}", s.objective);
    assert!(s.best_bound >= s.objective - 1e-9 && s.best_bound <= s.objective * (1.0 + 1e-4));
    assert_checked(&m, &s);
    assert_matches_enumeration(&m, &v, &s);
    assert!(s.stats.nodes >= 1 && s.stats.relaxations >= s.stats.nodes);
    let root = s.stats.root_bound.expect("root bound");
    assert!(root >= 23.0 - 1e-6, "root bound {root}");
    Ok(())
}

#[test]
fn general_integers_milp() -> TestResult {
    // min −x − y s.t. 2x + 2y ≤ 7, x − y ≤ 0.5, x, y ∈ ℤ ∩ [0, 10] → x + y = 3.
    let mut m = Model::new("gint");
    let x = m.integer("x", 0.0, 10.0)?;
    let y = m.integer("y", 0.0, 10.0)?;
    m.add_constraint("c1", (2.0 * x + 2.0 * y).leq(7.0))?;
    m.add_constraint("c2", (x - y).leq(0.5))?;
    m.minimize(-1.0 * x - y)?;
    let s = solve(&m);
    assert_eq!(s.status, Status::Optimal);
    assert!((s.objective + 3.0).abs() < 1e-6, "{}", s.objective);
    assert_checked(&m, &s);
    assert_matches_enumeration(&m, &[x, y], &s);
    Ok(())
}

#[test]
fn unbounded_general_integer_branches_without_invented_bounds() -> TestResult {
    // min (k − 2.4)² + (j + 7.6)² over free integers: k = 2, j = −8, value 0.16 + 0.16.
    let mut m = Model::new("freeint");
    let k = m.integer("k", f64::NEG_INFINITY, f64::INFINITY)?;
    let j = m.integer("j", f64::NEG_INFINITY, f64::INFINITY)?;
    m.minimize(square(k - 2.4) + square(j + 7.6))?;
    let s = solve(&m);
    assert_eq!(s.status, Status::Optimal);
    assert!((s.objective - 0.32).abs() < 1e-6, "{}", s.objective);
    assert_eq!((s.value(k), s.value(j)), (2.0, -8.0));
    assert_checked(&m, &s);
    Ok(())
}

#[test]
fn miqp_and_misocp_match_enumeration() -> TestResult {
    let mut nodes = 0;
    for seed in 0..24u64 {
        let nz = 3 + (seed as usize % 6);
        let cone = seed % 3 == 2;
        let (m, z) = random_miqp(seed, nz, cone)?;
        let s = solve(&m);
        assert_matches_enumeration(&m, &z, &s);
        nodes += s.stats.nodes;
    }
    assert!(nodes > 24, "the instances should need some branching");
    Ok(())
}

#[test]
fn misocp_known_optimum() -> TestResult {
    // Pick one of three discs (centres (0,0), (4,0), (0,5), radius 1) for a point p, closest to
    // (3, 3): disc 2 at distance 5 − 1 − … ; enumerate by hand: d((3,3),(4,0)) = √10 ≈ 3.162,
    // d((3,3),(0,5)) = √13, d((3,3),(0,0)) = √18 → √10 − 1.
    let mut m = Model::new("discs");
    let px = m.continuous("px", -10.0, 10.0)?;
    let py = m.continuous("py", -10.0, 10.0)?;
    let d = m.continuous("d", 0.0, f64::INFINITY)?;
    let z = m.binary_vec("z", 3)?;
    m.add_constraint("one", (z[0] + z[1] + z[2]).equals(1.0))?;
    let centres = [(0.0, 0.0), (4.0, 0.0), (0.0, 5.0)];
    // ‖p − c_k‖ ≤ 1 + M (1 − z_k), M = 30.
    for (k, &(cx, cy)) in centres.iter().enumerate() {
        m.add_soc(
            format!("in[{k}]"),
            31.0 - 30.0 * z[k],
            vec![px - cx, py - cy],
        )?;
    }
    m.add_soc("dist", d, vec![px - 3.0, py - 3.0])?;
    m.minimize(d)?;
    let s = solve(&m);
    assert_eq!(s.status, Status::Optimal);
    let want = 10f64.sqrt() - 1.0;
    assert!(
        (s.objective - want).abs() < 1e-5,
        "{} vs {want}",
        s.objective
    );
    assert_eq!(s.value(z[1]), 1.0);
    assert_checked(&m, &s);
    assert_matches_enumeration(&m, &z, &s);
    Ok(())
}

#[test]
fn implications_and_segments_pass_the_check() -> TestResult {
    // y = |x − 1| as two segments on [−3, 5]; minimise y + 0.3 x² → x near 1.
    let mut m = Model::new("seg");
    let x = m.continuous("x", -3.0, 5.0)?;
    let y = m.continuous("y", -10.0, 10.0)?;
    let sel = m.add_segment_selection(
        "abs",
        x,
        y,
        &[
            Segment::new(-3.0, 1.0, -1.0, 1.0),
            Segment::new(1.0, 5.0, 1.0, -1.0),
        ],
        SegmentFormulation::BigM,
    )?;
    m.minimize(y + 0.3 * square(x - 2.0))?;
    let s = solve(&m);
    // On x ≥ 1: (x − 1) + 0.3(x − 2)² → x = 2 − 1/0.6 < 1, so x = 1 on that side (0.3);
    // on x ≤ 1: (1 − x) + 0.3(x − 2)², decreasing up to 1 → 0.3 at x = 1.
    assert_eq!(s.status, Status::Optimal);
    assert!((s.objective - 0.3).abs() < 1e-5, "{}", s.objective);
    assert_checked(&m, &s);
    assert_matches_enumeration(&m, &sel.selectors, &s);
    Ok(())
}

#[test]
fn integer_infeasible_and_unbounded() -> TestResult {
    let mut m = Model::new("parity");
    let x = m.integer("x", 0.0, 10.0)?;
    let y = m.integer("y", 0.0, 10.0)?;
    m.add_constraint("odd", (2.0 * x + 2.0 * y).equals(3.0))?;
    m.minimize(LinExpr::from(x))?;
    let s = solve(&m);
    assert_eq!(s.status, Status::Infeasible);
    assert!(!s.has_point());

    let mut m = Model::new("unb");
    let x = m.integer("x", 0.0, f64::INFINITY)?;
    let y = m.continuous("y", 0.0, f64::INFINITY)?;
    m.add_constraint("c", (LinExpr::from(x) - y).leq(1.5))?;
    m.maximize(x + y)?;
    assert_eq!(solve(&m).status, Status::Unbounded);
    Ok(())
}

#[test]
fn continuous_models_solve_at_the_root() -> TestResult {
    let mut m = Model::new("disc");
    let x = m.continuous("x", f64::NEG_INFINITY, f64::INFINITY)?;
    let y = m.continuous("y", f64::NEG_INFINITY, f64::INFINITY)?;
    m.add_soc("disc", LinExpr::constant(1.0), vec![x.into(), y.into()])?;
    m.minimize(x + y)?;
    let s = solve(&m);
    assert_eq!(s.status, Status::Optimal);
    assert!((s.objective + 2f64.sqrt()).abs() < 1e-6);
    assert_eq!(s.stats.nodes, 1);
    assert_checked(&m, &s);
    Ok(())
}

/// A MIQP that needs a real tree: 10 binaries, weak big-M rows.
fn hard_miqp() -> Result<(Model, Vec<Var>), ModelError> {
    random_miqp(1234, 10, false)
}

#[test]
fn node_and_time_limits() -> TestResult {
    let (m, _) = hard_miqp()?;
    let full = solve(&m);
    assert_eq!(full.status, Status::Optimal);
    assert!(
        full.stats.nodes > 3,
        "needs a tree ({} nodes)",
        full.stats.nodes
    );

    let s = bnb().solve(&m, &Options::default().node_limit(2))?;
    assert_eq!(s.status, Status::NodeLimit);
    assert_eq!(s.stats.nodes, 2);
    assert!(s.best_bound <= full.objective + 1e-6);
    if s.has_point() {
        assert_checked(&m, &s);
        assert!(s.objective >= full.objective - 1e-6);
    }

    let s = bnb().solve(&m, &Options::default().time_limit(0.0))?;
    assert_eq!(s.status, Status::TimeLimit);
    assert_eq!(s.stats.nodes, 0);
    assert!(!s.has_point());
    Ok(())
}

#[test]
fn deterministic_answers_and_trees() -> TestResult {
    for seed in [5u64, 11, 14] {
        let (m, _) = random_miqp(seed, 9, seed % 2 == 0)?;
        let a = solve(&m);
        let b = solve(&m);
        assert_eq!(a.status, b.status);
        assert_eq!(a.values, b.values);
        assert_eq!(a.objective, b.objective);
        assert_eq!(a.stats.nodes, b.stats.nodes);
        assert_eq!(a.stats.relaxations, b.stats.relaxations);
    }
    Ok(())
}

#[test]
fn presolve_raises_the_root_bound() -> TestResult {
    let (m, z) = footsteps(6, 5, false)?;
    let s = solve(&m);
    // Cross-check: with the later steps fixed at the answer, enumerate the first 10 binaries.
    let fixed = fix_rest(&m, &z[10..], &s)?;
    let sf = solve(&fixed);
    assert_matches_enumeration(&fixed, &z[..10], &sf);
    assert!((sf.objective - s.objective).abs() < 1e-4 * s.objective.abs().max(1.0));
    let before = s.stats.root_bound.ok_or("root bound")?;
    let after = s.stats.root_bound_presolved.ok_or("presolved root bound")?;
    // Measured: 6.55 → 25.87 against the optimum 28.77.
    assert!(before + 1.0 < after, "{before} vs {after}");
    assert!(after <= s.objective + 1e-6);
    let plain = BranchAndBound::new()
        .with_settings(BnbSettings::default().presolve(false))
        .solve(&m, &Options::default())?;
    assert_eq!(plain.stats.root_bound_presolved, None);
    assert!((plain.stats.root_bound.ok_or("root")? - before).abs() < 1e-6);
    assert!((plain.objective - s.objective).abs() < 1e-4 * s.objective.abs().max(1.0));
    assert!(plain.stats.nodes > s.stats.nodes);
    Ok(())
}

/// `m` with the binaries `vars` fixed at their values in `s`.
fn fix_rest(m: &Model, vars: &[Var], s: &Solution) -> Result<Model, ModelError> {
    let mut m = m.clone();
    for &v in vars {
        let x = s.value(v).round();
        m.set_bounds(v, x, x)?;
    }
    Ok(m)
}

#[test]
fn concave_maximisation_miqp() -> TestResult {
    // max 3z₀ + 2z₁ − (x − 2.6)² − (y + 0.4)² s.t. x ≤ 1 + 2z₀, y ≥ −z₁, x + y ≤ 2.5 − 0.5 z₁.
    let mut m = Model::new("maxmiqp");
    let x = m.continuous("x", -5.0, 5.0)?;
    let y = m.continuous("y", -5.0, 5.0)?;
    let z = m.binary_vec("z", 2)?;
    m.add_constraint("a", (x - 2.0 * z[0]).leq(1.0))?;
    m.add_constraint("b", (y + z[1]).geq(0.0))?;
    m.add_constraint("c", (x + y + 0.5 * z[1]).leq(2.5))?;
    m.maximize(3.0 * z[0] + 2.0 * z[1] - square(x - 2.6) - square(y + 0.4))?;
    let s = solve(&m);
    assert_matches_enumeration(&m, &z, &s);
    assert!(
        s.best_bound >= s.objective - 1e-9,
        "bound {} below objective {}",
        s.best_bound,
        s.objective
    );
    Ok(())
}

#[test]
fn verbose_log_does_not_change_the_search() -> TestResult {
    let (m, _) = footsteps(6, 5, true)?;
    let quiet = solve(&m);
    let loud = BranchAndBound::new()
        .with_settings(BnbSettings::default().log_interval(0.001))
        .solve(&m, &Options::default().verbose(true))?;
    assert_eq!(quiet.status, Status::Optimal);
    assert_eq!(quiet.values, loud.values);
    assert_eq!(quiet.stats.nodes, loud.stats.nodes);
    assert_checked(&m, &loud);
    Ok(())
}

#[test]
fn branching_rules_and_settings_agree() -> TestResult {
    let (m, z) = hard_miqp()?;
    let best = enumerate(&m, &z).expect("feasible");
    let variants = [
        BnbSettings::default().branching(BranchingRule::MostFractional),
        BnbSettings::default().branching(BranchingRule::Pseudocost {
            reliability: 2,
            strong_candidates: 4,
        }),
        BnbSettings::default().branching(BranchingRule::reliability()),
        BnbSettings::default()
            .dive_rule(DiveRule::Fractional)
            .diving(1, 20),
        BnbSettings::default()
            .child_order(ChildOrder::Up)
            .diving(0, 0),
        BnbSettings::default().rounding(false).repair(false),
        BnbSettings::default()
            .presolve(false)
            .node_propagation(false),
    ];
    for st in variants {
        let s = BranchAndBound::new()
            .with_settings(st.clone())
            .solve(&m, &Options::default())?;
        assert_eq!(s.status, Status::Optimal, "{st:?}");
        assert!(
            (s.objective - best).abs() <= 1e-4 * best.abs().max(1.0),
            "{st:?}: {} vs {best}",
            s.objective
        );
        assert_checked(&m, &s);
    }
    Ok(())
}

/// A factory that counts builds and solves, and records the threads that solved, wrapping the
/// Clarabel relaxation (stands in for a HiGHS relaxation plugged through `with_relaxation`).
#[derive(Default)]
struct Counting {
    builds: Arc<AtomicU64>,
    solves: Arc<AtomicU64>,
    threads: Arc<Mutex<Vec<std::thread::ThreadId>>>,
}

struct CountingRelax {
    inner: Box<dyn Relaxation>,
    solves: Arc<AtomicU64>,
    threads: Arc<Mutex<Vec<std::thread::ThreadId>>>,
}

impl Relaxation for CountingRelax {
    fn solve(&mut self, lo: &[f64], hi: &[f64]) -> crate::relaxation::RelaxResult {
        self.solves.fetch_add(1, Ordering::Relaxed);
        let id = std::thread::current().id();
        if let Ok(mut seen) = self.threads.lock() {
            if !seen.contains(&id) {
                seen.push(id);
            }
        }
        self.inner.solve(lo, hi)
    }
    fn set_cutoff(&mut self, cutoff: f64) {
        self.inner.set_cutoff(cutoff);
    }
}

impl RelaxationFactory for Counting {
    fn name(&self) -> &str {
        "counting"
    }
    fn build(&self, lowered: &Lowered) -> Result<Box<dyn Relaxation>, SolveError> {
        self.builds.fetch_add(1, Ordering::Relaxed);
        Ok(Box::new(CountingRelax {
            inner: ClarabelRelaxations::default().build(lowered)?,
            solves: self.solves.clone(),
            threads: self.threads.clone(),
        }))
    }
}

#[test]
fn pluggable_relaxation_is_built_once() -> TestResult {
    let (m, _) = hard_miqp()?;
    let counting = Counting::default();
    let (builds, solves) = (counting.builds.clone(), counting.solves.clone());
    let b = BranchAndBound::with_relaxation(Box::new(counting))
        .with_settings(BnbSettings::default().root_bound_before_presolve(false));
    assert_eq!(b.relaxation_name(), "counting");
    let s = b.solve(&m, &Options::default())?;
    assert_eq!(s.status, Status::Optimal);
    assert_eq!(builds.load(Ordering::Relaxed), 1);
    assert_eq!(solves.load(Ordering::Relaxed), s.stats.relaxations);
    assert_eq!(s.objective, solve(&m).objective);
    Ok(())
}

/// `Options::threads = 2` solves strong-branching probes on a second relaxation, in another
/// thread, and changes nothing else: Clarabel's relaxations start every solve cold, so the
/// answer, the tree and the number of relaxations are those of one thread (pairs of probes, no
/// solve wasted), on MIQPs and MISOCPs that need a tree.
#[test]
fn two_threads_probe_in_parallel_and_change_nothing_else() -> TestResult {
    let settings = BnbSettings::default().root_bound_before_presolve(false);
    let mut parallel_solves = 0;
    for (seed, cone) in [(1234u64, false), (5, false), (14, true), (11, true)] {
        let (m, ints) = random_miqp(seed, 10, cone)?;
        let run = |threads: usize| -> Result<(Solution, Counting), SolveError> {
            let counting = Counting::default();
            let probe = Counting {
                builds: counting.builds.clone(),
                solves: counting.solves.clone(),
                threads: counting.threads.clone(),
            };
            let s = BranchAndBound::with_relaxation(Box::new(probe))
                .with_settings(settings.clone())
                .solve(&m, &Options::default().threads(threads))?;
            Ok((s, counting))
        };
        let (one, c1) = run(1)?;
        let (two, c2) = run(2)?;
        assert_eq!(one.status, Status::Optimal, "seed {seed}");
        assert_eq!(two.status, one.status, "seed {seed}");
        assert_eq!(two.values, one.values, "seed {seed}");
        assert_eq!(two.objective, one.objective, "seed {seed}");
        assert_eq!(two.stats.nodes, one.stats.nodes, "seed {seed}");
        assert_eq!(two.stats.relaxations, one.stats.relaxations, "seed {seed}");
        assert_eq!(c1.builds.load(Ordering::Relaxed), 1);
        assert_eq!(c2.builds.load(Ordering::Relaxed), 2, "one extra relaxation");
        assert_eq!(c2.solves.load(Ordering::Relaxed), two.stats.relaxations);
        assert_eq!(c1.threads.lock().map(|t| t.len()).unwrap_or(0), 1);
        let used = c2.threads.lock().map(|t| t.len()).unwrap_or(0);
        parallel_solves += usize::from(used > 1);
        assert_matches_enumeration(&m, &ints, &two);
    }
    assert!(parallel_solves > 0, "no search probed on a second thread");
    Ok(())
}

/// Under a time or node limit, two threads still return an honest answer: a limit status, a
/// bound below the optimum (or none) and, if there is a point, one that passes the check.
#[test]
fn two_threads_respect_the_time_limit() -> TestResult {
    let (m, _) = hard_miqp()?;
    let full = solve(&m);
    for limit in [0.0, 0.005] {
        let s = bnb().solve(&m, &Options::default().threads(2).time_limit(limit))?;
        assert!(
            matches!(s.status, Status::TimeLimit | Status::Optimal),
            "{:?}",
            s.status
        );
        // NaN: nothing was solved, no bound is known.
        assert!(s.best_bound.is_nan() || s.best_bound <= full.objective + 1e-6);
        if s.has_point() {
            assert_checked(&m, &s);
        }
    }
    let s = bnb().solve(&m, &Options::default().threads(2).node_limit(2))?;
    assert_eq!(s.status, Status::NodeLimit);
    assert_eq!(s.stats.nodes, 2);
    assert!(s.best_bound <= full.objective + 1e-6);
    Ok(())
}

#[test]
fn capabilities_and_name() {
    let b = BranchAndBound::new();
    assert_eq!(b.name(), "branch-and-bound");
    assert_eq!(b.relaxation_name(), "clarabel");
    for c in [
        ProblemClass::Milp,
        ProblemClass::Miqp,
        ProblemClass::Misocp,
        ProblemClass::Lp,
    ] {
        assert!(b.capabilities().supports(c));
    }
    let _ = VarKind::Binary;
}

/// A footstep-like region-assignment model: `steps` footholds `p_k ∈ ℝ²` from (0, 0) towards a
/// goal, each in one of `regions` stepping stones (`H[k][r] ⇒ p_k ∈ box_r`, `Σ_r H[k][r] = 1`),
/// reach `‖p_k − p_{k−1}‖ ≤ 0.7` (a cone when `cone`, else a box), objective
/// `Σ‖p_k − p_{k−1}‖² + 10‖p_K − goal‖²`.
fn footsteps(steps: usize, regions: usize, cone: bool) -> Result<(Model, Vec<Var>), ModelError> {
    let mut m = Model::new(format!(
        "foot-{steps}x{regions}{}",
        if cone { "-soc" } else { "" }
    ));
    let mut g = Lcg(steps as u64 * 31 + regions as u64);
    // Stones along x ∈ [−0.3, 5], alternating y offsets, with gaps.
    let stones: Vec<(f64, f64, f64, f64)> = (0..regions)
        .map(|r| {
            let x0 = -0.3 + 5.3 * r as f64 / regions as f64;
            let y0 = if r % 2 == 0 { -0.4 } else { 0.1 } + g.range(-0.1, 0.1);
            (x0, x0 + 0.6 * 5.3 / regions as f64, y0, y0 + 0.5)
        })
        .collect();
    let mut binaries = Vec::new();
    let mut prev: Option<(Var, Var)> = None;
    let mut obj = modeling::QuadExpr::new();
    for k in 0..steps {
        let px = m.continuous(format!("p[{k}].x"), -1.0, 6.0)?;
        let py = m.continuous(format!("p[{k}].y"), -1.0, 1.0)?;
        let h = m.binary_vec(&format!("H[{k}]"), regions)?;
        let one: LinExpr = h.iter().map(|&v| LinExpr::from(v)).sum();
        m.add_constraint(format!("one[{k}]"), one.equals(1.0))?;
        for (r, &(x0, x1, y0, y1)) in stones.iter().enumerate() {
            m.add_implication(
                format!("in[{k},{r}].x"),
                h[r],
                Activation::OnOne,
                LinExpr::from(px).in_range(x0, x1),
            )?;
            m.add_implication(
                format!("in[{k},{r}].y"),
                h[r],
                Activation::OnOne,
                LinExpr::from(py).in_range(y0, y1),
            )?;
        }
        binaries.extend(h);
        let (qx, qy) = match prev {
            Some(p) => p,
            None => {
                let qx = m.continuous("p0.x", 0.0, 0.0)?;
                let qy = m.continuous("p0.y", 0.0, 0.0)?;
                (qx, qy)
            }
        };
        if cone {
            m.add_soc(
                format!("reach[{k}]"),
                LinExpr::constant(0.7),
                vec![px - qx, py - qy],
            )?;
        } else {
            m.add_constraint(format!("reach[{k}].x"), (px - qx).in_range(-0.7, 0.7))?;
            m.add_constraint(format!("reach[{k}].y"), (py - qy).in_range(-0.7, 0.7))?;
        }
        obj += square(px - qx) + square(py - qy);
        prev = Some((px, py));
    }
    if let Some((px, py)) = prev {
        obj += 10.0 * (square(px - 4.8) + square(py - 0.2));
    }
    m.minimize(obj)?;
    Ok((m, binaries))
}

#[test]
#[ignore = "measurement: prints node counts and times"]
fn measure_footsteps() -> TestResult {
    let mut models = Vec::new();
    for &(steps, regions, cone) in &[
        (8, 6, false),
        (6, 5, true),
        (8, 6, true),
        (10, 8, false),
        (14, 10, false),
        (14, 10, true),
    ] {
        models.push(footsteps(steps, regions, cone)?.0);
    }
    for seed in 0..4 {
        models.push(random_miqp(100 + seed, 14 + 4 * seed as usize, seed % 2 == 1)?.0);
    }
    for m in models {
        for (label, st) in [
            ("default", BnbSettings::default()),
            (
                "most-fractional",
                BnbSettings::default().branching(BranchingRule::MostFractional),
            ),
            (
                "reliability",
                BnbSettings::default().branching(BranchingRule::reliability()),
            ),
            (
                "fractional-dive",
                BnbSettings::default().dive_rule(DiveRule::Fractional),
            ),
            (
                "no-presolve",
                BnbSettings::default()
                    .presolve(false)
                    .node_propagation(false),
            ),
        ] {
            let t = std::time::Instant::now();
            let s = BranchAndBound::new()
                .with_settings(st)
                .solve(&m, &Options::default().time_limit(60.0))?;
            println!(
                "{:<16} {:<10} {:<10} obj {:>12.6} bound {:>12.6} nodes {:>6} relax {:>6} iters {:>7} root {:?} presolved {:?} {:.3}s",
                m.name(), label, s.status.name(), s.objective, s.best_bound, s.stats.nodes, s.stats.relaxations,
                s.stats.solver_iterations, s.stats.root_bound, s.stats.root_bound_presolved, t.elapsed().as_secs_f64()
            );
            if s.has_point() {
                assert_checked(&m, &s);
            }
        }
    }
    Ok(())
}

#[test]
#[ignore = "measurement: in-place relaxation updates vs a new solver per node"]
fn measure_in_place_vs_rebuild() -> TestResult {
    for (m, _) in [
        footsteps(10, 8, false)?,
        footsteps(10, 8, true)?,
        random_miqp(7, 24, true)?,
    ] {
        let l = lower(&m)?;
        let ints: Vec<usize> = (0..l.columns.len())
            .filter(|&j| l.columns[j].kind.is_integral())
            .collect();
        let lo0: Vec<f64> = l.columns.iter().map(|c| c.lo).collect();
        let hi0: Vec<f64> = l.columns.iter().map(|c| c.hi).collect();
        let mut g = Lcg(3);
        let boxes: Vec<(Vec<f64>, Vec<f64>)> = (0..300)
            .map(|_| {
                let (mut lo, mut hi) = (lo0.clone(), hi0.clone());
                for &j in &ints {
                    let u = g.unit();
                    if u < 0.15 {
                        hi[j] = 0.0;
                    } else if u < 0.2 {
                        lo[j] = 1.0;
                    }
                }
                (lo, hi)
            })
            .collect();
        let f = ClarabelRelaxations::default();
        let t = std::time::Instant::now();
        let mut r = f.build(&l)?;
        let a: Vec<_> = boxes.iter().map(|(lo, hi)| r.solve(lo, hi)).collect();
        let t_in = t.elapsed().as_secs_f64();
        let t = std::time::Instant::now();
        let b: Vec<_> = boxes
            .iter()
            .map(|(lo, hi)| f.build(&l).map(|mut r| r.solve(lo, hi)))
            .collect::<Result<_, _>>()?;
        let t_re = t.elapsed().as_secs_f64();
        let mut worst: f64 = 0.0;
        let mut status_diff = 0;
        let mut almost = (0, 0);
        for (x, y) in a.iter().zip(&b) {
            if x.status != y.status {
                status_diff += 1;
            } else if x.status == crate::relaxation::RelaxStatus::Optimal {
                worst = worst.max((x.objective - y.objective).abs() / y.objective.abs().max(1.0));
            }
            almost.0 += usize::from(x.almost);
            almost.1 += usize::from(y.almost);
        }
        let feasible = a
            .iter()
            .filter(|x| x.status == crate::relaxation::RelaxStatus::Optimal)
            .count();
        println!(
            "{:<16} cols {:>4} rows {:>4}: in-place {:.2} ms/solve, rebuild {:.2} ms/solve; {} feasible of 300, status diffs {}, max rel obj diff {:.1e}, almost {}/{}",
            m.name(), l.columns.len(), l.rows.len(), 1e3 * t_in / 300.0, 1e3 * t_re / 300.0, feasible, status_diff, worst, almost.0, almost.1
        );
    }
    Ok(())
}

/// Strong branching's findings are used: a probe side proved infeasible is not created as a
/// child (the node is tightened to the other side), and the other side's probe solve is that
/// child's relaxation (no second solve). `min x + y` with `x` binary, `x ≥ 0.6`, `y ≥ 0.3`
/// continuous: the root relaxation is `x = 0.6`; probing `x ≤ 0` is infeasible, probing
/// `x ≥ 1` gives the optimum 1.3. Without heuristics, presolve and propagation the search
/// processes the root and the up child (2 nodes) with 3 relaxations: root, down probe, up
/// probe (before this change: 3 nodes, the infeasible child created and solved again).
#[test]
fn strong_branching_prunes_and_reuses_its_probes() -> TestResult {
    let mut m = Model::new("probe");
    let x = m.binary("x")?;
    let y = m.continuous("y", 0.0, 10.0)?;
    m.add_constraint("x_min", LinExpr::from(x).geq(0.6))?;
    m.add_constraint("y_min", LinExpr::from(y).geq(0.3))?;
    m.minimize(LinExpr::from(x) + y)?;
    let settings = BnbSettings::default()
        .presolve(false)
        .node_propagation(false)
        .root_bound_before_presolve(false)
        .rounding(false)
        .repair(false)
        .diving(0, 0);
    let s = BranchAndBound::new()
        .with_settings(settings)
        .solve(&m, &Options::default())?;
    assert_eq!(s.status, Status::Optimal);
    assert!((s.objective - 1.3).abs() < 1e-6, "{}", s.objective);
    assert!((s.value(x) - 1.0).abs() < 1e-9);
    assert_eq!(s.stats.nodes, 2, "root and the up child only");
    assert_eq!(s.stats.relaxations, 3, "root, down probe, up probe");
    assert!(m.check(&s, 1e-6).is_empty());
    Ok(())
}

/// `within`: the reuse test of a probe point against a propagated box.
#[test]
fn a_probe_point_is_reused_only_inside_the_box() {
    use super::search::within;
    assert!(within(&[0.0, 1.0], &[0.0, 0.0], &[1.0, 1.0]));
    assert!(within(&[1.0 + 1e-12], &[0.0], &[1.0]));
    assert!(!within(&[0.5], &[0.6], &[1.0]));
    assert!(!within(&[0.5, 0.5], &[0.0], &[1.0]));
}

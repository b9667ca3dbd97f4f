//! Outer-approximation tests: small MIQPs and MISOCPs against brute-force enumeration of the
//! integers (each leaf solved by Clarabel), infeasible models, maximisation, MILP against HiGHS,
//! limits, and `Model::check` on every answer.

use super::*;
use crate::clarabel_backend::Clarabel;
use crate::highs::Highs;
use modeling::{square, Activation, Cone, LinExpr, Model, ObjectiveSense, Status, Var};

/// Deterministic SplitMix64.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// A coefficient rounded to 0.5 steps in [lo, hi].
    fn coef(&mut self, lo: f64, hi: f64) -> f64 {
        (self.range(lo, hi) * 2.0).round() / 2.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// The optimum over all integer assignments (each leaf a continuous solve on Clarabel), in the
/// model's sense; `None` when every leaf is infeasible.
fn brute_force(m: &Model) -> Option<f64> {
    let ints: Vec<Var> = m
        .vars()
        .filter(|&v| m.var_data(v).is_some_and(|d| d.kind.is_integral()))
        .collect();
    let ranges: Vec<(i64, i64)> = ints
        .iter()
        .map(|&v| {
            let (l, h) = m.bounds(v);
            (l as i64, h as i64)
        })
        .collect();
    let maximise = m.objective().sense == ObjectiveSense::Maximize;
    let opts = Options::default().relax_integrality(true);
    let mut best: Option<f64> = None;
    let mut vals: Vec<i64> = ranges.iter().map(|r| r.0).collect();
    loop {
        let mut leaf = m.clone();
        for (k, &v) in ints.iter().enumerate() {
            leaf.set_bounds(v, vals[k] as f64, vals[k] as f64).unwrap();
        }
        let s = Clarabel::new()
            .tolerance(1e-10)
            .solve(&leaf, &opts)
            .unwrap();
        if s.status == Status::Optimal || s.status == Status::AlmostOptimal {
            let o = s.objective;
            best = Some(match best {
                None => o,
                Some(b) if maximise => b.max(o),
                Some(b) => b.min(o),
            });
        }
        // Next assignment.
        let mut k = 0;
        loop {
            if k == ints.len() {
                return best;
            }
            if vals[k] < ranges[k].1 {
                vals[k] += 1;
                break;
            }
            vals[k] = ranges[k].0;
            k += 1;
        }
    }
}

fn solve(m: &Model) -> Solution {
    OuterApproximation::default()
        .solve(m, &Options::default())
        .unwrap()
}

/// Asserts an OA answer matches the brute-force optimum within the gap, passes `Model::check`,
/// and that its bound is valid.
fn agree(m: &Model, s: &Solution, expect: Option<f64>) {
    match expect {
        None => assert_eq!(s.status, Status::Infeasible, "{}: {s:?}", m.name()),
        Some(opt) => {
            assert_eq!(s.status, Status::Optimal, "{}: {s:?}", m.name());
            let v = m.check(s, 1e-6);
            assert!(v.is_empty(), "{}: violations {v:?}", m.name());
            let scale = opt.abs().max(1.0);
            let maximise = m.objective().sense == ObjectiveSense::Maximize;
            let sign = if maximise { -1.0 } else { 1.0 };
            // Not better than the optimum, and within the gap of it.
            let excess = sign * (s.objective - opt);
            assert!(
                excess >= -1e-6 * scale,
                "{}: {} beats {opt}",
                m.name(),
                s.objective
            );
            assert!(
                excess <= 1.01e-4 * scale + 1e-6,
                "{}: {} vs {opt}",
                m.name(),
                s.objective
            );
            // The gap is closed.
            assert!(
                (s.objective - s.best_bound).abs() <= 1.01e-4 * scale + 1e-6,
                "{}: objective {} bound {}",
                m.name(),
                s.objective,
                s.best_bound
            );
            // The bound is valid.
            assert!(
                sign * (s.best_bound - opt) <= 1e-6 * scale,
                "{}: bound {} vs {opt}",
                m.name(),
                s.best_bound
            );
        }
    }
}

/// A random MIQP: continuous x ∈ [−5, 5], binaries z, a sum of squares of affine forms in x and
/// z, implications z ⇒ a·x ≤ r, and Σz ≥ 1.
fn random_miqp(seed: u64, nb: usize, nc: usize) -> Model {
    let mut r = Rng(seed);
    let mut m = Model::new(format!("miqp{seed}"));
    let x: Vec<Var> = (0..nc)
        .map(|i| m.continuous(format!("x{i}"), -5.0, 5.0).unwrap())
        .collect();
    let z = m.binary_vec("z", nb).unwrap();
    let mut obj = modeling::QuadExpr::new();
    for _ in 0..nc + 1 {
        let mut e = LinExpr::constant(r.coef(-3.0, 3.0));
        for &v in &x {
            if r.unit() < 0.7 {
                e.add_term(v, r.coef(-2.0, 2.0));
            }
        }
        for &v in &z {
            if r.unit() < 0.4 {
                e.add_term(v, r.coef(-3.0, 3.0));
            }
        }
        obj += square(e);
    }
    for &v in &z {
        obj += r.coef(-1.0, 1.0) * v;
    }
    m.minimize(obj).unwrap();
    m.add_constraint("pick", modeling::sum(z.iter().copied()).geq(1.0))
        .unwrap();
    for (j, &zj) in z.iter().enumerate() {
        let mut e = LinExpr::new();
        for &v in &x {
            if r.unit() < 0.6 {
                e.add_term(v, r.coef(-2.0, 2.0));
            }
        }
        if e.is_empty() {
            e.add_term(x[r.below(nc)], 1.0);
        }
        m.add_implication(
            format!("imp{j}"),
            zj,
            Activation::OnOne,
            e.leq(r.coef(-2.0, 3.0)),
        )
        .unwrap();
    }
    m
}

/// A random MISOCP: x ∈ [−4, 4], t ≥ 0, cones ‖A x + B z + b‖ ≤ t_k, implications on x.
fn random_misocp(seed: u64, nb: usize, nc: usize) -> Model {
    let mut r = Rng(seed);
    let mut m = Model::new(format!("misocp{seed}"));
    let x: Vec<Var> = (0..nc)
        .map(|i| m.continuous(format!("x{i}"), -4.0, 4.0).unwrap())
        .collect();
    let z = m.binary_vec("z", nb).unwrap();
    let nk = 2;
    let t: Vec<Var> = (0..nk)
        .map(|k| m.continuous(format!("t{k}"), 0.0, f64::INFINITY).unwrap())
        .collect();
    for (k, &tk) in t.iter().enumerate() {
        let entries: Vec<LinExpr> = (0..2)
            .map(|_| {
                let mut e = LinExpr::constant(r.coef(-3.0, 3.0));
                for &v in &x {
                    if r.unit() < 0.7 {
                        e.add_term(v, r.coef(-2.0, 2.0));
                    }
                }
                for &v in &z {
                    if r.unit() < 0.4 {
                        e.add_term(v, r.coef(-2.0, 2.0));
                    }
                }
                e
            })
            .collect();
        m.add_cone(format!("cone{k}"), Cone::soc(tk, entries))
            .unwrap();
    }
    let mut obj = LinExpr::new();
    for &tk in &t {
        obj.add_term(tk, 1.0);
    }
    for &v in &z {
        obj.add_term(v, r.coef(-1.0, 1.5));
    }
    for &v in &x {
        obj.add_term(v, r.coef(-0.5, 0.5));
    }
    m.minimize(obj).unwrap();
    m.add_constraint(
        "pick",
        modeling::sum(z.iter().copied()).leq((nb / 2) as f64),
    )
    .unwrap();
    for (j, &zj) in z.iter().enumerate() {
        let v = x[r.below(nc)];
        let act = if r.unit() < 0.5 {
            Activation::OnOne
        } else {
            Activation::OnZero
        };
        let c = if r.unit() < 0.5 {
            LinExpr::from(v).geq(r.coef(-2.0, 2.0))
        } else {
            LinExpr::from(v).leq(r.coef(-2.0, 2.0))
        };
        m.add_implication(format!("imp{j}"), zj, act, c).unwrap();
    }
    m
}

#[test]
fn random_miqps_agree_with_enumeration() {
    let mut iters = 0;
    let mut cuts = 0;
    for seed in 0..30u64 {
        let nb = 3 + (seed % 5) as usize;
        let m = random_miqp(1000 + seed, nb, 2 + (seed % 3) as usize);
        let s = solve(&m);
        let bf = brute_force(&m);
        agree(&m, &s, bf);
        iters += s.stats.master_iterations;
        cuts += s.stats.cuts;
    }
    eprintln!("30 MIQPs: {iters} master iterations, {cuts} cuts");
}

#[test]
fn random_misocps_agree_with_enumeration() {
    let mut iters = 0;
    let mut cuts = 0;
    for seed in 0..20u64 {
        let nb = 3 + (seed % 4) as usize;
        let m = random_misocp(5000 + seed, nb, 2 + (seed % 2) as usize);
        let s = solve(&m);
        let bf = brute_force(&m);
        agree(&m, &s, bf);
        iters += s.stats.master_iterations;
        cuts += s.stats.cuts;
    }
    eprintln!("20 MISOCPs: {iters} master iterations, {cuts} cuts");
}

#[test]
fn general_integer_squares_are_exact() {
    // min (σ − 1.4)² + (τ + 0.6)² + (σ + τ − x)² + x, σ, τ ∈ {−3..3}, x ∈ [−2, 2] continuous.
    let mut m = Model::new("intsq");
    let s = m.integer("s", -3.0, 3.0).unwrap();
    let t = m.integer("t", -3.0, 3.0).unwrap();
    let x = m.continuous("x", -2.0, 2.0).unwrap();
    m.minimize(square(s - 1.4) + square(t + 0.6) + square(s + t - x) + x)
        .unwrap();
    m.add_constraint("c", (s + t).geq(0.5)).unwrap();
    let sol = solve(&m);
    agree(&m, &sol, brute_force(&m));
}

#[test]
fn maximisation_through_the_negated_objective() {
    // max −(x − 1.3)² − (y − z)² + 0.5 z with z binary, y ∈ [0, 3].
    let mut m = Model::new("max");
    let x = m.continuous("x", 0.0, 3.0).unwrap();
    let y = m.continuous("y", 0.0, 3.0).unwrap();
    let z = m.binary("z").unwrap();
    m.maximize(-1.0 * square(x - 1.3) - square(y - 2.0 * z) + 0.5 * z)
        .unwrap();
    m.add_constraint("xy", (x + y).leq(2.5)).unwrap();
    let s = solve(&m);
    let bf = brute_force(&m);
    agree(&m, &s, bf);
    assert!(s.best_bound >= s.objective - 1e-9);
}

#[test]
fn infeasible_only_through_the_cones() {
    // ‖x‖ ≤ 1 but z ⇒ x ≥ 2 and ¬z ⇒ x ≤ −2: every assignment is infeasible, the relaxation
    // (z = ½) is not, and no linear row shows it.
    let mut m = Model::new("coneinf");
    let x = m.continuous("x", -5.0, 5.0).unwrap();
    let t = m.continuous("t", 0.0, 1.0).unwrap();
    let z = m.binary("z").unwrap();
    m.add_cone("ball", Cone::soc(t, vec![LinExpr::from(x)]))
        .unwrap();
    m.add_implication("right", z, Activation::OnOne, LinExpr::from(x).geq(2.0))
        .unwrap();
    m.add_implication("left", z, Activation::OnZero, LinExpr::from(x).leq(-2.0))
        .unwrap();
    m.minimize(LinExpr::from(t)).unwrap();
    assert_eq!(brute_force(&m), None);
    let s = solve(&m);
    assert_eq!(s.status, Status::Infeasible, "{s:?}");
    assert!(!s.has_point());
}

#[test]
fn infeasible_linear_structure_is_found_by_presolve() {
    let mut m = Model::new("lininf");
    let x = m.continuous("x", 0.0, 2.0).unwrap();
    let z = m.binary_vec("z", 2).unwrap();
    m.add_constraint("one", (z[0] + z[1]).equals(1.0)).unwrap();
    m.add_implication("a", z[0], Activation::OnOne, LinExpr::from(x).geq(3.0))
        .unwrap();
    m.add_implication("b", z[1], Activation::OnOne, LinExpr::from(x).geq(2.5))
        .unwrap();
    m.minimize(square(x - 1.0)).unwrap();
    assert_eq!(brute_force(&m), None);
    let s = solve(&m);
    assert_eq!(s.status, Status::Infeasible);
}

#[test]
fn milp_is_one_master_solve_and_matches_highs() {
    let mut m = Model::new("milp");
    let x = m.integer("x", 0.0, 10.0).unwrap();
    let y = m.integer("y", 0.0, 10.0).unwrap();
    let w = m.continuous("w", 0.0, 4.5).unwrap();
    m.add_constraint("a", (6.0 * x + 4.0 * y + w).leq(24.0))
        .unwrap();
    m.add_constraint("b", (x + 2.0 * y).leq(6.0)).unwrap();
    m.maximize(5.0 * x + 4.0 * y + 0.5 * w).unwrap();
    let s = solve(&m);
    let h = Highs.solve(&m, &Options::default()).unwrap();
    assert_eq!(s.status, Status::Optimal);
    assert!(
        (s.objective - h.objective).abs() < 1e-6,
        "{} vs {}",
        s.objective,
        h.objective
    );
    assert_eq!(s.stats.master_iterations, 1);
    assert!(m.check(&s, 1e-6).is_empty());
}

#[test]
fn iteration_limit_returns_the_incumbent() {
    let m = random_miqp(77, 7, 3);
    let o = Options::default().iteration_limit(1);
    let s = OuterApproximation::default().solve(&m, &o).unwrap();
    let full = solve(&m);
    if full.stats.master_iterations > 1 {
        assert_eq!(s.status, Status::IterationLimit);
        assert_eq!(s.stats.master_iterations, 1);
        if s.has_point() {
            assert!(m.check(&s, 1e-6).is_empty());
            assert!(s.objective >= full.objective - 1e-6);
        }
    }
    assert!(s.best_bound.is_nan() || s.best_bound <= full.objective + 1e-6);
}

#[test]
fn presolve_off_gives_the_same_optimum_and_root_bounds_are_reported() {
    for seed in [3u64, 11, 19] {
        let m = random_miqp(2000 + seed, 5, 3);
        let on = solve(&m);
        let off = OuterApproximation::default()
            .presolve(crate::presolve::PresolveSettings::off())
            .solve(&m, &Options::default())
            .unwrap();
        assert_eq!(on.status, off.status);
        if on.status == Status::Optimal {
            assert!((on.objective - off.objective).abs() <= 2e-4 * on.objective.abs().max(1.0));
            let (r0, r1) = (
                on.stats.root_bound.unwrap(),
                on.stats.root_bound_presolved.unwrap(),
            );
            // Presolve only tightens: the presolved root bound is not weaker.
            assert!(r1 >= r0 - 1e-6 * r0.abs().max(1.0), "{r0} {r1}");
            assert!(r1 <= on.objective + 1e-6 * on.objective.abs().max(1.0));
        }
    }
}

#[test]
fn continuous_models_are_solved_directly() {
    let mut m = Model::new("qp");
    let x = m.continuous("x", -1.0, 1.0).unwrap();
    m.minimize(square(x - 0.25)).unwrap();
    let s = solve(&m);
    assert_eq!(s.status, Status::Optimal);
    assert!((s.value(x) - 0.25).abs() < 1e-6);
    assert_eq!(s.backend, NAME);
}

#[test]
fn unbounded_objective_is_reported() {
    // min −x − z with x ≥ 0 unbounded above.
    let mut m = Model::new("unb");
    let x = m.continuous("x", 0.0, f64::INFINITY).unwrap();
    let z = m.binary("z").unwrap();
    m.add_constraint("c", (LinExpr::from(x) - 3.0 * z).geq(-1.0))
        .unwrap();
    m.minimize(-1.0 * x - z + square(z - 0.5)).unwrap();
    let s = solve(&m);
    assert!(
        matches!(s.status, Status::Unbounded | Status::InfeasibleOrUnbounded),
        "{s:?}"
    );
}

#[test]
fn relaxation_at_the_cone_tip_still_gives_a_bounded_master() {
    // min t − 0.1 z with ‖(x − z, y)‖ ≤ t: the relaxation optimum is at the tip (e = 0).
    let mut m = Model::new("tip");
    let x = m.continuous("x", -2.0, 2.0).unwrap();
    let y = m.continuous("y", -2.0, 2.0).unwrap();
    let t = m.continuous("t", 0.0, f64::INFINITY).unwrap();
    let z = m.binary("z").unwrap();
    m.add_cone("c", Cone::soc(t, vec![x - z, LinExpr::from(y)]))
        .unwrap();
    m.add_constraint("xy", (x + y).geq(1.5)).unwrap();
    m.minimize(t - 0.1 * z).unwrap();
    let s = solve(&m);
    agree(&m, &s, brute_force(&m));
}

#[test]
fn larger_miqps_with_ten_binaries() {
    for seed in 0..4u64 {
        let m = random_miqp(9000 + seed, 10, 4);
        let s = solve(&m);
        agree(&m, &s, brute_force(&m));
    }
}

#[test]
fn time_limit_zero_returns_without_panicking() {
    let m = random_miqp(4242, 6, 3);
    let s = OuterApproximation::default()
        .solve(&m, &Options::default().time_limit(0.0))
        .unwrap();
    assert!(
        matches!(s.status, Status::TimeLimit | Status::Optimal),
        "{s:?}"
    );
    if s.has_point() {
        assert!(m.check(&s, 1e-6).is_empty());
    }
}

/// Stepping-stone boxes `(x_lo, x_hi, y_lo, y_hi)` with gaps between them.
const REGIONS: [(f64, f64, f64, f64); 5] = [
    (-1.0, 0.5, -1.0, 1.0),
    (1.0, 1.8, 1.2, 2.5),
    (1.2, 2.0, -1.8, -0.8),
    (2.6, 3.4, 0.2, 1.8),
    (3.8, 5.0, -0.5, 1.0),
];

/// A footstep-like region assignment: steps p_k ∈ [−1, 5]², one region per step (binaries,
/// `Σ_r H[k,r] = 1`, `H[k,r] ⇒ p_k ∈ box_r`), reach `‖p_k − p_{k−1}‖ ≤ 1.6` as a cone when
/// `conic`, objective `Σ‖p_k − p_{k−1}‖² + 3‖p_K − goal‖²`.
fn footsteps(k_steps: usize, conic: bool) -> Model {
    let regions = REGIONS;
    let goal = (4.5, 0.5);
    let mut m = Model::new(format!("steps{k_steps}{}", if conic { "c" } else { "q" }));
    let mut px = vec![];
    let mut py = vec![];
    let x0 = m.continuous("p[0].x", 0.0, 0.0).unwrap();
    let y0 = m.continuous("p[0].y", 0.0, 0.0).unwrap();
    px.push(x0);
    py.push(y0);
    let mut obj = modeling::QuadExpr::new();
    for k in 1..=k_steps {
        let x = m.continuous(format!("p[{k}].x"), -1.0, 5.0).unwrap();
        let y = m.continuous(format!("p[{k}].y"), -1.0, 5.0).unwrap();
        let h = m.binary_vec(&format!("H[{k}]"), regions.len()).unwrap();
        m.add_constraint(
            format!("one[{k}]"),
            modeling::sum(h.iter().copied()).equals(1.0),
        )
        .unwrap();
        for (r, &(xl, xh, yl, yh)) in regions.iter().enumerate() {
            let c = [
                LinExpr::from(x).leq(xh),
                LinExpr::from(x).geq(xl),
                LinExpr::from(y).leq(yh),
                LinExpr::from(y).geq(yl),
            ];
            for (s, c) in c.into_iter().enumerate() {
                m.add_implication(format!("in[{k},{r},{s}]"), h[r], Activation::OnOne, c)
                    .unwrap();
            }
        }
        let (dx, dy) = (x - px[k - 1], y - py[k - 1]);
        if conic {
            m.add_cone(
                format!("reach[{k}]"),
                Cone::soc(1.6, vec![dx.clone(), dy.clone()]),
            )
            .unwrap();
        } else {
            m.add_constraint(format!("reachx[{k}]"), dx.clone().in_range(-1.2, 1.2))
                .unwrap();
            m.add_constraint(format!("reachy[{k}]"), dy.clone().in_range(-1.2, 1.2))
                .unwrap();
        }
        obj += square(dx) + square(dy);
        px.push(x);
        py.push(y);
    }
    obj += 3.0 * square(px[k_steps] - goal.0) + 3.0 * square(py[k_steps] - goal.1);
    m.minimize(obj).unwrap();
    m
}

/// Enumerates the region of every step (`regions^steps` leaves on Clarabel).
fn brute_force_steps(m: &Model, k_steps: usize) -> Option<f64> {
    let nr = REGIONS.len();
    let opts = Options::default().relax_integrality(true);
    let mut best: Option<f64> = None;
    for code in 0..nr.pow(k_steps as u32) {
        let mut leaf = m.clone();
        let mut c = code;
        for k in 1..=k_steps {
            let pick = c % nr;
            c /= nr;
            for r in 0..nr {
                let v = m.var_by_name(&format!("H[{k}][{r}]")).unwrap();
                let b = if r == pick { 1.0 } else { 0.0 };
                leaf.set_bounds(v, b, b).unwrap();
            }
        }
        let s = Clarabel::new()
            .tolerance(1e-10)
            .solve(&leaf, &opts)
            .unwrap();
        if matches!(s.status, Status::Optimal | Status::AlmostOptimal) {
            best = Some(best.map_or(s.objective, |b: f64| b.min(s.objective)));
        }
    }
    best
}

#[test]
fn footstep_region_assignment_agrees_with_enumeration() {
    for conic in [false, true] {
        let m = footsteps(4, conic);
        let s = solve(&m);
        let bf = brute_force_steps(&m, 4);
        agree(&m, &s, bf);
        eprintln!(
            "{}: obj {:.6} it {} cuts {} nodes {} relax {} root {:?} → {:?} {:.3}s",
            m.name(),
            s.objective,
            s.stats.master_iterations,
            s.stats.cuts,
            s.stats.nodes,
            s.stats.relaxations,
            s.stats.root_bound,
            s.stats.root_bound_presolved,
            s.stats.seconds
        );
    }
}

#[test]
fn a_square_of_a_fixed_binary_still_counts_in_the_bound() {
    // Presolve fixes z = 1 (from the row 1.3 z ≥ 1.3), so z² is a square of a fixed column: its
    // epigraph must still be bounded by the value 1·w, or the master bound stalls below the
    // optimum (a regression: the loop used to run into the iteration limit here).
    let mut m = Model::new("fixedsq");
    let x = m.continuous("x", -1.5, 2.1).unwrap();
    let z = m.binary("z").unwrap();
    let w = m.binary("w").unwrap();
    m.add_constraint("fix", (1.3 * z).geq(1.3)).unwrap();
    m.add_implication("imp", w, Activation::OnOne, LinExpr::from(x).geq(1.0))
        .unwrap();
    m.minimize(
        2.56 * square(LinExpr::from(z)) + square(x - 0.3) + 1.81 * square(LinExpr::from(w))
            - 2.0 * w,
    )
    .unwrap();
    let s = solve(&m);
    agree(&m, &s, brute_force(&m));
    assert!(s.stats.master_iterations <= 5, "{:?}", s.stats);
}

#[test]
fn invalid_settings_are_refused_naming_the_field() {
    let mut m = Model::new("v");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    m.minimize(LinExpr::from(x)).unwrap();
    let oa = OuterApproximation::with_settings(OaSettings {
        subproblem_tol: 0.5,
        ..OaSettings::default()
    });
    let e = oa.solve(&m, &Options::default()).unwrap_err().to_string();
    assert!(
        e.contains("OaSettings") && e.contains("`subproblem_tol`"),
        "{e}"
    );
    let c = Clarabel {
        max_iter: 0,
        ..Clarabel::default()
    };
    let e = c.solve(&m, &Options::default()).unwrap_err().to_string();
    assert!(e.contains("Clarabel") && e.contains("`max_iter`"), "{e}");
}

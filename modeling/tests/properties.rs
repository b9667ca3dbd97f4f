//! Property tests (proptest, fixed seed, 256 cases each) of the reformulations and formats:
//!
//! - (a) big-M rows of an implication accept `(x, z)`, `z ∈ {0, 1}`, exactly when the implication
//!   holds;
//! - (b) segment selection (both formulations) reproduces the piecewise-linear function, and
//!   rejects every `y ≠ f(x)` for every choice of selector;
//! - (c) MPS written and read back gives the same matrices, bounds, integrality and names;
//! - (d) the same model built with its terms in any order dumps byte-identically.
#![allow(clippy::type_complexity)]

use modeling::format::lp::write_lp;
use modeling::format::mps::{read_mps, write_mps};
use modeling::{
    lower, square, Activation, ConstraintKind, LinExpr, MilpForm, Model, QuadExpr, Row, Segment,
    SegmentFormulation, SegmentSelection, Var, VarKind,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, RngAlgorithm, RngSeed};

const INF: f64 = f64::INFINITY;

/// Deterministic: fixed seed and algorithm, 256 cases, no persistence files.
fn config() -> Config {
    Config {
        cases: 256,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(0x5354_5249_4445_5221),
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        max_shrink_iters: 2048,
        ..Config::default()
    }
}

/// How far `row` is violated at `x` (0 when satisfied).
fn row_violation(r: &Row, x: &[f64]) -> f64 {
    let v: f64 = r.coeffs.iter().map(|&(j, a)| a * x[j]).sum();
    (r.lo - v).max(v - r.hi).max(0.0)
}

/// A row's magnitude, for scaling tolerances.
fn row_scale(r: &Row, x: &[f64]) -> f64 {
    let terms: f64 = r.coeffs.iter().map(|&(j, a)| (a * x[j]).abs()).sum();
    let side = |v: f64| if v.is_finite() { v.abs() } else { 0.0 };
    1.0 + terms + side(r.lo).max(side(r.hi))
}

/// Maps `u ∈ [0, 1]` into the finite part of `[lo, hi]` (a window of width 20 beyond a finite end).
fn in_box(lo: f64, hi: f64, u: f64) -> f64 {
    let (l, h) = match (lo.is_finite(), hi.is_finite()) {
        (true, true) => (lo, hi),
        (true, false) => (lo, lo + 20.0),
        (false, true) => (hi - 20.0, hi),
        (false, false) => (-20.0, 20.0),
    };
    (l + u * (h - l)).clamp(l, h)
}

fn coef() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        1 => Just(1.0),
        1 => Just(-1.0),
        6 => -5.0f64..5.0,
    ]
}

// ============================================================================ (a) implications

#[derive(Clone, Debug)]
struct ImpCase {
    /// Per variable: coefficient, lower end, width, drop the lower end, drop the upper end.
    vars: Vec<(f64, f64, f64, bool, bool)>,
    /// 0: ≤, 1: ≥, 2: =, 3: range.
    sense: u8,
    on_zero: bool,
    /// Right-hand side offset from `a·p₀` (0 puts `p₀` on the boundary).
    rhs_offset: f64,
    on_boundary: bool,
    range_width: f64,
    /// Points in the unit cube, mapped into the box.
    points: Vec<Vec<f64>>,
}

fn imp_case() -> impl Strategy<Value = ImpCase> {
    (
        prop::collection::vec(
            (
                coef(),
                -10.0f64..5.0,
                prop_oneof![1 => Just(0.0), 5 => 0.0f64..10.0],
                any::<bool>(),
                any::<bool>(),
            ),
            1..=4,
        ),
        0u8..4,
        any::<bool>(),
        -15.0f64..15.0,
        any::<bool>(),
        0.0f64..4.0,
        prop::collection::vec(prop::collection::vec(0.0f64..=1.0, 4), 6),
    )
        .prop_map(
            |(vars, sense, on_zero, rhs_offset, on_boundary, range_width, points)| ImpCase {
                vars,
                sense,
                on_zero,
                rhs_offset,
                on_boundary,
                range_width,
                points,
            },
        )
}

/// Builds the one-implication model of a case: variables `x[i]`, indicator `z` last.
/// Only the side of each bound that the big-M derivation needs is kept finite.
fn imp_model(c: &ImpCase) -> (Model, Vec<Vec<f64>>) {
    let mut m = Model::new("imp");
    let mut xs = Vec::new();
    let mut bounds = Vec::new();
    for (i, &(a, lo, width, drop_lo, drop_hi)) in c.vars.iter().enumerate() {
        // Which ends of x_i the derivation needs: max(a·x) for ≤, min(a·x) for ≥, both otherwise.
        let need_max = c.sense != 1;
        let need_min = c.sense != 0;
        let need_hi = (a > 0.0 && need_max) || (a < 0.0 && need_min);
        let need_lo = (a > 0.0 && need_min) || (a < 0.0 && need_max);
        let l = if drop_lo && !need_lo { -INF } else { lo };
        let h = if drop_hi && !need_hi { INF } else { lo + width };
        xs.push(m.continuous(format!("x[{i}]"), l, h).unwrap());
        bounds.push((l, h));
    }
    let z = m.binary("z").unwrap();
    let points: Vec<Vec<f64>> = c
        .points
        .iter()
        .map(|u| {
            bounds
                .iter()
                .zip(u)
                .map(|(&(l, h), &t)| in_box(l, h, t))
                .collect()
        })
        .collect();
    let expr = LinExpr::from_terms(xs.iter().zip(&c.vars).map(|(&v, t)| (v, t.0)));
    let at_p0 = expr.eval(&points[0]);
    let b = if c.on_boundary {
        at_p0
    } else {
        at_p0 + c.rhs_offset
    };
    let con = match c.sense {
        0 => expr.leq(b),
        1 => expr.geq(b),
        2 => expr.equals(b),
        _ => expr.in_range(b, b + c.range_width),
    };
    let act = if c.on_zero {
        Activation::OnZero
    } else {
        Activation::OnOne
    };
    m.add_implication("imp", z, act, con).unwrap();
    (m, points)
}

proptest! {
    #![proptest_config(config())]

    /// (a) For points in the box and z ∈ {0, 1}: the big-M rows hold ⇔ the implication holds.
    #[test]
    fn big_m_rows_accept_exactly_the_implication(c in imp_case()) {
        let (m, points) = imp_model(&c);
        let lowered = lower(&m).unwrap();
        let rows: Vec<&Row> = lowered.rows.iter().filter(|r| r.origin.source == "imp").collect();
        let expect_rows = match c.sense { 0 | 1 => 1, _ => 2 };
        prop_assert_eq!(rows.len(), expect_rows);
        let ConstraintKind::Implication(imp) = &m.constraint_by_name("imp").unwrap().kind else {
            panic!("not an implication");
        };
        let big_m = imp.big_m(&m, "imp").unwrap();
        for r in &rows {
            // The recorded M is the derived one, and it is finite and non-negative.
            let mu = r.origin.big_m.expect("big-M rows record their M");
            prop_assert!(mu.is_finite() && mu >= 0.0);
            let want = if r.origin.role == "bigM-upper" { big_m.upper } else { big_m.lower };
            prop_assert_eq!(Some(mu), want);
        }
        for p in &points {
            for z in [0.0, 1.0] {
                let mut x = p.clone();
                x.push(z);
                let holds = imp.violation(&x);
                let worst = rows
                    .iter()
                    .map(|r| row_violation(r, &x) / row_scale(r, &x))
                    .fold(0.0, f64::max);
                let scale = 1.0 + rows.iter().map(|r| row_scale(r, &x)).fold(0.0, f64::max);
                if holds <= 1e-12 * scale {
                    prop_assert!(worst <= 1e-12,
                        "implication holds at {:?} but a big-M row is violated by {:e}\n{}", x, worst, m.dump());
                } else if holds > 1e-9 * scale {
                    prop_assert!(worst > 0.0,
                        "implication violated by {:e} at {:?} but every big-M row holds\n{}", holds, x, m.dump());
                    // The violated row is violated by the same amount (the M term vanishes).
                    let raw = rows.iter().map(|r| row_violation(r, &x)).fold(0.0, f64::max);
                    prop_assert!((raw - holds).abs() <= 1e-9 * scale, "{} vs {}", raw, holds);
                }
                // Inactive indicator: the rows never cut a point of the box.
                let active = (z == 1.0) != c.on_zero;
                if !active {
                    prop_assert!(worst <= 1e-12, "inactive rows cut {:?}\n{}", x, m.dump());
                }
            }
        }
    }
}

// ============================================================================ (b) segments

#[derive(Clone, Debug)]
struct PlCase {
    start: f64,
    gaps: Vec<f64>,
    values: Vec<f64>,
    /// 0: x, y free; 1: x, y with wide bounds; 2: x bounded exactly by the domain.
    bounds: u8,
    /// Where to evaluate: `t ∈ [0, 1]` across the domain, or a breakpoint index.
    t: f64,
    at_breakpoint: Option<usize>,
    delta: f64,
}

fn pl_case() -> impl Strategy<Value = PlCase> {
    (1usize..=5)
        .prop_flat_map(|k| {
            (
                -10.0f64..0.0,
                prop::collection::vec(0.1f64..3.0, k),
                prop::collection::vec(-10.0f64..10.0, k + 1),
                0u8..3,
                0.0f64..=1.0,
                prop::option::weighted(0.25, 0..=k),
                prop_oneof![-5.0f64..-1e-5, 1e-5f64..5.0],
            )
        })
        .prop_map(
            |(start, gaps, values, bounds, t, at_breakpoint, delta)| PlCase {
                start,
                gaps,
                values,
                bounds,
                t,
                at_breakpoint,
                delta,
            },
        )
}

impl PlCase {
    fn breakpoints(&self) -> Vec<f64> {
        let mut b = vec![self.start];
        for g in &self.gaps {
            let last = *b.last().unwrap();
            b.push(last + g);
        }
        b
    }
    /// Contiguous segments (shared ends are the same f64) of the continuous interpolant.
    fn segments(&self) -> Vec<Segment> {
        let b = self.breakpoints();
        (0..self.gaps.len())
            .map(|k| {
                let slope = (self.values[k + 1] - self.values[k]) / (b[k + 1] - b[k]);
                Segment::new(b[k], b[k + 1], slope, self.values[k] - slope * b[k])
            })
            .collect()
    }
    fn x(&self) -> f64 {
        let b = self.breakpoints();
        match self.at_breakpoint {
            Some(i) => b[i],
            None => b[0] + self.t * (b[b.len() - 1] - b[0]),
        }
        .clamp(b[0], b[b.len() - 1])
    }
}

fn pl_model(c: &PlCase, f: SegmentFormulation) -> (Model, Var, Var, SegmentSelection) {
    let b = c.breakpoints();
    let (first, last) = (b[0], b[b.len() - 1]);
    let mut m = Model::new("pl");
    let (x, y) = match c.bounds {
        0 => (
            m.continuous("x", -INF, INF).unwrap(),
            m.continuous("y", -INF, INF).unwrap(),
        ),
        1 => (
            m.continuous("x", first - 5.0, last + 5.0).unwrap(),
            m.continuous("y", -50.0, 50.0).unwrap(),
        ),
        _ => (
            m.continuous("x", first, last).unwrap(),
            m.continuous("y", -10.0, 10.0).unwrap(),
        ),
    };
    let sel = m
        .add_segment_selection("f", x, y, &c.segments(), f)
        .unwrap();
    (m, x, y, sel)
}

/// Worst violation of the lowered rows and of the column bounds at `v`.
fn worst_violation(m: &Model, v: &[f64]) -> f64 {
    let l = lower(m).unwrap();
    let rows = l
        .rows
        .iter()
        .map(|r| row_violation(r, v))
        .fold(0.0, f64::max);
    let cols = l
        .columns
        .iter()
        .zip(v)
        .map(|(c, &x)| (c.lo - x).max(x - c.hi).max(0.0))
        .fold(0.0, f64::max);
    rows.max(cols)
}

/// The point with `x`, `y`, selector `k` set, and (convex combination) the weights that
/// `Σw = 1`, `x = Σ wᵢbᵢ` and the adjacency rows force for that selector.
fn point(m: &Model, sel: &SegmentSelection, b: &[f64], x: f64, y: f64, k: usize) -> Vec<f64> {
    let mut v = vec![0.0; m.num_vars()];
    v[sel.x.index()] = x;
    v[sel.y.index()] = y;
    v[sel.selectors[k].index()] = 1.0;
    if !sel.weights.is_empty() {
        let wk = (b[k + 1] - x) / (b[k + 1] - b[k]);
        v[sel.weights[k].index()] = wk;
        v[sel.weights[k + 1].index()] = 1.0 - wk;
    }
    v
}

fn segment_property(c: &PlCase, f: SegmentFormulation) -> Result<(), TestCaseError> {
    let (m, _x, _y, sel) = pl_model(c, f);
    let b = c.breakpoints();
    let segs = c.segments();
    let x = c.x();
    let k = (0..segs.len()).find(|&k| x <= b[k + 1]).unwrap();
    let fx = segs[k].value(x);
    // The right selector (and weights) satisfies every row with y = f(x).
    let good = point(&m, &sel, &b, x, fx, k);
    let w = worst_violation(&m, &good);
    prop_assert!(
        w <= 1e-9,
        "y = f(x) at x = {x} (segment {k}) violates the rows by {w:e}\n{}",
        m.dump()
    );
    prop_assert!(
        m.check_point(&good, 1e-9).is_empty(),
        "{:?}",
        m.check_point(&good, 1e-9)
    );
    // At a breakpoint both neighbouring selectors work.
    if let Some(i) = c.at_breakpoint {
        for kk in [i.wrapping_sub(1), i] {
            if kk < segs.len() {
                let p = point(&m, &sel, &b, x, fx, kk);
                prop_assert!(
                    worst_violation(&m, &p) <= 1e-9,
                    "breakpoint {i}, selector {kk}"
                );
            }
        }
    }
    // y off f(x): every selector violates something, by a margin.
    let bad_y = fx + c.delta;
    for kk in 0..segs.len() {
        let p = point(&m, &sel, &b, x, bad_y, kk);
        let w = worst_violation(&m, &p);
        prop_assert!(
            w > 1e-9,
            "y = f(x) + {:e} at x = {x} accepted with selector {kk}\n{}",
            c.delta,
            m.dump()
        );
    }
    let bad = point(&m, &sel, &b, x, bad_y, k);
    let v = m.check_point(&bad, 1e-9);
    prop_assert!(
        v.iter().any(|v| v.kind == "segment" && v.name == "f"),
        "{v:?}"
    );
    // x outside the domain: rejected whatever the selector.
    let outside = b[b.len() - 1] + 0.5 + c.t;
    for kk in 0..segs.len() {
        let p = point(
            &m,
            &sel,
            &b,
            outside,
            segs[segs.len() - 1].value(outside),
            kk,
        );
        prop_assert!(
            worst_violation(&m, &p) > 1e-9,
            "x = {outside} outside the domain accepted"
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    /// (b) Big-M segment selection reproduces the PL function.
    #[test]
    fn segment_big_m_reproduces_the_function(c in pl_case()) {
        segment_property(&c, SegmentFormulation::BigM)?;
    }

    /// (b) The convex-combination formulation reproduces the PL function.
    #[test]
    fn segment_convex_combination_reproduces_the_function(c in pl_case()) {
        segment_property(&c, SegmentFormulation::ConvexCombination)?;
    }
}

// ============================================================================ (c) MPS round trip

#[derive(Clone, Debug)]
struct VarSpec {
    kind: u8,
    lo: Option<f64>,
    width: Option<f64>,
    name_style: u8,
}

#[derive(Clone, Debug)]
struct RowSpec {
    coefs: Vec<Option<f64>>,
    /// 0 ≤, 1 ≥, 2 =, 3 range, 4 free.
    sense: u8,
    rhs: f64,
    width: f64,
}

#[derive(Clone, Debug)]
struct ModelSpec {
    vars: Vec<VarSpec>,
    rows: Vec<RowSpec>,
    /// Implication with explicit M on the first binary, if any.
    implication: Option<(Vec<Option<f64>>, f64, f64, bool)>,
    obj: Vec<Option<f64>>,
    squares: Vec<(f64, Vec<Option<f64>>)>,
    offset: f64,
    maximize: bool,
}

/// Coefficients across many magnitudes (scientific notation in the files included).
fn wide_coef() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -10.0f64..10.0,
        1 => Just(1.0),
        1 => Just(-1.0),
        1 => (-10.0f64..10.0, -9i32..=16).prop_map(|(m, e)| m * 10f64.powi(e)),
    ]
    .prop_filter("non-zero", |v| *v != 0.0)
}

fn sparse(n: usize) -> impl Strategy<Value = Vec<Option<f64>>> {
    prop::collection::vec(prop::option::weighted(0.6, wide_coef()), n)
}

fn model_spec() -> impl Strategy<Value = ModelSpec> {
    (1usize..=6).prop_flat_map(|n| {
        let var = (
            0u8..3,
            prop::option::weighted(0.8, -10.0f64..10.0),
            prop::option::weighted(0.8, prop_oneof![1 => Just(0.0), 5 => 0.0f64..20.0]),
            0u8..3,
        )
            .prop_map(|(kind, lo, width, name_style)| VarSpec {
                kind,
                lo,
                width,
                name_style,
            });
        let row = (sparse(n), 0u8..5, -100.0f64..100.0, 0.0f64..50.0).prop_map(
            |(coefs, sense, rhs, width)| RowSpec {
                coefs,
                sense,
                rhs,
                width,
            },
        );
        let small = prop::collection::vec(prop::option::weighted(0.6, -3.0f64..3.0), n);
        (
            prop::collection::vec(var, n),
            prop::collection::vec(row, 0..=5),
            prop::option::of((sparse(n), -10.0f64..10.0, 0.0f64..100.0, any::<bool>())),
            sparse(n),
            prop::collection::vec((0.0f64..4.0, small), 0..=2),
            prop_oneof![Just(0.0), -50.0f64..50.0],
            any::<bool>(),
        )
            .prop_map(
                |(vars, rows, implication, obj, squares, offset, maximize)| ModelSpec {
                    vars,
                    rows,
                    implication,
                    obj,
                    squares,
                    offset,
                    maximize,
                },
            )
    })
}

fn lin(vars: &[Var], coefs: &[Option<f64>]) -> LinExpr {
    LinExpr::from_terms(
        vars.iter()
            .zip(coefs)
            .filter_map(|(&v, c)| c.map(|c| (v, c))),
    )
}

fn build_spec(s: &ModelSpec) -> Model {
    let mut m = Model::new("roundtrip");
    let mut vars = Vec::new();
    for (i, v) in s.vars.iter().enumerate() {
        let name = match v.name_style {
            0 => format!("x[{i}]"),
            1 => format!("f[{i}].x"),
            _ => format!("T[{i},2]"),
        };
        let lo = v.lo.unwrap_or(-INF);
        let hi = match (v.lo, v.width) {
            (Some(l), Some(w)) => l + w,
            (None, Some(w)) => w - 5.0,
            (_, None) => INF,
        };
        let var = match v.kind {
            0 => m.continuous(name, lo, hi),
            // Integers: widen so that the rounded bounds are never empty.
            1 => m.integer(name, lo.floor(), hi.ceil()),
            _ => m.add_var(
                name,
                VarKind::Binary,
                if v.width == Some(0.0) { 1.0 } else { 0.0 },
                1.0,
            ),
        }
        .unwrap();
        vars.push(var);
    }
    for (r, row) in s.rows.iter().enumerate() {
        let e = lin(&vars, &row.coefs);
        let c = match row.sense {
            0 => e.leq(row.rhs),
            1 => e.geq(row.rhs),
            2 => e.equals(row.rhs),
            3 => e.in_range(row.rhs, row.rhs + row.width),
            _ => e.in_range(-INF, INF),
        };
        m.add_constraint(format!("r[{r}]"), c).unwrap();
    }
    if let Some((coefs, rhs, big_m, on_zero)) = &s.implication {
        if let Some(&z) = vars
            .iter()
            .find(|&&v| m.var_data(v).unwrap().kind == VarKind::Binary)
        {
            let act = if *on_zero {
                Activation::OnZero
            } else {
                Activation::OnOne
            };
            m.add_implication_with_m("imp", z, act, lin(&vars, coefs).equals(*rhs), Some(*big_m))
                .unwrap();
        }
    }
    let mut obj = QuadExpr::from(lin(&vars, &s.obj) + s.offset);
    for (w, coefs) in &s.squares {
        let sign = if s.maximize { -1.0 } else { 1.0 };
        obj += square(lin(&vars, coefs)) * (sign * w);
    }
    if s.maximize {
        m.maximize(obj).unwrap();
    } else {
        m.minimize(obj).unwrap();
    }
    m
}

proptest! {
    #![proptest_config(config())]

    /// (c) write_mps → read_mps gives back the same form.
    #[test]
    fn mps_round_trip(s in model_spec()) {
        let m = build_spec(&s);
        let a = MilpForm::from_model(&m).unwrap();
        let text = write_mps(&a);
        let b = read_mps(&text).unwrap();
        prop_assert_eq!(&b.name, &a.name);
        prop_assert_eq!(&b.col_names, &a.col_names, "{}", text);
        prop_assert_eq!(&b.row_names, &a.row_names, "{}", text);
        prop_assert_eq!(&b.c, &a.c, "{}", text);
        prop_assert_eq!(&b.q, &a.q, "{}", text);
        prop_assert_eq!(b.offset, a.offset);
        prop_assert_eq!(b.a.triplets(), a.a.triplets(), "{}", text);
        prop_assert_eq!((b.a.nrows, b.a.ncols), (a.a.nrows, a.a.ncols));
        prop_assert_eq!(&b.col_lo, &a.col_lo, "{}", text);
        prop_assert_eq!(&b.col_hi, &a.col_hi, "{}", text);
        prop_assert_eq!(&b.integrality, &a.integrality, "{}", text);
        prop_assert_eq!(&b.row_lo, &a.row_lo, "{}", text);
        for i in 0..a.num_rows() {
            let (h0, h1) = (a.row_hi[i], b.row_hi[i]);
            if a.row_lo[i].is_finite() && h0.is_finite() && a.row_lo[i] != h0 {
                // A ranged row comes back as lo + (hi − lo): equal up to rounding.
                prop_assert!((h0 - h1).abs() <= 4.0 * f64::EPSILON * (1.0 + h0.abs().max(a.row_lo[i].abs())),
                    "row {}: hi {} read back as {}", i, h0, h1);
            } else {
                prop_assert_eq!(h0, h1, "row {}\n{}", i, text);
            }
        }
        // The file is always the minimisation form: a maximised model reads back as its negation.
        prop_assert!(!b.negated);
        // Writing the re-read form gives the same file again (up to the maximisation comment).
        let again = write_mps(&b);
        let strip = |t: &str| t.lines().filter(|l| !l.starts_with('*')).collect::<Vec<_>>().join("\n");
        if a.row_lo.iter().zip(&a.row_hi).all(|(l, h)| !(l.is_finite() && h.is_finite() && l != h)) {
            prop_assert_eq!(strip(&again), strip(&text));
        }
    }
}

// ============================================================================ (d) canonical order

/// One model as data: every expression is a list of (term, coefficient parts, shuffle key).
#[derive(Clone, Debug)]
struct CanonSpec {
    n: usize,
    /// (terms (var, [parts]), sense, rhs)
    rows: Vec<(Vec<(usize, Vec<f64>, u32)>, u8, f64)>,
    /// Implication: indicator is the last variable (binary).
    imp: Vec<(usize, Vec<f64>, u32)>,
    obj_lin: Vec<(usize, Vec<f64>, u32)>,
    /// ((i, j), parts, key, swap i and j in the second build)
    obj_quad: Vec<((usize, usize), Vec<f64>, u32, bool)>,
}

fn terms(n: usize) -> impl Strategy<Value = Vec<(usize, Vec<f64>, u32)>> {
    prop::sample::subsequence((0..n).collect::<Vec<_>>(), 0..=n).prop_flat_map(|idx| {
        let k = idx.len();
        (
            Just(idx),
            prop::collection::vec(prop::collection::vec(-5.0f64..5.0, 1..=2), k),
            prop::collection::vec(any::<u32>(), k),
        )
            .prop_map(|(idx, parts, keys)| {
                idx.into_iter()
                    .zip(parts)
                    .zip(keys)
                    .map(|((i, p), k)| (i, p, k))
                    .collect()
            })
    })
}

fn canon_spec() -> impl Strategy<Value = CanonSpec> {
    (2usize..=6).prop_flat_map(|n| {
        let pairs: Vec<(usize, usize)> = (0..n).flat_map(|i| (i..n).map(move |j| (i, j))).collect();
        let quad =
            prop::sample::subsequence(pairs.clone(), 0..=pairs.len().min(6)).prop_flat_map(|ps| {
                let k = ps.len();
                (
                    Just(ps),
                    prop::collection::vec(prop::collection::vec(0.1f64..2.0, 1..=2), k),
                    prop::collection::vec(any::<u32>(), k),
                    prop::collection::vec(any::<bool>(), k),
                )
                    .prop_map(|(ps, parts, keys, swaps)| {
                        ps.into_iter()
                            .zip(parts)
                            .zip(keys)
                            .zip(swaps)
                            .map(|(((p, v), k), s)| (p, v, k, s))
                            .collect::<Vec<_>>()
                    })
            });
        (
            Just(n),
            prop::collection::vec((terms(n), 0u8..4, -10.0f64..10.0), 0..=4),
            terms(n),
            terms(n),
            quad,
        )
            .prop_map(|(n, rows, imp, obj_lin, obj_quad)| CanonSpec {
                n,
                rows,
                imp,
                obj_lin,
                obj_quad,
            })
    })
}

/// Builds the model, adding terms in spec order (`shuffled = false`) or by shuffle key, with the
/// parts of each coefficient reversed and quadratic pairs swapped.
fn build_canon(s: &CanonSpec, shuffled: bool) -> Model {
    let mut m = Model::new("canon");
    let vars: Vec<Var> = (0..s.n)
        .map(|i| {
            m.continuous(format!("v[{i}]"), -1.0 - i as f64, 2.0 + i as f64)
                .unwrap()
        })
        .collect();
    let z = m.binary("z").unwrap();
    let expr = |ts: &[(usize, Vec<f64>, u32)]| {
        let mut order: Vec<&(usize, Vec<f64>, u32)> = ts.iter().collect();
        if shuffled {
            order.sort_by_key(|t| t.2);
        }
        let mut e = LinExpr::new();
        for (i, parts, _) in order {
            let mut ps = parts.clone();
            if shuffled {
                ps.reverse();
            }
            for p in ps {
                e.add_term(vars[*i], p);
            }
        }
        e
    };
    for (r, (ts, sense, rhs)) in s.rows.iter().enumerate() {
        let e = expr(ts);
        let c = match sense {
            0 => e.leq(*rhs),
            1 => e.geq(*rhs),
            2 => e.equals(*rhs),
            _ => e.in_range(*rhs - 1.0, *rhs + 1.0),
        };
        m.add_constraint(format!("row[{r}]"), c).unwrap();
    }
    m.add_implication("imp", z, Activation::OnOne, expr(&s.imp).leq(0.5))
        .unwrap();
    let mut q = QuadExpr::from(expr(&s.obj_lin));
    let mut quad: Vec<&((usize, usize), Vec<f64>, u32, bool)> = s.obj_quad.iter().collect();
    if shuffled {
        quad.sort_by_key(|t| t.2);
    }
    for ((i, j), parts, _, swap) in quad {
        let mut ps = parts.clone();
        if shuffled {
            ps.reverse();
        }
        let (a, b) = if shuffled && *swap {
            (*j, *i)
        } else {
            (*i, *j)
        };
        for p in ps {
            q.add_quad_term(vars[a], vars[b], p);
        }
    }
    // Make the objective convex whatever the cross terms: a large diagonal.
    for &v in &vars {
        q += square(v) * 20.0;
    }
    m.minimize(q).unwrap();
    m
}

proptest! {
    #![proptest_config(config())]

    /// (d) Terms written in any order give byte-identical dumps, forms and files.
    #[test]
    fn term_order_does_not_matter(s in canon_spec()) {
        let a = build_canon(&s, false);
        let b = build_canon(&s, true);
        let (fa, fb) = (MilpForm::from_model(&a).unwrap(), MilpForm::from_model(&b).unwrap());
        prop_assert_eq!(fa.dump(), fb.dump());
        prop_assert_eq!(&fa, &fb);
        prop_assert_eq!(a.dump(), b.dump());
        prop_assert_eq!(write_mps(&fa), write_mps(&fb));
        prop_assert_eq!(write_lp(&fa), write_lp(&fb));
        prop_assert_eq!(
            modeling::ConicForm::from_model(&a).unwrap().dump(),
            modeling::ConicForm::from_model(&b).unwrap().dump()
        );
    }
}

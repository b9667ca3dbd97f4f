//! The lowered forms agree with the model they came from: provenance, names, bound rows,
//! objective values, feasibility (MilpForm rows and ConicForm slacks against `Model::check`),
//! and the MPS reader's own behaviour.
#![allow(clippy::type_complexity)]

use modeling::format::lp::write_lp;
use modeling::format::mps::{read_mps, write_mps};
use modeling::{
    lower, square, Activation, ConeSpec, ConicForm, ConstraintKind, LinExpr, MilpForm, Model,
    ModelError, Pass, QuadExpr, Segment, SegmentFormulation, Var,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, RngAlgorithm, RngSeed};
use std::collections::HashSet;
use std::f64::consts::{FRAC_PI_2, PI};

const INF: f64 = f64::INFINITY;

fn config() -> Config {
    Config {
        cases: 256,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(0x4c4f_5745_5249_4e47),
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    }
}

/// A model with one of everything that lowers to linear rows.
fn mixed_model() -> Model {
    let mut m = Model::new("mixed");
    let x = m.continuous("f[1].x", -1.0, 3.0).unwrap();
    let y = m.continuous("f[1].y", -1.0, 1.0).unwrap();
    let th = m.continuous("theta", -PI, PI).unwrap();
    let c = m.continuous("c", -1.0, 1.0).unwrap();
    let a = FRAC_PI_2 - 1.0;
    let segs = [
        Segment::new(-PI - a, -PI + a, 0.0, -1.0),
        Segment::new(-PI + a, -a, 1.0, FRAC_PI_2),
        Segment::new(-a, a, 0.0, 1.0),
    ];
    m.add_segment_selection("cosA", th, c, &segs, SegmentFormulation::BigM)
        .unwrap();
    let c2 = m.continuous("c2", -1.0, 1.0).unwrap();
    m.add_segment_selection("cosB", th, c2, &segs, SegmentFormulation::ConvexCombination)
        .unwrap();
    let h = m.binary_vec("H", 2).unwrap();
    m.add_constraint("one", (h[0] + h[1]).equals(1.0)).unwrap();
    m.add_implication("r0", h[0], Activation::OnOne, (x + y).leq(1.0))
        .unwrap();
    m.add_implication("r1", h[1], Activation::OnZero, (x - y).in_range(0.0, 1.0))
        .unwrap();
    m.add_implication_with_m(
        "r2",
        h[1],
        Activation::OnOne,
        LinExpr::from(x).equals(2.0),
        Some(9.0),
    )
    .unwrap();
    let w = m.add_product("w", h[0], x).unwrap();
    let b = m.add_product("b", h[0], h[1]).unwrap();
    let tau = m.add_integer_square("tau", h[0] + h[1], 0.0, 2.0).unwrap();
    m.minimize(square(x - 2.0) + w + b + tau).unwrap();
    m
}

#[test]
fn every_row_has_provenance() {
    let m = mixed_model();
    let l = lower(&m).unwrap();
    let names: HashSet<&str> = m.constraints().iter().map(|c| c.name.as_str()).collect();
    for r in &l.rows {
        let o = &r.origin;
        // The source is a constraint name, or `name[k]` for a piece of one.
        let base = o.source.split('[').next().unwrap();
        assert!(
            names.contains(o.source.as_str())
                || names.iter().any(|n| o.source.starts_with(&format!("{n}["))),
            "row from unknown source {o} (base {base})"
        );
        assert!(!o.role.is_empty());
        // Exactly the big-M rows record an M.
        assert_eq!(o.big_m.is_some(), o.role.contains("bigM"), "{o}");
        // Canonical coefficients: sorted, merged, no zeros.
        assert!(r.coeffs.windows(2).all(|w| w[0].0 < w[1].0), "{o}");
        assert!(
            r.coeffs.iter().all(|&(_, a)| a != 0.0 && a.is_finite()),
            "{o}"
        );
    }
    let passes: HashSet<&str> = l.rows.iter().map(|r| r.origin.pass.name()).collect();
    for p in [
        "direct",
        "implication",
        "segment",
        "product",
        "integer-square",
    ] {
        assert!(passes.contains(p), "no {p} rows");
    }
    // The M recorded in the rows is the one the implication reports.
    for c in m.constraints() {
        if let ConstraintKind::Implication(imp) = &c.kind {
            let bm = imp.big_m(&m, &c.name).unwrap();
            for r in l.rows.iter().filter(|r| r.origin.source == c.name) {
                let want = match r.origin.role.as_str() {
                    "bigM-upper" => bm.upper,
                    "bigM-lower" => bm.lower,
                    other => panic!("unexpected role {other}"),
                };
                assert_eq!(r.origin.big_m, want, "{}", r.origin);
            }
        }
    }
    // The explicit M of r2 is used on both sides.
    let r2: Vec<_> = l.rows.iter().filter(|r| r.origin.source == "r2").collect();
    assert_eq!(r2.len(), 2);
    assert!(r2.iter().all(|r| r.origin.big_m == Some(9.0)));
    // Auxiliary columns say where they came from.
    let by_name = |n: &str| l.columns.iter().find(|c| c.name == n).unwrap();
    assert_eq!(by_name("cosA.s[0]").origin.as_deref(), Some("cosA"));
    assert_eq!(by_name("cosB.w[3]").origin.as_deref(), Some("cosB"));
    assert_eq!(by_name("w").origin.as_deref(), Some("w"));
    assert_eq!(by_name("f[1].x").origin, None);
}

#[test]
fn milp_row_names_are_unique_and_whitespace_free() {
    let m = mixed_model();
    let f = MilpForm::from_model(&m).unwrap();
    let set: HashSet<&String> = f.row_names.iter().collect();
    assert_eq!(set.len(), f.num_rows(), "{:?}", f.row_names);
    assert!(f
        .row_names
        .iter()
        .chain(&f.col_names)
        .all(|n| !n.is_empty() && !n.contains(char::is_whitespace)));
    // A source with one row keeps its name; with several, `source#role`.
    assert!(f.row_names.contains(&"one".to_string()));
    assert!(f.row_names.contains(&"r1#bigM-upper".to_string()));
    assert!(f.row_names.contains(&"cosA[1]#y-bigM-lower".to_string()));
    assert_eq!(f.num_rows(), lower(&m).unwrap().rows.len());
}

#[test]
fn milp_row_names_unique_with_lookalike_user_names() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 4.0).unwrap();
    let z = m.binary("z").unwrap();
    // `a` makes `a#bigM-upper` and `a#bigM-lower`; the user's `a#bigM-upper` then becomes
    // `a#bigM-upper#2`, which the next user constraint is literally called.
    m.add_implication(
        "a",
        z,
        Activation::OnOne,
        LinExpr::from(x).in_range(1.0, 2.0),
    )
    .unwrap();
    m.add_constraint("a#bigM-upper", LinExpr::from(x).leq(3.0))
        .unwrap();
    m.add_constraint("a#bigM-upper#2", LinExpr::from(x).leq(3.5))
        .unwrap();
    let f = MilpForm::from_model(&m).unwrap();
    let set: HashSet<&String> = f.row_names.iter().collect();
    assert_eq!(
        set.len(),
        f.num_rows(),
        "duplicate row names {:?}",
        f.row_names
    );
}

#[test]
fn conic_bound_rows_point_at_the_bound_rows() {
    let m = mixed_model();
    let f = ConicForm::from_model(&m).unwrap();
    let rows = {
        let mut r = vec![Vec::new(); f.num_rows()];
        for (i, j, v) in f.a.triplets() {
            r[i].push((j, v));
        }
        r
    };
    let n_zero = f
        .cones
        .iter()
        .map(|c| match c {
            ConeSpec::Zero(d) => *d,
            _ => 0,
        })
        .sum::<usize>();
    for j in 0..f.num_cols() {
        let (lo_row, hi_row) = f.bound_rows[j];
        let (lo, hi) = (f.col_lo[j], f.col_hi[j]);
        assert_eq!(lo_row.is_some(), lo.is_finite(), "column {j}");
        assert_eq!(hi_row.is_some(), hi.is_finite(), "column {j}");
        if lo == hi {
            assert_eq!(lo_row, hi_row);
            let i = lo_row.unwrap();
            assert!(i < n_zero, "a fixed column is an equality row");
            assert_eq!(rows[i], vec![(j, 1.0)]);
            assert_eq!(f.b[i], lo);
            continue;
        }
        if let Some(i) = lo_row {
            assert!(i >= n_zero);
            assert_eq!(rows[i], vec![(j, -1.0)], "lower bound row of column {j}");
            assert_eq!(f.b[i], -lo);
            assert_eq!(f.row_origin[i].pass, Pass::Bound);
            assert_eq!(f.row_origin[i].source, f.col_names[j]);
        }
        if let Some(i) = hi_row {
            assert_eq!(rows[i], vec![(j, 1.0)], "upper bound row of column {j}");
            assert_eq!(f.b[i], hi);
        }
    }
    // Cone dimensions add up to the rows.
    assert_eq!(f.cones.iter().map(|c| c.dim()).sum::<usize>(), f.num_rows());
}

#[test]
fn hessian_lower_is_the_transposed_upper_triangle() {
    let mut m = Model::new("h");
    let x = m.continuous("x", -INF, INF).unwrap();
    let y = m.continuous("y", -INF, INF).unwrap();
    let z = m.continuous("z", -INF, INF).unwrap();
    // (x − y)² + x² + 2z² + xz/2: convex.
    m.minimize(square(x - y) + square(x) + 2.0 * square(z) + (x * z) * 0.5)
        .unwrap();
    let f = MilpForm::from_model(&m).unwrap();
    assert!(f.q.iter().all(|&(i, j, _)| i <= j));
    assert_eq!(
        f.q,
        vec![
            (0, 0, 4.0),
            (0, 1, -2.0),
            (0, 2, 0.5),
            (1, 1, 2.0),
            (2, 2, 4.0)
        ]
    );
    let low = f.hessian_lower_csc();
    let mut t: Vec<(usize, usize, f64)> = low
        .triplets()
        .into_iter()
        .map(|(i, j, v)| (j, i, v))
        .collect();
    t.sort_by_key(|&(i, j, _)| (i, j));
    assert_eq!(t, f.q);
    assert!(low.triplets().iter().all(|&(i, j, _)| i >= j));
}

#[test]
fn model_writers_match_form_writers() {
    let m = mixed_model();
    let f = MilpForm::from_model(&m).unwrap();
    assert_eq!(m.to_lp().unwrap(), write_lp(&f));
    assert_eq!(m.to_mps().unwrap(), write_mps(&f));
    // And the MPS text of this model reads back to the same matrices.
    let back = read_mps(&write_mps(&f)).unwrap();
    assert_eq!(back.a, f.a);
    assert_eq!(back.c, f.c);
    assert_eq!(back.q, f.q);
    assert_eq!(back.integrality, f.integrality);
}

#[test]
fn mps_constraint_named_obj() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 4.0).unwrap();
    let y = m.continuous("y", 0.0, 4.0).unwrap();
    m.add_constraint("obj", (x + y).leq(3.0)).unwrap();
    m.minimize(2.0 * x).unwrap();
    let f = MilpForm::from_model(&m).unwrap();
    let back = read_mps(&write_mps(&f)).unwrap();
    // Today: c = [3, 1], offset −3, and the row is empty.
    assert_eq!(back.c, f.c);
    assert_eq!(back.offset, f.offset);
    assert_eq!(back.a, f.a);
    assert_eq!(back.row_hi, f.row_hi);
}

#[test]
fn mps_constraint_named_marker() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 4.0).unwrap();
    let n = m.integer("n", 0.0, 4.0).unwrap();
    m.add_constraint("MARKER", (x + n).leq(3.0)).unwrap();
    let f = MilpForm::from_model(&m).unwrap();
    let back = read_mps(&write_mps(&f)).unwrap();
    assert_eq!(back.a, f.a);
    assert_eq!(back.integrality, f.integrality);
}

/// Characters a CPLEX-LP identifier may hold (CPLEX's list; HiGHS 1.16's LP lexer additionally
/// stops an identifier at `\ : + - * ^ < > = [ ]`).
fn lp_identifier_ok(name: &str) -> bool {
    let first = name.chars().next();
    first.is_some_and(|c| !c.is_ascii_digit() && c != '.')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "!\"#$%&()/,.;?@_`'{}|~".contains(c))
}

#[test]
fn lp_names_are_valid_identifiers() {
    let m = mixed_model();
    let lp = m.to_lp().unwrap();
    let mut bad = Vec::new();
    // Row labels: ` name: ...` in Subject To; column names in Bounds / General / Binary.
    let mut section = "";
    for line in lp.lines() {
        if !line.starts_with(' ') {
            section = line;
            continue;
        }
        let t = line.trim();
        match section {
            "Subject To" => {
                let label = t.split(':').next().unwrap();
                if !lp_identifier_ok(label) {
                    bad.push(label.to_string());
                }
            }
            "General" | "Binary" => bad.extend(
                t.split(' ')
                    .filter(|n| !lp_identifier_ok(n))
                    .map(String::from),
            ),
            _ => {}
        }
    }
    assert!(
        bad.is_empty(),
        "names an LP reader cannot parse: {bad:?}\n{lp}"
    );
}

#[test]
fn read_mps_reports_the_line() {
    let cases = [
        (
            "NAME t\nROWS\n N obj\n L r\nCOLUMNS\n x q 1\nENDATA\n",
            6,
            "unknown row `q`",
        ),
        (
            "NAME t\nROWS\n N obj\n L r\nCOLUMNS\n x r one\nENDATA\n",
            6,
            "`one` is not a number",
        ),
        (
            "NAME t\nROWS\n N obj\nSOMETHING\n",
            4,
            "unknown section `SOMETHING`",
        ),
        ("NAME t\nROWS\n N obj\n X r\n", 4, "unknown row type `X`"),
        (
            "NAME t\nROWS\n N obj\nCOLUMNS\n x obj 1\nBOUNDS\n UP BND y 1\n",
            7,
            "unknown column `y`",
        ),
        (
            "NAME t\nROWS\n N obj\nCOLUMNS\n x obj 1\nBOUNDS\n XX BND x 1\n",
            7,
            "unknown bound type `XX`",
        ),
        (
            "NAME t\nROWS\n N obj\nCOLUMNS\n x obj 1\nRHS\n RHS nope 1\n",
            7,
            "unknown row `nope`",
        ),
        (" x obj 1\n", 1, "outside a section"),
    ];
    for (text, line, what) in cases {
        let e = read_mps(text).unwrap_err();
        assert!(
            matches!(&e, ModelError::Parse { format, line: l, .. } if *format == "MPS" && *l == line),
            "{e:?} for\n{text}"
        );
        assert!(e.to_string().contains(what), "`{e}` should say {what}");
        assert!(e.to_string().contains(&format!("line {line}")), "{e}");
    }
}

#[test]
fn read_mps_other_dialects() {
    // OBJSENSE MAX, a negative objective constant, QMATRIX (both triangles), UI/LI bounds.
    let text = "\
NAME other
OBJSENSE
    MAX
ROWS
 N cost
 G g
COLUMNS
 x cost 1 g 1
 y cost 2 g 1
RHS
 rhs cost 5 g 1
BOUNDS
 UI bnd x 3
 LI bnd y -2
QMATRIX
 x x 2
 x y 1
 y x 1
ENDATA
";
    let f = read_mps(text).unwrap();
    assert!(f.negated);
    assert_eq!(f.name, "other");
    assert_eq!(f.c, vec![-1.0, -2.0]);
    assert_eq!(
        f.offset, 5.0,
        "RHS of the objective is the negated constant, then negated for MAX"
    );
    assert_eq!(f.q, vec![(0, 0, -2.0), (0, 1, -1.0)]);
    assert_eq!(f.integrality, vec![true, true]);
    assert_eq!(
        (f.col_lo.clone(), f.col_hi.clone()),
        (vec![0.0, -2.0], vec![3.0, INF])
    );
    assert_eq!((f.row_lo[0], f.row_hi[0]), (1.0, INF));
}

// ---------------------------------------------------------------- properties

#[derive(Clone, Debug)]
struct Spec {
    /// Per variable: lower (None = −∞), width (None = +∞).
    bounds: Vec<(Option<f64>, Option<f64>)>,
    /// Linear rows: coefficients, kind (0 ≤, 1 ≥, 2 range, 3 =), rhs.
    rows: Vec<(Vec<f64>, u8, f64)>,
    /// SOC: t coefficients + constant, entries.
    soc: Option<(Vec<f64>, f64, Vec<Vec<f64>>)>,
    /// RSOC: u, v, entries.
    rsoc: Option<(Vec<f64>, Vec<f64>, Vec<Vec<f64>>)>,
    /// Objective: linear, squares, constant, maximise.
    obj: (Vec<f64>, Vec<(f64, Vec<f64>)>, f64, bool),
    points: Vec<Vec<f64>>,
}

fn spec() -> impl Strategy<Value = Spec> {
    (1usize..=4).prop_flat_map(|n| {
        let cv = move || prop::collection::vec(prop_oneof![1 => Just(0.0), 3 => -3.0f64..3.0], n);
        (
            prop::collection::vec(
                (
                    prop::option::weighted(0.8, -5.0f64..2.0),
                    prop::option::weighted(0.8, 0.0f64..8.0),
                ),
                n,
            ),
            prop::collection::vec((cv(), 0u8..4, -5.0f64..5.0), 0..=3),
            prop::option::of((cv(), 0.0f64..5.0, prop::collection::vec(cv(), 1..=3))),
            prop::option::of((cv(), cv(), prop::collection::vec(cv(), 1..=2))),
            (
                cv(),
                prop::collection::vec((0.0f64..3.0, cv()), 0..=2),
                -5.0f64..5.0,
                any::<bool>(),
            ),
            prop::collection::vec(prop::collection::vec(-8.0f64..8.0, n), 8),
        )
            .prop_map(|(bounds, rows, soc, rsoc, obj, points)| Spec {
                bounds,
                rows,
                soc,
                rsoc,
                obj,
                points,
            })
    })
}

fn lin(vars: &[Var], c: &[f64]) -> LinExpr {
    LinExpr::from_terms(vars.iter().copied().zip(c.iter().copied()))
}

fn build(s: &Spec, cones: bool) -> Model {
    let mut m = Model::new("p");
    let vars: Vec<Var> = s
        .bounds
        .iter()
        .enumerate()
        .map(|(i, &(lo, w))| {
            let l = lo.unwrap_or(-INF);
            let h = match (lo, w) {
                (Some(l), Some(w)) => l + w,
                (None, Some(w)) => w - 3.0,
                _ => INF,
            };
            m.continuous(format!("x[{i}]"), l, h).unwrap()
        })
        .collect();
    for (k, (c, kind, rhs)) in s.rows.iter().enumerate() {
        let e = lin(&vars, c);
        let con = match kind {
            0 => e.leq(*rhs),
            1 => e.geq(*rhs),
            2 => e.in_range(*rhs, *rhs + 2.0),
            _ => e.equals(*rhs),
        };
        m.add_constraint(format!("row[{k}]"), con).unwrap();
    }
    if cones {
        if let Some((t, c0, entries)) = &s.soc {
            let es = entries.iter().map(|e| lin(&vars, e) + 0.5).collect();
            m.add_soc("soc", lin(&vars, t) + *c0, es).unwrap();
        }
        if let Some((u, v, entries)) = &s.rsoc {
            let es = entries.iter().map(|e| lin(&vars, e)).collect();
            m.add_cone(
                "rsoc",
                modeling::Cone::rotated_soc(lin(&vars, u) + 1.0, lin(&vars, v), es),
            )
            .unwrap();
        }
    }
    let (c, squares, k, maximize) = &s.obj;
    let sign = if *maximize { -1.0 } else { 1.0 };
    let mut q = QuadExpr::from(lin(&vars, c) + *k);
    for (w, e) in squares {
        q += square(lin(&vars, e)) * (sign * w);
    }
    if *maximize {
        m.maximize(q).unwrap();
    } else {
        m.minimize(q).unwrap();
    }
    m
}

/// How far the conic slack `s = b − A x` lies outside `K`.
fn conic_violation(f: &ConicForm, x: &[f64]) -> f64 {
    let ax = f.a.mul_vec(x);
    let s: Vec<f64> = f.b.iter().zip(&ax).map(|(b, a)| b - a).collect();
    let mut i = 0;
    let mut worst = 0.0f64;
    for c in &f.cones {
        let d = c.dim();
        let block = &s[i..i + d];
        worst = worst.max(match c {
            ConeSpec::Zero(_) => block.iter().fold(0.0, |m, v| m.max(v.abs())),
            ConeSpec::Nonnegative(_) => block.iter().fold(0.0, |m, v| m.max(-v)),
            ConeSpec::SecondOrder(_) => {
                let norm = block[1..].iter().map(|v| v * v).sum::<f64>().sqrt();
                (norm - block[0]).max(0.0)
            }
        });
        i += d;
    }
    worst
}

/// How far the MilpForm's rows and column bounds are violated.
fn milp_violation(f: &MilpForm, x: &[f64]) -> f64 {
    let ax = f.a.mul_vec(x);
    let rows = (0..f.num_rows())
        .map(|i| (f.row_lo[i] - ax[i]).max(ax[i] - f.row_hi[i]))
        .fold(0.0f64, f64::max);
    let cols = (0..f.num_cols())
        .map(|j| (f.col_lo[j] - x[j]).max(x[j] - f.col_hi[j]))
        .fold(0.0f64, f64::max);
    rows.max(cols).max(0.0)
}

proptest! {
    #![proptest_config(config())]

    /// Conic slacks lie in K exactly when the model's check passes (away from the boundary).
    #[test]
    fn conic_form_agrees_with_check(s in spec()) {
        let m = build(&s, true);
        let f = ConicForm::from_model(&m).unwrap();
        for p in &s.points {
            let feasible = m.check_point(p, 0.0).is_empty();
            let clearly_infeasible = !m.check_point(p, 1e-6).is_empty();
            let w = conic_violation(&f, p);
            if feasible {
                prop_assert!(w <= 1e-9, "feasible point {:?} has conic violation {:e}\n{}", p, w, f.dump());
            }
            if clearly_infeasible {
                prop_assert!(w > 0.0, "infeasible point {:?} ({:?}) lies in K\n{}", p, m.check_point(p, 1e-6), f.dump());
            }
        }
    }

    /// MilpForm rows and bounds hold exactly when the model's check passes.
    #[test]
    fn milp_form_agrees_with_check(s in spec()) {
        let m = build(&s, false);
        let f = MilpForm::from_model(&m).unwrap();
        for p in &s.points {
            let feasible = m.check_point(p, 0.0).is_empty();
            let w = milp_violation(&f, p);
            prop_assert_eq!(feasible, w <= 0.0, "point {:?}: violation {:e}", p, w);
        }
    }

    /// The lowered objectives give the model's objective value (½xᵀQx convention, sign of a
    /// maximisation restored).
    #[test]
    fn lowered_objectives_agree(s in spec()) {
        let m = build(&s, true);
        let c = ConicForm::from_model(&m).unwrap();
        let mm = build(&s, false);
        let f = MilpForm::from_model(&mm).unwrap();
        prop_assert_eq!(f.negated, s.obj.3);
        prop_assert_eq!(c.negated, s.obj.3);
        let sign = if s.obj.3 { -1.0 } else { 1.0 };
        for p in &s.points {
            let want = m.objective_value(p);
            let tol = 1e-12 * (1.0 + want.abs()) * 100.0;
            prop_assert!((f.model_objective(p) - want).abs() <= tol, "{} vs {}", f.model_objective(p), want);
            prop_assert!((sign * f.min_objective(p) - want).abs() <= tol);
            prop_assert!((sign * c.min_objective(p) - want).abs() <= tol, "{} vs {}", c.min_objective(p), want);
            let l = lower(&mm).unwrap();
            prop_assert!((l.objective.model_value(p) - want).abs() <= tol);
        }
    }
}

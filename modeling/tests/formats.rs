//! The readers of `modeling::format` without a solver: what each reads (bounds, rows, cones,
//! objective, names, by exact values), what each rejects (with the line), and write → read
//! round trips that give back the same lowered form.

use modeling::format::cbf::{read_cbf, EPIGRAPH_NAME};
use modeling::format::lp::read_lp;
use modeling::format::mps::{read_mps, read_mps_model};
use modeling::{
    square, Activation, Cone, ConstraintKind, LinExpr, MilpForm, Model, ModelError, ObjectiveSense,
    VarKind,
};

const INF: f64 = f64::INFINITY;

fn bounds(m: &Model, name: &str) -> (f64, f64) {
    m.bounds(m.var_by_name(name).unwrap_or_else(|e| panic!("{e}")))
}

fn kind(m: &Model, name: &str) -> VarKind {
    let v = m.var_by_name(name).expect("var");
    m.var_data(v).expect("data").kind
}

fn parse_line(e: ModelError) -> (&'static str, usize, String) {
    match e {
        ModelError::Parse {
            format,
            line,
            message,
        } => (format, line, message),
        other => panic!("not a parse error: {other}"),
    }
}

// ------------------------------------------------------------------------------------------ LP

const LP: &str = r"\ a small model
Maximize
 obj: 3 x + 2y - z + [ 2 x ^ 2 - 2 x * y + 4 y ^ 2 ] / 2 - 1.5
Subject To
 cap: x + y + z <= 10
 lower: x - y >= -2
 fix: x + z = 4
 -3 <= y - z <= 5
 c5: 2 x
   + 3 y >= 1
Bounds
 x <= 8
 -1 <= y <= 1e30
 z free
 w = 2
 -5 <= k <= 5
General
 k
Binary
 b
End
";

#[test]
fn lp_reader_reads_every_section() {
    let e = read_lp(LP).unwrap_err();
    // The maximised objective has a convex quadratic part: rejected by the model's check.
    assert!(matches!(e, ModelError::NonConvexObjective { .. }), "{e}");
    let m = read_lp(&LP.replace("Maximize", "Minimize")).expect("reads");
    assert_eq!(m.num_vars(), 6);
    let names: Vec<&str> = m.vars().map(|v| m.var_name(v)).collect();
    assert_eq!(names, ["x", "y", "z", "w", "k", "b"]);
    assert_eq!(bounds(&m, "x"), (0.0, 8.0));
    assert_eq!(bounds(&m, "y"), (-1.0, INF));
    assert_eq!(bounds(&m, "z"), (-INF, INF));
    assert_eq!(bounds(&m, "w"), (2.0, 2.0));
    assert_eq!(bounds(&m, "k"), (-5.0, 5.0));
    assert_eq!(bounds(&m, "b"), (0.0, 1.0));
    assert_eq!(kind(&m, "k"), VarKind::Integer);
    assert_eq!(kind(&m, "b"), VarKind::Binary);
    assert_eq!(kind(&m, "x"), VarKind::Continuous);
    let rows: Vec<(&str, f64, f64)> = m
        .constraints()
        .iter()
        .map(|c| match &c.kind {
            ConstraintKind::Linear(l) => (c.name.as_str(), l.lo, l.hi),
            _ => panic!("not linear"),
        })
        .collect();
    assert_eq!(
        rows,
        [
            ("cap", -INF, 10.0),
            ("lower", -2.0, INF),
            ("fix", 4.0, 4.0),
            ("R4", -3.0, 5.0),
            ("c5", 1.0, INF)
        ]
    );
    // Objective at a point: 3x + 2y − z + x² − xy + 2y² − 1.5.
    let obj = &m.objective().expr;
    let x = [1.0, 2.0, 3.0, 2.0, 0.0, 0.0];
    assert_eq!(m.objective().sense, ObjectiveSense::Minimize);
    assert_eq!(obj.eval(&x), 3.0 + 4.0 - 3.0 + 1.0 - 2.0 + 8.0 - 1.5);
}

#[test]
fn lp_reader_errors_name_the_line() {
    let cases = [
        (
            "Minimize\n obj: x\nSubject To\n c: x + <= 3\nEnd\n",
            4,
            "dangling sign",
        ),
        (
            "Minimize\n obj: x\nSubject To\n c: x <= y\nEnd\n",
            4,
            "expected a number",
        ),
        (
            "Minimize\n x + y\nSubject To\n c: x * y <= 3\nEnd\n",
            4,
            "quadratic term outside",
        ),
        (
            "Minimize\n x\nSubject To\n c: [ x ^ 2 ] <= 3\nEnd\n",
            4,
            "only supported in the objective",
        ),
        (
            "Minimize\n x\nSubject To\n c: b = 1 -> x <= 3\nEnd\n",
            4,
            "indicator",
        ),
        (
            "Minimize\n x\nSubject To\n c: x >= 1\nBounds\n x <= -1\nEnd\n",
            2,
            "empty bounds",
        ),
        (
            "Minimize\n x\nSemi-Continuous\n x\nEnd\n",
            3,
            "semi-continuous",
        ),
        ("Minimize\n x\nSOS\n s1: S1:: x:1\nEnd\n", 3, "SOS"),
        (
            "Minimize\n x\nSubject To\n c: x >= 1\nEnd\n x\n",
            6,
            "text after End",
        ),
        ("x + y\n", 1, "expected a section"),
        ("Minimize\n x ` y\n", 2, "unexpected character"),
        ("Minimize\n x y\n", 2, "expected `+` or `-` before `y`"),
        ("Minimize\n [ x ^ 3 ] / 2\n", 2, "exponent 3"),
    ];
    for (text, line, msg) in cases {
        let (f, l, m) = parse_line(read_lp(text).unwrap_err());
        assert_eq!((f, l), ("LP", line), "{text:?}: {m}");
        assert!(m.contains(msg), "{text:?}: `{m}` lacks `{msg}`");
    }
}

/// A model with every construct the LP writer emits: ranges, free and fixed variables, integers,
/// binaries, a maximised quadratic objective with an offset, names that need escaping.
fn rich_model() -> Model {
    let mut m = Model::new("rich");
    let x = m.continuous("x[0]", -2.0, 7.5).expect("x");
    let y = m.continuous("y.a", -INF, INF).expect("y");
    let k = m.integer("k", -3.0, 12.0).expect("k");
    let n = m.integer("n", 0.0, INF).expect("n");
    let z = m.binary("z").expect("z");
    let f = m.continuous("fixed", 1.25, 1.25).expect("f");
    m.add_constraint("range[1]", (x + 2.0 * y - k).in_range(-4.0, 9.0))
        .expect("range");
    m.add_constraint("cap", (x + y + n).leq(20.0)).expect("cap");
    m.add_constraint("eq", (y - 3.0 * z + f).equals(0.5))
        .expect("eq");
    m.add_implication("imp", z, Activation::OnOne, (x + k).leq(3.0))
        .expect("imp");
    m.maximize(3.0 * x - square(LinExpr::from(x) - 2.0 * y) - 0.5 * square(k) + 7.0)
        .expect("objective");
    m
}

fn assert_same_form(a: &MilpForm, b: &MilpForm) {
    assert_eq!(a.col_names, b.col_names);
    assert_eq!(a.row_names, b.row_names);
    assert_eq!(a.c, b.c);
    assert_eq!(a.q, b.q);
    assert_eq!(a.offset, b.offset);
    assert_eq!(a.negated, b.negated);
    assert_eq!(a.a, b.a);
    assert_eq!(a.row_lo, b.row_lo);
    assert_eq!(a.row_hi, b.row_hi);
    assert_eq!(a.col_lo, b.col_lo);
    assert_eq!(a.col_hi, b.col_hi);
    assert_eq!(a.integrality, b.integrality);
}

#[test]
fn lp_round_trip_restores_names_ranges_and_sense() {
    let m = rich_model();
    let text = m.to_lp().expect("to_lp");
    assert!(text.contains("range_1_#lo"), "{text}");
    let back = read_lp(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(back.name(), "rich");
    assert_eq!(back.objective().sense, ObjectiveSense::Maximize);
    assert!(back.constraint_by_name("range[1]").is_ok());
    assert!(back.var_by_name("x[0]").is_ok());
    assert_same_form(
        &MilpForm::from_model(&m).expect("form"),
        &MilpForm::from_model(&back).expect("form"),
    );
    // Writing the read-back model gives the same file.
    assert_eq!(back.to_lp().expect("to_lp"), text);
}

// ----------------------------------------------------------------------------------------- MPS

#[test]
fn mps_qmatrix_equals_quadobj() {
    let head =
        "NAME q\nROWS\n N obj\n L c1\nCOLUMNS\n x obj 1 c1 1\n y obj -1 c1 1\nRHS\n RHS c1 2\n";
    let quadobj = format!("{head}QUADOBJ\n x x 2\n x y -1\n y y 3\nENDATA\n");
    let qmatrix = format!("{head}QMATRIX\n x x 2\n x y -1\n y x -1\n y y 3\nENDATA\n");
    let a = read_mps(&quadobj).expect("quadobj");
    let b = read_mps(&qmatrix).expect("qmatrix");
    assert_eq!(a.q, vec![(0, 0, 2.0), (0, 1, -1.0), (1, 1, 3.0)]);
    assert_eq!(a.q, b.q);
}

#[test]
fn mps_bound_conventions() {
    let text = "NAME b\nROWS\n N obj\n G r\n E e\nCOLUMNS\n \
                MARKER 'MARKER' 'INTORG'\n i obj 1 r 1\n j obj 1 r 1\n \
                MARKER 'MARKER' 'INTEND'\n x obj 1 r 1 e 1\n y obj 1 e 1\n u obj 1 e 2\n\
                RHS\n RHS r 1 e 4\nRANGES\n RNG e -3\nBOUNDS\n UP BND x -2\n LO BND y -1\n UP BND y -0.5\n \
                UP j 5\n MI u\n UP BND u 7\nENDATA\n";
    let f = read_mps(text).expect("reads");
    assert_eq!(f.col_names, ["i", "j", "x", "y", "u"]);
    // i: integer without bounds → binary; j: integer, only an upper bound (set name omitted).
    assert_eq!((f.col_lo[0], f.col_hi[0]), (0.0, 1.0));
    assert_eq!((f.col_lo[1], f.col_hi[1]), (0.0, 5.0));
    assert_eq!(f.integrality, [true, true, false, false, false]);
    // x: negative UP with the default lower bound → lower bound −∞; y: lower bound given.
    assert_eq!((f.col_lo[2], f.col_hi[2]), (-INF, -2.0));
    assert_eq!((f.col_lo[3], f.col_hi[3]), (-1.0, -0.5));
    assert_eq!((f.col_lo[4], f.col_hi[4]), (-INF, 7.0));
    // E row with a negative range: [4 − 3, 4].
    assert_eq!((f.row_lo[1], f.row_hi[1]), (1.0, 4.0));
    let m = read_mps_model(text).expect("model");
    assert_eq!(kind(&m, "i"), VarKind::Binary);
    assert_eq!(kind(&m, "j"), VarKind::Integer);
}

#[test]
fn mps_rejects_semi_continuous_with_the_column() {
    let text = "NAME s\nROWS\n N obj\nCOLUMNS\n x obj 1\nBOUNDS\n SC BND x 4\nENDATA\n";
    let (f, l, m) = parse_line(read_mps(text).unwrap_err());
    assert_eq!((f, l), ("MPS", 7));
    assert!(m.contains("semi-continuous column `x`"), "{m}");
}

// ----------------------------------------------------------------------------------------- CBF

const CBF: &str = "# a test
VER
3

OBJSENSE
MAX

VAR
5 3
L+ 2
F 1
QR 2

INT
1
0

CON
5 3
L+ 1
L= 1
Q 3

OBJACOORD
2
0 1
2 -2

OBJBCOORD
0.5

ACOORD
7
0 0 -1
1 1 1
1 2 1
2 2 1
3 0 1
4 1 1
2 3 0.5

BCOORD
2
0 4
1 -3
";

#[test]
fn cbf_reader_maps_domains_cones_and_bounds() {
    // QR needs at least three entries: the VAR block of size 2 is rejected at its line.
    let (f, l, m) = parse_line(read_cbf(CBF).unwrap_err());
    assert_eq!((f, l), ("CBF", 12), "{m}");
    let text = CBF
        .replace("VAR\n5 3\nL+ 2\nF 1\nQR 2", "VAR\n6 3\nL+ 2\nF 1\nQR 3")
        .replace("2 3 0.5", "2 5 0.5");
    let m = read_cbf(&text).expect("reads");
    assert_eq!(m.num_vars(), 6);
    assert_eq!(m.objective().sense, ObjectiveSense::Maximize);
    // x0: L+, integer, and the singleton row −x0 + 4 ≥ 0 → bound x0 ≤ 4.
    assert_eq!(bounds(&m, "x0"), (0.0, 4.0));
    assert_eq!(kind(&m, "x0"), VarKind::Integer);
    assert_eq!(bounds(&m, "x1"), (0.0, INF));
    assert_eq!(bounds(&m, "x2"), (-INF, INF));
    // The QR variable block x3..x5: heads x3, x4 get the implied lower bound 0.
    assert_eq!(bounds(&m, "x3"), (0.0, INF));
    assert_eq!(bounds(&m, "x4"), (0.0, INF));
    let kinds: Vec<(&str, &str)> = m
        .constraints()
        .iter()
        .map(|c| (c.name.as_str(), c.kind.kind_name()))
        .collect();
    assert_eq!(
        kinds,
        [("c1", "linear"), ("cone2", "SOC"), ("vcone3", "RSOC")]
    );
    match &m.constraint_by_name("cone2").expect("cone").kind {
        ConstraintKind::Cone(Cone::SecondOrder { t, entries }) => {
            // rows 2, 3, 4: x2 + 0.5 x5, x0, x1
            let x = [1.0, 2.0, 3.0, 0.0, 0.0, 4.0];
            assert_eq!(t.eval(&x), 5.0);
            assert_eq!(
                entries.iter().map(|e| e.eval(&x)).collect::<Vec<_>>(),
                [1.0, 2.0]
            );
        }
        other => panic!("{other:?}"),
    }
    // Objective x0 − 2 x2 + 0.5.
    assert_eq!(
        m.objective().expr.eval(&[1.0, 0.0, 3.0, 0.0, 0.0, 0.0]),
        -4.5
    );
}

#[test]
fn cbf_errors_name_the_line() {
    let cases = [
        ("VER\n4\n", 2, "version 4"),
        ("VER\n3\nPSDVAR\n1\n2\n", 3, "semidefinite"),
        ("VER\n3\nVAR\n2 1\nF 3\n", 4, "hold 3 entries but 2"),
        (
            "VER\n3\nVAR\n2 1\nF 2\nOBJACOORD\n1\n2 1.0\n",
            8,
            "index 2 out of range",
        ),
        (
            "VER\n3\nVAR\n1 1\nF 1\nOBJACOORD\n3\n0 1\n",
            7,
            "3 entries announced",
        ),
        ("VER\n3\nVAR\n1 1\nX 1\n", 5, "unknown cone domain `X`"),
        (
            "VER\n3\nVAR\n1 1\nF 1\nCON\n1 1\nL+ 1\nACOORD\n1\n0 0 abc\n",
            11,
            "not a number",
        ),
        ("VAR\n1 1\nF 1\n", 1, "no VER"),
        ("VER\n3\nVAR\n1 1\nF 1\nFOO\n", 6, "unknown keyword `FOO`"),
        ("VER\n3\nVAR\n99999999999 1\nF 99999999999\n", 4, "limit"),
    ];
    for (text, line, msg) in cases {
        let (f, l, m) = parse_line(read_cbf(text).unwrap_err());
        assert_eq!((f, l), ("CBF", line), "{text:?}: {m}");
        assert!(m.contains(msg), "{text:?}: `{m}` lacks `{msg}`");
    }
}

#[test]
fn cbf_round_trip_keeps_cones_bounds_and_the_epigraph() {
    let mut m = Model::new("conic");
    let t = m.continuous("t", 0.0, 10.0).expect("t");
    let u = m.continuous("u", -INF, INF).expect("u");
    let v = m.continuous("v", -1.0, 0.0).expect("v");
    let k = m.integer("k", -2.0, 3.0).expect("k");
    let w = m.continuous("w", 0.5, 0.5).expect("w");
    m.add_cone("ball", Cone::soc(t, vec![u - 1.0, v.into(), 2.0 * k]))
        .expect("soc");
    m.add_cone("rot", Cone::rotated_soc(t, w + 1.0, vec![u.into()]))
        .expect("rsoc");
    m.add_constraint("sum", (u + v + k).in_range(-1.0, 2.0))
        .expect("range");
    m.minimize(t + square(LinExpr::from(u) - v) + 2.0 * square(k) + 3.0)
        .expect("objective");
    let text = m.to_cbf().expect("to_cbf");
    let back = read_cbf(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(back.name(), "conic");
    assert_eq!(back.num_vars(), 6);
    for (name, b) in [
        ("t", (0.0, 10.0)),
        ("u", (-INF, INF)),
        ("v", (-1.0, 0.0)),
        ("k", (-2.0, 3.0)),
        ("w", (0.5, 0.5)),
    ] {
        assert_eq!(bounds(&back, name), b, "{name}");
    }
    assert_eq!(kind(&back, "k"), VarKind::Integer);
    // At any point with τ = the quadratic part, both objectives agree and the epigraph cone is
    // tight; the model's cones evaluate the same.
    let x: [f64; 5] = [2.0, 0.3, -0.4, 1.0, 0.5];
    let quad = (x[1] - x[2]).powi(2) + 2.0 * x[3] * x[3];
    let mut y = x.to_vec();
    y.push(quad);
    assert_eq!(back.var_name(back.vars().nth(5).expect("τ")), EPIGRAPH_NAME);
    let want = m.objective().expr.eval(&x);
    assert!((back.objective().expr.eval(&y) - want).abs() < 1e-12);
    // The point violates as many constraints in both models (the cone `ball` here, renamed).
    let names = |v: Vec<modeling::Violation>| -> Vec<String> {
        let mut n: Vec<String> = v.into_iter().map(|v| v.name).collect();
        n.sort();
        n
    };
    assert_eq!(names(m.check_point(&x, 1e-9)), ["ball"]);
    assert_eq!(back.check_point(&y, 1e-9).len(), 1);
    // A feasible point of the original is feasible in the file's model with τ = ½xᵀQx.
    let x: [f64; 5] = [3.0, 1.0, -0.5, 1.0, 0.5];
    assert!(
        m.check_point(&x, 1e-9).is_empty(),
        "{:?}",
        m.check_point(&x, 1e-9)
    );
    let mut y = x.to_vec();
    y.push((x[1] - x[2]).powi(2) + 2.0 * x[3] * x[3]);
    assert!(
        back.check_point(&y, 1e-9).is_empty(),
        "{:?}",
        back.check_point(&y, 1e-9)
    );
    // τ below the quadratic part violates the epigraph cone.
    y[5] -= 0.1;
    let epigraph_cone = back.constraints().last().expect("cone").name.clone();
    assert_eq!(names(back.check_point(&y, 1e-9)), [epigraph_cone]);
    // write ∘ read ∘ write = write ∘ read
    let again = back.to_cbf().expect("to_cbf");
    let back2 = read_cbf(&again).expect("reads");
    assert_eq!(back2.to_cbf().expect("to_cbf"), again);
}

// --------------------------------------------------------------------------- robustness

mod mutations {
    use super::*;
    use proptest::prelude::*;

    const MPS: &str = "NAME b\nROWS\n N obj\n G r\n E e\nCOLUMNS\n \
        MARKER 'MARKER' 'INTORG'\n i obj 1 r 1\n MARKER 'MARKER' 'INTEND'\n x obj 1 r 1 e 1\n\
        RHS\n RHS r 1 e 4\nRANGES\n RNG e -3\nBOUNDS\n UP BND x -2\nQUADOBJ\n x x 2\nENDATA\n";

    /// `text` with up to four edits: a byte replaced by one of the formats' special characters,
    /// deleted, or a line duplicated.
    fn mutate(text: &str, edits: &[(usize, u8, u8)]) -> String {
        let mut b: Vec<u8> = text.bytes().collect();
        const CHARS: &[u8] = b" \n-+:[]^*/<=>0123456789.eEQRLF#\\";
        for &(pos, op, c) in edits {
            if b.is_empty() {
                break;
            }
            let p = pos % b.len();
            match op % 3 {
                0 => b[p] = CHARS[c as usize % CHARS.len()],
                1 => {
                    b.remove(p);
                }
                _ => {
                    let end = b[p..]
                        .iter()
                        .position(|&x| x == b'\n')
                        .map_or(b.len(), |e| p + e);
                    let line: Vec<u8> = b[p..end].to_vec();
                    b.splice(p..p, line);
                }
            }
        }
        String::from_utf8_lossy(&b).into_owned()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]
        /// Mutated files give a model or an error, never a panic.
        #[test]
        fn readers_never_panic(edits in proptest::collection::vec((0usize..4000, 0u8..3, 0u8..64), 1..5)) {
            let _ = read_lp(&mutate(LP, &edits));
            let _ = read_cbf(&mutate(CBF, &edits));
            let _ = read_mps(&mutate(MPS, &edits));
            let _ = read_mps_model(&mutate(MPS, &edits));
        }
    }
}

#[test]
fn lp_reader_accepts_what_highs_writes() {
    // Keywords anywhere on a line, an empty row `c: = 0`, empty `semi` and `sos` sections.
    let m = read_lp("Minimize a subject to a >= 1 bounds a <= 4 end").expect("one line");
    assert_eq!(bounds(&m, "a"), (0.0, 4.0));
    assert_eq!(m.num_constraints(), 1);
    let text = "\\ File written by HiGHS .lp file handler\nmin\n obj: -1 x1 +2 x2\nst\n \
                con1: +1 x1 +1 x2 <= +4\n con2: = +0\nbounds\n x1 = 0\nbin\n x1\ngen\nsemi\nsos\nend\n";
    let m = read_lp(text).expect("HiGHS output");
    assert_eq!(m.num_constraints(), 2);
    assert_eq!(kind(&m, "x1"), VarKind::Binary);
    assert_eq!(bounds(&m, "x1"), (0.0, 0.0));
    match &m.constraint_by_name("con2").expect("row").kind {
        ConstraintKind::Linear(l) => assert_eq!((l.expr.len(), l.lo, l.hi), (0, 0.0, 0.0)),
        other => panic!("{other:?}"),
    }
    // A semi-continuous section with entries is refused.
    let (_, l, msg) = parse_line(read_lp("min\n x\nst\n c: x >= 1\nsemi\n x\nend\n").unwrap_err());
    assert_eq!(l, 5);
    assert!(msg.contains("semi-continuous"), "{msg}");
}

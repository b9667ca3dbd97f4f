//! `Model::check`: a good point has no violations; a point that breaks one construct is reported
//! with that construct's kind, name and amount.

use modeling::{
    Activation, Cone, LinExpr, Model, Segment, SegmentFormulation, Solution, Stats, Status, Var,
};

const INF: f64 = f64::INFINITY;

struct Fixture {
    m: Model,
    x: Var,
    y: Var,
    n: Var,
    z: Var,
    t: Var,
    u: Var,
    v: Var,
    s: Vec<Var>,
    w: Var,
    tau: Var,
}

/// One constraint of every kind.
fn fixture() -> Fixture {
    let mut m = Model::new("check");
    let x = m.continuous("x", 0.0, 4.0).unwrap();
    let y = m.continuous("y", -2.0, 2.0).unwrap();
    let n = m.integer("n", 0.0, 5.0).unwrap();
    let z = m.binary("z").unwrap();
    let t = m.continuous("t", 0.0, 10.0).unwrap();
    let u = m.continuous("u", 0.0, INF).unwrap();
    let v = m.continuous("v", 0.0, INF).unwrap();
    m.add_constraint("cap", (x + y).leq(3.0)).unwrap();
    m.add_constraint("lin", (t + u).leq(5.0)).unwrap();
    m.add_soc("cone", t, vec![x - 1.0, LinExpr::from(y)])
        .unwrap();
    m.add_cone("rcone", Cone::rotated_soc(u, v, vec![LinExpr::from(x)]))
        .unwrap();
    m.add_implication("imp", z, Activation::OnOne, LinExpr::from(x).leq(1.0))
        .unwrap();
    let sel = m
        .add_segment_selection(
            "seg",
            x,
            y,
            &[
                Segment::new(0.0, 2.0, 1.0, -1.0),
                Segment::new(2.0, 4.0, 0.0, 1.0),
            ],
            SegmentFormulation::BigM,
        )
        .unwrap();
    let w = m.add_product("prod", z, x).unwrap();
    let tau = m.add_integer_square("sq", n, 0.0, 5.0).unwrap();
    Fixture {
        m,
        x,
        y,
        n,
        z,
        t,
        u,
        v,
        s: sel.selectors,
        w,
        tau,
    }
}

impl Fixture {
    /// A point satisfying everything.
    fn good(&self) -> Vec<f64> {
        let mut p = vec![0.0; self.m.num_vars()];
        p[self.x.index()] = 0.5;
        p[self.y.index()] = -0.5;
        p[self.n.index()] = 2.0;
        p[self.z.index()] = 1.0;
        p[self.t.index()] = 1.0;
        p[self.u.index()] = 1.0;
        p[self.v.index()] = 1.0;
        p[self.s[0].index()] = 1.0;
        p[self.w.index()] = 0.5;
        p[self.tau.index()] = 4.0;
        p
    }
    fn with(&self, changes: &[(Var, f64)]) -> Vec<f64> {
        let mut p = self.good();
        for &(v, val) in changes {
            p[v.index()] = val;
        }
        p
    }
}

fn solution(values: Vec<f64>) -> Solution {
    Solution {
        status: Status::Optimal,
        values,
        objective: 0.0,
        best_bound: 0.0,
        stats: Stats::default(),
        backend: "test".into(),
    }
}

/// Asserts that the violations at `p` are exactly `expected` (kind, name), with amounts.
#[track_caller]
fn expect(f: &Fixture, p: Vec<f64>, expected: &[(&str, &str, f64)]) {
    let got = f.m.check(&solution(p), 1e-9);
    let mut pairs: Vec<(&str, &str)> = got.iter().map(|v| (v.kind, v.name.as_str())).collect();
    pairs.sort();
    let mut want: Vec<(&str, &str)> = expected.iter().map(|&(k, n, _)| (k, n)).collect();
    want.sort();
    assert_eq!(pairs, want, "violations: {got:?}");
    for &(kind, name, amount) in expected {
        let v = got
            .iter()
            .find(|v| v.kind == kind && v.name == name)
            .unwrap();
        assert!(
            (v.amount - amount).abs() <= 1e-12 * (1.0 + amount.abs()),
            "{kind} `{name}`: amount {} expected {amount}",
            v.amount
        );
        // The display names the kind and the culprit.
        let shown = v.to_string();
        assert!(shown.contains(kind) && shown.contains(name), "{shown}");
    }
}

#[test]
fn good_point_has_no_violations() {
    let f = fixture();
    expect(&f, f.good(), &[]);
    assert!(f.m.check_point(&f.good(), 0.0).is_empty());
}

#[test]
fn bound_violation() {
    let f = fixture();
    // t = 11 > 10 (the cone and `lin` still hold: 11 + 1 > 5 breaks `lin`, so move u too).
    let p = f.with(&[(f.t, 11.0), (f.u, 0.5)]);
    // u = 0.5: rcone needs 2·0.5·1 = 1 ≥ 0.25, fine; lin: 11.5 > 5.
    expect(&f, p, &[("bound", "t", 1.0), ("linear", "lin", 6.5)]);
    // Below a lower bound.
    expect(
        &f,
        f.with(&[(f.v, -1.0)]),
        &[("bound", "v", 1.0), ("RSOC", "rcone", 1.0)],
    );
}

#[test]
fn integrality_violation() {
    let f = fixture();
    // n = 2.5 with tau = 6.25: only integrality (and the integer square's integrality promise).
    expect(
        &f,
        f.with(&[(f.n, 2.5), (f.tau, 6.25)]),
        &[("integrality", "n", 0.5), ("integer-square", "sq", 0.5)],
    );
    // A binary at 0.3 as the indicator: z rounds to 0, the implication is inactive; the product
    // w = z·x is then 0.15 ≠ 0.5.
    expect(
        &f,
        f.with(&[(f.z, 0.3)]),
        &[("integrality", "z", 0.3), ("product", "prod", 0.35)],
    );
}

#[test]
fn linear_violation() {
    let f = fixture();
    expect(&f, f.with(&[(f.u, 4.5)]), &[("linear", "lin", 0.5)]);
}

#[test]
fn soc_violation() {
    let f = fixture();
    // ‖(−0.5, −0.5)‖ = 0.7071 > t = 0.5.
    let amount = 0.5f64.hypot(0.5) - 0.5;
    expect(&f, f.with(&[(f.t, 0.5)]), &[("SOC", "cone", amount)]);
}

#[test]
fn rotated_soc_violation() {
    let f = fixture();
    // 2·u·v = 0.2 < x² = 0.25: violation ‖x‖ − √(2uv).
    let amount = 0.5 - 0.2f64.sqrt();
    expect(&f, f.with(&[(f.v, 0.1)]), &[("RSOC", "rcone", amount)]);
}

#[test]
fn implication_violation() {
    let f = fixture();
    // x = 1.5 on segment 0 (y = 0.5), w = 1.5, u = 2 for the rotated cone: only z ⇒ x ≤ 1 fails.
    let p = f.with(&[(f.x, 1.5), (f.y, 0.5), (f.w, 1.5), (f.u, 2.0)]);
    expect(&f, p.clone(), &[("implication", "imp", 0.5)]);
    // With the indicator off it holds (then w = z·x = 0).
    let mut q = p;
    q[f.z.index()] = 0.0;
    q[f.w.index()] = 0.0;
    expect(&f, q, &[]);
}

#[test]
fn segment_violation() {
    let f = fixture();
    // y = 0 instead of f(0.5) = −0.5.
    expect(&f, f.with(&[(f.y, 0.0)]), &[("segment", "seg", 0.5)]);
    // The wrong selector: x = 0.5 is not in [2, 4].
    expect(
        &f,
        f.with(&[(f.s[0], 0.0), (f.s[1], 1.0)]),
        &[("segment", "seg", 1.5)],
    );
    // No selector at all.
    expect(&f, f.with(&[(f.s[0], 0.0)]), &[("segment", "seg", 1.0)]);
}

#[test]
fn product_violation() {
    let f = fixture();
    expect(&f, f.with(&[(f.w, 0.0)]), &[("product", "prod", 0.5)]);
}

#[test]
fn integer_square_violation() {
    let f = fixture();
    expect(
        &f,
        f.with(&[(f.tau, 3.0)]),
        &[("integer-square", "sq", 1.0)],
    );
}

#[test]
fn tolerance_is_respected() {
    let f = fixture();
    let p = f.with(&[(f.u, 4.0 + 1e-7)]);
    // lin: t + u = 5 + 1e-7, relative to 1 + |5|.
    assert!(f.m.check_point(&p, 1e-6).is_empty());
    assert_eq!(f.m.check_point(&p, 1e-9).len(), 1);
}

#[test]
fn missing_and_non_finite_values() {
    let f = fixture();
    let short = f.m.check(&solution(vec![0.0; 3]), 1e-9);
    assert_eq!(short.len(), 1);
    assert_eq!(short[0].kind, "missing");
    assert!(short[0].name.contains('3'), "{}", short[0].name);
    let p = f.with(&[(f.t, f64::NAN)]);
    let v = f.m.check_point(&p, 1e-9);
    assert!(
        v.iter()
            .any(|v| v.kind == "bound" && v.name == "t" && v.amount == INF),
        "{v:?}"
    );
    assert!(
        v.iter().any(|v| v.kind == "SOC" && v.name == "cone"),
        "{v:?}"
    );
}

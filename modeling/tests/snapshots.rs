//! Text-in, text-out tests: one small model per construct, its canonical dumps compared with the
//! committed insta snapshots in `tests/snapshots/`.
//!
//! Each snapshot holds the declared model (`Model::dump`) followed by the lowered form a backend
//! would receive (`MilpForm::dump`, or `ConicForm::dump` for cones), and for the format tests the
//! LP / MPS text. Regenerate with `INSTA_UPDATE=always cargo test --release -p modeling`, then read
//! every changed `.snap` before committing it.

use modeling::format::{lp::write_lp, mps::write_mps};
use modeling::{
    square, Activation, Cone, ConicForm, LinExpr, MilpForm, Model, Segment, SegmentFormulation,
    VarKind,
};
use std::f64::consts::{FRAC_PI_2, PI};

const INF: f64 = f64::INFINITY;

/// Model dump, then the MILP form.
fn model_and_milp(m: &Model) -> String {
    let milp = MilpForm::from_model(m).expect("lowering to MilpForm");
    format!("{}\n{}", m.dump(), milp.dump())
}

/// Model dump, then the conic form.
fn model_and_conic(m: &Model) -> String {
    let conic = ConicForm::from_model(m).expect("lowering to ConicForm");
    format!("{}\n{}", m.dump(), conic.dump())
}

/// Model dump, the MILP form and the conic form.
fn all_forms(m: &Model) -> String {
    let milp = MilpForm::from_model(m).expect("lowering to MilpForm");
    let conic = ConicForm::from_model(m).expect("lowering to ConicForm");
    format!("{}\n{}\n{}", m.dump(), milp.dump(), conic.dump())
}

/// The saturated-linear cos of FORMULATION.md S3 (θ₀ = 0, three segments), with exactly
/// contiguous breakpoints: every shared end is the same f64.
fn cos_segments() -> Vec<Segment> {
    let a = FRAC_PI_2 - 1.0; // 0.5708
    let b = [-PI - a, -PI + a, -a, a];
    vec![
        Segment::new(b[0], b[1], 0.0, -1.0),
        Segment::new(b[1], b[2], 1.0, FRAC_PI_2),
        Segment::new(b[2], b[3], 0.0, 1.0),
    ]
}

#[test]
fn bounds() {
    let mut m = Model::new("bounds");
    m.continuous("free", -INF, INF).unwrap();
    m.continuous("upper_only", -INF, 5.0).unwrap();
    m.continuous("lower_only", -2.0, INF).unwrap();
    m.continuous("boxed", -1.25, 3.5).unwrap();
    m.continuous("fixed", 1.5, 1.5).unwrap();
    // Integer bounds are rounded inward: [-3.7, 4.2] -> [-3, 4].
    m.integer("n", -3.7, 4.2).unwrap();
    m.integer("n_free", -INF, INF).unwrap();
    m.binary("b").unwrap();
    // Binary bounds are clipped to [0, 1] and rounded: [0.5, 7] -> [1, 1].
    m.add_var("b_fixed", VarKind::Binary, 0.5, 7.0).unwrap();
    insta::assert_snapshot!("bounds", all_forms(&m));
}

#[test]
fn linear() {
    let mut m = Model::new("linear");
    let x = m.continuous("x", 0.0, 10.0).unwrap();
    let y = m.continuous("y", -5.0, 5.0).unwrap();
    let z = m.integer("z", 0.0, 3.0).unwrap();
    // Constants move to the right-hand side: 2x + y - 1 <= 3  ->  2x + y <= 4.
    m.add_constraint("cap", (2.0 * x + y - 1.0).leq(3.0))
        .unwrap();
    m.add_constraint("floor", (x - 0.5 * z).geq(-1.0)).unwrap();
    m.add_constraint("balance[0]", (x + y + z).equals(2.0 * y + 1.0))
        .unwrap();
    m.add_constraint_in("window", "band.x", (x - y).in_range(-2.0, 2.5))
        .unwrap();
    m.minimize(x + 2.0 * y - z + 7.0).unwrap();
    insta::assert_snapshot!("linear", all_forms(&m));
}

#[test]
fn second_order_cone() {
    let mut m = Model::new("soc");
    let x = m.continuous("x", -INF, INF).unwrap();
    let y = m.continuous("y", -INF, INF).unwrap();
    let t = m.continuous("t", 0.0, 10.0).unwrap();
    // ||(x - 1, 2y)|| <= t + 0.5
    m.add_soc("reach", t + 0.5, vec![x - 1.0, 2.0 * y]).unwrap();
    m.minimize(t).unwrap();
    insta::assert_snapshot!("second_order_cone", model_and_conic(&m));
}

#[test]
fn rotated_second_order_cone() {
    let mut m = Model::new("rsoc");
    let u = m.continuous("u", 0.0, INF).unwrap();
    let v = m.continuous("v", 0.0, INF).unwrap();
    let x = m.continuous("x", -3.0, 3.0).unwrap();
    // 2 u v >= ||(x, 1)||^2: the epigraph of x^2 + 1 with v fixed to 1/2 by a row.
    m.add_cone(
        "epi",
        Cone::rotated_soc(u, v, vec![LinExpr::from(x), LinExpr::constant(1.0)]),
    )
    .unwrap();
    m.add_constraint("half", LinExpr::from(v).equals(0.5))
        .unwrap();
    m.minimize(u - x).unwrap();
    insta::assert_snapshot!("rotated_second_order_cone", model_and_conic(&m));
}

#[test]
fn implication_leq() {
    let mut m = Model::new("imp_le");
    // x has no lower bound: a <= implication only needs the upper side of x + 2y - w.
    let x = m.continuous("x", -INF, 10.0).unwrap();
    let y = m.continuous("y", -1.0, 4.0).unwrap();
    let w = m.continuous("w", 0.0, INF).unwrap();
    let z = m.binary("z").unwrap();
    // max(x + 2y - w) = 10 + 8 - 0 = 18, so M+ = 18 - 3 = 15.
    m.add_implication("cap", z, Activation::OnOne, (x + 2.0 * y - w).leq(3.0))
        .unwrap();
    insta::assert_snapshot!("implication_leq", model_and_milp(&m));
}

#[test]
fn implication_geq() {
    let mut m = Model::new("imp_ge");
    let x = m.continuous("x", -2.0, INF).unwrap();
    let y = m.continuous("y", -INF, 3.0).unwrap();
    let z = m.binary("z").unwrap();
    // min(x - y) = -2 - 3 = -5, so M- = 1 - (-5) = 6.
    m.add_implication("floor", z, Activation::OnOne, (x - y).geq(1.0))
        .unwrap();
    insta::assert_snapshot!("implication_geq", model_and_milp(&m));
}

#[test]
fn implication_eq() {
    let mut m = Model::new("imp_eq");
    let x = m.continuous("x", 0.0, 4.0).unwrap();
    let y = m.continuous("y", -1.0, 1.0).unwrap();
    let z = m.binary("z").unwrap();
    // x + y in [-1, 5]; x + y = 2: M+ = 5 - 2 = 3, M- = 2 - (-1) = 3.
    m.add_implication("pin", z, Activation::OnOne, (x + y).equals(2.0))
        .unwrap();
    // A range: 0.5 <= x - y <= 1: M+ = 5 - 1 = 4, M- = 0.5 - (-1) = 1.5.
    m.add_implication("band", z, Activation::OnOne, (x - y).in_range(0.5, 1.0))
        .unwrap();
    insta::assert_snapshot!("implication_eq", model_and_milp(&m));
}

#[test]
fn implication_on_one() {
    let mut m = Model::new("imp_on_one");
    let x = m.continuous("x", 0.0, 8.0).unwrap();
    let z = m.binary("z").unwrap();
    // z = 1 => x <= 2: x + 6 z <= 8 (M+ = 6). An implication that always holds on the box gets
    // M = 0 (clipped): z = 1 => x <= 9 is just x <= 9.
    m.add_implication("tight", z, Activation::OnOne, LinExpr::from(x).leq(2.0))
        .unwrap();
    m.add_implication("slack", z, Activation::OnOne, LinExpr::from(x).leq(9.0))
        .unwrap();
    insta::assert_snapshot!("implication_on_one", model_and_milp(&m));
}

#[test]
fn implication_on_zero() {
    let mut m = Model::new("imp_on_zero");
    let x = m.continuous("x", 0.0, 8.0).unwrap();
    let y = m.continuous("y", 0.0, 8.0).unwrap();
    let z = m.binary("z").unwrap();
    // z = 0 => x <= 2:  x - 6 z <= 2.
    m.add_implication("le", z, Activation::OnZero, LinExpr::from(x).leq(2.0))
        .unwrap();
    // z = 0 => y >= 5:  y + 5 z >= 5.
    m.add_implication("ge", z, Activation::OnZero, LinExpr::from(y).geq(5.0))
        .unwrap();
    // z = 0 => x - y = 1: x - y in [-8, 8], M+ = 7, M- = 9.
    m.add_implication("eq", z, Activation::OnZero, (x - y).equals(1.0))
        .unwrap();
    insta::assert_snapshot!("implication_on_zero", model_and_milp(&m));
}

#[test]
fn implication_explicit_m() {
    let mut m = Model::new("imp_explicit_m");
    // x is unbounded: no M can be derived, so one is given.
    let x = m.continuous("x", -INF, INF).unwrap();
    let z = m.binary("z").unwrap();
    m.add_implication_with_m(
        "le",
        z,
        Activation::OnOne,
        LinExpr::from(x).leq(1.0),
        Some(100.0),
    )
    .unwrap();
    m.add_implication_with_m(
        "eq",
        z,
        Activation::OnZero,
        LinExpr::from(x).equals(-2.0),
        Some(50.0),
    )
    .unwrap();
    insta::assert_snapshot!("implication_explicit_m", model_and_milp(&m));
}

#[test]
fn segment_big_m_cos() {
    let mut m = Model::new("cos_big_m");
    let theta = m.continuous("theta", -PI, PI).unwrap();
    let c = m.continuous("c", -1.0, 1.0).unwrap();
    m.add_segment_selection("cos", theta, c, &cos_segments(), SegmentFormulation::BigM)
        .unwrap();
    insta::assert_snapshot!("segment_big_m_cos", model_and_milp(&m));
}

#[test]
fn segment_convex_combination_cos() {
    let mut m = Model::new("cos_convex_combination");
    let theta = m.continuous("theta", -PI, PI).unwrap();
    let c = m.continuous("c", -1.0, 1.0).unwrap();
    m.add_segment_selection(
        "cos",
        theta,
        c,
        &cos_segments(),
        SegmentFormulation::ConvexCombination,
    )
    .unwrap();
    insta::assert_snapshot!("segment_convex_combination_cos", model_and_milp(&m));
}

#[test]
fn product_binary_binary() {
    let mut m = Model::new("and");
    let a = m.binary("a").unwrap();
    let b = m.binary("b").unwrap();
    let w = m.add_product("ab", a, b).unwrap();
    m.maximize(w - 0.5 * a - 0.5 * b).unwrap();
    insta::assert_snapshot!("product_binary_binary", model_and_milp(&m));
}

#[test]
fn product_binary_continuous() {
    let mut m = Model::new("beta");
    let t = m.binary("T").unwrap();
    let d = m.continuous("delta", -2.0, 3.0).unwrap();
    // The continuous factor first: the binary is found either way.
    let w = m.add_product("beta", d, t).unwrap();
    m.minimize(w).unwrap();
    insta::assert_snapshot!("product_binary_continuous", model_and_milp(&m));
}

#[test]
fn integer_square() {
    let mut m = Model::new("int_square");
    let d = m.binary_vec("d", 2).unwrap();
    // sigma = d0 + d1 in {0, 1, 2}: tau >= sigma, tau >= 3 sigma - 2, tau in [0, 4].
    let tau = m.add_integer_square("tau", d[0] + d[1], 0.0, 2.0).unwrap();
    m.minimize(3.0 * tau - d[0] - d[1]).unwrap();
    insta::assert_snapshot!("integer_square", model_and_milp(&m));
}

#[test]
fn quadratic_objective() {
    let mut m = Model::new("qp");
    let x = m.continuous("x", -INF, INF).unwrap();
    let y = m.continuous("y", -INF, INF).unwrap();
    m.add_constraint("sum", (x + y).geq(1.0)).unwrap();
    // (x - 1)^2 + 2 (x - y)^2 + 3 = 3x^2 - 4xy + 2y^2 - 2x + 4
    m.minimize(square(x - 1.0) + 2.0 * square(x - y) + 3.0)
        .unwrap();
    insta::assert_snapshot!("quadratic_objective", all_forms(&m));
}

#[test]
fn maximisation() {
    let mut m = Model::new("max");
    let x = m.continuous("x", 0.0, 4.0).unwrap();
    let y = m.integer("y", 0.0, 5.0).unwrap();
    m.add_constraint("budget", (x + 2.0 * y).leq(7.0)).unwrap();
    // Concave: maximise 3x + y - x^2 + 1. Stored negated: -3x - y + x^2 - 1.
    m.maximize(3.0 * x + y - square(x) + 1.0).unwrap();
    let milp = MilpForm::from_model(&m).unwrap();
    let text = format!(
        "{}\n{}\n{}\n{}",
        m.dump(),
        milp.dump(),
        ConicForm::from_model(&m).unwrap().dump(),
        write_lp(&milp)
    );
    insta::assert_snapshot!("maximisation", text);
}

/// A small stage-1 look-alike: two footsteps of one leg on a two-region terrain, yaw by the cos
/// segments, a reach cone, an up-step indicator with an exact product, a quadratic objective.
fn footstep_model(with_cone: bool) -> Model {
    let mut m = Model::new("footstep");
    let mut f = Vec::new();
    for j in 0..2 {
        let fx = m.continuous(format!("f[{j}].x"), -1.0, 3.0).unwrap();
        let fy = m.continuous(format!("f[{j}].y"), -1.0, 1.0).unwrap();
        let fz = m.continuous(format!("f[{j}].z"), 0.0, 0.3).unwrap();
        f.push((fx, fy, fz));
    }
    let theta = m.continuous("theta[1]", -PI, PI).unwrap();
    let c = m.continuous("cos[1]", -1.0, 1.0).unwrap();
    m.add_segment_selection(
        "cos_yaw[1]",
        theta,
        c,
        &cos_segments(),
        SegmentFormulation::BigM,
    )
    .unwrap();
    // Start fixed by bounds.
    m.set_bounds(f[0].0, 0.0, 0.0).unwrap();
    m.set_bounds(f[0].1, 0.0, 0.0).unwrap();
    m.set_bounds(f[0].2, 0.0, 0.0).unwrap();
    // Regions: H[r] => footstep 1 in region r (flat ground x <= 1 at z = 0; a step x >= 1.5 at z = 0.2).
    let h = m.binary_vec("H", 2).unwrap();
    let (fx, fy, fz) = f[1];
    m.add_constraint("regions[1]", (h[0] + h[1]).equals(1.0))
        .unwrap();
    m.add_implication(
        "region[0,1].x",
        h[0],
        Activation::OnOne,
        LinExpr::from(fx).leq(1.0),
    )
    .unwrap();
    m.add_implication(
        "region[0,1].z",
        h[0],
        Activation::OnOne,
        LinExpr::from(fz).equals(0.0),
    )
    .unwrap();
    m.add_implication(
        "region[1,1].x",
        h[1],
        Activation::OnOne,
        LinExpr::from(fx).geq(1.5),
    )
    .unwrap();
    m.add_implication(
        "region[1,1].z",
        h[1],
        Activation::OnOne,
        LinExpr::from(fz).equals(0.2),
    )
    .unwrap();
    // Height change indicator: dz = 0 => f1.z - f0.z <= 0.
    let dz = m.binary("dz[1]").unwrap();
    m.add_implication("height[1]", dz, Activation::OnZero, (fz - f[0].2).leq(0.0))
        .unwrap();
    // beta = T * dz with T the gait's phase indicator.
    let t = m.binary("T[1,1]").unwrap();
    let beta = m.add_product("beta[1,1]", t, dz).unwrap();
    m.add_constraint("gait[1]", LinExpr::from(t).equals(1.0))
        .unwrap();
    if with_cone {
        // Reach: ||f1 - f0 - 0.5 (cos, 0)|| <= 1.2, in xy.
        m.add_soc(
            "reach[1]",
            LinExpr::constant(1.2),
            vec![fx - f[0].0 - 0.5 * c, fy - f[0].1],
        )
        .unwrap();
    }
    // Go towards x = 2, keep the yaw small, pay for height changes.
    m.minimize(square(fx - 2.0) + square(fy) + 0.1 * square(theta) + 0.5 * beta)
        .unwrap();
    m
}

#[test]
fn footstep_like_conic() {
    let m = footstep_model(true);
    insta::assert_snapshot!("footstep_like_conic", model_and_conic(&m));
}

#[test]
fn footstep_like_milp() {
    let m = footstep_model(false);
    insta::assert_snapshot!("footstep_like_milp", model_and_milp(&m));
}

/// A MIQP with every row and bound type, for the file writers.
fn writer_model() -> Model {
    let mut m = Model::new("writers");
    let x = m.continuous("x", -INF, INF).unwrap();
    let y = m.continuous("y", -1.0, 2.5).unwrap();
    let u = m.continuous("u", -INF, 4.0).unwrap();
    let v = m.continuous("v", 1.0, INF).unwrap();
    let k = m.integer("k", -2.0, 6.0).unwrap();
    let n = m.integer("n", 0.0, INF).unwrap();
    let b = m.binary("b").unwrap();
    let p = m.continuous("p", 0.25, 0.25).unwrap();
    m.add_constraint("le", (x + 2.0 * y - u).leq(4.0)).unwrap();
    m.add_constraint("ge", (v - 3.0 * k).geq(-1.5)).unwrap();
    m.add_constraint("eq", (x + n + p).equals(0.0)).unwrap();
    m.add_constraint("rng", (y + u + v).in_range(-1.0, 2.0))
        .unwrap();
    m.add_implication("imp", b, Activation::OnOne, (y + k).leq(1.0))
        .unwrap();
    m.minimize(square(x - y) + 0.5 * square(u) + 2.0 * k - b + 1.5)
        .unwrap();
    m
}

#[test]
fn lp_writer() {
    let m = writer_model();
    let milp = MilpForm::from_model(&m).unwrap();
    insta::assert_snapshot!("lp_writer", write_lp(&milp));
}

#[test]
fn mps_writer() {
    let m = writer_model();
    let milp = MilpForm::from_model(&m).unwrap();
    insta::assert_snapshot!("mps_writer", write_mps(&milp));
}

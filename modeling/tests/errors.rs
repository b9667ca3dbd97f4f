//! Every rejected input: the error variant, and a message that names the culprit (variable,
//! constraint, side). Nothing here may panic.

use modeling::{
    square, Activation, Cone, ConicForm, LinExpr, MilpForm, Model, ModelError, Segment,
    SegmentFormulation, VarKind,
};

const INF: f64 = f64::INFINITY;
const NAN: f64 = f64::NAN;

/// Asserts that `msg` contains every one of `parts`.
#[track_caller]
fn names(err: &ModelError, parts: &[&str]) {
    let msg = err.to_string();
    for p in parts {
        assert!(
            msg.contains(p),
            "message `{msg}` should name `{p}` (error {err:?})"
        );
    }
}

// ---------------------------------------------------------------- coefficients

#[test]
fn nan_coefficient_in_constraint() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let y = m.continuous("y", 0.0, 1.0).unwrap();
    let e = m
        .add_constraint("cap[2]", (x + NAN * y).leq(1.0))
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFiniteCoefficient { context, term, value }
            if context == "cap[2]" && term == "y" && value.is_nan()),
        "{e:?}"
    );
    names(&e, &["cap[2]", "`y`", "NaN"]);
    assert_eq!(m.num_constraints(), 0, "a rejected constraint is not added");
}

#[test]
fn infinite_coefficient_in_constraint() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let e = m.add_constraint("row", (INF * x).geq(0.0)).unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFiniteCoefficient { context, term, value }
            if context == "row" && term == "x" && *value == INF),
        "{e:?}"
    );
    names(&e, &["row", "`x`", "inf"]);
    let e = m.add_constraint("neg", (-INF * x).geq(0.0)).unwrap_err();
    assert!(matches!(&e, ModelError::NonFiniteCoefficient { value, .. } if *value == -INF));
}

#[test]
fn nan_coefficient_in_objective() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let e = m.minimize(NAN * x + 1.0).unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFiniteCoefficient { context, term, .. }
            if context == "objective" && term == "x"),
        "{e:?}"
    );
    names(&e, &["objective", "`x`"]);
    // The objective is unchanged by a rejected call.
    assert_eq!(m.objective().expr, Default::default());
}

#[test]
fn infinite_coefficient_in_objective() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let y = m.continuous("y", 0.0, 1.0).unwrap();
    // Linear.
    let e = m.maximize(INF * y).unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFiniteCoefficient { context, term, .. }
        if context == "objective" && term == "y")
    );
    // Quadratic: the term names both variables.
    let mut q = square(x);
    q.add_quad_term(y, x, INF);
    let e = m.minimize(q).unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFiniteCoefficient { context, term, .. }
            if context == "objective" && term == "x*y"),
        "{e:?}"
    );
    names(&e, &["objective", "x*y"]);
    // Constant.
    let e = m.minimize(LinExpr::from(x) + INF).unwrap_err();
    assert!(matches!(&e, ModelError::NonFiniteCoefficient { term, .. } if term == "constant"));
}

#[test]
fn nan_coefficient_in_cone_and_implication() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let t = m.continuous("t", 0.0, 1.0).unwrap();
    let z = m.binary("z").unwrap();
    let e = m.add_soc("cone", t, vec![NAN * x]).unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFiniteCoefficient { context, term, .. }
        if context == "cone" && term == "x")
    );
    let e = m
        .add_implication("imp", z, Activation::OnOne, (INF * x).leq(1.0))
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFiniteCoefficient { context, term, .. }
        if context == "imp" && term == "x")
    );
    names(&e, &["imp", "`x`"]);
}

#[test]
fn nan_right_hand_side() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let e = m
        .add_constraint("rhs", LinExpr::from(x).leq(NAN))
        .unwrap_err();
    assert!(matches!(&e, ModelError::InvalidRange { constraint, .. } if constraint == "rhs"));
    names(&e, &["`rhs`"]);
    // x >= +inf can never hold.
    let e = m
        .add_constraint("ge_inf", LinExpr::from(x).geq(INF))
        .unwrap_err();
    assert!(matches!(&e, ModelError::InvalidRange { constraint, .. } if constraint == "ge_inf"));
}

#[test]
fn empty_range() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let e = m
        .add_constraint("band", LinExpr::from(x).in_range(2.0, 1.0))
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::InvalidRange { constraint, lo, hi }
            if constraint == "band" && *lo == 2.0 && *hi == 1.0),
        "{e:?}"
    );
    names(&e, &["`band`", "[2, 1]"]);
}

// ---------------------------------------------------------------- bounds

#[test]
fn nan_bounds() {
    let mut m = Model::new("t");
    for (lo, hi) in [(NAN, 1.0), (0.0, NAN), (NAN, NAN)] {
        let e = m.continuous("v[0]", lo, hi).unwrap_err();
        assert!(
            matches!(&e, ModelError::InvalidBounds { var, .. } if var == "v[0]"),
            "{e:?}"
        );
        names(&e, &["`v[0]`", "NaN"]);
    }
    assert_eq!(m.num_vars(), 0);
}

#[test]
fn lower_above_upper() {
    let mut m = Model::new("t");
    let e = m.continuous("f[7].x", 2.0, 1.0).unwrap_err();
    assert!(
        matches!(&e, ModelError::InvalidBounds { var, lo, hi }
            if var == "f[7].x" && *lo == 2.0 && *hi == 1.0),
        "{e:?}"
    );
    names(&e, &["`f[7].x`", "[2, 1]"]);
    // Impossible infinite bounds.
    for (lo, hi) in [(INF, INF), (-INF, -INF)] {
        let e = m.continuous("w", lo, hi).unwrap_err();
        assert!(matches!(&e, ModelError::InvalidBounds { var, .. } if var == "w"));
    }
    // An integer variable with no integer in its bounds.
    let e = m.integer("n", 0.2, 0.8).unwrap_err();
    assert!(matches!(&e, ModelError::InvalidBounds { var, .. } if var == "n"));
    // A binary that can be neither 0 nor 1.
    let e = m.add_var("b", VarKind::Binary, 0.2, 0.8).unwrap_err();
    assert!(matches!(&e, ModelError::InvalidBounds { var, .. } if var == "b"));
    // set_bounds validates too, and leaves the bounds unchanged.
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let e = m.set_bounds(x, 3.0, -3.0).unwrap_err();
    assert!(matches!(&e, ModelError::InvalidBounds { var, .. } if var == "x"));
    assert_eq!(m.bounds(x), (0.0, 1.0));
    assert_eq!(m.num_vars(), 1);
}

// ---------------------------------------------------------------- names

#[test]
fn duplicate_variable_name() {
    let mut m = Model::new("t");
    m.continuous("T[3,2]", 0.0, 1.0).unwrap();
    let e = m.binary("T[3,2]").unwrap_err();
    assert!(
        matches!(&e, ModelError::DuplicateName { what, name } if *what == "variable" && name == "T[3,2]"),
        "{e:?}"
    );
    names(&e, &["variable", "`T[3,2]`"]);
    // Vectors collide element by element.
    let e = m.add_var_vec("T", 4, VarKind::Continuous, 0.0, 1.0);
    assert!(e.is_ok(), "T[0..4] does not collide with T[3,2]");
    let e = m.binary_vec("T", 1).unwrap_err();
    assert!(matches!(&e, ModelError::DuplicateName { name, .. } if name == "T[0]"));
}

#[test]
fn duplicate_constraint_name() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let y = m.continuous("y", 0.0, 1.0).unwrap();
    let z = m.binary("z").unwrap();
    m.add_constraint("reach[5].x", LinExpr::from(x).leq(1.0))
        .unwrap();
    let check = |e: ModelError| {
        assert!(
            matches!(&e, ModelError::DuplicateName { what, name }
                if *what == "constraint" && name == "reach[5].x"),
            "{e:?}"
        );
        names(&e, &["constraint", "`reach[5].x`"]);
    };
    check(
        m.add_constraint("reach[5].x", LinExpr::from(y).geq(0.0))
            .unwrap_err(),
    );
    check(
        m.add_soc("reach[5].x", LinExpr::from(x), vec![LinExpr::from(y)])
            .unwrap_err(),
    );
    check(
        m.add_implication(
            "reach[5].x",
            z,
            Activation::OnOne,
            LinExpr::from(x).leq(0.5),
        )
        .unwrap_err(),
    );
    check(
        m.add_segment_selection(
            "reach[5].x",
            x,
            y,
            &[Segment::new(0.0, 1.0, 1.0, 0.0)],
            SegmentFormulation::BigM,
        )
        .unwrap_err(),
    );
    check(m.add_product("reach[5].x", z, x).unwrap_err());
    assert_eq!(m.num_constraints(), 1);
    assert_eq!(m.num_vars(), 3, "failed declarations create no variables");
}

#[test]
fn whitespace_and_empty_names() {
    let mut m = Model::new("t");
    for bad in ["f 1", "tab\tname", "", "new\nline", " lead"] {
        let e = m.continuous(bad, 0.0, 1.0).unwrap_err();
        assert!(
            matches!(&e, ModelError::InvalidName { what, name } if *what == "variable" && name == bad),
            "{e:?}"
        );
        names(&e, &["variable", &format!("`{bad}`")]);
    }
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let z = m.binary("z").unwrap();
    let e = m
        .add_constraint("my row", LinExpr::from(x).leq(1.0))
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::InvalidName { what, name } if *what == "constraint" && name == "my row")
    );
    names(&e, &["constraint", "`my row`"]);
    let e = m
        .add_implication("a b", z, Activation::OnOne, LinExpr::from(x).leq(1.0))
        .unwrap_err();
    assert!(matches!(&e, ModelError::InvalidName { name, .. } if name == "a b"));
    let e = m.add_product("p q", z, x).unwrap_err();
    assert!(matches!(&e, ModelError::InvalidName { name, .. } if name == "p q"));
}

// ---------------------------------------------------------------- foreign variables

#[test]
fn foreign_variable_in_constraint() {
    let mut other = Model::new("other");
    let _o0 = other.continuous("o0", 0.0, 1.0).unwrap();
    let o1 = other.continuous("o1", 0.0, 1.0).unwrap();
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let e = m.add_constraint("mix", (x + o1).leq(1.0)).unwrap_err();
    assert!(
        matches!(&e, ModelError::ForeignVariable { context, index } if context == "mix" && *index == 1),
        "{e:?}"
    );
    names(&e, &["mix", "#1", "another model"]);
    // Same index as a variable of this model: still refused (no silent aliasing).
    let mut m2 = Model::new("t2");
    let _a = m2.continuous("a", 0.0, 1.0).unwrap();
    let _b = m2.continuous("b", 0.0, 1.0).unwrap();
    let e = m2
        .add_constraint("alias", LinExpr::from(o1).leq(1.0))
        .unwrap_err();
    assert!(matches!(&e, ModelError::ForeignVariable { context, .. } if context == "alias"));
    // In a cone.
    let e = m.add_soc("cone", x, vec![LinExpr::from(o1)]).unwrap_err();
    assert!(matches!(&e, ModelError::ForeignVariable { context, .. } if context == "cone"));
    // set_bounds on a foreign handle.
    assert!(matches!(
        m.set_bounds(o1, 0.0, 1.0),
        Err(ModelError::ForeignVariable { .. })
    ));
}

#[test]
fn foreign_variable_in_objective() {
    let mut other = Model::new("other");
    let o = other.continuous("o", 0.0, 1.0).unwrap();
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let e = m.minimize(x + o).unwrap_err();
    assert!(
        matches!(&e, ModelError::ForeignVariable { context, .. } if context == "objective"),
        "{e:?}"
    );
    names(&e, &["objective", "another model"]);
    let e = m.minimize(square(x) + x * o).unwrap_err();
    assert!(matches!(&e, ModelError::ForeignVariable { context, .. } if context == "objective"));
}

#[test]
fn foreign_variable_as_indicator_or_factor() {
    let mut other = Model::new("other");
    let oz = other.binary("oz").unwrap();
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let y = m.continuous("y", 0.0, 1.0).unwrap();
    let e = m
        .add_implication("imp", oz, Activation::OnOne, LinExpr::from(x).leq(0.5))
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::ForeignVariable { context, .. } if context == "imp"),
        "{e:?}"
    );
    names(&e, &["imp"]);
    let e = m.add_product("p", oz, x).unwrap_err();
    assert!(matches!(&e, ModelError::ForeignVariable { context, .. } if context == "p"));
    let e = m
        .add_segment_selection(
            "seg",
            oz,
            y,
            &[Segment::new(0.0, 1.0, 1.0, 0.0)],
            SegmentFormulation::BigM,
        )
        .unwrap_err();
    assert!(matches!(&e, ModelError::ForeignVariable { context, .. } if context == "seg"));
    assert_eq!(m.num_constraints(), 0);
    assert_eq!(m.num_vars(), 2);
}

// ---------------------------------------------------------------- implications

#[test]
fn non_binary_indicator() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let n = m.integer("n", 0.0, 1.0).unwrap();
    for ind in [x, n] {
        let e = m
            .add_implication("imp[0]", ind, Activation::OnOne, LinExpr::from(x).leq(0.5))
            .unwrap_err();
        let name = m.var_name(ind).to_string();
        assert!(
            matches!(&e, ModelError::NotBinary { context, var } if context == "imp[0]" && *var == name),
            "{e:?}"
        );
        names(&e, &["imp[0]", &format!("`{name}`"), "binary"]);
    }
}

#[test]
fn unbounded_implication_positive_coefficient() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let y = m.continuous("y", 0.0, INF).unwrap();
    let z = m.binary("z").unwrap();
    // z ⇒ x + 2y ≤ 1 needs max(x + 2y): y has no upper bound.
    let e = m
        .add_implication("region[3]", z, Activation::OnOne, (x + 2.0 * y).leq(1.0))
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::UnboundedImplication { constraint, var, side }
            if constraint == "region[3]" && var == "y" && *side == "upper"),
        "{e:?}"
    );
    names(&e, &["`region[3]`", "`y`", "upper"]);
    // The ≥ side of the same expression only needs lower bounds, which exist.
    m.add_implication("ok", z, Activation::OnOne, (x + 2.0 * y).geq(1.0))
        .unwrap();
    // An equality needs both sides: fails on y's upper bound.
    let e = m
        .add_implication("eq", z, Activation::OnZero, (x + 2.0 * y).equals(1.0))
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::UnboundedImplication { var, side, .. }
        if var == "y" && *side == "upper")
    );
}

#[test]
fn unbounded_implication_negative_coefficient() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let u = m.continuous("u", -INF, 5.0).unwrap();
    let w = m.continuous("w", 0.0, INF).unwrap();
    let z = m.binary("z").unwrap();
    // max(x − 3u) is +∞ because u has no LOWER bound (negative coefficient).
    let e = m
        .add_implication("neg_le", z, Activation::OnOne, (x - 3.0 * u).leq(1.0))
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::UnboundedImplication { constraint, var, side }
            if constraint == "neg_le" && var == "u" && *side == "lower"),
        "{e:?}"
    );
    names(&e, &["`neg_le`", "`u`", "lower"]);
    // min(x − w) is −∞ because w has no UPPER bound.
    let e = m
        .add_implication("neg_ge", z, Activation::OnOne, (x - w).geq(0.5))
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::UnboundedImplication { constraint, var, side }
            if constraint == "neg_ge" && var == "w" && *side == "upper"),
        "{e:?}"
    );
    names(&e, &["`neg_ge`", "`w`", "upper"]);
    // min(x + u) is −∞ because u has no lower bound.
    let e = m
        .add_implication("pos_ge", z, Activation::OnOne, (x + u).geq(0.5))
        .unwrap_err();
    assert!(
        matches!(&e, ModelError::UnboundedImplication { var, side, .. }
        if var == "u" && *side == "lower")
    );
    // The needed side is bounded in these: accepted.
    m.add_implication("fine1", z, Activation::OnOne, (x - 3.0 * u).geq(1.0))
        .unwrap();
    m.add_implication("fine2", z, Activation::OnOne, (x - w).leq(0.5))
        .unwrap();
    assert_eq!(m.num_constraints(), 2);
}

#[test]
fn unbounded_implication_explicit_m_is_accepted() {
    let mut m = Model::new("t");
    let x = m.continuous("x", -INF, INF).unwrap();
    let z = m.binary("z").unwrap();
    m.add_implication_with_m(
        "imp",
        z,
        Activation::OnOne,
        LinExpr::from(x).leq(1.0),
        Some(10.0),
    )
    .unwrap();
    assert!(MilpForm::from_model(&m).is_ok());
}

#[test]
fn explicit_negative_or_non_finite_m() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let z = m.binary("z").unwrap();
    for bad in [-1.0, NAN, INF, -INF] {
        let e = m
            .add_implication_with_m(
                "imp",
                z,
                Activation::OnOne,
                LinExpr::from(x).leq(0.5),
                Some(bad),
            )
            .unwrap_err();
        assert!(
            matches!(&e, ModelError::InvalidBigM { constraint, m }
                if constraint == "imp" && (m.to_bits() == bad.to_bits())),
            "{e:?}"
        );
        names(&e, &["`imp`"]);
    }
    let e = m
        .add_implication_with_m(
            "imp",
            z,
            Activation::OnOne,
            LinExpr::from(x).leq(0.5),
            Some(-2.5),
        )
        .unwrap_err();
    names(&e, &["`imp`", "-2.5"]);
    assert_eq!(m.num_constraints(), 0);
    // M = 0 is allowed (the implied row then always holds).
    m.add_implication_with_m(
        "zero",
        z,
        Activation::OnOne,
        LinExpr::from(x).leq(0.5),
        Some(0.0),
    )
    .unwrap();
}

// ---------------------------------------------------------------- objective convexity

fn non_convex(e: &ModelError, var_names: &[&str], sense_word: &str) {
    assert!(matches!(e, ModelError::NonConvexObjective { .. }), "{e:?}");
    names(e, var_names);
    names(e, &[sense_word]);
}

#[test]
fn non_convex_bilinear_alone() {
    let mut m = Model::new("t");
    let x = m.continuous("x", -1.0, 1.0).unwrap();
    let y = m.continuous("y", -1.0, 1.0).unwrap();
    let e = m.minimize(x * y).unwrap_err();
    non_convex(&e, &["x", "y"], "minimised");
    let e = m.maximize(x * y).unwrap_err();
    non_convex(&e, &["x", "y"], "maximised");
    // With enough diagonal it is convex: x² + xy + y² is PSD.
    m.minimize(square(x) + x * y + square(y)).unwrap();
    // x² + 2xy + y² = (x+y)² is PSD but singular: accepted.
    m.minimize(square(x + y)).unwrap();
    // x² + 3xy + y² is indefinite.
    let e = m
        .minimize(square(x) + 3.0 * (x * y) + square(y))
        .unwrap_err();
    non_convex(&e, &["x", "y"], "minimised");
}

#[test]
fn non_convex_negative_square_minimised() {
    let mut m = Model::new("t");
    let x = m.continuous("x", -1.0, 1.0).unwrap();
    let y = m.continuous("y", -1.0, 1.0).unwrap();
    let e = m.minimize(-square(x) + y).unwrap_err();
    non_convex(&e, &["x"], "minimised");
    // The offending block is named, not the convex one.
    let e = m.minimize(square(y) - 1.0 * square(x)).unwrap_err();
    non_convex(&e, &["\"x\""], "minimised");
    assert!(!e.to_string().contains("\"y\""), "{e}");
}

#[test]
fn non_convex_square_maximised() {
    let mut m = Model::new("t");
    let x = m.continuous("x", -1.0, 1.0).unwrap();
    let e = m.maximize(square(x)).unwrap_err();
    non_convex(&e, &["x"], "maximised");
    // The concave one is fine.
    m.maximize(-square(x) + x).unwrap();
}

/// The convexity check is skipped only when sense and quadratic part are unchanged: the same
/// square with another linear part is accepted, a changed or re-signed quadratic part is checked.
#[test]
fn a_changed_quadratic_part_is_checked_again() {
    let mut m = Model::new("t");
    let x = m.continuous("x", -1.0, 1.0).unwrap();
    let y = m.continuous("y", -1.0, 1.0).unwrap();
    m.minimize(square(x) + square(y) + x).unwrap();
    m.minimize(square(x) + square(y) - 3.0 * y + 2.0).unwrap();
    assert_eq!(m.objective().expr.linear().constant_term(), 2.0);
    let e = m.maximize(square(x) + square(y)).unwrap_err();
    non_convex(&e, &["x"], "maximised");
    let e = m.minimize(square(x) - square(y)).unwrap_err();
    non_convex(&e, &["y"], "minimised");
    // The rejected objectives left the last accepted one in place.
    assert_eq!(m.objective().expr.linear().constant_term(), 2.0);
}

// ---------------------------------------------------------------- segment selection

fn seg_model() -> (Model, modeling::Var, modeling::Var) {
    let mut m = Model::new("t");
    let x = m.continuous("x", -10.0, 10.0).unwrap();
    let y = m.continuous("y", -10.0, 10.0).unwrap();
    (m, x, y)
}

#[track_caller]
fn invalid_segments(e: &ModelError, name: &str, words: &[&str]) {
    assert!(
        matches!(e, ModelError::InvalidSegments { context, .. } if context == name),
        "{e:?}"
    );
    names(e, &[&format!("`{name}`")]);
    names(e, words);
}

#[test]
fn segments_empty() {
    for f in [
        SegmentFormulation::BigM,
        SegmentFormulation::ConvexCombination,
    ] {
        let (mut m, x, y) = seg_model();
        let e = m.add_segment_selection("cos[3]", x, y, &[], f).unwrap_err();
        invalid_segments(&e, "cos[3]", &["at least one segment"]);
        assert_eq!(m.num_vars(), 2);
    }
}

#[test]
fn segments_overlapping_or_unsorted() {
    for f in [
        SegmentFormulation::BigM,
        SegmentFormulation::ConvexCombination,
    ] {
        let (mut m, x, y) = seg_model();
        let segs = [
            Segment::new(0.0, 2.0, 1.0, 0.0),
            Segment::new(1.0, 3.0, 1.0, 0.0),
        ];
        let e = m.add_segment_selection("pl", x, y, &segs, f).unwrap_err();
        invalid_segments(&e, "pl", &["segments 0 and 1", "overlap"]);
        let segs = [
            Segment::new(2.0, 3.0, 1.0, 0.0),
            Segment::new(0.0, 1.0, 1.0, 0.0),
        ];
        let e = m.add_segment_selection("pl", x, y, &segs, f).unwrap_err();
        invalid_segments(&e, "pl", &["not sorted"]);
        // lo > hi within one segment.
        let segs = [Segment::new(1.0, 0.0, 1.0, 0.0)];
        let e = m.add_segment_selection("pl", x, y, &segs, f).unwrap_err();
        invalid_segments(&e, "pl", &["segment 0", "lo 1 > hi 0"]);
        assert_eq!(m.num_vars(), 2);
        assert_eq!(m.num_constraints(), 0);
    }
}

#[test]
fn segments_non_finite() {
    let bad = [
        Segment::new(NAN, 1.0, 1.0, 0.0),
        Segment::new(0.0, INF, 1.0, 0.0),
        Segment::new(-INF, 1.0, 1.0, 0.0),
        Segment::new(0.0, 1.0, NAN, 0.0),
        Segment::new(0.0, 1.0, 1.0, INF),
    ];
    for f in [
        SegmentFormulation::BigM,
        SegmentFormulation::ConvexCombination,
    ] {
        for s in bad {
            let (mut m, x, y) = seg_model();
            let segs = [Segment::new(-1.0, 0.0, 1.0, 0.0), s];
            let e = m.add_segment_selection("pl", x, y, &segs, f).unwrap_err();
            invalid_segments(&e, "pl", &["segment 1", "non-finite"]);
        }
    }
}

#[test]
fn segments_discontinuous_for_convex_combination() {
    let (mut m, x, y) = seg_model();
    // A jump of 0.5 at x = 1.
    let segs = [
        Segment::new(0.0, 1.0, 1.0, 0.0),
        Segment::new(1.0, 2.0, 1.0, 0.5),
    ];
    let e = m
        .add_segment_selection("jump", x, y, &segs, SegmentFormulation::ConvexCombination)
        .unwrap_err();
    invalid_segments(
        &e,
        "jump",
        &["continuous", "jump 0.5", "x = 1", "segments 0 and 1"],
    );
    // A gap.
    let segs = [
        Segment::new(0.0, 1.0, 1.0, 0.0),
        Segment::new(1.5, 2.0, 1.0, 0.0),
    ];
    let e = m
        .add_segment_selection("gap", x, y, &segs, SegmentFormulation::ConvexCombination)
        .unwrap_err();
    invalid_segments(&e, "gap", &["contiguous", "gap between 0 and 1"]);
    assert_eq!(m.num_vars(), 2);
    // The big-M formulation accepts both (a PL function may jump or have holes).
    m.add_segment_selection(
        "jump",
        x,
        y,
        &[
            Segment::new(0.0, 1.0, 1.0, 0.0),
            Segment::new(1.0, 2.0, 1.0, 0.5),
        ],
        SegmentFormulation::BigM,
    )
    .unwrap();
    m.add_segment_selection(
        "gap",
        x,
        y,
        &[
            Segment::new(0.0, 1.0, 1.0, 0.0),
            Segment::new(1.5, 2.0, 1.0, 0.0),
        ],
        SegmentFormulation::BigM,
    )
    .unwrap();
}

#[test]
fn segment_failure_leaves_no_variables() {
    let (mut m, x, y) = seg_model();
    // The weight name clashes with an existing variable: the declaration fails after the
    // selectors `pl.s[k]` were created.
    m.continuous("pl.w[0]", 0.0, 1.0).unwrap();
    let before = m.num_vars();
    let e = m
        .add_segment_selection(
            "pl",
            x,
            y,
            &[Segment::new(0.0, 1.0, 1.0, 0.0)],
            SegmentFormulation::ConvexCombination,
        )
        .unwrap_err();
    assert!(matches!(&e, ModelError::DuplicateName { name, .. } if name == "pl.w[0]"));
    assert_eq!(m.num_vars(), before, "vars: {:?}", m.dump());
    // And the same name can then be declared properly.
    assert!(m.var_by_name("pl.s[0]").is_err());
}

// ---------------------------------------------------------------- products

#[test]
fn unbounded_product_factor() {
    let mut m = Model::new("t");
    let a = m.binary("a").unwrap();
    let up = m.continuous("up", 0.0, INF).unwrap();
    let down = m.continuous("down", -INF, 0.0).unwrap();
    for (v, name) in [(up, "up"), (down, "down")] {
        let e = m.add_product("beta[1,2]", a, v).unwrap_err();
        assert!(
            matches!(&e, ModelError::UnboundedProduct { context, var } if context == "beta[1,2]" && var == name),
            "{e:?}"
        );
        names(&e, &["`beta[1,2]`", &format!("`{name}`"), "finite"]);
    }
    let n = m.integer("n", 0.0, INF).unwrap();
    let e = m.add_product("p", n, a).unwrap_err();
    assert!(matches!(&e, ModelError::UnboundedProduct { var, .. } if var == "n"));
    assert_eq!(m.num_vars(), 4, "no product variable left behind");
}

#[test]
fn product_without_binary_factor() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let n = m.integer("n", 0.0, 1.0).unwrap();
    let e = m.add_product("xn", x, n).unwrap_err();
    assert!(
        matches!(&e, ModelError::NotBinary { context, var } if context == "xn" && var == "x"),
        "{e:?}"
    );
    names(&e, &["xn", "`x`", "binary"]);
}

// ---------------------------------------------------------------- cones and lowering

#[test]
fn empty_cone() {
    let mut m = Model::new("t");
    let t = m.continuous("t", 0.0, 1.0).unwrap();
    let u = m.continuous("u", 0.0, 1.0).unwrap();
    let e = m.add_soc("soc[1]", t, vec![]).unwrap_err();
    assert!(
        matches!(&e, ModelError::InvalidCone { context, .. } if context == "soc[1]"),
        "{e:?}"
    );
    names(&e, &["`soc[1]`", "at least one entry"]);
    let e = m
        .add_cone("rsoc", Cone::rotated_soc(t, u, vec![]))
        .unwrap_err();
    assert!(matches!(&e, ModelError::InvalidCone { context, .. } if context == "rsoc"));
    assert_eq!(m.num_constraints(), 0);
}

#[test]
fn cone_lowered_to_milp_form() {
    let mut m = Model::new("t");
    let x = m.continuous("x", -1.0, 1.0).unwrap();
    let t = m.continuous("t", 0.0, 2.0).unwrap();
    m.add_constraint("lin", (x + t).leq(1.0)).unwrap();
    m.add_soc("reach[4]", t, vec![LinExpr::from(x)]).unwrap();
    let e = MilpForm::from_model(&m).unwrap_err();
    assert!(
        matches!(&e, ModelError::Lowering { form, .. } if *form == "MilpForm"),
        "{e:?}"
    );
    names(&e, &["MilpForm", "`reach[4]`", "ConicForm"]);
    // The writers refuse it the same way; the conic form takes it.
    assert!(matches!(m.to_lp(), Err(ModelError::Lowering { .. })));
    assert!(matches!(m.to_mps(), Err(ModelError::Lowering { .. })));
    assert!(ConicForm::from_model(&m).is_ok());
}

// ---------------------------------------------------------------- integer squares

#[test]
fn integer_square_bad_ranges() {
    let mut m = Model::new("t");
    let d = m.binary_vec("d", 2).unwrap();
    for (lo, hi) in [
        (0.0, INF),
        (NAN, 2.0),
        (3.0, 1.0),
        (0.2, 0.8),
        (0.0, 5000.0),
    ] {
        let e = m.add_integer_square("sq", d[0] + d[1], lo, hi).unwrap_err();
        assert!(
            matches!(&e, ModelError::InvalidIntegerSquare { context, .. } if context == "sq"),
            "[{lo}, {hi}]: {e:?}"
        );
        names(&e, &["`sq`"]);
    }
    assert_eq!(m.num_vars(), 2);
    let e = m
        .add_integer_square("sq", NAN * d[0], 0.0, 1.0)
        .unwrap_err();
    assert!(matches!(&e, ModelError::NonFiniteCoefficient { context, .. } if context == "sq"));
}

#[test]
fn integer_square_error_message_says_integer_square() {
    let mut m = Model::new("t");
    let d = m.binary("d").unwrap();
    let e = m.add_integer_square("sq", d, 3.0, 1.0).unwrap_err();
    let msg = e.to_string();
    assert!(
        !msg.contains("segment selection"),
        "an integer square is not a segment selection: `{msg}`"
    );
}

#[test]
fn integer_square_huge_range_is_rejected() {
    let mut m = Model::new("t");
    let x = m.continuous("x", -1.0, 1.0).unwrap();
    // ceil(-1e19) saturates to i64::MIN; `h - l` then overflows (wraps in release builds, so the
    // span check passes) and lowering would try to emit ~2^63 secant rows.
    let r = m.add_integer_square("sq", x, -1e19, 0.0);
    assert!(
        matches!(r, Err(ModelError::InvalidIntegerSquare { .. })),
        "expected a range error, got {r:?}"
    );
}

#[test]
fn infinite_factor_on_quadratic_term_names_the_term() {
    let mut m = Model::new("t");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let y = m.continuous("y", 0.0, 1.0).unwrap();
    // Scaling multiplies the zero constant by inf (NaN), and the linear part is validated first.
    let e = m.minimize((x * y) * INF).unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFiniteCoefficient { term, .. } if term == "x*y"),
        "{e:?}"
    );
}

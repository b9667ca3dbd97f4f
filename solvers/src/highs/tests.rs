//! Unit tests of the HiGHS backend and its wrapper: hand-computed optima, statuses, refusals,
//! files written by HiGHS and MPS files written by `modeling` read back by HiGHS.

use super::*;
use crate::relaxation::RelaxationFactory;
use modeling::format::mps::write_mps;
use modeling::{square, Cone, LinExpr, Model, Options, Solver, Status, VarKind};
use std::path::PathBuf;

const TOL: f64 = 1e-6;

fn opts() -> Options {
    Options::default()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= TOL * (1.0 + b.abs())
}

/// Solves with HiGHS, asserts the status, and checks the point in the original model.
fn solve_ok(m: &Model, options: &Options) -> Solution {
    let s = Highs.solve(m, options).expect("HiGHS solves the model");
    assert_eq!(s.status, Status::Optimal, "{}", m.name());
    assert_eq!(s.backend, "highs");
    assert_eq!(s.values.len(), m.num_vars());
    let v = m.check(&s, 1e-6);
    assert!(v.is_empty(), "{}: violations {v:?}", m.name());
    assert!(
        close(m.objective_value(&s.values), s.objective),
        "{}: reported objective {} vs evaluated {}",
        m.name(),
        s.objective,
        m.objective_value(&s.values)
    );
    s
}

fn temp_path(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("strider-highs-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

/// max 3x + 2y  s.t.  x + y ≤ 4, x + 3y ≤ 6, 0 ≤ x ≤ 3, y ≥ 0  →  (3, 1), 11.
fn lp_max() -> Model {
    let mut m = Model::new("lp_max");
    let x = m.continuous("x", 0.0, 3.0).unwrap();
    let y = m.continuous("y", 0.0, f64::INFINITY).unwrap();
    m.add_constraint("c1", (x + y).leq(4.0)).unwrap();
    m.add_constraint("c2", (x + 3.0 * y).leq(6.0)).unwrap();
    m.maximize(3.0 * x + 2.0 * y).unwrap();
    m
}

/// min x + y + 10  s.t.  2 ≤ x + 2y ≤ 6 (range), 3x + y ≥ 3, x, y ≥ 0  →  (0.8, 0.6), 11.4.
fn lp_range() -> Model {
    let mut m = Model::new("lp_range");
    let x = m.continuous("x", 0.0, f64::INFINITY).unwrap();
    let y = m.continuous("y", 0.0, f64::INFINITY).unwrap();
    m.add_constraint("r", (x + 2.0 * y).in_range(2.0, 6.0))
        .unwrap();
    m.add_constraint("g", (3.0 * x + y).geq(3.0)).unwrap();
    m.minimize(x + y + 10.0).unwrap();
    m
}

/// max 5x + 4y  s.t.  6x + 4y ≤ 24, x + 2y ≤ 6, x, y ∈ {0..10}  →  (4, 0), 20 (LP bound 21).
fn milp_max() -> Model {
    let mut m = Model::new("milp_max");
    let x = m.integer("x", 0.0, 10.0).unwrap();
    let y = m.integer("y", 0.0, 10.0).unwrap();
    m.add_constraint("w", (6.0 * x + 4.0 * y).leq(24.0))
        .unwrap();
    m.add_constraint("v", (x + 2.0 * y).leq(6.0)).unwrap();
    m.maximize(5.0 * x + 4.0 * y).unwrap();
    m
}

/// min x² + xy + y² − 3x  s.t.  y ≥ 0  →  (1.5, 0), −2.25 (the cross term is active).
fn qp_cross() -> Model {
    let mut m = Model::new("qp_cross");
    let x = m.continuous("x", f64::NEG_INFINITY, f64::INFINITY).unwrap();
    let y = m.continuous("y", 0.0, f64::INFINITY).unwrap();
    m.minimize(square(x) + x * y + square(y) - 3.0 * x).unwrap();
    m
}

/// max 3 − (x−1)² − (y−2)²  s.t.  x + y ≤ 2  →  (0.5, 1.5), 2.5.
fn qp_max() -> Model {
    let mut m = Model::new("qp_max");
    let x = m.continuous("x", f64::NEG_INFINITY, f64::INFINITY).unwrap();
    let y = m.continuous("y", f64::NEG_INFINITY, f64::INFINITY).unwrap();
    m.add_constraint("cap", (x + y).leq(2.0)).unwrap();
    m.maximize(modeling::QuadExpr::from(3.0) - square(x - 1.0) - square(y - 2.0))
        .unwrap();
    m
}

/// min (x − 0.4)² + (y − 2.6)² with x binary, y integer in [0, 5]: an MIQP, optimum (0, 3), 0.32.
fn miqp() -> Model {
    let mut m = Model::new("miqp");
    let x = m.binary("x").unwrap();
    let y = m.integer("y", 0.0, 5.0).unwrap();
    m.add_constraint("link", (x + y).leq(4.0)).unwrap();
    m.minimize(square(x - 0.4) + square(y - 2.6)).unwrap();
    m
}

#[test]
fn lp_maximisation_optimum_and_point() {
    let m = lp_max();
    let s = solve_ok(&m, &opts());
    assert!(close(s.objective, 11.0), "{}", s.objective);
    assert!(close(s.best_bound, 11.0));
    assert!(
        close(s.values[0], 3.0) && close(s.values[1], 1.0),
        "{:?}",
        s.values
    );
    assert_eq!(s.stats.nodes, 0);
    assert!(s.stats.seconds >= 0.0);
}

#[test]
fn lp_with_range_row_and_offset() {
    let m = lp_range();
    let s = solve_ok(&m, &opts());
    assert!(close(s.objective, 11.4), "{}", s.objective);
    assert!(
        close(s.values[0], 0.8) && close(s.values[1], 0.6),
        "{:?}",
        s.values
    );
}

#[test]
fn milp_maximisation_optimum_bound_and_point() {
    let m = milp_max();
    let s = solve_ok(&m, &opts());
    assert!(close(s.objective, 20.0), "{}", s.objective);
    assert_eq!(s.values, vec![4.0, 0.0]);
    // A maximisation's bound lies above its objective, within the gap.
    assert!(s.best_bound >= s.objective - 1e-6, "bound {}", s.best_bound);
    assert!(s.gap() <= 1e-4, "gap {}", s.gap());
    // The relaxation asked for explicitly: the LP optimum (3, 1.5), 21.
    let r = solve_relaxed(&m);
    assert!(close(r.objective, 21.0), "{}", r.objective);
}

#[test]
fn qp_with_cross_term_uses_half_xqx_convention() {
    let m = qp_cross();
    let s = solve_ok(&m, &opts());
    assert!(close(s.objective, -2.25), "{}", s.objective);
    assert!(
        (s.values[0] - 1.5).abs() < 1e-5 && s.values[1].abs() < 1e-5,
        "{:?}",
        s.values
    );
    assert!(s.stats.solver_iterations > 0);
}

#[test]
fn qp_maximisation_restores_sign() {
    let m = qp_max();
    let s = solve_ok(&m, &opts());
    assert!(close(s.objective, 2.5), "{}", s.objective);
    assert!((s.values[0] - 0.5).abs() < 1e-5 && (s.values[1] - 1.5).abs() < 1e-5);
}

#[test]
fn infeasible_lp_and_milp() {
    for kind in [VarKind::Continuous, VarKind::Integer] {
        let mut m = Model::new("infeasible");
        let x = m.add_var("x", kind, 0.0, 1.0).unwrap();
        let y = m.add_var("y", kind, 0.0, 1.0).unwrap();
        m.add_constraint("big", (x + y).geq(5.0)).unwrap();
        m.minimize(x + y).unwrap();
        let s = Highs.solve(&m, &opts()).unwrap();
        assert_eq!(s.status, Status::Infeasible, "{kind:?}");
        assert!(!s.has_point());
    }
    // Integer infeasible although the relaxation is feasible: 2x + 2y = 3.
    let mut m = Model::new("parity");
    let x = m.integer("x", 0.0, 5.0).unwrap();
    let y = m.integer("y", 0.0, 5.0).unwrap();
    m.add_constraint("odd", (2.0 * x + 2.0 * y).equals(3.0))
        .unwrap();
    m.minimize(x).unwrap();
    assert_eq!(Highs.solve(&m, &opts()).unwrap().status, Status::Infeasible);
}

#[test]
fn unbounded_lp_milp_and_qp() {
    for kind in [VarKind::Continuous, VarKind::Integer] {
        let mut m = Model::new("unbounded");
        let x = m.add_var("x", kind, 0.0, f64::INFINITY).unwrap();
        let y = m.add_var("y", kind, 0.0, f64::INFINITY).unwrap();
        m.add_constraint("d", (x - y).leq(1.0)).unwrap();
        m.minimize(-1.0 * x).unwrap();
        let s = Highs.solve(&m, &opts()).unwrap();
        assert_eq!(s.status, Status::Unbounded, "{kind:?}");
        assert!(!s.has_point());
    }
    let mut m = Model::new("unbounded_qp");
    let x = m.continuous("x", f64::NEG_INFINITY, f64::INFINITY).unwrap();
    let y = m.continuous("y", 0.0, f64::INFINITY).unwrap();
    m.minimize(square(x) - y).unwrap();
    assert_eq!(Highs.solve(&m, &opts()).unwrap().status, Status::Unbounded);
}

#[test]
fn miqp_is_refused_with_the_alternatives_named() {
    let m = miqp();
    match Highs.solve(&m, &opts()) {
        Err(SolveError::Unsupported {
            backend,
            class,
            hint,
        }) => {
            assert_eq!(backend, "highs");
            assert_eq!(class, ProblemClass::Miqp);
            assert!(hint.contains("BranchAndBound"), "{hint}");
            assert!(hint.contains("OuterApproximation"), "{hint}");
        }
        other => panic!("expected Unsupported, got {other:?}"),
    }
    // The continuous relaxation is a QP HiGHS solves: (0.4, 2.6), 0.
    let s = solve_relaxed(&m);
    assert!(s.objective.abs() < 1e-6, "{}", s.objective);
    assert!((s.values[0] - 0.4).abs() < 1e-5 && (s.values[1] - 2.6).abs() < 1e-5);
}

/// A relaxed solve: the point satisfies everything but integrality.
fn solve_relaxed(m: &Model) -> Solution {
    let s = Highs.solve(m, &opts().relax_integrality(true)).unwrap();
    assert_eq!(s.status, Status::Optimal);
    let v = m.check(&s, 1e-6);
    assert!(v.iter().all(|v| v.kind == "integrality"), "{v:?}");
    s
}

#[test]
fn cones_are_refused() {
    let mut m = Model::new("socp");
    let t = m.continuous("t", 0.0, 10.0).unwrap();
    let x = m.continuous("x", -1.0, 1.0).unwrap();
    m.add_cone("c", Cone::soc(t, vec![x - 0.5])).unwrap();
    m.minimize(t).unwrap();
    for relax in [false, true] {
        let e = Highs
            .solve(&m, &opts().relax_integrality(relax))
            .unwrap_err();
        let text = e.to_string();
        assert!(matches!(e, SolveError::Unsupported { .. }), "{text}");
        assert!(
            text.contains("Clarabel") && text.contains("BranchAndBound"),
            "{text}"
        );
    }
    let z = m.binary("z").unwrap();
    m.add_constraint("zt", (t - z).geq(0.0)).unwrap();
    let e = Highs.solve(&m, &opts()).unwrap_err();
    assert!(
        matches!(&e, SolveError::Unsupported { class: ProblemClass::Misocp, hint, .. }
            if hint.contains("OuterApproximation")),
        "{e}"
    );
}

#[test]
fn capabilities_and_name() {
    assert_eq!(Highs.name(), "highs");
    let c = Highs.capabilities();
    for k in [ProblemClass::Lp, ProblemClass::Milp, ProblemClass::Qp] {
        assert!(c.supports(k));
    }
    for k in [ProblemClass::Miqp, ProblemClass::Socp, ProblemClass::Misocp] {
        assert!(!c.supports(k));
    }
}

#[test]
fn fixed_variables_and_equality_rows() {
    // x fixed by equal bounds, y by an equality row: min 2x + 3y + z, z ≥ x + y − 1.
    let mut m = Model::new("fixed");
    let x = m.continuous("x", 2.0, 2.0).unwrap();
    let y = m.continuous("y", 0.0, 10.0).unwrap();
    let z = m.continuous("z", f64::NEG_INFINITY, f64::INFINITY).unwrap();
    m.add_constraint("e", (x + y).equals(5.0)).unwrap();
    m.add_constraint("zlow", (z - x - y).geq(-1.0)).unwrap();
    m.minimize(2.0 * x + 3.0 * y + z).unwrap();
    let s = solve_ok(&m, &opts());
    assert!(close(s.objective, 4.0 + 9.0 + 4.0), "{}", s.objective);
    assert_eq!(s.values.len(), 3);
}

#[test]
fn model_without_variables() {
    let mut m = Model::new("empty");
    m.minimize(modeling::LinExpr::constant(7.0)).unwrap();
    let s = Highs.solve(&m, &opts()).unwrap();
    assert_eq!(s.status, Status::Optimal);
    assert_eq!(s.objective, 7.0);
}

#[test]
fn zero_time_limit_reports_time_limit_on_a_milp() {
    // 40-item knapsack; with no time at all HiGHS stops before proving anything.
    let mut m = Model::new("knap40");
    let xs = m.binary_vec("x", 40).unwrap();
    let mut w = modeling::LinExpr::new();
    let mut v = modeling::LinExpr::new();
    for (k, &x) in xs.iter().enumerate() {
        let kf = k as f64;
        w += (10.0 + (kf * 7.3) % 13.0) * x;
        v += (11.0 + (kf * 5.1) % 17.0) * x;
    }
    m.add_constraint("cap", w.leq(200.0)).unwrap();
    m.maximize(v).unwrap();
    let s = Highs.solve(&m, &opts().time_limit(0.0)).unwrap();
    assert_eq!(s.status, Status::TimeLimit);
    if s.has_point() {
        assert!(m.check(&s, 1e-6).is_empty());
    }
    // And without a limit it is solved to optimality.
    let full = solve_ok(&m, &opts());
    assert!(full.objective > 0.0);
}

#[test]
fn invalid_options_are_refused_before_highs_sees_them() {
    let e = Highs.solve(&lp_max(), &opts().rel_gap(-1.0)).unwrap_err();
    match e {
        SolveError::InvalidSetting { owner, field, .. } => {
            assert_eq!(owner, "options");
            assert_eq!(field, "rel_gap");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn thread_count_changes_on_one_thread_are_accepted() {
    // HiGHS's scheduler is per OS thread; the wrapper resets it when the count changes.
    let m = milp_max();
    for threads in [1, 2, 1] {
        let s = solve_ok(&m, &opts().threads(threads));
        assert!(close(s.objective, 20.0));
    }
}

// ------------------------------------------------------------------ files

#[test]
fn write_model_uses_real_names_in_mps_and_lp() {
    let mut m = Model::new("named");
    let a = m.continuous("leg[0].x", 0.0, 4.0).unwrap();
    let b = m.integer("T[3,2]", 0.0, 5.0).unwrap();
    m.add_constraint("reach[1].x", (a + 2.0 * b).leq(7.0))
        .unwrap();
    m.add_constraint("cap", (a - b).geq(-3.0)).unwrap();
    m.maximize(a + b).unwrap();
    for (ext, names) in [
        ("mps", ["leg[0].x", "T[3,2]", "reach[1].x", "cap"]),
        ("lp", ["leg(0).x", "T(3,2)", "reach(1).x", "cap"]),
    ] {
        let p = temp_path(&format!("named.{ext}"));
        Highs::write_model(&m, &p).unwrap();
        let text = std::fs::read_to_string(&p).unwrap();
        for name in names {
            assert!(text.contains(name), "{ext} file lacks `{name}`:\n{text}");
        }
        // Read back by HiGHS: same optimum (the file keeps the maximisation).
        let direct = solve_ok(&m, &opts());
        let back = Highs::read_and_solve_file(&p, &opts()).unwrap();
        assert_eq!(back.status, Status::Optimal);
        assert!(
            close(back.objective, direct.objective),
            "{ext}: {}",
            back.objective
        );
    }
    let e = Highs::write_model(&m, temp_path("named.unknown-extension")).unwrap_err();
    assert!(matches!(e, SolveError::Backend { .. }), "{e}");
}

/// Writes `m` with `modeling`'s MPS writer, reads it with HiGHS, and compares optima. The file
/// holds the minimisation form, so a maximised model's file optimum is the negated objective.
fn mps_round_trip(m: &Model, expected: f64) {
    let form = MilpForm::from_model(m).unwrap();
    let p = temp_path(&format!("{}.mps", m.name()));
    std::fs::write(&p, write_mps(&form)).unwrap();
    let direct = Highs.solve(m, &opts()).unwrap();
    assert!(close(direct.objective, expected), "{}", direct.objective);
    let back = Highs::read_and_solve_file(&p, &opts()).unwrap();
    assert_eq!(back.status, Status::Optimal, "{}", m.name());
    let sign = if form.negated { -1.0 } else { 1.0 };
    assert!(
        close(sign * back.objective, direct.objective),
        "{}: file {} vs direct {}",
        m.name(),
        back.objective,
        direct.objective
    );
    // Same point, column for column, and HiGHS finds the columns by their real names.
    let mut h = HighsModel::new().unwrap();
    h.read_model(&p).unwrap();
    for (j, name) in form.col_names.iter().enumerate() {
        assert_eq!(h.col_index(name), Some(j), "{name}");
    }
    for (i, name) in form.row_names.iter().enumerate() {
        assert_eq!(h.row_index(name), Some(i), "{name}");
    }
    assert_eq!(back.values.len(), m.num_vars());
    let v = m.check_point(&back.values, 1e-6);
    assert!(v.is_empty(), "{v:?}");
}

#[test]
fn mps_round_trip_lp_milp_qp() {
    mps_round_trip(&lp_range(), 11.4);
    mps_round_trip(&lp_max(), 11.0);
    mps_round_trip(&milp_max(), 20.0);
    mps_round_trip(&qp_cross(), -2.25);
    mps_round_trip(&qp_max(), 2.5);
    // A MILP with a range row, a free column, a fixed one and general integers.
    let mut m = Model::new("mixed");
    let x = m.integer("x", -3.0, 3.0).unwrap();
    let y = m.continuous("y", f64::NEG_INFINITY, f64::INFINITY).unwrap();
    let z = m.continuous("z", 1.5, 1.5).unwrap();
    let b = m.binary("b").unwrap();
    m.add_constraint("r", (x + y).in_range(-2.0, 2.5)).unwrap();
    m.add_constraint("s", (y - 2.0 * x + b).geq(0.5)).unwrap();
    m.add_constraint("t", (y + z).leq(3.0)).unwrap();
    m.minimize(2.0 * x - y + z + 3.0 * b - 1.0).unwrap();
    // Hand check: z = 1.5 so y ≤ 1.5; objective 2x − y + 3b + 0.5, so b = 0, y = 1.5 and x as
    // small as allowed: x = −3 (r needs y ≥ 1, s needs y ≥ −5.5) → −6 − 1.5 + 0.5 = −7.
    mps_round_trip(&m, -7.0);
}

#[test]
fn reading_a_missing_file_is_an_error() {
    let e = Highs::read_and_solve_file(temp_path("does-not-exist.mps"), &opts()).unwrap_err();
    assert!(e.to_string().contains("does-not-exist.mps"), "{e}");
}

// ------------------------------------------------------------------ wrapper

#[test]
fn wrapper_warm_start_rows_bounds_and_columns() {
    let m = lp_max();
    let form = MilpForm::from_model(&m).unwrap();
    let mut h = HighsModel::new().unwrap();
    h.pass_form(&form, true).unwrap();
    assert_eq!(h.run().unwrap(), ModelStatus::Optimal);
    assert!(close(h.objective_value(), -11.0));
    // Cut y ≤ 0.5 (a new row): optimum (3, 0.5), 10.
    let r = h
        .add_rows(&[(f64::NEG_INFINITY, 0.5, &[(1, 1.0)][..])])
        .unwrap();
    assert_eq!(r, 2);
    assert_eq!(h.run().unwrap(), ModelStatus::Optimal);
    assert!(close(h.objective_value(), -10.0));
    let (x, rows) = h.primal_solution().unwrap();
    assert!(close(x[0], 3.0) && close(x[1], 0.5));
    assert_eq!(rows.len(), 3);
    assert!(close(rows[2], 0.5));
    // Bounds x ∈ [0, 1]: optimum (1, 0.5), 4.
    h.change_col_bounds(&[0], &[0.0], &[1.0]).unwrap();
    assert_eq!(h.run().unwrap(), ModelStatus::Optimal);
    assert!(close(h.objective_value(), -4.0));
    // A new column w ∈ [0, 2] with cost −5 entering row c1: x + y + w ≤ 4 → w = 2, x = 1, y = 0.5.
    let c = h.add_cols(&[(-5.0, 0.0, 2.0, &[(0, 1.0)][..])]).unwrap();
    assert_eq!(c, 2);
    assert_eq!(h.run().unwrap(), ModelStatus::Optimal);
    assert!(close(h.objective_value(), -14.0), "{}", h.objective_value());
    // Delete the cut: y can grow: x + y + w ≤ 4 and x + 3y ≤ 6 with x ≤ 1, w ≤ 2: y = 1, obj −3−2−10.
    h.delete_rows(&[2]).unwrap();
    assert_eq!(h.run().unwrap(), ModelStatus::Optimal);
    assert!(close(h.objective_value(), -15.0), "{}", h.objective_value());
    // Bad input is an error, not a crash.
    assert!(h.add_rows(&[(0.0, 1.0, &[(99, 1.0)][..])]).is_err());
    assert!(h
        .change_col_bounds(&[0, 0], &[0.0, 0.0], &[1.0, 1.0])
        .is_err());
    assert!(h.set_all_col_bounds(&[0.0], &[1.0]).is_err());
    assert!(h.set_int_option("no_such_option", 1).is_err());
    assert!(h.set_solution(&[1.0]).is_err());
}

#[test]
fn wrapper_rejects_malformed_forms() {
    let mut form = MilpForm::from_model(&lp_max()).unwrap();
    form.col_hi.pop();
    let mut h = HighsModel::new().unwrap();
    let e = h.pass_form(&form, true).unwrap_err();
    assert!(e.message.contains("col_hi"), "{e}");
    let mut form = MilpForm::from_model(&lp_max()).unwrap();
    form.a.row_idx[0] = 7;
    assert!(h.pass_form(&form, true).is_err());
    let mut form = MilpForm::from_model(&qp_cross()).unwrap();
    form.q.push((1, 0, 1.0));
    assert!(h.pass_form(&form, true).is_err());
}

#[test]
fn mip_incumbent_and_integrality_changes() {
    let m = milp_max();
    let form = MilpForm::from_model(&m).unwrap();
    let mut h = HighsModel::new().unwrap();
    h.pass_form(&form, false).unwrap();
    assert!(!h.is_integer(0).unwrap());
    assert_eq!(h.run().unwrap(), ModelStatus::Optimal);
    assert!(close(h.objective_value(), -21.0));
    h.set_integrality(0, true).unwrap();
    h.set_integrality(1, true).unwrap();
    assert!(h.is_integer(1).unwrap());
    h.set_solution(&[3.0, 1.0]).unwrap();
    assert_eq!(h.run().unwrap(), ModelStatus::Optimal);
    assert!(close(h.objective_value(), -20.0));
    assert!(close(h.mip_dual_bound().unwrap(), -20.0));
}

#[test]
fn relaxations_follow_node_bounds() {
    let m = milp_max();
    let lowered = modeling::lower(&m).unwrap();
    let mut r = HighsRelaxations::new().build(&lowered).unwrap();
    let root = r.solve(&[0.0, 0.0], &[10.0, 10.0]);
    assert_eq!(root.status, crate::relaxation::RelaxStatus::Optimal);
    assert!(close(root.objective, -21.0), "{}", root.objective);
    assert!(close(root.x[0], 3.0) && close(root.x[1], 1.5));
    // Branch y ≤ 1: (3.333.., 1), −20.666..; then x ≥ 4: (4, 0), −20.
    let down = r.solve(&[0.0, 0.0], &[10.0, 1.0]);
    assert!(
        close(down.objective, -(5.0 * 10.0 / 3.0 + 4.0)),
        "{}",
        down.objective
    );
    let leaf = r.solve(&[4.0, 0.0], &[10.0, 1.0]);
    assert!(close(leaf.objective, -20.0));
    let dead = r.solve(&[5.0, 0.0], &[10.0, 10.0]);
    assert_eq!(dead.status, crate::relaxation::RelaxStatus::Infeasible);
    // QP relaxations work too; cones are refused.
    let mut q = HighsRelaxations::new()
        .build(&modeling::lower(&miqp()).unwrap())
        .unwrap();
    let root = q.solve(&[0.0, 0.0], &[1.0, 5.0]);
    assert!(root.objective.abs() < 1e-6, "{}", root.objective);
    let fixed = q.solve(&[1.0, 3.0], &[1.0, 3.0]);
    assert!(close(fixed.objective, 0.36 + 0.16), "{}", fixed.objective);
    let mut c = Model::new("cone");
    let t = c.continuous("t", 0.0, 1.0).unwrap();
    c.add_cone("k", Cone::soc(t, vec![t - 0.5])).unwrap();
    assert!(HighsRelaxations::new()
        .build(&modeling::lower(&c).unwrap())
        .is_err());
}

#[test]
fn lp_file_names_are_legal_and_unique() {
    let names: Vec<String> = ["T[1]", "T(1)", "cap#bigM-upper", "a+b"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(
        super::lp_file_names(&names),
        vec!["T(1)", "T(1)~2", "cap#bigM_upper", "a_b"]
    );
}

#[test]
fn solve_form_refuses_miqp_forms_and_solves_the_others() {
    let form = MilpForm::from_model(&miqp()).unwrap();
    let e = Highs.solve_form(&form, &opts()).unwrap_err();
    assert!(e.to_string().contains("OuterApproximation"), "{e}");
    let s = Highs
        .solve_form(&form, &opts().relax_integrality(true))
        .unwrap();
    assert!(s.objective.abs() < 1e-6);
    let s = Highs
        .solve_form(&MilpForm::from_model(&milp_max()).unwrap(), &opts())
        .unwrap();
    assert!(close(s.objective, 20.0));
}

/// Guards: the HiGHS backend reported HiGHS's `Optimal` without checking the gap under the
/// workspace's one definition (`modeling::gap_closed`): an open gap is `AlmostOptimal`.
#[test]
fn optimal_is_reported_only_with_the_gap_closed() {
    let o = Options::default().rel_gap(1e-4).abs_gap(1e-6);
    assert_eq!(
        crate::common::termination::certified(Status::Optimal, 10.0, Some(10.0 - 5e-4), &o),
        Status::Optimal
    );
    assert_eq!(
        crate::common::termination::certified(Status::Optimal, 10.0, Some(9.9), &o),
        Status::AlmostOptimal
    );
    // |ub| < 1: HiGHS's |ub|-relative gap is stricter than ours, so its optimum stays optimal.
    assert_eq!(
        crate::common::termination::certified(Status::Optimal, 0.01, Some(0.01 - 5e-5), &o),
        Status::Optimal
    );
    assert_eq!(
        crate::common::termination::certified(Status::TimeLimit, 10.0, Some(0.0), &o),
        Status::TimeLimit
    );
}

/// A deadline in the past interrupts a MIP run through the callback: `TimeLimit`, quickly.
#[test]
fn deadline_callback_interrupts_a_mip() -> Result<(), Box<dyn std::error::Error>> {
    let mut m = Model::new("split");
    let x = m.binary_vec("x", 30)?;
    let mut g = 7u64;
    for i in 0..4 {
        let a: Vec<f64> = (0..30)
            .map(|_| {
                g = g
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((g >> 33) % 100) as f64
            })
            .collect();
        let rhs = (a.iter().sum::<f64>() / 2.0).floor();
        m.add_constraint(
            format!("r{i}"),
            modeling::sum(x.iter().zip(&a).map(|(&v, &c)| c * v)).equals(rhs),
        )?;
    }
    m.minimize(modeling::sum(x.iter().map(|&v| LinExpr::from(v))))?;
    let form = modeling::MilpForm::from_model(&m)?;
    let mut h = HighsModel::new()?;
    h.pass_form(&form, true)?;
    h.set_deadline(Some(
        std::time::Instant::now() + std::time::Duration::from_millis(200),
    ))?;
    let t = std::time::Instant::now();
    let status = h.run()?;
    let secs = t.elapsed().as_secs_f64();
    println!("interrupted after {secs:.3} s: {status}");
    assert_eq!(status, ModelStatus::Interrupt);
    assert!(secs < 2.0, "{secs}");
    Ok(())
}

/// A 24-item, 3-row multi-knapsack relaxation (maximised, so its minimisation form is
/// `−Σ v x`), deterministic coefficients.
fn knapsack() -> modeling::Lowered {
    let mut m = Model::new("knapsack");
    let n = 24;
    let x: Vec<_> = (0..n)
        .map(|j| m.continuous(format!("x{j}"), 0.0, 1.0).unwrap())
        .collect();
    for r in 0..3 {
        let mut row = LinExpr::from(0.0);
        for (j, &v) in x.iter().enumerate() {
            row += ((7 * j + 11 * r) % 13 + 1) as f64 * v;
        }
        m.add_constraint(format!("cap{r}"), row.leq(40.0)).unwrap();
    }
    let mut value = LinExpr::from(0.0);
    for (j, &v) in x.iter().enumerate() {
        value += ((5 * j) % 17 + 2) as f64 * v;
    }
    m.maximize(value).unwrap();
    modeling::lower(&m).unwrap()
}

/// With a cutoff, a node whose value is above it is cut off with a bound in `[cutoff,
/// value]`, and one below it answers exactly as without a cutoff.
#[test]
fn relaxations_stop_at_the_cutoff_with_a_valid_bound() {
    use crate::relaxation::RelaxStatus;
    let l = knapsack();
    let n = l.columns.len();
    let mut plain = HighsRelaxations::new().build(&l).unwrap();
    let mut cut = HighsRelaxations::new().build(&l).unwrap();
    let (lo, hi) = (vec![0.0; n], vec![1.0; n]);
    let root = plain.solve(&lo, &hi);
    assert_eq!(root.status, RelaxStatus::Optimal);
    assert_eq!(cut.solve(&lo, &hi).status, RelaxStatus::Optimal);
    let mut cut_off = 0;
    for k in 0..12 {
        // Flip two items of the root's answer: a node above the root.
        let (mut l2, mut h2) = (lo.clone(), hi.clone());
        for j in [(3 * k) % n, (3 * k + 7) % n] {
            if root.x[j] > 0.5 {
                h2[j] = 0.0;
            } else {
                l2[j] = 1.0;
            }
        }
        let want = plain.solve(&l2, &h2);
        assert_eq!(want.status, RelaxStatus::Optimal, "box {k}");
        // Half-way between the root and the node: the node is above the cutoff.
        let cutoff = if k % 2 == 0 {
            0.5 * (root.objective + want.objective)
        } else {
            want.objective + 1.0
        };
        cut.set_cutoff(cutoff);
        let got = cut.solve(&l2, &h2);
        match got.status {
            RelaxStatus::CutOff => {
                assert!(want.objective > cutoff, "box {k}: cut off below the cutoff");
                assert!(got.bound >= cutoff && got.bound <= want.objective + 1e-9);
                cut_off += 1;
            }
            RelaxStatus::Optimal => assert!(close(got.objective, want.objective), "box {k}"),
            ref s => panic!("box {k}: {s:?}"),
        }
    }
    assert!(cut_off > 0, "no node was cut off");
}

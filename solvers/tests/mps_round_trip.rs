//! MPS round trip: every library problem without cones (LP, MILP, QP and MIQP) and a set of random
//! MILPs is written with `modeling::format::mps::write_mps(&MilpForm::from_model(&m)?)` and read
//! back with `read_mps`:
//!
//! - the matrices are the same: `c`, the Hessian triplets `q`, the offset, the `A` triplets, row
//!   and column bounds, integrality, row and column names (a maximised model is stored negated,
//!   and the file minimises that negated objective, so the read-back form is a minimisation with
//!   the same `c`, `q`, `offset`);
//! - writing the read-back form again gives the same file (comment lines aside);
//! - HiGHS reads the file itself (`Highs::read_and_solve_file`) and finds the same optimum as the
//!   model solved directly with `Highs` (and as the library's known optimum), for every class
//!   HiGHS claims (LP, MILP, QP) — the file's objective is the model's with the sign of the
//!   stored minimisation form;
//! - the read-back `MilpForm`, rebuilt as a `Model`, also solves to the same optimum.

use crate::problems;

use modeling::format::mps::{read_mps, write_mps};
use modeling::{
    CscMatrix, LinExpr, MilpForm, Model, ObjectiveSense, Options, QuadExpr, Solver, Status, VarKind,
};
use problems::{library, random, Expect};
use std::path::PathBuf;

fn triplets(a: &CscMatrix) -> Vec<(usize, usize, f64)> {
    let mut t = Vec::new();
    for j in 0..a.col_ptr.len().saturating_sub(1) {
        for k in a.col_ptr[j]..a.col_ptr[j + 1] {
            t.push((a.row_idx[k], j, a.values[k]));
        }
    }
    t.sort_by_key(|x| (x.0, x.1));
    t
}

/// Same matrices, bounds, integrality and names.
fn assert_same_form(name: &str, a: &MilpForm, b: &MilpForm) {
    assert_eq!(a.col_names, b.col_names, "{name}: column names");
    assert_eq!(a.row_names, b.row_names, "{name}: row names");
    assert_eq!(a.c, b.c, "{name}: c");
    assert_eq!(a.q, b.q, "{name}: Hessian triplets");
    assert_eq!(a.offset, b.offset, "{name}: offset");
    assert_eq!(triplets(&a.a), triplets(&b.a), "{name}: A triplets");
    assert_eq!(a.row_lo, b.row_lo, "{name}: row lower sides");
    assert_eq!(a.row_hi, b.row_hi, "{name}: row upper sides");
    assert_eq!(a.col_lo, b.col_lo, "{name}: column lower bounds");
    assert_eq!(a.col_hi, b.col_hi, "{name}: column upper bounds");
    assert_eq!(a.integrality, b.integrality, "{name}: integrality");
    assert!(!b.negated, "{name}: the file is a minimisation");
}

fn without_comments(s: &str) -> Vec<&str> {
    s.lines().filter(|l| !l.starts_with('*')).collect()
}

/// A model equal to `form` (minimisation of `cᵀx + ½xᵀQx + offset`).
fn model_of(form: &MilpForm) -> Model {
    let mut m = Model::new(format!("{}_read", form.name));
    let vars: Vec<_> = (0..form.num_cols())
        .map(|j| {
            let kind = if form.integrality[j] {
                VarKind::Integer
            } else {
                VarKind::Continuous
            };
            m.add_var(
                form.col_names[j].clone(),
                kind,
                form.col_lo[j],
                form.col_hi[j],
            )
            .expect("column")
        })
        .collect();
    let mut rows: Vec<LinExpr> = vec![LinExpr::new(); form.num_rows()];
    for (i, j, v) in triplets(&form.a) {
        rows[i].add_term(vars[j], v);
    }
    for (i, e) in rows.into_iter().enumerate() {
        m.add_constraint(
            form.row_names[i].clone(),
            e.in_range(form.row_lo[i], form.row_hi[i]),
        )
        .expect("row");
    }
    let mut obj = QuadExpr::from(LinExpr::constant(form.offset));
    for (j, &c) in form.c.iter().enumerate() {
        obj += c * vars[j];
    }
    for &(i, j, q) in &form.q {
        let k = if i == j { 0.5 * q } else { q };
        obj.add_quad_term(vars[i], vars[j], k);
    }
    m.minimize(obj).expect("objective");
    m
}

fn temp_file(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("strider_mps_{}_{name}.mps", std::process::id()))
}

/// Round-trips `m`; returns the written text and the read-back form.
fn round_trip(m: &Model) -> (String, MilpForm) {
    let form = MilpForm::from_model(m).expect("lowering");
    let text = write_mps(&form);
    assert_eq!(
        m.to_mps().expect("to_mps"),
        text,
        "{}: Model::to_mps",
        m.name()
    );
    let back = read_mps(&text).unwrap_or_else(|e| panic!("{}: read_mps: {e}", m.name()));
    assert_same_form(m.name(), &form, &back);
    let again = write_mps(&back);
    assert_eq!(
        without_comments(&text),
        without_comments(&again),
        "{}: write(read(write(m))) differs from write(m)",
        m.name()
    );
    (text, back)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1.0)
}

/// Solves `m` directly, the file through HiGHS's reader, and the read-back form as a model;
/// all three (and `expected`, when given) must agree. Returns the direct objective.
fn compare_solves(m: &Model, text: &str, back: &MilpForm, expected: Option<Expect>) -> Status {
    let opts = Options::default();
    let tol = if m.has_integers() { 1e-4 } else { 1e-6 };
    let direct = solvers::Highs::new()
        .solve(m, &opts)
        .unwrap_or_else(|e| panic!("{}: direct solve: {e}", m.name()));
    let path = temp_file(m.name());
    std::fs::write(&path, text).expect("write temp file");
    let from_file = solvers::Highs::read_and_solve_file(&path, &opts);
    let _ = std::fs::remove_file(&path);
    let from_file =
        from_file.unwrap_or_else(|e| panic!("{}: HiGHS reading the file: {e}", m.name()));
    let rebuilt = solvers::Highs::new()
        .solve(&model_of(back), &opts)
        .unwrap_or_else(|e| panic!("{}: rebuilt solve: {e}", m.name()));
    let sign = if m.objective().sense == ObjectiveSense::Maximize {
        -1.0
    } else {
        1.0
    };
    let same_status = |s: Status| {
        s == direct.status
            || (matches!(direct.status, Status::Infeasible | Status::Unbounded)
                && s == Status::InfeasibleOrUnbounded)
    };
    assert!(
        same_status(from_file.status),
        "{}: direct {} vs file {}",
        m.name(),
        direct.status,
        from_file.status
    );
    assert!(
        same_status(rebuilt.status),
        "{}: direct {} vs rebuilt {}",
        m.name(),
        direct.status,
        rebuilt.status
    );
    if direct.status == Status::Optimal {
        assert!(
            close(from_file.objective, sign * direct.objective, tol),
            "{}: file optimum {} vs direct {} (sign {sign})",
            m.name(),
            from_file.objective,
            direct.objective
        );
        assert!(
            close(rebuilt.objective, sign * direct.objective, tol),
            "{}: rebuilt optimum {} vs direct {}",
            m.name(),
            rebuilt.objective,
            direct.objective
        );
        assert_eq!(
            from_file.values.len(),
            m.num_vars(),
            "{}: file columns",
            m.name()
        );
        let v = m.check_point(&from_file.values, 1e-6);
        assert!(
            v.is_empty(),
            "{}: the file's solution violates the model: {v:?}",
            m.name()
        );
    }
    if let Some(Expect::Optimal(want)) = expected {
        assert_eq!(direct.status, Status::Optimal, "{}", m.name());
        assert!(
            close(direct.objective, want, tol),
            "{}: {} vs the known {want}",
            m.name(),
            direct.objective
        );
    }
    direct.status
}

#[test]
fn library_problems_round_trip_and_solve_the_same() {
    let highs = solvers::Highs::new();
    let mut solved = 0;
    let mut written = 0;
    for p in library() {
        let class = p.model.class();
        if matches!(
            class,
            modeling::ProblemClass::Socp | modeling::ProblemClass::Misocp
        ) {
            assert!(MilpForm::from_model(&p.model).is_err(), "{}: cones", p.name);
            continue;
        }
        let (text, back) = round_trip(&p.model);
        written += 1;
        if highs.capabilities().supports(class) {
            compare_solves(&p.model, &text, &back, Some(p.expect));
            solved += 1;
        }
    }
    assert!(written >= 25, "{written} problems written");
    assert!(solved >= 20, "{solved} problems solved through files");
}

#[test]
fn random_milps_round_trip_and_solve_the_same() {
    for seed in 0..30u64 {
        let inst = random::milp(1000 + seed, 3, 3, 4);
        let m = inst.model(None).expect("model");
        let (text, back) = round_trip(&m);
        let st = compare_solves(&m, &text, &back, None);
        assert_eq!(
            st,
            Status::Optimal,
            "{}: feasible by construction",
            m.name()
        );
    }
}

#[test]
fn random_miqps_round_trip() {
    for seed in 0..30u64 {
        let inst = random::miqp(2000 + seed, 3, 4);
        let m = inst.model(None).expect("model");
        let (_, back) = round_trip(&m);
        assert!(!back.q.is_empty(), "{}: the Hessian survives", m.name());
    }
}

/// The LP writer's output (names made LP-safe) read by HiGHS's LP reader solves to the same
/// optimum as the model passed directly, for every library problem HiGHS takes.
#[test]
fn library_problems_written_as_lp_solve_the_same_in_highs() {
    let highs = solvers::Highs::new();
    let opts = Options::default();
    let mut solved = 0;
    for p in library() {
        let class = p.model.class();
        if !highs.capabilities().supports(class) {
            continue;
        }
        let direct = highs
            .solve(&p.model, &opts)
            .unwrap_or_else(|e| panic!("{}: direct solve: {e}", p.name));
        let text = p
            .model
            .to_lp()
            .unwrap_or_else(|e| panic!("{}: to_lp: {e}", p.name));
        let path =
            std::env::temp_dir().join(format!("strider_lp_{}_{}.lp", std::process::id(), p.name));
        std::fs::write(&path, &text).expect("write LP file");
        let from_file = solvers::Highs::read_and_solve_file(&path, &opts)
            .unwrap_or_else(|e| panic!("{}: HiGHS reading the LP file: {e}\n{text}", p.name));
        let _ = std::fs::remove_file(&path);
        assert_eq!(direct.status, from_file.status, "{}: status", p.name);
        if direct.status == Status::Optimal {
            // The file holds the minimisation form: a maximised model's optimum comes back negated.
            let sign = if MilpForm::from_model(&p.model)
                .map(|f| f.negated)
                .unwrap_or(false)
            {
                -1.0
            } else {
                1.0
            };
            let tol = if p.model.has_integers() { 1e-4 } else { 1e-6 };
            assert!(
                close(direct.objective, sign * from_file.objective, tol),
                "{}: direct {} vs LP file {}",
                p.name,
                direct.objective,
                sign * from_file.objective
            );
        }
        solved += 1;
    }
    assert!(solved >= 20, "{solved} problems solved through LP files");
}

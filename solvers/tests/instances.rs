//! Public benchmark instances (`instances/`, sources, licences and known optima in
//! `instances/README.md`) and format round trips through every backend.
//!
//! - `every_backend_matches_the_known_optimum_on_every_fast_instance`: each fast instance is read
//!   by its reader (MPS, LP, CBF) and solved by **every backend whose capabilities claim the
//!   model's class**; each must report the known status and, when optimal, the known optimum
//!   within 1e-6 relative, and its point must pass `Model::check` (1e-6) in the model read.
//! - `slow_milp_instances` (`#[ignore]`, a campaign: `cargo test --release -p solvers --test
//!   instances -- --ignored`): the larger MIPLIB 3 instances with a 120 s limit per solve; prints a
//!   table and asserts that every solve that claims optimality has the known optimum.
//! - MPS instances written as CPLEX LP by `Model::to_lp` and read back by `read_lp` give the same
//!   lowered form (names included; columns matched by name, an LP file orders them by first
//!   appearance), and HiGHS reading the LP file itself finds the known optimum;
//!   written as CBF and read back, HiGHS finds the known optimum again.
//! - CBF instances written by `Model::to_cbf` and read back solve to the known result.
//! - Every problem of the conformance library survives a CBF round trip (MIQPs and QPs through
//!   the epigraph cone) and, without cones, an LP round trip with identical lowered forms; the
//!   read-back models solve to the library's known optimum.

use crate::problems;

use modeling::format::cbf::read_cbf;
use modeling::format::lp::read_lp;
use modeling::format::{read_model, FileFormat};
use modeling::{CscMatrix, MilpForm, Model, Options, ProblemClass, Solver, Status};
use problems::{library, Expect};
use std::path::PathBuf;

const REL: f64 = 1e-6;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../instances")
}

struct Instance {
    file: &'static str,
    class: ProblemClass,
    expect: Expect,
}

const fn inst(file: &'static str, class: ProblemClass, expect: Expect) -> Instance {
    Instance {
        file,
        class,
        expect,
    }
}

use Expect::{Infeasible, Optimal, Unbounded};
use ProblemClass::{Lp, Milp, Misocp, Qp};

/// The fast set: every claiming backend solves each in well under a second or two.
fn fast() -> Vec<Instance> {
    vec![
        inst("mps/afiro.mps", Lp, Optimal(-464.75314286)),
        inst("mps/adlittle.mps", Lp, Optimal(225494.96316)),
        inst("mps/avgas.mps", Lp, Optimal(-7.75)),
        inst("mps/small_mip.mps", Milp, Optimal(3.2368421)),
        inst("mps/flugpl.mps", Milp, Optimal(1201500.0)),
        inst("mps/qjh_quadobj.mps", Qp, Optimal(-5.25)),
        inst("mps/qjh_qmatrix.mps", Qp, Optimal(-5.25)),
        inst("lp/qjh.lp", Qp, Optimal(-5.25)),
        inst("cbf/soc_optimal.cbf", Misocp, Optimal(-9.0)),
        inst("cbf/socrot_optimal.cbf", Misocp, Optimal(-9.0)),
        inst(
            "cbf/soc_equality.cbf",
            Misocp,
            Optimal(-std::f64::consts::SQRT_2),
        ),
        inst(
            "cbf/soc_zero.cbf",
            Misocp,
            Optimal(-std::f64::consts::SQRT_2),
        ),
        inst("cbf/soc_infeasible.cbf", Misocp, Infeasible),
        inst("cbf/socrot_infeasible.cbf", Misocp, Infeasible),
        inst("cbf/soc_infeas_bin.cbf", Misocp, Infeasible),
        inst("cbf/soc_unbounded.cbf", Misocp, Unbounded),
    ]
}

fn slow() -> Vec<Instance> {
    vec![
        inst("mps/egout.mps", Milp, Optimal(568.1007)),
        inst("mps/lseu.mps", Milp, Optimal(1120.0)),
        inst("mps/gt2.mps", Milp, Optimal(21166.0)),
        inst("mps/rgn.mps", Milp, Optimal(82.19999924)),
        inst("mps/bell5.mps", Milp, Optimal(8966406.49152)),
        inst("mps/p0548.mps", Milp, Optimal(8691.0)),
        inst("mps/dcmulti.mps", Milp, Optimal(188182.0)),
    ]
}

fn backends() -> Vec<Box<dyn Solver>> {
    vec![
        Box::new(solvers::Highs::new()),
        Box::new(solvers::Clarabel::new()),
        Box::new(solvers::BranchAndBound::new()),
        Box::new(solvers::OuterApproximation::new()),
        Box::new(solvers::GoodLp::new()),
    ]
}

fn read(file: &str) -> Model {
    let path = dir().join(file);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
    let format = FileFormat::from_path(&path).expect("known extension");
    read_model(&text, format).unwrap_or_else(|e| panic!("{file}: {e}"))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= REL * a.abs().max(b.abs()).max(1.0)
}

/// Checks one answer against the expectation; `Err` with a message when it differs.
fn judge(model: &Model, name: &str, s: &modeling::Solution, expect: Expect) -> Result<(), String> {
    match expect {
        Optimal(want) => {
            if s.status != Status::Optimal {
                return Err(format!("{name}: status {} (want optimal)", s.status));
            }
            if !close(s.objective, want) {
                return Err(format!("{name}: objective {} (want {want})", s.objective));
            }
            let v = model.check(s, 1e-6);
            if !v.is_empty() {
                return Err(format!("{name}: the point violates the model: {}", v[0]));
            }
        }
        Infeasible => {
            if !matches!(s.status, Status::Infeasible | Status::InfeasibleOrUnbounded) {
                return Err(format!("{name}: status {} (want infeasible)", s.status));
            }
        }
        Unbounded => {
            if !matches!(s.status, Status::Unbounded | Status::InfeasibleOrUnbounded) {
                return Err(format!("{name}: status {} (want unbounded)", s.status));
            }
        }
    }
    Ok(())
}

#[test]
fn every_backend_matches_the_known_optimum_on_every_fast_instance() {
    let mut failures = Vec::new();
    let mut solves = 0;
    for i in fast() {
        let model = read(i.file);
        assert_eq!(model.class(), i.class, "{}: class", i.file);
        let mut claimed = 0;
        for b in backends() {
            if !b.capabilities().supports(i.class) {
                continue;
            }
            claimed += 1;
            solves += 1;
            let name = format!("{} on {}", i.file, b.name());
            match b.solve(&model, &Options::default().time_limit(60.0)) {
                Ok(s) => {
                    if let Err(e) = judge(&model, &name, &s, i.expect) {
                        failures.push(e);
                    }
                }
                Err(e) => failures.push(format!("{name}: {e}")),
            }
        }
        // LP: all five; MILP: highs, bnb, oa, good_lp; QP: highs, clarabel, bnb, oa; MISOCP: bnb, oa.
        let want = match i.class {
            Lp => 5,
            Milp | Qp => 4,
            _ => 2,
        };
        assert_eq!(claimed, want, "{}: backends claiming {}", i.file, i.class);
    }
    assert_eq!(solves, 3 * 5 + 2 * 4 + 3 * 4 + 8 * 2);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
#[ignore = "campaign: larger MIPLIB 3 instances, minutes; run with --ignored"]
fn slow_milp_instances() {
    let mut wrong = Vec::new();
    println!(
        "{:<18} {:<20} {:<12} {:>16} {:>9}",
        "instance", "backend", "status", "objective", "seconds"
    );
    for i in slow() {
        let model = read(i.file);
        for b in backends() {
            if !b.capabilities().supports(i.class) {
                continue;
            }
            let s = match b.solve(&model, &Options::default().time_limit(120.0)) {
                Ok(s) => s,
                Err(e) => {
                    println!("{:<18} {:<20} error: {e}", i.file, b.name());
                    continue;
                }
            };
            println!(
                "{:<18} {:<20} {:<12} {:>16.6} {:>9.2}",
                i.file,
                b.name(),
                s.status.name(),
                s.objective,
                s.stats.seconds
            );
            if s.status == Status::Optimal {
                if let Err(e) = judge(&model, &format!("{} on {}", i.file, b.name()), &s, i.expect)
                {
                    wrong.push(e);
                }
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

fn triplets(a: &CscMatrix) -> Vec<(usize, usize, f64)> {
    let mut t = a.triplets();
    t.sort_by_key(|x| (x.0, x.1));
    t
}

/// Same lowered form up to the order of the columns (an LP reader orders the columns by first
/// appearance in the file): matched by name.
fn assert_same_form(name: &str, a: &MilpForm, b: &MilpForm) {
    let mut sa = a.col_names.clone();
    let mut sb = b.col_names.clone();
    sa.sort();
    sb.sort();
    assert_eq!(sa, sb, "{name}: column names");
    let p: Vec<usize> = a
        .col_names
        .iter()
        .map(|n| b.col_names.iter().position(|m| m == n).expect("same names"))
        .collect();
    assert_eq!(a.row_names, b.row_names, "{name}: row names");
    for (j, &k) in p.iter().enumerate() {
        let n = &a.col_names[j];
        assert_eq!(a.c[j], b.c[k], "{name}: c of {n}");
        assert_eq!(a.col_lo[j], b.col_lo[k], "{name}: lower bound of {n}");
        assert_eq!(a.col_hi[j], b.col_hi[k], "{name}: upper bound of {n}");
        assert_eq!(
            a.integrality[j], b.integrality[k],
            "{name}: integrality of {n}"
        );
    }
    let mut qa: Vec<(usize, usize, f64)> =
        a.q.iter()
            .map(|&(i, j, v)| (p[i].min(p[j]), p[i].max(p[j]), v))
            .collect();
    qa.sort_by_key(|x| (x.0, x.1));
    assert_eq!(qa, b.q, "{name}: Hessian");
    assert_eq!(a.offset, b.offset, "{name}: offset");
    assert_eq!(a.negated, b.negated, "{name}: sense");
    let mut ta: Vec<(usize, usize, f64)> = triplets(&a.a)
        .into_iter()
        .map(|(i, j, v)| (i, p[j], v))
        .collect();
    ta.sort_by_key(|x| (x.0, x.1));
    assert_eq!(ta, triplets(&b.a), "{name}: A");
    assert_eq!(a.row_lo, b.row_lo, "{name}: row lower sides");
    assert_eq!(a.row_hi, b.row_hi, "{name}: row upper sides");
}

fn temp(name: &str, ext: &str) -> PathBuf {
    std::env::temp_dir().join(format!(
        "strider_instances_{}_{}.{ext}",
        std::process::id(),
        name.replace('/', "_")
    ))
}

#[test]
fn mps_instances_through_lp_and_cbf() {
    let mut checked = 0;
    for i in fast().into_iter().filter(|i| i.file.ends_with(".mps")) {
        let Optimal(want) = i.expect else { continue };
        let model = read(i.file);
        // LP: the same lowered form back, and HiGHS's own LP reader finds the optimum.
        let lp = model.to_lp().expect("to_lp");
        let back = read_lp(&lp).unwrap_or_else(|e| panic!("{}: read_lp: {e}", i.file));
        let fa = MilpForm::from_model(&model).expect("form");
        let fb = MilpForm::from_model(&back).expect("form");
        assert_same_form(i.file, &fa, &fb);
        let path = temp(i.file, "lp");
        std::fs::write(&path, &lp).expect("write");
        let s = solvers::Highs::read_and_solve_file(&path, &Options::default());
        let _ = std::fs::remove_file(&path);
        let s = s.unwrap_or_else(|e| panic!("{}: HiGHS on our LP file: {e}", i.file));
        assert_eq!(s.status, Status::Optimal, "{}", i.file);
        assert!(
            close(s.objective, want),
            "{}: HiGHS on LP file {}",
            i.file,
            s.objective
        );
        // CBF: no cones for these classes except the QP's epigraph; solve the read-back model.
        let cbf = model.to_cbf().expect("to_cbf");
        let back = read_cbf(&cbf).unwrap_or_else(|e| panic!("{}: read_cbf: {e}", i.file));
        let solver: Box<dyn Solver> = match back.class() {
            Lp | Milp => Box::new(solvers::Highs::new()),
            ProblemClass::Socp => Box::new(solvers::Clarabel::new()),
            _ => Box::new(solvers::OuterApproximation::new()),
        };
        let s = solver.solve(&back, &Options::default()).expect("solve");
        judge(&back, &format!("{} via CBF", i.file), &s, i.expect).unwrap();
        // The original variables keep their names and values satisfy the original model.
        let x: Vec<f64> = model
            .vars()
            .map(|v| s.value(back.var_by_name(model.var_name(v)).expect("same name")))
            .collect();
        let v = model.check_point(&x, 1e-6);
        assert!(v.is_empty(), "{}: CBF point in the original: {v:?}", i.file);
        checked += 1;
    }
    assert_eq!(checked, 7);
}

#[test]
fn cbf_instances_write_read_solve() {
    let mut checked = 0;
    for i in fast().into_iter().filter(|i| i.file.ends_with(".cbf")) {
        let model = read(i.file);
        let text = model.to_cbf().expect("to_cbf");
        let back = read_cbf(&text).unwrap_or_else(|e| panic!("{}: {e}", i.file));
        assert_eq!(back.num_vars(), model.num_vars(), "{}", i.file);
        assert_eq!(back.class(), model.class(), "{}", i.file);
        // Writing the read-back model again gives the same file.
        assert_eq!(
            back.to_cbf().expect("to_cbf"),
            text,
            "{}: write∘read∘write",
            i.file
        );
        for b in [
            Box::new(solvers::BranchAndBound::new()) as Box<dyn Solver>,
            Box::new(solvers::OuterApproximation::new()),
        ] {
            let s = b.solve(&back, &Options::default()).expect("solve");
            judge(
                &back,
                &format!("{} (round trip) on {}", i.file, b.name()),
                &s,
                i.expect,
            )
            .unwrap();
        }
        checked += 1;
    }
    assert_eq!(checked, 8);
}

#[test]
fn exponential_cones_are_rejected_with_the_line() {
    let text = std::fs::read_to_string(dir().join("cbf/exp_ising.cbf")).expect("file");
    let e = read_cbf(&text).unwrap_err().to_string();
    assert!(e.starts_with("CBF line 26:"), "{e}");
    assert!(e.contains("`EXP`"), "{e}");
}

/// The solver for a (possibly round-tripped) library model.
fn solver_for(class: ProblemClass) -> Box<dyn Solver> {
    match class {
        Lp | Milp | Qp => Box::new(solvers::Highs::new()),
        ProblemClass::Socp => Box::new(solvers::Clarabel::new()),
        _ => Box::new(solvers::BranchAndBound::new()),
    }
}

fn tolerance_judge(name: &str, s: &modeling::Solution, expect: Expect, tol: f64) {
    match expect {
        Optimal(want) => {
            assert_eq!(s.status, Status::Optimal, "{name}");
            assert!(
                (s.objective - want).abs() <= tol * want.abs().max(1.0),
                "{name}: {} vs {want}",
                s.objective
            );
        }
        Infeasible => assert!(
            matches!(s.status, Status::Infeasible | Status::InfeasibleOrUnbounded),
            "{name}: {}",
            s.status
        ),
        Unbounded => assert!(
            matches!(s.status, Status::Unbounded | Status::InfeasibleOrUnbounded),
            "{name}: {}",
            s.status
        ),
    }
}

#[test]
fn library_problems_survive_cbf_and_lp_round_trips() {
    let (mut cbf_count, mut lp_count) = (0, 0);
    for p in library() {
        let m = &p.model;
        // Mixed-integer solves stop at the default relative gap 1e-4.
        let tol = if m.has_integers() { 1e-4 } else { 1e-6 };
        let text = m
            .to_cbf()
            .unwrap_or_else(|e| panic!("{}: to_cbf: {e}", p.name));
        let back = read_cbf(&text).unwrap_or_else(|e| panic!("{}: read_cbf: {e}", p.name));
        let quadratic = !m.objective().expr.is_affine();
        assert_eq!(
            back.num_vars(),
            m.num_vars() + usize::from(quadratic),
            "{}: one epigraph variable per quadratic objective",
            p.name
        );
        let s = solver_for(back.class())
            .solve(&back, &Options::default())
            .unwrap_or_else(|e| panic!("{}: CBF solve: {e}", p.name));
        tolerance_judge(&format!("{} via CBF", p.name), &s, p.expect, tol);
        cbf_count += 1;
        if let Ok(lp) = m.to_lp() {
            let back = read_lp(&lp).unwrap_or_else(|e| panic!("{}: read_lp: {e}\n{lp}", p.name));
            assert_same_form(
                p.name,
                &MilpForm::from_model(m).expect("form"),
                &MilpForm::from_model(&back).expect("form"),
            );
            let s = solver_for(back.class()).solve(&back, &Options::default());
            if let Ok(s) = s {
                tolerance_judge(&format!("{} via LP", p.name), &s, p.expect, tol);
            } else {
                // HiGHS refuses MIQP: branch-and-bound instead.
                let s = solvers::BranchAndBound::new()
                    .solve(&back, &Options::default())
                    .expect("solve");
                tolerance_judge(&format!("{} via LP", p.name), &s, p.expect, tol);
            }
            lp_count += 1;
        }
    }
    assert_eq!(cbf_count, library().len());
    assert!(lp_count > 20, "{lp_count} LP round trips");
}

//! `strider solve FILE` and `strider export --format cbf`, run as processes:
//!
//! - MPS, LP and CBF instances of `instances/` solve to their known optima with the default
//!   backend of their class, and `-o sol.json` holds values by variable name whose objective,
//!   re-evaluated in the model read in-process, is the printed one;
//! - `--backend` picks any backend; one that does not handle the class, a malformed file (the
//!   message names the format and line), an unknown extension and a bad `--gap` exit 2; an
//!   infeasible model exits 1 and says so;
//! - `--start` takes an earlier `-o` file as start values (accepted by branch-and-bound and
//!   outer approximation, same optimum); bad start files exit 2 naming the entry;
//! - the planner's stage-2 SOCP (flat.json) and stage-1 MIQP (flat.json, 4 steps) exported as CBF
//!   solve, through `strider solve`, to the optimum of the in-process model (stage 2 on Clarabel,
//!   stage 1 through the epigraph cone on outer approximation).
//!
//! Files are written under `std::env::temp_dir()` and removed afterwards. Run with
//! `cargo test --release --test integration solve_cli::`.

use modeling::format::{read_model, FileFormat};
use modeling::{Options, Solver, Status};
use planner::contact::ContactPlanner;
use planner::motion::MotionPlanner;
use planner::scenario::{Horizon, Scenario};
use planner::schedule::Schedule;
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_strider");

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn instance(rel: &str) -> PathBuf {
    root().join("instances").join(rel)
}

struct Tmp(PathBuf);

impl Tmp {
    fn new(test: &str) -> Tmp {
        let d = std::env::temp_dir().join(format!("strider-solve-{test}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("temp dir");
        Tmp(d)
    }
    fn join(&self, n: &str) -> PathBuf {
        self.0.join(n)
    }
}

impl Drop for Tmp {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

impl Run {
    fn describe(&self) -> String {
        format!(
            "exit {:?}\n--- stdout ---\n{}\n--- stderr ---\n{}",
            self.code, self.stdout, self.stderr
        )
    }
    /// The value after `key` in the `key value` lines of `strider solve`.
    fn field(&self, key: &str) -> String {
        self.stdout
            .lines()
            .find_map(|l| {
                let mut it = l.split_whitespace();
                (it.next() == Some(key)).then(|| it.next().unwrap_or("").to_string())
            })
            .unwrap_or_else(|| panic!("no `{key}` line\n{}", self.describe()))
    }
    fn objective(&self) -> f64 {
        self.field("objective")
            .parse()
            .unwrap_or_else(|_| panic!("objective is not a number\n{}", self.describe()))
    }
}

fn strider<I, S>(args: I) -> Run
where
    I: IntoIterator<Item = S>,
    S: AsRef<std::ffi::OsStr>,
{
    let out = Command::new(BIN).args(args).output().expect("run strider");
    Run {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn solves_each_format_with_the_default_backend_and_writes_the_solution() {
    let tmp = Tmp::new("formats");
    let cases = [
        ("mps/flugpl.mps", "highs", "MILP", 1201500.0),
        ("mps/afiro.mps", "highs", "LP", -464.75314286),
        ("lp/qjh.lp", "highs", "QP", -5.25),
        ("mps/qjh_qmatrix.mps", "highs", "QP", -5.25),
        ("cbf/soc_optimal.cbf", "outer-approximation", "MISOCP", -9.0),
        (
            "cbf/socrot_optimal.cbf",
            "outer-approximation",
            "MISOCP",
            -9.0,
        ),
    ];
    for (file, backend, class, want) in cases {
        let sol = tmp.join(&format!("{}.json", file.replace('/', "_")));
        let path = instance(file);
        let r = strider(
            [
                "solve".as_ref(),
                path.as_os_str(),
                "-o".as_ref(),
                sol.as_os_str(),
            ]
            .iter(),
        );
        assert_eq!(r.code, Some(0), "{file}: {}", r.describe());
        assert_eq!(r.field("backend"), backend, "{file}");
        assert_eq!(r.field("class"), class, "{file}");
        assert_eq!(r.field("status"), "optimal", "{file}");
        assert_eq!(r.field("check"), "ok", "{file}");
        assert!(close(r.objective(), want, 1e-6), "{file}: {}", r.describe());
        // sol.json: the values by name re-evaluate to the printed objective in the model.
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&sol).expect("sol.json"))
                .expect("sol.json is JSON");
        assert_eq!(json["status"], "optimal");
        let text = std::fs::read_to_string(&path).expect("instance");
        let model = read_model(&text, FileFormat::from_path(&path).expect("format"))
            .expect("reads in-process");
        let values = json["values"].as_object().expect("values");
        assert_eq!(values.len(), model.num_vars(), "{file}");
        let x: Vec<f64> = model
            .vars()
            .map(|v| values[model.var_name(v)].as_f64().expect("number"))
            .collect();
        assert!(model.check_point(&x, 1e-6).is_empty(), "{file}");
        let obj = model.objective().expr.eval(&x);
        assert!(close(
            obj,
            json["objective"].as_f64().expect("objective"),
            1e-9
        ));
        assert!(close(obj, want, 1e-6), "{file}: {obj}");
    }
}

#[test]
fn any_backend_by_flag_and_clear_errors() {
    let tmp = Tmp::new("errors");
    // Every MILP backend on flugpl.
    for b in [
        "highs",
        "branch-and-bound",
        "outer-approximation",
        "lp-branch-and-bound",
        "portfolio",
        "good-lp",
    ] {
        let r = strider(
            ["solve", "--backend", b]
                .iter()
                .map(|s| s.to_string())
                .chain([instance("mps/flugpl.mps").display().to_string()]),
        );
        assert_eq!(r.code, Some(0), "{b}: {}", r.describe());
        assert!(
            close(r.objective(), 1201500.0, 1e-6),
            "{b}: {}",
            r.describe()
        );
    }
    // The portfolio on two threads: whoever wins, the optimum.
    let r = strider([
        "solve".to_string(),
        "--backend".into(),
        "portfolio".into(),
        "--threads".into(),
        "2".into(),
        instance("mps/flugpl.mps").display().to_string(),
    ]);
    assert_eq!(r.code, Some(0), "portfolio: {}", r.describe());
    assert!(close(r.objective(), 1201500.0, 1e-6), "{}", r.describe());
    assert_eq!(r.field("check"), "ok", "{}", r.describe());
    // A backend that does not handle the class: exit 2, naming the alternatives.
    let r = strider([
        "solve".to_string(),
        "--backend".into(),
        "highs".into(),
        instance("cbf/soc_optimal.cbf").display().to_string(),
    ]);
    assert_eq!(r.code, Some(2), "{}", r.describe());
    assert!(r.stderr.contains("cannot solve MISOCP"), "{}", r.describe());
    // Infeasible: exit 1, the status printed.
    let r = strider([
        "solve".to_string(),
        instance("cbf/soc_infeasible.cbf").display().to_string(),
    ]);
    assert_eq!(r.code, Some(1), "{}", r.describe());
    assert_eq!(r.field("status"), "infeasible");
    assert!(
        r.stderr.contains("no solution (infeasible)"),
        "{}",
        r.describe()
    );
    // Malformed files: exit 2 with the format and line.
    let bad_lp = tmp.join("bad.lp");
    std::fs::write(
        &bad_lp,
        "Minimize\n obj: x\nSubject To\n c1: x + y >= 1\n c2: 2 x <= y\nEnd\n",
    )
    .expect("write");
    let r = strider(["solve".as_ref(), bad_lp.as_os_str()]);
    assert_eq!(r.code, Some(2), "{}", r.describe());
    assert!(r.stderr.contains("LP line 5"), "{}", r.describe());
    let bad_mps = tmp.join("bad.mps");
    std::fs::write(
        &bad_mps,
        "NAME x\nROWS\n N obj\nCOLUMNS\n x obj abc\nENDATA\n",
    )
    .expect("write");
    let r = strider(["solve".as_ref(), bad_mps.as_os_str()]);
    assert_eq!(r.code, Some(2), "{}", r.describe());
    assert!(
        r.stderr.contains("MPS line 5: `abc` is not a number"),
        "{}",
        r.describe()
    );
    let exp = instance("cbf/exp_ising.cbf");
    let r = strider(["solve".as_ref(), exp.as_os_str()]);
    assert_eq!(r.code, Some(2), "{}", r.describe());
    assert!(r.stderr.contains("CBF line 26"), "{}", r.describe());
    // Unknown extension, missing file, bad gap.
    let other = tmp.join("model.txt");
    std::fs::write(&other, "x").expect("write");
    let r = strider(["solve".as_ref(), other.as_os_str()]);
    assert_eq!(r.code, Some(2), "{}", r.describe());
    assert!(
        r.stderr.contains("unknown model format"),
        "{}",
        r.describe()
    );
    let r = strider(["solve".as_ref(), tmp.join("missing.mps").as_os_str()]);
    assert_eq!(r.code, Some(2), "{}", r.describe());
    assert!(r.stderr.contains("missing.mps"), "{}", r.describe());
    let r = strider([
        "solve".to_string(),
        "--gap".into(),
        "2".into(),
        instance("mps/afiro.mps").display().to_string(),
    ]);
    assert_eq!(r.code, Some(2), "{}", r.describe());
    assert!(r.stderr.contains("[0, 1)"), "{}", r.describe());
    // --format overrides the extension.
    let copy = tmp.join("afiro.txt");
    std::fs::copy(instance("mps/afiro.mps"), &copy).expect("copy");
    let r = strider([
        "solve".as_ref(),
        "--format".as_ref(),
        "mps".as_ref(),
        copy.as_os_str(),
    ]);
    assert_eq!(r.code, Some(0), "{}", r.describe());
    assert!(close(r.objective(), -464.75314286, 1e-6));
}

fn flat(steps: Option<usize>) -> Scenario {
    let mut s = Scenario::from_file(root().join("scenarios/flat.json")).expect("flat.json");
    if let Some(n) = steps {
        s.set_horizon(Horizon { steps: n, plans: 1 })
            .expect("horizon");
    }
    s
}

#[test]
fn stage_two_socp_exported_as_cbf_solves_to_the_same_optimum() {
    let tmp = Tmp::new("motion");
    let file = tmp.join("motion.cbf");
    let scen = root().join("scenarios/flat.json");
    let r = strider([
        "export".as_ref(),
        scen.as_os_str(),
        "--stage".as_ref(),
        "motion".as_ref(),
        "--format".as_ref(),
        "cbf".as_ref(),
        "-o".as_ref(),
        file.as_os_str(),
    ]);
    assert_eq!(r.code, Some(0), "{}", r.describe());
    let r = strider(["solve".as_ref(), file.as_os_str()]);
    assert_eq!(r.code, Some(0), "{}", r.describe());
    assert_eq!(r.field("class"), "SOCP");
    assert_eq!(r.field("backend"), "clarabel");
    // The same model in-process (stage 1 on outer approximation, as `export` does).
    let s = flat(None);
    let oa = solvers::OuterApproximation::new();
    let clarabel = solvers::Clarabel::new();
    let cp = ContactPlanner::new(&oa).plan(&s).expect("stage 1");
    let schedule = Schedule::new(&cp, &s).expect("schedule");
    let model = MotionPlanner::new(&clarabel)
        .model(&schedule, &s)
        .expect("stage-2 model");
    let direct = clarabel.solve(&model, &Options::default()).expect("solve");
    assert_eq!(direct.status, Status::Optimal);
    assert!(
        close(r.objective(), direct.objective, 1e-6),
        "file {} vs model {}",
        r.objective(),
        direct.objective
    );
    // The file's variables are the model's, by name.
    let back = modeling::format::cbf::read_cbf(&std::fs::read_to_string(&file).expect("file"))
        .expect("reads");
    assert_eq!(back.num_vars(), model.num_vars());
    assert!(model
        .vars()
        .all(|v| back.var_by_name(model.var_name(v)).is_ok()));
}

#[test]
fn stage_one_miqp_exported_as_cbf_solves_to_the_same_optimum() {
    let tmp = Tmp::new("contact");
    let file = tmp.join("contact.cbf");
    let scen = root().join("scenarios/flat.json");
    let r = strider([
        "export".as_ref(),
        scen.as_os_str(),
        "--stage".as_ref(),
        "contact".as_ref(),
        "--steps".as_ref(),
        "4".as_ref(),
        "--plans".as_ref(),
        "1".as_ref(),
        "--format".as_ref(),
        "cbf".as_ref(),
        "-o".as_ref(),
        file.as_os_str(),
    ]);
    assert_eq!(r.code, Some(0), "{}", r.describe());
    let r = strider([
        "solve".as_ref(),
        file.as_os_str(),
        "--gap".as_ref(),
        "1e-6".as_ref(),
    ]);
    assert_eq!(r.code, Some(0), "{}", r.describe());
    assert_eq!(
        r.field("class"),
        "MISOCP",
        "the quadratic objective is an epigraph cone"
    );
    let s = flat(Some(4));
    let oa = solvers::OuterApproximation::new();
    let model = ContactPlanner::new(&oa)
        .model_of_plan(&s, 0)
        .expect("model")
        .model;
    assert_eq!(model.class(), modeling::ProblemClass::Miqp);
    let direct = oa
        .solve(&model, &Options::default().rel_gap(1e-6))
        .expect("solve");
    assert_eq!(direct.status, Status::Optimal);
    assert!(
        close(r.objective(), direct.objective, 1e-5),
        "file {} vs model {}",
        r.objective(),
        direct.objective
    );
}

/// `--start FILE`: the `-o` output of one solve is the start of the next — branch-and-bound and
/// outer approximation accept it (their logs say so) and end at the same optimum; a start naming
/// a variable the model lacks, a value that is not a number, or a file without `values` exits 2
/// with a message naming the file and the entry.
#[test]
fn a_solution_file_is_the_start_of_the_next_solve() {
    let tmp = Tmp::new("start");
    let path = instance("mps/flugpl.mps");
    let sol = tmp.join("flugpl.json");
    let first = strider([
        "solve".as_ref(),
        path.as_os_str(),
        "--backend".as_ref(),
        "branch-and-bound".as_ref(),
        "-o".as_ref(),
        sol.as_os_str(),
    ]);
    assert_eq!(first.code, Some(0), "{}", first.describe());
    for backend in ["branch-and-bound", "outer-approximation"] {
        let r = strider([
            "solve".as_ref(),
            path.as_os_str(),
            "--backend".as_ref(),
            backend.as_ref(),
            "--start".as_ref(),
            sol.as_os_str(),
            "--verbose".as_ref(),
        ]);
        assert_eq!(r.code, Some(0), "{backend}: {}", r.describe());
        assert!(
            r.stdout.contains("start      18 value(s)"),
            "{}",
            r.describe()
        );
        assert!(
            r.stderr.contains("start point accepted"),
            "{}",
            r.describe()
        );
        assert_eq!(r.field("status"), "optimal", "{backend}");
        assert!(close(r.objective(), 1201500.0, 1e-6), "{}", r.describe());
    }
    let bad = [
        (
            "unknown.json",
            r#"{"values": {"STM1": 60, "nope": 1}}"#,
            "no variable `nope`",
        ),
        ("text.json", r#"{"values": {"STM1": "sixty"}}"#, "`STM1`"),
        ("list.json", "[1, 2]", "`values`"),
        ("broken.json", "{\"values\": ", "--start"),
    ];
    for (name, text, needle) in bad {
        let f = tmp.join(name);
        std::fs::write(&f, text).expect("write start file");
        let r = strider([
            "solve".as_ref(),
            path.as_os_str(),
            "--start".as_ref(),
            f.as_os_str(),
        ]);
        assert_eq!(r.code, Some(2), "{name}: {}", r.describe());
        assert!(
            r.stderr.contains(needle) && r.stderr.contains(name),
            "{name}: {}",
            r.describe()
        );
    }
}

//! `strider bench --compare scip`: the stage-1 models strider solved, timed again by SCIP.
//!
//! - [`Recorder`] wraps the bench's backend: it hands every model to the real backend and, after
//!   the solve, keeps the model as free MPS (QUADOBJ for J₁'s quadratic terms), the relative gap
//!   the planner asked for (the scenario's `contact.mip_gap`) and strider's objective. A receding
//!   plan's model depends on the previous plan's solution, so the models are recorded during the
//!   timed plan itself: SCIP gets exactly the model strider solved, from the same start.
//! - [`ScipExport`] writes each distinct model once (`m0.mps`, `m1.mps`, …; byte-identical models
//!   of two backends share a file) and `manifest.json`.
//! - [`run_scip`] runs `scripts/scip_bench.py` (built into the binary, written beside the
//!   manifest) in one Python process over the whole manifest, so the interpreter starts once;
//!   the script times only SCIP's `optimize()` and prints one JSON line per model.
//! - [`agree`]: two objectives agree when `|J_strider − J_SCIP| ≤ 10⁻⁴ · max(1, |J_strider|)`.
//!
//! Nothing here is needed by `make test`: the tests drive it with a stand-in interpreter.

use super::error::CliError;
use modeling::{Capabilities, Model, Options, Solution, SolveError, Solver};
use serde::Deserialize;
use serde_json::json;
use std::cell::RefCell;
use std::collections::HashMap;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The script the binary writes beside the manifest and runs.
pub const SCRIPT: &str = include_str!("../../scripts/scip_bench.py");

/// Relative tolerance of the objective agreement (times `max(1, |J|)`).
pub const AGREEMENT_TOL: f64 = 1e-4;

/// Where to find SCIP and where to write the models.
#[derive(Clone, Debug)]
pub struct ScipSetup {
    /// The Python interpreter that has pyscipopt.
    pub python: PathBuf,
    /// Directory for the MPS files, the manifest, the script and SCIP's JSON lines.
    pub dir: PathBuf,
}

/// The interpreter used when `--scip-python` is not given: `.venv-scip/bin/python` (what
/// `make scip-env` creates) when it exists, else `python3`.
pub fn default_python() -> PathBuf {
    let venv = Path::new(".venv-scip").join("bin").join("python");
    if venv.exists() {
        venv
    } else {
        PathBuf::from("python3")
    }
}

/// One model as strider solved it.
pub struct Recorded {
    /// Free MPS text, or why the model has none (cones).
    pub mps: Result<String, String>,
    /// The relative gap strider solved it to.
    pub rel_gap: f64,
    /// Strider's objective.
    pub objective: f64,
}

/// A backend that solves through `inner` and records every model it was given.
pub struct Recorder<'s> {
    inner: &'s dyn Solver,
    solved: RefCell<Vec<Recorded>>,
}

impl<'s> Recorder<'s> {
    /// Records the models solved through `inner`.
    pub fn new(inner: &'s dyn Solver) -> Self {
        Recorder {
            inner,
            solved: RefCell::new(Vec::new()),
        }
    }
    /// The models solved so far, in solve order (receding plan 0, 1, …).
    pub fn take(&self) -> Vec<Recorded> {
        self.solved.take()
    }
}

impl Solver for Recorder<'_> {
    fn name(&self) -> &str {
        self.inner.name()
    }
    fn capabilities(&self) -> Capabilities {
        self.inner.capabilities()
    }
    fn solve(&self, model: &Model, options: &Options) -> Result<Solution, SolveError> {
        let sol = self.inner.solve(model, options)?;
        self.solved.borrow_mut().push(Recorded {
            mps: model.to_mps().map_err(|e| e.to_string()),
            rel_gap: options.rel_gap,
            objective: sol.objective,
        });
        Ok(sol)
    }
}

/// One exported model of the manifest.
struct Exported {
    id: String,
    file: String,
    gap: f64,
    strider_objective: f64,
}

/// The distinct models of a bench run, written to `dir` as they arrive.
pub struct ScipExport {
    dir: PathBuf,
    models: Vec<Exported>,
    by_text: HashMap<(String, u64), usize>,
    /// Models handed to [`ScipExport::add`] (with repeats).
    pub added: usize,
}

impl ScipExport {
    /// An export into `dir` (created).
    pub fn new(dir: &Path) -> Result<Self, CliError> {
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError::failed(format!("--scip-dir {}: {e}", dir.display())))?;
        Ok(ScipExport {
            dir: dir.to_path_buf(),
            models: Vec::new(),
            by_text: HashMap::new(),
            added: 0,
        })
    }

    /// Adds a recorded model: its manifest id, or why it cannot go to SCIP. A model identical to
    /// an earlier one (same MPS text and gap) gets the earlier id.
    pub fn add(&mut self, rec: Recorded) -> Result<Result<String, String>, CliError> {
        self.added += 1;
        let text = match rec.mps {
            Ok(t) => t,
            Err(e) => return Ok(Err(e)),
        };
        let key = (text, rec.rel_gap.to_bits());
        if let Some(&i) = self.by_text.get(&key) {
            return Ok(Ok(self.models[i].id.clone()));
        }
        let id = format!("m{}", self.models.len());
        let file = format!("{id}.mps");
        let path = self.dir.join(&file);
        std::fs::write(&path, &key.0)
            .map_err(|e| CliError::failed(format!("{}: {e}", path.display())))?;
        self.by_text.insert(key, self.models.len());
        self.models.push(Exported {
            id: id.clone(),
            file,
            gap: rec.rel_gap,
            strider_objective: rec.objective,
        });
        Ok(Ok(id))
    }

    /// Distinct models written.
    pub fn len(&self) -> usize {
        self.models.len()
    }

    /// Writes `manifest.json` (one model per line) and returns its path.
    pub fn write_manifest(&self, time_limit: f64, repeats: usize) -> Result<PathBuf, CliError> {
        let lines: Vec<String> = self
            .models
            .iter()
            .map(|m| {
                json!({"id": m.id, "file": m.file, "gap": m.gap,
                       "strider_objective": finite_or_null(m.strider_objective)})
                .to_string()
            })
            .collect();
        let text = format!(
            "{{\"time_limit\": {}, \"threads\": 1, \"repeats\": {repeats},\n\"models\": [\n{}\n]}}\n",
            json!(time_limit),
            lines.join(",\n")
        );
        let path = self.dir.join("manifest.json");
        std::fs::write(&path, text)
            .map_err(|e| CliError::failed(format!("{}: {e}", path.display())))?;
        Ok(path)
    }
}

fn finite_or_null(v: f64) -> serde_json::Value {
    if v.is_finite() {
        json!(v)
    } else {
        serde_json::Value::Null
    }
}

/// SCIP's answer on one model.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
pub struct ScipResult {
    /// SCIP's status (`optimal`, `gaplimit`, `timelimit`, `infeasible`, …).
    #[serde(default)]
    pub status: String,
    /// Objective of SCIP's best solution (`None` without one).
    #[serde(default)]
    pub objective: Option<f64>,
    /// SCIP's dual bound (`None` when infinite).
    #[serde(default)]
    pub bound: Option<f64>,
    /// Branch-and-bound nodes.
    #[serde(default)]
    pub nodes: u64,
    /// Seconds of `optimize()` (median of the repeats).
    #[serde(default)]
    pub seconds: f64,
    /// Why SCIP could not read or solve the model.
    #[serde(default)]
    pub error: Option<String>,
}

/// One JSON line of the script: the version line, a model's line, or an error.
#[derive(Deserialize)]
struct Line {
    id: Option<String>,
    scip: Option<String>,
    pyscipopt: Option<String>,
    error: Option<String>,
    #[serde(flatten)]
    result: ScipResult,
}

/// What the script printed: SCIP's version and the results by model id.
#[derive(Debug, Default, PartialEq)]
pub struct ScipRun {
    /// `SCIP 10.0.2 (pyscipopt 6.3.0)`.
    pub version: String,
    /// Results by manifest id.
    pub results: HashMap<String, ScipResult>,
}

/// Parses the script's JSON lines (blank lines and anything before the first `{` skipped: a
/// Python that prints a banner stays readable).
pub fn parse_lines(text: &str) -> Result<ScipRun, String> {
    let mut run = ScipRun::default();
    for (n, raw) in text.lines().enumerate() {
        let Some(start) = raw.find('{') else {
            continue;
        };
        let line: Line = serde_json::from_str(&raw[start..])
            .map_err(|e| format!("line {}: `{raw}`: {e}", n + 1))?;
        match (line.id, line.scip) {
            (Some(id), _) => {
                let mut r = line.result;
                r.error = line.error;
                run.results.insert(id, r);
            }
            (None, Some(v)) => {
                run.version = format!(
                    "SCIP {v} (pyscipopt {})",
                    line.pyscipopt.as_deref().unwrap_or("?")
                );
            }
            (None, None) => {
                return Err(line
                    .error
                    .unwrap_or_else(|| format!("line {}: `{raw}` has no id", n + 1)))
            }
        }
    }
    Ok(run)
}

/// The error for an interpreter that cannot run or has no pyscipopt.
fn no_scip(python: &Path, why: &str) -> CliError {
    CliError::input(format!(
        "--compare scip: {why} (interpreter `{}`): run `make scip-env` to create .venv-scip/ with \
         pyscipopt from PyPI, or pass --scip-python PATH to a Python that has pyscipopt",
        python.display()
    ))
}

/// Runs the script with `arg` (`--probe` or the manifest), streaming its lines; `progress` is
/// called with every model line.
fn run_script(setup: &ScipSetup, arg: &Path, progress: &dyn Fn(&str)) -> Result<ScipRun, CliError> {
    let script = setup.dir.join("scip_bench.py");
    std::fs::create_dir_all(&setup.dir)
        .and_then(|()| std::fs::write(&script, SCRIPT))
        .map_err(|e| CliError::failed(format!("{}: {e}", script.display())))?;
    let mut child = Command::new(&setup.python)
        .arg(&script)
        .arg(arg)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .map_err(|e| no_scip(&setup.python, &format!("cannot start it: {e}")))?;
    let mut text = String::new();
    if let Some(out) = child.stdout.take() {
        for line in BufReader::new(out).lines() {
            let line = line.map_err(|e| CliError::failed(format!("reading SCIP's output: {e}")))?;
            progress(&line);
            text.push_str(&line);
            text.push('\n');
        }
    }
    let status = child
        .wait()
        .map_err(|e| CliError::failed(format!("waiting for SCIP: {e}")))?;
    let parsed = parse_lines(&text);
    match (status.code(), parsed) {
        (Some(0), Ok(run)) => Ok(run),
        (Some(3), Err(why)) => Err(no_scip(&setup.python, &why)),
        (Some(3), Ok(_)) => Err(no_scip(&setup.python, "pyscipopt cannot be imported")),
        (_, Err(why)) => Err(CliError::failed(format!("scip_bench.py: {why}"))),
        (code, Ok(_)) => Err(CliError::failed(format!(
            "scip_bench.py exited with {} (see its messages above)",
            code.map_or("a signal".to_string(), |c| c.to_string())
        ))),
    }
}

/// Checks that the interpreter runs and imports pyscipopt; returns SCIP's version. Called before
/// the strider timings, so a missing SCIP fails in a second, not after the bench.
pub fn probe(setup: &ScipSetup) -> Result<String, CliError> {
    let run = run_script(setup, Path::new("--probe"), &|_| {})?;
    if run.version.is_empty() {
        return Err(no_scip(&setup.python, "it printed no SCIP version line"));
    }
    Ok(run.version)
}

/// Solves every model of the manifest with SCIP in one process; also keeps its lines in
/// `scip.jsonl` beside the manifest.
pub fn run_scip(setup: &ScipSetup, manifest: &Path) -> Result<ScipRun, CliError> {
    let progress = |line: &str| {
        if let Ok(run) = parse_lines(line) {
            for (id, r) in &run.results {
                eprintln!("  SCIP {id}: {} {:.3} s", r.status, r.seconds);
            }
        }
    };
    let run = run_script(setup, manifest, &progress)?;
    let mut lines: Vec<(&String, &ScipResult)> = run.results.iter().collect();
    lines.sort_by_key(|(id, _)| id.trim_start_matches('m').parse::<usize>().unwrap_or(0));
    let text: String = lines
        .iter()
        .map(|(id, r)| {
            let v = json!({"id": id, "status": r.status, "objective": r.objective,
                           "bound": r.bound, "nodes": r.nodes, "seconds": r.seconds,
                           "error": r.error});
            format!("{v}\n")
        })
        .collect();
    let path = setup.dir.join("scip.jsonl");
    std::fs::write(&path, text)
        .map_err(|e| CliError::failed(format!("{}: {e}", path.display())))?;
    Ok(run)
}

/// Whether two objectives agree: `|a − b| ≤ 10⁻⁴ · max(1, |a|)` (`a` is strider's).
pub fn agree(strider: f64, scip: f64) -> bool {
    (strider - scip).abs() <= AGREEMENT_TOL * strider.abs().max(1.0)
}

/// One receding plan of a stage-1 row, as the comparison reads it.
pub struct ComparedPlan {
    /// Strider's median seconds.
    pub seconds: f64,
    /// Strider's objective.
    pub objective: f64,
    /// Strider proved its answer within the gap (status `optimal` or `almost-optimal`, not a
    /// limit).
    pub finished: bool,
    /// The model's manifest id, or why it has none.
    pub model: Result<String, String>,
}

/// One stage-1 row of the bench.
pub struct ComparedRow {
    /// Case label.
    pub case: String,
    /// Strider's backend.
    pub backend: String,
    /// Formulation label.
    pub formulation: String,
    /// One entry per receding plan.
    pub plans: Vec<ComparedPlan>,
    /// Why strider produced no plan (the row then has no plans).
    pub error: Option<String>,
}

/// `a / b` as `12.3x`, or `-`.
fn ratio(a: f64, b: f64) -> String {
    if a.is_finite() && b > 0.0 {
        format!("{:.2}x", a / b)
    } else {
        "-".into()
    }
}

fn number(v: Option<f64>, width: usize, digits: usize) -> String {
    match v {
        Some(v) if v.is_finite() => format!("{v:>width$.digits$}"),
        _ => format!("{:>width$}", "-"),
    }
}

/// Per-plan comparison: SCIP seconds, SCIP objective, agreement, SCIP status.
struct PlanCompare {
    scip_seconds: Option<f64>,
    scip_objective: Option<f64>,
    agree: Option<bool>,
    status: String,
}

/// SCIP's statuses that end a solve without a limit (`gaplimit`: stopped at the relative gap).
const SCIP_FINISHED: [&str; 5] = [
    "optimal",
    "gaplimit",
    "infeasible",
    "unbounded",
    "inforunbd",
];

/// Agreement when both solvers finished (SCIP finding no solution to a model strider solved is a
/// disagreement); `None` when a limit stopped either, since then neither answer is proven.
fn agreement(p: &ComparedPlan, r: &ScipResult) -> Option<bool> {
    (p.finished && SCIP_FINISHED.contains(&r.status.as_str()))
        .then(|| r.objective.is_some_and(|j| agree(p.objective, j)))
}

fn compare_plan(p: &ComparedPlan, scip: &ScipRun) -> PlanCompare {
    let r = match &p.model {
        Ok(id) => scip
            .results
            .get(id)
            .ok_or(format!("no SCIP result for {id}")),
        Err(why) => Err(why.clone()),
    };
    match r {
        Ok(r) if r.error.is_none() => PlanCompare {
            scip_seconds: Some(r.seconds),
            scip_objective: r.objective,
            agree: agreement(p, r),
            status: r.status.clone(),
        },
        Ok(r) => PlanCompare {
            scip_seconds: None,
            scip_objective: None,
            agree: None,
            status: format!("error: {}", r.error.as_deref().unwrap_or("")),
        },
        Err(why) => PlanCompare {
            scip_seconds: None,
            scip_objective: None,
            agree: None,
            status: format!("not solved: {why}"),
        },
    }
}

/// Prints the comparison table of [`comparison_lines`].
pub fn print_comparison(rows: &[ComparedRow], scip: &ScipRun, runs: usize, time_limit: f64) {
    for line in comparison_lines(rows, scip, runs, time_limit) {
        out!("{line}");
    }
}

/// The comparison table: per receding plan strider's and SCIP's seconds, the ratio SCIP/strider,
/// both objectives, whether they agree ([`agreement`]) and SCIP's status; a total line for
/// multi-plan rows (seconds summed, `agreed/plans`).
pub fn comparison_lines(
    rows: &[ComparedRow],
    scip: &ScipRun,
    runs: usize,
    time_limit: f64,
) -> Vec<String> {
    let mut lines = vec![format!(
        "stage 1 next to {}: the same models, one thread each, median of {runs} run(s) each, \
         relative gap of the scenario, {time_limit} s limit; agree: |ΔJ| ≤ 1e-4·max(1,|J|) \
         (`-` when a limit stopped either)",
        scip.version
    )];
    lines.push(format!(
        "{:<12} {:<20} {:<24} {:>5} {:>9} {:>9} {:>8} {:>14} {:>14} {:>5}  SCIP status",
        "case",
        "backend",
        "formulation",
        "plan",
        "strider s",
        "SCIP s",
        "SCIP/str",
        "strider J",
        "SCIP J",
        "agree"
    ));
    for r in rows {
        let head = format!("{:<12} {:<20} {:<24}", r.case, r.backend, r.formulation);
        if let Some(e) = &r.error {
            lines.push(format!("{head} {:>5}  strider: {e}", "-"));
            continue;
        }
        let (mut ours, mut theirs, mut agreed, mut all_timed) = (0.0, 0.0, 0, true);
        for (k, p) in r.plans.iter().enumerate() {
            let c = compare_plan(p, scip);
            ours += p.seconds;
            theirs += c.scip_seconds.unwrap_or(f64::NAN);
            all_timed &= c.scip_seconds.is_some();
            agreed += usize::from(c.agree == Some(true));
            lines.push(format!(
                "{head} {k:>5} {:>9.3} {} {:>8} {:>14.4} {} {:>5}  {}",
                p.seconds,
                number(c.scip_seconds, 9, 3),
                ratio(c.scip_seconds.unwrap_or(f64::NAN), p.seconds),
                p.objective,
                number(c.scip_objective, 14, 4),
                match c.agree {
                    Some(true) => "yes",
                    Some(false) => "NO",
                    None => "-",
                },
                c.status
            ));
        }
        if r.plans.len() > 1 {
            let theirs = if all_timed { Some(theirs) } else { None };
            lines.push(format!(
                "{head} {:>5} {:>9.3} {} {:>8} {:>14} {:>14} {:>5}",
                "all",
                ours,
                number(theirs, 9, 3),
                ratio(theirs.unwrap_or(f64::NAN), ours),
                "",
                "",
                format!("{agreed}/{}", r.plans.len())
            ));
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The value, or a panic with the CLI error's message.
    fn ok<T>(r: Result<T, CliError>) -> T {
        r.unwrap_or_else(|e| panic!("{}", e.message))
    }

    #[test]
    fn parses_version_models_and_errors() {
        let text = "banner\n{\"scip\": \"10.0.2\", \"pyscipopt\": \"6.3.0\"}\n\
            {\"id\": \"m0\", \"status\": \"optimal\", \"objective\": 2971.31, \"bound\": 2971.2, \"nodes\": 5, \"seconds\": 1.5}\n\
            {\"id\": \"m1\", \"status\": \"timelimit\", \"objective\": null, \"bound\": null, \"nodes\": 9, \"seconds\": 30.0}\n\
            {\"id\": \"m2\", \"error\": \"OSError: cannot read\"}\n";
        let run = parse_lines(text).unwrap();
        assert_eq!(run.version, "SCIP 10.0.2 (pyscipopt 6.3.0)");
        assert_eq!(run.results.len(), 3);
        let m0 = &run.results["m0"];
        assert_eq!(m0.objective, Some(2971.31));
        assert_eq!((m0.nodes, m0.seconds), (5, 1.5));
        assert_eq!(run.results["m1"].objective, None);
        assert_eq!(run.results["m1"].status, "timelimit");
        assert_eq!(
            run.results["m2"].error.as_deref(),
            Some("OSError: cannot read")
        );
    }

    #[test]
    fn an_error_line_without_id_is_the_message() {
        let e = parse_lines("{\"error\": \"pyscipopt cannot be imported\"}\n").unwrap_err();
        assert_eq!(e, "pyscipopt cannot be imported");
        assert!(parse_lines("{\"id\": 3}\n").is_err());
    }

    #[test]
    fn agreement_is_relative_above_one_and_absolute_below() {
        assert!(agree(2971.31, 2971.31 + 0.29));
        assert!(!agree(2971.31, 2971.31 + 0.31));
        assert!(agree(0.5, 0.5 + 0.9e-4));
        assert!(!agree(0.5, 0.5 + 1.1e-4));
    }

    #[test]
    fn identical_models_share_one_file_and_the_manifest_lists_each_once() {
        let dir = std::env::temp_dir().join(format!("strider-scip-export-{}", std::process::id()));
        let mut ex = ok(ScipExport::new(&dir));
        let rec = |text: &str, gap: f64, j: f64| Recorded {
            mps: Ok(text.to_string()),
            rel_gap: gap,
            objective: j,
        };
        assert_eq!(ok(ex.add(rec("A", 1e-4, 1.0))), Ok("m0".into()));
        assert_eq!(ok(ex.add(rec("B", 1e-4, 2.0))), Ok("m1".into()));
        assert_eq!(ok(ex.add(rec("A", 1e-4, 1.0))), Ok("m0".into()));
        assert_eq!(ok(ex.add(rec("A", 1e-3, 1.0))), Ok("m2".into()));
        let cones = Recorded {
            mps: Err("cones".into()),
            rel_gap: 1e-4,
            objective: 0.0,
        };
        assert_eq!(ok(ex.add(cones)), Err("cones".into()));
        assert_eq!((ex.len(), ex.added), (3, 5));
        let manifest = ok(ex.write_manifest(30.0, 2));
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&manifest).unwrap()).unwrap();
        assert_eq!(v["time_limit"], 30.0);
        assert_eq!(v["repeats"], 2);
        let models = v["models"].as_array().unwrap();
        assert_eq!(models.len(), 3);
        assert_eq!(models[1]["file"], "m1.mps");
        assert_eq!(models[1]["strider_objective"], 2.0);
        assert_eq!(models[2]["gap"], 1e-3);
        assert_eq!(std::fs::read_to_string(dir.join("m1.mps")).unwrap(), "B");
        let _ = std::fs::remove_dir_all(&dir);
    }

    fn plan(seconds: f64, objective: f64, model: &str) -> ComparedPlan {
        ComparedPlan {
            seconds,
            objective,
            finished: true,
            model: Ok(model.to_string()),
        }
    }

    #[test]
    fn the_table_shows_ratio_agreement_totals_and_what_was_not_solved() {
        let text = "{\"scip\": \"10.0.2\", \"pyscipopt\": \"6.3.0\"}\n\
            {\"id\": \"m0\", \"status\": \"optimal\", \"objective\": 2971.31, \"nodes\": 3, \"seconds\": 2.0}\n\
            {\"id\": \"m1\", \"status\": \"gaplimit\", \"objective\": 1673.0, \"nodes\": 3, \"seconds\": 6.0}\n\
            {\"id\": \"m2\", \"error\": \"OSError: gone\"}\n";
        let scip = parse_lines(text).unwrap();
        let rows = [
            ComparedRow {
                case: "steps".into(),
                backend: "outer-approximation".into(),
                formulation: "patterns".into(),
                plans: vec![plan(0.5, 2971.3101, "m0"), plan(1.0, 1672.25, "m1")],
                error: None,
            },
            ComparedRow {
                case: "steps".into(),
                backend: "branch-and-bound".into(),
                formulation: "patterns".into(),
                plans: vec![
                    plan(0.25, 2971.31, "m0"),
                    plan(1.0, 1.0, "m2"),
                    ComparedPlan {
                        seconds: 1.0,
                        objective: 2.0,
                        finished: true,
                        model: Err("cones".into()),
                    },
                ],
                error: None,
            },
            ComparedRow {
                case: "grid40".into(),
                backend: "outer-approximation".into(),
                formulation: "patterns".into(),
                plans: Vec::new(),
                error: Some("error: no plan".into()),
            },
        ];
        let lines = comparison_lines(&rows, &scip, 1, 120.0);
        assert!(lines[0].starts_with("stage 1 next to SCIP 10.0.2 (pyscipopt 6.3.0)"));
        assert!(lines[0].contains("120 s limit"));
        let cols = |l: &str| l.split_whitespace().map(str::to_string).collect::<Vec<_>>();
        // steps / OA plan 0: 2.0 / 0.5 = 4x, agrees; plan 1 differs by 0.75 > 0.167: NO.
        let p0 = cols(&lines[2]);
        assert_eq!(
            &p0[3..],
            [
                "0",
                "0.500",
                "2.000",
                "4.00x",
                "2971.3101",
                "2971.3100",
                "yes",
                "optimal"
            ]
        );
        let p1 = cols(&lines[3]);
        assert_eq!(
            &p1[3..],
            [
                "1",
                "1.000",
                "6.000",
                "6.00x",
                "1672.2500",
                "1673.0000",
                "NO",
                "gaplimit"
            ]
        );
        let all = cols(&lines[4]);
        assert_eq!(&all[3..], ["all", "1.500", "8.000", "5.33x", "1/2"]);
        // branch-and-bound: the shared model m0 (8x), SCIP's error, a model without MPS; the
        // total has no SCIP time since not every plan was timed.
        assert_eq!(
            &cols(&lines[5])[3..8],
            ["0", "0.250", "2.000", "8.00x", "2971.3100"]
        );
        assert!(lines[6].ends_with("error: OSError: gone"), "{}", lines[6]);
        assert!(lines[7].ends_with("not solved: cones"), "{}", lines[7]);
        assert_eq!(&cols(&lines[8])[3..], ["all", "2.250", "-", "-", "1/3"]);
        assert!(
            lines[9].ends_with("-  strider: error: no plan"),
            "{}",
            lines[9]
        );
        assert_eq!(lines.len(), 10);
    }

    #[test]
    fn agreement_is_judged_only_when_neither_stopped_at_a_limit() {
        let scip = |status: &str, objective: Option<f64>| ScipResult {
            status: status.into(),
            objective,
            ..ScipResult::default()
        };
        let ours = plan(1.0, 3639.1, "m0");
        assert_eq!(
            agreement(&ours, &scip("gaplimit", Some(3639.2))),
            Some(true)
        );
        assert_eq!(
            agreement(&ours, &scip("optimal", Some(4023.0))),
            Some(false)
        );
        // SCIP finding the model infeasible contradicts strider's checked solution.
        assert_eq!(agreement(&ours, &scip("infeasible", None)), Some(false));
        assert_eq!(agreement(&ours, &scip("timelimit", Some(4023.0))), None);
        let limited = ComparedPlan {
            finished: false,
            ..plan(30.0, 3639.1, "m0")
        };
        assert_eq!(agreement(&limited, &scip("optimal", Some(3500.0))), None);
    }
}

//! `strider batch`: plans many scenarios in parallel (rayon), with a progress bar (indicatif),
//! and writes `summary.csv` and `summary.json`, one row per scenario, plus each plan's
//! `plans/NAME/plan.json`.
//!
//! Every scenario gets the robust plan and both ZMP baselines (tracking, FORMULATION.md §5, and
//! the support-polygon one), each scored by the CWC margin, and the plan is re-checked with
//! `Plan::validate` (what `strider check` runs). A scenario ends in one of these statuses:
//! `planned` (checked, no violation), `stalled` (checked, but replanning stopped short of the
//! goal: the partial plan is kept and `goal_reached` is false), `check-failed` (planned, but the check found violations),
//! `no-plan` (a stage found no plan: the error names the stage and the plan), `bad-input` (the
//! scenario was rejected), `panic` (a bug: the message is kept). The command exits 1 when any
//! scenario ended in `check-failed` or `panic`, 0 otherwise.

use super::args::SolveArgs;
use super::commands::{contact_backend, formulation, options};
use super::error::CliError;
use indicatif::{ProgressBar, ProgressStyle};
use planner::scenario::Scenario;
use planner::{Pipeline, Plan, PlannerError, ZmpBaselines};
use rayon::prelude::*;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// One row of the batch summary.
#[derive(Clone, Debug, Serialize)]
pub struct BatchRow {
    /// Scenario name (the file stem when the file could not be read).
    pub scenario: String,
    /// The scenario file.
    pub file: String,
    /// Generator family (`generator.family` of the scenario file), if any.
    pub family: Option<String>,
    /// Generator seed, if any.
    pub seed: Option<u64>,
    /// Robot name.
    pub robot: Option<String>,
    /// `planned`, `stalled`, `check-failed`, `no-plan`, `bad-input` or `panic`.
    pub status: String,
    /// Stage-1 seconds (all receding plans).
    pub stage1_seconds: Option<f64>,
    /// Stage-2 seconds (robust SOCP solve).
    pub stage2_seconds: Option<f64>,
    /// Wall-clock seconds of the whole scenario.
    pub total_seconds: f64,
    /// Stage-1 nodes, summed over the receding plans.
    pub nodes: Option<u64>,
    /// Smallest CWC margin of the robust plan (N).
    pub min_robust_margin: Option<f64>,
    /// Smallest CWC margin of the tracking ZMP baseline.
    pub min_zmp_tracking_margin: Option<f64>,
    /// Smallest CWC margin of the support-polygon ZMP baseline.
    pub min_zmp_support_margin: Option<f64>,
    /// `ok`, or the number of violations and the first one.
    pub check: Option<String>,
    /// Whether the plan reached the goal (`None` without a plan).
    pub goal_reached: Option<bool>,
    /// The error message, for `no-plan`, `bad-input` and `panic`.
    pub error: Option<String>,
    /// The stage-1 engines that solved the receding plans, distinct, in plan order and joined by
    /// `+` (with the default `auto` backend: `lp-branch-and-bound` and/or `outer-approximation`).
    pub backends: Option<String>,
}

/// Expands files, directories (their `*.json`, sorted) and glob patterns into scenario files.
pub fn scenario_files(inputs: &[String]) -> Result<Vec<PathBuf>, CliError> {
    let mut out = Vec::new();
    for input in inputs {
        let p = Path::new(input);
        if p.is_dir() {
            let mut files: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(|e| CliError::input(format!("{input}: {e}")))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|f| f.extension().is_some_and(|x| x == "json"))
                .collect();
            files.sort();
            out.extend(files);
        } else if p.is_file() {
            out.push(p.to_path_buf());
        } else {
            let paths = glob::glob(input).map_err(|e| {
                CliError::input(format!("{input}: not a file, directory or glob: {e}"))
            })?;
            let mut files: Vec<PathBuf> = paths
                .filter_map(Result::ok)
                .filter(|f| f.is_file())
                .collect();
            files.sort();
            if files.is_empty() {
                return Err(CliError::input(format!(
                    "{input}: no such file or directory, and no file matches it as a glob"
                )));
            }
            out.extend(files);
        }
    }
    if out.is_empty() {
        return Err(CliError::input("no scenario files given"));
    }
    Ok(out)
}

/// `generator.family` and `generator.seed` of a scenario file, read leniently (absent = `None`).
fn generator_of(text: &str) -> (Option<String>, Option<u64>) {
    let Ok(v) = serde_json::from_str::<serde_json::Value>(text) else {
        return (None, None);
    };
    let g = v.get("generator");
    (
        g.and_then(|g| g.get("family"))
            .and_then(|f| f.as_str())
            .map(str::to_string),
        g.and_then(|g| g.get("seed")).and_then(|s| s.as_u64()),
    )
}

fn min_margin(samples: &[planner::motion::MotionSample]) -> Option<f64> {
    samples.iter().map(|s| s.cwc_margin).reduce(f64::min)
}

/// Plans one scenario file and summarises it.
fn plan_one(file: &Path, out: &Path, solve: &SolveArgs) -> BatchRow {
    let t0 = Instant::now();
    let stem = file
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_default();
    let mut row = BatchRow {
        scenario: stem,
        file: file.display().to_string(),
        family: None,
        seed: None,
        robot: None,
        status: "bad-input".into(),
        stage1_seconds: None,
        stage2_seconds: None,
        total_seconds: 0.0,
        nodes: None,
        min_robust_margin: None,
        min_zmp_tracking_margin: None,
        min_zmp_support_margin: None,
        check: None,
        goal_reached: None,
        error: None,
        backends: None,
    };
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        run_one(file, out, solve, &mut row)
    }));
    match outcome {
        Ok(Ok(())) => {}
        Ok(Err((status, message))) => {
            row.status = status.into();
            row.error = Some(message);
        }
        Err(panic) => {
            let msg = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "unknown panic".into());
            row.status = "panic".into();
            row.error = Some(msg);
        }
    }
    row.total_seconds = t0.elapsed().as_secs_f64();
    row
}

fn run_one(
    file: &Path,
    out: &Path,
    solve: &SolveArgs,
    row: &mut BatchRow,
) -> Result<(), (&'static str, String)> {
    let text = std::fs::read_to_string(file)
        .map_err(|e| ("bad-input", format!("{}: {e}", file.display())))?;
    (row.family, row.seed) = generator_of(&text);
    let scenario =
        super::commands::load_scenario(file, solve).map_err(|e| ("bad-input", e.message))?;
    row.scenario = scenario.name().to_string();
    row.robot = Some(scenario.robot().name.clone());
    let plan = plan_scenario(&scenario, solve).map_err(|e| match e {
        PlannerError::InvalidField { .. } | PlannerError::Json(_) | PlannerError::Io { .. } => {
            ("bad-input", e.to_string())
        }
        _ => ("no-plan", e.to_string()),
    })?;
    row.stage1_seconds = Some(plan.contact_solves.iter().map(|s| s.seconds).sum());
    row.stage2_seconds = Some(plan.motion.seconds);
    row.nodes = Some(plan.contact_solves.iter().map(|s| s.nodes).sum());
    let mut engines: Vec<&str> = Vec::new();
    for s in &plan.contact_solves {
        if !engines.contains(&s.backend.as_str()) {
            engines.push(&s.backend);
        }
    }
    row.backends = Some(engines.join("+"));
    row.min_robust_margin = min_margin(&plan.motion.samples);
    row.min_zmp_tracking_margin = min_margin(&plan.zmp_baseline.samples);
    row.min_zmp_support_margin = plan
        .zmp_support_polygon
        .as_ref()
        .and_then(|z| min_margin(&z.samples));
    row.goal_reached = Some(plan.goal_reached);
    let violations = plan.validate(&scenario);
    row.check = Some(if violations.is_empty() {
        "ok".into()
    } else {
        format!("{} violation(s): {}", violations.len(), violations[0])
    });
    let dir = out.join("plans").join(sanitize(&row.scenario, file));
    let written = std::fs::create_dir_all(&dir)
        .map_err(|e| e.to_string())
        .and_then(|()| serde_json::to_string_pretty(&plan).map_err(|e| e.to_string()))
        .and_then(|json| std::fs::write(dir.join("plan.json"), json).map_err(|e| e.to_string()));
    if let Err(e) = written {
        return Err(("no-plan", format!("{}: {e}", dir.display())));
    }
    let stalled = plan
        .shortfall
        .as_ref()
        .is_some_and(|f| f.reason == planner::plan::StopReason::Stalled);
    row.status = match (violations.is_empty(), stalled) {
        (false, _) => "check-failed",
        (true, true) => "stalled",
        (true, false) => "planned",
    }
    .into();
    Ok(())
}

/// A directory name for the scenario's plan: its name, or the file stem when names repeat.
fn sanitize(name: &str, file: &Path) -> String {
    let stem = file
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| name.to_string());
    stem.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The pipeline of `strider plan` with both ZMP baselines, one solver thread.
fn plan_scenario(scenario: &Scenario, solve: &SolveArgs) -> Result<Plan, PlannerError> {
    let contact_solver = contact_backend(solve.backend);
    let clarabel = solvers::Clarabel::new();
    let mut opts = options(solve);
    opts.threads = 1;
    let pipeline = Pipeline {
        contact_solver: contact_solver.as_ref(),
        motion_solver: &clarabel,
        options: opts,
        formulation: formulation(solve),
        progress: None,
        allow_partial: true,
        zmp: ZmpBaselines::Both,
        contact_parts: None,
        motion_parts: None,
        zmp_parts: None,
        zmp_support_parts: None,
    };
    pipeline.run(scenario)
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn opt<T: ToString>(v: &Option<T>) -> String {
    v.as_ref().map(ToString::to_string).unwrap_or_default()
}

/// The summary as CSV (header + one line per row).
pub fn to_csv(rows: &[BatchRow]) -> String {
    let mut s = String::from(
        "scenario,file,family,seed,robot,status,stage1_seconds,stage2_seconds,total_seconds,nodes,\
         min_robust_margin,min_zmp_tracking_margin,min_zmp_support_margin,check,goal_reached,error,\
         backends\n",
    );
    for r in rows {
        let fields = [
            r.scenario.clone(),
            r.file.clone(),
            opt(&r.family),
            opt(&r.seed),
            opt(&r.robot),
            r.status.clone(),
            opt(&r.stage1_seconds),
            opt(&r.stage2_seconds),
            r.total_seconds.to_string(),
            opt(&r.nodes),
            opt(&r.min_robust_margin),
            opt(&r.min_zmp_tracking_margin),
            opt(&r.min_zmp_support_margin),
            opt(&r.check),
            opt(&r.goal_reached),
            opt(&r.error),
            opt(&r.backends),
        ];
        let line: Vec<String> = fields.iter().map(|f| csv_field(f)).collect();
        s.push_str(&line.join(","));
        s.push('\n');
    }
    s
}

/// Margins below this are negative (solver accuracy of the robust plan's zero margins).
const NEGATIVE: f64 = -1e-6;

fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The per-family table: share planned, median / max total seconds, and the share of planned
/// scenarios where each ZMP baseline's margin goes negative while the robust plan's stays ≥ 0.
pub fn family_table(rows: &[BatchRow]) -> String {
    let mut families: indexmap::IndexMap<String, Vec<&BatchRow>> = indexmap::IndexMap::new();
    for r in rows {
        let f = r.family.clone().unwrap_or_else(|| "(none)".into());
        families.entry(f).or_default().push(r);
    }
    families.sort_keys();
    let mut s = String::from(
        "| family | scenarios | planned | median s | max s | ZMP tracking < 0 ≤ robust | ZMP support polygon < 0 ≤ robust |\n\
         |---|---|---|---|---|---|---|\n",
    );
    let mut line = |name: &str, rs: &[&BatchRow]| {
        let planned: Vec<&&BatchRow> = rs
            .iter()
            .filter(|r| r.status == "planned" || r.status == "stalled")
            .collect();
        let mut times: Vec<f64> = planned.iter().map(|r| r.total_seconds).collect();
        let max = times.iter().copied().fold(f64::NAN, f64::max);
        let robust_ok = |r: &BatchRow| r.min_robust_margin.is_some_and(|m| m >= NEGATIVE);
        let share = |pick: fn(&BatchRow) -> Option<f64>| {
            let k = planned
                .iter()
                .filter(|r| robust_ok(r) && pick(r).is_some_and(|m| m < NEGATIVE))
                .count();
            format!("{k}/{}", planned.len())
        };
        s.push_str(&format!(
            "| {name} | {} | {}/{} | {:.2} | {:.2} | {} | {} |\n",
            rs.len(),
            planned.len(),
            rs.len(),
            median(&mut times),
            max,
            share(|r| r.min_zmp_tracking_margin),
            share(|r| r.min_zmp_support_margin),
        ));
    };
    for (name, rs) in &families {
        line(name, rs);
    }
    let all: Vec<&BatchRow> = rows.iter().collect();
    line("all", &all);
    s
}

/// `strider batch`.
pub fn batch(
    inputs: &[String],
    jobs: usize,
    out: &Path,
    solve: &SolveArgs,
) -> Result<(), CliError> {
    let files = scenario_files(inputs)?;
    std::fs::create_dir_all(out)
        .map_err(|e| CliError::failed(format!("{}: {e}", out.display())))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| CliError::failed(format!("thread pool: {e}")))?;
    let bar = ProgressBar::new(files.len() as u64);
    if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed} {msg}") {
        bar.set_style(style);
    }
    let t0 = Instant::now();
    let rows: Vec<BatchRow> = pool.install(|| {
        files
            .par_iter()
            .map(|f| {
                let row = plan_one(f, out, solve);
                bar.set_message(format!("{}: {}", row.scenario, row.status));
                bar.inc(1);
                row
            })
            .collect()
    });
    bar.finish_and_clear();
    let wall = t0.elapsed().as_secs_f64();
    let write = |name: &str, text: String| {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| CliError::failed(format!("{}: {e}", p.display())))
    };
    write("summary.csv", to_csv(&rows))?;
    let json = serde_json::to_string_pretty(&rows)
        .map_err(|e| CliError::failed(format!("summary.json: {e}")))?;
    write("summary.json", json)?;
    let table = family_table(&rows);
    write("families.md", table.clone())?;
    out!("{table}");
    out!(
        "{} scenario(s) in {wall:.1} s with {} job(s): {:.2} plans/s",
        rows.len(),
        jobs.max(1),
        rows.len() as f64 / wall.max(1e-9)
    );
    out!("wrote {}", out.join("summary.csv").display());
    out!("wrote {}", out.join("summary.json").display());
    let bad: Vec<&BatchRow> = rows
        .iter()
        .filter(|r| r.status == "panic" || r.status == "check-failed")
        .collect();
    if let Some(first) = bad.first() {
        return Err(CliError::failed(format!(
            "{} scenario(s) panicked or failed the check; first: {} ({}): {}",
            bad.len(),
            first.file,
            first.status,
            first
                .error
                .clone()
                .or_else(|| first.check.clone())
                .unwrap_or_default()
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(family: &str, status: &str, robust: f64, zmp: f64, sup: f64, t: f64) -> BatchRow {
        BatchRow {
            scenario: "s".into(),
            file: "s.json".into(),
            family: Some(family.into()),
            seed: Some(1),
            robot: Some("littledog".into()),
            status: status.into(),
            stage1_seconds: Some(t / 2.0),
            stage2_seconds: Some(t / 2.0),
            total_seconds: t,
            nodes: Some(3),
            min_robust_margin: Some(robust),
            min_zmp_tracking_margin: Some(zmp),
            min_zmp_support_margin: Some(sup),
            check: Some("ok".into()),
            goal_reached: Some(true),
            error: None,
            backends: Some("lp-branch-and-bound".into()),
        }
    }

    #[test]
    fn family_table_counts_negative_baselines_where_the_robust_margin_holds() {
        let rows = vec![
            row("stairs", "planned", 0.0, -1.0, 0.5, 1.0),
            row("stairs", "planned", -1.0, -1.0, -1.0, 3.0),
            row("stairs", "no-plan", 0.0, 0.0, 0.0, 9.0),
            row("gap", "planned", 2.0, 1.0, -0.1, 2.0),
        ];
        let t = family_table(&rows);
        assert!(
            t.contains("| gap | 1 | 1/1 | 2.00 | 2.00 | 0/1 | 1/1 |"),
            "{t}"
        );
        assert!(
            t.contains("| stairs | 3 | 2/3 | 2.00 | 3.00 | 1/2 | 0/2 |"),
            "{t}"
        );
        assert!(
            t.contains("| all | 4 | 3/4 | 2.00 | 3.00 | 1/3 | 1/3 |"),
            "{t}"
        );
    }

    #[test]
    fn csv_quotes_fields_with_commas_and_quotes() {
        let mut r = row("gap", "no-plan", 0.0, 0.0, 0.0, 1.0);
        r.error = Some("contact plan 0: \"x\", y".into());
        r.backends = None;
        let csv = to_csv(&[r]);
        let line = csv.lines().nth(1).unwrap_or_default();
        assert!(
            line.ends_with(",\"contact plan 0: \"\"x\"\", y\","),
            "{line}"
        );
        assert_eq!(csv.lines().next().map(|h| h.split(',').count()), Some(17));
    }
}

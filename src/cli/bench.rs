//! `strider bench`: a timing table per scenario, stage and backend (median of several runs).
//! Never asserts on time; it only measures.

use super::CliError;
use modeling::{Options, Solver};
use planner::contact::{ContactFormulation, ContactPlanner, GaitEncoding};
use planner::motion::{MotionPlanner, ZmpPlanner};
use planner::scenario::{Horizon, Scenario};
use planner::schedule::Schedule;
use std::path::Path;
use std::time::Instant;

struct Row {
    case: String,
    stage: &'static str,
    backend: String,
    seconds: Vec<f64>,
    nodes: u64,
    objective: f64,
    status: String,
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        f64::NAN
    } else {
        v[v.len() / 2]
    }
}

fn load(dir: &Path, name: &str) -> Result<Scenario, CliError> {
    let p = dir.join(format!("{name}.json"));
    Scenario::from_file(&p).map_err(|e| CliError::input(format!("{}: {e}", p.display())))
}

/// Stage-1 cases: (label, scenario, steps, plans).
fn contact_cases(quick: bool) -> Vec<(String, &'static str, usize, usize)> {
    let mut v: Vec<(String, &'static str, usize, usize)> = Vec::new();
    let flat: &[usize] = if quick { &[8, 12] } else { &[8, 12, 16, 20] };
    for &n in flat {
        v.push((format!("flat N_f={n}"), "flat", n, 1));
    }
    v.push((
        "steps (4 plans)".into(),
        "steps",
        12,
        if quick { 1 } else { 4 },
    ));
    if !quick {
        v.push(("blocks".into(), "blocks", 0, 0));
        v.push(("tilted".into(), "tilted", 0, 0));
    }
    v
}

/// Runs the benchmark and prints the table.
pub fn run(quick: bool, runs: usize, dir: &Path) -> Result<(), CliError> {
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let backends: [(&str, &dyn Solver); 2] =
        [("branch-and-bound", &bnb), ("outer-approximation", &oa)];
    let encodings = [
        ("matrix", GaitEncoding::Matrix),
        ("patterns", GaitEncoding::Patterns),
    ];
    let mut rows: Vec<Row> = Vec::new();
    for (label, name, steps, plans) in contact_cases(quick) {
        let mut s = load(dir, name)?;
        if steps > 0 {
            s.set_horizon(Horizon { steps, plans })
                .map_err(|e| CliError::input(e.to_string()))?;
        }
        for (bname, solver) in backends {
            for (ename, enc) in encodings {
                let f = ContactFormulation {
                    gait: enc,
                    ..ContactFormulation::default()
                };
                let mut row = Row {
                    case: label.clone(),
                    stage: "contact",
                    backend: format!("{bname} / {ename}"),
                    seconds: Vec::new(),
                    nodes: 0,
                    objective: f64::NAN,
                    status: String::new(),
                };
                for _ in 0..runs {
                    let planner = ContactPlanner::new(solver)
                        .with_options(Options::default())
                        .with_formulation(f);
                    match planner.plan(&s) {
                        Ok(p) => {
                            row.seconds.push(p.solves.iter().map(|x| x.seconds).sum());
                            row.nodes = p.solves.iter().map(|x| x.nodes).sum();
                            row.objective = p.solves.iter().map(|x| x.objective).sum();
                            row.status = p
                                .solves
                                .iter()
                                .map(|x| x.status.as_str())
                                .collect::<Vec<_>>()
                                .join(",");
                        }
                        Err(e) => {
                            row.status = format!("error: {e}");
                            break;
                        }
                    }
                }
                eprintln!("  {} {} done", row.case, row.backend);
                rows.push(row);
            }
        }
    }
    let clarabel = solvers::Clarabel::new();
    let motion_cases: &[(&str, usize, usize)] = if quick {
        &[("flat", 8, 1)]
    } else {
        &[("flat", 16, 1), ("steps", 12, 4)]
    };
    for &(name, steps, plans) in motion_cases {
        let mut s = load(dir, name)?;
        s.set_horizon(Horizon { steps, plans })
            .map_err(|e| CliError::input(e.to_string()))?;
        let cp = ContactPlanner::new(&bnb).plan(&s)?;
        let schedule = Schedule::new(&cp, &s)?;
        for stage in ["motion", "zmp"] {
            let mut row = Row {
                case: format!("{name} ({} samples)", schedule.samples.len()),
                stage: if stage == "motion" { "motion" } else { "zmp" },
                backend: "clarabel".into(),
                seconds: Vec::new(),
                nodes: 0,
                objective: f64::NAN,
                status: String::new(),
            };
            let mut build = Vec::new();
            for _ in 0..runs {
                let t0 = Instant::now();
                let r = if stage == "motion" {
                    MotionPlanner::new(&clarabel).plan(&schedule, &s)
                } else {
                    ZmpPlanner::new(&clarabel).plan(&schedule, &s)
                };
                let _wall = t0.elapsed();
                let mp = r?;
                row.seconds.push(mp.seconds);
                build.push(mp.build_seconds);
                row.objective = mp.objective;
                row.status = format!(
                    "{} (build {:.3} s, {} vars)",
                    mp.status,
                    median(&mut build.clone()),
                    mp.variables
                );
            }
            rows.push(row);
        }
    }
    println!(
        "{:<22} {:<8} {:<32} {:>9} {:>8} {:>14}  status",
        "case", "stage", "backend", "median s", "nodes", "objective"
    );
    for r in &mut rows {
        println!(
            "{:<22} {:<8} {:<32} {:>9.3} {:>8} {:>14.4}  {}",
            r.case,
            r.stage,
            r.backend,
            median(&mut r.seconds),
            r.nodes,
            r.objective,
            r.status
        );
    }
    Ok(())
}

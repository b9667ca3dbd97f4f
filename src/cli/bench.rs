//! `strider bench`: a timing table per scenario, stage, backend and formulation (median of
//! several runs, one core). It measures; it never asserts on time.

use super::CliError;
use modeling::{ConicForm, Options, Solver};
use planner::contact::{ContactFormulation, ContactPlanner, GaitEncoding};
use planner::motion::{MotionPlanner, ZmpPlanner};
use planner::scenario::{Horizon, Scenario};
use planner::schedule::Schedule;
use std::path::Path;
use std::time::Instant;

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
    Ok(Scenario::from_file(&p)?)
}

/// A stage-1 formulation variant of the bench.
fn variants(full: bool) -> Vec<(&'static str, ContactFormulation)> {
    let strong = ContactFormulation::default();
    let mut v = vec![
        ("patterns", strong),
        (
            "matrix",
            ContactFormulation {
                gait: GaitEncoding::Matrix,
                ..strong
            },
        ),
    ];
    if full {
        let plain = ContactFormulation::plain();
        v.push(("matrix, plain §2", plain));
        v.push((
            "matrix, σ² exact",
            ContactFormulation {
                exact_terrain_square: true,
                ..plain
            },
        ));
        v.push((
            "matrix, σ² exact + Σβ=δ",
            ContactFormulation {
                exact_terrain_square: true,
                beta_sum_equality: true,
                ..plain
            },
        ));
        v.push((
            "matrix + no empty phases",
            ContactFormulation {
                gait: GaitEncoding::Matrix,
                no_empty_phases: true,
                ..strong
            },
        ));
    }
    v
}

struct ContactRow {
    case: String,
    backend: String,
    formulation: &'static str,
    seconds: Vec<Vec<f64>>,
    nodes: Vec<u64>,
    objective: Vec<f64>,
    status: Vec<String>,
}

/// Runs the benchmark and prints the tables.
pub fn run(quick: bool, runs: usize, dir: &Path) -> Result<(), CliError> {
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let backends: [(&str, &dyn Solver); 2] =
        [("outer-approximation", &oa), ("branch-and-bound", &bnb)];
    let limit = Options::default().time_limit(if quick { 30.0 } else { 120.0 });
    let mut cases: Vec<(String, &str, Option<Horizon>, bool)> = Vec::new();
    let flat: &[usize] = if quick { &[8, 12] } else { &[8, 12, 16, 20] };
    for &n in flat {
        cases.push((
            format!("flat N_f={n}"),
            "flat",
            Some(Horizon { steps: n, plans: 1 }),
            false,
        ));
    }
    cases.push((
        "steps".into(),
        "steps",
        if quick {
            Some(Horizon {
                steps: 12,
                plans: 1,
            })
        } else {
            None
        },
        !quick,
    ));
    if !quick {
        cases.push(("blocks".into(), "blocks", None, false));
        cases.push(("tilted".into(), "tilted", None, false));
    }
    let mut rows: Vec<ContactRow> = Vec::new();
    for (label, name, horizon, all_variants) in &cases {
        let mut s = load(dir, name)?;
        if let Some(h) = horizon {
            s.set_horizon(*h)
                .map_err(|e| CliError::input(e.to_string()))?;
        }
        let vs = variants(*all_variants);
        for (bname, solver) in backends {
            for &(fname, f) in &vs {
                let mut row = ContactRow {
                    case: label.clone(),
                    backend: bname.to_string(),
                    formulation: fname,
                    seconds: Vec::new(),
                    nodes: Vec::new(),
                    objective: Vec::new(),
                    status: Vec::new(),
                };
                for _ in 0..runs {
                    let planner = ContactPlanner::new(solver)
                        .with_options(limit.clone())
                        .with_formulation(f);
                    match planner.plan(&s) {
                        Ok(p) => {
                            row.seconds
                                .push(p.solves.iter().map(|x| x.seconds).collect());
                            row.nodes = p.solves.iter().map(|x| x.nodes).collect();
                            row.objective = p.solves.iter().map(|x| x.objective).collect();
                            row.status = p.solves.iter().map(|x| x.status.clone()).collect();
                        }
                        Err(e) => {
                            row.status = vec![format!("error: {e}")];
                            break;
                        }
                    }
                }
                eprintln!(
                    "  {} / {} / {} done",
                    row.case, row.backend, row.formulation
                );
                rows.push(row);
            }
        }
    }
    out!("stage 1 (contacts and gait), median of {runs} run(s), seconds per receding plan");
    out!(
        "{:<12} {:<20} {:<24} {:>5} {:>9} {:>7} {:>14}  status",
        "case",
        "backend",
        "formulation",
        "plan",
        "seconds",
        "nodes",
        "objective"
    );
    for r in &rows {
        let plans = r.nodes.len();
        let mut total = 0.0;
        for k in 0..plans {
            let mut t: Vec<f64> = r
                .seconds
                .iter()
                .filter_map(|run| run.get(k).copied())
                .collect();
            let t = median(&mut t);
            total += t;
            out!(
                "{:<12} {:<20} {:<24} {:>5} {:>9.3} {:>7} {:>14.4}  {}",
                r.case,
                r.backend,
                r.formulation,
                k,
                t,
                r.nodes[k],
                r.objective[k],
                r.status[k]
            );
        }
        if plans > 1 {
            out!(
                "{:<12} {:<20} {:<24} {:>5} {:>9.3}",
                r.case,
                r.backend,
                r.formulation,
                "all",
                total
            );
        }
        if plans == 0 {
            out!(
                "{:<12} {:<20} {:<24} {:>5} {:>9} {:>7} {:>14}  {}",
                r.case,
                r.backend,
                r.formulation,
                "-",
                "-",
                "-",
                "-",
                r.status.join(" ")
            );
        }
    }

    out!();
    out!("stage 2 (robust SOCP) and ZMP baseline on Clarabel, median of {runs} run(s)");
    out!(
        "{:<22} {:<7} {:>7} {:>7} {:>9} {:>9} {:>9} {:>12}",
        "case",
        "stage",
        "vars",
        "cons",
        "build s",
        "lower s",
        "solve s",
        "min margin"
    );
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
        let cp = ContactPlanner::new(&oa).plan(&s)?;
        let schedule = Schedule::new(&cp, &s)?;
        let case = format!("{name} ({} samples)", schedule.samples.len());
        for stage in ["robust", "zmp"] {
            let (mut solve, mut build, mut lower) = (Vec::new(), Vec::new(), Vec::new());
            let (mut vars, mut cons, mut margin) = (0, 0, f64::NAN);
            for _ in 0..runs {
                let mp = if stage == "robust" {
                    let mplanner = MotionPlanner::new(&clarabel);
                    let model = mplanner.model(&schedule, &s)?;
                    let t0 = Instant::now();
                    let form = ConicForm::from_model(&model)
                        .map_err(|e| CliError::failed(e.to_string()))?;
                    lower.push(t0.elapsed().as_secs_f64());
                    drop(form);
                    mplanner.plan(&schedule, &s)?
                } else {
                    ZmpPlanner::new(&clarabel).plan(&schedule, &s)?
                };
                solve.push(mp.seconds);
                build.push(mp.build_seconds);
                vars = mp.variables;
                cons = mp.constraints;
                margin = mp.min_margin();
            }
            let lower_s = if lower.is_empty() {
                "-".to_string()
            } else {
                format!("{:.4}", median(&mut lower))
            };
            out!(
                "{:<22} {:<7} {:>7} {:>7} {:>9.4} {:>9} {:>9.3} {:>12.4}",
                case,
                stage,
                vars,
                cons,
                median(&mut build),
                lower_s,
                median(&mut solve),
                margin
            );
        }
    }
    Ok(())
}

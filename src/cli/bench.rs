//! `strider bench`: a timing table per scenario, stage, backend and formulation (median of
//! several runs, one core). It measures; it never asserts on time.
//!
//! Besides the library scenarios it builds many-region terrains in code (issue 9, part 3): grids
//! of 40 / 80 / 160 small stepping stones over the steps.json corridor and a 200-stone rubble
//! field, each run with and without per-step region pruning. They are generated here with a
//! hand-written splitmix64 (a few lines, seeded) so the bench does not depend on the terrain
//! generator module.

use super::CliError;
use modeling::{ConicForm, Options, Solver};
use planner::contact::{ContactFormulation, ContactPlanner, GaitEncoding};
use planner::motion::{MotionPlanner, ZmpPlanner};
use planner::scenario::{Horizon, Scenario};
use planner::schedule::Schedule;
use serde_json::json;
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

/// splitmix64, for the seeded terrains of the bench.
struct Mix(u64);
impl Mix {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

fn terrain(name: &str, regions: Vec<serde_json::Value>) -> Result<Scenario, CliError> {
    let v = json!({
        "name": name,
        "robot": "littledog",
        "friction": 0.5,
        "regions": regions,
        "start": {"position": [0.0, 0.0], "yaw": 0.0},
        "goal": {"position": [1.1, 0.0], "yaw": 0.0},
        "horizon": {"steps": 12, "plans": 4},
    });
    Scenario::from_json_value(&v)
        .map_err(|e| CliError::failed(format!("bench terrain {name}: {e}")))
}

/// `rows` rows of 0.05 m square stones at 0.07 m pitch, 20 columns from x = −0.14 (the steps.json
/// corridor), heights jittered in [0, 1 cm]: 2 rows give 40 stones, 4 rows 80, 8 rows 160.
fn stone_grid(rows: usize, seed: u64) -> Result<Scenario, CliError> {
    let ys: &[f64] = match rows {
        2 => &[-0.07, 0.07],
        4 => &[-0.14, -0.07, 0.07, 0.14],
        _ => &[-0.28, -0.21, -0.14, -0.07, 0.07, 0.14, 0.21, 0.28],
    };
    let mut rng = Mix(seed);
    let mut regions = Vec::new();
    for k in 0..20 {
        let cx = -0.14 + 0.07 * k as f64;
        for (m, &cy) in ys.iter().enumerate() {
            let (z, h) = (0.01 * rng.unit(), 0.025);
            regions.push(json!({
                "name": format!("stone_{k}_{m}"),
                "vertices": [[cx - h, cy - h, z], [cx + h, cy - h, z], [cx + h, cy + h, z], [cx - h, cy + h, z]],
            }));
        }
    }
    terrain(&format!("grid{}", regions.len()), regions)
}

/// 200 rubble stones: a 25 × 8 grid at the stance's half pitch (0.0667 × 0.0735 m) with each
/// stone jittered by up to 8 mm, turned by up to ±0.4 rad, 4–5.5 cm wide, 0–3 cm high and tilted
/// by up to ±0.1 in slope.
fn rubble(seed: u64) -> Result<Scenario, CliError> {
    let mut rng = Mix(seed);
    let mut regions = Vec::new();
    for k in 0..25 {
        for m in 0..8 {
            let cx = -0.2 + 0.0667 * k as f64 + rng.range(-0.008, 0.008);
            let cy = 0.0735 * (m as f64 - 4.0) + rng.range(-0.008, 0.008);
            let (turn, half) = (rng.range(-0.4, 0.4), 0.5 * rng.range(0.04, 0.055));
            let (h, gx, gy) = (
                rng.range(0.0, 0.03),
                rng.range(-0.1, 0.1),
                rng.range(-0.1, 0.1),
            );
            let (c, s) = (turn.cos(), turn.sin());
            let vertices: Vec<[f64; 3]> = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                .iter()
                .map(|&(u, v)| {
                    let (dx, dy) = (half * (c * u - s * v), half * (s * u + c * v));
                    [cx + dx, cy + dy, h + gx * dx + gy * dy]
                })
                .collect();
            regions.push(json!({"name": format!("rock_{k}_{m}"), "vertices": vertices}));
        }
    }
    terrain("rubble200", regions)
}

/// The many-region variants: the default formulation with and without region pruning.
fn pruning_variants() -> Vec<(&'static str, ContactFormulation)> {
    let strong = ContactFormulation::default();
    vec![
        ("patterns", strong),
        (
            "patterns, no box rows",
            ContactFormulation {
                region_box_rows: false,
                ..strong
            },
        ),
        (
            "patterns, no height links",
            ContactFormulation {
                height_links: false,
                ..strong
            },
        ),
        (
            "patterns, no pruning",
            ContactFormulation {
                region_pruning: false,
                ..strong
            },
        ),
    ]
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
    integers: Vec<usize>,
    objective: Vec<f64>,
    status: Vec<String>,
}

/// Which formulations a bench case runs.
enum Variants {
    /// The default and matrix encodings; all the equivalent formulations when `true`.
    Encodings(bool),
    /// The default with and without region pruning.
    Pruning,
}

/// Runs the benchmark and prints the tables; `only` keeps the cases whose label contains it.
pub fn run(quick: bool, runs: usize, dir: &Path, only: Option<&str>) -> Result<(), CliError> {
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let backends: [(&str, &dyn Solver); 2] =
        [("outer-approximation", &oa), ("branch-and-bound", &bnb)];
    let limit = Options::default().time_limit(if quick { 30.0 } else { 120.0 });
    let mut cases: Vec<(String, &str, Option<Horizon>, Variants)> = Vec::new();
    let flat: &[usize] = if quick { &[8, 12] } else { &[8, 12, 16, 20] };
    for &n in flat {
        cases.push((
            format!("flat N_f={n}"),
            "flat",
            Some(Horizon { steps: n, plans: 1 }),
            Variants::Encodings(false),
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
        Variants::Encodings(!quick),
    ));
    if !quick {
        cases.push(("blocks".into(), "blocks", None, Variants::Encodings(false)));
        cases.push(("tilted".into(), "tilted", None, Variants::Encodings(false)));
    }
    // Many regions (generated below): 4 plans of 12 steps, or 1 plan with --quick.
    let many_horizon = quick.then_some(Horizon {
        steps: 12,
        plans: 1,
    });
    for name in ["grid40", "grid80", "grid160", "rubble200"] {
        cases.push((name.into(), name, many_horizon, Variants::Pruning));
    }
    if let Some(o) = only {
        cases.retain(|c| c.0.contains(o));
    }
    let mut rows: Vec<ContactRow> = Vec::new();
    for (label, name, horizon, which) in &cases {
        let mut s = match *name {
            "grid40" => stone_grid(2, 40)?,
            "grid80" => stone_grid(4, 80)?,
            "grid160" => stone_grid(8, 160)?,
            "rubble200" => rubble(200)?,
            _ => load(dir, name)?,
        };
        if let Some(h) = horizon {
            s.set_horizon(*h)
                .map_err(|e| CliError::input(e.to_string()))?;
        }
        let vs = match which {
            Variants::Encodings(all) => variants(*all),
            Variants::Pruning => pruning_variants(),
        };
        for (bname, solver) in backends {
            // The many-region terrains run on the outer approximation only (branch-and-bound on
            // Clarabel relaxations takes minutes per plan there).
            if matches!(which, Variants::Pruning) && bname != "outer-approximation" {
                continue;
            }
            for &(fname, f) in &vs {
                let mut row = ContactRow {
                    case: label.clone(),
                    backend: bname.to_string(),
                    formulation: fname,
                    seconds: Vec::new(),
                    nodes: Vec::new(),
                    integers: Vec::new(),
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
                            row.integers = p.solves.iter().map(|x| x.integers).collect();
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
        "{:<12} {:<20} {:<24} {:>5} {:>9} {:>7} {:>8} {:>14}  status",
        "case",
        "backend",
        "formulation",
        "plan",
        "seconds",
        "nodes",
        "integers",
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
                "{:<12} {:<20} {:<24} {:>5} {:>9.3} {:>7} {:>8} {:>14.4}  {}",
                r.case,
                r.backend,
                r.formulation,
                k,
                t,
                r.nodes[k],
                r.integers[k],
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
                "{:<12} {:<20} {:<24} {:>5} {:>9} {:>7} {:>8} {:>14}  {}",
                r.case,
                r.backend,
                r.formulation,
                "-",
                "-",
                "-",
                "-",
                "-",
                r.status.join(" ")
            );
        }
    }

    if only.is_some() {
        return Ok(());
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

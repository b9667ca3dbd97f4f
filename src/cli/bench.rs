//! `strider bench`: a timing table per scenario, stage, backend and formulation (median of
//! several runs, one core). It measures; it never asserts on time.
//!
//! Besides the library scenarios it builds many-region terrains in code (issue 9, part 3): grids
//! of 40 / 80 / 160 small stepping stones over the steps.json corridor with jittered heights
//! (`grid*`), the same counts of stones standing on steps.json's platforms (`platforms*`: heights
//! change only between platforms) and a 200-stone rubble field, each run with and without
//! per-step region pruning. They are generated here with a
//! hand-written splitmix64 (a few lines, seeded) so the bench does not depend on the terrain
//! generator module.
//!
//! `--compare scip` ([`super::scip_compare`]) exports every stage-1 model as it is solved and
//! times SCIP on the same models afterwards; stage 2 stays strider-only.

use super::error::CliError;
use super::scip_compare::{
    print_comparison, probe, run_scip, ComparedPlan, ComparedRow, Recorder, ScipExport, ScipSetup,
};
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

/// The level 0.05 m square stone `stone_{k}_{m}` centred at (`cx`, `cy`) at height `z`.
fn square_stone(k: usize, m: usize, cx: f64, cy: f64, z: f64) -> serde_json::Value {
    let h = 0.025;
    json!({
        "name": format!("stone_{k}_{m}"),
        "vertices": [[cx - h, cy - h, z], [cx + h, cy - h, z], [cx + h, cy + h, z], [cx - h, cy + h, z]],
    })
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
            let z = 0.01 * rng.unit();
            regions.push(square_stone(k, m, cx, cy, z));
        }
    }
    terrain(&format!("grid{}", regions.len()), regions)
}

/// Rows of [`platform_grid`] as multiples of 0.0734 m in y (the start feet stand at ±1).
const PLATFORM_ROWS_2: [i32; 2] = [-1, 1];
const PLATFORM_ROWS_4: [i32; 4] = [-3, -1, 1, 3];
const PLATFORM_ROWS_8: [i32; 8] = [-3, -2, -1, 0, 1, 2, 3, 4];

/// 0.05 m square stones in 20 columns at x = 0.0666·(k − 1) and one row per entry of `rows`
/// (y = 0.0734·m: the stance's pitch, so the start feet stand on stones), each level at the
/// height of the steps.json platform nearest in x to its centre (the one under it, or a
/// neighbour for a centre over a gap): 40, 80 or 160 stones whose heights change only from
/// platform to platform. The 8-row layout's last row (y = 0.294 m) lies beside the platforms'
/// edge at 0.25 m, at their heights.
fn platform_grid(rows: &[i32], steps: &Scenario) -> Result<Scenario, CliError> {
    const PX: f64 = 0.0666;
    const PY: f64 = 0.0734;
    let platform_height = |x: f64, y: f64| {
        let gap = |r: &planner::scenario::Region| {
            let xs = r.vertices().iter().map(|v| v[0]);
            let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x), b.max(x))
            });
            (lo - x).max(x - hi).max(0.0)
        };
        steps
            .regions()
            .iter()
            .min_by(|a, b| gap(a).total_cmp(&gap(b)))
            .map_or(0.0, |r| r.height_at(x, y))
    };
    let mut regions = Vec::new();
    for k in 0..20 {
        let cx = PX * (k as f64 - 1.0);
        for (m, &row) in rows.iter().enumerate() {
            let cy = PY * f64::from(row);
            let z = platform_height(cx, cy);
            regions.push(square_stone(k, m, cx, cy, z));
        }
    }
    terrain(&format!("platforms{}", regions.len()), regions)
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

/// The many-region variants: the default formulation with and without region pruning and its
/// valid rows, and with the region-transition formulation.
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
        (
            "patterns, transitions",
            ContactFormulation {
                region_transitions: true,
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
    /// With `--compare scip`: each plan's model id in the SCIP manifest (or why it has none).
    scip: Vec<Result<String, String>>,
}

impl ContactRow {
    fn new(case: &str, backend: &str, formulation: &'static str) -> Self {
        ContactRow {
            case: case.to_string(),
            backend: backend.to_string(),
            formulation,
            seconds: Vec::new(),
            nodes: Vec::new(),
            integers: Vec::new(),
            objective: Vec::new(),
            status: Vec::new(),
            scip: Vec::new(),
        }
    }

    /// The median seconds of receding plan `k` over the runs.
    fn median_seconds(&self, k: usize) -> f64 {
        let mut t: Vec<f64> = self
            .seconds
            .iter()
            .filter_map(|run| run.get(k).copied())
            .collect();
        median(&mut t)
    }
}

/// Which formulations a bench case runs.
enum Variants {
    /// The default and matrix encodings; all the equivalent formulations when `true`.
    Encodings(bool),
    /// The default with and without region pruning.
    Pruning,
}

/// One stage-1 case: a label, the scenario (a library file or a generated terrain), an optional
/// horizon override and its formulations.
struct Case {
    label: String,
    name: &'static str,
    horizon: Option<Horizon>,
    which: Variants,
}

/// What `strider bench` runs.
pub struct BenchArgs<'a> {
    /// Fewer, shorter cases.
    pub quick: bool,
    /// Runs per case (the median is reported).
    pub runs: usize,
    /// Directory of the scenario files.
    pub dir: &'a Path,
    /// Keep the stage-1 cases whose label contains this; skip stage 2.
    pub only: Option<&'a str>,
    /// Threads of the stage-1 backends (`Options::threads`).
    pub threads: usize,
    /// `--compare scip`: time SCIP on every stage-1 model too.
    pub scip: Option<ScipSetup>,
}

/// The stage-1 cases of the bench (`--quick`: fewer and shorter), filtered by `only`.
fn cases(quick: bool, only: Option<&str>) -> Vec<Case> {
    let mut cases = Vec::new();
    let flat: &[usize] = if quick { &[8, 12] } else { &[8, 12, 16, 20] };
    for &n in flat {
        cases.push(Case {
            label: format!("flat N_f={n}"),
            name: "flat",
            horizon: Some(Horizon { steps: n, plans: 1 }),
            which: Variants::Encodings(false),
        });
    }
    cases.push(Case {
        label: "steps".into(),
        name: "steps",
        horizon: quick.then_some(Horizon {
            steps: 12,
            plans: 1,
        }),
        which: Variants::Encodings(!quick),
    });
    if !quick {
        for name in ["blocks", "tilted"] {
            cases.push(Case {
                label: name.into(),
                name,
                horizon: None,
                which: Variants::Encodings(false),
            });
        }
    }
    // Many regions (generated here): 4 plans of 12 steps, or 1 plan with --quick.
    let many_horizon = quick.then_some(Horizon {
        steps: 12,
        plans: 1,
    });
    for name in [
        "grid40",
        "grid80",
        "grid160",
        "platforms40",
        "platforms80",
        "platforms160",
        "rubble200",
    ] {
        cases.push(Case {
            label: name.into(),
            name,
            horizon: many_horizon,
            which: Variants::Pruning,
        });
    }
    if let Some(o) = only {
        cases.retain(|c| c.label.contains(o));
    }
    cases
}

/// The scenario of a case, with its horizon override.
fn case_scenario(case: &Case, dir: &Path) -> Result<Scenario, CliError> {
    let mut s = match case.name {
        "grid40" => stone_grid(2, 40)?,
        "grid80" => stone_grid(4, 80)?,
        "grid160" => stone_grid(8, 160)?,
        "rubble200" => rubble(200)?,
        "platforms40" => platform_grid(&PLATFORM_ROWS_2, &load(dir, "steps")?)?,
        "platforms80" => platform_grid(&PLATFORM_ROWS_4, &load(dir, "steps")?)?,
        "platforms160" => platform_grid(&PLATFORM_ROWS_8, &load(dir, "steps")?)?,
        name => load(dir, name)?,
    };
    if let Some(h) = case.horizon {
        s.set_horizon(h)
            .map_err(|e| CliError::input(e.to_string()))?;
    }
    Ok(s)
}

/// Times one case / backend / formulation `runs` times. With `export`, the first run solves
/// through a [`Recorder`] and its models go to the SCIP export.
fn time_row(
    mut row: ContactRow,
    solver: &dyn Solver,
    f: ContactFormulation,
    s: &Scenario,
    limit: &Options,
    runs: usize,
    mut export: Option<&mut ScipExport>,
) -> Result<ContactRow, CliError> {
    for run in 0..runs {
        let recorder = Recorder::new(solver);
        let record = run == 0 && export.is_some();
        let backend: &dyn Solver = if record { &recorder } else { solver };
        let planner = ContactPlanner::new(backend)
            .with_options(limit.clone())
            .with_formulation(f);
        let result = planner.plan(s);
        if let (true, Some(ex)) = (record, export.as_deref_mut()) {
            for rec in recorder.take() {
                row.scip.push(ex.add(rec)?);
            }
        }
        match result {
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
    Ok(row)
}

/// Times every stage-1 case on both backends and each of its formulations.
fn contact_rows(
    args: &BenchArgs,
    limit: &Options,
    mut export: Option<&mut ScipExport>,
) -> Result<Vec<ContactRow>, CliError> {
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let lp_bnb = solvers::BranchAndBound::lp_nlp();
    let portfolio = solvers::Portfolio::mixed_integer();
    let mut backends: Vec<(&str, &dyn Solver)> = vec![
        ("outer-approximation", &oa),
        ("branch-and-bound", &bnb),
        ("lp-branch-and-bound", &lp_bnb),
    ];
    // The portfolio races only with two threads or more (on one it is its first member).
    if args.threads >= 2 {
        backends.push(("portfolio", &portfolio));
    }
    let mut rows: Vec<ContactRow> = Vec::new();
    for case in cases(args.quick, args.only) {
        let s = case_scenario(&case, args.dir)?;
        let vs = match case.which {
            Variants::Encodings(all) => variants(all),
            Variants::Pruning => pruning_variants(),
        };
        for &(bname, solver) in &backends {
            // The many-region terrains run on the outer approximation only: branch-and-bound
            // takes minutes per plan there on Clarabel relaxations, and on LP relaxations hit
            // the 30 s limit on grid80 and grid160 (solvers/BENCHMARKS.md).
            // The portfolio (with two threads) races outer approximation there.
            let grids_ok = matches!(bname, "outer-approximation" | "portfolio");
            if matches!(case.which, Variants::Pruning) && !grids_ok {
                continue;
            }
            for &(fname, f) in &vs {
                let row = ContactRow::new(&case.label, bname, fname);
                let row = time_row(row, solver, f, &s, limit, args.runs, export.as_deref_mut())?;
                eprintln!(
                    "  {} / {} / {} done",
                    row.case, row.backend, row.formulation
                );
                rows.push(row);
            }
        }
    }
    Ok(rows)
}

/// Prints the stage-1 table: one line per receding plan, the total of multi-plan rows.
fn print_contact_table(rows: &[ContactRow], runs: usize, threads: usize) {
    out!(
        "stage 1 (contacts and gait), median of {runs} run(s), seconds per receding plan, \
         {threads} thread(s)"
    );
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
    for r in rows {
        let plans = r.nodes.len();
        let mut total = 0.0;
        for k in 0..plans {
            let t = r.median_seconds(k);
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
}

/// The stage-1 rows as the comparison table reads them.
fn compared_rows(rows: &[ContactRow]) -> Vec<ComparedRow> {
    rows.iter()
        .map(|r| ComparedRow {
            case: r.case.clone(),
            backend: r.backend.clone(),
            formulation: r.formulation.to_string(),
            plans: (0..r.nodes.len())
                .map(|k| ComparedPlan {
                    seconds: r.median_seconds(k),
                    objective: r.objective[k],
                    finished: matches!(r.status[k].as_str(), "optimal" | "almost-optimal"),
                    model: r.scip.get(k).cloned().unwrap_or(Err("not recorded".into())),
                })
                .collect(),
            error: (r.nodes.is_empty()).then(|| r.status.join(" ")),
        })
        .collect()
}

/// Times SCIP on the exported models and prints the comparison table.
fn compare_with_scip(
    setup: &ScipSetup,
    export: &ScipExport,
    rows: &[ContactRow],
    args: &BenchArgs,
    time_limit: f64,
) -> Result<(), CliError> {
    let manifest = export.write_manifest(time_limit, args.runs)?;
    eprintln!(
        "  SCIP: {} distinct model(s) of {} in {}",
        export.len(),
        export.added,
        manifest.display()
    );
    let scip = run_scip(setup, &manifest)?;
    out!();
    print_comparison(&compared_rows(rows), &scip, args.runs, time_limit);
    Ok(())
}

/// Prints the stage-2 table: the robust SOCP and the ZMP baseline on Clarabel.
fn bench_motion(quick: bool, runs: usize, dir: &Path) -> Result<(), CliError> {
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
    let oa = solvers::OuterApproximation::new();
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
            motion_row(&case, stage, &schedule, &s, runs)?;
        }
    }
    Ok(())
}

/// Times one stage-2 row (`robust` or `zmp`) and prints it.
fn motion_row(
    case: &str,
    stage: &str,
    schedule: &Schedule,
    s: &Scenario,
    runs: usize,
) -> Result<(), CliError> {
    let clarabel = solvers::Clarabel::new();
    let (mut solve, mut build, mut lower) = (Vec::new(), Vec::new(), Vec::new());
    let (mut vars, mut cons, mut margin) = (0, 0, f64::NAN);
    for _ in 0..runs {
        let mp = if stage == "robust" {
            let mplanner = MotionPlanner::new(&clarabel);
            let model = mplanner.model(schedule, s)?;
            let t0 = Instant::now();
            let form =
                ConicForm::from_model(&model).map_err(|e| CliError::failed(e.to_string()))?;
            lower.push(t0.elapsed().as_secs_f64());
            drop(form);
            mplanner.plan(schedule, s)?
        } else {
            ZmpPlanner::new(&clarabel).plan(schedule, s)?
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
    Ok(())
}

/// Runs the benchmark and prints the tables: stage 1 (with `--compare scip`, SCIP on the same
/// models after it), then stage 2 unless `only` is given.
pub fn run(args: &BenchArgs) -> Result<(), CliError> {
    let time_limit = if args.quick { 30.0 } else { 120.0 };
    let limit = Options::default()
        .time_limit(time_limit)
        .threads(args.threads);
    let mut export = match &args.scip {
        Some(setup) => {
            let version = probe(setup)?;
            eprintln!("  comparing with {version} ({})", setup.python.display());
            Some(ScipExport::new(&setup.dir)?)
        }
        None => None,
    };
    let rows = contact_rows(args, &limit, export.as_mut())?;
    print_contact_table(&rows, args.runs, args.threads);
    if let (Some(setup), Some(export)) = (&args.scip, &export) {
        compare_with_scip(setup, export, &rows, args, time_limit)?;
    }
    if args.only.is_some() {
        return Ok(());
    }
    out!();
    bench_motion(args.quick, args.runs, args.dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok<T>(r: Result<T, CliError>) -> T {
        r.unwrap_or_else(|e| panic!("{}", e.message))
    }

    /// With an export, every receding plan's model is recorded as it was solved: plan 1's file is
    /// the model `model_of_plan` builds from plan 0's solution, not plan 0's model again.
    #[test]
    fn each_receding_plan_exports_the_model_strider_solved() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
        let mut s = ok(load(&dir, "flat"));
        s.set_horizon(Horizon { steps: 8, plans: 2 }).unwrap();
        let out = std::env::temp_dir().join(format!("strider-bench-export-{}", std::process::id()));
        let mut export = ok(ScipExport::new(&out));
        let oa = solvers::OuterApproximation::new();
        let limit = Options::default().time_limit(30.0);
        let f = ContactFormulation::default();
        let row = ContactRow::new("flat", "outer-approximation", "patterns");
        let row = ok(time_row(row, &oa, f, &s, &limit, 2, Some(&mut export)));
        assert_eq!(row.seconds.len(), 2, "two timed runs");
        let ids: Vec<String> = row.scip.iter().map(|r| r.clone().unwrap()).collect();
        assert_eq!(ids, ["m0", "m1"], "one model per plan, recorded once");
        let planner = ContactPlanner::new(&oa)
            .with_options(limit)
            .with_formulation(f);
        for (k, id) in ids.iter().enumerate() {
            let file = std::fs::read_to_string(out.join(format!("{id}.mps"))).unwrap();
            let expected = planner
                .model_of_plan(&s, k)
                .unwrap()
                .model
                .to_mps()
                .unwrap();
            assert_eq!(file, expected, "plan {k}");
        }
        let manifest = ok(export.write_manifest(30.0, 1));
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(manifest).unwrap()).unwrap();
        for (k, m) in v["models"].as_array().unwrap().iter().enumerate() {
            assert_eq!(m["gap"], s.contact().mip_gap);
            let j = m["strider_objective"].as_f64().unwrap();
            assert!(
                (j - row.objective[k]).abs() <= 1e-9 * j.abs(),
                "plan {k}: {j}"
            );
        }
        let _ = std::fs::remove_dir_all(&out);
    }
}

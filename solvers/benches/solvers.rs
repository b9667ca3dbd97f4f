//! `cargo bench -p solvers`: a table of the backends on problem families of growing size.
//!
//! Families (all seeded, see `tests/problems/random.rs`):
//! - `miqp-random`: random MIQPs with 20/40/80 binaries (continuous variables = binaries / 2, rows,
//!   implications and a sum-of-squares objective built around a known feasible point);
//! - `footstep`: the footstep-like region assignment MIQP — feet each choosing one of several
//!   rectangular stepping stones via implications, reach rows between consecutive feet and a
//!   quadratic pull of the last foot to the goal (20/40/80 binaries);
//! - `misocp-random`: random MISOCPs with 20/40 binaries (cone rows and a norm objective);
//! - `milp-random`: random MILPs with 20/40/80 integer variables (binaries and general integers).
//!
//! Per (family, size, backend): the median wall-clock time of `RUNS` solves (default 3; the
//! solves are deterministic, so nodes and bounds are the same in every run), nodes, relaxations,
//! the root bound before and after presolve, the status and the objective. Every solve has a time
//! limit (default 60 s), so a row may end in `time-limit`. Nothing is asserted on time.
//!
//! A second table measures how well time limits hold: each engine on a model that outlasts the
//! limit (`random::miqp(7080, 40, 80)` for branch-and-bound and outer approximation, the 4 × 30
//! market split for HiGHS and branch-and-bound) with limits 0.5 s and 2 s; printed: the wall
//! clock at return, the overrun, and whether it is within `5 % + 50 ms`.
//!
//! Environment: `STRIDER_BENCH_RUNS`, `STRIDER_BENCH_TIME_LIMIT` (seconds), `STRIDER_BENCH_MAX`
//! (largest size to run; default 80). Run without `--bench` (e.g. `cargo test --benches`), the
//! binary does one quick pass on the smallest sizes only.

#[path = "../tests/problems/mod.rs"]
mod problems;

use modeling::{Model, Options, Solution, Solver, Status};
use problems::random;

fn env_or<T: std::str::FromStr>(key: &str, default: T) -> T {
    std::env::var(key)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

struct Row {
    family: &'static str,
    size: usize,
    backend: String,
    status: String,
    median: f64,
    nodes: u64,
    relaxations: u64,
    root: Option<f64>,
    root_presolved: Option<f64>,
    objective: f64,
    gap: f64,
}

fn fmt_opt(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.4}"),
        _ => "–".into(),
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

fn bench_one(
    family: &'static str,
    size: usize,
    model: &Model,
    backend: &dyn Solver,
    runs: usize,
    opts: &Options,
) -> Row {
    let mut times = Vec::new();
    let mut last: Option<Result<Solution, String>> = None;
    for _ in 0..runs {
        let t = std::time::Instant::now();
        let r = backend.solve(model, opts).map_err(|e| e.to_string());
        times.push(t.elapsed().as_secs_f64());
        let stop = match &r {
            Err(_) => true,
            Ok(s) => s.status == Status::TimeLimit,
        };
        last = Some(r);
        if stop {
            break; // a time-limited run is not repeated
        }
    }
    let median = median(times);
    match last {
        Some(Ok(s)) => {
            let check = if s.has_point() && !model.check(&s, 1e-6).is_empty() {
                " (check failed)"
            } else {
                ""
            };
            Row {
                family,
                size,
                backend: backend.name().to_string(),
                status: format!("{}{check}", s.status.name()),
                median,
                nodes: s.stats.nodes,
                relaxations: s.stats.relaxations,
                root: s.stats.root_bound,
                root_presolved: s.stats.root_bound_presolved,
                objective: s.objective,
                gap: s.gap(),
            }
        }
        Some(Err(e)) => Row {
            family,
            size,
            backend: backend.name().to_string(),
            status: format!("error: {}", e.chars().take(40).collect::<String>()),
            median,
            nodes: 0,
            relaxations: 0,
            root: None,
            root_presolved: None,
            objective: f64::NAN,
            gap: f64::NAN,
        },
        None => Row {
            family,
            size,
            backend: backend.name().to_string(),
            status: "not run".into(),
            median,
            nodes: 0,
            relaxations: 0,
            root: None,
            root_presolved: None,
            objective: f64::NAN,
            gap: f64::NAN,
        },
    }
}

fn main() {
    let bench_mode = std::env::args().any(|a| a == "--bench");
    let runs: usize = if bench_mode {
        env_or("STRIDER_BENCH_RUNS", 3usize).max(1)
    } else {
        1
    };
    let limit: f64 = env_or(
        "STRIDER_BENCH_TIME_LIMIT",
        if bench_mode { 60.0 } else { 10.0 },
    );
    let max_size: usize = if bench_mode {
        env_or("STRIDER_BENCH_MAX", 80usize)
    } else {
        20
    };
    let opts = Options::default().time_limit(limit);

    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let lp_bnb = solvers::BranchAndBound::lp_nlp();
    let highs = solvers::Highs::new();
    let good = solvers::GoodLp::new();
    let mixed: [&dyn Solver; 3] = [&bnb, &oa, &lp_bnb];
    let linear: [&dyn Solver; 4] = [&highs, &good, &bnb, &lp_bnb];

    type Family = (&'static str, Vec<usize>, fn(usize) -> Model, bool);
    let families: Vec<Family> = vec![
        (
            "miqp-random",
            vec![20, 40, 80],
            |n| {
                random::miqp(7_000 + n as u64, n / 2, n)
                    .model(None)
                    .expect("miqp")
            },
            false,
        ),
        (
            "footstep",
            vec![20, 40, 80],
            |n| {
                let (feet, regions) = match n {
                    20 => (4, 5),
                    40 => (8, 5),
                    _ => (10, 8),
                };
                random::footstep(feet, regions, 11).expect("footstep").0
            },
            false,
        ),
        (
            "misocp-random",
            vec![20, 40],
            |n| {
                random::misocp(8_000 + n as u64, n / 2, n)
                    .model(None)
                    .expect("misocp")
            },
            false,
        ),
        (
            "milp-random",
            vec![20, 40, 80],
            |n| {
                random::milp(9_000 + n as u64, n / 2, n / 4, n - n / 4)
                    .model(None)
                    .expect("milp")
            },
            true,
        ),
    ];

    let mut rows = Vec::new();
    println!(
        "solvers benchmark: {runs} run(s) per cell, time limit {limit} s, 1 thread, {} core(s) available",
        std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)
    );
    for (family, sizes, build, is_linear) in &families {
        for &n in sizes.iter().filter(|&&n| n <= max_size) {
            let m = build(n);
            let backends: &[&dyn Solver] = if *is_linear { &linear } else { &mixed };
            for b in backends {
                let row = bench_one(family, n, &m, *b, runs, &opts);
                eprintln!(
                    "  {family} {n} {}: {} in {:.3}s",
                    row.backend, row.status, row.median
                );
                rows.push(row);
            }
        }
    }

    println!();
    println!("| family | binaries/ints | backend | status | median s | nodes | relaxations | root bound | root bound (presolved) | objective | gap |");
    println!("|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|");
    for r in &rows {
        println!(
            "| {} | {} | {} | {} | {:.3} | {} | {} | {} | {} | {:.6} | {:.1e} |",
            r.family,
            r.size,
            r.backend,
            r.status,
            r.median,
            r.nodes,
            r.relaxations,
            fmt_opt(r.root),
            fmt_opt(r.root_presolved),
            r.objective,
            r.gap
        );
    }
    time_limit_table(bench_mode);
    println!();
    println!("fastest optimal backend per family and size:");
    let mut keys: Vec<(&str, usize)> = rows.iter().map(|r| (r.family, r.size)).collect();
    keys.dedup();
    for (f, n) in keys {
        let best = rows
            .iter()
            .filter(|r| r.family == f && r.size == n && r.status == "optimal")
            .min_by(|a, b| a.median.total_cmp(&b.median));
        match best {
            Some(r) => println!("  {f} {n}: {} ({:.3}s)", r.backend, r.median),
            None => println!("  {f} {n}: no backend proved optimality within the limit"),
        }
    }
}

/// How well time limits hold (see the module docs); in quick mode only the 0.5 s limit.
fn time_limit_table(bench_mode: bool) {
    let miqp = random::miqp(7_080, 40, 80).model(None).expect("miqp");
    let split = random::market_split(4, 30, 3).expect("market split");
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let lp_bnb = solvers::BranchAndBound::lp_nlp();
    let highs = solvers::Highs::new();
    let cases: [(&Model, &dyn Solver); 5] = [
        (&miqp, &bnb),
        (&miqp, &oa),
        (&miqp, &lp_bnb),
        (&split, &highs),
        (&split, &bnb),
    ];
    let limits: &[f64] = if bench_mode { &[0.5, 2.0] } else { &[0.5] };
    println!();
    println!("| model | backend | limit s | returned after s | overrun ms | within 5 % + 50 ms | status |");
    println!("|---|---|---:|---:|---:|---|---|");
    for &limit in limits {
        for (m, b) in cases {
            let t = std::time::Instant::now();
            let status = match b.solve(m, &Options::default().time_limit(limit)) {
                Ok(s) => s.status.to_string(),
                Err(e) => format!("error: {e}"),
            };
            let elapsed = t.elapsed().as_secs_f64();
            println!(
                "| {} | {} | {limit} | {elapsed:.3} | {:.0} | {} | {status} |",
                m.name(),
                b.name(),
                (elapsed - limit) * 1e3,
                if elapsed <= limit * 1.05 + 0.05 {
                    "yes"
                } else {
                    "no"
                }
            );
        }
    }
}

//! Replanning latency (issue 13): consecutive stage-1 replans of `N_f = 8` movable steps on
//! `scenarios/flat.json` with a moving goal, through [`planner::contact::Replanner`].
//!
//! The goal starts 3 m ahead and moves 1 mm sideways per replan; every `advance` replans the
//! robot "executes" the plan's first cycle (the stance becomes the plan's first block of four
//! footsteps). Each backend runs with the replanner's warm start (every call starts from the
//! previous answer) and, marked `cold`, without it; every row keeps the model between calls with
//! the same stance (the replanner's default) except those marked `declared` (every model declared
//! anew, `Replanner::with_kept_model(false)`). Prints the median, p90, p99 and largest latency
//! per backend, the share of a replan spent outside the backend's solve (validation, declaration
//! or objective update, check), and how many calls kept the model.
//!
//! `cargo run --release --example replan_latency -- [REPLANS] [ADVANCE]` (defaults 1000, 50).

use modeling::Solver;
use planner::contact::{ContactPlanner, Replanner};
use planner::scenario::{Horizon, Scenario, TrunkPose};
use std::error::Error;

/// Latencies (s) of one backend's run.
pub struct Latencies {
    /// Backend name.
    pub backend: String,
    /// Wall time of every replan call.
    pub total: Vec<f64>,
    /// The backend's solve time of every call.
    pub solve: Vec<f64>,
    /// Objective of every replan.
    pub objective: Vec<f64>,
    /// Calls that kept the previous model.
    pub kept: usize,
}

/// The `q`-quantile (nearest rank) of `v`.
pub fn quantile(v: &[f64], q: f64) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    if s.is_empty() {
        return f64::NAN;
    }
    let k = ((q * s.len() as f64).ceil() as usize).clamp(1, s.len()) - 1;
    s[k]
}

/// Runs `replans` consecutive replans on `solver`, advancing the stance every `advance` calls,
/// each call starting from the previous answer when `warm` ([`Replanner::with_warm_start`]) and
/// keeping the model between calls of one stance when `keep` ([`Replanner::with_kept_model`]).
pub fn run(
    solver: &dyn Solver,
    replans: usize,
    advance: usize,
    (warm, keep): (bool, bool),
) -> Result<Latencies, Box<dyn Error>> {
    let mut scenario =
        Scenario::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/flat.json"))?;
    scenario.set_horizon(Horizon { steps: 8, plans: 1 })?;
    let mut replanner: Replanner<'_> = ContactPlanner::new(solver)
        .replanner(&scenario)?
        .with_warm_start(warm)
        .with_kept_model(keep);
    let mut stance = scenario.start_stance();
    let mut yaw = scenario.start().pose.yaw;
    let legs = stance.len();
    let mut out = Latencies {
        backend: solver.name().to_string(),
        total: Vec::with_capacity(replans),
        solve: Vec::with_capacity(replans),
        objective: Vec::with_capacity(replans),
        kept: 0,
    };
    for k in 0..replans {
        let trunk = planner::pipeline::trunk_of(&stance);
        let goal = TrunkPose {
            position: [trunk[0] + 3.0, 0.001 * (k % 200) as f64 - 0.1],
            yaw: 0.0,
        };
        let r = replanner.replan(&stance, yaw, goal)?;
        out.total.push(r.seconds);
        out.solve.push(r.solve_seconds);
        out.objective.push(r.plan.solves[0].objective);
        out.kept += usize::from(r.kept_model);
        if advance > 0 && (k + 1) % advance == 0 {
            // Execute the first cycle: the footsteps after the start stance, first block.
            let first: Vec<_> = r.plan.footsteps[legs..2 * legs].to_vec();
            for f in &first {
                stance[f.leg_index] = f.position;
            }
            yaw = first.last().map_or(yaw, |f| f.yaw);
        }
    }
    Ok(out)
}

fn main() -> Result<(), Box<dyn Error>> {
    let mut args = std::env::args().skip(1);
    let replans: usize = args.next().map_or(Ok(1000), |a| a.parse())?;
    let advance: usize = args.next().map_or(Ok(50), |a| a.parse())?;
    let bnb = solvers::BranchAndBound::new();
    // For replanning: no relaxation before presolve (it only feeds `Stats::root_bound`).
    let bnb_fast = solvers::BranchAndBound::new()
        .with_settings(solvers::bnb::BnbSettings::default().root_bound_before_presolve(false));
    let bnb_nopre = solvers::BranchAndBound::new().with_settings(
        solvers::bnb::BnbSettings::default()
            .root_bound_before_presolve(false)
            .presolve(false),
    );
    // Nodes on HiGHS (stage 1 is an MIQP: no cones): one instance kept per worker, a node only
    // changes column bounds, so HiGHS restarts from the previous node's answer.
    let highs_nodes = || Box::new(solvers::highs::HighsRelaxations::new());
    let bnb_highs = solvers::BranchAndBound::with_relaxation(highs_nodes());
    let bnb_highs_fast = solvers::BranchAndBound::with_relaxation(highs_nodes())
        .with_settings(solvers::bnb::BnbSettings::default().root_bound_before_presolve(false));
    // LP/NLP-based: nodes are HiGHS LPs over outer-approximation cuts (Clarabel for the first
    // solve of each model and to polish integral points).
    let bnb_lp = solvers::BranchAndBound::lp_nlp()
        .with_settings(solvers::bnb::BnbSettings::default().root_bound_before_presolve(false));
    let oa = solvers::OuterApproximation::new();
    println!("{replans} replans, flat.json, N_f = 8, stance advanced every {advance}");
    println!(
        "{:<26} {:>9} {:>9} {:>9} {:>9} {:>13} {:>6}",
        "backend", "median ms", "p90 ms", "p99 ms", "max ms", "outside solve", "kept"
    );
    let (warm, cold) = ((true, true), (false, true));
    let declared = (true, false);
    let runs: [(&str, &dyn Solver, (bool, bool)); 15] = [
        ("branch-and-bound", &bnb, warm),
        ("  cold", &bnb, cold),
        ("  no root bound", &bnb_fast, warm),
        ("  no root bound, cold", &bnb_fast, cold),
        ("  no root bound, declared", &bnb_fast, declared),
        ("  … and no presolve", &bnb_nopre, warm),
        ("  HiGHS nodes", &bnb_highs, warm),
        ("  HiGHS, no root bound", &bnb_highs_fast, warm),
        ("  HiGHS, … cold", &bnb_highs_fast, cold),
        ("lp-branch-and-bound", &bnb_lp, warm),
        ("  cold", &bnb_lp, cold),
        ("  declared", &bnb_lp, declared),
        ("outer-approximation", &oa, warm),
        ("  cold", &oa, cold),
        ("  declared", &oa, declared),
    ];
    for (label, solver, mode) in runs {
        let mut l = run(solver, replans, advance, mode)?;
        l.backend = label.to_string();
        let ms = |q: f64| 1e3 * quantile(&l.total, q);
        let outside: f64 = l
            .total
            .iter()
            .zip(&l.solve)
            .map(|(t, s)| t - s)
            .sum::<f64>()
            / l.total.iter().sum::<f64>();
        println!(
            "{:<26} {:>9.2} {:>9.2} {:>9.2} {:>9.2} {:>11.0} % {:>6}",
            l.backend,
            ms(0.5),
            ms(0.9),
            ms(0.99),
            ms(1.0),
            100.0 * outside,
            l.kept
        );
    }
    Ok(())
}

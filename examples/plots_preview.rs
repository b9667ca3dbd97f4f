//! Preview of the `strider plan` SVG plots (`src/plots.rs`).
//!
//! ```text
//! cargo run --release --example plots_preview -- [INPUT] [OUT_DIR] [STEPS] [PLANS]
//! ```
//!
//! `INPUT` is either a plan file (`plan.json`, PLAN_FORMAT.md) or a scenario file; a scenario is
//! planned end to end first (stage 1 with branch-and-bound, stage 2 and the ZMP baseline with
//! Clarabel), with the horizon overridden to `STEPS` steps and `PLANS` plans when given, and the
//! plan is written to `OUT_DIR/plan.json` beside the plots. Defaults: `scenarios/flat.json`,
//! `/tmp/plots`, 8 steps, 1 plan.

#[path = "../src/plots.rs"]
mod plots;

use planner::contact::ContactPlanner;
use planner::motion::{MotionPlanner, ZmpPlanner};
use planner::scenario::{Horizon, Scenario};
use planner::schedule::Schedule;
use planner::Plan;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

fn plan_scenario(path: &Path, steps: usize, plans: usize) -> Result<Plan, String> {
    let mut s = Scenario::from_file(path).map_err(|e| format!("{}: {e}", path.display()))?;
    s.set_horizon(Horizon { steps, plans })
        .map_err(|e| format!("horizon: {e}"))?;
    let bnb = solvers::BranchAndBound::new();
    let clarabel = solvers::Clarabel::new();
    let cp = ContactPlanner::new(&bnb)
        .plan(&s)
        .map_err(|e| format!("stage 1: {e}"))?;
    let schedule = Schedule::new(&cp, &s).map_err(|e| format!("schedule: {e}"))?;
    let motion = MotionPlanner::new(&clarabel)
        .plan(&schedule, &s)
        .map_err(|e| format!("stage 2: {e}"))?;
    let zmp = ZmpPlanner::new(&clarabel)
        .plan(&schedule, &s)
        .map_err(|e| format!("ZMP baseline: {e}"))?;
    Ok(Plan::new(&s, cp, motion, zmp))
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let input = PathBuf::from(args.first().map_or("scenarios/flat.json", |s| s.as_str()));
    let out = PathBuf::from(args.get(1).map_or("/tmp/plots", |s| s.as_str()));
    let number = |i: usize, default: usize| -> Result<usize, String> {
        args.get(i).map_or(Ok(default), |s| {
            s.parse()
                .map_err(|_| format!("argument {}: `{s}` is not a count", i + 1))
        })
    };
    let (steps, plans) = (number(2, 8)?, number(3, 1)?);
    let text = std::fs::read_to_string(&input).map_err(|e| format!("{}: {e}", input.display()))?;
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let plan = match serde_json::from_str::<Plan>(&text) {
        Ok(plan) => plan,
        Err(_) => {
            let plan = plan_scenario(&input, steps, plans)?;
            let file = out.join("plan.json");
            let json = serde_json::to_string_pretty(&plan).map_err(|e| e.to_string())?;
            std::fs::write(&file, json).map_err(|e| format!("{}: {e}", file.display()))?;
            println!("wrote {}", file.display());
            plan
        }
    };
    for path in plots::write_plots(&plan, &out)? {
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

//! The paper's rough-terrain experiment (FORMULATION.md §9.2): `scenarios/steps.json`, four
//! receding plans of 12 movable steps, μ = 0.5. Prints the gait, the solve statistics, and the
//! minimum CWC margins of the robust plan and of the ZMP baseline.
//!
//! `cargo run --release --example rough_terrain`

use planner::contact::EngineByRegions;
use planner::scenario::Scenario;
use planner::Pipeline;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scenario =
        Scenario::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/steps.json"))?;
    // The command line's default stage-1 backend `auto`: LP/NLP branch-and-bound, or outer
    // approximation on models with many regions per step (here: LP/NLP on every plan).
    let auto = EngineByRegions::new(
        Box::new(solvers::BranchAndBound::lp_nlp()),
        Box::new(solvers::OuterApproximation::new()),
    );
    let clarabel = solvers::Clarabel::new();
    let plan = Pipeline::new(&auto, &clarabel).run(&scenario)?;
    for s in &plan.contact_solves {
        println!(
            "contact plan {}: {} {} objective {:.4} bound {:.4} nodes {} in {:.3} s",
            s.plan, s.backend, s.status, s.objective, s.best_bound, s.nodes, s.seconds
        );
    }
    let gait: Vec<String> = plan
        .phases
        .iter()
        .map(|p| format!("{{{}}}", p.swing.join(",")))
        .collect();
    println!("gait ({} phases): {}", plan.phases.len(), gait.join(" "));
    println!(
        "robust motion: {} in {:.3} s ({} samples), min margin {:.4}",
        plan.motion.status,
        plan.motion.seconds,
        plan.motion.samples.len(),
        plan.motion.min_margin()
    );
    println!(
        "ZMP baseline: {} in {:.3} s, min margin {:.4}",
        plan.zmp_baseline.status,
        plan.zmp_baseline.seconds,
        plan.zmp_baseline.min_margin()
    );
    Ok(())
}

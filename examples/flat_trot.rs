//! The paper's flat-terrain experiment (FORMULATION.md §9.1): `scenarios/flat.json`, one plan of
//! 16 movable steps, μ = 1. Stage 1 finds a trot (Σt = 72); the robust and ZMP CoM paths are close.
//! Prints the gait, Σt, the stage-1 statistics, and the RMS distance between the two CoM paths.
//!
//! `cargo run --release --example flat_trot`

use planner::scenario::Scenario;
use planner::Pipeline;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scenario =
        Scenario::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/flat.json"))?;
    let (oa, clarabel) = (solvers::OuterApproximation::new(), solvers::Clarabel::new());
    let plan = Pipeline::new(&oa, &clarabel).run(&scenario)?;
    let s = &plan.contact_solves[0];
    println!(
        "stage 1: {} objective {:.4} in {:.3} s",
        s.status, s.objective, s.seconds
    );
    let gait: Vec<String> = plan
        .phases
        .iter()
        .map(|p| format!("{{{}}}", p.swing.join(",")))
        .collect();
    println!("gait: {}", gait.join(" "));
    println!(
        "Σt = {} (a trot of 16 steps: 72)",
        plan.footsteps.iter().map(|f| f.phase).sum::<usize>()
    );
    let n = plan.motion.samples.len() as f64;
    let rms = (plan
        .motion
        .samples
        .iter()
        .zip(&plan.zmp_baseline.samples)
        .map(|(a, b)| (a.com[0] - b.com[0]).powi(2) + (a.com[1] - b.com[1]).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    println!(
        "robust vs ZMP CoM: RMS xy difference {:.2} mm over {} samples",
        1e3 * rms,
        n
    );
    Ok(())
}

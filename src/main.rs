//! The `strider` command line: plan, export, check, scenarios.

use clap::{Parser, Subcommand, ValueEnum};
use planner::contact::ContactPlanner;
use planner::scenario::Scenario;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "strider",
    version,
    about = "Mixed-integer convex legged-locomotion planning (IROS 2017)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Lp,
    Mps,
    Text,
}

#[derive(Clone, Copy, ValueEnum)]
enum Gait {
    Matrix,
    Patterns,
}

#[derive(Clone, Copy, ValueEnum)]
enum Stage {
    Contact,
}

#[derive(Subcommand)]
enum Command {
    /// Write the lowered model of a stage for external solvers and bug reports.
    Export {
        /// Scenario file (JSON).
        scenario: PathBuf,
        /// Which stage's model.
        #[arg(long, value_enum, default_value = "contact")]
        stage: Stage,
        /// Output format.
        #[arg(long, value_enum, default_value = "mps")]
        format: Format,
        /// Override `horizon.steps`.
        #[arg(long)]
        steps: Option<usize>,
        /// Gait encoding of the contact model.
        #[arg(long, value_enum, default_value = "matrix")]
        gait_encoding: Gait,
        /// Output file.
        #[arg(short, long)]
        output: PathBuf,
    },
}

/// Exit code 2: bad input; 1: no plan or a failed stage.
fn run(cli: Cli) -> Result<(), (u8, String)> {
    match cli.command {
        Command::Export {
            scenario,
            stage: Stage::Contact,
            format,
            steps,
            gait_encoding,
            output,
        } => {
            let mut sc = Scenario::from_file(&scenario).map_err(|e| (2, e.to_string()))?;
            if let Some(steps) = steps {
                let h = planner::scenario::Horizon { steps, plans: 1 };
                sc.set_horizon(h).map_err(|e| (2, e.to_string()))?;
            }
            let solver = solvers::Clarabel::new();
            let formulation = planner::contact::ContactFormulation {
                gait: match gait_encoding {
                    Gait::Matrix => planner::contact::GaitEncoding::Matrix,
                    Gait::Patterns => planner::contact::GaitEncoding::Patterns,
                },
                ..Default::default()
            };
            let cm = ContactPlanner::new(&solver)
                .with_formulation(formulation)
                .first_model(&sc)
                .map_err(|e| (1, e.to_string()))?;
            let text = match format {
                Format::Lp => cm.model.to_lp(),
                Format::Mps => cm.model.to_mps(),
                Format::Text => Ok(cm.model.dump()),
            }
            .map_err(|e| (1, e.to_string()))?;
            std::fs::write(&output, text).map_err(|e| (1, format!("{}: {e}", output.display())))?;
            eprintln!("wrote {}", output.display());
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err((code, msg)) => {
            eprintln!("error: {msg}");
            ExitCode::from(code)
        }
    }
}

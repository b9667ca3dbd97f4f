//! Command-line parsing (clap) and dispatch.

/// `println!` that ignores a closed stdout (`strider scenarios | head -1` must not panic).
macro_rules! out {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

mod args;
mod batch;
mod bench;
mod commands;
mod error;
mod generate;
mod scip_compare;
mod solve;
mod terrain;

pub use error::CliError;

use args::{BenchCli, Cli, Command, CompareWith, GenerateCli, SolveFile};
use clap::Parser;

/// Parses the command line and runs the command.
pub fn run() -> Result<(), CliError> {
    match Cli::parse().command {
        Command::Plan {
            scenario,
            out,
            allow_partial,
            solve,
        } => commands::plan(&scenario, &out, allow_partial, &solve),
        Command::View { plan_dir } => commands::view(&plan_dir),
        Command::Check {
            scenario,
            plan,
            robot,
        } => commands::check(&scenario, &plan, robot.as_deref()),
        Command::Export {
            scenario,
            stage,
            plan,
            format,
            output,
            solve,
        } => commands::export(&scenario, stage, plan, format, &output, &solve),
        Command::Solve(a) => solve_file(a),
        Command::Terrain { scenario, out } => terrain::terrain(&scenario, &out),
        Command::Scenarios { dir } => commands::scenarios(&dir),
        Command::Bench(a) => bench(a),
        Command::Batch {
            inputs,
            jobs,
            out,
            solve,
        } => batch::batch(&inputs, jobs as usize, &out, &solve),
        Command::Generate(a) => generate(a),
    }
}

/// `strider solve`.
fn solve_file(a: SolveFile) -> Result<(), CliError> {
    solve::run(&solve::SolveCommand {
        file: &a.file,
        format: a.format,
        backend: a.backend,
        time_limit: a.time_limit,
        gap: a.gap,
        threads: usize::from(a.threads),
        verbose: a.verbose,
        output: a.output.as_deref(),
        start: a.start.as_deref(),
    })
}

/// `strider bench`.
fn bench(a: BenchCli) -> Result<(), CliError> {
    bench::run(&bench::BenchArgs {
        quick: a.quick,
        runs: a.runs.max(1),
        dir: &a.dir,
        only: a.only.as_deref(),
        threads: usize::from(a.threads),
        scip: a.compare.map(|CompareWith::Scip| scip_compare::ScipSetup {
            python: a.scip_python.unwrap_or_else(scip_compare::default_python),
            dir: a.scip_dir,
        }),
    })
}

/// `strider generate`.
fn generate(a: GenerateCli) -> Result<(), CliError> {
    generate::run(&generate::GenerateArgs {
        family: a.family.as_deref(),
        seed: a.seed,
        params: &a.params,
        robot: &a.robot,
        output: a.output.as_deref(),
        heightmap: a.heightmap,
        resolution: a.resolution,
        list: a.list,
    })
}

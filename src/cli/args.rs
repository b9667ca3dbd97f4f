//! The command line as clap types: [`Cli`] and its subcommands, the shared [`SolveArgs`], the
//! value enums, and the parsers of `--time-limit` and `--gap`.

use super::solve::{InputFormat, SolveBackend};
use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "strider",
    version,
    about = "Mixed-integer convex legged-locomotion planning (Aceituno-Cabezas et al., IROS 2017)"
)]
pub(super) struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// Stage-1 (mixed-integer) backend.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum Backend {
    /// LP/NLP branch-and-bound, or outer approximation on models with more than 5 region
    /// binaries per movable step over more than 12 regions (`planner::contact::EngineByRegions`;
    /// README "Backends").
    Auto,
    /// Our branch-and-bound on Clarabel relaxations.
    BranchAndBound,
    /// Our outer approximation: HiGHS MILP master, Clarabel subproblems.
    OuterApproximation,
    /// Our LP/NLP-based branch-and-bound: warm-started HiGHS LPs over outer-approximation
    /// cuts, Clarabel only where an LP cannot be made exact (fastest measured on steps.json).
    LpBranchAndBound,
    /// LP/NLP branch-and-bound and outer approximation racing on two threads (with `--threads
    /// 2` or more; on one thread LP/NLP branch-and-bound alone): the first conclusive answer
    /// wins.
    Portfolio,
}

/// Gait encoding of the stage-1 model.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum GaitArg {
    /// Patterns for robots with at most four legs, the matrix for more.
    Auto,
    /// The paper's transition matrix T.
    Matrix,
    /// One binary per block and swing pattern.
    Patterns,
}

/// Export format.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum Format {
    /// CPLEX LP.
    Lp,
    /// Free MPS (QUADOBJ for quadratic objectives).
    Mps,
    /// The Conic Benchmark Format (cones kept; a quadratic objective as an epigraph cone).
    Cbf,
    /// The canonical text dump of the model and its lowered form.
    Text,
}

/// Which stage's model to export.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum Stage {
    /// Stage 1: footholds, gait and yaw (MIQP).
    Contact,
    /// Stage 2: the robust CoM / momentum SOCP.
    Motion,
}

/// `strider bench --compare`: the reference solver timed on the same models.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum CompareWith {
    /// SCIP through pyscipopt (`scripts/scip_bench.py`, one Python process per bench run).
    Scip,
}

/// Options shared by the commands that solve.
#[derive(clap::Args, Clone, Debug)]
pub struct SolveArgs {
    /// Stage-1 backend (`auto` by default: LP/NLP branch-and-bound, the fastest measured where
    /// steps have few regions, and outer approximation on many-region terrain).
    #[arg(long, value_enum, default_value = "auto")]
    pub backend: Backend,
    /// Gait encoding of the stage-1 model.
    #[arg(long, value_enum, default_value = "auto")]
    pub gait_encoding: GaitArg,
    /// Time limit per solve, in seconds (a positive number, or `inf`).
    #[arg(long, value_parser = parse_time_limit)]
    pub time_limit: Option<f64>,
    /// Solver threads (≥ 1).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u16).range(1..))]
    pub threads: u16,
    /// Override `horizon.steps` (movable steps per plan).
    #[arg(long)]
    pub steps: Option<usize>,
    /// Override `horizon.plans` (receding plans).
    #[arg(long)]
    pub plans: Option<usize>,
    /// Override the scenario's `"robot"`: a built-in name (littledog, hexapod) or a robot JSON
    /// file (relative to the current directory).
    #[arg(long, value_name = "FILE|NAME")]
    pub robot: Option<String>,
    /// Print the solvers' progress logs.
    #[arg(long)]
    pub verbose: bool,
    /// First-phase rule of the first plan: `auto` requires leg 0's mirror to swing first only
    /// with leg 0 when the plan is mirror-symmetric (valid), `first-leg` is the paper's T₁₁ = 1
    /// (leg 0 swings in phase 1), `free` adds nothing.
    #[arg(long, value_enum, default_value = "auto")]
    pub first_swing: FirstSwingArg,
    /// Add the region-transition rows to stage 1 (exact; a much tighter root on many-region
    /// terrains, fewer nodes; fastest with the branch-and-bound backends, not with outer
    /// approximation; README "Many regions").
    #[arg(long)]
    pub region_transitions: bool,
    /// ZMP baseline(s): the tracking QP of FORMULATION §5, the ZMP kept in the shrunk support
    /// polygon, or both (plan.json's `zmp_baseline`, and `zmp_support_polygon` for both).
    #[arg(long, value_enum, default_value = "tracking")]
    pub zmp: ZmpArg,
}

/// `--first-swing`: the first plan's first-phase rule (planner::contact::FirstSwing).
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum FirstSwingArg {
    /// The mirror-symmetry row when the plan is symmetric, nothing otherwise.
    Auto,
    /// The paper's T₁₁ = 1.
    FirstLeg,
    /// No rule.
    Free,
}

impl From<FirstSwingArg> for planner::contact::FirstSwing {
    fn from(a: FirstSwingArg) -> Self {
        match a {
            FirstSwingArg::Auto => planner::contact::FirstSwing::Auto,
            FirstSwingArg::FirstLeg => planner::contact::FirstSwing::FirstLeg,
            FirstSwingArg::Free => planner::contact::FirstSwing::Free,
        }
    }
}

/// `--zmp`: which ZMP baseline(s) to plan.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum ZmpArg {
    /// The tracking QP of FORMULATION §5 (the default).
    Tracking,
    /// The ZMP constrained to the support polygon shrunk by `motion.zmp_support_margin`.
    SupportPolygon,
    /// Both baselines.
    Both,
}

impl From<ZmpArg> for planner::ZmpBaselines {
    fn from(z: ZmpArg) -> Self {
        match z {
            ZmpArg::Tracking => planner::ZmpBaselines::Tracking,
            ZmpArg::SupportPolygon => planner::ZmpBaselines::SupportPolygon,
            ZmpArg::Both => planner::ZmpBaselines::Both,
        }
    }
}

#[derive(Subcommand)]
pub(super) enum Command {
    /// Plan a scenario end to end: contacts and gait, robust motion, ZMP baseline; write plan.json and plots.
    Plan {
        /// Scenario file (JSON, format of scenarios/README.md).
        scenario: PathBuf,
        /// Output directory.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// When replanning stalls short of the goal, still write the partial plan (flagged
        /// `goal_reached: false`) and exit 0 instead of exiting 1.
        #[arg(long)]
        allow_partial: bool,
        #[command(flatten)]
        solve: SolveArgs,
    },
    /// Write (or rewrite) `PLAN_DIR/plan.html`, the self-contained 3-D viewer page of `PLAN_DIR/plan.json`.
    View {
        /// Directory holding plan.json (the `--out` of `strider plan`).
        plan_dir: PathBuf,
    },
    /// Re-validate a plan file against its scenario; exits 1 with the list of violations.
    Check {
        /// Scenario file.
        scenario: PathBuf,
        /// Plan file (plan.json).
        plan: PathBuf,
        /// The robot the plan was made for, when `strider plan --robot` overrode the scenario's.
        #[arg(long, value_name = "FILE|NAME")]
        robot: Option<String>,
    },
    /// Write the lowered model of a stage, for external solvers and bug reports.
    Export {
        /// Scenario file.
        scenario: PathBuf,
        /// Which stage's model.
        #[arg(long, value_enum, default_value = "contact")]
        stage: Stage,
        /// Which receding plan (contact stage; earlier plans are solved first).
        #[arg(long, default_value_t = 0)]
        plan: usize,
        /// Output format.
        #[arg(long, value_enum, default_value = "mps")]
        format: Format,
        /// Output file.
        #[arg(short, long)]
        output: PathBuf,
        #[command(flatten)]
        solve: SolveArgs,
    },
    /// Solve any model file (MPS, LP or CBF) with any backend; print status, objective, bound, gap, nodes, time.
    Solve(SolveFile),
    /// Extract the safe regions of a scenario's height map: regions.json and terrain.svg.
    Terrain {
        /// Scenario file with a "terrain" field.
        scenario: PathBuf,
        /// Output directory.
        #[arg(short, long, default_value = "out")]
        out: PathBuf,
    },
    /// List the scenario library with descriptions.
    Scenarios {
        /// Directory of scenario files.
        #[arg(default_value = "scenarios")]
        dir: PathBuf,
    },
    /// Plan many scenarios in parallel; write summary.csv, summary.json, families.md and each plan.json.
    Batch {
        /// Scenario files, directories (their *.json) or glob patterns.
        #[arg(required = true)]
        inputs: Vec<String>,
        /// Scenarios planned at once (each solve uses one thread).
        #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u16).range(1..))]
        jobs: u16,
        /// Output directory.
        #[arg(short, long, default_value = "out/batch")]
        out: PathBuf,
        #[command(flatten)]
        solve: SolveArgs,
    },
    /// Timing table per scenario, stage and backend (median of runs); `--compare scip` times SCIP on the same stage-1 models.
    Bench(BenchCli),
    /// Write a generated scenario (stairs, stones, gap, beam, slope, turn, rubble, mixed); --list shows the parameters.
    Generate(GenerateCli),
}

/// `--time-limit`: a positive number of seconds, or `inf` for none.
fn parse_time_limit(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .parse()
        .map_err(|_| format!("`{s}` is not a number of seconds"))?;
    if v.is_nan() || v <= 0.0 {
        return Err(format!(
            "`{s}`: the time limit must be a positive number of seconds (or inf)"
        ));
    }
    Ok(v)
}

/// `--gap`: a relative gap in `[0, 1)`.
fn parse_gap(s: &str) -> Result<f64, String> {
    let v: f64 = s.parse().map_err(|_| format!("`{s}` is not a number"))?;
    if !(0.0..1.0).contains(&v) {
        return Err(format!("`{s}`: the gap must be a number in [0, 1)"));
    }
    Ok(v)
}

/// The arguments of `strider solve`.
#[derive(clap::Args)]
pub struct SolveFile {
    /// Model file: `.mps` (QUADOBJ/QMATRIX), `.lp` (CPLEX LP) or `.cbf` (Conic Benchmark Format).
    pub file: PathBuf,
    /// Backend (default by problem class: highs for LP/MILP/QP, clarabel for SOCP, outer-approximation for MIQP/MISOCP).
    #[arg(long, value_enum)]
    pub backend: Option<SolveBackend>,
    /// File format, when the extension does not tell.
    #[arg(long, value_enum)]
    pub format: Option<InputFormat>,
    /// Time limit in seconds (a positive number, or `inf`).
    #[arg(long, value_parser = parse_time_limit)]
    pub time_limit: Option<f64>,
    /// Relative optimality gap for mixed-integer problems (default 1e-4).
    #[arg(long, value_parser = parse_gap)]
    pub gap: Option<f64>,
    /// Solver threads (≥ 1).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u16).range(1..))]
    pub threads: u16,
    /// Print the solver's progress log.
    #[arg(long)]
    pub verbose: bool,
    /// Write the solution (values by variable name) as JSON.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Start values (a MIP start): a JSON file with `"values": {"name": number, ...}`, such as
    /// the `-o` output of an earlier solve. Branch-and-bound and outer approximation try the
    /// point first (repairing it with its integers fixed); the other backends ignore it.
    #[arg(long, value_name = "FILE")]
    pub start: Option<PathBuf>,
}

/// The arguments of `strider bench`.
#[derive(clap::Args)]
pub struct BenchCli {
    /// Fewer, shorter cases.
    #[arg(long)]
    pub quick: bool,
    /// Runs per case (median reported).
    #[arg(long, default_value_t = 3)]
    pub runs: usize,
    /// Directory of scenario files.
    #[arg(long, default_value = "scenarios")]
    pub dir: PathBuf,
    /// Only the stage-1 cases whose label contains this (e.g. `grid`); skips stage 2.
    #[arg(long)]
    pub only: Option<String>,
    /// Threads of the stage-1 backends (≥ 1): branch-and-bound solves its strong-branching
    /// probes on them, outer approximation gives them to HiGHS's masters; with 2 or more the
    /// `portfolio` rows (LP/NLP branch-and-bound racing outer approximation) are added.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u16).range(1..))]
    pub threads: u16,
    /// Also time another solver on every stage-1 model strider solved (each receding plan's
    /// exact model, exported as MPS after strider solved it), one thread, the scenario's
    /// relative gap and the bench's time limit; prints both times, the ratio and whether the
    /// objectives agree. Stage 2 stays strider-only. Needs `make scip-env`.
    #[arg(long, value_enum)]
    pub compare: Option<CompareWith>,
    /// Python interpreter with pyscipopt (default: .venv-scip/bin/python when it exists,
    /// else python3).
    #[arg(long, value_name = "PATH", requires = "compare")]
    pub scip_python: Option<PathBuf>,
    /// Where `--compare` writes the MPS files, manifest.json and SCIP's results (scip.jsonl).
    #[arg(long, value_name = "DIR", default_value = "out/bench-scip")]
    pub scip_dir: PathBuf,
}

/// The arguments of `strider generate`.
#[derive(clap::Args)]
pub struct GenerateCli {
    /// Terrain family (see --list).
    pub family: Option<String>,
    /// Seed of the random generator (the same seed gives the same file).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// A family parameter, KEY=VALUE (repeatable).
    #[arg(long = "param", value_name = "KEY=VALUE")]
    pub params: Vec<String>,
    /// Robot the scenario is built for: littledog or hexapod.
    #[arg(long, default_value = "littledog")]
    pub robot: String,
    /// Scenario file to write.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Write the terrain as a 16-bit PNG height map (beside the scenario) instead of regions.
    #[arg(long)]
    pub heightmap: bool,
    /// Height-map resolution in metres per pixel.
    #[arg(long, default_value_t = 0.005)]
    pub resolution: f64,
    /// List the families with their parameters, defaults and ranges.
    #[arg(long)]
    pub list: bool,
}

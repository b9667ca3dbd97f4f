//! `strider solve FILE`: read any model file (MPS with `QUADOBJ`/`QMATRIX`, CPLEX LP, CBF) and
//! solve it with any backend.
//!
//! The format comes from the extension (`.mps`, `.lp`, `.cbf`) or `--format`. The default
//! backend is picked by problem class: HiGHS for LP, MILP and QP, Clarabel for SOCP, outer
//! approximation for MIQP and MISOCP. The answer is re-checked in the model that was read
//! (`Model::check`, tolerance 1e-6) and printed as `key value` lines — file, class, backend,
//! status, objective, bound, gap, nodes, time, check — and, with `-o sol.json`, written as JSON
//! with the values by variable name. `--start FILE` sets start values from such a file
//! (`Model::set_start`; branch-and-bound and outer approximation use them).
//!
//! Exit codes: 2 bad input (unreadable or malformed file — the message names the format and
//! line —, or a backend that does not handle the model's class); 1 no solution (infeasible,
//! unbounded, a limit without incumbent, a backend failure); 0 otherwise.

use super::error::CliError;
use clap::ValueEnum;
use modeling::format::{read_model, FileFormat};
use modeling::{Model, Options, ProblemClass, Solution, SolveError, Solver};
use std::fmt::Write as _;
use std::path::Path;

/// The backends of `strider solve`.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum SolveBackend {
    /// HiGHS (LP, MILP, convex QP).
    Highs,
    /// Clarabel interior point (LP, QP, SOCP; continuous only).
    Clarabel,
    /// Our branch-and-bound on Clarabel relaxations (every class).
    BranchAndBound,
    /// Our outer approximation: HiGHS master, Clarabel subproblems (every class).
    OuterApproximation,
    /// Our LP/NLP-based branch-and-bound: HiGHS LPs over outer-approximation cuts (every class).
    LpBranchAndBound,
    /// LP/NLP branch-and-bound racing outer approximation (with `--threads` ≥ 2; every class).
    Portfolio,
    /// good_lp with microlp (LP, MILP).
    GoodLp,
}

/// The format of `--format`.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum InputFormat {
    /// CPLEX LP.
    Lp,
    /// MPS (free, or fixed without spaces in names).
    Mps,
    /// Conic Benchmark Format.
    Cbf,
}

impl From<InputFormat> for FileFormat {
    fn from(f: InputFormat) -> Self {
        match f {
            InputFormat::Lp => FileFormat::Lp,
            InputFormat::Mps => FileFormat::Mps,
            InputFormat::Cbf => FileFormat::Cbf,
        }
    }
}

/// The default backend of a class.
pub fn default_backend(class: ProblemClass) -> SolveBackend {
    match class {
        ProblemClass::Lp | ProblemClass::Milp | ProblemClass::Qp => SolveBackend::Highs,
        ProblemClass::Socp => SolveBackend::Clarabel,
        ProblemClass::Miqp | ProblemClass::Misocp => SolveBackend::OuterApproximation,
    }
}

/// The solver of a backend choice.
pub fn solver(b: SolveBackend) -> Box<dyn Solver> {
    match b {
        SolveBackend::Highs => Box::new(solvers::Highs::new()),
        SolveBackend::Clarabel => Box::new(solvers::Clarabel::new()),
        SolveBackend::BranchAndBound => Box::new(solvers::BranchAndBound::new()),
        SolveBackend::OuterApproximation => Box::new(solvers::OuterApproximation::new()),
        SolveBackend::LpBranchAndBound => Box::new(solvers::BranchAndBound::lp_nlp()),
        SolveBackend::Portfolio => Box::new(solvers::Portfolio::mixed_integer()),
        SolveBackend::GoodLp => Box::new(solvers::GoodLp::new()),
    }
}

/// The arguments of `strider solve`.
pub struct SolveCommand<'a> {
    /// The model file.
    pub file: &'a Path,
    /// Format override.
    pub format: Option<InputFormat>,
    /// Backend override.
    pub backend: Option<SolveBackend>,
    /// Time limit in seconds.
    pub time_limit: Option<f64>,
    /// Relative gap.
    pub gap: Option<f64>,
    /// Threads.
    pub threads: usize,
    /// Solver logs.
    pub verbose: bool,
    /// Where to write the solution JSON.
    pub output: Option<&'a Path>,
    /// A start-values file (`--start`).
    pub start: Option<&'a Path>,
}

/// Reads a model file (format by `format`, else by extension).
pub fn read_file(
    path: &Path,
    format: Option<InputFormat>,
) -> Result<(Model, FileFormat), CliError> {
    let format = match format {
        Some(f) => FileFormat::from(f),
        None => FileFormat::from_path(path).ok_or_else(|| {
            CliError::input(format!(
                "{}: unknown model format (expected a .mps, .lp or .cbf file, or --format)",
                path.display()
            ))
        })?,
    };
    let bytes =
        std::fs::read(path).map_err(|e| CliError::input(format!("{}: {e}", path.display())))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        CliError::input(format!(
            "{}: not UTF-8 text (byte {})",
            path.display(),
            e.utf8_error().valid_up_to()
        ))
    })?;
    let model = read_model(&text, format)
        .map_err(|e| CliError::input(format!("{}: {e}", path.display())))?;
    Ok((model, format))
}

fn fmt_value(v: f64) -> String {
    if v.is_nan() {
        "-".into()
    } else {
        format!("{v:.10}")
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    }
}

/// `strider solve`.
pub fn run(cmd: &SolveCommand<'_>) -> Result<(), CliError> {
    let (mut model, format) = read_file(cmd.file, cmd.format)?;
    let starts = match cmd.start {
        Some(path) => Some(set_starts(&mut model, path)?),
        None => None,
    };
    let class = model.class();
    let backend = cmd.backend.unwrap_or_else(|| default_backend(class));
    let solver = solver(backend);
    let mut options = Options::default().threads(cmd.threads).verbose(cmd.verbose);
    if let Some(t) = cmd.time_limit {
        options = options.time_limit(t);
    }
    if let Some(g) = cmd.gap {
        options = options.rel_gap(g);
    }
    let integers = model
        .vars()
        .filter(|&v| model.var_data(v).is_some_and(|d| d.kind.is_integral()))
        .count();
    out!(
        "file       {} ({}, {} variables ({} integer), {} constraints)",
        cmd.file.display(),
        format.name(),
        model.num_vars(),
        integers,
        model.num_constraints()
    );
    out!("class      {class}");
    out!("backend    {}", solver.name());
    if let (Some(n), Some(path)) = (starts, cmd.start) {
        out!("start      {n} value(s) from {}", path.display());
    }
    let sol = match solver.solve(&model, &options) {
        Ok(s) => s,
        Err(e @ SolveError::Unsupported { .. }) => return Err(CliError::input(e.to_string())),
        Err(e) => return Err(CliError::failed(e.to_string())),
    };
    out!("status     {}", sol.status);
    out!("objective  {}", fmt_value(sol.objective));
    out!("bound      {}", fmt_value(sol.best_bound));
    out!(
        "gap        {}",
        if sol.has_point() && sol.best_bound.is_finite() {
            format!("{:.3e}", sol.gap())
        } else {
            "-".into()
        }
    );
    out!("nodes      {}", sol.stats.nodes);
    out!("time       {:.3} s", sol.stats.seconds);
    if sol.has_point() {
        let violations = model.check(&sol, 1e-6);
        if violations.is_empty() {
            out!("check      ok");
        } else {
            out!(
                "check      {} violation(s), first: {}",
                violations.len(),
                violations[0]
            );
        }
    }
    if let Some(path) = cmd.output {
        let json = solution_json(&model, &sol, cmd.file);
        std::fs::write(path, json)
            .map_err(|e| CliError::failed(format!("{}: {e}", path.display())))?;
        out!("wrote      {}", path.display());
    }
    if !sol.has_point() {
        return Err(CliError::failed(format!(
            "{}: no solution ({})",
            cmd.file.display(),
            sol.status
        )));
    }
    Ok(())
}

/// Sets the start values of `--start FILE`: an object whose `values` maps variable names to
/// numbers (`null` entries, which `-o` writes for a non-finite value, are skipped). Errors name
/// the file and, for a name the model does not have or a value that is not a number, the entry.
/// Returns how many values were set.
fn set_starts(model: &mut Model, path: &Path) -> Result<usize, CliError> {
    let at = |m: String| CliError::input(format!("--start {}: {m}", path.display()));
    let text = std::fs::read_to_string(path).map_err(|e| at(e.to_string()))?;
    let json: serde_json::Value = serde_json::from_str(&text).map_err(|e| at(e.to_string()))?;
    let values = json
        .get("values")
        .and_then(serde_json::Value::as_object)
        .ok_or_else(|| at("expected an object with a `values` object (name → number)".into()))?;
    let mut set = 0;
    for (name, v) in values {
        if v.is_null() {
            continue;
        }
        let x = v
            .as_f64()
            .ok_or_else(|| at(format!("`{name}`: {v} is not a number")))?;
        let var = model
            .var_by_name(name)
            .map_err(|_| at(format!("the model has no variable `{name}`")))?;
        model.set_start(var, x).map_err(|e| at(e.to_string()))?;
        set += 1;
    }
    Ok(set)
}

fn json_num(v: f64) -> String {
    if v.is_finite() {
        serde_json::to_string(&v).unwrap_or_else(|_| "null".into())
    } else {
        "null".into()
    }
}

/// The solution as JSON: `file`, `backend`, `status`, `objective`, `bound`, `gap`, `nodes`,
/// `seconds`, and `values` (by variable name, in the model's order; empty without a point).
pub fn solution_json(model: &Model, sol: &Solution, file: &Path) -> String {
    let js = |s: &str| serde_json::to_string(s).unwrap_or_else(|_| "\"\"".into());
    let mut s = String::from("{\n");
    let _ = writeln!(s, "  \"file\": {},", js(&file.display().to_string()));
    let _ = writeln!(s, "  \"backend\": {},", js(&sol.backend));
    let _ = writeln!(s, "  \"status\": {},", js(sol.status.name()));
    let _ = writeln!(s, "  \"objective\": {},", json_num(sol.objective));
    let _ = writeln!(s, "  \"bound\": {},", json_num(sol.best_bound));
    let _ = writeln!(
        s,
        "  \"gap\": {},",
        if sol.has_point() {
            json_num(sol.gap())
        } else {
            "null".into()
        }
    );
    let _ = writeln!(s, "  \"nodes\": {},", sol.stats.nodes);
    let _ = writeln!(s, "  \"seconds\": {},", json_num(sol.stats.seconds));
    s.push_str("  \"values\": {");
    if sol.has_point() {
        let entries: Vec<String> = model
            .vars()
            .map(|v| {
                format!(
                    "\n    {}: {}",
                    js(model.var_name(v)),
                    json_num(sol.value(v))
                )
            })
            .collect();
        s.push_str(&entries.join(","));
        s.push_str("\n  ");
    }
    s.push_str("}\n}\n");
    s
}

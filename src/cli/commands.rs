//! The commands: plan, check, export, scenarios.

use super::args::{Backend, Format, GaitArg, SolveArgs, Stage};
use super::error::CliError;
use clap::ValueEnum;
use modeling::{Options, Solver};
use planner::contact::{ContactFormulation, ContactPlanner, ContactSolve, GaitEncoding};
use planner::motion::MotionPlanner;
use planner::scenario::{Overrides, Scenario};
use planner::schedule::Schedule;
use planner::{Pipeline, Plan};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Loads a scenario with the command line's robot and horizon overrides.
pub fn load_scenario(path: &Path, solve: &SolveArgs) -> Result<Scenario, CliError> {
    let overrides = Overrides {
        robot: solve.robot.as_deref(),
        steps: solve.steps,
        plans: solve.plans,
    };
    Scenario::from_file_with(path, &overrides).map_err(|e| match &e {
        planner::PlannerError::InvalidField { field, .. }
            if field.starts_with("horizon") && (solve.steps.is_some() || solve.plans.is_some()) =>
        {
            CliError::input(format!("--steps/--plans: {e}"))
        }
        _ => e.into(),
    })
}

/// The solver options of the command line.
pub fn options(solve: &SolveArgs) -> Options {
    let mut o = Options::default()
        .threads(usize::from(solve.threads))
        .verbose(solve.verbose);
    if let Some(t) = solve.time_limit {
        o = o.time_limit(t);
    }
    o
}

/// The stage-1 formulation of the command line.
pub fn formulation(solve: &SolveArgs) -> ContactFormulation {
    ContactFormulation {
        gait: match solve.gait_encoding {
            GaitArg::Auto => GaitEncoding::Auto,
            GaitArg::Matrix => GaitEncoding::Matrix,
            GaitArg::Patterns => GaitEncoding::Patterns,
        },
        first_swing: solve.first_swing.into(),
        region_transitions: solve.region_transitions,
        ..ContactFormulation::default()
    }
}

/// The `auto` stage-1 backend: LP/NLP branch-and-bound where steps have few regions, outer
/// approximation where they have many (`planner::contact::EngineByRegions`).
pub fn auto_backend() -> planner::contact::EngineByRegions {
    planner::contact::EngineByRegions::new(
        Box::new(solvers::BranchAndBound::lp_nlp()),
        Box::new(solvers::OuterApproximation::new()),
    )
}

/// The stage-1 backend.
pub fn contact_backend(b: Backend) -> Box<dyn Solver> {
    match b {
        Backend::Auto => Box::new(auto_backend()),
        Backend::BranchAndBound => Box::new(solvers::BranchAndBound::new()),
        Backend::OuterApproximation => Box::new(solvers::OuterApproximation::new()),
        Backend::LpBranchAndBound => Box::new(solvers::BranchAndBound::lp_nlp()),
        Backend::Portfolio => Box::new(solvers::Portfolio::mixed_integer()),
    }
}

fn print_progress(s: &ContactSolve, plans: usize) {
    eprintln!(
        "  contact plan {}/{}: {} objective {:.4}, {} nodes, {:.2} s",
        s.plan + 1,
        plans,
        s.status,
        s.objective,
        s.nodes,
        s.seconds
    );
}

/// `strider plan`.
pub fn plan(
    path: &Path,
    out: &Path,
    allow_partial: bool,
    solve: &SolveArgs,
) -> Result<(), CliError> {
    let scenario = load_scenario(path, solve)?;
    let h = scenario.horizon();
    eprintln!(
        "planning `{}`: {} plan(s) of {} movable steps, backend {}",
        scenario.name(),
        h.plans,
        h.steps,
        solve.backend.to_possible_value().map_or_else(
            || format!("{:?}", solve.backend),
            |v| v.get_name().to_string()
        )
    );
    let contact_solver = contact_backend(solve.backend);
    let clarabel = solvers::Clarabel::new();
    let progress = print_progress;
    let pipeline = Pipeline {
        contact_solver: contact_solver.as_ref(),
        motion_solver: &clarabel,
        options: options(solve),
        formulation: formulation(solve),
        progress: Some(&progress),
        allow_partial,
        zmp: solve.zmp.into(),
        contact_parts: None,
        motion_parts: None,
        zmp_parts: None,
        zmp_support_parts: None,
    };
    let t0 = Instant::now();
    let plan = pipeline.run(&scenario)?;
    let total = t0.elapsed().as_secs_f64();
    std::fs::create_dir_all(out)
        .map_err(|e| CliError::failed(format!("{}: {e}", out.display())))?;
    let file = out.join("plan.json");
    let json = serde_json::to_string_pretty(&plan)
        .map_err(|e| CliError::failed(format!("plan.json: {e}")))?;
    std::fs::write(&file, json)
        .map_err(|e| CliError::failed(format!("{}: {e}", file.display())))?;
    let plots = crate::plots::write_plots(&plan, out).map_err(CliError::failed)?;
    let page = view_page(out)?;
    print_summary(&plan, total);
    out!("wrote {}", file.display());
    for p in plots {
        out!("wrote {}", p.display());
    }
    out!("wrote {}", page.display());
    Ok(())
}

/// Writes `dir/plan.html` from `dir/plan.json`; says so when the 3-D viewer was not built in.
fn view_page(dir: &Path) -> Result<PathBuf, CliError> {
    let page = strider::viewer::write_plan_html(dir).map_err(|e| CliError::input(e.to_string()))?;
    if strider::viewer::BUNDLE.is_none() {
        out!("note: {} ({})", strider::viewer::NO_VIEWER, page.display());
    }
    Ok(page)
}

/// `strider view PLAN_DIR`: (re)writes `PLAN_DIR/plan.html`.
pub fn view(dir: &Path) -> Result<(), CliError> {
    let page = view_page(dir)?;
    out!("wrote {}", page.display());
    Ok(())
}

/// The summary table printed after `plan`.
pub fn print_summary(plan: &Plan, total: f64) {
    // As wide as the longest backend name (a portfolio's is `portfolio/<winner>`).
    let w = plan
        .contact_solves
        .iter()
        .map(|s| s.backend.len())
        .max()
        .unwrap_or(0)
        .max(20);
    out!(
        "{:<6} {:<w$} {:<10} {:>14} {:>8} {:>9}",
        "plan",
        "backend",
        "status",
        "objective",
        "nodes",
        "seconds"
    );
    for s in &plan.contact_solves {
        out!(
            "{:<6} {:<w$} {:<10} {:>14.4} {:>8} {:>9.3}",
            s.plan,
            s.backend,
            s.status,
            s.objective,
            s.nodes,
            s.seconds
        );
    }
    let gait: Vec<String> = plan
        .phases
        .iter()
        .map(|p| format!("{{{}}}", p.swing.join(",")))
        .collect();
    out!("gait: {} phases: {}", plan.phases.len(), gait.join(" "));
    out!(
        "robust motion: {} in {:.3} s, {} samples, min CWC margin {:.4}",
        plan.motion.status,
        plan.motion.seconds,
        plan.motion.samples.len(),
        plan.motion.min_margin()
    );
    let kind = match plan.zmp_kind {
        planner::ZmpKind::Tracking => "tracking",
        planner::ZmpKind::SupportPolygon => "support polygon",
    };
    out!(
        "ZMP baseline ({kind}): {} in {:.3} s, min CWC margin {:.4}",
        plan.zmp_baseline.status,
        plan.zmp_baseline.seconds,
        plan.zmp_baseline.min_margin()
    );
    if let Some(z) = &plan.zmp_support_polygon {
        out!(
            "ZMP baseline (support polygon): {} in {:.3} s, min CWC margin {:.4}",
            z.status,
            z.seconds,
            z.min_margin()
        );
    }
    match &plan.shortfall {
        None if plan.goal_reached => out!("goal reached: yes"),
        None => out!("goal reached: no"),
        Some(s) => out!("goal reached: no ({}): {s}", s.reason),
    }
    out!("total {total:.2} s");
}

/// `strider check`.
pub fn check(scenario: &Path, plan: &Path, robot: Option<&str>) -> Result<(), CliError> {
    let s = Scenario::from_file_with(
        scenario,
        &Overrides {
            robot,
            ..Overrides::default()
        },
    )?;
    let p = Plan::from_file(plan).map_err(|e| match e {
        planner::PlannerError::InvalidField { field, message } => {
            CliError::input(format!("{}: {field}: {message}", plan.display()))
        }
        other => CliError::from(other),
    })?;
    let violations = p.validate(&s);
    if violations.is_empty() {
        out!(
            "{}: valid ({} footsteps, {} phases, {} motion samples)",
            plan.display(),
            p.footsteps.len(),
            p.phases.len(),
            p.motion.samples.len()
        );
        match &p.shortfall {
            Some(sf) => out!("goal reached: no ({}): {sf}", sf.reason),
            None if !p.goal_reached => out!("goal reached: no"),
            None => {}
        }
        Ok(())
    } else {
        for v in &violations {
            out!("{v}");
        }
        Err(CliError::failed(format!(
            "{}: {} violation(s)",
            plan.display(),
            violations.len()
        )))
    }
}

/// `strider export`.
pub fn export(
    path: &Path,
    stage: Stage,
    k: usize,
    format: Format,
    output: &Path,
    solve: &SolveArgs,
) -> Result<(), CliError> {
    let scenario = load_scenario(path, solve)?;
    if k >= scenario.horizon().plans {
        return Err(CliError::input(format!(
            "--plan {k}: the scenario has {} plan(s)",
            scenario.horizon().plans
        )));
    }
    let contact_solver = contact_backend(solve.backend);
    let planner = ContactPlanner::new(contact_solver.as_ref())
        .with_options(options(solve))
        .with_formulation(formulation(solve));
    let model = match stage {
        Stage::Contact => planner.model_of_plan(&scenario, k)?.model,
        Stage::Motion => {
            let cp = planner.plan(&scenario)?;
            let schedule = Schedule::new(&cp, &scenario)?;
            let clarabel = solvers::Clarabel::new();
            MotionPlanner::new(&clarabel).model(&schedule, &scenario)?
        }
    };
    let text = match format {
        Format::Lp => model.to_lp(),
        Format::Mps => model.to_mps(),
        Format::Cbf => model.to_cbf(),
        Format::Text => match stage {
            Stage::Contact => modeling::MilpForm::from_model(&model)
                .map(|f| format!("{}\n{}", model.dump(), f.dump())),
            Stage::Motion => modeling::ConicForm::from_model(&model)
                .map(|f| format!("{}\n{}", model.dump(), f.dump())),
        },
    }
    .map_err(|e| {
        CliError::failed(format!(
            "{e} (the motion model has cones: use --format cbf or --format text)"
        ))
    })?;
    std::fs::write(output, text)
        .map_err(|e| CliError::failed(format!("{}: {e}", output.display())))?;
    out!(
        "wrote {} ({} variables, {} constraints, {})",
        output.display(),
        model.num_vars(),
        model.num_constraints(),
        model.class()
    );
    Ok(())
}

/// `strider scenarios`.
pub fn scenarios(dir: &Path) -> Result<(), CliError> {
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .map_err(|e| CliError::input(format!("{}: {e}", dir.display())))?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    for f in files {
        match Scenario::from_file(&f) {
            Ok(s) => {
                let h = s.horizon();
                out!(
                    "{:<10} μ={:<4} {} region(s), {} plan(s) × {} steps — {}",
                    s.name(),
                    s.friction(),
                    s.regions().len(),
                    h.plans,
                    h.steps,
                    s.description().unwrap_or("")
                );
            }
            Err(e) => out!("{}: invalid: {e}", f.display()),
        }
    }
    Ok(())
}

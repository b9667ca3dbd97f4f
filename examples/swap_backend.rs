//! The same model on every backend, with times: swapping the solver is one line,
//!
//! ```text
//! let solver: &dyn modeling::Solver = &solvers::Highs::new();
//! let solution = solver.solve(&model, &options)?;
//! ```
//!
//! and nothing else changes. Three models:
//! - (a) a small capacitated facility-location MILP written with the DSL, on `Highs`, `GoodLp`,
//!   `BranchAndBound` and `OuterApproximation`;
//! - (b) the stage-1 contact model of `scenarios/flat.json` with 8 movable steps (an MIQP), on
//!   `BranchAndBound`, `OuterApproximation`, `BranchAndBound::lp_nlp()` and a `Portfolio` racing
//!   the last two on two threads, and on `Highs` to show its `Unsupported` message;
//! - (c) the stage-2 robust motion model (an SOCP) of that plan, on `Clarabel`, on the two
//!   mixed-integer engines (which solve a continuous model with one Clarabel solve), and on
//!   `Highs`, which refuses cones.
//!
//! Every answer is re-checked in the original model with `Model::check`. Prints one table:
//! model, backend, class, status, objective, seconds, nodes, check.
//!
//! `cargo run --release --example swap_backend`

use modeling::{sum, LinExpr, Model, ModelError, Options, SolveError, Solver, VarKind};
use planner::contact::ContactPlanner;
use planner::motion::MotionPlanner;
use planner::scenario::{Horizon, Scenario};
use planner::schedule::Schedule;
use std::error::Error;
use std::time::Instant;

/// Tolerance of the independent check of every answer.
const CHECK_TOL: f64 = 1e-5;

/// One line of the table: one model on one backend.
#[derive(Clone, Debug)]
pub struct Row {
    /// Which model (`facility`, `contact`, `motion`).
    pub model: String,
    /// Backend name as it reports itself.
    pub backend: String,
    /// Problem class of the model (`MILP`, `MIQP`, `SOCP`).
    pub class: String,
    /// Solver status, or `unsupported` / `error` when the backend refused.
    pub status: String,
    /// Objective value (NaN when there is no point).
    pub objective: f64,
    /// Wall-clock seconds around `solve`.
    pub seconds: f64,
    /// Branch-and-bound nodes (HiGHS nodes over all masters for outer approximation).
    pub nodes: u64,
    /// Violations found by `Model::check` (`None` when there is no point).
    pub violations: Option<usize>,
    /// The backend's error message, when it refused the model.
    pub error: Option<String>,
}

/// Everything the example measured.
#[derive(Clone, Debug)]
pub struct Summary {
    /// The table, in the order printed.
    pub rows: Vec<Row>,
}

/// Solves `model` on `solver` and records one row. A refusal (`SolveError`) is a row too: showing
/// the message is part of the point.
fn solve_on(label: &str, solver: &dyn Solver, model: &Model, options: &Options) -> Row {
    let start = Instant::now();
    let result = solver.solve(model, options);
    let seconds = start.elapsed().as_secs_f64();
    let class = model.class().to_string();
    match result {
        Ok(sol) => Row {
            model: label.to_string(),
            backend: sol.backend.clone(),
            class,
            status: sol.status.to_string(),
            objective: sol.objective,
            seconds,
            nodes: sol.stats.nodes,
            violations: sol.has_point().then(|| model.check(&sol, CHECK_TOL).len()),
            error: None,
        },
        Err(e) => Row {
            model: label.to_string(),
            backend: solver.name().to_string(),
            class,
            status: match e {
                SolveError::Unsupported { .. } => "unsupported".to_string(),
                _ => "error".to_string(),
            },
            objective: f64::NAN,
            seconds,
            nodes: 0,
            violations: None,
            error: Some(e.to_string()),
        },
    }
}

/// (a) Capacitated facility location: open facilities (fixed cost) and send every customer's
/// demand to open facilities within their capacity, at least fixed plus transport cost. Sites and
/// customers sit on a line; transport costs are distances. The linking is the weak aggregated
/// form (capacity rows only), so the LP relaxation is loose and the backends have to branch.
fn facility_location() -> Result<Model, ModelError> {
    let sites = [0.5, 2.0, 3.5, 5.0, 6.5, 8.0];
    let fixed = [40.0, 55.0, 35.0, 60.0, 45.0, 50.0];
    let capacity = [60.0, 80.0, 50.0, 90.0, 60.0, 70.0];
    let customers = [0.0, 0.9, 1.7, 2.6, 3.1, 4.0, 4.8, 5.5, 6.1, 7.0, 7.6, 8.4];
    let demand = [
        12.0, 18.0, 9.0, 22.0, 14.0, 17.0, 11.0, 20.0, 16.0, 13.0, 19.0, 10.0,
    ];
    let mut m = Model::new("facility");
    let open = m.binary_vec("open", sites.len())?;
    // ship[f][c]: units of customer c's demand served by site f.
    let ship = m.add_var_matrix(
        "ship",
        sites.len(),
        customers.len(),
        VarKind::Continuous,
        0.0,
        f64::INFINITY,
    )?;
    for c in 0..customers.len() {
        m.add_constraint(
            format!("serve[{c}]"),
            sum((0..sites.len()).map(|f| ship[f][c])).equals(demand[c]),
        )?;
    }
    for f in 0..sites.len() {
        let load = sum((0..customers.len()).map(|c| ship[f][c]));
        m.add_constraint(format!("capacity[{f}]"), load.leq(capacity[f] * open[f]))?;
    }
    let mut objective = LinExpr::new();
    for f in 0..sites.len() {
        objective += fixed[f] * open[f];
        for c in 0..customers.len() {
            let distance: f64 = sites[f] - customers[c];
            objective += 4.0 * distance.abs() * ship[f][c];
        }
    }
    m.minimize(objective)?;
    Ok(m)
}

fn print_table(rows: &[Row]) {
    println!(
        "{:<9} {:<30} {:<6} {:<12} {:>14} {:>9} {:>7}  check",
        "model", "backend", "class", "status", "objective", "seconds", "nodes"
    );
    println!("{}", "-".repeat(92));
    for r in rows {
        let objective = if r.objective.is_nan() {
            "-".to_string()
        } else {
            format!("{:.6}", r.objective)
        };
        let check = match r.violations {
            Some(0) => "ok".to_string(),
            Some(k) => format!("{k} violations"),
            None => "-".to_string(),
        };
        println!(
            "{:<9} {:<30} {:<6} {:<12} {:>14} {:>9.3} {:>7}  {}",
            r.model, r.backend, r.class, r.status, objective, r.seconds, r.nodes, check
        );
    }
    let refusals: Vec<&Row> = rows.iter().filter(|r| r.error.is_some()).collect();
    if !refusals.is_empty() {
        println!();
        for r in refusals {
            if let Some(e) = &r.error {
                println!("{} on {}: {e}", r.model, r.backend);
            }
        }
    }
}

/// Builds the three models, solves each on every backend that should take it, prints the table.
pub fn run() -> Result<Summary, Box<dyn Error>> {
    let highs = solvers::Highs::new();
    let good_lp = solvers::GoodLp::new();
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let clarabel = solvers::Clarabel::new();
    let mut rows = Vec::new();

    // (a) A MILP on the four mixed-integer-linear backends.
    let milp = facility_location()?;
    let options = Options::default();
    for solver in [&highs as &dyn Solver, &good_lp, &bnb, &oa] {
        rows.push(solve_on("facility", solver, &milp, &options));
    }

    // (b) Stage 1 of flat.json, 8 movable steps: an MIQP.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/flat.json");
    let mut scenario = Scenario::from_file(path)?;
    scenario.set_horizon(Horizon { steps: 8, plans: 1 })?;
    let contact = ContactPlanner::new(&oa).first_model(&scenario)?;
    let options = Options::default()
        .rel_gap(scenario.contact().mip_gap)
        .time_limit(300.0);
    for solver in [&bnb as &dyn Solver, &oa, &highs] {
        rows.push(solve_on("contact", solver, &contact.model, &options));
    }
    // The LP/NLP engine, and the portfolio racing it against outer approximation on two
    // threads (its row is named after the winner: `portfolio/…`).
    let lp_bnb = solvers::BranchAndBound::lp_nlp();
    rows.push(solve_on("contact", &lp_bnb, &contact.model, &options));
    let portfolio = solvers::Portfolio::mixed_integer();
    let two = options.clone().threads(2);
    rows.push(solve_on("contact", &portfolio, &contact.model, &two));

    // (c) Stage 2 of the same plan: the robust motion SOCP (the contact plan is solved by the
    // planner itself, with the one backend handed to it).
    let plan = ContactPlanner::new(&oa)
        .with_options(options.clone())
        .plan(&scenario)?;
    let schedule = Schedule::new(&plan, &scenario)?;
    let motion = MotionPlanner::new(&clarabel).model(&schedule, &scenario)?;
    for solver in [&clarabel as &dyn Solver, &bnb, &oa, &highs] {
        rows.push(solve_on("motion", solver, &motion, &Options::default()));
    }

    println!(
        "flat.json, 8 movable steps: contact model {} vars / {} constraints, gait {}; motion model {} vars / {} constraints",
        contact.model.num_vars(),
        contact.model.num_constraints(),
        plan.gait_string(),
        motion.num_vars(),
        motion.num_constraints()
    );
    println!();
    print_table(&rows);
    Ok(Summary { rows })
}

fn main() -> Result<(), Box<dyn Error>> {
    run()?;
    Ok(())
}

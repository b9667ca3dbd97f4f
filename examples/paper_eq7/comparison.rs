//! The comparison of `examples/paper_eq7.rs`: the standard trunk (S7) against the paper's eq. 7 on
//! flat.json (both gait encodings) and steps.json, 8 movable steps, one plan, each model solved
//! once by outer approximation and re-evaluated outside the solver.

use super::{formulation, paper_eq7_parts, planner_for, scenario, support_means};
use modeling::{Options, Solver, VarKind};
use planner::contact::{ContactModel, GaitEncoding};
use std::error::Error;

/// One solved first-plan model.
#[derive(Clone, Debug)]
pub struct Variant {
    /// `scenario/trunk/encoding`.
    pub label: String,
    /// Whether the trunk is eq. 7's.
    pub eq7: bool,
    /// The optimum.
    pub objective: f64,
    /// Solve seconds.
    pub seconds: f64,
    /// Binary and integer variables.
    pub binaries: usize,
    /// Product variables (`prod[…]`) of the eq. 7 rows.
    pub products: usize,
    /// Per movable step: the model's trunk `p_j` (eq. 7's variables; for S7 the block centroid)
    /// and the mean of the feet in support while it swings, both from the solution.
    pub trunk_vs_support: Vec<([f64; 2], [f64; 2])>,
    /// `max_j ‖p_j − mean C_j‖_∞` over `trunk_vs_support`.
    pub eq7_residual: f64,
    /// Violations of `Model::check` at the solution (tolerance 1e-6).
    pub violations: usize,
    /// The gait, phase by phase (`{FL,BR} {FR,BL} …`).
    pub gait: String,
    /// How far the plan moves: the x of the last block's centroid minus the start's.
    pub advance: f64,
    /// The model as free MPS (QUADOBJ), for the SCIP cross-check.
    pub mps: String,
}

/// What [`run`] returns.
#[derive(Clone, Debug)]
pub struct Summary {
    /// flat (patterns, matrix) and steps (patterns), each standard then eq. 7.
    pub variants: Vec<Variant>,
}

fn gait_of(cm: &ContactModel, sol: &modeling::Solution, legs: &[String]) -> String {
    let n = cm.legs;
    let mut by_phase: Vec<(i64, Vec<&str>)> = Vec::new();
    for i in 0..cm.steps {
        let k = cm.phase[i].eval(&sol.values).round() as i64;
        match by_phase.iter_mut().find(|(p, _)| *p == k) {
            Some((_, g)) => g.push(&legs[i % n]),
            None => by_phase.push((k, vec![&legs[i % n]])),
        }
    }
    by_phase.sort_by_key(|(k, _)| *k);
    let groups: Vec<String> = by_phase
        .iter()
        .map(|(_, g)| format!("{{{}}}", g.join(",")))
        .collect();
    groups.join(" ")
}

fn solve(
    name: &str,
    steps: usize,
    gait: GaitEncoding,
    eq7: bool,
) -> Result<Variant, Box<dyn Error>> {
    let s = scenario(name, steps)?;
    let fm = formulation(gait);
    let parts = if eq7 {
        paper_eq7_parts(&fm)?
    } else {
        planner::contact::ContactParts::from_formulation(&fm)
    };
    let oa = solvers::OuterApproximation::new();
    let input = planner_for(&oa, fm, None).first_input(&s);
    let cm = parts.build(&input)?;
    let sol = oa.solve(&cm.model, &Options::default())?;
    let trunk_vs_support = support_means(&cm, &sol);
    let eq7_residual = trunk_vs_support
        .iter()
        .flat_map(|(p, c)| [(p[0] - c[0]).abs(), (p[1] - c[1]).abs()])
        .fold(0.0, f64::max);
    let legs: Vec<String> = s.robot().legs.iter().map(|l| l.name.clone()).collect();
    let model = &cm.model;
    let binaries = model
        .vars()
        .filter(|&v| {
            model
                .var_data(v)
                .is_some_and(|d| d.kind != VarKind::Continuous)
        })
        .count();
    let products = model
        .vars()
        .filter(|&v| model.var_name(v).starts_with("prod["))
        .count();
    let encoding = format!("{:?}", gait.resolve(s.robot())).to_lowercase();
    let n = cm.legs;
    let mean_x = |xs: Vec<f64>| xs.iter().sum::<f64>() / xs.len() as f64;
    let last = (cm.steps - n..cm.steps).map(|i| sol.value(cm.feet[i][0]));
    let advance = mean_x(last.collect()) - mean_x(cm.start.iter().map(|f| f[0]).collect());
    Ok(Variant {
        label: format!("{name}/{}/{encoding}", if eq7 { "eq7" } else { "s7" }),
        eq7,
        objective: sol.objective,
        seconds: sol.stats.seconds,
        binaries,
        products,
        trunk_vs_support,
        eq7_residual,
        violations: model.check(&sol, 1e-6).len(),
        gait: gait_of(&cm, &sol, &legs),
        advance,
        mps: model.to_mps()?,
    })
}

/// Solves the six variants.
pub fn run() -> Result<Summary, Box<dyn Error>> {
    run_with_steps(8)
}

/// [`run`] with `steps` movable steps (a multiple of 4) instead of 8: `make test` uses 4, where
/// each eq. 7 model solves in a fraction of the 8-step time.
pub fn run_with_steps(steps: usize) -> Result<Summary, Box<dyn Error>> {
    let mut variants = Vec::new();
    for (name, gait) in [
        ("flat", GaitEncoding::Patterns),
        ("flat", GaitEncoding::Matrix),
        ("steps", GaitEncoding::Patterns),
    ] {
        for eq7 in [false, true] {
            variants.push(solve(name, steps, gait, eq7)?);
        }
    }
    Ok(Summary { variants })
}

/// Writes every variant's model (`NAME.mps`) and `manifest.json` (name, file, strider's
/// objective) to `dir`, for `scripts/scip_crosscheck.py`.
pub fn export(s: &Summary, dir: &std::path::Path) -> Result<(), Box<dyn Error>> {
    std::fs::create_dir_all(dir)?;
    let mut manifest = Vec::new();
    for v in &s.variants {
        let name = v.label.replace('/', "-");
        std::fs::write(dir.join(format!("{name}.mps")), &v.mps)?;
        manifest.push(serde_json::json!({
            "name": v.label, "file": format!("{name}.mps"), "objective": v.objective
        }));
    }
    std::fs::write(
        dir.join("manifest.json"),
        serde_json::to_string_pretty(&manifest)?,
    )?;
    Ok(())
}

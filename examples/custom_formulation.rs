//! A user adds new locomotion rules to stage 1 with the DSL, without touching the planner's
//! source: `ContactPlanner::with_customization` hands every declared `ContactModel` (its
//! `modeling::Model` and the handles `feet`, `yaw`, `region`, `phase`, `delta`) to a closure
//! before the model is solved, and the planner then solves, checks and merges it as usual.
//!
//! Scenario: `scenarios/flat.json` with 12 movable steps (one plan) and the goal turned to
//! 0.6 rad, so the trunk has to yaw while it walks. Three rules, each compared with the
//! unmodified plan (per-block yaw, objective, gait, footholds):
//! 1. a soft rule — penalise yaw changes: `w · Σ_b (yaw_b − yaw_{b−1})²` is added to the
//!    objective (`cm.model.objective().expr.clone()` + terms, then `cm.model.minimize`);
//! 2. a hard rule — the trunk yaw stays within ±0.05 rad of the start yaw (one linear range row
//!    per block on `cm.yaw`);
//! 3. a hard disjunctive rule — no foot may land in a strip `a < x < b` (a crack in the floor):
//!    one new binary per step and two implications, `side = 1 ⇒ x ≤ a`, `side = 0 ⇒ x ≥ b`, whose
//!    big-Ms the DSL derives from the bounds of the foot variables.
//!
//! `cargo run --release --example custom_formulation`

use modeling::{square, Activation, LinExpr, Options};
use planner::contact::{ContactModel, ContactPlan, ContactPlanner, CustomizeFn};
use planner::scenario::{Horizon, Scenario};
use planner::PlannerError;
use std::error::Error;

/// Goal yaw of the turned scenario (rad).
pub const GOAL_YAW: f64 = 0.6;
/// Weight `w` of the yaw-change penalty.
pub const YAW_CHANGE_WEIGHT: f64 = 200.0;
/// Half-width of the yaw band of rule 2 (rad).
pub const YAW_BAND: f64 = 0.05;
/// The forbidden strip of rule 3: no foot with `STRIP.0 < x < STRIP.1` (m).
pub const STRIP: (f64, f64) = (0.15, 0.25);

/// One plan of the comparison.
#[derive(Clone, Debug)]
pub struct Variant {
    /// Which rule was added (`none` for the planner as shipped).
    pub rule: String,
    /// Stage-1 objective of the (customised) model.
    pub objective: f64,
    /// Trunk yaw of every block, the start block first.
    pub yaws: Vec<f64>,
    /// `Σ_b (yaw_b − yaw_{b−1})²` over the blocks.
    pub yaw_change_sq: f64,
    /// The gait, e.g. `{FL,BR} {FR,BL} …`.
    pub gait: String,
    /// `x` of every planned foothold (initial stance excluded), in step order.
    pub foot_x: Vec<f64>,
    /// Largest `|yaw − start yaw|` over the blocks.
    pub max_yaw_offset: f64,
    /// Planned footholds strictly inside the forbidden strip (1e-6 m tolerance).
    pub feet_in_strip: usize,
    /// Solve seconds and nodes (summed over the receding plans).
    pub seconds: f64,
    /// Nodes.
    pub nodes: u64,
}

/// The comparison: the unmodified plan and one plan per rule.
#[derive(Clone, Debug)]
pub struct Summary {
    /// `none`, then the three rules.
    pub variants: Vec<Variant>,
}

/// Rule 1 (soft): `weight · Σ_b (yaw_b − yaw_{b−1})²` added to the objective. A rule with a
/// parameter is a closure; `&rule` coerces to `&CustomizeFn`.
fn yaw_change_penalty(
    weight: f64,
) -> impl Fn(&mut ContactModel, usize) -> Result<(), PlannerError> {
    move |cm: &mut ContactModel, _plan: usize| {
        let mut objective = cm.model.objective().expr.clone();
        let mut previous = LinExpr::constant(cm.start_yaw);
        for &yaw in &cm.yaw {
            objective += weight * square(yaw - previous);
            previous = yaw.into();
        }
        cm.model.minimize(objective)?;
        Ok(())
    }
}

/// Rule 2 (hard): every block's yaw within ±`YAW_BAND` of the start yaw.
fn hold_yaw(cm: &mut ContactModel, _plan: usize) -> Result<(), PlannerError> {
    let start_yaw = cm.start_yaw;
    for (b, &yaw) in cm.yaw.iter().enumerate() {
        cm.model.add_constraint(
            format!("yaw_band[{}]", b + 1),
            yaw.in_range(start_yaw - YAW_BAND, start_yaw + YAW_BAND),
        )?;
    }
    Ok(())
}

/// Rule 3 (hard, disjunctive): no foot lands with `a < x < b`. One binary `crack_side[i]` per
/// movable step: 1 ⇒ the foot is before the strip, 0 ⇒ after it.
fn avoid_strip(cm: &mut ContactModel, _plan: usize) -> Result<(), PlannerError> {
    let (a, b) = STRIP;
    for i in 0..cm.feet.len() {
        let x = cm.feet[i][0];
        let before = cm.model.binary(format!("crack_side[{i}]"))?;
        cm.model.add_implication(
            format!("crack_before[{i}]"),
            before,
            Activation::OnOne,
            x.leq(a),
        )?;
        cm.model.add_implication(
            format!("crack_after[{i}]"),
            before,
            Activation::OnZero,
            LinExpr::from(x).geq(b),
        )?;
    }
    Ok(())
}

/// The block yaws (start block first) of a merged plan.
fn block_yaws(plan: &ContactPlan) -> Vec<f64> {
    (0..plan.num_blocks())
        .filter_map(|b| plan.block(b).first().map(|f| f.yaw))
        .collect()
}

fn variant(rule: &str, plan: &ContactPlan) -> Variant {
    let yaws = block_yaws(plan);
    let yaw_change_sq = yaws.windows(2).map(|w| (w[1] - w[0]).powi(2)).sum();
    let n = plan.num_legs();
    let foot_x: Vec<f64> = plan
        .footsteps
        .iter()
        .skip(n)
        .map(|f| f.position[0])
        .collect();
    let start = yaws.first().copied().unwrap_or(0.0);
    Variant {
        max_yaw_offset: yaws.iter().map(|y| (y - start).abs()).fold(0.0, f64::max),
        feet_in_strip: foot_x
            .iter()
            .filter(|&&x| x > STRIP.0 + 1e-6 && x < STRIP.1 - 1e-6)
            .count(),
        rule: rule.to_string(),
        objective: plan.solves.iter().map(|s| s.objective).sum(),
        yaws,
        yaw_change_sq,
        gait: plan.gait_string(),
        foot_x: plan
            .footsteps
            .iter()
            .skip(n)
            .map(|f| f.position[0])
            .collect(),
        seconds: plan.solves.iter().map(|s| s.seconds).sum(),
        nodes: plan.solves.iter().map(|s| s.nodes).sum(),
    }
}

/// `x` with `digits` decimals; `+ 0.0` turns a rounded −0 into 0, so no "-0.000" is printed.
fn num(x: f64, digits: usize) -> String {
    let scale = 10f64.powi(digits as i32);
    format!("{:.digits$}", (x * scale).round() / scale + 0.0)
}

fn fmt_list(v: &[f64], digits: usize) -> String {
    let items: Vec<String> = v.iter().map(|&x| num(x, digits)).collect();
    format!("[{}]", items.join(", "))
}

/// Plans the scenario without and with each rule and prints the differences.
pub fn run() -> Result<Summary, Box<dyn Error>> {
    let scenario = turned_scenario()?;
    let variants = plan_variants(&scenario)?;
    print_table(&variants);
    print_differences(&variants);
    Ok(Summary { variants })
}

/// flat.json, one plan of 12 movable steps, the goal turned by `GOAL_YAW`.
fn turned_scenario() -> Result<Scenario, Box<dyn Error>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/flat.json");
    let mut json = Scenario::from_file(path)?.to_json_value();
    json["goal"]["yaw"] = serde_json::json!(GOAL_YAW);
    let mut scenario = Scenario::from_json_value(&json)?;
    scenario.set_horizon(Horizon {
        steps: 12,
        plans: 1,
    })?;
    Ok(scenario)
}

/// The unmodified plan (`none`), then one plan per rule, all with outer approximation.
fn plan_variants(scenario: &Scenario) -> Result<Vec<Variant>, Box<dyn Error>> {
    let solver = solvers::OuterApproximation::new();
    let options = Options::default()
        .rel_gap(scenario.contact().mip_gap)
        .time_limit(300.0);

    let penalty = yaw_change_penalty(YAW_CHANGE_WEIGHT);
    let rules: [(&str, &CustomizeFn); 3] = [
        ("yaw-change penalty", &penalty),
        ("yaw band", &hold_yaw),
        ("forbidden strip", &avoid_strip),
    ];
    let base = ContactPlanner::new(&solver)
        .with_options(options.clone())
        .plan(scenario)?;
    let mut variants = vec![variant("none", &base)];
    for (name, rule) in rules {
        let plan = ContactPlanner::new(&solver)
            .with_options(options.clone())
            .with_customization(rule)
            .plan(scenario)?;
        variants.push(variant(name, &plan));
    }
    Ok(variants)
}

/// One line per variant: objective, effort, block yaws, yaw offset, feet in the strip, gait.
fn print_table(variants: &[Variant]) {
    println!(
        "flat.json, 12 movable steps, goal yaw {GOAL_YAW} rad; rules: yaw-change weight {YAW_CHANGE_WEIGHT}, \
         yaw band ±{YAW_BAND} rad, no foot in {} < x < {} m",
        STRIP.0, STRIP.1
    );
    println!();
    println!(
        "{:<20} {:>12} {:>8} {:>5}  {:<30} {:>9} {:>8}  gait",
        "rule", "objective", "seconds", "nodes", "block yaws (rad)", "max|Δyaw|", "in strip"
    );
    println!("{}", "-".repeat(140));
    for v in variants {
        println!(
            "{:<20} {:>12.4} {:>8.3} {:>5}  {:<30} {:>9.3} {:>8}  {}",
            v.rule,
            v.objective,
            v.seconds,
            v.nodes,
            fmt_list(&v.yaws, 3),
            v.max_yaw_offset,
            v.feet_in_strip,
            v.gait
        );
    }
    println!("(objectives include the rule's own terms; max|Δyaw| is measured from the start yaw)");
    println!();
}

/// Each rule against `none` (the first variant): objective, yaw changes and range, gait,
/// footholds.
fn print_differences(variants: &[Variant]) {
    let Some((base, rest)) = variants.split_first() else {
        return;
    };
    for v in rest {
        println!("{} vs none:", v.rule);
        println!(
            "  objective {:+.4}; Σ(Δyaw)² {} -> {}; yaw range [{}, {}] -> [{}, {}]",
            v.objective - base.objective,
            num(base.yaw_change_sq, 5),
            num(v.yaw_change_sq, 5),
            num(min(&base.yaws), 3),
            num(max(&base.yaws), 3),
            num(min(&v.yaws), 3),
            num(max(&v.yaws), 3)
        );
        println!(
            "  gait {}",
            if v.gait == base.gait {
                "unchanged".to_string()
            } else {
                format!("{} -> {}", base.gait, v.gait)
            }
        );
        println!("  foot x {}", fmt_list(&base.foot_x, 3));
        println!("      -> {}", fmt_list(&v.foot_x, 3));
    }
}

fn min(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::INFINITY, f64::min)
}

fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

fn main() -> Result<(), Box<dyn Error>> {
    run()?;
    Ok(())
}

//! Replacing parts of the stage-1 formulation (`planner::contact::parts`): the model is a list
//! of named parts (`yaw`, `reachability`, `footholds`, `trunk`, `reach_shape`, `regions`,
//! `terrain`, `height_links`, `gait`, `objective`); a new formulation replaces, removes or
//! inserts one part and keeps the others (`examples/paper_eq7.rs` replaces the `trunk`).
//!
//! 1. **A finer yaw approximation** (`replace("yaw", ...)`): the paper's saturated-linear
//!    sin/cos (3 segments over a plan's yaw range, `‖(c, s)‖` up to 1.15 at mid yaws) become 8
//!    chords of the true functions (`‖(c, s)‖ ≤ 1`). Scenario: `scenarios/blocks.json`'s first
//!    plan, whose goal turns the trunk by π/8.
//! 2. **A slope-aware gait rule** (`insert_after("gait", ...)`): no two legs swing together when
//!    one of them lands on a region steeper than a threshold — written once for both gait
//!    encodings through the typed accessors (`regions_of`, `gait`). Scenario:
//!    `scenarios/tilted.json` (boards rolled ±3°), threshold 2°.
//! 3. **The paper's terrain term** (`replace("terrain", ...)`, eq. 9): the foot's height
//!    against the previous stance's mean height with `δ ∈ {0, γ_z}`, instead of the code's foot
//!    against the same leg's previous foot with `δ ∈ {0, 1}`. Scenario: `scenarios/steps.json`,
//!    8 steps, on the matrix encoding with quadratic σ² (what a non-binary δ needs).
//!
//! `cargo run --release --example formulation_parts [-- --export DIR]` (`--export` writes each
//! variant's first-plan model as MPS for `scripts/scip_crosscheck.py DIR`).

use modeling::{LinExpr, SegmentFormulation, Solution};
use planner::contact::parts::YawPart;
use planner::contact::{
    ContactContext, ContactFormulation, ContactModel, ContactPart, ContactParts, ContactPlan,
    ContactPlanner,
};
use planner::scenario::{Horizon, Scenario};
use planner::PlannerError;
use std::error::Error;

/// Chord segments of the finer yaw approximation.
pub const YAW_CHORDS: usize = 8;
/// Slope threshold of the slope-aware gait (degrees from horizontal).
pub const STEEP_DEGREES: f64 = 2.0;

/// Forbids two-leg swing phases in which a leg lands on a region steeper than `degrees`.
///
/// For movable steps `i`, `i2` of one block that may swing together and every steep region `r`
/// step `i` may use: patterns — `together(i, i2) + H[i,r] ≤ 1`; matrix — `T[i,k] + T[i2,k] +
/// H[i,r] ≤ 2` for every phase `k` (with `H = 1` for a step whose only region is `r`).
pub struct SlopeAwareGait {
    /// The threshold (degrees from horizontal).
    pub degrees: f64,
}

impl ContactPart for SlopeAwareGait {
    fn name(&self) -> &str {
        "slope_aware_gait"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let n = cx.legs();
        let steep_z = self.degrees.to_radians().cos();
        let regions = cx.input.regions;
        let robot = cx.input.robot;
        let mut rows: Vec<(String, LinExpr, f64)> = Vec::new();
        for i in 0..cx.steps() {
            let (h, ids) = cx.regions_of(i)?;
            let steep: Vec<(usize, LinExpr)> = ids
                .iter()
                .enumerate()
                .filter(|(_, &r)| regions[r].normal()[2] < steep_z)
                .map(|(k, &r)| {
                    let on = h.get(k).map_or(LinExpr::constant(1.0), |&v| v.into());
                    (r, on)
                })
                .collect();
            let blk = i / n;
            for l2 in 0..n {
                let i2 = blk * n + l2;
                if i2 == i || !robot.can_swing_together(&[i % n, l2]) {
                    continue;
                }
                for (r, on) in &steep {
                    let j = n + i;
                    let gait = cx.gait()?;
                    if let Some(together) = gait.together(n, i, i2) {
                        rows.push((
                            format!("slope_gait[{j},{},{r}]", n + i2),
                            together + on.clone(),
                            1.0,
                        ));
                    }
                    for (k, (a, b)) in gait.same_phase_rows(i, i2).into_iter().enumerate() {
                        rows.push((
                            format!("slope_gait[{j},{},{r},{k}]", n + i2),
                            a + b + on.clone(),
                            2.0,
                        ));
                    }
                }
            }
        }
        for (name, row, rhs) in rows {
            cx.model.add_constraint(name, row.leq(rhs))?;
        }
        Ok(())
    }
}

/// The paper's terrain heuristic (eq. 9; FORMULATION.md §2.7 item 4) in place of the code's
/// S17: `u_i = z_j − p_{b−1,z}` — the foot against the previous stance's mean height (the
/// trunk height of S7 without its constant offset), not against the same leg's previous foot ×
/// κ — and `δ_i = γ_z (up_i + down_i) ∈ {0, γ_z}` instead of `{0, 1}`. `dz` (S12) is declared as
/// before. Because `δ` is no longer binary, the exact σ² secants, the swing-pattern pair terms
/// and the height links (all exact for binary `δ` only) are not valid with it: use it with the
/// matrix encoding, quadratic σ² and without `height_links`.
pub struct PaperEq9Terrain;

impl ContactPart for PaperEq9Terrain {
    fn name(&self) -> &str {
        "terrain"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let input = cx.input;
        let (robot, s) = (input.robot, input.settings);
        let gz = s.height_threshold;
        let n = cx.legs();
        let [_, _, zmap] = cx.map_bounds();
        let step = robot.max_step_height_change;
        let (mut dzs, mut deltas) = (Vec::new(), Vec::new());
        for i in 0..cx.steps() {
            let j = n + i;
            let b = j / n;
            let z = cx.foot(j)?[2].clone();
            let z_prev_foot = cx.foot(j - n)?[2].clone();
            let mut prev = Vec::with_capacity(n);
            for l in 0..n {
                prev.push(cx.foot((b - 1) * n + l)?[2].clone());
            }
            let trunk_z = modeling::sum(prev) * (1.0 / n as f64);
            let m = &mut cx.model;
            let dz = m.continuous(format!("dz[{j}]"), -step, step)?;
            m.add_constraint(
                format!("height[{j}]"),
                (LinExpr::from(dz) - z.clone() + z_prev_foot).equals(0.0),
            )?;
            let span = zmap.hi - zmap.lo;
            let u = m.continuous(format!("u[{j}]"), -span, span)?;
            m.add_constraint(
                format!("u[{j}]"),
                (LinExpr::from(u) - z + trunk_z).equals(0.0),
            )?;
            let up = m.binary(format!("up[{j}]"))?;
            let down = m.binary(format!("down[{j}]"))?;
            use modeling::Activation::{OnOne, OnZero};
            m.add_implication(format!("up_on[{j}]"), up, OnOne, LinExpr::from(u).geq(gz))?;
            m.add_implication(format!("up_off[{j}]"), up, OnZero, LinExpr::from(u).leq(gz))?;
            m.add_implication(
                format!("down_on[{j}]"),
                down,
                OnOne,
                LinExpr::from(u).leq(-gz),
            )?;
            m.add_implication(
                format!("down_off[{j}]"),
                down,
                OnZero,
                LinExpr::from(u).geq(-gz),
            )?;
            let d = m.continuous(format!("delta[{j}]"), 0.0, gz)?;
            m.add_constraint(
                format!("delta[{j}]"),
                (LinExpr::from(d) - gz * up - gz * down).equals(0.0),
            )?;
            dzs.push(dz);
            deltas.push(d);
        }
        cx.set_heights(dzs, deltas);
        Ok(())
    }
}

/// One plan of the comparison.
#[derive(Clone, Debug)]
pub struct Variant {
    /// Which parts (`standard`, or the replacement).
    pub parts: String,
    /// Stage-1 objective.
    pub objective: f64,
    /// The contact plan.
    pub plan: ContactPlan,
    /// Largest `‖(cos, sin)‖` over the blocks of the first plan's solution.
    pub max_cos_sin_norm: f64,
    /// The first plan's model as free MPS (QUADOBJ), for the SCIP cross-check.
    pub mps: String,
    /// strider's optimum of that model.
    pub first_objective: f64,
}

/// What [`run`] returns.
#[derive(Clone, Debug)]
pub struct Summary {
    /// blocks.json, standard and chord yaw parts.
    pub yaw: [Variant; 2],
    /// tilted.json, standard and slope-aware parts, with the matrix and the pattern encodings.
    pub slope: Vec<Variant>,
    /// steps.json (8 steps, matrix encoding, quadratic σ², no height links): the code's S17
    /// and the paper's eq. 9 terrain part.
    pub terrain: [Variant; 2],
    /// The standard parts' names.
    pub names: Vec<String>,
}

fn norm_of(cm: &ContactModel, sol: &Solution) -> f64 {
    cm.cos
        .iter()
        .zip(&cm.sin)
        .map(|(c, s)| c.eval(&sol.values).hypot(s.eval(&sol.values)))
        .fold(0.0, f64::max)
}

fn plan(
    scenario: &Scenario,
    fm: ContactFormulation,
    parts: Option<ContactParts>,
    label: &str,
) -> Result<Variant, Box<dyn Error>> {
    let oa = solvers::OuterApproximation::new();
    let mut planner = ContactPlanner::new(&oa).with_formulation(fm);
    let parts_used = parts
        .clone()
        .unwrap_or_else(|| ContactParts::from_formulation(&fm));
    if let Some(p) = parts {
        planner = planner.with_parts(p);
    }
    let plan = planner.plan(scenario)?;
    // The first plan's model, re-solved, to read (cos, sin) back.
    let cm = parts_used.build(&planner.first_input(scenario))?;
    let sol = modeling::Solver::solve(&oa, &cm.model, &modeling::Options::default())?;
    Ok(Variant {
        parts: label.to_string(),
        objective: plan.solves.iter().map(|s| s.objective).sum(),
        max_cos_sin_norm: norm_of(&cm, &sol),
        mps: cm.model.to_mps()?,
        first_objective: sol.objective,
        plan,
    })
}

/// Runs both comparisons.
pub fn run() -> Result<Summary, Box<dyn Error>> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/");
    let mut blocks = Scenario::from_file(format!("{dir}blocks.json"))?;
    blocks.set_horizon(Horizon { steps: 8, plans: 1 })?;
    let fm = ContactFormulation::default();
    let standard = ContactParts::from_formulation(&fm);
    let names = standard.names().iter().map(|s| s.to_string()).collect();
    let chords = standard
        .clone()
        .replace("yaw", YawPart::chords(SegmentFormulation::BigM, YAW_CHORDS))?;
    let yaw = [
        plan(&blocks, fm, None, "standard")?,
        plan(&blocks, fm, Some(chords), "chords")?,
    ];
    let mut tilted = Scenario::from_file(format!("{dir}tilted.json"))?;
    tilted.set_horizon(Horizon {
        steps: 12,
        plans: 1,
    })?;
    let mut slope = Vec::new();
    for gait in [
        planner::contact::GaitEncoding::Patterns,
        planner::contact::GaitEncoding::Matrix,
    ] {
        let fm = ContactFormulation {
            gait,
            ..ContactFormulation::default()
        };
        let parts = ContactParts::from_formulation(&fm).insert_after(
            "gait",
            SlopeAwareGait {
                degrees: STEEP_DEGREES,
            },
        )?;
        let tag = format!("{gait:?}").to_lowercase();
        slope.push(plan(&tilted, fm, None, &format!("standard/{tag}"))?);
        slope.push(plan(
            &tilted,
            fm,
            Some(parts),
            &format!("slope-aware/{tag}"),
        )?);
    }
    let mut steps = Scenario::from_file(format!("{dir}steps.json"))?;
    steps.set_horizon(Horizon { steps: 8, plans: 1 })?;
    let fm = ContactFormulation {
        gait: planner::contact::GaitEncoding::Matrix,
        exact_terrain_square: false,
        height_links: false,
        ..ContactFormulation::default()
    };
    let paper = ContactParts::from_formulation(&fm).replace("terrain", PaperEq9Terrain)?;
    let terrain = [
        plan(&steps, fm, None, "code-s17")?,
        plan(&steps, fm, Some(paper), "paper-eq9")?,
    ];
    Ok(Summary {
        yaw,
        slope,
        terrain,
        names,
    })
}

/// Writes every variant's first-plan model (`NAME.mps`) and `manifest.json` (name, file,
/// strider's objective) to `dir`, for `scripts/scip_crosscheck.py`.
pub fn export(s: &Summary, dir: &std::path::Path) -> Result<(), Box<dyn Error>> {
    std::fs::create_dir_all(dir)?;
    let mut manifest = Vec::new();
    for v in s.yaw.iter().chain(&s.slope).chain(&s.terrain) {
        let name = v.parts.replace('/', "-");
        let file = dir.join(format!("{name}.mps"));
        std::fs::write(&file, &v.mps)?;
        manifest.push(serde_json::json!({
            "name": v.parts, "file": format!("{name}.mps"), "objective": v.first_objective
        }));
    }
    std::fs::write(
        dir.join("manifest.json"),
        serde_json::to_string_pretty(&manifest)?,
    )?;
    Ok(())
}

#[allow(dead_code)]
fn main() -> Result<(), Box<dyn Error>> {
    let s = run()?;
    let args: Vec<String> = std::env::args().collect();
    if let Some(k) = args.iter().position(|a| a == "--export") {
        let dir = args.get(k + 1).ok_or("--export needs a directory")?;
        export(&s, std::path::Path::new(dir))?;
        println!("wrote {dir}/manifest.json and the models (scripts/scip_crosscheck.py {dir})");
    }
    println!("standard parts: {}", s.names.join(", "));
    for v in s.yaw.iter().chain(&s.slope).chain(&s.terrain) {
        let gait: Vec<String> = v
            .plan
            .phases
            .iter()
            .map(|p| format!("{{{}}}", p.swing.join(",")))
            .collect();
        println!(
            "{:<24} objective {:>12.4}  max ‖(cos, sin)‖ {:.4}  gait {}",
            v.parts,
            v.objective,
            v.max_cos_sin_norm,
            gait.join(" ")
        );
    }
    Ok(())
}

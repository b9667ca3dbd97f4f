//! The paper's eq. 7 trunk as a replacement of the standard `trunk` part (FORMULATION.md S7 and
//! §2.7 item 1): the trunk position `p_j` while step `j` swings is the mean of the feet in
//! support, `p_j = (1/|C_j|) Σ_{f ∈ C_j} f_xy`, instead of the code's centroid of the step's
//! block. The support set `C_j = C(f_j, T)` depends on the gait, so `p_j` is bilinear in the
//! gait variables; it is written exactly with modeling's binary × bounded-continuous products
//! and the model stays an MIQP.
//!
//! **Support set.** Step `j` is leg `l` of block `b ≥ 1`. The standard gait parts order the
//! blocks (S15: every step of block `b` swings after all of block `b − 1` and before all of
//! block `b + 1`), so while `j` swings each other leg `c` (step `j_c = b·n + c`) stands on its
//! block-`b` foothold `f_{j_c}` if `j_c` swung in an earlier phase, on its block-`(b − 1)`
//! foothold `f_{j_c − n}` if it swings later, and is in the air if it swings in the same phase.
//! With the order indicator `o[a, c] = 1 ⇔ t_a < t_c` (step `a` swings before step `c`):
//!
//! - patterns: `o[a, c] = Σ_{p : g_p(ℓ_a) < g_p(ℓ_c)} P[b, p]`, the selections of the patterns
//!   that put `a`'s swing group before `c`'s — a sum of binaries of which at most one is 1;
//! - matrix: `o[a, c] = 1 ⇒ t_a − t_c ≤ −1`, `o[a, c] = 0 ⇒ t_a − t_c ≥ 0` (implications on the
//!   phases `t = Σ_k k T[·, k]`, integral at integral `T`, so `o` is forced to `[t_a < t_c]`);
//!   for two legs that may not swing together (S16) the second row is `≥ 1` and
//!   `o[c, a] = 1 − o[a, c]`.
//!
//! **Rows.** With `s⁺_c = o[j_c, j]` (on `f_{j_c}`) and `s⁻_c = o[j, j_c]` (on `f_{j_c − n}`),
//! `|C_j| = Σ_c (s⁺_c + s⁻_c)` and eq. 7 times `|C_j|` is, per axis,
//!
//! ```text
//! eq7[j]:  Σ_{c ≠ l} (s⁺_c + s⁻_c) · p_j  =  Σ_{c ≠ l} (s⁺_c · f_{j_c} + s⁻_c · f_{j_c − n})
//! ```
//!
//! Every product of an indicator (binary) with a foot or trunk variable (bounded) is a modeling
//! `Product` (McCormick rows, exact for a binary factor); a product with a start-stance foot is
//! linear; for two legs that cannot swing together `s⁺ + s⁻ = 1` and `(1 − o)·x = x − o·x`, so
//! that leg adds no product with `p_j`. At every integral gait the products are exact, the row
//! reads `|C_j| p_j = Σ_{f ∈ C_j} f`, and `|C_j| ≥ 2` (every swing set leaves two legs down), so
//! `p_j` is exactly the mean of the support: the division by a support size that varies with the
//! gait is exact without a case split.
//!
//! **Use.** [`paper_eq7_parts`]: `replace("trunk", PaperEq7Trunk)` declares the variables
//! `p[j].x`, `p[j].y` (the reach, shape and objective parts read them through `trunk_at`), and
//! `insert_after("gait", PaperEq7Support)` declares the rows once the gait exists. Region
//! pruning's analysis assumes S7's trunk, so the formulation must turn it off (the part says so
//! otherwise).
//!
//! `cargo run --release --example paper_eq7 [-- --export DIR]` (`--export` writes each variant's
//! first-plan model as MPS for `scripts/scip_crosscheck.py DIR`).

use modeling::{Activation, LinExpr, Solution, Var};
use planner::contact::{
    ContactContext, ContactFormulation, ContactModel, ContactPart, ContactParts, ContactPlanner,
    GaitEncoding, GaitVars,
};
use planner::scenario::{Horizon, Scenario};
use planner::PlannerError;
use std::collections::HashMap;
use std::error::Error;

#[path = "paper_eq7/comparison.rs"]
pub mod comparison;
pub use comparison::{export, run, run_with_steps};

fn invalid(message: String) -> PlannerError {
    PlannerError::InvalidField {
        field: "formulation".into(),
        message,
    }
}

/// The `trunk` part of eq. 7: bounded variables `p[j].x`, `p[j].y` for every movable step (the
/// start stance keeps its centroid), within the box of the feet it averages.
pub struct PaperEq7Trunk;

impl ContactPart for PaperEq7Trunk {
    fn name(&self) -> &str {
        "trunk"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        if cx.reachability().is_some() {
            return Err(invalid(
                "the paper's eq. 7 trunk needs region_pruning off: the pruning analysis assumes \
                 S7's block-centroid trunk"
                    .into(),
            ));
        }
        let n = cx.legs();
        let mut trunk = (0..n)
            .map(|j| cx.trunk(j / n))
            .collect::<Result<Vec<_>, _>>()?;
        for i in 0..cx.steps() {
            let (j, b) = (n + i, (n + i) / n);
            let mut p = Vec::with_capacity(2);
            for (axis, tag) in [(0, "x"), (1, "y")] {
                let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                for jj in (b - 1) * n..(b + 1) * n {
                    let (l, h) = match jj.checked_sub(n) {
                        Some(ii) => cx.model.bounds(cx.foot_vars(ii)?[axis]),
                        None => (cx.input.start[jj][axis], cx.input.start[jj][axis]),
                    };
                    (lo, hi) = (lo.min(l), hi.max(h));
                }
                p.push(LinExpr::from(cx.model.continuous(
                    format!("p[{j}].{tag}"),
                    lo,
                    hi,
                )?));
            }
            trunk.push([p[0].clone(), p[1].clone()]);
        }
        cx.set_trunk(trunk);
        Ok(())
    }
}

/// An order indicator: a binary, or one minus a binary.
#[derive(Clone, Copy)]
enum Indicator {
    Is(Var),
    OneMinus(Var),
}

/// A factor of a product: a variable or a constant.
#[derive(Clone, Copy)]
enum Factor {
    Var(Var),
    Const(f64),
}

/// The eq. 7 rows (module docs), after the `gait` part.
pub struct PaperEq7Support;

impl ContactPart for PaperEq7Support {
    fn name(&self) -> &str {
        "paper_eq7"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let (n, robot) = (cx.legs(), cx.input.robot);
        let mut products: HashMap<(Var, Var), Var> = HashMap::new();
        for b in 1..=cx.blocks() {
            let order = order_indicators(cx, b)?;
            for l in 0..n {
                let j = b * n + l;
                for (axis, tag) in [(0, "x"), (1, "y")] {
                    let p = trunk_var(cx, j, tag)?;
                    let mut row = LinExpr::new();
                    for c in (0..n).filter(|&c| c != l) {
                        let (on_new, on_old) = (order[&(c, l)], order[&(l, c)]);
                        if robot.can_swing_together(&[l, c]) {
                            row += times(cx, &mut products, on_new, Factor::Var(p))?;
                            row += times(cx, &mut products, on_old, Factor::Var(p))?;
                        } else {
                            row += p;
                        }
                        let now = foot_factor(cx, b * n + c, axis)?;
                        let before = foot_factor(cx, (b - 1) * n + c, axis)?;
                        row -= times(cx, &mut products, on_new, now)?;
                        row -= times(cx, &mut products, on_old, before)?;
                    }
                    cx.model
                        .add_constraint(format!("eq7[{j}].{tag}"), row.equals(0.0))?;
                }
            }
        }
        Ok(())
    }
}

fn trunk_var(cx: &ContactContext, j: usize, tag: &str) -> Result<Var, PlannerError> {
    cx.model.var_by_name(&format!("p[{j}].{tag}")).map_err(|_| {
        invalid(format!(
            "part `paper_eq7` needs the variable p[{j}].{tag} of the `trunk` part PaperEq7Trunk"
        ))
    })
}

fn foot_factor(cx: &ContactContext, j: usize, axis: usize) -> Result<Factor, PlannerError> {
    Ok(match j.checked_sub(cx.legs()) {
        Some(i) => Factor::Var(cx.foot_vars(i)?[axis]),
        None => Factor::Const(cx.input.start[j][axis]),
    })
}

/// `indicator × factor` as an affine expression, declaring each binary × variable product once.
fn times(
    cx: &mut ContactContext,
    products: &mut HashMap<(Var, Var), Var>,
    indicator: Indicator,
    factor: Factor,
) -> Result<LinExpr, PlannerError> {
    let (v, flip) = match indicator {
        Indicator::Is(v) => (v, false),
        Indicator::OneMinus(v) => (v, true),
    };
    let (vx, x) = match factor {
        Factor::Const(c) => (c * v, LinExpr::constant(c)),
        Factor::Var(x) => {
            let w = match products.get(&(v, x)) {
                Some(&w) => w,
                None => {
                    let name = format!("prod[{},{}]", cx.model.var_name(v), cx.model.var_name(x));
                    let w = cx.model.add_product(name, v, x)?;
                    products.insert((v, x), w);
                    w
                }
            };
            (LinExpr::from(w), LinExpr::from(x))
        }
    };
    Ok(if flip { x - vx } else { vx })
}

/// The order indicators of block `b`: `(a, c) ↦ o[b·n + a, b·n + c]` for every ordered pair of
/// legs (module docs).
fn order_indicators(
    cx: &mut ContactContext,
    b: usize,
) -> Result<HashMap<(usize, usize), Indicator>, PlannerError> {
    let (n, robot) = (cx.legs(), cx.input.robot);
    let mut out = HashMap::new();
    for a in 0..n {
        for c in a + 1..n {
            if robot.can_swing_together(&[a, c]) {
                out.insert((a, c), Indicator::Is(before(cx, b, a, c, false)?));
                out.insert((c, a), Indicator::Is(before(cx, b, c, a, false)?));
            } else {
                let o = before(cx, b, a, c, true)?;
                out.insert((a, c), Indicator::Is(o));
                out.insert((c, a), Indicator::OneMinus(o));
            }
        }
    }
    Ok(out)
}

/// The binary `before[j_a, j_c]` (step of leg `a` swings before that of leg `c`, block `b`) and
/// its defining rows; `exclusive`: the two may not swing together.
fn before(
    cx: &mut ContactContext,
    b: usize,
    a: usize,
    c: usize,
    exclusive: bool,
) -> Result<Var, PlannerError> {
    let n = cx.legs();
    let (ja, jc) = (b * n + a, b * n + c);
    let name = format!("before[{ja},{jc}]");
    let o = cx.model.binary(name.clone())?;
    let defining = match cx.gait()? {
        GaitVars::Patterns {
            select, patterns, ..
        } => {
            let group = |p: &[Vec<usize>], l| p.iter().position(|g| g.contains(&l));
            let earlier = patterns
                .iter()
                .zip(&select[b - 1])
                .filter(|(p, _)| group(p, a) < group(p, c))
                .filter_map(|(_, v)| *v);
            Some(LinExpr::from(o) - modeling::sum(earlier))
        }
        GaitVars::Matrix { .. } => None,
    };
    match defining {
        Some(row) => {
            cx.model.add_constraint(name, row.equals(0.0))?;
        }
        None => {
            let gap = cx.phase(ja - n)? - cx.phase(jc - n)?;
            cx.model.add_implication(
                format!("{name}.on"),
                o,
                Activation::OnOne,
                gap.clone().leq(-1.0),
            )?;
            let off = if exclusive { 1.0 } else { 0.0 };
            cx.model
                .add_implication(format!("{name}.off"), o, Activation::OnZero, gap.geq(off))?;
        }
    }
    Ok(o)
}

/// The standard parts of `fm` with the eq. 7 trunk.
pub fn paper_eq7_parts(fm: &ContactFormulation) -> Result<ContactParts, PlannerError> {
    ContactParts::from_formulation(fm)
        .replace("trunk", PaperEq7Trunk)?
        .insert_after("gait", PaperEq7Support)
}

/// Re-evaluates eq. 7 outside the solver: per movable step `(p_j, mean of C_j)` with `C_j` read
/// from the solution's phases and feet (module docs), for `cm` solved at `sol`; `p_j` is eq. 7's
/// variable, or S7's block centroid when the model has none.
pub fn support_means(cm: &ContactModel, sol: &Solution) -> Vec<([f64; 2], [f64; 2])> {
    let n = cm.legs;
    let foot = |j: usize| -> [f64; 2] {
        match j.checked_sub(n) {
            Some(i) => [sol.value(cm.feet[i][0]), sol.value(cm.feet[i][1])],
            None => [cm.start[j][0], cm.start[j][1]],
        }
    };
    let phase = |j: usize| cm.phase[j - n].eval(&sol.values).round() as i64;
    let mut out = Vec::with_capacity(cm.steps);
    for j in n..n + cm.steps {
        let (b, l) = (j / n, j % n);
        let (mut sum, mut count) = ([0.0, 0.0], 0.0);
        for c in (0..n).filter(|&c| c != l) {
            let jc = b * n + c;
            let on = match phase(jc).cmp(&phase(j)) {
                std::cmp::Ordering::Less => Some(foot(jc)),
                std::cmp::Ordering::Greater => Some(foot(jc - n)),
                std::cmp::Ordering::Equal => None,
            };
            if let Some(f) = on {
                sum = [sum[0] + f[0], sum[1] + f[1]];
                count += 1.0;
            }
        }
        // eq. 7's variables, or (standard trunk) the block centroid of S7.
        let centroid = |axis: usize| (0..n).map(|c| foot(b * n + c)[axis]).sum::<f64>() / n as f64;
        let p = [(0, "x"), (1, "y")].map(|(axis, t)| {
            cm.model
                .var_by_name(&format!("p[{j}].{t}"))
                .map_or_else(|_| centroid(axis), |v| sol.value(v))
        });
        out.push((p, [sum[0] / count, sum[1] / count]));
    }
    out
}

/// A scenario from `scenarios/` with a horizon of `steps` movable steps in one plan.
pub fn scenario(name: &str, steps: usize) -> Result<Scenario, Box<dyn Error>> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/");
    let mut s = Scenario::from_file(format!("{dir}{name}.json"))?;
    s.set_horizon(Horizon { steps, plans: 1 })?;
    Ok(s)
}

/// The formulation of the comparison: the default with region pruning off (eq. 7 needs it) and
/// the given gait encoding.
pub fn formulation(gait: GaitEncoding) -> ContactFormulation {
    ContactFormulation {
        region_pruning: false,
        gait,
        ..ContactFormulation::default()
    }
}

/// Plans `s` with `parts` (or the standard parts of `fm`).
pub fn planner_for<'s>(
    solver: &'s dyn modeling::Solver,
    fm: ContactFormulation,
    parts: Option<ContactParts>,
) -> ContactPlanner<'s> {
    let p = ContactPlanner::new(solver).with_formulation(fm);
    match parts {
        Some(parts) => p.with_parts(parts),
        None => p,
    }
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
    for v in &s.variants {
        println!(
            "{:<20} objective {:>11.4}  solve {:>6.2} s  binaries {:>3}  products {:>3}  max |p − mean C| {:.2e}  advance {:.4} m  gait {}",
            v.label, v.objective, v.seconds, v.binaries, v.products, v.eq7_residual, v.advance, v.gait
        );
    }
    Ok(())
}

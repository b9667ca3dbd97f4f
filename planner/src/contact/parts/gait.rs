//! The `gait` part: the gait encoding (FORMULATION.md S14–S16, S18) and the terrain term of J₁,
//! as the paper's transition matrix `T` or as per-block swing patterns (Decision 8); both give
//! the same feasible gaits and the same optimum.

use super::context::{ContactContext, ContactPart};
use crate::contact::formulation::{ContactFormulation, GaitEncoding};
use crate::contact::gait_vars::GaitVars;
use crate::contact::patterns::{swing_patterns, MAX_PATTERNS};
use crate::contact::symmetry::FirstPhaseRule;
use crate::error::PlannerError;
use crate::robot::Robot;
use crate::scenario::settings::ContactSettings;
use modeling::{square, sum, LinExpr, Model, QuadExpr, Var};

/// S14–S16, S18 and the terrain term, with the encoding and switches of a
/// [`ContactFormulation`] (`gait`, `phase_windows`, `no_empty_phases`, `beta_sum_equality`,
/// `exact_terrain_square`, `first_swing`).
pub struct GaitPart {
    formulation: ContactFormulation,
}

impl GaitPart {
    /// The gait part of `fm`.
    pub fn from_formulation(fm: &ContactFormulation) -> Self {
        GaitPart { formulation: *fm }
    }
}

impl ContactPart for GaitPart {
    fn name(&self) -> &str {
        "gait"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let input = cx.input;
        let fm = self.formulation;
        let delta: Vec<Var> = (0..cx.steps())
            .map(|i| cx.delta(i))
            .collect::<Result<_, _>>()?;
        // The pattern encoding needs the patterns enumerated; for robots with very many (more
        // than MAX_PATTERNS per block) the matrix encoding is used instead.
        let first = FirstPhase {
            last_swing: &input.last_swing,
            rule: if input.last_swing.is_empty() {
                fm.first_swing.rule(input)
            } else {
                None
            },
        };
        let (robot, nf, s) = (input.robot, cx.steps(), input.settings);
        let terms = match fm.gait.resolve(robot) {
            GaitEncoding::Patterns => pattern_gait(&mut cx.model, robot, nf, &delta, s, &first)?,
            _ => matrix_gait(&mut cx.model, robot, nf, &delta, s, fm, &first)?,
        };
        cx.phase = terms.phase;
        cx.terrain_cost = terms.cost;
        cx.gait = Some(terms.vars);
        Ok(())
    }
}

/// What a gait encoding declares: each movable step's phase as an affine expression, the gait's
/// term of J₁ except `q_t Σ t` (i.e. the terrain cost), and its variables.
struct GaitTerms {
    phase: Vec<LinExpr>,
    cost: QuadExpr,
    vars: GaitVars,
}

/// Groups of 3 or more legs that may not swing together although every smaller subset may
/// (empty for LittleDog and the hexapod); enumerated for robots of at most 12 legs.
fn minimal_forbidden_groups(robot: &Robot) -> Vec<Vec<usize>> {
    let n = robot.legs.len();
    if n > 12 {
        return Vec::new();
    }
    let mut out = Vec::new();
    for mask in 1u32..(1u32 << n) {
        if mask.count_ones() < 3 {
            continue;
        }
        let g: Vec<usize> = (0..n).filter(|b| mask & (1 << b) != 0).collect();
        if robot.can_swing_together(&g) {
            continue;
        }
        let all_smaller_allowed = (0..g.len()).all(|skip| {
            let sub: Vec<usize> = g
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != skip)
                .map(|(_, &l)| l)
                .collect();
            robot.can_swing_together(&sub)
        });
        if all_smaller_allowed {
            out.push(g);
        }
    }
    out
}

/// The smallest number of phases a block needs: legs / largest swing group.
fn phases_per_block(robot: &Robot) -> usize {
    robot.legs.len().div_ceil(max_swing_group(robot))
}

/// What constrains a plan's first phase: the legs that swung last in the previous plan (S15
/// across plans) and, for the first plan, the rule of [`crate::contact::FirstSwing`].
struct FirstPhase<'a> {
    last_swing: &'a [usize],
    rule: Option<FirstPhaseRule>,
}

/// The largest swing group of `robot` (at least 1).
fn max_swing_group(robot: &Robot) -> usize {
    robot
        .swing_groups()
        .iter()
        .map(Vec::len)
        .max()
        .unwrap_or(1)
        .max(1)
}

/// The paper's transition matrix `T` (S14–S16, S18, σ² of J₁).
fn matrix_gait(
    m: &mut Model,
    robot: &Robot,
    nf: usize,
    delta: &[Var],
    s: &ContactSettings,
    fm: ContactFormulation,
    first: &FirstPhase<'_>,
) -> Result<GaitTerms, PlannerError> {
    let n = robot.legs.len();
    let gait = transition_matrix(m, robot, nf, fm)?;
    first_phase_rows(m, &gait, n, first)?;
    if fm.no_empty_phases {
        no_empty_phases(m, &gait, n, nf)?;
    }
    let phase: Vec<LinExpr> = gait
        .iter()
        .map(|row| {
            sum(row
                .iter()
                .enumerate()
                .filter_map(|(k, v)| v.map(|v| (k as f64 + 1.0) * v)))
        })
        .collect();
    block_order(m, &phase, n, nf)?;
    swing_exclusions(m, robot, &gait, nf)?;
    let cost = matrix_terrain_cost(m, robot, &gait, delta, s, fm)?;
    Ok(GaitTerms {
        phase,
        cost,
        vars: GaitVars::Matrix { t: gait },
    })
}

/// The binaries `T[j, k]` of every movable step (within its phase window when
/// `fm.phase_windows`) and their rows `Σ_k T[j, k] = 1` (S14).
fn transition_matrix(
    m: &mut Model,
    robot: &Robot,
    nf: usize,
    fm: ContactFormulation,
) -> Result<Vec<Vec<Option<Var>>>, PlannerError> {
    let n = robot.legs.len();
    let blocks = nf / n;
    let nt = nf;
    let per_block = phases_per_block(robot);
    let mut gait: Vec<Vec<Option<Var>>> = Vec::with_capacity(nf);
    for i in 0..nf {
        let j = n + i;
        let beta = i / n + 1; // movable block, 1-based
        let (first, last) = if fm.phase_windows {
            (
                (beta - 1) * per_block + 1,
                nt.saturating_sub((blocks - beta) * per_block),
            )
        } else {
            (1, nt)
        };
        let row: Vec<Option<Var>> = (1..=nt)
            .map(|k| {
                if k >= first && k <= last {
                    m.binary(format!("T[{j},{k}]")).map(Some)
                } else {
                    Ok(None)
                }
            })
            .collect::<Result<_, modeling::ModelError>>()?;
        m.add_constraint(
            format!("gait_one[{j}]"),
            sum(row.iter().flatten().copied()).equals(1.0),
        )?;
        gait.push(row);
    }
    Ok(gait)
}

/// The first phase: the first-phase rule (FirstSwing) for the first plan, else S15 across plans
/// (a leg that swung last in the previous plan waits one phase), on the phase-1 column of `T`.
fn first_phase_rows(
    m: &mut Model,
    gait: &[Vec<Option<Var>>],
    n: usize,
    first: &FirstPhase<'_>,
) -> Result<(), PlannerError> {
    let (last_swing, first) = (first.last_swing, first.rule);
    if last_swing.is_empty() {
        // First plan: the first-phase rule (FirstSwing), on the phase-1 column of T.
        let t1 = |l: usize| gait.get(l).and_then(|r| r.first()).copied().flatten();
        match first {
            Some(FirstPhaseRule::Leads(l)) => {
                if let Some(t) = t1(l) {
                    m.add_constraint("first", LinExpr::from(t).equals(1.0))?;
                }
            }
            Some(FirstPhaseRule::MirrorAfter { leg, mirror }) => {
                if let (Some(a), Some(b)) = (t1(leg), t1(mirror)) {
                    m.add_constraint("first_mirror", (LinExpr::from(b) - a).leq(0.0))?;
                }
            }
            None => {}
        }
    } else {
        // S15 across plans: a leg that swung last in the previous plan waits one phase.
        for &l in last_swing {
            if let Some(Some(t)) = gait.get(l).and_then(|r| r.first()) {
                m.add_constraint(format!("carry[{}]", n + l), LinExpr::from(*t).equals(0.0))?;
            }
        }
    }
    Ok(())
}

/// No empty phase before a used one: `Σ_i T[i, k+1] ≤ n Σ_i T[i, k]`.
fn no_empty_phases(
    m: &mut Model,
    gait: &[Vec<Option<Var>>],
    n: usize,
    nt: usize,
) -> Result<(), PlannerError> {
    for k in 0..nt.saturating_sub(1) {
        let now = sum(gait.iter().filter_map(|row| row[k]));
        let next = sum(gait.iter().filter_map(|row| row[k + 1]));
        if !next.is_empty() {
            m.add_constraint(
                format!("no_empty[{}]", k + 1),
                (next - (n as f64) * now).leq(0.0),
            )?;
        }
    }
    Ok(())
}

/// S15: every step of a block swings after all steps of the previous block, and at least two
/// phases after the same leg's previous step.
fn block_order(m: &mut Model, phase: &[LinExpr], n: usize, nf: usize) -> Result<(), PlannerError> {
    for i in n..nf {
        let j = n + i;
        let block_start = (i / n - 1) * n;
        for ip in block_start..block_start + n {
            m.add_constraint(
                format!("order[{j},{}]", n + ip),
                (phase[i].clone() - phase[ip].clone()).geq(1.0),
            )?;
        }
        m.add_constraint(
            format!("gap[{j}]"),
            (phase[i].clone() - phase[i - n].clone()).geq(2.0),
        )?;
    }
    Ok(())
}

/// S16: per block and phase, no forbidden group (beyond pairs) and no forbidden pair swings
/// together.
fn swing_exclusions(
    m: &mut Model,
    robot: &Robot,
    gait: &[Vec<Option<Var>>],
    nf: usize,
) -> Result<(), PlannerError> {
    let n = robot.legs.len();
    let (blocks, nt) = (nf / n, nf);
    // S16 beyond pairs: a group whose pairs may all swing together but which is not allowed as a
    // whole (overlapping swing sets) gets `Σ_{l∈G} T_lk ≤ |G| − 1`.
    let groups = minimal_forbidden_groups(robot);
    for blk in 0..blocks {
        for g in &groups {
            for k in 0..nt {
                let ts: Option<Vec<Var>> = g.iter().map(|&l| gait[blk * n + l][k]).collect();
                if let Some(ts) = ts {
                    let name = g
                        .iter()
                        .map(|&l| (n + blk * n + l).to_string())
                        .collect::<Vec<_>>()
                        .join(",");
                    m.add_constraint(
                        format!("swing_group[{name},{}]", k + 1),
                        sum(ts.iter().copied()).leq(g.len() as f64 - 1.0),
                    )?;
                }
            }
        }
    }
    for blk in 0..blocks {
        for &(a, bb) in &robot.forbidden_pairs() {
            let (ia, ib) = (blk * n + a, blk * n + bb);
            for k in 0..nt {
                if let (Some(ta), Some(tb)) = (gait[ia][k], gait[ib][k]) {
                    m.add_constraint(
                        format!("swing[{},{},{}]", n + ia, n + ib, k + 1),
                        (ta + tb).leq(1.0),
                    )?;
                }
            }
        }
    }
    Ok(())
}

/// S18: β = T·δ (exact products), σ_k = Σ_i β_ik, and the terrain cost q_d Σ σ_k².
fn matrix_terrain_cost(
    m: &mut Model,
    robot: &Robot,
    gait: &[Vec<Option<Var>>],
    delta: &[Var],
    s: &ContactSettings,
    fm: ContactFormulation,
) -> Result<QuadExpr, PlannerError> {
    let n = robot.legs.len();
    let nt = gait.len();
    let max_group = max_swing_group(robot);
    let mut beta_by_phase: Vec<Vec<Var>> = vec![Vec::new(); nt];
    for (i, row) in gait.iter().enumerate() {
        let j = n + i;
        let mut betas = Vec::new();
        for k in 0..nt {
            if let Some(t) = row[k] {
                let b = m.add_product(format!("beta[{j},{}]", k + 1), t, delta[i])?;
                beta_by_phase[k].push(b);
                betas.push(b);
            }
        }
        if fm.beta_sum_equality {
            m.add_constraint(
                format!("beta_sum[{j}]"),
                (sum(betas.iter().copied()) - delta[i]).equals(0.0),
            )?;
        }
    }
    let mut cost = QuadExpr::new();
    for (k, betas) in beta_by_phase.iter().enumerate() {
        if betas.is_empty() {
            continue;
        }
        let sigma = sum(betas.iter().copied());
        if fm.exact_terrain_square {
            let tau =
                m.add_integer_square(format!("tau[{}]", k + 1), sigma, 0.0, max_group as f64)?;
            cost += s.terrain_weight * tau;
        } else {
            cost += s.terrain_weight * square(sigma);
        }
    }
    Ok(cost)
}

/// The per-block swing-pattern encoding (Decision 8): one binary per movable block and admissible
/// ordered partition of its legs into swing groups. A step's phase is its block's start phase
/// `S_β` plus its group's position; consecutive blocks may not swing a leg in adjacent phases; the
/// terrain cost `q_d Σ_g (Σ_{ℓ∈g} δ_ℓ)² = q_d (Σ_ℓ δ_ℓ + 2 Σ_{a<b same group} δ_a δ_b)` is exact,
/// with `w_ab ≥ Q_ab + δ_a + δ_b − 2`, `w_ab ≥ 0` for the product of the pair's "same group"
/// indicator `Q_ab` and the two δ (exact at integer points because `w_ab` is minimised).
fn pattern_gait(
    m: &mut Model,
    robot: &Robot,
    nf: usize,
    delta: &[Var],
    s: &ContactSettings,
    first: &FirstPhase<'_>,
) -> Result<GaitTerms, PlannerError> {
    let n = robot.legs.len();
    let blocks = nf / n;
    let patterns =
        swing_patterns(robot, MAX_PATTERNS).ok_or_else(|| PlannerError::InvalidField {
            field: "robot.swing_sets".into(),
            message: format!(
                "more than {MAX_PATTERNS} swing patterns per block: use the matrix gait encoding"
            ),
        })?;
    let nt = nf as f64;
    let mut phase: Vec<LinExpr> = vec![LinExpr::new(); nf];
    let mut cost = QuadExpr::new();
    let mut prev_end: Option<LinExpr> = None;
    let (mut starts, mut selections) = (Vec::with_capacity(blocks), Vec::with_capacity(blocks));
    for blk in 0..blocks {
        let b1 = blk + 1;
        let start = m.integer(format!("S[{b1}]"), 1.0, nt)?;
        let sel = pattern_selection(m, &patterns, blk, first)?;
        if blk == 0 {
            m.add_constraint("first", LinExpr::from(start).equals(1.0))?;
        }
        for l in 0..n {
            let i = blk * n + l;
            let offset = sum(patterns.iter().zip(&sel).filter_map(|(pat, v)| {
                let g = pat.iter().position(|grp| grp.contains(&l)).unwrap_or(0);
                v.map(|v| g as f64 * v)
            }));
            phase[i] = LinExpr::from(start) + offset;
        }
        let length = sum(patterns
            .iter()
            .zip(&sel)
            .filter_map(|(pat, v)| v.map(|v| pat.len() as f64 * v)));
        if let Some(end) = prev_end.take() {
            m.add_constraint(
                format!("order[{b1}]"),
                (LinExpr::from(start) - end).geq(0.0),
            )?;
            for l in 0..n {
                let i = blk * n + l;
                m.add_constraint(
                    format!("gap[{}]", n + i),
                    (phase[i].clone() - phase[i - n].clone()).geq(2.0),
                )?;
            }
        }
        prev_end = Some(LinExpr::from(start) + length);
        // Terrain cost of the block.
        cost += s.terrain_weight * sum((0..n).map(|l| delta[blk * n + l]));
        let block_delta = &delta[blk * n..blk * n + n];
        pattern_pair_costs(m, &mut cost, &patterns, &sel, blk, block_delta, s)?;
        starts.push(start);
        selections.push(sel);
    }
    Ok(GaitTerms {
        phase,
        cost,
        vars: GaitVars::Patterns {
            start: starts,
            select: selections,
            patterns,
        },
    })
}

/// The selection binaries `P[b, p]` of block `blk` (`None` for the first block's patterns the
/// first phase excludes) and their row `Σ_p P[b, p] = 1`.
fn pattern_selection(
    m: &mut Model,
    patterns: &[Vec<Vec<usize>>],
    blk: usize,
    first: &FirstPhase<'_>,
) -> Result<Vec<Option<Var>>, PlannerError> {
    let (last_swing, first) = (first.last_swing, first.rule);
    let b1 = blk + 1;
    let sel: Vec<Option<Var>> = patterns
        .iter()
        .enumerate()
        .map(|(p, pat)| {
            // First plan: the first group obeys the first-phase rule (FirstSwing). Later
            // plans: no leg that swung last in the previous plan is in the first group (S15
            // across plans).
            let excluded = if last_swing.is_empty() {
                first.is_some_and(|r| !r.allows(&pat[0]))
            } else {
                pat[0].iter().any(|l| last_swing.contains(l))
            };
            if blk == 0 && excluded {
                Ok(None)
            } else {
                m.binary(format!("P[{b1},{p}]")).map(Some)
            }
        })
        .collect::<Result<_, modeling::ModelError>>()?;
    m.add_constraint(
        format!("pattern_one[{b1}]"),
        sum(sel.iter().flatten().copied()).equals(1.0),
    )?;
    Ok(sel)
}

/// Block `blk`'s pair terms of the terrain cost (`block_delta`: the block's δ): per pair of legs
/// that may share a group, `w_ab` with `w_ab ≥ Q_ab + δ_a + δ_b − 2`, adding `2 q_d w_ab` to `cost`.
fn pattern_pair_costs(
    m: &mut Model,
    cost: &mut QuadExpr,
    patterns: &[Vec<Vec<usize>>],
    sel: &[Option<Var>],
    blk: usize,
    block_delta: &[Var],
    s: &ContactSettings,
) -> Result<(), PlannerError> {
    let n = block_delta.len();
    for a in 0..n {
        for b in a + 1..n {
            let same = sum(patterns.iter().zip(sel).filter_map(|(pat, v)| {
                let together = pat.iter().any(|g| g.contains(&a) && g.contains(&b));
                if together {
                    *v
                } else {
                    None
                }
            }));
            if same.is_empty() {
                continue;
            }
            let (ja, jb) = (n + blk * n + a, n + blk * n + b);
            let w = m.continuous(format!("pair[{ja},{jb}]"), 0.0, 1.0)?;
            m.add_constraint(
                format!("pair[{ja},{jb}]"),
                (LinExpr::from(w) - same - block_delta[a] - block_delta[b]).geq(-2.0),
            )?;
            *cost += 2.0 * s.terrain_weight * w;
        }
    }
    Ok(())
}

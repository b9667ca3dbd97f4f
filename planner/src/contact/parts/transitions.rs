//! The `region_transitions` part: an extended formulation of the region changes of each leg
//! (with region pruning; off by default, `ContactFormulation::region_transitions`).
//!
//! For a movable step `j` and the same leg's previous step `j − n`, with kept regions `R_j`,
//! `R_{j−n}` and their clipped boxes `B_r = X_r × Y_r × Z_r` ([`StepReach::boxes`](crate::contact::StepReach::boxes)), a
//! continuous `y[j,r',r] ∈ [0, 1]` stands for the product `H_{j−n,r'} H_{j,r}` on every pair the
//! robot can make in one step:
//!
//! - `|x_j − x_{j−n}|, |y_j − y_{j−n}| ≤ l + d` (S9 of step `j − n` and S10 of step `j` share
//!   `r^nom_{j−n}`) and `|z_j − z_{j−n}| ≤ Δz_max` (S12), so a pair whose boxes are farther
//!   apart on an axis gets no `y`;
//! - transport rows `Σ_r y[j,r',r] = H_{j−n,r'}` and `Σ_{r'} y[j,r',r] = H_{j,r}`;
//! - `δ_j ≥ Σ_{(r',r) apart} y[j,r',r]` over the pairs whose heights are farther apart than the
//!   S17 threshold (the same test as `height_link`);
//! - displacement rows per axis `a ∈ {x, y, z}`, with the one-step limits `D_x = D_y = l + d`
//!   and `D_z = Δz_max`:
//!   `Σ y·max(−D_a, lo_a(r) − hi_a(r')) ≤ a_j − a_{j−n} ≤ Σ y·min(D_a, hi_a(r) − lo_a(r'))`.
//!
//! At an integer point exactly one `y` is 1 (the pair taken), so every row holds: the rows are
//! valid and the optimum is unchanged (test `region_transitions_keep_the_optimum`). They imply the
//! `height_link` rows and are much tighter on many-region terrains, where fractional region
//! binaries otherwise split a foot between "stay on this stone" and "step to the next one"
//! without paying the height change; the price is one column per pair (solvers/BENCHMARKS.md,
//! "Region transitions").
//!
//! A side with one region has the constant `H = 1`, so its pairs need no column (`y` is the other
//! side's `H`), and the other side's regions that pair with nothing get `H = 0`
//! (`transition_unreachable`); when both sides have one region only the δ row remains (`δ_j ≥ 1`
//! when they are apart). For the first block (previous foot fixed in the start stance) the
//! aggregated `δ_j ≥ Σ_{r apart from the start foot} H_{j,r}` is added, with no displacement rows
//! (S9 does not hold for the start stance; the step's bounds already give them). A step pair with
//! no admissible pair at all gets no rows: the model's own S9/S10 rows make it infeasible.
//!
//! Like region pruning, whose boxes it uses, the part assumes S7 and S9–S12 stay in the model (a
//! customisation removing them must leave it off), and a `regions` part that declares the region
//! binaries of the pruned lists; any other layout is an error naming the step, never a panic.

use super::context::{ContactContext, ContactPart};
use super::terrain::heights_apart_beyond;
use crate::contact::reachability::{Interval, Reachability, REACH_TOL};
use crate::error::PlannerError;
use modeling::{sum, LinExpr, LinearConstraint};

/// The `region_transitions` rows (module docs); `enabled = false` declares nothing.
pub struct RegionTransitionPart {
    /// Whether to add the rows (the formulation's `region_transitions`).
    pub enabled: bool,
}

/// One side of a step pair: each kept region's `H` (a binary, or the constant 1 for a single
/// region) and its clipped box.
struct Side {
    h: Vec<LinExpr>,
    boxes: Vec<[Interval; 3]>,
}

/// A named row of the part.
type Row = (String, LinearConstraint);

/// The thresholds of the rows: the S17 height threshold and the one-step limits per axis.
struct Limits {
    height: f64,
    step: [f64; 3],
}

impl Limits {
    fn apart(&self, a: Interval, b: Interval) -> bool {
        a.gap(b) > self.height
    }
}

impl ContactPart for RegionTransitionPart {
    fn name(&self) -> &str {
        "region_transitions"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let Some(rc) = cx.reach.as_ref().filter(|_| self.enabled) else {
            return Ok(());
        };
        let sides = (0..cx.steps())
            .map(|i| side(cx, rc, i))
            .collect::<Result<Vec<_>, _>>()?;
        let robot = cx.input.robot;
        let reach = robot.reach_half_side + robot.shape_half_side + REACH_TOL;
        let lim = Limits {
            height: heights_apart_beyond(cx.input.settings),
            step: [reach, reach, robot.max_step_height_change + REACH_TOL],
        };
        let n = cx.legs();
        let mut rows: Vec<Row> = Vec::new();
        for (i, cur) in sides.iter().enumerate() {
            if i < n {
                rows.extend(first_block_row(cx, i, cur, &lim)?);
                continue;
            }
            let prev = &sides[i - n];
            let pairs: Vec<(usize, usize)> = (0..prev.h.len())
                .flat_map(|a| (0..cur.h.len()).map(move |b| (a, b)))
                .filter(|&(a, b)| {
                    (0..3).all(|ax| prev.boxes[a][ax].gap(cur.boxes[b][ax]) <= lim.step[ax])
                })
                .collect();
            if pairs.is_empty() {
                continue;
            }
            let y = pair_columns(cx, i, prev, cur, &pairs)?;
            rows.extend(pair_rows(cx, i, [prev, cur], &pairs, &y, &lim)?);
        }
        for (name, row) in rows {
            cx.model.add_constraint(name, row)?;
        }
        Ok(())
    }
}

/// The regions of movable step `i` as a [`Side`].
fn side(cx: &ContactContext, rc: &Reachability, i: usize) -> Result<Side, PlannerError> {
    let (vars, ids) = cx.regions_of(i)?;
    let layout = |message: String| PlannerError::InvalidField {
        field: "formulation".into(),
        message: format!(
            "part `region_transitions`, movable step {i}: {message}; it needs the region \
             binaries of the pruned region lists (the standard `regions` or `RegionHullPart`)"
        ),
    };
    let st = rc
        .steps
        .get(i)
        .ok_or_else(|| layout("the reachability has no entry for it".into()))?;
    let binaries_fit = vars.len() == ids.len() || (vars.is_empty() && ids.len() == 1);
    if st.regions != ids || st.boxes.len() != ids.len() || !binaries_fit {
        return Err(layout(format!(
            "{} binaries for the regions {ids:?}, reachability keeps {:?}",
            vars.len(),
            st.regions
        )));
    }
    let h = if vars.is_empty() {
        vec![LinExpr::constant(1.0)]
    } else {
        vars.iter().map(|&v| LinExpr::from(v)).collect()
    };
    Ok(Side {
        h,
        boxes: st.boxes.clone(),
    })
}

/// First block (the previous foot fixed in the start stance): `δ_j ≥ Σ_{r apart} H_{j,r}`.
fn first_block_row(
    cx: &ContactContext,
    i: usize,
    cur: &Side,
    lim: &Limits,
) -> Result<Option<Row>, PlannerError> {
    let z0 = cx.input.start[i][2];
    let start = Interval { lo: z0, hi: z0 };
    let apart: Vec<usize> = (0..cur.h.len())
        .filter(|&k| lim.apart(cur.boxes[k][2], start))
        .collect();
    if apart.is_empty() {
        return Ok(None);
    }
    let changed = sum(apart.into_iter().map(|k| cur.h[k].clone()));
    let j = cx.legs() + i;
    let row = (LinExpr::from(cx.delta(i)?) - changed).geq(0.0);
    Ok(Some((format!("transition_delta[{j}]"), row)))
}

/// The `y` of every pair: new columns when both sides have binaries, else the other side's `H`.
fn pair_columns(
    cx: &mut ContactContext,
    i: usize,
    prev: &Side,
    cur: &Side,
    pairs: &[(usize, usize)],
) -> Result<Vec<LinExpr>, PlannerError> {
    let n = cx.legs();
    if prev.h.len() < 2 {
        return Ok(pairs.iter().map(|&(_, b)| cur.h[b].clone()).collect());
    }
    if cur.h.len() < 2 {
        return Ok(pairs.iter().map(|&(a, _)| prev.h[a].clone()).collect());
    }
    let names: Vec<String> = pairs
        .iter()
        .map(|&(a, b)| {
            format!(
                "y[{},{},{}]",
                n + i,
                cx.region_ids[i - n][a],
                cx.region_ids[i][b]
            )
        })
        .collect();
    let mut y = Vec::with_capacity(pairs.len());
    for name in names {
        y.push(LinExpr::from(cx.model.continuous(name, 0.0, 1.0)?));
    }
    Ok(y)
}

/// The transport rows (both sides with binaries), the δ row and the displacement rows of step
/// `i` and its previous step (`sides = [previous, current]`).
fn pair_rows(
    cx: &ContactContext,
    i: usize,
    sides: [&Side; 2],
    pairs: &[(usize, usize)],
    y: &[LinExpr],
    lim: &Limits,
) -> Result<Vec<Row>, PlannerError> {
    let [prev, cur] = sides;
    let n = cx.legs();
    let j = n + i;
    let mut rows = Vec::new();
    let flow = |pick: &dyn Fn(&(usize, usize)) -> bool| {
        sum(pairs
            .iter()
            .zip(y)
            .filter(|(p, _)| pick(p))
            .map(|(_, e)| e.clone()))
    };
    let (multi_prev, multi_cur) = (prev.h.len() >= 2, cur.h.len() >= 2);
    if multi_prev && multi_cur {
        for (a, h) in prev.h.iter().enumerate() {
            let r = cx.region_ids[i - n][a];
            let row = (flow(&|p| p.0 == a) - h.clone()).equals(0.0);
            rows.push((format!("transition_from[{j},{r}]"), row));
        }
        for (b, h) in cur.h.iter().enumerate() {
            let r = cx.region_ids[i][b];
            let row = (flow(&|p| p.1 == b) - h.clone()).equals(0.0);
            rows.push((format!("transition_to[{j},{r}]"), row));
        }
    } else if multi_prev || multi_cur {
        // The single side's H is 1: a region of the other side that pairs with nothing is out.
        let (other, ids, of) = if multi_prev {
            (prev, &cx.region_ids[i - n], 0)
        } else {
            (cur, &cx.region_ids[i], 1)
        };
        for (k, h) in other.h.iter().enumerate() {
            if !pairs.iter().any(|p| [p.0, p.1][of] == k) {
                let row = h.clone().equals(0.0);
                rows.push((format!("transition_unreachable[{j},{}]", ids[k]), row));
            }
        }
    }
    let apart = |p: &(usize, usize)| lim.apart(prev.boxes[p.0][2], cur.boxes[p.1][2]);
    if pairs.iter().any(apart) {
        let row = (LinExpr::from(cx.delta(i)?) - flow(&apart)).geq(0.0);
        rows.push((format!("transition_delta[{j}]"), row));
    }
    if !multi_prev && !multi_cur {
        return Ok(rows);
    }
    let (now, before) = (cx.foot(j)?, cx.foot(j - n)?);
    for (ax, tag) in ["x", "y", "z"].into_iter().enumerate() {
        let step = now[ax].clone() - before[ax].clone();
        let (mut lo, mut hi) = (LinExpr::new(), LinExpr::new());
        for (&(a, b), e) in pairs.iter().zip(y) {
            let (p, c) = (prev.boxes[a][ax], cur.boxes[b][ax]);
            lo += e.clone() * (c.lo - p.hi).max(-lim.step[ax]);
            hi += e.clone() * (c.hi - p.lo).min(lim.step[ax]);
        }
        let name = format!("transition_step[{j}].{tag}");
        rows.push((format!("{name}.lo"), (step.clone() - lo).geq(0.0)));
        rows.push((format!("{name}.hi"), (step - hi).leq(0.0)));
    }
    Ok(rows)
}

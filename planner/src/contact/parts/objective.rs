//! The `objective` part: J₁ of FORMULATION.md §2.4 — the goal term of the last block, the
//! relative terms (trunk motion `p_j − p_{j−n}` with the `trunk` part's `p`, feet about their
//! nominal points, yaw change), `q_t Σ t` and the gait part's terrain term.

use super::context::{ContactContext, ContactPart};
use crate::error::PlannerError;
use modeling::{square, sum, QuadExpr};

/// J₁ (§2.4), added to the context's objective (the parts' terms are minimised together).
pub struct ObjectivePart;

impl ContactPart for ObjectivePart {
    fn name(&self) -> &str {
        "objective"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let input = cx.input;
        let s = input.settings;
        let n = cx.legs();
        let w = s.goal_weights;
        let mut obj: QuadExpr = cx.terrain_cost().clone();
        let last = cx.blocks();
        for l in 0..n {
            let pos = cx.foot(last * n + l)?;
            let g = input.goal[l];
            obj += w[0] * square(pos[0].clone() - g[0])
                + w[1] * square(pos[1].clone() - g[1])
                + w[2] * square(pos[2].clone() - g[2]);
            obj += w[3] * square(cx.yaw(last)? - input.goal_yaw);
        }
        let qr = s.relative_weight;
        for i in 0..cx.steps() {
            let j = n + i;
            let (b, l) = (j / n, j % n);
            let own = cx.nominal_foot(b, l)?;
            let (now, before) = (cx.trunk_at(j)?, cx.trunk_at(j - n)?);
            let pos = cx.foot(j)?;
            obj += qr * square(now[0].clone() - before[0].clone());
            obj += qr * square(now[1].clone() - before[1].clone());
            // Decision 1: the same r_nom index for x and y.
            obj += qr * square(pos[0].clone() - own[0].clone());
            obj += qr * square(pos[1].clone() - own[1].clone());
            obj += qr * square(cx.yaw(b)? - cx.yaw(b - 1)?);
        }
        let phases = (0..cx.steps())
            .map(|i| cx.phase(i))
            .collect::<Result<Vec<_>, _>>()?;
        obj += s.time_weight * sum(phases);
        cx.add_objective(obj);
        Ok(())
    }
}

/// The change of [`ObjectivePart`]'s goal term when the goal moves from `from` to `to` (goal
/// feet, one `[x, y, z]` per leg, and goal yaw) in a declared model `cm`: for each coordinate
/// `w (v − g')² − w (v − g)² = −2w (g' − g) v + w (g'² − g²)`, a linear expression, so a kept
/// model follows a moving goal without being declared again (the replanner's kept model).
pub(crate) fn goal_term_shift(
    cm: &crate::contact::model::ContactModel,
    weights: [f64; 4],
    from: (&[[f64; 3]], f64),
    to: (&[[f64; 3]], f64),
) -> Result<modeling::LinExpr, PlannerError> {
    let n = cm.legs;
    let blocks = cm.steps / n;
    let shift = |v: modeling::Var, w: f64, g0: f64, g1: f64| {
        modeling::LinExpr::from(v) * (-2.0 * w * (g1 - g0)) + w * (g1 * g1 - g0 * g0)
    };
    let missing = || PlannerError::InvalidField {
        field: "goal".into(),
        message: format!("the kept model has no goal term for {n} legs"),
    };
    if blocks == 0 || from.0.len() != n || to.0.len() != n {
        return Err(missing());
    }
    let mut delta = modeling::LinExpr::new();
    for l in 0..n {
        let pos = cm.feet.get((blocks - 1) * n + l).ok_or_else(missing)?;
        for k in 0..3 {
            delta += shift(pos[k], weights[k], from.0[l][k], to.0[l][k]);
        }
        let yaw = *cm.yaw.get(blocks - 1).ok_or_else(missing)?;
        delta += shift(yaw, weights[3], from.1, to.1);
    }
    Ok(delta)
}

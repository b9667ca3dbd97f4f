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

//! The `reachability`, `footholds`, `trunk` and `reach_shape` parts: the region-pruning
//! analysis, the foot variables with their bounds (FORMULATION.md S1), the trunk position of
//! every step (S7) and the shape and reach boxes about the nominal feet (S8–S10).

use super::context::{ContactContext, ContactPart};
use crate::contact::reachability::Reachability;
use crate::error::PlannerError;

/// The per-step reachability analysis behind region pruning ([`Reachability`]); declares no
/// rows. `enabled: false` (or removing the part) keeps every region for every step and the
/// bounds of the whole map.
pub struct ReachabilityPart {
    /// Whether to analyse (the formulation's `region_pruning`).
    pub enabled: bool,
}

impl ContactPart for ReachabilityPart {
    fn name(&self) -> &str {
        "reachability"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        if self.enabled {
            let analysis = Reachability::analyse(cx.input, cx.yaw_grid()?)?;
            cx.reach = Some(analysis);
        }
        Ok(())
    }
}

/// S1: position variables `f[j]` of the movable steps, bounded by the step's reachable
/// regions (with pruning) or by the regions' bounding box; the initial stance is data.
pub struct FootholdPart;

impl ContactPart for FootholdPart {
    fn name(&self) -> &str {
        "footholds"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let n = cx.legs();
        let map = cx.map_bounds();
        for i in 0..cx.steps() {
            let j = n + i;
            let [bx, by, bz] = match &cx.reach {
                Some(rc) => {
                    let st = &rc.steps[i];
                    [st.x, st.y, st.z]
                }
                None => map,
            };
            let x = cx.model.continuous(format!("f[{j}].x"), bx.lo, bx.hi)?;
            let y = cx.model.continuous(format!("f[{j}].y"), by.lo, by.hi)?;
            let z = cx.model.continuous(format!("f[{j}].z"), bz.lo, bz.hi)?;
            cx.feet.push([x, y, z]);
            cx.pos.push([x.into(), y.into(), z.into()]);
        }
        Ok(())
    }
}

/// S7, the code's trunk: `p_j` = the centroid of the footholds of step `j`'s block (the same for
/// the `n` steps of a block; block 0 is the start stance), `p_j = (1/n) Σ_{j' ∈ b(j)} f_{j',xy}`.
/// Affine in the feet, so it declares no variable and no row; it records `p_j` for
/// [`ContactContext::trunk_at`]. Region pruning's analysis assumes this trunk.
pub struct TrunkPart;

impl ContactPart for TrunkPart {
    fn name(&self) -> &str {
        "trunk"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let n = cx.legs();
        let trunk = (0..n + cx.steps())
            .map(|j| cx.trunk(j / n))
            .collect::<Result<Vec<_>, _>>()?;
        cx.set_trunk(trunk);
        Ok(())
    }
}

/// S9 (shape box about the step's own nominal foot `r_nom_j`) and S10 (reach box about the same
/// leg's previous nominal foot `r_nom_{j−n}`), both from the `trunk` part's `p` (S8). Region
/// pruning assumes these rows: a formulation without them must turn pruning off.
pub struct ReachShapePart;

impl ContactPart for ReachShapePart {
    fn name(&self) -> &str {
        "reach_shape"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let robot = cx.input.robot;
        let n = cx.legs();
        for i in 0..cx.steps() {
            let j = n + i;
            let (b, l) = (j / n, j % n);
            let own = cx.nominal_foot(b, l)?;
            let prev = cx.nominal_foot(b - 1, l)?;
            let pos = cx.foot(j)?;
            for (axis, tag) in [(0, "x"), (1, "y")] {
                cx.model.add_constraint(
                    format!("shape[{j}].{tag}"),
                    (pos[axis].clone() - own[axis].clone())
                        .in_range(-robot.shape_half_side, robot.shape_half_side),
                )?;
                cx.model.add_constraint(
                    format!("reach[{j}].{tag}"),
                    (pos[axis].clone() - prev[axis].clone())
                        .in_range(-robot.reach_half_side, robot.reach_half_side),
                )?;
            }
        }
        Ok(())
    }
}

//! The `regions` part: every movable foot on one safe region (FORMULATION.md S13), by `modeling`
//! implications on region binaries `H[j,r]`, and the `region_box` valid rows of region pruning.

use super::context::{ContactContext, ContactPart};
use crate::error::PlannerError;
use crate::scenario::Region;
use modeling::{sum, Activation, LinExpr, Model, ModelError, Var};

/// The rows of a step `j` with one reachable region `r`: the foot `[x, y, z]` in its polygon and
/// on its plane, as plain constraints.
pub(super) fn single_region_rows(
    m: &mut Model,
    j: usize,
    r: usize,
    reg: &Region,
    foot: [Var; 3],
) -> Result<(), ModelError> {
    let [x, y, z] = foot;
    for (e, hs) in reg.halfspaces().iter().enumerate() {
        m.add_constraint(
            format!("region[{j},{r}].e[{e}]"),
            (hs.a[0] * x + hs.a[1] * y).leq(hs.b),
        )?;
    }
    let nrm = reg.normal();
    m.add_constraint(
        format!("region[{j},{r}].plane"),
        (nrm[0] * x + nrm[1] * y + nrm[2] * z).equals(reg.plane_offset()),
    )?;
    Ok(())
}

/// Step `j`'s region binaries `H[j,r]` (one per region of `ids`) and `Σ_r H[j,r] = 1`.
pub(super) fn region_binaries(
    m: &mut Model,
    j: usize,
    ids: &[usize],
) -> Result<Vec<Var>, ModelError> {
    let h = ids
        .iter()
        .map(|r| m.binary(format!("H[{j},{r}]")))
        .collect::<Result<Vec<_>, _>>()?;
    m.add_constraint(
        format!("region_one[{j}]"),
        sum(h.iter().copied()).equals(1.0),
    )?;
    Ok(h)
}

/// S13: `Σ_r H[j,r] = 1` and `H[j,r] ⇒` (the foot in region `r`'s polygon and on its plane).
/// With pruning a step gets binaries only for its reachable regions, and a step with a single
/// one gets that region's rows as plain constraints. `box_rows` adds
/// `Σ_r H_r x_r^lo ≤ x_j ≤ Σ_r H_r x_r^hi` (and y, z) from the reachable regions' boxes.
pub struct RegionPart {
    /// Whether to add the `region_box` rows (with pruning only).
    pub box_rows: bool,
}

impl ContactPart for RegionPart {
    fn name(&self) -> &str {
        "regions"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let n = cx.legs();
        let regions = cx.input.regions;
        for i in 0..cx.steps() {
            let j = n + i;
            let ids: Vec<usize> = match &cx.reach {
                Some(rc) => rc.steps[i].regions.clone(),
                None => (0..regions.len()).collect(),
            };
            let [x, y, z] = cx.foot_vars(i)?;
            let m = &mut cx.model;
            if cx.reach.is_some() && ids.len() == 1 {
                single_region_rows(m, j, ids[0], &regions[ids[0]], [x, y, z])?;
                cx.region.push(Vec::new());
                cx.region_ids.push(ids);
                continue;
            }
            let h = region_binaries(m, j, &ids)?;
            if let (Some(rc), true) = (&cx.reach, self.box_rows) {
                let boxes = &rc.steps[i].boxes;
                for (axis, (tag, v)) in [("x", x), ("y", y), ("z", z)].into_iter().enumerate() {
                    let lo = sum(h.iter().zip(boxes).map(|(&hk, b)| b[axis].lo * hk));
                    let hi = sum(h.iter().zip(boxes).map(|(&hk, b)| b[axis].hi * hk));
                    m.add_constraint(
                        format!("region_box[{j}].{tag}.lo"),
                        (LinExpr::from(v) - lo).geq(0.0),
                    )?;
                    m.add_constraint(
                        format!("region_box[{j}].{tag}.hi"),
                        (LinExpr::from(v) - hi).leq(0.0),
                    )?;
                }
            }
            for (k, &r) in ids.iter().enumerate() {
                let reg = &regions[r];
                for (e, hs) in reg.halfspaces().iter().enumerate() {
                    m.add_implication(
                        format!("region[{j},{r}].e[{e}]"),
                        h[k],
                        Activation::OnOne,
                        (hs.a[0] * x + hs.a[1] * y).leq(hs.b),
                    )?;
                }
                let nrm = reg.normal();
                m.add_implication(
                    format!("region[{j},{r}].plane"),
                    h[k],
                    Activation::OnOne,
                    (nrm[0] * x + nrm[1] * y + nrm[2] * z).equals(reg.plane_offset()),
                )?;
            }
            cx.region.push(h);
            cx.region_ids.push(ids);
        }
        Ok(())
    }
}

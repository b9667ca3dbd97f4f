//! The `regions` part in the convex-hull (extended, Balas) encoding: S13 with one copy of the
//! foot position per region instead of big-M implications.
//!
//! For movable step `j` with regions `R_j` (at least two) and binaries `H[j,r]`:
//!
//! ```text
//! x_j = Σ_r x_r,  y_j = Σ_r y_r,  z_j = Σ_r z_r,          Σ_r H[j,r] = 1,
//! a_e·(x_r, y_r) ≤ b_e H[j,r]          (every edge e of region r's polygon),
//! n_r·(x_r, y_r, z_r) = d_r H[j,r]     (region r's plane),
//! lo_r H[j,r] ≤ (x_r, y_r, z_r) ≤ hi_r H[j,r]   (region r's box),
//! ```
//!
//! With `H[j,r] = 1` the copy `(x_r, y_r, z_r)` is the foot, on region `r`; with `H[j,r] = 0`
//! the box rows make it zero. The feasible set of `(x_j, y_j, z_j, H)` with `H` relaxed to
//! `[0, 1]` is the convex hull of the union of the regions (each paired with its unit vector
//! `H`), the tightest convex relaxation of S13; the big-M encoding (`regions.rs`) is weaker.
//! The boxes are the reachable boxes of region pruning ([`StepReach::boxes`]) or, without it,
//! the bounding boxes of the polygons. A step with a single reachable region gets that region's
//! rows as plain constraints, as in the big-M part.
//!
//! [`StepReach::boxes`]: crate::contact::StepReach::boxes

use super::context::{ContactContext, ContactPart};
use super::regions::{region_binaries, single_region_rows};
use crate::contact::reachability::{bounding_box, Interval};
use crate::error::PlannerError;
use crate::scenario::Region;
use modeling::{sum, LinExpr, Model, ModelError, Var};

/// S13 in the convex-hull encoding (module docs).
pub struct RegionHullPart;

/// Region `r`'s copy `(x_r, y_r, z_r)` of step `j`'s foot with its rows (module docs): the box
/// `b` scaled by `hk`, the polygon's edges and the plane scaled by `hk`.
fn region_copy(
    m: &mut Model,
    j: usize,
    r: usize,
    reg: &Region,
    b: &[Interval; 3],
    hk: Var,
) -> Result<[Var; 3], ModelError> {
    let mut c = [hk; 3];
    for (axis, tag) in ["x", "y", "z"].into_iter().enumerate() {
        let (lo, hi) = (b[axis].lo.min(0.0), b[axis].hi.max(0.0));
        let v = m.continuous(format!("hull[{j},{r}].{tag}"), lo, hi)?;
        m.add_constraint(
            format!("hull[{j},{r}].{tag}.lo"),
            (LinExpr::from(v) - b[axis].lo * hk).geq(0.0),
        )?;
        m.add_constraint(
            format!("hull[{j},{r}].{tag}.hi"),
            (LinExpr::from(v) - b[axis].hi * hk).leq(0.0),
        )?;
        c[axis] = v;
    }
    let [x, y, z] = c;
    for (e, hs) in reg.halfspaces().iter().enumerate() {
        m.add_constraint(
            format!("region[{j},{r}].e[{e}]"),
            (hs.a[0] * x + hs.a[1] * y - hs.b * hk).leq(0.0),
        )?;
    }
    let nrm = reg.normal();
    m.add_constraint(
        format!("region[{j},{r}].plane"),
        (nrm[0] * x + nrm[1] * y + nrm[2] * z - reg.plane_offset() * hk).equals(0.0),
    )?;
    Ok(c)
}

impl ContactPart for RegionHullPart {
    fn name(&self) -> &str {
        "regions"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let n = cx.legs();
        let regions = cx.input.regions;
        for i in 0..cx.steps() {
            let j = n + i;
            let (ids, boxes): (Vec<usize>, Vec<[Interval; 3]>) = match &cx.reach {
                Some(rc) => (rc.steps[i].regions.clone(), rc.steps[i].boxes.clone()),
                None => (
                    (0..regions.len()).collect(),
                    regions.iter().map(|r| bounding_box(r.vertices())).collect(),
                ),
            };
            let foot = cx.foot_vars(i)?;
            let m = &mut cx.model;
            if ids.len() == 1 {
                single_region_rows(m, j, ids[0], &regions[ids[0]], foot)?;
                cx.region.push(Vec::new());
                cx.region_ids.push(ids);
                continue;
            }
            let h = region_binaries(m, j, &ids)?;
            let mut copies: Vec<[Var; 3]> = Vec::with_capacity(ids.len());
            for (k, &r) in ids.iter().enumerate() {
                copies.push(region_copy(m, j, r, &regions[r], &boxes[k], h[k])?);
            }
            for (axis, tag) in ["x", "y", "z"].into_iter().enumerate() {
                let total = sum(copies.iter().map(|c| c[axis]));
                m.add_constraint(
                    format!("hull[{j}].{tag}"),
                    (LinExpr::from(foot[axis]) - total).equals(0.0),
                )?;
            }
            cx.region.push(h);
            cx.region_ids.push(ids);
        }
        Ok(())
    }
}

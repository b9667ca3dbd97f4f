//! The `terrain` and `height_links` parts: the step height bound and the height-change
//! indicators of the terrain heuristic (FORMULATION.md S12, S17), and the `height_link` valid
//! rows of region pruning.

use super::context::{ContactContext, ContactPart};
use crate::contact::reachability::{Interval, REACH_TOL};
use crate::error::PlannerError;
use crate::scenario::settings::ContactSettings;
use modeling::{sum, Activation, LinExpr};

/// Two height intervals farther apart than this (`γ_z / κ`, widened by [`REACH_TOL`]) change
/// height by more than the S17 threshold wherever the feet are in them, so `δ = 1`: the test of
/// the `height_link` and `region_transitions` rows.
pub(super) fn heights_apart_beyond(s: &ContactSettings) -> f64 {
    s.height_threshold / s.height_scale + REACH_TOL
}

/// S12 (`dz[j] = z_j − z_{j−n}` within the step height limit and the height ranges) and S17
/// (`up`, `down` by implications on `κ·dz ≷ ±γ_z`, `δ = up + down`).
pub struct TerrainPart;

impl ContactPart for TerrainPart {
    fn name(&self) -> &str {
        "terrain"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let input = cx.input;
        let robot = input.robot;
        let s = input.settings;
        let n = cx.legs();
        let [_, _, zmap] = cx.map_bounds();
        let dz_lo = (-robot.max_step_height_change).max(zmap.lo - zmap.hi);
        let dz_hi = robot.max_step_height_change.min(zmap.hi - zmap.lo);
        let (kappa, gz) = (s.height_scale, s.height_threshold);
        for i in 0..cx.steps() {
            let j = n + i;
            // With pruning, the step's and the previous step's height ranges bound dz (S12 ∩
            // ranges).
            let (lo, hi) = match &cx.reach {
                Some(rc) => {
                    let now = rc.steps[i].z;
                    let before = if i >= n {
                        rc.steps[i - n].z
                    } else {
                        let z0 = input.start[i][2];
                        Interval { lo: z0, hi: z0 }
                    };
                    let lo = (now.lo - before.hi).max(-robot.max_step_height_change);
                    let hi = (now.hi - before.lo).min(robot.max_step_height_change);
                    (lo.min(hi), hi.max(lo))
                }
                None => (dz_lo, dz_hi),
            };
            let (zj, zprev) = (cx.foot(j)?[2].clone(), cx.foot(j - n)?[2].clone());
            let m = &mut cx.model;
            let dz = m.continuous(format!("dz[{j}]"), lo, hi)?;
            m.add_constraint(
                format!("height[{j}]"),
                (LinExpr::from(dz) - zj + zprev).equals(0.0),
            )?;
            let up = m.binary(format!("up[{j}]"))?;
            let down = m.binary(format!("down[{j}]"))?;
            let u = kappa * dz;
            m.add_implication(
                format!("up_on[{j}]"),
                up,
                Activation::OnOne,
                u.clone().geq(gz),
            )?;
            m.add_implication(
                format!("up_off[{j}]"),
                up,
                Activation::OnZero,
                u.clone().leq(gz),
            )?;
            m.add_implication(
                format!("down_on[{j}]"),
                down,
                Activation::OnOne,
                u.clone().leq(-gz),
            )?;
            m.add_implication(
                format!("down_off[{j}]"),
                down,
                Activation::OnZero,
                u.geq(-gz),
            )?;
            let d = m.continuous(format!("delta[{j}]"), 0.0, 1.0)?;
            m.add_constraint(
                format!("delta[{j}]"),
                (LinExpr::from(d) - up - down).equals(0.0),
            )?;
            cx.dz.push(dz);
            cx.delta.push(d);
        }
        Ok(())
    }
}

/// With pruning: a foot that lands on a region whose heights cannot come within the S17
/// threshold of any region the same leg may have left changes height,
/// `δ_j ≥ H_{j,r} − Σ_{r' compatible} H_{j−n,r'}`.
pub struct HeightLinkPart {
    /// Whether to add the rows (the formulation's `height_links`).
    pub enabled: bool,
}

impl ContactPart for HeightLinkPart {
    fn name(&self) -> &str {
        "height_links"
    }

    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let Some(rc) = cx.reach.as_ref().filter(|_| self.enabled) else {
            return Ok(());
        };
        let s = cx.input.settings;
        let n = cx.legs();
        let thr = heights_apart_beyond(s);
        let apart = |a: Interval, b: Interval| a.gap(b) > thr;
        // H of movable step i's k-th region: its binary, or the constant 1 for a single region.
        let h_of = |i: usize, k: usize| -> LinExpr {
            match cx.region[i].get(k) {
                Some(&v) => v.into(),
                None => LinExpr::constant(1.0),
            }
        };
        let mut rows = Vec::new();
        for i in 0..cx.steps() {
            let j = n + i;
            let st = &rc.steps[i];
            let (_, ids) = cx.regions_of(i)?;
            let delta = cx.delta(i)?;
            for (k, &r) in ids.iter().enumerate() {
                let zr = st.boxes[k][2];
                // A fixed previous foot (start stance, or a single region) that is compatible
                // makes the row trivial: skip it.
                let compatible: LinExpr = if i < n {
                    let z0 = cx.input.start[i][2];
                    if !apart(zr, Interval { lo: z0, hi: z0 }) {
                        continue;
                    }
                    LinExpr::new()
                } else {
                    let prev = &rc.steps[i - n];
                    let ks: Vec<usize> = (0..cx.region_ids[i - n].len())
                        .filter(|&k2| !apart(zr, prev.boxes[k2][2]))
                        .collect();
                    if cx.region[i - n].is_empty() && !ks.is_empty() {
                        continue;
                    }
                    sum(ks.into_iter().map(|k2| h_of(i - n, k2)))
                };
                let row = LinExpr::from(delta) - h_of(i, k) + compatible;
                rows.push((format!("height_link[{j},{r}]"), row));
            }
        }
        for (name, row) in rows {
            cx.model.add_constraint(name, row.geq(0.0))?;
        }
        Ok(())
    }
}

//! The traditional ZMP baseline: the ZMP constrained to the support polygon shrunk by a margin
//! (the comparison the paper's §IV means by "ZMP"), beside the tracking baseline of FORMULATION.md
//! §5 ([`ZmpPlanner`](super::ZmpPlanner), the default).
//!
//! Same CoM integration and boundary conditions as the other stage-2 planners; the CoM is free in
//! xy (a traditional ZMP planner constrains only the ZMP; with the 1 cm ellipsoid about `r̄` of the
//! other planners it is infeasible on a trot, measured on flat.json) and within
//! `motion.com_ellipsoid[2]` of the nominal height; and
//!
//! ```text
//! min w_a Σ_k ‖r̈_k‖²   s.t.   z_k = r_{k,xy} − (h_c / g₀) r̈_{k,xy} ∈ shrink(conv{f_xy : f ∈ stance_k}, δ_k)
//! ```
//!
//! with `h_c` the height of `r̄` above the mean stance height. The support polygon is the convex
//! hull of the stance feet seen from above; with three or more hull vertices every edge `(a, b)`
//! (counter-clockwise) gives `n·(z − a) ≥ δ_k` with `n` the inward unit normal; with two (a
//! two-foot phase, or collinear feet) the ZMP lies on the segment, `v·(z − a) = 0` and
//! `δ_k ≤ u·(z − a) ≤ L − δ_k`; with one, `z = a`. The margin `δ_k` is
//! `motion.zmp_support_margin`, capped at half the depth of the polygon (the smallest distance from
//! the feet's mean to an edge; a quarter of a segment's length) so that the shrunk set is never
//! empty. The trajectory is scored by the CWC margin with zero centroidal angular momentum (§4.5),
//! like the tracking baseline.
//!
//! The model is the part list [`MotionParts::zmp_support_polygon`] (`com`, `boundary`,
//! `ellipsoid` = [`HeightBandPart`], `zmp_support` = [`ZmpSupportPart`], `acceleration_squares`;
//! [`super::parts`]); [`SupportPolygonZmpPlanner::with_parts`] plans with a modified list.
//!
//! The convex hull is a hand-written monotone chain over at most a handful of feet: the planner
//! must tell a segment (two-foot phase) from a polygon, which a general polygon type hides.

use super::parts::MotionParts;
use super::trajectory::MotionPlan;
use super::wrench::cones_of;
use super::zmp::ZeroMomentumPlanning;
use crate::error::PlannerError;
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use modeling::{Model, Options, Solver};

/// The support-polygon ZMP baseline planner.
pub struct SupportPolygonZmpPlanner<'s> {
    solver: &'s dyn Solver,
    options: Options,
    parts: MotionParts,
}

impl<'s> SupportPolygonZmpPlanner<'s> {
    /// A planner solving through `solver` (Clarabel: the ellipsoids are cones).
    pub fn new(solver: &'s dyn Solver) -> Self {
        SupportPolygonZmpPlanner {
            solver,
            options: Options::default(),
            parts: MotionParts::zmp_support_polygon(),
        }
    }
    /// Uses these solver options.
    pub fn with_options(mut self, options: Options) -> Self {
        self.options = options;
        self
    }
    /// Declares the model with these parts instead of [`MotionParts::zmp_support_polygon`].
    pub fn with_parts(mut self, parts: MotionParts) -> Self {
        self.parts = parts;
        self
    }

    /// Declares the model (exposed for export and tests).
    pub fn model(&self, schedule: &Schedule, scenario: &Scenario) -> Result<Model, PlannerError> {
        let (cache, idx) = cones_of(schedule, scenario)?;
        Ok(self.parts.build(schedule, scenario, &cache, &idx)?.model)
    }

    /// Plans the ZMP trajectory and scores it.
    pub fn plan(
        &self,
        schedule: &Schedule,
        scenario: &Scenario,
    ) -> Result<MotionPlan, PlannerError> {
        let zmp = ZeroMomentumPlanning {
            solver: self.solver,
            options: &self.options,
            parts: &self.parts,
            stage: "zmp (support polygon)",
        };
        zmp.plan(schedule, scenario)
    }
}

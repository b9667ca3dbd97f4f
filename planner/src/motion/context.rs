//! The contract of a stage-2 part: [`MotionPart`] declares into a [`MotionContext`] (the model
//! being built, the schedule, the cones and what earlier parts declared), phase by phase;
//! [`MotionModel`] is what a part list builds.

use super::dynamics::ComVars;
use super::wrench::{cone_at, wrench_exprs};
use crate::cwc::cache::ConeCache;
use crate::error::PlannerError;
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use modeling::{LinExpr, Model, QuadExpr, Var};

/// The CoM variables `(r, ṙ, r̈)` of one sample.
pub type ComTriple = ([Var; 3], [Var; 3], [Var; 3]);

/// One named piece of the stage-2 model; every phase defaults to declaring nothing.
pub trait MotionPart: Send + Sync {
    /// The part's name in a [`MotionParts`](super::MotionParts) list.
    fn name(&self) -> &str;
    /// Whole-trajectory variables and rows (phase 1).
    fn declare(&self, _cx: &mut MotionContext) -> Result<(), PlannerError> {
        Ok(())
    }
    /// Variables of sample `k` (phase 2).
    fn sample_vars(&self, _cx: &mut MotionContext, _k: usize) -> Result<(), PlannerError> {
        Ok(())
    }
    /// Rows across samples, after every variable (phase 3).
    fn rows(&self, _cx: &mut MotionContext) -> Result<(), PlannerError> {
        Ok(())
    }
    /// Rows of sample `k` (phase 4).
    fn sample_rows(&self, _cx: &mut MotionContext, _k: usize) -> Result<(), PlannerError> {
        Ok(())
    }
    /// Global terms and objective terms, after everything else (phase 5).
    fn finish(&self, _cx: &mut MotionContext) -> Result<(), PlannerError> {
        Ok(())
    }
}

/// The stage-2 model being built and its variables.
pub struct MotionContext<'a> {
    /// The timed support schedule.
    pub schedule: &'a Schedule,
    /// The scenario (robot, motion settings).
    pub scenario: &'a Scenario,
    pub(super) cache: &'a ConeCache,
    pub(super) cone_idx: &'a [usize],
    /// The model.
    pub model: Model,
    pub(crate) com: Vec<ComVars>,
    pub(crate) k_o: Vec<[Var; 3]>,
    pub(crate) kd_o: Vec<[Var; 3]>,
    pub(crate) eps: Vec<Var>,
    pub(crate) bound: Vec<Var>,
    pub(super) objective: QuadExpr,
    pub(super) part: String,
}

pub(crate) fn missing(part: &str, what: &str, declarer: &str) -> PlannerError {
    PlannerError::InvalidField {
        field: "motion formulation".into(),
        message: format!(
            "part `{part}` needs {what}, which the `{declarer}` part declares: it is not in the \
             list, or it comes later"
        ),
    }
}

impl<'a> MotionContext<'a> {
    /// Samples of the schedule.
    pub fn samples(&self) -> usize {
        self.schedule.samples.len()
    }
    /// CoM position, velocity and acceleration variables of sample `k`.
    pub fn com(&self, k: usize) -> Result<ComTriple, PlannerError> {
        self.com
            .get(k)
            .map(|c| (c.r, c.rd, c.rdd))
            .ok_or_else(|| missing(&self.part, &format!("the CoM of sample {k}"), "com"))
    }
    /// The CoM variables of every sample (an error naming `com` when it has not run).
    pub(crate) fn com_vars(&self) -> Result<Vec<ComVars>, PlannerError> {
        if self.com.len() != self.samples() {
            return Err(missing(&self.part, "the CoM of every sample", "com"));
        }
        Ok(self.com.clone())
    }
    /// `k_O` and `k̇_O` of sample `k`.
    pub fn momentum(&self, k: usize) -> Result<([Var; 3], [Var; 3]), PlannerError> {
        match (self.k_o.get(k), self.kd_o.get(k)) {
            (Some(a), Some(b)) => Ok((*a, *b)),
            _ => Err(missing(
                &self.part,
                &format!("k_O of sample {k}"),
                "momentum",
            )),
        }
    }
    /// The margin `ε_k` of sample `k`.
    pub fn margin(&self, k: usize) -> Result<Var, PlannerError> {
        self.eps
            .get(k)
            .copied()
            .ok_or_else(|| missing(&self.part, &format!("ε of sample {k}"), "margin"))
    }
    /// The momentum bound `s_k` of sample `k`.
    pub fn momentum_bound(&self, k: usize) -> Result<Var, PlannerError> {
        self.bound
            .get(k)
            .copied()
            .ok_or_else(|| missing(&self.part, &format!("s of sample {k}"), "momentum_bound"))
    }
    /// The required wrench `w_k = (m r̈ − m g; k̇_O − r × m g)` of sample `k` (§4.2).
    pub fn wrench(&self, k: usize) -> Result<[LinExpr; 6], PlannerError> {
        let (r, _, rdd) = self.com(k)?;
        let (_, kd) = self.momentum(k)?;
        let ms = self.scenario.motion();
        Ok(wrench_exprs(
            self.scenario.robot().mass,
            ms.gravity,
            &r,
            &rdd,
            &kd,
        ))
    }
    /// The contact wrench cone of sample `k`.
    pub fn cone(&self, k: usize) -> Result<&crate::cwc::cone::WrenchCone, PlannerError> {
        cone_at(self.cache, self.cone_idx[k])
    }
    /// The height `h_c` of the nominal CoM `r̄_k` above the mean height of sample `k`'s stance
    /// feet (the ZMP baselines' pendulum height, §5).
    pub fn zmp_height(&self, k: usize) -> f64 {
        let s = &self.schedule.samples[k];
        let stance_z =
            s.contacts.iter().map(|c| c.position.z).sum::<f64>() / s.contacts.len().max(1) as f64;
        s.r_bar.z - stance_z
    }
    /// The ZMP of sample `k`, `z_k = r_{k,xy} − (h_c / g₀) r̈_{k,xy}` with `h_c` of
    /// [`MotionContext::zmp_height`] (§5).
    pub fn zmp(&self, k: usize) -> Result<[LinExpr; 2], PlannerError> {
        let (r, _, rdd) = self.com(k)?;
        let (hc, g0) = (self.zmp_height(k), self.scenario.motion().gravity);
        Ok([0, 1].map(|ax| r[ax] - (hc / g0) * rdd[ax]))
    }
    /// Adds `term` to the objective (minimised once every part ran).
    pub fn add_objective(&mut self, term: QuadExpr) {
        self.objective += term;
    }
}

/// The declared stage-2 model and the handles needed to read a solution.
pub(crate) struct MotionModel {
    pub model: Model,
    pub com: Vec<ComVars>,
    pub k_o: Vec<[Var; 3]>,
    pub kd_o: Vec<[Var; 3]>,
    pub s: Vec<Var>,
}

impl MotionModel {
    /// `k_O` and `k̇_O` of every sample (the robust planner reads them back), or the error that
    /// names the `momentum` part.
    pub fn momentum(&self) -> Result<super::wrench::MomentumVars<'_>, PlannerError> {
        if self.k_o.len() != self.com.len() || self.kd_o.len() != self.com.len() {
            return Err(missing(
                "(reading the motion back)",
                "the CoM and k_O of every sample",
                "com` and `momentum",
            ));
        }
        Ok((&self.k_o, &self.kd_o))
    }
}

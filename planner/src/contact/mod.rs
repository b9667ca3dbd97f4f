//! Stage 1: the contact-and-gait MICP (FORMULATION.md §2) and its receding-horizon planner (§2.6).
//!
//! [`ContactPlanner`] declares one [`ContactModel`] per receding plan in the `modeling` DSL, solves
//! it through the `&dyn modeling::Solver` it was given (so any backend can run it), verifies the
//! answer with `Model::check` in the original model, and merges the plans into a [`ContactPlan`]:
//! each later plan starts from the last stance of the one before, with its yaw.

mod engine;
pub(crate) mod formulation;
pub(crate) mod gait_vars;
pub(crate) mod input;
pub(crate) mod model;
pub mod parts;
pub(crate) mod patterns;
pub(crate) mod plan;
pub(crate) mod planner;
mod reachability;
mod replan;
mod symmetry;
mod yaw;

pub use engine::{
    EngineByRegions, RegionCount, MAX_REGIONS, MAX_REGION_BINARIES_PER_STEP, NAME as AUTO_BACKEND,
};
pub use formulation::{ContactFormulation, FirstSwing, GaitEncoding};
pub use input::PlanInput;
pub use model::ContactModel;
pub use parts::{
    swing_patterns, ContactContext, ContactPart, ContactParts, GaitVars, MAX_PATTERNS,
};
pub use plan::{ContactPlan, ContactSolve, Footstep, Phase};
pub use planner::{ContactPlanner, CustomizeFn, ProgressFn, StartValues, CHECK_TOLERANCE};
pub use reachability::{Interval, Reachability, StepReach, REACH_TOL};
pub use replan::{Replan, Replanner};
pub use symmetry::{mirror_legs, mirror_symmetry, FirstPhaseRule};
pub use yaw::YawGrid;

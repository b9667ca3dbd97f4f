//! # planner — the IROS 2017 two-stage legged-locomotion planner
//!
//! Aceituno-Cabezas et al., "A Mixed-Integer Convex Optimization Framework for Robust Multilegged
//! Robot Locomotion Planning over Challenging Terrain", IROS 2017. The mathematics, constants and
//! project decisions are in `docs/FORMULATION.md`; section numbers (§2, S13, §4.2, …) in the
//! module docs refer to it.
//!
//! Modules:
//! - [`robot`]: robot description (legs, hip offsets, reach/shape boxes, swing sets); LittleDog built in.
//! - [`scenario`]: the scenario JSON format, validated on load; safe regions as polygons on planes.
//! - [`contact`]: stage 1, the contact-and-gait MICP (§2) and its receding-horizon planner.
//! - [`schedule`]: the gait as timed support intervals and samples (§3).
//! - [`swing`]: swing-foot paths from lift-off to touchdown that clear the terrain under the step.
//! - [`motion`]: stage 2, the CWC-robust CoM / angular-momentum SOCP (§4.4) and the ZMP baseline (§5).
//! - [`terrain`]: safe regions extracted from a height map (plane segmentation, convex pieces).
//! - [`plan`]: the plan file of PLAN_FORMAT.md and its independent validation.
//! - [`pipeline`]: all stages end to end (§0), with the goal and stall rules of the receding horizon.
//! - [`limits`]: the bounds on every size and magnitude that input controls.
//! - [`generate`]: generated scenarios by family and seed (stairs, stones, gap, beam, slope, turn,
//!   rubble, mixed), each with a witness walk that shows the goal is reachable; PNG height maps.
//! - [`cwc`]: contact wrench cones (friction-cone rays, double description, margin of §4.1–4.2).
#![warn(missing_docs)]
// Index loops over parallel per-leg / per-sample arrays read more plainly than zips, and
// `!(x > 0.0)` is the deliberate NaN-rejecting form of a positivity check.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

pub mod contact;
pub mod cwc;
pub mod error;
pub mod estimate;
pub mod generate;
pub mod limits;
pub mod motion;
mod part_list;
pub mod pipeline;
pub mod plan;
pub mod robot;
pub mod scenario;
pub mod schedule;
pub mod stance;
pub mod swing;
pub mod terrain;

pub use error::PlannerError;
pub use pipeline::{Pipeline, ZmpBaselines};
pub use plan::{Plan, ZmpKind};

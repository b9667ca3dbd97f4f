//! Stage 2: the CWC-robust CoM / angular-momentum SOCP (FORMULATION.md §4.4) and the ZMP
//! baselines (§5's tracking QP, and the ZMP kept in the shrunk support polygon), all declared in the `modeling` DSL and solved through `&dyn Solver`.

mod context;
mod dynamics;
pub mod parts;
pub(crate) mod readback;
pub(crate) mod robust;
mod support_polygon;
pub(crate) mod trajectory;
mod wrench;
pub(crate) mod zmp;
mod zmp_parts;
pub(crate) mod zmp_support;

pub use parts::{MotionContext, MotionPart, MotionParts};
pub use robust::MotionPlanner;
pub use trajectory::{weighted_momentum_norm, ContactPoint, MotionPlan, MotionSample};
pub use zmp::ZmpPlanner;
pub use zmp_support::SupportPolygonZmpPlanner;

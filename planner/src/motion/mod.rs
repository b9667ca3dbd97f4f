//! Stage 2: the CWC-robust CoM / angular-momentum SOCP (FORMULATION.md §4.4) and the ZMP
//! baseline (§5), both declared in the `modeling` DSL and solved through `&dyn Solver`.

mod dynamics;
mod robust;
mod trajectory;
mod zmp;

pub use robust::MotionPlanner;
pub use trajectory::{ContactPoint, MotionPlan, MotionSample};
pub use zmp::ZmpPlanner;

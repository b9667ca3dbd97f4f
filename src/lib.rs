//! # strider
//!
//! Mixed-integer convex legged-locomotion planning (Aceituno-Cabezas et al., IROS 2017) and the
//! solver-agnostic modeling DSL it is written in. This facade re-exports the three crates:
//!
//! - [`modeling`]: the DSL — variables, expressions, cones, implications, segment selection,
//!   exact products, lowering to matrix forms, dumps, LP/MPS;
//! - [`solvers`]: backends implementing [`modeling::Solver`] (HiGHS, Clarabel, our
//!   branch-and-bound and outer approximation, good_lp);
//! - [`planner`]: robots, scenarios, stage 1 (contacts and gait), contact wrench cones, stage 2
//!   (robust CoM motion), the ZMP baseline, and the plan file.
//!
//! The `strider` binary (`strider plan`, `check`, `export`, `scenarios`, `bench`, `generate`) is built on them.

pub use modeling;
pub use planner;
pub use solvers;

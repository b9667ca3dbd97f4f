//! Layer 3, the lowered IR: what every reformulation and the lowering produce, and what the
//! matrix forms are built from. Rows `lo ≤ Σ a_j x_j ≤ hi` in canonical order (coefficients sorted
//! by column, merged, zeros dropped), cones over affine rows, columns, the minimisation-form
//! objective, and a [`Provenance`] on every row: the source constraint, the [`Pass`] and a role.

pub mod builder;
pub mod lowered;
pub mod objective;
pub mod provenance;
pub mod row;
pub mod sparse;

pub use builder::RowBuilder;
pub use lowered::{Column, Lowered, LoweredCone};
pub use objective::{restore_sense, LoweredObjective};
pub use provenance::{Pass, Provenance};
pub use row::{AffineRow, Row};
pub use sparse::CscMatrix;

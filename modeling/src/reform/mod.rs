//! Layer 4, reformulations ("bridges" in MathOptInterface's terms). Each file is one bridge with
//! a stated source set and target, implementing [`Reformulation`] once: its name, its [`Pass`],
//! how it lowers to rows, how a point violates its original (unreformulated) meaning, and how it
//! reads in a dump. Auxiliary variables are created at declaration time as ordinary model
//! variables, so a solution needs no mapping back: the inverse of every pass is the identity on
//! the model's variables.
//!
//! | file | source | target |
//! |---|---|---|
//! | [`implication`] | `z = a ⇒ lo ≤ a·x ≤ hi`, `z` binary | big-M rows |
//! | [`segment`] | `y = f(x)`, `f` piecewise linear | binaries + big-M rows, or SOS2 weights |
//! | [`product`] | `w = a·b`, `a` binary, `b` binary or bounded | AND rows / McCormick rows |
//! | [`integer_square`] | `τ = e²`, `e` integer-valued in `[L, U]` | secant rows |
//!
//! A new reformulation is one file implementing [`Reformulation`] (here or in the user's own
//! crate, with [`Pass::Other`](crate::Pass::Other) naming it in provenance) and one
//! registration: [`Model::add_reformulation`](crate::Model::add_reformulation), which creates
//! its auxiliary variables and keeps it as a [`custom::Custom`]. The built-in bridges above
//! also have a variant of [`ConstraintKind`](crate::ConstraintKind) (for their typed accessors)
//! and a [`Pass`] of their own.
//!
//! [`Pass`]: crate::Pass

pub mod custom;
pub mod implication;
pub mod integer_square;
mod interval;
pub mod product;
pub(crate) mod reformulation;
pub mod segment;

pub use reformulation::Reformulation;

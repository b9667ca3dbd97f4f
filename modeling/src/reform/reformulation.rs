//! The [`Reformulation`] trait: one bridge from a declared set to linear rows.

use crate::error::Result;
use crate::ir::builder::RowBuilder;
use crate::ir::provenance::Pass;
use crate::store::VarStore;

/// A declared construct that is not a plain function-in-set constraint and is lowered to linear
/// rows (see the [module docs](crate::reform)). Lowering, [`Model::check`](crate::Model::check)
/// and [`Model::dump`](crate::Model::dump) reach every reformulation through this trait only.
pub trait Reformulation {
    /// The kind's name in dumps and violations (`implication`, `segment`, …).
    fn name(&self) -> &'static str;
    /// The pass recorded in the provenance of every row it lowers to.
    fn pass(&self) -> Pass;
    /// Emits its rows into `out`, whose [`source`](RowBuilder::source) is the declaration's
    /// name. `vars` holds the model's variables with their current bounds (the auxiliary
    /// variables were created at declaration). Fails when a needed bound is infinite.
    fn lower(&self, vars: &VarStore, out: &mut RowBuilder<'_>) -> Result<()>;
    /// How far the point `x` (values by variable index) is from the declared meaning — not
    /// from its rows; 0 when it holds.
    fn violation(&self, x: &[f64]) -> f64;
    /// The declaration as one dump entry (the text after `name (group, kind):`); `name` is the
    /// declaration's name.
    fn describe(&self, vars: &VarStore, name: &str) -> String;
}

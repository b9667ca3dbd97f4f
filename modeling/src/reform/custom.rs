//! Reformulations declared outside this crate: any type implementing [`Reformulation`] (and
//! `Clone + Debug + Send + Sync`), added with [`Model::add_reformulation`]. [`Custom`] holds it
//! behind the trait, so lowering, [`Model::check`] and the dumps treat it exactly as the
//! built-in bridges, and a new reformulation needs no change to this crate.
//!
//! Source and target are the user's: the type's module doc should state them, as the files of
//! this module do.
//!
//! [`Model::add_reformulation`]: crate::Model::add_reformulation
//! [`Model::check`]: crate::Model::check

use super::reformulation::Reformulation;
use crate::error::Result;
use crate::ir::builder::RowBuilder;
use crate::ir::provenance::Pass;
use crate::store::VarStore;
use std::fmt;
use std::sync::Arc;

/// What a user's reformulation must be to live in a model (which is `Clone`, `Debug`, `Send`
/// and `Sync`).
pub trait SharedReformulation: Reformulation + fmt::Debug + Send + Sync {}

impl<R: Reformulation + fmt::Debug + Send + Sync> SharedReformulation for R {}

/// A user's reformulation in a model. Clones of a model share it; two are equal when they are
/// the same declaration.
#[derive(Clone)]
pub struct Custom(Arc<dyn SharedReformulation>);

impl Custom {
    /// Wraps `r`.
    pub fn new(r: impl SharedReformulation + 'static) -> Self {
        Custom(Arc::new(r))
    }
}

impl fmt::Debug for Custom {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

impl PartialEq for Custom {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl Reformulation for Custom {
    fn name(&self) -> &'static str {
        self.0.name()
    }
    fn pass(&self) -> Pass {
        self.0.pass()
    }
    fn lower(&self, vars: &VarStore, out: &mut RowBuilder<'_>) -> Result<()> {
        self.0.lower(vars, out)
    }
    fn violation(&self, x: &[f64]) -> f64 {
        self.0.violation(x)
    }
    fn describe(&self, vars: &VarStore, name: &str) -> String {
        self.0.describe(vars, name)
    }
}

//! An ordered list of named parts, shared by the stage-1 [`crate::contact::ContactParts`] and
//! the stage-2 [`crate::motion::MotionParts`]: lookup, replace, remove and insert by name, with
//! errors that list the names.

use crate::error::PlannerError;
use std::sync::Arc;

/// Parts of type `P` (a trait object) in declaration order; `name` reads a part's name.
pub(crate) struct PartList<P: ?Sized> {
    parts: Vec<Arc<P>>,
    name: fn(&P) -> &str,
    field: &'static str,
}

impl<P: ?Sized> Clone for PartList<P> {
    fn clone(&self) -> Self {
        PartList {
            parts: self.parts.clone(),
            name: self.name,
            field: self.field,
        }
    }
}

impl<P: ?Sized> PartList<P> {
    /// A list of `parts`; errors name `field` (e.g. `formulation`).
    pub(crate) fn new(parts: Vec<Arc<P>>, name: fn(&P) -> &str, field: &'static str) -> Self {
        PartList { parts, name, field }
    }
    /// The names, in order.
    pub(crate) fn names(&self) -> Vec<&str> {
        self.parts.iter().map(|p| (self.name)(p)).collect()
    }
    /// The parts, in order.
    pub(crate) fn iter(&self) -> impl Iterator<Item = &Arc<P>> {
        self.parts.iter()
    }
    fn position(&self, name: &str) -> Result<usize, PlannerError> {
        self.parts
            .iter()
            .position(|p| (self.name)(p) == name)
            .ok_or_else(|| PlannerError::InvalidField {
                field: self.field.into(),
                message: format!("no part named `{name}` (parts: {:?})", self.names()),
            })
    }
    /// Replaces the part named `name` by `part` (at the same place).
    pub(crate) fn replace(&mut self, name: &str, part: Arc<P>) -> Result<(), PlannerError> {
        let k = self.position(name)?;
        self.parts[k] = part;
        Ok(())
    }
    /// Removes the part named `name`.
    pub(crate) fn remove(&mut self, name: &str) -> Result<(), PlannerError> {
        let k = self.position(name)?;
        self.parts.remove(k);
        Ok(())
    }
    /// Inserts `part` right after (`after = true`) or before the part named `name`.
    pub(crate) fn insert(
        &mut self,
        name: &str,
        part: Arc<P>,
        after: bool,
    ) -> Result<(), PlannerError> {
        let k = self.position(name)?;
        self.parts.insert(k + usize::from(after), part);
        Ok(())
    }
    /// Appends `part`.
    pub(crate) fn push(&mut self, part: Arc<P>) {
        self.parts.push(part);
    }
}

//! The declared constraints of a model: a name, a group and a [`ConstraintKind`] — a plain
//! function in a set (linear range, cone) or a reformulation to be lowered.
//!
//! **The registration point of reformulations** is here: every reformulation is one variant of
//! [`ConstraintKind`] and one arm of [`ConstraintKind::view`], which hands it out as a
//! [`&dyn Reformulation`](Reformulation). Lowering, checking and dumping match on the three
//! arms of [`ConstraintView`] only, so they never name a reformulation.

use crate::algebra::constraint::{Cone, LinearConstraint};
use crate::reform::custom::Custom;
use crate::reform::implication::Implication;
use crate::reform::integer_square::IntegerSquare;
use crate::reform::product::Product;
use crate::reform::reformulation::Reformulation;
use crate::reform::segment::SegmentSelection;

/// Handle of a constraint in its model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ConstraintId(pub(crate) usize);

impl ConstraintId {
    /// Position in the model's constraint list.
    pub fn index(self) -> usize {
        self.0
    }
}

/// What a constraint says (the function and its set, or a reformulation to be lowered).
#[derive(Clone, Debug, PartialEq)]
pub enum ConstraintKind {
    /// `lo ≤ a·x ≤ hi`.
    Linear(LinearConstraint),
    /// A second-order or rotated second-order cone.
    Cone(Cone),
    /// `z = 1 ⇒ (lo ≤ a·x ≤ hi)` (or active on 0), lowered to big-M rows.
    Implication(Implication),
    /// A piecewise-linear function with one binary per segment.
    Segment(SegmentSelection),
    /// `w = a·b` for a binary `a`, linearised exactly.
    Product(Product),
    /// `τ = e²` for an integer-valued `e`, by exact secant rows.
    IntegerSquare(IntegerSquare),
    /// A reformulation declared outside this crate ([`Model::add_reformulation`]).
    ///
    /// [`Model::add_reformulation`]: crate::Model::add_reformulation
    Custom(Custom),
}

/// A constraint seen by what every consumer needs to tell apart: a linear range, a cone, or a
/// reformulation behind its trait.
#[derive(Clone, Copy)]
pub enum ConstraintView<'a> {
    /// `lo ≤ a·x ≤ hi`.
    Linear(&'a LinearConstraint),
    /// A cone.
    Cone(&'a Cone),
    /// Any reformulation.
    Reformulation(&'a dyn Reformulation),
}

impl ConstraintKind {
    /// The constraint as a [`ConstraintView`]: the one place that lists the reformulations.
    pub fn view(&self) -> ConstraintView<'_> {
        match self {
            ConstraintKind::Linear(c) => ConstraintView::Linear(c),
            ConstraintKind::Cone(c) => ConstraintView::Cone(c),
            ConstraintKind::Implication(r) => ConstraintView::Reformulation(r),
            ConstraintKind::Segment(r) => ConstraintView::Reformulation(r),
            ConstraintKind::Product(r) => ConstraintView::Reformulation(r),
            ConstraintKind::IntegerSquare(r) => ConstraintView::Reformulation(r),
            ConstraintKind::Custom(r) => ConstraintView::Reformulation(r),
        }
    }
    /// The reformulation, if the constraint is one.
    pub fn reformulation(&self) -> Option<&dyn Reformulation> {
        match self.view() {
            ConstraintView::Reformulation(r) => Some(r),
            _ => None,
        }
    }
    /// Short name of the kind, as shown in dumps.
    pub fn kind_name(&self) -> &'static str {
        match self.view() {
            ConstraintView::Linear(_) => "linear",
            ConstraintView::Cone(c) => c.set_name(),
            ConstraintView::Reformulation(r) => r.name(),
        }
    }
}

/// One named constraint of a model.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintEntry {
    /// Unique name, e.g. `reach[5].x`.
    pub name: String,
    /// Group, e.g. `reach` (by default the name up to its first `[` or `.`).
    pub group: String,
    /// The constraint itself.
    pub kind: ConstraintKind,
}

/// The default group of a constraint name: everything before the first `[` or `.`.
pub fn default_group(name: &str) -> &str {
    name.split(['[', '.']).next().unwrap_or(name)
}

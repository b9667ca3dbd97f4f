//! The stage-1 formulation as named, replaceable parts over a shared context.
//!
//! A [`ContactPart`] declares one piece of the model of FORMULATION.md §2.3–§2.4 into a
//! [`ContactContext`], which holds the model and every variable the parts declared so far, with
//! typed accessors (`cos(b)`, `trunk_at(j)`, `nominal_foot(b, l)`, `dz(i)`, `gait()`, ...). A
//! [`ContactParts`] is the ordered list of parts that builds a [`ContactModel`](super::ContactModel); a user replaces,
//! removes or inserts parts by name, so writing a new formulation means writing the one part that
//! differs, not copying the model.
//!
//! The standard list ([`ContactParts::from_formulation`]), in declaration order (which fixes the
//! order of rows and columns, so lowered models and their snapshots are stable):
//!
//! | name | part | declares |
//! |---|---|---|
//! | `yaw` | [`YawPart`] | S2, S3 (sin/cos segment selections), S4, S6, S11 |
//! | `reachability` | [`ReachabilityPart`] | the region pruning analysis (no rows) |
//! | `footholds` | [`FootholdPart`] | S1: foot variables and their bounds |
//! | `trunk` | [`TrunkPart`] | S7: the trunk position `p_j` of every step (block centroids; no rows) |
//! | `reach_shape` | [`ReachShapePart`] | S8 (`r_nom` from the trunk), S9, S10 |
//! | `regions` | [`RegionPart`] | S13 (and the `region_box` valid rows); [`RegionHullPart`] is S13 in the convex-hull encoding, an exact alternative |
//! | `terrain` | [`TerrainPart`] | S12, S17: `dz`, up/down indicators, `δ` |
//! | `height_links` | [`HeightLinkPart`] | the `height_link` valid rows |
//! | `region_transitions` | [`RegionTransitionPart`] | the region-transition extended formulation (off by default) |
//! | `gait` | [`GaitPart`] | S14–S16, S18 and the terrain term of J₁ (matrix or patterns) |
//! | `objective` | [`ObjectivePart`] | J₁: goal, relative, `q_t Σ t`, the terrain term; minimise |
//!
//! Today's switches of [`ContactFormulation`](super::ContactFormulation) (σ² exact, Σβ = δ, phase windows, segment
//! formulation, gait encoding, pruning) are the settings of these parts. A part that needs a
//! variable another part declares gets a [`PlannerError::InvalidField`](crate::PlannerError::InvalidField) naming both parts when
//! that part was removed or runs later — never a panic.

mod context;
mod footholds;
pub(crate) mod gait;
pub(crate) mod list;
mod objective;
mod region_hull;
mod regions;
mod terrain;
mod transitions;
mod yaw;

pub use super::gait_vars::GaitVars;
pub use super::patterns::{swing_patterns, MAX_PATTERNS};
pub use context::{ContactContext, ContactPart};
pub use footholds::{FootholdPart, ReachShapePart, ReachabilityPart, TrunkPart};
pub use gait::GaitPart;
pub use list::ContactParts;
pub(crate) use objective::goal_term_shift;
pub use objective::ObjectivePart;
pub use region_hull::RegionHullPart;
pub use regions::RegionPart;
pub use terrain::{HeightLinkPart, TerrainPart};
pub use transitions::RegionTransitionPart;
pub use yaw::{YawGridFn, YawPart};

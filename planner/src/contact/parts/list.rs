//! [`ContactParts`]: the ordered, editable list of parts that builds the stage-1 model, and
//! [`ContactModel::build`] with the standard list.

use super::context::{missing, ContactContext, ContactPart};
use super::footholds::{FootholdPart, ReachShapePart, ReachabilityPart, TrunkPart};
use super::gait::GaitPart;
use super::objective::ObjectivePart;
use super::regions::RegionPart;
use super::terrain::{HeightLinkPart, TerrainPart};
use super::transitions::RegionTransitionPart;
use super::yaw::YawPart;
use crate::contact::formulation::ContactFormulation;
use crate::contact::input::PlanInput;
use crate::contact::model::ContactModel;
use crate::error::PlannerError;
use crate::part_list::PartList;
use std::sync::Arc;

/// An ordered list of named parts that builds the stage-1 model.
#[derive(Clone)]
pub struct ContactParts {
    parts: PartList<dyn ContactPart>,
}

impl std::fmt::Debug for ContactParts {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.names()).finish()
    }
}

impl ContactParts {
    /// The standard parts (module docs) with the settings of `fm`.
    pub fn from_formulation(fm: &ContactFormulation) -> Self {
        let parts: Vec<Arc<dyn ContactPart>> = vec![
            Arc::new(YawPart::new(fm.segments)),
            Arc::new(ReachabilityPart {
                enabled: fm.region_pruning,
            }),
            Arc::new(FootholdPart),
            Arc::new(TrunkPart),
            Arc::new(ReachShapePart),
            Arc::new(RegionPart {
                box_rows: fm.region_box_rows,
            }),
            Arc::new(TerrainPart),
            Arc::new(HeightLinkPart {
                enabled: fm.height_links,
            }),
            Arc::new(RegionTransitionPart {
                enabled: fm.region_transitions,
            }),
            Arc::new(GaitPart::from_formulation(fm)),
            Arc::new(ObjectivePart),
        ];
        ContactParts {
            parts: PartList::new(parts, |p| p.name(), "formulation"),
        }
    }
    /// The names, in declaration order.
    pub fn names(&self) -> Vec<&str> {
        self.parts.names()
    }
    /// Replaces the part named `name` by `part` (at the same place).
    pub fn replace(
        mut self,
        name: &str,
        part: impl ContactPart + 'static,
    ) -> Result<Self, PlannerError> {
        self.parts.replace(name, Arc::new(part))?;
        Ok(self)
    }
    /// Removes the part named `name`.
    pub fn remove(mut self, name: &str) -> Result<Self, PlannerError> {
        self.parts.remove(name)?;
        Ok(self)
    }
    /// Inserts `part` right after the part named `name`.
    pub fn insert_after(
        mut self,
        name: &str,
        part: impl ContactPart + 'static,
    ) -> Result<Self, PlannerError> {
        self.parts.insert(name, Arc::new(part), true)?;
        Ok(self)
    }
    /// Inserts `part` right before the part named `name`.
    pub fn insert_before(
        mut self,
        name: &str,
        part: impl ContactPart + 'static,
    ) -> Result<Self, PlannerError> {
        self.parts.insert(name, Arc::new(part), false)?;
        Ok(self)
    }
    /// Appends `part` at the end (its objective terms are minimised with the others).
    pub fn push(mut self, part: impl ContactPart + 'static) -> Self {
        self.parts.push(Arc::new(part));
        self
    }

    /// Declares the model of one plan: every part in order, then minimises the sum of the
    /// objective terms the parts added ([`ContactContext::add_objective`]), in the order added.
    pub fn build(&self, input: &PlanInput) -> Result<ContactModel, PlannerError> {
        check_input(input)?;
        let mut cx = ContactContext::new(input);
        for p in self.parts.iter() {
            cx.part = p.name().to_string();
            p.declare(&mut cx)?;
        }
        let objective = std::mem::take(&mut cx.objective);
        cx.model.minimize(objective)?;
        let grid = cx
            .yaw_grid
            .take()
            .ok_or_else(|| missing("(the model)", "the yaw grid to read yaws back", "yaw"))?;
        Ok(ContactModel {
            legs: cx.legs,
            steps: cx.steps,
            phases: cx.steps,
            feet: cx.feet,
            yaw: cx.yaw,
            cos: cx.cos,
            sin: cx.sin,
            region: cx.region,
            region_ids: cx.region_ids,
            reachability: cx.reach,
            phase: cx.phase,
            dz: cx.dz,
            delta: cx.delta,
            gait: cx.gait,
            yaw_grid: grid,
            start: input.start.clone(),
            start_yaw: input.start_yaw,
            model: cx.model,
        })
    }
}

fn check_input(input: &PlanInput) -> Result<(), PlannerError> {
    let n = input.robot.legs.len();
    let nf = input.steps;
    if n == 0
        || nf == 0
        || !nf.is_multiple_of(n)
        || input.start.len() != n
        || input.goal.len() != n
        || input.regions.is_empty()
    {
        return Err(PlannerError::InvalidField {
            field: "horizon.steps".into(),
            message: format!(
                "{nf} movable steps for {n} legs: must be a positive multiple of the number of legs"
            ),
        });
    }
    Ok(())
}

impl ContactModel {
    /// Declares the MICP of one plan with the standard parts of `input.formulation`
    /// ([`ContactParts::from_formulation`]).
    pub fn build(input: &PlanInput) -> Result<ContactModel, PlannerError> {
        ContactParts::from_formulation(&input.formulation).build(input)
    }
}

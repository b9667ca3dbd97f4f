//! Straight courses: a start landing, one or more sections, an end landing, walked along +x.
//!
//! A section starts where the previous landing ends (`x0`, at height `z0`) and reports where the
//! next landing starts (`x_end`) and at what height (`z_end`); it brings its own gaps.

use super::design::{Design, Geometry, Rng};
use super::params::Resolved;
use super::shapes::{rect, straight_path};
use crate::error::PlannerError;

/// The regions of one section and where the next landing begins.
pub(crate) struct Section {
    pub regions: Vec<(String, Vec<[f64; 3]>)>,
    pub x_end: f64,
    pub z_end: f64,
    pub description: String,
}

/// A section builder: parameters, robot, rng, `x0`, `z0`, region-name prefix.
pub(crate) type SectionFn =
    fn(&Resolved, &Geometry, &mut Rng, f64, f64, &str) -> Result<Section, PlannerError>;

/// Half-width of the landings (m): the stance with 15 cm on each side.
pub(crate) fn landing_half_width(g: &Geometry) -> f64 {
    g.hy + 0.15
}

/// Where the start landing ends: the start stance's front feet 5 cm inside it.
pub(crate) fn start_landing_end(g: &Geometry) -> f64 {
    g.hx + 0.05
}

/// The whole straight course around one section.
pub(crate) fn course(
    p: &Resolved,
    g: &Geometry,
    rng: &mut Rng,
    section: SectionFn,
) -> Result<Design, PlannerError> {
    let hw = landing_half_width(g);
    let x0 = start_landing_end(g);
    let mut regions = vec![("start".to_owned(), rect(-g.hx - 0.2, x0, -hw, hw, 0.0))];
    let s = section(p, g, rng, x0, 0.0, "")?;
    regions.extend(s.regions);
    let (goal, end) = end_landing(g, s.x_end);
    regions.push(("goal".to_owned(), rect(s.x_end, end, -hw, hw, s.z_end)));
    Ok(Design {
        regions,
        path: straight_path(0.0, goal),
        description: s.description,
    })
}

/// The goal trunk x and the far end of a landing that begins at `x_start`: the goal stance's
/// back feet 15 cm into it, its front feet 15 cm before its end.
pub(crate) fn end_landing(g: &Geometry, x_start: f64) -> (f64, f64) {
    let goal = x_start + g.hx + 0.15;
    (goal, goal + g.hx + 0.15)
}

/// An error at `params.KEY` naming the robot's limit.
pub(crate) fn robot_limit(key: &str, message: String) -> PlannerError {
    PlannerError::InvalidField {
        field: format!("params.{key}"),
        message,
    }
}

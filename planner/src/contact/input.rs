//! [`PlanInput`]: everything one receding plan of stage 1 is declared from.

use super::formulation::ContactFormulation;
use crate::robot::Robot;
use crate::scenario::region::Region;
use crate::scenario::settings::ContactSettings;

/// Inputs of one stage-1 plan.
#[derive(Clone, Debug)]
pub struct PlanInput<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// The safe regions.
    pub regions: &'a [Region],
    /// The fixed initial stance, one `[x, y, z]` per leg.
    pub start: Vec<[f64; 3]>,
    /// Trunk yaw of the initial stance.
    pub start_yaw: f64,
    /// Goal stance, one `[x, y, z]` per leg.
    pub goal: Vec<[f64; 3]>,
    /// Goal yaw.
    pub goal_yaw: f64,
    /// Movable steps `N_f` (a multiple of the number of legs).
    pub steps: usize,
    /// Weights and thresholds.
    pub settings: &'a ContactSettings,
    /// Formulation switches.
    pub formulation: ContactFormulation,
    /// Legs that swung in the last phase of the previous receding plan (empty for the first
    /// plan). They may not swing in this plan's first phase (S15 across plans), and the
    /// first-phase rule of [`ContactFormulation::first_swing`] applies to the first plan only.
    pub last_swing: Vec<usize>,
}

//! The CoM / momentum trajectory of a stage-2 solve, one [`MotionSample`] per schedule sample, in
//! the shape of PLAN_FORMAT.md's `motion.samples`.

use serde::{Deserialize, Serialize};

/// A stance foot at a sample.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactPoint {
    /// Leg name.
    pub leg: String,
    /// Foot position.
    pub position: [f64; 3],
    /// Surface normal.
    pub normal: [f64; 3],
}

/// One sample of a planned motion.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotionSample {
    /// Time (s).
    pub t: f64,
    /// CoM `r`.
    pub com: [f64; 3],
    /// CoM velocity `ṙ`.
    pub com_velocity: [f64; 3],
    /// CoM acceleration `r̈`.
    pub com_acceleration: [f64; 3],
    /// Angular momentum about the world origin `k_O`.
    pub angular_momentum: [f64; 3],
    /// Its rate `k̇_O`.
    pub angular_momentum_rate: [f64; 3],
    /// Centroidal angular momentum `k_G = k_O − m r × ṙ`.
    pub centroidal_momentum: [f64; 3],
    /// The planner's bound `s ≥ sup ‖k_G‖_{w,1}` over the CoM ellipsoid (robust plan only).
    pub momentum_bound: Option<f64>,
    /// Stance feet.
    pub contacts: Vec<ContactPoint>,
    /// Signed CWC margin (§4.2, recommended degenerate treatment), re-evaluated from the trajectory.
    pub cwc_margin: f64,
    /// Margin over the inequality facets only.
    pub eps_in: f64,
    /// Equality residual `‖A_eq w‖` (0 for full-dimensional cones).
    pub r_eq: f64,
}

/// A planned motion.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotionPlan {
    /// Solve time (s).
    pub seconds: f64,
    /// Time to declare and lower the model (s).
    #[serde(default)]
    pub build_seconds: f64,
    /// Solver status.
    pub status: String,
    /// Objective value.
    pub objective: f64,
    /// Variables of the model.
    #[serde(default)]
    pub variables: usize,
    /// Declared constraints of the model.
    #[serde(default)]
    pub constraints: usize,
    /// Samples.
    pub samples: Vec<MotionSample>,
}

impl MotionPlan {
    /// The smallest signed margin over the samples.
    pub fn min_margin(&self) -> f64 {
        self.samples
            .iter()
            .map(|s| s.cwc_margin)
            .fold(f64::INFINITY, f64::min)
    }
}

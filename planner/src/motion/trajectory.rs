//! The CoM / momentum trajectory of a stage-2 solve, one [`MotionSample`] per schedule sample, in
//! the shape of PLAN_FORMAT.md's `motion.samples`, and the weighted norm of the centroidal angular
//! momentum the robust planner bounds (FORMULATION.md §4.3).

use crate::scenario::settings::MotionSettings;
use serde::{Deserialize, Serialize};

/// ‖k‖_{w,1} = Σₐ wₐ·|kₐ|: the weighted L1 norm of a centroidal angular momentum `k` that the
/// robust planner bounds by `s` (FORMULATION.md §4.3), with the scenario's
/// `motion.momentum_norm_weights` as `weights`.
pub fn weighted_momentum_norm(weights: &[f64; 3], k: &[f64; 3]) -> f64 {
    k.iter().zip(weights).map(|(v, w)| w * v.abs()).sum()
}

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
    /// The weights `w` of the momentum norm ‖k_G‖_{w,1} (the scenario's
    /// `motion.momentum_norm_weights`); plans written before the field read as (10, 10, 10), the
    /// default.
    #[serde(default = "default_momentum_norm_weights")]
    pub momentum_norm_weights: [f64; 3],
    /// Samples.
    pub samples: Vec<MotionSample>,
}

/// The weights of a plan written before `momentum_norm_weights` existed: the scenario default.
fn default_momentum_norm_weights() -> [f64; 3] {
    MotionSettings::default().momentum_norm_weights
}

impl MotionPlan {
    /// The smallest signed margin over the samples.
    pub fn min_margin(&self) -> f64 {
        self.samples
            .iter()
            .map(|s| s.cwc_margin)
            .fold(f64::INFINITY, f64::min)
    }

    /// ‖k_G‖_{w,1} of `sample`'s centroidal angular momentum, with this plan's
    /// [`momentum_norm_weights`](Self::momentum_norm_weights).
    pub fn momentum_norm(&self, sample: &MotionSample) -> f64 {
        weighted_momentum_norm(&self.momentum_norm_weights, &sample.centroidal_momentum)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weighted_momentum_norm_weights_each_axis() {
        let n = weighted_momentum_norm(&[1.0, 2.0, 3.0], &[0.5, -0.25, -2.0]);
        assert!((n - (0.5 + 0.5 + 6.0)).abs() < 1e-12, "{n}");
        assert_eq!(weighted_momentum_norm(&[10.0; 3], &[0.0; 3]), 0.0);
    }

    #[test]
    fn a_motion_written_before_momentum_norm_weights_reads_as_ten_ten_ten() {
        let old = r#"{"seconds": 0.05, "status": "optimal", "objective": 1.0, "samples": []}"#;
        let m: MotionPlan = serde_json::from_str(old).unwrap();
        assert_eq!(m.momentum_norm_weights, [10.0, 10.0, 10.0]);
        let mut m = m;
        m.momentum_norm_weights = [1.0, 2.0, 3.0];
        let text = serde_json::to_string(&m).unwrap();
        assert!(
            text.contains(r#""momentum_norm_weights":[1.0,2.0,3.0]"#),
            "{text}"
        );
        assert_eq!(serde_json::from_str::<MotionPlan>(&text).unwrap(), m);
    }
}

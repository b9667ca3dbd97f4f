//! Planner settings a scenario may override: the stage-1 weights (`contact`) and the stage-2
//! schedule, ellipsoid and weights (`motion`), with the defaults of FORMULATION.md §12.
//!
//! In a scenario file both are optional objects; any subset of keys may be given, the rest keep
//! their defaults, and unknown keys are rejected (`motion.dtt: unknown field ...`).

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use super::json as js;
use crate::error::PlannerError;

/// Stage-1 (contact planner) weights and constants: FORMULATION.md §2.3–§2.4, §12.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactSettings {
    /// Goal weights `W_g` on (x, y, z, θ) of the last stance: (1000, 1000, 10, 10) (J₁).
    pub goal_weights: [f64; 4],
    /// Weight `Q_r` of the relative (displacement, nominal-offset, yaw-rate) terms: 1 (J₁).
    pub relative_weight: f64,
    /// Weight `q_t` on the sum of phase indices Σ t_i: 2 (J₁).
    pub time_weight: f64,
    /// Weight `q_d` on the terrain term Σ σ_k²: 100 (J₁).
    pub terrain_weight: f64,
    /// Height-change scale `κ` in `u_i = κ (z_j − z_{j−n})`: 10 (S17).
    pub height_scale: f64,
    /// Height-change threshold `γ_z` on `u_i`: 0.005 (S17; 0.5 mm on Δz with κ = 10).
    pub height_threshold: f64,
    /// Octagon radius `ρ` bounding (cos θ, sin θ): √2·π/4 ≈ 1.1107 (S6). Must be ≥ 1.
    pub octagon_radius: f64,
    /// Number of sides of the (cos θ, sin θ) polygon bound: 8 (S6).
    pub octagon_sides: usize,
    /// Relative MIP gap the contact planner is solved to: 1e-4 (decision 7).
    pub mip_gap: f64,
}

impl Default for ContactSettings {
    fn default() -> Self {
        ContactSettings {
            goal_weights: [1000.0, 1000.0, 10.0, 10.0],
            relative_weight: 1.0,
            time_weight: 2.0,
            terrain_weight: 100.0,
            height_scale: 10.0,
            height_threshold: 0.005,
            octagon_radius: std::f64::consts::SQRT_2 * std::f64::consts::PI / 4.0,
            octagon_sides: 8,
            mip_gap: 1e-4,
        }
    }
}

impl ContactSettings {
    /// Checks the settings: finite, weights ≥ 0, `κ, γ_z` > 0, `ρ` ≥ 1, at least 3 octagon sides,
    /// `mip_gap` in [0, 1). Errors name the field below `path` (e.g. `contact.time_weight`).
    pub fn validate(&self, path: &str) -> Result<(), PlannerError> {
        let f = |k: &str| js::join(path, k);
        for (i, &w) in self.goal_weights.iter().enumerate() {
            non_negative(w, &js::index(&f("goal_weights"), i))?;
        }
        non_negative(self.relative_weight, &f("relative_weight"))?;
        non_negative(self.time_weight, &f("time_weight"))?;
        non_negative(self.terrain_weight, &f("terrain_weight"))?;
        js::check_positive(self.height_scale, &f("height_scale"))?;
        js::check_positive(self.height_threshold, &f("height_threshold"))?;
        js::check_finite(self.octagon_radius, &f("octagon_radius"))?;
        if self.octagon_radius < 1.0 {
            return Err(js::invalid(
                &f("octagon_radius"),
                format!(
                    "must be >= 1 (a smaller polygon cuts off the unit circle), found {}",
                    self.octagon_radius
                ),
            ));
        }
        if self.octagon_sides < 3 {
            return Err(js::invalid(
                &f("octagon_sides"),
                format!("must be >= 3, found {}", self.octagon_sides),
            ));
        }
        crate::limits::check_count(
            &f("octagon_sides"),
            "sides",
            self.octagon_sides,
            crate::limits::MAX_OCTAGON_SIDES,
        )?;
        non_negative(self.mip_gap, &f("mip_gap"))?;
        if self.mip_gap >= 1.0 {
            return Err(js::invalid(
                &f("mip_gap"),
                format!("must be < 1, found {}", self.mip_gap),
            ));
        }
        Ok(())
    }
}

/// Stage-2 (motion planner) and ZMP-baseline settings: FORMULATION.md §3, §4.2–§4.4, §5, §12.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MotionSettings {
    /// Sampling period `dt` (s): 0.1 (§3).
    pub dt: f64,
    /// Full-support hold before the first phase (s): 1.5 (§3, `first_step_hold_s`).
    pub first_hold: f64,
    /// Hold per phase (s), split half before and half after the swing: 1.0 (§3).
    pub phase_hold: f64,
    /// Shortest swing (s): 0.75 (§3, `MIN_STEP_TIME`).
    pub min_swing: f64,
    /// Swing knot speed (m/s): 0.25 (§3, `step_speed / 2`); swing time is
    /// `max(min_swing, path length / swing_speed)`.
    pub swing_speed: f64,
    /// Swing clearance (m): 0.01 (§3). The swing apex is this far above the higher end of the
    /// step and above every region under the step's straight xy path ([`crate::swing`]).
    pub swing_clearance: f64,
    /// Recovery in full support after the last phase's closing `phase_hold / 2` (s): 1.5 (§3;
    /// the final hold is 0.5 + 1.5 s with the defaults).
    pub final_recovery: f64,
    /// Semi-axes of the CoM uncertainty ellipsoid `A_c` (m): (0.01, 0.01, 0.005) (§4.3).
    pub com_ellipsoid: [f64; 3],
    /// Diagonal of the disturbance metric `Q_w`: (1, 1, 1, s, s, s) with s = 1/0.1331 ≈ 7.513
    /// (§4.2).
    pub disturbance_weights: [f64; 6],
    /// Weights `w` of the weighted L1 norm of the centroidal angular momentum: (10, 10, 10) (§4.3).
    pub momentum_norm_weights: [f64; 3],
    /// Objective weight of Σ s_k (the `k_G` bound): 1 (§4.4).
    pub momentum_weight: f64,
    /// Objective weight of the margin, maximised (−weight · Σ ε_k): 0.01 (§4.4).
    pub margin_weight: f64,
    /// Objective weight of the acceleration norm ‖(r̈_1..r̈_n)‖: 1e-4 (§4.4).
    pub acceleration_weight: f64,
    /// ZMP baseline weight of the ZMP tracking term: 1 (§5).
    pub zmp_weight: f64,
    /// ZMP baseline weight `w_a` of the acceleration term: 1 (§5).
    pub zmp_acceleration_weight: f64,
    /// Support-polygon ZMP baseline: how far inside the support polygon (or the segment between
    /// two feet) the ZMP must stay (m): 0.005. Capped per sample at half the polygon's depth so
    /// the shrunk polygon is never empty.
    pub zmp_support_margin: f64,
    /// Gravity `g_0` (m/s²): 9.81 (conventions).
    pub gravity: f64,
}

impl Default for MotionSettings {
    fn default() -> Self {
        let s = 1.0 / 0.1331;
        MotionSettings {
            dt: 0.1,
            first_hold: 1.5,
            phase_hold: 1.0,
            min_swing: 0.75,
            swing_speed: 0.25,
            swing_clearance: 0.01,
            final_recovery: 1.5,
            com_ellipsoid: [0.01, 0.01, 0.005],
            disturbance_weights: [1.0, 1.0, 1.0, s, s, s],
            momentum_norm_weights: [10.0, 10.0, 10.0],
            momentum_weight: 1.0,
            margin_weight: 0.01,
            acceleration_weight: 1e-4,
            zmp_weight: 1.0,
            zmp_acceleration_weight: 1.0,
            zmp_support_margin: 0.005,
            gravity: 9.81,
        }
    }
}

impl MotionSettings {
    /// Checks the settings: finite; `dt`, `min_swing`, `swing_speed`, `gravity`, the ellipsoid
    /// semi-axes, `Q_w` and the momentum norm weights > 0; holds, clearance and objective weights
    /// ≥ 0. Errors name the field below `path` (e.g. `motion.dt`).
    pub fn validate(&self, path: &str) -> Result<(), PlannerError> {
        let f = |k: &str| js::join(path, k);
        js::check_positive(self.dt, &f("dt"))?;
        non_negative(self.first_hold, &f("first_hold"))?;
        js::check_positive(self.phase_hold, &f("phase_hold"))?;
        js::check_positive(self.min_swing, &f("min_swing"))?;
        js::check_positive(self.swing_speed, &f("swing_speed"))?;
        non_negative(self.swing_clearance, &f("swing_clearance"))?;
        non_negative(self.final_recovery, &f("final_recovery"))?;
        for (i, &x) in self.com_ellipsoid.iter().enumerate() {
            js::check_positive(x, &js::index(&f("com_ellipsoid"), i))?;
        }
        for (i, &x) in self.disturbance_weights.iter().enumerate() {
            js::check_positive(x, &js::index(&f("disturbance_weights"), i))?;
        }
        for (i, &x) in self.momentum_norm_weights.iter().enumerate() {
            js::check_positive(x, &js::index(&f("momentum_norm_weights"), i))?;
        }
        non_negative(self.momentum_weight, &f("momentum_weight"))?;
        non_negative(self.margin_weight, &f("margin_weight"))?;
        non_negative(self.acceleration_weight, &f("acceleration_weight"))?;
        non_negative(self.zmp_weight, &f("zmp_weight"))?;
        non_negative(self.zmp_acceleration_weight, &f("zmp_acceleration_weight"))?;
        non_negative(self.zmp_support_margin, &f("zmp_support_margin"))?;
        js::check_positive(self.gravity, &f("gravity"))?;
        Ok(())
    }
}

fn non_negative(x: f64, path: &str) -> Result<f64, PlannerError> {
    js::check_finite(x, path)?;
    if x < 0.0 {
        Err(js::invalid(path, format!("must be >= 0, found {x}")))
    } else {
        Ok(x)
    }
}

/// Deserialises a settings object (all fields defaulted, unknown ones rejected) from `v`, naming
/// the offending key in any error (`motion.dt: invalid type: string "x", expected f64`).
pub(crate) fn from_value<T: DeserializeOwned>(v: &Value, path: &str) -> Result<T, PlannerError> {
    let map = v.as_object().ok_or_else(|| {
        js::invalid(
            path,
            format!("expected an object, found {}", js::describe(v)),
        )
    })?;
    // Every field has a default, so a one-key object fails iff that key is at fault.
    for (key, val) in map {
        let mut single = Map::new();
        single.insert(key.clone(), val.clone());
        if let Err(e) = serde_json::from_value::<T>(Value::Object(single)) {
            return Err(js::invalid(&js::join(path, key), e.to_string()));
        }
    }
    serde_json::from_value::<T>(v.clone()).map_err(|e| js::invalid(path, e.to_string()))
}

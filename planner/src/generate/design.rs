//! What every family builds with: the seeded random source and its draws, the robot's
//! [`Geometry`] (half sizes, reach, lanes), and the [`Design`] a family returns.

use super::witness;
use crate::robot::Robot;
use rand::rngs::ChaCha8Rng;
use rand::RngExt;

/// The random source of every family (seeded once per scenario).
pub(crate) type Rng = ChaCha8Rng;

/// A uniform draw in `[lo, hi)`; `lo` when the interval is empty (a zero jitter).
pub(crate) fn unif(rng: &mut Rng, lo: f64, hi: f64) -> f64 {
    if hi > lo {
        rng.random_range(lo..hi)
    } else {
        lo
    }
}

/// A uniform draw in `[-a, a)` (0 for `a ≤ 0`).
pub(crate) fn jitter(rng: &mut Rng, a: f64) -> f64 {
    unif(rng, -a, a)
}

/// The robot constants the families design with (FORMULATION.md §1, planner/src/robot.rs).
#[derive(Debug, Clone)]
pub struct Geometry {
    /// Half-length of the nominal stance along the trunk's x (largest |L cos φ|).
    pub hx: f64,
    /// Half-width of the nominal stance (largest |L sin φ|).
    pub hy: f64,
    /// Reach box half-side `l_bnd` (S10).
    pub reach: f64,
    /// Largest step height change `dz` (S12).
    pub dz: f64,
    /// Largest yaw change per block (S11).
    pub yaw_step: f64,
    /// Nominal foot offsets at yaw 0, in leg order.
    pub offsets: Vec<[f64; 2]>,
    /// The robot's name.
    pub robot: String,
    /// The robot itself.
    pub model: Robot,
}

impl Geometry {
    /// The design constants of `robot`.
    pub fn of(robot: &Robot) -> Geometry {
        let offsets: Vec<[f64; 2]> = robot.legs.iter().map(|l| l.nominal_offset(0.0)).collect();
        let hx = offsets.iter().map(|o| o[0].abs()).fold(0.0, f64::max);
        let hy = offsets.iter().map(|o| o[1].abs()).fold(0.0, f64::max);
        Geometry {
            hx,
            hy,
            reach: robot.reach_half_side,
            dz: robot.max_step_height_change,
            yaw_step: robot.max_yaw_change,
            offsets,
            robot: robot.name.clone(),
            model: robot.clone(),
        }
    }

    /// The longest straight advance per block the witness walk can take (reach less 5 mm).
    pub fn stride(&self) -> f64 {
        self.reach - witness::REACH_SLACK
    }

    /// The distinct lateral foot lines `y` (left positive) of the nominal stance at yaw 0.
    pub fn lanes(&self) -> Vec<f64> {
        let mut ys: Vec<f64> = self.offsets.iter().map(|o| o[1]).collect();
        ys.sort_by(f64::total_cmp);
        ys.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        ys
    }
}

/// What a family builds: regions (name, CCW vertices), the trunk path the witness walk follows
/// (dense `[x, y, yaw]` samples from the start pose to the goal pose) and a description.
pub(crate) struct Design {
    pub regions: Vec<(String, Vec<[f64; 3]>)>,
    pub path: Vec<[f64; 3]>,
    pub description: String,
}

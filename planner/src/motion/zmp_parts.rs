//! The parts of the ZMP-tracking baseline (`zmp.rs`): `zmp_tracking` (the ZMP follows the
//! reference `p_d`) and `acceleration_squares` (the CoM acceleration is small).

use super::context::{MotionContext, MotionPart};
use crate::error::PlannerError;
use modeling::square;

/// The tracking term `w_z Σ_k ‖z_k − p_{d,xy}(t_k)‖²` (`motion.zmp_weight`), `z_k` of
/// [`MotionContext::zmp`].
pub struct ZmpTrackingPart;

impl MotionPart for ZmpTrackingPart {
    fn name(&self) -> &str {
        "zmp_tracking"
    }
    fn sample_rows(&self, cx: &mut MotionContext, k: usize) -> Result<(), PlannerError> {
        let w = cx.scenario.motion().zmp_weight;
        let p_d = cx.schedule.samples[k].p_d;
        for (ax, z) in cx.zmp(k)?.into_iter().enumerate() {
            cx.add_objective(w * square(z - p_d[ax]));
        }
        Ok(())
    }
}

/// The acceleration term of both ZMP baselines, `w_a Σ_k ‖r̈_k‖²`
/// (`motion.zmp_acceleration_weight`).
pub struct AccelerationSquaresPart;

impl MotionPart for AccelerationSquaresPart {
    fn name(&self) -> &str {
        "acceleration_squares"
    }
    fn sample_rows(&self, cx: &mut MotionContext, k: usize) -> Result<(), PlannerError> {
        let w = cx.scenario.motion().zmp_acceleration_weight;
        let (_, _, rdd) = cx.com(k)?;
        for v in rdd {
            cx.add_objective(w * square(v));
        }
        Ok(())
    }
}

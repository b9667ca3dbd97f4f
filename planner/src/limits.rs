//! Bounds on every size and magnitude that input controls (issue 10, part 3), and the goal / stall
//! rules of the receding horizon (part 7). All limits live here, as named constants, so the loaders,
//! the planners and the documentation (`scenarios/README.md`, "Limits") agree.
//!
//! Contract: an input beyond a limit is rejected **before** anything proportional to the offending
//! number is allocated or iterated, with [`PlannerError::InvalidField`] naming the field and the
//! limit (exit code 2 in the CLI). The work done for an accepted input is then bounded by these
//! numbers and by the file size.
//!
//! The budgets on the size of a stage-1 model and on the motion samples are checked against the
//! upper estimates of [`crate::estimate`] ([`ContactModelSize`](crate::estimate::ContactModelSize),
//! [`max_samples_estimate`](crate::estimate::max_samples_estimate)), computed before anything is
//! built.

use crate::error::PlannerError;

/// Largest scenario or robot file read (bytes): checked from the file's metadata before reading.
pub const MAX_SCENARIO_BYTES: u64 = 16 << 20;
/// Largest plan file read (bytes): a plan at every other limit stays below this.
pub const MAX_PLAN_BYTES: u64 = 256 << 20;
/// Largest |coordinate| (m) of any position in a scenario or plan (vertices, start, goal, feet).
pub const MAX_COORDINATE: f64 = 1.0e4;
/// Most legs of a robot.
pub const MAX_LEGS: usize = 12;
/// Most movable footsteps per receding plan (`horizon.steps`).
pub const MAX_STEPS: usize = 64;
/// Most receding plans (`horizon.plans`).
pub const MAX_PLANS: usize = 100;
/// Most safe regions of a scenario.
pub const MAX_REGIONS: usize = 2000;
/// Most vertices of one region.
pub const MAX_VERTICES: usize = 1000;
/// Most edges of the linearised friction cone (`friction_edges`).
pub const MAX_FRICTION_EDGES: usize = 16;
/// Largest accepted friction coefficient.
pub const MAX_FRICTION: f64 = 100.0;
/// Most sides of the yaw polygon (`contact.octagon_sides`).
pub const MAX_OCTAGON_SIDES: usize = 64;
/// Most samples of a motion schedule (stage 2, and each trajectory of a plan file).
pub const MAX_SAMPLES: usize = 100_000;
/// Most knots of one swing path of a plan file (strider writes at most 4).
pub const MAX_SWING_KNOTS: usize = 16;
/// Most binaries of one stage-1 model (estimated before building).
pub const MAX_MODEL_BINARIES: usize = 20_000;
/// Most lowered rows of one stage-1 model (estimated before building).
pub const MAX_MODEL_ROWS: usize = 100_000;

/// The goal counts as reached when the trunk (the stance centroid, S7) is within this distance
/// (m, in the plane) of the goal trunk position; no further receding plans are solved.
pub const GOAL_TOLERANCE: f64 = 0.01;
/// A receding plan that brings the trunk less than this much (m) closer to the goal is a stall:
/// replanning stops and the goal is reported as not reached.
pub const STALL_PROGRESS: f64 = 0.01;

/// `PlannerError::InvalidField` for a count beyond its limit.
pub fn too_many(field: &str, what: &str, found: usize, limit: usize) -> PlannerError {
    PlannerError::InvalidField {
        field: field.to_string(),
        message: format!("{found} {what} exceeds the limit of {limit} (planner::limits)"),
    }
}

/// Checks a count against its limit, naming `field`.
pub fn check_count(
    field: &str,
    what: &str,
    found: usize,
    limit: usize,
) -> Result<(), PlannerError> {
    if found > limit {
        Err(too_many(field, what, found, limit))
    } else {
        Ok(())
    }
}

/// Checks a coordinate: finite and `|x| ≤` [`MAX_COORDINATE`], naming `field`.
pub fn check_coordinate(x: f64, field: &str) -> Result<(), PlannerError> {
    if !x.is_finite() || x.abs() > MAX_COORDINATE {
        return Err(PlannerError::InvalidField {
            field: field.to_string(),
            message: format!(
                "coordinate {x:e} exceeds the limit |x| <= {MAX_COORDINATE:e} m (planner::limits::MAX_COORDINATE)"
            ),
        });
    }
    Ok(())
}

/// Checks a file's size from its metadata before it is read.
pub fn check_file_size(path: &std::path::Path, limit: u64) -> Result<(), PlannerError> {
    match std::fs::metadata(path) {
        Ok(m) if m.is_file() && m.len() > limit => Err(PlannerError::InvalidField {
            field: path.display().to_string(),
            message: format!(
                "the file has {} bytes, more than the limit of {limit} bytes (planner::limits)",
                m.len()
            ),
        }),
        // Missing files, directories and the like are reported by the read that follows.
        _ => Ok(()),
    }
}

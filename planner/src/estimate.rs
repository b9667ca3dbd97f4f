//! Upper estimates of the work an input asks for, computed from its numbers before anything is
//! built, so the budgets of [`crate::limits`] can refuse it first.
//!
//! Model size (stage 1, FORMULATION.md §2.3): [`ContactModelSize::estimate`] counts, without
//! building anything, the binaries and lowered rows of one receding plan from the formulation's
//! structure. With `N_f` movable steps, `n` legs, `B = N_f / n` blocks, regions with `h_r` edges,
//! `σ` yaw segments per function and block, and `s` octagon sides:
//!
//! - binaries: `N_f (R + 2)` (S13 region choice, S17 up/down) `+ 2 B σ` (S3 segments) + the gait
//!   (`N_f²` entries of T for the matrix encoding, `B · patterns` for the pattern encoding);
//! - rows: `N_f (Σ_r (h_r + 2) + 12)` (S9–S13, S17) `+ B (s + 2 + 4 σ)` (S3, S4, S6, S11) + the
//!   gait (`(4 + n/2) N_f²` for the matrix encoding's S14–S16, S18; `4 n N_f` for the patterns).
//!
//! The counts are upper estimates, fitted to the lowered models: a test checks
//! `actual ≤ estimate ≤ 6 · actual` on every library scenario, both robots, 1–3 blocks and both
//! gait encodings. The budgets [`MAX_MODEL_BINARIES`] and [`MAX_MODEL_ROWS`] sit about two orders
//! of magnitude above one plan of `steps.json` (measured: 192 binaries, 641 rows).
//!
//! The bound on motion samples is enforced twice: at scenario load with an upper estimate of the
//! schedule's duration ([`max_samples_estimate`]), and exactly in `Schedule::new` before the
//! samples are allocated (the path a `plan.json` with huge coordinates takes in `strider check`).

use crate::error::PlannerError;
use crate::limits::{MAX_MODEL_BINARIES, MAX_MODEL_ROWS};
use crate::robot::Robot;

/// The estimated size of one stage-1 model (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContactModelSize {
    /// Binary variables.
    pub binaries: usize,
    /// Lowered rows.
    pub rows: usize,
}

impl ContactModelSize {
    /// The estimate for `steps` movable steps of `robot` over regions with `edges[r]` edges each,
    /// with the matrix (`matrix_gait = true`) or the pattern gait encoding and `octagon_sides`.
    /// Saturating arithmetic: any input gives a number, never an overflow.
    pub fn estimate(
        robot: &Robot,
        edges: &[usize],
        steps: usize,
        octagon_sides: usize,
        matrix_gait: bool,
    ) -> ContactModelSize {
        let n = robot.legs.len().max(1);
        let blocks = steps / n;
        let regions = edges.len();
        // Yaw segments per function and block (S3): the grid spans 2·Δ rounded out to multiples
        // of π, with two breakpoints per grid point.
        let delta = robot.max_yaw_change.abs().min(std::f64::consts::PI) * blocks as f64;
        let sigma = 2 * ((2.0 * delta / std::f64::consts::PI).ceil() as usize + 2);
        let region_rows: usize = edges
            .iter()
            .fold(0usize, |a, &h| a.saturating_add(h.saturating_add(2)));
        let sq = steps.saturating_mul(steps);
        let (gait_bin, gait_rows) = if matrix_gait {
            (sq, sq.saturating_mul(4 + n / 2))
        } else {
            let patterns = crate::contact::patterns::swing_patterns(
                robot,
                crate::contact::patterns::MAX_PATTERNS,
            )
            .map(|p| p.len())
            .unwrap_or(crate::contact::patterns::MAX_PATTERNS);
            (
                blocks.saturating_mul(patterns),
                steps.saturating_mul(n).saturating_mul(4),
            )
        };
        let binaries = steps
            .saturating_mul(regions.saturating_add(2))
            .saturating_add(blocks.saturating_mul(2 * sigma))
            .saturating_add(gait_bin);
        let rows = steps
            .saturating_mul(region_rows.saturating_add(12))
            .saturating_add(
                blocks.saturating_mul(octagon_sides.saturating_add(2).saturating_add(4 * sigma)),
            )
            .saturating_add(gait_rows);
        ContactModelSize { binaries, rows }
    }

    /// Checks the estimate against [`MAX_MODEL_BINARIES`] and [`MAX_MODEL_ROWS`].
    pub fn check(&self, steps: usize, regions: usize) -> Result<(), PlannerError> {
        if self.binaries > MAX_MODEL_BINARIES || self.rows > MAX_MODEL_ROWS {
            return Err(PlannerError::InvalidField {
                field: "horizon.steps".into(),
                message: format!(
                    "the stage-1 model of {steps} steps over {regions} region(s) would have about \
                     {} binaries and {} rows, more than the limits of {MAX_MODEL_BINARIES} binaries \
                     and {MAX_MODEL_ROWS} rows (planner::limits): plan fewer steps per plan, or use \
                     fewer regions or fewer vertices",
                    self.binaries, self.rows
                ),
            });
        }
        Ok(())
    }
}

/// An upper estimate of the number of motion samples of `total_steps` planned steps (FORMULATION.md
/// §3): at most one phase per step, each swing at most `max(min_swing, path / swing_speed)` with
/// the longest path the reach and shape boxes allow (`2·clearance + Δz_max + √2 (reach + shape +
/// L/4)` per axis pair), then a hold of `phase_hold`; plus the first and last holds.
pub fn max_samples_estimate(
    robot: &Robot,
    motion: &crate::scenario::settings::MotionSettings,
    total_steps: usize,
) -> f64 {
    let l_max = robot.legs.iter().map(|l| l.hip_radius).fold(0.0, f64::max);
    let path = 2.0 * motion.swing_clearance
        + robot.max_step_height_change
        + std::f64::consts::SQRT_2 * (robot.reach_half_side + robot.shape_half_side + 0.25 * l_max);
    let swing = motion.min_swing.max(path / motion.swing_speed);
    let k = total_steps as f64;
    let duration = motion.first_hold
        + motion.phase_hold
        + motion.final_recovery
        + k * (swing + motion.phase_hold);
    // Each interval contributes ⌈length / dt⌉ ≤ length / dt + 1 samples; 2k + 1 intervals, + 1 end.
    duration / motion.dt + 2.0 * k + 2.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::formulation::{ContactFormulation, GaitEncoding};
    use crate::contact::input::PlanInput;
    use crate::contact::model::ContactModel;
    use crate::limits::MAX_SAMPLES;
    use crate::scenario::Scenario;

    fn library(name: &str) -> Scenario {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../scenarios")
            .join(format!("{name}.json"));
        Scenario::from_file(path).expect("library scenario loads")
    }

    /// Builds and lowers the first stage-1 model; returns (binaries, rows) actually generated.
    fn actual(s: &Scenario, robot: &Robot, steps: usize, gait: GaitEncoding) -> (usize, usize) {
        let n = robot.legs.len();
        let start: Vec<[f64; 3]> = robot
            .nominal_stance([0.0, 0.0], 0.0)
            .into_iter()
            .map(|[x, y]| [x, y, 0.0])
            .collect();
        let goal: Vec<[f64; 3]> = start.iter().map(|p| [p[0] + 1.0, p[1], 0.0]).collect();
        assert_eq!(start.len(), n);
        let input = PlanInput {
            robot,
            regions: s.regions(),
            start,
            start_yaw: 0.0,
            goal,
            goal_yaw: 0.0,
            steps,
            settings: s.contact(),
            // Unpruned: the estimate bounds the model before pruning shrinks it (and a start at
            // the origin need not stand on these scenarios' regions).
            formulation: ContactFormulation {
                gait,
                region_pruning: false,
                ..ContactFormulation::default()
            },
            last_swing: Vec::new(),
        };
        let cm = ContactModel::build(&input).expect("model builds");
        let form = modeling::MilpForm::from_model(&cm.model).expect("model lowers");
        let binaries = form.integrality.iter().filter(|&&b| b).count();
        (binaries, form.row_lo.len())
    }

    /// The estimate is an upper bound of the lowered model on every library scenario, both gait
    /// encodings and both robots; prints the measured sizes that calibrate the budgets.
    #[test]
    fn estimate_bounds_the_lowered_model() {
        let mut checked = 0;
        for name in ["flat", "steps", "blocks", "tilted"] {
            let s = library(name);
            for robot in [Robot::littledog(), Robot::hexapod()] {
                let n = robot.legs.len();
                for steps in [n, 2 * n, 3 * n] {
                    for gait in [GaitEncoding::Patterns, GaitEncoding::Matrix] {
                        let (bin, rows) = actual(&s, &robot, steps, gait);
                        let edges: Vec<usize> =
                            s.regions().iter().map(|r| r.halfspaces().len()).collect();
                        let est = ContactModelSize::estimate(
                            &robot,
                            &edges,
                            steps,
                            s.contact().octagon_sides,
                            gait == GaitEncoding::Matrix,
                        );
                        eprintln!(
                            "{name:<7} {:<9} steps {steps:>2} {gait:?}: binaries {bin} (estimate {}), rows {rows} (estimate {})",
                            robot.name, est.binaries, est.rows
                        );
                        assert!(
                            est.binaries >= bin && est.rows >= rows,
                            "{name} {} {steps} {gait:?}: estimate {est:?} below actual ({bin}, {rows})",
                            robot.name
                        );
                        // Not absurdly loose either: within a factor 6 of the actual size.
                        assert!(
                            est.binaries <= 6 * bin.max(1) && est.rows <= 6 * rows.max(1),
                            "{name} {} {steps} {gait:?}: estimate {est:?} far above actual ({bin}, {rows})",
                            robot.name
                        );
                        checked += 1;
                    }
                }
            }
        }
        assert_eq!(checked, 4 * 2 * 3 * 2);
    }

    #[test]
    fn estimate_saturates_instead_of_overflowing() {
        let robot = Robot::littledog();
        let est = ContactModelSize::estimate(&robot, &[usize::MAX, 4], usize::MAX, 8, true);
        assert_eq!(est.rows, usize::MAX);
        assert!(est.check(usize::MAX, 2).is_err());
    }

    #[test]
    fn library_scenarios_are_far_inside_the_limits() {
        for name in ["flat", "steps", "blocks", "tilted"] {
            let s = library(name);
            let h = s.horizon();
            let est = max_samples_estimate(s.robot(), s.motion(), h.steps * h.plans);
            assert!(est < MAX_SAMPLES as f64 / 10.0, "{name}: {est} samples");
        }
    }
}

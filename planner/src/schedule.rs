//! From the gait to a timed support schedule (FORMULATION.md §3), the input of stage 2.
//!
//! Timeline: an initial hold of `first_hold + phase_hold/2` (2.0 s) in full support; then per
//! phase a swing of `T_sw = max(min_swing, path / swing_speed)` (path: lift to `clearance` above
//! the higher end and the terrain under the step, travel, drop — `(z_top − a_z) + ‖(b − a)_xy‖ +
//! (z_top − b_z)` with `z_top` of [`crate::swing`]; the slowest swinging leg sets the phase)
//! followed by a hold of
//! `phase_hold` (1.0 s) in full support; after the last swing, `phase_hold/2 + final_recovery`
//! (2.0 s). Total `T = 4.0 + 0.75K + 1.0(K − 1)` for K phases of 0.75 s swings.
//!
//! Sampling: each interval `[a, b)` gives `a, a + dt, …` (< b), and the plan's end time is added,
//! so `n_T = 31 + 18K` with 0.75 s swings. Per sample: the stance legs and their contacts (foot
//! position, region normal, friction), the disturbance point `p_d` = mean of the stance feet, and
//! the nominal CoM `r̄`: the centroid of the current feet + `(0, 0, h_c)` in full support; during a
//! swing, the linear interpolation in time from the centroid at lift-off to the centroid at
//! touchdown (each + `h_c`). The last sample copies the previous one's `r̄` and `p_d` (§3).
//!
//! Swing paths: every planned footstep gets its [`SwingPath`] (knots of [`crate::swing`]) timed
//! over its phase's swing interval.

use crate::contact::ContactPlan;
use crate::cwc::Contact;
use crate::error::PlannerError;
use crate::scenario::Scenario;
use crate::swing::{SwingPath, SwingShape};
use nalgebra::Vector3;

/// One support interval.
#[derive(Clone, Debug, PartialEq)]
pub struct Interval {
    /// Start time (s).
    pub start: f64,
    /// End time (s).
    pub end: f64,
    /// Legs in the air (empty for full support).
    pub swing: Vec<usize>,
    /// Global phase index of the swing (`None` for a hold).
    pub phase: Option<usize>,
}

/// One sample of the schedule.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// Index of the support interval.
    pub interval: usize,
    /// Stance legs, in the robot's order.
    pub stance: Vec<usize>,
    /// Their contacts (same order as `stance`).
    pub contacts: Vec<Contact>,
    /// Disturbance point `p_d` (mean of the stance feet).
    pub p_d: Vector3<f64>,
    /// Nominal CoM `r̄`.
    pub r_bar: Vector3<f64>,
}

/// The timed support schedule of a contact plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    /// Support intervals in time order.
    pub intervals: Vec<Interval>,
    /// Samples in time order.
    pub samples: Vec<Sample>,
    /// The swing of every planned footstep, in phase order (within a phase, in the order of the
    /// phase's `swing` list).
    pub swings: Vec<SwingPath>,
}

fn mean(ps: &[Vector3<f64>]) -> Vector3<f64> {
    ps.iter().fold(Vector3::zeros(), |a, p| a + p) / ps.len().max(1) as f64
}

impl Schedule {
    /// Builds the schedule of `plan` with the timing of `scenario.motion()`.
    pub fn new(plan: &ContactPlan, scenario: &Scenario) -> Result<Schedule, PlannerError> {
        let ms = scenario.motion();
        let robot = scenario.robot();
        let n = robot.legs.len();
        let bad = |message: String| PlannerError::InvalidField {
            field: "motion".into(),
            message,
        };
        if !(ms.dt > 0.0)
            || !(ms.phase_hold > 0.0)
            || !(ms.min_swing > 0.0)
            || !(ms.swing_speed > 0.0)
        {
            return Err(bad(
                "dt, phase_hold, min_swing and swing_speed must be positive".into(),
            ));
        }
        if plan.footsteps.len() < n || !plan.footsteps.len().is_multiple_of(n) {
            return Err(bad(format!(
                "{} footsteps for {n} legs",
                plan.footsteps.len()
            )));
        }
        let h = robot.com_height;
        let region_of = |name: &str| scenario.regions().iter().position(|r| r.name() == name);
        // Current foothold (footstep index) of every leg while walking through the phases.
        let mut current: Vec<usize> = (0..n).collect();
        let contact_of = |idx: usize| -> Result<Contact, PlannerError> {
            let f = &plan.footsteps[idx];
            let r = region_of(&f.region).ok_or_else(|| {
                bad(format!(
                    "footstep {idx} names unknown region `{}`",
                    f.region
                ))
            })?;
            let nrm = scenario.regions()[r].normal();
            Ok(Contact::new(
                Vector3::new(f.position[0], f.position[1], f.position[2]),
                Vector3::new(nrm[0], nrm[1], nrm[2]),
                scenario.region_friction(r),
            ))
        };
        let pos = |idx: usize| {
            let p = plan.footsteps[idx].position;
            Vector3::new(p[0], p[1], p[2])
        };
        // Next footstep of each leg after `idx` (same leg, next block).
        let mut intervals = Vec::new();
        let mut t = ms.first_hold + ms.phase_hold / 2.0;
        intervals.push(Interval {
            start: 0.0,
            end: t,
            swing: Vec::new(),
            phase: None,
        });
        // For each interval: the feet before (lift-off) and after (touchdown).
        let mut feet_at: Vec<(Vec<usize>, Vec<usize>)> = vec![(current.clone(), current.clone())];
        // Per phase: (footstep landed on, leg, shape) of each swinging leg.
        let mut shapes: Vec<Vec<(usize, usize, SwingShape)>> = Vec::new();
        for (k, ph) in plan.phases.iter().enumerate() {
            let swing: Vec<usize> = ph.swing.iter().filter_map(|l| robot.leg_index(l)).collect();
            if swing.is_empty() || swing.len() != ph.swing.len() {
                return Err(bad(format!(
                    "phase {} has no (known) swinging legs",
                    ph.index
                )));
            }
            let before = current.clone();
            let mut duration = ms.min_swing;
            let mut phase_shapes = Vec::new();
            for &l in &swing {
                // The footstep's position in the list (not its `index` field, which a plan file
                // may get wrong: `Plan::validate` reports that and still builds the schedule).
                let next = plan
                    .footsteps
                    .iter()
                    .position(|f| f.phase == ph.index && f.leg_index == l)
                    .ok_or_else(|| {
                        bad(format!(
                            "phase {} swings {} but no footstep lands",
                            ph.index, robot.legs[l].name
                        ))
                    })?;
                let (a, b) = (pos(current[l]), pos(next));
                let shape = SwingShape::plan(a, b, scenario.regions(), ms.swing_clearance);
                let top = shape.points.iter().fold(a.z.max(b.z), |m, p| m.max(p.z));
                let path = (top - a.z) + ((b - a).xy()).norm() + (top - b.z);
                duration = duration.max(path / ms.swing_speed);
                phase_shapes.push((next, l, shape));
                current[l] = next;
            }
            shapes.push(phase_shapes);
            if stance_count(n, &swing) < 2 {
                return Err(bad(format!(
                    "phase {} leaves fewer than 2 feet on the ground",
                    ph.index
                )));
            }
            intervals.push(Interval {
                start: t,
                end: t + duration,
                swing,
                phase: Some(k + 1),
            });
            feet_at.push((before, current.clone()));
            t += duration;
            let hold = if k + 1 == plan.phases.len() {
                ms.phase_hold / 2.0 + ms.final_recovery
            } else {
                ms.phase_hold
            };
            intervals.push(Interval {
                start: t,
                end: t + hold,
                swing: Vec::new(),
                phase: None,
            });
            feet_at.push((current.clone(), current.clone()));
            t += hold;
        }
        // Bound the samples before allocating them: a swing's time grows with the step's length,
        // so far-apart footholds (e.g. a plan file with huge coordinates) would ask for billions.
        let count = intervals.iter().fold(1.0f64, |a, iv| {
            a + ((iv.end - iv.start) / ms.dt - 1e-9).ceil().max(1.0)
        });
        if !(count <= crate::limits::MAX_SAMPLES as f64) {
            return Err(PlannerError::InvalidField {
                field: "schedule".into(),
                message: format!(
                    "these footsteps and motion.dt = {} s give {count:.3e} motion samples over \
                     {t:.3e} s, more than the limit of {} (planner::limits::MAX_SAMPLES)",
                    ms.dt,
                    crate::limits::MAX_SAMPLES
                ),
            });
        }
        if let Some(ii) = intervals.iter().position(|iv| !(iv.end - iv.start > 1e-9)) {
            return Err(bad(format!("support interval {ii} has zero length")));
        }
        let mut samples = Vec::new();
        for (ii, iv) in intervals.iter().enumerate() {
            let (before, after) = &feet_at[ii];
            let stance: Vec<usize> = (0..n).filter(|l| !iv.swing.contains(l)).collect();
            let contacts: Vec<Contact> = stance
                .iter()
                .map(|&l| contact_of(before[l]))
                .collect::<Result<_, _>>()?;
            let p_d = mean(&stance.iter().map(|&l| pos(before[l])).collect::<Vec<_>>());
            let lift = mean(&before.iter().map(|&i| pos(i)).collect::<Vec<_>>())
                + Vector3::new(0.0, 0.0, h);
            let land = mean(&after.iter().map(|&i| pos(i)).collect::<Vec<_>>())
                + Vector3::new(0.0, 0.0, h);
            let steps = ((iv.end - iv.start) / ms.dt - 1e-9).ceil().max(1.0) as usize;
            for m in 0..steps {
                let ts = iv.start + m as f64 * ms.dt;
                let s = ((ts - iv.start) / (iv.end - iv.start)).clamp(0.0, 1.0);
                let r_bar = lift + (land - lift) * s;
                samples.push(Sample {
                    t: ts,
                    interval: ii,
                    stance: stance.clone(),
                    contacts: contacts.clone(),
                    p_d,
                    r_bar,
                });
            }
        }
        // The end time, copying the previous sample's data (§3).
        if let Some(last) = samples.last().cloned() {
            samples.push(Sample { t, ..last });
        }
        let swings = intervals
            .iter()
            .filter_map(|iv| Some((iv, iv.phase?)))
            .zip(&shapes)
            .flat_map(|((iv, k), phase_shapes)| {
                phase_shapes.iter().map(move |(step, l, shape)| SwingPath {
                    footstep: *step,
                    leg: robot.legs[*l].name.clone(),
                    phase: plan.phases[k - 1].index,
                    knots: shape.timed(iv.start, iv.end),
                })
            })
            .collect();
        Ok(Schedule {
            intervals,
            samples,
            swings,
        })
    }

    /// Total duration (s).
    pub fn duration(&self) -> f64 {
        self.samples.last().map(|s| s.t).unwrap_or(0.0)
    }
}

fn stance_count(n: usize, swing: &[usize]) -> usize {
    n - swing.len()
}

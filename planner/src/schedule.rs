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

use crate::contact::plan::{ContactPlan, Phase};
use crate::cwc::rays::Contact;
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

/// A `motion` field error with `message`.
fn bad(message: String) -> PlannerError {
    PlannerError::InvalidField {
        field: "motion".into(),
        message,
    }
}

/// The position of footstep `idx` of `plan`.
fn pos(plan: &ContactPlan, idx: usize) -> Vector3<f64> {
    let p = plan.footsteps[idx].position;
    Vector3::new(p[0], p[1], p[2])
}

/// The contact (position, region normal, friction) of footstep `idx` of `plan`.
fn contact_of(
    plan: &ContactPlan,
    scenario: &Scenario,
    idx: usize,
) -> Result<Contact, PlannerError> {
    let f = &plan.footsteps[idx];
    let r = scenario
        .regions()
        .iter()
        .position(|r| r.name() == f.region)
        .ok_or_else(|| {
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
}

/// The number of samples `[a, a + dt, …) < b` of an interval of length `len`.
fn interval_steps(len: f64, dt: f64) -> f64 {
    (len / dt - 1e-9).ceil().max(1.0)
}

/// The support intervals of a plan before sampling.
struct Timeline {
    /// Support intervals in time order.
    intervals: Vec<Interval>,
    /// For each interval: the feet (footstep indices per leg) before (lift-off) and after
    /// (touchdown).
    feet_at: Vec<(Vec<usize>, Vec<usize>)>,
    /// Per phase: (footstep landed on, leg, shape) of each swinging leg.
    shapes: Vec<Vec<(usize, usize, SwingShape)>>,
    /// End time of the plan.
    end: f64,
}

impl Timeline {
    /// Walks through the phases of `plan`, timing every swing and hold.
    fn new(plan: &ContactPlan, scenario: &Scenario) -> Result<Timeline, PlannerError> {
        let ms = scenario.motion();
        let n = scenario.robot().legs.len();
        // Current foothold (footstep index) of every leg while walking through the phases.
        let mut current: Vec<usize> = (0..n).collect();
        let mut t = ms.first_hold + ms.phase_hold / 2.0;
        let mut tl = Timeline {
            intervals: vec![Interval {
                start: 0.0,
                end: t,
                swing: Vec::new(),
                phase: None,
            }],
            feet_at: vec![(current.clone(), current.clone())],
            shapes: Vec::new(),
            end: 0.0,
        };
        for (k, ph) in plan.phases.iter().enumerate() {
            let before = current.clone();
            let (swing, duration) = tl.swing_phase(plan, scenario, ph, &mut current)?;
            if stance_count(n, &swing) < 2 {
                return Err(bad(format!(
                    "phase {} leaves fewer than 2 feet on the ground",
                    ph.index
                )));
            }
            tl.intervals.push(Interval {
                start: t,
                end: t + duration,
                swing,
                phase: Some(k + 1),
            });
            tl.feet_at.push((before, current.clone()));
            t += duration;
            let hold = if k + 1 == plan.phases.len() {
                ms.phase_hold / 2.0 + ms.final_recovery
            } else {
                ms.phase_hold
            };
            tl.intervals.push(Interval {
                start: t,
                end: t + hold,
                swing: Vec::new(),
                phase: None,
            });
            tl.feet_at.push((current.clone(), current.clone()));
            t += hold;
        }
        tl.end = t;
        Ok(tl)
    }

    /// Plans the swings of phase `ph` from the feet `current` (updated to the touchdowns),
    /// records their shapes and returns the swinging legs and the phase's swing duration.
    fn swing_phase(
        &mut self,
        plan: &ContactPlan,
        scenario: &Scenario,
        ph: &Phase,
        current: &mut [usize],
    ) -> Result<(Vec<usize>, f64), PlannerError> {
        let ms = scenario.motion();
        let robot = scenario.robot();
        let swing: Vec<usize> = ph.swing.iter().filter_map(|l| robot.leg_index(l)).collect();
        if swing.is_empty() || swing.len() != ph.swing.len() {
            return Err(bad(format!(
                "phase {} has no (known) swinging legs",
                ph.index
            )));
        }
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
            let (a, b) = (pos(plan, current[l]), pos(plan, next));
            let shape = SwingShape::plan(a, b, scenario.regions(), ms.swing_clearance);
            let top = shape.points.iter().fold(a.z.max(b.z), |m, p| m.max(p.z));
            let path = (top - a.z) + ((b - a).xy()).norm() + (top - b.z);
            duration = duration.max(path / ms.swing_speed);
            phase_shapes.push((next, l, shape));
            current[l] = next;
        }
        self.shapes.push(phase_shapes);
        Ok((swing, duration))
    }

    /// Rejects timelines with too many samples or a zero-length interval.
    fn check(&self, dt: f64) -> Result<(), PlannerError> {
        // Bound the samples before allocating them: a swing's time grows with the step's length,
        // so far-apart footholds (e.g. a plan file with huge coordinates) would ask for billions.
        let count = self
            .intervals
            .iter()
            .fold(1.0f64, |a, iv| a + interval_steps(iv.end - iv.start, dt));
        if !(count <= crate::limits::MAX_SAMPLES as f64) {
            return Err(PlannerError::InvalidField {
                field: "schedule".into(),
                message: format!(
                    "these footsteps and motion.dt = {} s give {count:.3e} motion samples over \
                     {:.3e} s, more than the limit of {} (planner::limits::MAX_SAMPLES)",
                    dt,
                    self.end,
                    crate::limits::MAX_SAMPLES
                ),
            });
        }
        if let Some(ii) = self
            .intervals
            .iter()
            .position(|iv| !(iv.end - iv.start > 1e-9))
        {
            return Err(bad(format!("support interval {ii} has zero length")));
        }
        Ok(())
    }

    /// Samples every interval every `dt`, then adds the end time (§3).
    fn samples(
        &self,
        plan: &ContactPlan,
        scenario: &Scenario,
    ) -> Result<Vec<Sample>, PlannerError> {
        let ms = scenario.motion();
        let n = scenario.robot().legs.len();
        let lift_height = Vector3::new(0.0, 0.0, scenario.robot().com_height);
        let centroid =
            |feet: &[usize]| mean(&feet.iter().map(|&i| pos(plan, i)).collect::<Vec<_>>());
        let mut samples = Vec::new();
        for (ii, iv) in self.intervals.iter().enumerate() {
            let (before, after) = &self.feet_at[ii];
            let stance: Vec<usize> = (0..n).filter(|l| !iv.swing.contains(l)).collect();
            let contacts: Vec<Contact> = stance
                .iter()
                .map(|&l| contact_of(plan, scenario, before[l]))
                .collect::<Result<_, _>>()?;
            let p_d = mean(
                &stance
                    .iter()
                    .map(|&l| pos(plan, before[l]))
                    .collect::<Vec<_>>(),
            );
            let lift = centroid(before) + lift_height;
            let land = centroid(after) + lift_height;
            let steps = interval_steps(iv.end - iv.start, ms.dt) as usize;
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
            samples.push(Sample {
                t: self.end,
                ..last
            });
        }
        Ok(samples)
    }

    /// The timed swing path of every planned footstep, in phase order.
    fn swings(&self, plan: &ContactPlan, scenario: &Scenario) -> Vec<SwingPath> {
        let robot = scenario.robot();
        self.intervals
            .iter()
            .filter_map(|iv| Some((iv, iv.phase?)))
            .zip(&self.shapes)
            .flat_map(|((iv, k), phase_shapes)| {
                phase_shapes.iter().map(move |(step, l, shape)| SwingPath {
                    footstep: *step,
                    leg: robot.legs[*l].name.clone(),
                    phase: plan.phases[k - 1].index,
                    knots: shape.timed(iv.start, iv.end),
                })
            })
            .collect()
    }
}

impl Schedule {
    /// Builds the schedule of `plan` with the timing of `scenario.motion()`.
    pub fn new(plan: &ContactPlan, scenario: &Scenario) -> Result<Schedule, PlannerError> {
        let ms = scenario.motion();
        let n = scenario.robot().legs.len();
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
        let timeline = Timeline::new(plan, scenario)?;
        timeline.check(ms.dt)?;
        let samples = timeline.samples(plan, scenario)?;
        let swings = timeline.swings(plan, scenario);
        Ok(Schedule {
            intervals: timeline.intervals,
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

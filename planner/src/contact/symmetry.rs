//! Which leg may be required to swing first: symmetry breaking that is valid for the plan at hand.
//!
//! FORMULATION.md §2 (S14) fixes `T₁₁ = 1`: the first leg (FL) swings in phase 1. That is a choice,
//! not a consequence of the model: on a terrain where another leg should lead, it cuts off the
//! optimum. What *is* valid is a consequence of a symmetry. When the first plan's data are
//! mirror-symmetric about the start trunk's sagittal line — the robot (every leg `ℓ` has a mirror
//! leg `m(ℓ)` with the same hip radius and hip angle `−φ_ℓ`, and the swing sets map onto swing
//! sets), the start and goal stances, both yaws (0, the grid of [`YawGrid`](super::YawGrid) and
//! the octagon are then symmetric under `θ → −θ`) and the set of regions (each region's reflection
//! is a region with the same vertices and friction) — the reflection of any feasible plan is
//! feasible with the same cost and swaps `ℓ` with `m(ℓ)` in every phase. So one of the two has
//!
//! ```text
//! T[m(0), 1] ≤ T[0, 1]        (leg 0's mirror swings in phase 1 only if leg 0 does)
//! ```
//!
//! and adding that row keeps an optimum ([`FirstSwing::Auto`], the default). Without the
//! symmetry nothing is added. [`FirstSwing::FirstLeg`] keeps the paper's `T₁₁ = 1` as an explicit,
//! possibly cutting choice, and [`FirstSwing::Free`] adds nothing.

use super::formulation::FirstSwing;
use super::input::PlanInput;

/// Tolerance of the symmetry test (m and rad).
const TOL: f64 = 1e-9;

/// The first-phase rule a first plan gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FirstPhaseRule {
    /// Leg `0` must swing in phase 1.
    Leads(usize),
    /// `mirror` may swing in phase 1 only together with `leg`.
    MirrorAfter {
        /// The leg that leads (0).
        leg: usize,
        /// Its mirror leg.
        mirror: usize,
    },
}

impl FirstSwing {
    /// The rule for the first plan `input` (`None`: no row).
    pub fn rule(self, input: &PlanInput) -> Option<FirstPhaseRule> {
        match self {
            FirstSwing::Free => None,
            FirstSwing::FirstLeg => Some(FirstPhaseRule::Leads(0)),
            FirstSwing::Auto => {
                let m = mirror_symmetry(input)?;
                (m[0] != 0).then_some(FirstPhaseRule::MirrorAfter {
                    leg: 0,
                    mirror: m[0],
                })
            }
        }
    }
}

impl FirstPhaseRule {
    /// Whether a first group of swinging legs satisfies the rule.
    pub fn allows(&self, group: &[usize]) -> bool {
        match *self {
            FirstPhaseRule::Leads(l) => group.contains(&l),
            FirstPhaseRule::MirrorAfter { leg, mirror } => {
                !group.contains(&mirror) || group.contains(&leg)
            }
        }
    }
}

fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let r = a.rem_euclid(t);
    if r > std::f64::consts::PI {
        r - t
    } else {
        r
    }
}

/// The leg permutation `m` of the robot's mirror symmetry about its trunk's x axis (hip radius
/// equal, hip angle negated, swing sets mapped onto swing sets), if it has one.
pub fn mirror_legs(robot: &crate::robot::Robot) -> Option<Vec<usize>> {
    let legs = &robot.legs;
    let m: Vec<usize> = legs
        .iter()
        .map(|a| {
            legs.iter().position(|b| {
                (a.hip_radius - b.hip_radius).abs() <= TOL
                    && wrap(a.hip_angle + b.hip_angle).abs() <= TOL
            })
        })
        .collect::<Option<_>>()?;
    if (0..m.len()).any(|l| m[m[l]] != l) {
        return None;
    }
    let sorted = |s: &[usize]| {
        let mut v = s.to_vec();
        v.sort_unstable();
        v
    };
    let sets: Vec<Vec<usize>> = robot.swing_sets.iter().map(|s| sorted(s)).collect();
    let all_mapped = sets.iter().all(|s| {
        let image = sorted(&s.iter().map(|&l| m[l]).collect::<Vec<_>>());
        sets.contains(&image)
    });
    all_mapped.then_some(m)
}

/// The leg permutation of a mirror symmetry of the plan's data about the horizontal line
/// through the start stance's centroid (start and goal yaw 0), if there is one.
pub fn mirror_symmetry(input: &PlanInput) -> Option<Vec<usize>> {
    if input.start_yaw.abs() > TOL || input.goal_yaw.abs() > TOL || !input.last_swing.is_empty() {
        return None;
    }
    let m = mirror_legs(input.robot)?;
    let n = m.len();
    if input.start.len() != n || input.goal.len() != n {
        return None;
    }
    let y0 = input.start.iter().map(|f| f[1]).sum::<f64>() / n as f64;
    let reflect = |p: [f64; 3]| [p[0], 2.0 * y0 - p[1], p[2]];
    let close = |a: [f64; 3], b: [f64; 3]| (0..3).all(|k| (a[k] - b[k]).abs() <= 1e-7);
    let stance_ok = |s: &[[f64; 3]]| (0..n).all(|l| close(reflect(s[l]), s[m[l]]));
    if !stance_ok(&input.start) || !stance_ok(&input.goal) {
        return None;
    }
    let regions_ok = input.regions.iter().all(|r| {
        let image: Vec<[f64; 3]> = r.vertices().iter().map(|&v| reflect(v)).collect();
        input.regions.iter().any(|q| {
            q.friction() == r.friction()
                && q.vertices().len() == image.len()
                && image
                    .iter()
                    .all(|&v| q.vertices().iter().any(|&w| close(v, w)))
        })
    });
    regions_ok.then_some(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::Robot;

    #[test]
    fn built_in_robots_are_mirror_symmetric() {
        // FL, FR, BL, BR ↔ FR, FL, BR, BL.
        assert_eq!(mirror_legs(&Robot::littledog()), Some(vec![1, 0, 3, 2]));
        let hex = Robot::hexapod();
        let m = mirror_legs(&hex).expect("the hexapod is symmetric");
        for (l, &k) in m.iter().enumerate() {
            assert_ne!(l, k, "no hexapod leg is on the axis");
            assert!((hex.legs[l].hip_angle + hex.legs[k].hip_angle).abs() < 1e-9);
        }
    }

    #[test]
    fn asymmetric_robots_have_no_mirror() {
        let mut r = Robot::littledog();
        r.legs[0].hip_angle += 0.01;
        assert_eq!(mirror_legs(&r), None);
        let mut r = Robot::littledog();
        r.legs[1].hip_radius *= 1.1;
        assert_eq!(mirror_legs(&r), None);
        // Swing sets {FL, BR}, {FR, BL} map onto each other; {FL, BR} alone does not.
        let mut r = Robot::littledog();
        r.swing_sets = vec![vec![0, 3]];
        assert_eq!(mirror_legs(&r), None);
    }

    #[test]
    fn rules_allow_the_right_first_groups() {
        let lead = FirstPhaseRule::Leads(0);
        assert!(lead.allows(&[0, 3]) && !lead.allows(&[1, 2]) && !lead.allows(&[3]));
        let mirror = FirstPhaseRule::MirrorAfter { leg: 0, mirror: 1 };
        assert!(mirror.allows(&[0, 3]) && mirror.allows(&[3]) && mirror.allows(&[0, 1]));
        assert!(!mirror.allows(&[1, 2]) && !mirror.allows(&[1]));
        // Under the mirror, every group or its image is allowed.
        let m = [1usize, 0, 3, 2];
        for bits in 1u32..16 {
            let g: Vec<usize> = (0..4).filter(|l| bits >> l & 1 == 1).collect();
            let image: Vec<usize> = g.iter().map(|&l| m[l]).collect();
            assert!(mirror.allows(&g) || mirror.allows(&image), "{g:?}");
        }
    }
}

//! SVG plots of a [`planner::Plan`], written by `strider plan` beside `plan.json` (plotters' SVG
//! backend; text stays text, so no fonts are needed to write them).
//!
//! [`write_plots`] writes five files:
//!
//! - `phases.svg` — the gait phase diagram (the paper's Figs. 9/11): one row per leg, one column
//!   per gait phase, a filled cell where that leg swings. Dashed vertical lines mark where one
//!   receding stage-1 plan hands over to the next.
//! - `footsteps.svg` — top view (equal x/y scale) of the safe regions, filled with a colour that
//!   encodes their height (colour bar at the side, and each region labelled with its name and
//!   height), the footholds of each leg in the leg's own colour and marker, joined in order (the
//!   initial stance hollow), and the robust plan's CoM path.
//! - `com.svg` — CoM x, y and z (m) over time, one panel each, robust plan (stage 2, FORMULATION.md
//!   §4.4) against the ZMP baseline (§5).
//! - `margin.svg` — the signed CWC margin ε (§4.2) over time, robust against ZMP (the latter
//!   scored with zero centroidal angular momentum, §4.5), with the zero line marked: samples below
//!   it are dynamically infeasible under the disturbance model (the paper's Figs. 10/13).
//! - `momentum.svg` — the weighted norm ‖k_G‖_{w,1} = Σₐ wₐ·|k_G,a| of the robust plan's
//!   centroidal angular momentum, with the weights w the planner bounded
//!   (`motion.momentum_norm_weights`, computed by [`planner::motion::weighted_momentum_norm`]),
//!   and the planner's bound s (§4.3) over time.
//!
//! The code follows the plots: [`phases`], [`footsteps`], and [`series`] (the three time-series
//! plots, with the axis ranges, tick labels and curves the footstep map shares); [`legend`] draws
//! titles and legends, [`style`] holds fonts, colours and markers.

mod chart;
mod footsteps;
mod legend;
mod phases;
mod series;
mod style;

pub(crate) use style::height_color;

use chart::DrawResult;
use planner::Plan;
use std::path::{Path, PathBuf};

/// The files [`write_plots`] writes, in order.
pub const PLOT_FILES: [&str; 5] = [
    "phases.svg",
    "footsteps.svg",
    "com.svg",
    "margin.svg",
    "momentum.svg",
];

/// Writes the five plots of [`PLOT_FILES`] for `plan` into `dir` (created if missing) and
/// returns their paths in that order. An error names the file that could not be written.
pub fn write_plots(plan: &Plan, dir: &Path) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    type Plot = fn(&Plan, &Path) -> DrawResult;
    let plots: [Plot; 5] = [
        phases::phases,
        footsteps::footsteps,
        series::com,
        series::margin,
        series::momentum,
    ];
    let mut written = Vec::with_capacity(plots.len());
    for (name, plot) in PLOT_FILES.iter().zip(plots) {
        let path = dir.join(name);
        let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| plot(plan, &path)));
        match outcome {
            Ok(Ok(())) => written.push(path),
            Ok(Err(e)) => return Err(format!("{}: {e}", path.display())),
            Err(_) => return Err(format!("{}: the plotting library failed", path.display())),
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner::contact::Footstep;
    use planner::contact::{ContactSolve, Phase};
    use planner::motion::MotionPlan;
    use planner::motion::MotionSample;
    use planner::plan::{RegionInfo, RobotInfo};

    fn sample(t: f64, margin: f64) -> MotionSample {
        MotionSample {
            t,
            com: [0.1 * t, 0.01 * t.sin(), 0.13],
            com_velocity: [0.1, 0.0, 0.0],
            com_acceleration: [0.0; 3],
            angular_momentum: [0.0; 3],
            angular_momentum_rate: [0.0; 3],
            centroidal_momentum: [0.001 * t, -0.002, 0.0],
            momentum_bound: Some(0.05),
            contacts: Vec::new(),
            cwc_margin: margin,
            eps_in: margin,
            r_eq: 0.0,
        }
    }

    /// A motion with one sample per margin, 0.1 s apart.
    pub(super) fn motion(margins: &[f64]) -> MotionPlan {
        MotionPlan {
            seconds: 0.0,
            build_seconds: 0.0,
            status: "optimal".into(),
            objective: 0.0,
            variables: 0,
            constraints: 0,
            momentum_norm_weights: [10.0, 10.0, 10.0],
            samples: margins
                .iter()
                .enumerate()
                .map(|(k, &m)| sample(0.1 * k as f64, m))
                .collect(),
        }
    }

    /// A four-leg trot of two blocks on one ground region, with a robust and a ZMP motion.
    pub(super) fn tiny_plan() -> Plan {
        let legs: Vec<String> = ["FL", "FR", "BL", "BR"].map(String::from).to_vec();
        let mut footsteps = Vec::new();
        for block in 0..3 {
            for (i, leg) in legs.iter().enumerate() {
                footsteps.push(Footstep {
                    index: block * 4 + i,
                    leg: leg.clone(),
                    leg_index: i,
                    position: [
                        0.1 * block as f64 + if i < 2 { 0.1 } else { -0.1 },
                        if i % 2 == 0 { 0.07 } else { -0.07 },
                        0.0,
                    ],
                    yaw: 0.0,
                    region: "ground".into(),
                    phase: if block == 0 {
                        0
                    } else {
                        2 * block - 1 + usize::from(i == 1 || i == 2)
                    },
                    plan: 0,
                });
            }
        }
        let phases = (1..=4)
            .map(|k| Phase {
                index: k,
                swing: if k % 2 == 1 {
                    vec!["FL".into(), "BR".into()]
                } else {
                    vec!["FR".into(), "BL".into()]
                },
            })
            .collect();
        Plan {
            format: planner::plan::PLAN_FORMAT.into(),
            scenario: "tiny".into(),
            robot: RobotInfo {
                name: "littledog".into(),
                legs,
                mass: 2.7,
            },
            friction: 1.0,
            friction_edges: 4,
            regions: vec![RegionInfo {
                name: "ground".into(),
                vertices: vec![
                    [-1.0, -1.0, 0.0],
                    [2.0, -1.0, 0.0],
                    [2.0, 1.0, 0.0],
                    [-1.0, 1.0, 0.0],
                ],
                normal: [0.0, 0.0, 1.0],
            }],
            footsteps,
            phases,
            contact_solves: vec![ContactSolve {
                plan: 0,
                backend: "test".into(),
                status: "optimal".into(),
                objective: 0.0,
                best_bound: 0.0,
                gap: 0.0,
                seconds: 0.0,
                nodes: 0,
                variables: 0,
                constraints: 0,
                integers: 0,
            }],
            motion: motion(&[1.0, 0.5, 0.8, 1.2]),
            zmp_baseline: motion(&[0.9, -0.3, 0.2, 1.0]),
            zmp_kind: planner::ZmpKind::Tracking,
            zmp_support_polygon: None,
            goal_reached: true,
            shortfall: None,
            swing: Vec::new(),
        }
    }

    /// A fresh directory name under the system's temporary directory.
    pub(super) fn temp_dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("strider-plots-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn plots_writes_five_svgs_with_their_labels() {
        let dir = temp_dir("labels");
        let paths = write_plots(&tiny_plan(), &dir).unwrap();
        assert_eq!(paths.len(), 5);
        let expect: [&[&str]; 5] = [
            &["Gait phase diagram", "gait phase", "FL", "BR"],
            &[
                "Footholds and terrain",
                "x (m)",
                "y (m)",
                "ground: z = 0.0 cm",
                "FR (2 steps)",
            ],
            &[
                "Centre of mass",
                "CoM x (m)",
                "CoM z (m)",
                "time t (s)",
                "ZMP baseline",
            ],
            &["CWC margin", "CWC margin ε (N)", "min -0.300 N", "ε = 0"],
            &["Centroidal angular momentum", "bound s", "kg·m²/s"],
        ];
        for (path, words) in paths.iter().zip(expect) {
            let svg = std::fs::read_to_string(path).unwrap();
            assert!(svg.starts_with("<svg"), "{}", path.display());
            for w in words {
                assert!(svg.contains(w), "{} lacks `{w}`", path.display());
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn plots_survive_an_empty_or_degenerate_plan() {
        let dir = temp_dir("empty");
        let mut plan = tiny_plan();
        plan.footsteps.clear();
        plan.phases.clear();
        plan.regions.clear();
        plan.motion.samples.clear();
        plan.zmp_baseline = motion(&[f64::NAN, f64::INFINITY]);
        assert_eq!(write_plots(&plan, &dir).unwrap().len(), 5);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn plots_name_the_file_that_fails() {
        let file = temp_dir("not-a-dir");
        std::fs::write(&file, "x").unwrap();
        let err = write_plots(&tiny_plan(), &file.join("sub")).unwrap_err();
        assert!(err.contains("sub"), "{err}");
        let _ = std::fs::remove_file(&file);
    }
}

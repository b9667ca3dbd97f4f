//! The CoM integration shared by the robust planner and the ZMP baselines (the `com`, `boundary`
//! and `ellipsoid` parts) (FORMULATION.md §4.4):
//! trapezoidal position, backward-Euler velocity, and the boundary conditions `r_{1,xy} = r̄_{1,xy}`,
//! `r_{n,xy} = r̄_{n,xy}`; the CoM ellipsoid `‖A_c⁻¹(r_k − r̄_k)‖ ≤ 1` (an infinite semi-axis drops
//! that axis).

use crate::schedule::Schedule;
use modeling::{LinExpr, Model, ModelError, Var, VarKind};

/// CoM position, velocity and acceleration variables of one sample.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ComVars {
    pub r: [Var; 3],
    pub rd: [Var; 3],
    pub rdd: [Var; 3],
}

const AXES: [&str; 3] = ["x", "y", "z"];

pub(crate) fn vec3(m: &mut Model, name: &str, k: usize) -> Result<[Var; 3], ModelError> {
    let mut out = Vec::with_capacity(3);
    for a in AXES {
        out.push(m.add_var(
            format!("{name}[{k}].{a}"),
            VarKind::Continuous,
            f64::NEG_INFINITY,
            f64::INFINITY,
        )?);
    }
    Ok([out[0], out[1], out[2]])
}

/// The CoM variables of every sample and their integration rows.
pub(crate) fn declare_com_vars(
    m: &mut Model,
    schedule: &Schedule,
) -> Result<Vec<ComVars>, ModelError> {
    let n = schedule.samples.len();
    let mut vars = Vec::with_capacity(n);
    for k in 0..n {
        vars.push(ComVars {
            r: vec3(m, "r", k)?,
            rd: vec3(m, "rd", k)?,
            rdd: vec3(m, "rdd", k)?,
        });
    }
    for k in 0..n.saturating_sub(1) {
        let dt = schedule.samples[k + 1].t - schedule.samples[k].t;
        let (a, b) = (vars[k], vars[k + 1]);
        for (ax, name) in AXES.iter().enumerate() {
            m.add_constraint(
                format!("trapezoid[{k}].{name}"),
                (b.r[ax] - a.r[ax] - (dt / 2.0) * a.rd[ax] - (dt / 2.0) * b.rd[ax]).equals(0.0),
            )?;
            m.add_constraint(
                format!("euler[{k}].{name}"),
                (b.rd[ax] - a.rd[ax] - dt * b.rdd[ax]).equals(0.0),
            )?;
        }
    }
    Ok(vars)
}

/// `r_{1,xy} = r̄_{1,xy}` and `r_{n,xy} = r̄_{n,xy}`.
pub(crate) fn declare_boundary(
    m: &mut Model,
    schedule: &Schedule,
    vars: &[ComVars],
) -> Result<(), ModelError> {
    let n = vars.len();
    if let (Some(first), Some(last)) = (schedule.samples.first(), schedule.samples.last()) {
        for ax in 0..2 {
            m.add_constraint(
                format!("start.{}", AXES[ax]),
                LinExpr::from(vars[0].r[ax]).equals(first.r_bar[ax]),
            )?;
            m.add_constraint(
                format!("end.{}", AXES[ax]),
                LinExpr::from(vars[n - 1].r[ax]).equals(last.r_bar[ax]),
            )?;
        }
    }
    Ok(())
}

/// The CoM ellipsoids `‖A_c⁻¹(r_k − r̄_k)‖ ≤ 1` (an infinite semi-axis drops that axis).
pub(crate) fn declare_ellipsoids(
    m: &mut Model,
    schedule: &Schedule,
    vars: &[ComVars],
    ellipsoid: [f64; 3],
) -> Result<(), ModelError> {
    for (k, s) in schedule.samples.iter().enumerate() {
        // An infinite semi-axis leaves that axis free (the support-polygon ZMP baseline).
        let entries: Vec<LinExpr> = (0..3)
            .filter(|&ax| ellipsoid[ax].is_finite())
            .map(|ax| (1.0 / ellipsoid[ax]) * (vars[k].r[ax] - s.r_bar[ax]))
            .collect();
        m.add_soc(format!("ellipsoid[{k}]"), LinExpr::constant(1.0), entries)?;
    }
    Ok(())
}

//! The CWC margin (FORMULATION.md §4.2) and the required contact wrench (§4.2, §4.5).
//!
//! Required wrench about the origin, with `g = (0, 0, −g₀)`:
//!
//! ```text
//! w = ( m(r̈ − g) ; k̇_O − r × m g ),        r × m g = m g₀ (−r_y, r_x, 0)
//! ```
//!
//! and, for zero centroidal angular momentum (§4.5), `k̇_O = m r × r̈`, so
//! `w = (f ; r × f)` with `f = m(r̈ − g)`.
//!
//! A disturbance wrench `w_d` acting at `p_d` enters as `T(p_d) w_d`,
//! `T(p_d) = [[I, 0], [[p_d]×, I]]`, and ranges over the ball `w_dᵀ Q_w w_d ≤ ε²`. Row by row,
//!
//! ```text
//! ν_i = sqrt(a_iᵀ T Q_w⁻¹ Tᵀ a_i),       ε*(w) = min_i (−a_iᵀ w) / ν_i     (over A_in)
//! ```
//!
//! Degenerate cones (§4.2 "Recommended", FORMULATION.md decision 4): the margin `ε_in` is taken
//! over the inequality rows only, and the equality residual `r_eq = ‖A_eq w‖` is reported. The
//! signed margin is `ε̃ = ε_in` if `r_eq ≤ tol`, else `−r_eq/ν_eq`. With several equality rows
//! the basis of `A_eq` is not unique, so `r_eq/ν_eq` is generalised to the size of the smallest
//! disturbance that restores the equalities, `sqrt(rᵀ G⁻¹ r)` with `r = A_eq w` and
//! `G = A_eq T Q_w⁻¹ Tᵀ A_eqᵀ`; it is basis-independent, equals `|a_eqᵀ w|/ν_eq` for one row, and
//! is never smaller than the worst single row `max_j |a_jᵀ w|/ν_j`.

use nalgebra::{DMatrix, DVector, Matrix6, Vector3, Vector6};

use super::cone::WrenchCone;
use crate::error::PlannerError;

/// Gravitational acceleration g₀ (m/s²), FORMULATION.md conventions.
pub const G0: f64 = 9.81;

/// Default wrench weights `Q_w = diag(1, 1, 1, s, s, s)`, `s = 1/0.1331 ≈ 7.513` (§4.2).
pub const DEFAULT_Q_W: [f64; 6] = [1.0, 1.0, 1.0, 7.513, 7.513, 7.513];

/// Default relative tolerance on the equality residual: `r_eq ≤ eq_tol·max(1, ‖w‖)` counts as
/// satisfied.
pub const DEFAULT_EQ_TOL: f64 = 1e-6;

/// The disturbance model of the margin: weights `Q_w` (diagonal), disturbance point `p_d`, and
/// the equality tolerance used for the signed margin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarginParams {
    /// Diagonal of `Q_w` (force weights first, then torque weights); all finite and > 0.
    pub q_w: [f64; 6],
    /// Disturbance point `p_d` (world frame), e.g. the stance centroid.
    pub p_d: Vector3<f64>,
    /// Relative equality tolerance: `r_eq ≤ eq_tol·max(1, ‖w‖)` counts as satisfied.
    pub eq_tol: f64,
}

impl Default for MarginParams {
    /// `Q_w` = [`DEFAULT_Q_W`], `p_d = 0`, `eq_tol` = [`DEFAULT_EQ_TOL`].
    fn default() -> Self {
        MarginParams {
            q_w: DEFAULT_Q_W,
            p_d: Vector3::zeros(),
            eq_tol: DEFAULT_EQ_TOL,
        }
    }
}

impl MarginParams {
    /// Default weights and tolerance, disturbance at `p_d`.
    pub fn at(p_d: Vector3<f64>) -> Self {
        MarginParams {
            p_d,
            ..Self::default()
        }
    }

    /// Checks that `Q_w` is finite and positive, `p_d` finite and `eq_tol` finite and ≥ 0.
    pub fn validate(&self) -> Result<(), PlannerError> {
        for (i, q) in self.q_w.iter().enumerate() {
            if !(q.is_finite() && *q > 0.0) {
                return Err(PlannerError::InvalidCwcParameter {
                    name: format!("q_w[{i}]"),
                    message: format!("wrench weights must be finite and > 0, got {q}"),
                });
            }
        }
        if !self.p_d.iter().all(|x| x.is_finite()) {
            return Err(PlannerError::InvalidCwcParameter {
                name: "p_d".into(),
                message: format!(
                    "disturbance point ({}, {}, {}) is not finite",
                    self.p_d.x, self.p_d.y, self.p_d.z
                ),
            });
        }
        if !(self.eq_tol.is_finite() && self.eq_tol >= 0.0) {
            return Err(PlannerError::InvalidCwcParameter {
                name: "eq_tol".into(),
                message: format!("must be finite and >= 0, got {}", self.eq_tol),
            });
        }
        Ok(())
    }

    /// `T(p_d) = [[I, 0], [[p_d]×, I]]`: maps a disturbance (force, moment about `p_d`) to a
    /// wrench about the origin.
    pub fn disturbance_map(&self) -> Matrix6<f64> {
        let mut t = Matrix6::identity();
        t.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&self.p_d.cross_matrix());
        t
    }

    /// `M = T(p_d) Q_w⁻¹ T(p_d)ᵀ`, the metric with `ν_i = sqrt(a_iᵀ M a_i)`.
    pub fn metric(&self) -> Matrix6<f64> {
        let t = self.disturbance_map();
        let q_inv =
            Matrix6::from_diagonal(&Vector6::from_iterator(self.q_w.iter().map(|q| 1.0 / q)));
        t * q_inv * t.transpose()
    }

    /// `ν = sqrt(aᵀ T Q_w⁻¹ Tᵀ a)` for one row `a` (§4.2).
    pub fn row_scaling(&self, a: &Vector6<f64>) -> f64 {
        a.dot(&(self.metric() * a)).max(0.0).sqrt()
    }
}

/// The margin of one wrench (§4.2): `ε_in` over the facets, the equality residual and the signed
/// margin of the "Recommended" degenerate treatment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CwcMargin {
    /// `ε_in = min_i (−a_iᵀ w)/ν_i` over the inequality rows; `+∞` if there are none. Negative
    /// when `w` violates a facet.
    pub eps_in: f64,
    /// The facet attaining `ε_in` (row index into [`WrenchCone::inequalities`]), if any.
    pub binding_facet: Option<usize>,
    /// Equality residual `r_eq = ‖A_eq w‖` (0 for a full-dimensional cone).
    pub r_eq: f64,
    /// `r_eq` in disturbance units, `sqrt(rᵀ G⁻¹ r)` (module docs); `|a_eqᵀ w|/ν_eq` for one row.
    pub eq_distance: f64,
    /// Whether `r_eq ≤ eq_tol·max(1, ‖w‖)`.
    pub equality_satisfied: bool,
    /// Signed margin `ε̃`: `ε_in` if the equalities hold, else `−eq_distance`.
    pub signed: f64,
}

impl WrenchCone {
    /// Row scalings `ν_i` of the inequality rows for the disturbance model `params` (§4.2).
    pub fn scalings(&self, params: &MarginParams) -> Result<Vec<f64>, PlannerError> {
        params.validate()?;
        Ok(scalings_of(self.inequalities(), &params.metric()))
    }

    /// Row scalings `ν_eq,j` of the equality rows, defined as for the inequalities.
    pub fn equality_scalings(&self, params: &MarginParams) -> Result<Vec<f64>, PlannerError> {
        params.validate()?;
        Ok(scalings_of(self.equalities(), &params.metric()))
    }

    /// The margin of the required wrench `w` (§4.2, "Recommended" treatment of equality rows).
    /// Errors on a non-finite `w` or invalid `params`.
    pub fn margin(
        &self,
        w: &Vector6<f64>,
        params: &MarginParams,
    ) -> Result<CwcMargin, PlannerError> {
        params.validate()?;
        if !w.iter().all(|x| x.is_finite()) {
            return Err(PlannerError::InvalidCwcParameter {
                name: "w".into(),
                message: format!("wrench {:?} is not finite", w.as_slice()),
            });
        }
        let metric = params.metric();
        let wd = DVector::from_column_slice(w.as_slice());

        let nu = scalings_of(self.inequalities(), &metric);
        let values = self.inequalities() * &wd;
        let mut eps_in = f64::INFINITY;
        let mut binding_facet = None;
        for (i, (v, n)) in values.iter().zip(nu.iter()).enumerate() {
            let e = -v / n;
            if e < eps_in {
                eps_in = e;
                binding_facet = Some(i);
            }
        }

        let eq = self.equalities();
        let r = eq * &wd;
        let r_eq = r.norm();
        let eq_distance = if eq.nrows() == 0 || r_eq == 0.0 {
            0.0
        } else {
            let m = DMatrix::from_column_slice(6, 6, metric.as_slice());
            let g = eq * m * eq.transpose();
            let chol = g.cholesky().ok_or_else(|| PlannerError::CwcNumerical {
                message:
                    "the equality-row metric A_eq T Q_w^-1 T^T A_eq^T is not positive definite"
                        .into(),
            })?;
            r.dot(&chol.solve(&r)).max(0.0).sqrt()
        };
        let equality_satisfied = r_eq <= params.eq_tol * w.norm().max(1.0);
        let signed = if equality_satisfied {
            eps_in
        } else {
            -eq_distance
        };
        Ok(CwcMargin {
            eps_in,
            binding_facet,
            r_eq,
            eq_distance,
            equality_satisfied,
            signed,
        })
    }
}

fn scalings_of(rows: &DMatrix<f64>, metric: &Matrix6<f64>) -> Vec<f64> {
    rows.row_iter()
        .map(|r| {
            let a = Vector6::from_iterator(r.iter().copied());
            a.dot(&(metric * a)).max(0.0).sqrt()
        })
        .collect()
}

/// Required contact wrench about the origin (§4.2): `w = (m(r̈ − g); k̇_O − r × m g)` with
/// `g = (0, 0, −g₀)`, for CoM `com`, CoM acceleration `com_acc`, rate of angular momentum about
/// the origin `kdot_o` and mass `mass`.
pub fn required_wrench(
    com: &Vector3<f64>,
    com_acc: &Vector3<f64>,
    kdot_o: &Vector3<f64>,
    mass: f64,
) -> Vector6<f64> {
    required_wrench_with_gravity(com, com_acc, kdot_o, mass, G0)
}

/// [`required_wrench`] with gravity `g₀` given (the scenario's `motion.gravity`).
pub fn required_wrench_with_gravity(
    com: &Vector3<f64>,
    com_acc: &Vector3<f64>,
    kdot_o: &Vector3<f64>,
    mass: f64,
    g0: f64,
) -> Vector6<f64> {
    let g = Vector3::new(0.0, 0.0, -g0);
    let f = mass * (com_acc - g);
    let tau = kdot_o - com.cross(&(mass * g));
    Vector6::new(f.x, f.y, f.z, tau.x, tau.y, tau.z)
}

/// Required wrench for zero centroidal angular momentum (§4.5): `k̇_O = m r × r̈`, so
/// `w = (f; r × f)` with `f = m(r̈ − g)`.
pub fn required_wrench_zero_cam(
    com: &Vector3<f64>,
    com_acc: &Vector3<f64>,
    mass: f64,
) -> Vector6<f64> {
    required_wrench(com, com_acc, &(mass * com.cross(com_acc)), mass)
}

/// [`required_wrench_zero_cam`] with gravity `g₀` given.
pub fn required_wrench_zero_cam_with_gravity(
    com: &Vector3<f64>,
    com_acc: &Vector3<f64>,
    mass: f64,
    g0: f64,
) -> Vector6<f64> {
    required_wrench_with_gravity(com, com_acc, &(mass * com.cross(com_acc)), mass, g0)
}

#[cfg(test)]
mod tests {
    use super::super::rays::Contact;
    use super::super::test_support::{
        centroid, diagonal_pair, little_dog_feet, stance, Lcg, COM_HEIGHT, MASS,
    };
    use super::*;

    fn static_wrench(com: &Vector3<f64>) -> Vector6<f64> {
        required_wrench(com, &Vector3::zeros(), &Vector3::zeros(), MASS)
    }

    /// `Q_w^{-1/2}` applied to a vector.
    fn q_inv_sqrt(params: &MarginParams, v: &Vector6<f64>) -> Vector6<f64> {
        Vector6::from_fn(|i, _| v[i] / params.q_w[i].sqrt())
    }

    #[test]
    fn littledog_static_margin_is_4_845() {
        let legs = [0, 1, 2, 3];
        let cone = WrenchCone::from_contacts(&stance(&legs, 1.0, &Vector3::z()), 4).unwrap();
        let params = MarginParams::at(centroid(&legs));
        let w = static_wrench(&Vector3::new(0.0, 0.0, COM_HEIGHT));
        let m = cone.margin(&w, &params).unwrap();
        assert!((m.eps_in - 4.845).abs() < 1e-3, "eps {}", m.eps_in);
        assert_eq!(m.signed, m.eps_in);
        assert_eq!(m.r_eq, 0.0);
        assert!(m.equality_satisfied);
    }

    #[test]
    fn margin_is_the_largest_disturbance_ball_inside_the_cone() {
        // Independent of the ε formula: sample disturbances T Q_w^{-1/2} u, ‖u‖ = 1.
        let legs = [0, 1, 2, 3];
        let cone = WrenchCone::from_contacts(&stance(&legs, 0.5, &Vector3::z()), 4).unwrap();
        let params = MarginParams::at(centroid(&legs) + Vector3::new(0.01, -0.02, 0.1));
        let w = required_wrench(
            &Vector3::new(0.01, 0.005, COM_HEIGHT),
            &Vector3::new(0.3, -0.2, 0.5),
            &Vector3::new(0.01, 0.0, -0.02),
            MASS,
        );
        let m = cone.margin(&w, &params).unwrap();
        assert!(m.eps_in > 0.0);
        let t = params.disturbance_map();
        let mut rng = Lcg::new(11);
        for _ in 0..2000 {
            let u = Vector6::from_fn(|_, _| rng.range(-1.0, 1.0)).normalize();
            let d = t * q_inv_sqrt(&params, &u);
            assert!(cone.contains(&(w + 0.999 * m.eps_in * d), 0.0));
        }
        // The worst direction for the binding facet a: u ∝ Q^{-1/2} Tᵀ a.
        let a = cone.inequality(m.binding_facet.unwrap()).unwrap();
        let u = q_inv_sqrt(&params, &(t.transpose() * a)).normalize();
        let d = t * q_inv_sqrt(&params, &u);
        assert!(cone.contains(&(w + 0.999 * m.eps_in * d), 1e-12));
        assert!(!cone.contains(&(w + 1.001 * m.eps_in * d), 0.0));
    }

    #[test]
    fn friction_and_com_offset_shrink_the_margin() {
        let legs = [0, 1, 2, 3];
        let params = MarginParams::at(centroid(&legs));
        let w = static_wrench(&Vector3::new(0.0, 0.0, COM_HEIGHT));
        let eps = |mu: f64, w: &Vector6<f64>| {
            WrenchCone::from_contacts(&stance(&legs, mu, &Vector3::z()), 4)
                .unwrap()
                .margin(w, &params)
                .unwrap()
                .eps_in
        };
        let e1 = eps(1.0, &w);
        let e05 = eps(0.5, &w);
        assert!(e05 > 0.0 && e05 < e1, "mu 0.5: {e05}, mu 1: {e1}");
        // CoM moved outside the support polygon: negative margin.
        let outside = static_wrench(&Vector3::new(0.09, 0.0, COM_HEIGHT));
        assert!(eps(1.0, &outside) < 0.0);
    }

    #[test]
    fn diagonal_pair_equality_residual() {
        let legs = diagonal_pair();
        let feet = little_dog_feet();
        for mu in [1.0, 0.5] {
            let cone = WrenchCone::from_contacts(&stance(&legs, mu, &Vector3::z()), 4).unwrap();
            let params = MarginParams::at(centroid(&legs));
            // CoM above the diagonal: at the centre and a third of the way to FR.
            for s in [0.0, 1.0 / 3.0] {
                let com = s * feet[1] + Vector3::new(0.0, 0.0, COM_HEIGHT);
                let m = cone.margin(&static_wrench(&com), &params).unwrap();
                assert!(m.r_eq < 1e-12, "mu {mu} s {s}: r_eq {}", m.r_eq);
                assert!(m.equality_satisfied);
                assert!(m.eps_in > 0.0, "mu {mu}: eps_in {}", m.eps_in);
                assert_eq!(m.signed, m.eps_in);
            }
            // Off the diagonal: r_eq > 0 and the signed margin is −|a_eqᵀ w|/ν_eq.
            let com = Vector3::new(0.01, 0.01, COM_HEIGHT);
            let w = static_wrench(&com);
            let m = cone.margin(&w, &params).unwrap();
            let a = cone.equality(0).unwrap();
            let nu_eq = cone.equality_scalings(&params).unwrap()[0];
            assert!(m.r_eq > 0.1);
            assert!((m.r_eq - a.dot(&w).abs()).abs() < 1e-12);
            assert!(!m.equality_satisfied);
            assert!((m.signed + a.dot(&w).abs() / nu_eq).abs() < 1e-12);
        }
    }

    #[test]
    fn required_wrench_formulas() {
        let r = Vector3::new(0.02, -0.03, 0.13);
        let w = static_wrench(&r);
        let mg = MASS * G0;
        let expected = Vector6::new(0.0, 0.0, mg, mg * r.y, -mg * r.x, 0.0);
        assert!((w - expected).norm() < 1e-12, "{w}");

        let rdd = Vector3::new(0.4, -0.1, 0.7);
        let z = required_wrench_zero_cam(&r, &rdd, MASS);
        let f = MASS * (rdd + Vector3::new(0.0, 0.0, G0));
        let tau = r.cross(&f);
        assert!((z - Vector6::new(f.x, f.y, f.z, tau.x, tau.y, tau.z)).norm() < 1e-12);
        let kdot = Vector3::new(0.05, 0.02, -0.01);
        let k = required_wrench(&r, &rdd, &kdot, MASS);
        assert!(
            (k.fixed_rows::<3>(3).into_owned() - (kdot + mg * Vector3::new(r.y, -r.x, 0.0))).norm()
                < 1e-12
        );
    }

    #[test]
    fn scalings_match_the_formula_and_p_d_moves_them() {
        let cone =
            WrenchCone::from_contacts(&stance(&[0, 1, 2, 3], 1.0, &Vector3::z()), 4).unwrap();
        let at0 = MarginParams::default();
        let nu0 = cone.scalings(&at0).unwrap();
        for (i, nu) in nu0.iter().enumerate() {
            let a = cone.inequality(i).unwrap();
            let direct = (0..6)
                .map(|k| a[k] * a[k] / DEFAULT_Q_W[k])
                .sum::<f64>()
                .sqrt();
            assert!((nu - direct).abs() < 1e-14);
        }
        let high = MarginParams::at(Vector3::new(0.0, 0.0, 0.5));
        let nu_h = cone.scalings(&high).unwrap();
        assert!(nu_h
            .iter()
            .zip(nu0.iter())
            .any(|(a, b)| (a - b).abs() > 1e-3));
    }

    #[test]
    fn invalid_margin_inputs_are_errors() {
        let cone = WrenchCone::from_contacts(&[Contact::flat(Vector3::zeros(), 1.0)], 4).unwrap();
        let w = Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0);
        let mut p = MarginParams::default();
        p.q_w[4] = 0.0;
        assert!(matches!(
            cone.margin(&w, &p),
            Err(PlannerError::InvalidCwcParameter { .. })
        ));
        p.q_w[4] = f64::NAN;
        assert!(cone.scalings(&p).is_err());
        let p = MarginParams::at(Vector3::new(f64::NAN, 0.0, 0.0));
        assert!(cone.margin(&w, &p).is_err());
        let p = MarginParams {
            eq_tol: -1.0,
            ..MarginParams::default()
        };
        assert!(cone.margin(&w, &p).is_err());
        let mut bad = w;
        bad[0] = f64::INFINITY;
        assert!(cone.margin(&bad, &MarginParams::default()).is_err());
        // A single contact: 3 equality rows; a pure vertical force at the contact is inside.
        let m = cone.margin(&w, &MarginParams::default()).unwrap();
        assert!(m.equality_satisfied && m.eps_in > 0.0);
    }
}

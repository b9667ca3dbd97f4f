//! Friction-cone edges and contact wrench rays (FORMULATION.md §4.1).
//!
//! For a contact at `p` with unit normal `n`, friction μ and `n_e` edges,
//!
//! ```text
//! e_{c,e} = R_c (μ cos(2πe/n_e), μ sin(2πe/n_e), 1),   e = 0..n_e-1
//! ρ_{c,e} = (e_{c,e} ; p × e_{c,e}) ∈ R⁶               (moments about the world origin)
//! ```
//!
//! `R_c` is the minimal rotation taking `ẑ` to `n` (nalgebra's `Rotation3::rotation_between`,
//! the identity when `n = ẑ`). The edges are not normalised.

use nalgebra::{Rotation3, Vector3, Vector6};

use crate::error::PlannerError;

/// How far `‖n‖` may be from 1 before a contact normal is rejected as not a unit vector.
pub const NORMAL_UNIT_TOL: f64 = 1e-6;

/// A point contact: where the foot touches, the surface normal there, and the friction
/// coefficient μ of the surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Contact point `p_c` in the world frame (m).
    pub position: Vector3<f64>,
    /// Unit surface normal `n_c` (world frame), pointing out of the ground; needs `n_z > 0`.
    pub normal: Vector3<f64>,
    /// Coulomb friction coefficient μ > 0.
    pub friction: f64,
}

impl Contact {
    /// A contact at `position` with unit `normal` and friction coefficient `friction`.
    pub fn new(position: Vector3<f64>, normal: Vector3<f64>, friction: f64) -> Self {
        Contact {
            position,
            normal,
            friction,
        }
    }

    /// A contact on flat ground (`n = ẑ`).
    pub fn flat(position: Vector3<f64>, friction: f64) -> Self {
        Contact::new(position, Vector3::z(), friction)
    }

    /// Checks the contact: finite position, finite unit normal (within [`NORMAL_UNIT_TOL`]) with
    /// `n_z > 0`, and finite friction μ > 0.
    pub fn validate(&self) -> Result<(), PlannerError> {
        self.validate_named("contact")
    }

    fn validate_named(&self, which: &str) -> Result<(), PlannerError> {
        let bad = |message: String| PlannerError::InvalidContact {
            which: which.to_string(),
            message,
        };
        if !self.position.iter().all(|x| x.is_finite()) {
            return Err(bad(format!(
                "position ({}, {}, {}) is not finite",
                self.position.x, self.position.y, self.position.z
            )));
        }
        let n = &self.normal;
        if !n.iter().all(|x| x.is_finite()) {
            return Err(bad(format!(
                "normal ({}, {}, {}) is not finite",
                n.x, n.y, n.z
            )));
        }
        let norm = n.norm();
        if (norm - 1.0).abs() > NORMAL_UNIT_TOL {
            return Err(bad(format!(
                "normal ({}, {}, {}) is not a unit vector (norm {norm})",
                n.x, n.y, n.z
            )));
        }
        if n.z <= 0.0 {
            return Err(bad(format!(
                "normal ({}, {}, {}) must point up (n_z > 0)",
                n.x, n.y, n.z
            )));
        }
        if !(self.friction.is_finite() && self.friction > 0.0) {
            return Err(bad(format!(
                "friction coefficient must be finite and > 0, got {}",
                self.friction
            )));
        }
        Ok(())
    }

    /// The minimal rotation `R_c` taking `ẑ` to this contact's normal (§4.1); the identity for
    /// `n = ẑ`. Errors if the contact is invalid.
    pub fn rotation(&self) -> Result<Rotation3<f64>, PlannerError> {
        self.validate()?;
        rotation_to(&self.normal, "contact")
    }

    /// The `n_e` friction-cone edges `e_{c,e}` (§4.1), `e = 0..n_e-1`, not normalised.
    /// Errors if the contact is invalid or `edges < 3`.
    pub fn friction_edges(&self, edges: usize) -> Result<Vec<Vector3<f64>>, PlannerError> {
        check_edges(edges)?;
        self.validate()?;
        self.edges_unchecked(edges, "contact")
    }

    /// The `n_e` wrench rays `ρ_{c,e} = (e; p × e)` of this contact, moments about the world
    /// origin (§4.1). Errors if the contact is invalid or `edges < 3`.
    pub fn wrench_rays(&self, edges: usize) -> Result<Vec<Vector6<f64>>, PlannerError> {
        Ok(self
            .friction_edges(edges)?
            .iter()
            .map(|e| wrench_of_force(&self.position, e))
            .collect())
    }

    fn edges_unchecked(
        &self,
        edges: usize,
        which: &str,
    ) -> Result<Vec<Vector3<f64>>, PlannerError> {
        let rot = rotation_to(&self.normal, which)?;
        let mu = self.friction;
        Ok((0..edges)
            .map(|e| {
                let angle = 2.0 * std::f64::consts::PI * e as f64 / edges as f64;
                rot * Vector3::new(mu * angle.cos(), mu * angle.sin(), 1.0)
            })
            .collect())
    }
}

/// The wrench `(f; p × f)` of a force `f` applied at `p`, moment about the world origin.
pub fn wrench_of_force(point: &Vector3<f64>, force: &Vector3<f64>) -> Vector6<f64> {
    let m = point.cross(force);
    Vector6::new(force.x, force.y, force.z, m.x, m.y, m.z)
}

/// All wrench rays of a stance, contact by contact and edge by edge (`n_e` per contact, in the
/// order of [`Contact::wrench_rays`]). Errors name the offending contact by index.
pub fn contact_wrench_rays(
    contacts: &[Contact],
    edges: usize,
) -> Result<Vec<Vector6<f64>>, PlannerError> {
    if contacts.is_empty() {
        return Err(PlannerError::EmptyStance);
    }
    check_edges(edges)?;
    let mut rays = Vec::with_capacity(contacts.len() * edges);
    for (i, c) in contacts.iter().enumerate() {
        let which = format!("contact {i}");
        c.validate_named(&which)?;
        for e in c.edges_unchecked(edges, &which)? {
            rays.push(wrench_of_force(&c.position, &e));
        }
    }
    Ok(rays)
}

/// Rejects an edge count below 3 (a friction pyramid needs at least three edges).
pub(crate) fn check_edges(edges: usize) -> Result<(), PlannerError> {
    if edges < 3 {
        return Err(PlannerError::InvalidCwcParameter {
            name: "edges".into(),
            message: format!("a friction pyramid needs at least 3 edges, got {edges}"),
        });
    }
    Ok(())
}

/// Minimal rotation from `ẑ` to the (validated, near-unit) normal `n`.
fn rotation_to(n: &Vector3<f64>, which: &str) -> Result<Rotation3<f64>, PlannerError> {
    let unit = n.normalize();
    Rotation3::rotation_between(&Vector3::z(), &unit).ok_or_else(|| PlannerError::InvalidContact {
        which: which.to_string(),
        message: format!(
            "normal ({}, {}, {}) has no minimal rotation from +z",
            n.x, n.y, n.z
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deg(x: f64) -> f64 {
        x.to_radians()
    }

    #[test]
    fn flat_edges_are_the_code_pyramid() {
        let c = Contact::flat(Vector3::new(0.1, 0.2, 0.0), 0.5);
        let e = c.friction_edges(4).unwrap();
        let expected = [
            Vector3::new(0.5, 0.0, 1.0),
            Vector3::new(0.0, 0.5, 1.0),
            Vector3::new(-0.5, 0.0, 1.0),
            Vector3::new(0.0, -0.5, 1.0),
        ];
        for (got, want) in e.iter().zip(expected.iter()) {
            assert!((got - want).norm() < 1e-15, "{got} vs {want}");
        }
    }

    #[test]
    fn tilted_edges_make_the_right_angle_with_the_normal() {
        let n = Vector3::new(0.0, -deg(5.0).sin(), deg(5.0).cos());
        let c = Contact::new(Vector3::zeros(), n, 0.7);
        let rot = c.rotation().unwrap();
        assert!((rot * Vector3::z() - n).norm() < 1e-14);
        // Minimal rotation: the axis is perpendicular to both z and n, so it is ±x here.
        let axis = rot.axis().unwrap();
        assert!(axis.x.abs() > 1.0 - 1e-12, "axis {axis:?}");
        for e in c.friction_edges(6).unwrap() {
            // Each edge is at friction angle atan(μ) from the normal, with |e| = sqrt(1 + μ²).
            assert!((e.dot(&n) - 1.0).abs() < 1e-14);
            assert!((e.norm() - (1.0f64 + 0.49).sqrt()).abs() < 1e-14);
        }
    }

    #[test]
    fn wrench_rays_take_moments_about_the_origin() {
        let p = Vector3::new(0.0667, -0.0735, 0.02);
        let c = Contact::flat(p, 1.0);
        let rays = c.wrench_rays(4).unwrap();
        let edges = c.friction_edges(4).unwrap();
        for (r, e) in rays.iter().zip(edges.iter()) {
            let m = p.cross(e);
            assert_eq!(r.fixed_rows::<3>(0).into_owned(), *e);
            assert!((r.fixed_rows::<3>(3).into_owned() - m).norm() < 1e-16);
        }
    }

    #[test]
    fn invalid_contacts_are_rejected_with_their_index() {
        let good = Contact::flat(Vector3::zeros(), 1.0);
        let cases = [
            Contact::new(Vector3::zeros(), Vector3::new(0.0, 0.0, 2.0), 1.0),
            Contact::new(Vector3::zeros(), Vector3::new(0.0, 0.0, -1.0), 1.0),
            Contact::new(Vector3::zeros(), Vector3::new(1.0, 0.0, 0.0), 1.0),
            Contact::new(Vector3::zeros(), Vector3::new(f64::NAN, 0.0, 1.0), 1.0),
            Contact::new(Vector3::new(f64::INFINITY, 0.0, 0.0), Vector3::z(), 1.0),
            Contact::flat(Vector3::zeros(), 0.0),
            Contact::flat(Vector3::zeros(), -0.3),
            Contact::flat(Vector3::zeros(), f64::NAN),
        ];
        for bad in cases {
            let err = contact_wrench_rays(&[good, bad], 4).unwrap_err();
            match &err {
                PlannerError::InvalidContact { which, .. } => assert_eq!(which, "contact 1"),
                other => panic!("unexpected error {other:?}"),
            }
            assert!(err.to_string().starts_with("contact 1: "), "{err}");
        }
        assert!(matches!(
            contact_wrench_rays(&[], 4),
            Err(PlannerError::EmptyStance)
        ));
        assert!(matches!(
            contact_wrench_rays(&[good], 2),
            Err(PlannerError::InvalidCwcParameter { .. })
        ));
    }
}

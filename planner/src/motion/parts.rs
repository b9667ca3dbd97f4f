//! The robust stage-2 SOCP (FORMULATION.md §4.4) as named, replaceable parts.
//!
//! A [`MotionPart`] declares its piece of the model into a [`MotionContext`] in up to five
//! phases, run for every part in list order: [`MotionPart::declare`] (whole-trajectory variables
//! and rows), [`MotionPart::sample_vars`] (per sample `k`), [`MotionPart::rows`] (rows across
//! samples), [`MotionPart::sample_rows`] (per sample `k`) and [`MotionPart::finish`] (global
//! terms and the objective). Running the phases across parts keeps the declaration order of the
//! model as it was written in one function, so lowered models stay byte-identical.
//!
//! Three standard lists share their common parts (`com`, `boundary`, `ellipsoid`):
//! [`MotionParts::robust`] (the robust SOCP), [`MotionParts::zmp_tracking`] (the tracking ZMP
//! baseline of §5, [`super::ZmpPlanner`]) and [`MotionParts::zmp_support_polygon`] (the ZMP kept
//! in the shrunk support polygon, [`super::SupportPolygonZmpPlanner`]).
//!
//! The robust list:
//!
//! | name | part | declares |
//! |---|---|---|
//! | `com` | [`ComPart`] | `r, ṙ, r̈` per sample, trapezoidal / backward-Euler integration |
//! | `boundary` | [`BoundaryPart`] | `r_{1,xy} = r̄_{1,xy}`, `r_{n,xy} = r̄_{n,xy}` |
//! | `ellipsoid` | [`EllipsoidPart`] | `‖A_c⁻¹(r_k − r̄_k)‖ ≤ 1` |
//! | `momentum` | [`MomentumPart`] | `k_O, k̇_O` per sample, `k_{O,k+1} = k_{O,k} + Δt k̇_{O,k+1}` |
//! | `margin` | [`MarginPart`] | `ε_k ≥ 0`, the CWC rows `a_i·w_k + ν_i ε_k ≤ 0`, `A_eq w_k = 0`; `−w_ε Σ_{k≥2} ε_k` |
//! | `momentum_bound` | [`MomentumBoundPart`] | `s_k ≥ 0`, the k_G bound of §4.3 (8 cones of dimension 3); `w_s Σ s_k` |
//! | `acceleration` | [`AccelerationPart`] | `‖(r̈_1, …, r̈_n)‖ ≤ a`; `w_a a` |
//!
//! The ZMP lists, with `z_k = r_{k,xy} − (h_c / g₀) r̈_{k,xy}` ([`MotionContext::zmp`]):
//!
//! | name | tracking | support polygon |
//! |---|---|---|
//! | `com`, `boundary` | [`ComPart`], [`BoundaryPart`] | the same |
//! | `ellipsoid` | [`EllipsoidPart`] | [`HeightBandPart`]: only `|r_z − r̄_z| ≤ A_c,z` (the CoM is free in xy) |
//! | ZMP | `zmp_tracking`: [`ZmpTrackingPart`], `w_z Σ_k ‖z_k − p_{d,xy}‖²` | `zmp_support`: [`ZmpSupportPart`], `z_k ∈ shrink(support polygon, δ)` |
//! | `acceleration_squares` | [`AccelerationSquaresPart`]: `w_a Σ_k ‖r̈_k‖²` | the same |

pub use super::context::{ComTriple, MotionContext, MotionPart};
pub use super::support_polygon::{HeightBandPart, ZmpSupportPart};
pub use super::zmp_parts::{AccelerationSquaresPart, ZmpTrackingPart};

use super::context::{missing, MotionModel};
use super::dynamics::{self, vec3};
use super::wrench::{dot6, params, SIGNS};
use crate::cwc::cache::ConeCache;
use crate::error::PlannerError;
use crate::part_list::PartList;
use crate::scenario::Scenario;
use crate::schedule::Schedule;
use modeling::{sum, LinExpr, Model, QuadExpr};
use nalgebra::{Matrix3, Vector3};
use std::sync::Arc;

/// An ordered list of named stage-2 parts.
#[derive(Clone)]
pub struct MotionParts {
    parts: PartList<dyn MotionPart>,
    model_name: &'static str,
}

impl std::fmt::Debug for MotionParts {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.names()).finish()
    }
}

impl MotionParts {
    fn of(parts: Vec<Arc<dyn MotionPart>>, model_name: &'static str) -> Self {
        MotionParts {
            parts: PartList::new(parts, |p| p.name(), "motion formulation"),
            model_name,
        }
    }
    /// The robust SOCP of §4.4 (module docs); the model is called `motion_SCENARIO`.
    pub fn robust() -> Self {
        let parts: Vec<Arc<dyn MotionPart>> = vec![
            Arc::new(ComPart),
            Arc::new(BoundaryPart),
            Arc::new(EllipsoidPart),
            Arc::new(MomentumPart),
            Arc::new(MarginPart),
            Arc::new(MomentumBoundPart),
            Arc::new(AccelerationPart),
        ];
        MotionParts::of(parts, "motion")
    }
    /// The tracking ZMP baseline of §5 (module docs); the model is called `zmp_SCENARIO`.
    pub fn zmp_tracking() -> Self {
        let parts: Vec<Arc<dyn MotionPart>> = vec![
            Arc::new(ComPart),
            Arc::new(BoundaryPart),
            Arc::new(EllipsoidPart),
            Arc::new(ZmpTrackingPart),
            Arc::new(AccelerationSquaresPart),
        ];
        MotionParts::of(parts, "zmp")
    }
    /// The support-polygon ZMP baseline (module docs); the model is called
    /// `zmp_support_SCENARIO`.
    pub fn zmp_support_polygon() -> Self {
        let parts: Vec<Arc<dyn MotionPart>> = vec![
            Arc::new(ComPart),
            Arc::new(BoundaryPart),
            Arc::new(HeightBandPart),
            Arc::new(ZmpSupportPart::default()),
            Arc::new(AccelerationSquaresPart),
        ];
        MotionParts::of(parts, "zmp_support")
    }
    /// The names, in order.
    pub fn names(&self) -> Vec<&str> {
        self.parts.names()
    }
    /// Replaces the part named `name` by `part`.
    pub fn replace(
        mut self,
        name: &str,
        part: impl MotionPart + 'static,
    ) -> Result<Self, PlannerError> {
        self.parts.replace(name, Arc::new(part))?;
        Ok(self)
    }
    /// Removes the part named `name`.
    pub fn remove(mut self, name: &str) -> Result<Self, PlannerError> {
        self.parts.remove(name)?;
        Ok(self)
    }
    /// Inserts `part` right after the part named `name`.
    pub fn insert_after(
        mut self,
        name: &str,
        part: impl MotionPart + 'static,
    ) -> Result<Self, PlannerError> {
        self.parts.insert(name, Arc::new(part), true)?;
        Ok(self)
    }
    /// Appends `part`.
    pub fn push(mut self, part: impl MotionPart + 'static) -> Self {
        self.parts.push(Arc::new(part));
        self
    }

    /// Declares the model: the five phases of the module docs over every part in order, then
    /// minimises the objective terms. Every list must declare the CoM (`com`).
    pub(crate) fn build(
        &self,
        schedule: &Schedule,
        scenario: &Scenario,
        cache: &ConeCache,
        cone_idx: &[usize],
    ) -> Result<MotionModel, PlannerError> {
        let mut cx = MotionContext {
            schedule,
            scenario,
            cache,
            cone_idx,
            model: Model::new(format!("{}_{}", self.model_name, scenario.name())),
            com: Vec::new(),
            k_o: Vec::new(),
            kd_o: Vec::new(),
            eps: Vec::new(),
            bound: Vec::new(),
            objective: QuadExpr::new(),
            part: String::new(),
        };
        let n = schedule.samples.len();
        let each = |cx: &mut MotionContext, f: &dyn Fn(&dyn MotionPart, &mut MotionContext) -> Result<(), PlannerError>| {
            for p in self.parts.iter() {
                cx.part = p.name().to_string();
                f(p.as_ref(), cx)?;
            }
            Ok::<(), PlannerError>(())
        };
        each(&mut cx, &|p, cx| p.declare(cx))?;
        for k in 0..n {
            each(&mut cx, &|p, cx| p.sample_vars(cx, k))?;
        }
        each(&mut cx, &|p, cx| p.rows(cx))?;
        for k in 0..n {
            each(&mut cx, &|p, cx| p.sample_rows(cx, k))?;
        }
        each(&mut cx, &|p, cx| p.finish(cx))?;
        let objective = std::mem::take(&mut cx.objective);
        cx.model.minimize(objective)?;
        if cx.com.len() != n {
            return Err(missing(
                "(reading the motion back)",
                "the CoM of every sample",
                "com",
            ));
        }
        Ok(MotionModel {
            model: cx.model,
            com: cx.com,
            k_o: cx.k_o,
            kd_o: cx.kd_o,
            s: cx.bound,
        })
    }
}

/// `r, ṙ, r̈` per sample and their integration (trapezoidal position, backward-Euler velocity).
pub struct ComPart;

impl MotionPart for ComPart {
    fn name(&self) -> &str {
        "com"
    }
    fn declare(&self, cx: &mut MotionContext) -> Result<(), PlannerError> {
        cx.com = dynamics::declare_com_vars(&mut cx.model, cx.schedule)?;
        Ok(())
    }
}

/// The boundary conditions `r_{1,xy} = r̄_{1,xy}`, `r_{n,xy} = r̄_{n,xy}`.
pub struct BoundaryPart;

impl MotionPart for BoundaryPart {
    fn name(&self) -> &str {
        "boundary"
    }
    fn declare(&self, cx: &mut MotionContext) -> Result<(), PlannerError> {
        let com = cx.com_vars()?;
        dynamics::declare_boundary(&mut cx.model, cx.schedule, &com)?;
        Ok(())
    }
}

/// The CoM ellipsoids `‖A_c⁻¹(r_k − r̄_k)‖ ≤ 1` (`motion.com_ellipsoid`).
pub struct EllipsoidPart;

impl MotionPart for EllipsoidPart {
    fn name(&self) -> &str {
        "ellipsoid"
    }
    fn declare(&self, cx: &mut MotionContext) -> Result<(), PlannerError> {
        let ac = cx.scenario.motion().com_ellipsoid;
        let com = cx.com_vars()?;
        dynamics::declare_ellipsoids(&mut cx.model, cx.schedule, &com, ac)?;
        Ok(())
    }
}

/// `k_O, k̇_O` per sample and `k_{O,k+1} = k_{O,k} + Δt k̇_{O,k+1}`.
pub struct MomentumPart;

impl MotionPart for MomentumPart {
    fn name(&self) -> &str {
        "momentum"
    }
    fn sample_vars(&self, cx: &mut MotionContext, k: usize) -> Result<(), PlannerError> {
        let a = vec3(&mut cx.model, "kO", k)?;
        let b = vec3(&mut cx.model, "kdO", k)?;
        cx.k_o.push(a);
        cx.kd_o.push(b);
        Ok(())
    }
    fn rows(&self, cx: &mut MotionContext) -> Result<(), PlannerError> {
        let n = cx.samples();
        for k in 0..n.saturating_sub(1) {
            let dt = cx.schedule.samples[k + 1].t - cx.schedule.samples[k].t;
            let ((a, _), (b, bd)) = (cx.momentum(k)?, cx.momentum(k + 1)?);
            for ax in 0..3 {
                cx.model.add_constraint(
                    format!("momentum[{k}].{}", ["x", "y", "z"][ax]),
                    (b[ax] - a[ax] - dt * bd[ax]).equals(0.0),
                )?;
            }
        }
        Ok(())
    }
}

/// The CWC rows with the margin (§4.2, Decision 4) and `−w_ε Σ_{k≥2} ε_k`.
pub struct MarginPart;

impl MotionPart for MarginPart {
    fn name(&self) -> &str {
        "margin"
    }
    fn sample_vars(&self, cx: &mut MotionContext, k: usize) -> Result<(), PlannerError> {
        let e = cx
            .model
            .continuous(format!("eps[{k}]"), 0.0, f64::INFINITY)?;
        cx.eps.push(e);
        Ok(())
    }
    fn sample_rows(&self, cx: &mut MotionContext, k: usize) -> Result<(), PlannerError> {
        let w = cx.wrench(k)?;
        let eps = cx.margin(k)?;
        let p_d = cx.schedule.samples[k].p_d;
        let cone = cx.cone(k)?;
        let nu = cone.scalings(&params(cx.scenario, p_d))?;
        let rows: Vec<Vec<f64>> = cone
            .inequalities()
            .row_iter()
            .map(|r| r.iter().copied().collect())
            .collect();
        let eqs: Vec<Vec<f64>> = cone
            .equalities()
            .row_iter()
            .map(|r| r.iter().copied().collect())
            .collect();
        for (i, a) in rows.iter().enumerate() {
            cx.model.add_constraint(
                format!("cwc[{k},{i}]"),
                (dot6(a, &w) + nu[i] * eps).leq(0.0),
            )?;
        }
        for (i, a) in eqs.iter().enumerate() {
            cx.model
                .add_constraint(format!("cwc_eq[{k},{i}]"), dot6(a, &w).equals(0.0))?;
        }
        Ok(())
    }
    fn finish(&self, cx: &mut MotionContext) -> Result<(), PlannerError> {
        let w = cx.scenario.motion().margin_weight;
        let total = -w * sum(cx.eps.iter().skip(1).copied());
        cx.add_objective(total.into());
        Ok(())
    }
}

/// The convex bound of §4.3 on the centroidal momentum over the CoM ellipsoid, for the 8 sign
/// vectors σ: `ω_σ·(k_O − m r̄ × ṙ) + m‖A_cᵀ(ω_σ × ṙ)‖ ≤ s_k`, and `w_s Σ s_k`.
///
/// Each cone has dimension 3, not 4: `M_σ = m A_cᵀ [ω_σ]×` has rank 2 (`ω_σ × ṙ ⟂ ω_σ`), so
/// `‖M_σ ṙ‖ = ‖L_σ ṙ‖` with the 2 × 3 factor `L_σ` of [`momentum_norm_factor`] — the same
/// cone, a quarter fewer cone rows (steps.json's stage 2: 15–16 % less time, four fewer
/// interior-point iterations; solvers/BENCHMARKS.md, "Stage 2").
pub struct MomentumBoundPart;

/// Rows `l_i` with `‖M ṙ‖ = ‖(l_1·ṙ, l_2·ṙ, …)‖` for `M = m diag(A_c) [ω]×` and every `ṙ`.
/// For `ω ≠ 0` and a positive `A_c`, `M` has rank 2 and the rows are the two largest eigenpairs
/// `(λ_i, v_i)` of `MᵀM`, `l_i = √λ_i v_i` (so `Σ l_i l_iᵀ = MᵀM`), computed on `M` scaled to a
/// largest entry of 1. Otherwise — `ω = 0`, a second eigenvalue below `10⁻¹²` of the first, or
/// non-finite inputs (which the scenario loader rejects) — the three rows of `M` itself, the
/// cone as written in §4.3, so a bad coefficient is named by the model's own checks.
pub fn momentum_norm_factor(
    mass: f64,
    ellipsoid: [f64; 3],
    omega: Vector3<f64>,
) -> Vec<Vector3<f64>> {
    let d = Matrix3::from_diagonal(&Vector3::from(ellipsoid).scale(mass));
    let m = d * omega.cross_matrix();
    let rows_of_m = || (0..3).map(|i| m.row(i).transpose()).collect();
    let scale = m.amax();
    if !scale.is_finite() || scale <= 0.0 {
        return rows_of_m();
    }
    let unit = m.unscale(scale);
    let Some(eig) = (unit.transpose() * unit).try_symmetric_eigen(f64::EPSILON, 1000) else {
        return rows_of_m();
    };
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let (top, second) = (eig.eigenvalues[order[0]], eig.eigenvalues[order[1]]);
    if !(second > 1e-12 * top) {
        return rows_of_m();
    }
    order[..2]
        .iter()
        .map(|&i| {
            eig.eigenvectors
                .column(i)
                .into_owned()
                .scale(scale * eig.eigenvalues[i].sqrt())
        })
        .collect()
}

impl MotionPart for MomentumBoundPart {
    fn name(&self) -> &str {
        "momentum_bound"
    }
    fn sample_vars(&self, cx: &mut MotionContext, k: usize) -> Result<(), PlannerError> {
        let s = cx.model.continuous(format!("s[{k}]"), 0.0, f64::INFINITY)?;
        cx.bound.push(s);
        Ok(())
    }
    fn sample_rows(&self, cx: &mut MotionContext, k: usize) -> Result<(), PlannerError> {
        let ms = cx.scenario.motion();
        let (mass, ac, omega_w) = (
            cx.scenario.robot().mass,
            ms.com_ellipsoid,
            ms.momentum_norm_weights,
        );
        let (_, rd, _) = cx.com(k)?;
        let (ko, _) = cx.momentum(k)?;
        let s = cx.momentum_bound(k)?;
        let rb = cx.schedule.samples[k].r_bar;
        for (q, sigma) in SIGNS.iter().enumerate() {
            let om = Vector3::from(omega_w).component_mul(&Vector3::from(*sigma));
            // ω·(m r̄ × ṙ) = m ṙ·(ω × r̄)
            let c = om.cross(&rb);
            let lin =
                s - sum((0..3).map(|a| om[a] * ko[a])) + mass * sum((0..3).map(|a| c[a] * rd[a]));
            // m‖A_cᵀ(ω × ṙ)‖ = ‖L_σ ṙ‖ (rank 2, see the struct docs).
            let entries: Vec<LinExpr> = momentum_norm_factor(mass, ac, om)
                .iter()
                .map(|l| sum((0..3).map(|a| l[a] * rd[a])))
                .collect();
            cx.model.add_soc(format!("kG[{k},{q}]"), lin, entries)?;
        }
        Ok(())
    }
    fn finish(&self, cx: &mut MotionContext) -> Result<(), PlannerError> {
        let w = cx.scenario.motion().momentum_weight;
        let total = w * sum(cx.bound.iter().copied());
        cx.add_objective(total.into());
        Ok(())
    }
}

/// `‖(r̈_1, …, r̈_n)‖ ≤ a` and `w_a a`.
pub struct AccelerationPart;

impl MotionPart for AccelerationPart {
    fn name(&self) -> &str {
        "acceleration"
    }
    fn finish(&self, cx: &mut MotionContext) -> Result<(), PlannerError> {
        let a = cx.model.continuous("a", 0.0, f64::INFINITY)?;
        let acc: Vec<LinExpr> = cx
            .com
            .iter()
            .flat_map(|c| c.rdd.iter().map(|&v| LinExpr::from(v)))
            .collect();
        cx.model.add_soc("acceleration", a, acc)?;
        let w = cx.scenario.motion().acceleration_weight;
        cx.add_objective((w * a).into());
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::{momentum_norm_factor, SIGNS};
    use nalgebra::Vector3;

    /// `‖L ṙ‖ = ‖m A_c (ω × ṙ)‖` for every sign vector, on a spread of velocities.
    #[test]
    fn the_factor_keeps_the_norm_with_two_rows() {
        let (mass, ac, w) = (2.5, [0.01, 0.01, 0.005], [10.0, 20.0, 30.0]);
        for sigma in SIGNS {
            let om = Vector3::from(w).component_mul(&Vector3::from(sigma));
            let rows = momentum_norm_factor(mass, ac, om);
            assert_eq!(rows.len(), 2);
            for i in 0..50 {
                let t = i as f64;
                let rd = Vector3::new((0.7 * t).sin(), (1.3 * t).cos() * 2.0, 0.1 * t - 2.5);
                let c = om.cross(&rd);
                let want = (0..3)
                    .map(|a| (mass * ac[a] * c[a]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                let got = rows.iter().map(|l| l.dot(&rd).powi(2)).sum::<f64>().sqrt();
                assert!(
                    (got - want).abs() <= 1e-12 * (1.0 + want),
                    "{got} vs {want}"
                );
            }
        }
        // ω = 0: M's own (zero) rows, a valid cone `lin ≥ 0` as the §4.3 form gives.
        let zero = momentum_norm_factor(mass, ac, Vector3::zeros());
        assert_eq!(zero.len(), 3);
        assert!(zero.iter().all(|l| l.norm() == 0.0));
        // Tiny and huge scales keep the two-row factor (M is scaled before the eigenpairs).
        for scale in [1e-160, 1e160] {
            let rows = momentum_norm_factor(mass, ac, Vector3::from(w).scale(scale));
            assert_eq!(rows.len(), 2, "scale {scale}");
            // Compared in units of `scale` (the squares themselves would under- or overflow).
            let rd = Vector3::new(0.3, -1.1, 0.7);
            let c = Vector3::from(w).cross(&rd);
            let want = (0..3)
                .map(|a| (mass * ac[a] * c[a]).powi(2))
                .sum::<f64>()
                .sqrt();
            let got = rows
                .iter()
                .map(|l| (l.dot(&rd) / scale).powi(2))
                .sum::<f64>()
                .sqrt();
            assert!(
                want > 0.0 && (got - want).abs() <= 1e-12 * want,
                "scale {scale}: {got} vs {want}"
            );
        }
        // A NaN (rejected by the loader) does not hang the eigen-solver: M's own rows come back.
        assert_eq!(
            momentum_norm_factor(f64::NAN, ac, Vector3::from(w)).len(),
            3
        );
    }
}

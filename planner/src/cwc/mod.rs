//! Contact wrench cones (FORMULATION.md §4.1, §4.2, §4.5).
//!
//! **Rays (§4.1).** A contact at `p_c` with unit normal `n_c`, friction μ and `n_e` edges gives
//! the friction-pyramid edges `e_{c,e} = R_c (μ cos(2πe/n_e), μ sin(2πe/n_e), 1)` (`R_c` the minimal
//! rotation taking `ẑ` to `n_c`) and the wrench rays `ρ_{c,e} = (e_{c,e}; p_c × e_{c,e}) ∈ R⁶`,
//! moments about the world origin ([`Contact`], [`contact_wrench_rays`]).
//!
//! **Cone (§4.1).** `CWC = cone{ρ_{c,e}} = {w : A_in w ≤ 0, A_eq w = 0}` with unit rows
//! ([`WrenchCone`]). The H-representation is computed by the double-description method of
//! Fukuda and Prodon, **written by hand here: there is no maintained Rust crate for cdd**
//! (floating point in `double_description`, exact integers on `num-bigint` in `exact`).
//!
//! **Numerics (issue 10: a valid stance must never abort a plan).** The computation
//! ([`WrenchCone::from_rays_in_frame`], steps in the `cone` module docs):
//!
//! 1. *Recentred and rescaled frame*: moments about the stance centroid, divided by the stance
//!    radius `L ≥` [`MIN_LENGTH_SCALE`], so rank decisions do not depend on where the stance is
//!    or how large it is.
//! 2. *Scale-aware rank*: `d = #{σ_k > RANK_TOL·σ_max}` ([`RANK_TOL`] = 1e-9, relative to the
//!    largest singular value of the unit rays); `d < 6` gives the equality rows.
//! 3. *Whitening*: the rays are written in the span basis scaled by `Σ_d⁻¹`
//!    (`g = Σ_d⁻¹ U_dᵀ y`), an exact linear change of coordinates that makes the ray matrix
//!    isotropic — a narrow stance (all feet within millimetres of one line) is as well
//!    conditioned there as a wide one. Facets map back by `a ↦ Wᵀ U_d Σ_d⁻¹ a`.
//! 4. *Fallback chain*, each result verified before it is accepted:
//!    - **float** double description ([`ZERO_TOL`] = 1e-9 on unit vectors), accepted if
//!      *valid* (every generator satisfies every facet within [`CHECK_TOL`] = 1e-8; every facet
//!      is tight on `d − 1` or more generators of rank `d − 1`, decided relative to their largest
//!      singular value with [`FACET_RANK_TOL`] = 1e-6) and *complete* (no facet missing: the
//!      extreme rays of the H-cone `{x : Ax ≤ 0}`, computed by a second, dual double
//!      description, must all be generators within [`COMPLETENESS_TOL`] = 1e-6 — a missing facet
//!      would leave an extreme ray outside the cone);
//!    - else **exact**: the whitened generators rounded to 52 fractional bits (a 1e-16
//!      perturbation) and the double description run in integer arithmetic, so every sign and
//!      hence every adjacency decision is exact; facets split by the rounding are merged by
//!      tight sets and refit ([`Route::Exact`]); accepted if valid (tightness counted, no rank
//!      gap required: exact facets are tight on `d − 1` independent generators by
//!      construction);
//!    - else the error [`PlannerError::CwcNumerical`](crate::PlannerError::CwcNumerical)
//!      ("degenerate cone"), which stage 2 reports as
//!      [`PlannerError::DegenerateStance`](crate::PlannerError::DegenerateStance) with the
//!      sample time and the feet. Stage 2 also rejects a cone of rank < 5 for two or more
//!      contacts (coincident feet: no moment can be resisted).
//! 5. *Final check* in the working frame: every ray satisfies the world rows (inequalities
//!    ≤ [`CHECK_TOL`], equalities within it); unit world rows closer than [`DEDUP_TOL`] = 1e-9
//!    are one facet.
//!
//! *Limits.* A cone with a lineality space (fewer than `d` facets; only with friction so large
//! that contacts can pull) cannot be certified complete by the dual check; its verified float
//! facets are accepted as they are, because rounding can turn such a cone into all of `R^d`,
//! so the exact route cannot do better. The property test (`property_tests`, 1 200 seeded
//! stances: generic, near-collinear, clustered, mixed heights, tilted, far from the origin,
//! 2–6 contacts) checks rank, equality subspace, facets and margins against a brute-force
//! enumeration within 1e-9, and the exact route against the same enumeration on every tenth
//! stance.
//!
//! **Margin (§4.2).** `ν_i = sqrt(a_iᵀ T(p_d) Q_w⁻¹ T(p_d)ᵀ a_i)`, `ε*(w) = min_i (−a_iᵀ w)/ν_i`,
//! with the "Recommended" treatment of equality rows: `ε_in` over `A_in`, `r_eq = ‖A_eq w‖`, and
//! the signed margin `ε̃ = ε_in` if `r_eq ≤ tol`, else `−r_eq/ν_eq` ([`WrenchCone::margin`],
//! [`CwcMargin`]). The required wrench is `w = (m(r̈ − g); k̇_O − r × m g)` ([`required_wrench`]),
//! and with zero centroidal angular momentum (§4.5) `k̇_O = m r × r̈`
//! ([`required_wrench_zero_cam`]).
//!
//! **Cache.** Cones repeat over the samples of a support interval; [`ConeCache`] keeps one per
//! stance, keyed by the exact geometry ([`StanceKey`]) or a caller's key.
//!
//! Reference results (§10, LittleDog nominal stance, 4 edges): 4 legs → 32 facets (μ = 1 and
//! 0.5) and static margin ε = 4.845 at μ = 1; 3 legs → 25 facets; the diagonal pair {FR, BL} →
//! 12 inequalities + 1 equality.

pub(crate) mod cache;
pub(crate) mod cone;
mod double_description;
mod exact;
mod linalg;
pub(crate) mod margin;
#[cfg(test)]
mod property_tests;
pub(crate) mod rays;
#[cfg(test)]
mod test_support;

pub use cache::{ConeCache, StanceKey};
pub use cone::{
    Route, WrenchCone, CHECK_TOL, COMPLETENESS_TOL, DEDUP_TOL, FACET_RANK_TOL, MIN_LENGTH_SCALE,
    RANK_TOL, ZERO_TOL,
};
pub use margin::{
    required_wrench, required_wrench_with_gravity, required_wrench_zero_cam,
    required_wrench_zero_cam_with_gravity, CwcMargin, MarginParams, DEFAULT_EQ_TOL, DEFAULT_Q_W,
    G0,
};
pub use rays::{contact_wrench_rays, wrench_of_force, Contact, NORMAL_UNIT_TOL};

//! Contact wrench cones (FORMULATION.md §4.1, §4.2, §4.5).
//!
//! **Rays (§4.1).** A contact at `p_c` with unit normal `n_c`, friction μ and `n_e` edges gives
//! the friction-pyramid edges `e_{c,e} = R_c (μ cos(2πe/n_e), μ sin(2πe/n_e), 1)` (`R_c` the minimal
//! rotation taking `ẑ` to `n_c`) and the wrench rays `ρ_{c,e} = (e_{c,e}; p_c × e_{c,e}) ∈ R⁶`,
//! moments about the world origin ([`Contact`], [`contact_wrench_rays`]).
//!
//! **Cone (§4.1).** `CWC = cone{ρ_{c,e}} = {w : A_in w ≤ 0, A_eq w = 0}` with unit rows
//! ([`WrenchCone`]). The H-representation is computed by the double-description method of
//! Fukuda and Prodon, **written by hand here: there is no maintained Rust crate for cdd**. The
//! rank is decided by SVD (relative tolerance 1e-9); when the rays span only `d < 6` dimensions
//! (two point feet cannot resist a moment about their support line) the left null space gives
//! the equality rows `A_eq`, and the cone is built in the `d`-dimensional span. For conditioning
//! the computation runs in a working frame about the first contact, with the moments divided by
//! the stance size (§4.1 "Numerical scaling"); rows are transformed back exactly. The result is
//! verified (every ray satisfies every row, every facet is tight on `d − 1` rays of rank `d − 1`);
//! a failed check is an error.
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

mod cache;
mod cone;
mod double_description;
mod exact;
mod linalg;
mod margin;
#[cfg(test)]
mod property_tests;
mod rays;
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

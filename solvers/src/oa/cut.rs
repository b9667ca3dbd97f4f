//! The linear cut, the one currency between the nonlinear terms (which linearise themselves into
//! cuts at a point) and the master MILP (which collects them).

/// A linear cut `lo ≤ Σ aⱼ xⱼ ≤ hi` over master columns.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Cut {
    pub coeffs: Vec<(usize, f64)>,
    pub lo: f64,
    pub hi: f64,
}

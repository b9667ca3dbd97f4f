//! Continuous conic problems on Clarabel: the root relaxation (integrality dropped), the
//! fixed-integer subproblem `NLP(ŷ)` (integer columns fixed to the master's values, an upper
//! bound when feasible), and the feasibility problem used when `NLP(ŷ)` is infeasible:
//!
//! ```text
//! minimise σ   subject to the linear rows, x_I = ŷ,  ‖eᵢ(x)‖ ≤ tᵢ(x) + σ,  σ ≥ 0
//! ```
//!
//! whose minimiser gives cuts that cut `ŷ` off the master (Fletcher–Leyffer).

use crate::clarabel_backend::Clarabel;
use modeling::lower::{AffineRow, Column};
use modeling::{ConicForm, Lowered, Options, SolveError, Status, VarKind};

/// How a continuous solve ended.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum SubStatus {
    /// Solved (`almost` = to reduced accuracy).
    Optimal {
        /// Clarabel's `AlmostSolved`.
        almost: bool,
    },
    /// Proven infeasible.
    Infeasible,
    /// Infeasible to reduced accuracy only (Clarabel's `AlmostPrimalInfeasible`): not a proof,
    /// so no no-good cut may be derived from it.
    AlmostInfeasible,
    /// Proven unbounded.
    Unbounded,
    /// Anything else (limits, numerical trouble).
    Failed(Status),
}

/// The result of a continuous solve.
#[derive(Clone, Debug)]
pub(crate) struct SubResult {
    /// Status.
    pub status: SubStatus,
    /// Point (one value per column of the solved problem) when optimal.
    pub x: Vec<f64>,
    /// Minimisation-form objective of `x` (offset included), NaN without a point.
    pub objective: f64,
}

/// Solves the continuous problem `l` (integrality ignored).
pub(crate) fn solve(
    l: &Lowered,
    clarabel: &Clarabel,
    time_left: Option<f64>,
) -> Result<SubResult, SolveError> {
    #[cfg(test)]
    if let Some(status) = hook::injected(l) {
        return Ok(SubResult {
            status,
            x: Vec::new(),
            objective: f64::NAN,
        });
    }
    let form = ConicForm::from_lowered(l);
    let mut opts = Options::default();
    if let Some(t) = time_left {
        opts = opts.time_limit(t.max(1e-3));
    }
    let sol = clarabel.solve_conic_form(&form, &opts)?;
    let status = match sol.status {
        Status::Optimal => SubStatus::Optimal { almost: false },
        Status::AlmostOptimal => SubStatus::Optimal { almost: true },
        Status::Infeasible => SubStatus::Infeasible,
        Status::AlmostInfeasible => SubStatus::AlmostInfeasible,
        Status::Unbounded => SubStatus::Unbounded,
        s => SubStatus::Failed(s),
    };
    let (x, objective) = match status {
        SubStatus::Optimal { .. } if sol.values.len() == l.columns.len() => {
            let obj = l.objective.min_value(&sol.values);
            (sol.values, obj)
        }
        SubStatus::Optimal { .. } => {
            return Ok(SubResult {
                status: SubStatus::Failed(Status::Other),
                x: Vec::new(),
                objective: f64::NAN,
            })
        }
        _ => (Vec::new(), f64::NAN),
    };
    Ok(SubResult {
        status,
        x,
        objective,
    })
}

/// The feasibility problem of `l` (typically a fixed-integer copy,
/// [`fixed_copy`](crate::common::fixing::fixed_copy)): one more column `σ ≥ 0`, the
/// objective `σ`, and every cone relaxed to `‖e‖ ≤ t + σ`. Its optimum is 0 iff `l` is feasible.
pub(crate) fn feasibility(l: &Lowered) -> Lowered {
    let mut f = l.clone();
    let s = f.columns.len();
    f.columns.push(Column {
        name: "oa_feasibility_slack".into(),
        kind: VarKind::Continuous,
        lo: 0.0,
        hi: f64::INFINITY,
        origin: Some("outer-approximation".into()),
    });
    f.objective.c = vec![0.0; s + 1];
    f.objective.c[s] = 1.0;
    f.objective.q.clear();
    f.objective.offset = 0.0;
    f.objective.negated = false;
    for cone in &mut f.cones {
        if let Some(t) = cone.rows.first_mut() {
            add_term(t, s, 1.0);
        }
    }
    f
}

fn add_term(a: &mut AffineRow, j: usize, v: f64) {
    a.coeffs.push((j, v));
    a.coeffs.sort_by_key(|&(k, _)| k);
}

/// A test seam: a per-thread hook that replaces the answer of [`solve`] for chosen problems
/// (used to inject `AlmostInfeasible` subproblems).
#[cfg(test)]
pub(crate) mod hook {
    use super::SubStatus;
    use modeling::Lowered;
    use std::cell::RefCell;

    /// Decides, per problem, whether to answer with a status instead of solving.
    pub(crate) type Hook = Box<dyn Fn(&Lowered) -> Option<SubStatus>>;

    thread_local! {
        static HOOK: RefCell<Option<Hook>> = const { RefCell::new(None) };
    }

    /// Installs (or with `None` removes) the hook of this thread.
    pub(crate) fn set(h: Option<Hook>) {
        HOOK.with(|c| *c.borrow_mut() = h);
    }

    pub(super) fn injected(l: &Lowered) -> Option<SubStatus> {
        HOOK.with(|c| c.borrow().as_ref().and_then(|h| h(l)))
    }
}

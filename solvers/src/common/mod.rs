//! What every backend and engine would otherwise repeat, written once:
//!
//! - [`catalogue`]: every backend as data (type name, name, classes);
//! - [`support`]: `SolveError::Unsupported` derived from a backend's
//!   [`Capabilities`](modeling::Capabilities);
//! - [`fixing`]: the fixed-integer problem (B&B repair, OA's `NLP(ŷ)`);
//! - [`incumbent`]: the incumbent store of the mixed-integer engines and its one `offer`;
//! - [`termination`]: the gap and termination policy (`Optimal` / `AlmostOptimal` /
//!   `NumericalError` from incumbent, bound and tolerances; the status of each limit).
//!
//! Restoring a maximised objective is [`modeling::restore_sense`].

pub(crate) mod catalogue;
pub(crate) mod fixing;
pub(crate) mod incumbent;
pub(crate) mod support;
pub(crate) mod termination;

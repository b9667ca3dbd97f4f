//! File formats for handing a model to any external solver: CPLEX-LP and free MPS writers (MPS
//! with a `QUADOBJ` section for quadratic objectives), and an MPS reader for round trips.
//! Both writers work from a [`MilpForm`](crate::MilpForm) (so models with cones are refused by
//! the lowering with a clear error) and write the minimisation form: a maximised model is written
//! negated, with a comment saying so.

pub mod lp;
pub mod mps;

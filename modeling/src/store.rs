//! Layer 2, the variable store: the one flat, insertion-ordered list of a model's variables
//! (good_lp's shape: `Copy` handles into a store that owns every name, kind and bound).
//!
//! A store has a process-unique id, and every [`Var`] it hands out carries that id, so a handle
//! of another model is rejected instead of silently aliasing. Names are unique and contain no
//! whitespace; bounds are validated (`lo ≤ hi`, no NaN, `lo ≠ +∞`, `hi ≠ −∞`), an integer
//! variable's bounds are rounded inward and a binary's clipped to `[0, 1]`. Reformulations
//! create their auxiliary variables here, so a solution needs no mapping back.

use crate::algebra::expr::{LinExpr, QuadExpr};
use crate::algebra::variable::{Var, VarData, VarKind};
use crate::error::{ModelError, Result};
use crate::text::terms::terms;
use indexmap::IndexMap;
use std::sync::atomic::{AtomicU32, Ordering};

static NEXT_STORE_ID: AtomicU32 = AtomicU32::new(1);

/// The variables of one model (see the module docs).
#[derive(Clone, Debug)]
pub struct VarStore {
    id: u32,
    vars: Vec<VarData>,
    names: IndexMap<String, usize>,
}

impl Default for VarStore {
    fn default() -> Self {
        Self::new()
    }
}

impl AsRef<VarStore> for VarStore {
    fn as_ref(&self) -> &VarStore {
        self
    }
}

/// Rejects an empty name or one with whitespace (LP/MPS files could not carry it).
pub(crate) fn check_name(what: &'static str, name: &str) -> Result<()> {
    if name.is_empty() || name.chars().any(char::is_whitespace) {
        return Err(ModelError::InvalidName {
            what,
            name: name.to_string(),
        });
    }
    Ok(())
}

impl VarStore {
    /// An empty store with a fresh id.
    pub fn new() -> Self {
        VarStore {
            id: NEXT_STORE_ID.fetch_add(1, Ordering::Relaxed),
            vars: Vec::new(),
            names: IndexMap::new(),
        }
    }

    /// Adds a variable created by `origin` (`None` for the user's own; a reformulation's
    /// auxiliary variable names its declaration). Binary bounds are intersected with [0, 1];
    /// integer bounds are rounded inward. Fails on a duplicate or empty name and on bad bounds.
    pub fn add(
        &mut self,
        name: String,
        kind: VarKind,
        lo: f64,
        hi: f64,
        origin: Option<String>,
    ) -> Result<Var> {
        check_name("variable", &name)?;
        if self.names.contains_key(&name) {
            return Err(ModelError::DuplicateName {
                what: "variable",
                name,
            });
        }
        let (lo, hi) = normalise_bounds(&name, kind, lo, hi)?;
        let index = u32::try_from(self.vars.len()).map_err(|_| ModelError::Lowering {
            form: "model",
            message: "more than 2^32 variables".into(),
        })?;
        self.names.insert(name.clone(), self.vars.len());
        self.vars.push(VarData {
            name,
            kind,
            lo,
            hi,
            origin,
        });
        Ok(Var {
            model: self.id,
            index,
        })
    }

    /// Changes the bounds of `v` (validated as in [`VarStore::add`]).
    pub(crate) fn set_bounds(&mut self, v: Var, lo: f64, hi: f64) -> Result<()> {
        self.own(v, "set_bounds")?;
        let d = &self.vars[v.index()];
        let (lo, hi) = normalise_bounds(&d.name, d.kind, lo, hi)?;
        let d = &mut self.vars[v.index()];
        d.lo = lo;
        d.hi = hi;
        Ok(())
    }

    /// The number of variables, to pass to [`VarStore::rollback`] later.
    pub(crate) fn mark(&self) -> usize {
        self.vars.len()
    }

    /// Removes the variables created after `mark` (a failed declaration leaves nothing behind).
    pub(crate) fn rollback(&mut self, mark: usize) {
        self.vars.truncate(mark);
        self.names.truncate(mark);
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.vars.len()
    }
    /// True when there are no variables.
    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }
    /// Metadata of every variable, in creation (column) order.
    pub fn data(&self) -> &[VarData] {
        &self.vars
    }
    /// All variable handles, in creation order.
    pub fn handles(&self) -> impl Iterator<Item = Var> + '_ {
        let id = self.id;
        (0..self.vars.len() as u32).map(move |index| Var { model: id, index })
    }
    /// The handle of the variable called `name`.
    pub fn by_name(&self, name: &str) -> Result<Var> {
        self.names
            .get(name)
            .map(|&i| Var {
                model: self.id,
                index: i as u32,
            })
            .ok_or_else(|| ModelError::UnknownName {
                what: "variable",
                name: name.to_string(),
            })
    }
    /// The handle of the variable at column `index` (`None` past the end).
    pub fn handle(&self, index: usize) -> Option<Var> {
        (index < self.vars.len()).then_some(Var {
            model: self.id,
            index: index as u32,
        })
    }
    /// Metadata of a variable (`None` for a variable of another store).
    pub fn get(&self, v: Var) -> Option<&VarData> {
        if v.model != self.id {
            return None;
        }
        self.vars.get(v.index())
    }
    /// The name of `v` (`"?"` for a foreign handle).
    pub fn name(&self, v: Var) -> &str {
        self.get(v).map(|d| d.name.as_str()).unwrap_or("?")
    }
    /// The kind of `v` (`None` for a foreign handle).
    pub fn kind(&self, v: Var) -> Option<VarKind> {
        self.get(v).map(|d| d.kind)
    }
    /// `(lo, hi)` of `v` (NaN for a foreign handle).
    pub fn bounds(&self, v: Var) -> (f64, f64) {
        self.get(v)
            .map(|d| (d.lo, d.hi))
            .unwrap_or((f64::NAN, f64::NAN))
    }

    /// Fails unless `v` is a variable of this store ([`ModelError::ForeignVariable`] naming
    /// `context`).
    pub fn own(&self, v: Var, context: &str) -> Result<()> {
        if v.model != self.id || v.index() >= self.vars.len() {
            return Err(ModelError::ForeignVariable {
                context: context.to_string(),
                index: v.index(),
            });
        }
        Ok(())
    }

    /// Checks that an expression only uses this store's variables and finite numbers.
    pub(crate) fn validate_lin(&self, context: &str, e: &LinExpr) -> Result<()> {
        for (v, a) in e.terms() {
            self.own(v, context)?;
            if !a.is_finite() {
                return Err(ModelError::NonFiniteCoefficient {
                    context: context.to_string(),
                    term: self.name(v).to_string(),
                    value: a,
                });
            }
        }
        if !e.constant_term().is_finite() {
            return Err(ModelError::NonFiniteCoefficient {
                context: context.to_string(),
                term: "constant".into(),
                value: e.constant_term(),
            });
        }
        Ok(())
    }

    /// As [`VarStore::validate_lin`] for a quadratic expression.
    pub(crate) fn validate_quad(&self, context: &str, e: &QuadExpr) -> Result<()> {
        for ((a, b), q) in e.quad_terms() {
            self.own(a, context)?;
            self.own(b, context)?;
            if !q.is_finite() {
                return Err(ModelError::NonFiniteCoefficient {
                    context: context.to_string(),
                    term: format!("{}*{}", self.name(a), self.name(b)),
                    value: q,
                });
            }
        }
        self.validate_lin(context, e.linear())
    }

    /// `2 x + y - 1` with this store's names, terms in column order.
    pub fn lin_text(&self, e: &LinExpr) -> String {
        let pairs: Vec<(String, f64)> = e
            .sorted_terms()
            .into_iter()
            .map(|(v, a)| (self.name(v).to_string(), a))
            .collect();
        terms(&pairs, e.constant_term())
    }

    /// A quadratic expression: the affine part, then `[ q x*y + … ]`.
    pub fn quad_text(&self, e: &QuadExpr) -> String {
        let q: Vec<(String, f64)> = e
            .sorted_quad_terms()
            .into_iter()
            .map(|((a, b), k)| {
                let n = if a == b {
                    format!("{}^2", self.name(a))
                } else {
                    format!("{}*{}", self.name(a), self.name(b))
                };
                (n, k)
            })
            .collect();
        let lin = self.lin_text(e.linear());
        if q.is_empty() {
            lin
        } else {
            format!("{lin} + [ {} ]", terms(&q, 0.0))
        }
    }
}

/// Validated bounds of a `kind` variable (see the module docs).
fn normalise_bounds(name: &str, kind: VarKind, lo: f64, hi: f64) -> Result<(f64, f64)> {
    let bad = || ModelError::InvalidBounds {
        var: name.to_string(),
        lo,
        hi,
    };
    if lo.is_nan() || hi.is_nan() || lo > hi || lo == f64::INFINITY || hi == f64::NEG_INFINITY {
        return Err(bad());
    }
    match kind {
        VarKind::Continuous => Ok((lo, hi)),
        VarKind::Integer => {
            let (l, h) = ((lo - 1e-9).ceil(), (hi + 1e-9).floor());
            if l > h {
                return Err(bad());
            }
            Ok((l, h))
        }
        VarKind::Binary => {
            let (l, h) = (lo.max(0.0).ceil(), hi.min(1.0).floor());
            if l > h {
                return Err(bad());
            }
            Ok((l, h))
        }
    }
}

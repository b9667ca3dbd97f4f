//! Sparse affine and quadratic expressions with operator overloading.
//!
//! `2.0 * x + y - 1.0` is a [`LinExpr`]; `x * y`, `e1 * e2` and [`square`]`(e)` are [`QuadExpr`]s
//! (for objectives). Terms live in insertion-ordered maps (indexmap) and every lowering sorts them
//! by column, so equal models lower to byte-identical matrices whatever order terms were written in.

use super::variable::Var;
use indexmap::IndexMap;
use std::iter::Sum;
use std::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// An affine expression `Σ aᵢ xᵢ + c`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LinExpr {
    pub(crate) terms: IndexMap<Var, f64>,
    pub(crate) constant: f64,
}

impl LinExpr {
    /// The zero expression.
    pub fn new() -> Self {
        Self::default()
    }
    /// A constant expression.
    pub fn constant(c: f64) -> Self {
        LinExpr {
            terms: IndexMap::new(),
            constant: c,
        }
    }
    /// `Σ coef·var` from pairs (duplicates are summed).
    pub fn from_terms<I: IntoIterator<Item = (Var, f64)>>(terms: I) -> Self {
        let mut e = LinExpr::new();
        for (v, a) in terms {
            e.add_term(v, a);
        }
        e
    }
    /// Adds `coef·var` in place.
    pub fn add_term(&mut self, var: Var, coef: f64) -> &mut Self {
        *self.terms.entry(var).or_insert(0.0) += coef;
        self
    }
    /// The constant part.
    pub fn constant_term(&self) -> f64 {
        self.constant
    }
    /// The coefficient of `var` (0 if absent).
    pub fn coef(&self, var: Var) -> f64 {
        self.terms.get(&var).copied().unwrap_or(0.0)
    }
    /// The terms in insertion order (explicit zeros included).
    pub fn terms(&self) -> impl Iterator<Item = (Var, f64)> + '_ {
        self.terms.iter().map(|(v, a)| (*v, *a))
    }
    /// The non-zero terms sorted by variable index: the canonical order used by every lowering.
    pub fn sorted_terms(&self) -> Vec<(Var, f64)> {
        let mut t: Vec<(Var, f64)> = self
            .terms
            .iter()
            .filter(|(_, a)| **a != 0.0)
            .map(|(v, a)| (*v, *a))
            .collect();
        t.sort_by_key(|(v, _)| v.index);
        t
    }
    /// Number of stored terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }
    /// True when there are no variable terms.
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }
    /// Evaluates at a point given as values indexed by variable index.
    pub fn eval(&self, values: &[f64]) -> f64 {
        self.constant
            + self
                .terms
                .iter()
                .map(|(v, a)| a * values.get(v.index()).copied().unwrap_or(f64::NAN))
                .sum::<f64>()
    }
}

impl From<Var> for LinExpr {
    fn from(v: Var) -> Self {
        let mut e = LinExpr::new();
        e.add_term(v, 1.0);
        e
    }
}
impl From<f64> for LinExpr {
    fn from(c: f64) -> Self {
        LinExpr::constant(c)
    }
}
impl From<&LinExpr> for LinExpr {
    fn from(e: &LinExpr) -> Self {
        e.clone()
    }
}

/// A quadratic expression `Σ qᵢⱼ xᵢ xⱼ + (affine part)`. Keys are stored with `i ≤ j`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct QuadExpr {
    pub(crate) quad: IndexMap<(Var, Var), f64>,
    pub(crate) linear: LinExpr,
}

impl QuadExpr {
    /// The zero expression.
    pub fn new() -> Self {
        Self::default()
    }
    /// Adds `coef·a·b` in place.
    pub fn add_quad_term(&mut self, a: Var, b: Var, coef: f64) -> &mut Self {
        let key = if a.index <= b.index { (a, b) } else { (b, a) };
        *self.quad.entry(key).or_insert(0.0) += coef;
        self
    }
    /// The affine part.
    pub fn linear(&self) -> &LinExpr {
        &self.linear
    }
    /// The quadratic terms `((xᵢ, xⱼ), qᵢⱼ)` with `i ≤ j`, in insertion order.
    pub fn quad_terms(&self) -> impl Iterator<Item = ((Var, Var), f64)> + '_ {
        self.quad.iter().map(|(k, a)| (*k, *a))
    }
    /// Non-zero quadratic terms sorted by (i, j): the canonical order.
    pub fn sorted_quad_terms(&self) -> Vec<((Var, Var), f64)> {
        let mut t: Vec<_> = self
            .quad
            .iter()
            .filter(|(_, a)| **a != 0.0)
            .map(|(k, a)| (*k, *a))
            .collect();
        t.sort_by_key(|((a, b), _)| (a.index, b.index));
        t
    }
    /// True when no quadratic term is non-zero.
    pub fn is_affine(&self) -> bool {
        self.quad.values().all(|a| *a == 0.0)
    }
    /// Evaluates at a point given as values indexed by variable index.
    pub fn eval(&self, values: &[f64]) -> f64 {
        let get = |v: Var| values.get(v.index()).copied().unwrap_or(f64::NAN);
        self.linear.eval(values)
            + self
                .quad
                .iter()
                .map(|((a, b), q)| q * get(*a) * get(*b))
                .sum::<f64>()
    }
    fn scale(mut self, k: f64) -> Self {
        for a in self.quad.values_mut() {
            if *a != 0.0 {
                *a *= k;
            }
        }
        self.linear *= k;
        self
    }
}

impl From<LinExpr> for QuadExpr {
    fn from(linear: LinExpr) -> Self {
        QuadExpr {
            quad: IndexMap::new(),
            linear,
        }
    }
}
impl From<Var> for QuadExpr {
    fn from(v: Var) -> Self {
        QuadExpr::from(LinExpr::from(v))
    }
}
impl From<f64> for QuadExpr {
    fn from(c: f64) -> Self {
        QuadExpr::from(LinExpr::constant(c))
    }
}

/// `e²` as a quadratic expression (sums of squares are how convex objectives are written).
pub fn square(e: impl Into<LinExpr>) -> QuadExpr {
    let e = e.into();
    e.clone() * e
}

/// `Σ eᵢ` over an iterator of anything convertible to a [`LinExpr`].
pub fn sum<T: Into<LinExpr>, I: IntoIterator<Item = T>>(items: I) -> LinExpr {
    items.into_iter().map(Into::into).sum()
}

// ---------- LinExpr arithmetic ----------

impl<T: Into<LinExpr>> AddAssign<T> for LinExpr {
    fn add_assign(&mut self, rhs: T) {
        let rhs = rhs.into();
        for (v, a) in rhs.terms {
            *self.terms.entry(v).or_insert(0.0) += a;
        }
        self.constant += rhs.constant;
    }
}
impl<T: Into<LinExpr>> SubAssign<T> for LinExpr {
    fn sub_assign(&mut self, rhs: T) {
        let rhs = rhs.into();
        for (v, a) in rhs.terms {
            *self.terms.entry(v).or_insert(0.0) -= a;
        }
        self.constant -= rhs.constant;
    }
}
impl MulAssign<f64> for LinExpr {
    fn mul_assign(&mut self, k: f64) {
        // 0·∞ stays 0, so scaling by a non-finite factor reports the real culprit.
        for a in self.terms.values_mut() {
            if *a != 0.0 {
                *a *= k;
            }
        }
        if self.constant != 0.0 {
            self.constant *= k;
        }
    }
}
impl<T: Into<LinExpr>> Add<T> for LinExpr {
    type Output = LinExpr;
    fn add(mut self, rhs: T) -> LinExpr {
        self += rhs;
        self
    }
}
impl<T: Into<LinExpr>> Sub<T> for LinExpr {
    type Output = LinExpr;
    fn sub(mut self, rhs: T) -> LinExpr {
        self -= rhs;
        self
    }
}
impl Mul<f64> for LinExpr {
    type Output = LinExpr;
    fn mul(mut self, k: f64) -> LinExpr {
        self *= k;
        self
    }
}
impl Mul<LinExpr> for f64 {
    type Output = LinExpr;
    fn mul(self, e: LinExpr) -> LinExpr {
        e * self
    }
}
impl Neg for LinExpr {
    type Output = LinExpr;
    fn neg(self) -> LinExpr {
        self * -1.0
    }
}
impl Sum for LinExpr {
    fn sum<I: Iterator<Item = LinExpr>>(iter: I) -> LinExpr {
        let mut acc = LinExpr::new();
        for e in iter {
            acc += e;
        }
        acc
    }
}
impl Sum<Var> for LinExpr {
    fn sum<I: Iterator<Item = Var>>(iter: I) -> LinExpr {
        let mut acc = LinExpr::new();
        for v in iter {
            acc.add_term(v, 1.0);
        }
        acc
    }
}
impl Mul<LinExpr> for LinExpr {
    type Output = QuadExpr;
    fn mul(self, rhs: LinExpr) -> QuadExpr {
        let mut q = QuadExpr::new();
        for (a, ka) in self.terms() {
            for (b, kb) in rhs.terms() {
                q.add_quad_term(a, b, ka * kb);
            }
        }
        q.linear = self.clone() * rhs.constant + rhs.clone() * self.constant;
        q.linear.constant = self.constant * rhs.constant;
        q
    }
}
impl Mul<Var> for LinExpr {
    type Output = QuadExpr;
    fn mul(self, rhs: Var) -> QuadExpr {
        self * LinExpr::from(rhs)
    }
}

// ---------- Var arithmetic ----------

impl<T: Into<LinExpr>> Add<T> for Var {
    type Output = LinExpr;
    fn add(self, rhs: T) -> LinExpr {
        LinExpr::from(self) + rhs
    }
}
impl<T: Into<LinExpr>> Sub<T> for Var {
    type Output = LinExpr;
    fn sub(self, rhs: T) -> LinExpr {
        LinExpr::from(self) - rhs
    }
}
impl Mul<f64> for Var {
    type Output = LinExpr;
    fn mul(self, k: f64) -> LinExpr {
        LinExpr::from_terms([(self, k)])
    }
}
impl Mul<Var> for f64 {
    type Output = LinExpr;
    fn mul(self, v: Var) -> LinExpr {
        LinExpr::from_terms([(v, self)])
    }
}
impl Neg for Var {
    type Output = LinExpr;
    fn neg(self) -> LinExpr {
        LinExpr::from_terms([(self, -1.0)])
    }
}
impl Mul<Var> for Var {
    type Output = QuadExpr;
    fn mul(self, rhs: Var) -> QuadExpr {
        let mut q = QuadExpr::new();
        q.add_quad_term(self, rhs, 1.0);
        q
    }
}
impl Mul<LinExpr> for Var {
    type Output = QuadExpr;
    fn mul(self, rhs: LinExpr) -> QuadExpr {
        LinExpr::from(self) * rhs
    }
}

// ---------- f64 on the left ----------

impl Add<LinExpr> for f64 {
    type Output = LinExpr;
    fn add(self, rhs: LinExpr) -> LinExpr {
        rhs + self
    }
}
impl Sub<LinExpr> for f64 {
    type Output = LinExpr;
    fn sub(self, rhs: LinExpr) -> LinExpr {
        -rhs + self
    }
}
impl Add<Var> for f64 {
    type Output = LinExpr;
    fn add(self, rhs: Var) -> LinExpr {
        LinExpr::from(rhs) + self
    }
}
impl Sub<Var> for f64 {
    type Output = LinExpr;
    fn sub(self, rhs: Var) -> LinExpr {
        -rhs + self
    }
}

// ---------- QuadExpr arithmetic ----------

impl<T: Into<QuadExpr>> AddAssign<T> for QuadExpr {
    fn add_assign(&mut self, rhs: T) {
        let rhs = rhs.into();
        for ((a, b), k) in rhs.quad {
            *self.quad.entry((a, b)).or_insert(0.0) += k;
        }
        self.linear += rhs.linear;
    }
}
impl<T: Into<QuadExpr>> SubAssign<T> for QuadExpr {
    fn sub_assign(&mut self, rhs: T) {
        *self += rhs.into().scale(-1.0);
    }
}
impl<T: Into<QuadExpr>> Add<T> for QuadExpr {
    type Output = QuadExpr;
    fn add(mut self, rhs: T) -> QuadExpr {
        self += rhs;
        self
    }
}
impl<T: Into<QuadExpr>> Sub<T> for QuadExpr {
    type Output = QuadExpr;
    fn sub(mut self, rhs: T) -> QuadExpr {
        self -= rhs;
        self
    }
}
impl Mul<f64> for QuadExpr {
    type Output = QuadExpr;
    fn mul(self, k: f64) -> QuadExpr {
        self.scale(k)
    }
}
impl Mul<QuadExpr> for f64 {
    type Output = QuadExpr;
    fn mul(self, q: QuadExpr) -> QuadExpr {
        q.scale(self)
    }
}
impl Neg for QuadExpr {
    type Output = QuadExpr;
    fn neg(self) -> QuadExpr {
        self.scale(-1.0)
    }
}
impl Sum for QuadExpr {
    fn sum<I: Iterator<Item = QuadExpr>>(iter: I) -> QuadExpr {
        let mut acc = QuadExpr::new();
        for e in iter {
            acc += e;
        }
        acc
    }
}
impl Add<QuadExpr> for LinExpr {
    type Output = QuadExpr;
    fn add(self, rhs: QuadExpr) -> QuadExpr {
        rhs + self
    }
}
impl Add<QuadExpr> for Var {
    type Output = QuadExpr;
    fn add(self, rhs: QuadExpr) -> QuadExpr {
        rhs + self
    }
}
impl Sub<QuadExpr> for LinExpr {
    type Output = QuadExpr;
    fn sub(self, rhs: QuadExpr) -> QuadExpr {
        -rhs + self
    }
}

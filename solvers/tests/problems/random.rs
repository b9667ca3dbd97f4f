//! Seeded random instances for the cross-checks and the benchmark.
//!
//! Every instance is feasible and bounded by construction:
//! - continuous variables live in boxes, integers and binaries have finite bounds (the epigraph
//!   variable `t` of a cone objective is bounded below by 0 and has a positive cost);
//! - a *known point* `v⁰` is drawn first; every linear row `lo ≤ a·v ≤ hi` is built around
//!   `a·v⁰` with a non-negative slack (zero slack in about a third of the rows, so some rows are
//!   tight), equality rows touch continuous variables only;
//! - implications `z ⇒ a·x ≤ h` (or `= h`) hold at `v⁰` when active there, and cut `v⁰` off
//!   otherwise (so they matter);
//! - every cone `‖A v + b‖ ≤ c·v + d` takes `d = ‖A v⁰ + b‖ − c·v⁰ + margin`, margin ≥ 0;
//! - the quadratic objective is a sum of squares of random affine forms (convex by construction).
//!
//! [`Instance::model`] builds the model, or, given values of the integer variables, the
//! continuous *leaf* model in which those variables are continuous with equal bounds and every
//! implication is resolved (kept as a plain row when active, dropped otherwise), which Clarabel
//! solves directly. The generator is splitmix64, so everything is deterministic per seed.

use modeling::{Activation, LinExpr, Model, ModelError, QuadExpr, Var, VarKind};

/// splitmix64: a tiny deterministic generator (Steele, Lea, Flood 2014).
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// A generator for `seed`.
    pub fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xD1B5_4A32_D192_ED03)
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// Uniform in `[lo, hi)`, rounded to one decimal (readable dumps, exact MPS round trips).
    pub fn coef(&mut self, lo: f64, hi: f64) -> f64 {
        (self.uniform(lo, hi) * 10.0).round() / 10.0
    }
    /// A non-zero coefficient in `[−r, r]`, one decimal.
    pub fn nonzero(&mut self, r: f64) -> f64 {
        loop {
            let c = self.coef(-r, r);
            if c != 0.0 {
                return c;
            }
        }
    }
    /// Uniform integer in `lo..=hi`.
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next_u64() % ((hi - lo + 1) as u64)) as i64
    }
    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}

/// An affine form `Σ a_j v_j + c` over the instance's variables (by position).
#[derive(Clone, Debug, PartialEq)]
pub struct Affine {
    /// `(variable position, coefficient)`.
    pub coeffs: Vec<(usize, f64)>,
    /// Constant.
    pub constant: f64,
}

impl Affine {
    /// Value at `v`.
    pub fn eval(&self, v: &[f64]) -> f64 {
        self.constant + self.coeffs.iter().map(|&(j, a)| a * v[j]).sum::<f64>()
    }
    fn expr(&self, vars: &[Var]) -> LinExpr {
        let mut e = LinExpr::constant(self.constant);
        for &(j, a) in &self.coeffs {
            e.add_term(vars[j], a);
        }
        e
    }
}

/// `z ⇒ lo ≤ a·x ≤ hi`.
#[derive(Clone, Debug, PartialEq)]
pub struct ImplicationData {
    /// Position of the binary indicator.
    pub indicator: usize,
    /// Active on 1 (else on 0).
    pub on_one: bool,
    /// The implied row's function (constant 0).
    pub expr: Affine,
    /// Lower side.
    pub lo: f64,
    /// Upper side.
    pub hi: f64,
}

/// `‖entries‖ ≤ t`.
#[derive(Clone, Debug, PartialEq)]
pub struct SocData {
    /// The bound.
    pub t: Affine,
    /// The entries.
    pub entries: Vec<Affine>,
}

/// Kind of a variable position.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Continuous.
    Cont,
    /// General integer.
    Int,
    /// Binary.
    Bin,
}

/// A random instance (see the module docs). Variables: `v[0..n]` with `kinds[j]`, `bounds[j]`;
/// with an epigraph objective, one more variable `t ≥ 0` after them.
#[derive(Clone, Debug, PartialEq)]
pub struct Instance {
    /// Model name.
    pub name: String,
    /// Variable kinds.
    pub kinds: Vec<Kind>,
    /// Variable bounds.
    pub bounds: Vec<(f64, f64)>,
    /// Linear rows `lo ≤ a·v ≤ hi`.
    pub rows: Vec<(Affine, f64, f64)>,
    /// Implications.
    pub implications: Vec<ImplicationData>,
    /// Cones.
    pub socs: Vec<SocData>,
    /// Objective: Σ squares(affine)² + linear + weight·t (with `‖epigraph‖ ≤ t`).
    pub squares: Vec<Affine>,
    /// Linear objective part (its constant is the objective offset).
    pub linear: Affine,
    /// `(weight, entries)` of an epigraph term `weight · ‖entries‖`.
    pub epigraph: Option<(f64, Vec<Affine>)>,
    /// The known feasible point (without `t`).
    pub known: Vec<f64>,
}

/// Sizes of a random instance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sizes {
    /// Continuous variables.
    pub cont: usize,
    /// General integers.
    pub int: usize,
    /// Binaries.
    pub bin: usize,
    /// Linear rows.
    pub rows: usize,
    /// Implications.
    pub implications: usize,
    /// Squares in the objective.
    pub squares: usize,
    /// Cone constraints.
    pub socs: usize,
    /// Epigraph cone term in the objective.
    pub epigraph: bool,
    /// Density of random rows.
    pub density: f64,
}

impl Instance {
    /// Number of variables before `t`.
    pub fn n(&self) -> usize {
        self.kinds.len()
    }
    /// Positions of the integer and binary variables, in order.
    pub fn integral(&self) -> Vec<usize> {
        (0..self.n())
            .filter(|&j| self.kinds[j] != Kind::Cont)
            .collect()
    }

    /// The model; with `fix` (values of [`Instance::integral`] in order) the continuous leaf.
    pub fn model(&self, fix: Option<&[f64]>) -> Result<Model, ModelError> {
        let mut m = Model::new(self.name.clone());
        let integral = self.integral();
        let mut fixed: Vec<Option<f64>> = vec![None; self.n()];
        if let Some(f) = fix {
            for (k, &j) in integral.iter().enumerate() {
                fixed[j] = f.get(k).copied();
            }
        }
        let mut vars = Vec::with_capacity(self.n() + 1);
        for (j, (&kind, &(lo, hi))) in self.kinds.iter().zip(&self.bounds).enumerate() {
            let prefix = match kind {
                Kind::Cont => "x",
                Kind::Int => "n",
                Kind::Bin => "z",
            };
            let name = format!("{prefix}[{j}]");
            let v = match (fixed[j], kind) {
                (Some(val), _) => m.continuous(name, val, val)?,
                (None, Kind::Cont) => m.continuous(name, lo, hi)?,
                (None, Kind::Int) => m.integer(name, lo, hi)?,
                (None, Kind::Bin) => m.binary(name)?,
            };
            vars.push(v);
        }
        let t = if self.epigraph.is_some() {
            Some(m.continuous("t", 0.0, f64::INFINITY)?)
        } else {
            None
        };
        for (i, (a, lo, hi)) in self.rows.iter().enumerate() {
            m.add_constraint(format!("row[{i}]"), a.expr(&vars).in_range(*lo, *hi))?;
        }
        for (i, imp) in self.implications.iter().enumerate() {
            let c = imp.expr.expr(&vars).in_range(imp.lo, imp.hi);
            let name = format!("imp[{i}]");
            match fixed[imp.indicator] {
                Some(val) => {
                    let active_value = if imp.on_one { 1.0 } else { 0.0 };
                    if (val - active_value).abs() < 0.5 {
                        m.add_constraint(name, c)?;
                    }
                }
                None => {
                    let act = if imp.on_one {
                        Activation::OnOne
                    } else {
                        Activation::OnZero
                    };
                    m.add_implication(name, vars[imp.indicator], act, c)?;
                }
            }
        }
        for (i, s) in self.socs.iter().enumerate() {
            m.add_soc(
                format!("soc[{i}]"),
                s.t.expr(&vars),
                s.entries.iter().map(|e| e.expr(&vars)).collect(),
            )?;
        }
        let mut obj = QuadExpr::from(self.linear.expr(&vars));
        for sq in &self.squares {
            obj += modeling::square(sq.expr(&vars));
        }
        if let (Some((w, entries)), Some(t)) = (&self.epigraph, t) {
            m.add_soc("epi", t, entries.iter().map(|e| e.expr(&vars)).collect())?;
            obj += *w * t;
        }
        m.minimize(obj)?;
        Ok(m)
    }

    /// The objective at the known point (with `t` at its smallest feasible value).
    pub fn known_objective(&self) -> f64 {
        let v = &self.known;
        let mut f =
            self.linear.eval(v) + self.squares.iter().map(|s| s.eval(v).powi(2)).sum::<f64>();
        if let Some((w, entries)) = &self.epigraph {
            f += w * entries
                .iter()
                .map(|e| e.eval(v).powi(2))
                .sum::<f64>()
                .sqrt();
        }
        f
    }
}

/// A random sparse affine form over positions `0..n` (at least one term), constant in `[−c, c]`.
fn random_affine(
    rng: &mut Rng,
    n: usize,
    density: f64,
    coef: f64,
    c: f64,
    only: &[usize],
) -> Affine {
    let pool: Vec<usize> = if only.is_empty() {
        (0..n).collect()
    } else {
        only.to_vec()
    };
    let mut coeffs: Vec<(usize, f64)> = Vec::new();
    for &j in &pool {
        if rng.chance(density) {
            coeffs.push((j, rng.nonzero(coef)));
        }
    }
    if coeffs.is_empty() && !pool.is_empty() {
        let j = pool[rng.int(0, pool.len() as i64 - 1) as usize];
        coeffs.push((j, rng.nonzero(coef)));
    }
    let constant = if c > 0.0 { rng.coef(-c, c) } else { 0.0 };
    Affine { coeffs, constant }
}

/// A random instance of the given sizes (see the module docs for the construction).
pub fn instance(name: &str, seed: u64, s: Sizes) -> Instance {
    let mut rng = Rng::new(seed);
    let mut kinds = Vec::new();
    let mut bounds = Vec::new();
    let mut known = Vec::new();
    for _ in 0..s.cont {
        let w = rng.coef(1.0, 4.0);
        let lo = rng.coef(-3.0, 0.0);
        let hi = lo + w;
        kinds.push(Kind::Cont);
        bounds.push((lo, hi));
        known.push(rng.coef(lo, hi).clamp(lo, hi));
    }
    for _ in 0..s.int {
        let lo = rng.int(-3, 0) as f64;
        let hi = lo + rng.int(1, 5) as f64;
        kinds.push(Kind::Int);
        bounds.push((lo, hi));
        known.push(rng.int(lo as i64, hi as i64) as f64);
    }
    for _ in 0..s.bin {
        kinds.push(Kind::Bin);
        bounds.push((0.0, 1.0));
        known.push(if rng.chance(0.5) { 1.0 } else { 0.0 });
    }
    let n = kinds.len();
    let cont: Vec<usize> = (0..s.cont).collect();
    let bins: Vec<usize> = (s.cont + s.int..n).collect();
    let mut rows = Vec::new();
    for _ in 0..s.rows {
        let equality = !cont.is_empty() && rng.chance(0.1);
        let a = random_affine(
            &mut rng,
            n,
            s.density,
            3.0,
            0.0,
            if equality { &cont } else { &[] },
        );
        let v0 = a.eval(&known);
        let slack = if rng.chance(0.3) {
            0.0
        } else {
            rng.coef(0.0, 2.0).abs()
        };
        let (lo, hi) = if equality {
            (v0, v0)
        } else if rng.chance(0.5) {
            (f64::NEG_INFINITY, v0 + slack)
        } else {
            (v0 - slack, f64::INFINITY)
        };
        rows.push((a, lo, hi));
    }
    let mut implications = Vec::new();
    if !cont.is_empty() && !bins.is_empty() {
        for _ in 0..s.implications {
            let indicator = bins[rng.int(0, bins.len() as i64 - 1) as usize];
            let on_one = rng.chance(0.6);
            let a = random_affine(&mut rng, n, 0.6, 2.0, 0.0, &cont);
            let v0 = a.eval(&known);
            let active = (known[indicator] == 1.0) == on_one;
            let shift = if active {
                if rng.chance(0.4) {
                    0.0
                } else {
                    rng.coef(0.0, 1.5).abs()
                }
            } else {
                -rng.coef(0.3, 2.0).abs()
            };
            let (lo, hi) = if rng.chance(0.2) {
                (v0 + shift.min(0.0), v0 + shift.min(0.0))
            } else if rng.chance(0.5) {
                (f64::NEG_INFINITY, v0 + shift)
            } else {
                (v0 - shift, f64::INFINITY)
            };
            implications.push(ImplicationData {
                indicator,
                on_one,
                expr: a,
                lo,
                hi,
            });
        }
    }
    let mut socs = Vec::new();
    for _ in 0..s.socs {
        let k = rng.int(2, 3) as usize;
        let entries: Vec<Affine> = (0..k)
            .map(|_| random_affine(&mut rng, n, s.density.max(0.3), 2.0, 1.0, &[]))
            .collect();
        let mut t = random_affine(&mut rng, n, 0.3, 0.5, 0.0, &[]);
        let norm = entries
            .iter()
            .map(|e| e.eval(&known).powi(2))
            .sum::<f64>()
            .sqrt();
        let margin = if rng.chance(0.25) {
            0.0
        } else {
            rng.coef(0.1, 1.0)
        };
        t.constant = norm - t.eval(&known) + margin;
        socs.push(SocData { t, entries });
    }
    let squares = (0..s.squares)
        .map(|_| random_affine(&mut rng, n, s.density.max(0.3), 2.0, 2.0, &[]))
        .collect();
    let linear = Affine {
        coeffs: (0..n)
            .map(|j| {
                let r = if kinds[j] == Kind::Cont { 1.0 } else { 3.0 };
                (j, rng.coef(-r, r))
            })
            .filter(|(_, a)| *a != 0.0)
            .collect(),
        constant: 0.0,
    };
    let epigraph = s.epigraph.then(|| {
        let k = rng.int(2, 3) as usize;
        let entries = (0..k)
            .map(|_| random_affine(&mut rng, n, 0.5, 2.0, 2.0, &[]))
            .collect();
        (rng.coef(0.5, 2.0), entries)
    });
    Instance {
        name: name.to_string(),
        kinds,
        bounds,
        rows,
        implications,
        socs,
        squares,
        linear,
        epigraph,
        known,
    }
}

/// A random MIQP with `bin` binaries and `cont` continuous variables.
pub fn miqp(seed: u64, cont: usize, bin: usize) -> Instance {
    instance(
        &format!("miqp_{seed}"),
        seed,
        Sizes {
            cont,
            int: 0,
            bin,
            rows: (cont + bin).div_ceil(3).max(1),
            implications: bin.div_ceil(3),
            squares: cont + 1,
            socs: 0,
            epigraph: false,
            density: 0.35,
        },
    )
}

/// A random MISOCP: cone constraints, an epigraph cone term, at most one square.
pub fn misocp(seed: u64, cont: usize, bin: usize) -> Instance {
    let mut rng = Rng::new(seed ^ 0x5EED);
    let squares = rng.int(0, 1) as usize;
    let socs = rng.int(1, 2) as usize;
    instance(
        &format!("misocp_{seed}"),
        seed,
        Sizes {
            cont,
            int: 0,
            bin,
            rows: (cont + bin).div_ceil(4).max(1),
            implications: bin.div_ceil(4),
            squares,
            socs,
            epigraph: true,
            density: 0.35,
        },
    )
}

/// A random MILP with general integers, binaries and continuous variables.
pub fn milp(seed: u64, cont: usize, int: usize, bin: usize) -> Instance {
    instance(
        &format!("milp_{seed}"),
        seed,
        Sizes {
            cont,
            int,
            bin,
            rows: (cont + int + bin).div_ceil(2).max(1),
            implications: bin.div_ceil(3),
            squares: 0,
            socs: 0,
            epigraph: false,
            density: 0.4,
        },
    )
}

/// Footstep-like region assignment: `feet` footholds `p_f ∈ ℝ²`, each in one of `regions`
/// rectangular stepping stones chosen by binaries (`Σ_r z_{f,r} = 1`, `z_{f,r} ⇒ p_f ∈ R_r` as
/// two range implications), reach `|p_f − p_{f−1}|_∞ ≤ 1.2` from a fixed start, objective
/// `Σ_f 0.1‖p_f − p_{f−1}‖² + ‖p_F − goal‖²`. Stones lie along the x axis with a seeded jitter.
/// Returns the model and its binaries.
pub fn footstep(feet: usize, regions: usize, seed: u64) -> Result<(Model, Vec<Var>), ModelError> {
    let mut rng = Rng::new(seed);
    let mut m = Model::new(format!("footstep_{feet}x{regions}"));
    let stones: Vec<(f64, f64, f64, f64)> = (0..regions)
        .map(|r| {
            let x0 = r as f64 * 1.0 + rng.coef(-0.1, 0.1);
            let y0 = rng.coef(-0.6, 0.2);
            (x0, x0 + 0.6, y0, y0 + rng.coef(0.3, 0.6))
        })
        .collect();
    let xmax = regions as f64 + 1.0;
    let goal = (regions as f64 - 0.7, 0.1);
    let mut prev: (LinExpr, LinExpr) = (LinExpr::constant(0.3), LinExpr::constant(0.0));
    let mut obj = QuadExpr::new();
    let mut binaries = Vec::new();
    for f in 0..feet {
        let px = m.continuous(format!("p[{f}].x"), -1.0, xmax)?;
        let py = m.continuous(format!("p[{f}].y"), -2.0, 2.0)?;
        let z = m.binary_vec(&format!("z[{f}]"), regions)?;
        m.add_constraint(format!("one[{f}]"), modeling::sum(z.clone()).equals(1.0))?;
        for (r, &(x0, x1, y0, y1)) in stones.iter().enumerate() {
            m.add_implication(
                format!("in[{f},{r}].x"),
                z[r],
                Activation::OnOne,
                LinExpr::from(px).in_range(x0, x1),
            )?;
            m.add_implication(
                format!("in[{f},{r}].y"),
                z[r],
                Activation::OnOne,
                LinExpr::from(py).in_range(y0, y1),
            )?;
        }
        m.add_constraint(
            format!("reach[{f}].x"),
            (px - prev.0.clone()).in_range(-1.2, 1.2),
        )?;
        m.add_constraint(
            format!("reach[{f}].y"),
            (py - prev.1.clone()).in_range(-1.2, 1.2),
        )?;
        obj += 0.1 * modeling::square(px - prev.0.clone());
        obj += 0.1 * modeling::square(py - prev.1.clone());
        prev = (LinExpr::from(px), LinExpr::from(py));
        binaries.extend(z);
    }
    obj += modeling::square(prev.0 - goal.0) + modeling::square(prev.1 - goal.1);
    m.minimize(obj)?;
    Ok((m, binaries))
}

/// Kinds of the variables of `m` (for enumeration helpers).
pub fn integral_vars(m: &Model) -> Vec<Var> {
    m.vars()
        .filter(|&v| m.var_data(v).is_some_and(|d| d.kind != VarKind::Continuous))
        .collect()
}

/// How [`flawed`] spoils a feasible, bounded instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flaw {
    /// Integer infeasible, relaxation feasible in the row itself: `Σ_{j∈S} 2·v_j = 2k + 1` over
    /// a random set `S` of integral variables (`0 ≤ k < |S|`, so `v = (2k+1)/(2|S|)` solves it
    /// fractionally).
    Parity,
    /// Infeasible over the box: `a·v ≥ max_box(a·v) + 1` for a random affine `a`.
    Box,
    /// Unbounded: a new continuous `u ≥ 0` with cost −1 in one row `u + a·v ≥ c` that never
    /// bounds it above (the known point extended by a large enough `u` stays feasible).
    Unbounded,
}

/// `base` spoiled by `flaw` (deterministic per `seed`); the name gets a suffix. Infeasible for
/// [`Flaw::Parity`] and [`Flaw::Box`], unbounded for [`Flaw::Unbounded`], by construction.
pub fn flawed(base: &Instance, flaw: Flaw, seed: u64) -> Instance {
    let mut rng = Rng::new(seed);
    let mut inst = base.clone();
    let n = inst.n();
    match flaw {
        Flaw::Parity => {
            let ints = inst.integral();
            let pool = if ints.is_empty() {
                (0..n).collect()
            } else {
                ints
            };
            let mut set: Vec<usize> = pool.iter().copied().filter(|_| rng.chance(0.6)).collect();
            if set.is_empty() {
                set.push(pool[0]);
            }
            let k = rng.int(0, set.len() as i64 - 1) as f64;
            let rhs = 2.0 * k + 1.0;
            let a = Affine {
                coeffs: set.iter().map(|&j| (j, 2.0)).collect(),
                constant: 0.0,
            };
            inst.rows.push((a, rhs, rhs));
            inst.name = format!("{}-parity", base.name);
        }
        Flaw::Box => {
            let a = random_affine(&mut rng, n, 0.6, 3.0, 0.0, &[]);
            let max: f64 = a
                .coeffs
                .iter()
                .map(|&(j, c)| (c * inst.bounds[j].0).max(c * inst.bounds[j].1))
                .sum();
            inst.rows.push((a, max + 1.0, f64::INFINITY));
            inst.name = format!("{}-box", base.name);
        }
        Flaw::Unbounded => {
            let a = random_affine(&mut rng, n, 0.5, 2.0, 2.0, &[]);
            let c = rng.coef(-2.0, 2.0);
            let u = n;
            inst.kinds.push(Kind::Cont);
            inst.bounds.push((0.0, f64::INFINITY));
            let u0 = (c - a.eval(&inst.known)).max(0.0);
            inst.known.push(u0);
            let mut row = a;
            row.coeffs.push((u, 1.0));
            inst.rows.push((row, c, f64::INFINITY));
            inst.linear.coeffs.push((u, -1.0));
            inst.name = format!("{}-unbounded", base.name);
        }
    }
    inst
}

/// A market-split MILP (Cornuéjols–Dawande): `Σ_j a_ij x_j = ⌊Σ_j a_ij / 2⌋` for `rows` rows
/// over `cols` binaries with `a_ij ∈ 0..=99`, and a small random cost. Hard for LP-based
/// branch and bound already at 4 × 30 (used where a solve must outlast a time limit).
pub fn market_split(rows: usize, cols: usize, seed: u64) -> Result<Model, ModelError> {
    let mut rng = Rng::new(seed);
    let mut m = Model::new(format!("market-split-{rows}x{cols}"));
    let x = m.binary_vec("x", cols)?;
    for i in 0..rows {
        let a: Vec<f64> = (0..cols).map(|_| rng.int(0, 99) as f64).collect();
        let rhs = (a.iter().sum::<f64>() / 2.0).floor();
        let e = modeling::sum(x.iter().zip(&a).map(|(&v, &c)| c * v));
        m.add_constraint(format!("split{i}"), e.equals(rhs))?;
    }
    let cost = modeling::sum(x.iter().map(|&v| rng.uniform(0.0, 1.0) * v));
    m.minimize(cost)?;
    Ok(m)
}

//! The conformance problem library: small models with optima derived by hand (or by enumeration),
//! shared by `conformance.rs`, `mps_round_trip.rs` and the benchmark.
//!
//! Every [`Problem`] carries its [`Tag`]s (class and features), the expected outcome and, for
//! feasible problems, one complete optimal point by variable name (auxiliary variables created by
//! products and segment selections included), so the library checks itself: the point passes
//! `Model::check` and has the expected objective; problems whose variables are all integral are
//! also enumerated exhaustively (see `conformance.rs`). The derivation of every optimum is in the
//! comment above its builder.
//!
//! `random` holds the seeded generators of the randomised cross-checks and the benchmark families.

#![allow(dead_code)]

pub mod random;

use modeling::{
    square, Activation, Cone, LinExpr, Model, ModelError, ProblemClass, Segment,
    SegmentFormulation, VarKind,
};

const INF: f64 = f64::INFINITY;

/// Class and feature tags of a library problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Tag {
    /// Linear program.
    Lp,
    /// Mixed-integer linear program.
    Milp,
    /// Convex QP.
    Qp,
    /// Mixed-integer QP.
    Miqp,
    /// Second-order cone program.
    Socp,
    /// Mixed-integer SOCP.
    Misocp,
    /// No feasible point.
    Infeasible,
    /// Objective unbounded.
    Unbounded,
    /// Uses `Model::add_implication`.
    Implication,
    /// Uses `Model::add_segment_selection`.
    Segment,
    /// Uses `Model::add_product`.
    Product,
    /// General (non-binary) integers.
    GeneralInteger,
    /// Mostly equality rows.
    EqualityHeavy,
    /// A variable fixed by equal bounds.
    Degenerate,
    /// Maximisation.
    Maximize,
    /// Rotated second-order cone.
    RotatedSoc,
}

impl Tag {
    /// The class tag of a problem class.
    pub fn of_class(c: ProblemClass) -> Tag {
        match c {
            ProblemClass::Lp => Tag::Lp,
            ProblemClass::Milp => Tag::Milp,
            ProblemClass::Qp => Tag::Qp,
            ProblemClass::Miqp => Tag::Miqp,
            ProblemClass::Socp => Tag::Socp,
            ProblemClass::Misocp => Tag::Misocp,
        }
    }
}

/// What a correct backend must answer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Expect {
    /// Optimal with this objective value (in the model's sense).
    Optimal(f64),
    /// Proven infeasible.
    Infeasible,
    /// Proven unbounded.
    Unbounded,
}

/// One library problem.
#[derive(Clone, Debug)]
pub struct Problem {
    /// Unique name.
    pub name: &'static str,
    /// Class and features.
    pub tags: Vec<Tag>,
    /// The model.
    pub model: Model,
    /// Expected outcome.
    pub expect: Expect,
    /// A complete optimal point by variable name (empty for infeasible/unbounded problems).
    pub point: Vec<(String, f64)>,
    /// Variables whose optimal value is unique (a backend must return exactly these values).
    pub unique: Vec<String>,
}

impl Problem {
    fn new(name: &'static str, tags: &[Tag], model: Model, expect: Expect) -> Self {
        Problem {
            name,
            tags: tags.to_vec(),
            model,
            expect,
            point: Vec::new(),
            unique: Vec::new(),
        }
    }
    /// Sets the known optimal point; every listed variable is also marked unique.
    fn point(mut self, p: &[(&str, f64)]) -> Self {
        self.point = p.iter().map(|(n, v)| (n.to_string(), *v)).collect();
        self.unique = p.iter().map(|(n, _)| n.to_string()).collect();
        self
    }
    /// Restricts the unique variables to `names` (the others have alternative optima).
    fn only_unique(mut self, names: &[&str]) -> Self {
        self.unique = names.iter().map(|n| n.to_string()).collect();
        self
    }
    /// True if the problem has tag `t`.
    pub fn has(&self, t: Tag) -> bool {
        self.tags.contains(&t)
    }
    /// True when every variable is integer or binary.
    pub fn all_integral(&self) -> bool {
        self.model
            .vars()
            .all(|v| self.model.var_data(v).is_some_and(|d| d.kind.is_integral()))
    }
    /// The known point as values by variable index (`None` if a variable is missing).
    pub fn point_values(&self) -> Option<Vec<f64>> {
        let mut x = vec![f64::NAN; self.model.num_vars()];
        for (n, v) in &self.point {
            let var = self.model.var_by_name(n).ok()?;
            x[var.index()] = *v;
        }
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}

type R = Result<Problem, ModelError>;

/// All library problems, in a fixed order.
pub fn library() -> Vec<Problem> {
    let builders: Vec<fn() -> R> = vec![
        lp_production,
        lp_free_vars,
        lp_transport,
        lp_fixed_var,
        lp_infeasible,
        lp_unbounded,
        lp_ranged_max,
        qp_projection,
        qp_equality,
        qp_concave_max,
        qp_fixed_var,
        milp_knapsack,
        milp_general_integer,
        milp_infeasible_parity,
        milp_infeasible_binaries,
        milp_equality_heavy,
        milp_fixed_vars,
        milp_product_binary,
        milp_product_continuous,
        milp_implication_on_one,
        milp_implication_on_zero,
        milp_implication_equality,
        milp_segment_bigm,
        milp_segment_convex,
        miqp_integer_rounding,
        miqp_facility,
        miqp_regions,
        miqp_concave_max,
        miqp_segment_bigm,
        miqp_segment_convex,
        socp_distance,
        socp_with_quadratic,
        socp_rotated,
        socp_max_disk,
        misocp_boxes,
        misocp_integer_distance,
        misocp_rotated_integer,
    ];
    builders
        .into_iter()
        .map(|b| match b() {
            Ok(p) => p,
            Err(e) => panic!("a library problem failed to build: {e}"),
        })
        .collect()
}

// =====================================================================================
// LP
// =====================================================================================

/// max 3x + 2y, x ∈ [0,3], y ≥ 0, x + y ≤ 4, x + 3y ≤ 7.
/// Vertices: (0,0)=0, (3,0)=9, (3,1)=11, (2.5,1.5)=10.5, (0,7/3)=14/3 ⇒ 11 at (3,1), unique
/// (the gradient (3,2) is a strictly positive combination of (1,0) [x ≤ 3] and (1,1) [x + y ≤ 4]).
fn lp_production() -> R {
    let mut m = Model::new("lp_production");
    let x = m.continuous("x", 0.0, 3.0)?;
    let y = m.continuous("y", 0.0, INF)?;
    m.add_constraint("cap", (x + y).leq(4.0))?;
    m.add_constraint("labour", (x + 3.0 * y).leq(7.0))?;
    m.maximize(3.0 * x + 2.0 * y)?;
    Ok(Problem::new(
        "lp_production",
        &[Tag::Lp, Tag::Maximize],
        m,
        Expect::Optimal(11.0),
    )
    .point(&[("x", 3.0), ("y", 1.0)]))
}

/// min x + 2y over free x, y with x + y ≥ 2, x − y ≤ 1, y − x ≤ 3.
/// (1,2) = 1.5·(1,1) + 0.5·(−1,1), so x + 2y ≥ 1.5·2 + 0.5·(−1) = 2.5, attained where both rows are
/// tight: (1.5, 0.5). Unique (both multipliers positive, two rows in 2-D).
fn lp_free_vars() -> R {
    let mut m = Model::new("lp_free_vars");
    let x = m.continuous("x", -INF, INF)?;
    let y = m.continuous("y", -INF, INF)?;
    m.add_constraint("sum", (x + y).geq(2.0))?;
    m.add_constraint("diff", (x - y).leq(1.0))?;
    m.add_constraint("diff2", (y - x).leq(3.0))?;
    m.minimize(x + 2.0 * y)?;
    Ok(
        Problem::new("lp_free_vars", &[Tag::Lp], m, Expect::Optimal(2.5))
            .point(&[("x", 1.5), ("y", 0.5)]),
    )
}

/// Transportation: supplies (5, 4), demands (3, 3, 3), costs [[1,4,6],[3,2,5]], x ≥ 0; the third
/// demand row is implied by the others and left out (the equality rows stay linearly independent).
/// Basis x11 = 3, x13 = 2, x22 = 3, x23 = 1 (cost 3 + 12 + 6 + 5 = 26). Duals u = (0, −1),
/// v = (1, 3, 6): reduced costs c12 − u1 − v2 = 1 > 0, c21 − u2 − v1 = 3 > 0 ⇒ optimal, unique.
fn lp_transport() -> R {
    let mut m = Model::new("lp_transport");
    let cost = [[1.0, 4.0, 6.0], [3.0, 2.0, 5.0]];
    let supply = [5.0, 4.0];
    let demand = [3.0, 3.0];
    let x = m.add_var_matrix("x", 2, 3, VarKind::Continuous, 0.0, INF)?;
    for (i, s) in supply.iter().enumerate() {
        m.add_constraint(
            format!("supply[{i}]"),
            modeling::sum(x[i].clone()).equals(*s),
        )?;
    }
    for (j, d) in demand.iter().enumerate() {
        m.add_constraint(format!("demand[{j}]"), (x[0][j] + x[1][j]).equals(*d))?;
    }
    let mut obj = LinExpr::new();
    for i in 0..2 {
        for j in 0..3 {
            obj.add_term(x[i][j], cost[i][j]);
        }
    }
    m.minimize(obj)?;
    Ok(Problem::new(
        "lp_transport",
        &[Tag::Lp, Tag::EqualityHeavy],
        m,
        Expect::Optimal(26.0),
    )
    .point(&[
        ("x[0,0]", 3.0),
        ("x[0,1]", 0.0),
        ("x[0,2]", 2.0),
        ("x[1,0]", 0.0),
        ("x[1,1]", 3.0),
        ("x[1,2]", 1.0),
    ]))
}

/// min x + y + z, z ∈ [2, 2] (fixed), x, y ≥ 0, x + z ≥ 3, y + z ≥ 5 ⇒ x = 1, y = 3: 6.
fn lp_fixed_var() -> R {
    let mut m = Model::new("lp_fixed_var");
    let x = m.continuous("x", 0.0, INF)?;
    let y = m.continuous("y", 0.0, INF)?;
    let z = m.continuous("z", 2.0, 2.0)?;
    m.add_constraint("a", (x + z).geq(3.0))?;
    m.add_constraint("b", (y + z).geq(5.0))?;
    m.minimize(x + y + z)?;
    Ok(Problem::new(
        "lp_fixed_var",
        &[Tag::Lp, Tag::Degenerate],
        m,
        Expect::Optimal(6.0),
    )
    .point(&[("x", 1.0), ("y", 3.0), ("z", 2.0)]))
}

/// x, y ≥ 0, x + y ≤ 1 ⇒ y ≤ 1 and x + 2y ≤ 2 < 3: the row x + 2y ≥ 3 cannot hold. Infeasible.
fn lp_infeasible() -> R {
    let mut m = Model::new("lp_infeasible");
    let x = m.continuous("x", 0.0, INF)?;
    let y = m.continuous("y", 0.0, INF)?;
    m.add_constraint("small", (x + y).leq(1.0))?;
    m.add_constraint("large", (x + 2.0 * y).geq(3.0))?;
    m.minimize(x + y)?;
    Ok(Problem::new(
        "lp_infeasible",
        &[Tag::Lp, Tag::Infeasible],
        m,
        Expect::Infeasible,
    ))
}

/// min −x − y, x, y ≥ 0, x − y ≤ 1, y − 2x ≤ 2: (0,0) is feasible and the ray (1,1) stays feasible
/// (the rows change by 0 and −1 per unit) while the objective drops by 2 per unit. Unbounded.
fn lp_unbounded() -> R {
    let mut m = Model::new("lp_unbounded");
    let x = m.continuous("x", 0.0, INF)?;
    let y = m.continuous("y", 0.0, INF)?;
    m.add_constraint("a", (x - y).leq(1.0))?;
    m.add_constraint("b", (y - 2.0 * x).leq(2.0))?;
    m.minimize(-x - y)?;
    // Witness for the library check: a feasible point far along the ray.
    Ok(Problem::new(
        "lp_unbounded",
        &[Tag::Lp, Tag::Unbounded],
        m,
        Expect::Unbounded,
    )
    .point(&[("x", 1e7), ("y", 1e7)])
    .only_unique(&[]))
}

/// max x + y, x ∈ [0,6], y ≥ 0, 1 ≤ x − y ≤ 2 (a range row), x + 2y ≤ 8.
/// Vertices on x + 2y = 8: with x − y = 2 → (4,2), value 6; with x − y = 1 → (10/3, 7/3), 17/3.
/// (1,1) = ⅓(1,−1) + ⅔(1,2), both multipliers positive ⇒ 6 at (4,2), unique.
fn lp_ranged_max() -> R {
    let mut m = Model::new("lp_ranged_max");
    let x = m.continuous("x", 0.0, 6.0)?;
    let y = m.continuous("y", 0.0, INF)?;
    m.add_constraint("band", (x - y).in_range(1.0, 2.0))?;
    m.add_constraint("cap", (x + 2.0 * y).leq(8.0))?;
    m.maximize(x + y)?;
    Ok(Problem::new(
        "lp_ranged_max",
        &[Tag::Lp, Tag::Maximize],
        m,
        Expect::Optimal(6.0),
    )
    .point(&[("x", 4.0), ("y", 2.0)]))
}

// =====================================================================================
// QP
// =====================================================================================

/// min (x−1)² + (y−2)², x + y ≤ 2, x, y ≥ 0: projection of (1,2) onto x + y ≤ 2 is
/// (1,2) − ½(1,1) = (0.5, 1.5), objective 0.25 + 0.25 = 0.5.
fn qp_projection() -> R {
    let mut m = Model::new("qp_projection");
    let x = m.continuous("x", 0.0, INF)?;
    let y = m.continuous("y", 0.0, INF)?;
    m.add_constraint("half", (x + y).leq(2.0))?;
    m.minimize(square(x - 1.0) + square(y - 2.0))?;
    Ok(
        Problem::new("qp_projection", &[Tag::Qp], m, Expect::Optimal(0.5))
            .point(&[("x", 0.5), ("y", 1.5)]),
    )
}

/// min x² + 2y² + 3z², x + y + z = 6 (free variables). Lagrange: 2x = 4y = 6z = λ ⇒
/// λ(½ + ¼ + ⅙) = 6 ⇒ λ = 72/11, x = 36/11, y = 18/11, z = 12/11; objective
/// (1296 + 648 + 432)/121 = 216/11.
fn qp_equality() -> R {
    let mut m = Model::new("qp_equality");
    let x = m.continuous("x", -INF, INF)?;
    let y = m.continuous("y", -INF, INF)?;
    let z = m.continuous("z", -INF, INF)?;
    m.add_constraint("sum", (x + y + z).equals(6.0))?;
    m.minimize(square(x) + 2.0 * square(y) + 3.0 * square(z))?;
    Ok(Problem::new(
        "qp_equality",
        &[Tag::Qp, Tag::EqualityHeavy],
        m,
        Expect::Optimal(216.0 / 11.0),
    )
    .point(&[("x", 36.0 / 11.0), ("y", 18.0 / 11.0), ("z", 12.0 / 11.0)]))
}

/// max 4x + 6y − x² − y² − xy, x + y ≤ 3, x, y ≥ 0 (concave: Hessian −[[2,1],[1,2]]).
/// The free maximiser (2/3, 8/3) has x + y = 10/3 > 3, so the row is tight: with y = 3 − x the
/// objective is 9 + x − x², maximal at x = ½ ⇒ 9.25 at (0.5, 2.5); KKT multiplier
/// ∇f = (0.5, 0.5) = 0.5·(1,1) ≥ 0.
fn qp_concave_max() -> R {
    let mut m = Model::new("qp_concave_max");
    let x = m.continuous("x", 0.0, INF)?;
    let y = m.continuous("y", 0.0, INF)?;
    m.add_constraint("cap", (x + y).leq(3.0))?;
    m.maximize(4.0 * x + 6.0 * y - square(x) - square(y) - x * y)?;
    Ok(Problem::new(
        "qp_concave_max",
        &[Tag::Qp, Tag::Maximize],
        m,
        Expect::Optimal(9.25),
    )
    .point(&[("x", 0.5), ("y", 2.5)]))
}

/// min (x−3)² + (y−z)², z ∈ [1,1] fixed, x ∈ [0,2], y ∈ [0,5] ⇒ x = 2, y = z = 1: objective 1.
fn qp_fixed_var() -> R {
    let mut m = Model::new("qp_fixed_var");
    let x = m.continuous("x", 0.0, 2.0)?;
    let y = m.continuous("y", 0.0, 5.0)?;
    let z = m.continuous("z", 1.0, 1.0)?;
    m.minimize(square(x - 3.0) + square(y - z))?;
    Ok(Problem::new(
        "qp_fixed_var",
        &[Tag::Qp, Tag::Degenerate],
        m,
        Expect::Optimal(1.0),
    )
    .point(&[("x", 2.0), ("y", 1.0), ("z", 1.0)]))
}

// =====================================================================================
// MILP
// =====================================================================================

/// max 5a + 4b + 4c + 7d, 2a + 3b + c + 4d ≤ 6, binaries. Enumeration of the 16 subsets: the
/// feasible ones of weight ≤ 6 are {}, a, b, c, d, ab 9, ac 9, ad 12, bc 8, cd 11, abc 13 ⇒ 13 at
/// a = b = c = 1, d = 0, unique.
fn milp_knapsack() -> R {
    let mut m = Model::new("milp_knapsack");
    let a = m.binary("a")?;
    let b = m.binary("b")?;
    let c = m.binary("c")?;
    let d = m.binary("d")?;
    m.add_constraint("weight", (2.0 * a + 3.0 * b + c + 4.0 * d).leq(6.0))?;
    m.maximize(5.0 * a + 4.0 * b + 4.0 * c + 7.0 * d)?;
    Ok(Problem::new(
        "milp_knapsack",
        &[Tag::Milp, Tag::Maximize],
        m,
        Expect::Optimal(13.0),
    )
    .point(&[("a", 1.0), ("b", 1.0), ("c", 1.0), ("d", 0.0)]))
}

/// max 5x + 4y, x, y ∈ {0..10}, 6x + 4y ≤ 24, x + 2y ≤ 6. LP relaxation: (3, 1.5) = 21.
/// Integers: 5x + 4y = 21 needs (1,4) (x + 2y = 9 > 6) ✗; 20 at (4,0) (also (0,5) ✗) ⇒ 20, unique.
fn milp_general_integer() -> R {
    let mut m = Model::new("milp_general_integer");
    let x = m.integer("x", 0.0, 10.0)?;
    let y = m.integer("y", 0.0, 10.0)?;
    m.add_constraint("r1", (6.0 * x + 4.0 * y).leq(24.0))?;
    m.add_constraint("r2", (x + 2.0 * y).leq(6.0))?;
    m.maximize(5.0 * x + 4.0 * y)?;
    Ok(Problem::new(
        "milp_general_integer",
        &[Tag::Milp, Tag::GeneralInteger, Tag::Maximize],
        m,
        Expect::Optimal(20.0),
    )
    .point(&[("x", 4.0), ("y", 0.0)]))
}

/// x, y ∈ {0..5}, 2x + 2y = 3: the left side is even, so no integer point; the LP relaxation is
/// feasible (x + y = 1.5). Infeasible.
fn milp_infeasible_parity() -> R {
    let mut m = Model::new("milp_infeasible_parity");
    let x = m.integer("x", 0.0, 5.0)?;
    let y = m.integer("y", 0.0, 5.0)?;
    m.add_constraint("odd", (2.0 * x + 2.0 * y).equals(3.0))?;
    m.minimize(x + y)?;
    Ok(Problem::new(
        "milp_infeasible_parity",
        &[Tag::Milp, Tag::GeneralInteger, Tag::Infeasible],
        m,
        Expect::Infeasible,
    ))
}

/// Binaries a, b, c: a + c ≤ 0.5 forces a = c = 0, then b ≥ 1.5 is impossible. The relaxation is
/// feasible (a = 0.5, b = 1, c = 0). Infeasible.
fn milp_infeasible_binaries() -> R {
    let mut m = Model::new("milp_infeasible_binaries");
    let a = m.binary("a")?;
    let b = m.binary("b")?;
    let c = m.binary("c")?;
    m.add_constraint("both", (a + b).geq(1.5))?;
    m.add_constraint("neither", (a + c).leq(0.5))?;
    m.maximize(a + b + c)?;
    Ok(Problem::new(
        "milp_infeasible_binaries",
        &[Tag::Milp, Tag::Infeasible, Tag::Maximize],
        m,
        Expect::Infeasible,
    ))
}

/// x1..x4 ∈ {0..10}: x1 + x2 + x3 + x4 = 10, x1 − x2 = 1, x3 − 2x4 = 0; min 3x1 + 2x2 + x3 + 8x4.
/// With x2 = k, x4 = j: 2k + 3j = 9 ⇒ (k,j) ∈ {(0,3), (3,1)}; cost 5k + 10j + 3 ⇒ 33 and 28.
/// Optimum 28 at (4, 3, 2, 1); the LP relaxation (k = 4.5, j = 0: 25.5) is fractional.
fn milp_equality_heavy() -> R {
    let mut m = Model::new("milp_equality_heavy");
    let x = m.add_var_vec("x", 4, VarKind::Integer, 0.0, 10.0)?;
    m.add_constraint("total", modeling::sum(x.clone()).equals(10.0))?;
    m.add_constraint("pair", (x[0] - x[1]).equals(1.0))?;
    m.add_constraint("double", (x[2] - 2.0 * x[3]).equals(0.0))?;
    m.minimize(3.0 * x[0] + 2.0 * x[1] + x[2] + 8.0 * x[3])?;
    Ok(Problem::new(
        "milp_equality_heavy",
        &[Tag::Milp, Tag::GeneralInteger, Tag::EqualityHeavy],
        m,
        Expect::Optimal(28.0),
    )
    .point(&[("x[0]", 4.0), ("x[1]", 3.0), ("x[2]", 2.0), ("x[3]", 1.0)]))
}

/// Integer y ∈ [3,3] and continuous u ∈ [0.5,0.5] fixed by their bounds, integer x ∈ [0,10]:
/// min 2x − y + u, x + y + u ≥ 8.2 ⇒ x ≥ 4.7 ⇒ x = 5: 10 − 3 + 0.5 = 7.5.
fn milp_fixed_vars() -> R {
    let mut m = Model::new("milp_fixed_vars");
    let x = m.integer("x", 0.0, 10.0)?;
    let y = m.integer("y", 3.0, 3.0)?;
    let u = m.continuous("u", 0.5, 0.5)?;
    m.add_constraint("cover", (x + y + u).geq(8.2))?;
    m.minimize(2.0 * x - y + u)?;
    Ok(Problem::new(
        "milp_fixed_vars",
        &[Tag::Milp, Tag::GeneralInteger, Tag::Degenerate],
        m,
        Expect::Optimal(7.5),
    )
    .point(&[("x", 5.0), ("y", 3.0), ("u", 0.5)]))
}

/// Binaries a, b, c; w_ab = a·b, w_bc = b·c; max 2a + 3b + c − 4w_ab + 5w_bc, a + b + c ≤ 2.
/// Enumeration: 000:0, 100:2, 010:3, 001:1, 110:1, 101:3, 011:9, 111 infeasible ⇒ 9 at (0,1,1).
fn milp_product_binary() -> R {
    let mut m = Model::new("milp_product_binary");
    let a = m.binary("a")?;
    let b = m.binary("b")?;
    let c = m.binary("c")?;
    let wab = m.add_product("w_ab", a, b)?;
    let wbc = m.add_product("w_bc", b, c)?;
    m.add_constraint("two", (a + b + c).leq(2.0))?;
    m.maximize(2.0 * a + 3.0 * b + c - 4.0 * wab + 5.0 * wbc)?;
    Ok(Problem::new(
        "milp_product_binary",
        &[Tag::Milp, Tag::Product, Tag::Maximize],
        m,
        Expect::Optimal(9.0),
    )
    .point(&[
        ("a", 0.0),
        ("b", 1.0),
        ("c", 1.0),
        ("w_ab", 0.0),
        ("w_bc", 1.0),
    ]))
}

/// x ∈ [−2, 5], z binary, w = z·x (McCormick, exact for binary z, with a negative lower bound);
/// min x + 2z − 2w. z = 0: w = 0, min x = −2. z = 1: w = x, 2 − x ⇒ x = 5: −3. Optimum −3.
fn milp_product_continuous() -> R {
    let mut m = Model::new("milp_product_continuous");
    let x = m.continuous("x", -2.0, 5.0)?;
    let z = m.binary("z")?;
    let w = m.add_product("w", z, x)?;
    m.minimize(x + 2.0 * z - 2.0 * w)?;
    Ok(Problem::new(
        "milp_product_continuous",
        &[Tag::Milp, Tag::Product],
        m,
        Expect::Optimal(-3.0),
    )
    .point(&[("x", 5.0), ("z", 1.0), ("w", 5.0)]))
}

/// x ∈ [0,10], z binary, z = 1 ⇒ x ≤ 2; max x + 9z. z = 0: 10; z = 1: 2 + 9 = 11 ⇒ 11 at (2, 1).
fn milp_implication_on_one() -> R {
    let mut m = Model::new("milp_implication_on_one");
    let x = m.continuous("x", 0.0, 10.0)?;
    let z = m.binary("z")?;
    m.add_implication("cap", z, Activation::OnOne, LinExpr::from(x).leq(2.0))?;
    m.maximize(x + 9.0 * z)?;
    Ok(Problem::new(
        "milp_implication_on_one",
        &[Tag::Milp, Tag::Implication, Tag::Maximize],
        m,
        Expect::Optimal(11.0),
    )
    .point(&[("x", 2.0), ("z", 1.0)]))
}

/// x ∈ [0,10], z binary, z = 0 ⇒ x ≤ 4; min 7z − x. z = 0: −4; z = 1: 7 − 10 = −3 ⇒ −4 at (4, 0),
/// with the implication active at the optimum.
fn milp_implication_on_zero() -> R {
    let mut m = Model::new("milp_implication_on_zero");
    let x = m.continuous("x", 0.0, 10.0)?;
    let z = m.binary("z")?;
    m.add_implication("cap", z, Activation::OnZero, LinExpr::from(x).leq(4.0))?;
    m.minimize(7.0 * z - x)?;
    Ok(Problem::new(
        "milp_implication_on_zero",
        &[Tag::Milp, Tag::Implication],
        m,
        Expect::Optimal(-4.0),
    )
    .point(&[("x", 4.0), ("z", 0.0)]))
}

/// x, y ∈ [0,5], z binary, x + y ≤ 8, z = 1 ⇒ x − y = 1 (an equality implication); max 3x + y + 2z.
/// z = 0: (5,3) = 18. z = 1: y = x − 1, 2x − 1 ≤ 8 ⇒ x = 4.5: 4·4.5 − 1 + 2 = 19 ⇒ 19 at (4.5, 3.5, 1).
fn milp_implication_equality() -> R {
    let mut m = Model::new("milp_implication_equality");
    let x = m.continuous("x", 0.0, 5.0)?;
    let y = m.continuous("y", 0.0, 5.0)?;
    let z = m.binary("z")?;
    m.add_constraint("cap", (x + y).leq(8.0))?;
    m.add_implication("tie", z, Activation::OnOne, (x - y).equals(1.0))?;
    m.maximize(3.0 * x + y + 2.0 * z)?;
    Ok(Problem::new(
        "milp_implication_equality",
        &[Tag::Milp, Tag::Implication, Tag::Maximize],
        m,
        Expect::Optimal(19.0),
    )
    .point(&[("x", 4.5), ("y", 3.5), ("z", 1.0)]))
}

/// The non-convex piecewise-linear f with breakpoints (0,0), (1,2), (2,1), (4,4):
/// y = 2x on [0,1], y = 3 − x on [1,2], y = 1.5x − 2 on [2,4].
fn zigzag() -> [Segment; 3] {
    [
        Segment::new(0.0, 1.0, 2.0, 0.0),
        Segment::new(1.0, 2.0, -1.0, 3.0),
        Segment::new(2.0, 4.0, 1.5, -2.0),
    ]
}

/// max 0.75x − y on the graph of [`zigzag`] (x, y free: the selection implies their domain).
/// A linear objective peaks at a breakpoint: 0, −1.25, 0.5, −1 ⇒ 0.5 at (2, 1). At x = 2 both
/// segment 1 and segment 2 contain the point, so only x and y are unique.
fn segment_milp(name: &'static str, f: SegmentFormulation) -> R {
    let mut m = Model::new(name);
    let x = m.continuous("x", -INF, INF)?;
    let y = m.continuous("y", -INF, INF)?;
    m.add_segment_selection("f", x, y, &zigzag(), f)?;
    m.maximize(0.75 * x - y)?;
    let mut point = vec![
        ("x", 2.0),
        ("y", 1.0),
        ("f.s[0]", 0.0),
        ("f.s[1]", 1.0),
        ("f.s[2]", 0.0),
    ];
    if f == SegmentFormulation::ConvexCombination {
        point.extend([
            ("f.w[0]", 0.0),
            ("f.w[1]", 0.0),
            ("f.w[2]", 1.0),
            ("f.w[3]", 0.0),
        ]);
    }
    Ok(Problem::new(
        name,
        &[Tag::Milp, Tag::Segment, Tag::Maximize],
        m,
        Expect::Optimal(0.5),
    )
    .point(&point)
    .only_unique(&["x", "y"]))
}

/// [`segment_milp`] with the big-M formulation.
fn milp_segment_bigm() -> R {
    segment_milp("milp_segment_bigm", SegmentFormulation::BigM)
}

/// [`segment_milp`] with the convex-combination (SOS2) formulation: same optimum.
fn milp_segment_convex() -> R {
    segment_milp("milp_segment_convex", SegmentFormulation::ConvexCombination)
}

// =====================================================================================
// MIQP
// =====================================================================================

/// x, y ∈ {0..5}, x + y ≤ 3.5; min (x − 2.6)² + (y − 1.3)². Integer points with x + y ≤ 3:
/// (3,0) 1.85, (2,1) 0.45, (1,2) 3.05, (2,0) 2.05, (1,1) 2.65, … ⇒ 0.45 at (2,1).
fn miqp_integer_rounding() -> R {
    let mut m = Model::new("miqp_integer_rounding");
    let x = m.integer("x", 0.0, 5.0)?;
    let y = m.integer("y", 0.0, 5.0)?;
    m.add_constraint("cap", (x + y).leq(3.5))?;
    m.minimize(square(x - 2.6) + square(y - 1.3))?;
    Ok(Problem::new(
        "miqp_integer_rounding",
        &[Tag::Miqp, Tag::GeneralInteger],
        m,
        Expect::Optimal(0.45),
    )
    .point(&[("x", 2.0), ("y", 1.0)]))
}

/// x1, x2 ∈ [0,3], z1, z2 binary, x_i ≤ 3z_i, x1 + x2 ≥ 2.5;
/// min (x1 − 2)² + (x2 − 0.5)² + z1 + z2.
/// z = (1,0): x1 = 2.5, 0.25 + 0.25 + 1 = 1.5; z = (1,1): (2, 0.5) feasible, 0 + 2 = 2;
/// z = (0,1): x2 = 2.5, 4 + 4 + 1 = 9; z = (0,0) infeasible ⇒ 1.5 at x = (2.5, 0), z = (1, 0).
fn miqp_facility() -> R {
    let mut m = Model::new("miqp_facility");
    let x1 = m.continuous("x1", 0.0, 3.0)?;
    let x2 = m.continuous("x2", 0.0, 3.0)?;
    let z1 = m.binary("z1")?;
    let z2 = m.binary("z2")?;
    m.add_constraint("open1", (x1 - 3.0 * z1).leq(0.0))?;
    m.add_constraint("open2", (x2 - 3.0 * z2).leq(0.0))?;
    m.add_constraint("demand", (x1 + x2).geq(2.5))?;
    m.minimize(square(x1 - 2.0) + square(x2 - 0.5) + z1 + z2)?;
    Ok(
        Problem::new("miqp_facility", &[Tag::Miqp], m, Expect::Optimal(1.5)).point(&[
            ("x1", 2.5),
            ("x2", 0.0),
            ("z1", 1.0),
            ("z2", 0.0),
        ]),
    )
}

/// Footstep-like: p = (px, py) ∈ [−1,4] × [−1,5] must lie in one of three rectangles
/// R1 = [0,1]², R2 = [2,3] × [0,2], R3 = [0,3] × [3,4], chosen by binaries (Σ z = 1,
/// z_k ⇒ p ∈ R_k as two range implications); min ‖p − (1.8, 2.5)‖².
/// Squared distances: R1 via (1,1): 0.64 + 2.25 = 2.89; R2 via (2,2): 0.04 + 0.25 = 0.29;
/// R3 via (1.8,3): 0.25 ⇒ 0.25 at p = (1.8, 3), z = (0,0,1).
fn miqp_regions() -> R {
    let mut m = Model::new("miqp_regions");
    let px = m.continuous("px", -1.0, 4.0)?;
    let py = m.continuous("py", -1.0, 5.0)?;
    let rects = [
        (0.0, 1.0, 0.0, 1.0),
        (2.0, 3.0, 0.0, 2.0),
        (0.0, 3.0, 3.0, 4.0),
    ];
    let z = m.binary_vec("z", 3)?;
    m.add_constraint("one", modeling::sum(z.clone()).equals(1.0))?;
    for (k, &(x0, x1, y0, y1)) in rects.iter().enumerate() {
        m.add_implication(
            format!("in[{k}].x"),
            z[k],
            Activation::OnOne,
            LinExpr::from(px).in_range(x0, x1),
        )?;
        m.add_implication(
            format!("in[{k}].y"),
            z[k],
            Activation::OnOne,
            LinExpr::from(py).in_range(y0, y1),
        )?;
    }
    m.minimize(square(px - 1.8) + square(py - 2.5))?;
    Ok(Problem::new(
        "miqp_regions",
        &[Tag::Miqp, Tag::Implication],
        m,
        Expect::Optimal(0.25),
    )
    .point(&[
        ("px", 1.8),
        ("py", 3.0),
        ("z[0]", 0.0),
        ("z[1]", 0.0),
        ("z[2]", 1.0),
    ]))
}

/// a, b binary, x ∈ [0,4]: max 3a + 2b − (x − 1)² − (x − 2a − b)² (concave).
/// For c = 2a + b the inner maximum over x is at x = (1 + c)/2 with value −(1 − c)²/2:
/// (0,0) −0.5, (1,0) 2.5, (0,1) 2, (1,1) 5 − 2 = 3 ⇒ 3 at a = b = 1, x = 2.
fn miqp_concave_max() -> R {
    let mut m = Model::new("miqp_concave_max");
    let a = m.binary("a")?;
    let b = m.binary("b")?;
    let x = m.continuous("x", 0.0, 4.0)?;
    m.maximize(3.0 * a + 2.0 * b - square(x - 1.0) - square(x - 2.0 * a - b))?;
    Ok(Problem::new(
        "miqp_concave_max",
        &[Tag::Miqp, Tag::Maximize],
        m,
        Expect::Optimal(3.0),
    )
    .point(&[("a", 1.0), ("b", 1.0), ("x", 2.0)]))
}

/// min (x − 1.6)² + (y − 2.2)² on the graph of [`zigzag`]: the squared distance from (1.6, 2.2)
/// to segment 0 is 0.4 (its end (1,2)), to segment 1 is 0.32 at (1.2, 1.8) (interior: the
/// parameter along (1,−1) from (1,2) is (0.6 − 0.2)/2 = 0.2), to segment 2 is 3.6²/13 ≈ 0.997
/// ⇒ 0.32 at (1.2, 1.8), segment 1 (weights 0.8 on b₁ = 1 and 0.2 on b₂ = 2).
fn segment_miqp(name: &'static str, f: SegmentFormulation) -> R {
    let mut m = Model::new(name);
    let x = m.continuous("x", -INF, INF)?;
    let y = m.continuous("y", -INF, INF)?;
    m.add_segment_selection("f", x, y, &zigzag(), f)?;
    m.minimize(square(x - 1.6) + square(y - 2.2))?;
    let mut point = vec![
        ("x", 1.2),
        ("y", 1.8),
        ("f.s[0]", 0.0),
        ("f.s[1]", 1.0),
        ("f.s[2]", 0.0),
    ];
    if f == SegmentFormulation::ConvexCombination {
        point.extend([
            ("f.w[0]", 0.0),
            ("f.w[1]", 0.8),
            ("f.w[2]", 0.2),
            ("f.w[3]", 0.0),
        ]);
    }
    Ok(Problem::new(name, &[Tag::Miqp, Tag::Segment], m, Expect::Optimal(0.32)).point(&point))
}

/// [`segment_miqp`] with the big-M formulation.
fn miqp_segment_bigm() -> R {
    segment_miqp("miqp_segment_bigm", SegmentFormulation::BigM)
}

/// [`segment_miqp`] with the convex-combination formulation: same optimum.
fn miqp_segment_convex() -> R {
    segment_miqp("miqp_segment_convex", SegmentFormulation::ConvexCombination)
}

// =====================================================================================
// SOCP
// =====================================================================================

/// min t, ‖(x − 1, y − 2)‖ ≤ t, x + y ≥ 5 (free variables): the distance from (1,2) to the half
/// plane is (5 − 3)/√2 = √2, at the foot (2, 3).
fn socp_distance() -> R {
    let mut m = Model::new("socp_distance");
    let x = m.continuous("x", -INF, INF)?;
    let y = m.continuous("y", -INF, INF)?;
    let t = m.continuous("t", -INF, INF)?;
    m.add_soc("dist", t, vec![x - 1.0, y - 2.0])?;
    m.add_constraint("half", (x + y).geq(5.0))?;
    m.minimize(t)?;
    let r2 = std::f64::consts::SQRT_2;
    Ok(
        Problem::new("socp_distance", &[Tag::Socp], m, Expect::Optimal(r2)).point(&[
            ("x", 2.0),
            ("y", 3.0),
            ("t", r2),
        ]),
    )
}

/// min t + (y − 1)², ‖(x1 − 3, x2 − 4)‖ ≤ t, x1 + x2 + y ≤ 5 (a cone and a quadratic objective).
/// With s = x1 + x2 ≤ 5 − y the distance from (3,4) to {x1 + x2 = s} is (7 − s)/√2. The free
/// optimum (s = 7, y = 1) violates the row, so s = 5 − y and we minimise (2 + y)/√2 + (y − 1)²:
/// y = 1 − 1/(2√2), objective 3/√2 − 1/8 ≈ 1.99632; x = (3,4) − ((7 − s)/2)(1,1), t = (7 − s)/√2.
fn socp_with_quadratic() -> R {
    let mut m = Model::new("socp_with_quadratic");
    let x1 = m.continuous("x1", -INF, INF)?;
    let x2 = m.continuous("x2", -INF, INF)?;
    let y = m.continuous("y", -INF, INF)?;
    let t = m.continuous("t", -INF, INF)?;
    m.add_soc("dist", t, vec![x1 - 3.0, x2 - 4.0])?;
    m.add_constraint("budget", (x1 + x2 + y).leq(5.0))?;
    m.minimize(t + square(y - 1.0))?;
    let r2 = std::f64::consts::SQRT_2;
    let yv = 1.0 - 1.0 / (2.0 * r2);
    let s = 5.0 - yv;
    let d = (7.0 - s) / 2.0;
    Ok(Problem::new(
        "socp_with_quadratic",
        &[Tag::Socp],
        m,
        Expect::Optimal(3.0 / r2 - 0.125),
    )
    .point(&[
        ("x1", 3.0 - d),
        ("x2", 4.0 - d),
        ("y", yv),
        ("t", (7.0 - s) / r2),
    ]))
}

/// min u + 2v, 2uv ≥ x² (rotated cone), x ≥ 2: uv ≥ 2 and by AM–GM u + 2v ≥ 2√(2uv) = 4, with
/// equality at u = 2v ⇒ v = 1, u = 2, x = 2.
fn socp_rotated() -> R {
    let mut m = Model::new("socp_rotated");
    let u = m.continuous("u", 0.0, INF)?;
    let v = m.continuous("v", 0.0, INF)?;
    let x = m.continuous("x", -INF, INF)?;
    m.add_cone("rsoc", Cone::rotated_soc(u, v, vec![LinExpr::from(x)]))?;
    m.add_constraint("floor", LinExpr::from(x).geq(2.0))?;
    m.minimize(u + 2.0 * v)?;
    Ok(Problem::new(
        "socp_rotated",
        &[Tag::Socp, Tag::RotatedSoc],
        m,
        Expect::Optimal(4.0),
    )
    .point(&[("u", 2.0), ("v", 1.0), ("x", 2.0)]))
}

/// max x + y, ‖(x, y)‖ ≤ 1 (a cone with a constant bound) ⇒ √2 at (1/√2, 1/√2).
fn socp_max_disk() -> R {
    let mut m = Model::new("socp_max_disk");
    let x = m.continuous("x", -INF, INF)?;
    let y = m.continuous("y", -INF, INF)?;
    m.add_soc("disk", 1.0, vec![LinExpr::from(x), LinExpr::from(y)])?;
    m.maximize(x + y)?;
    let h = std::f64::consts::FRAC_1_SQRT_2;
    Ok(Problem::new(
        "socp_max_disk",
        &[Tag::Socp, Tag::Maximize],
        m,
        Expect::Optimal(std::f64::consts::SQRT_2),
    )
    .point(&[("x", h), ("y", h)]))
}

// =====================================================================================
// MISOCP
// =====================================================================================

/// p ∈ [−1,5]², binaries zA + zB = 1, zA ⇒ p ∈ A = [0,1]², zB ⇒ p ∈ B = [3,4] × [0,1];
/// min t + 0.3 zB with ‖p − (2.2, 2)‖ ≤ t. A via (1,1): √(1.44 + 1) = √2.44 ≈ 1.56205;
/// B via (3,1): √(0.64 + 1) + 0.3 ≈ 1.58062 ⇒ √2.44 at p = (1,1), zA = 1.
fn misocp_boxes() -> R {
    let mut m = Model::new("misocp_boxes");
    let px = m.continuous("px", -1.0, 5.0)?;
    let py = m.continuous("py", -1.0, 5.0)?;
    let t = m.continuous("t", 0.0, INF)?;
    let za = m.binary("zA")?;
    let zb = m.binary("zB")?;
    m.add_constraint("one", (za + zb).equals(1.0))?;
    for (name, z, (x0, x1, y0, y1)) in [
        ("A", za, (0.0, 1.0, 0.0, 1.0)),
        ("B", zb, (3.0, 4.0, 0.0, 1.0)),
    ] {
        m.add_implication(
            format!("in{name}.x"),
            z,
            Activation::OnOne,
            LinExpr::from(px).in_range(x0, x1),
        )?;
        m.add_implication(
            format!("in{name}.y"),
            z,
            Activation::OnOne,
            LinExpr::from(py).in_range(y0, y1),
        )?;
    }
    m.add_soc("dist", t, vec![px - 2.2, py - 2.0])?;
    m.minimize(t + 0.3 * zb)?;
    let v = 2.44f64.sqrt();
    Ok(Problem::new(
        "misocp_boxes",
        &[Tag::Misocp, Tag::Implication],
        m,
        Expect::Optimal(v),
    )
    .point(&[("px", 1.0), ("py", 1.0), ("t", v), ("zA", 1.0), ("zB", 0.0)]))
}

/// n ∈ {0..5}, min t, ‖(n − 2.4, 1.5)‖ ≤ t: n = 2 gives √(0.16 + 2.25) = √2.41 ≈ 1.55242,
/// n = 3 gives √2.61 ⇒ √2.41 at n = 2.
fn misocp_integer_distance() -> R {
    let mut m = Model::new("misocp_integer_distance");
    let n = m.integer("n", 0.0, 5.0)?;
    let t = m.continuous("t", 0.0, INF)?;
    m.add_soc("dist", t, vec![n - 2.4, LinExpr::constant(1.5)])?;
    m.minimize(t)?;
    let v = 2.41f64.sqrt();
    Ok(Problem::new(
        "misocp_integer_distance",
        &[Tag::Misocp, Tag::GeneralInteger],
        m,
        Expect::Optimal(v),
    )
    .point(&[("n", 2.0), ("t", v)]))
}

/// n ∈ {0..5}, n ≥ 2.5 ⇒ n ≥ 3; 2uv ≥ n² (rotated cone), min u + v. u + v ≥ 2√(uv) ≥ 2√(n²/2)
/// = √2·n, increasing in n ⇒ n = 3, u = v = 3/√2, objective 3√2 ≈ 4.24264.
fn misocp_rotated_integer() -> R {
    let mut m = Model::new("misocp_rotated_integer");
    let n = m.integer("n", 0.0, 5.0)?;
    let u = m.continuous("u", 0.0, INF)?;
    let v = m.continuous("v", 0.0, INF)?;
    m.add_constraint("floor", LinExpr::from(n).geq(2.5))?;
    m.add_cone("rsoc", Cone::rotated_soc(u, v, vec![LinExpr::from(n)]))?;
    m.minimize(u + v)?;
    let h = 3.0 / std::f64::consts::SQRT_2;
    Ok(Problem::new(
        "misocp_rotated_integer",
        &[Tag::Misocp, Tag::GeneralInteger, Tag::RotatedSoc],
        m,
        Expect::Optimal(3.0 * std::f64::consts::SQRT_2),
    )
    .point(&[("n", 3.0), ("u", h), ("v", h)]))
}

//! Property test of the cone computation against a brute-force enumeration (issue 10).
//!
//! 1 200 seeded random stances in six categories — generic, near-collinear (all feet within a few
//! millimetres to centimetres of one line), clustered (feet within millimetres), mixed heights,
//! tilted normals, and all of these together far from the origin — with 2 to 6 contacts. For each
//! stance the cone ([`WrenchCone::from_contacts`]) must have the rank, the equality subspace, the
//! facets (as unit hyperplanes, set equality) and the margins of a brute-force enumeration that
//! shares no code with the double description: every `(d − 1)`-subset of unit rays that spans a
//! hyperplane of the span with all rays on one side gives a facet. The exact route is
//! cross-checked against the same enumeration on every tenth stance.

use nalgebra::{DMatrix, Matrix5, Matrix6, Vector3, Vector6};

use super::cone::{Route, WrenchCone};
use super::linalg::svd;
use super::margin::MarginParams;
use super::rays::Contact;
use super::test_support::Lcg;

/// Agreement required of facets and equality projectors (unit vectors).
const TOL: f64 = 1e-9;

/// The brute-force H-representation: rank, orthonormal equality basis (rows) and unit facets.
struct Brute {
    rank: usize,
    null: DMatrix<f64>,
    facets: Vec<Vector6<f64>>,
}

/// `W = S M` of the working frame: moments about `o`, divided by `l` (an exact linear change of
/// coordinates, written out here independently of the cone code).
fn frame(o: &Vector3<f64>, l: f64) -> Matrix6<f64> {
    let mut w = Matrix6::identity();
    w.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(-o.cross_matrix() / l));
    for k in 3..6 {
        w[(k, k)] = 1.0 / l;
    }
    w
}

/// In the working frame `y = W ρ / ‖W ρ‖` about the centroid `o` (scale `l`): every
/// `(d − 1)`-subset of rays whose normal (cofactor vector of the subset and the null-space
/// basis) is not degenerate (its norm > 1e-12, the columns being unit vectors) defines a
/// hyperplane; it is a facet if every ray lies on one side (within 1e-10). Facets are identified
/// by their tight sets; of the subsets giving one facet, the best-conditioned one gives the
/// normal. Facets and equality rows are mapped back to the world frame (`a ↦ Wᵀa`, `N ↦ N W`).
fn brute_force(rays: &[Vector6<f64>], o: &Vector3<f64>, l: f64) -> Brute {
    let w = frame(o, l);
    let unit: Vec<Vector6<f64>> = rays.iter().map(|r| (w * r).normalize()).collect();
    let n = unit.len();
    let m = DMatrix::from_fn(6, n.max(6), |r, c| if c < n { unit[c][r] } else { 0.0 });
    let s = svd(&m).unwrap();
    let d = s.rank(1e-9);
    let null: Vec<Vector6<f64>> = (d..6)
        .map(|c| Vector6::from_iterator(s.u.column(c).iter().copied()))
        .collect();
    let wd = DMatrix::from_column_slice(6, 6, w.as_slice());
    let null_world = DMatrix::from_fn(6 - d, 6, |r, c| null[r].dot(&wd.column(c)));
    let null_world = if d < 6 {
        svd(&null_world.transpose())
            .unwrap()
            .u
            .columns(0, 6 - d)
            .transpose()
    } else {
        DMatrix::zeros(0, 6)
    };
    let mut found: Vec<(Vec<usize>, f64, Vector6<f64>)> = Vec::new();
    if d < 2 || d - 1 > n {
        return Brute {
            rank: d,
            null: null_world,
            facets: Vec::new(),
        };
    }
    let k = d - 1;
    let mut subset: Vec<usize> = (0..k).collect();
    loop {
        let cols: Vec<Vector6<f64>> = subset
            .iter()
            .map(|&j| unit[j])
            .chain(null.iter().copied())
            .collect();
        // Cofactor normal: a_i = (−1)^i det(columns without row i); a ⟂ every column.
        let mut a = Vector6::zeros();
        for i in 0..6 {
            let minor = Matrix5::from_fn(|r, c| cols[c][if r < i { r } else { r + 1 }]);
            a[i] = if i % 2 == 0 {
                minor.determinant()
            } else {
                -minor.determinant()
            };
        }
        let cond = a.norm();
        if cond > 1e-12 {
            a /= cond;
            let vals: Vec<f64> = unit.iter().map(|r| a.dot(r)).collect();
            let max = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let min = vals.iter().copied().fold(f64::INFINITY, f64::min);
            let sign = if max <= 1e-10 {
                Some(1.0)
            } else if min >= -1e-10 {
                Some(-1.0)
            } else {
                None
            };
            if let Some(sign) = sign {
                a *= sign;
                let tight: Vec<usize> = (0..n).filter(|&j| vals[j].abs() <= 1e-8).collect();
                match found.iter_mut().find(|f| f.0 == tight) {
                    Some(f) if f.1 < cond => *f = (tight, cond, a),
                    Some(_) => {}
                    None => found.push((tight, cond, a)),
                }
            }
        }
        // Next k-subset of 0..n in lexicographic order.
        let mut i = k;
        loop {
            if i == 0 {
                let facets = found
                    .into_iter()
                    .map(|f| {
                        let mut world = w.transpose() * f.2;
                        for e in null_world.row_iter() {
                            let e = Vector6::from_iterator(e.iter().copied());
                            world -= e * e.dot(&world);
                        }
                        world.normalize()
                    })
                    .collect();
                return Brute {
                    rank: d,
                    null: null_world,
                    facets,
                };
            }
            i -= 1;
            if subset[i] < n - (k - i) {
                subset[i] += 1;
                for j in i + 1..k {
                    subset[j] = subset[j - 1] + 1;
                }
                break;
            }
        }
    }
}

/// Facet rows of `cone` as vectors.
fn rows(cone: &WrenchCone) -> Vec<Vector6<f64>> {
    (0..cone.num_inequalities())
        .filter_map(|i| cone.inequality(i))
        .collect()
}

/// Set equality of unit vectors within `TOL`, both ways, with equal counts. Returns the largest
/// distance to a nearest partner.
fn set_distance(a: &[Vector6<f64>], b: &[Vector6<f64>]) -> Option<f64> {
    if a.len() != b.len() {
        return None;
    }
    let nearest = |x: &Vector6<f64>, set: &[Vector6<f64>]| {
        set.iter()
            .map(|y| (x - y).norm())
            .fold(f64::INFINITY, f64::min)
    };
    let worst = a
        .iter()
        .map(|x| nearest(x, b))
        .chain(b.iter().map(|y| nearest(y, a)))
        .fold(0.0, f64::max);
    Some(worst)
}

/// A random stance of `k` contacts in `category` (module docs).
fn random_stance(rng: &mut Lcg, category: usize, k: usize) -> Vec<Contact> {
    let far = if category == 5 { 3.0 } else { 0.0 };
    let base = Vector3::new(
        rng.range(-far, far),
        rng.range(-far, far),
        rng.range(0.0, 0.5),
    );
    let angle = rng.range(0.0, std::f64::consts::TAU);
    let along = Vector3::new(angle.cos(), angle.sin(), 0.0);
    let across = Vector3::new(-angle.sin(), angle.cos(), 0.0);
    let width = [0.03, 0.01, 0.005, 0.002][rng.next_f64().mul_add(4.0, 0.0) as usize % 4];
    let mu = rng.range(0.3, 1.2);
    (0..k)
        .map(|_| {
            let p = match category {
                1 | 5 => {
                    along * rng.range(-0.1, 0.1) + across * rng.range(-width / 2.0, width / 2.0)
                }
                2 => Vector3::new(
                    rng.range(-0.002, 0.002),
                    rng.range(-0.002, 0.002),
                    rng.range(-0.001, 0.001),
                ),
                _ => Vector3::new(rng.range(-0.2, 0.2), rng.range(-0.2, 0.2), 0.0),
            };
            let dz = match category {
                3 | 5 => rng.range(-0.15, 0.15),
                _ => rng.range(-0.005, 0.005),
            };
            let normal = if category >= 4 {
                let tilt = rng.range(0.0, 30f64.to_radians());
                let az = rng.range(0.0, std::f64::consts::TAU);
                Vector3::new(tilt.sin() * az.cos(), tilt.sin() * az.sin(), tilt.cos())
            } else {
                Vector3::z()
            };
            Contact::new(base + p + Vector3::z() * dz, normal, mu)
        })
        .collect()
}

/// `ε_in` over explicit unit facets, as [`WrenchCone::margin`] defines it.
fn brute_margin(facets: &[Vector6<f64>], w: &Vector6<f64>, params: &MarginParams) -> f64 {
    facets
        .iter()
        .map(|a| -a.dot(w) / params.row_scaling(a))
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn cones_equal_brute_force_on_1200_random_stances() {
    let mut rng = Lcg::new(10);
    let mut routes = [[0usize; 2]; 6];
    let mut worst_facet = 0.0f64;
    let mut worst_margin = 0.0f64;
    let mut margins = 0;
    for trial in 0..1200 {
        let category = trial % 6;
        let k = 2 + (trial / 6) % 5;
        let edges = match k {
            2 | 3 => 3 + (trial / 30) % 4,
            4 => 4,
            _ => 3,
        };
        let contacts = random_stance(&mut rng, category, k);
        let what = format!("trial {trial} category {category} k {k} edges {edges}");
        let cone = WrenchCone::from_contacts(&contacts, edges)
            .unwrap_or_else(|e| panic!("{what}: {e}\n{contacts:?}"));
        routes[category][usize::from(cone.route() == Route::Exact)] += 1;
        let centre = contacts.iter().map(|c| c.position).sum::<Vector3<f64>>() / k as f64;
        let radius = contacts
            .iter()
            .map(|c| (c.position - centre).norm())
            .fold(1e-3, f64::max);
        let brute = brute_force(cone.rays(), &centre, radius);
        assert_eq!(cone.rank(), brute.rank, "{what}");
        let proj = |e: &DMatrix<f64>| e.transpose() * e;
        assert!(
            (proj(cone.equalities()) - proj(&brute.null)).amax() <= TOL,
            "{what}: equality subspaces differ"
        );
        let dd = rows(&cone);
        let dist = set_distance(&dd, &brute.facets).unwrap_or_else(|| {
            panic!(
                "{what}: {} facets, brute force {}",
                dd.len(),
                brute.facets.len()
            )
        });
        assert!(dist <= TOL, "{what}: facets differ by {dist:e}");
        worst_facet = worst_facet.max(dist);
        if trial % 10 == 0 {
            let exact = WrenchCone::compute(cone.rays().to_vec(), &centre, radius, Route::Exact)
                .unwrap_or_else(|e| panic!("{what}: exact route: {e}"));
            let de = set_distance(&rows(&exact), &brute.facets).unwrap_or_else(|| {
                panic!(
                    "{what}: exact route has {} facets",
                    exact.num_inequalities()
                )
            });
            assert!(de <= TOL, "{what}: exact facets differ by {de:e}");
        }
        // Margins of the gravity wrench (with random CoM acceleration) at random CoM positions
        // above the stance, disturbance at the centroid.
        let params = MarginParams::at(centre);
        for _ in 0..4 {
            let com = centre
                + Vector3::new(
                    rng.range(-0.1, 0.1),
                    rng.range(-0.1, 0.1),
                    rng.range(0.1, 0.3),
                );
            let acc = Vector3::new(
                rng.range(-2.0, 2.0),
                rng.range(-2.0, 2.0),
                rng.range(-3.0, 3.0),
            );
            let w = super::margin::required_wrench_zero_cam(&com, &acc, 2.7464);
            let m = cone.margin(&w, &params).unwrap();
            let b = brute_margin(&brute.facets, &w, &params);
            let scale = w.norm().max(1.0);
            if m.eps_in.is_finite() || b.is_finite() {
                let diff = (m.eps_in - b).abs() / scale;
                assert!(
                    diff <= TOL,
                    "{what}: margin {} vs brute force {b}",
                    m.eps_in
                );
                worst_margin = worst_margin.max(diff);
                margins += 1;
            }
            let r_eq = (&brute.null * nalgebra::DVector::from_column_slice(w.as_slice())).norm();
            assert!(
                (m.r_eq - r_eq).abs() <= TOL * scale,
                "{what}: r_eq {} vs {r_eq}",
                m.r_eq
            );
        }
    }
    println!("category: [float, exact] routes: {routes:?}");
    println!("worst facet distance {worst_facet:e}, worst relative margin difference {worst_margin:e} over {margins} margins");
}

/// Stances found by a search over 20 000 random near-collinear stances (feet within 0.1 mm to
/// 3 cm of a line in plan, heights ±1 cm, 1.5–3 m from the origin): the first two fail the
/// floating-point verification (a facet whose tight generators are nearly dependent) and are
/// solved by the exact route; the third made an SVD of the exact route fail before.
fn found_stances() -> Vec<(Vec<[f64; 3]>, f64)> {
    vec![
        (
            vec![
                [
                    1.7211713064835158e-2,
                    1.5173613447863752,
                    4.522641633461799e-1,
                ],
                [
                    1.0647950289543474e-2,
                    1.5135023291003462,
                    4.481169650853457e-1,
                ],
                [
                    -4.888413003361708e-2,
                    1.477638202454494,
                    4.480589378933965e-1,
                ],
                [2.50595693189981e-2, 1.522067421867199, 4.491223711361898e-1],
                [
                    -4.395500296233626e-2,
                    1.4806996584901722,
                    4.400477705716099e-1,
                ],
                [
                    -1.5762148405362136e-2,
                    1.4975807423251686,
                    4.476969310030092e-1,
                ],
            ],
            1.0,
        ),
        (
            vec![
                [
                    1.2952527487896734,
                    -2.4680097600572144,
                    1.8709485118586727e-1,
                ],
                [
                    1.2342150490396877,
                    -2.5576580451899704,
                    1.872833835767789e-1,
                ],
                [1.2545282490460665, -2.532982591282917, 1.935154596081864e-1],
            ],
            0.7,
        ),
        (
            vec![
                [
                    2.2615485929682335,
                    -1.1864914851620116,
                    2.1252905738239972e-1,
                ],
                [2.34274233185051, -1.19527562654728, 2.1716205145711862e-1],
                [
                    2.3563152018034983,
                    -1.1974661752680922,
                    2.125070438713678e-1,
                ],
            ],
            0.7,
        ),
    ]
}

#[test]
fn found_near_collinear_stances_equal_brute_force() {
    for (i, (feet, mu)) in found_stances().into_iter().enumerate() {
        let contacts: Vec<Contact> = feet
            .iter()
            .map(|p| Contact::flat(Vector3::new(p[0], p[1], p[2]), mu))
            .collect();
        let cone =
            WrenchCone::from_contacts(&contacts, 4).unwrap_or_else(|e| panic!("stance {i}: {e}"));
        let k = contacts.len() as f64;
        let centre = contacts.iter().map(|c| c.position).sum::<Vector3<f64>>() / k;
        let radius = contacts
            .iter()
            .map(|c| (c.position - centre).norm())
            .fold(1e-3, f64::max);
        let brute = brute_force(cone.rays(), &centre, radius);
        assert_eq!(cone.rank(), brute.rank, "stance {i}");
        let dist = set_distance(&rows(&cone), &brute.facets).unwrap_or_else(|| {
            panic!(
                "stance {i} ({:?}): {} facets, brute force {}",
                cone.route(),
                cone.num_inequalities(),
                brute.facets.len()
            )
        });
        println!(
            "stance {i}: route {:?}, {} facets, distance to brute force {dist:e}",
            cone.route(),
            cone.num_inequalities()
        );
        assert!(dist <= TOL, "stance {i}: facets differ by {dist:e}");
    }
}

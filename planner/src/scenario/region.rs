//! Safe footstep regions: planar convex polygons in 3-D with their stage-1 data (FORMULATION.md
//! §2.3 S13).
//!
//! A region `r` is given by its vertices, counter-clockwise seen from above. On construction it is
//! validated (at least 3 vertices, no two coinciding seen from above, area > 0, planar within
//! [`PLANARITY_TOL`], upward normal `n_z > 0`, convex and simple) and its derived data computed:
//!
//! - the xy halfspaces `A^xy_r (x, y) ≤ b_r`, one row per edge `v_i → v_{i+1}`, each row of unit
//!   norm (the outward edge normal), so `b_r − A^xy_r (x, y)` is the distance to each edge line;
//! - the plane `n_r · p = n_r · o_r` with the upward unit normal `n_r` (Newell's method) through
//!   `o_r`, the mean of the vertices.
//!
//! S13 then reads `A^xy_r (x_j, y_j) ≤ b_r + M(1 − H_rj)` and `|n_r·f_j − n_r·o_r| ≤ M(1 − H_rj)`.

use nalgebra::Vector3;

use super::json as js;
use crate::error::PlannerError;

/// Largest distance (m) of a vertex from its polygon's plane.
pub const PLANARITY_TOL: f64 = 1e-6;
/// Slack (m) allowed by [`Region::contains_xy`] outside each edge (boundary points are inside).
pub const CONTAINS_TOL: f64 = 1e-9;
/// Smallest distance (m) between two vertices seen from above.
const COINCIDE_TOL: f64 = 1e-9;
/// Smallest accepted polygon area (m²).
const AREA_TOL: f64 = 1e-12;
/// Tolerance on the sine of a turn angle (collinear vertices are accepted, reflex ones are not).
const TURN_TOL: f64 = 1e-9;

/// One halfspace `a · (x, y) ≤ b` with `‖a‖ = 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Halfspace {
    /// Outward unit normal of the edge in the xy plane.
    pub a: [f64; 2],
    /// Offset: `a · v` for either end `v` of the edge.
    pub b: f64,
}

impl Halfspace {
    /// `a · (x, y) − b`: negative inside, zero on the edge line, positive outside (in metres).
    pub fn violation(&self, x: f64, y: f64) -> f64 {
        self.a[0] * x + self.a[1] * y - self.b
    }
}

/// A validated safe region: a planar convex polygon with an upward normal (FORMULATION.md S13).
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    name: String,
    vertices: Vec<[f64; 3]>,
    friction: Option<f64>,
    halfspaces: Vec<Halfspace>,
    normal: [f64; 3],
    origin: [f64; 3],
    area: f64,
    xy_bounds: [f64; 4],
}

impl Region {
    /// Validates and builds a region; `friction` overrides the scenario's μ when given. Errors name
    /// the field relative to the region's name (`ground.vertices: polygon is not convex ...`).
    pub fn new(
        name: impl Into<String>,
        vertices: Vec<[f64; 3]>,
        friction: Option<f64>,
    ) -> Result<Region, PlannerError> {
        let name = name.into();
        let path = if name.trim().is_empty() {
            "region".to_owned()
        } else {
            name.clone()
        };
        if name.trim().is_empty() {
            return Err(js::invalid(&js::join(&path, "name"), "must not be empty"));
        }
        let vpath = js::join(&path, "vertices");
        for (i, v) in vertices.iter().enumerate() {
            for (k, &x) in v.iter().enumerate() {
                js::check_coordinate(x, &js::index(&js::index(&vpath, i), k))?;
            }
        }
        Region::build(&path, name, vertices, friction)
    }

    /// Builds a region whose coordinates are already known to be finite and in range; errors are
    /// reported at `path.vertices` / `path.friction`.
    pub(crate) fn build(
        path: &str,
        name: String,
        vertices: Vec<[f64; 3]>,
        friction: Option<f64>,
    ) -> Result<Region, PlannerError> {
        let vpath = js::join(path, "vertices");
        if let Some(mu) = friction {
            check_friction(path, mu)?;
        }
        check_distinct(&vpath, &vertices)?;
        let pts: Vec<Vector3<f64>> = vertices.iter().map(|v| Vector3::from(*v)).collect();
        let (centroid, normal, area) = mean_plane(&vpath, &pts)?;
        check_convex(&vpath, &pts, &normal)?;
        let halfspaces = edge_halfspaces(&vertices);
        let xy_bounds = vertices.iter().fold(
            [
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ],
            |b, v| {
                [
                    b[0].min(v[0]),
                    b[1].max(v[0]),
                    b[2].min(v[1]),
                    b[3].max(v[1]),
                ]
            },
        );
        Ok(Region {
            name,
            xy_bounds,
            vertices,
            friction,
            halfspaces,
            normal: normal.into(),
            origin: centroid.into(),
            area,
        })
    }

    /// The region's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The vertices `[x, y, z]`, counter-clockwise seen from above.
    pub fn vertices(&self) -> &[[f64; 3]] {
        &self.vertices
    }

    /// The region's own friction coefficient, if it overrides the scenario's.
    pub fn friction(&self) -> Option<f64> {
        self.friction
    }

    /// The xy halfspaces `A^xy (x, y) ≤ b`, one per edge `v_i → v_{i+1}`, rows of unit norm.
    pub fn halfspaces(&self) -> &[Halfspace] {
        &self.halfspaces
    }

    /// The rows of `A^xy` (unit norm), in edge order.
    pub fn a_xy(&self) -> Vec<[f64; 2]> {
        self.halfspaces.iter().map(|h| h.a).collect()
    }

    /// The right-hand sides `b`, in edge order.
    pub fn b(&self) -> Vec<f64> {
        self.halfspaces.iter().map(|h| h.b).collect()
    }

    /// The upward unit normal `n` (`n_z > 0`).
    pub fn normal(&self) -> [f64; 3] {
        self.normal
    }

    /// The upward unit normal as a nalgebra vector.
    pub fn normal_vector(&self) -> Vector3<f64> {
        Vector3::from(self.normal)
    }

    /// A point `o` of the plane (the mean of the vertices).
    pub fn origin(&self) -> [f64; 3] {
        self.origin
    }

    /// The plane offset `n · o`: the plane is `{p : n · p = n · o}`.
    pub fn plane_offset(&self) -> f64 {
        self.normal_vector().dot(&Vector3::from(self.origin))
    }

    /// Signed distance of `p` from the plane along the normal (positive above).
    pub fn plane_distance(&self, p: [f64; 3]) -> f64 {
        self.normal_vector().dot(&Vector3::from(p)) - self.plane_offset()
    }

    /// The polygon's bounding box in the plane, `[x_lo, x_hi, y_lo, y_hi]` (m).
    pub fn xy_bounds(&self) -> [f64; 4] {
        self.xy_bounds
    }

    /// The polygon's area (m²).
    pub fn area(&self) -> f64 {
        self.area
    }

    /// Whether `(x, y)` lies in the polygon seen from above (boundary included, within
    /// [`CONTAINS_TOL`]).
    pub fn contains_xy(&self, x: f64, y: f64) -> bool {
        self.halfspaces
            .iter()
            .all(|h| h.violation(x, y) <= CONTAINS_TOL)
    }

    /// Height of the region's plane above `(x, y)`: `z = (n·o − n_x x − n_y y) / n_z`.
    pub fn height_at(&self, x: f64, y: f64) -> f64 {
        let [nx, ny, nz] = self.normal;
        (self.plane_offset() - nx * x - ny * y) / nz
    }
}

/// Rejects a friction coefficient `mu` (at `path.friction`) that is not in `(0, MAX_FRICTION]`.
fn check_friction(path: &str, mu: f64) -> Result<(), PlannerError> {
    js::check_positive(mu, &js::join(path, "friction"))?;
    if mu > crate::limits::MAX_FRICTION {
        return Err(js::invalid(
            &js::join(path, "friction"),
            format!(
                "μ = {mu} is not a friction coefficient (0 < μ ≤ {})",
                crate::limits::MAX_FRICTION
            ),
        ));
    }
    Ok(())
}

/// Rejects fewer than 3 vertices and two vertices that coincide seen from above (this also rules
/// out repeated points).
fn check_distinct(vpath: &str, vertices: &[[f64; 3]]) -> Result<(), PlannerError> {
    let n = vertices.len();
    if n < 3 {
        return Err(js::invalid(
            vpath,
            format!("a polygon needs at least 3 vertices, found {n}"),
        ));
    }
    for j in 0..n {
        for i in 0..j {
            let dx = vertices[j][0] - vertices[i][0];
            let dy = vertices[j][1] - vertices[i][1];
            if dx.hypot(dy) <= COINCIDE_TOL {
                return Err(js::invalid(
                    &js::index(vpath, j),
                    format!(
                        "polygon is degenerate: vertices {i} and {j} coincide (seen from above)"
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// The centroid, the upward unit normal (Newell's method) and the area of the polygon `pts`;
/// rejects a degenerate, clockwise, vertical or non-planar polygon.
fn mean_plane(
    vpath: &str,
    pts: &[Vector3<f64>],
) -> Result<(Vector3<f64>, Vector3<f64>, f64), PlannerError> {
    let n = pts.len();
    let centroid = pts.iter().sum::<Vector3<f64>>() / n as f64;
    let rel: Vec<Vector3<f64>> = pts.iter().map(|p| p - centroid).collect();
    // Newell's method: the sum of edge cross products is twice the vector area.
    let newell: Vector3<f64> = (0..n).map(|i| rel[i].cross(&rel[(i + 1) % n])).sum();
    let area = newell.norm() / 2.0;
    if area <= AREA_TOL || !area.is_finite() {
        return Err(js::invalid(
            vpath,
            format!("polygon is degenerate: its area is {area:e} m² (collinear vertices?)"),
        ));
    }
    let normal = newell / newell.norm();
    if normal.z < -TURN_TOL {
        return Err(js::invalid(
            vpath,
            "polygon is clockwise seen from above (its normal points down); \
             list the vertices counter-clockwise",
        ));
    }
    if normal.z <= TURN_TOL {
        return Err(js::invalid(
            vpath,
            "polygon is vertical: its normal has no upward component (n_z must be > 0)",
        ));
    }
    for (i, r) in rel.iter().enumerate() {
        let d = normal.dot(r).abs();
        if d > PLANARITY_TOL {
            return Err(js::invalid(
                vpath,
                format!(
                    "polygon is not planar: vertex {i} is {d:.3e} m off the polygon's mean plane \
                     (tolerance {PLANARITY_TOL:e} m)"
                ),
            ));
        }
    }
    Ok((centroid, normal, area))
}

/// Convex and simple: every turn is a left turn (or straight, never a fold) about the upward
/// `normal`, and the turns add up to one full revolution.
fn check_convex(
    vpath: &str,
    pts: &[Vector3<f64>],
    normal: &Vector3<f64>,
) -> Result<(), PlannerError> {
    let n = pts.len();
    let mut winding = 0.0;
    for i in 0..n {
        let e0 = pts[i] - pts[(i + n - 1) % n];
        let e1 = pts[(i + 1) % n] - pts[i];
        let sin = normal.dot(&e0.cross(&e1));
        let cos = e0.dot(&e1);
        let scale = e0.norm() * e1.norm();
        if sin < -TURN_TOL * scale || (sin.abs() <= TURN_TOL * scale && cos < 0.0) {
            return Err(js::invalid(
                vpath,
                format!("polygon is not convex: the turn at vertex {i} is reflex"),
            ));
        }
        winding += sin.atan2(cos);
    }
    let turns = winding / std::f64::consts::TAU;
    if (turns - 1.0).abs() > 1e-6 {
        return Err(js::invalid(
            vpath,
            format!(
                "polygon is not convex: its boundary winds {turns:.0} times (self-intersecting)"
            ),
        ));
    }
    Ok(())
}

/// The half-plane `a·x ≤ b` (unit `a`, outward) of every edge of the CCW polygon `vertices`.
fn edge_halfspaces(vertices: &[[f64; 3]]) -> Vec<Halfspace> {
    let n = vertices.len();
    (0..n)
        .map(|i| {
            let p = vertices[i];
            let q = vertices[(i + 1) % n];
            let (ex, ey) = (q[0] - p[0], q[1] - p[1]);
            let len = ex.hypot(ey);
            let a = [ey / len, -ex / len];
            Halfspace {
                a,
                b: a[0] * p[0] + a[1] * p[1],
            }
        })
        .collect()
}

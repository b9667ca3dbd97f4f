//! From a segment's cells to convex polygons (steps 5–6 of the module docs of [`super`]).
//!
//! 5. contour extraction: the borders of the segment's cells (`imageproc::contours`, Suzuki–Abe),
//!    through cell centres, outer borders with their holes, as `geo` polygons; simplified
//!    (Ramer–Douglas–Peucker, tolerance res/2), then shrunk by the foot margin with `geo`'s
//!    buffer: a border through cell centres lies half a cell inside the cells' boundary, so the
//!    inward offset is `foot_margin − res/2`; simplified again (tolerance res/4);
//! 6. convex inner approximation, **hand-written** (no crate offers it): the shrunk polygon (holes
//!    included) is triangulated by ear clipping (`geo`'s earcut), then adjacent pieces are merged
//!    greedily while the union stays convex (Hertel–Mehlhorn: the largest convex merge first), so
//!    the pieces tile the shrunk polygon exactly, a convex polygon stays one piece, and the count
//!    is at most four times the minimum. Pieces under `min_area` are dropped.

use geo::orient::{Direction, Orient};
use geo::{Area, Buffer, Coord, LineString, MultiPolygon, Polygon, Simplify, TriangulateEarcut};
use image::GrayImage;
use imageproc::contours::{find_contours, BorderType};

use super::heightmap::HeightMap;

/// A convex polygon, counter-clockwise, as `[x, y]` vertices.
pub(crate) type Convex = Vec<[f64; 2]>;

/// Steps 5 and 6 for the cells labelled `label`: convex pieces of the shrunk segment, largest
/// first. `margin` is the foot margin (m), `min_area` in m².
pub(crate) fn convex_pieces(
    map: &HeightMap,
    labels: &[u32],
    label: u32,
    margin: f64,
    min_area: f64,
) -> Vec<Convex> {
    let res = map.resolution();
    let polygons = segment_polygons(map, labels, label);
    let inset = margin - 0.5 * res;
    let mut pieces: Vec<(f64, Convex)> = Vec::new();
    for p in polygons {
        let shrunk: MultiPolygon<f64> = if inset.abs() < 1e-12 {
            MultiPolygon::new(vec![p])
        } else {
            p.buffer(-inset)
        };
        for q in shrunk.simplify(0.25 * res).orient(Direction::Default) {
            if q.unsigned_area() < min_area {
                continue;
            }
            for piece in hertel_mehlhorn(&q) {
                let a = area(&piece);
                if a >= min_area {
                    pieces.push((a, simplify_convex(piece)));
                }
            }
        }
    }
    pieces.sort_by(|a, b| b.0.total_cmp(&a.0));
    pieces.into_iter().map(|(_, p)| p).collect()
}

/// The outlines (with holes, simplified, counter-clockwise) of the cells labelled `label`, in
/// world coordinates; none when no cell has the label.
fn segment_polygons(map: &HeightMap, labels: &[u32], label: u32) -> Vec<Polygon<f64>> {
    let (w, h) = (map.width(), map.height());
    // Bounding box of the segment, one cell of background around it.
    let (mut i0, mut j0, mut i1, mut j1) = (usize::MAX, usize::MAX, 0, 0);
    for (c, &l) in labels.iter().enumerate() {
        if l == label {
            let (i, j) = (c % w, c / w);
            i0 = i0.min(i);
            j0 = j0.min(j);
            i1 = i1.max(i);
            j1 = j1.max(j);
        }
    }
    if i0 == usize::MAX {
        return Vec::new();
    }
    let (bw, bh) = (i1 - i0 + 3, j1 - j0 + 3);
    let img = GrayImage::from_fn(bw as u32, bh as u32, |x, y| {
        let (x, y) = (x as usize, y as usize);
        let inside = x >= 1
            && y >= 1
            && x - 1 + i0 < w
            && y - 1 + j0 < h
            && x - 1 <= i1 - i0
            && y - 1 <= j1 - j0
            && labels[(y - 1 + j0) * w + (x - 1 + i0)] == label;
        image::Luma([if inside { 255 } else { 0 }])
    });
    let res = map.resolution();
    let to_world = |p: &imageproc::point::Point<i32>| -> Coord<f64> {
        let [x, y] = map.cell_center(
            (p.x - 1).max(0) as usize + i0,
            (p.y - 1).max(0) as usize + j0,
        );
        Coord { x, y }
    };
    let contours = find_contours::<i32>(&img);
    let mut polygons: Vec<Polygon<f64>> = Vec::new();
    for (k, c) in contours.iter().enumerate() {
        if c.border_type != BorderType::Outer || c.points.len() < 3 {
            continue;
        }
        let exterior = LineString::from(c.points.iter().map(to_world).collect::<Vec<_>>());
        let holes: Vec<LineString<f64>> = contours
            .iter()
            .filter(|h| {
                h.border_type == BorderType::Hole && h.parent == Some(k) && h.points.len() >= 3
            })
            .map(|h| LineString::from(h.points.iter().map(to_world).collect::<Vec<_>>()))
            .collect();
        polygons.push(
            Polygon::new(exterior, holes)
                .simplify(0.5 * res)
                .orient(Direction::Default),
        );
    }
    polygons
}

/// Twice the signed area (positive counter-clockwise).
fn area2(p: &[[f64; 2]]) -> f64 {
    let n = p.len();
    (0..n)
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum()
}

fn area(p: &[[f64; 2]]) -> f64 {
    area2(p).abs() / 2.0
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Whether a counter-clockwise polygon is convex (collinear vertices allowed).
fn is_convex(p: &[[f64; 2]]) -> bool {
    let n = p.len();
    let scale = p
        .iter()
        .flat_map(|v| v.iter())
        .fold(0.0f64, |m, x| m.max(x.abs()))
        .max(1.0);
    (0..n).all(|i| cross(p[i], p[(i + 1) % n], p[(i + 2) % n]) >= -1e-12 * scale * scale)
}

/// Drops collinear and repeated vertices of a convex polygon.
fn simplify_convex(p: Convex) -> Convex {
    let mut v = p;
    loop {
        let n = v.len();
        if n <= 3 {
            return v;
        }
        let mut removed = false;
        for i in 0..n {
            let (a, b, c) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
            let len = ((c[0] - a[0]).powi(2) + (c[1] - a[1]).powi(2)).sqrt();
            let dup = (b[0] - a[0]).hypot(b[1] - a[1]) < 1e-9;
            if dup || cross(a, b, c).abs() <= 1e-10 * len.max(1e-12) {
                v.remove(i);
                removed = true;
                break;
            }
        }
        if !removed {
            return v;
        }
    }
}

/// The union of two counter-clockwise polygons sharing the edge `p[i] → p[i+1]` = `q[k+1] → q[k]`.
fn merge(p: &[[f64; 2]], i: usize, q: &[[f64; 2]], k: usize) -> Convex {
    let (np, nq) = (p.len(), q.len());
    let mut out = Vec::with_capacity(np + nq - 2);
    // p from p[i+1] around to p[i], then q from q[k+1]... : q[k+1] = p[i], q[k] = p[i+1].
    for s in 0..np {
        out.push(p[(i + 1 + s) % np]);
    }
    // out ends at p[i] = q[k+1]; continue q after q[k+1] up to before q[k].
    for s in 2..nq {
        out.push(q[(k + s) % nq]);
    }
    out
}

/// Hertel–Mehlhorn on `geo`'s ear-clipping triangulation (hand-written, see the module docs).
fn hertel_mehlhorn(poly: &Polygon<f64>) -> Vec<Convex> {
    let mut pieces: Vec<Convex> = poly
        .earcut_triangles()
        .into_iter()
        .map(|t| {
            let (p, q, r) = (t.v1(), t.v2(), t.v3());
            let mut v = vec![[p.x, p.y], [q.x, q.y], [r.x, r.y]];
            if area2(&v) < 0.0 {
                v.reverse();
            }
            v
        })
        .filter(|v| area2(v) > 0.0)
        .collect();
    loop {
        // The best (largest) convex merge of two pieces sharing an edge.
        let mut best: Option<(f64, usize, usize, Convex)> = None;
        for a in 0..pieces.len() {
            for b in a + 1..pieces.len() {
                let (p, q) = (&pieces[a], &pieces[b]);
                'edges: for i in 0..p.len() {
                    let (u, v) = (p[i], p[(i + 1) % p.len()]);
                    for k in 0..q.len() {
                        if q[k] == v && q[(k + 1) % q.len()] == u {
                            let m = merge(p, i, q, k);
                            if is_convex(&m) {
                                let ar = area(&m);
                                if best.as_ref().is_none_or(|bst| ar > bst.0) {
                                    best = Some((ar, a, b, m));
                                }
                            }
                            break 'edges;
                        }
                    }
                }
            }
        }
        match best {
            None => return pieces,
            Some((_, a, b, m)) => {
                pieces[a] = m;
                pieces.remove(b);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(v: &[[f64; 2]]) -> Polygon<f64> {
        Polygon::new(
            LineString::from(v.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>()),
            vec![],
        )
    }

    #[test]
    fn a_convex_polygon_stays_one_piece() {
        let p = poly(&[[0.0, 0.0], [2.0, 0.0], [3.0, 1.0], [2.0, 2.0], [0.0, 2.0]]);
        let pieces = hertel_mehlhorn(&p);
        assert_eq!(pieces.len(), 1);
        assert!((area(&pieces[0]) - p.unsigned_area()).abs() < 1e-12);
    }

    #[test]
    fn an_l_shape_becomes_two_convex_pieces_tiling_it() {
        let p = poly(&[
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ]);
        let pieces = hertel_mehlhorn(&p);
        assert_eq!(pieces.len(), 2);
        let total: f64 = pieces.iter().map(|q| area(q)).sum();
        assert!((total - 3.0).abs() < 1e-12);
        assert!(pieces.iter().all(|q| is_convex(q) && area2(q) > 0.0));
    }

    #[test]
    fn a_square_with_a_hole_is_tiled_by_convex_pieces() {
        let outer = LineString::from(vec![(0.0, 0.0), (3.0, 0.0), (3.0, 3.0), (0.0, 3.0)]);
        let hole = LineString::from(vec![(1.0, 1.0), (1.0, 2.0), (2.0, 2.0), (2.0, 1.0)]);
        let p = Polygon::new(outer, vec![hole]);
        let pieces = hertel_mehlhorn(&p);
        let total: f64 = pieces.iter().map(|q| area(q)).sum();
        assert!((total - 8.0).abs() < 1e-12, "{total}");
        assert!(pieces.len() >= 4 && pieces.len() <= 8, "{}", pieces.len());
        assert!(pieces.iter().all(|q| is_convex(q)));
    }
}

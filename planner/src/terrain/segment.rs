//! Plane segmentation of a height map (steps 1–4 of the module docs of [`super`]).
//!
//! 1. local plane fit on a `w × w` sliding window (clipped at the map border, unknown cells left
//!    out): least squares `z = a·dx + b·dy + c`, normal `(−a, −b, 1)/‖·‖`, roughness = RMS residual;
//! 2. a cell is traversable if its fit exists, its slope `atan‖(a, b)‖ ≤ max_slope` and its
//!    roughness `≤ max_roughness`;
//! 3. connected components (4-connectivity) of traversable cells (`imageproc`); a component whose
//!    own least-squares plane leaves an RMS residual above `max_roughness` is not one plane (a crease
//!    between a floor and a ramp), and is split by region growing from the smoothest unassigned
//!    cell: a connected cell joins while its local normal is within `merge_angle` of the seed's
//!    (a fixed predicate, so the result does not depend on the visiting order);
//! 4. each segment grows back over the band the window made untraversable beside its edges: up to
//!    `⌊w/2⌋` rings of known cells whose height is within `max_roughness` of the segment's plane;
//!    then its plane is refitted by least squares over all its cells.
//!
//! Hand-written here: the window fits (3×3 normal equations with nalgebra), the crease split and
//! the regrowth, which no crate provides for grids.

use image::{GrayImage, Luma};
use imageproc::region_labelling::{connected_components, Connectivity};
use nalgebra::{Matrix3, Vector3};

use super::heightmap::HeightMap;
use super::settings::TerrainSettings;

/// The local plane fit of one cell.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LocalFit {
    /// Upward unit normal.
    pub normal: [f64; 3],
    /// RMS residual of the window (m).
    pub rms: f64,
}

/// A plane `z = a x + b y + c` fitted to a set of cells.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PlaneFit {
    pub a: f64,
    pub b: f64,
    pub c: f64,
    /// RMS residual (m).
    pub rms: f64,
}

impl PlaneFit {
    pub fn z(&self, x: f64, y: f64) -> f64 {
        self.a * x + self.b * y + self.c
    }
    pub fn normal(&self) -> [f64; 3] {
        let n = Vector3::new(-self.a, -self.b, 1.0).normalize();
        [n.x, n.y, n.z]
    }
}

/// Least squares `z = a x + b y + c` through `(x, y, z)` points, centred for conditioning.
/// `None` if fewer than 3 points or they are collinear seen from above.
pub(crate) fn fit_plane(points: &[[f64; 3]]) -> Option<PlaneFit> {
    let n = points.len();
    if n < 3 {
        return None;
    }
    let m = points
        .iter()
        .fold([0.0; 3], |s, p| [s[0] + p[0], s[1] + p[1], s[2] + p[2]]);
    let m = [m[0] / n as f64, m[1] / n as f64, m[2] / n as f64];
    let mut ata = Matrix3::zeros();
    let mut atz = Vector3::zeros();
    for p in points {
        let r = Vector3::new(p[0] - m[0], p[1] - m[1], 1.0);
        ata += r * r.transpose();
        atz += r * (p[2] - m[2]);
    }
    // Collinear points: the xy block of the normal matrix is singular.
    let det_xy = ata[(0, 0)] * ata[(1, 1)] - ata[(0, 1)] * ata[(1, 0)];
    let scale = ata[(0, 0)] + ata[(1, 1)];
    if !(det_xy > 1e-9 * scale * scale) {
        return None;
    }
    let sol = ata.lu().solve(&atz)?;
    let (a, b, c0) = (sol.x, sol.y, sol.z);
    let c = m[2] + c0 - a * m[0] - b * m[1];
    let ss: f64 = points
        .iter()
        .map(|p| {
            let r = p[2] - (a * p[0] + b * p[1] + c);
            r * r
        })
        .sum();
    let rms = (ss / n as f64).sqrt();
    (a.is_finite() && b.is_finite() && c.is_finite()).then_some(PlaneFit { a, b, c, rms })
}

/// Step 1: the local fit of every cell (`None` for unknown cells and too few known neighbours).
pub(crate) fn local_fits(map: &HeightMap, window: usize) -> Vec<Option<LocalFit>> {
    let (w, h) = (map.width(), map.height());
    let k = window / 2;
    let res = map.resolution();
    let min_count = (k + 1) * (k + 1);
    let mut out = vec![None; w * h];
    let mut pts: Vec<[f64; 3]> = Vec::with_capacity(window * window);
    for j in 0..h {
        for i in 0..w {
            let z0 = map.get(i, j);
            if !z0.is_finite() {
                continue;
            }
            pts.clear();
            for jj in j.saturating_sub(k)..(j + k + 1).min(h) {
                for ii in i.saturating_sub(k)..(i + k + 1).min(w) {
                    let z = map.get(ii, jj);
                    if z.is_finite() {
                        pts.push([
                            (ii as f64 - i as f64) * res,
                            (jj as f64 - j as f64) * res,
                            z - z0,
                        ]);
                    }
                }
            }
            if pts.len() < min_count {
                continue;
            }
            if let Some(f) = fit_plane(&pts) {
                out[j * w + i] = Some(LocalFit {
                    normal: f.normal(),
                    rms: f.rms,
                });
            }
        }
    }
    out
}

fn slope_deg(n: &[f64; 3]) -> f64 {
    n[2].clamp(-1.0, 1.0).acos().to_degrees()
}

fn angle_deg(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    d.clamp(-1.0, 1.0).acos().to_degrees()
}

/// The result of steps 1–4: a label per cell (0 = none, else segment id + 1) and each segment's
/// plane.
pub(crate) struct Segmentation {
    pub labels: Vec<u32>,
    pub planes: Vec<PlaneFit>,
    pub cells: Vec<usize>,
    pub traversable: usize,
    pub unknown: usize,
}

fn cell_points(map: &HeightMap, cells: &[usize]) -> Vec<[f64; 3]> {
    let w = map.width();
    cells
        .iter()
        .map(|&c| {
            let [x, y] = map.cell_center(c % w, c / w);
            [x, y, map.get(c % w, c / w)]
        })
        .collect()
}

fn neighbours4(c: usize, w: usize, h: usize) -> impl Iterator<Item = usize> {
    let (i, j) = (c % w, c / w);
    let mut v = [usize::MAX; 4];
    if i > 0 {
        v[0] = c - 1;
    }
    if i + 1 < w {
        v[1] = c + 1;
    }
    if j > 0 {
        v[2] = c - w;
    }
    if j + 1 < h {
        v[3] = c + w;
    }
    v.into_iter().filter(|&n| n != usize::MAX)
}

/// Steps 1–4.
pub(crate) fn segment(map: &HeightMap, s: &TerrainSettings) -> Segmentation {
    let (w, h) = (map.width(), map.height());
    let fits = local_fits(map, s.window);
    let trav: Vec<bool> = fits
        .iter()
        .map(|f| {
            f.is_some_and(|f| slope_deg(&f.normal) <= s.max_slope_deg && f.rms <= s.max_roughness)
        })
        .collect();
    let traversable = trav.iter().filter(|&&t| t).count();
    let unknown = map.heights().iter().filter(|z| !z.is_finite()).count();

    let members = traversable_components(&trav, w, h);
    let mut segments: Vec<Vec<usize>> = Vec::new();
    for cells in members {
        let planar = fit_plane(&cell_points(map, &cells)).is_some_and(|f| f.rms <= s.max_roughness);
        if planar {
            segments.push(cells);
        } else {
            split_creased(map, &fits, &cells, s, &mut segments);
        }
    }

    // Step 4: regrow over the window band, then refit.
    let mut labels = vec![0u32; w * h];
    let mut planes: Vec<Option<PlaneFit>> = segments
        .iter()
        .map(|cells| fit_plane(&cell_points(map, cells)))
        .collect();
    for (k, cells) in segments.iter().enumerate() {
        if planes[k].is_some() {
            for &c in cells {
                labels[c] = k as u32 + 1;
            }
        }
    }
    regrow(map, s, &planes, &mut labels, &mut segments);
    for (k, cells) in segments.iter_mut().enumerate() {
        cells.sort_unstable();
        if planes[k].is_some() {
            planes[k] = fit_plane(&cell_points(map, cells));
        }
    }
    // Renumber the segments that have a plane.
    let mut out_planes = Vec::new();
    let mut out_cells = Vec::new();
    let mut remap = vec![0u32; segments.len() + 1];
    for (k, p) in planes.iter().enumerate() {
        if let Some(p) = p {
            out_planes.push(*p);
            out_cells.push(segments[k].len());
            remap[k + 1] = out_planes.len() as u32;
        }
    }
    for l in labels.iter_mut() {
        *l = remap[*l as usize];
    }
    Segmentation {
        labels,
        planes: out_planes,
        cells: out_cells,
        traversable,
        unknown,
    }
}

/// Step 3: the 4-connected components of the traversable mask `trav` (`w × h`), each as its cells
/// in row-major order.
fn traversable_components(trav: &[bool], w: usize, h: usize) -> Vec<Vec<usize>> {
    // Dimensions fit u32: MAX_PIXELS bounds them.
    let mask = GrayImage::from_fn(w as u32, h as u32, |x, y| {
        Luma([if trav[y as usize * w + x as usize] {
            255
        } else {
            0
        }])
    });
    let comp = connected_components(&mask, Connectivity::Four, Luma([0u8]));
    let ncomp = comp.pixels().map(|p| p.0[0]).max().unwrap_or(0) as usize;
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); ncomp];
    for (c, p) in comp.pixels().enumerate() {
        let l = p.0[0] as usize;
        if l > 0 {
            members[l - 1].push(c);
        }
    }
    members
}

/// Splits a creased component `cells` into `segments`: floods from the smoothest unassigned cell
/// over the cells whose local normal is within merge_angle of the seed's.
fn split_creased(
    map: &HeightMap,
    fits: &[Option<LocalFit>],
    cells: &[usize],
    s: &TerrainSettings,
    segments: &mut Vec<Vec<usize>>,
) {
    let (w, h) = (map.width(), map.height());
    let mut order = cells.to_vec();
    order.sort_by(|&a, &b| {
        let ra = fits[a].map_or(f64::INFINITY, |f| f.rms);
        let rb = fits[b].map_or(f64::INFINITY, |f| f.rms);
        ra.total_cmp(&rb).then(a.cmp(&b))
    });
    let in_comp: std::collections::HashSet<usize> = cells.iter().copied().collect();
    let mut taken: std::collections::HashSet<usize> = std::collections::HashSet::new();
    for &seed in &order {
        if taken.contains(&seed) {
            continue;
        }
        let Some(f0) = fits[seed] else { continue };
        let mut seg = vec![seed];
        taken.insert(seed);
        let mut head = 0;
        while head < seg.len() {
            let c = seg[head];
            head += 1;
            for n in neighbours4(c, w, h) {
                if !in_comp.contains(&n) || taken.contains(&n) {
                    continue;
                }
                let Some(fl) = fits[n] else { continue };
                if angle_deg(&fl.normal, &f0.normal) <= s.merge_angle_deg {
                    taken.insert(n);
                    seg.push(n);
                }
            }
        }
        seg.sort_unstable();
        segments.push(seg);
    }
}

/// Step 4's regrowing: `window / 2` rings, each labelling the unlabelled finite neighbours of the
/// last ring within max_roughness of a labelled plane (the best-fitting plane wins).
fn regrow(
    map: &HeightMap,
    s: &TerrainSettings,
    planes: &[Option<PlaneFit>],
    labels: &mut [u32],
    segments: &mut [Vec<usize>],
) {
    let (w, h) = (map.width(), map.height());
    let mut frontier: Vec<usize> = (0..w * h).filter(|&c| labels[c] != 0).collect();
    for _ring in 0..s.window / 2 {
        let mut claims: Vec<(usize, u32, f64)> = Vec::new();
        for &c in &frontier {
            let l = labels[c];
            let Some(p) = planes[l as usize - 1] else {
                continue;
            };
            for n in neighbours4(c, w, h) {
                if labels[n] != 0 {
                    continue;
                }
                let z = map.get(n % w, n / w);
                if !z.is_finite() {
                    continue;
                }
                let [x, y] = map.cell_center(n % w, n / w);
                let d = (z - p.z(x, y)).abs();
                if d <= s.max_roughness {
                    claims.push((n, l, d));
                }
            }
        }
        // The best-fitting plane wins a contested cell (ties: the lower label).
        claims.sort_by(|a, b| a.0.cmp(&b.0).then(a.2.total_cmp(&b.2)).then(a.1.cmp(&b.1)));
        claims.dedup_by_key(|c| c.0);
        frontier.clear();
        for (n, l, _) in claims {
            labels[n] = l;
            frontier.push(n);
            segments[l as usize - 1].push(n);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plane_fit_recovers_a_plane_and_rejects_collinear_points() {
        let pts: Vec<[f64; 3]> = (0..4)
            .flat_map(|i| (0..3).map(move |j| (i as f64, j as f64)))
            .map(|(x, y)| [x, y, 0.5 * x - 0.25 * y + 2.0])
            .collect();
        let f = fit_plane(&pts).unwrap();
        assert!((f.a - 0.5).abs() < 1e-12 && (f.b + 0.25).abs() < 1e-12);
        assert!((f.c - 2.0).abs() < 1e-12 && f.rms < 1e-12);
        let line: Vec<[f64; 3]> = (0..5).map(|i| [i as f64, 2.0 * i as f64, 1.0]).collect();
        assert!(fit_plane(&line).is_none());
    }
}

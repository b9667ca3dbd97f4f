//! Stones shared by the `stones` and `rubble` families: flat convex polygons that are merged
//! into their convex hull when they come closer than 4 mm (so regions never overlap).

use super::shapes::convex_hull;

/// Smallest clearance (m) between two stones that are kept apart.
pub(crate) const CLEARANCE: f64 = 0.004;

/// A flat convex stone: its CCW outline and height.
#[derive(Clone, Debug)]
pub(crate) struct Stone {
    pub outline: Vec<[f64; 2]>,
    pub z: f64,
}

impl Stone {
    pub(crate) fn bbox(&self) -> [f64; 4] {
        let mut b = [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        for v in &self.outline {
            b[0] = b[0].min(v[0]);
            b[1] = b[1].max(v[0]);
            b[2] = b[2].min(v[1]);
            b[3] = b[3].max(v[1]);
        }
        b
    }

    /// The stone as region vertices.
    pub(crate) fn vertices(&self) -> Vec<[f64; 3]> {
        self.outline.iter().map(|p| [p[0], p[1], self.z]).collect()
    }
}

fn close(a: [f64; 4], b: [f64; 4]) -> bool {
    a[0] < b[1] + CLEARANCE
        && b[0] < a[1] + CLEARANCE
        && a[2] < b[3] + CLEARANCE
        && b[2] < a[3] + CLEARANCE
}

/// Merges stones whose bounding boxes come closer than [`CLEARANCE`] into the convex hull of
/// both (at the height of the earlier one), until no two are that close. Order is kept.
pub(crate) fn merge(stones: Vec<Stone>) -> Vec<Stone> {
    let mut out: Vec<Stone> = Vec::with_capacity(stones.len());
    for mut cur in stones {
        let mut at: Option<usize> = None;
        while let Some(i) = out.iter().position(|o| close(o.bbox(), cur.bbox())) {
            let o = out.remove(i);
            let z = if at.is_none() { o.z } else { cur.z };
            at = Some(at.map_or(i, |a| a.min(i)));
            let pts: Vec<[f64; 2]> = o.outline.iter().chain(&cur.outline).copied().collect();
            cur = Stone {
                outline: convex_hull(&pts),
                z,
            };
        }
        match at {
            Some(i) => out.insert(i.min(out.len()), cur),
            None => out.push(cur),
        }
    }
    out
}

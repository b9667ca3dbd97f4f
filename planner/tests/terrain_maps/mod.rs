//! Synthetic height maps shared by the terrain tests, each with its true planar patches.
//!
//! Every map has 5 mm cells. A patch is an axis-aligned rectangle `[x0, x1] × [y0, y1]` (its
//! true boundary, before the foot margin) on the plane `z = a x + b y + c`.

#![allow(dead_code)]

use planner::terrain::HeightMap;

/// Cell size of every synthetic map (m).
pub const RES: f64 = 0.005;

/// A true planar patch of a synthetic map.
#[derive(Debug, Clone, Copy)]
pub struct Patch {
    /// `[x0, x1, y0, y1]`.
    pub rect: [f64; 4],
    /// `(a, b, c)` of `z = a x + b y + c`.
    pub plane: [f64; 3],
}

impl Patch {
    pub fn z(&self, x: f64, y: f64) -> f64 {
        self.plane[0] * x + self.plane[1] * y + self.plane[2]
    }
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let [x0, x1, y0, y1] = self.rect;
        x >= x0 && x <= x1 && y >= y0 && y <= y1
    }
    /// Area of the patch shrunk by `m` on every side.
    pub fn shrunk_area(&self, m: f64) -> f64 {
        let [x0, x1, y0, y1] = self.rect;
        ((x1 - x0) - 2.0 * m).max(0.0) * ((y1 - y0) - 2.0 * m).max(0.0)
    }
    /// Upward unit normal.
    pub fn normal(&self) -> [f64; 3] {
        let [a, b, _] = self.plane;
        let n = (a * a + b * b + 1.0).sqrt();
        [-a / n, -b / n, 1.0 / n]
    }
}

/// A synthetic map and its true patches (the regions expected, one per patch).
pub struct Synth {
    pub name: &'static str,
    pub map: HeightMap,
    pub patches: Vec<Patch>,
    /// Start and goal trunk positions for a short plan.
    pub start: [f64; 2],
    pub goal: [f64; 2],
}

/// A map over `[x0, x1] × [y0, y1]` whose cell heights are `f(x, y)` at the cell centres
/// (NaN = unknown).
pub fn grid(x0: f64, x1: f64, y0: f64, y1: f64, f: impl Fn(f64, f64) -> f64) -> HeightMap {
    let w = ((x1 - x0) / RES).round() as usize;
    let h = ((y1 - y0) / RES).round() as usize;
    let mut z = Vec::with_capacity(w * h);
    for j in 0..h {
        for i in 0..w {
            let x = x0 + (i as f64 + 0.5) * RES;
            let y = y0 + (j as f64 + 0.5) * RES;
            z.push(f(x, y));
        }
    }
    HeightMap::new(w, h, RES, [x0, y0], z).expect("valid synthetic map")
}

fn flat(rect: [f64; 4], z: f64) -> Patch {
    Patch {
        rect,
        plane: [0.0, 0.0, z],
    }
}

fn height(patches: &[Patch], x: f64, y: f64) -> f64 {
    patches
        .iter()
        .find(|p| p.contains(x, y))
        .map_or(f64::NAN, |p| p.z(x, y))
}

/// Three treads rising 4 cm each along x.
pub fn stairs() -> Synth {
    let patches = vec![
        flat([-0.3, 0.2, -0.3, 0.3], 0.0),
        flat([0.2, 0.45, -0.3, 0.3], 0.04),
        flat([0.45, 0.9, -0.3, 0.3], 0.08),
    ];
    let p = patches.clone();
    Synth {
        name: "stairs",
        map: grid(-0.3, 0.9, -0.3, 0.3, move |x, y| height(&p, x, y)),
        patches,
        start: [0.0, 0.0],
        goal: [0.2, 0.0],
    }
}

/// A start pad, a 2 × 3 field of 10 cm stones 2 cm high over a void (unknown cells) with one stone
/// missing, and an end pad.
pub fn stepping_stones() -> Synth {
    let mut patches = vec![flat([-0.3, 0.1, -0.2, 0.2], 0.0)];
    for (k, &x0) in [0.13, 0.27, 0.41].iter().enumerate() {
        for (l, &y0) in [-0.15, 0.03].iter().enumerate() {
            if (k, l) == (1, 1) {
                continue; // the missing stone
            }
            patches.push(flat([x0, x0 + 0.1, y0, y0 + 0.12], 0.02));
        }
    }
    patches.push(flat([0.54, 0.9, -0.2, 0.2], 0.0));
    let p = patches.clone();
    Synth {
        name: "stepping_stones",
        map: grid(-0.3, 0.9, -0.2, 0.2, move |x, y| height(&p, x, y)),
        patches,
        start: [-0.1, 0.0],
        goal: [0.05, 0.0],
    }
}

/// A floor, a 15° ramp over 0.4 m, and a landing at the top.
pub fn slope15() -> Synth {
    let t = 15f64.to_radians().tan();
    let top = 0.4 * t;
    let patches = vec![
        flat([-0.3, 0.2, -0.3, 0.3], 0.0),
        Patch {
            rect: [0.2, 0.6, -0.3, 0.3],
            plane: [t, 0.0, -0.2 * t],
        },
        flat([0.6, 1.0, -0.3, 0.3], top),
    ];
    let p = patches.clone();
    Synth {
        name: "slope15",
        map: grid(-0.3, 1.0, -0.3, 0.3, move |x, y| height(&p, x, y)),
        patches,
        start: [0.0, 0.0],
        goal: [0.15, 0.0],
    }
}

/// A flat floor at z = 0 with uniform noise in ±2 mm (seeded xorshift).
pub fn noisy_floor() -> Synth {
    let patches = vec![flat([-0.3, 0.5, -0.3, 0.3], 0.0)];
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let w = (0.8 / RES).round() as usize;
    let h = (0.6 / RES).round() as usize;
    let z: Vec<f64> = (0..w * h)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            0.002 * (2.0 * u - 1.0)
        })
        .collect();
    Synth {
        name: "noisy_floor",
        map: HeightMap::new(w, h, RES, [-0.3, -0.3], z).expect("valid map"),
        patches,
        start: [0.0, 0.0],
        goal: [0.15, 0.0],
    }
}

/// Two platforms joined by a raised beam 8 cm wide (3 cm above them) over a void.
pub fn narrow_beam() -> Synth {
    let patches = vec![
        flat([-0.3, 0.1, -0.2, 0.2], 0.0),
        flat([0.1, 0.6, -0.04, 0.04], 0.03),
        flat([0.6, 1.0, -0.2, 0.2], 0.0),
    ];
    let p = patches.clone();
    Synth {
        name: "narrow_beam",
        map: grid(-0.3, 1.0, -0.2, 0.2, move |x, y| height(&p, x, y)),
        patches,
        start: [-0.1, 0.0],
        goal: [0.05, 0.0],
    }
}

/// Every synthetic map of the issue.
pub fn all() -> Vec<Synth> {
    vec![
        stairs(),
        stepping_stones(),
        slope15(),
        noisy_floor(),
        narrow_beam(),
    ]
}

/// Writes `map` as a 16-bit grayscale PNG with `[z_min, z_max]` = `range` (unknown cells as
/// pixel value 0, so `range` must map every known height above 0).
pub fn write_png16(map: &HeightMap, range: [f64; 2], path: &std::path::Path) {
    let (w, h) = (map.width(), map.height());
    let mut img = image::ImageBuffer::<image::Luma<u16>, Vec<u16>>::new(w as u32, h as u32);
    for r in 0..h {
        let j = h - 1 - r;
        for i in 0..w {
            let z = map.get(i, j);
            let v = if z.is_finite() {
                ((z - range[0]) / (range[1] - range[0]) * 65535.0)
                    .round()
                    .clamp(1.0, 65535.0) as u16
            } else {
                0
            };
            img.put_pixel(i as u32, r as u32, image::Luma([v]));
        }
    }
    img.save(path).expect("write png");
}

/// Writes `map` as a little-endian float64 `.npy` (C order, row 0 = smallest y).
pub fn write_npy(map: &HeightMap, path: &std::path::Path) {
    let mut header = format!(
        "{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}), }}",
        map.height(),
        map.width()
    );
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(' ');
    }
    header.push('\n');
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend_from_slice(&(header.len() as u16).to_le_bytes());
    bytes.extend_from_slice(header.as_bytes());
    for z in map.heights() {
        bytes.extend_from_slice(&z.to_le_bytes());
    }
    std::fs::write(path, bytes).expect("write npy");
}

/// Writes `map` as CSV (row 0 = smallest y first, `nan` for unknown).
pub fn write_csv(map: &HeightMap, path: &std::path::Path) {
    let mut s = String::new();
    for j in 0..map.height() {
        let row: Vec<String> = (0..map.width())
            .map(|i| {
                let z = map.get(i, j);
                if z.is_finite() {
                    format!("{z}")
                } else {
                    "nan".into()
                }
            })
            .collect();
        s.push_str(&row.join(","));
        s.push('\n');
    }
    std::fs::write(path, s).expect("write csv");
}

/// A fresh temporary directory for one test.
pub fn temp_dir(test: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("strider-terrain-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

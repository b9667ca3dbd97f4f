//! Height maps: the regions of a scenario rasterised into a 16-bit grayscale PNG, for the
//! `"terrain"` input of a scenario.
//!
//! Convention (ROS map_server): `origin` is the lower-left corner of the bottom-left pixel; image
//! rows run from the top (largest y) down, so the centre of pixel (column c, row r) of a
//! `width × height` image is `(x₀ + (c + ½)·res, y₀ + (height − r − ½)·res)`. A pixel whose centre
//! lies in some region gets the height of the highest such region's plane there; every other
//! pixel is 0 (`"nodata": 0`, no ground). Value `v ∈ 0..65535` maps linearly to
//! `z_min + v/65535·(z_max − z_min)` with `height_range = [z_min, z_max]` chosen so that the
//! lowest region height is value 1 and the highest 65535 (a flat scene spans 1 cm), i.e. the
//! quantisation step is `(z_hi − z_lo)/65534`. The map covers the regions' bounding box plus two
//! pixels on every side.

use std::path::Path;

use serde_json::{json, Value};

use crate::error::PlannerError;
use crate::scenario::region::Region;

/// Smallest and largest accepted resolution (m per pixel).
pub const RESOLUTION_RANGE: [f64; 2] = [0.001, 0.1];
/// Largest accepted number of pixels.
pub const MAX_PIXELS: u64 = 25_000_000;

/// A rasterised height map.
#[derive(Debug, Clone, PartialEq)]
pub struct Heightmap {
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Metres per pixel.
    pub resolution: f64,
    /// Lower-left corner of the bottom-left pixel `[x₀, y₀]`.
    pub origin: [f64; 2],
    /// `[z_min, z_max]`: the heights of values 0 and 65535.
    pub height_range: [f64; 2],
    /// Pixel values, row-major, row 0 at the top; 0 = no ground.
    pub pixels: Vec<u16>,
}

impl Heightmap {
    /// Rasterises `regions` at `resolution` m per pixel.
    pub fn rasterise(regions: &[Region], resolution: f64) -> Result<Heightmap, PlannerError> {
        let [lo, hi] = RESOLUTION_RANGE;
        if !(resolution.is_finite() && resolution >= lo && resolution <= hi) {
            return Err(PlannerError::InvalidField {
                field: "resolution".into(),
                message: format!("{resolution} m per pixel is out of range [{lo}, {hi}]"),
            });
        }
        if regions.is_empty() {
            return Err(PlannerError::InvalidField {
                field: "regions".into(),
                message: "no regions to rasterise".into(),
            });
        }
        let (b, z_lo, z_hi) = bounds(regions);
        let round = |x: f64| (x * 1e7).round() / 1e7;
        let origin = [
            round(b[0] - 2.0 * resolution),
            round(b[2] - 2.0 * resolution),
        ];
        let w = ((b[1] - origin[0]) / resolution).ceil() as u64 + 2;
        let h = ((b[3] - origin[1]) / resolution).ceil() as u64 + 2;
        if w * h > MAX_PIXELS {
            return Err(PlannerError::InvalidField {
                field: "resolution".into(),
                message: format!("{resolution} m per pixel gives a {w} × {h} image, more than {MAX_PIXELS} pixels"),
            });
        }
        let span = if z_hi - z_lo < 1e-6 {
            0.01
        } else {
            z_hi - z_lo
        };
        let height_range = [z_lo - span / 65534.0, z_lo + span];
        let (w, h) = (w as usize, h as usize);
        let best = top_heights(regions, origin, resolution, w, h);
        let pixels = best
            .iter()
            .map(|&z| {
                if z == f64::NEG_INFINITY {
                    0
                } else {
                    (1.0 + ((z - z_lo) / span * 65534.0).round()).clamp(1.0, 65535.0) as u16
                }
            })
            .collect();
        Ok(Heightmap {
            width: w as u32,
            height: h as u32,
            resolution,
            origin,
            height_range,
            pixels,
        })
    }

    /// The height of pixel value `v` (`None` for 0, no ground).
    pub fn value_height(&self, v: u16) -> Option<f64> {
        (v != 0).then(|| {
            let [a, b] = self.height_range;
            a + f64::from(v) / 65535.0 * (b - a)
        })
    }

    /// The pixel `(column, row)` whose square holds `(x, y)`, if inside the image.
    pub fn pixel_of(&self, x: f64, y: f64) -> Option<(u32, u32)> {
        let c = ((x - self.origin[0]) / self.resolution).floor();
        let j = ((y - self.origin[1]) / self.resolution).floor();
        if c < 0.0 || j < 0.0 || c >= f64::from(self.width) || j >= f64::from(self.height) {
            return None;
        }
        Some((c as u32, self.height - 1 - j as u32))
    }

    /// The value at `(column, row)` (0 outside the image).
    pub fn value(&self, col: u32, row: u32) -> u16 {
        if col >= self.width || row >= self.height {
            return 0;
        }
        self.pixels[row as usize * self.width as usize + col as usize]
    }

    /// Writes the map as a 16-bit grayscale PNG.
    pub fn write_png(&self, path: &Path) -> Result<(), PlannerError> {
        let io = |message: String| PlannerError::Io {
            path: path.display().to_string(),
            message,
        };
        let img = image::ImageBuffer::<image::Luma<u16>, Vec<u16>>::from_raw(
            self.width,
            self.height,
            self.pixels.clone(),
        )
        .ok_or_else(|| io("pixel buffer does not match the image size".into()))?;
        img.save_with_format(path, image::ImageFormat::Png)
            .map_err(|e| io(e.to_string()))
    }

    /// The scenario's `"terrain"` object for this map stored as `png_name`.
    pub fn terrain_json(&self, png_name: &str) -> Value {
        json!({
            "heightmap": png_name,
            "resolution": self.resolution,
            "origin": self.origin,
            "height_range": self.height_range,
            "nodata": 0,
        })
    }
}

/// The bounding box `[x_lo, x_hi, y_lo, y_hi]` of the regions' vertices and their lowest and
/// highest `z`.
fn bounds(regions: &[Region]) -> ([f64; 4], f64, f64) {
    let mut b = [
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ];
    let (mut z_lo, mut z_hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for r in regions {
        for v in r.vertices() {
            b[0] = b[0].min(v[0]);
            b[1] = b[1].max(v[0]);
            b[2] = b[2].min(v[1]);
            b[3] = b[3].max(v[1]);
            z_lo = z_lo.min(v[2]);
            z_hi = z_hi.max(v[2]);
        }
    }
    (b, z_lo, z_hi)
}

/// The highest region surface at the centre of every pixel of the `w × h` image (row 0 at the
/// top; `−∞` where no region covers the centre).
fn top_heights(
    regions: &[Region],
    origin: [f64; 2],
    resolution: f64,
    w: usize,
    h: usize,
) -> Vec<f64> {
    let mut best = vec![f64::NEG_INFINITY; w * h];
    for r in regions {
        let [x0, x1, y0, y1] = r.xy_bounds();
        let c0 = (((x0 - origin[0]) / resolution).floor().max(0.0)) as usize;
        let c1 = ((((x1 - origin[0]) / resolution).ceil()) as usize).min(w);
        // Rows from the bottom: j = h − 1 − row.
        let j0 = (((y0 - origin[1]) / resolution).floor().max(0.0)) as usize;
        let j1 = ((((y1 - origin[1]) / resolution).ceil()) as usize).min(h);
        for j in j0..j1 {
            let y = origin[1] + (j as f64 + 0.5) * resolution;
            for c in c0..c1 {
                let x = origin[0] + (c as f64 + 0.5) * resolution;
                if r.contains_xy(x, y) {
                    let z = r.height_at(x, y);
                    let k = (h - 1 - j) * w + c;
                    if z > best[k] {
                        best[k] = z;
                    }
                }
            }
        }
    }
    best
}

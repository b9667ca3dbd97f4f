//! Height maps: a regular grid of heights (m) with unknown cells, loaded from a grayscale PNG, a
//! NumPy `.npy` array or a CSV table.
//!
//! Grid convention (one for every format once loaded): cell `(i, j)` is column `i` (x) and row
//! `j` (y), row 0 at the smallest y; `origin` is the lower-left corner of cell `(0, 0)`, so cell
//! `(i, j)` covers `[x₀ + i·res, x₀ + (i+1)·res] × [y₀ + j·res, y₀ + (j+1)·res]` and its height is
//! the height at its centre. Unknown cells hold NaN.
//!
//! - PNG (ROS `map_server` convention): 8- or 16-bit grayscale; image rows run from the top
//!   (largest y) down, so image row `r` is grid row `height − 1 − r`; a pixel value `v` maps to
//!   `z_min + v / v_max · (z_max − z_min)` with `v_max` = 255 or 65535. Decoding is the `image`
//!   crate's.
//! - `.npy`: a 2-D float32 / float64 array (C or Fortran order), `a[j][i]` = height of cell
//!   `(i, j)` (row 0 = smallest y); the header is parsed by hand (see `NpyHeader`: the `npyz`
//!   crate would drag in a `pest` parser whose build features force HiGHS to recompile).
//! - CSV: one grid row per line, row 0 first (smallest y), values separated by commas;
//!   `nan` or an empty field is unknown. Parsed by hand: the format is a plain numeric table.
//!
//! A raw value equal to `nodata` (the pixel value for PNG, the height for `.npy` / CSV) is
//! unknown. Maps are bounded by [`MAX_PIXELS`] cells, checked before any pixel data is decoded.

use std::path::Path;

use crate::error::PlannerError;
use crate::scenario::json as js;

/// Largest accepted number of cells of a height map.
pub const MAX_PIXELS: usize = 4_000_000;

/// A height map on a regular grid (module docs give the convention).
#[derive(Debug, Clone, PartialEq)]
pub struct HeightMap {
    width: usize,
    height: usize,
    resolution: f64,
    origin: [f64; 2],
    z: Vec<f64>,
}

impl HeightMap {
    /// A map of `width` columns (x) by `height` rows (y); `heights[j * width + i]` is the height
    /// of cell `(i, j)`, NaN = unknown. Errors (at `field`) for an empty or oversized grid, a
    /// length mismatch, a non-positive resolution, an infinite height or a bad origin.
    pub fn new(
        width: usize,
        height: usize,
        resolution: f64,
        origin: [f64; 2],
        heights: Vec<f64>,
    ) -> Result<HeightMap, PlannerError> {
        Self::new_at("heightmap", width, height, resolution, origin, heights)
    }

    pub(crate) fn new_at(
        field: &str,
        width: usize,
        height: usize,
        resolution: f64,
        origin: [f64; 2],
        heights: Vec<f64>,
    ) -> Result<HeightMap, PlannerError> {
        check_size(field, width, height)?;
        if heights.len() != width * height {
            return Err(js::invalid(
                field,
                format!(
                    "{} heights given for a {width} x {height} grid",
                    heights.len()
                ),
            ));
        }
        js::check_positive(resolution, &js::join(field, "resolution"))?;
        for (k, &o) in origin.iter().enumerate() {
            js::check_coordinate(o, &js::index(&js::join(field, "origin"), k))?;
        }
        for (k, &h) in heights.iter().enumerate() {
            if h.is_infinite() || h.abs() > js::MAX_COORDINATE {
                return Err(js::invalid(
                    field,
                    format!(
                        "cell ({}, {}) has height {h} (finite heights, |z| <= {:e} m, or NaN = unknown)",
                        k % width,
                        k / width,
                        js::MAX_COORDINATE
                    ),
                ));
            }
        }
        let far = [
            origin[0] + width as f64 * resolution,
            origin[1] + height as f64 * resolution,
        ];
        for (k, &c) in far.iter().enumerate() {
            js::check_coordinate(c, &js::index(&js::join(field, "origin"), k))
                .map_err(|_| js::invalid(field, "the map extends beyond the coordinate range"))?;
        }
        Ok(HeightMap {
            width,
            height,
            resolution,
            origin,
            z: heights,
        })
    }

    /// Number of columns (cells along x).
    pub fn width(&self) -> usize {
        self.width
    }

    /// Number of rows (cells along y).
    pub fn height(&self) -> usize {
        self.height
    }

    /// Cell size (m).
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// Lower-left corner `[x₀, y₀]` of cell `(0, 0)`.
    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }

    /// The heights, row-major, row 0 at the smallest y (NaN = unknown).
    pub fn heights(&self) -> &[f64] {
        &self.z
    }

    /// Height of cell `(i, j)` (NaN if unknown).
    ///
    /// # Panics
    /// If `i >= width` or `j >= height`.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.z[j * self.width + i]
    }

    /// Centre `[x, y]` of cell `(i, j)`.
    pub fn cell_center(&self, i: usize, j: usize) -> [f64; 2] {
        [
            self.origin[0] + (i as f64 + 0.5) * self.resolution,
            self.origin[1] + (j as f64 + 0.5) * self.resolution,
        ]
    }

    /// The cell containing `(x, y)`, if it is on the map.
    pub fn cell_at(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let fi = ((x - self.origin[0]) / self.resolution).floor();
        let fj = ((y - self.origin[1]) / self.resolution).floor();
        if !(fi >= 0.0 && fj >= 0.0) || fi >= self.width as f64 || fj >= self.height as f64 {
            return None;
        }
        Some((fi as usize, fj as usize))
    }

    /// Height of the cell under `(x, y)`; `None` off the map or on an unknown cell.
    pub fn height_at(&self, x: f64, y: f64) -> Option<f64> {
        let (i, j) = self.cell_at(x, y)?;
        Some(self.get(i, j)).filter(|z| z.is_finite())
    }

    /// Smallest and largest known height, if any cell is known.
    pub fn height_span(&self) -> Option<(f64, f64)> {
        self.z
            .iter()
            .filter(|z| z.is_finite())
            .fold(None, |acc, &z| match acc {
                None => Some((z, z)),
                Some((lo, hi)) => Some((lo.min(z), hi.max(z))),
            })
    }

    /// Loads `path` by its extension (`.png`, `.npy`, `.csv`); errors are reported at `field`.
    /// `height_range` is required for PNG and ignored otherwise; `nodata` marks unknown values.
    pub fn load(
        path: &Path,
        field: &str,
        resolution: f64,
        origin: [f64; 2],
        height_range: Option<[f64; 2]>,
        nodata: Option<f64>,
    ) -> Result<HeightMap, PlannerError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let (w, h, mut z) = match ext.as_deref() {
            Some("png") => {
                let range = height_range.ok_or_else(|| {
                    js::invalid(
                        field,
                        "a PNG height map needs \"height_range\": [z_min, z_max]",
                    )
                })?;
                read_png(path, field, range, nodata)?
            }
            Some("npy") => read_npy(path, field)?,
            Some("csv") => read_csv(path, field)?,
            _ => {
                return Err(js::invalid(
                    &js::join(field, "heightmap"),
                    format!(
                        "{}: unknown height-map format (expected .png, .npy or .csv)",
                        path.display()
                    ),
                ))
            }
        };
        if !matches!(ext.as_deref(), Some("png")) {
            if let Some(nd) = nodata {
                for v in z.iter_mut() {
                    if *v == nd {
                        *v = f64::NAN;
                    }
                }
            }
        }
        HeightMap::new_at(&js::join(field, "heightmap"), w, h, resolution, origin, z).map_err(|e| {
            match e {
                PlannerError::InvalidField { field: f, message } => PlannerError::InvalidField {
                    field: f,
                    message: format!("{}: {message}", path.display()),
                },
                other => other,
            }
        })
    }
}

fn check_size(field: &str, width: usize, height: usize) -> Result<(), PlannerError> {
    if width == 0 || height == 0 {
        return Err(js::invalid(
            field,
            format!("the height map is empty ({width} x {height} cells)"),
        ));
    }
    match width.checked_mul(height) {
        Some(n) if n <= MAX_PIXELS => Ok(()),
        _ => Err(js::invalid(
            field,
            format!(
                "the height map has {width} x {height} cells, more than the limit of {MAX_PIXELS}; \
                 downsample it"
            ),
        )),
    }
}

fn io_error(path: &Path, e: impl std::fmt::Display) -> PlannerError {
    PlannerError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

fn format_error(path: &Path, field: &str, message: impl std::fmt::Display) -> PlannerError {
    js::invalid(
        &js::join(field, "heightmap"),
        format!("{}: {message}", path.display()),
    )
}

type Grid = (usize, usize, Vec<f64>);

fn read_png(
    path: &Path,
    field: &str,
    [z_min, z_max]: [f64; 2],
    nodata: Option<f64>,
) -> Result<Grid, PlannerError> {
    let rpath = js::join(field, "height_range");
    if !(z_max > z_min) {
        return Err(js::invalid(
            &rpath,
            format!("z_max must be > z_min, found [{z_min}, {z_max}]"),
        ));
    }
    let bytes = std::fs::read(path).map_err(|e| io_error(path, e))?;
    let mut reader = image::ImageReader::new(std::io::Cursor::new(&bytes));
    reader.set_format(image::ImageFormat::Png);
    let (w, h) = reader
        .into_dimensions()
        .map_err(|e| format_error(path, field, format!("not a readable PNG: {e}")))?;
    check_size(&js::join(field, "heightmap"), w as usize, h as usize)?;
    let mut reader = image::ImageReader::new(std::io::Cursor::new(&bytes));
    reader.set_format(image::ImageFormat::Png);
    let img = reader
        .decode()
        .map_err(|e| format_error(path, field, format!("not a readable PNG: {e}")))?;
    let (w, h) = (img.width() as usize, img.height() as usize);
    let (raw, vmax): (Vec<f64>, f64) = match img {
        image::DynamicImage::ImageLuma8(b) => {
            (b.into_raw().into_iter().map(f64::from).collect(), 255.0)
        }
        image::DynamicImage::ImageLuma16(b) => {
            (b.into_raw().into_iter().map(f64::from).collect(), 65535.0)
        }
        other => {
            return Err(format_error(
                path,
                field,
                format!(
                    "expected an 8- or 16-bit grayscale PNG, found {:?}",
                    other.color()
                ),
            ))
        }
    };
    let mut z = vec![f64::NAN; w * h];
    for r in 0..h {
        let j = h - 1 - r;
        for i in 0..w {
            let v = raw[r * w + i];
            if nodata != Some(v) {
                z[j * w + i] = z_min + v / vmax * (z_max - z_min);
            }
        }
    }
    Ok((w, h, z))
}

/// The `.npy` header, parsed by hand: the format is a magic string, a version, a length and a
/// Python dict literal with three keys, and the one crate that reads it (`npyz`) brings a `pest`
/// parser whose host-side features force the HiGHS C++ build to recompile.
struct NpyHeader {
    little_endian: bool,
    bytes: usize,
    fortran: bool,
    shape: Vec<usize>,
    data_offset: usize,
}

fn npy_header(bytes: &[u8]) -> Result<NpyHeader, String> {
    if bytes.len() < 10 || &bytes[..6] != b"\x93NUMPY" {
        return Err("not a .npy file (no \\x93NUMPY magic)".into());
    }
    let (len, start) = match bytes[6] {
        1 => (u16::from_le_bytes([bytes[8], bytes[9]]) as usize, 10usize),
        2 | 3 if bytes.len() >= 12 => (
            u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
            12,
        ),
        v => return Err(format!("unsupported .npy version {v}")),
    };
    let end = start
        .checked_add(len)
        .filter(|&e| e <= bytes.len())
        .ok_or("truncated header")?;
    let text = std::str::from_utf8(&bytes[start..end]).map_err(|_| "header is not text")?;
    let field = |key: &str| -> Result<&str, String> {
        let k = text
            .find(&format!("'{key}'"))
            .ok_or(format!("header has no '{key}'"))?;
        let rest = &text[k + key.len() + 2..];
        let colon = rest
            .find(':')
            .ok_or(format!("header: '{key}' has no value"))?;
        Ok(rest[colon + 1..].trim_start())
    };
    let descr = field("descr")?;
    let descr = descr
        .strip_prefix('\'')
        .and_then(|d| d.split('\'').next())
        .ok_or("header: 'descr' is not a string")?;
    let (little_endian, bytes_per) = match descr {
        "<f4" | "|f4" => (true, 4),
        "<f8" | "|f8" => (true, 8),
        ">f4" => (false, 4),
        ">f8" => (false, 8),
        other => {
            return Err(format!(
                "expected a float32 or float64 array, found dtype {other:?}"
            ))
        }
    };
    let fortran = match field("fortran_order")? {
        f if f.starts_with("True") => true,
        f if f.starts_with("False") => false,
        _ => return Err("header: 'fortran_order' is not True or False".into()),
    };
    let shape = field("shape")?;
    let shape = shape
        .strip_prefix('(')
        .and_then(|s| s.split(')').next())
        .ok_or("header: 'shape' is not a tuple")?;
    let shape = shape
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| {
            s.parse::<usize>()
                .map_err(|_| format!("header: bad dimension {s:?}"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(NpyHeader {
        little_endian,
        bytes: bytes_per,
        fortran,
        shape,
        data_offset: end,
    })
}

fn read_npy(path: &Path, field: &str) -> Result<Grid, PlannerError> {
    let bytes = std::fs::read(path).map_err(|e| io_error(path, e))?;
    let hd = npy_header(&bytes).map_err(|m| format_error(path, field, m))?;
    if hd.shape.len() != 2 {
        return Err(format_error(
            path,
            field,
            format!(
                "expected a 2-D array, found shape {:?} ({} dimensions)",
                hd.shape,
                hd.shape.len()
            ),
        ));
    }
    let (rows, cols) = (hd.shape[0], hd.shape[1]);
    check_size(&js::join(field, "heightmap"), cols, rows)?;
    let data = &bytes[hd.data_offset..];
    let n = rows * cols;
    if data.len() != n * hd.bytes {
        return Err(format_error(
            path,
            field,
            format!(
                "{} data bytes for shape {:?} of {}-byte floats (expected {})",
                data.len(),
                hd.shape,
                hd.bytes,
                n * hd.bytes
            ),
        ));
    }
    let value = |k: usize| -> f64 {
        let b = &data[k * hd.bytes..(k + 1) * hd.bytes];
        if hd.bytes == 4 {
            let a = [b[0], b[1], b[2], b[3]];
            f64::from(if hd.little_endian {
                f32::from_le_bytes(a)
            } else {
                f32::from_be_bytes(a)
            })
        } else {
            let a = [b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]];
            if hd.little_endian {
                f64::from_le_bytes(a)
            } else {
                f64::from_be_bytes(a)
            }
        }
    };
    let mut z = vec![0.0; n];
    for j in 0..rows {
        for i in 0..cols {
            z[j * cols + i] = if hd.fortran {
                value(i * rows + j)
            } else {
                value(j * cols + i)
            };
        }
    }
    Ok((cols, rows, z))
}

fn read_csv(path: &Path, field: &str) -> Result<Grid, PlannerError> {
    let meta = std::fs::metadata(path).map_err(|e| io_error(path, e))?;
    // A cell needs at least two bytes ("0,"): a larger file cannot fit the pixel bound.
    if meta.len() > (MAX_PIXELS as u64) * 64 {
        return Err(format_error(
            path,
            field,
            format!(
                "the file is {} bytes, too large for a height map of at most {MAX_PIXELS} cells",
                meta.len()
            ),
        ));
    }
    let text = std::fs::read_to_string(path).map_err(|e| io_error(path, e))?;
    let mut z = Vec::new();
    let mut cols = 0usize;
    let mut rows = 0usize;
    for (ln, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let before = z.len();
        for (c, item) in line.split(',').enumerate() {
            let item = item.trim();
            let v = if item.is_empty() || item.eq_ignore_ascii_case("nan") {
                f64::NAN
            } else {
                item.parse::<f64>().map_err(|_| {
                    format_error(
                        path,
                        field,
                        format!(
                            "line {}, column {}: {item:?} is not a number",
                            ln + 1,
                            c + 1
                        ),
                    )
                })?
            };
            z.push(v);
            if z.len() > MAX_PIXELS {
                return Err(format_error(
                    path,
                    field,
                    format!("more than the limit of {MAX_PIXELS} cells"),
                ));
            }
        }
        let n = z.len() - before;
        if rows == 0 {
            cols = n;
        } else if n != cols {
            return Err(format_error(
                path,
                field,
                format!("line {}: {n} values, but the first row has {cols}", ln + 1),
            ));
        }
        rows += 1;
    }
    Ok((cols, rows, z))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_lookup_follows_the_origin_convention() {
        let m = HeightMap::new(3, 2, 0.5, [1.0, -1.0], vec![0., 1., 2., 3., 4., 5.]).unwrap();
        assert_eq!(m.cell_center(0, 0), [1.25, -0.75]);
        assert_eq!(m.cell_at(1.26, -0.74), Some((0, 0)));
        assert_eq!(m.cell_at(2.4, -0.1), Some((2, 1)));
        assert_eq!(m.height_at(2.4, -0.1), Some(5.0));
        assert_eq!(m.cell_at(2.6, 0.0), None);
        assert_eq!(m.cell_at(0.99, 0.0), None);
        assert_eq!(m.height_span(), Some((0.0, 5.0)));
    }

    #[test]
    fn bad_grids_are_rejected_with_the_reason() {
        let e = HeightMap::new(0, 2, 0.5, [0.0, 0.0], vec![]).unwrap_err();
        assert!(e.to_string().contains("empty"), "{e}");
        let e = HeightMap::new(2, 2, 0.5, [0.0, 0.0], vec![0.0; 3]).unwrap_err();
        assert!(e.to_string().contains("3 heights"), "{e}");
        let e = HeightMap::new(2, 1, 0.0, [0.0, 0.0], vec![0.0; 2]).unwrap_err();
        assert!(e.to_string().contains("resolution"), "{e}");
        let e = HeightMap::new(2, 1, 0.1, [0.0, 0.0], vec![0.0, f64::INFINITY]).unwrap_err();
        assert!(e.to_string().contains("cell (1, 0)"), "{e}");
        let e = HeightMap::new(2001, 2001, 0.1, [0.0, 0.0], vec![]).unwrap_err();
        assert!(e.to_string().contains("limit of 4000000"), "{e}");
    }

    fn npy(descr: &str, fortran: bool, shape: &str, data: &[u8]) -> Vec<u8> {
        let mut h = format!(
            "{{'descr': '{descr}', 'fortran_order': {}, 'shape': {shape}, }}",
            if fortran { "True" } else { "False" }
        );
        while (10 + h.len() + 1) % 64 != 0 {
            h.push(' ');
        }
        h.push('\n');
        let mut b = b"\x93NUMPY\x01\x00".to_vec();
        b.extend_from_slice(&(h.len() as u16).to_le_bytes());
        b.extend_from_slice(h.as_bytes());
        b.extend_from_slice(data);
        b
    }

    #[test]
    fn npy_headers_float32_fortran_and_errors() {
        let dir = std::env::temp_dir().join(format!("strider-npy-unit-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        // 2 rows x 3 columns, float32 little endian, Fortran order: column-major data.
        let vals: [f32; 6] = [0.0, 3.0, 1.0, 4.0, 2.0, 5.0];
        let data: Vec<u8> = vals.iter().flat_map(|v| v.to_le_bytes()).collect();
        let p = dir.join("f.npy");
        std::fs::write(&p, npy("<f4", true, "(2, 3)", &data)).unwrap();
        let (w, h, z) = read_npy(&p, "terrain").unwrap();
        assert_eq!((w, h), (3, 2));
        assert_eq!(z, vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0]);
        // big-endian float64, C order
        let data: Vec<u8> = [1.5f64, -2.0]
            .iter()
            .flat_map(|v| v.to_be_bytes())
            .collect();
        std::fs::write(&p, npy(">f8", false, "(1, 2)", &data)).unwrap();
        assert_eq!(read_npy(&p, "terrain").unwrap().2, vec![1.5, -2.0]);
        for (descr, shape, data, want) in [
            ("<i4", "(1, 1)", vec![0u8; 4], "float32 or float64"),
            ("<f8", "(2,)", vec![0u8; 16], "2-D array"),
            ("<f8", "(2, 2)", vec![0u8; 8], "8 data bytes"),
        ] {
            std::fs::write(&p, npy(descr, false, shape, &data)).unwrap();
            let e = read_npy(&p, "terrain").unwrap_err().to_string();
            assert!(e.contains(want) && e.contains("terrain.heightmap"), "{e}");
        }
        std::fs::write(&p, b"\x93NUMPY\x01\x00\xff\xff{").unwrap();
        assert!(read_npy(&p, "terrain")
            .unwrap_err()
            .to_string()
            .contains("truncated"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}

//! Terrain from a height map: plane segmentation and convex inner approximation into safe regions
//! (FORMULATION.md §2.3 S13 regions, extracted instead of typed).
//!
//! The design follows ETH's `convex_plane_decomposition` (leggedrobotics, `plane_segmentation/`):
//!
//! 1. **local plane fit** on a `window × window` sliding window per cell ([`HeightMap`] cells;
//!    clipped at the border, unknown cells left out): least squares `z = a·dx + b·dy + c`, its
//!    upward normal and its RMS residual (the roughness);
//! 2. **traversability**: slope `acos n_z ≤ max_slope_deg` and roughness `≤ max_roughness`;
//! 3. **segments**: connected components (4-connectivity, `imageproc`) of traversable cells; a
//!    component that is not one plane (RMS residual of its own fit above `max_roughness`, e.g. a
//!    floor running into a ramp) is split by region growing on the local normals (within
//!    `merge_angle_deg` of the seed cell's normal);
//! 4. **regrowth and plane**: each segment takes back up to `⌊window/2⌋` rings of known cells
//!    within `max_roughness` of its plane (the band the window made rough beside an edge), and its
//!    plane is the least-squares fit over all its cells;
//! 5. **contours** (`imageproc`, Suzuki–Abe) through the cell centres, simplified and shrunk by
//!    `foot_margin` (`geo`: Ramer–Douglas–Peucker, buffer);
//! 6. **convex inner approximation** (hand-written, see [`convex`](self) docs): ear-clipping
//!    triangulation merged by Hertel–Mehlhorn into convex pieces that tile the shrunk polygon;
//!    pieces under `min_area` are dropped, at most `max_regions` (the largest) are kept;
//! 7. **regions**: each piece lifted onto its segment's plane, named `terrain-<segment>-<piece>`,
//!    and validated by [`Region::new`] (planar, convex, counter-clockwise, `n_z > 0`).
//!
//! A scenario gives a height map as `"terrain"` (format and defaults: `scenarios/README.md`);
//! the loader resolves it into ordinary regions with [`TerrainSpec::from_value`] and
//! [`TerrainSpec::regions`].

mod convex;
mod heightmap;
mod segment;
mod settings;

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::error::PlannerError;
use crate::scenario::json::{self as js, Obj};
use crate::scenario::region::Region;

pub use heightmap::{HeightMap, MAX_PIXELS};
pub use settings::TerrainSettings;

/// A scenario's `"terrain"` object: where the height map is, how to read it, how to segment it.
#[derive(Debug, Clone, PartialEq)]
pub struct TerrainSpec {
    /// The height-map file (resolved against the scenario's directory).
    pub heightmap: PathBuf,
    /// Cell size (m).
    pub resolution: f64,
    /// Lower-left corner of the bottom-left cell `[x₀, y₀]`.
    pub origin: [f64; 2],
    /// `[z_min, z_max]` of a PNG's value range 0..max (required for PNG, unused otherwise).
    pub height_range: Option<[f64; 2]>,
    /// Raw value (pixel value, or height for `.npy` / CSV) meaning unknown.
    pub nodata: Option<f64>,
    /// Segmentation settings.
    pub settings: TerrainSettings,
    path: String,
}

const TERRAIN_KEYS: &[&str] = &[
    "heightmap",
    "resolution",
    "origin",
    "height_range",
    "nodata",
    "max_slope_deg",
    "max_roughness",
    "window",
    "foot_margin",
    "min_area",
    "merge_angle_deg",
    "max_regions",
];

impl TerrainSpec {
    /// Reads the `"terrain"` object `v` found at JSON path `path`; a relative `heightmap` is
    /// resolved against `base_dir` (the scenario file's directory; the current directory if
    /// `None`). Errors name the field (`terrain.resolution: must be > 0, found 0`).
    pub fn from_value(
        v: &Value,
        path: &str,
        base_dir: Option<&Path>,
    ) -> Result<TerrainSpec, PlannerError> {
        let o = Obj::new(v, path, TERRAIN_KEYS)?;
        let file = js::name(o.req("heightmap")?, &o.path_of("heightmap"))?;
        let heightmap = match base_dir {
            Some(d) if Path::new(&file).is_relative() => d.join(&file),
            _ => PathBuf::from(&file),
        };
        let resolution = js::positive(o.req("resolution")?, &o.path_of("resolution"))?;
        let origin = js::point::<2>(o.req("origin")?, &o.path_of("origin"))?;
        let height_range = o
            .opt("height_range")
            .map(|v| js::point::<2>(v, &o.path_of("height_range")))
            .transpose()?;
        let nodata = o
            .opt("nodata")
            .map(|v| js::number(v, &o.path_of("nodata")))
            .transpose()?;
        let d = TerrainSettings::default();
        let num = |k: &str, dflt: f64| -> Result<f64, PlannerError> {
            o.opt(k).map_or(Ok(dflt), |v| js::number(v, &o.path_of(k)))
        };
        let int = |k: &str, dflt: usize| -> Result<usize, PlannerError> {
            o.opt(k).map_or(Ok(dflt), |v| {
                let n = js::integer(v, &o.path_of(k))?;
                usize::try_from(n)
                    .map_err(|_| js::invalid(&o.path_of(k), format!("{n} is too large")))
            })
        };
        let settings = TerrainSettings {
            max_slope_deg: num("max_slope_deg", d.max_slope_deg)?,
            max_roughness: num("max_roughness", d.max_roughness)?,
            window: int("window", d.window)?,
            foot_margin: num("foot_margin", d.foot_margin)?,
            min_area: num("min_area", d.min_area)?,
            merge_angle_deg: num("merge_angle_deg", d.merge_angle_deg)?,
            max_regions: int("max_regions", d.max_regions)?,
        };
        settings.validate(path)?;
        Ok(TerrainSpec {
            heightmap,
            resolution,
            origin,
            height_range,
            nodata,
            settings,
            path: path.to_owned(),
        })
    }

    /// Loads the height map (errors at `terrain.heightmap`, `terrain.height_range`, ...).
    pub fn load(&self) -> Result<HeightMap, PlannerError> {
        HeightMap::load(
            &self.heightmap,
            &self.path,
            self.resolution,
            self.origin,
            self.height_range,
            self.nodata,
        )
    }

    /// Loads the height map and extracts its regions.
    pub fn regions(&self) -> Result<Vec<Region>, PlannerError> {
        let map = self.load()?;
        Ok(extract(&map, &self.settings)?.regions)
    }
}

/// One planar segment of the map.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// Number of cells (after regrowth).
    pub cells: usize,
    /// Upward unit normal of its least-squares plane.
    pub normal: [f64; 3],
    /// RMS residual (m) of the cells from that plane.
    pub rms: f64,
    /// Indices into [`Extraction::regions`] of its convex pieces.
    pub regions: Vec<usize>,
}

/// The outcome of [`extract`].
#[derive(Debug, Clone, PartialEq)]
pub struct Extraction {
    /// The safe regions, segment by segment, largest piece first within a segment.
    pub regions: Vec<Region>,
    /// The planar segments (including those whose pieces were all dropped).
    pub segments: Vec<Segment>,
    /// Traversable cells (step 2).
    pub traversable_cells: usize,
    /// Unknown cells.
    pub unknown_cells: usize,
    /// Pieces dropped because more than `max_regions` were found.
    pub dropped_over_limit: usize,
}

/// Segments `map` and returns its convex safe regions (steps 1–7 of the module docs). Errors if
/// the settings are invalid or no region survives.
pub fn extract(map: &HeightMap, settings: &TerrainSettings) -> Result<Extraction, PlannerError> {
    settings.validate("terrain")?;
    let seg = segment::segment(map, settings);
    let mut pieces: Vec<(usize, Vec<[f64; 2]>)> = Vec::new();
    let mut segments: Vec<Segment> = Vec::with_capacity(seg.planes.len());
    let cell_area = map.resolution() * map.resolution();
    for (k, plane) in seg.planes.iter().enumerate() {
        segments.push(Segment {
            cells: seg.cells[k],
            normal: plane.normal(),
            rms: plane.rms,
            regions: Vec::new(),
        });
        if (seg.cells[k] as f64) * cell_area < settings.min_area {
            continue;
        }
        for p in convex::convex_pieces(
            map,
            &seg.labels,
            k as u32 + 1,
            settings.foot_margin,
            settings.min_area,
        ) {
            pieces.push((k, p));
        }
    }
    let mut dropped_over_limit = 0;
    if pieces.len() > settings.max_regions {
        let mut order: Vec<usize> = (0..pieces.len()).collect();
        let area = |p: &[[f64; 2]]| -> f64 {
            let n = p.len();
            (0..n)
                .map(|i| p[i][0] * p[(i + 1) % n][1] - p[i][1] * p[(i + 1) % n][0])
                .sum::<f64>()
                .abs()
        };
        order.sort_by(|&a, &b| area(&pieces[b].1).total_cmp(&area(&pieces[a].1)));
        let mut keep = vec![false; pieces.len()];
        for &i in order.iter().take(settings.max_regions) {
            keep[i] = true;
        }
        dropped_over_limit = pieces.len() - settings.max_regions;
        let mut it = keep.into_iter();
        pieces.retain(|_| it.next().unwrap_or(false));
    }
    let mut regions = Vec::with_capacity(pieces.len());
    let mut count = vec![0usize; segments.len()];
    for (k, piece) in pieces {
        let plane = seg.planes[k];
        let vertices: Vec<[f64; 3]> = piece.iter().map(|&[x, y]| [x, y, plane.z(x, y)]).collect();
        let name = format!("terrain-{k}-{}", count[k]);
        // A sliver the validation rejects (degenerate after rounding) is not a usable region.
        if let Ok(r) = Region::new(name, vertices, None) {
            count[k] += 1;
            segments[k].regions.push(regions.len());
            regions.push(r);
        }
    }
    if regions.is_empty() {
        return Err(js::invalid(
            "terrain",
            format!(
                "no safe region found in the height map ({} of {} cells traversable, {} unknown; \
                 check resolution, height_range, max_slope_deg, max_roughness, foot_margin and min_area)",
                seg.traversable,
                map.width() * map.height(),
                seg.unknown
            ),
        ));
    }
    Ok(Extraction {
        regions,
        segments,
        traversable_cells: seg.traversable,
        unknown_cells: seg.unknown,
        dropped_over_limit,
    })
}

/// The regions in the scenario file's `regions` format (`[{name, vertices}]`).
pub fn regions_to_json(regions: &[Region]) -> Value {
    Value::Array(
        regions
            .iter()
            .map(|r| {
                serde_json::json!({
                    "name": r.name(),
                    "vertices": r.vertices().iter().map(|v| js::nums(v)).collect::<Vec<_>>(),
                })
            })
            .collect(),
    )
}

//! [`TerrainSettings`]: the parameters of the segmentation and of the convex decomposition, with
//! their defaults and checks.

use crate::error::PlannerError;
use crate::scenario::json as js;

/// Segmentation settings, with defaults for a foot of radius 0.02 m on maps of 5–10 mm cells.
#[derive(Debug, Clone, PartialEq)]
pub struct TerrainSettings {
    /// Largest slope of a traversable cell (deg): 30.
    pub max_slope_deg: f64,
    /// Largest RMS residual (m) of a traversable cell's window fit, of a segment's plane, and of a
    /// regrown cell from its segment's plane: 0.005.
    pub max_roughness: f64,
    /// Side of the sliding window, in cells (odd, 3 ≤ window ≤ 31): 5.
    pub window: usize,
    /// Inward offset of every region from its segment's boundary (m), the foot radius: 0.02.
    pub foot_margin: f64,
    /// Smallest area of a kept region (m²): 0.001.
    pub min_area: f64,
    /// Largest angle (deg) of a cell's normal from its segment's seed normal when a non-planar
    /// component is split: 5.
    pub merge_angle_deg: f64,
    /// Most regions kept (the largest by area): 64.
    pub max_regions: usize,
}

impl Default for TerrainSettings {
    fn default() -> Self {
        TerrainSettings {
            max_slope_deg: 30.0,
            max_roughness: 0.005,
            window: 5,
            foot_margin: 0.02,
            min_area: 0.001,
            merge_angle_deg: 5.0,
            max_regions: 64,
        }
    }
}

impl TerrainSettings {
    /// Checks the ranges; errors name the field below `path` (e.g. `terrain.window`).
    pub fn validate(&self, path: &str) -> Result<(), PlannerError> {
        let f = |k: &str| js::join(path, k);
        let s = self;
        if !(s.max_slope_deg > 0.0 && s.max_slope_deg < 90.0) {
            return Err(js::invalid(
                &f("max_slope_deg"),
                format!("must be in (0, 90), found {}", s.max_slope_deg),
            ));
        }
        js::check_positive(s.max_roughness, &f("max_roughness"))?;
        if s.window < 3 || s.window > 31 || s.window.is_multiple_of(2) {
            return Err(js::invalid(
                &f("window"),
                format!("must be odd and in 3..=31 cells, found {}", s.window),
            ));
        }
        js::check_finite(s.foot_margin, &f("foot_margin"))?;
        if s.foot_margin < 0.0 {
            return Err(js::invalid(
                &f("foot_margin"),
                format!("must be >= 0, found {}", s.foot_margin),
            ));
        }
        js::check_positive(s.min_area, &f("min_area"))?;
        if !(s.merge_angle_deg > 0.0 && s.merge_angle_deg < 90.0) {
            return Err(js::invalid(
                &f("merge_angle_deg"),
                format!("must be in (0, 90), found {}", s.merge_angle_deg),
            ));
        }
        if s.max_regions < 1 {
            return Err(js::invalid(&f("max_regions"), "must be >= 1, found 0"));
        }
        Ok(())
    }
}

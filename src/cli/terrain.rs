//! `strider terrain SCENARIO -o DIR`: the safe regions a scenario's height map resolves into.
//!
//! Writes `DIR/regions.json` — `{"regions": [...]}` in the scenario file's `regions` format, so it
//! can be pasted into a scenario — and `DIR/terrain.svg`, the height map with the regions drawn on
//! it, and prints one line per region (name, vertices, area, plane height at its centre, slope).
//! The scenario is validated first exactly as `strider plan` loads it.

use super::error::CliError;
use planner::scenario::Scenario;
use planner::terrain::{extract, regions_to_json, TerrainSpec};
use std::path::Path;

/// `strider terrain`.
pub fn terrain(path: &Path, out: &Path) -> Result<(), CliError> {
    let scenario = Scenario::from_file(path)?;
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::input(format!("{}: {e}", path.display())))?;
    let value: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| CliError::input(format!("{}: {e}", path.display())))?;
    let Some(tv) = value.get("terrain").filter(|v| !v.is_null()) else {
        return Err(CliError::input(format!(
            "{}: the scenario has no \"terrain\" field (nothing to extract)",
            path.display()
        )));
    };
    let base = path.parent().filter(|d| !d.as_os_str().is_empty());
    let spec = TerrainSpec::from_value(tv, "terrain", base)?;
    let map = spec.load()?;
    let ex = extract(&map, &spec.settings)?;
    std::fs::create_dir_all(out)
        .map_err(|e| CliError::failed(format!("{}: {e}", out.display())))?;
    let file = out.join("regions.json");
    let json = serde_json::to_string_pretty(&serde_json::json!({
        "regions": regions_to_json(&ex.regions)
    }))
    .map_err(|e| CliError::failed(format!("regions.json: {e}")))?;
    std::fs::write(&file, json)
        .map_err(|e| CliError::failed(format!("{}: {e}", file.display())))?;
    let svg = out.join("terrain.svg");
    crate::terrain_plot::write_terrain_svg(
        &map,
        &ex.regions,
        &format!("{}: height map and safe regions", scenario.name()),
        &svg,
    )
    .map_err(CliError::failed)?;
    out!(
        "{}: {} x {} cells of {} m, {} traversable, {} unknown; {} segment(s), {} region(s){}",
        spec.heightmap.display(),
        map.width(),
        map.height(),
        map.resolution(),
        ex.traversable_cells,
        ex.unknown_cells,
        ex.segments.len(),
        ex.regions.len(),
        if ex.dropped_over_limit > 0 {
            format!(
                " ({} more dropped: max_regions = {})",
                ex.dropped_over_limit, spec.settings.max_regions
            )
        } else {
            String::new()
        }
    );
    out!(
        "{:<16} {:>8} {:>10} {:>9} {:>9}",
        "region",
        "vertices",
        "area m²",
        "z m",
        "slope °"
    );
    for r in &ex.regions {
        let o = r.origin();
        out!(
            "{:<16} {:>8} {:>10.5} {:>9.4} {:>9.2}",
            r.name(),
            r.vertices().len(),
            r.area(),
            o[2],
            r.normal()[2].clamp(-1.0, 1.0).acos().to_degrees()
        );
    }
    out!("wrote {}", file.display());
    out!("wrote {}", svg.display());
    Ok(())
}

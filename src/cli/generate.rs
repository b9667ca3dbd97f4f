//! `strider generate FAMILY --seed N [--param k=v ...] [--robot R] -o scenario.json [--heightmap]`.
//!
//! Writes the scenario of `planner::generate` to the output file. With `--heightmap` the file
//! gets a `"terrain"` object instead of `"regions"` and the rasterised regions are written as a
//! 16-bit PNG beside it (same stem, `.png`), so both terrain inputs describe the same ground.
//! `strider generate --list` prints every family with its parameters, defaults and ranges.

use super::error::CliError;
use planner::generate::{families, generate, Params};
use planner::robot::Robot;
use std::path::Path;

/// Options of `strider generate`.
pub struct GenerateArgs<'a> {
    /// The family, or `None` with `list`.
    pub family: Option<&'a str>,
    /// The seed.
    pub seed: u64,
    /// `KEY=VALUE` pairs.
    pub params: &'a [String],
    /// `littledog` or `hexapod`.
    pub robot: &'a str,
    /// The scenario file to write.
    pub output: Option<&'a Path>,
    /// Write a PNG height map instead of regions.
    pub heightmap: bool,
    /// Height-map resolution (m per pixel).
    pub resolution: f64,
    /// Print the families and their parameters.
    pub list: bool,
}

/// Prints the families and their parameters.
fn list() {
    for f in families() {
        out!("{}: {}", f.name, f.summary);
        for p in f.all_params() {
            out!(
                "    {:<16} {} (default {}; {})",
                p.name,
                p.doc,
                p.default_text(),
                p.range_text()
            );
        }
    }
}

/// Runs `strider generate`.
pub fn run(a: &GenerateArgs<'_>) -> Result<(), CliError> {
    let Some(family) = a.family.filter(|_| !a.list) else {
        list();
        return Ok(());
    };
    let output = a.output.ok_or_else(|| {
        CliError::input("--output: missing (the scenario file to write, e.g. -o stairs.json)")
    })?;
    let robot = Robot::preset(a.robot).ok_or_else(|| {
        CliError::input(format!(
            "--robot: unknown robot {:?} ({})",
            a.robot,
            Robot::PRESETS.join(", ")
        ))
    })?;
    let params = Params::parse_pairs(a.params)?;
    let g = generate(family, a.seed, &params, &robot)?;
    let write = |path: &Path, text: &str| {
        std::fs::write(path, text)
            .map_err(|e| CliError::input(format!("cannot write {}: {e}", path.display())))
    };
    if a.heightmap {
        let map = g.heightmap(a.resolution)?;
        let stem = output.file_stem().and_then(|s| s.to_str()).ok_or_else(|| {
            CliError::input(format!("--output {}: no file name", output.display()))
        })?;
        let png_name = format!("{stem}.png");
        let png = output.with_file_name(&png_name);
        map.write_png(&png)?;
        let mut text = serde_json::to_string_pretty(&g.heightmap_json(&map, &png_name))
            .map_err(|e| CliError::failed(format!("cannot serialise the scenario: {e}")))?;
        text.push('\n');
        write(output, &text)?;
        eprintln!(
            "wrote {} and {} ({} × {} pixels at {} m): {} regions rasterised",
            output.display(),
            png.display(),
            map.width,
            map.height,
            map.resolution,
            g.scenario.regions().len()
        );
    } else {
        write(output, &g.to_json_string())?;
        eprintln!(
            "wrote {}: {} regions",
            output.display(),
            g.scenario.regions().len()
        );
    }
    let h = g.scenario.horizon();
    eprintln!(
        "  {} — witness walk {} blocks; horizon {} plan(s) of {} steps",
        g.scenario.description().unwrap_or(""),
        g.witness.len() - 1,
        h.plans,
        h.steps
    );
    Ok(())
}

//! Terrain from a height map (issue 9): the synthetic maps of `terrain_maps` (stairs, stepping
//! stones with a missing stone, a 15° ramp, a ±2 mm noisy floor, a narrow beam) segmented into
//! the expected regions — count, plane heights within 5 mm, normals within 2°, areas within 10%
//! of the true shrunk areas, no region across a step edge — and the PNG / `.npy` / CSV loaders,
//! the scenario's `"terrain"` field and its errors.

use crate::terrain_maps;

use planner::scenario::{Region, Scenario};
use planner::terrain::{extract, HeightMap, TerrainSettings, TerrainSpec};
use serde_json::json;
use terrain_maps::{Patch, Synth, RES};

fn angle_deg(a: [f64; 3], b: [f64; 3]) -> f64 {
    (a[0] * b[0] + a[1] * b[1] + a[2] * b[2])
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees()
}

fn centroid(r: &Region) -> [f64; 2] {
    let n = r.vertices().len() as f64;
    let s = r
        .vertices()
        .iter()
        .fold([0.0, 0.0], |s, v| [s[0] + v[0], s[1] + v[1]]);
    [s[0] / n, s[1] / n]
}

/// Every cell whose centre lies in `r` is known and within 5 mm of `r`'s plane: the region does
/// not reach across a step edge or over a void.
fn assert_region_on_map(synth: &Synth, r: &Region) {
    let m = &synth.map;
    let mut inside = 0;
    for j in 0..m.height() {
        for i in 0..m.width() {
            let [x, y] = m.cell_center(i, j);
            if !r.contains_xy(x, y) {
                continue;
            }
            inside += 1;
            let z = m.get(i, j);
            assert!(
                z.is_finite(),
                "{}: region {} covers the unknown cell ({i}, {j})",
                synth.name,
                r.name()
            );
            let d = (z - r.height_at(x, y)).abs();
            assert!(
                d <= 0.005,
                "{}: region {} is {d:.4} m off the map at cell ({i}, {j}) (across a step edge?)",
                synth.name,
                r.name()
            );
        }
    }
    assert!(
        inside > 0,
        "{}: region {} covers no cell",
        synth.name,
        r.name()
    );
}

/// The regions match the true patches one to one (by centroid), with the tolerances of the issue.
fn check_map(synth: &Synth) {
    let s = TerrainSettings::default();
    let ex = extract(&synth.map, &s).unwrap_or_else(|e| panic!("{}: {e}", synth.name));
    let names: Vec<&str> = ex.regions.iter().map(|r| r.name()).collect();
    assert_eq!(
        ex.regions.len(),
        synth.patches.len(),
        "{}: regions {names:?}",
        synth.name
    );
    let mut used = vec![false; synth.patches.len()];
    for r in &ex.regions {
        let [cx, cy] = centroid(r);
        let k = synth
            .patches
            .iter()
            .position(|p| p.contains(cx, cy))
            .unwrap_or_else(|| panic!("{}: region {} matches no patch", synth.name, r.name()));
        assert!(!used[k], "{}: two regions on patch {k}", synth.name);
        used[k] = true;
        let p: &Patch = &synth.patches[k];
        let dz = (r.height_at(cx, cy) - p.z(cx, cy)).abs();
        assert!(
            dz <= 0.005,
            "{}: {} height off by {dz}",
            synth.name,
            r.name()
        );
        let da = angle_deg(r.normal(), p.normal());
        assert!(
            da <= 2.0,
            "{}: {} normal off by {da}°",
            synth.name,
            r.name()
        );
        let want = p.shrunk_area(s.foot_margin);
        let rel = (r.area() - want).abs() / want;
        assert!(
            rel <= 0.10,
            "{}: {} area {:.5} vs true shrunk {want:.5} ({:.1}%)",
            synth.name,
            r.name(),
            r.area(),
            100.0 * rel
        );
        // The foot margin: every vertex at least margin − res/2 inside the true patch.
        for v in r.vertices() {
            let [x0, x1, y0, y1] = p.rect;
            let d = (v[0] - x0).min(x1 - v[0]).min(v[1] - y0).min(y1 - v[1]);
            assert!(
                d >= s.foot_margin - 0.5 * RES - 1e-9,
                "{}: {} vertex {v:?} only {d:.4} m inside its patch",
                synth.name,
                r.name()
            );
        }
        assert_region_on_map(synth, r);
    }
}

#[test]
fn stairs_give_one_region_per_tread() {
    check_map(&terrain_maps::stairs());
}

#[test]
fn stepping_stones_give_one_region_per_stone_and_none_for_the_missing_one() {
    let s = terrain_maps::stepping_stones();
    check_map(&s);
    let ex = extract(&s.map, &TerrainSettings::default()).unwrap();
    // Nothing where the missing stone would be.
    assert!(ex.regions.iter().all(|r| !r.contains_xy(0.32, 0.09)));
}

#[test]
fn a_15_degree_ramp_splits_from_the_floor_and_the_landing() {
    check_map(&terrain_maps::slope15());
}

#[test]
fn a_noisy_floor_is_one_flat_region() {
    check_map(&terrain_maps::noisy_floor());
}

#[test]
fn a_narrow_beam_stays_a_region_of_its_own() {
    check_map(&terrain_maps::narrow_beam());
}

#[test]
fn steeper_than_max_slope_is_not_a_region() {
    let s = terrain_maps::slope15();
    let settings = TerrainSettings {
        max_slope_deg: 10.0,
        ..TerrainSettings::default()
    };
    let ex = extract(&s.map, &settings).unwrap();
    assert_eq!(ex.regions.len(), 2, "floor and landing only");
    assert!(ex.regions.iter().all(|r| r.normal()[2] > 0.9999));
}

#[test]
fn an_l_shaped_platform_becomes_convex_pieces_that_tile_it() {
    // L = [0, 0.4] x [0, 0.15] ∪ [0, 0.15] x [0, 0.4], 5 cm above a floor at z = 0 outside.
    let map = terrain_maps::grid(-0.05, 0.45, -0.05, 0.45, |x, y| {
        let inl = (x >= 0.0 && y >= 0.0) && ((x <= 0.4 && y <= 0.15) || (x <= 0.15 && y <= 0.4));
        if inl {
            0.05
        } else {
            f64::NAN
        }
    });
    let s = TerrainSettings::default();
    let ex = extract(&map, &s).unwrap();
    let m = s.foot_margin;
    // Shrunk L: two arms of width 0.15 - 2m, the corner square shared.
    let w = 0.15 - 2.0 * m;
    let want = w * (0.4 - 2.0 * m) * 2.0 - w * w;
    let got: f64 = ex.regions.iter().map(|r| r.area()).sum();
    assert!(
        (2..=4).contains(&ex.regions.len()),
        "{} pieces",
        ex.regions.len()
    );
    assert!((got - want).abs() / want <= 0.10, "area {got} vs {want}");
    assert_eq!(ex.segments.len(), 1);
    for r in &ex.regions {
        assert!((r.height_at(0.1, 0.1) - 0.05).abs() < 1e-6);
        for v in r.vertices() {
            let inside_l = (v[0] >= m - 0.003 && v[1] >= m - 0.003)
                && ((v[0] <= 0.4 - m + 0.003 && v[1] <= 0.15 - m + 0.003)
                    || (v[0] <= 0.15 - m + 0.003 && v[1] <= 0.4 - m + 0.003));
            assert!(inside_l, "vertex {v:?} outside the shrunk L");
        }
    }
    // The pieces do not overlap: their areas add up to at most the shrunk L's.
    assert!(got <= want * 1.02);
}

#[test]
fn min_area_and_max_regions_bound_the_region_count() {
    let s = terrain_maps::stepping_stones();
    let big = TerrainSettings {
        min_area: 0.01,
        ..TerrainSettings::default()
    };
    // Only the two pads are larger than 0.01 m² after the margin.
    assert_eq!(extract(&s.map, &big).unwrap().regions.len(), 2);
    let few = TerrainSettings {
        max_regions: 3,
        ..TerrainSettings::default()
    };
    let ex = extract(&s.map, &few).unwrap();
    assert_eq!(ex.regions.len(), 3);
    assert_eq!(ex.dropped_over_limit, 4);
}

#[test]
fn a_map_without_traversable_cells_is_an_error_that_says_so() {
    // A known strip 3 cm wide: narrower than twice the foot margin.
    let map = terrain_maps::grid(
        0.0,
        0.2,
        0.0,
        0.2,
        |x, _| if x < 0.17 { f64::NAN } else { 0.0 },
    );
    let e = extract(&map, &TerrainSettings::default()).unwrap_err();
    assert!(e.to_string().contains("no safe region"), "{e}");
    let rough = terrain_maps::grid(0.0, 0.3, 0.0, 0.3, |x, y| {
        0.02 * (((x / RES) as i64 + (y / RES) as i64) % 2) as f64
    });
    let e = extract(&rough, &TerrainSettings::default()).unwrap_err();
    assert!(e.to_string().contains("0 of 3600 cells traversable"), "{e}");
}

// ---------------------------------------------------------------------------------------------
// File formats and the scenario field
// ---------------------------------------------------------------------------------------------

fn scenario_json(terrain: serde_json::Value, synth: &Synth) -> serde_json::Value {
    json!({
        "name": synth.name,
        "robot": "littledog",
        "friction": 0.8,
        "terrain": terrain,
        "start": {"position": synth.start, "yaw": 0.0},
        "goal": {"position": synth.goal, "yaw": 0.0},
        "horizon": {"steps": 8}
    })
}

#[test]
fn png_npy_and_csv_give_the_same_regions_as_the_map_in_memory() {
    let synth = terrain_maps::stairs();
    let dir = terrain_maps::temp_dir("formats");
    let want = extract(&synth.map, &TerrainSettings::default())
        .unwrap()
        .regions;
    terrain_maps::write_png16(&synth.map, [-0.01, 0.1], &dir.join("stairs.png"));
    terrain_maps::write_npy(&synth.map, &dir.join("stairs.npy"));
    terrain_maps::write_csv(&synth.map, &dir.join("stairs.csv"));
    for file in ["stairs.png", "stairs.npy", "stairs.csv"] {
        let t = json!({"heightmap": file, "resolution": RES, "origin": [-0.3, -0.3],
                       "height_range": [-0.01, 0.1]});
        let text = serde_json::to_string_pretty(&scenario_json(t, &synth)).unwrap();
        let path = dir.join(format!("{file}.json"));
        std::fs::write(&path, text).unwrap();
        let s = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!(s.regions().len(), want.len(), "{file}");
        for (a, b) in s.regions().iter().zip(&want) {
            assert_eq!(a.name(), b.name(), "{file}");
            assert!((a.area() - b.area()).abs() < 1e-9, "{file}: {}", a.name());
            // PNG quantisation: 16 bits over 0.11 m is 1.7 µm.
            let [cx, cy] = centroid(b);
            assert!(
                (a.height_at(cx, cy) - b.height_at(cx, cy)).abs() < 1e-5,
                "{file}"
            );
        }
        // The start feet stand on the first tread.
        assert!(s
            .start_regions()
            .iter()
            .all(|&r| s.regions()[r].name() == "terrain-0-0"));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn png_rows_run_from_the_top_and_nodata_pixels_are_unknown() {
    let dir = terrain_maps::temp_dir("png-rows");
    // 8-bit, 4 x 2: top row (largest y) = 10 20 30 40, bottom row = 0 (nodata) 50 60 70.
    let img = image::GrayImage::from_raw(4, 2, vec![10, 20, 30, 40, 0, 50, 60, 70]).unwrap();
    let path = dir.join("tiny.png");
    img.save(&path).unwrap();
    let spec = TerrainSpec::from_value(
        &json!({"heightmap": "tiny.png", "resolution": 0.5, "origin": [1.0, 2.0],
                "height_range": [0.0, 2.55], "nodata": 0}),
        "terrain",
        Some(&dir),
    )
    .unwrap();
    let m = spec.load().unwrap();
    assert_eq!((m.width(), m.height()), (4, 2));
    assert!(m.get(0, 0).is_nan());
    assert!((m.get(1, 0) - 0.5).abs() < 1e-12);
    assert!((m.get(0, 1) - 0.1).abs() < 1e-12);
    assert!((m.get(3, 1) - 0.4).abs() < 1e-12);
    // origin is the lower-left corner of the bottom-left pixel
    assert_eq!(m.height_at(1.1, 2.1), None);
    assert!((m.height_at(1.6, 2.1).unwrap() - 0.5).abs() < 1e-12);
    assert!((m.height_at(2.9, 2.9).unwrap() - 0.4).abs() < 1e-12);
    let _ = std::fs::remove_dir_all(&dir);
}

fn load_err(dir: &std::path::Path, terrain: serde_json::Value) -> String {
    let synth = terrain_maps::stairs();
    let path = dir.join("bad.json");
    std::fs::write(&path, scenario_json(terrain, &synth).to_string()).unwrap();
    match Scenario::from_file(&path) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_terrain_input_is_an_error_naming_the_field() {
    let dir = terrain_maps::temp_dir("errors");
    let synth = terrain_maps::stairs();
    terrain_maps::write_png16(&synth.map, [-0.01, 0.1], &dir.join("stairs.png"));
    std::fs::write(dir.join("ragged.csv"), "0,0,0\n0,0\n").unwrap();
    std::fs::write(dir.join("text.csv"), "0,0\n0,abc\n").unwrap();
    std::fs::write(dir.join("bad.npy"), b"not numpy").unwrap();
    let rgb = image::RgbImage::new(4, 4);
    rgb.save(dir.join("rgb.png")).unwrap();
    let base = json!({"heightmap": "stairs.png", "resolution": RES, "origin": [-0.3, -0.3],
                      "height_range": [-0.01, 0.1]});
    let with = |k: &str, v: serde_json::Value| {
        let mut t = base.clone();
        t[k] = v;
        t
    };
    let cases: Vec<(serde_json::Value, &str)> = vec![
        (
            with("resolution", json!(0)),
            "terrain.resolution: must be > 0",
        ),
        (
            with("origin", json!([0])),
            "terrain.origin: expected 2 numbers",
        ),
        (
            with("height_range", json!([0.1, 0.0])),
            "terrain.height_range: z_max must be > z_min",
        ),
        (with("window", json!(4)), "terrain.window: must be odd"),
        (
            with("max_slope_deg", json!(95)),
            "terrain.max_slope_deg: must be in (0, 90)",
        ),
        (
            with("foot_margin", json!(-0.01)),
            "terrain.foot_margin: must be >= 0",
        ),
        (with("colour", json!(1)), "terrain.colour: unknown field"),
        (with("heightmap", json!("missing.png")), "missing.png"),
        (
            with("heightmap", json!("map.tif")),
            "unknown height-map format",
        ),
        (
            with("heightmap", json!("rgb.png")),
            "expected an 8- or 16-bit grayscale PNG",
        ),
        (
            with("heightmap", json!("ragged.csv")),
            "line 2: 2 values, but the first row has 3",
        ),
        (
            with("heightmap", json!("text.csv")),
            "line 2, column 2: \"abc\" is not a number",
        ),
        (with("heightmap", json!("bad.npy")), "terrain.heightmap"),
        (
            json!({"heightmap": "stairs.png", "resolution": RES, "origin": [-0.3, -0.3]}),
            "needs \"height_range\"",
        ),
    ];
    for (t, want) in cases {
        let e = load_err(&dir, t.clone());
        assert!(e.contains(want), "{t}: {e:?} does not contain {want:?}");
    }
    // Neither regions nor terrain.
    let e = Scenario::from_json_value(&json!({
        "name": "x", "robot": "littledog", "friction": 1.0,
        "start": {"position": [0, 0], "yaw": 0}, "goal": {"position": [0, 0], "yaw": 0},
        "horizon": {"steps": 4}
    }))
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("regions: missing field (give \"regions\" or \"terrain\")"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn typed_regions_and_a_terrain_combine_and_names_stay_unique() {
    let dir = terrain_maps::temp_dir("combine");
    let synth = terrain_maps::stairs();
    terrain_maps::write_npy(&synth.map, &dir.join("stairs.npy"));
    let mut v = scenario_json(
        json!({"heightmap": "stairs.npy", "resolution": RES, "origin": [-0.3, -0.3]}),
        &synth,
    );
    v["regions"] = json!([{"name": "far", "vertices": [[2, 0, 0], [3, 0, 0], [3, 1, 0]]}]);
    let path = dir.join("both.json");
    std::fs::write(&path, v.to_string()).unwrap();
    let s = Scenario::from_file(&path).unwrap();
    assert_eq!(s.regions().len(), 4);
    assert_eq!(s.regions()[0].name(), "far");
    // The written scenario holds the resolved regions and loads to the same scenario.
    let back = Scenario::from_json_value(&s.to_json_value()).unwrap();
    assert_eq!(back, s);
    v["regions"][0]["name"] = json!("terrain-1-0");
    std::fs::write(&path, v.to_string()).unwrap();
    let e = Scenario::from_file(&path).unwrap_err().to_string();
    assert!(
        e.contains("regions[0].name") && e.contains("extracted from the terrain"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn oversized_maps_are_rejected_before_decoding() {
    let e = HeightMap::new(4001, 1000, 0.01, [0.0, 0.0], vec![0.0; 4]).unwrap_err();
    assert!(
        e.to_string().contains("more than the limit of 4000000"),
        "{e}"
    );
    let dir = terrain_maps::temp_dir("big");
    let img = image::GrayImage::new(2001, 2001);
    img.save(dir.join("big.png")).unwrap();
    let spec = TerrainSpec::from_value(
        &json!({"heightmap": "big.png", "resolution": 0.01, "origin": [0, 0],
                "height_range": [0, 1]}),
        "terrain",
        Some(&dir),
    )
    .unwrap();
    let e = spec.load().unwrap_err().to_string();
    assert!(
        e.contains("terrain.heightmap") && e.contains("2001 x 2001"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

//! `plan.html`: one self-contained page that shows a plan in 3-D, offline, in any browser.
//!
//! The page is the viewer bundle (`viewer/`, three.js pinned through npm and bundled by esbuild into
//! `viewer/dist/viewer.js` by `make viewer`) followed by the plan JSON inlined as
//! `<script id="strider-plan" type="application/json">`. `build.rs` embeds the bundle at compile
//! time when it exists; a strider built without it (plain `cargo build`, no npm) writes a page
//! that lists the plan's summary and says "built without the 3-D viewer: run `make viewer`".
//!
//! Inlining contract: every `<` of the plan JSON is written as `\u003c` (valid JSON, and `<` only
//! occurs inside JSON strings), so no scenario or region name can close the script element; the
//! bundle is checked at build time (viewer/build.mjs) and here not to contain `</script`.
//! The page is hand-written HTML (a few lines; no template engine needed).

use std::path::{Path, PathBuf};

/// What went wrong while writing `plan.html`.
#[derive(Debug, thiserror::Error)]
pub enum ViewerError {
    /// The plan file could not be read or the page could not be written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The plan file is not JSON.
    #[error("{path}: not valid JSON: {source}")]
    Json {
        /// The file.
        path: PathBuf,
        /// The parse error.
        source: serde_json::Error,
    },
    /// The plan is JSON but not a strider plan the viewer can show.
    #[error("{path}: {message}")]
    Plan {
        /// The file.
        path: PathBuf,
        /// Which field is wrong.
        message: String,
    },
    /// The embedded bundle cannot be inlined.
    #[error(
        "the viewer bundle contains `</script` and cannot be inlined; rebuild with `make viewer`"
    )]
    Bundle,
}

/// The viewer bundle embedded at build time, if `viewer/dist/viewer.js` existed.
#[cfg(strider_viewer)]
pub const BUNDLE: Option<&str> = Some(include_str!(env!("STRIDER_VIEWER_JS")));
/// The viewer bundle embedded at build time, if `viewer/dist/viewer.js` existed.
#[cfg(not(strider_viewer))]
pub const BUNDLE: Option<&str> = None;

/// The sentence the page shows when strider was built without the bundle.
pub const NO_VIEWER: &str = "built without the 3-D viewer: run `make viewer`, then rebuild strider";

/// The plan file format the viewer reads (PLAN_FORMAT.md).
pub const PLAN_FORMAT: &str = "strider-plan/1";

fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Checks the fields the page needs; returns the scenario name.
fn check_plan(plan: &serde_json::Value) -> Result<String, String> {
    let format = plan
        .get("format")
        .and_then(|f| f.as_str())
        .ok_or("`format` missing: not a strider plan.json")?;
    if format != PLAN_FORMAT {
        return Err(format!(
            "`format` is `{format}`, the viewer reads `{PLAN_FORMAT}`"
        ));
    }
    let samples = plan
        .pointer("/motion/samples")
        .and_then(|s| s.as_array())
        .ok_or("`motion.samples` missing")?;
    if samples.is_empty() {
        return Err("`motion.samples` is empty: nothing to show".into());
    }
    if !plan.get("footsteps").is_some_and(|f| f.is_array()) {
        return Err("`footsteps` missing".into());
    }
    Ok(plan
        .get("scenario")
        .and_then(|s| s.as_str())
        .unwrap_or("plan")
        .to_string())
}

/// The page for a parsed plan, with `bundle` as the viewer script (or `None`: no 3-D view).
pub fn render(
    plan: &serde_json::Value,
    bundle: Option<&str>,
    path: &Path,
) -> Result<String, ViewerError> {
    let scenario = check_plan(plan).map_err(|message| ViewerError::Plan {
        path: path.to_path_buf(),
        message,
    })?;
    let json = serde_json::to_string(plan)
        .map_err(|source| ViewerError::Json {
            path: path.to_path_buf(),
            source,
        })?
        .replace('<', "\\u003c");
    let title = escape_html(&scenario);
    let footsteps = plan["footsteps"].as_array().map_or(0, Vec::len);
    let samples = plan["motion"]["samples"].as_array().map_or(0, Vec::len);
    let mut html = String::with_capacity(json.len() + bundle.map_or(0, str::len) + 4096);
    html.push_str(&format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>strider plan: {title}</title>
<style>
body {{ margin: 0; font: 13px sans-serif; display: flex; flex-direction: column; height: 100vh; }}
#strider-view {{ flex: 1; min-height: 300px; position: relative; }}
#strider-bar {{ display: flex; gap: 8px; align-items: center; padding: 4px 8px; }}
#strider-time {{ flex: 1; }}
#strider-legend span {{ margin-right: 10px; white-space: nowrap; }}
#strider-legend i {{ display: inline-block; width: 12px; height: 12px; margin-right: 3px; vertical-align: middle; }}
#strider-error {{ display: none; color: #b00; padding: 8px; }}
#strider-margin {{ width: 100%; height: 110px; display: block; }}
</style></head><body>
<div id="strider-bar"><b>strider plan: {title}</b> <span>{footsteps} footsteps, {samples} motion samples</span>
<div id="strider-legend"></div></div>
<div id="strider-error"></div>
"#
    ));
    match bundle {
        Some(js) => {
            if js.to_ascii_lowercase().contains("</script") {
                return Err(ViewerError::Bundle);
            }
            html.push_str(
                r#"<div id="strider-view"></div>
<div id="strider-bar"><button id="strider-play">play</button>
<input id="strider-time" type="range" min="0" max="1000" value="0"><span id="strider-time-label"></span></div>
<canvas id="strider-margin" width="900" height="110"></canvas>
"#,
            );
            html.push_str("<script id=\"strider-plan\" type=\"application/json\">");
            html.push_str(&json);
            html.push_str("</script>\n<script>");
            html.push_str(js);
            html.push_str("</script>\n");
        }
        None => {
            html.push_str(&format!(
                "<p id=\"strider-no-viewer\">{}</p>\n",
                escape_html(NO_VIEWER)
            ));
            html.push_str("<script id=\"strider-plan\" type=\"application/json\">");
            html.push_str(&json);
            html.push_str("</script>\n");
        }
    }
    html.push_str("</body></html>\n");
    Ok(html)
}

/// Reads `dir/plan.json` and writes `dir/plan.html` with the embedded bundle; returns the page's path.
pub fn write_plan_html(dir: &Path) -> Result<PathBuf, ViewerError> {
    let plan_path = dir.join("plan.json");
    let text = std::fs::read_to_string(&plan_path).map_err(|source| ViewerError::Io {
        path: plan_path.clone(),
        source,
    })?;
    let plan: serde_json::Value =
        serde_json::from_str(&text).map_err(|source| ViewerError::Json {
            path: plan_path.clone(),
            source,
        })?;
    let html = render(&plan, BUNDLE, &plan_path)?;
    let out = dir.join("plan.html");
    std::fs::write(&out, html).map_err(|source| ViewerError::Io {
        path: out.clone(),
        source,
    })?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn steps_plan() -> serde_json::Value {
        let text = include_str!("../docs/steps/plan.json");
        serde_json::from_str(text).expect("docs/steps/plan.json parses")
    }

    fn inlined_plan(html: &str) -> serde_json::Value {
        let start = html
            .find("<script id=\"strider-plan\" type=\"application/json\">")
            .expect("plan script present")
            + "<script id=\"strider-plan\" type=\"application/json\">".len();
        let end = start + html[start..].find("</script>").expect("script closed");
        serde_json::from_str(&html[start..end]).expect("inlined plan parses")
    }

    #[test]
    fn page_inlines_the_plan_and_the_bundle() {
        let plan = steps_plan();
        let html = render(&plan, Some("window.x = 1;"), Path::new("plan.json")).unwrap();
        assert_eq!(inlined_plan(&html), plan);
        assert!(html.contains("<script>window.x = 1;</script>"));
        assert!(html.contains("<title>strider plan: steps</title>"));
        assert!(!html.contains(NO_VIEWER));
        assert!(html.contains("52 footsteps, 481 motion samples"));
    }

    #[test]
    fn page_without_bundle_says_why() {
        let plan = steps_plan();
        let html = render(&plan, None, Path::new("plan.json")).unwrap();
        assert!(html.contains("built without the 3-D viewer: run `make viewer`"));
        assert!(!html.contains("<div id=\"strider-view\">"));
        assert_eq!(inlined_plan(&html), plan);
    }

    #[test]
    fn names_cannot_close_the_script() {
        let mut plan = steps_plan();
        plan["scenario"] = serde_json::json!("</script><b>x</b>");
        plan["regions"][0]["name"] = serde_json::json!("a</script>b");
        let html = render(&plan, Some(""), Path::new("plan.json")).unwrap();
        assert_eq!(html.matches("</script>").count(), 2);
        assert!(html.contains("strider plan: &lt;/script&gt;&lt;b&gt;x&lt;/b&gt;"));
        assert_eq!(inlined_plan(&html), plan);
    }

    #[test]
    fn bad_plans_are_named() {
        let p = Path::new("x/plan.json");
        let mut plan = steps_plan();
        plan["format"] = serde_json::json!("other/2");
        let e = render(&plan, None, p).unwrap_err().to_string();
        assert_eq!(
            e,
            "x/plan.json: `format` is `other/2`, the viewer reads `strider-plan/1`"
        );
        let mut plan = steps_plan();
        plan["motion"]["samples"] = serde_json::json!([]);
        let e = render(&plan, None, p).unwrap_err().to_string();
        assert_eq!(e, "x/plan.json: `motion.samples` is empty: nothing to show");
        let e = render(&serde_json::json!({}), None, p)
            .unwrap_err()
            .to_string();
        assert!(e.contains("`format` missing"), "{e}");
        assert!(matches!(
            render(&steps_plan(), Some("a</SCRIPT>"), p),
            Err(ViewerError::Bundle)
        ));
    }

    #[test]
    fn write_reports_missing_and_malformed_files() {
        let dir = std::env::temp_dir().join(format!("strider-viewer-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let _ = std::fs::remove_file(dir.join("plan.json"));
        let e = write_plan_html(&dir).unwrap_err().to_string();
        assert!(e.contains("plan.json"), "{e}");
        std::fs::write(dir.join("plan.json"), "{ not json").unwrap();
        let e = write_plan_html(&dir).unwrap_err().to_string();
        assert!(e.contains("not valid JSON"), "{e}");
        std::fs::write(
            dir.join("plan.json"),
            include_str!("../docs/steps/plan.json"),
        )
        .unwrap();
        let out = write_plan_html(&dir).unwrap();
        let html = std::fs::read_to_string(&out).unwrap();
        assert_eq!(html.contains(NO_VIEWER), BUNDLE.is_none());
        assert_eq!(inlined_plan(&html), steps_plan());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

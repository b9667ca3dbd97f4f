//! `strider view PLAN_DIR` end to end: writes plan.html with the plan inlined, and bad input exits 2
//! with a message that names the file.

use std::path::PathBuf;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_strider");

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("strider-view-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(dir: &PathBuf) -> (i32, String, String) {
    let o = Command::new(BIN).arg("view").arg(dir).output().unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn view_writes_the_page() {
    let dir = temp_dir("ok");
    let plan =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/steps/plan.json"))
            .unwrap();
    std::fs::write(dir.join("plan.json"), &plan).unwrap();
    let (code, stdout, stderr) = run(&dir);
    assert_eq!(code, 0, "{stdout}\n{stderr}");
    assert!(stdout.contains("plan.html"), "{stdout}");
    let html = std::fs::read_to_string(dir.join("plan.html")).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.contains("52 footsteps, 481 motion samples"));
    let bundled = strider::viewer::BUNDLE.is_some();
    assert_eq!(html.contains("<div id=\"strider-view\">"), bundled);
    assert_eq!(stdout.contains("built without the 3-D viewer"), !bundled);
    // The page is self-contained: no external script or stylesheet.
    assert!(!html.contains("src=\"http"), "external script");
    assert!(!html.contains("<link"), "external stylesheet");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn view_names_the_bad_file() {
    let dir = temp_dir("missing");
    let (code, _, stderr) = run(&dir);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("plan.json"), "{stderr}");
    std::fs::write(dir.join("plan.json"), r#"{"format": "strider-plan/9"}"#).unwrap();
    let (code, _, stderr) = run(&dir);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("`format` is `strider-plan/9`, the viewer reads `strider-plan/1`"),
        "{stderr}"
    );
    assert!(!dir.join("plan.html").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

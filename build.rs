//! Embeds the 3-D viewer bundle when it has been built.
//!
//! `make viewer` (npm ci + esbuild) writes `viewer/dist/viewer.js`. If that file exists at build
//! time, this script sets `cfg(strider_viewer)` and `STRIDER_VIEWER_JS` (its absolute path), and
//! `src/viewer.rs` includes it with `include_str!`; otherwise strider is built without the 3-D view
//! and `plan.html` says so. The bundle is never committed (viewer/.gitignore).

use std::path::Path;

fn main() {
    println!("cargo:rustc-check-cfg=cfg(strider_viewer)");
    println!("cargo:rerun-if-changed=build.rs");
    let manifest = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into());
    let bundle = Path::new(&manifest).join("viewer/dist/viewer.js");
    if bundle.is_file() {
        println!("cargo:rerun-if-changed=viewer/dist/viewer.js");
        println!("cargo:rustc-cfg=strider_viewer");
        println!("cargo:rustc-env=STRIDER_VIEWER_JS={}", bundle.display());
    } else {
        // A missing file would rerun this script on every build; the committed folder `viewer/`
        // changes when `make viewer` creates `dist/` in it.
        println!("cargo:rerun-if-changed=viewer");
    }
}

//! The crate's layering, checked on its source: every file under `src/` imports only from files
//! of its own layer or of the layers below (the table in [`LAYERS`]), and no files import each
//! other in a circle.
//!
//! The import graph is `tests/support/import_graph.rs`'s (shared with the workspace-wide
//! `tests/import_circles.rs`): an import is any `crate::…`, `super::…` or `self::…` path, and
//! a path through a child module the file declares; outside `#[cfg(test)]` items, comments and
//! string literals. A path resolves to the file of the longest module prefix it names, so
//! importing an item that a `mod.rs` re-exports is an import of that `mod.rs` (and a child that
//! imports its parent's re-exports is a circle).

#[path = "../../tests/support/import_graph.rs"]
mod import_graph;

use import_graph::{circles, collect, import_graph};
use std::path::Path;

/// The layer of every file, by path prefix under `src/` (first match wins). A file that is in no
/// row fails the check: a new module must be given a layer.
const LAYERS: &[(&str, u8, &str)] = &[
    ("algebra/", 1, "values and expressions"),
    ("text/", 1, "number formats, expression text, names"),
    ("error.rs", 1, "the error type"),
    ("store.rs", 2, "the variable store"),
    ("ir/", 3, "the lowered IR"),
    ("reform/", 4, "reformulations"),
    ("model/", 5, "the model"),
    ("lower/", 6, "lowering"),
    ("dump/", 7, "consumers: dumps"),
    ("check.rs", 7, "consumers: the check"),
    ("format/", 7, "consumers: file formats"),
    ("solver.rs", 7, "consumers: the backend contract"),
    ("lib.rs", 8, "the crate root (re-exports)"),
];

fn layer_of(file: &str) -> Option<u8> {
    LAYERS
        .iter()
        .find(|(prefix, _, _)| file.starts_with(prefix))
        .map(|&(_, l, _)| l)
}

/// Every problem found: files without a layer, imports from a higher layer, a circle.
fn problems(files: &[(String, String)]) -> Vec<String> {
    let graph = import_graph(files);
    let mut out = Vec::new();
    for (file, deps) in &graph {
        let Some(l) = layer_of(file) else {
            out.push(format!("src/{file} is in no layer of LAYERS"));
            continue;
        };
        for d in deps {
            if let Some(ld) = layer_of(d) {
                if ld > l {
                    out.push(format!(
                        "src/{file} (layer {l}) imports src/{d} (layer {ld}), a higher layer"
                    ));
                }
            }
        }
    }
    for c in circles(&graph) {
        // The files of a circle (sorted), the first repeated at the end.
        let mut c: Vec<String> = c.iter().map(|f| format!("src/{f}")).collect();
        c.push(c[0].clone());
        out.push(format!("import circle: {}", c.join(" → ")));
    }
    out
}

#[test]
fn every_file_imports_only_its_own_or_lower_layers_and_no_circle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    collect(&src, &src, &mut files);
    assert!(files.len() > 30, "only {} files found", files.len());
    let graph = import_graph(&files);
    // The check sees real imports: the model imports the store, lowering the IR.
    assert!(graph["model/mod.rs"].contains("store.rs"), "{graph:#?}");
    assert!(
        graph["lower/chain.rs"].contains("ir/builder.rs"),
        "{graph:#?}"
    );
    assert!(graph["lib.rs"].contains("model/mod.rs"), "{graph:#?}");
    let found = problems(&files);
    assert!(
        found.is_empty(),
        "layering violated:\n  {}",
        found.join("\n  ")
    );
}

#[test]
fn the_check_names_a_circle_and_an_upward_import() {
    let files = |a: &str, b: &str| {
        vec![
            ("store.rs".to_string(), a.to_string()),
            ("model/mod.rs".to_string(), b.to_string()),
            ("lib.rs".to_string(), "mod store; mod model;".to_string()),
        ]
    };
    // store.rs → model/mod.rs is upward (2 → 5) and closes a circle with model → store.
    let found = problems(&files(
        "use crate::model::Model; // crate::ignored in a comment",
        "use crate::{store::VarStore, model::x};",
    ));
    assert!(
        found
            .iter()
            .any(|p| p
                == "src/store.rs (layer 2) imports src/model/mod.rs (layer 5), a higher layer"),
        "{found:?}"
    );
    assert!(
        found
            .iter()
            .any(|p| p
                .starts_with("import circle: src/model/mod.rs → src/store.rs → src/model/mod.rs")),
        "{found:?}"
    );
    // Inline paths count; comments, strings and test modules do not.
    let found = problems(&files(
        "fn f() { let s = \"crate::model::X\"; }\n#[cfg(test)]\nmod tests { use crate::model::Model; }",
        "fn g() -> crate::store::VarStore { todo!() }",
    ));
    assert!(found.is_empty(), "{found:?}");
    let found = problems(&files("fn f() { crate::model::Model::new(\"m\"); }", ""));
    assert_eq!(found.len(), 1, "{found:?}");
    // A file in no layer is named.
    let found = problems(&[("extra.rs".to_string(), String::new())]);
    assert_eq!(found, ["src/extra.rs is in no layer of LAYERS"]);
}

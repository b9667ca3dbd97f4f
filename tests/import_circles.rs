//! No two files of any crate of the project import each other in a circle, and no function outside
//! tests is longer than [`MAX_FUNCTION_LINES`] (issue 11's measures of a readable code base).
//!
//! The graph is `tests/support/import_graph.rs`'s: a `crate::` / `super::` / `self::` path, or a
//! `use` through a declared child module, is an edge to the file of the longest module prefix it
//! names, so a child importing what its `mod.rs` re-exports closes a circle. Test items, comments
//! and strings do not count. `modeling/tests/layers.rs` checks the modeling crate's layers on the
//! same graph.

#[path = "support/import_graph.rs"]
mod import_graph;

use import_graph::{circles, collect, import_graph, long_functions, test_only_files};
use std::path::Path;

/// The crates: their `src/` under the repository root, and the crate-root file to leave out
/// (the root package has a library and a binary in one `src/`: the binary's tree is checked,
/// and the library root only re-exports crates and declares `viewer`).
const CRATES: &[(&str, Option<&str>)] = &[
    ("modeling/src", None),
    ("solvers/src", None),
    ("planner/src", None),
    ("src", Some("lib.rs")),
    ("python/src", None),
    ("fuzz/src", None),
];

/// The longest function allowed outside tests, in lines from `fn` to its closing brace.
const MAX_FUNCTION_LINES: usize = 80;

/// The other sources checked for long functions: examples, scripts in Rust, the fuzz targets.
const OTHER_SOURCES: &[&str] = &["examples", "fuzz/fuzz_targets"];

fn report(name: &str, files: &[(String, String)]) -> Vec<String> {
    let graph = import_graph(files);
    circles(&graph)
        .into_iter()
        .map(|c| {
            let edges: Vec<String> = c
                .iter()
                .flat_map(|f| {
                    graph[f]
                        .iter()
                        .filter(|d| c.contains(d))
                        .map(move |d| format!("{f} → {d}"))
                })
                .collect();
            format!("{name}: circle of {} files: {}", c.len(), edges.join(", "))
        })
        .collect()
}

#[test]
fn no_crate_has_an_import_circle() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut found = Vec::new();
    let mut checked = 0;
    for &(dir, skip) in CRATES {
        let src = root.join(dir);
        let mut files = Vec::new();
        collect(&src, &src, &mut files);
        files.retain(|(f, _)| Some(f.as_str()) != skip);
        assert!(!files.is_empty(), "no source files under {dir}");
        checked += files.len();
        let graph = import_graph(&files);
        assert!(
            files.len() == 1 || graph.values().any(|d| !d.is_empty()),
            "{dir}: the check found no import at all"
        );
        found.extend(report(dir, &files));
    }
    assert!(checked > 150, "only {checked} files checked");
    assert!(
        found.is_empty(),
        "import circles:\n  {}",
        found.join("\n  ")
    );
}

#[test]
fn the_check_names_every_circle() {
    let files = [
        ("lib.rs", "mod a; mod b; pub use a::A;"),
        ("a/mod.rs", "mod child; pub struct A; fn f() { child::g() }"),
        ("a/child.rs", "use super::A;"),
        ("b.rs", "use crate::a::A; // crate::c in a comment"),
        ("c.rs", "fn f() { let s = \"crate::b\"; }"),
        ("d.rs", "use crate::e;"),
        ("e.rs", "fn g() -> crate::d::D { todo!() }"),
    ]
    .map(|(f, s)| (f.to_string(), s.to_string()));
    let graph = import_graph(&files);
    assert_eq!(
        circles(&graph),
        [
            vec!["a/child.rs".to_string(), "a/mod.rs".to_string()],
            vec!["d.rs".to_string(), "e.rs".to_string()],
        ]
    );
    let found = report("x", &files);
    assert_eq!(found.len(), 2, "{found:?}");
    assert!(found[0].contains("a/child.rs → a/mod.rs"), "{found:?}");
    // A child that imports a sibling file, not its parent's re-export, is no circle.
    let fixed = [
        (
            "a/mod.rs",
            "mod child; mod kinds; pub use child::C; pub use kinds::A;",
        ),
        ("a/child.rs", "use super::kinds::A;"),
        ("a/kinds.rs", "pub struct A;"),
    ]
    .map(|(f, s)| (f.to_string(), s.to_string()));
    assert!(circles(&import_graph(&fixed)).is_empty());
}

#[test]
fn no_function_outside_tests_is_over_80_lines() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut found = Vec::new();
    let mut checked = 0;
    let dirs = CRATES
        .iter()
        .map(|&(d, _)| d)
        .chain(OTHER_SOURCES.iter().copied());
    for dir in dirs {
        let src = root.join(dir);
        if !src.is_dir() {
            continue;
        }
        let mut files = Vec::new();
        collect(&src, &src, &mut files);
        let tests = test_only_files(&files);
        for (file, text) in files.iter().filter(|(f, _)| !tests.contains(f)) {
            checked += 1;
            for (name, line, lines) in long_functions(text, MAX_FUNCTION_LINES) {
                found.push(format!("{dir}/{file}:{line}: fn {name} has {lines} lines"));
            }
        }
    }
    assert!(checked > 150, "only {checked} files checked");
    assert!(
        found.is_empty(),
        "functions over {MAX_FUNCTION_LINES} lines:\n  {}",
        found.join("\n  ")
    );
}

#[test]
fn the_length_check_measures_bodies_and_skips_tests() {
    let body = |n: usize| format!("fn long() {{\n{}}}\n", "    let _ = 1;\n".repeat(n));
    // `fn` line + n lines + closing brace.
    assert!(long_functions(&body(78), 80).is_empty());
    assert_eq!(long_functions(&body(79), 80), [("long".to_string(), 1, 81)]);
    let in_tests = format!("#[cfg(test)]\nmod tests {{\n{}}}\n", body(200));
    assert!(long_functions(&in_tests, 80).is_empty());
    let trait_fn = "trait T { fn f(&self); }\n".to_string() + &body(10);
    assert!(long_functions(&trait_fn, 80).is_empty());
    let braces_in_strings = format!("fn s() {{ let x = \"}}}}\"; }}\n{}", body(90));
    assert_eq!(long_functions(&braces_in_strings, 80)[0].0, "long");
    // A test-only field ends at its comma; the function after it is still measured.
    let field = format!(
        "struct S {{\n    #[cfg(test)]\n    n: u64,\n}}\n{}",
        body(90)
    );
    assert_eq!(long_functions(&field, 80), [("long".to_string(), 5, 92)]);
    // Files declared under `#[cfg(test)]` are test files.
    let files = [
        (
            "a/mod.rs",
            "mod b;\n#[cfg(test)]\nmod tests;\n#[cfg(test)]\nmod c { }",
        ),
        ("lib.rs", "#[cfg(test)]\nmod t;"),
    ]
    .map(|(f, s)| (f.to_string(), s.to_string()));
    let tests = test_only_files(&files);
    assert!(
        tests.contains("a/tests.rs") && tests.contains("t.rs"),
        "{tests:?}"
    );
    assert!(
        !tests.contains("a/b.rs") && !tests.contains("a/c.rs"),
        "{tests:?}"
    );
}

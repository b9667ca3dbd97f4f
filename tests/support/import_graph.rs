//! The file-level import graph of a crate's `src/`, read from its source, and the circles in it.
//!
//! Shared by `modeling/tests/layers.rs` (which also checks the modeling crate's layers) and
//! `tests/import_circles.rs` (every crate of the project), through `#[path]`.
//!
//! An import is any `crate::…`, `super::…` or `self::…` path, and in a `use` a path through a
//! child module the file declares; outside `#[cfg(test)]` items, comments and string literals.
//! A path resolves to the file of the longest module prefix it names, so importing an item that
//! a `mod.rs` re-exports is an import of that `mod.rs` (and a child that imports its parent's
//! re-exports is a circle). Written by hand: `cargo modules` needs a nightly-built rust-analyzer
//! and no crate offers this graph as a library.

#![allow(dead_code)]

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Module path of a file: `lib.rs` / `main.rs` → [], `a.rs` / `a/mod.rs` → [a],
/// `a/b.rs` → [a, b].
pub fn module_path(file: &str) -> Vec<String> {
    let no_ext = file.trim_end_matches(".rs");
    let mut parts: Vec<String> = no_ext.split('/').map(str::to_string).collect();
    if parts.last().is_some_and(|p| p == "mod")
        || (parts.len() == 1 && (parts[0] == "lib" || parts[0] == "main"))
    {
        parts.pop();
    }
    parts
}

/// The source without comments, string and char literals (replaced by spaces, or `""`), with
/// every line break kept so lines still count as in the file.
pub fn strip(src: &str) -> String {
    let c: Vec<char> = src.chars().collect();
    let breaks = |a: usize, b: usize| {
        "\n".repeat(c[a..b.min(c.len())].iter().filter(|&&x| x == '\n').count())
    };
    let mut out = String::with_capacity(src.len());
    let mut i = 0;
    while i < c.len() {
        if c[i] == '/' && c.get(i + 1) == Some(&'/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if c[i] == '/' && c.get(i + 1) == Some(&'*') {
            let from = i;
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
            out.push(' ');
            out.push_str(&breaks(from, i));
        } else if c[i] == 'r'
            && (c.get(i + 1) == Some(&'"') || c.get(i + 1) == Some(&'#'))
            && (i == 0 || !(c[i - 1].is_alphanumeric() || c[i - 1] == '_'))
        {
            // Raw string r"…" or r#"…"#.
            let mut j = i + 1;
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                out.push(c[i]);
                i += 1;
                continue;
            }
            j += 1;
            loop {
                if j >= c.len() {
                    break;
                }
                if c[j] == '"' && (0..hashes).all(|k| c.get(j + 1 + k) == Some(&'#')) {
                    j += 1 + hashes;
                    break;
                }
                j += 1;
            }
            out.push_str("\"\"");
            out.push_str(&breaks(i, j));
            i = j;
        } else if c[i] == '"' {
            let from = i;
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    i += 1;
                }
                i += 1;
            }
            i += 1;
            out.push_str("\"\"");
            out.push_str(&breaks(from, i));
        } else if c[i] == '\'' {
            // A char literal ('x', '\n', '\''), or a lifetime (kept).
            if c.get(i + 1) == Some(&'\\') {
                let mut j = i + 2;
                while j < c.len() && c[j] != '\'' {
                    j += 1;
                }
                i = j + 1;
                out.push_str("' '");
            } else if c.get(i + 2) == Some(&'\'') {
                i += 3;
                out.push_str("' '");
            } else {
                out.push(c[i]);
                i += 1;
            }
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// Blanks every item marked `#[cfg(test)]`, keeping its line breaks. The item ends at its first
/// `;` or `,` outside brackets (a `mod x;`, a field, a statement), at the `}` that closes its
/// first `{…}` block (a module, function or impl), or before the `}` of the block it is in.
pub fn drop_test_items(src: &str) -> String {
    const MARK: &str = "#[cfg(test)]";
    let mut s = src.to_string();
    while let Some(at) = s.find(MARK) {
        let mut depth = 0i32;
        let mut end = s.len();
        for (k, ch) in s[at + MARK.len()..].char_indices() {
            let here = at + MARK.len() + k;
            match ch {
                '(' | '[' | '{' => depth += 1,
                ')' | ']' => depth -= 1,
                '}' if depth == 0 => {
                    end = here;
                    break;
                }
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = here + 1;
                        break;
                    }
                }
                ';' | ',' if depth == 0 => {
                    end = here + 1;
                    break;
                }
                _ => {}
            }
        }
        // Keep the line breaks, so lines still count as in the file.
        let blank: String = s[at..end]
            .chars()
            .map(|c| if c == '\n' { '\n' } else { ' ' })
            .collect();
        s.replace_range(at..end, &blank);
    }
    s
}

fn is_ident(ch: char) -> bool {
    ch.is_alphanumeric() || ch == '_'
}

/// Whether `word` starts at byte `at` of `s` as a whole word.
fn word_at(s: &str, at: usize, word: &str) -> bool {
    s[at..].starts_with(word)
        && s[..at].chars().next_back().is_none_or(|c| !is_ident(c))
        && s[at + word.len()..]
            .chars()
            .next()
            .is_none_or(|c| !is_ident(c))
}

/// Expands a use tree (`a::{b, c::{d, e}}`) into its paths.
fn expand_use(tree: &str) -> Vec<Vec<String>> {
    fn split_top(s: &str) -> Vec<&str> {
        let mut parts = Vec::new();
        let (mut depth, mut start) = (0, 0);
        for (k, ch) in s.char_indices() {
            match ch {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    parts.push(&s[start..k]);
                    start = k + 1;
                }
                _ => {}
            }
        }
        parts.push(&s[start..]);
        parts
    }
    fn walk(prefix: &[String], tree: &str, out: &mut Vec<Vec<String>>) {
        let tree = tree.trim();
        if tree.is_empty() {
            return;
        }
        if let Some(inner) = tree.strip_prefix('{').and_then(|t| t.strip_suffix('}')) {
            for part in split_top(inner) {
                walk(prefix, part, out);
            }
            return;
        }
        match tree.find("::") {
            Some(k) if !tree[..k].contains('{') => {
                let mut p = prefix.to_vec();
                p.push(tree[..k].trim().to_string());
                walk(&p, &tree[k + 2..], out);
            }
            _ => {
                let last = tree.split(" as ").next().unwrap_or(tree).trim();
                let mut p = prefix.to_vec();
                if last != "self" {
                    p.push(last.to_string());
                }
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    walk(&[], tree, &mut out);
    out
}

/// The path (`a::b::c`) that starts at byte `i` of `src`, as segments, and the byte after it.
fn path_at(src: &str, i: usize) -> (Vec<String>, usize) {
    let bytes = src.as_bytes();
    let mut j = i;
    while j < src.len() && (is_ident(bytes[j] as char) || src[j..].starts_with("::")) {
        j += if src[j..].starts_with("::") { 2 } else { 1 };
    }
    let path = src[i..j]
        .split("::")
        .filter(|s| !s.is_empty())
        .map(str::to_string)
        .collect();
    (path, j)
}

/// Whether a path may start at byte `i` (not inside an identifier or after `::`).
fn path_starts(src: &str, i: usize) -> bool {
    src[..i]
        .chars()
        .next_back()
        .is_none_or(|c| !is_ident(c) && c != ':')
}

/// The module paths a file names: its `use` trees, its inline `crate::`/`super::`/`self::`
/// paths and its inline paths through a child module it declares (`child::f()`), each as
/// segments (relative ones still starting with `super`/`self`/a child's name); and the children.
fn imported_paths(src: &str) -> (Vec<Vec<String>>, BTreeSet<String>) {
    let mut paths = Vec::new();
    let mut children = BTreeSet::new();
    let mut i = 0;
    while i < src.len() {
        if !src.is_char_boundary(i) {
            i += 1;
            continue;
        }
        if word_at(src, i, "mod") {
            let rest = src[i + 3..].trim_start();
            let name: String = rest.chars().take_while(|&c| is_ident(c)).collect();
            if rest[name.len()..].trim_start().starts_with(';') {
                children.insert(name);
            }
            i += 3;
        } else if word_at(src, i, "use") {
            let end = src[i..].find(';').map_or(src.len(), |k| i + k);
            let tree = src[i + 3..end].trim().trim_start_matches("::");
            paths.extend(expand_use(tree));
            i = end;
        } else if ["crate::", "super::", "self::"]
            .iter()
            .any(|w| src[i..].starts_with(w) && path_starts(src, i))
        {
            let (path, end) = path_at(src, i);
            paths.push(path);
            i = end;
        } else {
            i += 1;
        }
    }
    for child in &children {
        let pattern = format!("{child}::");
        let mut from = 0;
        while let Some(k) = src[from..].find(&pattern) {
            let at = from + k;
            if path_starts(src, at) {
                paths.push(path_at(src, at).0);
            }
            from = at + pattern.len();
        }
    }
    (paths, children)
}

/// Resolves a path named in the file at module `here` to the file that holds its longest
/// module prefix; `None` for paths outside the crate.
fn resolve(
    here: &[String],
    path: &[String],
    children: &BTreeSet<String>,
    modules: &BTreeMap<Vec<String>, String>,
) -> Option<String> {
    let first = path.first()?;
    let (mut abs, rest): (Vec<String>, &[String]) = match first.as_str() {
        "crate" => (Vec::new(), &path[1..]),
        "self" => (here.to_vec(), &path[1..]),
        "super" => {
            let mut base = here.to_vec();
            let mut k = 0;
            while path.get(k).is_some_and(|s| s == "super") {
                base.pop();
                k += 1;
            }
            (base, &path[k..])
        }
        child if children.contains(child) => (here.to_vec(), path),
        _ => return None,
    };
    let mut best = modules.get(&abs).cloned();
    for seg in rest {
        abs.push(seg.clone());
        match modules.get(&abs) {
            Some(f) => best = Some(f.clone()),
            None => break,
        }
    }
    best
}

/// The file-level import graph of `files` (path under `src/`, source).
pub fn import_graph(files: &[(String, String)]) -> BTreeMap<String, BTreeSet<String>> {
    let modules: BTreeMap<Vec<String>, String> = files
        .iter()
        .map(|(f, _)| (module_path(f), f.clone()))
        .collect();
    let mut graph = BTreeMap::new();
    for (file, src) in files {
        let clean = drop_test_items(&strip(src));
        let (paths, children) = imported_paths(&clean);
        let here = module_path(file);
        let deps: BTreeSet<String> = paths
            .iter()
            .filter_map(|p| resolve(&here, p, &children, &modules))
            .filter(|d| d != file)
            .collect();
        graph.insert(file.clone(), deps);
    }
    graph
}

/// Every `.rs` file under `dir`, as (path relative to `base` with `/`, source), sorted by path.
pub fn collect(dir: &Path, base: &Path, out: &mut Vec<(String, String)>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .expect("src/ is readable")
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            collect(&p, base, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            let rel = p
                .strip_prefix(base)
                .expect("under src/")
                .to_string_lossy()
                .replace('\\', "/");
            out.push((rel, std::fs::read_to_string(&p).expect("a readable file")));
        }
    }
}

/// Every circle of the graph: its strongly connected components of more than one file, each
/// sorted, in the order of their first file (Tarjan's algorithm).
pub fn circles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    struct Walk<'g> {
        graph: &'g BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'g str, usize>,
        low: BTreeMap<&'g str, usize>,
        stack: Vec<&'g str>,
        on_stack: BTreeSet<&'g str>,
        out: Vec<Vec<String>>,
    }
    impl<'g> Walk<'g> {
        fn visit(&mut self, n: &'g str) {
            let i = self.index.len();
            self.index.insert(n, i);
            self.low.insert(n, i);
            self.stack.push(n);
            self.on_stack.insert(n);
            for d in self.graph.get(n).into_iter().flatten() {
                let d = d.as_str();
                if !self.graph.contains_key(d) {
                    continue;
                }
                if !self.index.contains_key(d) {
                    self.visit(d);
                    let l = self.low[n].min(self.low[d]);
                    self.low.insert(n, l);
                } else if self.on_stack.contains(d) {
                    let l = self.low[n].min(self.index[d]);
                    self.low.insert(n, l);
                }
            }
            if self.low[n] == self.index[n] {
                let mut comp = Vec::new();
                while let Some(m) = self.stack.pop() {
                    self.on_stack.remove(m);
                    comp.push(m.to_string());
                    if m == n {
                        break;
                    }
                }
                if comp.len() > 1 {
                    comp.sort();
                    self.out.push(comp);
                }
            }
        }
    }
    let mut walk = Walk {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        out: Vec::new(),
    };
    for n in graph.keys() {
        if !walk.index.contains_key(n.as_str()) {
            walk.visit(n);
        }
    }
    walk.out.sort();
    walk.out
}

/// The files of the crate whose sources are in `src`, with the given prefix for messages.
pub fn crate_files(src: &Path) -> Vec<(String, String)> {
    let mut files = Vec::new();
    collect(src, src, &mut files);
    files
}

/// Every function of `src` (comments, strings and test items removed) longer than `max_lines`,
/// as `(name, first line, lines)`: from the line of `fn` to the line of its closing brace.
pub fn long_functions(src: &str, max_lines: usize) -> Vec<(String, usize, usize)> {
    let clean = drop_test_items(&strip(src));
    let bytes = clean.as_bytes();
    let line_of = |at: usize| clean[..at].matches('\n').count() + 1;
    let mut out = Vec::new();
    let mut i = 0;
    while i < clean.len() {
        if !clean.is_char_boundary(i) || !word_at(&clean, i, "fn") {
            i += 1;
            continue;
        }
        let name: String = clean[i + 2..]
            .trim_start()
            .chars()
            .take_while(|&c| is_ident(c))
            .collect();
        // The body opens at the first `{` before any `;` (a trait method without a body ends at
        // `;`); braces inside the signature (`impl Fn() -> {}`) do not occur in this code base.
        let rest = &clean[i..];
        let open = rest.find('{');
        let semi = rest.find(';');
        let Some(open) = open.filter(|&o| semi.is_none_or(|s| o < s)) else {
            i += 2;
            continue;
        };
        let mut depth = 0usize;
        let mut end = clean.len();
        for (k, &b) in bytes[i + open..].iter().enumerate() {
            match b {
                b'{' => depth += 1,
                b'}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = i + open + k;
                        break;
                    }
                }
                _ => {}
            }
        }
        let (first, last) = (line_of(i), line_of(end));
        if last - first + 1 > max_lines {
            out.push((name, first, last - first + 1));
        }
        // Nested functions are measured too: continue inside the body.
        i += open + 1;
    }
    out
}

/// The files that are compiled only for tests: declared as `#[cfg(test)] mod name;` by their
/// parent (`name.rs` or `name/mod.rs` beside a `mod.rs`/`lib.rs`/`main.rs`, or under `a/` for
/// `a.rs`).
pub fn test_only_files(files: &[(String, String)]) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for (file, src) in files {
        let clean = strip(src);
        let dir = match file.rsplit_once('/') {
            Some((d, "mod.rs")) => format!("{d}/"),
            Some((d, f)) => format!("{d}/{}/", f.trim_end_matches(".rs")),
            None if file == "lib.rs" || file == "main.rs" => String::new(),
            None => format!("{}/", file.trim_end_matches(".rs")),
        };
        let mut from = 0;
        while let Some(k) = clean[from..].find("#[cfg(test)]") {
            let after = clean[from + k + "#[cfg(test)]".len()..].trim_start();
            let after = after.strip_prefix("pub(crate) ").unwrap_or(after);
            if let Some(rest) = after.strip_prefix("mod ") {
                let name: String = rest.chars().take_while(|&c| is_ident(c)).collect();
                if rest[name.len()..].trim_start().starts_with(';') {
                    out.insert(format!("{dir}{name}.rs"));
                    out.insert(format!("{dir}{name}/mod.rs"));
                }
            }
            from += k + 1;
        }
    }
    out
}

//! The layers hold: a test that reads the `crate::…` and `super::…` paths of every file
//! under `src/` and fails on an import that runs the wrong way. Each top-level module has
//! a rank ([`RANK`]); a module may use only modules of a lower rank (the modules of one
//! rank use none of each other). Within `lesson`, `progress`, `session`, `serve` and `tui`
//! the files (a folder counts as one) import one another without a cycle. `serve` and
//! `cli` take from `tui` only the tutor's and the dashboard's constructors ([`FROM_TUI`]).
//!
//! The paths are read from the text, not resolved by the compiler: a `use` tree
//! (`crate::a::{b, c::{d, self}}`) and a path written inline are both read; comment lines
//! are skipped; in a file's `#[cfg(test)]` module `super` is the file's own module, and
//! what a test module imports counts for the ranks but not for the cycles.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The top-level modules, each with its rank: a module uses only lower ranks.
const RANK: &[(&str, u8)] = &[
    ("files", 0),
    ("printable", 0),
    ("text", 1),
    ("math", 2),
    ("expr", 3),
    ("check", 4),
    ("lesson", 5),
    ("progress", 6),
    ("lab", 7),
    ("class", 8),
    ("session", 8),
    ("tui", 9),
    ("serve", 10),
    ("cli", 11),
];

/// The modules whose files must import one another without a cycle.
const NO_FILE_CYCLES: &[&str] = &["lesson", "progress", "session", "serve", "tui"];

/// What `serve` and `cli` may take from `tui`: the tutor's constructors (the app, its
/// configuration, `assemble`) and the dashboard's.
const FROM_TUI: &[&[&str]] = &[
    &["app", "App"],
    &["app", "Config"],
    &["assemble"],
    &["desk", "Desk"],
];

/// One file: its module path (`tui::view::lesson`) and its text.
struct File {
    module: Vec<String>,
    text: String,
}

/// The module path of the file at `rel` (relative to `src/`), `None` for the binary.
fn module_of(rel: &Path) -> Option<Vec<String>> {
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let last = parts.pop()?;
    let stem = last.strip_suffix(".rs")?;
    match stem {
        "main" if parts.is_empty() => None,
        "lib" if parts.is_empty() => Some(parts),
        "mod" => Some(parts),
        _ => {
            parts.push(stem.to_string());
            Some(parts)
        }
    }
}

fn read_tree(dir: &Path, root: &Path, out: &mut Vec<File>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .expect("src/ is readable")
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            read_tree(&path, root, out);
        } else if let Some(module) = module_of(path.strip_prefix(root).expect("under src/"))
            // This file's tests write paths in strings.
            && module != ["layers"]
        {
            let text = std::fs::read_to_string(&path).expect("a source file is text");
            out.push(File { module, text });
        }
    }
}

/// Every path that starts at `crate` or `super` in `text`, made absolute for a file of
/// module `module` (a file's `#[cfg(test)] mod` is one level deeper).
fn paths_in(module: &[String], text: &str) -> Vec<(Vec<String>, bool)> {
    let mut out = Vec::new();
    let mut depth = module.to_vec();
    for line in text.lines() {
        let code = line.trim_start();
        if code.starts_with("#[cfg(test)]") {
            depth = module.to_vec();
            depth.push("tests".into());
        }
        if code.starts_with("//") {
            continue;
        }
        let bytes = code.as_bytes();
        let mut i = 0;
        while i < code.len() {
            let rest = &code[i..];
            let boundary = i == 0 || !is_ident(bytes[i - 1]) && bytes[i - 1] != b':';
            let start = ["crate::", "super::"]
                .iter()
                .find(|p| rest.starts_with(**p));
            match start {
                Some(_) if boundary => {
                    let (base, used) = base_of(&depth, rest);
                    let mut trees = Vec::new();
                    let read = tree(&rest[used..], base, &mut trees);
                    let test = depth.len() > module.len();
                    out.extend(trees.into_iter().map(|t| (t, test)));
                    i += used + read.max(1);
                }
                _ => i += rest.chars().next().map_or(1, char::len_utf8),
            }
        }
    }
    out
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// The module `crate::`/`super::super::…` at the start of `rest` names, seen from
/// `depth`, and how many bytes that took.
fn base_of(depth: &[String], rest: &str) -> (Vec<String>, usize) {
    if let Some(after) = rest.strip_prefix("crate::") {
        return (Vec::new(), rest.len() - after.len());
    }
    let mut base = depth.to_vec();
    let mut used = 0;
    while rest[used..].starts_with("super::") {
        base.pop();
        used += "super::".len();
    }
    (base, used)
}

/// Reads a path or a `use` tree from `s` below `prefix` into `out`; returns the bytes read.
fn tree(s: &str, prefix: Vec<String>, out: &mut Vec<Vec<String>>) -> usize {
    let bytes = s.as_bytes();
    let mut path = prefix;
    let mut i = 0;
    loop {
        while i < s.len() && bytes[i] == b' ' {
            i += 1;
        }
        if i < s.len() && bytes[i] == b'{' {
            i += 1;
            loop {
                while i < s.len() && matches!(bytes[i], b' ' | b',') {
                    i += 1;
                }
                if i >= s.len() || bytes[i] == b'}' {
                    return i + 1;
                }
                i += tree(&s[i..], path.clone(), out);
            }
        }
        let start = i;
        while i < s.len() && is_ident(bytes[i]) {
            i += 1;
        }
        let name = &s[start..i];
        if !name.is_empty() && name != "self" {
            path.push(name.to_string());
        }
        if s[i..].starts_with("::") {
            i += 2;
            continue;
        }
        out.push(path);
        return i;
    }
}

/// The import edges: (from file's module, to path), for every path that leaves its own
/// file, the path cut to the file that defines it (an item of `tui::view::theme` is
/// `tui::view::theme`; of `tui::view`, `tui::view`) when it names a module at all.
fn edges(files: &[File]) -> Vec<Edge> {
    let modules: BTreeSet<&[String]> = files.iter().map(|f| f.module.as_slice()).collect();
    let mut out = Vec::new();
    for f in files {
        for (path, test) in paths_in(&f.module, &f.text) {
            let file = (1..=path.len())
                .rev()
                .map(|n| path[..n].to_vec())
                .find(|m| modules.contains(m.as_slice()))
                .unwrap_or_else(|| path.clone());
            if file != f.module {
                out.push(Edge {
                    from: f.module.clone(),
                    path,
                    file,
                    test,
                });
            }
        }
    }
    out
}

/// One import: from the file of module `from`, `path`, defined in the file of module `file`;
/// `test` when it is in the file's `#[cfg(test)]` module.
struct Edge {
    from: Vec<String>,
    path: Vec<String>,
    file: Vec<String>,
    test: bool,
}

fn rank(top: &str) -> Option<u8> {
    RANK.iter().find(|(m, _)| *m == top).map(|&(_, r)| r)
}

/// What is wrong with the import edges; empty when the layers hold.
fn problems(edges: &[Edge]) -> Vec<String> {
    let mut found = BTreeSet::new();
    let mut within: BTreeMap<String, BTreeMap<String, BTreeSet<String>>> = BTreeMap::new();
    for Edge {
        from,
        path: to,
        file: target,
        test,
    } in edges
    {
        let (Some(a), Some(b)) = (from.first(), to.first()) else {
            continue;
        };
        if a != b {
            match (rank(a), rank(b)) {
                (Some(ra), Some(rb)) if rb < ra => {}
                (Some(_), Some(_)) => {
                    found.insert(format!(
                        "{} uses {} (upward)",
                        from.join("::"),
                        to.join("::")
                    ));
                }
                _ => {
                    found.insert(format!("{a} or {b} has no rank in RANK"));
                }
            }
        }
        if (a == "serve" || a == "cli") && b == "tui" {
            let item = &to[1..];
            let allowed =
                |ok: &&[&str]| ok.len() <= item.len() && ok.iter().zip(item).all(|(a, b)| a == b);
            if !FROM_TUI.iter().any(allowed) {
                found.insert(format!(
                    "{} uses {} (only the tutor's and the dashboard's constructors)",
                    from.join("::"),
                    to.join("::")
                ));
            }
        }
        // A test may read its file's neighbours (a lesson parsed to check it).
        let shipped = !test;
        if shipped
            && a == b
            && NO_FILE_CYCLES.contains(&a.as_str())
            && from.len() > 1
            && target.len() > 1
        {
            let (x, y) = (from[1..].join("::"), target[1..].join("::"));
            if x != y {
                let graph = within.entry(a.clone()).or_default();
                graph.entry(x).or_default().insert(y);
            }
        }
    }
    for (top, graph) in &within {
        for cycle in cycles(graph) {
            found.insert(format!("a cycle in {top}: {}", cycle.join(" → ")));
        }
    }
    found.into_iter().collect()
}

/// One cycle through each node that is on one (as the path that returns to it).
fn cycles(graph: &BTreeMap<String, BTreeSet<String>>) -> BTreeSet<Vec<String>> {
    let mut out = BTreeSet::new();
    for start in graph.keys() {
        // Breadth first from `start`'s successors back to `start`: the shortest cycle.
        let mut back: BTreeMap<&String, &String> = BTreeMap::new();
        let mut queue: Vec<&String> = graph[start].iter().collect();
        for n in &queue {
            back.insert(n, start);
        }
        let mut k = 0;
        while k < queue.len() && !back.contains_key(&start) {
            let n = queue[k];
            k += 1;
            for m in graph.get(n).into_iter().flatten() {
                if !back.contains_key(m) {
                    back.insert(m, n);
                    queue.push(m);
                }
            }
        }
        if back.contains_key(&start) {
            let mut cycle = vec![start.clone()];
            let mut n = back[&start];
            while n != start {
                cycle.push(n.clone());
                n = back[n];
            }
            cycle.push(start.clone());
            cycle.reverse();
            // The same cycle from its smallest node, so that it is listed once.
            let min = (0..cycle.len() - 1).min_by_key(|&i| &cycle[i]).unwrap_or(0);
            let mut turned: Vec<String> = cycle[min..cycle.len() - 1].to_vec();
            turned.extend_from_slice(&cycle[..min]);
            turned.push(turned[0].clone());
            out.insert(turned);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(s: &str) -> Vec<String> {
        s.split("::")
            .filter(|p| !p.is_empty())
            .map(str::to_string)
            .collect()
    }

    #[test]
    fn the_layers_hold() {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let mut files = Vec::new();
        read_tree(&src, &src, &mut files);
        assert!(files.len() > 100, "{} files", files.len());
        let found = problems(&edges(&files));
        assert!(
            found.is_empty(),
            "the layers are broken:\n{}",
            found.join("\n")
        );
    }

    #[test]
    fn paths_are_read_from_use_trees_and_inline() {
        let m = v("tui::view::lesson");
        let text = "use super::app::{App, Config};\nuse crate::lesson::{course::Course, self};\n\
                    // use crate::serve::x;\nlet x = crate::math::quat::mul(a, b);\n\
                    use super::super::session::host::Session;\n#[cfg(test)]\nmod tests {\n\
                    use super::*;\nuse super::super::theme::Theme;\n}";
        let got: Vec<Vec<String>> = paths_in(&m, text).into_iter().map(|(p, _)| p).collect();
        for want in [
            "tui::view::app::App",
            "tui::view::app::Config",
            "lesson::course::Course",
            "lesson",
            "math::quat::mul",
            "tui::session::host::Session",
            "tui::view::lesson",
            "tui::view::theme::Theme",
        ] {
            assert!(got.contains(&v(want)), "{want} in {got:?}");
        }
        assert!(!got.iter().any(|p| p.first().is_some_and(|s| s == "serve")));
    }

    #[test]
    fn an_import_upward_a_cycle_and_a_tui_internal_are_found() {
        let edge = |a: &str, b: &str| {
            let path = v(b);
            let file = path[..path.len().min(2)].to_vec();
            Edge {
                from: v(a),
                path,
                file,
                test: false,
            }
        };
        assert!(problems(&[edge("math::quat", "expr::value::Value")])[0].contains("upward"));
        assert!(problems(&[edge("lesson::live", "tui::stage::Live")])[0].contains("upward"));
        assert!(problems(&[edge("session::host", "tui::app::App")])[0].contains("upward"));
        let cycle = problems(&[
            edge("tui::app", "tui::keys::KEYS"),
            edge("tui::keys", "tui::memory::Memory"),
            edge("tui::memory", "tui::app::App"),
        ]);
        assert_eq!(cycle, ["a cycle in tui: app → keys → memory → app"]);
        assert!(
            problems(&[edge("serve::seat", "tui::view::theme::Theme")])[0].contains("constructors")
        );
        assert!(
            problems(&[
                edge("serve::tutor", "tui::app::Config"),
                edge("cli::tutor", "tui::assemble::open"),
                edge("serve::desk", "tui::desk::Desk"),
                edge("tui::app", "lesson::course::Course"),
            ])
            .is_empty()
        );
    }
}

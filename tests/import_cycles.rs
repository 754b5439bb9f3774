//! The modules of `src/` import each other in a tree-like way: no two modules reach each
//! other through their imports. An import is every path of a `use` tree (braces, `crate::`,
//! `super::`, `self::`) and every `crate::…`, `super::…` or `self::…` path written in code,
//! each resolved to the deepest module file it names; a module's own parent and children do
//! not count (a `mod.rs` declares its children, and they may use what it defines). Comments
//! and the `#[cfg(test)] mod tests` at a file's end are not read.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// A module's name (`tui::app`, `""` for the crate root) and whether its file is a
/// `mod.rs`, `lib.rs` or `main.rs`.
type Modules = BTreeMap<String, String>;

/// Every `.rs` file under `dir`, by module name, with its text.
fn read_modules(src: &Path) -> Modules {
    let mut out = Modules::new();
    let mut dirs = vec![src.to_path_buf()];
    while let Some(dir) = dirs.pop() {
        let entries = std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        for entry in entries {
            let path = entry.expect("a directory entry").path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|x| x == "rs") {
                let rel = path
                    .strip_prefix(src)
                    .expect("under src")
                    .with_extension("");
                let rel = rel.to_string_lossy().replace('\\', "/");
                let name = match rel.strip_suffix("/mod") {
                    Some(parent) => parent.to_string(),
                    None if rel == "lib" || rel == "main" => String::new(),
                    None => rel,
                };
                let text = std::fs::read_to_string(&path)
                    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                // lib.rs and main.rs are both the root: their imports are the root's.
                out.entry(name.replace('/', "::"))
                    .or_default()
                    .push_str(&text);
            }
        }
    }
    out
}

/// `text` without `//` comments (doc comments included) and without the test module that
/// starts at the first `#[cfg(test)] mod tests`.
fn code_of(text: &str) -> String {
    let mut code = String::with_capacity(text.len());
    for line in text.split_inclusive('\n') {
        match line.find("//") {
            Some(i) => {
                code.push_str(&line[..i]);
                if line.ends_with('\n') {
                    code.push('\n');
                }
            }
            None => code.push_str(line),
        }
    }
    match find_test_module(&code) {
        Some(at) => code[..at].to_string(),
        None => code,
    }
}

/// Where `#[cfg(test)]`, then white space, `mod`, white space and `tests` first stand.
fn find_test_module(code: &str) -> Option<usize> {
    const ATTR: &str = "#[cfg(test)]";
    let mut from = 0;
    while let Some(i) = code[from..].find(ATTR) {
        let at = from + i;
        let rest = code[at + ATTR.len()..].trim_start();
        if let Some(rest) = rest.strip_prefix("mod")
            && rest.starts_with(char::is_whitespace)
            && rest.trim_start().starts_with("tests")
        {
            return Some(at);
        }
        from = at + ATTR.len();
    }
    None
}

fn is_word(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The text of every `use …;` in `code` (from after `use` and its white space to the `;`).
fn use_trees(code: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut from = 0;
    while let Some(i) = code[from..].find("use") {
        let at = from + i;
        from = at + 3;
        let before = code[..at].chars().next_back();
        if before.is_some_and(is_word) {
            continue;
        }
        let rest = &code[at + 3..];
        let body = rest.trim_start();
        if body.len() == rest.len() {
            continue; // `user`, `used`: no white space after `use`
        }
        let Some(end) = body.find(';') else { break };
        if end == 0 {
            continue;
        }
        out.push(&body[..end]);
        from = code.len() - body.len() + end + 1;
    }
    out
}

/// A `use` tree as the paths it names: `a::{b, c::{d, e}}` → `a::b`, `a::c::d`, `a::c::e`.
fn expand(tree: &str) -> Vec<String> {
    let tree = tree.trim();
    let Some(open) = tree.find('{') else {
        return vec![tree.to_string()];
    };
    let head = &tree[..open];
    let close = tree.rfind('}').unwrap_or_else(|| {
        // No closing brace: up to the last character.
        tree.char_indices().next_back().map_or(0, |(i, _)| i)
    });
    let body = if close > open {
        &tree[open + 1..close]
    } else {
        ""
    };
    let mut parts = Vec::new();
    let (mut depth, mut current) = (0i32, String::new());
    for c in body.chars() {
        if c == ',' && depth == 0 {
            parts.push(std::mem::take(&mut current));
            continue;
        }
        depth += i32::from(c == '{') - i32::from(c == '}');
        current.push(c);
    }
    parts.push(current);
    parts
        .iter()
        .map(|p| p.trim())
        .filter(|p| !p.is_empty())
        .flat_map(|p| expand(p).into_iter().map(|q| format!("{head}{q}")))
        .collect()
}

/// Every `crate::…`, `super::…` and `self::…` path written in `code`.
fn code_paths(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let bytes = code.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let before = code[..i].chars().next_back();
        let starts = ["crate", "super", "self"]
            .into_iter()
            .find(|w| code[i..].starts_with(w));
        if let Some(word) = starts
            && !before.is_some_and(is_word)
        {
            let mut end = i + word.len();
            let mut segments = 0;
            while code[end..].starts_with("::") {
                let seg = &code[end + 2..];
                let first = seg.chars().next();
                if !first.is_some_and(|c| c.is_ascii_alphabetic() || c == '_') {
                    break;
                }
                let len = seg
                    .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                    .unwrap_or(seg.len());
                end += 2 + len;
                segments += 1;
            }
            if segments > 0 {
                out.push(code[i..end].to_string());
                i = end;
                continue;
            }
        }
        i += code[i..].chars().next().map_or(1, char::len_utf8);
    }
    out
}

/// The module a path in module `here` names: the deepest module of `modules` that its
/// leading segments spell (None for a path of another crate).
fn resolve(path: &str, here: &str, modules: &Modules) -> Option<String> {
    let path: String = path.chars().filter(|&c| c != ' ' && c != '\n').collect();
    let mut parts: Vec<&str> = path.split("::").filter(|p| !p.is_empty()).collect();
    let mut current: Vec<&str> = match parts.first() {
        Some(&"crate") => {
            parts.remove(0);
            Vec::new()
        }
        Some(&("super" | "self")) => {
            let mut current: Vec<&str> = if here.is_empty() {
                Vec::new()
            } else {
                here.split("::").collect()
            };
            while let Some(&first @ ("super" | "self")) = parts.first() {
                if first == "super" {
                    current.pop();
                }
                parts.remove(0);
            }
            current
        }
        _ => return None,
    };
    current.extend(parts);
    (0..=current.len())
        .rev()
        .map(|k| current[..k].join("::"))
        .find(|m| modules.contains_key(m))
}

/// Who imports whom: for each module, the modules its imports resolve to (neither itself,
/// nor its parents or children, nor the crate root), each with one path that made it.
fn import_graph(modules: &Modules) -> BTreeMap<String, BTreeMap<String, String>> {
    let mut graph = BTreeMap::new();
    for (here, text) in modules {
        let code = code_of(text);
        let mut paths: Vec<String> = use_trees(&code).into_iter().flat_map(expand).collect();
        paths.extend(code_paths(&code));
        let mut out: BTreeMap<String, String> = BTreeMap::new();
        for p in paths {
            let Some(to) = resolve(&p, here, modules) else {
                continue;
            };
            let related = to == *here
                || to.is_empty()
                || here.starts_with(&format!("{to}::"))
                || to.starts_with(&format!("{here}::"));
            if !related {
                out.entry(to).or_insert(p);
            }
        }
        graph.insert(here.clone(), out);
    }
    graph
}

/// The strongly connected components of more than one module (Tarjan).
fn cycles(graph: &BTreeMap<String, BTreeMap<String, String>>) -> Vec<Vec<String>> {
    struct Search<'a> {
        graph: &'a BTreeMap<String, BTreeMap<String, String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on_stack: BTreeSet<&'a str>,
        found: Vec<Vec<String>>,
    }
    impl<'a> Search<'a> {
        fn visit(&mut self, v: &'a str) {
            let n = self.index.len();
            self.index.insert(v, n);
            self.low.insert(v, n);
            self.stack.push(v);
            self.on_stack.insert(v);
            let graph = self.graph;
            for w in graph.get(v).into_iter().flat_map(|e| e.keys()) {
                let w = w.as_str();
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let low = self.low[v].min(self.low[w]);
                    self.low.insert(v, low);
                } else if self.on_stack.contains(w) {
                    let low = self.low[v].min(self.index[w]);
                    self.low.insert(v, low);
                }
            }
            if self.low[v] == self.index[v] {
                let mut component = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on_stack.remove(w);
                    component.push(w.to_string());
                    if w == v {
                        break;
                    }
                }
                if component.len() > 1 {
                    component.sort();
                    self.found.push(component);
                }
            }
        }
    }
    let mut search = Search {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        found: Vec::new(),
    };
    for v in graph.keys() {
        if !search.index.contains_key(v.as_str()) {
            search.visit(v);
        }
    }
    search.found
}

/// Each cycle with the imports inside it (`a -> b (crate::b::X)`), for the failure message.
fn describe(graph: &BTreeMap<String, BTreeMap<String, String>>, found: &[Vec<String>]) -> String {
    let mut out = String::new();
    for cycle in found {
        out += &format!("cycle of {} modules: {}\n", cycle.len(), cycle.join(", "));
        for from in cycle {
            for (to, path) in &graph[from] {
                if cycle.contains(to) {
                    out += &format!("  {from} -> {to}  ({path})\n");
                }
            }
        }
    }
    out
}

fn modules_of(files: &[(&str, &str)]) -> Modules {
    files
        .iter()
        .map(|(m, t)| (m.to_string(), t.to_string()))
        .collect()
}

#[test]
fn src_has_no_import_cycle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let modules = read_modules(&src);
    assert!(modules.contains_key("tui::app"), "read src/ whole");
    let graph = import_graph(&modules);
    let found = cycles(&graph);
    assert!(
        found.is_empty(),
        "modules of src/ that import each other:\n{}",
        describe(&graph, &found)
    );
}

#[test]
fn a_cycle_through_a_use_tree_and_a_code_path_is_found() {
    let modules = modules_of(&[
        ("", "mod a; mod b; mod c;"),
        ("a", "use crate::{b::{Thing, other}, x};\nfn f() {}"),
        ("b", "fn g() { let _ = crate::c::h(); }"),
        ("c", "fn h() { super::a::f() }"),
    ]);
    let graph = import_graph(&modules);
    assert_eq!(cycles(&graph), vec![vec!["a", "b", "c"]]);
    assert!(describe(&graph, &cycles(&graph)).contains("c -> a  (super::a::f)"));
}

#[test]
fn parents_children_comments_and_tests_are_no_imports() {
    let modules = modules_of(&[
        ("", "mod p;"),
        ("p", "mod child; use self::child::X; pub fn f() {}"),
        ("p::child", "use super::f; pub struct X;"),
        (
            "q",
            "// use crate::r::x;\n/// crate::r::y\nfn q() {}\n#[cfg(test)]\nmod tests { use crate::r::z; }",
        ),
        ("r", "use crate::q::q;"),
    ]);
    assert_eq!(cycles(&import_graph(&modules)), Vec::<Vec<String>>::new());
    // The same import outside a comment or the tests closes a cycle.
    let mut modules = modules;
    modules.insert("q".into(), "fn q() { crate::r::x() }".into());
    assert_eq!(cycles(&import_graph(&modules)), vec![vec!["q", "r"]]);
}

#[test]
fn paths_resolve_to_the_deepest_module_they_name() {
    let modules = modules_of(&[
        ("", ""),
        ("tui", ""),
        ("tui::app", ""),
        ("tui::view", ""),
        ("tui::view::map", ""),
    ]);
    let r = |p: &str, here: &str| resolve(p, here, &modules);
    assert_eq!(
        r("crate::tui::view::map::render", "x"),
        Some("tui::view::map".into())
    );
    assert_eq!(
        r("super::super::app::App", "tui::view::map"),
        Some("tui::app".into())
    );
    assert_eq!(r("super::view", "tui::app"), Some("tui::view".into()));
    assert_eq!(
        r("self::map::X", "tui::view"),
        Some("tui::view::map".into())
    );
    assert_eq!(r("ratatui::Frame", "tui::app"), None);
    assert_eq!(
        expand("super::{self, a::{b, c as d}, e}"),
        ["super::self", "super::a::b", "super::a::c as d", "super::e"]
    );
}

//! The house has no import circles (docs/architecture.md): reads every `use` declaration and
//! every `crate::…` / `super::…` / `self::…` path in `src/` (test code left out: `tests.rs`,
//! `*_tests.rs` and `#[cfg(test)]` items), resolves each to the module that defines the name
//! (following `use` imports, so a name reached through a parent's re-export counts as an arrow
//! to where it lives) and asserts
//!   1. the rooms (`model/<room>/`, the basics at `model/` itself, `solver`, `fmi`, …) form no
//!      circle;
//!   2. the files of `src/model/` and of `src/solver/` form no circle (a file's companion
//!      folder, `genset/…` beside `genset.rs`, counts as that file);
//!   3. nothing in `src/model/` or `src/solver/` imports from `src/fmi/`.
//!
//! A parent's arrow to its own descendants (a `mod.rs` re-exporting its files) is containment,
//! not an import, and is not counted.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

type ModPath = Vec<String>;

#[derive(Debug, PartialEq)]
enum Tok {
    Ident(String),
    Punct(char),
    Path, // `::`
}

/// The code of a Rust file as tokens, comments and literals removed.
fn tokens(src: &str) -> Vec<Tok> {
    let c: Vec<char> = src.chars().collect();
    let (mut i, mut out) = (0, Vec::new());
    while i < c.len() {
        let ch = c[i];
        let next = c.get(i + 1).copied().unwrap_or(' ');
        if ch == '/' && next == '/' {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && next == '*' {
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
        } else if ch == 'r' && (next == '#' || next == '"') && !c.get(i.wrapping_sub(1)).is_some_and(|p| p.is_alphanumeric() || *p == '_') {
            // raw string r"…", r#"…"#
            let mut j = i + 1;
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                out.push(Tok::Ident("r".into()));
                i += 1;
                continue;
            }
            j += 1;
            while j < c.len() && !(c[j] == '"' && (0..hashes).all(|h| c.get(j + 1 + h) == Some(&'#'))) {
                j += 1;
            }
            i = j + 1 + hashes;
        } else if ch == '"' {
            i += 1;
            while i < c.len() && c[i] != '"' {
                i += if c[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
        } else if ch == '\'' && (next == '\\' || c.get(i + 2) == Some(&'\'')) {
            i += 1;
            while i < c.len() && c[i] != '\'' {
                i += if c[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
        } else if ch.is_alphabetic() || ch == '_' {
            let start = i;
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            out.push(Tok::Ident(c[start..i].iter().collect()));
        } else if ch == ':' && next == ':' {
            out.push(Tok::Path);
            i += 2;
        } else {
            if !ch.is_whitespace() {
                out.push(Tok::Punct(ch));
            }
            i += 1;
        }
    }
    out
}

fn ident(t: Option<&Tok>) -> Option<&str> {
    match t {
        Some(Tok::Ident(s)) => Some(s),
        _ => None,
    }
}

/// Index after the item that starts at `i` (at its `;`, or its matching `}`).
fn skip_item(t: &[Tok], mut i: usize) -> usize {
    let mut depth = 0i32;
    while i < t.len() {
        match t[i] {
            Tok::Punct('{') => depth += 1,
            Tok::Punct('}') => {
                depth -= 1;
                if depth == 0 {
                    return i + 1;
                }
            }
            Tok::Punct(';') if depth == 0 => return i + 1,
            _ => {}
        }
        i += 1;
    }
    i
}

/// Expands a use tree at `i` into (path, name it binds) pairs; a glob binds "*".
fn use_tree(t: &[Tok], mut i: usize, prefix: &[String], out: &mut Vec<(ModPath, String)>) -> usize {
    let mut path = prefix.to_vec();
    loop {
        match t.get(i) {
            Some(Tok::Ident(s)) if s == "as" => {
                let alias = ident(t.get(i + 1)).unwrap_or("_").to_string();
                out.push((path.clone(), alias));
                return i + 2;
            }
            Some(Tok::Ident(s)) => {
                path.push(s.clone());
                i += 1;
            }
            Some(Tok::Path) => i += 1,
            Some(Tok::Punct('*')) => {
                out.push((path, "*".into()));
                return i + 1;
            }
            Some(Tok::Punct('{')) => {
                i += 1;
                while !matches!(t.get(i), Some(Tok::Punct('}')) | None) {
                    i = use_tree(t, i, &path, out);
                    if matches!(t.get(i), Some(Tok::Punct(','))) {
                        i += 1;
                    }
                }
                return i + 1;
            }
            _ => {
                if path.len() > prefix.len() {
                    let mut p = path.clone();
                    let name = p.last().cloned().unwrap_or_default();
                    if name == "self" {
                        p.pop();
                        let n = p.last().cloned().unwrap_or_default();
                        out.push((p, n));
                    } else {
                        out.push((p, name));
                    }
                }
                return i;
            }
        }
    }
}

/// One module (a file, or an inline `mod x { … }` in it).
#[derive(Default)]
struct Module {
    /// Names brought in by `use` (pub or not: a child sees its parent's), absolute paths.
    imports: BTreeMap<String, ModPath>,
    /// Paths it refers to, absolute but not yet resolved to their defining module.
    refs: Vec<ModPath>,
    /// The module whose file holds it (itself for a file module).
    file: ModPath,
}

/// `crate`, `super`, `self` made absolute from module `m`; a path relative to a child of `m`
/// too (`children`); None for paths into other crates.
fn absolute(m: &[String], p: &[String], is_child: &dyn Fn(&[String]) -> bool) -> Option<ModPath> {
    let first = p.first()?;
    let mut base: ModPath = m.to_vec();
    let mut k = 0;
    match first.as_str() {
        "crate" => {
            base.clear();
            k = 1;
        }
        "self" => k = 1,
        "super" => {
            while p.get(k).map(String::as_str) == Some("super") {
                base.pop();
                k += 1;
            }
        }
        _ => {
            let mut c = m.to_vec();
            c.push(first.clone());
            if !is_child(&c) {
                return None;
            }
        }
    }
    base.extend(p[k..].iter().cloned());
    Some(base)
}

struct House {
    modules: BTreeMap<ModPath, Module>,
    /// File modules: module path → is a `mod.rs` / `lib.rs`.
    files: BTreeMap<ModPath, bool>,
}

impl House {
    fn read(src: &Path) -> House {
        let mut files = BTreeMap::new();
        let mut stack = vec![src.to_path_buf()];
        let mut paths: Vec<(ModPath, PathBuf)> = Vec::new();
        while let Some(dir) = stack.pop() {
            for e in fs::read_dir(&dir).expect("read src/").flatten() {
                let p = e.path();
                let rel: Vec<String> = p.strip_prefix(src).unwrap().iter().map(|s| s.to_string_lossy().into_owned()).collect();
                if p.is_dir() {
                    if rel != ["bin"] {
                        stack.push(p);
                    }
                    continue;
                }
                let Some(stem) = rel.last().and_then(|f| f.strip_suffix(".rs")).map(str::to_string) else { continue };
                if stem == "tests" || stem.ends_with("_tests") {
                    continue;
                }
                let mut m: ModPath = rel[..rel.len() - 1].to_vec();
                let is_mod = stem == "mod" || (stem == "lib" && m.is_empty());
                if !is_mod {
                    m.push(stem);
                }
                files.insert(m.clone(), is_mod);
                paths.push((m, p));
            }
        }
        let mut house = House { modules: BTreeMap::new(), files };
        for (m, p) in paths {
            let text = fs::read_to_string(&p).expect("read a source file");
            house.parse(&m, &tokens(&text));
        }
        house
    }

    fn is_module(&self, p: &[String]) -> bool {
        self.files.contains_key(p) || self.modules.contains_key(p)
    }

    fn parse(&mut self, file: &ModPath, t: &[Tok]) {
        let mut scope: Vec<(ModPath, i32)> = vec![(file.clone(), 0)];
        let mut depth = 0i32;
        let mut i = 0;
        self.modules.entry(file.clone()).or_default().file = file.clone();
        let files = self.files.clone();
        let is_child = |c: &[String]| files.contains_key(c);
        while i < t.len() {
            let m = scope.last().unwrap().0.clone();
            match &t[i] {
                Tok::Punct('#') if matches!(t.get(i + 1), Some(Tok::Punct('['))) && ident(t.get(i + 2)) == Some("cfg") && ident(t.get(i + 4)) == Some("test") && matches!(t.get(i + 5), Some(Tok::Punct(')'))) => {
                    i = skip_item(t, i + 7);
                }
                Tok::Ident(s) if s == "mod" && matches!(t.get(i + 2), Some(Tok::Punct('{'))) => {
                    let mut inner = m.clone();
                    inner.push(ident(t.get(i + 1)).unwrap_or("_").to_string());
                    self.modules.entry(inner.clone()).or_default().file = file.clone();
                    depth += 1;
                    scope.push((inner, depth));
                    i += 3;
                }
                Tok::Ident(s) if s == "use" => {
                    let mut items = Vec::new();
                    let end = use_tree(t, i + 1, &[], &mut items);
                    for (p, name) in items {
                        if let Some(abs) = absolute(&m, &p, &is_child) {
                            let md = self.modules.entry(m.clone()).or_default();
                            md.refs.push(abs.clone());
                            if name != "*" {
                                md.imports.insert(name, abs);
                            }
                        }
                    }
                    i = skip_item(t, end);
                }
                Tok::Ident(s) if (s == "crate" || s == "super" || s == "self") && matches!(t.get(i + 1), Some(Tok::Path)) => {
                    let mut p = vec![s.clone()];
                    i += 1;
                    while matches!(t.get(i), Some(Tok::Path)) {
                        match ident(t.get(i + 1)) {
                            Some(n) => p.push(n.to_string()),
                            None => break,
                        }
                        i += 2;
                    }
                    if let Some(abs) = absolute(&m, &p, &is_child) {
                        self.modules.entry(m.clone()).or_default().refs.push(abs);
                    }
                }
                Tok::Punct('{') => {
                    depth += 1;
                    i += 1;
                }
                Tok::Punct('}') => {
                    if scope.last().is_some_and(|s| s.1 == depth) {
                        scope.pop();
                    }
                    depth -= 1;
                    i += 1;
                }
                _ => i += 1,
            }
        }
    }

    /// The module that defines what absolute path `p` names.
    fn resolve(&self, p: &[String], hops: usize) -> ModPath {
        let mut k = p.len();
        while k > 0 && !self.is_module(&p[..k]) {
            k -= 1;
        }
        let m = p[..k].to_vec();
        if hops < 16 {
            if let Some(name) = p.get(k) {
                if let Some(target) = self.modules.get(&m).and_then(|md| md.imports.get(name)) {
                    let mut q = target.clone();
                    q.extend(p[k + 1..].iter().cloned());
                    return self.resolve(&q, hops + 1);
                }
            }
        }
        m
    }

    /// Arrows between file modules: (from, to), containment left out.
    fn edges(&self) -> BTreeSet<(ModPath, ModPath)> {
        let mut out = BTreeSet::new();
        for md in self.modules.values() {
            for r in &md.refs {
                let to = self.resolve(r, 0);
                let to_file = self.modules.get(&to).map(|t| t.file.clone()).unwrap_or(to);
                if to_file.starts_with(&md.file) {
                    continue; // itself or a descendant
                }
                out.insert((md.file.clone(), to_file));
            }
        }
        out
    }

    /// The room of a file module: `model/<dir>` for a file in a folder of src/model/, `model`
    /// for the basics beside `model/mod.rs`, else the top module (`solver`, `fmi`, `units` …).
    fn room(&self, m: &[String]) -> String {
        match m {
            [] => "crate".into(),
            [top, sub, ..] if top == "model" && self.files.get(&m[..2]) == Some(&true) => format!("model/{sub}"),
            [top, ..] => top.clone(),
        }
    }

    /// The file a module's arrows count for at file level: its companion folder folds into it.
    fn unit(&self, m: &[String]) -> String {
        (2..=m.len()).map(|k| &m[..k]).find(|p| self.files.get(*p) == Some(&false)).unwrap_or(m).join("::")
    }
}

/// A circle in the graph, if any, as its nodes in order.
fn circle(edges: &BTreeSet<(String, String)>) -> Option<Vec<String>> {
    let mut next: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for (a, b) in edges {
        if a != b {
            next.entry(a).or_default().push(b);
        }
    }
    fn visit<'a>(n: &'a str, next: &BTreeMap<&'a str, Vec<&'a str>>, state: &mut BTreeMap<&'a str, u8>, path: &mut Vec<&'a str>) -> Option<Vec<String>> {
        match state.get(n) {
            Some(1) => {
                let at = path.iter().position(|p| *p == n).unwrap_or(0);
                let mut c: Vec<String> = path[at..].iter().map(|s| s.to_string()).collect();
                c.push(n.to_string());
                return Some(c);
            }
            Some(_) => return None,
            None => {}
        }
        state.insert(n, 1);
        path.push(n);
        for m in next.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, next, state, path) {
                return Some(c);
            }
        }
        path.pop();
        state.insert(n, 2);
        None
    }
    let mut state = BTreeMap::new();
    let nodes: Vec<&str> = next.keys().copied().collect();
    for n in nodes {
        if let Some(c) = visit(n, &next, &mut state, &mut Vec::new()) {
            return Some(c);
        }
    }
    None
}

/// Every circle found by taking out, after each one found, its first arrow (up to 50).
fn circles(edges: &BTreeSet<(String, String)>) -> Vec<Vec<String>> {
    let mut left = edges.clone();
    let mut out = Vec::new();
    while let Some(c) = circle(&left) {
        left.remove(&(c[0].clone(), c[1].clone()));
        out.push(c);
        if out.len() == 50 {
            break;
        }
    }
    out
}

fn house() -> (House, BTreeSet<(ModPath, ModPath)>) {
    // MODULE_GRAPH_SRC=<a src/ folder> checks another tree (e.g. an old commit's, unpacked)
    let src = std::env::var_os("MODULE_GRAPH_SRC").map(PathBuf::from).unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("src"));
    let h = House::read(&src);
    let e = h.edges();
    (h, e)
}

#[test]
fn the_reader_sees_the_imports() {
    let (h, e) = house();
    let has = |a: &str, b: &str| e.iter().any(|(x, y)| x.join("::") == a && y.join("::") == b);
    assert!(e.len() > 150, "only {} arrows read", e.len());
    assert!(has("model::plant", "solver"), "plant implements solver::System");
    assert!(h.files.keys().any(|m| m.join("::") == "fmi::variables::table"), "files found");
}

#[test]
fn rooms_have_no_circle() {
    let (h, e) = house();
    let rooms: BTreeSet<(String, String)> = e.iter().map(|(a, b)| (h.room(a), h.room(b))).collect();
    let found: Vec<String> = circles(&rooms)
        .iter()
        .map(|c| {
            let why: Vec<String> = c.windows(2).filter_map(|w| e.iter().find(|(a, b)| h.room(a) == w[0] && h.room(b) == w[1]).map(|(a, b)| format!("{} -> {}", a.join("::"), b.join("::")))).collect();
            format!("{} (e.g. {})", c.join(" -> "), why.join(", "))
        })
        .collect();
    assert!(found.is_empty(), "rooms in a circle:\n  {}", found.join("\n  "));
}

#[test]
fn files_of_model_and_solver_have_no_circle() {
    let (h, e) = house();
    let mut found = Vec::new();
    for top in ["model", "solver"] {
        let inside: BTreeSet<(String, String)> = e.iter().filter(|(a, b)| a.first().map(String::as_str) == Some(top) && b.first().map(String::as_str) == Some(top)).map(|(a, b)| (h.unit(a), h.unit(b))).collect();
        found.extend(circles(&inside).iter().map(|c| format!("src/{top}/: {}", c.join(" -> "))));
    }
    assert!(found.is_empty(), "files in a circle:\n  {}", found.join("\n  "));
}

#[test]
fn model_and_solver_do_not_import_the_fmi_layer() {
    let (_, e) = house();
    let up: Vec<String> = e.iter().filter(|(a, b)| matches!(a.first().map(String::as_str), Some("model" | "solver")) && b.first().map(String::as_str) == Some("fmi")).map(|(a, b)| format!("{} -> {}", a.join("::"), b.join("::"))).collect();
    assert!(up.is_empty(), "imports up into src/fmi/: {up:?}");
}

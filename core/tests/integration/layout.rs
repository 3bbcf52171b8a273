//! How the core's files depend on each other, read from its sources: no
//! circle, and no word of FMI.
//!
//! A file depends on the module a path in it names (`use crate::a::B`,
//! `super::b::C`, an inline `crate::tuning::X`). A path through a facade
//! (`lib.rs` or a `mod.rs` that re-exports) leads to the file that defines
//! what it names, so that a circle cannot hide behind a re-export. A
//! facade's own re-exports are the crate's API, not dependencies. Test
//! modules are left out: they may use anything of their module. Inside an
//! inline module (`mod sealed { use super::*; }`) `super` is read as the
//! file's parent: an edge too many at worst, which can only show a circle
//! that is not there, never hide one.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// A module's path from the crate root (`[]` is the crate, `["controller",
/// "law"]` is controller/law.rs).
type Module = Vec<String>;

struct File {
    text: String,
    /// `lib.rs` or a `mod.rs`.
    facade: bool,
}

fn read(dir: &Path, prefix: &Module, files: &mut BTreeMap<Module, File>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let mut module = prefix.clone();
        if path.is_dir() {
            module.push(name);
            read(&path, &module, files);
            continue;
        }
        let facade = name == "lib" || name == "mod";
        if !facade {
            module.push(name);
        }
        let text = strip(&std::fs::read_to_string(&path).unwrap());
        files.insert(module, File { text, facade });
    }
}

/// The code without comments and without `#[cfg(test)] mod tests { .. }`.
fn strip(text: &str) -> String {
    let code: String = text
        .lines()
        .map(|l| l.split("//").next().unwrap())
        .collect::<Vec<_>>()
        .join("\n");
    match code.find("#[cfg(test)]\nmod tests {") {
        Some(start) => code[..start].to_string(),
        None => code,
    }
}

/// Every path a `use` statement names, its braces expanded.
fn use_paths(text: &str) -> Vec<(bool, String)> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(k) = rest.find("use ") {
        let before = &rest[..k];
        let public = before.trim_end().ends_with("pub") || before.trim_end().ends_with(')');
        let at_start = before.is_empty() || before.ends_with(|c: char| c.is_whitespace());
        let end = rest[k..].find(';').map_or(rest.len(), |e| k + e);
        if at_start {
            expand("", rest[k + 4..end].trim(), &mut |p| out.push((public, p)));
        }
        rest = &rest[end.min(rest.len() - 1) + 1..];
    }
    out
}

fn expand(prefix: &str, tree: &str, out: &mut impl FnMut(String)) {
    let tree: String = tree.split_whitespace().collect();
    if let Some(open) = tree.find('{') {
        let head = format!("{prefix}{}", &tree[..open]);
        let inner = &tree[open + 1..tree.len() - 1];
        let (mut depth, mut from) = (0, 0);
        for (i, c) in inner.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    expand(&head, &inner[from..i], out);
                    from = i + 1;
                }
                _ => {}
            }
        }
        if from < inner.len() {
            expand(&head, &inner[from..], out);
        }
    } else if !tree.is_empty() {
        out(format!("{prefix}{}", tree.split("as").next().unwrap()));
    }
}

/// The inline paths `crate::..` and `super::..` outside `use` statements.
fn inline_paths(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for start in ["crate::", "super::"] {
        for (k, _) in text.match_indices(start) {
            let path: String = text[k..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
                .collect();
            out.push(path);
        }
    }
    out
}

struct Crate {
    files: BTreeMap<Module, File>,
}

impl Crate {
    /// The module `path` (seen from `from`) leads to: its longest module
    /// prefix, or through a facade's re-export the module that defines the
    /// item. `None`: outside the crate (`core::`, `nalgebra::`).
    fn resolve(&self, from: &Module, path: &str) -> Option<Module> {
        let mut parts = path.split("::").filter(|p| !p.is_empty());
        let mut at: Module = match parts.next()? {
            "crate" => Vec::new(),
            "super" => from[..from.len().checked_sub(1)?].to_vec(),
            "self" => from.clone(),
            first if self.files[from].facade => {
                // a facade's relative path names its child
                let mut m = from.clone();
                m.push(first.to_string());
                if !self.files.contains_key(&m) {
                    return None;
                }
                m
            }
            _ => return None,
        };
        for part in parts {
            let mut next = at.clone();
            next.push(part.to_string());
            if self.files.contains_key(&next) {
                at = next;
            } else if self.files[&at].facade {
                return Some(self.reexported(&at, part).unwrap_or(at));
            } else {
                break;
            }
        }
        Some(at)
    }

    /// The module that defines `item`, re-exported by the facade `facade`.
    fn reexported(&self, facade: &Module, item: &str) -> Option<Module> {
        use_paths(&self.files[facade].text)
            .into_iter()
            .filter(|(public, p)| *public && p.rsplit("::").next() == Some(item))
            .find_map(|(_, p)| self.resolve(facade, &p))
            .filter(|m| m != facade)
    }

    fn edges(&self) -> BTreeMap<Module, BTreeSet<Module>> {
        let mut edges = BTreeMap::new();
        for (module, file) in &self.files {
            let mut to = BTreeSet::new();
            let uses = use_paths(&file.text);
            let reexports: Vec<_> = uses.iter().filter(|(p, _)| *p && file.facade).collect();
            let paths = uses
                .iter()
                .filter(|u| !reexports.contains(u))
                .map(|(_, p)| p.clone())
                .chain(inline_paths(&file.text));
            for path in paths {
                if let Some(target) = self.resolve(module, &path) {
                    if &target != module {
                        to.insert(target);
                    }
                }
            }
            edges.insert(module.clone(), to);
        }
        edges
    }
}

fn core() -> Crate {
    let mut files = BTreeMap::new();
    read(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &Vec::new(),
        &mut files,
    );
    Crate { files }
}

fn name(m: &Module) -> String {
    if m.is_empty() {
        "lib".into()
    } else {
        m.join("::")
    }
}

#[test]
fn the_core_s_files_depend_on_each_other_without_a_circle() {
    let c = core();
    let edges = c.edges();
    // the dependencies this reading must find, or it reads nothing
    let uses = |a: &str, b: &str| {
        edges
            .iter()
            .any(|(m, to)| name(m) == a && to.iter().any(|t| name(t) == b))
    };
    assert!(uses("controller::with_tank", "controller::law"));
    assert!(uses("controller::law", "controller::plan"));
    assert!(uses("reference", "sample"));
    assert!(uses("controller::step", "reference"));
    // depth-first search, reporting the first circle
    fn visit(
        m: &Module,
        edges: &BTreeMap<Module, BTreeSet<Module>>,
        path: &mut Vec<Module>,
        done: &mut BTreeSet<Module>,
    ) {
        if done.contains(m) {
            return;
        }
        if let Some(k) = path.iter().position(|p| p == m) {
            let circle: Vec<String> = path[k..].iter().chain([m]).map(name).collect();
            panic!("a circle: {}", circle.join(" -> "));
        }
        path.push(m.clone());
        for t in &edges[m] {
            visit(t, edges, path, done);
        }
        path.pop();
        done.insert(m.clone());
    }
    let mut done = BTreeSet::new();
    for m in edges.keys() {
        visit(m, &edges, &mut Vec::new(), &mut done);
    }
    assert!(edges.len() >= 20, "{} files", edges.len());
}

/// The crate's circle finder finds a circle (so that its silence means something).
#[test]
fn a_circle_through_a_facade_is_found() {
    let mut c = core();
    // reference.rs importing the controller's Step through the crate root
    let reference = vec!["reference".to_string()];
    c.files.get_mut(&reference).unwrap().text += "\nuse crate::Step;\n";
    let edges = c.edges();
    let step = vec!["controller".to_string(), "step".to_string()];
    assert!(edges[&reference].contains(&step), "{:?}", edges[&reference]);
    assert!(edges[&step].contains(&reference));
}

#[test]
fn the_core_speaks_no_fmi() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let words = ["fmi", "fmu", "fmus", "importer", "fmpy", "libcosim", "ssp"];
    let mut found = Vec::new();
    let mut files = vec![dir.join("Cargo.toml")];
    let mut dirs = vec![dir.join("src")];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                dirs.push(p);
            } else {
                files.push(p);
            }
        }
    }
    for f in files {
        for (i, line) in std::fs::read_to_string(&f).unwrap().lines().enumerate() {
            let lower = line.to_lowercase();
            let said = lower
                .split(|c: char| !c.is_alphanumeric())
                .any(|w| words.contains(&w));
            if said {
                found.push(format!("{}:{}: {line}", f.display(), i + 1));
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

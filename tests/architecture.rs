//! The module graph keeps the floors of ARCHITECTURE.md: no file of `src/` imports a
//! module on a higher floor, and neither the files nor the top-level modules import each
//! other in a circle.
//!
//! An import is every path `crate::...` or `super::...` in code (not in comments) of the
//! library, and every `robofmu::...` of the binary (`src/main.rs`, `src/cli/`). A path is
//! resolved to the file that defines its item: through a folder's `mod.rs` when it
//! re-exports the item from one of its files (`pub use file::{Item, ...}`).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

const SRC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/src");
const ARCHITECTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/ARCHITECTURE.md");

/// A file of src/ by its path below src/, e.g. `tuning/bounds.rs`.
type File = String;

/// The source files below src/, relative to it.
fn source_files() -> Vec<File> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out.push(path);
            }
        }
    }
    let mut paths = Vec::new();
    walk(Path::new(SRC), &mut paths);
    let mut files: Vec<File> = paths
        .iter()
        .map(|p| p.strip_prefix(SRC).unwrap().to_string_lossy().replace('\\', "/"))
        .collect();
    files.sort();
    files
}

/// The code of a file without its comments and string literals' contents.
fn code_of(text: &str) -> String {
    let mut code = String::with_capacity(text.len());
    for line in text.lines() {
        let mut in_string = false;
        let mut previous = ' ';
        let mut kept = String::new();
        for (k, c) in line.char_indices() {
            if !in_string && c == '/' && line[k..].starts_with("//") {
                break;
            }
            // A quote that is a char literal ('"') opens no string.
            let char_literal = previous == '\'' && line[k + 1..].starts_with('\'');
            if c == '"' && previous != '\\' && !char_literal {
                in_string = !in_string;
            }
            if !in_string || c == '"' {
                kept.push(c);
            }
            previous = c;
        }
        code.push_str(&kept);
        code.push('\n');
    }
    code
}

/// Expands a use tree (`a::{b::{C, D}, E as F, self}`) into its paths.
fn expand_use_tree(tree: &str) -> Vec<String> {
    let tree = tree.trim();
    let Some(open) = tree.find('{') else {
        let path = tree.split(" as ").next().unwrap().trim();
        return vec![path.to_owned()];
    };
    let prefix = tree[..open].trim_end_matches("::");
    let inner = &tree[open + 1..tree.rfind('}').unwrap()];
    let mut items = Vec::new();
    let (mut depth, mut start) = (0, 0);
    for (k, c) in inner.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                items.push(&inner[start..k]);
                start = k + 1;
            }
            _ => {}
        }
    }
    items.push(&inner[start..]);
    items
        .into_iter()
        .filter(|item| !item.trim().is_empty())
        .flat_map(expand_use_tree)
        .map(|path| {
            if path == "self" {
                prefix.to_owned()
            } else {
                format!("{prefix}::{path}")
            }
        })
        .collect()
}

/// The `use` statements of some code: (is it `pub use`, its paths).
fn use_statements(code: &str) -> Vec<(bool, Vec<String>)> {
    let mut statements = Vec::new();
    let mut rest = code;
    while let Some(k) = find_word(rest, "use") {
        let before = rest[..k].trim_end();
        let public = before.ends_with("pub") || before.ends_with("pub(crate)");
        let end = rest[k..].find(';').map_or(rest.len(), |e| k + e);
        let tree: String = rest[k + 3..end].split_whitespace().collect::<Vec<_>>().join(" ");
        statements.push((public, expand_use_tree(&tree)));
        rest = &rest[end..];
    }
    statements
}

/// Where `word` stands as a whole word at the start of a statement.
fn find_word(text: &str, word: &str) -> Option<usize> {
    let mut from = 0;
    while let Some(k) = text[from..].find(word).map(|k| from + k) {
        let before = text[..k].chars().last().unwrap_or('\n');
        let after = text[k + word.len()..].chars().next().unwrap_or(' ');
        if (before.is_whitespace() || before == ';' || before == '{' || before == '}') && after == ' ' {
            return Some(k);
        }
        from = k + word.len();
    }
    None
}

/// Paths written in code outside `use` statements, e.g. `crate::spatial::Motion::ZERO`.
fn inline_paths(code: &str, root: &str) -> Vec<String> {
    let mut paths = Vec::new();
    let needle = format!("{root}::");
    let mut from = 0;
    while let Some(k) = code[from..].find(&needle).map(|k| from + k) {
        let before = code[..k].chars().last().unwrap_or(' ');
        let end = code[k..]
            .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
            .map_or(code.len(), |e| k + e);
        if !(before.is_alphanumeric() || before == '_' || before == ':') {
            paths.push(code[k..end].trim_end_matches(':').to_owned());
        }
        from = end;
    }
    paths
}

/// The folder a file's `super` and own submodules are in: `a/b.rs` -> (`a`, `a/b`),
/// `a/mod.rs` -> (``, `a`).
fn module_dir(file: &str) -> (String, String) {
    let own = file
        .strip_suffix("/mod.rs")
        .map(str::to_owned)
        .unwrap_or_else(|| file.trim_end_matches(".rs").to_owned());
    let own = match own.as_str() {
        "lib" | "main" => String::new(),
        _ => own,
    };
    let parent = own.rsplit_once('/').map_or(String::new(), |(p, _)| p.to_owned());
    (parent, own)
}

struct Sources {
    files: BTreeSet<File>,
    /// For a folder's mod.rs: the items it re-exports and the file each comes from.
    reexports: BTreeMap<File, BTreeMap<String, File>>,
}

impl Sources {
    /// The file of a module path below src/ (`a/b` -> `a/b.rs` or `a/b/mod.rs`).
    fn module_file(&self, module: &str) -> Option<File> {
        [format!("{module}.rs"), format!("{module}/mod.rs")]
            .into_iter()
            .find(|f| self.files.contains(f))
    }

    /// The file that defines the item at `segments` below the module folder `base`: the
    /// deepest module the path names, then through that module's re-exports.
    fn resolve(&self, base: &str, segments: &[&str]) -> Option<File> {
        let mut module = base.to_owned();
        let mut file = None;
        let mut used = 0;
        for (k, segment) in segments.iter().enumerate() {
            let next = if module.is_empty() {
                segment.to_string()
            } else {
                format!("{module}/{segment}")
            };
            match self.module_file(&next) {
                Some(f) => {
                    module = next;
                    file = Some(f);
                    used = k + 1;
                }
                None => break,
            }
        }
        let file = file?;
        match segments.get(used) {
            Some(item) => Some(
                self.reexports
                    .get(&file)
                    .and_then(|items| items.get(*item))
                    .cloned()
                    .unwrap_or(file),
            ),
            None => Some(file),
        }
    }

    /// The file a path in `file` points at, if it is one of this crate's.
    fn target(&self, file: &str, path: &str, binary: bool) -> Option<File> {
        let segments: Vec<&str> = path.split("::").collect();
        let (parent, own) = module_dir(file);
        match segments[0] {
            "crate" if binary => {
                // The binary's crate root is main.rs; its modules live beside it.
                self.resolve("", &segments[1..])
            }
            "crate" => self.resolve("", &segments[1..]),
            "robofmu" if binary => self.resolve("", &segments[1..]),
            "super" => {
                let mut base = if file.ends_with("mod.rs") {
                    parent.clone()
                } else {
                    own.rsplit_once('/').map_or(String::new(), |(p, _)| p.to_owned())
                };
                let mut rest = &segments[1..];
                while rest.first() == Some(&"super") {
                    base = base.rsplit_once('/').map_or(String::new(), |(p, _)| p.to_owned());
                    rest = &rest[1..];
                }
                if rest.is_empty() {
                    return self.module_file(&base).or(Some(if base.is_empty() {
                        "lib.rs".to_owned()
                    } else {
                        base
                    }));
                }
                match self.resolve(&base, rest) {
                    Some(found) => Some(found),
                    // An item of the parent module itself.
                    None => self.module_file(&base),
                }
            }
            "self" => self.resolve(&own, &segments[1..]),
            _ => self.resolve(&own, &segments),
        }
    }
}

fn is_binary(file: &str) -> bool {
    file == "main.rs" || file.starts_with("cli/")
}

/// The top-level module a file belongs to; the binary's files are `cli`.
fn top_module(file: &str) -> Option<String> {
    if is_binary(file) {
        return Some("cli".to_owned());
    }
    match file {
        "lib.rs" => None,
        _ => Some(file.split('/').next().unwrap().trim_end_matches(".rs").to_owned()),
    }
}

/// Every import of every file: file -> files it imports (itself left out).
fn import_graph() -> BTreeMap<File, BTreeSet<File>> {
    let files = source_files();
    let texts: BTreeMap<File, String> = files
        .iter()
        .map(|f| {
            (
                f.clone(),
                code_of(&std::fs::read_to_string(Path::new(SRC).join(f)).unwrap()),
            )
        })
        .collect();
    let mut sources = Sources {
        files: files.iter().cloned().collect(),
        reexports: BTreeMap::new(),
    };
    // A folder's re-exports of its own files: `pub use file::{A, B}` in a/mod.rs.
    for (file, code) in &texts {
        let (_, own) = module_dir(file);
        let mut items = BTreeMap::new();
        for (public, paths) in use_statements(code) {
            for path in paths.iter().filter(|_| public) {
                let segments: Vec<&str> = path.split("::").collect();
                if let (Some(item), Some(found)) = (
                    segments.last(),
                    sources.resolve(&own, &segments[..segments.len() - 1]),
                ) {
                    items.insert(item.to_string(), found);
                }
            }
        }
        sources.reexports.insert(file.clone(), items);
    }
    let mut graph = BTreeMap::new();
    for (file, code) in &texts {
        let binary = is_binary(file);
        let mut paths: Vec<String> = use_statements(code)
            .into_iter()
            // A folder's re-exports are its interface, not what it depends on.
            .filter(|(public, _)| !(*public && file.ends_with("mod.rs")))
            .flat_map(|(_, paths)| paths)
            .collect();
        for root in ["crate", "super", "robofmu"] {
            paths.extend(inline_paths(code, root));
        }
        let targets: BTreeSet<File> = paths
            .iter()
            .filter(|p| {
                let root = p.split("::").next().unwrap();
                matches!(root, "crate" | "super" | "self") || (binary && root == "robofmu")
            })
            .filter_map(|p| sources.target(file, p, binary))
            .filter(|target| target != file && sources.files.contains(target))
            .filter(|target| binary || !is_binary(target))
            .collect();
        graph.insert(file.clone(), targets);
    }
    graph
}

/// The floors of ARCHITECTURE.md's table, bottom first: module -> floor number.
fn floors() -> BTreeMap<String, usize> {
    let text = std::fs::read_to_string(ARCHITECTURE).expect("ARCHITECTURE.md at the repository root");
    let section = text
        .split("## Floors")
        .nth(1)
        .expect("ARCHITECTURE.md has a section '## Floors'");
    let mut floors = BTreeMap::new();
    for line in section.lines().filter(|l| l.starts_with('|')) {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let Ok(floor) = cells[1].parse::<usize>() else {
            continue;
        };
        for module in cells[2].split(',') {
            let module = module.trim().trim_matches('`');
            floors.insert(module.to_owned(), floor);
        }
    }
    assert!(
        !floors.is_empty(),
        "ARCHITECTURE.md's Floors table lists no module"
    );
    floors
}

/// A circle in `graph`, if it has one, as the nodes along it.
fn find_cycle<N: Ord + Clone>(graph: &BTreeMap<N, BTreeSet<N>>) -> Option<Vec<N>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        Open,
        Done,
    }
    fn visit<N: Ord + Clone>(
        node: &N,
        graph: &BTreeMap<N, BTreeSet<N>>,
        marks: &mut BTreeMap<N, Mark>,
        path: &mut Vec<N>,
    ) -> Option<Vec<N>> {
        match marks.get(node) {
            Some(Mark::Done) => return None,
            Some(Mark::Open) => {
                let start = path.iter().position(|n| n == node).unwrap();
                let mut cycle = path[start..].to_vec();
                cycle.push(node.clone());
                return Some(cycle);
            }
            None => {}
        }
        marks.insert(node.clone(), Mark::Open);
        path.push(node.clone());
        for next in graph.get(node).into_iter().flatten() {
            if let Some(cycle) = visit(next, graph, marks, path) {
                return Some(cycle);
            }
        }
        path.pop();
        marks.insert(node.clone(), Mark::Done);
        None
    }
    let mut marks = BTreeMap::new();
    graph
        .keys()
        .find_map(|node| visit(node, graph, &mut marks, &mut Vec::new()))
}

#[test]
fn use_trees_expand_into_paths() {
    assert_eq!(
        expand_use_tree("crate::a::{b::{C, D as E}, self, F}"),
        ["crate::a::b::C", "crate::a::b::D", "crate::a", "crate::a::F"]
    );
    let code = code_of("pub use x::{A, B};\n// use y::Z;\nfn f() { crate::m::g(\"crate::s\"); }\n");
    assert_eq!(
        use_statements(&code),
        [(true, vec!["x::A".to_owned(), "x::B".to_owned()])]
    );
    assert_eq!(inline_paths(&code, "crate"), ["crate::m::g"]);
}

#[test]
fn the_cycle_finder_finds_a_circle() {
    let graph: BTreeMap<u8, BTreeSet<u8>> = [(1, [2].into()), (2, [3].into()), (3, [1].into())]
        .into_iter()
        .collect();
    assert_eq!(find_cycle(&graph), Some(vec![1, 2, 3, 1]));
    let graph: BTreeMap<u8, BTreeSet<u8>> = [(1, [2].into()), (2, [].into())].into_iter().collect();
    assert_eq!(find_cycle(&graph), None);
}

#[test]
fn no_file_imports_a_higher_floor() {
    let floors = floors();
    let mut upward = Vec::new();
    for (file, targets) in import_graph() {
        let Some(module) = top_module(&file) else { continue };
        let floor = *floors.get(&module).unwrap_or_else(|| {
            panic!("ARCHITECTURE.md's Floors table has no row for module `{module}` (src/{file})")
        });
        for target in targets {
            let Some(to) = top_module(&target) else { continue };
            if floors[&to] > floor {
                upward.push(format!(
                    "src/{file} ({module}, floor {floor}) -> src/{target} ({to}, floor {})",
                    floors[&to]
                ));
            }
        }
    }
    assert!(upward.is_empty(), "imports up the floors:\n{}", upward.join("\n"));
}

#[test]
fn no_files_import_each_other_in_a_circle() {
    let graph = import_graph();
    if let Some(cycle) = find_cycle(&graph) {
        panic!("files import each other in a circle: {}", cycle.join(" -> "));
    }
}

#[test]
fn no_modules_import_each_other_in_a_circle() {
    let mut modules: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (file, targets) in import_graph() {
        let Some(module) = top_module(&file) else { continue };
        let entry = modules.entry(module.clone()).or_default();
        entry.extend(
            targets
                .iter()
                .filter_map(|t| top_module(t))
                .filter(|t| *t != module),
        );
    }
    if let Some(cycle) = find_cycle(&modules) {
        panic!("modules import each other in a circle: {}", cycle.join(" -> "));
    }
}

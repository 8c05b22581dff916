//! Tidy checks, in the spirit of rust-analyzer's: invariants that ARCHITECTURE.md states,
//! checked on the workspace's manifests and sources, so that they fail when the code
//! drifts from the words. Each check is a function over parsed input with unit tests on
//! small synthetic workspaces (showing it can fail), and one test runs it on this
//! workspace.
//!
//! - Dependency direction: frameworks know nothing of the simulator, the tasks or the
//!   analysis; `planning` knows nothing of behavior trees, topics or the simulator; `sim`
//!   nothing of behavior trees or the tasks; the analyzer library nothing of the tasks.
//! - The physics engine (rapier2d and the parry and glam crates under it) is named only in
//!   `tasks/sim/src/physics.rs`, whose interface to the rest of the crate names none of
//!   its types.
//! - Every source module is in ARCHITECTURE.md's code map.
//! - Every file path that a document (the Markdown files, `reuse.toml`'s comments) or a
//!   module comment (`//!`) names exists: nothing cites a file the repository does not
//!   contain.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use syn::visit::Visit;

/// Crate names of the physics engine.
const ENGINE: [&str; 6] = ["rapier2d", "parry2d", "parry", "glam", "glamx", "rapier"];

/// The only file that may name the physics engine.
const PHYSICS: &str = "tasks/sim/src/physics.rs";

/// A dependency direction: `krate` must not know any of `forbidden`, as `invariant` says.
struct Direction {
    krate: &'static str,
    forbidden: &'static [&'static str],
    invariant: &'static str,
}

/// The directions of ARCHITECTURE.md's invariants. `tasks` and `harness` are the tasks'
/// and the binary's crates.
const DIRECTIONS: &[Direction] = &[
    Direction {
        krate: "classical_bt",
        forbidden: &[
            "structural_bt",
            "topic_service",
            "sim",
            "planning",
            "tasks",
            "analysis",
            "harness",
        ],
        invariant: "classical_bt has no dependency on any other workspace crate",
    },
    Direction {
        krate: "structural_bt",
        forbidden: &[
            "topic_service",
            "sim",
            "planning",
            "tasks",
            "analysis",
            "harness",
        ],
        invariant: "structural_bt depends only on classical_bt among workspace crates",
    },
    Direction {
        krate: "topic_service",
        forbidden: &[
            "classical_bt",
            "structural_bt",
            "sim",
            "planning",
            "tasks",
            "analysis",
            "harness",
        ],
        invariant: "topic_service knows nothing about the simulator, the tasks or behavior trees",
    },
    Direction {
        krate: "planning",
        forbidden: &[
            "classical_bt",
            "structural_bt",
            "topic_service",
            "sim",
            "tasks",
            "analysis",
            "harness",
        ],
        invariant: "planning knows nothing about behavior trees, topics or the simulator",
    },
    Direction {
        krate: "sim",
        forbidden: &[
            "classical_bt",
            "structural_bt",
            "tasks",
            "analysis",
            "harness",
        ],
        invariant: "sim knows nothing about behavior trees or the tasks' implementations",
    },
    Direction {
        krate: "analysis",
        forbidden: &["planning", "sim", "tasks", "harness"],
        invariant: "the analyzer library knows nothing of the tasks",
    },
];

/// One workspace package.
struct Package {
    name: String,
    /// Its directory, relative to the workspace root (`/`-separated).
    dir: String,
    manifest: toml::Table,
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the tests crate is inside the workspace")
        .to_path_buf()
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn manifest(path: &Path) -> toml::Table {
    read(path)
        .parse()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn packages(root: &Path) -> Vec<Package> {
    let workspace = manifest(&root.join("Cargo.toml"));
    let members = workspace["workspace"]["members"]
        .as_array()
        .expect("workspace.members is a list");
    members
        .iter()
        .map(|m| {
            let dir = m.as_str().expect("a member is a path").to_owned();
            let manifest = manifest(&root.join(&dir).join("Cargo.toml"));
            let name = manifest["package"]["name"]
                .as_str()
                .expect("package.name")
                .to_owned();
            Package {
                name,
                dir,
                manifest,
            }
        })
        .collect()
}

/// Every dependency of a manifest (normal, dev and build, target-specific ones included):
/// its crate name (the `package` it renames, if any) and the table it is in.
fn dependencies(manifest: &toml::Table) -> Vec<(String, String)> {
    let mut tables: Vec<(String, &toml::Table)> = Vec::new();
    let kinds = ["dependencies", "dev-dependencies", "build-dependencies"];
    for kind in kinds {
        if let Some(t) = manifest.get(kind).and_then(|v| v.as_table()) {
            tables.push((kind.to_owned(), t));
        }
    }
    if let Some(targets) = manifest.get("target").and_then(|v| v.as_table()) {
        for (cfg, t) in targets {
            for kind in kinds {
                if let Some(t) = t.get(kind).and_then(|v| v.as_table()) {
                    tables.push((format!("target.{cfg}.{kind}"), t));
                }
            }
        }
    }
    let mut out = Vec::new();
    for (kind, table) in tables {
        for (key, value) in table {
            let name = value.get("package").and_then(|p| p.as_str()).unwrap_or(key);
            out.push((name.to_owned(), kind.clone()));
        }
    }
    out
}

/// Whether a package builds a binary (its manifest's dependencies then serve the binary
/// too, and its library is checked by its sources alone).
fn has_binary(dir: &Path, manifest: &toml::Table) -> bool {
    dir.join("src/main.rs").exists()
        || manifest
            .get("bin")
            .and_then(|b| b.as_array())
            .is_some_and(|b| !b.is_empty())
}

/// Dependencies of package `name` against the directions. A package that builds a
/// binary is skipped: its library is checked by [`source_violations`].
fn manifest_violations(name: &str, manifest: &toml::Table, binary: bool) -> Vec<String> {
    let Some(direction) = DIRECTIONS.iter().find(|d| d.krate == name) else {
        return Vec::new();
    };
    if binary {
        return Vec::new();
    }
    dependencies(manifest)
        .into_iter()
        .filter(|(dep, _)| direction.forbidden.contains(&dep.as_str()))
        .map(|(dep, kind)| {
            format!(
                "{name}'s manifest has {dep} in [{kind}], against \"{}\"",
                direction.invariant
            )
        })
        .collect()
}

/// A parsed source file, with its path for messages.
struct Source {
    path: String,
    file: syn::File,
}

fn parse(path: &str, text: &str) -> Source {
    Source {
        path: path.to_owned(),
        file: syn::parse_file(text).unwrap_or_else(|e| panic!("{path}: {e}")),
    }
}

/// The files of a crate's module tree from its root file, following `mod name;` through
/// inline modules (the workspace uses no `#[path]`); each with its module path (`a/b` for
/// `crate::a::b`, empty for the root).
fn module_tree(root_file: &Path) -> Vec<(PathBuf, String, syn::File)> {
    fn walk(
        items: &[syn::Item],
        dir: &Path,
        module: &str,
        out: &mut Vec<(PathBuf, String, syn::File)>,
    ) {
        for item in items {
            let syn::Item::Mod(m) = item else { continue };
            let name = m.ident.to_string();
            let path = if module.is_empty() {
                name.clone()
            } else {
                format!("{module}/{name}")
            };
            match &m.content {
                Some((_, inner)) => walk(inner, &dir.join(&name), &path, out),
                None => {
                    let file = if dir.join(format!("{name}.rs")).exists() {
                        dir.join(format!("{name}.rs"))
                    } else {
                        dir.join(&name).join("mod.rs")
                    };
                    let parsed = syn::parse_file(&read(&file))
                        .unwrap_or_else(|e| panic!("{}: {e}", file.display()));
                    let sub = if file.file_name().is_some_and(|f| f == "mod.rs") {
                        file.parent().expect("a file has a directory").to_path_buf()
                    } else {
                        dir.join(&name)
                    };
                    let items = parsed.items.clone();
                    out.push((file, path.clone(), parsed));
                    walk(&items, &sub, &path, out);
                }
            }
        }
    }
    let parsed = syn::parse_file(&read(root_file))
        .unwrap_or_else(|e| panic!("{}: {e}", root_file.display()));
    let dir = root_file.parent().expect("a file has a directory");
    let items = parsed.items.clone();
    let mut out = vec![(root_file.to_path_buf(), String::new(), parsed)];
    walk(&items, dir, "", &mut out);
    out
}

/// The crate names a file's code refers to: the first segment of every path of two or more
/// segments (or with a leading `::`), of every `use` and of every `extern crate`, with the
/// line and whether a leading `::` or `extern crate` makes it a crate for certain. A
/// single-segment path is a local name, not a crate.
#[derive(Default)]
struct CrateRefs {
    found: Vec<(String, usize, bool)>,
}

impl CrateRefs {
    fn push(&mut self, ident: &syn::Ident, absolute: bool) {
        self.found
            .push((ident.to_string(), ident.span().start().line, absolute));
    }
}

impl<'ast> Visit<'ast> for CrateRefs {
    fn visit_path(&mut self, path: &'ast syn::Path) {
        if let Some(first) = path.segments.first()
            && (path.segments.len() > 1 || path.leading_colon.is_some())
        {
            self.push(&first.ident, path.leading_colon.is_some());
        }
        syn::visit::visit_path(self, path);
    }

    fn visit_item_use(&mut self, item: &'ast syn::ItemUse) {
        fn firsts<'a>(tree: &'a syn::UseTree, out: &mut Vec<&'a syn::Ident>) {
            match tree {
                syn::UseTree::Path(p) => out.push(&p.ident),
                syn::UseTree::Name(n) => out.push(&n.ident),
                syn::UseTree::Rename(r) => out.push(&r.ident),
                syn::UseTree::Group(g) => g.items.iter().for_each(|t| firsts(t, out)),
                syn::UseTree::Glob(_) => {}
            }
        }
        let mut idents = Vec::new();
        firsts(&item.tree, &mut idents);
        for ident in idents {
            self.push(ident, item.leading_colon.is_some());
        }
    }

    fn visit_item_extern_crate(&mut self, item: &'ast syn::ItemExternCrate) {
        self.push(&item.ident, true);
    }
}

/// References of `source` to any crate of `crates`, with their lines. `local` are module
/// names the crate declares: a path starting with one of them is the module, not the
/// crate, unless a leading `::` or `extern crate` says otherwise.
fn crate_references(
    source: &Source,
    crates: &[&str],
    local: &BTreeSet<String>,
) -> Vec<(String, usize)> {
    let mut refs = CrateRefs::default();
    refs.visit_file(&source.file);
    refs.found
        .into_iter()
        .filter(|(name, _, absolute)| {
            crates.contains(&name.as_str()) && (*absolute || !local.contains(name))
        })
        .map(|(name, line, _)| (name, line))
        .collect()
}

/// References of a crate's library sources against its direction.
fn source_violations(name: &str, sources: &[Source], local: &BTreeSet<String>) -> Vec<String> {
    let Some(direction) = DIRECTIONS.iter().find(|d| d.krate == name) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for source in sources {
        for (krate, line) in crate_references(source, direction.forbidden, local) {
            out.push(format!(
                "{}:{line}: {name} refers to {krate}, against \"{}\"",
                source.path, direction.invariant
            ));
        }
    }
    out
}

/// Names of the physics engine outside [`PHYSICS`].
fn engine_references(sources: &[Source]) -> Vec<String> {
    let mut out = Vec::new();
    for source in sources.iter().filter(|s| s.path != PHYSICS) {
        for (krate, line) in crate_references(source, &ENGINE, &BTreeSet::new()) {
            out.push(format!(
                "{}:{line}: names the physics engine ({krate}) outside {PHYSICS}",
                source.path
            ));
        }
    }
    out
}

/// Packages other than `sim` that depend on the physics engine.
fn engine_dependencies(name: &str, manifest: &toml::Table) -> Vec<String> {
    if name == "sim" {
        return Vec::new();
    }
    dependencies(manifest)
        .into_iter()
        .filter(|(dep, _)| ENGINE.contains(&dep.as_str()))
        .map(|(dep, kind)| format!("{name} has the physics engine ({dep}) in [{kind}]"))
        .collect()
}

/// Type names that cannot be the engine's: the primitive types and the names the standard
/// prelude brings.
const PRELUDE: &[&str] = &[
    "bool",
    "char",
    "str",
    "f32",
    "f64",
    "i8",
    "i16",
    "i32",
    "i64",
    "i128",
    "isize",
    "u8",
    "u16",
    "u32",
    "u64",
    "u128",
    "usize",
    "Self",
    "Option",
    "Result",
    "Vec",
    "String",
    "Box",
    "Iterator",
    "IntoIterator",
    "DoubleEndedIterator",
    "ExactSizeIterator",
    "Fn",
    "FnMut",
    "FnOnce",
    "Clone",
    "Copy",
    "Send",
    "Sync",
    "Sized",
    "Default",
    "PartialEq",
    "Eq",
    "PartialOrd",
    "Ord",
    "AsRef",
    "AsMut",
    "Into",
    "From",
    "ToString",
    "ToOwned",
    "Extend",
];

/// Collects the first segment of every type path and trait bound in what it visits, with
/// its line and whether the path has more segments.
#[derive(Default)]
struct TypeNames {
    names: Vec<(String, usize, bool)>,
}

impl TypeNames {
    fn push(&mut self, path: &syn::Path) {
        if let Some(first) = path.segments.first() {
            self.names.push((
                first.ident.to_string(),
                first.ident.span().start().line,
                path.segments.len() > 1,
            ));
        }
    }
}

impl<'ast> Visit<'ast> for TypeNames {
    fn visit_type_path(&mut self, t: &'ast syn::TypePath) {
        self.push(&t.path);
        syn::visit::visit_type_path(self, t);
    }

    fn visit_trait_bound(&mut self, b: &'ast syn::TraitBound) {
        self.push(&b.path);
        syn::visit::visit_trait_bound(self, b);
    }
}

/// The types that the items of the physics module visible to the rest of its crate name
/// (signatures of visible functions and methods, visible fields, aliases and constants)
/// and that may be the engine's. A path of several segments is the engine's when it starts
/// with an engine crate; a single name is known not to be when it is a primitive or in the
/// prelude, defined in the file, a generic parameter, or imported by name from anything
/// but the engine. The rest (a name a glob import of the engine may bring) is reported.
fn engine_in_interface(source: &Source) -> Vec<String> {
    let mut known: BTreeSet<String> = PRELUDE.iter().map(|s| (*s).to_owned()).collect();
    fn imported(tree: &syn::UseTree, engine: bool, known: &mut BTreeSet<String>) {
        match tree {
            syn::UseTree::Path(p) => imported(&p.tree, engine, known),
            syn::UseTree::Name(n) if !engine => {
                known.insert(n.ident.to_string());
            }
            syn::UseTree::Rename(r) if !engine => {
                known.insert(r.rename.to_string());
            }
            syn::UseTree::Group(g) => g.items.iter().for_each(|t| imported(t, engine, known)),
            _ => {}
        }
    }
    for item in &source.file.items {
        match item {
            syn::Item::Use(u) => {
                let first = match &u.tree {
                    syn::UseTree::Path(p) => p.ident.to_string(),
                    _ => String::new(),
                };
                imported(&u.tree, ENGINE.contains(&first.as_str()), &mut known);
            }
            syn::Item::Struct(s) => {
                known.insert(s.ident.to_string());
            }
            syn::Item::Enum(e) => {
                known.insert(e.ident.to_string());
            }
            syn::Item::Type(t) => {
                known.insert(t.ident.to_string());
            }
            syn::Item::Trait(t) => {
                known.insert(t.ident.to_string());
            }
            _ => {}
        }
    }
    let visible = |v: &syn::Visibility| !matches!(v, syn::Visibility::Inherited);
    let mut names = TypeNames::default();
    let mut generics = known.clone();
    let mut signature = |sig: &syn::Signature, names: &mut TypeNames| {
        for p in sig.generics.type_params() {
            generics.insert(p.ident.to_string());
        }
        names.visit_signature(sig);
    };
    for item in &source.file.items {
        match item {
            syn::Item::Fn(f) if visible(&f.vis) => signature(&f.sig, &mut names),
            syn::Item::Struct(s) if visible(&s.vis) => {
                for field in s.fields.iter().filter(|f| visible(&f.vis)) {
                    names.visit_type(&field.ty);
                }
            }
            syn::Item::Enum(e) if visible(&e.vis) => {
                for v in &e.variants {
                    names.visit_fields(&v.fields);
                }
            }
            syn::Item::Type(t) if visible(&t.vis) => names.visit_type(&t.ty),
            syn::Item::Const(c) if visible(&c.vis) => names.visit_type(&c.ty),
            syn::Item::Impl(i) => {
                for inner in &i.items {
                    if let syn::ImplItem::Fn(f) = inner
                        && (visible(&f.vis) || i.trait_.is_some())
                    {
                        signature(&f.sig, &mut names);
                    }
                }
            }
            _ => {}
        }
    }
    names
        .names
        .into_iter()
        .filter(|(name, _, multi)| {
            if *multi {
                ENGINE.contains(&name.as_str())
            } else {
                !generics.contains(name)
            }
        })
        .map(|(name, line, _)| {
            format!(
                "{}:{line}: the physics module's interface names {name}, which may be the \
                 engine's",
                source.path
            )
        })
        .collect()
}

/// The code map's section of each package directory: the text under `` ### `dir` ``.
fn code_map_sections(architecture: &str) -> Vec<(String, String)> {
    let map = architecture
        .split_once("## Code map")
        .map_or("", |(_, rest)| rest);
    let map = map.split("\n## ").next().unwrap_or("");
    let mut out: Vec<(String, String)> = Vec::new();
    for line in map.lines() {
        if let Some(dir) = line.strip_prefix("### `").and_then(|l| l.strip_suffix('`')) {
            out.push((dir.to_owned(), String::new()));
        } else if let Some((_, text)) = out.last_mut() {
            text.push_str(line);
            text.push('\n');
        }
    }
    out
}

/// Whether `section` names the module at `path` (`a/b` for `crate::a::b`): by a
/// backquoted bare name (`b`, `b.rs`, `b/`), a relative path ending in it (`a/b.rs`), or a
/// path anchored at a `src/` (`src/a/b/`, `tasks/x/src/a/b.rs`).
fn names_module(ticks: &[&str], path: &str) -> bool {
    let segments: Vec<&str> = path.split('/').collect();
    ticks.iter().any(|t| {
        let (anchored, t) = match t.rsplit_once("src/") {
            Some((before, rest)) if before.is_empty() || before.ends_with('/') => (true, rest),
            _ => (false, *t),
        };
        let t = t.trim_end_matches('/');
        let t = t.strip_suffix(".rs").unwrap_or(t);
        let parts: Vec<&str> = t.split('/').collect();
        if anchored {
            parts == segments
        } else if parts.len() > 1 {
            segments.ends_with(&parts)
        } else {
            segments.last() == parts.first()
        }
    })
}

/// Modules missing from a crate's code-map section. The section describes a crate's
/// top-level modules in prose and lists the files of its directories; a directory with a
/// module the section names must have every module named (a directory it only names as a
/// whole, like one node per file under `controls/`, is complete as it is).
fn code_map_gaps(dir: &str, section: &str, modules: &[String]) -> Vec<String> {
    let ticks: Vec<&str> = section
        .split('`')
        .enumerate()
        .filter(|(i, _)| i % 2 == 1)
        .map(|(_, t)| t)
        .collect();
    let parent = |m: &str| m.rsplit_once('/').map(|(p, _)| p.to_owned());
    let listed: BTreeSet<String> = modules
        .iter()
        .filter(|m| names_module(&ticks, m))
        .filter_map(|m| parent(m))
        .collect();
    modules
        .iter()
        .filter(|m| parent(m).is_some_and(|p| listed.contains(&p)))
        .filter(|m| !names_module(&ticks, m))
        .map(|m| format!("ARCHITECTURE.md's code map for {dir} does not name module {m}"))
        .collect()
}

/// The section of `dir`: its own, or that of the nearest enclosing directory.
fn section_of<'a>(sections: &'a [(String, String)], dir: &str) -> Option<&'a str> {
    let mut d = dir;
    loop {
        if let Some((_, text)) = sections.iter().find(|(s, _)| s == d) {
            return Some(text);
        }
        d = d.rsplit_once('/')?.0;
    }
}

/// Every `.rs` file under `dir`, skipping build output, hidden directories and the
/// analyzer's fixture workspaces (which are inputs, not code of this workspace).
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if path.is_dir() {
            if !(name.starts_with('.') || name == "target" || name == "fixtures") {
                rust_files(&path, out);
            }
        } else if name.ends_with(".rs") {
            out.push(path);
        }
    }
}

fn relative(root: &Path, path: &Path) -> String {
    path.strip_prefix(root)
        .expect("inside the workspace")
        .to_string_lossy()
        .replace('\\', "/")
}

fn library_sources(root: &Path, package: &Package) -> (Vec<Source>, BTreeSet<String>) {
    let lib = root.join(&package.dir).join("src/lib.rs");
    if !lib.exists() {
        return (Vec::new(), BTreeSet::new());
    }
    let tree = module_tree(&lib);
    let local = tree
        .iter()
        .filter_map(|(_, m, _)| m.rsplit('/').next())
        .filter(|m| !m.is_empty())
        .map(str::to_owned)
        .collect();
    let sources = tree
        .into_iter()
        .map(|(path, _, file)| Source {
            path: relative(root, &path),
            file,
        })
        .collect();
    (sources, local)
}

fn report(problems: Vec<String>) {
    assert!(problems.is_empty(), "\n{}", problems.join("\n"));
}

#[test]
fn dependencies_follow_the_architectures_direction() {
    let root = root();
    let mut problems = Vec::new();
    for package in packages(&root) {
        let binary = has_binary(&root.join(&package.dir), &package.manifest);
        problems.extend(manifest_violations(
            &package.name,
            &package.manifest,
            binary,
        ));
        let (sources, local) = library_sources(&root, &package);
        problems.extend(source_violations(&package.name, &sources, &local));
    }
    report(problems);
}

#[test]
fn the_physics_engine_stays_in_the_physics_module() {
    let root = root();
    let mut problems = Vec::new();
    for package in packages(&root) {
        problems.extend(engine_dependencies(&package.name, &package.manifest));
    }
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    let sources: Vec<Source> = files
        .iter()
        .map(|f| parse(&relative(&root, f), &read(f)))
        .collect();
    assert!(
        sources.iter().any(|s| s.path == PHYSICS),
        "{PHYSICS} exists"
    );
    problems.extend(engine_references(&sources));
    let physics = sources.iter().find(|s| s.path == PHYSICS).expect("found");
    problems.extend(engine_in_interface(physics));
    report(problems);
}

#[test]
fn every_source_module_is_in_the_code_map() {
    let root = root();
    let sections = code_map_sections(&read(&root.join("ARCHITECTURE.md")));
    let mut problems = Vec::new();
    for package in packages(&root) {
        let Some(section) = section_of(&sections, &package.dir) else {
            problems.push(format!(
                "ARCHITECTURE.md's code map has no section for {}",
                package.dir
            ));
            continue;
        };
        let src = root.join(&package.dir).join("src");
        let mut modules = Vec::new();
        for root_file in ["lib.rs", "main.rs"] {
            if src.join(root_file).exists() {
                modules.extend(
                    module_tree(&src.join(root_file))
                        .into_iter()
                        .map(|(_, m, _)| m)
                        .filter(|m| !m.is_empty()),
                );
            }
        }
        problems.extend(code_map_gaps(&package.dir, section, &modules));
    }
    report(problems);
}

mod checker {
    //! The checks on small synthetic inputs: each fails where it should and only there.

    use super::*;

    fn toml(text: &str) -> toml::Table {
        text.parse().expect("valid TOML")
    }

    #[test]
    fn a_dependency_against_the_direction_is_reported_in_any_table() {
        let m = toml(
            "[package]\nname = \"planning\"\n[dependencies]\nnalgebra = \"1\"\n\
             [dev-dependencies]\nbt = { package = \"classical_bt\", path = \"x\" }\n\
             [target.'cfg(unix)'.dependencies]\nsim = { path = \"y\" }\n",
        );
        let problems = manifest_violations("planning", &m, false);
        assert_eq!(problems.len(), 2, "{problems:?}");
        assert!(problems[0].contains("classical_bt") && problems[0].contains("dev-dependencies"));
        assert!(problems[1].contains("sim"));
        // A package with a binary is checked by its library's sources instead.
        assert!(manifest_violations("planning", &m, true).is_empty());
        assert!(manifest_violations("tests", &m, false).is_empty());
    }

    #[test]
    fn a_library_naming_a_forbidden_crate_is_reported_but_not_a_local_name() {
        let source = parse(
            "src/lib.rs",
            "use sim::Sim;\nmod tasks;\nfn f(sim: u8) -> u8 {\n    let planning = sim;\n    \
             tasks::run();\n    ::tasks::go();\n    topic_service::x()\n}\n",
        );
        let local = BTreeSet::from(["tasks".to_owned()]);
        let problems = source_violations("analysis", &[source], &local);
        // Line 5 is the local module `tasks`, line 6 the crate; `topic_service` is not
        // against the analyzer's direction.
        assert_eq!(problems.len(), 2, "{problems:?}");
        assert!(problems[0].starts_with("src/lib.rs:1: analysis refers to sim"));
        assert!(problems[1].starts_with("src/lib.rs:6: analysis refers to tasks"));
        let clean = parse("src/lib.rs", "fn f(sim: u8) -> u8 { sim }\n");
        assert!(source_violations("analysis", &[clean], &BTreeSet::new()).is_empty());
    }

    #[test]
    fn the_engine_named_outside_the_physics_module_is_reported() {
        let sim = parse(
            "tasks/sim/src/sim.rs",
            "struct Sim { contacts: Vec<rapier2d::prelude::ColliderHandle> }\n",
        );
        let physics = parse(PHYSICS, "use rapier2d::prelude::*;\n");
        let problems = engine_references(&[sim, physics]);
        assert_eq!(problems.len(), 1, "{problems:?}");
        assert!(problems[0].starts_with("tasks/sim/src/sim.rs:1:"));
        let m = toml("[package]\nname = \"tasks\"\n[dependencies]\nrapier2d = \"0.36\"\n");
        assert_eq!(engine_dependencies("tasks", &m).len(), 1);
        assert!(engine_dependencies("sim", &m).is_empty());
    }

    #[test]
    fn an_engine_type_in_the_physics_modules_interface_is_reported() {
        let physics = parse(
            PHYSICS,
            "use nalgebra::Point2;\nuse rapier2d::prelude::*;\nuse crate::types::Pose2;\n\
             pub(crate) struct Physics { handles: Vec<ColliderHandle> }\n\
             impl Physics {\n\
             pub(crate) fn contacts(&self) -> Vec<ColliderHandle> { todo!() }\n\
             pub(crate) fn at<T: Into<f64>>(&self, t: T) -> (Point2<f64>, Pose2, Self) { todo!() }\n\
             fn private(&self) -> RigidBodyHandle { todo!() }\n\
             pub(crate) fn raw(&self) -> rapier2d::prelude::Ray { todo!() }\n\
             }\n",
        );
        let problems = engine_in_interface(&physics);
        assert_eq!(problems.len(), 2, "{problems:?}");
        assert!(problems[0].contains(":6:") && problems[0].contains("ColliderHandle"));
        assert!(problems[1].contains(":9:") && problems[1].contains("rapier2d"));
    }

    #[test]
    fn a_module_missing_from_a_directory_the_map_lists_is_reported() {
        let architecture = "# A\n## Code map\n### `tasks/x`\nThe `solvers/` hold `grid.rs` \
                            and `tour/` (`src/solvers/tour/pddl.rs`); `controls/` one per file; \
                            `bridge/convert.rs`.\n### `tests`\nTests.\n## Invariants\n`mdp.rs`\n";
        let sections = code_map_sections(architecture);
        assert_eq!(sections.len(), 2);
        let section = section_of(&sections, "tasks/x").unwrap();
        assert_eq!(
            section_of(&sections, "tests/pyvenv"),
            Some(sections[1].1.as_str())
        );
        assert_eq!(section_of(&sections, "other"), None);
        let modules: Vec<String> = [
            "solvers",
            "solvers/grid",
            "solvers/mdp",
            "solvers/tour",
            "solvers/tour/pddl",
            "solvers/tour/error",
            "controls",
            "controls/sequence",
            "bridge",
            "bridge/convert",
            "bridge/demo",
        ]
        .map(str::to_owned)
        .to_vec();
        let gaps = code_map_gaps("tasks/x", section, &modules);
        let missing: Vec<&str> = gaps.iter().filter_map(|g| g.rsplit(' ').next()).collect();
        // `mdp.rs` outside the section does not count, and `controls/` is named as a
        // whole, so its modules need not be.
        assert_eq!(
            missing,
            ["solvers/mdp", "solvers/tour/error", "bridge/demo"]
        );
    }
}

/// The file paths a text names: words (split at spaces, backticks, quotes, brackets and
/// sentence punctuation) that end in a file extension of the workspace, with a folder or a
/// Markdown document name; placeholders (`tN_*`, `{..}`, a stem in capitals), URLs and git
/// revisions are left out.
fn named_paths(text: &str) -> Vec<String> {
    const EXTENSIONS: [&str; 6] = [".rs", ".md", ".toml", ".xml", ".py", ".json"];
    // a stem in capitals stands for any name (`tests/conformance/NAME.xml`)
    let placeholder = |w: &str| {
        let stem = w
            .rsplit('/')
            .next()
            .unwrap_or(w)
            .split('.')
            .next()
            .unwrap_or("");
        !w.ends_with(".md") && stem.len() > 1 && stem.chars().all(|c| c.is_ascii_uppercase())
    };
    text.split(|c: char| c.is_whitespace() || "`'\"()[]<>,;|".contains(c))
        .map(|w| {
            w.trim_start_matches('*')
                .trim_start_matches("./")
                .trim_end_matches(['.', ':', '*'])
        })
        .filter(|w| EXTENSIONS.iter().any(|e| w.ends_with(e)))
        .filter(|w| w.contains('/') || w.ends_with(".md"))
        // placeholders (`tN_*`, `{..}`, `$x`), URLs and revisions (`abc123:path`)
        .filter(|w| !w.contains(['{', '$', '*', '=', '#', ':']) && !placeholder(w))
        .map(str::to_string)
        .collect()
}

/// Every file and folder of the repository, by its path from the root (build output and
/// hidden folders left out).
fn repository_paths(root: &Path) -> Vec<String> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
            let path = entry.expect("a directory entry").path();
            let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
            if name.starts_with('.') || name == "target" {
                continue;
            }
            out.push(relative(root, &path));
            if path.is_dir() {
                walk(root, &path, out);
            }
        }
    }
    let mut out = Vec::new();
    walk(root, root, &mut out);
    out
}

/// `path` with its `..` segments applied (`a/b/../c.md` is `a/c.md`).
fn resolve(path: &str) -> String {
    let mut parts: Vec<&str> = Vec::new();
    for part in path.split('/') {
        match part {
            ".." => {
                parts.pop();
            }
            "." | "" => {}
            _ => parts.push(part),
        }
    }
    parts.join("/")
}

/// The paths `text` names that the repository does not contain: no file or folder is at
/// that path from the root, from the naming file's folder, or at the end of a longer path
/// (a code map names a crate's files from the crate's folder).
fn missing_paths(repository: &[String], file: &str, text: &str) -> Vec<String> {
    let folder = file.rsplit_once('/').map_or("", |(dir, _)| dir);
    named_paths(text)
        .into_iter()
        .filter(|p| {
            let here = resolve(&format!("{folder}/{p}"));
            let tail = format!("/{p}");
            !repository
                .iter()
                .any(|r| r == p || *r == here || r.ends_with(&tail))
        })
        .collect()
}

/// The Markdown files of the workspace (build output and hidden folders left out).
fn markdown_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.expect("a directory entry").path();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if path.is_dir() {
            if !(name.starts_with('.') || name == "target" || name == "fixtures") {
                markdown_files(&path, out);
            }
        } else if name.ends_with(".md") {
            out.push(path);
        }
    }
}

#[test]
fn every_file_a_document_or_module_comment_names_exists() {
    let root = root();
    let repository = repository_paths(&root);
    let mut problems = Vec::new();
    let mut documents = Vec::new();
    markdown_files(&root, &mut documents);
    documents.sort();
    for doc in &documents {
        let name = relative(&root, doc);
        for path in missing_paths(&repository, &name, &read(doc)) {
            problems.push(format!("{name} names {path}, which does not exist"));
        }
    }
    let comments: String = read(&root.join("reuse.toml"))
        .lines()
        .filter_map(|l| l.trim_start().strip_prefix('#'))
        .collect::<Vec<_>>()
        .join("\n");
    for path in missing_paths(&repository, "reuse.toml", &comments) {
        problems.push(format!("reuse.toml names {path}, which does not exist"));
    }
    let mut sources = Vec::new();
    rust_files(&root, &mut sources);
    for file in &sources {
        let module_comment: String = read(file)
            .lines()
            .filter_map(|l| l.trim_start().strip_prefix("//!"))
            .collect::<Vec<_>>()
            .join("\n");
        let name = relative(&root, file);
        for path in missing_paths(&repository, &name, &module_comment) {
            problems.push(format!("{name} names {path}, which does not exist"));
        }
    }
    report(problems);
}

#[cfg(test)]
mod named_path_tests {
    use super::*;

    #[test]
    fn a_path_relative_to_its_document_resolves_from_its_folder() {
        let repository = ["a/conformance/README.md".to_string()];
        assert!(
            missing_paths(&repository, "a/wild/README.md", "../conformance/README.md").is_empty()
        );
        assert_eq!(
            missing_paths(&repository, "a/wild/README.md", "../other/README.md"),
            ["../other/README.md"]
        );
    }

    #[test]
    fn paths_are_found_in_prose_and_placeholders_are_not() {
        assert_eq!(
            named_paths(
                "See `docs/metrics.md` and (tasks/src/t1/mod.rs), **PLAN.md**. Not tN_*/x.rs, \
                 t/NAME.xml, https://x.org/a.md, abc:d/e.rs or a.rs."
            ),
            ["docs/metrics.md", "tasks/src/t1/mod.rs", "PLAN.md"]
        );
    }

    #[test]
    fn a_missing_path_is_reported_and_an_existing_one_is_not() {
        let repository: Vec<String> = ["docs", "docs/metrics.md", "a/src/controls/x.rs"]
            .map(String::from)
            .to_vec();
        assert_eq!(
            missing_paths(
                &repository,
                "a/README.md",
                "`docs/metrics.md`, `src/controls/x.rs`, `controls/x.rs`, `docs/none.md`, PLAN.md"
            ),
            ["docs/none.md", "PLAN.md"]
        );
    }
}

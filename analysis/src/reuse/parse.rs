//! Parsing: reads each configured crate from its root file with syn, follows `mod`
//! declarations to build the module tree, and records every item (with its line range and
//! raw references), impl block, `use` declaration and test range. Unparsable files and
//! missing module files become diagnostics; the other files are still analyzed.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use syn::parse::Parser;
use syn::spanned::Spanned;
use syn::visit::Visit;

use super::diagnostics::{Diagnostic, Kind};
use super::lines::LineCounter;
use super::model::{
    Def, FileId, Impl, Item, ItemId, ItemKind, ModId, Module, Program, RawRef, RefKind, Scope,
    SourceFile, StructStyle, UseEntry,
};
use super::refs::{Collector, OpaqueMacro};

/// What a collector found: references, block-level uses, unreadable macros, literals, and
/// the names of items declared in blocks.
type Collected = (
    Vec<RawRef>,
    Vec<UseEntry>,
    Vec<OpaqueMacro>,
    Vec<String>,
    Vec<String>,
);

/// Builds the [`Program`] from source files.
#[derive(Debug)]
pub struct Loader<'a> {
    /// The program being built.
    pub program: Program,
    /// Diagnostics found while loading.
    pub diagnostics: Vec<Diagnostic>,
    root: PathBuf,
    registration: &'a HashSet<String>,
    /// Files being indexed, outermost first: a `mod` that names one of them is a cycle.
    ancestry: Vec<PathBuf>,
    /// Files that exist but could not be read as Rust source (diagnosed once).
    unreadable: HashSet<PathBuf>,
}

/// Deepest nesting of brackets, braces and parentheses that a file may have: the parser
/// and the visitors recurse once per level, so deeper files are diagnosed, not parsed.
pub const MAX_NESTING: usize = 256;

impl<'a> Loader<'a> {
    /// A loader resolving display paths against `root` (the configuration's folder).
    pub fn new(root: &Path, registration: &'a HashSet<String>) -> Self {
        Loader {
            program: Program::default(),
            diagnostics: Vec::new(),
            root: root.to_path_buf(),
            registration,
            ancestry: Vec::new(),
            unreadable: HashSet::new(),
        }
    }

    /// Loads a crate from its root file (relative to the configuration's folder). Returns
    /// false (with a diagnostic) when the root file does not exist.
    pub fn load_crate(&mut self, name: &str, root_file: &Path) -> bool {
        let Some((file, ast)) = self.open(root_file, true) else {
            return false;
        };
        let module = self.new_module(vec![name.to_string()], None, file);
        self.program.crates.insert(name.to_string(), module);
        if let Some(ast) = ast {
            let dir = root_file.parent().unwrap_or(Path::new("")).to_path_buf();
            self.index_file(&ast.items, module, file, &dir);
        }
        true
    }

    /// Appends what another loader loaded after what this one did ([`Program::append`]),
    /// with its diagnostics.
    pub fn append(&mut self, other: Loader<'_>) {
        self.program.append(other.program);
        self.diagnostics.extend(other.diagnostics);
        self.unreadable.extend(other.unreadable);
    }

    /// Whether a file exists but was diagnosed as unreadable (not UTF-8, too deep).
    pub fn is_unreadable(&self, display: &Path) -> bool {
        self.unreadable.contains(display)
    }

    /// Indexes the items of a whole file, which is on the ancestry while its modules load.
    fn index_file(&mut self, items: &[syn::Item], module: ModId, file: FileId, dir: &Path) {
        let display = self.program.files[file].display.clone();
        self.ancestry.push(display);
        self.index(items, module, file, dir);
        self.ancestry.pop();
    }

    /// Loads a file that no crate's module tree contains, as a module named by its file
    /// stem inside a synthetic crate `<folder>` for its folder, so sibling files resolve
    /// each other through `super::`.
    pub fn load_standalone(&mut self, path: &Path) -> Option<FileId> {
        let (file, ast) = self.open(path, true)?;
        let folder = path.parent().unwrap_or(Path::new(""));
        let root_name = format!("<{}>", folder.display());
        let root = match self.program.crates.get(&root_name) {
            Some(&root) => root,
            None => {
                let root = self.new_module(vec![root_name.clone()], None, file);
                self.program.crates.insert(root_name.clone(), root);
                root
            }
        };
        let stem = path
            .file_stem()
            .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
        let module = self.new_module(vec![root_name, stem.clone()], Some(root), file);
        self.define(root, &stem, Def::Module(module));
        if let Some(ast) = ast {
            self.index_file(&ast.items, module, file, &folder.join(&stem));
        }
        Some(file)
    }

    fn new_module(&mut self, path: Vec<String>, parent: Option<ModId>, file: FileId) -> ModId {
        let id = self.program.modules.next_id();
        let crate_root = parent.map_or(id, |p| self.program.modules[p].crate_root);
        self.program.modules.push(Module {
            path,
            parent,
            crate_root,
            file,
            defs: Default::default(),
            uses: Vec::new(),
            globs: Vec::new(),
        });
        id
    }

    /// Opens and parses a file. `None` when it cannot be read (diagnosed when `required`)
    /// or is not UTF-8 (diagnosed); `Some((id, None))` when it does not parse or nests too
    /// deeply (diagnosed).
    fn open(&mut self, display: &Path, required: bool) -> Option<(FileId, Option<syn::File>)> {
        let path = self.root.join(display);
        let bytes = match std::fs::read(&path) {
            Ok(bytes) => bytes,
            Err(err) => {
                if required {
                    self.diagnostics.push(
                        Diagnostic::warning(
                            Kind::MissingFile,
                            format!("cannot read {}: {err}", display.display()),
                        )
                        .at(display, 0, 0),
                    );
                }
                return None;
            }
        };
        let text = match String::from_utf8(bytes) {
            Ok(text) => text,
            Err(err) => {
                let valid = &err.as_bytes()[..err.utf8_error().valid_up_to()];
                let valid = std::str::from_utf8(valid).unwrap_or_default();
                let (line, column) = super::config::line_column(valid, valid.len());
                self.diagnostics.push(
                    Diagnostic::warning(
                        Kind::NotUtf8,
                        "source file is not valid UTF-8 (first invalid byte here); its items are not counted",
                    )
                    .at(display, line, column),
                );
                self.unreadable.insert(display.to_path_buf());
                return None;
            }
        };
        let parsed = parse_source(&text);
        let id = self.program.files.next_id();
        let mut file = SourceFile {
            path,
            display: display.to_path_buf(),
            lines: LineCounter::rust(text),
            test_ranges: Vec::new(),
            rustfmt_skips: Vec::new(),
            parsed: parsed.is_ok(),
        };
        let ast = match parsed {
            Ok(ast) => {
                let mut finder = SkipFinder::default();
                finder.visit_file(&ast);
                file.rustfmt_skips = finder.lines;
                Some(ast)
            }
            Err((line, column, message)) => {
                self.diagnostics.push(
                    Diagnostic::warning(
                        Kind::ParseError,
                        format!("does not parse ({message}); its items are not counted"),
                    )
                    .at(display, line, column),
                );
                None
            }
        };
        self.program.files.push(file);
        Some((id, ast))
    }

    fn define(&mut self, module: ModId, name: &str, def: Def) {
        self.program.modules[module]
            .defs
            .entry(name.to_string())
            .or_default()
            .push(def);
    }

    fn add_item(&mut self, item: Item) -> ItemId {
        self.program.items.push(item)
    }

    fn collect(&mut self, node: impl FnOnce(&mut Collector<'_>)) -> Collected {
        let mut collector = Collector::new(self.registration);
        node(&mut collector);
        (
            collector.refs,
            collector.local_uses,
            collector.opaque,
            collector.literals,
            collector.local_items,
        )
    }

    #[allow(clippy::too_many_lines)]
    fn index(&mut self, items: &[syn::Item], module: ModId, file: FileId, dir: &Path) {
        for item in items {
            let (first, last) = lines_of(item.span());
            if is_test(item_attrs(item)) {
                self.program.files[file].test_ranges.push((first, last));
                continue;
            }
            let simple = |name: &syn::Ident, kind: ItemKind| (name.to_string(), kind);
            let named = match item {
                syn::Item::Fn(f) => Some((
                    simple(&f.sig.ident, ItemKind::Fn),
                    generics_of(&f.sig.generics),
                )),
                syn::Item::Struct(s) => {
                    let style = match s.fields {
                        syn::Fields::Named(_) => StructStyle::Named,
                        syn::Fields::Unnamed(_) => StructStyle::Tuple,
                        syn::Fields::Unit => StructStyle::Unit,
                    };
                    Some((
                        simple(&s.ident, ItemKind::Struct(style)),
                        generics_of(&s.generics),
                    ))
                }
                syn::Item::Enum(e) => {
                    let variants = e.variants.iter().map(|v| v.ident.to_string()).collect();
                    Some((
                        simple(&e.ident, ItemKind::Enum(variants)),
                        generics_of(&e.generics),
                    ))
                }
                syn::Item::Union(u) => {
                    Some((simple(&u.ident, ItemKind::Union), generics_of(&u.generics)))
                }
                syn::Item::Type(t) => Some((
                    simple(&t.ident, ItemKind::TypeAlias),
                    generics_of(&t.generics),
                )),
                syn::Item::Const(c) => Some((simple(&c.ident, ItemKind::Const), Vec::new())),
                syn::Item::Static(s) => Some((simple(&s.ident, ItemKind::Static), Vec::new())),
                syn::Item::Trait(t) => {
                    Some((simple(&t.ident, ItemKind::Trait), generics_of(&t.generics)))
                }
                _ => None,
            };
            if let Some(((name, kind), generics)) = named {
                let collected = self.collect(|c| c.visit_item(item));
                let is_trait = kind == ItemKind::Trait;
                let mut item_def =
                    module_item(name.clone(), kind, module, (first, last), collected);
                item_def.scope.generics.extend(generics);
                let id = self.add_item(item_def);
                self.define(module, &name, Def::Item(id));
                if is_trait && let syn::Item::Trait(t) = item {
                    for member in &t.items {
                        let name = match member {
                            syn::TraitItem::Fn(f) => f.sig.ident.to_string(),
                            syn::TraitItem::Const(c) => c.ident.to_string(),
                            syn::TraitItem::Type(t) => t.ident.to_string(),
                            _ => continue,
                        };
                        let (mfirst, mlast) = lines_of(member.span());
                        self.add_item(Item {
                            name,
                            kind: ItemKind::TraitMember,
                            module,
                            impl_of: None,
                            trait_of: Some(id),
                            first_line: mfirst,
                            last_line: mlast,
                            refs: Vec::new(),
                            scope: Scope::default(),
                            opaque: Vec::new(),
                            literals: Vec::new(),
                            macro_anchors: Vec::new(),
                            invocation_names: Vec::new(),
                        });
                    }
                }
                continue;
            }
            match item {
                syn::Item::Macro(m) => self.index_macro(m, module, file, dir, (first, last)),
                syn::Item::Impl(imp) => self.index_impl(imp, module, file, first, last),
                syn::Item::Mod(m) => self.index_mod(m, module, file, dir),
                syn::Item::Use(u) => {
                    let mut entries = Vec::new();
                    let mut globs = Vec::new();
                    flatten_use(&u.tree, &mut Vec::new(), &mut entries, &mut globs);
                    let m = &mut self.program.modules[module];
                    m.uses.extend(entries);
                    m.globs.extend(globs);
                }
                syn::Item::ExternCrate(e) => {
                    let name = e.rename.as_ref().map_or(&e.ident, |(_, r)| r).to_string();
                    self.program.modules[module].uses.push(UseEntry {
                        name,
                        path: vec![e.ident.to_string()],
                    });
                }
                _ => {}
            }
        }
    }

    /// A `macro_rules!` definition becomes a [`ItemKind::Macro`] item (also defined at the
    /// crate root when `#[macro_export]`ed) whose references are the paths its bodies name
    /// (`$crate` as `crate`); any other invocation becomes a [`ItemKind::MacroCall`] item
    /// that names the macro and what its body names, and a body that parses as items
    /// defines them here.
    fn index_macro(
        &mut self,
        m: &syn::ItemMacro,
        module: ModId,
        file: FileId,
        dir: &Path,
        (first, last): (usize, usize),
    ) {
        let is_definition = m.mac.path.is_ident("macro_rules");
        let (name, kind, collected) = match (&m.ident, is_definition) {
            (Some(name), true) => (
                name.to_string(),
                ItemKind::Macro,
                (
                    super::refs::scan_paths(m.mac.tokens.clone()),
                    Vec::new(),
                    Vec::new(),
                    Vec::new(),
                    Vec::new(),
                ),
            ),
            _ => {
                let collected = self.collect(|c| c.visit_macro(&m.mac));
                let name = m
                    .mac
                    .path
                    .segments
                    .last()
                    .map_or_else(String::new, |s| format!("{}!", s.ident));
                (name, ItemKind::MacroCall, collected)
            }
        };
        let mut item = module_item(name.clone(), kind.clone(), module, (first, last), collected);
        if kind == ItemKind::Macro {
            item.macro_anchors = super::macros::anchors(m.mac.tokens.clone());
        } else {
            item.invocation_names = super::macros::top_level_names(m.mac.tokens.clone());
        }
        let id = self.add_item(item);
        if kind == ItemKind::Macro {
            self.define(module, &name, Def::Item(id));
            let exported = m.attrs.iter().any(|a| a.path().is_ident("macro_export"));
            let root = self.program.modules[module].crate_root;
            if exported && root != module {
                self.define(root, &name, Def::Item(id));
            }
        } else if let Ok(items) = parse_items.parse2(m.mac.tokens.clone()) {
            self.index(&items, module, file, dir);
        }
    }

    fn index_impl(
        &mut self,
        imp: &syn::ItemImpl,
        module: ModId,
        file: FileId,
        first: usize,
        last: usize,
    ) {
        let self_path = match &*imp.self_ty {
            syn::Type::Path(p) if p.qself.is_none() => p
                .path
                .segments
                .iter()
                .map(|s| s.ident.to_string())
                .collect(),
            _ => Vec::new(),
        };
        let trait_path = imp
            .trait_
            .as_ref()
            .map(|(_, path, _)| path.segments.iter().map(|s| s.ident.to_string()).collect());
        let generics = generics_of(&imp.generics);
        let impl_id = self.program.impls.next_id();
        let (mut shell_refs, mut local_uses, mut shell_opaque, _, _) = self.collect(|c| {
            c.visit_generics(&imp.generics);
            if let Some((_, path, _)) = &imp.trait_ {
                c.path(None, path, RefKind::Type);
            }
            c.visit_type(&imp.self_ty);
        });
        let mut methods = Vec::new();
        for member in &imp.items {
            if is_test(impl_item_attrs(member)) {
                let range = lines_of(member.span());
                self.program.files[file].test_ranges.push(range);
                continue;
            }
            match member {
                syn::ImplItem::Fn(f) => {
                    let (mfirst, mlast) = lines_of(member.span());
                    let (refs, uses, opaque, literals, locals) =
                        self.collect(|c| c.visit_impl_item_fn(f));
                    let mut method_generics = generics.clone();
                    method_generics.extend(generics_of(&f.sig.generics));
                    method_generics.extend(locals);
                    let id = self.add_item(Item {
                        name: f.sig.ident.to_string(),
                        kind: ItemKind::Method,
                        module,
                        impl_of: Some(impl_id),
                        trait_of: None,
                        first_line: mfirst,
                        last_line: mlast,
                        refs,
                        scope: Scope {
                            local_uses: uses,
                            generics: method_generics,
                        },
                        opaque,
                        literals,
                        macro_anchors: Vec::new(),
                        invocation_names: Vec::new(),
                    });
                    methods.push(id);
                }
                other => {
                    let (refs, uses, opaque, _, _) = self.collect(|c| c.visit_impl_item(other));
                    shell_refs.extend(refs);
                    local_uses.extend(uses);
                    shell_opaque.extend(opaque);
                }
            }
        }
        let line = imp.impl_token.span.start().line;
        self.program.impls.push(Impl {
            module,
            first_line: first,
            last_line: last,
            self_path,
            trait_path,
            methods,
            shell_refs,
            scope: Scope {
                local_uses,
                generics,
            },
            line,
            opaque: shell_opaque,
        });
    }

    fn index_mod(&mut self, m: &syn::ItemMod, module: ModId, file: FileId, dir: &Path) {
        let name = m.ident.to_string();
        let mut path = self.program.modules[module].path.clone();
        path.push(name.clone());
        let explicit = path_attr(&m.attrs);
        match &m.content {
            Some((_, items)) => {
                let child = self.new_module(path, Some(module), file);
                self.define(module, &name, Def::Module(child));
                let child_dir = match &explicit {
                    Some(p) => dir.join(p),
                    None => dir.join(&name),
                };
                self.index(items, child, file, &child_dir);
            }
            None => {
                let candidates: Vec<PathBuf> = match &explicit {
                    Some(p) => vec![dir.join(p)],
                    None => vec![
                        dir.join(format!("{name}.rs")),
                        dir.join(&name).join("mod.rs"),
                    ],
                };
                let Some(found) = candidates.iter().find(|c| self.root.join(c).is_file()) else {
                    let here = self.program.files[file].display.clone();
                    let start = m.ident.span().start();
                    self.diagnostics.push(
                        Diagnostic::warning(
                            Kind::MissingModule,
                            format!(
                                "module `{}` has no file (looked for {})",
                                path.join("::"),
                                candidates
                                    .iter()
                                    .map(|c| c.display().to_string())
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            ),
                        )
                        .at(here, start.line, start.column + 1),
                    );
                    return;
                };
                let found = super::analyze::normalize(found);
                if self.ancestry.contains(&found) {
                    let here = self.program.files[file].display.clone();
                    let start = m.ident.span().start();
                    self.diagnostics.push(
                        Diagnostic::warning(
                            Kind::ModuleCycle,
                            format!(
                                "module `{}` is file {}, which already contains this declaration (a module cycle); not loaded again",
                                path.join("::"),
                                found.display()
                            ),
                        )
                        .at(here, start.line, start.column + 1),
                    );
                    return;
                }
                let Some((child_file, ast)) = self.open(&found, true) else {
                    return;
                };
                let child = self.new_module(path, Some(module), child_file);
                self.define(module, &name, Def::Module(child));
                if let Some(ast) = ast {
                    let is_mod_rs =
                        found.file_name().is_some_and(|f| f == "mod.rs") || explicit.is_some();
                    let child_dir = if is_mod_rs {
                        found.parent().unwrap_or(Path::new("")).to_path_buf()
                    } else {
                        dir.join(&name)
                    };
                    self.index_file(&ast.items, child, child_file, &child_dir);
                }
            }
        }
    }
}

/// Parses Rust source text; on failure the 1-based line and column and a message. The
/// text is lexed first (iteratively) to refuse nesting deeper than [`MAX_NESTING`], which
/// would overflow the stack of the recursive parser, and the same tokens are then parsed
/// (as `syn::parse_file` does, lexing once); a file that starts with a shebang line is left
/// to `syn::parse_file`, which takes that line out.
fn parse_source(text: &str) -> Result<syn::File, (usize, usize, String)> {
    let located = |err: syn::Error| {
        let start = err.span().start();
        (start.line, start.column + 1, err.to_string())
    };
    let body = text.strip_prefix('\u{feff}').unwrap_or(text);
    let tokens: proc_macro2::TokenStream = match body.parse() {
        Ok(tokens) => tokens,
        // the lexer's error says what is wrong; syn places it (it lexes the same way)
        Err(_) => return syn::parse_file(text).map_err(located),
    };
    if let Some(span) = too_deep(&tokens, MAX_NESTING) {
        let start = span.start();
        return Err((
            start.line,
            start.column + 1,
            format!("brackets nest deeper than {MAX_NESTING} levels here"),
        ));
    }
    if body.starts_with("#!") && !body[2..].trim_start().starts_with('[') {
        return syn::parse_file(text).map_err(located);
    }
    syn::parse2(tokens).map_err(located)
}

/// The opening delimiter of the first group nested deeper than `limit`, walked with an
/// explicit stack.
fn too_deep(tokens: &proc_macro2::TokenStream, limit: usize) -> Option<proc_macro2::Span> {
    let mut stack = vec![tokens.clone().into_iter()];
    while let Some(top) = stack.last_mut() {
        match top.next() {
            Some(proc_macro2::TokenTree::Group(group)) => {
                if stack.len() > limit {
                    return Some(group.span_open());
                }
                stack.push(group.stream().into_iter());
            }
            Some(_) => {}
            None => {
                stack.pop();
            }
        }
    }
    None
}

/// An item defined directly in a module (not in an impl block or a trait).
fn module_item(
    name: String,
    kind: ItemKind,
    module: ModId,
    (first_line, last_line): (usize, usize),
    (refs, local_uses, opaque, literals, locals): Collected,
) -> Item {
    Item {
        name,
        kind,
        module,
        impl_of: None,
        trait_of: None,
        first_line,
        last_line,
        refs,
        scope: Scope {
            local_uses,
            generics: locals,
        },
        opaque,
        literals,
        macro_anchors: Vec::new(),
        invocation_names: Vec::new(),
    }
}

/// Items, as the body of an item-position macro may hold.
fn parse_items(input: syn::parse::ParseStream<'_>) -> syn::Result<Vec<syn::Item>> {
    let mut items = Vec::new();
    while !input.is_empty() {
        items.push(input.parse()?);
    }
    Ok(items)
}

/// Flattens a use tree into named entries and glob paths.
pub fn flatten_use(
    tree: &syn::UseTree,
    prefix: &mut Vec<String>,
    entries: &mut Vec<UseEntry>,
    globs: &mut Vec<Vec<String>>,
) {
    match tree {
        syn::UseTree::Path(p) => {
            prefix.push(p.ident.to_string());
            flatten_use(&p.tree, prefix, entries, globs);
            prefix.pop();
        }
        syn::UseTree::Name(n) => {
            let name = n.ident.to_string();
            if name == "self" {
                if let Some(last) = prefix.last() {
                    entries.push(UseEntry {
                        name: last.clone(),
                        path: prefix.clone(),
                    });
                }
            } else {
                let mut path = prefix.clone();
                path.push(name.clone());
                entries.push(UseEntry { name, path });
            }
        }
        syn::UseTree::Rename(r) => {
            let rename = r.rename.to_string();
            let mut path = prefix.clone();
            if r.ident != "self" {
                path.push(r.ident.to_string());
            }
            if rename != "_" {
                entries.push(UseEntry { name: rename, path });
            }
        }
        syn::UseTree::Glob(_) => globs.push(prefix.clone()),
        syn::UseTree::Group(g) => {
            for tree in &g.items {
                flatten_use(tree, prefix, entries, globs);
            }
        }
    }
}

fn lines_of(span: proc_macro2::Span) -> (usize, usize) {
    (span.start().line, span.end().line)
}

fn generics_of(generics: &syn::Generics) -> Vec<String> {
    generics
        .params
        .iter()
        .filter_map(|p| match p {
            syn::GenericParam::Type(t) => Some(t.ident.to_string()),
            syn::GenericParam::Const(c) => Some(c.ident.to_string()),
            syn::GenericParam::Lifetime(_) => None,
        })
        .collect()
}

fn item_attrs(item: &syn::Item) -> &[syn::Attribute] {
    match item {
        syn::Item::Const(i) => &i.attrs,
        syn::Item::Enum(i) => &i.attrs,
        syn::Item::ExternCrate(i) => &i.attrs,
        syn::Item::Fn(i) => &i.attrs,
        syn::Item::ForeignMod(i) => &i.attrs,
        syn::Item::Impl(i) => &i.attrs,
        syn::Item::Macro(i) => &i.attrs,
        syn::Item::Mod(i) => &i.attrs,
        syn::Item::Static(i) => &i.attrs,
        syn::Item::Struct(i) => &i.attrs,
        syn::Item::Trait(i) => &i.attrs,
        syn::Item::TraitAlias(i) => &i.attrs,
        syn::Item::Type(i) => &i.attrs,
        syn::Item::Union(i) => &i.attrs,
        syn::Item::Use(i) => &i.attrs,
        _ => &[],
    }
}

fn impl_item_attrs(item: &syn::ImplItem) -> &[syn::Attribute] {
    match item {
        syn::ImplItem::Const(i) => &i.attrs,
        syn::ImplItem::Fn(i) => &i.attrs,
        syn::ImplItem::Type(i) => &i.attrs,
        syn::ImplItem::Macro(i) => &i.attrs,
        _ => &[],
    }
}

/// Whether attributes mark test code: `#[test]`, or `#[cfg(...)]` mentioning `test`
/// outside a `not(...)`.
pub fn is_test(attrs: &[syn::Attribute]) -> bool {
    attrs.iter().any(|attr| {
        if attr.path().is_ident("test") {
            return true;
        }
        if !attr.path().is_ident("cfg") {
            return false;
        }
        match &attr.meta {
            syn::Meta::List(list) => cfg_requires_test(&list.tokens.to_string()),
            _ => false,
        }
    })
}

fn cfg_requires_test(cfg: &str) -> bool {
    let cfg = cfg.replace(' ', "");
    cfg == "test" || (cfg.starts_with("all(") && cfg[4..].split([',', ')']).any(|p| p == "test"))
}

fn path_attr(attrs: &[syn::Attribute]) -> Option<PathBuf> {
    attrs.iter().find_map(|attr| {
        if !attr.path().is_ident("path") {
            return None;
        }
        match &attr.meta {
            syn::Meta::NameValue(nv) => match &nv.value {
                syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) => Some(PathBuf::from(s.value())),
                _ => None,
            },
            _ => None,
        }
    })
}

/// Finds `#[rustfmt::skip]` attributes (outer and inner, anywhere in the file).
#[derive(Debug, Default)]
struct SkipFinder {
    lines: Vec<usize>,
}

impl<'ast> Visit<'ast> for SkipFinder {
    fn visit_attribute(&mut self, attr: &'ast syn::Attribute) {
        let segments: Vec<String> = attr
            .path()
            .segments
            .iter()
            .map(|s| s.ident.to_string())
            .collect();
        if segments.len() >= 2 && segments[0] == "rustfmt" && segments[1] == "skip" {
            self.lines.push(attr.span().start().line);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uses(src: &str) -> (Vec<(String, String)>, Vec<String>) {
        let item: syn::ItemUse = syn::parse_str(src).unwrap();
        let mut entries = Vec::new();
        let mut globs = Vec::new();
        flatten_use(&item.tree, &mut Vec::new(), &mut entries, &mut globs);
        (
            entries
                .into_iter()
                .map(|e| (e.name, e.path.join("::")))
                .collect(),
            globs.into_iter().map(|g| g.join("::")).collect(),
        )
    }

    #[test]
    fn use_trees_flatten_with_renames_groups_self_and_globs() {
        let (entries, globs) = uses("use a::{b as c, d::{self, e}, f::*, g as _};");
        assert_eq!(
            entries,
            [
                ("c".to_string(), "a::b".to_string()),
                ("d".to_string(), "a::d".to_string()),
                ("e".to_string(), "a::d::e".to_string()),
            ]
        );
        assert_eq!(globs, ["a::f"]);
    }

    /// The program with every id and every definition in a fixed order.
    fn shape(program: &Program) -> Vec<String> {
        let mut out: Vec<String> = program.files.iter().map(|f| format!("{f:?}")).collect();
        for m in program.modules.iter() {
            let mut defs: Vec<String> = m.defs.iter().map(|d| format!("{d:?}")).collect();
            defs.sort();
            out.push(format!(
                "{:?} {:?} {:?} {:?} {defs:?} {:?} {:?}",
                m.path, m.parent, m.crate_root, m.file, m.uses, m.globs
            ));
        }
        out.extend(program.items.iter().map(|i| format!("{i:?}")));
        out.extend(program.impls.iter().map(|i| format!("{i:?}")));
        let mut crates: Vec<String> = program.crates.iter().map(|c| format!("{c:?}")).collect();
        crates.sort();
        out.extend(crates);
        out
    }

    #[test]
    fn crates_loaded_apart_and_appended_make_the_program_loaded_in_order() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/basic");
        let registration = HashSet::new();
        let mut together = Loader::new(&root, &registration);
        let mut apart = Loader::new(&root, &registration);
        for name in ["plan", "fw", "fw2", "tasks"] {
            let file = PathBuf::from(format!("{name}/src/lib.rs"));
            together.load_crate(name, &file);
            let mut alone = Loader::new(&root, &registration);
            alone.load_crate(name, &file);
            apart.append(alone);
        }
        assert!(together.program.items.len() > 10);
        assert!(!together.diagnostics.is_empty(), "plan's broken file");
        assert_eq!(shape(&together.program), shape(&apart.program));
        assert_eq!(together.diagnostics, apart.diagnostics);
        assert_eq!(together.unreadable, apart.unreadable);
    }

    #[test]
    fn test_attributes() {
        let f: syn::ItemFn = syn::parse_str("#[cfg(all(test, unix))] fn f() {}").unwrap();
        assert!(is_test(&f.attrs));
        let g: syn::ItemFn = syn::parse_str("#[cfg(not(test))] fn f() {}").unwrap();
        assert!(!is_test(&g.attrs));
        let h: syn::ItemFn = syn::parse_str("#[test] fn f() {}").unwrap();
        assert!(is_test(&h.attrs));
    }
}

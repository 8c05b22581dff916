//! Name resolution through `use` declarations (renames, nested groups, globs, `self`,
//! `super`, `crate`, re-exports) and full paths, as Rust 2018+ resolves them: a name is
//! looked up in the item's block-level uses, then the module's own definitions, its `use`
//! entries and its glob imports, then the crate names; associated items (methods, enum
//! variants, trait members) are found on the type or trait a path reaches.

use std::collections::{HashMap, HashSet};

use super::model::{Def, ImplId, ItemId, ItemKind, ModId, Program, RefKind, Scope, Table};

/// The result of resolving a path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Resolved {
    /// The path names this definition; `along` holds the items named by its prefixes
    /// (`Type` in `Type::new`).
    Def {
        /// The final definition.
        def: Def,
        /// Items named by prefixes of the path.
        along: Vec<ItemId>,
    },
    /// The path names an associated item the analyzer cannot see (derived, or from an
    /// external trait) on this type: the type is reached and the name is a method called.
    Assoc {
        /// The type (or trait).
        owner: ItemId,
        /// The associated name.
        name: String,
    },
    /// Outside the analyzed crates.
    External,
    /// A name that could not be resolved.
    Unresolved {
        /// True when the path led into an analyzed crate (always worth a diagnostic).
        inside: bool,
    },
}

/// Names in the Rust prelude and primitive types: resolved as external.
const PRELUDE: &[&str] = &[
    "Option",
    "Some",
    "None",
    "Result",
    "Ok",
    "Err",
    "Vec",
    "String",
    "Box",
    "ToString",
    "ToOwned",
    "Clone",
    "Copy",
    "Send",
    "Sync",
    "Sized",
    "Unpin",
    "Drop",
    "Fn",
    "FnMut",
    "FnOnce",
    "Default",
    "Iterator",
    "IntoIterator",
    "Extend",
    "DoubleEndedIterator",
    "ExactSizeIterator",
    "PartialEq",
    "Eq",
    "PartialOrd",
    "Ord",
    "AsRef",
    "AsMut",
    "Into",
    "From",
    "TryFrom",
    "TryInto",
    "FromIterator",
    "bool",
    "char",
    "str",
    "u8",
    "u16",
    "u32",
    "u64",
    "u128",
    "usize",
    "i8",
    "i16",
    "i32",
    "i64",
    "i128",
    "isize",
    "f32",
    "f64",
    "std",
    "core",
    "alloc",
];

/// The resolver: the program plus indexes of impls by self type.
#[derive(Debug)]
pub struct Resolver<'p> {
    program: &'p Program,
    /// For each type item, its impl blocks.
    pub impls_by_type: HashMap<ItemId, Vec<ImplId>>,
    /// For each impl, its resolved self type.
    pub impl_self: Table<ImplId, Option<ItemId>>,
    /// For each impl, its resolved trait (`Some(None)`: an external trait).
    pub impl_trait: Table<ImplId, Option<Option<ItemId>>>,
}

/// The context a path is resolved in.
#[derive(Debug, Clone, Copy)]
pub struct Context<'s> {
    /// The module.
    pub module: ModId,
    /// The item's scope (block uses, generics).
    pub scope: &'s Scope,
    /// What `Self` means.
    pub self_item: Option<ItemId>,
}

impl<'p> Resolver<'p> {
    /// Builds the resolver and resolves every impl's self type and trait.
    pub fn new(program: &'p Program) -> Self {
        let mut resolver = Resolver {
            program,
            impls_by_type: HashMap::new(),
            impl_self: program.impls.iter().map(|_| None).collect(),
            impl_trait: program.impls.iter().map(|_| None).collect(),
        };
        for (id, imp) in program.impls.enumerate() {
            let ctx = Context {
                module: imp.module,
                scope: &imp.scope,
                self_item: None,
            };
            if !imp.self_path.is_empty()
                && let Resolved::Def {
                    def: Def::Item(t), ..
                } = resolver.resolve(ctx, &imp.self_path, RefKind::Type)
                && program.items[t].kind.is_type()
            {
                resolver.impl_self[id] = Some(t);
                resolver.impls_by_type.entry(t).or_default().push(id);
            }
            if let Some(path) = &imp.trait_path {
                resolver.impl_trait[id] = Some(match resolver.resolve(ctx, path, RefKind::Type) {
                    Resolved::Def {
                        def: Def::Item(t), ..
                    } if program.items[t].kind == ItemKind::Trait => Some(t),
                    _ => None,
                });
            }
        }
        resolver
    }

    /// The program.
    pub fn program(&self) -> &'p Program {
        self.program
    }

    /// The context of an item's own references.
    pub fn item_context<'s>(&self, item: ItemId) -> Context<'s>
    where
        'p: 's,
    {
        let it = &self.program.items[item];
        let self_item = match (it.impl_of, it.kind == ItemKind::Trait) {
            (Some(imp), _) => self.impl_self[imp],
            (None, true) => Some(item),
            (None, false) if it.kind.is_type() => Some(item),
            _ => None,
        };
        Context {
            module: it.module,
            scope: &it.scope,
            self_item,
        }
    }

    /// The context of an impl's shell references.
    pub fn impl_context<'s>(&self, imp: ImplId) -> Context<'s>
    where
        'p: 's,
    {
        let i = &self.program.impls[imp];
        Context {
            module: i.module,
            scope: &i.scope,
            self_item: self.impl_self[imp],
        }
    }

    /// Resolves an absolute path such as `crate_name::module::Item` (configuration paths).
    pub fn resolve_absolute(&self, path: &str) -> Option<Def> {
        let segments: Vec<String> = path.split("::").map(str::to_string).collect();
        let root = *self.program.crates.get(&segments[0])?;
        let scope = Scope::default();
        let ctx = Context {
            module: root,
            scope: &scope,
            self_item: None,
        };
        let mut rooted = vec!["crate".to_string()];
        rooted.extend(segments[1..].iter().cloned());
        match self.resolve(ctx, &rooted, RefKind::Value) {
            Resolved::Def { def, .. } => Some(def),
            _ => None,
        }
    }

    /// Resolves a path written in `ctx`.
    pub fn resolve(&self, ctx: Context<'_>, path: &[String], kind: RefKind) -> Resolved {
        self.resolve_guarded(ctx, path, kind, &mut HashSet::new())
    }

    fn resolve_guarded(
        &self,
        ctx: Context<'_>,
        path: &[String],
        kind: RefKind,
        visiting: &mut HashSet<(ModId, String)>,
    ) -> Resolved {
        let Some(first) = path.first() else {
            return Resolved::Unresolved { inside: false };
        };
        let last_kind = if path.len() == 1 {
            kind
        } else {
            RefKind::Pattern
        };
        let mut along = Vec::new();
        let mut current = match first.as_str() {
            "crate" => Def::Module(self.program.modules[ctx.module].crate_root),
            "self" => Def::Module(ctx.module),
            "super" => match self.program.modules[ctx.module].parent {
                Some(p) => Def::Module(p),
                None => return Resolved::Unresolved { inside: true },
            },
            "Self" => match ctx.self_item {
                Some(t) => Def::Item(t),
                None => return Resolved::Unresolved { inside: false },
            },
            name => {
                if ctx.scope.generics.iter().any(|g| g == name) {
                    return Resolved::External;
                }
                if let Some(entry) = ctx.scope.local_uses.iter().find(|u| u.name == name) {
                    let local = Context {
                        scope: &Scope::default(),
                        ..ctx
                    };
                    match self.resolve_guarded(local, &entry.path, last_kind, visiting) {
                        Resolved::Def { def, along: a } => {
                            along.extend(a);
                            def
                        }
                        Resolved::Unresolved { .. } if self.names_external_crate(&entry.path) => {
                            return Resolved::External;
                        }
                        other => return other,
                    }
                } else if let Some(def) = self.lookup(ctx.module, name, last_kind, visiting) {
                    def
                } else if let Some(&root) = self.program.crates.get(name) {
                    Def::Module(root)
                } else {
                    return if PRELUDE.contains(&name) {
                        Resolved::External
                    } else {
                        Resolved::Unresolved { inside: false }
                    };
                }
            }
        };
        for (i, segment) in path.iter().enumerate().skip(1) {
            let want = if i + 1 == path.len() {
                kind
            } else {
                RefKind::Pattern
            };
            if segment == "super" {
                if let Def::Module(m) = current
                    && let Some(p) = self.program.modules[m].parent
                {
                    current = Def::Module(p);
                    continue;
                }
                return Resolved::Unresolved { inside: true };
            }
            if segment == "self" {
                continue;
            }
            current = match current {
                Def::Module(m) => match self.lookup(m, segment, want, visiting) {
                    Some(def) => def,
                    None => return Resolved::Unresolved { inside: true },
                },
                Def::Item(owner) => {
                    along.push(owner);
                    match self.associated(owner, segment) {
                        Some(def) => def,
                        None => {
                            return Resolved::Assoc {
                                owner,
                                name: segment.clone(),
                            };
                        }
                    }
                }
                Def::Variant(_) => return Resolved::Unresolved { inside: true },
                Def::External => return Resolved::External,
            };
        }
        if current == Def::External {
            return Resolved::External;
        }
        Resolved::Def {
            def: current,
            along,
        }
    }

    /// Whether a `use` path starts with an external crate's name (a first segment that is
    /// neither `crate`, `self`, `super`, a configured crate nor a local name).
    fn names_external_crate(&self, path: &[String]) -> bool {
        let first = path[0].as_str();
        !self.program.crates.contains_key(first) && !["crate", "self", "super"].contains(&first)
    }

    /// An associated item `name` of a type or trait: an enum variant, a method or constant
    /// of one of its impls (inherent first), or a trait member.
    pub fn associated(&self, owner: ItemId, name: &str) -> Option<Def> {
        let item = &self.program.items[owner];
        if let ItemKind::Enum(variants) = &item.kind
            && variants.iter().any(|v| v == name)
        {
            return Some(Def::Variant(owner));
        }
        if item.kind == ItemKind::Trait {
            return self
                .program
                .items
                .position(|m| m.trait_of == Some(owner) && m.name == name)
                .map(Def::Item);
        }
        let impls = self.impls_by_type.get(&owner)?;
        let mut ordered: Vec<ImplId> = impls.clone();
        ordered.sort_by_key(|&i| self.program.impls[i].trait_path.is_some());
        ordered.iter().find_map(|&imp| {
            self.program.impls[imp]
                .methods
                .iter()
                .copied()
                .find(|&m| self.program.items[m].name == name)
                .map(Def::Item)
        })
    }

    /// Looks a name up in a module: its definitions, `use` entries, glob imports.
    fn lookup(
        &self,
        module: ModId,
        name: &str,
        want: RefKind,
        visiting: &mut HashSet<(ModId, String)>,
    ) -> Option<Def> {
        if !visiting.insert((module, name.to_string())) {
            return None;
        }
        let m = &self.program.modules[module];
        let mut candidates: Vec<Def> = m.defs.get(name).cloned().unwrap_or_default();
        let ctx_scope = Scope::default();
        let ctx = Context {
            module,
            scope: &ctx_scope,
            self_item: None,
        };
        for entry in m.uses.iter().filter(|u| u.name == name) {
            match self.resolve_guarded(ctx, &entry.path, want, visiting) {
                Resolved::Def { def, .. } => candidates.push(def),
                Resolved::External | Resolved::Assoc { .. } => candidates.push(Def::External),
                Resolved::Unresolved { .. } => {
                    if self.names_external_crate(&entry.path) {
                        candidates.push(Def::External);
                    }
                }
            }
        }
        if candidates.is_empty() {
            for glob in &m.globs {
                match self.resolve_guarded(ctx, glob, RefKind::Pattern, visiting) {
                    Resolved::Def {
                        def: Def::Module(g),
                        ..
                    } => {
                        if let Some(def) = self.lookup(g, name, want, visiting) {
                            candidates.push(def);
                        }
                    }
                    Resolved::Def {
                        def: Def::Item(e), ..
                    } => {
                        if let Some(def @ Def::Variant(_)) = self.associated(e, name) {
                            candidates.push(def);
                        }
                    }
                    _ => {}
                }
            }
        }
        visiting.remove(&(module, name.to_string()));
        self.prefer(candidates, want)
    }

    fn prefer(&self, candidates: Vec<Def>, want: RefKind) -> Option<Def> {
        let rank = |def: &Def| -> u8 {
            let item_kind = match def {
                Def::Item(i) => Some(&self.program.items[*i].kind),
                _ => None,
            };
            let is_macro = item_kind.is_some_and(|k| *k == ItemKind::Macro);
            if is_macro != (want == RefKind::Macro) {
                return 4;
            }
            let is_type = item_kind.is_some_and(|k| k.is_type() || *k == ItemKind::Trait);
            let is_value = match item_kind {
                Some(ItemKind::Fn | ItemKind::Const | ItemKind::Static) => true,
                Some(ItemKind::Struct(style)) => *style != super::model::StructStyle::Named,
                _ => matches!(def, Def::Variant(_)),
            };
            match want {
                RefKind::Type => match def {
                    _ if is_type => 0,
                    Def::External => 1,
                    Def::Module(_) => 2,
                    _ => 3,
                },
                RefKind::Value | RefKind::Call | RefKind::Construct => match def {
                    _ if is_value => 0,
                    _ if is_type => 1,
                    Def::External => 1,
                    _ => 2,
                },
                RefKind::Macro => match def {
                    _ if is_macro => 0,
                    _ => 1,
                },
                RefKind::Pattern | RefKind::Method => match def {
                    Def::Module(_) => 0,
                    _ if is_type => 1,
                    Def::External => 2,
                    _ => 3,
                },
            }
        };
        candidates.into_iter().min_by_key(rank)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reuse::parse::Loader;

    fn program(files: &[(&str, &str)]) -> (tempdir::Dir, Program) {
        let dir = tempdir::Dir::new();
        for (path, text) in files {
            dir.write(path, text);
        }
        let reg = HashSet::new();
        let mut loader = Loader::new(dir.path(), &reg);
        assert!(loader.load_crate("fw", std::path::Path::new("fw/lib.rs")));
        assert!(loader.diagnostics.is_empty(), "{:?}", loader.diagnostics);
        (dir, loader.program)
    }

    fn resolves_to(r: &Resolver<'_>, path: &str) -> String {
        match r.resolve_absolute(path) {
            Some(Def::Item(i)) => r.program().item_path(i),
            Some(Def::Variant(i)) => format!("variant of {}", r.program().item_path(i)),
            other => format!("{other:?}"),
        }
    }

    #[test]
    fn re_exports_globs_renames_and_super() {
        let (_dir, p) = program(&[
            (
                "fw/lib.rs",
                "mod inner; pub use inner::deep::{Thing as Renamed, helper};\npub use inner::*;\n",
            ),
            ("fw/inner.rs", "pub mod deep;\npub struct Top;\n"),
            (
                "fw/inner/deep.rs",
                "pub struct Thing;\nimpl Thing { pub fn new() -> Self { Thing } }\npub fn helper() {}\npub enum E { A, B }\npub use self::E::*;\npub fn up() -> super::Top { super::Top }\n",
            ),
        ]);
        let r = Resolver::new(&p);
        assert_eq!(resolves_to(&r, "fw::Renamed"), "fw::inner::deep::Thing");
        assert_eq!(
            resolves_to(&r, "fw::Renamed::new"),
            "fw::inner::deep::Thing::new"
        );
        assert_eq!(resolves_to(&r, "fw::helper"), "fw::inner::deep::helper");
        assert_eq!(resolves_to(&r, "fw::Top"), "fw::inner::Top");
        assert_eq!(
            resolves_to(&r, "fw::inner::deep::A"),
            "variant of fw::inner::deep::E"
        );
        assert_eq!(resolves_to(&r, "fw::Thing"), "None");
        assert_eq!(
            resolves_to(&r, "fw::inner::deep::up"),
            "fw::inner::deep::up"
        );
    }

    /// A throwaway directory for unit tests.
    mod tempdir {
        use std::path::{Path, PathBuf};

        pub struct Dir(PathBuf);

        impl Dir {
            pub fn new() -> Self {
                static COUNTER: std::sync::atomic::AtomicUsize =
                    std::sync::atomic::AtomicUsize::new(0);
                let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                let path =
                    std::env::temp_dir().join(format!("reuse-resolve-{}-{n}", std::process::id()));
                let _ = std::fs::remove_dir_all(&path);
                std::fs::create_dir_all(&path).unwrap();
                Dir(path)
            }

            pub fn path(&self) -> &Path {
                &self.0
            }

            pub fn write(&self, rel: &str, text: &str) {
                let path = self.0.join(rel);
                std::fs::create_dir_all(path.parent().unwrap()).unwrap();
                std::fs::write(path, text).unwrap();
            }
        }

        impl Drop for Dir {
            fn drop(&mut self) {
                let _ = std::fs::remove_dir_all(&self.0);
            }
        }
    }
}

//! The program model the analyzer builds from the sources: files, modules with their
//! definitions and `use` declarations, items with line ranges, impl blocks, and the raw
//! (not yet resolved) references found in each item.

use std::collections::HashMap;
use std::marker::PhantomData;
use std::path::PathBuf;

use super::lines::LineCounter;
use super::refs::OpaqueMacro;

/// A typed index into one [`Table`] of the program.
pub trait Id: Copy {
    /// The id of the row at this position.
    fn from_index(index: usize) -> Self;
    /// The row's position.
    fn index(self) -> usize;
}

macro_rules! ids {
    ($($(#[$doc:meta])* $name:ident;)*) => {$(
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub struct $name(usize);

        impl Id for $name {
            fn from_index(index: usize) -> Self {
                $name(index)
            }

            fn index(self) -> usize {
                self.0
            }
        }
    )*};
}

ids! {
    /// Id of a [`SourceFile`].
    FileId;
    /// Id of a [`Module`].
    ModId;
    /// Id of an [`Item`].
    ItemId;
    /// Id of an [`Impl`].
    ImplId;
}

/// Rows addressed by a typed id: the program's files, modules, items and impl blocks, and
/// what the analysis keeps per module, item or impl block.
#[derive(Debug, Clone)]
pub struct Table<I, T> {
    rows: Vec<T>,
    id: PhantomData<fn(I)>,
}

impl<I: Id, T> Table<I, T> {
    /// Appends a row; returns its id.
    pub fn push(&mut self, row: T) -> I {
        self.rows.push(row);
        I::from_index(self.rows.len() - 1)
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The id the next pushed row gets.
    pub fn next_id(&self) -> I {
        I::from_index(self.rows.len())
    }

    /// Every id, in order.
    pub fn ids(&self) -> impl Iterator<Item = I> + use<I, T> {
        (0..self.rows.len()).map(I::from_index)
    }

    /// The rows, in order.
    pub fn iter(&self) -> std::slice::Iter<'_, T> {
        self.rows.iter()
    }

    /// The rows with their ids, in order.
    pub fn enumerate(&self) -> impl Iterator<Item = (I, &T)> {
        self.rows
            .iter()
            .enumerate()
            .map(|(i, row)| (I::from_index(i), row))
    }

    /// The id of the first row that satisfies `pred`.
    pub fn position(&self, pred: impl FnMut(&T) -> bool) -> Option<I> {
        self.rows.iter().position(pred).map(I::from_index)
    }
}

impl<I, T> Default for Table<I, T> {
    fn default() -> Self {
        Table {
            rows: Vec::new(),
            id: PhantomData,
        }
    }
}

impl<I, T> FromIterator<T> for Table<I, T> {
    fn from_iter<It: IntoIterator<Item = T>>(rows: It) -> Self {
        Table {
            rows: rows.into_iter().collect(),
            id: PhantomData,
        }
    }
}

impl<I: Id, T> std::ops::Index<I> for Table<I, T> {
    type Output = T;

    fn index(&self, id: I) -> &T {
        &self.rows[id.index()]
    }
}

impl<I: Id, T> std::ops::IndexMut<I> for Table<I, T> {
    fn index_mut(&mut self, id: I) -> &mut T {
        &mut self.rows[id.index()]
    }
}

/// A parsed (or unparsable) source file.
#[derive(Debug)]
pub struct SourceFile {
    /// The path as opened (joined to the configuration's folder).
    pub path: PathBuf,
    /// The path relative to the configuration's folder, for messages and output.
    pub display: PathBuf,
    /// Line counter over the text.
    pub lines: LineCounter,
    /// Line ranges (inclusive) of test code: `#[cfg(test)]` and `#[test]` items.
    pub test_ranges: Vec<(usize, usize)>,
    /// Lines of `#[rustfmt::skip]` attributes.
    pub rustfmt_skips: Vec<usize>,
    /// Whether the file parsed.
    pub parsed: bool,
}

impl SourceFile {
    /// Code lines of the file that are not test code.
    pub fn non_test_code(&self) -> usize {
        let tests: usize = self
            .test_ranges
            .iter()
            .map(|&(first, last)| self.lines.range(first, last))
            .sum();
        self.lines.whole().saturating_sub(tests)
    }
}

/// A name defined in, or imported into, a module.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Def {
    /// A module.
    Module(ModId),
    /// An item.
    Item(ItemId),
    /// A variant of this enum item.
    Variant(ItemId),
    /// Something outside the analyzed crates (std, an external crate).
    External,
}

/// A `use` declaration binding one name (after renames and group flattening).
#[derive(Debug, Clone)]
pub struct UseEntry {
    /// The name it binds in the module (`_` imports bind nothing and are skipped).
    pub name: String,
    /// The path as written, from its first segment (`crate`, `self`, `super`, a crate name
    /// or a name in scope).
    pub path: Vec<String>,
}

/// One module (a file or an inline `mod`).
#[derive(Debug)]
pub struct Module {
    /// Full path, crate name first.
    pub path: Vec<String>,
    /// The parent module.
    pub parent: Option<ModId>,
    /// The crate's root module.
    pub crate_root: ModId,
    /// The file that holds it.
    pub file: FileId,
    /// Names defined here.
    pub defs: HashMap<String, Vec<Def>>,
    /// Names imported by `use`.
    pub uses: Vec<UseEntry>,
    /// Paths of glob imports (`use path::*`).
    pub globs: Vec<Vec<String>>,
}

impl Module {
    /// The module path joined with `::`.
    pub fn path_string(&self) -> String {
        self.path.join("::")
    }
}

/// Shape of a struct, which decides how it is constructed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StructStyle {
    /// `struct S { .. }`
    Named,
    /// `struct S(..);`: the name is also a constructor function.
    Tuple,
    /// `struct S;`: the name is also a value.
    Unit,
}

/// What an item is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ItemKind {
    /// A free function.
    Fn,
    /// A function inside an impl block.
    Method,
    /// A struct.
    Struct(StructStyle),
    /// An enum with its variant names.
    Enum(Vec<String>),
    /// A union.
    Union,
    /// A trait.
    Trait,
    /// A member of a trait (counted with the trait's definition).
    TraitMember,
    /// A type alias.
    TypeAlias,
    /// A constant (free or in an impl).
    Const,
    /// A static.
    Static,
    /// A `macro_rules!` definition; its references are the paths its rules' bodies name.
    Macro,
    /// A macro invocation in item position (`name! { .. }` outside any function); its
    /// references are the macro and what its body names.
    MacroCall,
}

impl ItemKind {
    /// Whether the item is a type (something an impl can be for).
    pub fn is_type(&self) -> bool {
        matches!(
            self,
            ItemKind::Struct(_) | ItemKind::Enum(_) | ItemKind::Union | ItemKind::TypeAlias
        )
    }
}

/// A reference as written in the source, before resolution.
#[derive(Debug, Clone)]
pub struct RawRef {
    /// Where the path appears.
    pub kind: RefKind,
    /// The path segments (for [`RefKind::Method`], the method name alone).
    pub path: Vec<String>,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// For a call or a method call, its first argument when that is a string literal (a
    /// node type name given to a tree-spec constructor such as `NodeSpec::new("Sequence")`,
    /// or the id a node type is registered under).
    pub literal: Option<String>,
    /// Found by scanning the tokens of a macro that does not parse as Rust (its unresolved
    /// names are not reported: they may be the macro's own syntax).
    pub scanned: bool,
    /// The registration call whose closure or turbofish holds the reference, if any.
    pub registration: Option<Registration>,
}

/// The registration call that holds a reference: such references are followed only from
/// the implementation and the domain file, and only when the registered id is used.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Registration {
    /// Registered under this string literal id.
    Id(String),
    /// Registered under an id that is no literal (a variable, a constant): always followed.
    Unnamed,
}

/// The syntactic position of a reference.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RefKind {
    /// A type, or a trait bound.
    Type,
    /// A value path (`x`, `CONST`, `Unit`, `Enum::Variant`, a function name not called).
    Value,
    /// The function of a call expression (`f(..)`, `Type::new(..)`, `Tuple(..)`).
    Call,
    /// The path of a struct literal (`S { .. }`).
    Construct,
    /// A path in a pattern (reaches, never constructs).
    Pattern,
    /// A method called by name (`x.name(..)`), or a trait method called by a qualified
    /// path whose receiver type is unknown.
    Method,
    /// The macro of an invocation (`name!(..)`, `path::name! { .. }`).
    Macro,
}

/// The resolution context of an item: where its names are looked up.
#[derive(Debug, Clone, Default)]
pub struct Scope {
    /// Block-level `use` declarations inside the item.
    pub local_uses: Vec<UseEntry>,
    /// Names local to the item, which resolve outside the analysis: its generic parameters
    /// and the items declared in its blocks (a `const` inside a function).
    pub generics: Vec<String>,
}

/// A named item.
#[derive(Debug)]
pub struct Item {
    /// Its name.
    pub name: String,
    /// What it is.
    pub kind: ItemKind,
    /// The module it is defined in.
    pub module: ModId,
    /// The impl block it belongs to.
    pub impl_of: Option<ImplId>,
    /// The trait it is a member of.
    pub trait_of: Option<ItemId>,
    /// First line (including attributes and doc comments).
    pub first_line: usize,
    /// Last line.
    pub last_line: usize,
    /// References in its definition.
    pub refs: Vec<RawRef>,
    /// Where its names resolve.
    pub scope: Scope,
    /// Macros in it whose bodies could not be read.
    pub opaque: Vec<OpaqueMacro>,
    /// String literals in it (other than registration ids): the node ids it may use.
    pub literals: Vec<String>,
    /// For a [`ItemKind::Macro`], the punctuation after each type name its rules declare
    /// ([`super::macros::anchors`]).
    pub macro_anchors: Vec<String>,
    /// For a [`ItemKind::MacroCall`], the names at the top level of its body with the
    /// punctuation after each ([`super::macros::top_level_names`]).
    pub invocation_names: Vec<(String, String)>,
}

/// An impl block.
#[derive(Debug)]
pub struct Impl {
    /// The module it is in.
    pub module: ModId,
    /// First line.
    pub first_line: usize,
    /// Last line.
    pub last_line: usize,
    /// The self type's path as written (empty for types that are not paths).
    pub self_path: Vec<String>,
    /// The trait's path as written, for trait impls.
    pub trait_path: Option<Vec<String>>,
    /// The functions it defines.
    pub methods: Vec<ItemId>,
    /// References in its header and non-function members (the "shell").
    pub shell_refs: Vec<RawRef>,
    /// Where its names resolve.
    pub scope: Scope,
    /// Line of its header.
    pub line: usize,
    /// Macros in its shell whose bodies could not be read.
    pub opaque: Vec<OpaqueMacro>,
}

/// The whole parsed program.
#[derive(Debug, Default)]
pub struct Program {
    /// The files.
    pub files: Table<FileId, SourceFile>,
    /// The modules.
    pub modules: Table<ModId, Module>,
    /// The items.
    pub items: Table<ItemId, Item>,
    /// The impl blocks.
    pub impls: Table<ImplId, Impl>,
    /// Crate name to root module.
    pub crates: HashMap<String, ModId>,
}

impl Program {
    /// Appends a program loaded on its own (one crate) after this one, its ids shifted by
    /// this one's table sizes: the result is the program one loader would have built loading
    /// this one's files and then the other's.
    pub fn append(&mut self, other: Program) {
        let (files, modules) = (self.files.len(), self.modules.len());
        let (items, impls) = (self.items.len(), self.impls.len());
        let module = |m: ModId| ModId(m.0 + modules);
        let item = |i: ItemId| ItemId(i.0 + items);
        self.files.rows.extend(other.files.rows);
        for mut m in other.modules.rows {
            m.parent = m.parent.map(module);
            m.crate_root = module(m.crate_root);
            m.file = FileId(m.file.0 + files);
            for def in m.defs.values_mut().flatten() {
                *def = match *def {
                    Def::Module(x) => Def::Module(module(x)),
                    Def::Item(x) => Def::Item(item(x)),
                    Def::Variant(x) => Def::Variant(item(x)),
                    Def::External => Def::External,
                };
            }
            self.modules.rows.push(m);
        }
        for mut it in other.items.rows {
            it.module = module(it.module);
            it.impl_of = it.impl_of.map(|i| ImplId(i.0 + impls));
            it.trait_of = it.trait_of.map(item);
            self.items.rows.push(it);
        }
        for mut imp in other.impls.rows {
            imp.module = module(imp.module);
            for m in &mut imp.methods {
                *m = item(*m);
            }
            self.impls.rows.push(imp);
        }
        self.crates.extend(
            other
                .crates
                .into_iter()
                .map(|(name, root)| (name, module(root))),
        );
    }

    /// The file that holds an item.
    pub fn item_file(&self, item: ItemId) -> FileId {
        self.modules[self.items[item].module].file
    }

    /// The full path of an item (`crate::module::Type::method`).
    pub fn item_path(&self, item: ItemId) -> String {
        let it = &self.items[item];
        let mut path = self.modules[it.module].path.clone();
        if let Some(owner) = it.trait_of {
            path.push(self.items[owner].name.clone());
        } else if let Some(imp) = it.impl_of {
            let imp = &self.impls[imp];
            if let Some(last) = imp.self_path.last() {
                path.push(last.clone());
            }
        }
        path.push(it.name.clone());
        path.join("::")
    }

    /// The crate name of a module.
    pub fn crate_of(&self, module: ModId) -> &str {
        &self.modules[self.modules[module].crate_root].path[0]
    }

    /// The file that holds a module, by path relative to the configuration folder.
    pub fn file_by_display(&self, display: &std::path::Path) -> Option<FileId> {
        self.files.position(|f| f.display == display)
    }
}

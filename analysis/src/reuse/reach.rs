//! Reachability at function granularity, in the spirit of rapid type analysis: from root
//! items, an item is reached when a reached item names it by a path; a method when it is
//! called by name and its type is reached (trait impl methods also need the type
//! instantiated somewhere in reached code); a trait's definition when the trait is named.
//! Which category may be entered from which is decided by the caller (framework code is not
//! entered from the domain file, excluded code never). The coarse [`Granularity::TypeClosure`]
//! makes a reached type bring all its impl blocks. References inside a registration call
//! are followed only from the implementation and the domain file, and only when the
//! registered id is used. A marginal run leaves out the references and impl blocks of
//! [`Removed`]: the instances of the components whose lines it measures.

use std::collections::{BTreeSet, HashMap, HashSet};

use super::model::{
    Def, ImplId, ItemId, ItemKind, ModId, Program, RawRef, RefKind, Registration, StructStyle,
    Table,
};
use super::resolve::{Context, Resolved, Resolver};

/// The category of a module's code for one implementation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Category {
    /// G: the implementation's own files.
    Glue,
    /// D: the task's domain file.
    Domain,
    /// F: the approach's framework crates.
    Framework,
    /// T: skill modules.
    Skill,
    /// L: solver modules.
    Solver,
    /// Another approach's framework.
    ForeignFramework,
    /// Anything else (environment, other implementations, excluded): never entered.
    Other,
}

impl Category {
    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// One reference after resolution.
#[derive(Debug, Clone)]
pub struct Ref {
    /// What it reaches.
    pub targets: Vec<Target>,
    /// The final item named, if any.
    pub named: Option<ItemId>,
    /// Its syntactic position.
    pub kind: RefKind,
    /// The method name for method references.
    pub method: Option<String>,
    /// Line.
    pub line: usize,
    /// Column.
    pub column: usize,
    /// `Some(inside)` when unresolved.
    pub unresolved: Option<bool>,
    /// The path as written.
    pub path: Vec<String>,
    /// A call's first argument when it is a string literal.
    pub literal: Option<String>,
    /// Found by a token scan of a macro body (never reported as unresolved).
    pub scanned: bool,
    /// The registration call that holds it, if any.
    pub registration: Option<Registration>,
}

/// What a reference reaches.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    /// The item is named.
    Item(ItemId),
    /// The type is constructed (and named).
    Construct(ItemId),
    /// A method of this name is called.
    Method(String),
}

/// Every item's and impl shell's references, resolved once.
#[derive(Debug)]
pub struct Resolution {
    /// Per item.
    pub items: Table<ItemId, Vec<Ref>>,
    /// Per impl block (header and non-function members).
    pub shells: Table<ImplId, Vec<Ref>>,
}

impl Resolution {
    /// Resolves all references of the program.
    pub fn new(resolver: &Resolver<'_>) -> Self {
        let program = resolver.program();
        let items = program
            .items
            .ids()
            .map(|i| {
                let ctx = resolver.item_context(i);
                program.items[i]
                    .refs
                    .iter()
                    .map(|r| resolve_ref(resolver, ctx, r))
                    .collect()
            })
            .collect();
        let shells = program
            .impls
            .ids()
            .map(|i| {
                let ctx = resolver.impl_context(i);
                program.impls[i]
                    .shell_refs
                    .iter()
                    .map(|r| resolve_ref(resolver, ctx, r))
                    .collect()
            })
            .collect();
        Resolution { items, shells }
    }
}

fn resolve_ref(resolver: &Resolver<'_>, ctx: Context<'_>, raw: &RawRef) -> Ref {
    let program = resolver.program();
    let mut out = Ref {
        targets: Vec::new(),
        named: None,
        kind: raw.kind,
        method: None,
        line: raw.line,
        column: raw.column,
        unresolved: None,
        path: raw.path.clone(),
        literal: raw.literal.clone(),
        scanned: raw.scanned,
        registration: raw.registration.clone(),
    };
    if raw.kind == RefKind::Method {
        out.method = raw.path.first().cloned();
        out.targets.extend(out.method.clone().map(Target::Method));
        return out;
    }
    match resolver.resolve(ctx, &raw.path, raw.kind) {
        Resolved::Def { def, along } => {
            out.targets.extend(along.into_iter().map(Target::Item));
            match def {
                Def::Item(x) => {
                    out.named = Some(x);
                    out.targets.push(Target::Item(x));
                    let constructs = match &program.items[x].kind {
                        ItemKind::Struct(style) => match raw.kind {
                            RefKind::Construct => true,
                            RefKind::Call => *style == StructStyle::Tuple,
                            RefKind::Value => *style == StructStyle::Unit,
                            _ => false,
                        },
                        ItemKind::Enum(_) | ItemKind::Union => raw.kind == RefKind::Construct,
                        ItemKind::TypeAlias => raw.kind == RefKind::Construct,
                        _ => false,
                    };
                    if constructs {
                        out.targets.push(Target::Construct(x));
                    }
                    if program.items[x].kind == ItemKind::TraitMember {
                        out.targets
                            .push(Target::Method(program.items[x].name.clone()));
                    }
                }
                Def::Variant(e) => {
                    out.named = Some(e);
                    out.targets.push(Target::Item(e));
                    if matches!(
                        raw.kind,
                        RefKind::Value | RefKind::Call | RefKind::Construct
                    ) {
                        out.targets.push(Target::Construct(e));
                    }
                }
                Def::Module(_) | Def::External => {}
            }
        }
        Resolved::Assoc { owner, name } => {
            out.named = Some(owner);
            out.targets.push(Target::Item(owner));
            out.targets.push(Target::Method(name));
        }
        Resolved::External => {}
        Resolved::Unresolved { inside } => out.unresolved = Some(inside),
    }
    out
}

/// What a reachability run found.
#[derive(Debug, Default, Clone)]
pub struct Reached {
    /// Reached items.
    pub items: BTreeSet<ItemId>,
    /// Impl blocks whose shell (header, associated types and constants) is reached.
    pub shells: BTreeSet<ImplId>,
    /// Types constructed in reached code.
    pub instantiated: HashSet<ItemId>,
    /// Method names called in reached code, with the categories that call them.
    pub called: HashMap<String, u8>,
}

/// The inputs of one reachability run.
pub struct Run<'a> {
    /// The resolver (for impl indexes).
    pub resolver: &'a Resolver<'a>,
    /// Resolved references.
    pub resolution: &'a Resolution,
    /// Category of each module.
    pub module_category: &'a Table<ModId, Category>,
    /// Whether code of the first category may enter code of the second.
    pub allow: &'a dyn Fn(Category, Category) -> bool,
    /// What a reached type brings.
    pub granularity: Granularity,
    /// The node ids the implementation uses (tree XML elements, string literals of its
    /// code): a registration under one of them is followed.
    pub used_ids: &'a HashSet<String>,
    /// Implicitly called method names.
    pub implicit: &'a HashSet<String>,
    /// How the approach builds nodes by name and by builder functions.
    pub builders: &'a Builders,
    /// Items never entered, whoever names them.
    pub gated: &'a HashSet<ItemId>,
    /// The roots a marginal run leaves out.
    pub removed: &'a Removed,
}

/// What a marginal run leaves out: the references by which the implementation's own code
/// instantiates the components measured (by their position in an item's or an impl
/// shell's resolved references) and the impl blocks that are instances themselves.
#[derive(Debug, Default, Clone)]
pub struct Removed {
    /// References of items, as (item, index in [`Resolution::items`]).
    pub item_refs: HashSet<(ItemId, usize)>,
    /// References of impl shells, as (impl block, index in [`Resolution::shells`]).
    pub shell_refs: HashSet<(ImplId, usize)>,
    /// Impl blocks neither entered nor dispatched (nor their methods).
    pub impls: HashSet<ImplId>,
}

impl Removed {
    /// Adds everything `other` removes.
    pub fn extend(&mut self, other: &Removed) {
        self.item_refs.extend(&other.item_refs);
        self.shell_refs.extend(&other.shell_refs);
        self.impls.extend(&other.impls);
    }
}

/// What a reached type brings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Granularity {
    /// Only the methods called by name (and trait methods of instantiated types).
    Function,
    /// All its impl blocks, inherent and trait (the coarse sensitivity check).
    TypeClosure,
}

/// An approach's node builders: tree-spec constructors with the node type each literal
/// names, and functions that instantiate types by themselves.
#[derive(Debug, Default, Clone)]
pub struct Builders {
    /// Functions such as `NodeSpec::new` that take a node type name.
    pub spec_constructors: HashSet<ItemId>,
    /// Node type name to the type it instantiates.
    pub spec_nodes: HashMap<String, ItemId>,
    /// Functions whose reach instantiates these types.
    pub instantiates: HashMap<ItemId, Vec<ItemId>>,
    /// Registration functions and the node types behind them, instantiated where the
    /// registered id is used.
    pub registrations: HashMap<ItemId, Vec<ItemId>>,
    /// Registration functions by name, for calls by method name.
    pub registration_names: HashMap<String, ItemId>,
}

impl Builders {
    /// The type a reference instantiates through a tree-spec constructor, if any.
    pub fn spec_node(&self, r: &Ref) -> Option<ItemId> {
        let named = r.named?;
        if r.kind != RefKind::Call || !self.spec_constructors.contains(&named) {
            return None;
        }
        self.spec_nodes.get(r.literal.as_deref()?).copied()
    }

    /// Whether a type is the node type of a tree element (`spec_nodes`): it is
    /// instantiated where an implementation uses the element, never by a construction in
    /// framework code (the tree builder that makes the element's node).
    pub fn is_element_type(&self, t: ItemId) -> bool {
        self.spec_nodes.values().any(|&n| n == t)
    }

    /// The registration function a reference calls, if any (by item for a path call, by
    /// name for a method call).
    pub fn registration(&self, r: &Ref) -> Option<ItemId> {
        match (&r.method, r.named) {
            (Some(name), _) => self.registration_names.get(name).copied(),
            (None, Some(f)) if r.kind == RefKind::Call => {
                self.registrations.contains_key(&f).then_some(f)
            }
            _ => None,
        }
    }
}

impl std::fmt::Debug for Run<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Run")
            .field("granularity", &self.granularity)
            .finish()
    }
}

impl Run<'_> {
    fn program(&self) -> &Program {
        self.resolver.program()
    }

    /// The category of an item.
    pub fn category(&self, item: ItemId) -> Category {
        self.module_category[self.program().items[item].module]
    }

    fn module_category(&self, module: ModId) -> Category {
        self.module_category[module]
    }

    /// Runs from the given roots (reached whatever their category) and the types that
    /// tree XML instantiates (reached and instantiated).
    pub fn run_with(
        &self,
        roots: impl IntoIterator<Item = ItemId>,
        instantiated: &[ItemId],
    ) -> Reached {
        let mut state = State {
            reached: Reached::default(),
            work: Vec::new(),
        };
        for root in roots {
            self.enter(&mut state, root);
        }
        for &t in instantiated {
            state.reached.instantiated.insert(t);
            self.enter(&mut state, t);
        }
        loop {
            while let Some(item) = state.work.pop() {
                self.process(&mut state, item);
            }
            if !self.dispatch(&mut state) {
                break;
            }
        }
        state.reached
    }

    /// Reaches `item` unless it is gated; true when it is new.
    fn enter(&self, state: &mut State, item: ItemId) -> bool {
        let removed_impl = || {
            self.program().items[item]
                .impl_of
                .is_some_and(|imp| self.removed.impls.contains(&imp))
        };
        let new =
            !self.gated.contains(&item) && !removed_impl() && state.reached.items.insert(item);
        if new {
            state.work.push(item);
        }
        new
    }

    fn reach(&self, state: &mut State, from: Category, item: ItemId) {
        if (self.allow)(from, self.category(item)) {
            self.enter(state, item);
        }
    }

    fn process(&self, state: &mut State, item: ItemId) {
        let program = self.program();
        let it = &program.items[item];
        let from = self.category(item);
        if let Some(owner) = it.trait_of {
            self.enter(state, owner);
        }
        if let Some(imp) = it.impl_of {
            self.shell(state, imp);
        }
        for &t in self.builders.instantiates.get(&item).into_iter().flatten() {
            state.reached.instantiated.insert(t);
            self.enter(state, t);
        }
        let closure = self.granularity == Granularity::TypeClosure;
        if closure && it.kind.is_type() {
            for &imp in self.resolver.impls_by_type.get(&item).into_iter().flatten() {
                for &m in &program.impls[imp].methods {
                    self.enter(state, m);
                }
                self.shell(state, imp);
            }
        }
        for (at, r) in self.resolution.items[item].iter().enumerate() {
            if !self.removed.item_refs.contains(&(item, at)) {
                self.apply(state, from, r);
            }
        }
    }

    fn shell(&self, state: &mut State, imp: ImplId) {
        if !self.removed.impls.contains(&imp) && state.reached.shells.insert(imp) {
            let from = self.module_category(self.program().impls[imp].module);
            for (at, r) in self.resolution.shells[imp].iter().enumerate() {
                if !self.removed.shell_refs.contains(&(imp, at)) {
                    self.apply(state, from, r);
                }
            }
        }
    }

    /// Whether a reference in a registration call is followed from code of `from`.
    fn follows(&self, from: Category, registration: &Registration) -> bool {
        matches!(from, Category::Glue | Category::Domain)
            && match registration {
                Registration::Id(id) => self.used_ids.contains(id),
                Registration::Unnamed => true,
            }
    }

    fn apply(&self, state: &mut State, from: Category, r: &Ref) {
        if let Some(registration) = &r.registration
            && !self.follows(from, registration)
        {
            return;
        }
        if let Some(t) = self.builders.spec_node(r)
            && (self.allow)(from, self.category(t))
        {
            state.reached.instantiated.insert(t);
            self.enter(state, t);
        }
        for target in &r.targets {
            match target {
                Target::Item(x) => self.reach(state, from, *x),
                Target::Construct(x) => {
                    if (self.allow)(from, self.category(*x)) {
                        // the framework's tree builder constructing an element's node type
                        // does not instantiate it: only the element's use does
                        if from != Category::Framework || !self.builders.is_element_type(*x) {
                            state.reached.instantiated.insert(*x);
                        }
                        self.enter(state, *x);
                    }
                }
                Target::Method(name) => {
                    *state.reached.called.entry(name.clone()).or_default() |= from.bit();
                }
            }
        }
    }

    /// One round of method dispatch; true when something new was reached.
    fn dispatch(&self, state: &mut State) -> bool {
        let program = self.program();
        let mut changed = false;
        for (imp_id, imp) in program.impls.enumerate() {
            let category = self.module_category(imp.module);
            if category == Category::Other || self.removed.impls.contains(&imp_id) {
                continue;
            }
            let reached = &state.reached;
            let trait_of = self.resolver.impl_trait[imp_id];
            let trait_ok = match trait_of {
                None | Some(None) => true,
                Some(Some(tr)) => reached.items.contains(&tr),
            };
            if !trait_ok {
                continue;
            }
            let self_type = self.resolver.impl_self[imp_id];
            let type_ok = match self_type {
                Some(t) => {
                    reached.items.contains(&t)
                        && (trait_of.is_none()
                            || self.granularity == Granularity::TypeClosure
                            || reached.instantiated.contains(&t))
                }
                None => matches!(trait_of, Some(Some(_))),
            };
            if !type_ok {
                continue;
            }
            let mut new = Vec::new();
            for &m in &imp.methods {
                if reached.items.contains(&m) {
                    continue;
                }
                let name = &program.items[m].name;
                let callers = reached.called.get(name).copied().unwrap_or(0);
                let called = (0..8u8).any(|bit| {
                    callers & (1 << bit) != 0 && (self.allow)(category_of_bit(bit), category)
                });
                let implicit = trait_of.is_some() && self.run_implicit(name);
                if called || implicit {
                    new.push(m);
                }
            }
            if imp.methods.is_empty()
                && trait_of.is_some()
                && !state.reached.shells.contains(&imp_id)
            {
                self.shell(state, imp_id);
                changed = true;
            }
            for m in new {
                changed |= self.enter(state, m);
            }
        }
        changed
    }

    fn run_implicit(&self, name: &str) -> bool {
        self.implicit.contains(name)
    }
}

fn category_of_bit(bit: u8) -> Category {
    [
        Category::Glue,
        Category::Domain,
        Category::Framework,
        Category::Skill,
        Category::Solver,
        Category::ForeignFramework,
        Category::Other,
    ]
    .get(bit as usize)
    .copied()
    .unwrap_or(Category::Other)
}

#[derive(Debug)]
struct State {
    reached: Reached,
    work: Vec<ItemId>,
}

//! The analysis itself: loads the configured crates, classifies every module for each
//! implementation (G, D, F, T, L or not counted, I among G's items), reads its tree XML, runs
//! the reachability at function granularity and under the type closure, counts lines and
//! tokens, component instances and references, C by the marginal rule (the reachability run
//! again without a component's instances) and by the module rule, the glue copied between
//! tasks, orders the approaches of each task under every rule, and raises the diagnostics
//! and fairness flags. One implementation is measured in named steps
//! ([`Analysis::implementation`]).

use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};
use std::path::{Component as PathComponent, Path, PathBuf};

use super::change::{self, Reach};
use super::clones::{self, CodeLines};
use super::config::{Approach, Config, Implementation, Modules, Task};
use super::diagnostics::{self, Diagnostic, Kind};
use super::model::{Def, FileId, ImplId, ItemId, ItemKind, ModId, Module, Program, RefKind, Table};
use super::ordering;
use super::parse::Loader;
use super::reach::{
    Builders, Category, Granularity, Reached, Ref, Removed, Resolution, Run, Target,
};
use super::report::{
    ClosureLines, ComponentLines, ComponentReport, FrakesTerry, ImplementationReport, Lines,
    NewCode, Ratios, ReachedItems, Report, SCHEMA_VERSION, TaskReport, TokenCounts, ratio,
};
use super::resolve::Resolver;
use super::rustfmt;
use super::tokens::{self, Token};
use super::xml;

/// Stack size of the analysis thread: the parser and visitors recurse once per nesting
/// level of the code they read (up to [`super::parse::MAX_NESTING`] brackets, and chains of
/// operators or method calls), so the analysis does not run on a caller's small stack.
const STACK_SIZE: usize = 256 << 20;

/// Runs the whole analysis described by a configuration, on a thread with a large stack.
pub fn analyze(config: &Config) -> Report {
    std::thread::scope(|scope| {
        let worker = std::thread::Builder::new()
            .name("reuse-analysis".to_string())
            .stack_size(STACK_SIZE)
            .spawn_scoped(scope, || analyze_here(config));
        match worker {
            Ok(worker) => worker
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
            // no thread to be had: the caller's stack still serves ordinary code
            Err(_) => analyze_here(config),
        }
    })
}

fn analyze_here(config: &Config) -> Report {
    let registration: HashSet<String> = config
        .analysis
        .registration_methods
        .iter()
        .cloned()
        .collect();
    let implicit: HashSet<String> = config.analysis.implicit_methods.iter().cloned().collect();
    // The formatting checks run beside the analysis, started crate by crate as the files
    // that may hold measured lines load; only the files measured in the end are reported.
    let measurable = Measurable::new(config);
    let (mut loader, mut formatting) = load_crates(config, &registration, &measurable);
    let from = loader.program.modules.len();
    let mut diagnostics = Vec::new();
    // Make sure every configured file is in the program.
    let mut wanted: Vec<PathBuf> = Vec::new();
    for task in &config.tasks {
        wanted.extend(task.domain_files().iter().map(|f| normalize(f)));
        for implementation in &task.implementations {
            wanted.extend(implementation.files.iter().map(|f| normalize(f)));
        }
    }
    for file in wanted {
        if loader.program.file_by_display(&file).is_some() || loader.is_unreadable(&file) {
            continue;
        }
        if config.root.join(&file).is_file() {
            loader.load_standalone(&file);
            diagnostics.push(
                Diagnostic::warning(
                    Kind::NotInCrate,
                    "configured file is not in any configured crate's module tree; analyzed as a module of a synthetic crate for its folder (`super::` reaches its sibling files)",
                )
                .at(&file, 0, 0),
            );
        } else {
            diagnostics.push(
                Diagnostic::warning(Kind::MissingFile, "configured file does not exist")
                    .at(&file, 0, 0),
            );
        }
    }
    if config.analysis.rustfmt_check {
        formatting.start(measurable.files(&loader.program, from));
    }
    diagnostics.append(&mut loader.diagnostics);
    let mut program = loader.program;
    super::macros::define_generated_types(&mut program);
    let resolver = Resolver::new(&program);
    let resolution = Resolution::new(&resolver);
    let config_text = std::fs::read_to_string(&config.file).unwrap_or_default();
    let mut tokens = HashMap::new();
    for task in &config.tasks {
        let domain = task.domain_files();
        let files = task
            .implementations
            .iter()
            .flat_map(|i| &i.files)
            .chain(&domain);
        for f in files {
            if let Some(file) = program.file_by_display(&normalize(f))
                && let Some(found) = tokens::rust(program.files[file].lines.text())
            {
                tokens.insert(file, found);
            }
        }
    }
    let analysis = Analysis {
        config,
        config_text: &config_text,
        program: &program,
        resolver: &resolver,
        resolution: &resolution,
        implicit: &implicit,
        interface_macros: HashSet::new(),
        tokens,
        runner_items: program
            .items
            .ids()
            .filter(|&i| {
                let path = program.item_path(i);
                let runner_calls = &config.analysis.runner_calls;
                runner_calls.iter().any(|p| under(&path, p))
            })
            .collect(),
    };
    let interface_macros = analysis.resolve_interface_macros(&mut diagnostics);
    let analysis = Analysis {
        interface_macros,
        ..analysis
    };
    let components = analysis.resolve_components(&mut diagnostics);
    let gates = analysis.resolve_gates(&mut diagnostics);
    let node_traits = analysis.resolve_node_traits(&mut diagnostics);
    let mut measured_files: BTreeSet<FileId> = BTreeSet::new();
    let mut tasks = Vec::new();
    let mut copies = Vec::new();
    let mut reaches: HashMap<(String, String), Reach> = HashMap::new();
    for task in &config.tasks {
        let mut implementations = Vec::new();
        let mut domain_usage: Vec<(String, BTreeSet<ItemId>)> = Vec::new();
        for implementation in &task.implementations {
            let approach = config
                .approach(implementation.approach.get_ref())
                .expect("validated by Config::parse");
            let (report, used_domain, code, reach) = analysis.implementation(
                task,
                implementation,
                approach,
                &components[&approach.id],
                &gates,
                &node_traits,
                &mut diagnostics,
                &mut measured_files,
            );
            domain_usage.push((implementation_label(implementation), used_domain));
            // A variant is its task's code changed on purpose (the change-cost measure
            // counts that); for reuse by copy it is one task with the task it varies.
            let family = task.variant_of.as_ref().map_or(&task.id, |of| of.get_ref());
            reaches.insert((task.id.clone(), approach.id.clone()), reach);
            copies.push(clones::Subject {
                approach: report.approach.clone(),
                task: family.clone(),
                files: code,
                glue_tokens: report.tokens.glue,
            });
            implementations.push(report);
        }
        analysis.domain_fairness(task, &domain_usage, &mut diagnostics);
        tasks.push(TaskReport {
            id: task.id.clone(),
            name: task.name.clone(),
            domain: normalize(&task.domain),
            orderings: ordering::orderings(&implementations),
            disagreements: ordering::disagreements(&implementations),
            implementations,
        });
    }
    let item_lines = |i: ItemId| analysis.item_lines(i);
    let context = change::Context {
        config,
        program: &program,
        tokens: &analysis.tokens,
        reaches: &reaches,
        item_lines: &item_lines,
    };
    let changes = config
        .changes
        .iter()
        .map(|c| change::measure(c, &context))
        .collect();
    let found = clones::clones(&copies);
    for (report, found) in tasks
        .iter_mut()
        .flat_map(|t: &mut TaskReport| &mut t.implementations)
        .zip(found)
    {
        report.clones = found;
    }
    for &file in &measured_files {
        let f = &program.files[file];
        for &line in &f.rustfmt_skips {
            diagnostics.push(
                Diagnostic::warning(
                    Kind::RustfmtSkip,
                    "measured code uses `#[rustfmt::skip]`, which the measurement forbids",
                )
                .at(&f.display, line, 1),
            );
        }
    }
    if config.analysis.rustfmt_check {
        // every measured file is measurable, so this starts a check only if the two rules
        // ever part
        formatting.start(measured_files.iter().map(|&f| check_paths(&program, f)));
        let measured: HashSet<&Path> = measured_files
            .iter()
            .map(|&f| program.files[f].display.as_path())
            .collect();
        diagnostics.extend(formatting.finish(|file| measured.contains(file)));
    }
    diagnostics::normalize(&mut diagnostics);
    Report {
        schema_version: SCHEMA_VERSION,
        config: config.file.clone(),
        tasks,
        changes,
        diagnostics,
    }
}

/// Loads the configured crates, each on a thread of its own, and starts the formatting
/// checks of each crate's measurable files as soon as it has loaded. The crates are
/// appended in the configuration's order, so the program is the one a single loader builds
/// loading them one after the other.
fn load_crates<'r>(
    config: &Config,
    registration: &'r HashSet<String>,
    measurable: &Measurable<'_>,
) -> (Loader<'r>, rustfmt::Checks) {
    let load = |name: &str, root: &Path| {
        let mut loader = Loader::new(&config.root, registration);
        loader.load_crate(name, &normalize(root));
        let mut checks = rustfmt::Checks::new("2024");
        if config.analysis.rustfmt_check {
            checks.start(measurable.files(&loader.program, 0));
        }
        (loader, checks)
    };
    std::thread::scope(|scope| {
        let workers: Vec<_> = config
            .crates
            .iter()
            .map(|(name, root)| {
                let worker = std::thread::Builder::new()
                    .name(format!("reuse-load-{name}"))
                    .stack_size(STACK_SIZE)
                    .spawn_scoped(scope, move || load(name, root));
                (name, root, worker)
            })
            .collect();
        let mut all = (
            Loader::new(&config.root, registration),
            rustfmt::Checks::new("2024"),
        );
        for (name, root, worker) in workers {
            let (loader, checks) = match worker {
                Ok(worker) => worker
                    .join()
                    .unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
                // no thread to be had: load it here
                Err(_) => load(name, root),
            };
            all.0.append(loader);
            all.1.append(checks);
        }
        all
    })
}

/// How messages name an implementation: its approach and its files.
fn implementation_label(implementation: &Implementation) -> String {
    let files: Vec<String> = implementation
        .files
        .iter()
        .map(|f| normalize(f).display().to_string())
        .collect();
    format!(
        "the {} implementation ({})",
        implementation.approach.get_ref(),
        files.join(", ")
    )
}

/// Removes `.` components and folds `..` lexically, so configured and discovered paths
/// compare equal.
pub fn normalize(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for component in path.components() {
        match component {
            PathComponent::CurDir => {}
            PathComponent::ParentDir => {
                if !out.pop() {
                    out.push("..");
                }
            }
            other => out.push(other.as_os_str()),
        }
    }
    out
}

/// A component's configured items, resolved.
#[derive(Debug, Default)]
struct ResolvedComponent {
    name: String,
    covers_items: HashSet<ItemId>,
    covers_modules: HashSet<ModId>,
    constructors: HashSet<ItemId>,
    constructor_methods: HashSet<String>,
    scope_methods: HashSet<String>,
    scope_elements: HashSet<String>,
    impl_traits: HashSet<ItemId>,
    compositions: HashMap<ItemId, u32>,
    xml_elements: HashSet<String>,
    registered_elements: HashSet<ItemId>,
    table1: bool,
}

/// An approach's resolved components and node builders.
type ResolvedApproach = (Vec<ResolvedComponent>, Builders);

/// One implementation under analysis: its task and approach, the category of every module,
/// and its own and its domain file's items.
#[derive(Clone)]
struct Subject<'s> {
    task: &'s Task,
    implementation: &'s Implementation,
    approach: &'s Approach,
    categories: Table<ModId, Category>,
    glue_items: Vec<ItemId>,
    domain_items: Vec<ItemId>,
    glue_impls: Vec<ImplId>,
    /// Its interface definitions (I): invocations of an interface macro in its files and
    /// the types of its files they name, directly or through other such types.
    interface_items: Vec<ItemId>,
    /// Items never entered (the listed items of every gate its trees do not open).
    gated: HashSet<ItemId>,
}

impl Subject<'_> {
    fn category(&self, program: &Program, item: ItemId) -> Category {
        self.categories[program.items[item].module]
    }
}

/// What an implementation's tree XML holds.
#[derive(Debug, Default)]
struct Trees {
    /// Code lines.
    lines: usize,
    /// Tokens: elements and attributes.
    tokens: usize,
    /// Elements per name.
    counts: BTreeMap<String, u32>,
    /// Every element, in document order.
    elements: Vec<TreeElement>,
    /// The string literals of the implementation's and its domain file's code: the node
    /// ids its code uses.
    literals: HashSet<String>,
}

/// One element of an implementation's tree XML.
#[derive(Debug)]
struct TreeElement {
    /// The node type name.
    name: String,
    /// The node type it instantiates, if a configured one.
    instantiates: Option<ItemId>,
    /// Whether it is a script element (`script_elements`).
    script: bool,
    /// Whether it has a condition attribute (`script_attributes`).
    condition: bool,
}

/// What the trees open once some node ids are left out (none for the measurement itself,
/// a component's for its marginal run).
#[derive(Debug, Default)]
struct Opened {
    /// Node types the elements instantiate.
    instantiated: Vec<ItemId>,
    /// The node ids the implementation uses: element names and its code's string literals.
    used_ids: HashSet<String>,
    /// Whether a tree has a script node: an element of `script_elements`, or its name as a
    /// string literal of the code.
    script_nodes: bool,
    /// Whether a node has a pre- or post-condition: an element with an attribute of
    /// `script_attributes`, or its name as a string literal of the code.
    condition_attributes: bool,
}

impl Opened {
    /// Whether the trees run a script at all: in a script node or a condition attribute.
    fn runs_script(&self) -> bool {
        self.script_nodes || self.condition_attributes
    }
}

impl Trees {
    /// What the trees and the code's literals open without the ids in `left_out`.
    fn opened(
        &self,
        options: &super::config::AnalysisOptions,
        left_out: &HashSet<String>,
    ) -> Opened {
        let mut out = Opened::default();
        for e in self.elements.iter().filter(|e| !left_out.contains(&e.name)) {
            out.used_ids.insert(e.name.clone());
            out.script_nodes |= e.script;
            out.condition_attributes |= e.condition;
            out.instantiated.extend(e.instantiates);
        }
        out.used_ids.extend(
            self.literals
                .iter()
                .filter(|l| !left_out.contains(*l))
                .cloned(),
        );
        // the code route: a script element or attribute named by a literal of the code
        let named = |names: &[String]| names.iter().any(|name| out.used_ids.contains(name));
        let (nodes, conditions) = (
            named(&options.script_elements),
            named(&options.script_attributes),
        );
        out.script_nodes |= nodes;
        out.condition_attributes |= conditions;
        out
    }
}

/// The configured gates, resolved: framework code that a tree reaches only when it runs
/// what the code serves, and that is never entered otherwise.
struct Gates {
    /// `script_engine`: opened by any script (a script node or a condition attribute).
    script_engine: Vec<ItemId>,
    /// `condition_wrapper`: opened by a condition attribute only.
    condition_wrapper: Vec<ItemId>,
}

impl Gates {
    /// Each gate's items and configured paths, with whether `trees` open it.
    fn with_paths<'g>(
        &'g self,
        config: &'g Config,
        trees: &Opened,
    ) -> [(&'g [ItemId], &'g [String], bool); 2] {
        let options = &config.analysis;
        [
            (
                &self.script_engine,
                &options.script_engine,
                trees.runs_script(),
            ),
            (
                &self.condition_wrapper,
                &options.condition_wrapper,
                trees.condition_attributes,
            ),
        ]
    }
}

/// What an implementation's registrations do.
#[derive(Debug, Default)]
struct Registered {
    /// Node types instantiated because their registered id is used.
    instantiated: Vec<ItemId>,
    /// The literal ids registered through each registration function.
    ids: HashMap<ItemId, BTreeSet<String>>,
}

/// Where a reachability run starts.
#[derive(Debug)]
struct Roots {
    /// Items reached whatever their category.
    items: Vec<ItemId>,
    /// Types instantiated (and reached) by tree XML and registrations.
    instantiated: Vec<ItemId>,
    /// The node ids the implementation uses.
    used_ids: HashSet<String>,
    /// The references and impl blocks left out (a marginal run's).
    removed: Removed,
}

/// The instances of one or more components in an implementation: the roots the marginal
/// rule removes. They are exactly what the reuse frequency counts.
#[derive(Debug, Default, Clone)]
struct Instances {
    /// The references that create an instance and the impl blocks that are one.
    removed: Removed,
    /// The node ids whose elements (and string literals) are instances.
    ids: HashSet<String>,
    /// How many instances.
    frequency: u32,
}

impl Instances {
    fn extend(&mut self, other: &Instances) {
        self.removed.extend(&other.removed);
        self.ids.extend(other.ids.iter().cloned());
        self.frequency += other.frequency;
    }
}

/// One reachability run at function granularity with everything it started from.
struct Measured<'s> {
    /// The implementation with the gates its trees leave closed.
    subject: Subject<'s>,
    /// Its roots.
    roots: Roots,
    /// What its registrations did.
    registered: Registered,
    /// What it reached.
    fine: Reached,
}

/// Which code measured code may enter: everything but other approaches' frameworks and
/// uncounted code, and no framework from the domain file.
fn measured_entry(from: Category, to: Category) -> bool {
    match to {
        Category::Glue | Category::Domain | Category::Skill | Category::Solver => true,
        Category::Framework => from != Category::Domain,
        Category::ForeignFramework | Category::Other => false,
    }
}

/// Whether a module path is `prefix` or inside it.
/// The category of a module outside an implementation's own and domain files, for an
/// approach whose framework crates are `frameworks` among all approaches' `all_frameworks`.
fn shared_category(
    modules: &Modules,
    module: &Module,
    file: &Path,
    frameworks: &HashSet<&str>,
    all_frameworks: &HashSet<&str>,
) -> Category {
    let path = module.path_string();
    let crate_name = module.path[0].as_str();
    if modules
        .exclude
        .iter()
        .any(|e| under(&path, e) || (e.ends_with(".rs") && normalize(Path::new(e)) == file))
    {
        Category::Other
    } else if modules.skills.iter().any(|s| under(&path, s)) {
        Category::Skill
    } else if modules.solvers.iter().any(|s| under(&path, s)) {
        Category::Solver
    } else if frameworks.contains(crate_name) {
        Category::Framework
    } else if all_frameworks.contains(crate_name) {
        Category::ForeignFramework
    } else {
        Category::Other
    }
}

/// The framework crates of every approach.
fn all_frameworks(config: &Config) -> HashSet<&str> {
    config
        .approaches
        .iter()
        .flat_map(|a| a.frameworks.iter().map(|f| f.get_ref().as_str()))
        .collect()
}

/// Which files may hold measured lines, known as soon as they load: an implementation's
/// own or domain file, or a file with a module that is framework, skill or solver code
/// under some approach. Every file an implementation's measurement marks is one of them.
struct Measurable<'c> {
    modules: &'c Modules,
    own: HashSet<PathBuf>,
    frameworks: HashSet<&'c str>,
}

impl<'c> Measurable<'c> {
    fn new(config: &'c Config) -> Self {
        let mut own = HashSet::new();
        for task in &config.tasks {
            own.extend(task.domain_files().iter().map(|f| normalize(f)));
            for implementation in &task.implementations {
                own.extend(implementation.files.iter().map(|f| normalize(f)));
            }
        }
        Measurable {
            modules: &config.modules,
            own,
            frameworks: all_frameworks(config),
        }
    }

    /// The measurable files of the modules from the `from`-th on, each once, with the
    /// paths the formatting check takes.
    fn files(&self, program: &Program, from: usize) -> Vec<(PathBuf, PathBuf)> {
        let mut seen = HashSet::new();
        program
            .modules
            .enumerate()
            .skip(from)
            .filter(|(_, m)| {
                let file = &program.files[m.file].display;
                self.own.contains(file)
                    || matches!(
                        shared_category(self.modules, m, file, &self.frameworks, &self.frameworks),
                        Category::Framework | Category::Skill | Category::Solver
                    )
            })
            .filter(|(_, m)| seen.insert(m.file))
            .map(|(_, m)| check_paths(program, m.file))
            .collect()
    }
}

/// A file as the formatting check takes it: the path rustfmt opens (canonical, as rustfmt
/// prints it) and the path to show.
fn check_paths(program: &Program, id: FileId) -> (PathBuf, PathBuf) {
    let file = &program.files[id];
    let path = file
        .path
        .canonicalize()
        .unwrap_or_else(|_| file.path.clone());
    (path, file.display.clone())
}

fn under(path: &str, prefix: &str) -> bool {
    path == prefix || path.starts_with(&format!("{prefix}::"))
}

struct Analysis<'a> {
    config: &'a Config,
    config_text: &'a str,
    program: &'a Program,
    resolver: &'a Resolver<'a>,
    resolution: &'a Resolution,
    implicit: &'a HashSet<String>,
    /// The configured interface macros, resolved.
    interface_macros: HashSet<ItemId>,
    /// The tokens of every configured implementation and domain file.
    tokens: HashMap<FileId, Vec<Token>>,
    /// The items under the configured `runner_calls`, found once for all implementations.
    runner_items: Vec<ItemId>,
}

impl Analysis<'_> {
    fn config_line(&self, needle: &str) -> usize {
        let quoted = format!("\"{needle}\"");
        self.config_text
            .find(&quoted)
            .map_or(0, |at| super::config::line_column(self.config_text, at).0)
    }

    fn missing(&self, what: &str, path: &str, diagnostics: &mut Vec<Diagnostic>) {
        diagnostics.push(
            Diagnostic::warning(
                Kind::MissingItem,
                format!("{what} `{path}` does not exist in the parsed crates"),
            )
            .at(&self.config.file, self.config_line(path), 0),
        );
    }

    fn item(&self, what: &str, path: &str, diagnostics: &mut Vec<Diagnostic>) -> Option<Def> {
        let found = self.resolver.resolve_absolute(path);
        if found.is_none() {
            self.missing(what, path, diagnostics);
        }
        found
    }

    /// Resolves every approach's components and XML node types, diagnosing missing items.
    fn resolve_components(
        &self,
        diagnostics: &mut Vec<Diagnostic>,
    ) -> HashMap<String, ResolvedApproach> {
        let mut out = HashMap::new();
        for approach in &self.config.approaches {
            let mut xml_nodes = HashMap::new();
            for (element, path) in &approach.xml_nodes {
                match self.item("XML node type", path, diagnostics) {
                    Some(Def::Item(t)) => {
                        xml_nodes.insert(element.clone(), t);
                    }
                    Some(_) => self.missing("XML node type (a type item)", path, diagnostics),
                    None => {}
                }
            }
            let mut components = Vec::new();
            for c in &approach.components {
                let mut r = ResolvedComponent {
                    name: c.name.clone(),
                    xml_elements: c.xml_elements.iter().cloned().collect(),
                    table1: c.table1,
                    ..Default::default()
                };
                for path in &c.registered_elements {
                    if let Some(Def::Item(f)) =
                        self.item("registration function", path, diagnostics)
                    {
                        r.registered_elements.insert(f);
                    }
                }
                for path in &c.items {
                    match self.item("component item", path, diagnostics) {
                        Some(Def::Item(i) | Def::Variant(i)) => {
                            r.covers_items.insert(i);
                        }
                        Some(Def::Module(m)) => {
                            r.covers_modules.insert(m);
                        }
                        _ => {}
                    }
                }
                for path in &c.constructors {
                    if let Some(Def::Item(i) | Def::Variant(i)) =
                        self.item("constructor", path, diagnostics)
                    {
                        r.constructors.insert(i);
                    }
                }
                for path in &c.constructor_methods {
                    if self.item("constructor method", path, diagnostics).is_some() {
                        let name = path.rsplit("::").next().unwrap_or(path);
                        r.constructor_methods.insert(name.to_string());
                    }
                }
                for path in &c.scope_methods {
                    if self.item("scope method", path, diagnostics).is_some() {
                        let name = path.rsplit("::").next().unwrap_or(path);
                        r.scope_methods.insert(name.to_string());
                    }
                }
                r.scope_elements = c.scope_elements.iter().cloned().collect();
                for path in &c.impl_traits {
                    match self.item("trait", path, diagnostics) {
                        Some(Def::Item(t)) if self.program.items[t].kind == ItemKind::Trait => {
                            r.impl_traits.insert(t);
                        }
                        Some(_) => self.missing("trait (a trait item)", path, diagnostics),
                        None => {}
                    }
                }
                for (path, &weight) in &c.compositions {
                    if let Some(Def::Item(f)) = self.item("composition function", path, diagnostics)
                    {
                        r.compositions.insert(f, weight);
                    }
                }
                components.push(r);
            }
            let mut builders = Builders {
                spec_nodes: xml_nodes,
                ..Builders::default()
            };
            for path in &approach.spec_constructors {
                if let Some(Def::Item(f)) = self.item("tree-spec constructor", path, diagnostics) {
                    builders.spec_constructors.insert(f);
                }
            }
            for (path, types) in &approach.instantiates {
                let Some(Def::Item(f)) = self.item("builder function", path, diagnostics) else {
                    continue;
                };
                for t in types {
                    if let Some(Def::Item(t)) = self.item("instantiated type", t, diagnostics) {
                        builders.instantiates.entry(f).or_default().push(t);
                    }
                }
            }
            for (path, types) in &approach.registrations {
                let Some(Def::Item(f)) = self.item("registration function", path, diagnostics)
                else {
                    continue;
                };
                let name = self.program.items[f].name.clone();
                builders.registration_names.insert(name, f);
                let entry = builders.registrations.entry(f).or_default();
                for t in types {
                    if let Some(Def::Item(t)) = self.item("registered node type", t, diagnostics) {
                        entry.push(t);
                    }
                }
            }
            out.insert(approach.id.clone(), (components, builders));
        }
        out
    }

    /// The items each gate opens to: the configured items, and every item of the
    /// configured modules.
    fn resolve_gates(&self, diagnostics: &mut Vec<Diagnostic>) -> Gates {
        let options = &self.config.analysis;
        Gates {
            script_engine: self.resolve_gate(
                "script engine item",
                &options.script_engine,
                diagnostics,
            ),
            condition_wrapper: self.resolve_gate(
                "condition wrapper item",
                &options.condition_wrapper,
                diagnostics,
            ),
        }
    }

    /// The items of one gate's configured paths (`what` names them in diagnostics).
    fn resolve_gate(
        &self,
        what: &str,
        paths: &[String],
        diagnostics: &mut Vec<Diagnostic>,
    ) -> Vec<ItemId> {
        let mut out = Vec::new();
        for path in paths {
            match self.item(what, path, diagnostics) {
                Some(Def::Item(i) | Def::Variant(i)) => out.push(i),
                Some(Def::Module(m)) => out.extend(
                    self.program
                        .items
                        .ids()
                        .filter(|&i| self.module_under(self.program.items[i].module, m)),
                ),
                _ => {}
            }
        }
        out
    }

    /// The configured node traits, resolved.
    fn resolve_node_traits(&self, diagnostics: &mut Vec<Diagnostic>) -> HashSet<ItemId> {
        let mut out = HashSet::new();
        for path in &self.config.analysis.node_traits {
            match self.item("node trait", path, diagnostics) {
                Some(Def::Item(t)) if self.program.items[t].kind == ItemKind::Trait => {
                    out.insert(t);
                }
                Some(_) => self.missing("node trait (a trait item)", path, diagnostics),
                None => {}
            }
        }
        out
    }

    /// The configured interface macros, resolved.
    fn resolve_interface_macros(&self, diagnostics: &mut Vec<Diagnostic>) -> HashSet<ItemId> {
        let mut out = HashSet::new();
        for path in &self.config.analysis.interface_macros {
            match self.item("interface macro", path, diagnostics) {
                Some(Def::Item(m)) if self.program.items[m].kind == ItemKind::Macro => {
                    out.insert(m);
                }
                Some(_) => self.missing("interface macro (a macro_rules! item)", path, diagnostics),
                None => {}
            }
        }
        out
    }

    /// Whether `module` is `ancestor` or inside it.
    fn module_under(&self, mut module: ModId, ancestor: ModId) -> bool {
        loop {
            if module == ancestor {
                return true;
            }
            match self.program.modules[module].parent {
                Some(p) => module = p,
                None => return false,
            }
        }
    }

    fn module_categories(
        &self,
        task: &Task,
        implementation: &Implementation,
        approach: &Approach,
    ) -> Table<ModId, Category> {
        let glue: HashSet<PathBuf> = implementation.files.iter().map(|f| normalize(f)).collect();
        let domain: HashSet<PathBuf> = task.domain_files().iter().map(|f| normalize(f)).collect();
        let frameworks: HashSet<&str> = approach
            .frameworks
            .iter()
            .map(|f| f.get_ref().as_str())
            .collect();
        let all_frameworks = all_frameworks(self.config);
        self.program
            .modules
            .iter()
            .map(|m| {
                let file = &self.program.files[m.file].display;
                if glue.contains(file) {
                    Category::Glue
                } else if domain.contains(file) {
                    Category::Domain
                } else {
                    shared_category(&self.config.modules, m, file, &frameworks, &all_frameworks)
                }
            })
            .collect()
    }

    fn item_lines(&self, item: ItemId) -> usize {
        let it = &self.program.items[item];
        if it.kind == ItemKind::TraitMember {
            return 0;
        }
        let file = &self.program.files[self.program.item_file(item)];
        file.lines.range(it.first_line, it.last_line)
    }

    fn shell_lines(&self, imp: ImplId) -> usize {
        let i = &self.program.impls[imp];
        let file = &self.program.files[self.program.modules[i.module].file];
        let methods: usize = i.methods.iter().map(|&m| self.item_lines(m)).sum();
        file.lines
            .range(i.first_line, i.last_line)
            .saturating_sub(methods)
    }

    fn category_lines(
        &self,
        reached: &Reached,
        categories: &Table<ModId, Category>,
        which: Category,
    ) -> usize {
        let items: usize = reached
            .items
            .iter()
            .filter(|&&i| categories[self.program.items[i].module] == which)
            .map(|&i| self.item_lines(i))
            .sum();
        let shells: usize = reached
            .shells
            .iter()
            .filter(|&&i| categories[self.program.impls[i].module] == which)
            .map(|&i| self.shell_lines(i))
            .sum();
        items + shells
    }

    /// Measures one implementation, step by step; returns its report, the domain items its
    /// own code uses, its code line by line for the clone detection and what the change
    /// costs need of it.
    #[allow(clippy::too_many_arguments)]
    fn implementation(
        &self,
        task: &Task,
        implementation: &Implementation,
        approach: &Approach,
        resolved: &ResolvedApproach,
        gates: &Gates,
        node_traits: &HashSet<ItemId>,
        diagnostics: &mut Vec<Diagnostic>,
        measured: &mut BTreeSet<FileId>,
    ) -> (
        ImplementationReport,
        BTreeSet<ItemId>,
        Vec<CodeLines>,
        Reach,
    ) {
        let (components, builders) = resolved;
        let base = self.subject(task, implementation, approach);
        let trees = self.read_trees(&base, builders, diagnostics);
        self.note_unnamed_registrations(&base, builders, diagnostics);
        let full = self.measure(&base, builders, gates, &trees, &Instances::default());
        let Measured {
            subject,
            roots,
            registered,
            fine,
        } = &full;
        let coarse = self.reach_measured(subject, builders, roots, Granularity::TypeClosure);
        let lines = self.lines(subject, fine, trees.lines);
        let (token_counts, code) = self.tokens(subject, trees.tokens);
        let type_closure = ClosureLines {
            framework: self.category_lines(&coarse, &subject.categories, Category::Framework),
            skills: self.category_lines(&coarse, &subject.categories, Category::Skill),
            solvers: self.category_lines(&coarse, &subject.categories, Category::Solver),
        };
        self.mark_measured(subject, fine, measured);
        self.diagnose_unresolved(fine, diagnostics);
        self.diagnose_opaque_macros(fine, diagnostics);
        self.diagnose_references(subject, diagnostics);
        let frakes_terry = self.frakes_terry(subject, fine);
        // Step 7: each component's instances, and its marginal lines: F less what the
        // implementation reaches without them
        let instances: Vec<Instances> = components
            .iter()
            .map(|c| self.instances(subject, c, builders, &trees, registered))
            .collect();
        // the marginal lines of a set of components (by index), each set measured once
        let cache: std::cell::RefCell<HashMap<Vec<usize>, usize>> = Default::default();
        let marginal = |set: Vec<usize>| -> usize {
            let mut without = Instances::default();
            for &k in &set {
                without.extend(&instances[k]);
            }
            if without.frequency == 0 {
                return 0;
            }
            if let Some(&known) = cache.borrow().get(&set) {
                return known;
            }
            let rest = self.measure(&base, builders, gates, &trees, &without);
            let rest =
                self.category_lines(&rest.fine, &rest.subject.categories, Category::Framework);
            let lines = lines.framework.saturating_sub(rest);
            cache.borrow_mut().insert(set, lines);
            lines
        };
        let component_reports: Vec<ComponentReport> = components
            .iter()
            .enumerate()
            .map(|(k, c)| ComponentReport {
                name: c.name.clone(),
                frequency: instances[k].frequency,
                lines: marginal(vec![k]),
                module_lines: self.component_lines(subject, fine, &[c]),
            })
            .collect();
        // a set's marginal lines: without the instances of every component of the set; its
        // module lines: of the components the implementation uses (creates an instance of)
        let set = |table1_only: bool| -> (usize, usize) {
            let used: Vec<usize> = (0..components.len())
                .filter(|&k| instances[k].frequency > 0 && (components[k].table1 || !table1_only))
                .collect();
            let own: Vec<&ResolvedComponent> = used.iter().map(|&k| &components[k]).collect();
            let module = self.component_lines(subject, fine, &own);
            (marginal(used), module)
        };
        let ((table1, table1_module), (all, all_module)) = (set(true), set(false));
        let component_lines = ComponentLines {
            table1,
            all,
            table1_module,
            all_module,
        };
        let xml_reader_lines = self.xml_reader_lines(subject, fine);
        let used_domain = self.domain_used_by_glue(subject, builders, roots);
        let reach = self.reach(subject, fine);
        let report = ImplementationReport {
            approach: approach.id.clone(),
            files: implementation.files.iter().map(|f| normalize(f)).collect(),
            trees: implementation.trees.iter().map(|f| normalize(f)).collect(),
            lines,
            tokens: token_counts,
            clones: Default::default(),
            type_closure,
            component_lines,
            xml_reader_lines,
            ratios: Ratios::new(lines, type_closure, component_lines, xml_reader_lines),
            new_code: NewCode {
                glue: lines.glue,
                glue_and_domain: lines.glue + lines.domain,
                glue_tokens: token_counts.glue,
                glue_and_domain_tokens: token_counts.glue + token_counts.domain,
            },
            frakes_terry,
            components: component_reports,
            node_types: self.node_types(subject, fine, node_traits),
            reached: self.reached_paths(subject, fine),
        };
        (report, used_domain, code, reach)
    }

    /// Step 9: what the change costs need of the implementation: its interface
    /// definitions' lines, the items it reaches per category, its domain items.
    fn reach(&self, subject: &Subject<'_>, fine: &Reached) -> Reach {
        let program = self.program;
        let reached = |which: Category| -> BTreeSet<ItemId> {
            fine.items
                .iter()
                .copied()
                .filter(|&i| subject.category(program, i) == which)
                .collect()
        };
        Reach {
            interface: subject
                .interface_items
                .iter()
                .map(|&i| {
                    let it = &program.items[i];
                    (program.item_file(i), it.first_line, it.last_line)
                })
                .collect(),
            framework: reached(Category::Framework),
            skills: reached(Category::Skill),
            solvers: reached(Category::Solver),
            domain: subject.domain_items.iter().copied().collect(),
        }
    }

    /// Steps 2b to 4: closes the gates the trees leave closed, follows the registrations
    /// and reaches from the implementation and its domain file at function granularity,
    /// all without the instances `without` (none for the measurement itself).
    fn measure<'s>(
        &self,
        base: &Subject<'s>,
        builders: &Builders,
        gates: &Gates,
        trees: &Trees,
        without: &Instances,
    ) -> Measured<'s> {
        let mut subject = base.clone();
        let opened = trees.opened(&self.config.analysis, &without.ids);
        let mut open_items: Vec<ItemId> = Vec::new();
        for (items, paths, open) in gates.with_paths(self.config, &opened) {
            if open {
                open_items.extend(items);
            } else {
                self.close_gate(&mut subject, items, paths);
            }
        }
        let registered = self.registrations(&subject, builders, &opened, &without.removed);
        let mut roots = Roots {
            items: subject
                .glue_items
                .iter()
                .chain(&subject.domain_items)
                .copied()
                .collect(),
            instantiated: opened.instantiated,
            used_ids: opened.used_ids,
            removed: without.removed.clone(),
        };
        roots.instantiated.extend(&registered.instantiated);
        roots.items.extend(self.runner_items.iter().copied());
        roots.items.extend(open_items);
        let fine = self.reach_measured(&subject, builders, &roots, Granularity::Function);
        Measured {
            subject,
            roots,
            registered,
            fine,
        }
    }

    /// Step 1: the category of every module for this implementation, and its own items.
    fn subject<'s>(
        &self,
        task: &'s Task,
        implementation: &'s Implementation,
        approach: &'s Approach,
    ) -> Subject<'s> {
        let program = self.program;
        let categories = self.module_categories(task, implementation, approach);
        let in_category = |which: Category| -> Vec<ItemId> {
            program
                .items
                .ids()
                .filter(|&i| categories[program.items[i].module] == which)
                .collect()
        };
        let glue_items = in_category(Category::Glue);
        let domain_items = in_category(Category::Domain);
        let glue_impls = program
            .impls
            .ids()
            .filter(|&i| categories[program.impls[i].module] == Category::Glue)
            .collect();
        let interface_items = self.interface_items(&glue_items);
        Subject {
            task,
            implementation,
            approach,
            categories,
            glue_items,
            domain_items,
            glue_impls,
            interface_items,
            gated: HashSet::new(),
        }
    }

    /// Step 1b: the interface definitions among the implementation's items: the
    /// invocations of an interface macro, and the types of the implementation they name,
    /// directly or through other such types' definitions.
    fn interface_items(&self, glue_items: &[ItemId]) -> Vec<ItemId> {
        let glue: HashSet<ItemId> = glue_items.iter().copied().collect();
        let names_interface_macro = |i: ItemId| {
            self.program.items[i].kind == ItemKind::MacroCall
                && self.resolution.items[i].iter().any(|r| {
                    r.kind == RefKind::Macro
                        && r.named.is_some_and(|m| self.interface_macros.contains(&m))
                })
        };
        let mut found: BTreeSet<ItemId> = glue_items
            .iter()
            .copied()
            .filter(|&i| names_interface_macro(i))
            .collect();
        let mut work: Vec<ItemId> = found.iter().copied().collect();
        while let Some(i) = work.pop() {
            for r in &self.resolution.items[i] {
                if let Some(t) = r.named
                    && glue.contains(&t)
                    && self.program.items[t].kind.is_type()
                    && found.insert(t)
                {
                    work.push(t);
                }
            }
        }
        found.into_iter().collect()
    }

    /// Step 2: the implementation's tree XML: its lines, element counts, the node types its
    /// elements instantiate, which are script elements or have condition attributes, and
    /// the string literals of the code; elements that name nothing known are diagnosed.
    fn read_trees(
        &self,
        subject: &Subject<'_>,
        builders: &Builders,
        diagnostics: &mut Vec<Diagnostic>,
    ) -> Trees {
        let program = self.program;
        let options = &self.config.analysis;
        let mut trees = Trees::default();
        for &i in subject.glue_items.iter().chain(&subject.domain_items) {
            trees
                .literals
                .extend(program.items[i].literals.iter().cloned());
        }
        let glue_type_names: HashSet<&str> = subject
            .glue_items
            .iter()
            .filter(|&&i| program.items[i].kind.is_type())
            .map(|&i| program.items[i].name.as_str())
            .collect();
        let registered_ids: HashSet<String> = self
            .registration_refs(subject, builders)
            .filter_map(|(_, _, r)| r.literal.clone())
            .collect();
        for tree in &subject.implementation.trees {
            let display = normalize(tree);
            let parsed = match xml::read(&self.config.root, &display) {
                Ok(parsed) => parsed,
                Err(d) => {
                    diagnostics.push(d);
                    continue;
                }
            };
            trees.lines += parsed.code_lines;
            for element in parsed.elements {
                trees.tokens += 1 + element.attributes.len();
                *trees.counts.entry(element.name.clone()).or_default() += 1;
                let mut kept = TreeElement {
                    script: options.script_elements.contains(&element.name),
                    condition: element
                        .attributes
                        .iter()
                        .any(|a| options.script_attributes.contains(a)),
                    instantiates: None,
                    name: element.name,
                };
                if !subject.approach.xml_ignore.contains(&kept.name) {
                    if let Some(&t) = builders.spec_nodes.get(&kept.name) {
                        kept.instantiates = Some(t);
                    } else if !glue_type_names.contains(kept.name.as_str())
                        && !registered_ids.contains(&kept.name)
                    {
                        diagnostics.push(
                            Diagnostic::warning(
                                Kind::UnknownXmlElement,
                                format!(
                                    "element `{}` names neither a configured node type of `{}`, a type of the implementation nor an id it registers",
                                    kept.name, subject.approach.id
                                ),
                            )
                            .at(&display, element.line, element.column),
                        );
                    }
                }
                trees.elements.push(kept);
            }
        }
        trees
    }

    /// Step 2b, for each gate the implementation's trees do not open (the script engine
    /// when they run no script, the condition wrapper when no node has a condition
    /// attribute): the gate's modules and items are not entered at all, so framework code
    /// that would run them (the tree builder, which wraps every node whose attributes call
    /// for it) does not bring them into F.
    fn close_gate(&self, subject: &mut Subject<'_>, items: &[ItemId], paths: &[String]) {
        subject.gated.extend(items);
        for (m, module) in self.program.modules.enumerate() {
            let path = module.path_string();
            if paths.iter().any(|e| under(&path, e)) {
                subject.categories[m] = Category::Other;
            }
        }
    }

    /// The references of the implementation and its domain file that call a registration
    /// function, with the item that holds each and the function.
    fn registration_refs<'r>(
        &'r self,
        subject: &'r Subject<'_>,
        builders: &'r Builders,
    ) -> impl Iterator<Item = (ItemId, ItemId, &'r Ref)> + 'r {
        subject
            .glue_items
            .iter()
            .chain(&subject.domain_items)
            .flat_map(|&i| self.resolution.items[i].iter().map(move |r| (i, r)))
            .filter_map(|(i, r)| builders.registration(r).map(|f| (i, f, r)))
    }

    /// Step 3: the node types behind the implementation's registrations, instantiated
    /// where it uses the registered id (or at once for an id that is no literal), and the
    /// ids each registration function registered; the references `removed` leaves out do
    /// not register.
    fn registrations(
        &self,
        subject: &Subject<'_>,
        builders: &Builders,
        opened: &Opened,
        removed: &Removed,
    ) -> Registered {
        let mut out = Registered::default();
        for &i in subject.glue_items.iter().chain(&subject.domain_items) {
            for (at, r) in self.resolution.items[i].iter().enumerate() {
                let Some(f) = builders.registration(r) else {
                    continue;
                };
                if removed.item_refs.contains(&(i, at)) {
                    continue;
                }
                let types = builders.registrations.get(&f).into_iter().flatten();
                match &r.literal {
                    Some(id) => {
                        out.ids.entry(f).or_default().insert(id.clone());
                        if opened.used_ids.contains(id) {
                            out.instantiated.extend(types);
                        }
                    }
                    None => out.instantiated.extend(types),
                }
            }
        }
        out
    }

    /// The registrations under an id that is no string literal, whose node types count
    /// whether or not a tree uses them.
    fn note_unnamed_registrations(
        &self,
        subject: &Subject<'_>,
        builders: &Builders,
        diagnostics: &mut Vec<Diagnostic>,
    ) {
        for (i, f, r) in self.registration_refs(subject, builders) {
            if r.literal.is_some() {
                continue;
            }
            let file = &self.program.files[self.program.item_file(i)].display;
            diagnostics.push(
                Diagnostic::note(
                    Kind::UnnamedRegistration,
                    format!(
                        "`{}` registers a node under an id that is no string literal: its node type counts here, whether or not a tree uses it",
                        self.program.item_path(f)
                    ),
                )
                .at(file, r.line, r.column),
            );
        }
    }

    fn run<'r>(
        &'r self,
        subject: &'r Subject<'_>,
        builders: &'r Builders,
        allow: &'r dyn Fn(Category, Category) -> bool,
        granularity: Granularity,
        used_ids: &'r HashSet<String>,
        removed: &'r Removed,
    ) -> Run<'r> {
        Run {
            resolver: self.resolver,
            resolution: self.resolution,
            module_category: &subject.categories,
            allow,
            granularity,
            implicit: self.implicit,
            builders,
            used_ids,
            gated: &subject.gated,
            removed,
        }
    }

    /// Step 4: what the implementation and its domain file reach (F, T, L), at function
    /// granularity or under the coarse type closure (the sensitivity figures).
    fn reach_measured(
        &self,
        subject: &Subject<'_>,
        builders: &Builders,
        roots: &Roots,
        granularity: Granularity,
    ) -> Reached {
        self.run(
            subject,
            builders,
            &measured_entry,
            granularity,
            &roots.used_ids,
            &roots.removed,
        )
        .run_with(roots.items.iter().copied(), &roots.instantiated)
    }

    /// Step 4b: the domain items the implementation's own code uses (for the fairness flag).
    fn domain_used_by_glue(
        &self,
        subject: &Subject<'_>,
        builders: &Builders,
        roots: &Roots,
    ) -> BTreeSet<ItemId> {
        let domain_only =
            |_: Category, to: Category| matches!(to, Category::Domain | Category::Glue);
        let usage = self
            .run(
                subject,
                builders,
                &domain_only,
                Granularity::Function,
                &roots.used_ids,
                &Removed::default(),
            )
            .run_with(subject.glue_items.iter().copied(), &[]);
        usage
            .items
            .into_iter()
            .filter(|&i| subject.category(self.program, i) == Category::Domain)
            .collect()
    }

    /// Step 5: code lines per category.
    fn lines(&self, subject: &Subject<'_>, fine: &Reached, tree_lines: usize) -> Lines {
        let program = self.program;
        let interface: usize = subject
            .interface_items
            .iter()
            .map(|&i| self.item_lines(i))
            .sum();
        let file_lines = |files: &[PathBuf]| -> usize {
            files
                .iter()
                .filter_map(|f| program.file_by_display(&normalize(f)))
                .map(|f| program.files[f].non_test_code())
                .sum()
        };
        let categories = &subject.categories;
        Lines {
            framework: self.category_lines(fine, categories, Category::Framework),
            glue: (file_lines(&subject.implementation.files) + tree_lines)
                .saturating_sub(interface),
            domain: file_lines(&subject.task.domain_files()),
            skills: self.category_lines(fine, categories, Category::Skill),
            solvers: self.category_lines(fine, categories, Category::Solver),
            interface,
        }
    }

    /// Step 5b: G, D and I in tokens (comments and test code left out), and the tokens of
    /// G's Rust code line by line, normalized, for the clone detection.
    fn tokens(&self, subject: &Subject<'_>, tree_tokens: usize) -> (TokenCounts, Vec<CodeLines>) {
        let program = self.program;
        let mut counts = TokenCounts {
            glue: tree_tokens,
            ..TokenCounts::default()
        };
        let interface_ranges: Vec<(FileId, usize, usize)> = subject
            .interface_items
            .iter()
            .map(|&i| {
                let it = &program.items[i];
                (program.item_file(i), it.first_line, it.last_line)
            })
            .collect();
        let mut code = Vec::new();
        for f in &subject.implementation.files {
            let Some(file) = program.file_by_display(&normalize(f)) else {
                continue;
            };
            let Some(tokens) = self.tokens.get(&file) else {
                continue;
            };
            let mut lines = CodeLines::default();
            for t in tokens::outside(tokens, &program.files[file].test_ranges) {
                let interface = interface_ranges
                    .iter()
                    .any(|&(at, first, last)| at == file && (first..=last).contains(&t.line));
                if interface {
                    counts.interface += 1;
                    continue;
                }
                counts.glue += 1;
                match lines.lines.last_mut() {
                    Some((line, normalized)) if *line == t.line => {
                        normalized.push(t.normalized.clone())
                    }
                    _ => lines.lines.push((t.line, vec![t.normalized.clone()])),
                }
            }
            code.push(lines);
        }
        for f in &subject.task.domain_files() {
            if let Some(file) = program.file_by_display(&normalize(f))
                && let Some(tokens) = self.tokens.get(&file)
            {
                counts.domain += tokens::outside(tokens, &program.files[file].test_ranges).count();
            }
        }
        (counts, code)
    }

    /// The files that hold measured lines (for the formatting checks).
    fn mark_measured(
        &self,
        subject: &Subject<'_>,
        fine: &Reached,
        measured: &mut BTreeSet<FileId>,
    ) {
        let program = self.program;
        let domain = subject.task.domain_files();
        let own = subject.implementation.files.iter().chain(&domain);
        for f in own {
            if let Some(id) = program.file_by_display(&normalize(f)) {
                measured.insert(id);
            }
        }
        for &i in &fine.items {
            if matches!(
                subject.category(program, i),
                Category::Framework | Category::Skill | Category::Solver
            ) {
                measured.insert(program.item_file(i));
            }
        }
    }

    /// Unresolved names in reached code (token-scanned macro bodies excepted).
    fn diagnose_unresolved(&self, fine: &Reached, diagnostics: &mut Vec<Diagnostic>) {
        let program = self.program;
        let mut report = |file: FileId, refs: &[Ref]| {
            let file = &program.files[file].display;
            for r in refs {
                if let Some(inside) = r.unresolved
                    && !r.scanned
                    && worth_reporting(inside, &r.path)
                {
                    diagnostics.push(
                        Diagnostic::warning(
                            Kind::UnresolvedName,
                            format!("cannot resolve `{}`", r.path.join("::")),
                        )
                        .at(file, r.line, r.column),
                    );
                }
            }
        };
        for &i in &fine.items {
            report(program.item_file(i), &self.resolution.items[i]);
        }
        for &imp in &fine.shells {
            let file = program.modules[program.impls[imp].module].file;
            report(file, &self.resolution.shells[imp]);
        }
    }

    /// Macros in reached code whose bodies are read by token scan only.
    fn diagnose_opaque_macros(&self, fine: &Reached, diagnostics: &mut Vec<Diagnostic>) {
        let program = self.program;
        let opaque_items = fine.items.iter().map(|&i| {
            let file = program.item_file(i);
            (file, &program.items[i].opaque)
        });
        let opaque_shells = fine.shells.iter().map(|&i| {
            let file = program.modules[program.impls[i].module].file;
            (file, &program.impls[i].opaque)
        });
        for (file, opaque) in opaque_items.chain(opaque_shells) {
            for m in opaque {
                diagnostics.push(
                    Diagnostic::note(
                        Kind::OpaqueMacro,
                        format!(
                            "the body of macro `{}!` does not parse as expressions; only the paths in its tokens are counted",
                            m.name
                        ),
                    )
                    .at(&program.files[file].display, m.line, m.column),
                );
            }
        }
    }

    /// The fairness flags of the references of the implementation and its domain file:
    /// framework code named from the domain file, another approach's framework named from
    /// the implementation, task code outside the implementation's own files, its domain
    /// file and the runner's interface.
    fn diagnose_references(&self, subject: &Subject<'_>, diagnostics: &mut Vec<Diagnostic>) {
        let program = self.program;
        let domain = subject.task.domain_files();
        let allowed_task_files: HashSet<PathBuf> = subject
            .implementation
            .files
            .iter()
            .chain(&domain)
            .chain(&self.config.analysis.task_interface)
            .map(|f| normalize(f))
            .collect();
        let task_crate = self.config.analysis.task_crate.as_deref();
        let items = subject
            .glue_items
            .iter()
            .chain(&subject.domain_items)
            .map(|&i| {
                (
                    program.item_file(i),
                    subject.category(program, i),
                    &self.resolution.items[i],
                )
            });
        let shells = subject.glue_impls.iter().map(|&imp| {
            let module = program.impls[imp].module;
            (
                program.modules[module].file,
                Category::Glue,
                &self.resolution.shells[imp],
            )
        });
        for (file, from, refs) in items.chain(shells) {
            let file = &program.files[file].display;
            for r in refs {
                let Some(named) = r.named else { continue };
                let to = subject.category(program, named);
                let path = program.item_path(named);
                let target_file = &program.files[program.item_file(named)].display;
                let (kind, message) = match (from, to) {
                    (Category::Domain, Category::Framework | Category::ForeignFramework) => (
                        Kind::FrameworkInDomain,
                        format!("the domain file references framework item `{path}`"),
                    ),
                    (Category::Glue, Category::ForeignFramework) => (
                        Kind::ForeignFramework,
                        format!(
                            "implementation under `{}` references `{path}`, which belongs to another approach's framework",
                            subject.approach.id
                        ),
                    ),
                    _ if task_crate == Some(program.crate_of(program.items[named].module))
                        && !allowed_task_files.contains(target_file) =>
                    {
                        (
                            Kind::OutsideTaskCode,
                            format!(
                                "references `{path}` of {}, task code outside the implementation's own files, its domain file and the runner's interface",
                                target_file.display()
                            ),
                        )
                    }
                    _ => continue,
                };
                diagnostics.push(Diagnostic::warning(kind, message).at(file, r.line, r.column));
            }
        }
    }

    /// Step 6: the Frakes-Terry measures.
    fn frakes_terry(&self, subject: &Subject<'_>, fine: &Reached) -> FrakesTerry {
        let program = self.program;
        let category = |i: ItemId| subject.category(program, i);
        let countable = |i: &ItemId| program.items[*i].kind != ItemKind::TraitMember;
        let framework_items = fine
            .items
            .iter()
            .filter(|&&i| category(i) == Category::Framework && countable(&i))
            .count();
        let own_items = subject.glue_items.iter().filter(|i| countable(i)).count();
        let mut methods_by_name: HashMap<&str, Vec<ItemId>> = HashMap::new();
        for &i in &fine.items {
            if program.items[i].kind == ItemKind::Method {
                methods_by_name
                    .entry(program.items[i].name.as_str())
                    .or_default()
                    .push(i);
            }
        }
        let mut framework_references = 0;
        let mut references = 0;
        for r in self.glue_refs(subject) {
            let target_category = match (&r.method, r.named) {
                (Some(name), _) => {
                    let cats: HashSet<Category> = methods_by_name
                        .get(name.as_str())
                        .into_iter()
                        .flatten()
                        .map(|&m| category(m))
                        .collect();
                    if cats.contains(&Category::Glue) {
                        Some(Category::Glue)
                    } else if cats.contains(&Category::Framework) {
                        Some(Category::Framework)
                    } else {
                        cats.into_iter().next()
                    }
                }
                (None, Some(named)) => Some(category(named)),
                (None, None) => None,
            };
            if let Some(c) = target_category {
                references += 1;
                if c == Category::Framework {
                    framework_references += 1;
                }
            }
        }
        FrakesTerry {
            reuse_level: ratio(framework_items, framework_items + own_items),
            reference_share: ratio(framework_references, references),
            framework_items,
            own_items,
            framework_references,
            references,
        }
    }

    /// The references of the implementation's own items and impl headers.
    fn glue_refs<'r>(
        &'r self,
        subject: &'r Subject<'_>,
    ) -> impl Iterator<Item = &'r Ref> + Clone + 'r {
        subject
            .glue_items
            .iter()
            .flat_map(|&i| &self.resolution.items[i])
            .chain(
                subject
                    .glue_impls
                    .iter()
                    .flat_map(|&i| &self.resolution.shells[i]),
            )
    }

    /// Step 7a: the instances of a component the implementation creates (their count is
    /// its reuse frequency): the references that construct one, call one of its
    /// constructor methods or compositions, or build one of its nodes in code; the impl
    /// blocks of its traits; its tree XML elements, including those named by an id one of
    /// its registration functions registered; and the scopes it uses (one for all the
    /// calls of its scope methods, one per scope element).
    fn instances(
        &self,
        subject: &Subject<'_>,
        c: &ResolvedComponent,
        builders: &Builders,
        trees: &Trees,
        registered: &Registered,
    ) -> Instances {
        let mut out = Instances::default();
        let registered_names: HashSet<&String> = c
            .registered_elements
            .iter()
            .flat_map(|f| registered.ids.get(f).into_iter().flatten())
            .collect();
        // Whether the implementation uses its tree's scope (see `scope_methods`).
        let mut uses_scope = false;
        let mut scope_call = |r: &Ref| {
            let call = r
                .method
                .as_ref()
                .is_some_and(|m| c.scope_methods.contains(m));
            uses_scope |= call;
            call
        };
        for &i in &subject.glue_items {
            for (at, r) in self.resolution.items[i].iter().enumerate() {
                let n = self.instance_weight(c, builders, &registered_names, r);
                if n > 0 || scope_call(r) {
                    out.removed.item_refs.insert((i, at));
                    out.frequency += n;
                }
            }
        }
        for &imp in &subject.glue_impls {
            for (at, r) in self.resolution.shells[imp].iter().enumerate() {
                let n = self.instance_weight(c, builders, &registered_names, r);
                if n > 0 || scope_call(r) {
                    out.removed.shell_refs.insert((imp, at));
                    out.frequency += n;
                }
            }
            if let Some(Some(t)) = self.resolver.impl_trait[imp]
                && c.impl_traits.contains(&t)
            {
                out.removed.impls.insert(imp);
                out.frequency += 1;
            }
        }
        out.frequency += u32::from(uses_scope);
        for (element, &count) in &trees.counts {
            if c.xml_elements.contains(element)
                || registered_names.contains(element)
                || c.scope_elements.contains(element)
            {
                out.frequency += count;
            }
        }
        out.ids = c
            .xml_elements
            .iter()
            .chain(registered_names.iter().copied())
            .cloned()
            .collect();
        out
    }

    /// How many instances of `c` one reference of the implementation creates.
    fn instance_weight(
        &self,
        c: &ResolvedComponent,
        builders: &Builders,
        registered_names: &HashSet<&String>,
        r: &Ref,
    ) -> u32 {
        if let Some(name) = &r.method {
            return u32::from(c.constructor_methods.contains(name));
        }
        let Some(named) = r.named else { return 0 };
        let mut n = 0;
        let creates = matches!(r.kind, RefKind::Call | RefKind::Construct)
            || r.targets.iter().any(|t| matches!(t, Target::Construct(_)));
        if creates && c.constructors.contains(&named) {
            n += 1;
        }
        if r.kind == RefKind::Call
            && let Some(weight) = c.compositions.get(&named)
        {
            n += weight;
        }
        if builders.spec_node(r).is_some()
            && r.literal
                .as_ref()
                .is_some_and(|l| c.xml_elements.contains(l))
        {
            n += 1;
        }
        // a node built in code by the id a registration gave it, as in tree XML
        if r.kind == RefKind::Call
            && builders.spec_constructors.contains(&named)
            && r.literal
                .as_ref()
                .is_some_and(|l| registered_names.contains(l))
        {
            n += 1;
        }
        n
    }

    /// Step 7b: the reached framework lines of the items these components cover (each
    /// line once, however many of them cover it).
    fn component_lines(
        &self,
        subject: &Subject<'_>,
        fine: &Reached,
        components: &[&ResolvedComponent],
    ) -> usize {
        let program = self.program;
        let framework = |module: ModId| subject.categories[module] == Category::Framework;
        let covered = |i: ItemId| {
            let it = &program.items[i];
            components.iter().any(|c| {
                c.covers_items.contains(&i)
                    || it.trait_of.is_some_and(|t| c.covers_items.contains(&t))
                    || it.impl_of.is_some_and(|imp| self.impl_covered(c, imp))
                    || self.module_covered(c, it.module)
            })
        };
        let items: usize = fine
            .items
            .iter()
            .filter(|&&i| framework(program.items[i].module) && covered(i))
            .map(|&i| self.item_lines(i))
            .sum();
        let shells: usize = fine
            .shells
            .iter()
            .filter(|&&imp| {
                let module = program.impls[imp].module;
                framework(module)
                    && components
                        .iter()
                        .any(|c| self.impl_covered(c, imp) || self.module_covered(c, module))
            })
            .map(|&imp| self.shell_lines(imp))
            .sum();
        items + shells
    }

    /// Step 7c: the part of F in the XML reader's modules.
    fn xml_reader_lines(&self, subject: &Subject<'_>, fine: &Reached) -> usize {
        let program = self.program;
        let reader = &self.config.analysis.xml_reader;
        let in_reader = |module: ModId| {
            subject.categories[module] == Category::Framework
                && reader
                    .iter()
                    .any(|r| under(&program.modules[module].path_string(), r))
        };
        let items: usize = fine
            .items
            .iter()
            .filter(|&&i| in_reader(program.items[i].module))
            .map(|&i| self.item_lines(i))
            .sum();
        let shells: usize = fine
            .shells
            .iter()
            .filter(|&&imp| in_reader(program.impls[imp].module))
            .map(|&imp| self.shell_lines(imp))
            .sum();
        items + shells
    }

    /// Step 7d: the framework node types instantiated: the instantiated framework types
    /// with an impl of a node trait.
    fn node_types(
        &self,
        subject: &Subject<'_>,
        fine: &Reached,
        node_traits: &HashSet<ItemId>,
    ) -> Vec<String> {
        let program = self.program;
        let mut out: BTreeSet<String> = BTreeSet::new();
        for imp in program.impls.ids() {
            let (Some(Some(t)), Some(ty)) =
                (self.resolver.impl_trait[imp], self.resolver.impl_self[imp])
            else {
                continue;
            };
            if node_traits.contains(&t)
                && fine.instantiated.contains(&ty)
                && subject.category(program, ty) == Category::Framework
            {
                out.insert(program.item_path(ty));
            }
        }
        out.into_iter().collect()
    }

    /// Step 8: the full paths of the reached items per category.
    fn reached_paths(&self, subject: &Subject<'_>, fine: &Reached) -> ReachedItems {
        let program = self.program;
        let paths = |which: Category| -> Vec<String> {
            let mut v: Vec<String> = fine
                .items
                .iter()
                .filter(|&&i| {
                    subject.category(program, i) == which
                        && program.items[i].kind != ItemKind::TraitMember
                })
                .map(|&i| program.item_path(i))
                .collect();
            v.sort();
            v
        };
        ReachedItems {
            framework: paths(Category::Framework),
            skills: paths(Category::Skill),
            solvers: paths(Category::Solver),
        }
    }

    fn impl_covered(&self, c: &ResolvedComponent, imp: ImplId) -> bool {
        self.resolver.impl_self[imp].is_some_and(|t| c.covers_items.contains(&t))
    }

    fn module_covered(&self, c: &ResolvedComponent, module: ModId) -> bool {
        c.covers_modules
            .iter()
            .any(|&m| self.module_under(module, m))
    }

    /// Flags the domain items that not every implementation of the task uses.
    fn domain_fairness(
        &self,
        task: &Task,
        usage: &[(String, BTreeSet<ItemId>)],
        diagnostics: &mut Vec<Diagnostic>,
    ) {
        let Some(domain) = self.program.file_by_display(&normalize(&task.domain)) else {
            return;
        };
        if usage.is_empty() {
            return;
        }
        let display = &self.program.files[domain].display;
        for (id, item) in self.program.items.enumerate() {
            if self.program.item_file(id) != domain || item.kind == ItemKind::TraitMember {
                continue;
            }
            let missing: BTreeMap<&str, ()> = usage
                .iter()
                .filter(|(_, used)| !used.contains(&id))
                .map(|(a, _)| (a.as_str(), ()))
                .collect();
            if !missing.is_empty() {
                let names: Vec<&str> = missing.keys().copied().collect();
                diagnostics.push(
                    Diagnostic::warning(
                        Kind::DomainItemNotShared,
                        format!(
                            "domain item `{}` of task `{}` is not used by {}",
                            self.program.item_path(id),
                            task.id,
                            names.join("; ")
                        ),
                    )
                    .at(display, item.first_line, 1),
                );
            }
        }
    }
}

/// Whether an unresolved path deserves a diagnostic: always when it led into an analyzed
/// crate; otherwise only for type-like names (a lowercase single name is a local variable,
/// a lowercase first segment an external crate).
fn worth_reporting(inside: bool, path: &[String]) -> bool {
    if inside {
        return true;
    }
    let first = path.first().map(String::as_str).unwrap_or("");
    first != "Self" && first.chars().next().is_some_and(char::is_uppercase)
}

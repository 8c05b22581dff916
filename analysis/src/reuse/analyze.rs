//! The analysis itself: loads the configured crates, classifies every module for each
//! implementation (G, D, F, T, L or not counted), runs the reachability twice (function
//! granularity and type closure), counts lines, component instances and references, and
//! raises the diagnostics and fairness flags.

use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};
use std::path::{Component as PathComponent, Path, PathBuf};

use super::config::{Approach, Config, Implementation, Task};
use super::diagnostics::{self, Diagnostic, Kind};
use super::model::{Def, FileId, ItemId, ItemKind, ModId, Program, RefKind};
use super::parse::Loader;
use super::reach::{Builders, Category, Reached, Resolution, Run, Target};
use super::report::{
    ClosureLines, ComponentReport, FrakesTerry, ImplementationReport, Lines, NewCode, Ratios,
    ReachedItems, Report, SCHEMA_VERSION, TaskReport, ratio,
};
use super::resolve::Resolver;
use super::rustfmt;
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
    let mut loader = Loader::new(&config.root, &registration);
    for (name, root) in &config.crates {
        loader.load_crate(name, &normalize(root));
    }
    let mut diagnostics = Vec::new();
    // Make sure every configured file is in the program.
    let mut wanted: Vec<PathBuf> = Vec::new();
    for task in &config.tasks {
        wanted.push(normalize(&task.domain));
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
    diagnostics.append(&mut loader.diagnostics);
    let program = loader.program;
    let resolver = Resolver::new(&program);
    let resolution = Resolution::new(&resolver);
    let config_text = std::fs::read_to_string(&config.file).unwrap_or_default();
    let analysis = Analysis {
        config,
        config_text: &config_text,
        program: &program,
        resolver: &resolver,
        resolution: &resolution,
        implicit: &implicit,
    };
    let components = analysis.resolve_components(&mut diagnostics);
    let mut measured_files: BTreeSet<FileId> = BTreeSet::new();
    let mut tasks = Vec::new();
    for task in &config.tasks {
        let mut implementations = Vec::new();
        let mut domain_usage: Vec<(String, BTreeSet<ItemId>)> = Vec::new();
        for implementation in &task.implementations {
            let approach = config
                .approach(implementation.approach.get_ref())
                .expect("validated by Config::parse");
            let (report, used_domain) = analysis.implementation(
                task,
                implementation,
                approach,
                &components[&approach.id],
                &mut diagnostics,
                &mut measured_files,
            );
            domain_usage.push((implementation_label(implementation), used_domain));
            implementations.push(report);
        }
        analysis.domain_fairness(task, &domain_usage, &mut diagnostics);
        tasks.push(TaskReport {
            id: task.id.clone(),
            name: task.name.clone(),
            domain: normalize(&task.domain),
            implementations,
        });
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
        let files: Vec<(PathBuf, PathBuf)> = measured_files
            .iter()
            .map(|&f| {
                let file = &program.files[f];
                let path = file
                    .path
                    .canonicalize()
                    .unwrap_or_else(|_| file.path.clone());
                (path, file.display.clone())
            })
            .collect();
        diagnostics.extend(rustfmt::check(&files, "2024"));
    }
    diagnostics::normalize(&mut diagnostics);
    Report {
        schema_version: SCHEMA_VERSION,
        config: config.file.clone(),
        tasks,
        diagnostics,
    }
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
    impl_traits: HashSet<ItemId>,
    compositions: HashMap<ItemId, u32>,
    xml_elements: HashSet<String>,
}

struct Analysis<'a> {
    config: &'a Config,
    config_text: &'a str,
    program: &'a Program,
    resolver: &'a Resolver<'a>,
    resolution: &'a Resolution,
    implicit: &'a HashSet<String>,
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
    ) -> HashMap<String, (Vec<ResolvedComponent>, Builders)> {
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
                    ..Default::default()
                };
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
            out.insert(approach.id.clone(), (components, builders));
        }
        out
    }

    fn module_categories(
        &self,
        task: &Task,
        implementation: &Implementation,
        approach: &Approach,
    ) -> Vec<Category> {
        let glue: HashSet<PathBuf> = implementation.files.iter().map(|f| normalize(f)).collect();
        let domain = normalize(&task.domain);
        let frameworks: HashSet<&str> = approach
            .frameworks
            .iter()
            .map(|f| f.get_ref().as_str())
            .collect();
        let all_frameworks: HashSet<&str> = self
            .config
            .approaches
            .iter()
            .flat_map(|a| a.frameworks.iter().map(|f| f.get_ref().as_str()))
            .collect();
        let modules = &self.config.modules;
        let under =
            |path: &str, prefix: &str| path == prefix || path.starts_with(&format!("{prefix}::"));
        self.program
            .modules
            .iter()
            .map(|m| {
                let file = &self.program.files[m.file].display;
                let path = m.path_string();
                let crate_name = m.path[0].as_str();
                if glue.contains(file) {
                    Category::Glue
                } else if *file == domain {
                    Category::Domain
                } else if modules.exclude.iter().any(|e| {
                    under(&path, e) || (e.ends_with(".rs") && normalize(Path::new(e)) == *file)
                }) {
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

    fn shell_lines(&self, imp: usize) -> usize {
        let i = &self.program.impls[imp];
        let file = &self.program.files[self.program.modules[i.module].file];
        let methods: usize = i.methods.iter().map(|&m| self.item_lines(m)).sum();
        file.lines
            .range(i.first_line, i.last_line)
            .saturating_sub(methods)
    }

    fn category_lines(&self, reached: &Reached, categories: &[Category], which: Category) -> usize {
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

    #[allow(clippy::too_many_lines)]
    fn implementation(
        &self,
        task: &Task,
        implementation: &Implementation,
        approach: &Approach,
        components: &(Vec<ResolvedComponent>, Builders),
        diagnostics: &mut Vec<Diagnostic>,
        measured: &mut BTreeSet<FileId>,
    ) -> (ImplementationReport, BTreeSet<ItemId>) {
        let program = self.program;
        let categories = self.module_categories(task, implementation, approach);
        let category = |item: ItemId| categories[program.items[item].module];
        let glue_items: Vec<ItemId> = (0..program.items.len())
            .filter(|&i| category(i) == Category::Glue)
            .collect();
        let domain_items: Vec<ItemId> = (0..program.items.len())
            .filter(|&i| category(i) == Category::Domain)
            .collect();
        let glue_impls: Vec<usize> = (0..program.impls.len())
            .filter(|&i| categories[program.impls[i].module] == Category::Glue)
            .collect();

        // Tree XML: lines, element instances, instantiated node types.
        let (component_list, builders) = components;
        let mut xml_lines = 0;
        let mut xml_counts: HashMap<String, u32> = HashMap::new();
        let mut xml_instantiated = Vec::new();
        let glue_type_names: HashSet<&str> = glue_items
            .iter()
            .filter(|&&i| program.items[i].kind.is_type())
            .map(|&i| program.items[i].name.as_str())
            .collect();
        // Node types the implementation registers by name (a string literal in its files).
        let glue_texts: Vec<&str> = implementation
            .files
            .iter()
            .filter_map(|f| program.file_by_display(&normalize(f)))
            .map(|f| program.files[f].lines.text())
            .collect();
        for tree in &implementation.trees {
            let display = normalize(tree);
            match xml::read(&self.config.root, &display) {
                Ok(parsed) => {
                    xml_lines += parsed.code_lines;
                    for element in parsed.elements {
                        *xml_counts.entry(element.name.clone()).or_default() += 1;
                        if approach.xml_ignore.contains(&element.name) {
                            continue;
                        }
                        if let Some(&t) = builders.spec_nodes.get(&element.name) {
                            xml_instantiated.push(t);
                        } else if !glue_type_names.contains(element.name.as_str())
                            && !glue_texts
                                .iter()
                                .any(|t| t.contains(&format!("\"{}\"", element.name)))
                        {
                            diagnostics.push(
                                Diagnostic::warning(
                                    Kind::UnknownXmlElement,
                                    format!(
                                        "element `{}` names neither a configured node type of `{}` nor a type of the implementation",
                                        element.name, approach.id
                                    ),
                                )
                                .at(&display, element.line, element.column),
                            );
                        }
                    }
                }
                Err(d) => diagnostics.push(d),
            }
        }

        let allow = |from: Category, to: Category| match to {
            Category::Glue | Category::Domain | Category::Skill | Category::Solver => true,
            Category::Framework => from != Category::Domain,
            Category::ForeignFramework | Category::Other => false,
        };
        let run = |closure: bool| {
            let run = Run {
                resolver: self.resolver,
                resolution: self.resolution,
                module_category: &categories,
                allow: &allow,
                closure,
                implicit: self.implicit,
                builders,
            };
            run.run_with(
                glue_items.iter().chain(&domain_items).copied(),
                &xml_instantiated,
            )
        };
        let fine = run(false);
        let coarse = run(true);

        let file_lines = |files: &[PathBuf]| -> usize {
            files
                .iter()
                .filter_map(|f| program.file_by_display(&normalize(f)))
                .map(|f| program.files[f].non_test_code())
                .sum()
        };
        let lines = Lines {
            framework: self.category_lines(&fine, &categories, Category::Framework),
            glue: file_lines(&implementation.files) + xml_lines,
            domain: file_lines(std::slice::from_ref(&task.domain)),
            skills: self.category_lines(&fine, &categories, Category::Skill),
            solvers: self.category_lines(&fine, &categories, Category::Solver),
        };
        let closure = ClosureLines {
            framework: self.category_lines(&coarse, &categories, Category::Framework),
            skills: self.category_lines(&coarse, &categories, Category::Skill),
            solvers: self.category_lines(&coarse, &categories, Category::Solver),
        };

        // Files that hold measured lines.
        for f in implementation
            .files
            .iter()
            .chain(std::iter::once(&task.domain))
        {
            if let Some(id) = program.file_by_display(&normalize(f)) {
                measured.insert(id);
            }
        }
        for &i in &fine.items {
            if matches!(
                category(i),
                Category::Framework | Category::Skill | Category::Solver
            ) {
                measured.insert(program.item_file(i));
            }
        }

        // Unresolved names and fairness of references.
        let mut report_unresolved = |item: ItemId, refs: &[super::reach::Ref]| {
            let file = &program.files[program.item_file(item)].display;
            for r in refs {
                if let Some(inside) = r.unresolved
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
            report_unresolved(i, &self.resolution.items[i]);
        }
        for &imp in &fine.shells {
            let item_in_file = program.impls[imp].methods.first().copied();
            if let Some(m) = item_in_file {
                report_unresolved(m, &self.resolution.shells[imp]);
            }
        }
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
                            "the body of macro `{}!` does not parse as expressions; references in it are not counted",
                            m.name
                        ),
                    )
                    .at(&program.files[file].display, m.line, m.column),
                );
            }
        }
        for &i in glue_items.iter().chain(&domain_items) {
            let from = category(i);
            let file = &program.files[program.item_file(i)].display;
            for r in &self.resolution.items[i] {
                let Some(named) = r.named else { continue };
                let to = category(named);
                let (kind, message) = match (from, to) {
                    (Category::Domain, Category::Framework | Category::ForeignFramework) => (
                        Kind::FrameworkInDomain,
                        format!(
                            "the domain file references framework item `{}`",
                            program.item_path(named)
                        ),
                    ),
                    (Category::Glue, Category::ForeignFramework) => (
                        Kind::ForeignFramework,
                        format!(
                            "implementation under `{}` references `{}`, which belongs to another approach's framework",
                            approach.id,
                            program.item_path(named)
                        ),
                    ),
                    _ => continue,
                };
                diagnostics.push(Diagnostic::warning(kind, message).at(file, r.line, r.column));
            }
        }

        // Frakes-Terry.
        let countable = |i: &ItemId| program.items[*i].kind != ItemKind::TraitMember;
        let framework_items = fine
            .items
            .iter()
            .filter(|&&i| category(i) == Category::Framework && countable(&i))
            .count();
        let own_items = glue_items.iter().filter(|i| countable(i)).count();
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
        let glue_refs = glue_items
            .iter()
            .flat_map(|&i| &self.resolution.items[i])
            .chain(glue_impls.iter().flat_map(|&i| &self.resolution.shells[i]));
        for r in glue_refs.clone() {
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
        let frakes_terry = FrakesTerry {
            reuse_level: ratio(framework_items, framework_items + own_items),
            reference_share: ratio(framework_references, references),
            framework_items,
            own_items,
            framework_references,
            references,
        };

        // Components.
        let component_reports = component_list
            .iter()
            .map(|c| {
                let mut frequency = 0u32;
                for r in glue_refs.clone() {
                    if let Some(name) = &r.method {
                        if c.constructor_methods.contains(name) {
                            frequency += 1;
                        }
                        continue;
                    }
                    let Some(named) = r.named else { continue };
                    let creates = matches!(r.kind, RefKind::Call | RefKind::Construct)
                        || r.targets.iter().any(|t| matches!(t, Target::Construct(_)));
                    if creates && c.constructors.contains(&named) {
                        frequency += 1;
                    }
                    if r.kind == RefKind::Call
                        && let Some(weight) = c.compositions.get(&named)
                    {
                        frequency += weight;
                    }
                }
                for &imp in &glue_impls {
                    if let Some(Some(t)) = self.resolver.impl_trait[imp]
                        && c.impl_traits.contains(&t)
                    {
                        frequency += 1;
                    }
                }
                for element in &c.xml_elements {
                    frequency += xml_counts.get(element).copied().unwrap_or(0);
                }
                for r in glue_refs.clone() {
                    if builders.spec_node(r).is_some()
                        && r.literal
                            .as_ref()
                            .is_some_and(|l| c.xml_elements.contains(l))
                    {
                        frequency += 1;
                    }
                }
                let covered = |i: ItemId| {
                    let it = &program.items[i];
                    c.covers_items.contains(&i)
                        || it.trait_of.is_some_and(|t| c.covers_items.contains(&t))
                        || it.impl_of.is_some_and(|imp| self.impl_covered(c, imp))
                        || self.module_covered(c, it.module)
                };
                let item_lines: usize = fine
                    .items
                    .iter()
                    .filter(|&&i| category(i) == Category::Framework && covered(i))
                    .map(|&i| self.item_lines(i))
                    .sum();
                let shell_lines: usize = fine
                    .shells
                    .iter()
                    .filter(|&&imp| {
                        categories[program.impls[imp].module] == Category::Framework
                            && (self.impl_covered(c, imp)
                                || self.module_covered(c, program.impls[imp].module))
                    })
                    .map(|&imp| self.shell_lines(imp))
                    .sum();
                ComponentReport {
                    name: c.name.clone(),
                    frequency,
                    lines: item_lines + shell_lines,
                }
            })
            .collect();

        let paths = |which: Category| -> Vec<String> {
            let mut v: Vec<String> = fine
                .items
                .iter()
                .filter(|&&i| category(i) == which && countable(&i))
                .map(|&i| program.item_path(i))
                .collect();
            v.sort();
            v
        };
        let reached = ReachedItems {
            framework: paths(Category::Framework),
            skills: paths(Category::Skill),
            solvers: paths(Category::Solver),
        };

        // Domain items this implementation uses (reached from its own code alone).
        let domain_only =
            |_: Category, to: Category| matches!(to, Category::Domain | Category::Glue);
        let usage = Run {
            resolver: self.resolver,
            resolution: self.resolution,
            module_category: &categories,
            allow: &domain_only,
            closure: false,
            implicit: self.implicit,
            builders,
        }
        .run_with(glue_items.iter().copied(), &[]);
        let used_domain = usage
            .items
            .into_iter()
            .filter(|&i| category(i) == Category::Domain)
            .collect();

        let report = ImplementationReport {
            approach: approach.id.clone(),
            files: implementation.files.iter().map(|f| normalize(f)).collect(),
            trees: implementation.trees.iter().map(|f| normalize(f)).collect(),
            lines,
            type_closure: closure,
            ratios: Ratios::new(lines, closure),
            new_code: NewCode {
                glue: lines.glue,
                glue_and_domain: lines.glue + lines.domain,
            },
            frakes_terry,
            components: component_reports,
            reached,
        };
        (report, used_domain)
    }

    fn impl_covered(&self, c: &ResolvedComponent, imp: usize) -> bool {
        self.resolver.impl_self[imp].is_some_and(|t| c.covers_items.contains(&t))
    }

    fn module_covered(&self, c: &ResolvedComponent, mut module: ModId) -> bool {
        loop {
            if c.covers_modules.contains(&module) {
                return true;
            }
            match self.program.modules[module].parent {
                Some(p) => module = p,
                None => return false,
            }
        }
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
        for (id, item) in self.program.items.iter().enumerate() {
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

//! The analyzer's configuration (`reuse.toml`): crates, approaches and their components,
//! tasks and their implementations, skill and solver modules, exclusions. Every path in the
//! file is relative to the folder that holds it. The schema is documented in
//! `docs/reuse-config.md`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use super::error::ReuseError;

/// The whole configuration file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// The crates the analyzer parses, by crate name, each with the path of its root file
    /// (`src/lib.rs`). Names that are not listed here are external crates.
    pub crates: BTreeMap<String, PathBuf>,
    /// Which modules are skills (T) and solvers (L), and which are excluded.
    #[serde(default)]
    pub modules: Modules,
    /// Tuning of the reachability rules.
    #[serde(default)]
    pub analysis: AnalysisOptions,
    /// The development approaches.
    #[serde(default, rename = "approach")]
    pub approaches: Vec<Approach>,
    /// The tasks.
    #[serde(default, rename = "task")]
    pub tasks: Vec<Task>,
    /// The changes whose cost is measured, each from one task's implementations to
    /// another's.
    #[serde(default, rename = "change")]
    pub changes: Vec<Change>,
    /// The folder of the configuration file: every relative path is resolved against it.
    #[serde(skip)]
    pub root: PathBuf,
    /// The configuration file itself (for messages).
    #[serde(skip)]
    pub file: PathBuf,
}

/// Module classification by module path (for example `planning::skills`).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Modules {
    /// Modules whose reached items count as technical algorithms (T).
    #[serde(default)]
    pub skills: Vec<String>,
    /// Modules whose reached items count as solvers (L).
    #[serde(default)]
    pub solvers: Vec<String>,
    /// Modules or files (paths ending in `.rs`) that are neither counted nor traversed.
    #[serde(default)]
    pub exclude: Vec<String>,
}

/// Options of the reachability analysis.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisOptions {
    /// Method names that the language calls implicitly (operators, `Drop`, formatting,
    /// `for` loops, `?`): a trait impl's method with one of these names counts for a reached,
    /// instantiated type without being called by name.
    #[serde(default = "default_implicit_methods")]
    pub implicit_methods: Vec<String>,
    /// Method or function names that register node builders: their turbofish types and
    /// closure arguments are not followed (registration reaches nothing).
    #[serde(default)]
    pub registration_methods: Vec<String>,
    /// Run `rustfmt --check` on the measured files and flag those that are not formatted.
    #[serde(default = "default_true")]
    pub rustfmt_check: bool,
    /// Modules of the tree XML reader: F is also reported without their reached lines, so
    /// an implementation that loads XML and one that builds its tree in code compare alike.
    #[serde(default)]
    pub xml_reader: Vec<String>,
    /// Items (or whole modules) of the script engine, reached when a tree runs a script:
    /// an element of `script_elements` or an attribute of `script_attributes`; never
    /// entered otherwise.
    #[serde(default)]
    pub script_engine: Vec<String>,
    /// Items (or whole modules) of the condition wrapper, the code that wraps a node in its
    /// pre- and post-condition scripts: reached only when an element has an attribute of
    /// `script_attributes` (which also reaches `script_engine`), never entered otherwise,
    /// so a tree that runs its scripts in script nodes alone does not reach it.
    #[serde(default)]
    pub condition_wrapper: Vec<String>,
    /// Tree XML attributes whose value is a script (the pre- and post-conditions any node
    /// may have).
    #[serde(default = "default_script_attributes")]
    pub script_attributes: Vec<String>,
    /// Tree XML elements that run a script.
    #[serde(default = "default_script_elements")]
    pub script_elements: Vec<String>,
    /// The crate that holds the tasks: an implementation or domain file that references
    /// this crate's code outside its own files, its domain file and `task_interface` is
    /// flagged.
    #[serde(default)]
    pub task_crate: Option<String>,
    /// Files of the task crate every implementation may use (the runner's interface:
    /// types, traits, and the launch and recording helpers every implementation calls).
    #[serde(default)]
    pub task_interface: Vec<PathBuf>,
    /// Items of the task crate that call a framework on every implementation's behalf (the
    /// runner's tick and spin loop, as a framework's own loop would; the launch's node
    /// creation): reached from every implementation, so what they reach of the
    /// implementation's framework counts in its F; their own lines count nowhere, and
    /// another approach's framework stays out as always.
    #[serde(default)]
    pub runner_calls: Vec<String>,
    /// Traits of tree nodes (`classical_bt::TreeNode`): the framework types implementing
    /// one that an implementation instantiates are reported as its node types.
    #[serde(default)]
    pub node_traits: Vec<String>,
    /// Macros (full path) that define message, service and action types
    /// (`topic_service::define_service`): their invocations in an implementation's files,
    /// with the implementation's types they name (and the types those name), are its
    /// interface definitions, I, counted apart from G.
    #[serde(default)]
    pub interface_macros: Vec<String>,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        AnalysisOptions {
            implicit_methods: default_implicit_methods(),
            registration_methods: Vec::new(),
            rustfmt_check: true,
            xml_reader: Vec::new(),
            script_engine: Vec::new(),
            condition_wrapper: Vec::new(),
            script_attributes: default_script_attributes(),
            script_elements: default_script_elements(),
            task_crate: None,
            task_interface: Vec::new(),
            runner_calls: Vec::new(),
            node_traits: Vec::new(),
            interface_macros: Vec::new(),
        }
    }
}

fn strings(names: &[&str]) -> Vec<String> {
    names.iter().map(|s| s.to_string()).collect()
}

/// The default script attributes: BehaviorTree.CPP v4's pre- and post-conditions.
pub fn default_script_attributes() -> Vec<String> {
    strings(&[
        "_skipIf",
        "_successIf",
        "_failureIf",
        "_while",
        "_onSuccess",
        "_onFailure",
        "_onHalted",
        "_post",
    ])
}

/// The default script elements: BehaviorTree.CPP v4's script nodes.
pub fn default_script_elements() -> Vec<String> {
    strings(&["Script", "ScriptCondition", "Precondition"])
}

fn default_true() -> bool {
    true
}

/// The default list of implicitly called method names.
pub fn default_implicit_methods() -> Vec<String> {
    strings(&[
        "drop",
        "fmt",
        "deref",
        "deref_mut",
        "next",
        "into_iter",
        "from",
        "eq",
        "ne",
        "partial_cmp",
        "cmp",
        "hash",
        "index",
        "index_mut",
        "add",
        "sub",
        "mul",
        "div",
        "neg",
        "not",
        "add_assign",
        "sub_assign",
        "mul_assign",
        "div_assign",
    ])
}

/// One development approach and the framework crates it may reuse.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Approach {
    /// Identifier used by the tasks (for example `structural-bt`).
    pub id: String,
    /// Crate names (keys of `[crates]`) whose reached items count as framework reuse (F),
    /// each with its place in the file (for messages).
    pub frameworks: Vec<Spanned<String>>,
    /// Tree XML element names that name no node type (`root`, `BehaviorTree`, ...).
    #[serde(default)]
    pub xml_ignore: Vec<String>,
    /// Tree XML element name to the framework type it instantiates.
    #[serde(default)]
    pub xml_nodes: BTreeMap<String, String>,
    /// Functions that build a tree node from its type name (`classical_bt::NodeSpec::new`):
    /// a call with a string literal naming one of `xml_nodes` instantiates that type, like
    /// a tree XML element, and counts for the components whose `xml_elements` name it.
    #[serde(default)]
    pub spec_constructors: Vec<String>,
    /// Functions (full path) whose call instantiates framework types the source cannot show
    /// (for example a builder that names its node type by a run-time string): reaching the
    /// function instantiates and reaches these types.
    #[serde(default)]
    pub instantiates: BTreeMap<String, Vec<String>>,
    /// Registration functions (full path) and the framework node types behind them
    /// (`classical_bt::Factory::register_simple_action` wraps the closure in a simple
    /// action node): a registration in the implementation instantiates these types, and its
    /// closures are followed, where the implementation uses the registered id (in tree XML
    /// or as a string literal in its code), or at once when the id is no literal.
    #[serde(default)]
    pub registrations: BTreeMap<String, Vec<String>>,
    /// The named components whose reuse frequency is reported.
    #[serde(default, rename = "component")]
    pub components: Vec<Component>,
}

/// A named framework component (Topic, Sequence, S-P, ...) and what counts as one instance.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Component {
    /// The component's name in the tables.
    pub name: String,
    /// Whether it is one of the components the paper's Table 1 counts (C of the component
    /// ratio); the others count in its all-components variant only.
    #[serde(default)]
    pub table1: bool,
    /// The framework items that make up the component (paths such as
    /// `classical_bt::Sequence`); their reached lines are the component's lines.
    #[serde(default)]
    pub items: Vec<String>,
    /// Paths whose call or construction in the implementation creates one instance
    /// (`classical_bt::Sequence::new`, or a type path for a struct literal).
    #[serde(default)]
    pub constructors: Vec<String>,
    /// Framework methods (full path `crate::Type::method`) whose call by name creates one
    /// instance (`topic_service::Node::create_publisher`).
    #[serde(default)]
    pub constructor_methods: Vec<String>,
    /// Framework methods (full path) by which the implementation uses the scope of the tree
    /// it builds (`classical_bt::Tree::blackboard`): their calls are the roots the marginal
    /// rule leaves out, as a constructor method's are, but all of them together are one
    /// instance, the tree's own scope, however many calls there are.
    #[serde(default)]
    pub scope_methods: Vec<String>,
    /// Tree XML elements each of which opens one more scope (`SubTree`, whose tree has a
    /// blackboard scope of its own): one instance each in the reuse frequency, and left in
    /// place by the marginal rule (leaving one out would leave out the whole SubTree).
    #[serde(default)]
    pub scope_elements: Vec<String>,
    /// Traits (full path) each of whose `impl` blocks in the implementation is one instance.
    #[serde(default)]
    pub impl_traits: Vec<String>,
    /// Composition functions (full path) and how many instances of this component each call
    /// builds.
    #[serde(default)]
    pub compositions: BTreeMap<String, u32>,
    /// Tree XML element names each of which is one instance.
    #[serde(default)]
    pub xml_elements: Vec<String>,
    /// Registration functions (full path): each tree XML element named by an id that the
    /// implementation registers through one of them is one instance (a P-A/S structure
    /// registered under a name the task chooses).
    #[serde(default)]
    pub registered_elements: Vec<String>,
}

/// One task: its shared domain file and its implementations.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Task {
    /// Identifier (for example `t1`).
    pub id: String,
    /// Human-readable name.
    #[serde(default)]
    pub name: String,
    /// The id of the task this one is a variant of (the same scenario solved by another
    /// planner or paradigm, its implementations derived from that task's), with its place
    /// in the file; `None` for a task of its own.
    #[serde(default)]
    pub variant_of: Option<Spanned<String>>,
    /// The domain file shared by the task's implementations (D).
    pub domain: PathBuf,
    /// Task code shared with other tasks that the task's implementations reach (for
    /// example `tasks/src/common/grid.rs`): D of every implementation of the task, as its
    /// domain file is, each file counted once.
    #[serde(default)]
    pub shared: Vec<PathBuf>,
    /// The implementations, one per approach.
    #[serde(default, rename = "implementation")]
    pub implementations: Vec<Implementation>,
}

impl Task {
    /// The files of D: the domain file, then the shared task code, each once.
    pub fn domain_files(&self) -> Vec<PathBuf> {
        let mut files = vec![self.domain.clone()];
        for file in &self.shared {
            if !files.contains(file) {
                files.push(file.clone());
            }
        }
        files
    }
}

/// A change whose cost is measured: in every approach that implements both tasks, what it
/// takes to go from the implementation of `from` to that of `to`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Change {
    /// The task (or variant) id the change starts from, with its place in the file.
    pub from: Spanned<String>,
    /// The task (or variant) id the change ends in, with its place in the file.
    pub to: Spanned<String>,
    /// What the change is (`hierarchical to hybrid`).
    #[serde(default)]
    pub description: String,
}

impl Change {
    /// The change as the tables name it: `from -> to`.
    pub fn label(&self) -> String {
        format!("{} -> {}", self.from.get_ref(), self.to.get_ref())
    }
}

/// One implementation of a task under one approach.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Implementation {
    /// The approach id, with its place in the file (for messages).
    pub approach: Spanned<String>,
    /// The implementation's own Rust files (G).
    pub files: Vec<PathBuf>,
    /// The tree XML files it loads (G; their elements instantiate node types).
    #[serde(default)]
    pub trees: Vec<PathBuf>,
}

impl Config {
    /// Reads and validates a configuration file.
    pub fn load(path: &Path) -> Result<Config, ReuseError> {
        let text = std::fs::read_to_string(path).map_err(|source| ReuseError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Config::parse(&text, path)
    }

    /// Parses configuration text; `path` names the file in messages and gives the root.
    pub fn parse(text: &str, path: &Path) -> Result<Config, ReuseError> {
        let config: Config = toml::from_str(text).map_err(|err| {
            let (line, column) = err
                .span()
                .map(|span| line_column(text, span.start))
                .unwrap_or((0, 0));
            ReuseError::Config {
                path: path.to_path_buf(),
                line,
                column,
                message: err.message().to_string(),
            }
        })?;
        let mut config = config;
        config.root = path
            .parent()
            .map(Path::to_path_buf)
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or_else(|| PathBuf::from("."));
        config.file = path.to_path_buf();
        config.validate(text)?;
        Ok(config)
    }

    /// An absolute (root-joined) path for a configured relative path.
    pub fn resolve(&self, relative: &Path) -> PathBuf {
        self.root.join(relative)
    }

    /// The approach with this id.
    pub fn approach(&self, id: &str) -> Option<&Approach> {
        self.approaches.iter().find(|a| a.id == id)
    }

    /// The task with this id.
    pub fn task(&self, id: &str) -> Option<&Task> {
        self.tasks.iter().find(|t| t.id == id)
    }

    fn validate(&self, text: &str) -> Result<(), ReuseError> {
        let bad = |at: &Spanned<String>, message: String| {
            let (line, column) = line_column(text, at.span().start);
            ReuseError::Config {
                path: self.file.clone(),
                line,
                column,
                message,
            }
        };
        for approach in &self.approaches {
            for crate_name in &approach.frameworks {
                if !self.crates.contains_key(crate_name.get_ref()) {
                    return Err(bad(
                        crate_name,
                        format!(
                            "approach `{}` names framework crate `{}`, which is not in [crates]",
                            approach.id,
                            crate_name.get_ref()
                        ),
                    ));
                }
            }
        }
        for task in &self.tasks {
            if let Some(of) = &task.variant_of
                && !self
                    .tasks
                    .iter()
                    .any(|t| t.id == *of.get_ref() && t.id != task.id)
            {
                return Err(bad(
                    of,
                    format!(
                        "task `{}` is a variant of `{}`, which is no other [[task]]'s id",
                        task.id,
                        of.get_ref()
                    ),
                ));
            }
            for implementation in &task.implementations {
                if self.approach(implementation.approach.get_ref()).is_none() {
                    return Err(bad(
                        &implementation.approach,
                        format!(
                            "task `{}` has an implementation for unknown approach `{}`",
                            task.id,
                            implementation.approach.get_ref()
                        ),
                    ));
                }
            }
        }
        for change in &self.changes {
            for end in [&change.from, &change.to] {
                if self.task(end.get_ref()).is_none() {
                    return Err(bad(
                        end,
                        format!(
                            "change `{}` names unknown task `{}`",
                            change.label(),
                            end.get_ref()
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// 1-based line and column of a byte offset.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_toml_names_file_line_and_column() {
        let err = Config::parse("[crates]\nfoo = 3\n", Path::new("dir/reuse.toml")).unwrap_err();
        match err {
            ReuseError::Config {
                path, line, column, ..
            } => {
                assert_eq!(path, Path::new("dir/reuse.toml"));
                assert_eq!((line, column), (2, 7));
            }
            other => panic!("unexpected error {other}"),
        }
    }

    #[test]
    fn unknown_approach_is_rejected_and_root_is_the_folder() {
        let text = "[crates]\n[[task]]\nid = \"t\"\ndomain = \"d.rs\"\n[[task.implementation]]\napproach = \"x\"\nfiles = []\n";
        let err = Config::parse(text, Path::new("a/reuse.toml")).unwrap_err();
        assert!(err.to_string().contains("unknown approach `x`"), "{err}");
        assert!(err.to_string().starts_with("a/reuse.toml:6:12: "), "{err}");
        let text = "[crates]\nfw = \"fw/lib.rs\"\n[[approach]]\nid = \"a\"\nframeworks = [\"fw\", \"nope\"]\n";
        let err = Config::parse(text, Path::new("reuse.toml")).unwrap_err();
        assert!(
            err.to_string()
                .starts_with("reuse.toml:5:21: approach `a` names framework crate `nope`"),
            "{err}"
        );
        let ok =
            Config::parse("[crates]\nc = \"c/lib.rs\"\n", Path::new("a/b/reuse.toml")).unwrap();
        assert_eq!(ok.resolve(&ok.crates["c"]), Path::new("a/b/c/lib.rs"));
        assert!(ok.analysis.implicit_methods.iter().any(|m| m == "drop"));
    }

    #[test]
    fn a_variant_names_another_task() {
        let task = |id: &str, of: &str| format!("[[task]]\nid = \"{id}\"\n{of}domain = \"d.rs\"\n");
        let ok = format!(
            "[crates]\n{}{}",
            task("t", ""),
            task("t-v", "variant_of = \"t\"\n")
        );
        let config = Config::parse(&ok, Path::new("reuse.toml")).unwrap();
        let of = config.tasks[1]
            .variant_of
            .as_ref()
            .map(|v| v.get_ref().as_str());
        assert_eq!(
            (config.tasks[0].variant_of.is_none(), of),
            (true, Some("t"))
        );
        for of in ["t9", "t-v"] {
            let bad = format!(
                "[crates]\n{}{}",
                task("t", ""),
                task("t-v", &format!("variant_of = \"{of}\"\n"))
            );
            let err = Config::parse(&bad, Path::new("reuse.toml")).unwrap_err();
            assert!(
                err.to_string().starts_with(&format!(
                    "reuse.toml:7:14: task `t-v` is a variant of `{of}`, which is no other"
                )),
                "{err}"
            );
        }
    }

    #[test]
    fn a_change_naming_an_unknown_task_is_rejected_naming_the_entry() {
        let tasks = "[crates]\n[[task]]\nid = \"t1\"\ndomain = \"d.rs\"\n";
        let text = format!(
            "{tasks}[[change]]\nfrom = \"t1\"\nto = \"t1\"\n[[change]]\nfrom = \"t1\"\nto = \"t9\"\n"
        );
        let err = Config::parse(&text, Path::new("reuse.toml")).unwrap_err();
        assert_eq!(
            err.to_string(),
            "reuse.toml:10:6: change `t1 -> t9` names unknown task `t9`"
        );
        let ok = Config::parse(
            &format!("{tasks}[[change]]\nfrom = \"t1\"\nto = \"t1\"\ndescription = \"none\"\n"),
            Path::new("reuse.toml"),
        )
        .unwrap();
        assert_eq!(ok.changes[0].label(), "t1 -> t1");
        assert_eq!(ok.changes[0].description, "none");
        assert!(
            Config::parse(tasks, Path::new("reuse.toml"))
                .unwrap()
                .changes
                .is_empty()
        );
    }
}

//! The analyzer's output: per task and implementation the line counts F, G, D, T, L and C
//! (by the marginal and the module rule),
//! the component reuse frequencies, every ratio, per task the ordering of approaches under
//! every rule and where the rules disagree, and the diagnostics. Serialized as JSON with a
//! [`SCHEMA_VERSION`] (documented in `docs/reuse-config.md`), which CI regression compares.

use std::path::PathBuf;

use serde::Serialize;

use super::diagnostics::Diagnostic;
use super::ordering::RuleOrdering;

/// Version of the JSON schema; bumped on any incompatible change.
pub const SCHEMA_VERSION: u32 = 2;

/// The whole analysis.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// The configuration file analyzed.
    pub config: PathBuf,
    /// Per task.
    pub tasks: Vec<TaskReport>,
    /// Per configured change, in the configuration's order.
    pub changes: Vec<ChangeReport>,
    /// Everything the analyzer could not do or found suspicious.
    pub diagnostics: Vec<Diagnostic>,
}

/// One task.
#[derive(Debug, Clone, Serialize)]
pub struct TaskReport {
    /// Task id.
    pub id: String,
    /// Task name.
    pub name: String,
    /// The domain file.
    pub domain: PathBuf,
    /// Per implementation.
    pub implementations: Vec<ImplementationReport>,
    /// The ordering of the task's approaches under every rule, the Table 1 rule first.
    pub orderings: Vec<RuleOrdering>,
    /// Where a rule orders the approaches otherwise than the Table 1 rule, and why.
    pub disagreements: Vec<String>,
}

/// One implementation of a task.
#[derive(Debug, Clone, Serialize)]
pub struct ImplementationReport {
    /// The approach id.
    pub approach: String,
    /// Its Rust files.
    pub files: Vec<PathBuf>,
    /// Its tree XML files.
    pub trees: Vec<PathBuf>,
    /// Code lines per category, function-granularity reachability.
    pub lines: Lines,
    /// G, D and I in tokens.
    pub tokens: TokenCounts,
    /// The part of G (in tokens) that is a clone of code in another task's implementation
    /// under the same approach.
    pub clones: Clones,
    /// Code lines of F, T, L under the coarse type closure.
    pub type_closure: ClosureLines,
    /// C of the component sets, by the marginal rule and by the module rule.
    pub component_lines: ComponentLines,
    /// The part of F that is the tree XML reader.
    pub xml_reader_lines: usize,
    /// The LOC reuse ratios.
    pub ratios: Ratios,
    /// The lines a developer had to write.
    pub new_code: NewCode,
    /// Frakes-Terry measures.
    pub frakes_terry: FrakesTerry,
    /// Per named component of the approach.
    pub components: Vec<ComponentReport>,
    /// Full paths of the framework node types it instantiates (types implementing one of
    /// the configured node traits), sorted.
    pub node_types: Vec<String>,
    /// Full paths of the reached items, per category.
    pub reached: ReachedItems,
}

/// Code lines per category.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Lines {
    /// F: framework code reached by the implementation.
    #[serde(rename = "F")]
    pub framework: usize,
    /// G: the implementation's own files (and tree XML), its interface definitions (I)
    /// excepted.
    #[serde(rename = "G")]
    pub glue: usize,
    /// D: the task's domain file.
    #[serde(rename = "D")]
    pub domain: usize,
    /// T: skills reached by the implementation and the domain file.
    #[serde(rename = "T")]
    pub skills: usize,
    /// L: solvers reached by the implementation and the domain file.
    #[serde(rename = "L")]
    pub solvers: usize,
    /// I: the message, service and action type definitions in the implementation's files
    /// (what ROS 2 keeps in .msg/.srv/.action files), apart from G.
    #[serde(rename = "I")]
    pub interface: usize,
}

/// G, D and I in tokens: Rust tokens of the code (comments and test code left out), and
/// for G also the elements and attributes of the tree XML.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct TokenCounts {
    /// G.
    #[serde(rename = "G")]
    pub glue: usize,
    /// D.
    #[serde(rename = "D")]
    pub domain: usize,
    /// I.
    #[serde(rename = "I")]
    pub interface: usize,
}

/// Reuse by copy: G's tokens on lines that belong to a window of at least six code lines
/// whose normalized tokens also appear in another task's implementation of the approach.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Clones {
    /// Cloned tokens.
    pub tokens: usize,
    /// Cloned tokens / G in tokens (`null` when G has no tokens).
    pub share: Option<f64>,
}

/// F, T and L under the type closure.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct ClosureLines {
    /// F.
    #[serde(rename = "F")]
    pub framework: usize,
    /// T.
    #[serde(rename = "T")]
    pub skills: usize,
    /// L.
    #[serde(rename = "L")]
    pub solvers: usize,
}

/// C, a part of F: by the marginal rule, the framework lines the implementation reaches
/// only through the instances of a set of components (F less F without them); by the module
/// rule, the reached lines of the set's own items (the modules configured as theirs).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct ComponentLines {
    /// Marginal rule, the components the paper's Table 1 counts.
    pub table1: usize,
    /// Marginal rule, all the approach's named components.
    pub all: usize,
    /// Module rule, the Table 1 components the implementation creates an instance of.
    pub table1_module: usize,
    /// Module rule, all the named components it creates an instance of.
    pub all_module: usize,
}

/// The reuse ratios (`null` when the denominator is zero).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Ratios {
    /// The paper's Table 1 rule: C / (C + G + D + T), C of the Table 1 components by the
    /// marginal rule.
    pub component: Option<f64>,
    /// The component rule with C over all named components.
    pub component_all: Option<f64>,
    /// The component rule with C of the Table 1 components by the module rule.
    pub component_module: Option<f64>,
    /// F / (F + G + D + T).
    pub headline: Option<f64>,
    /// F / (F + G).
    pub glue_only: Option<f64>,
    /// F / (F + G + D + T + L).
    pub solvers_as_task_code: Option<f64>,
    /// (F + L) / (F + G + D + T + L).
    pub solvers_as_reused: Option<f64>,
    /// The headline with F and T from the type closure.
    pub headline_type_closure: Option<f64>,
    /// The headline without the XML reader's lines in F.
    pub headline_without_xml_reader: Option<f64>,
}

impl Ratios {
    /// All ratios from the line counts (`xml_reader` is the XML reader's part of F).
    pub fn new(
        lines: Lines,
        closure: ClosureLines,
        components: ComponentLines,
        xml_reader: usize,
    ) -> Self {
        let Lines {
            framework: f,
            glue: g,
            domain: d,
            skills: t,
            solvers: l,
            interface: _,
        } = lines;
        let own = g + d + t;
        let without_reader = f.saturating_sub(xml_reader);
        Ratios {
            component: ratio(components.table1, components.table1 + own),
            component_all: ratio(components.all, components.all + own),
            component_module: ratio(components.table1_module, components.table1_module + own),
            headline: ratio(f, f + g + d + t),
            glue_only: ratio(f, f + g),
            solvers_as_task_code: ratio(f, f + g + d + t + l),
            solvers_as_reused: ratio(f + l, f + g + d + t + l),
            headline_type_closure: ratio(
                closure.framework,
                closure.framework + g + d + closure.skills,
            ),
            headline_without_xml_reader: ratio(without_reader, without_reader + own),
        }
    }
}

/// `num / den`, `None` when `den` is zero.
pub fn ratio(num: usize, den: usize) -> Option<f64> {
    (den > 0).then(|| num as f64 / den as f64)
}

/// New code per task, in lines and in tokens.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct NewCode {
    /// G.
    pub glue: usize,
    /// G + D.
    pub glue_and_domain: usize,
    /// G in tokens.
    pub glue_tokens: usize,
    /// G + D in tokens.
    pub glue_and_domain_tokens: usize,
}

/// Frakes-Terry measures.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct FrakesTerry {
    /// Reuse level: framework items / (framework items + own items).
    pub reuse_level: Option<f64>,
    /// Reference share: framework references / all references.
    pub reference_share: Option<f64>,
    /// Distinct framework items reached.
    pub framework_items: usize,
    /// Distinct items defined in the implementation's files.
    pub own_items: usize,
    /// References from the implementation to framework items.
    pub framework_references: usize,
    /// References from the implementation to any workspace item.
    pub references: usize,
}

/// One named component in one implementation.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ComponentReport {
    /// The component's name.
    pub name: String,
    /// Instances the implementation creates.
    pub frequency: u32,
    /// C_k by the marginal rule: F less what the implementation reaches without the
    /// component's instances.
    pub lines: usize,
    /// By the module rule: the reached lines of the component's own items.
    pub module_lines: usize,
}

/// Reached item paths per category.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize)]
pub struct ReachedItems {
    /// F.
    pub framework: Vec<String>,
    /// T.
    pub skills: Vec<String>,
    /// L.
    pub solvers: Vec<String>,
}

/// One change (`[[change]]`) and what it cost in each approach that implements both ends.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ChangeReport {
    /// The task id it starts from.
    pub from: String,
    /// The task id it ends in.
    pub to: String,
    /// What the change is.
    pub description: String,
    /// Per approach, in the order of `from`'s implementations.
    pub implementations: Vec<ChangeCost>,
}

impl ChangeReport {
    /// The change as the tables name it: `from -> to`.
    pub fn label(&self) -> String {
        format!("{} -> {}", self.from, self.to)
    }
}

/// What one change cost in one approach, on G's lines and tokens (docs/metrics.md).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ChangeCost {
    /// The approach id.
    pub approach: String,
    /// Code lines added and deleted (a line diff of each pair of files).
    pub lines: Churn,
    /// Tokens added and deleted (a token diff of each pair of files).
    pub tokens: Churn,
    /// Files (Rust and tree XML) added, deleted or changed.
    pub files_touched: usize,
    /// Tree XML elements added and deleted.
    pub xml_elements: Churn,
    /// What `to` reaches outside its implementation and `from` does not.
    pub needed: Needed,
}

/// An amount added and an amount deleted.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Churn {
    /// Added.
    pub added: usize,
    /// Deleted.
    pub deleted: usize,
}

impl Churn {
    /// Added and deleted together.
    pub fn total(&self) -> usize {
        self.added + self.deleted
    }
}

/// The code outside an implementation that the end of a change reaches and its start does
/// not, per category, each item with its lines, sorted by path.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize)]
pub struct Needed {
    /// F.
    pub framework: Vec<NeededItem>,
    /// T.
    pub skills: Vec<NeededItem>,
    /// L.
    pub solvers: Vec<NeededItem>,
    /// D (the domain and shared task files' items).
    pub domain: Vec<NeededItem>,
}

impl Needed {
    /// The categories with their names: F, T, L, D.
    pub fn categories(&self) -> [(&'static str, &[NeededItem]); 4] {
        [
            ("F", &self.framework),
            ("T", &self.skills),
            ("L", &self.solvers),
            ("D", &self.domain),
        ]
    }
}

/// One item the end of a change needs.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct NeededItem {
    /// Its full path.
    pub path: String,
    /// Its code lines.
    pub lines: usize,
}

/// The total lines of some needed items.
pub fn needed_lines(items: &[NeededItem]) -> usize {
    items.iter().map(|i| i.lines).sum()
}

impl Report {
    /// The implementation of a task under an approach.
    pub fn implementation(&self, task: &str, approach: &str) -> Option<&ImplementationReport> {
        self.tasks
            .iter()
            .find(|t| t.id == task)?
            .implementations
            .iter()
            .find(|i| i.approach == approach)
    }

    /// The change from task `from` to task `to`.
    pub fn change(&self, from: &str, to: &str) -> Option<&ChangeReport> {
        self.changes.iter().find(|c| c.from == from && c.to == to)
    }

    /// The JSON document.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("the report serializes")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratios_follow_the_formulas() {
        let lines = Lines {
            framework: 30,
            glue: 10,
            domain: 5,
            skills: 5,
            solvers: 50,
            interface: 7,
        };
        let closure = ClosureLines {
            framework: 50,
            skills: 5,
            solvers: 50,
        };
        let components = ComponentLines {
            table1: 4,
            all: 20,
            table1_module: 10,
            all_module: 30,
        };
        let r = Ratios::new(lines, closure, components, 10);
        assert_eq!(r.component, Some(4.0 / 24.0));
        assert_eq!(r.component_module, Some(10.0 / 30.0));
        assert_eq!(r.component_all, Some(20.0 / 40.0));
        assert_eq!(r.headline_without_xml_reader, Some(20.0 / 40.0));
        assert_eq!(r.headline, Some(30.0 / 50.0));
        assert_eq!(r.glue_only, Some(30.0 / 40.0));
        assert_eq!(r.solvers_as_task_code, Some(30.0 / 100.0));
        assert_eq!(r.solvers_as_reused, Some(80.0 / 100.0));
        assert_eq!(r.headline_type_closure, Some(50.0 / 70.0));
        assert_eq!(
            Ratios::new(
                Lines::default(),
                ClosureLines::default(),
                ComponentLines::default(),
                0
            )
            .headline,
            None
        );
    }
}

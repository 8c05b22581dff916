//! The reuse figures the report shows, taken from the analyzer's [`Report`] for the tasks
//! that are implemented: per implementation the line counts, new code, every rule's value
//! with its fraction (the analyzer's [`Rule::fraction`]), the component frequencies; per
//! task the analyzer's orderings and disagreements; the configured changes' costs. Nothing
//! here recounts: it selects and names what the analyzer computed.

use std::collections::BTreeMap;

use analysis::reuse::diagnostics::Diagnostic;
use analysis::reuse::ordering::Rule;
use analysis::reuse::report::{ChangeReport, ImplementationReport, TaskReport};
use analysis::reuse::{Config, Report};
use serde::Serialize;

/// The figures of every task.
#[derive(Debug, Clone, Serialize)]
pub struct ReuseFigures {
    /// Per task, in the configuration's order.
    pub tasks: Vec<TaskFigures>,
    /// Per variant of a task, in the configuration's order: in the data (`reuse.json`) and
    /// the baseline, not in the report's tables and charts, which compare the tasks.
    pub variants: Vec<TaskFigures>,
    /// Per configured change, in the configuration's order (every change, whichever tasks
    /// it joins).
    pub changes: Vec<ChangeReport>,
    /// The analyzer's diagnostics that concern the tasks or the frameworks
    /// (those about the files of tasks the report does not cover are left out).
    pub diagnostics: Vec<Diagnostic>,
}

/// One task.
#[derive(Debug, Clone, Serialize)]
pub struct TaskFigures {
    /// Task id.
    pub id: String,
    /// Task name.
    pub name: String,
    /// Per implementation, in the configuration's order.
    pub implementations: Vec<ImplementationFigures>,
    /// The ordering of the approaches under every rule, the Table 1 rule first.
    pub orderings: Vec<Ordering>,
    /// Where a rule orders the approaches otherwise than the Table 1 rule.
    pub disagreements: Vec<String>,
}

/// One rule's ordering.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Ordering {
    /// The rule's name.
    pub rule: String,
    /// Approach ids from the highest value down, ties grouped.
    pub order: Vec<Vec<String>>,
    /// `a > b = c`.
    pub text: String,
    /// The same under the tie rule (within 10% of the smaller value is a tie).
    pub ties: Vec<Vec<String>>,
    /// `a > b ~ c`, `~` a tie under the tie rule.
    pub ties_text: String,
}

/// One implementation.
#[derive(Debug, Clone, Serialize)]
pub struct ImplementationFigures {
    /// Approach id.
    pub approach: String,
    /// F, G, D, T, L and I.
    pub lines: analysis::reuse::report::Lines,
    /// G, D and I in tokens.
    pub tokens: analysis::reuse::report::TokenCounts,
    /// The part of G copied from another task's implementation under the approach.
    pub clones: analysis::reuse::report::Clones,
    /// C of the Table 1 components and of all named components, by the marginal and the
    /// module rule.
    pub component_lines: analysis::reuse::report::ComponentLines,
    /// The XML reader's part of F.
    pub xml_reader_lines: usize,
    /// G and G + D.
    pub new_code: analysis::reuse::report::NewCode,
    /// Every rule, in the analyzer's order.
    pub rules: Vec<RuleValue>,
    /// Per named component: instances created and reached lines.
    pub components: Vec<Component>,
}

/// A rule's value for one implementation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RuleValue {
    /// The rule's name.
    pub rule: String,
    /// Numerator.
    pub numerator: usize,
    /// Denominator.
    pub denominator: usize,
    /// `numerator / denominator`, `None` when the denominator is zero.
    pub value: Option<f64>,
}

/// A named component in one implementation.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Component {
    /// Its name.
    pub name: String,
    /// Instances the implementation creates (the paper's reuse frequency).
    pub frequency: u32,
    /// C_k by the marginal rule: the framework lines its instances bring.
    pub lines: usize,
    /// By the module rule: the reached lines of the component's own items.
    pub module_lines: usize,
    /// Whether the paper's Table 1 counts it (C of the component rule).
    pub table1: bool,
}

impl ImplementationFigures {
    /// The value of the rule named `rule`.
    pub fn rule(&self, rule: &str) -> Option<f64> {
        self.rules.iter().find(|r| r.rule == rule)?.value
    }
}

impl TaskFigures {
    /// The implementation of `approach`.
    pub fn implementation(&self, approach: &str) -> Option<&ImplementationFigures> {
        self.implementations.iter().find(|i| i.approach == approach)
    }
}

fn implementation(i: &ImplementationReport, config: &Config) -> ImplementationFigures {
    let table1 = |name: &str| {
        config
            .approaches
            .iter()
            .filter(|a| a.id == i.approach)
            .flat_map(|a| &a.components)
            .any(|c| c.name == name && c.table1)
    };
    ImplementationFigures {
        approach: i.approach.clone(),
        lines: i.lines,
        tokens: i.tokens,
        clones: i.clones,
        component_lines: i.component_lines,
        xml_reader_lines: i.xml_reader_lines,
        new_code: i.new_code,
        rules: Rule::ALL
            .iter()
            .map(|&rule| {
                let (numerator, denominator) = rule.fraction(i);
                RuleValue {
                    rule: rule.name().to_string(),
                    numerator,
                    denominator,
                    value: analysis::reuse::report::ratio(numerator, denominator),
                }
            })
            .collect(),
        components: i
            .components
            .iter()
            .map(|c| Component {
                name: c.name.clone(),
                frequency: c.frequency,
                lines: c.lines,
                module_lines: c.module_lines,
                table1: table1(&c.name),
            })
            .collect(),
    }
}

fn task(t: &TaskReport, config: &Config) -> TaskFigures {
    TaskFigures {
        id: t.id.clone(),
        name: t.name.clone(),
        implementations: t
            .implementations
            .iter()
            .map(|i| implementation(i, config))
            .collect(),
        orderings: t
            .orderings
            .iter()
            .map(|o| Ordering {
                rule: o.rule.clone(),
                order: o.order.clone(),
                text: o.text(),
                ties: o.ties.clone(),
                ties_text: o.ties_text(),
            })
            .collect(),
        disagreements: t.disagreements.clone(),
    }
}

impl ReuseFigures {
    /// The figures of the tasks `implemented` and of the `variants` (task ids) in `report`,
    /// the analysis of `config`.
    pub fn new(
        report: &Report,
        config: &Config,
        implemented: &[String],
        variants: &[String],
    ) -> ReuseFigures {
        let left = report
            .tasks
            .iter()
            .filter(|t| !implemented.contains(&t.id) && !variants.contains(&t.id));
        let left_files: Vec<&std::path::Path> = left
            .flat_map(|t| {
                std::iter::once(t.domain.as_path()).chain(
                    t.implementations
                        .iter()
                        .flat_map(|i| i.files.iter().chain(&i.trees).map(|p| p.as_path())),
                )
            })
            .collect();
        let figures_of = |ids: &[String]| -> Vec<TaskFigures> {
            let kept = report.tasks.iter().filter(|t| ids.contains(&t.id));
            kept.map(|t| task(t, config)).collect()
        };
        ReuseFigures {
            tasks: figures_of(implemented),
            variants: figures_of(variants),
            changes: report.changes.clone(),
            diagnostics: report
                .diagnostics
                .iter()
                .filter(|d| d.file.as_deref().is_none_or(|f| !left_files.contains(&f)))
                .cloned()
                .collect(),
        }
    }

    /// The tasks the paper evaluated ([`super::paper::TASKS`]) among these.
    pub fn paper_tasks(&self) -> impl Iterator<Item = &TaskFigures> + Clone {
        self.tasks.iter().filter(|t| super::paper::evaluated(&t.id))
    }

    /// Per approach, the mean of `rule` over the tasks the paper evaluated where the approach
    /// has a value (the average set beside the paper's).
    pub fn mean(&self, approach: &str, rule: &str) -> Option<f64> {
        let values: Vec<f64> = self
            .paper_tasks()
            .filter_map(|t| t.implementation(approach)?.rule(rule))
            .collect();
        (!values.is_empty()).then(|| values.iter().sum::<f64>() / values.len() as f64)
    }

    /// The approaches in the order they first appear.
    pub fn approaches(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for i in self.tasks.iter().flat_map(|t| &t.implementations) {
            if !out.contains(&i.approach) {
                out.push(i.approach.clone());
            }
        }
        out
    }

    /// Per approach, the component names in the order they first appear.
    pub fn components(&self) -> BTreeMap<String, Vec<String>> {
        let mut out: BTreeMap<String, Vec<String>> = BTreeMap::new();
        for i in self.tasks.iter().flat_map(|t| &t.implementations) {
            let names = out.entry(i.approach.clone()).or_default();
            for c in &i.components {
                if !names.contains(&c.name) {
                    names.push(c.name.clone());
                }
            }
        }
        out
    }
}

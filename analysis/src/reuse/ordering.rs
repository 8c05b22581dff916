//! The ordering of a task's approaches under every rule (the paper's Table 1 component
//! rule, its all-components and module variants, the reachability ratios, Frakes-Terry),
//! exactly and under the tie rule ([`decisive`]: a winner only when the difference exceeds
//! 10% of the smaller value), and where a rule orders them otherwise than the Table 1 rule
//! under the tie rule, with the figures that make it so.

use std::cmp::Ordering;

use serde::Serialize;

use super::report::ImplementationReport;

/// A rule that ranks implementations: a ratio of two counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// The paper's Table 1: C / (C + G + D + T), C of the Table 1 components.
    Component,
    /// C over all named components.
    ComponentAll,
    /// The Table 1 rule with C by the module rule.
    ComponentModule,
    /// F / (F + G + D + T).
    Headline,
    /// F / (F + G).
    GlueOnly,
    /// F / (F + G + D + T + L).
    SolversAsTaskCode,
    /// (F + L) / (F + G + D + T + L).
    SolversAsReused,
    /// The headline under the type closure.
    HeadlineTypeClosure,
    /// The headline without the XML reader's lines in F.
    HeadlineWithoutXmlReader,
    /// Frakes-Terry reuse level.
    ReuseLevel,
    /// Frakes-Terry reference share.
    ReferenceShare,
}

impl Rule {
    /// Every rule, the Table 1 rule first.
    pub const ALL: [Rule; 11] = [
        Rule::Component,
        Rule::ComponentAll,
        Rule::ComponentModule,
        Rule::Headline,
        Rule::GlueOnly,
        Rule::SolversAsTaskCode,
        Rule::SolversAsReused,
        Rule::HeadlineTypeClosure,
        Rule::HeadlineWithoutXmlReader,
        Rule::ReuseLevel,
        Rule::ReferenceShare,
    ];

    /// Its name, as the report's ratio fields name it.
    pub fn name(self) -> &'static str {
        match self {
            Rule::Component => "component",
            Rule::ComponentAll => "component_all",
            Rule::ComponentModule => "component_module",
            Rule::Headline => "headline",
            Rule::GlueOnly => "glue_only",
            Rule::SolversAsTaskCode => "solvers_as_task_code",
            Rule::SolversAsReused => "solvers_as_reused",
            Rule::HeadlineTypeClosure => "headline_type_closure",
            Rule::HeadlineWithoutXmlReader => "headline_without_xml_reader",
            Rule::ReuseLevel => "reuse_level",
            Rule::ReferenceShare => "reference_share",
        }
    }

    /// What it counts that the Table 1 rule does not (why the two may disagree).
    pub fn differs_from_table1(self) -> &'static str {
        match self {
            Rule::Component => "it is the Table 1 rule",
            Rule::ComponentAll => {
                "C also counts the named components beyond the paper's Table 1 (timers, actions, the other control nodes, decorators, blackboard, paradigms)"
            }
            Rule::ComponentModule => {
                "C counts the reached lines of the modules configured as the components', not what their instances bring"
            }
            Rule::Headline => {
                "F counts every framework line the implementation reaches (engine, tree loading, infrastructure), C only what the instances of the paper's components bring"
            }
            Rule::GlueOnly => {
                "F is set against the glue alone, so the domain file and skills do not dilute it"
            }
            Rule::SolversAsTaskCode => "F is set against the task code including the solvers",
            Rule::SolversAsReused => "the solvers count as reused code beside F",
            Rule::HeadlineTypeClosure => "F counts all impl blocks of every reached framework type",
            Rule::HeadlineWithoutXmlReader => {
                "F counts every framework line reached except the tree XML reader's"
            }
            Rule::ReuseLevel => {
                "it counts distinct items, not lines: a small framework item weighs as much as a large one"
            }
            Rule::ReferenceShare => {
                "it counts references, not lines: how often the implementation names framework items"
            }
        }
    }

    /// The rule's numerator and denominator for one implementation.
    pub fn fraction(self, i: &ImplementationReport) -> (usize, usize) {
        let l = &i.lines;
        let own = l.glue + l.domain + l.skills;
        let c = &i.component_lines;
        let closure = &i.type_closure;
        let without_reader = l.framework.saturating_sub(i.xml_reader_lines);
        let ft = &i.frakes_terry;
        match self {
            Rule::Component => (c.table1, c.table1 + own),
            Rule::ComponentAll => (c.all, c.all + own),
            Rule::ComponentModule => (c.table1_module, c.table1_module + own),
            Rule::Headline => (l.framework, l.framework + own),
            Rule::GlueOnly => (l.framework, l.framework + l.glue),
            Rule::SolversAsTaskCode => (l.framework, l.framework + own + l.solvers),
            Rule::SolversAsReused => (l.framework + l.solvers, l.framework + own + l.solvers),
            Rule::HeadlineTypeClosure => (
                closure.framework,
                closure.framework + l.glue + l.domain + closure.skills,
            ),
            Rule::HeadlineWithoutXmlReader => (without_reader, without_reader + own),
            Rule::ReuseLevel => (ft.framework_items, ft.framework_items + ft.own_items),
            Rule::ReferenceShare => (ft.framework_references, ft.references),
        }
    }
}

/// The ordering of a task's approaches under one rule.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct RuleOrdering {
    /// The rule's name ([`Rule::name`]).
    pub rule: String,
    /// Approach ids from the highest ratio down, equal ratios grouped; implementations
    /// whose denominator is zero are left out.
    pub order: Vec<Vec<String>>,
    /// The same under the tie rule: approaches whose values are not [`decisive`]ly apart
    /// from their neighbour's are grouped as a tie.
    pub ties: Vec<Vec<String>>,
}

impl RuleOrdering {
    /// `a > b = c`, or `no figures` when no implementation has a value.
    pub fn text(&self) -> String {
        order_text(&self.order, " = ")
    }

    /// The order under the tie rule, `a > b ~ c` (`~` a tie), or `no figures`.
    pub fn ties_text(&self) -> String {
        order_text(&self.ties, " ~ ")
    }

    fn rank(&self, approach: &str) -> Option<usize> {
        self.ties
            .iter()
            .position(|tied| tied.iter().any(|a| a == approach))
    }
}

fn order_text(order: &[Vec<String>], tie: &str) -> String {
    if order.is_empty() {
        return "no figures".to_string();
    }
    let ranks: Vec<String> = order.iter().map(|tied| tied.join(tie)).collect();
    ranks.join(" > ")
}

/// The tie rule's margin: a difference counts when it exceeds this share of the smaller
/// value.
pub const TIE_MARGIN_PERCENT: u128 = 10;

/// Whether two fractions `a / b` and `c / d` (denominators not zero) differ by more than
/// [`TIE_MARGIN_PERCENT`] of the smaller, compared exactly: the tie rule names a winner
/// only then.
pub fn decisive((a, b): (usize, usize), (c, d): (usize, usize)) -> bool {
    let (x, y) = (a as u128 * d as u128, c as u128 * b as u128);
    let (high, low) = if x >= y { (x, y) } else { (y, x) };
    100 * (high - low) > TIE_MARGIN_PERCENT * low
}

/// Groups values ordered from the highest down into ties: a value joins its predecessor's
/// group unless the two are [`decisive`]ly apart, so every two approaches in different
/// groups are decisively apart.
pub fn tie_groups<K: Clone>(sorted: &[(K, (usize, usize))]) -> Vec<Vec<K>> {
    let mut out: Vec<Vec<K>> = Vec::new();
    let mut last: Option<(usize, usize)> = None;
    for (key, value) in sorted {
        match (last, out.last_mut()) {
            (Some(previous), Some(group)) if !decisive(previous, *value) => group.push(key.clone()),
            _ => out.push(vec![key.clone()]),
        }
        last = Some(*value);
    }
    out
}

/// Compares two fractions exactly (their denominators are not zero).
fn compare((a, b): (usize, usize), (c, d): (usize, usize)) -> Ordering {
    (a as u128 * d as u128).cmp(&(c as u128 * b as u128))
}

/// The ordering of the implementations under one rule.
pub fn order(rule: Rule, implementations: &[ImplementationReport]) -> RuleOrdering {
    let mut valued: Vec<(&str, (usize, usize))> = implementations
        .iter()
        .map(|i| (i.approach.as_str(), rule.fraction(i)))
        .filter(|(_, (_, den))| *den > 0)
        .collect();
    valued.sort_by(|x, y| compare(y.1, x.1));
    let ties = tie_groups(&valued)
        .into_iter()
        .map(|group| group.into_iter().map(str::to_string).collect())
        .collect();
    let mut order: Vec<Vec<String>> = Vec::new();
    let mut last: Option<(usize, usize)> = None;
    for (approach, value) in valued {
        match (last, order.last_mut()) {
            (Some(previous), Some(tied)) if compare(previous, value) == Ordering::Equal => {
                tied.push(approach.to_string());
            }
            _ => order.push(vec![approach.to_string()]),
        }
        last = Some(value);
    }
    RuleOrdering {
        rule: rule.name().to_string(),
        order,
        ties,
    }
}

/// The orderings under every rule, the Table 1 rule first.
pub fn orderings(implementations: &[ImplementationReport]) -> Vec<RuleOrdering> {
    Rule::ALL
        .iter()
        .map(|&rule| order(rule, implementations))
        .collect()
}

/// One sentence per rule that orders the approaches otherwise than the Table 1 rule under
/// the tie rule: both orders, each pair the two rules rank oppositely (each decisively)
/// with its figures, and what the rule counts that Table 1 does not.
pub fn disagreements(implementations: &[ImplementationReport]) -> Vec<String> {
    let table1 = order(Rule::Component, implementations);
    let by_approach = |approach: &str| implementations.iter().find(|i| i.approach == approach);
    let mut out = Vec::new();
    for &rule in &Rule::ALL[1..] {
        let other = order(rule, implementations);
        if other.ties == table1.ties {
            continue;
        }
        let mut pairs = Vec::new();
        for x in other.ties.iter().flatten() {
            for y in other.ties.iter().flatten() {
                let (Some(rx), Some(ry), Some(tx), Some(ty)) =
                    (other.rank(x), other.rank(y), table1.rank(x), table1.rank(y))
                else {
                    continue;
                };
                if rx < ry
                    && ty < tx
                    && let (Some(ix), Some(iy)) = (by_approach(x), by_approach(y))
                {
                    let (nx, dx) = rule.fraction(ix);
                    let (ny, dy) = rule.fraction(iy);
                    let (cx, ex) = Rule::Component.fraction(ix);
                    let (cy, ey) = Rule::Component.fraction(iy);
                    pairs.push(format!(
                        "{x} above {y} ({nx}/{dx} against {ny}/{dy}; under Table 1 {cx}/{ex} against {cy}/{ey})"
                    ));
                }
            }
        }
        let reversed = if pairs.is_empty() {
            "they differ only in ties or in which approaches have a value".to_string()
        } else {
            pairs.join(", ")
        };
        out.push(format!(
            "`{}` orders {} where Table 1 orders {}: {reversed}; {}",
            rule.name(),
            other.ties_text(),
            table1.ties_text(),
            rule.differs_from_table1()
        ));
    }
    out
}

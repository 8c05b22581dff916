//! The change costs as the report shows them (`[[change]]` in `reuse.toml`): per change and
//! approach the analyzer's costs beside the success rate and the decision agreement of the
//! change's end in the report's sweep, read by its task id (a variant's id included), and
//! the entries of `docs/framework-changes.md` that name the change's end. Nothing here
//! recounts: it joins what the analyzer and the sweep computed.

use analysis::reuse::report::{ChangeCost, ChangeReport, needed_lines};

use super::Results;
use super::agreement::AgreementRow;
use super::data::Csv;
use super::success::SuccessRow;

/// One change in one approach, with the sweep's figures of its end.
#[derive(Debug, Clone, Copy)]
pub struct ChangeRow<'a> {
    /// The change.
    pub change: &'a ChangeReport,
    /// Its cost in the approach.
    pub cost: &'a ChangeCost,
    /// The success of the change's end in the approach, if the sweep ran it.
    pub success: Option<&'a SuccessRow>,
    /// The decision agreement of the change's end, if the sweep ran all its approaches.
    pub agreement: Option<&'a AgreementRow>,
}

/// Every change and approach, in the configuration's order.
pub fn rows(results: &Results) -> Vec<ChangeRow<'_>> {
    results
        .figures
        .changes
        .iter()
        .flat_map(|change| {
            change.implementations.iter().map(move |cost| ChangeRow {
                change,
                cost,
                success: results
                    .success
                    .iter()
                    .find(|s| s.task == change.to && s.approach == cost.approach),
                agreement: results.agreement.iter().find(|a| a.task == change.to),
            })
        })
        .collect()
}

/// The heads (`**structural_bt** (issue 29, 0126173)`) of the entries of a framework-changes
/// list (`- ` items, continued on indented lines) whose text names `task` as a word.
pub fn framework_entries(text: &str, task: &str) -> Vec<String> {
    let mut entries: Vec<String> = Vec::new();
    let mut open = false;
    for line in text.lines() {
        if let Some(start) = line.strip_prefix("- ") {
            entries.push(start.to_string());
            open = true;
        } else if open && line.starts_with("  ") {
            let last = entries.last_mut().expect("an entry is open");
            last.push(' ');
            last.push_str(line.trim());
        } else {
            open = false;
        }
    }
    entries
        .iter()
        .filter(|e| names(e, task))
        .map(|e| match e.find(')') {
            Some(end) => e[..=end].to_string(),
            None => e.split_whitespace().take(8).collect::<Vec<_>>().join(" "),
        })
        .collect()
}

/// Whether `text` holds `word` with no letter, digit, `-` or `_` on either side.
fn names(text: &str, word: &str) -> bool {
    let part = |c: char| c.is_alphanumeric() || c == '-' || c == '_';
    text.match_indices(word).any(|(at, _)| {
        let before = text[..at].chars().next_back();
        let after = text[at + word.len()..].chars().next();
        !before.is_some_and(part) && !after.is_some_and(part)
    })
}

/// `data/change_costs.csv`: one row per change and approach.
pub fn csv(results: &Results) -> String {
    let mut table = Csv::new(&[
        "from",
        "to",
        "description",
        "approach",
        "lines_added",
        "lines_deleted",
        "tokens_added",
        "tokens_deleted",
        "files_touched",
        "xml_elements_added",
        "xml_elements_deleted",
        "F_lines_needed",
        "T_lines_needed",
        "L_lines_needed",
        "D_lines_needed",
        "end_episodes",
        "end_successes",
        "end_agreement_seeds",
        "end_agreement_identical",
    ]);
    for row in rows(results) {
        let c = row.cost;
        let needed = c
            .needed
            .categories()
            .map(|(_, items)| needed_lines(items).to_string());
        let optional = |v: Option<usize>| v.map_or_else(String::new, |v| v.to_string());
        table.row(
            [
                row.change.from.clone(),
                row.change.to.clone(),
                row.change.description.clone(),
                c.approach.clone(),
            ]
            .into_iter()
            .chain(
                [
                    c.lines.added,
                    c.lines.deleted,
                    c.tokens.added,
                    c.tokens.deleted,
                    c.files_touched,
                    c.xml_elements.added,
                    c.xml_elements.deleted,
                ]
                .map(|v| v.to_string()),
            )
            .chain(needed)
            .chain([
                optional(row.success.map(|s| s.episodes)),
                optional(row.success.map(|s| s.successes)),
                optional(row.agreement.map(|a| a.seeds)),
                optional(row.agreement.map(|a| a.identical)),
            ]),
        );
    }
    table.text().to_string()
}

/// `data/change_needed.csv`: each item outside the implementation that a change's end
/// reaches and its start does not, with its category and lines.
pub fn needed_csv(results: &Results) -> String {
    let mut table = Csv::new(&["from", "to", "approach", "category", "item", "lines"]);
    for change in &results.figures.changes {
        for c in &change.implementations {
            for (category, items) in c.needed.categories() {
                for item in items {
                    table.row([
                        change.from.clone(),
                        change.to.clone(),
                        c.approach.clone(),
                        category.to_string(),
                        item.path.clone(),
                        item.lines.to_string(),
                    ]);
                }
            }
        }
    }
    table.text().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    const CHANGES: &str = "\
# Framework changes

Intro naming t5 outside any entry.

- **structural_bt** (issue 29, 0126173): the hybrid paradigm; general features the hybrid
  task (t5) needs.
- **topic_service** (issue 29, 99c70fb): `TwistMux`; t5's topic-service implementation is
  the one meant to.
- **classical_bt** (issue 20): t50 and t5x are other names, and so is t3-online-b.
- no parenthesis here but t3-online
";

    #[test]
    fn entries_naming_a_task_as_a_word() {
        assert_eq!(
            framework_entries(CHANGES, "t5"),
            [
                "**structural_bt** (issue 29, 0126173)",
                "**topic_service** (issue 29, 99c70fb)"
            ]
        );
        assert_eq!(
            framework_entries(CHANGES, "t3-online"),
            ["no parenthesis here but t3-online"]
        );
        assert!(framework_entries(CHANGES, "t4-greedy").is_empty());
    }
}

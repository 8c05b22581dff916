//! Readable text tables of a [`Report`]: line counts, ratios and Frakes-Terry measures per
//! implementation, component reuse frequencies, the ordering of approaches under every rule
//! and where the rules disagree, the change costs (when changes are configured), then the
//! diagnostics.

use std::fmt::Write;

use super::report::{Report, needed_lines};

fn percent(value: Option<f64>) -> String {
    value.map_or_else(|| "-".to_string(), |v| format!("{:.1}%", v * 100.0))
}

/// The report as text tables.
pub fn text(report: &Report) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "Reuse analysis of {}", report.config.display());
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "{:<6} {:<14} {:>6} {:>6} {:>6} {:>6} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9} {:>7} {:>7}",
        "task",
        "approach",
        "F",
        "G",
        "D",
        "T",
        "L",
        "F/FGDT",
        "F/FG",
        "F/all",
        "FL/all",
        "closure",
        "RL",
        "RS"
    );
    for task in &report.tasks {
        for i in &task.implementations {
            let l = &i.lines;
            let r = &i.ratios;
            let _ = writeln!(
                out,
                "{:<6} {:<14} {:>6} {:>6} {:>6} {:>6} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9} {:>7} {:>7}",
                task.id,
                i.approach,
                l.framework,
                l.glue,
                l.domain,
                l.skills,
                l.solvers,
                percent(r.headline),
                percent(r.glue_only),
                percent(r.solvers_as_task_code),
                percent(r.solvers_as_reused),
                percent(r.headline_type_closure),
                percent(i.frakes_terry.reuse_level),
                percent(i.frakes_terry.reference_share),
            );
        }
    }
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "Component reuse frequency (instances created; reached lines)"
    );
    for task in &report.tasks {
        for i in &task.implementations {
            let parts: Vec<String> = i
                .components
                .iter()
                .map(|c| format!("{} {} ({} lines)", c.name, c.frequency, c.lines))
                .collect();
            let _ = writeln!(
                out,
                "  {:<6} {:<14} {}",
                task.id,
                i.approach,
                parts.join(", ")
            );
        }
    }
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "Component rule (the paper's Table 1): C of its components by the marginal rule, and of all named components"
    );
    let _ = writeln!(
        out,
        "{:<6} {:<14} {:>6} {:>6} {:>9} {:>9} {:>6} {:>9}",
        "task", "approach", "C", "C all", "C/CGDT", "Call/..", "F xml", "F-xml/.."
    );
    for task in &report.tasks {
        for i in &task.implementations {
            let _ = writeln!(
                out,
                "{:<6} {:<14} {:>6} {:>6} {:>9} {:>9} {:>6} {:>9}",
                task.id,
                i.approach,
                i.component_lines.table1,
                i.component_lines.all,
                percent(i.ratios.component),
                percent(i.ratios.component_all),
                i.xml_reader_lines,
                percent(i.ratios.headline_without_xml_reader),
            );
        }
    }
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "Ordering of approaches under every rule (highest first)"
    );
    for task in &report.tasks {
        let _ = writeln!(out, "  {}", task.id);
        for ordering in &task.orderings {
            let _ = writeln!(out, "    {:<28} {}", ordering.rule, ordering.text());
        }
        for disagreement in &task.disagreements {
            let _ = writeln!(out, "    disagrees: {disagreement}");
        }
    }
    changes(&mut out, report);
    let _ = writeln!(out);
    let _ = writeln!(out, "Diagnostics: {}", report.diagnostics.len());
    for d in &report.diagnostics {
        let _ = writeln!(out, "  {d}");
    }
    out
}

/// The change costs, one row per change and approach, and what each needed outside the
/// implementation; nothing without configured changes.
fn changes(out: &mut String, report: &Report) {
    if report.changes.is_empty() {
        return;
    }
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "Change costs (G's code: lines and tokens added/deleted, files touched, tree XML elements added/deleted; outside the implementation, the lines `to` reaches and `from` does not)"
    );
    let _ = writeln!(
        out,
        "{:<20} {:<14} {:>11} {:>13} {:>5} {:>9} {:>6} {:>6} {:>6} {:>6}",
        "change", "approach", "lines +/-", "tokens +/-", "files", "xml +/-", "F", "T", "L", "D"
    );
    for change in &report.changes {
        for c in &change.implementations {
            let needed = c.needed.categories().map(|(_, items)| needed_lines(items));
            let _ = writeln!(
                out,
                "{:<20} {:<14} {:>11} {:>13} {:>5} {:>9} {:>6} {:>6} {:>6} {:>6}",
                change.label(),
                c.approach,
                format!("+{}/-{}", c.lines.added, c.lines.deleted),
                format!("+{}/-{}", c.tokens.added, c.tokens.deleted),
                c.files_touched,
                format!("+{}/-{}", c.xml_elements.added, c.xml_elements.deleted),
                needed[0],
                needed[1],
                needed[2],
                needed[3],
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reuse::report::SCHEMA_VERSION;

    #[test]
    fn empty_report_prints_headers() {
        let report = Report {
            schema_version: SCHEMA_VERSION,
            config: "reuse.toml".into(),
            tasks: Vec::new(),
            changes: Vec::new(),
            diagnostics: Vec::new(),
        };
        let text = text(&report);
        assert!(text.starts_with("Reuse analysis of reuse.toml"));
        assert!(!text.contains("Change costs"));
        assert!(text.contains("Diagnostics: 0"));
        assert_eq!(percent(Some(0.1234)), "12.3%");
        assert_eq!(percent(None), "-");
    }
}

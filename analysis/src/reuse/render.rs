//! Readable text tables of a [`Report`]: line counts, ratios and Frakes-Terry measures per
//! implementation, component reuse frequencies, the ordering of approaches under every rule
//! and where the rules disagree, then the diagnostics.

use std::fmt::Write;

use super::report::Report;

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
    let _ = writeln!(out);
    let _ = writeln!(out, "Diagnostics: {}", report.diagnostics.len());
    for d in &report.diagnostics {
        let _ = writeln!(out, "  {d}");
    }
    out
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
            diagnostics: Vec::new(),
        };
        let text = text(&report);
        assert!(text.starts_with("Reuse analysis of reuse.toml"));
        assert!(text.contains("Diagnostics: 0"));
        assert_eq!(percent(Some(0.1234)), "12.3%");
        assert_eq!(percent(None), "-");
    }
}

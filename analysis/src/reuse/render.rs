//! Readable text tables of a [`Report`]: line counts, ratios and Frakes-Terry measures per
//! implementation, component reuse frequencies, then the diagnostics.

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

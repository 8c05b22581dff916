//! The report's data files (`reports/data/`): every number REPORT.md shows, as JSON and as
//! CSV tables. Nothing in them depends on the run (no timings, dates or paths outside the
//! workspace), so two regenerations from one commit write identical files.

use std::fmt::Write;
use std::path::Path;

use anyhow::Context;
use serde::Serialize;

use super::Results;
use super::paper;

/// A CSV table built row by row (RFC 4180 quoting).
#[derive(Debug, Default)]
pub struct Csv {
    text: String,
}

impl Csv {
    /// A table with these column names.
    pub fn new(header: &[&str]) -> Csv {
        let mut csv = Csv::default();
        csv.row(header.iter().map(|h| h.to_string()));
        csv
    }

    /// Appends a row.
    pub fn row(&mut self, fields: impl IntoIterator<Item = String>) {
        let fields: Vec<String> = fields
            .into_iter()
            .map(|f| {
                if f.contains([',', '"', '\n']) {
                    format!("\"{}\"", f.replace('"', "\"\""))
                } else {
                    f
                }
            })
            .collect();
        let _ = writeln!(self.text, "{}", fields.join(","));
    }

    /// The table's text.
    pub fn text(&self) -> &str {
        &self.text
    }
}

/// A value or an empty field.
fn opt(v: Option<f64>) -> String {
    v.map_or_else(String::new, |v| v.to_string())
}

fn json(value: &impl Serialize) -> String {
    serde_json::to_string_pretty(value).expect("the report's data serialize") + "\n"
}

/// Every data file: its name under `data/` and its text.
pub fn files(results: &Results) -> Vec<(String, String)> {
    let figures = &results.figures;
    let mut out = vec![
        ("reuse.json".to_string(), json(figures)),
        ("success.json".to_string(), json(&results.success)),
        ("agreement.json".to_string(), json(&results.agreement)),
        ("task_metrics.json".to_string(), json(&results.task_metrics)),
        ("sweep.json".to_string(), json(&results.plan)),
    ];
    let mut episodes = String::new();
    for e in &results.episodes {
        // The decisions as `harness run` gives them (a long trace as its count and digest):
        // the agreement they make is in agreement.json.
        let mut record = serde_json::to_value(e).expect("episodes serialize");
        record["decisions"] = tasks::runner::decisions_json(&e.decisions);
        episodes.push_str(&record.to_string());
        episodes.push('\n');
    }
    out.push(("episodes.jsonl".to_string(), episodes));
    if !figures.changes.is_empty() {
        out.push((
            "change_costs.csv".to_string(),
            super::change_costs::csv(results),
        ));
        out.push((
            "change_needed.csv".to_string(),
            super::change_costs::needed_csv(results),
        ));
    }

    let mut new_code = Csv::new(&[
        "task",
        "approach",
        "G",
        "G+D",
        "D",
        "G_tokens",
        "G+D_tokens",
        "D_tokens",
        "I",
        "I_tokens",
        "G_copied_tokens",
        "G_copied_share",
    ]);
    let mut loc = Csv::new(&[
        "task",
        "approach",
        "F",
        "G",
        "D",
        "T",
        "L",
        "C_table1",
        "C_all",
        "C_table1_module",
        "C_all_module",
        "F_xml_reader",
        "I",
    ]);
    let mut frequency = Csv::new(&[
        "task",
        "approach",
        "component",
        "table1",
        "frequency",
        "lines",
        "module_lines",
    ]);
    let mut rules = Csv::new(&[
        "task",
        "approach",
        "rule",
        "numerator",
        "denominator",
        "value",
    ]);
    let mut orderings = Csv::new(&["task", "rule", "ordering", "tie_rule_ordering"]);
    let mut table1 = Csv::new(&[
        "task",
        "approach",
        "paper_components",
        "paper_ratio",
        "our_components",
        "our_component_ratio",
        "our_headline_ratio",
    ]);
    for t in &figures.tasks {
        for i in &t.implementations {
            let l = &i.lines;
            let row = |v: &[String]| {
                [t.id.clone(), i.approach.clone()]
                    .into_iter()
                    .chain(v.iter().cloned())
                    .collect::<Vec<String>>()
            };
            new_code.row(row(&[
                i.new_code.glue.to_string(),
                i.new_code.glue_and_domain.to_string(),
                l.domain.to_string(),
                i.new_code.glue_tokens.to_string(),
                i.new_code.glue_and_domain_tokens.to_string(),
                i.tokens.domain.to_string(),
                l.interface.to_string(),
                i.tokens.interface.to_string(),
                i.clones.tokens.to_string(),
                opt(i.clones.share),
            ]));
            loc.row(row(&[
                l.framework.to_string(),
                l.glue.to_string(),
                l.domain.to_string(),
                l.skills.to_string(),
                l.solvers.to_string(),
                i.component_lines.table1.to_string(),
                i.component_lines.all.to_string(),
                i.component_lines.table1_module.to_string(),
                i.component_lines.all_module.to_string(),
                i.xml_reader_lines.to_string(),
                l.interface.to_string(),
            ]));
            for c in &i.components {
                frequency.row(row(&[
                    c.name.clone(),
                    c.table1.to_string(),
                    c.frequency.to_string(),
                    c.lines.to_string(),
                    c.module_lines.to_string(),
                ]));
            }
            for r in &i.rules {
                rules.row(row(&[
                    r.rule.clone(),
                    r.numerator.to_string(),
                    r.denominator.to_string(),
                    opt(r.value),
                ]));
            }
            let paper = paper::table1(&i.approach, &t.id);
            table1.row(row(&[
                paper.map_or_else(String::new, |p| p.0.to_string()),
                opt(paper.map(|p| p.1)),
                super::markdown::table1_components(i),
                opt(i.rule("component")),
                opt(i.rule("headline")),
            ]));
        }
        for o in &t.orderings {
            orderings.row([
                t.id.clone(),
                o.rule.clone(),
                o.text.clone(),
                o.ties_text.clone(),
            ]);
        }
    }
    for approach in figures.approaches() {
        let paper = paper::column(&approach);
        table1.row([
            "average".to_string(),
            approach.clone(),
            String::new(),
            opt(paper.map(|p| p.average)),
            String::new(),
            opt(figures.mean(&approach, "component")),
            opt(figures.mean(&approach, "headline")),
        ]);
    }
    let mut success = Csv::new(&[
        "task",
        "approach",
        "episodes",
        "successes",
        "success_rate",
        "ci_low",
        "ci_high",
        "mean_sim_time",
        "collisions",
        "episodes_with_collision",
        "failed_seeds",
    ]);
    for r in &results.success {
        let seeds: Vec<String> = r.failed_seeds.iter().map(u64::to_string).collect();
        success.row([
            r.task.clone(),
            r.approach.clone(),
            r.episodes.to_string(),
            r.successes.to_string(),
            r.success_rate.to_string(),
            r.ci_low.to_string(),
            r.ci_high.to_string(),
            r.mean_sim_time.to_string(),
            r.collisions.to_string(),
            r.episodes_with_collision.to_string(),
            seeds.join(" "),
        ]);
    }
    let mut metrics = Csv::new(&["task", "approach", "metric", "n", "mean", "min", "max"]);
    for m in &results.task_metrics.metrics {
        let s = &m.summary;
        metrics.row([
            m.task.clone(),
            m.approach.clone(),
            m.metric.clone(),
            s.n.to_string(),
            s.mean.to_string(),
            s.min.to_string(),
            s.max.to_string(),
        ]);
    }
    for c in &results.task_metrics.comparisons {
        let s = c.summary.as_ref();
        metrics.row([
            c.task.clone(),
            c.approach.clone(),
            c.ratio_of.clone(),
            s.map_or(0, |s| s.n).to_string(),
            opt(s.map(|s| s.mean)),
            opt(s.map(|s| s.min)),
            opt(s.map(|s| s.max)),
        ]);
    }
    for (name, csv) in [
        ("new_code.csv", new_code),
        ("loc.csv", loc),
        ("frequency.csv", frequency),
        ("rules.csv", rules),
        ("orderings.csv", orderings),
        ("table1.csv", table1),
        ("success.csv", success),
        ("task_metrics.csv", metrics),
    ] {
        out.push((name.to_string(), csv.text().to_string()));
    }
    out
}

/// Writes `files` under `dir`, creating it.
pub fn write(dir: &Path, files: &[(String, String)]) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    for (name, text) in files {
        let path = dir.join(name);
        std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_quotes_what_needs_it() {
        let mut csv = Csv::new(&["a", "b"]);
        csv.row(["x, y".to_string(), "say \"hi\"".to_string()]);
        assert_eq!(csv.text(), "a,b\n\"x, y\",\"say \"\"hi\"\"\"\n");
    }
}

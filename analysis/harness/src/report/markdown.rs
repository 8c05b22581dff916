//! `reports/REPORT.md`: the report's text, every figure taken from [`Results`] (the same
//! values the data files hold), in this order: new code per task and approach and what each
//! ratio measures, how to read the report, the method, Table 1 beside the paper's values,
//! reuse frequency (Figure 17), lines by category (Figure 18), the sensitivity table, success
//! rates, the decision agreement, task metrics, the cost of a change (when changes are
//! configured), framework changes, differences from the paper, threats to validity and the
//! analyzer's diagnostics.

use std::fmt::Write;

use analysis::reuse::diagnostics::Severity;

use super::Results;
use super::figures::{ImplementationFigures, TaskFigures};
use super::task_metrics::{COMPARISONS, ComparisonRow};
use super::{agreement, change_costs, paper, plots};

/// A ratio as the paper prints it (three decimals), `-` without a value.
fn r3(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |v| format!("{v:.3}"))
}

fn percent(v: f64) -> String {
    format!("{:.1}%", v * 100.0)
}

/// Counts ordered from the smallest up under the tie rule: `a (3) < b (5) ~ c (5)`, where
/// `<` is a difference of more than 10% of the smaller value and `~` a tie.
fn ascending(mut counts: Vec<(String, usize)>) -> String {
    counts.sort_by(|x, y| x.1.cmp(&y.1).then_with(|| x.0.cmp(&y.0)));
    let fractions: Vec<(String, (usize, usize))> = counts
        .iter()
        .map(|(name, n)| (format!("{name} ({n})"), (*n, 1)))
        .collect();
    let groups = analysis::reuse::ordering::tie_groups(&fractions);
    let ranks: Vec<String> = groups.iter().map(|g| g.join(" ~ ")).collect();
    ranks.join(" < ")
}

/// A Markdown table: the header, an alignment per column (`l` left, `r` right), the rows.
struct Table {
    text: String,
}

impl Table {
    fn new<S: AsRef<str>>(header: &[S], align: &str) -> Table {
        let names: Vec<&str> = header.iter().map(AsRef::as_ref).collect();
        let rule: String = align
            .chars()
            .map(|a| if a == 'r' { "---:|" } else { "---|" })
            .collect();
        Table {
            text: format!("| {} |\n|{rule}\n", names.join(" | ")),
        }
    }

    fn row(&mut self, cells: impl IntoIterator<Item = String>) {
        let cells: Vec<String> = cells.into_iter().collect();
        let _ = writeln!(self.text, "| {} |", cells.join(" | "));
    }

    /// Writes the table and a blank line.
    fn write(self, out: &mut String) {
        let _ = writeln!(out, "{}", self.text);
    }
}

/// A chart of `reports/figures/`: the PNG shown, the SVG linked.
fn chart(out: &mut String, what: &str, stem: &str) {
    let _ = writeln!(
        out,
        "![{what}](figures/{stem}.png)\n\n([SVG](figures/{stem}.svg))\n"
    );
}

/// A second-level heading and the blank line after it.
fn heading(out: &mut String, title: &str) {
    let _ = writeln!(out, "## {title}\n");
}

/// The Table 1 components an implementation instantiates, with their instance counts.
pub fn table1_components(i: &ImplementationFigures) -> String {
    let used: Vec<String> = i
        .components
        .iter()
        .filter(|c| c.table1 && c.frequency > 0)
        .map(|c| format!("{} x{}", c.name, c.frequency))
        .collect();
    if used.is_empty() {
        "none".to_string()
    } else {
        used.join(", ")
    }
}

/// What each rule of the analyzer is, in the report's words.
fn rule_meaning(rule: &str) -> &'static str {
    match rule {
        "component" => {
            "C / (C + G + D + T), C of the paper's components by the marginal rule (Table 1)"
        }
        "component_all" => "C / (C + G + D + T), C of all named components, marginal rule",
        "component_module" => "C / (C + G + D + T), C of the paper's components by the module rule",
        "headline" => "F / (F + G + D + T), every framework line reached",
        "glue_only" => "F / (F + G)",
        "solvers_as_task_code" => "F / (F + G + D + T + L)",
        "solvers_as_reused" => "(F + L) / (F + G + D + T + L)",
        "headline_type_closure" => "the headline with the coarse type closure",
        "headline_without_xml_reader" => "the headline without the tree XML reader in F",
        "reuse_level" => "Frakes-Terry reuse level: framework items / items reached",
        "reference_share" => "Frakes-Terry reference share: framework references / references",
        _ => "",
    }
}

/// The whole REPORT.md.
pub fn report(results: &Results) -> String {
    let mut out = String::new();
    header(&mut out, results);
    new_code(&mut out, results);
    how_to_read(&mut out);
    method(&mut out, results);
    table1(&mut out, results);
    frequency(&mut out, results);
    loc(&mut out, results);
    sensitivity(&mut out, results);
    success(&mut out, results);
    agreement(&mut out, results);
    task_metrics(&mut out, results);
    change_cost(&mut out, results);
    framework_changes(&mut out, results);
    differences(&mut out, results);
    threats(&mut out, results);
    diagnostics(&mut out, results);
    out
}

fn tasks_sentence(results: &Results) -> String {
    let covered: Vec<String> = results
        .figures
        .tasks
        .iter()
        .map(|t| format!("{} ({})", t.id, t.name))
        .collect();
    let missing: Vec<String> = tasks::Task::ALL
        .iter()
        .map(tasks::Task::to_string)
        .filter(|id| !results.figures.tasks.iter().any(|t| &t.id == id))
        .collect();
    let paper = results.figures.paper_tasks().count();
    let beyond = covered.len() - paper;
    let mut s = format!(
        "Tasks covered: {} ({paper} of the paper's four{}).",
        covered.join(", "),
        if beyond == 0 {
            String::new()
        } else {
            format!(", and {beyond} beyond them, left out of every figure set beside the paper's")
        }
    );
    if !missing.is_empty() {
        let _ = write!(
            s,
            " Not implemented yet, so absent from every table: {}; the report includes a task \
             as soon as its implementations exist.",
            missing.join(", ")
        );
    }
    s
}

fn header(out: &mut String, results: &Results) {
    let plan = &results.plan;
    let _ = writeln!(out, "# Reuse report\n");
    let _ = writeln!(
        out,
        "Generated by `cargo run --release` (the harness's `report` command) from the code of \
         this commit. The success rates come from running every implementation on the \
         simulated robot over seeds {}..{}, the reuse figures from the analyzer reading the \
         sources as `reuse.toml` describes them. Every number here is in `data/` (JSON and \
         CSV); the only numbers not computed are the paper's published values, marked as the \
         paper's.\n",
        plan.seeds.start, plan.seeds.end
    );
    let _ = writeln!(out, "{}\n", tasks_sentence(results));
}

fn new_code(out: &mut String, results: &Results) {
    heading(out, "What a developer had to write");
    let _ = writeln!(
        out,
        "New code is the lines the task's developer wrote: G, the implementation's own files \
         and tree XML, and G + D with the task's domain file, which the three implementations \
         of a task share. It does not depend on how large a framework is.\n"
    );
    let mut table = Table::new(
        &[
            "task",
            "approach",
            "G lines",
            "G tokens",
            "D lines",
            "D tokens",
            "G + D lines",
            "G + D tokens",
            "I lines",
            "I tokens",
            "G copied (tokens)",
        ],
        "llrrrrrrrrr",
    );
    for t in &results.figures.tasks {
        for i in &t.implementations {
            table.row([
                t.id.clone(),
                i.approach.clone(),
                i.new_code.glue.to_string(),
                i.new_code.glue_tokens.to_string(),
                i.lines.domain.to_string(),
                i.tokens.domain.to_string(),
                i.new_code.glue_and_domain.to_string(),
                i.new_code.glue_and_domain_tokens.to_string(),
                i.lines.interface.to_string(),
                i.tokens.interface.to_string(),
                format!(
                    "{} ({})",
                    i.clones.tokens,
                    i.clones.share.map_or_else(|| "-".to_string(), percent)
                ),
            ]);
        }
    }
    table.write(out);
    let _ = writeln!(
        out,
        "G counts lines and tokens: the implementation's Rust tokens (comments and tests left \
         out; `::` or `=>` is one token, a bracket pair two) and its tree XML's elements and \
         attributes, so that line breaking, a matter of style, does not decide it. I is the \
         message, service and action type definitions (what ROS 2 keeps in .msg, .srv and \
         .action files), shown beside G and not in it. G copied is reuse by copy: the part of \
         G in tokens that is a clone (six or more lines with the same normalized tokens) of \
         code in another task's implementation under the same approach, what the framework \
         did not manage to package.\n"
    );
    let _ = writeln!(
        out,
        "Least glue first, under the tie rule (docs/metrics.md: an approach comes before \
         another only when the difference exceeds 10% of the smaller value, `~` is a tie):\n"
    );
    for t in &results.figures.tasks {
        let by = |value: &dyn Fn(&ImplementationFigures) -> usize| {
            ascending(
                t.implementations
                    .iter()
                    .map(|i| (i.approach.clone(), value(i)))
                    .collect(),
            )
        };
        let _ = writeln!(
            out,
            "- {}: G in tokens {}; in lines {}; G + D in tokens {}.",
            t.id,
            by(&|i| i.new_code.glue_tokens),
            by(&|i| i.new_code.glue),
            by(&|i| i.new_code.glue_and_domain_tokens),
        );
    }
    let _ = writeln!(out, "\nWhat each ratio measures:\n");
    let named: Vec<String> = results
        .figures
        .approaches()
        .iter()
        .map(|a| {
            let mut names: Vec<&str> = Vec::new();
            for i in results
                .figures
                .tasks
                .iter()
                .filter_map(|t| t.implementation(a))
            {
                for c in i.components.iter().filter(|c| c.table1) {
                    if !names.contains(&c.name.as_str()) {
                        names.push(&c.name);
                    }
                }
            }
            format!("{a}: {}", names.join(", "))
        })
        .collect();
    let _ = writeln!(
        out,
        "- **The component rule** (the paper's Table 1), C / (C + G + D + T): C is, by the \
         marginal rule, the framework lines the implementation reaches only through its \
         instances of the paper's components ({}): F less what it reaches once those \
         instances are removed. Where a line sits in the framework does not change it; how \
         much code the components bring does.",
        named.join("; ")
    );
    for t in &results.figures.tasks {
        let parts: Vec<String> = t
            .implementations
            .iter()
            .map(|i| {
                format!(
                    "{} C = {} lines (module rule {}) against G + D + T = {}",
                    i.approach,
                    i.component_lines.table1,
                    i.component_lines.table1_module,
                    i.lines.glue + i.lines.domain + i.lines.skills
                )
            })
            .collect();
        let _ = writeln!(out, "  On {}: {}.", t.id, parts.join("; "));
    }
    let _ = writeln!(
        out,
        "- **The reachability ratio** (the headline), F / (F + G + D + T): F is every framework \
         line the implementation reaches, engine, tree loading and transport included. It grows \
         with the size of the framework's engine even when the task code stays small."
    );
    for t in &results.figures.tasks {
        let parts: Vec<String> = t
            .implementations
            .iter()
            .map(|i| {
                format!(
                    "{} {} (F = {} for G = {})",
                    i.approach,
                    r3(i.rule("headline")),
                    i.lines.framework,
                    i.lines.glue
                )
            })
            .collect();
        let _ = writeln!(out, "  On {}: {}.", t.id, parts.join("; "));
    }
    let _ = writeln!(
        out,
        "- **The variants** (the sensitivity table below) move the solvers L between task code \
         and reused code, drop the domain and skills from the denominator, count whole types \
         instead of reached functions, or count items and references instead of lines \
         (Frakes-Terry). The ordering of the approaches is given under each.\n"
    );
}

fn how_to_read(out: &mut String) {
    heading(out, "How to read this report");
    let _ = writeln!(
        out,
        "- Compare the approaches within a task, by new code first: it is what a developer \
         wrote. Then the ratios, each read with what it counts (above).\n\
         - Ratios are fractions between 0 and 1, printed with three decimals as in the \
         paper's Table 1; `-` means the denominator is zero.\n\
         - An ordering `a > b ~ c` ranks the approaches from the highest value down under the \
         tie rule: `>` only where the difference exceeds 10% of the smaller value, `~` a \
         tie. The exact orderings (every difference counts) are in `data/orderings.csv`.\n\
         - Success rates say whether each implementation achieves its task (each failing \
         seed comes with the command that replays it); whether the three of a task do the same \
         job, decision by decision, the decision agreement says.\n\
         - The paper's values come from its own C++/ROS implementations; ours from the Rust \
         frameworks and tasks of this workspace, measured by the same definitions where the \
         paper gives them (section \"Where our figures differ from the paper's\").\n"
    );
}

fn method(out: &mut String, results: &Results) {
    heading(out, "Method");
    let _ = writeln!(
        out,
        "The analyzer reads Rust sources (syn) and tree XML; it never builds or runs what it \
         measures. For an implementation I of task T under approach P it counts, in tokei code \
         lines (no blanks, no comments) of rustfmt-formatted code:\n\n\
         - **G**, glue: I's own files and the tree XML it loads;\n\
         - **D**, task domain: the task's `domain.rs`, shared by its three implementations;\n\
         - **T**, technical algorithms: what I and D reach in `planning::skills`;\n\
         - **L**, solvers: what I and D reach in `planning::solvers` (treated like the \
         third-party planners of the paper, so outside the headline);\n\
         - **F**, framework reuse: what I reaches in P's framework crates;\n\
         - **C**, the part of F that the named components bring: F less what I reaches \
         once their instances are removed (the marginal rule);\n\
         - **I**, interface definitions: the message, service and action types in I's \
         files, beside G and not in it.\n\n\
         G, D and I are also counted in tokens (`docs/metrics.md`).\n\n\
         Reachability works at function granularity: an item counts when a path names it, a \
         method when it is called by name on a reached type, a trait method's implementations \
         for the types that are constructed; registering a node builder reaches nothing until \
         the implementation uses the registered name in code or XML; a macro reaches the items \
         its body names; a script in tree XML reaches the script engine. Each item counts once. \
         Excluded: the simulator, the ROS bridge and the scenarios (environment), the runner's \
         interface, external crates and std, tests, benches and examples.\n\n\
         Reuse frequency counts the instances of a component an implementation creates: \
         constructor calls, node elements in tree XML, publisher, subscription, service, \
         client, timer and action creations (not each publish or call), each `impl \
         Sensor`/`Planner`/`Actor` as one S/P/A node, and each paradigm composition.\n"
    );
    let _ = writeln!(
        out,
        "The sweep runs the {} approaches on {} task(s) over seeds {}..{} ({} episodes), \
         in-process and deterministic: the same task, approach and seed give the same episode \
         bit for bit, whatever the number of parallel jobs. Each episode is judged from the \
         simulator's ground truth (the task's goal, the time limit, any collision).\n",
        results.plan.approaches.len(),
        results.plan.tasks.len(),
        results.plan.seeds.start,
        results.plan.seeds.end,
        results.episodes.len()
    );
}

/// Per approach, the names of its Table 1 components, in the order they first appear.
fn table1_sets(results: &Results) -> Vec<(String, Vec<String>)> {
    results
        .figures
        .approaches()
        .iter()
        .map(|a| {
            let mut names: Vec<String> = Vec::new();
            for i in results
                .figures
                .tasks
                .iter()
                .filter_map(|t| t.implementation(a))
            {
                for c in i.components.iter().filter(|c| c.table1) {
                    if !names.contains(&c.name) {
                        names.push(c.name.clone());
                    }
                }
            }
            (a.clone(), names)
        })
        .collect()
}

fn table1(out: &mut String, results: &Results) {
    let figures = &results.figures;
    heading(out, "Table 1: the paper's rule beside the paper's values");
    let _ = writeln!(
        out,
        "The component rule C / (C + G + D + T) is the analogue of the paper's LOC reuse \
         ratio, with C by the marginal rule (`docs/metrics.md`): the framework lines an \
         implementation reaches only through its instances of the paper's components. The \
         module rule, C as the reached lines of the modules configured as the components', is \
         beside it, and the headline reachability ratio for contrast. The paper's columns are \
         its published values (ROS for topic-service).\n"
    );
    let _ = writeln!(out, "The component sets, ours beside the paper's:\n");
    let mut sets = Table::new(&["approach", "paper", "ours"], "lll");
    for (approach, names) in table1_sets(results) {
        let paper: Vec<&str> = (1..=4)
            .filter_map(|k| paper::table1(&approach, &format!("t{k}")).map(|p| p.0))
            .fold(Vec::new(), |mut v, p| {
                if !v.contains(&p) {
                    v.push(p);
                }
                v
            });
        sets.row([approach.clone(), paper.join(" or "), names.join(", ")]);
    }
    sets.write(out);
    let _ = writeln!(
        out,
        "T/S is the paper's topics and services; timers and actions keep their own rows in \
         the frequency table and count in the all-components variant. Seq and Fal are \
         Sequence and Fallback. The paper's structures (section 5.3.1, definitions 12-14) \
         include their sensing, planning and acting nodes, so ours count the S/P/A nodes with \
         them. The paper names per task the components that task uses; ours is one set per \
         approach, of which each task's instances are listed.\n"
    );
    let mut table = Table::new(
        &[
            "task",
            "approach",
            "paper: components",
            "paper: ratio",
            "ours: components (instances)",
            "ours: component rule",
            "ours: module rule",
            "ours: headline",
        ],
        "lllrlrrr",
    );
    for t in &figures.tasks {
        for i in &t.implementations {
            let paper = paper::table1(&i.approach, &t.id);
            table.row([
                t.id.clone(),
                i.approach.clone(),
                paper.map_or("-", |p| p.0).to_string(),
                r3(paper.map(|p| p.1)),
                table1_components(i),
                r3(i.rule("component")),
                r3(i.rule("component_module")),
                r3(i.rule("headline")),
            ]);
        }
    }
    let n = figures.paper_tasks().count();
    for approach in figures.approaches() {
        let paper = paper::column(&approach);
        table.row([
            "average".to_string(),
            approach.clone(),
            paper.map_or("-", |_| "over 4 tasks").to_string(),
            r3(paper.map(|p| p.average)),
            format!("over {n} task(s)"),
            r3(figures.mean(&approach, "component")),
            r3(figures.mean(&approach, "component_module")),
            r3(figures.mean(&approach, "headline")),
        ]);
    }
    table.write(out);
    table1_explained(out, results);
    chart(
        out,
        "the Table 1 rule per task and approach, the paper's values marked",
        plots::TABLE1_RULE,
    );
    chart(
        out,
        "the headline ratio per task and approach",
        plots::HEADLINE,
    );
}

/// How the marginal rule's C differs from the module rule's, with the figures.
fn table1_explained(out: &mut String, results: &Results) {
    let _ = writeln!(
        out,
        "How the two rules' C differ (lines, marginal against module rule):\n"
    );
    for t in &results.figures.tasks {
        let parts: Vec<String> = t
            .implementations
            .iter()
            .map(|i| {
                format!(
                    "{} {} against {}",
                    i.approach, i.component_lines.table1, i.component_lines.table1_module
                )
            })
            .collect();
        let _ = writeln!(out, "- {}: {}.", t.id, parts.join("; "));
    }
    let _ = writeln!(
        out,
        "\nThe module rule counts the reached lines of the modules configured as a \
         component's, so moving code between modules moves C: Sequence and Fallback share \
         their tick in `baselines/classical_bt/src/controls/in_order.rs`, outside the \
         modules named for them, and it left their C. The marginal rule removes the instances (tree XML elements, \
         constructor and creation calls, nodes built by a registered id) and reaches again: \
         what is no longer reached is what the components brought, wherever it sits, \
         including the engine code only they call (the shared tick, a structure's routing, the \
         script engine a script node opens). It leaves out what the implementation reaches anyway: a \
         type the implementation names keeps its methods called by name (a publisher's \
         `publish` on a field of type `Publisher`), and the engine every tree uses stays in \
         F. So the marginal C is larger than the module rule's where components pull engine \
         code that only they use, and smaller where their modules hold code the \
         implementation reaches by other paths.\n"
    );
}

fn frequency(out: &mut String, results: &Results) {
    let figures = &results.figures;
    heading(out, "Reuse frequency (the paper's Figure 17)");
    let _ = writeln!(
        out,
        "Instances of each framework component an implementation creates. The paper's Figure \
         17a counted ROS functional packages (ROSPlan, SARSOP, ...); we count the frameworks' \
         components for all three approaches alike. Components marked * are those of the \
         paper's Table 1.\n"
    );
    chart(
        out,
        "reuse frequency per component, task and approach",
        plots::FREQUENCY,
    );
    let components = figures.components();
    for approach in figures.approaches() {
        let Some(components) = components.get(&approach) else {
            continue;
        };
        let _ = writeln!(out, "**{approach}**\n");
        let ids: Vec<&str> = figures.tasks.iter().map(|t| t.id.as_str()).collect();
        let header: Vec<&str> = std::iter::once("component").chain(ids).collect();
        let mut table = Table::new(&header, &format!("l{}", "r".repeat(header.len() - 1)));
        for name in components.iter().cloned() {
            let mut table1 = false;
            let cells: Vec<String> = figures
                .tasks
                .iter()
                .map(|t| {
                    t.implementation(&approach)
                        .and_then(|i| i.components.iter().find(|c| c.name == name))
                        .map_or_else(
                            || "-".to_string(),
                            |c| {
                                table1 |= c.table1;
                                c.frequency.to_string()
                            },
                        )
                })
                .collect();
            let mark = if table1 { "*" } else { "" };
            table.row(std::iter::once(format!("{name}{mark}")).chain(cells));
        }
        table.write(out);
        let _ = writeln!(
            out,
            "C_k of each component, in lines: marginal rule (module rule)\n"
        );
        let mut lines = Table::new(&header, &format!("l{}", "r".repeat(header.len() - 1)));
        for name in components.iter() {
            let cells: Vec<String> = figures
                .tasks
                .iter()
                .map(|t| {
                    t.implementation(&approach)
                        .and_then(|i| i.components.iter().find(|c| &c.name == name))
                        .map_or_else(
                            || "-".to_string(),
                            |c| format!("{} ({})", c.lines, c.module_lines),
                        )
                })
                .collect();
            lines.row(std::iter::once(name.clone()).chain(cells));
        }
        lines.write(out);
    }
}

fn loc(out: &mut String, results: &Results) {
    heading(out, "Lines of code by category (the paper's Figure 18)");
    let mut table = Table::new(
        &[
            "task",
            "approach",
            "F",
            "of which C (Table 1)",
            "of which C (all named)",
            "C (Table 1, module rule)",
            "of which XML reader",
            "G",
            "I",
            "D",
            "T",
            "L",
        ],
        "llrrrrrrrrrr",
    );
    for t in &results.figures.tasks {
        for i in &t.implementations {
            let l = &i.lines;
            let counts = [
                l.framework,
                i.component_lines.table1,
                i.component_lines.all,
                i.component_lines.table1_module,
                i.xml_reader_lines,
                l.glue,
                l.interface,
                l.domain,
                l.skills,
                l.solvers,
            ];
            table.row(
                [t.id.clone(), i.approach.clone()]
                    .into_iter()
                    .chain(counts.iter().map(usize::to_string)),
            );
        }
    }
    table.write(out);
    chart(out, "code lines by category, stacked", plots::LOC);
}

fn rule_cell(i: Option<&ImplementationFigures>, rule: &str) -> String {
    i.and_then(|i| i.rules.iter().find(|r| r.rule == rule))
        .map_or_else(
            || "-".to_string(),
            |r| format!("{} ({}/{})", r3(r.value), r.numerator, r.denominator),
        )
}

fn sensitivity(out: &mut String, results: &Results) {
    heading(out, "Sensitivity: every rule and the ordering under it");
    let _ = writeln!(
        out,
        "Each rule's value with its fraction, and the ordering of the approaches under it by \
         the tie rule (`~`: within 10% of the smaller value; the exact orderings are in \
         `data/orderings.csv`).\n"
    );
    let approaches = results.figures.approaches();
    for t in &results.figures.tasks {
        let _ = writeln!(out, "**{}, {}**\n", t.id, t.name);
        let header: Vec<&str> = ["rule", "what it is"]
            .into_iter()
            .chain(approaches.iter().map(String::as_str))
            .chain(["ordering"])
            .collect();
        let mut table = Table::new(&header, &format!("ll{}l", "r".repeat(approaches.len())));
        for o in &t.orderings {
            let cells = approaches
                .iter()
                .map(|a| rule_cell(t.implementation(a), &o.rule));
            table.row(
                [format!("`{}`", o.rule), rule_meaning(&o.rule).to_string()]
                    .into_iter()
                    .chain(cells)
                    .chain([o.ties_text.clone()]),
            );
        }
        table.write(out);
        if t.disagreements.is_empty() {
            let _ = writeln!(
                out,
                "Under the tie rule every rule orders the approaches as Table 1 does.\n"
            );
        } else {
            let _ = writeln!(
                out,
                "Where a rule orders the approaches otherwise than Table 1 under the tie rule, \
                 and why:\n"
            );
            for d in &t.disagreements {
                let _ = writeln!(out, "- {d}");
            }
            let _ = writeln!(out);
        }
    }
}

fn success(out: &mut String, results: &Results) {
    heading(out, "Success rates");
    let _ = writeln!(
        out,
        "Success rate over seeds {}..{} with its Wilson 95% interval; mean simulated time over \
         all episodes.\n",
        results.plan.seeds.start, results.plan.seeds.end
    );
    let mut table = Table::new(
        &[
            "task",
            "approach",
            "episodes",
            "successes",
            "rate",
            "95% interval",
            "mean sim time",
            "collisions",
            "failing seeds",
        ],
        "llrrrlrrl",
    );
    for r in &results.success {
        let seeds: Vec<String> = r.failed_seeds.iter().map(u64::to_string).collect();
        table.row([
            r.task.clone(),
            r.approach.clone(),
            r.episodes.to_string(),
            r.successes.to_string(),
            percent(r.success_rate),
            format!("[{}, {}]", percent(r.ci_low), percent(r.ci_high)),
            format!("{:.1} s", r.mean_sim_time),
            r.collisions.to_string(),
            if seeds.is_empty() {
                "none".to_string()
            } else {
                seeds.join(" ")
            },
        ]);
    }
    table.write(out);
    chart(out, "success rates with their intervals", plots::SUCCESS);
    let _ = writeln!(
        out,
        "The robot's ground-truth path under each approach on seed {}:\n",
        results.plan.seeds.start
    );
    for task in &results.plan.tasks {
        chart(
            out,
            &format!("{task}: the three approaches' paths"),
            &plots::trajectory_stem(task),
        );
    }
    let failures: Vec<_> = results
        .success
        .iter()
        .flat_map(|r| r.failures.iter().map(move |f| (r, f)))
        .collect();
    if failures.is_empty() {
        let _ = writeln!(out, "No episode failed.\n");
    } else {
        let _ = writeln!(out, "Failing episodes and the command that replays each:\n");
        for (r, f) in failures {
            let _ = writeln!(
                out,
                "- {} {} seed {}: {} (`{}`)",
                r.task, r.approach, f.seed, f.reason, f.command
            );
        }
        let _ = writeln!(out);
    }
}

fn agreement(out: &mut String, results: &Results) {
    heading(
        out,
        "Do the implementations do the same job? Decision agreement",
    );
    let _ = writeln!(
        out,
        "Per task, the seeds of {}..{} on which the three implementations take the same \
         decisions (the decision trace: plans, dispatched and finished operators, looks, \
         reactive rules firing and releasing, moves), in the same order, each within one \
         control period of the classical-bt implementation's, or within the lag a task \
         bounds for a reason inherent to a framework (`tasks::decision_lag` says why: {}); \
         on the others, the time of the first decision that parts and the approach that \
         parts first.\n",
        results.plan.seeds.start,
        results.plan.seeds.end,
        agreement::named_lags(&results.plan).join(", ")
    );
    let mut table = Table::new(
        &[
            "task",
            "seeds",
            "identical",
            "share",
            "first divergence on the others",
        ],
        "lrrrl",
    );
    for r in &results.agreement {
        let parted: Vec<String> = r
            .parted
            .iter()
            .map(|p| format!("seed {}: {} at {:.1} s", p.seed, p.approach, p.time))
            .collect();
        table.row([
            r.task.clone(),
            r.seeds.to_string(),
            r.identical.to_string(),
            percent(r.share),
            if parted.is_empty() {
                "none".to_string()
            } else {
                parted.join("; ")
            },
        ]);
    }
    table.write(out);
}

/// One comparison's result in words: the mean ratio with its 95% interval over the
/// episodes, the median, and on how many episodes it is below 1.
fn comparison_in_words(out: &mut String, c: &ComparisonRow) {
    let (Some(s), Some(median)) = (c.summary.as_ref(), c.median) else {
        let _ = writeln!(out, "- {} {}: no episode to compare.", c.task, c.approach);
        return;
    };
    let interval = c.interval.map_or(String::new(), |(lo, hi)| {
        format!(" (95% interval of the mean {lo:.3} to {hi:.3})")
    });
    let verdict = match c.interval {
        Some((_, hi)) if hi < 1.0 => "below 1 beyond the interval",
        Some((lo, _)) if lo > 1.0 => "above 1 beyond the interval",
        _ => "not told apart from 1 by the interval",
    };
    let _ = writeln!(
        out,
        "- {} {}, {}: mean ratio {:.3}{interval}, median {median:.3}, below 1 on {} of {} \
         episodes; the mean is {verdict}.",
        c.task, c.approach, c.label, s.mean, c.below_one, s.n
    );
}

fn task_metrics(out: &mut String, results: &Results) {
    let m = &results.task_metrics;
    heading(out, "Task metrics");
    let _ = writeln!(
        out,
        "From each episode's metrics, over the successful episodes only.\n"
    );
    for c in COMPARISONS
        .iter()
        .filter(|c| m.comparisons.iter().any(|r| r.task == c.task))
    {
        let _ = writeln!(out, "{} ({}): {}\n", c.task, c.label, c.note);
    }
    if !m.comparisons.is_empty() {
        let mut table = Table::new(
            &[
                "task",
                "approach",
                "comparison",
                "ratio of",
                "episodes",
                "mean",
                "min",
                "max",
            ],
            "llllrrrr",
        );
        for c in &m.comparisons {
            let s = c.summary.as_ref();
            table.row([
                c.task.clone(),
                c.approach.clone(),
                c.label.clone(),
                format!("`{}`", c.ratio_of),
                s.map_or(0, |s| s.n).to_string(),
                r3(s.map(|s| s.mean)),
                r3(s.map(|s| s.min)),
                r3(s.map(|s| s.max)),
            ]);
        }
        table.write(out);
        for c in &m.comparisons {
            comparison_in_words(out, c);
        }
        let _ = writeln!(out);
    }
    let _ = writeln!(out, "Every numeric metric the episodes report:\n");
    let mut table = Table::new(
        &[
            "task", "approach", "metric", "episodes", "mean", "min", "max",
        ],
        "lllrrrr",
    );
    for r in &m.metrics {
        let s = &r.summary;
        table.row([
            r.task.clone(),
            r.approach.clone(),
            format!("`{}`", r.metric),
            s.n.to_string(),
            format!("{:.2}", s.mean),
            format!("{:.2}", s.min),
            format!("{:.2}", s.max),
        ]);
    }
    table.write(out);
}

/// `+added / -deleted`.
fn churn(c: analysis::reuse::report::Churn) -> String {
    format!("+{} / -{}", c.added, c.deleted)
}

/// The change-cost table, chart and prose; nothing when no change is configured.
fn change_cost(out: &mut String, results: &Results) {
    let changes = &results.figures.changes;
    if changes.is_empty() {
        return;
    }
    heading(out, "The cost of a change");
    let _ = writeln!(
        out,
        "What it takes in each approach to move an implementation to another paradigm or \
         planner, computed by the analyzer from the sources (`[[change]]` in `reuse.toml`; \
         definitions in `docs/metrics.md`): a line diff and a token diff, file by file (files \
         paired by name), of the code G counts (rustfmt-formatted, without blanks, comments, \
         test code and interface definitions), the files touched and the tree XML elements \
         added and deleted. Beside them, from this report's sweep over seeds {}..{}, the \
         success of the change's end and the share of seeds on which its three \
         implementations take the same decisions.\n",
        results.plan.seeds.start, results.plan.seeds.end
    );
    let rows = change_costs::rows(results);
    let mut table = Table::new(
        &[
            "change",
            "what",
            "approach",
            "lines",
            "tokens",
            "files touched",
            "XML elements",
            "end: successes",
            "end: same decisions",
        ],
        "lllrrrrrr",
    );
    for row in &rows {
        let c = row.cost;
        table.row([
            row.change.label(),
            row.change.description.clone(),
            c.approach.clone(),
            churn(c.lines),
            churn(c.tokens),
            c.files_touched.to_string(),
            churn(c.xml_elements),
            row.success.map_or_else(
                || "not run".to_string(),
                |s| {
                    format!(
                        "{}/{} ({})",
                        s.successes,
                        s.episodes,
                        percent(s.success_rate)
                    )
                },
            ),
            row.agreement.map_or_else(
                || "not run".to_string(),
                |a| format!("{}/{} ({})", a.identical, a.seeds, percent(a.share)),
            ),
        ]);
    }
    table.write(out);
    chart(
        out,
        "lines and tokens added and deleted per change and approach",
        plots::CHANGES,
    );
    let _ = writeln!(
        out,
        "Least code changed first, added and deleted together, under the tie rule \
         (`docs/metrics.md`: `<` only where the difference exceeds 10% of the smaller value, \
         `~` a tie, a difference within the noise of style):\n"
    );
    for change in changes {
        let totals = |unit: fn(&analysis::reuse::report::ChangeCost) -> usize| {
            ascending(
                change
                    .implementations
                    .iter()
                    .map(|c| (c.approach.clone(), unit(c)))
                    .collect(),
            )
        };
        let _ = writeln!(
            out,
            "- **{}** ({}): in lines {}; in tokens {}.",
            change.label(),
            change.description,
            totals(|c| c.lines.total()),
            totals(|c| c.tokens.total()),
        );
    }
    let _ = writeln!(
        out,
        "\nWhat each change needed outside the implementation: the code lines (and items) of \
         the framework (F), skills (T), solvers (L) and task domain (D) that the change's end \
         reaches and its start does not. Every item with its lines is in \
         `data/change_needed.csv`.\n"
    );
    let mut needed = Table::new(&["change", "approach", "F", "T", "L", "D"], "llrrrr");
    for row in &rows {
        needed.row(
            [row.change.label(), row.cost.approach.clone()]
                .into_iter()
                .chain(row.cost.needed.categories().map(|(_, items)| {
                    let lines = analysis::reuse::report::needed_lines(items);
                    format!("{lines} ({})", items.len())
                })),
        );
    }
    needed.write(out);
    let _ = writeln!(
        out,
        "Framework changes made for a change's end: the entries of `{}` that name it (each \
         entry says what it is and whether it is a general feature; the whole list is in the \
         next section):\n",
        super::FRAMEWORK_CHANGES
    );
    for change in changes {
        let entries = change_costs::framework_entries(&results.framework_changes, &change.to);
        let _ = writeln!(
            out,
            "- {}: {}",
            change.label(),
            if entries.is_empty() {
                "none".to_string()
            } else {
                entries.join("; ")
            }
        );
    }
    let _ = writeln!(out);
}

fn framework_changes(out: &mut String, results: &Results) {
    heading(out, "Framework changes made while the tasks were written");
    let _ = writeln!(
        out,
        "A hand-kept list (`{}`), not derived by the report: each entry was checked against \
         `git log` of the framework crates when it was written. It shows what grew in the \
         frameworks while the tasks were implemented, so a reader can judge whether a \
         framework was fitted to a task.\n",
        super::FRAMEWORK_CHANGES
    );
    let body = results
        .framework_changes
        .lines()
        .skip_while(|l| !l.starts_with("- ") && !l.starts_with("| "))
        .collect::<Vec<_>>()
        .join("\n");
    let _ = writeln!(out, "{}\n", body.trim_end());
}

fn differences(out: &mut String, results: &Results) {
    heading(out, "Where our figures differ from the paper's");
    let _ = writeln!(
        out,
        "Our component rule minus the paper's LOC reuse ratio, per task and approach:\n"
    );
    let approaches = results.figures.approaches();
    let header: Vec<&str> = std::iter::once("task")
        .chain(approaches.iter().map(String::as_str))
        .collect();
    let mut table = Table::new(&header, &format!("l{}", "r".repeat(approaches.len())));
    for t in results.figures.paper_tasks() {
        table.row(std::iter::once(t.id.clone()).chain(approaches.iter().map(|a| difference(t, a))));
    }
    table.write(out);
    let _ = writeln!(
        out,
        "Why they differ:\n\n\
         - **Other code.** The paper measured ROS 1 C++ packages, BehaviorTree.CPP and its own \
         Structural-BT; we measure the Rust frameworks of this workspace (`topic_service`, \
         `classical_bt`, `structural_bt`) and Rust tasks. A component's line count depends on \
         the language and on how complete the component is: our Action component is an \
         rclcpp_action analogue with goal handles, cancelling and status (its reached lines \
         are in the LOC table's C column), which the paper's topic/service count did not \
         include.\n\
         - **Other counting.** The paper does not publish how it counted a component's code; \
         we count what the components' instances bring at function granularity (C, the \
         marginal rule), and report the module rule, the whole reached framework (F) and \
         the variants beside it.\n\
         - **The same components, one set per approach.** Our Table 1 rule counts the \
         paper's sets (topics and services; Sequence and Fallback; the structures with their \
         S/P/A nodes), one set per approach where the paper names per task the components \
         each task uses; timers and actions count in the all-components variant.\n\
         - **Shared technical code.** Our three implementations of a task share their \
         technical algorithms (`planning::skills`, T) and solvers (`planning::solvers`, L) \
         through one crate, so the task code in the denominator is smaller and more alike \
         across approaches than in the paper, where each approach used its own third-party \
         planner.\n{}",
        match results.figures.paper_tasks().count() {
            n @ 1..=3 => format!(
                "- **Fewer tasks.** Only {n} of the four tasks {} implemented, so our averages \
                 cover {} alone while the paper's cover four.\n",
                if n == 1 { "is" } else { "are" },
                if n == 1 { "it" } else { "those" }
            ),
            _ => String::new(),
        }
    );
}

fn difference(t: &TaskFigures, approach: &str) -> String {
    let ours = t.implementation(approach).and_then(|i| i.rule("component"));
    match (ours, paper::table1(approach, &t.id)) {
        (Some(ours), Some((_, theirs))) => format!("{:+.3}", ours - theirs),
        _ => "-".to_string(),
    }
}

fn threats(out: &mut String, results: &Results) {
    let warnings = results
        .figures
        .diagnostics
        .iter()
        .filter(|d| d.severity == Severity::Warning)
        .count();
    heading(out, "Threats to validity");
    let _ = writeln!(
        out,
        "- **Who wrote the code.** The frameworks and all implementations were written in one \
         project; how idiomatic each implementation is for its framework shapes G, and the \
         frameworks' completeness shapes F and C.\n\
         - **Static reachability** approximates what runs: dynamic dispatch, closures passed \
         to a framework and macros can hide or add code. The type-closure variant bounds the \
         effect from above (sensitivity table), and the analyzer's diagnostics below list what \
         it could not resolve ({warnings} warning(s)).\n\
         - **Line counts** depend on formatting; all measured code is rustfmt-formatted with \
         the committed configuration, and the analyzer flags code that is not. G is also \
         counted in tokens, which line breaking does not change, and prose orderings name a \
         winner only beyond a 10% difference.\n\
         - **Ratios depend on their denominator.** The paper's rule and the reachability rule \
         order the approaches differently where the sensitivity table says so; no single \
         ratio measures the effort saved. New code (G, G + D) is the figure least sensitive \
         to framework size.\n\
         - **Simulation.** Success rates come from {} seeds per implementation on one \
         simulated robot (the Wilson intervals show the uncertainty), and the decision \
         agreement compares the three implementations there, not on hardware.\n\
         - **The paper's numbers** are taken from its text; its code was not available to \
         re-measure.\n",
        results.plan.seeds.end - results.plan.seeds.start
    );
}

fn diagnostics(out: &mut String, results: &Results) {
    heading(out, "The analyzer's diagnostics");
    let list = &results.figures.diagnostics;
    if list.is_empty() {
        let _ = writeln!(out, "None for the tasks.");
        return;
    }
    let _ = writeln!(
        out,
        "For the tasks and the frameworks (warnings may affect the figures, notes \
         mark a limit of the analysis):\n"
    );
    for d in list {
        let _ = writeln!(out, "- {}", d.to_string().replace('|', "\\|"));
    }
}

#[cfg(test)]
mod tests {
    use analysis::reuse::report::{ChangeCost, ChangeReport, Churn, Needed, NeededItem};

    use super::super::agreement::AgreementRow;
    use super::super::episodes::Plan;
    use super::super::figures::ReuseFigures;
    use super::super::success::SuccessRow;
    use super::*;

    fn cost(approach: &str, lines: (usize, usize), tokens: (usize, usize)) -> ChangeCost {
        ChangeCost {
            approach: approach.to_string(),
            lines: Churn {
                added: lines.0,
                deleted: lines.1,
            },
            tokens: Churn {
                added: tokens.0,
                deleted: tokens.1,
            },
            files_touched: 1,
            xml_elements: Churn::default(),
            needed: Needed {
                framework: vec![
                    NeededItem {
                        path: "fw::Hybrid".to_string(),
                        lines: 30,
                    },
                    NeededItem {
                        path: "fw::Hybrid::new".to_string(),
                        lines: 5,
                    },
                ],
                ..Needed::default()
            },
        }
    }

    fn success(task: &str, approach: &str, successes: usize) -> SuccessRow {
        SuccessRow {
            task: task.to_string(),
            approach: approach.to_string(),
            episodes: 50,
            successes,
            success_rate: successes as f64 / 50.0,
            ci_low: 0.0,
            ci_high: 1.0,
            mean_sim_time: 60.0,
            collisions: 0,
            episodes_with_collision: 0,
            failed_seeds: Vec::new(),
            failures: Vec::new(),
        }
    }

    fn results(changes: Vec<ChangeReport>) -> Results {
        let plan = Plan::new::<tasks::Task>(&[], &[], 0..50);
        Results {
            episodes: Vec::new(),
            success: vec![
                success("t5", "topic-service", 50),
                success("t5", "classical-bt", 49),
            ],
            agreement: vec![AgreementRow {
                task: "t5".to_string(),
                seeds: 50,
                identical: 48,
                share: 0.96,
                parted: Vec::new(),
            }],
            task_metrics: super::super::task_metrics::task_metrics(&plan, &[]),
            plan,
            figures: ReuseFigures {
                tasks: Vec::new(),
                variants: Vec::new(),
                changes,
                diagnostics: Vec::new(),
            },
            framework_changes: "# Changes\n\n- **structural_bt** (issue 29, 0126173): the \
                                hybrid paradigm,\n  which t5 needs.\n- **planning**: t4 only.\n"
                .to_string(),
        }
    }

    #[test]
    fn the_change_cost_table_and_its_prose() {
        let change = ChangeReport {
            from: "t1".to_string(),
            to: "t5".to_string(),
            description: "hierarchical to hybrid".to_string(),
            implementations: vec![
                cost("topic-service", (300, 100), (2000, 900)),
                cost("classical-bt", (120, 40), (800, 300)),
                cost("structural-bt", (110, 60), (700, 330)),
            ],
        };
        let mut out = String::new();
        change_cost(&mut out, &results(vec![change]));
        for row in [
            "| t1 -> t5 | hierarchical to hybrid | topic-service | +300 / -100 | +2000 / -900 | 1 \
             | +0 / -0 | 50/50 (100.0%) | 48/50 (96.0%) |",
            "| t1 -> t5 | hierarchical to hybrid | classical-bt | +120 / -40 | +800 / -300 | 1 \
             | +0 / -0 | 49/50 (98.0%) | 48/50 (96.0%) |",
            "| t1 -> t5 | hierarchical to hybrid | structural-bt | +110 / -60 | +700 / -330 | 1 \
             | +0 / -0 | not run | 48/50 (96.0%) |",
            // 160 and 170 lines differ by less than 10%: a tie; 1030 and 1100 tokens too
            "- **t1 -> t5** (hierarchical to hybrid): in lines classical-bt (160) ~ structural-bt \
             (170) < topic-service (400); in tokens structural-bt (1030) ~ classical-bt (1100) < \
             topic-service (2900).",
            "| t1 -> t5 | classical-bt | 35 (2) | 0 (0) | 0 (0) | 0 (0) |",
            "- t1 -> t5: **structural_bt** (issue 29, 0126173)\n",
            "![lines and tokens added and deleted per change and approach](figures/change_costs.png)",
        ] {
            assert!(out.contains(row), "{row:?} not in:\n{out}");
        }
        assert!(out.starts_with("## The cost of a change\n"));
    }

    #[test]
    fn no_change_no_section() {
        let mut out = String::new();
        change_cost(&mut out, &results(Vec::new()));
        assert_eq!(out, "");
    }
}

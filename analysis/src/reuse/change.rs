//! The cost of a change (`[[change]]` in the configuration): in each approach that implements
//! both tasks, the diff from the implementation of `from` to that of `to` on the code G
//! counts (its Rust files' code lines and tokens outside test code and interface
//! definitions, its tree XML's code lines, elements and attributes), file by file, and the
//! code outside the implementation that `to` reaches and `from` does not. The lines are the
//! ones [`super::lines::LineCounter`] counts for G, the tokens those [`super::tokens`] counts,
//! from the texts and tokens the analysis already holds: nothing is formatted or lexed again.

use std::collections::{BTreeSet, HashMap};
use std::path::{Path, PathBuf};

use super::analyze::normalize;
use super::config::{Change, Config, Implementation};
use super::diff::{churn, lines_and_tokens};
use super::lines::LineCounter;
use super::model::{FileId, ItemId, ItemKind, Program};
use super::report::{ChangeCost, ChangeReport, Churn, Needed, NeededItem};
use super::tokens::{self, Token};
use super::xml;

/// What the analysis of one implementation keeps for the changes it is an end of.
#[derive(Debug, Clone, Default)]
pub struct Reach {
    /// The line ranges (inclusive) of its interface definitions, which G leaves out.
    pub interface: Vec<(FileId, usize, usize)>,
    /// The framework items it reaches.
    pub framework: BTreeSet<ItemId>,
    /// The skill items it reaches.
    pub skills: BTreeSet<ItemId>,
    /// The solver items it reaches.
    pub solvers: BTreeSet<ItemId>,
    /// The items of its domain and shared task files.
    pub domain: BTreeSet<ItemId>,
}

/// What the change measurement reads of the analysis.
pub struct Context<'a> {
    /// The configuration.
    pub config: &'a Config,
    /// The program.
    pub program: &'a Program,
    /// The tokens of every implementation file.
    pub tokens: &'a HashMap<FileId, Vec<Token>>,
    /// Per task id and approach id, what its implementation's analysis kept.
    pub reaches: &'a HashMap<(String, String), Reach>,
    /// The code lines of an item.
    pub item_lines: &'a dyn Fn(ItemId) -> usize,
}

impl std::fmt::Debug for Context<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Context")
            .field("config", &self.config.file)
            .field("reaches", &self.reaches.len())
            .finish_non_exhaustive()
    }
}

/// One file of an implementation as the diff sees it.
#[derive(Debug, Default)]
struct Measured {
    /// Its file name, which pairs it with the file of the other end.
    name: String,
    /// Its code lines, leading and trailing white space removed.
    lines: Vec<String>,
    /// For Rust, the texts of the tokens of each code line (a token on a line tokei counts
    /// as no code, after a block comment's end, goes with the code line before it, or the
    /// first one); for tree XML, none.
    line_tokens: Vec<Vec<String>>,
    /// For tree XML, its tokens' texts: each element's name, then each attribute as
    /// `name="value"`.
    tokens: Vec<String>,
    /// For tree XML, its elements (the name and the attributes with their values).
    elements: Vec<String>,
}

/// Measures `change`: one cost per approach that implements both of its tasks, in the order
/// of `from`'s implementations.
pub fn measure(change: &Change, cx: &Context<'_>) -> ChangeReport {
    let (from, to) = (change.from.get_ref(), change.to.get_ref());
    let implementations = |task: &str| -> Vec<&Implementation> {
        cx.config
            .task(task)
            .map(|t| t.implementations.iter().collect())
            .unwrap_or_default()
    };
    let ends = implementations(to);
    let costs = implementations(from)
        .into_iter()
        .filter_map(|start| {
            let approach = start.approach.get_ref();
            let end = ends.iter().find(|i| i.approach.get_ref() == approach)?;
            let reach = |task: &str| cx.reaches.get(&(task.to_string(), approach.clone()));
            Some(cost(cx, approach, (start, reach(from)), (end, reach(to))))
        })
        .collect();
    ChangeReport {
        from: from.clone(),
        to: to.clone(),
        description: change.description.clone(),
        implementations: costs,
    }
}

type End<'a> = (&'a Implementation, Option<&'a Reach>);

fn cost(cx: &Context<'_>, approach: &str, from: End<'_>, to: End<'_>) -> ChangeCost {
    let empty = Reach::default();
    let (from_reach, to_reach) = (from.1.unwrap_or(&empty), to.1.unwrap_or(&empty));
    let (mut lines, mut tokens, mut elements) =
        (Churn::default(), Churn::default(), Churn::default());
    let mut files_touched = 0;
    let pairs = [
        (
            rust_files(cx, from.0, from_reach),
            rust_files(cx, to.0, to_reach),
        ),
        (tree_files(cx, &from.0.trees), tree_files(cx, &to.0.trees)),
    ];
    let none = Measured::default();
    for (old, new) in &pairs {
        let mut names: Vec<&str> = old.iter().chain(new).map(|f| f.name.as_str()).collect();
        let mut seen = BTreeSet::new();
        names.retain(|n| seen.insert(*n));
        for name in names {
            let (a, b) = (find(old, name), find(new, name));
            let on_one_side = a.is_none() || b.is_none();
            let (a, b) = (a.unwrap_or(&none), b.unwrap_or(&none));
            let (l, mut t) = lines_and_line_tokens(a, b);
            let xml = interned_churn(&a.tokens, &b.tokens);
            t.added += xml.added;
            t.deleted += xml.deleted;
            let e = interned_churn(&a.elements, &b.elements);
            if on_one_side || l.total() + t.total() + e.total() > 0 {
                files_touched += 1;
            }
            for (sum, part) in [(&mut lines, l), (&mut tokens, t), (&mut elements, e)] {
                sum.added += part.added;
                sum.deleted += part.deleted;
            }
        }
    }
    ChangeCost {
        approach: approach.to_string(),
        lines,
        tokens,
        files_touched,
        xml_elements: elements,
        needed: needed(cx, from_reach, to_reach),
    }
}

/// [`churn`] of two sequences of texts, each text replaced by a number first (equal texts by
/// equal numbers), which the diff compares faster than the texts.
fn interned_churn(old: &[String], new: &[String]) -> Churn {
    let mut ids = HashMap::new();
    let (old, new) = (intern(old, &mut ids), intern(new, &mut ids));
    churn(&old, &new)
}

/// Each text as its number: equal texts get equal numbers.
fn intern<'t>(side: &'t [String], ids: &mut HashMap<&'t str, u32>) -> Vec<u32> {
    side.iter()
        .map(|text| {
            let next = ids.len() as u32;
            *ids.entry(text.as_str()).or_insert(next)
        })
        .collect()
}

/// [`lines_and_tokens`] of two files' code lines and the tokens on them, interned.
fn lines_and_line_tokens(old: &Measured, new: &Measured) -> (Churn, Churn) {
    let (mut line_ids, mut token_ids) = (HashMap::new(), HashMap::new());
    let (old_lines, new_lines) = (
        intern(&old.lines, &mut line_ids),
        intern(&new.lines, &mut line_ids),
    );
    let mut tokens = |side: &'_ Measured| -> Vec<Vec<u32>> {
        side.line_tokens
            .iter()
            .map(|line| {
                line.iter()
                    .map(|t| {
                        let next = token_ids.len() as u32;
                        *token_ids.entry(t.clone()).or_insert(next)
                    })
                    .collect()
            })
            .collect()
    };
    let (old_tokens, new_tokens) = (tokens(old), tokens(new));
    lines_and_tokens(&old_lines, &new_lines, &old_tokens, &new_tokens)
}

/// The file of one end named `name`.
fn find<'m>(side: &'m [Measured], name: &str) -> Option<&'m Measured> {
    side.iter().find(|f| f.name == name)
}

/// A file's name, which pairs the files of the two ends.
fn file_name(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// The Rust files of an implementation: the code lines and tokens G counts of each.
fn rust_files(cx: &Context<'_>, implementation: &Implementation, reach: &Reach) -> Vec<Measured> {
    let program = cx.program;
    implementation
        .files
        .iter()
        .filter_map(|f| {
            let display: PathBuf = normalize(f);
            let id = program.file_by_display(&display)?;
            let file = &program.files[id];
            let mut excluded = file.test_ranges.clone();
            excluded.extend(
                reach
                    .interface
                    .iter()
                    .filter(|&&(at, _, _)| at == id)
                    .map(|&(_, first, last)| (first, last)),
            );
            let outside = |line: usize| {
                !excluded
                    .iter()
                    .any(|&(first, last)| (first..=last).contains(&line))
            };
            let (numbers, lines): (Vec<usize>, Vec<String>) = code_lines(&file.lines)
                .into_iter()
                .filter(|&(k, _)| outside(k))
                .unzip();
            let mut line_tokens: Vec<Vec<String>> = vec![Vec::new(); lines.len().max(1)];
            for t in cx
                .tokens
                .get(&id)
                .into_iter()
                .flat_map(|found| tokens::outside(found, &excluded))
            {
                // the code line it is on, or the last one before it, or the first
                let at = numbers.partition_point(|&n| n <= t.line).saturating_sub(1);
                line_tokens[at].push(t.text.clone());
            }
            let mut lines = lines;
            if lines.is_empty() && !line_tokens[0].is_empty() {
                lines.push(String::new());
            }
            line_tokens.truncate(lines.len());
            Some(Measured {
                name: file_name(&display),
                lines,
                line_tokens,
                tokens: Vec::new(),
                elements: Vec::new(),
            })
        })
        .collect()
}

/// The code lines of a text with their 1-based numbers, trimmed.
fn code_lines(counter: &LineCounter) -> Vec<(usize, String)> {
    counter
        .code_lines()
        .into_iter()
        .enumerate()
        .filter(|&(_, code)| code)
        .map(|(k, _)| (k + 1, counter.line(k + 1).trim().to_string()))
        .collect()
}

/// The tree XML files of an implementation: code lines, tokens and elements of each; a file
/// that cannot be read or parsed is left out (its diagnostic comes from the implementation's
/// own analysis).
fn tree_files(cx: &Context<'_>, trees: &[PathBuf]) -> Vec<Measured> {
    trees
        .iter()
        .filter_map(|tree| {
            let display = normalize(tree);
            let text = std::fs::read_to_string(cx.config.resolve(&display)).ok()?;
            let parsed = xml::parse(&text).ok()?;
            let lines: Vec<String> = code_lines(&LineCounter::xml(text))
                .into_iter()
                .map(|(_, line)| line)
                .collect();
            let mut measured = Measured {
                name: file_name(&display),
                line_tokens: vec![Vec::new(); lines.len()],
                lines,
                ..Measured::default()
            };
            for e in parsed.elements {
                let attributes: Vec<String> = e
                    .attributes
                    .iter()
                    .zip(&e.values)
                    .map(|(name, value)| format!("{name}={value:?}"))
                    .collect();
                measured.tokens.push(e.name.clone());
                measured.tokens.extend(attributes.iter().cloned());
                measured.elements.push(
                    std::iter::once(e.name)
                        .chain(attributes)
                        .collect::<Vec<_>>()
                        .join(" "),
                );
            }
            Some(measured)
        })
        .collect()
}

/// What `to` reaches outside its implementation and `from` does not, per category.
fn needed(cx: &Context<'_>, from: &Reach, to: &Reach) -> Needed {
    let list = |old: &BTreeSet<ItemId>, new: &BTreeSet<ItemId>| -> Vec<NeededItem> {
        let mut items: Vec<NeededItem> = new
            .difference(old)
            .filter(|&&i| cx.program.items[i].kind != ItemKind::TraitMember)
            .map(|&i| NeededItem {
                path: cx.program.item_path(i),
                lines: (cx.item_lines)(i),
            })
            .collect();
        items.sort_by(|a, b| a.path.cmp(&b.path));
        items
    };
    Needed {
        framework: list(&from.framework, &to.framework),
        skills: list(&from.skills, &to.skills),
        solvers: list(&from.solvers, &to.solvers),
        domain: list(&from.domain, &to.domain),
    }
}

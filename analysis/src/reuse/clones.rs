//! Reuse by copy: the share of an implementation's glue (in tokens) that is a clone of code
//! in another task's implementation under the same approach. Normalized token clone
//! detection: a window is six consecutive code lines, compared by their normalized tokens
//! (identifiers and literals as placeholders, [`super::tokens`]); a token is cloned when a
//! window that holds its line also occurs in another task's implementation, so a clone of
//! any length of at least six lines is found as the windows it is made of.

use std::collections::{HashMap, HashSet};

use super::report::Clones;

/// Lines per window: the shortest clone counted.
pub const WINDOW_LINES: usize = 6;

/// One Rust file of an implementation, its code line by line: each line's number and
/// normalized tokens (interface definitions and test code left out).
#[derive(Debug, Default, Clone)]
pub struct CodeLines {
    /// (line, normalized tokens), in order, lines without tokens left out.
    pub lines: Vec<(usize, Vec<String>)>,
}

/// One implementation as the clone detection sees it.
#[derive(Debug, Clone)]
pub struct Subject {
    /// Its approach.
    pub approach: String,
    /// Its task.
    pub task: String,
    /// Its Rust files.
    pub files: Vec<CodeLines>,
    /// G in tokens (the share's denominator, tree XML included).
    pub glue_tokens: usize,
}

fn windows(file: &CodeLines) -> impl Iterator<Item = (usize, String)> + '_ {
    (0..(file.lines.len() + 1).saturating_sub(WINDOW_LINES)).map(move |k| {
        let text: Vec<String> = file.lines[k..k + WINDOW_LINES]
            .iter()
            .map(|(_, tokens)| tokens.join(" "))
            .collect();
        (k, text.join("\n"))
    })
}

/// The clones of each subject, in their order.
pub fn clones(subjects: &[Subject]) -> Vec<Clones> {
    // each window's text, with the tasks whose implementation under an approach holds it
    let mut seen: HashMap<(&str, String), HashSet<&str>> = HashMap::new();
    for s in subjects {
        for file in &s.files {
            for (_, text) in windows(file) {
                seen.entry((s.approach.as_str(), text))
                    .or_default()
                    .insert(s.task.as_str());
            }
        }
    }
    subjects
        .iter()
        .map(|s| {
            let mut tokens = 0;
            for file in &s.files {
                let mut cloned = vec![false; file.lines.len()];
                for (k, text) in windows(file) {
                    let elsewhere = seen
                        .get(&(s.approach.as_str(), text))
                        .is_some_and(|tasks| tasks.iter().any(|t| *t != s.task));
                    if elsewhere {
                        cloned[k..k + WINDOW_LINES].fill(true);
                    }
                }
                tokens += file
                    .lines
                    .iter()
                    .zip(&cloned)
                    .filter(|(_, c)| **c)
                    .map(|((_, line), _)| line.len())
                    .sum::<usize>();
            }
            Clones {
                tokens,
                share: super::report::ratio(tokens, s.glue_tokens),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(lines: &[&str]) -> CodeLines {
        CodeLines {
            lines: lines
                .iter()
                .enumerate()
                .map(|(k, l)| (k + 1, l.split(' ').map(str::to_string).collect()))
                .collect(),
        }
    }

    fn subject(task: &str, approach: &str, f: CodeLines) -> Subject {
        let glue_tokens = f.lines.iter().map(|(_, t)| t.len()).sum();
        Subject {
            approach: approach.to_string(),
            task: task.to_string(),
            files: vec![f],
            glue_tokens,
        }
    }

    #[test]
    fn six_shared_lines_are_a_clone_five_are_not() {
        let shared = ["a", "b b", "c", "d d d", "e", "f"];
        let mut one: Vec<&str> = vec!["x"];
        one.extend(shared);
        let mut other: Vec<&str> = shared.to_vec();
        other.push("y y");
        let five: Vec<&str> = shared[..5].iter().copied().chain(["z"]).collect();
        let found = clones(&[
            subject("t1", "a", file(&one)),
            subject("t2", "a", file(&other)),
            subject("t3", "a", file(&five)),
            subject("t4", "b", file(&shared)),
        ]);
        // t1: the 9 tokens of the six shared lines of its 10; t2 likewise of 11; t3 holds
        // five of them only; t4 is another approach's
        assert_eq!(found[0].tokens, 9);
        assert_eq!(found[0].share, Some(0.9));
        assert_eq!(found[1].tokens, 9);
        assert_eq!(found[2].tokens, 0);
        assert_eq!(found[3].tokens, 0);
    }

    #[test]
    fn a_window_within_one_task_is_no_clone() {
        let lines = ["a", "b", "c", "d", "e", "f"];
        let found = clones(&[
            subject("t1", "a", file(&lines)),
            subject("t1", "a", file(&lines)),
        ]);
        assert_eq!(found[0].tokens, 0);
    }
}

//! Sequence diffs for the change costs: how many elements of a new sequence (lines, tree XML
//! elements) a shortest edit script from the old one adds and how many it deletes (Myers's
//! algorithm, from the `similar` crate). A shortest script keeps a longest common
//! subsequence, so the counts are the lengths less that subsequence's, whichever of the
//! shortest scripts the algorithm finds. Tokens are diffed within each stretch of the line
//! diff ([`lines_and_tokens`]), so that a statement broken over other lines costs no token
//! and the diff stays fast on long files.

use std::hash::Hash;

use similar::{Algorithm, DiffOp, capture_diff_slices};

use super::report::Churn;

/// What a shortest edit script from `old` to `new` adds and deletes.
pub fn churn<T: Ord + Hash>(old: &[T], new: &[T]) -> Churn {
    let mut out = Churn::default();
    for op in capture_diff_slices(Algorithm::Myers, old, new) {
        match op {
            DiffOp::Equal { .. } => {}
            DiffOp::Delete { old_len, .. } => out.deleted += old_len,
            DiffOp::Insert { new_len, .. } => out.added += new_len,
            DiffOp::Replace {
                old_len, new_len, ..
            } => {
                out.deleted += old_len;
                out.added += new_len;
            }
        }
    }
    out
}

/// The line diff of `old` and `new` and, within each of its stretches (lines kept, or lines
/// deleted and added in one place), the diff of the tokens on those lines: `old_tokens[k]`
/// are the tokens of line `old[k]`. The token counts are those of an edit script, so the old
/// tokens less those deleted, plus those added, are the new tokens.
pub fn lines_and_tokens<L: Ord + Hash, T: Ord + Hash>(
    old: &[L],
    new: &[L],
    old_tokens: &[Vec<T>],
    new_tokens: &[Vec<T>],
) -> (Churn, Churn) {
    let mut lines = Churn::default();
    let mut tokens = Churn::default();
    fn flat<T>(side: &[Vec<T>], range: std::ops::Range<usize>) -> Vec<&T> {
        side[range].iter().flatten().collect()
    }
    for op in capture_diff_slices(Algorithm::Myers, old, new) {
        let (_, before, after) = op.as_tag_tuple();
        if !matches!(op, DiffOp::Equal { .. }) {
            lines.deleted += before.len();
            lines.added += after.len();
        }
        let part = churn(&flat(old_tokens, before), &flat(new_tokens, after));
        tokens.deleted += part.deleted;
        tokens.added += part.added;
    }
    (lines, tokens)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn counts(old: &[&str], new: &[&str]) -> (usize, usize) {
        let c = churn(old, new);
        (c.added, c.deleted)
    }

    #[test]
    fn hand_checked_line_diffs() {
        assert_eq!(counts(&[], &[]), (0, 0));
        assert_eq!(counts(&["a", "b"], &["a", "b"]), (0, 0));
        assert_eq!(counts(&[], &["a", "b"]), (2, 0));
        assert_eq!(counts(&["a", "b"], &[]), (0, 2));
        // one line changed: one deleted, one added
        assert_eq!(counts(&["a", "b", "c"], &["a", "x", "c"]), (1, 1));
        // a line moved down past two others: one deleted, one added
        assert_eq!(counts(&["a", "b", "c"], &["b", "c", "a"]), (1, 1));
        // a repeated line inserted between copies: the longest common subsequence is kept
        assert_eq!(counts(&["a", "b", "a"], &["a", "a", "b", "a"]), (1, 0));
        assert_eq!(
            counts(&["x", "a", "b", "c", "y"], &["a", "c", "z", "y", "w"]),
            (2, 2)
        );
    }

    fn tokens(lines: &[&str]) -> Vec<Vec<String>> {
        lines
            .iter()
            .map(|l| l.split_whitespace().map(str::to_string).collect())
            .collect()
    }

    #[test]
    fn hand_checked_token_diffs_within_the_line_diff() {
        let count = |old: &[&str], new: &[&str]| {
            let (l, t) = lines_and_tokens(old, new, &tokens(old), &tokens(new));
            ((l.added, l.deleted), (t.added, t.deleted))
        };
        // a statement broken over two lines: two lines added, one deleted, no token
        assert_eq!(
            count(
                &["a", "let x = f ( y ) ;", "b"],
                &["a", "let x = f (", "y ) ;", "b"]
            ),
            ((2, 1), (0, 0))
        );
        // one argument changed: a line each way, a token each way
        assert_eq!(
            count(&["let x = f ( y ) ;"], &["let x = f ( z ) ;"]),
            ((1, 1), (1, 1))
        );
        // a line added and one deleted elsewhere: their tokens
        assert_eq!(
            count(&["a b", "c", "d e f"], &["c", "d e f", "g"]),
            ((1, 1), (1, 2))
        );
        assert_eq!(count(&[], &["a b"]), ((1, 0), (2, 0)));
    }
}

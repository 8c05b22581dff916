//! Sequence diffs for the change costs: how many elements of a new sequence (lines, tokens,
//! tree XML elements) a shortest edit script from the old one adds and how many it deletes
//! (Myers's algorithm, from the `similar` crate). A shortest script keeps a longest common
//! subsequence, so the counts are the lengths less that subsequence's, whichever of the
//! shortest scripts the algorithm finds.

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
}

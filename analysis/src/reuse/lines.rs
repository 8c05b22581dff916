//! Line counting with tokei: code lines only (no blanks, comments or doc comments). A
//! sub-range of a file is counted as the difference of two prefix counts, so a block comment
//! that crosses an item boundary is classified as tokei classifies it in the whole file, and
//! so is each line when the code lines themselves are wanted ([`LineCounter::code_lines`]).

use std::cell::RefCell;
use std::collections::HashMap;

use tokei::{Config, LanguageType};

/// A source text with cached prefix counts.
#[derive(Debug)]
pub struct LineCounter {
    text: String,
    language: LanguageType,
    /// Byte offset of the start of each line (line 1 at index 0), plus the text length.
    line_starts: Vec<usize>,
    prefix_cache: RefCell<HashMap<usize, usize>>,
}

impl LineCounter {
    /// A counter for Rust text.
    pub fn rust(text: String) -> Self {
        LineCounter::new(text, LanguageType::Rust)
    }

    /// A counter for XML text.
    pub fn xml(text: String) -> Self {
        LineCounter::new(text, LanguageType::Xml)
    }

    fn new(text: String, language: LanguageType) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        if *line_starts.last().unwrap_or(&0) != text.len() {
            line_starts.push(text.len());
        }
        LineCounter {
            text,
            language,
            line_starts,
            prefix_cache: RefCell::new(HashMap::new()),
        }
    }

    /// The text.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Number of lines in the text.
    pub fn line_count(&self) -> usize {
        self.line_starts.len() - 1
    }

    /// Code lines of the whole text.
    pub fn whole(&self) -> usize {
        count(self.language, &self.text)
    }

    /// Code lines among the first `lines` lines.
    pub fn prefix(&self, lines: usize) -> usize {
        let lines = lines.min(self.line_count());
        if lines == 0 {
            return 0;
        }
        if let Some(&n) = self.prefix_cache.borrow().get(&lines) {
            return n;
        }
        let n = count(self.language, &self.text[..self.line_starts[lines]]);
        self.prefix_cache.borrow_mut().insert(lines, n);
        n
    }

    /// Code lines of lines `first..=last` (1-based, inclusive).
    pub fn range(&self, first: usize, last: usize) -> usize {
        if last < first || first == 0 {
            return 0;
        }
        self.prefix(last).saturating_sub(self.prefix(first - 1))
    }

    /// Whether each line is a code line (index 0 is line 1): line `k` is code when
    /// `range(k, k)` is 1, so these are exactly the lines [`LineCounter::range`] counts.
    /// Each run of lines that look alike (code, or blank and line comments) is confirmed
    /// with one `range` of the whole run, and only a run that does not confirm is asked
    /// line by line (block comments, multi-line strings).
    pub fn code_lines(&self) -> Vec<bool> {
        let comment = match self.language {
            LanguageType::Xml => "<!--",
            _ => "//",
        };
        let guess: Vec<bool> = (0..self.line_count())
            .map(|k| {
                let line = self.text[self.line_starts[k]..self.line_starts[k + 1]].trim();
                !line.is_empty() && !line.starts_with(comment)
            })
            .collect();
        let mut out = Vec::with_capacity(guess.len());
        let mut first = 0;
        while first < guess.len() {
            let code = guess[first];
            let last = (first..guess.len())
                .take_while(|&k| guess[k] == code)
                .last()
                .unwrap_or(first);
            let length = last - first + 1;
            let found = self.range(first + 1, last + 1);
            if found == if code { length } else { 0 } {
                out.extend(std::iter::repeat_n(code, length));
            } else {
                out.extend((first + 1..=last + 1).map(|k| self.range(k, k) == 1));
            }
            first = last + 1;
        }
        out
    }

    /// Line `k` (1-based) without its line break.
    pub fn line(&self, k: usize) -> &str {
        self.text[self.line_starts[k - 1]..self.line_starts[k]].trim_end_matches(['\n', '\r'])
    }
}

/// Tokei's code-line count of a text. Doc comments are parsed by tokei as embedded
/// Markdown blobs; only the parent language's own code lines are taken, so doc comments
/// (and code examples inside them) never count.
fn count(language: LanguageType, text: &str) -> usize {
    language.parse_from_str(text, &Config::default()).code
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = "\
/// Doc line.
/// ```
/// let x = 1;
/// ```
fn a() {
    let x = 1; /* starts
    still comment */ let y = 2;
}

// plain comment
fn b() {}
/* a block comment
fn c() {}
*/
fn d() {}
";

    #[test]
    fn doc_comments_and_blanks_are_not_code() {
        let c = LineCounter::rust(SAMPLE.to_string());
        assert_eq!(c.line_count(), 15);
        // code: `fn a() {`, `let x = 1; /* starts`, `}`, `fn b() {}`, `fn d() {}`; tokei
        // classifies a line that starts inside a block comment as comment
        assert_eq!(c.whole(), 5);
    }

    #[test]
    fn ranges_add_up_to_the_whole_file() {
        let c = LineCounter::rust(SAMPLE.to_string());
        assert_eq!(c.range(1, 8), 3);
        assert_eq!(c.range(9, 11), 1);
        // the block comment spanning lines 12-14 holds no code even though line 13 would be
        // code on its own
        assert_eq!(c.range(12, 14), 0);
        assert_eq!(c.range(13, 13), 0);
        assert_eq!(c.range(15, 15), 1);
        assert_eq!(c.range(1, 8) + c.range(9, 15), c.whole());
        assert_eq!(c.range(5, 4), 0);
    }

    #[test]
    fn code_lines_are_the_lines_the_ranges_count() {
        let c = LineCounter::rust(SAMPLE.to_string());
        let code = c.code_lines();
        let lines: Vec<usize> = (1..=15).filter(|&k| code[k - 1]).collect();
        // line 7 is code to the eye but starts inside a block comment, and line 13 sits in
        // one: tokei counts neither
        assert_eq!(lines, [5, 6, 8, 11, 15]);
        assert_eq!(lines.len(), c.whole());
        for k in 1..=15 {
            assert_eq!(usize::from(code[k - 1]), c.range(k, k), "line {k}");
        }
        assert_eq!(c.line(6), "    let x = 1; /* starts");
        let s = LineCounter::rust("let s = \"a\n// not a comment\n\";\n".to_string());
        assert_eq!(s.code_lines(), [true, true, true]);
        let x = LineCounter::xml("<root>\n  <!-- note -->\n\n  <A/>\n</root>".into());
        assert_eq!(x.code_lines(), [true, false, false, true, true]);
    }

    #[test]
    fn xml_code_lines() {
        let c = LineCounter::xml("<root>\n  <!-- note -->\n\n  <Sequence/>\n</root>\n".into());
        assert_eq!(c.whole(), 3);
    }
}

//! Rust tokens, the unit of G that line breaking does not change: each identifier, keyword,
//! literal, operator (a run of joined punctuation such as `::` or `=>` is one) and delimiter
//! (an opening and a closing bracket are two), with comments and doc comments left out. Each
//! token is kept with its line, its text (for the change costs' token diff) and a normalized
//! form (identifiers and literals replaced by a placeholder, keywords kept), for the clone
//! detection.

use std::iter::Peekable;

use proc_macro2::{Delimiter, Spacing, TokenStream, TokenTree, token_stream};

/// One token.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Token {
    /// 1-based line where it starts.
    pub line: usize,
    /// Its text as written (a joined operator whole).
    pub text: String,
    /// Its normalized form: `$id` for an identifier that is no keyword, `$lit` for a
    /// literal, the text otherwise.
    pub normalized: String,
}

/// Rust's strict and reserved keywords, kept as they are by the normalization.
const KEYWORDS: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern",
    "false", "fn", "for", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub",
    "ref", "return", "self", "Self", "static", "struct", "super", "trait", "true", "type",
    "unsafe", "use", "where", "while",
];

/// The tokens of Rust source text in order, or `None` when it does not lex.
pub fn rust(text: &str) -> Option<Vec<Token>> {
    let body = text.strip_prefix('\u{feff}').unwrap_or(text);
    let stream: TokenStream = body.parse().ok()?;
    let mut out: Vec<Token> = Vec::new();
    // an explicit stack of open groups, each with its closing delimiter: nesting depth does
    // not grow the call stack
    let mut stack: Vec<(Peekable<token_stream::IntoIter>, Option<Token>)> =
        vec![(stream.into_iter().peekable(), None)];
    // whether the last token is punctuation joined to the next
    let mut joint = false;
    while let Some((top, _)) = stack.last_mut() {
        let Some(tree) = top.next() else {
            if let Some((_, Some(close))) = stack.pop() {
                out.push(close);
            }
            joint = false;
            continue;
        };
        match tree {
            TokenTree::Punct(p) => {
                // a doc comment lexes as `#[doc = ".."]` (or `#![doc = ".."]`): no token
                if p.as_char() == '#' && is_doc_attribute(top) {
                    joint = false;
                    continue;
                }
                match out.last_mut() {
                    Some(last) if joint => {
                        last.normalized.push(p.as_char());
                        last.text.push(p.as_char());
                    }
                    _ => out.push(Token {
                        line: p.span().start().line,
                        text: p.as_char().to_string(),
                        normalized: p.as_char().to_string(),
                    }),
                }
                joint = p.spacing() == Spacing::Joint;
            }
            TokenTree::Ident(ident) => {
                let text = ident.to_string();
                let normalized = if KEYWORDS.contains(&text.as_str()) {
                    text.clone()
                } else {
                    "$id".to_string()
                };
                out.push(Token {
                    line: ident.span().start().line,
                    text,
                    normalized,
                });
                joint = false;
            }
            TokenTree::Literal(literal) => {
                out.push(Token {
                    line: literal.span().start().line,
                    text: literal.to_string(),
                    normalized: "$lit".to_string(),
                });
                joint = false;
            }
            TokenTree::Group(group) => {
                let delimiters = match group.delimiter() {
                    Delimiter::Parenthesis => Some(("(", ")")),
                    Delimiter::Brace => Some(("{", "}")),
                    Delimiter::Bracket => Some(("[", "]")),
                    Delimiter::None => None,
                };
                let close = delimiters.map(|(open, close)| {
                    out.push(Token {
                        line: group.span_open().start().line,
                        text: open.to_string(),
                        normalized: open.to_string(),
                    });
                    Token {
                        line: group.span_close().start().line,
                        text: close.to_string(),
                        normalized: close.to_string(),
                    }
                });
                stack.push((group.stream().into_iter().peekable(), close));
                joint = false;
            }
        }
    }
    Some(out)
}

/// Whether the tokens after a `#` are a doc attribute (`[doc = ..]`, or `![doc = ..]`),
/// which are consumed.
fn is_doc_attribute(rest: &mut Peekable<token_stream::IntoIter>) -> bool {
    let doc = |tree: &TokenTree| match tree {
        TokenTree::Group(g) if g.delimiter() == Delimiter::Bracket => matches!(
            g.stream().into_iter().next(),
            Some(TokenTree::Ident(i)) if i == "doc"
        ),
        _ => false,
    };
    match rest.peek() {
        Some(TokenTree::Punct(bang)) if bang.as_char() == '!' => {
            let mut ahead = rest.clone();
            ahead.next();
            if ahead.peek().is_some_and(doc) {
                rest.next();
                rest.next();
                return true;
            }
            false
        }
        Some(tree) if doc(tree) => {
            rest.next();
            true
        }
        _ => false,
    }
}

/// The tokens of `tokens` on lines outside `excluded` (inclusive line ranges).
pub fn outside<'t>(
    tokens: &'t [Token],
    excluded: &'t [(usize, usize)],
) -> impl Iterator<Item = &'t Token> + 't {
    tokens.iter().filter(move |t| {
        !excluded
            .iter()
            .any(|&(first, last)| (first..=last).contains(&t.line))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn normalized(text: &str) -> Vec<String> {
        rust(text)
            .unwrap()
            .into_iter()
            .map(|t| t.normalized)
            .collect()
    }

    #[test]
    fn operators_delimiters_and_placeholders() {
        assert_eq!(
            normalized("fn a(x: &u8) -> u8 { x::y => 'c' }"),
            [
                "fn", "$id", "(", "$id", ":", "&", "$id", ")", "->", "$id", "{", "$id", "::",
                "$id", "=>", "$lit", "}"
            ]
        );
    }

    #[test]
    fn comments_and_doc_comments_are_no_tokens_and_layout_does_not_matter() {
        let one = "/// Doc.\n//! Inner.\nfn a() { /* c */ let x = 1; } // end\n";
        let other = "fn a()\n{\n    let x\n        = 1;\n}\n";
        assert_eq!(normalized(one), normalized(other));
        assert_eq!(rust(one).unwrap().len(), 11);
        // an attribute that is not a doc comment stays
        assert_eq!(normalized("#[derive(Debug)] struct S;").len(), 10);
    }

    #[test]
    fn tokens_keep_their_lines_and_test_ranges_are_left_out() {
        let tokens = rust("fn a() {}\n#[cfg(test)]\nmod t {}\n").unwrap();
        assert_eq!(tokens.last().unwrap().line, 3);
        let texts: Vec<&str> = tokens.iter().map(|t| t.text.as_str()).collect();
        assert_eq!(
            texts,
            [
                "fn", "a", "(", ")", "{", "}", "#", "[", "cfg", "(", "test", ")", "]", "mod", "t",
                "{", "}"
            ]
        );
        assert_eq!(outside(&tokens, &[(2, 3)]).count(), 6);
        assert!(rust("fn a( {").is_none());
    }
}

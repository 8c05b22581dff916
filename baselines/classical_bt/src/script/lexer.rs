//! Splitting a script into tokens, each with its byte offset in the script.

use super::error::SyntaxError;

/// One token.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Tok {
    /// An integer literal (decimal or `0x` hexadecimal).
    Int(i64),
    /// A real literal (`1.5`, `2e3`).
    Real(f64),
    /// A string literal in single or double quotes.
    Str(String),
    /// `true` or `false`.
    Bool(bool),
    /// A blackboard key or enum name.
    Name(String),
    /// An operator or punctuation, as written.
    Op(&'static str),
}

/// A token and where it starts.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Token {
    pub(crate) tok: Tok,
    pub(crate) at: usize,
}

/// Operators, longest first so that `:=` wins over `:` and `==` over `=`.
const OPS: &[&str] = &[
    ":=", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&", "||", "..", "+", "-", "*", "/",
    "&", "|", "^", "~", "!", "<", ">", "=", "?", ":", "(", ")", ";",
];

fn is_name_start(c: char) -> bool {
    c.is_alphabetic() || c == '_' || c == '@'
}

fn is_name_continue(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Splits `text` into tokens; whitespace (newlines included) separates them.
pub(crate) fn tokenize(text: &str) -> Result<Vec<Token>, SyntaxError> {
    let mut tokens = Vec::new();
    let mut rest = text;
    loop {
        rest = rest.trim_start();
        let at = text.len() - rest.len();
        let Some(c) = rest.chars().next() else {
            return Ok(tokens);
        };
        let (tok, len) = if c.is_ascii_digit() {
            number(rest, at)?
        } else if c == '\'' || c == '"' {
            let Some(end) = rest[1..].find(c) else {
                return Err(SyntaxError::new(at, "unterminated string literal"));
            };
            (Tok::Str(rest[1..1 + end].to_owned()), end + 2)
        } else if is_name_start(c) {
            let len = rest
                .char_indices()
                .skip(1)
                .find(|&(_, c)| !is_name_continue(c))
                .map_or(rest.len(), |(i, _)| i);
            let word = &rest[..len];
            let tok = match word {
                "true" => Tok::Bool(true),
                "false" => Tok::Bool(false),
                _ => Tok::Name(word.to_owned()),
            };
            (tok, len)
        } else if let Some(op) = OPS.iter().find(|op| rest.starts_with(**op)) {
            (Tok::Op(op), op.len())
        } else {
            return Err(SyntaxError::new(at, format!("unexpected character `{c}`")));
        };
        tokens.push(Token { tok, at });
        rest = &rest[len..];
    }
}

/// A number literal at the start of `text` (which starts with a digit).
fn number(text: &str, at: usize) -> Result<(Tok, usize), SyntaxError> {
    let bytes = text.as_bytes();
    let digits = |from: usize, hex: bool| {
        bytes[from..]
            .iter()
            .take_while(|b| {
                if hex {
                    b.is_ascii_hexdigit()
                } else {
                    b.is_ascii_digit()
                }
            })
            .count()
    };
    let suffix_error = |end: usize, what: &str| {
        let next = bytes.get(end).copied().unwrap_or(b' ');
        if next == b'.' || next.is_ascii_alphabetic() || next == b'_' {
            Err(SyntaxError::new(
                at + end,
                format!("invalid suffix on {what} literal"),
            ))
        } else {
            Ok(())
        }
    };
    if bytes.len() > 1 && bytes[0] == b'0' && matches!(bytes[1], b'x' | b'X') {
        let n = digits(2, true);
        if n == 0 {
            return Err(SyntaxError::new(at + 2, "expected hexadecimal digits"));
        }
        let end = 2 + n;
        suffix_error(end, "integer")?;
        let value = i64::from_str_radix(&text[2..end], 16)
            .map_err(|e| SyntaxError::new(at, format!("bad integer literal: {e}")))?;
        return Ok((Tok::Int(value), end));
    }
    let mut end = digits(0, false);
    let mut real = false;
    if bytes.get(end) == Some(&b'.') && bytes.get(end + 1).is_some_and(u8::is_ascii_digit) {
        end += 1 + digits(end + 1, false);
        real = true;
    }
    if matches!(bytes.get(end), Some(b'e' | b'E')) {
        let sign = usize::from(matches!(bytes.get(end + 1), Some(b'+' | b'-')));
        let n = digits(end + 1 + sign, false);
        if n > 0 {
            end += 1 + sign + n;
            real = true;
        }
    }
    suffix_error(end, if real { "real" } else { "integer" })?;
    let literal = &text[..end];
    let tok = if real {
        Tok::Real(literal.parse().expect("a checked real literal parses"))
    } else {
        Tok::Int(
            literal
                .parse()
                .map_err(|e| SyntaxError::new(at, format!("bad integer literal: {e}")))?,
        )
    };
    Ok((tok, end))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(text: &str) -> Vec<Tok> {
        tokenize(text).unwrap().into_iter().map(|t| t.tok).collect()
    }

    #[test]
    fn operators_numbers_strings_and_names() {
        assert_eq!(
            toks("x:=0x1F+2.5e1 ..'a b'"),
            vec![
                Tok::Name("x".into()),
                Tok::Op(":="),
                Tok::Int(31),
                Tok::Op("+"),
                Tok::Real(25.0),
                Tok::Op(".."),
                Tok::Str("a b".into()),
            ]
        );
        assert_eq!(
            toks("a==b != true"),
            vec![
                Tok::Name("a".into()),
                Tok::Op("=="),
                Tok::Name("b".into()),
                Tok::Op("!="),
                Tok::Bool(true),
            ]
        );
    }

    #[test]
    fn bad_literals_name_their_offset() {
        assert_eq!(tokenize("x := 3.").unwrap_err().offset, 6);
        assert_eq!(tokenize("x := 3a").unwrap_err().offset, 6);
        assert_eq!(tokenize("x := 1 $ 2").unwrap_err().offset, 7);
        assert_eq!(tokenize("x := 'abc").unwrap_err().offset, 5);
    }
}

//! The leniencies of BehaviorTree.CPP's XML reader (tinyxml2) that real tree files rely on:
//! an unescaped `&` or `<` in an attribute value (`_skipIf="a && b"`, `code="x < 3"`) and
//! text before the document element. [`repair`] rewrites them, character for character,
//! into text a strict XML reader accepts, so that lines and columns stay those of the
//! original, and says where each one was.

/// The outcome of [`repair`]: the text to parse, and what was read leniently.
pub(crate) struct Repaired {
    /// The text, with each repaired character replaced by one character.
    pub(crate) text: String,
    /// Stands for an unescaped `&` in `text` (a private-use character absent from the
    /// original).
    pub(crate) amp: char,
    /// Stands for an unescaped `<` in `text`.
    pub(crate) lt: char,
    /// Byte offsets in `text` and messages of what was repaired, in document order.
    pub(crate) notes: Vec<(usize, String)>,
}

impl Repaired {
    /// An attribute value of the parsed text as the original file has it.
    pub(crate) fn original<'a>(&self, value: &'a str) -> std::borrow::Cow<'a, str> {
        if self.notes.is_empty() || !value.contains([self.amp, self.lt]) {
            return value.into();
        }
        value
            .chars()
            .map(|c| match c {
                c if c == self.amp => '&',
                c if c == self.lt => '<',
                c => c,
            })
            .collect::<String>()
            .into()
    }
}

/// Two private-use characters that `text` does not contain.
fn placeholders(text: &str) -> (char, char) {
    let mut free = ('\u{E000}'..='\u{F8FF}').filter(|c| !text.contains(*c));
    let amp = free.next().unwrap_or('\u{E000}');
    let lt = free.next().unwrap_or('\u{E001}');
    (amp, lt)
}

/// Whether `rest` (the text after a `&`) starts with a reference XML defines: one of the
/// five predefined entities or a character reference.
fn is_reference(rest: &str) -> bool {
    let Some(end) = rest.find(';').filter(|&end| end <= 10) else {
        return false;
    };
    let name = &rest[..end];
    match name.strip_prefix('#') {
        Some(hex) if hex.starts_with('x') => {
            hex.len() > 1 && hex[1..].chars().all(|c| c.is_ascii_hexdigit())
        }
        Some(dec) => !dec.is_empty() && dec.chars().all(|c| c.is_ascii_digit()),
        None => matches!(name, "lt" | "gt" | "amp" | "quot" | "apos"),
    }
}

/// Rewrites the leniencies of `xml` (see the module docs); text without them is returned
/// unchanged with no notes.
pub(crate) fn repair(xml: &str) -> Repaired {
    let (amp, lt) = placeholders(xml);
    let mut out = String::with_capacity(xml.len());
    let mut notes = Vec::new();
    let bytes = xml.as_bytes();
    let mut i = 0;
    let mut seen_element = false;
    let mut text_noted = false;
    while i < xml.len() {
        let rest = &xml[i..];
        let skip_to = |open: &str, close: &str| {
            rest.starts_with(open)
                .then(|| rest.find(close).map_or(xml.len(), |e| i + e + close.len()))
        };
        if let Some(end) = skip_to("<!--", "-->")
            .or_else(|| skip_to("<![CDATA[", "]]>"))
            .or_else(|| skip_to("<?", "?>"))
            .or_else(|| skip_to("<!", ">"))
        {
            out.push_str(&xml[i..end]);
            i = end;
            continue;
        }
        if bytes[i] == b'<' {
            seen_element = true;
            i = tag(xml, i, &mut out, &mut notes, amp, lt);
            continue;
        }
        let c = rest.chars().next().expect("not at the end");
        let bom = i == 0 && c == '\u{FEFF}';
        if !(seen_element || c.is_whitespace() || bom) {
            if !text_noted {
                notes.push((
                    out.len(),
                    "text before the document element, ignored as BehaviorTree.CPP ignores it"
                        .to_owned(),
                ));
                text_noted = true;
            }
            out.push(' ');
        } else {
            out.push(c);
        }
        i += c.len_utf8();
    }
    Repaired {
        text: out,
        amp,
        lt,
        notes,
    }
}

/// Copies the tag that starts at `start` into `out`, repairing its attribute values;
/// returns the offset after it.
fn tag(
    xml: &str,
    start: usize,
    out: &mut String,
    notes: &mut Vec<(usize, String)>,
    amp: char,
    lt: char,
) -> usize {
    let mut quote: Option<char> = None;
    let mut noted = false;
    for (k, c) in xml[start..].char_indices() {
        let at = start + k;
        match (quote, c) {
            (None, '>') if k > 0 => {
                out.push('>');
                return at + 1;
            }
            (None, '"' | '\'') => {
                quote = Some(c);
                noted = false;
                out.push(c);
            }
            (Some(q), c) if c == q => {
                quote = None;
                out.push(c);
            }
            (Some(_), '&') if !is_reference(&xml[at + 1..]) => {
                note_value(out, notes, &mut noted);
                out.push(amp);
            }
            (Some(_), '<') => {
                note_value(out, notes, &mut noted);
                out.push(lt);
            }
            (_, c) => out.push(c),
        }
    }
    xml.len()
}

fn note_value(out: &str, notes: &mut Vec<(usize, String)>, noted: &mut bool) {
    if !*noted {
        notes.push((
            out.len(),
            "unescaped `&` or `<` in an attribute value, read literally as BehaviorTree.CPP \
             reads it (write `&amp;` and `&lt;`)"
                .to_owned(),
        ));
        *noted = true;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn leniencies_are_repaired_in_place_and_noted() {
        let xml = "junk\n<root a=\"x && y &amp; z < 3\" b='&#x41;'><!-- & < --></root>";
        let r = repair(xml);
        assert_eq!(r.text.chars().count(), xml.chars().count());
        assert_eq!(r.notes.len(), 2);
        let doc = roxmltree::Document::parse(&r.text).unwrap();
        let root = doc.root_element();
        assert_eq!(r.original(root.attribute("a").unwrap()), "x && y & z < 3");
        assert_eq!(root.attribute("b"), Some("A"));
    }

    #[test]
    fn strict_xml_is_unchanged() {
        let xml = "<?xml version=\"1.0\"?>\n<root a=\"&lt;&gt;\"><x/></root>";
        let r = repair(xml);
        assert_eq!(r.text, xml);
        assert!(r.notes.is_empty());
    }
}

//! Bad scripts never panic: random sequences of script tokens (most of them not valid
//! scripts) and random text, in a Script node and in a pre-condition attribute, are
//! either a load error that names the attribute's place and a column inside the script,
//! or a tree whose ticks return a status or an error.

use classical_bt::{Factory, LoadErrorKind};
use proptest::prelude::*;

/// Tokens of the language, pieces of tokens and characters it does not know.
const TOKENS: &[&str] = &[
    "x", "n", "s", "@n", "@", "Blue", ":=", "=", "+=", "-=", "*=", "/=", "+", "-", "*", "/", "..",
    "&&", "||", "!", "~", "&", "|", "^", "==", "!=", "<", "<=", ">", ">=", "?", ":", ";", "(", ")",
    "1", "0", "2.5", "1e3", "1e", "0x1F", "0x", "3a", ".5", "true", "false", "'a'", "'", "\"b\"",
    "\"", "''", "%", "#", "\\", "é", "€", "\t", " ", "{", "}", "[",
];

/// XML-escapes `text` for an attribute value.
fn attribute(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('\t', "&#9;")
}

/// Builds and ticks a tree with `script` in attribute `at` of line 4; panics only if the
/// engine does something other than a status, a tick error or a script load error.
fn try_script(script: &str, at: &str) {
    let body = match at {
        "code" => format!("<Script code=\"{}\"/>", attribute(script)),
        _ => format!("<AlwaysSuccess {at}=\"{}\"/>", attribute(script)),
    };
    let xml = format!(
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Sequence>\n\
         <Script code=\"n := 1; s := 'a'\"/>{body}\n</Sequence>\n</BehaviorTree>\n</root>"
    );
    let mut factory = Factory::new();
    factory.register_scripting_enum("Blue", 2).unwrap();
    match factory.build_from_xml(&xml, "fuzz.xml") {
        Ok(mut tree) => {
            for _ in 0..2 {
                let _ = tree.tick_once();
            }
        }
        Err(e) => {
            assert_eq!(e.position.source, "fuzz.xml");
            assert_eq!(e.position.line, 4, "{script:?}: {e}");
            let LoadErrorKind::Script {
                attribute, column, ..
            } = &e.kind
            else {
                // `{key}` names a script kept in the blackboard, which is refused.
                let pointer = script.trim().starts_with('{') && script.trim().ends_with('}');
                assert!(
                    pointer && matches!(e.kind, LoadErrorKind::Unsupported(_)),
                    "{script:?}: not a script error: {e}"
                );
                return;
            };
            assert_eq!(attribute, at);
            let chars = script.chars().count();
            assert!(
                (1..=chars + 1).contains(column),
                "{script:?}: column {column} outside the script: {e}"
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn token_soups_never_panic(
        tokens in prop::collection::vec(prop::sample::select(TOKENS), 0..16),
        spaced in any::<bool>(),
        attribute in prop::sample::select(&["code", "_skipIf", "_post"][..]),
    ) {
        let script = tokens.join(if spaced { " " } else { "" });
        try_script(&script, attribute);
    }

    #[test]
    fn random_text_never_panics(script in "\\PC{0,24}") {
        try_script(&script, "code");
    }
}

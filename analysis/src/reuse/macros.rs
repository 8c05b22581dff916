//! The types an item-position macro invocation defines, without expanding it: a
//! `macro_rules!` rule whose body declares `struct $name` (or `enum`, `union`, `trait`,
//! `type`) for a matcher fragment `$name:ident` followed by punctuation (`$name:ident :`,
//! `$name:ident =>`) defines, at an invocation of the macro, every name of the invocation's
//! top level followed by that punctuation (`define_service! { pub PlanTour: ".." {..} }`
//! defines `PlanTour`). The defined type is an item over the invocation's lines, so paths
//! to it resolve and reach the invocation.

use proc_macro2::{Delimiter, TokenStream, TokenTree};

use super::model::{Def, ItemId, ItemKind, Program, RefKind, StructStyle};
use super::resolve::{Resolved, Resolver};

/// Keywords that declare a type from the name after them.
const DECLARING: &[&str] = &["struct", "enum", "union", "trait", "type"];

/// The punctuation after each `$name:ident` fragment of a rule's matcher whose name the
/// rule's body declares as a type (one entry per such fragment).
pub fn anchors(definition: TokenStream) -> Vec<String> {
    let tokens: Vec<TokenTree> = definition.into_iter().collect();
    let mut out = Vec::new();
    for window in tokens.windows(4) {
        let [
            TokenTree::Group(matcher),
            TokenTree::Punct(eq),
            TokenTree::Punct(gt),
            TokenTree::Group(body),
        ] = window
        else {
            continue;
        };
        if eq.as_char() != '=' || gt.as_char() != '>' || matcher.delimiter() == Delimiter::None {
            continue;
        }
        let declared = declared_names(body.stream());
        let matcher: Vec<TokenTree> = matcher.stream().into_iter().collect();
        for (i, window) in matcher.windows(4).enumerate() {
            let [
                TokenTree::Punct(dollar),
                TokenTree::Ident(name),
                TokenTree::Punct(colon),
                TokenTree::Ident(fragment),
            ] = window
            else {
                continue;
            };
            if dollar.as_char() == '$'
                && colon.as_char() == ':'
                && fragment == "ident"
                && declared.contains(&name.to_string())
            {
                let anchor = punctuation(&matcher[i + 4..]);
                if !anchor.is_empty() {
                    out.push(anchor);
                }
            }
        }
    }
    out
}

/// Names `$x` that follow a declaring keyword anywhere in a rule's body.
fn declared_names(body: TokenStream) -> Vec<String> {
    let mut out = Vec::new();
    let mut pending = vec![body];
    while let Some(stream) = pending.pop() {
        let tokens: Vec<TokenTree> = stream.into_iter().collect();
        for (i, token) in tokens.iter().enumerate() {
            match token {
                TokenTree::Group(g) => pending.push(g.stream()),
                TokenTree::Ident(keyword) if DECLARING.contains(&keyword.to_string().as_str()) => {
                    if let (Some(TokenTree::Punct(d)), Some(TokenTree::Ident(name))) =
                        (tokens.get(i + 1), tokens.get(i + 2))
                        && d.as_char() == '$'
                    {
                        out.push(name.to_string());
                    }
                }
                _ => {}
            }
        }
    }
    out
}

/// Up to two punctuation characters at the start of `tokens` (a `$` starts the next
/// fragment, not punctuation).
fn punctuation(tokens: &[TokenTree]) -> String {
    tokens
        .iter()
        .take(2)
        .map_while(|t| match t {
            TokenTree::Punct(p) if p.as_char() != '$' => Some(p.as_char()),
            _ => None,
        })
        .collect()
}

/// The top-level names of an invocation with the punctuation after each.
pub fn top_level_names(invocation: TokenStream) -> Vec<(String, String)> {
    let tokens: Vec<TokenTree> = invocation.into_iter().collect();
    tokens
        .iter()
        .enumerate()
        .filter_map(|(i, t)| match t {
            TokenTree::Ident(name) => Some((name.to_string(), punctuation(&tokens[i + 1..]))),
            _ => None,
        })
        .collect()
}

/// Defines, in the module of each item-position invocation, the types its macro's rules
/// declare (see the module docs), as unit-struct items over the invocation's lines.
pub fn define_generated_types(program: &mut Program) {
    let mut new = Vec::new();
    {
        let resolver = Resolver::new(program);
        for (call, item) in program.items.enumerate() {
            if item.kind != ItemKind::MacroCall || item.invocation_names.is_empty() {
                continue;
            }
            let Some(path) = item.refs.iter().find(|r| r.kind == RefKind::Macro) else {
                continue;
            };
            let context = resolver.item_context(call);
            let Resolved::Def {
                def: Def::Item(definition),
                ..
            } = resolver.resolve(context, &path.path, RefKind::Macro)
            else {
                continue;
            };
            let anchors = &program.items[definition].macro_anchors;
            for (name, after) in &item.invocation_names {
                if anchors.iter().any(|a| after.starts_with(a.as_str())) {
                    new.push((call, name.clone()));
                }
            }
        }
    }
    for (call, name) in new {
        define_type(program, call, name);
    }
}

fn define_type(program: &mut Program, call: ItemId, name: String) {
    let invocation = &program.items[call];
    let module = invocation.module;
    let item = super::model::Item {
        name: name.clone(),
        kind: ItemKind::Struct(StructStyle::Unit),
        module,
        impl_of: None,
        trait_of: None,
        first_line: invocation.first_line,
        last_line: invocation.last_line,
        refs: Vec::new(),
        scope: Default::default(),
        opaque: Vec::new(),
        literals: Vec::new(),
        macro_anchors: Vec::new(),
        invocation_names: Vec::new(),
    };
    let id = program.items.push(item);
    program.modules[module]
        .defs
        .entry(name)
        .or_default()
        .push(Def::Item(id));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declared_fragments_and_their_anchors() {
        let definition: TokenStream = "($(#[$a:meta])* $vis:vis $service:ident : $name:literal { $($x:tt)* }) => { $vis struct $service; impl X for $service {} }; ($t:ty => $n:literal) => { impl Y for $t {} };"
            .parse()
            .unwrap();
        assert_eq!(anchors(definition), [":"]);
        let invocation: TokenStream =
            "#[doc = \"x\"] pub PlanTour: \"a/srv/PlanTour\" { request: A, response: B }"
                .parse()
                .unwrap();
        let names = top_level_names(invocation);
        assert_eq!(
            names,
            [
                ("pub".to_string(), String::new()),
                ("PlanTour".to_string(), ":".to_string())
            ]
        );
    }
}

//! Collects the raw references of one item with a syn visitor: paths in types, expressions,
//! calls, struct literals and patterns, methods called by name, the macro of each
//! invocation, and references inside macro bodies (parsed as expressions or statements, or
//! else scanned token by token for paths). Attributes and visibilities are not references.
//! The turbofish types and closures of registration calls are marked with the registration
//! they belong to: registering a node builder reaches nothing until the registered id is
//! used. String literals are collected too: they are the node ids an item may use.

use std::collections::HashSet;

use proc_macro2::Span;
use syn::parse::{ParseStream, Parser};
use syn::punctuated::Punctuated;
use syn::visit::{self, Visit};
use syn::{Expr, Token};

use super::model::{RawRef, RefKind, Registration, UseEntry};
use super::parse::flatten_use;

/// A macro whose body the collector could not read.
#[derive(Debug, Clone)]
pub struct OpaqueMacro {
    /// The macro's name.
    pub name: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
}

/// The visitor.
#[derive(Debug)]
pub struct Collector<'a> {
    /// The references found.
    pub refs: Vec<RawRef>,
    /// Block-level `use` declarations found.
    pub local_uses: Vec<UseEntry>,
    /// Macros whose bodies were not readable.
    pub opaque: Vec<OpaqueMacro>,
    /// String literals (registration ids excepted).
    pub literals: Vec<String>,
    /// Names of items declared in blocks (`fn f() { const N: usize = 3; .. }`).
    pub local_items: Vec<String>,
    registration: &'a HashSet<String>,
    /// The registration call being visited, if any.
    inside: Option<Registration>,
}

impl<'a> Collector<'a> {
    /// A collector that treats calls of these names as registrations.
    pub fn new(registration: &'a HashSet<String>) -> Self {
        Collector {
            refs: Vec::new(),
            local_uses: Vec::new(),
            opaque: Vec::new(),
            literals: Vec::new(),
            local_items: Vec::new(),
            registration,
            inside: None,
        }
    }

    fn push(&mut self, kind: RefKind, path: Vec<String>, span: Span) {
        let start = span.start();
        self.refs.push(RawRef {
            kind,
            path,
            line: start.line,
            column: start.column + 1,
            literal: None,
            scanned: false,
            registration: self.inside.clone(),
        });
    }

    /// Visits `visit` as part of the registration call whose first argument is `id`.
    fn in_registration(&mut self, id: Option<&Expr>, visit: impl FnOnce(&mut Self)) {
        let outer = self.inside.take();
        self.inside = Some(match string_literal(id) {
            Some(id) => Registration::Id(id),
            None => Registration::Unnamed,
        });
        visit(self);
        self.inside = outer;
    }

    /// Records a path of this kind (and visits its generic arguments).
    pub fn path(&mut self, qself: Option<&syn::QSelf>, path: &syn::Path, kind: RefKind) {
        self.path_with(qself, path, kind, true);
    }

    fn path_with(
        &mut self,
        qself: Option<&syn::QSelf>,
        path: &syn::Path,
        kind: RefKind,
        generic_args: bool,
    ) {
        let segments: Vec<String> = path.segments.iter().map(|s| s.ident.to_string()).collect();
        let span = path
            .segments
            .first()
            .map_or_else(Span::call_site, |s| s.ident.span());
        match qself {
            Some(q) => {
                self.visit_type(&q.ty);
                if q.position > 0 {
                    self.push(RefKind::Type, segments[..q.position].to_vec(), span);
                }
                if let Some(last) = segments.get(q.position) {
                    self.push(RefKind::Method, vec![last.clone()], span);
                }
            }
            None => {
                let is_receiver = segments.len() == 1 && segments[0] == "self";
                if !is_receiver {
                    self.push(kind, segments, span);
                }
            }
        }
        if generic_args {
            for segment in &path.segments {
                self.visit_path_arguments(&segment.arguments);
            }
        }
    }

    fn is_registration(&self, name: &str) -> bool {
        self.registration.contains(name)
    }

    fn macro_body(&mut self, mac: &syn::Macro) {
        let name = mac
            .path
            .segments
            .last()
            .map(|s| s.ident.to_string())
            .unwrap_or_default();
        if name == "macro_rules" {
            return;
        }
        self.path_with(None, &mac.path, RefKind::Macro, false);
        let tokens = mac.tokens.clone();
        if tokens.is_empty() {
            return;
        }
        if let Ok(exprs) = Punctuated::<Expr, Token![,]>::parse_terminated.parse2(tokens.clone()) {
            for expr in &exprs {
                self.visit_expr(expr);
            }
            return;
        }
        if let Ok((value, count)) = parse_repeat.parse2(tokens.clone()) {
            self.visit_expr(&value);
            self.visit_expr(&count);
            return;
        }
        if let Ok(stmts) = syn::Block::parse_within.parse2(tokens.clone()) {
            for stmt in &stmts {
                self.visit_stmt(stmt);
            }
            return;
        }
        if let Ok((value, pattern, guard)) = parse_pattern_args.parse2(tokens) {
            self.visit_expr(&value);
            self.visit_pat(&pattern);
            if let Some(guard) = &guard {
                self.visit_expr(guard);
            }
            return;
        }
        let mut scanned = scan_paths(mac.tokens.clone());
        for r in &mut scanned {
            r.registration = self.inside.clone();
        }
        self.refs.extend(scanned);
        let start = mac
            .path
            .segments
            .first()
            .map_or_else(|| Span::call_site().start(), |s| s.ident.span().start());
        self.opaque.push(OpaqueMacro {
            name,
            line: start.line,
            column: start.column + 1,
        });
    }
}

/// The value of a string literal expression.
fn string_literal(expr: Option<&Expr>) -> Option<String> {
    match expr? {
        Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Str(s),
            ..
        }) => Some(s.value()),
        _ => None,
    }
}

/// Words that start no path.
const KEYWORDS: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "dyn", "else", "enum", "extern", "false",
    "fn", "for", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref",
    "return", "static", "struct", "trait", "true", "type", "union", "unsafe", "use", "where",
    "while",
];

/// The paths in tokens that do not parse as Rust (a macro's rules, an unusual invocation):
/// every `a::b::C` outside a `$metavariable`, `$crate` read as `crate`, a path before a
/// parenthesized group as a call, a name after `.` before one as a method call. Walked with
/// an explicit stack; every reference is marked as scanned.
pub fn scan_paths(tokens: proc_macro2::TokenStream) -> Vec<RawRef> {
    use proc_macro2::TokenTree;
    let mut out = Vec::new();
    let mut pending = vec![tokens];
    while let Some(stream) = pending.pop() {
        let tokens: Vec<TokenTree> = stream.into_iter().collect();
        let punct = |i: usize, c: char| matches!(tokens.get(i), Some(TokenTree::Punct(p)) if p.as_char() == c);
        let ident = |i: usize| match tokens.get(i) {
            Some(TokenTree::Ident(id)) => Some(id.to_string()),
            _ => None,
        };
        let paren = |i: usize| matches!(tokens.get(i), Some(TokenTree::Group(g)) if g.delimiter() == proc_macro2::Delimiter::Parenthesis);
        let mut i = 0;
        while i < tokens.len() {
            if let TokenTree::Group(g) = &tokens[i] {
                pending.push(g.stream());
                i += 1;
                continue;
            }
            let start = tokens[i].span().start();
            let mut segments = Vec::new();
            if punct(i, '$') {
                if ident(i + 1).as_deref() == Some("crate") {
                    segments.push("crate".to_string());
                }
                i += 2;
                if segments.is_empty() {
                    continue;
                }
            } else if let Some(word) = ident(i) {
                let after_dot = i > 0 && punct(i - 1, '.');
                i += 1;
                if after_dot {
                    if paren(i) {
                        out.push(scanned(RefKind::Method, vec![word], start));
                    }
                    continue;
                }
                let starts_path = punct(i, ':') && punct(i + 1, ':');
                let special = ["self", "super", "crate", "Self"].contains(&word.as_str());
                if KEYWORDS.contains(&word.as_str()) || (special && !starts_path) {
                    continue;
                }
                segments.push(word);
            } else {
                i += 1;
                continue;
            }
            while punct(i, ':') && punct(i + 1, ':') {
                let Some(next) = ident(i + 2) else { break };
                segments.push(next);
                i += 3;
            }
            let kind = if paren(i) {
                RefKind::Call
            } else {
                RefKind::Type
            };
            out.push(scanned(kind, segments, start));
        }
    }
    out
}

fn scanned(kind: RefKind, path: Vec<String>, start: proc_macro2::LineColumn) -> RawRef {
    RawRef {
        kind,
        path,
        line: start.line,
        column: start.column + 1,
        literal: None,
        scanned: true,
        registration: None,
    }
}

/// `value; count`, as in `vec![x; n]`.
fn parse_repeat(input: ParseStream<'_>) -> syn::Result<(Expr, Expr)> {
    let value: Expr = input.parse()?;
    input.parse::<Token![;]>()?;
    let count: Expr = input.parse()?;
    Ok((value, count))
}

/// `expr, pattern [if guard]`, as in `matches!(x, Some(_) if ok)`.
fn parse_pattern_args(input: ParseStream<'_>) -> syn::Result<(Expr, syn::Pat, Option<Expr>)> {
    let value: Expr = input.parse()?;
    input.parse::<Token![,]>()?;
    let pattern = syn::Pat::parse_multi_with_leading_vert(input)?;
    let guard = if input.parse::<Token![if]>().is_ok() {
        Some(input.parse()?)
    } else {
        None
    };
    let _: Option<Token![,]> = input.parse()?;
    Ok((value, pattern, guard))
}

impl<'ast> Visit<'ast> for Collector<'_> {
    fn visit_attribute(&mut self, _: &'ast syn::Attribute) {}

    fn visit_visibility(&mut self, _: &'ast syn::Visibility) {}

    fn visit_receiver(&mut self, r: &'ast syn::Receiver) {
        // `&self` carries a synthesized `Self` type, which is no reference
        if r.colon_token.is_some() {
            self.visit_type(&r.ty);
        }
    }

    fn visit_expr_path(&mut self, e: &'ast syn::ExprPath) {
        self.path(e.qself.as_ref(), &e.path, RefKind::Value);
    }

    fn visit_expr_call(&mut self, e: &'ast syn::ExprCall) {
        let Expr::Path(func) = &*e.func else {
            self.visit_expr(&e.func);
            for arg in &e.args {
                self.visit_expr(arg);
            }
            return;
        };
        let name = func.path.segments.last().map(|s| s.ident.to_string());
        let registration = name.is_some_and(|n| self.is_registration(&n));
        self.path_with(
            func.qself.as_ref(),
            &func.path,
            RefKind::Call,
            !registration,
        );
        let literal = string_literal(e.args.first());
        if let Some(last) = self.refs.last_mut()
            && last.kind == RefKind::Call
        {
            last.literal = literal.clone();
        }
        if !registration {
            for arg in &e.args {
                self.visit_expr(arg);
            }
            return;
        }
        // a registration's turbofish (`register::<Node>(..)`) and closures name no instance
        // until the registered id is used; its id is no literal the item uses
        self.in_registration(e.args.first(), |c| {
            for segment in &func.path.segments {
                c.visit_path_arguments(&segment.arguments);
            }
        });
        let skip = usize::from(literal.is_some());
        for arg in e.args.iter().skip(skip) {
            if matches!(arg, Expr::Closure(_)) {
                self.in_registration(e.args.first(), |c| c.visit_expr(arg));
            } else {
                self.visit_expr(arg);
            }
        }
    }

    fn visit_expr_method_call(&mut self, e: &'ast syn::ExprMethodCall) {
        let name = e.method.to_string();
        self.push(RefKind::Method, vec![name.clone()], e.method.span());
        let literal = string_literal(e.args.first());
        if let Some(last) = self.refs.last_mut() {
            last.literal = literal.clone();
        }
        self.visit_expr(&e.receiver);
        let registration = self.is_registration(&name);
        if let Some(turbofish) = &e.turbofish {
            if registration {
                self.in_registration(e.args.first(), |c| {
                    c.visit_angle_bracketed_generic_arguments(turbofish)
                });
            } else {
                self.visit_angle_bracketed_generic_arguments(turbofish);
            }
        }
        let skip = usize::from(registration && literal.is_some());
        for arg in e.args.iter().skip(skip) {
            if registration && matches!(arg, Expr::Closure(_)) {
                self.in_registration(e.args.first(), |c| c.visit_expr(arg));
            } else {
                self.visit_expr(arg);
            }
        }
    }

    fn visit_stmt(&mut self, stmt: &'ast syn::Stmt) {
        if let syn::Stmt::Item(item) = stmt {
            let name = match item {
                syn::Item::Const(i) => Some(&i.ident),
                syn::Item::Enum(i) => Some(&i.ident),
                syn::Item::Fn(i) => Some(&i.sig.ident),
                syn::Item::Static(i) => Some(&i.ident),
                syn::Item::Struct(i) => Some(&i.ident),
                syn::Item::Trait(i) => Some(&i.ident),
                syn::Item::Type(i) => Some(&i.ident),
                syn::Item::Union(i) => Some(&i.ident),
                _ => None,
            };
            self.local_items.extend(name.map(ToString::to_string));
        }
        visit::visit_stmt(self, stmt);
    }

    fn visit_lit_str(&mut self, s: &'ast syn::LitStr) {
        self.literals.push(s.value());
    }

    fn visit_expr_struct(&mut self, e: &'ast syn::ExprStruct) {
        self.path(e.qself.as_ref(), &e.path, RefKind::Construct);
        for field in &e.fields {
            self.visit_expr(&field.expr);
        }
        if let Some(rest) = &e.rest {
            self.visit_expr(rest);
        }
    }

    fn visit_type_path(&mut self, t: &'ast syn::TypePath) {
        self.path(t.qself.as_ref(), &t.path, RefKind::Type);
    }

    fn visit_trait_bound(&mut self, b: &'ast syn::TraitBound) {
        self.path(None, &b.path, RefKind::Type);
    }

    fn visit_pat(&mut self, p: &'ast syn::Pat) {
        match p {
            syn::Pat::Path(e) => self.path(e.qself.as_ref(), &e.path, RefKind::Pattern),
            syn::Pat::TupleStruct(t) => {
                self.path(t.qself.as_ref(), &t.path, RefKind::Pattern);
                for elem in &t.elems {
                    self.visit_pat(elem);
                }
            }
            syn::Pat::Struct(s) => {
                self.path(s.qself.as_ref(), &s.path, RefKind::Pattern);
                for field in &s.fields {
                    self.visit_pat(&field.pat);
                }
            }
            other => visit::visit_pat(self, other),
        }
    }

    fn visit_macro(&mut self, mac: &'ast syn::Macro) {
        self.macro_body(mac);
    }

    fn visit_item_use(&mut self, u: &'ast syn::ItemUse) {
        let mut entries = Vec::new();
        let mut globs = Vec::new();
        flatten_use(&u.tree, &mut Vec::new(), &mut entries, &mut globs);
        self.local_uses.extend(entries);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn collect(src: &str) -> Collector<'static> {
        static REG: std::sync::OnceLock<HashSet<String>> = std::sync::OnceLock::new();
        let reg = REG.get_or_init(|| ["register".to_string()].into_iter().collect());
        let file = syn::parse_file(src).unwrap();
        let mut c = Collector::new(reg);
        c.visit_file(&file);
        c
    }

    fn show(c: &Collector<'_>) -> Vec<String> {
        c.refs
            .iter()
            .map(|r| {
                let mark = match (&r.registration, r.scanned) {
                    (Some(Registration::Id(id)), _) => format!(" in {id}"),
                    (Some(Registration::Unnamed), _) => " in ?".to_string(),
                    (None, true) => " scanned".to_string(),
                    (None, false) => String::new(),
                };
                format!("{:?} {}{mark}", r.kind, r.path.join("::"))
            })
            .collect()
    }

    #[test]
    fn paths_calls_literals_methods_and_macros() {
        let c = collect(
            "#[derive(Debug)] pub(crate) fn f(a: Vec<Foo>) -> Bar {
                let s = S { x: a.len() };
                let v = vec![m::make(), Unit];
                match s { P::Q(_) => {} }
                <T as Tr>::go(&s);
                self.reg.register::<Hidden>(\"x\", |b| Hidden2::new(b));
                register::<Hidden3>(|| Hidden4);
                Bar::new()
            }",
        );
        assert_eq!(
            show(&c),
            [
                "Type Vec",
                "Type Foo",
                "Type Bar",
                "Construct S",
                "Method len",
                "Value a",
                "Macro vec",
                "Call m::make",
                "Value Unit",
                "Value s",
                "Pattern P::Q",
                "Type T",
                "Type Tr",
                "Method go",
                "Value s",
                "Method register",
                "Type Hidden in x",
                "Call Hidden2::new in x",
                "Value b in x",
                "Call register",
                "Type Hidden3 in ?",
                "Value Hidden4 in ?",
                "Call Bar::new",
            ]
        );
        assert!(c.literals.is_empty(), "{:?}", c.literals);
        assert_eq!(c.refs[3].line, 2);
    }

    #[test]
    fn repeat_and_matches_macros_and_local_uses() {
        let c = collect(
            "fn f() { use a::{b as c, d::*}; const N: u8 = 1; let x = vec![Z::new(); N]; \
             let y = matches!(x, K::A | K::B if ok()); opaque!(=> ??); }",
        );
        assert_eq!(c.local_uses.len(), 1);
        assert_eq!(c.local_items, ["N"]);
        assert_eq!(c.local_uses[0].name, "c");
        assert_eq!(c.local_uses[0].path, ["a", "b"]);
        let s = show(&c);
        assert!(s.contains(&"Macro vec".to_string()), "{s:?}");
        assert!(s.contains(&"Macro opaque".to_string()), "{s:?}");
        assert!(s.contains(&"Call Z::new".to_string()), "{s:?}");
        assert!(s.contains(&"Pattern K::B".to_string()), "{s:?}");
        assert!(s.contains(&"Call ok".to_string()), "{s:?}");
        assert_eq!(c.opaque.len(), 1);
        assert_eq!(c.opaque[0].name, "opaque");
    }

    #[test]
    fn token_scan_finds_paths_calls_and_methods_outside_metavariables() {
        let tokens: proc_macro2::TokenStream = "($t:ty => $name:literal) => { impl $crate::msg::Message for $t { fn f() { ::helper::go(x.send(1)); Self::new } } }"
            .parse()
            .unwrap();
        let found: Vec<String> = scan_paths(tokens)
            .iter()
            .map(|r| format!("{:?} {}", r.kind, r.path.join("::")))
            .collect();
        assert_eq!(
            found,
            [
                "Type crate::msg::Message",
                "Call f",
                "Call helper::go",
                "Type Self::new",
                "Type x",
                "Method send",
                "Type ty",
                "Type literal",
            ]
        );
    }
}

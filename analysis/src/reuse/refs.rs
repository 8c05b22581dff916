//! Collects the raw references of one item with a syn visitor: paths in types, expressions,
//! calls, struct literals and patterns, methods called by name, and references inside macro
//! bodies that parse as expressions or statements. Attributes and visibilities are not
//! references. Arguments of registration calls (their turbofish types and closures) are
//! skipped: registering a node builder reaches nothing.

use std::collections::HashSet;

use proc_macro2::Span;
use syn::parse::{ParseStream, Parser};
use syn::punctuated::Punctuated;
use syn::visit::{self, Visit};
use syn::{Expr, Token};

use super::model::{RawRef, RefKind, UseEntry};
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
    registration: &'a HashSet<String>,
}

impl<'a> Collector<'a> {
    /// A collector that treats calls of these names as registrations.
    pub fn new(registration: &'a HashSet<String>) -> Self {
        Collector {
            refs: Vec::new(),
            local_uses: Vec::new(),
            opaque: Vec::new(),
            registration,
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
        });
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
        if let Expr::Path(func) = &*e.func {
            let name = func.path.segments.last().map(|s| s.ident.to_string());
            let registration = name.is_some_and(|n| self.is_registration(&n));
            // a registration's turbofish (`register::<Node>(..)`) names no instance
            self.path_with(
                func.qself.as_ref(),
                &func.path,
                RefKind::Call,
                !registration,
            );
            if let Some(syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Str(s),
                ..
            })) = e.args.first()
                && let Some(last) = self.refs.last_mut()
                && last.kind == RefKind::Call
            {
                last.literal = Some(s.value());
            }
            if registration {
                for arg in &e.args {
                    if !matches!(arg, Expr::Closure(_)) {
                        self.visit_expr(arg);
                    }
                }
                return;
            }
        } else {
            self.visit_expr(&e.func);
        }
        for arg in &e.args {
            self.visit_expr(arg);
        }
    }

    fn visit_expr_method_call(&mut self, e: &'ast syn::ExprMethodCall) {
        let name = e.method.to_string();
        self.push(RefKind::Method, vec![name.clone()], e.method.span());
        self.visit_expr(&e.receiver);
        let registration = self.is_registration(&name);
        if !registration && let Some(turbofish) = &e.turbofish {
            self.visit_angle_bracketed_generic_arguments(turbofish);
        }
        for arg in &e.args {
            if !(registration && matches!(arg, Expr::Closure(_))) {
                self.visit_expr(arg);
            }
        }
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
            .map(|r| format!("{:?} {}", r.kind, r.path.join("::")))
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
                "Call m::make",
                "Value Unit",
                "Value s",
                "Pattern P::Q",
                "Type T",
                "Type Tr",
                "Method go",
                "Value s",
                "Method register",
                "Call register",
                "Call Bar::new",
            ]
        );
        assert_eq!(c.refs[3].line, 2);
    }

    #[test]
    fn repeat_and_matches_macros_and_local_uses() {
        let c = collect(
            "fn f() { use a::{b as c, d::*}; let x = vec![Z::new(); 3]; \
             let y = matches!(x, K::A | K::B if ok()); opaque!(=> ??); }",
        );
        assert_eq!(c.local_uses.len(), 1);
        assert_eq!(c.local_uses[0].name, "c");
        assert_eq!(c.local_uses[0].path, ["a", "b"]);
        let s = show(&c);
        assert!(s.contains(&"Call Z::new".to_string()), "{s:?}");
        assert!(s.contains(&"Pattern K::B".to_string()), "{s:?}");
        assert!(s.contains(&"Call ok".to_string()), "{s:?}");
        assert_eq!(c.opaque.len(), 1);
        assert_eq!(c.opaque[0].name, "opaque");
    }
}

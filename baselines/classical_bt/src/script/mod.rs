//! BehaviorTree.CPP's scripting language: small programs over blackboard entries, used by
//! the Script, ScriptCondition and Precondition nodes and by the pre- and post-condition
//! attributes (`_skipIf`, `_onSuccess`, ...).
//!
//! A script is one or more expressions separated by `;`. It has assignments (`:=` creates
//! an entry, `=` assigns an existing one, `+=`, `-=`, `*=`, `/=`), arithmetic (`+ - * /`),
//! comparisons (`== != < > <= >=`, chainable as in `0 < x < 10`), logic (`&& || !`),
//! bitwise operators (`& | ^ ~`), the ternary `c ? a : b`, parentheses, string literals in
//! single or double quotes joined with `..`, integers (also `0x1F`), reals (`2.5`, `1e3`),
//! `true` and `false`, enum names registered with
//! [`Factory::register_scripting_enum`](crate::Factory::register_scripting_enum), and
//! blackboard keys (`@key` is a key of the root tree). Its value is the last expression's.
//!
//! Typing follows BehaviorTree.CPP: arithmetic, comparisons and logic yield reals;
//! integers stay integers only as literals and in entries. An entry's type is fixed by the
//! port that declares it or by the first value a script assigns to it; a later assignment
//! converts to that type when it can do so without loss and is otherwise an error naming
//! the script and the entry. Scripts are parsed once, when the tree is built; a syntax
//! error is a load error, and so is a script nested more than 200 levels deep or longer
//! than 2000 tokens.

mod ast;
mod error;
mod eval;
mod lexer;
mod load;
mod parser;
mod ports;
mod value;

use std::collections::HashMap;
use std::rc::Rc;

pub(crate) use error::SyntaxError;
pub use ports::script_port;
pub(crate) use value::Value;

use crate::blackboard::{Blackboard, BlackboardScope, EntryId};
use crate::error::BtErrorKind;

/// Registered enum names and their values.
pub(crate) type Enums = Rc<HashMap<String, i32>>;

/// A parsed script, ready to run against the blackboard it was resolved in.
pub(crate) struct Script {
    text: Box<str>,
    statements: Vec<ast::Expr>,
    enums: Enums,
}

impl std::fmt::Debug for Script {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_tuple("Script").field(&self.text).finish()
    }
}

/// Resolves the names of a script to the entries of one blackboard scope.
struct ScopeNames<'a> {
    bb: &'a mut Blackboard,
    scope: usize,
    enums: &'a HashMap<String, i32>,
}

impl parser::Resolve for ScopeNames<'_> {
    fn enum_value(&self, name: &str) -> Option<i32> {
        self.enums.get(name).copied()
    }

    fn entry(&mut self, key: &str) -> EntryId {
        self.bb.entry(self.scope, key)
    }
}

impl Script {
    /// Parses `text`, resolving its keys in `scope` of `bb` (entries it names are created
    /// empty, so they exist for the ports and scripts that share them).
    pub(crate) fn parse(
        text: &str,
        bb: &mut Blackboard,
        scope: usize,
        enums: &Enums,
    ) -> Result<Self, SyntaxError> {
        let tokens = lexer::tokenize(text)?;
        let mut names = ScopeNames { bb, scope, enums };
        let statements = parser::parse_statements(&tokens, text.len(), &mut names)?;
        Ok(Self {
            text: text.into(),
            statements,
            enums: enums.clone(),
        })
    }

    /// Runs the script; its value is the last statement's.
    pub(crate) fn run(&self, bb: &mut Blackboard) -> Result<Value, BtErrorKind> {
        let mut env = eval::Env {
            bb,
            enums: &self.enums,
        };
        let mut last = Value::Int(0);
        for statement in &self.statements {
            last = eval::eval(statement, &mut env).map_err(|message| self.error(message))?;
        }
        Ok(last)
    }

    /// Runs the script as a condition: its value must be a boolean (0 or 1, or a real).
    pub(crate) fn check(&self, bb: &mut Blackboard) -> Result<bool, BtErrorKind> {
        self.run(bb)?
            .to_bool()
            .map_err(|e| self.error(format!("the result is not a boolean: {e}")))
    }

    fn error(&self, message: String) -> BtErrorKind {
        BtErrorKind::Script {
            script: self.text.to_string(),
            message,
        }
    }
}

/// A number that a script stored (an `i64` or `f64`) as BehaviorTree.CPP converts it to
/// text; None for any other value.
pub(crate) fn number_text(value: &dyn std::any::Any) -> Option<String> {
    let number = match (value.downcast_ref::<i64>(), value.downcast_ref::<f64>()) {
        (Some(i), _) => Value::Int(*i),
        (_, Some(r)) => Value::Real(*r),
        _ => return None,
    };
    Some(number.to_string())
}

impl BlackboardScope<'_> {
    /// The value of `key` as BehaviorTree.CPP prints it converted to a string: integers
    /// and booleans (as 1 and 0) in decimal, reals with six decimals, strings as they are.
    /// None if the entry does not exist, has no value, or holds a type scripts cannot read.
    pub fn value_text(&self, key: &str) -> Option<String> {
        let id = self.bb.lookup(self.scope, key)?;
        let value = self.bb.peek(id).value?;
        Some(value::read_any(value)?.ok()?.to_string())
    }
}

//! The syntax tree of a parsed script, with blackboard keys already resolved to entries.

use super::value::Value;
use crate::blackboard::EntryId;

/// Prefix operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum UnOp {
    /// `-x`
    Negate,
    /// `~x`
    Complement,
    /// `!x`
    Not,
}

/// Infix operators other than comparisons.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum BinOp {
    /// `+` (numbers, or two strings)
    Plus,
    /// `-`
    Minus,
    /// `*`
    Times,
    /// `/`
    Div,
    /// `..`
    Concat,
    /// `&`
    BitAnd,
    /// `|`
    BitOr,
    /// `^`
    BitXor,
    /// `&&`
    And,
    /// `||`
    Or,
}

/// Comparison operators; a chain `a < b < c` means `a < b && b < c`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum CmpOp {
    /// `==`
    Eq,
    /// `!=`
    Ne,
    /// `<`
    Lt,
    /// `>`
    Gt,
    /// `<=`
    Le,
    /// `>=`
    Ge,
}

/// Assignment operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum AssignOp {
    /// `:=` creates the entry if needed.
    Create,
    /// `=` assigns an existing entry.
    Existing,
    /// `+=`
    Plus,
    /// `-=`
    Minus,
    /// `*=`
    Times,
    /// `/=`
    Div,
}

impl AssignOp {
    /// The operator as written.
    pub(crate) fn as_str(self) -> &'static str {
        match self {
            AssignOp::Create => ":=",
            AssignOp::Existing => "=",
            AssignOp::Plus => "+=",
            AssignOp::Minus => "-=",
            AssignOp::Times => "*=",
            AssignOp::Div => "/=",
        }
    }
}

/// A blackboard entry named in a script.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Var {
    pub(crate) id: EntryId,
    pub(crate) key: Box<str>,
}

/// An expression.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Expr {
    /// A literal, or a registered enum name (whose value is a real, as in BehaviorTree.CPP).
    Const(Value),
    /// The value of a blackboard entry.
    Entry(Var),
    /// A prefix operator.
    Unary(UnOp, Box<Expr>),
    /// An infix operator.
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// A chain of comparisons: `operands.len() == ops.len() + 1`.
    Compare(Vec<CmpOp>, Vec<Expr>),
    /// `condition ? then : otherwise`.
    If(Box<Expr>, Box<Expr>, Box<Expr>),
    /// `entry OP value`.
    Assign(AssignOp, Var, Box<Expr>),
}

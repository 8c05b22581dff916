//! Parsing tokens into a [`Script`](super::Script)'s expressions, with BehaviorTree.CPP's
//! grammar: from loosest to tightest, assignment (not chained), the ternary operator (not
//! chained), `||` and `&&` (one level, left to right), comparison chains, `..`, `+ -`,
//! `* /` (both grouping to the right), `| ^`, `&`, prefix `- ~ !`, and atoms. An
//! expression outside parentheses uses operators of one group only: arithmetic, bitwise
//! or `..`.

use super::ast::{AssignOp, BinOp, CmpOp, Expr, UnOp, Var};
use super::error::SyntaxError;
use super::lexer::{Tok, Token};
use super::value::Value;
use crate::blackboard::EntryId;

/// How names in a script are resolved while parsing.
pub(crate) trait Resolve {
    /// The value of a registered enum name.
    fn enum_value(&self, name: &str) -> Option<i32>;
    /// The blackboard entry a key means (created empty if needed).
    fn entry(&mut self, key: &str) -> EntryId;
}

struct Parser<'a, R> {
    tokens: &'a [Token],
    pos: usize,
    end: usize,
    names: &'a mut R,
    /// The operator group the current expression uses, once it has used one.
    group: Option<Group>,
    /// How deeply parentheses, ternaries and prefix operators are nested here.
    depth: usize,
}

/// The deepest nesting a script may have, and its most tokens, so that parsing and
/// evaluating it cannot overflow the stack.
const MAX_DEPTH: usize = 200;
const MAX_TOKENS: usize = 2000;

/// The operator groups of BehaviorTree.CPP's grammar: one expression (outside
/// parentheses) uses operators of one group only.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Group {
    /// `+ - * /` and prefix `-`.
    Math,
    /// `& | ^` and prefix `~ !`.
    Bit,
    /// `..`
    Concat,
}

/// Parses the statements of a script: expressions separated by `;`.
pub(crate) fn parse_statements<R: Resolve>(
    tokens: &[Token],
    end: usize,
    names: &mut R,
) -> Result<Vec<Expr>, SyntaxError> {
    if tokens.is_empty() {
        return Err(SyntaxError::new(0, "empty script"));
    }
    if let Some(token) = tokens.get(MAX_TOKENS) {
        return Err(SyntaxError::new(
            token.at,
            format!("a script may have at most {MAX_TOKENS} tokens"),
        ));
    }
    let mut p = Parser {
        tokens,
        pos: 0,
        end,
        names,
        group: None,
        depth: 0,
    };
    let mut statements = vec![p.nested()?];
    while p.pos < tokens.len() {
        if !p.eat(";") {
            return Err(p.error_here("expected `;` or the end of the script"));
        }
        if p.pos == tokens.len() {
            return Err(SyntaxError::new(
                tokens[p.pos - 1].at,
                "trailing `;` after the last statement",
            ));
        }
        statements.push(p.nested()?);
    }
    Ok(statements)
}

impl<R: Resolve> Parser<'_, R> {
    fn peek(&self) -> Option<&Tok> {
        self.tokens.get(self.pos).map(|t| &t.tok)
    }

    fn peek_op(&self) -> Option<&'static str> {
        match self.peek() {
            Some(Tok::Op(op)) => Some(op),
            _ => None,
        }
    }

    fn here(&self) -> usize {
        self.tokens.get(self.pos).map_or(self.end, |t| t.at)
    }

    fn error_here(&self, message: impl Into<String>) -> SyntaxError {
        let found = match self.peek() {
            None => "the end of the script".to_owned(),
            Some(Tok::Op(op)) => format!("`{op}`"),
            Some(Tok::Name(n)) => format!("`{n}`"),
            Some(_) => "a literal".to_owned(),
        };
        SyntaxError::new(self.here(), format!("{}, found {found}", message.into()))
    }

    fn eat(&mut self, op: &str) -> bool {
        if self.peek_op() == Some(op) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn expression(&mut self) -> Result<Expr, SyntaxError> {
        let start = self.pos;
        let lhs = self.conditional()?;
        let op = match self.peek_op() {
            Some(":=") => AssignOp::Create,
            Some("=") => AssignOp::Existing,
            Some("+=") => AssignOp::Plus,
            Some("-=") => AssignOp::Minus,
            Some("*=") => AssignOp::Times,
            Some("/=") => AssignOp::Div,
            _ => return Ok(lhs),
        };
        let var = match (&lhs, &self.tokens[start].tok) {
            (Expr::Entry(var), _) => var.clone(),
            (Expr::Const(_), Tok::Name(key)) if self.pos == start + 1 => Var {
                id: self.names.entry(key),
                key: key.as_str().into(),
            },
            _ => {
                return Err(SyntaxError::new(
                    self.tokens[start].at,
                    format!(
                        "the left operand of `{}` must be a blackboard entry",
                        op.as_str()
                    ),
                ));
            }
        };
        self.pos += 1;
        let rhs = self.conditional()?;
        if matches!(self.peek_op(), Some(":=" | "=" | "+=" | "-=" | "*=" | "/=")) {
            return Err(self.error_here("assignments cannot be chained"));
        }
        Ok(Expr::Assign(op, var, Box::new(rhs)))
    }

    fn conditional(&mut self) -> Result<Expr, SyntaxError> {
        let condition = self.logical()?;
        if !self.eat("?") {
            return Ok(condition);
        }
        let then = self.nested()?;
        if !self.eat(":") {
            return Err(self.error_here("expected `:` of the ternary operator"));
        }
        let otherwise = self.logical()?;
        if self.peek_op() == Some("?") {
            return Err(self.error_here("the ternary operator cannot be chained"));
        }
        Ok(Expr::If(
            Box::new(condition),
            Box::new(then),
            Box::new(otherwise),
        ))
    }

    fn logical(&mut self) -> Result<Expr, SyntaxError> {
        let mut lhs = self.comparison()?;
        loop {
            let op = match self.peek_op() {
                Some("&&") => BinOp::And,
                Some("||") => BinOp::Or,
                _ => return Ok(lhs),
            };
            self.pos += 1;
            let rhs = self.comparison()?;
            lhs = Expr::Binary(op, Box::new(lhs), Box::new(rhs));
        }
    }

    fn comparison(&mut self) -> Result<Expr, SyntaxError> {
        let first = self.operand()?;
        let mut ops = Vec::new();
        let mut operands = vec![first];
        loop {
            let op = match self.peek_op() {
                Some("==") => CmpOp::Eq,
                Some("!=") => CmpOp::Ne,
                Some("<") => CmpOp::Lt,
                Some(">") => CmpOp::Gt,
                Some("<=") => CmpOp::Le,
                Some(">=") => CmpOp::Ge,
                _ => break,
            };
            self.pos += 1;
            ops.push(op);
            operands.push(self.operand()?);
        }
        if ops.is_empty() {
            return Ok(operands.pop().expect("one operand"));
        }
        Ok(Expr::Compare(ops, operands))
    }

    /// Consumes the operator at the current token, which belongs to `group`; an error if
    /// the expression already used operators of another group.
    fn grouped(&mut self, group: Group) -> Result<(), SyntaxError> {
        match self.group {
            Some(g) if g != group => Err(self.error_here(
                "operator cannot be mixed with the previous operators of this expression \
                 (arithmetic, bitwise and `..` need parentheses to be combined)",
            )),
            _ => {
                self.group = Some(group);
                self.pos += 1;
                Ok(())
            }
        }
    }

    /// An operand of a comparison. Only one operator group is used per expression, so the
    /// groups nest here in any order; within a group the precedence is BehaviorTree.CPP's.
    fn operand(&mut self) -> Result<Expr, SyntaxError> {
        self.concat()
    }

    fn concat(&mut self) -> Result<Expr, SyntaxError> {
        let mut lhs = self.sum()?;
        while self.peek_op() == Some("..") {
            self.grouped(Group::Concat)?;
            let rhs = self.sum()?;
            lhs = Expr::Binary(BinOp::Concat, Box::new(lhs), Box::new(rhs));
        }
        Ok(lhs)
    }

    /// `+` and `-`, grouping to the right as BehaviorTree.CPP does (`2 - 3 - 4` is 3).
    fn sum(&mut self) -> Result<Expr, SyntaxError> {
        let lhs = self.product()?;
        let op = match self.peek_op() {
            Some("+") => BinOp::Plus,
            Some("-") => BinOp::Minus,
            _ => return Ok(lhs),
        };
        self.grouped(Group::Math)?;
        let rhs = self.sum()?;
        Ok(Expr::Binary(op, Box::new(lhs), Box::new(rhs)))
    }

    /// `*` and `/`, grouping to the right as BehaviorTree.CPP does (`8 / 2 / 2` is 8).
    fn product(&mut self) -> Result<Expr, SyntaxError> {
        let lhs = self.bit_or()?;
        let op = match self.peek_op() {
            Some("*") => BinOp::Times,
            Some("/") => BinOp::Div,
            _ => return Ok(lhs),
        };
        self.grouped(Group::Math)?;
        let rhs = self.product()?;
        Ok(Expr::Binary(op, Box::new(lhs), Box::new(rhs)))
    }

    fn bit_or(&mut self) -> Result<Expr, SyntaxError> {
        let mut lhs = self.bit_and()?;
        loop {
            let op = match self.peek_op() {
                Some("|") => BinOp::BitOr,
                Some("^") => BinOp::BitXor,
                _ => return Ok(lhs),
            };
            self.grouped(Group::Bit)?;
            let rhs = self.bit_and()?;
            lhs = Expr::Binary(op, Box::new(lhs), Box::new(rhs));
        }
    }

    fn bit_and(&mut self) -> Result<Expr, SyntaxError> {
        let mut lhs = self.prefix()?;
        while self.peek_op() == Some("&") {
            self.grouped(Group::Bit)?;
            let rhs = self.prefix()?;
            lhs = Expr::Binary(BinOp::BitAnd, Box::new(lhs), Box::new(rhs));
        }
        Ok(lhs)
    }

    fn prefix(&mut self) -> Result<Expr, SyntaxError> {
        let (op, group) = match self.peek_op() {
            Some("-") => (UnOp::Negate, Group::Math),
            Some("~") => (UnOp::Complement, Group::Bit),
            Some("!") => (UnOp::Not, Group::Bit),
            _ => return self.atom(),
        };
        self.grouped(group)?;
        let operand = self.deeper(Self::prefix)?;
        Ok(Expr::Unary(op, Box::new(operand)))
    }

    /// A parenthesized expression or the middle of a ternary: a new expression, free to
    /// use another operator group.
    fn nested(&mut self) -> Result<Expr, SyntaxError> {
        let outer = self.group.take();
        let inner = self.deeper(Self::expression);
        self.group = outer;
        inner
    }

    /// Runs `parse` one nesting level deeper; an error past [`MAX_DEPTH`].
    fn deeper(
        &mut self,
        parse: fn(&mut Self) -> Result<Expr, SyntaxError>,
    ) -> Result<Expr, SyntaxError> {
        if self.depth == MAX_DEPTH {
            return Err(self.error_here(format!("nested more than {MAX_DEPTH} levels deep")));
        }
        self.depth += 1;
        let result = parse(self);
        self.depth -= 1;
        result
    }

    fn atom(&mut self) -> Result<Expr, SyntaxError> {
        let Some(token) = self.tokens.get(self.pos) else {
            return Err(self.error_here("expected an operand"));
        };
        let expr = match &token.tok {
            Tok::Int(i) => Expr::Const(Value::Int(*i)),
            Tok::Real(r) => Expr::Const(Value::Real(*r)),
            Tok::Str(s) => Expr::Const(Value::Str(s.clone())),
            Tok::Bool(b) => Expr::Const(Value::Int(i64::from(*b))),
            Tok::Name(name) => match self.names.enum_value(name) {
                Some(v) => Expr::Const(Value::Real(f64::from(v))),
                None => Expr::Entry(Var {
                    id: self.names.entry(name),
                    key: name.as_str().into(),
                }),
            },
            Tok::Op("(") => {
                let open = token.at;
                self.pos += 1;
                let inner = self.nested()?;
                if !self.eat(")") {
                    let mut e = self.error_here("expected `)`");
                    e.message
                        .push_str(&format!(" (the `(` is at offset {open})"));
                    return Err(e);
                }
                return Ok(inner);
            }
            Tok::Op(_) => return Err(self.error_here("expected an operand")),
        };
        self.pos += 1;
        Ok(expr)
    }
}

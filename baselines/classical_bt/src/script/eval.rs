//! Evaluating expressions against the blackboard, with BehaviorTree.CPP's rules: every
//! arithmetic, comparison and logical result is a real; `&&` and `||` evaluate both sides;
//! comparison chains stop at the first false link; reals are equal within the `float`
//! epsilon; a string compared with a number is read as a number (`true`, `false` and enum
//! names included).

use std::collections::HashMap;

use super::ast::{AssignOp, BinOp, CmpOp, Expr, UnOp, Var};
use super::value::{Value, is_script_type, parse_number_prefix, read_any, store, store_native};
use crate::blackboard::Blackboard;

/// What an expression is evaluated in.
pub(crate) struct Env<'a> {
    pub(crate) bb: &'a mut Blackboard,
    pub(crate) enums: &'a HashMap<String, i32>,
}

fn read(env: &Env<'_>, var: &Var) -> Result<Value, String> {
    let entry = env.bb.peek(var.id);
    let Some(value) = entry.value else {
        return Err(if entry.declared.is_some() {
            format!("blackboard entry `{}` has no value yet", var.key)
        } else {
            format!("blackboard entry `{}` does not exist", var.key)
        });
    };
    match read_any(value) {
        Some(v) => v.map_err(|e| format!("blackboard entry `{}`: {e}", var.key)),
        None => Err(format!(
            "blackboard entry `{}` holds a `{}`, which scripts cannot read",
            var.key, entry.value_type
        )),
    }
}

/// A string read as a number in a comparison (BehaviorTree.CPP's `StringToDouble`).
fn string_to_number(s: &str, env: &Env<'_>) -> Result<f64, String> {
    match s {
        "true" => Ok(1.0),
        "false" => Ok(0.0),
        _ => match env.enums.get(s) {
            Some(v) => Ok(f64::from(*v)),
            None => parse_number_prefix(s),
        },
    }
}

fn integer_operand(v: f64) -> Result<i64, String> {
    if v.fract() != 0.0 || !(-9.2e18..=9.2e18).contains(&v) {
        return Err(format!(
            "bitwise operators need integer operands, found {}",
            Value::Real(v)
        ));
    }
    Ok(v as i64)
}

fn bool_operand(v: &Value) -> Result<bool, String> {
    v.to_bool()
        .map_err(|e| format!("logic operators need boolean operands: {e}"))
}

fn op_str(op: BinOp) -> &'static str {
    match op {
        BinOp::Plus => "+",
        BinOp::Minus => "-",
        BinOp::Times => "*",
        BinOp::Div => "/",
        BinOp::Concat => "..",
        BinOp::BitAnd => "&",
        BinOp::BitOr => "|",
        BinOp::BitXor => "^",
        BinOp::And => "&&",
        BinOp::Or => "||",
    }
}

fn binary(op: BinOp, l: Value, r: Value) -> Result<Value, String> {
    let number = |v: &Value| match v {
        Value::Int(i) => Some(*i as f64),
        Value::Real(x) => Some(*x),
        Value::Str(_) => None,
    };
    match (number(&l), number(&r)) {
        (Some(a), Some(b)) => match op {
            BinOp::Plus => Ok(Value::Real(a + b)),
            BinOp::Minus => Ok(Value::Real(a - b)),
            BinOp::Times => Ok(Value::Real(a * b)),
            BinOp::Div => Ok(Value::Real(a / b)),
            BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor => {
                let (x, y) = (integer_operand(a)?, integer_operand(b)?);
                let z = match op {
                    BinOp::BitAnd => x & y,
                    BinOp::BitOr => x | y,
                    _ => x ^ y,
                };
                Ok(Value::Real(z as f64))
            }
            BinOp::And | BinOp::Or => {
                let (x, y) = (bool_operand(&l)?, bool_operand(&r)?);
                let z = if op == BinOp::And { x && y } else { x || y };
                Ok(Value::Real(f64::from(u8::from(z))))
            }
            BinOp::Concat => Err("`..` needs at least one string operand".to_owned()),
        },
        (None, None) if op == BinOp::Plus || op == BinOp::Concat => {
            let (Value::Str(mut a), Value::Str(b)) = (l, r) else {
                unreachable!("both are strings")
            };
            a.push_str(&b);
            Ok(Value::Str(a))
        }
        _ if op == BinOp::Concat => Ok(Value::Str(format!("{l}{r}"))),
        _ => Err(format!(
            "operator `{}` is not defined for a {} and a {}",
            op_str(op),
            l.type_name(),
            r.type_name()
        )),
    }
}

fn compare(op: CmpOp, l: &Value, r: &Value, env: &Env<'_>) -> Result<bool, String> {
    // Written as BehaviorTree.CPP does ("fails if the opposite holds"), which decides
    // comparisons with NaN: `0 <= NaN` is true there.
    fn holds<T: PartialOrd>(op: CmpOp, a: &T, b: &T, same: bool) -> bool {
        use std::cmp::Ordering::{Equal, Greater, Less};
        let order = a.partial_cmp(b);
        match op {
            CmpOp::Eq => same,
            CmpOp::Ne => !same,
            CmpOp::Lt => !matches!(order, Some(Greater | Equal)),
            CmpOp::Gt => !matches!(order, Some(Less | Equal)),
            CmpOp::Le => order != Some(Greater),
            CmpOp::Ge => order != Some(Less),
        }
    }
    let numbers = |a: f64, b: f64| {
        let same = (a - b).abs() <= f64::from(f32::EPSILON);
        holds(op, &a, &b, same)
    };
    Ok(match (l, r) {
        (Value::Str(a), Value::Str(b)) => holds(op, a, b, a == b),
        (Value::Str(a), b) => numbers(string_to_number(a, env)?, b.to_real()?),
        (a, Value::Str(b)) => numbers(a.to_real()?, string_to_number(b, env)?),
        (a, b) => numbers(a.to_real()?, b.to_real()?),
    })
}

fn unary(op: UnOp, v: Value) -> Result<Value, String> {
    let (Value::Int(_) | Value::Real(_)) = v else {
        return Err(format!(
            "prefix operators are not defined for the string '{v}'"
        ));
    };
    let x = v.to_real()?;
    Ok(Value::Real(match op {
        UnOp::Negate => -x,
        UnOp::Complement => {
            if !(-9.2e18..=9.2e18).contains(&x) {
                return Err(format!("{} is out of range for `~`", Value::Real(x)));
            }
            !(x as i64) as f64
        }
        UnOp::Not => f64::from(u8::from(x == 0.0)),
    }))
}

fn assign(op: AssignOp, var: &Var, rhs: &Expr, env: &mut Env<'_>) -> Result<Value, String> {
    let entry = env.bb.peek(var.id);
    if entry.value.is_none() && entry.declared.is_none() && op != AssignOp::Create {
        return Err(format!(
            "blackboard entry `{}` does not exist yet; use `:=` to create it",
            var.key
        ));
    }
    let value = eval(rhs, env)?;
    let key = &var.key;
    let entry = env.bb.peek(var.id);
    let untyped = entry.declared.is_none();
    let value_type = entry.value_type;
    if !matches!(op, AssignOp::Create | AssignOp::Existing) && entry.value.is_none() {
        return Err(format!(
            "blackboard entry `{key}` has no value for `{}` to update",
            op.as_str()
        ));
    }
    // A text port's entry takes strings as text, and numbers as they are (a text port reads
    // a number as its text), like BehaviorTree.CPP's untyped `Any`.
    let text_port = entry.declared == Some(std::any::TypeId::of::<String>());
    let target = match (entry.declared, entry.value) {
        _ if text_port && matches!(value, Value::Str(_)) => std::any::TypeId::of::<String>(),
        (Some(t), _) if !text_port => t,
        (_, Some(v)) => v.type_id(),
        (_, None) => {
            env.bb
                .update(var.id, |slot| Ok::<_, String>(store_native(slot, value)))?;
            return read(env, var);
        }
    };
    if !is_script_type(target) {
        return Err(format!(
            "blackboard entry `{key}` holds a `{value_type}`, which scripts cannot assign"
        ));
    }
    let is_string = target == std::any::TypeId::of::<String>();
    let new = match op {
        AssignOp::Create | AssignOp::Existing => match value {
            // BehaviorTree.CPP reads a string assigned to an untyped number as a real.
            Value::Str(s) if untyped && !is_string => {
                let x = string_to_number(&s, env).map_err(|e| {
                    format!("cannot assign the string '{s}' to number entry `{key}`: {e}")
                })?;
                env.bb.update(var.id, |slot| {
                    Ok::<_, String>(store_native(slot, Value::Real(x)))
                })?;
                return read(env, var);
            }
            other => other,
        },
        _ => {
            let current = read(env, var)?;
            match (&current, value) {
                (Value::Str(a), Value::Str(b)) if op == AssignOp::Plus => {
                    Value::Str(format!("{a}{b}"))
                }
                (Value::Str(_), _) | (_, Value::Str(_)) => {
                    return Err(format!(
                        "`{}` on entry `{key}` needs two numbers, or two strings for `+=`",
                        op.as_str()
                    ));
                }
                (_, v) => {
                    let (a, b) = (current.to_real()?, v.to_real()?);
                    Value::Real(match op {
                        AssignOp::Plus => a + b,
                        AssignOp::Minus => a - b,
                        AssignOp::Times => a * b,
                        _ => a / b,
                    })
                }
            }
        }
    };
    let described = new.type_name();
    env.bb.update(var.id, |slot| {
        store(slot, target, new).map_err(|e| {
            format!("cannot assign a {described} to entry `{key}` of type `{value_type}`: {e}")
        })
    })?;
    read(env, var)
}

/// Evaluates one expression.
pub(crate) fn eval(expr: &Expr, env: &mut Env<'_>) -> Result<Value, String> {
    match expr {
        Expr::Const(v) => Ok(v.clone()),
        Expr::Entry(var) => read(env, var),
        Expr::Unary(op, e) => unary(*op, eval(e, env)?),
        Expr::Binary(op, l, r) => {
            let l = eval(l, env)?;
            let r = eval(r, env)?;
            binary(*op, l, r)
        }
        Expr::Compare(ops, operands) => {
            let mut lhs = eval(&operands[0], env)?;
            for (op, operand) in ops.iter().zip(&operands[1..]) {
                let rhs = eval(operand, env)?;
                if !compare(*op, &lhs, &rhs, env)? {
                    return Ok(Value::Real(0.0));
                }
                lhs = rhs;
            }
            Ok(Value::Real(1.0))
        }
        Expr::If(c, then, otherwise) => {
            if eval(c, env)?.to_real()? != 0.0 {
                eval(then, env)
            } else {
                eval(otherwise, env)
            }
        }
        Expr::Assign(op, var, rhs) => assign(*op, var, rhs, env),
    }
}

//! The values of the scripting language and their typing rules, after BehaviorTree.CPP's
//! `BT::Any`: integers, reals and strings, and the conversions between them and the Rust
//! types that blackboard entries hold.

use std::any::{Any, TypeId};
use std::fmt;

/// A script value. Booleans are the integers 1 and 0 (as in BehaviorTree.CPP, where `true`
/// is the integer 1 and comparisons yield the reals 1.0 and 0.0).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A 64-bit integer: integer literals, booleans, integer entries.
    Int(i64),
    /// A real: every arithmetic result, comparisons, real entries.
    Real(f64),
    /// A string.
    Str(String),
}

impl Value {
    /// The value as a real (strings parse as numbers, like BehaviorTree.CPP's `cast<double>`).
    pub(crate) fn to_real(&self) -> Result<f64, String> {
        match self {
            Value::Int(i) => Ok(*i as f64),
            Value::Real(r) => Ok(*r),
            Value::Str(s) => parse_number_prefix(s),
        }
    }

    /// The value as a condition result (BehaviorTree.CPP's `cast<bool>`): an integer must
    /// be 0 or 1, a real is true unless zero and must not be negative, a string is an
    /// error.
    pub(crate) fn to_bool(&self) -> Result<bool, String> {
        match self {
            Value::Int(0) => Ok(false),
            Value::Int(1) => Ok(true),
            Value::Int(i) => Err(format!(
                "the integer {i} is not a boolean (only 0 and 1 are)"
            )),
            Value::Real(r) if *r < 0.0 => Err(format!("the negative real {self} is not a boolean")),
            Value::Real(r) => Ok(*r != 0.0),
            Value::Str(s) => Err(format!("the string '{s}' is not a boolean")),
        }
    }

    /// The name of the value's type in error messages.
    pub(crate) fn type_name(&self) -> &'static str {
        match self {
            Value::Int(_) => "integer",
            Value::Real(_) => "real",
            Value::Str(_) => "string",
        }
    }
}

/// Formats like BehaviorTree.CPP converting the value to a string: integers in decimal,
/// reals with six decimals (`std::to_string`), strings as they are.
impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Int(i) => write!(f, "{i}"),
            Value::Real(r) if r.is_nan() => {
                f.write_str(if r.is_sign_negative() { "-nan" } else { "nan" })
            }
            Value::Real(r) => write!(f, "{r:.6}"),
            Value::Str(s) => f.write_str(s),
        }
    }
}

/// The longest prefix of `text` that is a number, like `std::from_chars`: BehaviorTree.CPP
/// reads `'3'` and `'3 apples'` as 3, and fails on text that does not start with a number.
pub(crate) fn parse_number_prefix(text: &str) -> Result<f64, String> {
    let bytes = text.as_bytes();
    let mut end = 0;
    let digits = |from: usize| {
        bytes[from..]
            .iter()
            .take_while(|b| b.is_ascii_digit())
            .count()
    };
    if matches!(bytes.first(), Some(b'-')) {
        end = 1;
    }
    let int = digits(end);
    end += int;
    let mut frac = 0;
    if bytes.get(end) == Some(&b'.') {
        frac = digits(end + 1);
        if int + frac > 0 {
            end += 1 + frac;
        }
    }
    if int + frac == 0 {
        return Err(format!("'{text}' is not a number"));
    }
    if matches!(bytes.get(end), Some(b'e' | b'E')) {
        let sign = usize::from(matches!(bytes.get(end + 1), Some(b'+' | b'-')));
        let exp = digits(end + 1 + sign);
        if exp > 0 {
            end += 1 + sign + exp;
        }
    }
    text[..end]
        .parse()
        .map_err(|_| format!("'{text}' is not a number"))
}

/// Reads a blackboard value as a script value; None if its type is not one scripts know.
pub(crate) fn read_any(value: &dyn Any) -> Option<Result<Value, String>> {
    macro_rules! ints {
        ($($t:ty),*) => {$(
            if let Some(v) = value.downcast_ref::<$t>() {
                return Some(i64::try_from(*v).map(Value::Int).map_err(|_| {
                    format!("{v} does not fit a 64-bit script integer")
                }));
            }
        )*};
    }
    ints!(i64, i32, u32, u64, usize, isize, i16, u16, i8, u8);
    if let Some(v) = value.downcast_ref::<f64>() {
        return Some(Ok(Value::Real(*v)));
    }
    if let Some(v) = value.downcast_ref::<f32>() {
        return Some(Ok(Value::Real(f64::from(*v))));
    }
    if let Some(v) = value.downcast_ref::<bool>() {
        return Some(Ok(Value::Int(i64::from(*v))));
    }
    value
        .downcast_ref::<String>()
        .map(|s| Ok(Value::Str(s.clone())))
}

/// Whether scripts can read and write values of this type.
pub(crate) fn is_script_type(t: TypeId) -> bool {
    macro_rules! any_of {
        ($($t:ty),*) => { [$(TypeId::of::<$t>()),*].contains(&t) };
    }
    any_of!(
        i64, i32, u32, u64, usize, isize, i16, u16, i8, u8, f64, f32, bool, String
    )
}

/// An integer exactly representable as a real (BehaviorTree.CPP refuses to lose precision).
fn exact_real(i: i64) -> Result<f64, String> {
    const MAX_EXACT: i64 = (1 << 53) - 1;
    if i.abs() > MAX_EXACT {
        return Err(format!("{i} cannot be represented exactly as a real"));
    }
    Ok(i as f64)
}

/// An integral real as an integer.
fn integral(r: f64) -> Result<i64, String> {
    if r.fract() != 0.0 || !(-9.2e18..=9.2e18).contains(&r) {
        return Err(format!("the real {r} is not an integer"));
    }
    Ok(r as i64)
}

/// Converts `v` into a value of the Rust type `target` (one of [`is_script_type`]) and
/// stores it in `slot` (returning the type's name), reusing the slot's box when it already holds that type. Numbers
/// convert between each other only without loss; a string converts to a number only if it
/// is one; a number never becomes a string.
pub(crate) fn store(
    slot: &mut Option<Box<dyn Any>>,
    target: TypeId,
    v: Value,
) -> Result<&'static str, String> {
    fn put<T: 'static>(slot: &mut Option<Box<dyn Any>>, x: T) -> Result<&'static str, String> {
        match slot.as_mut().and_then(|b| b.downcast_mut::<T>()) {
            Some(place) => *place = x,
            None => *slot = Some(Box::new(x)),
        }
        Ok(std::any::type_name::<T>())
    }
    let number = |v: &Value| match v {
        Value::Str(s) => parse_number_prefix(s).map(Value::Real),
        other => Ok(other.clone()),
    };
    macro_rules! ints {
        ($($t:ty),*) => {$(
            if target == TypeId::of::<$t>() {
                let i = match number(&v)? {
                    Value::Int(i) => i,
                    Value::Real(r) => integral(r)?,
                    Value::Str(_) => unreachable!("converted above"),
                };
                let x = <$t>::try_from(i)
                    .map_err(|_| format!("{i} is out of range of {}", stringify!($t)))?;
                return put(slot, x);
            }
        )*};
    }
    ints!(i64, i32, u32, u64, usize, isize, i16, u16, i8, u8);
    if target == TypeId::of::<f64>() || target == TypeId::of::<f32>() {
        let r = match number(&v)? {
            Value::Int(i) => exact_real(i)?,
            Value::Real(r) => r,
            Value::Str(_) => unreachable!("converted above"),
        };
        if target == TypeId::of::<f64>() {
            return put(slot, r);
        }
        return put(slot, r as f32);
    }
    if target == TypeId::of::<bool>() {
        let b = match v {
            Value::Int(i @ (0 | 1)) => i == 1,
            Value::Real(r) if r == 0.0 || r == 1.0 => r == 1.0,
            other => return Err(format!("{} {other} is not a boolean", other.type_name())),
        };
        return put(slot, b);
    }
    if target == TypeId::of::<String>() {
        return match v {
            Value::Str(s) => put(slot, s),
            other => Err(format!(
                "the {} {other} cannot be converted to a string",
                other.type_name()
            )),
        };
    }
    Err("scripts cannot write values of this type".to_owned())
}

/// Stores a script value as its own Rust type (`i64`, `f64` or `String`).
pub(crate) fn store_native(slot: &mut Option<Box<dyn Any>>, v: Value) -> &'static str {
    let (boxed, name): (Box<dyn Any>, _) = match v {
        Value::Int(i) => (Box::new(i), std::any::type_name::<i64>()),
        Value::Real(r) => (Box::new(r), std::any::type_name::<f64>()),
        Value::Str(s) => (Box::new(s), std::any::type_name::<String>()),
    };
    *slot = Some(boxed);
    name
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_prefixes_parse_like_from_chars() {
        assert_eq!(parse_number_prefix("3"), Ok(3.0));
        assert_eq!(parse_number_prefix("-2.5e1x"), Ok(-25.0));
        assert_eq!(parse_number_prefix("4 apples"), Ok(4.0));
        assert!(parse_number_prefix("").is_err());
        assert!(parse_number_prefix(" 3").is_err());
        assert!(parse_number_prefix("abc").is_err());
    }

    #[test]
    fn stores_convert_without_loss_or_fail() {
        let mut slot = None;
        store(&mut slot, TypeId::of::<i32>(), Value::Real(3.0)).unwrap();
        assert_eq!(slot.as_ref().unwrap().downcast_ref::<i32>(), Some(&3));
        assert!(store(&mut slot, TypeId::of::<i32>(), Value::Real(2.5)).is_err());
        assert!(store(&mut slot, TypeId::of::<u8>(), Value::Int(300)).is_err());
        store(&mut slot, TypeId::of::<i32>(), Value::Str("7".into())).unwrap();
        assert_eq!(slot.as_ref().unwrap().downcast_ref::<i32>(), Some(&7));
        assert!(store(&mut slot, TypeId::of::<String>(), Value::Int(1)).is_err());
        store(&mut slot, TypeId::of::<bool>(), Value::Real(1.0)).unwrap();
        assert_eq!(slot.as_ref().unwrap().downcast_ref::<bool>(), Some(&true));
        assert!(store(&mut slot, TypeId::of::<bool>(), Value::Int(2)).is_err());
    }

    #[test]
    fn values_print_like_behaviortree_cpp() {
        assert_eq!(Value::Int(3).to_string(), "3");
        assert_eq!(Value::Real(7.5).to_string(), "7.500000");
        assert_eq!(Value::Str("hi".into()).to_string(), "hi");
        assert_eq!(Value::Int(1).to_bool(), Ok(true));
        assert!(Value::Int(3).to_bool().is_err());
        assert_eq!(Value::Real(0.5).to_bool(), Ok(true));
    }
}

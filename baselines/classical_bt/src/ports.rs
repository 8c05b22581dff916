//! Port declarations: the named, typed inputs and outputs of a node type, and the
//! conversion of literal text values into port types.

use std::any::{Any, TypeId};
use std::time::Duration;

/// Converts a boxed parsed value or explains why the text does not parse.
pub(crate) type ParseFn = fn(&str) -> Result<Box<dyn Any>, String>;

/// Types that a port value can be written as text in XML, like BehaviorTree.CPP's
/// `convertFromString`.
pub trait FromPortStr: Sized {
    /// Parses the text, or says why it cannot.
    fn from_port_str(text: &str) -> Result<Self, String>;
}

macro_rules! from_str_ports {
    ($($t:ty),*) => {$(
        impl FromPortStr for $t {
            fn from_port_str(text: &str) -> Result<Self, String> {
                text.trim().parse().map_err(|e| format!("{e}"))
            }
        }
    )*};
}
from_str_ports!(i8, i16, i32, i64, isize, u8, u16, u32, u64, usize, f32, f64);

impl FromPortStr for bool {
    fn from_port_str(text: &str) -> Result<Self, String> {
        match text.trim() {
            "true" | "True" | "TRUE" | "1" => Ok(true),
            "false" | "False" | "FALSE" | "0" => Ok(false),
            other => Err(format!("expected true or false, found `{other}`")),
        }
    }
}

impl FromPortStr for String {
    fn from_port_str(text: &str) -> Result<Self, String> {
        Ok(text.to_owned())
    }
}

/// Milliseconds, as BehaviorTree.CPP's `msec` ports are written.
impl FromPortStr for Duration {
    fn from_port_str(text: &str) -> Result<Self, String> {
        let ms = u64::from_port_str(text)?;
        Ok(Duration::from_millis(ms))
    }
}

/// A `;`-separated list, as BehaviorTree.CPP writes vectors.
impl<T: FromPortStr> FromPortStr for Vec<T> {
    fn from_port_str(text: &str) -> Result<Self, String> {
        if text.trim().is_empty() {
            return Ok(Vec::new());
        }
        text.split(';').map(T::from_port_str).collect()
    }
}

fn parse_boxed<T: FromPortStr + 'static>(text: &str) -> Result<Box<dyn Any>, String> {
    T::from_port_str(text).map(|v| Box::new(v) as Box<dyn Any>)
}

/// Whether a port is read, written or both.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PortDirection {
    /// Read by the node.
    Input,
    /// Written by the node.
    Output,
    /// Read and written.
    InOut,
}

impl PortDirection {
    /// The XML element name of BehaviorTree.CPP's node models (`input_port`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            PortDirection::Input => "input_port",
            PortDirection::Output => "output_port",
            PortDirection::InOut => "inout_port",
        }
    }
}

/// One port of a node type.
#[derive(Clone, Debug)]
pub struct PortDecl {
    pub(crate) name: String,
    pub(crate) direction: PortDirection,
    pub(crate) type_id: TypeId,
    pub(crate) type_name: &'static str,
    pub(crate) default: Option<String>,
    pub(crate) description: String,
    pub(crate) parse: Option<ParseFn>,
}

impl PortDecl {
    fn new<T: Any>(name: &str, direction: PortDirection, parse: Option<ParseFn>) -> Self {
        Self {
            name: name.to_owned(),
            direction,
            type_id: TypeId::of::<T>(),
            type_name: std::any::type_name::<T>(),
            default: None,
            description: String::new(),
            parse,
        }
    }

    /// The default used when the port is not given (as text, parsed like an XML value).
    pub fn with_default(mut self, text: &str) -> Self {
        self.default = Some(text.to_owned());
        self
    }

    /// A description for documentation and node models.
    pub fn described(mut self, text: &str) -> Self {
        self.description = text.to_owned();
        self
    }

    /// The port's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Input, output or both.
    pub fn direction(&self) -> PortDirection {
        self.direction
    }

    /// The Rust type name of the port's values.
    pub fn type_name(&self) -> &'static str {
        self.type_name
    }

    /// The default, as text.
    pub fn default_value(&self) -> Option<&str> {
        self.default.as_deref()
    }

    /// Whether a literal text value can be given for this port.
    pub fn accepts_text(&self) -> bool {
        self.parse.is_some()
    }
}

/// An input port whose value may be given as text in XML.
pub fn input_port<T: FromPortStr + Any>(name: &str) -> PortDecl {
    PortDecl::new::<T>(name, PortDirection::Input, Some(parse_boxed::<T>))
}

/// An input port of a type that cannot be written as text (a plan, a pose, ...): it must be
/// remapped to a blackboard entry with `{key}`.
pub fn input_port_of<T: Any>(name: &str) -> PortDecl {
    PortDecl::new::<T>(name, PortDirection::Input, None)
}

/// An output port; in XML it must be remapped to a blackboard entry with `{key}`.
pub fn output_port<T: Any>(name: &str) -> PortDecl {
    PortDecl::new::<T>(name, PortDirection::Output, None)
}

/// A port that is read and written; in XML it must be remapped with `{key}`.
pub fn inout_port<T: Any>(name: &str) -> PortDecl {
    PortDecl::new::<T>(name, PortDirection::InOut, None)
}

/// If `text` is a blackboard pointer `{key}`, the key.
pub(crate) fn blackboard_key(text: &str) -> Option<&str> {
    let t = text.trim();
    t.strip_prefix('{')
        .and_then(|r| r.strip_suffix('}'))
        .map(str::trim)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_bools_lists_and_durations_parse_like_behaviortree_cpp() {
        assert_eq!(i32::from_port_str(" -3 "), Ok(-3));
        assert_eq!(bool::from_port_str("True"), Ok(true));
        assert_eq!(bool::from_port_str("0"), Ok(false));
        assert!(bool::from_port_str("yes").is_err());
        assert_eq!(Vec::<f64>::from_port_str("1;2.5"), Ok(vec![1.0, 2.5]));
        assert_eq!(
            Duration::from_port_str("250"),
            Ok(Duration::from_millis(250))
        );
        assert!(u32::from_port_str("-1").is_err());
    }

    #[test]
    fn blackboard_pointers_are_recognised() {
        assert_eq!(blackboard_key("{goal}"), Some("goal"));
        assert_eq!(blackboard_key(" { goal } "), Some("goal"));
        assert_eq!(blackboard_key("goal"), None);
    }
}

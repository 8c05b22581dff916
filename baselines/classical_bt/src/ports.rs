//! Port declarations: the named, typed inputs and outputs of a node type, and the
//! conversion of literal text values into port types.

use std::any::{Any, TypeId};
use std::collections::VecDeque;
use std::time::Duration;

/// Converts a boxed parsed value or explains why the text does not parse.
pub(crate) type ParseFn = fn(&str) -> Result<Box<dyn Any>, String>;

/// Clones a boxed value of the port's type.
pub(crate) type CloneFn = fn(&dyn Any) -> Box<dyn Any>;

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

/// The items of a `;`-separated list as BehaviorTree.CPP's `splitString` cuts them: none
/// for empty text, and a `;` at the end ends the last item rather than starting an empty one.
fn list_items(text: &str) -> impl Iterator<Item = &str> {
    let body = text.strip_suffix(';').unwrap_or(text);
    body.split(';').filter(move |_| !text.trim().is_empty())
}

/// A `;`-separated list, as BehaviorTree.CPP writes vectors.
impl<T: FromPortStr> FromPortStr for Vec<T> {
    fn from_port_str(text: &str) -> Result<Self, String> {
        list_items(text).map(T::from_port_str).collect()
    }
}

/// A `;`-separated queue, as BehaviorTree.CPP writes the queues of its Loop nodes.
impl<T: FromPortStr> FromPortStr for VecDeque<T> {
    fn from_port_str(text: &str) -> Result<Self, String> {
        list_items(text).map(T::from_port_str).collect()
    }
}

fn parse_boxed<T: FromPortStr + 'static>(text: &str) -> Result<Box<dyn Any>, String> {
    T::from_port_str(text).map(|v| Box::new(v) as Box<dyn Any>)
}

fn clone_boxed<T: Clone + 'static>(value: &dyn Any) -> Box<dyn Any> {
    Box::new(
        value
            .downcast_ref::<T>()
            .expect("cloned as its own type")
            .clone(),
    )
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

/// What a port's blackboard entries hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PortKind {
    /// Values of the port's type; `{key}` fixes the entry's type.
    Typed,
    /// Any type (BehaviorTree.CPP's `AnyTypeAllowed`): a literal is text, `{key}` leaves
    /// the entry's type open.
    Any,
    /// The name of an entry, written `key` or `{key}`.
    Key,
}

/// One port of a node type.
#[derive(Clone, Debug)]
pub struct PortDecl {
    pub(crate) name: String,
    pub(crate) direction: PortDirection,
    pub(crate) kind: PortKind,
    pub(crate) type_id: TypeId,
    pub(crate) type_name: &'static str,
    pub(crate) default: Option<String>,
    pub(crate) optional: bool,
    pub(crate) description: String,
    /// The BehaviorTree.CPP type name given with [`PortDecl::with_btcpp_type`].
    pub(crate) btcpp_type: Option<String>,
    pub(crate) parse: Option<ParseFn>,
    pub(crate) clone: Option<CloneFn>,
}

impl PortDecl {
    fn new<T: Any>(name: &str, direction: PortDirection, parse: Option<ParseFn>) -> Self {
        Self {
            name: name.to_owned(),
            direction,
            kind: PortKind::Typed,
            type_id: TypeId::of::<T>(),
            type_name: std::any::type_name::<T>(),
            default: None,
            optional: false,
            description: String::new(),
            btcpp_type: None,
            parse,
            clone: None,
        }
    }

    pub(crate) fn cloning<T: Clone + Any>(mut self) -> Self {
        self.clone = Some(clone_boxed::<T>);
        self
    }

    /// An input port that may be left out even without a default (the node checks
    /// [`crate::TickCtx::has_port`]), like the `case_N` ports of BehaviorTree.CPP's Switch.
    pub fn optional(mut self) -> Self {
        self.optional = true;
        self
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

    /// The port's type as BehaviorTree.CPP names it in node models: `std::string`,
    /// `double`, `int`, `bool`, `unsigned int`, `std::vector<double>`, `BT::NodeStatus`,
    /// `BT::AnyTypeAllowed` for a port of any type, the name given with
    /// [`PortDecl::with_btcpp_type`], or else the Rust type name.
    pub fn btcpp_type(&self) -> String {
        match (&self.btcpp_type, self.kind) {
            (Some(name), _) => name.clone(),
            (None, PortKind::Any) => "BT::AnyTypeAllowed".to_owned(),
            (None, _) => btcpp_type_name(self.type_name),
        }
    }

    /// Names the port's type for node models (the C++ type of the node this port stands
    /// for, such as `geometry_msgs::msg::PoseStamped`).
    pub fn with_btcpp_type(mut self, name: &str) -> Self {
        self.btcpp_type = Some(name.to_owned());
        self
    }

    /// The description (empty when none was given).
    pub fn description(&self) -> &str {
        &self.description
    }

    /// Whether the port may be left out although it has no default.
    pub fn is_optional(&self) -> bool {
        self.optional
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
pub fn input_port<T: FromPortStr + Clone + Any>(name: &str) -> PortDecl {
    PortDecl::new::<T>(name, PortDirection::Input, Some(parse_boxed::<T>)).cloning::<T>()
}

/// A port that is read and written through a `{key}`, or given as text: then the node
/// works on the parsed literal (as BehaviorTree.CPP's Loop nodes take their queue).
pub fn inout_port_or_text<T: FromPortStr + Clone + Any>(name: &str) -> PortDecl {
    PortDecl::new::<T>(name, PortDirection::InOut, Some(parse_boxed::<T>)).cloning::<T>()
}

/// An input port of any type (BehaviorTree.CPP's `AnyTypeAllowed`): a literal is read as
/// text, and `{key}` does not fix the entry's type.
pub fn input_port_any(name: &str) -> PortDecl {
    any_port(name, PortDirection::Input)
}

/// An output port of any type: `{key}` does not fix the entry's type.
pub fn output_port_any(name: &str) -> PortDecl {
    any_port(name, PortDirection::Output)
}

/// A port of any type that is read and written: a literal is read as text, and `{key}`
/// does not fix the entry's type.
pub fn inout_port_any(name: &str) -> PortDecl {
    any_port(name, PortDirection::InOut)
}

fn any_port(name: &str, direction: PortDirection) -> PortDecl {
    let mut port = input_port::<String>(name);
    port.direction = direction;
    port.kind = PortKind::Any;
    port
}

/// BehaviorTree.CPP's name (as its node models print it) of a Rust type name given by
/// `std::any::type_name`: the primitive and standard types it shares, the rest unchanged.
pub(crate) fn btcpp_type_name(rust: &str) -> String {
    let generic = |prefix: &str| {
        rust.strip_prefix(prefix)
            .and_then(|r| r.strip_suffix('>'))
            .map(btcpp_type_name)
    };
    if let Some(item) = generic("alloc::vec::Vec<") {
        return format!("std::vector<{item}>");
    }
    if let Some(item) = generic("alloc::collections::vec_deque::VecDeque<") {
        return format!("std::deque<{item}>");
    }
    let name = match rust {
        "alloc::string::String" | "&str" | "classical_bt::script::Script" => "std::string",
        "f64" => "double",
        "f32" => "float",
        "bool" => "bool",
        "i8" => "signed char",
        "i16" => "short",
        "i32" => "int",
        "i64" | "isize" => "long",
        "u8" => "unsigned char",
        "u16" => "unsigned short",
        "u32" => "unsigned int",
        "u64" | "usize" => "unsigned long",
        "core::time::Duration" => "std::chrono::milliseconds",
        "classical_bt::status::Status" => "BT::NodeStatus",
        other => other,
    };
    name.to_owned()
}

/// A port that names a blackboard entry, as `key` or `{key}`, without reading it or fixing
/// its type (the entry of SetBlackboard, UnsetBlackboard and the *Updated nodes).
pub fn entry_port(name: &str) -> PortDecl {
    let mut port = PortDecl::new::<String>(name, PortDirection::Input, None);
    port.kind = PortKind::Key;
    port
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
        assert_eq!(Vec::<i32>::from_port_str("1;2;"), Ok(vec![1, 2]));
        assert_eq!(Vec::<i32>::from_port_str(""), Ok(vec![]));
        assert!(Vec::<i32>::from_port_str(";1").is_err());
        assert_eq!(
            VecDeque::<String>::from_port_str("a;;b"),
            Ok(VecDeque::from([
                "a".to_owned(),
                String::new(),
                "b".to_owned()
            ]))
        );
        assert_eq!(
            Duration::from_port_str("250"),
            Ok(Duration::from_millis(250))
        );
        assert!(u32::from_port_str("-1").is_err());
    }

    #[test]
    fn rust_types_have_behaviortree_cpp_names() {
        assert_eq!(input_port::<String>("a").btcpp_type(), "std::string");
        assert_eq!(input_port::<f64>("a").btcpp_type(), "double");
        assert_eq!(input_port::<u32>("a").btcpp_type(), "unsigned int");
        assert_eq!(input_port::<Vec<i32>>("a").btcpp_type(), "std::vector<int>");
        assert_eq!(input_port_any("a").btcpp_type(), "BT::AnyTypeAllowed");
        assert_eq!(
            output_port::<Duration>("a")
                .with_btcpp_type("x::Y")
                .btcpp_type(),
            "x::Y"
        );
        struct Pose;
        assert!(output_port::<Pose>("p").btcpp_type().ends_with("Pose"));
    }

    #[test]
    fn blackboard_pointers_are_recognised() {
        assert_eq!(blackboard_key("{goal}"), Some("goal"));
        assert_eq!(blackboard_key(" { goal } "), Some("goal"));
        assert_eq!(blackboard_key("goal"), None);
    }
}

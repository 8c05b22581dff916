//! Node parameters with typed defaults, as in rclcpp's `declare_parameter<T>`.

use std::fmt;

/// A parameter value, one of ROS 2's parameter types.
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterValue {
    /// `bool`.
    Bool(bool),
    /// `integer` (64-bit).
    Integer(i64),
    /// `double`.
    Double(f64),
    /// `string`.
    String(String),
    /// `bool[]`.
    BoolArray(Vec<bool>),
    /// `integer[]`.
    IntegerArray(Vec<i64>),
    /// `double[]`.
    DoubleArray(Vec<f64>),
    /// `string[]`.
    StringArray(Vec<String>),
}

impl ParameterValue {
    /// The ROS 2 name of the value's type.
    pub fn type_name(&self) -> &'static str {
        match self {
            ParameterValue::Bool(_) => "bool",
            ParameterValue::Integer(_) => "integer",
            ParameterValue::Double(_) => "double",
            ParameterValue::String(_) => "string",
            ParameterValue::BoolArray(_) => "bool[]",
            ParameterValue::IntegerArray(_) => "integer[]",
            ParameterValue::DoubleArray(_) => "double[]",
            ParameterValue::StringArray(_) => "string[]",
        }
    }
}

impl fmt::Display for ParameterValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParameterValue::Bool(v) => write!(f, "{v}"),
            ParameterValue::Integer(v) => write!(f, "{v}"),
            ParameterValue::Double(v) => write!(f, "{v}"),
            ParameterValue::String(v) => write!(f, "{v:?}"),
            ParameterValue::BoolArray(v) => write!(f, "{v:?}"),
            ParameterValue::IntegerArray(v) => write!(f, "{v:?}"),
            ParameterValue::DoubleArray(v) => write!(f, "{v:?}"),
            ParameterValue::StringArray(v) => write!(f, "{v:?}"),
        }
    }
}

/// A Rust type that is one of the parameter types.
pub trait ParameterType: Sized {
    /// The ROS 2 name of the type.
    const TYPE_NAME: &'static str;
    /// Wraps the value.
    fn into_value(self) -> ParameterValue;
    /// Unwraps a value of this type; `None` for another type.
    fn from_value(value: &ParameterValue) -> Option<Self>;
}

macro_rules! parameter_type {
    ($($ty:ty => $variant:ident, $name:literal;)*) => {
        $(impl ParameterType for $ty {
            const TYPE_NAME: &'static str = $name;
            fn into_value(self) -> ParameterValue {
                ParameterValue::$variant(self)
            }
            fn from_value(value: &ParameterValue) -> Option<Self> {
                match value {
                    ParameterValue::$variant(v) => Some(v.clone()),
                    _ => None,
                }
            }
        }

        impl From<$ty> for ParameterValue {
            fn from(value: $ty) -> Self {
                ParameterValue::$variant(value)
            }
        })*
    };
}

parameter_type! {
    bool => Bool, "bool";
    i64 => Integer, "integer";
    f64 => Double, "double";
    String => String, "string";
    Vec<bool> => BoolArray, "bool[]";
    Vec<i64> => IntegerArray, "integer[]";
    Vec<f64> => DoubleArray, "double[]";
    Vec<String> => StringArray, "string[]";
}

impl From<&str> for ParameterValue {
    fn from(value: &str) -> Self {
        ParameterValue::String(value.to_owned())
    }
}

//! Typed errors: [`BtError`] while ticking, [`LoadError`] while building a tree.

use std::fmt;
use std::ops::Deref;

/// An error raised while ticking or halting a tree, with the path of the node that raised
/// it. Ticking stops at the first error; the tree can be halted and ticked again.
///
/// It is one pointer wide, so the `Result<Status, BtError>` of every tick stays small; its
/// fields are read through [`Deref`] (`err.path`, `err.kind`).
#[derive(Debug)]
pub struct BtError(Box<BtErrorDetail>);

/// The contents of a [`BtError`].
#[derive(Debug)]
pub struct BtErrorDetail {
    /// Path of the node that failed (see [`crate::NodeInfo::path`]).
    pub path: String,
    /// What went wrong.
    pub kind: BtErrorKind,
}

impl BtError {
    /// An error of the node at `path`.
    pub fn new(path: impl Into<String>, kind: BtErrorKind) -> Self {
        Self(Box::new(BtErrorDetail {
            path: path.into(),
            kind,
        }))
    }

    /// Takes the error apart.
    pub fn into_detail(self) -> BtErrorDetail {
        *self.0
    }
}

impl Deref for BtError {
    type Target = BtErrorDetail;

    fn deref(&self) -> &BtErrorDetail {
        &self.0
    }
}

impl fmt::Display for BtError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "node {}: {}", self.path, self.kind)
    }
}

impl std::error::Error for BtError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.kind {
            BtErrorKind::Custom(inner) => Some(inner.as_ref()),
            _ => None,
        }
    }
}

/// What went wrong while ticking.
#[derive(Debug, thiserror::Error)]
pub enum BtErrorKind {
    /// The node has no port of that name.
    #[error("no port named `{0}`")]
    UnknownPort(String),
    /// The port is bound to a blackboard entry that has no value yet.
    #[error("port `{port}` reads blackboard entry `{key}`, which has no value")]
    EmptyEntry {
        /// The port.
        port: String,
        /// The blackboard key.
        key: String,
    },
    /// A value of another type was found or written.
    #[error("port or entry `{name}` holds `{found}`, but `{expected}` was used")]
    TypeMismatch {
        /// The port or blackboard key.
        name: String,
        /// The type the node asked for.
        expected: &'static str,
        /// The type that is stored or declared.
        found: &'static str,
    },
    /// A text value could not be converted into the port's type.
    #[error("port `{port}`: cannot convert `{text}`: {reason}")]
    BadValue {
        /// The port.
        port: String,
        /// The text.
        text: String,
        /// Why not.
        reason: String,
    },
    /// A node returned [`crate::Status::Idle`] from a tick.
    #[error("a tick returned IDLE")]
    ReturnedIdle,
    /// A synchronous action or a condition returned Running.
    #[error("a {0} may not return RUNNING")]
    ReturnedRunning(&'static str),
    /// The node's configuration makes ticking impossible (for example a Parallel threshold
    /// larger than its number of children).
    #[error("{0}")]
    Logic(String),
    /// A script failed: an undefined entry, a type mismatch, an operator applied to
    /// values it does not take.
    #[error("script `{script}`: {message}")]
    Script {
        /// The script's text.
        script: String,
        /// What went wrong.
        message: String,
    },
    /// An error of a user node.
    #[error("{0}")]
    Custom(Box<dyn std::error::Error + Send + Sync>),
}

/// Where in a tree description a load error was found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Position {
    /// The file name, or `<string>` for text given directly.
    pub source: String,
    /// 1-based line.
    pub line: u32,
    /// 1-based column.
    pub column: u32,
}

impl fmt::Display for Position {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.source, self.line, self.column)
    }
}

/// An error in a tree description (XML or a [`crate::TreeDocument`] built in code),
/// naming where it is.
#[derive(Debug, thiserror::Error)]
#[error("{position}: {kind}")]
pub struct LoadError {
    /// Where it is.
    pub position: Position,
    /// What is wrong.
    pub kind: LoadErrorKind,
}

/// What is wrong in a tree description.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum LoadErrorKind {
    /// The file could not be read.
    #[error("cannot read file: {0}")]
    Io(String),
    /// The text is not well-formed XML.
    #[error("malformed XML: {0}")]
    Xml(String),
    /// The document does not have the expected structure.
    #[error("{0}")]
    Structure(String),
    /// A BehaviorTree.CPP feature outside the supported subset.
    #[error("unsupported: {0}")]
    Unsupported(String),
    /// No builder is registered under that node type.
    #[error("unknown node type `{0}`")]
    UnknownNodeType(String),
    /// The node type has no such port.
    #[error("node type `{node}` has no port `{port}`")]
    UnknownPort {
        /// Node type.
        node: String,
        /// Port given.
        port: String,
    },
    /// A required input port was not given and has no default.
    #[error("node type `{node}` needs port `{port}`")]
    MissingPort {
        /// Node type.
        node: String,
        /// Missing port.
        port: String,
    },
    /// A literal port value does not parse into the port's type.
    #[error("port `{port}`: `{value}` is not a valid {type_name}: {reason}")]
    BadValue {
        /// Port.
        port: String,
        /// Text given.
        value: String,
        /// The port's type.
        type_name: &'static str,
        /// Why not.
        reason: String,
    },
    /// Two ports of different types use the same blackboard entry.
    #[error("blackboard entry `{key}` is used as `{first}` and as `{second}`")]
    EntryTypeConflict {
        /// The key.
        key: String,
        /// The type of its first use.
        first: &'static str,
        /// The conflicting type.
        second: &'static str,
    },
    /// The number of children does not fit the node type.
    #[error("node type `{node}` {expected}, but has {found} children")]
    ChildCount {
        /// Node type.
        node: String,
        /// What is expected, as words.
        expected: &'static str,
        /// How many it has.
        found: usize,
    },
    /// A SubTree names a tree that is not defined.
    #[error("no BehaviorTree with ID `{0}`")]
    UnknownSubtree(String),
    /// A tree includes itself through SubTrees.
    #[error("recursive SubTree: {0}")]
    RecursiveSubtree(String),
    /// A script in an attribute does not parse.
    #[error(
        "attribute `{attribute}`: syntax error at column {column} of the script `{script}`: {message}"
    )]
    Script {
        /// The attribute (`code`, `if`, `_skipIf`, ...).
        attribute: String,
        /// The script.
        script: String,
        /// The 1-based column in the script.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// A node builder refused its configuration.
    #[error("{0}")]
    Builder(String),
}

//! The crate's error type.

use std::time::Duration;

/// What went wrong in a call to the framework.
#[derive(Debug, Clone, thiserror::Error)]
pub enum Error {
    /// A node, topic, service or parameter name breaks the ROS 2 naming rules.
    #[error("invalid name {name:?}: {reason}")]
    InvalidName {
        /// The name as given.
        name: String,
        /// Which rule it breaks.
        reason: &'static str,
    },
    /// A topic or service is already used with another message type.
    #[error("{name} has type {existing}, not {requested}")]
    TypeMismatch {
        /// The topic or service.
        name: String,
        /// The type it already has.
        existing: String,
        /// The type asked for.
        requested: String,
    },
    /// A second service with the same name was created.
    #[error("a service named {name} already exists")]
    DuplicateService {
        /// The service.
        name: String,
    },
    /// A wait ended before what it waited for happened.
    #[error("timed out after {waited:?} waiting for {what}")]
    Timeout {
        /// What was awaited.
        what: String,
        /// How long the wait lasted.
        waited: Duration,
    },
    /// An argument is out of its valid range.
    #[error("invalid argument: {what}")]
    InvalidArgument {
        /// What is wrong.
        what: String,
    },
    /// The executor was shut down.
    #[error("the executor has been shut down")]
    Shutdown,
    /// A parameter was read or set before being declared.
    #[error("parameter {name} is not declared")]
    ParameterNotDeclared {
        /// The parameter.
        name: String,
    },
    /// A parameter was declared twice.
    #[error("parameter {name} is already declared")]
    ParameterAlreadyDeclared {
        /// The parameter.
        name: String,
    },
    /// A parameter value has another type than the parameter.
    #[error("parameter {name} has type {expected}, got a value of type {found}")]
    ParameterType {
        /// The parameter.
        name: String,
        /// Its declared type.
        expected: &'static str,
        /// The type of the value given or asked for.
        found: &'static str,
    },
    /// A message could not be encoded or decoded as CDR.
    #[error("CDR encoding of {type_name}: {detail}")]
    Encoding {
        /// The message type.
        type_name: &'static str,
        /// What the encoder said.
        detail: String,
    },
    /// An action server rejected a goal.
    #[error("the action server of {action} rejected the goal {goal_id}")]
    GoalRejected {
        /// The action.
        action: String,
        /// The goal's id.
        goal_id: String,
    },
    /// The action server a goal went to is gone (dropped, or its process ended) before the
    /// goal ended; or a server goal handle was used after its server was dropped.
    #[error("the action server of {action} is gone")]
    ActionServerGone {
        /// The action.
        action: String,
    },
    /// A goal was asked to change to a state it cannot reach from its current one (for
    /// example to succeed after it was canceled).
    #[error("goal {goal_id} of {action} cannot go from {from} to {to}")]
    InvalidGoalTransition {
        /// The action.
        action: String,
        /// The goal's id.
        goal_id: String,
        /// Its current state.
        from: &'static str,
        /// The state asked for.
        to: &'static str,
    },
    /// The DDS layer reported an error.
    #[error("DDS: {action}: {detail}")]
    Dds {
        /// What was being done.
        action: String,
        /// What RustDDS or ros2-client said.
        detail: String,
    },
}

impl Error {
    /// A DDS error, from the action and the library's error.
    pub(crate) fn dds(action: impl Into<String>, detail: impl std::fmt::Debug) -> Error {
        Error::Dds {
            action: action.into(),
            detail: format!("{detail:?}"),
        }
    }
}

/// The crate's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

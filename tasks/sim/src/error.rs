//! The typed errors of the simulator: bad world files, bad parameters, recording failures.

use std::path::PathBuf;

/// Everything that can go wrong in this crate.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// A world file could not be read.
    #[error("cannot read world file {path}: {source}")]
    ReadWorld {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A world file is malformed or inconsistent.
    #[error("{file}:{line}:{column}: {message}")]
    WorldFile {
        /// The file (or the world's name for embedded worlds).
        file: String,
        /// 1-based line of the problem.
        line: usize,
        /// 1-based column of the problem.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// No built-in world has this name.
    #[error("unknown world {0:?} (known worlds: t1, t2, t3, t4)")]
    UnknownWorld(String),
    /// The parameters and the world do not fit together.
    #[error("invalid simulation setup: {0}")]
    Config(String),
    /// Writing or reading an MCAP recording failed.
    #[error("MCAP recording: {0}")]
    Mcap(#[from] mcap::McapError),
    /// A message could not be encoded as JSON.
    #[error("recorded message: {0}")]
    Json(#[from] serde_json::Error),
    /// A message could not be encoded as CDR.
    #[error("recorded message: {0}")]
    Cdr(#[from] topic_service::Error),
    /// A recorded message does not decode as its topic's message type.
    #[error("recorded message {index} on {topic} (log time {log_time} ns): {source}")]
    Decode {
        /// The message's topic.
        topic: String,
        /// The message's position in the file (0-based, all topics counted).
        index: usize,
        /// The message's log time, nanoseconds.
        log_time: u64,
        /// What the decoder said.
        source: DecodeError,
    },
    /// A file operation failed.
    #[error("{action} {path}: {source}")]
    Io {
        /// What was being done.
        action: &'static str,
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// Drawing a plot failed.
    #[error("plot {path}: {message}")]
    Plot {
        /// The output file.
        path: PathBuf,
        /// What the drawing backend said.
        message: String,
    },
}

/// Why a recorded message did not decode.
#[derive(Debug, thiserror::Error)]
pub enum DecodeError {
    /// Its JSON does not parse, or does not fit the message type.
    #[error(transparent)]
    Json(#[from] serde_json::Error),
    /// Its CDR does not decode as the message type.
    #[error(transparent)]
    Cdr(#[from] topic_service::Error),
    /// It is in another encoding than its topic's messages are recorded in.
    #[error("message encoding {found:?}, expected {expected:?}")]
    Encoding {
        /// The encoding of the message's channel.
        found: String,
        /// The encoding the topic is recorded in.
        expected: &'static str,
    },
}

//! The harness library: the source-code reuse analyzer ([`reuse`]), which reads Rust sources
//! and behavior-tree XML and computes, per task implementation, how much of it is reused
//! framework code.
#![deny(missing_docs)]

pub mod reuse;

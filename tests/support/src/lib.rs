//! Helpers for the workspace's tests that are part of no framework: the private network
//! namespace DDS tests run in ([`netns`]) and the one shared Python virtual environment for
//! tests with a Python peer ([`pyvenv`]). A dev-dependency only: no library or binary of the
//! workspace links it.
#![deny(missing_docs)]

pub mod netns;
pub mod pyvenv;

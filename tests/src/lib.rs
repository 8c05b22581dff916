//! The workspace's end-to-end tests (in `tests/`): behaviour that spans several crates, such
//! as the planning crate's path following driving the simulated robot. Tests of the
//! harness binary itself live in its package `analysis/harness`, where cargo provides its path.
#![deny(missing_docs)]

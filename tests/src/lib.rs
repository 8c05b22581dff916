//! The workspace's end-to-end tests (in `tests/`): behaviour that spans several crates, such
//! as the planning crate's path following driving the simulated robot, the tasks'
//! implementations agreeing with each other, repeating bit for bit and surviving faults,
//! and the tidy checks (`tests/tidy.rs`) that read the workspace's manifests and sources and
//! fail when an invariant of ARCHITECTURE.md is broken. Tests of the harness binary itself
//! live in its package `analysis/harness`, where cargo provides its path.
#![deny(missing_docs)]

//! Integration tests of the framework: each structure's control and data flow, each
//! paradigm on a toy domain, and the errors.

mod errors;
mod flows;
mod paradigms;
mod toy;

//! Solvers: grid path planning, tour planning and POMDP planning.

pub mod pomdp;

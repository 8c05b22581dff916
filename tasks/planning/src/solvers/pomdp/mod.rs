//! POMDP planning: problem interfaces, the `.pomdp` format, an offline point-based solver
//! with policy-graph extraction and an online planner.
//!
//! Problems and solvers are kept apart, as in POMDPs.jl: [`model::DiscreteModel`] (explicit
//! tables over indices) and [`model::GenerativeModel`] (a simulator over the problem's own,
//! possibly continuous, types) are the interfaces; [`table::TableModel`] implements both
//! and is what [`parse::parse_pomdp`] reads. The offline solver ([`point_based::solve`])
//! works on any explicit model and its lower bound yields a [`policy_graph::PolicyGraph`],
//! the contingent plan a P-A/S structure executes. The online planner
//! ([`despot::Despot`]) works on any generative model with a [`particles::ParticleBelief`].
pub mod alpha;
pub mod belief;
pub mod despot;
pub mod mdp;
pub mod model;
pub mod models;
pub mod parse;
pub mod particles;
pub mod point_based;
pub mod policy_graph;
pub mod sawtooth;
pub mod simulate;
pub mod table;
pub mod write;

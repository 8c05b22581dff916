//! POMDP planning: problem interfaces, the `.pomdp` format, an offline point-based solver
//! with policy-graph extraction and an online planner.
//!
//! Problems and solvers are kept apart, as in POMDPs.jl.
//!
//! - Problems: [`model::DiscreteModel`] (explicit tables over indices) and
//!   [`model::GenerativeModel`] (a simulator over the problem's own, possibly continuous,
//!   types) are the interfaces; [`table::TableModel`] implements both and is what
//!   [`parse::parse_pomdp`] reads and [`write::write_pomdp`] writes. [`models`] holds Tiger,
//!   Tag and LaserTag. Beliefs: [`belief::DiscreteBelief`] (exact) and
//!   [`particles::ParticleBelief`] (a particle filter).
//! - Bounds: an online planner values a problem through the interfaces of [`bounds`] (a
//!   default policy for lower bounds, a per-state upper bound), which problems implement
//!   without depending on any solver; [`mdp`] gives the MDP values behind upper bounds.
//! - Offline: [`point_based::solve`] works on any explicit model, between the lower bound
//!   of [`alpha`] vectors and the upper bound of [`sawtooth`] points; the lower bound yields
//!   a [`policy_graph::PolicyGraph`], the contingent plan a P-A/S structure executes.
//! - Online: [`despot::Despot`] plans one step at a time on any generative model from a
//!   particle belief; [`simulate::run_episode`] runs it against the true model, and
//!   [`bench`] runs the built-in benchmarks as `harness pomdp bench` does.
//!
//! ```
//! use planning::solvers::pomdp::despot::{Despot, DespotConfig, SearchBudget};
//! use planning::solvers::pomdp::models::Tag;
//! use planning::solvers::pomdp::particles::ParticleBelief;
//! use rand::SeedableRng;
//!
//! let tag = Tag::new();
//! let heuristics = tag.heuristics();
//! let config = DespotConfig {
//!     scenarios: 100,
//!     budget: SearchBudget::Trials(20),
//!     ..DespotConfig::default()
//! };
//! let mut planner = Despot::new(&tag, config, heuristics.clone(), heuristics);
//! let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
//! let belief = ParticleBelief::initial(&tag, 500, &mut rng);
//! let plan = planner.plan(&tag, &belief);
//! assert!(plan.lower <= plan.upper);
//! ```
//!
//! The problems and the published figures they are compared with are in the repository's
//! `docs/pomdp-benchmarks.md`; the measured figures in `docs/results.md`.
pub mod alpha;
pub mod belief;
pub mod bench;
pub mod bounds;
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

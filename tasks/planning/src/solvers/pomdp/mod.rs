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
//!
//! # Measured figures
//!
//! Release builds through `harness pomdp ...` on the shared 2-core machine while five other
//! engineers were building and testing (load average 11 to 18), so wall-clock budgets
//! bought much less CPU than on an idle machine: the offline Tag run below got 45.6 s of CPU
//! in its 120 s. Facts about the problems: `shared/reference/pomdp-benchmarks.md`.
//!
//! Offline solver (`pomdp solve`, defaults: precision 1e-3, trials aiming at half the
//! current gap, depth 200):
//! - Tiger (`data/tiger.pomdp`): lower 19.37082, upper 19.37176 (target 19.3713 within
//!   1e-3) after 55 trials in 0.09 s; the policy graph has 5 nodes, the optimal
//!   listen-until-two-ahead plan, with every door opening and every cancelling pair of
//!   hearings leading back to the start.
//! - Tag (`data/tag.pomdp`, 870 states, `--timeout 120`): lower bound -6.064 (SARSOP's
//!   -6.16; target within 5%, i.e. above -6.47), upper bound -2.48 (the sawtooth upper
//!   bound closes slowly, so the run ends at the time limit), 1175 trials, 442 alpha
//!   vectors after pruning, 32872 upper-bound points.
//!
//! Online planner (`pomdp bench`, DESPOT with K = 500 scenarios, depth 90, xi = 0.95, no
//! regularization, full-length rollouts of the default policy over all of a node's
//! particles, 5000 belief particles with 5% reinvigoration, at most 100 steps, 0.1 s of
//! wall-clock search per step). The budget is checked between trials, and under this load a
//! single trial often took longer than the budget, so the search ran only about 2 trials per
//! step on Tag: the figures measure the planner starved of CPU, not at its design point.
//! - Tag, 500 episodes, seed 2026, 2 episodes in parallel: mean discounted reward -7.968,
//!   stderr 0.262, 21.8 steps per episode, 2.1 trials per step, every episode ended with a
//!   tag. This misses the target of -6.6 (published at 1 s per step: AR-DESPOT
//!   -6.26 +- 0.28, POMCP -7.14 +- 0.28). Pilots (same settings unless noted): 30 episodes
//!   seed 1, -6.74 +- 1.06; 40 episodes seed 7 with rollouts cut at 20 steps over 100
//!   particles, -7.35 +- 0.82 (7.9 trials per step); the same with K = 100 and all
//!   particles, -8.60 +- 0.79 (13.8 trials per step).
//! - LaserTag, 500 episodes, seed 2026: mean discounted reward -10.262, stderr 0.287, 30.4
//!   steps per episode, 59.8 trials per step, 473 episodes ended with a tag (a 100-episode
//!   pilot with the same seed: -9.93 +- 0.59).
//!   Published at 1 s per step: AR-DESPOT -9.34 +- 0.26, POMCP -19.58 +- 0.06 (on a
//!   different random map).
//!
//! The chase heuristics (both Tag and LaserTag) are the MDP values as upper bound and a
//! chase-the-mode default policy (move along a shortest path from the most frequent robot
//! cell toward the most frequent opponent cell of the node's particles, tag when they
//! coincide). The LaserTag map ([`models::laser_tag::LASER_TAG_MAP_SEED`] = 2013, `#` an
//! obstacle, row 0 at the top, 69 free cells):
//!
//! ```text
//! .....#.....
//! #.......#..
//! ..#......#.
//! ...........
//! ..#..#.....
//! ......#....
//! ...........
//! ```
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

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
//! Release builds through `harness pomdp ...` on the shared 2-core machine. Facts about the
//! problems: `shared/reference/pomdp-benchmarks.md`.
//!
//! Offline solver (`pomdp solve`, defaults: precision 1e-3, trials aiming at half the
//! current gap, depth 200), measured at load average 11 to 18 (the offline Tag run got
//! 45.6 s of CPU in its 120 s of wall-clock time):
//! - Tiger (`data/tiger.pomdp`): lower 19.37082, upper 19.37176 (target 19.3713 within
//!   1e-3) after 55 trials in 0.09 s; the policy graph has 5 nodes, the optimal
//!   listen-until-two-ahead plan, with every door opening and every cancelling pair of
//!   hearings leading back to the start.
//! - Tag (`data/tag.pomdp`, 870 states, `--timeout 120`): lower bound -6.064 (SARSOP's
//!   -6.16; target within 5%, i.e. above -6.47), upper bound -2.48 (the sawtooth upper
//!   bound closes slowly, so the run ends at the time limit), 1175 trials, 442 alpha
//!   vectors after pruning, 32872 upper-bound points.
//!
//! Online planner (`pomdp bench`): DESPOT with depth 90, xi = 0.95, 5000 belief particles
//! with 5% reinvigoration, at most 100 steps, 0.1 s of search per step. The budget is the
//! planning thread's CPU time (`--cpu-time`): the machine was shared with builds and other
//! benchmarks, and a wall-clock budget would have measured the load (the first session's
//! figures, -7.97 on Tag, came from about 2 trials per step for that reason); on an idle
//! core the two budgets buy the same search.
//!
//! Tag, the current planner: new nodes are valued by the mode-MDP default policy's
//! expected value ([`despot::DefaultPolicy::expected_value`]; the opponent's distribution
//! propagated exactly through Tag's observations, a particle lower bound in DESPOT's
//! terms), not by rollouts along the scenarios' random streams. At K = 500 a node's value
//! then costs about a tenth of a rollout over its particles, so 0.1 s buys DESPOT's
//! published K = 500 with about 67 trials per step instead of about 10. Declared in
//! advance as the judged run:
//! - Tag, expected values, K = 500, lambda 0.3, 500 episodes, seed 2030, 2 in parallel:
//!   mean discounted reward -6.294, stderr 0.254, 18.2 steps per episode, 67.2 trials per
//!   step, every episode ended with a tag. This meets the target of -6.6 at 0.1 s per step
//!   (published at 1 s per step: AR-DESPOT -6.26 +- 0.28, POMCP -7.14 +- 0.28).
//! - The pilots that chose it (seed 32, 200 episodes, 0.1 s of CPU, lambda 0.3): rollouts
//!   at K = 100 -7.322 +- 0.435 (52.7 trials per step); expected values at K = 100
//!   -7.223 +- 0.395 (92.5), K = 500 -6.222 +- 0.422 (66.8), K = 1000 -6.665 +- 0.408
//!   (47.2). With the final code (first step's groups merged by what the robot sees, ties
//!   of the opponent's mode by rounding), K = 500: lambda 0.1 -6.407 +- 0.420, 0.3 -6.376
//!   +- 0.421, 1.0 -7.950 +- 0.412.
//! - LaserTag keeps rollouts (its noisy laser readings would split the exact propagation
//!   into too many observations). With the current code (mode-MDP rollouts), K = 500,
//!   lambda 0.3, 500 episodes, seed 2026: -11.059, stderr 0.292, 33.6 steps per episode,
//!   62.7 trials per step, 474 episodes ended with a tag (published at 1 s per step, on a
//!   different random map: AR-DESPOT -9.34 +- 0.26, POMCP -19.58 +- 0.06). Its earlier
//!   figures are below.
//!
//! The history of the Tag figures, with rollouts (a Tag trial then cost about a third of
//! what it did in the first session: the opponent's walk by table lookup, rollouts stepped
//! in place, each new node's rollout also valuing its default action's children):
//! - Tag, the run declared in advance as the judged one: K = 100 scenarios, no
//!   regularization, 500 episodes, seed 2026, 2 in parallel: mean discounted reward
//!   -7.572, stderr 0.262, 20.8 steps per episode, 74.5 trials per step, every episode ended
//!   with a tag. This misses the target of -6.6 (published at 1 s per step: AR-DESPOT
//!   -6.26 +- 0.28, POMCP -7.14 +- 0.28).
//! - Tag, other runs of the same planner at the same budget (each from its own seed, so
//!   they differ in their episodes' starts): K = 200, 500 episodes, seed 1: -6.430 +-
//!   0.267 (44.5 trials per step); seed 2, 200 episodes: K = 100 -6.567 +- 0.419 (72.0),
//!   K = 200 -7.139 +- 0.407 (45.9). Over these 1400 episodes the mean is about -7.0: the
//!   planner is near -7 at this budget, and a single 500-episode run can land half a point
//!   either side. A QMDP default policy (the action maximizing the particles' summed MDP
//!   Q-values) did worse than chasing the mode: -7.38 +- 0.58 against -5.62 +- 0.58, 100
//!   episodes at a fixed 10 trials per step.
//! - LaserTag, K = 500, no regularization, 500 episodes, seed 2026: -11.217, stderr 0.295,
//!   35.8 steps per episode, 550 trials per step, 449 episodes ended with a tag. The first
//!   session's run of the same seed, with about 60 trials per step, gave -10.262 +- 0.287:
//!   more search did worse, the sign of a tree overfitting its scenarios that DESPOT's
//!   regularization is for. Published at 1 s per step: AR-DESPOT -9.34 +- 0.26, POMCP
//!   -19.58 +- 0.06 (on a different random map).
//!
//! Regularization (`--lambda`), first applied only to the root's choice (the tree pruned
//! bottom-up at lambda per node, as in Somani et al. 2013), chosen on the first 100
//! episodes of seed 2026 against the unregularized run above (paired differences, Tag with
//! K = 100): lambda 0.01 +0.20 +- 0.26, 0.1 +0.82 +- 0.56, 0.3 +1.39 +- 0.69, 1.0 +1.32 +-
//! 0.74; LaserTag (K = 500) 0.01 +0.24 +- 0.57, 0.1 +0.13 +- 0.60. Then, declared in
//! advance on fresh episodes:
//! - Tag, K = 100, lambda 0.3, 500 episodes, seed 2027: -6.988, stderr 0.268, 19.8 steps
//!   per episode, 71.9 trials per step. Closer, but still short of the target of -6.6.
//! - LaserTag, K = 500, lambda 0.3, the first 200 episodes of seed 2026: -10.403 +- 0.436
//!   (589 trials per step), +0.72 +- 0.43 over the same episodes without regularization.
//!
//! The regularization now acts inside the search as in AR-DESPOT (Ye et al. 2017), so
//! trials also stop refining subtrees that cannot pay for their size. Same pilot episodes:
//! lambda 0.3 +1.61 +- 0.68, 1.0 +1.22 +- 0.75. Declared in advance:
//! - Tag, K = 100, lambda 0.3, 500 episodes, seed 2028: -6.865, stderr 0.271, 19.6 steps
//!   per episode, 47.1 trials per step (fewer than without regularization: trials end
//!   sooner and reach deeper). Still short of the target of -6.6, by one stderr.
//!
//! Mode-MDP default policy (Tag, K = 100, lambda 0.3, 100 episodes each, against the
//! chase-the-mode policy on the same seed): at a fixed 10 trials per step, seed 21, -7.206
//! +- 0.538 against -8.146 +- 0.526 (paired +0.94 +- 0.72); at 0.1 s of CPU per step, seed
//! 31, -5.692 +- 0.627 against -6.375 +- 0.649 (+0.68 +- 0.69, with a tie rule of the
//! MDP's actions since changed to the first in action order). Declared in advance:
//! - Tag, mode-MDP, K = 100, lambda 0.3, 500 episodes, seed 2029: -7.172, stderr 0.268,
//!   20.0 steps per episode, 51.1 trials per step. The pilots' gain did not show; short of
//!   the target of -6.6.
//! - LaserTag, mode-MDP, K = 500, lambda 0.3, the first 200 episodes of seed 2026:
//!   -10.888 +- 0.432 (63.4 trials per step). The chase policy with the same planner gives
//!   -10.403 +- 0.436 there (164.7 trials per step), every episode exactly as with the
//!   regularization at the root only: at lambda 0.3 and K = 500 the LaserTag tree seldom
//!   beats its default policy, so the policy decides, and mode-MDP is 0.49 +- 0.40 worse.
//!
//! Where the budget goes (Tag, mode-MDP, lambda 0.3, seed 31, 100 episodes unless said):
//! fixed 10, 25, 50 and 100 trials per step at K = 100 gave -6.94, -6.48, -6.91 and -6.82
//! (stderr about 0.66 each); K = 500 at 100 trials per step, about ten times the search
//! of 0.1 s, gave -6.60 over 93 episodes, +0.25 +- 0.78 over K = 100 at 100 trials on the
//! same episodes. At 0.1 s of CPU (chase policy): K = 200 -6.38, K = 500 -6.95 (lambda
//! 0.3) and -6.76 (lambda 0.01); K = 500 with rollouts estimated from 50 particles -7.62
//! (46 trials per step). With the chase policy on seed 11, 400 trials per step did worse
//! than 50 over 44 episodes (-0.52 +- 0.35). So past about 25 trials per step more search
//! at K = 100 buys nothing measurable, and more scenarios at what 0.1 s pays for with
//! rollouts do not either: with rollouts, DESPOT sits near -7.0 on Tag at 0.1 s. What
//! moved it was valuing nodes without rollouts, so that K = 500 gets its trials (above).
//!
//! Tried and not adopted: skipping moves into walls in the search (such a move only waits
//! while the opponent runs; 4 % of the steps of 30 traced episodes were such waits):
//! +0.54 +- 0.32 at 25 fixed trials (seed 31), but +0.10 +- 0.23 at 0.1 s of CPU (seed 32,
//! 200 episodes: -7.225 against -7.322). Scenarios drawn by systematic sampling over the
//! belief's particles (as DESPOT's C++ code does) instead of independently: over 200 plans
//! from one fixed belief (robot in a corner, opponent uniform, 25 trials) the root chose
//! its most frequent action 137 times instead of 113, and no more often from a second one.
//!
//! The chase heuristics (both Tag and LaserTag) are the MDP values as upper bound and,
//! since those pilots, the mode-MDP default policy of DESPOT's own Tag (the MDP's action
//! for the most frequent robot cell and the most frequent opponent cell of the node's
//! particles). The runs before the pilots used a chase-the-mode policy (a shortest-path
//! move from the most frequent robot cell toward the most frequent opponent cell, tag when
//! they coincide). The LaserTag map ([`models::laser_tag::LASER_TAG_MAP_SEED`] = 2013, `#` an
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
pub mod bench;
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

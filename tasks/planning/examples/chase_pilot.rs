//! Pilot of the online planner on Tag and LaserTag with diagnostics per episode: the
//! discounted reward, the steps, and the belief's mass on the true opponent cell and the
//! true robot cell over the episode.
//!
//! `chase_pilot PROBLEM SEED EPISODES TRIALS SCENARIOS LAMBDA` (PROBLEM `tag` or `lasertag`;
//! TRIALS 0 for 0.1 s of thread CPU time per step), the episodes seeded as `pomdp bench`
//! seeds them, 5000 belief particles, at most 100 steps. The environment variable
//! `ROLLOUT_DEPTH` caps the default policy's rollouts (`--rollout-depth` of `pomdp bench`),
//! and `TRACE=E` prints every step of episode `E`: the true cells, the action, the root's
//! bounds and the belief's four most frequent states.

use std::time::Duration;

use planning::solvers::pomdp::bench::episode_seed;
use planning::solvers::pomdp::bounds::{DefaultPolicy, UpperBound};
use planning::solvers::pomdp::despot::{Despot, DespotConfig, SearchBudget};
use planning::solvers::pomdp::model::ObservationLikelihood;
use planning::solvers::pomdp::models::grid_chase::{ChaseGrid, ChaseState};
use planning::solvers::pomdp::models::{LaserTag, Tag};
use planning::solvers::pomdp::particles::{FilterConfig, ParticleBelief};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn run<M, P, U>(
    model: &M,
    grid: &ChaseGrid,
    policy: &P,
    upper: &U,
    config: &DespotConfig,
    seed: u64,
    episodes: usize,
) where
    M: ObservationLikelihood<State = ChaseState, Action = usize>,
    P: DefaultPolicy<M> + Clone,
    U: UpperBound<M> + Clone,
{
    let filter = FilterConfig::default();
    let mut rewards = Vec::new();
    let trace: Option<usize> = std::env::var("TRACE").ok().and_then(|t| t.parse().ok());
    for e in 0..episodes {
        let seed = episode_seed(seed, e);
        let mut world_rng = ChaCha8Rng::seed_from_u64(seed);
        let mut belief_rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5EED_BE11_EF00_0001);
        let mut planner = Despot::new(
            model,
            DespotConfig {
                seed: seed ^ 0xD5_907,
                ..config.clone()
            },
            policy.clone(),
            upper.clone(),
        );
        let mut state = model.sample_initial(&mut world_rng);
        let mut belief = ParticleBelief::initial(model, filter.num_particles, &mut belief_rng);
        let (mut reward, mut discount, mut steps, mut done) = (0.0, 1.0, 0, false);
        let (mut min_opp, mut sum_opp, mut min_rob) = (1.0f64, 0.0, 1.0f64);
        let mut trials = 0;
        while steps < 100 {
            let plan = planner.plan(model, &belief);
            trials += plan.trials;
            if trace == Some(e) {
                let b = &belief;
                let n = grid.num_cells();
                let mut counts = vec![0usize; n * n];
                for p in b.particles() {
                    counts[p.robot * n + p.opponent] += 1;
                }
                let mut idx: Vec<usize> = (0..n * n).collect();
                idx.sort_by_key(|&i| std::cmp::Reverse(counts[i]));
                let top: Vec<String> = idx[..4]
                    .iter()
                    .map(|&i| {
                        format!(
                            "{:?}->{:?}:{}",
                            grid.coords(i / n),
                            grid.coords(i % n),
                            counts[i]
                        )
                    })
                    .collect();
                println!(
                    "  step {steps} robot {:?} opp {:?} action {} lower {:.3} upper {:.3} trials {} top {}",
                    grid.coords(state.robot),
                    grid.coords(state.opponent),
                    plan.action_index,
                    plan.lower,
                    plan.upper,
                    plan.trials,
                    top.join(" ")
                );
            }
            let step = model.step(&state, &plan.action, &mut world_rng);
            reward += discount * step.reward;
            discount *= model.discount();
            steps += 1;
            state = step.next;
            if model.is_terminal(&state) {
                done = true;
                break;
            }
            belief = belief
                .update(
                    model,
                    &plan.action,
                    &step.observation,
                    &filter,
                    &mut belief_rng,
                )
                .expect("no depletion");
            let n = belief.particles().len() as f64;
            let opp = belief
                .particles()
                .iter()
                .filter(|s| s.opponent == state.opponent)
                .count() as f64
                / n;
            let rob = belief
                .particles()
                .iter()
                .filter(|s| s.robot == state.robot)
                .count() as f64
                / n;
            min_opp = min_opp.min(opp);
            min_rob = min_rob.min(rob);
            sum_opp += opp;
        }
        rewards.push(reward);
        println!(
            "episode {e} reward {reward:.3} steps {steps} done {done} trials/step {:.1} opp_mass min {min_opp:.4} mean {:.3} rob_mass min {min_rob:.4}",
            trials as f64 / steps as f64,
            sum_opp / steps as f64
        );
    }
    let n = rewards.len() as f64;
    let mean = rewards.iter().sum::<f64>() / n;
    let var = rewards.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    println!("mean {mean:.4} stderr {:.4} episodes {n}", (var / n).sqrt());
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let problem = args[1].as_str();
    let seed: u64 = args[2].parse().unwrap();
    let episodes: usize = args[3].parse().unwrap();
    let trials: usize = args[4].parse().unwrap();
    let scenarios: usize = args[5].parse().unwrap();
    let lambda: f64 = args[6].parse().unwrap();
    let config = DespotConfig {
        scenarios,
        budget: if trials == 0 {
            SearchBudget::ThreadTime(Duration::from_millis(100))
        } else {
            SearchBudget::Trials(trials)
        },
        lambda,
        rollout_depth: std::env::var("ROLLOUT_DEPTH")
            .ok()
            .and_then(|d| d.parse().ok())
            .unwrap_or(usize::MAX),
        ..DespotConfig::default()
    };
    match problem {
        "tag" => {
            let m = Tag::new();
            let h = m.heuristics();
            run(&m, &m.grid().clone(), &h, &h, &config, seed, episodes);
        }
        _ => {
            let m = LaserTag::new();
            let h = m.heuristics();
            run(&m, &m.grid().clone(), &h, &h, &config, seed, episodes);
        }
    }
}

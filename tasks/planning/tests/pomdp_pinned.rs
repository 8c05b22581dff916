//! Tiger, Tag and LaserTag episodes and plans pinned bit for bit: the online planner, its
//! heuristics and the episode runner compute exactly what they computed when these values
//! were recorded, so a restructuring that changes any result fails here.

use planning::solvers::pomdp::bench::{BenchConfig, Benchmark, episode_seed, run_benchmark};
use planning::solvers::pomdp::bounds::{DefaultPolicy, FixedAction, StateValues, UpperBound};
use planning::solvers::pomdp::despot::{Despot, DespotConfig, SearchBudget};
use planning::solvers::pomdp::mdp::mdp_values;
use planning::solvers::pomdp::model::ObservationLikelihood;
use planning::solvers::pomdp::models::{LaserTag, Tag, tiger};
use planning::solvers::pomdp::particles::{FilterConfig, ParticleBelief};
use planning::solvers::pomdp::simulate::{Episode, run_episode};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// One episode: discounted reward (bits), steps, trials, whether it ended in a terminal
/// state.
type EpisodePin = (u64, usize, usize, bool);

/// One plan: chosen action, root lower and upper bound (bits), and the bits of each root
/// action's lower and upper bound.
type PlanPin = (usize, u64, u64, Vec<(u64, u64)>);

fn episodes<M, P, U>(
    model: &M,
    config: &DespotConfig,
    heuristics: (&P, &U),
    filter: &FilterConfig,
    max_steps: usize,
    seed: u64,
    count: usize,
) -> Vec<EpisodePin>
where
    M: ObservationLikelihood,
    P: DefaultPolicy<M> + Clone,
    U: UpperBound<M> + Clone,
{
    let episodes: Vec<Episode> = (0..count)
        .map(|e| {
            run_episode(
                model,
                config.clone(),
                heuristics.0.clone(),
                heuristics.1.clone(),
                filter,
                max_steps,
                episode_seed(seed, e),
            )
            .expect("no depletion")
        })
        .collect();
    pins(&episodes)
}

fn pins(episodes: &[Episode]) -> Vec<EpisodePin> {
    episodes
        .iter()
        .map(|ep| {
            (
                ep.discounted_reward.to_bits(),
                ep.steps,
                ep.trials,
                ep.terminated,
            )
        })
        .collect()
}

fn first_plan<M, P, U>(model: &M, config: &DespotConfig, policy: P, upper: U) -> PlanPin
where
    M: ObservationLikelihood,
    P: DefaultPolicy<M>,
    U: UpperBound<M>,
{
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let belief = ParticleBelief::initial(model, 1000, &mut rng);
    let plan = Despot::new(model, config.clone(), policy, upper).plan(model, &belief);
    (
        plan.action_index,
        plan.lower.to_bits(),
        plan.upper.to_bits(),
        plan.action_bounds
            .iter()
            .map(|(l, u)| (l.to_bits(), u.to_bits()))
            .collect(),
    )
}

fn config(scenarios: usize, trials: usize, lambda: f64) -> DespotConfig {
    DespotConfig {
        scenarios,
        budget: SearchBudget::Trials(trials),
        lambda,
        ..DespotConfig::default()
    }
}

fn filter(particles: usize) -> FilterConfig {
    FilterConfig {
        num_particles: particles,
        ..FilterConfig::default()
    }
}

#[test]
fn tiger_is_pinned() {
    let model = tiger();
    let upper = StateValues(mdp_values(&model, 1e-9));
    let config = config(500, 20, 0.0);
    let eps = episodes(
        &model,
        &config,
        (&FixedAction(0), &upper),
        &filter(5000),
        20,
        5,
        3,
    );
    let plan = first_plan(&model, &config, FixedAction(0), upper);
    assert_eq!(eps, TIGER_EPISODES);
    assert_eq!(plan, tiger_plan());
}

#[test]
fn tag_is_pinned() {
    let model = Tag::new();
    let h = model.heuristics();
    let config = config(500, 10, 0.3);
    let eps = episodes(&model, &config, (&h, &h), &filter(2000), 100, 2030, 3);
    let plan = first_plan(&model, &config, h.clone(), h);
    assert_eq!(eps, TAG_EPISODES);
    assert_eq!(plan, tag_plan());
}

#[test]
fn laser_tag_is_pinned() {
    let model = LaserTag::new();
    let h = model.heuristics();
    let config = config(100, 5, 0.3);
    let eps = episodes(&model, &config, (&h, &h), &filter(2000), 30, 2026, 2);
    let plan = first_plan(&model, &config, h.clone(), h);
    assert_eq!(eps, LASER_TAG_EPISODES);
    assert_eq!(plan, laser_tag_plan());
}

/// Discounted rewards 15.3222, 22.1629, 18.3885
#[test]
fn the_benchmark_runner_gives_the_pinned_episodes_on_any_number_of_threads() {
    for (benchmark, scenarios, trials, lambda, max_steps, seed, pinned) in [
        (Benchmark::Tiger, 500, 20, 0.0, 20, 5, &TIGER_EPISODES[..]),
        (Benchmark::Tag, 500, 10, 0.3, 100, 2030, &TAG_EPISODES[..]),
        (
            Benchmark::LaserTag,
            100,
            5,
            0.3,
            30,
            2026,
            &LASER_TAG_EPISODES[..],
        ),
    ] {
        for threads in [1, 2] {
            let bench = BenchConfig {
                episodes: pinned.len(),
                max_steps,
                seed,
                threads,
                despot: config(scenarios, trials, lambda),
                filter: filter(if benchmark == Benchmark::Tiger {
                    5000
                } else {
                    2000
                }),
            };
            let seen = std::sync::Mutex::new(Vec::new());
            let episodes = run_benchmark(benchmark, &bench, |e, _| {
                seen.lock().unwrap().push(e);
            })
            .unwrap();
            assert_eq!(
                pins(&episodes),
                pinned,
                "{benchmark:?} on {threads} threads"
            );
            let mut seen = seen.into_inner().unwrap();
            seen.sort();
            assert_eq!(seen, (0..pinned.len()).collect::<Vec<_>>());
        }
    }
}

const TIGER_EPISODES: [EpisodePin; 3] = [
    (4624815257350337813, 20, 400, false),
    (4626931514490556004, 20, 400, false),
    (4625869107766844558, 20, 400, false),
];

/// Action 0, root bounds [-11.4686, 160.9309].
fn tiger_plan() -> PlanPin {
    (
        0,
        13846017876354702246,
        4639866268840334848,
        vec![
            (13846017876354702246, 4639866268840334848),
            (13857809834762389780, 4639181901526932355),
            (13857052824187741860, 4639429599506437732),
        ],
    )
}

/// Discounted rewards -11.2403, -5.3698, -4.5997
const TAG_EPISODES: [EpisodePin; 3] = [
    (13845889397748429051, 25, 240, true),
    (13841103857012346582, 15, 138, true),
    (13840236899306732393, 14, 131, true),
];

/// Action 3, root bounds [-7.3621, -0.3201].
fn tag_plan() -> PlanPin {
    (
        3,
        13843347015184558000,
        13822810725245619075,
        vec![
            (13843209901492651316, 13819602507209269268),
            (13843237695406362273, 13823831544203710418),
            (13843746865249685795, 13824483721391537686),
            (13843053421094819352, 13804833240984683776),
            (13848446466942034424, 13844153561201062910),
        ],
    )
}

/// Discounted rewards -15.7072, -15.7072
const LASER_TAG_EPISODES: [EpisodePin; 2] = [
    (13848404036334678747, 30, 150, false),
    (13848404036334678747, 30, 148, false),
];

/// Action 2, root bounds [-15.9667, -2.8246].
fn laser_tag_plan() -> PlanPin {
    (
        2,
        13848550101078303324,
        13836914996123444942,
        vec![
            (13848679455311604484, 13836522062340332966),
            (13848550101078303324, 13836355200322591650),
            (13848436197514429728, 13836450626472187752),
            (13848505054969116685, 13836239456179339368),
            (13851228527807685138, 13845948972712099588),
        ],
    )
}

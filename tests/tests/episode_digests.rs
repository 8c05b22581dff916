//! Pinned episodes: the SHA-256 of every implementation's episode on a few seeds (its
//! `harness run` JSON with the decisions, and the ground-truth trace of the robot, the
//! obstacles and the target at every physics step, bit for bit), against the digests in
//! `episode_digests.txt`. A change meant to make the episode loop faster must leave them
//! all as they are; a change of behaviour on purpose rewrites the file with
//! `UPDATE_EPISODE_DIGESTS=1 cargo test --release -p tests --test episode_digests` and says
//! so in its commit.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Mutex;

use sha2::{Digest, Sha256};
use tasks::runner::{RunOptions, RunResult, run};
use tasks::{Approach, Task};

/// The seeds pinned for every implementation.
const SEEDS: [u64; 3] = [0, 7, 13];

/// The file of the pinned digests, one `task approach seed digest` line per episode.
fn digests_file() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/episode_digests.txt")
}

/// The digest of an episode: its JSON record, then every traced position's bits.
fn digest(result: &RunResult) -> String {
    let mut hash = Sha256::new();
    hash.update(result.to_json().to_string().as_bytes());
    let trace = result.trace.as_ref().expect("the episode was traced");
    let paths = std::iter::once(&trace.robot)
        .chain(&trace.obstacles)
        .chain([&trace.target, &trace.collisions]);
    for path in paths {
        hash.update((path.len() as u64).to_le_bytes());
        for p in path {
            hash.update(p.x.to_bits().to_le_bytes());
            hash.update(p.y.to_bits().to_le_bytes());
        }
    }
    hash.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

/// Every pinned episode's key and digest, run on all CPUs.
fn digests_now() -> BTreeMap<String, String> {
    let mut todo: Vec<(Task, Approach, u64)> = Vec::new();
    for task in Task::ALL {
        for approach in Approach::ALL {
            todo.extend(SEEDS.iter().map(|&seed| (task, approach, seed)));
        }
    }
    let todo = Mutex::new(todo);
    let done = Mutex::new(BTreeMap::new());
    let workers = std::thread::available_parallelism().map_or(1, usize::from);
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                while let Some((task, approach, seed)) = todo.lock().unwrap().pop() {
                    let options = RunOptions {
                        trace: true,
                        ..RunOptions::default()
                    };
                    let result = run(task, approach, seed, &options).expect("the episode runs");
                    done.lock()
                        .unwrap()
                        .insert(format!("{task} {approach} {seed}"), digest(&result));
                }
            });
        }
    });
    done.into_inner().unwrap()
}

/// The `harness run` arguments of the episode `key` (`task approach seed`).
fn run_arguments(key: &str) -> String {
    let mut parts = key.split(' ');
    let mut next = || parts.next().unwrap_or_default();
    format!("--task {} --approach {} --seed {}", next(), next(), next())
}

#[test]
fn every_pinned_episode_is_unchanged() {
    let now = digests_now();
    let path = digests_file();
    if std::env::var_os("UPDATE_EPISODE_DIGESTS").is_some() {
        let text: String = now.iter().map(|(k, d)| format!("{k} {d}\n")).collect();
        std::fs::write(&path, text).expect("writing the digests file");
    }
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let mut pinned = BTreeMap::new();
    for (i, line) in text.lines().enumerate() {
        let (key, digest) = line
            .rsplit_once(' ')
            .unwrap_or_else(|| panic!("{}:{}: not `key digest`", path.display(), i + 1));
        pinned.insert(key.to_owned(), digest.to_owned());
    }
    let changed: Vec<String> = now
        .iter()
        .filter(|(k, d)| pinned.get(*k) != Some(*d))
        .map(|(k, _)| run_arguments(k))
        .collect();
    let stale: Vec<&String> = pinned.keys().filter(|k| !now.contains_key(*k)).collect();
    assert!(
        changed.is_empty() && stale.is_empty(),
        "{} episode(s) differ from {}: {}; pinned but not run: {stale:?}",
        changed.len(),
        path.display(),
        changed.join("; ")
    );
}

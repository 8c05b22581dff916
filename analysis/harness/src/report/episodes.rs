//! Episodes of a sweep: the plan (every task, approach and seed, in one fixed order), the
//! per-episode record, the parallel run with its progress bar, and the JSON-lines files
//! through which shards of a sweep (`eval --shard K/N`) are run apart and merged again.
//!
//! A records file starts with one header line naming the whole plan and the shard, then
//! holds one [`Episode`] per line. Merging checks that every file has the same plan, and
//! that together they hold each of its episodes exactly once.

use std::collections::{BTreeMap, BTreeSet};
use std::ops::Range;
use std::path::Path;

use anyhow::{Context, bail};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use tasks::runner::{RunOptions, RunResult, run as run_episode};
use tasks::{Approach, Task};

/// One episode to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct EpisodeId {
    /// The task.
    pub task: Task,
    /// The approach.
    pub approach: Approach,
    /// The seed.
    pub seed: u64,
}

impl std::fmt::Display for EpisodeId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "--task {} --approach {} --seed {}",
            self.task, self.approach, self.seed
        )
    }
}

/// What a sweep runs: every approach on every task over a half-open seed range.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Plan {
    /// Task ids, in order.
    pub tasks: Vec<String>,
    /// Approach ids, in order.
    pub approaches: Vec<String>,
    /// The seeds, `start..end`.
    pub seeds: Range<u64>,
}

impl Plan {
    /// The plan over `tasks`, `approaches` and `seeds`.
    pub fn new(tasks: &[Task], approaches: &[Approach], seeds: Range<u64>) -> Plan {
        Plan {
            tasks: tasks.iter().map(Task::to_string).collect(),
            approaches: approaches.iter().map(Approach::to_string).collect(),
            seeds,
        }
    }

    /// The tasks of the plan.
    pub fn task_list(&self) -> anyhow::Result<Vec<Task>> {
        self.tasks
            .iter()
            .map(|t| t.parse().map_err(anyhow::Error::from))
            .collect()
    }

    /// The approaches of the plan.
    pub fn approach_list(&self) -> anyhow::Result<Vec<Approach>> {
        self.approaches
            .iter()
            .map(|a| a.parse().map_err(anyhow::Error::from))
            .collect()
    }

    /// Every episode, task by task, approach by approach, seed by seed.
    pub fn episodes(&self) -> anyhow::Result<Vec<EpisodeId>> {
        let approaches = self.approach_list()?;
        let mut out = Vec::new();
        for task in self.task_list()? {
            for &approach in &approaches {
                for seed in self.seeds.clone() {
                    out.push(EpisodeId {
                        task,
                        approach,
                        seed,
                    });
                }
            }
        }
        Ok(out)
    }
}

/// Shard `index` of `count`: the episodes whose position in the plan is `index` modulo
/// `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// K, from 0.
    pub index: usize,
    /// N, at least 1.
    pub count: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;

    fn from_str(s: &str) -> Result<Shard, String> {
        let (k, n) = s
            .split_once('/')
            .ok_or_else(|| format!("shard {s:?} is not of the form K/N"))?;
        let parse = |v: &str| {
            v.trim()
                .parse::<usize>()
                .map_err(|e| format!("shard {s:?}: {v:?} is not a number ({e})"))
        };
        let (index, count) = (parse(k)?, parse(n)?);
        if count == 0 || index >= count {
            return Err(format!(
                "shard {s:?}: K must be in 0..N and N at least 1 (K/N = {index}/{count})"
            ));
        }
        Ok(Shard { index, count })
    }
}

impl Shard {
    /// The whole plan as one shard.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// The shard's episodes of `all`.
    pub fn select(self, all: &[EpisodeId]) -> Vec<EpisodeId> {
        all.iter()
            .enumerate()
            .filter(|(i, _)| i % self.count == self.index)
            .map(|(_, e)| *e)
            .collect()
    }
}

/// The record of one episode (the JSON object `harness run` prints).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Episode {
    /// Task id.
    pub task: String,
    /// Approach id.
    pub approach: String,
    /// The seed.
    pub seed: u64,
    /// Whether the task was achieved.
    pub success: bool,
    /// Why not.
    pub reason: Option<String>,
    /// Simulated time at the end, seconds.
    pub sim_time: f64,
    /// Collision events.
    pub collisions: u32,
    /// The task's own figures.
    pub metrics: serde_json::Value,
}

impl Episode {
    /// The record of a run.
    pub fn from_result(r: &RunResult) -> Episode {
        Episode {
            task: r.task.to_string(),
            approach: r.approach.to_string(),
            seed: r.seed,
            success: r.success,
            reason: r.reason.clone(),
            sim_time: r.sim_time,
            collisions: r.collisions,
            metrics: r.metrics.clone(),
        }
    }

    /// The `harness run` arguments that replay it.
    pub fn run_command(&self) -> String {
        format!(
            "cargo run --release -- run --task {} --approach {} --seed {}",
            self.task, self.approach, self.seed
        )
    }

    fn key(&self) -> (String, String, u64) {
        (self.task.clone(), self.approach.clone(), self.seed)
    }
}

/// Runs `episodes` on `jobs` threads (all CPUs when `None`) with a progress bar on standard
/// error; the records come back in the order of `episodes`, whatever the job count, each
/// with the reference figures of its task and seed ([`tasks::reference_metrics`]) added to
/// its metrics.
pub fn run_all(episodes: &[EpisodeId], jobs: Option<usize>) -> anyhow::Result<Vec<Episode>> {
    if jobs == Some(0) {
        bail!("--jobs must be at least 1");
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .context("starting the worker threads")?;
    let bar = ProgressBar::new(episodes.len() as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} episodes, {elapsed} ({eta} left)")
            .context("progress bar template")?,
    );
    let records = pool.install(|| {
        episodes
            .par_iter()
            .map(|&id| {
                let result = run_episode(id.task, id.approach, id.seed, &RunOptions::default())
                    .with_context(|| format!("run {id}"))?;
                bar.inc(1);
                Ok(Episode::from_result(&result))
            })
            .collect::<anyhow::Result<Vec<Episode>>>()
    })?;
    bar.finish_and_clear();
    let runs: BTreeSet<(Task, u64)> = episodes.iter().map(|id| (id.task, id.seed)).collect();
    let references = pool.install(|| {
        runs.par_iter()
            .map(|&(task, seed)| {
                let reference = tasks::reference_metrics(task, seed)
                    .with_context(|| format!("reference figures of {task} seed {seed}"))?;
                Ok(((task.to_string(), seed), reference))
            })
            .collect::<anyhow::Result<BTreeMap<(String, u64), serde_json::Value>>>()
    })?;
    Ok(records
        .into_iter()
        .map(|mut record| {
            if let (Some(metrics), Some(serde_json::Value::Object(reference))) = (
                record.metrics.as_object_mut(),
                references.get(&(record.task.clone(), record.seed)),
            ) {
                metrics.extend(reference.clone());
            }
            record
        })
        .collect())
}

/// The header line of a records file.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
struct Header {
    plan: Plan,
    shard: Shard,
}

/// Writes a shard's records as JSON lines (header first).
pub fn write_records(
    path: &Path,
    plan: &Plan,
    shard: Shard,
    records: &[Episode],
) -> anyhow::Result<()> {
    let mut text = serde_json::to_string(&Header {
        plan: plan.clone(),
        shard,
    })?;
    text.push('\n');
    for r in records {
        text.push_str(&serde_json::to_string(r)?);
        text.push('\n');
    }
    std::fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
}

/// Reads records files written by shards of one plan and returns the plan and all its
/// records in plan order; an episode held twice, one missing, one outside the plan, or a
/// file of another plan is an error naming it.
pub fn merge_records(paths: &[impl AsRef<Path>]) -> anyhow::Result<(Plan, Vec<Episode>)> {
    let mut plan: Option<(Plan, String)> = None;
    let mut found: BTreeMap<(String, String, u64), (Episode, String)> = BTreeMap::new();
    for path in paths {
        let path = path.as_ref();
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {name}"))?;
        let mut lines = text.lines().enumerate();
        let header: Header = match lines.next() {
            Some((_, line)) => serde_json::from_str(line)
                .with_context(|| format!("{name}:1: not a records header"))?,
            None => bail!("{name} is empty (no records header)"),
        };
        match &plan {
            None => plan = Some((header.plan.clone(), name.clone())),
            Some((p, first)) if *p != header.plan => bail!(
                "{name} is a shard of another sweep than {first} ({:?} against {:?})",
                header.plan,
                p
            ),
            Some(_) => {}
        }
        for (i, line) in lines {
            if line.trim().is_empty() {
                continue;
            }
            let record: Episode = serde_json::from_str(line)
                .with_context(|| format!("{name}:{}: not an episode record", i + 1))?;
            let key = record.key();
            if let Some((_, other)) = found.get(&key) {
                bail!(
                    "episode --task {} --approach {} --seed {} is in both {other} and {name}",
                    key.0,
                    key.1,
                    key.2
                );
            }
            found.insert(key, (record, name.clone()));
        }
    }
    let Some((plan, _)) = plan else {
        bail!("no records files given");
    };
    let mut records = Vec::new();
    let mut missing = Vec::new();
    for id in plan.episodes()? {
        match found.remove(&(id.task.to_string(), id.approach.to_string(), id.seed)) {
            Some((record, _)) => records.push(record),
            None => missing.push(id.to_string()),
        }
    }
    if let Some(((task, approach, seed), (_, file))) = found.into_iter().next() {
        bail!(
            "{file} holds --task {task} --approach {approach} --seed {seed}, which is not in the sweep"
        );
    }
    if !missing.is_empty() {
        bail!(
            "{} episode(s) of the sweep are in no file: {}",
            missing.len(),
            missing.join("; ")
        );
    }
    Ok((plan, records))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_plan() {
        let plan = Plan::new(&[Task::T1], &Approach::ALL, 0..7);
        let all = plan.episodes().unwrap();
        assert_eq!(all.len(), 21);
        let mut union: Vec<EpisodeId> = (0..4)
            .flat_map(|k| Shard { index: k, count: 4 }.select(&all))
            .collect();
        union.sort();
        let mut sorted = all.clone();
        sorted.sort();
        assert_eq!(union, sorted);
        assert_eq!(Shard::ALL.select(&all), all);
    }

    #[test]
    fn shard_specs_are_checked() {
        assert_eq!("1/3".parse::<Shard>(), Ok(Shard { index: 1, count: 3 }));
        assert!("3/3".parse::<Shard>().unwrap_err().contains("0..N"));
        assert!("0/0".parse::<Shard>().is_err());
        assert!("2".parse::<Shard>().unwrap_err().contains("K/N"));
    }
}

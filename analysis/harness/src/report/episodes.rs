//! Episodes of a sweep: the plan (every task or variant, approach and seed, in one fixed
//! order), the
//! per-episode record, the parallel run with its progress bar, and the JSON-lines files
//! through which shards of a sweep (`eval --shard K/N`) are run apart and merged again.
//!
//! A records file starts with one header line naming the whole plan and the shard, then
//! holds one [`Episode`] per line. Merging checks that every file has the same plan, and
//! that together they hold each of its episodes exactly once. The header also carries the
//! stamp of the binary that ran the shard (the commit and the digest of its sources), and
//! each record its checksum: shards of different builds, a record edited by hand or one
//! outside its shard are refused, naming the file and line.

use std::collections::{BTreeMap, BTreeSet};
use std::ops::Range;
use std::path::Path;

use anyhow::{Context, bail};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use tasks::runner::{RunOptions, RunResult, TimedDecision, run as run_episode};

use crate::output_file::OutputFile;
use crate::sources::{Stamp, hex};
use tasks::{Approach, TaskId};

/// The `harness run` arguments that name `id`: `--task t3`, or `--task t3 --variant online`.
pub fn task_args(id: TaskId) -> String {
    match id.variant() {
        None => format!("--task {}", id.task()),
        Some(variant) => format!("--task {} --variant {}", id.task(), variant.name()),
    }
}

/// One episode to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct EpisodeId {
    /// The task or variant.
    pub task: TaskId,
    /// The approach.
    pub approach: Approach,
    /// The seed.
    pub seed: u64,
}

impl std::fmt::Display for EpisodeId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} --approach {} --seed {}",
            task_args(self.task),
            self.approach,
            self.seed
        )
    }
}

/// What a sweep runs: every approach on every task (or variant) over a half-open seed
/// range.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Plan {
    /// Task ids (`t3`, or a variant's `t3-online`), in order.
    pub tasks: Vec<String>,
    /// Approach ids, in order.
    pub approaches: Vec<String>,
    /// The seeds, `start..end`.
    pub seeds: Range<u64>,
}

impl Plan {
    /// The plan over `tasks` (tasks or variants), `approaches` and `seeds`.
    pub fn new<T: Copy + Into<TaskId>>(
        tasks: &[T],
        approaches: &[Approach],
        seeds: Range<u64>,
    ) -> Plan {
        Plan {
            tasks: tasks.iter().map(|&t| t.into().to_string()).collect(),
            approaches: approaches.iter().map(Approach::to_string).collect(),
            seeds,
        }
    }

    /// The tasks and variants of the plan.
    pub fn task_list(&self) -> anyhow::Result<Vec<TaskId>> {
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

    /// Checks a plan read from a file: known, distinct tasks and approaches, at least one
    /// of each, and a non-empty seed range of at most [`MAX_SEEDS`] seeds.
    pub fn validate(&self) -> anyhow::Result<()> {
        let (tasks, approaches) = (self.task_list()?, self.approach_list()?);
        if tasks.is_empty() || approaches.is_empty() {
            bail!("the plan names no task or no approach");
        }
        if tasks.iter().collect::<BTreeSet<_>>().len() != tasks.len()
            || approaches.iter().collect::<BTreeSet<_>>().len() != approaches.len()
        {
            bail!("the plan names a task or an approach twice");
        }
        check_seeds(&self.seeds)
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

/// The most seeds one sweep may hold.
pub const MAX_SEEDS: u64 = 100_000;

/// Fails unless `seeds` is a non-empty range of at most [`MAX_SEEDS`] seeds.
pub fn check_seeds(seeds: &Range<u64>) -> anyhow::Result<()> {
    if seeds.start >= seeds.end {
        bail!(
            "the seed range {}..{} is empty (it is half-open)",
            seeds.start,
            seeds.end
        );
    }
    if seeds.end - seeds.start > MAX_SEEDS {
        bail!(
            "the seed range {}..{} holds {} seeds; a sweep holds at most {MAX_SEEDS}",
            seeds.start,
            seeds.end,
            seeds.end - seeds.start
        );
    }
    Ok(())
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
    /// Task id (the task a variant varies, for a variant's episode).
    pub task: String,
    /// The variant's name (`online`), for a variant's episode only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub variant: Option<String>,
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
    /// The implementation's decisions, all of them (the report's decision agreement compares
    /// them across approaches, also from records).
    pub decisions: Vec<TimedDecision>,
}

impl Episode {
    /// The record of a run.
    pub fn from_result(r: &RunResult) -> Episode {
        Episode {
            task: r.task.to_string(),
            variant: r.variant.map(|v| v.name().to_owned()),
            approach: r.approach.to_string(),
            seed: r.seed,
            success: r.success,
            reason: r.reason.clone(),
            sim_time: r.sim_time,
            collisions: r.collisions,
            metrics: r.metrics.clone(),
            decisions: r.decisions.clone(),
        }
    }

    /// What it ran, as the plan names it: the task id, or the variant's (`t3-online`).
    pub fn id(&self) -> String {
        match &self.variant {
            None => self.task.clone(),
            Some(variant) => format!("{}-{variant}", self.task),
        }
    }

    /// The `harness run` arguments that replay it.
    pub fn run_command(&self) -> String {
        let variant = match &self.variant {
            None => String::new(),
            Some(variant) => format!(" --variant {variant}"),
        };
        format!(
            "cargo run --release -- run --task {}{variant} --approach {} --seed {}",
            self.task, self.approach, self.seed
        )
    }

    fn key(&self) -> (String, String, u64) {
        (self.id(), self.approach.clone(), self.seed)
    }
}

/// A rough CPU cost of one episode of `task`, in milliseconds on this project's 2-core
/// reference machine (docs/results.md, issue 31, "Task 4's cell map once per process");
/// it orders a sweep's work, never its results.
pub fn expected_cost(task: TaskId) -> u32 {
    use tasks::{Task, Variant};
    match task {
        TaskId::Task(Task::T1) => 75,
        TaskId::Task(Task::T2) => 100,
        TaskId::Task(Task::T3) => 50,
        TaskId::Task(Task::T4) => 240,
        TaskId::Task(Task::T5) => 160,
        TaskId::Variant(Variant::Online) => 30,
        TaskId::Variant(Variant::Greedy) => 80,
    }
}

/// One piece of a sweep's work: an episode, or the reference figures of a task and seed.
#[derive(Debug, Clone, Copy)]
enum Work {
    /// The episode at this position of the sweep.
    Episode(usize),
    /// The reference figures of this task and seed.
    Reference(tasks::Task, u64),
}

impl Work {
    /// Its expected cost ([`expected_cost`]; a reference costs an episode of its task's
    /// reference run, task 4's greedy chase, and nothing for the other tasks).
    fn cost(self, episodes: &[EpisodeId]) -> u32 {
        match self {
            Work::Episode(i) => expected_cost(episodes[i].task),
            Work::Reference(tasks::Task::T4, _) => {
                expected_cost(TaskId::Variant(tasks::Variant::Greedy))
            }
            Work::Reference(..) => 0,
        }
    }
}

/// What a piece of work gave.
enum Done {
    Episode(usize, Box<Episode>),
    Reference((String, u64), serde_json::Value),
}

/// Runs `episodes` on `jobs` threads (all CPUs when `None`) with a progress bar on standard
/// error; the records come back in the order of `episodes`, whatever the job count, each
/// with the reference figures of its task (the one a variant varies) and seed
/// ([`tasks::reference_metrics`]) added to its metrics.
///
/// The episodes and the references are one queue, on the same threads, taken longest
/// first by [`expected_cost`] (in plan order among equals): a thread that finishes takes
/// the next piece, so the last pieces are short ones and no thread waits long at the end.
pub fn run_all(episodes: &[EpisodeId], jobs: Option<usize>) -> anyhow::Result<Vec<Episode>> {
    let jobs = job_count(jobs)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .context("starting the worker threads")?;
    let bar = ProgressBar::new(episodes.len() as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} episodes, {elapsed} ({eta} left)")
            .context("progress bar template")?,
    );
    let runs: BTreeSet<(tasks::Task, u64)> = episodes
        .iter()
        .map(|id| (id.task.task(), id.seed))
        .collect();
    let mut work: Vec<Work> = (0..episodes.len()).map(Work::Episode).collect();
    work.extend(runs.iter().map(|&(task, seed)| Work::Reference(task, seed)));
    // Stable: plan order among equal costs.
    work.sort_by_key(|w| std::cmp::Reverse(w.cost(episodes)));
    let done = pool.install(|| {
        work.into_iter()
            .par_bridge()
            .map(|piece| match piece {
                Work::Episode(i) => {
                    let id = episodes[i];
                    let result = run_episode(id.task, id.approach, id.seed, &RunOptions::default())
                        .with_context(|| format!("run {id}"))?;
                    bar.inc(1);
                    Ok(Done::Episode(i, Box::new(Episode::from_result(&result))))
                }
                Work::Reference(task, seed) => {
                    let reference = tasks::reference_metrics(task, seed)
                        .with_context(|| format!("reference figures of {task} seed {seed}"))?;
                    Ok(Done::Reference((task.to_string(), seed), reference))
                }
            })
            .collect::<anyhow::Result<Vec<Done>>>()
    })?;
    bar.finish_and_clear();
    let mut records: Vec<Option<Episode>> = vec![None; episodes.len()];
    let mut references = BTreeMap::new();
    for piece in done {
        match piece {
            Done::Episode(i, record) => records[i] = Some(*record),
            Done::Reference(key, reference) => {
                references.insert(key, reference);
            }
        }
    }
    records
        .into_iter()
        .map(|record| {
            let mut record = record.context("an episode of the sweep gave no record")?;
            if let (Some(metrics), Some(serde_json::Value::Object(reference))) = (
                record.metrics.as_object_mut(),
                references.get(&(record.task.clone(), record.seed)),
            ) {
                metrics.extend(reference.clone());
            }
            Ok(record)
        })
        .collect()
}

/// The threads a sweep runs on: `jobs`, at least 1, and at most the CPUs (episodes are
/// bound by the CPU, so more threads only add switching; a larger `--jobs` is lowered
/// with a message); all CPUs when `None`.
pub fn job_count(jobs: Option<usize>) -> anyhow::Result<usize> {
    let cpus = std::thread::available_parallelism().map_or(1, usize::from);
    match jobs {
        None => Ok(cpus),
        Some(0) => bail!("--jobs must be at least 1"),
        Some(n) if n > cpus => {
            eprintln!("--jobs {n} is more than the {cpus} CPU(s): running {cpus} at once");
            Ok(cpus)
        }
        Some(n) => Ok(n),
    }
}

/// The header line of a records file: the whole plan, the shard and the binary's stamp.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Header {
    plan: Plan,
    shard: Shard,
    stamp: Stamp,
}

/// A record line: the episode and the SHA-256 of its JSON, so an edited value is found.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Line {
    #[serde(flatten)]
    episode: Episode,
    checksum: String,
}

/// The checksum of a record: the SHA-256 of its JSON.
fn checksum(episode: &Episode) -> anyhow::Result<String> {
    Ok(hex(&Sha256::digest(
        serde_json::to_string(episode)?.as_bytes(),
    )))
}

/// Writes a shard's records as JSON lines (header first, with `stamp`), each with its
/// checksum, under a temporary name renamed into place.
pub fn write_records(
    path: &Path,
    plan: &Plan,
    shard: Shard,
    stamp: &Stamp,
    records: &[Episode],
) -> anyhow::Result<()> {
    let mut text = serde_json::to_string(&Header {
        plan: plan.clone(),
        shard,
        stamp: stamp.clone(),
    })?;
    text.push('\n');
    for r in records {
        let line = Line {
            episode: r.clone(),
            checksum: checksum(r)?,
        };
        text.push_str(&serde_json::to_string(&line)?);
        text.push('\n');
    }
    OutputFile::new(path)?.write(text.as_bytes())
}

/// Reads records files written by shards of one plan and returns the plan and all its
/// records in plan order; an episode held twice, one missing, one outside the plan, or a
/// file of another plan is an error naming it.
pub fn merge_records(paths: &[impl AsRef<Path>]) -> anyhow::Result<(Plan, Stamp, Vec<Episode>)> {
    let mut plan: Option<(Plan, Stamp, String)> = None;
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
        header
            .plan
            .validate()
            .with_context(|| format!("{name}:1: the header's plan"))?;
        if header.shard.count == 0 || header.shard.index >= header.shard.count {
            bail!(
                "{name}:1: shard {}/{} is not a shard (K must be in 0..N)",
                header.shard.index,
                header.shard.count
            );
        }
        match &plan {
            None => plan = Some((header.plan.clone(), header.stamp.clone(), name.clone())),
            Some((p, _, first)) if *p != header.plan => bail!(
                "{name} is a shard of another sweep than {first} ({:?} against {:?})",
                header.plan,
                p
            ),
            Some((_, stamp, first)) if *stamp != header.stamp => bail!(
                "{name} was made by another build than {first} (commit {}, sources {} against \
                 commit {}, sources {})",
                header.stamp.commit,
                header.stamp.sources,
                stamp.commit,
                stamp.sources
            ),
            Some(_) => {}
        }
        let shard_episodes: BTreeSet<(String, String, u64)> = header
            .shard
            .select(&header.plan.episodes()?)
            .iter()
            .map(|id| (id.task.to_string(), id.approach.to_string(), id.seed))
            .collect();
        for (i, line) in lines {
            if line.trim().is_empty() {
                continue;
            }
            let Line {
                episode: record,
                checksum: stated,
            } = serde_json::from_str(line)
                .with_context(|| format!("{name}:{}: not an episode record", i + 1))?;
            if checksum(&record)? != stated {
                bail!(
                    "{name}:{}: the record does not match its checksum (edited or damaged)",
                    i + 1
                );
            }
            let key = record.key();
            if !shard_episodes.contains(&key) {
                bail!(
                    "{name}:{}: --task {} --approach {} --seed {} is not an episode of the \
                     shard {}/{} its header names",
                    i + 1,
                    key.0,
                    key.1,
                    key.2,
                    header.shard.index,
                    header.shard.count
                );
            }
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
    let Some((plan, stamp, _)) = plan else {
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
    Ok((plan, stamp, records))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_plan() {
        let plan = Plan::new(&[tasks::Task::T1], &Approach::ALL, 0..7);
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
    fn a_variants_episodes_and_records_name_it() {
        let online = TaskId::Variant(tasks::Variant::Online);
        let plan = Plan::new(&[online], &[Approach::ClassicalBt], 0..1);
        assert_eq!(plan.tasks, ["t3-online"]);
        assert_eq!(plan.task_list().unwrap(), [online]);
        let ids = plan.episodes().unwrap();
        assert_eq!(
            ids[0].to_string(),
            "--task t3 --variant online --approach classical-bt --seed 0"
        );
        let mut record = Episode {
            task: "t3".into(),
            variant: Some("online".into()),
            approach: "classical-bt".into(),
            seed: 0,
            success: true,
            reason: None,
            sim_time: 1.0,
            collisions: 0,
            metrics: serde_json::json!({}),
            decisions: Vec::new(),
        };
        assert_eq!(record.id(), "t3-online");
        assert!(
            record
                .run_command()
                .contains("--task t3 --variant online --approach")
        );
        let json = serde_json::to_value(&record).unwrap();
        assert_eq!(json["variant"], "online");
        // A task's record reads and writes as before variants existed.
        record.variant = None;
        let json = serde_json::to_value(&record).unwrap();
        assert!(json.get("variant").is_none(), "{json}");
        let back: Episode = serde_json::from_value(json).unwrap();
        assert_eq!((back.id(), back.variant), ("t3".to_owned(), None));
    }

    #[test]
    fn shard_specs_are_checked() {
        assert_eq!("1/3".parse::<Shard>(), Ok(Shard { index: 1, count: 3 }));
        assert!("3/3".parse::<Shard>().unwrap_err().contains("0..N"));
        assert!("0/0".parse::<Shard>().is_err());
        assert!("2".parse::<Shard>().unwrap_err().contains("K/N"));
    }
}

//! `harness pomdp solve` and `harness pomdp bench` as a user runs them: the last lines they
//! promise, deterministic fixed-effort runs, and clear errors for bad input.

use std::path::PathBuf;
use std::process::Output;

const TIGER: &str = "\
# Tiger (Kaelbling, Littman and Cassandra 1998)
discount: 0.95
values: reward
states: tiger-left tiger-right
actions: listen open-left open-right
observations: tiger-left tiger-right
start: uniform
T: listen
identity
T: open-left
uniform
T: open-right
uniform
O: listen
0.85 0.15
0.15 0.85
O: open-left
uniform
O: open-right
uniform
R: listen : * : * : * -1
R: open-left : tiger-left : * : * -100
R: open-left : tiger-right : * : * 10
R: open-right : tiger-left : * : * 10
R: open-right : tiger-right : * : * -100
";

mod common;

use common::{harness, scratch_path, stderr, stdout};

/// Writes `text` to a file of this test crate's own scratch directory.
fn scratch_file(name: &str, text: &str) -> PathBuf {
    let path = scratch_path("pomdp_cli", name);
    std::fs::write(&path, text).expect("scratch file");
    path
}

/// The `key=value` fields of the last line of `text`.
fn last_line_fields(text: &str) -> Vec<(String, String)> {
    let line = text.lines().last().unwrap_or_default();
    line.split_whitespace()
        .map(|kv| {
            let (k, v) = kv
                .split_once('=')
                .unwrap_or_else(|| panic!("not key=value: {kv} in {line}"));
            (k.to_owned(), v.to_owned())
        })
        .collect()
}

fn number(fields: &[(String, String)], key: &str) -> f64 {
    let (_, v) = fields
        .iter()
        .find(|(k, _)| k == key)
        .unwrap_or_else(|| panic!("no {key} in {fields:?}"));
    v.parse().unwrap_or_else(|e| panic!("{key}={v}: {e}"))
}

#[test]
fn solve_prints_tigers_value_and_writes_its_policy_graph() {
    let file = scratch_file("tiger.pomdp", TIGER);
    let dot = file.with_extension("dot");
    let out = harness(&[
        "pomdp",
        "solve",
        file.to_str().unwrap(),
        "--precision",
        "1e-3",
        "--policy-graph",
        dot.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    let fields = last_line_fields(&text);
    let keys: Vec<&str> = fields.iter().map(|(k, _)| k.as_str()).collect();
    assert_eq!(keys, ["value", "lower", "upper"], "{text}");
    let (value, lower, upper) = (
        number(&fields, "value"),
        number(&fields, "lower"),
        number(&fields, "upper"),
    );
    assert_eq!(value, lower);
    assert!(upper - lower <= 1e-3 + 1e-12, "{text}");
    assert!((value - 19.3713).abs() < 1e-3, "{text}");
    let graph = std::fs::read_to_string(&dot).expect("the policy graph was written");
    assert!(graph.starts_with("digraph"), "{graph}");
    assert!(
        graph.contains("listen") && graph.contains("open-left"),
        "{graph}"
    );
}

#[test]
fn solve_reports_its_progress_every_so_many_trials() {
    let file = scratch_file("tiger3.pomdp", TIGER);
    let out = harness(&["pomdp", "solve", file.to_str().unwrap(), "--progress", "10"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    let trials = last_line_fields(
        text.lines()
            .find(|l| l.starts_with("trials="))
            .expect("a summary line"),
    );
    let lines: Vec<Vec<(String, String)>> = text
        .lines()
        .filter_map(|l| l.strip_prefix("progress "))
        .map(last_line_fields)
        .collect();
    assert_eq!(
        lines.len(),
        number(&trials, "trials") as usize / 10,
        "{text}"
    );
    let mut previous = (f64::NEG_INFINITY, f64::INFINITY);
    for (k, fields) in lines.iter().enumerate() {
        assert_eq!(number(fields, "trials") as usize, 10 * (k + 1), "{text}");
        let (lower, upper) = (number(fields, "lower"), number(fields, "upper"));
        assert!(lower <= upper, "{text}");
        assert!(lower >= previous.0 && upper <= previous.1, "{text}");
        previous = (lower, upper);
    }
    let out = harness(&["pomdp", "solve", file.to_str().unwrap(), "--progress", "0"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("--progress"), "{}", stderr(&out));
}

#[test]
fn solve_names_the_line_of_a_malformed_file() {
    let file = scratch_file("broken.pomdp", &TIGER.replace("0.85 0.15", "0.85 zero"));
    let out = harness(&["pomdp", "solve", file.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = stderr(&out);
    assert!(err.contains("broken.pomdp"), "{err}");
    assert!(err.contains("line 15"), "{err}");
}

#[test]
fn solve_rejects_a_missing_file_and_a_bad_precision() {
    let out = harness(&["pomdp", "solve", "/no/such/file.pomdp"]);
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("/no/such/file.pomdp"),
        "{}",
        stderr(&out)
    );
    let file = scratch_file("tiger2.pomdp", TIGER);
    let out = harness(&["pomdp", "solve", file.to_str().unwrap(), "--precision=-1"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("--precision"), "{}", stderr(&out));
}

fn bench(seed: &str, extra: &[&str]) -> Output {
    let mut args = vec!["pomdp", "bench", "tiger", "--episodes", "3", "--seed", seed];
    args.extend_from_slice(extra);
    harness(&args)
}

#[test]
fn bench_with_fixed_simulations_is_deterministic_and_prints_its_summary() {
    let a = bench("5", &["--simulations", "20", "--max-steps", "20"]);
    assert!(a.status.success(), "{}", stderr(&a));
    let fields = last_line_fields(&stdout(&a));
    let keys: Vec<&str> = fields.iter().map(|(k, _)| k.as_str()).collect();
    assert_eq!(keys, ["mean_discounted_reward", "stderr", "episodes"]);
    assert_eq!(number(&fields, "episodes"), 3.0);
    assert!(number(&fields, "stderr") >= 0.0);
    let b = bench("5", &["--simulations", "20", "--max-steps", "20"]);
    assert_eq!(stdout(&a), stdout(&b));
    let c = bench("6", &["--simulations", "20", "--max-steps", "20"]);
    assert!(c.status.success(), "{}", stderr(&c));
    assert_ne!(stdout(&a), stdout(&c));
}

#[test]
fn bench_with_a_cpu_time_budget_runs() {
    let out = bench(
        "5",
        &["--time-per-step", "0.002", "--cpu-time", "--max-steps", "5"],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("ThreadTime(2ms)"), "{text}");
    assert_eq!(number(&last_line_fields(&text), "episodes"), 3.0);
}

#[test]
fn bench_runs_each_problem_with_its_own_settings_unless_told() {
    let run = |problem: &str, extra: &[&str]| {
        let mut args = vec!["pomdp", "bench", problem, "--episodes", "1", "--seed", "1"];
        args.extend_from_slice(&["--simulations", "1", "--max-steps", "1"]);
        args.extend_from_slice(extra);
        let out = harness(&args);
        assert!(out.status.success(), "{}", stderr(&out));
        stdout(&out).lines().next().unwrap_or_default().to_string()
    };
    let tag = run("tag", &[]);
    assert!(
        tag.contains("rollout_depth=full") && tag.contains("lambda=0.01"),
        "{tag}"
    );
    let laser = run("lasertag", &[]);
    assert!(
        laser.contains("rollout_depth=20") && laser.contains("lambda=0.3"),
        "{laser}"
    );
    let told = run("lasertag", &["--lambda", "0", "--rollout-depth", "5"]);
    assert!(
        told.contains("rollout_depth=5") && told.contains("lambda=0"),
        "{told}"
    );
}

#[test]
fn bench_rejects_bad_budgets() {
    let out = bench("5", &["--time-per-step", "0"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("--time-per-step"), "{}", stderr(&out));
    let out = bench("5", &["--simulations", "0"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("--simulations"), "{}", stderr(&out));
    let out = bench("5", &["--simulations", "5", "--lambda=-1"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("--lambda"), "{}", stderr(&out));
    let out = bench("5", &["--simulations", "5", "--cpu-time"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("--cpu-time"), "{}", stderr(&out));
    let out = bench("5", &[]);
    assert!(!out.status.success(), "a budget is required");
    let out = harness(&["pomdp", "bench", "chess", "--episodes", "1", "--seed", "1"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("chess"), "{}", stderr(&out));
}

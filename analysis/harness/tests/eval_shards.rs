//! `harness eval --shard K/N --records FILE` and `harness eval merge`: the shards of a sweep
//! merge into the same table and JSON as one run of it, and a merge that would count an
//! episode twice or leave one out is refused, naming the episode.

mod common;

use common::{harness, scratch_path, stderr, stdout};

/// The JSON rows on the last line of a run.
fn rows(out: &std::process::Output) -> serde_json::Value {
    let text = stdout(out);
    let last = text.lines().last().expect("some output");
    serde_json::from_str(last).expect("the last line is JSON")
}

/// The table lines (everything after the first summary line).
fn table(out: &std::process::Output) -> Vec<String> {
    let text = stdout(out);
    text.lines().skip(1).map(str::to_string).collect()
}

fn shard(k: usize, n: usize) -> (std::process::Output, std::path::PathBuf) {
    let path = scratch_path("eval_shards", &format!("shard-{k}-of-{n}.jsonl"));
    let out = harness(&[
        "eval",
        "--task",
        "t1",
        "--seeds",
        "3..5",
        "--shard",
        &format!("{k}/{n}"),
        "--records",
        path.to_str().unwrap(),
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    (out, path)
}

#[test]
fn merged_shards_give_the_table_and_json_of_one_run() {
    let whole = harness(&["eval", "--task", "t1", "--seeds", "3..5", "--json"]);
    assert!(whole.status.success(), "{}", stderr(&whole));
    let (first, a) = shard(0, 4);
    let (_, b) = shard(1, 4);
    let (_, c) = shard(2, 4);
    let (_, d) = shard(3, 4);
    // Six episodes over four shards: shard 0 holds episodes 0 and 4 of the plan.
    assert!(
        stdout(&first).starts_with("2 episodes"),
        "{}",
        stdout(&first)
    );
    let files = [&a, &b, &c, &d].map(|p| p.to_str().unwrap().to_string());
    let mut args = vec!["eval", "merge", "--json"];
    args.extend(files.iter().map(String::as_str));
    let merged = harness(&args);
    assert!(merged.status.success(), "{}", stderr(&merged));
    assert_eq!(rows(&merged), rows(&whole));
    assert_eq!(table(&merged), table(&whole));
    assert!(stdout(&merged).starts_with("6 episodes (seeds 3..5) from 4 file(s)"));

    let twice = harness(&["eval", "merge", files[0].as_str(), files[0].as_str()]);
    assert!(!twice.status.success());
    assert!(
        stderr(&twice).contains("--task t1 --approach topic-service --seed 3 is in both"),
        "{}",
        stderr(&twice)
    );
    let short = harness(&["eval", "merge", files[0].as_str(), files[1].as_str()]);
    assert!(!short.status.success());
    let message = stderr(&short);
    assert!(
        message.contains("2 episode(s) of the sweep are in no file")
            && message.contains("--task t1 --approach classical-bt --seed 3"),
        "{message}"
    );
}

#[test]
fn a_records_file_of_another_sweep_is_refused() {
    let mine = scratch_path("eval_shards", "other-sweep-a.jsonl");
    let other = scratch_path("eval_shards", "other-sweep-b.jsonl");
    for (path, seeds) in [(&mine, "0..1"), (&other, "1..2")] {
        let out = harness(&[
            "eval",
            "--task",
            "t1",
            "--approach",
            "structural-bt",
            "--seeds",
            seeds,
            "--records",
            path.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{}", stderr(&out));
    }
    let out = harness(&[
        "eval",
        "merge",
        mine.to_str().unwrap(),
        other.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("another sweep"), "{}", stderr(&out));
    let bad = harness(&["eval", "--task", "t1", "--seeds", "0..1", "--shard", "2/2"]);
    assert!(!bad.status.success());
    assert!(stderr(&bad).contains("0..N"), "{}", stderr(&bad));
}

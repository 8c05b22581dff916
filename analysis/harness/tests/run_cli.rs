//! `harness run` and `harness eval` as a user runs them: the last JSON line, the files
//! written, and clear errors (naming the bad value, non-zero exit, no file left) for bad
//! input.

mod common;

use common::{harness, scratch_path, stderr, stdout};

/// `harness run --task t1 --approach APPROACH --seed SEED` with `extra` arguments.
fn run_t1(approach: &str, seed: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "run",
        "--task",
        "t1",
        "--approach",
        approach,
        "--seed",
        seed,
    ];
    args.extend_from_slice(extra);
    harness(&args)
}

fn last_json(out: &std::process::Output) -> serde_json::Value {
    let text = stdout(out);
    let last = text.lines().last().expect("some output");
    serde_json::from_str(last).unwrap_or_else(|e| panic!("{e}: {last}"))
}

#[test]
fn run_prints_the_result_and_writes_the_recording_and_plot() {
    let record = scratch_path("run_cli", "episode.mcap");
    let plot = scratch_path("run_cli", "episode.png");
    let out = run_t1(
        "classical-bt",
        "4",
        &[
            "--record",
            record.to_str().unwrap(),
            "--plot",
            plot.to_str().unwrap(),
        ],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let json = last_json(&out);
    assert_eq!(json["task"], "t1");
    assert_eq!(json["approach"], "classical-bt");
    assert_eq!(json["seed"], 4);
    assert_eq!(json["success"], true, "{json}");
    assert!(json["reason"].is_null());
    assert_eq!(json["collisions"], 0);
    assert!(json["sim_time"].as_f64().unwrap() > 10.0);
    assert_eq!(json["metrics"]["visit_order"].as_array().unwrap().len(), 5);
    let mcap = std::fs::read(&record).unwrap();
    assert!(mcap.starts_with(b"\x89MCAP0\r\n"));
    let text = String::from_utf8_lossy(&mcap);
    assert!(text.contains("/events/bt") && text.contains("/events/problem"));
    assert!(std::fs::metadata(&plot).unwrap().len() > 10_000);
    let leftovers: Vec<_> = std::fs::read_dir(record.parent().unwrap())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with(".partial-"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn bad_input_is_an_error_naming_the_value() {
    let cases: [(&[&str], &str); 8] = [
        (
            &[
                "run",
                "--task",
                "t9",
                "--approach",
                "classical-bt",
                "--seed",
                "1",
            ],
            "t9",
        ),
        (
            &["run", "--task", "t1", "--approach", "ros", "--seed", "1"],
            "ros",
        ),
        (
            &[
                "run",
                "--task",
                "t1",
                "--approach",
                "structural-bt",
                "--seed",
                "1",
                "--transport",
                "dds",
            ],
            "topic-service approach only",
        ),
        (&["eval", "--task", "t1", "--seeds", "7..3"], "7..3"),
        (
            &[
                "run",
                "--task",
                "t1",
                "--approach",
                "classical-bt",
                "--seed",
                "1",
                "--policy-graph",
                "plan.dot",
            ],
            "--policy-graph is for task t3",
        ),
        (
            &[
                "run",
                "--task",
                "t4",
                "--variant",
                "online",
                "--approach",
                "classical-bt",
                "--seed",
                "1",
            ],
            "task t4 has no variant \"online\" (expected one of: \"greedy\")",
        ),
        (
            &[
                "eval",
                "--task",
                "t1",
                "--variant",
                "greedy",
                "--seeds",
                "0..1",
            ],
            "task t1 has no variant \"greedy\" (it has none)",
        ),
        (
            &["eval", "--variant", "online", "--seeds", "0..1"],
            "--task",
        ),
    ];
    for (args, needle) in cases {
        let out = harness(args);
        assert!(!out.status.success(), "{args:?}");
        assert!(stderr(&out).contains(needle), "{args:?}: {}", stderr(&out));
    }
}

#[test]
fn run_t3_prints_the_models_value_and_writes_the_policy_graph() {
    let dot = scratch_path("run_cli_t3", "policy.dot");
    let out = harness(&[
        "run",
        "--task",
        "t3",
        "--approach",
        "structural-bt",
        "--seed",
        "1",
        "--policy-graph",
        dot.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let json = last_json(&out);
    assert_eq!(json["success"], true, "{json}");
    assert_eq!(json["metrics"]["declared_area"], "explore_b");
    let value = json["metrics"]["model_value"].as_f64().unwrap();
    assert!((value - 78.139).abs() < 1e-3, "{json}");
    let graph = std::fs::read_to_string(&dot).unwrap();
    assert!(
        graph.starts_with("digraph") && graph.contains("declare_explore_b"),
        "{graph}"
    );
}

#[test]
fn an_unwritable_output_fails_before_the_run_and_leaves_no_file() {
    let out = run_t1(
        "structural-bt",
        "1",
        &["--record", "/no/such/dir/episode.mcap"],
    );
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("/no/such/dir/episode.mcap"),
        "{}",
        stderr(&out)
    );
    let plot = scratch_path("run_cli", "episode.jpg");
    let out = run_t1("structural-bt", "1", &["--plot", plot.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains(".png or .svg"), "{}", stderr(&out));
    assert!(!plot.exists());
}

#[test]
fn eval_tabulates_a_sweep_and_ends_with_json() {
    let out = harness(&[
        "eval",
        "--task",
        "t1",
        "--approach",
        "structural-bt",
        "--seeds",
        "5..7",
        "--jobs",
        "2",
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let rows = last_json(&out);
    let row = &rows.as_array().unwrap()[0];
    assert_eq!(row["task"], "t1");
    assert_eq!(row["approach"], "structural-bt");
    assert_eq!(row["episodes"], 2);
    assert_eq!(row["successes"], 2);
    assert_eq!(row["failed_seeds"].as_array().unwrap().len(), 0);
    assert!(row["ci_low"].as_f64().unwrap() < 1.0 && row["ci_high"].as_f64().unwrap() > 0.99);
    assert!(stdout(&out).contains("structural-bt"));
}

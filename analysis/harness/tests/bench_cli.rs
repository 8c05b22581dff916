//! `harness bench sweep` as a user runs it: one line per task and variant with its
//! episodes and their rate per CPU-second, a total line, and a clear error for an empty
//! seed range.

mod common;

use common::{harness, stderr, stdout};

/// The value of `key=` in `line`.
fn field<'a>(line: &'a str, key: &str) -> &'a str {
    line.split_whitespace()
        .find_map(|w| w.strip_prefix(key)?.strip_prefix('='))
        .unwrap_or_else(|| panic!("no {key}= in {line:?}"))
}

#[test]
fn prints_each_tasks_and_variants_rate_and_the_total() {
    let out = harness(&[
        "bench",
        "sweep",
        "--seeds",
        "0..1",
        "--jobs",
        "1",
        "--no-report",
    ]);
    let text = stdout(&out);
    assert!(out.status.success(), "{}\n{text}", stderr(&out));
    let lines: Vec<&str> = text.lines().collect();
    let tasks = ["t1", "t2", "t3", "t4", "t5", "t3-online", "t4-greedy"];
    assert_eq!(lines.len(), tasks.len() + 1, "{text}");
    for (line, task) in lines.iter().zip(tasks) {
        assert_eq!(field(line, "task"), task, "{line}");
        assert_eq!(field(line, "episodes"), "3", "three approaches: {line}");
        let rate: f64 = field(line, "episodes_per_cpu_second").parse().unwrap();
        let cpu: f64 = field(line, "cpu_seconds").parse().unwrap();
        // `cpu_seconds` is printed to 0.01 s, so the product is off by up to half of
        // that times the rate (a fast task's 0.1 s shows as 2.9 episodes).
        let printed = 0.005 * rate + 0.01;
        assert!(
            rate > 0.0 && cpu > 0.0 && (rate * cpu - 3.0).abs() <= printed,
            "{line}"
        );
    }
    assert!(lines[7].starts_with("all episodes=21 "), "{text}");
}

#[test]
fn an_empty_seed_range_is_refused() {
    let out = harness(&["bench", "sweep", "--seeds", "3..3", "--no-report"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("3..3"), "{}", stderr(&out));
}

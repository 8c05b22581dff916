//! The harness under interruption, concurrency and bad input, as a hostile but realistic
//! user would try it: every bad argument or input file fails before any episode runs,
//! with a message naming it, and no command panics, hangs or leaves a half-written file;
//! a report killed while it writes leaves its folder byte for byte as it was; records
//! edited by hand, of another shard or of another build are refused.

mod common;

use std::collections::BTreeMap;
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{harness, measured_copy, scratch_path, stderr};

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn config() -> String {
    workspace().join("reuse.toml").to_str().unwrap().to_string()
}

/// `harness report --config <workspace> --seeds 0..1` followed by `extra`.
fn report_refused(extra: &[&str]) -> String {
    let config = config();
    let mut args = vec!["report", "--config", &config, "--seeds", "0..1"];
    args.extend(extra);
    refused(&args)
}

/// Starts `harness report --out OUT --from-records RECORDS` in the background.
fn spawn_report(out: &Path, records: &Path) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(["report", "--config", &config(), "--out"])
        .arg(out)
        .arg("--from-records")
        .arg(records)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap()
}

/// Runs the harness, expects it to fail without a panic and returns its message.
fn refused(args: &[&str]) -> String {
    let out = harness(args);
    let message = stderr(&out);
    assert!(!out.status.success(), "{args:?} succeeded:\n{message}");
    assert!(
        !message.contains("panicked"),
        "{args:?} panicked:\n{message}"
    );
    assert!(
        !message.contains("sweep:"),
        "{args:?} ran the sweep first:\n{message}"
    );
    message
}

fn assert_says(message: &str, needle: &str) {
    assert!(message.contains(needle), "{needle:?} not in:\n{message}");
}

/// Every file under `dir` with its bytes.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let bytes = std::fs::read(&path).unwrap();
                out.insert(path.strip_prefix(dir).unwrap().to_path_buf(), bytes);
            }
        }
    }
    out
}

/// A fresh folder in the test's scratch space.
fn scratch_dir(name: &str) -> PathBuf {
    let dir = scratch_path("robustness", name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn bad_report_arguments_fail_before_the_sweep() {
    let message = report_refused(&[]);
    assert_says(&message, "would replace the committed report");
    assert_says(&message, "pass --out DIR");

    let file = scratch_path("robustness", "a-file");
    std::fs::write(&file, "").unwrap();
    let message = report_refused(&["--out", file.to_str().unwrap()]);
    assert_says(&message, "is not a folder");

    let out = scratch_dir("corrupt-baseline");
    std::fs::write(out.join("baseline.json"), "{ not json").unwrap();
    std::fs::write(out.join("REPORT.md"), "the old report").unwrap();
    let before = snapshot(&out);
    let message = report_refused(&["--out", out.to_str().unwrap()]);
    assert_says(&message, "baseline.json");
    assert_eq!(
        snapshot(&out),
        before,
        "a refused report touched its folder"
    );

    let records = scratch_dir("records-folder");
    let message = report_refused(&[
        "--out",
        scratch_dir("records-out").to_str().unwrap(),
        "--records",
        records.to_str().unwrap(),
    ]);
    assert_says(&message, "is a folder, not a file");

    let missing = workspace().join("no-such-config.toml");
    let message = refused(&["report", "--config", missing.to_str().unwrap()]);
    assert_says(&message, "no-such-config.toml not found");
}

#[test]
fn bad_sweep_and_run_arguments_are_refused_with_their_reason() {
    let message = refused(&["eval", "--seeds", "0..18446744073709551615"]);
    assert_says(&message, "a sweep holds at most 100000");
    let message = refused(&[
        "eval",
        "--task",
        "t1",
        "--seeds",
        "0..1",
        "--records",
        "/nonexistent/r.jsonl",
    ]);
    assert_says(&message, "the folder /nonexistent does not exist");
    let message = refused(&["eval", "--task", "t1", "--seeds", "0..1", "--jobs", "0"]);
    assert_says(&message, "--jobs must be at least 1");

    let dir = scratch_dir("run-outputs");
    let same = dir.join("x.png");
    let same = same.to_str().unwrap();
    let run = |outputs: &[&str]| {
        let mut args = vec![
            "run",
            "--task",
            "t1",
            "--approach",
            "classical-bt",
            "--seed",
            "0",
        ];
        args.extend(outputs);
        refused(&args)
    };
    let message = run(&["--record", same, "--plot", same]);
    assert_says(&message, "--record and --plot name the same file");
    let message = run(&["--record", dir.to_str().unwrap()]);
    assert_says(&message, "is a folder, not a file");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
}

#[test]
fn simulator_and_planner_limits_are_checked() {
    let out = scratch_path("robustness", "rec.mcap");
    let out = out.to_str().unwrap();
    for seconds in ["inf", "nan", "-1", "0", "1e9"] {
        let message = refused(&[
            "sim",
            "record",
            "--world",
            "t1",
            &format!("--seconds={seconds}"),
            "--out",
            out,
        ]);
        assert_says(&message, "--seconds must be a positive number of seconds");
    }
    assert!(!Path::new(out).exists());

    let message = refused(&[
        "pomdp",
        "bench",
        "tiger",
        "--episodes",
        "1",
        "--time-per-step",
        "1e300",
        "--seed",
        "1",
    ]);
    assert_says(
        &message,
        "--time-per-step must be a positive number of seconds",
    );
    let tiger = workspace().join("tasks/planning/data/tiger.pomdp");
    let tiger = tiger.to_str().unwrap();
    for precision in ["inf", "0", "-1", "nan"] {
        let message = refused(&["pomdp", "solve", tiger, &format!("--precision={precision}")]);
        assert_says(&message, "--precision must be a positive finite number");
    }
    let undiscounted = scratch_path("robustness", "undiscounted.pomdp");
    let text = std::fs::read_to_string(tiger).unwrap();
    let text: String = text
        .lines()
        .map(|l| {
            if l.trim_start().starts_with("discount:") {
                "discount: 1.0".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(&undiscounted, text).unwrap();
    let message = refused(&["pomdp", "solve", undiscounted.to_str().unwrap()]);
    assert_says(&message, "needs a discount in [0, 1)");
}

#[test]
fn a_closed_pipe_ends_the_process_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(["sim", "params"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let message = stderr(&out);
    assert!(!message.contains("panicked"), "{message}");
    assert!(
        out.status.success() || out.status.signal() == Some(13),
        "{:?}: {message}",
        out.status
    );
}

/// Runs one t1 episode into a records file and returns its lines.
fn one_record(name: &str) -> (PathBuf, Vec<String>) {
    let path = scratch_path("robustness", name);
    let out = harness(&[
        "eval",
        "--task",
        "t1",
        "--approach",
        "classical-bt",
        "--seeds",
        "3..4",
        "--records",
        path.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = std::fs::read_to_string(&path).unwrap();
    (path, text.lines().map(str::to_string).collect())
}

/// Runs the sweep of seed 0 into the records file `name` and returns its path.
fn sweep_records(name: &str) -> PathBuf {
    let records = scratch_path("robustness", name);
    let sweep = harness(&[
        "eval",
        "--seeds",
        "0..1",
        "--records",
        records.to_str().unwrap(),
    ]);
    assert!(sweep.status.success(), "{}", stderr(&sweep));
    records
}

/// Writes `lines` to a new records file and returns `eval merge`'s message on it.
fn merge_refused(name: &str, lines: &[String]) -> String {
    let path = scratch_path("robustness", name);
    std::fs::write(&path, lines.join("\n") + "\n").unwrap();
    refused(&["eval", "merge", path.to_str().unwrap()])
}

fn edit(line: &str, change: impl FnOnce(&mut serde_json::Value)) -> String {
    let mut value: serde_json::Value = serde_json::from_str(line).unwrap();
    change(&mut value);
    serde_json::to_string(&value).unwrap()
}

#[test]
fn merge_refuses_edited_foreign_or_inconsistent_records() {
    let (path, lines) = one_record("one.jsonl");
    let header: serde_json::Value = serde_json::from_str(&lines[0]).unwrap();
    assert!(header["stamp"]["sources"].as_str().unwrap().len() == 64);
    let merged = harness(&["eval", "merge", path.to_str().unwrap()]);
    assert!(merged.status.success(), "{}", stderr(&merged));

    let edited = edit(&lines[1], |r| r["sim_time"] = serde_json::json!(1.0));
    let message = merge_refused("edited.jsonl", &[lines[0].clone(), edited]);
    assert_says(
        &message,
        "edited.jsonl:2: the record does not match its checksum",
    );

    let false_shard = edit(&lines[0], |h| {
        h["shard"] = serde_json::json!({"index": 1, "count": 2})
    });
    let message = merge_refused("false-shard.jsonl", &[false_shard, lines[1].clone()]);
    assert_says(&message, "is not an episode of the shard 1/2");

    let reversed = edit(&lines[0], |h| {
        h["plan"]["seeds"] = serde_json::json!({"start": 4, "end": 3})
    });
    let message = merge_refused("reversed.jsonl", &[reversed]);
    assert_says(&message, "the seed range 4..3 is empty");

    let no_approach = edit(&lines[0], |h| {
        h["plan"]["approaches"] = serde_json::json!([])
    });
    let message = merge_refused("no-approach.jsonl", &[no_approach]);
    assert_says(&message, "names no task or no approach");

    let other_build = edit(&lines[0], |h| {
        h["stamp"]["sources"] = serde_json::json!("0".repeat(64))
    });
    let shard = scratch_path("robustness", "other-build.jsonl");
    std::fs::write(&shard, format!("{other_build}\n")).unwrap();
    let message = refused(&[
        "eval",
        "merge",
        path.to_str().unwrap(),
        shard.to_str().unwrap(),
    ]);
    assert_says(&message, "was made by another build");
}

#[test]
fn a_report_killed_while_it_writes_leaves_its_folder_as_it_was() {
    let config = config();
    let records = sweep_records("sweep.jsonl");
    let root = scratch_dir("killed");
    let out = root.join("reports");
    std::fs::create_dir_all(out.join("data")).unwrap();
    std::fs::write(out.join("REPORT.md"), "the report before").unwrap();
    std::fs::write(out.join("data/sweep.json"), "{\"seeds\": \"before\"}").unwrap();
    std::fs::write(out.join("notes.txt"), "a user's own file").unwrap();
    let before = snapshot(&out);
    let mut child = spawn_report(&out, &records);
    // Kill it once the staging folder beside the report has its first data file.
    let staging = root.join(".reports.partial");
    let started = Instant::now();
    while !staging.join("data").is_dir() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the report ended before it was killed"
        );
        assert!(
            started.elapsed() < Duration::from_secs(300),
            "no write phase"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert_eq!(
        snapshot(&out),
        before,
        "the killed report changed its folder"
    );

    // While another report holds the folder's lock, a report is refused; once it is
    // released, a report completes (and clears the staging folder the killed one left).
    let holder = std::fs::File::open(&out).unwrap();
    holder.try_lock().unwrap();
    let message = refused(&[
        "report",
        "--config",
        &config,
        "--out",
        out.to_str().unwrap(),
        "--from-records",
        records.to_str().unwrap(),
    ]);
    assert_says(&message, "another report is writing");
    assert_eq!(
        snapshot(&out),
        before,
        "a refused report changed its folder"
    );
    drop(holder);
    assert!(spawn_report(&out, &records).wait().unwrap().success());
    let after = snapshot(&out);
    assert_eq!(
        after.get(Path::new("notes.txt")),
        before.get(Path::new("notes.txt"))
    );
    assert_ne!(
        after.get(Path::new("REPORT.md")),
        before.get(Path::new("REPORT.md"))
    );
    assert!(!staging.exists() && !root.join(".reports.old").exists());
}

#[test]
fn tree_files_that_do_not_build_with_their_runs_node_models_fail_reuse_and_check() {
    let root = measured_copy("robustness", "tree_models");
    // One fault per file: a task node's required input left out, an unknown node ID, a port
    // the node type does not have, and a SubTree that contains itself.
    let faults = [
        (
            "t1_navigation",
            r#"<PlanTour problem="{problem}" tour"#,
            "<PlanTour tour",
            "5:7: node type `PlanTour` needs port `problem`",
        ),
        (
            "t2_searching",
            r#"<Evade hazard="{hazard}"/>"#,
            r#"<Evadee hazard="{hazard}"/>"#,
            "6:9: unknown node type `Evadee`",
        ),
        (
            "t3_exploration",
            r#"<DriveTo area="explore_a" node="{node}"/>"#,
            r#"<DriveTo area="explore_a" node="{node}" speed="2"/>"#,
            "11:15: node type `DriveTo` has no port `speed`",
        ),
        (
            "t4_chasing",
            "<TargetCaught/>",
            r#"<SubTree ID="Caught"/>"#,
            "recursive SubTree",
        ),
    ];
    for (task, from, to, _) in faults {
        let file = root.join(format!("tasks/src/{task}/classical_bt.xml"));
        let text = std::fs::read_to_string(&file).unwrap();
        assert!(text.contains(from), "{task}: {from:?}");
        let mut text = text.replacen(from, to, 1);
        if task == "t4_chasing" {
            let recursive = r#"<BehaviorTree ID="Caught"><Sequence><SubTree ID="Caught"/></Sequence></BehaviorTree>"#;
            text = text.replace("</root>", &format!("{recursive}\n</root>"));
        }
        std::fs::write(&file, text).unwrap();
    }
    let config = root.join("reuse.toml");
    let config = config.to_str().unwrap();
    for command in ["reuse", "check"] {
        let message = refused(&[command, "--config", config]);
        assert_says(&message, "4 tree file problem(s)");
        for (task, _, _, says) in faults {
            let file = format!("tasks/src/{task}/classical_bt.xml:");
            let line = message.lines().find(|l| l.contains(&file));
            let line = line.unwrap_or_else(|| panic!("{command}: {file} not in:\n{message}"));
            assert_says(line, says);
        }
    }
}

#[test]
fn a_full_disk_is_an_error_not_a_panic() {
    // standard output that cannot take a byte
    for args in [["bt", "model"], ["sim", "params"]] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_harness"))
            .args(args)
            .stdout(full)
            .output()
            .unwrap();
        let message = stderr(&out);
        assert!(!out.status.success(), "{args:?} succeeded");
        assert!(!message.contains("panicked"), "{args:?}:\n{message}");
        assert_says(
            &message,
            "writing to standard output: No space left on device",
        );
    }
    // a report written to a file system that fills up (a small tmpfs, mounted in a private
    // mount namespace) fails, and leaves no file behind (only the report's folder, which
    // its lock needs)
    let records = sweep_records("full_disk.jsonl");
    let root = scratch_dir("full_disk");
    let script = format!(
        "mount -t tmpfs -o size=256k none {root} || exit 99; \
         {bin} report --config {config} --out {root}/reports --from-records {records}; \
         echo rc=$?; ls -A {root}; find {root} -type f",
        root = root.display(),
        bin = env!("CARGO_BIN_EXE_harness"),
        config = config(),
        records = records.display(),
    );
    let out = Command::new("unshare")
        .args(["-rm", "sh", "-c", &script])
        .output()
        .unwrap();
    let (listing, message) = (common::stdout(&out), stderr(&out));
    assert!(out.status.success(), "{listing}\n{message}");
    assert!(!message.contains("panicked"), "{message}");
    assert_says(&message, "No space left on device");
    assert_says(&listing, "rc=1");
    let left: Vec<&str> = listing.lines().filter(|l| !l.starts_with("rc=")).collect();
    assert_eq!(left, ["reports"], "left behind:\n{listing}");
}

//! `harness report` and `harness check` as CI and a user run them: the committed reuse
//! figures match `reports/baseline.json` (the regression guard), a shifted figure fails the
//! check naming it, and two regenerations write identical data files, charts and text, as
//! do a report made from the records a sweep kept and one made by `scripts/slurm-sweep.sh`
//! from the records of three shards (with a stand-in for Slurm's `sbatch`).

mod common;

use std::path::{Path, PathBuf};

use common::{harness, measured_copy, scratch_path, stderr, stdout};

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn config() -> String {
    workspace().join("reuse.toml").to_str().unwrap().to_string()
}

#[test]
fn the_reuse_figures_match_the_committed_baseline() {
    let out = harness(&["check", "--config", &config()]);
    assert!(
        out.status.success(),
        "the reuse figures moved from reports/baseline.json; if intended, run \
         `cargo run --release -- report --update-baseline`:\n{}",
        stderr(&out)
    );
    assert!(
        stdout(&out).contains("reuse figures match"),
        "{}",
        stdout(&out)
    );
}

#[test]
fn check_names_every_figure_that_moved() {
    let text = std::fs::read_to_string(workspace().join("reports/baseline.json")).unwrap();
    let mut baseline: serde_json::Value = serde_json::from_str(&text).unwrap();
    let tasks = baseline["tasks"].as_object_mut().unwrap();
    let (task, figures) = tasks.iter_mut().next().expect("a task in the baseline");
    let task = task.clone();
    let implementations = figures["implementations"].as_object_mut().unwrap();
    let (approach, implementation) = implementations.iter_mut().next().unwrap();
    let approach = approach.clone();
    let ratio = implementation["ratios"]["component"].as_f64().unwrap();
    implementation["ratios"]["component"] = serde_json::json!(ratio + 0.01);
    let frequencies = implementation["frequencies"].as_object_mut().unwrap();
    let (component, frequency) = frequencies.iter_mut().next().unwrap();
    let component = component.clone();
    *frequency = serde_json::json!(frequency.as_u64().unwrap() + 1);
    let order = figures["orderings"]["headline"].as_array_mut().unwrap();
    order.reverse();
    tasks.insert("t9".to_string(), tasks[&task].clone());
    let path = scratch_path("report_cli", "baseline.json");
    std::fs::write(&path, serde_json::to_string(&baseline).unwrap()).unwrap();

    let out = harness(&[
        "check",
        "--config",
        &config(),
        "--baseline",
        path.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    let message = stderr(&out);
    for needle in [
        format!(
            "{task} {approach} ratio component: {:.4} -> {ratio:.4}",
            ratio + 0.01
        ),
        format!("{task} {approach} frequency of {component}"),
        format!("{task} ordering under headline"),
        "task t9: in the baseline, not measured now".to_string(),
    ] {
        assert!(message.contains(&needle), "{needle:?} not in:\n{message}");
    }
    assert!(message.starts_with("4 change(s)"), "{message}");
}

/// A stand-in for Slurm's `sbatch`: runs each job at once (an array's tasks in turn, with
/// `SLURM_ARRAY_TASK_ID` set), its output on standard error, and prints a job id.
const FAKE_SBATCH: &str = r#"#!/usr/bin/env bash
set -euo pipefail
array=""
wrap=""
for arg in "$@"; do
    case "$arg" in
        --array=*) array=${arg#--array=} ;;
        --wrap=*) wrap=${arg#--wrap=} ;;
    esac
done
if [ -n "$array" ]; then
    for i in $(seq "${array%-*}" "${array#*-}"); do
        SLURM_ARRAY_TASK_ID=$i bash -c "$wrap" >&2
    done
else
    bash -c "$wrap" >&2
fi
echo 4242
"#;

/// Runs `scripts/slurm-sweep.sh` over seeds 0..2 in three shards with the stand-in `sbatch`
/// and returns the folder of the report it makes.
fn slurm_report() -> PathBuf {
    let bin = scratch_path("report_cli", "fake-slurm-bin");
    let _ = std::fs::remove_dir_all(&bin);
    std::fs::create_dir_all(&bin).unwrap();
    let sbatch = bin.join("sbatch");
    std::fs::write(&sbatch, FAKE_SBATCH).unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&sbatch, std::fs::Permissions::from_mode(0o755)).unwrap();
    let out = scratch_path("report_cli", "slurm");
    let _ = std::fs::remove_dir_all(&out);
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let run = std::process::Command::new("bash")
        .arg("scripts/slurm-sweep.sh")
        .args(["0..2", "3"])
        .arg(&out)
        .current_dir(workspace())
        .env("PATH", path)
        .env("HARNESS", env!("CARGO_BIN_EXE_harness"))
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", stderr(&run));
    assert!(stdout(&run).contains("submitted shards as job 4242"));
    out.join("report")
}

#[test]
fn seven_added_glue_lines_fail_the_check_naming_each_implementations_g() {
    // a copy of the measured sources, the configuration and the baseline
    let root = measured_copy("report_cli", "seven_lines");
    let config = analysis::reuse::Config::load(&root.join("reuse.toml")).unwrap();
    let baseline_path = workspace().join("reports/baseline.json");
    // seven lines of glue at the end of every implementation's first file
    let glue = "\nfn added_glue() -> u32 {\n    let a = 1;\n    let b = 2;\n    let c = a + b;\n    \
                let d = c * 2;\n    d + 1\n}\n";
    for implementation in config.tasks.iter().flat_map(|t| &t.implementations) {
        let file = root.join(&implementation.files[0]);
        let mut text = std::fs::read_to_string(&file).unwrap();
        text.push_str(glue);
        std::fs::write(&file, text).unwrap();
    }
    let out = harness(&[
        "check",
        "--config",
        root.join("reuse.toml").to_str().unwrap(),
    ]);
    assert!(!out.status.success(), "{}", stdout(&out));
    let message = stderr(&out);
    let baseline: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&baseline_path).unwrap()).unwrap();
    let mut named = 0;
    for (task, figures) in baseline["tasks"].as_object().unwrap() {
        for (approach, implementation) in figures["implementations"].as_object().unwrap() {
            let g = implementation["counts"]["G lines"].as_u64().unwrap();
            let needle = format!("{task} {approach} G lines: {g} -> {}", g + 7);
            assert!(message.contains(&needle), "{needle:?} not in:\n{message}");
            named += 1;
        }
    }
    // the baseline holds the figures of every task and variant of a task
    let implementations: usize = config.tasks.iter().map(|t| t.implementations.len()).sum();
    assert_eq!(named, implementations, "{message}");
}

#[test]
fn regenerations_from_a_sweep_its_records_and_its_shards_are_identical() {
    let records = scratch_path("report_cli", "records.jsonl");
    let records = records.to_str().unwrap();
    let config = config();
    let dirs = ["first", "second", "from-records", "slurm"].map(|name| {
        if name == "slurm" {
            return slurm_report();
        }
        let dir = scratch_path("report_cli", name);
        let _ = std::fs::remove_dir_all(&dir);
        let mut args = vec![
            "report",
            "--config",
            &config,
            "--out",
            dir.to_str().unwrap(),
        ];
        match name {
            "first" => args.extend(["--seeds", "0..2", "--jobs", "1", "--records", records]),
            "second" => args.extend(["--seeds", "0..2", "--jobs", "2"]),
            _ => args.extend(["--from-records", records]),
        }
        let out = harness(&args);
        assert!(out.status.success(), "{}", stderr(&out));
        assert!(
            !dir.join("baseline.json").exists(),
            "a plain report wrote a baseline"
        );
        dir
    });
    let names = |dir: &Path| {
        let mut names: Vec<String> = ["data", "figures"]
            .iter()
            .flat_map(|sub| {
                std::fs::read_dir(dir.join(sub))
                    .unwrap()
                    .map(move |e| format!("{sub}/{}", e.unwrap().file_name().to_string_lossy()))
            })
            .collect();
        names.push("REPORT.md".to_string());
        names.sort();
        names
    };
    let files = names(&dirs[0]);
    assert_eq!(files, names(&dirs[1]));
    assert_eq!(files, names(&dirs[2]));
    assert_eq!(files, names(&dirs[3]));
    for needed in [
        "data/success.csv",
        "figures/reuse_ratio_table1.png",
        "figures/trajectories_t1.svg",
    ] {
        assert!(
            files.contains(&needed.to_string()),
            "{needed} not in {files:?}"
        );
    }
    for name in &files {
        let a = std::fs::read(dirs[0].join(name)).unwrap();
        for other in &dirs[1..] {
            let b = std::fs::read(other.join(name)).unwrap();
            assert!(a == b, "{name} differs between {dirs:?}");
        }
    }
    let report = std::fs::read_to_string(dirs[0].join("REPORT.md")).unwrap();
    assert!(report.contains("## Table 1"), "{report}");
    assert!(report.contains("seeds 0..2"), "{report}");
    assert!(
        report.contains("](figures/reuse_ratio_table1.png)"),
        "{report}"
    );
}

#[test]
fn a_changed_change_cost_fails_the_check_naming_change_approach_and_figure() {
    // a copy of the measured sources with one change configured: task 1 to task 2
    let root = measured_copy("report_cli", "change_cost");
    let config = root.join("reuse.toml");
    let mut text = std::fs::read_to_string(&config).unwrap();
    text.push_str("\n[[change]]\nfrom = \"t1\"\nto = \"t2\"\ndescription = \"a test change\"\n");
    std::fs::write(&config, text).unwrap();
    let config = config.to_str().unwrap();
    // without the change in the baseline, the check names it
    let out = harness(&["check", "--config", config]);
    assert!(!out.status.success());
    let message = stderr(&out);
    assert!(
        message.contains("change t1 -> t2: measured now, not in the baseline"),
        "{message}"
    );
    // the baseline with the change's costs as measured, one of them 7 lines short
    let out = harness(&["reuse", "--config", config, "--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let report: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let change = report["changes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["description"] == "a test change")
        .expect("the test change is measured");
    let mut implementations = serde_json::Map::new();
    for cost in change["implementations"].as_array().unwrap() {
        let n = |v: &serde_json::Value| v.as_u64().unwrap();
        let needed = |category: &str| -> u64 {
            cost["needed"][category]
                .as_array()
                .unwrap()
                .iter()
                .map(|i| n(&i["lines"]))
                .sum()
        };
        let counts = serde_json::json!({
            "lines added": n(&cost["lines"]["added"]),
            "lines deleted": n(&cost["lines"]["deleted"]),
            "tokens added": n(&cost["tokens"]["added"]),
            "tokens deleted": n(&cost["tokens"]["deleted"]),
            "files touched": n(&cost["files_touched"]),
            "XML elements added": n(&cost["xml_elements"]["added"]),
            "XML elements deleted": n(&cost["xml_elements"]["deleted"]),
            "F lines needed": needed("framework"),
            "T lines needed": needed("skills"),
            "L lines needed": needed("solvers"),
            "D lines needed": needed("domain"),
        });
        implementations.insert(
            cost["approach"].as_str().unwrap().to_string(),
            serde_json::json!({ "counts": counts }),
        );
    }
    let first = change["implementations"][0].clone();
    let approach = first["approach"].as_str().unwrap().to_string();
    let added = first["lines"]["added"].as_u64().unwrap();
    implementations[&approach]["counts"]["lines added"] = serde_json::json!(added - 7);
    let baseline_path = root.join("reports/baseline.json");
    let mut baseline: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&baseline_path).unwrap()).unwrap();
    baseline["changes"]["t1 -> t2"] = serde_json::json!({ "implementations": implementations });
    std::fs::write(&baseline_path, serde_json::to_string(&baseline).unwrap()).unwrap();
    let out = harness(&["check", "--config", config]);
    assert!(!out.status.success(), "{}", stdout(&out));
    let message = stderr(&out);
    let needle = format!(
        "change t1 -> t2 {approach} lines added: {} -> {added}",
        added - 7
    );
    assert!(message.contains(&needle), "{needle:?} not in:\n{message}");
    assert!(message.starts_with("1 change(s)"), "{message}");
}

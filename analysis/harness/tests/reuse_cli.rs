//! `harness reuse` as a user runs it: the JSON document on the analyzer's fixture workspaces
//! (`analysis/tests/fixtures`), a bad configuration reported with its position, and a missing
//! rustfmt noted rather than failing the run.

use std::path::{Path, PathBuf};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fixtures")
        .join(name)
}

#[test]
fn json_output_of_the_cli_has_a_schema_version() {
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(["reuse", "--json", "--config"])
        .arg(fixture("basic").join("reuse.toml"))
        .output()
        .unwrap();
    assert!(output.status.success());
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(json["schema_version"], 2);
    let bt = &json["tasks"][0]["implementations"][0];
    assert_eq!(bt["approach"], "bt");
    assert_eq!(bt["lines"]["F"], 79);
    assert_eq!(bt["lines"]["G"], 32);
    assert_eq!(bt["components"][0]["frequency"], 4);
    assert_eq!(json["diagnostics"].as_array().unwrap().len(), 17);
}

#[test]
fn cli_reports_a_bad_config_with_its_position() {
    let dir = std::env::temp_dir().join(format!("reuse-bad-config-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let config = dir.join("reuse.toml");
    std::fs::write(&config, "[crates]\nfw = 3\n").unwrap();
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(["reuse", "--config"])
        .arg(&config)
        .output()
        .unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("reuse.toml:2:6"), "{stderr}");
}

#[test]
fn a_missing_rustfmt_is_a_note_not_a_failure() {
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(["reuse", "--json", "--config"])
        .arg(fixture("fmt").join("reuse.toml"))
        .env("PATH", "")
        .output()
        .unwrap();
    assert!(output.status.success());
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let kinds: Vec<&str> = json["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["kind"].as_str().unwrap())
        .collect();
    assert!(kinds.contains(&"rustfmt_unavailable"), "{kinds:?}");
    assert!(!kinds.contains(&"not_rustfmt_clean"), "{kinds:?}");
    assert!(kinds.contains(&"rustfmt_skip"), "{kinds:?}");
}

//! Real BehaviorTree.CPP v4 tree files from open-source projects (`tests/wild/`, listed
//! with repository, commit, path and license in its MANIFEST.tsv): checked as projects,
//! one folder each, with every node type the factory lacks stubbed (what `harness bt
//! check --stub-unknown` does), classical_bt accepts every file that BehaviorTree.CPP 4.8.2
//! accepts, and rejects every file it rejects with an error naming a file of the project
//! and a line in it. BehaviorTree.CPP's verdicts are in the manifest
//! (`tests/wild/btcpp_verdict.py --regenerate` makes them), so this test needs no Python.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use classical_bt::Factory;
use classical_bt::check::check_files;
use classical_bt::scripted::{ScriptLog, register_scripted_leaves};

struct Row {
    file: PathBuf,
    verdict: String,
    message: String,
}

fn manifest(wild: &Path) -> Vec<Row> {
    let text = std::fs::read_to_string(wild.join("MANIFEST.tsv")).expect("MANIFEST.tsv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("a header").split('\t').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let (file, verdict, message) = (column("file"), column("btcpp"), column("btcpp_message"));
    let (repository, commit, path, license) = (
        column("repository"),
        column("commit"),
        column("path"),
        column("license"),
    );
    lines
        .map(|line| {
            let cells: Vec<&str> = line.split('\t').collect();
            assert_eq!(cells.len(), header.len(), "{line}");
            for c in [repository, path, license] {
                assert!(!cells[c].is_empty(), "{line}");
            }
            assert_eq!(cells[commit].len(), 40, "{line}");
            Row {
                file: wild.join(cells[file]),
                verdict: cells[verdict].to_owned(),
                message: cells[message].to_owned(),
            }
        })
        .collect()
}

#[test]
fn classical_bt_gives_behaviortree_cpp_verdict_on_every_real_file() {
    let wild = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/wild");
    let rows = manifest(&wild);
    assert!(rows.len() >= 300, "{} files", rows.len());
    let mut projects: BTreeMap<PathBuf, Vec<&Row>> = BTreeMap::new();
    for row in &rows {
        assert!(
            row.file.is_file(),
            "{} is listed but missing",
            row.file.display()
        );
        let folder = row.file.parent().expect("in a folder").to_owned();
        projects.entry(folder).or_default().push(row);
    }
    let (mut accepted, mut rejected, mut wrong) = (0, 0, Vec::new());
    for rows in projects.values_mut() {
        rows.sort_by(|a, b| a.file.cmp(&b.file));
        let files: Vec<PathBuf> = rows.iter().map(|r| r.file.clone()).collect();
        let mut factory = Factory::new();
        register_scripted_leaves(&mut factory, &ScriptLog::default());
        let reports = check_files(&mut factory, &files, true);
        for (row, report) in rows.iter().zip(reports) {
            let name = row.file.strip_prefix(&wild).expect("in wild").display();
            match (row.verdict.as_str(), &report.error) {
                ("accept", None) => accepted += 1,
                ("reject", Some(error)) => {
                    rejected += 1;
                    let named = Path::new(&error.position.source);
                    if !named.is_file() || error.position.line == 0 {
                        wrong.push(format!("{name}: error without a file and line: {error}"));
                    }
                }
                ("accept", Some(error)) => wrong.push(format!(
                    "{name}: BehaviorTree.CPP accepts it; we say {error}"
                )),
                (_, None) => wrong.push(format!(
                    "{name}: BehaviorTree.CPP rejects it ({}); we accept it",
                    row.message
                )),
                (verdict, _) => wrong.push(format!("{name}: unknown verdict `{verdict}`")),
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} files:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
    assert!(
        accepted > 100 && rejected > 0,
        "{accepted} accepted, {rejected} rejected"
    );
}

//! The reuse analyzer on the `basic` fixture workspace (`tests/fixtures/basic`), whose every
//! figure is counted by hand below. Line numbers refer to the fixture files.

use std::path::{Path, PathBuf};

use analysis::reuse::diagnostics::Kind;
use analysis::reuse::lines::LineCounter;
use analysis::reuse::report::{ClosureLines, Lines};
use analysis::reuse::{Report, analyze_file};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
}

fn report() -> Report {
    analyze_file(&fixture("basic").join("reuse.toml")).expect("the fixture config loads")
}

#[test]
fn line_counts_of_the_framework_implementation() {
    let report = report();
    let bt = report.implementation("t1", "bt").unwrap();
    // F, fw/src/lib.rs: Node trait with its default method 6, Status 5, Registry 3,
    // Registry::new 3 + Registry::register 4 (called by name from register_builtins) + impl
    // shell 2 (Registry::unused is never called), register_builtins 3 = 26.
    // fw/src/control.rs: Sequence 3, new 3, len 3 (called by name), shell 2, Node::tick for
    // Sequence 8 + shell 2 = 21; Fallback is only registered (in a closure), never
    // instantiated, so none of its 17 lines count.
    // fw/src/leaf.rs: Inverter 3 + new 3 + shell 2 + tick 6 + shell 2 = 16; AlwaysSuccess 1 +
    // tick 3 + shell 2 + its transitive helper 3 = 9; Wait (instantiated by the XML only) 1 +
    // tick 3 + shell 2 = 6; Idle 1 (named as a type but never constructed, so its tick does
    // not count) = 32. F = 26 + 21 + 32 = 79.
    // G: 22 code lines of with_fw.rs outside the #[cfg(test)] module, 10 of t1.xml.
    // D: 4 items of 3 lines. T: follow 3 + clamp 3. L: solve 2 (its first line starts
    // inside a block comment, which tokei classifies as comment) + depth 3.
    assert_eq!(
        bt.lines,
        Lines {
            framework: 79,
            glue: 32,
            domain: 12,
            skills: 6,
            solvers: 5,
            interface: 0,
        }
    );
    // The type closure adds Registry::unused 3 and Idle's impl 5.
    assert_eq!(
        bt.type_closure,
        ClosureLines {
            framework: 87,
            skills: 6,
            solvers: 5,
        }
    );
    assert_eq!(bt.ratios.headline, Some(79.0 / 129.0));
    assert_eq!(bt.ratios.glue_only, Some(79.0 / 111.0));
    assert_eq!(bt.ratios.solvers_as_task_code, Some(79.0 / 134.0));
    assert_eq!(bt.ratios.solvers_as_reused, Some(84.0 / 134.0));
    assert_eq!(bt.ratios.headline_type_closure, Some(87.0 / 137.0));
    assert_eq!(bt.new_code.glue, 32);
    assert_eq!(bt.new_code.glue_and_domain, 44);
}

#[test]
fn reached_items_follow_the_function_granularity_rules() {
    let report = report();
    let bt = report.implementation("t1", "bt").unwrap();
    let expected = [
        "fw::Node",
        "fw::Registry",
        "fw::Registry::new",
        "fw::Registry::register",
        "fw::Status",
        "fw::control::Sequence",
        "fw::control::Sequence::len",
        "fw::control::Sequence::new",
        "fw::control::Sequence::tick",
        "fw::leaf::AlwaysSuccess",
        "fw::leaf::AlwaysSuccess::tick",
        "fw::leaf::Idle",
        "fw::leaf::Inverter",
        "fw::leaf::Inverter::new",
        "fw::leaf::Inverter::tick",
        "fw::leaf::Wait",
        "fw::leaf::Wait::tick",
        "fw::leaf::helper",
        "fw::register_builtins",
    ];
    assert_eq!(bt.reached.framework, expected);
    assert_eq!(
        bt.reached.skills,
        ["plan::skills::clamp", "plan::skills::follow"]
    );
    assert_eq!(
        bt.reached.solvers,
        ["plan::solvers::inner::depth", "plan::solvers::solve"]
    );
}

#[test]
fn frakes_terry_measures() {
    let report = report();
    let bt = report.implementation("t1", "bt").unwrap();
    // 19 framework items reached; own items Check, Check::tick, build, run, idle_type.
    assert_eq!(bt.frakes_terry.framework_items, 19);
    assert_eq!(bt.frakes_terry.own_items, 5);
    assert_eq!(bt.frakes_terry.reuse_level, Some(19.0 / 24.0));
    // References to workspace items: impl header 2 (fw::Node, Check), Check::tick 2,
    // build 13 (9 framework: Seq, Registry::new, register_builtins, Inverter::new,
    // Seq::new three times, AlwaysSuccess, .len()), run 4 (1 framework), idle_type 1.
    assert_eq!(bt.frakes_terry.references, 22);
    assert_eq!(bt.frakes_terry.framework_references, 14);
    let ros = report.implementation("t1", "ros").unwrap();
    assert_eq!(ros.frakes_terry.framework_items, 5);
    assert_eq!(ros.frakes_terry.own_items, 3);
    // run: Node::new, create_publisher twice, publish twice (framework), only_plain and
    // dom::Goal (domain); foreign: two references to another approach's framework.
    assert_eq!(ros.frakes_terry.references, 9);
    assert_eq!(ros.frakes_terry.framework_references, 5);
}

#[test]
fn glob_and_method_created_components_of_the_topic_approach() {
    let report = report();
    let ros = report.implementation("t1", "ros").unwrap();
    // fw2 entirely except Publisher::topic (3 lines), reached through `use fw2::*`.
    assert_eq!(
        ros.lines,
        Lines {
            framework: 23,
            glue: 14,
            domain: 12,
            skills: 6,
            solvers: 5,
            interface: 0,
        }
    );
    assert_eq!(ros.type_closure.framework, 26);
    let freq: Vec<(&str, u32, usize)> = ros
        .components
        .iter()
        .map(|c| (c.name.as_str(), c.frequency, c.module_lines))
        .collect();
    assert_eq!(freq, [("Topic", 2, 8), ("Node", 1, 15)]);
}

#[test]
fn component_frequencies_count_instances_in_code_and_xml() {
    let report = report();
    let bt = report.implementation("t1", "bt").unwrap();
    let freq: Vec<(&str, u32, usize)> = bt
        .components
        .iter()
        .map(|c| (c.name.as_str(), c.frequency, c.module_lines))
        .collect();
    assert_eq!(
        freq,
        [
            // three Seq::new calls (a renamed import) and one <Sequence> element
            ("Sequence", 4, 21),
            // registered only
            ("Fallback", 0, 0),
            ("Decorators", 1, 16),
            // two <Wait/> elements, a type re-exported through a glob
            ("Wait", 2, 6),
            // one impl of the node trait
            ("Leaf nodes", 1, 0),
            ("Parallel", 0, 0),
        ]
    );
}

fn has(report: &Report, kind: Kind, file: &str, line: usize, column: usize) -> bool {
    report.diagnostics.iter().any(|d| {
        d.kind == kind
            && d.file.as_deref() == Some(Path::new(file))
            && d.line == line
            && d.column == column
    })
}

#[test]
fn every_diagnostic_is_located() {
    let report = report();
    let d = &report;
    assert!(has(d, Kind::ParseError, "plan/src/broken.rs", 1, 12));
    assert!(has(d, Kind::MissingModule, "plan/src/lib.rs", 4, 5));
    assert!(has(d, Kind::MissingFile, "tasks/src/t2/domain.rs", 0, 0));
    assert!(has(d, Kind::MissingFile, "tasks/trees/t2.xml", 0, 0));
    assert!(has(d, Kind::NotInCrate, "tasks/src/t2/orphan.rs", 0, 0));
    assert!(has(d, Kind::OpaqueMacro, "tasks/src/t2/orphan.rs", 2, 5));
    assert!(has(
        d,
        Kind::UnresolvedName,
        "tasks/src/t1/plain.rs",
        16,
        20
    ));
    assert!(has(d, Kind::UnresolvedName, "tasks/src/t1/plain.rs", 17, 5));
    assert!(has(d, Kind::UnknownXmlElement, "tasks/trees/t1.xml", 7, 7));
    assert!(has(
        d,
        Kind::ForeignFramework,
        "tasks/src/t1/plain.rs",
        13,
        5
    ));
    assert!(has(
        d,
        Kind::ForeignFramework,
        "tasks/src/t1/plain.rs",
        13,
        28
    ));
    assert!(has(
        d,
        Kind::FrameworkInDomain,
        "tasks/src/t1/domain.rs",
        13,
        28
    ));
    assert!(has(
        d,
        Kind::FrameworkInDomain,
        "tasks/src/t1/domain.rs",
        14,
        5
    ));
    for line in [5, 9, 13] {
        assert!(has(
            d,
            Kind::DomainItemNotShared,
            "tasks/src/t1/domain.rs",
            line,
            1
        ));
    }
    let missing: Vec<&str> = d
        .diagnostics
        .iter()
        .filter(|x| x.kind == Kind::MissingItem)
        .map(|x| x.message.as_str())
        .collect();
    assert_eq!(
        missing,
        ["component item `fw::Parallel` does not exist in the parsed crates"]
    );
    let missing_line = d
        .diagnostics
        .iter()
        .find(|x| x.kind == Kind::MissingItem)
        .unwrap()
        .line;
    assert_eq!(missing_line, 51);
    // nothing else: 17 diagnostics in all
    assert_eq!(d.diagnostics.len(), 17, "{:#?}", d.diagnostics);
    // the orphan file is still measured
    assert_eq!(d.implementation("t2", "bt").unwrap().lines.glue, 3);
}

#[test]
fn partial_file_counts_add_up_to_tokei_whole_file_counts() {
    let text = std::fs::read_to_string(fixture("basic").join("plan/src/solvers.rs")).unwrap();
    let lines = LineCounter::rust(text);
    assert_eq!(lines.whole(), 10);
    // solve (lines 2-4), the `inner` module's own lines 6 and 10, depth (7-9),
    // unused_solver (12-14), and the rest (comment and blanks)
    let parts = [
        lines.range(1, 1),
        lines.range(2, 4),
        lines.range(5, 6),
        lines.range(7, 9),
        lines.range(10, 11),
        lines.range(12, 14),
    ];
    assert_eq!(parts, [0, 2, 1, 3, 1, 3]);
    assert_eq!(parts.iter().sum::<usize>(), lines.whole());
    for name in ["fw/src/lib.rs", "fw/src/control.rs", "fw/src/leaf.rs"] {
        let text = std::fs::read_to_string(fixture("basic").join(name)).unwrap();
        let lines = LineCounter::rust(text);
        let n = lines.line_count();
        let split: usize = (1..=n).map(|l| lines.range(l, l)).sum();
        assert_eq!(split, lines.whole(), "{name}");
    }
}

#[test]
fn formatting_flags() {
    let report = analyze_file(&fixture("fmt").join("reuse.toml")).unwrap();
    let d = &report;
    assert!(
        has(d, Kind::RustfmtSkip, "app/src/imp.rs", 1, 1),
        "{:#?}",
        d.diagnostics
    );
    assert!(
        d.diagnostics.iter().any(|x| x.kind == Kind::NotRustfmtClean
            && x.file.as_deref() == Some(Path::new("app/src/imp.rs"))
            && x.line > 0),
        "{:#?}",
        d.diagnostics
    );
    // the formatted domain file is not flagged
    assert!(
        !d.diagnostics
            .iter()
            .any(|x| x.file.as_deref() == Some(Path::new("app/src/domain.rs")))
    );
    let imp = d.implementation("t", "plain").unwrap();
    assert_eq!((imp.lines.glue, imp.lines.domain), (3, 3));
}

#[test]
fn nodes_built_by_name_and_by_builder_functions() {
    let report = analyze_file(&fixture("builders").join("reuse.toml")).unwrap();
    assert!(report.diagnostics.is_empty(), "{:#?}", report.diagnostics);
    let a = report.implementation("t", "a").unwrap();
    // Spec 3 + new 5 + shell 2, Node 3, Sequence 1 + tick 3 + shell 2 (instantiated by
    // `Spec::new("Sequence")`), Dynamic the same 6 (instantiated by reaching fw::dynamic),
    // dynamic 3, run 3, group 3 and Group 1: the element type `fw::group` constructs is
    // not instantiated by that framework code, so its tick (3 + shell 2) counts only under
    // the type closure; Unused is never named.
    assert_eq!(a.lines.framework, 35);
    assert_eq!(a.type_closure.framework, 40);
    assert_eq!((a.lines.glue, a.lines.domain), (14, 1));
    assert_eq!(a.node_types, ["fw::Dynamic", "fw::Sequence"]);
    let freq: Vec<(&str, u32, usize)> = a
        .components
        .iter()
        .map(|c| (c.name.as_str(), c.frequency, c.module_lines))
        .collect();
    assert_eq!(
        freq,
        [("Sequence", 2, 6), ("Dynamic", 1, 6), ("Group", 0, 1)]
    );
    // C counts the components the implementation uses: Group's reached line is not in it
    assert_eq!(
        (
            a.component_lines.table1_module,
            a.component_lines.all_module
        ),
        (0, 12)
    );
}

#[test]
fn the_workspace_configuration_reports_what_does_not_exist_yet() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let report = analyze_file(&root.join("reuse.toml")).expect("the workspace reuse.toml loads");
    let config = analysis::reuse::Config::load(&root.join("reuse.toml")).unwrap();
    let mut files: Vec<PathBuf> = config.crates.values().cloned().collect();
    for task in &config.tasks {
        files.push(task.domain.clone());
        for implementation in &task.implementations {
            files.extend(implementation.files.iter().cloned());
            files.extend(implementation.trees.iter().cloned());
        }
    }
    for file in files {
        let missing = report
            .diagnostics
            .iter()
            .any(|d| d.kind == Kind::MissingFile && d.file.as_deref() == Some(file.as_path()));
        assert_eq!(missing, !root.join(&file).is_file(), "{}", file.display());
    }
    // task 1 measures the real frameworks
    let t1 = report.implementation("t1", "classical-bt").unwrap();
    assert!(t1.lines.framework > 0 && t1.lines.glue > 0);
    assert!(
        t1.reached
            .framework
            .iter()
            .any(|p| p == "classical_bt::decorators::repeat::Repeat::tick")
    );
}

/// A workspace written for one test under cargo's scratch folder, removed afterwards.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str, files: &[(&str, &[u8])]) -> Scratch {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("reuse-{name}"));
        let _ = std::fs::remove_dir_all(&dir);
        for (path, bytes) in files {
            let path = dir.join(path);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, bytes).unwrap();
        }
        Scratch(dir)
    }

    fn analyze(&self) -> Report {
        analyze_file(&self.0.join("reuse.toml")).expect("the scratch config loads")
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn bad_input_becomes_located_diagnostics_and_the_rest_is_measured() {
    let deep = format!(
        "pub fn deep() -> u32 {{ {}1{} }}\n",
        "(".repeat(3000),
        ")".repeat(3000)
    );
    let scratch = Scratch::new(
        "bad-input",
        &[
            (
                "reuse.toml",
                b"[crates]\nfw = \"fw/lib.rs\"\napp = \"app/lib.rs\"\n[analysis]\nrustfmt_check = false\n\
                  [[approach]]\nid = \"a\"\nframeworks = [\"fw\"]\n[[approach]]\nid = \"b\"\nframeworks = [\"fw\"]\n\
                  [[task]]\nid = \"t\"\ndomain = \"app/domain.rs\"\n\
                  [[task.implementation]]\napproach = \"a\"\nfiles = [\"app/good.rs\"]\n\
                  [[task.implementation]]\napproach = \"b\"\nfiles = [\"app/latin1.rs\"]\n\
                  trees = [\"app/latin1.xml\"]\n",
            ),
            (
                "fw/lib.rs",
                b"pub struct A;\n#[path = \"lib.rs\"]\npub mod again;\npub mod deep;\n",
            ),
            ("fw/deep.rs", deep.as_bytes()),
            (
                "app/lib.rs",
                b"pub mod domain;\npub mod good;\npub mod latin1;\n",
            ),
            ("app/domain.rs", b"pub fn helper() {}\n"),
            (
                "app/good.rs",
                b"pub fn run() -> fw::A {\n    super::domain::helper();\n    fw::A\n}\n",
            ),
            ("app/latin1.rs", b"pub fn g() {}\n// caf\xe9\n"),
            ("app/latin1.xml", b"<root>\n  <Caf\xe9/>\n</root>\n"),
        ],
    );
    let report = scratch.analyze();
    let shown: Vec<String> = report.diagnostics.iter().map(|d| d.to_string()).collect();
    assert_eq!(
        shown,
        [
            // the lexer walks the 3000 parentheses; the 256th opens deeper than allowed
            "warning fw/deep.rs:1:279: does not parse (brackets nest deeper than 256 levels \
             here); its items are not counted",
            "warning app/latin1.rs:2:7: source file is not valid UTF-8 (first invalid byte \
             here); its items are not counted",
            "warning app/latin1.xml:2:7: tree file is not valid UTF-8 (first invalid byte \
             here); its elements are not counted",
            "warning fw/lib.rs:3:9: module `fw::again` is file fw/lib.rs, which already \
             contains this declaration (a module cycle); not loaded again",
            "warning app/domain.rs:1:1: domain item `app::domain::helper` of task `t` is not \
             used by the b implementation (app/latin1.rs)",
        ],
        "{shown:#?}"
    );
    // the readable implementation is measured: fw::A 1, run 4, helper 1
    let good = report.implementation("t", "a").unwrap();
    assert_eq!(
        (good.lines.framework, good.lines.glue, good.lines.domain),
        (1, 4, 1)
    );
    assert_eq!(report.implementation("t", "b").unwrap().lines.glue, 0);
}

/// The `rules` fixture: the component rule, the orderings, registrations, the XML reader,
/// macros, scripts and the task crate's boundary, counted by hand (line numbers refer to
/// the fixture files).
fn rules() -> Report {
    analyze_file(&fixture("rules").join("reuse.toml")).expect("the rules config loads")
}

#[test]
fn the_component_rule_counts_the_named_components_own_lines() {
    let report = rules();
    let figures = |approach: &str| {
        let i = report.implementation("t", approach).unwrap();
        let l = &i.lines;
        (
            (l.framework, l.glue, l.domain),
            (
                i.component_lines.table1_module,
                i.component_lines.all_module,
            ),
            i.xml_reader_lines,
        )
    };
    // classic, fw/src/lib.rs: Factory 1 + impl shell 2, register_action 3 and the register
    // it calls 3, build 3, Spec 3 + shell 2 + new 5, Sequence 3 (built by
    // `Spec::new("Sequence")`) and the Node trait its field names 3, SimpleAction 3 (behind
    // register_action, its id "Check" used by `Spec::new("Check")`), helper_used 3 (the
    // used registration's closure) = 34; helper_unused (the closure of "Unused") does not
    // count, nor does the script engine that build names, the `script` module or the
    // `conditioned` method listed as an item (no tree of classic runs a script). G: 8 lines, D: 3. C: Sequence 3; all components add SimpleAction 3 (the
    // Actions component, used: the code builds the "Check" node it registered).
    assert_eq!(figures("classic"), ((34, 8, 3), (3, 6), 0));
    // structural: Factory 1 + shell 2, sensor 4, structure 3, load_xml 3, register 3, the
    // XML reader's parse 3, SensingNode 1 and Structure 1 (registered as "Look" and "Exec",
    // which the XML uses), the script engine's eval 3 and conditioned 3 (`_skipIf`),
    // Sequence 3 + Node 3 (the <Sequence/> element) = 33. G: 8 + 8 XML lines. C: Structure
    // 1; all add Sequence 3.
    assert_eq!(figures("structural"), ((33, 16, 3), (1, 4), 3));
    // topics, msg/src/lib.rs: the `message!` macro 14 (reached by its invocation) with the
    // Message trait 3 and encode 3 that its body names, Node 1, advertise 5 + shell 2,
    // Publisher 3 = 31. G: 5 (`Pose`, defined by the macro's `struct $name`, resolves to
    // the invocation's line). C: Publisher 3.
    assert_eq!(figures("topics"), ((31, 5, 3), (3, 3), 0));
    let structural = report.implementation("t", "structural").unwrap();
    assert_eq!(structural.ratios.component_module, Some(1.0 / 20.0));
    assert_eq!(structural.ratios.headline, Some(33.0 / 52.0));
    assert_eq!(
        structural.ratios.headline_without_xml_reader,
        Some(30.0 / 49.0)
    );
    let classic = report.implementation("t", "classic").unwrap();
    assert!(
        classic
            .reached
            .framework
            .iter()
            .any(|p| p == "fw::SimpleAction")
    );
    assert!(
        !classic
            .reached
            .framework
            .iter()
            .any(|p| p == "fw::helper_unused")
    );
    let freq = |approach: &str| -> Vec<(String, u32)> {
        report
            .implementation("t", approach)
            .unwrap()
            .components
            .iter()
            .map(|c| (c.name.clone(), c.frequency))
            .collect()
    };
    // the P-A/S-like structure counts where the XML uses the name it was registered under
    let pairs = |v: &[(&str, u32)]| -> Vec<(String, u32)> {
        v.iter().map(|&(n, f)| (n.to_string(), f)).collect()
    };
    // and a registered action where the code builds a node by its id (`Spec::new("Check")`)
    assert_eq!(freq("classic"), pairs(&[("Sequence", 1), ("Actions", 1)]));
    assert_eq!(
        freq("structural"),
        pairs(&[("Structure", 1), ("Sequence", 1)])
    );
    assert_eq!(freq("topics"), pairs(&[("Topic", 1)]));
}

#[test]
fn the_marginal_rule_counts_what_the_instances_bring() {
    let report = rules();
    let marginal = |approach: &str| {
        let i = report.implementation("t", approach).unwrap();
        let each: Vec<(String, usize)> = i
            .components
            .iter()
            .map(|c| (c.name.clone(), c.lines))
            .collect();
        (each, (i.component_lines.table1, i.component_lines.all))
    };
    let named = |v: &[(&str, usize)]| -> Vec<(String, usize)> {
        v.iter().map(|&(n, l)| (n.to_string(), l)).collect()
    };
    // classic: without `Spec::new("Sequence")`, Sequence 3; without `Spec::new("Check")`,
    // SimpleAction 3 and the closure's helper_used 3. Without both, also Spec::new 5 and
    // its impl shell 2, which no other call reaches: 3 + 6 + 7 = 16.
    assert_eq!(
        marginal("classic"),
        (named(&[("Sequence", 3), ("Actions", 6)]), (3, 16))
    );
    // structural: the <Exec> element carries the tree's only `_skipIf`, so without it no
    // tree runs a script: Structure 1 and the script engine's eval 3 and conditioned 3
    assert_eq!(
        marginal("structural"),
        (named(&[("Structure", 7), ("Sequence", 3)]), (7, 10))
    );
    // topics: without the call of advertise, advertise 5 + shell 2 and the Publisher 3 it
    // returns, which the module rule's Publisher alone (3) leaves out
    assert_eq!(marginal("topics"), (named(&[("Topic", 10)]), (10, 10)));
    let structural = report.implementation("t", "structural").unwrap();
    assert_eq!(structural.ratios.component, Some(7.0 / 26.0));
    assert_eq!(structural.ratios.component_all, Some(10.0 / 29.0));
}

#[test]
fn every_rule_orders_the_approaches_and_disagreements_are_explained() {
    let report = rules();
    let task = &report.tasks[0];
    let order = |rule: &str| -> String {
        task.orderings
            .iter()
            .find(|o| o.rule == rule)
            .unwrap()
            .text()
    };
    // component 3/14, 7/26, 10/18; all components 16/27, 10/29, 10/18; by the module
    // rule 3/14, 1/20, 3/11
    assert_eq!(order("component"), "topics > structural > classic");
    assert_eq!(order("component_all"), "classic > topics > structural");
    assert_eq!(order("component_module"), "topics > classic > structural");
    // 34/45, 33/52, 31/39
    assert_eq!(order("headline"), "topics > classic > structural");
    // type closure: classic 57/68 (all of Factory's and Spec's impls, Sequence's and
    // SimpleAction's), structural 64/83, topics 31/39
    assert_eq!(
        order("headline_type_closure"),
        "classic > topics > structural"
    );
    // reuse level 10/11, 11/13, 6/9 (the type `Pose` that `message!` defines is topics'
    // own); reference share 9/12, 4/7, 3/6
    assert_eq!(order("reuse_level"), "classic > structural > topics");
    assert_eq!(order("reference_share"), "classic > structural > topics");
    // the tie rule: 31/39 and 34/45 are within 10% of each other, 33/52 is not
    let ties = |rule: &str| -> String {
        task.orderings
            .iter()
            .find(|o| o.rule == rule)
            .unwrap()
            .ties_text()
    };
    assert_eq!(ties("headline"), "topics ~ classic > structural");
    assert_eq!(ties("component"), "topics > structural > classic");
    // every other rule orders the three otherwise under the tie rule
    let rules: Vec<&str> = task
        .disagreements
        .iter()
        .map(|d| d.split('`').nth(1).unwrap())
        .collect();
    assert_eq!(rules.len(), 10, "{rules:?}");
    assert!(
        task.disagreements[0].starts_with(
            "`component_all` orders classic ~ topics > structural where Table 1 orders \
             topics > structural > classic: classic above structural (16/27 against 10/29; \
             under Table 1 3/14 against 7/26); C also counts"
        ),
        "{}",
        task.disagreements[0]
    );
    let text = analysis::reuse::render::text(&report);
    assert!(text.contains("disagrees: `reuse_level` orders"), "{text}");
}

#[test]
fn rules_fixture_diagnostics_task_crate_boundary_and_token_scanned_macros() {
    let report = rules();
    let shown: Vec<String> = report.diagnostics.iter().map(|d| d.to_string()).collect();
    assert_eq!(
        shown,
        [
            "warning tasks/src/t/classic.rs:7:17: references `tasks::runner::secret` of \
             tasks/src/runner.rs, task code outside the implementation's own files, its domain \
             file and the runner's interface",
            "note tasks/src/t/topics.rs:1:1: the body of macro `message!` does not parse as \
             expressions; only the paths in its tokens are counted",
        ]
    );
}

/// The `gates` fixture: the script engine opens for any script, the condition wrapper only
/// for a condition attribute, in tree XML or named in the code (line numbers refer to the
/// fixture files).
#[test]
fn a_script_node_reaches_the_script_engine_and_only_a_condition_attribute_the_wrapper() {
    let report =
        analyze_file(&fixture("gates").join("reuse.toml")).expect("the gates config loads");
    assert!(report.diagnostics.is_empty(), "{:?}", report.diagnostics);
    let engine = "fw::script::eval";
    let wrapper = [
        "fw::conditions::Conditioned",
        "fw::conditions::Conditioned::tick",
        "fw::conditions::Factory::conditioned",
    ];
    // (F, reaches the engine, wrapper items reached, node types)
    let figures = |task: &str| {
        let i = report.implementation(task, "bt").unwrap();
        let reached = |path: &str| i.reached.framework.iter().any(|p| p == path);
        let wrapped: Vec<&str> = wrapper.iter().copied().filter(|p| reached(p)).collect();
        (
            i.lines.framework,
            reached(engine),
            wrapped,
            i.node_types.clone(),
        )
    };
    let types = |names: &[&str]| -> Vec<String> { names.iter().map(|n| n.to_string()).collect() };
    // no script, fw/src/lib.rs: Node 3, Action 1 + tick 3 + shell 2 (built by the code and
    // the XML), Factory 1 + build 3 + shell 2 = 15; the wrapping that build calls for
    // every node is not entered (fw/src/conditions.rs), nor is the engine
    assert_eq!(
        figures("plain"),
        (15, false, vec![], types(&["fw::Action"]))
    );
    // a ScriptCondition node: adds ScriptCondition 3 + tick 3 + shell 2 and the engine's
    // eval 3 = 26; the wrapper stays closed, so `Conditioned` is not counted as built
    assert_eq!(
        figures("script_node"),
        (
            26,
            true,
            vec![],
            types(&["fw::Action", "fw::ScriptCondition"])
        )
    );
    // a `_skipIf` attribute, in the XML or as a literal of the code: the 15 of no script,
    // the engine's eval 3, the wrapper's conditioned 7 + shell 2, Conditioned 4 + tick 3 +
    // shell 2 = 36
    for task in ["condition", "condition_in_code"] {
        assert_eq!(
            figures(task),
            (
                36,
                true,
                wrapper.to_vec(),
                types(&["fw::Action", "fw::conditions::Conditioned"])
            ),
            "{task}"
        );
    }
}

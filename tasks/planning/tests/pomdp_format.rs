//! The `.pomdp` reader and writer: the grammar's forms, round trips and error reports.

use planning::solvers::pomdp::model::DiscreteModel;
use planning::solvers::pomdp::models::{TIGER_POMDP, Tag, tiger};
use planning::solvers::pomdp::parse::{ParseError, parse_pomdp};
use planning::solvers::pomdp::table::{Labels, ModelError};
use planning::solvers::pomdp::write::write_pomdp;

#[test]
fn tiger_file_has_the_published_model() {
    let m = tiger();
    assert_eq!(
        (m.num_states(), m.num_actions(), m.num_observations()),
        (2, 3, 2)
    );
    assert_eq!(DiscreteModel::discount(&m), 0.95);
    assert_eq!(m.reward(0, 0), -1.0);
    assert_eq!(m.reward(0, 1), -100.0);
    assert_eq!(m.reward(1, 1), 10.0);
    assert_eq!(m.reward(0, 2), 10.0);
    assert_eq!(m.transition(0, 0, 0), 1.0);
    assert_eq!(m.transition(0, 1, 1), 0.5);
    assert_eq!(m.observation(0, 0, 0), 0.85);
    assert_eq!(m.observation(0, 1, 0), 0.15);
    assert_eq!(m.observation(2, 1, 0), 0.5);
    assert_eq!(m.initial_belief(), &[0.5, 0.5]);
    assert_eq!(m.action_name(1), "open-left");
}

#[test]
fn writing_and_reading_back_gives_the_same_model() {
    let m = tiger();
    let text = write_pomdp(&m);
    assert_ne!(text, TIGER_POMDP);
    assert_eq!(parse_pomdp(&text).unwrap(), m);
    let tag = Tag::new().to_table();
    assert_eq!(tag.num_states(), 870);
    assert_eq!(parse_pomdp(&write_pomdp(&tag)).unwrap(), tag);
}

const GRAMMAR: &str = "
# numbered states, named actions and observations; headers in any order
actions: a0 a1
states: 3
observations: left right   # trailing comment
discount: 0.9
values: cost
start include: 0 2

T: a0 identity
T: a1
uniform
T: a1 : 2
0.2 0.3 0.5
T: a1 : 1 : * 0.0
T: a1 : 1 : 0 1.0
O: * uniform
O: a1 : 2 : left 1.0
O: a1 : 2 : right 0
O: a0 : 0
0.7
0.3
O: a0
0.1 0.9
0.1 0.9
1.0 0.0
R: * : * : * : * 1
R: a1 : 0 : * : * 4
R: a0 : 2 : 2
2 6
";

#[test]
fn every_form_of_the_grammar_is_read_with_later_lines_overriding() {
    let m = parse_pomdp(GRAMMAR).unwrap();
    assert_eq!(m.state_labels(), &Labels::Count(3));
    assert_eq!(
        m.action_labels(),
        &Labels::Names(vec!["a0".into(), "a1".into()])
    );
    assert_eq!(DiscreteModel::discount(&m), 0.9);
    assert_eq!(m.initial_belief(), &[0.5, 0.0, 0.5]);
    assert_eq!(m.transition(1, 0, 1), 1.0);
    assert_eq!(m.transition(0, 1, 2), 1.0 / 3.0);
    assert_eq!(m.transition(2, 1, 2), 0.5);
    assert_eq!(m.transition(1, 1, 0), 1.0);
    assert_eq!(m.transition(1, 1, 2), 0.0);
    // The later `O: a0` matrix overrides the row given before it.
    assert_eq!(m.observation(0, 0, 0), 0.1);
    assert_eq!(m.observation(0, 2, 0), 1.0);
    assert_eq!(m.observation(1, 2, 0), 1.0);
    assert_eq!(m.observation(1, 0, 1), 0.5);
    // Costs are negated rewards; rewards depending on end state and observation are
    // expected over the transition and observation.
    assert_eq!(m.reward(1, 1), -1.0);
    assert_eq!(m.reward(0, 1), -4.0);
    // a0 in state 2 stays in 2 and observes left (1.0): reward 2 from the row.
    assert_eq!(m.reward(2, 0), -2.0);
}

#[test]
fn start_forms() {
    let base = "discount: 0.5\nstates: s0 s1 s2\nactions: 1\nobservations: 1\n";
    let tail = "T: * identity\nO: * uniform\n";
    let start = |s: &str| {
        parse_pomdp(&format!("{base}{s}\n{tail}"))
            .unwrap()
            .initial_belief()
            .to_vec()
    };
    assert_eq!(start(""), vec![1.0 / 3.0; 3]);
    assert_eq!(start("start: uniform"), vec![1.0 / 3.0; 3]);
    assert_eq!(start("start: s1"), vec![0.0, 1.0, 0.0]);
    assert_eq!(start("start: 2"), vec![0.0, 0.0, 1.0]);
    assert_eq!(start("start: 0.25 0.25 0.5"), vec![0.25, 0.25, 0.5]);
    assert_eq!(start("start exclude: s0"), vec![0.0, 0.5, 0.5]);
    assert_eq!(start("start include: s0 s2"), vec![0.5, 0.0, 0.5]);
}

#[test]
fn reset_rows_restart_transitions_and_are_no_observation_rows() {
    let head = "discount: 0.5\nstates: s0 s1 s2\nactions: go\nobservations: 3\nstart: s2\n";
    let m = parse_pomdp(&format!(
        "{head}T: go identity\nT: go : s0 reset\nO: go identity\n"
    ))
    .unwrap();
    assert_eq!(m.transition(0, 0, 2), 1.0);
    assert_eq!(m.transition(1, 0, 1), 1.0);
    assert_eq!(m.observation(0, 1, 1), 1.0);
    let (line, column, message) =
        syntax_error(&format!("{head}T: go identity\nO: go : s0 reset\n"));
    assert_eq!((line, column), (7, 12));
    assert!(message.contains("expected a number"), "{message}");
    let (_, _, message) =
        syntax_error("discount: 0.5\nstates: 2\nactions: 1\nobservations: 3\nO: 0 identity\n");
    assert!(
        message.contains("as many observations as states"),
        "{message}"
    );
}

fn syntax_error(text: &str) -> (usize, usize, String) {
    match parse_pomdp(text) {
        Err(ParseError::Syntax {
            line,
            column,
            message,
        }) => (line, column, message),
        other => panic!("expected a syntax error, got {other:?}"),
    }
}

#[test]
fn malformed_files_are_reported_with_line_and_column() {
    let head = "discount: 0.95\nstates: a b\nactions: go\nobservations: o\n";
    let (line, column, message) = syntax_error(&format!("{head}T: go : a : c 1.0\n"));
    assert_eq!((line, column), (5, 13));
    assert!(message.contains("unknown state 'c'"), "{message}");
    let (line, column, message) = syntax_error(&format!("{head}T: go\n1 0\n0 x\n"));
    assert_eq!((line, column), (7, 3));
    assert!(message.contains("expected a number"), "{message}");
    let (line, _, message) = syntax_error(&format!("{head}T: go : a : b 1.5\n"));
    assert_eq!(line, 5);
    assert!(message.contains("not in [0, 1]"), "{message}");
    let (line, column, message) = syntax_error(&format!("{head}frobnicate: 3\n"));
    assert_eq!((line, column), (5, 1));
    assert!(message.contains("unknown keyword"), "{message}");
    let (line, column, _) = syntax_error("discount: 0.9\nT: go identity\n");
    assert_eq!((line, column), (2, 4));
    let (_, _, message) = syntax_error(&format!("{head}T: go\n1 0\n"));
    assert!(message.contains("end of the file"), "{message}");
    let (line, column, _) = syntax_error(&format!("{head}T: go : 2 identity\n"));
    assert_eq!((line, column), (5, 9));
}

#[test]
fn distributions_not_summing_to_one_name_the_action_and_state() {
    let head = "discount: 0.95\nstates: a b\nactions: go stay\nobservations: o\nO: * uniform\n";
    let err = parse_pomdp(&format!("{head}T: * identity\nT: stay : b : a 0.5\n")).unwrap_err();
    assert_eq!(
        err,
        ParseError::Model(ModelError::TransitionSum {
            action: "stay".into(),
            state: "b".into(),
            sum: 1.5
        })
    );
    assert!(
        err.to_string().contains("action stay from state b"),
        "{err}"
    );
    let text = "discount: 0.95\nstates: a b\nactions: go\nobservations: x y\nT: * identity\n\
                O: go : b : x 0.5\nO: go : a : x 1\n";
    let err = parse_pomdp(text).unwrap_err();
    assert!(
        matches!(&err, ParseError::Model(ModelError::ObservationSum { action, state, .. })
            if action == "go" && state == "b"),
        "{err}"
    );
    // Within 1e-6 is accepted.
    let ok = format!("{head}T: * : * : a 0.4999999\nT: * : * : b 0.5\n");
    assert!(parse_pomdp(&ok).is_ok());
}

#[test]
fn bundled_tag_file_is_the_tag_formulation() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/tag.pomdp");
    let text = std::fs::read_to_string(path).unwrap();
    let model = parse_pomdp(&text).unwrap();
    assert_eq!(model, Tag::new().to_table());
    let start = model.initial_belief();
    assert_eq!(start.iter().filter(|&&p| p > 0.0).count(), 841);
    assert!((start[0] - 1.0 / 841.0).abs() < 1e-15);
}

//! The script evaluator against BehaviorTree.CPP 4.8.2 itself: random expressions over
//! literals and blackboard entries of every script type are evaluated by classical_bt and,
//! through `tests/scripting/btcpp_eval.py`, by BehaviorTree.CPP (PyPI behaviortreepy
//! 0.1.4 in the shared test venv); the results, printed as BehaviorTree.CPP converts
//! values to strings, or the fact that evaluation failed, must agree.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;
use std::process::{Command, Stdio};

use classical_bt::Factory;

/// Entries every expression can use: an integer, a real, strings (one numeric, one that
/// reads as a boolean), and their initialisation.
const PRELUDE: &str = "a := 3; b := 2.5; c := -4; s := 'xy'; n := '7'; t := 'true'; ";

/// A small deterministic generator (xorshift64*), so that a failure can be replayed.
struct Gen(u64);

impl Gen {
    fn below(&mut self, n: usize) -> usize {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 33) as usize % n
    }

    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }

    /// A literal or entry, mostly of the types the operators of `group` take (see
    /// [`Gen::operand`]), or a parenthesized expression.
    fn atom(&mut self, depth: usize, group: usize) -> String {
        if depth > 0 && self.below(4) == 0 {
            return format!("({})", self.expr(depth - 1));
        }
        let suited: &[&str] = match group {
            0 => &[
                "0", "1", "2", "7", "2.5", "0.5", "1e1", "3.0", "a", "b", "c", "true",
            ],
            1 => &["0", "1", "2", "7", "0x1F", "3.0", "a", "c", "true", "false"],
            2 => &["'ab'", "'3'", "''", "s", "n", "t", "a", "b", "1"],
            _ => &[],
        };
        if !suited.is_empty() && self.below(6) != 0 {
            return self.pick(suited).to_owned();
        }
        self.pick(&[
            "0", "1", "2", "7", "0x1F", "2.5", "0.5", "1e1", "3.0", "'ab'", "'3'", "''", "true",
            "false", "a", "b", "c", "s", "n", "t",
        ])
        .to_owned()
    }

    /// An operand of a comparison using the operators of `group` (BehaviorTree.CPP allows
    /// one group per expression outside parentheses): 0 arithmetic, 1 bitwise, 2 `..`,
    /// 3 none.
    fn operand(&mut self, depth: usize, group: usize) -> String {
        let (infix, prefix): (&[&str], &[&str]) = match group {
            0 => (&["+", "-", "*", "/"], &["", "", "", "-"]),
            1 => (&["&", "|", "^"], &["", "", "!", "~", "!!"]),
            2 => (&[".."], &[""]),
            _ => return self.atom(depth, group),
        };
        let mut out = String::new();
        for i in 0..=self.below(3) {
            if i > 0 {
                let _ = write!(out, " {} ", self.pick(infix));
            }
            out.push_str(self.pick(prefix));
            out.push_str(&self.atom(depth, group));
        }
        out
    }

    fn comparison(&mut self, depth: usize, group: usize) -> String {
        let mut out = self.operand(depth, group);
        for _ in 0..self.below(3) {
            let op = self.pick(&["==", "!=", "<", ">", "<=", ">="]);
            let _ = write!(out, " {op} {}", self.operand(depth, group));
        }
        out
    }

    fn logical(&mut self, depth: usize, group: usize) -> String {
        let mut out = self.comparison(depth, group);
        for _ in 0..self.below(2) {
            let op = self.pick(&["&&", "||"]);
            let _ = write!(out, " {op} {}", self.comparison(depth, group));
        }
        out
    }

    fn expr(&mut self, depth: usize) -> String {
        let group = [0, 0, 1, 2, 3][self.below(5)];
        let condition = self.logical(depth, group);
        if self.below(5) == 0 {
            let then = self.expr(depth.saturating_sub(1));
            let otherwise = self.logical(depth, group);
            return format!("{condition} ? {then} : {otherwise}");
        }
        condition
    }
}

fn ours(script: &str) -> String {
    let xml = format!(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><Script code=\"{}\"/>\
         </BehaviorTree></root>",
        script
            .replace('&', "&amp;")
            .replace('"', "&quot;")
            .replace('<', "&lt;")
    );
    let Ok(mut tree) = Factory::new().build_from_xml(&xml, "<expr>") else {
        return "error".to_owned();
    };
    if tree.tick_once().is_err() {
        return "error".to_owned();
    }
    let board = tree.blackboard();
    if !board.keys().contains(&"r") {
        return "unset".to_owned();
    }
    board.value_text("r").unwrap_or_else(|| "unset".to_owned())
}

#[test]
fn random_expressions_evaluate_as_in_behaviortree_cpp() {
    let python = test_support::pyvenv::python_with(&["behaviortreepy==0.1.4"])
        .unwrap_or_else(|e| panic!("{e}"));
    let mut generator = Gen(0x5eed_2026);
    let scripts: Vec<String> = (0..2000)
        .map(|_| format!("{PRELUDE}r := {}", generator.expr(2)))
        .collect();
    let reference = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scripting/btcpp_eval.py");
    let mut child = Command::new(python)
        .arg(reference)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("the reference evaluator starts");
    let mut input = child.stdin.take().expect("stdin is piped");
    for script in &scripts {
        writeln!(input, "{script}").expect("the reference reads its input");
    }
    drop(input);
    let output = child.wait_with_output().expect("the reference finishes");
    assert!(output.status.success(), "the reference evaluator failed");
    let expected = String::from_utf8(output.stdout).expect("utf-8 output");
    let expected: Vec<&str> = expected.lines().collect();
    assert_eq!(expected.len(), scripts.len(), "one result per script");
    let mut mismatches = Vec::new();
    let mut values = 0;
    for (script, want) in scripts.iter().zip(expected) {
        let got = ours(script);
        if got != "error" {
            values += 1;
        }
        if got != want {
            mismatches.push(format!(
                "{script}\n  BehaviorTree.CPP: {want}\n  classical_bt:     {got}"
            ));
        }
    }
    assert!(
        mismatches.is_empty(),
        "{} of {} scripts differ:\n{}",
        mismatches.len(),
        scripts.len(),
        mismatches.join("\n")
    );
    assert!(
        values >= scripts.len() / 4,
        "too few scripts produced a value: {values}"
    );
}

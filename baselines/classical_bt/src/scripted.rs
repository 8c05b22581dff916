//! Scripted test leaves, `TestAction` and `TestCondition`, whose results follow a list
//! given in the XML; they record every tick and halt. Used by `harness bt trace` and by
//! conformance tests against BehaviorTree.CPP.

use std::cell::RefCell;
use std::collections::HashSet;
use std::fmt::Write;
use std::rc::Rc;

use crate::context::TickCtx;
use crate::error::BtError;
use crate::factory::{BuildArgs, Factory, NodeModel};
use crate::node::{NodeKind, TreeNode};
use crate::ports::input_port;
use crate::status::Status;
use crate::tree::Tree;

/// One thing a scripted leaf did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ScriptEvent {
    /// Ticked, returning the status.
    Tick(Rc<str>, Status),
    /// Halted while Running.
    Halt(Rc<str>),
}

/// The events of all scripted leaves of a tree, in the order they happened.
pub type ScriptLog = Rc<RefCell<Vec<ScriptEvent>>>;

struct Scripted {
    name: Rc<str>,
    outcomes: Vec<Status>,
    next: usize,
    log: ScriptLog,
}

impl Scripted {
    fn build(args: &BuildArgs<'_>, log: &ScriptLog, allowed: &str) -> Result<Self, String> {
        let name = args
            .name
            .filter(|n| !n.is_empty())
            .ok_or("a scripted leaf needs a `name`")?;
        let text = args
            .attribute("outcomes")
            .ok_or("a scripted leaf needs `outcomes`")?;
        let outcomes = text
            .split(',')
            .map(|letter| match letter.trim() {
                "S" => Ok(Status::Success),
                "F" => Ok(Status::Failure),
                "K" => Ok(Status::Skipped),
                "R" if allowed.contains('R') => Ok(Status::Running),
                other => Err(format!(
                    "bad outcome `{other}` in `{text}` (expected one of {allowed})"
                )),
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            name: name.into(),
            outcomes,
            next: 0,
            log: log.clone(),
        })
    }
}

impl TreeNode for Scripted {
    fn tick(&mut self, _: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let status = self.outcomes[self.next.min(self.outcomes.len() - 1)];
        self.next += 1;
        self.log
            .borrow_mut()
            .push(ScriptEvent::Tick(self.name.clone(), status));
        Ok(status)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.log
            .borrow_mut()
            .push(ScriptEvent::Halt(self.name.clone()));
    }
}

/// Registers `TestAction` (outcomes from `S`, `F`, `R`, `K` for skipped) and
/// `TestCondition` (`S`, `F`, `K`),
/// both logging to `log`. Each tick consumes the next outcome; after the last one, the last
/// repeats; a halt does not rewind the list.
pub fn register_scripted_leaves(factory: &mut Factory, log: &ScriptLog) {
    let ports = || vec![input_port::<String>("outcomes").described("comma list of S, F, R")];
    let action_log = log.clone();
    factory.register(
        NodeModel::new("TestAction", NodeKind::Action, ports()),
        move |args| Ok(Box::new(Scripted::build(args, &action_log, "S, F, R, K")?)),
    );
    let condition_log = log.clone();
    factory.register(
        NodeModel::new("TestCondition", NodeKind::Condition, ports()),
        move |args| Ok(Box::new(Scripted::build(args, &condition_log, "S, F, K")?)),
    );
}

/// Checks that no two scripted leaves of `tree` share a name; returns the duplicate.
pub fn duplicate_scripted_name(tree: &Tree) -> Option<String> {
    let mut seen = HashSet::new();
    tree.nodes()
        .iter()
        .filter(|n| n.node_type == "TestAction" || n.node_type == "TestCondition")
        .find(|n| !seen.insert(n.name.as_str()))
        .map(|n| n.name.clone())
}

/// One line of a trace: `tick K: EVENTS -> STATUS`, with events `NAME:S|F|R|K` for ticks and
/// `~NAME` for halts, as `harness bt trace` and the BehaviorTree.CPP trace generator
/// (`tests/conformance/btcpp_trace.py`) print.
pub fn trace_line(k: usize, events: &[ScriptEvent], status: Status) -> String {
    let mut line = format!("tick {k}:");
    for event in events {
        match event {
            ScriptEvent::Tick(name, s) => {
                let letter = match s {
                    Status::Success => 'S',
                    Status::Failure => 'F',
                    Status::Skipped => 'K',
                    Status::Running | Status::Idle => 'R',
                };
                let _ = write!(line, " {name}:{letter}");
            }
            ScriptEvent::Halt(name) => {
                let _ = write!(line, " ~{name}");
            }
        }
    }
    let _ = write!(line, " -> {status}");
    line
}

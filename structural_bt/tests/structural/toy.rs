//! Toy sensors, planners and actors that log what they do, shared by the integration
//! tests.

use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;

use classical_bt::{StatusChange, Tree};
use structural_bt::{Act, Actor, Planner, Sensor, SequentialPlan};

/// What the toy parts did, in order.
pub type Log = Rc<RefCell<Vec<String>>>;

pub fn log() -> Log {
    Rc::default()
}

pub fn entries(log: &Log) -> Vec<String> {
    log.borrow().clone()
}

/// Records `path -> status` of every status change of `tree`.
pub fn record_changes(tree: &mut Tree) -> Log {
    let changes = log();
    let sink = changes.clone();
    tree.set_observer(move |c: &StatusChange<'_>| {
        sink.borrow_mut().push(format!("{} {}", c.path, c.current));
    });
    changes
}

/// Returns the scripted results in turn (the last one for ever), logging `sense <input>`.
pub struct Scripted<I, O> {
    pub log: Log,
    pub script: Rc<RefCell<VecDeque<Result<O, String>>>>,
    pub input: std::marker::PhantomData<fn(&I)>,
}

pub fn scripted<I, O: Clone>(log: &Log, script: Vec<Result<O, String>>) -> Scripted<I, O> {
    Scripted {
        log: log.clone(),
        script: Rc::new(RefCell::new(script.into())),
        input: std::marker::PhantomData,
    }
}

impl<I: std::fmt::Debug + 'static, O: Clone + 'static> Sensor for Scripted<I, O> {
    type Input = I;
    type Output = O;

    fn sense(&mut self, input: &I) -> Result<O, String> {
        self.log.borrow_mut().push(format!("sense {input:?}"));
        let mut script = self.script.borrow_mut();
        if script.len() > 1 {
            script.pop_front().expect("non-empty")
        } else {
            script.front().cloned().expect("a script has a result")
        }
    }
}

/// Plans the operators named in the problem (or fails on an empty problem), logging
/// `plan`.
pub struct ListPlanner {
    pub log: Log,
}

impl Planner for ListPlanner {
    type Problem = Vec<String>;
    type Plan = SequentialPlan<String>;

    fn plan(&mut self, problem: &Vec<String>) -> Result<Self::Plan, String> {
        self.log.borrow_mut().push("plan".to_owned());
        if problem.is_empty() {
            return Err("nothing to do".to_owned());
        }
        Ok(SequentialPlan::new(problem.clone()))
    }
}

/// Takes `ticks` ticks per operator (Running before), logging `start`, `resume` and
/// `halt`; an operator named `fail` fails.
pub struct Timed {
    pub log: Log,
    pub ticks: usize,
    pub done: usize,
}

pub fn timed(log: &Log, ticks: usize) -> Timed {
    Timed {
        log: log.clone(),
        ticks,
        done: 0,
    }
}

impl Timed {
    fn step(&mut self, operator: &str) -> Act {
        self.done += 1;
        if operator == "fail" {
            Act::Failure("it cannot".to_owned())
        } else if self.done >= self.ticks {
            Act::Success
        } else {
            Act::Running
        }
    }
}

impl Actor for Timed {
    type Operator = String;

    fn start(&mut self, operator: &String) -> Act {
        self.log.borrow_mut().push(format!("start {operator}"));
        self.done = 0;
        self.step(operator)
    }

    fn resume(&mut self, operator: &String) -> Act {
        self.log.borrow_mut().push(format!("resume {operator}"));
        self.step(operator)
    }

    fn halt(&mut self) {
        self.log.borrow_mut().push("halt".to_owned());
    }
}

/// Names as owned strings.
pub fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| (*s).to_owned()).collect()
}

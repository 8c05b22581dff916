//! Property tests: random trees of the control nodes and decorators over scripted leaves
//! behave exactly like a small reference interpreter of BehaviorTree.CPP's semantics
//! (written here, separately from the engine, as plain recursion over an owned tree), and
//! the halting invariants hold after every tick.

use std::collections::HashMap;

use classical_bt::scripted::{ScriptEvent, ScriptLog, register_scripted_leaves};
use classical_bt::{Factory, Status};
use proptest::prelude::*;

#[derive(Clone, Debug)]
enum Kind {
    Action(Vec<Status>),
    Condition(Vec<Status>),
    Sequence,
    ReactiveSequence,
    SequenceWithMemory,
    Fallback,
    ReactiveFallback,
    Parallel(i32, i32),
    ParallelAll(i32),
    IfThenElse,
    WhileDoElse,
    Inverter,
    ForceSuccess,
    ForceFailure,
    Retry(i32),
    Repeat(i32),
    KeepRunningUntilFailure,
}

#[derive(Clone, Debug)]
struct Spec {
    kind: Kind,
    children: Vec<Spec>,
}

fn letters(v: &[Status]) -> String {
    v.iter()
        .map(|s| match s {
            Status::Success => "S",
            Status::Failure => "F",
            _ => "R",
        })
        .collect::<Vec<_>>()
        .join(",")
}

fn to_xml(spec: &Spec, next: &mut usize, out: &mut String) {
    let (tag, attrs) = match &spec.kind {
        Kind::Action(o) | Kind::Condition(o) => {
            *next += 1;
            let tag = if matches!(spec.kind, Kind::Action(_)) {
                "TestAction"
            } else {
                "TestCondition"
            };
            out.push_str(&format!(
                "<{tag} name=\"L{next}\" outcomes=\"{}\"/>",
                letters(o)
            ));
            return;
        }
        Kind::Sequence => ("Sequence", String::new()),
        Kind::ReactiveSequence => ("ReactiveSequence", String::new()),
        Kind::SequenceWithMemory => ("SequenceWithMemory", String::new()),
        Kind::Fallback => ("Fallback", String::new()),
        Kind::ReactiveFallback => ("ReactiveFallback", String::new()),
        Kind::Parallel(s, f) => (
            "Parallel",
            format!(" success_count=\"{s}\" failure_count=\"{f}\""),
        ),
        Kind::ParallelAll(m) => ("ParallelAll", format!(" max_failures=\"{m}\"")),
        Kind::IfThenElse => ("IfThenElse", String::new()),
        Kind::WhileDoElse => ("WhileDoElse", String::new()),
        Kind::Inverter => ("Inverter", String::new()),
        Kind::ForceSuccess => ("ForceSuccess", String::new()),
        Kind::ForceFailure => ("ForceFailure", String::new()),
        Kind::Retry(n) => ("RetryUntilSuccessful", format!(" num_attempts=\"{n}\"")),
        Kind::Repeat(n) => ("Repeat", format!(" num_cycles=\"{n}\"")),
        Kind::KeepRunningUntilFailure => ("KeepRunningUntilFailure", String::new()),
    };
    out.push_str(&format!("<{tag}{attrs}>"));
    for c in &spec.children {
        to_xml(c, next, out);
    }
    out.push_str(&format!("</{tag}>"));
}

// ----- the reference interpreter -----

thread_local! {
    /// Set by a node that finished a step synchronously and wants the root ticked again.
    static WAKE_UP: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

#[derive(Debug)]
struct RNode {
    kind: Kind,
    name: String,
    children: Vec<RNode>,
    status: Status,
    index: usize,
    done: Vec<bool>,
    successes: usize,
    failures: usize,
    count: i32,
    script_pos: usize,
}

fn build(spec: &Spec, next: &mut usize) -> RNode {
    let name = if matches!(spec.kind, Kind::Action(_) | Kind::Condition(_)) {
        *next += 1;
        format!("L{next}")
    } else {
        String::new()
    };
    let children: Vec<RNode> = spec.children.iter().map(|c| build(c, next)).collect();
    RNode {
        kind: spec.kind.clone(),
        name,
        done: vec![false; children.len()],
        children,
        status: Status::Idle,
        index: 0,
        successes: 0,
        failures: 0,
        count: 0,
        script_pos: 0,
    }
}

fn resolve(count: i32, n: usize) -> usize {
    if count < 0 {
        (n as i32 + count + 1).max(0) as usize
    } else {
        count as usize
    }
}

impl RNode {
    fn reset_children(&mut self, log: &mut Vec<String>) {
        for c in &mut self.children {
            c.halt(log);
        }
    }

    fn halt(&mut self, log: &mut Vec<String>) {
        if self.status == Status::Running {
            self.reset_children(log);
            if matches!(self.kind, Kind::Action(_)) {
                log.push(format!("~{}", self.name));
            }
            if !matches!(self.kind, Kind::SequenceWithMemory) {
                self.index = 0;
            }
            self.done.iter_mut().for_each(|d| *d = false);
            self.successes = 0;
            self.failures = 0;
            self.count = 0;
        }
        self.status = Status::Idle;
    }

    fn tick(&mut self, log: &mut Vec<String>) -> Status {
        let s = self.step(log);
        self.status = s;
        s
    }

    fn step(&mut self, log: &mut Vec<String>) -> Status {
        use Status::*;
        let n = self.children.len();
        match self.kind.clone() {
            Kind::Action(o) | Kind::Condition(o) => {
                let s = o[self.script_pos.min(o.len() - 1)];
                self.script_pos += 1;
                let l = match s {
                    Success => "S",
                    Failure => "F",
                    _ => "R",
                };
                log.push(format!("{}:{l}", self.name));
                s
            }
            Kind::Sequence | Kind::Fallback | Kind::SequenceWithMemory => {
                let (stop_on, final_status) = match self.kind {
                    Kind::Fallback => (Success, Failure),
                    _ => (Failure, Success),
                };
                while self.index < n {
                    let previous = self.children[self.index].status;
                    let s = self.children[self.index].tick(log);
                    if s == Running {
                        return Running;
                    }
                    if s == stop_on {
                        if matches!(self.kind, Kind::SequenceWithMemory) {
                            for j in self.index..n {
                                self.children[j].halt(log);
                            }
                        } else {
                            self.reset_children(log);
                            self.index = 0;
                        }
                        return stop_on;
                    }
                    self.index += 1;
                    if matches!(self.kind, Kind::SequenceWithMemory)
                        && previous == Idle
                        && self.index < n
                    {
                        WAKE_UP.set(true);
                        return Running;
                    }
                }
                self.reset_children(log);
                self.index = 0;
                final_status
            }
            Kind::ReactiveSequence | Kind::ReactiveFallback => {
                let (stop_on, final_status) = match self.kind {
                    Kind::ReactiveFallback => (Success, Failure),
                    _ => (Failure, Success),
                };
                for i in 0..n {
                    let s = self.children[i].tick(log);
                    if s == Running {
                        for j in (0..n).filter(|&j| j != i) {
                            self.children[j].halt(log);
                        }
                        return Running;
                    }
                    if s == stop_on {
                        self.reset_children(log);
                        return stop_on;
                    }
                }
                self.reset_children(log);
                final_status
            }
            Kind::Parallel(sc, fc) => {
                let need_s = resolve(sc, n);
                let need_f = resolve(fc, n);
                for i in 0..n {
                    if !self.done[i] {
                        match self.children[i].tick(log) {
                            Success => {
                                self.done[i] = true;
                                self.successes += 1;
                            }
                            Failure => {
                                self.done[i] = true;
                                self.failures += 1;
                            }
                            _ => {}
                        }
                    }
                    let decided = if self.successes >= need_s {
                        Some(Success)
                    } else if n - self.failures < need_s || self.failures == need_f {
                        Some(Failure)
                    } else {
                        None
                    };
                    if let Some(d) = decided {
                        self.done.iter_mut().for_each(|d| *d = false);
                        self.successes = 0;
                        self.failures = 0;
                        self.reset_children(log);
                        return d;
                    }
                }
                Running
            }
            Kind::ParallelAll(m) => {
                let max = resolve(m, n);
                for i in 0..n {
                    if !self.done[i] {
                        match self.children[i].tick(log) {
                            Success => self.done[i] = true,
                            Failure => {
                                self.done[i] = true;
                                self.failures += 1;
                            }
                            _ => {}
                        }
                    }
                }
                if self.done.iter().all(|d| *d) {
                    self.reset_children(log);
                    self.done.iter_mut().for_each(|d| *d = false);
                    let f = self.failures >= max;
                    self.failures = 0;
                    if f { Failure } else { Success }
                } else {
                    Running
                }
            }
            Kind::IfThenElse => {
                if self.index == 0 {
                    match self.children[0].tick(log) {
                        Success => self.index = 1,
                        Failure if n == 3 => self.index = 2,
                        s => return s,
                    }
                }
                let s = self.children[self.index].tick(log);
                if s != Running {
                    self.reset_children(log);
                    self.index = 0;
                }
                s
            }
            Kind::WhileDoElse => {
                let c = self.children[0].tick(log);
                let s = match c {
                    Running => return Running,
                    Success => {
                        if n == 3 {
                            self.children[2].halt(log);
                        }
                        self.children[1].tick(log)
                    }
                    _ if n == 3 => {
                        self.children[1].halt(log);
                        self.children[2].tick(log)
                    }
                    _ => Failure,
                };
                if s != Running {
                    self.reset_children(log);
                }
                s
            }
            Kind::Inverter | Kind::ForceSuccess | Kind::ForceFailure => {
                let s = self.children[0].tick(log);
                if s == Running {
                    return Running;
                }
                self.reset_children(log);
                match (&self.kind, s) {
                    (Kind::Inverter, Success) => Failure,
                    (Kind::Inverter, _) => Success,
                    (Kind::ForceSuccess, _) => Success,
                    _ => Failure,
                }
            }
            Kind::KeepRunningUntilFailure => match self.children[0].tick(log) {
                Running => Running,
                s => {
                    self.reset_children(log);
                    if s == Success { Running } else { Failure }
                }
            },
            Kind::Retry(max) | Kind::Repeat(max) => {
                let retry = matches!(self.kind, Kind::Retry(_));
                let (again_on, stop_on) = if retry {
                    (Failure, Success)
                } else {
                    (Success, Failure)
                };
                while self.count < max {
                    let previous = self.children[0].status;
                    let s = self.children[0].tick(log);
                    if s == Running {
                        return Running;
                    }
                    self.reset_children(log);
                    if s == stop_on {
                        self.count = 0;
                        return stop_on;
                    }
                    debug_assert_eq!(s, again_on);
                    self.count += 1;
                    if previous == Idle && self.count < max {
                        WAKE_UP.set(true);
                        return Running;
                    }
                }
                self.count = 0;
                again_on
            }
        }
    }
}

// ----- random trees -----

fn outcomes(allow_running: bool) -> impl Strategy<Value = Vec<Status>> {
    let letter = if allow_running {
        prop_oneof![
            Just(Status::Success),
            Just(Status::Failure),
            Just(Status::Running)
        ]
        .boxed()
    } else {
        prop_oneof![Just(Status::Success), Just(Status::Failure)].boxed()
    };
    prop::collection::vec(letter, 1..5)
}

fn tree() -> impl Strategy<Value = Spec> {
    let leaf = prop_oneof![
        outcomes(true).prop_map(|o| Spec {
            kind: Kind::Action(o),
            children: vec![]
        }),
        outcomes(false).prop_map(|o| Spec {
            kind: Kind::Condition(o),
            children: vec![]
        }),
    ];
    leaf.prop_recursive(4, 40, 4, |inner| {
        let many = prop::collection::vec(inner.clone(), 1..5);
        let two_or_three = prop::collection::vec(inner.clone(), 2..4);
        let one = inner.prop_map(|c| vec![c]);
        prop_oneof![
            (
                prop_oneof![
                    Just(Kind::Sequence),
                    Just(Kind::ReactiveSequence),
                    Just(Kind::SequenceWithMemory),
                    Just(Kind::Fallback),
                    Just(Kind::ReactiveFallback),
                ],
                many.clone()
            )
                .prop_map(|(kind, children)| Spec { kind, children }),
            (many.clone(), any::<u8>(), any::<u8>()).prop_map(|(children, a, b)| {
                let n = children.len() as i32;
                let pick = |x: u8| (x as i32 % (n + 2)) - 1;
                Spec {
                    kind: Kind::Parallel(pick(a), pick(b)),
                    children,
                }
            }),
            (many, any::<u8>()).prop_map(|(children, a)| {
                let n = children.len() as i32;
                Spec {
                    kind: Kind::ParallelAll((a as i32 % (n + 2)) - 1),
                    children,
                }
            }),
            (
                prop_oneof![Just(Kind::IfThenElse), Just(Kind::WhileDoElse)],
                two_or_three
            )
                .prop_map(|(kind, children)| Spec { kind, children }),
            (
                prop_oneof![
                    Just(Kind::Inverter),
                    Just(Kind::ForceSuccess),
                    Just(Kind::ForceFailure),
                    Just(Kind::KeepRunningUntilFailure),
                    (1..4i32).prop_map(Kind::Retry),
                    (1..4i32).prop_map(Kind::Repeat),
                ],
                one
            )
                .prop_map(|(kind, children)| Spec { kind, children }),
        ]
    })
}

fn event_text(e: &ScriptEvent) -> String {
    match e {
        ScriptEvent::Tick(n, s) => {
            let l = match s {
                Status::Success => "S",
                Status::Failure => "F",
                _ => "R",
            };
            format!("{n}:{l}")
        }
        ScriptEvent::Halt(n) => format!("~{n}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn engine_matches_reference_and_keeps_halting_invariants(spec in tree()) {
        let mut body = String::new();
        to_xml(&spec, &mut 0, &mut body);
        let xml = format!("<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">{body}</BehaviorTree></root>");
        let log = ScriptLog::default();
        let mut factory = Factory::new();
        register_scripted_leaves(&mut factory, &log);
        let mut tree = factory.build_from_xml(&xml, "random").unwrap();
        let mut reference = build(&spec, &mut 0);
        let mut running_leaves: HashMap<String, bool> = HashMap::new();
        // A new tree has no wake-up pending (the flag is shared by all cases of this thread).
        WAKE_UP.set(false);
        for tick in 1..=12 {
            log.borrow_mut().clear();
            let got = tree.tick_once().unwrap();
            let mut expected_log = Vec::new();
            // A wake-up left over from a tick that did not end Running is kept, as in
            // BehaviorTree.CPP.
            let mut expected = reference.tick(&mut expected_log);
            while expected == Status::Running && WAKE_UP.replace(false) {
                expected = reference.tick(&mut expected_log);
            }
            if expected.is_completed() {
                reference.status = Status::Idle;
            }
            let got_log: Vec<String> = log.borrow().iter().map(event_text).collect();
            prop_assert_eq!(&got_log, &expected_log, "tick {} of {}", tick, xml);
            prop_assert_eq!(got, expected, "tick {} of {}", tick, xml);
            // Nothing is halted twice: a halt must follow a Running tick of that leaf.
            for e in log.borrow().iter() {
                match e {
                    ScriptEvent::Tick(n, s) => {
                        running_leaves.insert(n.to_string(), *s == Status::Running);
                    }
                    ScriptEvent::Halt(n) => {
                        let was_running = running_leaves.insert(n.to_string(), false);
                        prop_assert_eq!(was_running, Some(true), "{} halted while not running", n);
                    }
                }
            }
            // No running node is left under an ancestor that stopped.
            for info in tree.nodes() {
                if tree.node_status(info.uid) == Status::Running
                    && let Some(p) = info.parent
                {
                    prop_assert_eq!(tree.node_status(p), Status::Running, "{} in {}", info.path, xml);
                }
            }
        }
        tree.halt();
        for info in tree.nodes() {
            prop_assert_eq!(tree.node_status(info.uid), Status::Idle);
        }
    }
}

//! Halting, the observer hook, stateful actions, and the timing nodes on a manual clock.

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use classical_bt::{BtError, Factory, ManualClock, StatefulAction, Status, TickCtx, input_port};

#[derive(Default)]
struct Counts {
    started: u32,
    ticked: u32,
    halted: u32,
}

struct Work {
    counts: Rc<RefCell<Counts>>,
    remaining: u32,
}

impl StatefulAction for Work {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.counts.borrow_mut().started += 1;
        self.remaining = ctx.input::<u32>("ticks")?;
        self.on_running(ctx)
    }

    fn on_running(&mut self, _: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.counts.borrow_mut().ticked += 1;
        if self.remaining == 0 {
            return Ok(Status::Success);
        }
        self.remaining -= 1;
        Ok(Status::Running)
    }

    fn on_halted(&mut self, _: &mut TickCtx<'_>) {
        self.counts.borrow_mut().halted += 1;
    }
}

fn factory(counts: &Rc<RefCell<Counts>>, clock: &ManualClock) -> Factory {
    let mut f = Factory::new();
    f.set_clock(Rc::new(clock.clone()));
    let c = counts.clone();
    f.register_stateful_action("Work", vec![input_port::<u32>("ticks")], move || Work {
        counts: c.clone(),
        remaining: 0,
    });
    f
}

fn wrap(body: &str) -> String {
    format!("<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">{body}</BehaviorTree></root>")
}

#[test]
fn halting_a_tree_halts_each_running_action_once() {
    let counts = Rc::new(RefCell::new(Counts::default()));
    let f = factory(&counts, &ManualClock::new());
    let xml = wrap(
        "<Parallel success_count=\"-1\"><Sequence><Work ticks=\"5\"/></Sequence><Work ticks=\"9\"/><AlwaysSuccess/></Parallel>",
    );
    let mut tree = f.build_from_xml(&xml, "t").unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    tree.halt();
    assert_eq!(counts.borrow().halted, 2);
    assert!((0..tree.len()).all(|uid| tree.node_status(uid) == Status::Idle));
    tree.halt();
    assert_eq!(counts.borrow().halted, 2, "a second halt halts nothing");
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    assert_eq!(counts.borrow().started, 4, "a halted action starts afresh");
}

#[test]
fn observer_sees_every_status_change_with_uid_and_path() {
    let counts = Rc::new(RefCell::new(Counts::default()));
    let f = factory(&counts, &ManualClock::new());
    let mut tree = f
        .build_from_xml(
            &wrap("<Sequence name=\"s\"><Work ticks=\"1\"/></Sequence>"),
            "t",
        )
        .unwrap();
    let seen = Rc::new(RefCell::new(Vec::new()));
    let sink = seen.clone();
    tree.set_observer(move |c| {
        sink.borrow_mut()
            .push((c.uid, c.path.to_owned(), c.previous, c.current));
    });
    tree.tick_once().unwrap();
    tree.tick_once().unwrap();
    use Status::*;
    let expected = vec![
        (1, "s/Work".to_owned(), Idle, Running),
        (0, "s".to_owned(), Idle, Running),
        (1, "s/Work".to_owned(), Running, Success),
        (1, "s/Work".to_owned(), Success, Idle),
        (0, "s".to_owned(), Running, Success),
        (0, "s".to_owned(), Success, Idle),
    ];
    assert_eq!(*seen.borrow(), expected);
}

#[test]
fn timeout_halts_a_slow_child_on_the_virtual_clock() {
    let counts = Rc::new(RefCell::new(Counts::default()));
    let clock = ManualClock::new();
    let f = factory(&counts, &clock);
    let mut tree = f
        .build_from_xml(
            &wrap("<Timeout msec=\"250\"><Work ticks=\"100\"/></Timeout>"),
            "t",
        )
        .unwrap();
    let mut statuses = Vec::new();
    for _ in 0..4 {
        statuses.push(tree.tick_once().unwrap());
        clock.advance(Duration::from_millis(100));
    }
    use Status::*;
    assert_eq!(statuses, vec![Running, Running, Running, Failure]);
    assert_eq!(counts.borrow().halted, 1);
    assert_eq!(
        tree.tick_once().unwrap(),
        Running,
        "a new run restarts the timer"
    );
    let mut fast = f
        .build_from_xml(
            &wrap("<Timeout msec=\"250\"><Work ticks=\"1\"/></Timeout>"),
            "t",
        )
        .unwrap();
    assert_eq!(fast.tick_once().unwrap(), Running);
    assert_eq!(fast.tick_once().unwrap(), Success);
}

#[test]
fn delay_waits_before_ticking_its_child() {
    let counts = Rc::new(RefCell::new(Counts::default()));
    let clock = ManualClock::new();
    let f = factory(&counts, &clock);
    let mut tree = f
        .build_from_xml(
            &wrap("<Delay delay_msec=\"300\"><Work ticks=\"0\"/></Delay>"),
            "t",
        )
        .unwrap();
    let mut statuses = Vec::new();
    for _ in 0..5 {
        statuses.push(tree.tick_once().unwrap());
        clock.advance(Duration::from_millis(100));
    }
    use Status::*;
    assert_eq!(statuses, vec![Running, Running, Running, Success, Running]);
    assert_eq!(counts.borrow().started, 1);
}

#[test]
fn sleep_runs_for_its_time_on_the_injected_clock_and_halting_cancels_it() {
    let counts = Rc::new(RefCell::new(Counts::default()));
    let clock = ManualClock::new();
    let f = factory(&counts, &clock);
    let body = "<Sequence><Sleep msec=\"250\"/><Work ticks=\"0\"/></Sequence>";
    let mut tree = f.build_from_xml(&wrap(body), "t").unwrap();
    let mut statuses = Vec::new();
    for _ in 0..5 {
        statuses.push(tree.tick_once().unwrap());
        clock.advance(Duration::from_millis(100));
    }
    use Status::*;
    assert_eq!(statuses, vec![Running, Running, Running, Success, Running]);
    assert_eq!(
        counts.borrow().started,
        1,
        "the action ran once, after 300 ms"
    );
    tree.halt();
    clock.advance(Duration::from_millis(1000));
    assert_eq!(
        tree.tick_once().unwrap(),
        Running,
        "a halted Sleep starts over"
    );

    let mut zero = f.build_from_xml(&wrap("<Sleep msec=\"0\"/>"), "t").unwrap();
    assert_eq!(zero.tick_once().unwrap(), Success);
    let status = tree.tick_while_running(Duration::from_millis(40)).unwrap();
    assert_eq!(status, Success);
    assert_eq!(
        classical_bt::Clock::now(&clock),
        Duration::from_millis(1780),
        "tick_while_running slept until the 250 ms had passed"
    );
}

#[test]
fn tick_while_running_sleeps_on_the_injected_clock() {
    let counts = Rc::new(RefCell::new(Counts::default()));
    let clock = ManualClock::new();
    let f = factory(&counts, &clock);
    let mut tree = f.build_from_xml(&wrap("<Work ticks=\"3\"/>"), "t").unwrap();
    let status = tree.tick_while_running(Duration::from_millis(50)).unwrap();
    assert_eq!(status, Status::Success);
    assert_eq!(counts.borrow().ticked, 4);
    assert_eq!(classical_bt::Clock::now(&clock), Duration::from_millis(150));
}

#[test]
fn finished_tree_starts_over_on_the_next_tick() {
    let counts = Rc::new(RefCell::new(Counts::default()));
    let f = factory(&counts, &ManualClock::new());
    let mut tree = f
        .build_from_xml(
            &wrap("<Sequence><Work ticks=\"0\"/><Work ticks=\"0\"/></Sequence>"),
            "t",
        )
        .unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    assert_eq!(tree.status(), Status::Idle);
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    assert_eq!(counts.borrow().started, 4);
}

#[test]
fn a_synchronous_action_returning_running_is_an_error() {
    let mut f = Factory::new();
    f.register_simple_action("Bad", vec![], |_| Ok(Status::Running));
    let mut tree = f.build_from_xml(&wrap("<Bad/>"), "t").unwrap();
    let err = tree.tick_once().unwrap_err();
    assert!(err.to_string().contains("RUNNING"), "{err}");
}

#[test]
fn parallel_threshold_above_children_is_an_error() {
    let mut tree = Factory::new()
        .build_from_xml(
            &wrap("<Parallel success_count=\"3\"><AlwaysSuccess/><AlwaysSuccess/></Parallel>"),
            "t",
        )
        .unwrap();
    let err = tree.tick_once().unwrap_err();
    assert!(err.to_string().contains("thresholds"), "{err}");
}

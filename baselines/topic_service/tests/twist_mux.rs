//! The velocity-command multiplexer: in process, priorities, timeouts, locks, its
//! parameters, the forwarding of an input with the priority from its callback, and a last
//! command per instant that does not depend on the order of the callbacks; over DDS, on
//! loopback inside a private network namespace, the same selection.

mod common;

use std::cell::{Cell, RefCell};
use std::rc::Rc;
use std::time::Duration;

use topic_service::msg::builtin_interfaces::Time;
use topic_service::msg::geometry_msgs::Twist;
use topic_service::msg::rosgraph_msgs::Clock;
use topic_service::msg::std_msgs::Bool;
use topic_service::{
    DdsOptions, Executor, NodeOptions, ParameterValue, Publisher, Qos, Subscription, Transport,
    TwistMux,
};

/// Generous bound on discovery and delivery on loopback.
const WAIT: Duration = Duration::from_secs(30);

/// twist_mux's example configuration, cut down: navigation below the joystick, and a pause
/// lock at the joystick's priority; the output ticks at 10 Hz.
fn parameters() -> Vec<(&'static str, ParameterValue)> {
    vec![
        ("topics.navigation.topic", "nav_vel".into()),
        ("topics.navigation.timeout", 0.5.into()),
        ("topics.navigation.priority", 10_i64.into()),
        ("topics.joystick.topic", "joy_vel".into()),
        ("topics.joystick.timeout", 0.5.into()),
        ("topics.joystick.priority", 100_i64.into()),
        ("locks.pause.topic", "pause_navigation".into()),
        ("locks.pause.timeout", 0.0.into()),
        ("locks.pause.priority", 100_i64.into()),
        ("publish_rate", 10.0.into()),
    ]
}

/// The mux with publishers on its inputs, its output recorded with the simulated time at
/// which it went out, and simulated time.
struct Bench {
    executor: Executor,
    clock: Publisher<Clock>,
    nav: Publisher<Twist>,
    joy: Publisher<Twist>,
    pause: Publisher<Bool>,
    out: Rc<RefCell<Vec<(i64, f64)>>>,
    mux: TwistMux,
    now_ms: Rc<Cell<i64>>,
    _out: Subscription<Twist>,
}

fn bench(parameters: Vec<(&str, ParameterValue)>) -> Result<Bench, topic_service::Error> {
    let executor = Executor::new(Transport::InProcess);
    let options = parameters
        .into_iter()
        .fold(NodeOptions::new(), |o, (k, v)| o.parameter_override(k, v));
    let mux = TwistMux::new(&executor.create_node_with_options("twist_mux", options)?)?;
    let sim = executor.create_node_with_options("sim", NodeOptions::new().use_sim_time(false))?;
    let drivers = executor.create_node("drivers")?;
    let out = Rc::new(RefCell::new(Vec::new()));
    let now_ms = Rc::new(Cell::new(0));
    let (sink, at) = (out.clone(), now_ms.clone());
    let out_sub =
        drivers.create_subscription("cmd_vel_out", Qos::default(), move |m: &Twist| {
            sink.borrow_mut().push((at.get(), m.linear.x))
        })?;
    Ok(Bench {
        clock: sim.create_publisher("/clock", Qos::clock())?,
        nav: drivers.create_publisher("nav_vel", Qos::default())?,
        joy: drivers.create_publisher("joy_vel", Qos::default())?,
        pause: drivers.create_publisher("pause_navigation", Qos::default())?,
        executor,
        out,
        mux,
        now_ms,
        _out: out_sub,
    })
}

impl Bench {
    /// Lets `ms` of simulated time pass in steps of 10 ms.
    fn advance(&mut self, ms: i64) {
        for _ in 0..ms / 10 {
            self.now_ms.set(self.now_ms.get() + 10);
            let clock = Time::from_nanos(self.now_ms.get() * 1_000_000);
            self.clock.publish(&Clock { clock }).unwrap();
            self.executor.spin_some(100).unwrap();
        }
    }

    fn drive(&self, publisher: &Publisher<Twist>, v: f64) {
        publisher.publish(&Twist::planar(v, 0.0)).unwrap();
        self.executor.spin_some(100).unwrap();
    }

    /// The commands that went out since the last call, with the simulated time (ms) of each.
    fn outputs(&self) -> Vec<(i64, f64)> {
        std::mem::take(&mut self.out.borrow_mut())
    }

    /// The commands that went out since the last call, without their times.
    fn commands(&self) -> Vec<f64> {
        self.outputs().into_iter().map(|(_, v)| v).collect()
    }
}

#[test]
fn the_freshest_input_of_highest_priority_wins_until_it_times_out() {
    let mut b = bench(parameters()).unwrap();
    b.advance(100);
    // nothing heard yet: a zero twist
    assert_eq!((b.outputs(), b.mux.selected()), (vec![(100, 0.0)], None));
    b.drive(&b.nav, 1.0);
    b.advance(100);
    assert_eq!(b.mux.selected().as_deref(), Some("navigation"));
    b.drive(&b.joy, 0.3);
    for _ in 0..6 {
        b.drive(&b.nav, 1.0);
        b.advance(100);
    }
    // navigation and then the joystick go out when heard, at 100 ms and 200 ms; the
    // joystick wins the ticks at 300..700 ms, and navigation, heard every 100 ms, is not
    // forwarded while it does; at 800 ms the joystick is older than 0.5 s
    let mut expected = vec![(100, 1.0), (200, 1.0), (200, 0.3)];
    expected.extend((300..=700).step_by(100).map(|t| (t, 0.3)));
    expected.push((800, 1.0));
    assert_eq!(b.outputs(), expected);
    b.advance(600);
    // navigation, last heard at 700 ms, has expired too from 1300 ms
    assert_eq!(b.commands(), [1.0, 1.0, 1.0, 1.0, 0.0, 0.0]);
}

#[test]
fn a_lock_masks_the_inputs_below_its_priority() {
    let mut b = bench(parameters()).unwrap();
    b.pause.publish(&Bool { data: true }).unwrap();
    b.drive(&b.nav, 1.0);
    b.advance(100);
    // navigation is masked: not forwarded, and a zero twist at the tick
    assert_eq!((b.outputs(), b.mux.selected()), (vec![(100, 0.0)], None));
    // the joystick has the lock's priority: it is not masked
    b.drive(&b.joy, 0.3);
    b.advance(100);
    assert_eq!(b.mux.selected().as_deref(), Some("joystick"));
    b.advance(500);
    b.pause.publish(&Bool { data: false }).unwrap();
    b.drive(&b.nav, 1.0);
    b.advance(100);
    // the joystick at 100 ms and at the ticks until 600 ms; released at 700 ms, navigation
    // is forwarded when heard then and wins the tick at 800 ms
    assert_eq!(b.commands(), [0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.0, 1.0, 1.0]);
}

#[test]
fn a_lock_with_a_timeout_engages_when_its_publisher_falls_silent() {
    let mut parameters = parameters();
    parameters.retain(|(k, _)| *k != "locks.pause.timeout");
    parameters.push(("locks.pause.timeout", 0.3.into()));
    let mut b = bench(parameters).unwrap();
    b.drive(&b.nav, 1.0);
    b.advance(100);
    // not heard yet: engaged
    assert_eq!(b.mux.selected(), None);
    for _ in 0..3 {
        b.pause.publish(&Bool { data: false }).unwrap();
        b.drive(&b.nav, 1.0);
        b.advance(100);
    }
    assert_eq!(b.mux.selected().as_deref(), Some("navigation"));
    for _ in 0..4 {
        b.drive(&b.nav, 1.0);
        b.advance(100);
    }
    // navigation is forwarded when heard at 100..600 ms and wins the ticks at 200..600 ms;
    // the lock, last heard at 300 ms, engages again from 700 ms: navigation heard then is
    // not forwarded
    let mut expected = vec![0.0];
    expected.extend([1.0; 11]);
    expected.extend([0.0, 0.0]);
    assert_eq!(b.commands(), expected);
}

#[test]
fn the_last_command_of_each_instant_does_not_depend_on_the_order_of_the_callbacks() {
    let mut runs = Vec::new();
    for joystick_first in [true, false] {
        let mut b = bench(parameters()).unwrap();
        let mut instants = Vec::new();
        for _ in 0..5 {
            let (first, second) = match joystick_first {
                true => ((&b.joy, 0.3), (&b.nav, 1.0)),
                false => ((&b.nav, 1.0), (&b.joy, 0.3)),
            };
            // both messages of an instant are delivered in one spin, in publication order
            for (publisher, v) in [first, second] {
                publisher.publish(&Twist::planar(v, 0.0)).unwrap();
            }
            b.executor.spin_some(100).unwrap();
            instants.push(b.commands());
            b.advance(100);
            instants.push(b.commands());
        }
        runs.push(instants);
    }
    // the joystick at every instant: forwarded when heard, then at each tick; navigation
    // goes out only at 0 ms when heard first, before the joystick was ever heard
    assert_eq!(runs[0], vec![vec![0.3]; 10]);
    let mut navigation_first = runs[0].clone();
    navigation_first[0] = vec![1.0, 0.3];
    assert_eq!(runs[1], navigation_first);
    let last = |run: &Vec<Vec<f64>>| run.iter().map(|i| i.last().copied()).collect::<Vec<_>>();
    assert_eq!(last(&runs[1]), last(&runs[0]));
}

#[test]
fn bad_parameters_are_errors_naming_the_parameter() {
    let mut missing = parameters();
    missing.retain(|(k, _)| *k != "topics.joystick.priority");
    let negative = [("topics.joystick.timeout", ParameterValue::from(-1.0))];
    let mut negative_timeout = parameters();
    negative_timeout.retain(|(k, _)| *k != "topics.joystick.timeout");
    negative_timeout.extend(negative);
    let mut wrong_type = parameters();
    wrong_type.retain(|(k, _)| *k != "topics.joystick.priority");
    wrong_type.push(("topics.joystick.priority", "high".into()));
    let mut no_rate = parameters();
    no_rate.retain(|(k, _)| *k != "publish_rate");
    no_rate.push(("publish_rate", 0.0.into()));
    for (parameters, named) in [
        (missing, "topics.joystick.priority is missing"),
        (
            negative_timeout,
            "topics.joystick.timeout must be at least 0 s",
        ),
        (wrong_type, "topics.joystick.priority has type integer"),
        (no_rate, "publish_rate must be above 0 Hz"),
    ] {
        let err = bench(parameters).err().expect("an error").to_string();
        assert!(err.contains(named), "{err}");
    }
}

#[test]
fn the_twist_mux_selects_by_priority_over_dds() {
    if !common::in_private_network("the_twist_mux_selects_by_priority_over_dds") {
        return;
    }
    let executor = Executor::new(Transport::Dds(DdsOptions::loopback(45)));
    let wall = || NodeOptions::new().use_sim_time(false);
    let options = parameters()
        .into_iter()
        .fold(wall(), |o, (k, v)| o.parameter_override(k, v));
    let mux = TwistMux::new(
        &executor
            .create_node_with_options("twist_mux", options)
            .unwrap(),
    )
    .unwrap();
    let drivers = executor
        .create_node_with_options("drivers", wall())
        .unwrap();
    let nav = drivers
        .create_publisher::<Twist>("nav_vel", Qos::default())
        .unwrap();
    let joy = drivers
        .create_publisher::<Twist>("joy_vel", Qos::default())
        .unwrap();
    let last = Rc::new(RefCell::new(None));
    let sink = Rc::clone(&last);
    let out = drivers
        .create_subscription("cmd_vel_out", Qos::default(), move |m: &Twist| {
            *sink.borrow_mut() = Some(m.linear.x)
        })
        .unwrap();
    nav.wait_for_subscriptions(1, WAIT).unwrap();
    joy.wait_for_subscriptions(1, WAIT).unwrap();
    out.wait_for_publishers(WAIT).unwrap();
    // navigation alone goes out; with the joystick talking too, the joystick's command
    let both = vec![(&nav, 1.0), (&joy, 0.3)];
    for (publishers, expected) in [(vec![(&nav, 1.0)], 1.0), (both, 0.3)] {
        let deadline = std::time::Instant::now() + WAIT;
        while *last.borrow() != Some(expected) && std::time::Instant::now() < deadline {
            for (publisher, v) in &publishers {
                publisher.publish(&Twist::planar(*v, 0.0)).unwrap();
            }
            executor.spin_for(Duration::from_millis(20)).unwrap();
        }
        assert_eq!(*last.borrow(), Some(expected));
    }
    assert_eq!(mux.selected().as_deref(), Some("joystick"));
}

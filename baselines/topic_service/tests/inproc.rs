//! The API over the deterministic in-process transport: ordering, QoS, services, timers on
//! simulated time, shutdown, parameters, the tap, and the errors.

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use topic_service::msg::builtin_interfaces::Time;
use topic_service::msg::example_interfaces::{AddTwoInts, AddTwoIntsRequest, AddTwoIntsResponse};
use topic_service::msg::geometry_msgs::Twist;
use topic_service::msg::rosgraph_msgs::Clock;
use topic_service::msg::std_msgs::String as RosString;
use topic_service::{Error, Executor, NodeOptions, Qos, Transport, cdr};

const WAIT: Duration = Duration::from_secs(1);

fn text(data: &str) -> RosString {
    RosString { data: data.into() }
}

type Log = Rc<RefCell<Vec<String>>>;

fn log() -> Log {
    Rc::new(RefCell::new(Vec::new()))
}

#[test]
fn callbacks_run_in_publication_order_across_topics_and_subscriptions() {
    let executor = Executor::new(Transport::InProcess);
    let node = executor.create_node("listener").unwrap();
    let heard = log();
    let mut subscriptions = Vec::new();
    for (topic, tag) in [("a", "first"), ("b", "second"), ("a", "third")] {
        let sink = Rc::clone(&heard);
        subscriptions.push(
            node.create_subscription(topic, Qos::default(), move |m: &RosString| {
                sink.borrow_mut().push(format!("{tag}:{}", m.data))
            })
            .unwrap(),
        );
    }
    let talker = executor.create_node("talker").unwrap();
    let a = talker
        .create_publisher::<RosString>("a", Qos::default())
        .unwrap();
    let b = talker
        .create_publisher::<RosString>("/b", Qos::default())
        .unwrap();
    a.publish(&text("1")).unwrap();
    b.publish(&text("2")).unwrap();
    a.publish(&text("3")).unwrap();
    assert_eq!(executor.spin_some(100).unwrap(), 5);
    assert_eq!(
        *heard.borrow(),
        ["first:1", "third:1", "second:2", "first:3", "third:3"]
    );
}

#[test]
fn a_callback_can_publish_and_its_messages_come_after_those_already_queued() {
    let executor = Executor::default();
    let relay = executor.create_node("relay").unwrap();
    let out = relay
        .create_publisher::<RosString>("out", Qos::default())
        .unwrap();
    let _relay_sub = relay
        .create_subscription("in", Qos::default(), move |m: &RosString| {
            out.publish(&text(&format!("relayed {}", m.data))).unwrap()
        })
        .unwrap();
    let heard = log();
    let sink = Rc::clone(&heard);
    let _in_sub = relay
        .create_subscription("in", Qos::default(), {
            let sink = Rc::clone(&heard);
            move |m: &RosString| sink.borrow_mut().push(format!("in {}", m.data))
        })
        .unwrap();
    let _out_sub = relay
        .create_subscription("out", Qos::default(), move |m: &RosString| {
            sink.borrow_mut().push(m.data.clone())
        })
        .unwrap();
    let input = relay
        .create_publisher::<RosString>("in", Qos::default())
        .unwrap();
    input.publish(&text("x")).unwrap();
    input.publish(&text("y")).unwrap();
    executor.spin_some(100).unwrap();
    assert_eq!(*heard.borrow(), ["in x", "in y", "relayed x", "relayed y"]);
}

#[test]
fn a_full_queue_keeps_the_newest_depth_messages() {
    let executor = Executor::default();
    let node = executor.create_node("n").unwrap();
    let heard = log();
    let sink = Rc::clone(&heard);
    let subscription = node
        .create_subscription("t", Qos::keep_last(3), move |m: &RosString| {
            sink.borrow_mut().push(m.data.clone())
        })
        .unwrap();
    let publisher = node
        .create_publisher::<RosString>("t", Qos::default())
        .unwrap();
    for i in 0..5 {
        publisher.publish(&text(&i.to_string())).unwrap();
    }
    assert_eq!(subscription.queued_count(), 3);
    assert_eq!(subscription.dropped_count(), 2);
    executor.spin_some(100).unwrap();
    assert_eq!(*heard.borrow(), ["2", "3", "4"]);
}

#[test]
fn transient_local_latches_and_incompatible_qos_does_not_match() {
    let executor = Executor::default();
    let node = executor.create_node("n").unwrap();
    let latched = node
        .create_publisher::<RosString>("map", Qos::keep_last(2).transient_local())
        .unwrap();
    for m in ["old", "mid", "new"] {
        latched.publish(&text(m)).unwrap();
    }
    let best_effort = node
        .create_publisher::<RosString>("map", Qos::keep_last(2).best_effort())
        .unwrap();
    let heard = log();
    let sink = Rc::clone(&heard);
    let _late = node
        .create_subscription(
            "map",
            Qos::latched().reliable().transient_local(),
            move |m: &RosString| sink.borrow_mut().push(m.data.clone()),
        )
        .unwrap();
    // The late subscription has depth 1: of the two latched messages only the newest stays.
    best_effort.publish(&text("lossy")).unwrap();
    assert_eq!(best_effort.subscription_count(), 0);
    assert_eq!(latched.subscription_count(), 1);
    executor.spin_some(100).unwrap();
    assert_eq!(*heard.borrow(), ["new"]);
}

#[test]
fn a_deferred_service_answers_later_and_in_any_order() {
    let executor = Executor::default();
    let server = executor.create_node("server").unwrap();
    let held = Rc::new(RefCell::new(Vec::new()));
    let keep = Rc::clone(&held);
    let service = server
        .create_deferred_service::<AddTwoInts>("add_two_ints", move |r, responder| {
            keep.borrow_mut().push((r.a + r.b, responder))
        })
        .unwrap();
    let client = server.create_client::<AddTwoInts>("add_two_ints").unwrap();
    let first = client
        .async_send_request(&AddTwoIntsRequest { a: 1, b: 1 })
        .unwrap();
    let second = client
        .async_send_request(&AddTwoIntsRequest { a: 2, b: 2 })
        .unwrap();
    executor.spin_some(100).unwrap();
    assert!(!first.is_ready() && !second.is_ready());
    assert_eq!(held.borrow().len(), 2);
    // Answer the second request first.
    let (sum, responder) = held.borrow_mut().pop().unwrap();
    responder.send(AddTwoIntsResponse { sum }).unwrap();
    executor.spin_some(100).unwrap();
    assert_eq!(second.take(), Some(AddTwoIntsResponse { sum: 4 }));
    assert!(!first.is_ready());
    // A responder outliving its service sends nothing and fails nothing.
    drop(service);
    let (sum, responder) = held.borrow_mut().pop().unwrap();
    responder.send(AddTwoIntsResponse { sum }).unwrap();
    executor.spin_some(100).unwrap();
    assert!(!first.is_ready());
}

#[test]
fn a_service_answers_through_a_future_and_through_a_callback() {
    let executor = Executor::default();
    let server = executor.create_node("server").unwrap();
    let served = Rc::new(RefCell::new(0));
    let count = Rc::clone(&served);
    let _service = server
        .create_service::<AddTwoInts>("add_two_ints", move |r| {
            *count.borrow_mut() += 1;
            AddTwoIntsResponse { sum: r.a + r.b }
        })
        .unwrap();
    let caller = executor.create_node("caller").unwrap();
    let client = caller.create_client::<AddTwoInts>("/add_two_ints").unwrap();
    client.wait_for_service(WAIT).unwrap();

    let future = client
        .async_send_request(&AddTwoIntsRequest { a: 2, b: 3 })
        .unwrap();
    assert!(!future.is_ready());
    let response = executor.spin_until_future_complete(&future, WAIT).unwrap();
    assert_eq!(response.sum, 5);
    assert!(future.take().is_none(), "a response is taken once");

    let got = Rc::new(RefCell::new(None));
    let slot = Rc::clone(&got);
    let future = client
        .async_send_request_with_callback(&AddTwoIntsRequest { a: 40, b: 2 }, move |r| {
            *slot.borrow_mut() = Some(r.sum)
        })
        .unwrap();
    executor
        .spin_until(|| got.borrow().is_some(), WAIT)
        .unwrap();
    assert_eq!(*got.borrow(), Some(42));
    assert_eq!(future.take(), Some(AddTwoIntsResponse { sum: 42 }));
    assert_eq!(
        executor
            .call(&client, &AddTwoIntsRequest { a: -1, b: 1 }, WAIT)
            .unwrap()
            .sum,
        0
    );
    assert_eq!(*served.borrow(), 3);
}

#[test]
fn timers_follow_simulated_time_from_clock() {
    let executor = Executor::default();
    let node = executor.create_node("ticker").unwrap();
    let ticks = Rc::new(RefCell::new(Vec::new()));
    let sink = Rc::clone(&ticks);
    let clock_reader = node.clone();
    let timer = node
        .create_timer(Duration::from_millis(100), move || {
            sink.borrow_mut().push(clock_reader.now())
        })
        .unwrap();
    let sim = executor
        .create_node_with_options("sim", NodeOptions::new().use_sim_time(false))
        .unwrap();
    let clock = sim
        .create_publisher::<Clock>("/clock", Qos::default())
        .unwrap();
    assert_eq!(node.now(), Time::ZERO);
    let publish_at = |ms: i64| {
        clock
            .publish(&Clock {
                clock: Time::from_nanos(ms * 1_000_000),
            })
            .unwrap();
        executor.spin_some(100).unwrap();
    };
    for ms in (10..=300).step_by(10) {
        publish_at(ms);
    }
    let stamps: Vec<i64> = ticks
        .borrow()
        .iter()
        .map(|t| t.as_nanos() / 1_000_000)
        .collect();
    assert_eq!(stamps, [100, 200, 300]);
    // A jump over several periods fires once and skips the missed calls.
    publish_at(750);
    assert_eq!(ticks.borrow().len(), 4);
    assert_eq!(timer.time_until_trigger(), Duration::from_millis(50));
    timer.cancel();
    publish_at(1000);
    assert_eq!(ticks.borrow().len(), 4);
    timer.reset();
    publish_at(1100);
    assert_eq!(ticks.borrow().len(), 5);
    assert!(node.create_timer(Duration::ZERO, || {}).is_err());
}

#[test]
fn shutdown_stops_spinning_and_publishing() {
    let executor = Executor::default();
    let node = executor.create_node("n").unwrap();
    let publisher = node
        .create_publisher::<RosString>("t", Qos::default())
        .unwrap();
    let handle = executor.shutdown_handle();
    let heard = log();
    let sink = Rc::clone(&heard);
    let _sub = node
        .create_subscription("t", Qos::default(), move |m: &RosString| {
            sink.borrow_mut().push(m.data.clone());
            handle.shutdown();
        })
        .unwrap();
    publisher.publish(&text("one")).unwrap();
    publisher.publish(&text("two")).unwrap();
    executor.spin().unwrap();
    assert_eq!(
        *heard.borrow(),
        ["one"],
        "spin returns right after the shutdown"
    );
    assert!(!executor.ok());
    assert!(matches!(
        publisher.publish(&text("three")),
        Err(Error::Shutdown)
    ));
    assert!(matches!(executor.spin_once(WAIT), Err(Error::Shutdown)));
    assert!(matches!(executor.create_node("late"), Err(Error::Shutdown)));
}

#[test]
fn errors_are_typed_and_a_missing_service_times_out() {
    let executor = Executor::default();
    let node = executor.create_node("n").unwrap();
    let _first = node
        .create_service::<AddTwoInts>("add", |r| AddTwoIntsResponse { sum: r.a + r.b })
        .unwrap();
    assert!(matches!(
        node.create_service::<AddTwoInts>("/add", |_| AddTwoIntsResponse::default()),
        Err(Error::DuplicateService { name }) if name == "/add"
    ));

    let _twist = node
        .create_publisher::<Twist>("cmd_vel", Qos::default())
        .unwrap();
    match node.create_subscription("cmd_vel", Qos::default(), |_: &RosString| {}) {
        Err(Error::TypeMismatch {
            name,
            existing,
            requested,
        }) => {
            assert_eq!(name, "/cmd_vel");
            assert_eq!(existing, "geometry_msgs/msg/Twist");
            assert_eq!(requested, "std_msgs/msg/String");
        }
        other => panic!("expected a type mismatch, got {other:?}"),
    }

    let missing = node.create_client::<AddTwoInts>("nobody_home").unwrap();
    assert!(!missing.service_is_ready());
    assert!(matches!(
        missing.wait_for_service(WAIT),
        Err(Error::Timeout { .. })
    ));
    let result = executor.call(&missing, &AddTwoIntsRequest { a: 1, b: 1 }, WAIT);
    assert!(
        matches!(result, Err(Error::Timeout { ref what, .. }) if what.contains("/nobody_home")),
        "{result:?}"
    );
    assert!(matches!(
        node.create_publisher::<RosString>("bad//name", Qos::default()),
        Err(Error::InvalidName { .. })
    ));
    assert!(matches!(
        executor.create_node("9lives"),
        Err(Error::InvalidName { .. })
    ));
}

#[test]
fn parameters_have_typed_defaults_and_overrides() {
    let executor = Executor::default();
    let node = executor
        .create_node_with_options(
            "wander",
            NodeOptions::new()
                .namespace("/robot1")
                .parameter_override("max_speed", 0.8)
                .parameter_override("beams", "many"),
        )
        .unwrap();
    assert_eq!(node.fully_qualified_name(), "/robot1/wander");
    assert_eq!(node.declare_parameter("max_speed", 0.5).unwrap(), 0.8);
    assert_eq!(
        node.declare_parameter("frame", String::from("base_link"))
            .unwrap(),
        "base_link"
    );
    assert!(matches!(
        node.declare_parameter("beams", 360_i64),
        Err(Error::ParameterType {
            expected: "integer",
            found: "string",
            ..
        })
    ));
    assert!(matches!(
        node.declare_parameter("max_speed", 1.0),
        Err(Error::ParameterAlreadyDeclared { .. })
    ));
    node.set_parameter("max_speed", 1.2).unwrap();
    assert_eq!(node.get_parameter::<f64>("max_speed").unwrap(), 1.2);
    assert!(matches!(
        node.set_parameter("max_speed", true),
        Err(Error::ParameterType { .. })
    ));
    assert!(matches!(
        node.get_parameter::<bool>("nope"),
        Err(Error::ParameterNotDeclared { .. })
    ));
    assert!(node.get_parameter::<bool>("use_sim_time").unwrap());
    assert_eq!(
        node.list_parameters(),
        ["frame", "max_speed", "use_sim_time"]
    );
    assert_eq!(
        node.resolve_name("~/status").unwrap(),
        "/robot1/wander/status"
    );
}

#[test]
fn the_tap_sees_every_publication_as_cdr() {
    let executor = Executor::default();
    let records = Rc::new(RefCell::new(Vec::new()));
    let sink = Rc::clone(&records);
    executor.set_tap(move |r| sink.borrow_mut().push(r.clone()));
    let node = executor.create_node("talker").unwrap();
    let sim = executor
        .create_node_with_options("sim", NodeOptions::new().use_sim_time(false))
        .unwrap();
    let clock = sim
        .create_publisher::<Clock>("/clock", Qos::default())
        .unwrap();
    let chatter = node
        .create_publisher::<RosString>("chatter", Qos::default())
        .unwrap();
    clock
        .publish(&Clock {
            clock: Time { sec: 7, nanosec: 0 },
        })
        .unwrap();
    executor.spin_some(10).unwrap();
    chatter.publish(&text("tapped")).unwrap();
    let records = records.borrow();
    assert_eq!(records.len(), 2);
    assert_eq!(records[1].topic, "/chatter");
    assert_eq!(records[1].node, "/talker");
    assert_eq!(records[1].type_name, "std_msgs/msg/String");
    assert_eq!(records[1].stamp, Time { sec: 7, nanosec: 0 });
    assert_eq!(
        cdr::decode::<RosString>(&records[1].cdr).unwrap().data,
        "tapped"
    );
    assert_eq!(records[0].type_name, "rosgraph_msgs/msg/Clock");
}

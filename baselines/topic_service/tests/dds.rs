//! The DDS transport, inside a private network namespace: two processes exchanging a topic
//! and a service call over loopback, and the same node code giving the same outcome over
//! both transports.

mod common;

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use topic_service::msg::example_interfaces::{AddTwoInts, AddTwoIntsRequest, AddTwoIntsResponse};
use topic_service::msg::geometry_msgs::Twist;
use topic_service::msg::std_msgs::String as RosString;
use topic_service::{Client, DdsOptions, Executor, Publisher, Qos, Subscription, Transport};

/// Generous bound on discovery and delivery on loopback.
const WAIT: Duration = Duration::from_secs(30);

fn text(data: &str) -> RosString {
    RosString { data: data.into() }
}

#[test]
fn two_processes_exchange_a_topic_and_a_service_call() {
    const NAME: &str = "two_processes_exchange_a_topic_and_a_service_call";
    if !common::in_private_network(NAME) {
        return;
    }
    let transport = Transport::Dds(DdsOptions::loopback(21));
    if common::role().as_deref() == Some("peer") {
        run_peer(transport);
        return;
    }
    let executor = Executor::new(transport);
    let node = executor.create_node("main").unwrap();
    let pongs = Rc::new(RefCell::new(Vec::new()));
    let sink = Rc::clone(&pongs);
    let _pong_sub = node
        .create_subscription("pong", Qos::keep_last(10), move |m: &RosString| {
            sink.borrow_mut().push(m.data.clone())
        })
        .unwrap();
    let ping = node
        .create_publisher::<RosString>("ping", Qos::keep_last(10))
        .unwrap();
    let client = node.create_client::<AddTwoInts>("add_two_ints").unwrap();

    let peer = common::spawn_peer(NAME, "peer");
    ping.wait_for_subscriptions(1, WAIT).unwrap();
    for word in ["one", "two", "three"] {
        ping.publish(&text(word)).unwrap();
    }
    executor
        .spin_until(|| pongs.borrow().len() == 3, WAIT)
        .unwrap();
    assert_eq!(*pongs.borrow(), ["pong one", "pong two", "pong three"]);

    client.wait_for_service(WAIT).unwrap();
    let response = executor
        .call(&client, &AddTwoIntsRequest { a: 19, b: 23 }, WAIT)
        .unwrap();
    assert_eq!(response.sum, 42);

    let output = common::wait_with_limit(peer, WAIT, "the peer process");
    assert!(
        output.status.success(),
        "peer failed:\n{}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
}

/// The other process: answers pings with pongs and serves one addition, then leaves.
fn run_peer(transport: Transport) {
    let executor = Executor::new(transport);
    let node = executor.create_node("peer").unwrap();
    let pong = node
        .create_publisher::<RosString>("pong", Qos::keep_last(10))
        .unwrap();
    pong.wait_for_subscriptions(1, WAIT).unwrap();
    let relayed = Rc::new(RefCell::new(0));
    let count = Rc::clone(&relayed);
    let _ping_sub = node
        .create_subscription("ping", Qos::keep_last(10), move |m: &RosString| {
            pong.publish(&text(&format!("pong {}", m.data))).unwrap();
            *count.borrow_mut() += 1;
        })
        .unwrap();
    let served = Rc::new(RefCell::new(0));
    let calls = Rc::clone(&served);
    let _service = node
        .create_service::<AddTwoInts>("add_two_ints", move |r| {
            *calls.borrow_mut() += 1;
            AddTwoIntsResponse { sum: r.a + r.b }
        })
        .unwrap();
    executor
        .spin_until(|| *relayed.borrow() == 3 && *served.borrow() == 1, WAIT)
        .unwrap();
    // Stay a moment so the reliable response reaches the caller before this participant goes.
    executor.spin_for(Duration::from_millis(500)).unwrap();
}

/// A small pipeline, written once: a producer publishes five numbers, a worker asks a
/// service for `n + n*n` of each and publishes the result, a recorder collects them.
struct Pipeline {
    results: Rc<RefCell<Vec<String>>>,
    producer: Publisher<Twist>,
    client: Rc<Client<AddTwoInts>>,
    _keep: (
        Subscription<Twist>,
        Subscription<RosString>,
        topic_service::Service<AddTwoInts>,
    ),
}

impl Pipeline {
    fn build(executor: &Executor) -> Pipeline {
        let latched = Qos::keep_last(10).transient_local();
        let math = executor.create_node("math").unwrap();
        let service = math
            .create_service::<AddTwoInts>("add_two_ints", |r| AddTwoIntsResponse { sum: r.a + r.b })
            .unwrap();

        let worker = executor.create_node("worker").unwrap();
        let client = Rc::new(worker.create_client::<AddTwoInts>("add_two_ints").unwrap());
        let caller = Rc::clone(&client);
        let out = worker
            .create_publisher::<RosString>("results", latched)
            .unwrap();
        let worker_sub = worker
            .create_subscription("numbers", latched, move |m: &Twist| {
                let n = m.linear.x as i64;
                let out = out.clone();
                caller
                    .async_send_request_with_callback(
                        &AddTwoIntsRequest { a: n, b: n * n },
                        move |r| out.publish(&text(&format!("{n}->{}", r.sum))).unwrap(),
                    )
                    .unwrap();
            })
            .unwrap();

        let recorder = executor.create_node("recorder").unwrap();
        let results = Rc::new(RefCell::new(Vec::new()));
        let sink = Rc::clone(&results);
        let recorder_sub = recorder
            .create_subscription("results", latched, move |m: &RosString| {
                sink.borrow_mut().push(m.data.clone())
            })
            .unwrap();

        let producer = executor
            .create_node("producer")
            .unwrap()
            .create_publisher::<Twist>("numbers", latched)
            .unwrap();
        Pipeline {
            results,
            producer,
            client,
            _keep: (worker_sub, recorder_sub, service),
        }
    }

    /// Runs the pipeline and returns the results, sorted (arrival order over DDS depends on
    /// timing; the set of results must not).
    fn run(&self, executor: &Executor) -> Vec<String> {
        self.producer.wait_for_subscriptions(1, WAIT).unwrap();
        self.client.wait_for_service(WAIT).unwrap();
        for n in 1..=5 {
            self.producer
                .publish(&Twist::planar(f64::from(n), 0.0))
                .unwrap();
        }
        executor
            .spin_until(|| self.results.borrow().len() == 5, WAIT)
            .unwrap();
        let mut results = self.results.borrow().clone();
        results.sort();
        results
    }
}

#[test]
fn the_same_nodes_give_the_same_outcome_on_both_transports() {
    if !common::in_private_network("the_same_nodes_give_the_same_outcome_on_both_transports") {
        return;
    }
    let in_process = Executor::new(Transport::InProcess);
    let expected = Pipeline::build(&in_process).run(&in_process);
    assert_eq!(expected, ["1->2", "2->6", "3->12", "4->20", "5->30"]);

    let dds = Executor::new(Transport::Dds(DdsOptions::loopback(22)));
    assert_eq!(Pipeline::build(&dds).run(&dds), expected);
}

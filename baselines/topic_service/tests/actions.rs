//! Actions on both transports: goals accepted and rejected, feedback in order, the result
//! after the server finishes, cancel while running, two concurrent goals, and a client or
//! server dropped mid-goal. Each scenario is written once and runs in-process and over DDS
//! (server and client nodes with their own participants, inside a private network
//! namespace, one domain per test).

mod common;

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use topic_service::action::{
    ActionServer, CancelResponse, ClientGoalHandle, GoalResponse, GoalResult, SendGoalOptions,
    ServerGoalHandle,
};
use topic_service::msg::action_msgs::CancelGoalResponse;
use topic_service::msg::example_interfaces::{
    Fibonacci, FibonacciFeedback, FibonacciGoal, FibonacciResult,
};
use topic_service::msg::std_msgs::Empty;
use topic_service::{
    ActionClient, DdsOptions, Error, Executor, GoalStatusCode, Node, Publisher, Qos, Subscription,
    Transport,
};

/// Generous bound on discovery and delivery over DDS (in-process waits end when idle).
const WAIT: Duration = Duration::from_secs(30);

type Log = Rc<RefCell<Vec<String>>>;

/// The goals a server works on, each with its sequence so far.
type Goals = Rc<RefCell<Vec<(ServerGoalHandle<Fibonacci>, Vec<i32>)>>>;

/// A Fibonacci server stepped by messages on `step`: each step extends every executing
/// goal by one number (publishing it as feedback), succeeds goals that reached their
/// order, and cancels canceling ones with the sequence so far. Goals of order 0 or less
/// are rejected; cancel requests are accepted unless `refuse_cancel` is set.
struct StepServer {
    server: Option<ActionServer<Fibonacci>>,
    goals: Goals,
    _step: Subscription<Empty>,
}

impl StepServer {
    fn new(node: &Node, refuse_cancel: bool) -> StepServer {
        let goals: Goals = Rc::default();
        let accepted = Rc::clone(&goals);
        let server = node
            .create_action_server::<Fibonacci>(
                "fibonacci",
                |_id, goal: &FibonacciGoal| {
                    if goal.order > 0 {
                        GoalResponse::AcceptAndExecute
                    } else {
                        GoalResponse::Reject
                    }
                },
                move |_handle| {
                    if refuse_cancel {
                        CancelResponse::Reject
                    } else {
                        CancelResponse::Accept
                    }
                },
                move |handle| accepted.borrow_mut().push((handle, vec![0, 1])),
            )
            .unwrap();
        let stepped = Rc::clone(&goals);
        let step = node
            .create_subscription("step", Qos::keep_last(10), move |_: &Empty| {
                let mut goals = stepped.borrow_mut();
                for (handle, sequence) in goals.iter_mut() {
                    let result = || FibonacciResult {
                        sequence: sequence.clone(),
                    };
                    if handle.is_canceling() {
                        handle.canceled(result()).unwrap();
                    } else if sequence.len() > handle.goal().order as usize {
                        handle.succeed(result()).unwrap();
                    } else {
                        let next = sequence[sequence.len() - 1] + sequence[sequence.len() - 2];
                        sequence.push(next);
                        let feedback = FibonacciFeedback {
                            sequence: sequence.clone(),
                        };
                        handle.publish_feedback(&feedback).unwrap();
                    }
                }
                goals.retain(|(handle, _)| handle.is_active());
            })
            .unwrap();
        StepServer {
            server: Some(server),
            goals,
            _step: step,
        }
    }
}

/// The graph of one scenario: a server node, a client node and a stepping publisher.
struct Fixture {
    executor: Executor,
    server: StepServer,
    client: ActionClient<Fibonacci>,
    step: Publisher<Empty>,
}

impl Fixture {
    fn new(transport: Transport, refuse_cancel: bool) -> Fixture {
        let executor = Executor::new(transport);
        let server_node = executor.create_node("fibonacci_server").unwrap();
        let server = StepServer::new(&server_node, refuse_cancel);
        let client_node = executor.create_node("fibonacci_client").unwrap();
        let client = client_node
            .create_action_client::<Fibonacci>("/fibonacci")
            .unwrap();
        let step = client_node
            .create_publisher::<Empty>("/step", Qos::keep_last(10))
            .unwrap();
        client.wait_for_action_server(WAIT).unwrap();
        step.wait_for_subscriptions(1, WAIT).unwrap();
        Fixture {
            executor,
            server,
            client,
            step,
        }
    }

    /// Sends a goal whose feedback and result are logged under `tag`.
    fn send(&self, order: i32, tag: &'static str, log: &Log) -> GoalFuture {
        let feedback_log = Rc::clone(log);
        let result_log = Rc::clone(log);
        let options = SendGoalOptions::new()
            .feedback(move |_, feedback: &FibonacciFeedback| {
                feedback_log
                    .borrow_mut()
                    .push(format!("{tag} feedback {:?}", feedback.sequence))
            })
            .result(move |outcome: &GoalResult<Fibonacci>| {
                let line = match outcome {
                    Ok(wrapped) => {
                        format!("{tag} {:?} {:?}", wrapped.code, wrapped.result.sequence)
                    }
                    Err(error) => format!("{tag} error {error}"),
                };
                result_log.borrow_mut().push(line);
            });
        self.client
            .async_send_goal(&FibonacciGoal { order }, options)
            .unwrap()
    }

    /// Waits for the goal response.
    fn accepted(&self, goal: &GoalFuture) -> ClientGoalHandle<Fibonacci> {
        self.executor
            .spin_until_future_complete(goal, WAIT)
            .unwrap()
            .unwrap()
    }

    /// Publishes one step and spins until `log` has grown by `lines`.
    fn step(&self, log: &Log, lines: usize) {
        let expected = log.borrow().len() + lines;
        self.step.publish(&Empty::default()).unwrap();
        self.executor
            .spin_until(|| log.borrow().len() >= expected, WAIT)
            .unwrap_or_else(|e| panic!("{e}; log: {:?}", log.borrow()));
    }
}

type GoalFuture = topic_service::ResponseFuture<topic_service::Result<ClientGoalHandle<Fibonacci>>>;

fn accepted_and_rejected(transport: Transport) {
    let f = Fixture::new(transport, false);
    let log: Log = Rc::default();
    let rejected = f.send(0, "zero", &log);
    let outcome = f
        .executor
        .spin_until_future_complete(&rejected, WAIT)
        .unwrap();
    let error = outcome.unwrap_err();
    assert!(matches!(error, Error::GoalRejected { .. }), "{error}");
    assert!(
        error.to_string().contains("/fibonacci rejected the goal"),
        "{error}"
    );

    let goal = f.send(2, "two", &log);
    let handle = f.accepted(&goal);
    assert!(handle.result().is_none());
    f.step(&log, 1);
    f.step(&log, 1);
    assert_eq!(
        *log.borrow(),
        ["two feedback [0, 1, 1]", "two Succeeded [0, 1, 1]"]
    );
    assert_eq!(handle.status(), GoalStatusCode::Succeeded);
}

fn feedback_in_order_and_the_result_after_the_server_finishes(transport: Transport) {
    let f = Fixture::new(transport, false);
    let log: Log = Rc::default();
    let goal = f.send(4, "g", &log);
    let handle = f.accepted(&goal);
    let result = f.client.async_get_result(&handle);
    for _ in 0..3 {
        f.step(&log, 1);
        assert!(!result.is_ready(), "a result before the server finished");
    }
    f.step(&log, 1);
    assert_eq!(
        *log.borrow(),
        [
            "g feedback [0, 1, 1]",
            "g feedback [0, 1, 1, 2]",
            "g feedback [0, 1, 1, 2, 3]",
            "g Succeeded [0, 1, 1, 2, 3]",
        ]
    );
    let wrapped = result.take().unwrap().unwrap();
    assert_eq!(wrapped.goal_id, handle.goal_id());
    assert_eq!(wrapped.code, GoalStatusCode::Succeeded);
    // A late request for the result gets it at once.
    let late = f.client.async_get_result(&handle);
    assert_eq!(
        late.take().unwrap().unwrap().result.sequence,
        [0, 1, 1, 2, 3]
    );
}

fn cancel_while_running(transport: Transport) {
    let f = Fixture::new(transport, false);
    let log: Log = Rc::default();
    let goal = f.send(10, "g", &log);
    let handle = f.accepted(&goal);
    f.step(&log, 1);
    let cancel = f.client.async_cancel_goal(&handle).unwrap();
    let response = f
        .executor
        .spin_until_future_complete(&cancel, WAIT)
        .unwrap();
    assert_eq!(response.return_code, CancelGoalResponse::ERROR_NONE);
    assert_eq!(response.goals_canceling.len(), 1);
    assert_eq!(response.goals_canceling[0].goal_id, handle.goal_id());
    f.executor
        .spin_until(|| handle.status() == GoalStatusCode::Canceling, WAIT)
        .unwrap();
    f.step(&log, 1);
    assert_eq!(
        *log.borrow(),
        ["g feedback [0, 1, 1]", "g Canceled [0, 1, 1]"]
    );
    // Canceling an ended goal, or one the server never had, says so.
    let again = f.client.async_cancel_goal(&handle).unwrap();
    let response = f.executor.spin_until_future_complete(&again, WAIT).unwrap();
    assert_eq!(
        response.return_code,
        CancelGoalResponse::ERROR_GOAL_TERMINATED
    );
    assert!(f.server.goals.borrow().is_empty());
}

fn a_refused_cancel_lets_the_goal_finish(transport: Transport) {
    let f = Fixture::new(transport, true);
    let log: Log = Rc::default();
    let goal = f.send(3, "g", &log);
    let handle = f.accepted(&goal);
    let cancel = f.client.async_cancel_all_goals().unwrap();
    let response = f
        .executor
        .spin_until_future_complete(&cancel, WAIT)
        .unwrap();
    assert_eq!(response.return_code, CancelGoalResponse::ERROR_REJECTED);
    assert!(response.goals_canceling.is_empty());
    f.step(&log, 1);
    f.step(&log, 1);
    f.step(&log, 1);
    assert_eq!(log.borrow().last().unwrap(), "g Succeeded [0, 1, 1, 2]");
    assert_eq!(handle.status(), GoalStatusCode::Succeeded);
}

fn two_concurrent_goals(transport: Transport) {
    let f = Fixture::new(transport, false);
    let log: Log = Rc::default();
    let short = f.send(3, "short", &log);
    let long = f.send(4, "long", &log);
    let short = f.accepted(&short);
    let long = f.accepted(&long);
    assert_ne!(short.goal_id(), long.goal_id());
    let mut seen = Vec::new();
    for lines in [2, 2, 2, 1] {
        let before = log.borrow().len();
        f.step(&log, lines);
        let mut step: Vec<String> = log.borrow()[before..].to_vec();
        // Over DDS the two goals' messages of one step may arrive in either order.
        step.sort();
        seen.extend(step);
    }
    assert_eq!(
        seen,
        [
            "long feedback [0, 1, 1]",
            "short feedback [0, 1, 1]",
            "long feedback [0, 1, 1, 2]",
            "short feedback [0, 1, 1, 2]",
            "long feedback [0, 1, 1, 2, 3]",
            "short Succeeded [0, 1, 1, 2]",
            "long Succeeded [0, 1, 1, 2, 3]",
        ]
    );
    assert_eq!(short.status(), GoalStatusCode::Succeeded);
    assert_eq!(long.status(), GoalStatusCode::Succeeded);
}

fn a_server_dropped_mid_goal_fails_the_goal(transport: Transport) {
    let mut f = Fixture::new(transport, false);
    let log: Log = Rc::default();
    let goal = f.send(5, "g", &log);
    let handle = f.accepted(&goal);
    f.step(&log, 1);
    let result = f.client.async_get_result(&handle);
    f.server.server = None;
    let outcome = f
        .executor
        .spin_until_future_complete(&result, WAIT)
        .unwrap();
    let error = outcome.unwrap_err();
    assert!(matches!(error, Error::ActionServerGone { .. }), "{error}");
    assert_eq!(
        *log.borrow(),
        [
            "g feedback [0, 1, 1]".to_owned(),
            "g error the action server of /fibonacci is gone".to_owned(),
        ]
    );
    // The server's code still holding the goal gets a clear error too.
    let (kept, _) = f.server.goals.borrow()[0].clone();
    let error = kept.succeed(FibonacciResult::default()).unwrap_err();
    assert!(matches!(error, Error::ActionServerGone { .. }), "{error}");
    assert!(!f.client.action_server_is_ready());
}

fn a_client_dropped_mid_goal_leaves_the_server_working(transport: Transport) {
    let f = Fixture::new(transport, false);
    let log: Log = Rc::default();
    let goal = f.send(2, "g", &log);
    let handle = f.accepted(&goal);
    let Fixture {
        executor,
        server,
        client,
        step,
    } = f;
    drop((client, goal, handle));
    let server_goal = server.goals.borrow()[0].0.clone();
    for _ in 0..3 {
        step.publish(&Empty::default()).unwrap();
        executor.spin_for(Duration::from_millis(200)).unwrap();
    }
    executor
        .spin_until(|| server_goal.status() == GoalStatusCode::Succeeded, WAIT)
        .unwrap();
    assert!(log.borrow().is_empty(), "{:?}", log.borrow());
}

/// Runs a scenario in-process, then over DDS on `domain` inside the private network.
fn on_both_transports(test_name: &str, domain: u16, scenario: fn(Transport)) {
    if !test_support::netns::is_inside() {
        scenario(Transport::InProcess);
    }
    if common::in_private_network(test_name) {
        scenario(Transport::Dds(DdsOptions::loopback(domain)));
    }
}

#[test]
fn goals_are_accepted_and_rejected() {
    on_both_transports("goals_are_accepted_and_rejected", 31, accepted_and_rejected);
}

#[test]
fn feedback_comes_in_order_and_the_result_after_the_server_finishes() {
    on_both_transports(
        "feedback_comes_in_order_and_the_result_after_the_server_finishes",
        32,
        feedback_in_order_and_the_result_after_the_server_finishes,
    );
}

#[test]
fn a_running_goal_is_canceled() {
    on_both_transports("a_running_goal_is_canceled", 33, cancel_while_running);
}

#[test]
fn a_refused_cancel_lets_the_goal_run_to_its_end() {
    on_both_transports(
        "a_refused_cancel_lets_the_goal_run_to_its_end",
        34,
        a_refused_cancel_lets_the_goal_finish,
    );
}

#[test]
fn two_goals_run_concurrently() {
    on_both_transports("two_goals_run_concurrently", 35, two_concurrent_goals);
}

#[test]
fn a_server_dropped_mid_goal_is_a_clear_error() {
    on_both_transports(
        "a_server_dropped_mid_goal_is_a_clear_error",
        36,
        a_server_dropped_mid_goal_fails_the_goal,
    );
}

#[test]
fn a_client_dropped_mid_goal_does_not_disturb_the_server() {
    on_both_transports(
        "a_client_dropped_mid_goal_does_not_disturb_the_server",
        37,
        a_client_dropped_mid_goal_leaves_the_server_working,
    );
}

#[test]
fn a_server_process_that_ends_mid_goal_is_a_clear_error() {
    const NAME: &str = "a_server_process_that_ends_mid_goal_is_a_clear_error";
    if !common::in_private_network(NAME) {
        return;
    }
    let transport = Transport::Dds(DdsOptions::loopback(38));
    if common::role().as_deref() == Some("server") {
        // Accept the goal, send one feedback, and end the process with the goal running.
        let executor = Executor::new(transport);
        let server = StepServer::new(&executor.create_node("fibonacci_server").unwrap(), false);
        executor
            .spin_until(|| !server.goals.borrow().is_empty(), WAIT)
            .unwrap();
        let (handle, _) = server.goals.borrow()[0].clone();
        let feedback = FibonacciFeedback {
            sequence: vec![0, 1, 1],
        };
        handle.publish_feedback(&feedback).unwrap();
        executor.spin_for(Duration::from_millis(500)).unwrap();
        return;
    }
    let executor = Executor::new(transport);
    let node = executor.create_node("fibonacci_client").unwrap();
    let client = node
        .create_action_client::<Fibonacci>("/fibonacci")
        .unwrap();
    let peer = common::spawn_peer(NAME, "server");
    client.wait_for_action_server(WAIT).unwrap();
    let log: Log = Rc::default();
    let sink = Rc::clone(&log);
    let options = SendGoalOptions::new().feedback(move |_, feedback: &FibonacciFeedback| {
        sink.borrow_mut().push(format!("{:?}", feedback.sequence))
    });
    let goal = client
        .async_send_goal(&FibonacciGoal { order: 10 }, options)
        .unwrap();
    let handle = executor
        .spin_until_future_complete(&goal, WAIT)
        .unwrap()
        .unwrap();
    let result = client.async_get_result(&handle);
    let outcome = executor.spin_until_future_complete(&result, WAIT).unwrap();
    let error = outcome.unwrap_err();
    assert!(matches!(error, Error::ActionServerGone { .. }), "{error}");
    assert_eq!(*log.borrow(), ["[0, 1, 1]"]);
    let output = common::wait_with_limit(peer, WAIT, "the server process");
    assert!(
        output.status.success(),
        "server failed:\n{}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
}

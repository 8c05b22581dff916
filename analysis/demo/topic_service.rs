//! Demo topic-service implementation: one node publishing whether the goal is reached.

use topic_service::msg::std_msgs;
use topic_service::{Executor, Qos, Transport};

use super::domain::{Goal, reached};

/// Publishes the goal state once and spins the executor.
pub fn run(goal: &Goal) -> topic_service::Result<bool> {
    let executor = Executor::new(Transport::InProcess);
    let node = executor.create_node("demo")?;
    let publisher = node.create_publisher::<std_msgs::String>("/reached", Qos::keep_last(1))?;
    publisher.publish(&std_msgs::String {
        data: reached(goal, 0.0).to_string(),
    })?;
    executor.spin_once(std::time::Duration::ZERO)
}

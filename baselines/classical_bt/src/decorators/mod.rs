//! Decorator nodes: the BehaviorTree.CPP v4 decorators, one per file.

mod delay;
mod entry_updated;
mod force_failure;
mod force_success;
mod inverter;
mod keep_running_until_failure;
mod loop_queue;
mod repeat;
mod retry;
mod run_once;
mod timeout;

pub use delay::Delay;
pub use entry_updated::EntryUpdated;
pub use force_failure::ForceFailure;
pub use force_success::ForceSuccess;
pub use inverter::Inverter;
pub use keep_running_until_failure::KeepRunningUntilFailure;
pub use loop_queue::Loop;
pub use repeat::Repeat;
pub use retry::RetryUntilSuccessful;
pub use run_once::RunOnce;
pub use timeout::Timeout;

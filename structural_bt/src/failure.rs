//! Failure reasons: since a status carries no payload, a structure that fails writes why to
//! its `last_error` output port and reports it to the failure observer.

use std::cell::RefCell;

use classical_bt::{BtError, Status, TickCtx};

/// Why a structure failed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FailureReason {
    /// A sensor could not sense.
    #[error("sensing failed: {0}")]
    SensingFailed(String),
    /// The planner found no plan.
    #[error("planning failed: {0}")]
    PlanningFailed(String),
    /// An actor failed on its operator (`action` names the operator, or the acting node
    /// outside a plan).
    #[error("action `{action}` failed: {reason}")]
    ActionFailed {
        /// The operator or acting node.
        action: String,
        /// The actor's reason.
        reason: String,
    },
    /// No acting or sensing child handles the plan's operator.
    #[error("no acting or sensing child handles operator `{0}`")]
    UnknownOperator(String),
    /// The observation of a sensing operator has no branch in the plan.
    #[error("observation {observation} of operator `{operator}` has no branch in the plan")]
    NoBranch {
        /// The sensing operator.
        operator: String,
        /// The observation, as `Debug` prints it.
        observation: String,
    },
    /// Execution reached a plan step without operator (a depth-capped leaf).
    #[error("plan step {0} has no operator (the policy was cut off there)")]
    NoOperator(String),
    /// A child that is not a framework node failed (its index among the structure's
    /// children, from 0).
    #[error("child {0} failed")]
    ChildFailed(usize),
}

/// A failure of one structure: the structure's path and the reason.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{path}: {reason}")]
pub struct Failure {
    /// Path of the structure that failed.
    pub path: String,
    /// Why.
    pub reason: FailureReason,
}

type FailureObserver = Box<dyn FnMut(&Failure)>;

/// Carries reasons from the framework's leaf nodes to the structure above them, and
/// failures from structures to the observer. One per [`crate::Framework`], shared by its
/// nodes.
#[derive(Default)]
pub(crate) struct Reporter {
    pending: RefCell<Option<FailureReason>>,
    observer: RefCell<Option<FailureObserver>>,
}

impl std::fmt::Debug for Reporter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Reporter")
            .field("pending", &self.pending)
            .finish()
    }
}

impl Reporter {
    /// Records why a leaf failed, for its structure to report.
    pub(crate) fn leaf_failed(&self, reason: FailureReason) {
        *self.pending.borrow_mut() = Some(reason);
    }

    /// Forgets a reason that no structure took (called before ticking a child).
    pub(crate) fn clear(&self) {
        self.pending.borrow_mut().take();
    }

    /// The reason a leaf left since the last [`Reporter::clear`], taken.
    pub(crate) fn take_pending(&self) -> Option<FailureReason> {
        self.pending.borrow_mut().take()
    }

    /// The reason the child that just failed left, or a generic one naming it.
    pub(crate) fn child_reason(&self, child: usize) -> FailureReason {
        self.take_pending()
            .unwrap_or(FailureReason::ChildFailed(child))
    }

    pub(crate) fn set_observer(&self, observer: FailureObserver) {
        *self.observer.borrow_mut() = Some(observer);
    }

    /// Fails the structure ticked by `ctx`: writes `last_error` when it is connected, tells
    /// the observer, and returns Failure.
    pub(crate) fn fail(
        &self,
        ctx: &mut TickCtx<'_>,
        reason: FailureReason,
    ) -> Result<Status, BtError> {
        let failure = Failure {
            path: ctx.path().to_owned(),
            reason,
        };
        if ctx.has_port("last_error") {
            ctx.set_output("last_error", failure.clone())?;
        }
        if let Some(observer) = self.observer.borrow_mut().as_mut() {
            observer(&failure);
        }
        Ok(Status::Failure)
    }
}

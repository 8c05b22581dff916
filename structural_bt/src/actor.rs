//! The acting customization point: a task's actor (the paper's RunConcreteActing).

/// The progress of an actor on its operator.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Act {
    /// Still executing: tick again.
    Running,
    /// The operator's effects are achieved.
    Success,
    /// The operator cannot be executed, with the reason.
    Failure(String),
}

/// Executes one plan operator on the robot over one or more ticks, and stops cleanly when
/// halted.
pub trait Actor {
    /// The operator it executes (a plan operator, or a reaction chosen by a sensing
    /// condition).
    type Operator: 'static;

    /// Starts executing `operator` (the first tick). By default the same as
    /// [`Actor::resume`].
    fn start(&mut self, operator: &Self::Operator) -> Act {
        self.resume(operator)
    }

    /// Continues executing `operator` (every later tick while Running).
    fn resume(&mut self, operator: &Self::Operator) -> Act;

    /// Ends the execution (forgets the goal, cancels what it started); called once when the
    /// acting node is halted while Running. In the tick a reaction preempts it, this runs
    /// after the reaction's first command, so it must not command an actuator the reaction
    /// also commands (see the crate docs, "Halts and reactions").
    fn halt(&mut self) {}
}

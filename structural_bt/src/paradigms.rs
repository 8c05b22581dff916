//! The five planning paradigms (paper Algorithms 1-5) as compositions of structures.

use classical_bt::NodeSpec;

/// Hierarchical (Algorithm 1): sense and plan once, then execute the plan.
///
/// ```text
/// Sequence "Hierarchical"
/// ├── S-P
/// └── P-A
/// ```
pub fn hierarchical(sense_plan: NodeSpec, plan_act: NodeSpec) -> NodeSpec {
    NodeSpec::new("Sequence")
        .named("Hierarchical")
        .child(sense_plan)
        .child(plan_act)
}

/// Reactive (Algorithm 2): prioritized S-A pipelines, the first one that triggers wins
/// and preempts the ones after it (a last, unconditioned behaviour may close the list).
///
/// ```text
/// ReactiveFallback "Reactive"
/// ├── S-A 0
/// ├── ...
/// └── S-A n
/// ```
pub fn reactive(pipelines: impl IntoIterator<Item = NodeSpec>) -> NodeSpec {
    NodeSpec::new("ReactiveFallback")
        .named("Reactive")
        .children(pipelines)
}

/// Hybrid (Algorithm 3): the plan executes while the S-A layer watches; when an S-A
/// pipeline triggers, plan execution is halted (Terminate), the reaction runs, and then
/// S-P plans again from the current state and execution continues with the new plan. The
/// tree succeeds when a plan has been executed completely. In the tick a reaction starts,
/// it is ticked first and the plan's running actor is halted right after it (the
/// ReactiveFallback order of BehaviorTree.CPP), so an actor's halt must not undo the
/// reaction's first command.
///
/// ```text
/// ReactiveFallback "Hybrid"
/// ├── KeepRunningUntilFailure     (a finished reaction keeps the tree running)
/// │   └── ReactiveFallback "ReactiveLayer"
/// │       └── S-A 0 .. S-A n
/// └── Sequence "Deliberative"     (halted while a reaction runs, restarted after it)
///     ├── S-P
///     └── P-A
/// ```
pub fn hybrid(
    pipelines: impl IntoIterator<Item = NodeSpec>,
    sense_plan: NodeSpec,
    plan_act: NodeSpec,
) -> NodeSpec {
    let layer = NodeSpec::new("ReactiveFallback")
        .named("ReactiveLayer")
        .children(pipelines);
    let deliberative = NodeSpec::new("Sequence")
        .named("Deliberative")
        .child(sense_plan)
        .child(plan_act);
    NodeSpec::new("ReactiveFallback")
        .named("Hybrid")
        .child(NodeSpec::new("KeepRunningUntilFailure").child(layer))
        .child(deliberative)
}

/// Offline probabilistic (Algorithm 4): sense and plan a contingent plan once, then
/// execute it with acting and sensing children, the observations choosing the branches.
///
/// ```text
/// Sequence "OfflineProbabilistic"
/// ├── S-P
/// └── P-A/S
/// ```
pub fn offline_probabilistic(sense_plan: NodeSpec, plan_act_sense: NodeSpec) -> NodeSpec {
    NodeSpec::new("Sequence")
        .named("OfflineProbabilistic")
        .child(sense_plan)
        .child(plan_act_sense)
}

/// Online probabilistic (Algorithm 5): until `goal` holds, sense, plan one operator and
/// execute it. The goal is checked on every tick, so reaching it halts the running action.
///
/// ```text
/// ReactiveFallback "OnlineProbabilistic"
/// ├── goal condition
/// └── KeepRunningUntilFailure
///     └── Sequence "Step"
///         ├── S-P     (plans the next operator)
///         └── P-A
/// ```
pub fn online_probabilistic(goal: NodeSpec, sense_plan: NodeSpec, plan_act: NodeSpec) -> NodeSpec {
    let step = NodeSpec::new("Sequence")
        .named("Step")
        .child(sense_plan)
        .child(plan_act);
    NodeSpec::new("ReactiveFallback")
        .named("OnlineProbabilistic")
        .child(goal)
        .child(NodeSpec::new("KeepRunningUntilFailure").child(step))
}

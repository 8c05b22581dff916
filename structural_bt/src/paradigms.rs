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

/// Hybrid (Algorithm 3): sense and plan once (lines 1-4), then execute the plan (line 5)
/// while the prioritized S-A pipelines watch (lines 6-8). When one triggers, only the
/// running action is terminated (line 10): the P-A/S structure is halted in its resume mode
/// (`on_halt="resume"` is set on `plan_act`, which must be a P-A/S structure), the reaction
/// runs (line 11), and then execution resumes at the interrupted operator, which starts
/// anew; the plan is kept and not made again. The tree succeeds when the plan has been
/// executed completely.
///
/// ```text
/// Sequence "Hybrid"
/// ├── S-P                               (senses and plans once)
/// └── ReactiveFallback "Execution"
///     ├── KeepRunningUntilFailure       (a finished reaction keeps the execution running)
///     │   └── ReactiveFallback "ReactiveLayer"
///     │       └── S-A 0 .. S-A n
///     └── P-A/S  on_halt="resume"       (halted while a reaction runs, resumed after it)
/// ```
///
/// The order within a tick (see also the crate docs, "Halts and reactions"): the reactive
/// layer is ticked first; in the tick a reaction starts, its condition and its actor's
/// [`Actor::start`](crate::Actor::start) run before the plan's running actor is halted
/// ([`Actor::halt`](crate::Actor::halt)), as BehaviorTree.CPP's ReactiveFallback halts the
/// other children after the one that returned Running. The first tick after the reaction
/// ends (its condition no longer holds) restarts the interrupted operator's actor.
pub fn hybrid(
    pipelines: impl IntoIterator<Item = NodeSpec>,
    sense_plan: NodeSpec,
    plan_act: NodeSpec,
) -> NodeSpec {
    let layer = NodeSpec::new("ReactiveFallback")
        .named("ReactiveLayer")
        .children(pipelines);
    let execution = NodeSpec::new("ReactiveFallback")
        .named("Execution")
        .child(NodeSpec::new("KeepRunningUntilFailure").child(layer))
        .child(plan_act.attr("on_halt", "resume"));
    NodeSpec::new("Sequence")
        .named("Hybrid")
        .child(sense_plan)
        .child(execution)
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

//! Registration of the built-in nodes under their BehaviorTree.CPP names.

use crate::controls::{
    Fallback, IfThenElse, Parallel, ParallelAll, ReactiveFallback, ReactiveSequence, Sequence,
    SequenceWithMemory, WhileDoElse,
};
use crate::decorators::{
    Delay, ForceFailure, ForceSuccess, Inverter, KeepRunningUntilFailure, Repeat,
    RetryUntilSuccessful, RunOnce, Timeout,
};
use crate::factory::{Factory, NodeModel};
use crate::leaves::{AlwaysFailure, AlwaysSuccess};
use crate::node::{NodeKind, TreeNode};
use crate::ports::{FromPortStr, input_port};

/// The IDs of the built-in nodes, as BehaviorTree.CPP names them.
pub const BUILTIN_NODES: &[&str] = &[
    "AlwaysSuccess",
    "AlwaysFailure",
    "Sequence",
    "ReactiveSequence",
    "SequenceWithMemory",
    "Fallback",
    "ReactiveFallback",
    "Parallel",
    "ParallelAll",
    "IfThenElse",
    "WhileDoElse",
    "Inverter",
    "ForceSuccess",
    "ForceFailure",
    "RetryUntilSuccessful",
    "Repeat",
    "KeepRunningUntilFailure",
    "RunOnce",
    "Timeout",
    "Delay",
];

fn simple<N: TreeNode + Default + 'static>(factory: &mut Factory, model: NodeModel) {
    factory.register(model, |_| Ok(Box::new(N::default())));
}

pub(crate) fn register_builtins(f: &mut Factory) {
    use NodeKind::{Action, Control, Decorator};
    let m = NodeModel::new;
    simple::<AlwaysSuccess>(f, m("AlwaysSuccess", Action, vec![]));
    simple::<AlwaysFailure>(f, m("AlwaysFailure", Action, vec![]));
    simple::<Sequence>(f, m("Sequence", Control, vec![]));
    simple::<ReactiveSequence>(f, m("ReactiveSequence", Control, vec![]));
    simple::<SequenceWithMemory>(f, m("SequenceWithMemory", Control, vec![]));
    simple::<Fallback>(f, m("Fallback", Control, vec![]));
    simple::<ReactiveFallback>(f, m("ReactiveFallback", Control, vec![]));
    let parallel_ports = vec![
        input_port::<i32>("success_count")
            .with_default("-1")
            .described("children that must succeed; negative counts from the number of children"),
        input_port::<i32>("failure_count")
            .with_default("1")
            .described("children that must fail; negative counts from the number of children"),
    ];
    f.register(m("Parallel", Control, parallel_ports), |args| {
        Ok(Box::new(Parallel::new(args.child_count())))
    });
    let all_ports = vec![
        input_port::<i32>("max_failures")
            .with_default("1")
            .described("failures at which it fails; negative counts from the number of children"),
    ];
    f.register(m("ParallelAll", Control, all_ports), |args| {
        Ok(Box::new(ParallelAll::new(args.child_count())))
    });
    simple::<IfThenElse>(
        f,
        m("IfThenElse", Control, vec![]).with_children(2, Some(3)),
    );
    simple::<WhileDoElse>(
        f,
        m("WhileDoElse", Control, vec![]).with_children(2, Some(3)),
    );
    simple::<Inverter>(f, m("Inverter", Decorator, vec![]));
    simple::<ForceSuccess>(f, m("ForceSuccess", Decorator, vec![]));
    simple::<ForceFailure>(f, m("ForceFailure", Decorator, vec![]));
    let retry = vec![input_port::<i32>("num_attempts").described("attempts; -1 for no limit")];
    simple::<RetryUntilSuccessful>(f, m("RetryUntilSuccessful", Decorator, retry));
    let repeat = vec![input_port::<i32>("num_cycles").described("cycles; -1 for no limit")];
    simple::<Repeat>(f, m("Repeat", Decorator, repeat));
    simple::<KeepRunningUntilFailure>(f, m("KeepRunningUntilFailure", Decorator, vec![]));
    let run_once = vec![
        input_port::<bool>("then_skip")
            .with_default("true")
            .described("only false is supported: return the first result again"),
    ];
    f.register(m("RunOnce", Decorator, run_once), |args| {
        let skip = args.attribute("then_skip").unwrap_or("true");
        if bool::from_port_str(skip)? {
            return Err(
                "unsupported: RunOnce with then_skip=\"true\" (the default) returns \
                        SKIPPED, which this engine does not support; write then_skip=\"false\""
                    .to_owned(),
            );
        }
        Ok(Box::new(RunOnce::default()))
    });
    let timeout = vec![input_port::<u64>("msec").described("time limit in milliseconds")];
    simple::<Timeout>(f, m("Timeout", Decorator, timeout));
    let delay = vec![input_port::<u64>("delay_msec").described("wait in milliseconds")];
    simple::<Delay>(f, m("Delay", Decorator, delay));
}

//! Registration of the built-in nodes under their BehaviorTree.CPP names.

use crate::controls::{
    CASE_PORTS, Fallback, IfThenElse, Parallel, ParallelAll, ReactiveFallback, ReactiveSequence,
    Sequence, SequenceWithMemory, Switch, WhileDoElse,
};
use crate::decorators::{
    Delay, EntryUpdated, ForceFailure, ForceSuccess, Inverter, KeepRunningUntilFailure, Loop,
    Repeat, RetryUntilSuccessful, RunOnce, Timeout,
};
use crate::factory::{Factory, NodeModel};
use crate::leaves::{
    AlwaysFailure, AlwaysSuccess, SetBlackboard, Sleep, StatefulNode, UnsetBlackboard,
    WasEntryUpdated,
};
use crate::node::{NodeKind, TreeNode};
use crate::ports::{
    FromPortStr, entry_port, inout_port_or_text, input_port, input_port_any, output_port,
};
use crate::status::Status;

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
    "Switch2",
    "Switch3",
    "Switch4",
    "Switch5",
    "Switch6",
    "LoopInt",
    "LoopDouble",
    "LoopString",
    "LoopBool",
    "SetBlackboard",
    "UnsetBlackboard",
    "Sleep",
    "WasEntryUpdated",
    "SkipUnlessUpdated",
    "WaitValueUpdate",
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
            .described("after the first run, skipped (true) or the first result again (false)"),
    ];
    simple::<RunOnce>(f, m("RunOnce", Decorator, run_once));
    let timeout = vec![input_port::<u64>("msec").described("time limit in milliseconds")];
    simple::<Timeout>(f, m("Timeout", Decorator, timeout));
    let delay = vec![input_port::<u64>("delay_msec").described("wait in milliseconds")];
    simple::<Delay>(f, m("Delay", Decorator, delay));
    register_switches(f);
    register_loop::<i32>(f, "LoopInt");
    register_loop::<f64>(f, "LoopDouble");
    register_loop::<String>(f, "LoopString");
    register_loop::<bool>(f, "LoopBool");
    register_blackboard_nodes(f);
}

fn register_switches(f: &mut Factory) {
    for cases in 2..=CASE_PORTS.len() {
        let mut ports = vec![
            input_port::<String>("variable")
                .optional()
                .described("the value compared with the cases"),
        ];
        ports.extend(CASE_PORTS[..cases].iter().map(|port| {
            input_port::<String>(port)
                .optional()
                .described("the value that chooses this case's child")
        }));
        let model = NodeModel::new(&format!("Switch{cases}"), NodeKind::Control, ports)
            .with_children(cases + 1, Some(cases + 1));
        f.register(model, move |_| Ok(Box::new(Switch::new(cases))));
    }
}

fn register_loop<T: FromPortStr + Clone + 'static>(f: &mut Factory, id: &str) {
    let ports = vec![
        inout_port_or_text::<std::collections::VecDeque<T>>("queue")
            .described("the items, as {key} (consumed in place) or a literal such as 1;2;3"),
        input_port::<Status>("if_empty")
            .with_default("SUCCESS")
            .described("status when no item is left: SUCCESS, FAILURE or SKIPPED"),
        output_port::<T>("value")
            .cloning::<T>()
            .described("the item taken"),
    ];
    simple::<Loop<T>>(f, NodeModel::new(id, NodeKind::Decorator, ports));
}

fn register_blackboard_nodes(f: &mut Factory) {
    use NodeKind::{Action, Decorator};
    let set = vec![
        input_port_any("value").described("a literal, or {key} of the entry to copy"),
        entry_port("output_key").described("the entry written"),
    ];
    f.register(NodeModel::new("SetBlackboard", Action, set), |args| {
        let text = args.attribute("value").unwrap_or_default();
        let literal = crate::ports::blackboard_key(text)
            .is_none()
            .then(|| text.to_owned());
        Ok(Box::new(SetBlackboard::new(literal)))
    });
    let unset = vec![entry_port("key").described("the entry removed")];
    simple::<UnsetBlackboard>(f, NodeModel::new("UnsetBlackboard", Action, unset));
    let sleep = vec![input_port::<u64>("msec").described("wait in milliseconds")];
    f.register(NodeModel::new("Sleep", Action, sleep), |_| {
        Ok(Box::new(StatefulNode::new(Sleep::default())))
    });
    let entry = || vec![entry_port("entry").described("the entry checked")];
    simple::<WasEntryUpdated>(f, NodeModel::new("WasEntryUpdated", Action, entry()));
    f.register(
        NodeModel::new("SkipUnlessUpdated", Decorator, entry()),
        |_| Ok(Box::new(EntryUpdated::new(Status::Skipped))),
    );
    f.register(
        NodeModel::new("WaitValueUpdate", Decorator, entry()),
        |_| Ok(Box::new(EntryUpdated::new(Status::Running))),
    );
}

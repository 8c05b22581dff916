//! A classical behavior-tree engine whose node names and semantics follow
//! BehaviorTree.CPP v4 (checked against BehaviorTree.CPP 4.8.2 through its Python binding).
//! It is the classical-BT baseline of the reuse experiment and the base that
//! `structural_bt` builds on.
//!
//! # Using it
//!
//! ```
//! use classical_bt::{Factory, Status, input_port};
//!
//! let mut factory = Factory::new();
//! factory.register_simple_condition("IsBig", vec![input_port::<i32>("value")], |ctx| {
//!     Ok(ctx.input::<i32>("value")? > 10)
//! });
//! let xml = r#"
//!   <root BTCPP_format="4">
//!     <BehaviorTree ID="Main">
//!       <Fallback>
//!         <IsBig value="{n}"/>
//!         <AlwaysFailure/>
//!       </Fallback>
//!     </BehaviorTree>
//!   </root>"#;
//! let mut tree = factory.build_from_xml(xml, "<doc>").unwrap();
//! tree.blackboard().set("n", 42_i32).unwrap();
//! assert_eq!(tree.tick_once().unwrap(), Status::Success);
//! ```
//!
//! Custom leaves are a closure ([`Factory::register_simple_action`],
//! [`Factory::register_simple_condition`]), a [`StatefulAction`] impl
//! ([`Factory::register_stateful_action`]) or any [`TreeNode`] ([`Factory::register`]);
//! custom control nodes are [`TreeNode`]s that tick their children through [`TickCtx`].
//!
//! # The supported subset of BehaviorTree.CPP v4
//!
//! - Statuses Idle, Running, Success, Failure and Skipped. As in BehaviorTree.CPP 4.8.2, a
//!   node that returns Skipped keeps the status it had, and every control node and
//!   decorator treats a skipped child as BehaviorTree.CPP does (each node's docs have the
//!   table): sequences and fallbacks pass over it and are skipped themselves when all
//!   their children were; the parallels count it apart; a skipped IfThenElse or
//!   WhileDoElse condition is an error.
//! - Controls: Sequence, ReactiveSequence, SequenceWithMemory, Fallback, ReactiveFallback,
//!   Parallel (`success_count`, `failure_count`), ParallelAll (`max_failures`),
//!   IfThenElse, WhileDoElse, Switch2 .. Switch6 (`variable`, `case_N`).
//! - Decorators: Inverter, ForceSuccess, ForceFailure, RetryUntilSuccessful
//!   (`num_attempts`), Repeat (`num_cycles`), KeepRunningUntilFailure, RunOnce
//!   (`then_skip`, default true), Timeout (`msec`), Delay (`delay_msec`), LoopInt,
//!   LoopDouble, LoopString, LoopBool (`queue` as `{key}` or a literal such as `1;2;3`,
//!   `value`, `if_empty`), SkipUnlessUpdated and WaitValueUpdate (`entry`).
//! - Leaves: AlwaysSuccess, AlwaysFailure, SetBlackboard (`value`, `output_key`),
//!   UnsetBlackboard (`key`), WasEntryUpdated (`entry`), Sleep (`msec`), and registered
//!   actions and conditions. Timeout, Delay and Sleep run on an injectable [`Clock`].
//! - Blackboard entries count their writes, as BehaviorTree.CPP's `sequence_id`
//!   ([`BlackboardScope::sequence_id`]); its wall-clock stamp of each write is not kept.
//! - XML: `<root BTCPP_format="4" main_tree_to_execute="...">`, several
//!   `<BehaviorTree ID>`, node elements by registered ID or in the explicit form
//!   `<Action ID="...">`, `name` attributes, ports as attributes (literals parsed into the
//!   port's type, `{key}` and `{=}` blackboard pointers, defaults), `<SubTree ID=...>` with
//!   explicit remapping (`port="{key}"` or a literal).
//! - Rejected with an "unsupported" error, never ignored: scripting (`Script`,
//!   `ScriptCondition`, `Precondition`), attributes starting with `_` (the pre- and
//!   post-conditions `_skipIf`, `_while`, `_successIf`, `_onSuccess`, ..., and
//!   `_autoremap`), `<TreeNodesModel>`, `<include>`, and the other BehaviorTree.CPP nodes
//!   not listed above (ManualSelector, AsyncSequence, AsyncFallback, SubTreePlus,
//!   PopFromQueue, TryCatch).
//!
//! Differences from BehaviorTree.CPP that do not change results: the observer reports one
//! change per tick result (BehaviorTree.CPP also reports the intermediate Running that a
//! control node sets at the start of its tick, and a control node that then returns
//! Skipped stays Running there, Idle here); Timeout checks its deadline at the start of
//! each tick instead of from a timer thread, and Sleep at each tick instead of waking the
//! tree up. Wake-up signals work as in BehaviorTree.CPP: SequenceWithMemory,
//! RetryUntilSuccessful and Repeat return Running with a wake-up after a child that
//! finished synchronously, and `tick_once` ticks the root again at once.
//!
//! Differences that do: halting SkipUnlessUpdated or WaitValueUpdate halts its running
//! child (BehaviorTree.CPP 4.8.2 leaves it Running, never halted); SetBlackboard's
//! `output_key` and UnsetBlackboard's `key` name the entry as `key` or `{key}`
//! (BehaviorTree.CPP reads `{key}` there as an entry holding the name); SetBlackboard copies
//! a `{key}` value only if it is text or of a type some [`input_port`] (or a Loop's
//! `value`) declares, since other types cannot be cloned.
//!
//! The conformance tests (`tests/conformance/`, see its README) compare traces with
//! BehaviorTree.CPP 4.8.2 itself for every node above except Sleep (tested on a manual
//! clock in `tests/halting_and_time.rs`).
//!
//! # BehaviorTree.CPP versus the paper's Algorithms 6-8
//!
//! The paper's pseudocode describes the textbook nodes; this engine follows
//! BehaviorTree.CPP, and the differences are:
//! - Algorithm 6 (Sequence: tick from the first child every time, return on Running or
//!   Failure) is BehaviorTree.CPP's **ReactiveSequence**. BehaviorTree.CPP's plain
//!   **Sequence** resumes at the running child without re-ticking the ones that already
//!   succeeded.
//! - Algorithm 7 (Fallback, likewise) is **ReactiveFallback**; the plain **Fallback**
//!   resumes at the running child.
//! - In both reactive nodes, a child returning Running halts every other child (a running
//!   later child is halted when an earlier child starts running), and finishing resets all
//!   children; the pseudocode says nothing about halting.
//! - Algorithm 8 (Parallel: tick all N children, then compare the counts with M and
//!   N - M) differs from BehaviorTree.CPP's **Parallel** in that the latter does not
//!   re-tick children that already finished in the current run, checks its thresholds
//!   after each child (so it can decide before ticking the rest), fails as soon as
//!   `failure_count` children failed or success became impossible, and halts the children
//!   still running when it decides. Thresholds may be negative (`-1` = all children).
//!
//! # Performance
//!
//! `benches/tick.rs` (criterion, release build, one run on an idle 2-core machine of this
//! project, 2026-12-13), per root tick and per node-tick, with `bonsai-bt` 0.14 on the same
//! shapes in the same run (its figures include the `reset_bt` a finished bonsai tree needs
//! before it can run again):
//!
//! | tree | nodes | classical_bt | per node-tick | bonsai-bt |
//! |---|---|---|---|---|
//! | (a) Sequence of 1000 AlwaysSuccess | 1001 | 8.68 µs | 8.7 ns | 13.45 µs |
//! | (b) chain of 10 Sequences | 11 | 122 ns | 11.1 ns | 1.43 µs |
//! | (c) binary tree of Sequences, depth 10 | 1023 | 10.9 µs | 10.6 ns | 139 µs |
//!
//! Loading a generated 10,000-node XML tree takes 76 ms. Steady-state ticks allocate
//! nothing (`tests/zero_alloc.rs`). SKIPPED changed the instructions per tick of these
//! shapes by -0.6 % (a) and +2.2 % (c); the counts, and why a debug-built `harness bt
//! bench` used to report more than this benchmark, are in the workspace's
//! `docs/results.md` (issue 13).
#![deny(missing_docs)]

mod blackboard;
mod builtins;
mod clock;
mod context;
pub mod controls;
pub mod decorators;
mod document;
mod error;
mod factory;
pub mod leaves;
mod node;
mod observer;
mod ports;
pub mod scripted;
mod status;
mod subtree;
mod tree;
pub mod xml;

pub use blackboard::{Blackboard, BlackboardScope};
pub use builtins::BUILTIN_NODES;
pub use clock::{Clock, ManualClock, SystemClock};
pub use context::TickCtx;
pub use document::{NodeSpec, TreeDef, TreeDocument};
pub use error::{BtError, BtErrorDetail, BtErrorKind, LoadError, LoadErrorKind, Position};
pub use factory::{BuildArgs, Factory, NodeModel};
pub use leaves::StatefulAction;
pub use node::{NodeKind, TreeNode};
pub use observer::{Observer, StatusChange};
pub use ports::{
    FromPortStr, PortDecl, PortDirection, inout_port, input_port, input_port_of, output_port,
};
pub use status::Status;
pub use subtree::SubTreeNode;
pub use tree::{NodeInfo, Tree};

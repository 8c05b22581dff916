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
//! A built tree lists its nodes ([`Tree::nodes`]) and the Rust type behind each
//! ([`Tree::rust_types`]); a [`BuildWatch`] collects those of every tree built on the thread
//! while it lives.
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
//!   IfThenElse, WhileDoElse, Switch2 .. Switch6 (`variable`, `case_N`), AsyncSequence
//!   and AsyncFallback (a Sequence or Fallback that returns Running with a wake-up after a
//!   child that finished in one tick, so that reactive ancestors re-check in between).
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
//!   `<BehaviorTree ID>` or one unnamed `<BehaviorTree>`, node elements by registered ID or
//!   in the explicit form `<Action ID="...">`, `name` attributes, ports as attributes
//!   (literals parsed into the port's type, `{key}` and `{=}` blackboard pointers,
//!   defaults), `<SubTree ID=...>` with explicit remapping (`port="{key}"` or a literal).
//!   A blackboard entry that a string port declared may feed a port of another type, which
//!   converts its text when it reads it (BehaviorTree.CPP's `convertFromString`).
//! - `<TreeNodesModel>` as Groot2 saves it ([`ModelDef`]): a SubTree model's port defaults
//!   apply to the SubTree instances that do not remap those ports, and a port without a
//!   default must be remapped, as in BehaviorTree.CPP; node models are kept for tools
//!   ([`Factory::register_stubs`]) and written back. [`Factory::tree_nodes_model`] writes
//!   the models of the registered nodes for Groot2, with BehaviorTree.CPP's type names
//!   ([`PortDecl::btcpp_type`]).
//! - Attributes that do not start with a letter and are not pre/post conditions (Groot2's
//!   `_collapsed`, `_description`, `_uid`, ...) are ignored, as BehaviorTree.CPP ignores
//!   them, and kept for writing back; so are the attributes of `<BehaviorTree>` and `<root>`.
//! - Projects of several files ([`Factory::register_behavior_tree_from_file`],
//!   [`Factory::register_behavior_tree_from_text`],
//!   [`Factory::register_behavior_trees_from_dir`], then [`Factory::build_tree`] by ID),
//!   with errors naming the file that defines the node at fault; `<include path>` read
//!   relative to the including file. [`check::check_files`] checks a project offline.
//! - XML leniencies of BehaviorTree.CPP's reader, each read with a [`LoadWarning`] in
//!   [`TreeDocument::warnings`]: an unescaped `&` or `<` in an attribute value, text before
//!   `<root>`, elements of `<root>` other than trees, models and includes (ignored), a tree
//!   ID defined twice (the last one is used), no `BTCPP_format`.
//! - Limits with a clear error: elements nested deeper than [`xml::MAX_NESTING`] (499, as
//!   BehaviorTree.CPP's reader), a built tree deeper than [`MAX_TREE_DEPTH`] with its
//!   SubTrees expanded, scripts nested deeper than 200 levels.
//! - Scripting (BehaviorTree.CPP's scripting language, see below): Script, ScriptCondition
//!   (`code`) and Precondition (`if`, `else`); the pre-conditions `_failureIf`,
//!   `_successIf`, `_skipIf`, `_while` and post-conditions `_onSuccess`, `_onFailure`,
//!   `_onHalted`, `_post` on any node; `_autoremap` on SubTree; enum names for scripts
//!   ([`Factory::register_scripting_enum`]); [`script_port`] for scripts in custom nodes.
//!
//! # Not supported
//!
//! Rejected with an error naming file and position, never ignored:
//! - a script read from the blackboard (`code="{key}"`: scripts are parsed when the tree
//!   is built);
//! - `<include ros_pkg="...">` with a relative path (finding a ROS package needs ROS);
//! - the BehaviorTree.CPP nodes that its `BehaviorTreeFactory` does not register by default
//!   (ManualSelector, SubTreePlus, PopFromQueue, TryCatch). Every node that BehaviorTree.CPP
//!   4.8.2's factory registers by default is provided;
//! - a literal on an inout port whose type cannot be written as text ([`inout_port`]; use
//!   [`inout_port_any`] or a type that converts from text);
//! - a required input port left out without a default (BehaviorTree.CPP fails only when
//!   the node reads it);
//! - include cycles (BehaviorTree.CPP recurses without end).
//!
//! Not provided at all: JSON conversion of port values, the Groot2 publisher and loggers,
//! BehaviorTree.CPP's plugins (`registerFromPlugin`), coroutine and threaded actions.
//!
//! # Scripts
//!
//! The language is BehaviorTree.CPP 4.8.2's, checked against it on thousands of random
//! expressions (`tests/script_reference.rs`) and in conformance traces that print
//! blackboard entries: assignment (`:=` creates an entry, `=` assigns an existing one,
//! `+= -= *= /=`), arithmetic, comparison chains, `&& || !`, `& | ^ ~`, the ternary
//! `?:`, parentheses, strings in single or double quotes joined with `..`, integers
//! (also `0x..`), reals, `true`/`false`, registered enum names, keys (`@key` for the root
//! tree), statements separated by `;`. Its typing is BehaviorTree.CPP's: arithmetic,
//! comparisons and logic yield reals; an entry keeps the type of the port that declares it
//! or of the first value a script assigns, and a later assignment converts without loss
//! or is a tick error naming the script and the entry. BehaviorTree.CPP's grammar quirks
//! are kept: `+ -` and `* /` group to the right (`2 - 3 - 4` is 3); one expression outside
//! parentheses uses arithmetic, bitwise or `..` operators, not a mix; `&&` and `||` have one
//! precedence and evaluate both sides; the ternary and assignments do not chain. Scripts
//! are parsed once, when the tree is built: a syntax error is a load error with the file,
//! line and column of the attribute and the column inside the script. Differences: an
//! assignment whose left side is not an entry (`3 := 4`) is a load error (a tick error in
//! BehaviorTree.CPP); assigning a value that does not convert to a port-declared type is
//! an error when the script runs (BehaviorTree.CPP stores it and fails when the port is
//! read); an `_onHalted` script's error is returned by the node's next tick, since a halt
//! cannot fail. A node without condition attributes is not wrapped and costs nothing; a
//! ScriptCondition comparing two numeric entries allocates nothing per tick.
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
//! Steady-state ticks allocate nothing (`tests/zero_alloc.rs`), and scripts add nothing to
//! nodes without condition attributes. `benches/tick.rs` (criterion) and
//! `benches/btcpp_speed.py` (against BehaviorTree.CPP 4.8.2 in the same run) measure the
//! tick path; their figures, with the commands that made them, are in the workspace's
//! `docs/results.md` (issues 13, 20 and 27).
#![deny(missing_docs)]

mod blackboard;
mod builtins;
pub mod check;
mod clock;
mod conditions;
mod context;
pub mod controls;
pub mod decorators;
mod document;
mod error;
mod factory;
mod introspect;
pub mod leaves;
mod node;
mod nodes_model;
mod observer;
mod ports;
pub mod project;
mod script;
pub mod scripted;
mod status;
mod stubs;
mod subtree;
mod tree;
pub mod xml;

pub use blackboard::{Blackboard, BlackboardScope};
pub use builtins::BUILTIN_NODES;
pub use clock::{Clock, ManualClock, SystemClock};
pub use context::TickCtx;
pub use document::{Include, LoadWarning, ModelDef, ModelPort, NodeSpec, TreeDef, TreeDocument};
pub use error::{BtError, BtErrorDetail, BtErrorKind, LoadError, LoadErrorKind, Position};
pub use factory::{BuildArgs, Factory, MAX_TREE_DEPTH, NodeModel};
pub use introspect::{BuildWatch, RustType};
pub use leaves::StatefulAction;
pub use node::{NodeKind, TreeNode};
pub use observer::{Observer, StatusChange};
pub use ports::{
    FromPortStr, PortDecl, PortDirection, inout_port, inout_port_any, input_port, input_port_any,
    input_port_of, output_port, output_port_any,
};
pub use script::script_port;
pub use status::Status;
pub use subtree::SubTreeNode;
pub use tree::{NodeInfo, Tree};

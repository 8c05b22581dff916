//! Structural-BT: reusable behavior-tree structures for the interaction pipelines between
//! sensing, planning and acting (the paper's sections 4.2-5.3), built on `classical_bt`.
//! It is the framework under study in the reuse experiment.
//!
//! A task writes only its customization points, three small traits with its own types:
//! [`Sensor`] (observation or problem from sensory input), [`Planner`] (problem to plan)
//! and [`Actor`] (execute one operator, stop on halt). The framework provides:
//!
//! - the sensing, planning and acting action nodes wrapping them ([`nodes`]), registered
//!   by name with a [`Framework`] so they can be used as XML elements;
//! - the structures ([`structures`]): **S-P** (`SensePlan`), **P-A/S** (a sequence with
//!   iteration, registered per plan type, which restarts its plan after a halt or, with
//!   `on_halt="resume"`, resumes at the interrupted operator), **S-A** (`SenseAct`);
//! - plans ([`plan`]): sequential, single next operator, contingent (policy graph, cycles
//!   allowed), and the [`Plan`] trait through which a planner's own plan type is executed;
//! - the five paradigms as compositions ([`paradigms`]) and builders that wire the
//!   structures' data flow ([`compose`]);
//! - failure reasons on `last_error` ports and a failure observer ([`Failure`]);
//! - introspection of the structures in a built tree ([`Framework::elements`]).
//!
//! It knows nothing about any robot, simulator or task.
//!
//! ```
//! use structural_bt::{Act, Actor, Framework, Planner, Sensor, SequentialPlan};
//! use structural_bt::compose::{handling, plan_act_sense, sense_plan};
//! use structural_bt::paradigms::hierarchical;
//! use classical_bt::{NodeSpec, Status, TreeDocument};
//!
//! struct Goal;
//! impl Sensor for Goal {
//!     type Input = ();
//!     type Output = u32;
//!     fn sense(&mut self, _: &()) -> Result<u32, String> { Ok(2) }
//! }
//! struct Steps;
//! impl Planner for Steps {
//!     type Problem = u32;
//!     type Plan = SequentialPlan<String>;
//!     fn plan(&mut self, n: &u32) -> Result<Self::Plan, String> {
//!         Ok(SequentialPlan::new(vec!["step".to_owned(); *n as usize]))
//!     }
//! }
//! struct Walk;
//! impl Actor for Walk {
//!     type Operator = String;
//!     fn resume(&mut self, _: &String) -> Act { Act::Success }
//! }
//!
//! let mut framework = Framework::new();
//! framework
//!     .sensor("Goal", || Goal)
//!     .planner("Steps", || Steps)
//!     .actor("Walk", || Walk)
//!     .plan_act_sense::<SequentialPlan<String>>("Execute");
//! let root = hierarchical(
//!     sense_plan(NodeSpec::new("Goal"), NodeSpec::new("Steps"), "plan"),
//!     plan_act_sense("Execute", "plan", [handling(NodeSpec::new("Walk"), &["step"])]),
//! );
//! let mut tree = framework.build(TreeDocument::single("Main", root)).unwrap();
//! assert_eq!(tree.tick_once().unwrap(), Status::Running); // first step done
//! assert_eq!(tree.tick_once().unwrap(), Status::Success); // second step, plan complete
//! ```
//!
//! # Halts and reactions
//!
//! A reaction preempts the plan, or a lower-priority reaction, through a ReactiveFallback
//! (the reactive layer, the hybrid paradigm's execution), which follows BehaviorTree.CPP's
//! order within one tick:
//!
//! - **A reaction starts.** The children are ticked in priority order; the S-A structure
//!   whose condition holds ticks its actor ([`Actor::start`]), which returns Running; only
//!   then are the other children halted, so the preempted actor's [`Actor::halt`] runs
//!   *after* the reaction's first command, in the same tick.
//! - **A reaction ends because its condition no longer holds.** Its S-A structure halts its
//!   own actor first and fails; the fallback goes on to the next child in the same tick, so
//!   the resumed operator's [`Actor::start`] runs after the reaction's halt.
//! - **A reaction's actor succeeds.** Nothing is halted (the actor is no longer running);
//!   under [`paradigms::hybrid`] the tick ends there and the plan resumes on the next tick.
//!
//! The race: an actor whose `halt` commands an actuator that the reaction also commands
//! (for example a stop of the robot's base) overwrites, in the tick a reaction starts, the
//! reaction's first command. The pattern that avoids it: **a halt releases, it does not
//! command**. An actor's `halt` forgets its goal, cancels what it started and resets its
//! controller; whoever runs next commands the shared actuator (in the cases above, someone
//! runs next in the same tick), and the loop that owns the tree stops the robot when the
//! tree finishes or is halted from outside. A halt may still command an actuator that no
//! other branch uses. The order is tested in `tests/structural/paradigms.rs`.
#![deny(missing_docs)]

mod actor;
pub mod compose;
mod failure;
mod framework;
mod introspect;
pub mod nodes;
pub mod paradigms;
pub mod plan;
mod planner;
mod routing;
mod sensor;
pub mod structures;

pub use actor::{Act, Actor};
pub use failure::{Failure, FailureReason};
pub use framework::Framework;
pub use introspect::{Element, Role};
pub use plan::{ContingentPlan, Next, NextOperator, Operator, Plan, SequentialPlan};
pub use planner::Planner;
pub use sensor::Sensor;

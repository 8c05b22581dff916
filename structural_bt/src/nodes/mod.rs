//! The sensing, planning and acting action nodes (paper Definitions 12-14) that wrap a
//! task's [`crate::Sensor`], [`crate::Planner`] and [`crate::Actor`] and move their data
//! through typed blackboard ports.

mod acting;
mod condition;
mod planning;
mod sensing;

pub use acting::ActingNode;
pub use condition::SensingCondition;
pub use planning::PlanningNode;
pub use sensing::SensingNode;

use std::any::{Any, TypeId};

use classical_bt::{PortDecl, input_port};

/// The `handles` port of acting and sensing nodes: the `;`-separated operator names the
/// node executes inside a P-A/S structure.
pub(crate) fn handles_port() -> PortDecl {
    input_port::<String>("handles")
        .with_default("")
        .described("operators this node executes in a P-A/S structure, separated by `;`")
}

/// Whether a sensor needs an `input` port (its `Input` is not `()`).
pub(crate) fn has_input<T: 'static>() -> bool {
    TypeId::of::<T>() != TypeId::of::<()>()
}

/// The `()` input of a sensor without `input` port.
pub(crate) fn unit_input<T: 'static>() -> &'static T {
    let unit: &'static dyn Any = &();
    unit.downcast_ref::<T>()
        .expect("only called for sensors whose Input is ()")
}

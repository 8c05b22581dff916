//! The reusable structures (paper section 5.3): the control nodes at the root of the S-P,
//! P-A/S and S-A subtrees.

mod plan_act_sense;
mod routes;
mod sense_act;
mod sense_plan;

pub use plan_act_sense::{OnHalt, PlanActSense};
pub use routes::Route;
pub use sense_act::SenseAct;
pub use sense_plan::{Replan, SensePlan};

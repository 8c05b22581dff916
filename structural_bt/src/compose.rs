//! Builders of the three structures as tree descriptions, wiring their internal data flow,
//! so a composition is written in a few lines of Rust (or as XML with the same elements).

use classical_bt::NodeSpec;

fn key(name: &str) -> String {
    format!("{{{name}}}")
}

/// An S-P structure: `sensor` writes the problem, `planner` reads it and writes the plan
/// to `{plan}`; the structure counts its plans in `{<plan>.id}`.
///
/// ```text
/// SensePlan    plan_id -> {<plan>.id}
/// ├── sensor   output  -> {<plan>.problem}
/// └── planner  problem <- {<plan>.problem}, plan -> {<plan>}
/// ```
pub fn sense_plan(sensor: NodeSpec, planner: NodeSpec, plan: &str) -> NodeSpec {
    let problem = key(&format!("{plan}.problem"));
    NodeSpec::new("SensePlan")
        .attr("plan_id", &key(&format!("{plan}.id")))
        .child(sensor.attr("output", &problem))
        .child(planner.attr("problem", &problem).attr("plan", &key(plan)))
}

/// A P-A/S structure of type `executor` (as registered with
/// [`crate::Framework::plan_act_sense`]) executing the plan in `{plan}` (taking a new one
/// when the `{<plan>.id}` of an S-P structure changes) with `children`: an optional
/// planning node first, then acting and sensing nodes made with [`handling`].
pub fn plan_act_sense(
    executor: &str,
    plan: &str,
    children: impl IntoIterator<Item = NodeSpec>,
) -> NodeSpec {
    NodeSpec::new(executor)
        .attr("plan", &key(plan))
        .attr("plan_id", &key(&format!("{plan}.id")))
        .children(children)
}

/// An acting or sensing node that executes `operators` inside a P-A/S structure.
pub fn handling(node: NodeSpec, operators: &[&str]) -> NodeSpec {
    node.attr("handles", &operators.join(";"))
}

/// An S-A structure: when `condition` holds, the reaction it found is executed by `actor`.
///
/// ```text
/// SenseAct
/// ├── condition  output   -> {<condition>.reaction}
/// └── actor      operator <- {<condition>.reaction}
/// ```
pub fn sense_act(condition: NodeSpec, actor: NodeSpec) -> NodeSpec {
    let name = condition.name.as_deref().unwrap_or(&condition.node_type);
    let reaction = key(&format!("{name}.reaction"));
    NodeSpec::new("SenseAct")
        .child(condition.attr("output", &reaction))
        .child(actor.attr("operator", &reaction))
}

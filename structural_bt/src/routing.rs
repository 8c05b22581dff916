//! Operator routing of a P-A/S node, computed when the node is built from its children's
//! descriptions: the first child may plan; every other child acts or senses and names the
//! operators it handles in its `handles` port.

use std::collections::HashMap;

use classical_bt::NodeSpec;

use crate::introspect::Role;
use crate::structures::Route;

/// The route of each child of the P-A/S node `pas`, or why the children do not fit.
pub(crate) fn route_children(
    pas: &str,
    children: &[NodeSpec],
    roles: &HashMap<String, Role>,
) -> Result<Vec<Route>, String> {
    let mut routes = Vec::new();
    for (i, child) in children.iter().enumerate() {
        let at = format!("child at line {}, column {}", child.line, child.column);
        let handles: Vec<String> = child
            .attribute("handles")
            .unwrap_or("")
            .split(';')
            .map(str::trim)
            .filter(|n| !n.is_empty())
            .map(str::to_owned)
            .collect();
        let ty = &child.node_type;
        let route = match (roles.get(ty), handles.is_empty()) {
            (Some(Role::Planning), _) if i == 0 => Route::Planning,
            (Some(Role::Planning), _) => {
                return Err(format!(
                    "planning node `{ty}` must be the first child of `{pas}` ({at})"
                ));
            }
            (Some(Role::Acting), false) => Route::Acting(handles),
            (Some(Role::Sensing), false) => Route::Sensing(handles),
            (Some(Role::Acting | Role::Sensing), true) => {
                return Err(format!(
                    "`{ty}` under `{pas}` needs `handles` (operator names; {at})"
                ));
            }
            _ => {
                return Err(format!(
                    "`{ty}` cannot be a child of `{pas}`: children are a planning node (first) \
                     and acting or sensing nodes registered with the framework ({at})"
                ));
            }
        };
        if let Some(name) = routes.iter().find_map(|r: &Route| match (r, &route) {
            (Route::Acting(a) | Route::Sensing(a), Route::Acting(b) | Route::Sensing(b)) => {
                a.iter().find(|n| b.contains(n))
            }
            _ => None,
        }) {
            return Err(format!(
                "operator `{name}` is handled by two children of `{pas}` ({at})"
            ));
        }
        routes.push(route);
    }
    Ok(routes)
}

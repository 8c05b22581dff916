//! The routing pass run before a tree is built: every P-A/S node gets a `routes`
//! attribute made from its children's `handles`, since a node builder sees only its own
//! attributes. A `routes` already there (a routed document written back as XML) must
//! match.

use std::collections::HashMap;

use classical_bt::{LoadError, LoadErrorKind, NodeSpec, Position, TreeDocument};

use crate::introspect::Role;
use crate::structures::{Route, encode_routes};

/// Adds `routes` to every P-A/S node of every tree in `doc`.
pub(crate) fn route_document(
    doc: &mut TreeDocument,
    roles: &HashMap<String, Role>,
) -> Result<(), LoadError> {
    let source = doc.source.clone();
    for tree in &mut doc.trees {
        route_node(&mut tree.root, roles, &source)?;
    }
    Ok(())
}

fn route_node(
    spec: &mut NodeSpec,
    roles: &HashMap<String, Role>,
    source: &str,
) -> Result<(), LoadError> {
    for child in &mut spec.children {
        route_node(child, roles, source)?;
    }
    if roles.get(&spec.node_type) != Some(&Role::PlanActSense) {
        return Ok(());
    }
    let error = |at: &NodeSpec, message: String| LoadError {
        position: Position {
            source: source.to_owned(),
            line: at.line,
            column: at.column,
        },
        kind: LoadErrorKind::Structure(message),
    };
    let pas = &spec.node_type;
    let mut routes = Vec::new();
    for (i, child) in spec.children.iter().enumerate() {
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
                let message = format!("planning node `{ty}` must be the first child of `{pas}`");
                return Err(error(child, message));
            }
            (Some(Role::Acting), false) => Route::Acting(handles),
            (Some(Role::Sensing), false) => Route::Sensing(handles),
            (Some(Role::Acting | Role::Sensing), true) => {
                let message = format!("`{ty}` under `{pas}` needs `handles` (operator names)");
                return Err(error(child, message));
            }
            _ => {
                let message = format!(
                    "`{ty}` cannot be a child of `{pas}`: children are a planning node (first) \
                     and acting or sensing nodes registered with the framework"
                );
                return Err(error(child, message));
            }
        };
        if let Some(name) = routes.iter().find_map(|r: &Route| match (r, &route) {
            (Route::Acting(a) | Route::Sensing(a), Route::Acting(b) | Route::Sensing(b)) => {
                a.iter().find(|n| b.contains(n))
            }
            _ => None,
        }) {
            let message = format!("operator `{name}` is handled by two children of `{pas}`");
            return Err(error(child, message));
        }
        routes.push(route);
    }
    let routes = encode_routes(&routes);
    match spec.attribute("routes") {
        None => spec.attributes.push(("routes".to_owned(), routes)),
        Some(given) if given == routes => {}
        Some(given) => {
            let message = format!(
                "`{pas}`: `routes` is made from the children's `handles` (`{routes}`), but \
                 `{given}` is written; leave it out"
            );
            return Err(error(spec, message));
        }
    }
    Ok(())
}

//! Operator routing of a P-A/S structure: which child plans, and which operators each
//! acting or sensing child handles.

/// The role of one child of a P-A/S structure.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Route {
    /// The planning child (only the first child), which writes the plan.
    Planning,
    /// An acting child, with the operators it executes.
    Acting(Vec<String>),
    /// A sensing child, with the operators it executes; it returns an observation.
    Sensing(Vec<String>),
}

impl Route {
    /// Whether this child executes operator `name`.
    pub fn handles(&self, name: &str) -> bool {
        match self {
            Route::Planning => false,
            Route::Acting(names) | Route::Sensing(names) => names.iter().any(|n| n == name),
        }
    }
}

/// The text form carried in the P-A/S node's `routes` attribute:
/// `plan|act:a;b|sense:c`.
pub(crate) fn encode_routes(routes: &[Route]) -> String {
    let parts: Vec<String> = routes
        .iter()
        .map(|r| match r {
            Route::Planning => "plan".to_owned(),
            Route::Acting(names) => format!("act:{}", names.join(";")),
            Route::Sensing(names) => format!("sense:{}", names.join(";")),
        })
        .collect();
    parts.join("|")
}

/// Reads [`encode_routes`]'s text.
pub(crate) fn decode_routes(text: &str) -> Result<Vec<Route>, String> {
    let names = |list: &str| list.split(';').map(str::to_owned).collect();
    text.split('|')
        .map(|part| match part.split_once(':') {
            None if part == "plan" => Ok(Route::Planning),
            Some(("act", list)) => Ok(Route::Acting(names(list))),
            Some(("sense", list)) => Ok(Route::Sensing(names(list))),
            _ => Err(format!("malformed route `{part}`")),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn routes_round_trip_through_text() {
        let routes = vec![
            Route::Planning,
            Route::Acting(vec!["goto".into(), "turn".into()]),
            Route::Sensing(vec!["look".into()]),
        ];
        let text = encode_routes(&routes);
        assert_eq!(text, "plan|act:goto;turn|sense:look");
        assert_eq!(decode_routes(&text), Ok(routes));
        assert!(decode_routes("plan|jump:x").is_err());
        assert!(Route::Acting(vec!["goto".into()]).handles("goto"));
        assert!(!Route::Planning.handles("plan"));
    }
}

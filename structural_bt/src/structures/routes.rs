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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_route_handles_only_its_own_operators() {
        assert!(Route::Acting(vec!["goto".into()]).handles("goto"));
        assert!(!Route::Sensing(vec!["look".into()]).handles("goto"));
        assert!(!Route::Planning.handles("plan"));
    }
}

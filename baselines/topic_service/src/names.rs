//! ROS 2 names: validation and resolution of relative and private (`~/`) names against a
//! node's namespace.

use crate::error::{Error, Result};

/// Checks a node's base name: letters, digits and underscores, not starting with a digit.
pub(crate) fn validate_node_name(name: &str) -> Result<()> {
    let invalid = |reason| Error::InvalidName {
        name: name.to_owned(),
        reason,
    };
    if name.is_empty() {
        return Err(invalid("a node name must not be empty"));
    }
    if !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Err(invalid(
            "a node name may only contain letters, digits and '_'",
        ));
    }
    if name.starts_with(|c: char| c.is_ascii_digit()) {
        return Err(invalid("a node name must not start with a digit"));
    }
    Ok(())
}

/// Checks a namespace (absolute, such as `/` or `/robot1`) and returns it normalized
/// without a trailing slash, except the root `/`.
pub(crate) fn normalize_namespace(namespace: &str) -> Result<String> {
    let namespace = if namespace.is_empty() { "/" } else { namespace };
    if !namespace.starts_with('/') {
        return Err(Error::InvalidName {
            name: namespace.to_owned(),
            reason: "a namespace must be absolute (start with '/')",
        });
    }
    if namespace == "/" {
        return Ok("/".to_owned());
    }
    let trimmed = namespace.trim_end_matches('/');
    validate_absolute(trimmed)?;
    Ok(trimmed.to_owned())
}

/// The fully qualified name of `name` used by the node `node_name` in `namespace`:
/// absolute names stay, `~/x` becomes `<namespace>/<node>/x`, others `<namespace>/x`.
pub(crate) fn resolve(namespace: &str, node_name: &str, name: &str) -> Result<String> {
    let base = |ns: &str| {
        if ns == "/" {
            String::new()
        } else {
            ns.to_owned()
        }
    };
    let resolved = if name.starts_with('/') {
        name.to_owned()
    } else if let Some(rest) = name.strip_prefix("~/") {
        format!("{}/{node_name}/{rest}", base(namespace))
    } else if name == "~" {
        format!("{}/{node_name}", base(namespace))
    } else {
        format!("{}/{name}", base(namespace))
    };
    validate_absolute(&resolved).map_err(|_| Error::InvalidName {
        name: name.to_owned(),
        reason: "a topic or service name may only contain letters, digits, '_' and '/', \
                 must not end with '/', repeat '/' or '_', or start a token with a digit",
    })?;
    Ok(resolved)
}

fn validate_absolute(name: &str) -> Result<()> {
    let invalid = |reason| Error::InvalidName {
        name: name.to_owned(),
        reason,
    };
    if name.len() < 2 || !name.starts_with('/') {
        return Err(invalid(
            "a resolved name must be '/' followed by at least one token",
        ));
    }
    if name.ends_with('/') {
        return Err(invalid("a name must not end with '/'"));
    }
    if name.contains("//") || name.contains("__") {
        return Err(invalid("a name must not repeat '/' or '_'"));
    }
    for token in name[1..].split('/') {
        if !token.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(invalid(
                "a name may only contain letters, digits, '_' and '/'",
            ));
        }
        if token.starts_with(|c: char| c.is_ascii_digit()) {
            return Err(invalid("a name token must not start with a digit"));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_resolve_like_ros2() {
        assert_eq!(resolve("/", "talker", "chatter").unwrap(), "/chatter");
        assert_eq!(
            resolve("/robot1", "talker", "chatter").unwrap(),
            "/robot1/chatter"
        );
        assert_eq!(resolve("/robot1", "talker", "/scan").unwrap(), "/scan");
        assert_eq!(
            resolve("/", "talker", "~/status").unwrap(),
            "/talker/status"
        );
        assert_eq!(
            resolve("/a", "talker", "~/status").unwrap(),
            "/a/talker/status"
        );
    }

    #[test]
    fn bad_names_are_rejected() {
        for bad in ["", "/", "a//b", "a/", "2fast", "a b", "x__y"] {
            assert!(
                resolve("/", "n", bad).is_err(),
                "{bad:?} should be rejected"
            );
        }
        assert!(validate_node_name("9lives").is_err());
        assert!(validate_node_name("wander_node").is_ok());
        assert!(normalize_namespace("relative").is_err());
        assert_eq!(normalize_namespace("/robot1/").unwrap(), "/robot1");
    }
}

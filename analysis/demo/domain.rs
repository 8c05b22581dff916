//! Demo domain model shared by the demo implementations. The demo is read by the reuse
//! analyzer only (it is in no crate and never compiled); it exercises the workspace's
//! `reuse.toml` on the real frameworks until the four tasks exist.

/// The demo's goal: travel a distance.
pub struct Goal {
    /// Distance to travel, in metres.
    pub distance: f64,
}

/// Whether the goal is reached after travelling `travelled` metres.
pub fn reached(goal: &Goal, travelled: f64) -> bool {
    travelled >= goal.distance
}

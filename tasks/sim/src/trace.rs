//! The ground-truth trace of an episode for plots: the robot's path, each obstacle's path
//! and the target's path, sampled after every step.

use nalgebra::Point2;

use crate::sim::Sim;

/// Paths of everything that moved in an episode.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trace {
    /// The robot's true positions.
    pub robot: Vec<Point2<f64>>,
    /// One path per moving obstacle, in world order.
    pub obstacles: Vec<Vec<Point2<f64>>>,
    /// The moving target's path (empty without a target).
    pub target: Vec<Point2<f64>>,
    /// Where collisions began.
    pub collisions: Vec<Point2<f64>>,
}

impl Trace {
    /// Appends the current state of `sim` (call after each step).
    pub fn capture(&mut self, sim: &Sim) {
        let p = sim.true_pose().position;
        self.robot.push(p);
        let obstacles = sim.obstacle_positions();
        self.obstacles.resize(obstacles.len(), Vec::new());
        for (path, o) in self.obstacles.iter_mut().zip(obstacles) {
            path.push(o);
        }
        if let Some(t) = sim.target_position() {
            self.target.push(t);
        }
        if sim.new_collisions() > 0 {
            self.collisions.push(p);
        }
    }
}

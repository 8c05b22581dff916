//! Velocity commands of a differential-drive robot and the speed limits they obey.

/// A body-frame velocity command: forward speed (m/s) and turn rate (rad/s, counter-clockwise).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VelocityCommand {
    /// Forward speed, m/s.
    pub linear: f64,
    /// Turn rate, rad/s.
    pub angular: f64,
}

impl VelocityCommand {
    /// Standing still.
    pub const STOP: Self = Self {
        linear: 0.0,
        angular: 0.0,
    };

    /// The command (`linear`, `angular`).
    pub fn new(linear: f64, angular: f64) -> Self {
        Self { linear, angular }
    }
}

/// Largest magnitudes of forward speed and turn rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedLimits {
    /// Largest |linear|, m/s.
    pub max_linear: f64,
    /// Largest |angular|, rad/s.
    pub max_angular: f64,
}

impl SpeedLimits {
    /// Each component clamped to its limit independently.
    pub fn clamp(&self, cmd: VelocityCommand) -> VelocityCommand {
        VelocityCommand::new(
            cmd.linear.clamp(-self.max_linear, self.max_linear),
            cmd.angular.clamp(-self.max_angular, self.max_angular),
        )
    }

    /// Both components scaled down by one factor until both are within limits, so the
    /// robot still drives the same arc (curvature), only slower.
    pub fn clamp_keeping_curvature(&self, cmd: VelocityCommand) -> VelocityCommand {
        let ratio = |value: f64, max: f64| if max > 0.0 { value.abs() / max } else { 0.0 };
        let excess = ratio(cmd.linear, self.max_linear).max(ratio(cmd.angular, self.max_angular));
        if excess > 1.0 {
            VelocityCommand::new(cmd.linear / excess, cmd.angular / excess)
        } else {
            cmd
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clamps_independently_or_along_the_arc() {
        let limits = SpeedLimits {
            max_linear: 0.5,
            max_angular: 1.0,
        };
        let cmd = VelocityCommand::new(1.0, -1.0);
        assert_eq!(limits.clamp(cmd), VelocityCommand::new(0.5, -1.0));
        let arc = limits.clamp_keeping_curvature(VelocityCommand::new(1.0, -4.0));
        assert_eq!(arc, VelocityCommand::new(0.25, -1.0));
        let inside = VelocityCommand::new(0.2, 0.3);
        assert_eq!(limits.clamp_keeping_curvature(inside), inside);
        assert_eq!(limits.clamp(VelocityCommand::new(-2.0, 0.0)).linear, -0.5);
    }
}

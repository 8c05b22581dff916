//! Seeded random wander: drive forward at a cruise speed while turning at a random rate
//! that changes after random intervals; the same seed gives the same commands.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use thiserror::Error;

use super::command::VelocityCommand;

/// Tuning of the wander.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WanderParams {
    /// Forward speed, m/s.
    pub cruise_speed: f64,
    /// Largest turn rate drawn, rad/s.
    pub max_turn_rate: f64,
    /// Shortest time a drawn turn rate is kept, s.
    pub min_hold: f64,
    /// Longest time a drawn turn rate is kept, s.
    pub max_hold: f64,
}

/// Why a wander could not be created.
#[derive(Debug, Error, PartialEq)]
pub enum WanderError {
    /// A parameter is negative or not finite, or the hold interval is empty.
    #[error("wander parameters need finite non-negative speeds and 0 < min_hold <= max_hold")]
    BadParameters,
}

/// The wander generator: a seeded stream of piecewise-constant velocity commands.
#[derive(Debug, Clone)]
pub struct Wander {
    rng: ChaCha8Rng,
    params: WanderParams,
    turn_rate: f64,
    hold_left: f64,
}

impl Wander {
    /// A wander drawing from the seed `seed`.
    pub fn new(seed: u64, params: WanderParams) -> Result<Self, WanderError> {
        let speeds_ok = [params.cruise_speed, params.max_turn_rate]
            .iter()
            .all(|v| v.is_finite() && *v >= 0.0);
        let holds_ok = params.min_hold > 0.0
            && params.max_hold.is_finite()
            && params.min_hold <= params.max_hold;
        if !(speeds_ok && holds_ok) {
            return Err(WanderError::BadParameters);
        }
        Ok(Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
            params,
            turn_rate: 0.0,
            hold_left: 0.0,
        })
    }

    /// The command for the next `dt` seconds: a new turn rate and hold time are drawn
    /// whenever the previous hold has run out (several when `dt` spans more than one hold,
    /// so the schedule does not depend on the step length).
    pub fn step(&mut self, dt: f64) -> VelocityCommand {
        while self.hold_left <= 0.0 {
            let p = self.params;
            self.turn_rate = if p.max_turn_rate > 0.0 {
                self.rng.random_range(-p.max_turn_rate..=p.max_turn_rate)
            } else {
                0.0
            };
            self.hold_left += self.rng.random_range(p.min_hold..=p.max_hold);
        }
        self.hold_left -= dt;
        VelocityCommand::new(self.params.cruise_speed, self.turn_rate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> WanderParams {
        WanderParams {
            cruise_speed: 0.3,
            max_turn_rate: 0.8,
            min_hold: 0.5,
            max_hold: 2.0,
        }
    }

    fn run(seed: u64, steps: usize) -> Vec<VelocityCommand> {
        let mut w = Wander::new(seed, params()).unwrap();
        (0..steps).map(|_| w.step(0.1)).collect()
    }

    #[test]
    fn same_seed_same_commands_within_bounds() {
        let a = run(11, 300);
        assert_eq!(a, run(11, 300));
        assert_ne!(a, run(12, 300));
        assert!(a.iter().all(|c| c.linear == 0.3 && c.angular.abs() <= 0.8));
        // Turn rates change, but each is held at least min_hold (5 steps of 0.1 s).
        let mut runs = vec![1usize];
        for w in a.windows(2) {
            if w[0].angular == w[1].angular {
                *runs.last_mut().unwrap() += 1;
            } else {
                runs.push(1);
            }
        }
        assert!(runs.len() >= 300 / 20, "{runs:?}");
        assert!(
            runs[..runs.len() - 1].iter().all(|r| (5..=21).contains(r)),
            "{runs:?}"
        );
    }

    #[test]
    fn schedule_is_the_same_at_any_step_length() {
        let coarse = run(5, 101);
        let mut w = Wander::new(5, params()).unwrap();
        let fine: Vec<VelocityCommand> = (0..200).map(|_| w.step(0.05)).collect();
        let same = (0..100).filter(|&k| coarse[k] == fine[2 * k]).count();
        assert!(same >= 97, "only {same} of 100 samples agree");
        let mut slow = Wander::new(5, params()).unwrap();
        let jump = slow.step(10.0);
        assert!(jump.angular.abs() <= 0.8);
        assert_eq!(
            slow.step(0.1),
            coarse[100],
            "ten seconds of holds drawn in one step"
        );
    }

    #[test]
    fn rejects_bad_parameters() {
        let bad = WanderParams {
            min_hold: 3.0,
            ..params()
        };
        assert_eq!(Wander::new(1, bad).err(), Some(WanderError::BadParameters));
        let negative = WanderParams {
            cruise_speed: -1.0,
            ..params()
        };
        assert!(Wander::new(1, negative).is_err());
    }
}

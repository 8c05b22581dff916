//! Fault injection: a seeded schedule of laser and camera dropout bursts, blocked passages
//! and actuator stalls for one episode.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::world::World;

/// What goes wrong.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum FaultKind {
    /// Every laser beam reports NaN.
    LaserDropout,
    /// The camera produces no valid frame.
    CameraDropout,
    /// A wall closes the named passage (a fixed collider across it).
    BlockedPassage(String),
    /// The wheels do not move, whatever the command.
    ActuatorStall,
}

/// One fault, active from `start` for `duration` seconds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fault {
    /// What goes wrong.
    pub kind: FaultKind,
    /// Start time, seconds.
    pub start: f64,
    /// Duration, seconds (`f64::INFINITY` for the rest of the episode).
    pub duration: f64,
}

impl Fault {
    /// Whether the fault is active at time `t`.
    pub fn active_at(&self, t: f64) -> bool {
        t >= self.start && t < self.start + self.duration
    }
}

/// The faults of one episode.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct FaultPlan {
    /// The scheduled faults.
    pub faults: Vec<Fault>,
}

/// How many faults of each kind a random plan draws, and how long they last.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FaultProfile {
    /// Length of the episode the faults are spread over, seconds.
    pub episode_seconds: f64,
    /// Number of laser dropout bursts.
    pub laser_bursts: usize,
    /// Number of camera dropout bursts.
    pub camera_bursts: usize,
    /// Number of actuator stalls.
    pub stalls: usize,
    /// Number of blocked passages (each for the rest of the episode, at most one per passage).
    pub blocked_passages: usize,
    /// Shortest and longest burst or stall, seconds.
    pub burst_seconds: (f64, f64),
}

/// The active faults at one moment.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ActiveFaults {
    /// The laser is dropping out.
    pub laser: bool,
    /// The camera is dropping out.
    pub camera: bool,
    /// The actuators are stalled.
    pub stall: bool,
    /// The blocked passages, in plan order.
    pub blocked: Vec<String>,
}

impl FaultPlan {
    /// A plan without faults.
    pub fn none() -> Self {
        Self::default()
    }

    /// A seeded random plan for `world` following `profile`; the same seed gives the same plan.
    pub fn random(seed: u64, world: &World, profile: &FaultProfile) -> Self {
        let mut rng = crate::streams::stream(seed, crate::streams::FAULTS);
        let (lo, hi) = profile.burst_seconds;
        let mut faults = Vec::new();
        let burst = |kind: FaultKind, rng: &mut ChaCha8Rng| {
            let duration = if hi > lo {
                rng.random_range(lo..hi)
            } else {
                lo
            };
            let latest = (profile.episode_seconds - duration).max(0.0);
            let start = if latest > 0.0 {
                rng.random_range(0.0..latest)
            } else {
                0.0
            };
            Fault {
                kind,
                start,
                duration,
            }
        };
        for _ in 0..profile.laser_bursts {
            faults.push(burst(FaultKind::LaserDropout, &mut rng));
        }
        for _ in 0..profile.camera_bursts {
            faults.push(burst(FaultKind::CameraDropout, &mut rng));
        }
        for _ in 0..profile.stalls {
            faults.push(burst(FaultKind::ActuatorStall, &mut rng));
        }
        let mut passages: Vec<&str> = world.passages.iter().map(|p| p.name.as_str()).collect();
        for _ in 0..profile.blocked_passages.min(passages.len()) {
            let name = passages.remove(rng.random_range(0..passages.len()));
            let start = rng.random_range(0.0..profile.episode_seconds.max(f64::MIN_POSITIVE));
            faults.push(Fault {
                kind: FaultKind::BlockedPassage(name.to_owned()),
                start,
                duration: f64::INFINITY,
            });
        }
        faults.sort_by(|a, b| a.start.total_cmp(&b.start));
        Self { faults }
    }

    /// The faults active at time `t`.
    pub fn active_at(&self, t: f64) -> ActiveFaults {
        let mut active = ActiveFaults::default();
        for f in self.faults.iter().filter(|f| f.active_at(t)) {
            match &f.kind {
                FaultKind::LaserDropout => active.laser = true,
                FaultKind::CameraDropout => active.camera = true,
                FaultKind::ActuatorStall => active.stall = true,
                FaultKind::BlockedPassage(p) => {
                    if !active.blocked.contains(p) {
                        active.blocked.push(p.clone());
                    }
                }
            }
        }
        active
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile() -> FaultProfile {
        FaultProfile {
            episode_seconds: 100.0,
            laser_bursts: 2,
            camera_bursts: 1,
            stalls: 1,
            blocked_passages: 1,
            burst_seconds: (1.0, 3.0),
        }
    }

    #[test]
    fn random_plans_are_seeded() {
        let world = World::builtin("t1").unwrap();
        let a = FaultPlan::random(7, &world, &profile());
        assert_eq!(a, FaultPlan::random(7, &world, &profile()));
        assert_ne!(a, FaultPlan::random(8, &world, &profile()));
        assert_eq!(a.faults.len(), 5);
        for f in &a.faults {
            if let FaultKind::BlockedPassage(p) = &f.kind {
                assert!(world.passage(p).is_some());
            } else {
                assert!(f.duration >= 1.0 && f.duration < 3.0);
                assert!(f.start + f.duration <= 100.0);
            }
        }
    }

    #[test]
    fn activity_follows_the_schedule() {
        let plan = FaultPlan {
            faults: vec![Fault {
                kind: FaultKind::LaserDropout,
                start: 1.0,
                duration: 0.5,
            }],
        };
        assert!(!plan.active_at(0.99).laser);
        assert!(plan.active_at(1.0).laser);
        assert!(!plan.active_at(1.5).laser);
    }
}

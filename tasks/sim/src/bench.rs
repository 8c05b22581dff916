//! The real-time-factor benchmark shared by `harness sim bench` and the criterion bench:
//! a fixed command pattern at the control rate, the default 360-beam laser at 10 Hz, the
//! world's moving obstacles, optionally recording to MCAP in memory.
//!
//! Measured figures (real-time factors, the recorder's share) are in `docs/results.md`,
//! issue 4, with the commands that made them.

use std::io::Cursor;
use std::time::{Duration, Instant};

use crate::error::SimError;
use crate::interface::RobotInterface;
use crate::record::Recorder;
use crate::sim::{Sim, SimConfig};
use crate::types::Twist;
use crate::world::World;

/// The fixed command pattern: two seconds each of straight, left arc, right arc and slow
/// reverse, repeating (`k` counts control periods).
pub fn command_pattern(k: u64) -> Twist {
    match (k / 20) % 4 {
        0 => Twist::new(0.5, 0.0),
        1 => Twist::new(0.3, 0.8),
        2 => Twist::new(0.4, -0.6),
        _ => Twist::new(-0.2, 0.3),
    }
}

/// What one benchmark run measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BenchResult {
    /// Simulated seconds.
    pub sim_seconds: f64,
    /// Wall-clock seconds.
    pub wall_seconds: f64,
    /// Bytes of MCAP written (zero without recording).
    pub recorded_bytes: usize,
    /// Wall-clock seconds spent inside the recorder's calls (zero without recording).
    pub recorder_seconds: f64,
    /// Collisions during the run.
    pub collisions: u32,
}

impl BenchResult {
    /// Simulated seconds per wall-clock second.
    pub fn real_time_factor(&self) -> f64 {
        self.sim_seconds / self.wall_seconds
    }

    /// The recorder's share: seconds inside the recorder's calls per second of the rest of
    /// the run (simulation), in percent.
    pub fn recorder_percent(&self) -> f64 {
        100.0 * self.recorder_seconds / (self.wall_seconds - self.recorder_seconds)
    }
}

/// Simulates `seconds` in `world` with seed `seed` under [`command_pattern`], recording to
/// memory when `record` is set (the time inside the recorder's calls is measured apart, so
/// the recording overhead can be read from one run as well as from two).
pub fn run(world: &World, seconds: f64, seed: u64, record: bool) -> Result<BenchResult, SimError> {
    let mut sim = Sim::new(world.clone(), SimConfig::with_seed(seed))?;
    let mut recorder = if record {
        Some(Recorder::new(Cursor::new(Vec::new()))?)
    } else {
        None
    };
    let periods = (seconds * sim.params().control_rate).ceil() as u64;
    let steps = sim.params().steps_per_control();
    let mut in_recorder = Duration::ZERO;
    let start = Instant::now();
    for k in 0..periods {
        let cmd = command_pattern(k);
        sim.command(cmd);
        if let Some(r) = &mut recorder {
            let t = Instant::now();
            r.record_command(sim.time(), cmd)?;
            in_recorder += t.elapsed();
        }
        for _ in 0..steps {
            sim.step();
            if let Some(r) = &mut recorder {
                let t = Instant::now();
                r.record_step(&sim)?;
                in_recorder += t.elapsed();
            }
        }
    }
    let recorded_bytes = match recorder {
        Some(r) => {
            let t = Instant::now();
            let bytes = r.finish()?.into_inner().len();
            in_recorder += t.elapsed();
            bytes
        }
        None => 0,
    };
    Ok(BenchResult {
        sim_seconds: sim.time(),
        wall_seconds: start.elapsed().as_secs_f64(),
        recorded_bytes,
        recorder_seconds: in_recorder.as_secs_f64(),
        collisions: sim.collisions(),
    })
}

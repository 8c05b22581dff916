//! The real-time-factor benchmark shared by `harness sim bench` and the criterion bench:
//! a fixed command pattern at the control rate, the default 360-beam laser at 10 Hz, the
//! world's moving obstacles, optionally recording to MCAP in memory.
//!
//! # Measured figures
//!
//! `harness sim bench --world W --seconds 600 --record` (release build, fastest of 3 runs,
//! one core), 2026-12-13 21:49 UTC, `uptime` load average 1.8 (another engineer's benchmark
//! was running, two processes at about 60 % of a core each, so these may be a little low;
//! a repeat at 21:59, load 1.1 with another benchmark starting, gave within 5 %: t1 4301,
//! t2 3281, t3 4416, t4 3902, recorder 65-69 %):
//!
//! | world | real-time factor | recorded run, s | recorder, s | recorder / simulation | MCAP bytes |
//! |---|---|---|---|---|---|
//! | t1 | 4339 | 0.255 | 0.107 | 73 % | 38.9 M |
//! | t2 | 3400 | 0.306 | 0.122 | 66 % | 43.5 M |
//! | t3 | 4420 | 0.242 | 0.101 | 71 % | 38.9 M |
//! | t4 | 4059 | 0.268 | 0.110 | 69 % | 40.0 M |
//!
//! Before the laser's own caster ([`crate::laser`], bit for bit the query pipeline's
//! results) and the typed recorder ([`crate::messages`]), the same run of the code then in
//! main gave, minutes apart at the same load, t2: real-time factor 1403 (0.428 s), recording
//! +0.470 s (110 %). So the recorder is 3.9 times cheaper (0.47 s to 0.12 s per 600
//! simulated seconds: 72,000 messages, 1.7 µs each) and the simulation 2.4 times faster.
//! The recording overhead target (under 20 % of simulation time) is not met: the recorder
//! now costs 66-73 % of the faster simulation (28 % of the old one). What remains is JSON
//! number formatting (360 ranges as `f32` per scan, four poses as `f64` per step) and
//! copying; less would need fewer digits (less data) or a binary encoding (CDR or
//! protobuf schemas, which Foxglove also displays). With recording, the real-time factor
//! is still about 2000 (t2: 600 / 0.306 s).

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

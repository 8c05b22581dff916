//! The real-time-factor benchmark shared by `harness sim bench` and the criterion bench:
//! a fixed command pattern at the control rate, the default 360-beam laser at 10 Hz, the
//! world's moving obstacles, optionally recording to MCAP in memory.
//!
//! # Measured figures
//!
//! `harness sim bench --world W --seconds 600 --record --repeat 3` (release build, one
//! core; each line prints the fastest of 3 runs), run 5 times per world, 2026-12-13 23:59
//! UTC, `uptime` load average 2.7-2.8 (another engineer's benchmark held both cores, so runs
//! were time-sliced with it; the recorder's share is measured inside each run, and the
//! median of the 5 is given, with the range):
//!
//! | world | real-time factor | recorder, s | recorder / simulation | range of 5 | MCAP bytes |
//! |---|---|---|---|---|---|
//! | t1 | 4667 | 0.0195 | 14.8 % | 14.3-19.4 % | 17.7 M |
//! | t2 | 3612 | 0.0211 | 12.5 % | 12.3-13.3 % | 20.3 M |
//! | t3 | 4668 | 0.0194 | 14.9 % | 14.5-17.3 % | 17.7 M |
//! | t4 | 4257 | 0.0198 | 13.6 % | 13.4-13.9 % | 18.3 M |
//!
//! Repeated on an idle machine (00:21 UTC, load average 0.3-0.6, 5 runs per world, medians
//! with ranges): the recorder's share 14.2 % (14.0-14.8) on t1, 12.5 % (12.3-20.8) on t2,
//! 15.9 % (14.7-21.1) on t3, 16.7 % (15.0-19.0) on t4; the recorded run's extra wall-clock
//! time over the unrecorded one (`overhead_percent`, a difference of two 0.15 s runs, so
//! noisier) 17.5 %, 16.4 %, 19.5 % and 18.3 %; real-time factors 4499, 3463, 3748, 3915.
//!
//! So the recording overhead target (under 20 % of simulation time) is met, with the
//! simulation itself at 3600-4700 times real time. The recorder writes about 72,000
//! messages per 600 simulated seconds (true pose and `/tf` every 20 Hz step; pose, odometry,
//! scan and scene at 10 or 20 Hz; commands; detections), 0.27 µs each. The JSON recorder
//! before it (Foxglove's JSON schemas, `f64` and `f32` numbers as text) cost 0.115 s for
//! t2 (64-73 % on the four worlds, 38.9-43.5 MB) at 23:25, load 3.7; ROS 2 messages in CDR
//! for everything but the event streams (the scene too: as JSON its 56 numbers per message
//! were 40 % of the remaining time) made it 0.029 s. Leaving out the chunk and data-section
//! CRCs (see [`crate::record`]) saved another sixth: alternating runs of both
//! builds at 23:57, load 3.3-3.7, gave medians of 15.6-23.4 % with CRCs and 13.6-21.2 %
//! without. Of what remains (`perf record -g`, t1), about 60 % is the MCAP writer's record
//! framing and the first touch of the in-memory output's pages, a tenth the scene, the
//! rest CDR encoding and the conversions.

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

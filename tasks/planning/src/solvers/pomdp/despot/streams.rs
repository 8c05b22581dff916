//! The random streams of a DESPOT search's scenarios: every scenario has a seed, and at
//! each depth a stream (SplitMix64) derived from it alone, so a scenario's particle meets
//! the same random numbers at a depth whatever branch of the tree it is in.

use std::convert::Infallible;

use rand::rand_core::TryRng;

fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The random stream of one scenario at one depth (SplitMix64): the same whatever the
/// branch, and cheap to create for every particle step.
#[derive(Debug, Clone)]
pub(super) struct ScenarioStream(u64);

impl TryRng for ScenarioStream {
    type Error = Infallible;

    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        Ok((self.try_next_u64()? >> 32) as u32)
    }

    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        Ok(mix(self.0))
    }

    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        for chunk in dst.chunks_mut(8) {
            let bytes = self.try_next_u64()?.to_le_bytes();
            chunk.copy_from_slice(&bytes[..chunk.len()]);
        }
        Ok(())
    }
}

/// The seed of one scenario's streams.
pub(super) fn scenario_seed(seed: u64, scenario: usize) -> u64 {
    mix(seed ^ scenario as u64)
}

/// The stream of the scenario whose seed is `scenario_seed` at `depth`.
pub(super) fn stream(scenario_seed: u64, depth: usize) -> ScenarioStream {
    ScenarioStream(mix(scenario_seed ^ depth as u64))
}

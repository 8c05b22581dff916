//! Particle beliefs for generative models: a seeded particle filter that weighs propagated
//! particles by the observation likelihood, resamples, and reinvigorates a fraction of the
//! particles (and recovers from depletion) with fresh candidates drawn by importance
//! sampling.

use rand::Rng;

use super::model::{GenerativeModel, ObservationLikelihood, uniform01};

/// Settings of the particle filter.
#[derive(Debug, Clone, PartialEq)]
pub struct FilterConfig {
    /// Number of particles kept.
    pub num_particles: usize,
    /// Fraction of particles replaced by fresh candidates after each update.
    pub reinvigoration: f64,
    /// Candidates drawn per reinvigorated particle (and per particle on depletion).
    pub candidates_per_particle: usize,
}

impl Default for FilterConfig {
    fn default() -> Self {
        FilterConfig {
            num_particles: 5000,
            reinvigoration: 0.05,
            candidates_per_particle: 4,
        }
    }
}

/// The filter lost every particle: no candidate explains the observation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("particle depletion: no particle is consistent with the observation {observation}")]
pub struct DepletionError {
    /// The observation, formatted with `Debug`.
    pub observation: String,
}

/// A belief as equally weighted particles.
#[derive(Debug, Clone, PartialEq)]
pub struct ParticleBelief<S> {
    particles: Vec<S>,
}

impl<S: Clone> ParticleBelief<S> {
    /// The belief holding exactly `particles` (at least one).
    pub fn from_particles(particles: Vec<S>) -> Self {
        assert!(!particles.is_empty(), "a particle belief needs a particle");
        ParticleBelief { particles }
    }

    /// `n` particles sampled from the model's initial belief.
    pub fn initial<M, R>(model: &M, n: usize, rng: &mut R) -> Self
    where
        M: GenerativeModel<State = S>,
        R: Rng + ?Sized,
    {
        Self::from_particles((0..n.max(1)).map(|_| model.sample_initial(rng)).collect())
    }

    /// The particles.
    pub fn particles(&self) -> &[S] {
        &self.particles
    }

    /// A particle drawn uniformly.
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> &S {
        let i = (uniform01(rng) * self.particles.len() as f64) as usize;
        &self.particles[i.min(self.particles.len() - 1)]
    }

    /// The belief after `action` and `observation`.
    pub fn update<M, R>(
        &self,
        model: &M,
        action: &M::Action,
        observation: &M::Observation,
        config: &FilterConfig,
        rng: &mut R,
    ) -> Result<Self, DepletionError>
    where
        M: ObservationLikelihood<State = S>,
        R: Rng + ?Sized,
    {
        let n = config.num_particles.max(1);
        let propagate = |s: &S, rng: &mut R| {
            let next = model.step(s, action, rng).next;
            let w = model.observation_likelihood(action, &next, observation);
            (next, w)
        };
        let weighted: Vec<(S, f64)> = self.particles.iter().map(|s| propagate(s, rng)).collect();
        let mut particles = resample(&weighted, n, rng);
        let fresh = ((n as f64) * config.reinvigoration).round() as usize;
        let wanted = if particles.is_empty() { n } else { fresh };
        if wanted > 0 {
            let m = wanted * config.candidates_per_particle.max(1);
            let mut candidates: Vec<(S, f64)> =
                (0..m).map(|_| propagate(self.sample(rng), rng)).collect();
            if particles.is_empty() && candidates.iter().all(|c| c.1 <= 0.0) {
                candidates = (0..m)
                    .map(|_| {
                        let s = model.sample_initial(rng);
                        propagate(&s, rng)
                    })
                    .collect();
            }
            let picked = resample(&candidates, wanted, rng);
            if particles.is_empty() {
                particles = picked;
            } else if !picked.is_empty() {
                let keep = n - picked.len();
                particles.truncate(keep);
                particles.extend(picked);
            }
        }
        if particles.is_empty() {
            return Err(DepletionError {
                observation: format!("{observation:?}"),
            });
        }
        Ok(ParticleBelief { particles })
    }
}

/// Systematic resampling of `n` particles from weighted ones; empty if all weights are 0.
fn resample<S: Clone, R: Rng + ?Sized>(weighted: &[(S, f64)], n: usize, rng: &mut R) -> Vec<S> {
    let total: f64 = weighted.iter().map(|w| w.1).sum();
    if total <= 0.0 || !total.is_finite() {
        return Vec::new();
    }
    let step = total / n as f64;
    let mut u = uniform01(rng) * step;
    let mut out = Vec::with_capacity(n);
    let mut acc = 0.0;
    for (s, w) in weighted {
        acc += w;
        while u < acc && out.len() < n {
            out.push(s.clone());
            u += step;
        }
    }
    while out.len() < n {
        let last = weighted
            .iter()
            .rev()
            .find(|w| w.1 > 0.0)
            .map(|w| w.0.clone());
        out.extend(last);
    }
    out
}

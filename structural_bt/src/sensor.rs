//! The sensing customization point: a task's sensor (the paper's ObservationFormulation and
//! RunProblemGenerator).

/// Formulates an observation, or generates a planning problem, from the robot's sensory
/// input. A sensor owns whatever handle it needs to read the robot.
///
/// `Input` is what the sensing is about: `()` for plain sensing (the node then has no
/// `input` port), or, inside a P-A/S structure, the sensing operator of the plan (the node
/// reads it from its `input` port, by default the `{operator}` entry the P-A/S writes).
pub trait Sensor {
    /// What is sensed for: `()`, a domain model, or a sensing operator.
    type Input: 'static;
    /// The observation or problem produced.
    type Output: 'static;

    /// Senses once; an `Err` is a sensing failure with its reason.
    fn sense(&mut self, input: &Self::Input) -> Result<Self::Output, String>;
}

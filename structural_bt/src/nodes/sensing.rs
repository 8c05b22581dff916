//! The sensing action node (paper Definition 12): runs a [`Sensor`] and writes what it
//! sensed to its `output` port.

use std::rc::Rc;

use classical_bt::{BtError, PortDecl, Status, TickCtx, TreeNode, input_port_of, output_port};

use super::{handles_port, has_input, unit_input};
use crate::failure::{FailureReason, Reporter};
use crate::sensor::Sensor;

/// Ports: `input` (`S::Input`, only when it is not `()`, default `{operator}`), `output`
/// (`S::Output`, default `{observation}`), `handles` (see the P-A/S structure).
///
/// Each tick senses once: Success after writing `output`; Failure with
/// [`FailureReason::SensingFailed`] when the sensor errs.
pub struct SensingNode<S> {
    sensor: S,
    reporter: Rc<Reporter>,
}

impl<S> std::fmt::Debug for SensingNode<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("SensingNode")
    }
}

impl<S: Sensor> SensingNode<S> {
    pub(crate) fn new(sensor: S, reporter: Rc<Reporter>) -> Self {
        Self { sensor, reporter }
    }

    pub(crate) fn ports() -> Vec<PortDecl> {
        let mut ports = vec![
            output_port::<S::Output>("output")
                .with_default("{observation}")
                .described("the observation or problem sensed"),
            handles_port(),
        ];
        if has_input::<S::Input>() {
            ports.push(
                input_port_of::<S::Input>("input")
                    .with_default("{operator}")
                    .described("what to sense for, such as the sensing operator"),
            );
        }
        ports
    }
}

/// Runs `sensor` on its input: from port `input` when it has one, else `()`.
pub(crate) fn sense<S: Sensor>(
    sensor: &mut S,
    ctx: &mut TickCtx<'_>,
) -> Result<Result<S::Output, String>, BtError> {
    if has_input::<S::Input>() {
        ctx.with_input("input", |input: &S::Input| sensor.sense(input))
    } else {
        Ok(sensor.sense(unit_input::<S::Input>()))
    }
}

impl<S: Sensor> TreeNode for SensingNode<S> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        match sense(&mut self.sensor, ctx)? {
            Ok(output) => {
                ctx.set_output("output", output)?;
                Ok(Status::Success)
            }
            Err(reason) => {
                self.reporter
                    .leaf_failed(FailureReason::SensingFailed(reason));
                Ok(Status::Failure)
            }
        }
    }
}

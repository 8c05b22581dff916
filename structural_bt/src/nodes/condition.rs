//! The sensing condition node of an S-A structure: a [`Sensor`] whose output is
//! `Option<T>` checks whether a reaction is needed and, if so, which.

use std::marker::PhantomData;
use std::rc::Rc;

use classical_bt::{BtError, PortDecl, Status, TickCtx, TreeNode, input_port_of, output_port};

use super::has_input;
use super::sensing::sense;
use crate::failure::{FailureReason, Reporter};
use crate::sensor::Sensor;

/// Ports: `input` (`S::Input`, only when it is not `()`), `output` (`T`, optional).
///
/// Success and `output` written when the sensor returns `Some` (the condition holds; the
/// value is typically the reaction operator), Failure when it returns `None`. A sensor
/// error is a Failure with [`FailureReason::SensingFailed`].
pub struct SensingCondition<S, T> {
    sensor: S,
    reporter: Rc<Reporter>,
    output: PhantomData<fn() -> T>,
}

impl<S, T> std::fmt::Debug for SensingCondition<S, T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("SensingCondition")
    }
}

impl<S, T> SensingCondition<S, T>
where
    S: Sensor<Output = Option<T>>,
    T: 'static,
{
    pub(crate) fn new(sensor: S, reporter: Rc<Reporter>) -> Self {
        Self {
            sensor,
            reporter,
            output: PhantomData,
        }
    }

    pub(crate) fn ports() -> Vec<PortDecl> {
        let mut ports = vec![output_port::<T>("output").described("what the condition found")];
        if has_input::<S::Input>() {
            ports.push(input_port_of::<S::Input>("input").described("what to sense for"));
        }
        ports
    }
}

impl<S, T> TreeNode for SensingCondition<S, T>
where
    S: Sensor<Output = Option<T>>,
    T: 'static,
{
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        match sense(&mut self.sensor, ctx)? {
            Ok(Some(found)) => {
                if ctx.has_port("output") {
                    ctx.set_output("output", found)?;
                }
                Ok(Status::Success)
            }
            Ok(None) => Ok(Status::Failure),
            Err(reason) => {
                self.reporter
                    .leaf_failed(FailureReason::SensingFailed(reason));
                Ok(Status::Failure)
            }
        }
    }
}

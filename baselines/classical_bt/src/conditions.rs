//! Pre- and post-conditions of any node: the attributes `_failureIf`, `_successIf`,
//! `_skipIf`, `_while`, `_onSuccess`, `_onFailure`, `_onHalted` and `_post`. A node that
//! has any of them is wrapped, when the tree is built, in a [`Conditioned`] node that runs
//! its scripts around the node's own tick and halt; nodes without them are not wrapped
//! and pay nothing.

use crate::context::TickCtx;
use crate::document::NodeSpec;
use crate::error::BtError;
use crate::error::LoadError;
use crate::factory::Builder;
use crate::node::TreeNode;
use crate::script::Script;
use crate::status::Status;

/// The pre-condition attributes, in the order BehaviorTree.CPP checks them.
pub(crate) const PRE_CONDITIONS: [&str; 4] = ["_failureIf", "_successIf", "_skipIf", "_while"];

/// The post-condition attributes.
pub(crate) const POST_CONDITIONS: [&str; 4] = ["_onHalted", "_onFailure", "_onSuccess", "_post"];

/// Whether `name` is one of the condition attributes.
pub(crate) fn is_condition(name: &str) -> bool {
    PRE_CONDITIONS.contains(&name) || POST_CONDITIONS.contains(&name)
}

/// A node with its condition scripts, indexed like [`PRE_CONDITIONS`] and
/// [`POST_CONDITIONS`].
pub(crate) struct Conditioned {
    pub(crate) inner: Box<dyn TreeNode>,
    pub(crate) pre: [Option<Script>; 4],
    pub(crate) post: [Option<Script>; 4],
    /// An error of an `_onHalted` script (a halt cannot fail), reported by the next tick.
    pub(crate) halt_error: Option<BtError>,
}

const FAILURE_IF: usize = 0;
const SUCCESS_IF: usize = 1;
const SKIP_IF: usize = 2;
const WHILE: usize = 3;
const ON_HALTED: usize = 0;
const ON_FAILURE: usize = 1;
const ON_SUCCESS: usize = 2;
const ALWAYS: usize = 3;

impl Conditioned {
    fn script(&self, ctx: &mut TickCtx<'_>, script: &Script) -> Result<bool, BtError> {
        script
            .check(&mut ctx.shared.bb)
            .map_err(|kind| ctx.error(kind))
    }

    fn run(&self, ctx: &mut TickCtx<'_>, index: usize) -> Result<(), BtError> {
        match &self.post[index] {
            Some(script) => script
                .run(&mut ctx.shared.bb)
                .map(drop)
                .map_err(|kind| ctx.error(kind)),
            None => Ok(()),
        }
    }

    /// The status a pre-condition decides, if any.
    fn pre_condition(&mut self, ctx: &mut TickCtx<'_>) -> Result<Option<Status>, BtError> {
        let status = ctx.status();
        if status == Status::Idle {
            for (i, script) in self.pre.iter().enumerate() {
                let Some(script) = script else { continue };
                let holds = self.script(ctx, script)?;
                match i {
                    FAILURE_IF if holds => return Ok(Some(Status::Failure)),
                    SUCCESS_IF if holds => return Ok(Some(Status::Success)),
                    SKIP_IF if holds => return Ok(Some(Status::Skipped)),
                    WHILE if !holds => return Ok(Some(Status::Skipped)),
                    _ => {}
                }
            }
        } else if status == Status::Running
            && let Some(script) = &self.pre[WHILE]
            && !self.script(ctx, script)?
        {
            ctx.reset_children();
            self.halt(ctx);
            if let Some(e) = self.halt_error.take() {
                return Err(e);
            }
            ctx.shared.halted_self = true;
            return Ok(Some(Status::Skipped));
        }
        Ok(None)
    }
}

impl TreeNode for Conditioned {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        if let Some(e) = self.halt_error.take() {
            return Err(e);
        }
        let status = match self.pre_condition(ctx)? {
            Some(status) => status,
            None => self.inner.tick(ctx)?,
        };
        match status {
            Status::Success => self.run(ctx, ON_SUCCESS)?,
            Status::Failure => self.run(ctx, ON_FAILURE)?,
            _ => return Ok(status),
        }
        self.run(ctx, ALWAYS)?;
        Ok(status)
    }

    fn halt(&mut self, ctx: &mut TickCtx<'_>) {
        self.inner.halt(ctx);
        if let Err(e) = self.run(ctx, ON_HALTED) {
            self.halt_error = Some(e);
        }
    }
}

impl Builder<'_> {
    /// Wraps `node` with the scripts of its pre- and post-condition attributes, if any.
    pub(crate) fn conditioned(
        &mut self,
        spec: &NodeSpec,
        node: Box<dyn TreeNode>,
        scope: usize,
    ) -> Result<Box<dyn TreeNode>, LoadError> {
        if !spec.attributes.iter().any(|(k, _)| is_condition(k)) {
            return Ok(node);
        }
        let mut parse = |names: [&str; 4]| -> Result<[Option<Script>; 4], LoadError> {
            let mut scripts = [None, None, None, None];
            for (slot, name) in scripts.iter_mut().zip(names) {
                if let Some(text) = spec.attribute(name) {
                    *slot = Some(self.script(spec, name, text, scope)?);
                }
            }
            Ok(scripts)
        };
        let pre = parse(PRE_CONDITIONS)?;
        let post = parse(POST_CONDITIONS)?;
        Ok(Box::new(Conditioned {
            inner: node,
            pre,
            post,
            halt_error: None,
        }))
    }
}

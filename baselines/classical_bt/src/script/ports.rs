//! Script ports: a port whose XML value is a script, parsed when the tree is built, and
//! the [`TickCtx`] methods that run it. Any node can declare one (Script, ScriptCondition
//! and Precondition do).

use super::Script;
use crate::context::TickCtx;
use crate::error::{BtError, BtErrorKind};
use crate::ports::{PortDecl, input_port_of};
use crate::tree::Binding;

/// An input port whose value is a script (BehaviorTree.CPP's `code` of Script). The script
/// is parsed when the tree is built, in the node's blackboard scope; a syntax error is a
/// load error naming the attribute. The value must be a literal script, not a `{key}`.
pub fn script_port(name: &str) -> PortDecl {
    input_port_of::<Script>(name)
}

impl TickCtx<'_> {
    fn with_script<R>(
        &mut self,
        port: &str,
        run: impl FnOnce(&Script, &mut crate::blackboard::Blackboard) -> Result<R, BtErrorKind>,
    ) -> Result<R, BtError> {
        let i = self.binding(port)?;
        let shared = &mut *self.shared;
        let script = match &shared.ports[i].binding {
            Binding::Value(v) => v.downcast_ref::<Script>(),
            _ => None,
        };
        let Some(script) = script else {
            let msg = format!("port `{port}` is not a script port (see `script_port`)");
            return Err(self.error(BtErrorKind::Logic(msg)));
        };
        run(script, &mut shared.bb).map_err(|kind| self.error(kind))
    }

    /// Runs the script of script port `port` (declared with [`script_port`]).
    pub fn run_script(&mut self, port: &str) -> Result<(), BtError> {
        self.with_script(port, |script, bb| script.run(bb).map(drop))
    }

    /// Runs the script of script port `port` as a condition: true or false, or an error
    /// when its value is not a boolean.
    pub fn check_script(&mut self, port: &str) -> Result<bool, BtError> {
        self.with_script(port, |script, bb| script.check(bb))
    }
}

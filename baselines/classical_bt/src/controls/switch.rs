//! Switch2 .. Switch6: tick the child whose case matches a value, or the default child.

use crate::context::TickCtx;
use crate::error::{BtError, BtErrorKind};
use crate::node::TreeNode;
use crate::status::Status;

/// The names of the case ports, `case_1` .. `case_6`.
pub(crate) const CASE_PORTS: [&str; 6] =
    ["case_1", "case_2", "case_3", "case_4", "case_5", "case_6"];

/// BehaviorTree.CPP's `SwitchN` for N = 2 .. 6: N + 1 children, ports `variable` and
/// `case_1` .. `case_N` (text, all optional). On every tick the variable is compared with
/// the cases in order; the first equal one chooses its child, none (or no variable) the
/// last child, the default.
///
/// | chosen child returns | Switch |
/// |---|---|
/// | Running | Running; if another child is chosen on a later tick, this one is halted first |
/// | Success or Failure | the same; children reset |
/// | Skipped | Skipped |
///
/// Two values are equal as BehaviorTree.CPP 4.8.2 compares them: the same text, or both
/// starting with the same integer, or both starting with numbers within `f32::EPSILON` (so
/// `3` matches `3.0`, and also `1abc`).
#[derive(Debug, Clone)]
pub struct Switch {
    cases: usize,
    running: Option<usize>,
    variable: String,
}

impl Switch {
    /// A switch with `cases` cases (2 to 6) and so `cases + 1` children.
    pub fn new(cases: usize) -> Self {
        assert!(
            (1..=CASE_PORTS.len()).contains(&cases),
            "Switch{cases} is not supported"
        );
        Self {
            cases,
            running: None,
            variable: String::new(),
        }
    }

    /// The child the variable chooses.
    fn choose(&mut self, ctx: &mut TickCtx<'_>) -> Result<usize, BtError> {
        if !ctx.has_port("variable") {
            return Ok(self.cases);
        }
        let variable = &mut self.variable;
        match ctx.with_input("variable", |v: &String| variable.clone_from(v)) {
            Ok(()) => {}
            Err(e) if matches!(e.kind, BtErrorKind::EmptyEntry { .. }) => return Ok(self.cases),
            Err(e) => return Err(e),
        }
        for (i, port) in CASE_PORTS[..self.cases].iter().enumerate() {
            if !ctx.has_port(port) {
                continue;
            }
            let variable = &self.variable;
            match ctx.with_input(port, |case: &String| same_value(variable, case)) {
                Ok(true) => return Ok(i),
                Ok(false) => {}
                Err(e) if matches!(e.kind, BtErrorKind::EmptyEntry { .. }) => {}
                Err(e) => return Err(e),
            }
        }
        Ok(self.cases)
    }
}

impl TreeNode for Switch {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let chosen = self.choose(ctx)?;
        if let Some(running) = self.running
            && running != chosen
        {
            ctx.halt_child(running);
        }
        let status = ctx.tick_child(chosen)?;
        match status {
            Status::Skipped => self.running = None,
            Status::Running => self.running = Some(chosen),
            _ => {
                ctx.reset_children();
                self.running = None;
            }
        }
        Ok(status)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.running = None;
    }
}

/// BehaviorTree.CPP 4.8.2's `CheckStringEquality` without enums: equal text, equal integer
/// prefixes, or real prefixes within `f32::EPSILON`.
fn same_value(a: &str, b: &str) -> bool {
    if a == b {
        return true;
    }
    if let (Some(x), Some(y)) = (int_prefix(a), int_prefix(b))
        && x == y
    {
        return true;
    }
    matches!((real_prefix(a), real_prefix(b)), (Some(x), Some(y)) if (x - y).abs() <= f64::from(f32::EPSILON))
}

/// The integer at the start of `text`, as `std::from_chars` reads it (an optional `-`, then
/// digits; no `+`, no spaces; None on overflow).
fn int_prefix(text: &str) -> Option<i32> {
    let digits_from = usize::from(text.starts_with('-'));
    let end = digits_from
        + text[digits_from..]
            .bytes()
            .take_while(u8::is_ascii_digit)
            .count();
    if end == digits_from {
        return None;
    }
    text[..end].parse().ok()
}

/// The longest start of `text` that is a real number, as `std::from_chars` reads it (no
/// leading `+` or spaces).
fn real_prefix(text: &str) -> Option<f64> {
    if text.starts_with(['+', ' ']) {
        return None;
    }
    (1..=text.len())
        .rev()
        .filter(|&end| text.is_char_boundary(end))
        .find_map(|end| text[..end].parse::<f64>().ok())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_compare_as_behaviortree_cpp_4_8_2_does() {
        assert!(same_value("a", "a"));
        assert!(!same_value("a", "b"));
        assert!(same_value("3", "3.0"));
        assert!(same_value("1", "1abc"));
        assert!(same_value("1.0000001", "1"));
        assert!(same_value("1.5", "1.6"), "both start with the integer 1");
        assert!(!same_value("2.5", "3.5"));
        assert!(same_value("-2", "-2.0"));
        assert!(!same_value("+1", "1"));
        assert!(!same_value("", "0"));
    }
}

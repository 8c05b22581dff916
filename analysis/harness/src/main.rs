//! `harness`: the command-line front end of the project (behavior-tree tools, simulator,
//! planners, ROS demo, reuse analysis and, with no arguments, the report).

#[macro_use]
mod stdout;

mod charts;
mod cli;
mod interval;
mod output_file;
mod report;
mod sources;
mod tree_models;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    restore_sigpipe();
    let cli = cli::Cli::parse();
    match cli
        .command()
        .run()
        .and_then(|code| stdout::flush().map(|()| code))
    {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {}", message(&err));
            ExitCode::FAILURE
        }
    }
}

/// Output piped into a command that stops reading (`harness bt trace ... | head -1`) then
/// ends the process quietly, as it does other command-line tools, instead of a panic in
/// the next print: Rust ignores SIGPIPE by default, and this restores the default action.
#[allow(unsafe_code)]
fn restore_sigpipe() {
    use nix::sys::signal::{SigHandler, Signal, signal};
    // SAFETY: called first in `main`, before any other thread exists; the default action
    // installs no handler, so no code of ours runs in a signal context.
    let _ = unsafe { signal(Signal::SIGPIPE, SigHandler::SigDfl) };
}

/// The error and its causes joined by ": ", leaving out a cause whose text the one before
/// it already ends with (an error that prints its source would otherwise say it twice).
fn message(err: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in err.chain() {
        let text = cause.to_string();
        if !parts.last().is_some_and(|last| last.ends_with(&text)) {
            parts.push(text);
        }
    }
    parts.join(": ")
}

#[cfg(test)]
mod tests {
    use std::io;

    use super::message;

    #[test]
    fn a_cause_the_message_already_says_is_said_once() {
        #[derive(Debug)]
        struct Wrapper(io::Error);
        impl std::fmt::Display for Wrapper {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, "{}", self.0)
            }
        }
        impl std::error::Error for Wrapper {
            fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
                Some(&self.0)
            }
        }
        let io = io::Error::new(io::ErrorKind::NotFound, "no such file");
        let err = anyhow::Error::new(Wrapper(io)).context("cannot read a.xml");
        assert_eq!(message(&err), "cannot read a.xml: no such file");
    }
}

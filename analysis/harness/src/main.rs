//! `harness`: the command-line front end of the project (behavior-tree tools, simulator,
//! planners, ROS demo, reuse analysis and, with no arguments, the report).

// The report (issue 18) calls the charts; until it does, only their tests use them.
#[cfg(test)]
mod charts;
mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    match cli.command.run() {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::FAILURE
        }
    }
}

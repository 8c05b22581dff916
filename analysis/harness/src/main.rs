//! `harness`: the command-line front end of the project (behavior-tree tools, simulator,
//! planners, ROS demo, reuse analysis and, with no arguments, the report).

mod charts;
mod cli;
mod report;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    match cli.command().run() {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::FAILURE
        }
    }
}

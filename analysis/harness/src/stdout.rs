//! Standard output that returns a failed write (a full disk, `harness ... > /dev/full`) as
//! an error, where `print!` and `println!` panic: the commands print with `out!` and
//! `outln!`, and `main` flushes what is left before it exits.

use std::fmt;
use std::io::Write;

use anyhow::Context;

/// `print!` that returns an `anyhow::Result<()>`.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::stdout::write(format_args!($($arg)*), false)
    };
}

/// `println!` that returns an `anyhow::Result<()>`.
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::stdout::write(format_args!($($arg)*), true)
    };
}

/// Writes `args` to standard output, and a newline when `newline` is set.
pub fn write(args: fmt::Arguments<'_>, newline: bool) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_fmt(args)
        .and_then(|()| {
            if newline {
                out.write_all(b"\n")
            } else {
                Ok(())
            }
        })
        .context("writing to standard output")
}

/// Writes out what standard output still holds.
pub fn flush() -> anyhow::Result<()> {
    std::io::stdout()
        .flush()
        .context("writing to standard output")
}

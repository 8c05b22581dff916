//! The one shared Python virtual environment (`target/pyvenv`) for tests that need a Python
//! peer, such as BehaviorTree.CPP's binding, the official MCAP reader or Cyclone DDS.
//!
//! Tests run in parallel, in several processes: [`python_with`] creates the environment with
//! CPython 3.11 (the version `behaviortreepy`'s wheel is built for) and installs the requested
//! packages under an exclusive file lock, once per requirement: a marker file records each
//! installed requirement, so later runs reuse the environment without asking the package
//! index. When Python or the index cannot be reached it returns an error saying what is
//! missing and how to get it (pip gives up after a bounded time, so nothing hangs); callers
//! fail the test with it rather than skipping.

use std::fs::{self, File};
use std::io;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Why the environment could not be made ready.
#[derive(Debug, thiserror::Error)]
pub enum VenvError {
    /// A file operation in the environment's folder failed.
    #[error("{action} {path}: {source}")]
    Io {
        /// What was being done.
        action: &'static str,
        /// The file or folder.
        path: PathBuf,
        /// The underlying error.
        source: io::Error,
    },
    /// No CPython 3.11 was found, or `python3.11 -m venv` could not be run or failed.
    #[error(
        "could not create the Python virtual environment {path}: {detail} (tests that use a \
         Python peer need CPython 3.11 with its venv module on PATH as python3.11 or python3, \
         for example Debian's python3.11 and python3.11-venv, or pyenv's 3.11)"
    )]
    Create {
        /// The environment's folder.
        path: PathBuf,
        /// What the command said.
        detail: String,
    },
    /// `pip install` failed.
    #[error(
        "could not install {requirement} into {path} (tests that use a Python peer need \
         access to PyPI once; the environment is then reused): {detail}"
    )]
    Install {
        /// The requirement, as given to pip.
        requirement: String,
        /// The environment's folder.
        path: PathBuf,
        /// What pip said.
        detail: String,
    },
}

/// The folder of the shared environment: `target/pyvenv` in the workspace root, whatever
/// `CARGO_TARGET_DIR` says, so builds in other target folders share it.
pub fn venv_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/pyvenv")
}

/// Makes sure the shared environment exists with every requirement installed (pip
/// requirement strings such as `"mcap==1.2.2"`) and returns the path of its Python
/// interpreter.
pub fn python_with(requirements: &[&str]) -> Result<PathBuf, VenvError> {
    let dir = venv_dir();
    let parent = dir.parent().unwrap_or(Path::new("."));
    fs::create_dir_all(parent).map_err(|source| io_error("create", parent, source))?;
    let lock_path = dir.with_extension("lock");
    let lock = File::create(&lock_path).map_err(|source| io_error("create", &lock_path, source))?;
    lock.lock()
        .map_err(|source| io_error("lock", &lock_path, source))?;

    let python = dir.join("bin").join("python");
    if !python.exists() {
        let base = base_python().map_err(|detail| create_error(&dir, detail))?;
        let out = Command::new(base).args(["-m", "venv"]).arg(&dir).output();
        match out {
            Ok(out) if out.status.success() => {}
            Ok(out) => return Err(create_error(&dir, String::from_utf8_lossy(&out.stderr))),
            Err(err) => return Err(create_error(&dir, format!("{base}: {err}"))),
        }
    }
    let markers = dir.join("installed");
    fs::create_dir_all(&markers).map_err(|source| io_error("create", &markers, source))?;
    for requirement in requirements {
        let marker = markers.join(requirement.replace(['/', ' '], "_"));
        if marker.exists() {
            continue;
        }
        let out = Command::new(&python)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "--no-input",
                // Bounded waits: an unreachable index is an error within about a minute.
                "--timeout",
                "20",
                "--retries",
                "2",
            ])
            .arg(requirement)
            .output()
            .map_err(|err| install_error(requirement, &dir, err.to_string()))?;
        if !out.status.success() {
            let detail = String::from_utf8_lossy(&out.stderr);
            return Err(install_error(requirement, &dir, detail.trim().to_owned()));
        }
        File::create(&marker).map_err(|source| io_error("create", &marker, source))?;
    }
    Ok(python)
}

/// The interpreter the environment is made from: `python3.11`, or `python3` if that is
/// CPython 3.11.
fn base_python() -> Result<&'static str, String> {
    let mut found = Vec::new();
    for candidate in ["python3.11", "python3"] {
        let out = Command::new(candidate)
            .args(["-c", "import sys; print('%d.%d' % sys.version_info[:2])"])
            .output();
        if let Ok(out) = out
            && out.status.success()
        {
            let version = String::from_utf8_lossy(&out.stdout).trim().to_owned();
            if version == "3.11" {
                return Ok(candidate);
            }
            found.push(format!("{candidate} is {version}"));
        }
    }
    if found.is_empty() {
        Err("neither python3.11 nor python3 runs".to_owned())
    } else {
        Err(format!("no CPython 3.11 ({})", found.join(", ")))
    }
}

fn io_error(action: &'static str, path: &Path, source: io::Error) -> VenvError {
    VenvError::Io {
        action,
        path: path.to_owned(),
        source,
    }
}

fn create_error(dir: &Path, detail: impl Into<String>) -> VenvError {
    VenvError::Create {
        path: dir.to_owned(),
        detail: detail.into(),
    }
}

fn install_error(requirement: &str, dir: &Path, detail: String) -> VenvError {
    VenvError::Install {
        requirement: requirement.to_owned(),
        path: dir.to_owned(),
        detail,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn environment_runs_cpython_3_11_from_inside_the_venv() {
        let python = python_with(&[]).expect("the shared environment can be created");
        let out = Command::new(&python)
            .args([
                "-c",
                "import sys; print(sys.prefix != sys.base_prefix, sys.version_info[:2])",
            ])
            .output()
            .expect("the environment's python starts");
        assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), "True (3, 11)");
    }

    #[test]
    fn a_requirement_pip_cannot_install_is_a_clear_error() {
        // A path that does not exist fails inside pip without asking the package index.
        let requirement = "./structural-bt-no-such-local-package";
        let err = python_with(&[requirement]).unwrap_err();
        assert!(matches!(err, VenvError::Install { .. }), "{err}");
        let message = err.to_string();
        assert!(message.contains(requirement), "{message}");
        assert!(message.contains("does not exist"), "{message}");
        assert!(
            !venv_dir()
                .join("installed")
                .join(requirement.replace(['/', ' '], "_"))
                .exists(),
            "a failed install leaves no marker"
        );
    }
}

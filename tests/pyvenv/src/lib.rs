//! The one shared Python virtual environment (`target/pyvenv`) for tests that need a Python
//! peer, such as the official MCAP reader or Cyclone DDS.
//!
//! Tests run in parallel, in several processes: [`python_with`] creates the environment and
//! installs the requested packages under an exclusive file lock, once per requirement, so the
//! workspace's single test command works on a fresh machine. When Python or the package
//! registry cannot be reached it returns an error saying so; callers fail the test with it
//! rather than skipping.
#![deny(missing_docs)]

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
    /// `python3 -m venv` could not be run or failed.
    #[error(
        "could not create the Python virtual environment {path} (tests that use a Python peer \
         need python3 with the venv module): {detail}"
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
         access to PyPI): {detail}"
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
        let out = Command::new("python3")
            .args(["-m", "venv"])
            .arg(&dir)
            .output();
        match out {
            Ok(out) if out.status.success() => {}
            Ok(out) => return Err(create_error(&dir, String::from_utf8_lossy(&out.stderr))),
            Err(err) => return Err(create_error(&dir, err.to_string())),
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
    fn environment_runs_python_from_inside_the_venv() {
        let python = python_with(&[]).expect("the shared environment can be created");
        let out = Command::new(&python)
            .args(["-c", "import sys; print(sys.prefix != sys.base_prefix)"])
            .output()
            .expect("the environment's python starts");
        assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), "True");
    }

    #[test]
    fn a_requirement_that_does_not_exist_is_a_clear_error() {
        let err = python_with(&["structural-bt-no-such-package-x9==0.0.1"]).unwrap_err();
        assert!(matches!(err, VenvError::Install { .. }), "{err}");
        assert!(err.to_string().contains("access to PyPI"), "{err}");
    }
}

//! Embeds the digest of every source file the harness binary is built from (the Rust
//! sources, tree XML, worlds and data files of the workspace crates it compiles in), so
//! the binary can refuse to describe sources on disk that differ from the ones it runs
//! (`src/sources.rs`).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

/// The folders, relative to the workspace root, whose files the binary compiles in.
const FOLDERS: &[&str] = &[
    "analysis/src",
    "analysis/harness/src",
    "baselines/classical_bt/src",
    "baselines/topic_service/src",
    "structural_bt/src",
    "tasks/src",
    "tasks/planning/src",
    "tasks/planning/data",
    "tasks/sim/src",
    "tasks/sim/worlds",
];

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            files(&path, out);
        } else {
            out.push(path);
        }
    }
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().fold(String::new(), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    })
}

fn main() {
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let root = manifest.join("../..");
    let mut found = Vec::new();
    for folder in FOLDERS {
        let dir = root.join(folder);
        println!("cargo::rerun-if-changed={}", dir.display());
        files(&dir, &mut found);
    }
    let mut entries: Vec<(String, String)> = found
        .iter()
        .map(|path| {
            let relative = path
                .strip_prefix(&root)
                .expect("found under the root")
                .to_string_lossy()
                .replace('\\', "/");
            let bytes = std::fs::read(path).expect("a source file is readable");
            (relative, hex(&Sha256::digest(&bytes)))
        })
        .collect();
    entries.sort();
    let mut all = Sha256::new();
    let mut text =
        String::from("/// Every source file, relative to the workspace root, with its SHA-256.\n");
    text.push_str("pub const SOURCES: &[(&str, &str)] = &[\n");
    for (path, digest) in &entries {
        all.update(path.as_bytes());
        all.update([0]);
        all.update(digest.as_bytes());
        let _ = writeln!(text, "    ({path:?}, {digest:?}),");
    }
    text.push_str("];\n");
    let _ = writeln!(
        text,
        "/// The SHA-256 of the list of sources and their digests.\npub const DIGEST: &str = {:?};",
        hex(&all.finalize())
    );
    let canonical = root.canonicalize().unwrap_or(root);
    let _ = writeln!(
        text,
        "/// The workspace root the binary was built in.\npub const BUILD_ROOT: &str = {:?};",
        canonical.to_string_lossy()
    );
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("set by cargo")).join("sources.rs");
    std::fs::write(out, text).expect("OUT_DIR is writable");
}

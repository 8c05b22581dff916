//! Checking a project's tree files offline, as `harness bt check` does: every file is read
//! (with its includes) and registered in one factory, optionally with stubs for the node
//! types the factory lacks, and then every tree each file defines is built; the outcome is
//! reported per file.

use std::path::{Path, PathBuf};

use crate::document::{LoadWarning, TreeDocument};
use crate::error::LoadError;
use crate::factory::Factory;

/// What checking one file found.
#[derive(Debug)]
pub struct FileReport {
    /// The file.
    pub file: PathBuf,
    /// The IDs of the trees it defines (as registered: an unnamed tree is `BehaviorTree_N`).
    pub trees: Vec<String>,
    /// What was read leniently, in it and in the files it includes.
    pub warnings: Vec<LoadWarning>,
    /// The first error in reading it or building one of its trees; None when it loaded
    /// and all its trees built.
    pub error: Option<LoadError>,
}

/// Checks `files` as one project in `factory` (which has the project's node types, or
/// gets stubs for those it lacks when `stub_unknown` is set; see
/// [`Factory::register_stubs`]): each file is registered in the order given (a file whose
/// structure is wrong is not, as in BehaviorTree.CPP), then each of its trees, and of the
/// files it includes, is built by ID. A file fails when it cannot be read or registered, or
/// one of those trees does not build, for example because it uses a SubTree that no file
/// of the project defines.
pub fn check_files(
    factory: &mut Factory,
    files: &[PathBuf],
    stub_unknown: bool,
) -> Vec<FileReport> {
    let read: Vec<Result<Vec<TreeDocument>, LoadError>> = files
        .iter()
        .map(|f| crate::project::read_with_includes(f))
        .collect();
    if stub_unknown {
        let docs: Vec<TreeDocument> = read.iter().flatten().flatten().cloned().collect();
        factory.register_stubs(&docs);
    }
    let (mut reports, built): (Vec<FileReport>, Vec<Vec<String>>) = files
        .iter()
        .zip(read)
        .map(|(file, docs)| register(factory, file, docs))
        .unzip();
    for (report, ids) in reports.iter_mut().zip(built) {
        if report.error.is_none() {
            report.error = ids.iter().find_map(|id| factory.build_tree(id).err());
        }
    }
    reports
}

/// Registers the documents of one file; returns its report so far and the IDs of the trees
/// to build: its own and those of the files it includes, since BehaviorTree.CPP refuses a
/// file when a file it includes is wrong.
fn register(
    factory: &mut Factory,
    file: &Path,
    docs: Result<Vec<TreeDocument>, LoadError>,
) -> (FileReport, Vec<String>) {
    let mut report = FileReport {
        file: file.to_owned(),
        trees: Vec::new(),
        warnings: Vec::new(),
        error: None,
    };
    let mut built = Vec::new();
    match docs {
        Ok(docs) => {
            report.warnings = docs.iter().flat_map(|d| d.warnings.clone()).collect();
            for doc in docs {
                match factory.register_document(doc) {
                    Ok(ids) => {
                        built.extend(ids.iter().cloned());
                        report.trees = ids;
                    }
                    Err(error) => {
                        report.error = Some(error);
                        break;
                    }
                }
            }
        }
        Err(error) => report.error = Some(error),
    }
    (report, built)
}

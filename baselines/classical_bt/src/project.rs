//! Projects of several tree files, as BehaviorTree.CPP users keep them: the trees of files,
//! texts and folders registered in one [`Factory`] (BehaviorTree.CPP's
//! `registerBehaviorTreeFromFile` and `registerBehaviorTreeFromText`), `<include>`s read
//! relative to the including file, and a registered tree built by its ID (`createTree`).

use std::path::{Path, PathBuf};

use crate::document::TreeDocument;
use crate::error::{LoadError, LoadErrorKind, Position};
use crate::factory::{Factory, TreeSet};
use crate::tree::Tree;

fn io_error(source: &str, error: &std::io::Error) -> LoadError {
    LoadError {
        position: Position {
            source: source.to_owned(),
            line: 0,
            column: 0,
        },
        kind: LoadErrorKind::Io(error.to_string()),
    }
}

fn read_document(path: &Path) -> Result<TreeDocument, LoadError> {
    let source = path.display().to_string();
    let xml = std::fs::read_to_string(path).map_err(|e| io_error(&source, &e))?;
    crate::xml::parse_document(&xml, &source)
}

/// The document of file `path` with every file it includes, recursively: included
/// documents first, in document order, and `path`'s own document last.
pub(crate) fn read_with_includes(path: &Path) -> Result<Vec<TreeDocument>, LoadError> {
    let document = read_document(path)?;
    let mut out = Vec::new();
    let mut stack = vec![canonical(path)];
    includes_of(
        &document,
        path.parent().unwrap_or(Path::new("")),
        &mut stack,
        &mut out,
    )?;
    out.push(document);
    Ok(out)
}

/// `document` with the files it includes (relative to `base`), as [`read_with_includes`].
pub(crate) fn with_includes(
    document: TreeDocument,
    base: &Path,
) -> Result<Vec<TreeDocument>, LoadError> {
    let mut out = Vec::new();
    includes_of(&document, base, &mut Vec::new(), &mut out)?;
    out.push(document);
    Ok(out)
}

fn canonical(path: &Path) -> PathBuf {
    path.canonicalize().unwrap_or_else(|_| path.to_owned())
}

fn includes_of(
    document: &TreeDocument,
    base: &Path,
    stack: &mut Vec<PathBuf>,
    out: &mut Vec<TreeDocument>,
) -> Result<(), LoadError> {
    for include in &document.includes {
        let at = |kind| LoadError {
            position: document.position(include.line, include.column),
            kind,
        };
        let path = Path::new(&include.path);
        if let Some(package) = include.ros_pkg.as_deref().filter(|_| !path.is_absolute()) {
            return Err(at(LoadErrorKind::Unsupported(format!(
                "<include path=\"{}\" ros_pkg=\"{package}\">: finding a ROS package's folder \
                 needs ROS; give the path relative to the including file instead",
                include.path
            ))));
        }
        let path = if path.is_absolute() {
            path.to_owned()
        } else {
            base.join(path)
        };
        let key = canonical(&path);
        if stack.contains(&key) {
            let chain: Vec<String> = stack
                .iter()
                .chain(std::iter::once(&key))
                .map(|p| p.display().to_string())
                .collect();
            return Err(at(LoadErrorKind::Structure(format!(
                "the files include each other: {}",
                chain.join(" -> ")
            ))));
        }
        let included = read_document(&path).map_err(|e| match e.kind {
            LoadErrorKind::Io(reason) => at(LoadErrorKind::Io(format!(
                "included file {}: {reason}",
                path.display()
            ))),
            _ => e,
        })?;
        stack.push(key);
        includes_of(
            &included,
            path.parent().unwrap_or(Path::new("")),
            stack,
            out,
        )?;
        stack.pop();
        out.push(included);
    }
    Ok(())
}

/// The `*.xml` files of folder `dir` (not of its subfolders), sorted by name.
pub fn tree_files(dir: &Path) -> Result<Vec<PathBuf>, LoadError> {
    let source = dir.display().to_string();
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|e| io_error(&source, &e))? {
        let path = entry.map_err(|e| io_error(&source, &e))?.path();
        if path.extension().is_some_and(|e| e == "xml") && path.is_file() {
            files.push(path);
        }
    }
    files.sort();
    Ok(files)
}

impl Factory {
    /// Registers the trees of BehaviorTree.CPP v4 XML text, and of the files it includes
    /// (relative to the current directory), for [`Factory::build_tree`]; `source` names
    /// the text in errors. Returns the IDs of the trees the text itself defines. The node
    /// types the trees use must be registered first (see [`Factory::register_document`]).
    pub fn register_behavior_tree_from_text(
        &mut self,
        xml: &str,
        source: &str,
    ) -> Result<Vec<String>, LoadError> {
        let document = crate::xml::parse_document(xml, source)?;
        let docs = with_includes(document, Path::new("."))?;
        self.register_documents(docs)
    }

    /// Registers the trees of a BehaviorTree.CPP v4 XML file and of the files it includes
    /// (relative to it). Returns the IDs of the trees the file itself defines.
    pub fn register_behavior_tree_from_file(
        &mut self,
        path: &Path,
    ) -> Result<Vec<String>, LoadError> {
        let docs = read_with_includes(path)?;
        self.register_documents(docs)
    }

    /// Registers every `*.xml` file of folder `dir` (not its subfolders), in the order of
    /// their names ([`tree_files`]). Returns the IDs of the trees they define.
    pub fn register_behavior_trees_from_dir(
        &mut self,
        dir: &Path,
    ) -> Result<Vec<String>, LoadError> {
        let mut ids = Vec::new();
        for file in tree_files(dir)? {
            ids.extend(self.register_behavior_tree_from_file(&file)?);
        }
        Ok(ids)
    }

    /// Registers the trees of a document (its includes are not read); returns their IDs.
    /// As in BehaviorTree.CPP, the node types must be registered first: a tree that uses
    /// an unknown node type, or one with a wrong number of children, is an error, and then
    /// none of the document's trees is registered.
    pub fn register_document(&mut self, document: TreeDocument) -> Result<Vec<String>, LoadError> {
        self.register_documents(vec![document])
    }

    /// Registers documents in order (an ID registered again is replaced, as in
    /// BehaviorTree.CPP), each after checking its structure (see
    /// [`Factory::register_document`]); an unnamed tree is named `BehaviorTree_N`, N
    /// counting the unnamed trees registered so far. Returns the IDs of the last
    /// document's trees; on an error, the documents before the wrong one stay registered.
    fn register_documents(&mut self, docs: Vec<TreeDocument>) -> Result<Vec<String>, LoadError> {
        let mut ids = Vec::new();
        for mut doc in docs {
            self.verify(&doc)?;
            for tree in doc.trees.iter_mut().filter(|t| t.id.is_empty()) {
                tree.id = format!("BehaviorTree_{}", self.unnamed_trees);
                self.unnamed_trees += 1;
            }
            ids = doc.trees.iter().map(|t| t.id.clone()).collect();
            self.documents.push(doc);
        }
        Ok(ids)
    }

    /// The IDs of the registered trees, sorted.
    pub fn registered_trees(&self) -> Vec<&str> {
        let mut ids: Vec<&str> = TreeSet::new(&self.documents).trees.into_keys().collect();
        ids.sort_unstable();
        ids
    }

    /// The registered documents, in the order they were registered (included files before
    /// the file that includes them).
    pub fn registered_documents(&self) -> &[TreeDocument] {
        &self.documents
    }

    /// Builds the registered tree `id` (BehaviorTree.CPP's `createTree`), with the
    /// registered trees as its SubTrees and the registered SubTree models; errors name the
    /// file that defines the node at fault.
    pub fn build_tree(&self, id: &str) -> Result<Tree, LoadError> {
        let set = TreeSet::new(&self.documents);
        let main = set.tree(id).ok_or_else(|| LoadError {
            position: Position {
                source: "<registered trees>".to_owned(),
                line: 0,
                column: 0,
            },
            kind: LoadErrorKind::UnknownSubtree(id.to_owned()),
        })?;
        self.instantiate(&set, main)
    }
}

#!/usr/bin/env python3
"""BehaviorTree.CPP 4.8.2's verdict on every tree file of the corpus of real trees.

For each project of MANIFEST.tsv (the files of one folder), every custom node type is
registered as a stub, each file is registered (`registerBehaviorTreeFromFile`, which reads
its includes) in name order, and then every tree each file defines is built by ID
(`createTree`). A file is accepted when it registered and all its trees built; otherwise it
is rejected, with BehaviorTree.CPP's message.

Stubs are what `harness bt check --stub-unknown` makes: a node type that BehaviorTree.CPP
does not register is stubbed with the kind and ports of its model in the project's
<TreeNodesModel>, or, when no model describes it, as an action if it never has children,
a decorator if it has at most one, and a control otherwise, with the port attributes it is
given. The Python binding registers callbacks without ports, so the stubs' ports are taken
off the copies of the files that BehaviorTree.CPP reads (a port attribute the stub does not
declare is left, and BehaviorTree.CPP refuses it as it would with a real stub), and a
control stub is renamed to Sequence. Everything else of a file is left as written, XML
leniencies included.

Needs Python 3.11 and behaviortreepy==0.1.4 (see ../conformance/README.md).

    python btcpp_verdict.py --regenerate     # rewrite the verdict columns of MANIFEST.tsv
    python btcpp_verdict.py FOLDER/FILE.xml  # print the verdicts of that file's project
"""

import argparse
import json
import pathlib
import re
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
EXPLICIT = ("Action", "Condition", "Control", "Decorator")
MODEL_KINDS = EXPLICIT + ("SubTree",)
TOKEN = re.compile(
    r"<!--.*?-->|<!\[CDATA\[.*?\]\]>|<\?.*?\?>|<![^>]*>"
    r"|<(/?)([^\s/>!?]+)((?:\s+[^\s=/>]+\s*=\s*(?:\"[^\"]*\"|'[^']*'))*)\s*(/?)>",
    re.S,
)
ATTRIBUTE = re.compile(r"\s+([^\s=/>]+)\s*=\s*(\"[^\"]*\"|'[^']*')", re.S)


class Element:
    def __init__(self, name, attrs, start, end, parent):
        self.name, self.attrs, self.start, self.end = name, attrs, start, end
        self.parent, self.children, self.close = parent, [], None

    def ancestor(self, name):
        node = self.parent
        while node is not None:
            if node.name == name:
                return node
            node = node.parent
        return None

    def node_type(self):
        if self.name in EXPLICIT:
            return self.attr("ID")
        return self.name

    def attr(self, key):
        for k, v in self.attrs:
            if k == key:
                return v[1:-1]
        return None


def scan(text):
    """The elements of `text`, read leniently (tags only), in document order."""
    elements, stack = [], []
    for m in TOKEN.finditer(text):
        if m.group(2) is None:
            continue
        closing, name, attr_text, selfclosing = m.group(1), m.group(2), m.group(3), m.group(4)
        if closing:
            if stack and stack[-1].name == name:
                stack.pop().close = (m.start(), m.end())
            continue
        attrs = [(a.group(1), a.group(2)) for a in ATTRIBUTE.finditer(attr_text)]
        parent = stack[-1] if stack else None
        element = Element(name, attrs, m.start(), m.end(), parent)
        if parent is not None:
            parent.children.append(element)
        elements.append(element)
        if not selfclosing:
            stack.append(element)
    return elements


def is_port(key):
    return key[:1].isalpha() and key not in ("name", "ID")


def includes(path, seen):
    """`path` and the files it includes, recursively, included ones first."""
    out = []
    if path in seen or not path.is_file():
        return out
    seen.add(path)
    for element in scan(path.read_text()):
        if element.name == "include" and element.parent is not None and element.parent.parent is None:
            target = element.attr("path")
            if target and not element.attr("ros_pkg"):
                out += includes((path.parent / target).resolve(), seen)
    out.append(path)
    return out


def builtin_ids(bt, names):
    """Which of `names` BehaviorTree.CPP registers itself (registering them again fails)."""
    found = set()
    for name in names:
        factory = bt.BehaviorTreeFactory()
        try:
            factory.register_simple_action(name, lambda node: bt.NodeStatus.SUCCESS)
        except Exception:
            found.add(name)
    return found


def project_verdicts(files):
    """{file: [verdict, message]} for the files of one project, by BehaviorTree.CPP."""
    import behaviortreepy as bt

    docs = []
    seen = set()
    for f in files:
        docs += includes(f.resolve(), seen)
    parsed = {d: scan(d.read_text()) for d in docs}
    uses, models = {}, {}
    for d in docs:
        for e in parsed[d]:
            in_model = e.ancestor("TreeNodesModel")
            if in_model is not None and e.parent is in_model and e.name in EXPLICIT and e.attr("ID"):
                ports = {c.attr("name") for c in e.children if c.name.endswith("_port")}
                models[e.attr("ID")] = (e.name, ports)
            elif e.ancestor("BehaviorTree") is not None and e.name != "SubTree" and e.node_type():
                children, ports = uses.get(e.node_type(), (0, set()))
                ports = ports | {k for k, _ in e.attrs if is_port(k)}
                uses[e.node_type()] = (max(children, len(e.children)), ports)
    builtins = builtin_ids(bt, uses)
    stubs = {}
    for name, (children, ports) in uses.items():
        if name in builtins:
            continue
        if name in models:
            stubs[name] = models[name]
        else:
            kind = "Action" if children == 0 else "Decorator" if children == 1 else "Control"
            stubs[name] = (kind, ports)
    factory = bt.BehaviorTreeFactory()
    for name, (kind, _) in stubs.items():
        success = lambda *args: bt.NodeStatus.SUCCESS
        if kind == "Action":
            factory.register_simple_action(name, success)
        elif kind == "Condition":
            factory.register_simple_condition(name, success)
        elif kind == "Decorator":
            factory.register_simple_decorator(name, success)
    verdicts = {}
    with tempfile.TemporaryDirectory() as tmp:
        copies = {}
        for d in docs:
            copy = pathlib.Path(tmp + str(d))
            copy.parent.mkdir(parents=True, exist_ok=True)
            copy.write_text(rewrite(d.read_text(), parsed[d], stubs, d, tmp))
            copies[d] = copy
        trees = {}
        for f in files:
            before = set(factory.registered_behavior_trees())
            copy = copies[f.resolve()]
            try:
                # The binding's register_behavior_tree_from_file cannot be called (its path
                # argument has no Python conversion).
                factory.register_behavior_tree_from_text(copy.read_text())
            except Exception as error:
                verdicts[f] = ["reject", str(error)]
                continue
            new = set(factory.registered_behavior_trees()) - before
            own = []
            for e in parsed[f.resolve()]:
                if e.name == "BehaviorTree" and e.parent is not None and e.parent.parent is None:
                    own.append(e.attr("ID") or next((n for n in sorted(new) if n.startswith("BehaviorTree_")), ""))
            trees[f] = own
        for f, own in trees.items():
            verdicts[f] = ["accept", ""]
            for tree in own:
                try:
                    factory.create_tree(tree)
                except Exception as error:
                    verdicts[f] = ["reject", f"tree {tree}: {error}"]
                    break
    return verdicts


def rewrite(text, elements, stubs, path, tmp):
    """`text` (of file `path`) with the stubs' ports taken off their elements, control
    stubs renamed, and each include pointing at the absolute path of the included file's
    copy in `tmp` (registering a text, BehaviorTree.CPP reads relative includes from a
    current folder of its own, where registering the file would read them relative to it)."""
    edits = []
    for e in elements:
        if e.name == "include" and e.attr("path") and e.parent is not None and e.parent.parent is None:
            target = tmp + str((path.parent / e.attr("path")).resolve())
            attrs = [(k, f'"{target}"' if k == "path" else v) for k, v in e.attrs]
            new = "<include" + "".join(f" {k}={v}" for k, v in attrs) + "/>"
            edits.append((e.start, e.end, new))
        if e.ancestor("BehaviorTree") is None or e.name == "SubTree":
            continue
        stub = stubs.get(e.node_type())
        if stub is None:
            continue
        kind, ports = stub
        name = e.name
        attrs = [(k, v) for k, v in e.attrs if not (is_port(k) and k in ports)]
        if kind == "Control":
            if name in EXPLICIT:
                attrs = [(k, '"Sequence"' if k == "ID" else v) for k, v in attrs]
            else:
                name = "Sequence"
                if e.close is not None:
                    edits.append((e.close[0], e.close[1], "</Sequence>"))
        tail = "/>" if text[e.start:e.end].rstrip(">").rstrip().endswith("/") else ">"
        new = "<" + name + "".join(f" {k}={v}" for k, v in attrs) + tail
        edits.append((e.start, e.end, new))
    for start, end, new in sorted(edits, reverse=True):
        text = text[:start] + new + text[end:]
    return text


def manifest():
    lines = (HERE / "MANIFEST.tsv").read_text().splitlines()
    header = lines[0].split("\t")
    return header, [dict(zip(header, line.split("\t"))) for line in lines[1:] if line]


def verdicts_in_subprocess(folder_files):
    """Runs one project in a child process, so that a crash of BehaviorTree.CPP is seen."""
    args = [sys.executable, __file__, "--project-json", *map(str, folder_files)]
    done = subprocess.run(args, capture_output=True, text=True, timeout=600)
    if done.returncode != 0:
        return {f: ["crash", done.stderr.strip().splitlines()[-1:] or ["no output"]] for f in folder_files}
    return {pathlib.Path(k): v for k, v in json.loads(done.stdout.splitlines()[-1]).items()}


def regenerate():
    header, rows = manifest()
    by_folder = {}
    for row in rows:
        by_folder.setdefault(str(pathlib.Path(row["file"]).parent), []).append(HERE / row["file"])
    results = {}
    for folder, files in sorted(by_folder.items()):
        results.update(verdicts_in_subprocess(sorted(files)))
    out = ["\t".join(header)]
    for row in rows:
        verdict, message = results[HERE / row["file"]]
        row["btcpp"] = verdict
        row["btcpp_message"] = " ".join(str(message).split())
        out.append("\t".join(row[h] for h in header))
    (HERE / "MANIFEST.tsv").write_text("\n".join(out) + "\n")
    counts = {}
    for verdict, _ in results.values():
        counts[verdict] = counts.get(verdict, 0) + 1
    print(counts, file=sys.stderr)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="*")
    parser.add_argument("--regenerate", action="store_true")
    parser.add_argument("--project-json", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.regenerate:
        regenerate()
    elif args.project_json:
        result = project_verdicts([pathlib.Path(f) for f in args.files])
        sys.stdout.flush()
        print(json.dumps({str(k): v for k, v in result.items()}))
    elif args.files:
        folder = pathlib.Path(args.files[0]).resolve().parent
        files = sorted(folder.glob("*.xml"))
        for f, (verdict, message) in verdicts_in_subprocess(files).items():
            print(f"{verdict} {f.name} {message}")
    else:
        parser.error("give a FILE.xml or --regenerate")


if __name__ == "__main__":
    main()

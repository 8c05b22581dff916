#!/usr/bin/env python3
"""Run a tree in BehaviorTree.CPP 4.8.2 and print its trace in the format of `bt trace`.

The tree is BehaviorTree.CPP v4 XML whose leaves may include the scripted test leaves

    <TestAction name="A" outcomes="R,R,S"/>     stateful action
    <TestCondition name="C" outcomes="S,F"/>    condition

Each tick of a scripted leaf takes the next letter of its `outcomes` (S success,
F failure, R running, K skipped; R only for TestAction) and keeps the last one when the
list is used up. One line is printed per root tick:

    tick K: EVENTS -> STATUS

where EVENTS lists, in order, `NAME:LETTER` for every tick of a scripted leaf and `~NAME`
for every halt of a running one. If the <root> element has an attribute
`trace_entries="KEY KEY ..."`, each line ends with ` | KEY=VALUE ...`: those entries of the
root blackboard after the tick, as BehaviorTree.CPP converts them to strings (`-` for an
entry that does not exist or has no value). This is what classical_bt's `scripted` module and
`harness bt trace` print for the same tree, so the two engines can be compared line by line.

Needs Python 3.11 and `behaviortreepy==0.1.4` (the binding of BehaviorTree.CPP 4.8.2):

    python3 -m venv target/btcpp && target/btcpp/bin/pip install behaviortreepy==0.1.4

Usage:

    target/btcpp/bin/python btcpp_trace.py TREE.xml --ticks 10     # print one trace
    target/btcpp/bin/python btcpp_trace.py --regenerate             # rewrite every NAME.trace
                                                                    # next to its NAME.xml
"""

import argparse
import os
import pathlib
import sys
import tempfile
import xml.etree.ElementTree as ET

import behaviortreepy as bt

TICKS = 10
LEAVES = ("TestAction", "TestCondition")
LETTERS = {
    "S": bt.NodeStatus.SUCCESS,
    "F": bt.NodeStatus.FAILURE,
    "R": bt.NodeStatus.RUNNING,
    "K": bt.NodeStatus.SKIPPED,
}
PRINTED = {
    bt.NodeStatus.IDLE: "IDLE",
    bt.NodeStatus.RUNNING: "RUNNING",
    bt.NodeStatus.SUCCESS: "SUCCESS",
    bt.NodeStatus.FAILURE: "FAILURE",
    bt.NodeStatus.SKIPPED: "SKIPPED",
}


def scripts_of(root, scripts=None):
    """Takes the `outcomes` attribute off every scripted leaf (BehaviorTree.CPP refuses
    attributes that are not declared ports) and returns the lists by leaf name."""
    scripts = {} if scripts is None else scripts
    for element in root.iter():
        if element.tag not in LEAVES:
            continue
        name = element.get("name")
        if not name:
            raise SystemExit(f"a {element.tag} needs a name")
        if name in scripts:
            raise SystemExit(f"two scripted leaves are named {name!r}")
        letters = element.attrib.pop("outcomes").split(",")
        allowed = "SFRK" if element.tag == "TestAction" else "SFK"
        for letter in letters:
            if letter not in allowed:
                raise SystemExit(f"{name}: outcome {letter!r} is not one of {', '.join(allowed)}")
        scripts[name] = letters
    return scripts


def entry_text(board, key):
    """The entry as BehaviorTree.CPP converts it to a string, or `-`."""
    if key not in board.get_keys():
        return "-"
    try:
        return board.get_string(key)
    except RuntimeError:
        return "-"


def stripped_includes(root, folder, scripts, tmp):
    """Points every <include> of `root` (relative to `folder`) at a copy in `tmp` with the
    scripted leaves' outcomes taken off (into `scripts`), recursively."""
    for include in root.findall("include"):
        path = (folder / include.get("path")).resolve()
        included = ET.fromstring(path.read_text())
        scripts_of(included, scripts)
        stripped_includes(included, path.parent, scripts, tmp)
        copy = pathlib.Path(tmp) / f"{len(os.listdir(tmp))}_{path.name}"
        copy.write_text(ET.tostring(included, encoding="unicode"))
        include.set("path", str(copy))


def run(xml_text, ticks, folder=pathlib.Path(".")):
    """The trace lines of `ticks` root ticks of the tree; its includes are read relative
    to `folder`."""
    root = ET.fromstring(xml_text)
    traced = root.attrib.pop("trace_entries", "").split()
    scripts = scripts_of(root)
    with tempfile.TemporaryDirectory() as tmp:
        stripped_includes(root, folder, scripts, tmp)
        return run_tree(root, scripts, traced, ticks)


def run_tree(root, scripts, traced, ticks):
    """The trace lines of the tree `root` whose leaves follow `scripts`."""
    used = {name: 0 for name in scripts}
    events = []

    def tick(node):
        name = node.name()
        letters = scripts[name]
        letter = letters[min(used[name], len(letters) - 1)]
        used[name] += 1
        events.append(f"{name}:{letter}")
        return LETTERS[letter]

    def halt(node):
        events.append(f"~{node.name()}")

    factory = bt.BehaviorTreeFactory()
    factory.register_simple_stateful_action("TestAction", tick, tick, halt)
    factory.register_simple_condition("TestCondition", tick)
    tree = factory.create_tree_from_text(ET.tostring(root, encoding="unicode"))
    lines = []
    for k in range(1, ticks + 1):
        events.clear()
        status = tree.tick_once()
        line = " ".join([f"tick {k}:", *events, f"-> {PRINTED[status]}"])
        if traced:
            board = tree.root_blackboard()
            line += " | " + " ".join(f"{key}={entry_text(board, key)}" for key in traced)
        lines.append(line)
    return lines


def regenerate(folder):
    """Rewrites NAME.trace for every NAME.xml of `folder`; returns how many."""
    cases = sorted(folder.glob("*.xml"))
    for case in cases:
        try:
            lines = run(case.read_text(), TICKS, case.parent)
        except RuntimeError as error:
            raise SystemExit(f"{case.name}: {error}") from error
        case.with_suffix(".trace").write_text("".join(line + "\n" for line in lines))
    return len(cases)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tree", nargs="?", help="the tree to run")
    parser.add_argument("--ticks", type=int, default=TICKS, help="root ticks (default 10)")
    parser.add_argument(
        "--regenerate",
        action="store_true",
        help="rewrite the expected trace of every case in this script's folder",
    )
    args = parser.parse_args()
    if args.regenerate:
        count = regenerate(pathlib.Path(__file__).resolve().parent)
        print(f"{count} traces written", file=sys.stderr)
    elif args.tree:
        tree = pathlib.Path(args.tree)
        print("\n".join(run(tree.read_text(), args.ticks, tree.parent)))
    else:
        parser.error("give a TREE.xml or --regenerate")


if __name__ == "__main__":
    main()

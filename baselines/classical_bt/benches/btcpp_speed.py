#!/usr/bin/env python3
"""Nanoseconds per node-tick of BehaviorTree.CPP 4.8.2 and of classical_bt on the same trees.

The trees are (a) a Sequence of 1000 AlwaysSuccess (1001 nodes) and (b) a full binary tree
of Sequences of depth 10 whose 512 leaves are AlwaysSuccess (1023 nodes). Both engines tick
the same XML files in the same run, alternating, ROUNDS times; the fastest round of each is
printed. BehaviorTree.CPP runs through its Python binding behaviortreepy 0.1.4 (one Python
call per root tick, whose cost the one-node tree shows); classical_bt runs through
`harness bt bench` (build it with `cargo build --release -p analysis`).

Usage, from the workspace root:

    target/pyvenv/bin/python baselines/classical_bt/benches/btcpp_speed.py \
        --harness target/release/harness

With `--before OTHER`, a second harness binary (an earlier build) is ticked in the same
rounds, right after the first, and gets its own columns: a before/after comparison in one
run, against the same BehaviorTree.CPP figures.
"""

import argparse
import pathlib
import re
import subprocess
import tempfile
import time

import behaviortreepy as bt

ROUNDS = 5


def wrap(body):
    return f'<root BTCPP_format="4"><BehaviorTree ID="Main">{body}</BehaviorTree></root>\n'


def binary(depth):
    if depth == 1:
        return "<AlwaysSuccess/>"
    child = binary(depth - 1)
    return f"<Sequence>{child}{child}</Sequence>"


TREES = {
    "one AlwaysSuccess": (wrap("<AlwaysSuccess/>"), 1),
    "Sequence of 1000 AlwaysSuccess": (
        wrap("<Sequence>" + "<AlwaysSuccess/>" * 1000 + "</Sequence>"),
        1001,
    ),
    "binary tree of Sequences, depth 10": (wrap(binary(10)), 1023),
}


def btcpp_ns_per_tick(xml, ticks):
    tree = bt.BehaviorTreeFactory().create_tree_from_text(xml)
    for _ in range(min(ticks, 1000)):
        tree.tick_once()
    start = time.perf_counter_ns()
    for _ in range(ticks):
        tree.tick_once()
    return (time.perf_counter_ns() - start) / ticks


def harness_ns_per_tick(harness, path, ticks):
    out = subprocess.run(
        [harness, "bt", "bench", str(path), "--ticks", str(ticks)],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    match = re.search(r"ns_per_tick=([0-9.]+)", out)
    if not match:
        raise SystemExit(f"unexpected output of harness bt bench: {out!r}")
    return float(match.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--harness", required=True, help="the harness binary (release build)")
    parser.add_argument("--before", help="another harness binary, measured in the same rounds")
    parser.add_argument("--ticks", type=int, default=20000, help="root ticks per measurement")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        rows = []
        for name, (xml, nodes) in TREES.items():
            path = pathlib.Path(folder) / f"{len(rows)}.xml"
            path.write_text(xml)
            btcpp, ours, before = [], [], []
            for _ in range(ROUNDS):
                btcpp.append(btcpp_ns_per_tick(xml, args.ticks))
                ours.append(harness_ns_per_tick(args.harness, path, args.ticks))
                if args.before:
                    before.append(harness_ns_per_tick(args.before, path, args.ticks))
            rows.append((name, nodes, min(btcpp), min(ours), min(before, default=None)))
    extra = " before ns/node-tick | before ratio |" if args.before else ""
    print("| tree | nodes | BehaviorTree.CPP ns/tick | ns/node-tick | classical_bt ns/tick "
          "| ns/node-tick | ratio |" + extra)
    print("|---|---|---|---|---|---|---|" + ("---|---|" if args.before else ""))
    for name, nodes, btcpp, ours, before in rows:
        line = (f"| {name} | {nodes} | {btcpp:.0f} | {btcpp / nodes:.1f} | {ours:.0f} "
                f"| {ours / nodes:.2f} | {btcpp / ours:.1f}x |")
        if before is not None:
            line += f" {before / nodes:.2f} | {btcpp / before:.1f}x |"
        print(line)


if __name__ == "__main__":
    main()
